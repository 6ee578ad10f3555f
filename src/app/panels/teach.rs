//! The teaching layer around the views: the toolbar (controls toggle, presets,
//! experiments, equations, link, export, theme), the car on the road with its shared time
//! cursor, the shareable URL state, and the load-to-moving-car measurement.
//!
//! [`Teaching`] holds this state and draws it from what the app passes in; what the user asks
//! of the app (a preset, an export, an experiment) comes back as a request for it to carry out.

use crate::analysis::recompute::{Analysis, Clock as _};
use crate::app::car::playback::Playback;
use crate::app::car::view::car_ui;
use crate::app::compute::engine::AppClock;
use crate::app::console::log_line;
use crate::app::export;
use crate::app::link::LinkNote;
use crate::app::panels::drawer;
use crate::app::panels::equations::equations_ui;
use crate::app::panels::experiments::{Experiment, EXPERIMENTS};
use crate::app::presets::PRESETS;
use crate::app::url_state::{self, Flags, LinkState};
use crate::app::View;
use crate::Params;
use egui::{Context, RichText, Ui};
use std::sync::{Arc, Mutex};

/// While a slider is dragged the URL is rewritten at most this often, s (each rewrite is a
/// `history.replaceState`, which browsers rate-limit).
const URL_WRITE_INTERVAL_S: f64 = 0.5;

/// How long an export's message stays on screen, s.
const MESSAGE_SHOWN_S: f64 = 6.0;

/// A screenshot that eframe delivers after the frame is painted.
type ScreenshotSlot = Arc<Mutex<Option<Arc<egui::ColorImage>>>>;

