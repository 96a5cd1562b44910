//! The lesson plans of docs/teaching.md (a 50-minute lab of three experiments and a
//! 15-minute lecture demonstration) and the pre- and post-questions that check the
//! experiments' learning goals, each answer's figures quoted off the default run with
//! the quote's settings on top.

use super::measure::{Measure as M, Round::*};
use super::quote::{plain, quote, quoted, ratio, ratio_range, slope, Quoted};
use super::Setting;

/// The durations the vibration law is fitted over, as the experiments fit it.
use super::experiments::DURATIONS;

/// One step of a lesson plan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    /// How long it takes, minutes.
    pub minutes: u32,
    /// Who works: the teacher at the projector, pairs, each student, the class.
    pub who: &'static str,
    /// What happens.
    pub what: Quoted,
    /// The experiment it runs (its id), whose notes give its time, if any.
    pub experiment: Option<&'static str>,
    /// What the projector or the class opens: an experiment's id ("" for the page at its
    /// defaults) and link entries added to it.
    pub open: Option<(&'static str, &'static str)>,
}

/// A lesson plan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plan {
    /// Its heading.
    pub title: &'static str,
    /// Its length, minutes (the steps add up to it).
    pub minutes: u32,
    /// What it is for and what it needs.
    pub summary: &'static str,
    /// Its steps, in order.
    pub steps: &'static [Step],
}

const fn step(minutes: u32, who: &'static str, what: Quoted) -> Step {
    Step { minutes, who, what, experiment: None, open: None }
}

const PROJECTOR: &str = "theme=projector";

/// A 50-minute lab: experiments 2, 3 and 5 in pairs.
pub const LAB: Plan = Plan {
    title: "A 50-minute lab: the flexible link in motion",
    minutes: 50,
    summary: "For a class in pairs at laptops (one per pair), with the teacher's screen on a projector; the worksheets of experiments 2, 3 and 5 printed (Print worksheet) or their links handed out. The three experiments build on each other: how the vibration left falls with the duration, which profile leaves least and why, and what the beam does to the torques a controller needs.",
    steps: &[
        step(4, "each student", plain("The five pre-questions below, on paper, without the page: they bring back the oscillator and the spring the lab rests on, and commit each student to a prediction.")),
        Step {
            minutes: 5,
            who: "the teacher, at the projector",
            what: quoted(
                "Open the page at its defaults in the projector theme. In the Paper view press Play: the arm moves for 5 s, the surface turns under its tip, and the contact force rises to {}. Point at the dashed rigid torques beside the solid flexible ones. Open the Flexible effect tab and set \"Hold after the motion\" to 1 s: the shaded hold, the deflection at mid-span swinging in it, and the figure \"Residual vibration\". Show the Experiments menu and where each experiment's prompts and Print worksheet are.",
                &[quote(&[], M::FnAtEnd, Sig(3), "1.64")],
            ),
            experiment: None,
            open: Some(("", PROJECTOR)),
        },
        Step {
            minutes: 10,
            who: "pairs",
            what: plain("Experiment 2, \"How long must the motion take?\": predict, then read the residual vibration at four durations and work out how it scales."),
            experiment: Some("stop-vibration"),
            open: Some(("stop-vibration", "")),
        },
        Step {
            minutes: 15,
            who: "pairs",
            what: plain("Experiment 3, \"Which joint profile excites the beam least?\": the four profiles compared at 1 s and 2 s. Stop the class for one minute when most pairs have the 1 s readings and ask who predicted the septic; let them find the change of places at 2 s themselves."),
            experiment: Some("joint-profile"),
            open: Some(("joint-profile", "")),
        },
        Step {
            minutes: 10,
            who: "pairs",
            what: plain("Experiment 5, \"How far do the rigid torques miss?\": the replay of the rigid torques, with a lighter hub and a stiffer beam."),
            experiment: Some("rigid-miss"),
            open: Some(("rigid-miss", "")),
        },
        step(
            6,
            "the class, led by the teacher",
            quoted(
                "Collect on the board each pair's ratio for twice the duration (about 8) and the class's ranking of the profiles at 1 s and 2 s. Ask: why does the ranking change? (A step in jerk leaves a vibration that falls as 1/T³, a step in acceleration as 1/T².) Why does a torque error of about one per cent move the tip by {}? (It is open loop, and it is the torque the hub needs to follow the beam's root.) Close with the septic profile's trade-off and hand out the post-questions as the exit ticket or for the next class.",
                &[quote(&[("replay", "rigid")], M::ReplayTipError, Sig(3), "10.6")],
            ),
        ),
    ],
};

