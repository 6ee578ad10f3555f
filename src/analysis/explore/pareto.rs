//! The trade-off between objectives over a grid of designs, and its non-dominated front.

use super::{check_road, evaluate_metrics, Axis, ExploreError, Metric, PixelError, MAX_PIXELS};
use crate::model::params::InRangeParams;

/// A grid of designs: 1 to 3 design axes (the first outermost), 2 or 3 objectives to
/// minimise, every other parameter fixed.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DesignSpace {
    /// The design axes.
    pub axes: Vec<Axis>,
    /// The objectives, each minimised.
    pub objectives: Vec<Metric>,
    /// Every parameter not on an axis; the axes' parameters at their first values.
    pub base: InRangeParams,
}

impl DesignSpace {
    /// A design grid, checked: 1–3 axes sharing no parameter, 2–3 objectives on `base`'s
    /// road, at most [`MAX_PIXELS`] designs.
    ///
    /// # Errors
    /// The first check that fails.
    pub fn new(
        axes: Vec<Axis>,
        objectives: Vec<Metric>,
        base: InRangeParams,
    ) -> Result<Self, ExploreError> {
        if !(1..=3).contains(&axes.len()) {
            return Err(ExploreError::DesignCount { count: axes.len() });
        }
        if !(2..=3).contains(&objectives.len()) {
            return Err(ExploreError::ObjectiveCount {
                count: objectives.len(),
            });
        }
        for (i, axis) in axes.iter().enumerate() {
            for other in &axes[..i] {
                if let Some(&shared) = axis.keys.iter().find(|key| other.keys.contains(key)) {
                    return Err(ExploreError::SharedKey(shared.spec().key));
                }
            }
        }
        let count = axes.iter().map(|axis| axis.count as u128).product::<u128>();
        if count > MAX_PIXELS as u128 {
            return Err(ExploreError::TooManyPoints {
                count,
                max: MAX_PIXELS,
            });
        }
        check_road(&objectives, &base)?;
        // As for a map: every design sets the axes' parameters, so one value for them in
        // `base` makes loading a design keep the grid.
        let mut base = base;
        for axis in &axes {
            axis.apply(&mut base, axis.from);
        }
        Ok(Self {
            axes,
            objectives,
            base,
        })
    }

    /// Number of designs.
    pub fn count(&self) -> usize {
        self.axes.iter().map(|axis| axis.count).product()
    }

    /// The axis values of design `index` (the first axis outermost).
    pub fn design_values(&self, index: usize) -> Vec<f64> {
        let mut rest = index;
        let mut values = vec![0.0; self.axes.len()];
        for (value, axis) in values.iter_mut().zip(&self.axes).rev() {
            *value = axis.value(rest % axis.count);
            rest /= axis.count;
        }
        values
    }

    /// The parameters of design `index`.
    pub fn design_params(&self, index: usize) -> InRangeParams {
        let mut params = self.base;
        for (axis, value) in self.axes.iter().zip(self.design_values(index)) {
            axis.apply(&mut params, value);
        }
        params
    }

    /// The CSV header: every design key (a tied pair gives a column each), the objectives'
    /// keys, `pareto`.
    pub fn csv_header(&self) -> String {
        let mut header: Vec<&str> = self
            .axes
            .iter()
            .flat_map(|axis| axis.keys.iter().map(|key| key.spec().key))
            .collect();
        header.extend(self.objectives.iter().map(|metric| metric.spec().key));
        header.push("pareto");
        header.join(",")
    }

    /// The CSV row of design `index`: its values, its objectives (empty without them) and 1
    /// if it is on the front, else 0.
    pub fn csv_row(&self, index: usize, objectives: Option<&[f64]>, on_front: bool) -> String {
        let mut cells: Vec<String> = Vec::new();
        for (axis, value) in self.axes.iter().zip(self.design_values(index)) {
            cells.extend(axis.keys.iter().map(|_| value.to_string()));
        }
        match objectives {
            Some(values) => cells.extend(values.iter().map(f64::to_string)),
            None => cells.extend(self.objectives.iter().map(|_| String::new())),
        }
        cells.push(u8::from(on_front).to_string());
        cells.join(",")
    }

    /// The objectives of design `index`.
    ///
    /// # Errors
    /// A value is not finite.
    pub fn evaluate(&self, index: usize) -> Result<Vec<f64>, PixelError> {
        evaluate_metrics(&self.design_params(index), &self.objectives)
    }
}

/// Which points are non-dominated when every coordinate is minimised: no other point is at
/// most as large in every coordinate and smaller in one. A missing point (`None`) is never on
/// the front and dominates nothing; equal points do not dominate each other.
///
/// Sorted lexicographically, a point can only be dominated by one before it, and if it is,
/// then by one already on the front (dominance is transitive): each point is compared with
/// the front so far, `O(n · front)` instead of `O(n²)`.
pub fn non_dominated(points: &[Option<Vec<f64>>]) -> Vec<bool> {
    let mut order: Vec<usize> = (0..points.len()).filter(|&i| points[i].is_some()).collect();
    let point = |i: usize| points[i].as_deref().expect("filtered above");
    order.sort_by(|&i, &j| {
        point(i)
            .iter()
            .zip(point(j))
            .map(|(a, b)| a.total_cmp(b))
            .find(|ordering| ordering.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    let mut on_front = vec![false; points.len()];
    let mut front: Vec<usize> = Vec::new();
    for i in order {
        let p = point(i);
        let dominated = front.iter().any(|&j| dominates(point(j), p));
        if !dominated {
            front.push(i);
            on_front[i] = true;
        }
    }
    on_front
}

/// Whether `a` dominates `b`: no larger in any coordinate, smaller in one.
pub(crate) fn dominates(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| x <= y) && a.iter().zip(b).any(|(x, y)| x < y)
}
