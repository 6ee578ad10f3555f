//! The pinned run: one run drawn behind the others for comparison, either a run the user
//! pinned (grey, "pinned") or the viscous equivalent of the current car (its own colour),
//! which follows the controls. [`Pinned::set`] is the one place that changes it.

use crate::analysis::recompute::Analysis;
use crate::app::compute::engine::Engine;
use crate::app::plot::helpers::{EQUIVALENT_COLOR, PINNED_COLOR};
use crate::Params;
use std::sync::Arc;

/// What is pinned.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Pin {
    /// Nothing: only the current run or the sweep is drawn.
    #[default]
    None,
    /// A run pinned by the user, an experiment or a link: its parameters stay while the
    /// controls move.
    Run(Params),
    /// The viscous equivalent of the current car (computed from the controls and the
    /// matching every frame, see `panels::equivalent`).
    Equivalent(Params),
}

impl Pin {
    /// The pinned car's parameters, if something is pinned.
    pub fn params(&self) -> Option<&Params> {
        match self {
            Self::None => None,
            Self::Run(params) | Self::Equivalent(params) => Some(params),
        }
    }
}

/// The pinned run as the views draw it: its result, legend name and colour.
#[derive(Clone, Copy, Debug)]
pub struct PinnedRun<'a> {
    /// Its result.
    pub analysis: &'a Analysis,
    /// Its name in legends, exports and file names.
    pub name: &'static str,
    /// Its colour.
    pub color: egui::Color32,
}

/// What is pinned, and its result once computed.
#[derive(Clone, Debug, Default)]
pub struct Pinned {
    pin: Pin,
    result: Option<Arc<Analysis>>,
}

impl Pinned {
    /// What is pinned.
    pub fn pin(&self) -> &Pin {
        &self.pin
    }

    /// Pins `pin` (or unpins, with [`Pin::None`]); its run is drawn once computed (see
    /// [`Pinned::update`]). A result already held for the same parameters is kept.
    pub fn set(&mut self, pin: Pin) {
        if pin.params() != self.result.as_ref().map(|result| &result.params) {
            self.result = None;
        }
        self.pin = pin;
    }

    /// Whether the viscous equivalent is pinned.
    pub fn is_equivalent(&self) -> bool {
        matches!(self.pin, Pin::Equivalent(_))
    }

    /// Takes the pinned run's result from the cache once it is there. A pinned run that
    /// cannot be computed is unpinned; the message says why.
    pub fn update(&mut self, engine: &mut Engine) -> Result<(), String> {
        let Some(params) = self.pin.params().copied() else {
            return Ok(());
        };
        if self.result.is_some() {
            return Ok(());
        }
        match engine.cached(&params) {
            Some(Ok(analysis)) => self.result = Some(analysis),
            Some(Err(error)) => {
                self.set(Pin::None);
                return Err(format!("No pinned run: it cannot be computed ({error})"));
            }
            None => {}
        }
        Ok(())
    }

    /// The pinned run to draw, once its result is there.
    pub fn drawn(&self) -> Option<PinnedRun<'_>> {
        let analysis = self.result.as_deref()?;
        let (name, color) = match self.pin {
            Pin::Equivalent(_) => ("viscous equivalent", EQUIVALENT_COLOR),
            _ => ("pinned", PINNED_COLOR),
        };
        Some(PinnedRun {
            analysis,
            name,
            color,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_new_pin_drops_the_result_of_other_parameters_only() {
        let params = Params::default();
        let analysis = crate::analysis::recompute::Analyzer::new()
            .analyze(&params)
            .expect("the paper's car");
        let mut pinned = Pinned {
            pin: Pin::Run(params),
            result: Some(Arc::new(analysis)),
        };
        // The same car, now as the equivalent: the result stays, named and coloured anew.
        pinned.set(Pin::Equivalent(params));
        let drawn = pinned.drawn().expect("kept");
        assert_eq!(
            (drawn.name, drawn.color),
            ("viscous equivalent", EQUIVALENT_COLOR)
        );
        let mut other = params;
        other.alpha = 0.7;
        pinned.set(Pin::Run(other));
        assert!(pinned.drawn().is_none());
        assert_eq!(pinned.pin().params(), Some(&other));
        pinned.set(Pin::None);
        assert!(pinned.pin().params().is_none());
    }
}
