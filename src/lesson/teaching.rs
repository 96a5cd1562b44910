//! docs/teaching.md, written from the experiments, the plans and the paper's figures (a
//! test keeps the checked-in file equal to this rendering), and the paper's table that
//! docs/model.md §9 holds too.

use super::paper::{preset_link, NUMBERING_NOTE, PAPER_FIGURES, PAPER_IMAGES_NOTE};
use super::plan::{Plan, Question, DEMO, LAB, POST, PRE};
use super::room::{DEVELOPERS, ENTRIES, EXPERIMENTS_INTRO, IN_CLASS, OPENING, ROOM};
use super::{Experiment, EXPERIMENTS, MYSTERIES, NOT_MYSTERIES};
use crate::model::spec;
use crate::plot::describe::figures::FIGURES;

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

/// The link of an experiment (or, for "", of the page at its defaults) with `extra`
/// entries after its own.
fn link_to(id: &str, extra: &str) -> String {
    let hash = EXPERIMENTS.iter().find(|e| e.id == id).map_or_else(String::new, Experiment::link);
    let joined: Vec<&str> = [hash.as_str(), extra].into_iter().filter(|s| !s.is_empty()).collect();
    if joined.is_empty() {
        PAGE.to_string()
    } else {
        format!("{PAGE}#{}", joined.join("&"))
    }
}

/// The number of an experiment in the menu's order (from 1).
fn number_of(id: &str) -> usize {
    EXPERIMENTS.iter().position(|e| e.id == id).map_or(0, |i| i + 1)
}

/// A warning kind for a reader: `large_deflection` as "large deflection".
fn kind_words(kind: &str) -> String {
    kind.replace('_', " ")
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
    let notes = &e.notes;
    let list = |items: &mut dyn Iterator<Item = String>| items.map(|i| format!("- {i}\n")).collect::<String>();
    let goals: String = notes.goals.iter().enumerate().map(|(i, g)| format!("{}. {g}\n", i + 1)).collect();
    let mut rows = String::from("| setting | warnings the page lists |\n|---|---|\n");
    for (reading, raised) in e.readings.iter().zip(notes.raised) {
        let kinds: Vec<String> = raised.kinds.iter().map(|k| kind_words(k)).collect();
        let kinds = if kinds.is_empty() { "none".to_string() } else { kinds.join(", ") };
        rows.push_str(&format!("| {reading} | {kinds} |\n"));
    }
    format!(
        "### {n}. {}\n\n**Question.** {}\n\n**Open it:** [{}]({PAGE}#{}).{setup}\n\n\
**Level.** {} **Prerequisites.** {} **Time.** About {} minutes.\n\n\
**Learning goals.** After it a student can:\n\n{goals}\n\
**The prompts** (what the class sees):\n\n- **Predict.** {}\n- **Run.** {}\n- **Explain.** {}\n\n\
**Worked answers** (for the teacher only):\n\n- **Predict.** {}\n- **Run: what you should see.** {}\n\
- **Explain.** {}\n\n**Misconceptions to expect.**\n\n{}\n**Marking: a full answer contains**\n\n{}\n\
**Warnings the setup raises.**\n\n{rows}\n{}\n\n",
        e.title,
        e.question,
        e.title.to_lowercase(),
        e.link(),
        notes.level,
        notes.prerequisites,
        notes.minutes,
        e.predict,
        e.run,
        e.explain,
        notes.predict.shown(),
        notes.run.shown(),
        notes.explain.shown(),
        list(&mut notes.misconceptions.iter().map(|m| m.shown())),
        list(&mut notes.marking.iter().map(|m| m.to_string())),
        notes.warnings.shown(),
    )
}

