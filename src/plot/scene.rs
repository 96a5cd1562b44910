//! The scene at one instant: base, rigid link 1, the deformed link 2 (chord plus an
//! exaggerated w), the tip mass, the surface now and at its start, the contact point
//! and the contact force arrow, drawn to scale (equal axes); with a replay
//! (docs/model.md §11) also the planned tip path, the replayed one up to the time
//! shown and the replayed arm then. The surface angle is the run's own `alpha`
//! series: nothing here plans or solves.

use plotters::coord::Shift;
use plotters::prelude::*;

use super::layout::{self, Drawn, LegendEntry};
use super::replay;
use super::style::{self, Dash, Style};
use super::{at, fail, palette, sample_index, PlotError, View};
use crate::model::surface::Surface;
use crate::model::Results;

/// The planned tip path's style: dotted, so that it stands apart from the surface it
/// follows and from the replayed path drawn over it, in grey-scale print too.
const PLANNED: Style = Style::dashed(Dash::Dotted);

/// A round deflection magnification (1, 2 or 5 times a power of ten) that makes the
/// largest deflection about a tenth of link 2 on screen; never below 1.
pub fn auto_exaggeration(r: &Results) -> f64 {
    let max_w = r.diagnostics.max_abs_w;
    if max_w.is_nan() || max_w <= 0.0 {
        return 1.0;
    }
    let want = 0.1 * r.params.l2 / max_w;
    if want <= 1.0 {
        return 1.0;
    }
    round_factor(want)
}

/// The largest round factor (1, 2 or 5 times a power of ten) not above `want` (>= 1).
pub(crate) fn round_factor(want: f64) -> f64 {
    let decade = libm::pow(10.0, libm::floor(libm::log10(want)));
    [5.0, 2.0, 1.0].into_iter().map(|m| m * decade).find(|&f| f <= want).unwrap_or(decade)
}

