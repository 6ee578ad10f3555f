//! What the Fit panel draws: the parameter tables, K′ and K″ against log frequency with the
//! fitted curves, and a rig test's measured and fitted force–displacement loops.

use super::data_set::Fitted;
use crate::analysis::fit::car::CarPosition;
use crate::analysis::fit::rig::RigTest;
use crate::analysis::fit::{ModelFit, SharedOrderFit, StiffnessPoint};
use crate::app::plot::axis::{log10_grid, log10_tick_label, max_abs, AxisKind, Scale};
use crate::app::plot::drawn::record_plot;
use crate::app::plot::helpers::{format_value, legend_row, plot, LegendEntry, Swatch, RUN_COLORS};
use crate::app::views::layout::show_table;
use egui::{Color32, RichText, Ui};
use egui_plot::{Line, Points};
use num_complex::Complex64;
use std::f64::consts::TAU;

/// Frequencies of each fitted model's curve.
const CURVE_POINTS: usize = 120;
/// Phases of each fitted loop.
const LOOP_POINTS: usize = 181;

/// `value ± error`, both with the precision they need.
fn with_error(name: &str, value: f64, error: f64) -> String {
    format!("{name} = {}", value_with_error(value, error))
}

/// `value ± error` to the precision the error gives: the error to two significant digits and
/// the value to the same decimal place (0.6019 ± 0.0065, 1.00041 ± 0.00023, 21125 ± 285), in
/// powers of ten outside [0.001, 10⁶) (1.26e8 ± 9.5e7). An undetermined error (NaN) says so.
fn value_with_error(value: f64, error: f64) -> String {
    if !(error.is_finite() && error > 0.0 && value.is_finite()) {
        let error = if error == 0.0 { "0".to_owned() } else { "undetermined".to_owned() };
        return format!("{} ± {error}", format_value(value));
    }
    let error_exponent = error.log10().floor() as i32;
    let magnitude = value.abs().max(error);
    if (1e-3..1e6).contains(&magnitude) {
        let decimals = (1 - error_exponent).max(0) as usize;
        format!("{value:.decimals$} ± {error:.decimals$}")
    } else {
        let value_exponent = magnitude.log10().floor() as i32;
        let digits = (value_exponent - error_exponent + 1).clamp(0, 6) as usize;
        format!("{value:.digits$e} ± {error:.1e}")
    }
}

/// The table's header row.
fn headings(ui: &mut Ui, first: &str) {
    for heading in [
        first,
        "",
        "rel. RMS residual",
        "AIC",
        "BIC",
        "parameters ± standard error",
    ] {
        ui.label(RichText::new(heading).strong());
    }
    ui.end_row();
}

/// A table in a horizontal scroll area of its own: on a phone the parameters column lies past
/// the right edge, and without it the table would widen the whole view, plots and all. It
/// scrolls by its bar and the wheel, not by dragging, so that a vertical swipe over it still
/// scrolls the view on a touch screen.
fn scrolled_table(ui: &mut Ui, name: &str, rows: impl FnOnce(&mut Ui)) {
    egui::ScrollArea::horizontal()
        .id_salt(name)
        .auto_shrink([false, true])
        .scroll_source(egui::scroll_area::ScrollSource {
            scroll_bar: true,
            drag: egui::scroll_area::DragScroll::Never,
            mouse_wheel: true,
        })
        .show(ui, |ui| show_table(ui, name, egui::Grid::new(name).striped(true), rows));
}

/// The residual, AIC, BIC and parameter cells of a model fit's row, and the row's end.
fn fit_cells(ui: &mut Ui, fit: &ModelFit) {
    criteria(ui, fit.relative_rms_residual, fit.aic, fit.bic);
    let params: Vec<String> = fit
        .named_params()
        .map(|(name, value, se)| with_error(name, value, se))
        .collect();
    ui.label(params.join("\n"));
    ui.end_row();
}

/// The residual, AIC and BIC cells of a row.
fn criteria(ui: &mut Ui, residual: f64, aic: f64, bic: f64) {
    ui.label(format!("{residual:.4}"));
    ui.label(format!("{aic:.1}"));
    ui.label(format!("{bic:.1}"));
}

/// Each model's parameters ± standard errors, its residual, AIC and BIC; the chosen one marked.
/// The parameters come last, one per line: the Zener element's four on one line ran past the
/// right edge at 1280 px.
pub fn model_table(ui: &mut Ui, name: &str, fitted: &Fitted) {
    scrolled_table(ui, name, |ui| {
        headings(ui, "model");
        for fit in &fitted.fits {
            ui.label(fit.model.key());
            ui.label(if fitted.best == Some(fit.model) {
                "chosen by AIC"
            } else {
                ""
            });
            fit_cells(ui, fit);
        }
    });
}

