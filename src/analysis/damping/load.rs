//! Load robustness: how the ride changes as the car is loaded, for the car as it is, for its
//! viscous equivalent and for the same car with integer-order suspensions.
//!
//! The fractional (CRONE) suspension's claim is that a damper `h s^α` keeps the damping ratio
//! when the mass changes: for a mass on such an element alone the roots' angle is
//! `π/(2−α)` whatever the mass (see [`crate::analysis::damping::sdof`]). A real car also has springs,
//! which dominate at its bounce frequency when `k ≫ h ω^α`; a load sweep says how much of the
//! claim is left. Each payload loads the body as [`Params::loaded_body`] says, and each model
//! is loaded the same way:
//!
//! - **fractional**: the current car;
//! - **viscous equivalent**: α = β = 1 with every element's spring and dashpot matched at the
//!   *unloaded* car's bounce natural frequency ([`viscous_equivalent`] with
//!   [`Matching::Bounce`]), so that the comparison is of the damper law, not of its size;
//! - **integer order**: the current car with α = 1 and the same coefficients h2, h4 (now in
//!   N·s/m): what the car would be if its orders were simply rounded up.

use crate::analysis::damping::equivalent::{viscous_equivalent, EquivalentError, Matching};
use crate::analysis::frequency::frf::{frf_at, golden_max};
use crate::analysis::frequency::modes::{car_modes, Mode};
use crate::model::half_car::{Dof, HalfCar};
use crate::model::params::{InRangeParams, ParamError, Params, RoadProfile, ValidParams};
use crate::numerics::nilt::{Nilt, NiltGrid};
use num_complex::Complex64;
use rustfft::FftPlanner;

/// The three suspensions compared under load.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum LoadModel {
    /// The current car.
    Fractional,
    /// Its viscous equivalent, matched at the unloaded bounce frequency.
    ViscousEquivalent,
    /// The current car with α = 1 and the same h.
    IntegerOrder,
}

impl LoadModel {
    /// Every model, in the order of the tables and the CSV.
    pub const ALL: [Self; 3] = [
        Self::Fractional,
        Self::ViscousEquivalent,
        Self::IntegerOrder,
    ];

    /// The stable name of the CSV's `model` column.
    pub fn key(self) -> &'static str {
        match self {
            Self::Fractional => "fractional",
            Self::ViscousEquivalent => "viscous-equivalent",
            Self::IntegerOrder => "integer-order",
        }
    }

    /// What the model is, in words.
    pub fn label(self) -> &'static str {
        match self {
            Self::Fractional => "this car (fractional)",
            Self::ViscousEquivalent => "viscous equivalent (matched unloaded at the bounce f_n)",
            Self::IntegerOrder => "integer order (α = 1, the same h)",
        }
    }
}

/// The ride at one payload.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LoadPoint {
    /// The payload, kg.
    pub payload_kg: f64,
    /// The bounce mode's damping ratio (`None` when no root is dominated by bounce).
    pub bounce_zeta: Option<f64>,
    /// The bounce mode's undamped natural frequency `|s|/2π`, Hz.
    pub bounce_fn_hz: Option<f64>,
    /// The pitch mode's damping ratio.
    pub pitch_zeta: Option<f64>,
    /// The pitch mode's undamped natural frequency, Hz.
    pub pitch_fn_hz: Option<f64>,
    /// The peak of `|zc/z01|` around the bounce frequency (front-wheel input, m/m).
    pub bounce_peak: Option<f64>,
    /// The body's largest displacement over the current bump divided by the bump's height,
    /// `max |zc| / |h|` (1: the body rises as high as the bump).
    pub bump_overshoot: Option<f64>,
}

/// One model's sweep over the payloads.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LoadCurve {
    /// Which model.
    pub model: LoadModel,
    /// The unloaded car of that model (payload as given, its value replaced at each point).
    pub car: Params,
    /// One point per payload, in the order given.
    pub points: Vec<LoadPoint>,
}

