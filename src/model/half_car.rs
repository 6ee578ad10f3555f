//! The 4-DOF half car with fractional Kelvin suspensions and tires in the Laplace domain
//! (paper §3.3–3.4, with the signs of `docs/model.md`).
//!
//! Coordinates `X = [Zc, Θ, Z1, Z2]`: body bounce, pitch, front and rear axle. With
//! `S2 = k2 + h2 s^α`, `S4 = k4 + h4 s^α`, `T1 = k1 + h1 s^β`, `T3 = k3 + h3 s^β`, the equations of
//! motion (paper eqs. 13–16) become `M(s) X(s) = [0, 0, T1 Z01(s), T3 Z02(s)]ᵀ` with the symmetric
//! dynamic-stiffness matrix of [`HalfCar::dynamic_stiffness`].

use crate::model::params::Params;
use crate::numerics::series::{reciprocal, PowerSeries};
use nalgebra::{Matrix4, Vector4};
use num_complex::Complex64;

/// Index of each degree of freedom in `X`.
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
pub enum Dof {
    /// Body bounce zc, m.
    Bounce = 0,
    /// Body pitch θ, rad.
    Pitch = 1,
    /// Front axle z1, m.
    FrontAxle = 2,
    /// Rear axle z2, m.
    RearAxle = 3,
}

impl Dof {
    /// All four, in the order of `X`.
    pub const ALL: [Self; 4] = [Self::Bounce, Self::Pitch, Self::FrontAxle, Self::RearAxle];

    /// Short machine name as in the CLI's CSV header (`zc`, `theta`, `z1`, `z2`).
    pub fn key(self) -> &'static str {
        ["zc", "theta", "z1", "z2"][self as usize]
    }

    /// Human name.
    pub fn label(self) -> &'static str {
        [
            "body bounce zc",
            "body pitch θ",
            "front axle z1",
            "rear axle z2",
        ][self as usize]
    }

    /// Unit of the displacement (`m` or `rad`).
    pub fn unit(self) -> &'static str {
        if self == Self::Pitch {
            "rad"
        } else {
            "m"
        }
    }
}

/// Displacement, velocity or acceleration.
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
pub enum Derivative {
    /// `x`, m or rad.
    Displacement = 0,
    /// `x'`, m/s or rad/s.
    Velocity = 1,
    /// `x''`, m/s² or rad/s².
    Acceleration = 2,
}

impl Derivative {
    /// All three, by order.
    pub const ALL: [Self; 3] = [Self::Displacement, Self::Velocity, Self::Acceleration];

    /// The suffix of CSV column names: `""`, `"_v"`, `"_a"`.
    pub fn suffix(self) -> &'static str {
        ["", "_v", "_a"][self as usize]
    }

    /// The unit for a degree of freedom, e.g. `m/s²` or `rad/s`.
    pub fn unit(self, dof: Dof) -> &'static str {
        match (dof == Dof::Pitch, self) {
            (false, Self::Displacement) => "m",
            (false, Self::Velocity) => "m/s",
            (false, Self::Acceleration) => "m/s²",
            (true, Self::Displacement) => "rad",
            (true, Self::Velocity) => "rad/s",
            (true, Self::Acceleration) => "rad/s²",
        }
    }
}

/// One of the twelve response channels: a coordinate and one of its derivatives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Channel {
    /// The coordinate.
    pub dof: Dof,
    /// Displacement, velocity or acceleration.
    pub derivative: Derivative,
}

impl Channel {
    /// How many there are: four coordinates, three derivatives each.
    pub const COUNT: usize = 12;

    /// All twelve in the order of [`Channel::index`]: each coordinate's displacement,
    /// velocity and acceleration in turn.
    pub const ALL: [Self; Self::COUNT] = {
        let mut all = [Self {
            dof: Dof::Bounce,
            derivative: Derivative::Displacement,
        }; Self::COUNT];
        let mut index = 0;
        while index < Self::COUNT {
            all[index] = Self {
                dof: Dof::ALL[index / 3],
                derivative: Derivative::ALL[index % 3],
            };
            index += 1;
        }
        all
    };

    /// The channel's position in [`Channel::ALL`], `3 · dof + derivative`.
    pub const fn index(self) -> usize {
        3 * self.dof as usize + self.derivative as usize
    }

    /// Short machine name, `zc`, `zc_v`, `theta_a`, ….
    pub fn key(self) -> String {
        format!("{}{}", self.dof.key(), self.derivative.suffix())
    }
}

