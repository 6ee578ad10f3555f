//! The central views, one file each. Every view is a small struct that keeps its own settings
//! and draws the runs it is handed through one contract, [`CentralView`]; none computes a
//! response itself. This file holds the list of views (the tabs) and the struct that keeps
//! every view with its settings while the tabs are switched.
//!
//! What the views share lives beside them: the runs they draw (`run`), the contract
//! (`central_view`), the column layout and number fields (`layout`), the names of the
//! channels (`channels`) and the plot against time with the shared cursor (`time_plot`).

mod central_view;
mod channels;
mod comfort;
mod contour;
mod fit;
mod frf;
mod heat_map;
mod hysteresis;
mod iso;
mod layout;
mod loads;
mod map;
mod map_link;
mod modes;
mod pareto;
mod payload;
mod phase;
mod run;
mod spectra;
mod time;
mod time_plot;
mod validation;

pub use central_view::{CentralView, ViewContext};
pub use comfort::{ComfortView, SweepPoint};
pub use fit::FitView;
pub use frf::{settle_time_s, FrfView};
pub use hysteresis::{HysteresisSettings, HysteresisView};
pub use iso::IsoView;
pub use loads::LoadsView;
pub use map::MapView;
pub use modes::ModesView;
pub use pareto::ParetoView;
pub use payload::PayloadView;
pub use phase::PhaseView;
pub use run::{drawing_order, Run};
pub use spectra::SpectraView;
pub use time::TimeView;
pub use validation::ValidationView;

/// The views of the central area.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum View {
    /// Time responses, transient and long-term windows.
    #[default]
    Time,
    /// Displacement against velocity.
    Phase,
    /// FFT amplitude spectra of the steady part.
    Spectra,
    /// Frequency response functions with peaks and natural frequencies.
    Frf,
    /// Running a_v.
    Comfort,
    /// ISO 2631-1 weighted comfort.
    Iso,
    /// Suspension travel and tire load.
    Loads,
    /// Complex roots, root locus, mode shapes.
    Modes,
    /// The ride against payload: the load robustness of the damper law.
    Payload,
    /// One metric over two parameters.
    Map,
    /// The trade-off between objectives over a grid of designs.
    Pareto,
    /// The fractional Kelvin element's force–displacement loop.
    Hysteresis,
    /// The 3-DOF validation benchmark (Figure 8).
    Validation,
    /// Element models fitted to measured data, and the fit put into the car.
    Fit,
}

impl View {
    /// All views, in tab order.
    pub const ALL: [Self; 14] = [
        Self::Time,
        Self::Phase,
        Self::Spectra,
        Self::Frf,
        Self::Comfort,
        Self::Iso,
        Self::Loads,
        Self::Modes,
        Self::Payload,
        Self::Hysteresis,
        Self::Validation,
        Self::Map,
        Self::Pareto,
        Self::Fit,
    ];

