//! The beam shape on a grid of x positions, and the search for the largest |w|
//! (docs/model.md §8, max_abs_w, and §10.2, residual_vibration).

use nalgebra::DVector;

use crate::model::beam::Beam;

/// `count` evenly spaced points from 0 to `length` inclusive.
pub(crate) fn linspace(length: f64, count: usize) -> Vec<f64> {
    let last = (count - 1).max(1) as f64;
    (0..count).map(|j| length * j as f64 / last).collect()
}

/// Points along the beam with the basis values at each, to evaluate w(x) = phi(x) . c.
pub(crate) struct Grid {
    pub(crate) xs: Vec<f64>,
    /// Column-major: the values of basis function j at every point form column j.
    basis: Vec<f64>,
}

impl Grid {
    pub(crate) fn new(beam: &Beam, xs: Vec<f64>) -> Self {
        let basis = beam.basis_matrix(&xs).as_slice().to_vec();
        Grid { xs, basis }
    }

    /// Adds w at every point of the grid for the beam coordinates `coord` to the
    /// zeroed `w`, column by column (w += c_j phi_j), which the compiler vectorises.
    pub(crate) fn eval_into(&self, coord: &DVector<f64>, w: &mut [f64]) {
        for (column, &c) in self.basis.chunks_exact(self.xs.len()).zip(coord.iter()) {
            for (wi, phi) in w.iter_mut().zip(column) {
                *wi += c * phi;
            }
        }
    }
}

/// The grid on which the largest |w| is searched: several points per half-wave of the
/// highest mode, 8 (n + 1) + 1 in all; `None` when the output grid of `beam_points`
/// is at least that fine (then it serves).
pub(crate) fn dense_grid(beam: &Beam, beam_points: usize) -> Option<Grid> {
    let points = 8 * (beam.modes + 1) + 1;
    (beam_points < points).then(|| Grid::new(beam, linspace(beam.length, points)))
}

/// The largest grid value of |w| so far, the grid interval around it, and the beam
/// coordinates of that sample, for the refinement.
pub(crate) struct Peak {
    pub(crate) value: f64,
    bracket: (f64, f64),
    coord: DVector<f64>,
}

impl Peak {
    /// No value yet, for beam coordinates of dimension `dim`.
    pub(crate) fn new(dim: usize) -> Self {
        Peak { value: 0.0, bracket: (0.0, 0.0), coord: DVector::zeros(dim) }
    }

    /// Takes the sample with values `w` on `grid` (coordinates `coord`) if its
    /// largest |w| beats the best so far.
    pub(crate) fn update(&mut self, grid: &Grid, w: &[f64], coord: &DVector<f64>) {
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
    pub(crate) fn refine(&self, beam: &Beam) -> f64 {
        let abs_w = |x: f64| beam.basis(x).dot(&self.coord).abs();
        let ratio = (libm::sqrt(5.0) - 1.0) / 2.0;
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

/// The largest |v| (0 for none), with four running maxima so that the chain of
/// dependent comparisons is a quarter as long.
pub(crate) fn max_abs(values: &[f64]) -> f64 {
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

#[cfg(test)]
mod tests {
    use super::max_abs;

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
}
