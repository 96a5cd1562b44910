//! Line styles: each curve of a chart has its own dash pattern or marker as well as
//! its colour, from one small fixed set, so that its legend reads in grey-scale print
//! and without colour vision. The dashes and markers are drawn as geometry (a path per
//! dash, a filled shape per marker, measured in pixels along the curve), so every
//! backend draws them alike: the page's canvases, its SVG downloads and plotters' SVG.

use plotters::coord::Shift;
use plotters::element::{Drawable, PointCollection};
use plotters::prelude::*;
use plotters_backend::{BackendCoord, DrawingErrorKind};

use super::layout::Chart;
use super::{fail, PlotError};

/// A dash pattern.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dash {
    /// Unbroken.
    Solid,
    /// Long dashes.
    LongDash,
    /// Short dashes.
    ShortDash,
    /// A long dash and a dot.
    DashDot,
    /// Dots.
    Dotted,
}

impl Dash {
    /// Its on and off lengths along a 2 px line, px, repeated (as SVG's
    /// stroke-dasharray); none for a solid line. A wider line's are as much longer.
    pub const fn pattern(self) -> &'static [f64] {
        match self {
            Dash::Solid => &[],
            Dash::LongDash => &[12.0, 6.0],
            Dash::ShortDash => &[5.0, 4.0],
            Dash::DashDot => &[10.0, 4.0, 2.0, 4.0],
            Dash::Dotted => &[2.0, 4.0],
        }
    }
}

/// A filled mark drawn along a line at regular intervals of x.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Marker {
    /// No mark.
    None,
    /// A disc.
    Circle,
    /// A square.
    Square,
    /// A triangle, point up.
    Triangle,
    /// A square on its corner.
    Diamond,
}

/// How a line is drawn besides its colour and width: no two lines of a chart share one.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Style {
    /// Its dash pattern.
    pub dash: Dash,
    /// Its marker.
    pub marker: Marker,
}

impl Style {
    /// Unbroken, unmarked.
    pub const SOLID: Style = Style { dash: Dash::Solid, marker: Marker::None };

    /// Dashed by `dash`, unmarked.
    pub const fn dashed(dash: Dash) -> Style {
        Style { dash, marker: Marker::None }
    }

    /// The same dashes with `marker`.
    pub const fn marked(self, marker: Marker) -> Style {
        Style { marker, ..self }
    }

    /// The same marker with `dash`.
    pub const fn dashed_as(self, dash: Dash) -> Style {
        Style { dash, ..self }
    }
}

/// The markers of a comparison's variants, in the order of the runs (as their colours).
pub const VARIANT_MARKERS: [Marker; 5] =
    [Marker::None, Marker::Circle, Marker::Square, Marker::Triangle, Marker::Diamond];

/// The styles of joint 1's and joint 2's lines in a chart of one run: joint 2's
/// marked with discs (the rigid torques are these long-dashed).
pub const JOINTS: [Style; 2] = [Style::SOLID, Style::SOLID.marked(Marker::Circle)];

/// The styles of the beam's six shapes of the motion, besides the solid line of now.
pub const BEAM_TIMES: [Style; 6] = [
    Style::dashed(Dash::LongDash),
    Style::dashed(Dash::ShortDash),
    Style::dashed(Dash::DashDot),
    Style::dashed(Dash::Dotted),
    Style::SOLID.marked(Marker::Circle),
    Style::SOLID.marked(Marker::Square),
];

/// The style of variant `i`'s lines in a comparison: solid with its marker (as its
/// colour, one a variant); tau2's are these long-dashed.
pub fn variant_style(i: usize) -> Style {
    Style::SOLID.marked(VARIANT_MARKERS[i % VARIANT_MARKERS.len()])
}

/// The markers' spacing in x along a 2 px line, px (a wider line's as much wider).
const MARKER_SPACING_PX: f64 = 48.0;

