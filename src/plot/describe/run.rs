//! The charts of one run in words: the time charts from their lines at full
//! resolution, the beam shapes from their chart, the scene from the series it draws.

use super::stop::stop_sentence;
use super::words::{extremes, matching_mode, oscillation, sign_changes, Extremes, Oscillation, Text};
use super::Description;
use crate::model::choice::Choice;
use crate::model::Results;
use crate::plot::{
    at, auto_exaggeration, beam_chart, full_width, sample_index, time_chart, BandKind, Line, PlotError, Role, RunPanel,
    TimeChart, View,
};

/// The name of a main line in a description: its own; the replay's tip error with
/// the torques its legend names ("the tip error with the flexible torques").
fn described_name(panel: RunPanel, line: &Line) -> String {
    let mut t = Text::default();
    if panel == RunPanel::Replay {
        t.s("the ").s(&line.name).s(" with the ").s(&line.label);
    } else {
        t.s(&line.name);
    }
    t.into_string()
}

/// The magnification a line is drawn with (1 for none).
pub(super) fn scale_of(line: &Line) -> f64 {
    if line.scale.is_finite() && line.scale != 0.0 {
        line.scale
    } else {
        1.0
    }
}

/// A line's points as the data, without the magnification it is drawn with.
pub(super) fn data(line: &Line) -> Vec<(f64, f64)> {
    let scale = scale_of(line);
    line.points.iter().map(|(t, y)| (*t, y / scale)).collect()
}

/// The main lines of a chart (described in full, read out at the cursor, played), in order.
pub(super) fn main_lines(chart: &TimeChart) -> Vec<&Line> {
    chart.lines.iter().filter(|l| l.role == Role::Main).collect()
}

/// The hold after the motion: where the beam's free vibration starts, the modes, and
/// what the stop's impulse is.
pub(super) struct Hold<'a> {
    /// Its start, T, s.
    pub start: f64,
    /// The first sample of the free vibration, N + 2 (docs/model.md §10.2).
    pub free_from: usize,
    /// The natural frequencies, rad/s.
    pub omega: &'a [f64],
    /// The stop's sentence (docs/model.md §6.1), for the torque charts.
    pub stop: Option<String>,
    /// Whether its vibration's period may be said (a mystery may hide it).
    pub frequencies: bool,
}

/// The hold of a run, if it has one.
pub(super) fn hold_of<'a>(r: &'a Results, view: &View) -> Option<Hold<'a>> {
    (r.t.len() > r.params.steps + 1).then(|| Hold {
        start: r.params.duration,
        free_from: r.params.steps + 2,
        omega: &r.omega,
        stop: stop_sentence(r),
        frequencies: view.frequencies,
    })
}

/// The points (in time order) before the chart's stop, the motion's (docs/model.md
/// §6.1), where its range is the motion's; else every point.
pub(super) fn before_stop<'a>(chart: &TimeChart, points: &'a [(f64, f64)]) -> &'a [(f64, f64)] {
    match &chart.range {
        Some(range) => &points[..points.partition_point(|p| p.0 < range.stop_t)],
        None => points,
    }
}

/// "tau1: lowest -0.123 N m at 0.500 s, highest 0.456 N m at 1.20 s, last 0.0100 N m."
fn extremes_sentence(p: &mut Text, name: &str, points: &[(f64, f64)], unit: &str) {
    let m = p.sentence();
    p.s(name);
    match extremes(points) {
        None => p.s(" has no values."),
        Some(e) if e.min.1 == e.max.1 => p.s(" stays at ").n(e.min.1, unit).s("."),
        Some(e) => p
            .s(": lowest ")
            .n(e.min.1, unit)
            .s(" at ")
            .t(e.min.0)
            .s(", highest ")
            .n(e.max.1, unit)
            .s(" at ")
            .t(e.max.0)
            .s(", last ")
            .n(e.last.1, unit)
            .s("."),
    };
    p.require(m);
}

