//! The four views, the worker and its fallback, the sweep's CSV against the core's,
//! the compare variants against single runs, links as issue 7 writes them and 300
//! generated ones, long animation frames in the heavy cases, the phone layout and
//! the drawn labels at every width.

use flexarm::model::sweep::{sweep, sweep_csv, SweepRequest, SweepRow};
use flexarm::model::{JointProfile, Params, SurfaceProfile};
use flexarm_e2e::{key, repo_root, Page};
use serde_json::Value;

/// Opens a hash on the page and waits until it is drawn or refused (a fresh load).
async fn open(page: &Page, hash: &str) -> String {
    page.client.goto("about:blank").await.unwrap();
    page.client.goto(&format!("{}#{hash}", page.url)).await.unwrap();
    settle(page).await
}

/// Waits until the page is "ready", "error" or "stopped" and returns which.
async fn settle(page: &Page) -> String {
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(120);
    loop {
        let state = page.state().await;
        if ["ready", "error", "stopped"].contains(&state.as_str()) {
            return state;
        }
        assert!(std::time::Instant::now() < deadline, "the page stayed {state:?}; errors {:?}", page.errors().await);
        tokio::time::sleep(std::time::Duration::from_millis(50)).await;
    }
}

fn number(v: &Value) -> Option<f64> {
    v.as_f64()
}

