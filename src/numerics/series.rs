//! Generalised power series `Σ c_k s^{p_k}` in real (fractional) exponents, for the large-|s|
//! behaviour of transfer functions.
//!
//! The half car's transforms are built from `s²`, `s^α` and `s^β`, so their expansions at
//! `s → ∞` are sums of powers whose exponents are integers plus multiples of α and β. A slowly
//! decaying transform (an acceleration decays like `s^{β−1}` or `s^{β−2}`) makes the Fourier
//! series of an FFT-based inverse Laplace transform converge slowly; subtracting the leading
//! terms of this expansion in a form with a closed-form inverse (see [`SingularPart`]) leaves a
//! remainder that decays fast and inverts accurately.

use num_complex::Complex64;

/// Exponents closer than this are the same power.
const SAME_EXPONENT: f64 = 1e-9;

/// A truncated series `Σ c_k s^{p_k}`, exponents strictly decreasing, all above a floor.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PowerSeries {
    /// `(exponent, coefficient)` pairs, exponents decreasing.
    terms: Vec<(f64, f64)>,
}

impl PowerSeries {
    /// The empty (zero) series.
    pub fn zero() -> Self {
        Self::default()
    }

    /// The single term `c s^p`.
    pub fn monomial(exponent: f64, coefficient: f64) -> Self {
        let mut series = Self::zero();
        series.add_term(exponent, coefficient);
        series
    }

    /// The terms, exponents decreasing.
    pub fn terms(&self) -> &[(f64, f64)] {
        &self.terms
    }

    /// Whether there are no (non-zero) terms.
    pub fn is_empty(&self) -> bool {
        self.terms.is_empty()
    }

    /// Adds `c s^p`, merging with an existing equal power.
    pub fn add_term(&mut self, exponent: f64, coefficient: f64) {
        if coefficient == 0.0 {
            return;
        }
        match self
            .terms
            .iter()
            .position(|&(p, _)| p <= exponent + SAME_EXPONENT)
        {
            Some(i) if (self.terms[i].0 - exponent).abs() <= SAME_EXPONENT => {
                self.terms[i].1 += coefficient;
                if self.terms[i].1 == 0.0 {
                    self.terms.remove(i);
                }
            }
            Some(i) => self.terms.insert(i, (exponent, coefficient)),
            None => self.terms.push((exponent, coefficient)),
        }
    }

    /// `self + other`.
    pub fn add(&self, other: &Self) -> Self {
        let mut sum = self.clone();
        for &(p, c) in &other.terms {
            sum.add_term(p, c);
        }
        sum
    }

    /// `factor · s^shift · self`, dropping terms whose exponent falls to `floor` or below.
    pub fn scaled_shifted(&self, factor: f64, shift: f64, floor: f64) -> Self {
        let mut out = Self::zero();
        for &(p, c) in &self.terms {
            if p + shift > floor {
                out.add_term(p + shift, c * factor);
            }
        }
        out
    }

    /// `self · other`, dropping terms with exponent at or below `floor`.
    pub fn mul(&self, other: &Self, floor: f64) -> Self {
        let mut out = Self::zero();
        for &(p, c) in &self.terms {
            for &(q, d) in &other.terms {
                if p + q > floor {
                    out.add_term(p + q, c * d);
                }
            }
        }
        out
    }
}

/// One subtracted term `c (s+λ)^p`, whose original is `c t^{−p−1} e^{−λt} / Γ(−p)`.
///
/// For `p = 0` the original is `c δ(t)`: nothing for `t > 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShiftedPower {
    /// The exponent p (≤ 0).
    pub exponent: f64,
    /// The coefficient c.
    pub coefficient: f64,
}

