//! A time chart's main series for listening (an audio trace, as Desmos' Audio Trace
//! plays a graph): each line as the chart draws it a few hundred pixels wide (min-max
//! downsampled, so its peaks and sign changes stay), with the magnification it is
//! drawn with, so that the sound follows the picture; the chart's range; and each
//! series' name as the description says it. The page maps them to pitch and pan.

use serde::Serialize;

use super::compare::groups;
use super::run::{main_lines, scale_of};
use super::words::Text;
use crate::plot::{
    compare_time_chart, time_chart, ComparePanel, Line, PlotError, Role, RunPanel, TimeChart, Variant, View,
};

/// The time buckets a series is thinned to (at most two points each, the ends kept):
/// a few hundred points, enough for a tone of 2 to 5 s to follow every swing a chart
/// 200 pixels wide shows.
pub const SOUND_BUCKETS: usize = 200;

/// A time chart's main series, ready to be played.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sound {
    /// The chart's title.
    pub title: String,
    /// The unit of its y axis ("" for none).
    pub unit: String,
    /// The end of its time axis, s.
    pub t_end: f64,
    /// The lowest and the highest value the chart draws (every line but the dashed
    /// references, as drawn; with a hold, a torque chart's range before the stop,
    /// docs/model.md §6.1): the range the pitch spans.
    pub range: (f64, f64),
    /// The main series, in the order the description names them.
    pub series: Vec<SoundSeries>,
}

/// One series of a [`Sound`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SoundSeries {
    /// Its name, as the description and the readout say it.
    pub name: String,
    /// The factor its values are drawn magnified by (1 for none).
    pub scale: f64,
    /// The sample times, s, increasing.
    pub t: Vec<f64>,
    /// The values as drawn (the data times `scale`, clipped to the chart's range), in
    /// the chart's unit.
    pub y: Vec<f64>,
}

/// The finite points of a line as drawn, split into times and values.
fn series(name: String, line: &Line) -> SoundSeries {
    let (t, y) = line.points.iter().filter(|(t, y)| t.is_finite() && y.is_finite()).copied().unzip();
    SoundSeries { name, scale: scale_of(line), t, y }
}

/// The lowest and highest finite value of the chart's lines but its references, or
/// the motion's range of a chart that clips to it.
fn range_of(chart: &TimeChart) -> (f64, f64) {
    if let Some(range) = &chart.range {
        return range.span;
    }
    let ys = chart.lines.iter().filter(|l| l.role != Role::Reference).flat_map(|l| l.points.iter().map(|p| p.1));
    let (lo, hi) =
        ys.filter(|y| y.is_finite()).fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| (lo.min(y), hi.max(y)));
    if lo <= hi {
        (lo, hi)
    } else {
        (0.0, 0.0)
    }
}

fn sound_of(chart: &TimeChart, mut series: Vec<SoundSeries>) -> Sound {
    let range = range_of(chart);
    if chart.range.is_some() {
        // As the picture clips them, so does the sound.
        for s in &mut series {
            s.y.iter_mut().for_each(|y| *y = y.max(range.0).min(range.1));
        }
    }
    Sound { title: chart.title.clone(), unit: chart.y.unit.to_string(), t_end: chart.t_end, range, series }
}

/// The main series of a run's time chart (those its description and readout name:
/// tau1 and tau2, fn, ...), `None` for the beam and the scene (not time charts).
pub fn run_sound(r: &crate::model::Results, panel: RunPanel, view: &View) -> Result<Option<Sound>, PlotError> {
    let Some(chart) = time_chart(r, panel, view, SOUND_BUCKETS) else { return Ok(None) };
    let chart = chart?;
    let mut main = Vec::new();
    for l in main_lines(&chart) {
        main.push(series(l.name.clone(), l));
    }
    Ok(Some(sound_of(&chart, main)))
}

/// A comparison's time chart as one series a variant, so that the variants can be
/// told apart by ear: each one's first line (tau1 or u1, fn, the tip error), named
/// "tau1, sine". `None` for the beam and the scene.
pub fn comparison_sound(runs: &[Variant], panel: ComparePanel, view: &View) -> Result<Option<Sound>, PlotError> {
    let Some(chart) = compare_time_chart(runs, "variant", panel, view, SOUND_BUCKETS) else { return Ok(None) };
    let chart = chart?;
    let names: Vec<&str> = runs.iter().map(|(n, _)| *n).collect();
    let mut each = Vec::new();
    // The first series (tau1 or u1 of the torques) of each variant.
    if let Some(g) = groups(&chart.lines, &names, panel, Some(&chart)).first() {
        for (variant, line) in &g.lines {
            let mut t = Text::default();
            t.s(g.name).s(", ").s(variant);
            each.push(series(t.into_string(), line));
        }
    }
    Ok(Some(sound_of(&chart, each)))
}
