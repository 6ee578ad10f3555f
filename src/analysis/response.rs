//! Time responses of the half car by the transfer-function method: `X(s) = M(s)⁻¹F(s)`
//! (paper eqs. 17–28), `sX(s)` and `s²X(s)`, inverted by the FFT-based NILT.
//!
//! Accelerations decay slowly in `s` (as `s^{β−2}` at the axles, and as `s^{β−1}` at the rear
//! axle under the paper's rear input, whose road height jumps to `A sin φ` at `t = 0`), so a
//! plain FFT inversion converges slowly and is wrong near `t = 0`. Each channel's expansion at
//! `s → ∞` is therefore fitted by terms `c (s+λ)^p` (see [`SingularPart`]); they are subtracted
//! before the FFT and added back in closed form, `c t^{−p−1} e^{−λt}/Γ(−p)`. The remainder
//! decays at least like `s^{floor}` and inverts to near machine precision.

use crate::analysis::approximation::RationalCar;
use crate::analysis::grid_tables::{GridTables, NodeValues};
use crate::model::half_car::{Channel, Derivative, Dof, FractionalPowers, HalfCar, Wheel};
use crate::model::iso2631_weighting::{weighted_accelerations, WeightedChannel};
use crate::model::params::{ParamError, Params, ValidParams};
use crate::model::road::{InputPiece, LaplaceRoad};
use crate::numerics::nilt::{Nilt, NiltGrid};
use crate::numerics::series::{BasisCombination, ShiftedPowerBasis, SingularPart};
use num_complex::Complex64;
use rustfft::FftPlanner;

/// Settings of the inverse transform; the defaults serve every valid parameter set.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NiltSettings {
    /// Aliasing error `Er = e^{−2cT}`; 1e−10 balances aliasing and the rounding that `e^{ct}`
    /// amplifies on `[0, T]` (`docs/inversion.md` §1).
    pub relative_error: f64,
    /// Shift λ of the subtracted terms, 1/s.
    pub lambda: f64,
    /// Exponent floor: all expansion terms above it are subtracted.
    pub floor: f64,
    /// Fraction of the FFT period that the output window may fill (Brančík: 0.5). 0.65 costs
    /// a quarter fewer transform samples for errors still near 1e−8 of peak (measured).
    pub window_fraction: f64,
}

impl Default for NiltSettings {
    fn default() -> Self {
        Self {
            relative_error: 1e-10,
            lambda: 10.0,
            floor: -5.0,
            window_fraction: 0.65,
        }
    }
}

/// Why a time response could not be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SolveError {
    /// A parameter is out of range.
    #[error(transparent)]
    InvalidParams(#[from] ParamError),
    /// The road has no closed-form Laplace transform (the random road: its response is a
    /// harmonic superposition, `analysis::random_road`).
    #[error(
        "the random road is solved by harmonic superposition, not by the inverse Laplace transform"
    )]
    NotLaplaceRoad,
    /// The inversion produced a non-finite value (it should not for validated parameters).
    #[error("the inverse Laplace transform of {channel} is not finite")]
    NonFinite {
        /// Which response.
        channel: String,
    },
}

/// The response of all four degrees of freedom on `t = 0, dt, …, t_end`.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Response {
    /// Sample times, s.
    pub t_s: Vec<f64>,
    /// `values[dof][derivative][k]`, SI units.
    pub values: [[Vec<f64>; 3]; 4],
    /// Front road input z01 at the sample times, m.
    pub road_front_m: Vec<f64>,
    /// Rear road input z02 at the sample times, m.
    pub road_rear_m: Vec<f64>,
    /// Estimated absolute error of each channel, `[dof][derivative]`.
    pub error_estimate: [[f64; 3]; 4],
    /// The ISO 2631-1 weighted accelerations of the passenger, in
    /// [`WeightedChannel::ALL`] order (seat vertical with Wk, fore-aft with Wd, pitch with We).
    pub weighted: [Vec<f64>; 3],
    /// Estimated absolute error of each weighted acceleration.
    pub weighted_error_estimate: [f64; 3],
    /// Channels whose original is unbounded (or an impulse) at `t = 0⁺`: their first sample
    /// holds only the bounded part. This happens under the paper's rear input, whose road
    /// height jumps from 0 to `A sin(B(a+b))` at `t = 0`.
    pub unbounded_at_zero: Vec<(Dof, Derivative)>,
    /// The inversion grid that was used (its window `[0, T]` covers `[0, t_end]`); `None`
    /// for the random road's harmonic superposition, which needs no inversion.
    pub grid: Option<NiltGrid>,
}

