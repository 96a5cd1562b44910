//! The numbers and phrases of the descriptions: three significant digits with their
//! unit, and what a series does (its extremes, its sign changes, its oscillation in
//! the hold), measured on the points a chart draws.

/// The longest description, in words (W3C WAI's long descriptions of complex images
/// are short paragraphs; about 60 words is the aim).
pub const WORD_LIMIT: usize = 80;

/// Below this fraction of a series' largest magnitude a value counts as zero for its
/// sign (the rounding noise of a quantity that is zero, such as fx without contact).
pub const SIGN_NOISE: f64 = 1e-9;

/// An oscillation smaller than this fraction of the series' largest magnitude is
/// not described (it is rounding, not vibration).
pub const OSCILLATION_FLOOR: f64 = 1e-6;

/// A text written in place: the sentences of a description (within [`WORD_LIMIT`]:
/// the required ones always, the optional ones in the order given while they fit), or
/// a label or a caption. Each number is written with three significant digits and its
/// unit. The words are written piece by piece rather than with `format!` and joined
/// strings, whose code per sentence would cost the page's wasm several times as much.
#[derive(Debug, Default)]
pub struct Text {
    text: String,
    /// The words of the sentences kept.
    words: usize,
    /// How many sentences are kept.
    sentences: usize,
}

impl Text {
    /// Appends `part`.
    #[inline(never)]
    pub fn s(&mut self, part: &str) -> &mut Self {
        self.text.push_str(part);
        self
    }

    /// Appends `x` with three significant digits and its unit ("0.123 N m", "45.0°",
    /// "1.20 % of l2", or bare without one).
    #[inline(never)]
    pub fn n(&mut self, x: f64, unit: &str) -> &mut Self {
        push_sig3(&mut self.text, x);
        match unit {
            "" => {}
            "°" => self.text.push('°'),
            _ => {
                self.text.push(' ');
                self.text.push_str(unit);
            }
        }
        self
    }

    /// Appends `x` with three significant digits and no unit.
    pub fn g(&mut self, x: f64) -> &mut Self {
        self.n(x, "")
    }

    /// Appends a time, "2.50 s".
    pub fn t(&mut self, secs: f64) -> &mut Self {
        self.n(secs, "s")
    }

    /// Appends an angle in radians as degrees, "45.0°".
    pub fn deg(&mut self, rad: f64) -> &mut Self {
        self.n(rad.to_degrees(), "°")
    }

    /// Appends a whole number as Display writes it.
    #[inline(never)]
    pub fn int(&mut self, n: usize) -> &mut Self {
        use std::fmt::Write;
        let _ = write!(self.text, "{n}");
        self
    }

    /// Appends `x` as Display writes it (the shortest digits that read back as `x`).
    #[inline(never)]
    pub fn shortest(&mut self, x: f64) -> &mut Self {
        use std::fmt::Write;
        let _ = write!(self.text, "{x}");
        self
    }

    /// Appends `x` rounded to a whole number, as `{:.0}` writes it.
    #[inline(never)]
    pub fn whole(&mut self, x: f64) -> &mut Self {
        use std::fmt::Write;
        let _ = write!(self.text, "{x:.0}");
        self
    }

    /// Appends "once", "twice" or "3 times".
    pub fn count(&mut self, n: usize) -> &mut Self {
        match n {
            1 => self.s("once"),
            2 => self.s("twice"),
            _ => self.int(n).s(" times"),
        }
    }

    /// Appends what comes before item `i` of `n` in a sentence's list: nothing, ", "
    /// or " and " ("a", "a and b", "a, b and c").
    #[inline(never)]
    pub fn item(&mut self, i: usize, n: usize) -> &mut Self {
        if i > 0 {
            self.s(if i + 1 == n { " and " } else { ", " });
        }
        self
    }

    /// Starts a sentence (after a space if one is kept already); returns where it
    /// starts, for [`Text::require`] or [`Text::offer`].
    pub fn sentence(&mut self) -> usize {
        let mark = self.text.len();
        if self.sentences > 0 {
            self.text.push(' ');
        }
        mark
    }

    /// Keeps the sentence started at `mark` whatever its length.
    pub fn require(&mut self, mark: usize) {
        self.keep(mark, true);
    }

    /// Keeps the sentence started at `mark` if it has words and fits within
    /// [`WORD_LIMIT`]; drops it otherwise.
    pub fn offer(&mut self, mark: usize) {
        self.keep(mark, false);
    }

    #[inline(never)]
    fn keep(&mut self, mark: usize, required: bool) {
        let n = word_count(&self.text[mark..]);
        if required || (n > 0 && self.words + n <= WORD_LIMIT) {
            self.words += n;
            self.sentences += 1;
        } else {
            self.text.truncate(mark);
        }
    }

    /// The text written.
    pub fn into_string(self) -> String {
        self.text
    }
}

/// `x` with three significant digits, trailing zeros kept as JavaScript's
/// `toPrecision(3)` writes them ("2.50", "0.0123", "1230"), with an exponent below
/// 1e-4 and from 1e6 ("1.23e-5"); "0" for zero.
pub fn sig3(x: f64) -> String {
    let mut out = String::new();
    push_sig3(&mut out, x);
    out
}

