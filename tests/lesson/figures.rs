//! Every figure the lesson texts quote, recomputed with the solver: the experiments'
//! notes (on each experiment's link), the plans and questions (on the defaults) and the
//! paper's table (on each figure's first case), the fitted laws among them; and the
//! warnings each setting of a Run prompt raises, against the kinds the notes list.

use std::collections::HashMap;

use flexarm::lesson::{plan, Measure, Quote, Quoted, EXPERIMENTS, PAPER_FIGURES};
use flexarm::model::choice::Choice;
use flexarm::{FlexError, Params};

/// Every figure a run gives, computed once: the fits and ratios share their runs.
#[derive(Default)]
struct Runs {
    figures: HashMap<(String, Measure), f64>,
}

impl Runs {
    fn figure(&mut self, p: &Params, m: Measure) -> Result<f64, FlexError> {
        let key = (serde_json::to_string(p).expect("params serialise"), m);
        if let Some(v) = self.figures.get(&key) {
            return Ok(*v);
        }
        let v = m.of_params(p)?;
        self.figures.insert(key, v);
        Ok(v)
    }

    /// Every quote of `text` whose recomputed rounding differs from the quoted one, as
    /// messages; a text whose `{}` do not match its figures is one too.
    fn stale(&mut self, what: &str, base: &Params, text: &Quoted) -> Vec<String> {
        let mut out = Vec::new();
        if text.text.matches("{}").count() != text.figures.len() {
            out.push(format!(
                "{what}: {} placeholders for {} figures",
                text.text.matches("{}").count(),
                text.figures.len()
            ));
        }
        for (i, q) in text.figures.iter().enumerate() {
            match self.rounded(base, q) {
                Ok(got) if got == q.quoted => {}
                Ok(got) => out.push(format!(
                    "{what}, figure {i} ({:?} over {:?} with {:?}): quoted {}, computed {got}",
                    q.measure, q.over, q.with, q.quoted
                )),
                Err(e) => out.push(format!("{what}, figure {i} ({:?}): {e}", q.measure)),
            }
        }
        out
    }

    fn rounded(&mut self, base: &Params, q: &Quote) -> Result<String, FlexError> {
        Ok(q.round.text(q.value(base, &mut |p, m| self.figure(p, m))?))
    }
}

#[test]
fn every_quoted_figure_is_what_the_solver_computes() {
    let mut runs = Runs::default();
    let mut problems = Vec::new();
    for e in &EXPERIMENTS {
        let base = e.params().unwrap_or_else(|err| panic!("{}: {err}", e.id));
        let n = &e.notes;
        let parts = [("predict", n.predict), ("run", n.run), ("explain", n.explain), ("warnings", n.warnings)];
        for (part, text) in parts.into_iter().chain(n.misconceptions.iter().map(|m| ("misconception", *m))) {
            problems.extend(runs.stale(&format!("{} {part}", e.id), &base, &text));
        }
    }
    let defaults = Params::default();
    for (i, text) in plan::texts().iter().enumerate() {
        problems.extend(runs.stale(&format!("plans and questions, text {i}"), &defaults, text));
    }
    for f in &PAPER_FIGURES {
        let text = Quoted { text: f.see, figures: f.figures };
        problems.extend(runs.stale(&format!("Fig. {}", f.figure), &f.base(), &text));
    }
    assert!(problems.is_empty(), "stale figures:\n{}", problems.join("\n"));
}

#[test]
fn the_vibration_laws_are_fitted_over_at_least_six_durations_of_one_to_five_seconds() {
    use flexarm::lesson::Over;
    let mut fits = 0;
    for e in &EXPERIMENTS {
        let n = &e.notes;
        for text in [n.predict, n.run, n.explain, n.warnings].iter().chain(n.misconceptions) {
            for q in text.figures {
                if let Over::Slope { key, values } | Over::RatioRange { key, values, .. } = q.over {
                    fits += 1;
                    let v: Vec<f64> = values.iter().map(|v| v.parse().unwrap()).collect();
                    assert!(key == "duration" && v.len() >= 6, "{}: a fit over {} values of {key}", e.id, v.len());
                    assert!(v.first() == Some(&1.0) && v.last() == Some(&5.0), "{}: from 1 to 5 s: {v:?}", e.id);
                    let p = e.params().unwrap();
                    assert_eq!(p.dwell, 1.0, "{}: fitted with a 1 s hold", e.id);
                }
            }
        }
    }
    // Each of the four joint profiles' exponent, the septic's over six durations too,
    // and the ranges of two ratios.
    assert!(fits >= 9, "{fits} fitted figures");
}

#[test]
fn each_setting_of_a_run_prompt_raises_the_warnings_its_notes_list() {
    let mut wrong = Vec::new();
    for e in &EXPERIMENTS {
        assert_eq!(e.notes.raised.len(), e.readings.len(), "{}: one setting per row of readings", e.id);
        let base = e.params().unwrap();
        for (reading, raised) in e.readings.iter().zip(e.notes.raised) {
            let mut p = base.clone();
            flexarm::lesson::apply(&mut p, raised.with).unwrap_or_else(|err| panic!("{}: {err}", e.id));
            let r = flexarm::simulate(&p).unwrap_or_else(|err| panic!("{} at {reading}: {err}", e.id));
            let mut kinds: Vec<&str> = r.diagnostics.warnings.iter().map(|w| w.kind.name()).collect();
            kinds.dedup();
            if kinds != raised.kinds {
                wrong.push(format!("{} at {reading}: the page lists {kinds:?}, the notes {:?}", e.id, raised.kinds));
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}
