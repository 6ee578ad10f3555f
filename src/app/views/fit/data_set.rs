//! One data set of the Fit panel: the loaded measurement, the job that fits the models to it
//! in the compute worker, and why the last file given for it was refused.

use super::open::{FileContents, Incoming};
use crate::analysis::explore::{model_fit_of, GridJob};
use crate::analysis::fit::data::{parse_measurement, pool, Measurement};
use crate::analysis::fit::{best_by_aic, Model, ModelFit};
use crate::app::compute::grid_store::GridStore;
use crate::app::console::log_line;
use egui::{RichText, Ui};

/// The shipped examples (`assets/data/`), built into the app so that the browser has them.
pub const EXAMPLES: [(&str, &str); 4] = [
    (
        "fractional-damper.csv",
        include_str!("../../../../assets/data/fractional-damper.csv"),
    ),
    (
        "fractional-damper-rear.csv",
        include_str!("../../../../assets/data/fractional-damper-rear.csv"),
    ),
    (
        "rubber-mount.csv",
        include_str!("../../../../assets/data/rubber-mount.csv"),
    ),
    (
        "viscous-damper.csv",
        include_str!("../../../../assets/data/viscous-damper.csv"),
    ),
];

/// A measurement with its fits.
#[derive(Clone, Debug, PartialEq)]
pub struct Fitted<'a> {
    /// The data.
    pub measurement: &'a Measurement,
    /// Each model of [`Model::ALL`], fitted.
    pub fits: Vec<ModelFit>,
    /// The model AIC chooses.
    pub best: Option<Model>,
}

impl Fitted<'_> {
    /// The fractional Kelvin element's fit, the one the car takes.
    pub fn kelvin(&self) -> Option<&ModelFit> {
        self.fits.iter().find(|fit| fit.model == Model::Kelvin)
    }
}

/// A loaded measurement and the job that fits the models to it.
#[derive(Clone, Debug, PartialEq)]
struct Loaded {
    measurement: Measurement,
    job: GridJob,
}

/// One data set: what is loaded and the last refusal.
#[derive(Clone, Debug, PartialEq)]
pub struct DataSet {
    loaded: Option<Loaded>,
    /// Why the last file was refused (the loaded measurement stays as it was).
    message: Option<String>,
}

impl DataSet {
    /// The shipped example called `name`, read.
    pub fn example(name: &str) -> Self {
        let mut set = Self {
            loaded: None,
            message: None,
        };
        if let Some((name, text)) = EXAMPLES.iter().find(|(example, _)| *example == name) {
            set.load(name, text);
        }
        set
    }

    /// Reads `text` (a rig record is reduced to its complex stiffness here) for the models to
    /// be fitted to; on bad data keeps what was loaded and says why.
    pub fn load(&mut self, name: &str, text: &str) {
        let loaded = parse_measurement(name, text)
            .map_err(|error| error.to_string())
            .and_then(|measurement| {
                let points =
                    pool(std::slice::from_ref(&measurement)).map_err(|error| error.to_string())?;
                Ok(Loaded {
                    measurement,
                    job: GridJob::Fit { points },
                })
            });
        match loaded {
            Ok(loaded) => {
                log_line(&format!(
                    "fracride: fit data loaded: {name}, {} points",
                    loaded.measurement.points.len()
                ));
                self.loaded = Some(loaded);
                self.message = None;
            }
            Err(error) => {
                log_line(&format!("fracride: fit data refused: {error}"));
                self.message = Some(format!("{error} (nothing was loaded)"));
            }
        }
    }

    /// Loads a file's bytes, or says why it could not be read.
    pub fn take_file(&mut self, (name, bytes): FileContents) {
        match bytes.and_then(|bytes| String::from_utf8(bytes).map_err(|e| e.to_string())) {
            Ok(text) => self.load(&name, &text),
            Err(error) => {
                log_line(&format!("fracride: fit data refused: {name}: {error}"));
                self.message = Some(format!("{name}: cannot read it: {error} (nothing was loaded)"));
            }
        }
    }

    /// The name of the loaded measurement.
    pub fn source(&self) -> Option<&str> {
        self.measurement().map(|m| m.source.as_str())
    }

    /// The loaded measurement.
    pub fn measurement(&self) -> Option<&Measurement> {
        self.loaded.as_ref().map(|loaded| &loaded.measurement)
    }

