//! Line charts: series against time with shaded bands and a cursor, and x-y charts
//! (beam shapes, sweeps), each in the shared frame of [`super::layout`].

use plotters::coord::Shift;
use plotters::prelude::*;

use super::describe::text::Text;
use super::layout::{self, Drawn, Frame, LegendEntry};
use super::stop::{MotionRange, CLIPPED};
use super::style::{self, Style};
use super::{fail, palette, PlotError};

/// What a series is to the chart that draws it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// A main series (tau1 and tau2, fn, w(l2/2), each variant's tau1): described in
    /// full, read out at the cursor and played as sound.
    Main,
    /// The rigid torque a main series is drawn against: summarised by its peak.
    Rigid,
    /// A further measured series (fx, fy, the wrist force): summarised by its peak.
    Other,
    /// A line of constant value (the replay's stop distance): a reference, not data.
    Reference,
}

/// An axis: what it shows and its unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Axis {
    /// What it shows ("torque"; "" where the unit says it, as "mm").
    pub name: &'static str,
    /// Its unit ("" for none).
    pub unit: &'static str,
}

impl Axis {
    /// The axis's text: "torque (N m)", the unit alone ("mm") or the name alone.
    pub fn label(&self) -> String {
        let mut t = Text::default();
        match (self.name, self.unit) {
            ("", unit) => t.s(unit),
            (name, "") => t.s(name),
            (name, unit) => t.s(name).s(" (").s(unit).s(")"),
        };
        t.into_string()
    }
}

/// One line of a chart: a series with its name, unit and role, and how it is drawn.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// The series as the words, the readout, the tables and the sound name it ("tau1",
    /// "tau1 - tau1 rigid", "tip error").
    pub name: String,
    /// Its unit: its chart's y axis's.
    pub unit: &'static str,
    /// What it is to its chart.
    pub role: Role,
    /// In a comparison, the index of its variant among the runs.
    pub variant: Option<usize>,
    /// Legend text ("" for none): its name, or what tells it apart ("tau1 - tau1
    /// rigid, x 10", "flexible torques", a variant's option).
    pub label: String,
    /// Colour.
    pub color: RGBColor,
    /// Its dash pattern and marker (no two lines of a chart share one).
    pub style: Style,
    /// Stroke width, px.
    pub width: u32,
    /// The points, in data coordinates; a non-finite y breaks the line (a gap).
    pub points: Vec<(f64, f64)>,
    /// The factor the points' y are drawn magnified by (its label states it); 1 for none.
    pub scale: f64,
}

impl Line {
    /// A main series `name` in `unit`, with its name as its legend, solid, 2 px wide.
    pub fn new(name: &str, unit: &'static str, color: RGBColor, points: Vec<(f64, f64)>) -> Self {
        Line {
            name: name.to_string(),
            unit,
            role: Role::Main,
            variant: None,
            label: name.to_string(),
            color,
            style: Style::SOLID,
            width: 2,
            points,
            scale: 1.0,
        }
    }

    /// The line as a series of another role.
    pub fn role(self, role: Role) -> Self {
        Line { role, ..self }
    }

    /// The line with the legend text `label`.
    pub fn labelled(self, label: String) -> Self {
        Line { label, ..self }
    }

    /// The line drawn in `style`.
    pub fn styled(self, style: Style) -> Self {
        Line { style, ..self }
    }
}

/// What a shaded span marks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BandKind {
    /// The hold after the motion.
    Hold,
    /// A warning's span (lost contact, an ambiguous contact point).
    Warning,
    /// The time after the replay stopped.
    ReplayStopped,
}

/// A shaded time span (lost contact, the hold, a warning's span).
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    /// Start, s.
    pub from: f64,
    /// End, s.
    pub to: f64,
    /// Fill colour.
    pub color: RGBColor,
    /// What it marks.
    pub kind: BandKind,
    /// What it marks, for the legend and the words ("contact lost", "stopped at 1.21 s").
    pub label: String,
}

/// A chart of series against time.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeChart {
    /// Caption.
    pub title: String,
    /// The y axis.
    pub y: Axis,
    /// The series.
    pub lines: Vec<Line>,
    /// Shaded spans.
    pub bands: Vec<Band>,
    /// Time of the cursor line.
    pub cursor: Option<f64>,
    /// The time axis runs from 0 to this, s (the end of the hold).
    pub t_end: f64,
    /// Legend entries beyond one per labelled line (what dashes mean), each with its sample's style.
    pub extra_legend: Vec<(String, Style)>,
    /// Whether every labelled line gets its own legend entry.
    pub legend_per_line: bool,
    /// With a hold, the range of the torques before the stop, which the y axis spans
    /// (docs/model.md §6.1): the lines are clipped at its edges and the stop's
    /// impulses marked there. `None`: the axis spans every point.
    pub range: Option<MotionRange>,
}

