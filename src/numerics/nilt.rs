//! FFT-based numerical inverse Laplace transform (Durbin/Crump series, Brančík's form, with
//! q-d acceleration of the tail), as the paper uses (its ref. 31).
//!
//! With period `2T`, `Ω = π/T` and abscissa `c`,
//!
//! ```text
//! f(t) ≈ (e^{ct}/T) [ F(c)/2 + Σ_{n≥1} Re{ F(c + inΩ) e^{inΩt} } ],
//! ```
//!
//! whose error is the aliasing `Σ_{k≥1} e^{−2ckT} f(t + 2kT)` (Durbin 1974): relative size
//! `Er = e^{−2cT}` for a bounded `f`. On the grid `t_k = k·2T/N` the first `N` terms for all `k`
//! are one FFT; the rest of the series, `Σ_{m≥0} F_{N+m} z^m` with `z = e^{−iΩt_k}`, is summed by
//! the q-d algorithm (de Hoog, Knight & Stokes 1982) as a continued fraction from `2P+1` more
//! samples. Only the first half period `[0, T]` is used: there the rounding errors, amplified
//! by `e^{ct}`, stay below `ε·Er^{−1/2}` (`docs/inversion.md` §1).

use num_complex::Complex64;
use rustfft::{Fft, FftPlanner};
use std::sync::Arc;

/// Order P of the q-d continued fraction (2P+1 tail samples), as Brančík's `niltv`/`niltm`.
pub const QD_ORDER: usize = 3;

/// The sampling of one inversion: output grid, period and abscissa.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct NiltGrid {
    /// FFT length N (the period `2T` holds `N` output steps).
    pub fft_len: usize,
    /// Output step, s: `2T / N`.
    pub dt: f64,
    /// Half period T, s.
    pub half_period: f64,
    /// Abscissa c of the Bromwich line, 1/s.
    pub abscissa: f64,
    /// Relative aliasing error `Er = e^{−2cT}` the abscissa was chosen for.
    pub relative_error: f64,
    /// Samples of the period that are output: `[0, output_len·dt)` lies within the first
    /// `window_fraction` of the period `2T`.
    pub output_len: usize,
}

impl NiltGrid {
    /// A grid with step `dt` whose first half period covers `[0, t_end]`, for aliasing error
    /// `relative_error` (`c = ln(1/Er)/(2T)`, the `niltv` choice for abscissa of convergence 0).
    ///
    /// The FFT length is the [fast length](fast_fft_len_at_least) at least `2·t_end/dt`: the
    /// internal window `[0, T]` then ends at or after `t_end`, never before it.
    pub fn covering(t_end: f64, dt: f64, relative_error: f64) -> Self {
        Self::covering_fraction(t_end, dt, relative_error, 0.5)
    }

    /// As [`Self::covering`], but `[0, t_end]` may fill the first `window_fraction` (≤ 0.8) of
    /// the period: a smaller FFT, at the price of rounding errors amplified by up to
    /// `e^{2cT·fraction} = Er^{−fraction}` at the window's end (1e−16·Er^{−0.65} ≈ 3e−10 for
    /// Er = 1e−10).
    pub fn covering_fraction(
        t_end: f64,
        dt: f64,
        relative_error: f64,
        window_fraction: f64,
    ) -> Self {
        let fraction = window_fraction.clamp(0.05, 0.8);
        let steps = (t_end / dt).round().max(1.0) as usize;
        let fft_len = fast_fft_len_at_least(((steps + 1) as f64 / fraction).ceil() as usize);
        let half_period = fft_len as f64 * dt / 2.0;
        Self {
            fft_len,
            dt,
            half_period,
            abscissa: (1.0 / relative_error).ln() / (2.0 * half_period),
            relative_error,
            output_len: ((fft_len as f64 * fraction).floor() as usize).max(steps + 1),
        }
    }

    /// Number of transform samples one inversion needs: `N + 2P + 1`.
    pub fn sample_count(&self) -> usize {
        self.fft_len + 2 * QD_ORDER + 1
    }

    /// The n-th node `s_n = c − inΩ` (the conjugate of the series node, as Brančík samples it).
    pub fn node(&self, n: usize) -> Complex64 {
        Complex64::new(
            self.abscissa,
            -(n as f64) * std::f64::consts::PI / self.half_period,
        )
    }
}

