//! The one contract of the central views, and what every view is handed.

use super::run::Run;
use crate::app::car::playback::Playback;
use crate::app::compute::grid_store::GridStore;
use egui::Ui;

/// What a view draws from: the runs, the shared time cursor, and the store of results that
/// the compute worker fills point by point (a view asks for a job there and draws what has
/// arrived; it never computes in the frame).
pub struct ViewContext<'a, 'r> {
    /// The runs in drawing order (the pinned run last, on top); never empty for a view that
    /// draws them.
    pub runs: &'a [Run<'r>],
    /// The time cursor every time plot and the car share.
    pub cursor: &'a mut Playback,
    /// The worker's point-by-point results (root loci, load sweeps, maps).
    pub grids: &'a mut GridStore,
}

/// A central view: a struct holding its own settings (and whatever it caches), drawn from the
/// runs it is handed. The views against time show the shared time cursor and move it on a
/// click or a drag; the others leave it alone.
pub trait CentralView {
    /// Draws the view in `ui` from `context`.
    fn ui(&mut self, ui: &mut Ui, context: &mut ViewContext<'_, '_>);
}
