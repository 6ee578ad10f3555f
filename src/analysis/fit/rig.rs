//! A harmonic rig test reduced to one point of the complex stiffness: its frequency found
//! from the imposed displacement, the start-up periods dropped, and K* = F/X from the
//! least-squares projections of force and displacement on the sine and cosine.

use super::data_error::{DataError, Location};
use super::point::StiffnessPoint;
use nalgebra::{Matrix3, Matrix4, Vector3, Vector4};
use num_complex::Complex64;
use std::f64::consts::TAU;

/// Golden-section steps of the frequency refinement: they shrink the bracket of one
/// resolution width 2π/T to about 1e−13 of it.
const GOLDEN_STEPS: usize = 64;
/// Gauss–Newton steps after it; each squares the relative error of ω.
const GAUSS_NEWTON_STEPS: usize = 3;
/// The most samples of a test's used periods kept for drawing its loop.
pub const LOOP_SAMPLES_KEPT: usize = 1000;

/// One harmonic test of a rig record, reduced.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct RigTest {
    /// The test's name (the `test` column, or `1` without it).
    pub name: String,
    /// The stiffness point at the test's frequency.
    pub point: StiffnessPoint,
    /// Whole periods the record spans.
    pub periods: usize,
    /// Periods dropped from the start as start-up.
    pub dropped_periods: usize,
    /// Periods projected.
    pub used_periods: usize,
    /// Amplitude of the displacement, m.
    pub displacement_amplitude_m: f64,
    /// The used periods' samples and harmonic fit, for drawing the force–displacement loop.
    #[serde(skip)]
    pub samples: RigSamples,
}

/// The samples of a test's used periods (at most [`LOOP_SAMPLES_KEPT`], evenly thinned) and
/// the harmonic that the reduction fitted to its displacement and force.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RigSamples {
    /// Sample times, s.
    pub t_s: Vec<f64>,
    /// Displacement samples, m.
    pub x_m: Vec<f64>,
    /// Force samples, N.
    pub f_n: Vec<f64>,
    /// The displacement's mean, m.
    pub x_mean_m: f64,
    /// The force's mean, N.
    pub f_mean_n: f64,
    /// The displacement's complex amplitude X, with `x ≈ x̄ + Re(X e^{iωt})`, m.
    pub x_phasor_m: Complex64,
}

impl RigSamples {
    /// One period of the steady loop of an element of complex stiffness `stiffness` under
    /// this test's displacement: `(x̄ + Re(X e^{iθ}), F̄ + Re(K* X e^{iθ}))` at `count` phases
    /// θ from 0 to 2π, ends included (the measured force's mean kept, as a preload).
    pub fn loop_of(&self, stiffness: Complex64, count: usize) -> Vec<[f64; 2]> {
        let force = stiffness * self.x_phasor_m;
        (0..count)
            .map(|i| {
                let turn = Complex64::from_polar(1.0, TAU * i as f64 / (count.max(2) - 1) as f64);
                [
                    self.x_mean_m + (self.x_phasor_m * turn).re,
                    self.f_mean_n + (force * turn).re,
                ]
            })
            .collect()
    }

    /// The steady force of an element of complex stiffness `stiffness` under this test's
    /// displacement at time `t_s` (s), the test's angular frequency `omega` (rad/s):
    /// `F̄ + Re(K* X e^{iωt})`.
    pub fn force_at(&self, stiffness: Complex64, omega: f64, t_s: f64) -> f64 {
        self.f_mean_n + (stiffness * self.x_phasor_m * Complex64::from_polar(1.0, omega * t_s)).re
    }
}

impl RigTest {
    /// The line that says what was done.
    pub fn note(&self) -> String {
        format!(
            "test {}: {:.6} Hz found from x_m; the first {} of {} periods dropped as start-up, \
             K* from the next {}",
            self.name, self.point.f_hz, self.dropped_periods, self.periods, self.used_periods
        )
    }
}