    /// The loaded measurement with its fits once the worker has them all (`Ok(None)` while
    /// it fits, or with nothing loaded), or why a model could not be fitted.
    pub fn fitted(&self, grids: &mut GridStore) -> Result<Option<Fitted<'_>>, String> {
        let Some(loaded) = &self.loaded else {
            return Ok(None);
        };
        grids.want(&loaded.job);
        let Some(values) = grids.get(&loaded.job) else {
            return Ok(None);
        };
        if let Some((_, why)) = values.gaps() {
            return Err(format!("cannot fit {}: {why}", loaded.measurement.source));
        }
        let fits: Option<Vec<ModelFit>> = Model::ALL
            .iter()
            .enumerate()
            .map(|(index, &model)| model_fit_of(model, values.point(index)?))
            .collect();
        Ok(fits.map(|fits| Fitted {
            measurement: &loaded.measurement,
            best: best_by_aic(&fits),
            fits,
        }))
    }

    /// The row that chooses the data: `label`, the examples, *Open CSV…* (the file arrives
    /// through `incoming` for data set `index`), then the refusal, what is loaded and how a
    /// rig record was reduced.
    pub fn chooser_ui(&mut self, ui: &mut Ui, label: &str, index: usize, incoming: &Incoming) {
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new(label).strong());
            egui::ComboBox::new(("fit example", index), "example")
                .selected_text(self.source().unwrap_or("none").to_owned())
                .show_ui(ui, |ui| {
                    for (name, text) in EXAMPLES {
                        if ui
                            .selectable_label(self.source() == Some(name), name)
                            .clicked()
                        {
                            self.load(name, text);
                        }
                    }
                })
                .response
                .on_hover_text("A shipped example measurement (assets/data/)");
            if ui
                .button("Open CSV…")
                .on_hover_text(
                    "Your own measurement: f_hz,storage_n_per_m,loss_n_per_m, \
                     f_hz,magnitude_n_per_m,loss_angle_deg, or rig records \
                     t_s,x_m,f_n[,test] (SI units). You can also drop the file onto the window.",
                )
                .clicked()
            {
                incoming.open_dialog(ui.ctx(), index);
            }
        });
        if let Some(message) = &self.message {
            ui.colored_label(ui.visuals().error_fg_color, message);
        }
        let Some(measurement) = self.measurement() else {
            return;
        };
        let (low, high) = measurement
            .points
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(lo, hi), p| (lo.min(p.f_hz), hi.max(p.f_hz)));
        ui.label(format!(
            "Loaded: {} ({} points, {low:.3}–{high:.3} Hz)",
            measurement.source,
            measurement.points.len(),
        ));
        if !measurement.notes.is_empty() {
            egui::CollapsingHeader::new(format!(
                "How its {} rig tests were reduced",
                measurement.tests.len()
            ))
            .id_salt(("fit notes", index))
            .show(ui, |ui| {
                for note in &measurement.notes {
                    ui.label(RichText::new(note).small());
                }
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rig record of `periods` periods of 1 Hz at 40 samples per period, the force `force(t)`.
    fn rig(periods: usize, force: impl Fn(f64) -> f64) -> String {
        let mut text = String::from("t_s,x_m,f_n\n");
        for i in 0..=periods * 40 {
            let t = i as f64 / 40.0;
            let x = 0.01 * (std::f64::consts::TAU * t).sin();
            text.push_str(&format!("{t},{x},{}\n", force(t)));
        }
        text
    }

    #[test]
    fn every_kind_of_bad_data_is_refused_with_its_place_and_changes_nothing() {
        let table = "f_hz,storage_n_per_m,loss_n_per_m\n";
        let spring = |t: f64| 1000.0 * (std::f64::consts::TAU * t).sin();
        let cases = [
            ("f_hz,storage_n_per_m\n1,2\n".to_owned(), "column loss_n_per_m"),
            (format!("{table}1,100,10\n2,NaN,20\n3,100,30\n"), "line 3, column storage_n_per_m"),
            (format!("{table}1,100,10\n2,100,soft\n3,100,30\n"), "line 3, column loss_n_per_m"),
            (format!("{table}1,100,10\n2,100,20\n"), "column f_hz"),
            (format!("{table}1,100,10\n-2,100,20\n3,100,30\n"), "line 3, column f_hz"),
            (rig(4, spring).replacen("\n0.05,", "\n0.025,", 1), "line 4, column t_s"),
            (rig(1, spring), "column t_s"),
            (rig(4, |_| 50.0), "column f_n"),
        ];
        let mut set = DataSet::example("fractional-damper.csv");
        let before = set.measurement().cloned();
        assert!(before.is_some());
        for (text, place) in cases {
            set.load("bad.csv", &text);
            let message = set.message.clone().unwrap_or_default();
            assert!(message.starts_with("bad.csv: line ") || message.starts_with("bad.csv: column "), "{message}");
            assert!(message.contains(place), "{place}: {message}");
            assert!(message.ends_with("(nothing was loaded)"), "{message}");
            assert_eq!(set.measurement(), before.as_ref());
        }
        // Bytes that are not UTF-8 are refused likewise.
        set.take_file(("binary.csv".to_owned(), Ok(vec![0xff, 0xfe, 0x00])));
        assert!(set.message.as_deref().unwrap_or_default().starts_with("binary.csv: cannot read it"));
        assert_eq!(set.measurement(), before.as_ref());
    }
}
