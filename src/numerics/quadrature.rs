//! Adaptive quadrature of vector-valued integrands over an interval split at given break
//! points, with an error estimate for every component.
//!
//! Each panel `[a, b]` is integrated by the `n`-point Gauss–Legendre rule on the whole panel
//! (`W`) and on its two halves (`L + R`); `L + R` is the panel's value and `|W − (L + R)|`
//! its error estimate. For a smooth integrand the error of `L + R` is about `2^{1−2n}` times
//! that of `W`, so the estimate bounds the true error with a wide margin; where the
//! integrand is not yet resolved, `W` and `L + R` differ by the size of what is missed. The
//! panels whose estimates weigh most against the tolerance are bisected (their halves' rules
//! become the children's whole-panel rules) until every component's summed estimate is
//! within `relative × |value|`.
//!
//! What the estimate cannot see is a feature narrower than the nodes that lies inside one
//! panel, missed by both rules alike: the caller places break points at such features (the
//! resonances of a lightly damped car) so that no panel holds one unseen.

use std::f64::consts::PI;
use std::sync::OnceLock;

/// The `n`-point Gauss–Legendre rule on `[−1, 1]`: nodes ascending, and their weights.
#[derive(Clone, Debug, PartialEq)]
pub struct GaussLegendre {
    /// The roots of the Legendre polynomial `P_n`, ascending.
    pub nodes: Vec<f64>,
    /// The weights `2 / ((1 − x²) P_n′(x)²)`.
    pub weights: Vec<f64>,
}

impl GaussLegendre {
    /// The rule with `n ≥ 1` nodes, by Newton's method on `P_n` from the asymptotic guesses
    /// `cos(π (k + 3/4) / (n + 1/2))` (Abramowitz & Stegun 22.16.6), to the last bit. The
    /// rule integrates polynomials of degree `2n − 1` exactly.
    pub fn new(n: usize) -> Self {
        let n = n.max(1);
        let order = n as f64;
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        for k in 0..n.div_ceil(2) {
            let mut x = (PI * (k as f64 + 0.75) / (order + 0.5)).cos();
            let mut derivative = 1.0;
            for _ in 0..100 {
                let (value, slope) = legendre(n, x);
                derivative = slope;
                let step = value / slope;
                x -= step;
                if step.abs() <= 1e-16 {
                    break;
                }
            }
            let (_, slope) = legendre(n, x);
            if slope.is_finite() {
                derivative = slope;
            }
            let weight = 2.0 / ((1.0 - x * x) * derivative * derivative);
            // The guesses run from the largest root down; the rule is symmetric about 0.
            nodes[n - 1 - k] = x;
            nodes[k] = -x;
            weights[n - 1 - k] = weight;
            weights[k] = weight;
        }
        if n % 2 == 1 {
            nodes[n / 2] = 0.0;
        }
        Self { nodes, weights }
    }
}

/// `(P_n(x), P_n′(x))` by the three-term recurrence, for `|x| < 1`.
fn legendre(n: usize, x: f64) -> (f64, f64) {
    let (mut previous, mut current) = (1.0, x);
    for k in 2..=n {
        let k = k as f64;
        let next = ((2.0 * k - 1.0) * x * current - (k - 1.0) * previous) / k;
        previous = current;
        current = next;
    }
    let slope = n as f64 * (x * current - previous) / (x * x - 1.0);
    (current, slope)
}

/// The number of Gauss–Legendre nodes per panel half of [`integrate`]: degree 15 per half, so
/// that a panel as wide as a resonance's half-power band converges in one or two bisections.
pub const RULE_NODES: usize = 8;

/// The rule of [`RULE_NODES`] nodes, formed once.
fn rule() -> &'static GaussLegendre {
    static RULE: OnceLock<GaussLegendre> = OnceLock::new();
    RULE.get_or_init(|| GaussLegendre::new(RULE_NODES))
}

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

/// One panel: its bounds, where its halves' rule values and error estimates are kept in
/// [`Refinement`]'s flat stores, and whether it can still be bisected.
struct Panel {
    a: f64,
    b: f64,
    /// Start of its `2 × dims` halves' values (left half first) in [`Refinement::halves`].
    halves_at: usize,
    /// Start of its `dims` error estimates in [`Refinement::errors`].
    errors_at: usize,
    /// Too narrow to bisect further in floating point.
    final_width: bool,
}

