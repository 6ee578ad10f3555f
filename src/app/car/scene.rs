//! The car's scene: its state at an instant, the world-to-screen mapping fitted to the strip
//! (to scale, large enough that the motion over the whole record at the chosen exaggeration
//! stays inside), and the drawing of one frame with its springs and dampers.

use crate::analysis::recompute::Analysis;
use crate::app::car::playback::sample_at;
use crate::app::plot::helpers::{format_value, RUN_COLORS};
use crate::model::half_car::Dof;
use crate::model::road::RoadSurface;
use crate::Derivative;
use egui::{Painter, Pos2, Rect, Shape, Stroke, Vec2};

/// Wheel radius as drawn, m.
const WHEEL_RADIUS_M: f64 = 0.32;
/// Height of the body's underside above the axle at rest, m.
const SUSPENSION_LENGTH_M: f64 = 0.42;
/// Body (lower part) height, m.
const BODY_HEIGHT_M: f64 = 0.5;
/// Cabin height above the body, m.
const CABIN_HEIGHT_M: f64 = 0.38;
/// Overhang of the body beyond the axles, m.
const OVERHANG_M: f64 = 0.75;
/// Road shown beyond the body at either end, m.
const ROAD_MARGIN_M: f64 = 1.2;
/// Order from which a damper counts as viscous (drawn as a dashpot).
pub const VISCOUS_ORDER: f64 = 1.0 - 1e-9;
/// Width kept free for the legend at the view's left, points, with no road under it (on a
/// view at least twice as wide; a narrower one puts the legend below the view).
pub const LEGEND_WIDTH: f32 = 250.0;

/// The car's state at one instant, m and rad, before exaggeration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CarState {
    /// Time, s.
    pub t_s: f64,
    /// Body bounce zc.
    pub zc_m: f64,
    /// Pitch θ.
    pub theta_rad: f64,
    /// Front axle z1.
    pub z1_m: f64,
    /// Rear axle z2.
    pub z2_m: f64,
    /// Front road input z01.
    pub z01_m: f64,
    /// Rear road input z02.
    pub z02_m: f64,
}

impl CarState {
    /// The state at `t_s`, interpolated between samples; `None` where a value is not finite.
    pub fn at(analysis: &Analysis, t_s: f64) -> Option<Self> {
        let response = &analysis.response;
        let value = |dof| {
            sample_at(
                response,
                response.series(dof, Derivative::Displacement),
                t_s,
            )
        };
        Some(Self {
            t_s,
            zc_m: value(Dof::Bounce)?,
            theta_rad: value(Dof::Pitch)?,
            z1_m: value(Dof::FrontAxle)?,
            z2_m: value(Dof::RearAxle)?,
            z01_m: sample_at(response, &response.road_front_m, t_s)?,
            z02_m: sample_at(response, &response.road_rear_m, t_s)?,
        })
    }

    /// One line with every coordinate, in mm and mrad.
    pub fn readout(&self) -> String {
        format!(
            "t = {:.2} s · zc = {} mm · θ = {} mrad · z1 = {} mm · z2 = {} mm · road z01 = {} mm, z02 = {} mm",
            self.t_s,
            format_value(self.zc_m * 1e3),
            format_value(self.theta_rad * 1e3),
            format_value(self.z1_m * 1e3),
            format_value(self.z2_m * 1e3),
            format_value(self.z01_m * 1e3),
            format_value(self.z02_m * 1e3)
        )
    }
}

/// World (m, up) to screen mapping and the drawing of one frame.
#[derive(Clone, Copy, Debug)]
pub struct Scene {
    rect: Rect,
    /// Screen points per metre, both axes.
    scale: f32,
    /// World x at the rect's left edge, m.
    x_left_m: f64,
    /// Screen x of the centre of mass.
    cm_x: f32,
    /// Screen y of the road's zero level.
    ground_y: f32,
    /// Width of the legend's column at the left, points (0 without it): the road starts
    /// right of it, so that its line never strikes through the legend's text.
    legend_width: f32,
    exaggeration: f64,
    a_m: f64,
    b_m: f64,
    speed_mps: f64,
}

/// The extremes of the drawn motion over the whole record, m and rad, before exaggeration:
/// what the drawing must keep inside its rect.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MotionRange {
    /// Lowest and highest body bounce zc.
    pub zc_m: (f64, f64),
    /// Largest |θ|.
    pub theta_abs_rad: f64,
    /// Lowest and highest axle displacement (z1 and z2).
    pub axle_m: (f64, f64),
    /// Lowest and highest road height under the wheels (z01 and z02).
    pub road_m: (f64, f64),
}

