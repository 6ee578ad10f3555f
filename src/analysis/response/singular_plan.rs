//! The subtracted parts of a time response (see `analysis::response`): each channel's
//! expansion at `s → ∞` fitted by terms `c (s+λ)^p`, the remainders `X(s) − part(s)` sampled at
//! the inversion nodes, the parts' closed-form originals, and the inversion that adds them
//! back. Kept apart from the solver's public types and entry points so that each file reads in
//! one sitting.

use crate::analysis::response::grid_tables::NodeValues;
use crate::model::half_car::{Channel, Derivative, Dof, HalfCar};
use crate::model::iso2631_weighting::{weighted_accelerations, WeightedChannel};
use crate::model::params::Params;
use crate::model::road::{InputPiece, LaplaceRoad};
use crate::numerics::nilt::{Nilt, NiltGrid};
use crate::numerics::series::{BasisCombination, ShiftedPowerBasis, SingularPart};
use num_complex::Complex64;

/// The subtracted parts of one degree of freedom: `parts[derivative][piece]`, each `s^d`
/// times the displacement's part, and their sparse forms over the common basis.
struct DofPlan {
    parts: [Vec<SingularPart>; 3],
    combinations: [Vec<BasisCombination>; 3],
}

/// The singular parts of every coordinate and road piece, subtracted from the transforms
/// before the FFT and added back in closed form, with the common basis of their terms.
pub(crate) struct SingularPlan {
    /// One plan per coordinate, in [`Dof::ALL`] order.
    dofs: Vec<DofPlan>,
    /// The shifted powers `(s+λ)^p` that all parts are combinations of.
    pub basis: ShiftedPowerBasis,
    /// The pieces grouped by their delay, with each coordinate's displacement parts summed over
    /// the group: what the remainders subtract at every node.
    delay_groups: Vec<DelayGroup>,
}

/// The delay factors `e^{−s_n d}` at the nodes `s_n = c − inΩ`, taken in order of `n`.
///
/// They are geometric in `n` (ratio `e^{iΩd}`): each is the last one times the ratio, which
/// saves a complex exponential (an exp, a sine and a cosine) per node, and every
/// [`Self::REANCHOR_NODES`]-th is formed afresh, so the products' rounding stays within about
/// that many ulps.
struct DelayFactors {
    delay_s: f64,
    ratio: Complex64,
    last: Complex64,
}

impl DelayFactors {
    const REANCHOR_NODES: usize = 64;

    fn new(delay_s: f64, grid: &NiltGrid) -> Self {
        Self {
            delay_s,
            ratio: Complex64::from_polar(1.0, std::f64::consts::PI / grid.half_period * delay_s),
            last: Complex64::new(0.0, 0.0),
        }
    }

    /// `e^{−s d}` at node `n` (`s` = its value), after node `n − 1`.
    fn at(&mut self, n: usize, s: Complex64) -> Complex64 {
        self.last = if n % Self::REANCHOR_NODES == 0 {
            (-s * self.delay_s).exp()
        } else {
            self.last * self.ratio
        };
        self.last
    }
}

/// The road pieces that start at one time, and the sum of their displacement parts.
struct DelayGroup {
    /// When they start, s.
    delay_s: f64,
    /// Their indices among the road's pieces.
    pieces: Vec<usize>,
    /// The summed parts' coefficients, dense and basis-major: `[i][dof]` at `4 i + dof` for
    /// basis term `i` and coordinate `dof` (in [`Dof::ALL`] order). At each node one pass over
    /// the basis forms the four coordinates' parts together, instead of a sparse sum per piece
    /// and coordinate.
    coefficients: Vec<[f64; 4]>,
}

/// The sample buffers of one solve: the twelve response channels at their
/// [`Channel::index`], then the three ISO-weighted accelerations.
const BUFFERS: usize = Channel::COUNT + WeightedChannel::ALL.len();

/// The buffer of one ISO-weighted acceleration.
fn weighted_buffer(channel: WeightedChannel) -> usize {
    Channel::COUNT + channel as usize
}

/// The inverted channels of one solve, before the sample times and road heights join them.
pub(crate) struct Assembled {
    pub values: [[Vec<f64>; 3]; 4],
    pub error_estimate: [[f64; 3]; 4],
    pub unbounded_at_zero: Vec<(Dof, Derivative)>,
    pub weighted: [Vec<f64>; 3],
    pub weighted_error_estimate: [f64; 3],
}

