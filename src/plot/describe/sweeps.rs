//! The charts of a sweep (docs/model.md §10.6) in words: each figure's trend against
//! the swept value, where it is largest and smallest, and the refused values (the
//! chart's gaps).

use super::words::{extremes, Text};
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
    // The first direction and how many times it turns (counted up to three).
    let (mut first, mut last, mut turns) = (0.0, 0.0, 0);
    for pair in points.windows(2) {
        let d = pair[1].1 - pair[0].1;
        if d.abs() > TREND_FLOOR * span && (turns == 0 || last != d.signum()) {
            if turns == 0 {
                first = d.signum();
            }
            last = d.signum();
            turns = (turns + 1).min(3);
        }
    }
    match (turns, first > 0.0) {
        (0, _) => "stays level",
        (1, true) => "rises",
        (1, false) => "falls",
        (2, true) => "rises, then falls",
        (2, false) => "falls, then rises",
        _ => "goes up and down",
    }
}

/// Writes a swept value with its unit; a whole number (a count such as `steps`) as one.
fn value_text(t: &mut Text, v: f64, unit: &str) {
    if v.fract() == 0.0 && v.abs() < 1e15 {
        t.whole(v);
        if !unit.is_empty() {
            t.s(" ").s(unit);
        }
    } else {
        t.n(v, unit);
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

/// Requires one figure against the swept value in words.
fn line_sentence(p: &mut Text, line: &Line, values: &[f64], unit: &str, x_unit: &str) {
    let mut points: Vec<(f64, f64)> = values
        .iter()
        .zip(&line.points)
        .map(|(v, p)| (*v, p.1))
        .filter(|(v, y)| v.is_finite() && y.is_finite())
        .collect();
    sort_by_value(&mut points);
    let m = p.sentence();
    p.s(&line.name);
    let (Some(e), Some(&first)) = (extremes(&points), points.first()) else {
        p.s(" has no value at any swept value.");
        return p.require(m);
    };
    let at = |w: &mut Text, (v, y): (f64, f64)| {
        w.n(y, unit).s(" at ");
        value_text(w, v, x_unit);
    };
    let how = trend(&points);
    if how == "stays level" {
        p.s(" stays at ").n(first.1, unit).s(".");
        return p.require(m);
    }
    p.s(" ").s(how).s(" from ");
    at(p, first);
    p.s(" to ");
    at(p, e.last);
    if !matches!(how, "rises" | "falls") {
        p.s("; largest ");
        at(p, e.max);
        p.s(", smallest ");
        at(p, e.min);
    }
    p.s(".");
    p.require(m);
}

/// A chart of a sweep in words; `rows` hold the values in the axis's units.
pub fn sweep_description(panel: SweepPanel, rows: &[SweepRow], axis: &SweepAxis) -> Description {
    let charts = sweep_charts(panel, rows, axis);
    let values: Vec<f64> = rows.iter().map(|r| r.value).collect();
    let (x_name, x_unit) = (axis.name, axis.unit);
    let mut range = Text::default();
    match (values.first(), values.last()) {
        (Some(a), Some(b)) if values.len() > 1 => {
            range.int(values.len()).s(" values from ");
            value_text(&mut range, *a, x_unit);
            range.s(" to ");
            value_text(&mut range, *b, x_unit);
        }
        (Some(a), _) => {
            range.s("one value, ");
            value_text(&mut range, *a, x_unit);
        }
        _ => {
            range.s("no values yet");
        }
    }
    let range = range.into_string();
    let spacing = if axis.log { ", spaced logarithmically" } else { "" };
    let mut p = Text::default();
    let mut label = Text::default();
    for chart in &charts {
        label = Text::default();
        label.s(&chart.title).s(" against ").s(x_name).s(", ").s(&range);
        let m = p.sentence();
        p.s(&chart.title).s(" (").s(chart.y.unit).s(") against ").s(&chart.x.label()).s(": ").s(&range);
        p.s(spacing).s(".");
        p.require(m);
        for line in &chart.lines {
            line_sentence(&mut p, line, &values, line.unit, x_unit);
        }
    }
    let refused: Vec<f64> = rows.iter().filter(|r| r.error.is_some()).map(|r| r.value).collect();
    if !refused.is_empty() {
        let m = p.sentence();
        p.s("Refused, so gaps: ");
        for (i, v) in refused.iter().take(3).enumerate() {
            p.s(if i == 0 { "" } else { ", " });
            value_text(&mut p, *v, x_unit);
        }
        if refused.len() > 3 {
            p.s(" and ").int(refused.len() - 3).s(" more");
        }
        p.s(".");
        p.require(m);
    }
    if let Some(v) = axis.current.filter(|v| v.is_finite()) {
        let m = p.sentence();
        p.s("A line marks the current value, ");
        value_text(&mut p, v, x_unit);
        p.s(".");
        p.offer(m);
    }
    Description { label: label.into_string(), description: p.into_string() }
}
