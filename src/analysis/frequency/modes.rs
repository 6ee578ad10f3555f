//! Complex natural frequencies: the roots of `det M(s) = 0` on the principal sheet of
//! `s^α`, `s^β` (|arg s| < π), found by Newton's method in complex `s`.
//!
//! `d/ds det M = det M · tr(M⁻¹ M′)` (Jacobi's formula) gives the exact Newton step
//! `s ← s − 1/tr(M⁻¹M′)`. Seeds come from the undamped modes of `(Mass, K0)` and from the FRF
//! peaks; each root is labelled by the degree of freedom that holds most of the mode's
//! kinetic energy `m_i |φ_i|²`.

use crate::model::half_car::{Dof, HalfCar};
use crate::model::params::{ParamError, ParamId, Params, ValidParams};
use nalgebra::{Matrix4, SymmetricEigen, Vector4};
use num_complex::Complex64;
use std::f64::consts::PI;

/// One complex natural frequency.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Mode {
    /// The root `s` (upper half plane), 1/s.
    pub s: [f64; 2],
    /// Damped frequency `Im s / 2π`, Hz.
    pub f_d_hz: f64,
    /// Undamped frequency `|s| / 2π`, Hz.
    pub f_n_hz: f64,
    /// Damping ratio `−Re s / |s|`.
    pub zeta: f64,
    /// The mode shape `φ` (null vector of `M(s)`), normalised to unit largest entry,
    /// as `[re, im]` per degree of freedom.
    pub shape: [[f64; 2]; 4],
    /// The degree of freedom with the largest kinetic-energy share.
    #[serde(serialize_with = "serialize_dof", deserialize_with = "deserialize_dof")]
    pub dominant: Dof,
}

/// The dominant degree of freedom by its mode's name (as the JSON of `modes` shows it).
fn serialize_dof<S: serde::Serializer>(dof: &Dof, serializer: S) -> Result<S::Ok, S::Error> {
    serializer.serialize_str(mode_name(*dof))
}

/// The inverse of [`serialize_dof`].
fn deserialize_dof<'de, D: serde::Deserializer<'de>>(deserializer: D) -> Result<Dof, D::Error> {
    let name = <std::borrow::Cow<'de, str> as serde::Deserialize>::deserialize(deserializer)?;
    Dof::ALL
        .into_iter()
        .find(|&dof| mode_name(dof) == name)
        .ok_or_else(|| serde::de::Error::custom(format!("no mode is named {name:?}")))
}

/// The usual name of the mode dominated by `dof`.
pub fn mode_name(dof: Dof) -> &'static str {
    match dof {
        Dof::Bounce => "bounce",
        Dof::Pitch => "pitch",
        Dof::FrontAxle => "front wheel hop",
        Dof::RearAxle => "rear wheel hop",
    }
}

/// A mode whose damping ratio is below this in size is undamped: its root is on the imaginary
/// axis to within rounding. The transfer near it is formed to about `ε/ζ` relative, so below
/// `1e−9` no digit of a quantity that grows as `1/ζ` (a mean square, a decay time) could be
/// trusted.
pub const UNDAMPED_ZETA: f64 = 1e-9;

impl Mode {
    /// The root as a complex number.
    pub fn root(&self) -> Complex64 {
        Complex64::new(self.s[0], self.s[1])
    }

    /// Whether the mode is undamped: `|ζ|` below [`UNDAMPED_ZETA`].
    pub fn is_undamped(&self) -> bool {
        self.zeta.abs() < UNDAMPED_ZETA
    }
}

/// Undamped natural frequencies of `Mass x'' + K0 x = 0`, rad/s, ascending.
pub fn undamped_omegas(car: &HalfCar) -> [f64; 4] {
    let inv_sqrt = car.mass.map(|m| 1.0 / m.sqrt());
    let scaled = Matrix4::from_fn(|i, j| car.k0[(i, j)] * inv_sqrt[i] * inv_sqrt[j]);
    let mut omegas: Vec<f64> = SymmetricEigen::new(scaled)
        .eigenvalues
        .iter()
        .map(|&lambda| lambda.max(0.0).sqrt())
        .collect();
    omegas.sort_by(f64::total_cmp);
    [omegas[0], omegas[1], omegas[2], omegas[3]]
}

/// Newton's method on `det M(s) / Π (s − r_k)` from `seed`, deflated by the roots `known`
/// so that two seeds cannot settle on the same root (the two wheel-hop roots lie close
/// together); `None` if it does not converge on the principal sheet's upper half.
pub fn refine_root(car: &HalfCar, seed: Complex64, known: &[Complex64]) -> Option<Complex64> {
    let mut s = seed;
    for _ in 0..100 {
        let m = car.dynamic_stiffness(s);
        let inverse = m.try_inverse()?;
        let trace = (inverse * car.dynamic_stiffness_derivative(s)).trace()
            - known.iter().map(|r| 1.0 / (s - r)).sum::<Complex64>();
        let step = 1.0 / trace;
        if !step.is_finite() {
            return None;
        }
        // Damp long steps so that an iterate cannot jump across the branch cut.
        let limit = 0.5 * s.norm().max(1e-3);
        let step = if step.norm() > limit {
            step * (limit / step.norm())
        } else {
            step
        };
        s -= step;
        if s.im <= 0.0 || !s.is_finite() {
            return None;
        }
        if step.norm() <= 1e-13 * s.norm() {
            return Some(s);
        }
    }
    None
}

