//! Axes the reader can read: a display scale (mm, mrad, kN, …) chosen from the data's range,
//! a grid whose labelled marks egui_plot actually labels, and tick texts that keep their
//! significant digits.
//!
//! egui_plot labels a grid mark only if its `step_size` spans more than 20 points on the y
//! axis (60 on the x axis), and a nested 1–5–10 grid on a short plot can leave just the zero
//! mark with a step that large: the plot then shows a single `0`. [`grid_x`] and [`grid_y`]
//! therefore pick the label step from the plot's size in points and hand egui_plot a
//! `step_size` that passes its test for exactly the marks that should carry a label.

use egui_plot::{GridInput, GridMark};
use std::ops::RangeInclusive;

/// egui_plot's default minimum grid spacing, points: its `base_step_size` is this many points
/// of the axis in plot units. No plot of the app changes it.
const GRID_SPACING_MIN_PT: f64 = 8.0;

/// How far apart labelled marks lie on one axis, points.
#[derive(Clone, Copy, Debug, PartialEq)]
struct LabelSpacing {
    /// The label step is the smallest nice step at least this far apart.
    preferred_pt: f64,
    /// When that leaves fewer than three labels, a smaller step down to this spacing is taken.
    fallback_pt: f64,
    /// The spacing reported to egui_plot for a labelled mark: above its fade-in range (20–30
    /// points on y, 60–80 on x), so that every label is drawn at full strength.
    reported_pt: f64,
    /// egui_plot's own threshold below which it drops a label.
    egui_min_pt: f64,
}

/// Tick labels along x are as wide as their text: they need more room than along y.
const X_SPACING: LabelSpacing = LabelSpacing {
    preferred_pt: 70.0,
    fallback_pt: 44.0,
    reported_pt: 81.0,
    egui_min_pt: 60.0,
};

/// Tick labels along y are one text line apart at least.
const Y_SPACING: LabelSpacing = LabelSpacing {
    preferred_pt: 24.0,
    fallback_pt: 15.0,
    reported_pt: 31.0,
    egui_min_pt: 20.0,
};

/// Fewest labelled marks an axis should carry.
const MIN_LABELS: usize = 3;

/// The number of multiples of `step` in `[lo, hi]` (with a tolerance for rounding).
fn multiples_in(lo: f64, hi: f64, step: f64) -> usize {
    let first = (lo / step - 1e-9).ceil();
    let last = (hi / step + 1e-9).floor();
    if last >= first {
        (last - first) as usize + 1
    } else {
        0
    }
}

/// Nice steps 1, 2, 2.5 and 5 times powers of ten, ascending, from the decade of `from`.
fn nice_steps(from: f64) -> impl Iterator<Item = f64> {
    let decade = from.log10().floor() as i32;
    (decade - 1..decade + 4).flat_map(|exponent| {
        let power = 10f64.powi(exponent);
        [1.0, 2.0, 2.5, 5.0].map(|mantissa| mantissa * power)
    })
}

/// The label step for an axis showing `[lo, hi]` at `value_per_pt`: the smallest nice step at
/// least `preferred_pt` apart, or, if that labels fewer than three marks, the largest smaller
/// one still `fallback_pt` apart that labels three.
fn label_step(lo: f64, hi: f64, value_per_pt: f64, spacing: LabelSpacing) -> f64 {
    let preferred = nice_steps(value_per_pt * spacing.preferred_pt)
        .find(|&step| step / value_per_pt >= spacing.preferred_pt)
        .unwrap_or(value_per_pt * spacing.preferred_pt);
    if multiples_in(lo, hi, preferred) >= MIN_LABELS {
        return preferred;
    }
    nice_steps(value_per_pt * spacing.fallback_pt)
        .filter(|&step| step < preferred && step / value_per_pt >= spacing.fallback_pt)
        .filter(|&step| multiples_in(lo, hi, step) >= MIN_LABELS)
        .last()
        .unwrap_or(preferred)
}

/// The grid lines between labels: a quarter of a step of 2 (0.5, 1, 1.5), a fifth otherwise.
fn minor_step(label: f64) -> f64 {
    let mantissa = label / 10f64.powf(label.log10().floor());
    if (mantissa - 2.0).abs() < 1e-6 {
        label / 4.0
    } else {
        label / 5.0
    }
}

