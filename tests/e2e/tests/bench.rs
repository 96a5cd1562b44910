//! The page's speed figures of issue 11, measured from outside: real mouse drags
//! through WebDriver actions (trusted input events), the main-thread time of each
//! input event (the page's capturing `input` listener on document to its bubbling
//! one), the long animation frames of the heavy cases, and the first plots after
//! navigation. Run by `cargo xtask bench`; benchmarks, not timed tests.

use flexarm_e2e::{quantile, Page};

async fn settle(page: &Page, secs: u64) {
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(secs);
    while !["ready", "error", "stopped"].contains(&page.state().await.as_str()) {
        assert!(std::time::Instant::now() < deadline, "the page did not settle");
        tokio::time::sleep(std::time::Duration::from_millis(50)).await;
    }
}

fn longest(frames: &[f64]) -> f64 {
    frames.iter().copied().fold(0.0, f64::max)
}

#[tokio::test(flavor = "multi_thread")]
#[ignore = "benchmark: run by cargo xtask bench"]
async fn page_benchmark() {
    let page = Page::open(1280, 720).await;
    page.client.goto(&page.url.clone()).await.unwrap();
    settle(&page, 30).await;
    let first = page.js("return window.flexarmFirstReady").await.as_f64().unwrap_or(f64::NAN);
    let wasm = page
        .js("return performance.getEntriesByType('resource').filter(e => e.name.endsWith('.wasm')).map(e => e.decodedBodySize)[0]")
        .await;
    println!(
        "page: first plots {first:.0} ms after navigation start; wasm {wasm} bytes; engine in a {}",
        page.js("return window.flexarmMode").await
    );
    for (view, hash) in [("paper", "view=paper"), ("flexible", "view=flexible"), ("compare", "view=compare")] {
        page.client.goto(&format!("{}#{hash}", page.url)).await.unwrap();
        settle(&page, 30).await;
        page.js("window.flexarmInputTimes.length = 0; window.flexarmLongFrames.length = 0; return 0").await;
        for _ in 0..2 {
            page.drag("#ctl-ks", 60, 16).await;
            settle(&page, 30).await;
        }
        let times = page.input_times().await;
        let frames = page.long_frames().await;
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
    for (what, hash) in [
        ("steps = 200000, modes = 20, from a link", "steps=200000&modes=20"),
        ("a 201-point sweep", "view=sweep&n=201"),
    ] {
        page.client.goto("about:blank").await.unwrap();
        let start = std::time::Instant::now();
        page.client.goto(&format!("{}#{hash}", page.url)).await.unwrap();
        settle(&page, 300).await;
        let frames = page.long_frames().await;
        println!(
            "page: {what}: done in {:.1} s, long animation frames {} (longest {:.0} ms)",
            start.elapsed().as_secs_f64(),
            frames.len(),
            longest(&frames)
        );
    }
    page.close().await;
}
