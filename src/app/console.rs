//! Lines for the browser console, which the browser test reads.

/// One line for the browser console.
#[cfg(target_arch = "wasm32")]
pub fn log_line(line: &str) {
    web_sys::console::log_1(&line.into());
}

/// Natively there is no console to write to: what the line says is on screen.
#[cfg(not(target_arch = "wasm32"))]
pub fn log_line(_line: &str) {}