/// Checks one test's rows `(line, [t, x, f])` and reduces them.
pub(super) fn reduce_test(
    source: &str,
    name: String,
    rows: &[(usize, [f64; 3])],
) -> Result<RigTest, DataError> {
    let at = |line, column| Location {
        source,
        line,
        column,
    };
    for pair in rows.windows(2) {
        let ((_, [t0, ..]), (line, [t1, ..])) = (pair[0], pair[1]);
        if t1 <= t0 {
            return Err(at(Some(line), "t_s").error(format!(
                "time {t1} s of test {name} is not after the previous row's {t0} s; \
                 time must increase"
            )));
        }
    }
    let first_line = rows.first().map(|(line, _)| *line);
    let column = |j: usize| -> Vec<f64> { rows.iter().map(|(_, v)| v[j]).collect() };
    let (t, x, f) = (column(0), column(1), column(2));
    for (values, name_of_column, what) in [(&x, "x_m", "displacement"), (&f, "f_n", "force")] {
        if spread(values) == 0.0 {
            return Err(at(first_line, name_of_column).error(format!(
                "the {what} of test {name} is constant; a harmonic test is needed"
            )));
        }
    }
    let too_short = || {
        at(first_line, "t_s").error(format!(
            "test {name} spans fewer than 2 periods of its displacement; at least 2 are needed"
        ))
    };
    let rough = crossing_frequency(&t, &x).ok_or_else(too_short)?;
    let omega = gauss_newton_frequency(&t, &x, refine_frequency(&t, &x, rough));
    let duration = t[t.len() - 1] - t[0];
    // A record of whole periods may measure a hair short of them through noise on ω.
    let periods = (duration * omega / TAU + 1e-3).floor() as usize;
    if periods < 2 {
        return Err(too_short());
    }
    // The start-up of a fractional element decays slowly (like t^{−1−α}); a quarter of the
    // record, at least one period, is dropped when two whole periods remain after it.
    let dropped = if periods >= 3 {
        (periods / 4).max(1)
    } else {
        0
    };
    let used = periods - dropped;
    let start = t[0] + dropped as f64 * TAU / omega;
    let end = start + used as f64 * TAU / omega;
    // The samples of the whole periods kept (end inclusive to within rounding).
    let window: Vec<usize> = (0..t.len())
        .filter(|&i| t[i] >= start && t[i] <= end + 1e-9 * (end - start))
        .collect();
    let (x_mean_m, displacement) = harmonic(&t, &x, &window, omega);
    let (f_mean_n, force) = harmonic(&t, &f, &window, omega);
    let stiffness = force / displacement;
    let stride = window.len().div_ceil(LOOP_SAMPLES_KEPT).max(1);
    let kept: Vec<usize> = window.iter().copied().step_by(stride).collect();
    Ok(RigTest {
        name,
        point: StiffnessPoint {
            f_hz: omega / TAU,
            storage_n_per_m: stiffness.re,
            loss_n_per_m: stiffness.im,
        },
        periods,
        dropped_periods: dropped,
        used_periods: used,
        displacement_amplitude_m: displacement.norm(),
        samples: RigSamples {
            t_s: kept.iter().map(|&i| t[i]).collect(),
            x_m: kept.iter().map(|&i| x[i]).collect(),
            f_n: kept.iter().map(|&i| f[i]).collect(),
            x_mean_m,
            f_mean_n,
            x_phasor_m: displacement,
        },
    })
}

fn spread(values: &[f64]) -> f64 {
    let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = values.iter().copied().fold(f64::INFINITY, f64::min);
    max - min
}

/// ω from the mean time between upward crossings of the mean, with a hysteresis of a quarter
/// of the half-range so that noise near the mean does not count as crossings; `None` below
/// two crossings.
fn crossing_frequency(t: &[f64], x: &[f64]) -> Option<f64> {
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    let band = 0.125 * spread(x);
    let mut armed = false;
    let mut crossings = Vec::new();
    for i in 1..x.len() {
        if x[i - 1] < mean - band {
            armed = true;
        }
        if armed && x[i - 1] < mean && x[i] >= mean {
            let fraction = (mean - x[i - 1]) / (x[i] - x[i - 1]);
            crossings.push(t[i - 1] + fraction * (t[i] - t[i - 1]));
            armed = false;
        }
    }
    if crossings.len() < 2 {
        return None;
    }
    let cycles = (crossings.len() - 1) as f64;
    Some(TAU * cycles / (crossings[crossings.len() - 1] - crossings[0]))
}

