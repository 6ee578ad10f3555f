//! The layout the views share: plots in one or two columns, the height of a plot, and the
//! labelled number fields of their settings rows, and a curve scaled to its axis.

use crate::app::plot::axis::Scale;
use crate::app::plot::drawn::record_table;
use egui::Ui;

/// Width of the central area below which the plots stack in one column, points (a phone held
/// upright is 390 wide; two plots side by side would leave each too narrow to read).
pub const ONE_COLUMN_BELOW_PT: f32 = 600.0;

/// How many plots fit side by side in `ui`: two, or one on a narrow screen.
pub fn plot_columns(ui: &Ui) -> usize {
    if ui.available_width() < ONE_COLUMN_BELOW_PT {
        1
    } else {
        2
    }
}

/// Lays out `count` cells (`cell(ui, index)`) in rows of [`plot_columns`] columns.
pub fn in_columns(ui: &mut Ui, count: usize, mut cell: impl FnMut(&mut Ui, usize)) {
    let columns = plot_columns(ui);
    if columns == 1 {
        for index in 0..count {
            cell(ui, index);
        }
        return;
    }
    for row in (0..count).step_by(columns) {
        ui.columns(columns, |cells| {
            for (offset, cell_ui) in cells.iter_mut().enumerate() {
                if row + offset < count {
                    cell(cell_ui, row + offset);
                }
            }
        });
    }
}

/// Shows `row` (a row of plots in a scroll area) where it is on screen. A row that was
/// off screen in the frame before, and would still be with the height it had then, only takes
/// that height: egui_plot builds every point of a plot's curves even where the scroll area
/// hides them. On a phone, where one of the time view's four rows shows, its frame takes
/// 0.64–0.86 of the time it took before (`cargo bench --bench frame`).
pub fn row_if_visible(ui: &mut Ui, id_salt: impl egui::AsIdSalt, row: impl FnOnce(&mut Ui)) {
    let id = ui.scope_id().with(id_salt);
    let known_height = ui.ctx().data(|data| data.get_temp::<f32>(id));
    if let Some(height) = known_height {
        let size = egui::vec2(ui.available_width(), height);
        if !ui.is_rect_visible(egui::Rect::from_min_size(ui.cursor().min, size)) {
            ui.allocate_space(size);
            return;
        }
    }
    let height = ui.scope(row).response.rect.height();
    ui.ctx().data_mut(|data| data.insert_temp(id, height));
}

/// Height of one plot when `rows` plots share the available height.
pub fn plot_height(ui: &Ui, rows: f32) -> f32 {
    // About 22 points per row go to its caption and spacing.
    ((ui.available_height() - 22.0 * rows) / rows).max(130.0)
}

/// A labelled number field (the label is its accessible name), with two decimals: egui's
/// automatic ones follow the screen's pixel ratio ("3.0 s" at ratio 2 for "3.00 s" at 1).
pub fn labelled_drag(
    ui: &mut Ui,
    label: &str,
    value: &mut f64,
    range: std::ops::RangeInclusive<f64>,
    suffix: &str,
) {
    let label = ui.label(label);
    ui.add(
        egui::DragValue::new(value)
            .range(range)
            .speed(0.05)
            .fixed_decimals(2)
            .suffix(suffix.to_owned()),
    )
    .labelled_by(label.id);
}

/// A labelled whole-number field (the label is its accessible name).
pub fn labelled_count(
    ui: &mut Ui,
    label: &str,
    value: &mut usize,
    range: std::ops::RangeInclusive<usize>,
) {
    let label = ui.label(label);
    ui.add(egui::DragValue::new(value).range(range).speed(0.2))
        .labelled_by(label.id);
}

/// Multiplies the y of every point by the scale's factor.
pub fn scale_y(points: &mut [[f64; 2]], scale: Scale) {
    for point in points {
        point[1] = scale.apply(point[1]);
    }
}

/// Shows `grid` with its rows from `rows` and records it as the table `name` (see
/// [`record_table`]), so that the tests can tell whether its last row can be seen.
pub fn show_table<R>(
    ui: &mut Ui,
    name: &str,
    grid: egui::Grid,
    rows: impl FnOnce(&mut Ui) -> R,
) -> R {
    let shown = grid.show(ui, rows);
    record_table(ui, name, shown.response.rect);
    shown.inner
}

/// The whole of a view in one vertical scroll area (its id from `id_salt`, the view's key):
/// what does not fit the screen, a plot's time axis or a table's last rows, is reached by
/// scrolling, with the wheel or a swipe.
pub fn scrolled_view<R>(
    ui: &mut Ui,
    id_salt: impl egui::AsIdSalt,
    content: impl FnOnce(&mut Ui) -> R,
) -> R {
    egui::ScrollArea::vertical()
        .id_salt(id_salt)
        .auto_shrink([false, true])
        .show(ui, content)
        .inner
}
