//! The solver and the charts for JavaScript (compiled only for wasm32): the only
//! module that knows wasm-bindgen and web-sys.
//!
//! Params go in as a plain JS object with the keys of `flexarm defaults`; results come
//! out as a [`Simulation`] whose series are `Float64Array`s; a refused input throws a
//! JS `Error` whose `message` is the solver's and whose `param` names the parameter.
//! Charts draw on any canvas 2D context, offscreen (in the page's worker) or not,
//! and say what they drew where.

mod context2d;
mod convert;
mod describe;
mod sweep;
mod tables;

use std::cell::RefCell;
use std::rc::Rc;

use js_sys::{Error, Float64Array, Reflect};
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;

pub use context2d::{Context2d, ContextBackend, TextBox};
pub(crate) use convert::to_js;
use convert::value_of;
pub use tables::{compare_columns, compare_keys, default_params, param_table, presets, warning_kinds, COMPARE_KEYS};

use crate::model::spec::{self, Domain};
use crate::model::sweep::SweepRow;
use crate::model::validate::check_budget;
use crate::model::{FlexError, Params, Results};
use crate::plot::describe::figures::{FigureRow, FigureView};
use crate::plot::{self, ComparePanel, Drawn, PlotError, RunPanel, View};

/// Installs the panic hook: a Rust panic writes its message and place to
/// `console.error` (the page collects it) before the wasm traps.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| web_sys::console::error_1(&info.to_string().into())));
}

/// Panics on purpose, so the page tests can check that a panic inside the solver
/// shows the error banner instead of leaving a blank or frozen page. Only in the
/// testing wasm (the `testing` feature): the page's own wasm has no such export.
#[cfg(feature = "testing")]
#[wasm_bindgen(js_name = panicForTesting)]
pub fn panic_for_testing() {
    panic!("a deliberate panic, for the page tests");
}

/// A JS `Error` carrying the solver's message and, as `param`, the parameter's name.
fn js_error(e: &FlexError) -> JsValue {
    let error = Error::new(&e.to_string());
    // Setting a property on a fresh Error object cannot fail.
    let _ = Reflect::set(&error, &"param".into(), &e.param().into());
    error.into()
}

fn plot_error(e: PlotError) -> JsValue {
    Error::new(&e.to_string()).into()
}

/// Reads params from a JS object, through JSON values so that unknown keys and bad
/// values give the same errors as the command line.
fn params_from_js(value: JsValue) -> Result<Params, JsValue> {
    let json =
        value_of(&value).map_err(|message| js_error(&FlexError::Parse { param: "params".to_string(), message }))?;
    Params::from_value(json).map_err(|e| js_error(&e))
}

/// Runs one simulation; throws the solver's error for refused input.
#[wasm_bindgen]
pub fn simulate(params: JsValue) -> Result<Simulation, JsValue> {
    let params = params_from_js(params)?;
    crate::model::simulate(&params).map(|results| Simulation { results }).map_err(|e| js_error(&e))
}

/// The view choices as the page sends them.
#[derive(Debug, Default)]
pub(crate) struct ViewOptions {
    motor: bool,
    wrist: bool,
    time_index: usize,
    exaggeration: Option<f64>,
    /// Device pixels per CSS pixel: the text is drawn DEFAULT_FONT_PX CSS pixels high.
    ratio: Option<f64>,
    /// Record every drawn text box and curve, for the layout tests.
    record: bool,
    /// The charts the view shows, for the readout (`torque` and `force` when absent).
    panels: Option<Vec<String>>,
    /// The page's theme (`src/plot/views.rs` THEMES), if not the default.
    theme: Option<String>,
    /// A lesson's mystery parameter, whose giveaways the words leave out.
    mystery: Option<String>,
}

/// Reads the view options (keys in camelCase), each optional, other keys ignored; a
/// wrong value is refused naming its key, with serde's message for its type.
fn view_options(value: JsValue) -> Result<ViewOptions, JsValue> {
    let refused = |e: String| -> JsValue { Error::new(&format!("view options: {e}")).into() };
    let mut o = ViewOptions::default();
    if value.is_undefined() || value.is_null() {
        return Ok(o);
    }
    let serde_json::Value::Object(entries) = value_of(&value).map_err(refused)? else {
        return Err(refused("expected an object".to_string()));
    };
    for (key, v) in &entries {
        let read = match key.as_str() {
            "motor" => Deserialize::deserialize(v).map(|b| o.motor = b),
            "wrist" => Deserialize::deserialize(v).map(|b| o.wrist = b),
            "record" => Deserialize::deserialize(v).map(|b| o.record = b),
            "timeIndex" => Deserialize::deserialize(v).map(|i| o.time_index = i),
            "exaggeration" => Deserialize::deserialize(v).map(|x| o.exaggeration = x),
            "ratio" => Deserialize::deserialize(v).map(|x| o.ratio = x),
            "panels" => Deserialize::deserialize(v).map(|p| o.panels = p),
            "theme" => Deserialize::deserialize(v).map(|t| o.theme = t),
            "mystery" => Deserialize::deserialize(v).map(|m| o.mystery = m),
            _ => Ok(()),
        };
        read.map_err(|e: serde_json::Error| refused(format!("`{key}`: {e}")))?;
    }
    Ok(o)
}

