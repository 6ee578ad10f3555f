//! What a map pixel or a design's objective measures: one number per parameter set, from the
//! exact steady state on the sinusoid or the exact statistics on the random road.

use crate::analysis::comfort::random_road::RandomStatistics;
use crate::analysis::frequency::steady::SteadyState;
use crate::analysis::response::derived::Derived;
use crate::model::half_car::{Derivative, Dof, Wheel};
use crate::model::iso2631_weighting::WeightedChannel;
use crate::model::params::{Params, RoadProfile};

/// Declares [`Metric`] and [`Metric::ALL`] from one list.
macro_rules! metrics {
    ($($id:ident),* $(,)?) => {
        /// A figure of merit of one parameter set.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
        pub enum Metric {
            $(
                #[allow(missing_docs)]
                $id,
            )*
        }

        impl Metric {
            /// Every metric, in the order of `--list-metrics` and the app's menu.
            pub const ALL: [Metric; [$(Metric::$id),*].len()] = [$(Metric::$id),*];
        }
    };
}

metrics!(
    ZcAmplitude,
    ThetaAmplitude,
    Z1Amplitude,
    Z2Amplitude,
    ZcAccelerationAmplitude,
    AvSteady,
    AwzSteady,
    IsoTotalSteady,
    Travel1Amplitude,
    Travel2Amplitude,
    TireLoad1Ratio,
    TireLoad2Ratio,
    ZcRms,
    ZcAccelerationRms,
    AwzRms,
    AvRms,
    IsoTotalRms,
    Travel1Rms,
    Travel2Rms,
    TireLoad1Rms,
    TireLoad2Rms,
);

/// Everything known about one metric.
#[derive(Clone, Copy, Debug)]
pub struct MetricSpec {
    /// Stable machine name: the CLI's `--metric`, the CSV header, the URL entry.
    pub key: &'static str,
    /// Human label.
    pub label: &'static str,
    /// SI unit ("" for a ratio).
    pub unit: &'static str,
    /// The road it is defined on: the sinusoid (steady state) or the random road (RMS).
    pub road: RoadProfile,
}

const fn sine(key: &'static str, label: &'static str, unit: &'static str) -> MetricSpec {
    MetricSpec {
        key,
        label,
        unit,
        road: RoadProfile::Sine,
    }
}

const fn random(key: &'static str, label: &'static str, unit: &'static str) -> MetricSpec {
    MetricSpec {
        key,
        label,
        unit,
        road: RoadProfile::Random,
    }
}

impl Metric {
    /// The descriptor of this metric.
    pub fn spec(self) -> MetricSpec {
        match self {
            Self::ZcAmplitude => sine("zc-amplitude", "body bounce amplitude |zc|", "m"),
            Self::ThetaAmplitude => sine("theta-amplitude", "body pitch amplitude |θ|", "rad"),
            Self::Z1Amplitude => sine("z1-amplitude", "front axle amplitude |z1|", "m"),
            Self::Z2Amplitude => sine("z2-amplitude", "rear axle amplitude |z2|", "m"),
            Self::ZcAccelerationAmplitude => sine(
                "zca-amplitude",
                "body acceleration amplitude |zc''|",
                "m/s²",
            ),
            Self::AvSteady => sine("av-steady", "paper's a_v in the steady state", "m/s²"),
            Self::AwzSteady => sine("awz-steady", "ISO 2631 seat a_wz (Wk) RMS", "m/s²"),
            Self::IsoTotalSteady => sine("iso-total-steady", "ISO 2631 total a_v RMS", "m/s²"),
            Self::Travel1Amplitude => sine(
                "travel1-amplitude",
                "front suspension travel amplitude",
                "m",
            ),
            Self::Travel2Amplitude => {
                sine("travel2-amplitude", "rear suspension travel amplitude", "m")
            }
            Self::TireLoad1Ratio => sine(
                "tire-load1-ratio",
                "front dynamic tire load / static load (≥ 1: lift-off)",
                "",
            ),
            Self::TireLoad2Ratio => sine(
                "tire-load2-ratio",
                "rear dynamic tire load / static load (≥ 1: lift-off)",
                "",
            ),
            Self::ZcRms => random("zc-rms", "body bounce RMS", "m"),
            Self::ZcAccelerationRms => random("zca-rms", "body acceleration zc'' RMS", "m/s²"),
            Self::AwzRms => random("awz-rms", "ISO 2631 seat a_wz (Wk) RMS", "m/s²"),
            Self::AvRms => random("av-rms", "paper's a_v (unweighted) RMS", "m/s²"),
            Self::IsoTotalRms => random("iso-total-rms", "ISO 2631 total a_v RMS", "m/s²"),
            Self::Travel1Rms => random("travel1-rms", "front suspension travel RMS", "m"),
            Self::Travel2Rms => random("travel2-rms", "rear suspension travel RMS", "m"),
            Self::TireLoad1Rms => random("tire-load1-rms", "front dynamic tire load RMS", "N"),
            Self::TireLoad2Rms => random("tire-load2-rms", "rear dynamic tire load RMS", "N"),
        }
    }