/// The smallest and largest finite values of `series` (`(0, 0)` without any).
fn extremes<'v>(series: impl IntoIterator<Item = &'v f64>) -> (f64, f64) {
    series
        .into_iter()
        .filter(|value| value.is_finite())
        .fold((0.0, 0.0), |(lo, hi), &value| {
            (lo.min(value), hi.max(value))
        })
}

impl MotionRange {
    /// The range of `analysis`'s response.
    pub fn of(analysis: &Analysis) -> Self {
        let response = &analysis.response;
        let series = |dof| response.series(dof, Derivative::Displacement);
        let theta = extremes(series(Dof::Pitch));
        Self {
            zc_m: extremes(series(Dof::Bounce)),
            theta_abs_rad: theta.0.abs().max(theta.1.abs()),
            axle_m: extremes(series(Dof::FrontAxle).iter().chain(series(Dof::RearAxle))),
            road_m: extremes(response.road_front_m.iter().chain(&response.road_rear_m)),
        }
    }

    /// The lowest and highest world height the drawing reaches at `exaggeration`, m: the
    /// road and the wheels' bottoms below, the cabin's roof above, the body's ends raised or
    /// lowered by the largest pitch over half the body's length.
    pub fn vertical_extent_m(&self, a_m: f64, b_m: f64, exaggeration: f64) -> (f64, f64) {
        let e = exaggeration;
        let half_length = a_m.max(b_m) + OVERHANG_M;
        let lean = half_length * (e * self.theta_abs_rad).atan().sin();
        let body_rest = WHEEL_RADIUS_M + SUSPENSION_LENGTH_M;
        let roof = body_rest + e * self.zc_m.1 + lean + BODY_HEIGHT_M + CABIN_HEIGHT_M;
        let underside = body_rest + e * self.zc_m.0 - lean;
        let wheels_bottom = e * self.axle_m.0;
        let low = (e * self.road_m.0).min(wheels_bottom).min(underside);
        let high = roof
            .max(WHEEL_RADIUS_M * 2.0 + e * self.axle_m.1)
            .max(e * self.road_m.1);
        (low.min(0.0), high)
    }
}

/// Room kept free above the roof and below the lowest point, points.
const FIT_MARGIN_PT: f32 = 6.0;
/// The road drawn below the lowest point, m (the ground and the distance posts).
const GROUND_BELOW_M: f64 = 0.12;

impl Scene {
    /// The scene in `rect`: to scale in both directions, as large as the car's length and its
    /// vertical extent over the whole record at `exaggeration` allow, so that the roof and the
    /// wheels stay inside at any time.
    pub fn new(
        rect: Rect,
        params: &crate::Params,
        range: &MotionRange,
        exaggeration: f64,
        legend_inside: bool,
    ) -> Self {
        let body = params.loaded_body();
        let (a_m, b_m) = (body.a_m, body.b_m);
        let car_length_m = a_m + b_m + 2.0 * OVERHANG_M + 2.0 * ROAD_MARGIN_M;
        let (low_m, high_m) = range.vertical_extent_m(a_m, b_m, exaggeration);
        let low_m = low_m - GROUND_BELOW_M;
        let legend = if legend_inside { LEGEND_WIDTH } else { 0.0 };
        let car_width = rect.width() - legend;
        let usable_height = (rect.height() - 2.0 * FIT_MARGIN_PT).max(1.0);
        let scale = (f64::from(car_width) / car_length_m)
            .min(f64::from(usable_height) / (high_m - low_m))
            .max(1e-3) as f32;
        // The body's ends lie OVERHANG_M beyond both axles: centre the body, not the CoM.
        let cm_x = rect.left() + legend + car_width / 2.0 + ((b_m - a_m) / 2.0) as f32 * scale;
        // The drawing's extent centred in the rect's height.
        let drawn_height = (high_m - low_m) as f32 * scale;
        let top = rect.top() + (rect.height() - drawn_height) / 2.0;
        Self {
            rect,
            scale,
            x_left_m: 0.0,
            cm_x,
            ground_y: top + high_m as f32 * scale,
            legend_width: legend,
            exaggeration,
            a_m,
            b_m,
            speed_mps: params.speed_mps(),
        }
    }

    /// Screen position of world `(x, y)`; `y` is already exaggerated where it should be.
    fn to_screen(self, x_m: f64, y_m: f64) -> Pos2 {
        Pos2::new(
            self.rect.left() + ((x_m - self.x_left_m) as f32) * self.scale,
            self.ground_y - (y_m as f32) * self.scale,
        )
    }

