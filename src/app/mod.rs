//! The egui front end: every parameter on a slider, every view recomputed live.
//!
//! The app is one plain struct, [`FracrideApp`]. Each frame it
//! 1. shows the side panel, where the sliders edit a [`Params`] value;
//! 2. brings its results (`compute::results::Results`) up to date: the results cache
//!    (`compute::engine::Engine`) recomputes only what it has not cached, so a frame without
//!    an edit costs no solver call;
//! 3. draws the status line and the selected view from those results.
//!
//! The same struct runs natively (`eframe::run_native`), in the browser (`eframe::WebRunner`)
//! and headless in the `egui_kittest` tests, which call [`FracrideApp::ui`].
//!
//! This file and `actions` are the one `impl FracrideApp`: the frame here, what changes the
//! app's state as a whole there (a study, an experiment, a link, a pin, the viscous equivalent
//! that pins itself, the parameters a view chose), so that a reader sees every field's writers
//! in two files; the views, the panels, the results and the engine each live in their own
//! files and are handed what they draw.
//!

mod actions;
mod car;
mod compute;
mod console;
mod export;
mod fonts;
mod link;
pub mod panels;
mod pin;
mod plot;
pub mod presets;
pub mod url_state;
mod views;
#[cfg(target_arch = "wasm32")]
mod web_canvas;

pub use panels::sweep::SweepSettings;
pub use plot::drawn::{drawn_plots, DrawnPlot, TABLE_PREFIX};
pub use views::View;

use crate::analysis::explore::GridJob;
use crate::analysis::recompute::{Analysis, Clock as _};
use crate::Params;
use compute::engine::AppClock;
pub use compute::engine::ComputeMode;
use compute::results::Results;
use panels::equivalent::EquivalentCompare;
use panels::studies::{LoadedStudy, StudyRequest};
use panels::teach::Teaching;
use pin::{Pin, Pinned};
use std::sync::Arc;
use views::{drawing_order, ViewContext, Views};

/// How the app was started.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct StartOptions {
    /// Run the benchmark (`#bench` in the URL, `--bench` natively).
    pub bench: bool,
    /// Load one of the paper's studies by its stable name (`#study=speed` in the URL,
    /// `--study speed` natively; see [`FracrideApp::load_study`]).
    pub study: Option<String>,
    /// A shared link's fragment to restore (`alpha=0.7&speed-kmh=100`; the URL's fragment on
    /// the web, `--link` natively; see [`FracrideApp::apply_link`]).
    pub link: Option<String>,
    /// Start the car moving (the app does; the headless tests do not, since a running
    /// animation asks for frames forever).
    pub animate: bool,
    /// Where the recomputes run: in a compute worker (the app), or in the frame (the headless
    /// tests, whose frames then depend on their inputs alone).
    pub compute: ComputeMode,
}

/// The whole app state.
#[derive(Debug)]
pub struct FracrideApp {
    params: Params,
    view: View,
    views: Views,
    sweep: SweepSettings,
    /// The run drawn behind the others: pinned, or the viscous equivalent.
    pinned: Pinned,
    /// The viscous-equivalent comparison (it pins the equivalent car while it is on).
    equivalent: EquivalentCompare,
    /// The current run and the sweep runs, and the cache they come from.
    results: Results,
    /// The message of the latest refused typed value.
    refused: Option<String>,
    bench: Option<compute::bench::Bench>,
    /// The study loaded from the Studies menu, while the sweep is still the study's.
    study: Option<LoadedStudy>,
    /// The car view, time cursor, link, export and guided experiments (see `teach`).
    teaching: Teaching,
    /// Whether the next frame makes the compute worker panic (a `dev` link's `crash-worker`).
    crash_worker: bool,
    /// Whether the app's fonts ([`fonts`]) are in the context yet.
    fonts_installed: bool,
}

impl Default for FracrideApp {
    fn default() -> Self {
        Self::new(StartOptions::default())
    }
}

impl FracrideApp {
    /// The app with the paper's default case.
    pub fn new(options: StartOptions) -> Self {
        let mut sweep = SweepSettings::default();
        let mut bench = None;
        if options.bench {
            sweep.enabled = true;
            bench = Some(compute::bench::Bench::default());
        }
        let mut app = Self {
            params: Params::default(),
            view: View::default(),
            views: Views::default(),
            sweep,
            pinned: Pinned::default(),
            equivalent: EquivalentCompare::default(),
            results: Results::new(options.compute),
            refused: None,
            // The bench measures the sliders' frames, not the animation's.
            teaching: Teaching::new(options.animate && bench.is_none()),
            bench,
            study: None,
            crash_worker: false,
            fonts_installed: false,
        };
        if let Some(key) = &options.study {
            // An unknown name gets the link's note (the web passes it in the link as well).
            if !app.load_study(key) && options.link.is_none() {
                app.apply_link(&format!("study={key}"));
            }
        }
        if let Some(link) = &options.link {
            app.apply_link(link);
        }
        app
    }