/// Why a load sweep cannot be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LoadError {
    /// A payload or the base car fails the parameter checks.
    #[error(transparent)]
    Params(#[from] ParamError),
    /// The viscous equivalent cannot be formed.
    #[error(transparent)]
    Equivalent(#[from] EquivalentError),
    /// No payloads were given.
    #[error("the payload range is empty; give at least one payload")]
    NoPayloads,
}

/// The three models' sweeps over `payloads` (kg, each within the payload's valid range) of
/// the car `params` (its own payload is replaced by each one in turn; the payload position
/// stays).
///
/// # Errors
/// An empty or invalid payload, or no viscous equivalent of the unloaded car.
pub fn load_sweep(params: &InRangeParams, payloads: &[f64]) -> Result<Vec<LoadCurve>, LoadError> {
    if payloads.is_empty() {
        return Err(LoadError::NoPayloads);
    }
    for &payload in payloads {
        let mut loaded: Params = **params;
        loaded.payload_kg = payload;
        loaded.check_ranges()?;
    }
    model_cars(params)?
        .into_iter()
        .map(|(model, car)| {
            let points = payloads
                .iter()
                .map(|&payload| load_point(&car, payload))
                .collect();
            Ok(LoadCurve { model, car, points })
        })
        .collect()
}

/// The unloaded car of each model.
fn model_cars(params: &InRangeParams) -> Result<Vec<(LoadModel, Params)>, LoadError> {
    let unloaded = Params {
        payload_kg: 0.0,
        ..**params
    };
    // The equivalent's matching needs only the modes; a time window the car's own dt cannot
    // sample must not stop it, so it is matched with the finest sampling the checks accept.
    let matched = viscous_equivalent(&sampled_finely(&unloaded)?, Matching::Bounce)?;
    let with_payload = |car: Params| Params {
        payload_kg: params.payload_kg,
        ..car
    };
    Ok(vec![
        (LoadModel::Fractional, **params),
        (LoadModel::ViscousEquivalent, with_payload(matched.params)),
        (
            LoadModel::IntegerOrder,
            Params {
                alpha: 1.0,
                ..**params
            },
        ),
    ])
}

/// `params` with a window and sampling that every check accepts (only the frequency-domain
/// results are used).
fn sampled_finely(params: &Params) -> Result<ValidParams, ParamError> {
    Params {
        t_end_s: 1.0,
        dt_s: 1e-4,
        road_profile: RoadProfile::Sine,
        ..*params
    }
    .validate()
}

/// The ride of `car` (its other parameters as given) carrying `payload`.
fn load_point(car: &Params, payload: f64) -> LoadPoint {
    let loaded = Params {
        payload_kg: payload,
        ..*car
    };
    let half_car = HalfCar::new(&loaded);
    let modes = car_modes(&half_car);
    let mode = |dof: Dof| modes.iter().find(|mode| mode.dominant == dof);
    let bounce = mode(Dof::Bounce);
    let pitch = mode(Dof::Pitch);
    LoadPoint {
        payload_kg: payload,
        bounce_zeta: bounce.map(|m| m.zeta),
        bounce_fn_hz: bounce.map(|m| m.f_n_hz),
        pitch_zeta: pitch.map(|m| m.zeta),
        pitch_fn_hz: pitch.map(|m| m.f_n_hz),
        bounce_peak: bounce.map(|m| bounce_peak(&half_car, m)),
        bump_overshoot: bounce.and_then(|m| bump_overshoot(&half_car, &loaded, m)),
    }
}

/// Points of the scan for the bounce peak, evenly in log f over [f_d/2, 2 f_d].
const PEAK_SCAN_POINTS: usize = 48;

/// The largest `|zc/z01|` near the bounce mode: a scan over an octave either side of its
/// damped frequency, refined by golden-section search between the best point's neighbours.
fn bounce_peak(car: &HalfCar, bounce: &Mode) -> f64 {
    let entry = 0; // zc/z01 (FrfEntry::ALL)
    let gain = |f: f64| frf_at(car, f)[entry].norm();
    let (low, high) = (0.5 * bounce.f_d_hz, 2.0 * bounce.f_d_hz);
    let ratio = (high / low).ln() / (PEAK_SCAN_POINTS - 1) as f64;
    let grid: Vec<f64> = (0..PEAK_SCAN_POINTS)
        .map(|k| low * (ratio * k as f64).exp())
        .collect();
    let values: Vec<f64> = grid.iter().map(|&f| gain(f)).collect();
    let best = (0..grid.len())
        .max_by(|&i, &j| values[i].total_cmp(&values[j]))
        .unwrap_or(0);
    if best == 0 || best == grid.len() - 1 {
        // A peak at the scan's edge: the curve is monotonic there (an overdamped bounce).
        return values[best];
    }
    golden_max(gain, grid[best - 1], grid[best + 1]).1
}

/// Bounce periods simulated after the rear wheel has left the bump.
const SETTLING_PERIODS: f64 = 3.0;

/// The sampling interval of the bump response, s: a sampled peak of a bounce near 1 Hz lies
/// within about (2π f dt)²/8 ≈ 5e−4 of the true one.
const BUMP_DT_S: f64 = 0.01;

/// `max |zc| / |h|` of `car` over its bump (the current bump height and length, at its
/// speed), until [`SETTLING_PERIODS`] bounce periods after the rear wheel has crossed it;
/// `None` for a flat bump.
///
/// Only `zc` is needed, so it is inverted alone: `Zc(s) = U(s) [H_f(s) (1 − e^{−sT}) +
/// H_r(s) (e^{−sτ} − e^{−s(τ+T)})]` with `U` the raised cosine's transform, `T = L_b/v`,
/// `τ = (a+b)/v`, by the FFT-based inversion (the full response solver, which the tests
/// compare it with, inverts every channel).
fn bump_overshoot(car: &HalfCar, params: &Params, bounce: &Mode) -> Option<f64> {
    if params.bump_height_m == 0.0 {
        return None;
    }
    let duration = params.bump_duration_s();
    let delay = params.rear_delay_s();
    let settle = (SETTLING_PERIODS / bounce.f_n_hz.max(0.1)).min(20.0);
    let t_end = delay + duration + settle;
    let grid = NiltGrid::covering(t_end, BUMP_DT_S, 1e-10);
    let mut nilt = Nilt::new(grid, &mut FftPlanner::new());
    let omega = std::f64::consts::TAU / duration;
    let w2 = omega * omega;
    let mut samples: Vec<Complex64> = (0..grid.sample_count())
        .map(|n| {
            let s = grid.node(n);
            let shape = 0.5 * w2 / (s * (s * s + w2));
            let [front, rear] = car.transfer(s);
            let leave = (-s * duration).exp();
            let reach = (-s * delay).exp();
            shape
                * (front[Dof::Bounce as usize] * (1.0 - leave)
                    + rear[Dof::Bounce as usize] * reach * (1.0 - leave))
        })
        .collect();
    let steps = (t_end / BUMP_DT_S).round() as usize;
    let zc = nilt.invert(&mut samples, steps + 1).values;
    let peak = zc.iter().fold(0.0_f64, |peak, z| peak.max(z.abs()));
    peak.is_finite().then_some(peak)
}

/// The relative change of the bounce damping ratio over a curve, `(max − min) / ζ(first)`.
pub fn bounce_zeta_change(curve: &LoadCurve) -> Option<f64> {
    let zetas: Vec<f64> = curve.points.iter().filter_map(|p| p.bounce_zeta).collect();
    let first = *zetas.first()?;
    let (low, high) = zetas
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &z| {
            (lo.min(z), hi.max(z))
        });
    (zetas.len() == curve.points.len() && first > 0.0).then(|| (high - low) / first)
}

