//! Every chart of flexarm, drawn on any plotters `DrawingBackend`: the canvas in the
//! page, SVG in tests and figures. The same functions draw the same pictures
//! everywhere; only the backend differs.
//!
//! The charts: joint torques, contact force, beam shape and the scene of one result
//! (the paper view); the flexible part of the torques and the mid-span deflection
//! over time (the flexible view); the replay's tip error over time and its paths in
//! the scene (docs/model.md §11, when the run has a replay); the variants of one
//! choice overlaid (compare); the figures of a sweep against the swept value. Each
//! returns what it drew where ([`Drawn`]).

mod chart;
mod compare;
pub mod describe;
// The page shows the checked-in docs/diagram.svg, so the diagram is native only.
#[cfg(not(target_arch = "wasm32"))]
pub mod diagram;
pub mod figures;
mod layout;
mod panels;
mod replay;
mod scene;
mod stop;
pub mod style;
pub mod sweep;
pub mod views;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::model::beam::mode_shape;
use crate::model::{Results, WarningKind};
use stop::Torque;
use style::{Dash, Style, JOINTS};

pub use chart::{downsample, Axis, Band, BandKind, Line, Role, TimeChart, XyChart};
pub use compare::{
    compare_beam_chart, compare_deflection_chart, compare_force_chart, compare_torque_chart, draw_compare_beam, Variant,
};
pub use layout::{Drawn, PlotBox};
pub use panels::{compare_time_chart, full_width, panel_named, time_chart, ComparePanel, RunPanel};
pub use replay::{compare_replay_chart, replay_chart, tip_error_mm};
pub use scene::{auto_exaggeration, draw_scene};
pub use stop::{Impulse, MotionRange};

/// Colours that colour-blind viewers can tell apart (Okabe and Ito) and that stay
/// distinct in grey-scale print.
pub mod palette {
    use plotters::style::RGBColor;

    /// Blue.
    pub const BLUE: RGBColor = RGBColor(0x00, 0x72, 0xB2);
    /// Vermillion.
    pub const VERMILLION: RGBColor = RGBColor(0xD5, 0x5E, 0x00);
    /// Bluish green.
    pub const GREEN: RGBColor = RGBColor(0x00, 0x9E, 0x73);
    /// Reddish purple.
    pub const PURPLE: RGBColor = RGBColor(0xCC, 0x79, 0xA7);
    /// Orange.
    pub const ORANGE: RGBColor = RGBColor(0xE6, 0x9F, 0x00);
    /// Sky blue.
    pub const SKY: RGBColor = RGBColor(0x56, 0xB4, 0xE9);
    /// Near-black, for the current time and the arm.
    pub const INK: RGBColor = RGBColor(0x22, 0x22, 0x22);
    /// Grey, for reference items (the surface at its start position).
    pub const GREY: RGBColor = RGBColor(0x88, 0x88, 0x88);
    /// Light shade for the intervals where contact is lost.
    pub const SHADE: RGBColor = RGBColor(0xF2, 0xD7, 0xA6);
    /// Light shade for the hold after the motion.
    pub const HOLD: RGBColor = RGBColor(0xD6, 0xE4, 0xF0);
    /// Light shade for the spans where the contact point is ambiguous.
    pub const AMBIGUOUS: RGBColor = RGBColor(0xE9, 0xCF, 0xE6);
    /// Light shade for the time after the replay stopped.
    pub const STOPPED: RGBColor = RGBColor(0xE2, 0xE2, 0xE2);
    /// One colour per variant of a comparison, in the order of the option list.
    pub const VARIANTS: [RGBColor; 5] = [INK, BLUE, VERMILLION, GREEN, PURPLE];
}

/// The view choices that change what the charts show (not what is computed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// Show the motor torques u1 = tau1 + tau2, u2 = tau2 instead of tau1, tau2.
    pub motor: bool,
    /// Add the wrist force to the force chart.
    pub wrist: bool,
    /// The sample shown in the scene and marked by the cursor.
    pub time_index: usize,
    /// Beam deflection exaggeration in the scene; `None` picks one.
    pub exaggeration: Option<f64>,
    /// Font size of every text, px.
    pub font_px: u32,
    /// The thinnest line of a chart or the scene, px (0: every line as drawn).
    pub line_px: u32,
    /// Whether the words may give the periods and frequencies of the beam's vibration
    /// (not when a lesson's mystery parameter would follow from them: src/lesson/mystery.rs).
    pub frequencies: bool,
}

/// The charts' font size at one device pixel per CSS pixel, px.
pub const DEFAULT_FONT_PX: u32 = 15;

