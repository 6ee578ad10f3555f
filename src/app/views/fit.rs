//! The Fit panel: a measured element (a shipped example or a CSV file dropped onto the window)
//! with each model fitted to it, drawn as K′ and K″ against frequency; the parameter table
//! with standard errors, residuals and the AIC choice; and *Use in the car*, which puts the
//! fitted fractional Kelvin element into a suspension or a tire.

use super::layout::{show_table, scrolled_view};
use super::central_view::{CentralView, Chosen, ViewContext, ViewInfo};
use crate::analysis::explore::{model_fit_of, GridJob};
use crate::analysis::fit::car::{kelvin_in_car, CarElements, CarPosition};
use crate::analysis::fit::data::{parse_measurement, pool, Measurement};
use crate::analysis::fit::{best_by_aic, Model, ModelFit, StiffnessPoint};
use crate::app::compute::grid_store::GridStore;
use crate::analysis::io::csv::{Column, Csv};
use crate::app::plot::axis::{log10_grid, log10_tick_label, max_abs, AxisKind, Scale};
use crate::app::plot::drawn::record_plot;
use crate::app::plot::helpers::{format_value, legend_row, plot, LegendEntry, Swatch, RUN_COLORS};
use crate::model::params::ParamId;
use egui::{Color32, RichText, Ui};
use egui_plot::{Line, Points};
use std::f64::consts::TAU;

/// The shipped examples (`assets/data/`), built into the app so that the browser has them.
const EXAMPLES: [(&str, &str); 3] = [
    (
        "fractional-damper.csv",
        include_str!("../../../assets/data/fractional-damper.csv"),
    ),
    (
        "rubber-mount.csv",
        include_str!("../../../assets/data/rubber-mount.csv"),
    ),
    (
        "viscous-damper.csv",
        include_str!("../../../assets/data/viscous-damper.csv"),
    ),
];

/// The positions *Use in the car* offers: one element from one data set.
const SINGLE_POSITIONS: [CarPosition; 4] = [
    CarPosition::FrontSuspension,
    CarPosition::RearSuspension,
    CarPosition::FrontTire,
    CarPosition::RearTire,
];

/// Frequencies of each fitted model's curve.
const CURVE_POINTS: usize = 120;

/// A measurement with its fits.
#[derive(Clone, Debug, PartialEq)]
struct Fitted<'a> {
    measurement: &'a Measurement,
    fits: Vec<ModelFit>,
    best: Option<Model>,
}

/// A loaded measurement and the job that fits the models to it in the compute worker.
#[derive(Clone, Debug, PartialEq)]
struct Loaded {
    measurement: Measurement,
    job: GridJob,
}

/// The panel's state: the loaded measurement, the last refusal, the position. The fits come
/// from the compute worker.
#[derive(Clone, Debug, PartialEq)]
pub struct FitView {
    loaded: Option<Loaded>,
    /// Why the last file was refused (the loaded measurement stays as it was).
    message: Option<String>,
    /// Where *Use in the car* puts the element.
    position: CarPosition,
    /// A file dropped in the browser, once its bytes have been read.
    #[cfg(target_arch = "wasm32")]
    arrived: ArrivedFile,
}

/// The slot the browser's asynchronous read of a dropped file fills.
#[cfg(target_arch = "wasm32")]
type ArrivedFile = std::rc::Rc<std::cell::RefCell<Option<(String, Result<Vec<u8>, String>)>>>;

impl Default for FitView {
    /// The fractional damper example, read (the worker fits it when the panel is shown).
    fn default() -> Self {
        let mut view = Self {
            loaded: None,
            message: None,
            position: CarPosition::FrontSuspension,
            #[cfg(target_arch = "wasm32")]
            arrived: ArrivedFile::default(),
        };
        view.load(EXAMPLES[0].0, EXAMPLES[0].1);
        view
    }
}

impl FitView {
    /// Reads `text` (a rig record is reduced to its complex stiffness here) for the models to
    /// be fitted to; on bad data keeps what was loaded and says why.
    pub fn load(&mut self, name: &str, text: &str) {
        let loaded = parse_measurement(name, text)
            .map_err(|error| error.to_string())
            .and_then(|measurement| {
                let points =
                    pool(std::slice::from_ref(&measurement)).map_err(|error| error.to_string())?;
                Ok(Loaded {
                    measurement,
                    job: GridJob::Fit { points },
                })
            });
        match loaded {
            Ok(loaded) => {
                self.loaded = Some(loaded);
                self.message = None;
            }
            Err(error) => self.message = Some(format!("{error} (nothing was loaded)")),
        }
    }

    /// The name of the loaded measurement.
    pub fn source(&self) -> Option<&str> {
        self.loaded
            .as_ref()
            .map(|loaded| loaded.measurement.source.as_str())
    }