/// Draws the scene at the view's time.
pub fn draw_scene<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    r: &Results,
    view: &View,
) -> Result<Drawn, PlotError> {
    area.fill(&WHITE).map_err(fail)?;
    let mut drawn = Drawn::default();
    let p = &r.params;
    let i = sample_index(r, view)?;
    let gain = view.exaggeration.unwrap_or_else(|| auto_exaggeration(r));
    let (t1, t2) = (at(&r.theta1, i, "theta1")?, at(&r.theta2, i, "theta2")?);
    let joint = (p.l1 * libm::cos(t1), p.l1 * libm::sin(t1));
    let (c2, s2) = (libm::cos(t2), libm::sin(t2));
    let row = r.w.row(i).ok_or_else(|| PlotError(format!("the beam shape has no sample {i}")))?;
    let link2: Vec<(f64, f64)> = r
        .beam_x
        .iter()
        .zip(row)
        .map(|(x, w)| (joint.0 + x * c2 - gain * w * s2, joint.1 + x * s2 + gain * w * c2))
        .collect();
    let tip = (at(&r.tip_x, i, "tip_x")?, at(&r.tip_y, i, "tip_y")?);
    let contact = (at(&r.contact_x, i, "contact_x")?, at(&r.contact_y, i, "contact_y")?);
    let force = (at(&r.fx, i, "fx")?, at(&r.fy, i, "fy")?);
    let replayed = replay::overlay(r, i)?;

    // The surface around the task segment, now and at its start angle.
    let surface = Surface::new(&p.surface);
    let (ua, ub) = (p.path.u_start.min(p.path.u_end), p.path.u_start.max(p.path.u_end));
    let reach = 0.25 * (p.l1 + p.l2);
    let curve = |alpha: f64| -> Vec<(f64, f64)> {
        (0..=80)
            .map(|k| {
                let u = ua - reach + (ub - ua + 2.0 * reach) * k as f64 / 80.0;
                let s = surface.point(u, alpha);
                (s.x, s.y)
            })
            .collect()
    };
    let now = curve(at(&r.alpha, i, "alpha")?);
    let start = curve(p.surface.alpha_start);
    // The surface near the contact point frames the picture too.
    let near: Vec<(f64, f64)> =
        now.iter().copied().filter(|q| libm::hypot(q.0 - contact.0, q.1 - contact.1) < 0.3 * (p.l1 + p.l2)).collect();

    // Force arrow: the largest force over the run is drawn a quarter of link 2 long.
    let f_peak = r.fx.iter().zip(&r.fy).map(|(x, y)| libm::hypot(*x, *y)).fold(0.0, f64::max);
    let arrow_scale = if f_peak > 0.0 { 0.25 * p.l2 / f_peak } else { 0.0 };
    let arrow_end = (contact.0 + arrow_scale * force.0, contact.1 + arrow_scale * force.1);

    // Caption and legend above the picture, so neither covers it.
    let px = view.font_px.max(6);
    let mut top = px as i32 / 2;
    let title = format!(
        "Arm at t = {:.2} s, |F| = {:.3} N (w drawn x{gain})",
        at(&r.t, i, "t")?,
        libm::hypot(force.0, force.1)
    );
    top += layout::caption(area, &title, px + 2, top)?;
    let mut entries = vec![
        LegendEntry::line("surface at start", palette::GREY, Style::dashed(Dash::LongDash), 2u32.max(view.line_px)),
        LegendEntry::line("surface now", palette::GREEN, Style::SOLID, 3u32.max(view.line_px)),
        LegendEntry::line("link 2", palette::BLUE, Style::SOLID, 4u32.max(view.line_px)),
    ];
    if let Some(o) = &replayed {
        entries.push(LegendEntry::line("planned tip path", palette::ORANGE, PLANNED, 4u32.max(view.line_px)));
        entries.push(LegendEntry::line(&o.label, palette::PURPLE, Style::SOLID, 2u32.max(view.line_px)));
    }
    top += layout::legend_strip(area, &entries, top, px, &mut drawn)?;

    // Equal axes around everything that matters.
    let mut pts: Vec<(f64, f64)> = vec![(0.0, 0.0), joint, tip, contact, arrow_end];
    pts.extend(link2.iter().chain(&near).copied());
    if let Some(o) = &replayed {
        // Both whole paths, so the picture is framed alike at every time.
        pts.extend(o.planned.iter().chain(&o.whole).chain(&o.arm).copied());
    }
    let (mut x0, mut x1, mut y0, mut y1) = pts.iter().fold((f64::MAX, f64::MIN, f64::MAX, f64::MIN), |b, q| {
        (b.0.min(q.0), b.1.max(q.0), b.2.min(q.1), b.3.max(q.1))
    });
    let pad = 0.12 * (x1 - x0).max(y1 - y0).max(0.1);
    (x0, x1, y0, y1) = (x0 - pad, x1 + pad, y0 - pad, y1 + pad);
    let (w_px, h_px) = area.dim_in_pixel();
    let margin = 6;
    let plot_w = (w_px as f64 - 2.0 * margin as f64).max(10.0);
    let plot_h = (h_px as f64 - top as f64 - 2.0 * margin as f64).max(10.0);
    let aspect = plot_w / plot_h;
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    let (mut hw, mut hh) = (0.5 * (x1 - x0), 0.5 * (y1 - y0));
    if hw / hh < aspect {
        hw = hh * aspect;
    } else {
        hh = hw / aspect;
    }
    let mut chart = ChartBuilder::on(area)
        .margin(margin)
        .margin_top(top + margin)
        .build_cartesian_2d((cx - hw)..(cx + hw), (cy - hh)..(cy + hh))
        .map_err(fail)?;

    // Curves are cut to the picture (plotters would pin outside points to its edge).
    let inside = |q: &(f64, f64)| (q.0 - cx).abs() <= hw && (q.1 - cy).abs() <= hh;
    let start: Vec<(f64, f64)> = start.into_iter().filter(inside).collect();
    let now: Vec<(f64, f64)> = now.into_iter().filter(inside).collect();
    style::draw_line(&mut chart, &start, (palette::GREY, 2u32.max(view.line_px)), Style::dashed(Dash::LongDash))?;
    chart
        .draw_series(LineSeries::new(now.iter().copied(), palette::GREEN.stroke_width(3u32.max(view.line_px))))
        .map_err(fail)?;
    if let Some(o) = &replayed {
        // The planned path under the replayed one, wider, so both show where they meet.
        let planned: Vec<(f64, f64)> = o.planned.iter().copied().filter(inside).collect();
        let path: Vec<(f64, f64)> = o.replayed.iter().copied().filter(inside).collect();
        style::draw_line(&mut chart, &planned, (palette::ORANGE, 4u32.max(view.line_px)), PLANNED)?;
        chart
            .draw_series(LineSeries::new(path.iter().copied(), palette::PURPLE.stroke_width(2u32.max(view.line_px))))
            .map_err(fail)?;
        layout::record_curve(&chart, &planned, &mut drawn);
        layout::record_curve(&chart, &path, &mut drawn);
    }
    chart
        .draw_series(std::iter::once(PathElement::new(
            vec![(0.0, 0.0), joint],
            palette::INK.stroke_width(6u32.max(view.line_px)),
        )))
        .map_err(fail)?;
    chart
        .draw_series(LineSeries::new(link2.iter().copied(), palette::BLUE.stroke_width(4u32.max(view.line_px))))
        .map_err(fail)?;
    chart
        .draw_series([
            Circle::new((0.0, 0.0), 9, palette::INK.filled()),
            Circle::new(joint, 6, palette::INK.filled()),
            Circle::new(tip, 8, palette::VERMILLION.filled()),
            Circle::new(contact, 4, palette::GREEN.filled()),
        ])
        .map_err(fail)?;
    if arrow_scale > 0.0 && libm::hypot(arrow_end.0 - contact.0, arrow_end.1 - contact.1) > 1e-9 {
        chart.draw_series(arrow(contact, arrow_end, 0.12 * p.l2.min(hw))).map_err(fail)?;
    }
    for curve in [&start, &now, &link2] {
        layout::record_curve(&chart, curve, &mut drawn);
    }
    if let Some(o) = &replayed {
        let arm = (palette::PURPLE, 2u32.max(view.line_px));
        style::draw_line(&mut chart, &o.arm, arm, Style::dashed(Dash::LongDash))?;
        chart.draw_series(std::iter::once(Circle::new(o.tip, 11, arm.0.stroke_width(arm.1)))).map_err(fail)?;
        layout::record_curve(&chart, &o.arm, &mut drawn);
    }
    Ok(drawn)
}

/// An arrow from `a` to `b` as three strokes; `head` is the length of the barbs.
fn arrow(a: (f64, f64), b: (f64, f64), head: f64) -> Vec<PathElement<(f64, f64)>> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = libm::hypot(dx, dy);
    let head = head.min(0.4 * len);
    let (ux, uy) = (dx / len, dy / len);
    let barb = |sign: f64| {
        let (c, s) = (0.88, 0.47 * sign); // +-28 degrees
        (b.0 - head * (c * ux - s * uy), b.1 - head * (s * ux + c * uy))
    };
    let style = palette::VERMILLION.stroke_width(3);
    vec![
        PathElement::new(vec![a, b], style),
        PathElement::new(vec![barb(1.0), b], style),
        PathElement::new(vec![barb(-1.0), b], style),
    ]
}