/// The stretches of the polyline `points` that the dash `pattern` (on, off, ... lengths
/// in px) draws, measured in pixels at `px` pixels per unit of x and of y; the whole
/// polyline for a solid line.
fn dashes(points: &[(f64, f64)], pattern: &[f64], px: (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let Some(&first) = points.first() else { return Vec::new() };
    if pattern.is_empty() || !pattern.iter().all(|d| *d > 0.0) || !(px.0.is_finite() && px.1.is_finite()) {
        return vec![points.to_vec()];
    }
    let mut out = Vec::new();
    let (mut k, mut left, mut current) = (0, pattern[0], vec![first]);
    for pair in points.windows(2) {
        let (mut a, b) = (pair[0], pair[1]);
        let mut d = libm::hypot((b.0 - a.0) * px.0, (b.1 - a.1) * px.1);
        // Cut the segment where each on or off stretch ends within it.
        while d > left {
            let f = left / d;
            let cut = (a.0 + (b.0 - a.0) * f, a.1 + (b.1 - a.1) * f);
            if k % 2 == 0 {
                current.push(cut);
                out.push(std::mem::take(&mut current));
            } else {
                current = vec![cut];
            }
            (a, d) = (cut, d - left);
            k = (k + 1) % pattern.len();
            left = pattern[k];
        }
        left -= d;
        if k % 2 == 0 {
            current.push(b);
        }
    }
    if k % 2 == 0 && current.len() > 1 {
        out.push(current);
    }
    out
}

/// Where the marks of the `n`-th marker go along `points` (x increasing): every
/// `spacing` px of x, the first a part of it in that depends on `n`, so that the marks
/// of lines that run together do not sit on one another.
fn marks(points: &[(f64, f64)], n: usize, spacing: f64, px_x: f64) -> Vec<(f64, f64)> {
    let step = spacing / px_x;
    let mut out = Vec::new();
    let Some(first) = points.first() else { return out };
    if !(step.is_finite() && step > 0.0) {
        return out;
    }
    let mut next = first.0 + step * (n as f64 + 1.0) / 6.0;
    for pair in points.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        while b.0 > a.0 && next <= b.0 {
            if next >= a.0 {
                out.push((next, a.1 + (b.1 - a.1) * (next - a.0) / (b.0 - a.0)));
            }
            next += step;
        }
    }
    out
}

/// One filled mark at a point, `size` px from its centre to its edge.
struct Mark<C> {
    at: C,
    marker: Marker,
    size: i32,
    color: RGBColor,
}

impl<'a, C: 'a> PointCollection<'a, C> for &'a Mark<C> {
    type Point = &'a C;
    type IntoIter = std::iter::Once<&'a C>;
    fn point_iter(self) -> Self::IntoIter {
        std::iter::once(&self.at)
    }
}

impl<C, DB: DrawingBackend> Drawable<DB> for Mark<C> {
    fn draw<I: Iterator<Item = BackendCoord>>(
        &self,
        mut pos: I,
        backend: &mut DB,
        _: (u32, u32),
    ) -> Result<(), DrawingErrorKind<DB::ErrorType>> {
        let Some((x, y)) = pos.next() else { return Ok(()) };
        let (s, style) = (self.size, self.color.filled());
        match self.marker {
            Marker::None => Ok(()),
            Marker::Circle => backend.draw_circle((x, y), s as u32, &style, true),
            Marker::Square => backend.draw_rect((x - s + 1, y - s + 1), (x + s - 1, y + s - 1), &style, true),
            Marker::Triangle => backend.fill_polygon([(x, y - s - 1), (x + s + 1, y + s), (x - s - 1, y + s)], &style),
            Marker::Diamond => {
                backend.fill_polygon([(x, y - s - 1), (x + s + 1, y), (x, y + s + 1), (x - s - 1, y)], &style)
            }
        }
    }
}

/// The factor a line `width` px wide draws its dashes and marks' spacing larger by.
fn grown(width: u32) -> f64 {
    f64::from(width.max(1)) / 2.0
}

/// The pattern of `dash` for a line `width` px wide, px.
fn pattern_px(dash: Dash, width: u32) -> Vec<f64> {
    dash.pattern().iter().map(|d| d * grown(width)).collect()
}

/// The index of a marker in [`VARIANT_MARKERS`], for its marks' offset.
fn marker_index(marker: Marker) -> usize {
    VARIANT_MARKERS.iter().position(|m| *m == marker).unwrap_or(0)
}