    /// The loaded measurement with its fits once the worker has them all (`Ok(None)` while
    /// it fits), or why a model could not be fitted.
    fn fitted(&self, grids: &mut GridStore) -> Result<Option<Fitted<'_>>, String> {
        let Some(loaded) = &self.loaded else {
            return Ok(None);
        };
        grids.want(&loaded.job);
        let Some(values) = grids.get(&loaded.job) else {
            return Ok(None);
        };
        if let Some((_, why)) = values.gaps() {
            return Err(format!("cannot fit {}: {why}", loaded.measurement.source));
        }
        let fits: Option<Vec<ModelFit>> = Model::ALL
            .iter()
            .enumerate()
            .map(|(index, &model)| model_fit_of(model, values.point(index)?))
            .collect();
        Ok(fits.map(|fits| Fitted {
            measurement: &loaded.measurement,
            best: best_by_aic(&fits),
            fits,
        }))
    }

    /// Draws the panel; gives the car's parameters to set when *Use in the car* is clicked.
    fn panel_ui(&mut self, ui: &mut Ui, grids: &mut GridStore) -> Option<Vec<(ParamId, f64)>> {
        self.take_dropped_files(ui);
        ui.horizontal_wrapped(|ui| {
            egui::ComboBox::from_label("Example")
                .selected_text(self.source().unwrap_or("none"))
                .show_ui(ui, |ui| {
                    for (name, text) in EXAMPLES {
                        if ui
                            .selectable_label(self.source() == Some(name), name)
                            .clicked()
                        {
                            self.load(name, text);
                        }
                    }
                });
            ui.label(
                "or drop a CSV file onto the window: f_hz,storage_n_per_m,loss_n_per_m, \
                 f_hz,magnitude_n_per_m,loss_angle_deg, or rig records t_s,x_m,f_n[,test]",
            );
        });
        if let Some(message) = &self.message {
            ui.label(RichText::new(message).color(Color32::from_rgb(200, 60, 40)));
        }
        let fitted = match self.fitted(grids) {
            Ok(Some(fitted)) => fitted,
            Ok(None) => {
                if self.loaded.is_some() {
                    ui.label("Fitting the models…");
                }
                return None;
            }
            Err(why) => {
                ui.colored_label(ui.visuals().error_fg_color, why);
                return None;
            }
        };
        let measurement = fitted.measurement;
        ui.label(format!(
            "Loaded: {} ({} points, {:.3}–{:.3} Hz)",
            measurement.source,
            measurement.points.len(),
            measurement
                .points
                .iter()
                .map(|p| p.f_hz)
                .fold(f64::INFINITY, f64::min),
            measurement
                .points
                .iter()
                .map(|p| p.f_hz)
                .fold(0.0, f64::max),
        ));
        for note in &measurement.notes {
            ui.label(RichText::new(note).small());
        }
        let mut position = self.position;
        let car = car_ui(ui, &mut position, &fitted);
        table_ui(ui, &fitted);
        stiffness_plots(ui, &fitted);
        self.position = position;
        car
    }

    /// Loads the first file dropped onto the window this frame: read at once natively; in
    /// the browser, which reads files only asynchronously, loaded in the frame after it
    /// arrives.
    fn take_dropped_files(&mut self, ui: &Ui) {
        #[cfg(target_arch = "wasm32")]
        {
            let arrived = self.arrived.borrow_mut().take();
            if let Some((name, bytes)) = arrived {
                self.take_text(&name, bytes);
            }
        }
        let dropped = ui
            .ctx()
            .input(|input| input.raw.dropped_files.first().cloned());
        let Some(file) = dropped else {
            return;
        };
        let name = file.path().file_name().map_or_else(
            || "the dropped file".to_owned(),
            |name| name.to_string_lossy().into_owned(),
        );
        #[cfg(not(target_arch = "wasm32"))]
        self.take_text(&name, file.bytes());
        #[cfg(target_arch = "wasm32")]
        {
            let (arrived, ctx) = (self.arrived.clone(), ui.ctx().clone());
            wasm_bindgen_futures::spawn_local(async move {
                let bytes = file.bytes_async().await;
                *arrived.borrow_mut() = Some((name, bytes));
                ctx.request_repaint();
            });
        }
    }

    /// Loads a read file's bytes, or says why it could not be read.
    fn take_text(&mut self, name: &str, bytes: Result<Vec<u8>, String>) {
        match bytes.and_then(|bytes| String::from_utf8(bytes).map_err(|e| e.to_string())) {
            Ok(text) => self.load(name, &text),
            Err(error) => self.message = Some(format!("{name}: cannot read it: {error}")),
        }
    }

}

