//! `Results`: every output of one simulation (docs/model.md §8 and §10), and the CSV
//! export.

use std::io::{self, Write};

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::model::choice::choice;
pub use crate::model::columns::{Column, Sample, Series, COLUMNS};
use crate::model::params::Params;

/// A matrix stored row after row in one flat buffer, one row per time sample.
/// Serialised as an array of rows; `as_slice` gives the flat values (for typed arrays).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Table {
    columns: usize,
    values: Vec<f64>,
}

impl Table {
    /// An empty table of `columns` columns with room for `rows` rows.
    pub fn with_capacity(columns: usize, rows: usize) -> Self {
        Table { columns, values: Vec::with_capacity(columns * rows) }
    }

    /// Appends one row; it must have `columns` values.
    pub fn push_row(&mut self, row: &[f64]) {
        debug_assert_eq!(row.len(), self.columns);
        self.values.extend_from_slice(row);
    }

    /// Appends a row of zeros and returns it, to be filled in place.
    pub fn push_zeroed_row(&mut self) -> &mut [f64] {
        let start = self.values.len();
        self.values.resize(start + self.columns, 0.0);
        &mut self.values[start..]
    }

    /// Number of columns.
    pub fn columns(&self) -> usize {
        self.columns
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.values.len().checked_div(self.columns).unwrap_or(0)
    }

    /// True without rows.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// The rows in order.
    pub fn rows(&self) -> impl Iterator<Item = &[f64]> {
        self.values.chunks_exact(self.columns.max(1))
    }

    /// Row `i`, if there is one.
    pub fn row(&self, i: usize) -> Option<&[f64]> {
        self.values.get(i * self.columns..(i + 1) * self.columns)
    }

    /// All values, row after row.
    pub fn as_slice(&self) -> &[f64] {
        &self.values
    }
}

impl std::ops::Index<usize> for Table {
    type Output = [f64];

    /// Row `i`.
    fn index(&self, i: usize) -> &[f64] {
        &self.values[i * self.columns..(i + 1) * self.columns]
    }
}

impl Serialize for Table {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_seq(self.rows())
    }
}

impl<'de> Deserialize<'de> for Table {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let rows = Vec::<Vec<f64>>::deserialize(deserializer)?;
        let columns = rows.first().map_or(0, Vec::len);
        if rows.iter().any(|r| r.len() != columns) {
            return Err(serde::de::Error::custom("rows of different lengths"));
        }
        Ok(Table { columns, values: rows.concat() })
    }
}

choice! {
    /// What a validity check found (docs/model.md §10.4), in the order warnings are listed.
    WarningKind ("warning kind") {
        /// max |w| / l2 above 5 %: beyond small-deflection theory.
        LargeDeflection = "large_deflection",
        /// The gap opens: the tip leaves the surface.
        ContactLost = "contact_lost",
        /// The torques change by more than 1 % when one mode is dropped.
        ModesNotConverged = "modes_not_converged",
        /// The tip is beyond the parabola's evolute: two surface points are locally nearest.
        ContactPointAmbiguous = "contact_point_ambiguous",
    }
}

/// One finding of the validity checks (docs/model.md §10.4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Warning {
    /// Which check.
    pub kind: WarningKind,
    /// One plain sentence.
    pub text: String,
    /// Start of the time span it concerns, s (null for the whole run).
    pub from: Option<f64>,
    /// End of the time span, s.
    pub to: Option<f64>,
    /// The figure checked, if there is one.
    pub value: Option<f64>,
}

/// The replay's figures (docs/model.md §11), present only when the replay runs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReplayDiagnostics {
    /// max |p_replay - p_plan| over the replayed samples, m.
    pub replay_tip_error: f64,
    /// max |fn_replay - fn| / max |fn| over the replayed samples (null if fn is 0 throughout).
    pub replay_force_error: Option<f64>,
    /// Time the replay stopped, more than 0.1 m off the plan, s (null if it did not).
    pub replay_stopped_at: Option<f64>,
}

