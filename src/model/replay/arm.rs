//! The forward arm as the second-order system the integrator solves (docs/model.md
//! §11): x-ddot = M(x)^-1 (Q(t, x) - hv(x, x-dot)).

use nalgebra::Vector2;

use crate::model::kinematics::{unit, Arm};
use crate::model::params::Params;

use super::forces::{generalized_forces, held_payload, held_surface_angle, ContactLaw, ContactState, MotorTorques};
use super::integrator::SecondOrder;
use super::lagrangian::Lagrangian;

/// The arm driven by the splined motor torques and pressed by the contact spring.
pub struct ForwardArm<'a> {
    p: &'a Params,
    model: &'a Lagrangian,
    torques: &'a MotorTorques,
    contact: ContactLaw,
    arm: Arm,
    /// The sample interval the integrator is in (the spline piece to use).
    interval: usize,
    /// u* of the last accepted state: where each closest-point search starts.
    u_guess: f64,
    mass: Vec<f64>,
    hv: Vec<f64>,
    q: Vec<f64>,
    scratch: Vec<f64>,
    factor: MassFactor,
}

/// The Cholesky factor Mee = U^T U of the beam block of M, kept while I3 (all it depends
/// on) is unchanged, and the scratch of the block solve.
struct MassFactor {
    /// The I3 the factor belongs to (NaN before the first).
    inertia: f64,
    /// Whether Mee was positive definite.
    valid: bool,
    /// U, column-major m x m (upper triangle).
    upper: Vec<f64>,
    /// 1 / U[i][i].
    inverse_diagonal: Vec<f64>,
    /// W = U^-T Meθ, the two columns.
    w: [Vec<f64>; 2],
}

impl MassFactor {
    fn new(m: usize) -> Self {
        MassFactor {
            inertia: f64::NAN,
            valid: false,
            upper: vec![0.0; m * m],
            inverse_diagonal: vec![0.0; m],
            w: [vec![0.0; m], vec![0.0; m]],
        }
    }

    /// Solves M z = b in place for the assembled d x d M (column-major) by the Cholesky
    /// factorisation of M with the beam coordinates ordered first:
    ///
    /// [[Mee, Meθ], [Mθe, Mθθ]] = L L^T,  L = [[U^T, 0], [W^T, Ls]],  W = U^-T Meθ,
    /// Ls Ls^T = S = Mθθ - W^T W (the 2 x 2 Schur complement),
    ///
    /// so only W and S change from call to call while I3 stays. False if M is not
    /// positive definite. (M is ill-conditioned: h and q lie close to the span of the
    /// sines in mass, not in stiffness; a Cholesky factorisation is backward stable
    /// whatever the conditioning, which an explicit inverse of Mee would not be.)
    fn solve(&mut self, mass: &[f64], inertia: f64, b: &mut [f64]) -> bool {
        let d = b.len();
        let m = d - 2;
        if inertia.to_bits() != self.inertia.to_bits() {
            for j in 0..m {
                self.upper[j * m..(j + 1) * m].copy_from_slice(&mass[(2 + j) * d + 2..(3 + j) * d]);
            }
            self.valid = cholesky(&mut self.upper, &mut self.inverse_diagonal);
            self.inertia = inertia;
        }
        if !self.valid {
            return false;
        }
        let (u, inv) = (&self.upper, &self.inverse_diagonal);
        for (j, w) in self.w.iter_mut().enumerate() {
            // Column j of Mθe^T = Meθ: rows 2.. of column j of M.
            w.copy_from_slice(&mass[j * d + 2..(j + 1) * d]);
            solve_lower(u, inv, w);
        }
        let [w0, w1] = &self.w;
        let s11 = mass[0] - dot(w0, w0);
        let s21 = mass[1] - dot(w0, w1);
        let s22 = mass[d + 1] - dot(w1, w1);
        if s11.is_nan() || s11 <= 0.0 {
            return false;
        }
        let l11 = libm::sqrt(s11);
        let l21 = s21 / l11;
        let rest = s22 - l21 * l21;
        if rest.is_nan() || rest <= 0.0 {
            return false;
        }
        let l22 = libm::sqrt(rest);
        let (b_theta, b_eta) = b.split_at_mut(2);
        // Forward: U^T z_e = b_e, Ls z_θ = b_θ - W^T z_e.
        solve_lower(u, inv, b_eta);
        let z1 = (b_theta[0] - dot(w0, b_eta)) / l11;
        let z2 = (b_theta[1] - dot(w1, b_eta) - l21 * z1) / l22;
        // Backward: Ls^T y_θ = z_θ, U y_e = z_e - W y_θ.
        let y2 = z2 / l22;
        let y1 = (z1 - l21 * y2) / l11;
        for ((be, a), c) in b_eta.iter_mut().zip(w0).zip(w1) {
            *be -= a * y1 + c * y2;
        }
        solve_upper(u, inv, b_eta);
        b_theta[0] = y1;
        b_theta[1] = y2;
        b.iter().all(|v| v.is_finite())
    }
}

