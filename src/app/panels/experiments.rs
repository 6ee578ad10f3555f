//! Guided experiments: each sets a state, asks a question, and reveals an answer worked out
//! from this model's numbers (steady-state amplitudes from the FRF at the excitation, FRF
//! peaks), computed once when the answer is revealed, not every frame.

use crate::analysis::comfort::random_road::random_statistics;
use crate::analysis::damping::equivalent::{viscous_equivalent, Matching, ViscousEquivalent};
use crate::analysis::damping::load::{load_sweep, verdict};
use crate::analysis::frequency::steady::steady_state_amplitudes;
use crate::analysis::paper::studies::run_metrics;
use crate::analysis::recompute::Analysis;
use crate::analysis::recompute::Analyzer;
use crate::app::plot::helpers::format_value;
use crate::app::View;
use crate::{ParamId, Params};

/// The state an experiment opens.
#[derive(Clone, Debug, PartialEq)]
pub struct ExperimentSetup {
    /// The parameters of the current run.
    pub params: Params,
    /// Parameters to compute and pin as the grey ghost for comparison, if any.
    pub ghost: Option<Params>,
    /// A sweep `(parameter, values)` to overlay (its partner is not linked), if any.
    pub sweep: Option<(ParamId, Vec<f64>)>,
    /// The view to open.
    pub view: View,
}

/// One experiment.
#[derive(Clone, Copy, Debug)]
pub struct Experiment {
    /// Stable name.
    pub key: &'static str,
    /// Title (the button text).
    pub title: &'static str,
    /// What the experiment sets and what to look at.
    pub setup_text: &'static str,
    /// The question.
    pub question: &'static str,
    setup: fn() -> ExperimentSetup,
    answer: fn(Option<&Analysis>) -> String,
}

impl Experiment {
    /// The state to open.
    pub fn setup(&self) -> ExperimentSetup {
        (self.setup)()
    }

    /// The answer, with this model's numbers (`current` is the current run's result, if any).
    pub fn answer(&self, current: Option<&Analysis>) -> String {
        (self.answer)(current)
    }

    /// Looks an experiment up by its key.
    pub fn from_key(key: &str) -> Option<&'static Self> {
        EXPERIMENTS.iter().find(|experiment| experiment.key == key)
    }
}

/// The distance between the axles of the paper's car, a + b, m.
fn wheelbase_m() -> f64 {
    let params = Params::default();
    params.a_m + params.b_m
}

