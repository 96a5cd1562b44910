//! The charts by name, as the page asks for them (`draw(panel, ...)` in the bindings),
//! and the one place that says which builder makes which time chart, so that a
//! drawing, its description, its table and the cursor's readout all read the same
//! chart.

use super::chart::TimeChart;
use super::{
    compare_deflection_chart, compare_force_chart, compare_replay_chart, compare_torque_chart, deflection_chart,
    flex_torque_chart, force_chart, modal_chart, replay_chart, torque_chart, PlotError, Variant, View,
};
use crate::model::choice::{choice, Choice};
use crate::model::Results;

choice! {
    /// A chart of one run.
    RunPanel ("chart of a run") {
        /// Joint torques, flexible solid and rigid dashed (or the motor torques).
        Torque = "torque",
        /// Contact force (and the wrist force).
        Force = "force",
        /// The beam shape w(x) at six times and now.
        Beam = "beam",
        /// The arm and the surface now.
        Scene = "scene",
        /// The flexible part of the joint torques.
        FlexTorque = "flex_torque",
        /// The deflection at mid-span.
        Deflection = "deflection",
        /// The modal part of the mid-span deflection.
        Modal = "modal",
        /// The replay's tip error (docs/model.md §11).
        Replay = "replay",
    }
}

choice! {
    /// A chart of a comparison (the variants of one choice).
    ComparePanel ("chart of a comparison") {
        /// tau1 and tau2 (or u1 and u2) of every variant.
        Torque = "torque",
        /// The normal contact force of every variant.
        Force = "force",
        /// The mid-span deflection of every variant, the hold's vibration included.
        Deflection = "deflection",
        /// The beam shape of every variant now.
        Beam = "beam",
        /// The current variant's scene.
        Scene = "scene",
        /// The replay's tip error of every variant.
        Replay = "replay",
    }
}

/// The panel of a name, or an error that lists the names.
pub fn panel_named<P: Choice>(name: &str) -> Result<P, PlotError> {
    P::from_name(name).ok_or_else(|| {
        PlotError(format!("no chart named `{}`; charts: {}", crate::model::choice::cut(name), P::NAMES.join(", ")))
    })
}

/// The width that keeps every sample of a run's series in its chart's lines
/// ([`super::downsample`] keeps them all up to two a bucket).
pub fn full_width(r: &Results) -> usize {
    r.t.len().max(1)
}

/// The time chart of a panel, `None` for the beam and the scene (not time charts).
pub fn time_chart(r: &Results, panel: RunPanel, view: &View, width: usize) -> Option<Result<TimeChart, PlotError>> {
    Some(match panel {
        RunPanel::Torque => torque_chart(r, view, width),
        RunPanel::Force => force_chart(r, view, width),
        RunPanel::FlexTorque => flex_torque_chart(r, view, width),
        RunPanel::Deflection => deflection_chart(r, view, width),
        RunPanel::Modal => modal_chart(r, view, width),
        RunPanel::Replay => replay_chart(r, view, width),
        RunPanel::Beam | RunPanel::Scene => return None,
    })
}

/// The time chart of a comparison's panel, `None` for the beam and the scene.
pub fn compare_time_chart(
    runs: &[Variant],
    what: &str,
    panel: ComparePanel,
    view: &View,
    width: usize,
) -> Option<Result<TimeChart, PlotError>> {
    Some(match panel {
        ComparePanel::Torque => compare_torque_chart(runs, what, view, width),
        ComparePanel::Force => compare_force_chart(runs, what, view, width),
        ComparePanel::Deflection => compare_deflection_chart(runs, what, view, width),
        ComparePanel::Replay => compare_replay_chart(runs, what, view, width),
        ComparePanel::Beam | ComparePanel::Scene => return None,
    })
}
