//! The experiments for the page: `www/lesson/table.js`, an ES module written from
//! [`EXPERIMENTS`] (a test keeps the checked-in file equal to this rendering). The page
//! reads the table from there rather than from the wasm: its texts and links are
//! needed only once the menu is built, and cost the wasm nothing.

use serde::Serialize;

use super::{Setting, EXPERIMENTS, MYSTERY_MASK};

/// One experiment as the page reads it.
#[derive(Serialize)]
struct Row {
    id: &'static str,
    title: &'static str,
    question: &'static str,
    view: &'static str,
    /// The URL hash, without `#`.
    link: String,
    /// The parameters it sets, as [key, text] in the unit of each control.
    settings: &'static [Setting],
    /// The mystery parameter as [key, text], or null.
    mystery: Option<Setting>,
    predict: &'static str,
    run: &'static str,
    explain: &'static str,
    lock: &'static [&'static str],
    hide: &'static [&'static str],
    /// The controls the Run prompt names, put with the prompts.
    controls: &'static [&'static str],
    /// The figures it asks for (keys of the figures' table), shown with the prompts.
    asks: &'static [&'static str],
    /// The worksheet's rows of readings.
    readings: &'static [&'static str],
}

/// The text of `www/lesson/table.js`.
pub fn page_module() -> String {
    let rows: Vec<Row> = EXPERIMENTS
        .iter()
        .map(|e| Row {
            id: e.id,
            title: e.title,
            question: e.question,
            view: e.view,
            link: e.link(),
            settings: e.settings,
            mystery: e.mystery,
            predict: e.predict,
            run: e.run,
            explain: e.explain,
            lock: e.lock,
            hide: e.hide,
            controls: e.controls,
            asks: e.asks,
            readings: e.readings,
        })
        .collect();
    let table = serde_json::to_string_pretty(&rows).unwrap_or_else(|_| "[]".to_string());
    let mask = serde_json::to_string(&String::from_utf8_lossy(MYSTERY_MASK)).unwrap_or_default();
    format!(
        "// The experiments of the page's menu and the mystery entry's mask, written from\n\
// src/lesson/ by `cargo test --test lesson -- --ignored write_teaching`: edit them there.\n\n\
/** The bytes (as text) a link's `mystery` entry is XOR-ed with before base64url. */\n\
export const MYSTERY_MASK = {mask};\n\n\
/** Every experiment, in the order of the menu. */\n\
export const EXPERIMENTS = Object.freeze({table});\n"
    )
}
