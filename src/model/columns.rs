//! The per-sample outputs (docs/model.md §8), declared once: JSON and CSV name, unit,
//! meaning, and how each is read off a solved sample. [`Series`] (the columns of
//! [`crate::model::Results`]), the CSV export, the finiteness check, the bindings and
//! the page all read this table: adding an output is one row of `columns!` below.

use std::borrow::Cow;

use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

use crate::model::kinematics::JointState;
use crate::model::surface::ClosestPoint;

/// One solved time sample: everything a column can read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Joint angles, rates and accelerations.
    pub joint: JointState,
    /// Surface angle alpha, rad.
    pub alpha: f64,
    /// Tip position p, m.
    pub tip: Vector2<f64>,
    /// The closest surface point, its normal and the gap.
    pub contact: ClosestPoint,
    /// Contact force on the surface F, N.
    pub force: Vector2<f64>,
    /// Force of the link on the payload, F + m3 p-ddot, N.
    pub wrist: Vector2<f64>,
    /// Rigid joint torques, N m.
    pub tau_rigid: Vector2<f64>,
    /// Joint torques with the flexible terms, N m.
    pub tau: Vector2<f64>,
    /// Deflection at mid-span, m.
    pub w_mid: f64,
}

/// One per-sample output.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Column {
    /// Its JSON key and CSV header.
    pub name: &'static str,
    /// Its unit ("" if dimensionless).
    pub unit: &'static str,
    /// What it is.
    pub doc: &'static str,
}

/// A column's values as numbers (a flag as 1 or 0).
pub trait ColumnValue: Copy {
    /// The values as f64, borrowed where they already are.
    fn numbers(values: &[Self]) -> Cow<'_, [f64]>;
}

impl ColumnValue for f64 {
    fn numbers(values: &[f64]) -> Cow<'_, [f64]> {
        Cow::Borrowed(values)
    }
}

impl ColumnValue for bool {
    fn numbers(values: &[bool]) -> Cow<'_, [f64]> {
        Cow::Owned(values.iter().map(|&b| if b { 1.0 } else { 0.0 }).collect())
    }
}

macro_rules! column_name {
    ($field:ident) => {
        stringify!($field)
    };
    ($field:ident $json:literal) => {
        $json
    };
}

macro_rules! columns {
    ($( $field:ident $(as $json:literal)? : $ty:ty, $unit:literal, $doc:literal, |$s:ident| $value:expr; )+) => {
        /// The per-sample series of one run, one value per time sample.
        #[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
        pub struct Series {
            $(
                #[doc = concat!($doc, " (", $unit, ").")]
                $( #[serde(rename = $json)] )?
                pub $field: Vec<$ty>,
            )+
        }

        /// Every per-sample output, in the order of docs/model.md §8.
        pub const COLUMNS: &[Column] = &[
            $( Column { name: column_name!($field $($json)?), unit: $unit, doc: $doc } ),+
        ];

        impl Series {
            /// Empty series with room for `samples` values each.
            pub fn with_capacity(samples: usize) -> Self {
                Series { $( $field: Vec::with_capacity(samples), )+ }
            }

            /// Appends one solved sample to every series.
            pub fn push(&mut self, sample: &Sample) {
                $( {
                    let $s = sample;
                    self.$field.push($value);
                } )+
            }

            /// Every column with its values as numbers, in the order of [`COLUMNS`].
            pub fn columns(&self) -> Vec<(&'static Column, Cow<'_, [f64]>)> {
                let values = [$( <$ty as ColumnValue>::numbers(&self.$field) ),+];
                COLUMNS.iter().zip(values).collect()
            }
        }
    };
}

columns! {
    t: f64, "s", "Sample time", |s| s.t;
    theta1: f64, "rad", "Angle of link 1", |s| s.joint.theta[0];
    theta2: f64, "rad", "Angle of the virtual link 2 (the chord)", |s| s.joint.theta[1];
    dtheta1: f64, "rad/s", "Rate of theta1", |s| s.joint.rate[0];
    dtheta2: f64, "rad/s", "Rate of theta2", |s| s.joint.rate[1];
    ddtheta1: f64, "rad/s^2", "Acceleration of theta1", |s| s.joint.accel[0];
    ddtheta2: f64, "rad/s^2", "Acceleration of theta2", |s| s.joint.accel[1];
    alpha: f64, "rad", "Surface angle", |s| s.alpha;
    tip_x: f64, "m", "Tip position x", |s| s.tip.x;
    tip_y: f64, "m", "Tip position y", |s| s.tip.y;
    contact_x: f64, "m", "Closest surface point x", |s| s.contact.point.x;
    contact_y: f64, "m", "Closest surface point y", |s| s.contact.point.y;
    gap: f64, "m", "Signed gap to the surface (negative: penetration)", |s| s.contact.gap;
    in_contact: bool, "", "gap <= 0 (1 or 0 in CSV)", |s| s.contact.gap <= 0.0;
    fx: f64, "N", "Contact force on the surface, x", |s| s.force.x;
    fy: f64, "N", "Contact force on the surface, y", |s| s.force.y;
    f_normal as "fn": f64, "N", "Normal contact force, positive pushing into the surface", |s| -s.force.dot(&s.contact.normal);
    wrist_fx: f64, "N", "Force of the link on the payload, F + m3 p-ddot, x", |s| s.wrist.x;
    wrist_fy: f64, "N", "Force of the link on the payload, y", |s| s.wrist.y;
    tau1: f64, "N m", "Joint torque conjugate to theta1, with the flexible terms", |s| s.tau[0];
    tau2: f64, "N m", "Joint torque conjugate to theta2, with the flexible terms", |s| s.tau[1];
    tau1_rigid: f64, "N m", "tau1 of the rigid model (w = 0)", |s| s.tau_rigid[0];
    tau2_rigid: f64, "N m", "tau2 of the rigid model (w = 0)", |s| s.tau_rigid[1];
    motor1: f64, "N m", "Motor 1 torque u1 = tau1 + tau2", |s| s.tau[0] + s.tau[1];
    motor2: f64, "N m", "Motor 2 torque u2 = tau2", |s| s.tau[1];
    w_mid: f64, "m", "Deflection at mid-span w(l2/2)", |s| s.w_mid;
}

impl Series {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// True without samples.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_names_every_series_once_in_json_order() {
        let json = serde_json::to_string(&Series::default()).unwrap();
        let mut at = 0;
        for c in COLUMNS {
            let key = format!("\"{}\":", c.name);
            let found = json[at..].find(&key).unwrap_or_else(|| panic!("{} missing or out of order in {json}", c.name));
            at += found + key.len();
        }
        assert_eq!(json.matches(":[]").count(), COLUMNS.len());
        assert_eq!(Series::default().columns().len(), COLUMNS.len());
    }
}