    /// Scrolls the world so that the car at `s` sits where the scene put it: the front wheel
    /// is at x = v t, the centre of mass a behind it.
    fn place(&mut self, s: &CarState) {
        let x_cm = self.speed_mps * s.t_s - self.a_m;
        self.x_left_m = x_cm - f64::from((self.cm_x - self.rect.left()) / self.scale);
    }

    /// A point of the body, `along_m` ahead of the centre of mass and `up_m` above the body's
    /// underside: a rigid shape rotated by the (exaggerated) pitch about the centre of mass.
    /// zc1 = zc − aθ at the front, so the front goes down for positive θ.
    fn body_point(&self, s: &CarState, along_m: f64, up_m: f64) -> Pos2 {
        let e = self.exaggeration;
        let angle = (-e * s.theta_rad).atan();
        let (sin, cos) = angle.sin_cos();
        let x_cm = self.speed_mps * s.t_s - self.a_m;
        let cm_y = WHEEL_RADIUS_M + SUSPENSION_LENGTH_M + e * s.zc_m;
        self.to_screen(
            x_cm + along_m * cos - up_m * sin,
            cm_y + along_m * sin + up_m * cos,
        )
    }

    /// The body's and the cabin's outlines at `s`, on screen.
    fn body_outline(&self, s: &CarState) -> ([Pos2; 5], [Pos2; 4]) {
        let front_end = self.a_m + OVERHANG_M;
        let rear_end = -self.b_m - OVERHANG_M;
        let point = |along_m, up_m| self.body_point(s, along_m, up_m);
        (
            [
                point(rear_end, 0.0),
                point(front_end, 0.0),
                point(front_end, BODY_HEIGHT_M * 0.75),
                point(front_end - 0.25, BODY_HEIGHT_M),
                point(rear_end, BODY_HEIGHT_M),
            ],
            [
                point(rear_end + 0.45, BODY_HEIGHT_M),
                point(front_end - 0.9, BODY_HEIGHT_M),
                point(front_end - 1.5, BODY_HEIGHT_M + CABIN_HEIGHT_M),
                point(rear_end + 0.8, BODY_HEIGHT_M + CABIN_HEIGHT_M),
            ],
        )
    }

    /// World x where the road starts: at the rect's left, or right of the legend's column.
    fn road_start_m(&self) -> f64 {
        self.x_left_m + f64::from(self.legend_width / self.scale)
    }

    /// The road's surface on screen, every 2 points from [`Scene::road_start_m`] to world x
    /// `x_right_m`.
    fn road_line(&self, surface: &RoadSurface, x_right_m: f64) -> Vec<Pos2> {
        let step_m = 2.0 / f64::from(self.scale);
        let mut road = Vec::new();
        let mut x = self.road_start_m();
        while x <= x_right_m + step_m {
            road.push(self.to_screen(x, self.exaggeration * surface.height_m(x)));
            x += step_m;
        }
        road
    }

    /// The screen position of an axle at world x `x_m` with displacement `z_m`.
    fn axle(&self, x_m: f64, z_m: f64) -> Pos2 {
        self.to_screen(x_m, WHEEL_RADIUS_M + self.exaggeration * z_m)
    }