/// Requires the main lines' ranges over the motion of a chart with a hold, in short
/// (the stop's sentence follows it): "Before the stop, tau1 from -12.5 to 12.2 N m and
/// tau2 from -5.04 to 4.91 N m."
fn motion_sentence(p: &mut Text, motion: &[(&str, &[(f64, f64)])], unit: &str) {
    let m = p.sentence();
    p.s("Before the stop, ");
    for (i, (name, points)) in motion.iter().enumerate() {
        p.item(i, motion.len()).s(name);
        match extremes(points) {
            Some(e) => p.s(" from ").g(e.min.1).s(" to ").n(e.max.1, unit),
            None => p.s(" has no values"),
        };
    }
    p.s(".");
    p.require(m);
}

/// Offers the shaded spans other than the hold, by label: "Shaded: contact lost from
/// 1.00 s to 1.20 s", "contact lost 3 times, first from ...".
pub(super) fn bands_sentence(p: &mut Text, chart: &TimeChart) {
    let mut labels: Vec<&str> = Vec::new();
    for b in &chart.bands {
        if b.kind != BandKind::Hold && !labels.contains(&b.label.as_str()) {
            labels.push(&b.label);
        }
    }
    let m = p.sentence();
    for (i, label) in labels.iter().enumerate() {
        p.s(if i == 0 { "Shaded: " } else { "" }).item(i, labels.len());
        let mut spans = chart.bands.iter().filter(|b| b.label == *label);
        let Some(first) = spans.next() else { continue };
        let count = 1 + spans.count();
        if first.kind == BandKind::ReplayStopped {
            p.s("the replay ").s(label).s(", shaded after");
            continue;
        }
        p.s(label).s(" ");
        if count > 1 {
            p.count(count).s(", first ");
        }
        p.s("from ").t(first.from).s(" to ").t(first.to);
    }
    if !labels.is_empty() {
        p.s(".");
    }
    p.offer(m);
}

/// A time chart in words: its axes, its main lines' extremes and last values, the
/// warnings' spans, the hold's oscillation, the sign changes, the other lines' peaks.
pub(super) fn time_description(chart: &TimeChart, panel: RunPanel, hold: Option<&Hold>) -> Description {
    let unit = chart.y.unit;
    let mut label = Text::default();
    label.s(&chart.title).s(" against time, 0 to ").t(chart.t_end);
    let mut p = Text::default();
    let m = p.sentence();
    p.s(&chart.title).s(" (").s(unit).s(") against time, 0 to ").t(chart.t_end).s(".");
    p.require(m);
    let mut main: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    for line in main_lines(chart) {
        main.push((described_name(panel, line), data(line)));
    }
    // With a hold, a torque chart's figures are the motion's, before the stop (§6.1).
    let motion: Vec<(&str, &[(f64, f64)])> =
        main.iter().map(|(name, points)| (name.as_str(), before_stop(chart, points))).collect();
    let stop = chart.range.as_ref().zip(hold.and_then(|h| h.stop.as_deref()));
    match stop {
        Some((_, stop)) => {
            motion_sentence(&mut p, &motion, unit);
            let m = p.sentence();
            p.s(stop);
            p.require(m);
        }
        None => {
            for (name, points) in &motion {
                extremes_sentence(&mut p, name, points, unit);
            }
        }
    }
    // The magnification is required where the extremes are given as drawn; after the
    // stop's sentence it is offered.
    for line in chart.lines.iter().filter(|l| scale_of(l) != 1.0) {
        let m = p.sentence();
        p.s(&line.name).s(" is drawn magnified x ").g(scale_of(line)).s(".");
        if stop.is_some() {
            p.offer(m);
        } else {
            p.require(m);
        }
    }
    bands_sentence(&mut p, chart);
    if let Some(h) = hold {
        hold_sentence(&mut p, &main, unit, h);
    }
    let m = p.sentence();
    let mut any = false;
    for (name, points) in &motion {
        let (count, first) = match sign_changes(points) {
            (0, _) | (_, None) => continue,
            (count, Some(first)) => (count, first),
        };
        p.s(if any { "; " } else { "Sign changes: " }).s(name).s(" ");
        if count == 1 {
            p.s("once, at ");
        } else {
            p.count(count).s(", first at ");
        }
        p.t(first);
        any = true;
    }
    if any {
        p.s(".");
    }
    p.offer(m);
    let mut peaks: Vec<(&Line, Extremes)> = Vec::new();
    for line in chart.lines.iter().filter(|l| matches!(l.role, Role::Rigid | Role::Other)) {
        if let Some(e) = extremes(before_stop(chart, &data(line))) {
            peaks.push((line, e));
        }
    }
    let m = p.sentence();
    for (i, (line, e)) in peaks.iter().enumerate() {
        p.s(if i == 0 { "Peaks: " } else { "" }).item(i, peaks.len());
        p.s("|").s(&line.name).s("| ").n(e.peak.1.abs(), line.unit).s(" at ").t(e.peak.0);
    }
    if !peaks.is_empty() {
        p.s(".");
    }
    p.offer(m);
    for r in chart.lines.iter().filter(|l| l.role == Role::Reference) {
        let m = p.sentence();
        p.s("A dashed line marks the ").s(&r.name).s(".");
        p.offer(m);
    }
    Description { label: label.into_string(), description: p.into_string() }
}