/// One line that says what the numbers say: how much the bounce ζ changes over the payloads
/// with this suspension and with its viscous equivalent.
pub fn verdict(curves: &[LoadCurve]) -> String {
    let find = |model: LoadModel| curves.iter().find(|curve| curve.model == model);
    let (Some(fractional), Some(viscous)) = (
        find(LoadModel::Fractional),
        find(LoadModel::ViscousEquivalent),
    ) else {
        return "no comparison: a model is missing".to_owned();
    };
    let range = match (fractional.points.first(), fractional.points.last()) {
        (Some(first), Some(last)) => format!(
            "{}–{} kg",
            round_kg(first.payload_kg),
            round_kg(last.payload_kg)
        ),
        _ => return "no payloads".to_owned(),
    };
    match (bounce_zeta_change(fractional), bounce_zeta_change(viscous)) {
        (Some(own), Some(other)) => {
            let comparison = if own < 0.8 * other {
                "the fractional suspension keeps its damping better"
            } else if other < 0.8 * own {
                "the viscous equivalent keeps its damping better"
            } else {
                "hardly a difference: the springs set the bounce here"
            };
            format!(
                "over {range} the bounce ζ changes by {} with this fractional suspension, by {} \
                 with its viscous equivalent: {comparison}",
                percent(own),
                percent(other)
            )
        }
        _ => format!("over {range} a bounce mode is missing at some payload; no verdict"),
    }
}

fn round_kg(value: f64) -> String {
    format!("{}", value.round())
}

fn percent(ratio: f64) -> String {
    let value = 100.0 * ratio;
    if value < 10.0 {
        format!("{value:.1} %")
    } else {
        format!("{value:.0} %")
    }
}

/// The header of a load sweep's table ([`load_table`]).
pub const LOAD_TABLE_HEADER: &str =
    "payload_kg,bounce_zeta,bounce_fn_hz,pitch_zeta,pitch_fn_hz,bounce_peak,bump_overshoot,model";

/// The curves as a CSV table: [`LOAD_TABLE_HEADER`], then a row per payload and model (the
/// models in the order given), an empty cell where a quantity has no value.
pub fn load_table<'a>(curves: impl IntoIterator<Item = &'a LoadCurve>) -> String {
    let cell = |value: Option<f64>| value.map_or_else(String::new, |v| v.to_string());
    let mut text = format!("{LOAD_TABLE_HEADER}\n");
    for curve in curves {
        for p in &curve.points {
            text.push_str(&format!(
                "{},{},{},{},{},{},{},{}\n",
                p.payload_kg,
                cell(p.bounce_zeta),
                cell(p.bounce_fn_hz),
                cell(p.pitch_zeta),
                cell(p.pitch_fn_hz),
                cell(p.bounce_peak),
                cell(p.bump_overshoot),
                curve.model.key(),
            ));
        }
    }
    text
}
