//! Experiment 4: whether the paper's printed torques hold the arm on the surface, found
//! by replaying them in this project's forward model.

use crate::lesson::measure::{Measure as M, Round::*};
use crate::lesson::quote::{plain, quote, quoted, ratio};
use crate::lesson::{raised, Experiment, Notes};

/// Do the paper's printed torques hold the arm on the surface?
pub const EXPERIMENT: Experiment = Experiment {
    id: "paper-torques",
    title: "Do the paper's printed torques hold the arm on the surface?",
    question: "The paper prints equations for the torques. If a motor applied exactly those torques, would the tip follow the planned path along the surface?",
    view: "paper",
    settings: &[("formulation", "paper"), ("replay", "flexible")],
    entries: &[],
    lock: &["replay"],
    hide: &[],
    ranges: &[],
    mystery: None,
    controls: &["formulation"],
    asks: &["replay"],
    readings: &["formulation paper", "formulation consistent"],
    predict: "The replay drives a second model of the same arm, a forward model that this project builds on the same small-deflection assumptions (docs/model.md §11), with the computed torques and shows how far the tip strays from the plan: its verdict is relative to that model, not to a real arm. What do you expect for the paper's printed equations, and for the consistent ones?",
    run: "Read the replay's sentence and its tip-error chart with formulation \"paper\", then switch \"Formulation\" to \"consistent\" and read them again. Press Play and watch the replayed arm in the scene.",
    explain: "The printed contact torque gives the surface spring the wrong sign and counts the payload's inertia twice (docs/model.md §7). Why does a wrong sign of the spring push the tip away from the surface instead of pressing it on?",
    notes: Notes {
        level: "Third-year undergraduate (dynamics of mechanisms, robotics).",
        prerequisites: "Lagrange's equations of a two-link arm; the difference between inverse dynamics (motion to torques) and forward dynamics (torques to motion); the contact force as a spring.",
        minutes: 10,
        goals: &[
            "Say what the replay tests: the computed torques drive an independent forward model, and the tip error says whether they produce the planned motion within this project's model.",
            "Name the two errors of the paper's printed contact torque (the spring's sign, the payload counted twice) and say what each does to the torque.",
            "Explain why an open-loop torque error makes the arm leave the surface instead of pressing on it.",
        ],
        predict: plain(
            "The consistent torques should reproduce the plan up to the approximations of the inverse dynamics (one pass, quasi-static end moments, docs/model.md §6): a small error. The printed ones are wrong in sign where the spring enters, so a student who has read §7 should expect the tip to leave the path; few expect a published equation to fail so visibly, which is the point of the experiment.",
        ),
        run: quoted(
            "With the printed equations the replayed arm leaves the plan at t = {}: its tip is then more than 0.1 m off, and the replay stops there. With the consistent torques the tip stays within {} of the plan for the whole motion. The printed torques are not small corrections: the paper's peak |τ1| is {} times the consistent one.",
            &[
                quote(&[], M::ReplayStoppedAt, Fixed(2), "1.21"),
                quote(&[("formulation", "consistent")], M::ReplayTipError, Sig(3), "0.00846"),
                ratio(&[("formulation", "consistent")], &[("formulation", "paper")], M::PeakTau1, Sig(3), "2.60"),
            ],
        ),
        explain: quoted(
            "The contact torque is Jᵀ F, with F = ks (p − r) the force the tip applies to the surface (docs/model.md §3, §5): the tip pressed into the surface meets a spring pushing back, and the motors must supply that push. The paper's eq. 2-3 use ks (r − p) − m3 p̈ (§7): the spring part has the opposite sign, so the torque pulls where it should push, and the payload's inertia m3 p̈, already in M and V, is counted a second time. In τ2, whose row of Jᵀ the paper prints right, the replayed arm gets about the plan's torque less twice the contact torque, and the contact torque grows as the surface turns into the path. The torques are a fixed function of time (open loop): nothing corrects the tip once it leaves, and the only thing that resists is the soft spring of the surface, which the wrong torque works against. So the error grows until the tip is more than 0.1 m off at {}. The consistent torques miss by {}: what is left is the price of the inverse dynamics' one pass and quasi-static end moments, which the forward model does not make (it keeps the term w θ̇2² and the dynamic end moments, §11). That figure says the consistent torques do what this model claims; it is no claim about a real arm, whose beam would also shorten its chord by up to {} (§10.7).",
            &[
                quote(&[], M::ReplayStoppedAt, Fixed(2), "1.21"),
                quote(&[("formulation", "consistent")], M::ReplayTipError, Sig(3), "0.00846"),
                quote(&[("formulation", "consistent")], M::Foreshortening, Sig(3), "1.12"),
            ],
        ),
        misconceptions: &[
            plain(
                "\"A published equation has been checked.\" The printed contact torque fails the test the replay sets, for reasons each visible in the equations (docs/model.md §7).",
            ),
            plain(
                "\"A sign error in one term gives a small error.\" The term is the contact torque, which at the end of the motion is most of τ2; the wrong sign doubles it the wrong way, and an open-loop error is never corrected.",
            ),
            quoted(
                "\"The replay shows the torques would work on a real arm.\" It replays them in this project's own forward model, with the same small-deflection geometry: {} is a check of the computation, not of the physics it leaves out.",
                &[quote(&[("formulation", "consistent")], M::ReplayTipError, Sig(3), "0.00846")],
            ),
        ],
        marking: &[
            "Both readings: the time the printed torques' replay leaves the plan, and the consistent torques' tip error with its unit.",
            "What the replay does: the torques drive a forward model; the tip error compares its tip with the plan.",
            "The two errors of the printed contact torque named.",
            "Why the tip leaves: the wrong sign pulls instead of pushing, the torques are applied open loop, and nothing but the soft spring resists.",
            "That the verdict is relative to this project's forward model.",
        ],
        raised: &[raised(&[], &[]), raised(&[("formulation", "consistent")], &[])],
        warnings: plain(
            "Neither setting raises a warning. The replay's own figures are not validity checks: the printed torques' replay stops where the tip is 0.1 m off, and the page says so in the replay's sentence.",
        ),
    },
};