impl SingularPlan {
    /// Fits every displacement's expansion at `s → ∞` (transfer function times road input)
    /// by terms `c (s+λ)^p` down to `floor − 2`, so that the velocity and acceleration
    /// remainders, `s` and `s²` times it, still fall like `s^floor`; the velocity and
    /// acceleration parts are `s` and `s²` times the displacement's.
    pub fn new(
        car: &HalfCar,
        road: &LaplaceRoad,
        pieces: &[InputPiece],
        (lambda, floor): (f64, f64),
    ) -> Self {
        let floor = floor - 2.0;
        let transfer_series = car.transfer_asymptotics(floor - 1.0);
        let road_series: Vec<_> = (0..pieces.len())
            .map(|piece| road.asymptotics(piece, floor - 3.0))
            .collect();
        let mut dofs: Vec<DofPlan> = Dof::ALL
            .into_iter()
            .map(|dof| {
                let displacement: Vec<SingularPart> = pieces
                    .iter()
                    .zip(&road_series)
                    .map(|(piece, series)| {
                        let expansion = transfer_series[piece.wheel as usize][dof as usize]
                            .mul(series, floor - 1.0);
                        SingularPart::fit(&expansion, lambda, floor)
                    })
                    .collect();
                let velocity: Vec<SingularPart> =
                    displacement.iter().map(SingularPart::times_s).collect();
                let acceleration = velocity.iter().map(SingularPart::times_s).collect();
                DofPlan {
                    parts: [displacement, velocity, acceleration],
                    combinations: Default::default(),
                }
            })
            .collect();
        let basis =
            ShiftedPowerBasis::new(dofs.iter().flat_map(|plan| plan.parts.iter().flatten()));
        for plan in &mut dofs {
            plan.combinations = Derivative::ALL.map(|derivative| {
                plan.parts[derivative as usize]
                    .iter()
                    .map(|part| BasisCombination::new(part, &basis))
                    .collect()
            });
        }
        let width = basis.len();
        let mut delay_groups: Vec<DelayGroup> = Vec::new();
        for (index, piece) in pieces.iter().enumerate() {
            let at = match delay_groups
                .iter()
                .position(|group| group.delay_s == piece.delay_s)
            {
                Some(at) => at,
                None => {
                    delay_groups.push(DelayGroup {
                        delay_s: piece.delay_s,
                        pieces: Vec::new(),
                        coefficients: vec![[0.0; 4]; width],
                    });
                    delay_groups.len() - 1
                }
            };
            let group = &mut delay_groups[at];
            group.pieces.push(index);
            let mut row = vec![0.0; width];
            for (dof, plan) in dofs.iter().enumerate() {
                row.fill(0.0);
                plan.combinations[Derivative::Displacement as usize][index].add_to(&mut row);
                for (coefficients, value) in group.coefficients.iter_mut().zip(&row) {
                    coefficients[dof] += value;
                }
            }
        }
        Self {
            dofs,
            basis,
            delay_groups,
        }
    }

