//! The car on the road: an animated side view of the half car, driven by the computed response
//! at the shared time cursor.
//!
//! Drawn with egui's painter, to scale horizontally and vertically at rest; every displacement
//! (road, axles, body bounce and pitch) is multiplied by the exaggeration factor, since the
//! motions are centimetres on a car metres long. The front is on the right; the road scrolls
//! to the left at the speed v. The springs are zigzags, a viscous damper (order 1) is the
//! classical dashpot, a fractional damper (order below 1) the springpot diamond, as in the
//! fractional-viscoelasticity literature (Koeller 1984). The scene itself (the fitting and
//! the drawing of a frame) is in `car_scene`.

use crate::analysis::recompute::Analysis;
use crate::app::car::playback::{Playback, RATE_RANGE};
use crate::app::car::scene::{
    damper, spring, CarState, MotionRange, Scene, LEGEND_WIDTH, VISCOUS_ORDER,
};
use crate::app::plot::drawn::record_drawing;
use crate::app::plot::helpers::format_value;
use egui::{Color32, Painter, Pos2, Rect, Sense, Stroke, Ui, Vec2};

/// Width of the view below which the playback rate and the exaggeration sliders take a row
/// each, points.
const NARROW_CONTROLS_PT: f32 = 560.0;

/// The controls (play, time, rate, exaggeration) and the animated side view of `analysis`,
/// `height` points tall; `run_name` says which run it is when several are shown. Returns
/// whether the car was drawn in motion this frame.
pub fn car_ui(
    ui: &mut Ui,
    playback: &mut Playback,
    analysis: &Analysis,
    run_name: Option<&str>,
    height: f32,
) -> bool {
    let t_end = analysis.params.t_end_s;
    // Plain rows: a slider with its text is one composite widget, which a wrapping row does
    // not move to the next line. On a phone each slider gets its own row instead, so that no
    // row widens the central panel beyond the screen.
    let narrow = ui.available_width() < NARROW_CONTROLS_PT;
    ui.horizontal(|ui| {
        let label = if playback.playing { "Pause" } else { "Play" };
        if ui
            .button(label)
            .on_hover_text("Run or stop the animation and the time cursor of every plot")
            .clicked()
        {
            playback.playing = !playback.playing;
        }
        ui.spacing_mut().slider_width = (ui.available_width() - 160.0).clamp(100.0, 320.0);
        ui.add(
            egui::Slider::new(&mut playback.time_s, 0.0..=t_end)
                .text("Time t")
                .suffix(" s")
                .fixed_decimals(2),
        )
        .on_hover_text(
            "The shared time cursor: the car, the line on the time plots, the marker on the \
             phase portraits and on the a_v curve. Click or drag on a time plot to set it too.",
        );
    });
    let rate = |ui: &mut Ui, playback: &mut Playback| {
        ui.add(
            egui::Slider::new(&mut playback.rate, RATE_RANGE.0..=RATE_RANGE.1)
                .logarithmic(true)
                .text("Playback rate")
                .suffix(" × real time")
                .fixed_decimals(2),
        )
        .on_hover_text("Simulated seconds per second of animation (slow motion below 1)");
    };
    let exaggeration = |ui: &mut Ui, playback: &mut Playback| {
        ui.add(
            egui::Slider::new(&mut playback.exaggeration, 1.0..=20.0)
                .logarithmic(true)
                .text("Exaggeration")
                .suffix(" ×")
                // egui's automatic decimals follow the pixel ratio ("2.0 ×" at ratio 2 for
                // "2.00 ×" at 1), which moved the row by a pixel or two: fixed ones do not.
                .fixed_decimals(2),
        )
        .on_hover_text(
            "Factor on every drawn displacement (road, axles, bounce, pitch); the geometry at \
             rest is to scale",
        );
    };
    if narrow {
        ui.horizontal(|ui| {
            ui.spacing_mut().slider_width = (ui.available_width() - 200.0).clamp(80.0, 200.0);
            rate(ui, playback);
        });
        ui.horizontal(|ui| {
            ui.spacing_mut().slider_width = (ui.available_width() - 150.0).clamp(80.0, 200.0);
            exaggeration(ui, playback);
        });
    } else {
        ui.horizontal(|ui| {
            rate(ui, playback);
            exaggeration(ui, playback);
        });
    }
    let time_s = playback.clamped_time_s(t_end);
    let (rect, _) = ui.allocate_exact_size(
        Vec2::new(ui.available_width(), height.max(80.0)),
        Sense::hover(),
    );
    record_drawing(ui, "car view", rect);
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 4.0, ui.visuals().extreme_bg_color);
    let Some(state) = CarState::at(analysis, time_s) else {
        painter.text(
            rect.center(),
            egui::Align2::CENTER_CENTER,
            "No finite response at this time",
            egui::FontId::proportional(14.0),
            ui.visuals().error_fg_color,
        );
        return false;
    };
    let legend_inside = rect.width() >= 2.0 * LEGEND_WIDTH;
    let scene = Scene::new(
        rect,
        &analysis.params,
        &MotionRange::of(analysis),
        playback.exaggeration,
        legend_inside,
    );
    scene.draw(&painter, ui.visuals(), analysis, &state);
    let lines = legend_lines(analysis, playback.exaggeration);
    if legend_inside {
        legend(&painter, rect, ui.visuals(), &lines);
    } else {
        narrow_legend(ui, &lines);
    }
    painter.text(
        rect.right_top() + Vec2::new(-10.0, 12.0),
        egui::Align2::RIGHT_CENTER,
        format!(
            "v = {} km/h, driving to the right",
            format_value(analysis.params.speed_kmh)
        ),
        egui::FontId::proportional(12.0),
        Color32::from_rgb(213, 94, 0),
    );
    let whose = run_name.map_or_else(String::new, |name| format!("The car shows {name}: "));
    ui.label(egui::RichText::new(format!("{whose}{}", state.readout())).small())
        .on_hover_text(rear_input_note(analysis));
    playback.playing
}

