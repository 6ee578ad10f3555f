//! The frequency weightings Wk, Wd and We of ISO 2631-1:1997 as the standard's rational
//! transfer functions (its Annex A), and the weighted accelerations of the seated passenger
//! formed from the body's bounce and pitch accelerations in the Laplace domain.
//!
//! They belong to the model because they are applied exactly, to the Laplace transforms of the
//! accelerations before the inverse transform (sinusoid and bump roads) or to each harmonic of
//! the random road; evaluating the weighted signals is `analysis::comfort::iso2631`'s job.

use crate::model::params::Params;
use crate::numerics::series::reciprocal;
use num_complex::Complex64;
use std::f64::consts::{FRAC_1_SQRT_2, TAU};

/// One of the standard's frequency weightings.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Weighting {
    /// Vertical (z) acceleration of a seated person (Table 3).
    Wk,
    /// Horizontal (x, y) acceleration of a seated person (Table 3).
    Wd,
    /// Rotational (roll, pitch, yaw) acceleration of a seated person (Table 4).
    We,
}

/// The corner frequencies (Hz) and quality factors of one weighting (ISO 2631-1 Table A.2).
/// `None` for the upward step means the weighting has none.
struct Corners {
    f3: f64,
    f4: f64,
    q4: f64,
    step: Option<(f64, f64, f64, f64)>,
}

/// Band limits of every weighting: a second-order Butterworth high pass at 0.4 Hz and low pass
/// at 100 Hz.
const F1_HZ: f64 = 0.4;
const F2_HZ: f64 = 100.0;

impl Weighting {
    /// All three, in the order of [`WeightedChannel::ALL`].
    pub const ALL: [Self; 3] = [Self::Wk, Self::Wd, Self::We];

    /// Its name, e.g. `"Wk"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Wk => "Wk",
            Self::Wd => "Wd",
            Self::We => "We",
        }
    }

    fn corners(self) -> Corners {
        match self {
            Self::Wk => Corners {
                f3: 12.5,
                f4: 12.5,
                q4: 0.63,
                step: Some((2.37, 0.91, 3.35, 0.91)),
            },
            Self::Wd => Corners {
                f3: 2.0,
                f4: 2.0,
                q4: 0.63,
                step: None,
            },
            Self::We => Corners {
                f3: 1.0,
                f4: 1.0,
                q4: 0.63,
                step: None,
            },
        }
    }

    /// The weighting's transfer function `W(s) = Hl(s) Hh(s) Ht(s) Hs(s)` (ISO 2631-1 A.2):
    /// band limiting `Hl = s²/(s² + ω1 s/Q1 + ω1²)`, `Hh = ω2²/(s² + ω2 s/Q1 + ω2²)` with
    /// `Q1 = 1/√2`; the acceleration–velocity transition `Ht = (1 + s/ω3)/(1 + s/(Q4 ω4) +
    /// s²/ω4²)`; the upward step `Hs = (1 + s/(Q5 ω5) + s²/ω5²)/(1 + s/(Q6 ω6) + s²/ω6²)·ω5²/ω6²`
    /// (Wk only).
    pub fn at(self, s: Complex64) -> Complex64 {
        self.band_limiting(s) * self.shaping(s)
    }

    /// `Hl(s) Hh(s)`, the same for every weighting. Quotients are formed by [`reciprocal`]
    /// (one real division) because the weighted transforms are sampled at every NILT node.
    fn band_limiting(self, s: Complex64) -> Complex64 {
        let w1 = TAU * F1_HZ;
        let w2 = TAU * F2_HZ;
        let q1 = FRAC_1_SQRT_2;
        let s2 = s * s;
        s2 * (w2 * w2) * reciprocal((s2 + s * (w1 / q1) + w1 * w1) * (s2 + s * (w2 / q1) + w2 * w2))
    }

    /// `Ht(s) Hs(s)`, the weighting's own shape.
    fn shaping(self, s: Complex64) -> Complex64 {
        let corners = self.corners();
        let s2 = s * s;
        let w3 = TAU * corners.f3;
        let w4 = TAU * corners.f4;
        let transition_numerator = 1.0 + s / w3;
        let transition_denominator = 1.0 + s / (corners.q4 * w4) + s2 / (w4 * w4);
        match corners.step {
            Some((f5, q5, f6, q6)) => {
                let (w5, w6) = (TAU * f5, TAU * f6);
                let step_numerator = (1.0 + s / (q5 * w5) + s2 / (w5 * w5)) * (w5 * w5 / (w6 * w6));
                let step_denominator = 1.0 + s / (q6 * w6) + s2 / (w6 * w6);
                transition_numerator
                    * step_numerator
                    * reciprocal(transition_denominator * step_denominator)
            }
            None => transition_numerator * reciprocal(transition_denominator),
        }
    }

    /// `[Wk(s), Wd(s), We(s)]` at once: they share the band limiting, so it is formed once
    /// (the inverse transform needs all three at thousands of nodes).
    pub fn all_at(s: Complex64) -> [Complex64; 3] {
        let band = Self::Wk.band_limiting(s);
        Self::ALL.map(|weighting| band * weighting.shaping(s))
    }

    /// `[|Wk(iω)|², |Wd(iω)|², |We(iω)|²]` in real arithmetic: each quadratic factor
    /// `c0 + c1 s + c2 s²` of [`Self::at`] has `|·|² = (c0 − c2 ω²)² + c1² ω²` on the imaginary
    /// axis (the random road's statistics need only the gains, at every quadrature node).
    pub fn all_squared_gains(omega: f64) -> [f64; 3] {
        let w2 = omega * omega;
        let quadratic = |c0: f64, c1: f64, c2: f64| (c0 - c2 * w2).powi(2) + c1 * c1 * w2;
        let (w1, w2_corner) = (TAU * F1_HZ, TAU * F2_HZ);
        let q1 = FRAC_1_SQRT_2;
        let band = w2 * w2 * w2_corner.powi(4)
            / (quadratic(w1 * w1, w1 / q1, 1.0)
                * quadratic(w2_corner * w2_corner, w2_corner / q1, 1.0));
        Self::ALL.map(|weighting| {
            let corners = weighting.corners();
            let (w3, w4) = (TAU * corners.f3, TAU * corners.f4);
            let transition = quadratic(1.0, 1.0 / w3, 0.0)
                / quadratic(1.0, 1.0 / (corners.q4 * w4), 1.0 / (w4 * w4));
            let step = match corners.step {
                Some((f5, q5, f6, q6)) => {
                    let (w5, w6) = (TAU * f5, TAU * f6);
                    quadratic(1.0, 1.0 / (q5 * w5), 1.0 / (w5 * w5)) * (w5 / w6).powi(4)
                        / quadratic(1.0, 1.0 / (q6 * w6), 1.0 / (w6 * w6))
                }
                None => 1.0,
            };
            band * transition * step
        })
    }

    /// `|W(i 2π f)|`, the weighting factor at frequency `f_hz`.
    pub fn gain(self, f_hz: f64) -> f64 {
        self.at(Complex64::new(0.0, TAU * f_hz)).norm()
    }
}