/// Which road input drives a response.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Wheel {
    /// The front wheel's input z01.
    Front = 0,
    /// The rear wheel's input z02.
    Rear = 1,
}

/// The half car's matrices, assembled once from [`Params`].
///
/// `M(s) = s² Mass + K0 + s^α Kα + s^β Kβ`, with the tire stiffness and damping also forming
/// the forcing `F(s) = [0, 0, T1 Z01, T3 Z02]ᵀ`.
#[derive(Clone, Debug, PartialEq)]
pub struct HalfCar {
    /// Suspension order α.
    pub alpha: f64,
    /// Tire order β.
    pub beta: f64,
    /// `diag(m, I, m1, m2)`.
    pub mass: Vector4<f64>,
    /// Stiffness part of `M(s)`.
    pub k0: Matrix4<f64>,
    /// Suspension-damping part (multiplies `s^α`).
    pub k_alpha: Matrix4<f64>,
    /// Tire-damping part (multiplies `s^β`).
    pub k_beta: Matrix4<f64>,
    a: f64,
    b: f64,
    k1: f64,
    k3: f64,
    h1: f64,
    h3: f64,
    k2: f64,
    k4: f64,
    h2: f64,
    h4: f64,
}

/// The element matrix of `M(s)` without the masses, for element impedances
/// `S2, S4` (suspensions) and `T1, T3` (tires): the matrix of `docs/model.md`.
fn stiffness_matrix<T>(s2: T, s4: T, t1: T, t3: T, a: f64, b: f64) -> Matrix4<T>
where
    T: nalgebra::Scalar
        + Copy
        + std::ops::Add<Output = T>
        + std::ops::Mul<f64, Output = T>
        + std::ops::Neg<Output = T>,
{
    let pitch_coupling = s2 * (-a) + s4 * b;
    Matrix4::new(
        s2 + s4,
        pitch_coupling,
        -s2,
        -s4,
        pitch_coupling,
        s2 * (a * a) + s4 * (b * b),
        s2 * a,
        s4 * (-b),
        -s2,
        s2 * a,
        s2 + t1,
        s2 * 0.0,
        -s4,
        s4 * (-b),
        s2 * 0.0,
        s4 + t3,
    )
}

impl HalfCar {
    /// Assembles the matrices of `params` (not validated here: see [`Params::validate`]).
    pub fn new(params: &Params) -> Self {
        let body = params.loaded_body();
        let (a, b) = (body.a_m, body.b_m);
        Self {
            alpha: params.alpha,
            beta: params.beta,
            mass: Vector4::new(
                body.mass_kg,
                body.inertia_kgm2,
                params.front_axle_mass_kg,
                params.rear_axle_mass_kg,
            ),
            k0: stiffness_matrix(
                params.k2_n_per_m,
                params.k4_n_per_m,
                params.k1_n_per_m,
                params.k3_n_per_m,
                a,
                b,
            ),
            k_alpha: stiffness_matrix(params.h2, params.h4, 0.0, 0.0, a, b),
            k_beta: stiffness_matrix(0.0, 0.0, params.h1, params.h3, a, b),
            a,
            b,
            k1: params.k1_n_per_m,
            k3: params.k3_n_per_m,
            h1: params.h1,
            h3: params.h3,
            k2: params.k2_n_per_m,
            k4: params.k4_n_per_m,
            h2: params.h2,
            h4: params.h4,
        }
    }

    /// The dynamic-stiffness matrix `M(s)` (`docs/model.md`; paper eq. 17–21 rearranged).
    pub fn dynamic_stiffness(&self, s: Complex64) -> Matrix4<Complex64> {
        let powers = FractionalPowers::new(s, self.alpha, self.beta);
        self.dynamic_stiffness_with(s, &powers)
    }

    fn dynamic_stiffness_with(
        &self,
        s: Complex64,
        powers: &FractionalPowers,
    ) -> Matrix4<Complex64> {
        let (s2, s4, t1, t3) = self.impedances(powers);
        let mut m = stiffness_matrix(s2, s4, t1, t3, self.a, self.b);
        for i in 0..4 {
            m[(i, i)] += s * s * self.mass[i];
        }
        m
    }

    /// `dM/ds = 2s Mass + α s^{α−1} Kα + β s^{β−1} Kβ`, for Newton's method on `det M`.
    pub fn dynamic_stiffness_derivative(&self, s: Complex64) -> Matrix4<Complex64> {
        let powers = FractionalPowers::new(s, self.alpha, self.beta);
        let d_alpha = self.alpha * powers.s_alpha / s;
        let d_beta = self.beta * powers.s_beta / s;
        let mut m = self.k_alpha.map(|v| d_alpha * v) + self.k_beta.map(|v| d_beta * v);
        for i in 0..4 {
            m[(i, i)] += 2.0 * s * self.mass[i];
        }
        m
    }

