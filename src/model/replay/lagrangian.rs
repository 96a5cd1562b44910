//! The forward model's Lagrangian (docs/model.md §11, "Forward model"): the Ritz
//! basis of link 2, its integrals, and the mass matrix M(x) and velocity terms
//! hv(x, x-dot) of Lagrange's equations M x-ddot + hv = Q.
//!
//! Coordinates x = (theta1, theta2, eta_1..eta_m), m = n + 2, with the deflection from
//! the chord w(x, t) = sum_j eta_j phi_j(x) and phi = (sin(k pi x / l2), k = 1..n; h; q).

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector};

use crate::model::beam::{shift_h, shift_h_slope, shift_q, shift_q_slope};
use crate::model::params::Params;
use crate::model::quadrature::legendre_rule;
use crate::model::rigid::Payload;

/// The Ritz basis phi_j of the deflection and every integral of it that the
/// equations of motion need, all over [0, l2].
#[derive(Debug, Clone, PartialEq)]
pub struct RitzBasis {
    /// Number n of sines; the basis has m = n + 2 functions.
    pub sines: usize,
    /// Length l2, m.
    pub length: f64,
    /// a_j = int rho2 phi_j.
    pub mass: DVector<f64>,
    /// b_j = int rho2 x phi_j.
    pub moment: DVector<f64>,
    /// P_ij = int rho2 phi_i phi_j.
    pub gram: DMatrix<f64>,
    /// K_ij = EI int phi_i'' phi_j''.
    pub stiffness: DMatrix<f64>,
    /// g0 = phi'(0).
    pub slope_root: DVector<f64>,
    /// gl = phi'(l2).
    pub slope_tip: DVector<f64>,
}

/// Which derivative of the basis functions to evaluate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Derivative {
    /// phi(x).
    Value,
    /// phi'(x).
    Slope,
    /// phi''(x).
    Curvature,
}

impl RitzBasis {
    /// The basis of `sines` sines plus h and q for a beam of length `length`, mass
    /// per length `rho` and rigidity `ei`.
    ///
    /// The integrals use one Gauss-Legendre rule of 4 m + 24 points: exact for the
    /// polynomial parts (h, q and their products are of degree 6 at most) and, for
    /// products of two sines of up to 2 n half-waves, accurate to rounding.
    pub fn new(length: f64, rho: f64, ei: f64, sines: usize) -> Self {
        let m = sines + 2;
        // validate keeps modes within the rules' range (quadrature asserts it covers MAX_MODES + 2).
        let rule = legendre_rule(m).expect("a rule for every number of modes up to MAX_MODES, plus h and q");
        let mut mass = DVector::zeros(m);
        let mut moment = DVector::zeros(m);
        let mut gram = DMatrix::zeros(m, m);
        let mut stiffness = DMatrix::zeros(m, m);
        let mut phi = DVector::zeros(m);
        let mut curv = DVector::zeros(m);
        for &(node, weight) in &rule {
            let x = 0.5 * length * (node + 1.0);
            let w = 0.5 * length * weight;
            basis_into(x, length, sines, Derivative::Value, phi.as_mut_slice());
            basis_into(x, length, sines, Derivative::Curvature, curv.as_mut_slice());
            mass.axpy(rho * w, &phi, 1.0);
            moment.axpy(rho * x * w, &phi, 1.0);
            gram.ger(rho * w, &phi, &phi, 1.0);
            stiffness.ger(ei * w, &curv, &curv, 1.0);
        }
        let mut slope_root = DVector::zeros(m);
        let mut slope_tip = DVector::zeros(m);
        basis_into(0.0, length, sines, Derivative::Slope, slope_root.as_mut_slice());
        basis_into(length, length, sines, Derivative::Slope, slope_tip.as_mut_slice());
        RitzBasis { sines, length, mass, moment, gram, stiffness, slope_root, slope_tip }
    }

    /// Number m = n + 2 of basis functions.
    pub fn len(&self) -> usize {
        self.sines + 2
    }

    /// Always false: the basis holds at least h and q.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// phi_j(x), phi_j'(x) or phi_j''(x), j = 1..m.
    pub fn eval(&self, x: f64, which: Derivative) -> DVector<f64> {
        let mut out = DVector::zeros(self.len());
        basis_into(x, self.length, self.sines, which, out.as_mut_slice());
        out
    }
}

