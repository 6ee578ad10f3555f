//! Everything the app shows for one parameter set, from one call: the *full recompute*.
//!
//! Time response of the 4 DOF (displacement, velocity, acceleration) with the suspension
//! travels and tire loads, the spectra of bounce and pitch, the FRF on the default 2000-point
//! grid with its peaks, the natural frequencies, the paper's running a_v and the ISO 2631
//! comfort; on the random road also its exact statistics. [`Analyzer`] keeps FFT plans and
//! what depends only on the grids between calls.

mod clock;
mod memory;
mod notes;

pub use clock::{Clock, SystemClock};
use notes::{result_notes, undamped_note};
pub use notes::{Note, NoteKind};

use crate::analysis::comfort::iso2631::IsoComfort;
use crate::analysis::comfort::random_road::{
    random_statistics, realization_resolution_note, realization_response, StatisticsResult,
};
use crate::analysis::comfort::{comfort, Comfort, DEFAULT_WINDOW_S};
use crate::analysis::frequency::frf::{self, Frf, FrfError, FrfPeak};
use crate::analysis::frequency::modes::{natural_frequencies, Mode};
use crate::analysis::frequency::spectrum::{amplitude_spectrum, steady_spectrum, Spectrum};
use crate::analysis::response::derived::derived_series;
use crate::analysis::response::lift_off::TireContact;
use crate::analysis::response::{Response, ResponseSolver, SolveError};
use crate::model::half_car::{Channel, Derivative, Dof};
use crate::model::iso8608::RandomRoad;
use crate::model::params::{Params, RoadProfile};
use crate::model::road::RoadSurface;
use rustfft::FftPlanner;

/// The orders α of the runs that the app recomputes in turn while a slider moves with its
/// default α sweep shown: the current run's 0.5, then the sweep's 0.3, 0.5, 0.7 and 1. What
/// `fracride-cli bench`, the criterion bench and the wasm bench time as the "α sweep" case.
pub const ALPHA_SWEEP_RUNS: [f64; 5] = [0.5, 0.3, 0.5, 0.7, 1.0];

/// How long each part of a recompute took, ms (wall clock; zero where no clock exists).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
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
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Analysis {
    /// The parameters it was computed for.
    pub params: Params,
    /// Time responses.
    pub response: Response,
    /// Steady-part spectra of bounce zc and pitch θ displacement (second half of the record).
    pub spectra: [Spectrum; 2],
    /// `H(f)` on the default grid.
    pub frf: Frf,
    /// The derived outputs' FRF on the same grid (see [`crate::analysis::frequency::harmonic::derived_frf`]).
    pub derived_frf: Vec<[num_complex::Complex64; 8]>,
    /// Peaks of each of the eight FRF entries, strongest first.
    pub frf_peaks: Vec<Vec<FrfPeak>>,
    /// The complex natural frequencies.
    pub modes: Vec<Mode>,
    /// Suspension travels and dynamic tire loads at every sample, in [`Derived::ALL`] order.
    pub derived: [Vec<f64>; 4],
    /// The paper's ride comfort over the whole record.
    pub comfort: Comfort,
    /// ISO 2631-1 comfort over the whole record.
    pub iso_comfort: IsoComfort,
    /// The road surface against position, for drawing (the random road with its heights
    /// tabulated at the samples, not summed on every animation frame).
    pub surface: RoadSurface,
    /// The exact stationary statistics, on the random road (or why they are infinite).
    pub random: Option<StatisticsResult>,
    /// Whether and when a tire would leave the road, and how much rougher the road could be
    /// before one does.
    pub tire_contact: TireContact,
    /// What the user should know about this result (a truncated realization, a wheel that
    /// would lift off, a response that has not settled, shocks the RMS underrates).
    pub notes: Vec<Note>,
    /// Time spent on each part.
    pub timings: Timings,
}

impl Analysis {
    /// A fingerprint of the result: for every response channel (by its key), the derived
    /// series and every FRF entry, the sum of squares of its values, and the paper's peak
    /// a_v. Two builds of the same parameters (the web worker's wasm and a native build)
    /// agree on it to rounding, which the browser test checks against `fracride-cli digest`.
    pub fn digest(&self) -> std::collections::BTreeMap<String, f64> {
        let energy = |values: &[f64]| values.iter().map(|v| v * v).sum::<f64>();
        let mut digest = std::collections::BTreeMap::new();
        for channel in Channel::ALL {
            digest.insert(channel.key(), energy(self.response.channel(channel)));
        }
        for (index, series) in self.derived.iter().enumerate() {
            digest.insert(format!("derived{index}"), energy(series));
        }
        for entry in 0..8 {
            let sum = self.frf.h.iter().map(|h| h[entry].norm_sqr()).sum::<f64>();
            digest.insert(format!("frf{entry}"), sum);
        }
        digest.insert("max_av_mps2".to_owned(), self.comfort.max_av_mps2);
        digest
    }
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

/// Runs full recomputes, keeping FFT plans, the solver's tables and buffers, and the FRF grid
/// between them.
#[derive(Debug)]
pub struct Analyzer {
    solver: ResponseSolver,
    planner: Planner,
    /// The default FRF grid, formed on the first recompute (it never changes).
    frf_grid: Vec<f64>,
}

#[derive(Default)]
struct Planner(Option<FftPlanner<f64>>);

impl std::fmt::Debug for Planner {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Planner")
    }
}

