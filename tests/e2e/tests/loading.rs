//! Loading and controls: the served page (the repository's sources) in headless Chromium.
//! - It loads with no page error and no request leaving its origin (the worker's
//!   included), under its CSP, in the asked viewport, every chart drawn, the timing and
//!   the figures shown; it saves `target/screenshots/default-view.png`.
//! - Each control, by keyboard (those under "More settings" once it is opened), changes
//!   the plots and the readouts.
//! - A value out of the arm's reach shows its message beside the control, keeps the last
//!   plots greyed, marks the control invalid, and goes when the value is good again.
//! - Play moves the time, the torque chart's cursor and the scene; the scrubber too.
//! - A panic in the solver (the page tests' wasm, `cargo xtask web-testing`) shows the
//!   banner; a fresh engine draws again and it goes.
//! - The worker and the main-thread fallback (`?worker=0`) draw the same pixels.

use flexarm_e2e::{key, Page, DRAWN_INK};

/// Every control of the page, by solver key, from the parameter table: the main
/// groups', then those under "More settings".
fn controls() -> Vec<&'static str> {
    use flexarm::model::spec::{Group, ParamSpec, PARAMS};
    let (more, main): (Vec<&ParamSpec>, Vec<&ParamSpec>) = PARAMS.iter().partition(|s| s.group == Group::More);
    main.iter().chain(&more).map(|s| s.key).collect()
}

fn css_of(key: &str) -> String {
    let spec = flexarm::model::spec::find(key).expect("a parameter");
    format!("#{}", flexarm::plot::views::control_id(spec.key))
}

#[tokio::test(flavor = "multi_thread")]
async fn the_page_loads_with_no_console_error_and_draws_every_plot() {
    let page = Page::load(1280, 1000).await;
    assert_eq!(page.errors().await, Vec::<String>::new());
    assert_eq!(page.js("return [innerWidth, innerHeight]").await, serde_json::json!([1280, 1000]), "the viewport");
    for print in page.canvas_prints().await {
        let ink: usize = print.split(':').nth(1).unwrap().parse().unwrap();
        assert!(ink > DRAWN_INK, "a canvas is nearly blank: {print}");
    }
    let timing = page.text("#timing").await;
    assert!(timing.starts_with("computed in ") && timing.contains(" ms, drawn in "), "{timing}");
    let figures = page.text("#figures").await;
    assert!(figures.contains("Natural frequency ω1") && figures.contains("52.9 rad/s"), "{figures}");
    assert!(figures.contains("Peak normal force") && figures.contains("1.64 N"), "{figures}");
    // Every control is labelled with its current value and unit.
    assert_eq!(page.text("#ctl-ks-value").await, "10.0 N/m");
    assert_eq!(page.text("#ctl-surface-alpha_start-value").await, "120 °");
    let no_external = page
        .js("return window.flexarm.resources().then(r => r.length > 3 && r.every(e => e.startsWith(location.origin)))")
        .await;
    assert_eq!(no_external, true, "a request left the page's origin");
    let csp = page.js("return document.querySelector('meta[http-equiv=\"Content-Security-Policy\"]').content").await;
    assert!(csp.as_str().unwrap().contains("'wasm-unsafe-eval'") && !csp.as_str().unwrap().contains("unsafe-inline"));
    let shot = page.screenshot("default-view.png").await;
    assert!(std::fs::metadata(&shot).unwrap().len() > 10_000);
}

#[tokio::test(flavor = "multi_thread")]
async fn every_control_changes_the_plots_and_the_readouts() {
    let page = Page::load(1280, 1000).await;
    // "More settings" opens by its summary.
    page.click("#more summary").await;
    assert_eq!(page.js("return document.getElementById('more').open").await, true);
    // Back to the defaults, and the setting under which a control matters.
    async fn from_the_start(page: &Page, control: &str) {
        page.click("#reset").await;
        page.wait_state("ready").await;
        if control == "contact" {
            // Unilateral contact differs from bilateral only where the gap opens.
            page.keys(&css_of("path.preload_depth"), key::HOME).await;
            page.wait_state("ready").await;
        }
        if control == "gaussian_sigma" {
            // The Gaussian profile's width matters only to a Gaussian profile.
            page.choose(&css_of("joint_profile"), "gaussian").await;
            page.wait_state("ready").await;
        }
    }
    for control in controls() {
        from_the_start(&page, control).await;
        let before_prints = page.canvas_prints().await;
        let before_text = format!("{} {}", page.text("#figures").await, page.text("#controls").await);
        let css = css_of(control);
        // Keyboard only: the last option or the slider's maximum, else the first or the
        // minimum, else one step either way (from the start each time).
        let mut changed = false;
        for (k, keys) in [key::END, key::HOME, key::RIGHT, key::LEFT].into_iter().enumerate() {
            if k > 0 {
                from_the_start(&page, control).await;
            }
            page.keys(&css, keys).await;
            if page.settle(60).await != "ready" {
                continue;
            }
            let prints = page.canvas_prints().await;
            let text = format!("{} {}", page.text("#figures").await, page.text("#controls").await);
            if prints != before_prints && text != before_text {
                changed = true;
                break;
            }
        }
        if control == "m1" {
            // Link 1's mass enters nothing but I1, which is a parameter of its own
            // (docs/model.md §2): its control changes its readout and no plot.
            assert!(!changed, "m1 changed the plots");
            assert_eq!(page.canvas_prints().await, before_prints, "m1 changes no plot");
            assert_ne!(page.text("#ctl-m1-value").await, "0.50 kg", "its readout follows it");
            continue;
        }
        assert!(changed, "{control}: neither its ends nor a step changed the plots and readouts");
    }
    assert_eq!(page.errors().await, Vec::<String>::new());
}

