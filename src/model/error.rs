//! The one error type of the physics core: every way a simulation can refuse its input.

use thiserror::Error;

use crate::model::choice::{cut, QUOTE_LIMIT};

/// Why a simulation was refused. Every variant names the offending parameter
/// (see [`FlexError::param`]) and its message says what is allowed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FlexError {
    /// The input could not be read as params: unknown key, wrong type, bad choice.
    #[error("{param}: {message}")]
    Parse {
        /// Dotted path of the key, e.g. `surface.profile`; `params` for the whole input.
        param: String,
        /// What was wrong, in serde's words.
        message: String,
    },
    /// A value is not finite or lies outside its physical range.
    #[error("{param} = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        /// Dotted path of the parameter.
        param: String,
        /// The value given, as text.
        value: String,
        /// The allowed range, with its unit.
        allowed: String,
    },
    /// A planned tip point lies outside the annulus the arm can reach.
    #[error(
        "the {which} ({x:.3}, {y:.3}) m is out of reach: the arm reaches {min:.3} m to {max:.3} m from the base (change {param}, or what places the point and the reach: l1, l2, the surface and path.preload_depth)"
    )]
    Unreachable {
        /// The parameter that placed the point there.
        param: String,
        /// Which point, e.g. "planned end point".
        which: String,
        /// Point x, m.
        x: f64,
        /// Point y, m.
        y: f64,
        /// Innermost reach |l1 - l2|, m.
        min: f64,
        /// Outermost reach l1 + l2, m.
        max: f64,
    },
    /// The planned path passes (too close to) a straight or folded arm, where the
    /// Jacobian is singular and the joint rates are unbounded.
    #[error(
        "the planned path meets a singular arm pose at t = {t:.3} s (links {pose}, sin(theta2 - theta1) = {sin_rel:.1e}); the joint rates would be unbounded (change {param})"
    )]
    Singular {
        /// The parameter that placed the path there.
        param: String,
        /// Time of the singular pose, s.
        t: f64,
        /// "stretched straight" or "folded back".
        pose: String,
        /// sin(theta2 - theta1) at that time.
        sin_rel: f64,
    },
    /// The run's outputs would exceed the size budget (docs/model.md §2, "Limits").
    #[error("this run would produce {numbers} output numbers ({what}), more than the limit of {limit}: lower {lower}")]
    TooLarge {
        /// The parameter that contributes most.
        param: String,
        /// How many numbers the outputs would hold.
        numbers: usize,
        /// How they are counted.
        what: String,
        /// The budget.
        limit: usize,
        /// The parameters that can be lowered, in words.
        lower: String,
    },
    /// A request around the simulation (a sweep, an option) is malformed.
    #[error("{param}: {message}")]
    Request {
        /// The argument or key at fault, e.g. `--n` or `ks`.
        param: String,
        /// What is wrong and what is allowed.
        message: String,
    },
    /// The computation left the range of finite numbers (guards the no-NaN promise).
    #[error(
        "the result {what} is not a finite number at t = {t:.3} s; the parameters are too extreme for this model (change {param})"
    )]
    NonFinite {
        /// Which output went non-finite.
        what: String,
        /// Time of the first non-finite value, s.
        t: f64,
        /// The parameter most likely responsible.
        param: String,
    },
    /// The forward model of the replay (docs/model.md §11) could not be integrated
    /// on, or was given inputs it cannot replay.
    #[error("the replay cannot go on at t = {t:.3} s: {reason} (change {param})")]
    Replay {
        /// What went wrong, in one plain phrase.
        reason: String,
        /// Time reached, s.
        t: f64,
        /// The parameter most likely responsible.
        param: String,
    },
}

impl FlexError {
    /// The dotted name of the parameter the page should mark, e.g. `path.u_end`.
    pub fn param(&self) -> &str {
        match self {
            FlexError::Parse { param, .. }
            | FlexError::OutOfRange { param, .. }
            | FlexError::Unreachable { param, .. }
            | FlexError::Singular { param, .. }
            | FlexError::TooLarge { param, .. }
            | FlexError::Request { param, .. }
            | FlexError::NonFinite { param, .. }
            | FlexError::Replay { param, .. } => param,
        }
    }

    /// Builds a range error for `param` with value `value`.
    pub fn out_of_range(param: &str, value: impl ToString, allowed: &str) -> Self {
        FlexError::OutOfRange { param: param.to_string(), value: value.to_string(), allowed: allowed.to_string() }
    }

    /// Turns a deserialisation error at `path` into a `Parse` error naming the key.
    ///
    /// For an unknown or duplicate key serde reports the enclosing object, so the key
    /// itself is appended to the path. Quoted input in the message and the key are cut
    /// to [`QUOTE_LIMIT`] characters. (Public for the tests, which check paths found
    /// another way against serde_path_to_error's.)
    pub fn from_path_error(path: &str, message: &str) -> Self {
        let mut param = if matches!(path, "" | "." | "?") { String::new() } else { path.to_string() };
        for prefix in ["unknown field `", "duplicate field `"] {
            if let Some(key) = message.strip_prefix(prefix).and_then(|rest| rest.split('`').next()) {
                if !param.ends_with(key) {
                    if !param.is_empty() {
                        param.push('.');
                    }
                    param.push_str(key);
                }
            }
        }
        if param.is_empty() {
            param = "params".to_string();
        }
        let message = message.split(" at line ").next().unwrap_or(message);
        FlexError::Parse { param: cut(&param), message: cut_quotes(message) }
    }
}

/// The message with every quoted part ("..." or `...`) cut to [`QUOTE_LIMIT`] characters.
pub(crate) fn cut_quotes(message: &str) -> String {
    let mut out = String::with_capacity(message.len().min(4 * QUOTE_LIMIT));
    let mut rest = message;
    while let Some(open) = rest.find(['"', '`']) {
        let quote = rest[open..].chars().next().unwrap_or('"');
        out.push_str(&rest[..=open]);
        let inner = &rest[open + 1..];
        let close = inner.find(quote).unwrap_or(inner.len());
        out.push_str(&cut(&inner[..close]));
        rest = &inner[close..];
        if let Some(after) = rest.strip_prefix(quote) {
            out.push(quote);
            rest = after;
        }
    }
    out.push_str(rest);
    if out.len() > 16 * QUOTE_LIMIT {
        out = cut_long(&out);
    }
    out
}

/// Any text cut to 16 quote lengths (a message never grows with its input).
fn cut_long(text: &str) -> String {
    match text.char_indices().nth(16 * QUOTE_LIMIT) {
        Some((end, _)) => format!("{}...", &text[..end]),
        None => text.to_string(),
    }
}