impl Response {
    /// One channel.
    pub fn series(&self, dof: Dof, derivative: Derivative) -> &[f64] {
        &self.values[dof as usize][derivative as usize]
    }

    /// One channel, named by a [`Channel`].
    pub fn channel(&self, channel: Channel) -> &[f64] {
        self.series(channel.dof, channel.derivative)
    }

    /// The largest error estimate relative to the channel's peak over all channels, taking
    /// the peak over `t > 0` for channels unbounded at 0.
    pub fn worst_relative_error(&self) -> f64 {
        let mut worst = 0.0_f64;
        for dof in Dof::ALL {
            for derivative in Derivative::ALL {
                let values = self.series(dof, derivative);
                let peak = values
                    .iter()
                    .skip(1)
                    .fold(0.0_f64, |acc, v| acc.max(v.abs()));
                if peak > 0.0 {
                    worst =
                        worst.max(self.error_estimate[dof as usize][derivative as usize] / peak);
                }
            }
        }
        worst
    }
}

/// Computes time responses, keeping FFT plans between calls (the app's recompute loop).
pub struct ResponseSolver {
    planner: FftPlanner<f64>,
    /// What the last grid alone determines, reused while the grid stays the same, as it does
    /// while a slider moves.
    tables: Option<GridTables>,
    /// Transform samples, one buffer per channel, reused between solves.
    samples: Vec<Vec<Complex64>>,
    /// The parts' closed forms, one buffer per channel, reused between solves.
    closed_forms: Vec<Vec<f64>>,
    /// Inversion settings.
    pub settings: NiltSettings,
}

impl Default for ResponseSolver {
    fn default() -> Self {
        Self::new()
    }
}

impl std::fmt::Debug for ResponseSolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ResponseSolver")
            .field("settings", &self.settings)
            .finish()
    }
}

/// The subtracted parts of one degree of freedom: `parts[derivative][piece]`, each `s^d`
/// times the displacement's part, and their sparse forms over the common basis.
struct DofPlan {
    parts: [Vec<SingularPart>; 3],
    combinations: [Vec<BasisCombination>; 3],
}

/// The singular parts of every coordinate and road piece, subtracted from the transforms
/// before the FFT and added back in closed form, with the common basis of their terms.
struct SingularPlan {
    /// One plan per coordinate, in [`Dof::ALL`] order.
    dofs: Vec<DofPlan>,
    /// The shifted powers `(s+λ)^p` that all parts are combinations of.
    basis: ShiftedPowerBasis,
    /// The pieces grouped by their delay, with each coordinate's displacement parts summed over
    /// the group: what the remainders subtract at every node.
    delay_groups: Vec<DelayGroup>,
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

impl ResponseSolver {
    /// A solver with default settings.
    pub fn new() -> Self {
        Self {
            planner: FftPlanner::new(),
            tables: None,
            samples: Vec::new(),
            closed_forms: Vec::new(),
            settings: NiltSettings::default(),
        }
    }

    /// The time response for checked `params` over a sinusoid or bump road; the random road's
    /// stationary response comes from `analysis::random_road`.
    ///
    /// In four phases: plan the singular parts of every channel ([`SingularPlan::new`]),
    /// sample the remainders at the inversion nodes, sum the parts' closed-form originals,
    /// then invert the remainders and add the closed forms back.
    pub fn solve(&mut self, params: &ValidParams) -> Result<Response, SolveError> {
        self.solve_with(params, &HalfCar::new(params), None)
    }

    /// The time response of the car with Oustaloup filters in place of `s^α` and `s^β`
    /// ([`RationalCar`]), on its sinusoid or bump road.
    ///
    /// The same inversion with the filters' values at the nodes. The subtracted parts stay
    /// those of the exact powers: the nodes reach about `2π/dt` (around a thousand rad/s),
    /// where a filter whose band ends two decades higher equals `s^q` to its ripple, so the
    /// remainder still falls fast over the sampled range. What is not sampled, the filter's
    /// ripple above that, is then carried by the exact powers' parts: against RK4 of the
    /// filters' own state equations the result is within 1e−5 of peak at N = 3 and 3e−6 at
    /// N = 6, largest just after the input's jump or kink, a fraction of a percent of the
    /// approximation's own error (1e−3 to 3e−2 of peak).
    ///
    /// The channels of [`Response::unbounded_at_zero`] are those of the exact powers: the
    /// rational car's are finite there but of the size that `ω_h` sets.
    pub fn solve_approximated(&mut self, car: &RationalCar) -> Result<Response, SolveError> {
        self.solve_with(car.params(), car.car(), Some(car))
    }