/// Writes phi(x) (or a derivative) = (sin(k pi x / l), k = 1..n; h(x); q(x)) into `out`,
/// h and q of docs/model.md §6 (eq. 11b, 11c), with h'' = 1 - x/l and q'' = x/l.
fn basis_into(x: f64, l: f64, sines: usize, which: Derivative, out: &mut [f64]) {
    for (k, slot) in out.iter_mut().take(sines).enumerate() {
        let beta = (k + 1) as f64 * PI / l;
        *slot = match which {
            Derivative::Value => libm::sin(beta * x),
            Derivative::Slope => beta * libm::cos(beta * x),
            Derivative::Curvature => -beta * beta * libm::sin(beta * x),
        };
    }
    let (h, q) = match which {
        Derivative::Value => (shift_h(x, l), shift_q(x, l)),
        Derivative::Slope => (shift_h_slope(x, l), shift_q_slope(x, l)),
        Derivative::Curvature => (1.0 - x / l, x / l),
    };
    out[sines] = h;
    out[sines + 1] = q;
}

/// The arm of docs/model.md §11: link 1 rigid with its hub, link 2 the Ritz beam,
/// hub 2 clamped to the beam root, the payload at the tip.
#[derive(Debug, Clone, PartialEq)]
pub struct Lagrangian {
    /// The basis and its integrals.
    pub basis: RitzBasis,
    /// l1, m.
    pub l1: f64,
    /// l2, m.
    pub l2: f64,
    /// I1 + Ih1, kg m^2.
    pub inertia1: f64,
    /// m2 = rho2 l2, kg.
    pub mass2: f64,
    /// I2 + Ih2 = rho2 l2^3 / 3 + Ih2, kg m^2.
    pub inertia2: f64,
    /// Ih2, kg m^2.
    pub hub2: f64,
    /// P + Ih2 g0 g0^T: the part of Mee that does not change with I3(t).
    mee_fixed: DMatrix<f64>,
    /// b + Ih2 g0: the part of M2e that does not change with I3(t).
    m2e_fixed: DVector<f64>,
}

impl Lagrangian {
    /// The forward model of the run's arm: `p.modes` sines plus h and q.
    pub fn new(p: &Params) -> Self {
        let basis = RitzBasis::new(p.l2, p.rho2, p.ei2, p.modes);
        let hub2 = p.hub2_inertia();
        let g0 = &basis.slope_root;
        let mee_fixed = &basis.gram + hub2 * g0 * g0.transpose();
        let m2e_fixed = &basis.moment + hub2 * g0;
        Lagrangian {
            l1: p.l1,
            l2: p.l2,
            inertia1: p.i1 + p.hub1_inertia(),
            mass2: p.link2_mass(),
            inertia2: p.link2_inertia() + hub2,
            hub2,
            mee_fixed,
            m2e_fixed,
            basis,
        }
    }

    /// Number of coordinates, 2 + m.
    pub fn dim(&self) -> usize {
        2 + self.basis.len()
    }

    /// M(x) of docs/model.md §11, with c = cos(theta2 - theta1), s = sin(...),
    /// A = l1 (rho2 l2^2 / 2 + m3 l2):
    ///
    /// M11 = I1 + Ih1 + (m2 + m3) l1^2,  M12 = A c - l1 s (a . eta),  M1e = l1 c a,
    /// M22 = I2 + Ih2 + I3 + m3 l2^2 + eta^T P eta,  M2e = b + I3 gl + Ih2 g0,
    /// Mee = P + I3 gl gl^T + Ih2 g0 g0^T.
    pub fn mass_matrix(&self, x: &[f64], load: Payload) -> DMatrix<f64> {
        let d = self.dim();
        let mut m = DMatrix::zeros(d, d);
        let mut hv = vec![0.0; d];
        let mut work = vec![0.0; self.basis.len()];
        self.assemble(x, &vec![0.0; d], relative_angle(x), load, m.as_mut_slice(), &mut hv, &mut work);
        m
    }

