//! The replay of docs/model.md §11 as the charts show it: the tip error
//! |p_replay - p_plan| against time (one run, or every variant of a comparison), and
//! the paths and the replayed arm that the scene draws over the planned ones. Read
//! from `Results.replay` and the planned `tip_x`, `tip_y`; nothing here replays.

use super::chart::{downsample, Axis, Band, BandKind, Line, Role, TimeChart};
use super::style::{variant_style, Dash, Style};
use super::{bands, cursor_time, palette, t_end, PlotError, Variant, View};
use crate::model::choice::Choice;
use crate::model::replay::STOP_DISTANCE_M;
use crate::model::results::ReplaySeries;
use crate::model::Results;

/// How far off the plan the replay stops, mm (docs/model.md §11).
const STOP_MM: f64 = 1e3 * STOP_DISTANCE_M;

/// The largest number of points a path in the scene is drawn with.
const PATH_POINTS: usize = 1500;

fn no_replay() -> PlotError {
    PlotError("the run has no replay: set replay to flexible or rigid".to_string())
}

/// The replay of a run, or an error when it has none.
pub(crate) fn series(r: &Results) -> Result<&ReplaySeries, PlotError> {
    r.replay.as_ref().filter(|s| !s.t.is_empty()).ok_or_else(no_replay)
}

/// The distance of the replayed tip from the planned one at each replayed sample,
/// |p_replay - p_plan|, mm.
pub fn tip_error_mm(r: &Results) -> Result<Vec<f64>, PlotError> {
    let s = series(r)?;
    let n = s.t.len().min(s.tip_x.len()).min(s.tip_y.len());
    if r.tip_x.len() < n || r.tip_y.len() < n {
        return Err(PlotError(format!("the replay has {n} samples, the plan {}", r.tip_x.len().min(r.tip_y.len()))));
    }
    Ok((0..n).map(|i| 1e3 * libm::hypot(s.tip_x[i] - r.tip_x[i], s.tip_y[i] - r.tip_y[i])).collect())
}

/// When the replay stopped (more than 0.1 m off the plan), s.
fn stopped_at(r: &Results) -> Option<f64> {
    r.diagnostics.replay.as_ref().and_then(|d| d.replay_stopped_at)
}

/// What the replay drove the arm with, for legends: "flexible torques", "rigid torques".
pub(crate) fn torques_label(r: &Results) -> String {
    format!("{} torques", r.params.replay.name())
}

/// The axis of the tip error.
const TIP_ERROR: Axis = Axis { name: "tip error", unit: "mm" };

/// The stop's distance as a dashed reference line over the time axis.
fn stop_line(t_end: f64) -> Line {
    let points = vec![(0.0, STOP_MM), (t_end, STOP_MM)];
    Line::new(&format!("stop at {STOP_MM} mm"), TIP_ERROR.unit, palette::GREY, points)
        .role(Role::Reference)
        .styled(Style::dashed(Dash::LongDash))
}

/// The tip error of the replay against time, mm, with the time after a stop shaded.
pub fn replay_chart(r: &Results, view: &View, width: usize) -> Result<TimeChart, PlotError> {
    let error = tip_error_mm(r)?;
    let t = &series(r)?.t[..error.len()];
    let end = t_end(r);
    // The tip error, its legend the torques it replays.
    let line = Line::new(TIP_ERROR.name, TIP_ERROR.unit, palette::PURPLE, downsample(t, &error, width));
    let mut lines = vec![line.labelled(torques_label(r))];
    let mut shaded = bands(r);
    if let Some(stop) = stopped_at(r) {
        lines.push(stop_line(end));
        let (color, kind, label) = (palette::STOPPED, BandKind::ReplayStopped, format!("stopped at {stop:.2} s"));
        shaded.push(Band { from: stop, to: end, color, kind, label });
    }
    Ok(TimeChart {
        title: "Replay: tip error |p_replay - p_plan|".to_string(),
        y: TIP_ERROR,
        lines,
        bands: shaded,
        cursor: Some(cursor_time(r, view)?),
        t_end: end,
        extra_legend: Vec::new(),
        legend_per_line: true,
        range: None,
    })
}

