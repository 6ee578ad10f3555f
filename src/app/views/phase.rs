//! The phase view: each degree of freedom's velocity against its displacement, with the
//! state at the shared time cursor marked.

use super::central_view::{CentralView, ViewContext, ViewInfo};
use super::run::runs_csv;
use super::time::time_columns;
use super::channels::{channel_name, first_sample, symbol};
use super::layout::{in_columns, labelled_drag, plot_height};
use super::run::{run_entries, Run};
use crate::analysis::recompute::Analysis;
use crate::app::car::playback::{sample_at, CURSOR_COLOR, CURSOR_NAME};
use crate::app::plot::axis::{max_abs, AxisKind, Scale};
use crate::app::plot::drawn::record_plot;
use crate::app::plot::helpers::{
    hover_label, legend_row, plot, thinned_pairs, with_unit, LegendEntry, Swatch,
};
use crate::model::half_car::Dof;
use crate::Derivative;
use egui::Ui;
use egui_plot::{MarkerShape, Points};

/// The phase view and its settings.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PhaseView {
    /// Start of the plotted interval, s (0: the whole record, transient included).
    pub from_s: f64,
}

/// The first sample the phase portrait of `dof` draws for `run`.
fn phase_start(run: &Run<'_>, dof: Dof, from_s: f64) -> usize {
    run.analysis
        .response
        .t_s
        .partition_point(|&t| t < from_s)
        .max(first_sample(run.analysis, dof, Derivative::Velocity))
        .max(first_sample(run.analysis, dof, Derivative::Displacement))
}

impl CentralView for PhaseView {
    const INFO: ViewInfo = ViewInfo::runs(
        "phase",
        "Phase",
        "Phase portraits: each coordinate's velocity against its displacement",
    );

    fn csv(&self, context: &mut ViewContext<'_, '_>) -> String {
        runs_csv(context.runs, time_columns)
    }

    /// Displacement against velocity for each degree of freedom, with a marker at the state of
    /// the shared time cursor.
    fn ui(&mut self, ui: &mut Ui, context: &mut ViewContext<'_, '_>) {
        let runs = context.runs;
        let cursor = &mut *context.cursor;
        ui.horizontal_wrapped(|ui| {
            labelled_drag(ui, "Plot from t =", &mut self.from_s, 0.0..=3600.0, " s");
            ui.label("(raise it to see the steady-state orbit without the transient)");
        });
        let dofs = Dof::ALL;
        let scales = dofs.map(|dof| axis_scales(runs, dof, self.from_s));
        if let Some(run) = runs.iter().find(|run| !run.ghost) {
            ui.label(cursor_state_label(run.analysis, cursor.time_s, &scales));
        }
        let mut entries = run_entries(runs);
        entries.push(LegendEntry {
            name: format!("{CURSOR_NAME} (state at t)"),
            swatch: Swatch::Marker(CURSOR_COLOR),
        });
        legend_row(ui, &entries);
        let height = plot_height(ui, 2.0);
        egui::ScrollArea::vertical().id_salt("phase").show(ui, |ui| {
            in_columns(ui, dofs.len(), |column, index| {
                let dof = dofs[index];
                let x_name = channel_name(dof, Derivative::Displacement);
                let y_name = channel_name(dof, Derivative::Velocity);
                let [x_scale, y_scale] = scales[index];
                column.label(format!("{}: {y_name} against {x_name}", dof.label()));
                let shown = plot(("phase", dof as usize))
                    .height(height)
                    .x_axis_label(format!("{x_name} ({})", x_scale.unit()))
                    .y_axis_label(format!("{y_name} ({})", y_scale.unit()))
                    .label_formatter(hover_label(
                        symbol(dof),
                        x_scale,
                        y_name.clone(),
                        y_scale,
                        false,
                    ))
                    .show(column, |plot_ui| {
                        for run in runs {
                            let response = &run.analysis.response;
                            let points: Vec<[f64; 2]> = thinned_pairs(
                                response.series(dof, Derivative::Displacement),
                                response.series(dof, Derivative::Velocity),
                                phase_start(run, dof, self.from_s)..response.t_s.len(),
                            )
                            .into_iter()
                            .map(|[x, v]| [x_scale.apply(x), y_scale.apply(v)])
                            .collect();
                            plot_ui.line(run.line(run.name.clone(), points));
                        }
                        for run in runs.iter().filter(|run| !run.ghost) {
                            let response = &run.analysis.response;
                            let state = sample_at(
                                response,
                                response.series(dof, Derivative::Displacement),
                                cursor.time_s,
                            )
                            .zip(sample_at(
                                response,
                                response.series(dof, Derivative::Velocity),
                                cursor.time_s,
                            ));
                            if let Some((x, v)) = state {
                                plot_ui.points(
                                    Points::new(
                                        CURSOR_NAME,
                                        vec![[x_scale.apply(x), y_scale.apply(v)]],
                                    )
                                    .shape(MarkerShape::Circle)
                                    .radius(5.0)
                                    .filled(true)
                                    .color(CURSOR_COLOR),
                                );
                            }
                        }
                    });
                record_plot(
                    column,
                    format!("phase {}", symbol(dof)),
                    &shown,
                    AxisKind::Decimal,
                    AxisKind::Decimal,
                );
            });
        });
    }
}

