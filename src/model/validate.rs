//! Range checks on every parameter, run before any computation (MODEL.md section 2).
//! The ranges are physical, not numerical, limits: wide enough for any classroom
//! experiment, narrow enough that no result overflows.

use crate::model::error::FlexError;
use crate::model::params::Params;

/// Fewest time intervals (the end-point finite differences need four samples).
pub const MIN_STEPS: usize = 4;
/// Most time intervals.
pub const MAX_STEPS: usize = 200_000;
/// Most assumed modes.
pub const MAX_MODES: usize = 20;
/// Most beam samples in the output.
pub const MAX_BEAM_POINTS: usize = 1001;

/// One real parameter and its closed range [min, max].
struct Real {
    name: &'static str,
    value: f64,
    min: f64,
    max: f64,
    unit: &'static str,
}

impl Real {
    fn check(&self) -> Result<(), FlexError> {
        if self.value.is_finite() && self.value >= self.min && self.value <= self.max {
            return Ok(());
        }
        let unit = if self.unit.is_empty() { String::new() } else { format!(" {}", self.unit) };
        let allowed = format!("{} to {}{}", self.min, self.max, unit);
        Err(FlexError::out_of_range(self.name, self.value, &allowed))
    }
}

fn closed(name: &'static str, value: f64, min: f64, max: f64, unit: &'static str) -> Real {
    Real { name, value, min, max, unit }
}

fn count(name: &str, value: usize, min: usize, max: usize) -> Result<(), FlexError> {
    if (min..=max).contains(&value) {
        Ok(())
    } else {
        Err(FlexError::out_of_range(name, value, &format!("whole numbers {min} to {max}")))
    }
}

/// Checks that every value is finite and inside its documented range.
///
/// Reachability of the planned path is checked by the planner, which knows the points.
pub fn validate(p: &Params) -> Result<(), FlexError> {
    let two_pi = 2.0 * std::f64::consts::PI;
    let s = &p.surface;
    let reals = [
        closed("l1", p.l1, 0.01, 10.0, "m"),
        closed("l2", p.l2, 0.01, 10.0, "m"),
        closed("m1", p.m1, 0.0, 1000.0, "kg"),
        closed("i1", p.i1, 0.0, 1000.0, "kg m^2"),
        closed("hub1_factor", p.hub1_factor, 0.0, 1000.0, ""),
        closed("hub2_factor", p.hub2_factor, 0.0, 1000.0, ""),
        closed("ei2", p.ei2, 0.001, 1.0e6, "N m^2"),
        closed("rho2", p.rho2, 0.001, 1000.0, "kg/m"),
        closed("m3_start", p.m3_start, 0.0, 100.0, "kg"),
        closed("m3_growth", p.m3_growth, -1.0, 100.0, "(relative growth over T)"),
        closed("gyration_radius", p.gyration_radius, 0.0, 1.0, "m"),
        closed("ks", p.ks, 0.0, 1.0e6, "N/m"),
        closed("duration", p.duration, 0.01, 1000.0, "s"),
        closed("gaussian_sigma", p.gaussian_sigma, 0.02, 1.0, "(fraction of T)"),
        closed("surface.a", s.a, -100.0, 100.0, "1/m"),
        closed("surface.b", s.b, -100.0, 100.0, ""),
        closed("surface.c", s.c, -10.0, 10.0, "m"),
        closed("surface.pivot[0]", s.pivot[0], -100.0, 100.0, "m"),
        closed("surface.pivot[1]", s.pivot[1], -100.0, 100.0, "m"),
        closed("surface.alpha_start", s.alpha_start, -two_pi, two_pi, "rad"),
        closed("surface.alpha_end", s.alpha_end, -two_pi, two_pi, "rad"),
        closed("path.u_start", p.path.u_start, -10.0, 10.0, "m"),
        closed("path.u_end", p.path.u_end, -10.0, 10.0, "m"),
        closed("path.preload_depth", p.path.preload_depth, -1.0, 1.0, "m"),
    ];
    for r in &reals {
        r.check()?;
    }
    count("steps", p.steps, MIN_STEPS, MAX_STEPS)?;
    count("modes", p.modes, 1, MAX_MODES)?;
    count("beam_points", p.beam_points, 2, MAX_BEAM_POINTS)?;
    Ok(())
}