#[tokio::test(flavor = "multi_thread")]
async fn each_view_draws_and_reacts_to_its_controls() {
    let page = Page::open(1280, 1000).await;
    // Flexible effect: the flexible part, the mid-span deflection, its figures and the note.
    assert_eq!(open(&page, "view=flexible").await, "ready");
    assert!(page.canvas_ink().await.iter().all(|ink| *ink > 2000), "{:?}", page.canvas_ink().await);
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
    assert!(figures.contains("mm =") && figures.contains("in the hold"), "{figures}");
    assert!(page.href().await.contains("dwell=5"), "{}", page.href().await);

    // Compare: five surface profiles, then the three joint profiles.
    assert_eq!(open(&page, "view=compare").await, "ready");
    let rows = page.js("return document.querySelectorAll('#compare-table tbody tr').length").await;
    assert_eq!(rows, 5);
    let before = page.canvas_prints().await;
    page.choose("#compare-key", "joint_profile").await;
    page.wait_state("ready").await;
    assert_eq!(page.js("return document.querySelectorAll('#compare-table tbody tr').length").await, 3);
    assert_ne!(page.canvas_prints().await, before);
    assert!(page.href().await.contains("compare=joint_profile"));

    // Sweep: a short one, then another parameter.
    assert_eq!(open(&page, "view=sweep&n=5").await, "ready");
    assert!(page.canvas_ink().await.iter().all(|ink| *ink > 2000));
    assert!(page.text("#sweep-status").await.starts_with("5 values"));
    let before = page.canvas_prints().await;
    page.choose("#sweep-key", "ei2").await;
    page.wait_state_for("ready", 60).await;
    assert_ne!(page.canvas_prints().await, before);
    assert!(page.href().await.contains("sweep=ei2"));
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn compare_variants_equal_single_runs() {
    let page = Page::open(1280, 1000).await;
    // Figs 4, 6 and 8 in one view: the joint profiles on the stationary surface.
    assert_eq!(open(&page, "view=compare&compare=joint_profile&surface.profile=stationary&ks=15").await, "ready");
    let rows = page.js("return window.flexarm.result().variants").await;
    let rows = rows.as_array().unwrap();
    assert_eq!(rows.len(), 3);
    for (row, (joint, name)) in rows.iter().zip([
        (JointProfile::Sine, "sine"),
        (JointProfile::Polynomial, "polynomial"),
        (JointProfile::Gaussian, "gaussian"),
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
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn the_sweep_csv_equals_the_cores() {
    let page = Page::open(1280, 1000).await;
    for (hash, req) in [
        (
            "view=sweep&sweep=ks&from=5&to=50&n=7",
            SweepRequest { key: "ks".into(), from: 5.0, to: 50.0, n: 7, log: false },
        ),
        // Log spacing, with values out of the arm's reach: refused rows are gaps with their reasons.
        (
            "view=sweep&sweep=path.u_end&from=0.1&to=3&n=6&log=1",
            SweepRequest { key: "path.u_end".into(), from: 0.1, to: 3.0, n: 6, log: true },
        ),
    ] {
        assert_eq!(open(&page, hash).await, "ready", "{hash}");
        let csv = page.js("return window.flexarm.export('sweep-csv')").await;
        let native = sweep_csv(&sweep(&Params::default(), &req).unwrap());
        assert_eq!(csv.as_str().unwrap(), native, "{hash}");
        // And the command line with the same arguments, byte for byte.
        let (from, to, n) = (req.from.to_string(), req.to.to_string(), req.n.to_string());
        let mut args = vec!["run", "-q", "--bin", "flexarm", "--", "sweep", "--param", &req.key, "--from", &from];
        args.extend(["--to", &to, "--n", &n, "--format", "csv"]);
        if req.log {
            args.push("--log");
        }
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
        let out = std::process::Command::new(cargo).args(&args).current_dir(repo_root()).output().unwrap();
        assert!(out.status.success(), "flexarm sweep: {}", String::from_utf8_lossy(&out.stderr));
        assert_eq!(
            csv.as_str().unwrap(),
            String::from_utf8(out.stdout).unwrap(),
            "{hash}: the page and `flexarm sweep`"
        );
        let refused = native.lines().skip(1).filter(|l| l.split(',').nth(1).is_some_and(|e| !e.is_empty())).count();
        let listed = page.js("return document.querySelectorAll('#sweep-refused li').length").await;
        assert_eq!(listed.as_u64().unwrap() as usize, refused, "{hash}: every refused value is listed");
    }
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn clicking_a_sweep_point_sets_the_parameter() {
    let page = Page::open(1280, 1000).await;
    assert_eq!(open(&page, "view=sweep&sweep=ks&from=0&to=100&n=11").await, "ready");
    // The middle of the first chart's plotting area: ks = 50.
    let at = page
        .js("const c = document.getElementById('plot-0'); const r = c.getBoundingClientRect();
             return window.flexarm.layout().then(l => { const p = l[0].plots[0];
               return [r.left + (p.left + p.right) / 2 / l[0].width * r.width, r.top + (p.top + p.bottom) / 2 / l[0].height * r.height]; })")
        .await;
    let (x, y) = (at[0].as_f64().unwrap(), at[1].as_f64().unwrap());
    page.js(&format!(
        "document.getElementById('plot-0').dispatchEvent(new MouseEvent('click', {{bubbles: true, clientX: {x}, clientY: {y}}})); return 0"
    ))
    .await;
    page.wait_state_for("ready", 60).await;
    assert_eq!(page.js("return window.flexarm.state().params.ks").await, 50.0);
    assert!(page.href().await.contains("ks=50"));
    assert_eq!(page.js("return document.body.dataset.view").await, "sweep");
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn the_worker_and_the_main_thread_fallback_draw_the_same() {
    let page = Page::open(1280, 1000).await;
    let hash = "ks=25&view=flexible&dwell=1";
    assert_eq!(open(&page, hash).await, "ready");
    assert_eq!(page.js("return window.flexarm.mode").await, "worker");
    let worker = page.canvas_prints().await;
    page.client.goto("about:blank").await.unwrap();
    page.client.goto(&format!("{}?worker=0#{hash}", page.url)).await.unwrap();
    assert_eq!(settle(&page).await, "ready");
    assert_eq!(page.js("return window.flexarm.mode").await, "main");
    assert_eq!(page.canvas_prints().await, worker, "the fallback draws the same pixels");
    page.keys("#ctl-ks", key::END).await;
    page.wait_state("ready").await;
    assert_ne!(page.canvas_prints().await, worker, "the fallback reacts");
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

/// A seeded generator of test inputs.
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        self.0 >> 33
    }
    fn pick<'a>(&mut self, list: &[&'a str]) -> &'a str {
        list[self.next() as usize % list.len()]
    }
}

/// An entry as the browser keeps it in the URL's fragment (it percent-encodes the
/// fragment set: space, ", <, >, `).
fn in_fragment(entry: &str) -> String {
    entry.replace(' ', "%20").replace('"', "%22").replace('<', "%3C").replace('>', "%3E").replace('`', "%60")
}

/// The notice's quote of an entry (the page cuts at 80 characters).
fn cut(text: &str) -> String {
    if text.chars().count() > 80 {
        format!("{}...", text.chars().take(80).collect::<String>())
    } else {
        text.to_string()
    }
}

#[tokio::test(flavor = "multi_thread")]
async fn hashes_from_issue_7_and_300_generated_ones_give_ready_or_a_named_refusal() {
    let page = Page::open(1280, 1000).await;
    // Issue 7's reproductions, as written there.
    assert_eq!(open(&page, "%=1").await, "ready", "a broken escape on load is a notice");
    assert!(page.text("#notice").await.contains("broken percent escape"));
    page.js("location.hash = '%=2'; return 0").await;
    tokio::time::sleep(std::time::Duration::from_millis(300)).await;
    assert_eq!(settle(&page).await, "ready", "a broken escape on a hash change is a notice");
    assert_eq!(page.js("return document.getElementById('banner').hidden").await, true);
    for (hash, part) in [
        ("motor=2", "motor: `2` is not 1 or 0"),
        ("compare=yes", "compare: `yes` is not one of"),
        ("duration=0b11", "duration: `0b11` is not a number"),
        ("t=0x10", "t: `0x10` is not a number"),
        ("ks=%205%20", "ks: ` 5 ` is not a number"),
        ("ks=1e-400", "ks: 1e-400 underflows"),
        ("ks=1e400", "ks: 1e400 overflows"),
    ] {
        assert_eq!(open(&page, hash).await, "ready", "{hash}");
        let notice = page.text("#notice").await;
        assert!(notice.contains(part), "{hash}: {notice}");
    }
    let started = std::time::Instant::now();
    assert_eq!(open(&page, "steps=200000&modes=10&beam_points=1001&compare=1").await, "error");
    assert!(started.elapsed().as_secs_f64() < 5.0, "a refusal, not a freeze");
    let message = page.text("#ctl-beam_points-error").await;
    assert!(message.contains("limit of 50000000") && message.contains("lower"), "{message}");
    assert_eq!(page.errors().await, Vec::<String>::new(), "no trap, no uncaught error");
    // Recovery: the error goes when the input is good again.
    page.click("#reset").await;
    page.wait_state("ready").await;

    // 300 generated hashes: good entries, bad ones (each must be listed), extremes.
    let good = [
        "ks=20",
        "modes=5",
        "view=flexible",
        "joint_profile=gaussian",
        "t=100",
        "dwell=1",
        "motor=1",
        "wrist=true",
        "surface.profile=stationary",
        "compare=contact",
        "ei2=5",
        "duration=2",
        "steps=400",
        "beam_points=2",
        "modes=20",
        "m3_start=0",
        "gaussian_sigma=0.02",
        "surface.alpha_end=150",
        "contact=unilateral",
    ];
    let bad = [
        "%=1",
        "ks=%zz",
        "%E0%A4%A=1",
        "xyz=1",
        "<img src=x onerror=alert(1)>=1",
        "ks=<script>alert(1)</script>",
        "ks=0x10",
        "ks=%205",
        "ks=1e-400",
        "ks=1e400",
        "modes=999",
        "modes=2.5",
        "motor=2",
        "compare=yes",
        "view=nowhere",
        "joint_profile=wobbly",
        "t=-1",
        "__proto__=1",
        "constructor=x",
        "ks=",
        "ks",
        "n=1000",
        "sweep=joint_profile",
        "steps=1e9",
        "duration=0",
        "l1=-5",
        "surface.pivot=1,2,3",
        "%F0%9F%98%80=1",
        "javascript:alert(1)=1",
        "ks=NaN",
        "ks=Infinity",
        "ks=+5",
        "ks=.5",
        "ks=1_0",
    ];
    let mut rng = Lcg(20261214);
    let mut previous = String::new();
    for i in 0..300 {
        let mut entries: Vec<String> = Vec::new();
        let mut listed: Vec<String> = Vec::new();
        let mut keys = std::collections::HashSet::new();
        for _ in 0..1 + rng.next() % 6 {
            let entry = if rng.next().is_multiple_of(2) { rng.pick(&good) } else { rng.pick(&bad) };
            let k = entry.split('=').next().unwrap().to_string();
            if !keys.insert(k) {
                continue;
            }
            if bad.contains(&entry) {
                listed.push(entry.to_string());
            }
            entries.push(entry.to_string());
        }
        if i == 150 {
            let garbage: String = (0..100 * 1024).map(|k| (b'a' + (k % 26) as u8) as char).collect();
            entries.push(format!("{garbage}=1"));
            listed.push(format!("{garbage}=1"));
        }
        let hash = entries.join("&");
        if hash == previous {
            continue;
        }
        previous = hash.clone();
        let state = open(&page, &hash).await;
        assert!(state == "ready" || state == "error", "#{hash}: {state}");
        if state == "error" {
            let named = page
                .js("return Array.from(document.querySelectorAll('.error')).map(e => e.textContent).join(' ')")
                .await;
            assert!(!named.as_str().unwrap().trim().is_empty(), "#{hash}: a refusal with no message");
        }
        let quoted =
            page.js("return Array.from(document.querySelectorAll('#notice-list code')).map(c => c.textContent)").await;
        let quoted: Vec<String> = quoted.as_array().unwrap().iter().map(|q| q.as_str().unwrap().to_string()).collect();
        for entry in &listed {
            let entry = cut(&in_fragment(entry));
            assert!(quoted.contains(&entry), "#{}: {entry} not listed in {quoted:?}", cut(&hash));
        }
        assert_eq!(quoted.len(), listed.len(), "#{}: only the bad entries are listed: {quoted:?}", cut(&hash));
        let errors = page.errors().await;
        assert!(errors.is_empty(), "#{}: {errors:?}", cut(&hash));
    }
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn on_a_phone_the_watched_plot_stays_on_screen_while_a_control_moves() {
    let page = Page::load(390, 844).await;
    // The last control of the surface group, near the bottom of the page.
    page.js("document.getElementById('ctl-path-u_end').scrollIntoView({block: 'center'}); return 0").await;
    page.keys("#ctl-path-u_end", key::HOME).await;
    page.keys("#ctl-path-u_end", "\u{e014}").await; // arrow right: back in reach
    settle(&page).await;
    let on_screen = page
        .js("const r = document.getElementById('plot-0').getBoundingClientRect();
             const c = document.getElementById('ctl-path-u_end').getBoundingClientRect();
             return [r.top, r.bottom, window.innerHeight, c.top, c.bottom]")
        .await;
    let v: Vec<f64> = on_screen.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert!(v[0] >= -1.0 && v[1] <= v[2] + 1.0, "the plot {v:?} is off screen");
    assert!(v[3] >= v[1] && v[4] <= v[2], "the control {v:?} is under the plot and on screen");
    page.close().await;
}

/// Whether two boxes [left, top, right, bottom] overlap by more than a pixel.
fn overlap(a: &[f64], b: &[f64]) -> bool {
    a[0] < b[2] - 1.0 && b[0] < a[2] - 1.0 && a[1] < b[3] - 1.0 && b[1] < a[3] - 1.0
}

fn rect(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

#[tokio::test(flavor = "multi_thread")]
async fn no_two_labels_overlap_and_no_legend_covers_a_curve_at_any_width() {
    let page = Page::open(1280, 900).await;
    // With the replay, so its chart and the scene's paths are measured too; the
    // paper's torques stop it, whose legend is the longest.
    for (view, replay) in [
        ("paper", "replay=none"),
        ("paper", "replay=flexible"),
        ("paper", "replay=flexible&formulation=paper"),
        ("flexible", "replay=rigid"),
        ("compare", "replay=flexible&compare=formulation"),
        ("sweep", "replay=flexible"),
    ] {
        assert_eq!(open(&page, &format!("view={view}&dwell=1&n=21&{replay}")).await, "ready");
        let charts = if replay == "replay=none" { 4 } else { 5 };
        assert_eq!(page.js("return window.flexarm.layout().then(l => l.length)").await, charts, "{view} {replay}");
        for width in [360u32, 390, 480, 768, 1024, 1280, 1600, 1920] {
            page.client.set_window_size(width, 900).await.unwrap();
            tokio::time::sleep(std::time::Duration::from_millis(200)).await;
            settle(&page).await;
            let layouts = page.js("return window.flexarm.layout()").await;
            for (i, l) in layouts.as_array().unwrap().iter().enumerate() {
                let (w, h) = (number(&l["width"]).unwrap(), number(&l["height"]).unwrap());
                let texts: Vec<(Vec<f64>, String)> = l["texts"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|t| (rect(&t["rect"]), t["text"].as_str().unwrap().to_string()))
                    .collect();
                assert!(texts.len() > 2, "{view} {replay} {width}px canvas {i}: {} texts", texts.len());
                for (k, (a, ta)) in texts.iter().enumerate() {
                    assert!(
                        a[0] >= -1.0 && a[1] >= -1.0 && a[2] <= w + 1.0 && a[3] <= h + 1.0,
                        "{view} {replay} {width}px canvas {i}: `{ta}` {a:?} leaves the {w}x{h} canvas"
                    );
                    for (b, tb) in &texts[k + 1..] {
                        assert!(
                            !overlap(a, b),
                            "{view} {replay} {width}px canvas {i}: `{ta}` {a:?} overlaps `{tb}` {b:?}"
                        );
                    }
                }
                for legend in l["legends"].as_array().unwrap() {
                    let g = rect(legend);
                    for curve in l["curves"].as_array().unwrap() {
                        for p in curve.as_array().unwrap() {
                            let (x, y) = (p[0].as_f64().unwrap(), p[1].as_f64().unwrap());
                            assert!(
                                !(x > g[0] && x < g[2] && y > g[1] && y < g[3]),
                                "{view} {replay} {width}px canvas {i}: the legend {g:?} covers ({x}, {y})"
                            );
                        }
                    }
                }
            }
        }
        page.client.set_window_size(1280, 900).await.unwrap();
    }
    page.close().await;
}
