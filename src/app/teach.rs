//! The teaching layer around the views: the toolbar (controls toggle, presets,
//! experiments, equations, link, export, theme), the car on the road with its shared time
//! cursor, the shareable URL state, and the load-to-moving-car measurement.
//!
//! An `impl FracrideApp` of its own, so that `mod.rs` only calls in at a few places.

use super::car_view::car_ui;
use super::console::log_line;
use super::equations::equations_ui;
use super::experiments::{Experiment, EXPERIMENTS};
use super::export;
use super::link::LinkNote;
use super::playback::Playback;
use super::presets::{Preset, PRESETS};
use super::url_state::{self, Flags, LinkState};
use super::{sweep, FracrideApp, View};
use crate::analysis::recompute::Clock as _;
use egui::{RichText, Ui};
use std::sync::{Arc, Mutex};

/// Below this window width (points) the parameter panel starts collapsed: a tablet in portrait
/// (768 wide) keeps the plots readable and opens the panel from the toolbar.
pub const NARROW_WIDTH: f32 = 1000.0;

/// While a slider is dragged the URL is rewritten at most this often, s (each rewrite is a
/// `history.replaceState`, which browsers rate-limit).
const URL_WRITE_INTERVAL_S: f64 = 0.5;

/// How long an export's message stays on screen, s.
const MESSAGE_SHOWN_S: f64 = 6.0;

/// A screenshot that eframe delivers after the frame is painted.
type ScreenshotSlot = Arc<Mutex<Option<Arc<egui::ColorImage>>>>;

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
    pub(super) link_note: LinkNote,
    /// The fragment's flags of the opened page (`dev` survives URL rewrites).
    pub(super) flags: Flags,
    /// The state's fragment in the first frame: until the state differs from it the URL is
    /// left as it was (a `#study=…` or `#bench` link stays).
    start_fragment: Option<String>,
    /// The fragment last written to the URL.
    written_fragment: Option<String>,
    /// When it was written, ms of [`super::engine::AppClock`].
    written_at_ms: f64,
    /// What the last export did, and when (ms of [`super::engine::AppClock`]).
    message: Option<(String, f64)>,
    /// The screenshot on its way, and the file name it gets.
    screenshot: Option<(ScreenshotSlot, String)>,
    /// Whether the first frame of a moving car has been reported.
    moving_reported: bool,
    /// The experiment shown in the panel, and its answer once revealed.
    experiment: Option<(&'static Experiment, Option<String>)>,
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
        }
    }
}

impl FracrideApp {
    /// The shared time cursor, s.
    pub fn time_cursor_s(&self) -> f64 {
        self.teaching.playback.time_s
    }

    /// Sets the shared time cursor (and pauses the animation).
    pub fn set_time_cursor_s(&mut self, time_s: f64) {
        self.teaching.playback.time_s = time_s;
        self.teaching.playback.playing = false;
    }

    /// Whether the animation runs.
    pub fn playing(&self) -> bool {
        self.teaching.playback.playing
    }

    /// Applies a preset by its key; returns whether the key is known.
    pub fn apply_preset(&mut self, key: &str) -> bool {
        match Preset::from_key(key) {
            Some(preset) => {
                self.params = preset.applied_to(&self.params);
                self.refused = None;
                true
            }
            None => false,
        }
    }

    /// Opens a guided experiment by its key: sets its state and shows its question; returns
    /// whether the key is known.
    pub fn start_experiment(&mut self, key: &str) -> bool {
        let Some(experiment) = Experiment::from_key(key) else {
            return false;
        };
        let setup = experiment.setup();
        self.params = setup.params;
        self.view = setup.view;
        self.study = None;
        self.refused = None;
        self.ghost = setup
            .ghost
            .and_then(|params| self.results.engine.get_or_compute(&params).ok());
        match setup.sweep {
            Some((param, values)) => {
                self.sweep.enabled = true;
                self.sweep.param = param;
                self.sweep.count = values.len().min(sweep::MAX_VALUES);
                for (slot, value) in self.sweep.values.iter_mut().zip(values) {
                    *slot = value;
                }
                self.sweep.both_axles = false;
            }
            None => self.sweep.enabled = false,
        }
        self.teaching.experiment = Some((experiment, None));
        self.teaching.experiments_open = true;
        true
    }