/// The joint fit of both elements with one order, under each data set's own Kelvin fit
/// (`alone`, front first), so that the reader sees what sharing the order costs.
pub fn joint_table(
    ui: &mut Ui,
    position: CarPosition,
    joint: &SharedOrderFit,
    alone: [Option<&ModelFit>; 2],
) {
    let order = position.order().spec().symbol;
    scrolled_table(ui, "fit joint table", |ui| {
        headings(ui, "Kelvin element");
        for (side, fit) in ["front alone", "rear alone"].into_iter().zip(alone) {
            let Some(fit) = fit else { continue };
            ui.label(side);
            ui.label("");
            fit_cells(ui, fit);
        }
        ui.label("joint");
        ui.label(format!("one {order}, into the car"));
        criteria(ui, joint.relative_rms_residual, joint.aic, joint.bic);
        let mut params = Vec::new();
        for (&(k_id, h_id), (&(k, h), &(se_k, se_h))) in position
            .elements()
            .iter()
            .zip(joint.elements.iter().zip(&joint.element_std_errors))
        {
            params.push(with_error(k_id.spec().symbol, k, se_k));
            params.push(with_error(h_id.spec().symbol, h, se_h));
        }
        params.push(with_error(order, joint.order, joint.order_std_error));
        ui.label(params.join("\n"));
        ui.end_row();
    });
}

/// Measured points drawn as dots.
pub struct Measured<'a> {
    /// The legend's name.
    pub name: String,
    /// The dots' colour.
    pub color: Color32,
    /// The points.
    pub points: &'a [StiffnessPoint],
}

/// A fitted element's complex stiffness K*(ω), ω in rad/s.
pub type StiffnessOf<'a> = Box<dyn Fn(f64) -> Complex64 + 'a>;

/// A fitted element's complex stiffness drawn as a line.
pub struct Curve<'a> {
    /// The legend's name.
    pub name: String,
    /// The line's colour.
    pub color: Color32,
    /// K*(ω), ω in rad/s.
    pub stiffness: StiffnessOf<'a>,
}

impl<'a> Curve<'a> {
    /// Each model's curve of one data set, in the run colours.
    pub fn of_models(fits: &'a [ModelFit]) -> Vec<Self> {
        fits.iter()
            .zip(RUN_COLORS)
            .map(|(fit, color)| Curve {
                name: fit.model.key().to_owned(),
                color,
                stiffness: Box::new(move |omega| fit.model.stiffness(&fit.params, omega)),
            })
            .collect()
    }
}

/// K′ and K″ against log frequency, named `fit K'{suffix}` and `fit K''{suffix}`: the
/// measured points and the curves over the measured band.
pub fn stiffness_plots(ui: &mut Ui, suffix: &str, measured: &[Measured], curves: &[Curve]) {
    let all = || measured.iter().flat_map(|set| set.points.iter());
    let (low, high) = all().fold((f64::INFINITY, 0.0f64), |(lo, hi), p| {
        (lo.min(p.f_hz), hi.max(p.f_hz))
    });
    if !(low > 0.0 && high.is_finite()) {
        return;
    }
    let curve_hz: Vec<f64> = (0..CURVE_POINTS)
        .map(|i| low * (high / low).powf(i as f64 / (CURVE_POINTS - 1) as f64))
        .collect();
    let mut entries: Vec<LegendEntry> = measured
        .iter()
        .map(|set| LegendEntry {
            name: set.name.clone(),
            swatch: Swatch::Marker(set.color),
        })
        .collect();
    entries.extend(curves.iter().map(|c| LegendEntry::line(c.name.clone(), c.color)));
    legend_row(ui, &entries);
    let height = ((ui.available_height() - 20.0) / 2.0).clamp(160.0, 320.0);
    for (title, part) in [("K'", 0usize), ("K''", 1)] {
        let value = |k: Complex64| if part == 0 { k.re } else { k.im };
        let measured_values: Vec<f64> = all().map(|p| value(p.complex())).collect();
        let scale = Scale::pick("N/m", max_abs(&measured_values));
        let name = format!("fit {title}{suffix}");
        let shown = plot(name.as_str())
            .height(height)
            .x_grid_spacer(log10_grid)
            // Whole decades, so that the axis is labelled at three of them at least.
            .include_x(low.log10().floor())
            .include_x(high.log10().ceil())
            .x_axis_formatter(log10_tick_label)
            .x_axis_label("f (Hz)")
            .y_axis_label(format!("{title} ({})", scale.unit()))
            .show(ui, |plot_ui| {
                for set in measured {
                    let dots: Vec<[f64; 2]> = set
                        .points
                        .iter()
                        .map(|p| [p.f_hz.log10(), scale.apply(value(p.complex()))])
                        .collect();
                    plot_ui.points(Points::new(set.name.clone(), dots).radius(3.5).color(set.color));
                }
                for curve in curves {
                    let line: Vec<[f64; 2]> = curve_hz
                        .iter()
                        .map(|&f| [f.log10(), scale.apply(value((curve.stiffness)(TAU * f)))])
                        .collect();
                    plot_ui.line(Line::new(curve.name.clone(), line).color(curve.color).width(1.6));
                }
            });
        record_plot(ui, name, &shown, AxisKind::Log10, AxisKind::Decimal);
    }
}

