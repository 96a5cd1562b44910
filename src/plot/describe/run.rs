//! The charts of one run in words: the time charts from their lines at full
//! resolution, the beam shapes from their chart, the scene from the series it draws.

use super::words::{
    degrees, extremes, list, matching_mode, oscillation, secs, sig3, sign_changes, times, unit_of, with_unit, Paragraph,
};
use super::Description;
use crate::model::choice::Choice;
use crate::model::Results;
use crate::plot::{
    at, auto_exaggeration, beam_chart, full_width, sample_index, time_chart, Line, PlotError, RunPanel, TimeChart, View,
};

/// How many of a time chart's lines are its main series (described in full and read
/// out at the cursor); the others are summarised by their peaks.
pub(super) fn primary_lines(panel: RunPanel) -> usize {
    match panel {
        RunPanel::Torque | RunPanel::FlexTorque => 2,
        _ => 1,
    }
}

/// The name of a line in words: its label without the magnification it is drawn
/// with; the replay's line (labelled by the torques it replays) as the tip error.
pub(super) fn line_name(panel: RunPanel, line: &Line) -> String {
    let label = line.label.split(", x ").next().unwrap_or(&line.label);
    match panel {
        RunPanel::Replay => format!("the tip error with the {label}"),
        _ => label.to_string(),
    }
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

/// A line of constant value: a reference (the replay's stop), not data.
pub(super) fn is_reference(line: &Line) -> bool {
    let mut ys = line.points.iter().map(|p| p.1);
    ys.next().is_some_and(|first| ys.all(|y| y == first)) && line.dashed
}

/// The hold after the motion: where the beam's free vibration starts and the modes.
pub(super) struct Hold<'a> {
    /// Its start, T, s.
    pub start: f64,
    /// The first sample of the free vibration, N + 2 (docs/model.md §10.2).
    pub free_from: usize,
    /// The natural frequencies, rad/s.
    pub omega: &'a [f64],
}

/// The hold of a run, if it has one.
pub(super) fn hold_of(r: &Results) -> Option<Hold<'_>> {
    (r.t.len() > r.params.steps + 1).then(|| Hold {
        start: r.params.duration,
        free_from: r.params.steps + 2,
        omega: &r.omega,
    })
}

/// "tau1: lowest -0.123 N m at 0.500 s, highest 0.456 N m at 1.20 s, last 0.0100 N m."
fn extremes_sentence(name: &str, points: &[(f64, f64)], unit: &str) -> String {
    let Some(e) = extremes(points) else { return format!("{name} has no values.") };
    if e.min.1 == e.max.1 {
        return format!("{name} stays at {}.", with_unit(e.min.1, unit));
    }
    format!(
        "{name}: lowest {} at {}, highest {} at {}, last {}.",
        with_unit(e.min.1, unit),
        secs(e.min.0),
        with_unit(e.max.1, unit),
        secs(e.max.0),
        with_unit(e.last.1, unit)
    )
}

/// The shaded spans other than the hold, by label: "contact lost from 1.00 s to
/// 1.20 s", "contact lost 3 times, first from ...".
pub(super) fn bands_sentence(chart: &TimeChart) -> Option<String> {
    let mut labels: Vec<&str> = Vec::new();
    for b in chart.bands.iter().filter(|b| b.label != "hold") {
        if !labels.contains(&b.label.as_str()) {
            labels.push(&b.label);
        }
    }
    let items: Vec<String> = labels
        .iter()
        .filter_map(|label| {
            let spans: Vec<_> = chart.bands.iter().filter(|b| b.label == *label).collect();
            let first = spans.first()?;
            let span = format!("from {} to {}", secs(first.from), secs(first.to));
            Some(match spans.len() {
                _ if label.starts_with("stopped") => format!("the replay {label}, shaded after"),
                1 => format!("{label} {span}"),
                n => format!("{label} {}, first {span}", times(n)),
            })
        })
        .collect();
    (!items.is_empty()).then(|| format!("Shaded: {}.", list(&items)))
}

