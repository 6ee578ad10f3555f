//! Adaptive quadrature of vector-valued integrands over an interval split at given break
//! points, with an error estimate for every component.
//!
//! Each panel `[a, b]` is integrated by the 15-point Gauss–Kronrod rule (`K`), whose nodes
//! hold those of the 7-point Gauss–Legendre rule (`G`): `K` is the panel's value and
//! `|K − G|` its error estimate. For a smooth integrand `K` (exact to degree 22) is far more
//! accurate than `G` (degree 13), so the estimate bounds the true error with a wide margin;
//! where the integrand is not yet resolved, `K` and `G` differ by the size of what is missed.
//! The panels whose estimates weigh most against the tolerance are bisected until every
//! component's summed estimate is within `relative × |value|`. Fifteen evaluations a panel
//! give both the value and the estimate (the rule on a panel and on its two halves, which
//! this replaced, took 24).
//!
//! What the estimate cannot see is a feature narrower than the nodes that lies inside one
//! panel, missed by both rules alike: the caller places break points at such features (the
//! resonances of a lightly damped car) so that no panel holds one unseen.

/// The positive nodes of the 15-point Kronrod rule on `[−1, 1]`, descending, then the centre;
/// those at odd indices and the centre are the 7-point Gauss–Legendre rule's (QUADPACK's
/// `qk15`).
#[allow(clippy::excessive_precision)] // as published, to 33 digits
const KRONROD_NODES: [f64; 8] = [
    0.991_455_371_120_812_639_206_854_697_526_329,
    0.949_107_912_342_758_524_526_189_684_047_851,
    0.864_864_423_359_769_072_789_712_788_640_926,
    0.741_531_185_599_394_439_863_864_773_280_788,
    0.586_087_235_467_691_130_294_144_845_693_013,
    0.405_845_151_377_397_166_906_606_412_076_961,
    0.207_784_955_007_898_467_600_689_403_773_245,
    0.0,
];

/// The Kronrod weights of [`KRONROD_NODES`].
#[allow(clippy::excessive_precision)] // as published, to 33 digits
const KRONROD_WEIGHTS: [f64; 8] = [
    0.022_935_322_010_529_224_963_732_008_058_970,
    0.063_092_092_629_978_553_290_700_663_189_204,
    0.104_790_010_322_250_183_839_876_322_541_518,
    0.140_653_259_715_525_918_745_189_590_510_238,
    0.169_004_726_639_267_902_826_583_426_598_550,
    0.190_350_578_064_785_409_913_256_402_421_014,
    0.204_432_940_075_298_892_414_161_999_234_649,
    0.209_482_141_084_727_828_012_999_174_891_714,
];

/// The Gauss–Legendre weights of the nodes `KRONROD_NODES[1]`, `[3]`, `[5]` and the centre.
#[allow(clippy::excessive_precision)] // as published, to 33 digits
const GAUSS_WEIGHTS: [f64; 4] = [
    0.129_484_966_168_869_693_270_611_432_679_082,
    0.279_705_391_489_276_667_901_467_771_423_780,
    0.381_830_050_505_118_944_950_369_775_488_975,
    0.417_959_183_673_469_387_755_102_040_816_327,
];

/// Evaluations of the integrand per panel.
pub const PANEL_EVALUATIONS: usize = 15;

/// What [`integrate`] is asked for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerance {
    /// Every component's error estimate is brought below `relative × |its value|`.
    pub relative: f64,
    /// The most integrand evaluations; past them the estimate stays as it is (above the
    /// tolerance, which [`VectorIntegral::converged`] then says).
    pub max_evaluations: usize,
}

/// The integral of a vector-valued function, with its error estimate.
#[derive(Clone, Debug, PartialEq)]
pub struct VectorIntegral {
    /// The integral of each component.
    pub value: Vec<f64>,
    /// An estimate of each component's absolute error (an upper bound where the integrand is
    /// resolved, see the module's documentation).
    pub error: Vec<f64>,
    /// How many times the integrand was evaluated.
    pub evaluations: usize,
    /// Whether every component met the tolerance.
    pub converged: bool,
}

/// One panel: its bounds, where its values and error estimates are kept in
/// [`Refinement`]'s flat stores, and whether it can still be bisected.
struct Panel {
    a: f64,
    b: f64,
    /// Start of its `dims` values and of its `dims` error estimates in [`Refinement::values`]
    /// and [`Refinement::errors`].
    at: usize,
    /// Too narrow to bisect further in floating point.
    final_width: bool,
}

