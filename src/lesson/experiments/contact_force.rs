//! Experiment 6: the contact force as the surface turns into a path planned on it at
//! rest: a soft penalty spring whose force is set by geometry, and the planning that
//! follows the turning surface.

use crate::lesson::measure::{Measure as M, Round::*};
use crate::lesson::quote::{quote, quoted};
use crate::lesson::{raised, Experiment, Notes, Setting};

const STATIONARY: &[Setting] = &[("surface.profile", "stationary")];
const PARABOLIC: &[Setting] = &[("surface.profile", "parabolic")];
const STIFFER: &[Setting] = &[("ks", "20")];
const TRACKED: &[Setting] = &[("ks", "20"), ("planning", "track")];

/// The contact spring and the force at the end of the rotation.
pub const EXPERIMENT: Experiment = Experiment {
    id: "contact-force",
    title: "The contact spring and the force at the end of the rotation",
    question: "The surface turns from 120° to 150° while the arm moves (the paper's Figs 5a to 5d). What does the rotation do to the contact force, and does it matter how the surface turns?",
    view: "compare",
    settings: &[],
    entries: &[],
    lock: &["joint_profile", "surface.alpha_start", "surface.alpha_end"],
    hide: &[],
    ranges: &[("ks", "5", "40")],
    mystery: None,
    controls: &["ks", "planning"],
    asks: &["peak_fn"],
    readings: &["stationary, ks = 10 N/m", "sine, ks = 10 N/m", "parabolic, ks = 10 N/m", "sine, ks = 20 N/m", "sine, ks = 20 N/m, planning track"],
    predict: "The arm's path is planned on the surface at rest. When the surface turns into that path, does the contact force rise, fall or stay? Which of the four rotation profiles do you expect to end with the largest force?",
    run: "The compare view overlays the five surface profiles with the sine joint motion (stationary is the paper's Fig. 4, the others Figs 5a to 5d). Read the peak forces, then move \"Contact stiffness ks\" to 20 N/m and read them again. Last, set \"Planning\" to \"track\" and read them once more.",
    explain: "Why do all four rotating profiles end at the same force, and why does the force scale with ks? How far inside the surface must the tip be for that force (the Paper view gives \"Peak penetration\")? What does that say about the spring model of the contact?",
    notes: Notes {
        level: "First- or second-year undergraduate (statics, kinematics).",
        prerequisites: "A linear spring (F = k x); a rotation of a curve about a point; joint-space and task-space planning, in words.",
        minutes: 10,
        goals: &[
            "Read the peak forces of the five surface profiles and show that the rotating ones end at the same force, in proportion to ks.",
            "Work out from F = ks × penetration how far inside the surface the tip is, and explain why a contact spring is not a wall.",
            "Say why the force is set by geometry here, and what the track planning changes.",
        ],
        predict: quoted(
            "The force rises: the path is planned on the surface at rest, and the turning surface moves into it. Students often expect the profile that turns fastest to end highest; every rotating profile ends at the same {}, since they all end at the same angle.",
            &[quote(&[], M::FnAtEnd, Sig(3), "1.64")],
        ),
        run: quoted(
            "On the surface at rest the force starts at {} and stays near it (peak {}). Every rotating profile ends at {} at t = T, whichever way the surface turned. They differ in when the force rises: half of the rise is reached at {} with the sine profile and at {} with the parabolic one. With ks = 20 N/m the end force is {}, twice as large. With \"track\" planning the force stays at {} throughout (ks d, with ks = 20 N/m).",
            &[
                quote(STATIONARY, M::FnAtStart, Sig(3), "0.200"),
                quote(STATIONARY, M::PeakFn, Sig(3), "0.238"),
                quote(&[], M::FnAtEnd, Sig(3), "1.64"),
                quote(&[], M::FnHalfRise, Fixed(2), "2.74"),
                quote(PARABOLIC, M::FnHalfRise, Fixed(2), "3.62"),
                quote(STIFFER, M::FnAtEnd, Sig(3), "3.27"),
                quote(TRACKED, M::PeakFn, Sig(3), "0.400"),
            ],
        ),
        explain: quoted(
            "The contact is a spring, F = ks (p − r) (docs/model.md §3): the force is ks times how far the tip lies inside the surface. The joint path is planned so that the tip lies d = 20 mm inside the surface at rest; as the surface turns about its pivot it moves into that fixed path, and at t = T the tip is {} inside it, which at 10 N/m is the force of {}. The penetration is set by geometry, by where the turned surface lies against the planned path, not by the arm's dynamics: every rotating profile ends at the same angle, so at the same penetration and force, and doubling ks doubles the force at the same {} of penetration. A wall would stop the tip at its surface; a spring that lets the tip that far in is a soft penalty spring, the paper's contact model, not a wall. The planning \"track\" (docs/model.md §4) plans the tip's path on the moving surface, so the tip stays d inside it and the force stays ks d: {} at 10 N/m.",
            &[
                quote(&[], M::PeakPenetration, Sig(3), "164"),
                quote(&[], M::FnAtEnd, Sig(3), "1.64"),
                quote(STIFFER, M::PeakPenetration, Sig(3), "164"),
                quote(&[("planning", "track")], M::PeakFn, Sig(3), "0.200"),
            ],
        ),
        misconceptions: &[
            quoted(
                "\"The contact force is a reaction that keeps the tip on the surface.\" In this model it is a spring: the tip is {} inside the surface at the end, and the force is whatever the spring gives for that.",
                &[quote(&[], M::PeakPenetration, Sig(3), "164")],
            ),
            quoted(
                "\"A surface that turns faster pushes harder.\" All four rotating profiles end at {}; the profile changes only when the force rises.",
                &[quote(&[], M::FnAtEnd, Sig(3), "1.64")],
            ),
            quoted(
                "\"A stiffer contact makes the model more accurate.\" A stiffer spring with the same penetration pushes harder and bends the beam more: at 20 N/m the deflection is {} of l2, near the 5 % at which the page warns, and at 40 N/m it is {}.",
                &[
                    quote(STIFFER, M::MaxAbsWOverL2, Sig(3), "4.70"),
                    quote(&[("ks", "40")], M::MaxAbsWOverL2, Sig(3), "9.40"),
                ],
            ),
        ],
        marking: &[
            "The peak forces of the five profiles at 10 N/m and at 20 N/m, with units; the same end force for the rotating ones.",
            "The penetration worked out from F = ks × penetration (about 164 mm) or read as Peak penetration.",
            "The force explained by geometry: the surface turns into a path fixed on the surface at rest.",
            "The spring named as a soft penalty model, not a wall.",
            "The track planning's reading and why it keeps the force at ks d.",
        ],
        raised: &[
            raised(STATIONARY, &[]),
            raised(&[], &[]),
            raised(PARABOLIC, &[]),
            raised(STIFFER, &[]),
            raised(TRACKED, &[]),
        ],
        warnings: quoted(
            "None of the five settings raises a warning, but ks = 20 N/m is near the edge: the largest deflection is then {} of l2. The range reaches 40 N/m, where the page warns of a large deflection ({} of l2): the forces are still ks times the penetration, but the beam's shape and the flexible torques are only qualitative there.",
            &[
                quote(STIFFER, M::MaxAbsWOverL2, Sig(3), "4.70"),
                quote(&[("ks", "40")], M::MaxAbsWOverL2, Sig(3), "9.40"),
            ],
        ),
    },
};
