//! The one source of truth for every model and simulation parameter.
//!
//! [`Params`] holds the values (SI units, except the speed, which is entered in km/h as the paper
//! does); [`PARAMS`] describes each of them once: its key (used by the CLI flags, URL state and
//! presets), label, symbol, unit, default (paper Table 1 and §4), the range in which the solver
//! accepts it, and the narrower range a slider offers. Everything that lists parameters reads
//! this table instead of keeping a copy of the list.
//!
//! This file is over 600 lines because it holds the parameter table, the choices, validation
//! and errors together. The planned split is `params/` with `table.rs`, `choices.rs` and
//! `validation.rs`; it keeps every public path through re-exports.

use std::fmt;

/// Identifies one scalar parameter of [`Params`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum ParamId {
    /// Fractional order α of the suspension dampers.
    Alpha,
    /// Fractional order β of the tire dampers.
    Beta,
    /// Body mass m.
    BodyMass,
    /// Body pitch inertia I.
    Inertia,
    /// Front axle mass m1.
    FrontAxleMass,
    /// Rear axle mass m2.
    RearAxleMass,
    /// Front tire stiffness k1.
    K1,
    /// Front suspension stiffness k2.
    K2,
    /// Rear tire stiffness k3.
    K3,
    /// Rear suspension stiffness k4.
    K4,
    /// Front tire damping h1.
    H1,
    /// Front suspension damping h2.
    H2,
    /// Rear tire damping h3.
    H3,
    /// Rear suspension damping h4.
    H4,
    /// Distance from the centre of mass to the front axle.
    A,
    /// Distance from the centre of mass to the rear axle.
    B,
    /// Road amplitude A.
    Amplitude,
    /// Road wavelength l.
    Wavelength,
    /// Vehicle speed v.
    SpeedKmh,
    /// End of the simulated time window.
    TEnd,
    /// Output sampling interval.
    Dt,
    /// ISO axis factor kx of the longitudinal (pitch-induced) acceleration.
    ComfortKx,
    /// ISO axis factor kz of the vertical acceleration.
    ComfortKz,
    /// Longitudinal distance L from the centre of mass to the passenger.
    ComfortLength,
    /// Seat position d ahead of the centre of mass, for the ISO 2631 vertical acceleration.
    SeatOffset,
    /// Seed of the random road's realization.
    RoadSeed,
    /// Height of the cosine bump (negative: a pothole).
    BumpHeight,
    /// Length of the cosine bump along the road.
    BumpLength,
}

/// Which kind of parameter a descriptor describes; used to group controls.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ParamGroup {
    /// α, suspension stiffness and damping.
    Suspension,
    /// β, tire stiffness and damping.
    Tires,
    /// Masses, inertia and geometry.
    BodyAndAxles,
    /// Speed, the road's profile and its numbers (and the rear-input model).
    Road,
    /// Time window and sampling.
    Simulation,
    /// Ride-comfort weighting factors.
    Comfort,
}

/// The interval in which the solver accepts a parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ValidRange {
    /// Lower bound.
    pub min: f64,
    /// Whether `min` itself is valid.
    pub min_inclusive: bool,
    /// Upper bound.
    pub max: f64,
}

impl ValidRange {
    /// Whether `value` lies in the range (NaN never does).
    pub fn contains(&self, value: f64) -> bool {
        let above_min = if self.min_inclusive {
            value >= self.min
        } else {
            value > self.min
        };
        above_min && value <= self.max
    }
}

impl fmt::Display for ValidRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let open = if self.min_inclusive { '[' } else { '(' };
        write!(f, "{open}{}, {}]", self.min, self.max)
    }
}

/// Everything known about one parameter.
#[derive(Clone, Copy, Debug)]
pub struct ParamSpec {
    /// Which parameter.
    pub id: ParamId,
    /// Stable machine name: the CLI flag is `--{key}`, the URL entry `{key}=…`.
    pub key: &'static str,
    /// Human label, e.g. "Suspension order".
    pub label: &'static str,
    /// Symbol as in the paper, e.g. "α", "k2".
    pub symbol: &'static str,
    /// Unit for display ("" for dimensionless).
    pub unit: &'static str,
    /// One-sentence explanation for tooltips and `--help`.
    pub help: &'static str,
    /// The paper's value (Table 1, §4).
    pub default: f64,
    /// Where the solver accepts the value.
    pub valid: ValidRange,
    /// The range a slider offers (inside `valid`).
    pub slider: (f64, f64),
    /// Whether a slider should be logarithmic (the range spans decades).
    pub logarithmic: bool,
    /// Grouping for the UI.
    pub group: ParamGroup,
}

