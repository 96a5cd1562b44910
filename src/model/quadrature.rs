//! Gauss-Legendre rules on [-1, 1] for the deflection integrals of docs/model.md §6:
//! gauss-quad's rules bit for bit, for the numbers of basis functions the beam and the
//! replay can have, computed by Newton's method (`legendre.rs`) and corrected by the
//! few ulps build.rs found between those and gauss-quad's, so that the page's wasm
//! carries four bytes per pair of nodes instead of tables of bits.

use std::sync::OnceLock;

use crate::model::legendre::positive_root;
use crate::model::spec::MAX_MODES;

include!(concat!(env!("OUT_DIR"), "/legendre_rules.rs"));

// The beam has at most MAX_MODES functions, the replay's Ritz basis MAX_MODES + 2.
const _: () = assert!(MAX_FUNCTIONS >= MAX_MODES + 2, "build.rs must compute a rule for every number of modes");

/// Each rule as first computed, for the runs that follow (every run builds a beam, and
/// a replay its Ritz basis).
static RULES: [OnceLock<Vec<(f64, f64)>>; MAX_FUNCTIONS + 1] = [const { OnceLock::new() }; MAX_FUNCTIONS + 1];

/// The rule for integrals of products of `functions` basis functions: 4 functions + 24
/// points, as (node, weight) in ascending order of node; `None` beyond
/// [`MAX_FUNCTIONS`].
pub fn legendre_rule(functions: usize) -> Option<Vec<(f64, f64)>> {
    Some(RULES.get(functions)?.get_or_init(|| computed_rule(functions)).clone())
}

/// The rule of [`legendre_rule`] (`functions` at most [`MAX_FUNCTIONS`]): each lower
/// node and weight from [`positive_root`], shifted by build.rs's ulps, and each upper
/// node from its partner.
fn computed_rule(functions: usize) -> Vec<(f64, f64)> {
    let points = 4 * functions + 24;
    let (start, end) = (usize::from(STARTS[functions]), usize::from(STARTS[functions + 1]));
    let mut rule = vec![(0.0, 0.0); points];
    for i in start..end {
        let k = i - start;
        let (root, weight) = positive_root(points, k);
        let low = shifted(-root, NODE_ULPS[i]);
        let weight = shifted(weight, WEIGHT_ULPS[i]);
        rule[k] = (low, weight);
        rule[points - 1 - k] = (shifted(-low, UPPER_ULPS[i]), weight);
    }
    rule
}

/// The f64 `ulps` units in the last place from `x` (bits(x) + ulps).
fn shifted(x: f64, ulps: impl Into<i64>) -> f64 {
    f64::from_bits((x.to_bits() as i64 + ulps.into()) as u64)
}

#[cfg(test)]
mod tests {
    use super::*;
    use gauss_quad::legendre::GaussLegendre;
    use std::num::NonZeroUsize;

    #[test]
    fn every_rule_is_gauss_quads_bit_for_bit() {
        for functions in 0..=MAX_FUNCTIONS {
            let points = 4 * functions + 24;
            let want = GaussLegendre::new(NonZeroUsize::new(points).unwrap());
            let have = legendre_rule(functions).unwrap();
            assert_eq!(have.len(), points);
            for (k, (&(x, w), &(want_x, want_w))) in have.iter().zip(want.as_node_weight_pairs()).enumerate() {
                assert_eq!(
                    (x.to_bits(), w.to_bits()),
                    (want_x.to_bits(), want_w.to_bits()),
                    "{points} points, node {k}"
                );
            }
        }
        assert_eq!(legendre_rule(MAX_FUNCTIONS + 1), None);
    }

    #[test]
    fn each_rule_integrates_polynomials_up_to_its_degree_exactly() {
        // An n-point rule is exact up to degree 2 n - 1: the integral of x^k over [-1, 1]
        // is 2 / (k + 1) for even k and 0 for odd k.
        for functions in [0, 1, MAX_FUNCTIONS] {
            let rule = legendre_rule(functions).unwrap();
            for k in [0, 2, 7, 2 * rule.len() - 2] {
                let sum: f64 = rule.iter().map(|&(x, w)| w * libm::pow(x, k as f64)).sum();
                let exact = if k % 2 == 0 { 2.0 / (k as f64 + 1.0) } else { 0.0 };
                assert!((sum - exact).abs() < 1e-14, "{} points, x^{k}: {sum} vs {exact}", rule.len());
            }
        }
    }
}