/// The experiments, in panel order.
pub const EXPERIMENTS: &[Experiment] = &[
    Experiment {
        key: "integer-order",
        title: "Make the damping integer-order and compare",
        setup_text:
            "The paper's car with α = β = 0.5 is pinned as the grey ghost; the current run has \
                     α = β = 1 (viscous dashpots) with the same coefficients h. Time responses.",
        question: "Which of the two transmits more of the 3.9 Hz road to the body, and why does \
                   changing only the order change so much?",
        setup: || {
            let params = Params {
                alpha: 1.0,
                beta: 1.0,
                ..Params::default()
            };
            ExperimentSetup {
                params,
                ghost: Some(Params::default()),
                sweep: None,
                view: View::Time,
            }
        },
        answer: |_| {
            let fractional = Params::default();
            let mut integer = fractional;
            integer.alpha = 1.0;
            integer.beta = 1.0;
            let omega = fractional.excitation_omega_rad_s();
            let amplitude = |params: &Params| {
                steady_state_amplitudes(params)
                    .map(|found| format!("{} mm", format_value(found[0] * 1e3)))
                    .unwrap_or_else(|error| error.to_string())
            };
            format!(
                "Steady bounce amplitude: {} with α = β = 0.5, {} with α = β = 1. A fractional \
                 damper's force on y = Y sin ωt is h ω^α Y sin(ωt + απ/2): its size grows like ω^α \
                 and its phase lead is απ/2. At ω = {} rad/s the order-1 damper with the same h is \
                 ω^(1−α) = {} times stronger and fully out of phase with the displacement. Above \
                 the body resonance, stronger damping couples the body more firmly to the axles, \
                 so more road reaches it; the order is a second knob beside h.",
                amplitude(&fractional),
                amplitude(&integer),
                format_value(omega),
                format_value(omega.powf(1.0 - fractional.alpha)),
            )
        },
    },
    Experiment {
        key: "resonance-speed",
        title: "Find the speed where the body resonates",
        setup_text:
            "The paper's car at 40 km/h. Drag the speed slider (Road and speed) and watch the \
                     body's bounce in the car view and on the zc plot.",
        question: "At what speed is the body's steady bounce largest? Hint: the road excites at \
                   f = v/l.",
        setup: || {
            let params = Params {
                speed_kmh: 40.0,
                ..Params::default()
            };
            ExperimentSetup {
                params,
                ghost: None,
                sweep: None,
                view: View::Time,
            }
        },
        answer: |current| {
            let params = current.map_or_else(Params::default, |analysis| analysis.params);
            let peak = current
                .and_then(|analysis| analysis.frf_peaks.first())
                .and_then(|peaks| peaks.first())
                .map(|peak| peak.f_hz);
            let from_frf = peak.map_or_else(String::new, |f_hz| {
                let v_mps = f_hz * params.wavelength_m;
                format!(
                    "The FRF zc/z01 peaks at f = {} Hz (the body bounce mode), so v = f·l = {} Hz × \
                     {} m = {} m/s = {} km/h. ",
                    format_value(f_hz),
                    format_value(f_hz),
                    format_value(params.wavelength_m),
                    format_value(v_mps),
                    format_value(v_mps * 3.6)
                )
            });
            // The steady amplitude over the speed slider's range, from the FRF at each speed.
            let best = (0..=390)
                .filter_map(|step| {
                    let mut trial = params;
                    trial.speed_kmh = 5.0 + 0.5 * f64::from(step);
                    steady_state_amplitudes(&trial)
                        .ok()
                        .map(|found| (trial.speed_kmh, found[0]))
                })
                .max_by(|a, b| a.1.total_cmp(&b.1));
            let scan = best.map_or_else(String::new, |(speed, zc)| {
                format!(
                    "Scanning 5–200 km/h, the steady bounce amplitude is largest at {} km/h ({} mm, \
                     against A = {} mm of road).",
                    format_value(speed),
                    format_value(zc * 1e3),
                    format_value(params.amplitude_m * 1e3)
                )
            });
            format!(
                "{from_frf}{scan} Pitch and front and rear inputs interact, so the bounce maximum \
                 sits near, not exactly at, v = f·l."
            )
        },
    },
    Experiment {
        key: "pitch-wavelength",
        title: "Why does pitch (almost) vanish at l = 3 m?",
        setup_text:
            "Four road wavelengths overlaid: l = 2.9, 3.005, 3.3 and 6.01 m (the wheelbase a + b \
                     is 3.005 m). Look at the pitch θ plots, long-term window.",
        question:
            "At which wavelength is the steady pitch smallest, and which is the largest? What \
                   do the two wheels see there?",
        setup: || ExperimentSetup {
            params: Params::default(),
            ghost: None,
            sweep: Some((
                ParamId::Wavelength,
                vec![2.9, wheelbase_m(), 3.3, 2.0 * wheelbase_m()],
            )),
            view: View::Time,
        },
        answer: |_| {
            let wheelbase = wheelbase_m();
            let pitch: Vec<String> = [2.9, wheelbase, 3.3, 2.0 * wheelbase]
                .into_iter()
                .map(|wavelength| {
                    let params = Params {
                        wavelength_m: wavelength,
                        ..Params::default()
                    };
                    let amplitude = steady_state_amplitudes(&params)
                        .map(|found| format!("{} mrad", format_value(found[1] * 1e3)))
                        .unwrap_or_else(|error| error.to_string());
                    format!("l = {} m: {amplitude}", format_value(wavelength))
                })
                .collect();
            format!(
                "Steady pitch amplitude: {}. When a + b = {} m is a whole number of wavelengths, both \
                 wheels are on the same height at every instant (the rear input leads by \
                 B(a+b) = 2π): the car is lifted evenly, and only the front/rear asymmetry (a and \
                 b differ, and so do h2 and h4) still pitches it a little: a minimum, not an exact \
                 zero. At l = 2(a+b) the wheels are in antiphase: the road \
                 rocks the car, and pitch is largest.",
                pitch.join(", "),
                format_value(wheelbase)
            )
        },
    },
    Experiment {
        key: "viscous-disguise",
        title: "Is fractional damping a viscous damper in disguise?",
        setup_text:
            "The paper's car, and as the grey ghost its viscous equivalent matched at the road's \
                     3.89 Hz: springs k_eq and dashpots c_eq with the same complex stiffness there \
                     (the Viscous equivalent switch under Compare keeps it in step with the sliders). FRF view.",
        question: "Where do the two cars differ: in the steady state at v/l, at the bounce \
                   resonance, in the transient, in comfort on a random road?",
        setup: || ExperimentSetup {
            params: Params::default(),
            ghost: disguise_equivalent().map(|equivalent| equivalent.params),
            sweep: None,
            view: View::Frf,
        },
        answer: |_| disguise_answer(),
    },
    Experiment {
        key: "payload",
        title: "Does fractional damping keep the ride when the car is loaded?",
        setup_text:
            "The paper's car in the Payload view: 0 to 400 kg of payload at the centre of mass,                      for the car, its viscous equivalent (matched unloaded at the bounce                      frequency) and the same car with α = 1. Watch the bounce ζ.",
        question: "By how much does the bounce damping ratio change from empty to 400 kg with                    each suspension? And for a car with soft springs and strong dampers                    (k2 = k4 = 10 000 N/m, h2 = h4 = 8000 N·s^α/m)?",
        setup: || ExperimentSetup {
            params: Params::default(),
            ghost: None,
            sweep: None,
            view: View::Payload,
        },
        answer: |_| payload_answer(),
    },
];

