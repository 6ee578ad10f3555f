//! The egui front end: every parameter on a slider, every view recomputed live.
//!
//! The app is one plain struct, [`FracrideApp`]. Each frame it
//! 1. shows the side panel, where the sliders edit a [`Params`] value;
//! 2. asks the results cache (`engine::Engine`) for the results of the current parameters
//!    (and of the sweep values), which recomputes only what it has not cached: a frame without
//!    an edit costs no solver call;
//! 3. draws the status line and the selected view from those results.
//!
//! The same struct runs natively (`eframe::run_native`), in the browser (`eframe::WebRunner`)
//! and headless in the `egui_kittest` tests, which call [`FracrideApp::ui`].
//!
//! This file is over 600 lines because the frame loop, the refresh of the results cache and
//! the status line sit together. The refresh (`refresh`, `SweepSlot`) and `status_ui` can move
//! beside `status.rs`.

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
use crate::{ParamId, Params};
use engine::{AppClock, Engine, Outcome};
use plot_util::{PINNED_COLOR, RUN_COLORS};
use std::sync::Arc;
use studies_view::{LoadedStudy, StudyRequest};
// The CSV export names the hysteresis view's settings by this path.
use views::hysteresis as hysteresis_view;
use views::{drawing_order, Run, SweepPoint, Views};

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

/// Time a frame may spend on recomputes before it leaves the rest to the next frames, ms. One
/// recompute always runs; a full recompute takes about 9 ms in the browser, so this keeps a
/// frame with four sweep curves near 16 ms while a slider is dragged (the older curves stay on
/// screen until their turn comes). Natively a recompute takes about 5 ms.
const RECOMPUTE_BUDGET_MS: f64 = 5.0;

/// What one sweep value shows.
#[derive(Clone, Debug, Default)]
struct SweepSlot {
    /// The swept parameter's value of the shown result.
    value: f64,
    /// The latest result for this slot (possibly for slightly older parameters while a drag is
    /// being caught up with).
    shown: Option<Arc<Analysis>>,
    /// Why the latest parameters of this slot could not be computed.
    error: Option<String>,
}

impl SweepSlot {
    /// Takes the outcome for `target`, one of `sweep`'s parameter sets.
    fn update(&mut self, outcome: Outcome, sweep: &SweepSettings, target: &Params) {
        let value = target.get(sweep.param);
        match outcome {
            Ok(analysis) => {
                self.value = value;
                self.shown = Some(analysis);
                self.error = None;
            }
            Err(error) => {
                self.shown = None;
                self.error = Some(format!("{}: {error}", sweep.label(value)));
            }
        }
    }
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
    engine: Engine,
    /// The latest valid result for the current parameters (or the last valid one before them).
    current: Option<Arc<Analysis>>,
    /// Why the current parameters could not be computed.
    current_error: Option<String>,
    sweep_slots: Vec<SweepSlot>,
    /// Whether some runs still wait for their recompute.
    pending: bool,
    /// Where the next frame starts looking for missing runs (see [`FracrideApp::refresh`]).
    next_job: usize,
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
            engine: Engine::default(),
            current: None,
            current_error: None,
            sweep_slots: Vec::new(),
            pending: false,
            next_job: 0,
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
        let runs: Vec<&Analysis> = self
            .sweep_slots
            .iter()
            .zip(&targets)
            .filter_map(|(slot, target)| {
                slot.shown
                    .as_deref()
                    .filter(|analysis| analysis.params == *target)
            })
            .collect();
        if runs.len() != targets.len() {
            return;
        }
        let default = self.engine.get_or_compute(&Params {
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
        self.current.as_deref()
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
        if self.sweep.enabled {
            self.sweep_slots
                .iter()
                .filter(|slot| slot.shown.is_some())
                .count()
        } else {
            0
        }
    }

    /// Whether every run shows the result for the current parameters.
    pub fn settled(&self) -> bool {
        !self.pending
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
        self.engine.begin_frame();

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
        self.refresh(ui.ctx(), start_ms);
        self.update_study();
        egui::Panel::bottom("status").show(ui, |ui| self.status_ui(ui));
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
                self.engine.frame_recompute_ms(),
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

    /// Brings the current result and the sweep results up to date with the parameters.
    ///
    /// Every run that is not cached is a job; a frame runs the first missing job and then more
    /// only while the frame is younger than [`RECOMPUTE_BUDGET_MS`]. The first job looked at
    /// rotates from frame to frame, so that while a slider is dragged (every job missing in
    /// every frame) the four sweep curves take turns instead of the first one starving the
    /// others. In sweep mode the current run is drawn only in the status line, so it is one
    /// job among the others; without a sweep it is the only one.
    fn refresh(&mut self, ctx: &egui::Context, start_ms: f64) {
        let targets = if self.sweep.enabled {
            self.sweep.targets(&self.params)
        } else {
            Vec::new()
        };
        self.sweep_slots
            .resize_with(targets.len(), SweepSlot::default);
        let jobs = targets.len() + 1;
        let mut computed = false;
        let mut pending = false;
        for step in 0..jobs {
            let job = (self.next_job + step) % jobs;
            let target = targets.get(job).copied().unwrap_or(self.params);
            let outcome = match self.engine.cached(&target) {
                Some(outcome) => outcome,
                None if !computed || AppClock.now_ms() - start_ms < RECOMPUTE_BUDGET_MS => {
                    computed = true;
                    self.engine.get_or_compute(&target)
                }
                None => {
                    pending = true;
                    continue;
                }
            };
            match self.sweep_slots.get_mut(job) {
                Some(slot) => slot.update(outcome, &self.sweep, &target),
                None => match outcome {
                    Ok(analysis) => {
                        self.current = Some(analysis);
                        self.current_error = None;
                    }
                    Err(error) => self.current_error = Some(error.to_string()),
                },
            }
        }
        self.next_job = (self.next_job + 1) % jobs;
        self.pending = pending;
        if pending {
            ctx.request_repaint();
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
                self.ghost.clone_from(&self.current);
            }
            if request.unpin {
                self.ghost = None;
            }
            ui.separator();
            controls::params_ui(ui, &mut self.params, &mut self.refused);
        });
    }

