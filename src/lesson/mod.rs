//! Lessons: the ready experiments a class can open from one link, the paper's figures
//! as presets with what they should show, and what both are written from. Pure like
//! the core: it may call [`crate::simulate()`], never the web, files or plotting.
//!
//! An [`Experiment`]'s link is the page's URL hash (the grammar of `www/state/hash.js`):
//! its view, the parameter settings as a link writes them (in the unit of each
//! control), the view entries, and the lesson's own entries (`lock`, `hide`, `range.KEY`,
//! `mystery`, `exp`). Every figure its text quotes is a [`Quote`]: the runs, what is read
//! off them and how it is rounded, so `tests/lesson.rs` recomputes each with the solver.
//! The teacher's [`Notes`] (goals, worked answers, misconceptions, marking, warnings) and
//! the lesson plans ([`plan`]) are written into docs/teaching.md, never into the page.

mod experiments;
mod measure;
mod mystery;
mod page;
mod paper;
pub mod plan;
mod quote;
mod room;
mod teaching;

pub use experiments::EXPERIMENTS;
pub use measure::{Measure, Round};
pub use mystery::{mystery, Mystery, MYSTERIES, NOT_MYSTERIES};
pub use page::page_module;
pub use paper::{PaperFigure, NUMBERING_NOTE, PAPER_FIGURES, PAPER_IMAGES_NOTE};
pub use quote::{fill, plain, quote, quoted, ratio, ratio_range, slope, Over, Quote, Quoted, Setting};
pub use teaching::{paper_table, teaching_markdown};

use crate::model::spec::{self, Domain};
use crate::model::{FlexError, Params};

/// The bytes the mystery entry's text is XOR-ed with before base64url, so that the
/// link does not show the hidden value at a glance (obscured, not secret).
pub const MYSTERY_MASK: &[u8] = b"flexarm lesson";

/// One experiment of the "Experiments" menu and of docs/teaching.md.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    /// Its id, in the link (`exp=...`) and as the menu's value.
    pub id: &'static str,
    /// Its title.
    pub title: &'static str,
    /// The question the class answers.
    pub question: &'static str,
    /// The view it opens in.
    pub view: &'static str,
    /// The parameters it sets, as the link writes them.
    pub settings: &'static [Setting],
    /// The view entries of the link (`compare`, `sweep`, `from`, `to`, `n`, `log`, `t`,
    /// `motor`, `wrist`), in that order.
    pub entries: &'static [Setting],
    /// The controls shown but fixed.
    pub lock: &'static [&'static str],
    /// The controls not shown (and fixed).
    pub hide: &'static [&'static str],
    /// Narrower slider ranges: key, from, to, in the control's unit.
    pub ranges: &'static [(&'static str, &'static str, &'static str)],
    /// The mystery parameter and its value, hidden everywhere on the page.
    pub mystery: Option<Setting>,
    /// The controls the Run prompt has the class move (none locked or hidden): the
    /// page puts them with the prompts.
    pub controls: &'static [&'static str],
    /// The page's figures the Run prompt asks the class to read (keys of the figures'
    /// table, `crate::plot::figures::FIGURES`): the page shows them with the prompts.
    pub asks: &'static [&'static str],
    /// The rows of the worksheet's table of readings, one per setting the Run prompt
    /// names; its columns are `asks`, each in the unit the page shows it in.
    pub readings: &'static [&'static str],
    /// The prompt before running: what do you expect?
    pub predict: &'static str,
    /// What to do on the page.
    pub run: &'static str,
    /// The prompt after: why?
    pub explain: &'static str,
    /// The teacher's notes: goals, worked answers, what to expect and how to mark.
    pub notes: Notes,
}

/// The teacher's notes on an experiment, in docs/teaching.md only (they hold the
/// answers, which the page never shows).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Notes {
    /// The level it suits.
    pub level: &'static str,
    /// What a student must know first.
    pub prerequisites: &'static str,
    /// The time it takes a pair of students, minutes.
    pub minutes: u32,
    /// What a student can do after it, each checkable.
    pub goals: &'static [&'static str],
    /// The worked answer to the Predict prompt.
    pub predict: Quoted,
    /// The worked answer to the Run prompt: what you should see.
    pub run: Quoted,
    /// The worked answer to the Explain prompt: the physics.
    pub explain: Quoted,
    /// The misconceptions to expect, each with what the page shows against it.
    pub misconceptions: &'static [Quoted],
    /// What a full answer contains.
    pub marking: &'static [&'static str],
    /// The warnings the page lists at each row of `readings`, in the same order.
    pub raised: &'static [Raised],
    /// What those warnings mean for the answer.
    pub warnings: Quoted,
}

/// The validity warnings (docs/model.md §10.4) one setting of a Run prompt raises.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Raised {
    /// The settings on top of the experiment's link.
    pub with: &'static [Setting],
    /// The kinds of the warnings the page lists there, in its order.
    pub kinds: &'static [&'static str],
}

