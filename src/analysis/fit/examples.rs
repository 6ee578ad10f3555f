//! The example measurements shipped in `assets/data/`, made here from stated parameters,
//! noise and seeds, so that anyone can regenerate them (a test checks they are unchanged).
//!
//! The noise is Gaussian from the SplitMix64 stream of the random road: on a table, a complex
//! error of `noise × |K*|` on each point; on a rig record, `noise` times the amplitude on
//! each force sample and a tenth of that on each displacement sample.

use super::models::Model;
use crate::model::iso8608::SplitMix64;
use std::f64::consts::TAU;
use std::fmt::Write;

/// One example file: its name in `assets/data/` and its text.
#[derive(Clone, Debug, PartialEq)]
pub struct ExampleFile {
    /// The file name.
    pub name: &'static str,
    /// The CSV text.
    pub text: String,
}

/// How an example element is measured and written.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Format {
    /// `f_hz,storage_n_per_m,loss_n_per_m`.
    StorageLoss,
    /// `f_hz,magnitude_n_per_m,loss_angle_deg`.
    MagnitudeAngle,
    /// `t_s,x_m,f_n,test`: harmonic tests of this many periods, samples per period and
    /// displacement amplitude (m), the force the element's steady state.
    RigRecords {
        /// Periods per test.
        periods: usize,
        /// Samples per period.
        samples_per_period: usize,
        /// Displacement amplitude, m.
        amplitude_m: f64,
    },
}

/// The recipe of one example: the element, the frequencies, the noise and the seed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Recipe {
    /// The file name.
    pub name: &'static str,
    /// The generating model.
    pub model: Model,
    /// Its parameters, in the order of [`Model::param_names`].
    pub params: &'static [f64],
    /// Lowest and highest frequency, Hz, log-spaced.
    pub band_hz: (f64, f64),
    /// Number of frequencies.
    pub frequencies: usize,
    /// Relative noise level (0.01 is 1 %).
    pub noise: f64,
    /// Seed of the noise.
    pub seed: u64,
    /// How the file is written.
    pub format: Format,
}

/// The shipped examples; `assets/data/README.md` lists the same.
pub const RECIPES: [Recipe; 4] = [
    Recipe {
        name: "fractional-damper.csv",
        model: Model::Kelvin,
        params: &[21000.0, 3500.0, 0.6],
        band_hz: (0.5, 20.0),
        frequencies: 8,
        noise: 0.01,
        seed: 1,
        format: Format::StorageLoss,
    },
    Recipe {
        name: "rubber-mount.csv",
        model: Model::Zener,
        params: &[200_000.0, 1_000_000.0, 0.01, 0.4],
        band_hz: (0.1, 100.0),
        frequencies: 12,
        noise: 0.01,
        seed: 2,
        format: Format::MagnitudeAngle,
    },
    Recipe {
        name: "viscous-damper.csv",
        model: Model::Viscous,
        params: &[15000.0, 1500.0],
        band_hz: (0.5, 20.0),
        frequencies: 8,
        noise: 0.01,
        seed: 3,
        format: Format::RigRecords {
            periods: 6,
            samples_per_period: 50,
            amplitude_m: 0.005,
        },
    },
    Recipe {
        name: "fractional-damper-rear.csv",
        model: Model::Kelvin,
        params: &[18000.0, 2800.0, 0.6],
        band_hz: (0.5, 10.0),
        frequencies: 6,
        noise: 0.01,
        seed: 4,
        format: Format::RigRecords {
            periods: 5,
            samples_per_period: 40,
            amplitude_m: 0.01,
        },
    },
];

/// Every shipped example, generated.
pub fn example_files() -> Vec<ExampleFile> {
    RECIPES
        .iter()
        .map(|recipe| ExampleFile {
            name: recipe.name,
            text: recipe.generate(),
        })
        .collect()
}

/// A standard normal number by Box–Muller from two uniform ones.
struct Gaussian(SplitMix64);

impl Gaussian {
    fn next(&mut self) -> f64 {
        // 1 − u lies in (0, 1], so its logarithm is finite.
        let (u, v) = (1.0 - self.0.next_unit(), self.0.next_unit());
        (-2.0 * u.ln()).sqrt() * (TAU * v).cos()
    }
}

/// `value` rounded to `digits` significant digits, written shortest: the files stay readable
/// and their text does not hang on the last bits of the arithmetic.
fn significant(value: f64, digits: i32) -> f64 {
    if value == 0.0 || !value.is_finite() {
        return value;
    }
    let scale = 10f64.powi(digits - 1 - value.abs().log10().floor() as i32);
    (value * scale).round() / scale
}

impl Recipe {
    /// The frequencies, log-spaced over the band, ends included.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        let (low, high) = self.band_hz;
        (0..self.frequencies)
            .map(|i| low * (high / low).powf(i as f64 / (self.frequencies - 1) as f64))
            .map(|f| significant(f, 6))
            .collect()
    }

    /// The file's text.
    pub fn generate(&self) -> String {
        let mut noise = Gaussian(SplitMix64::new(self.seed));
        let mut out = String::new();
        match self.format {
            Format::StorageLoss => out.push_str("f_hz,storage_n_per_m,loss_n_per_m\n"),
            Format::MagnitudeAngle => out.push_str("f_hz,magnitude_n_per_m,loss_angle_deg\n"),
            Format::RigRecords { .. } => out.push_str("t_s,x_m,f_n,test\n"),
        }
        for (test, f_hz) in self.frequencies_hz().into_iter().enumerate() {
            let k = self.model.stiffness(self.params, TAU * f_hz);
            match self.format {
                Format::StorageLoss | Format::MagnitudeAngle => {
                    let error = num_complex::Complex64::new(noise.next(), noise.next());
                    let measured = k + error * self.noise * k.norm();
                    let (a, b) = if self.format == Format::StorageLoss {
                        (measured.re, measured.im)
                    } else {
                        (measured.norm(), measured.arg().to_degrees())
                    };
                    let (a, b) = (significant(a, 6), significant(b, 6));
                    writeln!(out, "{f_hz},{a},{b}").expect("a String takes any text");
                }
                Format::RigRecords {
                    periods,
                    samples_per_period,
                    amplitude_m,
                } => {
                    let force_amplitude = k.norm() * amplitude_m;
                    let samples = periods * samples_per_period;
                    for i in 0..=samples {
                        let t = significant(i as f64 / (samples_per_period as f64 * f_hz), 9);
                        let phase = TAU * f_hz * t;
                        // x = X sin ωt, F = Re(K* X (−i) e^{iωt}) = X (K′ sin ωt + K″ cos ωt).
                        let x = amplitude_m * phase.sin();
                        let f = amplitude_m * (k.re * phase.sin() + k.im * phase.cos());
                        let x = x + 0.1 * self.noise * amplitude_m * noise.next();
                        let f = f + self.noise * force_amplitude * noise.next();
                        let (x, f) = (significant(x, 6), significant(f, 6));
                        writeln!(out, "{t},{x},{f},{}", test + 1).expect("a String takes any text");
                    }
                }
            }
        }
        out
    }
}
