//! `equivalent`, and `--damper` of the commands that solve: the viscous car that matches the
//! fractional one at a frequency or over a band, and the comparison of the two.

use crate::commands::{DamperFlags, EquivalentArgs, MatchingFlags};
use crate::error::CliError;
use crate::model_flags::ModelFlags;
use crate::output::write_json;
use fracride::analysis::comfort::random_road::random_statistics;
use fracride::analysis::damping::approximation::{RationalCar, DEFAULT_BAND_HZ};
use fracride::analysis::damping::equivalent::{viscous_equivalent, EquivalentError, Matching};
use fracride::analysis::frequency::steady::steady_state_gains;
use fracride::analysis::recompute::{Analysis, Analyzer};
use fracride::model::half_car::HalfCar;
use fracride::model::iso2631_weighting::WeightedChannel;
use fracride::numerics::oustaloup::MAX_ORDER;
use fracride::{Params, ValidParams};
use std::io::Write;

impl From<EquivalentError> for CliError {
    fn from(error: EquivalentError) -> Self {
        Self::usage(error.to_string())
    }
}

/// The matching the flags ask for: `--match-hz F`, `--match excitation|bounce` or
/// `--fit-band F1:F2` (`--weight wk|none`); the excitation frequency v/l by default.
pub fn matching(flags: &MatchingFlags) -> Result<Matching, CliError> {
    let MatchingFlags {
        match_hz: at_hz,
        at: ref named,
        fit_band: ref band,
        ref weight,
    } = *flags;
    let given = [at_hz.is_some(), named.is_some(), band.is_some()];
    if given.iter().filter(|&&g| g).count() > 1 {
        return Err(CliError::usage(
            "--match-hz, --match and --fit-band each choose the matching; give one",
        ));
    }
    if weight.is_some() && band.is_none() {
        return Err(CliError::usage("--weight applies to --fit-band only"));
    }
    if let Some(f_hz) = at_hz {
        return Ok(Matching::Frequency(f_hz));
    }
    if let Some(text) = band {
        let bad = || {
            CliError::usage(format!(
                "--fit-band = '{text}': expected F1:F2 in Hz with 0 < F1 < F2 ≤ 1e4, e.g. 0.5:20"
            ))
        };
        let (from, to) = text.split_once(':').ok_or_else(bad)?;
        let from_hz: f64 = from.trim().parse().map_err(|_| bad())?;
        let to_hz: f64 = to.trim().parse().map_err(|_| bad())?;
        let wk_weighted = match weight.as_deref() {
            None | Some("none") => false,
            Some("wk") => true,
            Some(other) => {
                return Err(CliError::usage(format!(
                    "--weight = '{other}' is not a weighting (valid: wk, none)"
                )))
            }
        };
        return Ok(Matching::Band {
            from_hz,
            to_hz,
            wk_weighted,
        });
    }
    match named.as_deref() {
        None | Some("excitation") => Ok(Matching::Excitation),
        Some("bounce") => Ok(Matching::Bounce),
        Some(other) => Err(CliError::usage(format!(
            "--match = '{other}' is not a matching (valid: excitation, bounce)"
        ))),
    }
}

/// The car `--damper` asks for.
// One per command run: the variants' sizes do not matter.
#[allow(clippy::large_enum_variant)]
pub enum Damper {
    /// The fractional car itself, or its viscous equivalent: a car the solver takes.
    Car(ValidParams),
    /// The fractional car with Oustaloup filters for `s^α`, `s^β` over [`DEFAULT_BAND_HZ`].
    Oustaloup(RationalCar),
}

impl Damper {
    /// The parameters of the car that is solved (for the Oustaloup car, the fractional car's:
    /// only its powers differ).
    pub fn params(&self) -> &ValidParams {
        match self {
            Self::Car(params) => params,
            Self::Oustaloup(car) => car.params(),
        }
    }
}

