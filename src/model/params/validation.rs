//! Checking a parameter set once, where it enters: [`Params::validate`] returns a
//! [`ValidParams`], and the solver's entry points take that type instead of checking again.

use super::error::ParamError;
use super::table::{ParamSpec, MAX_SAMPLES, PARAMS, SAMPLES_PER_PERIOD_MIN};
use super::{ParamId, Params, RoadProfile};

/// A parameter set that passed every check of [`Params::validate`]: each parameter in its
/// valid range, the sampling fine enough for the fastest frequency of the response, the run
/// not too long.
///
/// The solver's entry points (`ResponseSolver::solve`, `frf`, `natural_frequencies`, the
/// random road's statistics and realization) take this type, so a set is checked once where
/// it enters (the CLI's flags, the app's recompute, [`TryFrom`]) and never again. It
/// dereferences to [`Params`] for reading; there is no way to change a value without checking
/// again.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ValidParams(Params);

impl ValidParams {
    /// The checked parameters.
    pub fn params(&self) -> &Params {
        &self.0
    }

    /// The parameters, to change and check again.
    pub fn into_params(self) -> Params {
        self.0
    }
}

impl ValidParams {
    /// The same set as one that passed the range checks (which every valid set did).
    pub fn in_range(&self) -> InRangeParams {
        InRangeParams(self.0)
    }
}

/// A parameter set whose every value lies in its valid range, the checks of
/// [`Params::check_ranges`]. The frequency-domain results (the steady state on the sinusoid,
/// the random road's exact statistics, the design-space maps) need nothing more: they have no
/// time grid, so the sampling and window checks of [`ValidParams`] do not apply to them.
///
/// Read back from a message (the app's compute worker), a set is checked again.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "Params", into = "Params")]
pub struct InRangeParams(Params);

impl TryFrom<Params> for InRangeParams {
    type Error = ParamError;

    fn try_from(params: Params) -> Result<Self, ParamError> {
        params.check_ranges()
    }
}

impl From<InRangeParams> for Params {
    fn from(checked: InRangeParams) -> Self {
        checked.0
    }
}

impl InRangeParams {
    /// Sets one parameter, checking only its range (the others were checked already).
    ///
    /// # Errors
    /// `value` is outside the parameter's range; the set is unchanged.
    pub fn set(&mut self, id: ParamId, value: f64) -> Result<(), ParamError> {
        check_range(id.spec(), value)?;
        self.0.set(id, value);
        Ok(())
    }

    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.0
    }
}

impl std::ops::Deref for InRangeParams {
    type Target = Params;

    fn deref(&self) -> &Params {
        &self.0
    }
}

impl std::ops::Deref for ValidParams {
    type Target = Params;

    fn deref(&self) -> &Params {
        &self.0
    }
}

impl TryFrom<Params> for ValidParams {
    type Error = ParamError;

    fn try_from(params: Params) -> Result<Self, ParamError> {
        params.validate()
    }
}

impl From<ValidParams> for Params {
    fn from(valid: ValidParams) -> Self {
        valid.0
    }
}

impl Params {
    /// Checks every parameter against its range, and nothing else: what the frequency-domain
    /// results need (see [`InRangeParams`]).
    ///
    /// # Errors
    /// The first parameter outside its range, with its value and the range.
    pub fn check_ranges(&self) -> Result<InRangeParams, ParamError> {
        for spec in PARAMS {
            check_range(spec, self.get(spec.id))?;
        }
        let position = self.payload_position_m;
        if !(-self.b_m..=self.a_m).contains(&position) {
            return Err(ParamError::PayloadOutsideWheelbase {
                position,
                rear: -self.b_m,
                front: self.a_m,
            });
        }
        Ok(InRangeParams(*self))
    }

    /// Checks every parameter against its range, then the sampling against the fastest
    /// frequency of the response (excitation, wheel hop) and the size of the run; on success
    /// the checked copy that the solver's entry points take.
    ///
    /// # Errors
    /// The first failed check, naming the parameter, its value and its valid range.
    pub fn validate(&self) -> Result<ValidParams, ParamError> {
        self.check_ranges()?;
        let samples = self.t_end_s / self.dt_s;
        if samples > MAX_SAMPLES as f64 {
            return Err(ParamError::TooManySamples { samples });
        }
        let (front_hop_hz, rear_hop_hz) = self.wheel_hop_estimate_hz();
        // The road's own fastest content: the sinusoid's frequency, or for the bump the
        // frequency of its cosine, v/L_b. (A random road's realization leaves out what dt
        // cannot resolve and says so; see `analysis::comfort::random_road`.)
        let road = match self.road_profile {
            RoadProfile::Sine => Some((self.excitation_hz(), "road excitation")),
            RoadProfile::Bump => Some((1.0 / self.bump_duration_s(), "bump (v / bump length)")),
            RoadProfile::Random => None,
        };
        if self.road_profile == RoadProfile::Bump {
            let needed = self.rear_delay_s() + self.bump_duration_s();
            if self.t_end_s < needed {
                return Err(ParamError::WindowTooShort {
                    t_end: self.t_end_s,
                    needed,
                    what: "the rear wheel to cross the bump ((a+b)/v + L_b/v)",
                });
            }
        }
        for (freq_hz, what) in road.into_iter().chain([
            (front_hop_hz, "front wheel-hop mode"),
            (rear_hop_hz, "rear wheel-hop mode"),
        ]) {
            let max_dt = 1.0 / (SAMPLES_PER_PERIOD_MIN * freq_hz);
            if self.dt_s > max_dt {
                return Err(ParamError::SamplingTooCoarse {
                    dt: self.dt_s,
                    max_dt,
                    freq_hz,
                    what,
                });
            }
        }
        Ok(ValidParams(*self))
    }
}

/// Whether `value` lies in the range of the parameter `spec` describes.
fn check_range(spec: &ParamSpec, value: f64) -> Result<(), ParamError> {
    if spec.valid.contains(value) {
        Ok(())
    } else {
        Err(ParamError::OutOfRange {
            key: spec.key,
            value,
            range: spec.valid,
            unit: spec.unit,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid() {
        let valid = Params::default().validate().unwrap();
        assert_eq!(*valid.params(), Params::default());
        assert_eq!(ValidParams::try_from(Params::default()), Ok(valid));
    }

    #[test]
    fn validation_names_the_parameter_and_its_range() {
        let mut p = Params {
            alpha: 1.5,
            ..Params::default()
        };
        let message = p.validate().unwrap_err().to_string();
        assert!(
            message.contains("alpha = 1.5") && message.contains("(0, 1]"),
            "{message}"
        );
        p = Params::default();
        p.h2 = -1.0;
        assert!(p.validate().unwrap_err().to_string().contains("h2 = -1"));
        p = Params::default();
        p.k1_n_per_m = f64::NAN;
        assert!(p.validate().unwrap_err().to_string().contains("k1 = NaN"));
        p = Params::default();
        p.dt_s = 0.05;
        assert!(matches!(
            p.validate(),
            Err(ParamError::SamplingTooCoarse { .. })
        ));
    }
}
