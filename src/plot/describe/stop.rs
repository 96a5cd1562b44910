//! The stop's impulse in words (docs/model.md §6.1), one sentence that the page's
//! figures, the torque charts' descriptions and their tables' captions all say: what
//! steps at the stop, the area of the impulsive torque the model needs there, and that
//! its height is no peak of the motion.

use super::words::Text;
use crate::model::stop::{Stop, StopStep};
use crate::model::Results;
use crate::plot::Variant;

/// What the sentence says of the impulse's height.
const NO_PEAK: &str = "its height grows as the time step shrinks and is no peak of the motion";

/// Writes the stop's sentence of a run with a hold: "At the stop the profile's jerk
/// steps: the model needs an impulsive torque there, about -0.101 N m s in tau2; its
/// height grows as the time step shrinks and is no peak of the motion." (for the
/// doublet of a step in acceleration, "a pair of opposite impulsive torques there,
/// together about", its net area), or that nothing steps. `false`, and nothing
/// written, for a run without a hold.
pub fn write_stop(t: &mut Text, r: &Results) -> bool {
    write_stops(t, &[("", r)])
}

/// The stop's sentence of a run ([`write_stop`]), `None` without a hold.
pub fn stop_sentence(r: &Results) -> Option<String> {
    let mut t = Text::default();
    write_stop(&mut t, r).then(|| t.into_string())
}

/// Writes the stop's sentence of a comparison with a hold: "At the stop, where a
/// profile's jerk or acceleration (or the surface's turning rate) steps, the model needs
/// an impulsive torque: about -0.0996 N m s (sine) and -0.151 N m s (polynomial) in tau2,
/// none for septic; its height ..." (where no variant needs one, that nothing steps).
/// `false`, and nothing written, without a hold.
pub fn write_compare_stop(t: &mut Text, runs: &[Variant]) -> bool {
    write_stops(t, runs)
}

/// The sentence of [`write_stop`] for one run (named ""), of [`write_compare_stop`] for
/// several.
fn write_stops(t: &mut Text, runs: &[Variant]) -> bool {
    let mut with: Vec<(&str, f64)> = Vec::new();
    let mut without: Vec<&str> = Vec::new();
    let mut step = None;
    for (name, r) in runs {
        let Some(stop) = Stop::of(r) else { return false };
        match stop.impulse(&r.tau2) {
            Some(area) => {
                with.push((name, area));
                step = stop.step;
            }
            None => without.push(name),
        }
    }
    t.s("At the stop ");
    match step {
        None => {
            t.s("neither the profile's acceleration nor its jerk steps: the torques need no impulse there.");
            return true;
        }
        Some(step) if runs.len() == 1 => {
            t.s(step.what()).s(" steps: the model needs ");
            t.s(if step == StopStep::Acceleration {
                "a pair of opposite impulsive torques there, together about "
            } else {
                "an impulsive torque there, about "
            });
        }
        Some(_) => {
            t.s("the profile's jerk or acceleration (or the surface's turning rate) steps: ");
            t.s("the model needs an impulsive torque there, about ");
        }
    }
    for (i, (name, area)) in with.iter().enumerate() {
        t.item(i, with.len()).n(*area, "N m s");
        if !name.is_empty() {
            t.s(" (").s(name).s(")");
        }
    }
    t.s(" in tau2");
    for (i, name) in without.iter().enumerate() {
        t.s(if i == 0 { ", none for " } else { "" }).item(i, without.len()).s(name);
    }
    t.s("; ").s(NO_PEAK).s(".");
    true
}