impl<'a> ForwardArm<'a> {
    /// The forward arm of the run `p`, with its torques; the first closest-point
    /// search starts from the planned u_start (docs/model.md §3).
    pub fn new(p: &'a Params, model: &'a Lagrangian, torques: &'a MotorTorques) -> Self {
        let d = model.dim();
        ForwardArm {
            p,
            model,
            torques,
            contact: ContactLaw::new(p),
            arm: Arm { l1: p.l1, l2: p.l2 },
            interval: 0,
            u_guess: p.path.u_start,
            mass: vec![0.0; d * d],
            hv: vec![0.0; d],
            q: vec![0.0; d],
            scratch: vec![0.0; d],
            factor: MassFactor::new(d - 2),
        }
    }

    /// Selects the spline piece of sample interval i.
    pub fn set_interval(&mut self, i: usize) {
        self.interval = i;
    }

    /// The tip p = l1 e1 + l2 e2 at the angles of x, m.
    pub fn tip(&self, x: &[f64]) -> Vector2<f64> {
        self.arm.l1 * unit(x[0]) + self.arm.l2 * unit(x[1])
    }

    /// The contact at the state x at time t; the next searches start from its u*.
    pub fn settle_contact(&mut self, t: f64, x: &[f64]) -> ContactState {
        let state = self.contact.at(self.tip(x), held_surface_angle(self.p, t), self.u_guess);
        if state.closest.u.is_finite() {
            self.u_guess = state.closest.u;
        }
        state
    }
}

impl SecondOrder for ForwardArm<'_> {
    fn dim(&self) -> usize {
        self.model.dim()
    }

    /// x-ddot = M^-1 (Q - hv), with m3, I3 and alpha held at their values at T past T.
    fn acceleration(&mut self, t: f64, x: &[f64], v: &[f64], acc: &mut [f64]) -> Result<(), &'static str> {
        let load = held_payload(self.p, t);
        let e = [x[0], x[1]].map(|theta| {
            let (sin, cos) = libm::sincos(theta);
            Vector2::new(cos, sin)
        });
        let tip = self.arm.l1 * e[0] + self.arm.l2 * e[1];
        let contact = self.contact.at(tip, held_surface_angle(self.p, t), self.u_guess);
        let torque = self.torques.at(self.interval, t);
        generalized_forces(&self.arm, e, torque, contact.force, self.model.basis.slope_root.as_slice(), &mut self.q);
        // s = e1 x e2 = sin(theta2 - theta1), c = e1 . e2.
        let rel = (e[0].x * e[1].y - e[0].y * e[1].x, e[0].dot(&e[1]));
        self.model.assemble(x, v, rel, load, &mut self.mass, &mut self.hv, &mut self.scratch);
        for (a, (q, hv)) in acc.iter_mut().zip(self.q.iter().zip(&self.hv)) {
            *a = q - hv;
        }
        if self.factor.solve(&self.mass, load.inertia, acc) {
            Ok(())
        } else {
            Err("the mass matrix is not positive definite")
        }
    }

    fn accepted(&mut self, t: f64, x: &[f64], _v: &[f64]) {
        self.settle_contact(t, x);
    }
}