impl Default for View {
    fn default() -> Self {
        View {
            motor: false,
            wrist: false,
            time_index: 0,
            exaggeration: None,
            font_px: DEFAULT_FONT_PX,
            line_px: 0,
            frequencies: true,
        }
    }
}

/// A chart could not be drawn: the results are empty or inconsistent, or the
/// backend refused (with its message).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("drawing failed: {0}")]
pub struct PlotError(pub String);

/// Converts any drawing error into a [`PlotError`] with its message.
pub(crate) fn fail<E: std::fmt::Display>(e: E) -> PlotError {
    PlotError(e.to_string())
}

/// The index of the last sample, or an error for results without samples.
pub(crate) fn last_index(r: &Results) -> Result<usize, PlotError> {
    r.t.len().checked_sub(1).ok_or_else(|| PlotError("the results have no samples".to_string()))
}

/// The view's sample, clamped to the results.
pub(crate) fn sample_index(r: &Results, view: &View) -> Result<usize, PlotError> {
    Ok(view.time_index.min(last_index(r)?))
}

/// Value `i` of a series, or an error naming it when the results are inconsistent.
pub(crate) fn at(series: &[f64], i: usize, name: &str) -> Result<f64, PlotError> {
    series.get(i).copied().ok_or_else(|| PlotError(format!("the series {name} has no sample {i}")))
}

/// The time of the view's sample.
pub fn cursor_time(r: &Results, view: &View) -> Result<f64, PlotError> {
    at(&r.t, sample_index(r, view)?, "t")
}

/// The legend name of a warning's time span on the time charts.
fn band_label(kind: WarningKind) -> Option<(&'static str, RGBColor)> {
    match kind {
        WarningKind::ContactLost => Some(("contact lost", palette::SHADE)),
        WarningKind::ContactPointAmbiguous => Some(("contact point ambiguous", palette::AMBIGUOUS)),
        WarningKind::LargeDeflection | WarningKind::ModesNotConverged => None,
    }
}

/// The shaded spans of a run: the hold after the motion, and every warning that has
/// a time span (read from its kind, never its text).
pub fn bands(r: &Results) -> Vec<Band> {
    let mut out = Vec::new();
    let t_end = r.t.last().copied().unwrap_or(0.0);
    if t_end > r.params.duration {
        let (from, color, kind) = (r.params.duration, palette::HOLD, BandKind::Hold);
        out.push(Band { from, to: t_end, color, kind, label: "hold".to_string() });
    }
    for w in &r.diagnostics.warnings {
        if let (Some((label, color)), Some(from), Some(to)) = (band_label(w.kind), w.from, w.to) {
            out.push(Band { from, to, color, kind: BandKind::Warning, label: label.to_string() });
        }
    }
    out
}

/// The end of the time axis: the last sample (the end of the hold).
pub(crate) fn t_end(r: &Results) -> f64 {
    r.t.last().copied().unwrap_or(r.params.duration)
}

/// The axis of the torque charts.
pub(crate) const TORQUE: Axis = Axis { name: "torque", unit: "N m" };

/// Joint torques against time: flexible solid, rigid dashed, joint 2's marked with
/// circles (or the motor torques, u2's marked).
/// With a hold, the range is the motion's and the stop's impulses are marked
/// (docs/model.md §6.1).
pub fn torque_chart(r: &Results, view: &View, width: usize) -> Result<TimeChart, PlotError> {
    let (title, names, series): (&str, [&str; 2], [&[f64]; 2]) = if view.motor {
        ("Motor torques", ["u1", "u2"], [&r.motor1, &r.motor2])
    } else {
        ("Joint torques", ["tau1", "tau2"], [&r.tau1, &r.tau2])
    };
    let all = [
        Torque::of(r, names[0], palette::BLUE, series[0]),
        Torque::of(r, names[1], palette::VERMILLION, series[1]),
        Torque::rigid("tau1 rigid", palette::BLUE, &r.tau1_rigid),
        Torque::rigid("tau2 rigid", palette::VERMILLION, &r.tau2_rigid),
    ];
    // The motor torques alone; or tau solid and the rigid ones dashed.
    let torques = &all[..if view.motor { 2 } else { 4 }];
    let mut lines = Vec::new();
    for (i, s) in torques.iter().enumerate() {
        let line = Line::new(s.name, TORQUE.unit, s.color, downsample(&r.t, s.values, width)).styled(JOINTS[i % 2]);
        lines.push(if i >= 2 { line.role(Role::Rigid).styled(JOINTS[i % 2].dashed_as(Dash::LongDash)) } else { line });
    }
    let mut chart = one_run_chart(r, view, title, TORQUE, lines)?;
    chart.range = stop::motion_range(r, torques, true);
    Ok(chart)
}

