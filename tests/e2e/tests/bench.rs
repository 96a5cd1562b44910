//! The page's speed figures, measured from outside: real mouse drags
//! through WebDriver actions (trusted input events) on the served `dist/` under a CPU
//! slowdown (CDP `Emulation.setCPUThrottlingRate`: 1x, 4x as Lighthouse's mobile
//! preset, 6x), in the paper and flexible views at a laptop's and a phone's size, and
//! the startup from navigation to the first plots; then the sources' figures, the
//! heavy cases and Lighthouse. Each drag reports the main-thread time of each input
//! event (the page's capturing `input` listener on document to its bubbling one), the
//! time from each input to the end of the next frame, the long animation frames (over
//! 50 ms) and the time from each input until the plots show its state
//! (`window.flexarm`, www/testing/hooks.js). Run by `cargo xtask bench`; benchmarks, not timed
//! tests.

use flexarm_e2e::{quantile, Page};
use serde_json::json;

fn longest(frames: &[f64]) -> f64 {
    frames.iter().copied().fold(0.0, f64::max)
}

/// The CPU slowdowns the drags and the startup are measured at.
const RATES: [u32; 3] = [1, 4, 6];

/// The drags' views and sizes (CSS pixels: a laptop's, and a phone's, emulated).
const DRAGS: [(&str, u32, u32); 4] =
    [("paper", 1280, 720), ("flexible", 1280, 720), ("paper", 390, 844), ("flexible", 390, 844)];

/// The links whose startup is measured.
const STARTS: [(&str, &str); 2] = [("default link", ""), ("heavy link", "steps=200000&modes=10")];

/// Slows the page's CPU down `rate` times (1: no slowdown).
async fn throttle(page: &Page, rate: u32) {
    page.cdp("Emulation.setCPUThrottlingRate", json!({ "rate": rate })).await;
}

/// One drag's figures.
struct Drag {
    inputs: Vec<f64>,
    paints: Vec<f64>,
    frames: Vec<f64>,
    updates: Vec<f64>,
}

impl Drag {
    fn cell(&self) -> String {
        let over = self.frames.iter().filter(|f| **f > 50.0).count();
        format!(
            "{:>5.1} {:>5.0} {:>3} {:>4.0} {:>5.0}",
            quantile(&self.inputs, 0.95),
            quantile(&self.paints, 0.95),
            over,
            longest(&self.frames),
            quantile(&self.updates, 0.95)
        )
    }
}

/// Drags ks over 60 input events in `view` of dist/ at `width` x `height`, `rate` times slower.
async fn drag(view: &str, width: u32, height: u32, rate: u32) -> Drag {
    let page = Page::open_serving(&flexarm_e2e::dist_dir(), "/", width, height).await;
    page.client.goto(&format!("{}#view={view}", page.url)).await.unwrap();
    assert_eq!(page.settle(60).await, "ready");
    throttle(&page, rate).await;
    tokio::time::sleep(std::time::Duration::from_millis(500)).await;
    page.js("for (const k of ['inputTimes', 'paintTimes', 'updateTimes', 'longFrames']) window.flexarm[k].length = 0; return 0").await;
    page.drag("#ctl-ks", 60, 16).await;
    page.settle(120).await;
    tokio::time::sleep(std::time::Duration::from_millis(500)).await;
    let figures = Drag {
        inputs: page.input_times().await,
        paints: page.numbers("return window.flexarm.paintTimes").await,
        frames: page.long_frames().await,
        updates: page.numbers("return window.flexarm.updateTimes").await,
    };
    if figures.frames.iter().any(|f| *f > 50.0) && std::env::var_os("FLEXARM_BENCH_DETAIL").is_some() {
        println!("page: {view} at {width} x {height}, {rate}x, the long frames: {}", page.long_frame_details().await);
    }
    throttle(&page, 1).await;
    page.close().await;
    figures
}

/// One load's startup figures: its line, and its animation frames over 50 ms before the
/// first plots with the longest.
struct Startup {
    text: String,
    frames_over: usize,
    longest_frame: f64,
}

