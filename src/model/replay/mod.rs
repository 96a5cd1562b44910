//! The replay (docs/model.md §11): do the computed torques do what they claim?
//!
//! The motor torques of the inverse dynamics drive an independent forward model of the
//! same arm, and the replay reports how far its tip strays from the plan. The forward
//! model is the full Lagrangian of the arm with link 2 in a Ritz basis of n sines plus
//! the shifting functions h and q ([`lagrangian`]), driven by the not-a-knot spline of
//! the sampled torques and the contact spring at the replayed tip ([`forces`]), and
//! integrated by Radau IIA of order 5 with step-size control ([`integrator`]).
//!
//! The entry point takes explicit inputs (the run's params and what the inverse
//! dynamics computed) so that it knows nothing of how they were obtained.

pub mod arm;
pub mod forces;
pub mod integrator;
pub mod lagrangian;
pub mod spline;

use nalgebra::Vector2;
use serde::Serialize;

use crate::model::error::FlexError;
use crate::model::params::Params;
use crate::model::results::ReplaySeries;
use crate::model::validate::validate;

use arm::ForwardArm;
use forces::MotorTorques;
use integrator::{Control, Failure, Radau5, Stats};
use lagrangian::Lagrangian;

/// The replay ends where the tip is more than this far from its planned position, m
/// (docs/model.md §11, "Stop").
pub const STOP_DISTANCE_M: f64 = 0.1;

/// The integrator may take at most this many steps per time sample (plus 5000) before
/// the replay is refused: a budget that keeps a forward model ringing far faster than
/// the samples from running for minutes. The replays of section 11 need one to five.
pub const STEPS_PER_SAMPLE: usize = 50;

/// The integrator's default local error tolerance, m (see [`Settings::tolerance_m`]).
pub const DEFAULT_TOLERANCE_M: f64 = 1e-8;

/// Inputs of one replay: the run's params and what the inverse dynamics computed.
#[derive(Debug, Clone, Copy)]
pub struct ReplayInput<'a> {
    /// The run's params (arm, beam, payload, surface, contact law, modes).
    pub params: &'a Params,
    /// Sample times t_i, strictly increasing, at least four (may extend past T: the hold), s.
    pub t: &'a [f64],
    /// Motor 1 torque u1 = tau1 + tau2 to replay at each sample, N m.
    pub u1: &'a [f64],
    /// Motor 2 torque u2 = tau2 to replay at each sample, N m.
    pub u2: &'a [f64],
    /// Planned (theta1, theta2) at t_0, rad.
    pub theta0: [f64; 2],
    /// Planned (theta1-dot, theta2-dot) at t_0, rad/s.
    pub rate0: [f64; 2],
    /// Planned tip position l1 e1 + l2 e2 at each sample, m.
    pub plan_tip: &'a [[f64; 2]],
    /// The inverse dynamics' normal force fn at each sample, N.
    pub fn_plan: &'a [f64],
    /// f(0), p_tip(0) (1/m) and f-dot(0), p_tip-dot(0) (1/(m s)) of the inverse dynamics
    /// (docs/model.md §6 to §8): the beam starts as the inverse dynamics starts it.
    pub beam0: [f64; 4],
}

/// How accurately to integrate, and where to stop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Local error tolerance per step, m: the error of each step, measured as a
    /// displacement of the tip ((l1 + l2) times the angle error) or of the beam
    /// (|phi_j|max times the coordinate error), with velocity errors weighted as they
    /// grow into displacements (see [`error_scales`]), must be below it in RMS.
    pub tolerance_m: f64,
    /// Largest step, s; `None`: the sample interval.
    pub max_step_s: Option<f64>,
    /// The replay stops after the first sample where the tip is farther than this
    /// from the plan, m ([`STOP_DISTANCE_M`], docs/model.md §11; infinite: never).
    pub stop_distance_m: f64,
}

impl Default for Settings {
    fn default() -> Self {
        Settings { tolerance_m: DEFAULT_TOLERANCE_M, max_step_s: None, stop_distance_m: STOP_DISTANCE_M }
    }
}

