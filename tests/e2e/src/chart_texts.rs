//! The texts of a chart as the page laid them out (`window.flexarm.layout()`), and the
//! two faults of their placing the layout tests look for: a text out of its canvas and
//! two texts that overlap.

use serde_json::Value;

/// A box [left, top, right, bottom] in CSS pixels, read from the page's JSON.
pub fn rect(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

/// Whether two boxes [left, top, right, bottom] overlap by more than a pixel.
pub fn overlap(a: &[f64], b: &[f64]) -> bool {
    a[0] < b[2] - 1.0 && b[0] < a[2] - 1.0 && a[1] < b[3] - 1.0 && b[1] < a[3] - 1.0
}

/// One chart's texts, each with its box, from an entry of `window.flexarm.layout()`.
pub fn chart_texts(layout: &Value) -> Vec<(Vec<f64>, String)> {
    layout["texts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| (rect(&t["rect"]), t["text"].as_str().unwrap().to_string()))
        .collect()
}

/// What is wrong with the placing of one chart's texts: each text out of its canvas
/// (by more than a pixel) and each pair that overlaps, in words naming the texts.
pub fn text_problems(layout: &Value) -> Vec<String> {
    let (w, h) = (layout["width"].as_f64().unwrap(), layout["height"].as_f64().unwrap());
    let texts = chart_texts(layout);
    let mut problems = Vec::new();
    for (k, (a, ta)) in texts.iter().enumerate() {
        if a[0] < -1.0 || a[1] < -1.0 || a[2] > w + 1.0 || a[3] > h + 1.0 {
            problems.push(format!("`{ta}` {a:?} leaves the {w}x{h} canvas"));
        }
        for (b, tb) in &texts[k + 1..] {
            if overlap(a, b) {
                problems.push(format!("`{ta}` {a:?} overlaps `{tb}` {b:?}"));
            }
        }
    }
    problems
}
