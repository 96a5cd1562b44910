//! The parameter table: every input of [`Params`] once, with its dotted key, label,
//! unit, allowed range (docs/model.md §2) and the range of its control on the page.
//! Validation, sweeps, the command line's `--set`, the page's controls and its URL
//! hash all read this table; nothing else lists the parameters.

use serde::Serialize;

use crate::model::choice::Choice;
use crate::model::params::{Contact, Elbow, Formulation, JointProfile, Params, Planning, Replay, SurfaceProfile};

/// Which group of the page a parameter belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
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

/// What values a parameter takes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "type", rename_all = "lowercase")]
pub enum Domain {
    /// A finite real number in [min, max].
    Real {
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
    /// A whole number in [min, max].
    Count {
        /// Smallest allowed value.
        min: usize,
        /// Largest allowed value.
        max: usize,
    },
    /// One of the named options.
    Choice {
        /// The option names, in display order.
        options: &'static [&'static str],
    },
}

/// The slider of a numeric parameter: its range and step, in shown units
/// (shown = value / scale, e.g. degrees for an angle in radians).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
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

/// How to read and write a parameter of a [`Params`].
#[derive(Clone, Copy)]
pub enum Access {
    /// A real number.
    Real(fn(&Params) -> f64, fn(&mut Params, f64)),
    /// A whole number.
    Count(fn(&Params) -> usize, fn(&mut Params, usize)),
    /// A named option: the getter gives its name; the setter refuses an unknown name.
    Choice(fn(&Params) -> &'static str, fn(&mut Params, &str) -> bool),
}

/// One row of the parameter table.
#[derive(Clone, Copy, Serialize)]
pub struct ParamSpec {
    /// Dotted key, as in `flexarm defaults` (`surface.pivot[0]` for an array element).
    pub key: &'static str,
    /// What it is, for a label (ASCII, so lowercasing it needs no Unicode tables).
    pub label: &'static str,
    /// The unit of the value ("" if dimensionless).
    pub unit: &'static str,
    /// The page's group.
    pub group: Group,
    /// The allowed values.
    pub domain: Domain,
    /// The page's slider, for numeric parameters.
    pub control: Option<Control>,
    /// Whether the page shows a control for it by default (the others are in "More").
    pub primary: bool,
    /// Reads and writes the value.
    #[serde(skip)]
    pub access: Access,
}

impl std::fmt::Debug for ParamSpec {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.debug_struct("ParamSpec").field("key", &self.key).field("domain", &self.domain).finish()
    }
}

impl ParamSpec {
    /// True for real and whole-number parameters.
    pub fn is_numeric(&self) -> bool {
        !matches!(self.domain, Domain::Choice { .. })
    }

    /// The numeric value in `p` (`None` for a choice).
    pub fn number(&self, p: &Params) -> Option<f64> {
        match self.access {
            Access::Real(get, _) => Some(get(p)),
            Access::Count(get, _) => Some(get(p) as f64),
            Access::Choice(..) => None,
        }
    }

    /// Sets a numeric value, a whole number rounded to the nearest (halves away from
    /// zero) and clamped to what a `usize` holds; returns the value used, or `None`
    /// for a choice. Ranges are not checked here (see `validate`).
    pub fn set_number(&self, p: &mut Params, value: f64) -> Option<f64> {
        match self.access {
            Access::Real(_, set) => {
                set(p, value);
                Some(value)
            }
            Access::Count(_, set) => {
                let rounded = libm::round(value);
                let whole = if rounded.is_nan() || rounded <= 0.0 { 0 } else { rounded.min(1e15) as usize };
                set(p, whole);
                Some(whole as f64)
            }
            Access::Choice(..) => None,
        }
    }
}

const DEG: f64 = std::f64::consts::PI / 180.0;
const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

const fn slider(min: f64, max: f64, step: f64, unit: &'static str) -> Option<Control> {
    Some(Control { min, max, step, scale: 1.0, unit })
}

const fn degrees(min: f64, max: f64, step: f64) -> Option<Control> {
    Some(Control { min, max, step, scale: DEG, unit: "°" })
}

