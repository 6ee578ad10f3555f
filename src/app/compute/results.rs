//! The results the views draw: the current run and one run per sweep value, brought up to
//! date from the results cache (`engine::Engine`) within a frame's recompute budget, and the
//! status line that reports on them.

use crate::analysis::recompute::Analysis;
use crate::app::compute::engine::{ComputeMode, Engine, Outcome};
use crate::app::panels::status;
use crate::app::panels::sweep::SweepSettings;
use crate::app::pin::PinnedRun;
use crate::app::plot::helpers::RUN_COLORS;
use crate::app::views::{Run, SweepPoint};
use crate::{ParamId, Params};
use std::collections::VecDeque;
use std::sync::Arc;

/// Rows the status line keeps for its warnings below the summary, whether there are any.
const WARNING_ROWS: f32 = 2.0;

/// How many recent parameter sets of a run are looked at for a result to show meanwhile.
const RECENT: usize = 16;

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
                // A stale result meanwhile is labelled with its own value.
                self.value = analysis.params.get(sweep.param);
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

/// The runs computed for the current parameters and the sweep values, and the cache they come
/// from.
#[derive(Debug, Default)]
pub struct Results {
    /// The results cache, keyed by parameters.
    pub engine: Engine,
    /// The latest valid result for the current parameters (or the last valid one before them).
    current: Option<Arc<Analysis>>,
    /// Why the current parameters could not be computed.
    current_error: Option<String>,
    sweep_slots: Vec<SweepSlot>,
    /// Whether some runs still wait for their recompute.
    pending: bool,
    /// Where the next frame starts looking for missing runs (see [`Results::refresh`]).
    next_job: usize,
    /// The parameters each run (the sweep values, then the current run) asked for in recent
    /// frames, newest first: while a slider is dragged, the newest of them with a result is
    /// shown until the result for the latest arrives.
    recent: Vec<VecDeque<Params>>,
    /// Whether the first result's digest has been logged.
    digest_logged: bool,
}

impl Results {
    /// No results yet; their recomputes run as `mode` says.
    pub fn new(mode: ComputeMode) -> Self {
        Self {
            engine: Engine::new(mode),
            ..Self::default()
        }
    }

    /// The result shown for the current parameters.
    pub fn current(&self) -> Option<&Arc<Analysis>> {
        self.current.as_ref()
    }

    /// Each sweep value's shown result (`None` while it has none), with the value it is for.
    pub fn sweep_runs(&self) -> impl Iterator<Item = (f64, Option<&Arc<Analysis>>)> {
        self.sweep_slots
            .iter()
            .map(|slot| (slot.value, slot.shown.as_ref()))
    }

    /// Logs the digest of the first current result once (`fracride_digest=…` in the browser
    /// console, which the browser test compares with a native build's).
    pub fn log_first_digest(&mut self) {
        if self.digest_logged {
            return;
        }
        if let Some(analysis) = &self.current {
            let digest = serde_json::json!({
                "fragment": crate::app::url_state::fragment(&analysis.params),
                "digest": analysis.digest(),
            });
            crate::app::console::log_line(&format!("fracride_digest={digest}"));
            self.digest_logged = true;
        }
    }

    /// Whether every run shows the result for the current parameters.
    pub fn settled(&self) -> bool {
        !self.pending
    }

    /// How many sweep curves the views draw (0 when the sweep is off).
    pub fn sweep_curve_count(&self, sweep: &SweepSettings) -> usize {
        if sweep.enabled {
            self.sweep_slots
                .iter()
                .filter(|slot| slot.shown.is_some())
                .count()
        } else {
            0
        }
    }

    /// Brings the current result and the sweep results up to date with the parameters, and
    /// has the `extra` parameter sets (the pinned run, a study's baseline) computed after them.
    ///
    /// Every run that is not cached is a job; the engine gets them all, most wanted first (see
    /// [`Engine::want`]: in the worker in turn, in place within the frame's budget).
    /// The first job looked at rotates from frame to frame, so that while a slider is dragged
    /// (every job missing in every frame) the four sweep curves take turns instead of the
    /// first one starving the others. In sweep mode the current run is drawn only in the status
    /// line, so it is one job among the others; without a sweep it is the only one.
    pub fn refresh(
        &mut self,
        ctx: &egui::Context,
        params: &Params,
        sweep: &SweepSettings,
        extra: &[Params],
        start_ms: f64,
    ) {
        let targets = if sweep.enabled {
            sweep.targets(params)
        } else {
            Vec::new()
        };
        self.sweep_slots
            .resize_with(targets.len(), SweepSlot::default);
        let jobs = targets.len() + 1;
        let order: Vec<(Option<usize>, Params)> = (0..jobs)
            .map(|step| {
                let job = (self.next_job + step) % jobs;
                match targets.get(job) {
                    Some(&target) => (Some(job), target),
                    None => (None, *params),
                }
            })
            .chain(extra.iter().map(|&target| (None, target)))
            .collect();
        let mut missing: Vec<Params> = Vec::new();
        for (_, target) in &order {
            if self.engine.cached(target).is_none() && !missing.contains(target) {
                missing.push(*target);
            }
        }
        self.engine.want(&missing, start_ms);
        self.recent.resize_with(jobs, VecDeque::new);
        let mut pending = false;
        for (index, (job, target)) in order.into_iter().enumerate() {
            let outcome = match self.engine.cached(&target) {
                Some(outcome) => Some(outcome),
                None => {
                    pending = true;
                    // The newest result among what this run asked for lately (drawn stale,
                    // as the status line says), so that a dragged slider's curves move.
                    let recent = self.recent.get(job.unwrap_or(jobs - 1));
                    let shown = recent.and_then(|recent| {
                        recent
                            .iter()
                            .find_map(|older| self.engine.peek(older).filter(|o| o.is_ok()))
                    });
                    shown
                }
            };
            if index < jobs {
                let recent = &mut self.recent[job.unwrap_or(jobs - 1)];
                if recent.front() != Some(&target) {
                    recent.retain(|older| *older != target);
                    recent.push_front(target);
                    recent.truncate(RECENT);
                }
            }
            let Some(outcome) = outcome else {
                continue;
            };
            match job.and_then(|job| self.sweep_slots.get_mut(job)) {
                Some(slot) => slot.update(outcome, sweep, &target),
                // The current run (the extras after it are read by their owners).
                None if index < jobs => match outcome {
                    Ok(analysis) => {
                        self.current = Some(analysis);
                        self.current_error = None;
                    }
                    Err(error) => self.current_error = Some(error),
                },
                None => {}
            }
        }
        self.next_job = (self.next_job + 1) % jobs;
        self.pending = pending;
        // In place, the next frame computes the rest; the worker wakes the UI itself.
        if pending && !self.engine.busy() {
            ctx.request_repaint();
        }
    }

