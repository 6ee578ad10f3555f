//! Weighted nonlinear least squares of a model's complex stiffness against measured points,
//! by the `levenberg-marquardt` crate (MINPACK's trust-region algorithm on nalgebra), with
//! standard errors from the Jacobian at the optimum and the information criteria.

use super::models::Model;
use super::point::{StiffnessPoint, MIN_FREQUENCIES};
use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::storage::Owned;
use nalgebra::{DMatrix, DVector, Dyn};
use num_complex::Complex64;

/// Where the Zener element's time constant sits among its parameters; the least squares moves
/// `ln τ`, which keeps τ positive and makes its decades equally easy to cross.
const ZENER_TAU: usize = 2;
/// The relative change of the sum of squares and of the unknowns at which the least squares
/// stops: far below the statistical uncertainty of any measurement. The crate's default, 30 ε,
/// kept fits walking along flat valleys; a noise-free fit, whose sum of squares falls
/// quadratically near the optimum, still reaches the rounding (tested to 1e-8).
const RELATIVE_TOLERANCE: f64 = 1e-12;
/// Residual evaluations per unknown (plus one) before the least squares gives up.
const PATIENCE: usize = 40;
/// How many of the best-ranked starts the least squares runs from.
const MINIMISED_STARTS: usize = 3;

/// One or more data sets fitted by one model, some of its parameters shared by every set (the
/// car's one order α for both suspensions), the others per set.
pub(super) struct Layout<'a> {
    pub sets: Vec<&'a [StiffnessPoint]>,
    pub model: Model,
    /// Indices into [`Model::param_names`] of the parameters every set shares.
    pub shared: Vec<usize>,
    /// Each set's weight, the inverse of its relative noise (up to one common factor): a
    /// table of 1 % noise and a rig record averaged to 0.1 % then count each by its own
    /// precision. One set has weight 1.
    pub weights: Vec<f64>,
}

impl Layout<'_> {
    fn own_count(&self) -> usize {
        self.model.param_names().len() - self.shared.len()
    }

    /// How many parameters the least squares moves.
    pub fn unknowns(&self) -> usize {
        self.sets.len() * self.own_count() + self.shared.len()
    }

    /// Where the model's parameter `j` of set `set` is in the vector of unknowns.
    pub fn index(&self, set: usize, j: usize) -> usize {
        match self.shared.iter().position(|&s| s == j) {
            Some(position) => self.sets.len() * self.own_count() + position,
            None => {
                let own = j - self.shared.iter().filter(|&&s| s < j).count();
                set * self.own_count() + own
            }
        }
    }

    /// Residual count: the real and imaginary part of every point.
    fn residual_count(&self) -> usize {
        2 * self.sets.iter().map(|set| set.len()).sum::<usize>()
    }
}

/// The fitted unknowns of a [`Layout`] in the model's own variables (τ, not ln τ), with their
/// standard errors, the relative RMS residual and the information criteria.
pub(super) struct Solution {
    pub values: Vec<f64>,
    pub std_errors: Vec<f64>,
    pub relative_rms_residual: f64,
    pub aic: f64,
    pub bic: f64,
}

/// The least-squares problem in scaled unknowns `x = θ / scale`, so that every column of the
/// Jacobian is of order one whatever the units of the data.
struct Problem<'a, 'b> {
    layout: &'b Layout<'a>,
    scale: DVector<f64>,
    x: DVector<f64>,
}

impl<'a, 'b> Problem<'a, 'b> {
    /// The problem at `start` (the model's own variables, τ not ln τ), each unknown scaled
    /// by its starting size.
    fn at(layout: &'b Layout<'a>, start: &[f64]) -> Self {
        let n = layout.unknowns();
        let mut problem = Problem {
            layout,
            scale: DVector::from_element(n, 1.0),
            x: DVector::zeros(n),
        };
        for (i, &value) in start.iter().enumerate() {
            let (value, scale) = if is_log_unknown(layout, i) {
                // ln τ is of order one already.
                (value.ln(), 1.0)
            } else {
                (value, value.abs())
            };
            problem.scale[i] = if scale.is_finite() && scale > 0.0 {
                scale
            } else {
                1.0
            };
            problem.x[i] = value / problem.scale[i];
        }
        problem
    }
}

