//! Random road profiles after ISO 8608:2016: the displacement power spectral density of a
//! road class, and a seeded realization by harmonic superposition.
//!
//! `Gd(n) = Gd(n0) (n/n0)^{−w}` with `n0 = 0.1` cycles/m and waviness `w = 2`, over the
//! standard's band `0.011 ≤ n ≤ 2.83` cycles/m. The realization is
//! `h(x) = Σ_k A_k cos(2π n_k x + φ_k)` with `A_k = sqrt(2 Gd(n_k) Δn_k)` on log-spaced
//! bands, so that its mean square `Σ A_k²/2` is the band's integral of `Gd`.

use crate::model::params::{Params, RoadClass};
use std::f64::consts::TAU;

/// Reference spatial frequency `n0`, cycles/m.
pub const N0_CYCLES_PER_M: f64 = 0.1;
/// Waviness `w` of the fitted PSD.
pub const WAVINESS: f64 = 2.0;
/// The standard's band of spatial frequencies, cycles/m (wavelengths 91 m to 0.35 m).
pub const BAND_CYCLES_PER_M: (f64, f64) = (0.011, 2.83);
/// Harmonics of a realization, log-spaced over the band (about 1.2 % apart): enough that a
/// long record's RMS values are within 1 % of the exact statistics (tested).
pub const HARMONICS: usize = 200;

/// The displacement PSD `Gd(n)` of a class at spatial frequency `n` (cycles/m), m³.
pub fn displacement_psd_m3(class: RoadClass, n_cycles_per_m: f64) -> f64 {
    // w = 2 by the standard: the power by multiplication, not `powf`, which is a tenth of the
    // random-road statistics' time.
    const _: () = assert!(WAVINESS == 2.0);
    let ratio = N0_CYCLES_PER_M / n_cycles_per_m;
    class.mean_gd_m3() * ratio * ratio
}

/// The RMS height of a class over a band of spatial frequencies, `sqrt(∫ Gd dn)`, m (closed
/// form for `w = 2`: `Gd(n0) n0² (1/n_lo − 1/n_hi)`).
pub fn band_rms_m(class: RoadClass, band: (f64, f64)) -> f64 {
    (class.mean_gd_m3() * N0_CYCLES_PER_M.powi(2) * (1.0 / band.0 - 1.0 / band.1)).sqrt()
}

/// One harmonic of the road: `amplitude cos(2π n x + phase)`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Harmonic {
    /// Spatial frequency n, cycles/m.
    pub n_cycles_per_m: f64,
    /// Amplitude, m.
    pub amplitude_m: f64,
    /// Phase, rad.
    pub phase_rad: f64,
}

/// A seeded realization of a random road.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RandomRoad {
    /// The harmonics, by increasing frequency.
    pub harmonics: Vec<Harmonic>,
    /// The band realized, cycles/m: the standard's, cut at the top where the sampling
    /// interval cannot resolve the road at this speed.
    pub band_cycles_per_m: (f64, f64),
    /// The part of the standard's band left out, if any, as a message.
    pub truncation: Option<String>,
}

impl RandomRoad {
    /// The realization of `params`' class and seed with [`HARMONICS`] harmonics; its top
    /// frequency is held to `v n ≤ 1/(4 dt)`, four samples per period.
    pub fn new(params: &Params) -> Self {
        Self::with_harmonics(params, HARMONICS)
    }

    /// The same with `count` harmonics.
    pub fn with_harmonics(params: &Params, count: usize) -> Self {
        let v = params.speed_mps();
        let resolvable = 1.0 / (4.0 * params.dt_s * v);
        let (low, standard_high) = BAND_CYCLES_PER_M;
        let high = standard_high.min(resolvable).max(low * 1.0001);
        let truncation = (high < standard_high).then(|| {
            format!(
                "the realization stops at n = {high:.2} cycles/m ({:.1} Hz at this speed): \
                 dt = {} s cannot resolve the rest of ISO 8608's band up to {standard_high} \
                 cycles/m; the exact statistics include all of it",
                high * v,
                params.dt_s
            )
        });
        let mut random = SplitMix64::new(params.road_seed.max(0.0) as u64);
        let ratio = (high / low).powf(1.0 / count.max(1) as f64);
        let harmonics = (0..count)
            .map(|k| {
                let from = low * ratio.powi(k as i32);
                let to = from * ratio;
                let n = (from * to).sqrt();
                Harmonic {
                    n_cycles_per_m: n,
                    amplitude_m: (2.0 * displacement_psd_m3(params.road_class, n) * (to - from))
                        .sqrt(),
                    phase_rad: TAU * random.next_unit(),
                }
            })
            .collect();
        Self {
            harmonics,
            band_cycles_per_m: (low, high),
            truncation,
        }
    }

    /// The road height at position `x_m`, m.
    pub fn height_m(&self, x_m: f64) -> f64 {
        self.harmonics
            .iter()
            .map(|h| h.amplitude_m * (TAU * h.n_cycles_per_m * x_m + h.phase_rad).cos())
            .sum()
    }
}

/// SplitMix64 (Steele, Lea & Flood 2014): a tiny generator whose stream is fixed forever, so
/// that a seed in a shared link gives the same road in every version (and the same example
/// data: `analysis::fit::examples`).
pub(crate) struct SplitMix64(u64);

impl SplitMix64 {
    pub(crate) fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// A uniform number in [0, 1).
    pub(crate) fn next_unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn class_c_matches_the_standard() {
        // ISO 8608 Table 1: class C, Gd(n0) = 256e-6 m³ (range 128–512e-6).
        assert_eq!(RoadClass::C.mean_gd_m3(), 256e-6);
        assert_eq!(RoadClass::C.gd_range_m3(), (128e-6, 512e-6));
        assert!((displacement_psd_m3(RoadClass::C, 1.0) - 2.56e-6).abs() < 1e-18);
    }

    #[test]
    fn realization_mean_square_is_the_band_integral() {
        let params = Params {
            road_profile: crate::model::params::RoadProfile::Random,
            dt_s: 1e-3,
            speed_kmh: 36.0,
            ..Params::default()
        };
        let road = RandomRoad::new(&params);
        assert!(road.truncation.is_none());
        let mean_square: f64 = road
            .harmonics
            .iter()
            .map(|h| h.amplitude_m.powi(2) / 2.0)
            .sum();
        let exact = band_rms_m(params.road_class, BAND_CYCLES_PER_M).powi(2);
        // For w = 2, Gd at each band's geometric centre times its width is the band's exact
        // integral c (1/n_from − 1/n_to): the sum is exact up to rounding, for any count.
        assert!(
            (mean_square / exact - 1.0).abs() < 1e-12,
            "{mean_square} {exact}"
        );
        // The same seed gives the same road; another seed another.
        assert_eq!(road, RandomRoad::new(&params));
        let other = RandomRoad::new(&Params {
            road_seed: 2.0,
            ..params
        });
        assert_ne!(road.harmonics[0].phase_rad, other.harmonics[0].phase_rad);
    }
}
