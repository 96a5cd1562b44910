//! The bindings in a real browser (wasm-bindgen-test in headless Chromium): params in,
//! typed arrays out, errors as JS errors naming the parameter, charts on a canvas.
#![cfg(target_arch = "wasm32")]

use flexarm::bindings::{default_params, simulate, Simulation};
use js_sys::{Error, Object, Reflect, JSON};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement, OffscreenCanvas};

wasm_bindgen_test_configure!(run_in_browser);

fn set(obj: &JsValue, key: &str, value: JsValue) {
    Reflect::set(obj, &key.into(), &value).unwrap();
}

fn run(params: &JsValue) -> Simulation {
    simulate(params.clone()).unwrap_or_else(|e| panic!("{:?}", e))
}

#[wasm_bindgen_test]
fn params_round_trip_through_the_bindings() {
    let params = default_params().unwrap();
    assert_eq!(Reflect::get(&params, &"ks".into()).unwrap(), 10.0);
    let sim = run(&params);
    assert_eq!(sim.samples(), 2001);
    let t = sim.series("t").unwrap().to_vec();
    assert_eq!((t[0], t[2000]), (0.0, 5.0));
    // At t = 0 the tip sits the preload depth inside the surface: fn = ks d exactly.
    let f = sim.series("fn").unwrap().to_vec();
    assert!((f[0] - 10.0 * 0.02).abs() < 1e-12, "{}", f[0]);
    assert_eq!(sim.beam_x().length(), 41);
    assert_eq!(sim.w().length(), 2001 * 41);
    assert_eq!(sim.zeta().length(), 2001 * 3);
    assert_eq!(sim.omega().length(), 3);
    // A changed key reaches the solver: twice the stiffness, twice the preload force.
    set(&params, "ks", 20.0.into());
    let surface = Reflect::get(&params, &"surface".into()).unwrap();
    set(&surface, "profile", "gaussian".into());
    let sim = run(&params);
    assert!((sim.series("fn").unwrap().get_index(0) - 0.4).abs() < 1e-12);
    let json = JSON::parse(&sim.to_json().unwrap()).unwrap();
    let used = Reflect::get(&json, &"params".into()).unwrap();
    let used_surface = Reflect::get(&used, &"surface".into()).unwrap();
    assert_eq!(Reflect::get(&used_surface, &"profile".into()).unwrap(), "gaussian");
    assert!(Reflect::has(&json, &"diagnostics".into()).unwrap());
    // Partial input: an empty object is the defaults.
    let empty = run(&Object::new().into());
    assert_eq!(empty.series("fn").unwrap().get_index(0), f[0]);
}

fn error_of(params: JsValue) -> (String, String) {
    let err = match simulate(params) {
        Ok(_) => panic!("the input should be refused"),
        Err(e) => e,
    };
    let err: Error = err.dyn_into().expect("a JS Error");
    let param = Reflect::get(&err, &"param".into()).unwrap().as_string().unwrap_or_default();
    (String::from(err.message()), param)
}

#[wasm_bindgen_test]
fn refused_input_throws_a_js_error_naming_the_parameter() {
    let params = default_params().unwrap();
    set(&params, "ks", (-1.0).into());
    let (message, param) = error_of(params);
    assert_eq!(param, "ks");
    assert!(message.contains("ks = -1 is out of range: allowed 0 to 1000000 N/m"), "{message}");

    let unknown: JsValue = Object::new().into();
    set(&unknown, "kss", 1.0.into());
    let (message, param) = error_of(unknown);
    assert_eq!(param, "kss");
    assert!(message.contains("unknown field"), "{message}");

    let far = default_params().unwrap();
    let path = Reflect::get(&far, &"path".into()).unwrap();
    set(&path, "u_end", (-1.5).into());
    let (message, param) = error_of(far);
    assert_eq!(param, "path.u_end");
    assert!(message.contains("out of reach"), "{message}");
}

fn canvas(width: u32, height: u32) -> HtmlCanvasElement {
    let document = web_sys::window().unwrap().document().unwrap();
    let canvas: HtmlCanvasElement = document.create_element("canvas").unwrap().dyn_into().unwrap();
    canvas.set_width(width);
    canvas.set_height(height);
    document.body().unwrap().append_child(&canvas).unwrap();
    canvas
}

/// Pixels that are neither white nor transparent.
fn ink(canvas: &HtmlCanvasElement) -> usize {
    let ctx: CanvasRenderingContext2d = canvas.get_context("2d").unwrap().unwrap().dyn_into().unwrap();
    let data = ctx.get_image_data(0.0, 0.0, canvas.width() as f64, canvas.height() as f64).unwrap().data();
    data.chunks_exact(4).filter(|p| p[3] != 0 && (p[0], p[1], p[2]) != (255, 255, 255)).count()
}

