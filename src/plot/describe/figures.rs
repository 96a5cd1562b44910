//! The figures beside the charts, as the page lists them: each a key (what a lesson
//! asks a class to read), a term and a sentence, every number with three significant
//! digits in the unit the page shows (mm, %, N m; a value under a hundredth of its unit
//! in the unit a thousand times smaller: 4.38 µm, not 0.00 mm; [`Text::shown`]). A
//! lesson's mystery parameter hides the figures that would give it by one formula (the
//! caller names them: src/lesson/mystery.rs).

use serde::Serialize;

use super::stop::stop_sentence;
use super::text::Text;
use crate::model::choice::Choice;
use crate::model::diagnostics::MIN_HOLD_STEPS;
use crate::model::replay::STOP_DISTANCE_M;
use crate::model::stop::Stop;
use crate::model::sweep::SweepRow;
use crate::model::{Replay, Results};

/// One figure: its key, its term and its sentence.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FigureRow {
    /// What a lesson asks for (a key of [`FIGURES`]).
    pub key: &'static str,
    /// The term the page shows.
    pub term: String,
    /// The figure, in words and numbers with their units.
    pub text: String,
}

/// Every figure the page can show: its key, its term (the natural frequencies are one
/// row per mode, "Natural frequency ω1", ...) and the unit a worksheet asks for it in
/// ("" for a sentence), in the order the views list them.
pub const FIGURES: &[(&str, &str, &str)] = &[
    ("omega", "Natural frequency", "Hz"),
    ("peak_abs_tau1", "Peak |tau1|", "N m"),
    ("peak_abs_tau2", "Peak |tau2|", "N m"),
    ("peak_abs_flex_tau1", "Peak |tau1 - tau1 rigid|", "N m"),
    ("peak_abs_flex_tau2", "Peak |tau2 - tau2 rigid|", "N m"),
    ("stop", "Stop's impulse", "N m s"),
    ("hold_abs_tau2", "Hold's |tau2|", "N m"),
    ("fn_start", "Normal force at t = 0", "N"),
    ("peak_fn", "Peak normal force", "N"),
    ("residual_vibration", "Residual vibration", "mm"),
    ("mode_change", "Mode change", "%"),
    ("motor_energy", "Motor energy", "J"),
    ("max_abs_w", "Largest deflection", "mm"),
    ("foreshortening", "Foreshortening", "mm"),
    ("peak_penetration", "Peak penetration", "mm"),
    ("contact_lost", "Contact lost", "s"),
    ("replay", "Replay", "mm"),
    ("replay_force_error", "Replay force error", "%"),
];

/// The views with a list of figures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FigureView {
    /// The Paper view: frequencies, peaks, force, deflection, contact.
    Paper,
    /// The Flexible effect view: the flexible part, the hold, modes, energy.
    Flexible,
}

/// The rows being written, without the hidden keys.
struct Rows<'a> {
    rows: Vec<FigureRow>,
    hidden: &'a [&'a str],
}

impl Rows<'_> {
    /// Adds the figure `key` with its table's term, written by `write`.
    #[inline(never)]
    fn add(&mut self, key: &'static str, write: &dyn Fn(&mut Text)) {
        let term = FIGURES.iter().find(|(k, _, _)| *k == key).map_or(key, |(_, t, _)| *t);
        self.add_as(key, term.to_string(), write);
    }

    /// Adds the figure `key` under `term`.
    #[inline(never)]
    fn add_as(&mut self, key: &'static str, term: String, write: &dyn Fn(&mut Text)) {
        if self.hidden.contains(&key) {
            return;
        }
        let mut text = Text::default();
        write(&mut text);
        self.rows.push(FigureRow { key, term, text: text.into_string() });
    }
}