/// The marks of one axis; see the module's introduction.
fn decimal_marks(input: GridInput, spacing: LabelSpacing) -> Vec<GridMark> {
    let (lo, hi) = input.bounds;
    let base = input.base_step_size;
    if !(base > 0.0 && base.is_finite() && lo.is_finite() && hi.is_finite() && hi > lo) {
        return Vec::new();
    }
    let value_per_pt = base / GRID_SPACING_MIN_PT;
    let label = label_step(lo, hi, value_per_pt, spacing);
    let reported = label.max(value_per_pt * spacing.reported_pt);
    let mut minor = minor_step(label);
    if (hi - lo) / minor > 4000.0 {
        minor = label;
        if (hi - lo) / minor > 4000.0 {
            return Vec::new();
        }
    }
    let per_label = (label / minor).round() as i64;
    let first = (lo / minor - 1e-9).ceil() as i64;
    let last = (hi / minor + 1e-9).floor() as i64;
    (first..=last)
        .map(|i| {
            // Multiples of the label step are computed from it, not from the minor step, so
            // that 3 × 0.1 prints as 0.3.
            let labelled = i.rem_euclid(per_label) == 0;
            if labelled {
                GridMark {
                    value: (i / per_label) as f64 * label,
                    step_size: reported,
                }
            } else {
                GridMark {
                    value: i as f64 * minor,
                    step_size: minor,
                }
            }
        })
        .collect()
}

/// The x axis's grid spacer (see the module's introduction).
pub fn grid_x(input: GridInput) -> Vec<GridMark> {
    decimal_marks(input, X_SPACING)
}

/// The y axis's grid spacer (see the module's introduction).
pub fn grid_y(input: GridInput) -> Vec<GridMark> {
    decimal_marks(input, Y_SPACING)
}

/// A tick label with as many decimals as the visible range needs (so that neighbouring labels
/// differ), trailing zeros dropped; scientific notation far from 1.
pub fn tick_label(mark: GridMark, range: &RangeInclusive<f64>) -> String {
    tick_text(mark.value, range.end() - range.start())
}

/// [`tick_label`] of `value` on an axis spanning `span`.
pub fn tick_text(value: f64, span: f64) -> String {
    if !value.is_finite() {
        return format!("{value}");
    }
    // No axis shows more than 50 labels: a fiftieth of the span is the finest label step.
    let resolution = (span.abs() / 50.0).max(f64::MIN_POSITIVE);
    if value.abs() < resolution * 1e-3 {
        return "0".to_owned();
    }
    let decimals = (-resolution.log10()).ceil().max(0.0);
    let magnitude = value.abs().log10().floor();
    if decimals > 6.0 || magnitude >= 6.0 {
        // Scientific, with the mantissa digits the resolution asks for.
        let digits = (magnitude - resolution.log10().floor()).clamp(0.0, 12.0) as usize;
        let formatted = format!("{value:.digits$e}");
        return match formatted.split_once('e') {
            Some((mantissa, exponent)) => format!("{}e{exponent}", trim_zeros(mantissa)),
            None => formatted,
        };
    }
    let decimals = decimals as usize;
    trim_zeros(&format!("{value:.decimals$}")).to_owned()
}

/// SI prefixes from nano to giga, by power of a thousand.
const PREFIXES: [(i32, &str); 7] = [
    (-9, "n"),
    (-6, "µ"),
    (-3, "m"),
    (0, ""),
    (3, "k"),
    (6, "M"),
    (9, "G"),
];

/// How an axis draws a quantity: its SI values times `factor`, in `prefix` + SI unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scale {
    /// Drawn value = SI value × factor.
    pub factor: f64,
    /// The SI prefix of the drawn unit (`m` for mm, `k` for kN, empty for the SI unit).
    pub prefix: &'static str,
    /// The SI unit of the data (`m`, `rad`, `N`, `m/s²`, …).
    pub si_unit: &'static str,
}

impl Scale {
    /// The SI unit itself, whatever the data (for units a prefix does not suit: Hz, 1/s, –).
    pub fn si(si_unit: &'static str) -> Self {
        Self {
            factor: 1.0,
            prefix: "",
            si_unit,
        }
    }

