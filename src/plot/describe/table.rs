//! The charts' numbers as tables: the series each time chart draws, as the CSV
//! export writes them (the same f64, named and in the units of the column table,
//! docs/model.md §8), at evenly spaced samples; the beam at the cursor, the scene as
//! one row, and a sweep's figures as its charts plot them.

use std::borrow::Cow;

use super::stop::{write_compare_stop, write_stop};
use super::words::Text;
use super::{DataTable, TableColumn};
use crate::model::choice::Choice;
use crate::model::sweep::SweepRow;
use crate::model::Results;
use crate::plot::sweep::{sweep_charts, SweepAxis, SweepPanel};
use crate::plot::{at, modal_mid_span, sample_index, tip_error_mm, ComparePanel, PlotError, RunPanel, Variant, View};

/// The most rows a table has.
pub const TABLE_ROWS: usize = 50;

/// At most [`TABLE_ROWS`] evenly spaced indices of `n` samples, the first and the
/// last included: round(k (n - 1) / (TABLE_ROWS - 1)), k = 0 .. TABLE_ROWS - 1.
pub fn thinned_indices(n: usize) -> Vec<usize> {
    if n <= TABLE_ROWS {
        return (0..n).collect();
    }
    let steps = TABLE_ROWS - 1;
    (0..TABLE_ROWS).map(|k| (k * (n - 1) + steps / 2) / steps).collect()
}

/// A column: its name, its unit and a value a sample (fewer where the series ends).
type Column<'a> = (TableColumn, Cow<'a, [f64]>);

fn column<'a>(name: &str, unit: &str, values: Cow<'a, [f64]>) -> Column<'a> {
    (TableColumn { name: name.to_string(), unit: unit.to_string() }, values)
}

/// The CSV's column `name` of a run (docs/model.md §8), named and in its units.
fn csv<'a>(r: &'a Results, name: &str) -> Result<Column<'a>, PlotError> {
    let (c, values) = r
        .series
        .columns()
        .into_iter()
        .find(|(c, _)| c.name == name)
        .ok_or_else(|| PlotError(format!("no column named `{name}`")))?;
    Ok(column(c.name, c.unit, values))
}

/// tau_j - tau_j_rigid of a run, N m, as the flexible view charts it (unmagnified).
fn flexible_part<'a>(r: &'a Results, j: usize) -> Column<'a> {
    let (tau, rigid, name) = if j == 1 {
        (&r.tau1, &r.tau1_rigid, "tau1 - tau1_rigid")
    } else {
        (&r.tau2, &r.tau2_rigid, "tau2 - tau2_rigid")
    };
    let values = tau.iter().zip(rigid).map(|(a, b)| a - b).collect::<Vec<_>>();
    column(name, "N m", Cow::Owned(values))
}

/// The rows of `columns` at the given sample indices (null where a series has ended).
fn rows_at(indices: &[usize], columns: &[Column]) -> Vec<Vec<Option<f64>>> {
    indices.iter().map(|&i| columns.iter().map(|(_, v)| v.get(i).copied()).collect()).collect()
}

/// A table of whole series, thinned; `caption` says what they are.
fn series_table(mut caption: Text, n: usize, columns: Vec<Column>) -> DataTable {
    let indices = thinned_indices(n);
    let rows = rows_at(&indices, &columns);
    if indices.len() < n {
        caption.s(", at ").int(indices.len()).s(" of the ").int(n);
        caption.s(" samples, evenly spaced, first and last included");
    } else {
        caption.s(", every sample");
    }
    DataTable { caption: caption.into_string(), columns: columns.into_iter().map(|(c, _)| c).collect(), rows }
}

/// Adds the stop's sentence to a torque table's caption where `said`: the CSV's numbers
/// hold the stop's impulse, and the caption says what it is (docs/model.md §6.1).
fn with_stop(table: &mut DataTable, said: bool, stop: Text) {
    if said {
        table.caption.push_str(". ");
        table.caption.push_str(&stop.into_string());
    }
}

/// "The series of the torque chart".
fn series_caption(panel: &str) -> Text {
    let mut t = Text::default();
    t.s("The series of the ").s(panel).s(" chart");
    t
}

