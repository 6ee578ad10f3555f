//! The one contract of the central views, what describes a view, and what every view is
//! handed.

use super::run::{Run, SweepPoint};
use crate::analysis::recompute::Analysis;
use crate::app::car::playback::Playback;
use crate::app::compute::grid_store::GridStore;
use crate::model::params::PARAMS;
use crate::Params;
use egui::Ui;

/// What describes a view: its names, its tab and what the panels around it show.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ViewInfo {
    /// The stable name in a link (`view=frf`); never changes with the tab's text.
    pub key: &'static str,
    /// The tab's text: short, so that all tabs fit one row at 1280 px.
    pub label: &'static str,
    /// The text of the view in its tab's row of modes, when its tab has several.
    pub mode_label: &'static str,
    /// The tab's tooltip: what the view shows.
    pub description: &'static str,
    /// The key of the tab the view is a mode of, `None` for a tab of its own (so that the
    /// row of tabs fits 1280 px, the payload study is a mode of the Modes tab).
    pub tab: Option<&'static str>,
    /// Whether the view draws the half car's runs (the current run, the sweep, the pinned
    /// run); the others stand on their own or compute their own points.
    pub draws_runs: bool,
    /// Whether the car strip (the car driving the road) shows above the view.
    pub car_strip: bool,
}

impl ViewInfo {
    /// A view of the runs with a tab of its own and the car strip above it; the fields
    /// that differ are set after it (`ViewInfo { car_strip: false, ..ViewInfo::runs(…) }`).
    pub const fn runs(key: &'static str, label: &'static str, description: &'static str) -> Self {
        Self {
            key,
            label,
            mode_label: label,
            description,
            tab: None,
            draws_runs: true,
            car_strip: true,
        }
    }

    /// A view that stands on its own (no runs, no car strip), with a tab of its own.
    pub const fn standalone(
        key: &'static str,
        label: &'static str,
        description: &'static str,
    ) -> Self {
        Self {
            draws_runs: false,
            car_strip: false,
            ..Self::runs(key, label, description)
        }
    }
}

/// What a view draws from, and what it asks of the app: the runs, the shared time cursor, the
/// current parameters and result, and the store of results that the compute worker fills
/// point by point (a view asks for a job there and draws what has arrived; it never computes
/// in the frame).
pub struct ViewContext<'a, 'r> {
    /// The runs in drawing order (the pinned run last, on top); never empty for a view that
    /// draws them.
    pub runs: &'a [Run<'r>],
    /// The time cursor every time plot and the car share.
    pub cursor: &'a mut Playback,
    /// The worker's point-by-point results (root loci, load sweeps, maps, the benchmark).
    pub grids: &'a mut GridStore,
    /// The car of the controls.
    pub params: &'a Params,
    /// Its result, once computed.
    pub current: Option<&'a Analysis>,
    /// The sweep's summary: the swept parameter's axis title and a point per computed sweep
    /// value; `None` without a sweep.
    pub sweep: Option<&'a (String, Vec<SweepPoint>)>,
    /// Parameters the view asks the app to set (a click on a map, a fitted element put into
    /// the car), with the message that says so; taken by the app after the view is drawn.
    pub chosen: Option<Chosen>,
}

/// Parameters a view asks the app to set, and what to tell the user.
#[derive(Clone, Debug, PartialEq)]
pub struct Chosen {
    /// The new parameters.
    pub params: Params,
    /// The message shown when they are set, if any.
    pub message: Option<String>,
}

impl ViewContext<'_, '_> {
    /// Asks for the car a point of a map or a trade-off stands for, each value it changes
    /// rounded to its slider's precision (so that a field shows no more digits than one set
    /// by hand, and the side panel does not widen). That point is computed on its own road,
    /// so a change of road profile is said.
    pub fn choose(&mut self, mut params: Params) {
        for spec in PARAMS {
            let value = params.get(spec.id);
            if value != self.params.get(spec.id) {
                params.set(spec.id, spec.round_to_slider(value));
            }
        }
        let message = (params.road_profile != self.params.road_profile).then(|| {
            format!(
                "Road profile set to {} (was {}): the values you clicked are computed on it",
                params.road_profile.label(),
                self.params.road_profile.label()
            )
        });
        self.chosen = Some(Chosen { params, message });
    }
}

/// A central view: a struct holding its own settings (and whatever it caches), drawn from
/// [`ViewContext`], declaring what describes it and exporting what it shows. The views
/// against time show the shared time cursor and move it on a click or a drag; the others
/// leave it alone.
pub trait CentralView {
    /// What describes the view.
    const INFO: ViewInfo;

    /// Draws the view in `ui` from `context`.
    fn ui(&mut self, ui: &mut Ui, context: &mut ViewContext<'_, '_>);

    /// What the view shows, as CSV (Export CSV); the columns of `analysis::io::csv`.
    fn csv(&self, context: &mut ViewContext<'_, '_>) -> String;
}
