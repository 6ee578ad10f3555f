//! The trade-off: every design of a grid in the plane of two objectives, the non-dominated
//! front joined, the integer-order designs marked apart, the current design among them.

use super::central_view::{CentralView, ViewContext, ViewInfo};
use super::design_files::designs_file;
use super::contour::colour;
use super::layout::{labelled_count, labelled_drag, scrolled_view};
use crate::analysis::explore::{non_dominated, Axis, DesignSpace, GridJob, Metric};
use crate::app::compute::grid_store::GridStore;
use crate::app::plot::axis::{format_value, AxisKind, Scale};
use crate::app::plot::drawn::record_plot;
use crate::app::plot::helpers::plot;
use crate::model::params::{ParamId, Params, RoadProfile};
use egui::{Color32, Ui};
use egui_plot::{Line, MarkerShape, PlotPoints, Points};

/// The design variables offered: single parameters and the front/rear pairs set together.
const DESIGN_VARIABLES: &[&[ParamId]] = &[
    &[ParamId::Alpha],
    &[ParamId::H2, ParamId::H4],
    &[ParamId::K2, ParamId::K4],
    &[ParamId::Beta],
    &[ParamId::H1, ParamId::H3],
    &[ParamId::K1, ParamId::K3],
    &[ParamId::H2],
    &[ParamId::K2],
    &[ParamId::FrontAxleMass, ParamId::RearAxleMass],
    &[ParamId::SpeedKmh],
];

/// One design axis' settings.
#[derive(Clone, Debug, PartialEq)]
pub struct DesignAxis {
    /// Index into the design variables.
    pub variable: usize,
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of values.
    pub points: usize,
}

impl DesignAxis {
    fn keys(&self) -> &'static [ParamId] {
        DESIGN_VARIABLES[self.variable.min(DESIGN_VARIABLES.len() - 1)]
    }

    fn name(&self) -> String {
        let symbols: Vec<&str> = self.keys().iter().map(|key| key.spec().symbol).collect();
        symbols.join(" = ")
    }
}

/// The trade-off view's settings.
#[derive(Clone, Debug, PartialEq)]
pub struct ParetoView {
    /// The design axes (one to three; an axis with one point is left out).
    pub axes: Vec<DesignAxis>,
    /// The objective along x.
    pub x: Metric,
    /// The objective along y.
    pub y: Metric,
    /// The colour of each design.
    pub colour: Metric,
    /// Whether the colour's metric is a third objective of the front.
    pub colour_is_objective: bool,
}

impl Default for ParetoView {
    fn default() -> Self {
        let axis = |variable, from, to| DesignAxis {
            variable,
            from,
            to,
            points: 8,
        };
        Self {
            axes: vec![
                axis(0, 0.1, 1.0),
                axis(1, 500.0, 20000.0),
                axis(2, 10000.0, 60000.0),
            ],
            x: Metric::AwzRms,
            y: Metric::TireLoad1Rms,
            colour: Metric::Travel1Rms,
            colour_is_objective: false,
        }
    }
}

impl ParetoView {
    /// The design grid of these settings around `params`, or why there is none.
    pub fn space(&self, params: &Params) -> Result<DesignSpace, String> {
        let axes = self
            .axes
            .iter()
            .map(|axis| Axis::new(axis.keys().to_vec(), axis.from, axis.to, axis.points, false))
            .collect::<Result<Vec<_>, _>>()
            .map_err(|e| e.to_string())?;
        let base = self.base(params)?;
        DesignSpace::new(axes, vec![self.x, self.y, self.colour], base).map_err(|e| e.to_string())
    }

    fn base(&self, params: &Params) -> Result<crate::InRangeParams, String> {
        Params {
            road_profile: self.x.spec().road,
            ..*params
        }
        .check_ranges()
        .map_err(|e| e.to_string())
    }

