//! Line charts: time series with shaded intervals and a cursor, and x-y charts.

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::{fail, palette, PlotError};

/// One line of a chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Line {
    /// Legend text.
    pub label: String,
    /// Colour.
    pub color: RGBColor,
    /// Dashed (rigid, reference) or solid.
    pub dashed: bool,
    /// Stroke width, px.
    pub width: u32,
    /// The points, in data coordinates.
    pub points: Vec<(f64, f64)>,
}

impl Line {
    /// A solid line of width 2.
    pub fn solid(label: &str, color: RGBColor, points: Vec<(f64, f64)>) -> Self {
        Line { label: label.to_string(), color, dashed: false, width: 2, points }
    }

    /// A dashed line of width 2.
    pub fn dashed(label: &str, color: RGBColor, points: Vec<(f64, f64)>) -> Self {
        Line { dashed: true, ..Line::solid(label, color, points) }
    }
}

/// A chart of series against time.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeChart {
    /// Caption.
    pub title: String,
    /// Y axis description with unit.
    pub y_label: String,
    /// The series.
    pub lines: Vec<Line>,
    /// [t_first, t_last] intervals to shade (contact lost).
    pub shaded: Vec<[f64; 2]>,
    /// Time of the cursor line.
    pub cursor: Option<f64>,
    /// The time axis runs from 0 to this, s.
    pub duration: f64,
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

/// A y range that holds every point, with 8 % headroom, never empty.
fn y_range(lines: &[Line]) -> (f64, f64) {
    let (lo, hi) = lines
        .iter()
        .flat_map(|l| l.points.iter().map(|p| p.1))
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let span = (hi - lo).max(1e-9 * (1.0 + hi.abs().max(lo.abs())));
    (lo - 0.08 * span, hi + 0.08 * span)
}

/// Tick labels with as many decimals as the span needs, and never "-0.0".
fn tick_label(value: f64, span: f64) -> String {
    let decimals = (2.0 - span.abs().max(1e-12).log10().floor()).clamp(0.0, 6.0) as usize;
    let text = format!("{value:.decimals$}");
    if text.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        return "0".to_string();
    }
    text
}

fn font(px: u32) -> TextStyle<'static> {
    ("sans-serif", px).into_font().color(&palette::INK)
}

/// Draws a time chart.
pub(crate) fn draw<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    c: &TimeChart,
    font_px: u32,
) -> Result<(), PlotError> {
    area.fill(&WHITE).map_err(fail)?;
    let (y0, y1) = y_range(&c.lines);
    let t1 = if c.duration > 0.0 { c.duration } else { 1.0 };
    let mut chart = build(area, &c.title, (0.0, t1), (y0, y1), font_px)?;
    for [a, b] in &c.shaded {
        // A run of lost-contact samples is at least one sample wide on screen.
        let b = if b > a { *b } else { a + t1 / 500.0 };
        chart
            .draw_series(std::iter::once(Rectangle::new([(*a, y0), (b, y1)], palette::SHADE.filled())))
            .map_err(fail)?;
    }
    mesh(&mut chart, "time (s)", &c.y_label, y1 - y0, font_px)?;
    draw_lines(&mut chart, &c.lines)?;
    if let Some(t) = c.cursor {
        chart
            .draw_series(std::iter::once(PathElement::new(vec![(t, y0), (t, y1)], palette::GREY.stroke_width(1))))
            .map_err(fail)?;
    }
    legend(&chart, &c.lines, font_px)
}

/// Draws an x-y chart of lines with the given x range.
pub(crate) fn draw_xy<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    x_label: &str,
    y_label: &str,
    lines: &[Line],
    (x0, x1): (f64, f64),
    font_px: u32,
) -> Result<(), PlotError> {
    area.fill(&WHITE).map_err(fail)?;
    let (y0, y1) = y_range(lines);
    let mut chart = build(area, title, (x0, x1), (y0, y1), font_px)?;
    mesh(&mut chart, x_label, y_label, y1 - y0, font_px)?;
    draw_lines(&mut chart, lines)?;
    legend(&chart, lines, font_px)
}

/// A chart with a caption and room for the axis labels.
fn build<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    title: &str,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
    font_px: u32,
) -> Result<Chart<'a, DB>, PlotError> {
    ChartBuilder::on(area)
        .caption(title, font(font_px + 3))
        .margin(8)
        .margin_right(8 + font_px)
        .x_label_area_size(font_px * 3)
        .y_label_area_size(font_px * 4)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(fail)
}