/// The part of a transform that is subtracted before the FFT inversion and added back in
/// closed form: `Σ c_k (s+λ)^{p_k}`, matching the transform's expansion at `s → ∞` down to
/// (but not including) the exponent floor.
#[derive(Clone, Debug, PartialEq)]
pub struct SingularPart {
    /// The shift λ > 0, 1/s: it keeps the subtracted originals decaying.
    pub lambda: f64,
    /// The subtracted terms.
    pub terms: Vec<ShiftedPower>,
}

impl SingularPart {
    /// Chooses terms `c_k (s+λ)^{p_k}` greedily so that `expansion − Σ c_k (s+λ)^{p_k}` has no
    /// term with exponent above `floor`.
    ///
    /// Each step removes the leading term `c s^p` with `c (s+λ)^p = c Σ_j C(p,j) λ^j s^{p−j}`
    /// (binomial series, valid for `|s| > λ`) and carries the lower powers that this
    /// introduces to the next steps.
    pub fn fit(expansion: &PowerSeries, lambda: f64, floor: f64) -> Self {
        let mut residual = expansion.clone();
        let mut terms = Vec::new();
        let scale = expansion
            .terms()
            .iter()
            .fold(0.0_f64, |acc, &(_, c)| acc.max(c.abs()));
        while let Some(&(p, c)) = residual.terms().first() {
            if p <= floor {
                break;
            }
            if c.abs() <= scale * 1e-15 {
                // A cancellation left rounding noise: drop it rather than fit it.
                residual.terms.remove(0);
                continue;
            }
            terms.push(ShiftedPower {
                exponent: p,
                coefficient: c,
            });
            let mut binomial = 1.0;
            let mut lambda_power = 1.0;
            let mut j = 0.0;
            while p - j > floor {
                residual.add_term(p - j, -c * binomial * lambda_power);
                binomial *= (p - j) / (j + 1.0);
                lambda_power *= lambda;
                j += 1.0;
            }
            // The leading term cancels exactly; remove any rounding remnant.
            if let Some(&(p0, _)) = residual.terms().first() {
                if (p0 - p).abs() <= SAME_EXPONENT {
                    residual.terms.remove(0);
                }
            }
        }
        Self { lambda, terms }
    }

    /// `s · self`, again as shifted powers: `s (s+λ)^p = (s+λ)^{p+1} − λ (s+λ)^p`. Its original
    /// is the time derivative of this part's original (which vanishes at `t = 0` when all
    /// exponents are below −1).
    pub fn times_s(&self) -> Self {
        let mut series = PowerSeries::zero();
        for term in &self.terms {
            series.add_term(term.exponent + 1.0, term.coefficient);
            series.add_term(term.exponent, -self.lambda * term.coefficient);
        }
        Self {
            lambda: self.lambda,
            terms: series
                .terms()
                .iter()
                .map(|&(exponent, coefficient)| ShiftedPower {
                    exponent,
                    coefficient,
                })
                .collect(),
        }
    }

    /// `Σ c_k (s+λ)^{p_k}` at `s`, given `ln(s+λ)`.
    pub fn eval_with_log(&self, log_s_plus_lambda: Complex64) -> Complex64 {
        self.terms
            .iter()
            .map(|term| term.coefficient * (term.exponent * log_s_plus_lambda).exp())
            .sum()
    }

    /// The original `Σ c_k t^{−p_k−1} e^{−λt} / Γ(−p_k)` at `t > 0`. Terms with `p = 0` are
    /// impulses at `t = 0` and contribute nothing here.
    pub fn original(&self, t: f64) -> f64 {
        if t <= 0.0 {
            return self.value_at_zero();
        }
        let decay = (-self.lambda * t).exp();
        if decay == 0.0 {
            return 0.0;
        }
        let log_t = t.ln();
        self.terms
            .iter()
            .filter(|term| term.exponent < 0.0)
            .map(|term| {
                let order = -term.exponent;
                term.coefficient * ((order - 1.0) * log_t).exp() / libm::tgamma(order)
            })
            .sum::<f64>()
            * decay
    }