const fn open_above_zero(max: f64) -> ValidRange {
    ValidRange {
        min: 0.0,
        min_inclusive: false,
        max,
    }
}

const fn from_zero(max: f64) -> ValidRange {
    ValidRange {
        min: 0.0,
        min_inclusive: true,
        max,
    }
}

#[allow(clippy::too_many_arguments)]
const fn spec(
    id: ParamId,
    key: &'static str,
    label: &'static str,
    symbol: &'static str,
    unit: &'static str,
    help: &'static str,
    default: f64,
    valid: ValidRange,
    slider: (f64, f64),
    logarithmic: bool,
    group: ParamGroup,
) -> ParamSpec {
    ParamSpec {
        id,
        key,
        label,
        symbol,
        unit,
        help,
        default,
        valid,
        slider,
        logarithmic,
        group,
    }
}

use ParamGroup as G;
use ParamId as P;

/// The descriptor table: one row per parameter, defaults from paper Table 1 and §4.
#[rustfmt::skip]
pub const PARAMS: &[ParamSpec] = &[
    spec(P::Alpha, "alpha", "Suspension order", "α", "",
        "Fractional order of the suspension dampers, F = h·D^α(Δz); α = 1 is a viscous damper.",
        0.5, ValidRange { min: 0.0, min_inclusive: false, max: 1.0 }, (0.05, 1.0), false, G::Suspension),
    spec(P::K2, "k2", "Front suspension stiffness", "k2", "N/m",
        "Spring rate of the front suspension.",
        22741.0, open_above_zero(1.0e7), (2000.0, 200000.0), true, G::Suspension),
    spec(P::K4, "k4", "Rear suspension stiffness", "k4", "N/m",
        "Spring rate of the rear suspension.",
        22741.0, open_above_zero(1.0e7), (2000.0, 200000.0), true, G::Suspension),
    spec(P::H2, "h2", "Front suspension damping", "h2", "N·s^α/m",
        "Coefficient of the front fractional damper; its unit depends on α.",
        3800.0, from_zero(1.0e6), (100.0, 50000.0), true, G::Suspension),
    spec(P::H4, "h4", "Rear suspension damping", "h4", "N·s^α/m",
        "Coefficient of the rear fractional damper; its unit depends on α.",
        4000.0, from_zero(1.0e6), (100.0, 50000.0), true, G::Suspension),
    spec(P::Beta, "beta", "Tire order", "β", "",
        "Fractional order of the tire dampers, F = h·D^β(Δz); β = 1 is a viscous damper.",
        0.5, ValidRange { min: 0.0, min_inclusive: false, max: 1.0 }, (0.05, 1.0), false, G::Tires),
    spec(P::K1, "k1", "Front tire stiffness", "k1", "N/m",
        "Vertical stiffness of the front tire.",
        220000.0, open_above_zero(1.0e8), (20000.0, 2000000.0), true, G::Tires),
    spec(P::K3, "k3", "Rear tire stiffness", "k3", "N/m",
        "Vertical stiffness of the rear tire.",
        220000.0, open_above_zero(1.0e8), (20000.0, 2000000.0), true, G::Tires),
    spec(P::H1, "h1", "Front tire damping", "h1", "N·s^β/m",
        "Coefficient of the front tire's fractional damper; its unit depends on β.",
        400.0, from_zero(1.0e6), (10.0, 10000.0), true, G::Tires),
    spec(P::H3, "h3", "Rear tire damping", "h3", "N·s^β/m",
        "Coefficient of the rear tire's fractional damper; its unit depends on β.",
        400.0, from_zero(1.0e6), (10.0, 10000.0), true, G::Tires),
    spec(P::BodyMass, "m", "Body mass", "m", "kg",
        "Sprung mass of the half car.",
        1535.0, open_above_zero(1.0e5), (200.0, 5000.0), true, G::BodyAndAxles),
    spec(P::Inertia, "inertia", "Body pitch inertia", "I", "kg·m²",
        "Moment of inertia of the body about the lateral axis through its centre of mass.",
        17577.0, open_above_zero(1.0e6), (500.0, 50000.0), true, G::BodyAndAxles),
    spec(P::FrontAxleMass, "m1", "Front axle mass", "m1", "kg",
        "Unsprung mass at the front.",
        128.0, open_above_zero(1.0e4), (10.0, 500.0), true, G::BodyAndAxles),
    spec(P::RearAxleMass, "m2", "Rear axle mass", "m2", "kg",
        "Unsprung mass at the rear.",
        128.0, open_above_zero(1.0e4), (10.0, 500.0), true, G::BodyAndAxles),
    spec(P::A, "a", "CoM to front axle", "a", "m",
        "Horizontal distance from the body's centre of mass to the front axle.",
        1.300, open_above_zero(20.0), (0.3, 3.0), false, G::BodyAndAxles),
    spec(P::B, "b", "CoM to rear axle", "b", "m",
        "Horizontal distance from the body's centre of mass to the rear axle.",
        1.705, open_above_zero(20.0), (0.3, 3.0), false, G::BodyAndAxles),
    spec(P::SpeedKmh, "speed-kmh", "Speed", "v", "km/h",
        "Constant forward speed of the car.",
        70.0, open_above_zero(500.0), (5.0, 200.0), false, G::Road),
    spec(P::Wavelength, "wavelength", "Road wavelength", "l", "m",
        "Wavelength of the sinusoidal road y = A·sin(2πx/l).",
        5.0, open_above_zero(1000.0), (0.5, 50.0), true, G::Road),
    spec(P::Amplitude, "amplitude", "Road amplitude", "A", "m",
        "Amplitude of the sinusoidal road; the model is linear, so responses scale with it.",
        0.1, open_above_zero(10.0), (0.005, 0.3), true, G::Road),
    spec(P::TEnd, "t-end", "Time window", "t_end", "s",
        "End of the simulated time window (the response is computed from 0 to t_end).",
        20.0, ValidRange { min: 0.0, min_inclusive: false, max: 600.0 }, (2.0, 60.0), false, G::Simulation),
    spec(P::Dt, "dt", "Sampling interval", "Δt", "s",
        "Spacing of the output samples; it must resolve the excitation and the wheel-hop mode.",
        0.005, ValidRange { min: 0.0, min_inclusive: false, max: 1.0 }, (0.001, 0.02), true, G::Simulation),
    spec(P::ComfortKx, "kx", "Axis factor kx", "kx", "",
        "Weight of the longitudinal (pitch-induced) acceleration in a_v (paper: 1.4).",
        1.4, from_zero(10.0), (0.0, 2.0), false, G::Comfort),
    spec(P::ComfortKz, "kz", "Axis factor kz", "kz", "",
        "Weight of the vertical acceleration in a_v (paper: 1.0).",
        1.0, from_zero(10.0), (0.0, 2.0), false, G::Comfort),
    spec(P::ComfortLength, "seat-distance", "Passenger distance L", "L", "m",
        "Longitudinal distance from the centre of mass to the passenger; a_wx = L·θ''.",
        1.0, from_zero(20.0), (0.0, 3.0), false, G::Comfort),
    spec(P::SeatOffset, "seat-offset", "Seat position", "d", "m",
        "Distance of the seat ahead of the centre of mass (negative: behind it); ISO 2631 weighs its vertical acceleration zc'' − d·θ''.",
        0.0, ValidRange { min: -20.0, min_inclusive: true, max: 20.0 }, (-2.0, 2.0), false, G::Comfort),
    spec(P::RoadSeed, "seed", "Random road seed", "seed", "",
        "Seed of the random road's phases: the same seed gives the same road (ISO 8608 profile only).",
        1.0, from_zero(4.0e9), (0.0, 100.0), false, G::Road),
    spec(P::BumpHeight, "bump-height", "Bump height", "h", "m",
        "Height of the cosine bump; negative for a pothole (bump profile only).",
        0.03, ValidRange { min: -1.0, min_inclusive: true, max: 1.0 }, (-0.15, 0.15), false, G::Road),
    spec(P::BumpLength, "bump-length", "Bump length", "L_b", "m",
        "Length of the cosine bump along the road (bump profile only).",
        3.0, open_above_zero(100.0), (0.2, 10.0), true, G::Road),
];

