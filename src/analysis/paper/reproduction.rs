//! The paper's conclusions (its §4 and §5) as checks of this model: each claim is computed from
//! the studies, with the figures, whether the model reproduces it, and why.
//! `fracride-cli reproduce` prints the table that `REPRODUCTION.md` holds.

use crate::analysis::paper::studies::{run_study, RunMetrics, StudyResult, STUDIES};
use crate::analysis::recompute::{AnalysisError, Analyzer};
use crate::model::half_car::Dof;
use crate::model::params::{Params, RearInput};
use std::collections::BTreeMap;
use std::fmt::Write;

/// All nine studies computed for one rear-input model, by key.
#[derive(Clone, Debug)]
pub struct StudySet {
    /// The rear-input model.
    pub rear_input: RearInput,
    /// Results by study key.
    pub results: BTreeMap<&'static str, StudyResult>,
    /// The natural frequencies of the default case (α = β = 0.5), damped, Hz, ascending.
    pub natural_frequencies_hz: Vec<f64>,
    /// The FRF peak of |zc/z01| and of |z1/z01| for the default case, Hz.
    pub frf_peaks_hz: (f64, f64),
}

impl StudySet {
    /// A set holding the given studies only, with the default case's natural frequencies and
    /// FRF peaks taken from `default` (an analysis of the paper's default parameters).
    pub fn from_results(
        rear_input: RearInput,
        results: impl IntoIterator<Item = StudyResult>,
        default: &crate::analysis::recompute::Analysis,
    ) -> Self {
        let peak = |entry: usize| {
            default.frf_peaks[entry]
                .first()
                .map_or(f64::NAN, |p| p.f_hz)
        };
        Self {
            rear_input,
            results: results.into_iter().map(|r| (r.study.key, r)).collect(),
            natural_frequencies_hz: default.modes.iter().map(|m| m.f_d_hz).collect(),
            frf_peaks_hz: (peak(0), peak(4)),
        }
    }

    /// Runs every study.
    pub fn compute(rear_input: RearInput) -> Result<Self, AnalysisError> {
        let mut analyzer = Analyzer::new();
        let mut results = BTreeMap::new();
        for s in STUDIES {
            results.insert(s.key, run_study(s, rear_input, &mut analyzer)?);
        }
        let default = analyzer.analyze(&Params {
            rear_input,
            ..Params::default()
        })?;
        let peak = |entry: usize| {
            default.frf_peaks[entry]
                .first()
                .map_or(f64::NAN, |p| p.f_hz)
        };
        Ok(Self {
            rear_input,
            results,
            natural_frequencies_hz: default.modes.iter().map(|m| m.f_d_hz).collect(),
            frf_peaks_hz: (peak(0), peak(4)),
        })
    }

    /// The metrics of one study (keys as in [`STUDIES`]).
    pub fn metrics(&self, key: &str) -> &[RunMetrics] {
        self.results.get(key).map_or(&[], |r| &r.metrics)
    }
}

/// One of the paper's claims, checked.
#[derive(Clone, Debug, PartialEq)]
pub struct ClaimCheck {
    /// Short id, e.g. `alpha-amplitude`.
    pub id: &'static str,
    /// Which study (or `frf`).
    pub study: &'static str,
    /// The paper's statement.
    pub paper: &'static str,
    /// This model's figures.
    pub model: String,
    /// Whether the model reproduces the statement.
    pub holds: bool,
    /// Why it holds or not.
    pub why: &'static str,
}

fn list(values: impl IntoIterator<Item = f64>, digits: usize) -> String {
    values
        .into_iter()
        .map(|v| format!("{v:.digits$}"))
        .collect::<Vec<_>>()
        .join(", ")
}

fn increasing(values: &[f64]) -> bool {
    values.windows(2).all(|w| w[1] > w[0])
}

fn decreasing(values: &[f64]) -> bool {
    values.windows(2).all(|w| w[1] < w[0])
}

