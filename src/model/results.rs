//! `Results`: every output of one simulation (MODEL.md section 8).

use std::borrow::Cow;

use serde::{Deserialize, Deserializer, Serialize, Serializer};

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

/// Whole-run figures and plain-language warnings (MODEL.md section 8).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Diagnostics {
    /// Largest |w(x, t)| over all samples, on a dense x grid refined at the maximum, m.
    pub max_abs_w: f64,
    /// max_abs_w / l2, dimensionless.
    pub max_abs_w_over_l2: f64,
    /// [t_first, t_last] of each run of samples with gap > 0, s.
    pub contact_lost_intervals: Vec<[f64; 2]>,
    /// Deepest penetration of the tip into the surface spring, max(0, -gap), m.
    pub peak_penetration: f64,
    /// Plain sentences where the results leave the model's assumptions.
    pub warnings: Vec<String>,
}

/// The time series of one simulation, one value per sample t_i unless noted.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Results {
    /// Sample times, s.
    pub t: Vec<f64>,
    /// Angle of link 1, rad.
    pub theta1: Vec<f64>,
    /// Angle of the virtual link 2 (chord), rad.
    pub theta2: Vec<f64>,
    /// Rate of theta1, rad/s.
    pub dtheta1: Vec<f64>,
    /// Rate of theta2, rad/s.
    pub dtheta2: Vec<f64>,
    /// Acceleration of theta1, rad/s^2.
    pub ddtheta1: Vec<f64>,
    /// Acceleration of theta2, rad/s^2.
    pub ddtheta2: Vec<f64>,
    /// Surface angle, rad.
    pub alpha: Vec<f64>,
    /// Tip position x, m.
    pub tip_x: Vec<f64>,
    /// Tip position y, m.
    pub tip_y: Vec<f64>,
    /// Closest surface point x, m.
    pub contact_x: Vec<f64>,
    /// Closest surface point y, m.
    pub contact_y: Vec<f64>,
    /// Signed gap (negative: penetration), m.
    pub gap: Vec<f64>,
    /// gap <= 0.
    pub in_contact: Vec<bool>,
    /// Contact force on the surface, x, N.
    pub fx: Vec<f64>,
    /// Contact force on the surface, y, N.
    pub fy: Vec<f64>,
    /// Normal force, positive pushing into the surface, N.
    #[serde(rename = "fn")]
    pub f_normal: Vec<f64>,
    /// Force of the link on the payload, F + m3 p-ddot, x, N.
    pub wrist_fx: Vec<f64>,
    /// Force of the link on the payload, y, N.
    pub wrist_fy: Vec<f64>,
    /// Joint torque conjugate to theta1, with the flexible terms, N m.
    pub tau1: Vec<f64>,
    /// Joint torque conjugate to theta2, with the flexible terms, N m.
    pub tau2: Vec<f64>,
    /// tau1 of the rigid model (w = 0), N m.
    pub tau1_rigid: Vec<f64>,
    /// tau2 of the rigid model (w = 0), N m.
    pub tau2_rigid: Vec<f64>,
    /// Motor 1 torque u1 = tau1 + tau2, N m.
    pub motor1: Vec<f64>,
    /// Motor 2 torque u2 = tau2, N m.
    pub motor2: Vec<f64>,
    /// Deflection at mid-span w(l2/2), m.
    pub w_mid: Vec<f64>,
    /// The beam_points x positions of the rows of w, m.
    pub beam_x: Vec<f64>,
    /// w(x, t): one row of beam_points values per sample, m.
    pub w: Table,
    /// Modal coordinates: one row of n values per sample.
    pub zeta: Table,
    /// Natural frequencies omega_k, rad/s (n values).
    pub omega: Vec<f64>,
    /// Whole-run figures and warnings.
    pub diagnostics: Diagnostics,
    /// The full params of this run.
    pub params: Params,
}

