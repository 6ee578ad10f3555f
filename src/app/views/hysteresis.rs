//! The fractional Kelvin element on its own (paper §2.2, Figure 2): the steady force–
//! displacement loop of `F = k y + c D^α y` under `y = Y sin ωt`, with its own k, c, α; and
//! the paper's Figure 2: the loops for varied k, c and α with their energies.

use super::central_view::{CentralView, ViewContext, ViewInfo};
use super::layout::{plot_columns, scrolled_view, show_table};
use super::run::run_tag;
use crate::analysis::damping::hysteresis::{HysteresisLoop, FIGURE_2_CASES};
use crate::analysis::explore::{loop_of, GridJob};
use crate::analysis::io::csv::{Column, Csv};
use crate::app::compute::grid_store::GridStore;
use crate::app::plot::axis::{max_abs, AxisKind, Scale};
use crate::app::plot::drawn::record_plot;
use crate::app::plot::helpers::{
    format_value, hover_label, legend_row, plot, LegendEntry, RUN_COLORS,
};
use egui::{RichText, Slider, Ui};
use egui_plot::Line;

/// The element and its excitation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HysteresisSettings {
    /// Spring stiffness k, N/m.
    pub k_n_per_m: f64,
    /// Damping coefficient c, N·s^α/m.
    pub c: f64,
    /// Fractional order α.
    pub order: f64,
    /// Excitation frequency, Hz.
    pub freq_hz: f64,
    /// Displacement amplitude Y, m.
    pub amplitude_m: f64,
    /// Overlay the loops of α = 0.25, 0.5, 0.75, 1 (paper Figure 2c).
    pub compare_orders: bool,
}

impl Default for HysteresisSettings {
    /// The front suspension of Table 1 (k2, h2, α) at 1 Hz and 5 cm.
    fn default() -> Self {
        Self {
            k_n_per_m: 22741.0,
            c: 3800.0,
            order: 0.5,
            freq_hz: 1.0,
            amplitude_m: 0.05,
            compare_orders: false,
        }
    }
}

/// The orders of the comparison, as in the paper's Figure 2c.
const COMPARED_ORDERS: [f64; 4] = [0.25, 0.5, 0.75, 1.0];

/// One computed loop and its legend name.
#[derive(Clone, Debug, PartialEq)]
struct NamedLoop {
    name: String,
    /// The loop, or why there is none (yet).
    result: Result<HysteresisLoop, String>,
}

/// The view's settings. Its loops (each a Grünwald–Letnikov sum over ten cycles) come from
/// the compute worker.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct HysteresisView {
    /// What the user set.
    pub settings: HysteresisSettings,
    /// Show the paper's Figure 2 (varied k, c and α) instead of the element set by hand.
    pub figure_2: bool,
}

/// The loops of `elements` (k, c, α each) under one excitation from the compute worker: each
/// `Ok` once it has arrived, else why there is none yet.
fn worker_loops(
    grids: &mut GridStore,
    elements: Vec<[f64; 3]>,
    freq_hz: f64,
    amplitude_m: f64,
) -> Vec<Result<HysteresisLoop, String>> {
    let job = GridJob::Loops {
        elements,
        freq_hz,
        amplitude_m,
    };
    grids.want(&job);
    let values = grids.get(&job);
    (0..job.count())
        .map(|index| {
            let values = values.ok_or_else(|| "being computed…".to_owned())?;
            if let Some(why) = values.gap(index) {
                return Err(why.to_owned());
            }
            values
                .point(index)
                .and_then(loop_of)
                .ok_or_else(|| "being computed…".to_owned())
        })
        .collect()
}

/// One loop of Figure 2: which quantity it varies, the element, and the loop.
#[derive(Clone, Debug, PartialEq)]
struct Figure2Loop {
    /// `k`, `c` or `alpha`.
    varied: &'static str,
    k: f64,
    c: f64,
    order: f64,
    result: Result<HysteresisLoop, String>,
}

impl Figure2Loop {
    /// The legend name: the varied quantity's value with its unit.
    fn name(&self) -> String {
        match self.varied {
            "k" => format!("k = {} N/m", format_value(self.k)),
            "c" => format!("c = {} N·s^α/m", format_value(self.c)),
            _ => format!("α = {}", format_value(self.order)),
        }
    }
}

/// Figure 2's excitation: frequency, Hz, and amplitude, m.
const FIGURE_2_FREQ_HZ: f64 = 1.0;
const FIGURE_2_AMPLITUDE_M: f64 = 0.01;

/// The three panels of Figure 2: the varied quantity's key and the panel title.
const FIGURE_2_PANELS: [(&str, &str); 3] = [
    ("k", "(a) varied stiffness k"),
    ("c", "(b) varied damping c"),
    ("alpha", "(c) varied order α"),
];

impl CentralView for HysteresisView {
    const INFO: ViewInfo = ViewInfo {
        mode_label: "The element's loop",
        ..ViewInfo::standalone(
            "hysteresis",
            "Hysteresis",
            "The fractional Kelvin element's force–displacement loop",
        )
    };

