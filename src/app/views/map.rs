//! The map: one metric over two parameters as a heat map, with the lines that explain it.
//!
//! Each pixel is exact (the steady state on the sinusoid, the stationary RMS on the random
//! road) and computed off the UI thread, chunk by chunk: a coarse map first, then the full one
//! over it. A click or a drag sets both parameters, and every other view follows.

use super::central_view::{CentralView, ViewContext, ViewInfo};
use super::design_files::map_file;
use super::heat_map::{colour_bar_ui, image_placement, texture, value_range, ColourScale};
use super::layout::{labelled_count, labelled_drag, scrolled_view};
use super::map_axis::AxisSettings;
use super::map_overlays::{legend, overlays, Overlays};
use crate::analysis::explore::{Axis, GridJob, MapSpec, Metric};
use crate::analysis::recompute::Analysis;
use crate::app::compute::grid_store::{GridStore, GridValues};
use crate::app::plot::axis::{format_value, AxisKind};
use crate::app::plot::drawn::record_plot;
use crate::app::plot::helpers::{is_vertical_swipe, legend_row, log10_grid, log10_tick_label, plot};
use crate::model::params::{ParamId, Params, RoadProfile, PARAMS};
use egui::Ui;
use egui_plot::PlotImage;

/// The most points per axis the view offers (a 512 × 512 map has 262 144 pixels).
pub(super) const MAX_LINK_POINTS: usize = 512;

/// Points on each axis of the coarse preview.
const COARSE_POINTS: usize = 16;

/// The map view's settings.
#[derive(Clone, Debug, PartialEq)]
pub struct MapView {
    /// The horizontal axis.
    pub x: AxisSettings,
    /// The vertical axis.
    pub y: AxisSettings,
    /// What each pixel shows.
    pub metric: Metric,
    /// Colours spaced evenly in log(value).
    pub log_colour: bool,
    /// Draw contour lines.
    pub contours: bool,
}

impl Default for MapView {
    fn default() -> Self {
        Self {
            x: AxisSettings {
                key: ParamId::SpeedKmh,
                from: 20.0,
                to: 150.0,
                points: 128,
                log: false,
            },
            y: AxisSettings {
                key: ParamId::Wavelength,
                from: 0.5,
                to: 20.0,
                points: 128,
                log: true,
            },
            metric: Metric::ZcAmplitude,
            log_colour: true,
            contours: false,
        }
    }
}

impl MapView {
    /// The map of these settings around `params`: the metric's road, every other parameter
    /// as it is; or why there is none.
    pub fn spec(&self, params: &Params, points: Option<usize>) -> Result<MapSpec, String> {
        let x = self
            .x
            .axis(points.unwrap_or(self.x.points).min(self.x.points))?;
        let y = self
            .y
            .axis(points.unwrap_or(self.y.points).min(self.y.points))?;
        let base = Params {
            road_profile: self.metric.spec().road,
            ..*params
        };
        let base = base.check_ranges().map_err(|e| e.to_string())?;
        MapSpec::new(x, y, self.metric, base).map_err(|e| e.to_string())
    }

    /// Draws the settings, the map and its colour bar; a click or a drag sets both
    /// parameters (the new set is returned).
    fn map_ui(
        &mut self,
        ui: &mut Ui,
        params: &Params,
        current: Option<&Analysis>,
        grids: &mut GridStore,
    ) -> Option<Params> {
        self.settings_ui(ui);
        let full = match self.spec(params, None) {
            Ok(spec) => spec,
            Err(message) => {
                ui.colored_label(ui.visuals().error_fg_color, message);
                return None;
            }
        };
        // The coarse map is asked for first, so that it arrives first.
        let coarse = self
            .spec(params, Some(COARSE_POINTS))
            .ok()
            .map(GridJob::Map);
        let full_job = GridJob::Map(full.clone());
        if let Some(job) = &coarse {
            grids.want(job);
        }
        grids.want(&full_job);
        let values = grids.get(&full_job).expect("wanted above");
        let coarse_values = coarse.as_ref().and_then(|job| grids.get(job));
        ui.label(caption(&full, values));
        legend_row(ui, &legend(&self.overlays(values), current));
        let chosen = self.plot_ui(ui, &full, values, coarse_values, params, current);
        chosen.map(|(x, y)| {
            let mut changed = *params;
            changed.set(self.x.key, x);
            changed.set(self.y.key, y);
            changed
        })
    }