    fn impedances(&self, p: &FractionalPowers) -> (Complex64, Complex64, Complex64, Complex64) {
        (
            self.k2 + self.h2 * p.s_alpha,
            self.k4 + self.h4 * p.s_alpha,
            self.k1 + self.h1 * p.s_beta,
            self.k3 + self.h3 * p.s_beta,
        )
    }

    /// The receptances to each wheel's road input: `G_front = M⁻¹[0,0,T1,0]ᵀ` and
    /// `G_rear = M⁻¹[0,0,0,T3]ᵀ`, so that `X = G_front Z01 + G_rear Z02`. At `s = iω` they are
    /// the two columns of the FRF matrix `H(ω)` (paper eq. 29).
    ///
    /// Solved by eliminating the axles (each couples only to the body point above it), which
    /// leaves a 2×2 system for the body: a handful of complex operations per `s`.
    pub fn transfer(&self, s: Complex64) -> [Vector4<Complex64>; 2] {
        let powers = FractionalPowers::new(s, self.alpha, self.beta);
        self.transfer_with(s, &powers)
    }

    /// [`Self::transfer`] with `s^α`, `s^β` already computed.
    #[inline]
    pub(crate) fn transfer_with(
        &self,
        s: Complex64,
        powers: &FractionalPowers,
    ) -> [Vector4<Complex64>; 2] {
        let (s2, s4, t1, t3) = self.impedances(powers);
        let s_sq = s * s;
        let (a, b) = (self.a, self.b);
        // Axle rows: z1 = (f3 + S2 zc1)/D3, z2 = (f4 + S4 zc2)/D4; reciprocals are formed
        // once because this runs for every NILT node.
        let inv_d3 = reciprocal(self.mass[2] * s_sq + s2 + t1);
        let inv_d4 = reciprocal(self.mass[3] * s_sq + s4 + t3);
        // Suspension in series with (axle + tire), seen from the body.
        let e2 = s2 - s2 * s2 * inv_d3;
        let e4 = s4 - s4 * s4 * inv_d4;
        let m11 = self.mass[0] * s_sq + e2 + e4;
        let m12 = -a * e2 + b * e4;
        let m22 = self.mass[1] * s_sq + a * a * e2 + b * b * e4;
        let inv_det = reciprocal(m11 * m22 - m12 * m12);
        // The body's 2×2 solve for the right-hand side `(r1, r2)`, with the pull of each
        // suspension on its axle, `S2 zc1` and `S4 zc2`. Each wheel's input drives only its own
        // axle, so the other terms of the general solve are zero and are left out.
        let body = |r1: Complex64, r2: Complex64| {
            let zc = (m22 * r1 - m12 * r2) * inv_det;
            let theta = (m11 * r2 - m12 * r1) * inv_det;
            (zc, theta, s2 * (zc - a * theta), s4 * (zc + b * theta))
        };
        let g2 = s2 * t1 * inv_d3;
        let (zc, theta, front_pull, rear_pull) = body(g2, -a * g2);
        let front = Vector4::new(zc, theta, (t1 + front_pull) * inv_d3, rear_pull * inv_d4);
        let g4 = s4 * t3 * inv_d4;
        let (zc, theta, front_pull, rear_pull) = body(g4, b * g4);
        let rear = Vector4::new(zc, theta, front_pull * inv_d3, (t3 + rear_pull) * inv_d4);
        [front, rear]
    }

