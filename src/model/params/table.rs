//! The parameter table: every scalar parameter's key, label, unit, default and ranges.

use std::fmt;

/// Declares [`ParamId`] and [`ParamId::ALL`] from one list, so that the list of every
/// variant cannot miss one.
macro_rules! param_ids {
    ($($(#[$doc:meta])* $id:ident,)*) => {
        /// Identifies one scalar parameter of [`Params`](super::Params).
        ///
        /// The variants are in the order of the rows of [`PARAMS`] (the display order), so
        /// that `id as usize` is the row's index; a compile-time check enforces it.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize)]
        pub enum ParamId {
            $($(#[$doc])* $id,)*
        }

        impl ParamId {
            /// Every parameter, in the order of [`PARAMS`].
            pub const ALL: [ParamId; [$(ParamId::$id),*].len()] = [$(ParamId::$id),*];
        }
    };
}

param_ids! {
    /// Fractional order α of the suspension dampers.
    Alpha,
    /// Front suspension stiffness k2.
    K2,
    /// Rear suspension stiffness k4.
    K4,
    /// Front suspension damping h2.
    H2,
    /// Rear suspension damping h4.
    H4,
    /// Fractional order β of the tire dampers.
    Beta,
    /// Front tire stiffness k1.
    K1,
    /// Rear tire stiffness k3.
    K3,
    /// Front tire damping h1.
    H1,
    /// Rear tire damping h3.
    H3,
    /// Body mass m.
    BodyMass,
    /// Body pitch inertia I.
    Inertia,
    /// Front axle mass m1.
    FrontAxleMass,
    /// Rear axle mass m2.
    RearAxleMass,
    /// Distance from the centre of mass to the front axle.
    A,
    /// Distance from the centre of mass to the rear axle.
    B,
    /// Payload carried by the body (passengers, luggage).
    Payload,
    /// Where the payload sits, forward of the unloaded body's centre of mass.
    PayloadPosition,
    /// Vehicle speed v.
    SpeedKmh,
    /// Road wavelength l.
    Wavelength,
    /// Road amplitude A.
    Amplitude,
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

/// The fewest samples per period of the fastest frequency that [`Params::validate`](super::Params::validate) accepts.
pub const SAMPLES_PER_PERIOD_MIN: f64 = 4.0;

/// The most output samples one time-domain run computes: 2^18, 22 min at 200 Hz. It bounds a
/// run to about half a second in the browser, so that no input can freeze the page.
pub const MAX_SAMPLES: usize = 1 << 18;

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
    spec(P::Payload, "payload", "Payload", "m_p", "kg",
        "Mass carried by the body (passengers, luggage): it adds to m, moves the centre of mass towards itself and adds to the pitch inertia.",
        0.0, from_zero(1.0e4), (0.0, 1000.0), false, G::BodyAndAxles),
    spec(P::PayloadPosition, "payload-position", "Payload position", "x_p", "m",
        "Where the payload sits, measured forward from the unloaded body's centre of mass; it must lie within the wheelbase, from −b to a.",
        0.0, ValidRange { min: -20.0, min_inclusive: true, max: 20.0 }, (-1.705, 1.3), false, G::BodyAndAxles),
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
        &PARAMS[self as usize]
    }

    /// Looks a parameter up by its key (`"alpha"`, `"speed-kmh"`, …).
    pub fn from_key(key: &str) -> Option<Self> {
        PARAMS
            .iter()
            .find(|spec| spec.key == key)
            .map(|spec| spec.id)
    }
}

impl ParamSpec {
    /// `value` rounded to what its slider resolves: three significant digits on a logarithmic
    /// slider, about a thousandth of the slider's span (the nearest power of ten) on a linear
    /// one; kept inside the valid range. A value picked on a map or a trade-off is set so,
    /// so that its field shows as few digits as one set by hand (`10100`, not `10090.4`).
    pub fn round_to_slider(&self, value: f64) -> f64 {
        if !value.is_finite() || value == 0.0 {
            return value;
        }
        let step_exponent = if self.logarithmic {
            value.abs().log10().floor() - 2.0
        } else {
            ((self.slider.1 - self.slider.0).abs() / 1000.0)
                .log10()
                .round()
        };
        let step = 10f64.powf(step_exponent);
        let rounded = (value / step).round() * step;
        // Printed with the step's decimals, so that 0.548 is not 0.5480000000000001.
        let decimals = (-step_exponent).max(0.0) as usize;
        let rounded: f64 = format!("{rounded:.decimals$}").parse().unwrap_or(rounded);
        if self.valid.contains(rounded) {
            rounded
        } else {
            value
        }
    }
}

// Row `i` of the table describes the variant with discriminant `i`, and there is one row per
// variant: `ParamId::spec` indexes the table, so a misordered or missing row must not compile.
const _: () = {
    assert!(
        PARAMS.len() == ParamId::ALL.len(),
        "PARAMS needs one row per ParamId"
    );
    let mut row = 0;
    while row < PARAMS.len() {
        assert!(
            PARAMS[row].id as usize == row,
            "PARAMS is not in ParamId order"
        );
        row += 1;
    }
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_id_is_its_own_row_and_keys_are_unique() {
        assert_eq!(PARAMS.len(), ParamId::ALL.len());
        for (row, &id) in ParamId::ALL.iter().enumerate() {
            assert_eq!(id as usize, row);
            assert_eq!(id.spec().id, id);
        }
        for (row, spec) in PARAMS.iter().enumerate() {
            assert_eq!(spec.id as usize, row, "{}", spec.key);
            assert_eq!(spec.id.spec().id, spec.id);
            assert_eq!(spec.id.spec().key, spec.key);
            assert_eq!(ParamId::from_key(spec.key), Some(spec.id));
            assert!(PARAMS[row + 1..].iter().all(|other| other.id != spec.id));
            assert!(PARAMS[row + 1..].iter().all(|other| other.key != spec.key));
        }
    }

    #[test]
    fn a_value_rounded_to_its_slider_keeps_what_the_slider_resolves() {
        // h2's slider is logarithmic: three significant digits.
        assert_eq!(ParamId::H2.spec().round_to_slider(10_090.4), 10_100.0);
        assert_eq!(ParamId::H2.spec().round_to_slider(123.456), 123.0);
        // α's is linear over [0.05, 1]: thousandths.
        assert_eq!(ParamId::Alpha.spec().round_to_slider(0.548_27), 0.548);
        // The speed's over [5, 200] km/h: tenths, near a thousandth of the span.
        assert_eq!(ParamId::SpeedKmh.spec().round_to_slider(87.345), 87.3);
        // Rounding never leaves the valid range: α = 0.0002 stays, it would round to 0.
        assert_eq!(ParamId::Alpha.spec().round_to_slider(0.0002), 0.0002);
    }

    #[test]
    fn defaults_and_sliders_lie_in_the_valid_range() {
        for spec in PARAMS {
            assert!(spec.valid.contains(spec.default), "{}", spec.key);
            assert!(spec.valid.contains(spec.slider.0) && spec.valid.contains(spec.slider.1));
        }
    }
}