/// Draws a line's `points` (no gaps) on a chart in `color`, `width` px wide, in `style`.
pub(crate) fn draw_line<DB: DrawingBackend>(
    chart: &mut Chart<DB>,
    points: &[(f64, f64)],
    (color, width): (RGBColor, u32),
    style: Style,
) -> Result<(), PlotError> {
    // Pixels per unit of x and y, from two corners of the plotting area.
    let (x, y) = (chart.x_range(), chart.y_range());
    let (a, b) = (chart.backend_coord(&(x.start, y.start)), chart.backend_coord(&(x.end, y.end)));
    let px = (f64::from(b.0 - a.0) / (x.end - x.start), f64::from(a.1 - b.1) / (y.end - y.start));
    let stroke = color.stroke_width(width);
    for dash in dashes(points, &pattern_px(style.dash, width), px) {
        chart.draw_series(std::iter::once(PathElement::new(dash, stroke))).map_err(fail)?;
    }
    if style.marker != Marker::None {
        let size = width as i32 + 2;
        let at = marks(points, marker_index(style.marker), MARKER_SPACING_PX * grown(width), px.0.abs());
        chart.draw_series(at.into_iter().map(|at| Mark { at, marker: style.marker, size, color })).map_err(fail)?;
    }
    Ok(())
}

/// Draws a legend's sample of a line in `style`: `length` px from `(x, y)` to the
/// right, with one mark in the middle of its first dash (of the whole, for a solid
/// line), so that the mark covers no gap.
pub(crate) fn draw_sample<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (x, y, length): (i32, i32, i32),
    (color, width): (RGBColor, u32),
    style: Style,
) -> Result<(), PlotError> {
    let ends = [(f64::from(x), f64::from(y)), (f64::from(x + length), f64::from(y))];
    let stroke = color.stroke_width(width);
    let pattern = pattern_px(style.dash, width);
    for dash in dashes(&ends, &pattern, (1.0, 1.0)) {
        let pixels: Vec<BackendCoord> = dash.iter().map(|p| (libm::round(p.0) as i32, p.1 as i32)).collect();
        area.draw(&PathElement::new(pixels, stroke)).map_err(fail)?;
    }
    let middle = pattern.first().map_or(length / 2, |on| libm::round(on / 2.0) as i32);
    let mark = Mark { at: (x + middle, y), marker: style.marker, size: width as i32 + 2, color };
    area.draw(&mark).map_err(fail)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pattern_cuts_a_line_into_its_on_stretches() {
        // 0 to 40 px along x: dash-dot 10 on, 4 off, 2 on, 4 off, repeated.
        let cut = dashes(&[(0.0, 0.0), (20.0, 0.0), (40.0, 0.0)], &[10.0, 4.0, 2.0, 4.0], (1.0, 1.0));
        let spans: Vec<(f64, f64)> = cut.iter().map(|d| (d[0].0, d.last().map_or(f64::NAN, |p| p.0))).collect();
        assert_eq!(spans, [(0.0, 10.0), (14.0, 16.0), (20.0, 30.0), (34.0, 36.0)]);
        // Measured in pixels: 2 px per unit of y makes a 5-unit upright line 10 px long.
        let cut = dashes(&[(0.0, 0.0), (0.0, 5.0)], &[4.0, 2.0], (1.0, 2.0));
        assert_eq!(cut, [vec![(0.0, 0.0), (0.0, 2.0)], vec![(0.0, 3.0), (0.0, 5.0)]]);
        assert_eq!(dashes(&[(0.0, 0.0), (1.0, 1.0)], &[], (1.0, 1.0)).len(), 1);
        // Every 10 px of x from 10 / 6 on (the first marker's offset), at the line's height there.
        let at = marks(&[(0.0, 0.0), (30.0, 30.0)], 0, 10.0, 1.0);
        assert_eq!(at.len(), 3);
        assert!(at
            .iter()
            .zip([10.0 / 6.0, 70.0 / 6.0, 130.0 / 6.0])
            .all(|(p, x)| (p.0 - x).abs() < 1e-12 && p.0 == p.1));
    }
}