/// The view and the options it came with.
fn view_from_js(value: JsValue) -> Result<(View, ViewOptions), JsValue> {
    let options = view_options(value)?;
    let (view, _) = view_of(&options)?;
    Ok((view, options))
}

fn view_of(o: &ViewOptions) -> Result<(View, bool), JsValue> {
    let ratio = o.ratio.filter(|r| r.is_finite() && *r > 0.0).unwrap_or(1.0);
    let theme = match o.theme.as_deref() {
        None => None,
        Some(id) => Some(plot::views::theme(id).ok_or_else(|| Error::new(&format!("view options: no theme `{id}`")))?),
    };
    let view = View {
        motor: o.motor,
        wrist: o.wrist,
        time_index: o.time_index,
        exaggeration: o.exaggeration.filter(|g| g.is_finite() && *g > 0.0),
        font_px: font_px(ratio * theme.map_or(1.0, |t| t.text_scale)),
        line_px: theme.map_or(0, |t| libm::round(f64::from(t.line_px) * ratio).clamp(1.0, 32.0) as u32),
        frequencies: !o.mystery.as_deref().and_then(crate::lesson::mystery).is_some_and(|m| m.frequencies),
    };
    Ok((view, o.record))
}

/// The font size in device pixels for a pixel ratio (8 to 64 px, whatever the ratio).
fn font_px(ratio: f64) -> u32 {
    libm::round(f64::from(plot::DEFAULT_FONT_PX) * ratio).clamp(8.0, 64.0) as u32
}

/// What a drawing reports to the page: the plotting areas and legends, and with
/// `record` also every text box and curve.
#[derive(Serialize)]
struct Layout {
    width: u32,
    height: u32,
    plots: Vec<plot::PlotBox>,
    legends: Vec<[i32; 4]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    curves: Option<Vec<Vec<(i32, i32)>>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    texts: Option<Vec<TextBox>>,
}

/// Draws on a 2D context with `draw` and returns the layout, turning any failure
/// into a JS error.
fn on_context(
    context: Context2d,
    view: JsValue,
    draw: impl FnOnce(&DrawingArea<ContextBackend, Shift>, &View, usize) -> Result<Drawn, PlotError>,
) -> Result<JsValue, JsValue> {
    let (view, options) = view_from_js(view)?;
    let texts = options.record.then(|| Rc::new(RefCell::new(Vec::new())));
    let backend = ContextBackend::new(context, texts.clone());
    let (width, height) = backend.get_size();
    let area = backend.into_drawing_area();
    let drawn = draw(&area, &view, width as usize).map_err(plot_error)?;
    area.present().map_err(|e| Error::new(&e.to_string()))?;
    let layout = Layout {
        width,
        height,
        plots: drawn.plots,
        legends: drawn.legends,
        curves: options.record.then_some(drawn.curves),
        texts: texts.map(|t| t.take()),
    };
    to_js(&layout)
}

/// The results of one simulation.
#[wasm_bindgen]
pub struct Simulation {
    results: Results,
}

/// The figures the page shows beside the charts.
#[derive(Serialize)]
struct Summary<'a> {
    samples: usize,
    row: SweepRow,
    diagnostics: &'a crate::model::Diagnostics,
    /// The figures beside the charts of each view, without what a mystery hides.
    figures: Figures,
}

/// The figures of the Paper and the Flexible effect views.
#[derive(Serialize)]
struct Figures {
    paper: Vec<FigureRow>,
    flexible: Vec<FigureRow>,
}

#[wasm_bindgen]
impl Simulation {
    /// Number of time samples.
    #[wasm_bindgen(getter)]
    pub fn samples(&self) -> usize {
        self.results.t.len()
    }

    /// The time of sample `i` (clamped to the last), s.
    #[wasm_bindgen(js_name = timeAt)]
    pub fn time_at(&self, i: usize) -> f64 {
        self.results.t.get(i.min(self.results.t.len().saturating_sub(1))).copied().unwrap_or(0.0)
    }

