//! What the lesson texts read off a run ([`Measure`]) and how a figure is rounded
//! ([`Round`]); `quote.rs` says which runs a quoted figure is read off.

use crate::model::params::Formulation;
use crate::model::stop::Stop;
use crate::model::{simulate, FlexError, Params, Results};

/// A figure read off one run's results (or, for [`Measure::FlexTau2ModeChange`], off
/// the run and the same run with one mode fewer).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Measure {
    /// The largest deflection max |w| (docs/model.md §8), mm.
    MaxAbsW,
    /// The largest deflection as a share of l2, max |w| / l2, %.
    MaxAbsWOverL2,
    /// When the largest |w| on the output grid occurs, s.
    MaxAbsWAt,
    /// The foreshortening of docs/model.md §10.7, mm.
    Foreshortening,
    /// The residual vibration in the hold (docs/model.md §10.2), mm.
    ResidualVibration,
    /// The largest normal contact force, N.
    PeakFn,
    /// The normal contact force at t = 0, N.
    FnAtStart,
    /// The normal contact force at the end of the motion (t = T), N.
    FnAtEnd,
    /// The time at which the normal force first reaches half of its rise from t = 0
    /// to t = T, s.
    FnHalfRise,
    /// How far the tip lies inside the surface at most, max(0, -gap), mm.
    PeakPenetration,
    /// The largest |tau1| over the motion (without the stop's sample when a hold
    /// follows, docs/model.md §6.1), N m.
    PeakTau1,
    /// The largest |tau2| over the motion, N m.
    PeakTau2,
    /// The largest |tau1 - tau1 rigid| over the motion, the flexible part of tau1, N m.
    PeakFlexTau1,
    /// The largest |tau2 - tau2 rigid| over the motion, the flexible part of tau2, N m.
    PeakFlexTau2,
    /// When the flexible part of tau2 is largest, s.
    PeakFlexTau2At,
    /// The flexible part of tau1 at its peak as a share of the peak |tau1|, %.
    FlexShareTau1,
    /// The flexible part of tau2 at its peak as a share of the peak |tau2|, %.
    FlexShareTau2,
    /// When the root moment of link 2 bends fastest in time: the largest
    /// |d²tau2_root/dt²| over the motion, with tau2_root = tau2_rigid - Ih2 theta2''
    /// (docs/model.md §6, "The end curvatures"), by central differences, s.
    RootMomentBendAt,
    /// The quasi-static estimate of hub 2's torque, Ih2 w''(0) with w'(0) = h'(0) f =
    /// l2 tau2_root / (3 EI), that is (Ih2 l2 / 3 EI) d²tau2_root/dt², at the peak of
    /// the flexible part of tau2, as a share of that peak, %.
    HubEstimateShare,
    /// The area of the stop's impulse in tau2 (docs/model.md §6.1), N m s; zero where
    /// nothing steps at the stop.
    StopImpulse,
    /// How far the replayed tip strays from the plan (docs/model.md §11), mm.
    ReplayTipError,
    /// When the replayed arm leaves the plan (docs/model.md §11), s.
    ReplayStoppedAt,
    /// The relative change of the torques with one mode fewer (docs/model.md §10.4), %.
    ModeChange,
    /// The change of tau2 with one mode fewer against its flexible part alone:
    /// max |tau2(n) - tau2(n - 1)| / max |tau2(n) - tau2 rigid| over the motion, from
    /// two runs, %.
    FlexTau2ModeChange,
    /// The first natural frequency omega_1 / 2 pi (docs/model.md §6), Hz.
    FirstFrequency,
    /// The first mode's period 2 pi / omega_1, s.
    FirstPeriod,
    /// How many periods of the first mode the motion spans, T omega_1 / 2 pi.
    PeriodsInMotion,
}

