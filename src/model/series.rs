//! The per-sample outputs gathered during the pass of [`super::simulate`], and their
//! assembly into [`Results`].

use nalgebra::Vector2;

use crate::model::kinematics::JointState;
use crate::model::params::Params;
use crate::model::results::{Diagnostics, Results, Table};
use crate::model::surface::ClosestPoint;

/// The per-sample series gathered during the pass.
pub(crate) struct Series {
    pub(crate) t: Vec<f64>,
    pub(crate) theta: [Vec<f64>; 2],
    pub(crate) rate: [Vec<f64>; 2],
    pub(crate) accel: [Vec<f64>; 2],
    pub(crate) alpha: Vec<f64>,
    pub(crate) tip: [Vec<f64>; 2],
    pub(crate) contact: [Vec<f64>; 2],
    pub(crate) gap: Vec<f64>,
    pub(crate) force: [Vec<f64>; 2],
    pub(crate) normal: Vec<f64>,
    pub(crate) wrist: [Vec<f64>; 2],
    pub(crate) rigid: [Vec<f64>; 2],
    pub(crate) tau1: Vec<f64>,
    pub(crate) tau2: Vec<f64>,
    pub(crate) motor1: Vec<f64>,
    pub(crate) motor2: Vec<f64>,
    pub(crate) w_mid: Vec<f64>,
}

impl Series {
    pub(crate) fn with_capacity(n: usize) -> Self {
        let v = || Vec::with_capacity(n);
        Series {
            t: v(),
            theta: [v(), v()],
            rate: [v(), v()],
            accel: [v(), v()],
            alpha: v(),
            tip: [v(), v()],
            contact: [v(), v()],
            gap: v(),
            force: [v(), v()],
            normal: v(),
            wrist: [v(), v()],
            rigid: [v(), v()],
            tau1: v(),
            tau2: v(),
            motor1: v(),
            motor2: v(),
            w_mid: v(),
        }
    }

    #[allow(clippy::too_many_arguments)]
    pub(crate) fn push_sample(
        &mut self,
        t: f64,
        s: &JointState,
        alpha: f64,
        tip: Vector2<f64>,
        cp: &ClosestPoint,
        force: Vector2<f64>,
        wrist: Vector2<f64>,
        tau_rigid: Vector2<f64>,
    ) {
        self.t.push(t);
        for j in 0..2 {
            self.theta[j].push(s.theta[j]);
            self.rate[j].push(s.rate[j]);
            self.accel[j].push(s.accel[j]);
            self.tip[j].push(tip[j]);
            self.contact[j].push(cp.point[j]);
            self.force[j].push(force[j]);
            self.wrist[j].push(wrist[j]);
            self.rigid[j].push(tau_rigid[j]);
        }
        self.alpha.push(alpha);
        self.gap.push(cp.gap);
        self.normal.push(-force.dot(&cp.normal));
    }

    pub(crate) fn finish(
        self,
        beam_x: Vec<f64>,
        w: Table,
        zeta: Table,
        omega: Vec<f64>,
        diagnostics: Diagnostics,
        params: Params,
    ) -> Results {
        let [theta1, theta2] = self.theta;
        let [dtheta1, dtheta2] = self.rate;
        let [ddtheta1, ddtheta2] = self.accel;
        let [tip_x, tip_y] = self.tip;
        let [contact_x, contact_y] = self.contact;
        let [fx, fy] = self.force;
        let [wrist_fx, wrist_fy] = self.wrist;
        let [tau1_rigid, tau2_rigid] = self.rigid;
        Results {
            in_contact: self.gap.iter().map(|&g| g <= 0.0).collect(),
            t: self.t,
            theta1,
            theta2,
            dtheta1,
            dtheta2,
            ddtheta1,
            ddtheta2,
            alpha: self.alpha,
            tip_x,
            tip_y,
            contact_x,
            contact_y,
            gap: self.gap,
            fx,
            fy,
            f_normal: self.normal,
            wrist_fx,
            wrist_fy,
            tau1: self.tau1,
            tau2: self.tau2,
            tau1_rigid,
            tau2_rigid,
            motor1: self.motor1,
            motor2: self.motor2,
            w_mid: self.w_mid,
            beam_x,
            w,
            zeta,
            omega,
            diagnostics,
            params,
        }
    }
}