impl ParamId {
    /// The descriptor of this parameter.
    pub fn spec(self) -> &'static ParamSpec {
        // Every id has exactly one row; `all_ids_have_one_row` tests that.
        PARAMS
            .iter()
            .find(|spec| spec.id == self)
            .unwrap_or(&PARAMS[0])
    }

    /// Looks a parameter up by its key (`"alpha"`, `"speed-kmh"`, …).
    pub fn from_key(key: &str) -> Option<Self> {
        PARAMS
            .iter()
            .find(|spec| spec.key == key)
            .map(|spec| spec.id)
    }
}

/// How the rear wheel's road input is modelled (`docs/model.md`, "Road inputs").
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize,
)]
pub enum RearInput {
    /// The paper's equation 28: `z02 = A sin(Bvt + B(a+b))`, a phase lead present from t = 0.
    /// The default, so that the paper's figures reproduce.
    #[default]
    PaperPhaseLead,
    /// The physical delay: the rear wheel meets the front wheel's road `τ = (a+b)/v` later,
    /// `z02(t) = z01(t − τ)` for `t ≥ τ`, zero before.
    Delayed,
}

impl RearInput {
    /// All models, in display order.
    pub const ALL: [Self; 2] = [Self::PaperPhaseLead, Self::Delayed];