    /// Loads one of the paper's studies by its stable name (`alpha`, `suspension-stiffness`,
    /// …, `speed`, `amplitude`, `wavelength`, or `validation` and `hysteresis`); returns whether
    /// the name is known. A parameter study sets the study's baseline parameters (with the
    /// current rear-input model), sweeps its four values and shows the paper's first view.
    pub fn load_study(&mut self, key: &str) -> bool {
        match StudyRequest::from_key(key) {
            Some(request) => {
                self.apply_study(request);
                true
            }
            None => false,
        }
    }

    fn apply_study(&mut self, request: StudyRequest) {
        match request {
            StudyRequest::Study(study) => {
                // A study draws its own four runs: a pinned run or a compared equivalent left
                // from before would be drawn among them as if it were part of it.
                self.equivalent.enabled = false;
                self.pin(Pin::None);
                self.params = study.params(0, self.params.rear_input);
                self.sweep.enabled = true;
                self.sweep.param = study.swept[0];
                self.sweep.values = study.values;
                self.sweep.count = panels::sweep::MAX_VALUES;
                self.sweep.both_axles =
                    study.swept.len() > 1 || panels::sweep::partner(study.swept[0]).is_none();
                self.view = study
                    .views
                    .first()
                    .map_or(View::Time, |&first| panels::studies::view_of(first));
                self.refused = None;
                self.study = Some(LoadedStudy::new(study));
            }
            StudyRequest::Validation => self.view = View::Validation,
            StudyRequest::FractionalElement => {
                self.views.hysteresis.figure_2 = true;
                self.view = View::Hysteresis;
            }
        }
    }

    /// The sweep settings (the swept parameter and its values).
    pub fn sweep(&self) -> &SweepSettings {
        &self.sweep
    }

    /// The parameters the sliders show.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The result shown for the current parameters.
    pub fn analysis(&self) -> Option<&Analysis> {
        self.results.current().map(Arc::as_ref)
    }

    /// The message of the latest refused typed value, if any.
    pub fn refused_message(&self) -> Option<&str> {
        self.refused.as_deref()
    }

    /// Switches the central view.
    pub fn set_view(&mut self, view: View) {
        self.view = view;
    }

    /// How many sweep curves the views draw (0 when the sweep is off).
    pub fn sweep_curve_count(&self) -> usize {
        self.results.sweep_curve_count(&self.sweep)
    }

    /// Whether every run shows the result for the current parameters.
    pub fn settled(&self) -> bool {
        self.results.settled()
    }