    /// Expansions at `s → ∞` of both receptances, `[wheel][dof]`, keeping the terms with
    /// exponent above `floor`, from the Neumann series
    /// `M⁻¹ = Σ_k (−1)^k s^{−2(k+1)} (Mass⁻¹ K(s))^k Mass⁻¹`.
    pub fn transfer_asymptotics(&self, floor: f64) -> [[PowerSeries; 4]; 2] {
        let tire = [(2usize, self.k1, self.h1), (3usize, self.k3, self.h3)];
        tire.map(|(row, k, h)| {
            // v_0 = Mass⁻¹ e_row T(s) s^{−2}
            let mut term: [PowerSeries; 4] = Default::default();
            term[row].add_term(-2.0, k / self.mass[row]);
            term[row].add_term(self.beta - 2.0, h / self.mass[row]);
            term[row] = term[row].scaled_shifted(1.0, 0.0, floor);
            let mut total = term.clone();
            while term.iter().any(|series| !series.is_empty()) {
                // v_{k+1} = −s^{−2} Mass⁻¹ (K0 + s^α Kα + s^β Kβ) v_k
                let mut next: [PowerSeries; 4] = Default::default();
                for (i, next_i) in next.iter_mut().enumerate() {
                    for (j, term_j) in term.iter().enumerate() {
                        for (matrix, shift) in [
                            (&self.k0, 0.0),
                            (&self.k_alpha, self.alpha),
                            (&self.k_beta, self.beta),
                        ] {
                            let entry = matrix[(i, j)];
                            if entry != 0.0 {
                                let part = term_j.scaled_shifted(
                                    -entry / self.mass[i],
                                    shift - 2.0,
                                    floor,
                                );
                                *next_i = next_i.add(&part);
                            }
                        }
                    }
                }
                for (total_i, next_i) in total.iter_mut().zip(&next) {
                    *total_i = total_i.add(next_i);
                }
                term = next;
            }
            total
        })
    }
}

/// `s^α` and `s^β` on the principal branch, sharing one logarithm.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FractionalPowers {
    pub s_alpha: Complex64,
    pub s_beta: Complex64,
}

impl FractionalPowers {
    pub fn new(s: Complex64, alpha: f64, beta: f64) -> Self {
        // Order ½ (the paper's default for both) is a square root: no logarithm, no
        // exponential.
        let power = |order: f64, log_s: &mut Option<Complex64>| {
            if order == 1.0 {
                s
            } else if order == 0.5 {
                crate::numerics::series::principal_sqrt(s)
            } else {
                (order * *log_s.get_or_insert_with(|| crate::numerics::series::principal_ln(s)))
                    .exp()
            }
        };
        let mut log_s = None;
        let s_alpha = power(alpha, &mut log_s);
        let s_beta = if beta == alpha {
            s_alpha
        } else {
            power(beta, &mut log_s)
        };
        Self { s_alpha, s_beta }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn channels_are_listed_at_their_index() {
        for (index, channel) in Channel::ALL.into_iter().enumerate() {
            assert_eq!(channel.index(), index);
        }
        assert_eq!(Channel::ALL[5].key(), "theta_a");
    }

    #[test]
    fn elimination_solves_the_full_system() {
        let car = HalfCar::new(&Params::default());
        for s in [
            Complex64::new(0.3, 5.0),
            Complex64::new(-0.5, 40.0),
            Complex64::new(2.0, -1.0),
        ] {
            let m = car.dynamic_stiffness(s);
            let p = FractionalPowers::new(s, car.alpha, car.beta);
            let [g_front, g_rear] = car.transfer(s);
            let f_front = Vector4::new(
                0.0.into(),
                0.0.into(),
                220000.0 + 400.0 * p.s_beta,
                0.0.into(),
            );
            let f_rear = Vector4::new(
                0.0.into(),
                0.0.into(),
                0.0.into(),
                220000.0 + 400.0 * p.s_beta,
            );
            assert!((m * g_front - f_front).norm() < 1e-9 * f_front.norm());
            assert!((m * g_rear - f_rear).norm() < 1e-9 * f_rear.norm());
            assert!((m - m.transpose()).norm() == 0.0, "M(s) is symmetric");
        }
    }

    #[test]
    fn asymptotics_match_the_transfer_at_large_s() {
        // The truncation error of the expansion must fall like |s|^floor: by 10^6 per decade
        // of |s| for floor = −6 (allowing one order for the first omitted exponent's constant).
        let car = HalfCar::new(&Params::default());
        let floor = -6.0;
        let series = car.transfer_asymptotics(floor);
        let error_at = |s: Complex64, wheel: usize, dof: usize| {
            let exact = car.transfer(s)[wheel][dof];
            let approx: Complex64 = series[wheel][dof]
                .terms()
                .iter()
                .map(|&(p, c)| c * (p * s.ln()).exp())
                .sum();
            ((exact - approx).norm(), exact.norm())
        };
        for wheel in 0..2 {
            for dof in 0..4 {
                let (e1, _) = error_at(Complex64::new(1.0, 2.0e3), wheel, dof);
                let (e2, _) = error_at(Complex64::new(1.0, 2.0e4), wheel, dof);
                assert!(e2 < e1 * 1e-5, "{wheel} {dof}: {e1:e} → {e2:e}");
            }
        }
    }
}
