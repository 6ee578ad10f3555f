//! The viscous car a fractional car resembles most: each fractional Kelvin element
//! `k + h s^q` replaced by the spring and dashpot `k_eq + c_eq s` with the same complex
//! stiffness at a matching frequency, or closest to it over a band.
//!
//! At `s = iω` the springpot's stiffness is `h ω^q (cos(qπ/2) + i sin(qπ/2))`: part of it
//! stores energy (a spring), part dissipates it (a dashpot), and both parts change with `ω`.
//! A viscous damper's loss angle is 90° at every frequency; the springpot's is `qπ/2`. Matched
//! at `ω*`, `k_eq = k + h ω*^q cos(qπ/2)` and `c_eq = h ω*^(q−1) sin(qπ/2)`: the two cars are
//! the same at `ω*` (their FRFs agree there exactly) and differ elsewhere. The comparison the
//! "integer order" preset makes (α = β = 1 with the same h) changes the size of the damping
//! as well as its law, since h is in N·s^α/m; this one changes the law alone.

use crate::analysis::frequency::modes::natural_frequencies;
use crate::model::half_car::Dof;
use crate::model::iso2631_weighting::Weighting;
use crate::model::params::{ParamError, Params, ValidParams};
use num_complex::Complex64;
use std::f64::consts::{FRAC_PI_2, TAU};

/// Points of the least-squares fit over a band, spaced evenly in log f.
const FIT_POINTS: usize = 200;

/// Where the viscous car matches the fractional one.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Matching {
    /// At the road's excitation frequency `v/l` (the steady state is then identical).
    Excitation,
    /// At a given frequency, Hz.
    Frequency(f64),
    /// At the fractional car's body-bounce natural frequency.
    Bounce,
    /// Least squares of the complex stiffness over a band, Hz.
    Band {
        /// Lower end, Hz.
        from_hz: f64,
        /// Upper end, Hz.
        to_hz: f64,
        /// Each frequency weighted by `|Wk(iω)|²`, the ISO 2631 seat weighting, instead of
        /// equally.
        wk_weighted: bool,
    },
}

impl Matching {
    /// A short description for tables and JSON: `excitation v/l`, `bounce f_n`, `3 Hz`,
    /// `band 0.5–20 Hz, Wk-weighted`.
    pub fn label(&self) -> String {
        match self {
            Self::Excitation => "excitation v/l".to_owned(),
            Self::Bounce => "bounce natural frequency".to_owned(),
            Self::Frequency(f_hz) => format!("{f_hz} Hz"),
            Self::Band {
                from_hz,
                to_hz,
                wk_weighted,
            } => {
                let weight = if *wk_weighted { ", Wk-weighted" } else { "" };
                format!("least squares over {from_hz}–{to_hz} Hz{weight}")
            }
        }
    }
}

/// The viscous equivalent of one element.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct ElementEquivalent {
    /// The element's stable name: `front-suspension`, `rear-suspension`, `front-tire`,
    /// `rear-tire`.
    pub key: &'static str,
    /// The equivalent spring, N/m.
    pub k_eq_n_per_m: f64,
    /// The equivalent dashpot, N·s/m.
    pub c_eq_ns_per_m: f64,
}

/// The viscous car.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViscousEquivalent {
    /// The matching frequency, Hz (`None` for a band fit).
    pub match_hz: Option<f64>,
    /// Front suspension, rear suspension, front tire, rear tire.
    pub elements: [ElementEquivalent; 4],
    /// The car itself: α = β = 1, each k and h the equivalent spring and dashpot, every other
    /// parameter as in the fractional car.
    pub params: Params,
}

/// Why no equivalent can be formed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum EquivalentError {
    /// A matching frequency that is not positive and finite.
    #[error("matching frequency {0} Hz: valid range (0, 1e4] Hz")]
    BadFrequency(f64),
    /// A band that is empty or not inside (0, ∞).
    #[error("band {from_hz}:{to_hz} Hz: need 0 < F1 < F2 ≤ 1e4 Hz")]
    BadBand {
        /// Lower end, Hz.
        from_hz: f64,
        /// Upper end, Hz.
        to_hz: f64,
    },
    /// The fractional car has no bounce mode to match at.
    #[error("no body-bounce mode found to match at")]
    NoBounceMode,
    /// The equivalent car fails the model's checks (its wheel hop is beyond what dt samples).
    #[error("the viscous equivalent is not a valid car: {0}")]
    Params(#[from] ParamError),
}

/// The highest matching frequency accepted, Hz.
const MAX_MATCH_HZ: f64 = 1e4;

/// `(k_eq, c_eq)` of `k + h s^q` matched at `omega` (rad/s): the real part of its complex
/// stiffness and its imaginary part over `omega`.
pub fn matched_at(k: f64, h: f64, q: f64, omega: f64) -> (f64, f64) {
    // A dashpot is its own equivalent (cos(π/2) is not exactly 0 in floating point).
    if q == 1.0 {
        return (k, h);
    }
    let angle = q * FRAC_PI_2;
    (
        k + h * omega.powf(q) * angle.cos(),
        h * omega.powf(q - 1.0) * angle.sin(),
    )
}