/// The replay's tip error of every variant that has a replay; colour = variant.
pub fn compare_replay_chart(runs: &[Variant], what: &str, view: &View, width: usize) -> Result<TimeChart, PlotError> {
    let mut lines = Vec::new();
    let mut stopped = false;
    for (i, (name, r)) in runs.iter().enumerate() {
        let error = tip_error_mm(r)?;
        let t = &series(r)?.t[..error.len()];
        let label = match stopped_at(r) {
            Some(stop) => format!("{name} (stopped at {stop:.2} s)"),
            None => name.to_string(),
        };
        stopped |= stopped_at(r).is_some();
        let color = palette::VARIANTS[i % palette::VARIANTS.len()];
        let line = Line::new(TIP_ERROR.name, TIP_ERROR.unit, color, downsample(t, &error, width)).labelled(label);
        lines.push(Line { variant: Some(i), ..line.styled(variant_style(i)) });
    }
    let first = runs.first().map(|(_, r)| *r).ok_or_else(|| PlotError("no variant ran".to_string()))?;
    let end = t_end(first);
    if stopped {
        lines.push(stop_line(end));
    }
    Ok(TimeChart {
        title: format!("Replay tip error by {what}"),
        y: TIP_ERROR,
        lines,
        bands: Vec::new(),
        cursor: Some(cursor_time(first, view)?),
        t_end: end,
        extra_legend: Vec::new(),
        legend_per_line: true,
        range: None,
    })
}

/// What the scene draws of the replay at one sample.
pub(crate) struct ReplayOverlay {
    /// The planned tip path over the whole run, m.
    pub planned: Vec<(f64, f64)>,
    /// The replayed tip path up to the sample (or the stop), m.
    pub replayed: Vec<(f64, f64)>,
    /// The whole replayed tip path, m (to frame the picture the same at every sample).
    pub whole: Vec<(f64, f64)>,
    /// The replayed arm at the sample (or the stop), from its theta1 and theta2: base,
    /// joint 2 and the end of link 2's chord (the replayed tip), m.
    pub arm: [(f64, f64); 3],
    /// The replayed tip at the sample (or the stop), m.
    pub tip: (f64, f64),
    /// The legend's name of the replay.
    pub label: String,
}

/// Every `stride`-th point of a path up to `last` (included), the last one always kept.
fn thinned(x: &[f64], y: &[f64], last: usize) -> Vec<(f64, f64)> {
    let stride = (last + 1).div_ceil(PATH_POINTS).max(1);
    let mut out: Vec<(f64, f64)> = (0..=last).step_by(stride).map(|k| (x[k], y[k])).collect();
    if last % stride != 0 {
        out.push((x[last], y[last]));
    }
    out
}

/// The replay's paths and arm at sample `i`, or `None` when the run has no replay.
pub(crate) fn overlay(r: &Results, i: usize) -> Result<Option<ReplayOverlay>, PlotError> {
    let Some(s) = r.replay.as_ref().filter(|s| !s.t.is_empty()) else { return Ok(None) };
    let n = s.t.len().min(s.theta1.len()).min(s.theta2.len()).min(s.tip_x.len()).min(s.tip_y.len());
    let planned_n = r.tip_x.len().min(r.tip_y.len());
    if n == 0 || planned_n < n {
        return Err(PlotError(format!("the replay has {n} samples, the plan {planned_n}")));
    }
    let j = i.min(n - 1);
    // Short enough for a phone's legend: which torques, the tip-error chart says.
    let label = match stopped_at(r) {
        Some(stop) => format!("replay, stopped at {stop:.2} s"),
        None => format!("replay of the {}", torques_label(r)),
    };
    let (l1, l2, t1, t2) = (r.params.l1, r.params.l2, s.theta1[j], s.theta2[j]);
    let joint = (l1 * libm::cos(t1), l1 * libm::sin(t1));
    let chord_end = (joint.0 + l2 * libm::cos(t2), joint.1 + l2 * libm::sin(t2));
    Ok(Some(ReplayOverlay {
        planned: thinned(&r.tip_x, &r.tip_y, planned_n - 1),
        replayed: thinned(&s.tip_x, &s.tip_y, j),
        whole: thinned(&s.tip_x, &s.tip_y, n - 1),
        arm: [(0.0, 0.0), joint, chord_end],
        tip: (s.tip_x[j], s.tip_y[j]),
        label,
    }))
}