    pub fn draw(
        mut self,
        painter: &Painter,
        visuals: &egui::Visuals,
        analysis: &Analysis,
        s: &CarState,
    ) {
        let e = self.exaggeration;
        self.place(s);
        let ink = visuals.text_color();
        let stroke = Stroke::new(1.6, ink);
        let thin = Stroke::new(1.0, ink);
        let x_front = self.speed_mps * s.t_s;
        let x_rear = x_front - self.a_m - self.b_m;
        let x_right_m = self.x_left_m + f64::from(self.rect.width() / self.scale);

        // The road surface, scrolling under the car, with posts every metre to show the motion
        // on a flat stretch.
        let surface = &analysis.surface;
        let road = self.road_line(surface, x_right_m);
        // The ground under the wavy surface: one mesh of vertical strips (a wavy outline is not
        // convex, and one shape per strip would cost more than the plots).
        let road_fill = visuals.widgets.inactive.bg_fill;
        let mut ground = egui::Mesh::default();
        for (index, &top) in road.iter().enumerate() {
            ground.colored_vertex(top, road_fill);
            ground.colored_vertex(Pos2::new(top.x, self.rect.bottom()), road_fill);
            if index > 0 {
                let k = 2 * index as u32;
                ground.add_triangle(k - 2, k - 1, k);
                ground.add_triangle(k - 1, k, k + 1);
            }
        }
        painter.add(Shape::mesh(ground));
        painter.add(Shape::line(road, Stroke::new(2.0, ink)));
        let mut post = self.road_start_m().ceil();
        while post <= x_right_m {
            let top = self.to_screen(post, e * surface.height_m(post));
            painter.line_segment([top, top + Vec2::new(0.0, 8.0)], thin);
            post += 1.0;
        }

        let body_color = RUN_COLORS[0].gamma_multiply(0.55);
        let (body, cabin) = self.body_outline(s);
        painter.add(Shape::convex_polygon(body.to_vec(), body_color, stroke));
        painter.add(Shape::convex_polygon(
            cabin.to_vec(),
            body_color.gamma_multiply(0.6),
            stroke,
        ));
        let body_point = |along_m: f64, up_m: f64| self.body_point(s, along_m, up_m);
        // The centre of mass (where zc and θ are measured).
        let cm_screen = body_point(0.0, BODY_HEIGHT_M * 0.5);
        painter.circle(cm_screen, 5.0, visuals.extreme_bg_color, stroke);
        painter.line_segment(
            [
                cm_screen - Vec2::new(5.0, 0.0),
                cm_screen + Vec2::new(5.0, 0.0),
            ],
            thin,
        );
        painter.line_segment(
            [
                cm_screen - Vec2::new(0.0, 5.0),
                cm_screen + Vec2::new(0.0, 5.0),
            ],
            thin,
        );

        let params = &analysis.params;
        let suspension_viscous = params.alpha >= VISCOUS_ORDER;
        let tire_viscous = params.beta >= VISCOUS_ORDER;
        let radius = WHEEL_RADIUS_M as f32 * self.scale;
        let contact_dot = visuals.warn_fg_color;
        for (x_axle, along, z_axle, z_road) in [
            (x_front, self.a_m, s.z1_m, s.z01_m),
            (x_rear, -self.b_m, s.z2_m, s.z02_m),
        ] {
            let axle = self.axle(x_axle, z_axle);
            let contact = self.to_screen(x_axle, e * z_road);
            let attach = body_point(along, 0.0);
            // Wheel and hub.
            painter.circle_stroke(axle, radius, Stroke::new(3.0, ink.gamma_multiply(0.55)));
            painter.circle_filled(axle, 3.5, ink);
            painter.circle_filled(contact, 3.0, contact_dot);
            // Tire: spring and damper side by side between the road contact and the hub.
            let gap = radius * 0.28;
            spring(
                painter,
                contact - Vec2::new(gap, 0.0),
                axle - Vec2::new(gap, 0.0),
                5.0,
                4,
                thin,
            );
            damper(
                painter,
                contact + Vec2::new(gap, 0.0),
                axle + Vec2::new(gap, 0.0),
                5.0,
                tire_viscous,
                thin,
            );
            painter.line_segment(
                [contact - Vec2::new(gap, 0.0), contact + Vec2::new(gap, 0.0)],
                thin,
            );
            painter.line_segment(
                [axle - Vec2::new(gap, 0.0), axle + Vec2::new(gap, 0.0)],
                thin,
            );
            // Suspension: spring and damper between the hub and the body.
            let offset = Vec2::new(radius * 0.45, 0.0);
            spring(painter, axle - offset, attach - offset, 7.0, 6, stroke);
            damper(
                painter,
                axle + offset,
                attach + offset,
                7.0,
                suspension_viscous,
                stroke,
            );
            painter.line_segment([axle - offset, axle + offset], stroke);
            painter.line_segment([attach - offset, attach + offset], stroke);
        }
    }
}

/// The length of `from → to` and its unit vector; `None` below one point, too short to draw.
fn direction(from: Pos2, to: Pos2) -> Option<(f32, Vec2)> {
    let axis = to - from;
    let length = axis.length();
    (length >= 1.0).then(|| (length, axis / length))
}

/// A zigzag spring from `from` to `to`, `half_width` wide either side, with `coils` turns.
pub fn spring(
    painter: &Painter,
    from: Pos2,
    to: Pos2,
    half_width: f32,
    coils: usize,
    stroke: Stroke,
) {
    let Some((length, along)) = direction(from, to) else {
        return;
    };
    let across = along.rot90();
    // Straight leads at both ends, the zigzag in between.
    let lead = 0.15 * length;
    let mut points = vec![from, from + along * lead];
    let zigs = 2 * coils;
    for k in 0..zigs {
        let fraction = (k as f32 + 0.5) / zigs as f32;
        let side = if k % 2 == 0 { 1.0 } else { -1.0 };
        points.push(
            from + along * (lead + fraction * (length - 2.0 * lead)) + across * side * half_width,
        );
    }
    points.push(to - along * lead);
    points.push(to);
    painter.add(Shape::line(points, stroke));
}

