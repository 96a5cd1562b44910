//! The charts for readers who cannot see them: each chart in words, its numbers as a
//! table, the cursor's values as a sentence and its main series for listening.

use wasm_bindgen::prelude::*;

use super::{plot_error, to_js, view_of, view_options, Comparison, Simulation};
use crate::model::Choice;
use crate::plot::describe::{
    comparison_description, comparison_readout, comparison_sound, comparison_table, run_description, run_readout,
    run_sound, run_table,
};
use crate::plot::{self, ComparePanel, RunPanel, View};

/// The chart named `panel` and the view of the options `view`.
fn chart<P: Choice>(panel: &str, view: JsValue) -> Result<(P, View), JsValue> {
    let (view, _) = view_of(&view_options(view)?)?;
    Ok((plot::panel_named(panel).map_err(plot_error)?, view))
}

/// The view at sample `time_index` and its `panels` (the readout's charts; `torque`
/// and `force` when absent).
fn readout_view<P: Choice>(time_index: usize, view: JsValue) -> Result<(View, Vec<P>), JsValue> {
    let o = view_options(view)?;
    let (mut view, _) = view_of(&o)?;
    view.time_index = time_index;
    let mut panels = Vec::new();
    match &o.panels {
        Some(names) => {
            for name in names {
                panels.push(plot::panel_named(name).map_err(plot_error)?);
            }
        }
        None => {
            for name in ["torque", "force"] {
                panels.push(plot::panel_named(name).map_err(plot_error)?);
            }
        }
    }
    Ok((view, panels))
}

#[wasm_bindgen]
impl Simulation {
    /// A chart in words, `{label, description}`: what is plotted, the extremes and
    /// their times, the last values, the sign changes, the hold's oscillation and the
    /// warnings' spans (the panels of `draw`).
    pub fn describe(&self, panel: &str, view: JsValue) -> Result<JsValue, JsValue> {
        let (panel, view) = chart::<RunPanel>(panel, view)?;
        to_js(&run_description(&self.results, panel, &view).map_err(plot_error)?)
    }

    /// A chart's numbers, `{caption, columns: [{name, unit}], rows}`: the CSV's series
    /// at at most 50 evenly spaced samples (first and last included); the beam as x
    /// against w at the cursor; the scene as one row at the cursor.
    pub fn table(&self, panel: &str, view: JsValue) -> Result<JsValue, JsValue> {
        let (panel, view) = chart::<RunPanel>(panel, view)?;
        to_js(&run_table(&self.results, panel, &view).map_err(plot_error)?)
    }

    /// The values of the view's time charts (`view.panels`) at sample `time_index`,
    /// one sentence: "t = 2.50 s: tau1 0.123 N m, tau2 0.861 N m, fn 1.02 N."
    pub fn readout(&self, time_index: usize, view: JsValue) -> Result<String, JsValue> {
        let (view, panels) = readout_view::<RunPanel>(time_index, view)?;
        run_readout(&self.results, &panels, &view).map_err(plot_error)
    }

    /// A time chart's main series for listening, `{title, unit, t_end, range, series:
    /// [{name, scale, t, y}]}`, each a few hundred points as drawn; null for the beam
    /// and the scene.
    pub fn sound(&self, panel: &str, view: JsValue) -> Result<JsValue, JsValue> {
        let (panel, view) = chart::<RunPanel>(panel, view)?;
        to_js(&run_sound(&self.results, panel, &view).map_err(plot_error)?)
    }
}

#[wasm_bindgen]
impl Comparison {
    /// A chart of the variants in words, `{label, description}`: the variants with the
    /// largest and the smallest peak of each series, and each one's peak.
    pub fn describe(&self, panel: &str, view: JsValue) -> Result<JsValue, JsValue> {
        let (panel, view) = chart::<ComparePanel>(panel, view)?;
        let d = comparison_description(&self.variants(), &self.label, Some(&self.current), panel, &view);
        to_js(&d.map_err(plot_error)?)
    }

    /// A chart's numbers, `{caption, columns, rows}`: every variant's series side by
    /// side at at most 50 samples, the beams at the cursor, or the current scene.
    pub fn table(&self, panel: &str, view: JsValue) -> Result<JsValue, JsValue> {
        let (panel, view) = chart::<ComparePanel>(panel, view)?;
        to_js(&comparison_table(&self.variants(), Some(&self.current), panel, &view).map_err(plot_error)?)
    }

    /// Every variant's values on the view's time charts at sample `time_index`, one sentence.
    pub fn readout(&self, time_index: usize, view: JsValue) -> Result<String, JsValue> {
        let (view, panels) = readout_view::<ComparePanel>(time_index, view)?;
        comparison_readout(&self.variants(), &panels, &view).map_err(plot_error)
    }

    /// A time chart of the variants for listening: one series a variant (its first
    /// line), as `Simulation.sound`; null for the beam and the scene.
    pub fn sound(&self, panel: &str, view: JsValue) -> Result<JsValue, JsValue> {
        let (panel, view) = chart::<ComparePanel>(panel, view)?;
        to_js(&comparison_sound(&self.variants(), panel, &view).map_err(plot_error)?)
    }
}
