//! The frame every chart shares: a caption fitted to the width, a legend strip under
//! it (outside the data, so it never covers a curve), axes whose tick labels are
//! counted from the pixels they have and measured through the backend, so no two
//! labels overlap at any width. What was drawn where is returned as [`Drawn`], for
//! the page (a click on a sweep point) and for the layout tests.

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use serde::Serialize;

use super::style::{self, Style};
use super::{fail, palette, PlotError};

/// The text style of every chart (the family as plotters' enum: naming it by text
/// would lowercase the name, with Unicode's tables, at every label).
pub(crate) fn font(px: u32) -> TextStyle<'static> {
    (FontFamily::SansSerif, px).into_font().color(&palette::INK)
}

/// One plotting area as drawn: its pixel box and the x values at its left and right
/// edges (log10 of the value when `log_x`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PlotBox {
    /// Left edge, px.
    pub left: i32,
    /// Top edge, px.
    pub top: i32,
    /// Right edge, px.
    pub right: i32,
    /// Bottom edge, px.
    pub bottom: i32,
    /// x at the left edge.
    pub x0: f64,
    /// x at the right edge.
    pub x1: f64,
    /// The x axis is logarithmic (x0, x1 are log10 of the values).
    pub log_x: bool,
}

/// What a drawing put where, in the backend's pixels.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Drawn {
    /// Every plotting area.
    pub plots: Vec<PlotBox>,
    /// Every legend box [left, top, right, bottom].
    pub legends: Vec<[i32; 4]>,
    /// Every data curve as the pixels of its points.
    pub curves: Vec<Vec<(i32, i32)>>,
}

/// What a legend entry shows before its text.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Sample {
    /// A line sample.
    Line,
    /// A filled swatch (a shaded band).
    Swatch,
    /// The upright bar that marks an impulse at the chart's edge.
    Marker,
    /// Nothing: a note.
    Note,
}

/// One row of a legend.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct LegendEntry {
    pub label: String,
    pub color: RGBColor,
    pub style: Style,
    pub width: u32,
    pub sample: Sample,
}

impl LegendEntry {
    pub(crate) fn line(label: &str, color: RGBColor, style: Style, width: u32) -> Self {
        LegendEntry { label: label.to_string(), color, style, width, sample: Sample::Line }
    }

    pub(crate) fn band(label: &str, color: RGBColor) -> Self {
        LegendEntry { label: label.to_string(), color, style: Style::SOLID, width: 1, sample: Sample::Swatch }
    }

    pub(crate) fn marker(label: &str, color: RGBColor) -> Self {
        LegendEntry { sample: Sample::Marker, ..LegendEntry::band(label, color) }
    }

    pub(crate) fn note(label: &str) -> Self {
        LegendEntry { sample: Sample::Note, ..LegendEntry::band(label, palette::INK) }
    }
}

/// The axes of a chart.
pub(crate) struct Frame<'a> {
    pub title: &'a str,
    pub x_label: &'a str,
    pub y_label: &'a str,
    pub x: (f64, f64),
    pub y: (f64, f64),
    /// The x values are log10 of what the labels show.
    pub log_x: bool,
    pub font_px: u32,
}

/// The chart type every frame builds.
pub(crate) type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The size of a text through the backend (the page measures with the canvas's
/// `measureText`, never through plotters' font layer).
fn text_size<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    style: &TextStyle,
) -> Result<(i32, i32), PlotError> {
    let (w, h) = area.estimate_text_size(text, style).map_err(fail)?;
    Ok((w as i32, h as i32))
}

/// The largest font size, from `px` down to 60 % of it, at which `text` fits `max_w`.
fn fitted_px<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    px: u32,
    max_w: i32,
) -> Result<u32, PlotError> {
    let smallest = (px * 3).div_ceil(5).max(6);
    let mut size = px;
    while size > smallest && text_size(area, text, &font(size))?.0 > max_w {
        size -= 1;
    }
    Ok(size)
}

/// Draws a caption centred at `top`, fitted to the width; returns its height.
pub(crate) fn caption<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    px: u32,
    top: i32,
) -> Result<i32, PlotError> {
    let (w, _) = area.dim_in_pixel();
    let size = fitted_px(area, text, px, w as i32 - 8)?;
    let style = font(size).pos(Pos::new(HPos::Center, VPos::Top));
    area.draw(&Text::new(text.to_string(), (w as i32 / 2, top), style)).map_err(fail)?;
    Ok((size as i32 * 13) / 10)
}

