//! What the page reads from Rust instead of repeating it: the parameter table, the
//! defaults, the paper's cases, the warning kinds, the output columns and the
//! choices the compare view can overlay.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use super::to_js;
use crate::lesson::MYSTERIES;
use crate::model::choice::Choice;
use crate::model::diagnostics::MIN_HOLD_STEPS;
use crate::model::presets::PRESETS;
use crate::model::replay::STOP_DISTANCE_M;
use crate::model::spec::{ParamSpec, PARAMS};
use crate::model::sweep::{Figure, SWEEP_FIGURES};
use crate::model::{Params, WarningKind};
use crate::plot::describe::figures::FIGURES;
use crate::plot::views::{control_id, MAX_CANVASES, PLAY_FRAMES_PER_URL_WRITE, THEMES, VIEWS};

/// The figures of the compare view's table, in its column order (keys of [`SWEEP_FIGURES`]).
pub const COMPARE_FIGURES: [&str; 8] = [
    "peak_abs_tau1",
    "peak_abs_tau2",
    "peak_fn",
    "max_abs_w_over_l2",
    "foreshortening",
    "residual_vibration",
    "motor_energy",
    "mode_change",
];

/// The choices the compare view overlays, in the order of its menu.
pub const COMPARE_KEYS: [&str; 5] = ["surface.profile", "joint_profile", "formulation", "contact", "planning"];

/// What a warning kind means for a student, and its short name on the charts.
pub fn warning_meaning(kind: WarningKind) -> (&'static str, &'static str) {
    match kind {
        WarningKind::LargeDeflection => (
            "large deflection",
            "The beam bends so much that the model's small-deflection assumption no longer holds.",
        ),
        WarningKind::ContactLost => (
            "contact lost",
            "The tip leaves the surface: the contact force there is only the spring's pull (bilateral) or zero (unilateral).",
        ),
        WarningKind::ModesNotConverged => (
            "modes not converged",
            "The torques still change when one mode is dropped: add modes, or read the torques as approximate.",
        ),
        WarningKind::ContactPointAmbiguous => (
            "contact point ambiguous",
            "Two surface points are nearest to the tip: the contact point can jump, and the spring no longer describes a wall.",
        ),
    }
}

/// Every parameter (key, label, unit, group, domain, control, primary, and the id of
/// its control on the page), in the order of `flexarm defaults`.
#[wasm_bindgen(js_name = paramTable)]
pub fn param_table() -> Result<JsValue, JsValue> {
    #[derive(Serialize)]
    struct Row {
        #[serde(flatten)]
        spec: &'static ParamSpec,
        id: String,
    }
    let rows: Vec<Row> = PARAMS.iter().map(|spec| Row { spec, id: control_id(spec.key) }).collect();
    to_js(&rows)
}

/// The page's views, their tabs and their charts, in order (`src/plot/views.rs`).
#[wasm_bindgen]
pub fn views() -> Result<JsValue, JsValue> {
    to_js(&VIEWS)
}

/// Figures the page's text quotes, as the core defines them.
#[wasm_bindgen(js_name = pageFacts)]
pub fn page_facts() -> Result<JsValue, JsValue> {
    #[derive(Serialize)]
    #[serde(rename_all = "camelCase")]
    struct Facts {
        /// How far off the plan the replay stops, m (docs/model.md §11).
        replay_stop_m: f64,
        /// The shortest hold with a residual vibration, time steps (docs/model.md §10.2).
        min_hold_steps: usize,
        /// The most canvases a view draws on.
        max_canvases: usize,
        /// While playing, the link is written once in this many frames.
        play_frames_per_url_write: usize,
    }
    to_js(&Facts {
        replay_stop_m: STOP_DISTANCE_M,
        min_hold_steps: MIN_HOLD_STEPS,
        max_canvases: MAX_CANVASES,
        play_frames_per_url_write: PLAY_FRAMES_PER_URL_WRITE,
    })
}

/// The default params (docs/model.md §2) as a JS object.
#[wasm_bindgen(js_name = defaultParams)]
pub fn default_params() -> Result<JsValue, JsValue> {
    to_js(&Params::default())
}

