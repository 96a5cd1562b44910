//! The figures a lesson text quotes: what is read off ([`Measure`]), over which runs
//! ([`Over`]: one run, the ratio of two, or a law fitted over a row of runs) and how it
//! is rounded, so that the text and the test that recomputes it share one source.

use super::measure::{Measure, Round};
use crate::model::{FlexError, Params};

/// A parameter setting as a link writes it: the dotted key and the value in the unit
/// of its control (degrees for angles), or an option's name.
pub type Setting = (&'static str, &'static str);

/// The runs a quoted figure is read off, on top of the text's base params and the
/// quote's own settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Over {
    /// One run: the figure itself.
    Run,
    /// The figure with these settings on top, divided by the figure without them.
    Ratio(&'static [Setting]),
    /// That ratio at each value of a parameter: its least (or, with `largest`, its
    /// largest) value.
    RatioRange {
        /// The settings of the numerator.
        of: &'static [Setting],
        /// The parameter stepped.
        key: &'static str,
        /// Its values, as a link writes them.
        values: &'static [&'static str],
        /// The largest ratio rather than the least.
        largest: bool,
    },
    /// The least-squares slope of log(figure) against log(value) over the values of a
    /// parameter: the exponent of the power law the figure follows.
    Slope {
        /// The parameter stepped.
        key: &'static str,
        /// Its values, as a link writes them.
        values: &'static [&'static str],
    },
}

/// A figure a text quotes: the runs (the text's base params with `with` on top, and
/// `over`), what is read off them, how it is rounded, and the text it must round to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quote {
    /// The settings that differ from the text's base params.
    pub with: &'static [Setting],
    /// What is read off each run.
    pub measure: Measure,
    /// Which runs, and how their figures combine.
    pub over: Over,
    /// How it is rounded.
    pub round: Round,
    /// The text the text shows (the test recomputes it).
    pub quoted: &'static str,
}

/// A quote of `measure` at `with`, rounded by `round`, that reads `quoted`.
pub const fn quote(with: &'static [Setting], measure: Measure, round: Round, quoted: &'static str) -> Quote {
    Quote { with, measure, over: Over::Run, round, quoted }
}

/// A quote of the ratio of `measure` with `of` on top of `with` to it at `with`.
pub const fn ratio(
    with: &'static [Setting],
    of: &'static [Setting],
    measure: Measure,
    round: Round,
    quoted: &'static str,
) -> Quote {
    Quote { with, measure, over: Over::Ratio(of), round, quoted }
}

/// A quote of the fitted log-log slope of `measure` against `key` over `values`.
pub const fn slope(
    with: &'static [Setting],
    measure: Measure,
    (key, values): (&'static str, &'static [&'static str]),
    round: Round,
    quoted: &'static str,
) -> Quote {
    Quote { with, measure, over: Over::Slope { key, values }, round, quoted }
}

/// A quote of the least (or the largest) ratio of `measure` with `of` on top of `with`
/// to it at `with`, over the values of `key`.
pub const fn ratio_range(
    with: &'static [Setting],
    of: &'static [Setting],
    (key, values): (&'static str, &'static [&'static str]),
    largest: bool,
    measure: Measure,
    round: Round,
    quoted: &'static str,
) -> Quote {
    Quote { with, measure, over: Over::RatioRange { of, key, values, largest }, round, quoted }
}

/// `base` with `settings` on top.
fn with(base: &Params, settings: &[Setting]) -> Result<Params, FlexError> {
    let mut p = base.clone();
    super::apply(&mut p, settings)?;
    Ok(p)
}

/// The least-squares slope of y against x.
fn fitted_slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let (mx, my) = points.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + x / n, b + y / n));
    let (sxy, sxx) =
        points.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + (x - mx) * (y - my), b + (x - mx) * (x - mx)));
    sxy / sxx
}

impl Quote {
    /// The quoted text with its unit: "9.82 mm" (a ratio or an exponent has none).
    pub fn shown(&self) -> String {
        match (self.over, self.measure.unit()) {
            (Over::Ratio(_) | Over::RatioRange { .. } | Over::Slope { .. }, _) => self.quoted.to_string(),
            (Over::Run, "") => self.quoted.to_string(),
            (Over::Run, unit) => format!("{} {unit}", self.quoted),
        }
    }