/// A weighted acceleration of the seated passenger that the model provides.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum WeightedChannel {
    /// Vertical acceleration of the seat, `zc'' − d θ''`, weighted by Wk (axis factor kz).
    SeatVertical,
    /// Fore-and-aft acceleration from pitch, `L θ''` as the paper takes it, weighted by Wd
    /// (axis factor kx).
    ForeAft,
    /// Pitch acceleration `θ''`, weighted by We (axis factor 0.4 m/rad for comfort).
    Pitch,
}

/// The weighted accelerations of [`WeightedChannel::ALL`] at some `s`, from the transforms of
/// the bounce and pitch accelerations and the weightings there, `[Wk(s), Wd(s), We(s)]` as
/// [`Weighting::all_at`] gives them: `Wk (zc'' − d θ'')`, `Wd (L θ'')`, `We θ''` with the seat
/// position `d` and passenger distance `L` of `params`.
pub fn weighted_accelerations(
    weightings: [Complex64; 3],
    bounce: Complex64,
    pitch: Complex64,
    params: &Params,
) -> [Complex64; 3] {
    let [wk, wd, we] = weightings;
    [
        wk * (bounce - params.loaded_seat_offset_m() * pitch),
        wd * (params.comfort_length_m * pitch),
        we * pitch,
    ]
}

impl WeightedChannel {
    /// All three, in the order in which responses and their evaluations store them.
    pub const ALL: [Self; 3] = [Self::SeatVertical, Self::ForeAft, Self::Pitch];

    /// The weighting applied.
    pub fn weighting(self) -> Weighting {
        Weighting::ALL[self as usize]
    }

    /// Short label for tables and legends.
    pub fn label(self) -> &'static str {
        match self {
            Self::SeatVertical => "seat vertical a_wz (Wk)",
            Self::ForeAft => "fore-aft a_wx (Wd)",
            Self::Pitch => "pitch a_wry (We)",
        }
    }

    /// Stable column name for CSV files.
    pub fn key(self) -> &'static str {
        match self {
            Self::SeatVertical => "awz",
            Self::ForeAft => "awx",
            Self::Pitch => "awry",
        }
    }

    /// Unit of the weighted acceleration.
    pub fn unit(self) -> &'static str {
        match self {
            Self::Pitch => "rad/s²",
            _ => "m/s²",
        }
    }
}
