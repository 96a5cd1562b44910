//! Radau IIA of order 5 (three stages) with step-size control, for a second-order
//! system x-ddot = a(t, x, x-dot) (docs/model.md §11, "Integration").
//!
//! Radau IIA is L-stable and stiffly accurate, so beam modes far above the step's
//! resolution (omega h >> 1) follow their quasi-static response instead of ringing or
//! blowing up, while the slow motion is integrated to fifth order. The scheme and its
//! step control are those of Hairer and Wanner's RADAU5 (Solving ODEs II, section IV.8):
//!
//! - Stages Y_i = y0 + Z_i at t0 + c_i h, Z = h (A (x) I) F(Y), solved by simplified
//!   Newton iterations with one Jacobian J = df/dy per several steps. For y = (x, v)
//!   the position increments follow from the velocity ones, Zx = h c (x) v0 + h (A (x) I) Zv,
//!   so Newton runs on Zv alone with the matrix I - h A (x) Jv - h^2 A^2 (x) Jx
//!   (Jx = da/dx, Jv = da/dv, by forward differences).
//! - The local error estimate err = (gamma/h - J)^-1 (f(y0) + sum_i d_i Z_i / h),
//!   gamma the real eigenvalue of A^-1, measured in the weighted RMS norm
//!   sqrt(mean((e_k / scale_k)^2)); a step is accepted when err < 1, and the next step
//!   is h / clamp(err^(1/4) / fac, 1/8, 5) with Gustafsson's predictive correction.
//! - Steps end exactly on the caller's sample times (each interval is split into
//!   equal steps), so the piecewise-cubic torques are never integrated across a knot.

use nalgebra::{DMatrix, DVector, LU};

/// Machine epsilon, the unit roundoff of Hairer's code.
const UROUND: f64 = f64::EPSILON;
/// Largest number of Newton iterations per step.
const NEWTON_MAX: usize = 7;
/// Safety factor of the step-size controller.
const SAFE: f64 = 0.9;
/// The step may shrink by at most this factor at once.
const FAC_LEFT: f64 = 5.0;
/// The step may grow by at most 1 / this factor at once.
const FAC_RIGHT: f64 = 0.125;

/// A second-order system x-ddot = a(t, x, x-dot) of dimension `dim`.
pub trait SecondOrder {
    /// Number of coordinates.
    fn dim(&self) -> usize;
    /// Writes a(t, x, v) into `acc`; `Err` with a plain reason if it cannot be evaluated.
    fn acceleration(&mut self, t: f64, x: &[f64], v: &[f64], acc: &mut [f64]) -> Result<(), &'static str>;
    /// Called after each accepted step with the new state.
    fn accepted(&mut self, _t: f64, _x: &[f64], _v: &[f64]) {}
}

/// Why the integration stopped.
#[derive(Debug, Clone, PartialEq)]
pub enum Failure {
    /// The step size fell below `min_step` at time `t`.
    StepTooSmall {
        /// Time reached, s.
        t: f64,
    },
    /// More than `max_steps` steps were needed.
    TooManySteps {
        /// Time reached, s.
        t: f64,
        /// The limit.
        steps: usize,
    },
    /// The system could not be evaluated at time `t`.
    Model {
        /// Time reached, s.
        t: f64,
        /// What the system said.
        reason: &'static str,
    },
}

/// Counters of one integration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Stats {
    /// Accepted steps.
    pub steps: usize,
    /// Rejected steps (error too large or Newton not converging).
    pub rejected: usize,
    /// Evaluations of a(t, x, v), the Jacobian's included.
    pub evaluations: usize,
    /// Jacobians computed.
    pub jacobians: usize,
    /// LU factorisations of the Newton matrix.
    pub factorizations: usize,
}

