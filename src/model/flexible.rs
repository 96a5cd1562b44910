//! The flexible torques (docs/model.md §6, "Flexible torques"; eq. 1 with the
//! deflection integrals).

use nalgebra::{DVector, Matrix2, Vector2};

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
        Self::with_one_dropped(beam, s, None).0
    }

    /// The integrals, and with `drop = Some(k)` also those of the same state with beam
    /// coordinate k removed (as a run with that mode left out would have them,
    /// docs/model.md §10.4), from the same products: a linear form L.c loses L_k c_k,
    /// the quadratic c^T G d loses c_k (G d)_k + d_k (G c)_k - G_kk c_k d_k.
    pub fn with_one_dropped(beam: &Beam, s: &BeamState, drop: Option<usize>) -> (Self, Option<Self>) {
        let (c, v, a) = (s.coord.as_slice(), s.rate.as_slice(), s.accel.as_slice());
        let dim = c.len();
        let dot = |l: &DVector<f64>, x: &[f64]| l.iter().zip(x).map(|(li, xi)| li * xi).sum::<f64>();
        // G c and G c-dot (G is symmetric, stored by columns).
        let mut g_c = [0.0; MAX_DIM];
        let mut g_v = [0.0; MAX_DIM];
        for (j, col) in beam.gram.as_slice().chunks_exact(dim).enumerate() {
            for (i, gij) in col.iter().enumerate() {
                g_c[i] += gij * c[j];
                g_v[i] += gij * v[j];
            }
        }
        let full = DeflectionIntegrals {
            w: dot(&beam.mass, c),
            w_rate: dot(&beam.mass, v),
            w_accel: dot(&beam.mass, a),
            x_w_accel: dot(&beam.moment, a),
            w_w: c.iter().zip(&g_c).map(|(x, y)| x * y).sum(),
            w_w_rate: v.iter().zip(&g_c).map(|(x, y)| x * y).sum(),
            root_slope_accel: dot(&beam.slope_root, a),
            tip_slope_accel: dot(&beam.slope_tip, a),
        };
        let dropped = drop.map(|k| {
            let gkk = beam.gram[(k, k)];
            DeflectionIntegrals {
                w: full.w - beam.mass[k] * c[k],
                w_rate: full.w_rate - beam.mass[k] * v[k],
                w_accel: full.w_accel - beam.mass[k] * a[k],
                x_w_accel: full.x_w_accel - beam.moment[k] * a[k],
                w_w: full.w_w - 2.0 * c[k] * g_c[k] + gkk * c[k] * c[k],
                w_w_rate: full.w_w_rate - c[k] * g_v[k] - v[k] * g_c[k] + gkk * c[k] * v[k],
                root_slope_accel: full.root_slope_accel - beam.slope_root[k] * a[k],
                tip_slope_accel: full.tip_slope_accel - beam.slope_tip[k] * a[k],
            }
        });
        (full, dropped)
    }
}

/// The most beam coordinates: the most modes and the two end curvatures.
const MAX_DIM: usize = crate::model::spec::MAX_MODES + 2;

/// The joint torques with the flexible terms:
///
/// M12 += -l1 s int rho2 w,  M22 += int rho2 w^2,
/// v11 += l1 c (int rho2 w-ddot - theta2-dot^2 int rho2 w) - 2 l1 s theta2-dot int rho2 w-dot,
/// v21 += int rho2 x w-ddot + 2 theta2-dot int rho2 w w-dot + l1 c theta1-dot^2 int rho2 w
///        (the paper prints -2, a sign slip **\[fix\]**; "paper" keeps it),
/// tau2 += I3 w-ddot'(l2) + Ih2 w-ddot'(0)  ("consistent" only **\[fix\]**).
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
