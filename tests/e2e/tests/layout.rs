//! Layout and accessibility, in headless Chromium.
//! - At a projector's 1280x720 and a phone's 390x844 nothing scrolls sideways, no shown
//!   text is below 14 px, and on the phone the controls wrap under the plots; it saves
//!   `target/screenshots/projector-1280x720.png` and `phone-390x844.png`.
//! - On a phone the watched chart stays on screen above a control that moves.
//! - No two drawn labels overlap, none leaves its canvas, and no legend covers a curve,
//!   in every view with and without the replay's chart, at widths 360 to 1920 px.
//! - The About panel shows the equations, every choice and fix, a row per parameter of
//!   the table; keyboard focus is outlined.
//! - axe-core and the W3C Nu checker find nothing in the live DOM of any view at
//!   1280 px, with every chart's table, the About panel, "More" and the keys dialog
//!   open; axe-core finds nothing at a phone's 390 px either (the notice, the About
//!   panel and "More" open).

use flexarm_e2e::{chart_texts, key, rect, repo_root, text_problems, Page};
use serde_json::Value;

/// The smallest computed font size of any element that shows text, in px.
const SMALLEST_TEXT: &str = "let min = 1e9, what = '';
    for (const el of document.querySelectorAll('body *')) {
        const own = Array.from(el.childNodes).some(n => n.nodeType === 3 && n.textContent.trim());
        if (!own || el.offsetParent === null) continue;
        const size = parseFloat(getComputedStyle(el).fontSize);
        if (size < min) { min = size; what = el.tagName + ' ' + el.textContent.trim().slice(0, 30); }
    }
    return [min, what];";

#[tokio::test(flavor = "multi_thread")]
async fn the_page_fits_a_projector_and_a_phone() {
    for (width, height, name) in [(1280, 720, "projector-1280x720.png"), (390, 844, "phone-390x844.png")] {
        let page = Page::load(width, height).await;
        page.click("#about summary").await;
        let overflow = page.js("return [document.documentElement.scrollWidth, window.innerWidth]").await;
        let (scroll, inner) = (overflow[0].as_f64().unwrap(), overflow[1].as_f64().unwrap());
        assert!(scroll <= inner, "{width}x{height}: the page is {scroll} px wide in a {inner} px window");
        let smallest = page.js(SMALLEST_TEXT).await;
        assert!(smallest[0].as_f64().unwrap() >= 14.0, "{width}x{height}: text below 14 px: {smallest}");
        if width < 600 {
            // At phone width the controls wrap under the plots.
            let order = page
                .js("window.scrollTo(0, 0); return document.getElementById('controls').getBoundingClientRect().top > document.getElementById('plots').getBoundingClientRect().bottom")
                .await;
            assert_eq!(order, true, "the controls are not under the plots");
        }
        let shot = page.screenshot(name).await;
        assert!(std::fs::metadata(shot).unwrap().len() > 10_000);
        page.close().await;
    }
}