/// The figures of `view` for a run, without the keys in `hidden` (what a lesson's
/// mystery would be given away by) and, when `l2_hidden`, without any ratio to l2.
pub fn figures(r: &Results, view: FigureView, hidden: &[&str], l2_hidden: bool) -> Vec<FigureRow> {
    let mut out = Rows { rows: Vec::new(), hidden };
    let row = SweepRow::of(0.0, r);
    let d = &r.diagnostics;
    let of_l2 = |t: &mut Text, fraction: f64| {
        if !l2_hidden {
            t.s(" = ").percent(fraction).s(" of l2");
        }
    };
    let value = |v: Option<f64>| v.unwrap_or(f64::NAN);
    let deflection = |t: &mut Text| {
        t.s("max |w| = ").shown(d.max_abs_w, "m");
        of_l2(t, d.max_abs_w_over_l2);
    };
    let foreshortening = |t: &mut Text| {
        t.shown(d.foreshortening, "m");
        of_l2(t, d.foreshortening_over_l2);
        t.s(": an inextensible beam bent so would have a chord this much shorter, which the small-deflection model leaves out");
    };
    let stop = stop_sentence(r);
    let hold = Stop::of(r).and_then(|s| s.hold_peak(&r.tau2));
    let hold_rows = |out: &mut Rows| {
        if let Some(sentence) = &stop {
            out.add("stop", &|t| {
                t.s(sentence);
            });
        }
        if let Some(h) = hold {
            out.add("hold_abs_tau2", &|t| {
                t.s("in the hold, up to ").shown(h, "N m").s(": not converged, docs/model.md §10.4");
            });
        }
    };
    match view {
        FigureView::Paper => {
            for (k, w) in r.omega.iter().enumerate() {
                let mut term = Text::default();
                term.s("Natural frequency ω").int(k + 1);
                out.add_as("omega", term.into_string(), &|t| {
                    t.n(*w, "rad/s").s(" (").n(w / (2.0 * std::f64::consts::PI), "Hz").s(")");
                });
            }
            out.add("peak_abs_tau1", &|t| {
                t.shown(value(row.peak_abs_tau1), "N m");
            });
            out.add("peak_abs_tau2", &|t| {
                t.shown(value(row.peak_abs_tau2), "N m");
            });
            hold_rows(&mut out);
            out.add("fn_start", &|t| {
                t.shown(r.f_normal.first().copied().unwrap_or(f64::NAN), "N");
            });
            out.add("peak_fn", &|t| {
                t.shown(value(row.peak_fn), "N");
            });
            out.add("max_abs_w", &deflection);
            out.add("foreshortening", &foreshortening);
            out.add("peak_penetration", &|t| {
                t.shown(d.peak_penetration, "m").s(" into the surface spring");
            });
            out.add("contact_lost", &|t| {
                if d.contact_lost_intervals.is_empty() {
                    t.s("never");
                }
                for (i, [a, b]) in d.contact_lost_intervals.iter().enumerate() {
                    if i > 0 {
                        t.s("; ");
                    }
                    t.t(*a).s(" to ").t(*b);
                }
            });
        }
        FigureView::Flexible => {
            out.add("peak_abs_flex_tau1", &|t| {
                t.shown(value(row.peak_abs_flex_tau1), "N m");
            });
            out.add("peak_abs_flex_tau2", &|t| {
                t.shown(value(row.peak_abs_flex_tau2), "N m");
            });
            hold_rows(&mut out);
            out.add("residual_vibration", &|t| match (d.residual_vibration, d.residual_vibration_over_l2) {
                (Some(v), Some(over)) => {
                    t.shown(v, "m");
                    of_l2(t, over);
                    t.s(", in the hold");
                }
                _ => {
                    t.s("needs a hold of at least ")
                        .int(MIN_HOLD_STEPS)
                        .s(" time steps (set \"Hold after the motion\")");
                }
            });
            out.add("mode_change", &|t| match d.mode_change {
                Some(c) => {
                    t.percent(c).s(" change of the torques with one mode fewer");
                }
                None => {
                    t.s("one mode: nothing to compare");
                }
            });
            out.add("motor_energy", &|t| {
                t.shown(d.motor_energy, "J").s(" flexible, ").shown(d.motor_energy_rigid, "J").s(" rigid");
                if d.motor_energy_rigid > 0.0 {
                    let change = d.motor_energy / d.motor_energy_rigid - 1.0;
                    t.s(" (").s(if change >= 0.0 { "+" } else { "" }).percent(change).s(" against rigid)");
                }
            });
            out.add("max_abs_w", &deflection);
            out.add("foreshortening", &foreshortening);
        }
    }
    replay_rows(r, &mut out);
    out.rows
}

/// The replay's figures (docs/model.md §11) as sentences: whether the torques keep the
/// tip on the plan, and the force error; none when the run has no replay.
fn replay_rows(r: &Results, out: &mut Rows) {
    let Some(rep) = r.diagnostics.replay.as_ref().filter(|_| r.params.replay != Replay::None) else {
        return;
    };
    let torques = r.params.replay.name();
    out.add("replay", &|t| match rep.replay_stopped_at {
        None => {
            t.s("the ").s(torques).s(" torques keep the tip within ").shown(rep.replay_tip_error, "m");
            t.s(" of the plan (within this small-deflection model; an inextensible beam's chord would shorten by up to ");
            t.shown(r.diagnostics.foreshortening, "m").s(")");
        }
        Some(at) => {
            t.s("the arm leaves the plan at t = ").t(at).s(": driven by the ").s(torques);
            t.s(" torques, its tip is more than ").shown(STOP_DISTANCE_M, "m").s(" off the plan (the replay stops there)");
        }
    });
    out.add("replay_force_error", &|t| match rep.replay_force_error {
        None => {
            t.s("no normal force to compare");
        }
        Some(e) => {
            t.s("the replayed normal force differs from the computed one by at most ").percent(e).s(" of its peak");
            if rep.replay_stopped_at.is_some() {
                t.s(", up to the stop");
            }
        }
    });
}

#[cfg(test)]
mod tests {
    use super::Text;

    fn shown(x: f64, unit: &str) -> String {
        let mut t = Text::default();
        t.shown(x, unit);
        t.into_string()
    }

    #[test]
    fn figures_keep_three_digits_and_step_to_a_smaller_unit_under_a_hundredth() {
        assert_eq!(shown(0.01762, "m"), "17.6 mm");
        assert_eq!(shown(4.38e-6, "m"), "4.38 µm");
        assert_eq!(shown(0.0655e-3, "m"), "0.0655 mm");
        assert_eq!(shown(0.00351, "N m"), "3.51 mN m");
        assert_eq!(shown(0.0125, "N m"), "0.0125 N m");
        assert_eq!(shown(1.6369, "N"), "1.64 N");
        assert_eq!(shown(0.0, "m"), "0 mm");
        let mut t = Text::default();
        t.percent(0.00026);
        assert_eq!(t.into_string(), "0.0260 %");
    }
}