/// The state of one adaptive integration: the integrand, the panels and their numbers.
struct Refinement<F> {
    f: F,
    dims: usize,
    rule: &'static GaussLegendre,
    sample: Vec<f64>,
    panels: Vec<Panel>,
    halves: Vec<f64>,
    errors: Vec<f64>,
    evaluations: usize,
}

impl<F: FnMut(f64, &mut [f64])> Refinement<F> {
    /// The rule on `[a, b]`, added into `out`.
    fn apply(&mut self, a: f64, b: f64, out: &mut [f64]) {
        let (middle, half) = (0.5 * (a + b), 0.5 * (b - a));
        for (&node, &weight) in self.rule.nodes.iter().zip(&self.rule.weights) {
            (self.f)(middle + half * node, &mut self.sample);
            for (total, value) in out.iter_mut().zip(&self.sample) {
                *total += half * weight * value;
            }
        }
        self.evaluations += self.rule.nodes.len();
    }

    /// Adds the panel `[a, b]` whose whole-panel rule values are `whole`: its halves are
    /// formed and its error estimates set. Returns its index.
    fn add_panel(&mut self, a: f64, b: f64, whole: &[f64]) -> usize {
        let dims = self.dims;
        let middle = 0.5 * (a + b);
        let mut left = vec![0.0; dims];
        let mut right = vec![0.0; dims];
        self.apply(a, middle, &mut left);
        self.apply(middle, b, &mut right);
        let errors_at = self.errors.len();
        self.errors.extend(
            whole
                .iter()
                .zip(left.iter().zip(&right))
                .map(|(w, (l, r))| (w - (l + r)).abs()),
        );
        let halves_at = self.halves.len();
        self.halves.extend_from_slice(&left);
        self.halves.extend_from_slice(&right);
        let final_width = middle <= a || middle >= b || (b - a) <= 1e-13 * a.abs().max(b.abs());
        self.panels.push(Panel {
            a,
            b,
            halves_at,
            errors_at,
            final_width,
        });
        self.panels.len() - 1
    }

    /// The halves' values of panel `index`: left, right.
    fn halves_of(&self, index: usize) -> (&[f64], &[f64]) {
        let at = self.panels[index].halves_at;
        self.halves[at..at + 2 * self.dims].split_at(self.dims)
    }

    /// The error estimates of panel `index`.
    fn errors_of(&self, index: usize) -> &[f64] {
        let at = self.panels[index].errors_at;
        &self.errors[at..at + self.dims]
    }

    /// Bisects panel `index`: its halves' rules are the children's whole-panel rules.
    fn split(&mut self, index: usize) -> [usize; 2] {
        let (a, b) = (self.panels[index].a, self.panels[index].b);
        let middle = 0.5 * (a + b);
        let (left, right) = self.halves_of(index);
        let (left, right) = (left.to_vec(), right.to_vec());
        [
            self.add_panel(a, middle, &left),
            self.add_panel(middle, b, &right),
        ]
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
        rule: rule(),
        sample: vec![0.0; dims],
        panels: Vec::new(),
        halves: Vec::new(),
        errors: Vec::new(),
        evaluations: 0,
    };
    let mut active = Vec::with_capacity(bounds.len() - 1);
    for pair in bounds.windows(2) {
        let mut whole = vec![0.0; dims];
        refinement.apply(pair[0], pair[1], &mut whole);
        active.push(refinement.add_panel(pair[0], pair[1], &whole));
    }
    let mut scores: Vec<(f64, usize)> = Vec::new();
    loop {
        integral.value.iter_mut().for_each(|x| *x = 0.0);
        integral.error.iter_mut().for_each(|x| *x = 0.0);
        for &index in &active {
            let (left, right) = refinement.halves_of(index);
            let errors = refinement.errors_of(index);
            for j in 0..dims {
                integral.value[j] += left[j] + right[j];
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
    fn gauss_legendre_integrates_its_degree_exactly() {
        for n in 1..=12 {
            let rule = GaussLegendre::new(n);
            for degree in 0..2 * n {
                let exact = if degree % 2 == 1 {
                    0.0
                } else {
                    2.0 / (degree as f64 + 1.0)
                };
                let sum: f64 = rule
                    .nodes
                    .iter()
                    .zip(&rule.weights)
                    .map(|(x, w)| w * x.powi(degree as i32))
                    .sum();
                assert!((sum - exact).abs() < 1e-14, "n {n}, degree {degree}: {sum}");
            }
            assert!(rule.nodes.windows(2).all(|pair| pair[0] < pair[1]));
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