/// The state of one adaptive integration: the integrand, the panels and their numbers.
struct Refinement<F> {
    f: F,
    dims: usize,
    sample: Vec<f64>,
    /// The 7-point Gauss rule's sums of the panel being formed.
    gauss: Vec<f64>,
    panels: Vec<Panel>,
    values: Vec<f64>,
    errors: Vec<f64>,
    evaluations: usize,
}

impl<F: FnMut(f64, &mut [f64])> Refinement<F> {
    /// Adds the panel `[a, b]`: its Kronrod values and its estimates `|K − G|`. Returns its
    /// index.
    fn add_panel(&mut self, a: f64, b: f64) -> usize {
        let dims = self.dims;
        let (centre, half) = (0.5 * (a + b), 0.5 * (b - a));
        let at = self.values.len();
        self.values.resize(at + dims, 0.0);
        self.gauss.iter_mut().for_each(|g| *g = 0.0);
        let add = |refinement: &mut Self, x: f64, kronrod: f64, gauss: Option<f64>| {
            (refinement.f)(x, &mut refinement.sample);
            for j in 0..dims {
                let value = refinement.sample[j];
                refinement.values[at + j] += kronrod * value;
                if let Some(weight) = gauss {
                    refinement.gauss[j] += weight * value;
                }
            }
        };
        for (k, (&node, &weight)) in KRONROD_NODES.iter().zip(&KRONROD_WEIGHTS).enumerate() {
            let gauss = (k % 2 == 1 || k == 7).then(|| GAUSS_WEIGHTS[k / 2]);
            if node == 0.0 {
                add(self, centre, weight, gauss);
            } else {
                add(self, centre - half * node, weight, gauss);
                add(self, centre + half * node, weight, gauss);
            }
        }
        self.evaluations += PANEL_EVALUATIONS;
        for j in 0..dims {
            self.values[at + j] *= half;
            let gauss = half * self.gauss[j];
            self.errors.push((self.values[at + j] - gauss).abs());
        }
        let final_width = centre <= a || centre >= b || (b - a) <= 1e-13 * a.abs().max(b.abs());
        self.panels.push(Panel {
            a,
            b,
            at,
            final_width,
        });
        self.panels.len() - 1
    }

    /// The values of panel `index`.
    fn values_of(&self, index: usize) -> &[f64] {
        let at = self.panels[index].at;
        &self.values[at..at + self.dims]
    }

    /// The error estimates of panel `index`.
    fn errors_of(&self, index: usize) -> &[f64] {
        let at = self.panels[index].at;
        &self.errors[at..at + self.dims]
    }

    /// Bisects panel `index`.
    fn split(&mut self, index: usize) -> [usize; 2] {
        let (a, b) = (self.panels[index].a, self.panels[index].b);
        let middle = 0.5 * (a + b);
        [self.add_panel(a, middle), self.add_panel(middle, b)]
    }
}

/// How much of its component's tolerance `error` uses, at most over the components.
fn tolerance_share(errors: &[f64], targets: &[f64]) -> f64 {
    errors
        .iter()
        .zip(targets)
        .map(|(&error, &target)| {
            if target > 0.0 {
                error / target
            } else if error > 0.0 {
                f64::INFINITY
            } else {
                0.0
            }
        })
        .fold(0.0, f64::max)
}