/// What the replay found: the replayed motion on the time grid up to the stop, and
/// the diagnostics of docs/model.md §11.
///
/// Serialises as the `replay` object of docs/model.md §11 (t, theta1, theta2, tip_x,
/// tip_y, fn); the scalar diagnostics and the full state are for the caller to place.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReplayOutput {
    /// The replayed motion: t, theta1, theta2, tip_x, tip_y, fn up to and including
    /// the stop (read through `Deref`, as `out.tip_x`).
    #[serde(flatten)]
    pub series: ReplaySeries,
    /// |p_replay - p_plan| at each sample, m.
    #[serde(skip)]
    pub tip_deviation: Vec<f64>,
    /// Replayed theta1-dot, rad/s.
    #[serde(skip)]
    pub rate1: Vec<f64>,
    /// Replayed theta2-dot, rad/s.
    #[serde(skip)]
    pub rate2: Vec<f64>,
    /// Replayed beam coordinates eta_1..eta_m at each sample (sines in m, h and q in 1/m).
    #[serde(skip)]
    pub eta: Vec<Vec<f64>>,
    /// Their rates.
    #[serde(skip)]
    pub eta_rate: Vec<Vec<f64>>,
    /// `replay_tip_error`: max over the samples of |p_replay - p_plan|, m.
    #[serde(skip)]
    pub tip_error: f64,
    /// `replay_force_error`: max |fn_replay - fn| / max |fn| over the samples; `None` if max |fn| = 0.
    #[serde(skip)]
    pub force_error: Option<f64>,
    /// `replay_stopped_at`: the first sample time where the tip is more than
    /// [`STOP_DISTANCE_M`] (or the chosen stop distance) from the plan, s; `None` if it never is.
    #[serde(skip)]
    pub stopped_at: Option<f64>,
    /// The integrator's counters.
    #[serde(skip)]
    pub stats: Stats,
}

impl std::ops::Deref for ReplayOutput {
    type Target = ReplaySeries;

    /// The replayed series, so that `out.tip_x` reads one.
    fn deref(&self) -> &ReplaySeries {
        &self.series
    }
}

impl std::ops::DerefMut for ReplayOutput {
    fn deref_mut(&mut self) -> &mut ReplaySeries {
        &mut self.series
    }
}

/// Replays the torques with the default [`Settings`].
pub fn replay(input: &ReplayInput) -> Result<ReplayOutput, FlexError> {
    replay_with(input, &Settings::default())
}

/// Replays the torques (docs/model.md §11): integrates the forward model from the
/// planned state at t_0, with the beam as the inverse dynamics starts it,
/// eta = (0, .., 0, f(0), p_tip(0)), eta-dot = (0, .., 0, f-dot(0), p_tip-dot(0)),
/// over the whole grid, and stops after the first sample where the tip is more than
/// 0.1 m from the plan.
///
/// Refuses (never panics, never returns a non-finite number) invalid params,
/// inconsistent inputs, and a forward model the integrator cannot follow.
pub fn replay_with(input: &ReplayInput, settings: &Settings) -> Result<ReplayOutput, FlexError> {
    let p = input.params;
    validate(p)?;
    check_input(input, settings)?;
    let t = input.t;
    let model = Lagrangian::new(p);
    let torques =
        MotorTorques::new(t, input.u1, input.u2).ok_or_else(|| refusal("the torques cannot be splined", t[0]))?;
    let d = model.dim();
    let n = p.modes;
    let mut x = vec![0.0; d];
    let mut v = vec![0.0; d];
    x[..2].copy_from_slice(&input.theta0);
    v[..2].copy_from_slice(&input.rate0);
    x[2 + n] = input.beam0[0];
    x[3 + n] = input.beam0[1];
    v[2 + n] = input.beam0[2];
    v[3 + n] = input.beam0[3];

    let mut arm = ForwardArm::new(p, &model, &torques);
    let mut out = Recorder::with_capacity(t.len());
    let mut deviation = out.record(&mut arm, t[0], &x, &v, input.plan_tip[0]);
    let span = t[t.len() - 1] - t[0];
    let control = Control {
        scale: error_scales(p, span, settings.tolerance_m),
        max_step: settings.max_step_s.unwrap_or(f64::INFINITY),
        min_step: 1e-10 * span,
        max_steps: STEPS_PER_SAMPLE * t.len() + 5_000,
        // RADAU5's defaults: FNEWT at its cap, THET.
        newton_tol: 0.03,
        jacobian_reuse: 0.001,
    };
    let mut radau = Radau5::new(d, control, t[1] - t[0]);
    let stop = settings.stop_distance_m;
    let mut stopped_at = (deviation > stop).then_some(t[0]);
    for i in 0..t.len() - 1 {
        if stopped_at.is_some() {
            break;
        }
        arm.set_interval(i);
        radau.advance(&mut arm, t[i], t[i + 1], &mut x, &mut v).map_err(|f| failure(f, span))?;
        deviation = out.record(&mut arm, t[i + 1], &x, &v, input.plan_tip[i + 1]);
        if deviation > stop {
            stopped_at = Some(t[i + 1]);
        }
    }
    out.finish(input.fn_plan, stopped_at, radau.stats())
}

