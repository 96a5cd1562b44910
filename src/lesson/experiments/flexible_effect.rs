//! Experiment 1: how the flexible effect grows as the beam gets softer, and when in the
//! motion it is largest.

use crate::lesson::measure::{Measure as M, Round::*};
use crate::lesson::quote::{plain, quote, quoted, ratio};
use crate::lesson::{raised, Experiment, Notes};

/// The flexible effect and where it grows.
pub const EXPERIMENT: Experiment = Experiment {
    id: "flexible-effect",
    title: "The flexible effect and where it grows",
    question: "How much does the flexibility of link 2 change the joint torques, and how does the change grow as the beam gets softer?",
    view: "flexible",
    settings: &[],
    entries: &[],
    lock: &["ks", "duration"],
    hide: &[],
    ranges: &[("ei2", "0.5", "10")],
    mystery: None,
    controls: &["ei2"],
    asks: &["max_abs_w", "peak_abs_flex_tau2"],
    readings: &["EI = 10 N m²", "EI = 5 N m²", "EI = 2.45 N m²", "EI = 1 N m²", "EI = 0.5 N m²"],
    predict: "If the flexural rigidity EI is halved, does the largest deflection double, grow less than that, or grow more? And the flexible part of the torque τ2?",
    run: "Move \"Link 2 flexural rigidity EI\" from 10 down to 0.5 N m². At a few values write down \"Largest deflection\" and \"Peak |tau2 - tau2 rigid|\", and look at when in the motion the flexible part of the torques is largest.",
    explain: "Why does the deflection grow about as 1/EI? What loads the beam, and why is the flexible part of τ2 largest where it is?",
    notes: Notes {
        level: "First- or second-year undergraduate engineering (mechanics of materials, dynamics).",
        prerequisites: "A cantilever's deflection under a load (Euler-Bernoulli bending, w proportional to 1/EI); the torque that accelerates an inertia (τ = I θ̈); reading a time chart.",
        minutes: 15,
        goals: &[
            "Read the largest deflection and the flexible part of τ2 at three or more values of EI, and show from the readings that the deflection grows as 1/EI.",
            "Say when in the motion the flexible part of τ2 is largest and when the beam is bent most, and explain from the equations why these differ.",
            "Say where the page's large-deflection warning starts and what it means for the readings beyond it.",
        ],
        predict: quoted(
            "Halving EI doubles the largest deflection: from EI = 10 to 2.4507 N m², 4.08 times softer, the deflection grows {} times. The beam bends quasi-statically under loads that hardly depend on EI (the contact force is set by where the surface meets the planned path, docs/model.md §3), and a statically loaded Euler-Bernoulli beam bends as 1/EI. The flexible part of τ2 grows a little less, {} times. A student who predicts \"more than double\" is thinking of resonance; there is none here, since the first mode is much faster than the motion.",
            &[
                ratio(&[("ei2", "10")], &[("ei2", "2.4507")], M::MaxAbsW, Sig(3), "4.08"),
                ratio(&[("ei2", "10")], &[("ei2", "2.4507")], M::PeakFlexTau2, Sig(3), "3.56"),
            ],
        ),
        run: quoted(
            "At the paper's EI = 2.4507 N m² the beam bends by at most {} and the flexible part of τ2 peaks at {}, only {} of the peak |τ2| ({} for τ1). At EI = 0.5 N m² these become {} and {}; at EI = 10 N m² they are {} and {}. The flexible part of τ2 peaks early in the motion, at t = {}, while the beam is bent most at the very end, t = {}.",
            &[
                quote(&[], M::MaxAbsW, Sig(3), "17.6"),
                quote(&[], M::PeakFlexTau2, Sig(3), "0.0125"),
                quote(&[], M::FlexShareTau2, Sig(3), "1.05"),
                quote(&[], M::FlexShareTau1, Sig(2), "0.024"),
                quote(&[("ei2", "0.5")], M::MaxAbsW, Sig(3), "86.4"),
                quote(&[("ei2", "0.5")], M::PeakFlexTau2, Sig(3), "0.0564"),
                quote(&[("ei2", "10")], M::MaxAbsW, Sig(3), "4.32"),
                quote(&[("ei2", "10")], M::PeakFlexTau2, Sig(3), "0.00351"),
                quote(&[], M::PeakFlexTau2At, Fixed(2), "1.64"),
                quote(&[], M::MaxAbsWAt, Fixed(2), "5.00"),
            ],
        ),
        explain: quoted(
            "The first mode ({}) is far faster than a 5 s motion, so the beam follows its loads quasi-statically: w ≈ h f + q p_tip, with the root curvature f = −τ2,root/EI set by the moment at the beam's root (docs/model.md §6). For a given root moment the deflection is proportional to 1/EI, and the root moment is mostly the contact torque, which EI does not change. The flexible part of the torques is what the deflection adds to eq. 1 (§6, \"The flexible torques\"), and one term of it dominates: the hub of motor 2 (Ih2 = 10 I2) is clamped to the beam's root, so it turns with θ2 + w′(0) and needs the torque Ih2 ẅ′(0) (the last line of §6). With w ≈ h f the root slope is w′(0) = h′(0) f = l2 τ2,root/(3 EI), so this term is about (Ih2 l2 / 3EI) times the second time derivative of the root moment: it is large where the root moment bends fastest in time, not where it is largest. The root moment bends fastest at t = {}, where the rise of the contact force (the surface turns fastest at the start) meets the arm's acceleration; this quasi-static estimate alone gives {} of the flexible τ2 at its peak. At t = T the beam is bent most, but steadily, and a steady bend costs no torque. Taking the hub away shows it: with \"Hub 2 inertia / I2\" (under More settings) at 0 the flexible part of τ2 peaks at only {}.",
            &[
                quote(&[], M::FirstFrequency, Sig(3), "8.41"),
                quote(&[], M::RootMomentBendAt, Fixed(2), "1.69"),
                quote(&[], M::HubEstimateShare, Sig(2), "84"),
                quote(&[("hub2_factor", "0")], M::PeakFlexTau2, Sig(3), "0.000338"),
            ],
        ),
        misconceptions: &[
            quoted(
                "\"The flexible torque is largest where the beam is bent most.\" The charts show the flexible part of τ2 peaking at t = {} and the largest deflection at t = {}: the torque follows the deflection's acceleration, not its size.",
                &[quote(&[], M::PeakFlexTau2At, Fixed(2), "1.64"), quote(&[], M::MaxAbsWAt, Fixed(2), "5.00")],
            ),
            quoted(
                "\"A beam twice as soft needs twice the motor torque.\" The flexible part is about one hundredth of τ2 ({} at the defaults): the deflection doubles, the torques barely change.",
                &[quote(&[], M::FlexShareTau2, Sig(3), "1.05")],
            ),
            plain(
                "\"The deflection is the beam vibrating.\" The Flexible effect view draws the mid-span deflection and its modal part side by side: the modal part, the vibration, is a small fraction of it; the rest is the quasi-static bending under the contact force.",
            ),
        ],
        marking: &[
            "Readings at three or more values of EI, with units, and the deflection's ratio set against the ratio of the EI values.",
            "The time of the flexible torque's peak (about 1.6 s) and of the largest deflection (the end of the motion) read off the charts.",
            "Quasi-static bending named as the reason for 1/EI: the loads do not depend on EI, the beam follows them.",
            "The hub's torque Ih2 ẅ′(0) named as the dominant flexible term, and tied to how fast the root moment changes rather than to its size.",
            "The large-deflection warning at EI = 1 and 0.5 N m² named, with what it means for those readings.",
        ],
        raised: &[
            raised(&[("ei2", "10")], &[]),
            raised(&[("ei2", "5")], &[]),
            raised(&[("ei2", "2.45")], &[]),
            raised(&[("ei2", "1")], &["large_deflection"]),
            raised(&[("ei2", "0.5")], &["large_deflection"]),
        ],
        warnings: quoted(
            "At EI = 1 N m² the largest deflection is {} of l2 and at 0.5 N m² it is {}: past 5 % the page warns of a large deflection, because small-deflection theory, on which every figure rests, no longer holds. An inextensible beam's chord would then shorten by {} and {}, which the model leaves out (docs/model.md §10.7). The 1/EI trend still holds in the model, so the readings may be used for it, but a full answer says that those two values are only qualitative.",
            &[
                quote(&[("ei2", "1")], M::MaxAbsWOverL2, Sig(3), "5.76"),
                quote(&[("ei2", "0.5")], M::MaxAbsWOverL2, Sig(3), "11.5"),
                quote(&[("ei2", "1")], M::Foreshortening, Sig(3), "6.71"),
                quote(&[("ei2", "0.5")], M::Foreshortening, Sig(3), "26.9"),
            ],
        ),
    },
};
