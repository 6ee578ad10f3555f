//! Sweep mode: up to four values of one parameter, overlaid on every view (the paper's figures
//! 9–35 are all of this kind).

use crate::model::params::ParamSpec;
use crate::{ParamId, Params};

/// The most values one sweep overlays.
pub const MAX_VALUES: usize = 4;

/// Which parameter is swept, over which values.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepSettings {
    /// Whether the views show the sweep instead of the current run.
    pub enabled: bool,
    /// The swept parameter.
    pub param: ParamId,
    /// The values; the first `count` are used.
    pub values: [f64; MAX_VALUES],
    /// How many values are overlaid (1…4).
    pub count: usize,
    /// Whether the front and rear counterpart (k2 and k4, h2 and h4, …) take the same value, as
    /// the paper does in its sweeps.
    pub both_axles: bool,
}

impl Default for SweepSettings {
    fn default() -> Self {
        let param = ParamId::Alpha;
        Self {
            enabled: false,
            param,
            values: default_values(param),
            count: MAX_VALUES,
            both_axles: true,
        }
    }
}

impl SweepSettings {
    /// The parameter sets of the sweep: the current parameters with the swept one (and its
    /// counterpart, if linked) set to each value.
    pub fn targets(&self, params: &Params) -> Vec<Params> {
        let partner = self.both_axles.then(|| partner(self.param)).flatten();
        self.values
            .iter()
            .take(self.count.min(MAX_VALUES))
            .map(|&value| {
                let mut target = *params;
                target.set(self.param, value);
                if let Some(other) = partner {
                    target.set(other, value);
                }
                target
            })
            .collect()
    }

    /// The legend name of value `value`, e.g. `α = 0.3` or `k2 = k4 = 10000 N/m`.
    pub fn label(&self, value: f64) -> String {
        let spec = self.param.spec();
        let symbols = match self.both_axles.then(|| partner(self.param)).flatten() {
            Some(other) => format!("{} = {}", spec.symbol, other.spec().symbol),
            None => spec.symbol.to_owned(),
        };
        let unit = if spec.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", spec.unit)
        };
        format!(
            "{symbols} = {}{unit}",
            crate::app::plot::helpers::format_value(value)
        )
    }
}

/// The rear counterpart of a front parameter and vice versa.
pub fn partner(id: ParamId) -> Option<ParamId> {
    use ParamId as P;
    Some(match id {
        P::K1 => P::K3,
        P::K3 => P::K1,
        P::K2 => P::K4,
        P::K4 => P::K2,
        P::H1 => P::H3,
        P::H3 => P::H1,
        P::H2 => P::H4,
        P::H4 => P::H2,
        P::FrontAxleMass => P::RearAxleMass,
        P::RearAxleMass => P::FrontAxleMass,
        _ => return None,
    })
}

/// The paper's sweep values where it has one (§4.3), otherwise four values spread over the
/// slider range (geometrically for logarithmic sliders).
pub fn default_values(id: ParamId) -> [f64; MAX_VALUES] {
    use ParamId as P;
    match id {
        P::Alpha | P::Beta => [0.3, 0.5, 0.7, 1.0],
        P::K2 | P::K4 => [10_000.0, 15_000.0, 20_000.0, 25_000.0],
        P::H2 | P::H4 => [1000.0, 3000.0, 5000.0, 7000.0],
        P::K1 | P::K3 => [100_000.0, 150_000.0, 200_000.0, 250_000.0],
        P::H1 | P::H3 => [100.0, 300.0, 500.0, 700.0],
        P::SpeedKmh => [50.0, 70.0, 100.0, 120.0],
        P::Wavelength => [1.0, 3.0, 5.0, 10.0],
        _ => spread(id.spec()),
    }
}

fn spread(spec: &ParamSpec) -> [f64; MAX_VALUES] {
    let (lo, hi) = spec.slider;
    std::array::from_fn(|i| {
        let fraction = i as f64 / (MAX_VALUES - 1) as f64;
        if spec.logarithmic && lo > 0.0 {
            lo * (hi / lo).powf(fraction)
        } else {
            lo + (hi - lo) * fraction
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linked_sweep_sets_both_axles() {
        let sweep = SweepSettings {
            enabled: true,
            param: ParamId::H2,
            values: default_values(ParamId::H2),
            ..SweepSettings::default()
        };
        let targets = sweep.targets(&Params::default());
        assert_eq!(targets.len(), 4);
        assert_eq!((targets[1].h2, targets[1].h4), (3000.0, 3000.0));
        assert_eq!(sweep.label(3000.0), "h2 = h4 = 3000 N·s^α/m");
    }

    #[test]
    fn the_benchmarks_alpha_sweep_is_the_default_one() {
        let runs = crate::analysis::recompute::ALPHA_SWEEP_RUNS;
        assert_eq!(runs[0], Params::default().alpha);
        assert_eq!(runs[1..], default_values(ParamId::Alpha));
    }

    #[test]
    fn spread_values_lie_on_the_slider() {
        for spec in crate::model::params::PARAMS {
            for value in default_values(spec.id) {
                assert!(spec.valid.contains(value), "{} {value}", spec.key);
            }
        }
    }
}
