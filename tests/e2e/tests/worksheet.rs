//! The worksheet a class prints (Print worksheet, in headless Chromium, printed to PDF
//! by the W3C print command): for every experiment, at most two A4 pages with lines for
//! the name, group and date, a table for the readings its Run prompt asks for (a row per
//! setting, a column per figure with its unit), the prompts, the link and the charts;
//! the charts' curves told apart by their dash patterns and markers as well as colour,
//! read back from the PDF's drawing operators; every text of the charts at 9 pt or more on paper.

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

/// The line styles of a PDF's strokes, read back from its drawing operators. A dash
/// pattern is drawn as one stroke a dash, so the strokes in a row of one colour that are
/// each a single short subpath make one dashed curve, classed by the median dash length
/// (classes a factor of 1.4 or more apart); a stroke with a long subpath is a solid curve
/// or a rule; the filled shapes drawn with curves or closed paths are the markers.
struct Styles {
    solid: usize,
    dash_classes: std::collections::BTreeSet<i64>,
    marks: usize,
}

fn styles(doc: &lopdf::Document) -> Styles {
    let mut out = Styles { solid: 0, dash_classes: Default::default(), marks: 0 };
    let num = |o: &lopdf::Object| o.as_float().map(f64::from).or_else(|_| o.as_i64().map(|i| i as f64)).unwrap_or(0.0);
    for (_, page) in doc.get_pages() {
        let Ok(content) = doc.get_and_decode_page_content(page) else { continue };
        let (mut subpaths, mut at, mut curves) = (Vec::<f64>::new(), (0.0, 0.0), 0usize);
        // The bounding box of the path being built: a marker is a small filled shape.
        let mut bounds = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
        let grow = |b: &mut [f64; 4], (x, y): (f64, f64)| *b = [b[0].min(x), b[1].min(y), b[2].max(x), b[3].max(y)];
        let reset = |b: &mut [f64; 4]| *b = [f64::INFINITY, f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY];
        // The row of single short strokes of one colour: its colour and dash lengths.
        let (mut colour, mut scale, mut run): (Vec<f64>, f64, Vec<f64>) = (Vec::new(), 1.0, Vec::new());
        let close = |run: &mut Vec<f64>, out: &mut Styles| {
            if run.len() >= 6 {
                run.sort_by(f64::total_cmp);
                out.dash_classes.insert((run[run.len() / 2].ln() / 1.4f64.ln()).round() as i64);
            }
            run.clear();
        };
        for op in content.operations {
            let a: Vec<f64> = op.operands.iter().map(num).collect();
            match op.operator.as_str() {
                "RG" | "SC" | "SCN" | "G" | "K" if a != colour => {
                    close(&mut run, &mut out);
                    colour = a;
                }
                "cm" if a.len() == 6 => scale = a[0].abs().max(1e-9),
                "m" if a.len() == 2 => {
                    subpaths.push(0.0);
                    at = (a[0], a[1]);
                    grow(&mut bounds, at);
                }
                "l" if a.len() == 2 => {
                    if let Some(last) = subpaths.last_mut() {
                        *last += ((a[0] - at.0).powi(2) + (a[1] - at.1).powi(2)).sqrt();
                    }
                    at = (a[0], a[1]);
                    grow(&mut bounds, at);
                }
                "c" if a.len() == 6 => {
                    curves += 1;
                    at = (a[4], a[5]);
                    grow(&mut bounds, at);
                }
                "S" => {
                    let lengths: Vec<f64> = subpaths.iter().map(|l| l * scale).filter(|l| *l > 0.0).collect();
                    if lengths.len() == 1 && lengths[0] < 60.0 {
                        run.push(lengths[0]);
                    } else {
                        close(&mut run, &mut out);
                        if lengths.iter().any(|l| *l > 150.0) {
                            out.solid += 1;
                        }
                    }
                    subpaths.clear();
                    curves = 0;
                    reset(&mut bounds);
                }
                "f" | "f*" => {
                    let size = scale * (bounds[2] - bounds[0]).max(bounds[3] - bounds[1]);
                    if (curves > 0 || subpaths.len() == 1) && size > 1.0 && size < 40.0 {
                        out.marks += 1;
                    }
                    subpaths.clear();
                    curves = 0;
                    reset(&mut bounds);
                }
                "n" => {
                    subpaths.clear();
                    curves = 0;
                    reset(&mut bounds);
                }
                _ => {}
            }
        }
        close(&mut run, &mut out);
    }
    out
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
        // The curves differ in print: solid ones, dashed ones and marked ones at least.
        let found = styles(&doc);
        assert!(
            found.solid >= 1 && !found.dash_classes.is_empty() && found.marks >= 4,
            "{}: line styles in the PDF: {} solid strokes, dash classes {:?}, {} marks",
            e.id,
            found.solid,
            found.dash_classes,
            found.marks
        );
        for key in e.asks {
            let (_, term, unit) = FIGURES.iter().find(|(k, _, _)| k == key).unwrap();
            let head = if unit.is_empty() { term.to_string() } else { format!("{term} ({unit})") };
            assert!(text.contains(&flat(&head)), "{}: no column {head:?}", e.id);
        }
    }
    assert_eq!(page.errors().await, Vec::<String>::new());
    page.close().await;
}
