//! The flexible link: shifting functions, assumed modes and their integrals
//! (docs/model.md §6, the paper's eq. 9-12 and 14).
//!
//! The deflection from the chord is expanded in n + 2 basis functions,
//!
//!   w(x, t) = sum_k v_k(x) zeta_k(t) + h(x) f(t) + q(x) p_tip(t),
//!
//! so every integral the torques need is a fixed linear or quadratic form in the
//! "beam coordinates" c = (zeta_1..zeta_n, f, p_tip). Those forms are computed once,
//! by Gauss-Legendre quadrature, and then each time sample costs O(n^2).

use std::f64::consts::PI;

use nalgebra::{DMatrix, DVector};

use crate::model::quadrature::legendre_rule;

/// Shifting function g(x) = x (eq. 11a): carries y(l2) = l2 theta2.
pub fn shift_g(x: f64) -> f64 {
    x
}

/// Shifting function h(x) = -l x/3 + x^2/2 - x^3/(6 l) (eq. 11b): h'' (0) = 1,
/// h''(l) = 0, h(0) = h(l) = 0; carries the root curvature f.
pub fn shift_h(x: f64, l: f64) -> f64 {
    -l * x / 3.0 + x * x / 2.0 - x * x * x / (6.0 * l)
}

/// h'(x) = -l/3 + x - x^2/(2 l).
pub fn shift_h_slope(x: f64, l: f64) -> f64 {
    -l / 3.0 + x - x * x / (2.0 * l)
}

/// Shifting function q(x) = -l x/6 + x^3/(6 l) (eq. 11c): q''(0) = 0, q''(l) = 1,
/// q(0) = q(l) = 0; carries the tip curvature p_tip.
pub fn shift_q(x: f64, l: f64) -> f64 {
    -l * x / 6.0 + x * x * x / (6.0 * l)
}

/// q'(x) = -l/6 + x^2/(2 l).
pub fn shift_q_slope(x: f64, l: f64) -> f64 {
    -l / 6.0 + x * x / (2.0 * l)
}

/// The modal integrals of docs/model.md §6 (the paper's G_n, H_n, Q_n and the load
/// integral of eq. 14), k = 1..n, each over [0, l2].
#[derive(Debug, Clone, PartialEq)]
pub struct ModalIntegrals {
    /// G_k = int rho2 v_k g.
    pub g: Vec<f64>,
    /// H_k = int rho2 v_k h.
    pub h: Vec<f64>,
    /// Q_k = int rho2 v_k q.
    pub q: Vec<f64>,
    /// V_k = int v_k.
    pub v: Vec<f64>,
}

/// The assumed-mode model of link 2 with everything precomputed for n modes.
#[derive(Debug, Clone)]
pub struct Beam {
    /// Number of modes n.
    pub modes: usize,
    /// Length l2, m.
    pub length: f64,
    /// Mass per length rho2, kg/m.
    pub rho: f64,
    /// Natural frequencies omega_k = (k pi / l2)^2 sqrt(EI / rho2), rad/s (eq. 12).
    pub omega: Vec<f64>,
    /// G_k, H_k, Q_k, V_k.
    pub integrals: ModalIntegrals,
    /// int rho2 phi_j, per basis function: the linear form of int rho2 w.
    pub mass: DVector<f64>,
    /// int rho2 x phi_j: the linear form of int rho2 x w.
    pub moment: DVector<f64>,
    /// int rho2 phi_i phi_j: the quadratic form of int rho2 w w~.
    pub gram: DMatrix<f64>,
    /// int phi_i' phi_j': the quadratic form of int w'^2 (docs/model.md §10.7).
    pub slope_gram: DMatrix<f64>,
    /// phi_j'(0): the linear form of w'(0).
    pub slope_root: DVector<f64>,
    /// phi_j'(l2): the linear form of w'(l2).
    pub slope_tip: DVector<f64>,
}