    /// The right limit of the original at `t = 0⁺` of its bounded terms (`p ≤ −1`): terms
    /// with `−1 < p ≤ 0` are unbounded there and left out (see [`Self::is_unbounded_at_zero`]).
    pub fn value_at_zero(&self) -> f64 {
        self.terms
            .iter()
            .filter(|term| (term.exponent + 1.0).abs() <= SAME_EXPONENT)
            .map(|term| term.coefficient)
            .sum()
    }

    /// Whether the original is unbounded (or an impulse) at `t = 0`.
    pub fn is_unbounded_at_zero(&self) -> bool {
        self.terms
            .iter()
            .any(|term| term.exponent > -1.0 + SAME_EXPONENT)
    }
}

/// The principal logarithm `ln|z| + i arg z`, with `ln|z| = ½ ln(re² + im²)`: cheaper than
/// `Complex::ln` (no `hypot`) and exact enough for the arguments here (|z| between 1e−150 and
/// 1e150).
pub fn principal_ln(z: Complex64) -> Complex64 {
    Complex64::new(0.5 * (z.re * z.re + z.im * z.im).ln(), z.im.atan2(z.re))
}

/// `1/z` with one real division (num-complex's takes two).
#[inline]
pub fn reciprocal(z: Complex64) -> Complex64 {
    let scale = 1.0 / z.norm_sqr();
    Complex64::new(z.re * scale, -z.im * scale)
}

/// The principal square root, from `|z| = sqrt(re² + im²)` and two real square roots (no
/// logarithm, no trigonometry); the cut is the negative real axis, whose upper side
/// (`im = +0`) maps to the positive imaginary axis, as [`principal_ln`] has it.
pub fn principal_sqrt(z: Complex64) -> Complex64 {
    let modulus = (z.re * z.re + z.im * z.im).sqrt();
    if z.re >= 0.0 {
        let t = (0.5 * (modulus + z.re)).sqrt();
        if t == 0.0 {
            return Complex64::new(0.0, 0.0);
        }
        Complex64::new(t, z.im / (2.0 * t))
    } else {
        let t = (0.5 * (modulus - z.re)).sqrt();
        Complex64::new(z.im.abs() / (2.0 * t), t.copysign(z.im))
    }
}

/// The distinct exponents of several [`SingularPart`]s with a common λ, grouped so that all
/// powers `(s+λ)^p` (or `t^{−p−1}/Γ(−p)`) cost one exponential per group: exponents that differ
/// by whole numbers follow from each other by multiplying with `(s+λ)^{−1}` (or `t`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ShiftedPowerBasis {
    /// Groups `(top exponent, count)`: exponents `top, top−1, …, top−count+1`.
    groups: Vec<(f64, usize)>,
    /// How each group's top power is formed, decided once rather than at every node.
    starts: Vec<GroupStart>,
    /// `1/Γ(−p)` for every basis exponent, in basis order.
    inverse_gamma: Vec<f64>,
}

