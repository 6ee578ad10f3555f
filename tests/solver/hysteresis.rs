//! The fractional Kelvin element (paper §2.2, Figure 2): loop energy against the closed form
//! `π c ω^α sin(απ/2) Y²` and the trends the paper reads off its Figure 2.

use fracride::analysis::damping::hysteresis::hysteresis_loop;

#[test]
fn loop_energy_matches_the_closed_form_within_half_a_percent() {
    for (k, c, order, freq_hz, amplitude) in [
        (1000.0, 100.0, 0.5, 1.0, 0.01),
        (22741.0, 3800.0, 0.3, 3.89, 0.1),
        (5000.0, 400.0, 0.9, 0.5, 0.05),
        (0.0, 1.0, 1.0, 2.0, 1.0),
    ] {
        let l = hysteresis_loop(k, c, order, freq_hz, amplitude).unwrap();
        let relative = (l.energy_j - l.energy_closed_form_j).abs() / l.energy_closed_form_j;
        println!("k={k} c={c} α={order} f={freq_hz} Y={amplitude}: {:.6e} J vs {:.6e} J ({relative:.2e})", l.energy_j, l.energy_closed_form_j);
        assert!(relative < 5e-3, "{relative:e}");
    }
}

#[test]
fn figure_2_trends() {
    let peak_force = |k, c, order| {
        let l = hysteresis_loop(k, c, order, 1.0, 0.01).unwrap();
        (
            l.force.iter().fold(0.0_f64, |m, f| m.max(f.abs())),
            l.energy_j,
        )
    };
    // Larger k: larger peak force, same energy. Larger c or α: larger loop (energy).
    let (f_soft, e_soft) = peak_force(1000.0, 100.0, 0.5);
    let (f_stiff, e_stiff) = peak_force(3000.0, 100.0, 0.5);
    assert!(f_stiff > f_soft && (e_stiff - e_soft).abs() < 1e-9 * e_soft);
    assert!(peak_force(1000.0, 300.0, 0.5).1 > e_soft);
    assert!(peak_force(1000.0, 100.0, 0.8).1 > e_soft);
}

#[test]
fn bad_input_is_a_typed_error() {
    assert!(hysteresis_loop(1.0, 1.0, 1.5, 1.0, 1.0)
        .unwrap_err()
        .to_string()
        .contains("order = 1.5"));
    assert!(hysteresis_loop(1.0, 1.0, 0.5, f64::NAN, 1.0).is_err());
}
