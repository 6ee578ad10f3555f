//! Bench mode (`#bench` in the URL, `--bench` natively): the app drags the front suspension
//! stiffness k2 through a fixed sequence, one value per frame, with a four-value α sweep shown
//! (the heaviest case: every frame invalidates all four sweep runs), and then logs one JSON
//! line with the median and 95th percentile of the frame and recompute times, and of the
//! latency: from the frame that set a slider value to the first frame that shows a result for
//! it (one latency per sweep curve that shows a new result; values superseded before their
//! result came are never shown and count nowhere), in ms and in frames (which carries over to
//! a display of another refresh rate). Then it opens a 128 × 128 map on the random road
//! ([`MAP_LINK`]) and adds to the line the time the map took to fill and the computing time
//! in it (`map_random_128_fill_ms`, `map_random_128_compute_ms`): what waiting between the
//! worker's chunks adds.

use crate::Params;
use std::collections::VecDeque;

/// Frames measured after the warm-up.
pub const FRAMES: usize = 120;

/// Frames left out at the start (font atlas, first layout, FFT plans).
const WARMUP: usize = 10;

/// Frames per back-and-forth cycle of the driven slider.
const CYCLE_FRAMES: f64 = 40.0;

/// The map the bench fills after the drag: the seat's ISO 2631 a_wz RMS on the random road
/// over 128 × 128 values of α and h2.
pub const MAP_LINK: &str = "view=map&map=alpha:0.1:1:128,h2:500:20000:128,awz-rms";

/// The marker the browser test looks for in the console.
pub const MARKER: &str = "fracride_bench";

/// The running benchmark.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Bench {
    frame: usize,
    /// eframe's CPU time of each frame (logic, tessellation, painting), ms.
    frame_ms: Vec<f64>,
    /// Time spent in the app's own `ui` (recompute and layout), ms.
    ui_ms: Vec<f64>,
    /// Wall time between frame starts, ms.
    interval_ms: Vec<f64>,
    /// Wall time of each full recompute, ms (where it ran: in the worker, in the app).
    recompute_ms: Vec<f64>,
    /// From setting a value to the first frame that shows its result, ms.
    latency_ms: Vec<f64>,
    /// The same in frames: 1 when the frame after the one that set it shows it.
    latency_frames: Vec<f64>,
    /// The recently driven values of k2, when each was set (ms) and in which frame.
    driven: VecDeque<(f64, f64, usize)>,
    /// The k2 of each run shown in the last frame.
    shown_k2: Vec<f64>,
    last_start_ms: Option<f64>,
    /// The drag's line once its frames are in; the map's figures are added to it.
    dragged: Option<String>,
    /// Whether the map of [`MAP_LINK`] has been asked for.
    map_opened: bool,
    finished: bool,
}

impl Bench {
    /// Whether the slider is being dragged (the first part of the bench).
    pub fn dragging(&self) -> bool {
        self.dragged.is_none()
    }

    /// Whether the map is to be opened now: once, in the frame after the drag's last.
    pub fn open_map(&mut self) -> bool {
        let open = !self.dragging() && !self.map_opened;
        self.map_opened |= open;
        open
    }

    /// Notes that the map has filled in `fill_ms` with `compute_ms` of computing: logs the
    /// line with the drag's figures and these, and ends the bench.
    pub fn map_filled(&mut self, ctx: &egui::Context, fill_ms: f64, compute_ms: f64) {
        let Some(line) = self.dragged.as_deref().filter(|_| !self.finished) else {
            return;
        };
        let line = with_map_figures(line, fill_ms, compute_ms);
        self.finished = true;
        emit(&line);
        // Natively the bench is a command (`fracride --bench`): it ends once it has
        // reported. In the browser the page stays, for a look at the final state.
        #[cfg(not(target_arch = "wasm32"))]
        ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        #[cfg(target_arch = "wasm32")]
        let _ = ctx;
    }

    /// Moves the driven slider to this frame's value (set at `now_ms`): k2 swings between 0.6
    /// and 1.6 times the paper's 22741 N/m.
    pub fn drive(&mut self, params: &mut Params, now_ms: f64) {
        let phase = self.frame as f64 / CYCLE_FRAMES * std::f64::consts::TAU;
        params.k2_n_per_m = 22741.0 * 1.6_f64.powf(phase.sin());
        if self
            .driven
            .back()
            .is_none_or(|&(k2, _, _)| k2 != params.k2_n_per_m)
        {
            self.driven
                .push_back((params.k2_n_per_m, now_ms, self.frame));
            // A cycle's worth: older values are long superseded.
            if self.driven.len() > 2 * CYCLE_FRAMES as usize {
                self.driven.pop_front();
            }
        }
    }

