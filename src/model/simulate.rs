//! The procedure of MODEL.md section 6 (the paper's steps i-iv, one pass):
//! (i) theta(t) from the profiles; (ii) rigid tau gives tau2_root; (iii) the modes
//! give w, w-dot, w-ddot; (iv) the contact force and the flexible tau.

use nalgebra::DVector;

use crate::model::beam::Beam;
use crate::model::duhamel::Oscillator;
use crate::model::error::FlexError;
use crate::model::finite_diff::{first_derivative, second_derivative};
use crate::model::flexible::{flexible_torque, BeamState, DeflectionIntegrals};
use crate::model::kinematics::Frames;
use crate::model::params::Params;
use crate::model::planning::plan;
use crate::model::results::{Diagnostics, Results, Table};
use crate::model::rigid::{Payload, RigidArm};
use crate::model::series::Series;
use crate::model::surface::{contact_force, Surface};
use crate::model::validate::validate;

/// Above this max|w|/l2 the results leave small-deflection theory (MODEL.md section 8).
pub const SMALL_DEFLECTION_LIMIT: f64 = 0.05;

/// Runs one simulation: validates `params`, plans the motion, and computes torques,
/// contact force and beam shape at every time sample.
///
/// Never panics and never returns a non-finite number: invalid input, an unreachable
/// or singular path, or an overflowing result is a [`FlexError`].
pub fn simulate(params: &Params) -> Result<Results, FlexError> {
    validate(params)?;
    let p = params;
    // (i) the prescribed motion.
    let traj = plan(p)?;
    let samples = traj.t.len();
    let dt = p.duration / p.steps as f64;
    let rigid = RigidArm::new(p);
    let arm = rigid.arm;
    let surface = Surface::new(&p.surface);

    let mut out = Series::with_capacity(samples);
    let mut root_curvature = Vec::with_capacity(samples); // f = -tau2_root / EI
    let mut tip_curvature = Vec::with_capacity(samples); // p_tip = -(I3 / EI) theta2-ddot
    let mut loads = Vec::with_capacity(samples);
    let mut contact_torques = Vec::with_capacity(samples);
    let mut link_frames = Vec::with_capacity(samples);
    let mut u_guess = p.path.u_start;
    for (i, s) in traj.joints.iter().enumerate() {
        let load = payload(p, traj.t[i]);
        let frames = Frames::new(s.theta);
        let tip = arm.tip_at(&frames);
        let alpha = traj.alpha[i].pos;
        let cp = surface.closest_point(tip, alpha, u_guess);
        u_guess = cp.u;
        let force = contact_force(tip, &cp, p.ks, p.contact);
        let wrist = force + load.mass * arm.tip_acceleration_at(&frames, s);
        let tau_c = rigid.contact_torque(&frames, force, wrist);
        // (ii) rigid torques and the beam root moment.
        let tau_rigid = rigid.torque(&frames, s, load, tau_c);
        let root = rigid.root_moment(tau_rigid[1], s.accel[1]);
        root_curvature.push(-root / p.ei2);
        tip_curvature.push(-load.inertia / p.ei2 * s.accel[1]);
        out.push_sample(traj.t[i], s, alpha, tip, &cp, force, wrist, tau_rigid);
        loads.push(load);
        contact_torques.push(tau_c);
        link_frames.push(frames);
    }

    // (iii) the modes: N_k = -(G_k theta2-ddot + H_k f-ddot + Q_k p-ddot) - rho2 l1 A1 V_k.
    let beam = Beam::new(p.l2, p.rho2, p.ei2, p.modes);
    let f_rate = first_derivative(&root_curvature, dt);
    let f_accel = second_derivative(&root_curvature, dt);
    let p_rate = first_derivative(&tip_curvature, dt);
    let p_accel = second_derivative(&tip_curvature, dt);
    let n = p.modes;
    let mi = &beam.integrals;
    let mut zeta = Vec::with_capacity(n);
    let mut zeta_rate = Vec::with_capacity(n);
    let mut zeta_accel = Vec::with_capacity(n);
    // A1 = theta1-ddot c + theta1-dot^2 s, the acceleration of joint 2 across the chord.
    let joint2_accel: Vec<f64> = traj
        .joints
        .iter()
        .zip(&link_frames)
        .map(|(s, f)| s.accel[0] * f.cos_rel() + s.rate[0] * s.rate[0] * f.sin_rel())
        .collect();
    for k in 0..n {
        let load: Vec<f64> = traj
            .joints
            .iter()
            .enumerate()
            .map(|(i, s)| {
                -(mi.g[k] * s.accel[1] + mi.h[k] * f_accel[i] + mi.q[k] * p_accel[i])
                    - p.rho2 * p.l1 * joint2_accel[i] * mi.v[k]
            })
            .collect();
        let omega = beam.omega[k];
        let (z, zd) = Oscillator::new(omega, dt).response(&load);
        zeta_accel.push(load.iter().zip(&z).map(|(nk, zk)| nk - omega * omega * zk).collect::<Vec<_>>());
        zeta.push(z);
        zeta_rate.push(zd);
    }

    // (iv) the flexible torques and the beam shape.
    let output_grid = Grid::new(&beam, linspace(p.l2, p.beam_points));
    // max |w| is searched on a grid with several points per half-wave of the highest
    // mode; the output grid serves when it is at least that fine.
    let dense_points = 8 * (n + 1) + 1;
    let dense = (p.beam_points < dense_points).then(|| Grid::new(&beam, linspace(p.l2, dense_points)));
    let mid = beam.basis(p.l2 / 2.0);
    let mut state =
        BeamState { coord: DVector::zeros(n + 2), rate: DVector::zeros(n + 2), accel: DVector::zeros(n + 2) };
    let mut w_rows = Table::with_capacity(p.beam_points, samples);
    let mut zeta_rows = Table::with_capacity(n, samples);
    let mut dense_row = vec![0.0; dense.as_ref().map_or(0, |g| g.xs.len())];
    let mut peak = Peak { value: 0.0, bracket: (0.0, 0.0), coord: DVector::zeros(n + 2) };
    for (i, s) in traj.joints.iter().enumerate() {
        for k in 0..n {
            state.coord[k] = zeta[k][i];
            state.rate[k] = zeta_rate[k][i];
            state.accel[k] = zeta_accel[k][i];
        }
        state.coord[n] = root_curvature[i];
        state.rate[n] = f_rate[i];
        state.accel[n] = f_accel[i];
        state.coord[n + 1] = tip_curvature[i];
        state.rate[n + 1] = p_rate[i];
        state.accel[n + 1] = p_accel[i];
        let integrals = DeflectionIntegrals::of(&beam, &state);
        let tau = flexible_torque(&rigid, &link_frames[i], s, loads[i], contact_torques[i], &integrals);
        out.tau1.push(tau[0]);
        out.tau2.push(tau[1]);
        out.motor1.push(tau[0] + tau[1]);
        out.motor2.push(tau[1]);
        out.w_mid.push(mid.dot(&state.coord));
        let row = w_rows.push_zeroed_row();
        output_grid.eval_into(&state.coord, row);
        match &dense {
            Some(grid) => {
                dense_row.fill(0.0);
                grid.eval_into(&state.coord, &mut dense_row);
                peak.update(grid, &dense_row, &state.coord);
            }
            None => peak.update(&output_grid, row, &state.coord),
        }
        zeta_rows.push_row(&state.coord.as_slice()[..n]);
    }

    let max_abs_w = peak.refine(&beam);
    let diagnostics = diagnose(p, &out.t, &out.gap, max_abs_w);
    let results = out.finish(output_grid.xs, w_rows, zeta_rows, beam.omega.clone(), diagnostics, p.clone());
    check_finite(&results)?;
    Ok(results)
}