/// Contact force against time: normal force, fx, fy (and the wrist force magnitude).
pub fn force_chart(r: &Results, view: &View, width: usize) -> Result<TimeChart, PlotError> {
    let other = |name: &str, color, values: &[f64], dash| {
        Line::new(name, "N", color, downsample(&r.t, values, width)).role(Role::Other).styled(Style::dashed(dash))
    };
    let mut lines = vec![
        Line::new("fn", "N", palette::INK, downsample(&r.t, &r.f_normal, width)),
        other("fx", palette::BLUE, &r.fx, Dash::ShortDash),
        other("fy", palette::VERMILLION, &r.fy, Dash::DashDot),
    ];
    if view.wrist {
        let wrist: Vec<f64> = r.wrist_fx.iter().zip(&r.wrist_fy).map(|(x, y)| libm::hypot(*x, *y)).collect();
        // Its peak is said as |wrist|: the name between bars.
        lines.push(other("wrist", palette::GREEN, &wrist, Dash::LongDash).labelled("|wrist|".to_string()));
    }
    one_run_chart(r, view, "Contact force", Axis { name: "force", unit: "N" }, lines)
}

/// A time chart of one run: its bands (hold, lost contact, warnings' spans), the
/// cursor at the view's time, the time axis through the hold, one legend row a line.
fn one_run_chart(
    r: &Results,
    view: &View,
    title: impl Into<String>,
    y: Axis,
    lines: Vec<Line>,
) -> Result<TimeChart, PlotError> {
    Ok(TimeChart {
        title: title.into(),
        y,
        lines,
        bands: bands(r),
        cursor: Some(cursor_time(r, view)?),
        t_end: t_end(r),
        extra_legend: Vec::new(),
        legend_per_line: true,
        range: None,
    })
}

/// The flexible part of the joint torques, tau_j - tau_j_rigid, on its own scale.
/// Where one joint's part is ten times smaller than the other's over the motion
/// (tau1's is, at the defaults: the hubs' slope inertias act on tau2 only) it is drawn
/// magnified by a round factor that its label states, so that both can be read. With a
/// hold, the range is the motion's and the stop's impulses are marked (docs/model.md §6.1).
pub fn flex_torque_chart(r: &Results, view: &View, width: usize) -> Result<TimeChart, PlotError> {
    let diff = |a: &[f64], b: &[f64]| -> Vec<f64> { a.iter().zip(b).map(|(x, y)| x - y).collect() };
    let mut parts = [diff(&r.tau1, &r.tau1_rigid), diff(&r.tau2, &r.tau2_rigid)];
    let peaks = parts.each_ref().map(|v| r.motion(v).iter().fold(0.0f64, |m, x| m.max(x.abs())));
    let names = ["tau1 - tau1 rigid", "tau2 - tau2 rigid"];
    let mut labels = names.map(str::to_string);
    let (small, large) = if peaks[0] < peaks[1] { (0, 1) } else { (1, 0) };
    let mut scales = [1.0; 2];
    if peaks[small] > 0.0 && peaks[large] >= 10.0 * peaks[small] {
        let factor = scene::round_factor(peaks[large] / peaks[small]);
        parts[small].iter_mut().for_each(|x| *x *= factor);
        labels[small] = format!("{}, x {factor}", labels[small]);
        scales[small] = factor;
    }
    let torques = [
        Torque { scale: scales[0], ..Torque::of(r, &labels[0], palette::BLUE, &parts[0]) },
        Torque { scale: scales[1], ..Torque::of(r, &labels[1], palette::VERMILLION, &parts[1]) },
    ];
    let line = |j: usize| {
        let s = &torques[j];
        let line = Line::new(names[j], TORQUE.unit, s.color, downsample(&r.t, s.values, width));
        Line { scale: s.scale, ..line.labelled(s.name.to_string()).styled(JOINTS[j]) }
    };
    let lines = vec![line(0), line(1)];
    let mut chart = one_run_chart(r, view, "Flexible part of the joint torques", TORQUE, lines)?;
    chart.range = stop::motion_range(r, &torques, true);
    Ok(chart)
}

/// The modal part of the deflection at mid-span, sum_k v_k(l2/2) zeta_k(t), m, per sample.
pub fn modal_mid_span(r: &Results) -> Vec<f64> {
    let p = &r.params;
    let shapes: Vec<f64> = (1..=r.zeta.columns()).map(|k| mode_shape(k, 0.5 * p.l2, p.l2, p.rho2)).collect();
    r.zeta.rows().map(|row| row.iter().zip(&shapes).map(|(z, v)| z * v).sum()).collect()
}

