//! The charts of a comparison: every variant's torques, normal force and mid-span
//! deflection against time, and their beam shapes at the cursor, each variant in its
//! own colour and marker.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::stop::{self, Torque};
use super::style::{variant_style, Dash, Style};
use super::{
    at, bands, beam_xy, cursor_time, downsample, draw_xy_chart, palette, sample_index, shape_mm, t_end, Axis, BandKind,
    Drawn, Line, PlotError, TimeChart, View, XyChart, TORQUE,
};
use crate::model::Results;

/// One variant of a comparison: its option name and its results.
pub type Variant<'a> = (&'a str, &'a Results);

/// tau1 (solid) and tau2 (dashed), or u1 and u2, of every variant; colour and marker = variant.
/// With a hold, the range is the motion's and the stop's impulses are marked
/// (docs/model.md §6.1).
pub fn compare_torque_chart(runs: &[Variant], what: &str, view: &View, width: usize) -> Result<TimeChart, PlotError> {
    let mut lines = Vec::new();
    let mut torques = Vec::new();
    let (la, lb) = if view.motor { ("u1", "u2") } else { ("tau1", "tau2") };
    for (i, (name, r)) in runs.iter().enumerate() {
        let color = palette::VARIANTS[i % palette::VARIANTS.len()];
        let (a, b) = if view.motor { (&r.motor1, &r.motor2) } else { (&r.tau1, &r.tau2) };
        let first = Line::new(la, TORQUE.unit, color, downsample(&r.t, a, width)).labelled(name.to_string());
        let second = Line::new(lb, TORQUE.unit, color, downsample(&r.t, b, width)).labelled(String::new());
        lines.push(Line { variant: Some(i), ..first.styled(variant_style(i)) });
        lines.push(Line { variant: Some(i), ..second.styled(variant_style(i).dashed_as(Dash::LongDash)) });
        torques.push(Torque::of(r, name, color, a));
        torques.push(Torque::of(r, name, color, b));
    }
    let first = runs.first().map(|(_, r)| *r);
    let title = format!("{} by {what}", if view.motor { "Motor torques" } else { "Joint torques" });
    Ok(TimeChart {
        title,
        y: TORQUE,
        lines,
        bands: Vec::new(),
        cursor: first.map(|r| cursor_time(r, view)).transpose()?,
        t_end: first.map_or(1.0, t_end),
        extra_legend: vec![
            (format!("{la} solid"), Style::SOLID),
            (format!("{lb} dashed"), Style::dashed(Dash::LongDash)),
        ],
        legend_per_line: true,
        range: first.and_then(|r| stop::motion_range(r, &torques, false)),
    })
}

/// The normal contact force of every variant.
pub fn compare_force_chart(runs: &[Variant], what: &str, view: &View, width: usize) -> Result<TimeChart, PlotError> {
    let lines = runs
        .iter()
        .enumerate()
        .map(|(i, (name, r))| {
            let color = palette::VARIANTS[i % palette::VARIANTS.len()];
            let line = Line::new("fn", "N", color, downsample(&r.t, &r.f_normal, width)).labelled(name.to_string());
            Line { variant: Some(i), ..line.styled(variant_style(i)) }
        })
        .collect();
    let first = runs.first().map(|(_, r)| *r);
    Ok(TimeChart {
        title: format!("Normal contact force by {what}"),
        y: Axis { name: "fn", unit: "N" },
        lines,
        bands: Vec::new(),
        cursor: first.map(|r| cursor_time(r, view)).transpose()?,
        t_end: first.map_or(1.0, t_end),
        extra_legend: Vec::new(),
        legend_per_line: true,
        range: None,
    })
}

/// The mid-span deflection w(l2/2) of every variant against time, in mm, with the hold
/// shaded (docs/model.md §10.1): the residual vibration of each, side by side.
pub fn compare_deflection_chart(
    runs: &[Variant],
    what: &str,
    view: &View,
    width: usize,
) -> Result<TimeChart, PlotError> {
    let lines = runs
        .iter()
        .enumerate()
        .map(|(i, (name, r))| {
            let color = palette::VARIANTS[i % palette::VARIANTS.len()];
            let mm: Vec<f64> = r.w_mid.iter().map(|x| 1e3 * x).collect();
            let line = Line::new("w(l2/2)", "mm", color, downsample(&r.t, &mm, width)).labelled(name.to_string());
            Line { variant: Some(i), ..line.styled(variant_style(i)) }
        })
        .collect();
    let first = runs.first().map(|(_, r)| *r);
    let hold = first.map(bands).unwrap_or_default().into_iter().filter(|b| b.kind == BandKind::Hold).collect();
    Ok(TimeChart {
        title: format!("Deflection at mid-span by {what}"),
        y: Axis { name: "w", unit: "mm" },
        lines,
        bands: hold,
        cursor: first.map(|r| cursor_time(r, view)).transpose()?,
        t_end: first.map_or(1.0, t_end),
        extra_legend: Vec::new(),
        legend_per_line: true,
        range: None,
    })
}

/// The beam shape of every variant at the view's time, in mm; one line per variant.
pub fn compare_beam_chart(runs: &[Variant], view: &View) -> Result<XyChart, PlotError> {
    let mut lines = Vec::new();
    let mut l2: f64 = 0.0;
    let mut time = 0.0;
    for (k, (name, r)) in runs.iter().enumerate() {
        let i = sample_index(r, view)?;
        time = at(&r.t, i, "t")?;
        l2 = l2.max(r.params.l2);
        let color = palette::VARIANTS[k % palette::VARIANTS.len()];
        let line = Line::new("w", "mm", color, shape_mm(r, i)?).labelled(name.to_string());
        lines.push(Line { variant: Some(k), ..line.styled(variant_style(k)) });
    }
    Ok(beam_xy(format!("Beam shape at t = {time:.2} s"), lines, l2))
}

/// Draws the beam shape of every variant at the view's time, in mm.
pub fn draw_compare_beam<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    runs: &[Variant],
    view: &View,
) -> Result<Drawn, PlotError> {
    draw_xy_chart(area, &compare_beam_chart(runs, view)?, view)
}