/// The ω that minimises the residual of `x ≈ c + a cos ωt + b sin ωt` over the record, by
/// golden section within one resolution width 2π/T of the crossing estimate.
fn refine_frequency(t: &[f64], x: &[f64], rough: f64) -> f64 {
    let all: Vec<usize> = (0..t.len()).collect();
    let width = TAU / (t[t.len() - 1] - t[0]);
    let misfit = |omega: f64| {
        // The residual is the data's energy less the projection's: maximise the projection.
        -projected_energy(t, x, &all, omega)
    };
    let ratio = 0.5 * (5f64.sqrt() - 1.0);
    let (mut low, mut high) = ((rough - 0.5 * width).max(0.5 * rough), rough + 0.5 * width);
    let mut left = high - ratio * (high - low);
    let mut right = low + ratio * (high - low);
    let (mut f_left, mut f_right) = (misfit(left), misfit(right));
    for _ in 0..GOLDEN_STEPS {
        if f_left < f_right {
            high = right;
            right = left;
            f_right = f_left;
            left = high - ratio * (high - low);
            f_left = misfit(left);
        } else {
            low = left;
            left = right;
            f_left = f_right;
            right = low + ratio * (high - low);
            f_right = misfit(right);
        }
    }
    0.5 * (low + high)
}

/// Gauss–Newton steps on `(c, a, b, ω)` of `x ≈ c + a cos ωt + b sin ωt` from the golden
/// section's ω: the minimum of the residual is flat in ω, so the golden section alone stops
/// at about the square root of the rounding, and these steps take ω to the rounding itself.
fn gauss_newton_frequency(t: &[f64], x: &[f64], mut omega: f64) -> f64 {
    let all: Vec<usize> = (0..t.len()).collect();
    // Times from the record's middle keep the ω column of the Jacobian well scaled.
    let middle = 0.5 * (t[0] + t[t.len() - 1]);
    let centred: Vec<f64> = t.iter().map(|ti| ti - middle).collect();
    for _ in 0..GAUSS_NEWTON_STEPS {
        let (gram, rhs) = normal_equations(&centred, x, &all, omega);
        let Some(linear) = gram.cholesky().map(|c| c.solve(&rhs)) else {
            break;
        };
        let (mut normal, mut gradient) = (Matrix4::zeros(), Vector4::zeros());
        for (&ti, &xi) in centred.iter().zip(x) {
            let (sin, cos) = (omega * ti).sin_cos();
            let model = linear[0] + linear[1] * cos + linear[2] * sin;
            let row = Vector4::new(1.0, cos, sin, ti * (linear[2] * cos - linear[1] * sin));
            normal += row * row.transpose();
            gradient += row * (xi - model);
        }
        let Some(step) = normal.cholesky().map(|c| c.solve(&gradient)) else {
            break;
        };
        omega += step[3];
    }
    omega
}

/// The normal equations of `y ≈ c + a cos ωt + b sin ωt` over the samples `window`.
fn normal_equations(
    t: &[f64],
    y: &[f64],
    window: &[usize],
    omega: f64,
) -> (Matrix3<f64>, Vector3<f64>) {
    let mut gram = Matrix3::zeros();
    let mut rhs = Vector3::zeros();
    for &i in window {
        let (sin, cos) = (omega * t[i]).sin_cos();
        let basis = Vector3::new(1.0, cos, sin);
        gram += basis * basis.transpose();
        rhs += basis * y[i];
    }
    (gram, rhs)
}

/// `rhsᵀ gram⁻¹ rhs`: the energy of y that the sinusoid of ω explains.
fn projected_energy(t: &[f64], y: &[f64], window: &[usize], omega: f64) -> f64 {
    let (gram, rhs) = normal_equations(t, y, window, omega);
    gram.cholesky()
        .map_or(0.0, |cholesky| rhs.dot(&cholesky.solve(&rhs)))
}

/// The mean c and the complex amplitude Y with `y ≈ c + Re(Y e^{iωt})`, that is `a − i b`.
fn harmonic(t: &[f64], y: &[f64], window: &[usize], omega: f64) -> (f64, Complex64) {
    let (gram, rhs) = normal_equations(t, y, window, omega);
    let coefficients = gram
        .cholesky()
        .map_or(Vector3::zeros(), |cholesky| cholesky.solve(&rhs));
    (
        coefficients[0],
        Complex64::new(coefficients[1], -coefficients[2]),
    )
}
