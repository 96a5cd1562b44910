//! The moving parabolic surface, its closest point to the tip and the contact spring
//! (docs/model.md §3).
//!
//! In the surface frame (origin C, tangent t(alpha) = (cos alpha, sin alpha), normal
//! n(alpha) = (-sin alpha, cos alpha)) the surface is the parabola
//! phi(u) = a u^2 + b u + c, so S(u, alpha) = C + R(alpha) (u, phi(u)).

use nalgebra::{Matrix2, Vector2};

use crate::model::params::{Contact, SurfaceParams};

/// The parabola of the surface, rigidly rotating about its pivot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Surface {
    a: f64,
    b: f64,
    c: f64,
    pivot: Vector2<f64>,
}

/// The closest surface point to a tip, with the normal and signed gap there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosestPoint {
    /// Surface coordinate u* of the contact point, m.
    pub u: f64,
    /// Contact point r = S(u*, alpha), m.
    pub point: Vector2<f64>,
    /// Unit normal n_hat(u*) on the side n points to.
    pub normal: Vector2<f64>,
    /// Signed gap g = (p - r) . n_hat; negative is penetration, m.
    pub gap: f64,
    /// Whether |p - S(u)|^2 has two local minima here, so the contact point can jump
    /// (see [`Surface::two_local_minima`]).
    pub ambiguous: bool,
}

/// A point moving on a curve with its first two time derivatives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathPoint {
    /// Position, m.
    pub pos: Vector2<f64>,
    /// Velocity, m/s.
    pub vel: Vector2<f64>,
    /// Acceleration, m/s^2.
    pub acc: Vector2<f64>,
}

/// Rotation R(alpha) = [t(alpha) n(alpha)] from the surface frame to the base frame.
fn rotation(alpha: f64) -> Matrix2<f64> {
    let (s, c) = libm::sincos(alpha);
    Matrix2::new(c, -s, s, c)
}

/// Quarter-turn J with R'(alpha) = R(alpha) J.
fn quarter_turn() -> Matrix2<f64> {
    Matrix2::new(0.0, -1.0, 1.0, 0.0)
}

impl Surface {
    /// The surface of the given parameters.
    pub fn new(p: &SurfaceParams) -> Self {
        Surface { a: p.a, b: p.b, c: p.c, pivot: Vector2::new(p.pivot[0], p.pivot[1]) }
    }

    /// Height phi(u) = a u^2 + b u + c above the tangent line, m.
    pub fn height(&self, u: f64) -> f64 {
        (self.a * u + self.b) * u + self.c
    }

    /// Slope phi'(u) = 2 a u + b.
    pub fn slope(&self, u: f64) -> f64 {
        2.0 * self.a * u + self.b
    }

    /// The surface point S(u, alpha), m.
    pub fn point(&self, u: f64, alpha: f64) -> Vector2<f64> {
        self.point_in(u, &rotation(alpha))
    }

    fn point_in(&self, u: f64, rot: &Matrix2<f64>) -> Vector2<f64> {
        self.pivot + rot * Vector2::new(u, self.height(u))
    }

    /// Unit normal n_hat(u) = (n - phi' t) / sqrt(1 + phi'^2), on the side n points to.
    pub fn normal(&self, u: f64, alpha: f64) -> Vector2<f64> {
        self.normal_in(u, &rotation(alpha))
    }

    fn normal_in(&self, u: f64, rot: &Matrix2<f64>) -> Vector2<f64> {
        let slope = self.slope(u);
        rot * Vector2::new(-slope, 1.0) / (1.0 + slope * slope).sqrt()
    }

    /// The offset curve S(u) - d n_hat(u) in the surface frame, with its first and
    /// second derivatives in u:
    ///
    /// L = (u + d phi'/r, phi - d/r), r = sqrt(1 + phi'^2),
    /// L' = k (1, phi'), k = 1 + d phi'' / r^3,
    /// L'' = k' (1, phi') + k (0, phi''), k' = -3 d phi''^2 phi' / r^5.
    fn offset_local(&self, u: f64, depth: f64) -> [Vector2<f64>; 3] {
        let slope = self.slope(u);
        let curv = 2.0 * self.a;
        let r = (1.0 + slope * slope).sqrt();
        let r3 = r * r * r;
        let k = 1.0 + depth * curv / r3;
        let dk = -3.0 * depth * curv * curv * slope / (r3 * r * r);
        [
            Vector2::new(u + depth * slope / r, self.height(u) - depth / r),
            k * Vector2::new(1.0, slope),
            dk * Vector2::new(1.0, slope) + k * Vector2::new(0.0, curv),
        ]
    }

