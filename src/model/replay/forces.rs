//! The generalized forces of the forward model (docs/model.md §11): the two motors,
//! whose torques are splined between the samples, and the contact spring at the
//! replayed tip (section 3, with the closest point of 10.5). Past T the surface and
//! the payload keep their values at T (docs/model.md §10.1).

use nalgebra::Vector2;

use crate::model::kinematics::Arm;
use crate::model::params::{Contact, Params};
use crate::model::planning::{self, held_sigma};
use crate::model::rigid::Payload;
use crate::model::surface::{contact_force, ClosestPoint, Surface};

use super::spline::CubicSpline;

/// The surface angle alpha(min(t, T)), rad (docs/model.md §4 and §10.1).
pub fn held_surface_angle(p: &Params, t: f64) -> f64 {
    planning::held_surface_angle(p, t).pos
}

/// The payload m3(sigma), I3(sigma), held at its values at T after the motion.
pub fn held_payload(p: &Params, t: f64) -> Payload {
    let sigma = held_sigma(p, t);
    Payload { mass: p.tip_mass(sigma), inertia: p.tip_inertia(sigma) }
}

/// The motor torques u1(t), u2(t): the not-a-knot cubic splines through the samples.
#[derive(Debug, Clone, PartialEq)]
pub struct MotorTorques {
    u1: CubicSpline,
    u2: CubicSpline,
}

impl MotorTorques {
    /// Splines through (t_i, u1_i) and (t_i, u2_i); `None` as for [`CubicSpline::not_a_knot`].
    pub fn new(t: &[f64], u1: &[f64], u2: &[f64]) -> Option<Self> {
        Some(MotorTorques { u1: CubicSpline::not_a_knot(t, u1)?, u2: CubicSpline::not_a_knot(t, u2)? })
    }

    /// (u1, u2) at time t inside sample interval i, N m.
    pub fn at(&self, i: usize, t: f64) -> [f64; 2] {
        [self.u1.value_in(i, t), self.u2.value_in(i, t)]
    }
}

/// The contact spring acting on the replayed tip.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactLaw {
    /// The moving parabola.
    pub surface: Surface,
    /// ks, N/m.
    pub stiffness: f64,
    /// Bilateral or unilateral.
    pub contact: Contact,
    /// The tie rule's side (docs/model.md §10.5): path.u_end >= path.u_start.
    pub larger_on_tie: bool,
}

/// The contact state at one tip position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactState {
    /// The closest surface point.
    pub closest: ClosestPoint,
    /// F, the force the tip applies to the surface, N.
    pub force: Vector2<f64>,
}

impl ContactState {
    /// F_n = -F . n_hat, positive when pushing into the surface, N (docs/model.md §3).
    pub fn normal_force(&self) -> f64 {
        -self.force.dot(&self.closest.normal)
    }
}

impl ContactLaw {
    /// The run's contact law.
    pub fn new(p: &Params) -> Self {
        ContactLaw {
            surface: Surface::new(&p.surface),
            stiffness: p.ks,
            contact: p.contact,
            larger_on_tie: p.path.u_end >= p.path.u_start,
        }
    }

    /// F = ks (p - r) at the closest point r of the surface at angle `alpha`
    /// (docs/model.md §3; zero where unilateral and g > 0), Newton starting from `u_guess`.
    pub fn at(&self, tip: Vector2<f64>, alpha: f64, u_guess: f64) -> ContactState {
        let closest = self.surface.closest_point(tip, alpha, u_guess, self.larger_on_tie);
        ContactState { closest, force: contact_force(tip, &closest, self.stiffness, self.contact) }
    }
}

/// The generalized forces Q of docs/model.md §11, written into `q` (d values).
///
/// Motor 1 acts on link 1 against the base, motor 2 between link 1 and hub 2, which
/// turns with theta2 + w'(0): virtual work u1 d theta1 + u2 d(theta2 + w'(0) - theta1).
/// The tip p = l1 e1 + l2 e2 does not move with eta, so the force -F the surface
/// applies to it works on the angles only, through J^T = [l1 e1perp, l2 e2perp]^T:
///
/// Q = (u1 - u2 - l1 e1perp . F, u2 - l2 e2perp . F, u2 phi_j'(0)).
pub fn generalized_forces(
    arm: &Arm,
    e: [Vector2<f64>; 2],
    torque: [f64; 2],
    force: Vector2<f64>,
    slope_root: &[f64],
    q: &mut [f64],
) {
    let perp = |v: Vector2<f64>| Vector2::new(-v.y, v.x);
    let [u1, u2] = torque;
    q[0] = u1 - u2 - arm.l1 * perp(e[0]).dot(&force);
    q[1] = u2 - arm.l2 * perp(e[1]).dot(&force);
    for (qj, g) in q[2..].iter_mut().zip(slope_root) {
        *qj = u2 * g;
    }
}