    fn settings_ui(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            let label = ui.label("Metric");
            egui::ComboBox::from_id_salt("map metric")
                .selected_text(metric_text(self.metric))
                .show_ui(ui, |ui| {
                    for metric in Metric::ALL {
                        ui.selectable_value(&mut self.metric, metric, metric_text(metric))
                            .on_hover_text(format!("CLI key: --metric {}", metric.spec().key));
                    }
                })
                .response
                .labelled_by(label.id)
                .on_hover_text(format!(
                    "What each pixel shows: a steady-state value on the sinusoid, or an exact RMS on the ISO 8608 random road (its class from the Road controls); CLI key: --metric {}",
                    self.metric.spec().key
                ));
            ui.checkbox(&mut self.log_colour, "log colours")
                .on_hover_text("Space the colours evenly in log(value): small and large values both readable");
            ui.checkbox(&mut self.contours, "contours")
                .on_hover_text("Draw eight contour lines over the map");
        });
        let road = self.metric.spec().road;
        axis_settings_ui(ui, "x", &mut self.x, road);
        axis_settings_ui(ui, "y", &mut self.y, road);
        if self.x.key == self.y.key {
            ui.colored_label(
                ui.visuals().error_fg_color,
                "x and y show the same parameter: choose another for one of them",
            );
        }
        for axis in [&self.x, &self.y] {
            if !applies_on(axis.key, road) {
                let spec = axis.key.spec();
                ui.colored_label(
                    ui.visuals().warn_fg_color,
                    format!(
                        "{} ({}) does not apply on the {}: the map is the same along it. Choose another parameter for that axis.",
                        spec.label,
                        spec.symbol,
                        road_words(road)
                    ),
                );
            }
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn plot_ui(
        &self,
        ui: &mut Ui,
        map: &MapSpec,
        values: &GridValues,
        coarse: Option<&GridValues>,
        params: &Params,
        current: Option<&Analysis>,
    ) -> Option<(f64, f64)> {
        let range = value_range(values, coarse, self.log_colour);
        let scale = ColourScale {
            range,
            log: self.log_colour,
        };
        let unit = self.metric.spec().unit;
        let bar_width = 90.0;
        let plot_width = (ui.available_width() - bar_width).max(120.0);
        let height = (ui.available_height() - 30.0).clamp(160.0, plot_width.max(160.0));
        let full_texture = texture(ui, "map full", map, values, &scale);
        // The preview shows under the full map only while the full map is being computed.
        let coarse = coarse.filter(|_| !values.is_complete());
        let coarse_texture = coarse.and_then(|grid| match &grid.job {
            GridJob::Map(spec) => Some(texture(ui, "map coarse", spec, grid, &scale)),
            _ => None,
        });
        let (x_kind, y_kind) = (kind(self.x.log), kind(self.y.log));
        let mut chosen = None;
        ui.horizontal(|ui| {
            let mut map_plot = plot("map")
                .width(plot_width)
                .height(height)
                .allow_drag(false)
                .allow_zoom(false)
                .x_axis_label(self.x.title())
                .y_axis_label(self.y.title())
                .include_x(self.x.to_plot(self.x.from))
                .include_x(self.x.to_plot(self.x.to))
                .include_y(self.y.to_plot(self.y.from))
                .include_y(self.y.to_plot(self.y.to))
                .label_formatter(|_| None);
            if self.x.log {
                map_plot = map_plot
                    .x_grid_spacer(log10_grid)
                    .x_axis_formatter(log10_tick_label);
            }
            if self.y.log {
                map_plot = map_plot
                    .y_grid_spacer(log10_grid)
                    .y_axis_formatter(log10_tick_label);
            }
            let shown = map_plot.show(ui, |plot_ui| {
                for (spec, handle) in coarse_texture.iter().chain(std::iter::once(&full_texture)) {
                    let (center, size) = image_placement(spec);
                    plot_ui.image(PlotImage::new("map", handle.id(), center, size));
                }
                overlays(&self.overlays(values), plot_ui, map, values, params, current);
            });
            record_plot(ui, "map", &shown, x_kind, y_kind);
            let response = &shown.response;
            if let Some(pointer) = response.hover_pos() {
                let at = shown.transform.value_from_position(pointer);
                let (x, y) = (self.x.value_at_plot(at.x), self.y.value_at_plot(at.y));
                if let Some(text) = hover_text(map, values, x, y) {
                    response.clone().on_hover_text_at_pointer(text);
                }
                if response.clicked() || (response.dragged() && !is_vertical_swipe(response)) {
                    let x = x.clamp(self.x.from, self.x.to);
                    let y = y.clamp(self.y.from, self.y.to);
                    chosen = Some((x, y));
                }
            }
            colour_bar_ui(ui, &scale, unit, height, bar_width);
        });
        chosen
    }

    /// The levels to draw: the metric's critical level (lift-off) always, eight more when
    /// contours are on.
    /// What the overlays need to know of the settings, with the contour levels of `values`.
    fn overlays(&self, values: &GridValues) -> Overlays<'_> {
        Overlays {
            x: &self.x,
            y: &self.y,
            metric: self.metric,
            contours: self.contours,
            levels: self.contour_levels(values),
        }
    }

    fn contour_levels(&self, values: &GridValues) -> Vec<(f64, bool)> {
        let mut levels: Vec<(f64, bool)> = self
            .metric
            .critical_level()
            .map(|level| (level, true))
            .into_iter()
            .collect();
        if self.contours {
            let (lo, hi) = value_range(values, None, self.log_colour);
            let scale = ColourScale {
                range: (lo, hi),
                log: self.log_colour,
            };
            levels.extend((1..=8).map(|k| (scale.value_at(k as f64 / 9.0), false)));
        }
        levels
    }
}