/// The startup's figures of one load: first plots, and the longest task and animation
/// frame (with how many were over 50 ms) from navigation to the first plots.
async fn startup(page: &Page, hash: &str, rate: u32) -> Startup {
    // The throttle set on the page's origin stays for the loads that follow.
    page.client.goto(&page.url.clone()).await.unwrap();
    page.settle(60).await;
    throttle(page, rate).await;
    page.client.goto("about:blank").await.unwrap();
    page.client.goto(&format!("{}?fresh#{hash}", page.url)).await.unwrap();
    page.settle(120).await;
    let first = page.js("return window.flexarm.firstReady").await.as_f64().unwrap_or(f64::NAN);
    let before =
        |list: &str| format!("return window.flexarm.{list}.filter(f => f.start < {first}).map(f => f.duration)");
    let tasks = page.numbers(&before("longTasks")).await;
    let frames = page.numbers(&before("longFrames")).await;
    let over = |v: &[f64]| v.iter().filter(|d| **d > 50.0).count();
    if (over(&tasks) > 0 || over(&frames) > 0) && std::env::var_os("FLEXARM_BENCH_DETAIL").is_some() {
        println!("page: startup #{hash} at {rate}x, the long frames: {}", page.long_frame_details().await);
    }
    throttle(page, 1).await;
    let text = format!(
        "first plots {first:>5.0} ms, tasks over 50 ms {} (longest {:>3.0} ms), frames over 50 ms {} (longest {:>3.0} ms)",
        over(&tasks),
        longest(&tasks),
        over(&frames),
        longest(&frames)
    );
    Startup { text, frames_over: over(&frames), longest_frame: longest(&frames) }
}

/// The load average of the last minute (the machine is shared: figures taken under load are noisier).
fn load() -> String {
    std::fs::read_to_string("/proc/loadavg").map(|s| s.split(' ').next().unwrap_or("?").to_string()).unwrap_or_default()
}

/// Waits until the machine is quiet (a 1-minute load under 1.5), at most
/// `FLEXARM_BENCH_QUIET_SECS` seconds (60 unless set): on a shared machine another
/// build takes a core from the page, and its figures then measure the build.
async fn quiet() {
    let most = std::env::var("FLEXARM_BENCH_QUIET_SECS").ok().and_then(|s| s.parse().ok()).unwrap_or(60u64);
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(most);
    while load().parse::<f64>().is_ok_and(|l| l >= 1.5) && std::time::Instant::now() < deadline {
        tokio::time::sleep(std::time::Duration::from_secs(5)).await;
    }
}

#[tokio::test(flavor = "multi_thread")]
#[ignore = "benchmark: run by cargo xtask bench"]
async fn drags_and_startup_under_cpu_slowdown() {
    println!("page: dist/, ks dragged over 60 input events; per slowdown: main thread per input p95 (ms), input to the next frame p95 (ms), long animation frames over 50 ms and the longest (ms), input to plots updated p95 (ms)");
    let mut rows = Vec::new();
    // The targets: no animation frame over 50 ms in a 4x drag, a p95 of the main thread
    // per input of at most 12 ms at 6x, no frame over 50 ms before the first plots at 1x.
    let (mut over_at_4, mut longest_at_4, mut p95_at_6) = (0, 0.0f64, 0.0f64);
    for (view, width, height) in DRAGS {
        let mut cells = Vec::new();
        for rate in RATES {
            quiet().await;
            let before = load();
            let figures = drag(view, width, height, rate).await;
            if rate == 4 {
                over_at_4 += figures.frames.iter().filter(|f| **f > 50.0).count();
                longest_at_4 = longest_at_4.max(longest(&figures.frames));
            }
            if rate == 6 {
                p95_at_6 = p95_at_6.max(quantile(&figures.inputs, 0.95));
            }
            cells.push(format!("{rate}x: {} (load {before} to {})", figures.cell(), load()));
        }
        rows.push(format!("{view:>8} {width:>4} x {height:<4} | {}", cells.join(" | ")));
    }
    for row in rows {
        println!("page: {row}");
    }
    let page = Page::open_serving(&flexarm_e2e::dist_dir(), "/", 1280, 720).await;
    let (mut over_at_start, mut longest_at_start) = (0, 0.0f64);
    for (name, hash) in STARTS {
        for rate in [1, 4] {
            for _ in 0..3 {
                quiet().await;
                let before = load();
                let figures = startup(&page, hash, rate).await;
                if rate == 1 {
                    over_at_start += figures.frames_over;
                    longest_at_start = longest_at_start.max(figures.longest_frame);
                }
                println!("page: startup, {name} at {rate}x: {} (load {before} to {})", figures.text, load());
            }
        }
    }
    page.close().await;
    println!(
        "page: target, 4x drags: {} frames over 50 ms, the longest {}",
        over_at_4,
        against(longest_at_4, "ms", "no frame over 50 ms", over_at_4 == 0)
    );
    println!(
        "page: target, 6x drags: main thread per input p95 {}",
        against(p95_at_6, "ms", "at most 12 ms", p95_at_6 <= 12.0)
    );
    println!(
        "page: target, startup at 1x (both links, 3 loads each): {} frames over 50 ms before the first plots, the longest {}",
        over_at_start,
        against(longest_at_start, "ms", "no frame over 50 ms", over_at_start == 0)
    );
}