/// What the integrator is asked for.
#[derive(Debug, Clone, PartialEq)]
pub struct Control {
    /// Error weight of each of the 2 d components (x then v): a step's local error is
    /// accepted when the RMS of error / scale is below 1.
    pub scale: Vec<f64>,
    /// Largest step, s.
    pub max_step: f64,
    /// Smallest step before giving up, s.
    pub min_step: f64,
    /// Most accepted plus rejected steps.
    pub max_steps: usize,
    /// Newton stops when its estimated remaining error is below this fraction of the
    /// error weight (Hairer's FNEWT).
    pub newton_tol: f64,
    /// The Jacobian is kept for the next step while Newton contracts by at least
    /// this factor per iteration (Hairer's THET).
    pub jacobian_reuse: f64,
}

/// The Radau IIA tableau: nodes c, matrix A, A^2, the error weights d and gamma.
struct Tableau {
    c: [f64; 3],
    a: [[f64; 3]; 3],
    a2: [[f64; 3]; 3],
    d: [f64; 3],
    gamma: f64,
}

impl Tableau {
    fn new() -> Self {
        let s6 = libm::sqrt(6.0);
        let a = [
            [(88.0 - 7.0 * s6) / 360.0, (296.0 - 169.0 * s6) / 1800.0, (-2.0 + 3.0 * s6) / 225.0],
            [(296.0 + 169.0 * s6) / 1800.0, (88.0 + 7.0 * s6) / 360.0, (-2.0 - 3.0 * s6) / 225.0],
            [(16.0 - s6) / 36.0, (16.0 + s6) / 36.0, 1.0 / 9.0],
        ];
        let mut a2 = [[0.0; 3]; 3];
        for (i, row) in a2.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = (0..3).map(|k| a[i][k] * a[k][j]).sum();
            }
        }
        Tableau {
            c: [(4.0 - s6) / 10.0, (4.0 + s6) / 10.0, 1.0],
            a,
            a2,
            d: [-(13.0 + 7.0 * s6) / 3.0, (-13.0 + 7.0 * s6) / 3.0, -1.0 / 3.0],
            gamma: 30.0 / (6.0 + libm::cbrt(81.0) - libm::cbrt(9.0)),
        }
    }
}

/// Outcome of one Newton solve.
enum Newton {
    /// Converged after this many iterations.
    Converged(usize),
    /// Retry with the step multiplied by this factor.
    Retry(f64),
}

/// The integrator's state, kept from one sample interval to the next.
pub struct Radau5 {
    d: usize,
    tab: Tableau,
    ctl: Control,
    /// The step the controller proposes next, s.
    h_want: f64,
    first: bool,
    reject: bool,
    need_jacobian: bool,
    jacobian_fresh: bool,
    jx: DMatrix<f64>,
    jv: DMatrix<f64>,
    newton_lu: Option<LU<f64, nalgebra::Dyn, nalgebra::Dyn>>,
    error_lu: Option<LU<f64, nalgebra::Dyn, nalgebra::Dyn>>,
    lu_h: f64,
    faccon: f64,
    theta: f64,
    h_acc: f64,
    err_acc: f64,
    /// The size of the last accepted step and its velocity stage increments, for the
    /// starting values of the next Newton solve.
    last_h: Option<f64>,
    last_zv: Vec<f64>,
    stats: Stats,
    // Scratch.
    a0: Vec<f64>,
    zx: Vec<f64>,
    zv: Vec<f64>,
    fa: Vec<f64>,
    xs: Vec<f64>,
    vs: Vec<f64>,
    rhs: DVector<f64>,
    small: DVector<f64>,
    /// sum_i d_i Z_i / h (x part, then v part).
    sums: Vec<f64>,
    /// The right side r = f + sum_i d_i Z_i / h of the error estimate.
    residual: Vec<f64>,
    /// The error estimate (ex, ev).
    estimate: Vec<f64>,
}

