//! The hold's torques on a chart (docs/model.md §6.1, §10.4): with a hold, a torque
//! chart takes its vertical range from the motion before the stop, the stop's impulse
//! and the hold's ringing beyond it are clipped at the chart's edge (drawn along it),
//! and the stop's sample is marked as the impulse it is, with its area.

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
    /// One value a sample, as drawn.
    pub values: &'a [f64],
    /// The factor it is drawn magnified by (its impulse's area is given without it).
    pub scale: f64,
    /// The stop of its run, where its stop's sample is an impulse to mark (not for
    /// the rigid torques, which hold none).
    pub stop: Option<Stop>,
}

impl<'a> Torque<'a> {
    /// A torque of `r` as drawn, unmagnified, whose stop's sample is an impulse.
    #[inline(never)]
    pub(crate) fn of(r: &Results, name: &'a str, color: RGBColor, values: &'a [f64]) -> Self {
        Torque { name, color, values, scale: 1.0, stop: Stop::of(r) }
    }

    /// A rigid torque (dashed), which holds no impulse.
    pub(crate) fn rigid(name: &'a str, color: RGBColor, values: &'a [f64]) -> Self {
        Torque { name, color, values, scale: 1.0, stop: None }
    }
}

/// The range of a chart of `torques` on the time grid of `r`, `None` without a hold.
/// Each impulse's legend gives its area where `each_area` ("stop's impulse -0.101 N m
/// s", in its line's colour), else only "stop's impulse" (a comparison, whose words and
/// table give each variant's area).
pub(crate) fn motion_range(r: &Results, torques: &[Torque], each_area: bool) -> Option<MotionRange> {
    let stop = Stop::of(r)?;
    let n = stop.index;
    let stop_t = *r.t.get(n)?;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for s in torques {
        for y in s.values[..n.min(s.values.len())].iter().filter(|y| y.is_finite()) {
            (lo, hi) = (lo.min(*y), hi.max(*y));
        }
    }
    if lo > hi {
        return None;
    }
    let (mut clipped, mut impulses) = (false, Vec::new());
    for s in torques {
        // The samples from the stop on beyond the span; those of the impulse mark it.
        let width = s.stop.and_then(|st| st.step).map_or(0, |step| step.width());
        let (mut above, mut below) = (false, false);
        for (k, y) in s.values.iter().enumerate().skip(n) {
            if y.is_finite() && (*y > hi || *y < lo) {
                clipped = true;
                above |= k < n + width && *y > hi;
                below |= k < n + width && *y < lo;
            }
        }
        let Some(area) = s.stop.and_then(|st| st.impulse(s.values)).filter(|_| above || below) else { continue };
        let area = area / s.scale;
        // The mark has its line's colour; the label stays short enough for 360 px.
        let mut label = Text::default();
        label.s("stop's impulse");
        if each_area {
            label.s(" ").n(area, "N m s");
        }
        impulses.push(Impulse { t: stop_t, above, below, area, color: s.color, label: label.into_string() });
    }
    Some(MotionRange { span: (lo, hi), stop_t, clipped, impulses })
}