/// Lays out a legend in rows across the width, starting at `top`, draws it and
/// returns its height (0 without entries).
pub(crate) fn legend_strip<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[LegendEntry],
    top: i32,
    font_px: u32,
    drawn: &mut Drawn,
) -> Result<i32, PlotError> {
    if entries.is_empty() {
        return Ok(0);
    }
    let px = font_px.saturating_sub(2).max(6);
    let style = font(px);
    let (area_w, _) = area.dim_in_pixel();
    let pad = px as i32 / 2;
    let sample = 2 * px as i32;
    let gap = px as i32;
    let row_h = (px as i32 * 13) / 10;
    let max_w = area_w as i32 - 2 * pad;
    // Entry widths, then rows of entries that fit.
    let mut widths = Vec::with_capacity(entries.len());
    for e in entries {
        let before = if e.sample == Sample::Note { 0 } else { sample + pad };
        widths.push(before + text_size(area, &e.label, &style)?.0);
    }
    let mut rows: Vec<Vec<usize>> = vec![Vec::new()];
    let mut used = 0;
    for (k, w) in widths.iter().enumerate() {
        let need = if used == 0 { *w } else { used + gap + w };
        if need > max_w && used > 0 {
            rows.push(vec![k]);
            used = *w;
        } else {
            rows.last_mut().expect("one row").push(k);
            used = need;
        }
    }
    let height = rows.len() as i32 * row_h + pad;
    let widest = rows
        .iter()
        .map(|r| r.iter().map(|k| widths[*k]).sum::<i32>() + gap * (r.len() as i32 - 1))
        .max()
        .unwrap_or(0)
        .min(max_w);
    let left = (area_w as i32 - widest) / 2;
    let text_style = style.pos(Pos::new(HPos::Left, VPos::Center));
    for (r, row) in rows.iter().enumerate() {
        let y = top + r as i32 * row_h + row_h / 2;
        let mut x = left;
        for &k in row {
            let e = &entries[k];
            let text_x = match e.sample {
                Sample::Swatch | Sample::Marker => {
                    let h = row_h / 3;
                    // A band's swatch fills the sample; an impulse's mark is a bar upright in it.
                    let w = if e.sample == Sample::Marker { (sample - px as i32 / 3) / 2 } else { 0 };
                    area.draw(&Rectangle::new([(x + w, y - h), (x + sample - w, y + h)], e.color.filled()))
                        .map_err(fail)?;
                    x + sample + pad
                }
                Sample::Line => {
                    style::draw_sample(area, (x, y, sample), (e.color, e.width), e.style)?;
                    x + sample + pad
                }
                Sample::Note => x,
            };
            area.draw(&Text::new(e.label.clone(), (text_x, y), text_style.clone())).map_err(fail)?;
            x += widths[k] + gap;
        }
    }
    let (bx, by) = area.get_base_pixel();
    drawn.legends.push([bx + left, by + top, bx + left + widest, by + top + rows.len() as i32 * row_h]);
    Ok(height)
}

/// The fewest decimals (at most 6) that write every tick exactly: 0, 0.5, 1 -> 1.
fn tick_decimals(ticks: &[f64]) -> usize {
    let step = ticks.windows(2).map(|w| (w[1] - w[0]).abs()).fold(f64::INFINITY, f64::min);
    if !step.is_finite() || step <= 0.0 {
        return 2;
    }
    (0..=6)
        .find(|d| {
            let m = libm::pow(10.0, *d as f64);
            ticks.iter().all(|t| (libm::round(t * m) / m - t).abs() < 1e-6 * step)
        })
        .unwrap_or(6)
}

/// A tick label with `decimals` decimals, never "-0".
fn fixed_label(value: f64, decimals: usize) -> String {
    let text = format!("{value:.decimals$}");
    if text.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        return "0".to_string();
    }
    text
}