/// Largest relative deviation of the increments from their mean (0 = exactly linear).
fn nonlinearity(x: &[f64], y: &[f64]) -> f64 {
    let slopes: Vec<f64> = x
        .windows(2)
        .zip(y.windows(2))
        .map(|(xs, ys)| (ys[1] - ys[0]) / (xs[1] - xs[0]))
        .collect();
    let mean = slopes.iter().sum::<f64>() / slopes.len() as f64;
    slopes
        .iter()
        .fold(0.0_f64, |m, s| m.max((s - mean).abs() / mean.abs()))
}

/// Relative spread `(max − min)/mean`.
fn spread(values: &[f64]) -> f64 {
    let max = values.iter().cloned().fold(f64::MIN, f64::max);
    let min = values.iter().cloned().fold(f64::MAX, f64::min);
    (max - min) / (values.iter().sum::<f64>() / values.len() as f64)
}

/// The metrics of one study's runs, read as the series its claims compare.
struct Sweep<'a> {
    /// The whole set, for the default case's frequencies.
    set: &'a StudySet,
    runs: &'a [RunMetrics],
}

impl Sweep<'_> {
    /// The swept values.
    fn values(&self) -> Vec<f64> {
        self.runs.iter().map(|r| r.value).collect()
    }

    /// The steady-state amplitude of `dof` in each run (m, rad).
    fn steady(&self, dof: Dof) -> Vec<f64> {
        self.runs
            .iter()
            .map(|r| r.steady_amplitude[dof as usize])
            .collect()
    }

    /// The settling time of the bounce in each run, s.
    fn settling(&self) -> Vec<f64> {
        self.runs
            .iter()
            .map(|r| r.settling_s[Dof::Bounce as usize])
            .collect()
    }

    /// The maximum of the running a_v in each run, m/s².
    fn max_av(&self) -> Vec<f64> {
        self.runs.iter().map(|r| r.max_av_mps2).collect()
    }

    /// The excitation frequency v/l of each run, Hz.
    fn excitation_hz(&self) -> Vec<f64> {
        self.runs.iter().map(|r| r.excitation_hz).collect()
    }
}

/// The claims of one study, from its runs.
type StudyClaims = fn(&Sweep) -> Vec<ClaimCheck>;

/// Each study's claims, in the order of the report.
const CLAIMS: [(&str, StudyClaims); 9] = [
    ("alpha", alpha_claims),
    ("suspension-stiffness", suspension_stiffness_claims),
    ("suspension-damping", suspension_damping_claims),
    ("beta", beta_claims),
    ("tire-stiffness", tire_stiffness_claims),
    ("tire-damping", tire_damping_claims),
    ("speed", speed_claims),
    ("amplitude", amplitude_claims),
    ("wavelength", wavelength_claims),
];

/// Every claim whose study is in `set`, checked (the app computes one study at a time).
pub fn check_claims(set: &StudySet) -> Vec<ClaimCheck> {
    CLAIMS
        .iter()
        .filter(|(key, _)| set.results.contains_key(key))
        .flat_map(|(key, claims)| {
            claims(&Sweep {
                set,
                runs: set.metrics(key),
            })
        })
        .collect()
}