impl Problem<'_, '_> {
    /// The model's parameters of set `set` (with τ, not ln τ) from the unknowns `theta`.
    fn model_params(&self, theta: &[f64], set: usize) -> [f64; 4] {
        let mut params = [0.0; 4];
        for (j, param) in params
            .iter_mut()
            .enumerate()
            .take(self.layout.model.param_names().len())
        {
            let value = theta[self.layout.index(set, j)];
            *param = if self.is_log(j) { value.exp() } else { value };
        }
        params
    }

    fn is_log(&self, j: usize) -> bool {
        self.layout.model == Model::Zener && j == ZENER_TAU
    }

    fn theta(&self) -> Vec<f64> {
        self.x.component_mul(&self.scale).iter().copied().collect()
    }

    /// Residuals and, if asked, the Jacobian with respect to the scaled unknowns.
    fn evaluate(&self, mut jacobian: Option<&mut DMatrix<f64>>) -> DVector<f64> {
        let theta = self.theta();
        let mut residuals = DVector::zeros(self.layout.residual_count());
        let mut gradient = [Complex64::default(); 4];
        let mut row = 0;
        for (set, points) in self.layout.sets.iter().enumerate() {
            let params = self.model_params(&theta, set);
            for point in points.iter() {
                let model = self.layout.model;
                let k = model.stiffness_and_gradient(&params, point.omega(), &mut gradient);
                // Relative to the measured modulus: every frequency weighs alike, and a loss
                // far below the storage (or the reverse) is not magnified by its own noise;
                // times the set's weight.
                let weight = self.layout.weights[set] / point.modulus();
                let misfit = (k - point.complex()) * weight;
                residuals[row] = misfit.re;
                residuals[row + 1] = misfit.im;
                if let Some(jacobian) = jacobian.as_deref_mut() {
                    for (j, g) in gradient.iter().take(model.param_names().len()).enumerate() {
                        let column = self.layout.index(set, j);
                        let g = g * weight * self.scale[column];
                        jacobian[(row, column)] = g.re;
                        jacobian[(row + 1, column)] = g.im;
                    }
                }
                row += 2;
            }
        }
        residuals
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_, '_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, x: &DVector<f64>) {
        self.x.copy_from(x);
    }

    fn params(&self) -> DVector<f64> {
        self.x.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        let residuals = self.evaluate(None);
        residuals.iter().all(|r| r.is_finite()).then_some(residuals)
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        let (rows, columns) = (self.layout.residual_count(), self.layout.unknowns());
        let mut jacobian = DMatrix::zeros(rows, columns);
        self.evaluate(Some(&mut jacobian));
        jacobian.iter().all(|v| v.is_finite()).then_some(jacobian)
    }
}

/// Minimises from each start (unknowns in the model's own variables, τ not ln τ) and keeps
/// the smallest sum of squares: the Zener element's least squares has more than one valley.
pub(super) fn solve(layout: &Layout, starts: &[Vec<f64>]) -> Result<Solution, FitError> {
    let n = layout.unknowns();
    let m = layout.residual_count();
    if m <= n {
        return Err(FitError::TooFewPoints {
            model: layout.model,
            points: m / 2,
            unknowns: n,
        });
    }
    // The starts are ranked by their own sum of squares and the least squares runs from the
    // best few: on data without a finite high-frequency stiffness the Zener element's
    // optimum lies at τ → 0, which every start would otherwise walk to for hundreds of steps.
    let mut ranked: Vec<(f64, Problem)> = starts
        .iter()
        .map(|start| Problem::at(layout, start))
        .filter_map(|problem| Some((problem.residuals()?.norm_squared(), problem)))
        .collect();
    ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
    let solver = LevenbergMarquardt::new()
        .with_ftol(RELATIVE_TOLERANCE)
        .with_xtol(RELATIVE_TOLERANCE)
        .with_patience(PATIENCE);
    let mut best: Option<(f64, Problem)> = None;
    for (_, problem) in ranked.into_iter().take(MINIMISED_STARTS) {
        let (problem, report) = solver.minimize(problem);
        let Some(residuals) = problem.residuals() else {
            continue;
        };
        let sum_of_squares = residuals.norm_squared();
        if !report.termination.was_usage_issue()
            && best.as_ref().is_none_or(|(best, _)| sum_of_squares < *best)
        {
            best = Some((sum_of_squares, problem));
        }
    }
    let (sum_of_squares, problem) = best.ok_or(FitError::NoConvergence {
        model: layout.model,
    })?;
    let jacobian = problem.jacobian().ok_or(FitError::NoConvergence {
        model: layout.model,
    })?;
    let variance = sum_of_squares / (m - n) as f64;
    // The covariance of the unknowns is s² (JᵀJ)⁻¹; a singular JᵀJ (an unidentifiable
    // parameter) leaves the standard errors undefined rather than wrong.
    let covariance = (jacobian.transpose() * &jacobian)
        .try_inverse()
        .map(|inverse| inverse * variance);
    let theta = problem.theta();
    let mut values = theta.clone();
    let mut std_errors = vec![f64::NAN; n];
    for i in 0..n {
        let se = covariance
            .as_ref()
            .map_or(f64::NAN, |c| c[(i, i)].max(0.0).sqrt() * problem.scale[i]);
        if is_log_unknown(layout, i) {
            // τ = exp(ln τ): its standard error to first order is τ · se(ln τ).
            values[i] = theta[i].exp();
            std_errors[i] = values[i] * se;
        } else {
            std_errors[i] = se;
        }
    }
    let (aic, bic) = information_criteria(sum_of_squares, layout, n);
    Ok(Solution {
        values,
        std_errors,
        relative_rms_residual: (unweighted(layout, &problem)? / m as f64).sqrt(),
        aic,
        bic,
    })
}

