//! Helpers shared by the plots: colours, point reduction, number and axis formatting.

use crate::app::plot::axis::{grid_x, grid_y, tick_label, Scale};
// Number formatting and the log10 axes belong to the axes; the plots find them here as well.
pub use crate::app::plot::axis::{format_value, log10_grid, log10_tick_label};
use egui::Color32;
use egui_plot::{HoverPosition, Plot};

/// Colour of secondary marks (natural frequencies).
pub const GHOST_COLOR: Color32 = Color32::from_gray(150);

/// Colour of the pinned run: a mid grey (legible on the light and the dark theme), drawn dashed and on top of the others, so that it
/// stays visible where it coincides with a sweep curve.
pub const PINNED_COLOR: Color32 = Color32::from_gray(120);

/// Colour of the viscous-equivalent car when it is the pinned run: vermilion (Okabe–Ito),
/// apart from the current run's blue and from the grey of a pinned run of the same car.
pub const EQUIVALENT_COLOR: Color32 = Color32::from_rgb(213, 94, 0);

/// Colours of the current run and of the sweep values, in order (colour-blind-safe Okabe–Ito).
pub const RUN_COLORS: [Color32; 4] = [
    Color32::from_rgb(0, 114, 178),
    Color32::from_rgb(230, 159, 0),
    Color32::from_rgb(0, 158, 115),
    Color32::from_rgb(204, 121, 167),
];

/// Colours of the eight FRF entries when only one run is shown.
pub const ENTRY_COLORS: [Color32; 8] = [
    Color32::from_rgb(0, 114, 178),
    Color32::from_rgb(86, 180, 233),
    Color32::from_rgb(213, 94, 0),
    Color32::from_rgb(230, 159, 0),
    Color32::from_rgb(0, 158, 115),
    Color32::from_rgb(120, 200, 80),
    Color32::from_rgb(204, 121, 167),
    Color32::from_rgb(160, 60, 200),
];

/// Colour of markers for the excitation frequency v/l.
pub const EXCITATION_COLOR: Color32 = Color32::from_rgb(220, 50, 32);

/// At most about this many points of one curve reach the tessellator: a minimum and a maximum
/// per pixel column of a half-width plot. A 20 s record at 1 kHz has 20 001 samples; drawing
/// them all would cost more than the recompute.
pub const MAX_POINTS: usize = 600;

/// The samples `(x[k], y[k])` with `x[k]` in `[x_min, x_max]` (`x` ascending), reduced to the
/// minimum and maximum of each bucket when there are more than [`MAX_POINTS`], so that peaks
/// survive the reduction. `first` skips the leading samples (an unbounded value at t = 0).
pub fn envelope(x: &[f64], y: &[f64], x_min: f64, x_max: f64, first: usize) -> Vec<[f64; 2]> {
    let len = x.len().min(y.len());
    let start = x[..len].partition_point(|&v| v < x_min).max(first);
    let end = x[..len].partition_point(|&v| v <= x_max);
    if start >= end {
        return Vec::new();
    }
    let count = end - start;
    if count <= MAX_POINTS {
        return (start..end).map(|k| [x[k], y[k]]).collect();
    }
    let bucket = count.div_ceil(MAX_POINTS / 2);
    let mut points = Vec::with_capacity(MAX_POINTS + 2);
    let mut k = start;
    while k < end {
        let stop = (k + bucket).min(end);
        let (mut lo, mut hi) = (k, k);
        for j in k..stop {
            if y[j] < y[lo] {
                lo = j;
            }
            if y[j] > y[hi] {
                hi = j;
            }
        }
        let (first_index, second_index) = if lo <= hi { (lo, hi) } else { (hi, lo) };
        points.push([x[first_index], y[first_index]]);
        if second_index != first_index {
            points.push([x[second_index], y[second_index]]);
        }
        k = stop;
    }
    points
}

/// At most about this many points of a parametric curve (a phase portrait) are drawn. It cannot
/// be reduced by min/max buckets, and an even stride turns the fast wheel-hop transient into
/// polygons, so the limit is high: the default 20 s at 200 Hz is drawn in full.
pub const MAX_PARAMETRIC_POINTS: usize = 4096;

/// The pairs `(a[k], b[k])` for `k` in `range`, thinned to at most about
/// [`MAX_PARAMETRIC_POINTS`] by an even stride.
pub fn thinned_pairs(a: &[f64], b: &[f64], range: std::ops::Range<usize>) -> Vec<[f64; 2]> {
    let end = range.end.min(a.len()).min(b.len());
    let start = range.start.min(end);
    let stride = (end - start).div_ceil(MAX_PARAMETRIC_POINTS).max(1);
    (start..end).step_by(stride).map(|k| [a[k], b[k]]).collect()
}

