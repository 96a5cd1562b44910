//! Frames: no long animation frame after the first plots, and no script of the page
//! over 50 ms, in the heavy cases, in headless Chromium: 200000 steps and 20 modes from
//! a link, with an input while it runs (the latest input wins) and then to its end; a
//! 201-point sweep; a sweep cancelled on the way, whose status says where it stopped.
//! A pointer drag writes no history until its release has rendered its frame.
//! A test binary of its own, which `cargo xtask test` runs alone, so that no other
//! browser competes for the machine's two cores while it measures. The browser's own
//! first frames of a fresh page (parsing and first layout) are not the page's work:
//! the benchmark reports them.

use flexarm_e2e::{key, Page};

/// Long animation frames after the first plots, and scripts of the page that ran
/// for more than 50 ms within any frame (the browser's own first frames while it
/// parses and lays out a fresh page are reported by the benchmark, not counted here).
async fn long_work(page: &Page) -> Vec<String> {
    let v = page
        .js("const first = window.flexarm.firstReady || 0;
             return window.flexarm.longFrames.flatMap(f => {
               const slow = f.scripts.filter(s => Number(s.split(' ').slice(-2)[0]) > 50);
               return f.start > first || slow.length ? [JSON.stringify(f)] : [];
             })")
        .await;
    v.as_array().unwrap().iter().map(|x| x.as_str().unwrap().to_string()).collect()
}

#[tokio::test(flavor = "multi_thread")]
async fn heavy_cases_have_no_long_animation_frame() {
    let page = Page::open(1280, 720).await;
    // The largest run the table allows with 20 modes, from a link; moving a control
    // meanwhile: the latest input wins (the long run is ended).
    page.client.goto(&format!("{}#steps=200000&modes=20", page.url)).await.unwrap();
    tokio::time::sleep(std::time::Duration::from_millis(1500)).await;
    assert_eq!(page.state().await, "busy");
    page.keys("#ctl-ks", key::END).await;
    tokio::time::sleep(std::time::Duration::from_millis(300)).await;
    assert_eq!(page.settle(120).await, "ready");
    assert_eq!(page.js("return window.flexarm.state().params.steps").await, 200000);
    let long = long_work(&page).await;
    assert!(long.is_empty(), "long animation frames with a heavy link: {long:?}");
    // The heavy run itself, to its end, while the page answers input.
    page.client.goto("about:blank").await.unwrap();
    page.client.goto(&format!("{}#steps=200000&modes=20&ks=20", page.url)).await.unwrap();
    tokio::time::sleep(std::time::Duration::from_millis(500)).await;
    page.click("#view-wrist").await;
    assert_eq!(page.settle(120).await, "ready");
    let long = long_work(&page).await;
    assert!(long.is_empty(), "long animation frames during the heavy run: {long:?}");
    // A 201-point sweep.
    page.client.goto(&format!("{}#view=sweep&n=201", page.url)).await.unwrap();
    assert_eq!(page.settle(120).await, "ready");
    let long = long_work(&page).await;
    assert!(long.is_empty(), "long animation frames during a 201-point sweep: {long:?}");
    // Another, cancelled on the way: its points so far stay.
    page.client.goto(&format!("{}#view=sweep&n=201&sweep=ei2&steps=10000", page.url)).await.unwrap();
    tokio::time::sleep(std::time::Duration::from_millis(800)).await;
    assert_eq!(page.js("return document.getElementById('progress').hidden").await, false, "the progress bar shows");
    page.click("#cancel").await;
    assert_eq!(page.settle(120).await, "stopped");
    assert!(page.text("#sweep-status").await.starts_with("stopped after"));
    let long = long_work(&page).await;
    assert!(long.is_empty(), "long animation frames around a cancelled sweep: {long:?}");
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn a_drag_writes_the_url_only_after_its_release_has_its_frame() {
    let page = Page::load(1280, 720).await;
    // Every history write, and the first frame after the last pointerup, by time.
    page.js("window.probe = { writes: [], released: null };
         const write = history.replaceState.bind(history);
         history.replaceState = (...a) => { window.probe.writes.push(performance.now()); return write(...a); };
         window.addEventListener('pointerup', () => {
           window.probe.released = null;
           requestAnimationFrame(() => { window.probe.released = performance.now(); });
         });
         return 0")
        .await;
    page.drag("#ctl-ks", 30, 16).await;
    assert_eq!(page.settle(60).await, "ready");
    tokio::time::sleep(std::time::Duration::from_millis(300)).await;
    let probe = page.js("return window.probe").await;
    let released = probe["released"].as_f64().expect("the release had a frame");
    let writes: Vec<f64> = probe["writes"].as_array().unwrap().iter().filter_map(|w| w.as_f64()).collect();
    assert!(!writes.is_empty(), "the drag's state reached the URL");
    assert!(
        writes.iter().all(|w| *w >= released),
        "history written before the release's frame: {writes:?}, frame at {released}"
    );
    assert!(page.href().await.contains("ks="), "{}", page.href().await);
    page.close().await;
}