/// The Cholesky factorisation M = U^T U of the symmetric n x n matrix in `m`
/// (column-major; its upper triangle becomes U, so every inner loop runs down a
/// contiguous column), with 1 / U[i][i] in `inverse_diagonal` (one division per row
/// instead of one per entry). False if M is not positive definite.
fn cholesky(m: &mut [f64], inverse_diagonal: &mut [f64]) -> bool {
    let n = inverse_diagonal.len();
    for j in 0..n {
        // Column j holds U[0..j][j] above the diagonal once it is done.
        let (done, rest) = m.split_at_mut(j * n);
        let col_j = &mut rest[..n];
        for i in 0..j {
            let s = dot(&done[i * n..i * n + i], &col_j[..i]);
            col_j[i] = (col_j[i] - s) * inverse_diagonal[i];
        }
        let diag = col_j[j] - dot(&col_j[..j], &col_j[..j]);
        if diag.is_nan() || diag <= 0.0 {
            return false;
        }
        let root = libm::sqrt(diag);
        col_j[j] = root;
        inverse_diagonal[j] = 1.0 / root;
    }
    true
}

/// U^T y = b in place: y_i = (b_i - sum_{k<i} U[k][i] y_k) / U[i][i].
fn solve_lower(u: &[f64], inverse_diagonal: &[f64], b: &mut [f64]) {
    let n = b.len();
    for i in 0..n {
        let s = dot(&u[i * n..i * n + i], &b[..i]);
        b[i] = (b[i] - s) * inverse_diagonal[i];
    }
}

/// U z = y in place, column by column from the last.
fn solve_upper(u: &[f64], inverse_diagonal: &[f64], b: &mut [f64]) {
    let n = b.len();
    for i in (0..n).rev() {
        b[i] *= inverse_diagonal[i];
        let zi = b[i];
        for (bk, uki) in b[..i].iter_mut().zip(&u[i * n..i * n + i]) {
            *bk -= uki * zi;
        }
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[cfg(test)]
mod tests {
    use nalgebra::{DMatrix, DVector};

    use super::{cholesky, solve_lower, solve_upper, MassFactor};

    /// A symmetric positive definite n x n matrix with condition number about 10^k.
    fn spd(n: usize, k: f64) -> DMatrix<f64> {
        let q = DMatrix::from_fn(n, n, |i, j| libm::sin(1.0 + 3.7 * i as f64 + 1.3 * (j * j) as f64)).qr().q();
        let d = DMatrix::from_diagonal(&DVector::from_fn(n, |i, _| libm::pow(10.0, -k * i as f64 / (n - 1) as f64)));
        &q * d * q.transpose()
    }

    #[test]
    fn cholesky_solves_a_symmetric_positive_system() {
        let a = spd(5, 3.0);
        let z = DVector::from_fn(5, |i, _| 1.0 - 0.4 * i as f64);
        let mut b = (&a * &z).as_slice().to_vec();
        let mut u = a.as_slice().to_vec();
        let mut inv = vec![0.0; 5];
        assert!(cholesky(&mut u, &mut inv));
        solve_lower(&u, &inv, &mut b);
        solve_upper(&u, &inv, &mut b);
        for (bi, zi) in b.iter().zip(z.iter()) {
            assert!((bi - zi).abs() < 1e-11);
        }
        assert!(!cholesky(&mut [1.0, 2.0, 2.0, 1.0], &mut [0.0; 2]));
    }

    /// The block solve (beam block first, its factor kept) has the residual of a
    /// backward-stable solve even for an ill-conditioned M, and refactors when I3 changes.
    #[test]
    fn block_solve_is_a_backward_stable_solve() {
        for (d, k) in [(3, 1.0), (7, 8.0), (24, 14.0)] {
            let mut factor = MassFactor::new(d - 2);
            for inertia in [0.1, 0.1, 0.2] {
                let a = spd(d, k) * (1.0 + inertia);
                let b = DVector::from_fn(d, |i, _| libm::cos(2.0 * i as f64));
                let mut z = b.as_slice().to_vec();
                assert!(factor.solve(a.as_slice(), inertia, &mut z));
                let residual = (&a * DVector::from_column_slice(&z) - &b).amax();
                let scale = a.amax() * z.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                assert!(residual < 1e-13 * scale, "d {d}: residual {residual} against {scale}");
            }
        }
    }
}