/// The claims of the `alpha` study.
fn alpha_claims(sweep: &Sweep) -> Vec<ClaimCheck> {
    let mut checks = Vec::new();
    let zc = sweep.steady(Dof::Bounce);
    checks.push(ClaimCheck {
        id: "alpha-amplitude",
        study: "alpha",
        paper: "A larger α gives a larger stable amplitude (Fig. 9).",
        model: format!(
            "steady zc amplitude {} mm at α = {}",
            list(zc.iter().map(|v| v * 1e3), 2),
            list(sweep.values(), 1)
        ),
        holds: increasing(&zc),
        why:
            "More of the damper's force is in phase with velocity as α → 1; at 3.89 Hz, above the \
              body resonance, damping force passes road motion to the body (transmissibility above \
              √2·f_n grows with damping).",
    });
    let s = sweep.settling();
    checks.push(ClaimCheck {
        id: "alpha-settling",
        study: "alpha",
        paper: "A larger α shortens the settling time; fractional damping settles more slowly than integer order (Fig. 9).",
        model: format!("zc within 5 % of steady state after {} s", list(s.iter().copied(), 1)),
        holds: decreasing(&s),
        why: "The fractional damper's memory leaves a slowly decaying t^(−1−α) tail, longest for small α.",
    });
    let a = sweep.max_av();
    checks.push(ClaimCheck {
        id: "alpha-comfort",
        study: "alpha",
        paper: "A larger α gives a larger a_v: worse comfort; fractional damping is more comfortable than integer order (Fig. 10).",
        model: format!("max running a_v {} m/s²", list(a.iter().copied(), 2)),
        holds: increasing(&a),
        why: "Follows from the larger body amplitude at the excitation frequency.",
    });
    let z1 = sweep.steady(Dof::FrontAxle);
    checks.push(ClaimCheck {
        id: "alpha-axles",
        study: "alpha",
        paper: "α has little effect on the axles' stable vibration (Fig. 11).",
        model: format!("steady z1 amplitude {} mm (spread {:.0} %)", list(z1.iter().map(|v| v * 1e3), 1), 100.0 * spread(&z1)),
        holds: spread(&z1) < 0.15,
        why: "The axles follow the road through the stiff tire (k1 ≈ 10 k2); the suspension is a small load on them.",
    });
    checks
}

/// The claims of the `suspension-stiffness` study.
fn suspension_stiffness_claims(sweep: &Sweep) -> Vec<ClaimCheck> {
    let mut checks = Vec::new();
    let zc = sweep.steady(Dof::Bounce);
    let a = sweep.max_av();
    let x = sweep.values();
    checks.push(ClaimCheck {
        id: "suspension-stiffness-amplitude",
        study: "suspension-stiffness",
        paper: "Higher suspension stiffness gives a larger stable amplitude (Figs. 12–13).",
        model: format!(
            "steady zc {} mm at k2 = k4 = {} N/m",
            list(zc.iter().map(|v| v * 1e3), 2),
            list(x.clone(), 0)
        ),
        holds: increasing(&zc),
        why: "Above the body resonance the stiffer spring transmits more road motion.",
    });
    checks.push(ClaimCheck {
        id: "suspension-stiffness-comfort",
        study: "suspension-stiffness",
        paper: "a_v rises nearly linearly with suspension stiffness (Fig. 14).",
        model: format!(
            "max a_v {} m/s², increments deviate ≤ {:.0} % from linear",
            list(a.iter().copied(), 3),
            100.0 * nonlinearity(&x, &a)
        ),
        holds: increasing(&a) && nonlinearity(&x, &a) < 0.1,
        why: "Over this range the transmitted force grows about in proportion to k.",
    });
    let z1 = sweep.steady(Dof::FrontAxle);
    checks.push(ClaimCheck {
        id: "suspension-stiffness-axles",
        study: "suspension-stiffness",
        paper: "The effect of suspension stiffness on the axles can be ignored (Fig. 15).",
        model: format!(
            "steady z1 {} mm (spread {:.0} %)",
            list(z1.iter().map(|v| v * 1e3), 1),
            100.0 * spread(&z1)
        ),
        holds: spread(&z1) < 0.15,
        why: "The tire stiffness dominates the axle's support.",
    });
    checks
}