/// The warnings `kinds` at the settings `with`.
pub const fn raised(with: &'static [Setting], kinds: &'static [&'static str]) -> Raised {
    Raised { with, kinds }
}

/// Sets `settings` on `p` through the parameter table (numbers in the unit of their
/// control, as a link writes them); an unknown key or a bad value is refused.
pub fn apply(p: &mut Params, settings: &[Setting]) -> Result<(), FlexError> {
    for (key, text) in settings {
        let spec = spec::find(key)
            .ok_or_else(|| FlexError::Request { param: key.to_string(), message: "not a parameter".to_string() })?;
        let refused = |message: String| FlexError::Request { param: key.to_string(), message };
        match spec.domain {
            Domain::Choice { set, .. } => {
                if !set(p, text) {
                    return Err(refused(format!("`{text}` is not an option")));
                }
            }
            _ => {
                let shown: f64 = text.parse().map_err(|_| refused(format!("`{text}` is not a number")))?;
                let scale = spec.control().map_or(1.0, |c| c.scale);
                spec.set_number(p, shown * scale);
            }
        }
    }
    Ok(())
}

/// `text` in base64url without padding (RFC 4648 §5).
fn base64url(bytes: &[u8]) -> String {
    const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";
    let mut out = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let n = chunk.iter().enumerate().fold(0u32, |n, (i, b)| n | u32::from(*b) << (16 - 8 * i));
        for k in 0..=chunk.len() {
            out.push(ALPHABET[(n >> (18 - 6 * k) & 63) as usize] as char);
        }
    }
    out
}

/// The `mystery` entry's value for a parameter and its value (as a link writes it):
/// `key=value` XOR-ed with [`MYSTERY_MASK`], in base64url.
pub fn mystery_code(key: &str, value: &str) -> String {
    let plain = format!("{key}={value}");
    let bytes: Vec<u8> = plain.bytes().zip(MYSTERY_MASK.iter().cycle()).map(|(b, m)| b ^ m).collect();
    base64url(&bytes)
}

impl Experiment {
    /// The params of its link: the defaults with its settings and its mystery value.
    pub fn params(&self) -> Result<Params, FlexError> {
        let mut p = Params::default();
        apply(&mut p, self.settings)?;
        if let Some(m) = self.mystery {
            apply(&mut p, &[m])?;
        }
        Ok(p)
    }

    /// Its link as a URL hash without the `#`, in the order the page writes a hash:
    /// the view, the parameters in the order of the table, the view entries, then the
    /// lesson's entries.
    pub fn link(&self) -> String {
        let mut parts = Vec::new();
        if self.view != crate::plot::views::VIEWS[0].id {
            parts.push(format!("view={}", self.view));
        }
        // In the table's order, found by key (no sort: the page's wasm stays small).
        let in_order = |keys: &[&str]| -> Vec<&'static str> {
            spec::PARAMS.iter().map(|s| s.key).filter(|k| keys.contains(k)).collect()
        };
        let keys: Vec<&str> = self.settings.iter().map(|(k, _)| *k).collect();
        for key in in_order(&keys) {
            for (k, v) in self.settings.iter().filter(|(k, _)| *k == key) {
                parts.push(format!("{k}={v}"));
            }
        }
        parts.extend(self.entries.iter().map(|(k, v)| format!("{k}={v}")));
        parts.push(format!("exp={}", self.id));
        if !self.lock.is_empty() {
            parts.push(format!("lock={}", in_order(self.lock).join(",")));
        }
        if !self.hide.is_empty() {
            parts.push(format!("hide={}", in_order(self.hide).join(",")));
        }
        let keys: Vec<&str> = self.ranges.iter().map(|(k, ..)| *k).collect();
        for key in in_order(&keys) {
            for (k, a, b) in self.ranges.iter().filter(|(k, ..)| *k == key) {
                parts.push(format!("range.{k}={a},{b}"));
            }
        }
        if let Some((key, value)) = self.mystery {
            parts.push(format!("mystery={}", mystery_code(key, value)));
        }
        parts.join("&")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64url_follows_rfc_4648() {
        // The test vectors of RFC 4648 §10, without padding.
        for (plain, coded) in
            [("", ""), ("f", "Zg"), ("fo", "Zm8"), ("foo", "Zm9v"), ("foob", "Zm9vYg"), ("fooba", "Zm9vYmE")]
        {
            assert_eq!(base64url(plain.as_bytes()), coded);
        }
        assert_eq!(base64url(&[0xfb, 0xff]), "-_8");
    }

    #[test]
    fn the_mystery_code_hides_key_and_value_and_reads_back() {
        let code = mystery_code("ks", "37.5");
        assert!(!code.contains("ks") && !code.contains("37"), "{code}");
        let bytes: Vec<u8> = code
            .bytes()
            .map(|c| {
                b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_"
                    .iter()
                    .position(|a| *a == c)
                    .unwrap() as u32
            })
            .collect::<Vec<u32>>()
            .chunks(4)
            .flat_map(|c| {
                let n = c.iter().enumerate().fold(0u32, |n, (i, v)| n | v << (18 - 6 * i));
                (0..c.len() - 1).map(move |i| (n >> (16 - 8 * i)) as u8)
            })
            .collect();
        let plain: String = bytes.iter().zip(MYSTERY_MASK.iter().cycle()).map(|(b, m)| (b ^ m) as char).collect();
        assert_eq!(plain, "ks=37.5");
    }
}
