//! What changes the app's state as a whole: a toolbar request, a preset, an experiment, a
//! link, a pin, an export. The frame (`app/mod.rs`) calls these; they are the only writers of
//! the state besides the controls and the views' requests, so that a reader sees every
//! field's writers in these two files.

use super::export;
use super::panels;
use super::panels::experiments::Experiment;
use super::panels::teach::Request;
use super::pin::Pin;
use super::presets::Preset;
use super::url_state::LinkState;
use super::{link, views, FracrideApp};
use crate::app::console::log_line;

impl FracrideApp {
    /// Carries out what the user asked for in the toolbar or a teaching window.
    pub(super) fn carry_out(&mut self, request: Request, ctx: &egui::Context) {
        match request {
            Request::Preset(key) => {
                self.apply_preset(key);
            }
            Request::Experiment(key) => {
                self.start_experiment(key);
            }
            Request::CopyLink => {
                let link = self.teaching.share_link(&self.link_state());
                ctx.copy_text(link.clone());
                self.teaching.show_message(format!("Copied {link}"));
            }
            Request::ExportCsv => self.export_csv(),
            Request::SavePng => {
                let name = format!("{}.png", self.file_stem());
                self.teaching.request_screenshot(ctx, name);
            }
        }
    }

    /// The name of an export of what the view shows: the view and the parameters, then the
    /// sweep and the compared or pinned run if they are drawn (`…_sweep-alpha_pinned`).
    pub(super) fn file_stem(&self) -> String {
        let mut held = Vec::new();
        if self.view.draws_runs() {
            if self.sweep.enabled {
                held.push(format!("sweep-{}", self.sweep.param.spec().key));
            }
            if let Some(pinned) = self.pinned.drawn() {
                held.push(pinned.name.to_owned());
            }
        }
        export::file_stem(self.view, &self.params, &held)
    }

    pub(super) fn export_csv(&mut self) {
        let view = self.view;
        let csv = self.with_view_context(|views, context| views.csv(view, context));
        let name = format!("{}.csv", self.file_stem());
        let outcome = export::save(&name, csv.as_bytes(), "text/csv");
        self.teaching
            .show_message(outcome.unwrap_or_else(|error| error));
    }

    /// Applies a preset by its key; returns whether the key is known.
    pub fn apply_preset(&mut self, key: &str) -> bool {
        match Preset::from_key(key) {
            Some(preset) => {
                self.params = preset.applied_to(&self.params);
                self.refused = None;
                true
            }
            None => false,
        }
    }

    /// Opens a guided experiment by its key: sets its state and shows its question; returns
    /// whether the key is known.
    pub fn start_experiment(&mut self, key: &str) -> bool {
        let Some(experiment) = Experiment::from_key(key) else {
            return false;
        };
        let setup = experiment.setup();
        self.params = setup.params;
        self.view = setup.view;
        self.study = None;
        self.refused = None;
        self.pin(setup.ghost.map_or(Pin::None, Pin::Run));
        match setup.sweep {
            Some((param, values)) => {
                self.sweep.enabled = true;
                self.sweep.param = param;
                self.sweep.count = values.len().min(panels::sweep::MAX_VALUES);
                for (slot, value) in self.sweep.values.iter_mut().zip(values) {
                    *slot = value;
                }
                self.sweep.both_axles = false;
            }
            None => self.sweep.enabled = false,
        }
        self.teaching.open_experiment(experiment);
        true
    }

    /// Restores the state of a link's fragment (`alpha=0.7&view=frf&sweep=…&pin=…`, with or
    /// without `#`, see [`url_state`]): the usable entries over the defaults, the view, the
    /// sweep and the pinned run (computed here, drawn as the ghost); what was ignored goes to
    /// the note ([`FracrideApp::link_note`]).
    pub fn apply_link(&mut self, fragment: &str) {
        let mut restored = link::parse_link(fragment);
        if restored.has_entries {
            self.params = restored.params;
        }
        if let Some(view) = restored.view {
            self.view = view;
        }
        if let Some(map) = restored.map.take() {
            self.views.map = map;
        }
        let restored_sweep = restored.sweep.is_some();
        if let Some(sweep) = restored.sweep.take() {
            self.sweep = sweep;
        }
        if let Some(matching) = restored.compare {
            self.equivalent.enabled = true;
            self.equivalent.matching = matching;
        } else if let Some(params) = restored.pin {
            self.pin(Pin::Run(params));
        }
        self.crash_worker = restored.flags.dev && restored.flags.crash_worker;
        self.teaching
            .set_link(restored.note_lines(), restored.flags.clone());
        if restored.has_entries
            || restored.view.is_some()
            || restored_sweep
            || restored.pin.is_some()
            || restored.compare.is_some()
        {
            log_line(&format!(
                "fracride: link restored #{}",
                self.state_fragment()
            ));
        }
        if let Some(note) = self.teaching.link_note() {
            log_line(&format!("fracride: {note}"));
        }
    }

    /// What a link to the current state holds.
    pub(super) fn link_state(&self) -> LinkState {
        LinkState {
            params: self.params,
            view: self.view,
            sweep: self.sweep.enabled.then(|| self.sweep.clone()),
            pin: self.pinned.pin().params().copied(),
            map: (self.views.map != views::MapView::default()).then(|| self.views.map.clone()),
            compare: self.equivalent.enabled.then_some(self.equivalent.matching),
        }
    }

    /// Pins `pin` (or unpins) and takes its result if it is already computed.
    pub(super) fn pin(&mut self, pin: Pin) {
        self.pinned.set(pin);
        self.update_pinned();
    }

    /// Takes the pinned run's result from the cache once it is there; a pinned run that
    /// cannot be computed is unpinned, with a message that says why.
    pub(super) fn update_pinned(&mut self) {
        if let Err(message) = self.pinned.update(&mut self.results.engine) {
            self.teaching.show_message(message);
        }
    }
}
