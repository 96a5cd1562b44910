//! The replay on the page (docs/model.md §11), in headless Chromium.
//! - Its menu holds the parameter table's options, in the Paper and Flexible views and
//!   in the link; with it on, a fifth chart (the tip error) is drawn.
//! - Its figure is a sentence: the flexible torques keep the tip within 0.003 to
//!   0.03 mm, the rigid ones 3 to 30 mm, and with formulation "paper" the arm leaves
//!   the plan at 0.5 to 3 s; the replay leaves the other charts alone, changes the
//!   scene, and follows the cursor; it saves
//!   `target/screenshots/replay-paper-formulation.png`.
//! - Every compare variant replays, equal to the single runs of its params.
//! - The sweep charts the replay's tip error, and its CSV equals the core's.

use flexarm::model::sweep::{sweep, sweep_csv, SweepRequest, SweepRow};
use flexarm::model::{Choice, Formulation, Params, Replay};
use flexarm_e2e::{key, Page, DRAWN_INK};
use serde_json::Value;

/// The number a readout sentence gives after `before` and before `unit`.
fn number_after(text: &str, before: &str, unit: &str) -> f64 {
    let at = text.find(before).unwrap_or_else(|| panic!("no `{before}` in: {text}")) + before.len();
    let rest = text[at..].trim_start();
    let end = rest.find(unit).unwrap_or_else(|| panic!("no `{unit}` after `{before}` in: {text}"));
    rest[..end].trim().parse().unwrap_or_else(|e| panic!("`{}`: {e} in: {text}", &rest[..end]))
}

/// The length a readout sentence gives after `before`, in mm (it writes one under a
/// hundredth of a millimetre in µm).
fn length_after(text: &str, before: &str) -> f64 {
    let at = text.find(before).unwrap_or_else(|| panic!("no `{before}` in: {text}")) + before.len();
    let mut words = text[at..].split_whitespace();
    let value: f64 =
        words.next().and_then(|v| v.parse().ok()).unwrap_or_else(|| panic!("no number after `{before}`: {text}"));
    match words.next() {
        Some("mm") => value,
        Some("µm") => value / 1e3,
        unit => panic!("{unit:?} after `{before}`: {text}"),
    }
}

/// Whether the replay's switch is on screen (not in a hidden view or panel).
async fn switch_shown(page: &Page) -> bool {
    page.js(
        "const s = document.querySelector('#controls [data-key=\"replay\"]'); return !!s && s.offsetParent !== null",
    )
    .await
        == Value::Bool(true)
}

