//! The phrases of the descriptions: what a series does (its extremes, its sign
//! changes, its oscillation in the hold), measured on the points a chart draws. The
//! text itself is written by [`Text`]; the names and units it writes are the series'
//! own fields, never read out of a label.

pub use super::text::{sig3, with_unit, Text};

/// The longest description, in words (W3C WAI's long descriptions of complex images
/// are short paragraphs; about 60 words is the aim).
pub const WORD_LIMIT: usize = 80;

/// Below this fraction of a series' largest magnitude a value counts as zero for its
/// sign (the rounding noise of a quantity that is zero, such as fx without contact).
pub const SIGN_NOISE: f64 = 1e-9;

/// An oscillation smaller than this fraction of the series' largest magnitude is
/// not described (it is rounding, not vibration).
pub const OSCILLATION_FLOOR: f64 = 1e-6;

/// Words in a text, as a reader counts them (runs of non-space).
pub fn word_count(text: &str) -> usize {
    text.split_whitespace().count()
}

/// The extremes of a series as drawn: (t, y) of its smallest, largest, largest in
/// magnitude and last finite point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extremes {
    /// The smallest y and its (first) time.
    pub min: (f64, f64),
    /// The largest y and its (first) time.
    pub max: (f64, f64),
    /// The y of largest magnitude and its (first) time.
    pub peak: (f64, f64),
    /// The last point.
    pub last: (f64, f64),
}

/// The extremes of the finite points, `None` without any.
pub fn extremes(points: &[(f64, f64)]) -> Option<Extremes> {
    let mut finite = points.iter().copied().filter(|(t, y)| t.is_finite() && y.is_finite());
    let first = finite.next()?;
    let mut e = Extremes { min: first, max: first, peak: first, last: first };
    for p in finite {
        if p.1 < e.min.1 {
            e.min = p;
        }
        if p.1 > e.max.1 {
            e.max = p;
        }
        if p.1.abs() > e.peak.1.abs() {
            e.peak = p;
        }
        e.last = p;
    }
    Some(e)
}

/// How often a series changes sign, and the time of the first change: values within
/// [`SIGN_NOISE`] of its largest magnitude are skipped.
pub fn sign_changes(points: &[(f64, f64)]) -> (usize, Option<f64>) {
    let peak = points.iter().map(|p| p.1).filter(|y| y.is_finite()).fold(0.0f64, |m, y| m.max(y.abs()));
    let floor = SIGN_NOISE * peak;
    let mut last_sign = 0.0;
    let (mut count, mut first) = (0, None);
    for &(t, y) in points {
        if !y.is_finite() || y.abs() <= floor {
            continue;
        }
        let sign = y.signum();
        if last_sign != 0.0 && sign != last_sign {
            count += 1;
            first.get_or_insert(t);
        }
        last_sign = sign;
    }
    (count, first)
}

/// A steady oscillation of a series: its period (s) and half its peak-to-peak range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oscillation {
    /// The mean spacing of its upward crossings, s.
    pub period: f64,
    /// Half the range of the points, in the series' unit.
    pub amplitude: f64,
}

/// The oscillation of `points` about their mean, if they swing through it at least
/// three times upwards: crossings are counted with hysteresis (up past the mean plus
/// 30 % of the amplitude after being below the mean minus as much), so that a smaller
/// faster mode riding on the slowest one adds none; the period is the mean spacing of
/// those crossings, each interpolated between samples. `scale` is the series' largest
/// magnitude: an oscillation below [`OSCILLATION_FLOOR`] of it is none.
pub fn oscillation(points: &[(f64, f64)], scale: f64) -> Option<Oscillation> {
    let finite: Vec<(f64, f64)> = points.iter().copied().filter(|(t, y)| t.is_finite() && y.is_finite()).collect();
    if finite.len() < 8 {
        return None;
    }
    let mean = finite.iter().map(|p| p.1).sum::<f64>() / finite.len() as f64;
    let (lo, hi) = finite.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p.1), b.max(p.1)));
    let amplitude = 0.5 * (hi - lo);
    if amplitude <= OSCILLATION_FLOOR * scale.abs() {
        return None;
    }
    let (low, high) = (mean - 0.3 * amplitude, mean + 0.3 * amplitude);
    let mut armed = false;
    let mut ups = Vec::new();
    for pair in finite.windows(2) {
        let ((t0, y0), (t1, y1)) = (pair[0], pair[1]);
        if y0 < low {
            armed = true;
        }
        if armed && y0 <= high && y1 > high {
            ups.push(t0 + (t1 - t0) * (high - y0) / (y1 - y0));
            armed = false;
        }
    }
    let (&first, &last) = (ups.first()?, ups.last()?);
    let spacings = ups.len().saturating_sub(1);
    (spacings >= 2).then(|| Oscillation { period: (last - first) / spacings as f64, amplitude })
}

/// The mode whose period 2 pi / omega_k is within 3 % of `period`, as (k, 2 pi / omega_k).
pub fn matching_mode(period: f64, omega: &[f64]) -> Option<(usize, f64)> {
    omega
        .iter()
        .enumerate()
        .filter(|(_, w)| **w > 0.0)
        .map(|(k, w)| (k + 1, std::f64::consts::TAU / w))
        .find(|(_, p)| (p - period).abs() <= 0.03 * p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sine_with_a_faster_ripple_has_the_sines_period_and_a_sine_its_zeros_as_sign_changes() {
        // y = 2 sin(2 pi t / 0.3) + 0.3 sin(2 pi t / 0.04) + 5, sampled every 2 ms for 3 s.
        let tau = std::f64::consts::TAU;
        let points: Vec<(f64, f64)> = (0..1500)
            .map(|i| {
                let t = 0.002 * i as f64;
                (t, 2.0 * libm::sin(tau * t / 0.3) + 0.3 * libm::sin(tau * t / 0.04) + 5.0)
            })
            .collect();
        let o = oscillation(&points, 7.3).unwrap();
        assert!((o.period - 0.3).abs() < 1e-3 && (o.amplitude - 2.3).abs() < 0.05, "{o:?}");
        assert_eq!(matching_mode(o.period, &[tau / 0.3, 100.0]).map(|m| m.0), Some(1));
        assert!(oscillation(&points[..5], 7.3).is_none());
        // A pure sine of 0.3 s crosses zero at 0.15 s, 0.30 s, ... 2.85 s: 19 times (the zero at t = 0
        // and those that land on a sample within the noise floor count once).
        let sine: Vec<(f64, f64)> = points.iter().map(|(t, _)| (*t, 2.0 * libm::sin(tau * t / 0.3))).collect();
        let (count, first) = sign_changes(&sine);
        assert_eq!(count, 19);
        assert!((first.unwrap() - 0.15).abs() <= 0.003, "{first:?}");
    }
}
