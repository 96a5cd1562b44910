//! The experiments: each a question, a link that sets it up (state, locks, view), the
//! predict / run / explain prompts a class sees, and the teacher's notes (goals, worked
//! answers, misconceptions, marking, the warnings its settings raise), with every figure
//! the notes quote written as the computation that gives it. One module per experiment.

mod contact_force;
mod flexible_effect;
mod joint_profile;
mod modes;
mod mystery_stiffness;
mod paper_torques;
mod rigid_miss;
mod stop_vibration;

use super::Experiment;

/// Every experiment, in the order of the menu and of docs/teaching.md.
pub const EXPERIMENTS: [Experiment; 8] = [
    flexible_effect::EXPERIMENT,
    stop_vibration::EXPERIMENT,
    joint_profile::EXPERIMENT,
    paper_torques::EXPERIMENT,
    rigid_miss::EXPERIMENT,
    contact_force::EXPERIMENT,
    modes::EXPERIMENT,
    mystery_stiffness::EXPERIMENT,
];

/// The durations the scaling laws are fitted over (`duration`, s): 1 to 5 s in steps of
/// 0.2 s, 21 runs, each with the experiment's 1 s hold.
pub const DURATIONS: (&str, &[&str]) = (
    "duration",
    &[
        "1", "1.2", "1.4", "1.6", "1.8", "2", "2.2", "2.4", "2.6", "2.8", "3", "3.2", "3.4", "3.6", "3.8", "4", "4.2",
        "4.4", "4.6", "4.8", "5",
    ],
);

/// Six of them, 1, 1.5, 2, 3, 4 and 5 s: a fit over few durations, to show its scatter.
pub const SIX_DURATIONS: (&str, &[&str]) = ("duration", &["1", "1.5", "2", "3", "4", "5"]);
