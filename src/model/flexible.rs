//! The flexible torques (MODEL.md section 6, "Flexible torques"; eq. 1 with the
//! deflection integrals).

use nalgebra::{DMatrix, DVector, Matrix2, Vector2};

use crate::model::beam::Beam;
use crate::model::kinematics::{Frames, JointState};
use crate::model::params::Formulation;
use crate::model::rigid::{Payload, RigidArm};

/// The beam coordinates c = (zeta_1..zeta_n, f, p_tip) with their time derivatives.
#[derive(Debug, Clone, PartialEq)]
pub struct BeamState {
    /// c, so w = phi . c.
    pub coord: DVector<f64>,
    /// c-dot, so w-dot = phi . c-dot.
    pub rate: DVector<f64>,
    /// c-ddot, so w-ddot = phi . c-ddot.
    pub accel: DVector<f64>,
}

/// The deflection integrals over [0, l2] that enter eq. 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeflectionIntegrals {
    /// int rho2 w.
    pub w: f64,
    /// int rho2 w-dot.
    pub w_rate: f64,
    /// int rho2 w-ddot.
    pub w_accel: f64,
    /// int rho2 x w-ddot.
    pub x_w_accel: f64,
    /// int rho2 w^2.
    pub w_w: f64,
    /// int rho2 w w-dot.
    pub w_w_rate: f64,
    /// w-ddot'(0): angular acceleration of the beam root relative to the chord, rad/s^2.
    pub root_slope_accel: f64,
    /// w-ddot'(l2): angular acceleration of the beam end relative to the chord, rad/s^2.
    pub tip_slope_accel: f64,
}

impl DeflectionIntegrals {
    /// Evaluates the integrals exactly from the precomputed forms of the beam.
    pub fn of(beam: &Beam, s: &BeamState) -> Self {
        DeflectionIntegrals {
            w: beam.mass.dot(&s.coord),
            w_rate: beam.mass.dot(&s.rate),
            w_accel: beam.mass.dot(&s.accel),
            x_w_accel: beam.moment.dot(&s.accel),
            w_w: quadratic_form(&beam.gram, &s.coord, &s.coord),
            w_w_rate: quadratic_form(&beam.gram, &s.coord, &s.rate),
            root_slope_accel: beam.slope_root.dot(&s.accel),
            tip_slope_accel: beam.slope_tip.dot(&s.accel),
        }
    }
}

/// a^T G b, without allocating (this runs once per time sample).
fn quadratic_form(g: &DMatrix<f64>, a: &DVector<f64>, b: &DVector<f64>) -> f64 {
    let (a, dim) = (a.as_slice(), a.len());
    let mut sum = 0.0;
    for (col, bj) in g.as_slice().chunks_exact(dim).zip(b.iter()) {
        sum += bj * col.iter().zip(a).map(|(gij, ai)| gij * ai).sum::<f64>();
    }
    sum
}

/// The joint torques with the flexible terms:
///
/// M12 += -l1 s int rho2 w,  M22 += int rho2 w^2,
/// v11 += l1 c (int rho2 w-ddot - theta2-dot^2 int rho2 w) - 2 l1 s theta2-dot int rho2 w-dot,
/// v21 += int rho2 x w-ddot + 2 theta2-dot int rho2 w w-dot + l1 c theta1-dot^2 int rho2 w
///        (the paper prints -2, a sign slip **[fix]**; "paper" keeps it),
/// tau2 += I3 w-ddot'(l2) + Ih2 w-ddot'(0)  ("consistent" only **[fix]**).
pub fn flexible_torque(
    rigid: &RigidArm,
    frames: &Frames,
    s: &JointState,
    load: Payload,
    contact_torque: Vector2<f64>,
    d: &DeflectionIntegrals,
) -> Vector2<f64> {
    let l1 = rigid.arm.l1;
    let (sn, cs) = (frames.sin_rel(), frames.cos_rel());
    let (w1, w2) = (s.rate[0], s.rate[1]);
    let mut m = rigid.mass_matrix(frames, load);
    m[(0, 1)] -= l1 * sn * d.w;
    m[(1, 0)] = m[(0, 1)];
    m[(1, 1)] += d.w_w;
    let coriolis_sign = match rigid.formulation {
        Formulation::Consistent => 2.0,
        Formulation::Paper => -2.0,
    };
    let v = rigid.velocity_terms(frames, s, load)
        + Vector2::new(
            l1 * cs * (d.w_accel - w2 * w2 * d.w) - 2.0 * l1 * sn * w2 * d.w_rate,
            d.x_w_accel + coriolis_sign * w2 * d.w_w_rate + l1 * cs * w1 * w1 * d.w,
        );
    let mut tau: Vector2<f64> = Matrix2::from(m) * s.accel + v + contact_torque;
    if rigid.formulation == Formulation::Consistent {
        tau[1] += load.inertia * d.tip_slope_accel + rigid.hub2 * d.root_slope_accel;
    }
    tau
}