/// The label of a log-axis tick at log10 value `v`: the value with 3 significant digits.
fn log_tick_label(v: f64) -> String {
    let value = libm::pow(10.0, v);
    let magnitude = libm::floor(libm::log10(value.abs().max(1e-300)));
    let decimals = (2.0 - magnitude).clamp(0.0, 12.0) as usize;
    if !(-4.0..6.0).contains(&magnitude) {
        return format!("{value:.2e}");
    }
    format!("{value:.decimals$}")
}

fn x_tick_text(v: f64, frame: &Frame, decimals: usize) -> String {
    if frame.log_x {
        log_tick_label(v)
    } else {
        fixed_label(v, decimals)
    }
}

/// A range the axes can be built on: finite ends within f64::MAX / 8 of zero (so the
/// span and the tick arithmetic stay finite; plotters' tick search never ends on an
/// infinite span, as a sweep from -1e308 to 1e308 showed) and a non-empty span. Data
/// beyond it is clipped.
fn drawable((lo, hi): (f64, f64)) -> (f64, f64) {
    const LIMIT: f64 = f64::MAX / 8.0;
    let bound = |v: f64, fallback: f64| if v.is_nan() { fallback } else { v.clamp(-LIMIT, LIMIT) };
    let (lo, hi) = (bound(lo, 0.0), bound(hi, 1.0));
    if hi > lo {
        (lo, hi)
    } else {
        let pad = 0.5 * lo.abs().max(1.0);
        (lo - pad, lo + pad)
    }
}

/// Builds the frame on `area` (caption, legend strip, axes and grid) and returns the
/// chart to draw the data on. Nothing here fills the area.
pub(crate) fn chart<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    frame: &Frame,
    entries: &[LegendEntry],
    drawn: &mut Drawn,
) -> Result<Chart<'a, DB>, PlotError> {
    let frame = &Frame { x: drawable(frame.x), y: drawable(frame.y), ..*frame };
    let px = frame.font_px.max(6);
    let pxi = px as i32;
    let (area_w, area_h) = area.dim_in_pixel();
    let (area_w, area_h) = (area_w as i32, area_h as i32);
    let margin = pxi / 2;
    let mut top = margin;
    top += caption(area, frame.title, px + 2, top)?;
    top += legend_strip(area, entries, top, px, drawn)?;
    // The room the tick labels and axis descriptions need.
    let style = font(px);
    let label_h = text_size(area, "0", &style)?.1;
    let tick_gap = 10; // plotters puts labels twice the tick size (5 px) from the axis
    let x_area = tick_gap + label_h + 4 + label_h;
    let plot_h_guess = (area_h - top - margin - x_area - pxi).max(20);
    let (y0, y1) = frame.y;
    let y_coord: RangedCoordf64 = (y0..y1).into();
    // Labels within this many pixels of the bottom are left out (they would run into
    // the x axis's labels at the corner).
    let y_skip = pxi * 3 / 5 + tick_gap / 2;
    // About one label per three text heights, but never fewer than three labelled ticks
    // (a reader needs three to see the scale): more ticks until three are labelled.
    let labelled = |n: usize| {
        let from_bottom = |v: f64| ((v - y0) / (y1 - y0) * f64::from(plot_h_guess)) as i32;
        y_coord.key_points(n).into_iter().filter(|v| from_bottom(*v) >= y_skip).count()
    };
    // ... as long as their labels keep clear of each other.
    let spaced = |n: usize| {
        let ticks = y_coord.key_points(n).len().max(2) as i32;
        plot_h_guess / (ticks - 1) >= label_h + 2
    };
    let mut n_y = ((plot_h_guess / (3 * pxi)).clamp(2, 10)) as usize;
    while n_y < 10 && labelled(n_y) < 3 && spaced(n_y + 1) {
        n_y += 1;
    }
    let y_ticks = y_coord.key_points(n_y);
    let y_decimals = tick_decimals(&y_ticks);
    let mut y_tick_w = 0;
    for v in &y_ticks {
        y_tick_w = y_tick_w.max(text_size(area, &fixed_label(*v, y_decimals), &style)?.0);
    }
    let desc_h = if frame.y_label.is_empty() { 0 } else { label_h + 4 };
    let y_area = desc_h + y_tick_w + tick_gap + 2;
    let right = 2 * pxi;
    let plot_w_guess = (area_w - y_area - right - margin).max(20);
    let x_coord: RangedCoordf64 = (frame.x.0..frame.x.1).into();
    let mut x_tick_w = 0;
    let dense = x_coord.key_points(10);
    let dense_decimals = tick_decimals(&dense);
    for v in &dense {
        x_tick_w = x_tick_w.max(text_size(area, &x_tick_text(*v, frame, dense_decimals), &style)?.0);
    }
    let n_x = ((plot_w_guess / (x_tick_w + 2 * pxi)).clamp(2, 10)) as usize;
    let x_decimals = tick_decimals(&x_coord.key_points(n_x));
    let mut chart = ChartBuilder::on(area)
        .margin_top(top + pxi / 2)
        .margin_left(margin)
        .margin_right(right)
        .margin_bottom(margin)
        .x_label_area_size(x_area)
        .y_label_area_size(y_area)
        .build_cartesian_2d(frame.x.0..frame.x.1, y0..y1)
        .map_err(fail)?;
    let (xs, ys) = chart.plotting_area().get_pixel_range();
    let (left, right_px, top_px, bottom_px) = (xs.start, xs.end, ys.start, ys.end);
    // Labels that would run into the other axis's labels at the corner are left out.
    let y_fmt = |v: &f64| {
        let y = chart_y(*v, frame.y, top_px, bottom_px);
        if bottom_px - y < y_skip {
            String::new()
        } else {
            fixed_label(*v, y_decimals)
        }
    };
    let x_fmt = |v: &f64| {
        let text = x_tick_text(*v, frame, x_decimals);
        let x = left + ((v - frame.x.0) / (frame.x.1 - frame.x.0) * (right_px - left) as f64) as i32;
        let half = (text.len() as i32 * pxi * 3) / 10;
        if x - half < left - y_tick_w.min(pxi) / 2 - tick_gap || x + half > right_px + right - 2 {
            String::new()
        } else {
            text
        }
    };
    chart
        .configure_mesh()
        .x_desc(frame.x_label)
        .y_desc(frame.y_label)
        .x_labels(n_x)
        .y_labels(n_y)
        .x_label_formatter(&x_fmt)
        .y_label_formatter(&y_fmt)
        .max_light_lines(2)
        .label_style(style.clone())
        .axis_desc_style(style)
        .light_line_style(RGBColor(0xEE, 0xEE, 0xEE))
        .draw()
        .map_err(fail)?;
    drawn.plots.push(PlotBox {
        left,
        top: top_px,
        right: right_px,
        bottom: bottom_px,
        x0: frame.x.0,
        x1: frame.x.1,
        log_x: frame.log_x,
    });
    Ok(chart)
}