    /// The stable name used by the CLI (`--rear-input`) and the URL.
    pub fn key(self) -> &'static str {
        match self {
            Self::PaperPhaseLead => "paper",
            Self::Delayed => "delayed",
        }
    }

    /// Parses a stable name.
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|model| model.key() == key)
    }

    /// A label for the UI.
    pub fn label(self) -> &'static str {
        match self {
            Self::PaperPhaseLead => "paper (phase lead, eq. 28)",
            Self::Delayed => "delayed by (a+b)/v",
        }
    }
}

/// The road profile the car drives over.
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize,
)]
pub enum RoadProfile {
    /// The paper's sinusoid `A sin(2πx/l)` (eq. 10).
    #[default]
    Sine,
    /// A stationary random road of an ISO 8608 class, by harmonic superposition.
    Random,
    /// One cosine bump (or pothole, for a negative height) met by both wheels.
    Bump,
}

impl RoadProfile {
    /// All profiles, in display order.
    pub const ALL: [Self; 3] = [Self::Sine, Self::Random, Self::Bump];

    /// The stable name used by the CLI (`--road`) and the URL.
    pub fn key(self) -> &'static str {
        match self {
            Self::Sine => "sine",
            Self::Random => "random",
            Self::Bump => "bump",
        }
    }

    /// Parses a stable name.
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|profile| profile.key() == key)
    }

    /// A label for the UI.
    pub fn label(self) -> &'static str {
        match self {
            Self::Sine => "sinusoid (paper)",
            Self::Random => "random (ISO 8608)",
            Self::Bump => "bump or pothole",
        }
    }
}

/// A road roughness class of ISO 8608 (A: very good … H: very poor).
#[derive(
    Clone,
    Copy,
    Debug,
    Default,
    PartialEq,
    Eq,
    Hash,
    PartialOrd,
    Ord,
    serde::Serialize,
    serde::Deserialize,
)]
pub enum RoadClass {
    /// Very good.
    A,
    /// Good.
    B,
    /// Average.
    #[default]
    C,
    /// Poor.
    D,
    /// Very poor.
    E,
    /// F.
    F,
    /// G.
    G,
    /// H.
    H,
}

impl RoadClass {
    /// All classes, smoothest first.
    pub const ALL: [Self; 8] = [
        Self::A,
        Self::B,
        Self::C,
        Self::D,
        Self::E,
        Self::F,
        Self::G,
        Self::H,
    ];

    /// The stable name: the class letter.
    pub fn key(self) -> &'static str {
        ["A", "B", "C", "D", "E", "F", "G", "H"][self as usize]
    }

    /// Parses a class letter (either case).
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|class| class.key().eq_ignore_ascii_case(key))
    }

    /// A label for the UI.
    pub fn label(self) -> &'static str {
        [
            "A (very good)",
            "B (good)",
            "C (average)",
            "D (poor)",
            "E (very poor)",
            "F",
            "G",
            "H",
        ][self as usize]
    }

    /// The class's geometric-mean displacement PSD `Gd(n0)` at `n0 = 0.1` cycles/m, m³
    /// (ISO 8608 Table 1: 16·10⁻⁶ m³ for A, four times more for each next class).
    pub fn mean_gd_m3(self) -> f64 {
        16.0e-6 * 4.0_f64.powi(self as i32)
    }

    /// The class's span of `Gd(n0)`, m³: half to double its mean.
    pub fn gd_range_m3(self) -> (f64, f64) {
        (0.5 * self.mean_gd_m3(), 2.0 * self.mean_gd_m3())
    }
}