/// The claims of the `suspension-damping` study.
fn suspension_damping_claims(sweep: &Sweep) -> Vec<ClaimCheck> {
    let mut checks = Vec::new();
    let zc = sweep.steady(Dof::Bounce);
    let s = sweep.settling();
    let a = sweep.max_av();
    let x = sweep.values();
    checks.push(ClaimCheck {
        id: "suspension-damping-amplitude",
        study: "suspension-damping",
        paper: "Smaller suspension damping gives a smaller stable amplitude but a longer settling time (Fig. 16).",
        model: format!("steady zc {} mm; settling {} s", list(zc.iter().map(|v| v * 1e3), 2), list(s.iter().copied(), 1)),
        holds: increasing(&zc) && decreasing(&s),
        why: "Above resonance, damping transmits road motion; below it, damping removes the free vibration.",
    });
    checks.push(ClaimCheck {
        id: "suspension-damping-comfort",
        study: "suspension-damping",
        paper: "a_v rises nearly linearly with suspension damping (Fig. 17).",
        model: format!("max a_v {} m/s², increments deviate ≤ {:.0} % from linear", list(a.iter().copied(), 3), 100.0 * nonlinearity(&x, &a)),
        holds: increasing(&a) && nonlinearity(&x, &a) < 0.25,
        why: "It rises; the increments shrink somewhat with damping (sub-linear), as the transmissibility saturates.",
    });
    let z1 = sweep.steady(Dof::FrontAxle);
    checks.push(ClaimCheck {
        id: "suspension-damping-axles",
        study: "suspension-damping",
        paper: "High suspension damping slightly reduces the axles' stable amplitude (Fig. 18).",
        model: format!("steady z1 {} mm", list(z1.iter().map(|v| v * 1e3), 1)),
        holds: decreasing(&z1),
        why: "The damper ties the axle to the much heavier, nearly still body.",
    });
    checks
}

/// The claims of the `beta` study.
fn beta_claims(sweep: &Sweep) -> Vec<ClaimCheck> {
    let mut checks = Vec::new();
    let zc = sweep.steady(Dof::Bounce);
    checks.push(ClaimCheck {
        id: "beta-negligible",
        study: "beta",
        paper: "β has a minimal influence on the body (Figs. 19–20).",
        model: format!(
            "steady zc {} mm (spread {:.2} %)",
            list(zc.iter().map(|v| v * 1e3), 3),
            100.0 * spread(&zc)
        ),
        holds: spread(&zc) < 0.02,
        why: "|h1 (iω)^β| ≈ 400·24^β N/m is tiny beside k1 = 220 000 N/m for every β.",
    });
    checks
}

/// The claims of the `tire-stiffness` study.
fn tire_stiffness_claims(sweep: &Sweep) -> Vec<ClaimCheck> {
    let mut checks = Vec::new();
    let zc = sweep.steady(Dof::Bounce);
    let z1 = sweep.steady(Dof::FrontAxle);
    let a = sweep.max_av();
    checks.push(ClaimCheck {
        id: "tire-stiffness-amplitude",
        study: "tire-stiffness",
        paper: "Higher tire stiffness slightly reduces the body's amplitude and reduces the axles' (Figs. 21–22, 24).",
        model: format!("steady zc {} mm; z1 {} mm", list(zc.iter().map(|v| v * 1e3), 2), list(z1.iter().map(|v| v * 1e3), 1)),
        holds: decreasing(&zc) && decreasing(&z1),
        why: "A stiffer tire moves the wheel-hop mode (≈ 7 Hz) away from the 3.89 Hz excitation, which \
              amplifies the axle less.",
    });
    let minimum_inside = a.iter().cloned().fold(f64::MAX, f64::min) < a[0].min(a[3]);
    checks.push(ClaimCheck {
        id: "tire-stiffness-comfort",
        study: "tire-stiffness",
        paper: "a_v first decreases, then increases with tire stiffness: an optimum exists (Fig. 23).",
        model: format!("max a_v {} m/s²", list(a.iter().copied(), 3)),
        holds: minimum_inside,
        why: "Here a_v falls monotonically over 100 000–250 000 N/m: the body's acceleration follows \
              its amplitude, which falls as the wheel-hop mode moves away from the excitation. The \
              paper's minimum is not reproduced; its a_v window and its start-up treatment may differ.",
    });
    checks
}