    /// Whether the parameter panel is shown this frame.
    pub(super) fn controls_visible(&self, ctx: &egui::Context) -> bool {
        self.teaching
            .controls_open
            .unwrap_or_else(|| !self.narrow(ctx))
    }

    /// Whether the window is too narrow for the parameter panel beside the views (a tablet in
    /// portrait): the panel then opens as a drawer over them.
    pub(super) fn narrow(&self, ctx: &egui::Context) -> bool {
        ctx.content_rect().width() < NARROW_WIDTH
    }

    /// The parameter panel as a drawer over the views, for narrow windows. On a phone (below
    /// `PHONE_WIDTH`) it spans the whole width, and its sliders shrink so that the longest
    /// label and value still fit beside them: a 390-point screen cannot hold the side panel's
    /// 100-point sliders with their labels. It leaves the lower part of the screen to the views,
    /// so that a slider's effect shows while it is dragged.
    pub(super) fn controls_drawer(&mut self, ctx: &egui::Context) {
        /// Below this width (points) the drawer takes the full width.
        const PHONE_WIDTH: f32 = 600.0;
        /// Where the drawer starts, below the first toolbar row, points.
        const TOP: f32 = 60.0;
        let screen = ctx.content_rect();
        let phone = screen.width() < PHONE_WIDTH;
        let mut open = true;
        let window = egui::Window::new("Parameters")
            .open(&mut open)
            .collapsible(false)
            .resizable(false);
        let window = if phone {
            let height = (0.6 * screen.height())
                .max(240.0)
                .min(screen.height() - TOP);
            // The sizes are the window's outer ones (frame and title bar included).
            window.fixed_rect(egui::Rect::from_min_size(
                egui::pos2(screen.left(), screen.top() + TOP),
                egui::vec2(screen.width(), height),
            ))
        } else {
            window
                .anchor(egui::Align2::LEFT_TOP, [0.0, TOP])
                .default_width(390.0_f32.min(screen.width() - 20.0))
                .max_height(screen.height() - 90.0)
        };
        window.show(ctx, |ui| {
            if phone {
                ui.spacing_mut().slider_width = self.phone_slider_width(ui);
            }
            self.side_panel_ui(ui);
        });
        if !open {
            self.teaching.controls_open = Some(false);
        }
    }

    /// The slider width that leaves room, in `ui`'s width, for the widest slider label and the
    /// widest value beside it (egui lays a slider out as rail, value, label in one row, the
    /// label never wrapped), at least the interaction size.
    fn phone_slider_width(&self, ui: &Ui) -> f32 {
        let font = egui::TextStyle::Body.resolve(ui.style());
        let width = |text: String| {
            ui.painter()
                .layout_no_wrap(text, font.clone(), egui::Color32::WHITE)
                .size()
                .x
        };
        let widest = |texts: &mut dyn Iterator<Item = String>| texts.map(width).fold(0.0, f32::max);
        let specs = crate::model::params::PARAMS;
        let label = widest(&mut specs.iter().map(super::controls::slider_label));
        // The value as the number field shows it: the current one or the slider's end,
        // whichever is longer, with its unit (the sample rate shows Hz).
        let value = widest(&mut specs.iter().flat_map(|spec| {
            let rate = spec.id == crate::ParamId::Dt;
            let unit = if rate { "Hz" } else { spec.unit };
            [self.params.get(spec.id), spec.slider.1, spec.slider.0].map(|v| {
                let shown = if rate { 1.0 / v } else { v };
                format!("{} {unit}", super::plot_util::format_value(shown))
            })
        }));
        let spacing = ui.spacing();
        let value = value + 2.0 * spacing.button_padding.x;
        let gaps = 2.0 * spacing.item_spacing.x + spacing.scroll.bar_width + spacing.indent;
        (ui.available_width() - label - value - gaps).max(spacing.interact_size.x)
    }

