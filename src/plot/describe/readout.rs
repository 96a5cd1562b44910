//! The cursor in words: the values of the view's time charts at one sample, read off
//! the same lines the charts draw (full resolution, one point a sample), as one
//! sentence for the page to read out while its time slider moves.

use super::compare::groups;
use super::run::{main_lines, scale_of};
use super::words::Text;
use crate::plot::{
    compare_time_chart, cursor_time, full_width, time_chart, ComparePanel, Line, PlotError, RunPanel, Variant, View,
};

/// The value of a line's data at sample `i`, `None` past its end (the replay's stop).
fn value_at(line: &Line, i: usize) -> Option<f64> {
    line.points.get(i).map(|p| p.1 / scale_of(line))
}

/// Writes what comes before a part of the readout: ": " after the time, else `separator`.
fn part(t: &mut Text, first: &mut bool, separator: &str) {
    t.s(if *first { ": " } else { separator });
    *first = false;
}

/// "t = 2.50 s: tau1 0.123 N m, tau2 0.861 N m, fn 0.200 N": the main series of each
/// time chart among `panels` (the beam and the scene are not read out) at the view's
/// sample.
pub fn run_readout(r: &crate::model::Results, panels: &[RunPanel], view: &View) -> Result<String, PlotError> {
    let i = crate::plot::sample_index(r, view)?;
    let mut t = Text::default();
    t.s("t = ").t(cursor_time(r, view)?);
    let mut first = true;
    for &panel in panels {
        let Some(chart) = time_chart(r, panel, view, full_width(r)) else { continue };
        let chart = chart?;
        for line in main_lines(&chart) {
            part(&mut t, &mut first, ", ");
            t.s(&line.name);
            match value_at(line, i) {
                Some(v) => t.s(" ").n(v, line.unit),
                None => t.s(": the replay has stopped"),
            };
        }
    }
    t.s(".");
    Ok(t.into_string())
}

/// The readout of a comparison: each time chart's series with every variant's value,
/// "t = 2.50 s: tau1 sine 0.123, gaussian 0.130 N m; ...".
pub fn comparison_readout(runs: &[Variant], panels: &[ComparePanel], view: &View) -> Result<String, PlotError> {
    let first_run = runs.first().ok_or_else(|| PlotError("no variant ran".to_string()))?;
    let i = crate::plot::sample_index(first_run.1, view)?;
    let mut t = Text::default();
    t.s("t = ").t(cursor_time(first_run.1, view)?);
    let mut first = true;
    for &panel in panels {
        let Some(chart) = compare_time_chart(runs, "variant", panel, view, full_width(first_run.1)) else { continue };
        let chart = chart?;
        let names: Vec<&str> = runs.iter().map(|(n, _)| *n).collect();
        // Each series (tau1 and tau2 of the torques, one of the others) with every variant's value.
        for g in groups(&chart.lines, &names, panel, Some(&chart)) {
            part(&mut t, &mut first, "; ");
            t.s(g.name).s(" (").s(chart.y.unit).s(") ");
            let n = g.lines.len();
            for (k, (variant, line)) in g.lines.iter().enumerate() {
                t.item(k, n).s(variant);
                match value_at(line, i) {
                    Some(v) => t.s(" ").g(v),
                    None => t.s(" stopped"),
                };
            }
        }
    }
    t.s(".");
    Ok(t.into_string())
}
