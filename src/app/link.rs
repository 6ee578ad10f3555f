//! The opened link: its fragment parsed (see [`crate::app::url_state`]), and the note about what
//! of it was not used. The note is a small overlay at the bottom of the views, so that it moves
//! no control (the toolbar, the tabs and the sliders stay where they are), with Dismiss always
//! at its top and its lines in a scrolled area of bounded height.

use crate::app::panels::studies::{self, StudyRequest};
use crate::app::url_state::{self, Ignored, IgnoredReason, Restored};
use egui::{Align2, Context, Key, Rect, RichText};

/// A link's fragment parsed (see [`url_state::parse_fragment`]), with a study name that is
/// not one of the known studies among the ignored entries.
pub fn parse_link(fragment: &str) -> Restored {
    let mut restored = url_state::parse_fragment(fragment);
    if let Some(name) = &restored.flags.study {
        if StudyRequest::from_key(name).is_none() {
            restored.ignored.push(Ignored {
                entry: format!("study={name}"),
                reason: IgnoredReason::UnknownStudy {
                    known: studies::study_keys(),
                },
            });
        }
    }
    restored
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
