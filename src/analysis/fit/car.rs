//! A fitted fractional Kelvin element put into the car: which parameters each position sets,
//! the check against their valid ranges, and the model flags that say it on a command line.
//!
//! The car has one order α for both suspensions and one β for both tires, so a fit to both
//! suspensions (or both tires) from two data sets fits the order jointly.

use super::{
    fit_kelvin_shared_order, fit_model, FitError, Model, ModelFit, SharedOrderFit, StiffnessPoint,
};
use crate::model::params::ParamId;

/// Where in the car a fitted element goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum CarPosition {
    /// The front suspension: k2, h2 and α.
    FrontSuspension,
    /// The rear suspension: k4, h4 and α.
    RearSuspension,
    /// Both suspensions from two data sets (front, then rear), α shared.
    Suspensions,
    /// The front tire: k1, h1 and β.
    FrontTire,
    /// The rear tire: k3, h3 and β.
    RearTire,
    /// Both tires from two data sets (front, then rear), β shared.
    Tires,
}

impl CarPosition {
    /// Every position, in the order of the CLI's help.
    pub const ALL: [CarPosition; 6] = [
        Self::FrontSuspension,
        Self::RearSuspension,
        Self::Suspensions,
        Self::FrontTire,
        Self::RearTire,
        Self::Tires,
    ];

    /// The CLI name: `front-suspension`, …, `tires`.
    pub fn key(self) -> &'static str {
        match self {
            Self::FrontSuspension => "front-suspension",
            Self::RearSuspension => "rear-suspension",
            Self::Suspensions => "suspensions",
            Self::FrontTire => "front-tire",
            Self::RearTire => "rear-tire",
            Self::Tires => "tires",
        }
    }

    /// The position called `key`, if any.
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|p| p.key() == key)
    }

    /// The `(stiffness, damping)` parameters of each element the position sets, front first.
    pub fn elements(self) -> &'static [(ParamId, ParamId)] {
        match self {
            Self::FrontSuspension => &[(ParamId::K2, ParamId::H2)],
            Self::RearSuspension => &[(ParamId::K4, ParamId::H4)],
            Self::Suspensions => &[(ParamId::K2, ParamId::H2), (ParamId::K4, ParamId::H4)],
            Self::FrontTire => &[(ParamId::K1, ParamId::H1)],
            Self::RearTire => &[(ParamId::K3, ParamId::H3)],
            Self::Tires => &[(ParamId::K1, ParamId::H1), (ParamId::K3, ParamId::H3)],
        }
    }

    /// The order the position sets: α for the suspensions, β for the tires.
    pub fn order(self) -> ParamId {
        match self {
            Self::FrontSuspension | Self::RearSuspension | Self::Suspensions => ParamId::Alpha,
            Self::FrontTire | Self::RearTire | Self::Tires => ParamId::Beta,
        }
    }
}

/// The car's parameters that a fitted element sets, with the values to give them.
#[derive(Clone, Debug, PartialEq)]
pub struct CarElements {
    /// Where the elements go.
    pub position: CarPosition,
    /// `(parameter, value)`, each element's stiffness and damping, then the order.
    pub values: Vec<(ParamId, f64)>,
    /// The standard error of each value, in the same order.
    pub std_errors: Vec<f64>,
    /// What the reader must know: the joint order, and any value outside its valid range.
    pub notes: Vec<String>,
}

impl CarElements {
    /// The values outside the car's valid ranges, each as a sentence naming the range.
    pub fn out_of_range(&self) -> Vec<String> {
        self.values
            .iter()
            .filter(|(id, value)| !id.spec().valid.contains(*value))
            .map(|(id, value)| {
                let spec = id.spec();
                let unit = if spec.unit.is_empty() {
                    String::new()
                } else {
                    format!(" {}", spec.unit)
                };
                // An order above 1 is what a viscous damper's data give within their noise.
                let hint = if spec.valid.max == 1.0 && *value > 1.0 {
                    " (data this close to viscous go in as the viscous fit's c with order 1)"
                } else {
                    ""
                };
                format!(
                    "the fitted {} = {} is outside the car's valid range {}{unit} for --{}{hint}",
                    spec.symbol,
                    six_digits(*value),
                    spec.valid,
                    spec.key
                )
            })
            .collect()
    }

    /// The model flags, `--k2 … --h2 … --alpha …`, for any command that takes them.
    pub fn flags(&self) -> String {
        self.values
            .iter()
            .map(|(id, value)| format!("--{} {value}", id.spec().key))
            .collect::<Vec<_>>()
            .join(" ")
    }
}

/// `value` to six significant digits, as a reader wants it in a sentence (the flags keep every
/// digit).
fn six_digits(value: f64) -> String {
    if value == 0.0 || !value.is_finite() {
        return value.to_string();
    }
    let magnitude = value.abs().log10().floor();
    if (-3.0..7.0).contains(&magnitude) {
        let decimals = (5.0 - magnitude).max(0.0) as usize;
        let text = format!("{value:.decimals$}");
        if text.contains('.') {
            text.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            text
        }
    } else {
        format!("{value:.5e}")
    }
}