/// What the user asked of the app in the toolbar or the experiments window.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Request {
    /// Apply the preset with this key.
    Preset(&'static str),
    /// Start the guided experiment with this key.
    Experiment(&'static str),
    /// Copy a link to the current state.
    CopyLink,
    /// Export the shown view's data as CSV.
    ExportCsv,
    /// Save a screenshot as PNG.
    SavePng,
}

/// The teaching state of the app.
#[derive(Debug)]
pub struct Teaching {
    /// The shared time cursor and the animation.
    pub playback: Playback,
    /// Whether the parameter panel is open; `None` until the user decides: open on a wide
    /// window, closed on a narrow one.
    controls_open: Option<bool>,
    experiments_open: bool,
    equations_open: bool,
    /// Whether the car view is shown above the run views.
    car_shown: bool,
    /// The note about a link's ignored entries.
    link_note: LinkNote,
    /// The fragment's flags of the opened page (`dev` survives URL rewrites).
    flags: Flags,
    /// The state's fragment in the first frame: until the state differs from it the URL is
    /// left as it was (a `#study=…` or `#bench` link stays).
    start_fragment: Option<String>,
    /// The fragment last written to the URL.
    written_fragment: Option<String>,
    /// When it was written, ms of [`AppClock`].
    written_at_ms: f64,
    /// What the last export did, and when (ms of [`AppClock`]).
    message: Option<(String, f64)>,
    /// The screenshot on its way, and the file name it gets.
    screenshot: Option<(ScreenshotSlot, String)>,
    /// Whether the first frame of a moving car has been reported.
    moving_reported: bool,
    /// The experiment shown in the panel, and its answer once revealed.
    experiment: Option<(&'static Experiment, Option<String>)>,
    /// Whether the panel scrolls to the experiment's question or answer in its next frame
    /// (below the list of experiments, they would otherwise appear out of sight).
    scroll_to_experiment: bool,
}

impl Teaching {
    /// The teaching state; `animate` starts the car moving (the app does, the tests do not:
    /// a running animation asks for frames forever).
    pub fn new(animate: bool) -> Self {
        Self {
            playback: Playback {
                playing: animate,
                ..Playback::default()
            },
            controls_open: None,
            experiments_open: false,
            equations_open: false,
            car_shown: true,
            link_note: LinkNote::default(),
            flags: Flags::default(),
            start_fragment: None,
            written_fragment: None,
            written_at_ms: f64::NEG_INFINITY,
            message: None,
            screenshot: None,
            moving_reported: false,
            experiment: None,
            scroll_to_experiment: false,
        }
    }

    /// Whether the parameter panel is shown this frame.
    pub fn controls_visible(&self, ctx: &Context) -> bool {
        self.controls_open.unwrap_or_else(|| !drawer::narrow(ctx))
    }

    /// Closes (or opens) the parameter panel, overriding the default for the window's width.
    pub fn set_controls_open(&mut self, open: bool) {
        self.controls_open = Some(open);
    }

    /// The toolbar above everything; `params` are the sliders' (for the active preset).
    pub fn toolbar_ui(
        &mut self,
        ui: &mut Ui,
        params: &Params,
        row_end: impl FnOnce(&mut Ui),
    ) -> Option<Request> {
        let controls_visible = self.controls_visible(ui.ctx());
        let mut request = None;
        ui.horizontal_wrapped(|ui| {
            let mut open = controls_visible;
            if ui
                .toggle_value(&mut open, "Parameters")
                .on_hover_text("Show or hide the parameter panel")
                .changed()
            {
                self.controls_open = Some(open);
            }
            ui.separator();
            ui.label("Presets:");
            for preset in PRESETS {
                if ui
                    .selectable_label(preset.is_active(params), preset.label)
                    .on_hover_text(preset.help)
                    .clicked()
                {
                    request = Some(Request::Preset(preset.key));
                }
            }
            ui.separator();
            ui.toggle_value(&mut self.experiments_open, "Experiments")
                .on_hover_text("Guided experiments: each sets a state and asks a question");
            ui.toggle_value(&mut self.equations_open, "Equations")
                .on_hover_text("The model's equations, with the current numbers");
            ui.toggle_value(&mut self.car_shown, "Car view")
                .on_hover_text("The animated car on the road above the time, phase, comfort, ISO and load views");
            ui.separator();
            if ui
                .button("Copy link")
                .on_hover_text("Copy a link to this state: the parameters that differ from the paper's, the view, the sweep and the pinned run")
                .clicked()
            {
                request = Some(Request::CopyLink);
            }
            if ui
                .button("Export CSV")
                .on_hover_text("The data of the shown view as a CSV file, named after the view and the parameters")
                .clicked()
            {
                request = Some(Request::ExportCsv);
            }
            if ui
                .button("Save PNG")
                .on_hover_text("A picture of the window as a PNG file")
                .clicked()
            {
                request = Some(Request::SavePng);
            }
            ui.separator();
            let mut dark = ui.visuals().dark_mode;
            if ui
                .checkbox(&mut dark, "Dark theme")
                .on_hover_text("Switch between the light and the dark theme")
                .changed()
            {
                ui.ctx().set_theme(if dark {
                    egui::Theme::Dark
                } else {
                    egui::Theme::Light
                });
            }
            ui.separator();
            row_end(ui);
        });
        request
    }

    /// Shows `message` (what an export or copy did) for [`MESSAGE_SHOWN_S`].
    pub fn show_message(&mut self, message: String) {
        self.message = Some((message, AppClock.now_ms()));
    }

    /// The message of the last export or copy, in the bottom-right corner (over the views, so
    /// that the layout does not jump).
    pub fn message_ui(&mut self, ctx: &Context) {
        let Some((message, since_ms)) = &self.message else {
            return;
        };
        let left_s = MESSAGE_SHOWN_S - (AppClock.now_ms() - since_ms) / 1e3;
        if left_s <= 0.0 {
            self.message = None;
            return;
        }
        egui::Area::new(egui::Id::unique("export message"))
            .anchor(egui::Align2::RIGHT_BOTTOM, [-12.0, -56.0])
            .interactable(false)
            .show(ctx, |ui| {
                egui::Frame::popup(ui.style()).show(ui, |ui| ui.label(message.as_str()));
            });
        ctx.request_repaint_after(std::time::Duration::from_secs_f64(left_s));
    }

    /// Moves the animation clock on over a window of `t_end_s`; keeps frames coming while it
    /// plays. Space toggles it when no widget has the keyboard focus (a focused button or field
    /// takes Space itself).
    pub fn advance_playback(&mut self, ctx: &Context, t_end_s: f64) {
        let focused = ctx.memory(|memory| memory.focused().is_some());
        if !focused && ctx.input(|input| input.key_pressed(egui::Key::Space)) {
            self.playback.playing = !self.playback.playing;
        }
        let frame_s = f64::from(ctx.input(|input| input.stable_dt));
        if self.playback.advance(frame_s, t_end_s) {
            ctx.request_repaint();
        }
    }

    /// Whether the car strip goes above `view`: when it is on and the view asks for it (see
    /// `ViewInfo::car_strip`; the modal view, for one, animates its own half car).
    pub fn car_strip_shown(&self, view: View) -> bool {
        self.car_shown && view.info().car_strip
    }

    /// The car on the road driven by `analysis` (named `run_name` when it is one of several).
    pub fn car_strip_ui(&mut self, ui: &mut Ui, analysis: &Analysis, run_name: Option<&str>) {
        let height = (ui.available_height() * 0.24).clamp(110.0, 190.0);
        let moving = car_ui(ui, &mut self.playback, analysis, run_name, height);
        if moving && !self.moving_reported {
            self.moving_reported = true;
            report_first_moving_frame();
        }
        ui.separator();
    }

    /// Opens the experiments window on `experiment`, its answer hidden.
    pub fn open_experiment(&mut self, experiment: &'static Experiment) {
        self.experiment = Some((experiment, None));
        self.experiments_open = true;
        self.scroll_to_experiment = true;
    }

    /// The experiments and equations windows; `current` is the run an answer is worked out
    /// from.
    pub fn windows_ui(
        &mut self,
        ctx: &Context,
        params: &Params,
        current: Option<&Analysis>,
    ) -> Option<Request> {
        let mut request = None;
        let mut reveal = false;
        let scroll = std::mem::take(&mut self.scroll_to_experiment);
        egui::Window::new("Guided experiments")
            .open(&mut self.experiments_open)
            // Over the right-hand long-term plots: the car and the transient plots stay in view.
            .default_pos([850.0, 300.0])
            .default_size([410.0, 320.0])
            .vscroll(true)
            .show(ctx, |ui| {
                for experiment in EXPERIMENTS {
                    if ui
                        .button(experiment.title)
                        .on_hover_text(experiment.setup_text)
                        .clicked()
                    {
                        request = Some(Request::Experiment(experiment.key));
                    }
                }
                if let Some((experiment, answer)) = &self.experiment {
                    ui.separator();
                    ui.label(RichText::new(experiment.title).strong());
                    ui.label(experiment.setup_text);
                    let question = ui.label(
                        RichText::new(format!("Question: {}", experiment.question)).strong(),
                    );
                    match answer {
                        Some(answer) => {
                            let shown = ui.label(format!("Answer: {answer}"));
                            if scroll {
                                shown.scroll_to_me(Some(egui::Align::Min));
                            }
                        }
                        None => {
                            let button = ui
                                .button("Reveal the answer")
                                .on_hover_text("Show the answer, worked out from this model");
                            if scroll {
                                question.scroll_to_me(Some(egui::Align::Min));
                            }
                            reveal = button.clicked();
                        }
                    }
                }
            });
        if reveal {
            if let Some((experiment, answer)) = &mut self.experiment {
                *answer = Some(experiment.answer(current));
                self.scroll_to_experiment = true;
            }
        }
        egui::Window::new("Equations")
            .open(&mut self.equations_open)
            .default_pos([440.0, 300.0])
            .default_size([560.0, 420.0])
            .vscroll(true)
            .show(ctx, |ui| equations_ui(ui, params));
        request
    }

    /// Keeps the URL fragment in step with `state` (in the browser), not more often than
    /// every [`URL_WRITE_INTERVAL_S`] while a pointer is down.
    pub fn sync_url(&mut self, ctx: &Context, state: &LinkState) {
        let fragment = url_state::link_fragment_with_flags(state, &self.flags);
        let start = self.start_fragment.get_or_insert_with(|| fragment.clone());
        if (*start == fragment && self.written_fragment.is_none())
            || self.written_fragment.as_deref() == Some(fragment.as_str())
        {
            return;
        }
        let now_ms = AppClock.now_ms();
        let dragging = ctx.input(|input| input.pointer.any_down());
        if dragging && now_ms - self.written_at_ms < URL_WRITE_INTERVAL_S * 1e3 {
            // Come back once the interval has passed, even if nothing else moves.
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(URL_WRITE_INTERVAL_S));
            return;
        }
        write_fragment(&fragment);
        self.written_fragment = Some(fragment);
        self.written_at_ms = now_ms;
    }

    /// The link that shares `state`: the page's address with its fragment, the page's
    /// flags kept (natively, the fragment alone, for `fracride --link`).
    pub fn share_link(&self, state: &LinkState) -> String {
        let fragment = url_state::link_fragment_with_flags(state, &self.flags);
        let base = page_address();
        if fragment.is_empty() {
            base
        } else {
            format!("{base}#{fragment}")
        }
    }

    /// Asks for a screenshot of the next painted frame, to be saved as `name`.
    pub fn request_screenshot(&mut self, ctx: &Context, name: String) {
        let slot: ScreenshotSlot = Arc::default();
        let delivered = Arc::clone(&slot);
        let repaint = ctx.clone();
        ctx.request_screenshot(move |image| {
            if let Ok(mut pending) = delivered.lock() {
                *pending = Some(image);
            }
            repaint.request_repaint();
        });
        self.screenshot = Some((slot, name));
    }

    /// Saves a screenshot that has arrived.
    pub fn finish_screenshot(&mut self) {
        let Some((slot, name)) = &self.screenshot else {
            return;
        };
        let image = slot.lock().ok().and_then(|mut pending| pending.take());
        if let Some(image) = image {
            let outcome =
                export::png_bytes(&image).and_then(|bytes| export::save(name, &bytes, "image/png"));
            self.show_message(outcome.unwrap_or_else(|error| error));
            self.screenshot = None;
        }
    }

    /// Takes an opened link's note lines (what of it was not used) and its flags.
    pub fn set_link(&mut self, note_lines: Vec<String>, flags: Flags) {
        self.link_note.set(note_lines);
        self.flags = flags;
    }

    /// The note about the opened link, on one line, if there is one.
    pub fn link_note(&self) -> Option<String> {
        self.link_note.text()
    }

    /// The note about the opened link, over the bottom of `views` (the views' area).
    pub fn link_note_ui(&mut self, ctx: &Context, views: egui::Rect) {
        self.link_note.ui(ctx, views);
    }
}

#[cfg(target_arch = "wasm32")]
fn page_address() -> String {
    web_sys::window()
        .map(|window| window.location())
        .and_then(|location| {
            Some(format!(
                "{}{}{}",
                location.origin().ok()?,
                location.pathname().ok()?,
                location.search().ok()?
            ))
        })
        .unwrap_or_default()
}

#[cfg(not(target_arch = "wasm32"))]
fn page_address() -> String {
    String::new()
}

/// Replaces the page's URL fragment without a new history entry.
#[cfg(target_arch = "wasm32")]
fn write_fragment(fragment: &str) {
    let Some(window) = web_sys::window() else {
        return;
    };
    let Ok(history) = window.history() else {
        return;
    };
    let url = if fragment.is_empty() {
        page_address()
    } else {
        format!("#{fragment}")
    };
    // A refused update (browsers rate-limit replaceState) leaves the previous URL: the next
    // change of state writes the fragment again, and "Copy link" never reads the URL.
    if history
        .replace_state_with_url(&wasm_bindgen::JsValue::NULL, "", Some(&url))
        .is_err()
    {
        log_line("fracride: the URL could not be updated");
    }
}

/// Natively there is no URL: the state is shared with "Copy link" (`fracride --link`).
#[cfg(not(target_arch = "wasm32"))]
fn write_fragment(_fragment: &str) {}

/// Logs the time from navigation start to the first frame of a moving car (the browser test
/// asserts it is under 2 s with a warm cache).
fn report_first_moving_frame() {
    let now_ms = AppClock.now_ms();
    log_line(&format!("fracride_first_moving_frame_ms={now_ms:.0}"));
}