    /// The metric called `key`.
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|metric| metric.spec().key == key)
    }

    /// Whether it needs the random road (else the sinusoid).
    pub fn is_random(self) -> bool {
        self.spec().road == RoadProfile::Random
    }

    /// Its value in the steady state on the sinusoid; `None` for a random-road metric.
    pub fn of_steady(self, steady: &SteadyState, params: &Params) -> Option<f64> {
        let amplitude = |dof| steady.amplitude(dof, Derivative::Displacement);
        Some(match self {
            Self::ZcAmplitude => amplitude(Dof::Bounce),
            Self::ThetaAmplitude => amplitude(Dof::Pitch),
            Self::Z1Amplitude => amplitude(Dof::FrontAxle),
            Self::Z2Amplitude => amplitude(Dof::RearAxle),
            Self::ZcAccelerationAmplitude => {
                steady.amplitude(Dof::Bounce, Derivative::Acceleration)
            }
            Self::AvSteady => steady.paper_av_mps2(params),
            Self::AwzSteady => steady.weighted_rms(WeightedChannel::SeatVertical, params),
            Self::IsoTotalSteady => steady.iso_total_mps2(params),
            Self::Travel1Amplitude => steady.derived_amplitude(Derived::FrontTravel, params),
            Self::Travel2Amplitude => steady.derived_amplitude(Derived::RearTravel, params),
            Self::TireLoad1Ratio => steady.tire_load_ratio(params, Wheel::Front),
            Self::TireLoad2Ratio => steady.tire_load_ratio(params, Wheel::Rear),
            _ => return None,
        })
    }

    /// Its value among the random road's statistics; `None` for a steady-state metric.
    pub fn of_random(self, stats: &RandomStatistics) -> Option<f64> {
        let derived = |output: Derived| stats.derived[output as usize];
        Some(match self {
            Self::ZcRms => stats.dof[Dof::Bounce as usize][0],
            Self::ZcAccelerationRms => stats.dof[Dof::Bounce as usize][2],
            Self::AwzRms => stats.weighted[WeightedChannel::SeatVertical as usize],
            Self::AvRms => stats.paper_av_mps2,
            Self::IsoTotalRms => stats.iso_total_mps2,
            Self::Travel1Rms => derived(Derived::FrontTravel),
            Self::Travel2Rms => derived(Derived::RearTravel),
            Self::TireLoad1Rms => derived(Derived::FrontTireLoad),
            Self::TireLoad2Rms => derived(Derived::RearTireLoad),
            _ => return None,
        })
    }

    /// Its label with the unit, for a colour bar or an axis: `body bounce amplitude |zc| (m)`.
    pub fn title(self) -> String {
        let spec = self.spec();
        if spec.unit.is_empty() {
            spec.label.to_owned()
        } else {
            format!("{} ({})", spec.label, spec.unit)
        }
    }

    /// The level at which the value changes meaning, if there is one: a tire-load ratio of 1
    /// is lift-off (the map draws that contour).
    pub fn critical_level(self) -> Option<f64> {
        matches!(self, Self::TireLoad1Ratio | Self::TireLoad2Ratio).then_some(1.0)
    }
}