/// The claims of the `tire-damping` study.
fn tire_damping_claims(sweep: &Sweep) -> Vec<ClaimCheck> {
    let mut checks = Vec::new();
    let zc = sweep.steady(Dof::Bounce);
    checks.push(ClaimCheck {
        id: "tire-damping-negligible",
        study: "tire-damping",
        paper: "Tire damping has a minimal influence (Figs. 25–26).",
        model: format!(
            "steady zc {} mm (spread {:.2} %)",
            list(zc.iter().map(|v| v * 1e3), 3),
            100.0 * spread(&zc)
        ),
        holds: spread(&zc) < 0.02,
        why: "h1 ≤ 700 N·s^β/m is three orders below k1.",
    });
    checks
}

/// The claims of the `speed` study.
fn speed_claims(sweep: &Sweep) -> Vec<ClaimCheck> {
    let mut checks = Vec::new();
    let zc = sweep.steady(Dof::Bounce);
    let f = sweep.excitation_hz();
    let a = sweep.max_av();
    let x = sweep.values();
    let z1 = sweep.steady(Dof::FrontAxle);
    checks.push(ClaimCheck {
        id: "speed-amplitude",
        study: "speed",
        paper: "The body's stable amplitude first decreases, then increases with speed (Fig. 27).",
        model: format!("steady zc {} mm at {} km/h", list(zc.iter().map(|v| v * 1e3), 2), list(x.clone(), 0)),
        holds: zc[1] < zc[0] && zc[2] < zc[0] && zc[3] > zc[2],
        why: "Between the bounce mode (0.93 Hz) and wheel hop (7.2 Hz) the body is isolated best; 120 km/h \
              (6.67 Hz) approaches wheel hop.",
    });
    checks.push(ClaimCheck {
        id: "speed-excitation",
        study: "speed",
        paper: "The excitation frequencies at 50, 70, 100, 120 km/h are 2.78, 3.89, 5.56, 6.67 Hz.",
        model: format!("v/l = {} Hz", list(f.iter().copied(), 2)),
        holds: f
            .iter()
            .zip([2.78, 3.89, 5.56, 6.67])
            .all(|(a, b)| (a - b).abs() < 0.006),
        why: "f = v/l exactly.",
    });
    let (bounce, hop) = sweep.set.frf_peaks_hz;
    checks.push(ClaimCheck {
        id: "frf-natural-frequencies",
        study: "frf",
        paper: "The natural frequencies are 0.93 Hz and 7.5 Hz (Fig. 28).",
        model: format!(
            "|zc/z01| peak {bounce:.3} Hz, |z1/z01| peak {hop:.2} Hz; roots (damped) {} Hz",
            list(sweep.set.natural_frequencies_hz.iter().copied(), 3)
        ),
        holds: (bounce - 0.93).abs() < 0.01 && (hop - 7.5).abs() < 0.1,
        why: "0.93 Hz is reproduced. Wheel hop comes out at 7.2 Hz: √((k1+k2)/m1)/2π = 6.93 Hz plus the \
              dynamic stiffness of the fractional dampers, h ω^α cos(απ/2); 7.5 Hz would need ≈ 8 % \
              more stiffness than Table 1 has.",
    });
    checks.push(ClaimCheck {
        id: "speed-comfort",
        study: "speed",
        paper: "a_v rises near-linearly with speed (Fig. 29).",
        model: format!("max a_v {} m/s², increments deviate ≤ {:.0} % from linear", list(a.iter().copied(), 2), 100.0 * nonlinearity(&x, &a)),
        holds: increasing(&a) && nonlinearity(&x, &a) < 0.25,
        why: "It rises, but strongly super-linearly: at 120 km/h the excitation (6.67 Hz) is near wheel \
              hop, and the body's acceleration grows with ω² times its amplitude.",
    });
    checks.push(ClaimCheck {
        id: "speed-axles",
        study: "speed",
        paper: "A larger speed gives a larger axle amplitude (Fig. 30).",
        model: format!("steady z1 {} mm", list(z1.iter().map(|v| v * 1e3), 0)),
        holds: increasing(&z1),
        why: "The excitation approaches wheel hop from below.",
    });
    checks
}

