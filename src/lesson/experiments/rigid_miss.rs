//! Experiment 5: how far torques that treat link 2 as rigid drive the flexible arm off
//! its path, and what makes a one-per-cent torque error a centimetre's miss.

use crate::lesson::measure::{Measure as M, Round::*};
use crate::lesson::quote::{plain, quote, quoted, ratio};
use crate::lesson::{raised, Experiment, Notes};

/// How far do the rigid torques miss?
pub const EXPERIMENT: Experiment = Experiment {
    id: "rigid-miss",
    title: "How far do the rigid torques miss?",
    question: "A controller designer who treats link 2 as rigid computes simpler torques. How far off the path would those torques drive the real, flexible arm?",
    view: "paper",
    settings: &[("replay", "rigid")],
    entries: &[],
    lock: &["replay", "formulation"],
    hide: &[],
    ranges: &[("ei2", "1", "10")],
    mystery: None,
    controls: &["ei2", "hub2_factor"],
    asks: &["replay"],
    readings: &["EI = 2.45 N m², hub 2 = 10 I2", "EI = 2.45 N m², hub 2 = 1 I2", "EI = 5 N m², hub 2 = 10 I2"],
    predict: "The rigid torques leave the beam's deflection out, and their peaks differ only slightly from the flexible torques' (compare \"Peak |tau2 - tau2 rigid|\" in the Flexible effect view with \"Peak |tau2|\"). The replay drives this project's forward model of the flexible arm (docs/model.md §11) with them. Do you expect the tip to miss the path by micrometres, millimetres or centimetres?",
    run: "Read the replay's sentence with the rigid torques replayed. Then set \"Hub 2 inertia / I2\" (among this experiment's controls) from 10 to 1 and read it again. Press Reset, set \"Link 2 flexural rigidity EI\" to 5 N m², about twice the paper's, and read it a third time.",
    explain: "Why does a small error in the torques become a large error at the tip? Which part of the arm does the missing torque act on (think of what the hub of motor 2 is clamped to)?",
    notes: Notes {
        level: "Third-year undergraduate (robotics, control).",
        prerequisites: "Inverse and forward dynamics; open-loop control (torques computed in advance, no feedback); experiment 1's flexible torque.",
        minutes: 10,
        goals: &[
            "Measure the rigid torques' miss and set it against the size of the torque error.",
            "Explain why a torque error of about one per cent, applied open loop, moves the tip by centimetres, and which term of the flexible torque it is.",
            "Show with two readings that the miss scales with the deflection the torques leave out (1/EI) and with the inertia of hub 2.",
        ],
        predict: quoted(
            "The rigid torques' peaks differ from the flexible ones' by {} in τ2 and {} in τ1, so most students expect a miss of micrometres, or a fraction of a millimetre. The rigid torques miss by {}, {} times the flexible torques' error.",
            &[
                quote(&[], M::FlexShareTau2, Sig(3), "1.05"),
                quote(&[], M::FlexShareTau1, Sig(2), "0.024"),
                quote(&[], M::ReplayTipError, Sig(3), "10.6"),
                ratio(&[("replay", "flexible")], &[("replay", "rigid")], M::ReplayTipError, Sig(3), "1249"),
            ],
        ),
        run: quoted(
            "At the defaults the rigid torques drive the tip {} off the plan, where the flexible torques keep it within {}. With hub 2 at 1 I2 instead of 10 I2 the rigid torques miss by {}; with EI = 5 N m² (and the hub at 10 I2) by {}, half as much for a beam about twice as stiff.",
            &[
                quote(&[], M::ReplayTipError, Sig(3), "10.6"),
                quote(&[("replay", "flexible")], M::ReplayTipError, Sig(3), "0.00846"),
                quote(&[("hub2_factor", "1")], M::ReplayTipError, Sig(3), "1.64"),
                quote(&[("ei2", "5")], M::ReplayTipError, Sig(3), "5.18"),
            ],
        ),
        explain: quoted(
            "The torque the rigid model leaves out is almost all hub 2's (experiment 1): the hub of motor 2, ten times as inert as link 2 about joint 2 at the defaults (\"Hub 2 inertia / I2\" = 10, docs/model.md §2), is clamped to the beam's root and turns with θ2 + w′(0), not θ2 (docs/model.md §6, last line). As the contact force rises the beam bends, its root slope w′(0) = l2 τ2,root/(3 EI) grows, and turning the hub with it takes the torque Ih2 ẅ′(0), which the rigid torques do not supply. The error is small as a torque but it is applied open loop, as a fixed function of time: nothing measures the tip and corrects it, and the soft contact spring is all that pulls it back. Integrated twice in time it becomes an error of the joint angles, and the tip, which sits exactly at the chord's end (w(l2) = 0), moves by l2 times the error of the chord's angle. The miss is not the beam's deflection at the tip, which is zero by construction: it is the chord pointing the wrong way. So it scales with what the torques leave out: {} times less with EI = 5 N m², a beam 5/2.4507 = 2.04 times as stiff, whose root slope is that much smaller; and {} times less with a hub ten times lighter. With no hub at all (\"Hub 2 inertia / I2\" at 0) the rigid torques miss by only {}.",
            &[
                ratio(&[("ei2", "5")], &[("ei2", "2.4507")], M::ReplayTipError, Sig(3), "2.04"),
                ratio(&[("hub2_factor", "1")], &[("hub2_factor", "10")], M::ReplayTipError, Sig(2), "6.4"),
                quote(&[("hub2_factor", "0")], M::ReplayTipError, Sig(3), "0.551"),
            ],
        ),
        misconceptions: &[
            plain(
                "\"A one-per-cent torque error gives a one-per-cent error of the motion.\" An error applied open loop accumulates: integrated twice in time it becomes an angle, and the tip moves by l2 times the chord's angle error.",
            ),
            plain(
                "\"The miss is the beam's deflection at the tip.\" The tip is at the chord's end whatever the bending (w(0) = w(l2) = 0, docs/model.md §1); the miss is a wrong joint angle, caused by the torque the hub needs to follow the root's slope.",
            ),
            quoted(
                "\"The replay proves the flexible torques would work on a real arm.\" The replay runs in this project's forward model, with the same small-deflection geometry; an inextensible beam's chord would shorten by up to {} (docs/model.md §10.7), over a hundred times the flexible torques' {} and about a tenth of the rigid torques' miss. The verdict is relative to the model.",
                &[
                    quote(&[], M::Foreshortening, Sig(3), "1.12"),
                    quote(&[("replay", "flexible")], M::ReplayTipError, Sig(3), "0.00846"),
                ],
            ),
        ],
        marking: &[
            "The three readings of the miss with units, set against the torque error of about one per cent.",
            "Hub 2's torque Ih2 ẅ′(0) named as the missing torque, and why the hub needs it (it is clamped to the beam's root).",
            "Open loop named: no feedback corrects the error, which accumulates into an angle.",
            "The tip's miss as the chord's angle error times l2, not as the deflection at the tip.",
            "The scaling with 1/EI and with the hub's inertia shown by the readings.",
            "That the verdict holds within this project's model.",
        ],
        raised: &[raised(&[], &[]), raised(&[("hub2_factor", "1")], &[]), raised(&[("ei2", "5")], &[])],
        warnings: quoted(
            "None of the three settings raises a warning. The range lets EI go down to 1 N m², where the page warns of a large deflection ({} of l2) and the miss ({}) is only qualitative: the small-deflection geometry the replay shares with the inverse dynamics is then off by an inextensible chord's shortening of {} (docs/model.md §10.7).",
            &[
                quote(&[("ei2", "1")], M::MaxAbsWOverL2, Sig(3), "5.76"),
                quote(&[("ei2", "1")], M::ReplayTipError, Sig(3), "25.7"),
                quote(&[("ei2", "1")], M::Foreshortening, Sig(3), "6.71"),
            ],
        ),
    },
};
