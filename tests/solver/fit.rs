//! Fitting element models to measured data, against things the fit does not compute: the
//! models' closed forms written out here, data with a known truth and seeded noise from a
//! generator of this file, and the statistics of many seeds; and the shipped example data,
//! which the library's seeded generator must make unchanged.

use fracride::analysis::fit::data::parse_measurement;
use fracride::analysis::fit::examples::example_files;
use fracride::analysis::fit::rig::LOOP_SAMPLES_KEPT;
use fracride::analysis::fit::{
    best_by_aic, fit_kelvin_shared_order, fit_model, Model, StiffnessPoint,
};
use num_complex::Complex64;
use std::f64::consts::{FRAC_PI_2, TAU};
use std::path::{Path, PathBuf};

/// The seeds of the statistical checks.
const SEEDS: u64 = 200;
/// The relative noise of the statistical checks: 1 % of |K*|.
const NOISE: f64 = 0.01;

/// `k + h (iω)^α` in polar form.
fn kelvin(k: f64, h: f64, alpha: f64, omega: f64) -> Complex64 {
    let magnitude = h * omega.powf(alpha);
    let angle = alpha * FRAC_PI_2;
    Complex64::new(k + magnitude * angle.cos(), magnitude * angle.sin())
}

/// `(k0 + k∞ u) / (1 + u)` with `u = (ωτ)^α e^{iαπ/2}`.
fn zener(k0: f64, k_inf: f64, tau: f64, alpha: f64, omega: f64) -> Complex64 {
    let u = Complex64::from_polar((omega * tau).powf(alpha), alpha * FRAC_PI_2);
    (k0 + k_inf * u) / (1.0 + u)
}

/// The closed form of each model at its parameters.
fn closed_form(model: Model, p: &[f64], omega: f64) -> Complex64 {
    match model {
        Model::Kelvin => kelvin(p[0], p[1], p[2], omega),
        Model::Viscous => Complex64::new(p[0], p[1] * omega),
        Model::Zener => zener(p[0], p[1], p[2], p[3], omega),
    }
}

/// A test case: a model, its true parameters and the measured band.
struct Case {
    model: Model,
    truth: &'static [f64],
    band_hz: (f64, f64),
    frequencies: usize,
}

const CASES: [Case; 3] = [
    Case {
        model: Model::Kelvin,
        truth: &[21000.0, 3500.0, 0.6],
        band_hz: (0.5, 20.0),
        frequencies: 8,
    },
    Case {
        model: Model::Viscous,
        truth: &[15000.0, 1500.0],
        band_hz: (0.5, 20.0),
        frequencies: 8,
    },
    Case {
        model: Model::Zener,
        truth: &[200_000.0, 1_000_000.0, 0.01, 0.4],
        band_hz: (0.1, 100.0),
        frequencies: 12,
    },
];

/// xorshift64* and Box–Muller: this file's own noise, independent of the library's.
struct Noise(u64);

impl Noise {
    fn new(seed: u64) -> Self {
        Self(seed.wrapping_mul(0x2545_F491_4F6C_DD1D) | 1)
    }

    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn gaussian(&mut self) -> f64 {
        let (u, v) = (1.0 - self.unit(), self.unit());
        (-2.0 * u.ln()).sqrt() * (TAU * v).cos()
    }
}

impl Case {
    fn frequencies_hz(&self) -> Vec<f64> {
        let (low, high) = self.band_hz;
        let last = (self.frequencies - 1) as f64;
        (0..self.frequencies)
            .map(|i| low * (high / low).powf(i as f64 / last))
            .collect()
    }

    /// The table of the element, with a complex error of `noise × |K*|` on every point.
    fn table(&self, noise: f64, seed: u64) -> Vec<StiffnessPoint> {
        let mut rng = Noise::new(seed);
        self.frequencies_hz()
            .into_iter()
            .map(|f_hz| {
                let k = closed_form(self.model, self.truth, TAU * f_hz);
                let error = Complex64::new(rng.gaussian(), rng.gaussian()) * noise * k.norm();
                let measured = k + error;
                StiffnessPoint {
                    f_hz,
                    storage_n_per_m: measured.re,
                    loss_n_per_m: measured.im,
                }
            })
            .collect()
    }
}