#[wasm_bindgen_test]
fn charts_drawn_on_a_canvas_and_an_offscreen_canvas_are_not_blank() {
    let sim = run(&default_params().unwrap());
    let view: JsValue = Object::new().into();
    set(&view, "timeIndex", 1000.into());
    set(&view, "record", true.into());
    for name in ["torque", "force", "beam", "scene", "flex_torque", "deflection", "modal"] {
        let c = canvas(480, 360);
        assert_eq!(ink(&c), 0, "a fresh canvas is blank");
        let ctx: JsValue = c.get_context("2d").unwrap().unwrap().into();
        let layout = sim.draw(name, ctx.unchecked_into(), view.clone()).unwrap();
        let drawn = ink(&c);
        assert!(drawn > 3000, "{name}: only {drawn} pixels drawn");
        let texts = Reflect::get(&layout, &"texts".into()).unwrap();
        assert!(js_sys::Array::from(&texts).length() > 3, "{name}: texts are recorded");
        // The same chart on an offscreen canvas (as in the page's worker).
        let off = OffscreenCanvas::new(480, 360).unwrap();
        let octx: JsValue = off.get_context("2d").unwrap().unwrap().into();
        sim.draw(name, octx.unchecked_into(), view.clone()).unwrap();
    }
    assert!(sim.draw("nothing", canvas(10, 10).get_context("2d").unwrap().unwrap().unchecked_into(), view).is_err());
}

#[wasm_bindgen_test]
fn the_replays_chart_is_drawn_for_a_run_with_a_replay_and_refused_without_one() {
    let params = default_params().unwrap();
    let plain = run(&params);
    set(&params, "replay", "flexible".into());
    let sim = run(&params);
    let summary = sim.summary(None).unwrap();
    let figures = Reflect::get(&Reflect::get(&summary, &"figures".into()).unwrap(), &"paper".into()).unwrap();
    let text = js_sys::JSON::stringify(&figures).unwrap().as_string().unwrap();
    assert!(text.contains("the flexible torques keep the tip within"), "{text}");
    let view: JsValue = Object::new().into();
    set(&view, "timeIndex", 1000.into());
    let c = canvas(480, 360);
    let ctx: JsValue = c.get_context("2d").unwrap().unwrap().into();
    sim.draw("replay", ctx.unchecked_into(), view.clone()).unwrap();
    assert!(ink(&c) > 3000, "the tip-error chart is drawn");
    let off = OffscreenCanvas::new(480, 360).unwrap();
    let octx: JsValue = off.get_context("2d").unwrap().unwrap().into();
    sim.draw("replay", octx.unchecked_into(), view.clone()).unwrap();
    let refused = plain.draw("replay", canvas(10, 10).get_context("2d").unwrap().unwrap().unchecked_into(), view);
    let message: Error = refused.unwrap_err().dyn_into().unwrap();
    assert!(String::from(message.message()).contains("no replay"), "a run without a replay has no replay chart");
}

#[wasm_bindgen_test]
fn each_chart_is_described_tabled_and_read_out() {
    let sim = run(&default_params().unwrap());
    let view: JsValue = Object::new().into();
    set(&view, "timeIndex", 1000.into());
    for name in ["torque", "force", "beam", "scene", "flex_torque", "deflection", "modal"] {
        let d = sim.describe(name, view.clone()).unwrap();
        let text = Reflect::get(&d, &"description".into()).unwrap().as_string().unwrap();
        assert!(!Reflect::get(&d, &"label".into()).unwrap().as_string().unwrap().is_empty(), "{name}");
        assert!(text.split_whitespace().count() <= 80, "{name}: {text}");
        let table = sim.table(name, view.clone()).unwrap();
        let rows = js_sys::Array::from(&Reflect::get(&table, &"rows".into()).unwrap());
        let columns = js_sys::Array::from(&Reflect::get(&table, &"columns".into()).unwrap());
        assert!(rows.length() >= 1 && rows.length() <= 50, "{name}");
        assert!(Reflect::has(&columns.get(0), &"unit".into()).unwrap(), "{name}");
    }
    let panels = js_sys::Array::of2(&"torque".into(), &"force".into());
    set(&view, "panels", panels.into());
    let text = sim.readout(1000, view.clone()).unwrap();
    let tau1 = sim.series("tau1").unwrap().get_index(1000);
    assert!(text.starts_with("t = 2.50 s: tau1 ") && text.contains(" fn "), "{text}");
    let said: f64 = text["t = 2.50 s: tau1 ".len()..].split(' ').next().unwrap().parse().unwrap();
    assert!((said - tau1).abs() <= 5e-3 * tau1.abs(), "{text} against {tau1}");
    assert!(sim.describe("nothing", view).is_err());
}

/// The params a JS object carries in, as serde_json values (the command line's reading).
fn params_json(sim: &Simulation) -> serde_json::Value {
    let json: serde_json::Value = serde_json::from_str(&sim.to_json().unwrap()).unwrap();
    json["params"].clone()
}

