//! The diagram of the model (docs/model.md §1 and §3), drawn from a run at one
//! sample: the base, link 1 at theta1, the chord of link 2 at theta2 (both absolute,
//! from the X axis), w(x) exaggerated from the chord, the surface with its pivot C,
//! the angle alpha of its tangent at C and the coordinate u along it, the tip p, the
//! closest point r, the curve's normal n-hat there and the gap g. Drawn with plain
//! elements on the whole area and no text measured, so it renders the same on every
//! backend (`docs/diagram.svg` is its SVG at the defaults).

use std::f64::consts::FRAC_PI_2;

use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::{at, fail, palette, scene, PlotError};
use crate::model::surface::Surface;
use crate::model::Results;

/// The diagram's size in pixels.
pub const DIAGRAM_SIZE: (u32, u32) = (800, 520);

/// The length of the u arrow along the tangent at C, m.
const U_ARROW: f64 = 0.07;

/// The sample the diagram shows: the middle of the motion.
pub fn diagram_sample(r: &Results) -> usize {
    (r.params.steps / 2).min(r.t.len().saturating_sub(1))
}

/// World (m) to pixel coordinates: equal axes, y up.
#[derive(Debug, Clone, Copy)]
struct Map {
    /// The world point at the lower left corner, m.
    origin: (f64, f64),
    /// Pixels per metre.
    scale: f64,
}

impl Map {
    /// The map that shows every point with a margin of `pad` m, centred.
    fn around(points: &[(f64, f64)], pad: f64) -> Map {
        let (x0, x1, y0, y1) = points.iter().fold((f64::MAX, f64::MIN, f64::MAX, f64::MIN), |b, q| {
            (b.0.min(q.0), b.1.max(q.0), b.2.min(q.1), b.3.max(q.1))
        });
        let (w, h) = (DIAGRAM_SIZE.0 as f64, DIAGRAM_SIZE.1 as f64);
        let scale = (w / (x1 - x0 + 2.0 * pad)).min(h / (y1 - y0 + 2.0 * pad));
        let origin = (0.5 * (x0 + x1) - 0.5 * w / scale, 0.5 * (y0 + y1) - 0.5 * h / scale);
        Map { origin, scale }
    }

    fn px(&self, (x, y): (f64, f64)) -> (i32, i32) {
        let h = DIAGRAM_SIZE.1 as f64;
        ((self.scale * (x - self.origin.0)).round() as i32, (h - self.scale * (y - self.origin.1)).round() as i32)
    }

    /// Whether a world point is inside the picture.
    fn shows(&self, q: (f64, f64)) -> bool {
        let (x, y) = self.px(q);
        (0..=DIAGRAM_SIZE.0 as i32).contains(&x) && (0..=DIAGRAM_SIZE.1 as i32).contains(&y)
    }
}

/// A point at angle `a` (rad) and distance `d` from `c`.
fn polar(c: (f64, f64), a: f64, d: f64) -> (f64, f64) {
    (c.0 + d * libm::cos(a), c.1 + d * libm::sin(a))
}

/// Everything the diagram draws, in world coordinates, from the run at sample `i`.
struct Scene {
    joint: (f64, f64),
    tip: (f64, f64),
    closest: (f64, f64),
    pivot: (f64, f64),
    theta: [f64; 2],
    alpha: f64,
    normal: (f64, f64),
    gap: f64,
    link2: Vec<(f64, f64)>,
    /// The point of link 2 farthest from the chord, and its foot on the chord.
    bulge: ((f64, f64), (f64, f64)),
    gain: f64,
    surface: Vec<(f64, f64)>,
}