fn relative_error(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn noise_free_tables_are_fitted_to_1e_8() {
    for case in &CASES {
        let fit = fit_model(&case.table(0.0, 1), case.model).unwrap();
        for (value, truth) in fit.params.iter().zip(case.truth) {
            assert!(
                relative_error(*value, *truth) < 1e-8,
                "{:?}: {value} against {truth}",
                case.model
            );
        }
        assert!(fit.relative_rms_residual < 1e-10, "{:?}", case.model);
    }
}

#[test]
fn estimates_lie_within_two_standard_errors_and_the_errors_match_the_spread() {
    for case in &CASES {
        let n = case.truth.len();
        let mut estimates = vec![Vec::new(); n];
        let mut errors = vec![Vec::new(); n];
        let mut covered = vec![0usize; n];
        for seed in 0..SEEDS {
            let fit = fit_model(&case.table(NOISE, seed), case.model).unwrap();
            for j in 0..n {
                let (value, se) = (fit.params[j], fit.std_errors[j]);
                assert!(se.is_finite() && se > 0.0, "{:?} seed {seed}", case.model);
                covered[j] += usize::from((value - case.truth[j]).abs() <= 2.0 * se);
                estimates[j].push(value);
                errors[j].push(se);
            }
        }
        for j in 0..n {
            let share = covered[j] as f64 / SEEDS as f64;
            assert!(share >= 0.90, "{:?} parameter {j}: {share}", case.model);
            let mean = estimates[j].iter().sum::<f64>() / SEEDS as f64;
            let spread = (estimates[j].iter().map(|e| (e - mean).powi(2)).sum::<f64>()
                / (SEEDS - 1) as f64)
                .sqrt();
            let typical_se = errors[j].iter().sum::<f64>() / SEEDS as f64;
            let ratio = typical_se / spread;
            assert!(
                (1.0 / 1.5..=1.5).contains(&ratio),
                "{:?} parameter {j}: mean se {typical_se} against spread {spread}",
                case.model
            );
        }
    }
}

#[test]
fn aic_picks_the_generating_model() {
    for case in &CASES {
        let mut picked = 0;
        for seed in 0..SEEDS {
            let table = case.table(NOISE, seed + 1000);
            let fits: Vec<_> = Model::ALL
                .iter()
                .map(|&model| fit_model(&table, model).unwrap())
                .collect();
            picked += usize::from(best_by_aic(&fits) == Some(case.model));
        }
        let share = picked as f64 / SEEDS as f64;
        assert!(share >= 0.95, "{:?}: AIC picked it in {share}", case.model);
    }
}

#[test]
fn data_in_millimetres_and_kilonewtons_give_the_same_fit_scaled_back() {
    // 1 kN/mm = 1e6 N/m: the stiffness and the damping scale, the orders and τ do not.
    let stiffness_unit = 1e6;
    for case in &CASES {
        let table = case.table(NOISE, 7);
        let scaled: Vec<StiffnessPoint> = table
            .iter()
            .map(|p| StiffnessPoint {
                f_hz: p.f_hz,
                storage_n_per_m: p.storage_n_per_m / stiffness_unit,
                loss_n_per_m: p.loss_n_per_m / stiffness_unit,
            })
            .collect();
        let (si, small) = (
            fit_model(&table, case.model).unwrap(),
            fit_model(&scaled, case.model).unwrap(),
        );
        for (j, name) in case.model.param_names().iter().enumerate() {
            let unit = if name.starts_with('k') || *name == "h" || name.starts_with('c') {
                stiffness_unit
            } else {
                1.0
            };
            let back = small.params[j] * unit;
            assert!(
                relative_error(back, si.params[j]) < 1e-8,
                "{name}: {back} against {}",
                si.params[j]
            );
            assert!(relative_error(small.std_errors[j] * unit, si.std_errors[j]) < 1e-6);
        }
        assert!((si.aic - small.aic).abs() < 1e-6);
    }
}

/// A rig record of the Kelvin element `k, h, α`: per test, `x = x0 + X sin ωt` and the
/// closed-form steady force `k x0 + X (K′ sin ωt + K″ cos ωt)`, `periods` periods of
/// `samples` samples, tests in one file with a `test` column; `x_scale`, `f_scale` change the
/// units.
fn rig_csv(params: (f64, f64, f64), f_hz: &[f64], x_scale: f64, f_scale: f64) -> String {
    let (k, h, alpha) = params;
    let (x0, amplitude, periods, samples) = (0.002, 0.01, 8, 100);
    let mut text = String::from("test,t_s,x_m,f_n\n");
    for (test, &f) in f_hz.iter().enumerate() {
        let omega = TAU * f;
        let stiffness = kelvin(k, h, alpha, omega);
        for i in 0..=periods * samples {
            // Each test's clock starts elsewhere: the phase is not assumed to be zero.
            let t = 3.0 + i as f64 / (samples as f64 * f);
            let (sin, cos) = (omega * t).sin_cos();
            let x = x0 + amplitude * sin;
            let force = k * x0 + amplitude * (stiffness.re * sin + stiffness.im * cos);
            text.push_str(&format!(
                "T{},{t},{},{}\n",
                test + 1,
                x * x_scale,
                force * f_scale
            ));
        }
    }
    text
}

#[test]
fn rig_records_give_the_parameters_of_the_elements_table() {
    let params = (21000.0, 3500.0, 0.6);
    let f_hz = [0.5, 1.3, 3.0, 7.0, 15.0];
    let measurement = parse_measurement("rig.csv", &rig_csv(params, &f_hz, 1.0, 1.0)).unwrap();
    assert_eq!(measurement.points.len(), f_hz.len());
    for (point, &f) in measurement.points.iter().zip(&f_hz) {
        assert!(
            relative_error(point.f_hz, f) < 1e-9,
            "{} against {f}",
            point.f_hz
        );
        let k = kelvin(params.0, params.1, params.2, TAU * f);
        assert!((point.complex() - k).norm() < 1e-9 * k.norm());
    }
    assert!(measurement
        .notes
        .iter()
        .all(|note| note.contains("dropped")));
    let table: Vec<StiffnessPoint> = f_hz
        .iter()
        .map(|&f| {
            let k = kelvin(params.0, params.1, params.2, TAU * f);
            StiffnessPoint {
                f_hz: f,
                storage_n_per_m: k.re,
                loss_n_per_m: k.im,
            }
        })
        .collect();
    let from_rig = fit_model(&measurement.points, Model::Kelvin).unwrap();
    let from_table = fit_model(&table, Model::Kelvin).unwrap();
    for (rig, tab) in from_rig.params.iter().zip(&from_table.params) {
        assert!(relative_error(*rig, *tab) < 1e-6, "{rig} against {tab}");
    }
    // In millimetres and kilonewtons the stiffness is 1e-6 of the same: 1 kN/mm = 1e6 N/m.
    let scaled = parse_measurement("rig-mm-kn.csv", &rig_csv(params, &f_hz, 1e3, 1e-3)).unwrap();
    let fit = fit_model(&scaled.points, Model::Kelvin).unwrap();
    assert!(relative_error(fit.params[0] * 1e6, from_rig.params[0]) < 1e-8);
    assert!(relative_error(fit.params[1] * 1e6, from_rig.params[1]) < 1e-8);
    assert!(relative_error(fit.params[2], from_rig.params[2]) < 1e-8);
}

#[test]
fn a_rig_tests_samples_and_loops_are_the_elements_steady_state() {
    let params = (21000.0, 3500.0, 0.6);
    let f_hz = [0.5, 3.0];
    let measurement = parse_measurement("rig.csv", &rig_csv(params, &f_hz, 1.0, 1.0)).unwrap();
    for (test, &f) in measurement.tests.iter().zip(&f_hz) {
        let (omega, samples) = (TAU * f, &test.samples);
        let k = kelvin(params.0, params.1, params.2, omega);
        // The mean displacement x0 = 2 mm carries the static force k x0.
        assert!((samples.x_mean_m - 0.002).abs() < 1e-12);
        assert!(relative_error(samples.f_mean_n, params.0 * 0.002) < 1e-9);
        // Kept: the used periods (6 of 8 at 100 samples each), under the drawing limit.
        assert!(samples.t_s.len() <= LOOP_SAMPLES_KEPT && samples.t_s.len() > 300);
        let span = samples.t_s.last().unwrap() - samples.t_s[0];
        assert!(
            (span * f - test.used_periods as f64).abs() < 0.02,
            "{span} s"
        );
        // The element's force at the sample times is the recorded force.
        let amplitude = 0.01 * k.norm();
        for ((&t, &x), &force) in samples.t_s.iter().zip(&samples.x_m).zip(&samples.f_n) {
            assert!((samples.force_at(k, omega, t) - force).abs() < 1e-9 * amplitude);
            assert!((x - 0.002 - 0.01 * (omega * t).sin()).abs() < 1e-12);
        }
        // The loop encloses the energy dissipated per cycle, π X² K″ (shoelace formula).
        let path = samples.loop_of(k, 4001);
        let area: f64 = path
            .windows(2)
            .map(|pair| 0.5 * (pair[0][0] * pair[1][1] - pair[1][0] * pair[0][1]))
            .sum();
        let expected = std::f64::consts::PI * 0.01f64.powi(2) * k.im;
        assert!(
            relative_error(area.abs(), expected) < 1e-5,
            "{area} against {expected}"
        );
    }
}

#[test]
fn both_suspensions_share_one_fitted_order() {
    // The Kelvin case of the recovery tests.
    let front = &CASES[0];
    let rear = Case {
        truth: &[25000.0, 4200.0, 0.6],
        ..*front
    };
    let (front_table, rear_table) = (front.table(0.0, 1), rear.table(0.0, 2));
    let fit = fit_kelvin_shared_order(&[&front_table, &rear_table]).unwrap();
    assert!(relative_error(fit.order, 0.6) < 1e-8);
    for ((k, h), case) in fit.elements.iter().zip([front, &rear]) {
        assert!(relative_error(*k, case.truth[0]) < 1e-8);
        assert!(relative_error(*h, case.truth[1]) < 1e-8);
    }
    // With noise, the joint order's standard error is below either set's own.
    let (front_noisy, rear_noisy) = (front.table(NOISE, 3), rear.table(NOISE, 4));
    let joint = fit_kelvin_shared_order(&[&front_noisy, &rear_noisy]).unwrap();
    let alone = fit_model(&front_noisy, Model::Kelvin).unwrap();
    assert!(joint.order_std_error < alone.std_errors[2]);
}

#[test]
fn a_joint_fit_weighs_each_set_by_its_own_noise() {
    // A table of 1 % noise and one of 0.1 %: the joint order must be as sure as the precise
    // set makes it, not as unsure as the noisy one (which an unweighted fit would pool).
    // The Kelvin case of the recovery tests.
    let front = &CASES[0];
    let rear = Case {
        truth: &[18000.0, 2800.0, 0.6],
        ..*front
    };
    let (mut within, mut estimates, mut errors, mut sharper) = (0, Vec::new(), Vec::new(), 0);
    for seed in 0..SEEDS {
        let noisy = front.table(NOISE, 1000 + seed);
        let precise = rear.table(NOISE / 10.0, 2000 + seed);
        let joint = fit_kelvin_shared_order(&[&noisy, &precise]).unwrap();
        let alone = fit_model(&precise, Model::Kelvin).unwrap();
        if (joint.order - 0.6).abs() < 2.0 * joint.order_std_error {
            within += 1;
        }
        if joint.order_std_error <= alone.std_errors[2] {
            sharper += 1;
        }
        estimates.push(joint.order);
        errors.push(joint.order_std_error);
    }
    let count = SEEDS as f64;
    let mean = estimates.iter().sum::<f64>() / count;
    let spread = (estimates.iter().map(|a| (a - mean).powi(2)).sum::<f64>() / (count - 1.0)).sqrt();
    let typical_error = (errors.iter().map(|e| e * e).sum::<f64>() / count).sqrt();
    assert!(
        within as f64 >= 0.9 * count,
        "{within} of {SEEDS} within 2 standard errors"
    );
    assert!(
        (1.0 / 1.5..1.5).contains(&(typical_error / spread)),
        "standard error {typical_error} against the spread {spread}"
    );
    // Adding the noisy set sharpens the precise one's order in most seeds, never by much less.
    assert!(
        sharper as f64 >= 0.5 * count,
        "sharper in {sharper} of {SEEDS}"
    );
}

#[test]
fn the_two_table_formats_give_the_same_points() {
    // A spreadsheet's byte-order mark, a comment line and a blank line are no data.
    let storage_loss =
        "\u{feff}f_hz,storage_n_per_m,loss_n_per_m\n1,3,4\n2,-1,1\n# a comment\n4,0,2\n";
    let polar = format!(
        "f_hz,magnitude_n_per_m,loss_angle_deg\n1,5,{}\n2,{},135\n\n4,2,90\n",
        (4f64).atan2(3.0).to_degrees(),
        2f64.sqrt()
    );
    let a = parse_measurement("a.csv", storage_loss).unwrap();
    let b = parse_measurement("b.csv", &polar).unwrap();
    for (p, q) in a.points.iter().zip(&b.points) {
        assert_eq!(p.f_hz, q.f_hz);
        assert!((p.complex() - q.complex()).norm() < 1e-12);
    }
}

/// The example data's folder in the repository.
fn examples_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/data")
}

/// Regenerates the examples; with `FRACRIDE_WRITE_EXAMPLES=1` it writes them instead of
/// comparing (after a deliberate change of a recipe).
#[test]
fn the_shipped_examples_are_what_their_recipes_make() {
    let write = std::env::var_os("FRACRIDE_WRITE_EXAMPLES").is_some();
    for file in example_files() {
        let path = examples_dir().join(file.name);
        if write {
            std::fs::write(&path, &file.text).unwrap();
        }
        let shipped = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            shipped == file.text,
            "{} differs from its recipe (see assets/data/README.md)",
            path.display()
        );
    }
}
