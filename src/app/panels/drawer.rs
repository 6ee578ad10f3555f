//! The parameter panel on a narrow window: a drawer over the views instead of a side panel,
//! full width on a phone, with sliders narrowed so that every label and value fits.

use crate::app::panels::controls::slider_label;
use crate::app::plot::helpers::format_value;
use crate::model::params::PARAMS;
use crate::{ParamId, Params};
use egui::{Context, Ui};

/// Below this window width (points) the parameter panel starts collapsed: a tablet in portrait
/// (768 wide) keeps the plots readable and opens the panel from the toolbar.
pub const NARROW_WIDTH: f32 = 1000.0;

/// Below this width (points) the drawer takes the full width.
const PHONE_WIDTH: f32 = 600.0;

/// Where the drawer starts, below the first toolbar row, points.
const TOP: f32 = 60.0;

/// Whether the window is too narrow for the parameter panel beside the views (a tablet in
/// portrait): the panel then opens as a drawer over them.
pub fn narrow(ctx: &Context) -> bool {
    ctx.content_rect().width() < NARROW_WIDTH
}

/// The parameter panel as a drawer over the views, for narrow windows; `contents` draws the
/// panel and is told whether the drawer is a phone's (below [`PHONE_WIDTH`]), where it spans
/// the whole width. It leaves the lower part of the screen to the views, so that a slider's
/// effect shows while it is dragged. Returns `false` once the user has closed it.
pub fn show(ctx: &Context, contents: impl FnOnce(&mut Ui, bool)) -> bool {
    let screen = ctx.content_rect();
    let phone = screen.width() < PHONE_WIDTH;
    let mut open = true;
    let window = egui::Window::new("Parameters")
        .open(&mut open)
        .collapsible(false)
        .resizable(false);
    let window = if phone {
        let height = (0.6 * screen.height())
            .max(240.0)
            .min(screen.height() - TOP);
        // The sizes are the window's outer ones (frame and title bar included).
        window.fixed_rect(egui::Rect::from_min_size(
            egui::pos2(screen.left(), screen.top() + TOP),
            egui::vec2(screen.width(), height),
        ))
    } else {
        window
            .anchor(egui::Align2::LEFT_TOP, [0.0, TOP])
            .default_width(390.0_f32.min(screen.width() - 20.0))
            .max_height(screen.height() - 90.0)
    };
    window.show(ctx, |ui| contents(ui, phone));
    open
}

/// The slider width that leaves room, in `ui`'s width, for the widest slider label and the
/// widest value beside it (egui lays a slider out as rail, value, label in one row, the
/// label never wrapped), at least the interaction size. A 390-point phone cannot hold the side
/// panel's 100-point sliders with their labels.
pub fn phone_slider_width(ui: &Ui, params: &Params) -> f32 {
    let font = egui::TextStyle::Body.resolve(ui.style());
    let width = |text: String| {
        ui.painter()
            .layout_no_wrap(text, font.clone(), egui::Color32::WHITE)
            .size()
            .x
    };
    let widest = |texts: &mut dyn Iterator<Item = String>| texts.map(width).fold(0.0, f32::max);
    let label = widest(&mut PARAMS.iter().map(slider_label));
    // The value as the number field shows it: the current one or the slider's end, whichever
    // is longer, with its unit (the sample rate shows Hz).
    let value = widest(&mut PARAMS.iter().flat_map(|spec| {
        let rate = spec.id == ParamId::Dt;
        let unit = if rate { "Hz" } else { spec.unit };
        [params.get(spec.id), spec.slider.1, spec.slider.0].map(|v| {
            let shown = if rate { 1.0 / v } else { v };
            format!("{} {unit}", format_value(shown))
        })
    }));
    let spacing = ui.spacing();
    let value = value + 2.0 * spacing.button_padding.x;
    let gaps = 2.0 * spacing.item_spacing.x + spacing.scroll.bar_width + spacing.indent;
    (ui.available_width() - label - value - gaps).max(spacing.interact_size.x)
}