/// The error weights of the 2 d components (x, then x-dot) for a local tolerance
/// `tol` (m) over a replay of `span` seconds:
///
/// - theta_j: tol / (l1 + l2), the angle that moves the tip by tol;
/// - sine coordinates (m): tol; h and q coordinates (1/m): tol / (l2^2 / 16), since
///   max |h| = 0.057 l2^2 and max |q| = 0.064 l2^2;
/// - theta-dot_j: the angle weight / span, since a rate error grows into an angle
///   error over the rest of the run;
/// - eta-dot_j: the coordinate weight times omega_1 = (pi / l2)^2 sqrt(EI / rho2) (docs/model.md
///   §6, eq. 12), since a beam rate error is an oscillation of amplitude
///   rate / omega. (The forward model's slowest beam mode, hub 2 turning against the
///   beam, is slower, 5 rad/s at the defaults against 53; the halving checks of the
///   tests show that the weights hold the tip error where they should.)
pub fn error_scales(p: &Params, span: f64, tol: f64) -> Vec<f64> {
    let n = p.modes;
    let d = n + 4;
    let angle = tol / (p.l1 + p.l2);
    let beta = std::f64::consts::PI / p.l2;
    let omega1 = beta * beta * libm::sqrt(p.ei2 / p.rho2);
    let mut scale = vec![0.0; 2 * d];
    for (k, s) in scale[..d].iter_mut().enumerate() {
        *s = match k {
            0 | 1 => angle,
            k if k < 2 + n => tol,
            _ => tol / (p.l2 * p.l2 / 16.0),
        };
    }
    for k in 0..d {
        scale[d + k] = if k < 2 { scale[k] / span } else { scale[k] * omega1 };
    }
    scale
}

/// A refusal of the replay's inputs or integration.
fn refusal(reason: &str, t: f64) -> FlexError {
    FlexError::Replay { reason: reason.to_string(), t, param: "replay".to_string() }
}

fn failure(f: Failure, span: f64) -> FlexError {
    match f {
        Failure::StepTooSmall { t } => refusal(
            &format!(
                "the integrator's step fell below {:.1e} s, the forward model is too stiff or violent to follow",
                1e-10 * span
            ),
            t,
        ),
        Failure::TooManySteps { t, steps } => FlexError::Replay {
            reason: format!(
                "the integrator needed more than {steps} steps ({STEPS_PER_SAMPLE} per time sample), the beam rings too fast for this time grid"
            ),
            t,
            param: "steps".to_string(),
        },
        Failure::Model { t, reason } => refusal(reason, t),
    }
}