/// An x-y chart.
#[derive(Debug, Clone, PartialEq)]
pub struct XyChart {
    /// Caption.
    pub title: String,
    /// The x axis.
    pub x: Axis,
    /// The y axis.
    pub y: Axis,
    /// The lines.
    pub lines: Vec<Line>,
    /// The x range (log10 of the values for a log axis).
    pub x_range: (f64, f64),
    /// The x values are log10 of the values the labels show.
    pub log_x: bool,
    /// A vertical marker line (the current value of a sweep), same units as x.
    pub marker: Option<f64>,
    /// Draw a dot at every point (sweeps: the points can be clicked).
    pub dots: bool,
}

/// Reduces a series to at most two points (its minimum and maximum, in time order)
/// per bucket of the `buckets` equal time slices, so that a line drawn `buckets`
/// pixels wide looks the same as the full series, peaks included.
pub fn downsample(t: &[f64], y: &[f64], buckets: usize) -> Vec<(f64, f64)> {
    let n = t.len().min(y.len());
    let buckets = buckets.max(1);
    if n <= 2 * buckets {
        return t.iter().zip(y).map(|(a, b)| (*a, *b)).collect();
    }
    let mut out = Vec::with_capacity(2 * buckets + 2);
    let per = n as f64 / buckets as f64;
    for b in 0..buckets {
        let lo = (b as f64 * per) as usize;
        let hi = (((b + 1) as f64 * per) as usize).min(n);
        if lo >= hi {
            continue;
        }
        let (mut imin, mut imax) = (lo, lo);
        for i in lo..hi {
            if y[i] < y[imin] {
                imin = i;
            }
            if y[i] > y[imax] {
                imax = i;
            }
        }
        let (first, second) = if imin <= imax { (imin, imax) } else { (imax, imin) };
        out.push((t[first], y[first]));
        if second != first {
            out.push((t[second], y[second]));
        }
    }
    // Keep the true end points so the line spans the whole axis.
    if out.last().map(|p| p.0) != Some(t[n - 1]) {
        out.push((t[n - 1], y[n - 1]));
    }
    if out.first().map(|p| p.0) != Some(t[0]) {
        out.insert(0, (t[0], y[0]));
    }
    out
}

/// A y range that holds every finite point, with 8 % headroom, never empty.
fn y_range(lines: &[Line]) -> (f64, f64) {
    let (lo, hi) = lines
        .iter()
        .flat_map(|l| l.points.iter().map(|p| p.1))
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    with_headroom(lo, hi)
}

/// [lo, hi] with 8 % headroom either side, never empty.
fn with_headroom(lo: f64, hi: f64) -> (f64, f64) {
    let span = (hi - lo).max(1e-9 * (1.0 + hi.abs().max(lo.abs())));
    (lo - 0.08 * span, hi + 0.08 * span)
}

/// The legend of a set of lines drawn at least `line_px` wide: one entry per distinct label.
fn line_entries(lines: &[Line], line_px: u32) -> Vec<LegendEntry> {
    let mut out: Vec<LegendEntry> = Vec::new();
    for l in lines.iter().filter(|l| !l.label.is_empty()) {
        if !out.iter().any(|e| e.label == l.label) {
            out.push(LegendEntry::line(&l.label, l.color, l.style, l.width.max(line_px)));
        }
    }
    out
}

/// Draws the lines (split at gaps, and clamped to `clip`'s y range if given, so that what
/// lies beyond runs along the edge), each at least `line_px` wide, and records their pixels.
fn draw_lines<DB: DrawingBackend>(
    chart: &mut layout::Chart<DB>,
    lines: &[Line],
    (line_px, clip): (u32, Option<(f64, f64)>),
    drawn: &mut Drawn,
) -> Result<(), PlotError> {
    for line in lines {
        let stroke = (line.color, line.width.max(line_px));
        let clamped: Vec<(f64, f64)>;
        let points = match clip {
            Some((lo, hi)) => {
                clamped =
                    line.points.iter().map(|(t, y)| (*t, if y.is_finite() { y.max(lo).min(hi) } else { *y })).collect();
                &clamped
            }
            None => &line.points,
        };
        for segment in points.split(|p| !(p.0.is_finite() && p.1.is_finite())) {
            if segment.is_empty() {
                continue;
            }
            style::draw_line(chart, segment, stroke, line.style)?;
        }
        layout::record_curve(chart, points, drawn);
    }
    Ok(())
}

/// Marks each impulse at the stop with an upright bar in its line's colour across the
/// headroom of the edge it passes (between the motion's range and the chart's edge).
fn draw_impulses<DB: DrawingBackend>(
    chart: &mut layout::Chart<DB>,
    range: &MotionRange,
    (y0, y1): (f64, f64),
    line_px: u32,
) -> Result<(), PlotError> {
    for imp in &range.impulses {
        let style = imp.color.stroke_width(4u32.max(2 * line_px));
        for (show, edge, inner) in [(imp.above, y1, range.span.1), (imp.below, y0, range.span.0)] {
            if show {
                upright(chart, imp.t, (inner, edge), style)?;
            }
        }
    }
    Ok(())
}

