//! Frequency response functions `H(ω) = M(iω)⁻¹F(ω)` (paper eq. 29) and their peaks.

use crate::model::half_car::{Dof, HalfCar, Wheel};
use crate::model::params::ValidParams;
use num_complex::Complex64;
use std::f64::consts::PI;

/// One FRF entry: a response degree of freedom per unit road input at one wheel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FrfEntry {
    /// The response.
    pub dof: Dof,
    /// The input.
    pub wheel: Wheel,
}

impl FrfEntry {
    /// The eight entries in the order of the FRF's columns: `zc/z01, zc/z02, theta/z01, …`.
    pub const ALL: [Self; 8] = {
        let mut all = [Self {
            dof: Dof::Bounce,
            wheel: Wheel::Front,
        }; 8];
        let dofs = Dof::ALL;
        let mut i = 0;
        while i < 8 {
            all[i] = Self {
                dof: dofs[i / 2],
                wheel: if i % 2 == 0 {
                    Wheel::Front
                } else {
                    Wheel::Rear
                },
            };
            i += 1;
        }
        all
    };

    /// Short name, e.g. `zc/z01` (the CSV column is [`crate::analysis::io::csv::frf_name`]).
    pub fn key(self) -> String {
        let input = match self.wheel {
            Wheel::Front => "z01",
            Wheel::Rear => "z02",
        };
        format!("{}/{input}", self.dof.key())
    }

    /// Unit of |H|: m/m (dimensionless) or rad/m for pitch.
    pub fn unit(self) -> &'static str {
        if self.dof == Dof::Pitch {
            "rad/m"
        } else {
            "m/m"
        }
    }
}

/// `H(ω)` on a frequency grid.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Frf {
    /// Frequencies, Hz.
    pub f_hz: Vec<f64>,
    /// `h[k][entry]` at `f_hz[k]`, entries in [`FrfEntry::ALL`] order.
    pub h: Vec<[Complex64; 8]>,
}

/// A local maximum of `|H|`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FrfPeak {
    /// Frequency of the maximum, Hz (refined between grid points).
    pub f_hz: f64,
    /// `|H|` there.
    pub amplitude: f64,
}

/// Why an FRF could not be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FrfError {
    /// The frequency grid is empty or not increasing and positive.
    #[error("frequency grid f-min = {f_min} Hz, f-max = {f_max} Hz, points = {points}: need 0 < f-min < f-max and 2 ≤ points ≤ 1000000")]
    InvalidGrid {
        /// Lowest frequency, Hz.
        f_min: f64,
        /// Highest frequency, Hz.
        f_max: f64,
        /// Number of points.
        points: usize,
    },
}

/// `points` frequencies spaced evenly in `log f` from `f_min` to `f_max`, Hz.
pub fn log_grid(f_min: f64, f_max: f64, points: usize) -> Result<Vec<f64>, FrfError> {
    let valid = f_min.is_finite()
        && f_max.is_finite()
        && f_min > 0.0
        && f_max > f_min
        && (2..=1_000_000).contains(&points);
    if !valid {
        return Err(FrfError::InvalidGrid {
            f_min,
            f_max,
            points,
        });
    }
    let ratio = (f_max / f_min).ln() / (points - 1) as f64;
    Ok((0..points)
        .map(|k| f_min * (ratio * k as f64).exp())
        .collect())
}

/// The default grid of the app and the CLI: 0.1–30 Hz, 2000 points.
pub const DEFAULT_F_MIN_HZ: f64 = 0.1;
/// Upper end of the default grid, Hz.
pub const DEFAULT_F_MAX_HZ: f64 = 30.0;
/// Points of the default grid.
pub const DEFAULT_POINTS: usize = 2000;

/// All eight entries of `H` at one frequency.
pub fn frf_at(car: &HalfCar, f_hz: f64) -> [Complex64; 8] {
    let s = Complex64::new(0.0, 2.0 * PI * f_hz);
    let [front, rear] = car.transfer(s);
    std::array::from_fn(|i| {
        if i % 2 == 0 {
            front[i / 2]
        } else {
            rear[i / 2]
        }
    })
}

/// `H(ω)` of checked `params` at the frequencies `f_hz` (paper eqs. 17–26 at `s = iω`).
pub fn frf(params: &ValidParams, f_hz: &[f64]) -> Frf {
    let car = HalfCar::new(params);
    Frf {
        f_hz: f_hz.to_vec(),
        h: f_hz.iter().map(|&f| frf_at(&car, f)).collect(),
    }
}

