//! `Params`: every input of one simulation, with `Default` = docs/model.md §2.
//!
//! Partial input is allowed (missing keys take their defaults, also inside the nested
//! `surface` and `path` objects); unknown keys are rejected. Nothing here checks ranges:
//! that is [`crate::model::validate`], run by [`crate::model::simulate()`] before any
//! computation.

use serde::{Deserialize, Serialize};

use crate::model::choice::choice;
use crate::model::error::FlexError;

choice! {
    /// Rest-to-rest joint motion profile P(sigma) (docs/model.md §4).
    JointProfile ("joint motion profile") {
        /// Cycloidal: P = sigma - sin(2 pi sigma) / (2 pi).
        Sine = "sine",
        /// Quintic minimum jerk: P = 10 sigma^3 - 15 sigma^4 + 6 sigma^5.
        Polynomial = "polynomial",
        /// Gaussian velocity bell, shifted so that the velocity is zero at both ends.
        Gaussian = "gaussian",
        /// Septic: P = 35 sigma^4 - 84 sigma^5 + 70 sigma^6 - 20 sigma^7, jerk zero at both ends.
        Septic = "septic",
    }
}

choice! {
    /// Surface rotation profile Q(sigma), alpha = alpha_start + (alpha_end - alpha_start) Q.
    SurfaceProfile ("surface rotation profile") {
        /// Q = 0: the surface stays at alpha_start.
        Stationary = "stationary",
        /// Q = sin(pi sigma / 2).
        Sine = "sine",
        /// Q = the quintic of the joint profiles.
        Polynomial = "polynomial",
        /// Q = the Gaussian joint profile.
        Gaussian = "gaussian",
        /// Q = sigma^2.
        Parabolic = "parabolic",
    }
}

choice! {
    /// How theta1(t), theta2(t) are prescribed (docs/model.md §4, "Planning").
    Planning ("planning") {
        /// The paper: joint-space interpolation between the planned end points.
        Joint = "joint",
        /// The tip follows the offset curve of the stationary surface.
        Task = "task",
        /// As `Task`, but on the moving surface.
        Track = "track",
    }
}

choice! {
    /// Inverse-kinematics branch. "up" means sin(theta2 - theta1) < 0.
    Elbow ("elbow branch") {
        /// sin(theta2 - theta1) < 0.
        Up = "up",
        /// sin(theta2 - theta1) > 0.
        Down = "down",
    }
}

choice! {
    /// Which set of equations gives the torques (docs/model.md §7).
    Formulation ("formulation") {
        /// Dimensionally and physically consistent (the fixes of docs/model.md).
        Consistent = "consistent",
        /// The paper's equations as printed, where they can be computed at all.
        Paper = "paper",
    }
}

choice! {
    /// Whether the contact spring also pulls when the tip leaves the surface.
    Contact ("contact law") {
        /// The paper: F = ks (p - r) always.
        Bilateral = "bilateral",
        /// No force where the gap is open (g > 0).
        Unilateral = "unilateral",
    }
}

choice! {
    /// Which torques the forward model of docs/model.md §11 replays, if any.
    Replay ("replay") {
        /// No replay (nothing of it is computed).
        None = "none",
        /// The torques of the run's formulation, u1 = tau1 + tau2, u2 = tau2.
        Flexible = "flexible",
        /// The rigid torques, u1 = tau1_rigid + tau2_rigid, u2 = tau2_rigid.
        Rigid = "rigid",
    }
}

/// The parabolic surface S(u, alpha) = C + u t(alpha) + (a u^2 + b u + c) n(alpha)
/// (docs/model.md §3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SurfaceParams {
    /// Curvature coefficient a, 1/m.
    pub a: f64,
    /// Slope coefficient b, dimensionless.
    pub b: f64,
    /// Offset coefficient c, m.
    pub c: f64,
    /// Pivot point C the surface rotates about, m.
    pub pivot: [f64; 2],
    /// Surface angle at t = 0, rad.
    pub alpha_start: f64,
    /// Surface angle at t = T, rad.
    pub alpha_end: f64,
    /// Rotation profile Q(sigma).
    pub profile: SurfaceProfile,
}

impl Default for SurfaceParams {
    fn default() -> Self {
        Self {
            a: 0.5,
            b: 0.0,
            c: 0.0,
            pivot: [0.9, 0.2],
            alpha_start: 2.0 * std::f64::consts::PI / 3.0,
            alpha_end: 5.0 * std::f64::consts::PI / 6.0,
            profile: SurfaceProfile::Sine,
        }
    }
}

