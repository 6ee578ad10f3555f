//! Export: the data of the shown view as CSV, and the window as PNG, named after the view and
//! the parameters. In the browser a file is downloaded (a Blob behind a temporary link);
//! natively it is written to the current directory.

use crate::analysis::crosscheck::benchmark;
use crate::analysis::damping::hysteresis::hysteresis_loop;
use crate::analysis::explore::batch_file::Body;
use crate::analysis::explore::{non_dominated, GridJob, Manifest, Shard};
use crate::analysis::frequency::frf::FrfEntry;
use crate::analysis::io::csv::{self, Column, Csv};
use crate::analysis::recompute::Analysis;
use crate::app::compute::grid_store::GridStore;
use crate::app::url_state;
use crate::app::views::{HysteresisSettings, Views};
use crate::app::View;
use crate::model::half_car::Dof;
use crate::Params;

/// The validation view's window and step (as the view draws it), s.
const VALIDATION_WINDOW: (f64, f64) = (50.0, 0.01);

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

/// The CSV of what `view` draws, in the columns of [`crate::analysis::io::csv`]: the runs'
/// columns (each suffixed `@run` when there are several, see [`run_tag`]), one row per
/// sample, empty cells where a run has fewer samples. The hysteresis and validation views
/// export their own data.
pub fn view_csv(view: View, runs: &[(&str, &Analysis)], hysteresis: &HysteresisSettings) -> String {
    let several = runs.len() > 1;
    let mut columns: Vec<Column> = Vec::new();
    for (name, analysis) in runs {
        let tag = run_tag(name);
        let of_run = |column: Column| {
            if several {
                column.of_run(&tag)
            } else {
                column
            }
        };
        columns.extend(run_columns(view, analysis).into_iter().map(of_run));
    }
    match view {
        View::Hysteresis => {
            if let Ok(found) = hysteresis_loop(
                hysteresis.k_n_per_m,
                hysteresis.c,
                hysteresis.order,
                hysteresis.freq_hz,
                hysteresis.amplitude_m,
            ) {
                columns.push(Column::new("y", "m", found.displacement));
                columns.push(Column::new("force", "N", found.force));
            }
        }
        View::Validation => {
            let result = benchmark::run(VALIDATION_WINDOW.0, VALIDATION_WINDOW.1);
            columns.extend(csv::benchmark_columns(&result));
        }
        _ => {}
    }
    Csv(&columns).to_string()
}

/// A run's legend name as a column suffix: a swept value alone (`α = 0.3` → `0.3`,
/// `k2 = k4 = 15000 N/m` → `15000`), other names in lower case with hyphens for spaces
/// (`viscous equivalent` → `viscous-equivalent`); never a comma.
pub fn run_tag(name: &str) -> String {
    let tag = match name.rsplit_once(" = ") {
        Some((_, value)) => value.split_whitespace().next().unwrap_or(value).to_owned(),
        None => name
            .to_lowercase()
            .split_whitespace()
            .collect::<Vec<_>>()
            .join("-"),
    };
    tag.replace(',', ";")
}

