//! The figures the lesson texts quote: what is read off a run ([`Measure`]), how it is
//! rounded ([`Round`]) and the run it is read off ([`Quote`]), so that the text and the
//! test that recomputes it share one source.

use crate::model::{simulate, FlexError, Params, Results};

/// A figure read off one run's results.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Measure {
    /// The largest deflection max |w| (docs/model.md §8), mm.
    MaxAbsW,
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
    /// The largest |tau1| over the motion (without the stop's sample when a hold
    /// follows, docs/model.md §6.1), N m.
    PeakTau1,
    /// The largest |tau2| over the motion, N m.
    PeakTau2,
    /// The largest |tau2 - tau2 rigid| over the motion, the flexible part of tau2, N m.
    PeakFlexTau2,
    /// How far the replayed tip strays from the plan (docs/model.md §11), mm.
    ReplayTipError,
    /// When the replayed arm leaves the plan (docs/model.md §11), s.
    ReplayStoppedAt,
    /// The relative change of the torques with one mode fewer (docs/model.md §10.4), %.
    ModeChange,
    /// The first natural frequency omega_1 / 2 pi (docs/model.md §6), Hz.
    FirstFrequency,
}

/// The largest |v|.
fn peak_abs(values: &[f64]) -> f64 {
    values.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

impl Measure {
    /// The unit the figure is quoted in.
    pub fn unit(self) -> &'static str {
        match self {
            Measure::MaxAbsW | Measure::ResidualVibration | Measure::ReplayTipError => "mm",
            Measure::PeakFn | Measure::FnAtStart | Measure::FnAtEnd => "N",
            Measure::FnHalfRise | Measure::ReplayStoppedAt => "s",
            Measure::PeakTau1 | Measure::PeakTau2 | Measure::PeakFlexTau2 => "N m",
            Measure::ModeChange => "%",
            Measure::FirstFrequency => "Hz",
        }
    }

    /// The figure of a run in its unit, or `None` when the run has none (no hold, no
    /// replay, one mode, a replay that never left the plan).
    pub fn of(self, r: &Results) -> Option<f64> {
        let d = &r.diagnostics;
        let motion_end = r.params.steps.min(r.f_normal.len().saturating_sub(1));
        match self {
            Measure::MaxAbsW => Some(1e3 * d.max_abs_w),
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
            Measure::PeakTau1 => Some(peak_abs(r.motion(&r.tau1))),
            Measure::PeakTau2 => Some(peak_abs(r.motion(&r.tau2))),
            Measure::PeakFlexTau2 => {
                Some(r.motion(&r.tau2).iter().zip(&r.tau2_rigid).fold(0.0f64, |m, (a, b)| m.max((a - b).abs())))
            }
            Measure::ReplayTipError => d.replay.as_ref().map(|x| 1e3 * x.replay_tip_error),
            Measure::ReplayStoppedAt => d.replay.as_ref().and_then(|x| x.replay_stopped_at),
            Measure::ModeChange => d.mode_change.map(|c| 100.0 * c),
            Measure::FirstFrequency => r.omega.first().map(|w| w / (2.0 * std::f64::consts::PI)),
        }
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

/// A parameter setting as a link writes it: the dotted key and the value in the unit
/// of its control (degrees for angles), or an option's name.
pub type Setting = (&'static str, &'static str);

/// A figure a text quotes: the run (the text's base params with `with` on top), what
/// is read off it, how it is rounded, and the text it must round to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quote {
    /// The settings that differ from the text's base params.
    pub with: &'static [Setting],
    /// What is read off the run.
    pub measure: Measure,
    /// How it is rounded.
    pub round: Round,
    /// The text the text shows (the test recomputes it).
    pub quoted: &'static str,
}

/// A quote of `measure` at `with`, rounded by `round`, that reads `quoted`.
pub const fn quote(with: &'static [Setting], measure: Measure, round: Round, quoted: &'static str) -> Quote {
    Quote { with, measure, round, quoted }
}

impl Quote {
    /// The quoted text with its unit: "9.82 mm".
    pub fn shown(&self) -> String {
        match self.measure.unit() {
            "%" => format!("{} %", self.quoted),
            unit => format!("{} {unit}", self.quoted),
        }
    }

    /// Recomputes the figure on `base` with this quote's settings: its rounded text.
    pub fn recompute(&self, base: &Params) -> Result<String, FlexError> {
        let mut p = base.clone();
        super::apply(&mut p, self.with)?;
        let results = simulate(&p)?;
        let value = self.measure.of(&results).ok_or_else(|| FlexError::Request {
            param: "measure".to_string(),
            message: format!("{:?} is not defined for this run", self.measure),
        })?;
        Ok(self.round.text(value))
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
        assert_eq!(Round::Fixed(2).text(2.745_01), "2.75");
    }
}
