//! The Fit panel: a measured element (a shipped example, a CSV file opened in the file dialog
//! or dropped onto the window) with each model fitted to it, drawn as K′ and K″ against
//! frequency and, for rig records, as force–displacement loops; the parameter table with
//! standard errors, residuals and the AIC choice; and *Use in the car*, which puts the fitted
//! fractional Kelvin element into a suspension or a tire, or, from a front and a rear data
//! set fitted with one order, into both.

mod data_set;
mod draw;
mod export;
mod open;

use super::central_view::{CentralView, Chosen, ViewContext, ViewInfo};
use super::layout::scrolled_view;
use crate::analysis::explore::{shared_order_fit_of, GridJob};
use crate::analysis::fit::car::{
    kelvin_in_car, shared_in_car, viscous_in_car, CarElements, CarPosition,
};
use crate::analysis::fit::{Model, SharedOrderFit};
use crate::app::compute::grid_store::GridStore;
use crate::app::plot::helpers::{format_value, RUN_COLORS};
use crate::model::params::ParamId;
use data_set::{DataSet, Fitted};
#[cfg(test)]
use crate::analysis::fit::data::parse_measurement;
use draw::{joint_table, loop_plot, model_table, stiffness_plots, Curve, Measured};
use egui::{RichText, Ui};
use open::Incoming;

/// The panel's state: the front (or only) and the rear data set, the position, which data set
/// a dropped file goes to, and the files on their way. The fits come from the compute worker.
#[derive(Clone, Debug, PartialEq)]
pub struct FitView {
    sets: [DataSet; 2],
    /// Where *Use in the car* puts the element.
    position: CarPosition,
    /// The data set a single dropped file goes to, with two shown.
    drop_into: usize,
    /// Each data set's rig test whose force–displacement loop is drawn.
    shown_tests: [usize; 2],
    incoming: Incoming,
}

impl Default for FitView {
    /// The fractional damper examples, read (the worker fits them when the panel is shown);
    /// the rear one is used for both suspensions.
    fn default() -> Self {
        Self {
            sets: [
                DataSet::example("fractional-damper.csv"),
                DataSet::example("fractional-damper-rear.csv"),
            ],
            position: CarPosition::FrontSuspension,
            drop_into: 0,
            shown_tests: [0; 2],
            incoming: Incoming::default(),
        }
    }
}

/// What the panel shows once the worker has fitted it: each shown data set's fits, and with
/// two the joint fit.
struct Shown<'a> {
    sets: Vec<Fitted<'a>>,
    joint: Option<SharedOrderFit>,
}

impl FitView {
    /// How many data sets the position takes: two for both suspensions or both tires.
    fn set_count(&self) -> usize {
        self.position.elements().len()
    }