    fn status_ui(&self, ui: &mut egui::Ui) {
        let error_color = ui.visuals().error_fg_color;
        let warn_color = ui.visuals().warn_fg_color;
        if let Some(analysis) = &self.current {
            // One row whatever the width (the full text on hover): wrapped, its length, which
            // varies with the timings, would move the views' bottom edge.
            ui.add(egui::Label::new(status::summary(analysis)).truncate());
        }
        // The warnings of what the views draw: the sweep values, or the current run.
        let runs: Vec<(String, Vec<status::Warning>)> = collect_runs(
            self.ghost.as_deref(),
            &self.sweep,
            &self.sweep_slots,
            self.current.as_deref(),
        )
        .iter()
        .filter(|run| !run.ghost)
        .map(|run| (run.name.clone(), status::warnings(run.analysis)))
        .collect();
        let groups = status::group(&runs);
        let sweep_errors: Vec<&String> = if self.sweep.enabled {
            self.sweep_slots
                .iter()
                .filter_map(|slot| slot.error.as_ref())
                .collect()
        } else {
            Vec::new()
        };
        let catching_up = self.sweep.enabled && self.pending;
        if self.current_error.is_none()
            && groups.is_empty()
            && sweep_errors.is_empty()
            && !catching_up
        {
            return;
        }
        // One line per kind, in at most three lines' height: however many runs warn, the views
        // keep their space, and the details open on a click (scrolling within this area).
        // A line is as tall as its toggle (the interaction height), not just its text.
        let row = ui
            .spacing()
            .interact_size
            .y
            .max(ui.text_style_height(&egui::TextStyle::Body))
            + ui.spacing().item_spacing.y;
        egui::ScrollArea::vertical()
            .id_salt("status warnings")
            .max_height(3.0 * row)
            .auto_shrink([false, true])
            .show(ui, |ui| {
                if let Some(error) = &self.current_error {
                    status::expandable_line(
                        ui,
                        ui.make_persistent_id("not recomputed"),
                        "Not recomputed: the views show the last valid result",
                        Some(error_color),
                        std::slice::from_ref(error),
                    );
                }
                for group in &groups {
                    let details: Vec<String> = group
                        .runs
                        .iter()
                        .map(|(name, warning)| {
                            if self.sweep.enabled {
                                format!("{name}: {}", warning.text)
                            } else {
                                warning.text.clone()
                            }
                        })
                        .collect();
                    status::expandable_line(
                        ui,
                        ui.make_persistent_id(("warning", group.kind)),
                        &group.headline(self.sweep.enabled),
                        group.kind.is_alarm().then_some(warn_color),
                        &details,
                    );
                }
                if let Some(first) = sweep_errors.first() {
                    let count = sweep_errors.len();
                    status::expandable_line(
                        ui,
                        ui.make_persistent_id("sweep errors"),
                        &format!(
                            "{count} sweep value{} not computed: {first}{}",
                            if count == 1 { "" } else { "s" },
                            if count > 1 { " …" } else { "" }
                        ),
                        Some(error_color),
                        &sweep_errors
                            .iter()
                            .map(|error| format!("Sweep value not computed: {error}"))
                            .collect::<Vec<_>>(),
                    );
                }
                if catching_up {
                    ui.weak("Catching up…")
                        .on_hover_text("Some curves still show the previous parameters");
                }
            });
    }

