//! Time responses of the half car by the transfer-function method: `X(s) = M(s)⁻¹F(s)`
//! (paper eqs. 17–28), `sX(s)` and `s²X(s)`, inverted by the FFT-based NILT.
//!
//! Accelerations decay slowly in `s` (as `s^{β−2}` at the axles, and as `s^{β−1}` at the rear
//! axle under the paper's rear input, whose road height jumps to `A sin φ` at `t = 0`), so a
//! plain FFT inversion converges slowly and is wrong near `t = 0`. Each channel's expansion at
//! `s → ∞` is therefore fitted by terms `c (s+λ)^p` (see [`SingularPart`](crate::numerics::series::SingularPart) and `analysis::response::singular_plan`); they are subtracted
//! before the FFT and added back in closed form, `c t^{−p−1} e^{−λt}/Γ(−p)`. The remainder
//! decays at least like `s^{floor}` and inverts to near machine precision.

pub mod derived;
mod grid_tables;
pub mod lift_off;
mod singular_plan;

use crate::analysis::damping::approximation::RationalCar;
use crate::analysis::response::grid_tables::GridTables;
use crate::analysis::response::singular_plan::{Assembled, SingularPlan};
use crate::model::half_car::{Channel, Derivative, Dof, FractionalPowers, HalfCar, Wheel};
use crate::model::params::{ParamError, Params, ValidParams};
use crate::model::road::LaplaceRoad;
use crate::numerics::nilt::NiltGrid;
use crate::numerics::signal::abs_max;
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
    /// harmonic superposition, `analysis::comfort::random_road`).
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
                let peak = abs_max(values.get(1..).unwrap_or(&[]));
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
    /// stationary response comes from `analysis::comfort::random_road`.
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
        let plan = SingularPlan::new(car, &road, &pieces, (settings.lambda, settings.floor));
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
        } = assembled.map_err(|channel| SolveError::NonFinite { channel })?;
        Ok(Response {
            road_front_m: road.heights(Wheel::Front, params.dt_s, t_s.len()),
            road_rear_m: road.heights(Wheel::Rear, params.dt_s, t_s.len()),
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

/// The time response for `params` with default settings (plans a fresh FFT): the one-call
/// entry point, which checks `params` first.
pub fn simulate(params: &Params) -> Result<Response, SolveError> {
    ResponseSolver::new().solve(&params.validate()?)
}
