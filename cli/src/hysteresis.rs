//! `hysteresis`: one steady loop of the fractional Kelvin element.

use crate::commands::HysteresisArgs;
use crate::error::CliError;
use fracride::analysis::damping::hysteresis;
use std::io::Write;

/// `hysteresis`: the loop as CSV (or JSON), its energy against the closed form on stderr.
pub fn hysteresis_csv(args: &HysteresisArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let HysteresisArgs {
        k,
        c,
        order,
        freq_hz,
        amplitude,
        json,
    } = *args;
    let result = hysteresis::hysteresis_loop(k, c, order, freq_hz, amplitude)?;
    if json {
        writeln!(out, "{}", serde_json::to_string_pretty(&result)?)?;
    } else {
        writeln!(out, "y_m,force_n")?;
        for (y, f) in result.displacement.iter().zip(&result.force) {
            writeln!(out, "{y},{f}")?;
        }
        eprintln!(
            "loop energy {:.6e} J (closed form pi c omega^alpha sin(alpha pi/2) Y^2 = {:.6e} J)",
            result.energy_j, result.energy_closed_form_j
        );
    }
    Ok(())
}