/// A parameter that picks one of a few named options rather than a number.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ChoiceId {
    /// The rear-input model ([`RearInput`]).
    RearInput,
    /// The road profile ([`RoadProfile`]).
    RoadProfile,
    /// The ISO 8608 class ([`RoadClass`]).
    RoadClass,
}

/// Everything known about one choice parameter; the counterpart of [`ParamSpec`].
#[derive(Clone, Copy, Debug)]
pub struct ChoiceSpec {
    /// Which choice.
    pub id: ChoiceId,
    /// Stable machine name: the CLI flag is `--{key}`, the URL entry `{key}=…`.
    pub key: &'static str,
    /// Human label.
    pub label: &'static str,
    /// One-sentence explanation for tooltips and `--help`.
    pub help: &'static str,
    /// Grouping for the UI.
    pub group: ParamGroup,
}

/// The choice parameters, as [`PARAMS`] lists the numbers.
pub const CHOICES: &[ChoiceSpec] = &[
    ChoiceSpec {
        id: ChoiceId::RoadProfile,
        key: "road",
        label: "Road profile",
        help: "What the car drives over: the paper's sinusoid, an ISO 8608 random road, or one bump or pothole.",
        group: ParamGroup::Road,
    },
    ChoiceSpec {
        id: ChoiceId::RoadClass,
        key: "road-class",
        label: "ISO 8608 class",
        help: "Roughness class of the random road, A (very good) to H; each is four times rougher than the one before.",
        group: ParamGroup::Road,
    },
    ChoiceSpec {
        id: ChoiceId::RearInput,
        key: "rear-input",
        label: "Rear input",
        help: "The paper's phase-lead rear input (eq. 28), or the physical delay (a+b)/v.",
        group: ParamGroup::Road,
    },
];

impl ChoiceId {
    /// The descriptor of this choice.
    pub fn spec(self) -> &'static ChoiceSpec {
        CHOICES
            .iter()
            .find(|spec| spec.id == self)
            .unwrap_or(&CHOICES[0])
    }

    /// Looks a choice up by its key (`"road"`, `"rear-input"`, …).
    pub fn from_key(key: &str) -> Option<Self> {
        CHOICES
            .iter()
            .find(|spec| spec.key == key)
            .map(|spec| spec.id)
    }

    /// Every option as `(key, label)`, in display order.
    pub fn options(self) -> Vec<(&'static str, &'static str)> {
        match self {
            Self::RearInput => RearInput::ALL.map(|o| (o.key(), o.label())).to_vec(),
            Self::RoadProfile => RoadProfile::ALL.map(|o| (o.key(), o.label())).to_vec(),
            Self::RoadClass => RoadClass::ALL.map(|o| (o.key(), o.label())).to_vec(),
        }
    }
}

impl Params {
    /// The key of the selected option of a choice.
    pub fn choice(&self, id: ChoiceId) -> &'static str {
        match id {
            ChoiceId::RearInput => self.rear_input.key(),
            ChoiceId::RoadProfile => self.road_profile.key(),
            ChoiceId::RoadClass => self.road_class.key(),
        }
    }

    /// Selects an option by its key; returns `false` (changing nothing) for an unknown key.
    pub fn set_choice(&mut self, id: ChoiceId, key: &str) -> bool {
        match id {
            ChoiceId::RearInput => RearInput::from_key(key).map(|o| self.rear_input = o),
            ChoiceId::RoadProfile => RoadProfile::from_key(key).map(|o| self.road_profile = o),
            ChoiceId::RoadClass => RoadClass::from_key(key).map(|o| self.road_class = o),
        }
        .is_some()
    }
}

