//! Sweeps (docs/model.md §10.6): one run per value of one numeric parameter, each
//! reduced to a row of whole-run figures.

use serde::{Deserialize, Serialize};

use crate::model::error::FlexError;
use crate::model::params::{Params, Replay};
use crate::model::simulate::simulate;
use crate::model::spec::{self, Domain, ParamSpec};
#[cfg(feature = "parallel")]
use crate::model::validate::{output_numbers, OUTPUT_BUDGET};

pub use crate::model::sweep_row::{Figure, SweepRow, SWEEP_COLUMNS, SWEEP_FIGURES};

/// Fewest values of a sweep.
pub const MIN_SWEEP_POINTS: usize = 2;
/// Most values of a sweep.
pub const MAX_SWEEP_POINTS: usize = 1001;

/// What to sweep: `key` from `from` to `to` in `n` values, linearly or logarithmically.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepRequest {
    /// The dotted key of a numeric parameter.
    pub key: String,
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of values, both ends included.
    pub n: usize,
    /// Logarithmic spacing.
    pub log: bool,
}

fn request_error(param: &str, message: String) -> FlexError {
    FlexError::Request { param: param.to_string(), message }
}

/// The numeric parameters' keys, for messages.
fn numeric_keys() -> String {
    spec::PARAMS.iter().filter(|s| s.is_numeric()).map(|s| s.key).collect::<Vec<_>>().join(", ")
}

/// Checks a sweep request and gives the parameter's row of the table and the values
/// to run, before anything runs: v_i = A + (B - A) i / (n - 1), or A (B / A)^(i / (n - 1))
/// with `log`, A and B included exactly, whole numbers rounded for a count.
pub fn sweep_values(req: &SweepRequest) -> Result<(&'static ParamSpec, Vec<f64>), FlexError> {
    let shown = crate::model::choice::cut(&req.key);
    let spec = spec::find(&req.key).ok_or_else(|| {
        request_error("param", format!("`{shown}` is not a parameter; numeric parameters: {}", numeric_keys()))
    })?;
    if let Domain::Choice { .. } = spec.domain {
        return Err(request_error(
            "param",
            format!("`{shown}` is a choice, not a number; numeric parameters: {}", numeric_keys()),
        ));
    }
    if !(MIN_SWEEP_POINTS..=MAX_SWEEP_POINTS).contains(&req.n) {
        return Err(request_error(
            "n",
            format!("{} values: allowed whole numbers {MIN_SWEEP_POINTS} to {MAX_SWEEP_POINTS}", req.n),
        ));
    }
    for (name, v) in [("from", req.from), ("to", req.to)] {
        if !v.is_finite() {
            return Err(request_error(name, format!("{v} is not a finite number")));
        }
    }
    if req.from == req.to {
        return Err(request_error("to", format!("the sweep must span a range, but from = to = {}", req.from)));
    }
    if req.log && (req.from <= 0.0 || req.to <= 0.0) {
        return Err(request_error(
            "log",
            format!("logarithmic spacing needs both ends above 0 (from = {}, to = {})", req.from, req.to),
        ));
    }
    let last = (req.n - 1) as f64;
    let mut probe = Params::default();
    let values = (0..req.n)
        .map(|i| {
            let v = if i == 0 {
                req.from
            } else if i == req.n - 1 {
                req.to
            } else {
                spaced(req.from, req.to, i as f64 / last, req.log)
            };
            spec.set_number(&mut probe, v).unwrap_or(v)
        })
        .collect();
    Ok((spec, values))
}

/// The value a fraction `s` of the way from `a` to `b` (docs/model.md §10.6):
/// a + (b - a) s, or a (b / a)^s for log spacing. Where b - a or b / a leaves the
/// finite normal numbers (ends near the largest number, or ratios beyond it or below
/// the smallest normal one), the same value by a form that cannot overflow or
/// underflow: a (1 - s) + b s, or exp(ln a + s (ln b - ln a)).
fn spaced(a: f64, b: f64, s: f64, log: bool) -> f64 {
    if log {
        let ratio = b / a;
        if ratio.is_normal() {
            a * libm::pow(ratio, s)
        } else {
            libm::exp(libm::log(a) + s * (libm::log(b) - libm::log(a)))
        }
    } else {
        let span = b - a;
        if span.is_finite() {
            a + span * s
        } else {
            a * (1.0 - s) + b * s
        }
    }
}

/// One run of a sweep: `base` with the parameter of `spec` at `value`.
pub fn sweep_row(base: &Params, spec: &ParamSpec, value: f64) -> SweepRow {
    let mut p = base.clone();
    let used = spec.set_number(&mut p, value).unwrap_or(value);
    match simulate(&p) {
        Ok(r) => SweepRow::of(used, &r),
        Err(e) => SweepRow::refused(used, &e, base.replay != Replay::None),
    }
}

/// Runs a whole sweep (docs/model.md §10.6): the request is checked first; a refused
/// value gives its row with the error and the sweep goes on. With the `parallel`
/// feature the runs use every core, but the runs held at once stay within one run's
/// output budget together (in batches, one after another); the rows are the same
/// whatever the thread count.
pub fn sweep(base: &Params, req: &SweepRequest) -> Result<Vec<SweepRow>, FlexError> {
    sweep_with_progress(base, req, || {})
}

