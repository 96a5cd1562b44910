//! The parameter table: every input of [`Params`] once, with its dotted key, label,
//! unit, allowed range (docs/model.md §2) and the range of its control on the page.
//! Validation, sweeps, the command line's `--set`, the page's controls and its URL
//! hash all read this table; nothing else lists the parameters.

use serde::ser::{Serialize, SerializeStruct, Serializer};

use crate::model::choice::Choice;
use crate::model::params::{Contact, Elbow, Formulation, JointProfile, Params, Planning, Replay, SurfaceProfile};

/// Which group of the page a parameter belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Group {
    /// Motion profiles, planning and the model's options.
    Motion,
    /// The arm and its payload.
    Arm,
    /// The surface, the contact and the planned path.
    Surface,
    /// Numerical settings and the rarely changed geometry.
    More,
}

/// What values a parameter takes, the control the page edits it with, and how it is
/// read from and written to a [`Params`]: one variant holds all three, so that they
/// cannot disagree. It serialises as its kind and its values alone (`type`, `min` and
/// `max`, or `options`).
#[derive(Debug, Clone, Copy, serde::Serialize)]
#[serde(tag = "type", rename_all = "lowercase")]
pub enum Domain {
    /// A finite real number in [min, max], on a slider.
    Real {
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
        /// The page's slider.
        #[serde(skip)]
        slider: Control,
        /// Reads the value.
        #[serde(skip)]
        get: fn(&Params) -> f64,
        /// Writes the value.
        #[serde(skip)]
        set: fn(&mut Params, f64),
    },
    /// A whole number in [min, max], on a slider.
    Count {
        /// Smallest allowed value.
        min: usize,
        /// Largest allowed value.
        max: usize,
        /// The page's slider.
        #[serde(skip)]
        slider: Control,
        /// Reads the value.
        #[serde(skip)]
        get: fn(&Params) -> usize,
        /// Writes the value.
        #[serde(skip)]
        set: fn(&mut Params, usize),
    },
    /// One of the named options, on a menu.
    Choice {
        /// The option names, in display order.
        options: &'static [&'static str],
        /// The name of the option set.
        #[serde(skip)]
        get: fn(&Params) -> &'static str,
        /// Sets the option of that name; refuses (false) an unknown name.
        #[serde(skip)]
        set: fn(&mut Params, &str) -> bool,
    },
}

/// The slider of a numeric parameter: its range and step, in shown units
/// (shown = value / scale, e.g. degrees for an angle in radians).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Control {
    /// Slider minimum, shown units.
    pub min: f64,
    /// Slider maximum, shown units.
    pub max: f64,
    /// Slider step, shown units.
    pub step: f64,
    /// Value per shown unit (1, or pi/180 for degrees).
    pub scale: f64,
    /// The shown unit.
    pub unit: &'static str,
}

/// One row of the parameter table. It serialises as its key, label, unit, group,
/// domain, control (the slider, absent for a choice) and primary.
#[derive(Clone, Copy)]
pub struct ParamSpec {
    /// Dotted key, as in `flexarm defaults` (`surface.pivot[0]` for an array element).
    pub key: &'static str,
    /// What it is, for a label (ASCII, so lowercasing it needs no Unicode tables).
    pub label: &'static str,
    /// The unit of the value ("" if dimensionless).
    pub unit: &'static str,
    /// The page's group.
    pub group: Group,
    /// The allowed values, the control and the accessors.
    pub domain: Domain,
}

impl std::fmt::Debug for ParamSpec {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.debug_struct("ParamSpec").field("key", &self.key).field("domain", &self.domain).finish()
    }
}

impl Serialize for ParamSpec {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut row = serializer.serialize_struct("ParamSpec", 7)?;
        row.serialize_field("key", &self.key)?;
        row.serialize_field("label", &self.label)?;
        row.serialize_field("unit", &self.unit)?;
        row.serialize_field("group", &self.group)?;
        row.serialize_field("domain", &self.domain)?;
        row.serialize_field("control", &self.control())?;
        row.serialize_field("primary", &self.primary())?;
        row.end()
    }
}

impl ParamSpec {
    /// The page's slider, for a numeric parameter (`None` for a choice, on a menu).
    pub fn control(&self) -> Option<&Control> {
        match &self.domain {
            Domain::Real { slider, .. } | Domain::Count { slider, .. } => Some(slider),
            Domain::Choice { .. } => None,
        }
    }

    /// Whether the page shows its control outside "More settings": every group's but
    /// [`Group::More`]'s.
    pub fn primary(&self) -> bool {
        self.group != Group::More
    }

