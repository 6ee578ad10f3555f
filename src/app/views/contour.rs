//! Contour lines of a gridded field by marching squares, and the colour scale of the maps.

use egui::Color32;

/// The segments where the field `value(ix, iy)` on an `nx × ny` grid crosses `level`, in grid
/// coordinates (fractional indices), found cell by cell by linear interpolation along its
/// edges. Cells with a missing corner are skipped.
pub fn contour_segments(
    nx: usize,
    ny: usize,
    value: impl Fn(usize, usize) -> Option<f64>,
    level: f64,
) -> Vec<[[f64; 2]; 2]> {
    let mut segments = Vec::new();
    for ix in 0..nx.saturating_sub(1) {
        for iy in 0..ny.saturating_sub(1) {
            let corners = [(ix, iy), (ix + 1, iy), (ix + 1, iy + 1), (ix, iy + 1)];
            let values: Option<Vec<f64>> = corners.iter().map(|&(x, y)| value(x, y)).collect();
            let Some(values) = values else { continue };
            // Where each of the four edges is crossed, if it is.
            let mut crossings = Vec::with_capacity(4);
            for edge in 0..4 {
                let (a, b) = (edge, (edge + 1) % 4);
                let (va, vb) = (values[a] - level, values[b] - level);
                if (va < 0.0) != (vb < 0.0) {
                    let t = va / (va - vb);
                    let (pa, pb) = (corners[a], corners[b]);
                    crossings.push([
                        pa.0 as f64 + t * (pb.0 as f64 - pa.0 as f64),
                        pa.1 as f64 + t * (pb.1 as f64 - pa.1 as f64),
                    ]);
                }
            }
            // Two crossings: one segment; four (a saddle): two, paired along the edges.
            for pair in crossings.chunks_exact(2) {
                segments.push([pair[0], pair[1]]);
            }
        }
    }
    segments
}

/// A perceptually ordered colour for `t` in 0..1 (dark blue – teal – yellow, after viridis),
/// readable by most colour-blind readers and in greyscale.
pub fn colour(t: f64) -> Color32 {
    const STOPS: [[f64; 3]; 6] = [
        [68.0, 1.0, 84.0],
        [65.0, 68.0, 135.0],
        [42.0, 120.0, 142.0],
        [34.0, 168.0, 132.0],
        [122.0, 209.0, 81.0],
        [253.0, 231.0, 37.0],
    ];
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let position = t * (STOPS.len() - 1) as f64;
    let k = (position.floor() as usize).min(STOPS.len() - 2);
    let f = position - k as f64;
    let mix = |c: usize| (STOPS[k][c] + f * (STOPS[k + 1][c] - STOPS[k][c])).round() as u8;
    Color32::from_rgb(mix(0), mix(1), mix(2))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_plane_has_one_straight_contour() {
        // value = ix: the level 1.5 runs between columns 1 and 2, straight through all rows.
        let segments = contour_segments(4, 3, |ix, _| Some(ix as f64), 1.5);
        assert_eq!(segments.len(), 2);
        for segment in segments {
            for point in segment {
                assert!((point[0] - 1.5).abs() < 1e-12);
            }
        }
        assert!(contour_segments(4, 3, |_, _| None, 1.5).is_empty());
    }

    #[test]
    fn the_colour_scale_runs_from_dark_to_light() {
        let luminance = |c: Color32| 0.3 * c.r() as f64 + 0.59 * c.g() as f64 + 0.11 * c.b() as f64;
        let steps: Vec<f64> = (0..=10)
            .map(|k| luminance(colour(k as f64 / 10.0)))
            .collect();
        assert!(steps.windows(2).all(|w| w[1] > w[0]), "{steps:?}");
        assert_eq!(colour(f64::NAN), colour(0.0));
    }
}
