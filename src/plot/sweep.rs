//! The figures of a sweep (docs/model.md §10.6) against the swept value: a dot per
//! run, refused runs as gaps, a marker at the current value.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::chart::{self, Line, XyChart};
use super::layout::Drawn;
use super::{fail, palette, PlotError, View};
use crate::model::choice::choice;
use crate::model::sweep::SweepRow;

choice! {
    /// Which figures a sweep chart shows.
    SweepPanel ("chart of a sweep") {
        /// Peak |tau1| and |tau2|.
        Torque = "torque",
        /// Peak normal force.
        Force = "force",
        /// max |w| / l2, the residual vibration / l2 and the foreshortening / l2
        /// (docs/model.md §10.7: the chord shortening of an inextensible beam).
        Deflection = "deflection",
        /// Motor energy, flexible and rigid torques alike as computed.
        Energy = "energy",
        /// The replay's tip error (docs/model.md §11), when the base parameters ask for one.
        Replay = "replay",
    }
}

/// The swept parameter as the charts label it.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepAxis {
    /// Axis description, e.g. "Contact stiffness ks (N/m)".
    pub label: String,
    /// Logarithmic spacing: the x axis is log10 of the value.
    pub log: bool,
    /// The current value of the parameter, for the marker.
    pub current: Option<f64>,
    /// Link 2's length of each row, m (the swept value itself when l2 is swept).
    pub l2: Vec<f64>,
}

impl SweepAxis {
    fn x(&self, v: f64) -> f64 {
        if self.log {
            if v > 0.0 {
                libm::log10(v)
            } else {
                f64::NAN
            }
        } else {
            v
        }
    }
}

/// The x range of the rows (never empty).
fn x_range(rows: &[SweepRow], axis: &SweepAxis) -> (f64, f64) {
    let (lo, hi) = rows
        .iter()
        .map(|r| axis.x(r.value))
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| (lo.min(x), hi.max(x)));
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if hi - lo <= 1e-12 * (1.0 + lo.abs()) {
        return (lo - 0.5, hi + 0.5);
    }
    (lo, hi)
}

fn series(rows: &[SweepRow], axis: &SweepAxis, scale: f64, pick: impl Fn(&SweepRow) -> Option<f64>) -> Vec<(f64, f64)> {
    rows.iter().map(|r| (axis.x(r.value), pick(r).map_or(f64::NAN, |v| scale * v))).collect()
}

fn xy(title: &str, y_label: &str, lines: Vec<Line>, rows: &[SweepRow], axis: &SweepAxis) -> XyChart {
    XyChart {
        title: title.to_string(),
        x_label: axis.label.clone(),
        y_label: y_label.to_string(),
        lines,
        x_range: x_range(rows, axis),
        log_x: axis.log,
        marker: axis.current.map(|v| axis.x(v)),
        dots: true,
    }
}

/// The charts of one panel.
pub fn sweep_charts(panel: SweepPanel, rows: &[SweepRow], axis: &SweepAxis) -> Vec<XyChart> {
    match panel {
        SweepPanel::Torque => vec![xy(
            "Peak joint torques",
            "torque (N m)",
            vec![
                Line::solid("peak |tau1|", palette::BLUE, series(rows, axis, 1.0, |r| r.peak_abs_tau1)),
                Line::solid("peak |tau2|", palette::VERMILLION, series(rows, axis, 1.0, |r| r.peak_abs_tau2)),
            ],
            rows,
            axis,
        )],
        SweepPanel::Force => vec![xy(
            "Peak normal force",
            "fn (N)",
            vec![Line::solid("peak fn", palette::INK, series(rows, axis, 1.0, |r| r.peak_fn))],
            rows,
            axis,
        )],
        SweepPanel::Deflection => {
            // Figures in metres shown as % of each row's l2 (l2 may be the swept value).
            let of_l2 = |pick: fn(&SweepRow) -> Option<f64>| -> Vec<(f64, f64)> {
                rows.iter()
                    .zip(axis.l2.iter().chain(std::iter::repeat(&f64::NAN)))
                    .map(|(r, l2)| (axis.x(r.value), pick(r).map_or(f64::NAN, |v| 100.0 * v / l2)))
                    .collect()
            };
            vec![xy(
                "Deflection and foreshortening",
                "% of l2",
                vec![
                    Line::solid("max |w| / l2", palette::BLUE, series(rows, axis, 100.0, |r| r.max_abs_w_over_l2)),
                    Line::solid("residual vibration / l2", palette::GREEN, of_l2(|r| r.residual_vibration)),
                    Line::solid("chord shortening / l2", palette::VERMILLION, of_l2(|r| r.foreshortening)),
                ],
                rows,
                axis,
            )]
        }
        SweepPanel::Energy => vec![xy(
            "Motor energy",
            "energy (J)",
            vec![Line::solid("motor energy", palette::PURPLE, series(rows, axis, 1.0, |r| r.motor_energy))],
            rows,
            axis,
        )],
        SweepPanel::Replay => vec![xy(
            "Replay tip error",
            "tip error (mm)",
            vec![Line::solid(
                "max |p_replay - p_plan|",
                palette::PURPLE,
                series(rows, axis, 1e3, |r| r.replay_tip_error.flatten()),
            )],
            rows,
            axis,
        )],
    }
}

/// Draws one panel of a sweep on the whole area.
pub fn draw_sweep<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: SweepPanel,
    rows: &[SweepRow],
    axis: &SweepAxis,
    view: &View,
) -> Result<Drawn, PlotError> {
    area.fill(&WHITE).map_err(fail)?;
    let charts = sweep_charts(panel, rows, axis);
    let parts = area.split_evenly((charts.len().max(1), 1));
    let mut drawn = Drawn::default();
    for (part, c) in parts.iter().zip(&charts) {
        chart::draw_xy(part, c, (view.font_px, view.line_px), &mut drawn)?;
    }
    Ok(drawn)
}