#[tokio::test(flavor = "multi_thread")]
async fn the_switch_is_in_the_paper_and_flexible_views_and_in_the_link() {
    let page = Page::load(1280, 1000).await;
    let options = page.js("return Array.from(document.querySelectorAll('#ctl-replay option')).map(o => o.value)").await;
    assert_eq!(options, serde_json::json!(Replay::NAMES), "the options of the parameter table");
    let label = page.text("label[for='ctl-replay']").await;
    assert!(label.contains("Replay the torques"), "{label}");
    for view in ["paper", "flexible"] {
        page.click(&format!("#tab-{view}")).await;
        page.wait_state("ready").await;
        assert!(switch_shown(&page).await, "{view}: the switch is not on screen");
        assert_eq!(page.js("return document.getElementById('replay-figure').hidden").await, true);
        assert_eq!(page.canvas_prints().await.len(), 4, "{view}: no replay, four charts");
        page.choose("#ctl-replay", "flexible").await;
        page.wait_state("ready").await;
        assert!(page.href().await.contains("replay=flexible"), "{view}: {}", page.href().await);
        assert_eq!(page.js("return document.getElementById('replay-figure').hidden").await, false);
        let ink = page.canvas_ink().await;
        assert!(ink.len() == 5 && ink.iter().all(|i| *i > DRAWN_INK), "{view}: {ink:?}");
        assert!(page.text("#figures").await.contains("keep the tip within"), "{view}");
        page.choose("#ctl-replay", "none").await;
        page.wait_state("ready").await;
        assert!(!page.href().await.contains("replay="), "{view}: {}", page.href().await);
        assert!(!page.text("#figures").await.contains("Replay"), "{view}");
    }
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn the_figure_says_how_close_the_torques_keep_the_tip_and_the_charts_show_it() {
    let page = Page::load(1280, 1000).await;
    // The scene at the middle of the motion, without the replay.
    // Home, then three tenths of the way by Page Up (each a tenth of the slider).
    page.keys("#time", &format!("{}{}", key::HOME, key::PAGE_UP.repeat(3))).await;
    page.wait_state("ready").await;
    assert_eq!(page.js("return window.flexarm.state().t").await, 600, "the cursor at sample 600");
    let plain = page.canvas_prints().await;
    let mut seen: Vec<Vec<String>> = Vec::new();
    for (replay, lo, hi) in [("flexible", 0.003, 0.03), ("rigid", 3.0, 30.0)] {
        page.choose("#ctl-replay", replay).await;
        page.wait_state("ready").await;
        let figures = page.text("#figures").await;
        let mm = length_after(&figures, &format!("the {replay} torques keep the tip within"));
        assert!((lo..=hi).contains(&mm), "{replay}: {mm} mm, want {lo} to {hi}: {figures}");
        assert!(figures.contains("Replay force error") && figures.contains("% of its peak"), "{figures}");
        let prints = page.canvas_prints().await;
        assert_eq!(prints.len(), 5, "{replay}: the tip-error chart is drawn");
        assert_eq!(prints[..3], plain[..3], "{replay}: the replay leaves the other charts alone");
        assert_ne!(prints[3], plain[3], "{replay}: the scene shows the replay");
        assert!(
            !seen.iter().any(|s| s[4] == prints[4] || s[3] == prints[3]),
            "{replay}: drew what another replay drew"
        );
        seen.push(prints);
    }
    // The replay moves with the cursor: the scene and the tip-error chart's cursor.
    let before = page.canvas_prints().await;
    page.keys("#time", &key::PAGE_UP.repeat(5)).await;
    page.wait_state("ready").await;
    assert_eq!(page.js("return window.flexarm.state().t").await, 1600, "the cursor at sample 1600");
    let after = page.canvas_prints().await;
    assert!(after[3] != before[3] && after[4] != before[4], "the cursor moves the scene and the tip-error chart");

    // The paper's torques: the arm leaves the plan.
    page.choose("#ctl-replay", "flexible").await;
    page.wait_state("ready").await;
    page.choose("#ctl-formulation", "paper").await;
    page.wait_state("ready").await;
    let figures = page.text("#figures").await;
    let t = number_after(&figures, "the arm leaves the plan at t =", "s:");
    assert!((0.5..=3.0).contains(&t), "{t} s: {figures}");
    let href = page.href().await;
    assert!(href.contains("replay=flexible") && href.contains("formulation=paper"), "{href}");
    // The whole page, the tip-error chart and the readouts included.
    page.resize_and_draw(1280, 1700).await;
    page.screenshot("replay-paper-formulation.png").await;
    // The same in the flexible view, whose charts change but whose replay does not.
    page.click("#tab-flexible").await;
    page.wait_state("ready").await;
    let flexible = page.text("#figures").await;
    assert!(flexible.contains(&format!("the arm leaves the plan at t = {t:.2} s")), "{flexible}");
    assert!(page.every_canvas_drawn().await);
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn every_compare_variant_runs_the_replay_of_the_base_params() {
    let page = Page::open(1280, 1000).await;
    assert_eq!(page.open_hash("view=compare&compare=formulation&replay=flexible").await, "ready");
    let rows = page.js("return window.flexarm.result().variants").await;
    let rows = rows.as_array().unwrap();
    assert_eq!(rows.len(), Formulation::NAMES.len());
    for (row, (formulation, name)) in rows.iter().zip(Formulation::ALL) {
        let p = Params { formulation: *formulation, replay: Replay::Flexible, ..Params::default() };
        let single = serde_json::to_value(SweepRow::of(0.0, &flexarm::simulate(&p).unwrap())).unwrap();
        assert_eq!(row["option"], *name);
        for (key, value) in single.as_object().unwrap() {
            if key != "value" {
                assert_eq!(&row[key], value, "{name}: {key} of the variant and of the single run");
            }
        }
    }
    let consistent = rows[0]["replay_tip_error"].as_f64().unwrap();
    let paper = rows[1]["replay_tip_error"].as_f64().unwrap();
    assert!(consistent < 3e-5 && paper > 0.1, "{consistent} m, {paper} m");
    let head = page.text("#compare-table thead").await;
    assert!(head.contains("replay tip error (mm)"), "{head}");
    let ink = page.canvas_ink().await;
    assert!(ink.len() == 5 && ink.iter().all(|i| *i > DRAWN_INK), "{ink:?}");
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn the_sweep_charts_the_replays_tip_error_and_its_csv_is_the_cores() {
    let page = Page::open(1280, 1000).await;
    assert_eq!(page.open_hash("view=sweep&sweep=ks&from=5&to=20&n=4&replay=rigid").await, "ready");
    let ink = page.canvas_ink().await;
    assert!(ink.len() == 5 && ink.iter().all(|i| *i > DRAWN_INK), "{ink:?}");
    let base = Params { replay: Replay::Rigid, ..Params::default() };
    let req = SweepRequest { key: "ks".into(), from: 5.0, to: 20.0, n: 4, log: false };
    let native = sweep_csv(&sweep(&base, &req).unwrap());
    assert!(native.lines().next().unwrap().ends_with(",replay_tip_error"));
    let csv = page.download_text("#export-sweep", "flexarm-sweep.csv").await;
    assert_eq!(csv, native);
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}
