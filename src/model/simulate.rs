//! The procedure of docs/model.md §6 (the paper's steps i-iv, one pass) over the
//! motion and the hold after it (§10.1): (i) theta(t) from the profiles; (ii) rigid
//! tau gives tau2_root; (iii) the modes give w, w-dot, w-ddot; (iv) the contact force
//! and the flexible tau. Then the diagnostics of §8 and §10.

use nalgebra::DVector;

use crate::model::beam::Beam;
use crate::model::beam_grid::{dense_grid, linspace, Grid, Peak};
use crate::model::diagnostics::{diagnose, Measured, MIN_HOLD_STEPS};
use crate::model::duhamel::Oscillator;
use crate::model::error::FlexError;
use crate::model::finite_diff::{first_derivative, second_derivative};
use crate::model::flexible::{flexible_torque, BeamState, DeflectionIntegrals};
use crate::model::kinematics::Frames;
use crate::model::params::{Params, Replay};
use crate::model::planning::{plan, Trajectory};
use crate::model::replay::{replay, ReplayInput};
use crate::model::results::{ReplayDiagnostics, Results, Sample, Series, Table};
use crate::model::rigid::{Payload, RigidArm};
use crate::model::surface::{contact_force, Surface};
use crate::model::validate::validate;

pub use crate::model::diagnostics::SMALL_DEFLECTION_LIMIT;

/// What step (ii) leaves for each sample.
struct RigidSample {
    sample: Sample,
    frames: Frames,
    load: Payload,
    contact_torque: nalgebra::Vector2<f64>,
}

