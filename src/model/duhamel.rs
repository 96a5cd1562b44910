//! The Duhamel integral of one undamped modal oscillator (MODEL.md section 6; the
//! paper's eq. 13 with its sin(t - tau) read as sin omega_k (t - tau) **[fix]**).
//!
//!   zeta'' + omega^2 zeta = N(t),   zeta(t) = (1/omega) int_0^t N(tau) sin omega (t - tau) d tau
//!
//! evaluated with the step-exact recurrence: on each step N is linear between its
//! samples and the oscillator is solved in closed form, so the result is exact for a
//! piecewise-linear load and unconditionally stable for any omega dt.

/// The closed-form one-step map of zeta'' + omega^2 zeta = N for a fixed step `dt`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oscillator {
    omega: f64,
    dt: f64,
    cos: f64,
    sin: f64,
}

impl Oscillator {
    /// The oscillator of angular frequency `omega` (> 0, rad/s) stepped by `dt` (s).
    pub fn new(omega: f64, dt: f64) -> Self {
        let (sin, cos) = libm::sincos(omega * dt);
        Oscillator { omega, dt, cos, sin }
    }

    /// Advances (zeta, zeta-dot) over one step on which the load goes linearly from
    /// `load_start` to `load_end`.
    ///
    /// With s = (N1 - N0)/dt the solution on the step is
    /// zeta(tau) = A cos(omega tau) + B sin(omega tau) + (N0 + s tau)/omega^2,
    /// A = zeta0 - N0/omega^2, B = (zeta-dot0 - s/omega^2)/omega.
    pub fn step(&self, zeta: f64, rate: f64, load_start: f64, load_end: f64) -> (f64, f64) {
        let w2 = self.omega * self.omega;
        let slope = (load_end - load_start) / self.dt;
        let a = zeta - load_start / w2;
        let b = (rate - slope / w2) / self.omega;
        (a * self.cos + b * self.sin + load_end / w2, self.omega * (b * self.cos - a * self.sin) + slope / w2)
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