/// The model flags as `--damper` asks: the fractional car itself (the default), its viscous
/// equivalent (matched as [`matching`] reads), or `oustaloup:N`; `adjust` is applied to the
/// model flags before they are checked (`road` fixes the random road).
pub fn damper(
    flags: &DamperFlags,
    model: &ModelFlags,
    adjust: impl FnOnce(&mut Params),
) -> Result<Damper, CliError> {
    let damper = flags.damper.as_deref().unwrap_or("fractional");
    let matching = matching(&flags.matching)?;
    let mut params = model.unvalidated()?;
    adjust(&mut params);
    let params = params.validate()?;
    if let Some(order) = damper.strip_prefix("oustaloup:") {
        let order: usize = order.trim().parse().map_err(|_| {
            CliError::usage(format!(
                "--damper = '{damper}': N must be a whole number in [1, {MAX_ORDER}]"
            ))
        })?;
        if !(1..=MAX_ORDER).contains(&order) {
            return Err(CliError::usage(format!(
                "--damper = '{damper}': N = {order} is outside [1, {MAX_ORDER}]"
            )));
        }
        let car = RationalCar::new(&params, order, DEFAULT_BAND_HZ)
            .map_err(|error| CliError::usage(error.to_string()))?;
        return Ok(Damper::Oustaloup(car));
    }
    match damper {
        "fractional" => Ok(Damper::Car(params)),
        "viscous-equivalent" => Ok(Damper::Car(
            viscous_equivalent(&params, matching)?.params.validate()?,
        )),
        other => Err(CliError::usage(format!(
            "--damper = '{other}' is not a damper (valid: fractional, viscous-equivalent, oustaloup:N)"
        ))),
    }
}

/// The figures of one car for the comparison.
fn figures(params: &ValidParams, analysis: &Analysis) -> serde_json::Value {
    let gains = steady_state_gains(&HalfCar::new(params), params);
    let stats = random_statistics(params);
    let bounce_peak = analysis.frf_peaks[0].first();
    serde_json::json!({
        "steady_amplitude": {
            "zc_m": gains[0].norm(),
            "theta_rad": gains[1].norm(),
            "z1_m": gains[2].norm(),
            "z2_m": gains[3].norm(),
        },
        "bounce_peak": {
            "f_hz": bounce_peak.map(|peak| peak.f_hz),
            "zc_per_z01": bounce_peak.map(|peak| peak.amplitude),
        },
        "max_av_mps2": analysis.comfort.max_av_mps2,
        "iso_total_mps2": analysis.iso_comfort.total_mps2,
        "random_road": match &stats {
            Ok(stats) => serde_json::json!({
                "awz_rms_mps2": stats.weighted[WeightedChannel::SeatVertical as usize],
                "iso_total_rms_mps2": stats.iso_total_mps2,
                "travel1_rms_m": stats.derived[0],
                "tire_load1_rms_n": stats.derived[2],
            }),
            Err(unbounded) => serde_json::json!({
                "awz_rms_mps2": null,
                "iso_total_rms_mps2": null,
                "travel1_rms_m": null,
                "tire_load1_rms_n": null,
                "unbounded": unbounded.to_string(),
            }),
        },
    })
}

/// `equivalent`: the viscous equivalent's springs and dashpots, and the two cars compared.
pub fn equivalent_json(args: &EquivalentArgs, out: &mut dyn Write) -> Result<(), CliError> {
    let matching = matching(&args.matching)?;
    let params = args.model.validated()?;
    let equivalent = viscous_equivalent(&params, matching)?;
    let viscous = equivalent.params.validate()?;
    let mut analyzer = Analyzer::new();
    let fractional_run = analyzer.analyze(&params)?;
    let viscous_run = analyzer.analyze(&viscous)?;
    let elements: serde_json::Map<String, serde_json::Value> = equivalent
        .elements
        .iter()
        .map(|element| {
            (
                element.key.to_owned(),
                serde_json::json!({
                    "k_eq_n_per_m": element.k_eq_n_per_m,
                    "c_eq_ns_per_m": element.c_eq_ns_per_m,
                }),
            )
        })
        .collect();
    let json = serde_json::json!({
        "match_hz": equivalent.match_hz,
        "matching": matching.label(),
        "elements": elements,
        "metrics": {
            "road_class": Params::from(params).road_class.key(),
            "fractional": figures(&params, &fractional_run),
            "viscous_equivalent": figures(&viscous, &viscous_run),
        },
    });
    write_json(out, &json)
}