/// A damper from `from` to `to`: the classical dashpot when `viscous`, otherwise the springpot
/// (a diamond) of a fractional element.
pub fn damper(
    painter: &Painter,
    from: Pos2,
    to: Pos2,
    half_width: f32,
    viscous: bool,
    stroke: Stroke,
) {
    let Some((length, along)) = direction(from, to) else {
        return;
    };
    let across = along.rot90() * half_width;
    let middle = from + along * (0.5 * length);
    if viscous {
        // Cylinder open towards `to`, with the piston rod coming from `to`.
        let bottom = from + along * (0.3 * length);
        let top = from + along * (0.7 * length);
        painter.line_segment([from, bottom], stroke);
        painter.add(Shape::line(
            vec![top + across, bottom + across, bottom - across, top - across],
            stroke,
        ));
        let piston = middle + along * (0.05 * length);
        painter.line_segment([piston + across * 0.75, piston - across * 0.75], stroke);
        painter.line_segment([piston, to], stroke);
    } else {
        let low = middle - along * half_width * 1.4;
        let high = middle + along * half_width * 1.4;
        painter.line_segment([from, low], stroke);
        painter.add(Shape::closed_line(
            vec![low, middle + across, high, middle - across],
            stroke,
        ));
        painter.line_segment([high, to], stroke);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_road_starts_right_of_the_legend_in_a_short_strip() {
        // A study's strip: short, so that the legend's lines reach down to the road.
        let params = crate::Params::default();
        let surface = RoadSurface::new(&params);
        let rect = Rect::from_min_size(Pos2::new(20.0, 300.0), Vec2::new(900.0, 90.0));
        for legend_inside in [true, false] {
            let mut scene = Scene::new(rect, &params, &MotionRange::default(), 5.0, legend_inside);
            scene.place(&CarState {
                t_s: 1.0,
                zc_m: 0.0,
                theta_rad: 0.0,
                z1_m: 0.0,
                z2_m: 0.0,
                z01_m: 0.0,
                z02_m: 0.0,
            });
            let right_m = scene.x_left_m + f64::from(rect.width() / scene.scale);
            let road = scene.road_line(&surface, right_m);
            let first = road.first().expect("a road").x;
            let legend_right = rect.left() + LEGEND_WIDTH;
            if legend_inside {
                assert!(first >= legend_right - 0.5, "the road starts at {first}");
            } else {
                assert!(
                    (first - rect.left()).abs() < 0.5,
                    "the road starts at {first}"
                );
            }
            assert!(road.last().expect("a road").x >= rect.right() - 2.0);
        }
    }

    #[test]
    fn the_car_stays_inside_its_strip_at_the_largest_exaggeration() {
        // Extremes of a rough random road (class E) at 20×: the body moves ±6 cm and pitches
        // ±30 mrad, the axles and the road ±4 cm.
        let range = MotionRange {
            zc_m: (-0.06, 0.06),
            theta_abs_rad: 0.03,
            axle_m: (-0.04, 0.04),
            road_m: (-0.04, 0.04),
        };
        let params = crate::Params::default();
        for (width, height) in [(1000.0, 150.0), (390.0, 110.0), (1400.0, 190.0)] {
            let rect = Rect::from_min_size(Pos2::new(20.0, 300.0), Vec2::new(width, height));
            for exaggeration in [1.0, 5.0, 20.0] {
                let scene = Scene::new(rect, &params, &range, exaggeration, width >= 500.0);
                for zc in [range.zc_m.0, range.zc_m.1] {
                    for theta in [-range.theta_abs_rad, range.theta_abs_rad] {
                        for z in [range.axle_m.0, range.axle_m.1] {
                            let state = CarState {
                                t_s: 1.0,
                                zc_m: zc,
                                theta_rad: theta,
                                z1_m: z,
                                z2_m: z,
                                z01_m: range.road_m.0,
                                z02_m: range.road_m.1,
                            };
                            let mut scene = scene;
                            scene.place(&state);
                            let (body, cabin) = scene.body_outline(&state);
                            let x_front = scene.speed_mps * state.t_s;
                            let radius = WHEEL_RADIUS_M as f32 * scene.scale;
                            let wheel_bottom = scene.axle(x_front, z).y + radius;
                            let wheel_top = scene.axle(x_front, z).y - radius;
                            for point in body.iter().chain(&cabin) {
                                assert!(
                                    rect.contains(*point),
                                    "{width}×{height} at {exaggeration}×: {point:?} outside {rect:?}"
                                );
                            }
                            assert!(wheel_bottom <= rect.bottom() && wheel_top >= rect.top());
                        }
                    }
                }
            }
        }
    }
}
