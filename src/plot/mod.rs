//! Every chart of flexarm, drawn on any plotters `DrawingBackend`: the canvas in the
//! page, SVG in tests and figures. The same functions draw the same pictures
//! everywhere; only the backend differs.
//!
//! The charts: joint torques, contact force, beam shape and the scene, each for one
//! result, and the compare views that overlay the five surface profiles.

mod chart;
pub mod figures;
mod scene;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::model::{Results, SurfaceProfile};

pub use chart::{downsample, Line, TimeChart};
pub use scene::{auto_exaggeration, draw_scene};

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
    /// One colour per surface profile, in the order of [`super::SURFACE_PROFILES`].
    pub const PROFILES: [RGBColor; 5] = [INK, BLUE, VERMILLION, GREEN, PURPLE];
}

/// The five surface profiles in display order, with their names.
pub const SURFACE_PROFILES: [(SurfaceProfile, &str); 5] = [
    (SurfaceProfile::Stationary, "stationary"),
    (SurfaceProfile::Sine, "sine"),
    (SurfaceProfile::Polynomial, "polynomial"),
    (SurfaceProfile::Gaussian, "gaussian"),
    (SurfaceProfile::Parabolic, "parabolic"),
];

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
}

impl Default for View {
    fn default() -> Self {
        View { motor: false, wrist: false, time_index: 0, exaggeration: None, font_px: 15 }
    }
}

/// A chart could not be drawn (the backend refused).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("drawing failed: {0}")]
pub struct PlotError(pub String);

/// Converts any drawing error into a [`PlotError`].
pub(crate) fn fail<E: std::fmt::Debug>(e: E) -> PlotError {
    PlotError(format!("{e:?}"))
}

/// The time of the view's sample, clamped to the results.
pub fn cursor_time(r: &Results, view: &View) -> f64 {
    r.t[view.time_index.min(r.t.len() - 1)]
}

/// Joint torques against time: flexible solid, rigid dashed (or the motor torques).
pub fn torque_chart(r: &Results, view: &View, width: usize) -> TimeChart {
    let (title, names, series): (&str, [&str; 2], [&[f64]; 2]) = if view.motor {
        ("Motor torques", ["u1", "u2"], [&r.motor1, &r.motor2])
    } else {
        ("Joint torques", ["tau1", "tau2"], [&r.tau1, &r.tau2])
    };
    let mut lines = vec![
        Line::solid(names[0], palette::BLUE, downsample(&r.t, series[0], width)),
        Line::solid(names[1], palette::VERMILLION, downsample(&r.t, series[1], width)),
    ];
    if !view.motor {
        lines.push(Line::dashed("tau1 rigid", palette::BLUE, downsample(&r.t, &r.tau1_rigid, width)));
        lines.push(Line::dashed("tau2 rigid", palette::VERMILLION, downsample(&r.t, &r.tau2_rigid, width)));
    }
    TimeChart {
        title: title.to_string(),
        y_label: "torque (N m)".to_string(),
        lines,
        shaded: r.diagnostics.contact_lost_intervals.clone(),
        cursor: Some(cursor_time(r, view)),
        duration: r.params.duration,
    }
}

/// Contact force against time: normal force, fx, fy (and the wrist force magnitude).
pub fn force_chart(r: &Results, view: &View, width: usize) -> TimeChart {
    let mut lines = vec![
        Line::solid("fn", palette::INK, downsample(&r.t, &r.f_normal, width)),
        Line::solid("fx", palette::BLUE, downsample(&r.t, &r.fx, width)),
        Line::solid("fy", palette::VERMILLION, downsample(&r.t, &r.fy, width)),
    ];
    if view.wrist {
        let wrist: Vec<f64> = r.wrist_fx.iter().zip(&r.wrist_fy).map(|(x, y)| x.hypot(*y)).collect();
        lines.push(Line::dashed("|wrist|", palette::GREEN, downsample(&r.t, &wrist, width)));
    }
    TimeChart {
        title: "Contact force".to_string(),
        y_label: "force (N)".to_string(),
        lines,
        shaded: r.diagnostics.contact_lost_intervals.clone(),
        cursor: Some(cursor_time(r, view)),
        duration: r.params.duration,
    }
}

