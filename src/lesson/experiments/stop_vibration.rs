//! Experiment 2: how long the motion must take for the vibration after the stop to stay
//! small, and the law it follows.

use super::DURATIONS;
use crate::lesson::measure::{Measure as M, Round::*};
use crate::lesson::quote::{plain, quote, quoted, ratio, slope};
use crate::lesson::{raised, Experiment, Notes};

/// How long must the motion take?
pub const EXPERIMENT: Experiment = Experiment {
    id: "stop-vibration",
    title: "How long must the motion take?",
    question: "When the arm stops, the beam keeps vibrating. How long must the motion take for this residual vibration to stay small?",
    view: "flexible",
    settings: &[("dwell", "1")],
    entries: &[],
    lock: &["dwell", "ei2", "joint_profile"],
    hide: &[],
    ranges: &[("duration", "0.5", "10")],
    mystery: None,
    controls: &["duration"],
    asks: &["residual_vibration"],
    readings: &["T = 0.5 s", "T = 1 s", "T = 2 s", "T = 5 s"],
    predict: "The beam's first mode vibrates several times a second. If the motion takes 1 s instead of 5 s, how much larger do you expect the vibration after the stop to be: five times, a hundred times, more?",
    run: "The shaded part of the time plots is a 1 s hold after the motion. Set \"Duration T\" to 0.5, 1, 2 and 5 s and read \"Residual vibration\" each time; watch the deflection at mid-span in the hold.",
    explain: "Why does a slower motion leave so much less vibration? Compare the duration with the period of the first mode.",
    notes: Notes {
        level: "Second- or third-year undergraduate (vibrations).",
        prerequisites: "The undamped oscillator: natural frequency and period, free vibration, the static response to a slowly applied load; logarithms, to read a power law off two readings.",
        minutes: 10,
        goals: &[
            "Measure the residual vibration at four durations and show from them that it falls about as 1/T³ (eight times less for twice the duration).",
            "Explain the fall with the oscillator: a load that changes slowly against the first mode's period leaves the beam almost at rest, and what is left comes from the step of the profile's jerk at the stop.",
            "Point to the stop's impulsive torque on the torque charts and say why the model needs it.",
        ],
        predict: quoted(
            "Most students say five times (the ratio of the durations) or 25 times (accelerations scale as 1/T²). The page gives {} times from T = 5 s to 1 s, close to 5³ = 125: the vibration left falls about as 1/T³.",
            &[ratio(&[], &[("duration", "1")], M::ResidualVibration, Sig(3), "107")],
        ),
        run: quoted(
            "With T = 0.5 s the beam vibrates by {} after the stop, with T = 1 s by {}, with T = 2 s by {} and with T = 5 s by {}. Halving T from 2 s to 1 s multiplies it by {}, from 1 s to 0.5 s by {}. A least-squares fit of log(residual vibration) against log(T) over the 21 durations T = 1, 1.2, ..., 5 s (each with the 1 s hold) has the slope {}: the vibration left is about proportional to 1/T³. In the hold the deflection at mid-span swings about the bent shape the held contact force imposes.",
            &[
                quote(&[("duration", "0.5")], M::ResidualVibration, Sig(3), "4.07"),
                quote(&[("duration", "1")], M::ResidualVibration, Sig(3), "0.470"),
                quote(&[("duration", "2")], M::ResidualVibration, Sig(3), "0.0655"),
                quote(&[], M::ResidualVibration, Sig(3), "0.00438"),
                ratio(&[("duration", "2")], &[("duration", "1")], M::ResidualVibration, Sig(3), "7.18"),
                ratio(&[("duration", "1")], &[("duration", "0.5")], M::ResidualVibration, Sig(3), "8.65"),
                slope(&[], M::ResidualVibration, DURATIONS, Fixed(2), "-2.99"),
            ],
        ),
        explain: quoted(
            "The first mode's frequency is {}, a period of {}: a 5 s motion spans {} of its periods, a 0.5 s motion {}. Each mode is an oscillator ζ̈ + ω² ζ = N(t) driven by the motion's accelerations (docs/model.md §6). A load that changes slowly against the period is followed quasi-statically, ζ ≈ N/ω², and when it stops smoothly the mode is left at rest. What the mode cannot follow is a sudden change, and the sine profile has one at the stop: its velocity and acceleration reach zero smoothly, but its jerk steps from 4π² Δθ/T³ to zero (docs/model.md §4). The modal load follows the accelerations, so its rate follows the jerk. A quasi-static follower has the velocity Ṅ/ω²; when the load's rate steps by J, that velocity is suddenly wrong by J/ω², and the mode swings freely with the amplitude J/ω³. Since the jerk's step, and with it J, is proportional to 1/T³, so is the vibration left. The same step needs an impulsive torque at the stop, the spike the torque charts mark there (docs/model.md §6.1): its area is {} in τ2 at T = 0.5 s and {} at T = 1 s, falling as 1/T³ too. No motor gives an impulse: that is one more reason to plan motions that stop smoothly (experiment 3).",
            &[
                quote(&[], M::FirstFrequency, Sig(3), "8.41"),
                quote(&[], M::FirstPeriod, Sig(2), "0.12"),
                quote(&[], M::PeriodsInMotion, Sig(2), "42"),
                quote(&[("duration", "0.5")], M::PeriodsInMotion, Sig(2), "4.2"),
                quote(&[("duration", "0.5")], M::StopImpulse, Sig(3), "-0.101"),
                quote(&[("duration", "1")], M::StopImpulse, Sig(3), "-0.0125"),
            ],
        ),
        misconceptions: &[
            quoted(
                "\"Five times faster, five times more vibration.\" From T = 5 s to 1 s the vibration grows {} times: a power law, T⁻³, not a proportion.",
                &[ratio(&[], &[("duration", "1")], M::ResidualVibration, Sig(3), "107")],
            ),
            plain(
                "\"The spike at the stop is a numerical error.\" It is the impulsive torque the model needs to stop exactly as planned where the jerk steps: its height grows as the time step shrinks while its area stays (docs/model.md §6.1), which is why no peak figure includes it.",
            ),
            plain(
                "\"A smooth-looking profile stops the beam dead.\" The sine profile's velocity and acceleration are smooth, but its jerk steps at both ends, and that step is what sets the vibration left.",
            ),
        ],
        marking: &[
            "Four readings with units, and at least one ratio of readings for a ratio of durations (about 8 for twice the duration).",
            "The law stated: about 1/T³, from two readings or a log-log plot.",
            "The duration compared with the period of the first mode: quasi-static following when the motion spans many periods.",
            "The step of the jerk at the stop named as what leaves the vibration, and the spike at the stop identified as the impulsive torque it needs.",
            "The modes-not-converged warning at T = 0.5 and 1 s read correctly: it concerns the torques, not the residual vibration.",
        ],
        raised: &[
            raised(&[("duration", "0.5")], &["modes_not_converged"]),
            raised(&[("duration", "1")], &["modes_not_converged"]),
            raised(&[("duration", "2")], &[]),
            raised(&[("duration", "5")], &[]),
        ],
        warnings: quoted(
            "At T = 0.5 s and 1 s the page warns that the modes have not converged: the torques change by {} and {} when the highest of the 3 modes is dropped, more than the 1 % it allows. A fast motion excites the higher modes, and the torques carry their slope accelerations (docs/model.md §10.4). The residual vibration is a displacement and does converge: with 6 modes it is {} at T = 0.5 s and {} at T = 1 s, the same to three digits as with 3. So the readings of this experiment stand; a full answer says that the warning concerns the torques.",
            &[
                quote(&[("duration", "0.5")], M::ModeChange, Sig(3), "3.63"),
                quote(&[("duration", "1")], M::ModeChange, Sig(3), "1.95"),
                quote(&[("duration", "0.5"), ("modes", "6")], M::ResidualVibration, Sig(3), "4.07"),
                quote(&[("duration", "1"), ("modes", "6")], M::ResidualVibration, Sig(3), "0.470"),
            ],
        ),
    },
};
