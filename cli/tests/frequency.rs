//! The `frf` command's curve against the FRF scanned far finer than its grid.

use crate::common::cli;
use fracride::analysis::frequency::frf::frf;
use fracride::analysis::frequency::modes::car_modes;
use fracride::model::half_car::HalfCar;
use fracride::Params;

/// A lightly damped car's resonances are far narrower than the 2000-point grid's spacing
/// (ζ = 1e-4 is a relative half-width of 1e-4 against a spacing of 3.5e-3 in ln f). The
/// drawn curve (the `frf` command's CSV, which the app's FRF view draws too) must reach each
/// peak within 1 %; the true peaks come from a scan of `|H|` 100 times finer than each
/// resonance's width around every root, refined by golden section.
#[test]
fn the_drawn_frf_reaches_every_peak_of_a_lightly_damped_car() {
    for h in [1.0, 0.7] {
        let h_text = h.to_string();
        let flags = [
            "--alpha", "1", "--beta", "1", "--h1", &h_text, "--h2", &h_text, "--h3", &h_text,
            "--h4", &h_text,
        ];
        let params = Params {
            alpha: 1.0,
            beta: 1.0,
            h1: h,
            h2: h,
            h3: h,
            h4: h,
            ..Params::default()
        }
        .validate()
        .unwrap();
        let (code, csv, err) = cli(&[&["frf"][..], &flags].concat());
        assert_eq!(code, 0, "{err}");
        let rows: Vec<Vec<f64>> = csv
            .lines()
            .skip(1)
            .map(|line| line.split(',').map(|x| x.parse().unwrap()).collect())
            .collect();
        assert!(
            rows.windows(2).all(|w| w[0][0] < w[1][0]),
            "frequencies ascend"
        );
        let modes = car_modes(&HalfCar::new(&params));
        let least_zeta = modes.iter().map(|m| m.zeta).fold(f64::INFINITY, f64::min);
        let mut checked = 0;
        for mode in &modes {
            let width = mode.zeta.max(1e-6);
            let step = width / 100.0;
            let span = 40.0 * width;
            let n = (2.0 * span / step) as usize;
            let at = |k: usize| mode.f_d_hz * (-span + step * k as f64).exp();
            let scan = frf(&params, &(0..=n).map(at).collect::<Vec<_>>());
            for entry in 0..8 {
                let amplitude = scan.amplitude(entry);
                let (k, _) = amplitude
                    .iter()
                    .enumerate()
                    .max_by(|a, b| a.1.total_cmp(b.1))
                    .unwrap();
                if k == 0 || k == n {
                    continue; // no peak of this entry at this root
                }
                // Golden section on ln f between the scan's neighbours.
                let gain = |x: f64| frf(&params, &[mode.f_d_hz * x.exp()]).amplitude(entry)[0];
                let (mut lo, mut hi) =
                    (-span + step * (k - 1) as f64, -span + step * (k + 1) as f64);
                let golden = 0.5 * (5f64.sqrt() - 1.0);
                for _ in 0..60 {
                    let (a, b) = (hi - golden * (hi - lo), lo + golden * (hi - lo));
                    if gain(a) > gain(b) {
                        hi = b;
                    } else {
                        lo = a;
                    }
                }
                let peak = gain(0.5 * (lo + hi));
                let f_peak = mode.f_d_hz * (0.5 * (lo + hi)).exp();
                let drawn = rows
                    .iter()
                    .filter(|row| (row[0] / f_peak).ln().abs() < 10.0 * width)
                    .map(|row| row[1 + entry])
                    .fold(0.0, f64::max);
                assert!(
                    drawn >= 0.99 * peak,
                    "h = {h}, entry {entry}, peak at {f_peak} Hz (ζ = {:e}): drawn {drawn} \
                     against {peak}",
                    mode.zeta
                );
                checked += 1;
            }
        }
        assert!(checked >= 16, "{checked} peaks checked");
        println!(
            "h = {h}: least ζ {least_zeta:.1e}, {checked} peaks drawn within 1 %, {} points",
            rows.len()
        );
    }
}