/// The planned task segment along the surface, in the surface coordinate u.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PathParams {
    /// Surface coordinate of the start point, m.
    pub u_start: f64,
    /// Surface coordinate of the end point, m.
    pub u_end: f64,
    /// Depth d of the planned tip inside the stationary surface, m.
    pub preload_depth: f64,
}

impl Default for PathParams {
    fn default() -> Self {
        Self { u_start: 0.0, u_end: 0.3, preload_depth: 0.02 }
    }
}

/// Every input of one simulation. `Default` is docs/model.md §2.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Params {
    /// Length of rigid link 1, m.
    pub l1: f64,
    /// Length of flexible link 2, m.
    pub l2: f64,
    /// Mass of link 1, kg (enters only through i1).
    pub m1: f64,
    /// Moment of inertia of link 1 about joint 1, kg m^2.
    pub i1: f64,
    /// Hub 1 inertia as a multiple of I1.
    pub hub1_factor: f64,
    /// Hub 2 inertia as a multiple of I2 = rho2 l2^3 / 3.
    pub hub2_factor: f64,
    /// Flexural rigidity EI of link 2, N m^2.
    pub ei2: f64,
    /// Mass per length of link 2, kg/m.
    pub rho2: f64,
    /// Tip mass at t = 0, kg.
    pub m3_start: f64,
    /// Relative growth of the tip mass over T: m3 = m3_start (1 + m3_growth t/T).
    pub m3_growth: f64,
    /// Radius of gyration K of the tip mass, m (I3 = m3 K^2).
    pub gyration_radius: f64,
    /// Contact spring stiffness ks, N/m.
    pub ks: f64,
    /// Duration T of the motion, s.
    pub duration: f64,
    /// The hold after the motion, s: the arm and the surface stay still while the
    /// beam goes on vibrating (docs/model.md §10.1).
    pub dwell: f64,
    /// Number of time intervals; samples t_i = i T / steps, i = 0..=steps.
    pub steps: usize,
    /// Number n of assumed modes.
    pub modes: usize,
    /// Joint motion profile.
    pub joint_profile: JointProfile,
    /// Width of the Gaussian velocity bell, as a fraction of T.
    pub gaussian_sigma: f64,
    /// How the joint motion is planned.
    pub planning: Planning,
    /// Inverse-kinematics branch.
    pub elbow: Elbow,
    /// The moving surface.
    pub surface: SurfaceParams,
    /// The planned task segment.
    pub path: PathParams,
    /// Torque equations: consistent or as printed.
    pub formulation: Formulation,
    /// Bilateral or unilateral contact spring.
    pub contact: Contact,
    /// Replay the torques through the forward model (docs/model.md §11).
    pub replay: Replay,
    /// Number of x samples of w(x, t) in the output.
    pub beam_points: usize,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            l1: 0.5,
            l2: 0.75,
            m1: 0.5,
            i1: 0.0834,
            hub1_factor: 10.0,
            hub2_factor: 10.0,
            ei2: 2.4507,
            rho2: 0.27,
            m3_start: 0.15,
            m3_growth: 1.0,
            gyration_radius: 0.05,
            ks: 10.0,
            duration: 5.0,
            dwell: 0.0,
            steps: 2000,
            modes: 3,
            joint_profile: JointProfile::Sine,
            gaussian_sigma: 1.0 / 6.0,
            planning: Planning::Joint,
            elbow: Elbow::Up,
            surface: SurfaceParams::default(),
            path: PathParams::default(),
            formulation: Formulation::Consistent,
            contact: Contact::Bilateral,
            replay: Replay::None,
            beam_points: 41,
        }
    }
}

impl Params {
    /// Parses params from JSON text; missing keys take their defaults.
    ///
    /// Unknown keys, duplicate keys, wrongly typed values, numbers beyond the range of
    /// finite numbers and names that are not options give [`FlexError::Parse`], whose
    /// message names the dotted key. Ranges are not checked here (see `validate`).
    pub fn from_json(text: &str) -> Result<Self, FlexError> {
        // Read as a stream first: only then do duplicate keys and numbers beyond f64
        // reach serde with the key they belong to (a `Value` keeps the last duplicate
        // and fails on 1e309 before it knows the key).
        let mut de = serde_json::Deserializer::from_str(text);
        let params: Params = serde_path_to_error::deserialize(&mut de).map_err(|e| {
            let path = e.path().to_string();
            let inner = e.inner();
            let message = match inner.classify() {
                serde_json::error::Category::Data => inner.to_string(),
                _ if inner.to_string().starts_with("number out of range") => {
                    "number out of range: beyond the largest finite number, about 1.8e308".to_string()
                }
                _ => format!("not valid JSON: {inner}"),
            };
            FlexError::from_path_error(&path, &message)
        })?;
        de.end().map_err(|e| FlexError::from_path_error("", &format!("not valid JSON: {e}")))?;
        // serde also reads a struct from an array, by position: refuse that as `from_value` does.
        let value: serde_json::Value =
            serde_json::from_str(text).map_err(|e| FlexError::from_path_error("", &format!("not valid JSON: {e}")))?;
        check_objects(&value)?;
        Ok(params)
    }