    /// Samples the remainders at the NILT nodes into `samples` (resized to [`BUFFERS`]
    /// buffers of the grid's length): `R(s) = X(s) − part(s)` per degree of freedom, then
    /// `s R` and `s² R` for velocity and acceleration (paper eqs. 17–28 give `X(s)`). The
    /// ISO-weighted accelerations `W(s) s² X(s)` fall like `s^{−3}` faster than the
    /// accelerations and are sampled whole. `at_nodes` gives the weightings, `s^α`, `s^β` and
    /// the basis powers at every node.
    #[allow(clippy::too_many_arguments)]
    pub fn sample_remainders(
        &self,
        car: &HalfCar,
        road: &LaplaceRoad,
        pieces: &[InputPiece],
        params: &Params,
        grid: &NiltGrid,
        at_nodes: NodeValues<'_>,
        samples: &mut Vec<Vec<Complex64>>,
    ) {
        let nodes = grid.sample_count();
        samples.resize_with(BUFFERS, Vec::new);
        for buffer in samples.iter_mut() {
            buffer.resize(nodes, Complex64::new(0.0, 0.0));
        }
        let NodeValues {
            weightings,
            fractional,
            powers,
        } = at_nodes;
        let width = self.basis.len();
        let mut scratch = vec![Complex64::new(0.0, 0.0); width];
        let mut inputs = vec![Complex64::new(0.0, 0.0); pieces.len()];
        let mut delays: Vec<Option<DelayFactors>> = self
            .delay_groups
            .iter()
            .map(|group| (group.delay_s > 0.0).then(|| DelayFactors::new(group.delay_s, grid)))
            .collect();
        // `n` is the node number (it gives s), not just an index into `samples`.
        #[allow(clippy::needless_range_loop)]
        for n in 0..nodes {
            let s = grid.node(n);
            let transfer = car.transfer_with(s, &fractional[n]);
            road.transforms(s, &mut inputs);
            let powers = powers.at(n, s, &mut scratch);
            let zero = Complex64::new(0.0, 0.0);
            let mut remainders = [zero; 4];
            let mut wholes = [zero; 4];
            for (group, delay) in self.delay_groups.iter().zip(&mut delays) {
                let mut responses = [zero; 4];
                for &p in &group.pieces {
                    let column = &transfer[pieces[p].wheel as usize];
                    for (response, &entry) in responses.iter_mut().zip(column.iter()) {
                        *response += entry * inputs[p];
                    }
                }
                // An undelayed group's factor is 1: its product is left out.
                let delay = delay.as_mut().map(|factors| factors.at(n, s));
                let parts = combine_four(&group.coefficients, powers);
                for dof in 0..4 {
                    let remainder = responses[dof] - parts[dof];
                    match delay {
                        Some(delay) => {
                            remainders[dof] += delay * remainder;
                            wholes[dof] += delay * responses[dof];
                        }
                        None => {
                            remainders[dof] += remainder;
                            wholes[dof] += responses[dof];
                        }
                    }
                }
            }
            let s_squared = s * s;
            for (dof, remainder) in Dof::ALL.into_iter().zip(remainders) {
                let at = |derivative| Channel { dof, derivative }.index();
                samples[at(Derivative::Displacement)][n] = remainder;
                samples[at(Derivative::Velocity)][n] = s * remainder;
                samples[at(Derivative::Acceleration)][n] = s_squared * remainder;
            }
            let (bounce, pitch) = (s_squared * wholes[0], s_squared * wholes[1]);
            let weighted = weighted_accelerations(weightings[n], bounce, pitch, params);
            for (channel, value) in WeightedChannel::ALL.into_iter().zip(weighted) {
                samples[weighted_buffer(channel)][n] = value;
            }
        }
    }

    /// The closed-form originals `c t^{−p−1} e^{−λt}/Γ(−p)` of every channel's parts at the
    /// sample times `t_s` into `closed_forms`, by [`Channel::index`], each up to its last
    /// non-zero sample.
    ///
    /// Pieces that start at the same time share the basis originals, so their coefficients
    /// are summed into one dense matrix (a row per channel) and each sample costs one basis
    /// evaluation and one matrix–vector product.
    ///
    /// They carry large coefficients (powers of λ and of the system's frequencies) that cancel
    /// against the remainder near `t = 0`. They are summed until their size has fallen below
    /// 1e−17 of the largest it took, far below the inversion's own rounding: past the first
    /// `1/λ` seconds `e^{−λt}` decays faster than any `t^q` grows. The size is bounded by
    /// `Σ_i max_channel |c_i| b_i(t)`, which lies between the largest channel's `Σ|c_i b_i(t)|`
    /// and [`Channel::COUNT`] times it; against that bound the cut-off is taken
    /// [`Channel::COUNT`] times lower, so the sum runs at least as far as the channel-wise
    /// criterion would.
    pub fn closed_forms(
        &self,
        pieces: &[InputPiece],
        t_s: &[f64],
        lambda: f64,
        closed_forms: &mut Vec<Vec<f64>>,
    ) {
        let width = self.basis.len();
        // Each channel's values up to the last sample where any part still counts (the rest
        // are zero).
        closed_forms.resize_with(Channel::COUNT, Vec::new);
        for closed in closed_forms.iter_mut() {
            closed.clear();
        }
        if width == 0 {
            return;
        }
        let mut basis_values = vec![0.0; width];
        let mut matrix = vec![0.0; Channel::COUNT * width];
        let mut delays: Vec<f64> = pieces.iter().map(|piece| piece.delay_s).collect();
        delays.sort_by(f64::total_cmp);
        delays.dedup();
        for delay_s in delays {
            matrix.fill(0.0);
            for (p, _) in pieces
                .iter()
                .enumerate()
                .filter(|(_, piece)| piece.delay_s == delay_s)
            {
                for (channel, row) in Channel::ALL.into_iter().zip(matrix.chunks_exact_mut(width)) {
                    self.dofs[channel.dof as usize].combinations[channel.derivative as usize][p]
                        .add_to(row);
                }
            }
            let bound: Vec<f64> = (0..width)
                .map(|i| {
                    matrix
                        .iter()
                        .skip(i)
                        .step_by(width)
                        .fold(0.0_f64, |m, c| m.max(c.abs()))
                })
                .collect();
            let transposed: Vec<[f64; Channel::COUNT]> = (0..width)
                .map(|i| std::array::from_fn(|channel| matrix[channel * width + i]))
                .collect();
            let mut largest = 0.0_f64;
            for (k, &t) in t_s.iter().enumerate() {
                let local = t - delay_s;
                if local <= 0.0 {
                    continue;
                }
                self.basis.fill_time(local, lambda, &mut basis_values);
                let size: f64 = bound
                    .iter()
                    .zip(&basis_values)
                    .map(|(c, b)| c * b.abs())
                    .sum();
                largest = largest.max(size);
                if size < 1e-17 / Channel::COUNT as f64 * largest && lambda * local > 1.0 {
                    break;
                }
                // One pass over the basis for all channels (basis-major: it vectorises).
                let mut sums = [0.0; Channel::COUNT];
                for (column, &value) in transposed.iter().zip(&basis_values) {
                    for (sum, &c) in sums.iter_mut().zip(column) {
                        *sum += c * value;
                    }
                }
                for (closed, sum) in closed_forms.iter_mut().zip(sums) {
                    if closed.len() <= k {
                        closed.resize(k + 1, 0.0);
                    }
                    closed[k] += sum;
                }
            }
        }
    }