    /// The toolbar above everything.
    pub(super) fn toolbar_ui(&mut self, ui: &mut Ui) {
        let controls_visible = self.controls_visible(ui.ctx());
        ui.horizontal_wrapped(|ui| {
            let mut open = controls_visible;
            if ui
                .toggle_value(&mut open, "Parameters")
                .on_hover_text("Show or hide the parameter panel")
                .changed()
            {
                self.teaching.controls_open = Some(open);
            }
            ui.separator();
            ui.label("Presets:");
            for preset in PRESETS {
                let active = preset.is_active(&self.params);
                if ui
                    .selectable_label(active, preset.label)
                    .on_hover_text(preset.help)
                    .clicked()
                {
                    self.apply_preset(preset.key);
                }
            }
            ui.separator();
            ui.toggle_value(&mut self.teaching.experiments_open, "Experiments")
                .on_hover_text("Guided experiments: each sets a state and asks a question");
            ui.toggle_value(&mut self.teaching.equations_open, "Equations")
                .on_hover_text("The model's equations, with the current numbers");
            ui.toggle_value(&mut self.teaching.car_shown, "Car view")
                .on_hover_text("The animated car on the road above the time, phase, comfort, ISO and load views");
            ui.separator();
            if ui
                .button("Copy link")
                .on_hover_text("Copy a link to this state: the parameters that differ from the paper's, the view, the sweep and the pinned run")
                .clicked()
            {
                let link = share_link(&self.link_state(), &self.teaching.flags);
                ui.ctx().copy_text(link.clone());
                self.show_message(format!("Copied {link}"));
            }
            if ui
                .button("Export CSV")
                .on_hover_text("The data of the shown view as a CSV file, named after the view and the parameters")
                .clicked()
            {
                self.export_csv();
            }
            if ui
                .button("Save PNG")
                .on_hover_text("A picture of the window as a PNG file")
                .clicked()
            {
                self.request_screenshot(ui.ctx());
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
        });
    }

    /// What the last export or copy did, for [`MESSAGE_SHOWN_S`] in the bottom-right corner
    /// (over the views, so that the layout does not jump).
    pub(super) fn message_ui(&mut self, ctx: &egui::Context) {
        let Some((message, since_ms)) = &self.teaching.message else {
            return;
        };
        let left_s = MESSAGE_SHOWN_S - (super::engine::AppClock.now_ms() - since_ms) / 1e3;
        if left_s <= 0.0 {
            self.teaching.message = None;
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

    fn show_message(&mut self, message: String) {
        self.teaching.message = Some((message, super::engine::AppClock.now_ms()));
    }

    /// Moves the animation clock on; keeps frames coming while it plays. Space toggles it
    /// when no widget has the keyboard focus (a focused button or field takes Space itself).
    pub(super) fn advance_playback(&mut self, ctx: &egui::Context) {
        let focused = ctx.memory(|memory| memory.focused().is_some());
        if !focused && ctx.input(|input| input.key_pressed(egui::Key::Space)) {
            self.teaching.playback.playing = !self.teaching.playback.playing;
        }
        let t_end = self
            .results
            .current()
            .map_or(self.params.t_end_s, |analysis| analysis.params.t_end_s);
        let frame_s = f64::from(ctx.input(|input| input.stable_dt));
        if self.teaching.playback.advance(frame_s, t_end) {
            ctx.request_repaint();
        }
    }

    /// The car on the road, above a view that draws the half car's runs.
    pub(super) fn car_strip_ui(&mut self, ui: &mut Ui) {
        // The modal view animates its own half car.
        if !self.teaching.car_shown || !self.view.draws_runs() || self.view == View::Modes {
            return;
        }
        // In sweep mode the views draw the sweep values, not the current run: the car drives
        // the first of them.
        let first_sweep = self
            .results
            .sweep_runs()
            .next()
            .filter(|_| self.sweep.enabled)
            .and_then(|(value, shown)| Some((shown?.clone(), self.sweep.label(value))));
        let (analysis, run_name) = match first_sweep {
            Some((analysis, name)) => (analysis, Some(name)),
            None => match self.results.current().cloned() {
                Some(analysis) => (analysis, None),
                None => return,
            },
        };
        let height = (ui.available_height() * 0.24).clamp(110.0, 190.0);
        let moving = car_ui(
            ui,
            &mut self.teaching.playback,
            &analysis,
            run_name.as_deref(),
            height,
        );
        if moving && !self.teaching.moving_reported {
            self.teaching.moving_reported = true;
            report_first_moving_frame();
        }
        ui.separator();
    }

    /// The experiments and equations windows.
    pub(super) fn teaching_windows(&mut self, ctx: &egui::Context) {
        let mut start = None;
        let mut reveal = false;
        let current = self.results.current().cloned();
        egui::Window::new("Guided experiments")
            .open(&mut self.teaching.experiments_open)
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
                        start = Some(experiment.key);
                    }
                }
                if let Some((experiment, answer)) = &self.teaching.experiment {
                    ui.separator();
                    ui.label(RichText::new(experiment.title).strong());
                    ui.label(experiment.setup_text);
                    ui.label(RichText::new(format!("Question: {}", experiment.question)).strong());
                    match answer {
                        Some(answer) => {
                            ui.label(format!("Answer: {answer}"));
                        }
                        None => {
                            reveal = ui
                                .button("Reveal the answer")
                                .on_hover_text("Show the answer, worked out from this model")
                                .clicked();
                        }
                    }
                }
            });
        if let Some(key) = start {
            self.start_experiment(key);
        }
        if reveal {
            if let Some((experiment, answer)) = &mut self.teaching.experiment {
                *answer = Some(experiment.answer(current.as_deref()));
            }
        }
        let params = self.params;
        egui::Window::new("Equations")
            .open(&mut self.teaching.equations_open)
            .default_pos([440.0, 300.0])
            .default_size([560.0, 420.0])
            .vscroll(true)
            .show(ctx, |ui| equations_ui(ui, &params));
    }

    /// Keeps the URL fragment in step with the state (in the browser), not more often than
    /// every [`URL_WRITE_INTERVAL_S`] while a pointer is down.
    pub(super) fn sync_url(&mut self, ctx: &egui::Context) {
        if self.bench.is_some() {
            return;
        }
        let state = self.link_state();
        let fragment = url_state::link_fragment_with_flags(&state, &self.teaching.flags);
        let start = self
            .teaching
            .start_fragment
            .get_or_insert_with(|| fragment.clone());
        if (*start == fragment && self.teaching.written_fragment.is_none())
            || self.teaching.written_fragment.as_deref() == Some(fragment.as_str())
        {
            return;
        }
        let now_ms = super::engine::AppClock.now_ms();
        let dragging = ctx.input(|input| input.pointer.any_down());
        if dragging && now_ms - self.teaching.written_at_ms < URL_WRITE_INTERVAL_S * 1e3 {
            // Come back once the interval has passed, even if nothing else moves.
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(URL_WRITE_INTERVAL_S));
            return;
        }
        write_fragment(&fragment);
        self.teaching.written_fragment = Some(fragment);
        self.teaching.written_at_ms = now_ms;
    }

    fn export_csv(&mut self) {
        let runs = self.results.runs(self.ghost.as_deref(), &self.sweep);
        let named: Vec<(&str, &crate::analysis::recompute::Analysis)> = runs
            .iter()
            .map(|run| (run.name.as_str(), run.analysis))
            .collect();
        let csv = export::view_csv(self.view, &named, &self.views.hysteresis.settings);
        let name = format!("{}.csv", export::file_stem(self.view, &self.params));
        let outcome = export::save(&name, csv.as_bytes(), "text/csv");
        self.show_message(outcome.unwrap_or_else(|error| error));
    }

    fn request_screenshot(&mut self, ctx: &egui::Context) {
        let slot: ScreenshotSlot = Arc::default();
        let delivered = Arc::clone(&slot);
        let repaint = ctx.clone();
        ctx.request_screenshot(move |image| {
            if let Ok(mut pending) = delivered.lock() {
                *pending = Some(image);
            }
            repaint.request_repaint();
        });
        let name = format!("{}.png", export::file_stem(self.view, &self.params));
        self.teaching.screenshot = Some((slot, name));
    }

    /// Saves a screenshot that has arrived.
    pub(super) fn finish_screenshot(&mut self) {
        let Some((slot, name)) = &self.teaching.screenshot else {
            return;
        };
        let image = slot.lock().ok().and_then(|mut pending| pending.take());
        if let Some(image) = image {
            let outcome =
                export::png_bytes(&image).and_then(|bytes| export::save(name, &bytes, "image/png"));
            self.show_message(outcome.unwrap_or_else(|error| error));
            self.teaching.screenshot = None;
        }
    }

    /// The shown view (what Export CSV and Save PNG are named after).
    pub fn view(&self) -> View {
        self.view
    }
}

/// The link to share: the page's address with the state's fragment (natively, the fragment
/// alone, for `fracride --link`).
fn share_link(state: &LinkState, flags: &Flags) -> String {
    let fragment = url_state::link_fragment_with_flags(state, flags);
    let base = page_address();
    if fragment.is_empty() {
        base
    } else {
        format!("{base}#{fragment}")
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
    let now_ms = super::engine::AppClock.now_ms();
    log_line(&format!("fracride_first_moving_frame_ms={now_ms:.0}"));
}
