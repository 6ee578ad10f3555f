//! The viscous-equivalent car: the same FRF as the fractional car at the matching frequency and
//! a different one elsewhere, its time response against RK4 of its own ODE, the band fit
//! against the point match it tends to on a narrow band.

use crate::common::{channels, integer_order_reference, relative_max_error};
use fracride::analysis::damping::equivalent::{matched_at, viscous_equivalent, Matching};
use fracride::analysis::frequency::frf::frf_at;
use fracride::analysis::response::simulate;
use fracride::model::half_car::HalfCar;
use fracride::{Params, RearInput};

fn relative(a: num_complex::Complex64, b: num_complex::Complex64) -> f64 {
    (a - b).norm() / b.norm()
}

#[test]
fn at_the_matching_frequency_the_two_cars_have_one_frf_and_elsewhere_two() {
    for matching in [
        Matching::Excitation,
        Matching::Bounce,
        Matching::Frequency(12.0),
    ] {
        let params = Params::default().validate().unwrap();
        let equivalent = viscous_equivalent(&params, matching).unwrap();
        let f_match = equivalent.match_hz.unwrap();
        let (fractional, viscous) = (HalfCar::new(&params), HalfCar::new(&equivalent.params));
        let at_match = (0..8)
            .map(|i| {
                relative(
                    frf_at(&viscous, f_match)[i],
                    frf_at(&fractional, f_match)[i],
                )
            })
            .fold(0.0, f64::max);
        println!(
            "{matching:?}: matched at {f_match:.4} Hz, largest FRF difference there {at_match:.1e}"
        );
        assert!(at_match < 1e-12, "{at_match:e}");
        // Away from the match (12 Hz is too near 15 Hz for that: there they differ by 0.7 %).
        if matching == Matching::Frequency(12.0) {
            continue;
        }
        for f_hz in [0.5, 15.0] {
            let away = (0..8)
                .map(|i| relative(frf_at(&viscous, f_hz)[i], frf_at(&fractional, f_hz)[i]))
                .fold(f64::INFINITY, f64::min);
            println!(
                "  at {f_hz} Hz the smallest of the eight differences is {:.1} %",
                away * 100.0
            );
            assert!(away > 0.01, "{matching:?} at {f_hz} Hz: {away:e}");
        }
    }
}

#[test]
fn the_viscous_equivalent_time_response_matches_rk4_of_its_own_ode() {
    for rear_input in [RearInput::PaperPhaseLead, RearInput::Delayed] {
        let fractional = Params {
            rear_input,
            ..Params::default()
        };
        let equivalent = viscous_equivalent(&fractional.validate().unwrap(), Matching::Excitation)
            .unwrap()
            .params;
        let response = simulate(&equivalent).unwrap();
        let reference = integer_order_reference(&equivalent, 20);
        let mut worst: f64 = 0.0;
        for (dof, derivative, name) in channels() {
            let first = usize::from(response.unbounded_at_zero.contains(&(dof, derivative)));
            let error = relative_max_error(
                response.series(dof, derivative),
                &reference[dof as usize][derivative as usize],
                first,
            );
            println!("{rear_input:?} {name}: max error / peak = {error:.2e}");
            worst = worst.max(error);
        }
        assert!(
            worst <= 1e-7,
            "{rear_input:?}: worst relative error {worst:e}"
        );
    }
}

#[test]
fn a_fit_over_a_narrow_band_tends_to_the_match_at_its_centre() {
    let params = Params::default().validate().unwrap();
    let centre = 4.0_f64;
    let narrow = Matching::Band {
        from_hz: centre * 0.9999,
        to_hz: centre * 1.0001,
        wk_weighted: false,
    };
    let fitted = viscous_equivalent(&params, narrow).unwrap();
    assert_eq!(fitted.match_hz, None);
    let omega = std::f64::consts::TAU * centre;
    let (k, c) = matched_at(params.k2_n_per_m, params.h2, params.alpha, omega);
    let front = fitted.elements[0];
    assert_eq!(front.key, "front-suspension");
    assert!(
        (front.k_eq_n_per_m - k).abs() < 1e-6 * k,
        "{} vs {k}",
        front.k_eq_n_per_m
    );
    assert!(
        (front.c_eq_ns_per_m - c).abs() < 1e-6 * c,
        "{} vs {c}",
        front.c_eq_ns_per_m
    );
    // The default band, equally weighted or by Wk: two different cars, both valid.
    let band = |wk_weighted| Matching::Band {
        from_hz: 0.5,
        to_hz: 20.0,
        wk_weighted,
    };
    let uniform = viscous_equivalent(&params, band(false)).unwrap();
    let weighted = viscous_equivalent(&params, band(true)).unwrap();
    assert_ne!(uniform.params, weighted.params);
    // Bad requests name what is wrong.
    let error = |m| viscous_equivalent(&params, m).unwrap_err().to_string();
    assert!(error(Matching::Frequency(0.0)).contains("(0, 1e4]"));
    assert!(error(Matching::Band {
        from_hz: 5.0,
        to_hz: 5.0,
        wk_weighted: false
    })
    .contains("0 < F1 < F2"));
}
