//! The central views, one file each. Every view is a small struct that keeps its own settings,
//! declares what describes it ([`ViewInfo`]), draws from one context and exports what it
//! shows, through one contract, [`CentralView`]; none computes in the frame. This file
//! registers the views: one line each in [`register_views!`]'s list below gives the
//! [`View`] enum (the tabs, in order), the [`Views`] struct that keeps every view with its
//! settings while the tabs are switched, and the dispatch to each view.
//!
//! What the views share lives beside them: the runs they draw (`run`), the contract
//! (`central_view`), the column layout and number fields (`layout`), the names of the
//! channels (`channels`) and the plot against time with the shared cursor (`time_plot`).

mod central_view;
mod channels;
mod contour;
mod design_files;
mod heat_map;
mod layout;
mod map_axis;
mod map_link;
mod map_overlays;
mod run;
mod time_plot;

pub use central_view::{CentralView, ViewContext, ViewInfo};
pub use frf::settle_time_s;
pub use map::MapView;
pub use run::{drawing_order, Run, SweepPoint};

/// Declares the views, in tab order: each line `Variant => field: module::ViewType` declares
/// the module, a variant of [`View`], a field of [`Views`] and their dispatch.
macro_rules! register_views {
    ($($(#[$doc:meta])* $variant:ident => $field:ident: $module:ident::$view:ident,)*) => {
        $(mod $module;)*

        /// The views of the central area, in tab order.
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum View {
            $($(#[$doc])* $variant,)*
        }

        impl View {
            /// All views, in tab order.
            pub const ALL: [Self; [$(stringify!($variant)),*].len()] = [$(Self::$variant),*];

            /// What describes the view.
            pub fn info(self) -> &'static ViewInfo {
                match self {
                    $(Self::$variant => &<$module::$view as CentralView>::INFO,)*
                }
            }
        }

        /// Every central view with its settings (kept while switching tabs).
        #[derive(Clone, Debug, Default, PartialEq)]
        pub struct Views {
            $($(#[$doc])* pub $field: $module::$view,)*
        }

        impl Views {
            /// Draws `view` from `context`.
            pub fn ui(&mut self, view: View, ui: &mut egui::Ui, context: &mut ViewContext<'_, '_>) {
                match view {
                    $(View::$variant => self.$field.ui(ui, context),)*
                }
            }

            /// What `view` shows, as CSV.
            pub fn csv(&self, view: View, context: &mut ViewContext<'_, '_>) -> String {
                match view {
                    $(View::$variant => self.$field.csv(context),)*
                }
            }
        }
    };
}

register_views! {
    /// Time responses, transient and long-term windows.
    Time => time: time::TimeView,
    /// Displacement against velocity.
    Phase => phase: phase::PhaseView,
    /// FFT amplitude spectra of the steady part.
    Spectra => spectra: spectra::SpectraView,
    /// Frequency response functions with peaks and natural frequencies.
    Frf => frf: frf::FrfView,
    /// The paper's running a_v.
    Comfort => comfort: comfort::ComfortView,
    /// ISO 2631-1 weighted comfort.
    Iso => iso: iso::IsoView,
    /// Suspension travel and tire load.
    Loads => loads: loads::LoadsView,
    /// Complex roots, root locus, mode shapes.
    Modes => modes: modes::ModesView,
    /// The ride against payload: the load robustness of the damper law.
    Payload => payload: payload::PayloadView,
    /// The fractional Kelvin element's force–displacement loop.
    Hysteresis => hysteresis: hysteresis::HysteresisView,
    /// The 3-DOF validation benchmark (Figure 8).
    Validation => validation: validation::ValidationView,
    /// One metric over two parameters.
    Map => map: map::MapView,
    /// The trade-off between objectives over a grid of designs.
    Pareto => pareto: pareto::ParetoView,
    /// Element models fitted to measured data, and the fit put into the car.
    Fit => fit: fit::FitView,
}

impl Default for View {
    fn default() -> Self {
        Self::ALL[0]
    }
}

impl View {
    /// The view's stable name in a link (`view=frf`); never changes with the tab's text.
    pub fn key(self) -> &'static str {
        self.info().key
    }

    /// The view of a stable name (see [`View::key`]).
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|view| view.key() == key)
    }

    /// Whether the view draws the half car's runs (see [`ViewInfo::draws_runs`]).
    pub fn draws_runs(self) -> bool {
        self.info().draws_runs
    }

    /// Whether the view has a tab of its own (see [`ViewInfo::tab`]).
    pub fn has_tab(self) -> bool {
        self.tab() == self
    }

    /// The tab that shows the view: its own, or the one it is a mode of.
    pub fn tab(self) -> Self {
        self.info().tab.and_then(Self::from_key).unwrap_or(self)
    }

    /// The modes of the view's tab, when it has more than one: the tab's own view first.
    pub fn modes(self) -> Option<Vec<Self>> {
        let tab = self.tab();
        let modes: Vec<Self> = Self::ALL
            .into_iter()
            .filter(|view| view.tab() == tab)
            .collect();
        (modes.len() > 1).then_some(modes)
    }

    /// The text of a mode in its tab's row of modes.
    pub fn mode_label(self) -> &'static str {
        self.info().mode_label
    }

    /// The tab's text.
    pub fn label(self) -> &'static str {
        self.info().label
    }

    /// The tab's tooltip: what the view shows.
    pub fn description(self) -> &'static str {
        self.info().description
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_view_has_its_own_key_and_a_tab_that_exists() {
        for view in View::ALL {
            assert_eq!(View::from_key(view.key()), Some(view));
            if let Some(tab) = view.info().tab {
                let tab = View::from_key(tab).unwrap_or_else(|| panic!("{tab}: no such view"));
                assert!(
                    tab.has_tab(),
                    "{}: its tab {} is a mode itself",
                    view.key(),
                    tab.key()
                );
            }
        }
        assert_eq!(View::Payload.tab(), View::Modes);
        assert_eq!(View::Modes.modes(), Some(vec![View::Modes, View::Payload]));
        assert_eq!(View::Time.modes(), None);
    }
}