/// Fits the Kelvin element of each data set for `position`: one set for a single element, two
/// (front, then rear) with one shared order for both suspensions or both tires.
pub fn fit_for_car(
    position: CarPosition,
    sets: &[&[StiffnessPoint]],
) -> Result<CarElements, CarFitError> {
    let elements = position.elements();
    if sets.len() != elements.len() {
        return Err(CarFitError::DataSets {
            position,
            given: sets.len(),
        });
    }
    if sets.len() == 1 {
        return Ok(kelvin_in_car(position, &fit_model(sets[0], Model::Kelvin)?));
    }
    Ok(shared_in_car(position, &fit_kelvin_shared_order(sets)?))
}

/// The car's parameters for Kelvin elements fitted with one shared order at a two-element
/// `position` (both suspensions or both tires; `fit.elements` front first), with the note
/// that says the order was fitted jointly.
pub fn shared_in_car(position: CarPosition, fit: &SharedOrderFit) -> CarElements {
    let symbol = position.order().spec().symbol;
    let note = format!(
        "the car has one order {symbol} for both elements: {symbol} = {} ± {} is fitted to both \
         data sets jointly, each weighted by the inverse of its own noise",
        fit.order, fit.order_std_error
    );
    car_elements(
        position,
        &fit.elements,
        &fit.element_std_errors,
        (fit.order, fit.order_std_error),
        vec![note],
    )
}

/// The car's parameters for one Kelvin element already fitted (`fit.model` is
/// [`Model::Kelvin`]) at a single-element `position`.
pub fn kelvin_in_car(position: CarPosition, fit: &ModelFit) -> CarElements {
    car_elements(
        position,
        &[(fit.params[0], fit.params[1])],
        &[(fit.std_errors[0], fit.std_errors[1])],
        (fit.params[2], fit.std_errors[2]),
        Vec::new(),
    )
}

/// The car's parameters for a viscous element already fitted (`fit.model` is
/// [`Model::Viscous`]) at a single-element `position`: its `k` and its `c` as the damping
/// coefficient, with the order 1, at which the fractional element is the viscous one.
pub fn viscous_in_car(position: CarPosition, fit: &ModelFit) -> CarElements {
    car_elements(
        position,
        &[(fit.params[0], fit.params[1])],
        &[(fit.std_errors[0], fit.std_errors[1])],
        (1.0, 0.0),
        Vec::new(),
    )
}

/// The elements `(k, h)` and the order, with their standard errors, as the car's parameters
/// at `position`, with the notes and a note for each value outside its valid range.
fn car_elements(
    position: CarPosition,
    pairs: &[(f64, f64)],
    pair_errors: &[(f64, f64)],
    (order, order_error): (f64, f64),
    notes: Vec<String>,
) -> CarElements {
    let (mut values, mut std_errors) = (Vec::new(), Vec::new());
    for ((&(k_id, h_id), &(k, h)), &(se_k, se_h)) in
        position.elements().iter().zip(pairs).zip(pair_errors)
    {
        values.extend([(k_id, k), (h_id, h)]);
        std_errors.extend([se_k, se_h]);
    }
    values.push((position.order(), order));
    std_errors.push(order_error);
    let mut car = CarElements {
        position,
        values,
        std_errors,
        notes,
    };
    let problems = car.out_of_range();
    car.notes.extend(problems);
    car
}

/// Why a fit for the car could not be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CarFitError {
    /// The number of data sets does not match the position.
    #[error(
        "{} takes {} data sets (front, then rear), {given} given",
        position.key(),
        position.elements().len()
    )]
    DataSets {
        /// The position asked for.
        position: CarPosition,
        /// How many data sets were given.
        given: usize,
    },
    /// The least squares failed.
    #[error(transparent)]
    Fit(#[from] FitError),
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_in_sentences_have_six_significant_digits() {
        let cases = [
            (1.0004149453971534, "1.00041"),
            (21125.473289878595, "21125.5"),
            (0.000121266, "1.21266e-4"),
            (2.5e7, "2.50000e7"),
            (1.0, "1"),
            (-0.5, "-0.5"),
        ];
        for (value, shown) in cases {
            assert_eq!(six_digits(value), shown);
        }
    }

    #[test]
    fn a_viscous_fit_goes_into_the_car_at_order_one() {
        let fit = ModelFit {
            model: Model::Viscous,
            params: vec![15000.0, 1500.0],
            std_errors: vec![8.0, 0.6],
            relative_rms_residual: 0.001,
            aic: -200.0,
            bic: -199.0,
        };
        let car = viscous_in_car(CarPosition::RearSuspension, &fit);
        assert_eq!(
            car.values,
            [
                (ParamId::K4, 15000.0),
                (ParamId::H4, 1500.0),
                (ParamId::Alpha, 1.0)
            ]
        );
        assert!(car.out_of_range().is_empty());
    }
}
