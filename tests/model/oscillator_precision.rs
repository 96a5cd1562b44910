//! The exact oscillator step (docs/model.md §6, "Duhamel") against an independent
//! evaluation in double-double arithmetic (about 32 digits): sin and cos by their
//! Taylor series after reduction by a 32-digit pi/2, and (1 - cos x)/x^2 and
//! (x - sin x)/x^3 by their own long Taylor series below x = 1/2, so the reference
//! never subtracts nearly equal numbers. Checked for omega dt from 1e-9 to 1e4 and at
//! both sides of the step's switch-over from series to quotient.

use flexarm::model::duhamel::{x_minus_sin_over_x3, Oscillator, SERIES_BELOW};

/// A double-double number hi + lo, |lo| <= ulp(hi) / 2.
#[derive(Clone, Copy, Debug)]
struct Dd(f64, f64);

fn two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    let bb = s - a;
    Dd(s, (a - (s - bb)) + (b - bb))
}

impl Dd {
    fn from(x: f64) -> Dd {
        Dd(x, 0.0)
    }
    fn add(self, o: Dd) -> Dd {
        let s = two_sum(self.0, o.0);
        let t = two_sum(self.1, o.1);
        let u = two_sum(s.0, s.1 + t.0);
        two_sum(u.0, u.1 + t.1)
    }
    fn neg(self) -> Dd {
        Dd(-self.0, -self.1)
    }
    fn sub(self, o: Dd) -> Dd {
        self.add(o.neg())
    }
    fn mul(self, o: Dd) -> Dd {
        let p = self.0 * o.0;
        let e = self.0.mul_add(o.0, -p);
        two_sum(p, e + (self.0 * o.1 + self.1 * o.0))
    }
    fn div(self, o: Dd) -> Dd {
        let q1 = self.0 / o.0;
        let r = self.sub(o.mul(Dd::from(q1)));
        let q2 = r.0 / o.0;
        let r = r.sub(o.mul(Dd::from(q2)));
        let q3 = r.0 / o.0;
        two_sum(q1, q2).add(Dd::from(q3))
    }
    fn scale(self, k: f64) -> Dd {
        self.mul(Dd::from(k))
    }
    fn value(self) -> f64 {
        self.0 + self.1
    }
}

/// pi / 2 to 32 digits, as hi + lo.
const HALF_PI: Dd = Dd(std::f64::consts::FRAC_PI_2, 6.123233995736766e-17);

/// sin and cos of an f64 argument in double-double.
fn sin_cos(x: f64) -> (Dd, Dd) {
    let k = (x / HALF_PI.0).round();
    let r = Dd::from(x).sub(HALF_PI.scale(k));
    // Taylor series on |r| <= pi/4 (plus rounding): 30 terms are far past 1e-32.
    let r2 = r.mul(r);
    let (mut s, mut c) = (Dd::from(0.0), Dd::from(0.0));
    let (mut ts, mut tc) = (r, Dd::from(1.0));
    for n in 0..30 {
        s = s.add(ts);
        c = c.add(tc);
        let a = (2 * n + 2) as f64;
        let b = (2 * n + 3) as f64;
        ts = ts.mul(r2).neg().div(Dd::from(a * b));
        tc = tc.mul(r2).neg().div(Dd::from((2 * n + 1) as f64 * a));
    }
    match (k as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, s.neg()),
        2 => (s.neg(), c.neg()),
        _ => (c.neg(), s),
    }
}

/// sum_k (-1)^k x^(2k) / (2k + first)! for first = 2 ((1 - cos x)/x^2) or 3 ((x - sin x)/x^3).
fn series(x: f64, first: u32) -> Dd {
    let x2 = Dd::from(x).mul(Dd::from(x));
    let mut term = Dd::from(1.0);
    for m in 1..=first {
        term = term.div(Dd::from(m as f64));
    }
    let mut sum = Dd::from(0.0);
    for k in 0..40 {
        sum = sum.add(term);
        let a = (2 * k + first + 1) as f64;
        let b = (2 * k + first + 2) as f64;
        term = term.mul(x2).neg().div(Dd::from(a * b));
    }
    sum
}

/// The step in double-double: zeta1 = cos x z + sin x / omega zd + N0 (1 - cos x)/omega^2
/// + (N1 - N0)/h (x - sin x)/omega^3, and its rate.
fn reference_step(omega: f64, h: f64, z: f64, zd: f64, n0: f64, n1: f64) -> (f64, f64, f64, f64) {
    let x = omega * h; // the step computes x in f64 too: the reference takes the same x
    let hd = Dd::from(h);
    let (s, c) = sin_cos(x);
    let xd = Dd::from(x);
    let (c2, d3) = if x < 0.5 {
        (series(x, 2), series(x, 3))
    } else {
        (Dd::from(1.0).sub(c).div(xd.mul(xd)), xd.sub(s).div(xd.mul(xd).mul(xd)))
    };
    let sinc = s.div(xd);
    let rise = Dd::from(n1).sub(Dd::from(n0));
    let h2 = hd.mul(hd);
    let terms = [c.mul(Dd::from(z)), hd.mul(sinc).scale(zd), h2.mul(c2).scale(n0), h2.mul(d3).mul(rise)];
    let rate_terms = [Dd::from(omega).mul(s).scale(z).neg(), c.scale(zd), hd.mul(sinc).scale(n0), hd.mul(c2).mul(rise)];
    let sum = |t: &[Dd]| t.iter().fold(Dd::from(0.0), |a, b| a.add(*b));
    let size = |t: &[Dd]| t.iter().map(|v| v.value().abs()).sum::<f64>();
    (sum(&terms).value(), size(&terms), sum(&rate_terms).value(), size(&rate_terms))
}