/// A time chart in words: its axes, its main lines' extremes and last values, the
/// warnings' spans, the hold's oscillation, the sign changes, the other lines' peaks.
pub(super) fn time_description(
    chart: &TimeChart,
    primary: usize,
    name: impl Fn(&Line) -> String,
    hold: Option<&Hold>,
) -> Description {
    let unit = unit_of(&chart.y_label);
    let span = format!("against time, 0 to {}", secs(chart.t_end));
    let label = format!("{} {span}", chart.title);
    let mut p = Paragraph::default();
    p.require(format!("{} ({unit}) {span}.", chart.title));
    let lines: Vec<&Line> = chart.lines.iter().filter(|l| !is_reference(l)).collect();
    let (main, rest) = lines.split_at(primary.min(lines.len()));
    let main: Vec<(String, Vec<(f64, f64)>)> = main.iter().map(|l| (name(l), data(l))).collect();
    for (n, points) in &main {
        p.require(extremes_sentence(n, points, unit));
    }
    for line in chart.lines.iter().filter(|l| scale_of(l) != 1.0) {
        p.require(format!("{} is drawn magnified x {}.", line_name(RunPanel::Torque, line), sig3(scale_of(line))));
    }
    if let Some(s) = bands_sentence(chart) {
        p.offer(s);
    }
    if let Some(h) = hold {
        p.offer(hold_sentence(&main, unit, h));
    }
    let changes: Vec<String> = main
        .iter()
        .filter_map(|(n, points)| match sign_changes(points) {
            (0, _) | (_, None) => None,
            (1, Some(t)) => Some(format!("{n} once, at {}", secs(t))),
            (k, Some(t)) => Some(format!("{n} {}, first at {}", times(k), secs(t))),
        })
        .collect();
    if !changes.is_empty() {
        p.offer(format!("Sign changes: {}.", changes.join("; ")));
    }
    let peaks: Vec<String> = rest
        .iter()
        .filter_map(|l| {
            let e = extremes(&data(l))?;
            let shown = if l.label.starts_with('|') { l.label.clone() } else { format!("|{}|", l.label) };
            Some(format!("{shown} {} at {}", with_unit(e.peak.1.abs(), unit), secs(e.peak.0)))
        })
        .collect();
    if !peaks.is_empty() {
        p.offer(format!("Peaks: {}.", list(&peaks)));
    }
    for r in chart.lines.iter().filter(|l| is_reference(l)) {
        p.offer(format!("A dashed line marks the {}.", r.label));
    }
    Description { label, description: p.text() }
}

/// What the main lines do in the hold: each one's oscillation, its period and the
/// mode whose period it is, or that the hold shows none.
fn hold_sentence(main: &[(String, Vec<(f64, f64)>)], unit: &str, h: &Hold) -> String {
    let parts: Vec<String> = main
        .iter()
        .filter_map(|(n, points)| {
            let scale = extremes(points).map_or(0.0, |e| e.peak.1.abs());
            let o = oscillation(points.get(h.free_from..)?, scale)?;
            let mode = match matching_mode(o.period, h.omega) {
                Some((k, p)) => format!(" (2π/ω{k} = {})", secs(p)),
                None => String::new(),
            };
            Some(format!(
                "{n} oscillates with period {}{mode}, amplitude {}",
                secs(o.period),
                with_unit(o.amplitude, unit)
            ))
        })
        .collect();
    if parts.is_empty() {
        return format!("The hold starts at {}.", secs(h.start));
    }
    format!("In the hold from {}, {}.", secs(h.start), list(&parts))
}