/// Draws an upright line at time `t` from `y0` to `y1` (the cursor, an impulse's mark).
#[inline(never)]
fn upright<DB: DrawingBackend>(
    chart: &mut layout::Chart<DB>,
    t: f64,
    (y0, y1): (f64, f64),
    style: ShapeStyle,
) -> Result<(), PlotError> {
    chart.draw_series(std::iter::once(PathElement::new(vec![(t, y0), (t, y1)], style))).map_err(fail)?;
    Ok(())
}

/// The legend's entries of a range with a hold: each impulse's (one for equal labels)
/// and the note that the chart clips.
#[inline(never)]
fn range_entries(range: &MotionRange, entries: &mut Vec<LegendEntry>) {
    let mut last = "";
    for imp in &range.impulses {
        if imp.label != last {
            entries.push(LegendEntry::marker(&imp.label, imp.color));
            last = &imp.label;
        }
    }
    if range.clipped {
        entries.push(LegendEntry::note(CLIPPED));
    }
}

/// Draws a time chart on the whole drawing area, its lines at least `line_px` wide.
pub(crate) fn draw_time<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    c: &TimeChart,
    (font_px, line_px): (u32, u32),
    drawn: &mut Drawn,
) -> Result<(), PlotError> {
    area.fill(&WHITE).map_err(fail)?;
    let (y0, y1) = match &c.range {
        Some(range) => with_headroom(range.span.0, range.span.1),
        None => y_range(&c.lines),
    };
    let t1 = if c.t_end > 0.0 { c.t_end } else { 1.0 };
    let mut entries = if c.legend_per_line { line_entries(&c.lines, line_px) } else { Vec::new() };
    for (label, style) in &c.extra_legend {
        entries.push(LegendEntry::line(label, palette::INK, *style, 2u32.max(line_px)));
    }
    for b in &c.bands {
        if !entries.iter().any(|e| e.label == b.label) {
            entries.push(LegendEntry::band(&b.label, b.color));
        }
    }
    if let Some(range) = &c.range {
        range_entries(range, &mut entries);
    }
    let y_label = c.y.label();
    let frame = Frame {
        title: &c.title,
        x_label: "time (s)",
        y_label: &y_label,
        x: (0.0, t1),
        y: (y0, y1),
        log_x: false,
        font_px,
    };
    let mut chart = layout::chart(area, &frame, &entries, drawn)?;
    for band in &c.bands {
        // A span is at least one sample wide on screen.
        let b = if band.to > band.from { band.to } else { band.from + t1 / 500.0 };
        chart
            .draw_series(std::iter::once(Rectangle::new([(band.from, y0), (b, y1)], band.color.mix(0.55).filled())))
            .map_err(fail)?;
    }
    let clip = c.range.as_ref().map(|_| (y0, y1));
    draw_lines(&mut chart, &c.lines, (line_px, clip), drawn)?;
    if let Some(range) = &c.range {
        draw_impulses(&mut chart, range, (y0, y1), line_px)?;
    }
    if let Some(t) = c.cursor {
        upright(&mut chart, t, (y0, y1), palette::GREY.stroke_width(1u32.max(line_px)))?;
    }
    Ok(())
}

/// Draws an x-y chart on the whole drawing area (which it does not fill), its lines at
/// least `line_px` wide.
pub(crate) fn draw_xy<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    c: &XyChart,
    (font_px, line_px): (u32, u32),
    drawn: &mut Drawn,
) -> Result<(), PlotError> {
    let (y0, y1) = y_range(&c.lines);
    let entries = line_entries(&c.lines, line_px);
    let (x_label, y_label) = (c.x.label(), c.y.label());
    let frame = Frame {
        title: &c.title,
        x_label: &x_label,
        y_label: &y_label,
        x: c.x_range,
        y: (y0, y1),
        log_x: c.log_x,
        font_px,
    };
    let mut chart = layout::chart(area, &frame, &entries, drawn)?;
    if let Some(x) = c.marker.filter(|x| x.is_finite() && *x >= c.x_range.0.min(c.x_range.1)) {
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![(x, y0), (x, y1)],
                palette::GREY.stroke_width(2u32.max(line_px)),
            )))
            .map_err(fail)?;
    }
    draw_lines(&mut chart, &c.lines, (line_px, None), drawn)?;
    if c.dots {
        for line in &c.lines {
            let dots = line.points.iter().filter(|p| p.0.is_finite() && p.1.is_finite());
            chart
                .draw_series(dots.map(|p| Circle::new(*p, (font_px / 5).max(2), line.color.filled())))
                .map_err(fail)?;
        }
    }
    Ok(())
}