/// A parameter outside its valid range, or a combination the solver cannot honour.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ParamError {
    /// One scalar parameter is outside its range (or NaN).
    #[error("{key} = {value} is outside its valid range {range}{}", unit_suffix(.unit))]
    OutOfRange {
        /// The parameter's key.
        key: &'static str,
        /// The offending value.
        value: f64,
        /// Where it must lie.
        range: ValidRange,
        /// Its unit.
        unit: &'static str,
    },
    /// The sampling interval is too coarse for the fastest frequency in the response.
    #[error(
        "dt = {dt} s is too coarse: the {what} at {freq_hz:.3} Hz needs dt ≤ {max_dt:.3e} s \
         (at least {SAMPLES_PER_PERIOD_MIN} samples per period); valid range (0, {max_dt:.3e}] s"
    )]
    SamplingTooCoarse {
        /// The requested interval, s.
        dt: f64,
        /// The largest acceptable interval, s.
        max_dt: f64,
        /// The frequency that limits it, Hz.
        freq_hz: f64,
        /// Which frequency ("excitation", "front wheel-hop mode", …).
        what: &'static str,
    },
    /// The time window ends before something the run needs has happened.
    #[error("t-end = {t_end} s is too short: {what} needs t-end of at least {needed:.3} s")]
    WindowTooShort {
        /// The requested window, s.
        t_end: f64,
        /// The shortest acceptable window, s.
        needed: f64,
        /// What needs the time.
        what: &'static str,
    },
    /// The window holds more samples than the solver will compute in one run.
    #[error(
        "t-end / dt = {samples} samples is more than the {MAX_SAMPLES} one run computes; \
         shorten t-end or enlarge dt"
    )]
    TooManySamples {
        /// Requested number of samples.
        samples: f64,
    },
}

fn unit_suffix(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    }
}

/// The fewest samples per period of the fastest frequency that `validate` accepts.
pub const SAMPLES_PER_PERIOD_MIN: f64 = 4.0;

/// The most output samples one time-domain run computes: 2^18, 22 min at 200 Hz. It bounds a
/// run to about half a second in the browser, so that no input can freeze the page.
pub const MAX_SAMPLES: usize = 1 << 18;

/// All parameters of one run. SI units except [`Params::speed_kmh`].
///
/// The defaults are the paper's (Table 1; A = 0.1 m, l = 5 m, v = 70 km/h, α = β = 0.5) with a
/// 20 s window sampled at 200 Hz.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct Params {
    /// Suspension fractional order α, in (0, 1].
    pub alpha: f64,
    /// Tire fractional order β, in (0, 1].
    pub beta: f64,
    /// Body mass m, kg.
    pub body_mass_kg: f64,
    /// Body pitch inertia I, kg·m².
    pub inertia_kgm2: f64,
    /// Front axle mass m1, kg.
    pub front_axle_mass_kg: f64,
    /// Rear axle mass m2, kg.
    pub rear_axle_mass_kg: f64,
    /// Front tire stiffness k1, N/m.
    pub k1_n_per_m: f64,
    /// Front suspension stiffness k2, N/m.
    pub k2_n_per_m: f64,
    /// Rear tire stiffness k3, N/m.
    pub k3_n_per_m: f64,
    /// Rear suspension stiffness k4, N/m.
    pub k4_n_per_m: f64,
    /// Front tire damping h1, N·s^β/m.
    pub h1: f64,
    /// Front suspension damping h2, N·s^α/m.
    pub h2: f64,
    /// Rear tire damping h3, N·s^β/m.
    pub h3: f64,
    /// Rear suspension damping h4, N·s^α/m.
    pub h4: f64,
    /// Centre of mass to front axle a, m.
    pub a_m: f64,
    /// Centre of mass to rear axle b, m.
    pub b_m: f64,
    /// Road amplitude A, m.
    pub amplitude_m: f64,
    /// Road wavelength l, m.
    pub wavelength_m: f64,
    /// Speed v, km/h.
    pub speed_kmh: f64,
    /// Rear-wheel input model.
    pub rear_input: RearInput,
    /// End of the time window, s.
    pub t_end_s: f64,
    /// Output sampling interval, s.
    pub dt_s: f64,
    /// Axis factor kx of a_v (paper eq. 31).
    pub comfort_kx: f64,
    /// Axis factor kz of a_v (paper eq. 31).
    pub comfort_kz: f64,
    /// Passenger distance L from the centre of mass, m.
    pub comfort_length_m: f64,
    /// Seat position d ahead of the centre of mass, m (ISO 2631 vertical acceleration).
    pub seat_offset_m: f64,
    /// Which road profile the car drives over.
    pub road_profile: RoadProfile,
    /// ISO 8608 class of the random road.
    pub road_class: RoadClass,
    /// Seed of the random road's phases (a whole number).
    pub road_seed: f64,
    /// Height of the cosine bump, m (negative: pothole).
    pub bump_height_m: f64,
    /// Length of the cosine bump, m.
    pub bump_length_m: f64,
}

