//! Fitting element models to measured data: from a rig test or a dynamic-stiffness table to
//! the fractional Kelvin element the car takes.
//!
//! [`data`] reads the measurements (a table of K′ and K″, or of |K*| and the loss angle, or
//! the time records of harmonic rig tests, which [`rig`] reduces to a table); [`models`]
//! holds the three models' complex stiffnesses; [`fit_models`] fits them by weighted
//! least squares and reports each parameter's standard error, the residual and AIC/BIC;
//! [`car`] puts a fitted Kelvin element into the car's parameters; [`examples`] makes the
//! shipped example data.

pub mod car;
pub mod data;
mod data_error;
pub mod examples;
mod least_squares;
pub mod models;
mod point;
pub mod rig;

pub use least_squares::FitError;
use least_squares::{solve, Layout};
pub use models::Model;
pub use point::{StiffnessPoint, MIN_FREQUENCIES};

/// One model fitted to one data set.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelFit {
    /// Which model.
    pub model: Model,
    /// The parameters, in the order of [`Model::param_names`].
    pub params: Vec<f64>,
    /// Their standard errors (NaN where the Jacobian leaves a parameter undetermined).
    pub std_errors: Vec<f64>,
    /// `sqrt(mean(r²))` of the residuals relative to |K*|.
    pub relative_rms_residual: f64,
    /// The small-sample corrected Akaike criterion AICc (lower is better).
    pub aic: f64,
    /// The Bayesian information criterion (lower is better).
    pub bic: f64,
}

