//! The page's views and the charts each shows, one canvas each, in order: the one
//! table the page and the page tests read. Each chart's id is a panel the bindings
//! draw for that view ([`super::RunPanel`], [`super::ComparePanel`],
//! [`super::sweep::SweepPanel`]; a test below checks it). Also the page's themes and
//! the ids of its controls.

use serde::Serialize;

/// A chart of a view: which panel, its name for screen readers, and whether it plots
/// against time (then its main series can be listened to: `sound(panel, ...)`).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct PanelSpec {
    /// The panel's id, as `draw(panel, ...)` takes it.
    pub id: &'static str,
    /// What the chart shows, as its accessible name.
    pub name: &'static str,
    /// Whether it is a time chart.
    pub time: bool,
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

/// A time chart.
const fn timed(id: &'static str, name: &'static str) -> PanelSpec {
    PanelSpec { id, name, time: true }
}

/// A chart against something else (x along the beam, the plane, a swept value).
const fn panel(id: &'static str, name: &'static str) -> PanelSpec {
    PanelSpec { id, name, time: false }
}

const REPLAY_IN_TIME: PanelSpec = timed("replay", "Tip error of the replayed torques against time");

/// The views, in the order of their tabs (the first opens unless a link says otherwise).
pub const VIEWS: [ViewSpec; 4] = [
    ViewSpec {
        id: "paper",
        tab: "Paper",
        panels: &[
            timed("torque", "Joint torques against time"),
            timed("force", "Contact force against time"),
            panel("beam", "Beam shape along link 2"),
            panel("scene", "The arm and the surface at the current time"),
        ],
        replay: REPLAY_IN_TIME,
    },
    ViewSpec {
        id: "flexible",
        tab: "Flexible effect",
        panels: &[
            timed("flex_torque", "Flexible part of the joint torques against time"),
            timed("deflection", "Deflection at mid-span against time"),
            timed("modal", "Modal part of the mid-span deflection against time"),
            panel("scene", "The arm and the surface at the current time"),
        ],
        replay: REPLAY_IN_TIME,
    },
    ViewSpec {
        id: "compare",
        tab: "Compare",
        panels: &[
            timed("torque", "Joint torques of each variant against time"),
            timed("force", "Contact force of each variant against time"),
            timed("deflection", "Deflection at mid-span of each variant against time"),
            panel("scene", "The arm and the surface of the current variant at the current time"),
        ],
        replay: timed("replay", "Tip error of each variant's replayed torques against time"),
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

/// While the animation plays, the page writes its link once in this many frames (and
/// when it pauses): a history write costs the main thread milliseconds, and browsers
/// throttle, then drop, more than about 200 in 10 s.
pub const PLAY_FRAMES_PER_URL_WRITE: usize = 30;

/// A theme of the page (`theme=...` in its link) and what it asks of the charts.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Theme {
    /// Its id, as the link writes it.
    pub id: &'static str,
    /// What it is for, as a label.
    pub label: &'static str,
    /// The thinnest chart line, CSS px.
    pub line_px: u32,
    /// The charts' text size against the default.
    pub text_scale: f64,
}

/// The page's themes besides its default one. The projector's text is 1.3 times the
/// default, so that with the titles' fixed 2 px more every text of a chart stays at
/// least 1.25 times its default size.
pub const THEMES: [Theme; 1] = [Theme {
    id: "projector",
    label: "Projector: high contrast, thick lines, large text",
    line_px: 3,
    text_scale: 1.3,
}];

/// The id of a parameter's control on the page: `ctl-` and its key with dots and
/// brackets as hyphens (`surface.pivot[0]` gives `ctl-surface-pivot-0`). The bindings
/// give it to the page in the parameter table; the page tests find the controls by it.
pub fn control_id(key: &str) -> String {
    format!("ctl-{}", key.replace(['.', '['], "-").replace(']', ""))
}

/// The theme of an id, if there is one.
pub fn theme(id: &str) -> Option<&'static Theme> {
    THEMES.iter().find(|t| t.id == id)
}

#[cfg(test)]
mod tests {
    use super::super::sweep::SweepPanel;
    use super::super::{ComparePanel, RunPanel};
    use super::{control_id, VIEWS};
    use crate::model::choice::Choice;

    #[test]
    fn every_chart_of_a_view_is_a_panel_its_drawing_knows() {
        for view in VIEWS {
            for panel in view.panels.iter().chain([&view.replay]) {
                let known = match view.id {
                    "compare" => ComparePanel::from_name(panel.id).is_some(),
                    "sweep" => SweepPanel::from_name(panel.id).is_some(),
                    _ => RunPanel::from_name(panel.id).is_some(),
                };
                assert!(known, "{}: {} is not a chart of that view", view.id, panel.id);
            }
            assert!(view.panels.len() < super::MAX_CANVASES);
        }
    }

    #[test]
    fn every_control_id_is_its_own_and_a_plain_html_id() {
        let ids: Vec<String> = crate::model::spec::PARAMS.iter().map(|s| control_id(s.key)).collect();
        assert_eq!(control_id("surface.pivot[0]"), "ctl-surface-pivot-0");
        for (i, id) in ids.iter().enumerate() {
            assert!(!ids[..i].contains(id), "{id} twice");
            assert!(id.chars().all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_'), "{id}");
        }
    }
}