/// The pixel row of a y value inside a plotting area.
fn chart_y(v: f64, (y0, y1): (f64, f64), top: i32, bottom: i32) -> i32 {
    bottom - ((v - y0) / (y1 - y0) * (bottom - top) as f64) as i32
}

/// Records a data curve's pixels (points with a non-finite value are gaps).
pub(crate) fn record_curve<DB: DrawingBackend>(chart: &Chart<DB>, points: &[(f64, f64)], drawn: &mut Drawn) {
    drawn
        .curves
        .push(points.iter().filter(|p| p.0.is_finite() && p.1.is_finite()).map(|p| chart.backend_coord(p)).collect());
}

#[cfg(test)]
mod tests {
    use super::{fixed_label, log_tick_label, tick_decimals};

    #[test]
    fn tick_labels_have_the_decimals_their_step_needs_and_no_negative_zero() {
        assert_eq!(tick_decimals(&[0.0, 2.0, 4.0]), 0);
        assert_eq!(tick_decimals(&[0.0, 0.5, 1.0]), 1);
        assert_eq!(tick_decimals(&[0.0012, 0.0014]), 4);
        assert_eq!(fixed_label(-0.0000001, 2), "0");
        assert_eq!(fixed_label(1.2, 2), "1.20");
    }

    #[test]
    fn log_ticks_show_the_value() {
        assert_eq!(log_tick_label(1.0), "10.0");
        assert_eq!(log_tick_label(0.0), "1.00");
        assert_eq!(log_tick_label(-2.0), "0.0100");
    }
}
