//! Experiment 8: a hidden contact stiffness, found from the force plot.

use crate::lesson::measure::{Measure as M, Round::*};
use crate::lesson::quote::{plain, quote, quoted};
use crate::lesson::{raised, Experiment, Notes};

/// A mystery stiffness.
pub const EXPERIMENT: Experiment = Experiment {
    id: "mystery-stiffness",
    title: "A mystery stiffness",
    question: "The contact stiffness ks of this surface is hidden. Find it from the force plot.",
    view: "paper",
    settings: &[],
    entries: &[],
    lock: &["path.preload_depth", "ei2"],
    hide: &[],
    ranges: &[],
    mystery: Some(("ks", "15")),
    controls: &[],
    asks: &["fn_start", "peak_penetration"],
    readings: &["the mystery link"],
    predict: "The planned tip lies d = 2 cm inside the surface at rest, and the contact is a spring F = ks × (penetration). What force do you expect at t = 0 if ks were 10 N/m? How would you read ks off the force plot?",
    run: "Read the normal force fn at t = 0 on the contact force chart (move the time cursor to the start, or read the chart's table). Compare it with \"Peak penetration\" and with the preload depth d.",
    explain: "The link bends under the contact force. Why does the estimate fn(0) / d still give ks exactly? (Think of how the model places the tip: θ2 is the angle of the chord from joint 2 to the tip.)",
    notes: Notes {
        level: "First-year undergraduate (statics); a warm-up for any of the others.",
        prerequisites: "A linear spring (F = k x); reading a value off a chart or its table.",
        minutes: 5,
        goals: &[
            "Read a force off the chart at a given time and find a spring's stiffness from a force and a displacement.",
            "Explain why the beam's bending does not change where the tip is, from the chord frame of the model.",
        ],
        predict: quoted(
            "With ks = 10 N/m the force at t = 0 would be 10 N/m × 0.02 m = {}. So ks is fn(0) divided by d, or any force divided by the penetration it goes with.",
            &[quote(&[("ks", "10")], M::FnAtStart, Sig(3), "0.200")],
        ),
        run: quoted(
            "The mystery stiffness is 15 N/m. The force starts at {} (with the default 10 N/m it starts at {}), and fn(0) / d = {} / 0.02 m gives ks exactly. The force peaks at {} at the end of the motion, where the tip is {} inside the surface (Peak penetration): their ratio gives ks too, since the penetration is set by geometry and does not depend on ks (experiment 6).",
            &[
                quote(&[], M::FnAtStart, Sig(3), "0.300"),
                quote(&[("ks", "10")], M::FnAtStart, Sig(3), "0.200"),
                quote(&[], M::FnAtStart, Sig(3), "0.300"),
                quote(&[], M::PeakFn, Sig(3), "2.46"),
                quote(&[], M::PeakPenetration, Sig(3), "164"),
            ],
        ),
        explain: plain(
            "The tip is where the plan puts it whatever the beam's deflection: θ2 is the angle of the chord from joint 2 to the tip, and the deflection w is measured from that chord, zero at both ends (docs/model.md §1). So the bending changes the beam's shape between its ends but not the tip's position, the penetration at t = 0 is exactly the preload depth d, and fn(0) / d is exactly ks. In a real arm, whose joint 2 would be controlled to an angle of the beam's root rather than of the chord, the bending would move the tip. For a test of your own, set another value in \"Customise for class\".",
        ),
        misconceptions: &[
            plain(
                "\"The beam gives way, so the tip presses in less than d.\" In this model the tip lies on the chord's end, placed by the plan; the bending does not move it.",
            ),
            quoted(
                "\"Only the force at t = 0 gives ks.\" Any force and the penetration at the same moment do: the peak force over the peak penetration ({} over {}) gives the same ks.",
                &[quote(&[], M::PeakFn, Sig(3), "2.46"), quote(&[], M::PeakPenetration, Sig(3), "164")],
            ),
        ],
        marking: &[
            "fn(0) read with its unit, and ks = fn(0) / d worked out with d in metres.",
            "A check with a second pair of readings (the peak force and the peak penetration).",
            "The chord frame named: the tip is at the chord's end, so the bending does not change the penetration.",
        ],
        raised: &[raised(&[], &[])],
        warnings: quoted(
            "The mystery link raises no warning: at 15 N/m the largest deflection is {} of l2. A stiffer hidden spring can raise the large-deflection warning: at 25 N/m the deflection is {} of l2, past the 5 % at which the page warns; fn(0) / d would still give ks exactly, since the tip's placement does not depend on the bending, but the warning would tell the class so. Choose a value below it in \"Customise for class\", or teach the warning.",
            &[
                quote(&[], M::MaxAbsWOverL2, Sig(3), "3.52"),
                quote(&[("ks", "25")], M::MaxAbsWOverL2, Sig(3), "5.87"),
            ],
        ),
    },
};