#[wasm_bindgen_test]
fn params_cross_to_javascript_and_back_bit_for_bit() {
    // Out through JSON.parse, back by walking the JS object: every preset's params
    // (angles such as 2 pi / 3, fractions such as 1/6) reach the solver unchanged.
    let cases = js_sys::Array::from(&flexarm::bindings::presets().unwrap());
    assert_eq!(cases.length() as usize, flexarm::model::presets::PRESETS.len());
    for (case, preset) in cases.iter().zip(flexarm::model::presets::PRESETS) {
        let params = Reflect::get(&case, &"params".into()).unwrap();
        let sim = run(&params);
        assert_eq!(params_json(&sim), serde_json::to_value(preset.params()).unwrap(), "{}", preset.id());
    }
    let sim = run(&default_params().unwrap());
    let want = flexarm::Params::default();
    assert_eq!(params_json(&sim), serde_json::to_value(&want).unwrap());
    // The surface angle 2 pi / 3 is not a short decimal: its bits survive the round trip.
    let alpha =
        Reflect::get(&Reflect::get(&default_params().unwrap(), &"surface".into()).unwrap(), &"alpha_start".into());
    assert_eq!(alpha.unwrap().as_f64().unwrap().to_bits(), want.surface.alpha_start.to_bits());
}

#[wasm_bindgen_test]
fn javascript_numbers_read_as_the_command_lines_json_would() {
    // A whole number is a count; a fraction is refused as one, naming the key.
    let params: JsValue = Object::new().into();
    set(&params, "steps", 400.0.into());
    assert_eq!(run(&params).samples(), 401);
    set(&params, "steps", 400.5.into());
    let (message, param) = error_of(params.clone());
    assert_eq!(param, "steps");
    assert!(message.contains("expected usize"), "{message}");
    // A value JSON cannot hold is refused with the key's message, not a crash.
    set(&params, "steps", JsValue::from(js_sys::Function::new_no_args("")));
    let (message, param) = error_of(params);
    assert_eq!(param, "params");
    assert!(message.contains("expected plain values"), "{message}");
    // A cyclic object is refused too.
    let cyclic: JsValue = Object::new().into();
    set(&cyclic, "surface", cyclic.clone());
    let (message, _) = error_of(cyclic);
    assert!(message.contains("nested more than"), "{message}");
}

#[wasm_bindgen_test]
fn view_options_are_each_optional_and_a_wrong_type_is_refused_by_name() {
    let sim = run(&default_params().unwrap());
    let context =
        || -> flexarm::bindings::Context2d { canvas(240, 180).get_context("2d").unwrap().unwrap().unchecked_into() };
    assert!(sim.draw("torque", context(), JsValue::UNDEFINED).is_ok());
    let view: JsValue = Object::new().into();
    set(&view, "motor", JsValue::UNDEFINED);
    set(&view, "exaggeration", JsValue::NULL);
    set(&view, "timeIndex", 2000.into());
    assert!(sim.draw("scene", context(), view).is_ok());
    for (key, bad) in
        [("motor", JsValue::from(1)), ("timeIndex", 2.5.into()), ("timeIndex", (-1).into()), ("ratio", "big".into())]
    {
        let view: JsValue = Object::new().into();
        set(&view, key, bad);
        let refused: Error = sim.draw("torque", context(), view).unwrap_err().dyn_into().unwrap();
        let message = String::from(refused.message());
        assert!(message.starts_with("view options: ") && message.contains(&format!("`{key}`")), "{message}");
    }
    let refused: Error = sim.draw("torque", context(), 5.into()).unwrap_err().dyn_into().unwrap();
    assert!(String::from(refused.message()).contains("expected an object"));
}

/// The wasm computes the Gauss-Legendre rules as the native build does (Newton's
/// method in src/model/legendre.rs, plain arithmetic and libm, corrected by build.rs's
/// ulps): every rule gauss-quad tabulates (up to 100 points) comes out bit for bit.
/// Past 100 points gauss-quad computes its rules with the platform's own cos and sin,
/// so only the native tests compare those.
#[wasm_bindgen_test]
fn the_gauss_legendre_rules_are_gauss_quads_bit_for_bit_in_the_wasm_too() {
    use flexarm::model::quadrature::{legendre_rule, MAX_FUNCTIONS};
    use std::num::NonZeroUsize;
    let tabulated = (0..=MAX_FUNCTIONS).filter(|j| 4 * j + 24 <= 100);
    for functions in tabulated {
        let points = 4 * functions + 24;
        let want = gauss_quad::legendre::GaussLegendre::new(NonZeroUsize::new(points).unwrap());
        let have = legendre_rule(functions).unwrap();
        assert_eq!(have.len(), points);
        for (k, (&(x, w), &(want_x, want_w))) in have.iter().zip(want.as_node_weight_pairs()).enumerate() {
            assert_eq!((x.to_bits(), w.to_bits()), (want_x.to_bits(), want_w.to_bits()), "{points} points, node {k}");
        }
    }
}
