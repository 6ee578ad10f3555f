//! `load` and `sdof`: the ride under payload, and one mass on one fractional element.

use crate::commands::{LoadArgs, SdofArgs};
use crate::error::CliError;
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
pub fn load_csv(args: &LoadArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let mut model_flags = args.model.clone();
    let payloads = payload_axis(
        &model_flags
            .take(ParamId::Payload)
            .unwrap_or_else(|| "0:400:17".to_owned()),
    )?;
    let models: Vec<LoadModel> = match args.damper.as_deref() {
        None => LoadModel::ALL.to_vec(),
        Some(key) => vec![LoadModel::ALL
            .into_iter()
            .find(|candidate| candidate.key() == key)
            .ok_or_else(|| {
                CliError::usage(format!(
                    "--damper = '{key}' is not a model; valid: fractional, viscous-equivalent, \
                     integer-order"
                ))
            })?],
    };
    let params = model_flags.unvalidated()?.check_ranges()?;
    let values: Vec<f64> = (0..payloads.count).map(|i| payloads.value(i)).collect();
    let curves = load_sweep(&params, &values)?;
    let shown = curves.iter().filter(|curve| models.contains(&curve.model));
    write!(out, "{}", load_table(shown))?;
    eprintln!("{}", verdict(&curves));
    Ok(())
}

/// `sdof`: the response of a mass on `k + h s^ν` to a unit step of its base, as CSV.
pub fn sdof_csv(args: &SdofArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let SdofArgs {
        mass,
        k,
        h,
        order,
        t_end,
        dt,
    } = *args;
    let dt = dt.unwrap_or(t_end / 1000.0);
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