/// The deflection at mid-span over time, in mm.
pub fn deflection_chart(r: &Results, view: &View, width: usize) -> Result<TimeChart, PlotError> {
    let mm: Vec<f64> = r.w_mid.iter().map(|x| 1e3 * x).collect();
    one_run_chart(
        r,
        view,
        "Deflection at mid-span",
        Axis { name: "w", unit: "mm" },
        vec![Line::new("w(l2/2)", "mm", palette::BLUE, downsample(&r.t, &mm, width))],
    )
}

/// The modal part of the mid-span deflection, sum_k v_k(l2/2) zeta_k, on its own
/// scale (beside the whole deflection, which the quasi-static shapes h f + q p dominate), in mm.
pub fn modal_chart(r: &Results, view: &View, width: usize) -> Result<TimeChart, PlotError> {
    let mm: Vec<f64> = modal_mid_span(r).iter().map(|x| 1e3 * x).collect();
    one_run_chart(
        r,
        view,
        "Modal part at mid-span, sum v_k zeta_k",
        Axis { name: "", unit: "mm" },
        vec![Line::new("modal part", "mm", palette::VERMILLION, downsample(&r.t, &mm, width))],
    )
}

/// Draws a time chart on the whole drawing area.
pub fn draw_time_chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &TimeChart,
    view: &View,
) -> Result<Drawn, PlotError> {
    let mut drawn = Drawn::default();
    chart::draw_time(area, chart, (view.font_px, view.line_px), &mut drawn)?;
    Ok(drawn)
}

/// The beam shape of sample `i` in mm, as (x, w) points.
pub(crate) fn shape_mm(r: &Results, i: usize) -> Result<Vec<(f64, f64)>, PlotError> {
    let row = r.w.row(i).ok_or_else(|| PlotError(format!("the beam shape has no sample {i}")))?;
    Ok(r.beam_x.iter().zip(row).map(|(x, w)| (*x, 1e3 * w)).collect())
}

/// The beam shape w(x) at six evenly spaced times of the motion and at the view's
/// time ("now", the last line), in mm.
pub fn beam_chart(r: &Results, view: &View) -> Result<XyChart, PlotError> {
    let last = last_index(r)?;
    let mut lines = Vec::new();
    let colors = [palette::SKY, palette::BLUE, palette::GREEN, palette::ORANGE, palette::VERMILLION, palette::PURPLE];
    let stop = r.t.iter().rposition(|t| *t <= r.params.duration).unwrap_or(last);
    for (j, (color, style)) in colors.iter().zip(style::BEAM_TIMES).enumerate() {
        let i = j * stop / 5;
        lines.push(Line::new(&format!("{:.2} s", at(&r.t, i, "t")?), "mm", *color, shape_mm(r, i)?).styled(style));
    }
    let now = sample_index(r, view)?;
    let mut current = Line::new(&format!("now {:.2} s", at(&r.t, now, "t")?), "mm", palette::INK, shape_mm(r, now)?);
    current.width = 3;
    lines.push(current);
    Ok(beam_xy("Beam shape w(x)".to_string(), lines, r.params.l2))
}

/// Draws the beam shape w(x) at six evenly spaced times and at the view's time, in mm.
pub fn draw_beam<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    r: &Results,
    view: &View,
) -> Result<Drawn, PlotError> {
    draw_xy_chart(area, &beam_chart(r, view)?, view)
}

/// A chart of beam shapes (x in m along link 2 from 0 to `l2`, w in mm).
pub(crate) fn beam_xy(title: String, lines: Vec<Line>, l2: f64) -> XyChart {
    XyChart {
        title,
        x: Axis { name: "x along link 2", unit: "m" },
        y: Axis { name: "w", unit: "mm" },
        lines,
        x_range: (0.0, if l2 > 0.0 { l2 } else { 1.0 }),
        log_x: false,
        marker: None,
        dots: false,
    }
}

/// Draws an x-y chart on the whole drawing area.
pub fn draw_xy_chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &XyChart,
    view: &View,
) -> Result<Drawn, PlotError> {
    let mut drawn = Drawn::default();
    area.fill(&WHITE).map_err(fail)?;
    chart::draw_xy(area, chart, (view.font_px, view.line_px), &mut drawn)?;
    Ok(drawn)
}

/// Draws the four panels of one result into a 2 x 2 grid: torques, force, beam, scene.
pub fn draw_dashboard<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    r: &Results,
    view: &View,
) -> Result<(), PlotError> {
    area.fill(&WHITE).map_err(fail)?;
    let panels = area.split_evenly((2, 2));
    let width = panels[0].dim_in_pixel().0 as usize;
    draw_time_chart(&panels[0], &torque_chart(r, view, width)?, view)?;
    draw_time_chart(&panels[1], &force_chart(r, view, width)?, view)?;
    draw_beam(&panels[2], r, view)?;
    draw_scene(&panels[3], r, view)?;
    area.present().map_err(fail)
}