/// The series a run's time chart draws, with the time first.
fn run_columns<'a>(r: &'a Results, panel: RunPanel, view: &View) -> Result<Vec<Column<'a>>, PlotError> {
    let names: &[&str] = match panel {
        RunPanel::Torque if view.motor => &["t", "motor1", "motor2"],
        RunPanel::Torque => &["t", "tau1", "tau2", "tau1_rigid", "tau2_rigid"],
        RunPanel::Force => &["t", "fn", "fx", "fy"],
        RunPanel::Deflection => &["t", "w_mid"],
        _ => &["t"],
    };
    let mut out = Vec::new();
    for name in names {
        out.push(csv(r, name)?);
    }
    match panel {
        RunPanel::Force if view.wrist => {
            let wrist = r.wrist_fx.iter().zip(&r.wrist_fy).map(|(x, y)| libm::hypot(*x, *y)).collect::<Vec<_>>();
            out.push(column("|wrist|", "N", Cow::Owned(wrist)));
        }
        RunPanel::FlexTorque => out.extend([flexible_part(r, 1), flexible_part(r, 2)]),
        RunPanel::Modal => out.push(column("modal part sum v_k(l2/2) zeta_k", "m", Cow::Owned(modal_mid_span(r)))),
        RunPanel::Replay => out.push(column("tip error |p_replay - p_plan|", "mm", Cow::Owned(tip_error_mm(r)?))),
        _ => {}
    }
    Ok(out)
}

/// The beam shape of a run at sample `i`, m.
fn beam_row(r: &Results, i: usize) -> Result<&[f64], PlotError> {
    r.w.row(i).ok_or_else(|| PlotError(format!("the beam shape has no sample {i}")))
}

/// The scene at sample `i` as one row: time, angles, tip, closest point, gap and fn.
fn scene_table(r: &Results, i: usize) -> Result<DataTable, PlotError> {
    let names = ["t", "theta1", "theta2", "alpha", "tip_x", "tip_y", "contact_x", "contact_y", "gap", "fn"];
    let mut columns = Vec::new();
    for name in names {
        columns.push(csv(r, name)?);
    }
    let mut caption = Text::default();
    caption.s("The scene at t = ").t(at(&r.t, i, "t")?);
    caption.s(" as one row: the angles, the tip p, the closest surface point r, the gap g and the normal force");
    Ok(DataTable {
        caption: caption.into_string(),
        rows: rows_at(&[i], &columns),
        columns: columns.into_iter().map(|(c, _)| c).collect(),
    })
}

/// The numbers of a chart of one run: the CSV's series at evenly spaced samples; the
/// beam as x against w at the cursor; the scene as one row at the cursor.
pub fn run_table(r: &Results, panel: RunPanel, view: &View) -> Result<DataTable, PlotError> {
    let i = sample_index(r, view)?;
    match panel {
        RunPanel::Scene => scene_table(r, i),
        RunPanel::Beam => {
            let w = beam_row(r, i)?;
            let columns = vec![column("x", "m", Cow::Borrowed(&r.beam_x[..])), column("w", "m", Cow::Borrowed(w))];
            let mut caption = Text::default();
            caption.s("The beam shape w(x) at the cursor, t = ").t(at(&r.t, i, "t")?);
            Ok(series_table(caption, r.beam_x.len(), columns))
        }
        _ => {
            let mut table = series_table(series_caption(panel.name()), r.t.len(), run_columns(r, panel, view)?);
            if matches!(panel, RunPanel::Torque | RunPanel::FlexTorque) {
                let mut stop = Text::default();
                with_stop(&mut table, write_stop(&mut stop, r), stop);
            }
            Ok(table)
        }
    }
}