/// A chart of one run in words (`Beam` and `Scene` included).
pub fn run_description(r: &Results, panel: RunPanel, view: &View) -> Result<Description, PlotError> {
    if let Some(chart) = time_chart(r, panel, view, full_width(r)) {
        let hold = hold_of(r);
        return Ok(time_description(&chart?, primary_lines(panel), |l| line_name(panel, l), hold.as_ref()));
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
    let t_now = secs(at(&r.t, now, "t")?);
    let unit = unit_of(&chart.y_label);
    let label = format!("Beam shape w(x) along link 2 at six times and now, {t_now}");
    let mut p = Paragraph::default();
    p.require(format!(
        "Beam shape w ({unit}) against x along link 2, 0 to {}, measured from the chord, so zero at both ends: \
         six times of the motion and now, {t_now}.",
        with_unit(chart.x_range.1, "m")
    ));
    let peak = |l: &Line| extremes(&l.points).map(|e| e.peak);
    if let Some((x, w)) = chart.lines.last().and_then(peak) {
        p.require(format!("Now its largest deflection is {} at x = {}.", with_unit(w, unit), with_unit(x, "m")));
    }
    let times_of: Vec<(&Line, (f64, f64))> =
        chart.lines.iter().take(chart.lines.len().saturating_sub(1)).filter_map(|l| Some((l, peak(l)?))).collect();
    if let Some((l, (x, w))) = times_of.iter().max_by(|a, b| a.1 .1.abs().total_cmp(&b.1 .1.abs())) {
        p.offer(format!(
            "Of the six, the shape at {} bends most: {} at x = {}.",
            l.label,
            with_unit(*w, unit),
            with_unit(*x, "m")
        ));
    }
    Ok(Description { label, description: p.text() })
}

/// The scene in words: where the arm, the tip, the surface and the contact are now.
pub(super) fn scene_description(r: &Results, view: &View) -> Result<Description, PlotError> {
    let i = sample_index(r, view)?;
    let t = secs(at(&r.t, i, "t")?);
    let point = |x: &[f64], y: &[f64], name: &str| -> Result<String, PlotError> {
        Ok(format!("({}, {}) m", sig3(at(x, i, name)?), sig3(at(y, i, name)?)))
    };
    let gap = at(&r.gap, i, "gap")?;
    let gain = view.exaggeration.unwrap_or_else(|| auto_exaggeration(r));
    let bend = r.w.row(i).map_or(0.0, |row| row.iter().fold(0.0f64, |m, w| m.max(w.abs())));
    let force = libm::hypot(at(&r.fx, i, "fx")?, at(&r.fy, i, "fy")?);
    let contact = if gap < 0.0 {
        format!("the tip {} inside it", with_unit(-1e3 * gap, "mm"))
    } else if gap > 0.0 {
        format!("the tip {} off it", with_unit(1e3 * gap, "mm"))
    } else {
        "the tip on it".to_string()
    };
    let mut p = Paragraph::default();
    p.require(format!(
        "At {t} link 1 points at {} and the chord of link 2 at {}, from the X axis; link 2 bends by up to {} (drawn x{gain}).",
        degrees(at(&r.theta1, i, "theta1")?),
        degrees(at(&r.theta2, i, "theta2")?),
        with_unit(1e3 * bend, "mm"),
    ));
    p.require(format!(
        "The tip p is at {}; the surface, turned to {}, is nearest at r = {}: gap g = {}, {contact}.",
        point(&r.tip_x, &r.tip_y, "tip")?,
        degrees(at(&r.alpha, i, "alpha")?),
        point(&r.contact_x, &r.contact_y, "contact")?,
        with_unit(gap, "m"),
    ));
    p.require(format!("The contact force is {}.", with_unit(force, "N")));
    if let Some(s) = r.replay.as_ref().filter(|s| !s.t.is_empty()) {
        let j = i.min(s.t.len().min(s.tip_x.len()).min(s.tip_y.len()).saturating_sub(1));
        let dx = at(&s.tip_x, j, "replay tip_x")? - at(&r.tip_x, j, "tip_x")?;
        let dy = at(&s.tip_y, j, "replay tip_y")? - at(&r.tip_y, j, "tip_y")?;
        let off = 1e3 * libm::hypot(dx, dy);
        let when =
            if j < i { format!(" when it stopped at {}", secs(at(&s.t, j, "replay t")?)) } else { String::new() };
        p.offer(format!(
            "The replay of the {} torques puts the tip {} from the plan{when}.",
            r.params.replay.name(),
            with_unit(off, "mm")
        ));
    }
    Ok(Description { label: format!("The arm and the surface at {t}"), description: p.text() })
}
