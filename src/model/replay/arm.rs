//! The forward arm as the second-order system the integrator solves (MODEL.md
//! section 11): x-ddot = M(x)^-1 (Q(t, x) - hv(x, x-dot)).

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
    inverse_diagonal: Vec<f64>,
}

impl<'a> ForwardArm<'a> {
    /// The forward arm of the run `p`, with its torques; the first closest-point
    /// search starts from the planned u_start (MODEL.md section 3).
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
            inverse_diagonal: vec![0.0; d],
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
        let e = [unit(x[0]), unit(x[1])];
        let tip = self.arm.l1 * e[0] + self.arm.l2 * e[1];
        let contact = self.contact.at(tip, held_surface_angle(self.p, t), self.u_guess);
        let torque = self.torques.at(self.interval, t);
        generalized_forces(&self.arm, e, torque, contact.force, self.model.basis.slope_root.as_slice(), &mut self.q);
        // s = e1 x e2 = sin(theta2 - theta1), c = e1 . e2.
        let rel = (e[0].x * e[1].y - e[0].y * e[1].x, e[0].dot(&e[1]));
        // M is ill-conditioned (h and q lie close to the span of the sines in mass, not
        // in stiffness), so it is factorised whole, by the backward-stable Cholesky.
        self.model.assemble(x, v, rel, load, &mut self.mass, &mut self.hv, &mut self.scratch);
        for (a, (q, hv)) in acc.iter_mut().zip(self.q.iter().zip(&self.hv)) {
            *a = q - hv;
        }
        if cholesky_solve(&mut self.mass, acc, &mut self.inverse_diagonal) {
            Ok(())
        } else {
            Err("the mass matrix is not positive definite")
        }
    }

    fn accepted(&mut self, t: f64, x: &[f64], _v: &[f64]) {
        self.settle_contact(t, x);
    }
}

/// Solves M z = b in place (b becomes z) by the Cholesky factorisation M = U^T U of
/// the symmetric d x d matrix M (column-major; its upper triangle becomes U, so every
/// inner loop runs down a contiguous column). False if M is not positive definite or
/// the result is not finite. `inverse_diagonal` is scratch of d values (1 / U[i][i]:
/// one division per row instead of one per entry).
fn cholesky_solve(m: &mut [f64], b: &mut [f64], inverse_diagonal: &mut [f64]) -> bool {
    let d = b.len();
    for j in 0..d {
        // Column j holds U[0..j][j] above the diagonal once it is done.
        let (done, rest) = m.split_at_mut(j * d);
        let col_j = &mut rest[..d];
        for i in 0..j {
            let col_i = &done[i * d..i * d + i];
            let s: f64 = col_i.iter().zip(&col_j[..i]).map(|(a, b)| a * b).sum();
            col_j[i] = (col_j[i] - s) * inverse_diagonal[i];
        }
        let diag = col_j[j] - col_j[..j].iter().map(|u| u * u).sum::<f64>();
        if diag.is_nan() || diag <= 0.0 {
            return false;
        }
        let root = libm::sqrt(diag);
        col_j[j] = root;
        inverse_diagonal[j] = 1.0 / root;
    }
    // U^T y = b: y_i = (b_i - sum_{k<i} U[k][i] y_k) / U[i][i].
    for i in 0..d {
        let col = &m[i * d..i * d + i];
        let s: f64 = col.iter().zip(&b[..i]).map(|(u, y)| u * y).sum();
        b[i] = (b[i] - s) * inverse_diagonal[i];
    }
    // U z = y, column by column from the last.
    for i in (0..d).rev() {
        b[i] *= inverse_diagonal[i];
        let zi = b[i];
        for (bk, u) in b[..i].iter_mut().zip(&m[i * d..i * d + i]) {
            *bk -= u * zi;
        }
    }
    b.iter().all(|v| v.is_finite())
}

#[cfg(test)]
mod tests {
    use super::cholesky_solve;

    #[test]
    fn cholesky_solves_a_symmetric_positive_system() {
        let a = [4.0, 1.0, 0.5, 1.0, 3.0, 0.2, 0.5, 0.2, 2.0];
        let z = [1.0, -2.0, 0.5];
        let mut b: Vec<f64> = (0..3).map(|i| (0..3).map(|k| a[k * 3 + i] * z[k]).sum()).collect();
        let mut m = a.to_vec();
        assert!(cholesky_solve(&mut m, &mut b, &mut [0.0; 3]));
        for (bi, zi) in b.iter().zip(z) {
            assert!((bi - zi).abs() < 1e-14);
        }
        let mut not_positive = vec![1.0, 2.0, 2.0, 1.0];
        assert!(!cholesky_solve(&mut not_positive, &mut [1.0, 1.0], &mut [0.0; 2]));
    }
}