/// A hover readout naming the curve and both coordinates in the units of the axes they are
/// read against (mm and mm/s where the axes show mm and mm/s); `x_log10` undoes the `log10 f`
/// of the FRF plots.
pub fn hover_label(
    x_name: &'static str,
    x_scale: Scale,
    y_name: String,
    y_scale: Scale,
    x_log10: bool,
) -> impl Fn(&HoverPosition<'_>) -> Option<String> {
    move |position| {
        let (curve, point) = match position {
            HoverPosition::NearDataPoint {
                plot_name,
                position,
                ..
            } => (*plot_name, *position),
            HoverPosition::Elsewhere { position } => ("", *position),
        };
        let x = if x_log10 {
            10f64.powf(point.x)
        } else {
            point.x
        };
        let heading = if curve.is_empty() {
            String::new()
        } else {
            format!("{curve}\n")
        };
        Some(format!(
            "{heading}{x_name} = {}\n{y_name} = {}",
            with_unit(x, &x_scale.unit()),
            with_unit(point.y, &y_scale.unit())
        ))
    }
}

/// A value as drawn with its unit (none for a ratio).
pub fn with_unit(value: f64, unit: &str) -> String {
    if unit.is_empty() {
        format_value(value)
    } else {
        format!("{} {unit}", format_value(value))
    }
}

/// A plot with the app's grids and tick labels (see `plot_axis`). Its legend is not drawn
/// over the data: the views put a [`legend_row`] above their plots.
///
/// The mouse wheel scrolls the view, not the plot: egui_plot pans a plot under a turning wheel
/// (and leaves its automatic bounds) while the scroll area around it scrolls too, so scrolling
/// down a view shifted every plot that passed under the pointer. Zooming (Ctrl and the wheel, or
/// a pinch) and dragging where a view allows it still move a plot; a double click resets it.
pub fn plot<'a>(id_salt: impl egui::AsIdSalt) -> Plot<'a> {
    Plot::new(id_salt)
        .allow_scroll(false)
        // A vertical swipe scrolls the view (see `swipe_scrolls`): the plot pans only along x.
        .allow_drag([true, false])
        .x_grid_spacer(grid_x)
        .y_grid_spacer(grid_y)
        .x_axis_formatter(tick_label)
        .y_axis_formatter(tick_label)
}

/// Whether `response` is being dragged by a finger mostly up or down: a swipe that scrolls the
/// view rather than moving the time cursor or panning the plot. A tap or a drag along the
/// plot is not one, nor anything done with a mouse; a finger that has not moved yet is (the
/// plot's drag starts at the touch, before its direction is known).
pub fn is_vertical_swipe(response: &egui::Response) -> bool {
    // The frame that lifts the finger still reports the drag, with the touch already gone.
    let by_finger = response.ctx.input(|input| {
        input.any_touches()
            || input.events.iter().any(|event| {
                matches!(
                    event,
                    egui::Event::Touch {
                        phase: egui::TouchPhase::End | egui::TouchPhase::Cancel,
                        ..
                    }
                )
            })
    });
    response.dragged()
        && by_finger
        && response
            .total_drag_delta()
            .is_some_and(|moved| moved.y.abs() >= moved.x.abs())
}

/// Scrolls the view `ui` is in by a vertical swipe over the plot of `response` (see
/// [`is_vertical_swipe`]), as a swipe between the plots does.
pub fn swipe_scrolls(ui: &egui::Ui, response: &egui::Response) {
    if is_vertical_swipe(response) {
        let moved = ui.input(|input| input.pointer.delta());
        ui.scroll_with_delta(egui::vec2(0.0, moved.y));
    }
}

/// How a legend entry's sample is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Swatch {
    /// A line segment, dashed or solid.
    Line {
        /// Its colour.
        color: Color32,
        /// Its width, points.
        width: f32,
        /// Whether it is dashed.
        dashed: bool,
    },
    /// A filled dot (markers).
    Marker(Color32),
    /// A shaded block (a frequency band).
    Band(Color32),
}

/// One entry of a [`legend_row`].
#[derive(Clone, Debug, PartialEq)]
pub struct LegendEntry {
    /// The text.
    pub name: String,
    /// The sample drawn before it.
    pub swatch: Swatch,
}

impl LegendEntry {
    /// A solid line's entry.
    pub fn line(name: impl Into<String>, color: Color32) -> Self {
        Self {
            name: name.into(),
            swatch: Swatch::Line {
                color,
                width: 1.6,
                dashed: false,
            },
        }
    }

    /// A dashed line's entry.
    pub fn dashed(name: impl Into<String>, color: Color32) -> Self {
        Self {
            name: name.into(),
            swatch: Swatch::Line {
                color,
                width: 1.2,
                dashed: true,
            },
        }
    }
}

/// The colour of a swatch.
fn swatch_colour(swatch: Swatch) -> Color32 {
    match swatch {
        Swatch::Line { color, .. } | Swatch::Marker(color) | Swatch::Band(color) => color,
    }
}

/// Whether a colour is too light to be seen on the light theme's background.
fn is_pale(colour: Color32) -> bool {
    let [r, g, b, _] = colour.to_srgba_unmultiplied();
    u32::from(r) + u32::from(g) + u32::from(b) > 600
}