/// The FFT length used for at least `n` points: the smallest `2^a 3^b 5^c ≥ n` whose
/// power of two is at least `2^⌊log₂(n)/2⌋`.
///
/// Lengths with a small power of two are slow: rustfft's radix-5 and radix-3 passes cost more
/// per point than its radix-2 and radix-4 ones. For the default 4001 samples (at least 6156
/// points) the smallest smooth length, 6250 = 2·5⁵, took 33.6 µs per transform on the
/// development machine against 20.7 µs for 6400 = 2⁸·5² (AVX planner; 86 against 66 µs with
/// the scalar planner, which is what wasm gets). At thirteen sizes from 700 to 30 553 points
/// the rule's length was never slower than the smallest smooth one and within 14 % (AVX) or
/// 23 % (scalar) of the fastest of the next eight (`docs/inversion.md` §2).
pub fn fast_fft_len_at_least(n: usize) -> usize {
    let n = n.max(2);
    let least_power_of_two = 1_usize << (n.ilog2() / 2);
    (n..)
        .find(|&candidate| {
            let mut rest = candidate;
            for prime in [2, 3, 5] {
                while rest % prime == 0 {
                    rest /= prime;
                }
            }
            rest == 1 && candidate % least_power_of_two == 0
        })
        .unwrap_or(n)
}

/// Reusable FFT plans for inversions on one grid size.
pub struct Nilt {
    grid: NiltGrid,
    fft: Arc<dyn Fft<f64>>,
    scratch: Vec<Complex64>,
    /// `z_k = e^{−2πik/N}` for the output window as separate real and imaginary parts (the
    /// tail's loop over them vectorises), and `e^{ct_k}/T`; shared by all channels.
    z_re: Vec<f64>,
    z_im: Vec<f64>,
    growth: Vec<f64>,
    /// The same at every [`ESTIMATE_STRIDE`]-th output time, where the tail's error estimate
    /// is taken, gathered so that the loop over them vectorises; and room for the estimates.
    strided_z_re: Vec<f64>,
    strided_z_im: Vec<f64>,
    strided_growth: Vec<f64>,
    changes: Vec<f64>,
}

/// The change between the last two convergents (the tail's error estimate) varies slowly with
/// t: it is taken on every 16th output time (and the last), the tail itself on all.
const ESTIMATE_STRIDE: usize = 16;

impl std::fmt::Debug for Nilt {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Nilt").field("grid", &self.grid).finish()
    }
}

/// One inverted channel.
#[derive(Clone, Debug, PartialEq)]
pub struct Inverted {
    /// `f(t_k)` for `k = 0 … len−1`.
    pub values: Vec<f64>,
    /// Estimated absolute error bound over those samples: the change between the last two
    /// convergents of the tail's continued fraction, plus the aliasing `Er·max|f|`, plus the
    /// rounding `ε·e^{ct}·Σ|F_n|/T`.
    pub error_estimate: f64,
}

impl Nilt {
    /// Plans the FFT for `grid`.
    pub fn new(grid: NiltGrid, planner: &mut FftPlanner<f64>) -> Self {
        let fft = planner.plan_fft_forward(grid.fft_len);
        let scratch = vec![Complex64::new(0.0, 0.0); fft.get_inplace_scratch_len()];
        let half = grid.output_len;
        let step_angle = -2.0 * std::f64::consts::PI / grid.fft_len as f64;
        let z: Vec<Complex64> = (0..half)
            .map(|k| Complex64::from_polar(1.0, step_angle * k as f64))
            .collect();
        let growth: Vec<f64> = (0..half)
            .map(|k| (grid.abscissa * k as f64 * grid.dt).exp() / grid.half_period)
            .collect();
        let strided = |values: &[f64]| values.iter().step_by(ESTIMATE_STRIDE).copied().collect();
        let z_re: Vec<f64> = z.iter().map(|z| z.re).collect();
        let z_im: Vec<f64> = z.iter().map(|z| z.im).collect();
        Self {
            grid,
            fft,
            scratch,
            strided_z_re: strided(&z_re),
            strided_z_im: strided(&z_im),
            strided_growth: strided(&growth),
            changes: Vec::new(),
            z_re,
            z_im,
            growth,
        }
    }