    /// What the panel shows of the data sets `sets`, once the worker has it (`Ok(None)`
    /// while it fits), or why a fit failed.
    fn shown<'a>(
        sets: &'a [DataSet],
        grids: &mut GridStore,
    ) -> Result<Option<Shown<'a>>, String> {
        let count = sets.len();
        // Every data set's fits are asked for before any is waited on.
        let mut fitted_sets = Vec::with_capacity(count);
        for set in sets {
            fitted_sets.push(set.fitted(grids)?);
        }
        let Some(fitted_sets) = fitted_sets.into_iter().collect::<Option<Vec<_>>>() else {
            return Ok(None);
        };
        let sets = fitted_sets;
        if count == 1 {
            return Ok(Some(Shown { sets, joint: None }));
        }
        let job = GridJob::SharedOrder {
            sets: sets
                .iter().map(|set| set.measurement.points.clone()).collect(),
        };
        grids.want(&job);
        let Some(values) = grids.get(&job) else {
            return Ok(None);
        };
        if let Some((_, why)) = values.gaps() {
            return Err(format!("cannot fit both data sets with one order: {why}"));
        }
        Ok(values
            .point(0)
            .and_then(|values| shared_order_fit_of(count, values))
            .map(|joint| Shown {
                sets,
                joint: Some(joint),
            }))
    }

    /// Loads the files that have arrived and takes those dropped this frame.
    fn take_files(&mut self, ui: &Ui) {
        for (set, file) in self.incoming.take() {
            if let Some(data_set) = self.sets.get_mut(set) {
                data_set.take_file(file);
            }
        }
        let count = self.set_count();
        let first = self.drop_into.min(count - 1);
        self.incoming.take_dropped(ui.ctx(), first, count);
    }

    /// Draws the panel; gives the car's parameters to set when *Use in the car* is clicked.
    fn panel_ui(&mut self, ui: &mut Ui, grids: &mut GridStore) -> Option<(Vec<(ParamId, f64)>, Taken)> {
        self.take_files(ui);
        ui.horizontal_wrapped(|ui| {
            egui::ComboBox::from_label("Position")
                .selected_text(self.position.key())
                .show_ui(ui, |ui| {
                    for option in CarPosition::ALL {
                        ui.selectable_value(&mut self.position, option, option.key());
                    }
                })
                .response
                .on_hover_text(
                    "Where Use in the car puts the fitted element. Both suspensions (or both \
                     tires) take a front and a rear data set fitted with one order, as the car \
                     has one α for its suspensions and one β for its tires.",
                );
        });
        let count = self.set_count();
        let labels: &[&str] = if count == 1 {
            &["Data set"]
        } else {
            &["Front data set", "Rear data set"]
        };
        for (index, label) in labels.iter().enumerate() {
            self.sets[index].chooser_ui(ui, label, index, &self.incoming);
        }
        if count == 2 {
            ui.horizontal_wrapped(|ui| {
                ui.label("A file dropped onto the window goes to the");
                ui.selectable_value(&mut self.drop_into, 0, "front");
                ui.selectable_value(&mut self.drop_into, 1, "rear");
                ui.label("data set (two dropped at once: front, then rear)");
            });
        }
        let shown = match Self::shown(&self.sets[..count], grids) {
            Ok(Some(shown)) => shown,
            Ok(None) => {
                if self.sets[..count].iter().all(|set| set.measurement().is_some()) {
                    ui.label("Fitting the models…");
                }
                return None;
            }
            Err(why) => {
                ui.colored_label(ui.visuals().error_fg_color, why);
                return None;
            }
        };
        let chosen = car_ui(ui, self.position, &shown);
        if let Some(joint) = &shown.joint {
            joint_ui(ui, self.position, joint, &shown.sets);
        }
        let suffixes = ["", " (rear)"];
        for (index, fitted) in shown.sets.iter().enumerate() {
            ui.separator();
            let side = if count == 2 { ["Front: ", "Rear: "][index] } else { "" };
            ui.label(RichText::new(format!("{side}{}, three models", fitted.measurement.source)).strong());
            model_table(ui, &format!("fit table{}", suffixes[index]), fitted);
            stiffness_plots(
                ui,
                suffixes[index],
                &[Measured {
                    name: "measured".to_owned(),
                    color: egui::Color32::GRAY,
                    points: &fitted.measurement.points,
                }],
                &Curve::of_models(&fitted.fits),
            );
            let tests = &fitted.measurement.tests;
            loop_plot(ui, suffixes[index], tests, &mut self.shown_tests[index], &fitted.fits);
        }
        chosen
    }
}

/// The car's parameters the shown fits give at `position`: the Kelvin fit of one data set, or
/// the joint fit of two.
fn car_elements(position: CarPosition, shown: &Shown) -> Result<CarElements, String> {
    match &shown.joint {
        Some(joint) => Ok(shared_in_car(position, joint)),
        None => shown
            .sets
            .first()
            .and_then(Fitted::kelvin)
            .map(|fit| kelvin_in_car(position, fit))
            .ok_or_else(|| "no Kelvin fit".to_owned()),
    }
}

/// Which fit a button put into the car.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Taken {
    /// The fractional Kelvin element (of one data set, or both with one order).
    Kelvin,
    /// The viscous fit, at order 1.
    Viscous,
}