    /// The sweep summary for the comfort view: axis title and (value, max a_v) points.
    fn sweep_points(&self) -> Option<(String, Vec<SweepPoint>)> {
        if !self.sweep.enabled {
            return None;
        }
        let spec = self.sweep.param.spec();
        let axis = if spec.id == ParamId::Dt {
            "Δt (s)".to_owned()
        } else if spec.unit.is_empty() {
            format!("{} {}", spec.label, spec.symbol)
        } else {
            format!("{} {} ({})", spec.label, spec.symbol, spec.unit)
        };
        let points = self
            .sweep_slots
            .iter()
            .filter_map(|slot| {
                slot.shown.as_ref().map(|analysis| SweepPoint {
                    value: slot.value,
                    max_av_mps2: analysis.comfort.max_av_mps2,
                })
            })
            .collect();
        Some((axis, points))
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
        let sweep_points = self.sweep_points();
        // Split the borrow: the runs borrow the results while the view settings are edited.
        let Self {
            view,
            views,
            ghost,
            sweep,
            sweep_slots,
            current,
            teaching,
            ..
        } = self;
        let cursor = &mut teaching.playback;
        let runs = drawing_order(collect_runs(
            ghost.as_deref(),
            sweep,
            sweep_slots,
            current.as_deref(),
        ));
        if runs.is_empty() && view.draws_runs() {
            ui.label("No valid result yet: see the status line.");
            return;
        }
        views.comfort.sweep = sweep_points;
        views.get_mut(*view).ui(ui, &runs, cursor);
    }
}

/// The runs of the view: the pinned run first, then the sweep values or, without a sweep, the
/// current run (the order of the exported columns and of the status line's warnings; the
/// plots draw them in [`drawing_order`]).
fn collect_runs<'a>(
    ghost: Option<&'a Analysis>,
    sweep: &SweepSettings,
    sweep_slots: &'a [SweepSlot],
    current: Option<&'a Analysis>,
) -> Vec<Run<'a>> {
    let mut runs = Vec::new();
    if let Some(analysis) = ghost {
        runs.push(Run {
            name: "pinned".to_owned(),
            analysis,
            color: PINNED_COLOR,
            ghost: true,
        });
    }
    if sweep.enabled {
        for (slot, color) in sweep_slots.iter().zip(RUN_COLORS) {
            if let Some(analysis) = slot.shown.as_deref() {
                runs.push(Run {
                    name: sweep.label(slot.value),
                    analysis,
                    color,
                    ghost: false,
                });
            }
        }
    } else if let Some(analysis) = current {
        runs.push(Run {
            name: "current".to_owned(),
            analysis,
            color: RUN_COLORS[0],
            ghost: false,
        });
    }
    runs
}

impl FracrideApp {
    /// The names of the runs the plots draw, in drawing order (the last on top).
    pub fn drawn_run_names(&self) -> Vec<String> {
        drawing_order(collect_runs(
            self.ghost.as_deref(),
            &self.sweep,
            &self.sweep_slots,
            self.current.as_deref(),
        ))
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