/// The soft-spring, strong-damper car of the payload experiment: the springpots dominate
/// the springs at the bounce frequency.
fn springpot_dominated_car() -> Params {
    Params {
        k2_n_per_m: 10_000.0,
        k4_n_per_m: 10_000.0,
        h2: 8000.0,
        h4: 8000.0,
        ..Params::default()
    }
}

/// The answer of the payload experiment: both cars' load sweeps over 0–400 kg.
fn payload_answer() -> String {
    let payloads: Vec<f64> = (0..17).map(|k| 25.0 * k as f64).collect();
    let sweep = |params: Params| {
        params
            .check_ranges()
            .map_err(|error| error.to_string())
            .and_then(|checked| load_sweep(&checked, &payloads).map_err(|e| e.to_string()))
            .map_or_else(
                |error| format!("no sweep ({error})"),
                |curves| verdict(&curves),
            )
    };
    let paper = Params::default();
    let corner = |params: &Params| {
        (params.k2_n_per_m / params.h2).powf(1.0 / params.alpha) / std::f64::consts::TAU
    };
    format!(
        "The paper's car: {}. Its springs dominate at the bounce frequency (the front          suspension acts as a springpot only above (k2/h2)^(1/α) = {} Hz), so most of the          springpot's invariance is lost, yet not all of it. With k2 = k4 = 10 000 N/m and          h2 = h4 = 8000 N·s^α/m (corner {} Hz): {}. The viscous car's ζ = c/(2√(km)) falls as          1/√m whatever its tuning; the fractional one keeps more of its damping the more the          springpot, not the spring, carries the motion.",
        sweep(paper),
        format_value(corner(&paper)),
        format_value(corner(&springpot_dominated_car())),
        sweep(springpot_dominated_car()),
    )
}