/// [`frf`] on `grid` with every entry's peaks, and with frequencies added where the grid is
/// too coarse for a peak: a resonance narrower than the grid's spacing would be drawn far
/// below its height. Each peak (refined on the exact `|H|`, see [`Frf::peaks`]) whose grid
/// value is below 99 % of it gets the peak frequency itself, a ladder of points approaching
/// it geometrically from both sides from the grid's spacing down to an eighth of its
/// half-power width, and points every quarter width across ±2 widths, so that the drawn
/// curve reaches the peak and shows its shape. The peaks are those of the grid given.
pub fn frf_with_peaks(params: &ValidParams, grid: &[f64]) -> (Frf, Vec<Vec<FrfPeak>>) {
    let car = HalfCar::new(params);
    let mut result = frf(params, grid);
    let peaks: Vec<Vec<FrfPeak>> = (0..8).map(|entry| result.peaks(&car, entry)).collect();
    let mut added: Vec<f64> = Vec::new();
    for (entry, entry_peaks) in peaks.iter().enumerate() {
        for peak in entry_peaks {
            added.extend(result.points_resolving(entry, peak));
        }
    }
    added.retain(|f| f.is_finite() && *f > grid[0] && *f < grid[grid.len() - 1]);
    if !added.is_empty() {
        added.sort_by(f64::total_cmp);
        added.dedup();
        let mut merged: Vec<(f64, [Complex64; 8])> =
            result.f_hz.into_iter().zip(result.h).collect();
        // Next to an all but undamped root the system matrix is singular to rounding; an
        // added point there says nothing the grid does not, so it is left out.
        merged.extend(
            added
                .into_iter()
                .map(|f| (f, frf_at(&car, f)))
                .filter(|(_, h)| h.iter().all(|h| h.is_finite())),
        );
        merged.sort_by(|x, y| x.0.total_cmp(&y.0));
        merged.dedup_by(|x, kept| x.0 == kept.0);
        let (f_hz, h) = merged.into_iter().unzip();
        result = Frf { f_hz, h };
    }
    (result, peaks)
}

/// The most points [`frf_with_peaks`] adds for one peak.
const MAX_POINTS_PER_PEAK: usize = 120;

impl Frf {
    /// The frequencies that resolve `peak` of `entry` (see [`frf_with_peaks`]); none when the
    /// grid already draws it within 1 %.
    fn points_resolving(&self, entry: usize, peak: &FrfPeak) -> Vec<f64> {
        let nearest = self.f_hz.partition_point(|&f| f < peak.f_hz);
        let neighbours = [nearest.saturating_sub(1), nearest.min(self.f_hz.len() - 1)];
        let Some(&closest) = neighbours
            .iter()
            .max_by(|&&a, &&b| self.h[a][entry].norm().total_cmp(&self.h[b][entry].norm()))
        else {
            return Vec::new();
        };
        let drawn = self.h[closest][entry].norm();
        if drawn >= 0.99 * peak.amplitude || peak.amplitude <= 0.0 {
            return Vec::new();
        }
        // A resonance near its peak is a Lorentzian in ln f: |H|/|H|max = w/sqrt(δ² + w²) at a
        // distance δ, which gives its half-power half-width w from the grid's point.
        let ratio = drawn / peak.amplitude;
        let distance = (self.f_hz[closest] / peak.f_hz).ln().abs();
        let width = (distance * ratio / (1.0 - ratio * ratio).sqrt()).max(1e-12);
        let spacing = if self.f_hz.len() > 1 {
            (self.f_hz[self.f_hz.len() - 1] / self.f_hz[0]).ln() / (self.f_hz.len() - 1) as f64
        } else {
            distance
        };
        let mut points = vec![peak.f_hz];
        let mut offset = spacing;
        while offset > width / 8.0 && points.len() < MAX_POINTS_PER_PEAK / 2 {
            points.push(peak.f_hz * offset.exp());
            points.push(peak.f_hz * (-offset).exp());
            offset *= 0.5;
        }
        for quarter in 1..=8 {
            let offset = 0.25 * width * quarter as f64;
            points.push(peak.f_hz * offset.exp());
            points.push(peak.f_hz * (-offset).exp());
        }
        points
    }

    /// `|H|` of one entry over the grid.
    pub fn amplitude(&self, entry: usize) -> Vec<f64> {
        self.h.iter().map(|row| row[entry].norm()).collect()
    }

    /// The local maxima of `|H_entry|` on the grid, each refined by golden-section search on
    /// the exact `|H(f)|` between its neighbours; strongest first.
    pub fn peaks(&self, car: &HalfCar, entry: usize) -> Vec<FrfPeak> {
        // |H|² has the same maxima as |H| and needs no square root (this runs on every
        // recompute, for all eight entries).
        let power: Vec<f64> = self.h.iter().map(|row| row[entry].norm_sqr()).collect();
        let mut peaks: Vec<FrfPeak> = (1..power.len().saturating_sub(1))
            .filter(|&k| power[k] > power[k - 1] && power[k] >= power[k + 1])
            .map(|k| {
                let objective = |f: f64| frf_at(car, f)[entry].norm_sqr();
                let (f_hz, value) = golden_max(objective, self.f_hz[k - 1], self.f_hz[k + 1]);
                FrfPeak {
                    f_hz,
                    amplitude: value.sqrt(),
                }
            })
            .collect();
        peaks.sort_by(|x, y| y.amplitude.total_cmp(&x.amplitude));
        peaks
    }
}

/// Maximises a unimodal `f` on `[lo, hi]` by golden-section search (to 1e−9 relative in the
/// abscissa, far below the 4 digits a peak frequency is shown with).
pub(crate) fn golden_max(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> (f64, f64) {
    let ratio = (5.0_f64.sqrt() - 1.0) / 2.0;
    let mut x1 = hi - ratio * (hi - lo);
    let mut x2 = lo + ratio * (hi - lo);
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..200 {
        if hi - lo <= 1e-9 * hi {
            break;
        }
        if f1 < f2 {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + ratio * (hi - lo);
            f2 = f(x2);
        } else {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - ratio * (hi - lo);
            f1 = f(x1);
        }
    }
    if f1 > f2 {
        (x1, f1)
    } else {
        (x2, f2)
    }
}