/// The chooser of the rig test and its loop, named `fit loop{suffix}`: the measured force
/// against the displacement over the periods used, and each model's steady loop at the
/// test's frequency under the same displacement.
pub fn loop_plot(ui: &mut Ui, suffix: &str, tests: &[RigTest], shown: &mut usize, fits: &[ModelFit]) {
    if tests.is_empty() {
        return;
    }
    *shown = (*shown).min(tests.len() - 1);
    let label = |test: &RigTest| format!("test {} at {:.3} Hz", test.name, test.point.f_hz);
    ui.horizontal_wrapped(|ui| {
        egui::ComboBox::new(("fit loop test", suffix), "rig test")
            .selected_text(label(&tests[*shown]))
            .show_ui(ui, |ui| {
                for (index, test) in tests.iter().enumerate() {
                    ui.selectable_value(shown, index, label(test));
                }
            })
            .response
            .on_hover_text("The rig test whose force–displacement loop is drawn");
        ui.label("— force against displacement: measured (dots), each model's steady loop");
    });
    let test = &tests[*shown];
    let samples = &test.samples;
    let omega = TAU * test.point.f_hz;
    let x_scale = Scale::pick("m", max_abs(&samples.x_m));
    let f_scale = Scale::pick("N", max_abs(&samples.f_n));
    let name = format!("fit loop{suffix}");
    let height = (ui.available_height() - 20.0).clamp(200.0, 360.0);
    let shown_plot = plot(name.as_str())
        .height(height)
        .x_axis_label(format!("x ({})", x_scale.unit()))
        .y_axis_label(format!("F ({})", f_scale.unit()))
        .show(ui, |plot_ui| {
            let dots: Vec<[f64; 2]> = samples
                .x_m
                .iter()
                .zip(&samples.f_n)
                .map(|(&x, &f)| [x_scale.apply(x), f_scale.apply(f)])
                .collect();
            plot_ui.points(Points::new("measured", dots).radius(1.5).color(Color32::GRAY));
            for (fit, color) in fits.iter().zip(RUN_COLORS) {
                let stiffness = fit.model.stiffness(&fit.params, omega);
                let line: Vec<[f64; 2]> = samples
                    .loop_of(stiffness, LOOP_POINTS)
                    .into_iter()
                    .map(|[x, f]| [x_scale.apply(x), f_scale.apply(f)])
                    .collect();
                plot_ui.line(Line::new(fit.model.key(), line).color(color).width(1.6));
            }
        });
    record_plot(ui, name, &shown_plot, AxisKind::Decimal, AxisKind::Decimal);
}

#[cfg(test)]
mod tests {
    use super::value_with_error;

    #[test]
    fn a_value_is_given_to_the_precision_of_its_error() {
        let cases = [
            (0.6019272, 0.0064526, "0.6019 ± 0.0065"),
            (1.0004149, 0.000233, "1.00041 ± 0.00023"),
            (21125.47, 284.51, "21125 ± 285"),
            (528.8693, 82.89, "529 ± 83"),
            (3458.24, 10.28, "3458 ± 10"),
            (1.264e8, 9.478e7, "1.26e8 ± 9.5e7"),
            (1.193e-5, 8.964e-6, "1.19e-5 ± 9.0e-6"),
            (0.5, f64::NAN, "0.5 ± undetermined"),
        ];
        for (value, error, shown) in cases {
            assert_eq!(value_with_error(value, error), shown);
        }
    }
}