impl Default for Params {
    fn default() -> Self {
        let mut params = Self {
            alpha: 0.0,
            beta: 0.0,
            body_mass_kg: 0.0,
            inertia_kgm2: 0.0,
            front_axle_mass_kg: 0.0,
            rear_axle_mass_kg: 0.0,
            k1_n_per_m: 0.0,
            k2_n_per_m: 0.0,
            k3_n_per_m: 0.0,
            k4_n_per_m: 0.0,
            h1: 0.0,
            h2: 0.0,
            h3: 0.0,
            h4: 0.0,
            a_m: 0.0,
            b_m: 0.0,
            amplitude_m: 0.0,
            wavelength_m: 0.0,
            speed_kmh: 0.0,
            rear_input: RearInput::default(),
            t_end_s: 0.0,
            dt_s: 0.0,
            comfort_kx: 0.0,
            comfort_kz: 0.0,
            comfort_length_m: 0.0,
            seat_offset_m: 0.0,
            road_profile: RoadProfile::default(),
            road_class: RoadClass::default(),
            road_seed: 0.0,
            bump_height_m: 0.0,
            bump_length_m: 0.0,
        };
        for spec in PARAMS {
            params.set(spec.id, spec.default);
        }
        params
    }
}

impl Params {
    /// Speed v in m/s.
    pub fn speed_mps(&self) -> f64 {
        self.speed_kmh / 3.6
    }

    /// Road circular frequency ω = Bv = 2πv/l, rad/s (paper eq. 10–11).
    pub fn excitation_omega_rad_s(&self) -> f64 {
        2.0 * std::f64::consts::PI * self.speed_mps() / self.wavelength_m
    }

    /// Excitation frequency f = v/l, Hz.
    pub fn excitation_hz(&self) -> f64 {
        self.speed_mps() / self.wavelength_m
    }

    /// Phase lead of the paper's rear input, B(a+b), rad (paper eq. 28).
    pub fn rear_phase_rad(&self) -> f64 {
        2.0 * std::f64::consts::PI * (self.a_m + self.b_m) / self.wavelength_m
    }

    /// Time for the rear wheel to reach the front wheel's road, τ = (a+b)/v, s.
    pub fn rear_delay_s(&self) -> f64 {
        (self.a_m + self.b_m) / self.speed_mps()
    }

    /// Undamped wheel-hop frequencies (front, rear) with the body held fixed,
    /// `sqrt((k_tire + k_susp)/m_axle)/2π`, Hz: the fastest free motion of the model.
    pub fn wheel_hop_estimate_hz(&self) -> (f64, f64) {
        let two_pi = 2.0 * std::f64::consts::PI;
        (
            ((self.k1_n_per_m + self.k2_n_per_m) / self.front_axle_mass_kg).sqrt() / two_pi,
            ((self.k3_n_per_m + self.k4_n_per_m) / self.rear_axle_mass_kg).sqrt() / two_pi,
        )
    }

    /// Time the bump takes to pass under one wheel, `L_b / v`, s.
    pub fn bump_duration_s(&self) -> f64 {
        self.bump_length_m / self.speed_mps()
    }

    /// Whether a parameter affects the result under the selected road profile: the
    /// sinusoid's amplitude and wavelength, the random road's seed and the bump's size each
    /// matter only for their own profile.
    pub fn is_used(&self, id: ParamId) -> bool {
        match id {
            ParamId::Amplitude | ParamId::Wavelength => self.road_profile == RoadProfile::Sine,
            ParamId::RoadSeed => self.road_profile == RoadProfile::Random,
            ParamId::BumpHeight | ParamId::BumpLength => self.road_profile == RoadProfile::Bump,
            _ => true,
        }
    }

    /// Whether a choice affects the result: the class only on the random road, and the
    /// rear-input model only on the sinusoid (the random road and the bump always reach the
    /// rear wheel `(a+b)/v` later).
    pub fn choice_is_used(&self, id: ChoiceId) -> bool {
        match id {
            ChoiceId::RoadProfile => true,
            ChoiceId::RoadClass => self.road_profile == RoadProfile::Random,
            ChoiceId::RearInput => self.road_profile == RoadProfile::Sine,
        }
    }

    /// Number of output samples on `[0, t_end]`, both ends included.
    pub fn sample_count(&self) -> usize {
        (self.t_end_s / self.dt_s).round() as usize + 1
    }