    /// The loops the view draws: `y` and `force` for each (suffixed `@name` when there are
    /// several).
    fn csv(&self, context: &mut ViewContext<'_, '_>) -> String {
        let named: Vec<(String, HysteresisLoop)> = if self.figure_2 {
            figure_2_loops(context.grids)
                .into_iter()
                .filter_map(|case| Some((case.name(), case.result.ok()?)))
                .collect()
        } else {
            self.loops(context.grids)
                .into_iter()
                .filter_map(|named| Some((named.name, named.result.ok()?)))
                .collect()
        };
        let several = named.len() > 1;
        let mut columns = Vec::new();
        for (name, found) in named {
            for column in [
                Column::new("y", "m", found.displacement),
                Column::new("force", "N", found.force),
            ] {
                columns.push(if several {
                    column.of_run(&run_tag(&name))
                } else {
                    column
                });
            }
        }
        Csv(&columns).to_string()
    }

    /// The Figure 2 switch, then Figure 2 or the element set by hand (the element stands on
    /// its own: no run is drawn).
    fn ui(&mut self, ui: &mut Ui, context: &mut ViewContext<'_, '_>) {
        scrolled_view(ui, Self::INFO.key, |ui| {
            ui.checkbox(
                &mut self.figure_2,
                "The paper's Figure 2: loops for varied k, c and α",
            );
            if self.figure_2 {
                figure_2_ui(ui, context.grids);
            } else {
                self.single_ui(ui, context.grids);
            }
        });
    }
}

impl HysteresisView {
    /// The loops of the element set by hand (one per compared order).
    fn loops(&self, grids: &mut GridStore) -> Vec<NamedLoop> {
        let settings = self.settings;
        let orders: Vec<f64> = if settings.compare_orders {
            COMPARED_ORDERS.to_vec()
        } else {
            vec![settings.order]
        };
        let elements = orders
            .iter()
            .map(|&order| [settings.k_n_per_m, settings.c, order])
            .collect();
        let results = worker_loops(grids, elements, settings.freq_hz, settings.amplitude_m);
        orders
            .iter()
            .zip(results)
            .map(|(&order, result)| NamedLoop {
                name: format!("α = {}", format_value(order)),
                result,
            })
            .collect()
    }
}

/// The twelve loops of Figure 2.
fn figure_2_loops(grids: &mut GridStore) -> Vec<Figure2Loop> {
    let elements = FIGURE_2_CASES
        .iter()
        .map(|&(_, k, c, order)| [k, c, order])
        .collect();
    let results = worker_loops(grids, elements, FIGURE_2_FREQ_HZ, FIGURE_2_AMPLITUDE_M);
    FIGURE_2_CASES
        .iter()
        .zip(results)
        .map(|(&(varied, k, c, order), result)| Figure2Loop {
            varied,
            k,
            c,
            order,
            result,
        })
        .collect()
}

/// The three panels of Figure 2 and the table of loop energies against the closed form.
fn figure_2_ui(ui: &mut Ui, grids: &mut GridStore) {
    let loops = figure_2_loops(grids);
    ui.label(format!(
            "F = k y + c D^α y under y = Y sin(2πf t), f = {} Hz, Y = {} m; k = 1000 N/m, c = 100 N·s^α/m and α = 0.5 unless varied (the paper prints no values for its Figure 2).",
            format_value(FIGURE_2_FREQ_HZ),
            format_value(FIGURE_2_AMPLITUDE_M)
        ));
    // Room below the plots for the table's 13 rows.
    let height = (ui.available_height() - 340.0).max(180.0);
    let panel = |column: &mut Ui, (varied, title): (&str, &str)| {
        column.label(title);
        let curves: Vec<(String, Vec<[f64; 2]>, egui::Color32)> = loops
            .iter()
            .filter(|case| case.varied == varied)
            .zip(RUN_COLORS)
            .filter_map(|(case, color)| {
                let found = case.result.as_ref().ok()?;
                Some((case.name(), found.points(), color))
            })
            .collect();
        loop_plot(column, ("figure 2", varied), &curves, height);
    };
    // Three panels side by side, or stacked on a phone.
    if plot_columns(ui) == 1 {
        for item in FIGURE_2_PANELS {
            panel(ui, item);
        }
    } else {
        ui.columns(3, |columns| {
            for (column, item) in columns.iter_mut().zip(FIGURE_2_PANELS) {
                panel(column, item);
            }
        });
    }
    let title =
        "Energy dissipated per cycle: loop area against the closed form π c ω^α sin(απ/2) Y²";
    ui.label(RichText::new(title).strong());
    let grid = egui::Grid::new("figure 2 energies").striped(true);
    show_table(ui, "figure 2 energies", grid, |ui| {
        for heading in [
            "k (N/m)",
            "c (N·s^α/m)",
            "α",
            "loop area (J)",
            "closed form (J)",
            "relative difference",
        ] {
            ui.label(RichText::new(heading).strong());
        }
        ui.end_row();
        for case in loops.iter() {
            ui.label(format_value(case.k));
            ui.label(format_value(case.c));
            ui.label(format_value(case.order));
            match &case.result {
                Ok(found) => {
                    ui.label(format_value(found.energy_j));
                    ui.label(format_value(found.energy_closed_form_j));
                    ui.label(format!(
                        "{:.1e}",
                        (found.energy_j - found.energy_closed_form_j).abs()
                            / found.energy_closed_form_j.abs()
                    ));
                }
                Err(why) => {
                    ui.label(why);
                }
            }
            ui.end_row();
        }
    });
}

