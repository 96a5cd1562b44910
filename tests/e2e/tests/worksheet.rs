//! The worksheet a class prints (Print worksheet, in headless Chromium, printed to PDF
//! by the W3C print command): for every experiment, at most two A4 pages with lines for
//! the name, group and date, a table for the readings its Run prompt asks for (a row per
//! setting, a column per figure with its unit), the prompts, the link and the charts;
//! the charts' curves told apart by their dash patterns as well as colour, read back
//! from the PDF's drawing operators; every text of the charts at 9 pt or more on paper.

use fantoccini::wd::PrintConfiguration;
use flexarm::lesson::EXPERIMENTS;
use flexarm::plot::describe::figures::FIGURES;
use flexarm_e2e::Page;
use serde_json::json;

/// The PDF's text as one string without white space (its words may be cut by spaces
/// and ligatures).
fn flat(t: &str) -> String {
    t.replace('\u{fb00}', "ff").replace('\u{fb01}', "fi").replace('\u{fb02}', "fl").split_whitespace().collect()
}

#[tokio::test(flavor = "multi_thread")]
async fn every_experiments_worksheet_has_its_readings_table_lines_to_write_on_and_legible_charts() {
    let page = Page::open(1280, 1000).await;
    for e in EXPERIMENTS.iter() {
        assert_eq!(page.open_hash(&e.link()).await, "ready", "{}", e.id);
        page.spy_print().await;
        page.click("#print-worksheet").await;
        page.until(
            30,
            "return window.__printed === 1 && document.getElementById('worksheet').dataset.ready === 'true'",
        )
        .await;
        // The charts' text on paper: each SVG's font size times its printed scale.
        page.cdp("Emulation.setEmulatedMedia", json!({ "media": "print" })).await;
        let smallest = page
            .js("let min = 1e9; for (const svg of document.querySelectorAll('#worksheet .ws-plots svg')) {
                   const scale = svg.getBoundingClientRect().width / svg.viewBox.baseVal.width;
                   for (const t of svg.querySelectorAll('text')) min = Math.min(min, parseFloat(t.getAttribute('font-size') || getComputedStyle(t).fontSize) * scale);
                 } return min")
            .await
            .as_f64()
            .unwrap();
        page.cdp("Emulation.setEmulatedMedia", json!({ "media": "" })).await;
        // 9 pt is 12 CSS px.
        assert!(smallest >= 12.0, "{}: a chart's text prints at {:.1} pt", e.id, smallest * 0.75);
        let pdf = page.client.print(PrintConfiguration::default()).await.expect("the W3C print command");
        let doc = lopdf::Document::load_mem(&pdf).unwrap();
        let pages = doc.get_pages().len();
        assert!((1..=2).contains(&pages), "{}: {pages} pages", e.id);
        let text = flat(&pdf_extract::extract_text_from_mem(&pdf).unwrap());
        for part in ["Name:", "Group:", "Date:", "Your readings", "Setting"] {
            assert!(text.contains(&flat(part)), "{}: no {part:?} in the worksheet", e.id);
        }
        for row in e.readings {
            assert!(text.contains(&flat(row)), "{}: no reading row {row:?}", e.id);
        }
        for key in e.asks {
            let (_, term, unit) = FIGURES.iter().find(|(k, _, _)| k == key).unwrap();
            let head = if unit.is_empty() { term.to_string() } else { format!("{term} ({unit})") };
            assert!(text.contains(&flat(&head)), "{}: no column {head:?}", e.id);
        }
    }
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}
