//! One-click parameter sets for teaching: the paper's case, integer-order damping, a soft and a
//! stiff suspension.

use crate::{ParamId, Params};

/// A named change of the parameters.
#[derive(Clone, Copy, Debug)]
pub struct Preset {
    /// Stable name (for tests and the experiments).
    pub key: &'static str,
    /// Button text.
    pub label: &'static str,
    /// Tooltip: what it sets, with the numbers.
    pub help: &'static str,
    /// Whether it starts from the defaults (otherwise it edits the current parameters, keeping
    /// the road and the speed a teacher has set).
    pub from_defaults: bool,
    /// The parameters it sets.
    pub values: &'static [(ParamId, f64)],
}

/// The presets, in button order.
pub const PRESETS: &[Preset] = &[
    Preset {
        key: "paper",
        label: "Paper",
        help: "Every parameter at the paper's value (Table 1; A = 0.1 m, l = 5 m, v = 70 km/h, α = β = 0.5).",
        from_defaults: true,
        values: &[],
    },
    Preset {
        key: "integer-order",
        label: "Integer order",
        help: "α = β = 1: the dampers become classical viscous dashpots (h in N·s/m); everything else stays.",
        from_defaults: false,
        values: &[(ParamId::Alpha, 1.0), (ParamId::Beta, 1.0)],
    },
    Preset {
        key: "soft",
        label: "Soft",
        help: "k2 = k4 = 12000 N/m, h2 = h4 = 1500 N·s^α/m (about half the paper's spring rate): a lower, less damped bounce.",
        from_defaults: false,
        values: &[
            (ParamId::K2, 12_000.0),
            (ParamId::K4, 12_000.0),
            (ParamId::H2, 1_500.0),
            (ParamId::H4, 1_500.0),
        ],
    },
    Preset {
        key: "stiff",
        label: "Stiff",
        help: "k2 = k4 = 60000 N/m, h2 = h4 = 8000 N·s^α/m (a sports setting): a higher bounce frequency, more road felt.",
        from_defaults: false,
        values: &[
            (ParamId::K2, 60_000.0),
            (ParamId::K4, 60_000.0),
            (ParamId::H2, 8_000.0),
            (ParamId::H4, 8_000.0),
        ],
    },
];

impl Preset {
    /// The parameters after applying this preset to `params`.
    pub fn applied_to(&self, params: &Params) -> Params {
        let mut result = if self.from_defaults {
            Params::default()
        } else {
            *params
        };
        for &(id, value) in self.values {
            result.set(id, value);
        }
        result
    }

    /// Looks a preset up by its key.
    pub fn from_key(key: &str) -> Option<&'static Self> {
        PRESETS.iter().find(|preset| preset.key == key)
    }

    /// Whether `params` already are what this preset sets (its button then shows as selected).
    pub fn is_active(&self, params: &Params) -> bool {
        self.applied_to(params) == *params
    }
}