    /// The whole app in `ui` (what the eframe integration and the headless tests call).
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        self.frame_ui(ui, None);
    }

    /// One frame; `frame_cpu_ms` is eframe's measurement of the previous frame, for the bench.
    fn frame_ui(&mut self, ui: &mut egui::Ui, frame_cpu_ms: Option<f64>) {
        if !self.fonts_installed {
            // Before any text of the first pass, so that they apply at once.
            ui.ctx().set_fonts(fonts::definitions());
            // A swipe over a caption on a touch screen scrolls; it must not select the text.
            ui.ctx()
                .all_styles_mut(|style| style.interaction.selectable_labels = false);
            self.fonts_installed = true;
        }
        let clock = AppClock;
        let start_ms = clock.now_ms();
        #[cfg(target_arch = "wasm32")]
        web_canvas::fit_to_device_pixels(ui.ctx());
        if let Some(bench) = self.bench.as_mut().filter(|bench| bench.dragging()) {
            bench.drive(&mut self.params, start_ms);
            self.view = View::Time;
        }
        if self
            .bench
            .as_mut()
            .is_some_and(compute::bench::Bench::open_map)
        {
            self.apply_link(compute::bench::MAP_LINK);
        }
        self.results.engine.begin_frame(ui.ctx());
        if std::mem::take(&mut self.crash_worker) {
            self.results.engine.crash_worker();
        }

        // The studies' menu ends the toolbar: the tab row keeps to one line at 1280 px.
        let mut study_request = None;
        let request = egui::Panel::top("toolbar")
            .show(ui, |ui| {
                self.teaching.toolbar_ui(ui, &self.params, |ui| {
                    study_request = panels::studies::menu_ui(ui);
                })
            })
            .inner;
        if let Some(request) = request {
            self.carry_out(request, ui.ctx());
        }
        if let Some(request) = study_request {
            self.apply_study(request);
            ui.ctx().request_repaint();
        }
        if self.teaching.controls_visible(ui.ctx()) {
            if panels::drawer::narrow(ui.ctx()) {
                let open = panels::drawer::show(ui.ctx(), |ui, phone| {
                    if phone {
                        ui.spacing_mut().slider_width =
                            panels::drawer::phone_slider_width(ui, &self.params);
                    }
                    self.side_panel_ui(ui);
                });
                if !open {
                    self.teaching.set_controls_open(false);
                }
            } else {
                egui::Panel::left("controls")
                    .resizable(true)
                    .default_size(390.0)
                    .show(ui, |ui| self.side_panel_ui(ui));
            }
        }
        // The viscous equivalent follows the controls; switched off, it is unpinned.
        match self.equivalent.params_for(&self.params) {
            Some(equivalent) => self.pinned.set(Pin::Equivalent(equivalent)),
            None if self.pinned.is_equivalent() => self.pinned.set(Pin::None),
            None => {}
        }
        // After the controls, so that this frame already draws what they changed.
        let extra: Vec<Params> = self
            .pinned
            .pin()
            .params()
            .copied()
            .into_iter()
            .chain(
                self.study
                    .as_ref()
                    .map(|_| panels::studies::baseline(&self.params)),
            )
            .collect();
        self.results
            .refresh(ui.ctx(), &self.params, &self.sweep, &extra, start_ms);
        self.update_pinned();
        self.results.log_first_digest();
        if let Some(loaded) = &mut self.study {
            if !loaded.keep_in_step(&self.sweep, &self.params, &mut self.results) {
                self.study = None;
            }
        }
        egui::Panel::bottom("status").show(ui, |ui| {
            self.results.status_ui(ui, self.pinned.drawn(), &self.sweep);
        });
        let t_end_s = self
            .results
            .current()
            .map_or(self.params.t_end_s, |analysis| analysis.params.t_end_s);
        self.teaching.advance_playback(ui.ctx(), t_end_s);
        let views = egui::CentralPanel::default()
            .show(ui, |ui| self.central_ui(ui))
            .response
            .rect;
        let current = self.results.current().cloned();
        let request = self
            .teaching
            .windows_ui(ui.ctx(), &self.params, current.as_deref());
        if let Some(request) = request {
            self.carry_out(request, ui.ctx());
        }
        if self.bench.is_none() {
            self.teaching.sync_url(ui.ctx(), &self.link_state());
        }
        self.teaching.finish_screenshot();
        self.teaching.message_ui(ui.ctx());
        self.teaching.link_note_ui(ui.ctx(), views);

        let now_ms = clock.now_ms();
        let frame_ms = frame_cpu_ms.unwrap_or(0.0).max(now_ms - start_ms);
        self.results.engine.grids.note_frame(now_ms, frame_ms);
        if let Some(bench) = &mut self.bench {
            let ui_ms = now_ms - start_ms;
            let shown: Vec<Params> = self
                .results
                .runs(None, &self.sweep)
                .iter()
                .map(|run| run.analysis.params)
                .collect();
            let recomputes = self.results.engine.frame_recompute_ms();
            bench.end_frame(
                ui.ctx(),
                frame_cpu_ms,
                (start_ms, ui_ms),
                recomputes,
                &shown,
            );
            let map = self.views.map.spec(&self.params, None).ok();
            let filled = map
                .and_then(|spec| self.results.engine.grids.get(&GridJob::Map(spec)))
                .and_then(|values| Some((values.fill_ms()?, values.compute_ms())));
            if let (false, Some((fill_ms, compute_ms))) = (bench.dragging(), filled) {
                bench.map_filled(ui.ctx(), fill_ms, compute_ms);
            }
        }
    }

    /// The parameter panel's contents: the compare controls and every parameter.
    fn side_panel_ui(&mut self, ui: &mut egui::Ui) {
        // Outside the scrolled part: seen wherever the panel is scrolled to.
        panels::controls::message_line(ui, &mut self.refused);
        egui::ScrollArea::vertical().show(ui, |ui| {
            ui.heading("fracride");
            ui.label("Half car with fractional damping in suspensions (α) and tires (β).");
            ui.separator();
            let request = panels::controls::compare_ui(
                ui,
                &mut self.sweep,
                self.pinned.drawn().is_some(),
                &mut self.refused,
                |ui| self.equivalent.switch_ui(ui),
            );
            if request.pin {
                self.equivalent.enabled = false;
                let current = self.results.current().map(|analysis| analysis.params);
                self.pin(current.map_or(Pin::None, Pin::Run));
            }
            if request.unpin {
                self.equivalent.enabled = false;
                self.pin(Pin::None);
            }
            self.equivalent.details_ui(ui);
            ui.separator();
            panels::controls::params_ui(ui, &mut self.params, &mut self.refused);
        });
    }

    fn central_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            for view in View::ALL.into_iter().filter(|view| view.has_tab()) {
                let selected = self.view == view || self.view.tab() == view;
                if ui
                    .selectable_label(selected, view.label())
                    .on_hover_text(view.description())
                    .clicked()
                {
                    self.view = view;
                }
            }
        });
        // The payload study and the fit are modes of a tab: the row of tabs fits 1280 px.
        if let Some(modes) = self.view.modes() {
            ui.horizontal_wrapped(|ui| {
                for view in modes {
                    ui.selectable_value(&mut self.view, view, view.mode_label())
                        .on_hover_text(view.description());
                }
            });
        }
        if let Some(loaded) = &self.study {
            if self.view.draws_runs() {
                let edited = loaded.study.params(0, self.params.rear_input) != self.params
                    || self.sweep.values != loaded.study.values;
                let stale = !loaded.is_current(&self.sweep.targets(&self.params));
                loaded.ui(ui, &mut self.view, edited, stale);
            }
        }
        if self.sweep.enabled {
            ui.label(format!(
                "Sweep: {} takes the values below; its slider is overridden.",
                panels::controls::slider_label(self.sweep.param.spec())
            ));
        }
        ui.separator();
        if self.teaching.car_strip_shown(self.view) {
            self.car_strip_ui(ui);
        }
        self.results.engine.grids.start_frame();
        let view = self.view;
        let chosen = self.with_view_context(|views, context| {
            if context.runs.is_empty() && view.draws_runs() {
                ui.label("No valid result yet: see the status line.");
            } else {
                views.ui(view, ui, context);
            }
            context.chosen.take()
        });
        if let Some(chosen) = chosen {
            self.params = chosen.params;
            if let Some(message) = chosen.message {
                self.teaching.show_message(message);
            }
        }
    }

    /// The note about the entries of the opened link that were ignored, if any, on one line.
    pub fn link_note(&self) -> Option<String> {
        self.teaching.link_note()
    }

    /// The fragment that describes the current state (what "Copy link" shares, without `#`).
    pub fn state_fragment(&self) -> String {
        url_state::link_fragment(&self.link_state())
    }

    /// The parameters of the pinned run (the grey ghost), if a run is pinned.
    pub fn pinned_params(&self) -> Option<&Params> {
        self.pinned.pin().params()
    }

    /// The shown view (what Export CSV and Save PNG are named after).
    pub fn view(&self) -> View {
        self.view
    }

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

    /// The names of the runs the plots draw, in drawing order (the last on top).
    pub fn drawn_run_names(&self) -> Vec<String> {
        drawing_order(self.results.runs(self.pinned.drawn(), &self.sweep))
            .into_iter()
            .map(|run| run.name)
            .collect()
    }

    /// The car strip above the views. In sweep mode the views draw the sweep values, not the
    /// current run: the car drives the first of them.
    fn car_strip_ui(&mut self, ui: &mut egui::Ui) {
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
        self.teaching
            .car_strip_ui(ui, &analysis, run_name.as_deref());
    }

    /// Runs `f` with the views and the context they draw from: the runs in drawing order, the
    /// time cursor, the worker's grid results, the current parameters and result, and the
    /// sweep's summary.
    fn with_view_context<R>(
        &mut self,
        f: impl FnOnce(&mut Views, &mut ViewContext<'_, '_>) -> R,
    ) -> R {
        let sweep_points = self.results.sweep_points(&self.sweep);
        // Split the borrow: the runs borrow the results while the views are edited.
        let Self {
            params,
            views,
            pinned,
            sweep,
            results,
            teaching,
            ..
        } = self;
        // The store is taken out while the runs borrow the results, and put back after.
        let mut grids = std::mem::take(&mut results.engine.grids);
        let current = results.current().cloned();
        let runs = drawing_order(results.runs(pinned.drawn(), sweep));
        let mut context = ViewContext {
            runs: &runs,
            cursor: &mut teaching.playback,
            grids: &mut grids,
            params,
            current: current.as_deref(),
            sweep: sweep_points.as_ref(),
            chosen: None,
        };
        let outcome = f(views, &mut context);
        drop(runs);
        results.engine.grids = grids;
        outcome
    }
}

impl eframe::App for FracrideApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let frame_cpu_ms = frame
            .info()
            .cpu_usage
            .map(|seconds| f64::from(seconds) * 1e3);
        self.frame_ui(ui, frame_cpu_ms);
    }
}