/// The payload at time t: m3(t) and I3(t).
fn payload(p: &Params, t: f64) -> Payload {
    let sigma = t / p.duration;
    Payload { mass: p.tip_mass(sigma), inertia: p.tip_inertia(sigma) }
}

/// `count` evenly spaced points from 0 to `length` inclusive.
fn linspace(length: f64, count: usize) -> Vec<f64> {
    let last = (count - 1).max(1) as f64;
    (0..count).map(|j| length * j as f64 / last).collect()
}

/// Points along the beam with the basis values at each, to evaluate w(x) = phi(x) . c.
struct Grid {
    xs: Vec<f64>,
    /// Column-major: the values of basis function j at every point form column j.
    basis: Vec<f64>,
}

impl Grid {
    fn new(beam: &Beam, xs: Vec<f64>) -> Self {
        let basis = beam.basis_matrix(&xs).as_slice().to_vec();
        Grid { xs, basis }
    }

    /// Adds w at every point of the grid for the beam coordinates `coord` to the
    /// zeroed `w`, column by column (w += c_j phi_j), which the compiler vectorises.
    fn eval_into(&self, coord: &DVector<f64>, w: &mut [f64]) {
        for (column, &c) in self.basis.chunks_exact(self.xs.len()).zip(coord.iter()) {
            for (wi, phi) in w.iter_mut().zip(column) {
                *wi += c * phi;
            }
        }
    }
}

/// The largest grid value of |w| so far, the grid interval around it, and the beam
/// coordinates of that sample, for the refinement.
struct Peak {
    value: f64,
    bracket: (f64, f64),
    coord: DVector<f64>,
}

impl Peak {
    fn update(&mut self, grid: &Grid, w: &[f64], coord: &DVector<f64>) {
        let value = max_abs(w);
        if value > self.value {
            let j = w.iter().position(|v| v.abs() == value).unwrap_or(0);
            let lo = grid.xs[j.saturating_sub(1)];
            let hi = grid.xs[(j + 1).min(grid.xs.len() - 1)];
            (self.value, self.bracket) = (value, (lo, hi));
            self.coord.copy_from(coord);
        }
    }

