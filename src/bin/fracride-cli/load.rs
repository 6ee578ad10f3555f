//! `load` and `sdof`: the ride under payload, and one mass on one fractional element.

use crate::error::CliError;
use crate::flags::Flags;
use fracride::analysis::damping::load::{load_sweep, load_table, verdict, LoadError, LoadModel};
use fracride::analysis::damping::sdof::{Sdof, SdofError};
use fracride::analysis::explore::Axis;
use fracride::model::params::ParamId;
use std::io::Write;

/// The most payloads of one sweep.
const MAX_PAYLOADS: usize = 1000;

impl From<LoadError> for CliError {
    fn from(error: LoadError) -> Self {
        Self::usage(error.to_string())
    }
}

impl From<SdofError> for CliError {
    fn from(error: SdofError) -> Self {
        Self::usage(error.to_string())
    }
}

/// `--payload FROM:TO:N`: `N` payloads from `FROM` to `TO` kg, evenly spaced.
fn payload_axis(text: &str) -> Result<Axis, CliError> {
    let valid = ParamId::Payload.spec().valid;
    let refuse = |why: String| {
        CliError::usage(format!(
            "--payload = '{text}': {why}; valid: FROM:TO:N with FROM < TO inside {valid} kg and \
             N in [2, {MAX_PAYLOADS}]"
        ))
    };
    let axis = Axis::parse(&format!("payload:{text}"), false).map_err(|error| {
        refuse(match error {
            fracride::analysis::explore::ExploreError::BadAxis { why, .. } => why,
            other => other.to_string(),
        })
    })?;
    if axis.count > MAX_PAYLOADS {
        return Err(refuse(format!("N = {} payloads", axis.count)));
    }
    Ok(axis)
}

/// `load`: the three models' bounce and pitch modes, bounce peak and bump overshoot at each
/// payload, as CSV; the verdict on stderr.
pub fn load_csv(flags: &mut Flags, out: &mut dyn Write) -> Result<(), CliError> {
    let payloads = payload_axis(
        &flags
            .take_text("payload")
            .unwrap_or_else(|| "0:400:17".to_owned()),
    )?;
    let models: Vec<LoadModel> = match flags.take_text("damper") {
        None => LoadModel::ALL.to_vec(),
        Some(key) => vec![LoadModel::ALL
            .into_iter()
            .find(|model| model.key() == key)
            .ok_or_else(|| {
                CliError::usage(format!(
                    "--damper = '{key}' is not a model; valid: fractional, viscous-equivalent, \
                     integer-order"
                ))
            })?],
    };
    let params = flags.take_unvalidated_params()?.check_ranges()?;
    let values: Vec<f64> = (0..payloads.count).map(|i| payloads.value(i)).collect();
    let curves = load_sweep(&params, &values)?;
    let shown = curves.iter().filter(|curve| models.contains(&curve.model));
    write!(out, "{}", load_table(shown))?;
    eprintln!("{}", verdict(&curves));
    Ok(())
}

/// `sdof`: the response of a mass on `k + h s^ν` to a unit step of its base, as CSV.
pub fn sdof_csv(flags: &mut Flags, out: &mut dyn Write) -> Result<(), CliError> {
    let mut required = |name: &str, range: &str| flags.take_required(name, range);
    let mass = required("mass", "(0, 1e6] kg")?;
    let k = required("k", "[0, 1e9] N/m")?;
    let h = required("h", "(0, 1e9] N·s^ν/m")?;
    let order = required("order", "(0, 1]")?;
    let t_end = required("t-end", "(0, 1e6] s")?;
    let dt = flags
        .take_number("dt", "(0, t-end] s")?
        .unwrap_or(t_end / 1000.0);
    let element = Sdof::new(mass, k, h, order)?;
    let response = element.step_response(t_end, dt)?;
    writeln!(out, "t_s,x_m")?;
    for (t, x) in response {
        writeln!(out, "{t},{x}")?;
    }
    if let Some(zeta) = element.zeta() {
        eprintln!(
            "root zeta = {zeta:.6}; unit frequency (h/M)^(1/(2-nu)) = {:.6} rad/s; corner (k/h)^(1/nu) = {:.6} rad/s",
            element.unit_frequency_rad_s(),
            element.corner_rad_s()
        );
    }
    Ok(())
}
