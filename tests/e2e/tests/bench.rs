//! The page's speed figures, measured from outside: real mouse drags
//! through WebDriver actions (trusted input events), the main-thread time of each
//! input event (the page's capturing `input` listener on document to its bubbling
//! one), the long animation frames of the heavy cases, and the first plots after
//! navigation. Run by `cargo xtask bench`; benchmarks, not timed tests.

use flexarm_e2e::{quantile, Page};

fn longest(frames: &[f64]) -> f64 {
    frames.iter().copied().fold(0.0, f64::max)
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
