//! Motion planning (docs/model.md §4): theta1(t), theta2(t) and the surface angle
//! alpha(t) at every time sample, in the "joint", "task" or "track" mode.

use nalgebra::Vector2;

use crate::model::error::FlexError;
use crate::model::kinematics::{wrap_pi, Arm, JointState};
use crate::model::params::{Params, Planning};
use crate::model::profiles::{joint_shape, surface_shape, Motion};
use crate::model::surface::Surface;
use crate::model::validate::hold_steps;

/// Below this |sin(theta2 - theta1)| a task-space path is refused as singular.
pub const SINGULAR_SIN: f64 = 1e-3;

/// The prescribed motion at every sample t_i = i T / steps, i = 0..steps + N_d: the
/// motion and then the hold (docs/model.md §10.1).
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// Sample times, s.
    pub t: Vec<f64>,
    /// Joint angles, rates and accelerations.
    pub joints: Vec<JointState>,
    /// Surface angle alpha(t), with rate and acceleration.
    pub alpha: Vec<Motion>,
    /// The index of the sample at t = T, where the motion stops (= steps).
    pub stop: usize,
}

/// The surface angle alpha(t) = alpha_start + (alpha_end - alpha_start) Q(t/T)
/// during the motion (docs/model.md §4).
pub fn surface_angle(p: &Params, t: f64) -> Motion {
    let shape = surface_shape(p.surface.profile, t / p.duration, p.gaussian_sigma);
    Motion::from_shape(shape, p.surface.alpha_start, p.surface.alpha_end, p.duration)
}

/// The surface angle at any time, the hold included: after T it stays at alpha(T),
/// still (docs/model.md §10.1).
pub fn held_surface_angle(p: &Params, t: f64) -> Motion {
    if t > p.duration {
        Motion { pos: surface_angle(p, p.duration).pos, vel: 0.0, acc: 0.0 }
    } else {
        surface_angle(p, t)
    }
}

/// sigma = t/T for the payload's growth, held at 1 after the motion: m3 = m3(T) in
/// the hold (docs/model.md §10.1).
pub fn held_sigma(p: &Params, t: f64) -> f64 {
    if t > p.duration {
        1.0
    } else {
        t / p.duration
    }
}

/// Plans the whole motion and the hold after it, or says which planned point cannot
/// be reached.
///
/// The hold is decided by the sample index (i > steps), not by comparing t_i with T,
/// which rounding could put on either side at i = steps.
pub fn plan(p: &Params) -> Result<Trajectory, FlexError> {
    let dt = p.duration / p.steps as f64;
    let samples = p.steps + hold_steps(p) + 1;
    let t: Vec<f64> = (0..samples).map(|i| i as f64 * dt).collect();
    let motion = &t[..=p.steps];
    let mut alpha: Vec<Motion> = motion.iter().map(|&ti| surface_angle(p, ti)).collect();
    let mut joints = match p.planning {
        Planning::Joint => plan_joint(p, motion)?,
        Planning::Task | Planning::Track => plan_task(p, motion, &alpha)?,
    };
    // The hold: the arm and the surface stay where the motion ended, still.
    let end = alpha[p.steps];
    alpha.resize(samples, Motion { pos: end.pos, vel: 0.0, acc: 0.0 });
    let last = joints[p.steps];
    joints.resize(samples, JointState { theta: last.theta, rate: Vector2::zeros(), accel: Vector2::zeros() });
    Ok(Trajectory { t, joints, alpha, stop: p.steps })
}

/// The arm of the params.
fn arm(p: &Params) -> Arm {
    Arm { l1: p.l1, l2: p.l2 }
}

/// The planned tip point at surface coordinate u, depth d inside the *stationary*
/// surface: q = S0(u) - d n_hat0(u).
pub fn planned_point(p: &Params, u: f64) -> Vector2<f64> {
    let surface = Surface::new(&p.surface);
    surface.offset_motion([u, 0.0, 0.0], [p.surface.alpha_start, 0.0, 0.0], p.path.preload_depth).pos
}

fn unreachable(p: &Params, param: &str, which: String, at: Vector2<f64>) -> FlexError {
    let (min, max) = arm(p).reach();
    FlexError::Unreachable { param: param.to_string(), which, x: at.x, y: at.y, min, max }
}