    /// hv(x, x-dot) of docs/model.md §11:
    ///
    /// hv1 = -(A s + l1 c (a . eta)) theta2-dot^2 - 2 l1 s theta2-dot (a . eta-dot),
    /// hv2 = +(A s + l1 c (a . eta)) theta1-dot^2 + 2 theta2-dot (eta-dot^T P eta),
    /// hve = l1 s theta1-dot^2 a - theta2-dot^2 P eta + K eta.
    pub fn velocity_terms(&self, x: &[f64], v: &[f64], load: Payload) -> DVector<f64> {
        let d = self.dim();
        let mut m = vec![0.0; d * d];
        let mut hv = DVector::zeros(d);
        let mut work = vec![0.0; self.basis.len()];
        self.assemble(x, v, relative_angle(x), load, &mut m, hv.as_mut_slice(), &mut work);
        hv
    }

    /// A = l1 (rho2 l2^2 / 2 + m3 l2) = m2 l1 x2bar + m3 l1 l2.
    fn coupling(&self, m3: f64) -> f64 {
        self.l1 * (self.mass2 * self.l2 / 2.0 + m3 * self.l2)
    }

    /// Writes M(x) column-major into `m` (d x d) and hv(x, x-dot) into `hv` (d), the
    /// formulas of [`Self::mass_matrix`] and [`Self::velocity_terms`], given
    /// `rel` = (s, c) = (sin, cos)(theta2 - theta1); `p_eta` is scratch of m values.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn assemble(
        &self,
        x: &[f64],
        v: &[f64],
        rel: (f64, f64),
        load: Payload,
        m: &mut [f64],
        hv: &mut [f64],
        p_eta: &mut [f64],
    ) {
        let d = self.dim();
        let nb = self.basis.len();
        let (eta, eta_rate) = (&x[2..], &v[2..]);
        let basis = &self.basis;
        let (s, c) = rel;
        let (w1, w2) = (v[0], v[1]);
        let l1 = self.l1;
        let a = basis.mass.as_slice();
        let a_eta = dot(a, eta);
        let a_eta_rate = dot(a, eta_rate);
        gram_times(&basis.gram, eta, p_eta);
        let eta_p_eta = dot(eta, p_eta);
        let coupling = self.coupling(load.mass);

        let m12 = coupling * c - l1 * s * a_eta;
        m[0] = self.inertia1 + (self.mass2 + load.mass) * l1 * l1;
        m[1] = m12;
        m[d] = m12;
        m[d + 1] = self.inertia2 + load.inertia + load.mass * self.l2 * self.l2 + eta_p_eta;
        let gl = basis.slope_tip.as_slice();
        let mee = self.mee_fixed.as_slice();
        for j in 0..nb {
            let m1e = l1 * c * a[j];
            let m2e = self.m2e_fixed[j] + load.inertia * gl[j];
            let col = (2 + j) * d;
            m[col] = m1e;
            m[col + 1] = m2e;
            m[2 + j] = m1e;
            m[d + 2 + j] = m2e;
            let tip = load.inertia * gl[j];
            for (slot, (fixed, gi)) in m[col + 2..col + 2 + nb].iter_mut().zip(mee[j * nb..(j + 1) * nb].iter().zip(gl))
            {
                *slot = fixed + tip * gi;
            }
        }

        let k = coupling * s + l1 * c * a_eta;
        hv[0] = -k * w2 * w2 - 2.0 * l1 * s * w2 * a_eta_rate;
        hv[1] = k * w1 * w1 + 2.0 * w2 * dot(eta_rate, p_eta);
        let centrifugal = l1 * s * w1 * w1;
        let spin = w2 * w2;
        for (h, (aj, pj)) in hv[2..].iter_mut().zip(a.iter().zip(p_eta.iter())) {
            *h = centrifugal * aj - spin * pj;
        }
        // + K eta, column by column (K is symmetric and column-major).
        for (col, &e) in basis.stiffness.as_slice().chunks_exact(nb).zip(eta) {
            for (h, kij) in hv[2..].iter_mut().zip(col) {
                *h += kij * e;
            }
        }
    }
}

/// (s, c) = (sin, cos)(theta2 - theta1).
fn relative_angle(x: &[f64]) -> (f64, f64) {
    libm::sincos(x[1] - x[0])
}

/// a . b over the shorter length.
fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// out = P eta for the symmetric, column-major P.
fn gram_times(p: &DMatrix<f64>, eta: &[f64], out: &mut [f64]) {
    out.fill(0.0);
    for (col, &e) in p.as_slice().chunks_exact(eta.len().max(1)).zip(eta) {
        for (o, pij) in out.iter_mut().zip(col) {
            *o += pij * e;
        }
    }
}