    /// [`Self::solve`] of `car` (built from `params`), with the powers at the nodes from
    /// `approximation` when it is given.
    fn solve_with(
        &mut self,
        params: &ValidParams,
        car: &HalfCar,
        approximation: Option<&RationalCar>,
    ) -> Result<Response, SolveError> {
        let road = LaplaceRoad::new(params).ok_or(SolveError::NotLaplaceRoad)?;
        let settings = self.settings;
        let pieces = road.pieces();
        let grid = NiltGrid::covering_fraction(
            params.t_end_s,
            params.dt_s,
            settings.relative_error,
            settings.window_fraction,
        );
        let plan = SingularPlan::new(car, &road, &pieces, &settings);
        let approximated: Option<Vec<FractionalPowers>> = approximation.map(|filters| {
            (0..grid.sample_count())
                .map(|n| filters.powers(grid.node(n)))
                .collect()
        });

        let mut tables = match self.tables.take() {
            Some(tables) if *tables.nilt.grid() == grid => tables,
            _ => GridTables::new(grid, &mut self.planner),
        };
        let mut samples = std::mem::take(&mut self.samples);
        let mut at_nodes = tables.nodes(car.alpha, car.beta, &plan.basis, settings.lambda);
        if let Some(powers) = &approximated {
            at_nodes.fractional = powers;
        }
        plan.sample_remainders(car, &road, &pieces, params, &grid, at_nodes, &mut samples);

        let t_s: Vec<f64> = (0..params.sample_count())
            .map(|k| k as f64 * params.dt_s)
            .collect();
        let mut closed_forms = std::mem::take(&mut self.closed_forms);
        plan.closed_forms(&pieces, &t_s, settings.lambda, &mut closed_forms);

        let assembled = plan.assemble(
            &mut tables.nilt,
            &mut samples,
            (t_s.len(), &closed_forms),
            &pieces,
        );
        self.tables = Some(tables);
        self.samples = samples;
        self.closed_forms = closed_forms;
        let Assembled {
            values,
            error_estimate,
            unbounded_at_zero,
            weighted,
            weighted_error_estimate,
        } = assembled?;
        Ok(Response {
            road_front_m: t_s.iter().map(|&t| road.height(Wheel::Front, t)).collect(),
            road_rear_m: t_s.iter().map(|&t| road.height(Wheel::Rear, t)).collect(),
            t_s,
            values,
            error_estimate,
            weighted,
            weighted_error_estimate,
            unbounded_at_zero,
            grid: Some(grid),
        })
    }
}

/// The inverted channels of one solve, before the sample times and road heights join them.
struct Assembled {
    values: [[Vec<f64>; 3]; 4],
    error_estimate: [[f64; 3]; 4],
    unbounded_at_zero: Vec<(Dof, Derivative)>,
    weighted: [Vec<f64>; 3],
    weighted_error_estimate: [f64; 3],
}

impl SingularPlan {
    /// Fits every displacement's expansion at `s → ∞` (transfer function times road input)
    /// by terms `c (s+λ)^p` down to `floor − 2`, so that the velocity and acceleration
    /// remainders, `s` and `s²` times it, still fall like `s^floor`; the velocity and
    /// acceleration parts are `s` and `s²` times the displacement's.
    fn new(
        car: &HalfCar,
        road: &LaplaceRoad,
        pieces: &[InputPiece],
        settings: &NiltSettings,
    ) -> Self {
        let floor = settings.floor - 2.0;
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
                        SingularPart::fit(&expansion, settings.lambda, floor)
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
    fn sample_remainders(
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
            for group in &self.delay_groups {
                let mut responses = [zero; 4];
                for &p in &group.pieces {
                    let column = &transfer[pieces[p].wheel as usize];
                    for (response, &entry) in responses.iter_mut().zip(column.iter()) {
                        *response += entry * inputs[p];
                    }
                }
                // An undelayed group's factor is 1: its product is left out.
                let delay = (group.delay_s > 0.0).then(|| (-s * group.delay_s).exp());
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
    fn closed_forms(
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
    /// `t = 0`, and inverts the weighted accelerations; fails on a non-finite result.
    fn assemble(
        &self,
        nilt: &mut Nilt,
        samples: &mut [Vec<Complex64>],
        (len, closed_forms): (usize, &[Vec<f64>]),
        pieces: &[InputPiece],
    ) -> Result<Assembled, SolveError> {
        let non_finite = |name: String| SolveError::NonFinite { channel: name };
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
                return Err(non_finite(channel.key()));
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
                return Err(non_finite(channel.key().to_owned()));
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

/// The time response for `params` with default settings (plans a fresh FFT): the one-call
/// entry point, which checks `params` first.
pub fn simulate(params: &Params) -> Result<Response, SolveError> {
    ResponseSolver::new().solve(&params.validate()?)
}