/// A 15-minute demonstration in a lecture.
pub const DEMO: Plan = Plan {
    title: "A 15-minute lecture demonstration",
    minutes: 15,
    summary: "For a lecture hall: the teacher alone at the projector, in the projector theme; the class predicts by a show of hands before each reading.",
    steps: &[
        Step {
            minutes: 3,
            who: "the teacher",
            what: quoted(
                "The page at its defaults, Paper view, Play: the arm, the turning surface and the contact force rising to {}. Ask where the tip is at the end: {} inside the surface, since the contact is a soft spring (experiment 6).",
                &[quote(&[], M::FnAtEnd, Sig(3), "1.64"), quote(&[], M::PeakPenetration, Sig(3), "164")],
            ),
            experiment: None,
            open: Some(("", PROJECTOR)),
        },
        Step {
            minutes: 5,
            who: "the teacher, the class predicting",
            what: quoted(
                "Experiment 2: with a 1 s hold, ask how much more vibration a motion five times faster leaves (five, 25 or a hundred times?), then set T = 5, 2 and 1 s: {}, {} and {}. The answer, about 1/T³, and its cause, the step of the jerk at the stop.",
                &[
                    quote(&[("dwell", "1")], M::ResidualVibration, Sig(3), "0.00438"),
                    quote(&[("dwell", "1"), ("duration", "2")], M::ResidualVibration, Sig(3), "0.0655"),
                    quote(&[("dwell", "1"), ("duration", "1")], M::ResidualVibration, Sig(3), "0.470"),
                ],
            ),
            experiment: None,
            open: Some(("stop-vibration", PROJECTOR)),
        },
        Step {
            minutes: 5,
            who: "the teacher, the class predicting",
            what: quoted(
                "Experiment 4: ask whether the paper's printed torques would keep the tip on the surface. Replayed, the arm leaves the plan at t = {}; switch to the consistent formulation and the tip stays within {}. One sentence on why: the printed contact torque has the spring's sign reversed.",
                &[
                    quote(&[("formulation", "paper"), ("replay", "flexible")], M::ReplayStoppedAt, Fixed(2), "1.21"),
                    quote(&[("replay", "flexible")], M::ReplayTipError, Sig(3), "0.00846"),
                ],
            ),
            experiment: None,
            open: Some(("paper-torques", PROJECTOR)),
        },
        step(2, "the class", plain("Post-question 1 below, answered by a show of hands or on a slip of paper; the links to the experiments for those who want to try at home.")),
    ],
};

/// A question with its answer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Question {
    /// The question.
    pub question: Quoted,
    /// The answer, for the teacher.
    pub answer: Quoted,
    /// The experiment whose goals it checks (its id).
    pub checks: &'static str,
}

const fn ask(checks: &'static str, question: Quoted, answer: Quoted) -> Question {
    Question { question, answer, checks }
}

const HOLD: &[Setting] = &[("dwell", "1")];

/// Before the lab: the prerequisites, and a prediction each.
pub const PRE: [Question; 5] = [
    ask(
        "flexible-effect",
        plain("A cantilever bends by 10 mm under a load at its end. By how much does it bend under the same load if its flexural rigidity EI is halved?"),
        plain("20 mm: a statically loaded Euler-Bernoulli beam bends in proportion to 1/EI."),
    ),
    ask(
        "stop-vibration",
        plain("A mass on a spring, with a natural frequency of 8 Hz, is pushed by a force that rises smoothly from zero to its final value over 5 s and then stays constant. What does the mass do after the 5 s? And if the force rose in 0.05 s?"),
        plain("Over 5 s (40 periods) it follows the force quasi-statically and is left almost at rest at the new static position. Over 0.05 s (less than half a period) it cannot follow: it overshoots and keeps vibrating about the new position with an amplitude comparable to the static displacement."),
    ),
    ask(
        "joint-profile",
        plain("A joint turns from rest to rest along P(σ) = σ − sin(2πσ)/(2π), σ = t/T. Which of its velocity, acceleration and jerk are zero at the start and at the end?"),
        plain("Velocity and acceleration are zero at both ends (P′ = 1 − cos 2πσ, P″ = 2π sin 2πσ); the jerk is not: P‴ = 4π² cos 2πσ is 4π² at both ends, so the jerk steps when the motion starts and stops."),
    ),
    ask(
        "rigid-miss",
        plain("What is the difference between inverse dynamics and forward dynamics? Which of the two does a controller that computes its torques in advance use, and what happens if its model is slightly wrong?"),
        plain("Inverse dynamics computes the torques that produce a given motion; forward dynamics computes the motion that given torques produce. A controller computing its torques in advance uses inverse dynamics and applies them open loop: an error in its model is not corrected, so the motion drifts from the plan."),
    ),
    ask(
        "contact-force",
        plain("A linear spring of stiffness 10 N/m pushes with 1.64 N. How far is it compressed?"),
        plain("1.64 N / 10 N/m = 0.164 m, that is 164 mm: a spring this soft has to be pressed a long way for a small force."),
    ),
];