/// `∫ f` over `[breaks[0], breaks[last]]`, adaptively, with an error estimate per component.
///
/// `f(x, out)` writes the `dims` components of the integrand at `x` into `out`. `breaks` are
/// the initial panels' bounds (sorted here; points closer than rounding are merged); each
/// panel is refined on its own, so a narrow peak at a break point is resolved from both sides.
pub fn integrate(
    f: impl FnMut(f64, &mut [f64]),
    dims: usize,
    breaks: &[f64],
    tolerance: Tolerance,
) -> VectorIntegral {
    let mut bounds: Vec<f64> = breaks.iter().copied().filter(|x| x.is_finite()).collect();
    bounds.sort_by(f64::total_cmp);
    bounds.dedup_by(|x, kept| (*x - *kept).abs() <= 4.0 * f64::EPSILON * kept.abs().max(1.0));
    let mut integral = VectorIntegral {
        value: vec![0.0; dims],
        error: vec![0.0; dims],
        evaluations: 0,
        converged: true,
    };
    if bounds.len() < 2 || dims == 0 {
        return integral;
    }
    let mut refinement = Refinement {
        f,
        dims,
        sample: vec![0.0; dims],
        gauss: vec![0.0; dims],
        panels: Vec::new(),
        values: Vec::new(),
        errors: Vec::new(),
        evaluations: 0,
    };
    let mut active = Vec::with_capacity(bounds.len() - 1);
    for pair in bounds.windows(2) {
        active.push(refinement.add_panel(pair[0], pair[1]));
    }
    let mut scores: Vec<(f64, usize)> = Vec::new();
    loop {
        integral.value.iter_mut().for_each(|x| *x = 0.0);
        integral.error.iter_mut().for_each(|x| *x = 0.0);
        for &index in &active {
            let (values, errors) = (refinement.values_of(index), refinement.errors_of(index));
            for j in 0..dims {
                integral.value[j] += values[j];
                integral.error[j] += errors[j];
            }
        }
        let targets: Vec<f64> = integral
            .value
            .iter()
            .map(|value| tolerance.relative * value.abs())
            .collect();
        if tolerance_share(&integral.error, &targets) <= 1.0 {
            integral.converged = true;
            break;
        }
        if refinement.evaluations >= tolerance.max_evaluations {
            integral.converged = false;
            break;
        }
        // The panels by how much of the tolerance they use, largest first; as many are split
        // as leave the rest within half of it.
        scores.clear();
        for &index in &active {
            if refinement.panels[index].final_width {
                continue;
            }
            let score = tolerance_share(refinement.errors_of(index), &targets);
            if score > 0.0 {
                scores.push((score, index));
            }
        }
        if scores.is_empty() {
            integral.converged = false;
            break;
        }
        scores.sort_by(|x, y| y.0.total_cmp(&x.0));
        let mut remaining = integral.error.clone();
        let mut chosen = 0;
        for &(_, index) in &scores {
            remaining
                .iter_mut()
                .zip(refinement.errors_of(index))
                .for_each(|(r, e)| *r -= e);
            chosen += 1;
            if tolerance_share(&remaining, &targets) <= 0.5 {
                break;
            }
        }
        let mut is_split = vec![false; refinement.panels.len()];
        for &(_, index) in &scores[..chosen] {
            is_split[index] = true;
        }
        active.retain(|&index| !is_split[index]);
        for &(_, index) in &scores[..chosen] {
            active.extend(refinement.split(index));
        }
    }
    integral.evaluations = refinement.evaluations;
    integral
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_kronrod_and_gauss_rules_integrate_their_degrees_exactly() {
        // On [−1, 1]: ∫ x^d = 2/(d+1) for even d, 0 for odd d (which the symmetric rules give
        // at any degree); K15 is exact to degree 22, G7 to degree 13, and neither beyond.
        let rule = |x_power: &dyn Fn(f64) -> f64| {
            let mut kronrod = 0.0;
            let mut gauss = 0.0;
            for (k, (&node, &weight)) in KRONROD_NODES.iter().zip(&KRONROD_WEIGHTS).enumerate() {
                let sum = if node == 0.0 {
                    x_power(0.0)
                } else {
                    x_power(-node) + x_power(node)
                };
                kronrod += weight * sum;
                if k % 2 == 1 || k == 7 {
                    gauss += GAUSS_WEIGHTS[k / 2] * sum;
                }
            }
            (kronrod, gauss)
        };
        let exact = |degree: i32| {
            if degree % 2 == 1 {
                0.0
            } else {
                2.0 / (f64::from(degree) + 1.0)
            }
        };
        for degree in 0..=24 {
            let (kronrod, gauss) = rule(&|x: f64| x.powi(degree));
            let (kronrod_error, gauss_error) = (
                (kronrod - exact(degree)).abs(),
                (gauss - exact(degree)).abs(),
            );
            let odd = degree % 2 == 1;
            assert_eq!(
                kronrod_error < 1e-15,
                odd || degree <= 22,
                "K15, degree {degree}: {kronrod_error}"
            );
            assert_eq!(
                gauss_error < 1e-15,
                odd || degree <= 13,
                "G7, degree {degree}: {gauss_error}"
            );
        }
    }

    #[test]
    fn lorentzian_peak_at_a_break_point() {
        // ∫_{-1}^{1} w / (x² + w²) dx = 2 atan(1/w), and x² on the side.
        for width in [1e-1, 1e-3, 1e-6] {
            let integral = integrate(
                |x, out| {
                    out[0] = width / (x * x + width * width);
                    out[1] = x * x;
                },
                2,
                &[-1.0, 0.0, 1.0],
                Tolerance {
                    relative: 1e-10,
                    max_evaluations: 1_000_000,
                },
            );
            let exact = 2.0 * (1.0 / width).atan();
            assert!(integral.converged);
            let error = (integral.value[0] - exact).abs();
            assert!(error < 1e-10 * exact, "width {width}: {error}");
            assert!(error <= 10.0 * integral.error[0].max(f64::EPSILON * exact));
            assert!((integral.value[1] - 2.0 / 3.0).abs() < 1e-14);
        }
    }
}