    /// One scalar series of docs/model.md §8 by name (`t`, `tau1`, `fn`, ...).
    pub fn series(&self, name: &str) -> Result<Float64Array, JsValue> {
        self.results
            .columns()
            .into_iter()
            .find(|(column, _)| column.name == name)
            .map(|(_, values)| Float64Array::from(&values[..]))
            .ok_or_else(|| Error::new(&format!("no series named `{name}`")).into())
    }

    /// w(x, t), row after row (samples x beam_points values), m.
    pub fn w(&self) -> Float64Array {
        Float64Array::from(self.results.w.as_slice())
    }

    /// The x positions of the columns of `w`, m.
    #[wasm_bindgen(js_name = beamX)]
    pub fn beam_x(&self) -> Float64Array {
        Float64Array::from(&self.results.beam_x[..])
    }

    /// Modal coordinates, row after row (samples x modes values).
    pub fn zeta(&self) -> Float64Array {
        Float64Array::from(self.results.zeta.as_slice())
    }

    /// Natural frequencies omega_k, rad/s.
    pub fn omega(&self) -> Float64Array {
        Float64Array::from(&self.results.omega[..])
    }

    /// The figures of the page: samples, omega, the sweep-row figures, the diagnostics
    /// and each view's figures in words; without what a lesson's `mystery` parameter
    /// (its key) hides (src/lesson/mystery.rs).
    pub fn summary(&self, mystery: Option<String>) -> Result<JsValue, JsValue> {
        let hides = mystery.as_deref().and_then(crate::lesson::mystery);
        let hidden = hides.map_or(&[][..], |m| m.figures);
        let figures = |view| plot::describe::figures::figures(&self.results, view, hidden, false);
        to_js(&Summary {
            samples: self.results.t.len(),
            row: SweepRow::of(0.0, &self.results),
            diagnostics: &self.results.diagnostics,
            figures: Figures { paper: figures(FigureView::Paper), flexible: figures(FigureView::Flexible) },
        })
    }

    /// The whole result as JSON, with the keys of `flexarm simulate`.
    #[wasm_bindgen(js_name = toJson)]
    pub fn to_json(&self) -> Result<String, JsValue> {
        serde_json::to_string(&self.results).map_err(|e| Error::new(&e.to_string()).into())
    }

    /// The CSV export, the same text as `flexarm simulate --format csv`.
    #[wasm_bindgen(js_name = toCsv)]
    pub fn to_csv(&self) -> String {
        self.results.to_csv()
    }

    /// Draws a chart (`torque`, `force`, `beam`, `scene`, `flex_torque`,
    /// `deflection`, `modal`, and `replay` for a run with a replay) on a 2D context;
    /// returns its layout.
    pub fn draw(&self, panel: &str, context: Context2d, view: JsValue) -> Result<JsValue, JsValue> {
        let r = &self.results;
        let panel: RunPanel = plot::panel_named(panel).map_err(plot_error)?;
        on_context(context, view, |area, view, width| match plot::time_chart(r, panel, view, width) {
            Some(chart) => plot::draw_time_chart(area, &chart?, view),
            None if panel == RunPanel::Beam => plot::draw_beam(area, r, view),
            None => plot::draw_scene(area, r, view),
        })
    }
}

/// The setter of a choice: sets the option of a name, refuses (false) an unknown name.
type SetChoice = fn(&mut Params, &str) -> bool;

/// The key's spec, options and setter if it is a choice the compare view overlays.
fn compare_spec(key: &str) -> Result<(&'static spec::ParamSpec, &'static [&'static str], SetChoice), JsValue> {
    let refused = || {
        js_error(&FlexError::Request {
            param: "compare".to_string(),
            message: format!("`{}` is not a choice to compare; choices: {}", key, COMPARE_KEYS.join(", ")),
        })
    };
    if !COMPARE_KEYS.contains(&key) {
        return Err(refused());
    }
    let spec = spec::find(key).ok_or_else(refused)?;
    match spec.domain {
        Domain::Choice { options, set, .. } => Ok((spec, options, set)),
        _ => Err(refused()),
    }
}

/// The variants of a comparison: `params` with each option of the choice `key`, all
/// checked against the output budget together before any runs (docs/model.md §2).
#[wasm_bindgen(js_name = compareVariants)]
pub fn compare_variants(params: JsValue, key: &str) -> Result<js_sys::Array, JsValue> {
    let base = params_from_js(params)?;
    let (_, options, set) = compare_spec(key)?;
    let variants: Vec<Params> = options
        .iter()
        .map(|o| {
            let mut p = base.clone();
            set(&mut p, o);
            p
        })
        .collect();
    check_budget(&variants.iter().collect::<Vec<_>>()).map_err(|e| js_error(&e))?;
    let out = js_sys::Array::new();
    for (o, p) in options.iter().zip(&variants) {
        let pair = js_sys::Object::new();
        Reflect::set(&pair, &"option".into(), &(*o).into())?;
        Reflect::set(&pair, &"params".into(), &to_js(p)?)?;
        out.push(&pair);
    }
    Ok(out)
}

/// The runs of the compare view, one per option of one choice.
#[wasm_bindgen]
pub struct Comparison {
    label: String,
    current: String,
    runs: Vec<(String, Result<Results, String>)>,
}

/// One variant's row of the compare table: its option and its sweep-row figures.
#[derive(Serialize)]
struct VariantRow<'a> {
    option: &'a str,
    current: bool,
    #[serde(flatten)]
    row: SweepRow,
}

