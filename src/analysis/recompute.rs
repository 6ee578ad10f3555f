//! Everything the app shows for one parameter set, from one call: the *full recompute*.
//!
//! Time response of the 4 DOF (displacement, velocity, acceleration), the steady-state spectra
//! of bounce and pitch, the FRF on the default 2000-point grid with its peaks, the natural
//! frequencies and the running a_v. [`Analyzer`] keeps FFT plans between calls.

use crate::analysis::comfort::{comfort, Comfort, DEFAULT_WINDOW_S};
use crate::analysis::frf::{self, Frf, FrfError, FrfPeak};
use crate::analysis::modes::{natural_frequencies, Mode};
use crate::analysis::response::{Derivative, Response, ResponseSolver, SolveError};
use crate::analysis::spectrum::{steady_spectrum, Spectrum};
use crate::model::half_car::{Dof, HalfCar};
use crate::model::params::Params;
use rustfft::FftPlanner;

/// How long each part of a recompute took, ms (wall clock; zero where no clock exists).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct Timings {
    /// Inverse Laplace transform of the 12 response channels.
    pub response_ms: f64,
    /// Spectra of bounce and pitch.
    pub spectra_ms: f64,
    /// FRF on the grid, its peaks and the complex roots.
    pub frf_ms: f64,
    /// Running a_v.
    pub comfort_ms: f64,
}

/// The complete result for one parameter set.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    /// The parameters it was computed for.
    pub params: Params,
    /// Time responses.
    pub response: Response,
    /// Steady-part spectra of bounce zc and pitch θ displacement (second half of the record).
    pub spectra: [Spectrum; 2],
    /// `H(f)` on the default grid.
    pub frf: Frf,
    /// Peaks of each of the eight FRF entries, strongest first.
    pub frf_peaks: Vec<Vec<FrfPeak>>,
    /// The complex natural frequencies.
    pub modes: Vec<Mode>,
    /// The paper's ride comfort over the whole record.
    pub comfort: Comfort,
    /// Time spent on each part.
    pub timings: Timings,
}

/// Why an analysis failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    /// The time response failed (invalid parameters, non-finite result).
    #[error(transparent)]
    Solve(#[from] SolveError),
    /// The FRF failed.
    #[error(transparent)]
    Frf(#[from] FrfError),
}

/// A monotonic clock that also works on wasm32 (where `std::time::Instant` panics).
pub trait Clock {
    /// Milliseconds since an arbitrary origin.
    fn now_ms(&self) -> f64;
}

/// `std::time::Instant` on native targets, no timing on wasm.
#[derive(Clone, Copy, Debug, Default)]
pub struct SystemClock;

impl Clock for SystemClock {
    #[cfg(not(target_arch = "wasm32"))]
    fn now_ms(&self) -> f64 {
        use std::sync::OnceLock;
        static ORIGIN: OnceLock<std::time::Instant> = OnceLock::new();
        ORIGIN
            .get_or_init(std::time::Instant::now)
            .elapsed()
            .as_secs_f64()
            * 1e3
    }
    #[cfg(target_arch = "wasm32")]
    fn now_ms(&self) -> f64 {
        0.0
    }
}

/// Runs full recomputes, keeping FFT plans.
#[derive(Debug, Default)]
pub struct Analyzer {
    solver: ResponseSolver,
    planner: Planner,
}

#[derive(Default)]
struct Planner(Option<FftPlanner<f64>>);

impl std::fmt::Debug for Planner {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Planner")
    }
}

impl Analyzer {
    /// A new analyzer.
    pub fn new() -> Self {
        Self::default()
    }

    /// The full recompute for `params`, timed with the system clock.
    pub fn analyze(&mut self, params: &Params) -> Result<Analysis, AnalysisError> {
        self.analyze_with_clock(params, &SystemClock)
    }

    /// The full recompute for `params`, timed with `clock`.
    pub fn analyze_with_clock(
        &mut self,
        params: &Params,
        clock: &dyn Clock,
    ) -> Result<Analysis, AnalysisError> {
        let start = clock.now_ms();
        let response = self.solver.solve(params)?;
        let after_response = clock.now_ms();

        let planner = self.planner.0.get_or_insert_with(FftPlanner::new);
        let excitation_hz = params.excitation_hz();
        let t_start = 0.5 * params.t_end_s;
        let spectra = [Dof::Bounce, Dof::Pitch].map(|dof| {
            steady_spectrum(
                response.series(dof, Derivative::Displacement),
                params.dt_s,
                t_start,
                excitation_hz,
                planner,
            )
        });
        let after_spectra = clock.now_ms();

        let grid = frf::log_grid(
            frf::DEFAULT_F_MIN_HZ,
            frf::DEFAULT_F_MAX_HZ,
            frf::DEFAULT_POINTS,
        )?;
        let frf = frf::frf(params, &grid)?;
        let car = HalfCar::new(params);
        let frf_peaks: Vec<Vec<FrfPeak>> = (0..8).map(|entry| frf.peaks(&car, entry)).collect();
        let seeds: Vec<f64> = frf_peaks.iter().flatten().map(|peak| peak.f_hz).collect();
        let modes = natural_frequencies(params, &seeds).map_err(SolveError::from)?;
        let after_frf = clock.now_ms();

        let comfort = comfort(&response, params, DEFAULT_WINDOW_S, (0.0, params.t_end_s));
        let end = clock.now_ms();
        Ok(Analysis {
            params: *params,
            response,
            spectra,
            frf,
            frf_peaks,
            modes,
            comfort,
            timings: Timings {
                response_ms: after_response - start,
                spectra_ms: after_spectra - after_response,
                frf_ms: after_frf - after_spectra,
                comfort_ms: end - after_frf,
            },
        })
    }
}
