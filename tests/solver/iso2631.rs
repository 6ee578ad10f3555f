//! ISO 2631-1 weightings against the standard's own tables (Table 3: Wk, Wd; Table 4: We),
//! which list the band-limited weighting factors ×1000 at the one-third-octave frequencies;
//! and the running RMS of the paper's a_v on the random road, against its definition.

use fracride::analysis::comfort::iso2631::Weighting;
use num_complex::Complex64;

/// `(nominal frequency Hz, factor × 1000)` from ISO 2631-1:1997 Tables 3 and 4.
const WK: [(f64, f64); 30] = [
    (0.1, 31.2),
    (0.125, 48.6),
    (0.16, 79.0),
    (0.2, 121.0),
    (0.25, 182.0),
    (0.315, 263.0),
    (0.4, 352.0),
    (0.5, 418.0),
    (0.63, 459.0),
    (0.8, 477.0),
    (1.0, 482.0),
    (1.25, 484.0),
    (1.6, 494.0),
    (2.0, 531.0),
    (2.5, 631.0),
    (3.15, 804.0),
    (4.0, 967.0),
    (5.0, 1039.0),
    (6.3, 1054.0),
    (8.0, 1036.0),
    (10.0, 988.0),
    (12.5, 902.0),
    (16.0, 768.0),
    (20.0, 636.0),
    (25.0, 513.0),
    (31.5, 405.0),
    (40.0, 314.0),
    (50.0, 246.0),
    (63.0, 186.0),
    (80.0, 132.0),
];
/// Wd at 10 Hz is 202: a transcription circulating on the web prints 212, which breaks the
/// table's own 1/f fall above 2 Hz (253 at 8 Hz and 161 at 12.5 Hz give 202 at 10 Hz).
const WD: [(f64, f64); 30] = [
    (0.1, 62.4),
    (0.125, 97.3),
    (0.16, 158.0),
    (0.2, 243.0),
    (0.25, 365.0),
    (0.315, 530.0),
    (0.4, 713.0),
    (0.5, 853.0),
    (0.63, 944.0),
    (0.8, 992.0),
    (1.0, 1011.0),
    (1.25, 1008.0),
    (1.6, 968.0),
    (2.0, 890.0),
    (2.5, 776.0),
    (3.15, 642.0),
    (4.0, 512.0),
    (5.0, 409.0),
    (6.3, 323.0),
    (8.0, 253.0),
    (10.0, 202.0),
    (12.5, 161.0),
    (16.0, 125.0),
    (20.0, 100.0),
    (25.0, 80.0),
    (31.5, 63.2),
    (40.0, 49.4),
    (50.0, 38.8),
    (63.0, 29.5),
    (80.0, 21.1),
];
const WE: [(f64, f64); 30] = [
    (0.1, 62.5),
    (0.125, 97.5),
    (0.16, 159.0),
    (0.2, 245.0),
    (0.25, 368.0),
    (0.315, 536.0),
    (0.4, 723.0),
    (0.5, 862.0),
    (0.63, 939.0),
    (0.8, 941.0),
    (1.0, 880.0),
    (1.25, 772.0),
    (1.6, 632.0),
    (2.0, 512.0),
    (2.5, 409.0),
    (3.15, 323.0),
    (4.0, 253.0),
    (5.0, 202.0),
    (6.3, 160.0),
    (8.0, 125.0),
    (10.0, 100.0),
    (12.5, 80.1),
    (16.0, 62.5),
    (20.0, 50.0),
    (25.0, 39.9),
    (31.5, 31.6),
    (40.0, 24.7),
    (50.0, 19.4),
    (63.0, 14.8),
    (80.0, 10.5),
];

#[test]
fn weightings_match_the_standards_tables() {
    for (weighting, table) in [
        (Weighting::Wk, WK),
        (Weighting::Wd, WD),
        (Weighting::We, WE),
    ] {
        let mut worst_in_digits = 0.0_f64;
        for &(f_hz, factor) in &table {
            let gain = weighting.gain(f_hz) * 1000.0;
            // The tables print three significant digits, computed from the same filters with
            // their parameters as printed (f5 = 2.37 Hz, Q = 0.91, …): an entry may be off
            // by its rounding (half a unit of the last digit) and a little more from how the
            // standard's authors evaluated it; one unit of the last digit is the bound.
            let last_digit = 10f64.powf(factor.log10().floor() - 2.0);
            let deviation = (gain - factor).abs() / last_digit;
            worst_in_digits = worst_in_digits.max(deviation);
            assert!(
                deviation <= 1.0,
                "{} at {f_hz} Hz: {gain:.2} against the table's {factor}",
                weighting.name()
            );
        }
        println!(
            "{}: largest deviation {worst_in_digits:.2} units of the table's last digit (30 bands)",
            weighting.name()
        );
    }
}

