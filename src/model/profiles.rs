//! Motion profiles (docs/model.md §4): the rest-to-rest shape P(sigma) of the joint
//! motion and the surface rotation shape Q(sigma), each with its analytic derivatives.

use std::f64::consts::PI;

use crate::model::params::{JointProfile, SurfaceProfile};

/// A shape value with its first and second derivative with respect to sigma = t/T.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shape {
    /// The value, P(sigma).
    pub value: f64,
    /// dP/dsigma.
    pub rate: f64,
    /// d^2P/dsigma^2.
    pub accel: f64,
}

impl Shape {
    const ZERO: Shape = Shape { value: 0.0, rate: 0.0, accel: 0.0 };
}

/// Cycloidal profile: P = sigma - sin(2 pi sigma) / (2 pi).
fn cycloidal(sigma: f64) -> Shape {
    let (sin, cos) = libm::sincos(2.0 * PI * sigma);
    Shape { value: sigma - sin / (2.0 * PI), rate: 1.0 - cos, accel: 2.0 * PI * sin }
}

/// Quintic minimum-jerk profile: P = 10 sigma^3 - 15 sigma^4 + 6 sigma^5.
fn quintic(sigma: f64) -> Shape {
    let s2 = sigma * sigma;
    Shape {
        value: s2 * sigma * (10.0 + sigma * (-15.0 + 6.0 * sigma)),
        rate: 30.0 * s2 * (1.0 - sigma) * (1.0 - sigma),
        accel: 60.0 * sigma * (1.0 + sigma * (-3.0 + 2.0 * sigma)),
    }
}

/// Septic profile **\[beyond the paper\]** (docs/model.md §4):
///
/// P = 35 sigma^4 - 84 sigma^5 + 70 sigma^6 - 20 sigma^7,
/// P' = 140 sigma^3 (1 - sigma)^3,  P'' = 420 sigma^2 (1 - sigma)^2 (1 - 2 sigma):
///
/// velocity, acceleration and jerk are zero at both ends, so a hold after it needs no
/// impulse (§6.1).
fn septic(sigma: f64) -> Shape {
    let s2 = sigma * sigma;
    let rest = 1.0 - sigma;
    let rest2 = rest * rest;
    Shape {
        value: s2 * s2 * (35.0 + sigma * (-84.0 + sigma * (70.0 - 20.0 * sigma))),
        rate: 140.0 * s2 * sigma * rest2 * rest,
        accel: 420.0 * s2 * rest2 * (1.0 - 2.0 * sigma),
    }
}

/// Gaussian velocity profile **\[choice\]** of width `s` (fraction of T):
///
/// P' = C (exp(-(sigma - 1/2)^2 / (2 s^2)) - E),  E = exp(-1 / (8 s^2)),
///
/// so that P'(0) = P'(1) = 0; integrating, with erf from `libm`,
///
/// P = C (s sqrt(pi/2) [erf((sigma - 1/2) / (s sqrt 2)) + erf(1 / (2 s sqrt 2))] - E sigma),
///
/// and C makes P(1) = 1.
fn gaussian(sigma: f64, s: f64) -> Shape {
    let root2 = std::f64::consts::SQRT_2;
    let edge = libm::exp(-1.0 / (8.0 * s * s));
    let half_erf = libm::erf(1.0 / (2.0 * s * root2));
    let area = |sig: f64| s * (PI / 2.0).sqrt() * (libm::erf((sig - 0.5) / (s * root2)) + half_erf);
    let scale = 1.0 / (area(1.0) - edge);
    let centred = sigma - 0.5;
    let bell = libm::exp(-centred * centred / (2.0 * s * s));
    Shape {
        value: scale * (area(sigma) - edge * sigma),
        rate: scale * (bell - edge),
        accel: -scale * centred / (s * s) * bell,
    }
}

/// The joint motion shape P(sigma) of docs/model.md §4.
pub fn joint_shape(profile: JointProfile, sigma: f64, gaussian_sigma: f64) -> Shape {
    match profile {
        JointProfile::Sine => cycloidal(sigma),
        JointProfile::Polynomial => quintic(sigma),
        JointProfile::Gaussian => gaussian(sigma, gaussian_sigma),
        JointProfile::Septic => septic(sigma),
    }
}

/// The surface rotation shape Q(sigma) of docs/model.md §4:
/// stationary 0, sine sin(pi sigma / 2) **\[choice\]**, polynomial and Gaussian as the
/// joint shapes, parabolic sigma^2.
pub fn surface_shape(profile: SurfaceProfile, sigma: f64, gaussian_sigma: f64) -> Shape {
    match profile {
        SurfaceProfile::Stationary => Shape::ZERO,
        SurfaceProfile::Sine => {
            let w = PI / 2.0;
            let (sin, cos) = libm::sincos(w * sigma);
            Shape { value: sin, rate: w * cos, accel: -w * w * sin }
        }
        SurfaceProfile::Polynomial => quintic(sigma),
        SurfaceProfile::Gaussian => gaussian(sigma, gaussian_sigma),
        SurfaceProfile::Parabolic => Shape { value: sigma * sigma, rate: 2.0 * sigma, accel: 2.0 },
    }
}

/// A scalar motion q(t) = start + (end - start) shape(t/T), with its time derivatives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion {
    /// q(t).
    pub pos: f64,
    /// dq/dt.
    pub vel: f64,
    /// d^2q/dt^2.
    pub acc: f64,
}

impl Motion {
    /// Scales a shape onto the interval [start, end] travelled in `duration` seconds.
    pub fn from_shape(shape: Shape, start: f64, end: f64, duration: f64) -> Self {
        let span = end - start;
        Motion {
            pos: start + span * shape.value,
            vel: span * shape.rate / duration,
            acc: span * shape.accel / (duration * duration),
        }
    }
}
