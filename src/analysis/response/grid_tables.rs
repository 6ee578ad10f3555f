//! What a time response needs at the inversion nodes besides the transfer functions, kept
//! between solves: the inverter of the grid, the ISO weightings there, and the powers
//! `s^α`, `s^β` and `(s+λ)^p` of the last few α, β and subtracted bases.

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
    /// `s^α`, `s^β` at every node for the last few α and β.
    fractional: NodeTables<(f64, f64), FractionalPowers>,
    /// The shifted powers `(s_n+λ)^p` of the last few bases at every node, node after node.
    powers: NodeTables<(ShiftedPowerBasis, f64), Complex64>,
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

/// The most basis powers tabulated for one basis (16 MiB): a long record with many
/// fractional exponents would need hundreds of MiB, so beyond this they are evaluated at each
/// node.
const MAX_TABLED_POWERS: usize = 1 << 20;

/// The most bytes each kind of table keeps for bases or orders other than the last one.
const KEPT_BYTES: usize = 16 << 20;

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
            fractional: NodeTables::default(),
            powers: NodeTables::default(),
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
        let fractional = self.fractional.of((alpha, beta), |_| {
            (0..nodes)
                .map(|n| FractionalPowers::new(grid.node(n), alpha, beta))
                .collect()
        });
        let width = basis.len();
        let powers = if nodes * width <= MAX_TABLED_POWERS {
            let key = (basis.clone(), lambda);
            let values = self.powers.of(key, |(basis, lambda)| {
                let mut values = vec![Complex64::new(0.0, 0.0); nodes * width];
                for (n, row) in values.chunks_exact_mut(width.max(1)).enumerate() {
                    basis.fill_laplace(grid.node(n) + lambda, row);
                }
                values
            });
            BasisPowers::Table { values, width }
        } else {
            BasisPowers::Evaluate { basis, lambda }
        };
        NodeValues {
            weightings: &self.weightings,
            fractional,
            powers,
        }
    }
}

/// The most different keys a [`NodeTables`] keeps: the app's sweep of up to four curves, its
/// current run and the pinned run each have their own orders, and recomputing them one after
/// another (as while a slider moves) would otherwise refill the tables every time.
const KEPT_KEYS: usize = 6;

/// Values at every node that depend on the grid and on a key besides: α and β, or the
/// basis's exponents (which α and β decide) and λ, not on the other parameters. While any
/// other slider moves they are reused; the last [`KEPT_KEYS`] keys are kept, most recently
/// used first, as far as [`KEPT_BYTES`] allows beyond the first.
struct NodeTables<K, V> {
    entries: Vec<(K, Vec<V>)>,
}

impl<K, V> Default for NodeTables<K, V> {
    fn default() -> Self {
        Self {
            entries: Vec::new(),
        }
    }
}

impl<K: PartialEq, V> NodeTables<K, V> {
    /// The values for `key`: kept ones if there are, else from `evaluate`.
    fn of(&mut self, key: K, evaluate: impl FnOnce(&K) -> Vec<V>) -> &[V] {
        let entry = match self.entries.iter().position(|(held, _)| *held == key) {
            Some(index) => self.entries.remove(index),
            None => {
                let values = evaluate(&key);
                (key, values)
            }
        };
        self.entries.insert(0, entry);
        let mut bytes = 0;
        let kept = self
            .entries
            .iter()
            .skip(1)
            .take(KEPT_KEYS - 1)
            .take_while(|(_, values)| {
                bytes += std::mem::size_of_val(values.as_slice());
                bytes <= KEPT_BYTES
            })
            .count();
        self.entries.truncate(1 + kept);
        &self.entries[0].1
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::series::{ShiftedPower, SingularPart};

    #[test]
    fn tables_keep_the_recent_keys_most_recent_first() {
        let mut tables = NodeTables::default();
        let mut evaluated = Vec::new();
        let mut ask = |tables: &mut NodeTables<u32, u8>, key: u32| {
            tables.of(key, |&key| {
                evaluated.push(key);
                vec![key as u8]
            })[0]
        };
        for key in [1, 2, 1, 3, 4, 5, 6, 7, 2, 8, 1] {
            assert_eq!(ask(&mut tables, key), key as u8);
        }
        // A key is kept while five others are used after it and evaluated again after six:
        // 2 at its second use, 1 at its third.
        assert_eq!(evaluated, [1, 2, 3, 4, 5, 6, 7, 2, 8, 1]);
        let keys: Vec<u32> = tables.entries.iter().map(|(key, _)| *key).collect();
        assert_eq!(keys, [1, 8, 2, 7, 6, 5]);
    }

    #[test]
    fn tables_beyond_the_last_stay_within_their_bytes() {
        let mut tables = NodeTables::default();
        let half = KEPT_BYTES / 2;
        for key in 0..4_u32 {
            tables.of(key, |_| vec![0_u8; half]);
        }
        // The last, and two more of half the budget each.
        assert_eq!(tables.entries.len(), 3);
        tables.of(9, |_| vec![0_u8; 2 * KEPT_BYTES]);
        // The newest is kept whatever its size, the one before within the budget.
        assert_eq!(tables.entries.len(), 3);
    }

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