/// After the lab: the experiments' goals.
pub const POST: [Question; 5] = [
    ask(
        "stop-vibration",
        quoted(
            "With the sine profile and a 1 s hold, a 1 s motion leaves the beam vibrating by {}. Estimate the vibration a 2 s motion leaves, and say why.",
            &[quote(&[("dwell", "1"), ("duration", "1")], M::ResidualVibration, Sig(3), "0.470")],
        ),
        quoted(
            "About an eighth of it: the vibration left falls as 1/T³ (the fitted exponent is {}), because the jerk, which steps at the stop, scales as 1/T³. The page gives {}.",
            &[
                slope(HOLD, M::ResidualVibration, DURATIONS, Fixed(2), "-2.99"),
                quote(&[("dwell", "1"), ("duration", "2")], M::ResidualVibration, Sig(3), "0.0655"),
            ],
        ),
    ),
    ask(
        "joint-profile",
        plain("Why does the polynomial (minimum-jerk) profile leave more vibration than the sine profile after the same motion, and about how much more?"),
        quoted(
            "Both stop with a step in jerk, and the vibration left is proportional to that step: 60 Δθ/T³ for the polynomial against 4π² Δθ/T³ for the sine, a ratio of 1.52. The page gives {} to {} times over T = 1 to 5 s. Minimum jerk minimises the jerk squared over the motion, not the step at its ends.",
            &[
                ratio_range(&[("dwell", "1")], &[("joint_profile", "polynomial")], DURATIONS, false, M::ResidualVibration, Fixed(2), "1.44"),
                ratio_range(&[("dwell", "1")], &[("joint_profile", "polynomial")], DURATIONS, true, M::ResidualVibration, Fixed(2), "1.56"),
            ],
        ),
    ),
    ask(
        "joint-profile",
        plain("The Gaussian profile's vibration falls only as 1/T² with the duration, the sine's as 1/T³. Why, and what does it mean for a ranking of the two?"),
        quoted(
            "The Gaussian's acceleration steps at its ends (its velocity bell is lowered to zero there), one derivative lower than the sine's step in jerk, and a step in the load itself leaves a vibration of (step)/ω² instead of (step in rate)/ω³. The fitted exponent is {}. The Gaussian's vibration grows against the sine's as the motion gets longer, so it leaves less at T = 1 s ({} against {}) and more at 2 s: a ranking at one duration need not hold at another.",
            &[
                slope(&[("dwell", "1"), ("joint_profile", "gaussian")], M::ResidualVibration, DURATIONS, Fixed(2), "-2.01"),
                quote(&[("dwell", "1"), ("duration", "1"), ("joint_profile", "gaussian")], M::ResidualVibration, Sig(3), "0.342"),
                quote(&[("dwell", "1"), ("duration", "1")], M::ResidualVibration, Sig(3), "0.470"),
            ],
        ),
    ),
    ask(
        "rigid-miss",
        quoted(
            "The rigid torques differ from the flexible ones by only {} at the peak of τ2, yet driven by them the tip misses the path by {}. Why?",
            &[quote(&[], M::FlexShareTau2, Sig(3), "1.05"), quote(&[("replay", "rigid")], M::ReplayTipError, Sig(3), "10.6")],
        ),
        quoted(
            "The missing torque is the one hub 2 needs to turn with the beam's root slope, Ih2 ẅ′(0), and it is applied open loop: nothing corrects the error, which integrates twice into an error of the chord's angle, and the tip moves by l2 times that angle. The miss scales with the deflection left out ({} with EI = 5 N m²) and with the hub's inertia ({} with hub 2 at 1 I2).",
            &[
                quote(&[("replay", "rigid"), ("ei2", "5")], M::ReplayTipError, Sig(3), "5.18"),
                quote(&[("replay", "rigid"), ("hub2_factor", "1")], M::ReplayTipError, Sig(3), "1.64"),
            ],
        ),
    ),
    ask(
        "joint-profile",
        plain("What does the septic profile gain against the sine profile in a 1 s motion with a hold after it, and what does it cost?"),
        quoted(
            "It leaves {} times less vibration ({} against {}) and needs no impulsive torque at the stop, since its velocity, acceleration and jerk are all zero there. It costs a larger peak torque in the middle of the motion: {} against {} in τ2.",
            &[
                ratio(&[("dwell", "1"), ("duration", "1"), ("joint_profile", "septic")], &[("joint_profile", "sine")], M::ResidualVibration, Sig(3), "6.75"),
                quote(&[("dwell", "1"), ("duration", "1"), ("joint_profile", "septic")], M::ResidualVibration, Sig(3), "0.0697"),
                quote(&[("dwell", "1"), ("duration", "1")], M::ResidualVibration, Sig(3), "0.470"),
                quote(&[("dwell", "1"), ("duration", "1"), ("joint_profile", "septic")], M::PeakTau2, Sig(3), "1.76"),
                quote(&[("dwell", "1"), ("duration", "1")], M::PeakTau2, Sig(3), "1.11"),
            ],
        ),
    ),
];

/// Every text of the plans and the questions that quotes figures (all off the defaults).
pub fn texts() -> Vec<Quoted> {
    let steps = LAB.steps.iter().chain(DEMO.steps).map(|s| s.what);
    let questions = PRE.iter().chain(&POST).flat_map(|q| [q.question, q.answer]);
    steps.chain(questions).collect()
}
