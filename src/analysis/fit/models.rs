//! The three element models as complex stiffnesses `K*(ω)`, their derivatives with respect to
//! the fitted parameters, and starting values computed from the data.

use super::point::StiffnessPoint;
use num_complex::Complex64;
use std::f64::consts::FRAC_PI_2;

/// A model of a damper, mount or tire element, as its complex stiffness.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Model {
    /// The fractional Kelvin–Voigt element `k + h (iω)^α` (the car's element).
    Kelvin,
    /// The viscous Kelvin–Voigt element `k + c iω` (α fixed at 1).
    Viscous,
    /// The fractional Zener element `(k0 + k∞ (iωτ)^α) / (1 + (iωτ)^α)`.
    Zener,
}

impl Model {
    /// Every model, in the order of the CLI's `--model all`.
    pub const ALL: [Model; 3] = [Model::Kelvin, Model::Viscous, Model::Zener];

    /// The CLI and JSON name: `kelvin`, `viscous`, `zener`.
    pub fn key(self) -> &'static str {
        match self {
            Self::Kelvin => "kelvin",
            Self::Viscous => "viscous",
            Self::Zener => "zener",
        }
    }

    /// The model called `key`, if any.
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|model| model.key() == key)
    }

    /// The names of the parameters, in the order of [`Model::stiffness`]'s `params`, with
    /// their units in the name as the rest of the project does.
    pub fn param_names(self) -> &'static [&'static str] {
        match self {
            Self::Kelvin => &["k_n_per_m", "h", "alpha"],
            Self::Viscous => &["k_n_per_m", "c_ns_per_m"],
            Self::Zener => &["k0_n_per_m", "k_inf_n_per_m", "tau_s", "alpha"],
        }
    }

    /// `K*(ω)` at `omega` rad/s for `params` in the order of [`Model::param_names`].
    pub fn stiffness(self, params: &[f64], omega: f64) -> Complex64 {
        let mut unused = [Complex64::default(); 4];
        self.stiffness_and_gradient(params, omega, &mut unused)
    }

    /// `K*(ω)` and its derivatives with respect to each parameter, written to `gradient`.
    ///
    /// The Zener element's time constant is differentiated through `ln τ`, the variable the
    /// least squares moves (it keeps τ positive), so `gradient[2]` is `∂K*/∂ln τ`.
    pub fn stiffness_and_gradient(
        self,
        params: &[f64],
        omega: f64,
        gradient: &mut [Complex64],
    ) -> Complex64 {
        // ln(iω) = ln ω + iπ/2 for ω > 0: the principal branch, which gives the loss angle απ/2.
        let log_i_omega = Complex64::new(omega.ln(), FRAC_PI_2);
        match self {
            Self::Kelvin => {
                let (k, h, alpha) = (params[0], params[1], params[2]);
                let power = (alpha * log_i_omega).exp();
                gradient[0] = Complex64::new(1.0, 0.0);
                gradient[1] = power;
                gradient[2] = h * power * log_i_omega;
                k + h * power
            }
            Self::Viscous => {
                let (k, c) = (params[0], params[1]);
                gradient[0] = Complex64::new(1.0, 0.0);
                gradient[1] = Complex64::new(0.0, omega);
                Complex64::new(k, c * omega)
            }
            Self::Zener => {
                let (k0, k_inf, tau, alpha) = (params[0], params[1], params[2], params[3]);
                let log_i_omega_tau = log_i_omega + tau.ln();
                let u = (alpha * log_i_omega_tau).exp();
                let one_plus_u = 1.0 + u;
                let d_du = (k_inf - k0) / (one_plus_u * one_plus_u);
                gradient[0] = 1.0 / one_plus_u;
                gradient[1] = u / one_plus_u;
                gradient[2] = d_du * alpha * u;
                gradient[3] = d_du * u * log_i_omega_tau;
                (k0 + k_inf * u) / one_plus_u
            }
        }
    }

    /// Starting values for the least squares, from the data alone.
    ///
    /// Kelvin: `K″ = h sin(απ/2) ω^α` exactly, so the slope of ln K″ against ln ω is α and its
    /// intercept gives h; k is the mean of `K′ − h cos(απ/2) ω^α`. Viscous: the same with α = 1.
    /// Zener: k0 and k∞ from the storage stiffness at the lowest and highest frequencies, τ
    /// from the frequency of the largest loss angle, α from that angle (see
    /// [`zener_order_from_peak`]).
    pub fn starting_values(self, points: &[StiffnessPoint]) -> Vec<f64> {
        match self {
            Self::Kelvin => {
                let alpha = loss_slope(points).clamp(0.02, 1.5);
                let h = loss_intercept(points, alpha) / (alpha * FRAC_PI_2).sin();
                let k = mean(points.iter().map(|p| {
                    p.storage_n_per_m - h * (alpha * FRAC_PI_2).cos() * p.omega().powf(alpha)
                }));
                vec![k, h, alpha]
            }
            Self::Viscous => {
                let c = loss_intercept(points, 1.0);
                vec![mean(points.iter().map(|p| p.storage_n_per_m)), c]
            }
            Self::Zener => {
                let by_frequency =
                    |a: &&StiffnessPoint, b: &&StiffnessPoint| a.f_hz.total_cmp(&b.f_hz);
                let lowest = points
                    .iter()
                    .min_by(by_frequency)
                    .expect("points are checked");
                let highest = points
                    .iter()
                    .max_by(by_frequency)
                    .expect("points are checked");
                let k0 = lowest.storage_n_per_m.abs().max(f64::MIN_POSITIVE);
                let k_inf = highest.storage_n_per_m.abs().max(1.5 * k0);
                let peak = points
                    .iter()
                    .max_by(|a, b| a.loss_angle().total_cmp(&b.loss_angle()))
                    .expect("points are checked");
                let alpha = zener_order_from_peak(k_inf / k0, peak.loss_angle());
                // The loss angle of the Zener element peaks at ωτ = (k0/k∞)^{1/(2α)}.
                let tau = (k0 / k_inf).powf(0.5 / alpha) / peak.omega();
                vec![k0, k_inf, tau, alpha]
            }
        }
    }
}