/// The row of a refused variant: its message as given, every figure null.
fn refused_row(value: f64, message: &str) -> SweepRow {
    let error = FlexError::Request { param: String::new(), message: String::new() };
    SweepRow { error: Some(message.to_string()), ..SweepRow::refused(value, &error, false) }
}

#[wasm_bindgen]
impl Comparison {
    /// An empty comparison of the choice `key`, whose current option is `current`.
    #[wasm_bindgen(constructor)]
    pub fn new(key: &str, current: &str) -> Result<Comparison, JsValue> {
        let (spec, ..) = compare_spec(key)?;
        Ok(Comparison { label: spec.label.to_ascii_lowercase(), current: current.to_string(), runs: Vec::new() })
    }

    /// Number of time samples of the variants that ran (they share one time grid).
    #[wasm_bindgen(getter)]
    pub fn samples(&self) -> usize {
        self.first().map_or(0, |r| r.t.len())
    }

    /// The time of sample `i` (clamped to the last), s.
    #[wasm_bindgen(js_name = timeAt)]
    pub fn time_at(&self, i: usize) -> f64 {
        self.first().and_then(|r| r.t.get(i.min(r.t.len().saturating_sub(1))).copied()).unwrap_or(0.0)
    }

    fn first(&self) -> Option<&Results> {
        self.runs.iter().find_map(|(_, r)| r.as_ref().ok())
    }

    /// Adds a variant's run (the simulation is moved in).
    pub fn push(&mut self, option: &str, sim: Simulation) {
        self.runs.push((option.to_string(), Ok(sim.results)));
    }

    /// Adds a refused variant with its message.
    #[wasm_bindgen(js_name = pushRefused)]
    pub fn push_refused(&mut self, option: &str, message: &str) {
        self.runs.push((option.to_string(), Err(message.to_string())));
    }

    /// Each variant's figures: [{option, current, error, peak_abs_tau1, ...}].
    pub fn rows(&self) -> Result<JsValue, JsValue> {
        let rows: Vec<VariantRow> = self
            .runs
            .iter()
            .enumerate()
            .map(|(i, (option, run))| VariantRow {
                option,
                current: *option == self.current,
                row: match run {
                    Ok(r) => SweepRow::of(i as f64, r),
                    Err(message) => refused_row(i as f64, message),
                },
            })
            .collect();
        to_js(&rows)
    }

    /// The variants that ran, by option.
    fn variants(&self) -> Vec<plot::Variant<'_>> {
        self.runs.iter().filter_map(|(o, r)| r.as_ref().ok().map(|r| (o.as_str(), r))).collect()
    }

    /// Draws a chart of every variant that ran (`torque`, `force`, `beam`, and
    /// `replay` when the base params ask for a replay), or the current variant's `scene`.
    pub fn draw(&self, panel: &str, context: Context2d, view: JsValue) -> Result<JsValue, JsValue> {
        let runs = self.variants();
        let what = self.label.as_str();
        let current = self.runs.iter().find(|(o, _)| *o == self.current).and_then(|(_, r)| r.as_ref().ok());
        let panel: ComparePanel = plot::panel_named(panel).map_err(plot_error)?;
        on_context(context, view, |area, view, width| match plot::compare_time_chart(&runs, what, panel, view, width) {
            Some(chart) => plot::draw_time_chart(area, &chart?, view),
            None if panel == ComparePanel::Beam => plot::draw_compare_beam(area, &runs, view),
            None => match current.or(runs.first().map(|(_, r)| *r)) {
                Some(r) => plot::draw_scene(area, r, view),
                None => Err(PlotError("no variant ran".to_string())),
            },
        })
    }
}