fn scene_at(r: &Results, i: usize) -> Result<Scene, PlotError> {
    let p = &r.params;
    let theta = [at(&r.theta1, i, "theta1")?, at(&r.theta2, i, "theta2")?];
    let alpha = at(&r.alpha, i, "alpha")?;
    let joint = polar((0.0, 0.0), theta[0], p.l1);
    let tip = (at(&r.tip_x, i, "tip_x")?, at(&r.tip_y, i, "tip_y")?);
    let closest = (at(&r.contact_x, i, "contact_x")?, at(&r.contact_y, i, "contact_y")?);
    let gap = at(&r.gap, i, "gap")?;
    // p - r = g n-hat (docs/model.md §3); at zero gap the frame's normal n(alpha) shows the side.
    let normal = if gap != 0.0 {
        ((tip.0 - closest.0) / gap, (tip.1 - closest.1) / gap)
    } else {
        (-libm::sin(alpha), libm::cos(alpha))
    };
    let row = r.w.row(i).ok_or_else(|| PlotError(format!("the beam shape has no sample {i}")))?;
    let max_w = row.iter().fold(0.0f64, |m, w| m.max(w.abs()));
    // w drawn about a tenth of link 2 high, by a round factor.
    let gain = if max_w > 0.0 && 0.1 * p.l2 > max_w { scene::round_factor(0.1 * p.l2 / max_w) } else { 1.0 };
    let (c2, s2) = (libm::cos(theta[1]), libm::sin(theta[1]));
    let on_link = |x: f64, w: f64| (joint.0 + x * c2 - gain * w * s2, joint.1 + x * s2 + gain * w * c2);
    let link2: Vec<(f64, f64)> = r.beam_x.iter().zip(row).map(|(x, w)| on_link(*x, *w)).collect();
    let k = (0..row.len()).max_by(|a, b| row[*a].abs().total_cmp(&row[*b].abs())).unwrap_or(0);
    let xk = r.beam_x.get(k).copied().unwrap_or(0.5 * p.l2);
    let bulge = (on_link(xk, row.get(k).copied().unwrap_or(0.0)), on_link(xk, 0.0));
    let s = Surface::new(&p.surface);
    let reach = 2.0 * (p.l1 + p.l2);
    let surface = (0..=400)
        .map(|k| {
            let q = s.point(-reach + 2.0 * reach * k as f64 / 400.0, alpha);
            (q.x, q.y)
        })
        .collect();
    Ok(Scene {
        joint,
        tip,
        closest,
        pivot: (p.surface.pivot[0], p.surface.pivot[1]),
        theta,
        alpha,
        normal,
        gap,
        link2,
        bulge,
        gain,
        surface,
    })
}