/// The panel's data as CSV: the measured points and each model's K′ and K″ at their
/// frequencies, then, as comment lines, one row per model and parameter with its standard
/// error, residual, AIC and BIC, and whether it is the chosen model. The file reads back as a
/// stiffness table.
fn table_csv(fitted: &Fitted<'_>) -> String {
    let points = &fitted.measurement.points;
    // The measured columns under the names the fit reads, so that the file reads back.
    let column = |name: &str, values: Vec<f64>| Column::new(name, "", values);
    let mut columns = vec![
        column("f_hz", points.iter().map(|p| p.f_hz).collect()),
        column(
            "storage_n_per_m",
            points.iter().map(|p| p.storage_n_per_m).collect(),
        ),
        column(
            "loss_n_per_m",
            points.iter().map(|p| p.loss_n_per_m).collect(),
        ),
    ];
    for fit in &fitted.fits {
        let at = |p: &StiffnessPoint| fit.model.stiffness(&fit.params, p.omega());
        let tag = fit.model.key();
        let storage = points.iter().map(|p| at(p).re).collect();
        let loss = points.iter().map(|p| at(p).im).collect();
        columns.push(column("storage_n_per_m", storage).of_run(tag));
        columns.push(column("loss_n_per_m", loss).of_run(tag));
    }
    let mut text = Csv(&columns).to_string();
    // The parameter table as comment lines (read with pandas' comment='#').
    text.push_str("# model,parameter,value,std_error,relative_rms_residual,aic,bic,chosen\n");
    for fit in &fitted.fits {
        let chosen = u8::from(fitted.best == Some(fit.model));
        for (name, value, se) in fit.named_params() {
            text.push_str(&format!(
                "# {},{name},{value},{se},{},{},{},{chosen}\n",
                fit.model.key(),
                fit.relative_rms_residual,
                fit.aic,
                fit.bic
            ));
        }
    }
    text
}

/// The position and *Use in the car*, with what the car takes and why a value is refused.
fn car_ui(ui: &mut Ui, position: &mut CarPosition, fitted: &Fitted) -> Option<Vec<(ParamId, f64)>> {
    // The Kelvin fit the table shows, not a second fit.
    let car: Result<CarElements, String> = fitted
        .fits
        .iter()
        .find(|fit| fit.model == Model::Kelvin)
        .map(|fit| kelvin_in_car(*position, fit))
        .ok_or_else(|| "no Kelvin fit".to_owned());
    let mut chosen = None;
    ui.horizontal_wrapped(|ui| {
        egui::ComboBox::from_label("Position")
            .selected_text(position.key())
            .show_ui(ui, |ui| {
                for option in SINGLE_POSITIONS {
                    ui.selectable_value(position, option, option.key());
                }
            });
        let problems = car.as_ref().map(CarElements::out_of_range);
        let usable = matches!(&problems, Ok(problems) if problems.is_empty());
        let button = ui.add_enabled(usable, egui::Button::new("Use in the car"));
        if button.clicked() {
            chosen = car.as_ref().ok().map(|car| car.values.clone());
        }
        let text = match (&car, &problems) {
            (Ok(car), Ok(problems)) if problems.is_empty() => {
                let values: Vec<String> = car
                    .values
                    .iter()
                    .map(|(id, value)| format!("{} = {}", id.spec().symbol, format_value(*value)))
                    .collect();
                format!(
                    "sets {}: the car takes the fractional Kelvin element (the other fits are \
                     shown for comparison)",
                    values.join(", ")
                )
            }
            (_, Ok(problems)) => problems.join("; "),
            (Err(error), _) => error.clone(),
            (_, Err(error)) => (*error).clone(),
        };
        ui.label(text);
    });
    chosen
}

/// Each model's parameters ± standard errors, its residual, AIC and BIC; the chosen one marked.
fn table_ui(ui: &mut Ui, fitted: &Fitted) {
    // The parameters last, one per line: the Zener element's four on one line ran past the
    // right edge at 1280 px.
    show_table(ui, "fit table", egui::Grid::new("fit table").striped(true), |ui| {
        for heading in [
            "model",
            "",
            "rel. RMS residual",
            "AIC",
            "BIC",
            "parameters ± standard error",
        ] {
            ui.label(RichText::new(heading).strong());
        }
        ui.end_row();
        for fit in &fitted.fits {
            ui.label(fit.model.key());
            ui.label(if fitted.best == Some(fit.model) {
                "chosen by AIC"
            } else {
                ""
            });
            ui.label(format!("{:.4}", fit.relative_rms_residual));
            ui.label(format!("{:.1}", fit.aic));
            ui.label(format!("{:.1}", fit.bic));
            let params: Vec<String> = fit
                .named_params()
                .map(|(name, value, se)| {
                    format!("{name} = {} ± {}", format_value(value), format_value(se))
                })
                .collect();
            ui.label(params.join("\n"));
            ui.end_row();
        }
    });
}