/// Offers what the main lines do in the hold: each one's oscillation, its period and
/// the mode whose period it is, or that the hold shows none.
fn hold_sentence(p: &mut Text, main: &[(String, Vec<(f64, f64)>)], unit: &str, h: &Hold) {
    let mut swings: Vec<(&str, Oscillation)> = Vec::new();
    for (name, points) in main {
        let scale = extremes(points).map_or(0.0, |e| e.peak.1.abs());
        if let Some(o) = points.get(h.free_from..).and_then(|free| oscillation(free, scale)) {
            swings.push((name, o));
        }
    }
    let m = p.sentence();
    if swings.is_empty() {
        p.s("The hold starts at ").t(h.start).s(".");
    } else {
        p.s("In the hold from ").t(h.start).s(", ");
        for (i, (name, o)) in swings.iter().enumerate() {
            p.item(i, swings.len()).s(name).s(" oscillates with");
            // Its period gives the natural frequency, which a mystery may hide.
            if h.frequencies {
                p.s(" period ").t(o.period);
                if let Some((k, period)) = matching_mode(o.period, h.omega) {
                    p.s(" (2π/ω").int(k).s(" = ").t(period).s(")");
                }
                p.s(",");
            }
            p.s(" amplitude ").n(o.amplitude, unit);
        }
        p.s(".");
    }
    p.offer(m);
}

/// A chart of one run in words (`Beam` and `Scene` included).
pub fn run_description(r: &Results, panel: RunPanel, view: &View) -> Result<Description, PlotError> {
    if let Some(chart) = time_chart(r, panel, view, full_width(r)) {
        let hold = hold_of(r, view);
        return Ok(time_description(&chart?, panel, hold.as_ref()));
    }
    match panel {
        RunPanel::Beam => beam_description(r, view),
        _ => scene_description(r, view),
    }
}

/// The beam chart in words: its six shapes of the motion and the one now.
fn beam_description(r: &Results, view: &View) -> Result<Description, PlotError> {
    let chart = beam_chart(r, view)?;
    let now = sample_index(r, view)?;
    let t_now = at(&r.t, now, "t")?;
    let unit = chart.y.unit;
    let mut label = Text::default();
    label.s("Beam shape w(x) along link 2 at six times and now, ").t(t_now);
    let mut p = Text::default();
    let m = p.sentence();
    p.s("Beam shape w (").s(unit).s(") against x along link 2, 0 to ").n(chart.x_range.1, "m");
    p.s(", measured from the chord, so zero at both ends: six times of the motion and now, ").t(t_now).s(".");
    p.require(m);
    let peak = |l: &Line| extremes(&l.points).map(|e| e.peak);
    if let Some((x, w)) = chart.lines.last().and_then(peak) {
        let m = p.sentence();
        p.s("Now its largest deflection is ").n(w, unit).s(" at x = ").n(x, "m").s(".");
        p.require(m);
    }
    // The shape that bends most, the last of equals (as `Iterator::max_by`).
    let mut most: Option<(&Line, (f64, f64))> = None;
    for l in chart.lines.iter().take(chart.lines.len().saturating_sub(1)) {
        let Some(q) = peak(l) else { continue };
        if most.is_none_or(|(_, b)| q.1.abs().total_cmp(&b.1.abs()).is_ge()) {
            most = Some((l, q));
        }
    }
    if let Some((l, (x, w))) = most {
        let m = p.sentence();
        p.s("Of the six, the shape at ").s(&l.name).s(" bends most: ").n(w, unit).s(" at x = ").n(x, "m").s(".");
        p.offer(m);
    }
    Ok(Description { label: label.into_string(), description: p.into_string() })
}

