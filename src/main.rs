//! The fracride app: a native window (`cargo run --release`, `--bench` to benchmark,
//! `--study NAME` to open one of the paper's studies, `--link 'alpha=0.7&speed-kmh=100'` to
//! restore a shared state) or, built with Trunk, the web page (`#bench` in the URL to
//! benchmark, `#study=NAME` to open a study, `#alpha=0.7&speed-kmh=100` for a shared state).

#![forbid(unsafe_code)]

/// The native app's command line; clap refuses an unknown flag (exit status 2).
#[cfg(not(target_arch = "wasm32"))]
#[derive(clap::Parser)]
#[command(
    name = "fracride",
    version,
    about = "The fractional half car in a window"
)]
struct Flags {
    /// drag the front suspension stiffness for 120 frames and log the frame times as JSON
    #[arg(long)]
    bench: bool,
    /// open one of the paper's studies (`fracride-cli study --list` names them)
    #[arg(long, value_name = "NAME")]
    study: Option<String>,
    /// restore a shared state, as after `#` in the web app's URL (e.g. 'alpha=0.7&view=frf')
    #[arg(long, value_name = "STATE")]
    link: Option<String>,
}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> eframe::Result {
    let Flags { bench, study, link } = clap::Parser::parse();
    let options = fracride::app::StartOptions {
        bench,
        study,
        link,
        animate: true,
        compute: fracride::app::ComputeMode::Worker,
    };
    let native_options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("fracride: fractional half car")
            .with_inner_size([1280.0, 800.0])
            .with_min_inner_size([800.0, 500.0]),
        ..Default::default()
    };
    eframe::run_native(
        "fracride",
        native_options,
        Box::new(move |_cc| Ok(Box::new(fracride::app::FracrideApp::new(options)))),
    )
}

#[cfg(target_arch = "wasm32")]
fn main() {
    use wasm_bindgen::JsCast as _;

    // Installed before eframe's own handler, which logs the panic with `console.error` and then
    // calls this one: the page says what happened instead of showing a frozen canvas.
    std::panic::set_hook(Box::new(|info| {
        show_message(&format!(
            "fracride crashed: {info}. See the browser console for the stack; reload to restart."
        ));
    }));

    let hash = web_sys::window()
        .and_then(|window| window.location().hash().ok())
        .unwrap_or_default();
    let flags = fracride::app::url_state::parse_fragment(&hash).flags;
    let options = fracride::app::StartOptions {
        bench: flags.bench,
        study: flags.study,
        link: Some(hash),
        animate: true,
        compute: fracride::app::ComputeMode::Worker,
    };

    wasm_bindgen_futures::spawn_local(async move {
        let Some(canvas) = web_sys::window()
            .and_then(|window| window.document())
            .and_then(|document| document.get_element_by_id("the_canvas_id"))
            .and_then(|element| element.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            show_message("fracride: the page has no canvas with id \"the_canvas_id\".");
            return;
        };
        let started = eframe::WebRunner::new()
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(move |_cc| Ok(Box::new(fracride::app::FracrideApp::new(options)))),
            )
            .await;
        match started {
            Ok(()) => hide_message(),
            Err(error) => show_message(&format!("fracride could not start: {error:?}")),
        }
    });
}

/// Shows `text` in the page's message box (the "Loading…" element of index.html).
#[cfg(target_arch = "wasm32")]
fn show_message(text: &str) {
    if let Some(element) = message_element() {
        element.set_text_content(Some(text));
        element.set_class_name("message error");
    }
}

/// Hides the message box once the app runs.
#[cfg(target_arch = "wasm32")]
fn hide_message() {
    if let Some(element) = message_element() {
        element.set_class_name("message hidden");
    }
}

#[cfg(target_arch = "wasm32")]
fn message_element() -> Option<web_sys::Element> {
    web_sys::window()?.document()?.get_element_by_id("message")
}
