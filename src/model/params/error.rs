//! What is wrong with a parameter set: the parameter, its value and where it must lie.

use super::table::{ValidRange, MAX_SAMPLES, SAMPLES_PER_PERIOD_MIN};

/// A parameter outside its valid range, or a combination the solver cannot honour.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ParamError {
    /// One scalar parameter is outside its range (or NaN).
    #[error("{key} = {value} is outside its valid range {range}{}", unit_suffix(.unit))]
    OutOfRange {
        /// The parameter's key.
        key: &'static str,
        /// The offending value.
        value: f64,
        /// Where it must lie.
        range: ValidRange,
        /// Its unit.
        unit: &'static str,
    },
    /// The payload is placed outside the wheelbase, where it would lift an axle off.
    #[error(
        "payload-position = {position} m is outside the wheelbase; valid range \
         [{rear}, {front}] m (from −b behind the centre of mass to a ahead of it)"
    )]
    PayloadOutsideWheelbase {
        /// The requested position, m forward of the unloaded centre of mass.
        position: f64,
        /// The rear axle's position, `−b`, m.
        rear: f64,
        /// The front axle's position, `a`, m.
        front: f64,
    },
    /// The sampling interval is too coarse for the fastest frequency in the response.
    #[error(
        "dt = {dt} s is too coarse: the {what} at {freq_hz:.3} Hz needs dt ≤ {max_dt:.3e} s \
         (at least {SAMPLES_PER_PERIOD_MIN} samples per period); valid range (0, {max_dt:.3e}] s"
    )]
    SamplingTooCoarse {
        /// The requested interval, s.
        dt: f64,
        /// The largest acceptable interval, s.
        max_dt: f64,
        /// The frequency that limits it, Hz.
        freq_hz: f64,
        /// Which frequency ("excitation", "front wheel-hop mode", …).
        what: &'static str,
    },
    /// The time window ends before something the run needs has happened.
    #[error("t-end = {t_end} s is too short: {what} needs t-end of at least {needed:.3} s")]
    WindowTooShort {
        /// The requested window, s.
        t_end: f64,
        /// The shortest acceptable window, s.
        needed: f64,
        /// What needs the time.
        what: &'static str,
    },
    /// The window holds more samples than the solver will compute in one run.
    #[error(
        "t-end / dt = {samples} samples is more than the {MAX_SAMPLES} one run computes; \
         shorten t-end or enlarge dt"
    )]
    TooManySamples {
        /// Requested number of samples.
        samples: f64,
    },
}

fn unit_suffix(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    }
}
