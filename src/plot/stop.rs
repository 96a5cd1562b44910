//! The hold's torques on a chart (docs/model.md §6.1, §10.4): with a hold, a torque
//! chart takes its vertical range from the motion before the stop, the stop's impulse
//! and the hold's ringing beyond it are clipped at the chart's edge, and the stop's
//! sample is marked as the impulse it is, with its area.

use plotters::style::RGBColor;

use super::describe::text::Text;
use crate::model::stop::Stop;
use crate::model::Results;

/// The mark of the stop's impulse in one line of a chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Impulse {
    /// The stop's time T, s.
    pub t: f64,
    /// Whether the impulse reaches above the chart's range (a mark at its top edge).
    pub above: bool,
    /// Whether it reaches below it (a mark at the bottom edge; both for a doublet).
    pub below: bool,
    /// Its area (docs/model.md §6.1), in the chart's unit times s, unmagnified.
    pub area: f64,
    /// The colour of its line.
    pub color: RGBColor,
    /// Its legend text.
    pub label: String,
}

/// The vertical range of a chart of torques with a hold: the motion's.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionRange {
    /// The lowest and the highest value the lines take before the stop, as drawn.
    pub span: (f64, f64),
    /// The stop's time T, s: the points from it on are the stop's and the hold's.
    pub stop_t: f64,
    /// Whether a value from the stop on lies beyond the span, clipped at the chart's edge.
    pub clipped: bool,
    /// The impulses of the lines whose stop's sample lies beyond the span.
    pub impulses: Vec<Impulse>,
}

/// What the legend says of a clipped chart.
pub const CLIPPED: &str = "clipped to the motion's range";

/// One series a torque chart draws, for its range.
pub(crate) struct Torque<'a> {
    /// Its name in the legend.
    pub name: &'a str,
    /// Its colour.
    pub color: RGBColor,
    /// One value a sample.
    pub values: &'a [f64],
    /// The factor it is drawn magnified by.
    pub scale: f64,
    /// The stop of its run, where its stop's sample is an impulse to mark (not for
    /// the rigid torques, which hold none).
    pub stop: Option<Stop>,
}

impl<'a> Torque<'a> {
    /// A torque of `r` as drawn, unmagnified, whose stop's sample is an impulse.
    pub(crate) fn of(r: &Results, name: &'a str, color: RGBColor, values: &'a [f64]) -> Self {
        Torque { name, color, values, scale: 1.0, stop: Stop::of(r) }
    }

    /// A rigid torque (dashed), which holds no impulse.
    pub(crate) fn rigid(name: &'a str, color: RGBColor, values: &'a [f64]) -> Self {
        Torque { name, color, values, scale: 1.0, stop: None }
    }
}

/// The range of a chart of `torques` on the time grid of `r`, `None` without a hold.
/// Each impulse's legend says its line and area where `each_named`, else only
/// "impulse at the stop" (a comparison, whose table and words give the areas).
pub(crate) fn motion_range(r: &Results, torques: &[Torque], each_named: bool) -> Option<MotionRange> {
    let stop = Stop::of(r)?;
    let n = stop.index;
    let stop_t = *r.t.get(n)?;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for s in torques {
        for v in &s.values[..n.min(s.values.len())] {
            let y = v * s.scale;
            if y.is_finite() {
                (lo, hi) = (lo.min(y), hi.max(y));
            }
        }
    }
    if lo > hi {
        return None;
    }
    let beyond = |y: f64| y.is_finite() && !(lo..=hi).contains(&y);
    let clipped = torques.iter().any(|s| s.values.get(n..).is_some_and(|h| h.iter().any(|v| beyond(v * s.scale))));
    let mut impulses = Vec::new();
    for s in torques {
        let Some((stop, area)) = s.stop.and_then(|st| Some((st, st.impulse(s.values)?))) else { continue };
        let width = stop.step.map_or(1, |step| step.width());
        let spike: Vec<f64> = s.values[n..n + width].iter().map(|v| v * s.scale).collect();
        let (above, below) = (spike.iter().any(|y| *y > hi), spike.iter().any(|y| *y < lo));
        if !(above || below) {
            continue;
        }
        let mut label = Text::default();
        if each_named {
            label.s(s.name).s(" at the stop: impulse ").n(area, "N m s");
        } else {
            label.s("impulse at the stop");
        }
        impulses.push(Impulse { t: stop_t, above, below, area, color: s.color, label: label.into_string() });
    }
    Some(MotionRange { span: (lo, hi), stop_t, clipped, impulses })
}

