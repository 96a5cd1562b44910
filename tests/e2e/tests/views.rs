//! The four views (Paper, Flexible effect, Compare, Sweep), in headless Chromium.
//! - The motor and wrist toggles change the time charts; each tab shows its view, puts
//!   it in the link, and draws what no other view draws.
//! - The Flexible view shows its figures and note and reacts to the hold; Compare
//!   lists a row per option and changes with its key; Sweep draws, states its values
//!   and changes with its parameter, each in the link.
//! - Every compare variant equals the single run of its params, figure by figure.
//! - A click (a real pointer) on a sweep point sets the swept parameter to that point's value.
//! - A long sweep goes on (its progress moving) after a toggle that leaves its inputs
//!   alone, gives way to another view (whose result comes before any finished sweep),
//!   and finishes when its view comes back.

use flexarm::model::sweep::SweepRow;
use flexarm::model::{JointProfile, Params, SurfaceProfile};
use flexarm_e2e::{key, Page};

#[tokio::test(flavor = "multi_thread")]
async fn view_toggles_and_tabs_change_the_plots() {
    let page = Page::load(1280, 1000).await;
    for id in ["#view-motor", "#view-wrist"] {
        let before = page.canvas_prints().await;
        page.click(id).await;
        page.wait_state("ready").await;
        let after = page.canvas_prints().await;
        assert_ne!(before[..2], after[..2], "{id} did not change the time plots");
        page.click(id).await;
        page.wait_state("ready").await;
    }
    let mut seen = vec![page.canvas_prints().await];
    for view in ["flexible", "compare", "sweep", "paper"] {
        page.click(&format!("#tab-{view}")).await;
        page.wait_state_for("ready", 60).await;
        assert_eq!(page.js("return document.body.dataset.view").await, view);
        assert!(page.href().await.contains(&format!("view={view}")) || view == "paper");
        let prints = page.canvas_prints().await;
        if view != "paper" {
            assert!(!seen.contains(&prints), "{view} drew what another view drew");
        }
        seen.push(prints);
    }
    assert_eq!(page.errors().await, Vec::<String>::new());
}

#[tokio::test(flavor = "multi_thread")]
async fn each_view_draws_and_reacts_to_its_controls() {
    let page = Page::open(1280, 1000).await;
    // Flexible effect: the flexible part, the mid-span deflection, its figures and the note.
    assert_eq!(page.open_hash("view=flexible").await, "ready");
    assert!(page.every_canvas_drawn().await, "{:?}", page.canvas_ink().await);
    let figures = page.text("#figures").await;
    for part in ["Peak |tau2 - tau2 rigid|", "Residual vibration", "needs a hold", "Mode change", "Motor energy"] {
        assert!(figures.contains(part), "{part} missing: {figures}");
    }
    assert!(page.text(".view-note[data-for='flexible']").await.contains("number of modes"));
    let before = page.canvas_prints().await;
    page.keys("#ctl-dwell", key::END).await;
    page.wait_state("ready").await;
    assert_ne!(page.canvas_prints().await, before, "the hold changes the flexible charts");
    let figures = page.text("#figures").await;
    assert!(figures.contains(" of l2, in the hold"), "{figures}");
    assert!(page.href().await.contains("dwell=5"), "{}", page.href().await);

    // Compare: five surface profiles, then the four joint profiles.
    assert_eq!(page.open_hash("view=compare").await, "ready");
    let rows = page.js("return document.querySelectorAll('#compare-table tbody tr').length").await;
    assert_eq!(rows, 5);
    let before = page.canvas_prints().await;
    page.choose("#compare-key", "joint_profile").await;
    page.wait_state("ready").await;
    assert_eq!(page.js("return document.querySelectorAll('#compare-table tbody tr').length").await, 4);
    assert_ne!(page.canvas_prints().await, before);
    assert!(page.href().await.contains("compare=joint_profile"));

    // Sweep: a short one, then another parameter.
    assert_eq!(page.open_hash("view=sweep&n=5").await, "ready");
    assert!(page.every_canvas_drawn().await);
    assert!(page.text("#sweep-status").await.starts_with("5 values"));
    let before = page.canvas_prints().await;
    page.choose("#sweep-key", "ei2").await;
    page.wait_state_for("ready", 60).await;
    assert_ne!(page.canvas_prints().await, before);
    assert!(page.href().await.contains("sweep=ei2"));
    // Its range, its points (each set by Enter) and its spacing.
    for (css, text, entry) in [("#sweep-from", "1", "from=1"), ("#sweep-to", "4", "to=4"), ("#sweep-n", "3", "n=3")] {
        let before = page.canvas_prints().await;
        page.fill(css, text).await;
        page.type_keys(key::ENTER).await;
        page.wait_state_for("ready", 60).await;
        assert!(page.href().await.contains(entry), "{entry}: {}", page.href().await);
        assert_ne!(page.canvas_prints().await, before, "{css} redraws the sweep");
    }
    assert!(page.text("#sweep-status").await.starts_with("3 values"), "{}", page.text("#sweep-status").await);
    let before = page.canvas_prints().await;
    page.click("#sweep-log").await;
    page.wait_state_for("ready", 60).await;
    assert!(page.href().await.contains("log=1"), "{}", page.href().await);
    assert_ne!(page.canvas_prints().await, before, "log spacing redraws the sweep");
    assert_eq!(page.errors().await, Vec::<String>::new());
}

