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
/// together about", its net area), or that nothing steps. `false`,
/// and nothing written, for a run without a hold.
pub fn write_stop(t: &mut Text, r: &Results) -> bool {
    let Some(stop) = Stop::of(r) else { return false };
    t.s("At the stop ");
    match (stop.step, stop.impulse(&r.tau2)) {
        (Some(step), Some(area)) => {
            t.s(step.what()).s(" steps: the model needs ");
            if step == StopStep::Acceleration {
                t.s("a pair of opposite impulsive torques there, together about ");
            } else {
                t.s("an impulsive torque there, about ");
            }
            t.n(area, "N m s").s(" in tau2; ").s(NO_PEAK).s(".");
        }
        _ => {
            t.s("neither the profile's acceleration nor its jerk steps: the torques need no impulse there.");
        }
    }
    true
}

/// The stop's sentence of a run ([`write_stop`]), `None` without a hold.
pub fn stop_sentence(r: &Results) -> Option<String> {
    let mut t = Text::default();
    write_stop(&mut t, r).then(|| t.into_string())
}

/// Writes the stop's sentence of a comparison with a hold: "At the stop the profile's
/// jerk or acceleration steps: the model needs an impulsive torque there, about
/// -0.0996 (sine) and -0.151 N m s (polynomial) in tau2, none for septic; its height
/// ...". `false`, and nothing written, without a hold.
pub fn write_compare_stop(t: &mut Text, runs: &[Variant]) -> bool {
    let mut with: Vec<(&str, f64)> = Vec::new();
    let mut without: Vec<&str> = Vec::new();
    let mut steps: Vec<StopStep> = Vec::new();
    for (name, r) in runs {
        let Some(stop) = Stop::of(r) else { return false };
        match (stop.step, stop.impulse(&r.tau2)) {
            (Some(step), Some(area)) => {
                with.push((name, area));
                if !steps.contains(&step) {
                    steps.push(step);
                }
            }
            _ => without.push(name),
        }
    }
    if with.is_empty() && without.is_empty() {
        return false;
    }
    t.s("At the stop ");
    if with.is_empty() {
        t.s("neither the profile's acceleration nor its jerk steps: the torques need no impulse there.");
        return true;
    }
    steps.sort();
    // "the profile's jerk or acceleration", "the surface's turning rate".
    let profile: Vec<&str> = steps
        .iter()
        .filter_map(|s| match s {
            StopStep::Jerk => Some("jerk"),
            StopStep::Acceleration => Some("acceleration"),
            StopStep::SurfaceRate => None,
        })
        .collect();
    if !profile.is_empty() {
        t.s("the profile's ").s(&profile.join(" or "));
    }
    if steps.contains(&StopStep::SurfaceRate) {
        t.s(if profile.is_empty() { "" } else { " or " }).s(StopStep::SurfaceRate.what());
    }
    t.s(" steps: the model needs an impulsive torque there, about ");
    for (i, (name, area)) in with.iter().enumerate() {
        t.item(i, with.len());
        if i + 1 == with.len() {
            t.n(*area, "N m s");
        } else {
            t.g(*area);
        }
        t.s(" (").s(name).s(")");
    }
    t.s(" in tau2");
    if !without.is_empty() {
        t.s(", none for ");
        for (i, name) in without.iter().enumerate() {
            t.item(i, without.len()).s(name);
        }
    }
    t.s("; ").s(NO_PEAK).s(".");
    true
}
