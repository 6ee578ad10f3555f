//! The paper's nine parameter studies (its Figures 9–35, `docs/model.md`), each four runs of the full
//! recompute with one parameter (or a front/rear pair) swept, and the figures of merit the
//! paper reads off them.

use crate::analysis::frequency::steady::steady_state_gains;
use crate::analysis::recompute::{Analysis, AnalysisError, Analyzer};
use crate::model::half_car::{Derivative, Dof, HalfCar};
use crate::model::params::{ParamId, Params, RearInput};
use num_complex::Complex64;

/// Which views the paper shows for a study (the app arranges these).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum StudyView {
    /// Bounce and pitch, transient and long-term windows.
    BodyResponse,
    /// Displacement against velocity.
    PhaseDiagrams,
    /// a_v over time and its maximum against the swept value.
    Comfort,
    /// Front and rear axle responses.
    AxleResponse,
    /// FFT amplitude spectra.
    Spectra,
    /// FRF with natural frequencies.
    Frf,
}

/// One of the paper's parameter studies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Study {
    /// Stable name for the CLI (`fracride-cli study NAME`) and the URL.
    pub key: &'static str,
    /// Human title.
    pub title: &'static str,
    /// The paper's figures.
    pub figures: &'static str,
    /// The swept parameter(s): a front/rear pair is swept together.
    pub swept: &'static [ParamId],
    /// The four values.
    pub values: [f64; 4],
    /// Parameters fixed for the study (the rest are Table 1).
    pub fixed: &'static [(ParamId, f64)],
    /// The views the paper uses.
    pub views: &'static [StudyView],
    /// What the paper concludes from it (§4, §5), in its words where short.
    pub paper_says: &'static str,
}

use ParamId as P;
use StudyView as V;

const BODY_VIEWS: &[StudyView] = &[
    V::BodyResponse,
    V::PhaseDiagrams,
    V::Comfort,
    V::AxleResponse,
];
const SPECTRAL_VIEWS: &[StudyView] = &[
    V::BodyResponse,
    V::Spectra,
    V::Frf,
    V::Comfort,
    V::AxleResponse,
];