/// tau1 (solid) and tau2 (dashed), or u1 and u2, of every surface profile.
pub fn compare_torque_chart(runs: &[(&str, &Results)], view: &View, width: usize) -> TimeChart {
    let mut lines = Vec::new();
    for (i, (name, r)) in runs.iter().enumerate() {
        let color = palette::PROFILES[i % palette::PROFILES.len()];
        let (a, b) = if view.motor { (&r.motor1, &r.motor2) } else { (&r.tau1, &r.tau2) };
        let (la, lb) = if view.motor { ("u1", "u2") } else { ("tau1", "tau2") };
        lines.push(Line::solid(&format!("{la} {name}"), color, downsample(&r.t, a, width)));
        lines.push(Line::dashed(&format!("{lb} {name}"), color, downsample(&r.t, b, width)));
    }
    let first = runs.first().map(|(_, r)| *r);
    TimeChart {
        title: if view.motor { "Motor torques, all surface profiles" } else { "Joint torques, all surface profiles" }
            .to_string(),
        y_label: "torque (N m)".to_string(),
        lines,
        shaded: Vec::new(),
        cursor: first.map(|r| cursor_time(r, view)),
        duration: first.map_or(1.0, |r| r.params.duration),
    }
}

/// The normal contact force of every surface profile.
pub fn compare_force_chart(runs: &[(&str, &Results)], view: &View, width: usize) -> TimeChart {
    let lines = runs
        .iter()
        .enumerate()
        .map(|(i, (name, r))| {
            Line::solid(&format!("fn {name}"), palette::PROFILES[i % 5], downsample(&r.t, &r.f_normal, width))
        })
        .collect();
    let first = runs.first().map(|(_, r)| *r);
    TimeChart {
        title: "Normal contact force, all surface profiles".to_string(),
        y_label: "force (N)".to_string(),
        lines,
        shaded: Vec::new(),
        cursor: first.map(|r| cursor_time(r, view)),
        duration: first.map_or(1.0, |r| r.params.duration),
    }
}

/// Draws a time chart on the whole drawing area.
pub fn draw_time_chart<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &TimeChart,
    view: &View,
) -> Result<(), PlotError> {
    chart::draw(area, chart, view.font_px)
}

/// The beam shape w(x) at six evenly spaced times and at the view's time, in mm.
pub fn draw_beam<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, r: &Results, view: &View) -> Result<(), PlotError> {
    let samples = r.t.len();
    let shape_mm = |i: usize| r.beam_x.iter().zip(&r.w[i]).map(|(x, w)| (*x, 1e3 * w)).collect();
    let mut lines = Vec::new();
    let colors = [palette::SKY, palette::BLUE, palette::GREEN, palette::ORANGE, palette::VERMILLION, palette::PURPLE];
    for (j, color) in colors.iter().enumerate() {
        let i = j * (samples - 1) / 5;
        lines.push(Line::solid(&format!("t = {:.2} s", r.t[i]), *color, shape_mm(i)));
    }
    let now = view.time_index.min(samples - 1);
    let mut current = Line::solid(&format!("now {:.2} s", r.t[now]), palette::INK, shape_mm(now));
    current.width = 3;
    lines.push(current);
    chart::draw_xy(area, "Beam shape w(x)", "x along link 2 (m)", "w (mm)", &lines, (0.0, r.params.l2), view.font_px)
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
    draw_time_chart(&panels[0], &torque_chart(r, view, width), view)?;
    draw_time_chart(&panels[1], &force_chart(r, view, width), view)?;
    draw_beam(&panels[2], r, view)?;
    draw_scene(&panels[3], r, view)?;
    area.present().map_err(fail)
}
