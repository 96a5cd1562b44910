//! The paper's figure set (Figs 4 to 9): for each case of a figure, its torque and
//! force panels side by side, under the figure's title, as the paper captions them.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{draw_time_chart, fail, force_chart, last_index, torque_chart, PlotError, View};
use crate::model::presets::Preset;
use crate::model::Results;

/// Pixel size of a figure with `rows` cases.
pub fn figure_size(rows: usize) -> (u32, u32) {
    (1200, 60 + 380 * rows.max(1) as u32)
}

/// Draws one figure: a row per case (torques left, contact force right), each row
/// titled with the paper's caption.
pub fn draw_figure<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    cases: &[(Preset, Results)],
) -> Result<(), PlotError> {
    area.fill(&WHITE).map_err(fail)?;
    let view = View { font_px: 16, ..View::default() };
    let body = area.titled(title, (FontFamily::SansSerif, 24).into_font()).map_err(fail)?;
    let rows = body.split_evenly((cases.len().max(1), 2));
    for (k, (preset, r)) in cases.iter().enumerate() {
        let width = rows[2 * k].dim_in_pixel().0 as usize;
        let view = View { time_index: last_index(r)?, ..view };
        let mut torque = torque_chart(r, &view, width)?;
        torque.title = format!("{}: joint torques", preset.title());
        torque.cursor = None;
        let mut force = force_chart(r, &view, width)?;
        force.title = format!("{}: contact force", preset.title());
        force.cursor = None;
        draw_time_chart(&rows[2 * k], &torque, &view)?;
        draw_time_chart(&rows[2 * k + 1], &force, &view)?;
    }
    area.present().map_err(fail)
}