/// The nine studies, in the paper's order.
pub const STUDIES: &[Study] = &[
    Study {
        key: "alpha",
        title: "Suspension order α",
        figures: "Figs. 9–11",
        swept: &[P::Alpha],
        values: [0.3, 0.5, 0.7, 1.0],
        fixed: &[(P::Beta, 0.5)],
        views: BODY_VIEWS,
        paper_says: "A higher α shortens the settling time and raises the stable amplitude and a_v \
                     (worse comfort); fractional damping has lower stable amplitude than integer order \
                     but settles more slowly; α barely affects the axles' stable vibration.",
    },
    Study {
        key: "suspension-stiffness",
        title: "Suspension stiffness k2 = k4",
        figures: "Figs. 12–15",
        swept: &[P::K2, P::K4],
        values: [10000.0, 15000.0, 20000.0, 25000.0],
        fixed: &[(P::Alpha, 0.5), (P::Beta, 0.3)],
        views: BODY_VIEWS,
        paper_says: "Higher suspension stiffness gives a larger stable amplitude and a nearly linear \
                     rise of a_v; its effect on the axles can be ignored.",
    },
    Study {
        key: "suspension-damping",
        title: "Suspension damping h2 = h4",
        figures: "Figs. 16–18",
        swept: &[P::H2, P::H4],
        values: [1000.0, 3000.0, 5000.0, 7000.0],
        fixed: &[(P::Alpha, 0.5), (P::Beta, 0.3)],
        views: BODY_VIEWS,
        paper_says: "Smaller damping gives a smaller stable amplitude but a longer settling time; a_v \
                     rises nearly linearly with damping; high damping slightly reduces the axles' \
                     stable amplitude.",
    },
    Study {
        key: "beta",
        title: "Tire order β",
        figures: "Figs. 19–20",
        swept: &[P::Beta],
        values: [0.3, 0.5, 0.7, 1.0],
        fixed: &[(P::Alpha, 0.5)],
        views: BODY_VIEWS,
        paper_says: "β has a minimal influence on the body's vibration (tire damping ≈ 400 is small \
                     beside the tire stiffness ≈ 220 000).",
    },
    Study {
        key: "tire-stiffness",
        title: "Tire stiffness k1 = k3",
        figures: "Figs. 21–24",
        swept: &[P::K1, P::K3],
        values: [100000.0, 150000.0, 200000.0, 250000.0],
        fixed: &[(P::Alpha, 0.5), (P::Beta, 0.3)],
        views: BODY_VIEWS,
        paper_says: "Higher tire stiffness slightly reduces the body's amplitude and reduces the axles' \
                     amplitude; a_v first decreases, then increases (an optimum exists).",
    },
    Study {
        key: "tire-damping",
        title: "Tire damping h1 = h3",
        figures: "Figs. 25–26",
        swept: &[P::H1, P::H3],
        values: [100.0, 300.0, 500.0, 700.0],
        fixed: &[(P::Alpha, 0.5), (P::Beta, 0.3)],
        views: BODY_VIEWS,
        paper_says: "Tire damping has a minimal influence on the vehicle's vibration.",
    },
    Study {
        key: "speed",
        title: "Speed v",
        figures: "Figs. 27–30",
        swept: &[P::SpeedKmh],
        values: [50.0, 70.0, 100.0, 120.0],
        fixed: &[(P::Alpha, 0.5), (P::Beta, 0.5), (P::Amplitude, 0.1), (P::Wavelength, 5.0)],
        views: SPECTRAL_VIEWS,
        paper_says: "The body's stable amplitude first decreases, then increases with speed; the \
                     excitation frequencies are 2.78, 3.89, 5.56 and 6.67 Hz; the natural frequencies \
                     are 0.93 and 7.5 Hz; a_v rises near-linearly with speed; the axles' amplitude \
                     grows with speed.",
    },
    Study {
        key: "amplitude",
        title: "Road amplitude A",
        figures: "Figs. 31–33",
        swept: &[P::Amplitude],
        values: [0.03, 0.05, 0.1, 0.2],
        fixed: &[(P::Alpha, 0.5), (P::Beta, 0.5), (P::SpeedKmh, 70.0), (P::Wavelength, 5.0)],
        views: BODY_VIEWS,
        paper_says: "Body and axle amplitudes grow with A, and a_v rises near-linearly with A.",
    },
    Study {
        key: "wavelength",
        title: "Road wavelength l",
        figures: "Figs. 34–35",
        swept: &[P::Wavelength],
        values: [1.0, 3.0, 5.0, 10.0],
        fixed: &[(P::Alpha, 0.5), (P::Beta, 0.5), (P::Amplitude, 0.1), (P::SpeedKmh, 70.0)],
        views: SPECTRAL_VIEWS,
        paper_says: "The stable amplitude is smallest at l = 1 m; l = 3 m and 10 m give large \
                     amplitudes (excitation near the natural frequencies); the excitation frequencies \
                     are 19.4, 6.5, 3.8 and 1.9 Hz; a_v generally rises with l, with a large value at \
                     l = 3 m.",
    },
];

/// Looks a study up by key.
pub fn study(key: &str) -> Option<&'static Study> {
    STUDIES.iter().find(|s| s.key == key)
}

impl Study {
    /// The parameters of run `index` (0–3) with the given rear-input model.
    pub fn params(&self, index: usize, rear_input: RearInput) -> Params {
        let mut params = Params {
            rear_input,
            ..Params::default()
        };
        for &(id, value) in self.fixed {
            params.set(id, value);
        }
        for &id in self.swept {
            params.set(id, self.values[index.min(3)]);
        }
        params
    }

    /// The swept parameter's key, label and unit (the first of a pair).
    pub fn swept_label(&self) -> String {
        let names: Vec<&str> = self.swept.iter().map(|id| id.spec().symbol).collect();
        let spec = self.swept[0].spec();
        let unit = if spec.unit.is_empty() {
            String::new()
        } else {
            format!(" ({})", spec.unit)
        };
        format!("{}{unit}", names.join(" = "))
    }
}

