//! Which controls the page tests drive with real input. Every input method of the
//! harness ([`Page::click`], [`Page::keys`], [`Page::choose`], [`Page::drag`],
//! [`Page::fill`]) names the control it acts on, as [`NAME_OF`] names it in the page,
//! and, when `cargo xtask e2e` runs the page tests (it sets [`DRIVEN_DIR`]), writes
//! the name and the test to a file of its binary. The coverage test (`controls.rs`,
//! run after every other page test) lists the controls of the live page with the
//! same names and fails naming any that no test drove.

use std::collections::BTreeMap;
use std::io::Write;
use std::path::PathBuf;

use crate::Page;

/// The environment variable naming the folder of the records (unset: nothing is recorded).
pub const DRIVEN_DIR: &str = "FLEXARM_E2E_DRIVEN";

/// A JavaScript function body defining `nameOf(el)`, a control's name: `#id` where it
/// has an id, else its nearest ancestor's id, its tag, its classes and, for a link,
/// its target (`#about a[href="docs/model.html"]`); and `controls()`, the names of every
/// interactive element the page shows now (buttons, menus, fields, check boxes,
/// sliders, `summary` and links; a read-only field is an output, not a control), each once.
pub const NAME_OF: &str = r#"const nameOf = (el) => {
    if (el.id) return `#${el.id}`;
    const host = el.parentElement ? el.parentElement.closest('[id]') : null;
    const classes = [...el.classList].map((c) => `.${c}`).join('');
    const target = el.tagName === 'A' ? `[href="${el.getAttribute('href')}"]` : '';
    return `${host ? `#${host.id} ` : ''}${el.tagName.toLowerCase()}${classes}${target}`;
  };
  const shown = (el) => el.getClientRects().length > 0 && (!el.checkVisibility || el.checkVisibility({ visibilityProperty: true }));
  const controls = () => [...new Set([...document.querySelectorAll('button, select, input:not([type=hidden]):not([readonly]), textarea:not([readonly]), summary, a[href]')].filter(shown).map(nameOf))];"#;

impl Page {
    /// The name of the control `css` finds (see [`NAME_OF`]), or None when none is there.
    pub async fn control_name(&self, css: &str) -> Option<String> {
        let css = serde_json::json!(css);
        let script = format!("{NAME_OF}\nconst el = document.querySelector({css}); return el ? nameOf(el) : null");
        self.js(&script).await.as_str().map(str::to_string)
    }

    /// The names of every control the page shows now.
    pub async fn shown_controls(&self) -> Vec<String> {
        let v = self.js(&format!("{NAME_OF}\nreturn controls()")).await;
        v.as_array().map(|a| a.iter().filter_map(|n| n.as_str().map(str::to_string)).collect()).unwrap_or_default()
    }

    /// Notes that the running test drives control `css` with real input (the input
    /// methods call it; a test typing keys at the focus with [`Page::type_keys`] names
    /// the control it reached).
    pub async fn record(&self, css: &str) {
        let Some(dir) = std::env::var_os(DRIVEN_DIR).map(PathBuf::from) else { return };
        let Some(name) = self.control_name(css).await else { return };
        let test = std::thread::current().name().unwrap_or("a test").to_string();
        let binary = std::env::current_exe()
            .ok()
            .and_then(|p| p.file_stem().map(|s| s.to_string_lossy().split('-').next().unwrap_or_default().to_string()))
            .unwrap_or_default();
        std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        let file = dir.join(format!("{binary}-{}.txt", std::process::id()));
        let mut out = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&file)
            .unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        writeln!(out, "{name}\t{binary}::{test} ({})", self.engine.name()).expect("a record of a driven control");
    }
}

/// Every control the page tests of this run drove, with the first test that drove it;
/// None when no run recorded (the page tests were not run by `cargo xtask e2e`).
pub fn driven() -> Option<BTreeMap<String, String>> {
    let dir = PathBuf::from(std::env::var_os(DRIVEN_DIR)?);
    let mut found = BTreeMap::new();
    for entry in std::fs::read_dir(&dir).ok()?.flatten() {
        let text = std::fs::read_to_string(entry.path()).unwrap_or_default();
        for line in text.lines() {
            if let Some((name, by)) = line.split_once('\t') {
                found.entry(name.to_string()).or_insert_with(|| by.to_string());
            }
        }
    }
    Some(found)
}