    /// The grid this inverter was planned for.
    pub fn grid(&self) -> &NiltGrid {
        &self.grid
    }

    /// Inverts one channel. `samples[n] = F(grid.node(n))` for `n < grid.sample_count()`; the
    /// slice is overwritten. Returns `f` at the first `len` grid times
    /// (`len ≤ grid.output_len`).
    ///
    /// At `t = 0` the series gives the mean of `f(0⁺)` and the periodic extension's value
    /// `≈ 0`; like Brančík's codes this doubles it, which is exact when `f(0⁺) = 0` or when
    /// the original jumps there.
    pub fn invert(&mut self, samples: &mut [Complex64], len: usize) -> Inverted {
        let grid = self.grid;
        let n_fft = grid.fft_len;
        let len = len.min(grid.output_len);
        debug_assert_eq!(samples.len(), grid.sample_count());
        let f0 = samples[0].re;
        let magnitude_sum = l1_sum(samples);
        let tail = QdTail::new(&samples[n_fft..]);
        let (head, _) = samples.split_at_mut(n_fft);
        self.fft.process_with_scratch(head, &mut self.scratch);

        let strided = len.div_ceil(ESTIMATE_STRIDE);
        self.changes.resize(strided, 0.0);
        tail.changes(
            &self.strided_z_re[..strided],
            &self.strided_z_im[..strided],
            &mut self.changes,
        );
        let last = len - 1;
        let tail_change = self
            .changes
            .iter()
            .zip(&self.strided_growth)
            .map(|(change, growth)| growth * change)
            .fold(
                self.growth[last] * tail.change(self.z_re[last], self.z_im[last]),
                f64::max,
            );
        let mut values: Vec<f64> = head[..len].iter().map(|sum| sum.re).collect();
        tail.add_real_parts(&self.z_re[..len], &self.z_im[..len], &mut values);
        for (value, &growth) in values.iter_mut().zip(&self.growth) {
            *value = growth * (*value - 0.5 * f0);
        }
        if let Some(first) = values.first_mut() {
            *first *= 2.0;
        }
        let peak = crate::numerics::signal::abs_max(&values);
        let last_growth = self.growth[len.saturating_sub(1)];
        let rounding = f64::EPSILON * last_growth * magnitude_sum;
        Inverted {
            values,
            error_estimate: tail_change + grid.relative_error * peak + rounding,
        }
    }
}

/// The q-d continued fraction of the series tail `Σ_{m≥0} c_m z^m` from `c_0 … c_{2P}`, as the
/// ratios of polynomials in `z` of its last two convergents, `A_{2P}/B_{2P}` and
/// `A_{2P−1}/B_{2P−1}` (from `A_n = A_{n−1} + d_n z A_{n−2}`, likewise `B`; for P = 3 all four
/// have degree ≤ 3), so that each output time costs a few fixed-size dot products.
enum QdTail {
    /// `[A_last, B_last, A_previous, B_previous]`, coefficients by ascending power.
    Fraction([[Complex64; 4]; 4]),
    /// The plain partial sum `Σ c_m z^m`, when the rhombus broke down (a zero divisor).
    PartialSum([Complex64; 2 * QD_ORDER + 1]),
}

/// `Σ |re| + |im|` over `samples`, in four interleaved partial sums so that the additions do
/// not wait on each other (it feeds only the error estimate).
fn l1_sum(samples: &[Complex64]) -> f64 {
    let mut partial = [0.0_f64; 4];
    let chunks = samples.chunks_exact(4);
    let rest: f64 = chunks.remainder().iter().map(|s| s.l1_norm()).sum();
    for chunk in chunks {
        for (sum, sample) in partial.iter_mut().zip(chunk) {
            *sum += sample.l1_norm();
        }
    }
    partial.iter().sum::<f64>() + rest
}

/// `Σ c_i z^i` by Horner's rule at `z = zr + i zi`, in real arithmetic, as `(re, im)`.
#[inline(always)]
fn horner_split<const N: usize>(c: &[Complex64; N], zr: f64, zi: f64) -> (f64, f64) {
    let (mut re, mut im) = (c[N - 1].re, c[N - 1].im);
    for coefficient in c[..N - 1].iter().rev() {
        (re, im) = (
            re * zr - im * zi + coefficient.re,
            re * zi + im * zr + coefficient.im,
        );
    }
    (re, im)
}

