//! The values of a fit job's points: each model fit, or the fit of several data sets with one
//! shared order, as the flat list of optional numbers that the compute worker sends back.

use crate::analysis::fit::{Model, ModelFit, SharedOrderFit};

/// The most parameters of a fitted model (the Zener element's four).
pub(super) const FIT_PARAMS: usize = 4;

/// Values per point of a fit job: [`FIT_PARAMS`] parameters and as many standard errors
/// (`None` past the model's own), then the relative RMS residual, AICc and BIC.
pub const FIT_VALUES: usize = 2 * FIT_PARAMS + 3;

/// A model fit's values (see [`FIT_VALUES`]).
pub(super) fn fit_values(fit: &ModelFit) -> Vec<Option<f64>> {
    let padded = |values: &[f64]| {
        (0..FIT_PARAMS)
            .map(|i| values.get(i).copied())
            .collect::<Vec<_>>()
    };
    let mut values = padded(&fit.params);
    values.extend(padded(&fit.std_errors));
    values.extend([
        Some(fit.relative_rms_residual),
        Some(fit.aic),
        Some(fit.bic),
    ]);
    values
}

/// The fit of `model` from its point of a fit job, if its values are all there.
pub fn model_fit_of(model: Model, values: &[Option<f64>]) -> Option<ModelFit> {
    let count = model.param_names().len();
    if values.len() != FIT_VALUES {
        return None;
    }
    let take =
        |from: usize| -> Option<Vec<f64>> { values[from..from + count].iter().copied().collect() };
    Some(ModelFit {
        model,
        params: take(0)?,
        std_errors: take(FIT_PARAMS)?,
        relative_rms_residual: values[2 * FIT_PARAMS]?,
        aic: values[2 * FIT_PARAMS + 1]?,
        bic: values[2 * FIT_PARAMS + 2]?,
    })
}

/// Values per point of a shared-order job of `sets` data sets: each set's k, h and their
/// standard errors, then the order, its standard error, the relative RMS residual, AICc and
/// BIC.
pub fn shared_order_values_per_point(sets: usize) -> usize {
    4 * sets + 5
}

/// A shared-order fit's values (see [`shared_order_values_per_point`]).
pub(super) fn shared_order_values(fit: &SharedOrderFit) -> Vec<Option<f64>> {
    let mut values = Vec::with_capacity(shared_order_values_per_point(fit.elements.len()));
    for (&(k, h), &(se_k, se_h)) in fit.elements.iter().zip(&fit.element_std_errors) {
        values.extend([k, h, se_k, se_h].map(Some));
    }
    values.extend(
        [
            fit.order,
            fit.order_std_error,
            fit.relative_rms_residual,
            fit.aic,
            fit.bic,
        ]
        .map(Some),
    );
    values
}

/// The shared-order fit of `sets` data sets from its job's point, if its values are all there.
pub fn shared_order_fit_of(sets: usize, values: &[Option<f64>]) -> Option<SharedOrderFit> {
    if values.len() != shared_order_values_per_point(sets) {
        return None;
    }
    let values: Vec<f64> = values.iter().copied().collect::<Option<_>>()?;
    let (elements, tail) = values.split_at(4 * sets);
    Some(SharedOrderFit {
        elements: elements.chunks(4).map(|e| (e[0], e[1])).collect(),
        element_std_errors: elements.chunks(4).map(|e| (e[2], e[3])).collect(),
        order: tail[0],
        order_std_error: tail[1],
        relative_rms_residual: tail[2],
        aic: tail[3],
        bic: tail[4],
    })
}
