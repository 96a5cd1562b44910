//! Every chart in words and as a table, for readers who cannot see it (W3C WAI's
//! complex images: a short label and a long description), and the cursor's values as
//! one sentence. Each is computed from the chart the drawing functions build, at full
//! resolution (one point a sample), so the words and the picture cannot disagree; the
//! tables hold the CSV export's own numbers (docs/model.md §8) at evenly spaced samples;
//! a time chart's main series, thinned as drawn, are what the page plays as sound.

mod compare;
pub mod figures;
mod readout;
mod run;
mod sound;
mod stop;
mod sweeps;
mod table;
pub mod text;
pub mod words;

use serde::Serialize;

pub use compare::comparison_description;
pub use readout::{comparison_readout, run_readout};
pub use run::run_description;
pub use sound::{comparison_sound, run_sound, Sound, SoundSeries, SOUND_BUCKETS};
pub use stop::{stop_sentence, write_compare_stop, write_stop};
pub use sweeps::sweep_description;
pub use table::{comparison_table, run_table, sweep_table, thinned_indices, TABLE_ROWS};

/// A chart in words: a one-line label and a description of about 60 words.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Description {
    /// One line: what the chart shows.
    pub label: String,
    /// What is plotted with its axes and units, the extremes, the final values and
    /// what stands out (sign changes, the hold's oscillation, the warnings' spans).
    pub description: String,
}

/// One column of a chart's table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TableColumn {
    /// Its name: the CSV's column name where it is one, else what it is.
    pub name: String,
    /// Its unit ("" for none).
    pub unit: String,
}

/// A chart's numbers as a table: at most [`TABLE_ROWS`] rows; null where a chart has
/// a gap (a refused sweep value, the replay after its stop).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DataTable {
    /// What the table holds and at which samples.
    pub caption: String,
    /// The columns, each with its unit.
    pub columns: Vec<TableColumn>,
    /// The rows, one value a column.
    pub rows: Vec<Vec<Option<f64>>>,
}
