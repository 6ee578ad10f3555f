//! The opened link: its state restored (see [`super::url_state`]), and the note about what of
//! it was not used. The note is a small overlay at the bottom of the views, so that it moves
//! no control (the toolbar, the tabs and the sliders stay where they are), with Dismiss always
//! at its top and its lines in a scrolled area of bounded height.

use super::console::log_line;
use super::studies_view::{self, StudyRequest};
use super::url_state::{self, Ignored, IgnoredReason, LinkState};
use super::FracrideApp;
use crate::Params;
use egui::{Align2, Context, Key, Rect, RichText};

impl FracrideApp {
    /// Restores the state of a link's fragment (`alpha=0.7&view=frf&sweep=…&pin=…`, with or
    /// without `#`, see [`url_state`]): the usable entries over the defaults, the view, the
    /// sweep and the pinned run (computed here, drawn as the ghost); what was ignored goes to
    /// the note ([`FracrideApp::link_note`]).
    pub fn apply_link(&mut self, fragment: &str) {
        let mut restored = url_state::parse_fragment(fragment);
        if let Some(name) = &restored.flags.study {
            if StudyRequest::from_key(name).is_none() {
                restored.ignored.push(Ignored {
                    entry: format!("study={name}"),
                    reason: IgnoredReason::UnknownStudy {
                        known: studies_view::study_keys(),
                    },
                });
            }
        }
        if restored.has_entries {
            self.params = restored.params;
        }
        if let Some(view) = restored.view {
            self.view = view;
        }
        let restored_sweep = restored.sweep.is_some();
        if let Some(sweep) = restored.sweep.take() {
            self.sweep = sweep;
        }
        let mut lines = restored.note_lines();
        if let Some(pinned) = restored.pin {
            match self.results.engine.get_or_compute(&pinned) {
                Ok(analysis) => self.ghost = Some(analysis),
                Err(error) => lines.push(format!("no pinned run: it cannot be computed ({error})")),
            }
        }
        self.teaching.link_note.set(lines);
        self.teaching.flags = restored.flags.clone();
        if restored.has_entries
            || restored.view.is_some()
            || restored_sweep
            || restored.pin.is_some()
        {
            log_line(&format!(
                "fracride: link restored #{}",
                self.state_fragment()
            ));
        }
        if let Some(note) = self.teaching.link_note.text() {
            log_line(&format!("fracride: {note}"));
        }
    }

    /// The note about the entries of the opened link that were ignored, if any, on one line.
    pub fn link_note(&self) -> Option<String> {
        self.teaching.link_note.text()
    }

    /// The note about the opened link, over the bottom of `views` (the views' area).
    pub(super) fn link_note_ui(&mut self, ctx: &egui::Context, views: egui::Rect) {
        self.teaching.link_note.ui(ctx, views);
    }

    /// What a link to the current state holds.
    pub(super) fn link_state(&self) -> LinkState {
        LinkState {
            params: self.params,
            view: self.view,
            sweep: self.sweep.enabled.then(|| self.sweep.clone()),
            pin: self.ghost.as_ref().map(|ghost| ghost.params),
        }
    }

    /// The fragment that describes the current state (what "Copy link" shares, without `#`).
    pub fn state_fragment(&self) -> String {
        url_state::link_fragment(&self.link_state())
    }

    /// The parameters of the pinned run (the grey ghost), if a run is pinned.
    pub fn pinned_params(&self) -> Option<&Params> {
        self.ghost.as_ref().map(|ghost| &ghost.params)
    }
}

/// The note's widest extent, points.
const MAX_WIDTH: f32 = 520.0;

/// The height of the note's lines before they scroll, points (about five lines).
const MAX_LINES_HEIGHT: f32 = 90.0;

/// Distance from the edges of the views, points.
const MARGIN: f32 = 12.0;

/// The note and its state.
#[derive(Debug, Default)]
pub struct LinkNote {
    /// One line per kind of ignored entry; empty when there is nothing to say.
    lines: Vec<String>,
    /// Whether a widget had the keyboard focus at the end of the last frame: Escape then gave
    /// that widget up (a typed edit is cancelled) rather than dismissing the note.
    focus_last_frame: bool,
}

impl LinkNote {
    /// Shows `lines` (nothing if empty).
    pub fn set(&mut self, lines: Vec<String>) {
        self.lines = lines;
    }

    /// The note on one line (`Link: …; …`), if there is one.
    pub fn text(&self) -> Option<String> {
        (!self.lines.is_empty()).then(|| format!("Link: {}", self.lines.join("; ")))
    }

    /// The note at the bottom left of `over` (the views' area). Escape dismisses it.
    pub fn ui(&mut self, ctx: &Context, over: Rect) {
        let focused = ctx.memory(|memory| memory.focused().is_some());
        let escape = ctx.input(|input| input.key_pressed(Key::Escape));
        let was_focused = std::mem::replace(&mut self.focus_last_frame, focused);
        if self.lines.is_empty() {
            return;
        }
        if escape && !was_focused {
            self.lines.clear();
            return;
        }
        let width = (over.width() - 2.0 * MARGIN).clamp(120.0, MAX_WIDTH);
        let mut dismiss = false;
        egui::Area::new(egui::Id::unique("link note"))
            .order(egui::Order::Foreground)
            .pivot(Align2::LEFT_BOTTOM)
            .fixed_pos(over.left_bottom() + egui::vec2(MARGIN, -MARGIN))
            .constrain_to(ctx.content_rect())
            .show(ctx, |ui| {
                egui::Frame::popup(ui.style()).show(ui, |ui| {
                    ui.set_width(width);
                    ui.horizontal(|ui| {
                        dismiss = ui
                            .button("Dismiss")
                            .on_hover_text("Hide this note (Esc); the state it describes stays")
                            .clicked();
                        ui.label(
                            RichText::new("Some of the link was not used")
                                .strong()
                                .color(ui.visuals().warn_fg_color),
                        );
                    });
                    egui::ScrollArea::vertical()
                        .max_height(MAX_LINES_HEIGHT)
                        .auto_shrink([false, true])
                        .show(ui, |ui| {
                            for line in &self.lines {
                                ui.label(line.as_str());
                            }
                        });
                });
            });
        if dismiss {
            self.lines.clear();
        }
    }
}
