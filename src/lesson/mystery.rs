//! What a lesson's mystery parameter may be, and what it hides. A mystery is a value
//! the class measures: the page leaves it out of every text, export and sound, and
//! also whatever would give it by one formula from what the page shows, but for the
//! measurement the lesson is about. Parameters the page shows (lengths and the surface
//! drawn to scale in the scene, their positions in its table and the downloads, the
//! duration and hold on every time axis) or that change nothing cannot be one.

/// A parameter that may be a lesson's mystery, and what the page then leaves out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mystery {
    /// Its key.
    pub key: &'static str,
    /// The figures (keys of `crate::plot::describe::figures::FIGURES`) left out.
    pub figures: &'static [&'static str],
    /// The keys of the JSON export left out (its `params` entry always is).
    pub json: &'static [&'static str],
    /// Whether the charts' words leave out the periods and frequencies of the beam's
    /// vibration (the natural frequencies follow from EI / rho2 and l2 in one formula,
    /// docs/model.md §6).
    pub frequencies: bool,
    /// Why these, in a sentence for docs/teaching.md.
    pub why: &'static str,
}

/// The beam's frequencies: omega_k = (k pi / l2)^2 sqrt(EI / rho2).
const FREQUENCIES: &str = "the natural frequencies ω_k = (kπ/l2)² √(EI/ρ2) give it with l2 and the other of EI and ρ2, so the page leaves them out: the frequency figures, the JSON's `omega` and the period of the vibration in the charts' words";

/// Every parameter that may be a mystery, with what it hides.
pub const MYSTERIES: &[Mystery] = &[
    Mystery {
        key: "ks",
        figures: &[],
        json: &[],
        frequencies: false,
        why: "the normal force over the penetration gives it (fn = ks × penetration): that is the measurement a class makes of it, so nothing more is hidden",
    },
    Mystery { key: "ei2", figures: &["omega"], json: &["omega"], frequencies: true, why: FREQUENCIES },
    Mystery { key: "rho2", figures: &["omega"], json: &["omega"], frequencies: true, why: FREQUENCIES },
    Mystery {
        key: "m3_start",
        figures: &[],
        json: &[],
        frequencies: false,
        why: "no figure the page shows gives it in one formula: it is read from the torques' and the wrist force's change",
    },
    Mystery {
        key: "m3_growth",
        figures: &[],
        json: &[],
        frequencies: false,
        why: "no figure the page shows gives it in one formula: it is read from how the torques change over the motion",
    },
    Mystery {
        key: "gyration_radius",
        figures: &[],
        json: &[],
        frequencies: false,
        why: "no figure the page shows gives it in one formula: it enters the torques through the payload's rotary inertia",
    },
    Mystery {
        key: "i1",
        figures: &[],
        json: &[],
        frequencies: false,
        why: "no figure the page shows gives it in one formula: it enters tau1 with hub 1's inertia",
    },
    Mystery {
        key: "hub1_factor",
        figures: &[],
        json: &[],
        frequencies: false,
        why: "no figure the page shows gives it in one formula: it scales hub 1's inertia in tau1",
    },
    Mystery {
        key: "hub2_factor",
        figures: &[],
        json: &[],
        frequencies: false,
        why: "no figure the page shows gives it in one formula: it scales hub 2's inertia in the torques",
    },
    Mystery {
        key: "gaussian_sigma",
        figures: &[],
        json: &[],
        frequencies: false,
        why: "no figure the page shows gives it in one formula: it shapes the Gaussian profile's velocity",
    },
];

/// The real parameters that cannot be a mystery, and why.
pub const NOT_MYSTERIES: &[(&str, &str)] = &[
    (
        "l1, l2, surface.*, path.*",
        "the scene draws the arm, the surface and the path to scale, with its axes in metres",
    ),
    ("duration, dwell", "every time chart's axis shows them"),
    ("m1", "it changes nothing the page computes (the torques use I1)"),
];

/// The mystery entry of `key`, if it may be one.
pub fn mystery(key: &str) -> Option<&'static Mystery> {
    MYSTERIES.iter().find(|m| m.key == key)
}