/// The numbers of a chart of a comparison: each variant's series side by side (they
/// share one time grid), the beam of each at the cursor, or the current variant's scene.
pub fn comparison_table(
    runs: &[Variant],
    current: Option<&str>,
    panel: ComparePanel,
    view: &View,
) -> Result<DataTable, PlotError> {
    let first = runs.first().ok_or_else(|| PlotError("no variant ran".to_string()))?;
    let mut columns: Vec<Column> = Vec::new();
    // "tau1 (sine)": a column's name with its variant's.
    let named = |head: &str, variant: &str| {
        let mut t = Text::default();
        t.s(head).s(" (").s(variant).s(")");
        t.into_string()
    };
    match panel {
        ComparePanel::Scene => {
            let (_, r) = runs.iter().find(|(n, _)| Some(*n) == current).unwrap_or(first);
            return scene_table(r, sample_index(r, view)?);
        }
        ComparePanel::Beam => {
            let i = sample_index(first.1, view)?;
            columns.push(column("x", "m", Cow::Borrowed(&first.1.beam_x[..])));
            for (name, r) in runs {
                columns.push(column(&named("w", name), "m", Cow::Borrowed(beam_row(r, i)?)));
            }
            let mut caption = Text::default();
            caption.s("The beam shapes w(x) at t = ").t(at(&first.1.t, i, "t")?);
            return Ok(series_table(caption, first.1.beam_x.len(), columns));
        }
        ComparePanel::Torque | ComparePanel::Force | ComparePanel::Deflection | ComparePanel::Replay => {
            columns.push(csv(first.1, "t")?);
            let (own, keep) = match panel {
                ComparePanel::Torque => (RunPanel::Torque, 2),
                ComparePanel::Force => (RunPanel::Force, 1),
                ComparePanel::Deflection => (RunPanel::Deflection, 1),
                _ => (RunPanel::Replay, 1),
            };
            for (name, r) in runs {
                for (head, values) in run_columns(r, own, view)?.into_iter().skip(1).take(keep) {
                    columns.push((TableColumn { name: named(&head.name, name), unit: head.unit }, values));
                }
            }
        }
    }
    let mut caption = series_caption(panel.name());
    caption.s(" of every variant");
    let mut table = series_table(caption, first.1.t.len(), columns);
    let mut stop = Text::default();
    with_stop(&mut table, panel == ComparePanel::Torque && write_compare_stop(&mut stop, runs), stop);
    Ok(table)
}

/// The numbers of a sweep's chart as it plots them: the swept value (in the axis's
/// units) and each figure (null for a refused value).
pub fn sweep_table(panel: SweepPanel, rows: &[SweepRow], axis: &SweepAxis) -> DataTable {
    let charts = sweep_charts(panel, rows, axis);
    let value = TableColumn { name: axis.name.to_string(), unit: axis.unit.to_string() };
    let mut columns = vec![value];
    let mut figures: Vec<Vec<f64>> = Vec::new();
    for chart in &charts {
        for line in &chart.lines {
            columns.push(TableColumn { name: line.name.clone(), unit: line.unit.to_string() });
            figures.push(line.points.iter().map(|p| p.1).collect());
        }
    }
    let indices = thinned_indices(rows.len());
    let table_rows = indices
        .iter()
        .map(|&i| {
            let mut row = vec![rows.get(i).map(|r| r.value)];
            row.extend(figures.iter().map(|f| f.get(i).copied().filter(|y| y.is_finite())));
            row
        })
        .collect();
    let mut caption = Text::default();
    caption.s(charts.first().map_or("the sweep", |c| c.title.as_str())).s(" at ").int(indices.len());
    caption.s(" of the ").int(rows.len()).s(" swept values, as the chart plots them");
    DataTable { caption: caption.into_string(), columns, rows: table_rows }
}

#[cfg(test)]
mod tests {
    use super::thinned_indices;

    #[test]
    fn thinned_indices_are_evenly_spaced_with_both_ends() {
        assert_eq!(thinned_indices(3), [0, 1, 2]);
        for n in [51, 99, 2001, 400001] {
            let k = thinned_indices(n);
            assert_eq!((k.len(), k[0], k[49]), (50, 0, n - 1));
            let step = (n - 1) as f64 / 49.0;
            assert!(k.windows(2).all(|w| ((w[1] - w[0]) as f64 - step).abs() <= 1.0), "{n}: {k:?}");
        }
    }
}
