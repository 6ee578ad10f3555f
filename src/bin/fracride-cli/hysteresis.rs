//! `hysteresis`: one steady loop of the fractional Kelvin element.

use crate::error::CliError;
use crate::flags::Flags;
use fracride::analysis::damping::hysteresis;
use std::io::Write;

/// `hysteresis`: the loop as CSV (or JSON), its energy against the closed form on stderr.
pub fn hysteresis_csv(flags: &mut Flags, out: &mut dyn Write) -> Result<(), CliError> {
    let mut required = |name: &str, range: &str| flags.take_required(name, range);
    let k = required("k", "[0, 1e9] N/m")?;
    let c = required("c", "[0, 1e9] N·s^α/m")?;
    let order = required("order", "(0, 1]")?;
    let freq_hz = required("freq-hz", "(0, 1e4] Hz")?;
    let amplitude = required("amplitude", "(0, 1e3] m")?;
    let json = flags.switch("json");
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