    /// Checks every parameter against its range, then the sampling against the fastest
    /// frequency of the response (excitation, wheel hop) and the size of the run.
    pub fn validate(&self) -> Result<(), ParamError> {
        for spec in PARAMS {
            let value = self.get(spec.id);
            if !spec.valid.contains(value) {
                return Err(ParamError::OutOfRange {
                    key: spec.key,
                    value,
                    range: spec.valid,
                    unit: spec.unit,
                });
            }
        }
        let samples = self.t_end_s / self.dt_s;
        if samples > MAX_SAMPLES as f64 {
            return Err(ParamError::TooManySamples { samples });
        }
        let (front_hop_hz, rear_hop_hz) = self.wheel_hop_estimate_hz();
        // The road's own fastest content: the sinusoid's frequency, or for the bump the
        // frequency of its cosine, v/L_b. (A random road's realization leaves out what dt
        // cannot resolve and says so; see `analysis::random_road`.)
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
        Ok(())
    }
}

/// `Params::get` and `Params::set` from one list of which field each [`ParamId`] names.
macro_rules! param_accessors {
    ($($id:ident => $field:ident),* $(,)?) => {
        impl Params {
            /// The value of one parameter.
            pub fn get(&self, id: ParamId) -> f64 {
                match id {
                    $(P::$id => self.$field,)*
                }
            }

            /// Sets one parameter (without validation: call [`Params::validate`]).
            pub fn set(&mut self, id: ParamId, value: f64) {
                match id {
                    $(P::$id => self.$field = value,)*
                }
            }
        }
    };
}

param_accessors! {
    Alpha => alpha,
    Beta => beta,
    BodyMass => body_mass_kg,
    Inertia => inertia_kgm2,
    FrontAxleMass => front_axle_mass_kg,
    RearAxleMass => rear_axle_mass_kg,
    K1 => k1_n_per_m,
    K2 => k2_n_per_m,
    K3 => k3_n_per_m,
    K4 => k4_n_per_m,
    H1 => h1,
    H2 => h2,
    H3 => h3,
    H4 => h4,
    A => a_m,
    B => b_m,
    Amplitude => amplitude_m,
    Wavelength => wavelength_m,
    SpeedKmh => speed_kmh,
    TEnd => t_end_s,
    Dt => dt_s,
    ComfortKx => comfort_kx,
    ComfortKz => comfort_kz,
    ComfortLength => comfort_length_m,
    SeatOffset => seat_offset_m,
    RoadSeed => road_seed,
    BumpHeight => bump_height_m,
    BumpLength => bump_length_m,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_ids_have_one_row_and_keys_are_unique() {
        for (i, spec) in PARAMS.iter().enumerate() {
            assert_eq!(spec.id.spec().key, spec.key);
            assert_eq!(ParamId::from_key(spec.key), Some(spec.id));
            assert!(PARAMS[i + 1..].iter().all(|other| other.id != spec.id));
            assert!(spec.valid.contains(spec.default), "{}", spec.key);
            assert!(spec.valid.contains(spec.slider.0) && spec.valid.contains(spec.slider.1));
        }
        assert_eq!(PARAMS.len(), 28);
    }

    #[test]
    fn defaults_are_table_1() {
        let p = Params::default();
        assert_eq!(p.body_mass_kg, 1535.0);
        assert_eq!(p.inertia_kgm2, 17577.0);
        assert_eq!((p.h2, p.h4), (3800.0, 4000.0));
        assert_eq!((p.a_m, p.b_m), (1.3, 1.705));
        assert!(p.validate().is_ok());
        // 70 km/h over 5 m: 3.89 Hz (paper §4.3.1).
        assert!((p.excitation_hz() - 3.888_888_9).abs() < 1e-6);
    }

    #[test]
    fn get_and_set_address_the_same_field() {
        let mut p = Params::default();
        for (i, spec) in PARAMS.iter().enumerate() {
            p.set(spec.id, i as f64 + 0.25);
        }
        for (i, spec) in PARAMS.iter().enumerate() {
            assert_eq!(p.get(spec.id), i as f64 + 0.25);
        }
        assert_eq!(
            p.k3_n_per_m,
            PARAMS.iter().position(|s| s.id == P::K3).unwrap() as f64 + 0.25
        );
    }

    #[test]
    fn validation_names_the_parameter() {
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
