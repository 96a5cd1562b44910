//! The closest surface point (docs/model.md §3) for many random tips and surfaces.

use flexarm::model::params::SurfaceParams;
use flexarm::model::surface::Surface;
use nalgebra::Vector2;
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn closest_point_is_orthogonal_and_no_sample_is_closer(
        a in -3.0f64..3.0,
        b in -1.0f64..1.0,
        c in -0.2f64..0.2,
        alpha in -6.0f64..6.0,
        tip_x in -2.0f64..2.0,
        tip_y in -2.0f64..2.0,
        guess in -3.0f64..3.0,
    ) {
        let params = SurfaceParams { a, b, c, alpha_start: alpha, ..SurfaceParams::default() };
        let surface = Surface::new(&params);
        let tip = Vector2::new(tip_x, tip_y);
        let cp = surface.closest_point(tip, alpha, guess, true);
        prop_assert!(cp.u.is_finite() && cp.gap.is_finite());
        // Orthogonality: (p - S(u*)) . S_u(u*) = 0, S_u by a central difference.
        let h = 1e-6;
        let tangent = (surface.point(cp.u + h, alpha) - surface.point(cp.u - h, alpha)) / (2.0 * h);
        let residual = (tip - cp.point).dot(&tangent.normalize());
        prop_assert!(residual.abs() < 1e-7, "residual {residual}");
        // The point lies on the surface, and the gap is the signed distance along n_hat.
        prop_assert!((cp.point - surface.point(cp.u, alpha)).norm() < 1e-12);
        let dist = (tip - cp.point).norm();
        prop_assert!((cp.gap.abs() - dist).abs() < 1e-9);
        // No sampled point of the surface is closer.
        let nearest_sample = (-8_000..=8_000)
            .map(|i| (tip - surface.point(i as f64 * 5e-4, alpha)).norm())
            .fold(f64::INFINITY, f64::min);
        prop_assert!(dist <= nearest_sample + 1e-12, "found {dist}, a sample is at {nearest_sample}");
    }
}

#[test]
fn gap_sign_is_negative_inside_and_positive_on_the_arm_side() {
    let params = SurfaceParams::default();
    let surface = Surface::new(&params);
    let alpha = params.alpha_start;
    let on = surface.point(0.1, alpha);
    let n = surface.normal(0.1, alpha);
    // n points to the arm's side (towards the base at the origin) for the defaults.
    assert!(n.dot(&(-on)) > 0.0);
    let inside = surface.closest_point(on - 0.01 * n, alpha, 0.0, true);
    let outside = surface.closest_point(on + 0.01 * n, alpha, 0.0, true);
    assert!((inside.gap + 0.01).abs() < 1e-12 && (inside.u - 0.1).abs() < 1e-9);
    assert!((outside.gap - 0.01).abs() < 1e-12);
}