    /// A point at depth d inside the surface, p = S(u, alpha) - d n_hat(u, alpha),
    /// moving with u(t) and alpha(t) (given as [value, rate, accel] each):
    ///
    /// p-dot = alpha' R J L + u' R L',
    /// p-ddot = -alpha'^2 R L + alpha'' R J L + 2 alpha' u' R J L' + R (L'' u'^2 + L' u'').
    pub fn offset_motion(&self, u: [f64; 3], alpha: [f64; 3], depth: f64) -> PathPoint {
        let [l0, l1, l2] = self.offset_local(u[0], depth);
        let r = rotation(alpha[0]);
        let rj = r * quarter_turn();
        PathPoint {
            pos: self.pivot + r * l0,
            vel: alpha[1] * rj * l0 + u[1] * r * l1,
            acc: -alpha[1] * alpha[1] * r * l0
                + alpha[2] * rj * l0
                + 2.0 * alpha[1] * u[1] * rj * l1
                + r * (l2 * u[1] * u[1] + l1 * u[2]),
        }
    }

    /// The tip in the surface frame, q = R(alpha)^T (tip - C).
    fn local(&self, tip: Vector2<f64>, rot: &Matrix2<f64>) -> Vector2<f64> {
        rot.transpose() * (tip - self.pivot)
    }

    /// The point of the surface at angle `alpha` closest to the tip `tip`
    /// (docs/model.md §3, "Contact point", and the tie rule of §10.5).
    ///
    /// Solves the orthogonality condition f(u) = (q - (u, phi(u))) . (1, phi'(u)) = 0,
    /// q the tip in the surface frame, a cubic in u. Newton's method from `u_prev` (the
    /// previous sample's u*) gives a candidate; where the cubic can have three real
    /// roots, every one of them is bracketed between its turning points and checked
    /// (roots within 1e-9 (1 + |u|) of Newton's are Newton's), and the nearest point
    /// wins: the global closest point. Two candidates at the same distance (within
    /// 1e-12 of it): the one nearer `u_prev`; also equally near it (within
    /// 1e-9 (1 + |u_prev|)): the larger u if `larger_on_tie` (path.u_end >= u_start),
    /// else the smaller.
    pub fn closest_point(&self, tip: Vector2<f64>, alpha: f64, u_prev: f64, larger_on_tie: bool) -> ClosestPoint {
        let rot = rotation(alpha);
        let q = self.local(tip, &rot);
        let (a, b) = (self.a, self.b);
        let qy = q.y - self.c;
        // f(u) = c3 u^3 + c2 u^2 + c1 u + c0.
        let cubic = [q.x + b * qy, 2.0 * a * qy - b * b - 1.0, -3.0 * a * b, -2.0 * a * a];
        let distance = |u: f64| (q - Vector2::new(u, self.height(u))).norm();
        let newton_root = newton(&cubic, u_prev);
        let u = match newton_root {
            Some(u) if !may_have_three_roots(&cubic) => u,
            _ => {
                let mut candidates: Vec<f64> = newton_root.into_iter().collect();
                for root in bracketed_roots(&cubic) {
                    if !candidates.iter().any(|c| (c - root).abs() <= 1e-9 * (1.0 + c.abs())) {
                        candidates.push(root);
                    }
                }
                let mut best: Option<(f64, f64)> = None;
                for u in candidates {
                    let d = distance(u);
                    best = match best {
                        None => Some((u, d)),
                        Some((bu, bd)) => {
                            Some(if nearer(u, d, bu, bd, u_prev, larger_on_tie) { (u, d) } else { (bu, bd) })
                        }
                    };
                }
                best.map_or(u_prev, |(u, _)| u)
            }
        };
        let point = self.point_in(u, &rot);
        let normal = self.normal_in(u, &rot);
        ClosestPoint { u, point, normal, gap: (tip - point).dot(&normal), ambiguous: self.two_minima_at(q) }
    }

    /// True where |p - S(u)|^2 has two local minima in u, so the closest point can
    /// jump (docs/model.md §10.4, `contact_point_ambiguous`): with the tip at (P1, P2)
    /// in the surface frame, A = 2 a (P2 - c) + b^2 / 2 - 1 and B = a P1 + b / 2, where
    /// 2 A^3 > 27 B^2 (a != 0), i.e. the orthogonality cubic has three distinct real roots.
    pub fn two_local_minima(&self, tip: Vector2<f64>, alpha: f64) -> bool {
        self.two_minima_at(self.local(tip, &rotation(alpha)))
    }

