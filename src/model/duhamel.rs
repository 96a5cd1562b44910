//! The Duhamel integral of one undamped modal oscillator (docs/model.md §6; the
//! paper's eq. 13 with its sin(t - tau) read as sin omega_k (t - tau) **\[fix\]**).
//!
//!   zeta'' + omega^2 zeta = N(t),   zeta(t) = (1/omega) int_0^t N(tau) sin omega (t - tau) d tau
//!
//! evaluated with the step-exact recurrence: on each step N is linear between its
//! samples and the oscillator is solved in closed form, so the result is exact for a
//! piecewise-linear load and unconditionally stable for any omega dt.

/// Below this x = omega dt, (x - sin x) / x^3 is summed as its Taylor series: the
/// direct quotient would lose log10(6 / x^2) digits to cancellation.
pub const SERIES_BELOW: f64 = 1.0;

/// sin(x) / x, for x > 0.
fn sinc(x: f64) -> f64 {
    libm::sin(x) / x
}

/// (1 - cos x) / x^2 = 2 sin^2(x/2) / x^2, for x > 0: no subtraction of nearly equal terms.
fn one_minus_cos_over_x2(x: f64) -> f64 {
    let s = libm::sin(0.5 * x) / x;
    2.0 * s * s
}

/// (x - sin x) / x^3, for x > 0: the Taylor series sum_k (-1)^k x^(2k) / (2k + 3)!
/// below [`SERIES_BELOW`] (nine terms reach 1e-17 at x = 1), the quotient above it.
pub fn x_minus_sin_over_x3(x: f64) -> f64 {
    if x < SERIES_BELOW {
        // 1/3!, -1/5!, 1/7!, ... , 1/19!, by Horner in x^2.
        const C: [f64; 9] = [
            1.0 / 6.0,
            -1.0 / 120.0,
            1.0 / 5040.0,
            -1.0 / 362_880.0,
            1.0 / 39_916_800.0,
            -1.0 / 6_227_020_800.0,
            1.0 / 1_307_674_368_000.0,
            -1.0 / 355_687_428_096_000.0,
            1.0 / 121_645_100_408_832_000.0,
        ];
        let x2 = x * x;
        C.iter().rev().fold(0.0, |acc, c| acc * x2 + c)
    } else {
        (x - libm::sin(x)) / (x * x * x)
    }
}

/// The closed-form one-step map of zeta'' + omega^2 zeta = N for a fixed step `dt`.
///
/// With x = omega h, h = dt, and the load N0 -> N1 linear on the step,
///
///   zeta1  = cos x zeta0 + h S(x) zeta-dot0 + h^2 C(x) N0 + h^2 D(x) (N1 - N0),
///   zeta-dot1 = -omega sin x zeta0 + cos x zeta-dot0 + h S(x) N0 + h C(x) (N1 - N0),
///
/// S = sin x / x, C = (1 - cos x) / x^2, D = (x - sin x) / x^3: each coefficient is
/// accurate to rounding for every x from 1e-9 to 1e4 (no 1/omega^2 that a
/// subtraction would have to cancel).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oscillator {
    cos: f64,
    omega_sin: f64,
    h_sinc: f64,
    h2_c: f64,
    h2_d: f64,
    h_c: f64,
}

impl Oscillator {
    /// The oscillator of angular frequency `omega` (> 0, rad/s) stepped by `dt` (s).
    pub fn new(omega: f64, dt: f64) -> Self {
        let x = omega * dt;
        let c = one_minus_cos_over_x2(x);
        Oscillator {
            cos: libm::cos(x),
            omega_sin: omega * libm::sin(x),
            h_sinc: dt * sinc(x),
            h2_c: dt * dt * c,
            h2_d: dt * dt * x_minus_sin_over_x3(x),
            h_c: dt * c,
        }
    }

    /// Advances (zeta, zeta-dot) over one step on which the load goes linearly from
    /// `load_start` to `load_end`.
    pub fn step(&self, zeta: f64, rate: f64, load_start: f64, load_end: f64) -> (f64, f64) {
        let rise = load_end - load_start;
        (
            self.cos * zeta + self.h_sinc * rate + self.h2_c * load_start + self.h2_d * rise,
            -self.omega_sin * zeta + self.cos * rate + self.h_sinc * load_start + self.h_c * rise,
        )
    }

    /// Response (zeta, zeta-dot) at every sample of `load` (spaced dt), from rest.
    pub fn response(&self, load: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let mut zeta = Vec::with_capacity(load.len());
        let mut rate = Vec::with_capacity(load.len());
        let (mut z, mut zd) = (0.0, 0.0);
        for (i, &n) in load.iter().enumerate() {
            if i > 0 {
                (z, zd) = self.step(z, zd, load[i - 1], n);
            }
            zeta.push(z);
            rate.push(zd);
        }
        (zeta, rate)
    }
}
