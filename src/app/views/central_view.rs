//! The one contract of the central views.

use super::run::Run;
use crate::app::playback::Playback;
use egui::Ui;

/// A central view: a struct holding its own settings (and whatever it caches), drawn from the
/// runs it is handed. The views against time show the shared time cursor and move it on a
/// click or a drag; the others leave it alone.
pub trait CentralView {
    /// Draws the view in `ui`. `runs` are in drawing order (the pinned run last, on top) and
    /// never empty for a view that draws them; `cursor` is the time cursor every time plot
    /// and the car share.
    fn ui(&mut self, ui: &mut Ui, runs: &[Run<'_>], cursor: &mut Playback);
}