/// A lesson plan: its summary and a table of its steps with their times.
fn plan_section(plan: &Plan) -> String {
    let mut out = format!("### {}\n\n{}\n\n| time | who | what |\n|---|---|---|\n", plan.title, plan.summary);
    let mut at = 0;
    for step in plan.steps {
        let what = step.what.shown();
        let open = step.open.map_or_else(String::new, |(id, extra)| {
            let name = if id.is_empty() { "the page".to_string() } else { format!("experiment {}", number_of(id)) };
            format!(" Open [{name}]({}).", link_to(id, extra))
        });
        out.push_str(&format!(
            "| {at} to {} min | {} | {} |\n",
            at + step.minutes,
            step.who,
            format!("{what}{open}").replace('|', "\\|")
        ));
        at += step.minutes;
    }
    out.push('\n');
    out
}

/// Numbered questions, each with its answer and the experiment whose goals it checks.
fn questions(list: &[Question]) -> String {
    list.iter()
        .enumerate()
        .map(|(i, q)| {
            format!(
                "{}. {} *Answer* (experiment {}): {}\n",
                i + 1,
                q.question.shown(),
                number_of(q.checks),
                q.answer.shown()
            )
        })
        .collect()
}

/// What each parameter that may be a mystery hides, and why the others cannot be one
/// (src/lesson/mystery.rs).
fn mystery_section() -> String {
    let mut out = String::from(
        "### What a mystery hides

A mystery parameter's value is in no text, download or sound of the page; what would give it by one formula from what the page shows is hidden too, but for the measurement the lesson is about:

| Parameter | Also hidden | Why |
|---|---|---|
",
    );
    for m in MYSTERIES {
        let hidden: Vec<String> = m
            .figures
            .iter()
            .map(|f| format!("the figures \"{}\"", FIGURES.iter().find(|(k, _, _)| k == f).map_or(*f, |(_, t, _)| *t)))
            .chain(m.json.iter().map(|k| format!("the JSON's `{k}`")))
            .chain(m.frequencies.then(|| "the vibration's period in the charts' words".to_string()))
            .collect();
        let hidden = if hidden.is_empty() { "nothing more".to_string() } else { hidden.join(", ") };
        out.push_str(&format!(
            "| {} | {hidden} | {} |
",
            label(m.key),
            m.why.replace('|', "\\|")
        ));
    }
    out.push_str(
        "
These cannot be a mystery (Customise for class does not offer them, and a link naming one is refused in its notice):

",
    );
    for (keys, why) in NOT_MYSTERIES {
        out.push_str(&format!("- {keys}: {why}.\n"));
    }
    out
}

/// docs/teaching.md: how a teacher reaches it, the lesson plans and questions, the room,
/// using lessons, what a mystery hides, each experiment, the paper's figures and how the
/// file is made.
pub fn teaching_markdown() -> String {
    let mut out = String::from(OPENING);
    out.push_str("\n## Lesson plans\n\n");
    out.push_str(&plan_section(&LAB));
    out.push_str(&plan_section(&DEMO));
    out.push_str("### Pre- and post-questions\n\n");
    out.push_str(
        "Before the lab: they check the prerequisites, and each answer is one the lab then puts to the test.\n\n",
    );
    out.push_str(&questions(&PRE));
    out.push_str("\nAfter it: each checks a learning goal of the experiment named with its answer.\n\n");
    out.push_str(&questions(&POST));
    out.push('\n');
    out.push_str(ROOM);
    out.push('\n');
    out.push_str(IN_CLASS);
    out.push('\n');
    out.push_str(&mystery_section());
    out.push('\n');
    out.push_str(ENTRIES);
    out.push('\n');
    out.push_str(EXPERIMENTS_INTRO);
    out.push('\n');
    for (i, e) in EXPERIMENTS.iter().enumerate() {
        out.push_str(&experiment_section(i + 1, e));
    }
    out.push_str("## The paper's figures\n\n");
    out.push_str(&format!("{PAPER_IMAGES_NOTE}\n\n"));
    out.push_str(&paper_table());
    out.push_str(&format!("\n{NUMBERING_NOTE}\n\n"));
    out.push_str(DEVELOPERS);
    out
}
