//! The rendered docs pages as a reader's browser shows them: in `dist/docs/model.html` every
//! formula MathML (no TeX left in the visible text), the page's stylesheets and math font
//! loaded under its own policy (no script), and nothing wider than a phone; every link of
//! the page to the docs followed; each experiment panel's link to the students' guide,
//! clicked, opening the guide (no answers, no script) in a new tab; the guide and the
//! teaching notes as wide as a phone.

use flexarm_e2e::{repo_root, Page};

/// TeX a reader must never see: the commands the model's source uses most.
const TEX: [&str; 5] = ["\\frac", "\\ddot", "^{", "\\theta", "\\rho"];

/// Opens `dist/docs/model.html` through the flexarm server (its CSP from the meta tag).
async fn open_model(width: u32, height: u32) -> Page {
    let dist = repo_root().join("dist");
    assert!(
        dist.join("docs/model.html").exists(),
        "dist/ is not built: run `cargo xtask dist` (cargo xtask test does)"
    );
    let page = Page::open_serving(&dist, "/", width, height).await;
    let url = format!("{}docs/model.html", page.url);
    page.client.goto(&url).await.unwrap_or_else(|e| panic!("{url}: {e}"));
    // Fonts load after the first layout: wait for them, as a reader's eye does.
    page.js("return document.fonts.ready.then(() => document.fonts.status)").await;
    page
}

