//! Convergence of the default run in time steps and in modes (docs/model.md §6).

use crate::common::peak;
use flexarm::{simulate, Params};

#[test]
fn tau2_converges_between_2000_and_4000_steps() {
    let coarse = simulate(&Params { steps: 2000, ..Params::default() }).unwrap();
    let fine = simulate(&Params { steps: 4000, ..Params::default() }).unwrap();
    let scale = peak(&coarse.tau2);
    let worst = (0..coarse.t.len()).map(|i| (coarse.tau2[i] - fine.tau2[2 * i]).abs()).fold(0.0, f64::max);
    assert!((fine.t[2 * 1000] - coarse.t[1000]).abs() < 1e-12);
    assert!(worst < 1e-3 * scale, "max change {worst} against peak {scale}");
}

#[test]
fn tau2_converges_between_6_and_10_modes() {
    let few = simulate(&Params { modes: 6, ..Params::default() }).unwrap();
    let many = simulate(&Params { modes: 10, ..Params::default() }).unwrap();
    let scale = peak(&few.tau2);
    let worst = few.tau2.iter().zip(&many.tau2).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-3 * scale, "max change {worst} against peak {scale}");
}

#[test]
fn the_beam_shape_converges_in_modes() {
    let few = simulate(&Params { modes: 6, ..Params::default() }).unwrap();
    let many = simulate(&Params { modes: 10, ..Params::default() }).unwrap();
    let a = few.diagnostics.max_abs_w;
    let b = many.diagnostics.max_abs_w;
    assert!((a - b).abs() < 1e-3 * b, "max |w| {a} vs {b}");
}
