//! Experiment 7: how many assumed modes are enough, and what the page's "Mode change"
//! measures the change against.

use crate::lesson::measure::{Measure as M, Round::*};
use crate::lesson::quote::{plain, quote, quoted};
use crate::lesson::{raised, Experiment, Notes};

/// How many modes are enough?
pub const EXPERIMENT: Experiment = Experiment {
    id: "modes",
    title: "How many modes are enough?",
    question: "The beam's motion is a sum of mode shapes; the page computes a few of them. How many are needed before the torques stop changing?",
    view: "flexible",
    settings: &[("modes", "1")],
    entries: &[],
    lock: &["ei2", "duration"],
    hide: &[],
    ranges: &[("modes", "1", "8")],
    mystery: None,
    controls: &["modes"],
    asks: &["peak_abs_flex_tau2", "mode_change"],
    readings: &["1 mode", "2 modes", "3 modes", "4 modes", "6 modes", "8 modes"],
    predict: "Each mode added is stiffer and faster than the last. Do you expect the flexible part of the torques to change much from 1 to 2 modes? From 3 to 6?",
    run: "Step \"Number of modes\" from 1 to 8. Each time read \"Peak |tau2 - tau2 rigid|\" and \"Mode change\", the change of the torques when the highest mode is dropped.",
    explain: "Why do the higher modes matter so little here? Which part of the deflection do the modes carry at all (look at the modal part of the mid-span deflection)? \"Mode change\" compares the change with the whole torque: how large is it against the flexible part alone?",
    notes: Notes {
        level: "Third-year undergraduate or first-year graduate (vibrations, numerical methods).",
        prerequisites: "Assumed modes (the deflection as a sum of shapes times functions of time); natural frequencies of a pinned-pinned beam; what convergence of a series means.",
        minutes: 10,
        goals: &[
            "Read the flexible part of τ2 and the mode change for 1 to 8 modes and say from how many modes the flexible torque is converged to a stated tolerance.",
            "Explain why few modes suffice for a slow motion: the quasi-static shapes carry most of the deflection, and each higher mode is much faster than the motion.",
            "Say what a convergence figure is measured against, and how the verdict changes when it is measured against the flexible part alone.",
        ],
        predict: quoted(
            "Mode k's frequency grows as k² (docs/model.md §6): mode 2 is 4 times and mode 3 9 times as fast as mode 1. A 5 s motion hardly excites even the first, so expect small changes: from 1 to 2 modes the flexible part of τ2 goes from {} to {}.",
            &[quote(&[], M::PeakFlexTau2, Sig(3), "0.0123"), quote(&[("modes", "2")], M::PeakFlexTau2, Sig(3), "0.0125")],
        ),
        run: quoted(
            "The flexible part of τ2 peaks at {} with 1 mode, {} with 2, {} with 3, {} with 4, {} with 6 and {} with 8. Dropping the highest mode changes the torques by {} with 2 modes, {} with 3, {} with 4, {} with 6 and {} with 8.",
            &[
                quote(&[], M::PeakFlexTau2, Sig(3), "0.0123"),
                quote(&[("modes", "2")], M::PeakFlexTau2, Sig(3), "0.0125"),
                quote(&[("modes", "3")], M::PeakFlexTau2, Sig(3), "0.0125"),
                quote(&[("modes", "4")], M::PeakFlexTau2, Sig(3), "0.0126"),
                quote(&[("modes", "6")], M::PeakFlexTau2, Sig(3), "0.0126"),
                quote(&[("modes", "8")], M::PeakFlexTau2, Sig(3), "0.0126"),
                quote(&[("modes", "2")], M::ModeChange, Sig(3), "0.0256"),
                quote(&[("modes", "3")], M::ModeChange, Sig(3), "0.0141"),
                quote(&[("modes", "4")], M::ModeChange, Sig(3), "0.00640"),
                quote(&[("modes", "6")], M::ModeChange, Sig(3), "0.00285"),
                quote(&[("modes", "8")], M::ModeChange, Sig(3), "0.00160"),
            ],
        ),
        explain: quoted(
            "The modes carry only the beam's vibration about its quasi-static shape: the shifting functions h f + q p_tip carry the shape the end moments impose (docs/model.md §6), which is most of w, and the modal part (the third chart of the Flexible effect view) is a small fraction of it. Each mode is an oscillator of frequency ω_k = (kπ/l2)² √(EI/ρ2) driven by a load that changes slowly against its period, so it follows quasi-statically with ζ_k ≈ N_k/ω_k²: the higher the mode, the less it moves. \"Mode change\" is measured against the whole torque (docs/model.md §10.4), and at the defaults the flexible part is only {} of τ2: against the flexible part alone, dropping the highest mode changes τ2 by {} with 2 modes, {} with 3 and {} with 6, about a hundred times the page's figure. So with 3 modes the flexible torque is known to about 1 %, with 6 to a few tenths of a per cent; the page's warning, at a mode change of 1 %, guards the whole torque.",
            &[
                quote(&[("modes", "3")], M::FlexShareTau2, Sig(3), "1.05"),
                quote(&[("modes", "2")], M::FlexTau2ModeChange, Sig(3), "2.44"),
                quote(&[("modes", "3")], M::FlexTau2ModeChange, Sig(3), "1.34"),
                quote(&[("modes", "6")], M::FlexTau2ModeChange, Sig(3), "0.269"),
            ],
        ),
        misconceptions: &[
            plain(
                "\"More modes are always more accurate.\" The torques in a hold after a fast motion grow with the number of modes and never converge (docs/model.md §10.4); the displacement does.",
            ),
            quoted(
                "\"A mode change of {} means the flexible torque is known that well.\" The figure is relative to the whole torque; relative to the flexible part it is {} with 3 modes.",
                &[
                    quote(&[("modes", "3")], M::ModeChange, Sig(3), "0.0141"),
                    quote(&[("modes", "3")], M::FlexTau2ModeChange, Sig(3), "1.34"),
                ],
            ),
            plain(
                "\"The first mode is the deflection.\" The quasi-static shape carries most of it; the modes carry the small vibration about that shape.",
            ),
        ],
        marking: &[
            "The readings from 1 to 8 modes, with units, and a stated number of modes that is enough, with the tolerance it meets.",
            "The modes' frequencies grow as k², far above what a 5 s motion excites.",
            "The quasi-static shapes named as what carries most of the deflection.",
            "That Mode change is measured against the whole torque, and the flexible part's own change worked out (from the readings: the change of the peak from one number of modes to the next, against the peak).",
        ],
        raised: &[
            raised(&[], &[]),
            raised(&[("modes", "2")], &[]),
            raised(&[("modes", "3")], &[]),
            raised(&[("modes", "4")], &[]),
            raised(&[("modes", "6")], &[]),
            raised(&[("modes", "8")], &[]),
        ],
        warnings: quoted(
            "None of the six settings raises a warning: the page warns when Mode change passes 1 %, and at the defaults it is at most {}. Measured against the flexible part alone, the same test would still fail with 3 modes ({}): a point for the discussion, not a defect of the page.",
            &[
                quote(&[("modes", "2")], M::ModeChange, Sig(3), "0.0256"),
                quote(&[("modes", "3")], M::FlexTau2ModeChange, Sig(3), "1.34"),
            ],
        ),
    },
};
