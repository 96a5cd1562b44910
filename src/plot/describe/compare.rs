//! The charts of a comparison in words: which variant has the largest and the
//! smallest peak of each series, and each variant's peak where the words allow.

use super::run::{data, is_reference, scene_description};
use super::words::{extremes, list, secs, sig3, unit_of, with_unit, without_unit, Paragraph};
use super::Description;
use crate::plot::{
    compare_beam_chart, compare_time_chart, full_width, ComparePanel, Line, PlotError, TimeChart, Variant, View,
};

/// One series of every variant: its name ("tau1") and each variant's line.
struct Group<'a> {
    name: String,
    /// The peak is the largest magnitude (torques, deflection), not the highest value (fn).
    magnitude: bool,
    lines: Vec<(&'a str, &'a Line)>,
}

impl Group<'_> {
    /// "|tau1|" or "fn".
    fn shown(&self) -> String {
        if self.magnitude {
            format!("|{}|", self.name)
        } else {
            self.name.clone()
        }
    }

    /// Each variant's peak: (variant, (x, y)); y is the magnitude for a magnitude group.
    fn peaks(&self) -> Vec<(&str, (f64, f64))> {
        self.lines
            .iter()
            .filter_map(|(v, l)| {
                let e = extremes(&data(l))?;
                Some((*v, if self.magnitude { (e.peak.0, e.peak.1.abs()) } else { e.max }))
            })
            .collect()
    }
}

/// "Peak |tau1|: largest sine, 0.5 N m at 2.10 s; smallest stationary, 0.3 N m at 1.00 s."
fn ranking(group: &Group, unit: &str, at: &dyn Fn(f64) -> String) -> Option<String> {
    let peaks = group.peaks();
    let cmp = |a: &&(&str, (f64, f64)), b: &&(&str, (f64, f64))| a.1 .1.total_cmp(&b.1 .1);
    let (hi, lo) = (peaks.iter().max_by(cmp)?, peaks.iter().min_by(cmp)?);
    let one = |(v, (x, y)): &(&str, (f64, f64))| format!("{v}, {} at {}", with_unit(*y, unit), at(*x));
    Some(if peaks.len() == 1 {
        format!("Peak {}: {}.", group.shown(), one(hi))
    } else {
        format!("Peak {}: largest {}; smallest {}.", group.shown(), one(hi), one(lo))
    })
}

/// "Each peak |tau1| and |tau2| in N m: stationary 0.300 and 0.200, sine ...".
fn each(groups: &[Group], unit: &str) -> Option<String> {
    let peaks: Vec<Vec<(&str, (f64, f64))>> = groups.iter().map(Group::peaks).collect();
    let first = peaks.first()?;
    let items: Vec<String> = first
        .iter()
        .enumerate()
        .map(|(k, (v, _))| {
            let values: Vec<String> = peaks.iter().filter_map(|p| p.get(k).map(|(_, (_, y))| sig3(*y))).collect();
            format!("{v} {}", list(&values))
        })
        .collect();
    let names: Vec<String> = groups.iter().map(Group::shown).collect();
    (first.len() > 1).then(|| format!("Each peak {} in {unit}: {}.", list(&names), items.join(", ")))
}

/// The series of a comparison's time chart, each with every variant's line: tau1
/// solid and tau2 dashed (the torques), or one line a variant.
fn groups<'a>(chart: &'a TimeChart, names: &[&'a str], panel: ComparePanel) -> Vec<Group<'a>> {
    let lines: Vec<&Line> = chart.lines.iter().filter(|l| !is_reference(l)).collect();
    match panel {
        ComparePanel::Torque => (0..2)
            .map(|g| Group {
                name: chart.extra_legend.get(g).map_or("", |e| e.0.split(' ').next().unwrap_or("")).to_string(),
                magnitude: true,
                lines: names.iter().copied().zip(lines.iter().skip(g).step_by(2).copied()).collect(),
            })
            .collect(),
        _ => vec![Group {
            name: without_unit(&chart.y_label).to_string(),
            magnitude: panel != ComparePanel::Force,
            lines: names.iter().copied().zip(lines).collect(),
        }],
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
    let mut p = Paragraph::default();
    let variants = format!("one colour per {what}: {}", list(&names.iter().map(|n| n.to_string()).collect::<Vec<_>>()));
    let label;
    if let Some(chart) = compare_time_chart(runs, what, panel, view, width) {
        let chart = chart?;
        let unit = unit_of(&chart.y_label);
        label = format!("{} against time, 0 to {}", chart.title, secs(chart.t_end));
        let styles: Vec<String> = chart.extra_legend.iter().map(|e| e.0.clone()).collect();
        let styles = if styles.is_empty() { String::new() } else { format!(", {}", list(&styles)) };
        p.require(format!("{} ({unit}) against time, 0 to {}, {variants}{styles}.", chart.title, secs(chart.t_end)));
        let groups = groups(&chart, &names, panel);
        for g in &groups {
            p.require_some(ranking(g, unit, &secs));
        }
        let stops: Vec<String> = runs
            .iter()
            .filter_map(|(n, r)| {
                let stop = r.diagnostics.replay.as_ref()?.replay_stopped_at?;
                Some(format!("{n} at {}", secs(stop)))
            })
            .collect();
        if panel == ComparePanel::Replay && !stops.is_empty() {
            p.require(format!("The replay stopped, more than 100 mm off the plan: {}.", list(&stops)));
        }
        if let Some(s) = each(&groups, unit) {
            p.offer(s);
        }
    } else if panel == ComparePanel::Beam {
        let chart = compare_beam_chart(runs, view)?;
        let unit = unit_of(&chart.y_label);
        label = format!("{} along link 2, by {what}", chart.title);
        p.require(format!(
            "{}: w ({unit}) against x along link 2, 0 to {}, {variants}.",
            chart.title,
            with_unit(chart.x_range.1, "m")
        ));
        let group =
            Group { name: "w".to_string(), magnitude: true, lines: names.iter().copied().zip(&chart.lines).collect() };
        p.require_some(ranking(&group, unit, &|x| format!("x = {}", with_unit(x, "m"))));
        if let Some(s) = each(std::slice::from_ref(&group), unit) {
            p.offer(s);
        }
    } else {
        let (name, r) = runs.iter().find(|(n, _)| Some(*n) == current).unwrap_or(first);
        let scene = scene_description(r, view)?;
        return Ok(Description {
            label: format!("{}, {what} {name}", scene.label),
            description: format!("With {what} {name}: {}", scene.description),
        });
    }
    Ok(Description { label, description: p.text() })
}