fn kind(log: bool) -> AxisKind {
    if log {
        AxisKind::Log10
    } else {
        AxisKind::Decimal
    }
}

/// Whether parameter `key` changes the metric on `road`: the sinusoid's wavelength and
/// amplitude do not on the random road, the bump's size on neither.
fn applies_on(key: ParamId, road: RoadProfile) -> bool {
    Params {
        road_profile: road,
        ..Params::default()
    }
    .is_used(key)
}

/// The road a metric is computed on, in words.
fn road_words(road: RoadProfile) -> &'static str {
    match road {
        RoadProfile::Random => "ISO 8608 random road",
        _ => "sinusoid",
    }
}

/// A metric in words with its unit and its road.
fn metric_text(metric: Metric) -> String {
    format!("{}, {}", metric.title(), road_words(metric.spec().road))
}

/// The settings of one axis; only the parameters that apply on the metric's `road` are
/// offered.
fn axis_settings_ui(ui: &mut Ui, name: &str, axis: &mut AxisSettings, road: RoadProfile) {
    ui.horizontal_wrapped(|ui| {
        let label = ui.label(format!("{name}:"));
        let before = axis.key;
        egui::ComboBox::from_id_salt(format!("map {name} key"))
            .selected_text(axis.key.spec().symbol)
            .show_ui(ui, |ui| {
                let offered = PARAMS
                    .iter()
                    .filter(|spec| spec.valid.min.is_finite() && applies_on(spec.id, road));
                for spec in offered {
                    ui.selectable_value(
                        &mut axis.key,
                        spec.id,
                        format!("{} — {}", spec.symbol, spec.label),
                    );
                }
            })
            .response
            .labelled_by(label.id)
            .on_hover_text(format!(
                "The parameter along {name}; every other one keeps its value from the controls"
            ));
        if axis.key != before {
            axis.fit_to_key();
        }
        let spec = axis.key.spec();
        let range = spec.valid.min..=spec.valid.max;
        let unit = if spec.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", spec.unit)
        };
        labelled_drag(ui, "from", &mut axis.from, range.clone(), &unit);
        labelled_drag(ui, "to", &mut axis.to, range, &unit);
        labelled_count(ui, "points", &mut axis.points, 2..=MAX_LINK_POINTS);
        ui.checkbox(&mut axis.log, "log")
            .on_hover_text("Space the values evenly in log(value)");
    })
    .response
    .on_hover_text(format!(
        "The {name} axis: its parameter, range ({} valid) and number of points",
        axis.key.spec().valid
    ));
}

