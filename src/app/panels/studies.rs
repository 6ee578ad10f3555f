//! The paper's studies one click away: the Studies menu, and the caption that sets what the
//! paper concludes from a study beside what this model gives (its claims checked on the four
//! sweep runs, and their figures of merit).

use crate::analysis::paper::reproduction::{check_claims, ClaimCheck, StudySet};
use crate::analysis::paper::studies::{
    run_metrics, RunMetrics, Study, StudyResult, StudyView, STUDIES,
};
use crate::analysis::recompute::Analysis;
use crate::app::compute::results::Results;
use crate::app::panels::sweep::{SweepSettings, MAX_VALUES};
use crate::app::plot::helpers::format_value;
use crate::app::views::View;
use crate::Params;
use egui::{Color32, RichText, Ui};
use std::sync::Arc;

/// What the Studies menu asks the app to load.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StudyRequest {
    /// One of the nine parameter studies.
    Study(&'static Study),
    /// The 3-DOF validation benchmark (Figure 8).
    Validation,
    /// The fractional element's loops (Figure 2).
    FractionalElement,
}

impl StudyRequest {
    /// The request for a stable name (`alpha`, …, `speed`, `validation`, `hysteresis`), as the
    /// CLI's `fracride-cli study NAME` and the URL's `#study=NAME` use them.
    pub fn from_key(key: &str) -> Option<Self> {
        match key {
            VALIDATION_KEY => Some(Self::Validation),
            HYSTERESIS_KEY => Some(Self::FractionalElement),
            _ => crate::analysis::paper::studies::study(key).map(Self::Study),
        }
    }
}

/// The stable name of the validation benchmark.
const VALIDATION_KEY: &str = "validation";

/// The stable name of the fractional element's loops.
const HYSTERESIS_KEY: &str = "hysteresis";

/// Every name [`StudyRequest::from_key`] knows, in the Studies menu's order (for the note
/// about an unknown one).
pub fn study_keys() -> Vec<&'static str> {
    STUDIES
        .iter()
        .map(|study| study.key)
        .chain([VALIDATION_KEY, HYSTERESIS_KEY])
        .collect()
}

/// The Studies menu: one entry per study, then the validation and the fractional element.
pub fn menu_ui(ui: &mut Ui) -> Option<StudyRequest> {
    let mut request = None;
    ui.menu_button("Paper studies", |ui| {
        ui.label(RichText::new("Parameter studies (four values overlaid)").strong());
        for study in STUDIES {
            if ui
                .button(format!("{} ({})", study.title, study.figures))
                .on_hover_text(study.paper_says)
                .clicked()
            {
                request = Some(StudyRequest::Study(study));
            }
        }
        ui.separator();
        if ui
            .button("Validation (Fig. 8)")
            .on_hover_text("The 3-DOF benchmark: numerical inverse Laplace transform against the analytic modal solution")
            .clicked()
        {
            request = Some(StudyRequest::Validation);
        }
        if ui
            .button("Fractional element (Fig. 2)")
            .on_hover_text("Hysteresis loops of F = k y + c D^α y for varied k, c and α")
            .clicked()
        {
            request = Some(StudyRequest::FractionalElement);
        }
    });
    request
}

/// The central view that shows a study view.
pub fn view_of(study_view: StudyView) -> View {
    match study_view {
        StudyView::BodyResponse | StudyView::AxleResponse => View::Time,
        StudyView::PhaseDiagrams => View::Phase,
        StudyView::Comfort => View::Comfort,
        StudyView::Spectra => View::Spectra,
        StudyView::Frf => View::Frf,
    }
}

/// The button text of a study view.
fn view_name(study_view: StudyView) -> &'static str {
    match study_view {
        StudyView::BodyResponse => "Bounce and pitch",
        StudyView::PhaseDiagrams => "Phase diagrams",
        StudyView::Comfort => "a_v and its maximum",
        StudyView::AxleResponse => "Axles (time view, lower rows)",
        StudyView::Spectra => "FFT spectra",
        StudyView::Frf => "FRF and natural frequencies",
    }
}

/// The model's side of the caption, computed once from four finished runs.
#[derive(Clone, Debug)]
struct Findings {
    /// The parameter sets the findings were computed for.
    targets: Vec<Params>,
    /// The study's claims checked, or why they could not be.
    checks: Result<Vec<ClaimCheck>, String>,
    /// The figures of merit per run.
    metrics: Vec<RunMetrics>,
}