/// The paper's cases (Figs 4 to 9) as [{id, figure, figureLabel, title, params}].
#[wasm_bindgen]
pub fn presets() -> Result<JsValue, JsValue> {
    #[derive(Serialize)]
    #[serde(rename_all = "camelCase")]
    struct Case {
        id: String,
        figure: u32,
        figure_label: String,
        title: String,
        params: Params,
    }
    let cases: Vec<Case> = PRESETS
        .iter()
        .map(|p| Case {
            id: p.id(),
            figure: p.figure,
            figure_label: format!("Fig. {}", p.figure),
            title: p.title(),
            params: p.params(),
        })
        .collect();
    to_js(&cases)
}

/// The warning kinds of docs/model.md §10.4 as [{kind, label, meaning}], in order.
#[wasm_bindgen(js_name = warningKinds)]
pub fn warning_kinds() -> Result<JsValue, JsValue> {
    #[derive(Serialize)]
    struct Kind {
        kind: &'static str,
        label: &'static str,
        meaning: &'static str,
    }
    let kinds: Vec<Kind> = WarningKind::ALL
        .iter()
        .map(|(kind, name)| {
            let (label, meaning) = warning_meaning(*kind);
            Kind { kind: name, label, meaning }
        })
        .collect();
    to_js(&kinds)
}

/// The columns of the compare view's table: [{key, label, unit, scale}] (the shown
/// number is scale times the row's), the replay's tip error last, in mm.
#[wasm_bindgen(js_name = compareColumns)]
pub fn compare_columns() -> Result<JsValue, JsValue> {
    /// A column: its figure's key and label, the unit the page shows it in (as the
    /// figures beside the charts do: lengths in mm, ratios in %), and the factor from
    /// the figure's own unit to that one.
    #[derive(Serialize)]
    struct Column {
        key: &'static str,
        label: &'static str,
        unit: &'static str,
        scale: f64,
    }
    let shown = |f: &Figure| {
        let (unit, scale) = match f.unit {
            "m" => ("mm", 1e3),
            "" => ("%", 100.0),
            unit => (unit, 1.0),
        };
        Column { key: f.key, label: f.label, unit, scale }
    };
    let mut columns: Vec<Column> =
        COMPARE_FIGURES.iter().filter_map(|key| SWEEP_FIGURES.iter().find(|f| f.key == *key)).map(shown).collect();
    columns.push(shown(&Figure { key: "replay_tip_error", label: "replay tip error", unit: "m" }));
    to_js(&columns)
}

/// The figures beside the charts: [{key, term, unit}], the unit a worksheet asks for
/// each in (src/plot/describe/figures.rs).
#[wasm_bindgen(js_name = figureTable)]
pub fn figure_table() -> Result<JsValue, JsValue> {
    #[derive(Serialize)]
    struct Row {
        key: &'static str,
        term: &'static str,
        unit: &'static str,
    }
    let rows: Vec<Row> = FIGURES.iter().map(|&(key, term, unit)| Row { key, term, unit }).collect();
    to_js(&rows)
}

/// The parameters a lesson's mystery may be, and what each hides: [{key, figures, json,
/// frequencies}] (src/lesson/mystery.rs).
#[wasm_bindgen]
pub fn mysteries() -> Result<JsValue, JsValue> {
    #[derive(Serialize)]
    struct Row {
        key: &'static str,
        figures: &'static [&'static str],
        json: &'static [&'static str],
        frequencies: bool,
    }
    let rows: Vec<Row> = MYSTERIES
        .iter()
        .map(|m| Row { key: m.key, figures: m.figures, json: m.json, frequencies: m.frequencies })
        .collect();
    to_js(&rows)
}

/// The keys of the choices the compare view can overlay.
#[wasm_bindgen(js_name = compareKeys)]
pub fn compare_keys() -> Vec<String> {
    COMPARE_KEYS.iter().map(|k| k.to_string()).collect()
}

/// The largest sample index a run can have (docs/model.md §2: the motion and the hold
/// together have at most this many time steps), which bounds the hash's `t`.
#[wasm_bindgen(js_name = maxTimeIndex)]
pub fn max_time_index() -> u32 {
    crate::model::spec::MAX_SAMPLES_INTERVALS as u32
}

/// The page's themes besides the default: [{id, label, linePx, textScale}].
#[wasm_bindgen]
pub fn themes() -> Result<JsValue, JsValue> {
    to_js(&THEMES)
}
