//! What a time response needs at the inversion nodes besides the transfer functions, kept
//! between solves: the inverter of the grid, the ISO weightings there, and the powers
//! `s^α`, `s^β` and `(s+λ)^p` of the last α, β and subtracted basis.

use crate::model::half_car::FractionalPowers;
use crate::model::iso2631_weighting::Weighting;
use crate::numerics::nilt::{Nilt, NiltGrid};
use crate::numerics::series::ShiftedPowerBasis;
use num_complex::Complex64;
use rustfft::FftPlanner;

/// The parts of a solve that depend on the inversion grid, reused while the grid stays the
/// same, as it does while a slider moves.
pub(crate) struct GridTables {
    /// The inverter (its FFT plan and `z_k`, `e^{ct_k}` tables).
    pub nilt: Nilt,
    /// `[Wk, Wd, We]` of ISO 2631-1 at every node: fixed functions of `s`, so they are
    /// evaluated once per grid rather than on every solve.
    weightings: Vec<[Complex64; 3]>,
    /// `s^α`, `s^β` at every node for the last α and β.
    fractional: Option<NodeTable<(f64, f64), FractionalPowers>>,
    /// The shifted powers `(s_n+λ)^p` of the last basis at every node, node after node.
    powers: Option<NodeTable<(ShiftedPowerBasis, f64), Complex64>>,
}

/// The values at the nodes that one solve reads, each indexed by the node number.
pub(crate) struct NodeValues<'a> {
    /// `[Wk, Wd, We]`.
    pub weightings: &'a [[Complex64; 3]],
    /// `s^α`, `s^β`.
    pub fractional: &'a [FractionalPowers],
    /// The basis powers.
    pub powers: BasisPowers<'a>,
}

/// The most basis powers kept for a grid (16 MiB): a long record with many fractional
/// exponents would need hundreds of MiB, so beyond this they are evaluated at each node.
const MAX_TABLED_POWERS: usize = 1 << 20;

/// The powers `(s_n+λ)^p` of the subtracted basis at the nodes.
pub(crate) enum BasisPowers<'a> {
    /// Tabulated node after node, `width` per node.
    Table {
        values: &'a [Complex64],
        width: usize,
    },
    /// Evaluated when asked for.
    Evaluate {
        basis: &'a ShiftedPowerBasis,
        lambda: f64,
    },
}

impl BasisPowers<'_> {
    /// The powers at node `n`, `s = s_n`; `scratch` (of the basis's length) holds them when
    /// they are evaluated.
    pub fn at<'b>(
        &'b self,
        n: usize,
        s: Complex64,
        scratch: &'b mut [Complex64],
    ) -> &'b [Complex64] {
        match *self {
            Self::Table { values, width } => &values[n * width..(n + 1) * width],
            Self::Evaluate { basis, lambda } => {
                basis.fill_laplace(s + lambda, scratch);
                scratch
            }
        }
    }
}

impl GridTables {
    /// The inverter and the weightings for `grid`.
    pub fn new(grid: NiltGrid, planner: &mut FftPlanner<f64>) -> Self {
        Self {
            nilt: Nilt::new(grid, planner),
            weightings: (0..grid.sample_count())
                .map(|n| Weighting::all_at(grid.node(n)))
                .collect(),
            fractional: None,
            powers: None,
        }
    }

    /// The node values for orders `alpha`, `beta` and the subtracted `basis` with shift
    /// `lambda`: those kept from the last solve where these are the same, else evaluated.
    pub fn nodes<'a>(
        &'a mut self,
        alpha: f64,
        beta: f64,
        basis: &'a ShiftedPowerBasis,
        lambda: f64,
    ) -> NodeValues<'a> {
        let grid = *self.nilt.grid();
        let nodes = grid.sample_count();
        let fractional = NodeTable::of(&mut self.fractional, (alpha, beta), |_| {
            (0..nodes)
                .map(|n| FractionalPowers::new(grid.node(n), alpha, beta))
                .collect()
        });
        let width = basis.len();
        let powers = if nodes * width <= MAX_TABLED_POWERS {
            let key = (basis.clone(), lambda);
            let values = NodeTable::of(&mut self.powers, key, |(basis, lambda)| {
                let mut values = vec![Complex64::new(0.0, 0.0); nodes * width];
                for (n, row) in values.chunks_exact_mut(width.max(1)).enumerate() {
                    basis.fill_laplace(grid.node(n) + lambda, row);
                }
                values
            });
            BasisPowers::Table { values, width }
        } else {
            self.powers = None;
            BasisPowers::Evaluate { basis, lambda }
        };
        NodeValues {
            weightings: &self.weightings,
            fractional,
            powers,
        }
    }
}

/// Values at every node that depend on the grid and on a key besides: α and β, or the
/// basis's exponents (which α and β decide) and λ, not on the other parameters. While any
/// other slider moves they are reused.
struct NodeTable<K, V> {
    key: K,
    values: Vec<V>,
}

impl<K: PartialEq, V> NodeTable<K, V> {
    /// The values for `key`, from `slot` if it holds them, else from `evaluate` into it.
    fn of(slot: &mut Option<Self>, key: K, evaluate: impl FnOnce(&K) -> Vec<V>) -> &[V] {
        if !matches!(slot, Some(held) if held.key == key) {
            let values = evaluate(&key);
            *slot = Some(Self { key, values });
        }
        slot.as_ref().map_or(&[], |held| &held.values)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::series::{ShiftedPower, SingularPart};

    #[test]
    fn tabulated_and_evaluated_basis_powers_agree() {
        let term = |exponent, coefficient| ShiftedPower {
            exponent,
            coefficient,
        };
        let part = SingularPart {
            lambda: 10.0,
            terms: vec![
                term(-1.5, 1.0),
                term(-2.0, 2.0),
                term(-2.3, 3.0),
                term(-3.5, 4.0),
            ],
        };
        let basis = ShiftedPowerBasis::new([&part]);
        let grid = NiltGrid::covering(2.0, 0.01, 1e-10);
        let mut tables = GridTables::new(grid, &mut FftPlanner::new());
        let tabled = tables.nodes(0.5, 0.5, &basis, 10.0);
        assert!(matches!(tabled.powers, BasisPowers::Table { .. }));
        let evaluated = BasisPowers::Evaluate {
            basis: &basis,
            lambda: 10.0,
        };
        let mut scratch = vec![Complex64::new(0.0, 0.0); basis.len()];
        let mut other = scratch.clone();
        for n in 0..grid.sample_count() {
            let s = grid.node(n);
            assert_eq!(
                tabled.powers.at(n, s, &mut scratch),
                evaluated.at(n, s, &mut other)
            );
        }
    }
}
