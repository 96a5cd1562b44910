//! A lesson in one link: locked controls that no drag, key or edited link moves; a
//! mystery parameter in no DOM text, export or readout; the Experiments menu and the
//! worksheet printed to two A4 pages; the projector theme under axe; and the offline
//! file's Open a link field (the embedded mode is classroom.rs's).

use fantoccini::wd::PrintConfiguration;
use fantoccini::Locator;
use flexarm::lesson::{mystery_code, EXPERIMENTS};
use flexarm_e2e::{key, repo_root, Page};
use serde_json::Value;

/// Edits the address as a person would, and waits for the plots.
async fn edit_link(page: &Page, hash: &str) {
    assert_eq!(page.edit_hash(hash.trim_start_matches('#')).await, "ready", "{hash}");
}

async fn param(page: &Page, key: &str) -> Value {
    page.js(&format!("return window.flexarm.state().params['{key}']")).await
}

#[tokio::test(flavor = "multi_thread")]
async fn a_locked_control_cannot_be_changed_by_drag_keyboard_or_an_edited_link() {
    let page = Page::open(1280, 1000).await;
    page.goto(&format!("{}#ks=20&lock=ks", page.url)).await;
    assert_eq!(page.js("return document.getElementById('ctl-ks').disabled").await, true);
    assert!(page.text("#ctl-ks-value").await.contains("20.0"), "the locked value shows");
    assert!(page.text(".control.locked .lock-note").await.contains("locked"));
    page.drag("#ctl-ks", 8, 20).await;
    // A disabled control takes no keys: WebDriver may refuse them, the value stays.
    let ks = page.client.find(Locator::Css("#ctl-ks")).await.unwrap();
    let _ = ks.send_keys(key::END).await;
    page.click_at("#ctl-ks", 10.0, 4.0).await;
    assert_eq!(page.js("return document.activeElement.id").await, "", "a locked control takes no focus");
    assert_eq!(param(&page, "ks").await, 20.0);
    // Every other path: a preset, the sweep's menu and click, Reset, edited links.
    page.choose("#preset", "fig8").await;
    page.wait_state("ready").await;
    assert_eq!(param(&page, "ks").await, 20.0, "a preset keeps the locked value");
    assert_eq!(param(&page, "joint_profile").await, "gaussian", "and sets the rest");
    let sweepable = page.js("return [...document.querySelectorAll('#sweep-key option')].map(o => o.value)").await;
    assert!(!sweepable.as_array().unwrap().iter().any(|v| v == "ks"), "ks cannot be swept: {sweepable}");
    assert_eq!(page.errors().await, Vec::<String>::new(), "the locked control's inputs raise no error");
    edit_link(&page, "#ks=80&lock=ks").await;
    assert_eq!(param(&page, "ks").await, 20.0);
    assert!(page.text("#notice").await.contains("ks is fixed by this lesson"), "{}", page.text("#notice").await);
    edit_link(&page, "#ks=80").await;
    assert_eq!(param(&page, "ks").await, 20.0, "dropping lock= does not unlock");
    assert!(page.href().await.contains("lock=ks"), "the link keeps the lock: {}", page.href().await);
    page.click("#reset").await;
    page.wait_state("ready").await;
    assert_eq!(page.text("#reset").await, "Reset to the lesson's start");
    assert_eq!(param(&page, "ks").await, 20.0);
    assert_eq!(param(&page, "joint_profile").await, "sine", "Reset returns to the lesson's state");
    page.click("#copy-link").await;
    assert!(page.text("#link-output").await.contains("lock=ks"), "a student's copied link carries the lock");
    // While a lesson restricts the page, nothing offers another setup but leaving it.
    for id in ["experiments", "customise-open"] {
        assert_eq!(page.js(&format!("return document.getElementById('{id}').hidden")).await, true, "{id}");
    }
    assert_eq!(page.js("return document.getElementById('leave-lesson').hidden").await, false);
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

/// Every place of the DOM a value could show: text, attributes (but SVG geometry),
/// form values.
const DOM_TEXTS: &str = "const geometry = new Set(['d', 'x', 'y', 'width', 'height', 'viewBox', 'transform', 'points', 'r', 'cx', 'cy', 'stroke-width', 'font-size']);
    const out = [document.title, document.body.innerText, document.body.textContent];
    for (const el of document.querySelectorAll('*')) {
        for (const a of el.attributes) if (!geometry.has(a.name)) out.push(`${el.tagName}@${a.name}=${a.value}`);
        if (typeof el.value === 'string') out.push(`${el.tagName}#${el.id}.value=${el.value}`);
    }
    return out;";

#[tokio::test(flavor = "multi_thread")]
async fn the_mystery_value_appears_in_no_dom_text_no_export_and_no_readout() {
    let page = Page::open(1280, 1000).await;
    let code = mystery_code("ks", "37.3");
    page.goto(&format!("{}#mystery={code}&exp=mystery-stiffness", page.url)).await;
    assert_eq!(param(&page, "ks").await, 37.3, "the solver gets the value");
    assert!(!page.href().await.contains("ks="), "{}", page.href().await);
    assert_eq!(page.js("return document.getElementById('ctl-ks').closest('.control').hidden").await, true);
    let force = page.text("#figures").await;
    assert!(force.contains("Peak normal force"), "{force}");
    for view in ["flexible", "compare", "sweep", "paper"] {
        page.click(&format!("#tab-{view}")).await;
        page.wait_state("ready").await;
        // The worksheet as Print worksheet makes it, then prints it.
        page.spy_print().await;
        page.click("#print-worksheet").await;
        page.until(
            20,
            "return window.__printed === 1 && document.getElementById('worksheet').dataset.ready === 'true'",
        )
        .await;
        for text in page.js(DOM_TEXTS).await.as_array().unwrap() {
            let text = text.as_str().unwrap();
            assert!(!text.contains("37.3"), "{view}: the mystery value shows in {}", &text[..text.len().min(300)]);
        }
        // A mystery ks hides nothing more: its measurement is the force over the penetration.
        if view == "paper" {
            assert!(page.text("#figures").await.contains("Natural frequency"), "{view}");
        }
    }
    let sweepable = page.js("return [...document.querySelectorAll('#sweep-key option')].map(o => o.value)").await;
    assert!(!sweepable.as_array().unwrap().iter().any(|v| v == "ks"), "the mystery cannot be swept");
    let json: Value = serde_json::from_str(&page.download_text("#export-json", "flexarm.json").await).unwrap();
    assert!(json["params"].get("ks").is_none() && json["mystery"].as_str().unwrap().contains("ks is left out"));
    let csv = page.download_text("#export-csv", "flexarm.csv").await;
    assert!(csv.starts_with("# ks is left out"), "{}", &csv[..80]);
    assert!(csv.lines().filter(|l| l.starts_with('#')).all(|l| !l.contains("37.3")));
    let names: Vec<String> =
        ["torque", "force", "beam", "scene"].iter().map(|p| format!("flexarm-paper-{p}.svg")).collect();
    let svgs = page.download("#export-svg", &names.iter().map(String::as_str).collect::<Vec<_>>()).await;
    for (plot, svg) in ["torque", "force"].iter().zip(&svgs) {
        let svg = std::str::from_utf8(svg).unwrap();
        let texts: Vec<&str> = svg.split('>').filter_map(|p| p.split('<').next()).filter(|t| !t.is_empty()).collect();
        assert!(texts.iter().any(|t| t.contains("Link:")), "{plot}: a caption with the link: {texts:?}");
        assert!(texts.iter().all(|t| !t.contains("37.3") && !t.contains("Contact stiffness")), "{plot}: {texts:?}");
    }
    // A link edited by hand cannot read or move it.
    edit_link(&page, &format!("#mystery={code}&exp=mystery-stiffness&ks=10")).await;
    assert_eq!(param(&page, "ks").await, 37.3);
    let notice = page.text("#notice").await;
    assert!(notice.contains("mystery parameter") && !notice.contains("37.3"), "{notice}");
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn every_experiment_opens_from_the_menu_and_prints_two_a4_pages() {
    let page = Page::load(1280, 1000).await;
    let filled =
        format!("return document.querySelectorAll('#experiments-list a').length === {}", EXPERIMENTS.len() + 1);
    page.until(20, &filled).await;
    for (i, e) in EXPERIMENTS.iter().enumerate() {
        if i > 0 {
            // The lesson before restricts the page: its link leaves it for the next.
            page.leave_lesson().await;
            page.until(20, &filled).await;
        }
        let link = format!("#experiments-list a[href=\"#{}\"]", e.link());
        if i % 2 == 1 {
            // By pointer: the menu, then the experiment.
            page.click("#experiments summary").await;
            assert_eq!(page.js("return document.getElementById('experiments').open").await, true, "the menu opens");
            page.click(&link).await;
        } else {
            // By keyboard: Enter on the menu opens it, Tab moves along its entries, Enter follows one.
            page.keys("#experiments summary", key::ENTER).await;
            assert_eq!(page.js("return document.getElementById('experiments').open").await, true, "the menu opens");
            page.type_keys(&key::TAB.repeat(i + 1)).await;
            assert_eq!(page.control_name(":focus").await, page.control_name(&link).await, "Tab reaches {}", e.id);
            page.record(&link).await;
            page.type_keys(key::ENTER).await;
        }
        let opened = format!("return location.hash === '#{}' && document.body.dataset.state === 'ready' && !document.getElementById('experiment-panel').hidden", e.link());
        page.until(30, &opened).await;
        assert_eq!(page.js("return window.flexarm.state().lesson.exp").await, e.id, "the state's lesson");
        assert_eq!(
            page.js("return document.getElementById('notice').hidden").await,
            true,
            "{}: {}",
            e.id,
            page.text("#notice").await
        );
        assert!(page.text("#experiment-title").await.contains(e.title), "{}", e.id);
        assert!(page.text("#experiment-panel").await.contains(e.question), "{}", e.id);
        // A student's panel leads nowhere near the answers.
        let notes = page.js("return document.querySelectorAll('#experiment-panel a[href*=\"teaching\"]').length").await;
        assert_eq!(notes, 0, "{}: the panel links the teacher's notes", e.id);
    }
    // The last one's worksheet, printed as Print worksheet prints it.
    // Print worksheet makes the worksheet and opens the browser's print.
    let e = EXPERIMENTS.last().unwrap();
    page.spy_print().await;
    page.click("#print-worksheet").await;
    page.until(20, "return window.__printed === 1 && document.getElementById('worksheet').dataset.ready === 'true'")
        .await;
    let pdf = page.client.print(PrintConfiguration::default()).await.expect("the W3C print command");
    let doc = lopdf::Document::load_mem(&pdf).unwrap();
    let pages = doc.get_pages().len();
    assert!((1..=2).contains(&pages), "{pages} pages");
    let text = pdf_extract::extract_text_from_mem(&pdf).unwrap();
    // The text as the PDF holds it: its words may be cut by spaces and ligatures.
    let flat = |t: &str| {
        t.replace('\u{fb00}', "ff")
            .replace('\u{fb01}', "fi")
            .replace('\u{fb02}', "fl")
            .split_whitespace()
            .collect::<String>()
    };
    let pdf_text = flat(&text);
    for part in [e.title, e.question, "Predict", "Run", "Explain", "Open this page:", "Contact force against time"] {
        assert!(pdf_text.contains(&flat(part)), "{part} is not in the worksheet: {text}");
    }
    for control in ["Customise for class", "Paper case", "Download:", "Reset to"] {
        assert!(!pdf_text.contains(&flat(control)), "the worksheet shows the control {control}");
    }
    let href = page.href().await;
    assert!(pdf_text.contains(&flat(&href)), "the link as text: {href}");
    assert_eq!(
        page.js("return document.querySelectorAll('#worksheet .ws-qr svg path').length").await,
        1,
        "the QR code"
    );
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn the_menus_teacher_entry_opens_the_teaching_notes() {
    // dist/, which holds the rendered notes.
    let page = Page::open_serving(&flexarm_e2e::dist_dir(), "/", 1280, 1000).await;
    page.goto(&page.url.clone()).await;
    page.until(20, "return document.querySelector('#experiments-list a.teacher') !== null").await;
    page.click("#experiments summary").await;
    let before = page.client.windows().await.unwrap();
    page.click("#experiments-list a.teacher").await;
    let tab = page.new_window(&before).await;
    page.client.switch_to_window(tab).await.unwrap();
    page.until(20, "return location.pathname.endsWith('docs/teaching.html') && document.readyState === 'complete'")
        .await;
    let title = page.js("return document.querySelector('h1').textContent").await;
    assert!(title.as_str().unwrap().contains("Teaching"), "{title}");
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn the_projector_theme_has_thick_lines_large_text_and_no_axe_violation() {
    let axe = repo_root().join("node_modules/axe-core/axe.min.js");
    let source = std::fs::read_to_string(&axe).unwrap_or_else(|e| panic!("{}: {e}", axe.display()));
    let page = Page::open(1280, 900).await;
    // The heights of the first chart's texts (not the turned ones), smallest and largest.
    let text_height = "return window.flexarm.layout().then(l => { const h = l[0].texts.map(t => [t.rect[2] - t.rect[0], t.rect[3] - t.rect[1]]).filter(([w, h]) => w > h).map(([, h]) => h); return [Math.min(...h), Math.max(...h)]; })";
    page.goto(&format!("{}#exp=modes&lock=ei2", page.url)).await;
    let plain = page.js(text_height).await;
    let plain_font = page.js("return parseFloat(getComputedStyle(document.body).fontSize)").await.as_f64().unwrap();
    // A lesson that restricts the page stays for its life: a fresh page for the theme.
    page.client.goto("about:blank").await.unwrap();
    for view in ["paper", "flexible", "compare", "sweep"] {
        page.goto(&format!("{}#view={view}&theme=projector&exp=modes&lock=ei2&n=5", page.url)).await;
        if view == "paper" {
            let large = page.js(text_height).await;
            for k in 0..2 {
                let (a, b) = (large[k].as_f64().unwrap(), plain[k].as_f64().unwrap());
                assert!(a >= 1.25 * b, "chart text {large} px against {plain} px");
            }
            let font = page.js("return parseFloat(getComputedStyle(document.body).fontSize)").await.as_f64().unwrap();
            assert!(font >= 1.25 * plain_font, "page text {font} px against {plain_font} px");
        }
        page.js(&format!("{source}\nreturn 0")).await;
        let violations = page
            .js("return axe.run(document, { resultTypes: ['violations'] }).then(r => r.violations.map(v => ({ id: v.id, nodes: v.nodes.map(n => n.target.join(' ')) })))")
            .await;
        assert_eq!(violations, serde_json::json!([]), "{view}");
    }
    // The teacher's panel too, open, on the projector.
    page.client.goto("about:blank").await.unwrap();
    page.goto(&format!("{}#theme=projector", page.url)).await;
    page.click("#customise-open").await;
    page.js(&format!("{source}\nreturn 0")).await;
    let violations = page
        .js("return axe.run(document, { resultTypes: ['violations'] }).then(r => r.violations.map(v => v.id))")
        .await;
    assert_eq!(violations, serde_json::json!([]), "Customise for class");
    let link = page.js("return document.getElementById('cust-link').value").await;
    assert!(link.as_str().unwrap().ends_with("#theme=projector"), "{link}");
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn the_offline_file_opens_a_pasted_link() {
    let file = repo_root().join("dist/flexarm-offline.html");
    assert!(file.exists(), "run `cargo xtask dist` (cargo xtask test does)");
    let page = Page::open(1280, 1000).await;
    page.goto(&format!("file://{}", file.display())).await;
    assert_eq!(page.js("return document.getElementById('open-link-panel').hidden").await, false);
    let e = &EXPERIMENTS[1];
    page.keys("#open-link", &format!("https://example.org/flexarm/index.html#{}", e.link())).await;
    page.click("#open-link-go").await;
    page.until(30, &format!("return location.hash === '#{}' && document.body.dataset.state === 'ready'", e.link()))
        .await;
    assert!(page.text("#experiment-title").await.contains(e.title));
    assert_eq!(page.js("return document.getElementById('open-link-panel').hidden").await, true, "the lesson holds");
    assert_eq!(page.js("return document.getElementById('notice').hidden").await, true);
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn a_lesson_link_can_start_playing_from_its_time() {
    let page = Page::open(1280, 900).await;
    // It plays from its first plots on (and so is busy drawing each frame, not "ready").
    page.client.goto(&format!("{}#t=400&play=1", page.url)).await.unwrap();
    page.until(60, "return document.getElementById('play') && document.getElementById('play').getAttribute('aria-pressed') === 'true'").await;
    page.until(20, "return window.flexarm.state().t !== 400").await;
    page.click("#play").await;
    assert!(page.href().await.contains("play=1"), "the link keeps play=1: {}", page.href().await);
    page.click("#customise-open").await;
    let customise = page.js("return document.getElementById('cust-play').checked").await;
    assert_eq!(customise, true, "Customise starts from the page's lesson");
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}