#[tokio::test(flavor = "multi_thread")]
async fn a_bad_value_shows_the_message_keeps_the_plots_greyed_and_recovers() {
    let page = Page::load(1280, 1000).await;
    let good = page.canvas_prints().await;
    // The path end at -1.5 m along the surface is out of the arm's reach.
    page.keys("#ctl-path-u_end", key::HOME).await;
    page.wait_state("error").await;
    let message = page.text("#ctl-path-u_end-error").await;
    assert!(message.contains("out of reach") && message.contains("path.u_end"), "{message}");
    let stale = page.js("return document.getElementById('plots').classList.contains('stale')").await;
    assert_eq!(stale, true);
    assert_eq!(page.canvas_prints().await, good, "the last good plots must stay");
    let invalid = page.js("return document.getElementById('ctl-path-u_end').getAttribute('aria-invalid')").await;
    assert_eq!(invalid, "true");
    // Back in reach (+1.2 m): the message goes and the plots come back.
    page.keys("#ctl-path-u_end", key::END).await;
    page.wait_state("ready").await;
    assert_eq!(page.text("#ctl-path-u_end-error").await, "");
    let stale = page.js("return document.getElementById('plots').classList.contains('stale')").await;
    assert_eq!(stale, false);
    assert_ne!(page.canvas_prints().await, good);
    assert_eq!(page.errors().await, Vec::<String>::new(), "a refused input is not a page error");
}

#[tokio::test(flavor = "multi_thread")]
async fn the_animation_moves_the_cursor_and_the_scene() {
    let page = Page::load(1280, 1000).await;
    let before = page.canvas_prints().await;
    let start: f64 = page.js("return Number(document.getElementById('time').value)").await.as_f64().unwrap();
    page.click("#play").await;
    assert_eq!(page.text("#play").await, "Pause");
    page.until(20, "return Number(document.getElementById('time').value) > 40").await;
    page.click("#play").await;
    let end: f64 = page.js("return Number(document.getElementById('time').value)").await.as_f64().unwrap();
    assert!(end > start, "the time did not advance: {start} -> {end}");
    let after = page.canvas_prints().await;
    assert_ne!(before[0], after[0], "the torque plot's cursor did not move");
    assert_ne!(before[3], after[3], "the scene did not move");
    assert_eq!(page.text("#play").await, "Play");
    // The scrubber moves the scene too, by keyboard.
    page.keys("#time", key::END).await;
    page.wait_state("ready").await;
    let label = page.text("#time-value").await;
    assert_eq!(label, "5.00 s");
    assert_eq!(page.errors().await, Vec::<String>::new());
}

#[tokio::test(flavor = "multi_thread")]
async fn a_panic_in_the_solver_shows_the_error_banner() {
    // The page tests' wasm: the page's own has no panic to call.
    let page = Page::load_testing(1280, 1000).await;
    assert_eq!(page.js("return document.getElementById('banner').hidden").await, true);
    // A fault injected (no input of a person's can make the solver panic).
    page.js("window.flexarm.panic(); return 0").await;
    page.until(20, "return !document.getElementById('banner').hidden").await;
    let banner = page.text("#banner").await;
    assert!(banner.contains("Something went wrong inside flexarm"), "{banner}");
    let errors = page.errors().await.join("\n");
    assert!(
        errors.contains("a deliberate panic, for the page tests"),
        "the panic message reaches the console: {errors}"
    );
    // The page recovers: a fresh engine draws again and the banner goes away.
    page.keys("#ctl-ks", key::END).await;
    page.wait_state("ready").await;
    assert!(page.canvas_ink().await[0] > DRAWN_INK);
    assert_eq!(
        page.js("return document.getElementById('banner').hidden").await,
        true,
        "the banner stays after recovery"
    );
}

#[tokio::test(flavor = "multi_thread")]
async fn the_worker_and_the_main_thread_fallback_draw_the_same() {
    let page = Page::open(1280, 1000).await;
    let hash = "ks=25&view=flexible&dwell=1";
    assert_eq!(page.open_hash(hash).await, "ready");
    assert_eq!(page.js("return window.flexarm.mode").await, "worker");
    let worker = page.canvas_prints().await;
    page.client.goto("about:blank").await.unwrap();
    page.client.goto(&format!("{}?worker=0#{hash}", page.url)).await.unwrap();
    assert_eq!(page.settle(120).await, "ready");
    assert_eq!(page.js("return window.flexarm.mode").await, "main");
    assert_eq!(page.canvas_prints().await, worker, "the fallback draws the same pixels");
    page.keys("#ctl-ks", key::END).await;
    page.wait_state("ready").await;
    assert_ne!(page.canvas_prints().await, worker, "the fallback reacts");
    assert_eq!(page.errors().await, Vec::<String>::new());
}