impl ShiftedPowerBasis {
    /// The basis holding every exponent of `parts`.
    pub fn new<'a>(parts: impl IntoIterator<Item = &'a SingularPart>) -> Self {
        let mut exponents: Vec<f64> = parts
            .into_iter()
            .flat_map(|part| part.terms.iter().map(|term| term.exponent))
            .collect();
        exponents.sort_by(|x, y| y.total_cmp(x));
        let mut groups: Vec<(f64, usize)> = Vec::new();
        for p in exponents {
            let known = groups.iter_mut().find(|(top, _)| {
                let steps = top - p;
                (steps - steps.round()).abs() <= SAME_EXPONENT && steps > -SAME_EXPONENT
            });
            match known {
                Some((top, count)) => {
                    let index = (*top - p).round() as usize;
                    *count = (*count).max(index + 1);
                }
                None => groups.push((p, 1)),
            }
        }
        let inverse_gamma = groups
            .iter()
            .flat_map(|&(top, count)| (0..count).map(move |k| top - k as f64))
            .map(|p| {
                let gamma = libm::tgamma(-p);
                if gamma.is_finite() {
                    1.0 / gamma
                } else {
                    0.0
                }
            })
            .collect();
        Self {
            starts: groups.iter().map(|&(top, _)| GroupStart::of(top)).collect(),
            groups,
            inverse_gamma,
        }
    }

    /// Number of basis powers.
    pub fn len(&self) -> usize {
        self.inverse_gamma.len()
    }

    /// Whether the basis is empty.
    pub fn is_empty(&self) -> bool {
        self.inverse_gamma.is_empty()
    }

    /// The position of exponent `p` in the basis.
    pub fn index_of(&self, p: f64) -> Option<usize> {
        let mut offset = 0;
        for &(top, count) in &self.groups {
            let steps = top - p;
            if (steps - steps.round()).abs() <= SAME_EXPONENT
                && steps > -SAME_EXPONENT
                && (steps.round() as usize) < count
            {
                return Some(offset + steps.round() as usize);
            }
            offset += count;
        }
        None
    }

    /// `out[i] = (s+λ)^{p_i}` for `shifted = s+λ` (principal branch). Integer and
    /// half-integer exponents (all of them when α, β ∈ {½, 1}) take no logarithm.
    pub fn fill_laplace(&self, shifted: Complex64, out: &mut [Complex64]) {
        let inverse = reciprocal(shifted);
        let mut log = None;
        let mut sqrt = None;
        let mut offset = 0;
        for (&(top, count), &start) in self.groups.iter().zip(&self.starts) {
            let mut value = match start {
                GroupStart::Whole(power) => inverse.powi(power),
                GroupStart::Half(power) => {
                    inverse.powi(power) * *sqrt.get_or_insert_with(|| principal_sqrt(shifted))
                }
                GroupStart::General => {
                    (top * *log.get_or_insert_with(|| principal_ln(shifted))).exp()
                }
            };
            for slot in &mut out[offset..offset + count] {
                *slot = value;
                value *= inverse;
            }
            offset += count;
        }
    }

    /// `out[i] = t^{−p_i−1} e^{−λt} / Γ(−p_i)` for `t > 0` (zero for `p_i = 0`, an impulse).
    pub fn fill_time(&self, t: f64, lambda: f64, out: &mut [f64]) {
        let log_t = t.ln();
        let mut offset = 0;
        for &(top, count) in &self.groups {
            let mut value = ((-top - 1.0) * log_t - lambda * t).exp();
            for (slot, inverse_gamma) in out[offset..offset + count]
                .iter_mut()
                .zip(&self.inverse_gamma[offset..offset + count])
            {
                *slot = value * inverse_gamma;
                value *= t;
            }
            offset += count;
        }
    }
}

/// How [`ShiftedPowerBasis::fill_laplace`] forms the top power `z^top` of a group.
#[derive(Clone, Copy, Debug, PartialEq)]
enum GroupStart {
    /// `top` is a whole number: `(1/z)^k` with `k = −top`.
    Whole(i32),
    /// `top` is a whole number plus ½: `(1/z)^k √z` with `k = −floor(top)`.
    Half(i32),
    /// Any other exponent: `exp(top · ln z)`.
    General,
}

impl GroupStart {
    /// Integer and half-integer exponents (all of them when α, β ∈ {½, 1}) take no logarithm.
    fn of(top: f64) -> Self {
        let doubled = 2.0 * top;
        if doubled == doubled.round() && top.abs() < 64.0 {
            let power = -(top.floor() as i32);
            if doubled.round() as i64 % 2 == 0 {
                Self::Whole(power)
            } else {
                Self::Half(power)
            }
        } else {
            Self::General
        }
    }
}

/// A [`SingularPart`] as sparse coefficients over a [`ShiftedPowerBasis`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BasisCombination {
    entries: Vec<(usize, f64)>,
}

