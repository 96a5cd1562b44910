//! The charts of a comparison in words: which variant has the largest and the
//! smallest peak of each series, and each variant's peak where the words allow.

use super::run::{before_stop, data, scene_description};
use super::stop::write_compare_stop;
use super::words::{extremes, Text};
use super::Description;
use crate::plot::{
    compare_beam_chart, compare_time_chart, full_width, ComparePanel, Line, PlotError, TimeChart, Variant, View,
};

/// One series of every variant: its name ("tau1") and each variant's line.
pub(super) struct Group<'a> {
    pub name: &'a str,
    /// The peak is the largest magnitude (torques, deflection), not the highest value (fn).
    magnitude: bool,
    /// Each variant's line, with the variant's option.
    pub lines: Vec<(&'a str, &'a Line)>,
    /// The chart whose motion the peaks are taken over (docs/model.md §6.1), if it is one.
    chart: Option<&'a TimeChart>,
}

/// A variant's peak: (variant, (x, y)); y is the magnitude for a magnitude group.
type Peak<'a> = (&'a str, (f64, f64));

impl<'a> Group<'a> {
    /// Writes "|tau1|" or "fn".
    fn shown(&self, t: &mut Text) {
        if self.magnitude {
            t.s("|").s(self.name).s("|");
        } else {
            t.s(self.name);
        }
    }

    /// Each variant's peak.
    fn peaks(&self) -> Vec<Peak<'a>> {
        let mut out = Vec::new();
        for (v, l) in &self.lines {
            let points = data(l);
            let points = match self.chart {
                Some(chart) => before_stop(chart, &points),
                None => &points,
            };
            if let Some(e) = extremes(points) {
                out.push((*v, if self.magnitude { (e.peak.0, e.peak.1.abs()) } else { e.max }));
            }
        }
        out
    }
}

/// Writes "sine, 0.5 N m at 2.10 s" (or "at x = 0.300 m" along the beam).
fn one(t: &mut Text, (v, (x, y)): Peak, unit: &str, along_x: bool) {
    t.s(v).s(", ").n(y, unit).s(" at ");
    if along_x {
        t.s("x = ").n(x, "m");
    } else {
        t.t(x);
    }
}

/// Requires "Peak |tau1|: largest sine, 0.5 N m at 2.10 s; smallest stationary, 0.3 N m
/// at 1.00 s." (the last of equal largest and the first of equal smallest).
fn ranking(p: &mut Text, group: &Group, unit: &str, along_x: bool) {
    let peaks = group.peaks();
    let (Some(&first), n) = (peaks.first(), peaks.len()) else { return };
    let (mut hi, mut lo) = (first, first);
    for &q in &peaks[1..] {
        if q.1 .1.total_cmp(&hi.1 .1).is_ge() {
            hi = q;
        }
        if q.1 .1.total_cmp(&lo.1 .1).is_lt() {
            lo = q;
        }
    }
    let m = p.sentence();
    p.s("Peak ");
    group.shown(p);
    p.s(": ");
    if n == 1 {
        one(p, hi, unit, along_x);
    } else {
        p.s("largest ");
        one(p, hi, unit, along_x);
        p.s("; smallest ");
        one(p, lo, unit, along_x);
    }
    p.s(".");
    p.require(m);
}

/// Offers "Each peak |tau1| and |tau2| in N m: stationary 0.300 and 0.200, sine ...".
fn each(p: &mut Text, groups: &[Group], unit: &str) {
    let peaks: Vec<Vec<Peak>> = groups.iter().map(Group::peaks).collect();
    let Some(first) = peaks.first().filter(|f| f.len() > 1) else { return };
    let m = p.sentence();
    p.s("Each peak ");
    for (i, g) in groups.iter().enumerate() {
        p.item(i, groups.len());
        g.shown(p);
    }
    p.s(" in ").s(unit).s(": ");
    for (k, (v, _)) in first.iter().enumerate() {
        p.s(if k == 0 { "" } else { ", " }).s(v).s(" ");
        let n = peaks.iter().filter(|q| q.len() > k).count();
        for (i, y) in peaks.iter().filter_map(|q| q.get(k)).map(|(_, (_, y))| *y).enumerate() {
            p.item(i, n).g(y);
        }
    }
    p.s(".");
    p.offer(m);
}