    /// True for real and whole-number parameters.
    pub fn is_numeric(&self) -> bool {
        !matches!(self.domain, Domain::Choice { .. })
    }

    /// The numeric value in `p` (`None` for a choice).
    pub fn number(&self, p: &Params) -> Option<f64> {
        match self.domain {
            Domain::Real { get, .. } => Some(get(p)),
            Domain::Count { get, .. } => Some(get(p) as f64),
            Domain::Choice { .. } => None,
        }
    }

    /// Sets a numeric value, a whole number rounded to the nearest (halves away from
    /// zero) and clamped to what a `usize` holds; returns the value used, or `None`
    /// for a choice. Ranges are not checked here (see `validate`).
    pub fn set_number(&self, p: &mut Params, value: f64) -> Option<f64> {
        match self.domain {
            Domain::Real { set, .. } => {
                set(p, value);
                Some(value)
            }
            Domain::Count { set, .. } => {
                let rounded = libm::round(value);
                let whole = if rounded.is_nan() || rounded <= 0.0 { 0 } else { rounded.min(1e15) as usize };
                set(p, whole);
                Some(whole as f64)
            }
            Domain::Choice { .. } => None,
        }
    }
}

const DEG: f64 = std::f64::consts::PI / 180.0;
const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

const fn slider(min: f64, max: f64, step: f64, unit: &'static str) -> Control {
    Control { min, max, step, scale: 1.0, unit }
}

const fn degrees(min: f64, max: f64, step: f64) -> Control {
    Control { min, max, step, scale: DEG, unit: "°" }
}

/// A real parameter: `field` is its place in [`Params`] (`ks`, `surface.a`,
/// `surface.pivot[0]`).
macro_rules! real {
    (
        key: $key:literal, label: $label:literal, unit: $unit:literal, group: $group:ident,
        range: [$min:expr, $max:expr], slider: $slider:expr, field: $head:ident $(.$rest:ident)* $([$index:literal])?,
    ) => {
        ParamSpec {
            key: $key,
            label: $label,
            unit: $unit,
            group: Group::$group,
            domain: Domain::Real {
                min: $min,
                max: $max,
                slider: $slider,
                get: |p| p.$head$(.$rest)*$([$index])?,
                set: |p, v| p.$head$(.$rest)*$([$index])? = v,
            },
        }
    };
}

/// A whole-number parameter (dimensionless): `field` is its field of [`Params`].
macro_rules! count {
    (
        key: $key:literal, label: $label:literal, group: $group:ident,
        range: [$min:expr, $max:expr], slider: $slider:expr, field: $field:ident,
    ) => {
        ParamSpec {
            key: $key,
            label: $label,
            unit: "",
            group: Group::$group,
            domain: Domain::Count {
                min: $min,
                max: $max,
                slider: $slider,
                get: |p| p.$field,
                set: |p, v| p.$field = v,
            },
        }
    };
}

/// A choice among the options of a [`Choice`] type: `field` is its place in [`Params`].
macro_rules! option {
    (
        key: $key:literal, label: $label:literal, group: $group:ident,
        options: $ty:ty, field: $head:ident $(.$rest:ident)*,
    ) => {
        ParamSpec {
            key: $key,
            label: $label,
            unit: "",
            group: Group::$group,
            domain: Domain::Choice {
                options: <$ty as Choice>::NAMES,
                get: |p| p.$head$(.$rest)*.name(),
                set: |p, name| match <$ty as Choice>::from_name(name) {
                    Some(v) => {
                        p.$head$(.$rest)* = v;
                        true
                    }
                    None => false,
                },
            },
        }
    };
}

/// Fewest time intervals (the end-point finite differences need four samples).
pub const MIN_STEPS: usize = 4;
/// Most time intervals of the motion.
pub const MAX_STEPS: usize = 200_000;
/// Most time intervals of the motion and the hold together (docs/model.md §10.1).
pub const MAX_SAMPLES_INTERVALS: usize = 400_000;
/// Most assumed modes.
pub const MAX_MODES: usize = 20;
/// Most beam samples in the output.
pub const MAX_BEAM_POINTS: usize = 1001;
/// Longest hold after the motion, s.
pub const MAX_DWELL: f64 = 20.0;