    /// Draws the settings and the trade-off; a click on a design loads it (the new set is
    /// returned).
    fn trade_off_ui(&mut self, ui: &mut Ui, params: &Params, grids: &mut GridStore) -> Option<Params> {
        self.settings_ui(ui);
        let roads = [self.x, self.y, self.colour].map(|metric| metric.spec().road);
        if roads.iter().any(|&road| road != roads[0]) {
            ui.colored_label(ui.visuals().error_fg_color, "The objectives and the colour must be on one road: all -rms (random road) or all steady-state (sinusoid)");
            return None;
        }
        let space = match self.space(params) {
            Ok(space) => space,
            Err(message) => {
                ui.colored_label(ui.visuals().error_fg_color, message);
                return None;
            }
        };
        let current_job = self.base(params).ok().map(|base| GridJob::Point {
            params: base,
            metrics: space.objectives.clone(),
        });
        let designs = GridJob::Designs(space.clone());
        grids.want(&designs);
        if let Some(job) = &current_job {
            grids.want(job);
        }
        let current = current_job
            .as_ref()
            .and_then(|job| grids.get(job))
            .and_then(|grid| grid.point(0))
            .map(<[Option<f64>]>::to_vec);
        let values = grids.get(&designs).expect("wanted above");
        let objectives = if self.colour_is_objective { 3 } else { 2 };
        let points: Vec<Option<Vec<f64>>> = (0..space.count())
            .map(|i| {
                values
                    .point(i)
                    .and_then(|point| point.iter().copied().collect::<Option<Vec<f64>>>())
            })
            .collect();
        let front = non_dominated(
            &points
                .iter()
                .map(|point| point.as_ref().map(|p| p[..objectives].to_vec()))
                .collect::<Vec<_>>(),
        );
        let road = match self.x.spec().road {
            RoadProfile::Random => format!(
                "ISO 8608 class {} road at {} km/h",
                params.road_class.key(),
                format_value(params.speed_kmh)
            ),
            _ => "sinusoidal road, steady state".to_owned(),
        };
        let progress = if values.is_complete() {
            String::new()
        } else {
            format!(" — computing, {:.0} %", 100.0 * values.fraction_done())
        };
        let gaps = match values.gaps() {
            Some((count, reason)) => format!(" — {count} without value (not drawn), e.g. {reason}"),
            None => String::new(),
        };
        ui.label(format!(
            "The comfort / road-holding / rattle-space trade-off: {} designs on the {road}; the non-dominated front (no design better in every objective) joined{progress}{gaps}",
            space.count()
        ));
        self.plot_ui(ui, &space, &points, &front, current)
    }

    fn settings_ui(&mut self, ui: &mut Ui) {
        let mut remove = None;
        for (index, axis) in self.axes.iter_mut().enumerate() {
            ui.horizontal_wrapped(|ui| {
                let label = ui.label(format!("design {}:", index + 1));
                let before = axis.variable;
                egui::ComboBox::from_id_salt(("pareto axis", index))
                    .selected_text(axis.name())
                    .show_ui(ui, |ui| {
                        for (variable, keys) in DESIGN_VARIABLES.iter().enumerate() {
                            let names: Vec<&str> =
                                keys.iter().map(|key| key.spec().symbol).collect();
                            ui.selectable_value(&mut axis.variable, variable, names.join(" = "));
                        }
                    })
                    .response
                    .labelled_by(label.id)
                    .on_hover_text("A design parameter; a pair is set to one value front and rear");
                let spec = axis.keys()[0].spec();
                if axis.variable != before {
                    (axis.from, axis.to) = spec.slider;
                }
                let unit = if spec.unit.is_empty() {
                    String::new()
                } else {
                    format!(" {}", spec.unit)
                };
                let range = spec.valid.min..=spec.valid.max;
                labelled_drag(ui, "from", &mut axis.from, range.clone(), &unit);
                labelled_drag(ui, "to", &mut axis.to, range, &unit);
                labelled_count(ui, "points", &mut axis.points, 2..=24);
                if ui
                    .small_button("remove")
                    .on_hover_text("Leave this design parameter out")
                    .clicked()
                {
                    remove = Some(index);
                }
            });
        }
        if let Some(index) = remove {
            if self.axes.len() > 1 {
                self.axes.remove(index);
            }
        }
        ui.horizontal_wrapped(|ui| {
            if self.axes.len() < 3
                && ui
                    .button("add design parameter")
                    .on_hover_text("Up to three")
                    .clicked()
            {
                self.axes.push(DesignAxis {
                    variable: 3,
                    from: 0.1,
                    to: 1.0,
                    points: 6,
                });
            }
            metric_combo(ui, "x objective", &mut self.x);
            metric_combo(ui, "y objective", &mut self.y);
            metric_combo(ui, "colour", &mut self.colour);
            ui.checkbox(&mut self.colour_is_objective, "colour is a third objective")
                .on_hover_text("The front then minimises all three");
        });
    }