/// The random road's statistics take the weightings' squared gains in real arithmetic, as
/// products of `|quadratic|²`; the complex filters give the same numbers another way.
#[test]
fn squared_gains_in_real_arithmetic_match_the_complex_filters() {
    let mut worst = 0.0_f64;
    for k in 0..=600 {
        let f_hz = 0.01 * 10f64.powf(k as f64 / 100.0);
        let omega = std::f64::consts::TAU * f_hz;
        let gains = Weighting::all_squared_gains(omega);
        for (weighting, gain) in [Weighting::Wk, Weighting::Wd, Weighting::We]
            .iter()
            .zip(gains)
        {
            let complex = weighting.at(Complex64::new(0.0, omega)).norm_sqr();
            let relative = (gain - complex).abs() / complex;
            worst = worst.max(relative);
            assert!(
                relative < 1e-12,
                "{} at {f_hz} Hz: {gain:e} against {complex:e}",
                weighting.name()
            );
        }
    }
    println!("squared gains, 0.01 Hz to 10 kHz: largest relative difference {worst:.1e}");
}

#[test]
fn spot_values() {
    assert!((Weighting::Wk.gain(1.0) - 0.482).abs() < 2e-3);
    assert!((Weighting::Wk.gain(6.3) - 1.054).abs() < 5e-3);
    assert!((Weighting::Wd.gain(2.0) - 0.890).abs() < 5e-3);
}

/// On the random road the record is a window into a stationary ride: the paper's running a_v
/// counts the signal as zero before t = 0 (ISO 2631-1's running RMS), so its first values are
/// no artefact of a mean over a few samples. Class D at 100 km/h gave 6.2 m/s² at t = 0.005 s
/// against an overall RMS of 1.9 when the mean was over [0, t].
#[test]
fn the_running_av_on_a_random_road_has_no_start_up_artefact() {
    use fracride::analysis::recompute::Analyzer;
    use fracride::model::half_car::Dof;
    use fracride::{Derivative, Params, RoadClass, RoadProfile};
    let params = Params {
        road_profile: RoadProfile::Random,
        road_class: RoadClass::D,
        speed_kmh: 100.0,
        ..Params::default()
    };
    let analysis = Analyzer::new().analyze(&params).unwrap();
    let comfort = &analysis.comfort;
    let response = &analysis.response;
    let pitch = response.series(Dof::Pitch, Derivative::Acceleration);
    let bounce = response.series(Dof::Bounce, Derivative::Acceleration);
    let squared: Vec<f64> = pitch
        .iter()
        .zip(bounce)
        .map(|(p, z)| (1.4 * 1.0 * p).powi(2) + z.powi(2))
        .collect();
    // The running RMS from its definition: the trapezoidal integral of the squares over the
    // preceding second, zero before the record, divided by one second.
    let dt = params.dt_s;
    let window = (1.0 / dt).round() as usize;
    for k in (0..squared.len()).step_by(37) {
        let first = k.saturating_sub(window);
        let integral: f64 = (first..k)
            .map(|j| 0.5 * (squared[j] + squared[j + 1]) * dt)
            .sum();
        let expected = (integral / (window as f64 * dt)).sqrt();
        let got = comfort.running_av_mps2[k];
        assert!(
            (got - expected).abs() <= 1e-9 * expected.max(1e-12),
            "t = {} s: {got} against {expected}",
            k as f64 * dt
        );
    }
    assert_eq!(comfort.running_av_mps2[0], 0.0);
    assert!(
        comfort.max_av_mps2 < 2.0 * comfort.overall_rms_mps2,
        "max {} against overall RMS {}",
        comfort.max_av_mps2,
        comfort.overall_rms_mps2
    );
    assert!(
        comfort.max_at_s >= 0.5,
        "the maximum at {} s",
        comfort.max_at_s
    );
}
