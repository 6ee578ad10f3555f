//! The spectra view: the amplitude spectra of bounce and pitch over the analysed part of the
//! record, with the road's frequencies marked.

use super::central_view::{CentralView, ViewContext, ViewInfo};
use super::run::runs_csv;
use crate::analysis::io::csv::Column;
use super::channels::symbol;
use super::layout::{in_columns, labelled_drag, plot_columns, plot_height, scale_y, scrolled_view};
use super::run::run_entries;
use crate::app::plot::axis::{max_abs, AxisKind, Scale};
use crate::app::plot::drawn::record_plot;
use crate::app::plot::helpers::{envelope, hover_label, legend_row, plot};
use crate::app::plot::road_marks::{draw_marks, mark_entries, runs_marks, spectrum_window_text};
use crate::model::half_car::Dof;
use egui::Ui;

/// The spectra view and its settings.
#[derive(Clone, Debug, PartialEq)]
pub struct SpectraView {
    /// Upper end of the frequency axis, Hz.
    pub f_max_hz: f64,
}

impl Default for SpectraView {
    fn default() -> Self {
        Self { f_max_hz: 15.0 }
    }
}

impl CentralView for SpectraView {
    const INFO: ViewInfo = ViewInfo::runs("spectra", "Spectra", "FFT amplitude spectra of bounce and pitch");

    fn csv(&self, context: &mut ViewContext<'_, '_>) -> String {
        runs_csv(context.runs, |analysis| {
            let [bounce, pitch] = &analysis.spectra;
            vec![
                Column::new("f", "Hz", bounce.f_hz.clone()),
                Column::new("zc_amplitude", "m", bounce.amplitude.clone()),
                Column::new("theta_amplitude", "rad", pitch.amplitude.clone()),
            ]
        })
    }

    /// Amplitude spectra of bounce and pitch over the analysed part of the record, with the
    /// road's frequencies marked.
    fn ui(&mut self, ui: &mut Ui, context: &mut ViewContext<'_, '_>) {
        scrolled_view(ui, Self::INFO.key, |ui| {
            let runs = context.runs;
            ui.horizontal_wrapped(|ui| {
                labelled_drag(
                    ui,
                    "Frequency axis up to",
                    &mut self.f_max_hz,
                    1.0..=500.0,
                    " Hz",
                );
            });
            if let Some(run) = runs.iter().find(|run| !run.ghost) {
                ui.label(spectrum_window_text(
                    &run.analysis.params,
                    run.analysis.spectra[0].interval_s,
                ));
            }
            let f_max = self.f_max_hz;
            let marks = runs_marks(runs, 0.0, f_max);
            let mut entries = run_entries(runs);
            entries.extend(mark_entries(&marks));
            legend_row(ui, &entries);
            let height = plot_height(ui, 2.0 / plot_columns(ui) as f32);
            let dofs = [Dof::Bounce, Dof::Pitch];
            in_columns(ui, dofs.len(), |column, index| {
                let dof = dofs[index];
                let name = format!("|{}|", symbol(dof));
                let drawn: Vec<Vec<[f64; 2]>> = runs
                    .iter()
                    .map(|run| {
                        let spectrum = &run.analysis.spectra[index];
                        envelope(&spectrum.f_hz, &spectrum.amplitude, 0.0, f_max, 0)
                    })
                    .collect();
                let scale = Scale::pick(
                    dof.unit(),
                    max_abs(drawn.iter().flatten().map(|point| &point[1])),
                );
                column.label(format!("{} amplitude spectrum", dof.label()));
                let shown = plot(("spectrum", index))
                    .height(height)
                    .x_axis_label("f (Hz)")
                    .y_axis_label(format!("{name} ({})", scale.unit()))
                    .label_formatter(hover_label(
                        "f",
                        Scale::si("Hz"),
                        name.clone(),
                        scale,
                        false,
                    ))
                    .include_x(0.0)
                    .include_y(0.0)
                    .show(column, |plot_ui| {
                        draw_marks(plot_ui, &marks, false);
                        for (run, mut points) in runs.iter().zip(drawn) {
                            scale_y(&mut points, scale);
                            plot_ui.line(run.line(run.name.clone(), points));
                        }
                    });
                record_plot(
                    column,
                    format!("spectrum {}", symbol(dof)),
                    &shown,
                    AxisKind::Decimal,
                    AxisKind::Decimal,
                );
            });
        });
    }
}
