//! The scene at one instant: base, rigid link 1, the deformed link 2 (chord plus an
//! exaggerated w), the tip mass, the surface now and at its start, the contact point
//! and the contact force arrow, drawn to scale (equal axes).

use plotters::coord::Shift;
use plotters::prelude::*;

use super::chart::{draw_legend, Corner, LegendEntry};
use super::{fail, palette, PlotError, View};
use crate::model::planning::surface_angle;
use crate::model::surface::Surface;
use crate::model::Results;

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
    let decade = 10f64.powf(want.log10().floor());
    [5.0, 2.0, 1.0].into_iter().map(|m| m * decade).find(|&f| f <= want).unwrap_or(decade)
}

/// Draws the scene at the view's time.
pub fn draw_scene<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    r: &Results,
    view: &View,
) -> Result<(), PlotError> {
    area.fill(&WHITE).map_err(fail)?;
    let p = &r.params;
    let i = view.time_index.min(r.t.len() - 1);
    let gain = view.exaggeration.unwrap_or_else(|| auto_exaggeration(r));
    let (t1, t2) = (r.theta1[i], r.theta2[i]);
    let joint = (p.l1 * t1.cos(), p.l1 * t1.sin());
    let (e2, n2) = ((t2.cos(), t2.sin()), (-t2.sin(), t2.cos()));
    let link2: Vec<(f64, f64)> = r
        .beam_x
        .iter()
        .zip(&r.w[i])
        .map(|(x, w)| (joint.0 + x * e2.0 + gain * w * n2.0, joint.1 + x * e2.1 + gain * w * n2.1))
        .collect();
    let tip = (r.tip_x[i], r.tip_y[i]);
    let contact = (r.contact_x[i], r.contact_y[i]);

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
    let now = curve(surface_angle(p, r.t[i]).pos);
    let start = curve(p.surface.alpha_start);
    // The surface near the contact point frames the picture too.
    let near: Vec<(f64, f64)> =
        now.iter().copied().filter(|q| (q.0 - contact.0).hypot(q.1 - contact.1) < 0.3 * (p.l1 + p.l2)).collect();

    // Force arrow: the largest force over the run is drawn a quarter of link 2 long.
    let f_peak = r.fx.iter().zip(&r.fy).map(|(x, y)| x.hypot(*y)).fold(0.0, f64::max);
    let arrow_scale = if f_peak > 0.0 { 0.25 * p.l2 / f_peak } else { 0.0 };
    let arrow_end = (contact.0 + arrow_scale * r.fx[i], contact.1 + arrow_scale * r.fy[i]);

    // Equal axes around everything that matters.
    let mut pts: Vec<(f64, f64)> = vec![(0.0, 0.0), joint, tip, contact, arrow_end];
    pts.extend(link2.iter().chain(&near).copied());
    let (mut x0, mut x1, mut y0, mut y1) = pts.iter().fold((f64::MAX, f64::MIN, f64::MAX, f64::MIN), |b, q| {
        (b.0.min(q.0), b.1.max(q.0), b.2.min(q.1), b.3.max(q.1))
    });
    let pad = 0.12 * (x1 - x0).max(y1 - y0).max(0.1);
    (x0, x1, y0, y1) = (x0 - pad, x1 + pad, y0 - pad, y1 + pad);
    let (w_px, h_px) = area.dim_in_pixel();
    let caption_px = view.font_px + 3;
    let plot_h = (h_px as f64 - 2.5 * caption_px as f64).max(10.0);
    let aspect = (w_px as f64).max(10.0) / plot_h;
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    let (mut hw, mut hh) = (0.5 * (x1 - x0), 0.5 * (y1 - y0));
    if hw / hh < aspect {
        hw = hh * aspect;
    } else {
        hh = hw / aspect;
    }
    let font = |px: u32| ("sans-serif", px).into_font().color(&palette::INK);
    let mut chart = ChartBuilder::on(area)
        .caption(format!("Arm at t = {:.2} s (w drawn x{gain})", r.t[i]), font(caption_px))
        .margin(6)
        .build_cartesian_2d((cx - hw)..(cx + hw), (cy - hh)..(cy + hh))
        .map_err(fail)?;

    // Curves are cut to the picture (plotters would pin outside points to its edge).
    let inside = |q: &(f64, f64)| (q.0 - cx).abs() <= hw && (q.1 - cy).abs() <= hh;
    let start: Vec<(f64, f64)> = start.into_iter().filter(inside).collect();
    let now: Vec<(f64, f64)> = now.into_iter().filter(inside).collect();
    let grey = palette::GREY.stroke_width(2);
    chart.draw_series(DashedLineSeries::new(start, 6, 5, grey)).map_err(fail)?;
    chart.draw_series(LineSeries::new(now, palette::GREEN.stroke_width(3))).map_err(fail)?;
    chart
        .draw_series(std::iter::once(PathElement::new(vec![(0.0, 0.0), joint], palette::INK.stroke_width(6))))
        .map_err(fail)?;
    chart.draw_series(LineSeries::new(link2, palette::BLUE.stroke_width(4))).map_err(fail)?;
    chart
        .draw_series([
            Circle::new((0.0, 0.0), 9, palette::INK.filled()),
            Circle::new(joint, 6, palette::INK.filled()),
            Circle::new(tip, 8, palette::VERMILLION.filled()),
            Circle::new(contact, 4, palette::GREEN.filled()),
        ])
        .map_err(fail)?;
    if arrow_scale > 0.0 && (arrow_end.0 - contact.0).hypot(arrow_end.1 - contact.1) > 1e-9 {
        chart.draw_series(arrow(contact, arrow_end, 0.12 * p.l2.min(hw))).map_err(fail)?;
    }
    let label = format!("|F| = {:.3} N", r.fx[i].hypot(r.fy[i]));
    chart
        .draw_series(std::iter::once(Text::new(label, (cx - hw * 0.95, cy - hh * 0.85), font(view.font_px))))
        .map_err(fail)?;
    let entries = [
        LegendEntry { label: "surface at start", color: palette::GREY, dashed: true, width: 2 },
        LegendEntry { label: "surface now", color: palette::GREEN, dashed: false, width: 3 },
        LegendEntry { label: "link 2", color: palette::BLUE, dashed: false, width: 4 },
    ];
    draw_legend(&chart.plotting_area().strip_coord_spec(), &entries, Corner::UpperRight, view.font_px)
}

/// An arrow from `a` to `b` as three strokes; `head` is the length of the barbs.
fn arrow(a: (f64, f64), b: (f64, f64), head: f64) -> Vec<PathElement<(f64, f64)>> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = dx.hypot(dy);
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
