//! The plot against time that the time, comfort, ISO and loads views share: a time window on
//! the x axis, one scaled quantity on the y axis, and the shared time cursor, which the plot
//! shows and which a click or a drag on it moves.

use crate::analysis::response::Response;
use crate::app::car::playback::Playback;
use crate::app::plot::axis::{AxisKind, Scale};
use crate::app::plot::drawn::record_plot;
use crate::app::plot::helpers::{envelope, hover_label, plot};
use egui::Ui;
use egui_plot::PlotUi;

/// What a plot against time shows besides its curves.
pub struct TimePlot {
    /// The plot's name in the record of drawn plots (what the tests look plots up by).
    pub record_name: String,
    /// The shown time window, s.
    pub window: (f64, f64),
    /// The end of the longest run, s: how far a click may move the cursor.
    pub t_end: f64,
    /// The quantity's name in the hover label, e.g. `zc` or `a_v`.
    pub y_name: String,
    /// The y axis title, unit included.
    pub y_axis: String,
    /// The display scale of the y values.
    pub scale: Scale,
    /// Height, points.
    pub height: f32,
    /// Whether the y axis always reaches down to zero (for quantities that are never negative).
    pub from_zero: bool,
}

impl TimePlot {
    /// Shows the plot with the curves `draw` adds and the time cursor when it lies in the
    /// window (beyond it, it would stretch the plot's automatic bounds); then records the plot
    /// and lets a click or a drag on it move the cursor.
    pub fn show(
        self,
        ui: &mut Ui,
        id_salt: impl egui::AsIdSalt,
        cursor: &mut Playback,
        draw: impl FnOnce(&mut PlotUi<'_>),
    ) {
        let (t_min, t_max) = self.window;
        let mut shown = plot(id_salt)
            .allow_drag(false)
            .height(self.height)
            .include_x(t_min)
            .include_x(t_max)
            .x_axis_label("t (s)")
            .y_axis_label(self.y_axis)
            .label_formatter(hover_label(
                "t",
                Scale::si("s"),
                self.y_name,
                self.scale,
                false,
            ));
        if self.from_zero {
            shown = shown.include_y(0.0);
        }
        let shown = shown.show(ui, |plot_ui| {
            draw(plot_ui);
            if (t_min..=t_max).contains(&cursor.time_s) {
                cursor.draw(plot_ui);
            }
        });
        record_plot(
            ui,
            self.record_name,
            &shown,
            AxisKind::Decimal,
            AxisKind::Decimal,
        );
        cursor.follow(&shown, self.t_end);
    }
}

/// The points of `series` (sampled at the response's times) in `window`, from sample `first`
/// on, reduced for drawing and scaled for the y axis.
pub fn time_curve(
    response: &Response,
    series: &[f64],
    window: (f64, f64),
    first: usize,
    scale: Scale,
) -> Vec<[f64; 2]> {
    let mut points = envelope(&response.t_s, series, window.0, window.1, first);
    for point in &mut points {
        point[1] = scale.apply(point[1]);
    }
    points
}