/// Every parameter, in the order of `flexarm defaults`.
pub static PARAMS: &[ParamSpec] = &[
    real! {
        key: "l1", label: "Link 1 length l1", unit: "m", group: More,
        range: [0.01, 10.0], slider: slider(0.1, 2.0, 0.01, "m"), field: l1,
    },
    real! {
        key: "l2", label: "Link 2 length l2", unit: "m", group: More,
        range: [0.01, 10.0], slider: slider(0.1, 2.0, 0.01, "m"), field: l2,
    },
    real! {
        key: "m1", label: "Link 1 mass m1 (no effect: the torques use I1, set below)", unit: "kg", group: More,
        range: [0.0, 1000.0], slider: slider(0.0, 5.0, 0.01, "kg"), field: m1,
    },
    real! {
        key: "i1", label: "Link 1 inertia I1", unit: "kg m^2", group: More,
        range: [0.0, 1000.0], slider: slider(0.0, 1.0, 0.001, "kg m²"), field: i1,
    },
    real! {
        key: "hub1_factor", label: "Hub 1 inertia / I1", unit: "", group: More,
        range: [0.0, 1000.0], slider: slider(0.0, 50.0, 0.5, ""), field: hub1_factor,
    },
    real! {
        key: "hub2_factor", label: "Hub 2 inertia / I2", unit: "", group: More,
        range: [0.0, 1000.0], slider: slider(0.0, 50.0, 0.5, ""), field: hub2_factor,
    },
    real! {
        key: "ei2", label: "Link 2 flexural rigidity EI", unit: "N m^2", group: Arm,
        range: [0.001, 1.0e6], slider: slider(0.2, 20.0, 0.05, "N m²"), field: ei2,
    },
    real! {
        key: "rho2", label: "Link 2 mass per length rho2", unit: "kg/m", group: Arm,
        range: [0.001, 1000.0], slider: slider(0.05, 2.0, 0.01, "kg/m"), field: rho2,
    },
    real! {
        key: "m3_start", label: "Tip mass at start m3", unit: "kg", group: Arm,
        range: [0.0, 100.0], slider: slider(0.01, 1.0, 0.01, "kg"), field: m3_start,
    },
    real! {
        key: "m3_growth", label: "Tip mass growth over T", unit: "", group: Arm,
        range: [-1.0, 100.0], slider: slider(0.0, 3.0, 0.05, "x m3"), field: m3_growth,
    },
    real! {
        key: "gyration_radius", label: "Tip radius of gyration K", unit: "m", group: Arm,
        range: [0.0, 1.0], slider: slider(0.0, 0.2, 0.005, "m"), field: gyration_radius,
    },
    real! {
        key: "ks", label: "Contact stiffness ks", unit: "N/m", group: Surface,
        range: [0.0, 1.0e6], slider: slider(0.0, 100.0, 0.5, "N/m"), field: ks,
    },
    real! {
        key: "duration", label: "Duration T", unit: "s", group: Motion,
        range: [0.01, 1000.0], slider: slider(1.0, 20.0, 0.1, "s"), field: duration,
    },
    real! {
        key: "dwell", label: "Hold after the motion", unit: "s", group: Motion,
        range: [0.0, MAX_DWELL], slider: slider(0.0, 5.0, 0.1, "s"), field: dwell,
    },
    count! {
        key: "steps", label: "Time steps of the motion", group: More,
        range: [MIN_STEPS, MAX_STEPS], slider: slider(100.0, 20_000.0, 100.0, ""), field: steps,
    },
    count! {
        key: "modes", label: "Number of modes", group: Motion,
        range: [1, MAX_MODES], slider: slider(1.0, 10.0, 1.0, ""), field: modes,
    },
    option! {
        key: "joint_profile", label: "Joint motion profile", group: Motion,
        options: JointProfile, field: joint_profile,
    },
    real! {
        key: "gaussian_sigma", label: "Width of the Gaussian profile", unit: "", group: More,
        range: [0.02, 1.0], slider: slider(0.05, 0.5, 0.005, "x T"), field: gaussian_sigma,
    },
    option! {
        key: "planning", label: "Planning", group: Motion,
        options: Planning, field: planning,
    },
    option! {
        key: "elbow", label: "Elbow", group: More,
        options: Elbow, field: elbow,
    },
    real! {
        key: "surface.a", label: "Surface curvature coefficient a", unit: "1/m", group: More,
        range: [-100.0, 100.0], slider: slider(-5.0, 5.0, 0.05, "1/m"), field: surface.a,
    },
    real! {
        key: "surface.b", label: "Surface slope coefficient b", unit: "", group: More,
        range: [-100.0, 100.0], slider: slider(-2.0, 2.0, 0.05, ""), field: surface.b,
    },
    real! {
        key: "surface.c", label: "Surface offset coefficient c", unit: "m", group: More,
        range: [-10.0, 10.0], slider: slider(-0.2, 0.2, 0.005, "m"), field: surface.c,
    },
    real! {
        key: "surface.pivot[0]", label: "Surface pivot x", unit: "m", group: More,
        range: [-100.0, 100.0], slider: slider(-1.5, 1.5, 0.01, "m"), field: surface.pivot[0],
    },
    real! {
        key: "surface.pivot[1]", label: "Surface pivot y", unit: "m", group: More,
        range: [-100.0, 100.0], slider: slider(-1.5, 1.5, 0.01, "m"), field: surface.pivot[1],
    },
    real! {
        key: "surface.alpha_start", label: "Surface angle at start", unit: "rad", group: Surface,
        range: [-TWO_PI, TWO_PI], slider: degrees(0.0, 360.0, 1.0), field: surface.alpha_start,
    },
    real! {
        key: "surface.alpha_end", label: "Surface angle at end", unit: "rad", group: Surface,
        range: [-TWO_PI, TWO_PI], slider: degrees(0.0, 360.0, 1.0), field: surface.alpha_end,
    },
    option! {
        key: "surface.profile", label: "Surface rotation profile", group: Motion,
        options: SurfaceProfile, field: surface.profile,
    },
    real! {
        key: "path.u_start", label: "Path start u", unit: "m", group: Surface,
        range: [-10.0, 10.0], slider: slider(-1.5, 1.2, 0.01, "m"), field: path.u_start,
    },
    real! {
        key: "path.u_end", label: "Path end u", unit: "m", group: Surface,
        range: [-10.0, 10.0], slider: slider(-1.5, 1.2, 0.01, "m"), field: path.u_end,
    },
    real! {
        key: "path.preload_depth", label: "Preload depth d", unit: "m", group: Surface,
        range: [-1.0, 1.0], slider: slider(-0.05, 0.1, 0.001, "m"), field: path.preload_depth,
    },
    option! {
        key: "formulation", label: "Formulation", group: Motion,
        options: Formulation, field: formulation,
    },
    option! {
        key: "contact", label: "Contact", group: Motion,
        options: Contact, field: contact,
    },
    option! {
        key: "replay", label: "Replay the torques", group: Motion,
        options: Replay, field: replay,
    },
    count! {
        key: "beam_points", label: "Beam samples in the output", group: More,
        range: [2, MAX_BEAM_POINTS], slider: slider(2.0, 201.0, 1.0, ""), field: beam_points,
    },
];