#[tokio::test(flavor = "multi_thread")]
async fn every_formula_of_the_model_is_mathml_and_no_tex_is_visible() {
    let page = open_model(1280, 900).await;
    let text = page.js("return document.body.innerText").await.as_str().unwrap().to_string();
    for tex in TEX {
        assert!(!text.contains(tex), "`{tex}` is in the visible text of docs/model.html");
    }
    let command = page.js("return (document.body.innerText.match(/\\\\[A-Za-z]+/) || [null])[0]").await;
    assert!(command.is_null(), "TeX command {command} in the visible text");
    // Every formula the build wrote is a <math> element in the document, each with its
    // display and its TeX annotation.
    let html = std::fs::read_to_string(repo_root().join("dist/docs/model.html")).unwrap();
    let written = html.matches("<math display=").count();
    assert!(written > 600, "{written} formulas");
    let counts = page
        .js("return [document.querySelectorAll('math').length, \
             document.querySelectorAll('math[display=inline], math[display=block]').length, \
             document.querySelectorAll('math > semantics > annotation[encoding=\"application/x-tex\"]').length, \
             document.querySelectorAll('math[display=block]').length]")
        .await;
    let counts: Vec<u64> = counts.as_array().unwrap().iter().map(|v| v.as_u64().unwrap()).collect();
    assert_eq!(&counts[..3], [written as u64; 3], "math elements, with a display, with an annotation");
    assert!(counts[3] > 30, "{} displayed formulas", counts[3]);
    // The browser lays them out as mathematics: a fraction stacks (taller than a line).
    let tallest = page
        .js("return Math.max(...Array.from(document.querySelectorAll('math[display=block]')).map(m => m.getBoundingClientRect().height))")
        .await;
    assert!(tallest.as_f64().unwrap() > 40.0, "the tallest displayed formula is {tallest} px");
    assert_eq!(page.js("return document.scripts.length").await, 0);
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn the_stylesheets_and_math_font_load_and_the_page_fits_a_phone() {
    let page = open_model(390, 844).await;
    // www/model.css applied (the displayed formulas' background), and its classes for
    // temml's styles (an accent keeps the size of its base).
    let background =
        page.js("return getComputedStyle(document.querySelector('math[display=block]')).backgroundColor").await;
    assert_eq!(background, "rgb(243, 245, 249)");
    let depth = page.js("return getComputedStyle(document.querySelector('.tml-depth-0')).mathDepth").await;
    assert_eq!(depth, "0");
    // temml.css applied: its rule for array cells.
    let align = page.js("return getComputedStyle(document.querySelector('mtd.tml-right')).textAlign").await;
    assert!(align.as_str().unwrap().contains("right"), "{align}");
    // The math font came from the site, allowed by the page's own policy.
    let fonts =
        page.js("return Array.from(document.fonts).map(f => f.family.replace(/\"/g, '') + ': ' + f.status)").await;
    let fonts: Vec<&str> = fonts.as_array().unwrap().iter().map(|f| f.as_str().unwrap()).collect();
    assert!(fonts.contains(&"Noto Sans Math: loaded"), "{fonts:?}");
    // Nothing makes the page scroll sideways: long formulas scroll in their own box.
    let widths = page.js("return [document.documentElement.scrollWidth, window.innerWidth]").await;
    let (scroll, inner) = (widths[0].as_f64().unwrap(), widths[1].as_f64().unwrap());
    assert!(scroll <= inner + 1.0, "the page is {scroll} px wide in a {inner} px window");
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn every_link_of_the_page_to_the_docs_opens_its_section() {
    let dist = repo_root().join("dist");
    let page = Page::open_serving(&dist, "/", 1280, 900).await;
    // Where each link shows: the hold's note in the Flexible view, the About panel, the footer.
    async fn open(page: &Page) {
        page.client.goto("about:blank").await.unwrap();
        page.goto(&format!("{}#view=flexible&dwell=1", page.url)).await;
        page.click("#about summary").await;
    }
    open(&page).await;
    let links = page
        .js("return [...document.querySelectorAll('a[href^=\"docs/\"]')].filter(a => a.getClientRects().length > 0 && a.checkVisibility()).map(a => a.getAttribute('href'))")
        .await;
    let links: Vec<String> = links.as_array().unwrap().iter().map(|l| l.as_str().unwrap().to_string()).collect();
    assert!(links.len() >= 6, "{links:?}");
    for (k, href) in links.iter().enumerate() {
        if k > 0 {
            open(&page).await;
        }
        // The k-th shown link, marked for the click (a preparation: the click is real).
        page.js(&format!("[...document.querySelectorAll('a[href^=\"docs/\"]')].filter(a => a.getClientRects().length > 0 && a.checkVisibility())[{k}].dataset.probe = 'here'; return 0")).await;
        page.click("a[data-probe='here']").await;
        let (path, fragment) = href.split_once('#').unwrap_or((href.as_str(), ""));
        let arrived = format!(
            "return location.pathname.endsWith('/{path}') && document.readyState === 'complete' && ({} || document.getElementById({}) !== null)",
            fragment.is_empty(),
            serde_json::json!(fragment)
        );
        page.until(30, &arrived).await;
        assert_eq!(
            page.js("return location.hash").await.as_str().unwrap(),
            if fragment.is_empty() { String::new() } else { format!("#{fragment}") }
        );
    }
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn no_displayed_formula_of_the_model_is_cut_off_at_a_laptops_width() {
    let page = open_model(1366, 900).await;
    let cut = page
        .js("return [...document.querySelectorAll('math[display=block]')].filter(m => m.scrollWidth > m.clientWidth + 1).map(m => m.querySelector('annotation').textContent.slice(0, 80))")
        .await;
    assert_eq!(cut, serde_json::json!([]), "formulas wider than their column, which a reader must scroll");
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn every_experiment_panel_opens_the_students_guide_in_a_new_tab() {
    use flexarm::lesson::EXPERIMENTS;
    let page = Page::open_serving(&flexarm_e2e::dist_dir(), "/", 1280, 1000).await;
    let link = "const a = document.querySelector('#experiment-panel .actions a#students-guide'); \
                return a && [a.getAttribute('href'), a.target, a.rel, a.textContent]";
    for e in &EXPERIMENTS {
        assert_eq!(page.open_hash(&e.link()).await, "ready", "{}", e.id);
        let found = page.until(20, link).await;
        assert_eq!(
            found,
            serde_json::json!(["docs/students.html", "_blank", "noopener", "How to read the page (for students)"]),
            "{}",
            e.id
        );
    }
    // The last experiment's link, followed as a student does: a new tab with the guide,
    // and the lesson left as it was in its own.
    let lesson = page.href().await;
    let before = page.client.windows().await.unwrap();
    page.click("#students-guide").await;
    let tab = page.new_window(&before).await;
    page.client.switch_to_window(tab).await.unwrap();
    page.until(20, "return location.pathname.endsWith('/docs/students.html') && document.readyState === 'complete'")
        .await;
    let title = page.js("return document.querySelector('h1').textContent").await;
    assert_eq!(title, "How to read the flexarm page (for students)");
    let text = page.js("return document.body.innerText").await.as_str().unwrap().to_string();
    assert!(text.contains("Glossary") && text.contains("Residual vibration"), "{}", &text[..text.len().min(300)]);
    for answer in ["What you should see", "Worked answers", "The mystery stiffness is"] {
        assert!(!text.contains(answer), "the students' guide shows {answer}");
    }
    assert_eq!(page.js("return document.scripts.length").await, 0);
    page.client.switch_to_window(before[0].clone()).await.unwrap();
    assert_eq!(page.href().await, lesson, "the lesson's own tab stays where it was");
    page.close().await;
}

#[tokio::test(flavor = "multi_thread")]
async fn the_students_guide_and_the_teaching_notes_fit_a_phone() {
    let page = Page::open_serving(&flexarm_e2e::dist_dir(), "/", 390, 844).await;
    for doc in ["docs/students.html", "docs/teaching.html"] {
        let url = format!("{}{doc}", page.url);
        page.client.goto(&url).await.unwrap_or_else(|e| panic!("{url}: {e}"));
        page.until(20, "return document.readyState === 'complete'").await;
        let widths = page.js("return [document.documentElement.scrollWidth, window.innerWidth]").await;
        let (scroll, inner) = (widths[0].as_f64().unwrap(), widths[1].as_f64().unwrap());
        assert!(scroll <= inner + 1.0, "{doc} is {scroll} px wide in a {inner} px window");
        let back = page.js("return document.querySelector('header.back a').getAttribute('href')").await;
        assert_eq!(back, "../index.html", "{doc}");
    }
    page.close().await;
}