    /// Inverts the sampled remainders, adds the closed forms back and the parts' values at
    /// `t = 0`, and inverts the weighted accelerations; fails with the channel's name on a
    /// non-finite result.
    pub fn assemble(
        &self,
        nilt: &mut Nilt,
        samples: &mut [Vec<Complex64>],
        (len, closed_forms): (usize, &[Vec<f64>]),
        pieces: &[InputPiece],
    ) -> Result<Assembled, String> {
        let mut values: [[Vec<f64>; 3]; 4] = Default::default();
        let mut error_estimate = [[0.0; 3]; 4];
        let mut unbounded_at_zero = Vec::new();
        for channel in Channel::ALL {
            let (dof, derivative) = (channel.dof as usize, channel.derivative as usize);
            let parts = &self.dofs[dof].parts[derivative];
            let inverted = nilt.invert(&mut samples[channel.index()], len);
            let mut series = inverted.values;
            // The remainder decays at least like s^floor (floor < −1), so by the initial-value
            // theorem its original vanishes at t = 0; the FFT sum there is only noise.
            series[0] = 0.0;
            for (value, closed) in series.iter_mut().zip(&closed_forms[channel.index()]) {
                *value += closed;
            }
            // At t = 0 only the bounded terms of the undelayed pieces count (their right
            // limit). A delayed piece starts at its delay, where a sample takes the left
            // limit, zero.
            for (part, piece) in parts.iter().zip(pieces) {
                if piece.delay_s == 0.0 {
                    series[0] += part.value_at_zero();
                }
            }
            if parts.iter().any(|part| part.is_unbounded_at_zero()) {
                unbounded_at_zero.push((channel.dof, channel.derivative));
            }
            if series.iter().any(|v| !v.is_finite()) {
                return Err(channel.key());
            }
            error_estimate[dof][derivative] = inverted.error_estimate;
            values[dof][derivative] = series;
        }
        let mut weighted: [Vec<f64>; 3] = Default::default();
        let mut weighted_error_estimate = [0.0; 3];
        for channel in WeightedChannel::ALL {
            let inverted = nilt.invert(&mut samples[weighted_buffer(channel)], len);
            let mut series = inverted.values;
            // W(s) s² X(s) falls at least like s^{β−4}: its original vanishes at t = 0.
            series[0] = 0.0;
            if series.iter().any(|v| !v.is_finite()) {
                return Err(channel.key().to_owned());
            }
            weighted[channel as usize] = series;
            weighted_error_estimate[channel as usize] = inverted.error_estimate;
        }
        Ok(Assembled {
            values,
            error_estimate,
            unbounded_at_zero,
            weighted,
            weighted_error_estimate,
        })
    }
}

/// `Σ_i coefficients[i][d] values[i]` for the four `d` at once: real coefficients over complex
/// values, real and imaginary parts in separate four-lane sums that the compiler vectorises.
#[inline]
fn combine_four(coefficients: &[[f64; 4]], values: &[Complex64]) -> [Complex64; 4] {
    let (mut re, mut im) = ([0.0; 4], [0.0; 4]);
    for (row, value) in coefficients.iter().zip(values) {
        for lane in 0..4 {
            re[lane] += row[lane] * value.re;
            im[lane] += row[lane] * value.im;
        }
    }
    std::array::from_fn(|lane| Complex64::new(re[lane], im[lane]))
}
