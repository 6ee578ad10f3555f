//! The notes on a result: what its numbers alone do not say (a tire that would leave the road,
//! a body that has not settled, shocks, undamped modes), each a sentence with its kind.

use crate::analysis::comfort::iso2631::IsoComfort;
use crate::analysis::frequency::modes::{mode_name, Mode};
use crate::analysis::response::lift_off::TireContact;
use crate::analysis::response::Response;
use crate::model::half_car::{Derivative, Dof};
use crate::model::iso2631_weighting::WeightedChannel;
use crate::model::params::{Params, RoadProfile};

/// What a [`Note`] is about, so that a caller can group the notes of several results.
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
pub enum NoteKind {
    /// The random road's realization leaves out the top of ISO 8608's band.
    RoadTruncated,
    /// A tire's dynamic load falls below −(static load): a real tire would leave the road
    /// (details in [`Analysis::tire_contact`]).
    TireLiftOff,
    /// The body still moves at the end of the bump's window.
    NotSettled,
    /// The seat's vibration holds shocks that its RMS underrates.
    Shocks,
    /// The random road's statistics are infinite: a mode in its band is undamped.
    Unbounded,
    /// The random road's realization cannot resolve a resonance narrower than the spacing of
    /// its harmonics.
    CoarseRealization,
    /// A mode is undamped: once excited it never decays.
    Undamped,
}

/// A note on a result: its kind and a sentence (lower case, no final full stop, so that it
/// can follow a prefix).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Note {
    /// What it is about.
    pub kind: NoteKind,
    /// The sentence.
    pub text: String,
}

impl std::fmt::Display for Note {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.text)
    }
}

/// The notes on a result that its numbers alone do not say.
pub(super) fn result_notes(
    params: &Params,
    response: &Response,
    contact: &TireContact,
    iso: &IsoComfort,
) -> Vec<Note> {
    let mut notes = Vec::new();
    for wheel in &contact.wheels {
        if let Some(t_s) = wheel.lift_off_t_s {
            notes.push(Note {
                kind: NoteKind::TireLiftOff,
                text: format!(
                    "the {} tire would leave the road at t = {:.2} s: its dynamic load falls to \
                     {:.0} N (at t = {:.2} s) against a static load of {:.0} N, which this \
                     linear model does not capture",
                    match wheel.wheel {
                        crate::model::half_car::Wheel::Front => "front",
                        crate::model::half_car::Wheel::Rear => "rear",
                    },
                    t_s,
                    wheel.lowest_n,
                    wheel.lowest_t_s,
                    wheel.static_n
                ),
            });
        }
    }
    if params.road_profile == RoadProfile::Bump {
        let bounce = response.series(Dof::Bounce, Derivative::Displacement);
        let peak = bounce.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let last_second = ((1.0 / params.dt_s).round() as usize).min(bounce.len());
        let tail = bounce[bounce.len() - last_second..]
            .iter()
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        if peak > 0.0 && tail > 0.05 * peak {
            notes.push(Note {
                kind: NoteKind::NotSettled,
                text: format!(
                "the body has not settled by t-end = {} s (its last second still moves {:.0} % \
                 of the peak bounce): lengthen the time window to see the whole transient",
                params.t_end_s,
                100.0 * tail / peak
            ),
            });
        }
    }
    let vertical = iso.channels[WeightedChannel::SeatVertical as usize];
    if vertical.shocks_matter(iso.interval_s.1 - iso.interval_s.0) {
        notes.push(Note {
            kind: NoteKind::Shocks,
            text: format!(
            "ISO 2631-1 §6.3.3: the seat's vertical vibration holds shocks (crest factor {:.1}, \
             MTVV/a_w {:.2}); judge it by MTVV and VDV as well as the RMS",
            vertical.crest_factor,
            vertical.mtvv / vertical.rms
        ),
        });
    }
    notes
}

/// The note on the undamped modes, if there are any: what ζ = 0 means for the response.
pub(super) fn undamped_note(modes: &[Mode]) -> Option<Note> {
    let undamped: Vec<String> = modes
        .iter()
        .filter(|mode| mode.is_undamped())
        .map(|mode| format!("{} ({:.3} Hz)", mode_name(mode.dominant), mode.f_n_hz))
        .collect();
    let (last, rest) = undamped.split_last()?;
    let (names, is, decays) = if rest.is_empty() {
        (format!("the {last} mode"), "is", "it never decays")
    } else {
        let names = format!("the {} and {last} modes", rest.join(", "));
        (names, "are", "they never decay")
    };
    Some(Note {
        kind: NoteKind::Undamped,
        text: format!(
            "{names} {is} undamped (ζ = 0): once excited {decays}, and a road that drives \
             one at its frequency makes the response grow without bound"
        ),
    })
}
