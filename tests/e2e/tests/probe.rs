//! The second probe of the page as a careless user would use it (a teacher in class):
//! each problem it found, as a test.

use std::time::{Duration, Instant};

use flexarm_e2e::Page;

/// Opens a hash on the page (a fresh load) and waits until it is drawn or refused.
async fn open(page: &Page, hash: &str) -> String {
    page.client.goto("about:blank").await.unwrap();
    page.client.goto(&format!("{}#{hash}", page.url)).await.unwrap();
    settle(page, 60).await
}

/// Waits up to `secs` until the page is "ready", "error" or "stopped" and returns which.
async fn settle(page: &Page, secs: u64) -> String {
    let deadline = Instant::now() + Duration::from_secs(secs);
    loop {
        let state = page.state().await;
        if ["ready", "error", "stopped"].contains(&state.as_str()) {
            return state;
        }
        assert!(Instant::now() < deadline, "the page stayed {state:?}; errors {:?}", page.errors().await);
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}

#[tokio::test(flavor = "multi_thread")]
async fn extreme_sweep_ranges_and_time_indices_leave_the_page_working() {
    let page = Page::open(1280, 900).await;
    // A sweep over the whole range of doubles froze the engine until a reload; its
    // log-spaced twin showed Infinity for 40 of 41 values.
    for hash in [
        "view=sweep&from=-1e308&to=1e308",
        "view=sweep&from=1e308&to=-1e308&n=2",
        "view=sweep&from=1e-300&to=1e300&log=1",
    ] {
        assert_eq!(open(&page, hash).await, "ready", "{hash}");
        let text = page.js("return document.body.innerText").await.as_str().unwrap().to_string();
        assert!(!text.contains("Infinity") && !text.contains("NaN"), "{hash}: {text}");
        page.click("#tab-paper").await;
        assert_eq!(settle(&page, 20).await, "ready", "{hash}: the Paper view after it");
        assert_eq!(page.js("return document.body.dataset.view").await, "paper");
    }
    // A refused sweep freed its table twice ("null pointer passed to rust", in the
    // errors checked below); the refusal is shown.
    assert_eq!(open(&page, "view=sweep&from=0&to=10&log=1").await, "error");
    let refusal = page.text("#solver-error").await;
    assert!(refusal.contains("logarithmic spacing needs both ends above 0"), "{refusal:?}");
    page.click("#tab-paper").await;
    assert_eq!(settle(&page, 20).await, "ready");
    // t = 1e20 failed the engine on every restart, a loop of crashes: now a notice.
    for t in ["1e20", "9007199254740993", "18446744073709551616"] {
        assert_eq!(open(&page, &format!("t={t}")).await, "ready", "t={t}");
        assert!(page.text("#notice-list").await.contains("is not a sample number"), "t={t}");
    }
    let errors = page.errors().await;
    assert!(errors.is_empty(), "{errors:?}");
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn a_long_sweep_gives_way_to_another_view_and_shows_its_progress_after_a_toggle() {
    let page = Page::open(1280, 900).await;
    page.client.goto(&format!("{}#steps=20000&view=sweep&n=201", page.url)).await.unwrap();
    page.wait_state_for("busy", 20).await;
    tokio::time::sleep(Duration::from_millis(1500)).await;
    // A toggle that leaves the sweep's inputs alone: the sweep goes on, its progress shows.
    page.click("#view-motor").await;
    tokio::time::sleep(Duration::from_millis(800)).await;
    assert_eq!(page.state().await, "busy");
    assert_eq!(page.js("return document.getElementById('progress').hidden").await, false, "the progress shows");
    let first = page.text("#progress-text").await;
    tokio::time::sleep(Duration::from_millis(800)).await;
    let later = page.text("#progress-text").await;
    assert_ne!(first, later, "the progress moves after the toggle");
    // Another view does not wait for the sweep.
    let start = Instant::now();
    page.click("#tab-paper").await;
    assert_eq!(settle(&page, 60).await, "ready");
    assert!(start.elapsed() < Duration::from_secs(5), "the Paper view waited {:?}", start.elapsed());
    // Back in the sweep view it goes on and finishes.
    page.click("#tab-sweep").await;
    assert_eq!(settle(&page, 120).await, "ready");
    assert!(page.text("#sweep-status").await.starts_with("201 values"), "{}", page.text("#sweep-status").await);
    let errors = page.errors().await;
    assert!(errors.is_empty(), "{errors:?}");
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn a_preset_equal_to_the_defaults_stays_chosen_and_playing_spares_the_history() {
    let page = Page::open(1280, 900).await;
    assert_eq!(open(&page, "").await, "ready");
    page.choose("#preset", "fig5a").await;
    assert_eq!(settle(&page, 20).await, "ready");
    assert_eq!(page.js("return document.getElementById('preset').value").await, "fig5a");
    // Playing wrote the URL about 30 times a second, until the browser dropped hash changes.
    page.js("window.replaced = 0; const r = history.replaceState.bind(history); history.replaceState = (...a) => { window.replaced += 1; r(...a); }; return 0").await;
    page.click("#play").await;
    tokio::time::sleep(Duration::from_secs(3)).await;
    page.click("#play").await;
    let replaced = page.js("return window.replaced").await.as_u64().unwrap();
    assert!((1..=6).contains(&replaced), "{replaced} history updates in 3 s of playing");
    assert!(page.href().await.contains("t="), "the time is in the link after the pause");
    page.close().await;
}