    /// The status line: the current run's summary, then, in [`WARNING_ROWS`] rows reserved
    /// for them, one line per kind of warning of the
    /// runs drawn (`pinned` first, if drawn), the sweep values not computed, and whether some
    /// curves still show older parameters.
    pub fn status_ui(
        &self,
        ui: &mut egui::Ui,
        pinned: Option<PinnedRun<'_>>,
        sweep: &SweepSettings,
    ) {
        let error_color = ui.visuals().error_fg_color;
        let warn_color = ui.visuals().warn_fg_color;
        if let Some(analysis) = &self.current {
            // One row whatever the width (the full text on hover): wrapped, its length, which
            // varies with the timings, would move the views' bottom edge.
            let summary = status::summary(analysis);
            let summary = if self.pending {
                format!("Computing the new parameters… Shown: {summary}")
            } else {
                summary
            };
            ui.add(egui::Label::new(summary).truncate());
        } else {
            // The summary's row, kept before the first result too.
            ui.label("Computing the first result…");
        }
        // The warnings of what the views draw: the sweep values, or the current run.
        let runs: Vec<(String, Vec<status::Warning>)> = self
            .runs(pinned, sweep)
            .iter()
            .filter(|run| !run.ghost)
            .map(|run| (run.name.clone(), status::warnings(run.analysis)))
            .collect();
        let groups = status::group(&runs);
        let sweep_errors: Vec<&String> = if sweep.enabled {
            self.sweep_slots
                .iter()
                .filter_map(|slot| slot.error.as_ref())
                .collect()
        } else {
            Vec::new()
        };
        let catching_up = sweep.enabled && self.pending;
        let crash = self.engine.crash();
        // One line per kind in a space of two lines' height, always there: however many runs
        // warn, and whether any does, the views keep their space (a second line had shrunk
        // the car strip and moved the row below it); more kinds scroll, and the details open
        // on a click. A line is as tall as its toggle (the interaction height), not just its
        // text.
        let row = ui
            .spacing()
            .interact_size
            .y
            .max(ui.text_style_height(&egui::TextStyle::Body))
            + ui.spacing().item_spacing.y;
        egui::ScrollArea::vertical()
            .id_salt("status warnings")
            .max_height(WARNING_ROWS * row)
            .auto_shrink([false, false])
            .show(ui, |ui| {
                if let Some(crash) = crash {
                    status::expandable_line(
                        ui,
                        ui.make_persistent_id("worker crashed"),
                        "The compute worker stopped and was restarted",
                        Some(warn_color),
                        &[format!("Why it stopped: {crash}")],
                    );
                }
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
                            if sweep.enabled {
                                format!("{name}: {}", warning.text)
                            } else {
                                warning.text.clone()
                            }
                        })
                        .collect();
                    status::expandable_line(
                        ui,
                        ui.make_persistent_id(("warning", group.kind)),
                        &group.headline(sweep.enabled),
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
    pub fn sweep_points(&self, sweep: &SweepSettings) -> Option<(String, Vec<SweepPoint>)> {
        if !sweep.enabled {
            return None;
        }
        let spec = sweep.param.spec();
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

    /// The runs of the view: the pinned run first, then the sweep values or, without a sweep, the
    /// current run (the order of the exported columns and of the status line's warnings; the
    /// plots draw them in [`drawing_order`]).
    pub fn runs<'a>(
        &'a self,
        pinned: Option<PinnedRun<'a>>,
        sweep: &SweepSettings,
    ) -> Vec<Run<'a>> {
        let mut runs = Vec::new();
        if let Some(pinned) = pinned {
            runs.push(Run {
                name: pinned.name.to_owned(),
                analysis: pinned.analysis,
                color: pinned.color,
                ghost: true,
            });
        }
        if sweep.enabled {
            for (slot, color) in self.sweep_slots.iter().zip(RUN_COLORS) {
                if let Some(analysis) = slot.shown.as_deref() {
                    runs.push(Run {
                        name: sweep.label(slot.value),
                        analysis,
                        color,
                        ghost: false,
                    });
                }
            }
        } else if let Some(analysis) = self.current.as_deref() {
            runs.push(Run {
                name: "current".to_owned(),
                analysis,
                color: RUN_COLORS[0],
                ghost: false,
            });
        }
        runs
    }
}