/// The row of a dotted key, if it is a parameter.
pub fn find(key: &str) -> Option<&'static ParamSpec> {
    PARAMS.iter().find(|s| s.key == key)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_control_lies_inside_its_allowed_range_and_holds_the_default() {
        let p = Params::default();
        for s in PARAMS {
            let (c, min, max) = match s.domain {
                Domain::Real { min, max, slider, .. } => (slider, min, max),
                Domain::Count { min, max, slider, .. } => (slider, min as f64, max as f64),
                Domain::Choice { .. } => continue,
            };
            assert!(c.min * c.scale >= min - 1e-12 && c.max * c.scale <= max + 1e-12, "{}", s.key);
            let v = s.number(&p).unwrap() / c.scale;
            assert!(v >= c.min - 1e-9 && v <= c.max + 1e-9, "{}: default {v} outside its slider", s.key);
        }
    }

    #[test]
    fn labels_are_ascii_so_their_ascii_lowercase_is_their_lowercase() {
        for s in PARAMS {
            assert!(s.label.is_ascii(), "{}: {:?}", s.key, s.label);
            assert_eq!(s.label.to_ascii_lowercase(), s.label.to_lowercase());
        }
    }

    #[test]
    fn keys_are_unique_and_setters_write_what_getters_read() {
        for (i, s) in PARAMS.iter().enumerate() {
            assert!(PARAMS[..i].iter().all(|o| o.key != s.key), "{} twice", s.key);
            let mut p = Params::default();
            match s.domain {
                Domain::Real { get, set, .. } => {
                    set(&mut p, 0.123);
                    assert_eq!(get(&p), 0.123, "{}", s.key);
                }
                Domain::Count { get, set, .. } => {
                    set(&mut p, 7);
                    assert_eq!(get(&p), 7, "{}", s.key);
                }
                Domain::Choice { options, get, set } => {
                    for o in options {
                        assert!(set(&mut p, o));
                        assert_eq!(get(&p), *o);
                    }
                    assert!(!set(&mut p, "no such option"));
                }
            }
        }
    }
}