/// `(k_eq, c_eq)` minimising `Σ w_j |k + h (iω_j)^q − k_eq − iω_j c_eq|²` over `omegas`: the
/// weighted mean of the real part, and `Σ w ω Im / Σ w ω²` (the two parts are independent).
pub fn fitted(k: f64, h: f64, q: f64, omegas: &[f64], weights: &[f64]) -> (f64, f64) {
    let (mut real, mut weight, mut imag, mut omega_sq) = (0.0, 0.0, 0.0, 0.0);
    for (&omega, &w) in omegas.iter().zip(weights) {
        let s = Complex64::new(0.0, omega);
        let stiffness = k + h * if q == 1.0 { s } else { s.powf(q) };
        real += w * stiffness.re;
        weight += w;
        imag += w * omega * stiffness.im;
        omega_sq += w * omega * omega;
    }
    (real / weight, imag / omega_sq)
}

/// The viscous equivalent of checked `params` under `matching`.
///
/// # Errors
/// A matching frequency or band outside its range, no bounce mode, or an equivalent car that
/// fails the model's checks.
pub fn viscous_equivalent(
    params: &ValidParams,
    matching: Matching,
) -> Result<ViscousEquivalent, EquivalentError> {
    let check = |f_hz: f64| {
        if f_hz.is_finite() && f_hz > 0.0 && f_hz <= MAX_MATCH_HZ {
            Ok(f_hz)
        } else {
            Err(EquivalentError::BadFrequency(f_hz))
        }
    };
    let elements = [
        (
            "front-suspension",
            params.k2_n_per_m,
            params.h2,
            params.alpha,
        ),
        (
            "rear-suspension",
            params.k4_n_per_m,
            params.h4,
            params.alpha,
        ),
        ("front-tire", params.k1_n_per_m, params.h1, params.beta),
        ("rear-tire", params.k3_n_per_m, params.h3, params.beta),
    ];
    let (match_hz, equivalents): (Option<f64>, Vec<(f64, f64)>) = match matching {
        Matching::Band {
            from_hz,
            to_hz,
            wk_weighted,
        } => {
            let valid = from_hz.is_finite()
                && to_hz.is_finite()
                && from_hz > 0.0
                && to_hz > from_hz
                && to_hz <= MAX_MATCH_HZ;
            if !valid {
                return Err(EquivalentError::BadBand { from_hz, to_hz });
            }
            let ratio = (to_hz / from_hz).ln() / (FIT_POINTS - 1) as f64;
            let omegas: Vec<f64> = (0..FIT_POINTS)
                .map(|j| TAU * from_hz * (ratio * j as f64).exp())
                .collect();
            let weights: Vec<f64> = omegas
                .iter()
                .map(|&omega| {
                    if wk_weighted {
                        Weighting::Wk.at(Complex64::new(0.0, omega)).norm_sqr()
                    } else {
                        1.0
                    }
                })
                .collect();
            let fits = elements
                .iter()
                .map(|&(_, k, h, q)| fitted(k, h, q, &omegas, &weights))
                .collect();
            (None, fits)
        }
        single => {
            let f_hz = match single {
                Matching::Excitation => check(params.excitation_hz())?,
                Matching::Frequency(f_hz) => check(f_hz)?,
                _ => natural_frequencies(params, &[])
                    .iter()
                    .find(|mode| mode.dominant == Dof::Bounce)
                    .map(|mode| mode.f_n_hz)
                    .ok_or(EquivalentError::NoBounceMode)?,
            };
            let omega = TAU * f_hz;
            let matched = elements
                .iter()
                .map(|&(_, k, h, q)| matched_at(k, h, q, omega))
                .collect();
            (Some(f_hz), matched)
        }
    };
    let elements: [ElementEquivalent; 4] = std::array::from_fn(|i| ElementEquivalent {
        key: elements[i].0,
        k_eq_n_per_m: equivalents[i].0,
        c_eq_ns_per_m: equivalents[i].1,
    });
    let [front, rear, front_tire, rear_tire] = elements;
    let viscous = Params {
        alpha: 1.0,
        beta: 1.0,
        k2_n_per_m: front.k_eq_n_per_m,
        h2: front.c_eq_ns_per_m,
        k4_n_per_m: rear.k_eq_n_per_m,
        h4: rear.c_eq_ns_per_m,
        k1_n_per_m: front_tire.k_eq_n_per_m,
        h1: front_tire.c_eq_ns_per_m,
        k3_n_per_m: rear_tire.k_eq_n_per_m,
        h3: rear_tire.c_eq_ns_per_m,
        ..**params
    };
    viscous.validate()?;
    Ok(ViscousEquivalent {
        match_hz,
        elements,
        params: viscous,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_match_reproduces_the_complex_stiffness_and_the_fit_of_a_dashpot_is_exact() {
        let (k, h, q, omega) = (22741.0, 3800.0, 0.5, 24.43);
        let (k_eq, c_eq) = matched_at(k, h, q, omega);
        let fractional = k + h * Complex64::new(0.0, omega).powf(q);
        let viscous = Complex64::new(k_eq, omega * c_eq);
        assert!((fractional - viscous).norm() < 1e-12 * fractional.norm());
        // A viscous element (q = 1) is its own equivalent, at any frequency and over any band.
        assert_eq!(matched_at(k, h, 1.0, 3.0), (k, h));
        let omegas = [1.0, 5.0, 30.0];
        let (k_fit, c_fit) = fitted(k, h, 1.0, &omegas, &[1.0, 2.0, 0.5]);
        assert!((k_fit - k).abs() < 1e-9 * k && (c_fit - h).abs() < 1e-9 * h);
    }
}