impl Results {
    /// The CSV export: `# ` comment lines with the diagnostics and warnings, a header
    /// of the scalar series' names, then one row per time sample (the command line's
    /// `--format csv` and the page's export are this text).
    pub fn to_csv(&self) -> String {
        let columns = self.scalar_columns();
        let d = &self.diagnostics;
        let mut out = String::with_capacity(self.t.len() * columns.len() * 20);
        out.push_str(&format!("# max_abs_w = {} m; max_abs_w_over_l2 = {}\n", d.max_abs_w, d.max_abs_w_over_l2));
        out.push_str(&format!("# peak_penetration = {} m\n", d.peak_penetration));
        for w in &d.warnings {
            out.push_str(&format!("# warning: {w}\n"));
        }
        let names: Vec<&str> = columns.iter().map(|(name, _)| *name).collect();
        out.push_str(&names.join(","));
        out.push('\n');
        for i in 0..self.t.len() {
            for (k, (_, column)) in columns.iter().enumerate() {
                if k > 0 {
                    out.push(',');
                }
                out.push_str(&column[i].to_string());
            }
            out.push('\n');
        }
        out
    }

    /// The scalar series in the order of MODEL.md section 8, with their names
    /// (`in_contact` as 1 or 0): the columns of a CSV export.
    pub fn scalar_columns(&self) -> Vec<(&'static str, Cow<'_, [f64]>)> {
        let flag: Vec<f64> = self.in_contact.iter().map(|&c| if c { 1.0 } else { 0.0 }).collect();
        vec![
            ("t", Cow::Borrowed(&self.t)),
            ("theta1", Cow::Borrowed(&self.theta1)),
            ("theta2", Cow::Borrowed(&self.theta2)),
            ("dtheta1", Cow::Borrowed(&self.dtheta1)),
            ("dtheta2", Cow::Borrowed(&self.dtheta2)),
            ("ddtheta1", Cow::Borrowed(&self.ddtheta1)),
            ("ddtheta2", Cow::Borrowed(&self.ddtheta2)),
            ("alpha", Cow::Borrowed(&self.alpha)),
            ("tip_x", Cow::Borrowed(&self.tip_x)),
            ("tip_y", Cow::Borrowed(&self.tip_y)),
            ("contact_x", Cow::Borrowed(&self.contact_x)),
            ("contact_y", Cow::Borrowed(&self.contact_y)),
            ("gap", Cow::Borrowed(&self.gap)),
            ("in_contact", Cow::Owned(flag)),
            ("fx", Cow::Borrowed(&self.fx)),
            ("fy", Cow::Borrowed(&self.fy)),
            ("fn", Cow::Borrowed(&self.f_normal)),
            ("wrist_fx", Cow::Borrowed(&self.wrist_fx)),
            ("wrist_fy", Cow::Borrowed(&self.wrist_fy)),
            ("tau1", Cow::Borrowed(&self.tau1)),
            ("tau2", Cow::Borrowed(&self.tau2)),
            ("tau1_rigid", Cow::Borrowed(&self.tau1_rigid)),
            ("tau2_rigid", Cow::Borrowed(&self.tau2_rigid)),
            ("motor1", Cow::Borrowed(&self.motor1)),
            ("motor2", Cow::Borrowed(&self.motor2)),
            ("w_mid", Cow::Borrowed(&self.w_mid)),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::Table;

    #[test]
    fn a_table_serialises_as_rows_and_reads_back() {
        let mut t = Table::with_capacity(3, 2);
        t.push_row(&[1.0, 2.0, 3.0]);
        t.push_zeroed_row()[1] = 5.0;
        assert_eq!((t.len(), t.columns()), (2, 3));
        assert_eq!(&t[1], &[0.0, 5.0, 0.0]);
        let json = serde_json::to_string(&t).unwrap();
        assert_eq!(json, "[[1.0,2.0,3.0],[0.0,5.0,0.0]]");
        assert_eq!(serde_json::from_str::<Table>(&json).unwrap(), t);
        assert!(serde_json::from_str::<Table>("[[1.0],[1.0,2.0]]").is_err());
    }
}