    /// The scale for data reaching `max_abs` (in SI units): the SI unit when that lies in
    /// [0.1, 1000), else the prefix that brings it into [0.1, 100) (5e−3 m → 5 mm, 2e−4 rad →
    /// 0.2 mrad, 3e4 N → 30 kN). No data (or none finite) keeps the SI unit.
    pub fn pick(si_unit: &'static str, max_abs: f64) -> Self {
        if !(max_abs.is_finite() && max_abs > 0.0) || (0.1..1000.0).contains(&max_abs) {
            return Self::si(si_unit);
        }
        let exponent = 3 * ((max_abs.log10() + 1.0).floor() as i32).div_euclid(3);
        let (power, prefix) = PREFIXES
            .iter()
            .copied()
            .min_by_key(|(power, _)| (power - exponent).abs())
            .unwrap_or((0, ""));
        Self {
            factor: 10f64.powi(-power),
            prefix,
            si_unit,
        }
    }

    /// The drawn unit, e.g. `mm`.
    pub fn unit(&self) -> String {
        self.unit_of(self.si_unit)
    }

    /// Another SI unit with this scale's prefix (an axis showing `m/m` and `rad/m` together).
    pub fn unit_of(&self, si_unit: &str) -> String {
        format!("{}{si_unit}", self.prefix)
    }

    /// An SI value as drawn.
    pub fn apply(self, value_si: f64) -> f64 {
        value_si * self.factor
    }
}

/// The largest finite magnitude among `values` (0 without any).
pub fn max_abs<'v>(values: impl IntoIterator<Item = &'v f64>) -> f64 {
    values
        .into_iter()
        .filter(|value| value.is_finite())
        .fold(0.0, |max, value| max.max(value.abs()))
}

/// Which grid an axis uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AxisKind {
    /// [`grid_x`]/[`grid_y`] with [`tick_label`].
    Decimal,
    /// `log10` of the value, labelled with the value (see [`log10_grid`]).
    Log10,
}

/// Roughly how wide a tick label is drawn, points (the body font's digits are about 7 points
/// wide, a minus sign or a point a little less).
fn approximate_width_pt(text: &str) -> f64 {
    7.0 * text.chars().count() as f64 + 8.0
}

/// The texts egui_plot draws as tick labels for `marks` (a copy of its rule: a non-empty text
/// whose step spans more than its threshold and, along x, more than the text's width).
fn drawn_labels(
    marks: &[GridMark],
    format: impl Fn(GridMark) -> String,
    value_per_pt: f64,
    along_x: bool,
) -> Vec<String> {
    let spacing = if along_x { X_SPACING } else { Y_SPACING };
    marks
        .iter()
        .filter_map(|&mark| {
            let text = format(mark);
            let spacing_pt = mark.step_size / value_per_pt;
            let room = if along_x {
                approximate_width_pt(&text)
            } else {
                16.0
            };
            (!text.is_empty() && spacing_pt > spacing.egui_min_pt && spacing_pt >= room)
                .then_some(text)
        })
        .collect()
}

/// The tick labels one axis draws over `bounds` at `value_per_pt`.
pub fn axis_labels(
    kind: AxisKind,
    bounds: (f64, f64),
    value_per_pt: f64,
    along_x: bool,
) -> Vec<String> {
    let input = GridInput {
        bounds,
        base_step_size: value_per_pt * GRID_SPACING_MIN_PT,
    };
    let range = bounds.0..=bounds.1;
    match kind {
        AxisKind::Decimal => {
            let marks = if along_x {
                grid_x(input)
            } else {
                grid_y(input)
            };
            drawn_labels(
                &marks,
                |mark| tick_label(mark, &range),
                value_per_pt,
                along_x,
            )
        }
        AxisKind::Log10 => {
            let marks = log10_grid(input);
            drawn_labels(
                &marks,
                |mark| log10_tick_label(mark, &range),
                value_per_pt,
                along_x,
            )
        }
    }
}