impl BasisCombination {
    /// Expresses `part` over `basis` (which must contain its exponents).
    pub fn new(part: &SingularPart, basis: &ShiftedPowerBasis) -> Self {
        Self {
            entries: part
                .terms
                .iter()
                .filter_map(|term| Some((basis.index_of(term.exponent)?, term.coefficient)))
                .collect(),
        }
    }

    /// `Σ c_i values[i]` for complex values.
    pub fn combine_complex(&self, values: &[Complex64]) -> Complex64 {
        self.entries.iter().map(|&(i, c)| c * values[i]).sum()
    }

    /// Adds the coefficients into `row`, a dense vector over the basis.
    pub fn add_to(&self, row: &mut [f64]) {
        for &(i, c) in &self.entries {
            row[i] += c;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_roots_and_logs_agree_with_the_generic_ones() {
        for z in [
            Complex64::new(0.3, 5.0),
            Complex64::new(-2.0, 0.5),
            Complex64::new(-2.0, -0.5),
            Complex64::new(-3.0, 0.0),
            Complex64::new(7.0, -1e-3),
        ] {
            assert!((principal_sqrt(z) - z.sqrt()).norm() < 1e-15 * z.norm().sqrt());
            assert!((principal_ln(z) - z.ln()).norm() < 1e-15 * z.ln().norm());
        }
        // The shifted-power basis with mixed exponents against direct powers.
        let part = SingularPart {
            lambda: 1.0,
            terms: vec![
                ShiftedPower {
                    exponent: -0.5,
                    coefficient: 1.0,
                },
                ShiftedPower {
                    exponent: -2.0,
                    coefficient: 2.0,
                },
                ShiftedPower {
                    exponent: -1.3,
                    coefficient: 3.0,
                },
                ShiftedPower {
                    exponent: -2.3,
                    coefficient: 4.0,
                },
            ],
        };
        let basis = ShiftedPowerBasis::new([&part]);
        let combination = BasisCombination::new(&part, &basis);
        let shifted = Complex64::new(1.5, -40.0);
        let mut values = vec![Complex64::new(0.0, 0.0); basis.len()];
        basis.fill_laplace(shifted, &mut values);
        let direct = part.eval_with_log(shifted.ln());
        assert!((combination.combine_complex(&values) - direct).norm() < 1e-14 * direct.norm());
    }

    #[test]
    fn terms_merge_and_stay_sorted() {
        let mut s = PowerSeries::zero();
        s.add_term(-2.0, 1.0);
        s.add_term(-1.5, 2.0);
        s.add_term(-3.0, 3.0);
        s.add_term(-2.0, 0.5);
        assert_eq!(s.terms(), &[(-1.5, 2.0), (-2.0, 1.5), (-3.0, 3.0)]);
        s.add_term(-1.5, -2.0);
        assert_eq!(s.terms()[0].0, -2.0);
    }

    #[test]
    fn fitted_part_matches_expansion_at_large_s() {
        // 1/(s^0.5 (s+3)) = s^-1.5 (1 - 3/s + 9/s² - …): the fit must reproduce it to
        // O(s^floor) at large |s|.
        let mut expansion = PowerSeries::zero();
        for j in 0..6 {
            expansion.add_term(-1.5 - j as f64, (-3.0_f64).powi(j));
        }
        let part = SingularPart::fit(&expansion, 2.0, -4.0);
        for &s in &[Complex64::new(1.0, 1.0e3), Complex64::new(1.0, 1.0e4)] {
            let exact = 1.0 / (s.sqrt() * (s + 3.0));
            let difference = (exact - part.eval_with_log((s + 2.0).ln())).norm();
            // The remainder is O(|s|^-4.5): it falls by 10^4.5 per decade.
            assert!(
                difference < 5.0 * s.norm().powf(-4.5),
                "{difference:e} at {s}"
            );
        }
    }
}
