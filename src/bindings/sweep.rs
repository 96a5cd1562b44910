//! The page's sweep (docs/model.md §10.6), run one value at a time by the worker.

use js_sys::Float64Array;
use wasm_bindgen::prelude::*;

use super::{js_error, on_context, params_from_js, plot_error, to_js, view_options, Context2d};
use crate::model::spec;
use crate::model::sweep::{sweep_csv, sweep_row, sweep_values, SweepRequest, SweepRow};
use crate::model::Params;
use crate::plot::describe::{sweep_description, sweep_table};
use crate::plot::panel_named;
use crate::plot::sweep::{draw_sweep, SweepAxis, SweepPanel};

/// A sweep in progress (docs/model.md §10.6): the request checked once, then one
/// run per call, so the page's worker can report progress and stop between runs.
#[wasm_bindgen]
pub struct SweepTable {
    base: Params,
    spec: &'static spec::ParamSpec,
    log: bool,
    values: Vec<f64>,
    rows: Vec<SweepRow>,
}

#[wasm_bindgen]
impl SweepTable {
    /// Checks the request (`flexarm sweep --param key --from from --to to --n n [--log]`)
    /// before anything runs; throws its refusal.
    #[wasm_bindgen(constructor)]
    pub fn new(params: JsValue, key: &str, from: f64, to: f64, n: usize, log: bool) -> Result<SweepTable, JsValue> {
        let base = params_from_js(params)?;
        let request = SweepRequest { key: key.to_string(), from, to, n, log };
        let (spec, values) = sweep_values(&request).map_err(|e| js_error(&e))?;
        Ok(SweepTable { base, spec, log, values, rows: Vec::new() })
    }

    /// How many runs the sweep has.
    #[wasm_bindgen(getter)]
    pub fn total(&self) -> usize {
        self.values.len()
    }

    /// How many have run.
    #[wasm_bindgen(getter)]
    pub fn done(&self) -> usize {
        self.rows.len()
    }

    /// Runs the next value; false when every value has run.
    #[wasm_bindgen(js_name = runNext)]
    pub fn run_next(&mut self) -> bool {
        match self.values.get(self.rows.len()) {
            Some(v) => {
                self.rows.push(sweep_row(&self.base, self.spec, *v));
                true
            }
            None => false,
        }
    }

    /// The values of the sweep (as `value` in the rows), in the parameter's units.
    pub fn values(&self) -> Float64Array {
        Float64Array::from(&self.values[..])
    }

    /// The rows so far.
    pub fn rows(&self) -> Result<JsValue, JsValue> {
        to_js(&self.rows)
    }

    /// The CSV of the rows, the same text as `flexarm sweep ... --format csv`.
    pub fn csv(&self) -> String {
        sweep_csv(&self.rows)
    }

    /// The rows so far with their values in the control's units (degrees for angles),
    /// and the axis the charts label them with.
    fn shown(&self) -> (Vec<SweepRow>, SweepAxis) {
        let (scale, unit) = self.spec.control().map_or((1.0, self.spec.unit), |c| (c.scale, c.unit));
        let shown: Vec<SweepRow> = self.rows.iter().map(|r| SweepRow { value: r.value / scale, ..r.clone() }).collect();
        let l2 = self.rows.iter().map(|r| if self.spec.key == "l2" { r.value } else { self.base.l2 }).collect();
        let axis = SweepAxis {
            name: self.spec.label,
            unit,
            log: self.log,
            current: self.spec.number(&self.base).map(|v| v / scale),
            l2,
        };
        (shown, axis)
    }

    /// Draws a panel (`torque`, `force`, `deflection`, `energy`, and `replay` when the
    /// base params ask for a replay) of the rows so far, with a marker at `current`
    /// (the parameter's value in the base params).
    pub fn draw(&self, panel: &str, context: Context2d, view: JsValue) -> Result<JsValue, JsValue> {
        let panel: SweepPanel = panel_named(panel).map_err(plot_error)?;
        let (shown, axis) = self.shown();
        on_context(context, view, |area, view, _| draw_sweep(area, panel, &shown, &axis, view))
    }

    /// A panel in words: `{label, description}` (the trend of each figure against the
    /// swept value, where it is largest, the refused values).
    pub fn describe(&self, panel: &str, view: JsValue) -> Result<JsValue, JsValue> {
        view_options(view)?;
        let panel: SweepPanel = panel_named(panel).map_err(plot_error)?;
        let (shown, axis) = self.shown();
        to_js(&sweep_description(panel, &shown, &axis))
    }

    /// A panel's numbers: `{caption, columns: [{name, unit}], rows}`, the swept value in
    /// the axis's units and each figure as charted (null for a refused value), at most
    /// 50 rows.
    pub fn table(&self, panel: &str, view: JsValue) -> Result<JsValue, JsValue> {
        view_options(view)?;
        let panel: SweepPanel = panel_named(panel).map_err(plot_error)?;
        let (shown, axis) = self.shown();
        to_js(&sweep_table(panel, &shown, &axis))
    }
}