/// The largest |v|.
fn peak_abs(values: &[f64]) -> f64 {
    values.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// The index of the largest |v| (the first of equals).
fn argmax_abs(values: &[f64]) -> Option<usize> {
    (0..values.len()).reduce(|best, i| if values[i].abs() > values[best].abs() { i } else { best })
}

/// The flexible part of a joint's torque over the motion: tau - tau rigid.
fn flexible_part(r: &Results, tau: &[f64], rigid: &[f64]) -> Vec<f64> {
    r.motion(tau).iter().zip(rigid).map(|(a, b)| a - b).collect()
}

/// Hub 2's inertia where its torque does not pass through the beam's root, Ih2 =
/// hub2_factor I2 (docs/model.md §6, "The end curvatures"); zero in the paper's
/// formulation, whose root moment is the whole rigid torque.
fn hub2_inertia(p: &Params) -> f64 {
    match p.formulation {
        Formulation::Consistent => p.hub2_factor * p.rho2 * p.l2 * p.l2 * p.l2 / 3.0,
        Formulation::Paper => 0.0,
    }
}

/// The second time derivative of the root moment tau2_root = tau2_rigid - Ih2 theta2''
/// over the motion, by central differences: element i is at sample i + 1.
fn root_moment_bend(r: &Results) -> Vec<f64> {
    let p = &r.params;
    let hub2 = hub2_inertia(p);
    let root: Vec<f64> = r.motion(&r.tau2_rigid).iter().zip(&r.ddtheta2).map(|(t, a)| t - hub2 * a).collect();
    let dt = p.duration / p.steps as f64;
    root.windows(3).map(|w| (w[2] - 2.0 * w[1] + w[0]) / (dt * dt)).collect()
}

impl Measure {
    /// The unit the figure is quoted in.
    pub fn unit(self) -> &'static str {
        use Measure::*;
        match self {
            MaxAbsW | ResidualVibration | ReplayTipError | PeakPenetration | Foreshortening => "mm",
            PeakFn | FnAtStart | FnAtEnd => "N",
            FnHalfRise | ReplayStoppedAt | MaxAbsWAt | PeakFlexTau2At | RootMomentBendAt | FirstPeriod => "s",
            PeakTau1 | PeakTau2 | PeakFlexTau1 | PeakFlexTau2 => "N m",
            StopImpulse => "N m s",
            ModeChange | FlexTau2ModeChange | FlexShareTau1 | FlexShareTau2 | MaxAbsWOverL2 | HubEstimateShare => "%",
            FirstFrequency => "Hz",
            PeriodsInMotion => "",
        }
    }

    /// The figure of a run in its unit, or `None` when the run has none (no hold, no
    /// replay, one mode, a replay that never left the plan, a measure of two runs).
    pub fn of(self, r: &Results) -> Option<f64> {
        let d = &r.diagnostics;
        let motion_end = r.params.steps.min(r.f_normal.len().saturating_sub(1));
        let time_of = |values: &[f64]| argmax_abs(values).and_then(|i| r.t.get(i).copied());
        match self {
            Measure::MaxAbsW => Some(1e3 * d.max_abs_w),
            Measure::MaxAbsWOverL2 => Some(100.0 * d.max_abs_w_over_l2),
            Measure::MaxAbsWAt => {
                let largest: Vec<f64> = r.w.rows().map(peak_abs).collect();
                time_of(&largest)
            }
            Measure::Foreshortening => Some(1e3 * d.foreshortening),
            Measure::ResidualVibration => d.residual_vibration.map(|v| 1e3 * v),
            Measure::PeakFn => Some(r.f_normal.iter().fold(f64::NEG_INFINITY, |m, v| m.max(*v))),
            Measure::FnAtStart => r.f_normal.first().copied(),
            Measure::FnAtEnd => r.f_normal.get(motion_end).copied(),
            Measure::FnHalfRise => {
                let (first, last) = (*r.f_normal.first()?, *r.f_normal.get(motion_end)?);
                let target = 0.5 * (first + last);
                let rising = last > first;
                let at =
                    r.f_normal[..=motion_end].iter().position(|&f| if rising { f >= target } else { f <= target })?;
                r.t.get(at).copied()
            }
            Measure::PeakPenetration => Some(1e3 * d.peak_penetration),
            Measure::PeakTau1 => Some(peak_abs(r.motion(&r.tau1))),
            Measure::PeakTau2 => Some(peak_abs(r.motion(&r.tau2))),
            Measure::PeakFlexTau1 => Some(peak_abs(&flexible_part(r, &r.tau1, &r.tau1_rigid))),
            Measure::PeakFlexTau2 => Some(peak_abs(&flexible_part(r, &r.tau2, &r.tau2_rigid))),
            Measure::PeakFlexTau2At => time_of(&flexible_part(r, &r.tau2, &r.tau2_rigid)),
            Measure::FlexShareTau1 => {
                Some(100.0 * peak_abs(&flexible_part(r, &r.tau1, &r.tau1_rigid)) / peak_abs(r.motion(&r.tau1)))
            }
            Measure::FlexShareTau2 => {
                Some(100.0 * peak_abs(&flexible_part(r, &r.tau2, &r.tau2_rigid)) / peak_abs(r.motion(&r.tau2)))
            }
            Measure::RootMomentBendAt => argmax_abs(&root_moment_bend(r)).and_then(|i| r.t.get(i + 1).copied()),
            Measure::HubEstimateShare => {
                let flex = flexible_part(r, &r.tau2, &r.tau2_rigid);
                let at = argmax_abs(&flex)?;
                let bend = *root_moment_bend(r).get(at.checked_sub(1)?)?;
                let p = &r.params;
                Some(100.0 * hub2_inertia(p) * p.l2 / (3.0 * p.ei2) * bend / flex[at])
            }
            Measure::StopImpulse => Stop::of(r).map(|s| s.impulse(&r.tau2).unwrap_or(0.0)),
            Measure::ReplayTipError => d.replay.as_ref().map(|x| 1e3 * x.replay_tip_error),
            Measure::ReplayStoppedAt => d.replay.as_ref().and_then(|x| x.replay_stopped_at),
            Measure::ModeChange => d.mode_change.map(|c| 100.0 * c),
            Measure::FlexTau2ModeChange => None,
            Measure::FirstFrequency => r.omega.first().map(|w| w / (2.0 * std::f64::consts::PI)),
            Measure::FirstPeriod => r.omega.first().map(|w| 2.0 * std::f64::consts::PI / w),
            Measure::PeriodsInMotion => r.omega.first().map(|w| r.params.duration * w / (2.0 * std::f64::consts::PI)),
        }
    }

    /// The figure of the run of `p` (and, for [`Measure::FlexTau2ModeChange`], of the
    /// same run with one mode fewer), in its unit.
    pub fn of_params(self, p: &Params) -> Result<f64, FlexError> {
        let undefined = || FlexError::Request {
            param: "measure".to_string(),
            message: format!("{self:?} is not defined for this run"),
        };
        let r = simulate(p)?;
        if self != Measure::FlexTau2ModeChange {
            return self.of(&r).ok_or_else(undefined);
        }
        if p.modes < 2 {
            return Err(undefined());
        }
        let fewer = simulate(&Params { modes: p.modes - 1, ..p.clone() })?;
        let change = peak_abs(&r.motion(&r.tau2).iter().zip(&fewer.tau2).map(|(a, b)| a - b).collect::<Vec<_>>());
        Ok(100.0 * change / peak_abs(&flexible_part(&r, &r.tau2, &r.tau2_rigid)))
    }
}