    /// [`Self::two_local_minima`] for the tip `q` in the surface frame.
    fn two_minima_at(&self, q: Vector2<f64>) -> bool {
        if self.a == 0.0 {
            return false;
        }
        let big_a = 2.0 * self.a * (q.y - self.c) + self.b * self.b / 2.0 - 1.0;
        let big_b = self.a * q.x + self.b / 2.0;
        2.0 * big_a * big_a * big_a > 27.0 * big_b * big_b
    }
}

/// The tie rule of docs/model.md §10.5: is candidate (u, d) better than the best so
/// far (bu, bd)?
fn nearer(u: f64, d: f64, bu: f64, bd: f64, u_prev: f64, larger_on_tie: bool) -> bool {
    if (d - bd).abs() > 1e-12 * d.max(bd) {
        return d < bd;
    }
    let (du, dbu) = ((u - u_prev).abs(), (bu - u_prev).abs());
    if (du - dbu).abs() > 1e-9 * (1.0 + u_prev.abs()) {
        return du < dbu;
    }
    if larger_on_tie {
        u > bu
    } else {
        u < bu
    }
}

/// Evaluates the cubic and its derivative at u.
fn eval(c: &[f64; 4], u: f64) -> (f64, f64) {
    let f = ((c[3] * u + c[2]) * u + c[1]) * u + c[0];
    let df = (3.0 * c[3] * u + 2.0 * c[2]) * u + c[1];
    (f, df)
}

/// Newton's method on the orthogonality cubic; `Some` only for a converged root that
/// is a distance minimum (f' < 0, since the squared distance has derivative -2 f).
fn newton(c: &[f64; 4], mut u: f64) -> Option<f64> {
    if !u.is_finite() {
        return None;
    }
    for _ in 0..30 {
        let (f, df) = eval(c, u);
        if df >= 0.0 {
            return None;
        }
        let step = f / df;
        u -= step;
        if step.abs() <= 1e-13 * (1.0 + u.abs()) {
            return (eval(c, u).1 < 0.0).then_some(u);
        }
    }
    None
}

/// True where f' has two real zeros, so f may have three real roots.
fn may_have_three_roots(c: &[f64; 4]) -> bool {
    c[3] != 0.0 && c[2] * c[2] - 3.0 * c[3] * c[1] > 0.0
}

/// Every real root of the cubic (the leading coefficient is -2 a^2 <= 0 and the
/// linear one is -(1 + b^2) < 0 when a = 0, so there is at least one), each found by
/// bisection inside an interval where f is monotone.
fn bracketed_roots(c: &[f64; 4]) -> Vec<f64> {
    if c[3] == 0.0 {
        // a = 0: the surface is a straight line, f is linear.
        return vec![-c[0] / c[1]];
    }
    // Cauchy's bound: every root lies in [-bound, bound].
    let bound = 1.0 + (c[0].abs().max(c[1].abs()).max(c[2].abs())) / c[3].abs();
    let mut edges = vec![-bound];
    let disc = c[2] * c[2] - 3.0 * c[3] * c[1];
    if disc > 0.0 {
        let r = disc.sqrt();
        let mut turns = [(-c[2] - r) / (3.0 * c[3]), (-c[2] + r) / (3.0 * c[3])];
        if turns[1].total_cmp(&turns[0]).is_lt() {
            turns.swap(0, 1);
        }
        edges.extend(turns.iter().filter(|t| t.abs() < bound));
    }
    edges.push(bound);
    edges.windows(2).filter_map(|w| bisect(c, w[0], w[1])).collect()
}

/// Bisection for a root of the cubic in [lo, hi], where it is monotone.
fn bisect(c: &[f64; 4], mut lo: f64, mut hi: f64) -> Option<f64> {
    let f_lo = eval(c, lo).0;
    let f_hi = eval(c, hi).0;
    if f_lo == 0.0 {
        return Some(lo);
    }
    if f_lo.signum() == f_hi.signum() {
        return None;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        let f_mid = eval(c, mid).0;
        if f_mid.signum() == f_lo.signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// Contact force the tip applies to the surface, F = ks (p - r) (docs/model.md §3);
/// zero in unilateral mode where the gap is open (g > 0).
pub fn contact_force(tip: Vector2<f64>, cp: &ClosestPoint, ks: f64, contact: Contact) -> Vector2<f64> {
    match contact {
        Contact::Unilateral if cp.gap > 0.0 => Vector2::zeros(),
        _ => ks * (tip - cp.point),
    }
}
