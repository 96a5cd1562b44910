//! The stop at t = T when a hold follows the motion (docs/model.md §6.1): the samples
//! every peak of the motion is taken over, what steps at the stop, the area of the
//! impulsive torque the model needs there, and the hold's free vibration from sample
//! N + 2 on (§10.2, §10.4).

use serde::Serialize;

use crate::model::params::{JointProfile, Params, SurfaceProfile};
use crate::model::results::Results;
use crate::model::validate::hold_steps;

/// The end (exclusive) of the motion's samples, over which every peak figure is taken
/// (docs/model.md §6.1, §10.6): i = 0..N-1 when a hold follows (the stop's sample left
/// out), every sample i = 0..N when none does. `samples` counts the whole grid.
pub fn motion_end(steps: usize, samples: usize) -> usize {
    if samples > steps + 1 {
        steps
    } else {
        samples
    }
}

impl Results {
    /// The end (exclusive) of the motion's samples of this run ([`motion_end`]).
    pub fn motion_end(&self) -> usize {
        motion_end(self.params.steps, self.t.len())
    }

    /// The motion's samples of a series of this run: without the stop's sample when
    /// a hold follows (docs/model.md §6.1).
    pub fn motion<'a>(&self, series: &'a [f64]) -> &'a [f64] {
        &series[..self.motion_end().min(series.len())]
    }
}

/// What steps at the stop of a motion followed by a hold, so that the torques hold an
/// impulse there (docs/model.md §6.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StopStep {
    /// The joint profile's jerk (sine, polynomial): f-dot steps, and f-ddot holds an
    /// impulse at sample N.
    Jerk,
    /// The joint profile's acceleration (Gaussian, P''(1) != 0): f itself steps, and
    /// f-ddot is a doublet on the samples N and N + 1.
    Acceleration,
    /// The surface's turning rate (the parabolic surface profile, Q'(1) = 2): the
    /// contact force's rate, so f-dot, steps.
    SurfaceRate,
}

impl StopStep {
    /// What steps at the stop of `p`'s motion; `None` where nothing does (the septic
    /// joint profile, whose jerk is zero at the end, on a surface that stops smoothly),
    /// or where the motion moves nothing.
    pub fn of(p: &Params) -> Option<StopStep> {
        let moves = p.path.u_start != p.path.u_end;
        let turns = p.surface.profile == SurfaceProfile::Parabolic && p.surface.alpha_start != p.surface.alpha_end;
        match p.joint_profile {
            JointProfile::Gaussian if moves => Some(StopStep::Acceleration),
            JointProfile::Sine | JointProfile::Polynomial if moves => Some(StopStep::Jerk),
            _ if turns && p.ks > 0.0 => Some(StopStep::SurfaceRate),
            _ => None,
        }
    }

    /// The samples from N on that the impulse occupies: 2 for the doublet, else 1.
    pub fn width(self) -> usize {
        match self {
            StopStep::Acceleration => 2,
            StopStep::Jerk | StopStep::SurfaceRate => 1,
        }
    }

    /// What steps, for a sentence: "the profile's jerk".
    pub fn what(self) -> &'static str {
        match self {
            StopStep::Acceleration => "the profile's acceleration",
            StopStep::Jerk => "the profile's jerk",
            StopStep::SurfaceRate => "the surface's turning rate",
        }
    }
}

/// The stop of a run with a hold: its sample N and what steps there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stop {
    /// The stop's sample, N = steps (t = T).
    pub index: usize,
    /// The time step, T / N, s.
    pub dt: f64,
    /// What steps there, if anything does.
    pub step: Option<StopStep>,
}

impl Stop {
    /// The stop of `p`'s motion, `None` when no hold follows it (N_d = 0).
    pub fn of_params(p: &Params) -> Option<Stop> {
        (hold_steps(p) > 0).then(|| Stop { index: p.steps, dt: p.duration / p.steps as f64, step: StopStep::of(p) })
    }

    /// The stop of a run, `None` when no hold of 2 samples or more follows its motion
    /// (a shorter one cannot show the doublet of a step in acceleration, whose second
    /// sample is the hold's first, nor the line after it).
    #[inline(never)]
    pub fn of(r: &Results) -> Option<Stop> {
        Stop::of_params(&r.params).filter(|s| r.t.len() > s.index + 2)
    }

    /// The area of the impulse at the stop in `x` (N m s for a torque): dt times the
    /// sum, over the samples it occupies, of x_i less the straight line between the
    /// samples either side. For one sample (a step in jerk) that is docs/model.md
    /// §6.1's dt (x(T) - (x(T - dt) + x(T + dt)) / 2); for the doublet of a step in
    /// acceleration, dt (x_N + x_{N+1} - x_{N-1} - x_{N+2}), its net area, which
    /// converges where the one-sample form grows as 1/dt. `None` where nothing steps
    /// or the series ends within the impulse.
    pub fn impulse(&self, x: &[f64]) -> Option<f64> {
        let width = self.step?.width();
        let n = self.index;
        let (before, after) = (*x.get(n.checked_sub(1)?)?, *x.get(n + width)?);
        let spike: f64 = x[n..n + width].iter().sum();
        Some(self.dt * (spike - 0.5 * width as f64 * (before + after)))
    }

    /// The largest |x| in the hold's free vibration, i = N + 2 onwards (docs/model.md
    /// §10.2: every modal load is zero there, so the stop's impulse and the doublet's
    /// second half are behind it); `None` for a hold of fewer than 2 samples.
    pub fn hold_peak(&self, x: &[f64]) -> Option<f64> {
        let free = x.get(self.index + 2..).filter(|v| !v.is_empty())?;
        Some(free.iter().fold(0.0f64, |m, v| m.max(v.abs())))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_motion_ends_before_the_stop_only_when_a_hold_follows() {
        assert_eq!(motion_end(4, 5), 5);
        assert_eq!(motion_end(4, 6), 4);
    }

    #[test]
    fn the_impulse_is_the_area_above_the_line_between_its_neighbours() {
        let jerk = Stop { index: 2, dt: 0.5, step: Some(StopStep::Jerk) };
        // 1, 2, [13], 4, 5: the line gives 3 at the stop, so the area is 0.5 (13 - 3).
        assert_eq!(jerk.impulse(&[1.0, 2.0, 13.0, 4.0, 5.0]), Some(5.0));
        assert_eq!(jerk.impulse(&[1.0, 2.0, 13.0]), None);
        let doublet = Stop { step: Some(StopStep::Acceleration), ..jerk };
        // 1, 2, [103, -95], 5: the line gives 3 and 4, so the area is 0.5 (100 - 99).
        assert_eq!(doublet.impulse(&[1.0, 2.0, 103.0, -95.0, 5.0]), Some(0.5));
        assert_eq!(Stop { step: None, ..jerk }.impulse(&[1.0, 2.0, 13.0, 4.0, 5.0]), None);
        assert_eq!(jerk.hold_peak(&[1.0, 2.0, 13.0, -40.0, -5.0, 3.0]), Some(5.0));
        assert_eq!(jerk.hold_peak(&[1.0, 2.0, 13.0, -40.0]), None);
    }
}