/// The columns one run contributes to `view`'s CSV (none for the views that export data of
/// their own).
fn run_columns(view: View, analysis: &Analysis) -> Vec<Column> {
    let response = &analysis.response;
    match view {
        View::Time | View::Phase => {
            let mut columns = vec![csv::time_column(&response.t_s)];
            columns.extend(csv::channel_columns(|dof, derivative| {
                response.series(dof, derivative)
            }));
            columns.push(Column::new("road_z01", "m", response.road_front_m.clone()));
            columns.push(Column::new("road_z02", "m", response.road_rear_m.clone()));
            columns.extend(csv::derived_columns(&analysis.derived));
            columns
        }
        View::Spectra => {
            let [bounce, pitch] = &analysis.spectra;
            vec![
                Column::new("f", "Hz", bounce.f_hz.clone()),
                Column::new("zc_amplitude", "m", bounce.amplitude.clone()),
                Column::new("theta_amplitude", "rad", pitch.amplitude.clone()),
            ]
        }
        View::Frf => {
            let mut columns = vec![Column::new("f", "Hz", analysis.frf.f_hz.clone())];
            for (index, &entry) in FrfEntry::ALL.iter().enumerate() {
                columns.push(Column {
                    name: csv::frf_name(entry),
                    values: analysis.frf.amplitude(index),
                });
            }
            columns
        }
        View::Comfort => vec![
            csv::time_column(&response.t_s),
            Column::new("a_v", "m/s²", analysis.comfort.running_av_mps2.clone()),
        ],
        View::Iso => {
            let mut columns = vec![csv::time_column(&response.t_s)];
            columns.extend(csv::weighted_columns(&response.weighted));
            columns.push(Column::new(
                "iso_running_total",
                "m/s²",
                analysis.iso_comfort.running_total_mps2.clone(),
            ));
            columns
        }
        View::Loads => {
            let mut columns = vec![csv::time_column(&response.t_s)];
            columns.extend(csv::derived_columns(&analysis.derived));
            columns
        }
        View::Modes => {
            // One row per mode: root, frequencies, damping and the shape's real and imaginary
            // parts per coordinate.
            let modes = &analysis.modes;
            let column = |f: &dyn Fn(&crate::analysis::frequency::modes::Mode) -> f64| {
                modes.iter().map(f).collect::<Vec<f64>>()
            };
            let mut columns = vec![
                Column::new("re_s", "rad/s", column(&|m| m.s[0])),
                Column::new("im_s", "rad/s", column(&|m| m.s[1])),
                Column::new("f_n", "Hz", column(&|m| m.f_n_hz)),
                Column::new("f_d", "Hz", column(&|m| m.f_d_hz)),
                Column::new("zeta", "", column(&|m| m.zeta)),
            ];
            for dof in Dof::ALL {
                let key = dof.key();
                let part = |index: usize| column(&|m| m.shape[dof as usize][index]);
                columns.push(Column::new(&format!("shape_{key}_re"), "", part(0)));
                columns.push(Column::new(&format!("shape_{key}_im"), "", part(1)));
            }
            columns
        }
        View::Hysteresis
        | View::Validation
        | View::Map
        | View::Pareto
        | View::Payload
        | View::Fit => Vec::new(),
    }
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

/// The CSV of the map or the trade-off, as `fracride-cli map` and `pareto` write it, with its
/// manifest and end line (what is computed so far; a point not yet computed has an empty
/// value, and the pareto column is over the computed designs).
pub fn design_space_csv(
    view: View,
    views: &Views,
    params: &Params,
    grids: &mut GridStore,
) -> String {
    let mut file: Vec<u8> = Vec::new();
    let written = if view == View::Map {
        let Ok(map) = views.map.spec(params, None) else {
            return String::new();
        };
        let job = GridJob::Map(map.clone());
        grids.want(&job);
        let values = grids.get(&job).expect("wanted above");
        Manifest::of_map(&map, Shard::WHOLE)
            .write(&mut file)
            .and_then(|()| {
                let mut body = Body::new(&mut file, &map.csv_header())?;
                for ix in 0..map.x.count {
                    for iy in 0..map.y.count {
                        let value = values
                            .point(ix * map.y.count + iy)
                            .and_then(|point| point[0]);
                        body.row(&map.csv_row(ix, iy, value))?;
                    }
                }
                body.finish()
            })
    } else {
        let Ok(space) = views.pareto.space(params) else {
            return String::new();
        };
        let job = GridJob::Designs(space.clone());
        grids.want(&job);
        let values = grids.get(&job).expect("wanted above");
        let points: Vec<Option<Vec<f64>>> = (0..space.count())
            .map(|i| {
                values
                    .point(i)
                    .and_then(|point| point.iter().copied().collect())
            })
            .collect();
        let front = non_dominated(&points);
        Manifest::of_design_space(&space, Shard::WHOLE)
            .write(&mut file)
            .and_then(|()| {
                let mut body = Body::new(&mut file, &space.csv_header())?;
                for (index, (point, on_front)) in points.iter().zip(front).enumerate() {
                    body.row(&space.csv_row(index, point.as_deref(), on_front))?;
                }
                body.finish()
            })
    };
    written.expect("writing to memory does not fail");
    String::from_utf8(file).expect("the rows are UTF-8")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_map_export_is_the_batch_file_the_cli_writes() {
        let (views, params) = (Views::default(), Params::default());
        let map = views.map.spec(&params, None).expect("the default map");
        let mut grids = GridStore::default();
        grids.want(&GridJob::Map(map.clone()));
        loop {
            let missing = grids.missing();
            if missing.is_empty() {
                break;
            }
            for (job, start, end) in missing {
                grids.insert(&job, start, &job.evaluate(start, end), 0.0);
            }
        }
        let csv = design_space_csv(View::Map, &views, &params, &mut grids);
        let lines: Vec<&str> = csv.lines().collect();
        assert!(lines[0].starts_with("# fracride map "));
        assert_eq!(
            lines[3],
            format!("# shard 0/1: {0} of {0} rows", map.pixels())
        );
        assert_eq!(lines[4], map.csv_header());
        let rows = &lines[5..lines.len() - 1];
        assert_eq!(rows.len(), map.pixels());
        for (item, row) in rows.iter().enumerate() {
            let (ix, iy) = (item / map.y.count, item % map.y.count);
            assert_eq!(*row, map.csv_row(ix, iy, map.pixel(ix, iy).ok()));
        }
        // FNV-1a over the body, from its definition.
        let hash = lines[4..lines.len() - 1]
            .iter()
            .flat_map(|line| line.bytes().chain(std::iter::once(b'\n')))
            .fold(0xcbf2_9ce4_8422_2325_u64, |hash, byte| {
                (hash ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3)
            });
        assert_eq!(
            lines[lines.len() - 1],
            format!("# end: {} rows, fnv1a64 {hash:016x}", map.pixels())
        );
    }

    #[test]
    fn several_runs_suffix_their_columns_with_a_short_tag() {
        assert_eq!(run_tag("α = 0.3"), "0.3");
        assert_eq!(run_tag("k2 = k4 = 15000 N/m"), "15000");
        assert_eq!(run_tag("pinned"), "pinned");
        assert_eq!(run_tag("viscous equivalent"), "viscous-equivalent");
        let analysis = crate::analysis::recompute::Analyzer::new()
            .analyze(&Params {
                t_end_s: 1.0,
                ..Params::default()
            })
            .unwrap();
        let csv = view_csv(
            View::Time,
            &[("pinned", &analysis), ("α = 0.3", &analysis)],
            &HysteresisSettings::default(),
        );
        let header = csv.lines().next().unwrap();
        assert!(header.contains(",zc_m@pinned,"), "{header}");
        assert!(header.contains(",zc_m@0.3,"), "{header}");
    }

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