/// The points of a polyline within lo <= y <= hi, as the pieces a clip at the two
/// edges leaves (each crossing interpolated onto the edge); a non-finite point ends a
/// piece, as it breaks the line.
pub(crate) fn clip_y(points: &[(f64, f64)], lo: f64, hi: f64) -> Vec<Vec<(f64, f64)>> {
    let mut pieces: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut piece: Vec<(f64, f64)> = Vec::new();
    let inside = |p: &(f64, f64)| p.0.is_finite() && p.1.is_finite() && (lo..=hi).contains(&p.1);
    let at = |a: (f64, f64), b: (f64, f64), y: f64| (a.0 + (b.0 - a.0) * (y - a.1) / (b.1 - a.1), y);
    let mut close = |piece: &mut Vec<(f64, f64)>| {
        if !piece.is_empty() {
            pieces.push(std::mem::take(piece));
        }
    };
    if points.len() == 1 && inside(&points[0]) {
        return vec![points.to_vec()];
    }
    for w in points.windows(2) {
        let (a, b) = (w[0], w[1]);
        if !(a.0.is_finite() && a.1.is_finite() && b.0.is_finite() && b.1.is_finite()) {
            close(&mut piece);
            continue;
        }
        // The part of the segment within the slab: clamp its ends onto the edges it crosses.
        let enter = if inside(&a) { a } else { at(a, b, if a.1 > hi { hi } else { lo }) };
        let leave = if inside(&b) { b } else { at(a, b, if b.1 > hi { hi } else { lo }) };
        let crosses = inside(&a) || inside(&b) || (a.1 > hi && b.1 < lo) || (a.1 < lo && b.1 > hi);
        if !crosses {
            close(&mut piece);
            continue;
        }
        if piece.last() != Some(&enter) {
            close(&mut piece);
            piece.push(enter);
        }
        piece.push(leave);
        if !inside(&b) {
            close(&mut piece);
        }
    }
    close(&mut piece);
    pieces
}

#[cfg(test)]
mod tests {
    use super::clip_y;

    #[test]
    fn a_clip_keeps_what_lies_within_the_range_and_cuts_at_its_edges() {
        let line = [(0.0, 0.0), (1.0, 1.0), (2.0, 11.0), (3.0, 1.0), (4.0, -9.0), (5.0, 1.0)];
        let pieces = clip_y(&line, -1.0, 2.0);
        assert_eq!(
            pieces,
            vec![
                vec![(0.0, 0.0), (1.0, 1.0), (1.1, 2.0)],
                vec![(2.9, 2.0), (3.0, 1.0), (3.2, -1.0)],
                vec![(4.8, -1.0), (5.0, 1.0)]
            ]
        );
        assert_eq!(clip_y(&[(0.0, 5.0), (1.0, -5.0)], -1.0, 1.0), vec![vec![(0.4, 1.0), (0.6, -1.0)]]);
        assert_eq!(
            clip_y(&[(0.0, 0.0), (1.0, f64::NAN), (2.0, 0.5), (3.0, 0.5)], -1.0, 1.0),
            vec![vec![(2.0, 0.5), (3.0, 0.5)]]
        );
        assert!(clip_y(&[(0.0, 5.0), (1.0, 6.0)], -1.0, 1.0).is_empty());
    }
}
