//! The egui front end: every parameter on a slider, every view recomputed live.
//!
//! The app is one plain struct, [`FracrideApp`]. Each frame it
//! 1. shows the side panel, where the sliders edit a [`Params`] value;
//! 2. brings its results (`results::Results`) up to date: the results cache (`engine::Engine`)
//!    recomputes only what it has not cached, so a frame without an edit costs no solver
//!    call;
//! 3. draws the status line and the selected view from those results.
//!
//! The same struct runs natively (`eframe::run_native`), in the browser (`eframe::WebRunner`)
//! and headless in the `egui_kittest` tests, which call [`FracrideApp::ui`].
//!

mod bench;
mod car_scene;
mod car_view;
mod console;
mod controls;
mod engine;
mod equations;
pub mod experiments;
mod export;
mod link;
mod number_field;
mod playback;
mod plot_axis;
mod plot_util;
pub mod presets;
mod results;
mod road_marks;
mod status;
mod studies_view;
mod sweep;
mod teach;
pub mod url_state;
mod views;
#[cfg(target_arch = "wasm32")]
mod web_canvas;

pub use plot_axis::{drawn_plots, DrawnPlot};
pub use sweep::SweepSettings;
pub use views::View;

use crate::analysis::recompute::{Analysis, Clock as _};
use crate::Params;
use engine::AppClock;
use results::Results;
use std::sync::Arc;
use studies_view::{LoadedStudy, StudyRequest};
use views::{drawing_order, Views};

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
}