#[tokio::test(flavor = "multi_thread")]
async fn compare_variants_equal_single_runs() {
    let page = Page::open(1280, 1000).await;
    // Figs 4, 6 and 8 in one view, with the septic profile: the joint profiles on the stationary surface.
    let hash = "view=compare&compare=joint_profile&surface.profile=stationary&ks=15";
    assert_eq!(page.open_hash(hash).await, "ready");
    let rows = page.js("return window.flexarm.result().variants").await;
    let rows = rows.as_array().unwrap();
    assert_eq!(rows.len(), 4);
    for (row, (joint, name)) in rows.iter().zip([
        (JointProfile::Sine, "sine"),
        (JointProfile::Polynomial, "polynomial"),
        (JointProfile::Gaussian, "gaussian"),
        (JointProfile::Septic, "septic"),
    ]) {
        let mut p = Params::default();
        p.surface.profile = SurfaceProfile::Stationary;
        p.ks = 15.0;
        p.joint_profile = joint;
        let single = serde_json::to_value(SweepRow::of(0.0, &flexarm::simulate(&p).unwrap())).unwrap();
        assert_eq!(row["option"], name);
        assert_eq!(row["current"], name == "sine");
        for (key, value) in single.as_object().unwrap() {
            if key != "value" {
                assert_eq!(&row[key], value, "{name}: {key} of the variant and of the single run");
            }
        }
    }
    let shown = page.text("#compare-table").await;
    assert!(shown.contains("sine (current)") && shown.contains("gaussian"), "{shown}");
}

#[tokio::test(flavor = "multi_thread")]
async fn clicking_a_sweep_point_sets_the_parameter() {
    let page = Page::open(1280, 1000).await;
    assert_eq!(page.open_hash("view=sweep&sweep=ks&from=0&to=100&n=11").await, "ready");
    // The middle of the first chart's plotting area: ks = 50.
    let at = page
        .js("const c = document.getElementById('plot-0'); const r = c.getBoundingClientRect();
             return window.flexarm.layout().then(l => { const p = l[0].plots[0];
               return [(p.left + p.right) / 2 / l[0].width * r.width, (p.top + p.bottom) / 2 / l[0].height * r.height]; })")
        .await;
    let (x, y) = (at[0].as_f64().unwrap(), at[1].as_f64().unwrap());
    page.click_at("#plot-0", x, y).await;
    page.wait_state_for("ready", 60).await;
    assert_eq!(page.js("return window.flexarm.state().params.ks").await, 50.0);
    assert!(page.href().await.contains("ks=50"));
    assert_eq!(page.js("return document.body.dataset.view").await, "sweep");
}

#[tokio::test(flavor = "multi_thread")]
async fn a_long_sweep_gives_way_to_another_view_and_shows_its_progress_after_a_toggle() {
    let page = Page::open(1280, 900).await;
    page.client.goto(&format!("{}#steps=20000&view=sweep&n=201", page.url)).await.unwrap();
    page.until(
        60,
        "return !document.getElementById('progress').hidden && document.getElementById('progress-text').textContent",
    )
    .await;
    // A toggle that leaves the sweep's inputs alone: the sweep goes on, its progress shows.
    page.click("#view-motor").await;
    let first = page.text("#progress-text").await;
    let quoted = serde_json::json!(first);
    page.until(60, &format!("return document.getElementById('progress-text').textContent !== {quoted}")).await;
    assert_eq!(page.state().await, "busy", "the sweep goes on after the toggle");
    assert_eq!(page.js("return document.getElementById('progress').hidden").await, false, "the progress shows");
    // Another view does not wait for the sweep: its result comes before the sweep
    // could finish (no finished sweep came first), and it is shown.
    let from = page.js("return window.flexarm.events.length").await;
    page.click("#tab-paper").await;
    assert_eq!(page.settle(60).await, "ready");
    let events = page.js(&format!("return window.flexarm.events.slice({from})")).await;
    let results: Vec<&serde_json::Value> =
        events.as_array().unwrap().iter().filter(|e| e["type"] == "result").collect();
    assert!(results.iter().all(|e| e["finished"] != true), "the Paper view waited for the sweep: {results:?}");
    assert_eq!(page.js("return document.body.dataset.view").await, "paper");
    assert!(page.text("#figures").await.contains("Peak normal force"), "the Paper view's figures");
    // Back in the sweep view it goes on and finishes.
    page.click("#tab-sweep").await;
    assert_eq!(page.settle(120).await, "ready");
    assert!(page.text("#sweep-status").await.starts_with("201 values"), "{}", page.text("#sweep-status").await);
    let errors = page.errors().await;
    assert!(errors.is_empty(), "{errors:?}");
}