impl ModelFit {
    /// The parameters with their names.
    pub fn named_params(&self) -> impl Iterator<Item = (&'static str, f64, f64)> + '_ {
        self.model
            .param_names()
            .iter()
            .zip(self.params.iter().zip(&self.std_errors))
            .map(|(name, (value, se))| (*name, *value, *se))
    }
}

fn check_count(points: &[StiffnessPoint], model: Model) -> Result<(), FitError> {
    if points.len() < MIN_FREQUENCIES {
        return Err(FitError::TooFewPoints {
            model,
            points: points.len(),
            unknowns: model.param_names().len(),
        });
    }
    Ok(())
}

/// Fits one model to the points.
pub fn fit_model(points: &[StiffnessPoint], model: Model) -> Result<ModelFit, FitError> {
    check_count(points, model)?;
    let layout = Layout {
        sets: vec![points],
        model,
        shared: Vec::new(),
        weights: vec![1.0],
    };
    let solution = solve(&layout, &starts(points, model))?;
    Ok(ModelFit {
        model,
        params: solution.values,
        std_errors: solution.std_errors,
        relative_rms_residual: solution.relative_rms_residual,
        aic: solution.aic,
        bic: solution.bic,
    })
}

/// Fits each model to the points.
pub fn fit_models(points: &[StiffnessPoint], models: &[Model]) -> Result<Vec<ModelFit>, FitError> {
    models
        .iter()
        .map(|&model| fit_model(points, model))
        .collect()
}

/// How much lower than a simpler model's AIC a larger model's must be to be chosen: within
/// 2 of the lowest, a model has substantial support (Burnham & Anderson 2002, §2.6), and the
/// one of fewer parameters is kept. Without it AIC picks the fractional element over a
/// viscous one (its special case α = 1) for about one data set in six.
pub const AIC_SUPPORT: f64 = 2.0;

/// The chosen model: of those whose AIC is within [`AIC_SUPPORT`] of the lowest, the one of
/// fewest parameters (then the lowest AIC).
pub fn best_by_aic(fits: &[ModelFit]) -> Option<Model> {
    let lowest = fits.iter().map(|fit| fit.aic).min_by(f64::total_cmp)?;
    fits.iter()
        .filter(|fit| fit.aic <= lowest + AIC_SUPPORT)
        .min_by(|a, b| {
            let count = |fit: &ModelFit| fit.params.len();
            count(a).cmp(&count(b)).then(a.aic.total_cmp(&b.aic))
        })
        .map(|fit| fit.model)
}

/// Starting points for the least squares: the computed starting values, and for the models
/// with an order, the same at other orders (the Zener element's least squares has more than
/// one valley, and the best of a few starts costs little).
fn starts(points: &[StiffnessPoint], model: Model) -> Vec<Vec<f64>> {
    let computed = model.starting_values(points);
    let mut starts = vec![computed.clone()];
    if model == Model::Zener {
        for alpha in [0.3, 0.6, 0.9] {
            for tau_factor in [0.1, 1.0, 10.0] {
                let mut start = computed.clone();
                start[2] *= tau_factor;
                start[3] = alpha;
                starts.push(start);
            }
        }
    }
    starts
}

/// Fractional Kelvin elements fitted to several data sets with one order α shared by all:
/// the car has one order for both suspensions and one for both tires.
#[derive(Clone, Debug, PartialEq)]
pub struct SharedOrderFit {
    /// `(k, h)` of each data set, N/m and N·s^α/m.
    pub elements: Vec<(f64, f64)>,
    /// `(se(k), se(h))` of each data set.
    pub element_std_errors: Vec<(f64, f64)>,
    /// The shared order (α of the suspensions, β of the tires).
    pub order: f64,
    /// Its standard error.
    pub order_std_error: f64,
    /// The relative RMS residual over every set.
    pub relative_rms_residual: f64,
    /// AICc of the joint fit.
    pub aic: f64,
    /// BIC of the joint fit.
    pub bic: f64,
}

/// The relative noise of a set of `points` from its own fit, `sqrt(S/(m − n))` of its `m`
/// residuals and `n` parameters, at least 1e-12 (the rounding of noise-free data, which then
/// weigh alike).
fn noise_estimate(fit: &ModelFit, points: &[StiffnessPoint]) -> f64 {
    let (m, n) = (2 * points.len(), fit.params.len());
    let dof_corrected = fit.relative_rms_residual * (m as f64 / (m - n) as f64).sqrt();
    dof_corrected.max(1e-12)
}

/// Fits one fractional Kelvin element to each set, all with the same order α: each set
/// weighted by the inverse of its relative noise, estimated from its own fit.
pub fn fit_kelvin_shared_order(sets: &[&[StiffnessPoint]]) -> Result<SharedOrderFit, FitError> {
    // Each set alone first: its own starting values, and its noise, which weights it.
    let alone: Vec<ModelFit> = sets
        .iter()
        .map(|set| fit_model(set, Model::Kelvin))
        .collect::<Result<_, _>>()?;
    let layout = Layout {
        sets: sets.to_vec(),
        model: Model::Kelvin,
        shared: vec![2],
        weights: alone
            .iter()
            .zip(sets)
            .map(|(fit, set)| 1.0 / noise_estimate(fit, set))
            .collect(),
    };
    // The sets' own fits start it, at the mean of their orders.
    let alpha = alone.iter().map(|fit| fit.params[2]).sum::<f64>() / sets.len() as f64;
    let mut start = vec![0.0; layout.unknowns()];
    for (set, fit) in alone.iter().enumerate() {
        start[layout.index(set, 0)] = fit.params[0];
        start[layout.index(set, 1)] = fit.params[1];
    }
    start[layout.index(0, 2)] = alpha;
    let solution = solve(&layout, &[start])?;
    let at = |set, j| layout.index(set, j);
    Ok(SharedOrderFit {
        elements: (0..sets.len())
            .map(|s| (solution.values[at(s, 0)], solution.values[at(s, 1)]))
            .collect(),
        element_std_errors: (0..sets.len())
            .map(|s| (solution.std_errors[at(s, 0)], solution.std_errors[at(s, 1)]))
            .collect(),
        order: solution.values[at(0, 2)],
        order_std_error: solution.std_errors[at(0, 2)],
        relative_rms_residual: solution.relative_rms_residual,
        aic: solution.aic,
        bic: solution.bic,
    })
}