/// Checks the shapes and values of the inputs.
fn check_input(input: &ReplayInput, settings: &Settings) -> Result<(), FlexError> {
    let t = input.t;
    let count = t.len();
    if count < 4 {
        return Err(refusal(&format!("it needs at least 4 samples, got {count}"), 0.0));
    }
    let lengths = [
        ("u1", input.u1.len()),
        ("u2", input.u2.len()),
        ("plan_tip", input.plan_tip.len()),
        ("fn", input.fn_plan.len()),
    ];
    if let Some((name, len)) = lengths.iter().find(|(_, len)| *len != count) {
        return Err(refusal(&format!("{name} has {len} samples but t has {count}"), t[0]));
    }
    let values = t
        .iter()
        .chain(input.u1)
        .chain(input.u2)
        .chain(input.fn_plan)
        .chain(input.plan_tip.iter().flatten())
        .chain(&input.theta0)
        .chain(&input.rate0)
        .chain(&input.beam0);
    if !values.into_iter().all(|v| v.is_finite()) {
        return Err(refusal("an input is not a finite number", t[0]));
    }
    if t.windows(2).any(|w| w[1] <= w[0]) {
        return Err(refusal("the sample times do not increase", t[0]));
    }
    let positive = |v: f64| v > 0.0 && v.is_finite();
    if !positive(settings.tolerance_m) || settings.max_step_s.is_some_and(|h| !positive(h)) {
        return Err(refusal("the integrator's tolerance and largest step must be positive", t[0]));
    }
    if settings.stop_distance_m.is_nan() || settings.stop_distance_m < 0.0 {
        return Err(refusal("the stop distance must be zero or more", t[0]));
    }
    Ok(())
}

/// The output series as they are recorded.
struct Recorder {
    out: ReplayOutput,
}

impl Recorder {
    fn with_capacity(n: usize) -> Self {
        let v = || Vec::with_capacity(n);
        Recorder {
            out: ReplayOutput {
                series: ReplaySeries { t: v(), theta1: v(), theta2: v(), tip_x: v(), tip_y: v(), f_normal: v() },
                tip_deviation: v(),
                rate1: v(),
                rate2: v(),
                eta: Vec::with_capacity(n),
                eta_rate: Vec::with_capacity(n),
                tip_error: 0.0,
                force_error: None,
                stopped_at: None,
                stats: Stats::default(),
            },
        }
    }

    /// Records the state at sample time t and returns |p_replay - p_plan|.
    fn record(&mut self, arm: &mut ForwardArm, t: f64, x: &[f64], v: &[f64], plan: [f64; 2]) -> f64 {
        let tip = arm.tip(x);
        let contact = arm.settle_contact(t, x);
        let deviation = (tip - Vector2::new(plan[0], plan[1])).norm();
        let o = &mut self.out;
        o.t.push(t);
        o.theta1.push(x[0]);
        o.theta2.push(x[1]);
        o.tip_x.push(tip.x);
        o.tip_y.push(tip.y);
        o.f_normal.push(contact.normal_force());
        o.tip_deviation.push(deviation);
        o.rate1.push(v[0]);
        o.rate2.push(v[1]);
        o.eta.push(x[2..].to_vec());
        o.eta_rate.push(v[2..].to_vec());
        deviation
    }

    /// The diagnostics over the recorded samples, and the finiteness guard.
    fn finish(mut self, fn_plan: &[f64], stopped_at: Option<f64>, stats: Stats) -> Result<ReplayOutput, FlexError> {
        let o = &mut self.out;
        let count = o.t.len();
        o.tip_error = o.tip_deviation.iter().fold(0.0f64, |m, v| m.max(*v));
        let peak = fn_plan[..count].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let miss = o.f_normal.iter().zip(fn_plan).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        o.force_error = (peak > 0.0).then(|| miss / peak);
        o.stopped_at = stopped_at;
        o.stats = stats;
        let series = [&o.theta1, &o.theta2, &o.tip_x, &o.tip_y, &o.f_normal, &o.rate1, &o.rate2];
        let rows = o.eta.iter().chain(&o.eta_rate);
        let bad = series
            .iter()
            .map(|s| s.as_slice())
            .chain(rows.map(|r| r.as_slice()))
            .any(|s| s.iter().any(|v| !v.is_finite()));
        if bad || !o.tip_error.is_finite() || o.force_error.is_some_and(|e| !e.is_finite()) {
            let i = (0..count)
                .find(|&i| !(o.theta1[i].is_finite() && o.theta2[i].is_finite() && o.f_normal[i].is_finite()))
                .unwrap_or(count - 1);
            return Err(FlexError::NonFinite { what: "replay".to_string(), t: o.t[i], param: "replay".to_string() });
        }
        Ok(self.out)
    }
}
