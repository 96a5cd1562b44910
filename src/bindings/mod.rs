//! The solver and the charts for JavaScript (compiled only for wasm32): the only
//! module that knows wasm-bindgen and web-sys.
//!
//! Params go in as a plain JS object with the keys of `flexarm defaults`; results come
//! out as a [`Simulation`] whose series are `Float64Array`s; a refused input throws a
//! JS `Error` whose `message` is the solver's and whose `param` names the parameter.

mod canvas;

use js_sys::{Error, Float64Array, Reflect};
use plotters::prelude::*;
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;
use web_sys::HtmlCanvasElement;

use crate::model::{FlexError, Params, Results};
use crate::plot::{self, View};

/// Installs the panic hook, so a Rust panic reaches the console with its message.
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// Panics on purpose, so the page tests can check that a panic inside the solver
/// shows the error banner instead of leaving a blank or frozen page.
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

fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsValue> {
    value.serialize(&serde_wasm_bindgen::Serializer::json_compatible()).map_err(|e| Error::new(&e.to_string()).into())
}

/// Reads params from a JS object, through JSON values so that unknown keys and bad
/// values give the same errors as the command line.
fn params_from_js(value: JsValue) -> Result<Params, JsValue> {
    let json: serde_json::Value = serde_wasm_bindgen::from_value(value)
        .map_err(|e| js_error(&FlexError::Parse { param: "params".to_string(), message: e.to_string() }))?;
    Params::from_value(json).map_err(|e| js_error(&e))
}

/// The default params (MODEL.md section 2) as a JS object.
#[wasm_bindgen(js_name = defaultParams)]
pub fn default_params() -> Result<JsValue, JsValue> {
    to_js(&Params::default())
}

/// The paper's cases (Figs 4 to 9) as [{id, figure, title, joint_profile, surface_profile}].
#[wasm_bindgen]
pub fn presets() -> Result<JsValue, JsValue> {
    #[derive(Serialize)]
    struct Case {
        id: String,
        figure: u32,
        title: String,
        joint_profile: crate::model::JointProfile,
        surface_profile: crate::model::SurfaceProfile,
    }
    let cases: Vec<Case> = crate::model::presets::PRESETS
        .iter()
        .map(|p| Case {
            id: p.id(),
            figure: p.figure,
            title: p.title(),
            joint_profile: p.joint,
            surface_profile: p.surface,
        })
        .collect();
    to_js(&cases)
}

/// Runs one simulation; throws the solver's error for refused input.
#[wasm_bindgen]
pub fn simulate(params: JsValue) -> Result<Simulation, JsValue> {
    let params = params_from_js(params)?;
    crate::model::simulate(&params).map(|results| Simulation { results }).map_err(|e| js_error(&e))
}

/// Runs the simulation once for each of the five surface profiles (the compare view).
#[wasm_bindgen(js_name = simulateAllSurfaces)]
pub fn simulate_all_surfaces(params: JsValue) -> Result<Comparison, JsValue> {
    let params = params_from_js(params)?;
    let mut runs = Vec::with_capacity(5);
    for (profile, name) in plot::SURFACE_PROFILES {
        let mut p = params.clone();
        p.surface.profile = profile;
        runs.push((name, crate::model::simulate(&p).map_err(|e| js_error(&e))?));
    }
    Ok(Comparison { runs })
}

/// The view choices as the page sends them.
#[derive(Debug, Default, Deserialize)]
#[serde(default, rename_all = "camelCase")]
struct ViewOptions {
    motor: bool,
    wrist: bool,
    time_index: usize,
    exaggeration: Option<f64>,
    font_px: Option<u32>,
}

fn view_from_js(value: JsValue) -> Result<View, JsValue> {
    let o: ViewOptions = if value.is_undefined() || value.is_null() {
        ViewOptions::default()
    } else {
        serde_wasm_bindgen::from_value(value).map_err(|e| Error::new(&format!("view options: {e}")))?
    };
    Ok(View {
        motor: o.motor,
        wrist: o.wrist,
        time_index: o.time_index,
        exaggeration: o.exaggeration.filter(|g| g.is_finite() && *g > 0.0),
        font_px: o.font_px.unwrap_or(View::default().font_px).clamp(8, 64),
    })
}

/// Draws on a canvas with `draw`, turning any failure into a JS error.
fn on_canvas(
    canvas: HtmlCanvasElement,
    draw: impl FnOnce(&DrawingArea<canvas::MeasuredCanvas, plotters::coord::Shift>) -> Result<(), plot::PlotError>,
) -> Result<(), JsValue> {
    let backend = canvas::MeasuredCanvas::new(canvas).ok_or_else(|| Error::new("no 2D context on the canvas"))?;
    let area = backend.into_drawing_area();
    draw(&area).map_err(|e| Error::new(&e.to_string()))?;
    area.present().map_err(|e| Error::new(&format!("{e:?}")).into())
}

/// The results of one simulation.
#[wasm_bindgen]
pub struct Simulation {
    results: Results,
}