/// K′ and K″ against log frequency: the measured points and each model's curve.
fn stiffness_plots(ui: &mut Ui, fitted: &Fitted) {
    let points = &fitted.measurement.points;
    let (low, high) = points.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), p| {
        (lo.min(p.f_hz), hi.max(p.f_hz))
    });
    let curve_hz: Vec<f64> = (0..CURVE_POINTS)
        .map(|i| low * (high / low).powf(i as f64 / (CURVE_POINTS - 1) as f64))
        .collect();
    let mut entries = vec![LegendEntry {
        name: "measured".to_owned(),
        swatch: Swatch::Marker(Color32::GRAY),
    }];
    entries.extend(
        fitted
            .fits
            .iter()
            .zip(RUN_COLORS)
            .map(|(fit, color)| LegendEntry::line(fit.model.key(), color)),
    );
    legend_row(ui, &entries);
    let height = ((ui.available_height() - 20.0) / 2.0).max(160.0);
    for (title, part) in [("K'", 0usize), ("K''", 1)] {
        let value = |k: num_complex::Complex64| if part == 0 { k.re } else { k.im };
        let measured: Vec<f64> = points.iter().map(|p| value(p.complex())).collect();
        let scale = Scale::pick("N/m", max_abs(&measured));
        let name = format!("fit {title}");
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
                let dots: Vec<[f64; 2]> = points
                    .iter()
                    .zip(&measured)
                    .map(|(p, &k)| [p.f_hz.log10(), scale.apply(k)])
                    .collect();
                plot_ui.points(
                    Points::new("measured", dots)
                        .radius(3.5)
                        .color(Color32::GRAY),
                );
                for (fit, color) in fitted.fits.iter().zip(RUN_COLORS) {
                    let line: Vec<[f64; 2]> = curve_hz
                        .iter()
                        .map(|&f| {
                            let k = fit.model.stiffness(&fit.params, TAU * f);
                            [f.log10(), scale.apply(value(k))]
                        })
                        .collect();
                    plot_ui.line(Line::new(fit.model.key(), line).color(color).width(1.6));
                }
            });
        record_plot(ui, name, &shown, AxisKind::Log10, AxisKind::Decimal);
    }
}

impl CentralView for FitView {
    const INFO: ViewInfo = ViewInfo {
        tab: Some("hysteresis"),
        mode_label: "Fit to measured data",
        ..ViewInfo::standalone(
            "fit",
            "Fit",
            "Your own damper: models fitted to measured data, and the fit in the car",
        )
    };

    fn ui(&mut self, ui: &mut Ui, context: &mut ViewContext<'_, '_>) {
        scrolled_view(ui, Self::INFO.key, |ui| {
            if let Some(values) = self.panel_ui(ui, context.grids) {
                let mut params = *context.params;
                for &(id, value) in &values {
                    params.set(id, value);
                }
                let source = self.source().unwrap_or_default();
                context.chosen = Some(Chosen {
                    params,
                    message: Some(format!("The Kelvin element fitted to {source} is in the car")),
                });
            }
        });
    }

    fn csv(&self, context: &mut ViewContext<'_, '_>) -> String {
        match self.fitted(context.grids) {
            Ok(Some(fitted)) => table_csv(&fitted),
            _ => String::new(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_csv_holds_the_points_the_curves_and_every_parameter() {
        let view = FitView::default();
        let mut grids = GridStore::default();
        let loaded = view.loaded.as_ref().expect("the example");
        grids.want(&loaded.job);
        for (job, start, end) in grids.missing() {
            grids.insert(&job, start, &job.evaluate(start, end), 0.0);
        }
        let csv = table_csv(&view.fitted(&mut grids).unwrap().expect("fitted"));
        let mut lines = csv.lines();
        assert_eq!(
            lines.next(),
            Some(
                "f_hz,storage_n_per_m,loss_n_per_m,storage_n_per_m@kelvin,loss_n_per_m@kelvin,\
                 storage_n_per_m@viscous,loss_n_per_m@viscous,storage_n_per_m@zener,\
                 loss_n_per_m@zener"
            )
        );
        // The example's eight frequencies, then the table of 3 + 2 + 4 parameters.
        assert!(csv.starts_with(&format!("{}\n0.5,25079.8,", csv.lines().next().unwrap())));
        let table: Vec<&str> = csv.lines().filter(|l| l.starts_with('#')).collect();
        assert_eq!(table.len(), 1 + 9);
        assert!(table
            .iter()
            .any(|row| row.starts_with("# kelvin,alpha,0.6")));
        // It reads back as the measurement it shows.
        let back = parse_measurement("export.csv", &csv).unwrap();
        assert_eq!(
            back.points,
            loaded.measurement.points
        );
    }
}
