//! The shared time cursor: the animation's clock, which the car view, the time plots, the phase
//! portraits and the a_v curve all show, and any of them can set.
//!
//! Playing advances the cursor by the frame's wall time (times the playback rate) and asks for
//! the next frame: the animation repaints, it never recomputes (the results come from the
//! cache; see `engine`).

use crate::analysis::response::Response;
use crate::app::plot::helpers::is_vertical_swipe;
use egui_plot::{LineStyle, PlotResponse, PlotUi, VLine};

/// Colour of the time cursor on every plot.
pub const CURSOR_COLOR: egui::Color32 = egui::Color32::from_rgb(213, 94, 0);

/// Legend name of the cursor and its markers: constant, so that hiding it in a legend lasts
/// (the cursor's time is in the car view's readout and on its slider).
pub const CURSOR_NAME: &str = "time cursor";

/// Slowest and fastest playback rates (× real time).
pub const RATE_RANGE: (f64, f64) = (0.05, 2.0);

/// The animation and time-cursor state.
#[derive(Clone, Debug, PartialEq)]
pub struct Playback {
    /// The cursor's time, s.
    pub time_s: f64,
    /// Whether the clock runs.
    pub playing: bool,
    /// Simulated seconds per wall-clock second.
    pub rate: f64,
    /// Factor on every drawn displacement of the car view (the motions are centimetres).
    pub exaggeration: f64,
}

impl Default for Playback {
    fn default() -> Self {
        Self {
            time_s: 0.0,
            playing: false,
            // Slow motion: a 3.9 Hz road at full speed is a blur.
            rate: 0.25,
            exaggeration: 2.0,
        }
    }
}

impl Playback {
    /// Moves the clock on by `frame_s` of wall time, wrapping at `t_end_s`; returns whether it
    /// is playing (and so wants another frame).
    pub fn advance(&mut self, frame_s: f64, t_end_s: f64) -> bool {
        if !self.playing || t_end_s <= 0.0 {
            return false;
        }
        // A long pause (a hidden tab) would jump: at most a tenth of a second per frame.
        self.time_s += frame_s.clamp(0.0, 0.1) * self.rate;
        if self.time_s > t_end_s || !self.time_s.is_finite() {
            self.time_s = 0.0;
        }
        true
    }

    /// The cursor's time kept inside `[0, t_end_s]`.
    pub fn clamped_time_s(&self, t_end_s: f64) -> f64 {
        self.time_s.clamp(0.0, t_end_s.max(0.0))
    }

    /// The cursor as a vertical line on a time plot.
    pub fn line(&self) -> VLine {
        VLine::new(CURSOR_NAME, self.time_s)
            .color(CURSOR_COLOR)
            .style(LineStyle::Solid)
            .width(1.5)
    }

    /// Draws the cursor on a time plot.
    pub fn draw(&self, plot_ui: &mut PlotUi<'_>) {
        plot_ui.vline(self.line());
    }

    /// A click on a time plot, or a drag along it, sets the cursor to the pointer's time (the
    /// plot's own drag-to-pan is off for that; scrolling still zooms). A finger swiping up or
    /// down scrolls the view instead and leaves the cursor alone.
    pub fn follow<R>(&mut self, plot: &PlotResponse<R>, t_end_s: f64) {
        let response = &plot.response;
        if response.clicked() || (response.dragged() && !is_vertical_swipe(response)) {
            if let Some(position) = response.interact_pointer_pos() {
                let t = plot.transform.value_from_position(position).x;
                if t.is_finite() {
                    self.time_s = t.clamp(0.0, t_end_s.max(0.0));
                    self.playing = false;
                }
            }
        }
    }
}

/// The value of `series` (sampled at `response.t_s`) at time `t_s`, linearly interpolated;
/// `None` outside the record or where the samples are not finite.
pub fn sample_at(response: &Response, series: &[f64], t_s: f64) -> Option<f64> {
    let times = &response.t_s;
    let last = times.len().min(series.len()).checked_sub(1)?;
    if !(times[0]..=times[last]).contains(&t_s) {
        return None;
    }
    let upper = times[..=last].partition_point(|&t| t < t_s).min(last);
    let lower = upper.saturating_sub(1);
    let (t0, t1) = (times[lower], times[upper]);
    let (y0, y1) = (series[lower], series[upper]);
    let value = if t1 > t0 {
        y0 + (y1 - y0) * (t_s - t0) / (t1 - t0)
    } else {
        y1
    };
    value.is_finite().then_some(value)
}