/// The series of a comparison's chart by name, in the order drawn, each with every
/// variant's line (tau1 and tau2 of the torques; one series of the others); the peak
/// is the largest magnitude but of the normal force. `chart` is the time chart whose
/// motion the peaks are taken over.
pub(super) fn groups<'a>(
    lines: &'a [Line],
    names: &[&'a str],
    panel: ComparePanel,
    chart: Option<&'a TimeChart>,
) -> Vec<Group<'a>> {
    let mut out: Vec<Group> = Vec::new();
    for line in lines {
        let Some(variant) = line.variant.and_then(|k| names.get(k)) else { continue };
        match out.iter_mut().find(|g| g.name == line.name) {
            Some(g) => g.lines.push((variant, line)),
            None => out.push(Group {
                name: &line.name,
                magnitude: panel != ComparePanel::Force,
                lines: vec![(variant, line)],
                chart,
            }),
        }
    }
    out
}

/// Writes "one colour per profile: stationary, sine and gaussian".
fn variants(t: &mut Text, what: &str, names: &[&str]) {
    t.s("one colour per ").s(what).s(": ");
    for (i, n) in names.iter().enumerate() {
        t.item(i, names.len()).s(n);
    }
}

/// A chart of a comparison in words; `current` names the variant the scene shows.
pub fn comparison_description(
    runs: &[Variant],
    what: &str,
    current: Option<&str>,
    panel: ComparePanel,
    view: &View,
) -> Result<Description, PlotError> {
    let names: Vec<&str> = runs.iter().map(|(n, _)| *n).collect();
    let first = runs.first().ok_or_else(|| PlotError("no variant ran".to_string()))?;
    let width = full_width(first.1);
    let mut p = Text::default();
    let mut label = Text::default();
    if let Some(chart) = compare_time_chart(runs, what, panel, view, width) {
        let chart = chart?;
        let unit = chart.y.unit;
        label.s(&chart.title).s(" against time, 0 to ").t(chart.t_end);
        let m = p.sentence();
        p.s(&chart.title).s(" (").s(unit).s(") against time, 0 to ").t(chart.t_end).s(", ");
        variants(&mut p, what, &names);
        for (i, e) in chart.extra_legend.iter().enumerate() {
            p.s(if i == 0 { ", " } else { "" }).item(i, chart.extra_legend.len()).s(&e.0);
        }
        p.s(".");
        p.require(m);
        let groups = groups(&chart.lines, &names, panel, Some(&chart));
        for g in &groups {
            ranking(&mut p, g, unit, false);
        }
        if chart.range.is_some() {
            let m = p.sentence();
            write_compare_stop(&mut p, runs);
            p.require(m);
        }
        let stops: Vec<(&str, f64)> =
            runs.iter().filter_map(|(n, r)| Some((*n, r.diagnostics.replay.as_ref()?.replay_stopped_at?))).collect();
        if panel == ComparePanel::Replay && !stops.is_empty() {
            let m = p.sentence();
            p.s("The replay stopped, more than 100 mm off the plan: ");
            for (i, (n, stop)) in stops.iter().enumerate() {
                p.item(i, stops.len()).s(n).s(" at ").t(*stop);
            }
            p.s(".");
            p.require(m);
        }
        each(&mut p, &groups, unit);
    } else if panel == ComparePanel::Beam {
        let chart = compare_beam_chart(runs, view)?;
        let unit = chart.y.unit;
        label.s(&chart.title).s(" along link 2, by ").s(what);
        let m = p.sentence();
        p.s(&chart.title).s(": w (").s(unit).s(") against x along link 2, 0 to ").n(chart.x_range.1, "m").s(", ");
        variants(&mut p, what, &names);
        p.s(".");
        p.require(m);
        let groups = groups(&chart.lines, &names, panel, None);
        for g in &groups {
            ranking(&mut p, g, unit, true);
        }
        each(&mut p, &groups, unit);
    } else {
        let (name, r) = runs.iter().find(|(n, _)| Some(*n) == current).unwrap_or(first);
        let scene = scene_description(r, view)?;
        label.s(&scene.label).s(", ").s(what).s(" ").s(name);
        p.s("With ").s(what).s(" ").s(name).s(": ").s(&scene.description);
    }
    Ok(Description { label: label.into_string(), description: p.into_string() })
}