/// Runs one simulation: validates `params`, plans the motion and the hold, and
/// computes torques, contact force and beam shape at every time sample.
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

    // (ii) per sample: contact, rigid torques, the beam's end curvatures.
    let (pass, ambiguous) = rigid_pass(p, &traj, &rigid);
    let root_curvature: Vec<f64> = pass // f = -tau2_root / EI
        .iter()
        .map(|r| -rigid.root_moment(r.sample.tau_rigid[1], r.sample.joint.accel[1]) / p.ei2)
        .collect();
    let tip_curvature: Vec<f64> = // p_tip = -(I3 / EI) theta2-ddot
        pass.iter().map(|r| -r.load.inertia / p.ei2 * r.sample.joint.accel[1]).collect();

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
    let joint2_accel: Vec<f64> = pass
        .iter()
        .map(|r| {
            let s = &r.sample.joint;
            s.accel[0] * r.frames.cos_rel() + s.rate[0] * s.rate[0] * r.frames.sin_rel()
        })
        .collect();
    for k in 0..n {
        let load: Vec<f64> = pass
            .iter()
            .enumerate()
            .map(|(i, r)| {
                -(mi.g[k] * r.sample.joint.accel[1] + mi.h[k] * f_accel[i] + mi.q[k] * p_accel[i])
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
    let dense = dense_grid(&beam, p.beam_points);
    let search_grid = dense.as_ref().unwrap_or(&output_grid);
    let mid = beam.basis(p.l2 / 2.0);
    let dim = n + 2;
    let mut state = BeamState { coord: DVector::zeros(dim), rate: DVector::zeros(dim), accel: DVector::zeros(dim) };
    let mut series = Series::with_capacity(samples);
    let mut w_rows = Table::with_capacity(p.beam_points, samples);
    let mut zeta_rows = Table::with_capacity(n, samples);
    let mut dense_row = vec![0.0; dense.as_ref().map_or(0, |g| g.xs.len())];
    let mut search_row = vec![0.0; search_grid.xs.len()];
    let mut peak = Peak::new(dim);
    // The largest chord shortening of docs/model.md §10.7, over every sample.
    let mut foreshortening = 0.0f64;
    // The hold's free vibration, from sample stop + 2 on (docs/model.md §10.2).
    let stop = traj.stop;
    let hold = samples - 1 - stop;
    let mut residual = (hold >= MIN_HOLD_STEPS).then(|| Peak::new(dim));
    let mut modal = DVector::zeros(dim);
    // mode_change: the torques with the highest mode dropped, over the motion before the stop.
    let mut fewer = if n >= 2 { Some([Vec::with_capacity(stop), Vec::with_capacity(stop)]) } else { None };
    for (i, r) in pass.iter().enumerate() {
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
        let drop = (fewer.is_some() && i < stop).then_some(n - 1);
        let (integrals, dropped) = DeflectionIntegrals::with_one_dropped(&beam, &state, drop);
        let joint = &r.sample.joint;
        let tau = flexible_torque(&rigid, &r.frames, joint, r.load, r.contact_torque, &integrals);
        if let (Some(fewer), Some(d)) = (fewer.as_mut(), dropped) {
            let tau_fewer = flexible_torque(&rigid, &r.frames, joint, r.load, r.contact_torque, &d);
            fewer[0].push(tau_fewer[0]);
            fewer[1].push(tau_fewer[1]);
        }
        series.push(&Sample { tau, w_mid: mid.dot(&state.coord), ..r.sample });
        foreshortening = foreshortening.max(beam.foreshortening(state.coord.as_slice()));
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
        if let Some(residual) = residual.as_mut().filter(|_| i >= stop + 2) {
            modal.rows_mut(0, n).copy_from(&state.coord.rows(0, n));
            search_row.fill(0.0);
            search_grid.eval_into(&modal, &mut search_row);
            residual.update(search_grid, &search_row, &modal);
        }
        zeta_rows.push_row(&state.coord.as_slice()[..n]);
    }

    let measured = Measured {
        series: &series,
        ambiguous: &ambiguous,
        max_abs_w: peak.refine(&beam),
        foreshortening,
        residual_vibration: residual.map(|r| r.refine(&beam)),
        fewer_modes: fewer.as_ref().map(|[a, b]| [a.as_slice(), b.as_slice()]),
        stop,
        dt,
    };
    let diagnostics = diagnose(p, &measured);
    let mut results = Results {
        series,
        beam_x: output_grid.xs,
        w: w_rows,
        zeta: zeta_rows,
        omega: beam.omega.clone(),
        replay: None,
        diagnostics,
        params: p.clone(),
    };
    if p.replay != Replay::None {
        attach_replay(&mut results, [root_curvature[0], tip_curvature[0], f_rate[0], p_rate[0]])?;
    }
    check_finite(&results)?;
    Ok(results)
}

/// The replay of docs/model.md §11: the run's motor torques (or the rigid ones) drive
/// the forward model from the state the inverse dynamics starts in; `beam0` holds
/// f(0), p_tip(0), f-dot(0), p_tip-dot(0).
fn attach_replay(results: &mut Results, beam0: [f64; 4]) -> Result<(), FlexError> {
    let s = &results.series;
    let (u1, u2): (Vec<f64>, &[f64]) = match results.params.replay {
        Replay::Rigid => (s.tau1_rigid.iter().zip(&s.tau2_rigid).map(|(a, b)| a + b).collect(), &s.tau2_rigid),
        _ => (s.motor1.clone(), &s.motor2),
    };
    let plan_tip: Vec<[f64; 2]> = s.tip_x.iter().zip(&s.tip_y).map(|(x, y)| [*x, *y]).collect();
    let input = ReplayInput {
        params: &results.params,
        t: &s.t,
        u1: &u1,
        u2,
        theta0: [s.theta1[0], s.theta2[0]],
        rate0: [s.dtheta1[0], s.dtheta2[0]],
        plan_tip: &plan_tip,
        fn_plan: &s.f_normal,
        beam0,
    };
    let out = replay(&input)?;
    results.diagnostics.replay = Some(ReplayDiagnostics {
        replay_tip_error: out.tip_error,
        replay_force_error: out.force_error,
        replay_stopped_at: out.stopped_at,
    });
    results.replay = Some(out.series);
    Ok(())
}

/// Step (ii) at every sample: the closest point (continued from the previous one,
/// docs/model.md §10.5), the contact and wrist forces, the contact torque and the
/// rigid torques; and whether the contact point is ambiguous there (§10.4).
fn rigid_pass(p: &Params, traj: &Trajectory, rigid: &RigidArm) -> (Vec<RigidSample>, Vec<bool>) {
    let arm = rigid.arm;
    let surface = Surface::new(&p.surface);
    let larger_on_tie = p.path.u_end >= p.path.u_start;
    let mut pass = Vec::with_capacity(traj.t.len());
    let mut ambiguous = Vec::with_capacity(traj.t.len());
    let mut u_prev = p.path.u_start;
    for (i, s) in traj.joints.iter().enumerate() {
        let load = payload(p, traj, i);
        let frames = Frames::new(s.theta);
        let tip = arm.tip_at(&frames);
        let alpha = traj.alpha[i].pos;
        let contact = surface.closest_point(tip, alpha, u_prev, larger_on_tie);
        u_prev = contact.u;
        ambiguous.push(contact.ambiguous);
        let force = contact_force(tip, &contact, p.ks, p.contact);
        let wrist = force + load.mass * arm.tip_acceleration_at(&frames, s);
        let contact_torque = rigid.contact_torque(&frames, force, wrist);
        let tau_rigid = rigid.torque(&frames, s, load, contact_torque);
        let sample = Sample {
            t: traj.t[i],
            joint: *s,
            alpha,
            tip,
            contact,
            force,
            wrist,
            tau_rigid,
            tau: tau_rigid,
            w_mid: 0.0,
        };
        pass.push(RigidSample { sample, frames, load, contact_torque });
    }
    (pass, ambiguous)
}

/// The payload at sample i: m3(t) and I3(t), held at their values at T in the hold.
fn payload(p: &Params, traj: &Trajectory, i: usize) -> Payload {
    let sigma = if i > traj.stop { 1.0 } else { traj.t[i] / p.duration };
    Payload { mass: p.tip_mass(sigma), inertia: p.tip_inertia(sigma) }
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
    for (column, values) in r.columns() {
        if !all_finite(&values) {
            let i = values.iter().position(|v| !v.is_finite()).unwrap_or(0);
            return Err(bad(column.name, i));
        }
    }
    for (name, table) in [("w", &r.w), ("zeta", &r.zeta)] {
        if !all_finite(table.as_slice()) {
            let i = table.rows().position(|row| !all_finite(row)).unwrap_or(0);
            return Err(bad(name, i));
        }
    }
    if let Some(replay) = &r.replay {
        for (name, values) in [
            ("replay.theta1", &replay.theta1),
            ("replay.theta2", &replay.theta2),
            ("replay.tip_x", &replay.tip_x),
            ("replay.tip_y", &replay.tip_y),
            ("replay.fn", &replay.f_normal),
        ] {
            if !all_finite(values) {
                let i = values.iter().position(|v| !v.is_finite()).unwrap_or(0);
                return Err(FlexError::Replay {
                    reason: format!("{name} is not a finite number"),
                    t: replay.t.get(i).copied().unwrap_or(0.0),
                    param: "replay".to_string(),
                });
            }
        }
    }
    let d = &r.diagnostics;
    let figures = [
        ("max_abs_w", Some(d.max_abs_w)),
        ("foreshortening", Some(d.foreshortening)),
        ("residual_vibration", d.residual_vibration),
        ("motor_energy", Some(d.motor_energy)),
        ("motor_energy_rigid", Some(d.motor_energy_rigid)),
        ("mode_change", d.mode_change),
    ];
    for (name, value) in figures {
        if value.is_some_and(|v| !v.is_finite()) {
            return Err(bad(name, 0));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::all_finite;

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