#[tokio::test(flavor = "multi_thread")]
async fn on_a_phone_the_watched_plot_stays_on_screen_while_a_control_moves() {
    let page = Page::load(390, 844).await;
    // The last control of the surface group, near the bottom of the page.
    page.js("document.getElementById('ctl-path-u_end').scrollIntoView({block: 'center'}); return 0").await;
    page.keys("#ctl-path-u_end", key::HOME).await;
    page.keys("#ctl-path-u_end", key::RIGHT).await; // back in reach
    page.settle(120).await;
    let on_screen = page
        .js("const r = document.getElementById('plot-0').getBoundingClientRect();
             const c = document.getElementById('ctl-path-u_end').getBoundingClientRect();
             return [r.top, r.bottom, window.innerHeight, c.top, c.bottom]")
        .await;
    let v: Vec<f64> = on_screen.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert!(v[0] >= -1.0 && v[1] <= v[2] + 1.0, "the plot {v:?} is off screen");
    assert!(v[3] >= v[1] && v[4] <= v[2], "the control {v:?} is under the plot and on screen");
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
        assert_eq!(page.open_hash(&format!("view={view}&dwell=1&n=21&{replay}")).await, "ready");
        let charts = if replay == "replay=none" { 4 } else { 5 };
        assert_eq!(page.js("return window.flexarm.layout().then(l => l.length)").await, charts, "{view} {replay}");
        for width in [360u32, 390, 480, 768, 1024, 1280, 1600, 1920] {
            page.resize_and_draw(width, 900).await;
            let layouts = page.js("return window.flexarm.layout()").await;
            for (i, l) in layouts.as_array().unwrap().iter().enumerate() {
                let texts = chart_texts(l).len();
                assert!(texts > 2, "{view} {replay} {width}px canvas {i}: {texts} texts");
                let problems = text_problems(l);
                assert!(problems.is_empty(), "{view} {replay} {width}px canvas {i}: {problems:#?}");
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
        page.resize(1280, 900).await;
    }
}

#[tokio::test(flavor = "multi_thread")]
async fn the_about_panel_shows_the_model_its_defaults_and_every_decision() {
    let page = Page::load(1280, 1000).await;
    page.click("#about summary").await;
    let about = page.text("#about").await;
    for part in ["The equations in short", "Choice:", "Fix:", "Duhamel", "sign slip", "one pass"] {
        assert!(about.to_lowercase().contains(&part.to_lowercase()), "{part} missing");
    }
    let rows = page.js("return document.querySelectorAll('#about-defaults tbody tr').length").await;
    assert_eq!(rows, flexarm::model::spec::PARAMS.len(), "one row per parameter of the table");
    assert!(about.contains("surface.alpha_start") && about.contains("path.preload_depth"));
    // Keyboard focus is visible: a style sheet outlines :focus-visible.
    let rule = page
        .js("return Array.from(document.styleSheets).flatMap(s => Array.from(s.cssRules)).some(r => r.selectorText === ':focus-visible' && r.style.outlineStyle === 'solid')")
        .await;
    assert_eq!(rule, true);
}

/// Opens every panel as a person does, by real clicks: the About panel and "More
/// settings" (their summaries) and each shown chart's Table switch; waits until the
/// tables and the diagram show.
async fn open_panels(page: &Page) {
    for details in ["about", "more"] {
        if page.js(&format!("return document.getElementById('{details}').open")).await != true {
            page.click(&format!("#{details} summary")).await;
        }
    }
    let shown = page.js("return [...document.querySelectorAll('#plots figure.plot')].map(f => !f.hidden)").await;
    for (i, on) in shown.as_array().unwrap().iter().enumerate() {
        if on == true {
            page.click(&format!("#plot-{i}-table-switch")).await;
        }
    }
    page.until(20, "return [...document.querySelectorAll('#plots figure.plot')].every(f => f.hidden || !f.querySelector('.chart-table').hidden) && document.querySelector('#about-diagram-art svg') !== null").await;
}

#[tokio::test(flavor = "multi_thread")]
async fn axe_and_the_nu_checker_find_nothing_in_any_view_with_every_panel_and_the_dialog_open() {
    let root = flexarm_e2e::repo_root();
    let axe = std::fs::read_to_string(root.join("node_modules/axe-core/axe.min.js"))
        .expect("axe-core (cargo xtask installs it)");
    let jar = root.join("node_modules/vnu-jar/build/dist/vnu.jar");
    assert!(jar.exists(), "{} (npm ci installs vnu-jar)", jar.display());
    let out = root.join("target/vnu-live");
    std::fs::create_dir_all(&out).unwrap();
    let page = Page::load(1280, 900).await;
    let run_axe = "return axe.run(document, { resultTypes: ['violations'] }).then(r => r.violations.map(v => ({ id: v.id, impact: v.impact, nodes: v.nodes.map(n => n.target.join(' ')) })))";
    let save = |name: String, html: &Value| {
        let path = out.join(format!("{name}.html"));
        std::fs::write(&path, format!("<!DOCTYPE html>\n{}", html.as_str().unwrap())).unwrap();
        path
    };
    let mut files = Vec::new();
    for view in ["paper", "flexible", "compare", "sweep"] {
        assert_eq!(page.open_hash(&format!("view={view}&replay=flexible&n=5")).await, "ready");
        page.described().await;
        files.push(save(format!("{view}-ready"), &page.js("return document.documentElement.outerHTML").await));
        open_panels(&page).await;
        page.js(&format!("{axe}\nreturn 0")).await;
        assert_eq!(page.js(run_axe).await, serde_json::json!([]), "{view} with its tables and the About panel open");
        page.click("#keys-open").await;
        assert_eq!(page.js("return document.getElementById('keys').open").await, true, "Keys opens its dialog");
        assert_eq!(page.js(run_axe).await, serde_json::json!([]), "{view} with the keys dialog open");
        files.push(save(format!("{view}-panels"), &page.js("return document.documentElement.outerHTML").await));
        page.click("#keys-close").await;
        assert_eq!(page.js("return document.getElementById('keys').open").await, false, "Close closes it");
    }
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
    let mut args =
        vec!["-jar".to_string(), jar.display().to_string(), "--format".into(), "json".into(), "--stdout".into()];
    args.extend(files.iter().map(|f| f.display().to_string()));
    let output = std::process::Command::new("java").args(&args).output().expect("java (Debian's default-jre-headless)");
    let report: Value = serde_json::from_slice(&output.stdout)
        .unwrap_or_else(|e| panic!("vnu's report: {e}; {}", String::from_utf8_lossy(&output.stderr)));
    let errors: Vec<String> = report["messages"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|m| m["type"] == "error" || m["subType"] == "fatal")
        .map(|m| {
            format!("{}:{}: {}", m["url"].as_str().unwrap_or(""), m["lastLine"], m["message"].as_str().unwrap_or(""))
        })
        .collect();
    assert_eq!(errors, Vec::<String>::new(), "the Nu checker on the live DOM of each view");
}

#[tokio::test(flavor = "multi_thread")]
async fn axe_finds_no_accessibility_issue_in_any_view_on_a_phone() {
    let axe = repo_root().join("node_modules/axe-core/axe.min.js");
    let source =
        std::fs::read_to_string(&axe).unwrap_or_else(|e| panic!("{}: {e} (cargo xtask installs it)", axe.display()));
    for (width, height) in [(390, 844)] {
        let page = Page::open(width, height).await;
        for view in ["paper", "flexible", "compare", "sweep"] {
            page.goto(&format!("{}#view={view}&n=5&bogus=1&replay=flexible", page.url)).await;
            page.settle(60).await;
            // Opened by their summaries, as on a phone a person opens them: scrolled to
            // from above (the plots stick at the top and would cover them there).
            // A new hash keeps the document, and the panels open from the view before.
            for id in ["more", "about"] {
                let open = format!("return document.getElementById('{id}').open");
                if page.js(&open).await != true {
                    page.click_at(&format!("#{id} > summary"), 12.0, 8.0).await;
                }
                assert_eq!(page.js(&open).await, true, "{view}: {id}");
            }
            // axe comes in through WebDriver, not through the page's CSP.
            page.js(&format!("{source}\nreturn 0")).await;
            let violations = page
                .js("return axe.run(document, { resultTypes: ['violations'] }).then(r => r.violations.map(v => ({ id: v.id, impact: v.impact, nodes: v.nodes.map(n => n.target.join(' ')) })))")
                .await;
            assert_eq!(violations, serde_json::json!([]), "{view} at {width} px");
        }
        page.close().await;
    }
}
