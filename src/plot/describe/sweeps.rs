//! The charts of a sweep (docs/model.md §10.6) in words: each figure's trend against
//! the swept value, where it is largest and smallest, and the refused values (the
//! chart's gaps).

use super::words::{extremes, parenthesised_unit, unit_of, with_unit, without_unit, Paragraph};
use super::Description;
use crate::model::sweep::SweepRow;
use crate::plot::sweep::{sweep_charts, SweepAxis, SweepPanel};
use crate::plot::Line;

/// A change smaller than this fraction of a figure's largest magnitude is no trend (it
/// does not show in three digits).
const TREND_FLOOR: f64 = 5e-3;

/// How a figure goes as the swept value grows: "rises", "falls", "rises, then falls" ...
fn trend(points: &[(f64, f64)]) -> &'static str {
    let span = points.iter().fold(0.0f64, |m, p| m.max(p.1.abs()));
    let mut turns: Vec<f64> = Vec::new();
    for pair in points.windows(2) {
        let d = pair[1].1 - pair[0].1;
        if d.abs() > TREND_FLOOR * span && turns.last() != Some(&d.signum()) {
            turns.push(d.signum());
        }
    }
    match turns[..] {
        [] => "stays level",
        [s] if s > 0.0 => "rises",
        [_] => "falls",
        [s, _] if s > 0.0 => "rises, then falls",
        [_, _] => "falls, then rises",
        _ => "goes up and down",
    }
}

/// A swept value with its unit; a whole number (a count such as `steps`) as one.
fn value_text(v: f64, unit: &str) -> String {
    if v.fract() == 0.0 && v.abs() < 1e15 {
        if unit.is_empty() {
            format!("{v:.0}")
        } else {
            format!("{v:.0} {unit}")
        }
    } else {
        with_unit(v, unit)
    }
}

/// Sorts points by their swept value, equal values kept in order: an insertion sort,
/// as a sweep's values come in order or reversed (a general sort's code would cost
/// the page's wasm kilobytes).
fn sort_by_value(points: &mut [(f64, f64)]) {
    for i in 1..points.len() {
        let mut j = i;
        while j > 0 && points[j - 1].0.total_cmp(&points[j].0).is_gt() {
            points.swap(j - 1, j);
            j -= 1;
        }
    }
}

/// One figure against the swept value in words.
fn line_sentence(line: &Line, values: &[f64], unit: &str, x_unit: &str) -> String {
    let mut points: Vec<(f64, f64)> = values
        .iter()
        .zip(&line.points)
        .map(|(v, p)| (*v, p.1))
        .filter(|(v, y)| v.is_finite() && y.is_finite())
        .collect();
    sort_by_value(&mut points);
    let name = &line.label;
    let (Some(e), Some(first)) = (extremes(&points), points.first()) else {
        return format!("{name} has no value at any swept value.");
    };
    let at = |(v, y): (f64, f64)| format!("{} at {}", with_unit(y, unit), value_text(v, x_unit));
    let how = trend(&points);
    if how == "stays level" {
        return format!("{name} stays at {}.", with_unit(first.1, unit));
    }
    let ends = format!("{name} {how} from {} to {}", at(*first), at(e.last));
    if matches!(how, "rises" | "falls") {
        format!("{ends}.")
    } else {
        format!("{ends}; largest {}, smallest {}.", at(e.max), at(e.min))
    }
}

/// A chart of a sweep in words; `rows` hold the values in the axis's units.
pub fn sweep_description(panel: SweepPanel, rows: &[SweepRow], axis: &SweepAxis) -> Description {
    let charts = sweep_charts(panel, rows, axis);
    let values: Vec<f64> = rows.iter().map(|r| r.value).collect();
    let x_unit = parenthesised_unit(&axis.label).unwrap_or("");
    let x_name = without_unit(&axis.label);
    let range = match (values.first(), values.last()) {
        (Some(a), Some(b)) if values.len() > 1 => {
            format!("{} values from {} to {}", values.len(), value_text(*a, x_unit), value_text(*b, x_unit))
        }
        (Some(a), _) => format!("one value, {}", value_text(*a, x_unit)),
        _ => "no values yet".to_string(),
    };
    let spacing = if axis.log { ", spaced logarithmically" } else { "" };
    let mut p = Paragraph::default();
    let mut label = String::new();
    for chart in &charts {
        let unit = unit_of(&chart.y_label);
        label = format!("{} against {x_name}, {range}", chart.title);
        p.require(format!("{} ({unit}) against {}: {range}{spacing}.", chart.title, axis.label));
        for line in &chart.lines {
            p.require(line_sentence(line, &values, unit, x_unit));
        }
    }
    let refused: Vec<String> = rows.iter().filter(|r| r.error.is_some()).map(|r| value_text(r.value, x_unit)).collect();
    if !refused.is_empty() {
        let more = if refused.len() > 3 { format!(" and {} more", refused.len() - 3) } else { String::new() };
        p.require(format!("Refused, so gaps: {}{more}.", refused[..refused.len().min(3)].join(", ")));
    }
    if let Some(v) = axis.current.filter(|v| v.is_finite()) {
        p.offer(format!("A line marks the current value, {}.", value_text(v, x_unit)));
    }
    Description { label, description: p.text() }
}
