//! The classroom's sizes, in headless Chromium: a lecture hall's projector (1024 x 768,
//! 1280 x 720) in the default and projector themes, a course page's 800 x 500 frame,
//! and a phone (390 x 844).
//! - Every chart shown is at least 300 x 180 CSS pixels, no two texts of a chart
//!   overlap and each stays inside it, and each axis keeps three labelled ticks, in
//!   every view and at every width from 360 to 1920 px.
//! - Embedded, the question, the prompts and the first chart are on the first screen,
//!   the page is the one scroll area and nothing is cut off.
//! - On a phone the toolbar folds into its Menu button, and with an experiment open the
//!   controls it names and the figures it asks for sit with its prompts under the
//!   plots, so that a move and its reading fit on one screen.

use flexarm::lesson::EXPERIMENTS;
use flexarm_e2e::{key, Page};
use flexarm_server::StaticServer;
use serde_json::{json, Value};

fn rect(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

/// Whether two boxes [left, top, right, bottom] overlap by more than a pixel.
fn overlap(a: &[f64], b: &[f64]) -> bool {
    a[0] < b[2] - 1.0 && b[0] < a[2] - 1.0 && a[1] < b[3] - 1.0 && b[1] < a[3] - 1.0
}

/// Whether a text is a tick label (a number, maybe signed, maybe with an exponent).
fn is_number(text: &str) -> bool {
    let t = text.trim().replace('\u{2212}', "-");
    !t.is_empty() && t.parse::<f64>().is_ok()
}

/// The problems of the charts as drawn now: a chart under 300 x 180 CSS px, two texts
/// that overlap, a text out of its canvas, an axis with fewer than three labelled ticks.
async fn chart_problems(page: &Page, at: &str, min_size: bool) -> Vec<String> {
    let mut problems = Vec::new();
    let boxes = page
        .js("return [...document.querySelectorAll('#plots canvas')].filter(c => c.getClientRects().length > 0).map(c => { const r = c.getBoundingClientRect(); return [r.width, r.height]; })")
        .await;
    for (i, b) in boxes.as_array().unwrap().iter().enumerate() {
        let (w, h) = (b[0].as_f64().unwrap(), b[1].as_f64().unwrap());
        if min_size && (w < 299.5 || h < 179.5) {
            problems.push(format!("{at}: chart {i} is {w:.0} x {h:.0} CSS px"));
        }
    }
    let layouts = page.js("return window.flexarm.layout()").await;
    for (i, l) in layouts.as_array().unwrap().iter().enumerate() {
        let (w, h) = (l["width"].as_f64().unwrap(), l["height"].as_f64().unwrap());
        let texts: Vec<(Vec<f64>, String)> = l["texts"]
            .as_array()
            .unwrap()
            .iter()
            .map(|t| (rect(&t["rect"]), t["text"].as_str().unwrap().to_string()))
            .collect();
        for (k, (a, ta)) in texts.iter().enumerate() {
            if a[0] < -1.0 || a[1] < -1.0 || a[2] > w + 1.0 || a[3] > h + 1.0 {
                problems.push(format!("{at}: chart {i}: `{ta}` {a:?} leaves the {w}x{h} canvas"));
            }
            for (b, tb) in &texts[k + 1..] {
                if overlap(a, b) {
                    problems.push(format!("{at}: chart {i}: `{ta}` {a:?} overlaps `{tb}` {b:?}"));
                }
            }
        }
        // The tick labels of each plotting area: numbers left of it (y) and under it (x).
        for p in l["plots"].as_array().unwrap() {
            let (left, top, right, bottom) = (
                p["left"].as_f64().unwrap(),
                p["top"].as_f64().unwrap(),
                p["right"].as_f64().unwrap(),
                p["bottom"].as_f64().unwrap(),
            );
            let numbers = texts.iter().filter(|(_, t)| is_number(t));
            let ys = numbers
                .clone()
                .filter(|(r, _)| r[2] <= left + 2.0 && r[3] >= top - 2.0 && r[1] <= bottom + 2.0)
                .count();
            let xs =
                numbers.filter(|(r, _)| r[1] >= bottom - 2.0 && r[0] >= left - 40.0 && r[2] <= right + 40.0).count();
            if ys < 3 || xs < 3 {
                problems.push(format!("{at}: chart {i}: {xs} labelled x ticks and {ys} labelled y ticks"));
            }
        }
    }
    problems
}

#[tokio::test(flavor = "multi_thread")]
async fn at_a_projectors_sizes_every_chart_is_large_enough_and_its_texts_clear() {
    let page = Page::open(1024, 768).await;
    let mut problems = Vec::new();
    for (width, height) in [(1024, 768), (1280, 720)] {
        for theme in ["", "&theme=projector"] {
            for view in ["paper", "flexible&dwell=1", "compare", "sweep&n=5"] {
                page.resize(width, height).await;
                assert_eq!(page.open_hash(&format!("view={view}{theme}")).await, "ready");
                page.resize_and_draw(width, height).await;
                problems.extend(chart_problems(&page, &format!("{width}x{height} {view}{theme}"), true).await);
            }
        }
    }
    assert!(problems.is_empty(), "{problems:#?}");
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn every_axis_keeps_three_labelled_ticks_at_every_width() {
    let page = Page::open(1280, 900).await;
    let mut problems = Vec::new();
    for view in ["paper", "flexible&dwell=1", "compare", "sweep&n=5"] {
        assert_eq!(page.open_hash(&format!("view={view}&replay=flexible")).await, "ready");
        for width in [360u32, 390, 480, 768, 1024, 1280, 1600, 1920] {
            page.resize_and_draw(width, 900).await;
            problems.extend(chart_problems(&page, &format!("{width}px {view}"), false).await);
        }
    }
    assert!(problems.is_empty(), "{problems:#?}");
    page.close().await;
}

/// A course page of its own origin holding the page in an 800 x 500 iframe, as Moodle
/// or Canvas would; the page's frame is entered.
async fn in_a_course_page(page: &Page, hash: &str) -> (StaticServer, std::path::PathBuf) {
    let holder = std::env::temp_dir().join(format!("flexarm-embed-{}-{}", std::process::id(), hash.len()));
    std::fs::create_dir_all(&holder).unwrap();
    let origin = page.url.trim_end_matches('/').to_string();
    let src = format!("{}#{hash}", page.url);
    std::fs::write(
        holder.join("index.html"),
        format!(
            "<!doctype html><html lang=\"en\"><head><meta charset=\"utf-8\">\
             <meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; frame-src {origin}\">\
             <title>A course page</title></head><body style=\"margin:0\"><h1>Week 3</h1>\
             <iframe src=\"{src}\" width=\"800\" height=\"500\" title=\"flexarm\"></iframe></body></html>"
        ),
    )
    .unwrap();
    let course = StaticServer::start(&holder, 0).unwrap();
    page.client.goto(&course.url()).await.unwrap();
    page.client.enter_frame(0).await.unwrap();
    page.wait_state("ready").await;
    (course, holder)
}

#[tokio::test(flavor = "multi_thread")]
async fn embedded_the_question_prompts_and_first_chart_are_on_the_first_screen_and_the_page_alone_scrolls() {
    let page = Page::open(1000, 800).await;
    for e in EXPERIMENTS.iter() {
        let (course, holder) = in_a_course_page(&page, &format!("{}&embed=1", e.link())).await;
        let fit = page
            .js("const inside = (el) => { const r = el.getBoundingClientRect(); return r.width > 0 && r.left >= -0.5 && r.top >= -0.5 && r.right <= innerWidth + 0.5 && r.bottom <= innerHeight + 0.5; };
                 const shown = (el) => el.getClientRects().length > 0;
                 const first = [...document.querySelectorAll('#plots canvas')].find(shown);
                 const scrolls = [...document.querySelectorAll('body *')].filter(el => {
                   const s = getComputedStyle(el);
                   return (['auto', 'scroll'].includes(s.overflowY) && el.scrollHeight > el.clientHeight + 1)
                     || (['auto', 'scroll'].includes(s.overflowX) && el.scrollWidth > el.clientWidth + 1);
                 }).map(el => el.id || el.className || el.tagName);
                 return { size: [innerWidth, innerHeight], wide: document.documentElement.scrollWidth,
                   question: inside(document.querySelector('#experiment-panel .question')),
                   prompts: [...document.querySelectorAll('#experiment-panel .prompts dd')].map(inside),
                   chart: inside(first), scrolls,
                   cut: [...document.querySelectorAll('body *')].filter(shown).filter(el => el.getBoundingClientRect().right > innerWidth + 0.5).map(el => el.id || el.tagName) }")
            .await;
        assert_eq!(fit["size"], json!([800, 500]), "{}: {fit}", e.id);
        assert_eq!(fit["wide"], 800, "{}: nothing wider than the frame: {fit}", e.id);
        assert_eq!(fit["question"], true, "{}: the question on the first screen: {fit}", e.id);
        assert_eq!(fit["prompts"], json!([true, true, true]), "{}: the prompts on the first screen: {fit}", e.id);
        assert_eq!(fit["chart"], true, "{}: the first chart on the first screen: {fit}", e.id);
        assert_eq!(fit["scrolls"], json!([]), "{}: the page is the one scroll area: {fit}", e.id);
        assert_eq!(fit["cut"], json!([]), "{}: nothing cut off at the right: {fit}", e.id);
        page.client.enter_parent_frame().await.unwrap();
        drop(course);
        let _ = std::fs::remove_dir_all(&holder);
    }
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn on_a_phone_the_toolbar_folds_and_a_move_and_its_reading_fit_on_one_screen() {
    let page = Page::open(390, 844).await;
    // The toolbar folds into its Menu button, which opens and closes it.
    assert_eq!(page.open_hash("").await, "ready");
    let items = "return document.getElementById('toolbar-items').getClientRects().length > 0";
    assert_eq!(page.js(items).await, false, "the toolbar is folded");
    page.click("#toolbar-toggle").await;
    assert_eq!(page.js(items).await, true, "Menu opens it");
    assert_eq!(page.js("return document.getElementById('toolbar-toggle').getAttribute('aria-expanded')").await, "true");
    page.keys("#toolbar-toggle", key::ENTER).await;
    assert_eq!(page.js(items).await, false, "and closes it");
    for e in EXPERIMENTS.iter() {
        assert_eq!(page.open_hash(&e.link()).await, "ready", "{}", e.id);
        // The experiment's own box (the controls it names, the figures it asks for),
        // scrolled to as a student would, under the sticky plots.
        page.js("document.getElementById('experiment-tools').scrollIntoView({ block: 'end' }); return 0").await;
        let fit = page
            .js("const watch = document.getElementById('watch').getBoundingClientRect();
                 const inside = (el) => { const r = el.getBoundingClientRect(); return r.height > 0 && r.top >= watch.bottom - 0.5 && r.bottom <= innerHeight + 0.5; };
                 const controls = [...document.querySelectorAll('#experiment-tools .control')];
                 const readings = [...document.querySelectorAll('#experiment-readings dd')];
                 return { controls: controls.map(c => [c.querySelector('input, select').id, inside(c)]),
                   readings: readings.map(d => [d.previousElementSibling.textContent, inside(d)]),
                   plot: watch.top >= -0.5 && watch.bottom <= innerHeight }")
            .await;
        let controls = fit["controls"].as_array().unwrap();
        assert_eq!(controls.len(), e.controls.len(), "{}: the controls it names: {fit}", e.id);
        assert!(controls.iter().all(|c| c[1] == true), "{}: a control it names is off screen: {fit}", e.id);
        let readings = fit["readings"].as_array().unwrap();
        assert_eq!(readings.len(), e.asks.len(), "{}: the figures it asks for: {fit}", e.id);
        assert!(readings.iter().all(|r| r[1] == true), "{}: a figure it asks for is off screen: {fit}", e.id);
        assert_eq!(fit["plot"], true, "{}: the plots stay on screen: {fit}", e.id);
    }
    page.close().await;
}