#[test]
fn the_reference_itself_agrees_with_libm_where_nothing_cancels() {
    for x in [0.3, 1.0, 2.5, 10.0, 1234.5, 9999.0] {
        let (s, c) = sin_cos(x);
        assert!((s.value() - libm::sin(x)).abs() < 2e-16, "sin {x}");
        assert!((c.value() - libm::cos(x)).abs() < 2e-16, "cos {x}");
    }
    // The series and the quotient of the reference agree where both are accurate.
    for x in [0.5, 0.7, 1.0] {
        let (s, _) = sin_cos(x);
        let xd = Dd::from(x);
        let quotient = xd.sub(s).div(xd.mul(xd).mul(xd)).value();
        assert!((series(x, 3).value() - quotient).abs() < 1e-28_f64.max(1e-30), "x = {x}");
    }
}

#[test]
fn every_step_is_accurate_to_1e_13_for_omega_dt_from_1e_9_to_1e4() {
    let mut xs: Vec<f64> = (0..=130).map(|i| 10f64.powf(-9.0 + i as f64 * 0.1)).collect();
    // Both sides of the switch-over, and of the reference's own.
    let edge = SERIES_BELOW;
    xs.extend([edge * (1.0 - 1e-15), edge, edge * (1.0 + 1e-15), 0.5 * (1.0 - 1e-15), 0.5]);
    let mut worst = (0.0f64, 0.0);
    for &x in &xs {
        for (omega, z, zd, n0, n1) in [
            (3.0, 0.2, -1.5, 7.0, -2.0),
            (500.0, -1e-3, 0.4, 1e3, 1.1e3),
            (1e-4, 1.0, 1.0, 1.0, 1.0),
            (0.7, 0.0, 0.0, 1.0, 1.5),
        ] {
            let h = x / omega;
            let (z1, zd1) = Oscillator::new(omega, h).step(z, zd, n0, n1);
            let (rz, sz, rzd, szd) = reference_step(omega, h, z, zd, n0, n1);
            let ez = (z1 - rz).abs() / sz;
            let ezd = (zd1 - rzd).abs() / szd;
            if ez.max(ezd) > worst.0 {
                worst = (ez.max(ezd), x);
            }
            assert!(ez < 1e-13 && ezd < 1e-13, "x = {x:e}, omega = {omega}: zeta error {ez:e}, rate error {ezd:e}");
        }
    }
    eprintln!("largest relative error {:.2e} at omega dt = {:.3e}", worst.0, worst.1);
}

#[test]
fn the_series_and_the_quotient_meet_at_the_switch_over() {
    for x in [SERIES_BELOW * (1.0 - 1e-12), SERIES_BELOW * (1.0 - f64::EPSILON), SERIES_BELOW, SERIES_BELOW * 1.5] {
        let got = x_minus_sin_over_x3(x);
        let exact = series(x, 3).value();
        assert!((got - exact).abs() < 4e-16, "x = {x}: {got} vs {exact}");
    }
}

/// The textbook form of the step (flexarm's before this rewrite):
/// zeta(h) = A cos x + B sin x + N1/omega^2, A = zeta0 - N0/omega^2, B = (zeta-dot0 - s/omega^2)/omega.
fn textbook_step(omega: f64, h: f64, z: f64, zd: f64, n0: f64, n1: f64) -> f64 {
    let w2 = omega * omega;
    let slope = (n1 - n0) / h;
    let a = z - n0 / w2;
    let b = (zd - slope / w2) / omega;
    a * libm::cos(omega * h) + b * libm::sin(omega * h) + n1 / w2
}

#[test]
fn the_reference_sees_the_cancellation_of_the_textbook_form() {
    // The check above can fail: from rest under a load, the textbook form loses about
    // 1/x^2 to cancellation (N/omega^2 against N h^2 / 2).
    let (omega, z, zd, n0, n1) = (0.7, 0.0, 0.0, 1.0, 1.5);
    for (x, at_least) in [(1e-6, 1e-9), (1e-8, 1e-5)] {
        let h = x / omega;
        let (rz, sz, _, _) = reference_step(omega, h, z, zd, n0, n1);
        let error = (textbook_step(omega, h, z, zd, n0, n1) - rz).abs() / sz;
        assert!(error > at_least, "x = {x:e}: textbook error only {error:e}");
    }
}