/// Whole-run figures and validity warnings (docs/model.md §8 and §10).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Diagnostics {
    /// Largest |w(x, t)| over all samples, on a dense x grid refined at the maximum, m.
    pub max_abs_w: f64,
    /// max_abs_w / l2, dimensionless.
    pub max_abs_w_over_l2: f64,
    /// Largest shortening of the chord of an inextensible beam bent as w, 1/2 int w'^2,
    /// over all samples (the hold included), m: what the small-deflection model leaves
    /// out (docs/model.md §10.7).
    pub foreshortening: f64,
    /// foreshortening / l2.
    pub foreshortening_over_l2: f64,
    /// [t_first, t_last] of each run of samples with gap > 0, s.
    pub contact_lost_intervals: Vec<[f64; 2]>,
    /// Deepest penetration of the tip into the surface spring, max(0, -gap), m.
    pub peak_penetration: f64,
    /// Largest |sum v_k zeta_k| in the hold (from sample steps + 2), m; null for a hold
    /// of fewer than 4 samples.
    pub residual_vibration: Option<f64>,
    /// residual_vibration / l2.
    pub residual_vibration_over_l2: Option<f64>,
    /// Trapezoid rule of |u1 theta1-dot| + |u2 (theta2-dot - theta1-dot)| over all samples, J.
    pub motor_energy: f64,
    /// The same with the rigid torques, J.
    pub motor_energy_rigid: f64,
    /// Largest relative change of a joint torque over the motion when one mode is
    /// dropped; null for one mode.
    pub mode_change: Option<f64>,
    /// The replay's figures, when it runs.
    #[serde(flatten, default, skip_serializing_if = "Option::is_none")]
    pub replay: Option<ReplayDiagnostics>,
    /// What the validity checks found, ordered by kind and then by start time.
    pub warnings: Vec<Warning>,
}

/// The replayed motion on the time grid up to its stop (docs/model.md §11).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ReplaySeries {
    /// Sample times, s.
    pub t: Vec<f64>,
    /// Replayed theta1, rad.
    pub theta1: Vec<f64>,
    /// Replayed theta2 (the chord), rad.
    pub theta2: Vec<f64>,
    /// Replayed tip position x, m.
    pub tip_x: Vec<f64>,
    /// Replayed tip position y, m.
    pub tip_y: Vec<f64>,
    /// Normal contact force at the replayed tip, N.
    #[serde(rename = "fn")]
    pub f_normal: Vec<f64>,
}

impl ReplaySeries {
    /// The CSV columns the replay adds, named with the prefix `replay_`.
    pub const CSV_COLUMNS: [&'static str; 5] =
        ["replay_theta1", "replay_theta2", "replay_tip_x", "replay_tip_y", "replay_fn"];

    fn row(&self, i: usize) -> Option<[f64; 5]> {
        Some([
            *self.theta1.get(i)?,
            *self.theta2.get(i)?,
            *self.tip_x.get(i)?,
            *self.tip_y.get(i)?,
            *self.f_normal.get(i)?,
        ])
    }
}

/// Every output of one simulation: the per-sample series (see [`COLUMNS`]; read them
/// as `results.tau1` and so on), the beam shape, the modes and the diagnostics.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Results {
    /// The per-sample series.
    #[serde(flatten)]
    pub series: Series,
    /// The beam_points x positions of the rows of w, m.
    pub beam_x: Vec<f64>,
    /// w(x, t): one row of beam_points values per sample, m.
    pub w: Table,
    /// Modal coordinates: one row of n values per sample.
    pub zeta: Table,
    /// Natural frequencies omega_k, rad/s (n values).
    pub omega: Vec<f64>,
    /// The replayed motion, when `replay` is not "none".
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub replay: Option<ReplaySeries>,
    /// Whole-run figures and warnings.
    pub diagnostics: Diagnostics,
    /// The full params of this run.
    pub params: Params,
}

impl std::ops::Deref for Results {
    type Target = Series;

    /// The series, so that `results.tau1` reads a column.
    fn deref(&self) -> &Series {
        &self.series
    }
}

/// Writes a number as JSON does (shortest text that reads back to the same bits).
pub(crate) fn write_number(out: &mut Vec<u8>, buffer: &mut zmij::Buffer, value: f64) {
    if value.is_finite() {
        out.extend_from_slice(buffer.format_finite(value).as_bytes());
    } else {
        out.extend_from_slice(b"null");
    }
}

impl Results {
    /// The CSV export: `# ` comment lines with the diagnostics and warnings, a header
    /// of the column names, then one row per time sample (the command line's
    /// `--format csv` and the page's export are this text). Numbers are written as
    /// in JSON; `in_contact` as 1 or 0; with a replay, its columns (prefixed
    /// `replay_`) follow, empty after the replay's stop.
    pub fn to_csv(&self) -> String {
        let mut out = Vec::with_capacity(self.t.len() * COLUMNS.len() * 20);
        // Neither error can happen; matching them (not `expect`) keeps the Debug text of
        // io::Error and FromUtf8Error, and Rust's escaping of strings, out of the wasm.
        if self.write_csv(&mut out).is_err() {
            unreachable!("writing to memory cannot fail");
        }
        String::from_utf8(out).unwrap_or_else(|_| unreachable!("the CSV is ASCII"))
    }

