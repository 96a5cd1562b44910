//! The cursor in words: the values of the view's time charts at one sample, read off
//! the same lines the charts draw (full resolution, one point a sample), as one
//! sentence for the page to read out while its time slider moves.

use super::run::{is_reference, line_name, primary_lines, scale_of};
use super::words::{list, secs, sig3, unit_of, with_unit};
use crate::plot::{
    compare_time_chart, cursor_time, full_width, time_chart, ComparePanel, PlotError, RunPanel, Variant, View,
};

/// The value of a line's data at sample `i`, `None` past its end (the replay's stop).
fn value_at(line: &crate::plot::Line, i: usize) -> Option<f64> {
    line.points.get(i).map(|p| p.1 / scale_of(line))
}

/// "t = 2.50 s: tau1 0.123 N m, tau2 0.861 N m, fn 0.200 N": the main series of each
/// time chart among `panels` (the beam and the scene are not read out) at the view's
/// sample.
pub fn run_readout(r: &crate::model::Results, panels: &[RunPanel], view: &View) -> Result<String, PlotError> {
    let i = crate::plot::sample_index(r, view)?;
    let mut parts = Vec::new();
    for &panel in panels {
        let Some(chart) = time_chart(r, panel, view, full_width(r)) else { continue };
        let chart = chart?;
        let unit = unit_of(&chart.y_label);
        for line in chart.lines.iter().filter(|l| !is_reference(l)).take(primary_lines(panel)) {
            let name = match panel {
                RunPanel::Replay => "tip error".to_string(),
                _ => line_name(panel, line),
            };
            parts.push(match value_at(line, i) {
                Some(v) => format!("{name} {}", with_unit(v, unit)),
                None => format!("{name}: the replay has stopped"),
            });
        }
    }
    Ok(sentence(cursor_time(r, view)?, &parts, ", "))
}

/// The readout of a comparison: each time chart's series with every variant's value,
/// "t = 2.50 s: tau1 sine 0.123, gaussian 0.130 N m; ...".
pub fn comparison_readout(runs: &[Variant], panels: &[ComparePanel], view: &View) -> Result<String, PlotError> {
    let first = runs.first().ok_or_else(|| PlotError("no variant ran".to_string()))?;
    let i = crate::plot::sample_index(first.1, view)?;
    let mut parts = Vec::new();
    for &panel in panels {
        let Some(chart) = compare_time_chart(runs, "variant", panel, view, full_width(first.1)) else { continue };
        let chart = chart?;
        let unit = unit_of(&chart.y_label);
        let lines: Vec<_> = chart.lines.iter().filter(|l| !is_reference(l)).collect();
        // The torques chart tau1 solid and tau2 dashed, in pairs; the others one line a variant.
        let series: Vec<(String, usize, usize)> = match panel {
            ComparePanel::Torque => chart
                .extra_legend
                .iter()
                .enumerate()
                .map(|(g, e)| (e.0.split(' ').next().unwrap_or("").to_string(), g, 2))
                .collect(),
            ComparePanel::Replay => vec![("tip error".to_string(), 0, 1)],
            _ => vec![(super::words::without_unit(&chart.y_label).to_string(), 0, 1)],
        };
        for (name, offset, stride) in series {
            let values: Vec<String> = runs
                .iter()
                .zip(lines.iter().skip(offset).step_by(stride))
                .map(|((variant, _), line)| match value_at(line, i) {
                    Some(v) => format!("{variant} {}", sig3(v)),
                    None => format!("{variant} stopped"),
                })
                .collect();
            parts.push(format!("{name} ({unit}) {}", list(&values)));
        }
    }
    Ok(sentence(cursor_time(first.1, view)?, &parts, "; "))
}

/// "t = 2.50 s: a, b, c." with the parts joined by `separator`.
fn sentence(t: f64, parts: &[String], separator: &str) -> String {
    if parts.is_empty() {
        return format!("t = {}.", secs(t));
    }
    format!("t = {}: {}.", secs(t), parts.join(separator))
}