/// The null vector of `M(root)`, by one inverse-iteration step from a slightly shifted `s`.
fn mode_shape(car: &HalfCar, root: Complex64) -> Vector4<Complex64> {
    let shifted = root * (1.0 + 1e-9);
    let start = Vector4::from_element(Complex64::new(1.0, 0.0));
    let v = car
        .dynamic_stiffness(shifted)
        .lu()
        .solve(&start)
        .unwrap_or(start);
    let largest = v.iter().fold(Complex64::new(0.0, 0.0), |best, &x| {
        if x.norm() > best.norm() {
            x
        } else {
            best
        }
    });
    if largest.norm() > 0.0 {
        v / largest
    } else {
        v
    }
}

/// The roots of `det M(s)` of checked `params` in the upper half plane, ascending in damped
/// frequency, from the undamped modes and the extra `seeds_hz` (e.g. FRF peak frequencies).
pub fn natural_frequencies(params: &ValidParams, seeds_hz: &[f64]) -> Vec<Mode> {
    let car = HalfCar::new(params);
    let extra: Vec<Complex64> = seeds_hz
        .iter()
        .map(|&f| Complex64::new(-0.1 * 2.0 * PI * f, 2.0 * PI * f))
        .collect();
    modes_of(&car, roots_from(&car, &extra))
}

/// The roots of `det M(s)` of `car` in the upper half plane with their modes, ascending in
/// damped frequency, from the undamped modes' seeds alone.
pub fn car_modes(car: &HalfCar) -> Vec<Mode> {
    modes_of(car, roots_from(car, &[]))
}

/// The roots at one value of a root locus.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct LocusPoint {
    /// The varied parameter's value.
    pub value: f64,
    /// The roots there, ascending in damped frequency.
    pub modes: Vec<Mode>,
}

/// How the roots move as the parameters `ids` (one, or several tied to one value, such as
/// `k2` and `k4`) step together through `values`: a root locus. Every step seeds Newton with
/// the previous step's roots as well as the undamped modes, so that each root is followed
/// continuously. Only the parameters' ranges are checked (the roots need no time grid).
///
/// # Errors
/// The first value that puts a parameter outside its valid range.
pub fn root_locus(
    params: &Params,
    ids: &[ParamId],
    values: &[f64],
) -> Result<Vec<LocusPoint>, ParamError> {
    let mut previous: Vec<Complex64> = Vec::new();
    values
        .iter()
        .map(|&value| {
            let mut stepped = *params;
            for &id in ids {
                stepped.set(id, value);
            }
            let car = HalfCar::new(stepped.check_ranges()?.params());
            let roots = roots_from(&car, &previous);
            previous = roots.clone();
            Ok(LocusPoint {
                value,
                modes: modes_of(&car, roots),
            })
        })
        .collect()
}

/// The distinct roots found from the undamped modes' seeds and then from `extra` seeds,
/// ascending in damped frequency.
fn roots_from(car: &HalfCar, extra: &[Complex64]) -> Vec<Complex64> {
    let mut seeds: Vec<Complex64> = undamped_omegas(car)
        .iter()
        .map(|&w| Complex64::new(-0.05 * w, w))
        .collect();
    let undamped_seeds = seeds.len();
    seeds.extend_from_slice(extra);
    let mut roots: Vec<Complex64> = Vec::new();
    for (i, &seed) in seeds.iter().enumerate() {
        // The same peak shows in several FRF entries: one Newton run per distinct extra seed,
        // and none from an extra seed whose damped frequency a found root already has (within
        // 0.5 %). The undamped seeds all run: deflation separates close roots (the two wheel
        // hops lie 0.25 % apart).
        let repeated = i >= undamped_seeds
            && seeds[..i]
                .iter()
                .chain(&roots)
                .any(|other| (other.im - seed.im).abs() < 0.005 * seed.im);
        if repeated {
            continue;
        }
        if let Some(root) = refine_root(car, seed, &roots) {
            if roots
                .iter()
                .all(|known| (known - root).norm() > 1e-6 * root.norm())
            {
                roots.push(root);
            }
        }
    }
    roots.sort_by(|x, y| x.im.total_cmp(&y.im));
    roots
}

/// Each root with its frequency, damping, shape and dominant degree of freedom.
fn modes_of(car: &HalfCar, roots: Vec<Complex64>) -> Vec<Mode> {
    roots
        .into_iter()
        .map(|root| {
            let shape = mode_shape(car, root);
            let dominant = Dof::ALL
                .into_iter()
                .max_by(|&i, &j| {
                    let energy = |d: Dof| car.mass[d as usize] * shape[d as usize].norm_sqr();
                    energy(i).total_cmp(&energy(j))
                })
                .unwrap_or(Dof::Bounce);
            Mode {
                s: [root.re, root.im],
                f_d_hz: root.im / (2.0 * PI),
                f_n_hz: root.norm() / (2.0 * PI),
                zeta: -root.re / root.norm(),
                shape: std::array::from_fn(|i| [shape[i].re, shape[i].im]),
                dominant,
            }
        })
        .collect()
}