/// Appends [`sig3`] of `x`: Rust's `{:.2e}` rounds it ("-1.23e-5"), and its sign,
/// three digits and exponent are laid out as `toPrecision(3)` does.
fn push_sig3(out: &mut String, x: f64) {
    if !x.is_finite() {
        out.push_str("undefined");
        return;
    }
    if x == 0.0 {
        out.push('0');
        return;
    }
    let mut e = Ascii::default();
    let _ = std::fmt::Write::write_fmt(&mut e, format_args!("{x:.2e}"));
    let text = &e.bytes[..e.len];
    // "d.dde-x" after an optional sign: the digits at 0, 2 and 3, the exponent from 5.
    let (negative, body) = match text.split_first() {
        Some((b'-', rest)) => (true, rest),
        _ => (false, text),
    };
    let &[d0, _, d1, d2, _, ref power @ ..] = body else { return };
    let (minus, power) = match power.split_first() {
        Some((b'-', rest)) => (true, rest),
        _ => (false, power),
    };
    let magnitude = power.iter().fold(0i32, |v, d| 10 * v + i32::from(d - b'0'));
    let exp = if minus { -magnitude } else { magnitude };
    let mut b = Ascii::default();
    if !(-4..6).contains(&exp) {
        // As Rust writes it: "1.23e-5", "2.00e7".
        b = e;
    } else {
        if negative {
            b.push(b'-');
        }
        if exp < 0 {
            b.push(b'0');
            b.push(b'.');
            for _ in 0..(-exp - 1) {
                b.push(b'0');
            }
        }
        // The point after digit exp + 1 (none from three digits on), then zeros.
        for (k, d) in [d0, d1, d2].into_iter().enumerate() {
            if exp >= 0 && k == exp as usize + 1 {
                b.push(b'.');
            }
            b.push(d);
        }
        for _ in 2..exp {
            b.push(b'0');
        }
    }
    out.push_str(std::str::from_utf8(&b.bytes[..b.len]).unwrap_or(""));
}

/// A few ASCII bytes on the stack: a number's `{:.2e}` text ("-1.23e-308" is 10) or
/// its three digits laid out ("-0.000123", "-123000").
#[derive(Default)]
struct Ascii {
    bytes: [u8; 16],
    len: usize,
}

impl Ascii {
    fn push(&mut self, byte: u8) {
        if let Some(slot) = self.bytes.get_mut(self.len) {
            *slot = byte;
            self.len += 1;
        }
    }
}

impl std::fmt::Write for Ascii {
    fn write_str(&mut self, s: &str) -> std::fmt::Result {
        s.bytes().for_each(|b| self.push(b));
        Ok(())
    }
}

/// A number with its unit ("0.123 N m", "45.0°", "1.2 % of l2", or bare without one).
pub fn with_unit(x: f64, unit: &str) -> String {
    let mut t = Text::default();
    t.n(x, unit);
    t.into_string()
}

/// The unit of an axis label: what its last parentheses hold ("torque (N m)" gives
/// "N m"), or the whole label for a label that is a unit ("mm", "% of l2").
pub fn unit_of(label: &str) -> &str {
    parenthesised_unit(label).unwrap_or(label)
}

/// What the last parentheses of a label hold, if it ends with them.
pub fn parenthesised_unit(label: &str) -> Option<&str> {
    let inner = label.strip_suffix(')')?;
    let open = inner.rfind(" (")?;
    Some(&inner[open + 2..])
}

/// The label without its unit in parentheses ("torque (N m)" gives "torque").
pub fn without_unit(label: &str) -> &str {
    match parenthesised_unit(label) {
        Some(unit) => label[..label.len() - unit.len() - 3].trim_end(),
        None => label,
    }
}

/// What comes before the first `pattern` in `text`, or all of it.
pub fn before<'a>(text: &'a str, pattern: &str) -> &'a str {
    text.find(pattern).map_or(text, |i| &text[..i])
}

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
    fn three_significant_digits_as_to_precision_writes_them() {
        // JavaScript's (x).toPrecision(3) for these, and exponents only outside 1e-4 to 1e6.
        let cases = [(2.5, "2.50"), (0.0123, "0.0123"), (1234.0, "1230"), (9.996, "10.0"), (-0.000456, "-0.000456")];
        for (x, want) in cases.into_iter().chain([(0.0, "0"), (-0.0, "0"), (1.23456e-5, "1.23e-5"), (2e7, "2.00e7")]) {
            assert_eq!(sig3(x), want, "{x}");
        }
        assert_eq!(sig3(f64::NAN), "undefined");
        assert_eq!((with_unit(45.04, "°"), with_unit(1.0, "N m")), ("45.0°".to_string(), "1.00 N m".to_string()));
        assert_eq!((unit_of("torque (N m)"), unit_of("mm"), without_unit("fn (N)")), ("N m", "mm", "fn"));
    }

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