/// How a quoted figure is rounded.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Round {
    /// Significant digits, the shortest form: 3 gives 0.0085, 10.6, 1.21.
    Sig(u32),
    /// Digits after the decimal point: 2 gives 2.74.
    Fixed(usize),
}

impl Round {
    /// The text of a value rounded so.
    pub fn text(self, value: f64) -> String {
        match self {
            Round::Fixed(decimals) => format!("{value:.decimals$}"),
            Round::Sig(digits) => {
                if value == 0.0 || !value.is_finite() {
                    return format!("{value}");
                }
                let exponent = libm::floor(libm::log10(value.abs())) as i32;
                let decimals = (digits as i32 - 1 - exponent).max(0) as usize;
                let text = format!("{value:.decimals$}");
                // Rounding up can add a digit (9.996 -> 10.00): round again at the new exponent.
                let rounded: f64 = text.parse().unwrap_or(value);
                let exponent2 = libm::floor(libm::log10(rounded.abs())) as i32;
                let decimals = (digits as i32 - 1 - exponent2).max(0) as usize;
                format!("{rounded:.decimals$}")
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Round;

    #[test]
    fn significant_digits_keep_the_shortest_form() {
        assert_eq!(Round::Sig(3).text(0.008_512), "0.00851");
        assert_eq!(Round::Sig(3).text(10.62), "10.6");
        assert_eq!(Round::Sig(3).text(1.2149), "1.21");
        assert_eq!(Round::Sig(3).text(9.996), "10.0");
        assert_eq!(Round::Sig(2).text(123.0), "123");
        assert_eq!(Round::Sig(3).text(-0.10051), "-0.101");
        assert_eq!(Round::Fixed(2).text(2.745_01), "2.75");
    }
}
