//! The paper's validation benchmark (§3.5, Figure 8): the 3-DOF free vibration through the same
//! numerical inverse Laplace transform as the half car, against its analytic modal solution.

use super::layout::scrolled_view;
use super::central_view::{CentralView, ViewContext, ViewInfo};
use crate::analysis::crosscheck::benchmark::BenchmarkResult;
use crate::analysis::explore::GridJob;
use crate::analysis::io::csv::{self, Csv};
use crate::app::compute::grid_store::GridStore;
use crate::app::plot::axis::{max_abs, AxisKind, Scale};
use crate::app::plot::drawn::record_plot;
use crate::app::plot::helpers::{
    envelope, hover_label, legend_row, plot, LegendEntry, Swatch, RUN_COLORS,
};
use egui::{RichText, Ui};
use egui_plot::{Line, MarkerShape, Points};

/// The benchmark's window, s (as in the paper's Figure 8).
const T_END_S: f64 = 50.0;
/// Its sampling interval, s.
const DT_S: f64 = 0.01;
/// Every how many samples the exact solution gets a marker (0.25 s apart).
const MARKER_STRIDE: usize = 25;

/// The benchmark's view; the benchmark itself (about 5 ms) is computed by the compute
/// worker the first time the view is shown.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ValidationView;

/// The benchmark's job.
const JOB: GridJob = GridJob::Benchmark {
    t_end_s: T_END_S,
    dt_s: DT_S,
};

/// The benchmark from the worker's values, once they have all arrived.
fn benchmark_result(grids: &mut GridStore) -> Option<BenchmarkResult> {
    grids.want(&JOB);
    let values = grids.get(&JOB)?;
    let count = JOB.count();
    let mut result = BenchmarkResult {
        t_s: Vec::with_capacity(count),
        numerical: Default::default(),
        exact: Default::default(),
        max_error: 0.0,
    };
    for index in 0..count {
        let point: Vec<f64> = values.point(index)?.iter().copied().collect::<Option<_>>()?;
        result.t_s.push(point[0]);
        for coordinate in 0..3 {
            let (numerical, exact) = (point[1 + coordinate], point[4 + coordinate]);
            result.numerical[coordinate].push(numerical);
            result.exact[coordinate].push(exact);
            result.max_error = result.max_error.max((numerical - exact).abs());
        }
    }
    Some(result)
}

impl CentralView for ValidationView {
    const INFO: ViewInfo = ViewInfo::standalone(
        "validation",
        "Validation",
        "The 3-DOF benchmark (paper Figure 8) against its analytic solution",
    );

    /// The samples of both solutions, as the view draws them.
    fn csv(&self, context: &mut ViewContext<'_, '_>) -> String {
        benchmark_result(context.grids)
            .map(|result| Csv(&csv::benchmark_columns(&result)).to_string())
            .unwrap_or_default()
    }

    /// The three coordinates, numerical (lines) against exact (markers), and the maximum error
    /// (the benchmark stands on its own: no run is drawn).
    fn ui(&mut self, ui: &mut Ui, context: &mut ViewContext<'_, '_>) {
        scrolled_view(ui, Self::INFO.key, |ui| {
            let Some(result) = benchmark_result(context.grids) else {
                ui.label("The benchmark is being computed…");
                return;
            };
            let result = &result;
            ui.label(
                "Free vibration of M x'' + K x = 0 with M = diag(1, 1, 2), K = [[2, −1, 0], [−1, 2, −1], \
                 [0, −1, 1]], x(0) = (1, 0, 0) m, x'(0) = 0: the numerical inverse Laplace transform the \
                 half car uses, against the analytic modal sum.",
            );
            ui.label(
                RichText::new(format!(
                    "max |x − x_exact| = {:.1e} m over 0–{} s (Δt = {} s, all three coordinates)",
                    result.max_error, T_END_S, DT_S
                ))
                .strong(),
            );
            let height = ((ui.available_height() - 3.0 * 22.0) / 3.0).max(130.0);
            for (index, (numerical, exact)) in result.numerical.iter().zip(&result.exact).enumerate() {
                let name = format!("x{}", index + 1);
                let color = RUN_COLORS[index];
                ui.label(format!("Coordinate {name}"));
                legend_row(
                    ui,
                    &[
                        LegendEntry::line(format!("{name} numerical (inverse Laplace)"), color),
                        LegendEntry {
                            name: format!("{name} exact (modal sum)"),
                            swatch: Swatch::Marker(marker_color(color)),
                        },
                    ],
                );
                let scale = Scale::pick("m", max_abs(numerical.iter().chain(exact)));
                let shown = plot(("validation", index))
                    .height(height)
                    .x_axis_label("t (s)")
                    .y_axis_label(format!("{name} ({})", scale.unit()))
                    .label_formatter(hover_label("t", Scale::si("s"), name.clone(), scale, false))
                    .show(ui, |plot_ui| {
                        plot_ui.line(
                            Line::new(
                                format!("{name} numerical (inverse Laplace)"),
                                envelope(&result.t_s, numerical, 0.0, T_END_S, 0)
                                    .into_iter()
                                    .map(|[t, x]| [t, scale.apply(x)])
                                    .collect::<Vec<_>>(),
                            )
                            .color(color)
                            .width(1.6),
                        );
                        let markers: Vec<[f64; 2]> = result
                            .t_s
                            .iter()
                            .zip(exact)
                            .step_by(MARKER_STRIDE)
                            .map(|(&t, &x)| [t, scale.apply(x)])
                            .collect();
                        plot_ui.points(
                            Points::new(format!("{name} exact (modal sum)"), markers)
                                .shape(MarkerShape::Circle)
                                .radius(2.0)
                                .filled(false)
                                .color(marker_color(color)),
                        );
                    });
                record_plot(
                    ui,
                    format!("validation {name}"),
                    &shown,
                    AxisKind::Decimal,
                    AxisKind::Decimal,
                );
            }
        });
    }
}

/// The exact solution's marker colour: the coordinate's colour, darker, so that the markers
/// stay visible on top of the line they coincide with.
fn marker_color(color: egui::Color32) -> egui::Color32 {
    egui::Color32::from_rgb(color.r() / 2, color.g() / 2, color.b() / 2)
}