/// The legend as a wrapped row of samples and names above a plot: it never hides data, however
/// many curves a sweep draws (egui_plot's legend sits inside the plot frame).
pub fn legend_row(ui: &mut egui::Ui, entries: &[LegendEntry]) {
    ui.horizontal_wrapped(|ui| {
        ui.spacing_mut().item_spacing.x = 4.0;
        for entry in entries {
            let (rect, _) = ui.allocate_exact_size(egui::vec2(22.0, 12.0), egui::Sense::hover());
            let painter = ui.painter();
            let (left, right) = (rect.left_center(), rect.right_center());
            // A pale sample (the map's white lines) is drawn on dark, as over the map, so
            // that the light theme does not hide it.
            if is_pale(swatch_colour(entry.swatch)) && !ui.visuals().dark_mode {
                painter.rect_filled(rect, 2.0, Color32::from_gray(70));
            }
            match entry.swatch {
                Swatch::Line {
                    color,
                    width,
                    dashed,
                } => {
                    let stroke = egui::Stroke::new(width, color);
                    if dashed {
                        painter.extend(egui::Shape::dashed_line(&[left, right], stroke, 5.0, 3.0));
                    } else {
                        painter.line_segment([left, right], stroke);
                    }
                }
                Swatch::Marker(color) => {
                    painter.circle_filled(rect.center(), 4.0, color);
                }
                Swatch::Band(color) => {
                    painter.rect_filled(rect.shrink2(egui::vec2(1.0, 2.0)), 1.0, color);
                }
            }
            ui.label(egui::RichText::new(&entry.name).small());
            ui.add_space(8.0);
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use egui_plot::GridInput;

    #[test]
    fn log_grid_marks_stay_inside_the_bounds() {
        // 0.1 … 100 Hz with a little margin: no decade below 0.1 Hz or above 100 Hz.
        let marks = log10_grid(GridInput {
            bounds: (-1.05, 2.05),
            base_step_size: 0.01,
        });
        assert!(marks
            .iter()
            .all(|mark| (-1.05..=2.05).contains(&mark.value)));
        let decades: Vec<f64> = marks
            .iter()
            .filter(|mark| mark.step_size == 1.0)
            .map(|mark| mark.value)
            .collect();
        assert_eq!(decades, vec![-1.0, 0.0, 1.0, 2.0]);
    }

    #[test]
    fn envelope_keeps_the_extremes_of_a_long_record() {
        let x: Vec<f64> = (0..20_001).map(|k| k as f64 * 1e-3).collect();
        let y: Vec<f64> = x.iter().map(|t| (40.0 * t).sin()).collect();
        let points = envelope(&x, &y, 0.0, 20.0, 0);
        assert!(points.len() <= MAX_POINTS + 2);
        let max = points.iter().fold(f64::MIN, |m, p| m.max(p[1]));
        assert!((max - 1.0).abs() < 1e-3, "{max}");
    }

    #[test]
    fn envelope_keeps_each_buckets_first_extremes_in_order() {
        // 1000 samples in buckets of 4: the reduction is checked bucket by bucket against
        // the extremes found by sorting, ties resolved to the first occurrence.
        let x: Vec<f64> = (0..1000).map(f64::from).collect();
        // Values 0 to 4 with many ties within a bucket (0, 0, 1, 2 first).
        let y: Vec<f64> = (0..1000_u32).map(|k| f64::from(k * 2 % 13 / 3)).collect();
        let points = envelope(&x, &y, 0.0, 999.0, 0);
        let mut expected = Vec::new();
        for start in (0..1000).step_by(4) {
            let mut indices: Vec<usize> = (start..(start + 4).min(1000)).collect();
            indices.sort_by(|&a, &b| y[a].total_cmp(&y[b]).then(a.cmp(&b)));
            let lo = indices[0];
            let top = y[*indices.last().unwrap()];
            let hi = *indices.iter().find(|&&k| y[k] == top).unwrap();
            let mut pair = vec![lo.min(hi), lo.max(hi)];
            pair.dedup();
            expected.extend(pair.into_iter().map(|k| [x[k], y[k]]));
        }
        assert_eq!(points, expected);
    }

    #[test]
    fn envelope_honours_the_window_and_the_skipped_sample() {
        let x = [0.0, 1.0, 2.0, 3.0];
        let y = [9.0, 1.0, 2.0, 3.0];
        assert_eq!(envelope(&x, &y, 0.0, 2.0, 1), vec![[1.0, 1.0], [2.0, 2.0]]);
    }

    #[test]
    fn numbers_keep_four_significant_digits() {
        assert_eq!(format_value(3.888_888), "3.889");
        assert_eq!(format_value(22741.0), "22741");
        assert_eq!(format_value(1.5e-5), "1.5e-5");
        assert_eq!(format_value(0.3), "0.3");
        assert_eq!(format_value(1.0), "1");
    }
}
