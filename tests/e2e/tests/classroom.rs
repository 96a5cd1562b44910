//! Classroom and static hosting: share links, presets, exports, the dist/ site under a
//! sub-path, the offline single file from disk, and the layout at projector and phone
//! sizes.

use base64::Engine;
use flexarm_e2e::{key, repo_root, Page};
use serde_json::Value;

#[tokio::test(flavor = "multi_thread")]
async fn a_share_link_restores_exactly_that_state_and_stays_short() {
    let page = Page::load(1280, 1000).await;
    assert!(!page.href().await.contains('#'), "the defaults need no hash");
    page.keys("#ctl-ks", key::END).await;
    page.wait_state("ready").await;
    assert!(page.href().await.ends_with("#ks=100"), "{}", page.href().await);
    page.choose("#ctl-surface-profile", "gaussian").await;
    page.keys("#ctl-surface-alpha_end", key::HOME).await;
    page.click("#view-motor").await;
    page.keys("#time", key::END).await;
    page.wait_state("ready").await;
    let link = page.href().await;
    let hash = link.split_once('#').unwrap().1.to_string();
    for part in ["ks=100", "surface.profile=gaussian", "surface.alpha_end=0", "motor=1", "t=2000"] {
        assert!(hash.split('&').any(|p| p == part), "{part} missing from {hash}");
    }
    assert_eq!(hash.split('&').count(), 5, "only what differs from the defaults: {hash}");
    page.click("#copy-link").await;
    assert!(page.text("#link-output").await.contains(&link));
    let prints = page.canvas_prints().await;
    let figures = page.text("#figures").await;
    page.close().await;

    let other = Page::open(1280, 1000).await;
    other.goto(&format!("{}#{hash}", other.url)).await;
    assert_eq!(other.canvas_prints().await, prints, "the link did not restore the same plots");
    assert_eq!(other.text("#figures").await, figures);
    assert_eq!(other.text("#ctl-ks-value").await, "100.0 N/m");
    assert_eq!(other.js("return document.getElementById('view-motor').checked").await, true);
    assert_eq!(other.text("#time-value").await, "5.00 s");
    assert_eq!(other.js("return document.getElementById('notice').hidden").await, true);
    assert_eq!(other.errors().await, Vec::<String>::new());
    other.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn a_link_with_bad_entries_still_opens_and_lists_them() {
    let page = Page::open(1280, 1000).await;
    let url = format!(
        "{}#bogus=1&ks=2e6&surface.profile=wobbly&modes=abc&m3_start=0.3&l1=0.55&surface.pivot=0.9,0.25&steps=x",
        page.url
    );
    page.goto(&url).await;
    let notice = page.text("#notice").await;
    for part in [
        "bogus: not a setting of this page",
        "ks: 2e6 is outside 0 to 1000000 N/m, set to 1000000",
        "`wobbly` is not one of",
        "modes: `abc` is not a number",
        "steps: `x` is not a number",
    ] {
        assert!(notice.contains(part), "{part} missing from the notice: {notice}");
    }
    assert_eq!(page.text("#ctl-ks-value").await, "1000000.0 N/m");
    assert_eq!(page.text("#ctl-m3_start-value").await, "0.30 kg", "the good entries are used");
    // The cleaned state replaces the link.
    let href = page.href().await;
    assert!(!href.contains("bogus") && href.contains("ks=1000000") && href.contains("m3_start=0.3"), "{href}");
    // Parameters of the "More" group are set by a link too, and kept in it (the old
    // form of the pivot is read and written as its one changed element).
    assert!(href.contains("l1=0.55") && href.contains("surface.pivot[1]=0.25"), "{href}");
    let json: Value =
        serde_json::from_str(page.js("return window.flexarm.export('json')").await.as_str().unwrap()).unwrap();
    assert_eq!(json["params"]["l1"], 0.55);
    assert_eq!(json["params"]["surface"]["pivot"], serde_json::json!([0.9, 0.25]));
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn presets_set_the_papers_cases_and_the_url() {
    let page = Page::load(1280, 1000).await;
    let options =
        page.js("return Array.from(document.querySelectorAll('#preset option')).map(o => o.textContent)").await;
    let options: Vec<&str> = options.as_array().unwrap().iter().map(|o| o.as_str().unwrap()).collect();
    for name in [
        "defaults",
        "Fig. 4 Sinusoidal profile joint motion on stationary surface",
        "Fig. 7a Sine-Polynomial",
        "Fig. 9b Gauss.-Gauss.",
    ] {
        assert!(options.contains(&name), "{name} missing from {options:?}");
    }
    assert_eq!(options.len(), 17, "custom, defaults and 15 cases");
    page.choose("#preset", "fig7a").await;
    page.wait_state("ready").await;
    assert_eq!(page.js("return document.getElementById('ctl-joint_profile').value").await, "polynomial");
    assert_eq!(page.js("return document.getElementById('ctl-surface-profile').value").await, "sine");
    assert!(page.href().await.ends_with("#joint_profile=polynomial"), "{}", page.href().await);
    page.choose("#preset", "fig8").await;
    page.wait_state("ready").await;
    let href = page.href().await;
    assert!(href.contains("joint_profile=gaussian") && href.contains("surface.profile=stationary"), "{href}");
    // Opening that link shows the case in the menu.
    page.goto(&format!("{}#joint_profile=gaussian&surface.profile=gaussian", page.url)).await;
    assert_eq!(page.js("return document.getElementById('preset').value").await, "fig9b");
    page.choose("#preset", "defaults").await;
    page.wait_state("ready").await;
    assert!(!page.href().await.contains('#'));
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn exports_give_the_command_lines_numbers_and_each_plot_as_png() {
    let page = Page::open(1280, 1000).await;
    page.goto(&format!("{}#ks=25&surface.profile=parabolic&planning=task&modes=5", page.url)).await;
    let json = page.js("return window.flexarm.export('json')").await;
    let exported: Value = serde_json::from_str(json.as_str().unwrap()).unwrap();
    let params = flexarm::Params::from_value(exported["params"].clone()).unwrap();
    assert_eq!((params.ks, params.modes), (25.0, 5));
    let native = flexarm::simulate(&params).unwrap();
    // The page's solver is the same code compiled to wasm, with the same libm: the same bits.
    assert_eq!(json.as_str().unwrap(), serde_json::to_string(&native).unwrap());
    let csv = page.js("return window.flexarm.export('csv')").await;
    assert_eq!(csv.as_str().unwrap(), native.to_csv());
    assert!(csv.as_str().unwrap().contains("# peak_penetration = "));
    for plot in ["torque", "force", "beam", "scene"] {
        let url = page.js(&format!("return window.flexarm.export('{plot}')")).await;
        let data = url.as_str().unwrap().strip_prefix("data:image/png;base64,").expect("a PNG data URL");
        let png = base64::engine::general_purpose::STANDARD.decode(data).unwrap();
        assert_eq!(&png[1..4], b"PNG", "{plot}");
        assert!(png.len() > 5000, "{plot}: {} bytes", png.len());
    }
    // The buttons download files, offline, from blob URLs.
    page.js("window.downloads = [];
         HTMLAnchorElement.prototype.click = function () { window.downloads.push([this.download, this.href]); };
         return 0")
        .await;
    for id in ["#export-csv", "#export-json", "#export-png"] {
        page.click(id).await;
    }
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(10);
    while page.js("return window.downloads.length").await.as_u64().unwrap() < 6 && std::time::Instant::now() < deadline
    {
        tokio::time::sleep(std::time::Duration::from_millis(100)).await;
    }
    let downloads = page.js("return window.downloads").await;
    let names: Vec<&str> = downloads.as_array().unwrap().iter().map(|d| d[0].as_str().unwrap()).collect();
    for name in [
        "flexarm.csv",
        "flexarm.json",
        "flexarm-paper-torque.png",
        "flexarm-paper-force.png",
        "flexarm-paper-beam.png",
        "flexarm-paper-scene.png",
    ] {
        assert!(names.contains(&name), "{name} not downloaded: {names:?}");
    }
    assert!(downloads.as_array().unwrap().iter().all(|d| d[1].as_str().unwrap().starts_with("blob:")));
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn the_dist_site_works_under_a_sub_path() {
    let dist = repo_root().join("dist");
    assert!(dist.join("index.html").exists(), "dist/ is not built: run `cargo xtask dist` (cargo xtask test does)");
    let page = Page::open_serving(&dist, "/flexarm/", 1280, 1000).await;
    assert!(page.url.ends_with("/flexarm/"));
    page.goto(&page.url.clone()).await;
    let resources = page.js("return window.flexarm.resources().then(r => r.map(e => new URL(e).pathname))").await;
    let paths: Vec<&str> = resources.as_array().unwrap().iter().map(|r| r.as_str().unwrap()).collect();
    assert!(paths.contains(&"/flexarm/www/pkg/flexarm_bg.wasm"), "{paths:?}");
    assert!(paths.iter().all(|p| p.starts_with("/flexarm/")), "{paths:?}");
    for print in page.canvas_prints().await {
        assert!(print.split(':').nth(1).unwrap().parse::<usize>().unwrap() > 2000, "{print}");
    }
    assert_eq!(page.js("return window.flexarm.mode").await, "worker");
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn the_offline_file_draws_its_plots_from_disk() {
    let file = repo_root().join("dist/flexarm-offline.html");
    assert!(file.exists(), "run `cargo xtask dist` (cargo xtask test does)");
    let html = std::fs::read_to_string(&file).unwrap();
    assert!(!html.contains("type=\"module\"") && !html.contains(" src=\"") && !html.contains("href=\"www/"));
    assert!(html.contains("'wasm-unsafe-eval'") && !html.contains("unsafe-inline"));
    let page = Page::open(1280, 1000).await;
    page.goto(&format!("file://{}", file.display())).await;
    for print in page.canvas_prints().await {
        assert!(print.split(':').nth(1).unwrap().parse::<usize>().unwrap() > 2000, "{print}");
    }
    assert_eq!(page.js("return window.flexarm.mode").await, "worker", "the offline file runs its worker from a blob");
    page.keys("#ctl-ks", key::END).await;
    page.wait_state("ready").await;
    assert!(page.text("#figures").await.contains("Peak normal force"));
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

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
        page.js("document.getElementById('about').open = true; return 0").await;
        let overflow = page.js("return [document.documentElement.scrollWidth, window.innerWidth]").await;
        let (scroll, inner) = (overflow[0].as_f64().unwrap(), overflow[1].as_f64().unwrap());
        assert!(scroll <= inner, "{width}x{height}: the page is {scroll} px wide in a {inner} px window");
        let smallest = page.js(SMALLEST_TEXT).await;
        assert!(smallest[0].as_f64().unwrap() >= 14.0, "{width}x{height}: text below 14 px: {smallest}");
        if width < 600 {
            // At phone width the controls wrap under the plots.
            let order = page
                .js("return document.getElementById('controls').getBoundingClientRect().top > document.getElementById('plots').getBoundingClientRect().bottom")
                .await;
            assert_eq!(order, true, "the controls are not under the plots");
        }
        let shot = page.screenshot(name).await;
        assert!(std::fs::metadata(shot).unwrap().len() > 10_000);
        page.close().await;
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
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn axe_finds_no_accessibility_issue_in_any_view() {
    let axe = repo_root().join("node_modules/axe-core/axe.min.js");
    let source =
        std::fs::read_to_string(&axe).unwrap_or_else(|e| panic!("{}: {e} (cargo xtask installs it)", axe.display()));
    for (width, height) in [(1280, 900), (390, 844)] {
        let page = Page::open(width, height).await;
        for view in ["paper", "flexible", "compare", "sweep"] {
            page.goto(&format!("{}#view={view}&n=5&bogus=1&replay=flexible", page.url)).await;
            page.js(
                "document.getElementById('about').open = true; document.getElementById('more').open = true; return 0",
            )
            .await;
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