/// The whole app state.
#[derive(Debug)]
pub struct FracrideApp {
    params: Params,
    view: View,
    views: Views,
    sweep: SweepSettings,
    /// The pinned run, drawn grey behind the others.
    ghost: Option<Arc<Analysis>>,
    /// The current run and the sweep runs, and the cache they come from.
    results: Results,
    /// The message of the latest refused typed value.
    refused: Option<String>,
    bench: Option<bench::Bench>,
    /// The study loaded from the Studies menu, while the sweep is still the study's.
    study: Option<LoadedStudy>,
    /// The car view, time cursor, link, export and guided experiments (see `teach`).
    teaching: teach::Teaching,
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
            bench = Some(bench::Bench::default());
        }
        let mut app = Self {
            params: Params::default(),
            view: View::default(),
            views: Views::default(),
            sweep,
            ghost: None,
            results: Results::default(),
            refused: None,
            // The bench measures the sliders' frames, not the animation's.
            teaching: teach::Teaching::new(options.animate && bench.is_none()),
            bench,
            study: None,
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
                self.params = study.params(0, self.params.rear_input);
                self.sweep.enabled = true;
                self.sweep.param = study.swept[0];
                self.sweep.values = study.values;
                self.sweep.count = sweep::MAX_VALUES;
                self.sweep.both_axles =
                    study.swept.len() > 1 || sweep::partner(study.swept[0]).is_none();
                self.view = study
                    .views
                    .first()
                    .map_or(View::Time, |&first| studies_view::view_of(first));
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

    /// Keeps the loaded study's caption in step with the sweep: drops the study once the sweep
    /// is no longer its, and computes its findings once all four runs show the current
    /// parameters (once per parameter change, not every frame).
    fn update_study(&mut self) {
        let Some(loaded) = &mut self.study else {
            return;
        };
        let study = loaded.study;
        if !self.sweep.enabled
            || self.sweep.param != study.swept[0]
            || self.sweep.count != sweep::MAX_VALUES
        {
            self.study = None;
            return;
        }
        let targets = self.sweep.targets(&self.params);
        if loaded.is_current(&targets) {
            return;
        }
        // Shared handles, so that the cache below may compute the default case meanwhile.
        let runs: Vec<Arc<Analysis>> = self
            .results
            .sweep_runs()
            .zip(&targets)
            .filter_map(|((_, shown), target)| {
                shown.filter(|analysis| analysis.params == *target).cloned()
            })
            .collect();
        let runs: Vec<&Analysis> = runs.iter().map(Arc::as_ref).collect();
        if runs.len() != targets.len() {
            return;
        }
        let default = self.results.engine.get_or_compute(&Params {
            rear_input: self.params.rear_input,
            ..Params::default()
        });
        let default = match &default {
            Ok(analysis) => Ok(analysis.as_ref()),
            Err(error) => Err(error.to_string()),
        };
        loaded.update(targets, &runs, default);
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
        let clock = AppClock;
        let start_ms = clock.now_ms();
        #[cfg(target_arch = "wasm32")]
        web_canvas::fit_to_device_pixels(ui.ctx());
        if let Some(bench) = self.bench.as_ref().filter(|bench| !bench.finished()) {
            bench.drive(&mut self.params);
            self.view = View::Time;
        }
        self.results.engine.begin_frame();

        egui::Panel::top("toolbar").show(ui, |ui| self.toolbar_ui(ui));
        if self.controls_visible(ui.ctx()) {
            if self.narrow(ui.ctx()) {
                self.controls_drawer(ui.ctx());
            } else {
                egui::Panel::left("controls")
                    .resizable(true)
                    .default_size(390.0)
                    .show(ui, |ui| self.side_panel_ui(ui));
            }
        }
        // After the controls, so that this frame already draws what they changed.
        self.results
            .refresh(ui.ctx(), &self.params, &self.sweep, start_ms);
        self.update_study();
        egui::Panel::bottom("status").show(ui, |ui| {
            self.results
                .status_ui(ui, self.ghost.as_deref(), &self.sweep);
        });
        self.advance_playback(ui.ctx());
        let views = egui::CentralPanel::default()
            .show(ui, |ui| self.central_ui(ui))
            .response
            .rect;
        self.teaching_windows(ui.ctx());
        self.sync_url(ui.ctx());
        self.finish_screenshot();
        self.message_ui(ui.ctx());
        self.link_note_ui(ui.ctx(), views);

        if let Some(bench) = &mut self.bench {
            let ui_ms = clock.now_ms() - start_ms;
            if let Some(line) = bench.record(
                frame_cpu_ms,
                start_ms,
                ui_ms,
                self.results.engine.frame_recompute_ms(),
            ) {
                bench::emit(&line);
                // Natively the bench is a command (`fracride --bench`): it ends once it has
                // reported. In the browser the page stays, for a look at the final state.
                #[cfg(not(target_arch = "wasm32"))]
                ui.ctx().send_viewport_cmd(egui::ViewportCommand::Close);
            }
            if !bench.finished() {
                ui.ctx().request_repaint();
            }
        }
    }

    /// The parameter panel's contents: the compare controls and every parameter.
    fn side_panel_ui(&mut self, ui: &mut egui::Ui) {
        // Outside the scrolled part: seen wherever the panel is scrolled to.
        controls::message_line(ui, &mut self.refused);
        egui::ScrollArea::vertical().show(ui, |ui| {
            ui.heading("fracride");
            ui.label("Half car with fractional damping in suspensions (α) and tires (β).");
            ui.separator();
            let request =
                controls::compare_ui(ui, &mut self.sweep, self.ghost.is_some(), &mut self.refused);
            if request.pin {
                self.ghost = self.results.current().cloned();
            }
            if request.unpin {
                self.ghost = None;
            }
            ui.separator();
            controls::params_ui(ui, &mut self.params, &mut self.refused);
        });
    }

    fn central_ui(&mut self, ui: &mut egui::Ui) {
        let request = ui
            .horizontal_wrapped(|ui| {
                for view in View::ALL {
                    ui.selectable_value(&mut self.view, view, view.label())
                        .on_hover_text(view.description());
                }
                ui.separator();
                studies_view::menu_ui(ui)
            })
            .inner;
        if let Some(request) = request {
            self.apply_study(request);
            ui.ctx().request_repaint();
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
                controls::slider_label(self.sweep.param.spec())
            ));
        }
        ui.separator();
        self.car_strip_ui(ui);
        let sweep_points = self.results.sweep_points(&self.sweep);
        // Split the borrow: the runs borrow the results while the view settings are edited.
        let Self {
            view,
            views,
            ghost,
            sweep,
            results,
            teaching,
            ..
        } = self;
        let cursor = &mut teaching.playback;
        let runs = drawing_order(results.runs(ghost.as_deref(), sweep));
        if runs.is_empty() && view.draws_runs() {
            ui.label("No valid result yet: see the status line.");
            return;
        }
        views.comfort.sweep = sweep_points;
        views.get_mut(*view).ui(ui, &runs, cursor);
    }
}

impl FracrideApp {
    /// The names of the runs the plots draw, in drawing order (the last on top).
    pub fn drawn_run_names(&self) -> Vec<String> {
        drawing_order(self.results.runs(self.ghost.as_deref(), &self.sweep))
            .into_iter()
            .map(|run| run.name)
            .collect()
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