/// *Use in the car*, with what the car takes and why a value is refused; for one data set
/// whose viscous fit AIC chooses, or whose Kelvin element the car refuses, also the viscous
/// fit at order 1.
fn car_ui(
    ui: &mut Ui,
    position: CarPosition,
    shown: &Shown,
) -> Option<(Vec<(ParamId, f64)>, Taken)> {
    // The fits the tables show, not a second fit.
    let kelvin = car_elements(position, shown);
    let mut chosen = offer(
        ui,
        "Use in the car",
        "Puts the fitted fractional Kelvin element into the car; every view follows",
        &kelvin,
        "the car takes the fractional Kelvin element (the other fits are shown for comparison)",
    )
    .map(|values| (values, Taken::Kelvin));
    let single = shown.sets.first().filter(|_| shown.joint.is_none());
    let viscous = single.and_then(|fitted| {
        let fit = fitted.fits.iter().find(|fit| fit.model == Model::Viscous)?;
        let refused = kelvin.as_ref().map_or(true, |car| !car.out_of_range().is_empty());
        (refused || fitted.best == Some(Model::Viscous)).then(|| viscous_in_car(position, fit))
    });
    if let Some(viscous) = viscous {
        chosen = chosen.or(offer(
            ui,
            "Use the viscous fit",
            "Puts the viscous fit into the car: its c as the damping coefficient at order 1",
            &Ok(viscous),
            "at order 1 the fractional element is the viscous one",
        )
        .map(|values| (values, Taken::Viscous)));
    }
    chosen
}

/// A button that gives `car`'s values when clicked, enabled when they are all in range, with
/// what it sets and `meaning`, or why it cannot.
fn offer(
    ui: &mut Ui,
    label: &str,
    hover: &str,
    car: &Result<CarElements, String>,
    meaning: &str,
) -> Option<Vec<(ParamId, f64)>> {
    let mut chosen = None;
    ui.horizontal_wrapped(|ui| {
        let problems = car.as_ref().map(CarElements::out_of_range);
        let usable = matches!(&problems, Ok(problems) if problems.is_empty());
        if ui
            .add_enabled(usable, egui::Button::new(label))
            .on_hover_text(hover)
            .clicked()
        {
            chosen = car.as_ref().ok().map(|car| car.values.clone());
        }
        let text = match (car, &problems) {
            (Ok(car), Ok(problems)) if problems.is_empty() => {
                let values: Vec<String> = car
                    .values
                    .iter()
                    .map(|(id, value)| format!("{} = {}", id.spec().symbol, format_value(*value)))
                    .collect();
                format!("sets {}: {meaning}", values.join(", "))
            }
            (_, Ok(problems)) => problems.join("; "),
            (Err(error), _) => error.clone(),
            (_, Err(error)) => (*error).clone(),
        };
        ui.label(text);
    });
    chosen
}

