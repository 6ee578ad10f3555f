//! Export: the shown view's CSV (which the view itself writes, `CentralView::csv`) and the
//! window as PNG, named after the view and the parameters. In the browser a file is downloaded (a Blob behind a temporary link);
//! natively it is written to the current directory.

use crate::app::url_state;
use crate::app::View;
use crate::Params;

/// A short stem for file names: `fracride-time-alpha-0.7_speed-kmh-100`, or
/// `fracride-time-paper-default` for the defaults, then what else the export holds (`held`:
/// `sweep-alpha`, `pinned`, `viscous equivalent`, as words made file-name safe).
pub fn file_stem(view: View, params: &Params, held: &[String]) -> String {
    let view_slug: String = view
        .label()
        .to_lowercase()
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
        .collect();
    let state = url_state::fragment(params);
    let state = if state.is_empty() {
        "paper-default".to_owned()
    } else {
        state.replace('=', "-").replace('&', "_")
    };
    let mut stem = format!("fracride-{view_slug}-{state}");
    for part in held {
        let slug: String = part
            .to_lowercase()
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
            .collect();
        stem.push('_');
        stem.push_str(slug.trim_matches('-'));
    }
    // File systems limit names to 255 bytes; a link of every parameter is longer.
    stem.truncate(160);
    stem
}

/// The screenshot as a PNG file.
pub fn png_bytes(image: &egui::ColorImage) -> Result<Vec<u8>, String> {
    let [width, height] = image.size;
    let data: Vec<u8> = image
        .pixels
        .iter()
        .flat_map(|pixel| pixel.to_array())
        .collect();
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, width as u32, height as u32);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    encoder
        .write_header()
        .and_then(|mut writer| writer.write_image_data(&data))
        .map_err(|error| format!("PNG encoding failed: {error}"))?;
    Ok(bytes)
}

/// Saves `bytes` as `name`: a download in the browser, a file in the current directory
/// natively. Returns what happened, for the status line.
pub fn save(name: &str, bytes: &[u8], mime: &str) -> Result<String, String> {
    #[cfg(target_arch = "wasm32")]
    {
        download(name, bytes, mime)
            .map(|()| format!("Downloaded {name}"))
            .map_err(|error| format!("Download of {name} failed: {error:?}"))
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let _ = mime;
        let path = std::env::current_dir()
            .map_err(|error| format!("No current directory: {error}"))?
            .join(name);
        std::fs::write(&path, bytes)
            .map(|()| format!("Saved {}", path.display()))
            .map_err(|error| format!("Could not write {}: {error}", path.display()))
    }
}

/// A Blob of `bytes`, offered through a temporary `<a download>` that is clicked and removed.
#[cfg(target_arch = "wasm32")]
fn download(name: &str, bytes: &[u8], mime: &str) -> Result<(), wasm_bindgen::JsValue> {
    use wasm_bindgen::JsCast as _;
    let window = web_sys::window().ok_or("no window")?;
    let document = window.document().ok_or("no document")?;
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob)?;
    let anchor: web_sys::HtmlAnchorElement = document.create_element("a")?.dyn_into()?;
    anchor.set_href(&url);
    anchor.set_download(name);
    anchor.click();
    web_sys::Url::revoke_object_url(&url)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_names_carry_the_view_and_the_changed_parameters() {
        assert_eq!(
            file_stem(View::Time, &Params::default(), &[]),
            "fracride-time-paper-default"
        );
        let params = Params {
            alpha: 0.7,
            speed_kmh: 100.0,
            ..Params::default()
        };
        assert_eq!(
            file_stem(View::Frf, &params, &[]),
            "fracride-frf-alpha-0.7_speed-kmh-100"
        );
        // A sweep with a pinned run, a compared viscous equivalent: named after what it holds.
        let held = ["sweep-alpha".to_owned(), "pinned".to_owned()];
        assert_eq!(
            file_stem(View::Frf, &Params::default(), &held),
            "fracride-frf-paper-default_sweep-alpha_pinned"
        );
        assert_eq!(
            file_stem(
                View::Frf,
                &Params::default(),
                &["viscous equivalent".to_owned()]
            ),
            "fracride-frf-paper-default_viscous-equivalent"
        );
    }
}