#[tokio::test(flavor = "multi_thread")]
#[ignore = "benchmark: run by cargo xtask bench"]
async fn page_benchmark() {
    let page = Page::open(1280, 720).await;
    page.client.goto(&page.url.clone()).await.unwrap();
    page.settle(30).await;
    let first = page.js("return window.flexarm.firstReady").await.as_f64().unwrap_or(f64::NAN);
    let wasm =
        std::fs::metadata(flexarm_e2e::repo_root().join("www/pkg/flexarm_bg.wasm")).map(|m| m.len()).unwrap_or(0);
    println!(
        "page: the sources (unbundled modules, as the page tests serve them), first plots {first:.0} ms after navigation start in a fresh browser (startup steps {}); wasm {wasm} bytes; engine in a {}",
        page.js("return window.flexarm.startup").await,
        page.js("return window.flexarm.mode").await
    );
    for (view, hash) in [
        ("paper", "view=paper"),
        ("flexible", "view=flexible"),
        ("compare", "view=compare"),
        ("paper with the replay", "view=paper&replay=flexible"),
    ] {
        page.client.goto(&format!("{}#{hash}", page.url)).await.unwrap();
        page.settle(30).await;
        page.js("window.flexarm.inputTimes.length = 0; window.flexarm.longFrames.length = 0; return 0").await;
        for _ in 0..2 {
            page.drag("#ctl-ks", 60, 16).await;
            page.settle(30).await;
        }
        let times = page.input_times().await;
        let frames = page.long_frames().await;
        if !frames.is_empty() {
            println!("page: {view} view, the long frames: {}", page.long_frame_details().await);
        }
        println!(
            "page: {view} view, ks dragged ({} input events): main thread per input event p50 {:.2} ms, p95 {:.2} ms, max {:.2} ms; long animation frames {} (longest {:.0} ms)",
            times.len(),
            quantile(&times, 0.5),
            quantile(&times, 0.95),
            quantile(&times, 1.0),
            frames.len(),
            longest(&frames)
        );
    }
    // The replay at the defaults (docs/model.md §11), timed where the page runs it: in
    // the worker, as the difference of the runs with and without it (target 30 ms).
    page.client.goto(&page.url.clone()).await.unwrap();
    page.settle(30).await;
    let timed = page.js("return window.flexarm.timeReplay(21)").await;
    let median = |k: &str| timed[k]["median"].as_f64().unwrap_or(f64::NAN);
    println!(
        "page: the replay at the defaults in the {}: {:.1} ms flexible, {:.1} ms rigid (run without it {:.1} ms, with it {:.1} ms and {:.1} ms; medians of 21)",
        page.js("return window.flexarm.mode").await,
        median("flexible") - median("none"),
        median("rigid") - median("none"),
        median("none"),
        median("flexible"),
        median("rigid")
    );
    for (what, hash) in [
        ("steps = 200000, modes = 20, from a link", "steps=200000&modes=20"),
        ("a 201-point sweep", "view=sweep&n=201"),
    ] {
        page.client.goto("about:blank").await.unwrap();
        let start = std::time::Instant::now();
        page.client.goto(&format!("{}#{hash}", page.url)).await.unwrap();
        page.settle(300).await;
        let frames = page.long_frames().await;
        if !frames.is_empty() {
            println!(
                "page: {what}, the long frames (first plots at {} ms): {}",
                page.js("return window.flexarm.firstReady").await,
                page.long_frame_details().await
            );
        }
        println!(
            "page: {what}: done in {:.1} s, long animation frames {} (longest {:.0} ms)",
            start.elapsed().as_secs_f64(),
            frames.len(),
            longest(&frames)
        );
    }
    page.close().await;
    // dist/ on a server of its own (the session's next turn).
    let dist = Page::open_serving(&flexarm_e2e::repo_root().join("dist"), "/", 1280, 720).await;
    for _ in 0..2 {
        dist.client.goto("about:blank").await.unwrap();
        dist.client.goto(&dist.url.clone()).await.unwrap();
        dist.settle(30).await;
        let first = dist.js("return window.flexarm.firstReady").await.as_f64().unwrap_or(f64::NAN);
        println!(
            "page: dist/ (what cargo xtask serve serves), first plots {first:.0} ms after navigation start (startup steps {})",
            dist.js("return window.flexarm.startup").await
        );
    }
    dist.close().await;
}