/// The display scales of the displacement and velocity axes of `dof`'s portrait: what every
/// run draws from its first drawn sample on.
fn axis_scales(runs: &[Run<'_>], dof: Dof, from_s: f64) -> [Scale; 2] {
    [Derivative::Displacement, Derivative::Velocity].map(|derivative| {
        let largest = runs
            .iter()
            .map(|run| {
                let series = run.analysis.response.series(dof, derivative);
                max_abs(series.get(phase_start(run, dof, from_s)..).unwrap_or(&[]))
            })
            .fold(0.0, f64::max);
        Scale::pick(derivative.unit(dof), largest)
    })
}

/// The state of the first run at the cursor, for the phase view's caption, in the units of
/// the portraits' axes (`scales`, per degree of freedom in `Dof::ALL`'s order).
fn cursor_state_label(analysis: &Analysis, time_s: f64, scales: &[[Scale; 2]; 4]) -> String {
    let response = &analysis.response;
    let parts: Vec<String> = Dof::ALL
        .into_iter()
        .zip(scales)
        .filter_map(|(dof, [x_scale, v_scale])| {
            let x = sample_at(
                response,
                response.series(dof, Derivative::Displacement),
                time_s,
            )?;
            let v = sample_at(response, response.series(dof, Derivative::Velocity), time_s)?;
            Some(format!(
                "{} = {}, {} = {}",
                channel_name(dof, Derivative::Displacement),
                with_unit(x_scale.apply(x), &x_scale.unit()),
                channel_name(dof, Derivative::Velocity),
                with_unit(v_scale.apply(v), &v_scale.unit()),
            ))
        })
        .collect();
    format!(
        "Markers at the time cursor t = {:.2} s: {}",
        time_s,
        parts.join("; ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::recompute::Analyzer;
    use crate::app::plot::helpers::format_value;

    #[test]
    fn the_markers_caption_uses_the_axes_units() {
        let analysis = Analyzer::new()
            .analyze(&crate::Params::default())
            .expect("the default car");
        let scales = [
            [Scale::pick("m", 0.005), Scale::pick("m/s", 0.05)],
            [Scale::pick("rad", 0.005), Scale::pick("rad/s", 0.05)],
            [Scale::pick("m", 0.005), Scale::pick("m/s", 0.05)],
            [Scale::pick("m", 0.005), Scale::pick("m/s", 0.05)],
        ];
        let caption = cursor_state_label(&analysis, 1.0, &scales);
        let response = &analysis.response;
        let zc = sample_at(
            response,
            response.series(Dof::Bounce, Derivative::Displacement),
            1.0,
        )
        .expect("sampled");
        assert!(
            caption.contains(&format!("zc = {} mm,", format_value(1e3 * zc))),
            "{caption}"
        );
        assert!(caption.contains(" mrad,") && caption.contains(" mrad/s"), "{caption}");
        assert!(!caption.contains(" m,") && !caption.contains(" rad,"), "{caption}");
    }
}