impl HysteresisView {
    /// Controls, the loop plot and the loop energies of the element set by hand.
    fn single_ui(&mut self, ui: &mut Ui, grids: &mut GridStore) {
        ui.label(
            "F = k y + c D^α y under y = Y sin(2πf t), computed from rest with the Grünwald–Letnikov \
             derivative (as the paper does); the last of ten cycles is drawn.",
        );
        let settings = &mut self.settings;
        // Two rows: a slider with its number and label is too wide to wrap as one item. Every
        // number has fixed decimals: egui's automatic ones follow the screen's pixel ratio, so
        // the same value read "2.0" on one screen and "2.00" on another.
        ui.horizontal(|ui| {
            ui.add(
                Slider::new(&mut settings.k_n_per_m, 0.0..=100_000.0)
                    .suffix(" N/m")
                    .fixed_decimals(0)
                    .text("Stiffness k"),
            )
            .on_hover_text("Spring stiffness of the element");
            ui.add(
                Slider::new(&mut settings.c, 0.0..=20_000.0)
                    .suffix(" N·s^α/m")
                    .fixed_decimals(0)
                    .text("Damping c"),
            )
            .on_hover_text("Coefficient of the fractional damper");
            ui.add_enabled(
                !settings.compare_orders,
                Slider::new(&mut settings.order, 0.05..=1.0)
                    .fixed_decimals(2)
                    .text("Order α"),
            )
            .on_hover_text("Fractional order; α = 1 is a viscous damper");
        });
        ui.horizontal(|ui| {
            ui.add(
                Slider::new(&mut settings.freq_hz, 0.1..=20.0)
                    .logarithmic(true)
                    .suffix(" Hz")
                    .fixed_decimals(2)
                    .text("Frequency f"),
            )
            .on_hover_text("Frequency of the imposed displacement");
            ui.add(
                Slider::new(&mut settings.amplitude_m, 0.001..=0.2)
                    .logarithmic(true)
                    .suffix(" m")
                    .fixed_decimals(3)
                    .text("Amplitude Y"),
            )
            .on_hover_text("Amplitude of the imposed displacement");
            ui.checkbox(
                &mut settings.compare_orders,
                "Compare α = 0.25, 0.5, 0.75, 1",
            );
        });
        let loops = self.loops(grids);
        for (named, color) in loops.iter().zip(RUN_COLORS.iter().cycle()) {
            let text = match &named.result {
                Ok(found) => format!(
                    "{}: energy per cycle (loop area) = {} J (closed form π c ω^α sin(απ/2) Y² = {} J)",
                    named.name,
                    format_value(found.energy_j),
                    format_value(found.energy_closed_form_j)
                ),
                Err(error) => format!("{}: {error}", named.name),
            };
            ui.label(RichText::new(text).color(*color));
        }
        let curves: Vec<(String, Vec<[f64; 2]>, egui::Color32)> = loops
            .iter()
            .zip(RUN_COLORS.iter().cycle())
            .filter_map(|(named, color)| {
                let found = named.result.as_ref().ok()?;
                Some((named.name.clone(), found.points(), *color))
            })
            .collect();
        let height = (ui.available_height() - 30.0).max(200.0);
        loop_plot(ui, "hysteresis", &curves, height);
    }
}

/// Force against displacement of the named loops, with a legend row above and both axes in a
/// unit that suits the loops' size.
fn loop_plot(
    ui: &mut Ui,
    id_salt: impl egui::AsIdSalt,
    curves: &[(String, Vec<[f64; 2]>, egui::Color32)],
    height: f32,
) {
    let entries: Vec<LegendEntry> = curves
        .iter()
        .map(|(name, _, color)| LegendEntry::line(name.clone(), *color))
        .collect();
    legend_row(ui, &entries);
    let points = || curves.iter().flat_map(|(_, points, _)| points.iter());
    let y_scale = Scale::pick("m", max_abs(points().map(|p| &p[0])));
    let f_scale = Scale::pick("N", max_abs(points().map(|p| &p[1])));
    let name = format!("{id_salt:?}");
    let shown = plot(id_salt)
        .height(height)
        .x_axis_label(format!("y ({})", y_scale.unit()))
        .y_axis_label(format!("F ({})", f_scale.unit()))
        .label_formatter(hover_label("y", y_scale, "F".to_owned(), f_scale, false))
        .show(ui, |plot_ui| {
            for (name, points, color) in curves {
                let scaled: Vec<[f64; 2]> = points
                    .iter()
                    .map(|&[y, f]| [y_scale.apply(y), f_scale.apply(f)])
                    .collect();
                plot_ui.line(Line::new(name.clone(), scaled).color(*color).width(1.6));
            }
        });
    record_plot(ui, name, &shown, AxisKind::Decimal, AxisKind::Decimal);
}