/// The sum of squares of the relative residuals without the sets' weights.
fn unweighted(layout: &Layout, problem: &Problem) -> Result<f64, FitError> {
    let residuals = problem.residuals().ok_or(FitError::NoConvergence {
        model: layout.model,
    })?;
    let mut sum = 0.0;
    let mut row = 0;
    for (set, weight) in layout.sets.iter().zip(&layout.weights) {
        let rows = 2 * set.len();
        sum += residuals.rows(row, rows).norm_squared() / (weight * weight);
        row += rows;
    }
    Ok(sum)
}

fn is_log_unknown(layout: &Layout, i: usize) -> bool {
    layout.model == Model::Zener && (0..layout.sets.len()).any(|s| layout.index(s, ZENER_TAU) == i)
}

/// AIC and BIC of a least-squares fit with Gaussian errors of unknown variance: `m ln(S/m)`
/// plus `2K` or `K ln m`, where K counts the fitted parameters and the variance.
///
/// With several weighted sets, S is the weighted sum and the variance of set i is σ²/wᵢ²: the
/// likelihood gains `−Σ mᵢ ln wᵢ²` and K one variance per set.
///
/// AIC is the small-sample corrected AICc, `+ 2K(K+1)/(m−K−1)` (Hurvich & Tsai 1989), because
/// a table of 8 frequencies has 16 residuals for up to 4 parameters, where the plain AIC
/// prefers the larger model too often.
fn information_criteria(sum_of_squares: f64, layout: &Layout, n: usize) -> (f64, f64) {
    let m = layout.residual_count();
    let (m_f, k) = (m as f64, (n + layout.sets.len()) as f64);
    // A noise-free fit can reach a sum of squares of zero; its logarithm is then bounded by
    // the rounding of the residuals instead of being −∞.
    let weights_term: f64 = layout
        .sets
        .iter()
        .zip(&layout.weights)
        .map(|(set, weight)| 2.0 * set.len() as f64 * (weight * weight).ln())
        .sum();
    let fit_term = m_f * (sum_of_squares.max(m_f * 1e-32) / m_f).ln() - weights_term;
    let correction = if m_f - k - 1.0 > 0.0 {
        2.0 * k * (k + 1.0) / (m_f - k - 1.0)
    } else {
        f64::INFINITY
    };
    (fit_term + 2.0 * k + correction, fit_term + k * m_f.ln())
}

/// Why a fit could not be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FitError {
    /// Too few points for the model's parameters.
    #[error(
        "{points} frequencies are too few to fit the {} model's {unknowns} parameters; \
         at least {MIN_FREQUENCIES} are needed",
        model.key()
    )]
    TooFewPoints {
        /// The model.
        model: Model,
        /// Frequencies given.
        points: usize,
        /// Parameters fitted.
        unknowns: usize,
    },
    /// The least squares found no finite optimum from any start.
    #[error("the {} model's least squares did not converge", model.key())]
    NoConvergence {
        /// The model.
        model: Model,
    },
}