/// Lighthouse (npm, default mobile preset: slow 4G, 4x slower CPU) on the served
/// page and on dist/, with Debian's Chromium; the median of three runs of each
/// category, through the project's server (which sends dist/'s precompressed files).
#[test]
#[ignore = "benchmark: run by cargo xtask bench"]
fn lighthouse_scores() {
    use flexarm_e2e::{repo_root, CHROME_FLAGS};
    use flexarm_server::StaticServer;
    let root = repo_root();
    let bin = root.join("node_modules/.bin/lighthouse");
    assert!(bin.exists(), "{} is missing: cargo xtask bench installs it", bin.display());
    for (name, dir) in [("served page", root.clone()), ("dist/", root.join("dist"))] {
        let server = StaticServer::start(&dir, 0).expect("the server starts");
        let mut runs: Vec<serde_json::Value> = Vec::new();
        for run in 0..3 {
            let out = std::env::temp_dir().join(format!("flexarm-lighthouse-{}-{run}.json", std::process::id()));
            let profile = std::env::temp_dir().join(format!("flexarm-lighthouse-profile-{}-{run}", std::process::id()));
            let flags = format!("{} --user-data-dir={}", CHROME_FLAGS.join(" "), profile.display());
            let status = std::process::Command::new(&bin)
                .env("CHROME_PATH", std::env::var("CHROMIUM").unwrap_or_else(|_| "/usr/bin/chromium".to_string()))
                .args([
                    server.url().as_str(),
                    "--output=json",
                    &format!("--output-path={}", out.display()),
                    "--quiet",
                    &format!("--chrome-flags={flags}"),
                ])
                .status()
                .expect("lighthouse runs");
            assert!(status.success(), "lighthouse failed on the {name}");
            let report: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
            runs.push(report);
            let _ = std::fs::remove_file(&out);
            let _ = std::fs::remove_dir_all(&profile);
        }
        let median = |f: &dyn Fn(&serde_json::Value) -> f64| {
            let mut v: Vec<f64> = runs.iter().map(f).collect();
            v.sort_by(|a, b| a.total_cmp(b));
            v[v.len() / 2]
        };
        let score = |c: &str| median(&|r| r["categories"][c]["score"].as_f64().unwrap_or(f64::NAN));
        let metric = |a: &str| median(&|r| r["audits"][a]["numericValue"].as_f64().unwrap_or(f64::NAN));
        println!(
            "lighthouse, {name} (median of 3): performance {:.2}, accessibility {:.2}, best practices {:.2}, SEO {:.2}; LCP {:.0} ms, CLS {:.3}, TBT {:.0} ms",
            score("performance"),
            score("accessibility"),
            score("best-practices"),
            score("seo"),
            metric("largest-contentful-paint"),
            metric("cumulative-layout-shift"),
            metric("total-blocking-time")
        );
    }
}

/// A figure beside its target, and whether the target holds.
fn against(figure: f64, unit: &str, target: &str, holds: bool) -> String {
    format!("{figure:.1} {unit} (target {target}: {})", if holds { "holds" } else { "MISSED" })
}

/// Long animation frames after the first plots, and scripts of the page that ran for
/// more than 50 ms within any frame (the browser's own first frames, while it parses
/// and lays out a fresh page, are the startup's figures above).
async fn long_work(page: &Page) -> Vec<f64> {
    page.numbers(
        "const first = window.flexarm.firstReady || 0;
         return window.flexarm.longFrames.filter(f => f.start > first
           || f.scripts.some(s => Number(s.split(' ').slice(-2)[0]) > 50)).map(f => f.duration)",
    )
    .await
}