/// The joint fit: its table under each data set's own Kelvin fit, and both data sets with the
/// joint curves.
fn joint_ui(ui: &mut Ui, position: CarPosition, joint: &SharedOrderFit, sets: &[Fitted]) {
    let order = position.order().spec().symbol;
    ui.separator();
    ui.label(
        RichText::new(format!(
            "Both data sets, one Kelvin element each with one order {order} (what the car takes)"
        ))
        .strong(),
    );
    let alone = [sets.first().and_then(Fitted::kelvin), sets.get(1).and_then(Fitted::kelvin)];
    joint_table(ui, position, joint, alone);
    let sides = ["front", "rear"];
    let measured: Vec<Measured> = sets
        .iter()
        .zip(sides)
        .zip(RUN_COLORS)
        .map(|((fitted, side), color)| Measured {
            name: format!("{side} measured"),
            color,
            points: &fitted.measurement.points,
        })
        .collect();
    let curves: Vec<Curve> = joint
        .elements
        .iter()
        .zip(sides)
        .zip(RUN_COLORS)
        .map(|((&(k, h), side), color)| Curve {
            name: format!("{side}, joint fit"),
            color,
            stiffness: Box::new(move |omega| {
                Model::Kelvin.stiffness(&[k, h, joint.order], omega)
            }),
        })
        .collect();
    stiffness_plots(ui, " (joint)", &measured, &curves);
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
            if let Some((values, taken)) = self.panel_ui(ui, context.grids) {
                let mut params = *context.params;
                for &(id, value) in &values {
                    params.set(id, value);
                }
                let sources: Vec<&str> = self.sets[..self.set_count()]
                    .iter()
                    .filter_map(DataSet::source)
                    .collect();
                let sources = sources.join(" and ");
                let message = match taken {
                    Taken::Kelvin => format!("The Kelvin element fitted to {sources} is in the car"),
                    Taken::Viscous => {
                        format!("The viscous fit of {sources} is in the car, at order 1")
                    }
                };
                context.chosen = Some(Chosen {
                    params,
                    message: Some(message),
                });
            }
        });
    }

    fn csv(&self, context: &mut ViewContext<'_, '_>) -> String {
        match Self::shown(&self.sets[..self.set_count()], context.grids) {
            Ok(Some(shown)) => export::panel_csv(self.position, &shown.sets, shown.joint.as_ref()),
            _ => String::new(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The panel's CSV once the jobs it wants have been evaluated in place.
    fn exported(view: &FitView) -> String {
        let mut grids = GridStore::default();
        // The joint job is wanted only once the data sets' own fits are there.
        for _ in 0..2 {
            let _ = FitView::shown(&view.sets[..view.set_count()], &mut grids);
            for (job, start, end) in grids.missing() {
                grids.insert(&job, start, &job.evaluate(start, end), 0.0);
            }
        }
        let shown = FitView::shown(&view.sets[..view.set_count()], &mut grids)
            .unwrap()
            .expect("fitted");
        export::panel_csv(view.position, &shown.sets, shown.joint.as_ref())
    }

    #[test]
    fn the_csv_holds_the_points_the_curves_and_every_parameter() {
        let view = FitView::default();
        let csv = exported(&view);
        let mut lines = csv.lines();
        assert_eq!(
            lines.next(),
            Some(
                "f_hz,storage_n_per_m,loss_n_per_m,storage_n_per_m@kelvin,loss_n_per_m@kelvin,\
                 storage_n_per_m@viscous,loss_n_per_m@viscous,storage_n_per_m@zener,\
                 loss_n_per_m@zener"
            )
        );
        // The example's first frequency, as its file has it.
        assert!(lines.next().unwrap().starts_with("0.5,25079.8,4984.68,"));
        // The parameter table: a header and 3 + 2 + 4 parameters of one data set.
        let table: Vec<&str> = csv.lines().filter(|l| l.starts_with("# ")).collect();
        assert_eq!(table.len(), 1 + 9);
        assert!(table
            .iter()
            .any(|row| row.starts_with("# fractional-damper.csv,kelvin,alpha,0.6")));
        // It reads back as the measurement it shows.
        let back = parse_measurement("export.csv", &csv).unwrap();
        assert_eq!(Some(&back.points), view.sets[0].measurement().map(|m| &m.points));
    }

    #[test]
    fn with_both_suspensions_the_csv_adds_the_rear_set_the_joint_fit_and_the_loops() {
        let view = FitView {
            position: CarPosition::Suspensions,
            ..FitView::default()
        };
        let csv = exported(&view);
        assert!(csv.lines().next().unwrap().ends_with(",storage_n_per_m@joint,loss_n_per_m@joint"));
        for alpha_row in ["# suspensions,kelvin-shared-order,alpha,0.6", "# suspensions,kelvin-shared-order,k4,1"] {
            assert!(csv.contains(alpha_row), "{alpha_row}");
        }
        assert!(csv.contains("# the rear data set, fractional-damper-rear.csv:\n# f_hz,"));
        // One row per kept sample of each of the rear record's six tests.
        let rear = view.sets[1].measurement().unwrap();
        let samples: usize = rear.tests.iter().map(|t| t.samples.t_s.len()).sum();
        let rows = csv
            .split("# the rig tests of fractional-damper-rear.csv")
            .nth(1)
            .expect("the loops")
            .lines()
            .skip(2)
            .count();
        assert_eq!(rows, samples);
        assert_eq!(rear.tests.len(), 6);
        // The front table still reads back.
        let back = parse_measurement("export.csv", &csv).unwrap();
        assert_eq!(Some(&back.points), view.sets[0].measurement().map(|m| &m.points));
    }
}