    /// Records one frame; returns the JSON line once the last frame is in.
    ///
    /// `frame_cpu_ms` is eframe's measurement of the previous frame (absent in headless tests),
    /// `start_ms`/`ui_ms` when this frame's `ui` began and how long it took, `recomputes_ms`
    /// the recomputes that finished in it, `shown` the parameters of the runs it drew.
    pub fn record(
        &mut self,
        frame_cpu_ms: Option<f64>,
        start_ms: f64,
        ui_ms: f64,
        recomputes_ms: &[f64],
        shown: &[Params],
    ) -> Option<String> {
        if !self.dragging() {
            return None;
        }
        self.shown_k2.resize(shown.len(), f64::NAN);
        for (last, params) in self.shown_k2.iter_mut().zip(shown) {
            let k2 = params.k2_n_per_m;
            if k2 == *last {
                continue;
            }
            *last = k2;
            // The newest time it was set: the swing revisits its values every cycle.
            let set = self
                .driven
                .iter()
                .rev()
                .find(|&&(driven, _, _)| driven == k2)
                .map(|&(_, set_ms, set_frame)| (set_ms, set_frame));
            if let (true, Some((set_ms, set_frame))) = (self.frame >= WARMUP, set) {
                self.latency_ms.push(start_ms + ui_ms - set_ms);
                self.latency_frames.push((self.frame - set_frame) as f64);
            }
        }
        if self.frame >= WARMUP {
            self.frame_ms.extend(frame_cpu_ms);
            self.ui_ms.push(ui_ms);
            if let Some(last) = self.last_start_ms {
                self.interval_ms.push(start_ms - last);
            }
            self.recompute_ms.extend_from_slice(recomputes_ms);
        }
        self.last_start_ms = Some(start_ms);
        self.frame += 1;
        if self.frame < WARMUP + FRAMES {
            return None;
        }
        let stats = |values: &[f64]| {
            serde_json::json!({
                "median": percentile(values, 0.5),
                "p95": percentile(values, 0.95),
                "count": values.len(),
            })
        };
        let line = serde_json::json!({
            MARKER: {
                "frames": FRAMES,
                "driven": "k2 (0.6…1.6 × 22741 N/m), α sweep of 4 values shown, time view",
                "frame_ms": stats(&self.frame_ms),
                "ui_ms": stats(&self.ui_ms),
                "frame_interval_ms": stats(&self.interval_ms),
                "recompute_ms": stats(&self.recompute_ms),
                "latency_ms": stats(&self.latency_ms),
                "latency_frames": stats(&self.latency_frames),
            }
        });
        let line = line.to_string();
        self.dragged = Some(line.clone());
        Some(line)
    }
}

impl Bench {
    /// Records the frame (see [`Bench::record`], `frame` its start and its `ui` time, ms) and
    /// asks for the next frame while the bench runs.
    pub fn end_frame(
        &mut self,
        ctx: &egui::Context,
        frame_cpu_ms: Option<f64>,
        frame: (f64, f64),
        recomputes_ms: &[f64],
        shown: &[Params],
    ) {
        self.record(frame_cpu_ms, frame.0, frame.1, recomputes_ms, shown);
        if !self.finished {
            ctx.request_repaint();
        }
    }
}

/// The drag's `line` with the map's fill and computing times added under its marker.
fn with_map_figures(line: &str, fill_ms: f64, compute_ms: f64) -> String {
    let mut json: serde_json::Value = serde_json::from_str(line).unwrap_or_default();
    if let Some(figures) = json.get_mut(MARKER).and_then(|value| value.as_object_mut()) {
        figures.insert("map".to_owned(), MAP_LINK.into());
        figures.insert("map_random_128_fill_ms".to_owned(), fill_ms.into());
        figures.insert("map_random_128_compute_ms".to_owned(), compute_ms.into());
    }
    json.to_string()
}

/// The `q` quantile of `values` by the nearest-rank method (`null` in the JSON when empty).
fn percentile(values: &[f64], q: f64) -> Option<f64> {
    if values.is_empty() {
        return None;
    }
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let rank = ((q * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len());
    Some(sorted[rank - 1])
}

/// Writes the line where a reader of this build looks: the browser console or stdout.
pub fn emit(line: &str) {
    #[cfg(target_arch = "wasm32")]
    web_sys::console::log_1(&line.into());
    #[cfg(not(target_arch = "wasm32"))]
    println!("{line}");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_rank_percentiles() {
        let values: Vec<f64> = (1..=20).map(f64::from).collect();
        assert_eq!(percentile(&values, 0.5), Some(10.0));
        assert_eq!(percentile(&values, 0.95), Some(19.0));
        assert_eq!(percentile(&[], 0.5), None);
    }

    #[test]
    fn a_result_shown_one_frame_late_has_a_latency_of_one_frame() {
        let mut bench = Bench::default();
        let mut params = Params::default();
        let mut line = None;
        let mut previous = None;
        for frame in 0..WARMUP + FRAMES {
            let start_ms = 20.0 * frame as f64;
            bench.drive(&mut params, start_ms);
            // Each frame shows the result of the value set in the frame before.
            let shown: Vec<Params> = previous.into_iter().collect();
            line = bench
                .record(Some(5.0), start_ms, 5.0, &[3.0], &shown)
                .or(line);
            previous = Some(params);
        }
        let json: serde_json::Value =
            serde_json::from_str(&line.expect("the last frame reports")).expect("the line is JSON");
        let bench = &json[MARKER];
        assert_eq!(bench["latency_frames"]["median"], 1.0);
        assert_eq!(bench["latency_frames"]["p95"], 1.0);
        // Set at a frame's start, shown at the end (5 ms) of the next one, 20 ms later.
        assert_eq!(bench["latency_ms"]["median"], 25.0);
    }

    #[test]
    fn the_map_figures_join_the_drags_line() {
        let line = with_map_figures(r#"{"fracride_bench":{"frames":120}}"#, 3100.0, 2400.0);
        let json: serde_json::Value = serde_json::from_str(&line).expect("JSON");
        let bench = &json[MARKER];
        assert_eq!(bench["frames"], 120);
        assert_eq!(bench["map_random_128_fill_ms"], 3100.0);
        assert_eq!(bench["map_random_128_compute_ms"], 2400.0);
    }
}