/// The targets the page tests do not time (they check the order of events instead):
/// no long animation frame in the heavy cases; a refusal of a link over the budget
/// shown within 5 s; 1 to 6 history writes in 3 s of playing; the Paper view shown
/// within 5 s while a long sweep computes; Listen's 2 s trace playing its 2 s and
/// ending by itself; the main thread per input of a drag.
#[tokio::test(flavor = "multi_thread")]
#[ignore = "benchmark: run by cargo xtask bench"]
async fn the_heavy_cases_and_the_timed_targets() {
    use flexarm_e2e::key;
    use std::time::{Duration, Instant};
    let page = Page::open(1280, 720).await;
    let heavy = [
        ("a link of 200000 steps and 20 modes, a key while it runs", "steps=200000&modes=20", true),
        ("the same run to its end, a toggle while it runs", "steps=200000&modes=20&ks=20", false),
        ("a 201-point sweep", "view=sweep&n=201", false),
    ];
    for (what, hash, key_while) in heavy {
        quiet().await;
        page.client.goto("about:blank").await.unwrap();
        page.client.goto(&format!("{}#{hash}", page.url)).await.unwrap();
        page.until(60, "return window.flexarm.events && window.flexarm.events.length > 0").await;
        if key_while {
            page.keys("#ctl-ks", key::END).await;
        } else if hash.contains("ks=20") {
            page.click("#view-wrist").await;
        }
        page.settle(300).await;
        let frames = long_work(&page).await;
        println!(
            "page: {what}: long animation frames after the first plots {} (longest {})",
            frames.len(),
            against(longest(&frames), "ms", "none over 50 ms", frames.is_empty())
        );
    }
    // A link over the output budget: refused, at once.
    quiet().await;
    page.client.goto("about:blank").await.unwrap();
    let started = Instant::now();
    page.client.goto(&format!("{}#steps=200000&modes=10&beam_points=1001&compare=1", page.url)).await.unwrap();
    page.settle(60).await;
    let secs = started.elapsed().as_secs_f64();
    println!("page: a link over the output budget refused in {}", against(secs, "s", "under 5 s", secs < 5.0));
    // Playing writes the URL a few times, not once a frame.
    page.client.goto("about:blank").await.unwrap();
    page.goto(&page.url.clone()).await;
    page.js("window.replaced = 0; const r = history.replaceState.bind(history); history.replaceState = (...a) => { window.replaced += 1; r(...a); }; return 0").await;
    page.click("#play").await;
    tokio::time::sleep(Duration::from_secs(3)).await;
    page.click("#play").await;
    let writes = page.js("return window.replaced").await.as_f64().unwrap_or(f64::NAN);
    println!(
        "page: history writes in 3 s of playing: {}",
        against(writes, "", "1 to 6", (1.0..=6.0).contains(&writes))
    );
    // The Paper view while a long sweep computes.
    quiet().await;
    page.client.goto("about:blank").await.unwrap();
    page.client.goto(&format!("{}#steps=20000&view=sweep&n=201", page.url)).await.unwrap();
    page.until(60, "return !document.getElementById('progress').hidden").await;
    let started = Instant::now();
    page.click("#tab-paper").await;
    page.settle(60).await;
    let secs = started.elapsed().as_secs_f64();
    println!("page: the Paper view shown during a 201-point sweep in {}", against(secs, "s", "under 5 s", secs < 5.0));
    // Listen at 2 s a series: it plays its 2 s and ends by itself.
    page.client.goto("about:blank").await.unwrap();
    page.goto(&page.url.clone()).await;
    page.choose("#listen-seconds", "2").await;
    let started = Instant::now();
    page.click("#plot-1-listen").await;
    page.until(20, "return document.getElementById('plot-1-listen').getAttribute('aria-pressed') === 'false'").await;
    let secs = started.elapsed().as_secs_f64();
    println!(
        "page: Listen's 2 s trace of the force chart ended after {}",
        against(secs, "s", "1.9 s to 8 s", (1.9..8.0).contains(&secs))
    );
    // The main thread per input event during drags, with the words once the drag ends.
    let mut times = Vec::new();
    for view in ["paper", "flexible"] {
        page.client.goto("about:blank").await.unwrap();
        page.goto(&format!("{}#view={view}", page.url)).await;
        page.js("window.flexarm.inputTimes.length = 0; return 0").await;
        page.drag("#ctl-ks", 40, 16).await;
        page.settle(60).await;
        times.extend(page.input_times().await);
    }
    let p95 = quantile(&times, 0.95);
    println!(
        "page: main thread per input event during a drag of ks ({} events, sources): p50 {:.2} ms, p95 {}",
        times.len(),
        quantile(&times, 0.5),
        against(p95, "ms", "under 12 ms", p95 < 12.0)
    );
    page.close().await;
}
