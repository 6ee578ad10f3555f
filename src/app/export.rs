//! Export: the data of the shown view as CSV, and the window as PNG, named after the view and
//! the parameters. In the browser a file is downloaded (a Blob behind a temporary link);
//! natively it is written to the current directory.

use super::hysteresis_view::HysteresisSettings;
use super::url_state;
use super::View;
use crate::analysis::benchmark;
use crate::analysis::frf::FrfEntry;
use crate::analysis::hysteresis::hysteresis_loop;
use crate::analysis::iso2631::WeightedChannel;
use crate::analysis::outputs::Derived;
use crate::analysis::recompute::Analysis;
use crate::model::half_car::Dof;
use crate::{Derivative, Params};
use std::fmt::Write as _;

/// One column: its header and its values.
type Column = (String, Vec<f64>);

/// The validation view's window and step (as the view draws it), s.
const VALIDATION_WINDOW: (f64, f64) = (50.0, 0.01);

/// A short stem for file names: `fracride-time-alpha-0.7_speed-kmh-100`, or
/// `fracride-time-paper-default` for the defaults.
pub fn file_stem(view: View, params: &Params) -> String {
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
    // File systems limit names to 255 bytes; a link of every parameter is longer.
    stem.truncate(160);
    stem
}

/// The CSV of what `view` draws: the runs' columns (each header prefixed with the run's name
/// when there are several), one row per sample, empty cells where a run has fewer samples.
/// The hysteresis and validation views export their own data.
pub fn view_csv(view: View, runs: &[(&str, &Analysis)], hysteresis: &HysteresisSettings) -> String {
    let mut columns: Vec<Column> = Vec::new();
    let prefix = |name: &str| {
        if runs.len() > 1 {
            format!("{name} ")
        } else {
            String::new()
        }
    };
    match view {
        View::Time | View::Phase => {
            for (name, analysis) in runs {
                columns.extend(time_columns(&prefix(name), analysis));
            }
        }
        View::Spectra => {
            for (name, analysis) in runs {
                let p = prefix(name);
                let [bounce, pitch] = &analysis.spectra;
                columns.push((format!("{p}f_hz"), bounce.f_hz.clone()));
                columns.push((format!("{p}zc_amplitude_m"), bounce.amplitude.clone()));
                columns.push((format!("{p}theta_amplitude_rad"), pitch.amplitude.clone()));
            }
        }
        View::Frf => {
            for (name, analysis) in runs {
                let p = prefix(name);
                columns.push((format!("{p}f_hz"), analysis.frf.f_hz.clone()));
                for (index, entry) in FrfEntry::ALL.iter().enumerate() {
                    let unit = entry.unit().replace('/', "_per_");
                    columns.push((
                        format!("{p}|H {}| ({unit})", entry.key()),
                        analysis.frf.amplitude(index),
                    ));
                }
            }
        }
        View::Comfort => {
            for (name, analysis) in runs {
                let p = prefix(name);
                columns.push((format!("{p}t_s"), analysis.response.t_s.clone()));
                columns.push((
                    format!("{p}a_v_mps2"),
                    analysis.comfort.running_av_mps2.clone(),
                ));
            }
        }
        View::Iso => {
            for (name, analysis) in runs {
                let p = prefix(name);
                columns.push((format!("{p}t_s"), analysis.response.t_s.clone()));
                for (channel, series) in
                    WeightedChannel::ALL.iter().zip(&analysis.response.weighted)
                {
                    let unit = channel.unit().replace("/s²", "ps2");
                    columns.push((format!("{p}{}_{unit}", channel.key()), series.clone()));
                }
                columns.push((
                    format!("{p}iso_running_total_mps2"),
                    analysis.iso_comfort.running_total_mps2.clone(),
                ));
            }
        }
        View::Loads => {
            for (name, analysis) in runs {
                let p = prefix(name);
                columns.push((format!("{p}t_s"), analysis.response.t_s.clone()));
                for (output, series) in Derived::ALL.iter().zip(&analysis.derived) {
                    columns.push((
                        format!("{p}{}_{}", output.key(), output.unit()),
                        series.clone(),
                    ));
                }
            }
        }
        View::Modes => {
            // One row per mode: root, frequencies, damping and the shape's real and imaginary
            // parts per coordinate.
            for (name, analysis) in runs {
                let p = prefix(name);
                let modes = &analysis.modes;
                let column = |f: &dyn Fn(&crate::analysis::modes::Mode) -> f64| {
                    modes.iter().map(f).collect::<Vec<f64>>()
                };
                columns.push((format!("{p}re_s_per_s"), column(&|m| m.s[0])));
                columns.push((format!("{p}im_s_per_s"), column(&|m| m.s[1])));
                columns.push((format!("{p}f_n_hz"), column(&|m| m.f_n_hz)));
                columns.push((format!("{p}f_d_hz"), column(&|m| m.f_d_hz)));
                columns.push((format!("{p}zeta"), column(&|m| m.zeta)));
                for dof in Dof::ALL {
                    let key = dof.key();
                    columns.push((
                        format!("{p}shape_{key}_re"),
                        column(&|m| m.shape[dof as usize][0]),
                    ));
                    columns.push((
                        format!("{p}shape_{key}_im"),
                        column(&|m| m.shape[dof as usize][1]),
                    ));
                }
            }
        }
        View::Hysteresis => {
            if let Ok(found) = hysteresis_loop(
                hysteresis.k_n_per_m,
                hysteresis.c,
                hysteresis.order,
                hysteresis.freq_hz,
                hysteresis.amplitude_m,
            ) {
                columns.push(("y_m".to_owned(), found.displacement));
                columns.push(("force_n".to_owned(), found.force));
            }
        }
        View::Validation => {
            let result = benchmark::run(VALIDATION_WINDOW.0, VALIDATION_WINDOW.1);
            columns.push(("t_s".to_owned(), result.t_s));
            for (index, values) in result.numerical.into_iter().enumerate() {
                columns.push((format!("x{}_m", index + 1), values));
            }
            for (index, values) in result.exact.into_iter().enumerate() {
                columns.push((format!("x{}_exact_m", index + 1), values));
            }
        }
    }
    to_csv(&columns)
}

