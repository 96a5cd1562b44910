//! Build step: the Gauss-Legendre rules of `src/model/quadrature.rs` as gauss-quad
//! computes them, held as small corrections to the rules that `src/model/legendre.rs`
//! computes by Newton's method, so that a build holds neither gauss-quad's tables of
//! every rule up to 100 points nor the bits of each node and weight.
//!
//! The rule for products of j basis functions has 4 j + 24 points, j = 0 to
//! `MAX_FUNCTIONS`. Its nodes come in pairs x, -x (to a few ulps) and its weights in
//! equal pairs: the lower half's nodes and weights are kept as the ulps by which
//! gauss-quad's differ from legendre.rs's (up to about 90 for a node, 1000 for a
//! weight, whose recurrence loses a few digits), and each upper node as the ulps by
//! which it differs from its negated partner. The steps below check that each fits its
//! type (i8, i16, i8); `quadrature.rs`'s tests check that the rules read back equal
//! gauss-quad's bit for bit.

use std::num::NonZeroUsize;

use gauss_quad::legendre::GaussLegendre;

#[path = "src/model/legendre.rs"]
mod legendre;

/// The most basis functions a rule serves: 20 modes (spec::MAX_MODES) plus h and q in
/// the replay; `quadrature.rs` asserts at compile time that this covers MAX_MODES + 2.
const MAX_FUNCTIONS: usize = 22;

/// bits(`have`) - bits(`from`) as a `T`; panics (failing the build) if it does not fit.
fn ulps<T: TryFrom<i64>>(have: f64, from: f64, what: &str) -> T {
    let apart = have.to_bits() as i64 - from.to_bits() as i64;
    T::try_from(apart).unwrap_or_else(|_| panic!("{what}: {have:e} is {apart} ulps from {from:e}"))
}

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    println!("cargo::rerun-if-changed=src/model/legendre.rs");
    let (mut node_ulps, mut weight_ulps, mut upper_ulps, mut starts) = (Vec::new(), Vec::new(), Vec::new(), vec![0]);
    for functions in 0..=MAX_FUNCTIONS {
        let points = 4 * functions + 24;
        let rule = GaussLegendre::new(NonZeroUsize::new(points).expect("24 points or more"));
        let pairs = rule.as_node_weight_pairs();
        for k in 0..points / 2 {
            let ((low, weight), (high, high_weight)) = (pairs[k], pairs[points - 1 - k]);
            assert!(low < 0.0 && high > 0.0, "{points} points: nodes {low}, {high} are not a pair about 0");
            assert_eq!(weight.to_bits(), high_weight.to_bits(), "{points} points: unequal weights of a pair");
            let (root, root_weight) = legendre::positive_root(points, k);
            node_ulps.push(ulps::<i8>(low, -root, &format!("{points} points, node {k}")));
            weight_ulps.push(ulps::<i16>(weight, root_weight, &format!("{points} points, weight {k}")));
            upper_ulps.push(ulps::<i8>(high, -low, &format!("{points} points, node pair {k}")));
        }
        starts.push(node_ulps.len());
    }
    let out = format!(
        "/// The most basis functions a rule serves (build.rs).
pub const MAX_FUNCTIONS: usize = {MAX_FUNCTIONS};
/// Where each rule's half starts in the arrays below (one more entry for the end).
static STARTS: [u16; {}] = {starts:?};
/// bits(lower node) - bits(-legendre::positive_root's node), per pair, ascending.
static NODE_ULPS: [i8; {}] = {node_ulps:?};
/// bits(weight) - bits(legendre::positive_root's weight), per pair.
static WEIGHT_ULPS: [i16; {}] = {weight_ulps:?};
/// bits(upper node) - bits(-lower node), per pair.
static UPPER_ULPS: [i8; {}] = {upper_ulps:?};
",
        starts.len(),
        node_ulps.len(),
        weight_ulps.len(),
        upper_ulps.len(),
    );
    let path = std::path::Path::new(&std::env::var("OUT_DIR").expect("cargo sets OUT_DIR")).join("legendre_rules.rs");
    std::fs::write(&path, out).expect("OUT_DIR is writable");
}
