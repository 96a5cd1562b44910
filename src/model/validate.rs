//! Range checks on every parameter and the size budget, run before anything is
//! allocated (docs/model.md §2). The ranges are physical, not numerical, limits: wide
//! enough for any classroom experiment, narrow enough that no result overflows. They
//! are written once, in the parameter table ([`crate::model::spec::PARAMS`]).

use crate::model::error::FlexError;
use crate::model::params::Params;
use crate::model::spec::{Domain, MAX_SAMPLES_INTERVALS, PARAMS};

pub use crate::model::spec::{MAX_BEAM_POINTS, MAX_MODES, MAX_STEPS, MIN_STEPS};

/// The most numbers the outputs of one request may hold: one run, or every run of a
/// comparison together (docs/model.md §2, "Limits"). At 8 bytes a number this keeps
/// a run's memory well under 2 GB, natively and in the page's WebAssembly.
pub const OUTPUT_BUDGET: usize = 50_000_000;

/// The per-sample scalar series of every run (the columns of the CSV export).
pub const SCALAR_SERIES: usize = crate::model::results::COLUMNS.len();

/// The series the replay adds per sample (t, theta1, theta2, tip_x, tip_y, fn).
pub const REPLAY_SERIES: usize = 6;

/// Checks that every value is finite and inside its documented range, and that the
/// run fits the size budget.
///
/// Reachability of the planned path is checked by the planner, which knows the points.
pub fn validate(p: &Params) -> Result<(), FlexError> {
    for spec in PARAMS {
        match spec.domain {
            Domain::Real { min, max, get, .. } => {
                let value = get(p);
                if !(value.is_finite() && value >= min && value <= max) {
                    let unit = if spec.unit.is_empty() { String::new() } else { format!(" {}", spec.unit) };
                    return Err(FlexError::out_of_range(spec.key, shown(value), &format!("{min} to {max}{unit}")));
                }
            }
            Domain::Count { min, max, get, .. } => {
                let value = get(p);
                if !(min..=max).contains(&value) {
                    return Err(FlexError::out_of_range(spec.key, value, &format!("whole numbers {min} to {max}")));
                }
            }
            // The setter takes only the type's options: a choice is always one of them.
            Domain::Choice { .. } => {}
        }
    }
    let hold = hold_steps(p);
    if p.steps + hold > MAX_SAMPLES_INTERVALS {
        let longest = (MAX_SAMPLES_INTERVALS - p.steps) as f64 * p.duration / p.steps as f64;
        return Err(FlexError::out_of_range(
            "dwell",
            p.dwell,
            &format!(
                "0 to {longest:.3} s with steps = {} (the motion and the hold together have at most {MAX_SAMPLES_INTERVALS} time steps)",
                p.steps
            ),
        ));
    }
    check_budget(&[p])
}

/// A number for a message: as written in the input for everyday sizes, with an
/// exponent for the very large and very small (whose digits would fill lines).
pub(crate) fn shown(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-5..1e16).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        v.to_string()
    }
}

/// N_d = round(dwell steps / T), halves away from zero: the samples of the hold
/// (docs/model.md §10.1). Saturates for values `validate` refuses.
pub fn hold_steps(p: &Params) -> usize {
    let n = libm::round(p.dwell * p.steps as f64 / p.duration);
    if n.is_finite() && n > 0.0 {
        n.min(1e12) as usize
    } else {
        0
    }
}

/// The numbers the outputs of one run hold: samples x (beam_points + modes + the
/// scalar series), plus the replay's series when it runs.
pub fn output_numbers(p: &Params) -> usize {
    let samples = p.steps.saturating_add(hold_steps(p)).saturating_add(1);
    let per_sample = p.beam_points.saturating_add(p.modes).saturating_add(series_of(p));
    samples.saturating_mul(per_sample)
}

/// The scalar series of a run's outputs: the columns of docs/model.md §8, and the
/// replay's when it runs.
fn series_of(p: &Params) -> usize {
    SCALAR_SERIES + if p.replay == crate::model::params::Replay::None { 0 } else { REPLAY_SERIES }
}

/// Refuses a request (one run, or the runs of a comparison together) whose outputs
/// would hold more than [`OUTPUT_BUDGET`] numbers, naming what to lower.
pub fn check_budget(runs: &[&Params]) -> Result<(), FlexError> {
    let numbers = runs.iter().fold(0usize, |sum, p| sum.saturating_add(output_numbers(p)));
    if numbers <= OUTPUT_BUDGET {
        return Ok(());
    }
    let first = runs[0];
    let series = series_of(first);
    let param = if first.beam_points > first.modes + series { "beam_points" } else { "steps" };
    let what = if runs.len() > 1 {
        format!("{} runs of samples x (beam_points + modes + {series} series)", runs.len())
    } else {
        format!("samples x (beam_points + modes + {series} series)")
    };
    Err(FlexError::TooLarge {
        param: param.to_string(),
        numbers,
        what,
        limit: OUTPUT_BUDGET,
        lower: "steps, dwell, beam_points or modes".to_string(),
    })
}