/// Time, the twelve response channels and both road inputs of one run.
fn time_columns(prefix: &str, analysis: &Analysis) -> Vec<Column> {
    let response = &analysis.response;
    let mut columns = vec![(format!("{prefix}t_s"), response.t_s.clone())];
    for derivative in Derivative::ALL {
        for dof in Dof::ALL {
            let name = ["zc", "theta", "z1", "z2"][dof as usize];
            let suffix = ["", "_v", "_a"][derivative as usize];
            let unit = derivative
                .unit(dof)
                .replace("/s²", "ps2")
                .replace("/s", "ps");
            columns.push((
                format!("{prefix}{name}{suffix}_{unit}"),
                response.series(dof, derivative).to_vec(),
            ));
        }
    }
    columns.push((format!("{prefix}road_z01_m"), response.road_front_m.clone()));
    columns.push((format!("{prefix}road_z02_m"), response.road_rear_m.clone()));
    for (output, series) in Derived::ALL.iter().zip(&analysis.derived) {
        columns.push((
            format!("{prefix}{}_{}", output.key(), output.unit()),
            series.clone(),
        ));
    }
    columns
}

/// Comma-separated, a header line, full precision (Rust's shortest round-trip form).
fn to_csv(columns: &[Column]) -> String {
    let mut text = String::new();
    let headers: Vec<String> = columns
        .iter()
        .map(|(header, _)| {
            if header.contains(',') {
                format!("\"{header}\"")
            } else {
                header.clone()
            }
        })
        .collect();
    text.push_str(&headers.join(","));
    text.push('\n');
    let rows = columns
        .iter()
        .map(|(_, values)| values.len())
        .max()
        .unwrap_or(0);
    for row in 0..rows {
        for (index, (_, values)) in columns.iter().enumerate() {
            if index > 0 {
                text.push(',');
            }
            if let Some(value) = values.get(row) {
                let _ = write!(text, "{value}");
            }
        }
        text.push('\n');
    }
    text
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
            file_stem(View::Time, &Params::default()),
            "fracride-time-paper-default"
        );
        let params = Params {
            alpha: 0.7,
            speed_kmh: 100.0,
            ..Params::default()
        };
        assert_eq!(
            file_stem(View::Frf, &params),
            "fracride-frf-alpha-0.7_speed-kmh-100"
        );
    }

    #[test]
    fn csv_rows_follow_the_longest_column_with_empty_cells() {
        let columns = vec![
            ("a".to_owned(), vec![1.0, 2.0]),
            ("b, with comma".to_owned(), vec![0.5]),
        ];
        assert_eq!(to_csv(&columns), "a,\"b, with comma\"\n1,0.5\n2,\n");
    }
}