/// "joint" (the paper): joint-space interpolation between the inverse kinematics of
/// the planned start and end points, theta_i(t) = theta_i(A) + (theta_i(B) - theta_i(A)) P(t/T).
fn plan_joint(p: &Params, t: &[f64]) -> Result<Vec<JointState>, FlexError> {
    let arm = arm(p);
    let end_angles = |u: f64, param: &str, which: &str| {
        let q = planned_point(p, u);
        arm.inverse(q, p.elbow).ok_or_else(|| unreachable(p, param, which.to_string(), q))
    };
    let start = end_angles(p.path.u_start, "path.u_start", "planned start point")?;
    let raw_end = end_angles(p.path.u_end, "path.u_end", "planned end point")?;
    // End angles within pi of the start angles (docs/model.md §8).
    let end = start + (raw_end - start).map(wrap_pi);
    Ok(t.iter()
        .map(|&ti| {
            let shape = joint_shape(p.joint_profile, ti / p.duration, p.gaussian_sigma);
            let m1 = Motion::from_shape(shape, start[0], end[0], p.duration);
            let m2 = Motion::from_shape(shape, start[1], end[1], p.duration);
            JointState {
                theta: Vector2::new(m1.pos, m2.pos),
                rate: Vector2::new(m1.vel, m2.vel),
                accel: Vector2::new(m1.acc, m2.acc),
            }
        })
        .collect())
}

/// "task" and "track": the tip follows the offset curve S(u(t)) - d n_hat(u(t)),
/// u(t) = u_start + (u_end - u_start) P(t/T), on the stationary surface ("task") or on
/// the moving one ("track"); angles by inverse kinematics, unwrapped along time, and
/// rates from the Jacobian.
fn plan_task(p: &Params, t: &[f64], alpha: &[Motion]) -> Result<Vec<JointState>, FlexError> {
    let arm = arm(p);
    let surface = Surface::new(&p.surface);
    let mut joints: Vec<JointState> = Vec::with_capacity(t.len());
    for (&ti, a) in t.iter().zip(alpha) {
        let shape = joint_shape(p.joint_profile, ti / p.duration, p.gaussian_sigma);
        let u = Motion::from_shape(shape, p.path.u_start, p.path.u_end, p.duration);
        let angle = match p.planning {
            Planning::Track => [a.pos, a.vel, a.acc],
            _ => [p.surface.alpha_start, 0.0, 0.0],
        };
        let target = surface.offset_motion([u.pos, u.vel, u.acc], angle, p.path.preload_depth);
        let Some(raw) = arm.inverse(target.pos, p.elbow) else {
            let param = blame_for_path(p, ti, u.pos);
            return Err(unreachable(p, param, format!("planned tip point at t = {ti:.3} s"), target.pos));
        };
        let theta = match joints.last() {
            Some(prev) => prev.theta + (raw - prev.theta).map(wrap_pi),
            None => raw,
        };
        let rel = theta[1] - theta[0];
        let state =
            if libm::sin(rel).abs() >= SINGULAR_SIN { arm.rates_for(theta, target.vel, target.acc) } else { None };
        let Some(state) = state else {
            let pose = if libm::cos(rel) > 0.0 { "stretched straight" } else { "folded back" };
            return Err(FlexError::Singular {
                param: blame_for_path(p, ti, u.pos).to_string(),
                t: ti,
                pose: pose.to_string(),
                sin_rel: libm::sin(rel),
            });
        };
        joints.push(state);
    }
    Ok(joints)
}

/// Which parameter to name for a bad point of a task-space path at time t: the start
/// coordinate at t = 0; in "track", the rotation if the same point on the stationary
/// surface is fine; otherwise the end coordinate.
fn blame_for_path(p: &Params, t: f64, u: f64) -> &'static str {
    if t == 0.0 {
        return "path.u_start";
    }
    let still = planned_point(p, u);
    let fine = arm(p).inverse(still, p.elbow).is_some_and(|th| libm::sin(th[1] - th[0]).abs() >= SINGULAR_SIN);
    if p.planning == Planning::Track && fine {
        "surface.alpha_end"
    } else {
        "path.u_end"
    }
}
