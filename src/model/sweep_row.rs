//! One row of a sweep (docs/model.md §10.6), declared once: each whole-run figure with
//! its unit, meaning and how it is read off a run's results. [`SweepRow`] (its JSON),
//! [`SWEEP_COLUMNS`] (the CSV's header), the CSV's fields, the refused row, the
//! bindings' summaries and the compare table all come from the `figures!` list below:
//! adding a figure is one line of it.

use serde::{Deserialize, Serialize};

use crate::model::choice::Choice;
use crate::model::error::FlexError;
use crate::model::params::Replay;
use crate::model::results::{Results, WarningKind};

/// The largest |v|.
fn peak_abs(values: &[f64]) -> f64 {
    values.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// The largest |a - b|.
fn peak_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

/// A numeric figure of a sweep row, as tables label it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Figure {
    /// Its key in the row (JSON) and the CSV's header.
    pub key: &'static str,
    /// A short label for a table's header.
    pub label: &'static str,
    /// Its unit ("" if dimensionless).
    pub unit: &'static str,
}

macro_rules! figures {
    ($( $field:ident, $unit:literal, $label:literal, $doc:literal, |$r:ident| $value:expr; )+) => {
        /// One row of a sweep: the value used and the run's figures (all null, with the
        /// refusal's message, where the run was refused).
        #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
        pub struct SweepRow {
            /// The parameter's value for this run (a whole number for a count).
            pub value: f64,
            /// The refusal's message, if the run was refused.
            pub error: Option<String>,
            $(
                #[doc = concat!($doc, " (", $unit, ").")]
                pub $field: Option<f64>,
            )+
            /// The warning kinds present, sorted.
            pub warning_kinds: Option<Vec<WarningKind>>,
            /// The replay's tip error, m, when the base parameters ask for a replay.
            #[serde(default, skip_serializing_if = "Option::is_none")]
            pub replay_tip_error: Option<Option<f64>>,
        }

        /// The columns of a sweep's CSV and the keys of its JSON rows, in order (the
        /// replay's last, present only when it runs).
        pub const SWEEP_COLUMNS: &[&str] =
            &["value", "error", $( stringify!($field), )+ "warning_kinds", "replay_tip_error"];

        /// Each numeric figure of a row: its key, short label and unit, in column order.
        pub const SWEEP_FIGURES: &[Figure] = &[$( Figure { key: stringify!($field), label: $label, unit: $unit }, )+];

        impl SweepRow {
            /// The row of one run's results.
            pub fn of(value: f64, r: &Results) -> SweepRow {
                // Each kind once, in the order of the kinds' list (no sort needed).
                let kinds: Vec<WarningKind> = WarningKind::ALL
                    .iter()
                    .map(|(kind, _)| *kind)
                    .filter(|k| r.diagnostics.warnings.iter().any(|w| w.kind == *k))
                    .collect();
                let replay = r.params.replay != Replay::None;
                SweepRow {
                    value,
                    error: None,
                    $( $field: { let $r = r; $value }, )+
                    warning_kinds: Some(kinds),
                    replay_tip_error: replay
                        .then(|| r.diagnostics.replay.as_ref().map(|x| x.replay_tip_error)),
                }
            }

            /// The row of a refused run: its message and null figures.
            pub fn refused(value: f64, error: &FlexError, replay: bool) -> SweepRow {
                SweepRow {
                    value,
                    error: Some(error.to_string()),
                    $( $field: None, )+
                    warning_kinds: None,
                    replay_tip_error: replay.then_some(None),
                }
            }

            /// The numeric figures between `error` and `warning_kinds`, in the order of
            /// [`SWEEP_COLUMNS`].
            pub fn figures(&self) -> Vec<Option<f64>> {
                vec![$( self.$field ),+]
            }
        }
    };
}

figures! {
    peak_abs_tau1, "N m", "peak |tau1|",
        "max |tau1| over the motion, without the stop's sample when a hold follows (docs/model.md §6.1)",
        |r| Some(peak_abs(r.motion(&r.tau1)));
    peak_abs_tau2, "N m", "peak |tau2|", "max |tau2| over the motion", |r| Some(peak_abs(r.motion(&r.tau2)));
    peak_abs_motor1, "N m", "peak |u1|", "max |u1| over the motion", |r| Some(peak_abs(r.motion(&r.motor1)));
    peak_abs_motor2, "N m", "peak |u2|", "max |u2| over the motion", |r| Some(peak_abs(r.motion(&r.motor2)));
    peak_fn, "N", "peak fn", "max fn over every sample", |r| Some(r.f_normal.iter().fold(f64::NEG_INFINITY, |m, v| m.max(*v)));
    peak_abs_flex_tau1, "N m", "peak |tau1 - tau1 rigid|", "max |tau1 - tau1_rigid| over the motion",
        |r| Some(peak_abs_diff(r.motion(&r.tau1), &r.tau1_rigid));
    peak_abs_flex_tau2, "N m", "peak |tau2 - tau2 rigid|", "max |tau2 - tau2_rigid| over the motion",
        |r| Some(peak_abs_diff(r.motion(&r.tau2), &r.tau2_rigid));
    max_abs_w_over_l2, "", "max |w| / l2", "max |w| / l2", |r| Some(r.diagnostics.max_abs_w_over_l2);
    foreshortening, "m", "foreshortening",
        "Largest chord shortening of an inextensible beam bent as w (docs/model.md §10.7)",
        |r| Some(r.diagnostics.foreshortening);
    peak_penetration, "m", "peak penetration", "Deepest penetration", |r| Some(r.diagnostics.peak_penetration);
    residual_vibration, "m", "residual vibration",
        "Residual vibration in the hold (null without a hold of 4 samples or more)",
        |r| r.diagnostics.residual_vibration;
    motor_energy, "J", "motor energy", "Actuator energy", |r| Some(r.diagnostics.motor_energy);
    mode_change, "", "mode change", "Relative torque change with one mode fewer (null for one mode)",
        |r| r.diagnostics.mode_change;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_columns_are_the_json_keys_in_order() {
        let row = SweepRow {
            replay_tip_error: Some(None),
            ..SweepRow::refused(1.0, &FlexError::Request { param: "n".into(), message: "m".into() }, false)
        };
        let json = serde_json::to_string(&row).unwrap();
        let mut at = 0;
        for name in SWEEP_COLUMNS {
            let key = format!("\"{name}\":");
            let found = json[at..].find(&key).unwrap_or_else(|| panic!("{name} missing or out of order in {json}"));
            at += found + key.len();
        }
        assert_eq!(json.matches("\":").count(), SWEEP_COLUMNS.len());
        assert_eq!(row.figures().len(), SWEEP_COLUMNS.len() - 4);
    }
}
