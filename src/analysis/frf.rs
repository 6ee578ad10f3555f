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

    /// Short name, e.g. `zc/z01` (the CSV column is [`crate::analysis::csv::frf_name`]).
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

impl Frf {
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
fn golden_max(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> (f64, f64) {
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
