//! The page's views and the charts each shows, one canvas each, in order: the one
//! table the page, the bindings' `draw` and the page tests read.

use serde::Serialize;

/// A chart, by the id the page and the bindings name it with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Panel {
    /// Joint (or motor) torques against time; in a sweep, their peaks.
    Torque,
    /// Contact force against time; in a sweep, its peak.
    Force,
    /// The beam's shape along link 2 at the cursor's time.
    Beam,
    /// The arm and the surface to scale at the cursor's time.
    Scene,
    /// tau - tau_rigid against time.
    FlexTorque,
    /// The mid-span deflection against time; in a sweep, the largest deflection.
    Deflection,
    /// The modal part of the mid-span deflection against time.
    Modal,
    /// Motor energy against the swept value.
    Energy,
    /// The replay's tip error (docs/model.md §11).
    Replay,
}

impl Panel {
    /// Every panel with its id.
    pub const ALL: [(Panel, &'static str); 9] = [
        (Panel::Torque, "torque"),
        (Panel::Force, "force"),
        (Panel::Beam, "beam"),
        (Panel::Scene, "scene"),
        (Panel::FlexTorque, "flex_torque"),
        (Panel::Deflection, "deflection"),
        (Panel::Modal, "modal"),
        (Panel::Energy, "energy"),
        (Panel::Replay, "replay"),
    ];

    /// The panel's id.
    pub fn id(self) -> &'static str {
        Panel::ALL.iter().find(|(p, _)| *p == self).map_or("", |(_, id)| id)
    }

    /// The panel of an id, if it is one.
    pub fn from_id(id: &str) -> Option<Panel> {
        Panel::ALL.iter().find(|(_, name)| *name == id).map(|(p, _)| *p)
    }
}

/// A chart of a view: which panel, and its name for screen readers.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct PanelSpec {
    /// The panel's id.
    pub id: &'static str,
    /// What the chart shows, as its accessible name.
    pub name: &'static str,
}

/// A view of the page: its id (in the link), its tab's label and its charts.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ViewSpec {
    /// The view's id, as the link writes it (`view=sweep`).
    pub id: &'static str,
    /// The tab's label.
    pub tab: &'static str,
    /// Its charts, one per canvas, in order.
    pub panels: &'static [PanelSpec],
    /// The replay's chart, on the next canvas while a replay runs.
    pub replay: PanelSpec,
}

const fn panel(id: &'static str, name: &'static str) -> PanelSpec {
    PanelSpec { id, name }
}

const REPLAY_IN_TIME: PanelSpec = panel("replay", "Tip error of the replayed torques against time");

/// The views, in the order of their tabs (the first opens unless a link says otherwise).
pub const VIEWS: [ViewSpec; 4] = [
    ViewSpec {
        id: "paper",
        tab: "Paper",
        panels: &[
            panel("torque", "Joint torques against time"),
            panel("force", "Contact force against time"),
            panel("beam", "Beam shape along link 2"),
            panel("scene", "The arm and the surface at the current time"),
        ],
        replay: REPLAY_IN_TIME,
    },
    ViewSpec {
        id: "flexible",
        tab: "Flexible effect",
        panels: &[
            panel("flex_torque", "Flexible part of the joint torques against time"),
            panel("deflection", "Deflection at mid-span against time"),
            panel("modal", "Modal part of the mid-span deflection against time"),
            panel("scene", "The arm and the surface at the current time"),
        ],
        replay: REPLAY_IN_TIME,
    },
    ViewSpec {
        id: "compare",
        tab: "Compare",
        panels: &[
            panel("torque", "Joint torques of each variant against time"),
            panel("force", "Contact force of each variant against time"),
            panel("beam", "Beam shape of each variant along link 2"),
            panel("scene", "The arm and the surface of the current variant at the current time"),
        ],
        replay: panel("replay", "Tip error of each variant's replayed torques against time"),
    },
    ViewSpec {
        id: "sweep",
        tab: "Sweep",
        panels: &[
            panel("torque", "Peak joint torques against the swept parameter"),
            panel("force", "Peak normal force against the swept parameter"),
            panel(
                "deflection",
                "Largest deflection, residual vibration and foreshortening against the swept parameter",
            ),
            panel("energy", "Motor energy against the swept parameter"),
        ],
        replay: panel("replay", "Tip error of the replay against the swept parameter"),
    },
];

/// The most canvases a view draws on: its charts and the replay's.
pub const MAX_CANVASES: usize = 5;
