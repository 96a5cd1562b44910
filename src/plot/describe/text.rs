//! The text of the descriptions, labels, captions and readouts, written in place:
//! each number with three significant digits and its unit, lists as a sentence lists
//! them, and sentences kept within the word limit.

use super::words::{word_count, WORD_LIMIT};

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

    /// Appends a figure as the page shows it: `x` (in `unit`: "m", "N m", "N", "J" or
    /// "s") with three significant digits, lengths in mm, and any value under a
    /// hundredth of its unit in the unit a thousand times smaller ("4.38 µm", not
    /// "0.00 mm"; "3.51 mN m").
    #[inline(never)]
    pub fn shown(&mut self, x: f64, unit: &str) -> &mut Self {
        let (x, unit, smaller) = match unit {
            "m" => (1e3 * x, "mm", "µm"),
            "N m" => (x, "N m", "mN m"),
            "N" => (x, "N", "mN"),
            "J" => (x, "J", "mJ"),
            "s" => (x, "s", "ms"),
            other => return self.n(x, other),
        };
        if x != 0.0 && x.abs() < 0.01 {
            self.n(1e3 * x, smaller)
        } else {
            self.n(x, unit)
        }
    }

    /// Appends a fraction as a percentage with three significant digits ("2.35 %").
    pub fn percent(&mut self, fraction: f64) -> &mut Self {
        self.n(100.0 * fraction, "%")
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
    }

    #[test]
    fn sentences_are_kept_within_the_word_limit_and_lists_read_as_sentences() {
        let mut p = Text::default();
        let m = p.sentence();
        p.s("One two three.");
        p.require(m);
        let m = p.sentence();
        p.s(&"word ".repeat(WORD_LIMIT - 3)).s("end.");
        p.offer(m);
        let m = p.sentence();
        p.s("   ");
        p.offer(m);
        let m = p.sentence();
        for (i, x) in [1.0, 2.0, 3.0].into_iter().enumerate() {
            p.item(i, 3).n(x, "s");
        }
        p.s(" and ").count(1).s(", ").count(2).s(", ").count(7).s(".");
        p.offer(m);
        // The long sentence would pass the limit and the blank one has no words: both dropped.
        assert_eq!(p.into_string(), "One two three. 1.00 s, 2.00 s and 3.00 s and once, twice, 7 times.");
        let mut q = Text::default();
        let m = q.sentence();
        q.s(&"word ".repeat(WORD_LIMIT + 5));
        q.require(m);
        assert_eq!(word_count(&q.into_string()), WORD_LIMIT + 5, "a required sentence is kept whatever its length");
    }

    proptest::proptest! {
        #[test]
        fn three_significant_digits_read_back_as_the_number_rounded(m in 1.0f64..10.0, e in -12i32..12, neg: bool) {
            let x = if neg { -m } else { m } * libm::pow(10.0, f64::from(e));
            let text = sig3(x);
            let back: f64 = text.parse().unwrap();
            // Three digits, trailing zeros kept: rounding x to them moves it by at most half a unit of the third.
            let unit = libm::pow(10.0, libm::floor(libm::log10(x.abs())) - 2.0);
            proptest::prop_assert!((back - x).abs() <= 0.5 * unit * (1.0 + 1e-9), "{} as {}", x, text);
            let digits = text.split('e').next().unwrap().chars().filter(char::is_ascii_digit).collect::<String>();
            let significant = digits.trim_start_matches('0').len();
            proptest::prop_assert!(significant == 3 || (significant > 3 && text.ends_with('0') && !text.contains('.')), "{}", text);
        }
    }
}