/// The viscous equivalent of the paper's car, matched at its excitation frequency.
fn disguise_equivalent() -> Option<ViscousEquivalent> {
    let params = Params::default().validate().ok()?;
    viscous_equivalent(&params, Matching::Excitation).ok()
}

/// The answer of "a viscous damper in disguise?", from both cars' full analyses and their
/// random-road statistics.
fn disguise_answer() -> String {
    let Some(equivalent) = disguise_equivalent() else {
        return "The equivalent car could not be formed.".to_owned();
    };
    let mut analyzer = Analyzer::new();
    let (Ok(fractional), Ok(viscous)) = (
        analyzer.analyze(&Params::default()),
        analyzer.analyze(&equivalent.params),
    ) else {
        return "The two cars could not be computed.".to_owned();
    };
    let steady = |analysis: &Analysis| run_metrics(analysis, 0.0).steady_amplitude[0] * 1e3;
    // The last time the bounce is more than 5 % off its steady state, within the window.
    let settling = |analysis: &Analysis| {
        let last_off = run_metrics(analysis, 0.0).settling_s[0];
        let t_end = analysis.params.t_end_s;
        if last_off > t_end - 1.0 {
            format!("not even by the window's end ({} s)", format_value(t_end))
        } else {
            format!("from {} s on", format_value(last_off))
        }
    };
    let peak = |analysis: &Analysis| {
        analysis.frf_peaks[0]
            .first()
            .map_or((f64::NAN, f64::NAN), |peak| (peak.f_hz, peak.amplitude))
    };
    let road = |params: &Params| match params.validate().map(|valid| random_statistics(&valid)) {
        Ok(Ok(statistics)) => format_value(statistics.weighted[0]),
        Ok(Err(_)) => "∞ (unbounded)".to_owned(),
        Err(_) => "–".to_owned(),
    };
    let (f_frac, h_frac) = peak(&fractional);
    let (f_visc, h_visc) = peak(&viscous);
    let suspension = equivalent.elements[0];
    let match_hz = equivalent.match_hz.unwrap_or(f64::NAN);
    // c(ω) = h ω^(α−1) sin(απ/2): at the bounce peak against at the match.
    let stiffer = (match_hz / f_frac).powf(1.0 - Params::default().alpha);
    format!(
        "Matched at {} Hz the front suspension becomes k_eq = {} N/m and c_eq = {} N·s/m. \
         Steady state at v/l: zc = {} mm in both, identical by construction. Bounce resonance: \
         |zc/z01| peaks at {} ({} Hz) with the fractional dampers and {} ({} Hz) with the \
         dashpots: a springpot's damping coefficient h ω^(α−1) sin(απ/2) grows as the \
         frequency falls, so at the bounce resonance it damps {} times as hard as the dashpot \
         tuned at {} Hz. Transient: the bounce stays within 5 % of its steady state {} with the \
         fractional dampers, {} with the dashpots. Comfort on \
         the class C random road: a_wz RMS {} m/s² against {} m/s². The loss angle tells the \
         rest: 90° for a dashpot at every frequency, απ/2 = {}° for the springpot, whose \
         stiffness and damping both change with frequency; its memory (a relaxation like \
         t^(−1−α)) is why it is no dashpot in disguise.",
        format_value(match_hz),
        format_value(suspension.k_eq_n_per_m),
        format_value(suspension.c_eq_ns_per_m),
        format_value(steady(&fractional)),
        format_value(h_frac),
        format_value(f_frac),
        format_value(h_visc),
        format_value(f_visc),
        format_value(stiffer),
        format_value(match_hz),
        settling(&fractional),
        settling(&viscous),
        road(&Params::default()),
        road(&equivalent.params),
        format_value(Params::default().alpha * 90.0),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_experiment_has_a_key_of_its_own() {
        for (i, experiment) in EXPERIMENTS.iter().enumerate() {
            assert!(
                EXPERIMENTS[..i]
                    .iter()
                    .all(|other| other.key != experiment.key),
                "{} twice",
                experiment.key
            );
        }
    }
}