/// The grid, the axes and their descriptions.
fn mesh<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    x_label: &str,
    y_label: &str,
    y_span: f64,
    font_px: u32,
) -> Result<(), PlotError> {
    let y_tick = |v: &f64| tick_label(*v, y_span);
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .y_label_formatter(&y_tick)
        .max_light_lines(2)
        .label_style(font(font_px))
        .axis_desc_style(font(font_px))
        .light_line_style(RGBColor(0xEE, 0xEE, 0xEE))
        .draw()
        .map_err(fail)
}

type Chart<'a, DB> =
    ChartContext<'a, DB, Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>>;

fn draw_lines<'a, DB: DrawingBackend + 'a>(chart: &mut Chart<'a, DB>, lines: &[Line]) -> Result<(), PlotError> {
    for line in lines {
        let style = line.color.stroke_width(line.width);
        if line.dashed {
            chart.draw_series(DashedLineSeries::new(line.points.iter().copied(), 6, 4, style)).map_err(fail)?;
        } else {
            chart.draw_series(LineSeries::new(line.points.iter().copied(), style)).map_err(fail)?;
        }
    }
    Ok(())
}

fn legend<'a, DB: DrawingBackend + 'a>(chart: &Chart<'a, DB>, lines: &[Line], font_px: u32) -> Result<(), PlotError> {
    let entries: Vec<LegendEntry> = lines
        .iter()
        .map(|l| LegendEntry { label: &l.label, color: l.color, dashed: l.dashed, width: l.width })
        .collect();
    draw_legend(&chart.plotting_area().strip_coord_spec(), &entries, Corner::UpperLeft, font_px)
}

/// One row of a legend.
pub(crate) struct LegendEntry<'a> {
    pub label: &'a str,
    pub color: RGBColor,
    pub dashed: bool,
    pub width: u32,
}

/// Where a legend goes inside its area.
pub(crate) enum Corner {
    UpperLeft,
    UpperRight,
}

/// Draws a legend box in pixel coordinates. Text is measured through the backend
/// (plotters' own legend measures through the font, which on the web means a styled
/// DOM element per label, refused by the page's Content-Security-Policy).
pub(crate) fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[LegendEntry],
    corner: Corner,
    font_px: u32,
) -> Result<(), PlotError> {
    if entries.is_empty() {
        return Ok(());
    }
    let style = font(font_px.saturating_sub(1));
    let row = (font_px as i32 * 5) / 4;
    let sample = 2 * font_px as i32;
    let pad = font_px as i32 / 2;
    let mut text_w = 0;
    for e in entries {
        text_w = text_w.max(area.estimate_text_size(e.label, &style).map_err(fail)?.0 as i32);
    }
    let box_w = pad * 3 + sample + text_w;
    let box_h = pad * 2 + row * entries.len() as i32;
    let (area_w, _) = area.dim_in_pixel();
    let x0 = match corner {
        Corner::UpperLeft => pad,
        Corner::UpperRight => area_w as i32 - box_w - pad,
    };
    let y0 = pad;
    area.draw(&Rectangle::new([(x0, y0), (x0 + box_w, y0 + box_h)], WHITE.mix(0.85).filled())).map_err(fail)?;
    area.draw(&Rectangle::new([(x0, y0), (x0 + box_w, y0 + box_h)], RGBColor(0xCC, 0xCC, 0xCC).stroke_width(1)))
        .map_err(fail)?;
    let text_style = style.pos(Pos::new(HPos::Left, VPos::Center));
    for (k, e) in entries.iter().enumerate() {
        let y = y0 + pad + row * k as i32 + row / 2;
        let (a, b) = ((x0 + pad, y), (x0 + pad + sample, y));
        let stroke = e.color.stroke_width(e.width);
        if e.dashed {
            area.draw(&DashedPathElement::new(vec![a, b], 5, 3, stroke)).map_err(fail)?;
        } else {
            area.draw(&PathElement::new(vec![a, b], stroke)).map_err(fail)?;
        }
        area.draw(&Text::new(e.label, (x0 + 2 * pad + sample, y), text_style.clone())).map_err(fail)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::tick_label;

    #[test]
    fn tick_labels_fit_the_span_and_have_no_negative_zero() {
        assert_eq!(tick_label(-0.0000001, 1.6), "0");
        assert_eq!(tick_label(1.2, 1.6), "1.20");
        assert_eq!(tick_label(1250.0, 3000.0), "1250");
        assert_eq!(tick_label(0.00123, 0.004), "0.00123");
    }
}