/// Draws the diagram of the model from the run `r` at sample [`diagram_sample`].
pub fn draw_diagram<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, r: &Results) -> Result<(), PlotError> {
    let s = scene_at(r, diagram_sample(r))?;
    let n_dir = libm::atan2(s.normal.1, s.normal.0);
    let mut framed = vec![(0.0, 0.0), (0.4, 0.0), (0.0, 0.4), s.joint, s.tip, s.closest, s.pivot];
    framed.extend([polar(s.closest, n_dir, 0.2), polar(s.pivot, s.alpha, U_ARROW), (s.pivot.0 + 0.2, s.pivot.1)]);
    framed.extend(&s.link2);
    let m = Map::around(&framed, 0.1);
    area.fill(&WHITE).map_err(fail)?;
    let line = |pts: &[(f64, f64)], color: RGBColor, width: u32| {
        let px: Vec<(i32, i32)> = pts.iter().map(|q| m.px(*q)).collect();
        area.draw(&PathElement::new(px, color.stroke_width(width))).map_err(fail)
    };
    let dashed = |a: (f64, f64), b: (f64, f64), color: RGBColor| {
        let style = color.stroke_width(2);
        area.draw(&DashedPathElement::new(vec![m.px(a), m.px(b)], 8, 6, style)).map_err(fail)
    };
    let arrow = |a: (f64, f64), b: (f64, f64), color: RGBColor| -> Result<(), PlotError> {
        line(&[a, b], color, 2)?;
        let dir = libm::atan2(b.1 - a.1, b.0 - a.0);
        let head = 0.035;
        line(&[polar(b, dir + 2.7, head), b, polar(b, dir - 2.7, head)], color, 2)
    };
    let arc = |c: (f64, f64), from: f64, to: f64, radius: f64, color: RGBColor| {
        let pts: Vec<(f64, f64)> = (0..=40).map(|k| polar(c, from + (to - from) * k as f64 / 40.0, radius)).collect();
        line(&pts, color, 2)
    };
    let label = |text: &str, q: (f64, f64), color: RGBColor| {
        let style = ("sans-serif", 20).into_font().color(&color).pos(Pos::new(HPos::Center, VPos::Center));
        area.draw(&Text::new(text.to_string(), m.px(q), style)).map_err(fail)
    };
    let dot = |q: (f64, f64), radius: i32, color: RGBColor| {
        area.draw(&Circle::new(m.px(q), radius, color.filled())).map_err(fail)
    };
    let ink = palette::INK;
    let origin = (0.0, 0.0);
    let t = at(&r.t, diagram_sample(r), "t")?;
    let caption = format!("The arm and the surface at t = {t:.2} s (w drawn ×{})", s.gain);
    let style = ("sans-serif", 18).into_font().color(&palette::GREY).pos(Pos::new(HPos::Left, VPos::Top));
    area.draw(&Text::new(caption, (12, 12), style)).map_err(fail)?;

    // The fixed frame at the base.
    arrow(origin, (0.35, 0.0), palette::GREY)?;
    arrow(origin, (0.0, 0.35), palette::GREY)?;
    label("X", (0.39, -0.03), palette::GREY)?;
    label("Y", (-0.04, 0.38), palette::GREY)?;

    // The surface, its pivot C, its tangent at C (the u axis) and alpha from the horizontal.
    // The surface is cut to the picture (an outside point would be pinned to its edge).
    let shown: Vec<(f64, f64)> = s.surface.iter().copied().filter(|q| m.shows(*q)).collect();
    line(&shown, palette::GREEN, 3)?;
    let (c, t_dir) = (s.pivot, s.alpha);
    dashed(polar(c, t_dir, -U_ARROW), c, palette::GREEN)?;
    arrow(c, polar(c, t_dir, U_ARROW), palette::GREEN)?;
    label("u", polar(polar(c, t_dir, U_ARROW), t_dir - FRAC_PI_2, 0.04), palette::GREEN)?;
    dashed(c, (c.0 + 0.18, c.1), palette::GREY)?;
    arc(c, 0.0, s.alpha, 0.1, palette::GREEN)?;
    label("α", polar(c, 0.5 * s.alpha, 0.14), palette::GREEN)?;
    dot(c, 5, ink)?;
    label("C", (c.0 + 0.05, c.1 - 0.04), ink)?;

    // Link 1 at theta1, link 2's chord at theta2 and the beam bent by w(x) from it.
    line(&[origin, s.joint], ink, 6)?;
    arc(origin, 0.0, s.theta[0], 0.12, palette::BLUE)?;
    label("θ1", polar(origin, 0.5 * s.theta[0], 0.17), palette::BLUE)?;
    label("l1", polar(polar(origin, s.theta[0], 0.5 * r.params.l1), s.theta[0] + FRAC_PI_2, 0.05), ink)?;
    dashed(s.joint, (s.joint.0 + 0.32, s.joint.1), palette::GREY)?;
    dashed(s.joint, s.tip, palette::BLUE)?;
    arc(s.joint, 0.0, s.theta[1], 0.22, palette::BLUE)?;
    label("θ2", polar(s.joint, 0.5 * s.theta[1], 0.29), palette::BLUE)?;
    let chord_mid = polar(s.joint, s.theta[1], 0.5 * r.params.l2);
    label("l2", polar(chord_mid, s.theta[1] - FRAC_PI_2, 0.05), palette::BLUE)?;
    line(&s.link2, palette::BLUE, 4)?;
    line(&[s.bulge.1, s.bulge.0], palette::PURPLE, 2)?;
    let side = (s.bulge.0 .0 - s.bulge.1 .0, s.bulge.0 .1 - s.bulge.1 .1);
    let away = libm::atan2(side.1, side.0);
    label(&format!("w(x) ×{}", s.gain), polar(s.bulge.0, away, 0.045), palette::PURPLE)?;
    dot(origin, 9, ink)?;
    dot(s.joint, 6, ink)?;

    // The tip p, the closest point r, the normal n-hat at r and the gap g = (p - r) . n-hat.
    arrow(s.closest, polar(s.closest, n_dir, 0.15), palette::VERMILLION)?;
    label("n̂", polar(polar(s.closest, n_dir, 0.17), n_dir + FRAC_PI_2, 0.035), palette::VERMILLION)?;
    line(&[s.closest, s.tip], palette::ORANGE, 3)?;
    let mid = (0.5 * (s.closest.0 + s.tip.0), 0.5 * (s.closest.1 + s.tip.1));
    label("g", polar(mid, n_dir - FRAC_PI_2, 0.04), palette::ORANGE)?;
    dot(s.tip, 7, palette::VERMILLION)?;
    dot(s.closest, 5, palette::GREEN)?;
    let outward = if s.gap < 0.0 { n_dir + std::f64::consts::PI } else { n_dir };
    label("p", polar(s.tip, outward, 0.045), palette::VERMILLION)?;
    // r's label between n-hat and the surface, on the side away from C (where the u arrow is).
    let from_c = (s.closest.0 - c.0) * libm::cos(t_dir) + (s.closest.1 - c.1) * libm::sin(t_dir);
    let away_from_c = |a: f64| from_c * (libm::cos(a) * libm::cos(t_dir) + libm::sin(a) * libm::sin(t_dir));
    let r_dir = if away_from_c(n_dir + 0.6) >= away_from_c(n_dir - 0.6) { n_dir + 0.6 } else { n_dir - 0.6 };
    label("r", polar(s.closest, r_dir, 0.05), palette::GREEN)?;
    Ok(())
}

/// The diagram of the model as SVG text.
pub fn diagram_svg(r: &Results) -> Result<String, PlotError> {
    let mut text = String::new();
    {
        let area = SVGBackend::with_string(&mut text, DIAGRAM_SIZE).into_drawing_area();
        draw_diagram(&area, r)?;
        area.present().map_err(fail)?;
    }
    Ok(text)
}