/// The hover readout at `(x, y)`: both parameters and the nearest pixel's value.
fn hover_text(map: &MapSpec, values: &GridValues, x: f64, y: f64) -> Option<String> {
    let nearest = |axis: &Axis, value: f64| {
        let position = axis.position(value).round();
        (position >= 0.0 && position <= (axis.count - 1) as f64).then_some(position as usize)
    };
    let (ix, iy) = (nearest(&map.x, x)?, nearest(&map.y, y)?);
    let spec = map.metric.spec();
    let point = ix * map.y.count + iy;
    let value = match values.point(point) {
        None => "not computed yet".to_owned(),
        Some([None]) => format!("no value: {}", values.gap(point).unwrap_or("not finite")),
        Some(point) => format!(
            "{} {}",
            format_value(point[0].unwrap_or(f64::NAN)),
            spec.unit
        ),
    };
    let axis_line = |axis: &Axis, i: usize| {
        let key = axis.keys[0].spec();
        format!(
            "{} = {} {}",
            key.symbol,
            format_value(axis.value(i)),
            key.unit
        )
    };
    Some(format!(
        "{}\n{}\n{} = {value}\n(click to set both)",
        axis_line(&map.x, ix),
        axis_line(&map.y, iy),
        spec.label
    ))
}

/// The line above the map: what it shows and how far it is.
fn caption(map: &MapSpec, values: &GridValues) -> String {
    let road = match map.metric.spec().road {
        RoadProfile::Random => format!("on the ISO 8608 class {} road", map.base.road_class.key()),
        _ => "steady state on the sinusoid".to_owned(),
    };
    let progress = if values.is_complete() {
        String::new()
    } else {
        format!(" — computing, {:.0} %", 100.0 * values.fraction_done())
    };
    let gaps = match values.gaps() {
        Some((count, reason)) => format!(" — {count} without value (blank), e.g. {reason}"),
        None => String::new(),
    };
    format!(
        "{} {road}, {}×{} points{progress}{gaps}",
        map.metric.title(),
        map.x.count,
        map.y.count
    )
}

impl CentralView for MapView {
    const INFO: ViewInfo = ViewInfo::standalone(
        "map",
        "Map",
        "One metric over two parameters: where the car resonates, and how that moves",
    );

    fn ui(&mut self, ui: &mut Ui, context: &mut ViewContext<'_, '_>) {
        scrolled_view(ui, Self::INFO.key, |ui| {
            if let Some(params) = self.map_ui(ui, context.params, context.current, context.grids) {
                context.choose(params);
            }
        });
    }

    /// The batch file the CLI's `map` writes (see [`map_file`]).
    fn csv(&self, context: &mut ViewContext<'_, '_>) -> String {
        self.spec(context.params, None)
            .map(|map| map_file(&map, context.grids))
            .unwrap_or_default()
    }
}