impl QdTail {
    fn new(c: &[Complex64]) -> Self {
        let partial_sum = || {
            let mut sum = [Complex64::new(0.0, 0.0); 2 * QD_ORDER + 1];
            for (slot, &v) in sum.iter_mut().zip(c) {
                *slot = v;
            }
            Self::PartialSum(sum)
        };
        let Some(d) = qd_coefficients(c) else {
            return partial_sum();
        };
        let zero = Complex64::new(0.0, 0.0);
        let one = Complex64::new(1.0, 0.0);
        // A_{−1} = 0, A_0 = d_0; B_{−1} = 1, B_0 = 1.
        let (mut a_prev, mut a) = ([zero; 4], [d[0], zero, zero, zero]);
        let (mut b_prev, mut b) = ([one, zero, zero, zero], [one, zero, zero, zero]);
        for &dn in &d[1..] {
            let mut a_next = a;
            let mut b_next = b;
            for i in 0..3 {
                a_next[i + 1] += dn * a_prev[i];
                b_next[i + 1] += dn * b_prev[i];
            }
            // Degrees stay ≤ 3 for P = 3; a higher term would mean a longer fraction.
            if a_prev[3] != zero || b_prev[3] != zero {
                return partial_sum();
            }
            a_prev = std::mem::replace(&mut a, a_next);
            b_prev = std::mem::replace(&mut b, b_next);
        }
        Self::Fraction([a, b, a_prev, b_prev])
    }

    /// Adds the real part of the tail at each `z_k = z_re[k] + i z_im[k]` to `out[k]` (nothing
    /// where the fraction has a pole). Written out in real arithmetic over separate real and
    /// imaginary parts so that the loop over `k` vectorises: it runs for every output sample of
    /// every channel.
    fn add_real_parts(&self, z_re: &[f64], z_im: &[f64], out: &mut [f64]) {
        let points = out.iter_mut().zip(z_re.iter().zip(z_im));
        match self {
            Self::Fraction([a, b, _, _]) => {
                for (slot, (&zr, &zi)) in points {
                    let (a_re, a_im) = horner_split(a, zr, zi);
                    let (b_re, b_im) = horner_split(b, zr, zi);
                    let inverse_norm = 1.0 / (b_re * b_re + b_im * b_im);
                    let re = (a_re * b_re + a_im * b_im) * inverse_norm;
                    let im = (a_im * b_re - a_re * b_im) * inverse_norm;
                    *slot += if re.is_finite() && im.is_finite() {
                        re
                    } else {
                        0.0
                    };
                }
            }
            Self::PartialSum(c) => {
                for (slot, (&zr, &zi)) in points {
                    let (re, im) = horner_split(c, zr, zi);
                    *slot += if re.is_finite() && im.is_finite() {
                        re
                    } else {
                        0.0
                    };
                }
            }
        }
    }

    /// [`Self::change`] at each `z_k = z_re[k] + i z_im[k]`, into `out[k]`.
    fn changes(&self, z_re: &[f64], z_im: &[f64], out: &mut [f64]) {
        for (slot, (&zr, &zi)) in out.iter_mut().zip(z_re.iter().zip(z_im)) {
            *slot = self.change(zr, zi);
        }
    }

    /// The change between the last two convergents at `z = zr + i zi` (the last term, for a
    /// partial sum), in the 1-norm; infinite where either has a pole.
    #[inline(always)]
    fn change(&self, zr: f64, zi: f64) -> f64 {
        let quotient = |a: &[Complex64; 4], b: &[Complex64; 4]| {
            let (a_re, a_im) = horner_split(a, zr, zi);
            let (b_re, b_im) = horner_split(b, zr, zi);
            let inverse_norm = 1.0 / (b_re * b_re + b_im * b_im);
            (
                (a_re * b_re + a_im * b_im) * inverse_norm,
                (a_im * b_re - a_re * b_im) * inverse_norm,
            )
        };
        let (re, im, previous_re, previous_im) = match self {
            Self::Fraction([a, b, a_prev, b_prev]) => {
                let (re, im) = quotient(a, b);
                let (previous_re, previous_im) = quotient(a_prev, b_prev);
                (re, im, previous_re, previous_im)
            }
            Self::PartialSum(c) => {
                let (re, im) = horner_split(c, zr, zi);
                let last = c[2 * QD_ORDER] * Complex64::new(zr, zi).powu(2 * QD_ORDER as u32);
                (re, im, re - last.re, im - last.im)
            }
        };
        if [re, im, previous_re, previous_im]
            .iter()
            .all(|v| v.is_finite())
        {
            (re - previous_re).abs() + (im - previous_im).abs()
        } else {
            f64::INFINITY
        }
    }
}

