//! Everything the app shows for one parameter set, from one call: the *full recompute*.
//!
//! Time response of the 4 DOF (displacement, velocity, acceleration) with the suspension
//! travels and tire loads, the spectra of bounce and pitch, the FRF on the default 2000-point
//! grid with its peaks, the natural frequencies, the paper's running a_v and the ISO 2631
//! comfort; on the random road also its exact statistics. [`Analyzer`] keeps FFT plans and
//! what depends only on the grids between calls.

use crate::analysis::comfort::{comfort, Comfort, DEFAULT_WINDOW_S};
use crate::analysis::frf::{self, Frf, FrfError, FrfPeak};
use crate::analysis::iso2631::IsoComfort;
use crate::analysis::modes::{mode_name, natural_frequencies, Mode};
use crate::analysis::outputs::{derived_series, TireContact};
use crate::analysis::random_road::{
    random_statistics, realization_resolution_note, realization_response, StatisticsResult,
};
use crate::analysis::response::{Response, ResponseSolver, SolveError};
use crate::analysis::spectrum::{amplitude_spectrum, steady_spectrum, Spectrum};
use crate::model::half_car::{Channel, Derivative, Dof};
use crate::model::iso2631_weighting::WeightedChannel;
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
    /// The derived outputs' FRF on the same grid (see [`crate::analysis::outputs::derived_frf`]).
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

/// What a [`Note`] is about, so that a caller can group the notes of several results.
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
pub enum NoteKind {
    /// The random road's realization leaves out the top of ISO 8608's band.
    RoadTruncated,
    /// A tire's dynamic load falls below −(static load): a real tire would leave the road
    /// (details in [`Analysis::tire_contact`]).
    TireLiftOff,
    /// The body still moves at the end of the bump's window.
    NotSettled,
    /// The seat's vibration holds shocks that its RMS underrates.
    Shocks,
    /// The random road's statistics are infinite: a mode in its band is undamped.
    Unbounded,
    /// The random road's realization cannot resolve a resonance narrower than the spacing of
    /// its harmonics.
    CoarseRealization,
    /// A mode is undamped: once excited it never decays.
    Undamped,
}

/// A note on a result: its kind and a sentence (lower case, no final full stop, so that it
/// can follow a prefix).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Note {
    /// What it is about.
    pub kind: NoteKind,
    /// The sentence.
    pub text: String,
}

impl std::fmt::Display for Note {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.text)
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
    /// A new analyzer (see [`keep_freed_memory`] for what it asks of the allocator).
    pub fn new() -> Self {
        keep_freed_memory();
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
            .map(|(&f, h)| crate::analysis::outputs::derived_frf(params, f, h))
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

/// Asks glibc's malloc to keep memory that results free, once per process.
///
/// A full recompute hands out about 1.5 MB of fresh vectors (the default record and FRF), and
/// the result before it, dropped, frees as much. glibc returns free memory at the top of its
/// heap to the system once more than its trim threshold lies there (128 KiB at first; once a
/// freed mmapped block has raised its mmap threshold to that block's size, up to 32 MiB, twice
/// that), so each recompute faulted its result's pages back in one by one: 14 % of its time
/// natively (perf, `fracride-cli bench`). Freeing one untouched 16 MiB block raises the
/// thresholds to 16 and 32 MiB. Elsewhere (other C libraries, wasm's allocator, which never
/// returns memory) there is nothing to do.
fn keep_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        static ONCE: std::sync::Once = std::sync::Once::new();
        ONCE.call_once(|| drop(std::hint::black_box(Vec::<u8>::with_capacity(16 << 20))));
    }
}

/// The notes on a result that its numbers alone do not say.
fn result_notes(
    params: &Params,
    response: &Response,
    contact: &TireContact,
    iso: &IsoComfort,
) -> Vec<Note> {
    let mut notes = Vec::new();
    for wheel in &contact.wheels {
        if let Some(t_s) = wheel.lift_off_t_s {
            notes.push(Note {
                kind: NoteKind::TireLiftOff,
                text: format!(
                    "the {} tire would leave the road at t = {:.2} s: its dynamic load falls to \
                     {:.0} N (at t = {:.2} s) against a static load of {:.0} N, which this \
                     linear model does not capture",
                    match wheel.wheel {
                        crate::model::half_car::Wheel::Front => "front",
                        crate::model::half_car::Wheel::Rear => "rear",
                    },
                    t_s,
                    wheel.lowest_n,
                    wheel.lowest_t_s,
                    wheel.static_n
                ),
            });
        }
    }
    if params.road_profile == RoadProfile::Bump {
        let bounce = response.series(Dof::Bounce, Derivative::Displacement);
        let peak = bounce.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let last_second = ((1.0 / params.dt_s).round() as usize).min(bounce.len());
        let tail = bounce[bounce.len() - last_second..]
            .iter()
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        if peak > 0.0 && tail > 0.05 * peak {
            notes.push(Note {
                kind: NoteKind::NotSettled,
                text: format!(
                "the body has not settled by t-end = {} s (its last second still moves {:.0} % \
                 of the peak bounce): lengthen the time window to see the whole transient",
                params.t_end_s,
                100.0 * tail / peak
            ),
            });
        }
    }
    let vertical = iso.channels[WeightedChannel::SeatVertical as usize];
    if vertical.shocks_matter(iso.interval_s.1 - iso.interval_s.0) {
        notes.push(Note {
            kind: NoteKind::Shocks,
            text: format!(
            "ISO 2631-1 §6.3.3: the seat's vertical vibration holds shocks (crest factor {:.1}, \
             MTVV/a_w {:.2}); judge it by MTVV and VDV as well as the RMS",
            vertical.crest_factor,
            vertical.mtvv / vertical.rms
        ),
        });
    }
    notes
}

/// The note on the undamped modes, if there are any: what ζ = 0 means for the response.
fn undamped_note(modes: &[Mode]) -> Option<Note> {
    let undamped: Vec<String> = modes
        .iter()
        .filter(|mode| mode.is_undamped())
        .map(|mode| format!("{} ({:.3} Hz)", mode_name(mode.dominant), mode.f_n_hz))
        .collect();
    let (last, rest) = undamped.split_last()?;
    let (names, is, decays) = if rest.is_empty() {
        (format!("the {last} mode"), "is", "it never decays")
    } else {
        let names = format!("the {} and {last} modes", rest.join(", "));
        (names, "are", "they never decay")
    };
    Some(Note {
        kind: NoteKind::Undamped,
        text: format!(
            "{names} {is} undamped (ζ = 0): once excited {decays}, and a road that drives \
             one at its frequency makes the response grow without bound"
        ),
    })
}