    /// Writes the CSV export to `w`, in chunks.
    pub fn write_csv<W: Write + ?Sized>(&self, w: &mut W) -> io::Result<()> {
        let d = &self.diagnostics;
        let opt = |v: Option<f64>| v.map_or("null".to_string(), |x| x.to_string());
        writeln!(w, "# max_abs_w = {} m; max_abs_w_over_l2 = {}", d.max_abs_w, d.max_abs_w_over_l2)?;
        writeln!(
            w,
            "# foreshortening = {} m; foreshortening_over_l2 = {}",
            d.foreshortening, d.foreshortening_over_l2
        )?;
        writeln!(w, "# peak_penetration = {} m", d.peak_penetration)?;
        writeln!(
            w,
            "# residual_vibration = {} m; residual_vibration_over_l2 = {}",
            opt(d.residual_vibration),
            opt(d.residual_vibration_over_l2)
        )?;
        writeln!(w, "# motor_energy = {} J; motor_energy_rigid = {} J", d.motor_energy, d.motor_energy_rigid)?;
        writeln!(w, "# mode_change = {}", opt(d.mode_change))?;
        if let Some(r) = &d.replay {
            writeln!(
                w,
                "# replay_tip_error = {} m; replay_force_error = {}; replay_stopped_at = {}",
                r.replay_tip_error,
                opt(r.replay_force_error),
                opt(r.replay_stopped_at)
            )?;
        }
        for warning in &d.warnings {
            writeln!(w, "# warning: {}: {}", warning.kind, warning.text)?;
        }
        let mut header: Vec<&str> = COLUMNS.iter().map(|c| c.name).collect();
        if self.replay.is_some() {
            header.extend(ReplaySeries::CSV_COLUMNS);
        }
        writeln!(w, "{}", header.join(","))?;
        let columns = self.columns();
        let flag = COLUMNS.iter().position(|c| c.name == "in_contact");
        let mut buffer = zmij::Buffer::new();
        let mut line = Vec::with_capacity(64 * 1024);
        for i in 0..self.t.len() {
            for (k, (_, values)) in columns.iter().enumerate() {
                if k > 0 {
                    line.push(b',');
                }
                if Some(k) == flag {
                    line.push(if values[i] > 0.0 { b'1' } else { b'0' });
                } else {
                    write_number(&mut line, &mut buffer, values[i]);
                }
            }
            if let Some(replay) = &self.replay {
                let row = replay.row(i);
                for k in 0..ReplaySeries::CSV_COLUMNS.len() {
                    line.push(b',');
                    if let Some(row) = row {
                        write_number(&mut line, &mut buffer, row[k]);
                    }
                }
            }
            line.push(b'\n');
            if line.len() > 60 * 1024 {
                w.write_all(&line)?;
                line.clear();
            }
        }
        w.write_all(&line)
    }
}

#[cfg(test)]
mod tests {
    use super::{write_number, Table};
    use proptest::prelude::*;

    proptest! {
        /// The CSV's numbers are JSON's (serde_json's own text for the same value) and
        /// read back to the same bits, over every finite f64 bit pattern.
        #[test]
        fn csv_numbers_are_json_numbers(bits in any::<u64>()) {
            let value = f64::from_bits(bits);
            let mut out = Vec::new();
            write_number(&mut out, &mut zmij::Buffer::new(), value);
            let text = String::from_utf8(out).unwrap();
            if value.is_finite() {
                prop_assert_eq!(&text, &serde_json::to_string(&value).unwrap());
                prop_assert_eq!(text.parse::<f64>().unwrap().to_bits(), bits);
            } else {
                prop_assert_eq!(text, "null");
            }
        }
    }

    #[test]
    fn a_table_serialises_as_rows_and_reads_back() {
        let mut t = Table::with_capacity(3, 2);
        t.push_row(&[1.0, 2.0, 3.0]);
        t.push_zeroed_row()[1] = 5.0;
        assert_eq!((t.len(), t.columns()), (2, 3));
        assert_eq!(&t[1], &[0.0, 5.0, 0.0]);
        assert_eq!(t.row(2), None);
        let json = serde_json::to_string(&t).unwrap();
        assert_eq!(json, "[[1.0,2.0,3.0],[0.0,5.0,0.0]]");
        assert_eq!(serde_json::from_str::<Table>(&json).unwrap(), t);
        assert!(serde_json::from_str::<Table>("[[1.0],[1.0,2.0]]").is_err());
    }
}
