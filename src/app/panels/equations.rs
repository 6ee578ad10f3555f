//! The equations panel: the model's equations of motion (paper eqs. 1–9 with the signs of
//! `docs/model.md`) as written, and with the current numbers substituted.

use crate::app::plot::helpers::format_value;
use crate::Params;
use egui::{RichText, Ui};

/// The equations in symbols, one per line.
pub const SYMBOLIC: [&str; 10] = [
    "m zc'' + F2 + F4 = 0",
    "I θ'' − a F2 + b F4 = 0",
    "m1 z1'' − F2 + F1 = 0",
    "m2 z2'' − F4 + F3 = 0",
    "F2 = k2 (zc1 − z1) + h2 D^α (zc1 − z1)    front suspension",
    "F4 = k4 (zc2 − z2) + h4 D^α (zc2 − z2)    rear suspension",
    "F1 = k1 (z1 − z01) + h1 D^β (z1 − z01)    front tire",
    "F3 = k3 (z2 − z02) + h3 D^β (z2 − z02)    rear tire",
    "zc1 = zc − a θ,  zc2 = zc + b θ    body points above the axles",
    "z01 = A sin(2π v t / l)    front road input",
];

/// The same equations with the numbers of `params` (SI units; the speed in m/s).
pub fn substituted(params: &Params) -> Vec<String> {
    let n = format_value;
    let (alpha, beta) = (n(params.alpha), n(params.beta));
    let rear = match params.rear_input {
        crate::RearInput::PaperPhaseLead => format!(
            "z02 = {} sin({} t + {})    rear input, the paper's phase lead B(a+b) (eq. 28)",
            n(params.amplitude_m),
            n(params.excitation_omega_rad_s()),
            n(params.rear_phase_rad())
        ),
        crate::RearInput::Delayed => format!(
            "z02(t) = z01(t − {} s)    rear input delayed by (a+b)/v",
            n(params.rear_delay_s())
        ),
    };
    // The body with its payload: the loaded mass, inertia and axle distances.
    let body = params.loaded_body();
    let mut lines = vec![
        format!("{} zc'' + F2 + F4 = 0", n(body.mass_kg)),
        format!(
            "{} θ'' − {} F2 + {} F4 = 0",
            n(body.inertia_kgm2),
            n(body.a_m),
            n(body.b_m)
        ),
        format!("{} z1'' − F2 + F1 = 0", n(params.front_axle_mass_kg)),
        format!("{} z2'' − F4 + F3 = 0", n(params.rear_axle_mass_kg)),
        format!(
            "F2 = {} (zc1 − z1) + {} D^{alpha} (zc1 − z1)",
            n(params.k2_n_per_m),
            n(params.h2)
        ),
        format!(
            "F4 = {} (zc2 − z2) + {} D^{alpha} (zc2 − z2)",
            n(params.k4_n_per_m),
            n(params.h4)
        ),
        format!(
            "F1 = {} (z1 − z01) + {} D^{beta} (z1 − z01)",
            n(params.k1_n_per_m),
            n(params.h1)
        ),
        format!(
            "F3 = {} (z2 − z02) + {} D^{beta} (z2 − z02)",
            n(params.k3_n_per_m),
            n(params.h3)
        ),
        format!(
            "zc1 = zc − {} θ,  zc2 = zc + {} θ",
            n(body.a_m),
            n(body.b_m)
        ),
        format!(
            "z01 = {} sin({} t)    (v = {} m/s, l = {} m, f = v/l = {} Hz)",
            n(params.amplitude_m),
            n(params.excitation_omega_rad_s()),
            n(params.speed_mps()),
            n(params.wavelength_m),
            n(params.excitation_hz())
        ),
        rear,
    ];
    if params.payload_kg > 0.0 {
        lines.push(format!(
            "loaded body: m + m_p = {} + {} kg, x_c = m_p x_p / (m + m_p) = {} m, I' = I + m x_c² + m_p (x_p − x_c)² = {} kg·m², a' = a − x_c, b' = b + x_c",
            n(params.body_mass_kg),
            n(params.payload_kg),
            n(body.com_shift_m),
            n(body.inertia_kgm2),
        ));
    }
    lines
}

/// The panel's contents.
pub fn equations_ui(ui: &mut Ui, params: &Params) {
    ui.label(
        "The 4-DOF half car with fractional Kelvin elements (Su, Xie & Li 2025, eqs. 1–9): D^α is \
         the Riemann–Liouville derivative of order α, zero initial conditions. Units: SI (m, kg, \
         N/m, N·s^α/m, rad).",
    );
    ui.separator();
    ui.label(RichText::new("In symbols").strong());
    for line in SYMBOLIC {
        ui.label(RichText::new(line).monospace());
    }
    ui.label(RichText::new("z02: the rear input (below)").monospace());
    ui.separator();
    ui.label(RichText::new("With the current numbers").strong());
    for line in substituted(params) {
        ui.label(RichText::new(line).monospace());
    }
    ui.separator();
    ui.label(
        "Solved in the Laplace domain: M(s) X(s) = [0, 0, T1 Z01, T3 Z02]^T with S2,4 = k2,4 + \
         h2,4 s^α and T1,3 = k1,3 + h1,3 s^β, then a numerical inverse Laplace transform.",
    );
}
