//! Drawing a map: its values as a texture placed in plot coordinates, the colour scale and
//! the colour bar beside the plot.

use super::contour::colour;
use crate::analysis::explore::{Axis, MapSpec};
use crate::app::compute::grid_store::GridValues;
use crate::app::plot::axis::format_value;
use egui::{Color32, Ui};
use egui_plot::PlotPoint;
use std::hash::{Hash, Hasher};

/// The value of pixel `(ix, iy)`, if computed and defined.
pub fn pixel(values: &GridValues, map: &MapSpec, ix: usize, iy: usize) -> Option<f64> {
    values
        .point(ix * map.y.count + iy)
        .and_then(|point| point[0])
}

/// The smallest and largest computed values (positive ones on a log scale), from the full
/// map, or the coarse one while the full one has none.
pub fn value_range(values: &GridValues, coarse: Option<&GridValues>, log: bool) -> (f64, f64) {
    let range_of = |grid: &GridValues| {
        (0..grid.job.count())
            .filter_map(|i| grid.point(i).and_then(|p| p[0]))
            .filter(|v| v.is_finite() && (!log || *v > 0.0))
            .fold(None, |range: Option<(f64, f64)>, v| match range {
                None => Some((v, v)),
                Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
            })
    };
    range_of(values)
        .or_else(|| coarse.and_then(range_of))
        .unwrap_or((0.0, 1.0))
}

/// Values to colours.
pub struct ColourScale {
    /// The values at the two ends.
    pub range: (f64, f64),
    /// Whether the colours are spaced in log(value).
    pub log: bool,
}

impl ColourScale {
    /// Where `value` falls, 0 to 1.
    pub fn position(&self, value: f64) -> f64 {
        let (lo, hi) = self.range;
        let t = if self.log {
            (value / lo).ln() / (hi / lo).ln()
        } else {
            (value - lo) / (hi - lo)
        };
        if t.is_finite() {
            t
        } else {
            0.5
        }
    }

    /// The value at position `t`.
    pub fn value_at(&self, t: f64) -> f64 {
        let (lo, hi) = self.range;
        if self.log {
            lo * (hi / lo).powf(t)
        } else {
            lo + (hi - lo) * t
        }
    }
}

/// The map's pixels as a texture (uncomputed pixels transparent, those without a value grey).
pub fn texture(
    ui: &Ui,
    name: &str,
    map: &MapSpec,
    values: &GridValues,
    scale: &ColourScale,
) -> (MapSpec, egui::TextureHandle) {
    // The texture is made again only when what it shows changed: a frame that only draws
    // uploads nothing.
    let signature = {
        let mut hasher = std::hash::DefaultHasher::new();
        values.revision().hash(&mut hasher);
        (scale.range.0.to_bits(), scale.range.1.to_bits(), scale.log).hash(&mut hasher);
        hasher.finish()
    };
    let id = egui::Id::unique("heat map texture").with(name);
    let cached: Option<(u64, egui::TextureHandle)> = ui.ctx().data(|data| data.get_temp(id));
    if let Some((kept, handle)) = cached {
        if kept == signature {
            return (map.clone(), handle);
        }
    }
    let (nx, ny) = (map.x.count, map.y.count);
    let mut pixels = vec![Color32::TRANSPARENT; nx * ny];
    for ix in 0..nx {
        for iy in 0..ny {
            let index = ix * ny + iy;
            if !values.has(index) {
                continue;
            }
            // Row 0 of the image is the top: the largest y.
            let image_index = (ny - 1 - iy) * nx + ix;
            pixels[image_index] = match pixel(values, map, ix, iy) {
                Some(value) if !scale.log || value > 0.0 => colour(scale.position(value)),
                _ => Color32::from_gray(120),
            };
        }
    }
    let image = egui::ColorImage::new([nx, ny], pixels);
    let handle = ui
        .ctx()
        .load_texture(name, image, egui::TextureOptions::NEAREST);
    ui.ctx()
        .data_mut(|data| data.insert_temp(id, (signature, handle.clone())));
    (map.clone(), handle)
}

/// Where a map's image lies in plot coordinates (`log10` of the value on a log axis): each
/// pixel centred on its grid value.
pub fn image_placement(spec: &MapSpec) -> (PlotPoint, egui::Vec2) {
    let extent = |axis: &Axis| {
        let to_plot = |value: f64| if axis.log { value.log10() } else { value };
        let (a, b) = (to_plot(axis.from), to_plot(axis.to));
        let half = (b - a) / (axis.count - 1) as f64 / 2.0;
        (a - half, b + half)
    };
    let (x0, x1) = extent(&spec.x);
    let (y0, y1) = extent(&spec.y);
    (
        PlotPoint::new((x0 + x1) / 2.0, (y0 + y1) / 2.0),
        egui::vec2((x1 - x0) as f32, (y1 - y0) as f32),
    )
}

/// A vertical colour bar with its value labels and unit.
pub fn colour_bar_ui(ui: &mut Ui, scale: &ColourScale, unit: &str, height: f32, width: f32) {
    let (rect, _) = ui.allocate_exact_size(egui::vec2(width, height), egui::Sense::hover());
    let painter = ui.painter_at(rect);
    let bar = egui::Rect::from_min_size(
        rect.min + egui::vec2(4.0, 10.0),
        egui::vec2(14.0, height - 40.0),
    );
    let steps = 64;
    for k in 0..steps {
        let t = k as f64 / (steps - 1) as f64;
        let y0 = bar.bottom() - bar.height() * (k as f32 + 1.0) / steps as f32;
        let cell = egui::Rect::from_min_max(
            egui::pos2(bar.left(), y0),
            egui::pos2(bar.right(), y0 + bar.height() / steps as f32 + 0.5),
        );
        painter.rect_filled(cell, 0.0, colour(t));
    }
    let text_colour = ui.visuals().text_color();
    let font = egui::TextStyle::Small.resolve(ui.style());
    for k in 0..=4 {
        let t = k as f64 / 4.0;
        let y = bar.bottom() - bar.height() * t as f32;
        painter.text(
            egui::pos2(bar.right() + 4.0, y),
            egui::Align2::LEFT_CENTER,
            format_value(scale.value_at(t)),
            font.clone(),
            text_colour,
        );
    }
    let unit = if unit.is_empty() { "ratio" } else { unit };
    painter.text(
        egui::pos2(bar.left(), bar.bottom() + 16.0),
        egui::Align2::LEFT_CENTER,
        unit,
        font,
        text_colour,
    );
}
