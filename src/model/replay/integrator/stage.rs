//! One step's stages: the simplified Newton solve of the collocation equations, the
//! Jacobian and the factorisations it runs on, and the local error estimate (Hairer
//! and Wanner's RADAU5, Solving ODEs II, section IV.8).

use nalgebra::{DMatrix, LU};

use super::{Failure, Newton, Radau5, SecondOrder, NEWTON_MAX, UROUND};

impl Radau5 {
    /// a at stage `stage` (0, 1, 2) into `fa`, from the state (x, v).
    pub(super) fn evaluate<S: SecondOrder>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &[f64],
        v: &[f64],
        stage: usize,
    ) -> Result<(), Failure> {
        let d = self.d;
        self.stats.evaluations += 1;
        sys.acceleration(t, x, v, &mut self.fa[stage * d..(stage + 1) * d])
            .map_err(|reason| Failure::Model { t, reason })?;
        if self.fa[stage * d..(stage + 1) * d].iter().all(|a| a.is_finite()) {
            Ok(())
        } else {
            Err(Failure::Model { t, reason: "the accelerations are not finite numbers" })
        }
    }

    /// Forward-difference Jacobians Jx = da/dx, Jv = da/dv at (t, x, v), a0 = a(t, x, v).
    pub(super) fn jacobian<S: SecondOrder>(
        &mut self,
        sys: &mut S,
        t: f64,
        x: &[f64],
        v: &[f64],
    ) -> Result<(), Failure> {
        let d = self.d;
        let mut xp = x.to_vec();
        let mut vp = v.to_vec();
        let mut acc = vec![0.0; d];
        for j in 0..2 * d {
            let (target, k) = if j < d { (&mut xp, j) } else { (&mut vp, j - d) };
            let saved = target[k];
            let delta = libm::sqrt(UROUND * saved.abs().max(1e-5));
            target[k] = saved + delta;
            self.stats.evaluations += 1;
            sys.acceleration(t, &xp, &vp, &mut acc).map_err(|reason| Failure::Model { t, reason })?;
            let target = if j < d { &mut xp } else { &mut vp };
            target[k] = saved;
            let column = if j < d { self.jx.column_mut(k) } else { self.jv.column_mut(k) };
            for (jac, (ap, a0)) in column.into_iter().zip(acc.iter().zip(&self.a0)) {
                *jac = (ap - a0) / delta;
            }
        }
        if !(self.jx.iter().chain(self.jv.iter()).all(|v| v.is_finite())) {
            return Err(Failure::Model { t, reason: "the Jacobian is not finite" });
        }
        self.stats.jacobians += 1;
        self.need_jacobian = false;
        self.jacobian_fresh = true;
        self.newton_lu = None;
        Ok(())
    }

    /// LU of the Newton matrix I - h A (x) Jv - h^2 A^2 (x) Jx (3 d x 3 d) and of the
    /// error matrix (gamma/h)^2 I - (gamma/h) Jv - Jx (d x d).
    pub(super) fn factor(&mut self, h: f64) -> Result<(), Failure> {
        let d = self.d;
        let mut e = DMatrix::zeros(3 * d, 3 * d);
        for bi in 0..3 {
            for bj in 0..3 {
                let (ca, ca2) = (h * self.tab.a[bi][bj], h * h * self.tab.a2[bi][bj]);
                for r in 0..d {
                    for s in 0..d {
                        let mut value = -ca * self.jv[(r, s)] - ca2 * self.jx[(r, s)];
                        if bi == bj && r == s {
                            value += 1.0;
                        }
                        e[(bi * d + r, bj * d + s)] = value;
                    }
                }
            }
        }
        let g = self.tab.gamma / h;
        let mut es = -&self.jx - g * &self.jv;
        for k in 0..d {
            es[(k, k)] += g * g;
        }
        self.stats.factorizations += 1;
        let newton = LU::new(e);
        let error = LU::new(es);
        let usable = |lu: &LU<f64, nalgebra::Dyn, nalgebra::Dyn>| lu.is_invertible();
        self.newton_lu = usable(&newton).then_some(newton);
        self.error_lu = usable(&error).then_some(error);
        if self.error_lu.is_none() {
            self.newton_lu = None;
        }
        self.lu_h = h;
        Ok(())
    }

    /// Starting values of the stage velocity increments: the last step's collocation
    /// polynomial extrapolated to the new stages (zero on the first step).
    pub(super) fn starting_values(&mut self, h: f64, v0: &[f64]) {
        let d = self.d;
        let z_old = &self.last_zv;
        match self.last_h {
            Some(h_old) => {
                // u(s), s in units of the old step from its start, interpolates
                // u(0) = 0 and u(c_j) = Z_j; the new stage i lies at s = 1 + c_i h / h_old.
                let nodes = [0.0, self.tab.c[0], self.tab.c[1], self.tab.c[2]];
                for i in 0..3 {
                    let s = 1.0 + self.tab.c[i] * h / h_old;
                    let mut weights = [0.0; 4];
                    for (j, w) in weights.iter_mut().enumerate() {
                        *w = (0..4).filter(|&k| k != j).map(|k| (s - nodes[k]) / (nodes[j] - nodes[k])).product();
                    }
                    for k in 0..d {
                        let u_s: f64 = (1..4).map(|j| weights[j] * z_old[(j - 1) * d + k]).sum();
                        self.zv[i * d + k] = u_s - z_old[2 * d + k];
                    }
                }
            }
            None => self.zv.fill(0.0),
        }
        self.positions_from_velocities(h, v0);
    }

    /// Zx_i = h c_i v0 + h sum_j A_ij Zv_j.
    pub(super) fn positions_from_velocities(&mut self, h: f64, v0: &[f64]) {
        let d = self.d;
        for i in 0..3 {
            for (k, v0k) in v0.iter().enumerate() {
                let mut z = self.tab.c[i] * v0k;
                for j in 0..3 {
                    z += self.tab.a[i][j] * self.zv[j * d + k];
                }
                self.zx[i * d + k] = h * z;
            }
        }
    }

    /// Simplified Newton iterations for the stages (Hairer's convergence control).
    pub(super) fn newton<S: SecondOrder>(
        &mut self,
        sys: &mut S,
        t: f64,
        h: f64,
        x: &[f64],
        v: &[f64],
    ) -> Result<Newton, Failure> {
        let d = self.d;
        let tab_c = self.tab.c;
        self.faccon = libm::pow(self.faccon.max(UROUND), 0.8);
        self.theta = self.ctl.jacobian_reuse;
        let mut dyno_old = 0.0;
        let mut thq_old = 0.0;
        let mut newt = 0;
        loop {
            if newt >= NEWTON_MAX {
                return Ok(Newton::Retry(0.5));
            }
            for (i, ci) in tab_c.iter().enumerate() {
                for k in 0..d {
                    self.xs[k] = x[k] + self.zx[i * d + k];
                    self.vs[k] = v[k] + self.zv[i * d + k];
                }
                let (xs, vs) = (std::mem::take(&mut self.xs), std::mem::take(&mut self.vs));
                let result = self.evaluate(sys, t + ci * h, &xs, &vs, i);
                self.xs = xs;
                self.vs = vs;
                result?;
            }
            // rhs = -(Zv - h (A (x) I) F).
            for i in 0..3 {
                for k in 0..d {
                    let mut hf = 0.0;
                    for j in 0..3 {
                        hf += self.tab.a[i][j] * self.fa[j * d + k];
                    }
                    self.rhs[i * d + k] = h * hf - self.zv[i * d + k];
                }
            }
            let Some(lu) = &self.newton_lu else {
                return Err(Failure::Model { t, reason: "the Newton matrix is singular" });
            };
            if !lu.solve_mut(&mut self.rhs) {
                return Err(Failure::Model { t, reason: "the Newton matrix is singular" });
            }
            newt += 1;
            let dyno = self.increment_norm(h);
            if !dyno.is_finite() {
                return Ok(Newton::Retry(0.5));
            }
            if newt > 1 && newt < NEWTON_MAX {
                let thq = dyno / dyno_old;
                self.theta = if newt == 2 { thq } else { libm::sqrt(thq * thq_old) };
                thq_old = thq;
                if self.theta < 0.99 {
                    self.faccon = self.theta / (1.0 - self.theta);
                    let left = (NEWTON_MAX - 1 - newt) as f64;
                    let dyth = self.faccon * dyno * libm::pow(self.theta, left) / self.ctl.newton_tol;
                    if dyth >= 1.0 {
                        let qnewt = dyth.clamp(1e-4, 20.0);
                        return Ok(Newton::Retry(0.8 * libm::pow(qnewt, -1.0 / (4.0 + left))));
                    }
                } else {
                    return Ok(Newton::Retry(0.5));
                }
            }
            dyno_old = dyno.max(UROUND);
            for (z, dz) in self.zv.iter_mut().zip(self.rhs.iter()) {
                *z += dz;
            }
            self.positions_from_velocities(h, v);
            if self.faccon * dyno <= self.ctl.newton_tol {
                return Ok(Newton::Converged(newt));
            }
        }
    }

    /// Weighted RMS of the Newton increment (Delta Zx, Delta Zv), Delta Zx = h (A (x) I) Delta Zv.
    pub(super) fn increment_norm(&self, h: f64) -> f64 {
        let d = self.d;
        let mut sum = 0.0;
        for i in 0..3 {
            for k in 0..d {
                let mut dzx = 0.0;
                for j in 0..3 {
                    dzx += self.tab.a[i][j] * self.rhs[j * d + k];
                }
                let ex = h * dzx / self.ctl.scale[k];
                let ev = self.rhs[i * d + k] / self.ctl.scale[d + k];
                sum += ex * ex + ev * ev;
            }
        }
        libm::sqrt(sum / (6 * d) as f64)
    }

    /// Hairer's error estimate e = (gamma/h - J)^-1 (f(y0) + sum_i d_i Z_i / h), refined
    /// once by f(y0 + e) on the first step and after a rejection. For J = [[0, I], [Jx, Jv]]
    /// it reduces to ((gamma/h)^2 - (gamma/h) Jv - Jx) ex = rv + (gamma/h - Jv) rx,
    /// ev = (gamma/h) ex - rx.
    pub(super) fn error_estimate<S: SecondOrder>(
        &mut self,
        sys: &mut S,
        t: f64,
        h: f64,
        x: &[f64],
        v: &[f64],
    ) -> Result<f64, Failure> {
        let d = self.d;
        let dd = self.tab.d;
        for (k, vk) in v.iter().enumerate() {
            let (mut sx, mut sv) = (0.0, 0.0);
            for (i, di) in dd.iter().enumerate() {
                sx += di * self.zx[i * d + k];
                sv += di * self.zv[i * d + k];
            }
            self.sums[k] = sx / h;
            self.sums[d + k] = sv / h;
            // f(y0) = (v0, a0).
            self.residual[k] = vk + self.sums[k];
            self.residual[d + k] = self.a0[k] + self.sums[d + k];
        }
        let singular = Failure::Model { t, reason: "the error matrix is singular" };
        self.solve_error(h).ok_or(singular.clone())?;
        let mut err = self.error_norm();
        if err >= 1.0 && (self.first || self.reject) {
            // Refine with f(y0 + e): the stiff components' estimate without their transient.
            for k in 0..d {
                self.xs[k] = x[k] + self.estimate[k];
                self.vs[k] = v[k] + self.estimate[d + k];
            }
            let (xs, vs) = (std::mem::take(&mut self.xs), std::mem::take(&mut self.vs));
            let result = self.evaluate(sys, t, &xs, &vs, 0);
            for (k, vk) in vs.iter().enumerate() {
                self.residual[k] = vk + self.sums[k];
                self.residual[d + k] = self.fa[k] + self.sums[d + k];
            }
            self.xs = xs;
            self.vs = vs;
            result?;
            self.solve_error(h).ok_or(singular)?;
            err = self.error_norm();
        }
        Ok(err.max(1e-10))
    }

    /// Solves (gamma/h - J) e = r for the residual r, into `estimate`.
    pub(super) fn solve_error(&mut self, h: f64) -> Option<()> {
        let d = self.d;
        let g = self.tab.gamma / h;
        let (rx, rv) = self.residual.split_at(d);
        for (k, (rxk, rvk)) in rx.iter().zip(rv).enumerate() {
            let jv_rx: f64 = self.jv.row(k).iter().zip(rx).map(|(j, r)| j * r).sum();
            self.small[k] = rvk + g * rxk - jv_rx;
        }
        let lu = self.error_lu.as_ref()?;
        if !lu.solve_mut(&mut self.small) {
            return None;
        }
        for (k, rxk) in rx.iter().enumerate() {
            self.estimate[k] = self.small[k];
            self.estimate[d + k] = g * self.small[k] - rxk;
        }
        Some(())
    }

    /// Weighted RMS of the error estimate.
    pub(super) fn error_norm(&self) -> f64 {
        let sum: f64 = self.estimate.iter().zip(&self.ctl.scale).map(|(e, s)| (e / s) * (e / s)).sum();
        let err = libm::sqrt(sum / self.estimate.len() as f64);
        if err.is_finite() {
            err
        } else {
            f64::MAX
        }
    }
}
