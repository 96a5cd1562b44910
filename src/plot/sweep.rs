//! The figures of a sweep (docs/model.md §10.6) against the swept value: a dot per
//! run, refused runs as gaps, a marker at the current value.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::chart::{self, Axis, Line, XyChart};
use super::describe::text::Text;
use super::layout::Drawn;
use super::style::{Dash, Style};
use super::{fail, palette, PlotError, View};
use crate::model::choice::choice;
use crate::model::sweep::{SweepRow, SWEEP_FIGURES};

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
    /// The parameter's label, e.g. "Contact stiffness ks".
    pub name: &'static str,
    /// The unit its values are in ("" for none), e.g. "N/m".
    pub unit: &'static str,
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

/// A line of the figure `key` of [`SWEEP_FIGURES`], named as it declares it (with
/// `per` after the name where the chart divides it, " / l2"), in `unit` as plotted.
fn figure(key: &str, per: &str, unit: &'static str, color: RGBColor, points: Vec<(f64, f64)>) -> Line {
    let mut name = Text::default();
    name.s(SWEEP_FIGURES.iter().find(|f| f.key == key).map_or(key, |f| f.label)).s(per);
    Line::new(&name.into_string(), unit, color, points)
}

/// The unit of a figure of [`SWEEP_FIGURES`] ("" for one it does not declare).
fn unit_of_figure(key: &str) -> &'static str {
    SWEEP_FIGURES.iter().find(|f| f.key == key).map_or("", |f| f.unit)
}

fn xy(title: &str, y: Axis, lines: Vec<Line>, rows: &[SweepRow], axis: &SweepAxis) -> XyChart {
    XyChart {
        title: title.to_string(),
        x: Axis { name: axis.name, unit: axis.unit },
        y,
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
        SweepPanel::Torque => {
            let unit = unit_of_figure("peak_abs_tau1");
            let tau1 = series(rows, axis, 1.0, |r| r.peak_abs_tau1);
            let tau2 = series(rows, axis, 1.0, |r| r.peak_abs_tau2);
            vec![xy(
                "Peak joint torques",
                Axis { name: "torque", unit },
                vec![
                    figure("peak_abs_tau1", "", unit, palette::BLUE, tau1),
                    figure("peak_abs_tau2", "", unit, palette::VERMILLION, tau2).styled(Style::dashed(Dash::LongDash)),
                ],
                rows,
                axis,
            )]
        }
        SweepPanel::Force => {
            let unit = unit_of_figure("peak_fn");
            let line = figure("peak_fn", "", unit, palette::INK, series(rows, axis, 1.0, |r| r.peak_fn));
            vec![xy("Peak normal force", Axis { name: "fn", unit }, vec![line], rows, axis)]
        }
        SweepPanel::Deflection => {
            // Figures in metres shown as % of each row's l2 (l2 may be the swept value).
            let of_l2 = |pick: fn(&SweepRow) -> Option<f64>| -> Vec<(f64, f64)> {
                rows.iter()
                    .zip(axis.l2.iter().chain(std::iter::repeat(&f64::NAN)))
                    .map(|(r, l2)| (axis.x(r.value), pick(r).map_or(f64::NAN, |v| 100.0 * v / l2)))
                    .collect()
            };
            let unit = "% of l2";
            vec![xy(
                "Deflection and foreshortening",
                Axis { name: "", unit },
                vec![
                    figure(
                        "max_abs_w_over_l2",
                        "",
                        unit,
                        palette::BLUE,
                        series(rows, axis, 100.0, |r| r.max_abs_w_over_l2),
                    ),
                    figure("residual_vibration", " / l2", unit, palette::GREEN, of_l2(|r| r.residual_vibration))
                        .styled(Style::dashed(Dash::LongDash)),
                    figure("foreshortening", " / l2", unit, palette::VERMILLION, of_l2(|r| r.foreshortening))
                        .styled(Style::dashed(Dash::ShortDash)),
                ],
                rows,
                axis,
            )]
        }
        SweepPanel::Energy => {
            let unit = unit_of_figure("motor_energy");
            let line = figure("motor_energy", "", unit, palette::PURPLE, series(rows, axis, 1.0, |r| r.motor_energy));
            vec![xy("Motor energy", Axis { name: "energy", unit }, vec![line], rows, axis)]
        }
        SweepPanel::Replay => {
            // The replay's figure is the row's own field (not one of SWEEP_FIGURES), m, plotted in mm.
            let error = series(rows, axis, 1e3, |r| r.replay_tip_error.flatten());
            let line = Line::new("max |p_replay - p_plan|", "mm", palette::PURPLE, error);
            vec![xy("Replay tip error", Axis { name: "tip error", unit: "mm" }, vec![line], rows, axis)]
        }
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
