//! The fractional Kelvin element `F = k y + c D^α y` under harmonic displacement
//! (paper §2.2, Figure 2), with the Grünwald–Letnikov derivative the paper uses.

use crate::numerics::fractional::grunwald_letnikov_weights;
use std::f64::consts::PI;

/// Cycles simulated from rest; the last one is the loop (the start-up transient of the
/// Riemann–Liouville derivative decays like `t^{−1−α}`).
const CYCLES: usize = 10;
/// Steps per cycle.
const STEPS_PER_CYCLE: usize = 400;

/// Samples of one steady loop: one cycle, both ends included.
pub const LOOP_SAMPLES: usize = STEPS_PER_CYCLE + 1;

/// The loops exported for the paper's Figure 2 (whose values the paper does not print):
/// `(varied, k N/m, c N·s^α/m, α)` around `k = 1000, c = 100, α = 0.5`, at 1 Hz and 0.01 m.
pub const FIGURE_2_CASES: [(&str, f64, f64, f64); 12] = [
    ("k", 500.0, 100.0, 0.5),
    ("k", 1000.0, 100.0, 0.5),
    ("k", 2000.0, 100.0, 0.5),
    ("k", 4000.0, 100.0, 0.5),
    ("c", 1000.0, 50.0, 0.5),
    ("c", 1000.0, 100.0, 0.5),
    ("c", 1000.0, 200.0, 0.5),
    ("c", 1000.0, 400.0, 0.5),
    ("alpha", 1000.0, 100.0, 0.25),
    ("alpha", 1000.0, 100.0, 0.5),
    ("alpha", 1000.0, 100.0, 0.75),
    ("alpha", 1000.0, 100.0, 1.0),
];

/// One steady force–displacement loop.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct HysteresisLoop {
    /// Displacement y over one cycle, m.
    pub displacement: Vec<f64>,
    /// Force F over the same cycle, N.
    pub force: Vec<f64>,
    /// Energy dissipated per cycle, `∮ F dy`, J.
    pub energy_j: f64,
    /// The closed form `π c ω^α sin(απ/2) Y²`, J.
    pub energy_closed_form_j: f64,
}

impl HysteresisLoop {
    /// The loop as `[y, F]` points, for plotting.
    pub fn points(&self) -> Vec<[f64; 2]> {
        self.displacement
            .iter()
            .zip(&self.force)
            .map(|(&y, &f)| [y, f])
            .collect()
    }
}

/// Invalid element or excitation parameters.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum HysteresisError {
    /// A parameter is outside its range.
    #[error("{name} = {value} is outside its valid range {range}")]
    OutOfRange {
        /// The parameter (CLI flag name).
        name: &'static str,
        /// Its value.
        value: f64,
        /// Where it must lie.
        range: &'static str,
    },
}

fn check(
    name: &'static str,
    value: f64,
    ok: bool,
    range: &'static str,
) -> Result<(), HysteresisError> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(HysteresisError::OutOfRange { name, value, range })
    }
}

/// The closed-form energy per cycle of an FK element, `π c ω^α sin(απ/2) Y²`, J.
pub fn loop_energy_closed_form(c: f64, order: f64, freq_hz: f64, amplitude: f64) -> f64 {
    let omega = 2.0 * PI * freq_hz;
    PI * c * omega.powf(order) * (order * PI / 2.0).sin() * amplitude * amplitude
}

/// The steady loop of `F = k y + c D^α y` for `y = Y sin(ωt)` started from rest at `t = 0`.
///
/// The GL sum at `t_n` approximates `D^α y` at `t_n − αh/2` to second order (its symbol is
/// `(iω)^α e^{−iαωh/2}(1 + O(h²))`), so each derivative sample is paired with the displacement
/// at that shifted time; the loop energy is then second-order accurate in the step.
pub fn hysteresis_loop(
    k: f64,
    c: f64,
    order: f64,
    freq_hz: f64,
    amplitude: f64,
) -> Result<HysteresisLoop, HysteresisError> {
    check("k", k, (0.0..=1e9).contains(&k), "[0, 1e9] N/m")?;
    check("c", c, (0.0..=1e9).contains(&c), "[0, 1e9] N·s^α/m")?;
    check("order", order, order > 0.0 && order <= 1.0, "(0, 1]")?;
    check(
        "freq-hz",
        freq_hz,
        freq_hz > 0.0 && freq_hz <= 1e4,
        "(0, 1e4] Hz",
    )?;
    check(
        "amplitude",
        amplitude,
        amplitude > 0.0 && amplitude <= 1e3,
        "(0, 1e3] m",
    )?;
    let omega = 2.0 * PI * freq_hz;
    let h = 1.0 / (freq_hz * STEPS_PER_CYCLE as f64);
    let steps = CYCLES * STEPS_PER_CYCLE;
    let y: Vec<f64> = (0..=steps)
        .map(|n| amplitude * (omega * n as f64 * h).sin())
        .collect();
    let weights = grunwald_letnikov_weights(order, steps + 1);
    let scale = h.powf(-order);
    let first = steps - STEPS_PER_CYCLE;
    let shift = order * h / 2.0;
    let mut displacement = Vec::with_capacity(STEPS_PER_CYCLE + 1);
    let mut force = Vec::with_capacity(STEPS_PER_CYCLE + 1);
    for n in first..=steps {
        let derivative: f64 = scale * (0..=n).map(|j| weights[j] * y[n - j]).sum::<f64>();
        let y_shifted = amplitude * (omega * (n as f64 * h - shift)).sin();
        displacement.push(y_shifted);
        force.push(k * y_shifted + c * derivative);
    }
    // ∮ F dy by the trapezoidal rule over the closed cycle.
    let energy_j: f64 = (1..displacement.len())
        .map(|i| 0.5 * (force[i] + force[i - 1]) * (displacement[i] - displacement[i - 1]))
        .sum::<f64>()
        .abs();
    Ok(HysteresisLoop {
        displacement,
        force,
        energy_j,
        energy_closed_form_j: loop_energy_closed_form(c, order, freq_hz, amplitude),
    })
}
