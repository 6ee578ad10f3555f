//! Keeps the canvas's drawing buffer at the screen's device pixels, so that the layout in CSS
//! pixels (egui's points) is the same at every pixel ratio and the drawing is sharp.
//!
//! eframe sizes the buffer from the `ResizeObserver`'s `devicePixelContentBoxSize`, which some
//! browsers report in CSS pixels (Chromium does under an emulated device scale factor). The
//! buffer then holds one pixel per CSS pixel, egui divides it by the pixel ratio, and at ratio
//! 2 a 1280×800 window is laid out as 640×400 points. Each frame compares the buffer with
//! `clientWidth × devicePixelRatio` and corrects it: two DOM reads when nothing is wrong.

/// The canvas that `src/main.rs` starts the app on.
const CANVAS_ID: &str = "the_canvas_id";

/// Buffers within this many device pixels of the expected size are left alone: browsers round
/// fractional CSS sizes in their own way, and a one-pixel difference blurs nothing.
const TOLERANCE_PX: f64 = 1.0;

/// Resizes the canvas buffer to its CSS size times the device pixel ratio where the two
/// disagree, and asks for a frame laid out with the corrected size.
pub fn fit_to_device_pixels(ctx: &egui::Context) {
    use wasm_bindgen::JsCast as _;
    let Some(window) = web_sys::window() else {
        return;
    };
    let Some(canvas) = window
        .document()
        .and_then(|document| document.get_element_by_id(CANVAS_ID))
        .and_then(|element| element.dyn_into::<web_sys::HtmlCanvasElement>().ok())
    else {
        return;
    };
    let ratio = window.device_pixel_ratio();
    if !(ratio.is_finite() && ratio > 0.0) {
        return;
    }
    let wanted_width = (f64::from(canvas.client_width()) * ratio).round();
    let wanted_height = (f64::from(canvas.client_height()) * ratio).round();
    if wanted_width < 1.0 || wanted_height < 1.0 {
        return;
    }
    let off_by = (f64::from(canvas.width()) - wanted_width)
        .abs()
        .max((f64::from(canvas.height()) - wanted_height).abs());
    if off_by > TOLERANCE_PX {
        canvas.set_width(wanted_width as u32);
        canvas.set_height(wanted_height as u32);
        ctx.request_repaint();
    }
}