/// The figures of merit of one run.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct RunMetrics {
    /// The swept value.
    pub value: f64,
    /// Excitation frequency v/l, Hz.
    pub excitation_hz: f64,
    /// Steady-state amplitude of each DOF (m, rad), exact from the FRF.
    pub steady_amplitude: [f64; 4],
    /// Largest |x| over the first 3 s (the transient), m or rad.
    pub transient_peak: [f64; 4],
    /// Settling time: the last time at which the response differs from its steady state by
    /// more than 5 % of the steady amplitude, s (`t_end` if it never settles in the window).
    pub settling_s: [f64; 4],
    /// Maximum of the running a_v, m/s².
    pub max_av_mps2: f64,
    /// RMS of the combined acceleration over the second half of the record, m/s².
    pub steady_av_mps2: f64,
}

/// The exact steady-state response of each DOF at the times `t_s`, `Im[g e^{iωt}]` with the
/// `gains` of [`steady_state_gains`].
fn steady_state_series(gains: &[Complex64; 4], omega: f64, t_s: &[f64]) -> [Vec<f64>; 4] {
    gains.map(|gain| {
        t_s.iter()
            .map(|&t| (gain * Complex64::from_polar(1.0, omega * t)).im)
            .collect()
    })
}

/// The figures of merit of one analysis.
pub fn run_metrics(analysis: &Analysis, value: f64) -> RunMetrics {
    let params = &analysis.params;
    let response = &analysis.response;
    let gains = steady_state_gains(&HalfCar::new(params), params);
    let steady = steady_state_series(&gains, params.excitation_omega_rad_s(), &response.t_s);
    let transient_samples = ((3.0 / params.dt_s).round() as usize + 1).min(response.t_s.len());
    let mut steady_amplitude = [0.0; 4];
    let mut transient_peak = [0.0; 4];
    let mut settling_s = [0.0; 4];
    for dof in Dof::ALL {
        let i = dof as usize;
        let x = response.series(dof, Derivative::Displacement);
        // |g| itself: the largest sample of the steady series falls short of it by up to
        // 1 − cos(π f dt).
        let amplitude = gains[i].norm();
        steady_amplitude[i] = amplitude;
        transient_peak[i] = x[..transient_samples]
            .iter()
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        let last_outside = x
            .iter()
            .zip(&steady[i])
            .rposition(|(a, b)| (a - b).abs() > 0.05 * amplitude)
            .map_or(0.0, |k| response.t_s[k]);
        settling_s[i] = last_outside;
    }
    let squared = crate::analysis::comfort::combined_acceleration_squared(response, params);
    let half = squared.len() / 2;
    let steady_av =
        (squared[half..].iter().sum::<f64>() / (squared.len() - half).max(1) as f64).sqrt();
    RunMetrics {
        value,
        excitation_hz: params.excitation_hz(),
        steady_amplitude,
        transient_peak,
        settling_s,
        max_av_mps2: analysis.comfort.max_av_mps2,
        steady_av_mps2: steady_av,
    }
}

/// A study computed: four analyses and their figures of merit.
#[derive(Clone, Debug, PartialEq)]
pub struct StudyResult {
    /// Which study.
    pub study: &'static Study,
    /// The rear-input model used.
    pub rear_input: RearInput,
    /// The four runs.
    pub runs: Vec<Analysis>,
    /// Their figures of merit.
    pub metrics: Vec<RunMetrics>,
}

/// Runs all four cases of `study`.
pub fn run_study(
    study: &'static Study,
    rear_input: RearInput,
    analyzer: &mut Analyzer,
) -> Result<StudyResult, AnalysisError> {
    let mut runs = Vec::with_capacity(4);
    let mut metrics = Vec::with_capacity(4);
    for (index, &value) in study.values.iter().enumerate() {
        let analysis = analyzer.analyze(&study.params(index, rear_input))?;
        metrics.push(run_metrics(&analysis, value));
        runs.push(analysis);
    }
    Ok(StudyResult {
        study,
        rear_input,
        runs,
        metrics,
    })
}