impl Radau5 {
    /// An integrator for a system of dimension `d` (so 2 d scales) starting with step `h0`.
    pub fn new(d: usize, ctl: Control, h0: f64) -> Self {
        Radau5 {
            d,
            tab: Tableau::new(),
            h_want: h0.min(ctl.max_step),
            ctl,
            first: true,
            reject: false,
            need_jacobian: true,
            jacobian_fresh: false,
            jx: DMatrix::zeros(d, d),
            jv: DMatrix::zeros(d, d),
            newton_lu: None,
            error_lu: None,
            lu_h: 0.0,
            faccon: 1.0,
            theta: 1.0,
            h_acc: 0.0,
            err_acc: 0.0,
            last_h: None,
            last_zv: vec![0.0; 3 * d],
            sums: vec![0.0; 2 * d],
            residual: vec![0.0; 2 * d],
            estimate: vec![0.0; 2 * d],
            stats: Stats::default(),
            a0: vec![0.0; d],
            zx: vec![0.0; 3 * d],
            zv: vec![0.0; 3 * d],
            fa: vec![0.0; 3 * d],
            xs: vec![0.0; d],
            vs: vec![0.0; d],
            rhs: DVector::zeros(3 * d),
            small: DVector::zeros(d),
        }
    }

    /// The counters so far.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// Integrates from t0 to t1, updating x and v, in as many steps as the error
    /// control needs; the last step ends exactly at t1.
    pub fn advance<S: SecondOrder>(
        &mut self,
        sys: &mut S,
        t0: f64,
        t1: f64,
        x: &mut [f64],
        v: &mut [f64],
    ) -> Result<(), Failure> {
        let mut t = t0;
        // Each step returns exactly t1 when it ends within rounding of it.
        while t < t1 {
            t = self.step(sys, t, t1, x, v)?;
        }
        Ok(())
    }

    /// The step that splits what is left before `t_end` into equal steps no longer
    /// than the controller's proposal.
    fn fitted_step(&self, remaining: f64) -> f64 {
        let want = self.h_want.min(self.ctl.max_step);
        if want >= remaining * (1.0 - 1e-9) {
            remaining
        } else {
            let pieces = (remaining / want).ceil();
            remaining / pieces
        }
    }

    /// One accepted step from t (with as many rejected tries as needed); returns the new time.
    fn step<S: SecondOrder>(
        &mut self,
        sys: &mut S,
        t: f64,
        t_end: f64,
        x: &mut [f64],
        v: &mut [f64],
    ) -> Result<f64, Failure> {
        let d = self.d;
        self.evaluate(sys, t, x, v, 0)?;
        self.a0.copy_from_slice(&self.fa[..d]);
        loop {
            if self.need_jacobian {
                self.jacobian(sys, t, x, v)?;
            }
            let h = self.fitted_step(t_end - t);
            if h < self.ctl.min_step {
                return Err(Failure::StepTooSmall { t });
            }
            if self.stats.steps + self.stats.rejected >= self.ctl.max_steps {
                return Err(Failure::TooManySteps { t, steps: self.ctl.max_steps });
            }
            // The Newton matrix only steers the iterations, so the factors of a step
            // that differs by rounding (sample intervals do) serve as they are.
            if self.newton_lu.is_none() || (h - self.lu_h).abs() > 1e-9 * h {
                self.factor(h)?;
                if self.newton_lu.is_none() {
                    return Err(Failure::Model { t, reason: "the Newton matrix is singular" });
                }
            }
            self.starting_values(h, v);
            match self.newton(sys, t, h, x, v)? {
                Newton::Retry(factor) => {
                    self.stats.rejected += 1;
                    self.reject = true;
                    self.h_want = h * factor;
                    if !self.jacobian_fresh {
                        self.need_jacobian = true;
                    }
                    continue;
                }
                Newton::Converged(iterations) => {
                    let err = self.error_estimate(sys, t, h, x, v)?;
                    let fac = SAFE.min(SAFE * (1.0 + 2.0 * NEWTON_MAX as f64) / (iterations + 2 * NEWTON_MAX) as f64);
                    let mut quot = (libm::sqrt(libm::sqrt(err)) / fac).clamp(FAC_RIGHT, FAC_LEFT);
                    let mut h_new = h / quot;
                    if err < 1.0 {
                        if self.stats.steps > 0 {
                            // Gustafsson's predictive controller.
                            let gus = (self.h_acc / h) * libm::sqrt(libm::sqrt(err * err / self.err_acc)) / SAFE;
                            quot = quot.max(gus.clamp(FAC_RIGHT, FAC_LEFT));
                            h_new = h / quot;
                        }
                        self.h_acc = h;
                        self.err_acc = err.max(1e-2);
                        self.stats.steps += 1;
                        let t_new = t + h;
                        for k in 0..d {
                            x[k] += self.zx[2 * d + k];
                            v[k] += self.zv[2 * d + k];
                        }
                        self.last_zv.copy_from_slice(&self.zv);
                        self.last_h = Some(h);
                        if self.reject {
                            h_new = h_new.min(h);
                        }
                        self.first = false;
                        self.reject = false;
                        self.jacobian_fresh = false;
                        let keep_jacobian = self.theta <= self.ctl.jacobian_reuse;
                        let ratio = h_new / h;
                        self.h_want = if keep_jacobian && (1.0..=1.2).contains(&ratio) { h } else { h_new };
                        self.need_jacobian = !keep_jacobian;
                        sys.accepted(t_new, x, v);
                        return Ok(if t_end - t_new <= 1e-9 * h { t_end } else { t_new });
                    }
                    self.stats.rejected += 1;
                    self.h_want = if self.first { 0.1 * h } else { h_new };
                    self.reject = true;
                }
            }
        }
    }
}

