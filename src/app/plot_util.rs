//! Helpers shared by the plots: colours, point reduction, number and axis formatting.

use egui::Color32;
use egui_plot::{GridInput, GridMark, HoverPosition, Legend, Plot};
use std::ops::RangeInclusive;

/// Colour of the pinned (ghost) run.
pub const GHOST_COLOR: Color32 = Color32::from_gray(150);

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

/// A number with four significant digits (trailing zeros dropped), in scientific notation when
/// very small or large: `3.889`, `0.3`, `22741`, `1.5e-5`.
pub fn format_value(value: f64) -> String {
    if value == 0.0 || !value.is_finite() {
        return format!("{value}");
    }
    let magnitude = value.abs().log10().floor() as i32;
    if (-3..5).contains(&magnitude) {
        let decimals = (3 - magnitude).max(0) as usize;
        trim_zeros(&format!("{value:.decimals$}")).to_owned()
    } else {
        let formatted = format!("{value:.3e}");
        match formatted.split_once('e') {
            Some((mantissa, exponent)) => format!("{}e{exponent}", trim_zeros(mantissa)),
            None => formatted,
        }
    }
}

/// `1.500` → `1.5`, `2.000` → `2`; integers are left alone.
fn trim_zeros(number: &str) -> &str {
    if number.contains('.') {
        number.trim_end_matches('0').trim_end_matches('.')
    } else {
        number
    }
}

/// Grid lines at 1, 2 and 5 times powers of ten. egui_plot's default uses powers of ten only,
/// which leaves a short plot with a single labelled line.
pub fn decimal_grid(input: GridInput) -> Vec<GridMark> {
    let (lo, hi) = input.bounds;
    let base = input.base_step_size;
    if !(base > 0.0 && lo.is_finite() && hi.is_finite() && hi > lo) {
        return Vec::new();
    }
    // Nested steps from the smallest 1, 2 or 5 times a power of ten that is at least `base`:
    // 1 → 5 → 10 → 50 → 100, 2 → 10 → 50 → … or 5 → 10 → 50 → …, each a multiple of the one
    // before, so that the labelled lines are evenly spaced (and halves of a decade can carry a
    // label, which a short plot needs). Each mark gets the largest step it is a multiple of,
    // which sets its line strength and whether it is labelled.
    let decade = 10f64.powf(base.log10().floor());
    let first = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|multiple| multiple * decade)
        .find(|&step| step >= base)
        .unwrap_or(10.0 * decade);
    let mut steps = vec![first];
    while steps.len() < 5 {
        let last = steps[steps.len() - 1];
        let mantissa = last / 10f64.powf(last.log10().floor());
        let factor = if (mantissa - 5.0).abs() < 0.01 {
            2.0
        } else {
            5.0
        };
        steps.push(last * factor);
    }
    let minor = steps[0];
    if (hi - lo) / minor > 4000.0 {
        return Vec::new();
    }
    let is_multiple = |value: f64, step: f64| {
        let ratio = value / step;
        (ratio - ratio.round()).abs() < 1e-6
    };
    ((lo / minor).ceil() as i64..=(hi / minor).floor() as i64)
        .map(|i| {
            let value = i as f64 * minor;
            let step_size = steps
                .iter()
                .rev()
                .copied()
                .find(|&step| is_multiple(value, step))
                .unwrap_or(minor);
            GridMark { value, step_size }
        })
        .collect()
}

/// Tick labels for [`decimal_grid`] (egui_plot's default rounds to the decimals of a power of
/// ten, which prints 0.5 as "0").
pub fn decimal_tick_label(mark: GridMark, _range: &RangeInclusive<f64>) -> String {
    format_value(mark.value)
}

/// Grid lines for an axis that shows `log10 f`: a strong line at each decade, faint ones at
/// 2…9 times it (egui_plot has no logarithmic axis, so the FRF plots `log10 f`).
pub fn log10_grid(input: GridInput) -> Vec<GridMark> {
    let (lo, hi) = input.bounds;
    if !(lo.is_finite() && hi.is_finite()) || hi - lo > 12.0 {
        return Vec::new();
    }
    let mut marks = Vec::new();
    for decade in (lo.floor() as i32)..=(hi.ceil() as i32) {
        let base = f64::from(decade);
        marks.push(GridMark {
            value: base,
            step_size: 1.0,
        });
        for multiple in 2..=9 {
            let value = base + f64::from(multiple).log10();
            if (lo..=hi).contains(&value) {
                marks.push(GridMark {
                    value,
                    step_size: 0.1,
                });
            }
        }
    }
    marks
}

/// Tick labels for a `log10 f` axis: the frequency itself at decades and at 2 and 5 times them.
pub fn log10_tick_label(mark: GridMark, _range: &RangeInclusive<f64>) -> String {
    let mantissa = 10f64.powf(mark.value - mark.value.floor());
    let labelled =
        mark.step_size >= 1.0 || (mantissa - 2.0).abs() < 1e-6 || (mantissa - 5.0).abs() < 1e-6;
    if labelled {
        format_value(10f64.powf(mark.value))
    } else {
        String::new()
    }
}

/// A hover readout naming the curve and both coordinates with their units; `x_log10` undoes
/// the `log10 f` of the FRF plot.
pub fn hover_label(
    x_name: &'static str,
    x_unit: &'static str,
    y_name: String,
    y_unit: &'static str,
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
            "{heading}{x_name} = {} {x_unit}\n{y_name} = {} {y_unit}",
            format_value(x),
            format_value(point.y)
        ))
    }
}

/// A plot with the app's grid and, if `with_legend`, its legend (small, so that it hides
/// little of a short plot).
pub fn plot<'a>(id_salt: impl egui::AsIdSalt, with_legend: bool) -> Plot<'a> {
    let plot = Plot::new(id_salt)
        .x_grid_spacer(decimal_grid)
        .y_grid_spacer(decimal_grid)
        .x_axis_formatter(decimal_tick_label)
        .y_axis_formatter(decimal_tick_label);
    if with_legend {
        plot.legend(legend())
    } else {
        plot
    }
}

/// The legend every plot uses, its entries in the order the curves are drawn (the sweep
/// values ascending, not sorted as text).
pub fn legend() -> Legend {
    Legend::default()
        .follow_insertion_order(true)
        .background_alpha(0.6)
        .text_style(egui::TextStyle::Small)
}

#[cfg(test)]
mod tests {
    use super::*;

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
    fn envelope_honours_the_window_and_the_skipped_sample() {
        let x = [0.0, 1.0, 2.0, 3.0];
        let y = [9.0, 1.0, 2.0, 3.0];
        assert_eq!(envelope(&x, &y, 0.0, 2.0, 1), vec![[1.0, 1.0], [2.0, 2.0]]);
    }

    #[test]
    fn decimal_grid_levels_nest() {
        for base in [0.004, 0.0013, 0.03, 7.0] {
            let marks = decimal_grid(GridInput {
                bounds: (-1000.0 * base, 1000.0 * base),
                base_step_size: base,
            });
            let mut steps: Vec<f64> = marks.iter().map(|mark| mark.step_size).collect();
            steps.sort_by(f64::total_cmp);
            steps.dedup();
            assert!(steps[0] >= base);
            for pair in steps.windows(2) {
                let ratio = pair[1] / pair[0];
                assert!((ratio - ratio.round()).abs() < 1e-9, "{steps:?}");
            }
        }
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