macro_rules! real {
    ($key:literal, $label:literal, $unit:literal, $group:ident, $primary:literal, [$min:expr, $max:expr], $control:expr, $($field:tt)+) => {
        ParamSpec {
            key: $key,
            label: $label,
            unit: $unit,
            group: Group::$group,
            domain: Domain::Real { min: $min, max: $max },
            control: $control,
            primary: $primary,
            access: Access::Real(|p| p.$($field)+, |p, v| p.$($field)+ = v),
        }
    };
}

macro_rules! count {
    ($key:literal, $label:literal, $group:ident, $primary:literal, [$min:expr, $max:expr], $control:expr, $field:ident) => {
        ParamSpec {
            key: $key,
            label: $label,
            unit: "",
            group: Group::$group,
            domain: Domain::Count { min: $min, max: $max },
            control: $control,
            primary: $primary,
            access: Access::Count(|p| p.$field, |p, v| p.$field = v),
        }
    };
}

macro_rules! option {
    ($key:literal, $label:literal, $group:ident, $ty:ty, $($field:tt)+) => {
        ParamSpec {
            key: $key,
            label: $label,
            unit: "",
            group: Group::$group,
            domain: Domain::Choice { options: <$ty as Choice>::NAMES },
            control: None,
            primary: true,
            access: Access::Choice(
                |p| p.$($field)+.name(),
                |p, name| match <$ty as Choice>::from_name(name) {
                    Some(v) => {
                        p.$($field)+ = v;
                        true
                    }
                    None => false,
                },
            ),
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
    real!("l1", "Link 1 length l1", "m", More, false, [0.01, 10.0], slider(0.1, 2.0, 0.01, "m"), l1),
    real!("l2", "Link 2 length l2", "m", More, false, [0.01, 10.0], slider(0.1, 2.0, 0.01, "m"), l2),
    real!(
        "m1",
        "Link 1 mass m1 (no effect: the torques use I1, set below)",
        "kg",
        More,
        false,
        [0.0, 1000.0],
        slider(0.0, 5.0, 0.01, "kg"),
        m1
    ),
    real!("i1", "Link 1 inertia I1", "kg m^2", More, false, [0.0, 1000.0], slider(0.0, 1.0, 0.001, "kg m²"), i1),
    real!("hub1_factor", "Hub 1 inertia / I1", "", More, false, [0.0, 1000.0], slider(0.0, 50.0, 0.5, ""), hub1_factor),
    real!("hub2_factor", "Hub 2 inertia / I2", "", More, false, [0.0, 1000.0], slider(0.0, 50.0, 0.5, ""), hub2_factor),
    real!(
        "ei2",
        "Link 2 flexural rigidity EI",
        "N m^2",
        Arm,
        true,
        [0.001, 1.0e6],
        slider(0.2, 20.0, 0.05, "N m²"),
        ei2
    ),
    real!(
        "rho2",
        "Link 2 mass per length rho2",
        "kg/m",
        Arm,
        true,
        [0.001, 1000.0],
        slider(0.05, 2.0, 0.01, "kg/m"),
        rho2
    ),
    real!("m3_start", "Tip mass at start m3", "kg", Arm, true, [0.0, 100.0], slider(0.01, 1.0, 0.01, "kg"), m3_start),
    real!(
        "m3_growth",
        "Tip mass growth over T",
        "",
        Arm,
        true,
        [-1.0, 100.0],
        slider(0.0, 3.0, 0.05, "x m3"),
        m3_growth
    ),
    real!(
        "gyration_radius",
        "Tip radius of gyration K",
        "m",
        Arm,
        true,
        [0.0, 1.0],
        slider(0.0, 0.2, 0.005, "m"),
        gyration_radius
    ),
    real!("ks", "Contact stiffness ks", "N/m", Surface, true, [0.0, 1.0e6], slider(0.0, 100.0, 0.5, "N/m"), ks),
    real!("duration", "Duration T", "s", Motion, true, [0.01, 1000.0], slider(1.0, 20.0, 0.1, "s"), duration),
    real!("dwell", "Hold after the motion", "s", Motion, true, [0.0, MAX_DWELL], slider(0.0, 5.0, 0.1, "s"), dwell),
    count!(
        "steps",
        "Time steps of the motion",
        More,
        false,
        [MIN_STEPS, MAX_STEPS],
        slider(100.0, 20_000.0, 100.0, ""),
        steps
    ),
    count!("modes", "Number of modes", Motion, true, [1, MAX_MODES], slider(1.0, 10.0, 1.0, ""), modes),
    option!("joint_profile", "Joint motion profile", Motion, JointProfile, joint_profile),
    real!(
        "gaussian_sigma",
        "Width of the Gaussian profile",
        "",
        More,
        false,
        [0.02, 1.0],
        slider(0.05, 0.5, 0.005, "x T"),
        gaussian_sigma
    ),
    option!("planning", "Planning", Motion, Planning, planning),
    option!("elbow", "Elbow", More, Elbow, elbow),
    real!(
        "surface.a",
        "Surface curvature coefficient a",
        "1/m",
        More,
        false,
        [-100.0, 100.0],
        slider(-5.0, 5.0, 0.05, "1/m"),
        surface.a
    ),
    real!(
        "surface.b",
        "Surface slope coefficient b",
        "",
        More,
        false,
        [-100.0, 100.0],
        slider(-2.0, 2.0, 0.05, ""),
        surface.b
    ),
    real!(
        "surface.c",
        "Surface offset coefficient c",
        "m",
        More,
        false,
        [-10.0, 10.0],
        slider(-0.2, 0.2, 0.005, "m"),
        surface.c
    ),
    real!(
        "surface.pivot[0]",
        "Surface pivot x",
        "m",
        More,
        false,
        [-100.0, 100.0],
        slider(-1.5, 1.5, 0.01, "m"),
        surface.pivot[0]
    ),
    real!(
        "surface.pivot[1]",
        "Surface pivot y",
        "m",
        More,
        false,
        [-100.0, 100.0],
        slider(-1.5, 1.5, 0.01, "m"),
        surface.pivot[1]
    ),
    real!(
        "surface.alpha_start",
        "Surface angle at start",
        "rad",
        Surface,
        true,
        [-TWO_PI, TWO_PI],
        degrees(0.0, 360.0, 1.0),
        surface.alpha_start
    ),
    real!(
        "surface.alpha_end",
        "Surface angle at end",
        "rad",
        Surface,
        true,
        [-TWO_PI, TWO_PI],
        degrees(0.0, 360.0, 1.0),
        surface.alpha_end
    ),
    option!("surface.profile", "Surface rotation profile", Motion, SurfaceProfile, surface.profile),
    real!(
        "path.u_start",
        "Path start u",
        "m",
        Surface,
        true,
        [-10.0, 10.0],
        slider(-1.5, 1.2, 0.01, "m"),
        path.u_start
    ),
    real!("path.u_end", "Path end u", "m", Surface, true, [-10.0, 10.0], slider(-1.5, 1.2, 0.01, "m"), path.u_end),
    real!(
        "path.preload_depth",
        "Preload depth d",
        "m",
        Surface,
        true,
        [-1.0, 1.0],
        slider(-0.05, 0.1, 0.001, "m"),
        path.preload_depth
    ),
    option!("formulation", "Formulation", Motion, Formulation, formulation),
    option!("contact", "Contact", Motion, Contact, contact),
    option!("replay", "Replay the torques", Motion, Replay, replay),
    count!(
        "beam_points",
        "Beam samples in the output",
        More,
        false,
        [2, MAX_BEAM_POINTS],
        slider(2.0, 201.0, 1.0, ""),
        beam_points
    ),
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
            let (Some(c), Domain::Real { min, max }) = (s.control, s.domain) else {
                if let (Some(c), Domain::Count { min, max }) = (s.control, s.domain) {
                    assert!(c.min >= min as f64 && c.max <= max as f64, "{}", s.key);
                }
                continue;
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
            match s.access {
                Access::Real(get, set) => {
                    set(&mut p, 0.123);
                    assert_eq!(get(&p), 0.123, "{}", s.key);
                }
                Access::Count(get, set) => {
                    set(&mut p, 7);
                    assert_eq!(get(&p), 7, "{}", s.key);
                }
                Access::Choice(get, set) => {
                    let Domain::Choice { options } = s.domain else { panic!("{}", s.key) };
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