    /// Parses params from a JSON value; missing keys take their defaults. Errors are
    /// those of [`Params::from_json`] for the same JSON, naming the dotted key.
    pub fn from_value(value: serde_json::Value) -> Result<Self, FlexError> {
        check_objects(&value)?;
        Params::deserialize(&value).map_err(|_| {
            let (key, error) = refused_part(&value, String::new(), &|part| part);
            FlexError::from_path_error(&key, &error.to_string())
        })
    }

    /// Hub 1 inertia Ih1 = hub1_factor I1, kg m^2.
    pub fn hub1_inertia(&self) -> f64 {
        self.hub1_factor * self.i1
    }

    /// Mass of link 2, m2 = rho2 l2, kg.
    pub fn link2_mass(&self) -> f64 {
        self.rho2 * self.l2
    }

    /// Inertia of link 2 about joint 2, I2 = rho2 l2^3 / 3, kg m^2.
    pub fn link2_inertia(&self) -> f64 {
        self.rho2 * self.l2 * self.l2 * self.l2 / 3.0
    }

    /// Hub 2 inertia Ih2 = hub2_factor I2, kg m^2.
    pub fn hub2_inertia(&self) -> f64 {
        self.hub2_factor * self.link2_inertia()
    }

    /// Tip mass m3(t) = m3_start (1 + m3_growth t/T), kg, at sigma = t/T.
    pub fn tip_mass(&self, sigma: f64) -> f64 {
        self.m3_start * (1.0 + self.m3_growth * sigma)
    }

    /// Tip rotary inertia I3(t) = m3(t) K^2, kg m^2, at sigma = t/T.
    pub fn tip_inertia(&self, sigma: f64) -> f64 {
        self.tip_mass(sigma) * self.gyration_radius * self.gyration_radius
    }
}

/// Where serde refuses params, as its dotted key (`surface.pivot[1]`) and its error;
/// `value` stands at `key` in the params that `wrap` builds around it, and serde
/// refuses them.
///
/// serde reads an object's entries in order and stops at the first it refuses, so
/// that entry is the first one refused alone (in params holding nothing else); an
/// array's refused element is the first whose prefix is refused for more than its
/// length. A value is entered only where its place takes an empty object or array,
/// so an unknown key is named as itself. Only errors pay for this search.
fn refused_part(
    value: &serde_json::Value,
    key: String,
    wrap: &dyn Fn(serde_json::Value) -> serde_json::Value,
) -> (String, serde_json::Error) {
    use serde_json::Value;
    let refusal = |part: Value| Params::deserialize(&wrap(part)).err();
    let length_only = |e: &serde_json::Error| e.to_string().starts_with("invalid length");
    match value {
        Value::Object(map) if refusal(Value::Object(Default::default())).is_none() => {
            for (name, item) in map {
                let inner = |part: Value| wrap(Value::Object([(name.clone(), part)].into_iter().collect()));
                if Params::deserialize(&inner(item.clone())).is_err() {
                    let at = if key.is_empty() { name.clone() } else { format!("{key}.{name}") };
                    return refused_part(item, at, &inner);
                }
            }
        }
        Value::Array(items) if refusal(Value::Array(Vec::new())).is_none_or(|e| length_only(&e)) => {
            for end in 1..=items.len() {
                if let Some(e) = refusal(Value::Array(items[..end].to_vec())).filter(|e| !length_only(e)) {
                    return (format!("{key}[{}]", end - 1), e);
                }
            }
        }
        _ => {}
    }
    let error = refusal(value.clone()).unwrap_or_else(|| serde::de::Error::custom("refused"));
    (key, error)
}

/// serde would also read a struct from an array, by position: only objects have keys.
fn check_objects(value: &serde_json::Value) -> Result<(), FlexError> {
    for (param, part) in [("params", Some(value)), ("surface", value.get("surface")), ("path", value.get("path"))] {
        if part.is_some_and(|v| !v.is_object()) {
            return Err(FlexError::Parse {
                param: param.to_string(),
                message: "expected an object of named values, e.g. {\"ks\": 20}".to_string(),
            });
        }
    }
    Ok(())
}