/// The order α at which a Zener element of stiffness ratio `ratio = k∞/k0` has the largest
/// loss angle `peak_rad`: `tan φ_max = (r − 1) sin(απ/2) / (2√r + (r + 1) cos(απ/2))`, which
/// grows with α, solved by bisection; 0.5 when no order in (0, 1] reaches the angle.
pub fn zener_order_from_peak(ratio: f64, peak_rad: f64) -> f64 {
    let tan_peak = |alpha: f64| {
        let (s, c) = (alpha * FRAC_PI_2).sin_cos();
        (ratio - 1.0) * s / (2.0 * ratio.sqrt() + (ratio + 1.0) * c)
    };
    let target = peak_rad.tan();
    if !(tan_peak(0.02) < target && target < tan_peak(1.0)) {
        return 0.5;
    }
    let (mut low, mut high) = (0.02, 1.0);
    for _ in 0..50 {
        let mid = 0.5 * (low + high);
        if tan_peak(mid) < target {
            low = mid;
        } else {
            high = mid;
        }
    }
    0.5 * (low + high)
}

/// The least-squares slope of ln K″ against ln ω (the points with a positive loss only).
fn loss_slope(points: &[StiffnessPoint]) -> f64 {
    let logs: Vec<(f64, f64)> = points
        .iter()
        .filter(|p| p.loss_n_per_m > 0.0)
        .map(|p| (p.omega().ln(), p.loss_n_per_m.ln()))
        .collect();
    if logs.len() < 2 {
        return 0.5;
    }
    let x_mean = mean(logs.iter().map(|l| l.0));
    let y_mean = mean(logs.iter().map(|l| l.1));
    let sxy: f64 = logs.iter().map(|(x, y)| (x - x_mean) * (y - y_mean)).sum();
    let sxx: f64 = logs.iter().map(|(x, _)| (x - x_mean).powi(2)).sum();
    if sxx > 0.0 {
        sxy / sxx
    } else {
        0.5
    }
}

/// The coefficient `a` of `K″ ≈ a ω^α` by least squares with relative weights.
fn loss_intercept(points: &[StiffnessPoint], alpha: f64) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for p in points {
        let basis = p.omega().powf(alpha) / p.modulus();
        num += basis * p.loss_n_per_m / p.modulus();
        den += basis * basis;
    }
    let a = num / den;
    if a.is_finite() && a > 0.0 {
        a
    } else {
        f64::MIN_POSITIVE
    }
}

fn mean(values: impl Iterator<Item = f64>) -> f64 {
    let (sum, count) = values.fold((0.0, 0usize), |(s, n), v| (s + v, n + 1));
    sum / count.max(1) as f64
}
