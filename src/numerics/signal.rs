//! Pure functions on uniformly sampled signals: the largest magnitude, the cumulative
//! trapezoidal integral and the running RMS of ISO 2631-1 (eq. 2), which both comfort measures
//! use.

/// `max |v|` over `values` (0 for none; NaN values are passed over).
///
/// By comparisons rather than `f64::max`: wasm's own `f64.max` propagates NaN, so there
/// `f64::max` is a call to a library function, which had been 2.6 % of the compute worker's
/// recompute (node `--cpu-prof`), most of it in these maxima.
pub fn abs_max(values: &[f64]) -> f64 {
    values.iter().fold(0.0, |largest, value| {
        let magnitude = value.abs();
        if magnitude > largest {
            magnitude
        } else {
            largest
        }
    })
}

/// The cumulative trapezoidal integral of `values` sampled every `dt`, starting at 0.
pub fn cumulative_integral(values: &[f64], dt: f64) -> Vec<f64> {
    let mut cumulative = Vec::with_capacity(values.len());
    let mut total = 0.0;
    for (k, value) in values.iter().enumerate() {
        if k > 0 {
            total += 0.5 * (values[k - 1] + value) * dt;
        }
        cumulative.push(total);
    }
    cumulative
}

/// How a running RMS treats its first `window` seconds, where the window reaches back before
/// the record.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RecordStart {
    /// The mean over `[0, t]` (how the paper's time-dependent a_v is read here).
    AverageSoFar,
    /// The signal is zero before `t = 0` and the mean is over the whole window (ISO 2631-1
    /// eq. 2 taken literally: a running RMS never exceeds the largest one of a stationary
    /// signal).
    ZeroBefore,
}

/// The running RMS of a signal given by its squares, sampled every `dt`: at each sample, the
/// root of the mean square over the preceding `window_s` (ISO 2631-1's running RMS with
/// linear integration, eq. 2); `start` says what it is while `t` is shorter than the window.
pub fn running_rms(squared: &[f64], dt: f64, window_s: f64, start: RecordStart) -> Vec<f64> {
    let cumulative = cumulative_integral(squared, dt);
    running_rms_of(&cumulative, squared, dt, window_s, start).collect()
}

/// [`running_rms`] from the squares' [`cumulative_integral`], sample by sample, for callers
/// that need the integral too or only the largest value.
pub fn running_rms_of<'a>(
    cumulative: &'a [f64],
    squared: &'a [f64],
    dt: f64,
    window_s: f64,
    start: RecordStart,
) -> impl Iterator<Item = f64> + 'a {
    let window_steps = ((window_s / dt).round() as usize).max(1);
    (0..squared.len()).map(move |k| {
        let first = k.saturating_sub(window_steps);
        let span = match start {
            RecordStart::AverageSoFar => (k - first) as f64 * dt,
            RecordStart::ZeroBefore => window_steps as f64 * dt,
        };
        match (k > first, start) {
            (true, _) => ((cumulative[k] - cumulative[first]) / span).max(0.0).sqrt(),
            // At t = 0 the mean so far is the value itself; over a whole window, nothing.
            (false, RecordStart::AverageSoFar) => squared[k].sqrt(),
            (false, RecordStart::ZeroBefore) => 0.0,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn abs_max_is_the_largest_magnitude_and_passes_over_nan() {
        assert_eq!(abs_max(&[]), 0.0);
        assert_eq!(abs_max(&[1.0, -3.5, f64::NAN, 2.0]), 3.5);
        assert_eq!(abs_max(&[f64::NAN]), 0.0);
    }
}