/// A loaded study and its caption.
#[derive(Clone, Debug)]
pub struct LoadedStudy {
    /// Which study.
    pub study: &'static Study,
    findings: Option<Findings>,
}

/// The default case with the rear-input model of `params`: a loaded study's findings compare
/// against its natural frequencies.
pub fn baseline(params: &Params) -> Params {
    Params {
        rear_input: params.rear_input,
        ..Params::default()
    }
}

impl LoadedStudy {
    /// A study just loaded (its findings come once its four runs are computed).
    pub fn new(study: &'static Study) -> Self {
        Self {
            study,
            findings: None,
        }
    }

    /// Whether the caption holds the findings for `targets`.
    pub fn is_current(&self, targets: &[Params]) -> bool {
        self.findings
            .as_ref()
            .is_some_and(|findings| findings.targets == targets)
    }

    /// Keeps the caption in step with the sweep: returns `false` once the sweep is no longer
    /// the study's (the study is then dropped), and computes the findings once all four runs
    /// show the current parameters (once per parameter change, not every frame).
    pub fn keep_in_step(
        &mut self,
        sweep: &SweepSettings,
        params: &Params,
        results: &mut Results,
    ) -> bool {
        if !sweep.enabled || sweep.param != self.study.swept[0] || sweep.count != MAX_VALUES {
            return false;
        }
        let targets = sweep.targets(params);
        if self.is_current(&targets) {
            return true;
        }
        // Shared handles, so that the cache below may compute the default case meanwhile.
        let runs: Vec<Arc<Analysis>> = results
            .sweep_runs()
            .zip(&targets)
            .filter_map(|((_, shown), target)| {
                shown.filter(|analysis| analysis.params == *target).cloned()
            })
            .collect();
        if runs.len() == targets.len() {
            let runs: Vec<&Analysis> = runs.iter().map(Arc::as_ref).collect();
            // The app has the baseline computed while a study is loaded.
            let Some(default) = results.engine.cached(&baseline(params)) else {
                return true;
            };
            let default = match &default {
                Ok(analysis) => Ok(analysis.as_ref()),
                Err(error) => Err(error.clone()),
            };
            self.update(targets, &runs, default);
        }
        true
    }

    /// Computes the findings from the four runs (in the order of `targets`) and the default
    /// case's analysis (for the natural frequencies); `default` is `Err` with its message if
    /// that analysis failed.
    fn update(
        &mut self,
        targets: Vec<Params>,
        runs: &[&Analysis],
        default: Result<&Analysis, String>,
    ) {
        let metrics: Vec<RunMetrics> = runs
            .iter()
            .zip(&targets)
            .map(|(analysis, target)| run_metrics(analysis, target.get(self.study.swept[0])))
            .collect();
        let checks = default.map(|default| {
            let result = StudyResult {
                study: self.study,
                rear_input: default.params.rear_input,
                runs: runs.iter().map(|&analysis| analysis.clone()).collect(),
                metrics: metrics.clone(),
            };
            let set = StudySet::from_results(default.params.rear_input, [result], default);
            check_claims(&set)
        });
        self.findings = Some(Findings {
            targets,
            checks,
            metrics,
        });
    }

