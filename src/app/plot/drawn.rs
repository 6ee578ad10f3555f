//! The record of what each frame drew: every plot's name, where it is and its axes (and the
//! car view's rect), which the layout tests and an inspection of the app read through
//! [`drawn_plots`], with the tick labels egui_plot drew.

use crate::app::plot::axis::{axis_labels, AxisKind};
use crate::app::plot::helpers::swipe_scrolls;
use egui_plot::PlotResponse;

/// What one drawn plot showed this frame: where it is and the tick labels of its axes.
#[derive(Clone, Debug, PartialEq)]
pub struct DrawnPlot {
    /// The plot's name (its caption's subject, e.g. `time zc transient`).
    pub name: String,
    /// The plot's data area on screen, points.
    pub rect: egui::Rect,
    /// The bottom of what belongs to it below its data area (the x axis' tick labels and
    /// title), points; the data area's bottom for a drawing without axes.
    pub bottom: f32,
    /// The part of the screen it could be seen in: the clip rect of the area it was drawn in
    /// (a scroll area's viewport, the central panel), points. What lies outside it is cut off
    /// until scrolled to.
    pub clip: egui::Rect,
    /// The tick labels along x.
    pub x_ticks: Vec<String>,
    /// The tick labels along y.
    pub y_ticks: Vec<String>,
}

/// One axis of a drawn plot as recorded: enough to work out its tick labels when someone asks.
#[derive(Clone, Copy, Debug)]
struct RecordedAxis {
    kind: AxisKind,
    bounds: (f64, f64),
    value_per_pt: f64,
}

impl RecordedAxis {
    fn labels(self, along_x: bool) -> Vec<String> {
        axis_labels(self.kind, self.bounds, self.value_per_pt, along_x)
    }
}

/// A drawn plot as recorded in the frame; its labels are formed only by [`drawn_plots`], since
/// only the tests and an inspection ask for them (forming them in every frame was a seventieth
/// of the page's main-thread time).
#[derive(Clone, Debug)]
struct RecordedPlot {
    name: String,
    rect: egui::Rect,
    bottom: f32,
    clip: egui::Rect,
    axes: Option<[RecordedAxis; 2]>,
}

/// The plots drawn in the latest pass, kept in the context's temporary data.
#[derive(Clone, Debug, Default)]
struct Registry {
    pass: u64,
    plots: Vec<RecordedPlot>,
}

fn registry_id() -> egui::Id {
    egui::Id::unique("fracride drawn plots")
}

/// Notes a drawn plot (its rect and its axes, whose tick labels egui_plot drew) for
/// [`drawn_plots`]; a vertical swipe over it scrolls the view (every plot is recorded, so
/// this is the one place that says so).
pub fn record_plot<R>(
    ui: &egui::Ui,
    name: impl Into<String>,
    shown: &PlotResponse<R>,
    x: AxisKind,
    y: AxisKind,
) {
    swipe_scrolls(ui, &shown.response);
    let transform = &shown.transform;
    let bounds = transform.bounds();
    let [x_per_pt, y_per_pt] = transform.dvalue_dpos().map(f64::abs);
    let axis = |kind, index: usize, value_per_pt| RecordedAxis {
        kind,
        bounds: (bounds.min()[index], bounds.max()[index]),
        value_per_pt,
    };
    record(
        ui.ctx(),
        RecordedPlot {
            name: name.into(),
            rect: shown.response.rect,
            // egui_plot allocates the axes below the data area last, so the ui's extent ends
            // with the x axis' title.
            bottom: ui.min_rect().bottom().max(shown.response.rect.bottom()),
            clip: ui.clip_rect(),
            axes: Some([axis(x, 0, x_per_pt), axis(y, 1, y_per_pt)]),
        },
    );
}

/// Notes a drawing without axes (the car view) drawn in `ui` for [`drawn_plots`].
pub fn record_drawing(ui: &egui::Ui, name: impl Into<String>, rect: egui::Rect) {
    record(
        ui.ctx(),
        RecordedPlot {
            name: name.into(),
            rect,
            bottom: rect.bottom(),
            clip: ui.clip_rect(),
            axes: None,
        },
    );
}

/// The prefix of a table's name in [`drawn_plots`]: `table modes shapes`.
pub const TABLE_PREFIX: &str = "table ";

/// Notes a table (an `egui::Grid`) for [`drawn_plots`] as `table NAME`: its rect ends with
/// its last row.
pub fn record_table(ui: &egui::Ui, name: &str, rect: egui::Rect) {
    record_drawing(ui, format!("{TABLE_PREFIX}{name}"), rect);
}

fn record(ctx: &egui::Context, plot: RecordedPlot) {
    let pass = ctx.cumulative_pass_nr();
    ctx.data_mut(|data| {
        let registry = data.get_temp_mut_or_default::<Registry>(registry_id());
        if registry.pass != pass {
            registry.pass = pass;
            registry.plots.clear();
        }
        registry.plots.push(plot);
    });
}

/// The plots (and the car view) drawn in the latest pass, in drawing order: what a layout test
/// or an inspection of the app looks at.
pub fn drawn_plots(ctx: &egui::Context) -> Vec<DrawnPlot> {
    let plots = ctx
        .data(|data| data.get_temp::<Registry>(registry_id()))
        .map(|registry| registry.plots)
        .unwrap_or_default();
    plots
        .into_iter()
        .map(|plot| {
            let (x_ticks, y_ticks) = plot.axes.map_or((Vec::new(), Vec::new()), |[x, y]| {
                (x.labels(true), y.labels(false))
            });
            DrawnPlot {
                name: plot.name,
                rect: plot.rect,
                bottom: plot.bottom,
                clip: plot.clip,
                x_ticks,
                y_ticks,
            }
        })
        .collect()
}