    /// Golden-section search of |w(x)| inside the bracket of the largest grid value.
    fn refine(&self, beam: &Beam) -> f64 {
        let abs_w = |x: f64| beam.basis(x).dot(&self.coord).abs();
        let ratio = (5.0_f64.sqrt() - 1.0) / 2.0;
        let (mut a, mut b) = self.bracket;
        for _ in 0..60 {
            let x1 = b - ratio * (b - a);
            let x2 = a + ratio * (b - a);
            if abs_w(x1) >= abs_w(x2) {
                b = x2;
            } else {
                a = x1;
            }
        }
        abs_w(0.5 * (a + b)).max(self.value)
    }
}

/// Whole-run diagnostics and warnings (MODEL.md section 8).
fn diagnose(p: &Params, t: &[f64], gap: &[f64], max_abs_w: f64) -> Diagnostics {
    let mut intervals: Vec<[f64; 2]> = Vec::new();
    let mut open = false;
    for (&ti, &g) in t.iter().zip(gap) {
        if g > 0.0 {
            match intervals.last_mut() {
                Some(last) if open => last[1] = ti,
                _ => intervals.push([ti, ti]),
            }
        }
        open = g > 0.0;
    }
    let ratio = max_abs_w / p.l2;
    let mut warnings = Vec::new();
    if ratio > SMALL_DEFLECTION_LIMIT {
        warnings.push(format!(
            "max |w|/l2 = {:.1} % exceeds 5 %: the beam bends beyond small-deflection theory, so the results are only qualitative",
            100.0 * ratio
        ));
    }
    for [a, b] in &intervals {
        warnings.push(format!("contact lost from t = {a:.3} s to t = {b:.3} s"));
    }
    let peak_penetration = gap.iter().fold(0.0f64, |m, g| m.max(-g));
    Diagnostics { max_abs_w, max_abs_w_over_l2: ratio, contact_lost_intervals: intervals, peak_penetration, warnings }
}

/// The largest |v| (0 for none), with four running maxima so that the chain of
/// dependent comparisons is a quarter as long.
fn max_abs(values: &[f64]) -> f64 {
    let mut lanes = [0.0f64; 4];
    let chunks = values.chunks_exact(4);
    let tail = chunks.remainder();
    for chunk in chunks {
        for (m, v) in lanes.iter_mut().zip(chunk) {
            *m = m.max(v.abs());
        }
    }
    tail.iter().chain(&lanes).fold(0.0f64, |m, v| m.max(v.abs()))
}

/// True when every value is finite. x * 0 is 0 for a finite x and NaN otherwise, and
/// NaN survives any sum; four independent sums let the compiler vectorise the scan,
/// which a short-circuiting `all` would not (this runs over every output value).
fn all_finite(values: &[f64]) -> bool {
    let mut acc = [0.0f64; 4];
    let chunks = values.chunks_exact(4);
    let tail = chunks.remainder();
    for chunk in chunks {
        for (a, v) in acc.iter_mut().zip(chunk) {
            *a += v * 0.0;
        }
    }
    tail.iter().chain(&acc).all(|v| v.is_finite())
}

/// Refuses results holding a non-finite number, naming the first one.
fn check_finite(r: &Results) -> Result<(), FlexError> {
    let bad = |what: &str, i: usize| FlexError::NonFinite {
        what: what.to_string(),
        t: r.t.get(i).copied().unwrap_or(0.0),
        param: "params".to_string(),
    };
    let finite = all_finite;
    for (name, column) in r.scalar_columns() {
        if !finite(&column) {
            let i = column.iter().position(|v| !v.is_finite()).unwrap_or(0);
            return Err(bad(name, i));
        }
    }
    for (name, table) in [("w", &r.w), ("zeta", &r.zeta)] {
        if !finite(table.as_slice()) {
            let i = table.rows().position(|row| !finite(row)).unwrap_or(0);
            return Err(bad(name, i));
        }
    }
    if !r.diagnostics.max_abs_w.is_finite() {
        return Err(bad("max_abs_w", 0));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::{all_finite, max_abs};

    #[test]
    fn max_abs_is_the_largest_magnitude_at_any_position() {
        for len in 0..11 {
            for at in 0..len {
                let mut v: Vec<f64> = (0..len).map(|i| 0.1 * i as f64 - 0.3).collect();
                v[at] = -7.0;
                assert_eq!(max_abs(&v), 7.0);
            }
        }
        assert_eq!(max_abs(&[]), 0.0);
    }

    #[test]
    fn all_finite_finds_a_non_finite_value_at_any_position() {
        for len in 0..13 {
            let clean = vec![1.5e300; len];
            assert!(all_finite(&clean));
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                for at in 0..len {
                    let mut v = clean.clone();
                    v[at] = bad;
                    assert!(!all_finite(&v), "len {len}, {bad} at {at}");
                }
            }
        }
    }
}