    /// The caption: the paper's conclusion beside this model's, the paper's views as buttons
    /// (which set `view`), and the figures of merit per value. `edited` says whether the
    /// parameters differ from the study's, `stale` whether the findings shown are for earlier
    /// parameters (the runs for the current ones are not all in yet, or failed).
    pub fn ui(&self, ui: &mut Ui, view: &mut View, edited: bool, stale: bool) {
        let study = self.study;
        egui::CollapsingHeader::new(
            RichText::new(format!(
                "Study: {} ({}), {} = {}",
                study.title,
                study.figures,
                study.swept_label(),
                study
                    .values
                    .iter()
                    .map(|&v| format_value(v))
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
            .strong(),
        )
        .id_salt("study caption")
        .default_open(true)
        .show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                ui.label("The paper's views:");
                for &study_view in study.views {
                    let target = view_of(study_view);
                    if ui
                        .selectable_label(*view == target, view_name(study_view))
                        .clicked()
                    {
                        *view = target;
                    }
                }
            });
            if edited {
                ui.label(
                    RichText::new(
                        "Parameters edited since the study was loaded: the checks below use the \
                         current values.",
                    )
                    .color(ui.visuals().warn_fg_color),
                );
            }
            if stale && self.findings.is_some() {
                ui.label(
                    RichText::new(
                        "The figures below are for the previous parameters until all four runs \
                         of the current ones are computed (see the status line).",
                    )
                    .color(ui.visuals().warn_fg_color),
                );
            }
            egui::ScrollArea::vertical()
                .id_salt("study caption scroll")
                .max_height((ui.available_height() * 0.3).max(120.0))
                .show(ui, |ui| {
                    ui.columns(2, |columns| {
                        // Left-aligned, not justified: the columns' default layout stretches
                        // the words of wrapped text across the width.
                        let layout = egui::Layout::top_down(egui::Align::LEFT);
                        if let [left, right] = columns {
                            left.with_layout(layout, |ui| self.paper_column(ui));
                            right.with_layout(layout, |ui| self.model_column(ui));
                        }
                    });
                });
        });
    }

    /// What the paper says, and the figures of merit once computed.
    fn paper_column(&self, ui: &mut Ui) {
        ui.label(RichText::new("The paper:").strong());
        ui.label(self.study.paper_says);
        match &self.findings {
            Some(findings) => metrics_table(ui, self.study, &findings.metrics),
            None => {
                ui.label("Computing the four runs…");
            }
        }
    }

    /// The claims checked on this model: verdict, the paper's statement, the model's figures
    /// and why.
    fn model_column(&self, ui: &mut Ui) {
        let good = Color32::from_rgb(0, 140, 70);
        let bad = ui.visuals().error_fg_color;
        ui.label(RichText::new("This model:").strong());
        match self.findings.as_ref().map(|findings| &findings.checks) {
            None => {
                ui.label("Waiting for the four runs…");
            }
            Some(Err(error)) => {
                ui.colored_label(bad, format!("The claims could not be checked: {error}"));
            }
            Some(Ok(checks)) => {
                for check in checks {
                    let (verdict, color) = if check.holds {
                        ("holds", good)
                    } else {
                        ("does not hold", bad)
                    };
                    ui.horizontal_wrapped(|ui| {
                        ui.label(RichText::new(verdict).strong().color(color));
                        ui.label(check.paper);
                    });
                    ui.label(format!("Model: {}.", check.model));
                    ui.label(RichText::new(check.why).small());
                    ui.add_space(4.0);
                }
            }
        }
    }
}

/// The figures of merit per swept value: a heading row of symbols, one of units, then one row
/// per value (narrow enough for half the central panel). The excitation frequency is listed only
/// where it changes (the speed and wavelength studies).
fn metrics_table(ui: &mut Ui, study: &Study, metrics: &[RunMetrics]) {
    let first_hz = metrics.first().map_or(0.0, |run| run.excitation_hz);
    let show_hz = metrics
        .iter()
        .any(|run| (run.excitation_hz - first_hz).abs() > 1e-9);
    let swept: Vec<&str> = study.swept.iter().map(|id| id.spec().symbol).collect();
    let unit = study.swept[0].spec().unit;
    let mut columns = vec![(
        swept.join(" = "),
        if unit.is_empty() {
            String::new()
        } else {
            format!("({unit})")
        },
    )];
    if show_hz {
        columns.push(("v/l".to_owned(), "(Hz)".to_owned()));
    }
    for (symbol, unit) in [
        ("steady zc", "(mm)"),
        ("steady θ", "(mrad)"),
        ("zc settles", "(s)"),
        ("max a_v", "(m/s²)"),
    ] {
        columns.push((symbol.to_owned(), unit.to_owned()));
    }
    ui.add_space(4.0);
    ui.label(
        RichText::new(
            "Steady amplitudes exact from the FRF; settling: last time outside 5 % of the steady \
             response; a_v: maximum of the running RMS.",
        )
        .small(),
    );
    egui::Grid::new("study metrics")
        .striped(true)
        .show(ui, |ui| {
            for (symbol, _) in &columns {
                ui.label(RichText::new(symbol.as_str()).strong());
            }
            ui.end_row();
            for (_, unit) in &columns {
                ui.label(RichText::new(unit.as_str()).strong());
            }
            ui.end_row();
            for run in metrics {
                ui.label(format_value(run.value));
                if show_hz {
                    ui.label(format!("{:.2}", run.excitation_hz));
                }
                ui.label(format_value(run.steady_amplitude[0] * 1e3));
                ui.label(format_value(run.steady_amplitude[1] * 1e3));
                ui.label(format!("{:.1}", run.settling_s[0]));
                ui.label(format_value(run.max_av_mps2));
                ui.end_row();
            }
        });
}