    fn plot_ui(
        &self,
        ui: &mut Ui,
        space: &DesignSpace,
        points: &[Option<Vec<f64>>],
        front: &[bool],
        current: Option<Vec<Option<f64>>>,
    ) -> Option<Params> {
        let (x_spec, y_spec) = (self.x.spec(), self.y.spec());
        let max = |k: usize| {
            points
                .iter()
                .flatten()
                .map(|p| p[k].abs())
                .fold(0.0, f64::max)
        };
        let (x_scale, y_scale) = (
            Scale::pick(x_spec.unit, max(0)),
            Scale::pick(y_spec.unit, max(1)),
        );
        let colour_range = points
            .iter()
            .flatten()
            .map(|p| p[2])
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
        let tone =
            |v: f64| colour((v - colour_range.0) / (colour_range.1 - colour_range.0).max(1e-300));
        let drawn = |p: &[f64]| [x_scale.apply(p[0]), y_scale.apply(p[1])];
        // Room below for the two-line legend.
        let height = (ui.available_height() - 70.0).max(200.0);
        let shown = plot("pareto")
            .height(height)
            .allow_drag(false)
            .allow_zoom(false)
            .x_axis_label(format!(
                "{} ({})",
                x_spec.label,
                x_scale.unit_of(x_spec.unit)
            ))
            .y_axis_label(format!(
                "{} ({})",
                y_spec.label,
                y_scale.unit_of(y_spec.unit)
            ))
            .label_formatter(|_| None)
            .show(ui, |plot_ui| {
                for (point, _) in points
                    .iter()
                    .zip(front)
                    .filter_map(|(p, f)| p.as_ref().map(|p| (p, f)))
                {
                    plot_ui.points(
                        Points::new("design", vec![drawn(point)])
                            .radius(3.0)
                            .color(tone(point[2])),
                    );
                }
                let integer: Vec<[f64; 2]> = (0..points.len())
                    .filter(|&i| space.design_params(i).alpha == 1.0)
                    .filter_map(|i| points[i].as_deref().map(drawn))
                    .collect();
                plot_ui.points(
                    Points::new("integer order (α = 1)", integer)
                        .shape(MarkerShape::Square)
                        .radius(5.0)
                        .filled(false)
                        .color(Color32::from_rgb(255, 140, 0)),
                );
                let mut on_front: Vec<[f64; 2]> = (0..points.len())
                    .filter(|&i| front[i])
                    .filter_map(|i| points[i].as_deref().map(drawn))
                    .collect();
                on_front.sort_by(|a, b| a[0].total_cmp(&b[0]));
                plot_ui.line(
                    Line::new("non-dominated front", PlotPoints::from(on_front.clone()))
                        .color(Color32::from_rgb(230, 60, 60))
                        .width(2.0),
                );
                plot_ui.points(
                    Points::new("non-dominated front", on_front)
                        .radius(4.5)
                        .color(Color32::from_rgb(230, 60, 60)),
                );
                if let Some(Some(x)) = current.as_ref().map(|c| c[0]) {
                    if let Some(Some(y)) = current.as_ref().map(|c| c[1]) {
                        plot_ui.points(
                            Points::new("current design", vec![drawn(&[x, y])])
                                .radius(8.0)
                                .shape(MarkerShape::Cross)
                                .color(Color32::from_rgb(255, 60, 200)),
                        );
                    }
                }
            });
        record_plot(ui, "pareto", &shown, AxisKind::Decimal, AxisKind::Decimal);
        ui.label(format!(
            "Red: the front; orange squares: integer-order designs (α = 1); colour: {} from dark (low) to yellow (high); pink cross: the current parameters. Click a design to load it.",
            self.colour.title()
        ));
        let response = &shown.response;
        let pointer = response.hover_pos()?;
        let nearest = (0..points.len())
            .filter_map(|i| points[i].as_deref().map(|p| (i, p)))
            .map(|(i, p)| {
                let screen = shown
                    .transform
                    .position_from_point(&egui_plot::PlotPoint::from(drawn(p)));
                (i, screen.distance(pointer))
            })
            .filter(|&(_, distance)| distance < 12.0)
            .min_by(|a, b| a.1.total_cmp(&b.1))?;
        let index = nearest.0;
        let design = space.design_params(index);
        let point = points[index].as_ref()?;
        let mut text: Vec<String> = space
            .axes
            .iter()
            .map(|axis| {
                let key = axis.keys[0].spec();
                format!(
                    "{} = {} {}",
                    axis.name(),
                    format_value(design.get(axis.keys[0])),
                    key.unit
                )
            })
            .collect();
        for (metric, value) in space.objectives.iter().zip(point) {
            text.push(format!(
                "{} = {} {}",
                metric.spec().key,
                format_value(*value),
                metric.spec().unit
            ));
        }
        if front[index] {
            text.push("on the front".into());
        }
        text.push("(click to load)".into());
        response.clone().on_hover_text_at_pointer(text.join("\n"));
        response.clicked().then(|| {
            let mut params = *design.params();
            params.road_profile = self.x.spec().road;
            params
        })
    }
}

fn metric_combo(ui: &mut Ui, name: &str, metric: &mut Metric) {
    let label = ui.label(name);
    egui::ComboBox::from_id_salt(("pareto metric", name))
        .selected_text(metric.spec().key)
        .show_ui(ui, |ui| {
            for candidate in Metric::ALL {
                ui.selectable_value(metric, candidate, candidate.spec().key)
                    .on_hover_text(candidate.title());
            }
        })
        .response
        .labelled_by(label.id)
        .on_hover_text(format!("The {name}: {}", metric.title()));
}

impl CentralView for ParetoView {
    const INFO: ViewInfo = ViewInfo {
        label: "Trade-off",
        mode_label: "Trade-off",
        ..ViewInfo::standalone(
            "pareto",
            "Trade-off",
            "The comfort / road-holding trade-off over a grid of designs, and its front",
        )
    };

    fn ui(&mut self, ui: &mut Ui, context: &mut ViewContext<'_, '_>) {
        scrolled_view(ui, Self::INFO.key, |ui| {
            if let Some(params) = self.trade_off_ui(ui, context.params, context.grids) {
                context.choose(params);
            }
        });
    }

    /// The batch file the CLI's `pareto` writes (see [`designs_file`]).
    fn csv(&self, context: &mut ViewContext<'_, '_>) -> String {
        self.space(context.params)
            .map(|space| designs_file(&space, context.grids))
            .unwrap_or_default()
    }
}
