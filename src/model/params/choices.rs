//! The parameters that pick one of a few named options: the road profile, its ISO 8608 class
//! and the rear-input model.

use super::table::ParamGroup;
use super::Params;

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
///
/// The variants are in the order of the rows of [`CHOICES`], so that `id as usize` is the
/// row's index; a compile-time check enforces it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ChoiceId {
    /// The road profile ([`RoadProfile`]).
    RoadProfile,
    /// The ISO 8608 class ([`RoadClass`]).
    RoadClass,
    /// The rear-input model ([`RearInput`]).
    RearInput,
}

impl ChoiceId {
    /// Every choice, in the order of [`CHOICES`].
    pub const ALL: [Self; 3] = [Self::RoadProfile, Self::RoadClass, Self::RearInput];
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
        &CHOICES[self as usize]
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

// Row `i` of CHOICES describes the choice with discriminant `i`, one row per choice:
// `ChoiceId::spec` indexes the table, so a misordered or missing row must not compile.
const _: () = {
    // An exhaustive match: a new choice does not compile until it is seen here, where it must
    // join `ChoiceId::ALL` and `CHOICES`.
    match ChoiceId::RoadProfile {
        ChoiceId::RoadProfile | ChoiceId::RoadClass | ChoiceId::RearInput => {}
    }
    assert!(
        CHOICES.len() == ChoiceId::ALL.len(),
        "CHOICES needs one row per ChoiceId"
    );
    let mut row = 0;
    while row < CHOICES.len() {
        assert!(
            CHOICES[row].id as usize == row,
            "CHOICES is not in ChoiceId order"
        );
        assert!(
            ChoiceId::ALL[row] as usize == row,
            "ChoiceId::ALL is not in order"
        );
        row += 1;
    }
};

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_choice_is_its_own_row_and_keys_are_unique() {
        assert_eq!(CHOICES.len(), ChoiceId::ALL.len());
        for (row, &id) in ChoiceId::ALL.iter().enumerate() {
            assert_eq!(id as usize, row);
            assert_eq!(id.spec().id, id);
            assert_eq!(ChoiceId::from_key(id.spec().key), Some(id));
            assert!(CHOICES[row + 1..]
                .iter()
                .all(|other| other.key != id.spec().key));
        }
    }

    #[test]
    fn set_choice_reads_back_every_option() {
        let mut params = Params::default();
        for id in ChoiceId::ALL {
            for (key, _) in id.options() {
                assert!(params.set_choice(id, key));
                assert_eq!(params.choice(id), key);
            }
            assert!(!params.set_choice(id, "no-such-option"));
        }
    }
}