    /// The figure on `base`, reading each run's figure with `figure` (the tests pass
    /// one that remembers the runs it has made).
    pub fn value(
        &self,
        base: &Params,
        figure: &mut dyn FnMut(&Params, Measure) -> Result<f64, FlexError>,
    ) -> Result<f64, FlexError> {
        let p = with(base, self.with)?;
        let mut at = |settings: &[Setting]| -> Result<f64, FlexError> { figure(&with(&p, settings)?, self.measure) };
        match self.over {
            Over::Run => at(&[]),
            Over::Ratio(of) => Ok(at(of)? / at(&[])?),
            Over::RatioRange { of, key, values, largest } => {
                let mut ratios = Vec::with_capacity(values.len());
                for v in values {
                    let step = [(key, *v)];
                    let both: Vec<Setting> = of.iter().copied().chain(step).collect();
                    ratios.push(at(&both)? / at(&step)?);
                }
                let pick: fn(f64, f64) -> f64 = if largest { f64::max } else { f64::min };
                Ok(ratios.into_iter().reduce(pick).unwrap_or(f64::NAN))
            }
            Over::Slope { key, values } => {
                let mut points = Vec::with_capacity(values.len());
                for v in values {
                    let x: f64 = v.parse().map_err(|_| FlexError::Request {
                        param: key.to_string(),
                        message: format!("`{v}` is not a number"),
                    })?;
                    points.push((libm::log(x), libm::log(at(&[(key, *v)])?)));
                }
                Ok(fitted_slope(&points))
            }
        }
    }

    /// Recomputes the figure on `base`: its rounded text.
    pub fn recompute(&self, base: &Params) -> Result<String, FlexError> {
        Ok(self.round.text(self.value(base, &mut |p, m| m.of_params(p))?))
    }
}

/// A text with figures: `{}` where each quote is shown, in order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quoted {
    /// The text, with `{}` where each of `figures` is shown.
    pub text: &'static str,
    /// The figures it quotes, each recomputed by the tests.
    pub figures: &'static [Quote],
}

/// A text that quotes `figures` at its `{}`.
pub const fn quoted(text: &'static str, figures: &'static [Quote]) -> Quoted {
    Quoted { text, figures }
}

/// A text that quotes nothing.
pub const fn plain(text: &'static str) -> Quoted {
    Quoted { text, figures: &[] }
}

impl Quoted {
    /// The text with each figure in its place.
    pub fn shown(&self) -> String {
        fill(self.text, self.figures)
    }
}

/// A text with each `{}` replaced by the next quote's text and unit.
pub fn fill(text: &str, quotes: &[Quote]) -> String {
    let mut out = String::with_capacity(text.len() + 16 * quotes.len());
    let mut pieces = text.split("{}");
    out.push_str(pieces.next().unwrap_or(""));
    for (piece, q) in pieces.zip(quotes.iter().map(Some).chain(std::iter::repeat(None))) {
        out.push_str(&q.map_or_else(|| "{}".to_string(), Quote::shown));
        out.push_str(piece);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fill_puts_each_quote_in_its_place() {
        let q = [
            quote(&[], Measure::PeakFn, Round::Sig(3), "0.238"),
            quote(&[], Measure::ModeChange, Round::Sig(2), "1.5"),
            slope(&[], Measure::ResidualVibration, ("duration", &["1", "2"]), Round::Fixed(2), "-2.99"),
        ];
        assert_eq!(fill("a {} b {} c {}", &q), "a 0.238 N b 1.5 % c -2.99");
        assert_eq!(fill("none", &[]), "none");
    }

    #[test]
    fn the_fitted_slope_of_a_power_law_is_its_exponent() {
        let points: Vec<(f64, f64)> =
            [1.0f64, 1.5, 2.0, 3.0].iter().map(|x| (libm::log(*x), libm::log(7.0 * libm::pow(*x, -2.5)))).collect();
        assert!((fitted_slope(&points) + 2.5).abs() < 1e-12);
    }
}
