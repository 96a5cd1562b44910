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
use flexarm_e2e::{chart_texts, key, text_problems, Page};
use flexarm_server::StaticServer;
use serde_json::json;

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
        problems.extend(text_problems(l).into_iter().map(|p| format!("{at}: chart {i}: {p}")));
        let texts = chart_texts(l);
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
            .js("const W = document.documentElement.clientWidth;
                 const inside = (el) => { const r = el.getBoundingClientRect(); return r.width > 0 && r.left >= -0.5 && r.top >= -0.5 && r.right <= W + 0.5 && r.bottom <= innerHeight + 0.5; };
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
                   cut: [...document.querySelectorAll('body *')].filter(shown).filter(el => el.getBoundingClientRect().right > W + 0.5).map(el => el.id || el.tagName) }")
            .await;
        assert_eq!(fit["size"], json!([800, 500]), "{}: {fit}", e.id);
        assert!(fit["wide"].as_f64().unwrap() <= 800.0, "{}: nothing wider than the frame: {fit}", e.id);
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
        // A figure a row in a single run's view; a variant a row in the compare view.
        if e.view == "compare" {
            assert!(!readings.is_empty(), "{}: the figures it asks for: {fit}", e.id);
        } else {
            assert_eq!(readings.len(), e.asks.len(), "{}: the figures it asks for: {fit}", e.id);
        }
        assert!(readings.iter().all(|r| r[1] == true), "{}: a figure it asks for is off screen: {fit}", e.id);
        assert_eq!(fit["plot"], true, "{}: the plots stay on screen: {fit}", e.id);
    }
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn at_a_projectors_size_an_experiment_leaves_the_first_chart_on_the_first_screen() {
    let page = Page::open(1024, 768).await;
    for theme in ["", "&theme=projector"] {
        for e in EXPERIMENTS.iter() {
            assert_eq!(page.open_hash(&format!("{}{theme}", e.link())).await, "ready", "{}", e.id);
            let fit = page
                .js("const r = (el) => el.getBoundingClientRect();
                     const chart = [...document.querySelectorAll('#plots canvas')].find(c => c.getClientRects().length > 0);
                     return [r(chart).top < innerHeight - 100, r(document.querySelector('#experiment-panel .question')).bottom <= innerHeight]")
                .await;
            assert_eq!(
                fit,
                json!([true, true]),
                "{}{theme}: the first chart's top and the question on the first screen",
                e.id
            );
        }
    }
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn the_figures_keep_three_significant_digits_in_their_units_in_the_figures_the_panel_and_the_table() {
    use flexarm::plot::describe::text::sig3;
    let page = Page::open(1280, 1000).await;
    // T = 5 s and a 1 s hold: a few micrometres of residual vibration, not "0.00 mm".
    let stop = EXPERIMENTS.iter().find(|e| e.id == "stop-vibration").unwrap();
    let r = flexarm::simulate(&stop.params().unwrap()).unwrap();
    let micrometres = format!("{} µm", sig3(1e6 * r.diagnostics.residual_vibration.unwrap()));
    assert_eq!(page.open_hash(&stop.link()).await, "ready");
    let figures = page.text("#figures").await;
    assert!(figures.contains(&format!("Residual vibration\n{micrometres} = ")), "{micrometres} in {figures}");
    let readings = page.text("#experiment-readings").await;
    assert!(readings.contains(&micrometres), "the panel's reading {micrometres}: {readings}");
    let modes = r.diagnostics.mode_change.unwrap();
    assert!(figures.contains(&format!("{} % change", sig3(100.0 * modes))), "{figures}");
    // The compare table: the residual vibration in mm with three digits, as the figures.
    let joint = EXPERIMENTS.iter().find(|e| e.id == "joint-profile").unwrap();
    assert_eq!(page.open_hash(&joint.link()).await, "ready");
    let head = page.text("#compare-table thead").await;
    assert!(head.contains("residual vibration (mm)") && head.contains("max |w| / l2 (%)"), "{head}");
    let column = page.js("return [...document.querySelectorAll('#compare-table thead th')].findIndex(th => th.textContent.startsWith('residual vibration'))").await.as_u64().unwrap() as usize;
    let cells = page.js(&format!("return [...document.querySelectorAll('#compare-table tbody tr')].map(tr => [tr.dataset.option, tr.children[{column}].textContent])")).await;
    for cell in cells.as_array().unwrap() {
        let (option, shown) = (cell[0].as_str().unwrap(), cell[1].as_str().unwrap());
        let mut p = joint.params().unwrap();
        use flexarm::model::Choice;
        let name = flexarm::model::JointProfile::NAMES.iter().find(|n| **n == option).expect("a joint profile");
        flexarm::lesson::apply(&mut p, &[("joint_profile", name)]).unwrap();
        let rv = flexarm::simulate(&p).unwrap().diagnostics.residual_vibration.unwrap();
        assert_eq!(shown, sig3(1e3 * rv), "{option}: the table's residual vibration");
    }
    page.close().await;
}