impl Beam {
    /// Precomputes the modes of a beam of length `length`, mass per length `rho`,
    /// flexural rigidity `ei`, with `modes` assumed modes.
    ///
    /// The integrals use one Gauss-Legendre rule of 4 n + 24 points (docs/model.md §6 asks for
    /// at least 2 n + 8, §10.7 for 4 n + 24): exact for the polynomial parts and, for the
    /// products of two sines or two cosines of up to 2 n half-waves, accurate to rounding.
    pub fn new(length: f64, rho: f64, ei: f64, modes: usize) -> Self {
        let n = modes;
        // validate keeps modes within the rules' range (quadrature asserts it covers MAX_MODES).
        let rule = legendre_rule(n).expect("a rule for every number of modes up to MAX_MODES");
        let points: Vec<(f64, f64)> =
            rule.iter().map(|&(node, weight)| (0.5 * length * (node + 1.0), 0.5 * length * weight)).collect();
        let dim = n + 2;
        let mut mass = DVector::zeros(dim);
        let mut moment = DVector::zeros(dim);
        let mut area = DVector::zeros(dim);
        let mut gram = DMatrix::zeros(dim, dim);
        let mut slope_gram = DMatrix::zeros(dim, dim);
        let mut phi = DVector::zeros(dim);
        for &(x, weight) in &points {
            basis_into(x, length, rho, n, phi.as_mut_slice());
            mass.axpy(rho * weight, &phi, 1.0);
            moment.axpy(rho * x * weight, &phi, 1.0);
            area.axpy(weight, &phi, 1.0);
            gram.ger(rho * weight, &phi, &phi, 1.0);
            let slopes = basis_slopes(x, length, rho, n);
            slope_gram.ger(weight, &slopes, &slopes, 1.0);
        }
        let integrals = ModalIntegrals {
            g: moment.rows(0, n).iter().copied().collect(),
            h: gram.column(n).rows(0, n).iter().copied().collect(),
            q: gram.column(n + 1).rows(0, n).iter().copied().collect(),
            v: area.rows(0, n).iter().copied().collect(),
        };
        let omega = (1..=n).map(|k| { let b = k as f64 * PI / length; b * b } * (ei / rho).sqrt()).collect();
        Beam {
            modes: n,
            length,
            rho,
            omega,
            integrals,
            mass,
            moment,
            gram,
            slope_gram,
            slope_root: basis_slopes(0.0, length, rho, n),
            slope_tip: basis_slopes(length, length, rho, n),
        }
    }

    /// The chord's shortening of an inextensible beam bent by w = phi . c, to first
    /// order (docs/model.md §10.7): delta = 1/2 int_0^l2 w'^2 dx = 1/2 c^T S c with
    /// S = [`Beam::slope_gram`], m. Costs (n + 2)^2 products, so every sample can have it.
    pub fn foreshortening(&self, coord: &[f64]) -> f64 {
        let dim = self.modes + 2;
        debug_assert_eq!(coord.len(), dim);
        let mut sum = 0.0;
        for (j, col) in self.slope_gram.as_slice().chunks_exact(dim).enumerate() {
            let s_c: f64 = col.iter().zip(coord).map(|(s, c)| s * c).sum();
            sum += coord[j] * s_c;
        }
        0.5 * sum
    }

    /// The n + 2 basis values (v_1..v_n, h, q) at x.
    pub fn basis(&self, x: f64) -> DVector<f64> {
        let mut phi = DVector::zeros(self.modes + 2);
        basis_into(x, self.length, self.rho, self.modes, phi.as_mut_slice());
        phi
    }

    /// The basis values at each of the points `xs`, one row per point.
    pub fn basis_matrix(&self, xs: &[f64]) -> DMatrix<f64> {
        let mut m = DMatrix::zeros(xs.len(), self.modes + 2);
        for (i, &x) in xs.iter().enumerate() {
            m.set_row(i, &self.basis(x).transpose());
        }
        m
    }
}

/// Mass-orthonormal mode v_k(x) = sqrt(2 / (rho l)) sin(k pi x / l) (eq. 12).
pub fn mode_shape(k: usize, x: f64, l: f64, rho: f64) -> f64 {
    (2.0 / (rho * l)).sqrt() * libm::sin(k as f64 * PI * x / l)
}

/// Writes (v_1(x)..v_n(x), h(x), q(x)) into `out`.
fn basis_into(x: f64, l: f64, rho: f64, n: usize, out: &mut [f64]) {
    for (k, slot) in out.iter_mut().take(n).enumerate() {
        *slot = mode_shape(k + 1, x, l, rho);
    }
    out[n] = shift_h(x, l);
    out[n + 1] = shift_q(x, l);
}

/// (v_1'(x)..v_n'(x), h'(x), q'(x)).
fn basis_slopes(x: f64, l: f64, rho: f64, n: usize) -> DVector<f64> {
    let amp = (2.0 / (rho * l)).sqrt();
    DVector::from_iterator(
        n + 2,
        (1..=n)
            .map(|k| {
                let beta = k as f64 * PI / l;
                amp * beta * libm::cos(beta * x)
            })
            .chain([shift_h_slope(x, l), shift_q_slope(x, l)]),
    )
}