/// What the drawn rear contact means under the selected rear-input model.
fn rear_input_note(analysis: &Analysis) -> &'static str {
    match analysis.params.rear_input {
        crate::RearInput::PaperPhaseLead => {
            "Under the paper's rear input (eq. 28) the rear wheel follows A·sin(ωt + B(a+b)), \
             not the road drawn under it: the dot marks that input."
        }
        crate::RearInput::Delayed => {
            "The rear wheel meets the front wheel's road (a+b)/v later: the dot sits on the road."
        }
    }
}

/// Draws a legend symbol between two points.
type Symbol = fn(&Painter, Pos2, Pos2, Stroke);

/// The symbols of the legend with their texts.
const SYMBOLS: [(&str, Symbol); 3] = [
    ("spring k (N/m)", |p, a, b, s| spring(p, a, b, 4.0, 3, s)),
    ("viscous damper h·ż (order 1)", |p, a, b, s| {
        damper(p, a, b, 4.0, true, s)
    }),
    ("fractional damper h·D^order (springpot)", |p, a, b, s| {
        damper(p, a, b, 4.0, false, s)
    }),
];

/// The legend's text lines below the symbols: the dampers' kinds and the exaggeration.
fn legend_lines(analysis: &Analysis, exaggeration: f64) -> [String; 2] {
    let params = &analysis.params;
    let kind = |order: f64| {
        if order >= VISCOUS_ORDER {
            "viscous"
        } else {
            "fractional"
        }
    };
    [
        format!(
            "suspension α = {}: {}; tires β = {}: {}",
            format_value(params.alpha),
            kind(params.alpha),
            format_value(params.beta),
            kind(params.beta)
        ),
        format!(
            "displacements × {}; dot: the wheel's road input",
            format_value(exaggeration)
        ),
    ]
}

/// The legend in the view's top-left corner, in the column the scene keeps free for it.
fn legend(painter: &Painter, rect: Rect, visuals: &egui::Visuals, lines: &[String]) {
    let ink = visuals.text_color();
    let stroke = Stroke::new(1.2, ink);
    let font = egui::FontId::proportional(11.0);
    let mut y = rect.top() + 12.0;
    for (text, symbol) in SYMBOLS {
        let left = Pos2::new(rect.left() + 10.0, y);
        symbol(painter, left, left + Vec2::new(26.0, 0.0), stroke);
        painter.text(
            left + Vec2::new(32.0, 0.0),
            egui::Align2::LEFT_CENTER,
            text,
            font.clone(),
            ink,
        );
        y += 16.0;
    }
    for line in lines {
        painter.text(
            Pos2::new(rect.left() + 10.0, y),
            egui::Align2::LEFT_CENTER,
            line,
            font.clone(),
            ink,
        );
        y += 15.0;
    }
}

/// The legend below a view too narrow to spare a column for it: symbols and texts wrap.
fn narrow_legend(ui: &mut Ui, lines: &[String]) {
    let ink = ui.visuals().text_color();
    let stroke = Stroke::new(1.2, ink);
    ui.horizontal_wrapped(|ui| {
        for (text, symbol) in SYMBOLS {
            let (rect, _) = ui.allocate_exact_size(Vec2::new(28.0, 12.0), Sense::hover());
            symbol(
                ui.painter(),
                rect.left_center(),
                rect.right_center(),
                stroke,
            );
            ui.label(egui::RichText::new(text).small());
        }
    });
    for line in lines {
        ui.label(egui::RichText::new(line).small());
    }
}