#[wasm_bindgen]
impl Simulation {
    /// Number of time samples.
    #[wasm_bindgen(getter)]
    pub fn samples(&self) -> usize {
        self.results.t.len()
    }

    /// One scalar series of MODEL.md section 8 by name (`t`, `tau1`, `fn`, ...).
    pub fn series(&self, name: &str) -> Result<Float64Array, JsValue> {
        self.results
            .columns()
            .into_iter()
            .find(|(column, _)| column.name == name)
            .map(|(_, values)| Float64Array::from(&values[..]))
            .ok_or_else(|| Error::new(&format!("no series named `{name}`")).into())
    }

    /// The names of the scalar series, in order.
    #[wasm_bindgen(js_name = seriesNames)]
    pub fn series_names(&self) -> Vec<String> {
        crate::model::results::COLUMNS.iter().map(|c| c.name.to_string()).collect()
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

    /// The diagnostics object (max_abs_w, max_abs_w_over_l2, contact_lost_intervals, warnings).
    pub fn diagnostics(&self) -> Result<JsValue, JsValue> {
        to_js(&self.results.diagnostics)
    }

    /// The params of this run.
    pub fn params(&self) -> Result<JsValue, JsValue> {
        to_js(&self.results.params)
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

    /// The deflection magnification the scene uses when the view sets none.
    #[wasm_bindgen(js_name = autoExaggeration)]
    pub fn auto_exaggeration(&self) -> f64 {
        plot::auto_exaggeration(&self.results)
    }

    /// Draws the joint (or motor) torques.
    #[wasm_bindgen(js_name = drawTorques)]
    pub fn draw_torques(&self, canvas: HtmlCanvasElement, view: JsValue) -> Result<(), JsValue> {
        let view = view_from_js(view)?;
        let width = canvas.width() as usize;
        on_canvas(canvas, |a| plot::draw_time_chart(a, &plot::torque_chart(&self.results, &view, width), &view))
    }

    /// Draws the contact force.
    #[wasm_bindgen(js_name = drawForces)]
    pub fn draw_forces(&self, canvas: HtmlCanvasElement, view: JsValue) -> Result<(), JsValue> {
        let view = view_from_js(view)?;
        let width = canvas.width() as usize;
        on_canvas(canvas, |a| plot::draw_time_chart(a, &plot::force_chart(&self.results, &view, width), &view))
    }

    /// Draws the beam shape.
    #[wasm_bindgen(js_name = drawBeam)]
    pub fn draw_beam(&self, canvas: HtmlCanvasElement, view: JsValue) -> Result<(), JsValue> {
        let view = view_from_js(view)?;
        on_canvas(canvas, |a| plot::draw_beam(a, &self.results, &view))
    }

    /// Draws the arm and the surface at the view's time.
    #[wasm_bindgen(js_name = drawScene)]
    pub fn draw_scene(&self, canvas: HtmlCanvasElement, view: JsValue) -> Result<(), JsValue> {
        let view = view_from_js(view)?;
        on_canvas(canvas, |a| plot::draw_scene(a, &self.results, &view))
    }
}

/// The five runs of the compare view, one per surface profile.
#[wasm_bindgen]
pub struct Comparison {
    runs: Vec<(&'static str, Results)>,
}

#[wasm_bindgen]
impl Comparison {
    fn refs(&self) -> Vec<(&str, &Results)> {
        self.runs.iter().map(|(n, r)| (*n, r)).collect()
    }

    /// Draws the torques of all five surface profiles.
    #[wasm_bindgen(js_name = drawTorques)]
    pub fn draw_torques(&self, canvas: HtmlCanvasElement, view: JsValue) -> Result<(), JsValue> {
        let view = view_from_js(view)?;
        let width = canvas.width() as usize;
        on_canvas(canvas, |a| plot::draw_time_chart(a, &plot::compare_torque_chart(&self.refs(), &view, width), &view))
    }

    /// Draws the normal force of all five surface profiles.
    #[wasm_bindgen(js_name = drawForces)]
    pub fn draw_forces(&self, canvas: HtmlCanvasElement, view: JsValue) -> Result<(), JsValue> {
        let view = view_from_js(view)?;
        let width = canvas.width() as usize;
        on_canvas(canvas, |a| plot::draw_time_chart(a, &plot::compare_force_chart(&self.refs(), &view, width), &view))
    }

    /// The peaks of |tau1|, |tau2| and fn per profile, as [{profile, tau1, tau2, fn}].
    pub fn peaks(&self) -> Result<JsValue, JsValue> {
        #[derive(Serialize)]
        struct Peak<'a> {
            profile: &'a str,
            tau1: f64,
            tau2: f64,
            #[serde(rename = "fn")]
            f_normal: f64,
        }
        let peak = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let rows: Vec<Peak> = self
            .runs
            .iter()
            .map(|(n, r)| Peak { profile: n, tau1: peak(&r.tau1), tau2: peak(&r.tau2), f_normal: peak(&r.f_normal) })
            .collect();
        to_js(&rows)
    }
}
