//! docs/teaching.md, written from the experiments and the paper's figures (a test
//! keeps the checked-in file equal to this rendering), and the paper's table that
//! docs/model.md §9 holds too.

use super::paper::{preset_link, NUMBERING_NOTE, PAPER_FIGURES, PAPER_IMAGES_NOTE};
use super::{Experiment, EXPERIMENTS};
use crate::model::spec;

/// Where the documents (docs/*.md, rendered into dist/docs/) find the page.
const PAGE: &str = "../index.html";

/// The label of a parameter key for a reader: its table label.
fn label(key: &str) -> String {
    spec::find(key).map_or_else(|| format!("`{key}`"), |s| format!("{} (`{key}`)", s.label))
}

fn labels(keys: &[&str]) -> String {
    keys.iter().map(|k| label(k)).collect::<Vec<_>>().join(", ")
}

/// The paper's figures as a markdown table: figure, caption, the presets as links,
/// and what you should see.
pub fn paper_table() -> String {
    let mut out = String::from("| Figure | Paper's caption | Preset | What you should see |\n|---|---|---|---|\n");
    for f in &PAPER_FIGURES {
        let cases = f.cases();
        let links: Vec<String> = cases
            .iter()
            .map(|p| {
                let hash = preset_link(p);
                let href = if hash.is_empty() { PAGE.to_string() } else { format!("{PAGE}#{hash}") };
                format!("[Fig. {}{}]({href})", p.figure, p.panel)
            })
            .collect();
        let captions: Vec<String> = cases.iter().map(|p| p.caption.to_string()).collect();
        out.push_str(&format!(
            "| {} | {} | {} | {} |\n",
            f.figure,
            captions.join("; "),
            links.join(", "),
            f.see_text().replace('|', "\\|")
        ));
    }
    out
}

/// One experiment's section.
fn experiment_section(n: usize, e: &Experiment) -> String {
    let mut fixed = Vec::new();
    if !e.lock.is_empty() {
        fixed.push(format!("Locked: {}.", labels(e.lock)));
    }
    if !e.hide.is_empty() {
        fixed.push(format!("Hidden: {}.", labels(e.hide)));
    }
    for (key, from, to) in e.ranges {
        let unit = spec::find(key).and_then(|s| s.control()).map_or("", |c| c.unit);
        let unit = if unit.is_empty() { String::new() } else { format!(" {unit}") };
        fixed.push(format!("Range: {} from {from} to {to}{unit}.", label(key)));
    }
    if let Some((key, _)) = e.mystery {
        fixed.push(format!("Mystery: {}.", label(key)));
    }
    let setup = fixed.iter().map(|f| format!(" {f}")).collect::<String>();
    format!(
        "### {n}. {}\n\n**Question.** {}\n\n**Open it:** [{}]({PAGE}#{}).{setup}\n\n**Predict.** {}\n\n**Run.** {}\n\n\
**Explain.** {}\n\n**What you should see** (for the teacher). {}\n\n",
        e.title,
        e.question,
        e.title.to_lowercase(),
        e.link(),
        e.predict,
        e.run,
        e.explain,
        e.see_text()
    )
}

const INTRO: &str = "# Teaching with flexarm

A lesson in one link: the page's link holds the whole setup (the parameters, the view,
and which controls a class may move), so a teacher hands out one link, or a worksheet
with the link as text and as a QR code, and every student opens the same experiment.

This file is written from `src/lesson/` (the experiments and the paper's figures);
`cargo test --test lesson -- --ignored write_teaching` writes it again, and
`tests/lesson.rs` recomputes every figure it quotes with the solver.

## Using it in class

- **Experiments**: the menu beside \"Paper case\" opens each experiment below: its
  question and prompts above the plots, and a **Print worksheet** button that prints
  one or two A4 pages (title, question, prompts with space for the answers, the link as
  text and as a QR code, the current plots). The browser's own print gives the same
  pages.
- **Customise for class** (beside \"Copy link\") writes a link of the page as it is,
  with the teacher's choices: which views show and which opens first; for each control
  shown, locked (its value shown, but not movable by mouse, keyboard or the link) or
  hidden; narrower slider ranges (within each parameter's own limits); a mystery
  parameter; whether the page starts playing; the projector theme; and the embedded
  mode with its `<iframe>` snippet. It previews the link as it changes.
- **Locks stay**: a student's Copy link carries the same locks, Reset goes back to the
  lesson's start (not to the page's defaults), and presets, the sweep's click and a link
  edited by hand leave locked and hidden values as they are (an edited entry for them is
  listed in the notice). \"Open the page without the lesson\" leaves the lesson.
- **The mystery parameter** is used by the solver but shown nowhere: not by its
  control, in the readouts, chart captions, exports (CSV and JSON leave it out and say
  so), the About panel or the notice; it cannot be swept. Students infer it from the
  plots. Its value is **obscured, not secret**: the link carries it XOR-ed with a fixed
  pattern in base64url, so reading the URL does not give it away at a glance, but anyone
  who decodes it, or reads this page's source, finds it. Use it for exercises, not for
  marked tests.
- **Projector**: `theme=projector` gives high contrast, chart lines at least 3 px
  and text at least 1.25 times larger.
- **Embedding** in a course site (Moodle, Canvas): `embed=1` leaves out the header and
  footer, fits an 800 x 500 frame and opens links in a new tab.
- **The offline file** (`flexarm-offline.html`, one file that opens from disk) loses
  the link's `#...` when it is sent by mail or messenger: paste the link, or just the
  part after `#`, into its **Open a link** field.

## The link's entries for a lesson

| entry | example | what it does |
|---|---|---|
| `view` | `view=flexible` | the view opened first |
| `views` | `views=paper,flexible` | the tabs shown (the others are not) |
| `lock` | `lock=ks,ei2` | controls shown but fixed |
| `hide` | `hide=modes,steps` | controls not shown (and fixed) |
| `range.KEY` | `range.ks=5,20` | a narrower slider, in the control's unit, within the parameter's limits |
| `mystery` | `mystery=DQ...` | a hidden parameter and its value, scrambled |
| `play` | `play=1` | start playing (`t` is the time it starts from) |
| `theme` | `theme=projector` | high contrast for a projector |
| `embed` | `embed=1` | no header or footer, for an iframe |
| `exp` | `exp=modes` | the experiment whose question and prompts the page shows |

An entry the page cannot use (an unknown view or key, a range outside the parameter's
limits) is listed in the notice at the top of the page; the rest of the link is used.

## Experiments

";

/// docs/teaching.md: how to use lessons, each experiment, and the paper's figures.
pub fn teaching_markdown() -> String {
    let mut out = String::from(INTRO);
    for (i, e) in EXPERIMENTS.iter().enumerate() {
        out.push_str(&experiment_section(i + 1, e));
    }
    out.push_str("## The paper's figures\n\n");
    out.push_str(&format!("{PAPER_IMAGES_NOTE}\n\n"));
    out.push_str(&paper_table());
    out.push_str(&format!("\n{NUMBERING_NOTE}\n"));
    out
}
