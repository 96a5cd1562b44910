//! Build step: the Gauss-Legendre rules of `src/model/quadrature.rs`, computed here by
//! gauss-quad, so that a build holds only the rules the beam and the replay use and
//! not gauss-quad's tables of every rule up to 100 points (44 KB of the page's wasm).
//!
//! The rule for products of j basis functions has 4 j + 24 points, j = 0 to
//! `MAX_FUNCTIONS`. It is written compactly: its nodes come in pairs x, -x (to a few
//! ulps) and its weights in equal pairs, so the lower half is kept whole and each
//! upper node as the ulps by which it differs from its negated partner. The steps
//! below check both assumptions; `quadrature.rs`'s tests check that the rules read
//! back equal gauss-quad's bit for bit.

use std::fmt::Write;
use std::num::NonZeroUsize;

use gauss_quad::legendre::GaussLegendre;

/// The most basis functions a rule serves: 20 modes (spec::MAX_MODES) plus h and q in
/// the replay; `quadrature.rs` asserts at compile time that this covers MAX_MODES + 2.
const MAX_FUNCTIONS: usize = 22;

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    let (mut nodes, mut weights, mut ulps, mut starts) = (Vec::new(), Vec::new(), Vec::new(), vec![0]);
    for functions in 0..=MAX_FUNCTIONS {
        let points = 4 * functions + 24;
        let rule = GaussLegendre::new(NonZeroUsize::new(points).expect("24 points or more"));
        let pairs = rule.as_node_weight_pairs();
        for k in 0..points / 2 {
            let ((low, weight), (high, high_weight)) = (pairs[k], pairs[points - 1 - k]);
            assert!(low < 0.0 && high > 0.0, "{points} points: nodes {low}, {high} are not a pair about 0");
            assert_eq!(weight.to_bits(), high_weight.to_bits(), "{points} points: unequal weights of a pair");
            let apart = high.to_bits() as i64 - (-low).to_bits() as i64;
            ulps.push(i8::try_from(apart).expect("a node pair is within 127 ulps of symmetric"));
            nodes.push(low.to_bits());
            weights.push(weight.to_bits());
        }
        starts.push(nodes.len());
    }
    let mut out = String::new();
    let list = |values: &[u64]| values.iter().map(|v| format!("{v:#018x}")).collect::<Vec<_>>().join(", ");
    writeln!(
        out,
        "/// The most basis functions a rule serves (build.rs).\npub const MAX_FUNCTIONS: usize = {MAX_FUNCTIONS};"
    )
    .unwrap();
    writeln!(out, "/// Where each rule's half starts in the arrays below (one more entry for the end).").unwrap();
    writeln!(out, "static STARTS: [usize; {}] = {:?};", starts.len(), starts).unwrap();
    writeln!(out, "/// The lower half's nodes, ascending, as bits.").unwrap();
    writeln!(out, "static LOWER_NODES: [u64; {}] = [{}];", nodes.len(), list(&nodes)).unwrap();
    writeln!(out, "/// The weights of the lower half's nodes and of their partners, as bits.").unwrap();
    writeln!(out, "static WEIGHTS: [u64; {}] = [{}];", weights.len(), list(&weights)).unwrap();
    writeln!(out, "/// bits(upper node) - bits(-lower node), per pair.").unwrap();
    writeln!(out, "static UPPER_ULPS: [i8; {}] = {:?};", ulps.len(), ulps).unwrap();
    let path = std::path::Path::new(&std::env::var("OUT_DIR").expect("cargo sets OUT_DIR")).join("legendre_rules.rs");
    std::fs::write(&path, out).expect("OUT_DIR is writable");
}
