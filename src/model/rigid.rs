//! Rigid inverse dynamics of the arm (docs/model.md §5, the paper's eq. 1 with
//! w = 0) and the contact torque of either formulation (sections 5 and 7).

use nalgebra::{Matrix2, Vector2};

use crate::model::kinematics::{Arm, Frames, JointState};
use crate::model::params::{Formulation, Params};

/// The mass properties of the arm that do not change in time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidArm {
    /// Link lengths.
    pub arm: Arm,
    /// I1 + Ih1, kg m^2.
    pub inertia1: f64,
    /// m2 = rho2 l2, kg.
    pub mass2: f64,
    /// I2 + Ih2, kg m^2.
    pub inertia2: f64,
    /// Ih2, kg m^2.
    pub hub2: f64,
    /// Which equations.
    pub formulation: Formulation,
}

/// The tip payload at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Payload {
    /// m3(t), kg.
    pub mass: f64,
    /// I3(t) = m3 K^2, kg m^2.
    pub inertia: f64,
}

impl RigidArm {
    /// The rigid arm of the given params.
    pub fn new(p: &Params) -> Self {
        RigidArm {
            arm: Arm { l1: p.l1, l2: p.l2 },
            inertia1: p.i1 + p.hub1_inertia(),
            mass2: p.link2_mass(),
            inertia2: p.link2_inertia() + p.hub2_inertia(),
            hub2: p.hub2_inertia(),
            formulation: p.formulation,
        }
    }

    /// Coupling coefficient m2 l1 x2bar + m3 l1 l2, x2bar = l2/2.
    fn coupling(&self, m3: f64) -> f64 {
        let Arm { l1, l2 } = self.arm;
        self.mass2 * l1 * l2 / 2.0 + m3 * l1 * l2
    }

    /// M(theta) of eq. 1 with w = 0:
    /// M11 = I1 + Ih1 + (m2 + m3) l1^2, M12 = M21 = (m2 l1 x2bar + m3 l1 l2) c,
    /// M22 = I2 + Ih2 + m3 l2^2 + I3 (I3 in "consistent" only).
    pub fn mass_matrix(&self, frames: &Frames, load: Payload) -> Matrix2<f64> {
        let Arm { l1, l2 } = self.arm;
        let c = frames.cos_rel();
        let m12 = self.coupling(load.mass) * c;
        let tip_rotary = match self.formulation {
            Formulation::Consistent => load.inertia,
            Formulation::Paper => 0.0,
        };
        Matrix2::new(
            self.inertia1 + (self.mass2 + load.mass) * l1 * l1,
            m12,
            m12,
            self.inertia2 + load.mass * l2 * l2 + tip_rotary,
        )
    }

    /// V(theta, theta-dot) with w = 0: v11 = -(m2 l1 x2bar + m3 l1 l2) theta2-dot^2 s,
    /// v21 = +(m2 l1 x2bar + m3 l1 l2) theta1-dot^2 s.
    pub fn velocity_terms(&self, frames: &Frames, s: &JointState, load: Payload) -> Vector2<f64> {
        let k = self.coupling(load.mass) * frames.sin_rel();
        Vector2::new(-k * s.rate[1] * s.rate[1], k * s.rate[0] * s.rate[0])
    }

    /// The interaction torque tau_r.
    ///
    /// "consistent": J^T F with F the force the tip applies to the surface.
    /// "paper": J_paper^T F_printed with F_printed = -wrist = -(F + m3 p-ddot) (eq. 2-3)
    /// and the printed J^T = [[-l1 s1 - l2 s2, l1 c1 + l2 c2], [-l2 s2, l2 c2]].
    pub fn contact_torque(&self, frames: &Frames, force: Vector2<f64>, wrist: Vector2<f64>) -> Vector2<f64> {
        let Arm { l1, l2 } = self.arm;
        match self.formulation {
            Formulation::Consistent => self.arm.jacobian_at(frames).transpose() * force,
            Formulation::Paper => {
                let (c1, s1) = (frames.e1.x, frames.e1.y);
                let (c2, s2) = (frames.e2.x, frames.e2.y);
                let jt = Matrix2::new(-l1 * s1 - l2 * s2, l1 * c1 + l2 * c2, -l2 * s2, l2 * c2);
                jt * (-wrist)
            }
        }
    }

    /// The rigid joint torques tau = M theta-ddot + V + tau_r (eq. 1 with w = 0).
    pub fn torque(&self, frames: &Frames, s: &JointState, load: Payload, contact_torque: Vector2<f64>) -> Vector2<f64> {
        self.mass_matrix(frames, load) * s.accel + self.velocity_terms(frames, s, load) + contact_torque
    }

    /// The moment at the root of the beam, tau2_root: in "paper" the rigid joint
    /// torque itself (step ii); in "consistent" **\[fix\]** less the hub's own inertia
    /// torque Ih2 theta2-ddot, which does not pass through the beam.
    pub fn root_moment(&self, tau2_rigid: f64, accel2: f64) -> f64 {
        match self.formulation {
            Formulation::Consistent => tau2_rigid - self.hub2 * accel2,
            Formulation::Paper => tau2_rigid,
        }
    }
}
