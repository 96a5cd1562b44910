//! Statics: constant angles and a constant contact force give tau = J^T F and the
//! quasi-static beam shape w = h f (docs/model.md §5 to §6).

use flexarm::model::params::{Formulation, Params, SurfaceProfile};
use flexarm::simulate;

fn held_still(formulation: Formulation) -> Params {
    let mut p = Params::default();
    p.surface.profile = SurfaceProfile::Stationary;
    p.path.u_start = 0.1;
    p.path.u_end = 0.1;
    p.ks = 40.0;
    p.formulation = formulation;
    p
}

#[test]
fn holding_still_against_the_surface_gives_j_transpose_f_and_the_static_shape() {
    for formulation in [Formulation::Consistent, Formulation::Paper] {
        let p = held_still(formulation);
        let r = simulate(&p).unwrap();
        let (t1, t2) = (r.theta1[0], r.theta2[0]);
        let (fx, fy) = (r.fx[0], r.fy[0]);
        // The spring is compressed by the preload depth: |F| = ks d along the normal.
        assert!((fx.hypot(fy) - p.ks * p.path.preload_depth).abs() < 1e-12);
        // The torque of a force F at the tip, from the geometry: tau_j = (dp/dtheta_j) . F,
        // or, as printed, J_paper^T applied to -F.
        let tau = match formulation {
            Formulation::Consistent => {
                [p.l1 * (-t1.sin() * fx + t1.cos() * fy), p.l2 * (-t2.sin() * fx + t2.cos() * fy)]
            }
            Formulation::Paper => [
                (p.l1 * t1.sin() + p.l2 * t2.sin()) * fx - (p.l1 * t1.cos() + p.l2 * t2.cos()) * fy,
                p.l2 * (t2.sin() * fx - t2.cos() * fy),
            ],
        };
        let f = -tau[1] / p.ei2;
        let h = |x: f64| -p.l2 * x / 3.0 + x * x / 2.0 - x.powi(3) / (6.0 * p.l2);
        for i in 0..r.t.len() {
            assert_eq!((r.theta1[i], r.theta2[i]), (t1, t2), "the arm moved");
            for (got, want) in
                [(r.tau1[i], tau[0]), (r.tau2[i], tau[1]), (r.tau1_rigid[i], tau[0]), (r.tau2_rigid[i], tau[1])]
            {
                assert!((got - want).abs() < 1e-12, "{formulation:?} t = {}: {got} vs {want}", r.t[i]);
            }
            for (x, w) in r.beam_x.iter().zip(&r.w[i]) {
                assert!((w - h(*x) * f).abs() < 1e-13, "{formulation:?}: w({x}) = {w}, want {}", h(*x) * f);
            }
            assert!(r.zeta[i].iter().all(|z| z.abs() < 1e-15), "the modes moved");
        }
        assert!(r.diagnostics.contact_lost_intervals.is_empty());
    }
}