/// The q-d algorithm (standard rhombus rules) for the corresponding continued fraction of
/// `Σ c_m z^m`: `d_0 = c_0`, `d_{2r−1} = −q_0^{(r)}`, `d_{2r} = −e_0^{(r)}`.
fn qd_coefficients(c: &[Complex64]) -> Option<Vec<Complex64>> {
    let terms = c.len();
    if terms < 3 || c.iter().any(|v| v.norm() == 0.0 || !v.is_finite()) {
        return None;
    }
    let order = (terms - 1) / 2;
    let mut d = Vec::with_capacity(2 * order + 1);
    d.push(c[0]);
    // q^{(1)}_i = c_{i+1}/c_i for i = 0 … 2P−1; e^{(0)}_i = 0.
    let mut q: Vec<Complex64> = (0..terms - 1).map(|i| c[i + 1] / c[i]).collect();
    let mut e: Vec<Complex64> = vec![Complex64::new(0.0, 0.0); terms];
    for r in 1..=order {
        // e^{(r)}_i = q^{(r)}_{i+1} − q^{(r)}_i + e^{(r−1)}_{i+1}
        let e_new: Vec<Complex64> = (0..q.len() - 1)
            .map(|i| q[i + 1] - q[i] + e[i + 1])
            .collect();
        d.push(-q[0]);
        d.push(-e_new[0]);
        // A zero e terminates the fraction: the approximant is exact from here on.
        if r == order || e_new.iter().any(|v| v.norm() <= 1e-13 * q[0].norm()) {
            break;
        }
        // q^{(r+1)}_i = q^{(r)}_{i+1} e^{(r)}_{i+1} / e^{(r)}_i
        let q_new: Vec<Complex64> = (0..e_new.len() - 1)
            .map(|i| q[i + 1] * e_new[i + 1] / e_new[i])
            .collect();
        q = q_new;
        e = e_new;
    }
    if d.iter().all(|v| v.is_finite()) {
        Some(d)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn qd_reproduces_a_geometric_series() {
        // Σ r^m z^m = 1/(1 − rz): the continued fraction is exact.
        let r = Complex64::new(0.6, 0.2);
        let c: Vec<Complex64> = (0..7).map(|m| r.powu(m)).collect();
        let tail = QdTail::new(&c);
        let z: Vec<Complex64> = (0..5)
            .map(|k| Complex64::from_polar(1.0, 0.7 * k as f64))
            .collect();
        let mut real_parts = vec![0.0; z.len()];
        let (z_re, z_im): (Vec<f64>, Vec<f64>) = z.iter().map(|z| (z.re, z.im)).unzip();
        tail.add_real_parts(&z_re, &z_im, &mut real_parts);
        for (value, z) in real_parts.iter().zip(&z) {
            assert!((value - (1.0 / (1.0 - r * z)).re).abs() < 1e-12);
            assert!(tail.change(z.re, z.im) < 1e-12);
        }
    }

    #[test]
    fn fft_lengths_are_smooth_with_a_large_power_of_two() {
        // 8100 = 2²·3⁴·5² and 6250 = 2·5⁵ are the smallest smooth lengths; their powers of
        // two are below 2^6.
        assert_eq!(fast_fft_len_at_least(8002), 8192);
        assert_eq!(fast_fft_len_at_least(6156), 6400);
        assert_eq!(fast_fft_len_at_least(1025), 1152);
        assert_eq!(fast_fft_len_at_least(700), 720);
        assert_eq!(fast_fft_len_at_least(1), 2);
        let grid = NiltGrid::covering(20.0, 0.005, 1e-10);
        assert!(grid.half_period >= 20.0);
    }
}