/// As [`sweep`], calling `done` after each run (from any thread).
pub fn sweep_with_progress(
    base: &Params,
    req: &SweepRequest,
    done: impl Fn() + Sync,
) -> Result<Vec<SweepRow>, FlexError> {
    let (spec, values) = sweep_values(req)?;
    let run = |v: &f64| {
        let row = sweep_row(base, spec, *v);
        done();
        row
    };
    #[cfg(feature = "parallel")]
    {
        use rayon::prelude::*;
        let mut rows = Vec::with_capacity(values.len());
        for batch in batches(base, spec, &values) {
            rows.par_extend(batch.par_iter().map(run));
        }
        Ok(rows)
    }
    #[cfg(not(feature = "parallel"))]
    {
        Ok(values.iter().map(run).collect())
    }
}

/// The values split, in order, into batches whose runs' outputs together stay within
/// [`OUTPUT_BUDGET`] numbers (a batch has at least one value): the runs of a batch
/// run in parallel, the batches one after another, so that a sweep of large runs
/// holds one at a time (memory bounded as for a single run) and a sweep of small ones
/// runs on every core.
#[cfg(feature = "parallel")]
fn batches<'a>(base: &Params, spec: &ParamSpec, values: &'a [f64]) -> Vec<&'a [f64]> {
    let mut out = Vec::new();
    let (mut start, mut held) = (0, 0usize);
    for (i, &v) in values.iter().enumerate() {
        let mut p = base.clone();
        let _ = spec.set_number(&mut p, v);
        let numbers = output_numbers(&p).min(OUTPUT_BUDGET);
        if i > start && held + numbers > OUTPUT_BUDGET {
            out.push(&values[start..i]);
            (start, held) = (i, 0);
        }
        held += numbers;
    }
    out.push(&values[start..]);
    out
}

/// A CSV field: quoted (with doubled quotes) when it holds a comma, quote or line break.
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// The CSV of a sweep: a header line and one line per row; numbers as in JSON, null
/// as an empty field, the warning kinds joined by ';'. `flexarm sweep --format csv`
/// and the page's sweep export are this text.
pub fn sweep_csv(rows: &[SweepRow]) -> String {
    let replay = rows.iter().any(|r| r.replay_tip_error.is_some());
    let columns = if replay { SWEEP_COLUMNS } else { &SWEEP_COLUMNS[..SWEEP_COLUMNS.len() - 1] };
    let mut out = columns.join(",");
    out.push('\n');
    let mut buffer = zmij::Buffer::new();
    let mut number = |v: Option<f64>| v.map_or(String::new(), |x| buffer.format(x).to_string());
    for r in rows {
        let mut fields = vec![number(Some(r.value)), r.error.as_deref().map(csv_field).unwrap_or_default()];
        fields.extend(r.figures().into_iter().map(&mut number));
        fields.push(
            r.warning_kinds
                .as_ref()
                .map_or(String::new(), |k| k.iter().map(|k| k.to_string()).collect::<Vec<_>>().join(";")),
        );
        if replay {
            fields.push(number(r.replay_tip_error.flatten()));
        }
        out.push_str(&fields.join(","));
        out.push('\n');
    }
    out
}

#[cfg(all(test, feature = "parallel"))]
mod tests {
    use super::{batches, output_numbers, spec, Params, OUTPUT_BUDGET};

    /// Eight parallel runs of the largest size would hold about 0.94 GB each (and
    /// abort the process): the runs held at once stay within one run's budget together.
    #[test]
    fn the_runs_held_at_once_stay_within_the_output_budget() {
        let large = Params { steps: 200_000, modes: 20, dwell: 5.0, ..Params::default() };
        let ks = spec::find("ks").unwrap();
        let values: Vec<f64> = (1..=8).map(f64::from).collect();
        let split = batches(&large, ks, &values);
        assert!(output_numbers(&large) > OUTPUT_BUDGET / 2);
        assert_eq!(split.iter().map(|b| b.len()).collect::<Vec<_>>(), [1; 8]);
        // Small runs: all at once; runs whose size the swept value sets: by size, in order.
        let small: Vec<f64> = (0..101).map(f64::from).collect();
        assert_eq!(batches(&Params::default(), ks, &small), [&small[..]]);
        let steps = spec::find("steps").unwrap();
        let counts: Vec<f64> = [100_000.0, 100_000.0, 200_000.0, 10.0, 10.0].to_vec();
        let base = Params { modes: 20, beam_points: 200, ..Params::default() };
        let split = batches(&base, steps, &counts);
        assert_eq!(split.concat(), counts);
        for batch in &split {
            let held: usize =
                batch.iter().map(|&v| output_numbers(&Params { steps: v as usize, ..base.clone() })).sum();
            assert!(batch.len() == 1 || held <= OUTPUT_BUDGET, "{batch:?}: {held}");
        }
        assert_eq!(split.len(), 2, "{split:?}");
    }
}
