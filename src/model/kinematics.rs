//! Kinematics of the two-link arm in absolute angles (docs/model.md §1 to §5):
//! tip p = l1 e1 + l2 e2, e_i = (cos theta_i, sin theta_i), exact in the virtual link
//! frame whatever the beam deflection.

use nalgebra::{Matrix2, Vector2};

use crate::model::params::Elbow;

/// Joint angles with their rates and accelerations at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointState {
    /// (theta1, theta2), absolute, rad.
    pub theta: Vector2<f64>,
    /// Joint rates, rad/s.
    pub rate: Vector2<f64>,
    /// Joint accelerations, rad/s^2.
    pub accel: Vector2<f64>,
}

/// The link lengths of the arm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arm {
    /// Length of link 1, m.
    pub l1: f64,
    /// Chord length of link 2, m.
    pub l2: f64,
}

/// Unit vector e = (cos theta, sin theta).
pub fn unit(theta: f64) -> Vector2<f64> {
    Vector2::new(libm::cos(theta), libm::sin(theta))
}

/// Wraps an angle difference into [-pi, pi).
pub fn wrap_pi(angle: f64) -> f64 {
    use std::f64::consts::PI;
    (angle + PI).rem_euclid(2.0 * PI) - PI
}

/// The unit vectors e1, e2 of both links at one pose, computed once and shared by
/// the tip, Jacobian and acceleration (each would otherwise take its own sines).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frames {
    /// e1 = (cos theta1, sin theta1).
    pub e1: Vector2<f64>,
    /// e2 = (cos theta2, sin theta2).
    pub e2: Vector2<f64>,
}

/// The quarter turn of a unit vector: e_perp = (-e.y, e.x).
fn perp(e: Vector2<f64>) -> Vector2<f64> {
    Vector2::new(-e.y, e.x)
}

impl Frames {
    /// The frames of the absolute angles `theta`.
    pub fn new(theta: Vector2<f64>) -> Self {
        Frames { e1: unit(theta[0]), e2: unit(theta[1]) }
    }

    /// c = cos(theta2 - theta1) = e1 . e2.
    pub fn cos_rel(&self) -> f64 {
        self.e1.dot(&self.e2)
    }

    /// s = sin(theta2 - theta1) = e1 x e2.
    pub fn sin_rel(&self) -> f64 {
        self.e1.x * self.e2.y - self.e1.y * self.e2.x
    }
}

impl Arm {
    /// Innermost reach |l1 - l2| and outermost reach l1 + l2, m.
    pub fn reach(&self) -> (f64, f64) {
        ((self.l1 - self.l2).abs(), self.l1 + self.l2)
    }

    /// Tip position p = l1 e1 + l2 e2 from the link frames.
    pub fn tip_at(&self, f: &Frames) -> Vector2<f64> {
        self.l1 * f.e1 + self.l2 * f.e2
    }

    /// Jacobian dp/dtheta = [l1 e1_perp, l2 e2_perp] for absolute angles (docs/model.md §5).
    pub fn jacobian(&self, theta: Vector2<f64>) -> Matrix2<f64> {
        self.jacobian_at(&Frames::new(theta))
    }

    /// The Jacobian from the link frames.
    pub fn jacobian_at(&self, f: &Frames) -> Matrix2<f64> {
        Matrix2::from_columns(&[self.l1 * perp(f.e1), self.l2 * perp(f.e2)])
    }

    /// Tip acceleration p-ddot = J theta-ddot + J-dot theta-dot
    /// = sum_i l_i (theta_i-ddot e_i_perp - theta_i-dot^2 e_i), from the link frames of
    /// the pose `s.theta`.
    pub fn tip_acceleration_at(&self, f: &Frames, s: &JointState) -> Vector2<f64> {
        self.jacobian_at(f) * s.accel + self.centripetal(f, s)
    }

    /// J-dot theta-dot = -l1 theta1-dot^2 e1 - l2 theta2-dot^2 e2.
    fn centripetal(&self, f: &Frames, s: &JointState) -> Vector2<f64> {
        -self.l1 * s.rate[0] * s.rate[0] * f.e1 - self.l2 * s.rate[1] * s.rate[1] * f.e2
    }

    /// Inverse kinematics: the absolute angles that put the tip at `p` on the given
    /// elbow branch ("up": sin(theta2 - theta1) < 0), or `None` out of reach.
    pub fn inverse(&self, p: Vector2<f64>, elbow: Elbow) -> Option<Vector2<f64>> {
        let (l1, l2) = (self.l1, self.l2);
        let (min, max) = self.reach();
        let r = p.norm();
        let slack = 1e-12 * max;
        if !(r >= min - slack && r <= max + slack) {
            return None;
        }
        let cos_rel = ((r * r - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)).clamp(-1.0, 1.0);
        let rel = match elbow {
            Elbow::Up => -libm::acos(cos_rel),
            Elbow::Down => libm::acos(cos_rel),
        };
        let theta1 = libm::atan2(p.y, p.x) - libm::atan2(l2 * libm::sin(rel), l1 + l2 * libm::cos(rel));
        Some(Vector2::new(theta1, theta1 + rel))
    }

    /// Joint rates and accelerations for a prescribed tip motion:
    /// theta-dot = J^-1 p-dot, theta-ddot = J^-1 (p-ddot - J-dot theta-dot)
    /// (docs/model.md §4). `None` where J is singular.
    pub fn rates_for(&self, theta: Vector2<f64>, vel: Vector2<f64>, acc: Vector2<f64>) -> Option<JointState> {
        let frames = Frames::new(theta);
        let inv = self.jacobian_at(&frames).try_inverse()?;
        let rate = inv * vel;
        let mut state = JointState { theta, rate, accel: Vector2::zeros() };
        state.accel = inv * (acc - self.centripetal(&frames, &state));
        Some(state)
    }
}