/// A number with four significant digits (trailing zeros dropped), in scientific notation when
/// very small or large: `3.889`, `0.3`, `22741`, `1.5e-5`.
pub fn format_value(value: f64) -> String {
    if value == 0.0 {
        // Never "-0".
        return "0".to_owned();
    }
    if !value.is_finite() {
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
pub fn trim_zeros(number: &str) -> &str {
    if number.contains('.') {
        number.trim_end_matches('0').trim_end_matches('.')
    } else {
        number
    }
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
        // egui_plot draws a mark's label even outside the plot's bounds, where it lands on the
        // neighbouring plot's axis (a stray `0.01` beside `20` of a time axis): only marks
        // inside the bounds.
        if (lo..=hi).contains(&base) {
            marks.push(GridMark {
                value: base,
                step_size: 1.0,
            });
        }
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

#[cfg(test)]
mod tests {
    use super::*;

    /// The y labels of an axis over `[lo, hi]` drawn `height_pt` tall.
    fn y_labels(lo: f64, hi: f64, height_pt: f64) -> Vec<String> {
        axis_labels(AxisKind::Decimal, (lo, hi), (hi - lo) / height_pt, false)
    }

    fn distinct(labels: &[String]) -> usize {
        let mut sorted = labels.to_vec();
        sorted.sort();
        sorted.dedup();
        sorted.len()
    }

    #[test]
    fn short_axes_carry_three_labels() {
        // ±0.005 (zc in m), ±2e-4 (θ in rad), 0…3e4 (a tire load in N), with egui_plot's 5 %
        // margin, on plots 70 to 400 points tall.
        for (lo, hi) in [(-0.005, 0.005), (-2e-4, 2e-4), (0.0, 3e4)] {
            let margin = 0.05 * (hi - lo);
            for height in [70.0, 90.0, 130.0, 250.0, 400.0] {
                let labels = y_labels(lo - margin, hi + margin, height);
                assert!(
                    labels.len() >= 3 && distinct(&labels) == labels.len(),
                    "[{lo}, {hi}] at {height} pt: {labels:?}"
                );
            }
        }
    }

    #[test]
    fn labels_of_a_short_axis_are_the_expected_steps() {
        // ±0.0055 over 90 points: a point is 1.22e-4, 24 points are 0.00293, so 0.0025 is too
        // close and 0.005 (41 points) is the label step: −0.005, 0 and 0.005.
        let labels = y_labels(-0.0055, 0.0055, 90.0);
        assert_eq!(labels, ["-0.005", "0", "0.005"]);
    }

    #[test]
    fn a_long_x_axis_is_labelled_every_five_seconds() {
        // 0…20 s with a 5 % margin over 500 points: 70 points are 3.08 s, so 5 s.
        let labels = axis_labels(AxisKind::Decimal, (-1.0, 21.0), 22.0 / 500.0, true);
        assert_eq!(labels, ["0", "5", "10", "15", "20"]);
    }

    #[test]
    fn unlabelled_marks_stay_below_the_label_threshold() {
        let input = GridInput {
            bounds: (-0.0055, 0.0055),
            base_step_size: 8.0 * 0.011 / 90.0,
        };
        let value_per_pt = 0.011 / 90.0;
        for mark in grid_y(input) {
            let spacing = mark.step_size / value_per_pt;
            assert!(spacing <= 20.0 || spacing >= 30.0, "{mark:?}");
        }
    }

    #[test]
    fn tick_texts_keep_their_digits() {
        assert_eq!(tick_text(1000.1, 0.5), "1000.1");
        assert_eq!(tick_text(0.3000000000000004, 1.0), "0.3");
        assert_eq!(tick_text(-1e-19, 1.0), "0");
        assert_eq!(tick_text(2.5, 10.0), "2.5");
        assert_eq!(tick_text(25_000_000.0, 1e7), "2.5e7");
    }

    #[test]
    fn the_scale_brings_values_between_one_tenth_and_a_thousand() {
        let mm = Scale::pick("m", 0.005);
        assert_eq!((mm.factor, mm.unit()), (1e3, "mm".to_owned()));
        let mrad = Scale::pick("rad", 2e-4);
        assert_eq!((mrad.factor, mrad.unit()), (1e3, "mrad".to_owned()));
        assert_eq!(Scale::pick("rad", 0.004).unit(), "mrad");
        assert_eq!(Scale::pick("m", 9e-5).unit(), "µm");
        let kn = Scale::pick("N", 3e4);
        assert_eq!((kn.factor, kn.unit()), (1e-3, "kN".to_owned()));
        assert_eq!(Scale::pick("m/s²", 0.8).unit(), "m/s²");
        assert_eq!(Scale::pick("m/s", 0.05).unit(), "mm/s");
        assert_eq!(Scale::pick("N", 950.0).unit(), "N");
        assert_eq!(Scale::pick("m", f64::NAN).unit(), "m");
        assert_eq!(Scale::pick("m", 0.0).factor, 1.0);
        let scale = Scale::pick("m", 0.005);
        assert!((scale.apply(0.0042) - 4.2).abs() < 1e-12);
    }
}