/// The scene in words: where the arm, the tip, the surface and the contact are now.
pub(super) fn scene_description(r: &Results, view: &View) -> Result<Description, PlotError> {
    let i = sample_index(r, view)?;
    let t = at(&r.t, i, "t")?;
    let gap = at(&r.gap, i, "gap")?;
    let gain = view.exaggeration.unwrap_or_else(|| auto_exaggeration(r));
    let bend = r.w.row(i).map_or(0.0, |row| row.iter().fold(0.0f64, |m, w| m.max(w.abs())));
    let force = libm::hypot(at(&r.fx, i, "fx")?, at(&r.fy, i, "fy")?);
    let (theta1, theta2) = (at(&r.theta1, i, "theta1")?, at(&r.theta2, i, "theta2")?);
    let tip = (at(&r.tip_x, i, "tip")?, at(&r.tip_y, i, "tip")?);
    let alpha = at(&r.alpha, i, "alpha")?;
    let contact = (at(&r.contact_x, i, "contact")?, at(&r.contact_y, i, "contact")?);
    let mut p = Text::default();
    let m = p.sentence();
    p.s("At ").t(t).s(" link 1 points at ").deg(theta1).s(" and the chord of link 2 at ").deg(theta2);
    p.s(", from the X axis; link 2 bends by up to ").n(1e3 * bend, "mm").s(" (drawn x").shortest(gain).s(").");
    p.require(m);
    let m = p.sentence();
    p.s("The tip p is at (").g(tip.0).s(", ").g(tip.1).s(") m; the surface, turned to ").deg(alpha);
    p.s(", is nearest at r = (").g(contact.0).s(", ").g(contact.1).s(") m: gap g = ").n(gap, "m").s(", ");
    if gap < 0.0 {
        p.s("the tip ").n(-1e3 * gap, "mm").s(" inside it.");
    } else if gap > 0.0 {
        p.s("the tip ").n(1e3 * gap, "mm").s(" off it.");
    } else {
        p.s("the tip on it.");
    }
    p.require(m);
    let m = p.sentence();
    p.s("The contact force is ").n(force, "N").s(".");
    p.require(m);
    if let Some(s) = r.replay.as_ref().filter(|s| !s.t.is_empty()) {
        let j = i.min(s.t.len().min(s.tip_x.len()).min(s.tip_y.len()).saturating_sub(1));
        let dx = at(&s.tip_x, j, "replay tip_x")? - at(&r.tip_x, j, "tip_x")?;
        let dy = at(&s.tip_y, j, "replay tip_y")? - at(&r.tip_y, j, "tip_y")?;
        let stopped = if j < i { Some(at(&s.t, j, "replay t")?) } else { None };
        let m = p.sentence();
        p.s("The replay of the ").s(r.params.replay.name()).s(" torques puts the tip ");
        p.n(1e3 * libm::hypot(dx, dy), "mm").s(" from the plan");
        if let Some(stop) = stopped {
            p.s(" when it stopped at ").t(stop);
        }
        p.s(".");
        p.offer(m);
    }
    let mut label = Text::default();
    label.s("The arm and the surface at ").t(t);
    Ok(Description { label: label.into_string(), description: p.into_string() })
}