    /// The view's stable name in a link (`view=frf`); never changes with the tab's text.
    pub fn key(self) -> &'static str {
        match self {
            Self::Time => "time",
            Self::Phase => "phase",
            Self::Spectra => "spectra",
            Self::Frf => "frf",
            Self::Comfort => "comfort",
            Self::Iso => "iso",
            Self::Loads => "loads",
            Self::Modes => "modes",
            Self::Payload => "payload",
            Self::Map => "map",
            Self::Pareto => "pareto",
            Self::Hysteresis => "hysteresis",
            Self::Validation => "validation",
            Self::Fit => "fit",
        }
    }

    /// The view of a stable name (see [`View::key`]).
    pub fn from_key(key: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|view| view.key() == key)
    }

    /// Whether the view draws the half car's runs (the hysteresis, validation and fit views
    /// stand on their own; the map and the trade-off compute their own points).
    pub fn draws_runs(self) -> bool {
        !matches!(
            self,
            Self::Hysteresis | Self::Validation | Self::Map | Self::Pareto | Self::Fit
        )
    }

    /// Whether the view explores the design space (its points come from the grid store).
    pub fn explores(self) -> bool {
        matches!(self, Self::Map | Self::Pareto)
    }

    /// Whether the view has a tab of its own: the payload study is a mode of the Modes tab,
    /// the fit of measured data one of the Hysteresis (element) tab (see [`View::tab`]), so
    /// that the row of tabs fits 1280 px.
    pub fn has_tab(self) -> bool {
        self.tab() == self
    }

    /// The tab that shows the view: its own, Modes for the payload study, Hysteresis for the
    /// fit.
    pub fn tab(self) -> Self {
        match self {
            Self::Payload => Self::Modes,
            Self::Fit => Self::Hysteresis,
            view => view,
        }
    }

    /// The modes of the view's tab, when it has more than one: the tab's own view first.
    pub fn modes(self) -> Option<[Self; 2]> {
        match self.tab() {
            Self::Modes => Some([Self::Modes, Self::Payload]),
            Self::Hysteresis => Some([Self::Hysteresis, Self::Fit]),
            _ => None,
        }
    }

    /// The text of a mode in its tab's row of modes.
    pub fn mode_label(self) -> &'static str {
        match self {
            Self::Modes => "Roots and locus",
            Self::Payload => "Under load: ζ against payload",
            Self::Hysteresis => "The element's loop",
            Self::Fit => "Fit to measured data",
            view => view.label(),
        }
    }

    /// The tab's text: short, so that all tabs fit one row at 1280 px.
    pub fn label(self) -> &'static str {
        match self {
            Self::Time => "Time",
            Self::Phase => "Phase",
            Self::Spectra => "Spectra",
            Self::Frf => "FRF",
            Self::Comfort => "Paper a_v",
            Self::Iso => "ISO 2631",
            Self::Loads => "Loads",
            Self::Modes => "Modes",
            Self::Payload => "Payload",
            Self::Map => "Map",
            Self::Pareto => "Trade-off",
            Self::Hysteresis => "Hysteresis",
            Self::Validation => "Validation",
            Self::Fit => "Fit",
        }
    }

    /// The tab's tooltip: what the view shows.
    pub fn description(self) -> &'static str {
        match self {
            Self::Time => "Bounce, pitch and both axles against time, transient and long-term",
            Self::Phase => "Phase portraits: each coordinate's velocity against its displacement",
            Self::Spectra => "FFT amplitude spectra of bounce and pitch",
            Self::Frf => {
                "Frequency response functions with their peaks and the natural frequencies"
            }
            Self::Comfort => "The paper's ride comfort: running a_v without frequency weighting",
            Self::Iso => "ISO 2631-1 comfort: Wk/Wd/We-weighted accelerations, MTVV, VDV, verdict",
            Self::Loads => {
                "Suspension travel and dynamic tire load, in time and per unit road input"
            }
            Self::Modes => {
                "Complex natural frequencies, their root locus over any parameter, mode shapes"
            }
            Self::Payload => {
                "Does fractional damping keep the ride when the car is loaded? ζ, f_n, peaks against payload"
            }
            Self::Map => {
                "One metric over two parameters: where the car resonates, and how that moves"
            }
            Self::Pareto => {
                "The comfort / road-holding trade-off over a grid of designs, and its front"
            }
            Self::Hysteresis => "The fractional Kelvin element's force–displacement loop",
            Self::Validation => {
                "The 3-DOF benchmark (paper Figure 8) against its analytic solution"
            }
            Self::Fit => "Your own damper: models fitted to measured data, and the fit in the car",
        }
    }
}

/// Every central view with its settings (kept while switching tabs).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Views {
    /// Time view.
    pub time: TimeView,
    /// Phase view.
    pub phase: PhaseView,
    /// Spectra view.
    pub spectra: SpectraView,
    /// FRF view.
    pub frf: FrfView,
    /// The paper's comfort view.
    pub comfort: ComfortView,
    /// ISO 2631 view.
    pub iso: IsoView,
    /// Loads view.
    pub loads: LoadsView,
    /// Modal view.
    pub modes: ModesView,
    /// Payload view.
    pub payload: PayloadView,
    /// Map view.
    pub map: MapView,
    /// Trade-off view.
    pub pareto: ParetoView,
    /// Hysteresis view.
    pub hysteresis: HysteresisView,
    /// Validation view.
    pub validation: ValidationView,
    /// Fit panel.
    pub fit: FitView,
}

impl Views {
    /// Draws the map or the trade-off (a view that [`View::explores`]) around `params`; a
    /// click on a point gives the parameters it stands for.
    pub fn explore_ui(
        &mut self,
        view: View,
        ui: &mut egui::Ui,
        params: &crate::Params,
        current: Option<&crate::analysis::recompute::Analysis>,
        grids: &mut crate::app::compute::grid_store::GridStore,
    ) -> Option<crate::Params> {
        match view {
            View::Map => self.map.ui(ui, params, current, grids),
            View::Pareto => self.pareto.ui(ui, params, grids),
            _ => None,
        }
    }

    /// The view behind a tab, if it draws runs (see [`View::explores`] for the others).
    pub fn get_mut(&mut self, view: View) -> Option<&mut dyn CentralView> {
        Some(match view {
            View::Time => &mut self.time,
            View::Phase => &mut self.phase,
            View::Spectra => &mut self.spectra,
            View::Frf => &mut self.frf,
            View::Comfort => &mut self.comfort,
            View::Iso => &mut self.iso,
            View::Loads => &mut self.loads,
            View::Modes => &mut self.modes,
            View::Payload => &mut self.payload,
            View::Hysteresis => &mut self.hysteresis,
            View::Validation => &mut self.validation,
            View::Map | View::Pareto | View::Fit => return None,
        })
    }
}