mod stage;

#[cfg(test)]
mod tests {
    use super::{Control, Radau5, SecondOrder};

    /// x'' = -omega^2 x - 2 zeta omega x' + f sin(t): a damped driven oscillator.
    struct Oscillator {
        omega: f64,
        damping: f64,
    }

    impl SecondOrder for Oscillator {
        fn dim(&self) -> usize {
            1
        }
        fn acceleration(&mut self, t: f64, x: &[f64], v: &[f64], acc: &mut [f64]) -> Result<(), &'static str> {
            acc[0] = -self.omega * self.omega * x[0] - 2.0 * self.damping * self.omega * v[0] + libm::sin(t);
            Ok(())
        }
    }

    fn control(tol: f64) -> Control {
        Control {
            scale: vec![tol, tol],
            max_step: 1.0,
            min_step: 1e-14,
            max_steps: 1_000_000,
            newton_tol: 0.03,
            jacobian_reuse: 0.001,
        }
    }

    /// The forced undamped oscillator x'' + w^2 x = sin t from rest has
    /// x = (sin t - sin(w t) / w) / (w^2 - 1).
    #[test]
    fn follows_a_driven_oscillator_to_its_tolerance() {
        let omega = 3.0;
        let exact = |t: f64| (libm::sin(t) - libm::sin(omega * t) / omega) / (omega * omega - 1.0);
        for tol in [1e-6, 1e-9] {
            let mut sys = Oscillator { omega, damping: 0.0 };
            let mut radau = Radau5::new(1, control(tol), 0.01);
            let (mut x, mut v) = ([0.0], [0.0]);
            let mut worst: f64 = 0.0;
            for i in 0..100 {
                let (t0, t1) = (0.1 * i as f64, 0.1 * (i + 1) as f64);
                radau.advance(&mut sys, t0, t1, &mut x, &mut v).unwrap();
                worst = worst.max((x[0] - exact(t1)).abs());
            }
            assert!(worst < 100.0 * tol, "tol {tol}: error {worst}");
        }
    }

    /// A very stiff damped mode (omega h = 1e4) follows its quasi-static response
    /// sin(t) / omega^2 without ringing.
    #[test]
    fn a_stiff_mode_stays_quasi_static() {
        let omega = 1e5;
        let mut sys = Oscillator { omega, damping: 0.5 };
        let mut radau = Radau5::new(1, control(1e-12), 0.1);
        let (mut x, mut v) = ([0.0], [1.0 / (omega * omega)]);
        for i in 0..50 {
            radau.advance(&mut sys, 0.1 * i as f64, 0.1 * (i + 1) as f64, &mut x, &mut v).unwrap();
        }
        let t: f64 = 5.0;
        assert!((x[0] - libm::sin(t) / (omega * omega)).abs() < 1e-3 / (omega * omega));
        assert!(radau.stats().steps < 2000, "{:?}", radau.stats());
    }
}