/// The claims of the `amplitude` study.
fn amplitude_claims(sweep: &Sweep) -> Vec<ClaimCheck> {
    let mut checks = Vec::new();
    let zc = sweep.steady(Dof::Bounce);
    let a = sweep.max_av();
    let x = sweep.values();
    checks.push(ClaimCheck {
        id: "amplitude-linear",
        study: "amplitude",
        paper:
            "Body and axle amplitudes grow with A; a_v rises near-linearly with A (Figs. 31–33).",
        model: format!(
            "steady zc {} mm; max a_v {} m/s² (deviation from linear {:.1e})",
            list(zc.iter().map(|v| v * 1e3), 2),
            list(a.iter().copied(), 3),
            nonlinearity(&x, &a)
        ),
        holds: increasing(&zc) && nonlinearity(&x, &a) < 1e-6,
        why: "The model is linear: every response is proportional to A, exactly.",
    });
    checks
}

/// The claims of the `wavelength` study.
fn wavelength_claims(sweep: &Sweep) -> Vec<ClaimCheck> {
    let mut checks = Vec::new();
    let zc = sweep.steady(Dof::Bounce);
    let f = sweep.excitation_hz();
    let a = sweep.max_av();
    checks.push(ClaimCheck {
        id: "wavelength-amplitude",
        study: "wavelength",
        paper: "The stable amplitude is smallest at l = 1 m; l = 3 m and 10 m give large amplitudes (Fig. 34).",
        model: format!("steady zc {} mm at l = 1, 3, 5, 10 m", list(zc.iter().map(|v| v * 1e3), 3)),
        holds: zc[0] < zc[1].min(zc[2]).min(zc[3]) && zc[1] > zc[2] && zc[3] > zc[2],
        why: "3 m puts the excitation (6.48 Hz) near wheel hop, 10 m (1.94 Hz) nearer the body modes.",
    });
    checks.push(ClaimCheck {
        id: "wavelength-excitation",
        study: "wavelength",
        paper: "The excitation frequencies at l = 1, 3, 5, 10 m are 19.4, 6.5, 3.8 (sic), 1.9 Hz.",
        model: format!("v/l = {} Hz", list(f.iter().copied(), 2)),
        // Compared with 3.89 Hz for 5 m: the paper's own value for this case in §4.3.1.
        holds: f
            .iter()
            .zip([19.4, 6.5, 3.89, 1.9])
            .all(|(a, b)| (a - b).abs() < 0.05),
        why:
            "f = v/l: 19.44, 6.48, 3.89, 1.94 Hz; the paper's 3.8 Hz for 5 m is a misprint of 3.89 \
              (it prints 3.89 for the same case in §4.3.1).",
    });
    checks.push(ClaimCheck {
        id: "wavelength-comfort",
        study: "wavelength",
        paper: "a_v generally rises with l, with an especially large value at l = 3 m (Fig. 35).",
        model: format!("max a_v {} m/s²", list(a.iter().copied(), 2)),
        holds: a[1] > a[0].max(a[2]).max(a[3]) && a[0] < a[2] && a[2] < a[3],
        why: "Resonance near wheel hop at 3 m; otherwise the larger body amplitude at long wavelengths.",
    });
    checks
}

/// The markdown table of all checks, for both rear-input models.
pub fn report(paper: &[ClaimCheck], delayed: &[ClaimCheck]) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "| claim | the paper says | this model (paper's rear input) | holds | delayed rear input | why |");
    let _ = writeln!(out, "|---|---|---|---|---|---|");
    for (p, d) in paper.iter().zip(delayed) {
        let mark = |holds: bool| if holds { "yes" } else { "**no**" };
        let _ = writeln!(
            out,
            "| `{}` | {} | {} | {} | {}: {} | {} |",
            p.id,
            p.paper,
            p.model,
            mark(p.holds),
            mark(d.holds),
            d.model,
            p.why
        );
    }
    out
}