impl Default for Analyzer {
    fn default() -> Self {
        Self::new()
    }
}

impl Analyzer {
    /// A new analyzer (see [`memory::keep_freed_memory`] for what it asks of the allocator).
    pub fn new() -> Self {
        memory::keep_freed_memory();
        Self {
            solver: ResponseSolver::new(),
            planner: Planner::default(),
            frf_grid: Vec::new(),
        }
    }

    /// The full recompute for `params`, timed with the system clock.
    pub fn analyze(&mut self, params: &Params) -> Result<Analysis, AnalysisError> {
        self.analyze_with_clock(params, &SystemClock)
    }

    /// The full recompute for `params`, timed with `clock`. The parameters are checked once,
    /// here; every part of the recompute takes the checked set.
    pub fn analyze_with_clock(
        &mut self,
        params: &Params,
        clock: &dyn Clock,
    ) -> Result<Analysis, AnalysisError> {
        let start = clock.now_ms();
        let valid = params.validate().map_err(SolveError::from)?;
        let params = &valid;
        let mut notes = Vec::new();
        let (response, random, surface) = match params.road_profile {
            RoadProfile::Random => {
                let road = RandomRoad::new(params);
                notes.extend(road.truncation.clone().map(|text| Note {
                    kind: NoteKind::RoadTruncated,
                    text,
                }));
                let response = realization_response(params, &road);
                let statistics = random_statistics(params);
                if let Err(unbounded) = &statistics {
                    notes.push(Note {
                        kind: NoteKind::Unbounded,
                        text: format!(
                            "{unbounded}: the exact RMS values are infinite, and the realization \
                             only shows how the response grows with the record"
                        ),
                    });
                }
                notes.extend(realization_resolution_note(params, &road).map(|text| Note {
                    kind: NoteKind::CoarseRealization,
                    text,
                }));
                // The front wheel's input samples are the road at x = v t: the drawn surface's
                // table, for free.
                let surface = RoadSurface::random(params, road, response.road_front_m.clone());
                (response, Some(statistics), surface)
            }
            RoadProfile::Sine | RoadProfile::Bump => {
                (self.solver.solve(params)?, None, RoadSurface::new(params))
            }
        };
        let derived = derived_series(&response, params);
        let tire_contact = TireContact::of(params, &response.t_s, &derived);
        let after_response = clock.now_ms();

        let planner = self.planner.0.get_or_insert_with(FftPlanner::new);
        let spectra = [Dof::Bounce, Dof::Pitch].map(|dof| {
            let samples = response.series(dof, Derivative::Displacement);
            match params.road_profile {
                // The steady part: whole excitation periods of the second half.
                RoadProfile::Sine => steady_spectrum(
                    samples,
                    params.dt_s,
                    0.5 * params.t_end_s,
                    params.excitation_hz(),
                    planner,
                ),
                // Stationary from the start, or one transient: the whole record.
                RoadProfile::Random | RoadProfile::Bump => {
                    amplitude_spectrum(samples, params.dt_s, planner)
                }
            }
        });
        let after_spectra = clock.now_ms();

        if self.frf_grid.is_empty() {
            self.frf_grid = frf::log_grid(
                frf::DEFAULT_F_MIN_HZ,
                frf::DEFAULT_F_MAX_HZ,
                frf::DEFAULT_POINTS,
            )?;
        }
        let (frf, frf_peaks) = frf::frf_with_peaks(params, &self.frf_grid);
        let derived_frf = frf
            .f_hz
            .iter()
            .zip(&frf.h)
            .map(|(&f, h)| crate::analysis::frequency::harmonic::derived_frf(params, f, h))
            .collect();
        let seeds: Vec<f64> = frf_peaks.iter().flatten().map(|peak| peak.f_hz).collect();
        let modes = natural_frequencies(params, &seeds);
        notes.extend(undamped_note(&modes));
        let after_frf = clock.now_ms();

        let comfort = comfort(&response, params, DEFAULT_WINDOW_S, (0.0, params.t_end_s));
        let iso_comfort = IsoComfort::of(&response, params, (0.0, params.t_end_s));
        notes.extend(result_notes(params, &response, &tire_contact, &iso_comfort));
        let end = clock.now_ms();
        Ok(Analysis {
            params: valid.into_params(),
            response,
            spectra,
            frf,
            derived_frf,
            frf_peaks,
            modes,
            derived,
            tire_contact,
            comfort,
            iso_comfort,
            surface,
            random,
            notes,
            timings: Timings {
                response_ms: after_response - start,
                spectra_ms: after_spectra - after_response,
                frf_ms: after_frf - after_spectra,
                comfort_ms: end - after_frf,
            },
        })
    }
}
