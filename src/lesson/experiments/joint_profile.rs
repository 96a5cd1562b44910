//! Experiment 3: which joint profile leaves the beam vibrating least, the laws the
//! vibration follows for each, and what the septic profile's gentle ends cost.

use super::{DURATIONS, SIX_DURATIONS};
use crate::lesson::measure::{Measure as M, Round::*};
use crate::lesson::quote::{quote, quoted, ratio, ratio_range, slope};
use crate::lesson::{raised, Experiment, Notes, Setting};

const SINE: &[Setting] = &[("joint_profile", "sine")];
const POLYNOMIAL: &[Setting] = &[("joint_profile", "polynomial")];
const GAUSSIAN: &[Setting] = &[("joint_profile", "gaussian")];
const SEPTIC: &[Setting] = &[("joint_profile", "septic")];

/// Which joint profile excites the beam least?
pub const EXPERIMENT: Experiment = Experiment {
    id: "joint-profile",
    title: "Which joint profile excites the beam least?",
    question: "The arm can follow a sine (cycloidal), a polynomial (quintic), a Gaussian velocity or a septic profile between the same two points in the same time. Which one leaves the beam vibrating least?",
    view: "compare",
    settings: &[("duration", "1"), ("dwell", "1")],
    entries: &[("compare", "joint_profile")],
    lock: &["dwell"],
    hide: &[],
    ranges: &[("duration", "0.5", "5")],
    mystery: None,
    controls: &["duration"],
    asks: &["residual_vibration", "peak_abs_tau1", "peak_abs_tau2"],
    readings: &["sine, T = 1 s", "polynomial, T = 1 s", "gaussian, T = 1 s", "septic, T = 1 s", "sine, T = 2 s", "polynomial, T = 2 s", "gaussian, T = 2 s", "septic, T = 2 s"],
    predict: "Sketch the four velocity profiles. Which has the gentlest start and stop, and which do you expect to leave the least vibration after the stop?",
    run: "The compare view runs the four joint profiles of a 1 s motion with a 1 s hold. Read the \"residual vibration\" column and the peak torques |tau1| and |tau2|, and look at the torques at the stop and the deflection in the hold. Then set \"Duration T\" to 2 s and read them again.",
    explain: "What feature of a profile decides how much vibration it leaves: its peak acceleration, or how abruptly its acceleration starts and stops? What does the septic profile do at its ends that the others do not?",
    notes: Notes {
        level: "Third-year undergraduate (vibrations, robot trajectory planning).",
        prerequisites: "Rest-to-rest motion profiles and their derivatives (velocity, acceleration, jerk); the oscillator's response to a step in its load or its load's rate (experiment 2).",
        minutes: 15,
        goals: &[
            "Rank the four profiles by the vibration they leave at T = 1 s and at 2 s, and explain why the sine and the Gaussian change places.",
            "Name the first derivative of each profile that steps at the stop and tie it to the measured laws: about 1/T³ for a step in jerk, 1/T² for a step in acceleration.",
            "Weigh the septic profile's smaller vibration and missing stop impulse against its larger peak torque.",
        ],
        predict: quoted(
            "The sine and the polynomial start and stop with zero velocity and acceleration; the Gaussian's velocity is a bell lowered until it is zero at both ends, so its acceleration jumps there (docs/model.md §4); the septic's velocity, 140 σ³(1 − σ)³, starts and ends flattest, with acceleration and jerk zero. Many students pick the polynomial (it is the \"minimum jerk\" profile) or the Gaussian (it looks smooth). The septic leaves the least: {} at T = 1 s, {} times less than the sine.",
            &[
                quote(SEPTIC, M::ResidualVibration, Sig(3), "0.0697"),
                ratio(SEPTIC, SINE, M::ResidualVibration, Sig(3), "6.75"),
            ],
        ),
        run: quoted(
            "After a 1 s motion the residual vibration is {} for the sine profile, {} for the polynomial, {} for the Gaussian and {} for the septic. The peak |tau1| is {} (sine), {} (polynomial), {} (Gaussian) and {} (septic), and the peak |tau2| {}, {}, {} and {}: the profile with the smallest |tau1| leaves the most vibration. With T = 2 s the vibration is {} (sine), {} (polynomial), {} (Gaussian) and {} (septic): the sine and the Gaussian have changed places, the polynomial still leaves the most. At the stop the sine's and the polynomial's torque charts mark an impulse ({} and {} in τ2 at T = 1 s), the Gaussian's a pair of opposite ones (together {}), the septic's none.",
            &[
                quote(&[], M::ResidualVibration, Sig(3), "0.470"),
                quote(POLYNOMIAL, M::ResidualVibration, Sig(3), "0.724"),
                quote(GAUSSIAN, M::ResidualVibration, Sig(3), "0.342"),
                quote(SEPTIC, M::ResidualVibration, Sig(3), "0.0697"),
                quote(&[], M::PeakTau1, Sig(3), "3.31"),
                quote(POLYNOMIAL, M::PeakTau1, Sig(3), "3.08"),
                quote(GAUSSIAN, M::PeakTau1, Sig(3), "4.60"),
                quote(SEPTIC, M::PeakTau1, Sig(3), "3.91"),
                quote(&[], M::PeakTau2, Sig(3), "1.11"),
                quote(POLYNOMIAL, M::PeakTau2, Sig(3), "1.57"),
                quote(GAUSSIAN, M::PeakTau2, Sig(3), "1.50"),
                quote(SEPTIC, M::PeakTau2, Sig(3), "1.76"),
                quote(&[("duration", "2")], M::ResidualVibration, Sig(3), "0.0655"),
                quote(&[("duration", "2"), ("joint_profile", "polynomial")], M::ResidualVibration, Sig(3), "0.0966"),
                quote(&[("duration", "2"), ("joint_profile", "gaussian")], M::ResidualVibration, Sig(3), "0.0804"),
                quote(&[("duration", "2"), ("joint_profile", "septic")], M::ResidualVibration, Sig(3), "0.0229"),
                quote(&[], M::StopImpulse, Sig(3), "-0.0125"),
                quote(POLYNOMIAL, M::StopImpulse, Sig(3), "-0.0189"),
                quote(GAUSSIAN, M::StopImpulse, Sig(3), "-0.00195"),
            ],
        ),
        explain: quoted(
            "What decides the vibration left is the first derivative of the profile that steps at the stop, against the beam's first mode, not the size of the torques. The sine and the polynomial stop with a step in jerk, 4π² ≈ 39.5 and 60 in units of Δθ/T³ (docs/model.md §4): a step in the load's rate leaves a free vibration of about (step)/ω³ (experiment 2), so theirs falls as 1/T³. Fitted over the 21 durations T = 1, 1.2, ..., 5 s with a 1 s hold, the log-log slopes are {} (sine) and {} (polynomial), and the polynomial leaves {} to {} times the sine's vibration, about 60/4π² = 1.52. The Gaussian stops with a small step in acceleration, one derivative lower: a step in the load itself leaves about (step)/ω², so its vibration falls only as 1/T² (slope {}) and grows against the sine's as ω T: smaller at T = 1 s, larger at 2 s. That is why the ranking changes between 1 s and 2 s. The septic profile's velocity, acceleration and jerk all vanish at both ends, so the first derivative to step is the next one: its vibration falls faster (slope {}), but with much scatter, since what is left depends on how the start's and the stop's vibrations add at each duration (over the six durations 1, 1.5, 2, 3, 4, 5 s alone the fit gives {}). It leaves {} times less vibration than the sine at T = 1 s and {} times less at 5 s ({} to {} times over the 21 durations), and at the stop it needs no impulsive torque, which no motor could give (docs/model.md §6.1). The price is in the middle of the motion: to cover the same angle in the same time with gentler ends it must accelerate harder between them, so its peak |τ2| before the stop is {} against the sine's {} at T = 1 s.",
            &[
                slope(SINE, M::ResidualVibration, DURATIONS, Fixed(2), "-2.99"),
                slope(POLYNOMIAL, M::ResidualVibration, DURATIONS, Fixed(2), "-2.99"),
                ratio_range(SINE, POLYNOMIAL, DURATIONS, false, M::ResidualVibration, Fixed(2), "1.44"),
                ratio_range(SINE, POLYNOMIAL, DURATIONS, true, M::ResidualVibration, Fixed(2), "1.56"),
                slope(GAUSSIAN, M::ResidualVibration, DURATIONS, Fixed(2), "-2.01"),
                slope(SEPTIC, M::ResidualVibration, DURATIONS, Fixed(2), "-3.18"),
                slope(SEPTIC, M::ResidualVibration, SIX_DURATIONS, Fixed(2), "-2.85"),
                ratio(SEPTIC, SINE, M::ResidualVibration, Sig(3), "6.75"),
                ratio(&[("duration", "5"), ("joint_profile", "septic")], SINE, M::ResidualVibration, Sig(3), "4.16"),
                ratio_range(SEPTIC, SINE, DURATIONS, false, M::ResidualVibration, Sig(3), "1.93"),
                ratio_range(SEPTIC, SINE, DURATIONS, true, M::ResidualVibration, Sig(3), "8.34"),
                quote(SEPTIC, M::PeakTau2, Sig(3), "1.76"),
                quote(SINE, M::PeakTau2, Sig(3), "1.11"),
            ],
        ),
        misconceptions: &[
            quoted(
                "\"Minimum jerk means least vibration.\" The polynomial minimises the jerk squared over the whole motion, not the step of the jerk at its ends, which is 60 against the sine's 4π²: it leaves {} times the sine's vibration at T = 1 s.",
                &[ratio(SINE, POLYNOMIAL, M::ResidualVibration, Sig(3), "1.54")],
            ),
            quoted(
                "\"The Gaussian profile is smooth.\" Its velocity is a bell, lowered so that it is zero at both ends, so its acceleration jumps at the start and at the stop: its vibration falls only as 1/T² and the page still warns that its torques have not converged at T = 2 s (they change by {} with one mode fewer).",
                &[quote(&[("duration", "2"), ("joint_profile", "gaussian")], M::ModeChange, Sig(3), "2.60")],
            ),
            quoted(
                "\"Smaller torques, less vibration.\" The polynomial has the smallest peak |tau1| ({}) and leaves the most vibration.",
                &[quote(POLYNOMIAL, M::PeakTau1, Sig(3), "3.08")],
            ),
            quoted(
                "\"The least vibration makes the best profile.\" The septic profile needs {} times the sine's peak |τ2| at T = 1 s: a trade-off for the motor, not a free gain.",
                &[ratio(SINE, SEPTIC, M::PeakTau2, Sig(3), "1.59")],
            ),
        ],
        marking: &[
            "The eight readings of the vibration with units and the ranking at T = 1 s and at 2 s.",
            "For each profile the first derivative that steps at the stop: jerk (sine, polynomial), acceleration (Gaussian), neither (septic).",
            "The laws: about 1/T³ for a step in jerk and 1/T² for a step in acceleration, so that a ranking at one duration need not hold at another.",
            "The polynomial's larger vibration tied to its larger jerk step (60 against 4π²).",
            "The septic's trade-off: less vibration and no stop impulse for a higher peak torque.",
            "The modes-not-converged warning at T = 1 s read as concerning the torques, not the vibration.",
        ],
        raised: &[
            raised(SINE, &["modes_not_converged"]),
            raised(POLYNOMIAL, &["modes_not_converged"]),
            raised(GAUSSIAN, &["modes_not_converged"]),
            raised(SEPTIC, &["modes_not_converged"]),
            raised(&[("duration", "2")], &[]),
            raised(&[("duration", "2"), ("joint_profile", "polynomial")], &[]),
            raised(&[("duration", "2"), ("joint_profile", "gaussian")], &["modes_not_converged"]),
            raised(&[("duration", "2"), ("joint_profile", "septic")], &[]),
        ],
        warnings: quoted(
            "At T = 1 s the page warns for every profile that the modes have not converged: the torques change by {} (sine), {} (polynomial), {} (Gaussian) and {} (septic) when the highest of the 3 modes is dropped. A 1 s motion spans only about {} periods of the first mode, and the torques carry the slope accelerations of the higher modes (docs/model.md §10.4). Teach it rather than avoid it: the residual vibration, a displacement, converges (with 6 modes it is {}, {}, {} and {}), so the ranking stands, while the torques' last digit may move (with 6 modes the septic's peak |τ2| is {}). At T = 2 s only the Gaussian still warns ({}): its acceleration steps at the start, and a step excites every mode.",
            &[
                quote(SINE, M::ModeChange, Sig(3), "1.95"),
                quote(POLYNOMIAL, M::ModeChange, Sig(3), "2.70"),
                quote(GAUSSIAN, M::ModeChange, Sig(3), "9.05"),
                quote(SEPTIC, M::ModeChange, Sig(3), "4.66"),
                quote(&[], M::PeriodsInMotion, Sig(1), "8"),
                quote(&[("modes", "6")], M::ResidualVibration, Sig(3), "0.470"),
                quote(&[("modes", "6"), ("joint_profile", "polynomial")], M::ResidualVibration, Sig(3), "0.724"),
                quote(&[("modes", "6"), ("joint_profile", "gaussian")], M::ResidualVibration, Sig(3), "0.345"),
                quote(&[("modes", "6"), ("joint_profile", "septic")], M::ResidualVibration, Sig(3), "0.0697"),
                quote(&[("modes", "6"), ("joint_profile", "septic")], M::PeakTau2, Sig(3), "1.77"),
                quote(&[("duration", "2"), ("joint_profile", "gaussian")], M::ModeChange, Sig(3), "2.60"),
            ],
        ),
    },
};
