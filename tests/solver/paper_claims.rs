//! The paper's conclusions (§4, §5) checked against this model's numbers: each test reads the
//! studies' figures of merit (steady amplitudes, settling times, max a_v, excitation and FRF
//! frequencies) and compares them with a threshold written here, next to the paper's words. The
//! reproduction table's own verdicts (`ClaimCheck::holds`, which `REPRODUCTION.md` prints) are
//! not used to decide anything; the last test checks that they agree with the verdicts here.
//! Where the model does not reproduce a claim, the test asserts what the model does instead and
//! says why.

use fracride::analysis::paper::reproduction::{check_claims, ClaimCheck, StudySet};
use fracride::analysis::paper::studies::{study, RunMetrics, STUDIES};
use fracride::model::half_car::Dof;
use fracride::RearInput;
use std::sync::OnceLock;

/// The nine studies under the paper's rear input, computed once for every test.
fn set() -> &'static StudySet {
    static SET: OnceLock<StudySet> = OnceLock::new();
    SET.get_or_init(|| StudySet::compute(RearInput::PaperPhaseLead).expect("the studies are valid"))
}

fn runs(key: &str) -> &'static [RunMetrics] {
    let runs = set().metrics(key);
    assert_eq!(runs.len(), 4, "study {key} has no four runs");
    runs
}

fn swept(key: &str) -> Vec<f64> {
    runs(key).iter().map(|r| r.value).collect()
}

/// The steady-state amplitude of `dof` in each run, m or rad.
fn steady(key: &str, dof: Dof) -> Vec<f64> {
    runs(key)
        .iter()
        .map(|r| r.steady_amplitude[dof as usize])
        .collect()
}

/// The bounce's settling time in each run, s.
fn settling(key: &str) -> Vec<f64> {
    runs(key)
        .iter()
        .map(|r| r.settling_s[Dof::Bounce as usize])
        .collect()
}

/// The maximum of the running a_v in each run, m/s².
fn max_av(key: &str) -> Vec<f64> {
    runs(key).iter().map(|r| r.max_av_mps2).collect()
}

fn excitation_hz(key: &str) -> Vec<f64> {
    runs(key).iter().map(|r| r.excitation_hz).collect()
}

fn rising(values: &[f64]) -> bool {
    values.windows(2).all(|w| w[1] > w[0])
}

fn falling(values: &[f64]) -> bool {
    values.windows(2).all(|w| w[1] < w[0])
}

/// `(max − min) / mean`: how much a quantity changes over a study, relative to its size.
fn relative_spread(values: &[f64]) -> f64 {
    let max = values.iter().copied().fold(f64::MIN, f64::max);
    let min = values.iter().copied().fold(f64::MAX, f64::min);
    (max - min) / (values.iter().sum::<f64>() / values.len() as f64)
}

/// The largest relative deviation of the slopes between neighbouring runs from their mean: 0
/// for a straight line.
fn slope_deviation(x: &[f64], y: &[f64]) -> f64 {
    let slopes: Vec<f64> = x
        .windows(2)
        .zip(y.windows(2))
        .map(|(x, y)| (y[1] - y[0]) / (x[1] - x[0]))
        .collect();
    let mean = slopes.iter().sum::<f64>() / slopes.len() as f64;
    slopes
        .iter()
        .fold(0.0_f64, |m, s| m.max((s - mean).abs() / mean.abs()))
}

/// "Little effect" / "can be ignored" for the axles: their steady amplitude changes by less
/// than 15 % of its size over the whole study, while the body's changes by more (the paper
/// gives no number; its Figs. 11 and 15 show curves that nearly coincide).
const AXLES_UNAFFECTED: f64 = 0.15;

/// "Minimal influence" on the body: its steady amplitude changes by less than 2 % over the
/// study (the paper's Figs. 19–20 and 25–26 show indistinguishable curves).
const NEGLIGIBLE: f64 = 0.02;

/// "Nearly linear": the slopes between neighbouring runs lie within this fraction of their
/// mean. 10 % for the stiffness (Fig. 14 is straight); 25 % for the damping and the speed,
/// whose Figs. 17 and 29 bend visibly.
const NEARLY_LINEAR_STIFFNESS: f64 = 0.10;
const NEARLY_LINEAR_LOOSE: f64 = 0.25;

#[test]
fn every_study_has_four_values_and_a_claim() {
    assert_eq!(STUDIES.len(), 9);
    let checks = check_claims(set());
    for s in STUDIES {
        assert!(
            checks.iter().any(|c| c.study == s.key),
            "{} has no claim",
            s.key
        );
        let params = s.params(3, RearInput::PaperPhaseLead);
        assert!(params.validate().is_ok(), "{}", s.key);
        for &id in s.swept {
            assert_eq!(params.get(id), s.values[3]);
        }
        assert_eq!(swept(s.key), s.values, "{}", s.key);
    }
    assert!(study("speed").is_some() && study("nonsense").is_none());
}

/// Paper, Figs. 9–11: a larger α gives a larger stable amplitude, a shorter settling time and
/// a larger a_v; it barely affects the axles.
#[test]
fn larger_alpha_raises_the_amplitude_and_a_v_and_shortens_settling() {
    let zc = steady("alpha", Dof::Bounce);
    assert!(rising(&zc), "steady zc {zc:?} against α");
    let s = settling("alpha");
    assert!(falling(&s), "settling {s:?} s against α");
    // "Fractional damping settles more slowly than integer order": α = 0.5 against α = 1.
    assert!(s[1] > 2.0 * s[3], "settling {s:?} s");
    let a = max_av("alpha");
    assert!(rising(&a), "max a_v {a:?} against α");
    let z1 = steady("alpha", Dof::FrontAxle);
    assert!(
        relative_spread(&z1) < AXLES_UNAFFECTED && relative_spread(&zc) > AXLES_UNAFFECTED,
        "z1 {z1:?}, zc {zc:?}"
    );
}

/// Paper, Figs. 12–18: stiffer or more damped suspension, larger stable amplitude and a nearly
/// linear rise of a_v; stiffness barely affects the axles, damping reduces them slightly; less
/// damping settles more slowly.
#[test]
fn suspension_stiffness_and_damping_trends_hold() {
    let k = swept("suspension-stiffness");
    let zc = steady("suspension-stiffness", Dof::Bounce);
    assert!(rising(&zc), "steady zc {zc:?} against k2 = k4");
    let a = max_av("suspension-stiffness");
    assert!(
        rising(&a) && slope_deviation(&k, &a) < NEARLY_LINEAR_STIFFNESS,
        "max a_v {a:?} against k2 = k4 {k:?}"
    );
    let z1 = steady("suspension-stiffness", Dof::FrontAxle);
    assert!(relative_spread(&z1) < AXLES_UNAFFECTED, "z1 {z1:?}");

    let h = swept("suspension-damping");
    let zc = steady("suspension-damping", Dof::Bounce);
    let s = settling("suspension-damping");
    assert!(
        rising(&zc) && falling(&s),
        "steady zc {zc:?}, settling {s:?}"
    );
    let a = max_av("suspension-damping");
    assert!(
        rising(&a) && slope_deviation(&h, &a) < NEARLY_LINEAR_LOOSE,
        "max a_v {a:?} against h2 = h4 {h:?}"
    );
    // "Slightly reduces": down, but by less than a fifth over 1000–7000 N·s^α/m.
    let z1 = steady("suspension-damping", Dof::FrontAxle);
    assert!(falling(&z1) && z1[3] > 0.8 * z1[0], "z1 {z1:?}");
}

/// Paper, Figs. 19–26: β and the tire damping have a minimal influence on the body; a stiffer
/// tire reduces the body's and the axles' amplitudes.
#[test]
fn tire_order_and_damping_are_negligible_and_stiffness_reduces_amplitudes() {
    let beta = steady("beta", Dof::Bounce);
    assert!(relative_spread(&beta) < NEGLIGIBLE, "zc {beta:?} against β");
    let damping = steady("tire-damping", Dof::Bounce);
    assert!(
        relative_spread(&damping) < NEGLIGIBLE,
        "zc {damping:?} against h1 = h3"
    );
    let zc = steady("tire-stiffness", Dof::Bounce);
    let z1 = steady("tire-stiffness", Dof::FrontAxle);
    assert!(falling(&zc) && falling(&z1), "zc {zc:?}, z1 {z1:?}");
}

/// Paper, Fig. 23: a_v first decreases, then increases with tire stiffness (an optimum). Not
/// reproduced: here a_v falls over the whole range 100 000–250 000 N/m, following the body's
/// amplitude as wheel hop moves away from the 3.89 Hz excitation.
#[test]
fn no_comfort_optimum_in_tire_stiffness_in_this_model() {
    let a = max_av("tire-stiffness");
    assert!(falling(&a), "max a_v {a:?} against k1 = k3");
}

/// Paper, Figs. 27–30: the stable amplitude first decreases, then increases with speed; the
/// excitation is at 2.78, 3.89, 5.56 and 6.67 Hz; a_v rises near-linearly; the axles' amplitude
/// grows.
#[test]
fn speed_study() {
    let zc = steady("speed", Dof::Bounce);
    let lowest = (0..4).min_by(|&i, &j| zc[i].total_cmp(&zc[j])).unwrap();
    assert!(
        (1..=2).contains(&lowest) && zc[3] > zc[lowest],
        "steady zc {zc:?}: first down, then up"
    );
    // The paper's values, to its two decimals.
    let f = excitation_hz("speed");
    for (model, paper) in f.iter().zip([2.78, 3.89, 5.56, 6.67]) {
        assert!((model - paper).abs() < 0.006, "{f:?}");
    }
    let z1 = steady("speed", Dof::FrontAxle);
    assert!(rising(&z1), "z1 {z1:?}");
    // a_v rises, but not near-linearly: at 120 km/h the excitation (6.67 Hz) nears wheel hop,
    // and the increment from 100 to 120 km/h per km/h is more than three times the one from
    // 50 to 70 km/h.
    let v = swept("speed");
    let a = max_av("speed");
    assert!(rising(&a), "max a_v {a:?}");
    let first = (a[1] - a[0]) / (v[1] - v[0]);
    let last = (a[3] - a[2]) / (v[3] - v[2]);
    assert!(last > 3.0 * first, "max a_v {a:?} at {v:?} km/h");
    assert!(
        slope_deviation(&v, &a) > NEARLY_LINEAR_LOOSE,
        "max a_v {a:?}"
    );
}

/// Paper, Fig. 28: natural frequencies 0.93 Hz and 7.5 Hz. The bounce is reproduced; wheel hop
/// comes out at 7.2 Hz (√((k1+k2)/m1)/2π = 6.93 Hz plus the fractional dampers' dynamic
/// stiffness), so the 7.5 Hz is not.
#[test]
fn natural_frequencies_bounce_reproduced_wheel_hop_lower() {
    let (bounce, hop) = set().frf_peaks_hz;
    assert!((bounce - 0.93).abs() < 0.01, "|zc/z01| peak {bounce} Hz");
    assert!((hop - 7.21).abs() < 0.02, "|z1/z01| peak {hop} Hz");
    assert!((hop - 7.5).abs() > 0.2, "|z1/z01| peak {hop} Hz");
    let roots = &set().natural_frequencies_hz;
    assert!(
        roots.iter().any(|f| (f - 0.93).abs() < 0.01),
        "damped natural frequencies {roots:?} Hz"
    );
}

/// Paper, Figs. 31–35: the amplitudes grow with A and a_v rises near-linearly with it (here
/// exactly: the model is linear); the amplitude is smallest at l = 1 m and large at 3 m and
/// 10 m; the excitation is at 19.4, 6.5, 3.8 (a misprint of 3.89) and 1.9 Hz; a_v generally
/// rises with l, with a large value at 3 m.
#[test]
fn road_amplitude_is_exactly_linear_and_wavelength_resonances_hold() {
    let amplitude = swept("amplitude");
    let zc = steady("amplitude", Dof::Bounce);
    let z1 = steady("amplitude", Dof::FrontAxle);
    let a = max_av("amplitude");
    assert!(rising(&zc) && rising(&z1), "zc {zc:?}, z1 {z1:?}");
    // Linear: every response divided by A is the same number, to rounding.
    for series in [&zc, &z1, &a] {
        let per_metre: Vec<f64> = series.iter().zip(&amplitude).map(|(y, x)| y / x).collect();
        assert!(relative_spread(&per_metre) < 1e-9, "{series:?} / A");
    }

    let zc = steady("wavelength", Dof::Bounce);
    assert!(
        zc[0] < zc[1].min(zc[2]).min(zc[3]) && zc[1] > zc[2] && zc[3] > zc[2],
        "steady zc {zc:?} at l = 1, 3, 5, 10 m"
    );
    let f = excitation_hz("wavelength");
    for (model, paper) in f.iter().zip([19.4, 6.5, 3.89, 1.9]) {
        assert!((model - paper).abs() < 0.05, "{f:?}");
    }
    let a = max_av("wavelength");
    assert!(
        a[1] > a[0].max(a[2]).max(a[3]) && a[0] < a[2] && a[2] < a[3],
        "max a_v {a:?} at l = 1, 3, 5, 10 m"
    );
}

/// The verdicts of this file, claim by claim, with the thresholds above.
fn verdict(id: &str) -> bool {
    let zc = |key| steady(key, Dof::Bounce);
    let z1 = |key| steady(key, Dof::FrontAxle);
    match id {
        "alpha-amplitude" => rising(&zc("alpha")),
        "alpha-settling" => falling(&settling("alpha")),
        "alpha-comfort" => rising(&max_av("alpha")),
        "alpha-axles" => relative_spread(&z1("alpha")) < AXLES_UNAFFECTED,
        "suspension-stiffness-amplitude" => rising(&zc("suspension-stiffness")),
        "suspension-stiffness-comfort" => {
            let a = max_av("suspension-stiffness");
            rising(&a)
                && slope_deviation(&swept("suspension-stiffness"), &a) < NEARLY_LINEAR_STIFFNESS
        }
        "suspension-stiffness-axles" => {
            relative_spread(&z1("suspension-stiffness")) < AXLES_UNAFFECTED
        }
        "suspension-damping-amplitude" => {
            rising(&zc("suspension-damping")) && falling(&settling("suspension-damping"))
        }
        "suspension-damping-comfort" => {
            let a = max_av("suspension-damping");
            rising(&a) && slope_deviation(&swept("suspension-damping"), &a) < NEARLY_LINEAR_LOOSE
        }
        "suspension-damping-axles" => falling(&z1("suspension-damping")),
        "beta-negligible" => relative_spread(&zc("beta")) < NEGLIGIBLE,
        "tire-stiffness-amplitude" => {
            falling(&zc("tire-stiffness")) && falling(&z1("tire-stiffness"))
        }
        "tire-stiffness-comfort" => {
            let a = max_av("tire-stiffness");
            a[1].min(a[2]) < a[0].min(a[3])
        }
        "tire-damping-negligible" => relative_spread(&zc("tire-damping")) < NEGLIGIBLE,
        "speed-amplitude" => {
            let zc = zc("speed");
            zc[1] < zc[0] && zc[2] < zc[0] && zc[3] > zc[2]
        }
        "speed-excitation" => excitation_hz("speed")
            .iter()
            .zip([2.78, 3.89, 5.56, 6.67])
            .all(|(model, paper)| (model - paper).abs() < 0.006),
        "frf-natural-frequencies" => {
            let (bounce, hop) = set().frf_peaks_hz;
            (bounce - 0.93).abs() < 0.01 && (hop - 7.5).abs() < 0.1
        }
        "speed-comfort" => {
            let a = max_av("speed");
            rising(&a) && slope_deviation(&swept("speed"), &a) < NEARLY_LINEAR_LOOSE
        }
        "speed-axles" => rising(&z1("speed")),
        "amplitude-linear" => {
            let per_metre: Vec<f64> = max_av("amplitude")
                .iter()
                .zip(swept("amplitude"))
                .map(|(y, x)| y / x)
                .collect();
            rising(&zc("amplitude")) && relative_spread(&per_metre) < 1e-9
        }
        "wavelength-amplitude" => {
            let zc = zc("wavelength");
            zc[0] < zc[1].min(zc[2]).min(zc[3]) && zc[1] > zc[2] && zc[3] > zc[2]
        }
        "wavelength-excitation" => excitation_hz("wavelength")
            .iter()
            .zip([19.4, 6.5, 3.89, 1.9])
            .all(|(model, paper)| (model - paper).abs() < 0.05),
        "wavelength-comfort" => {
            let a = max_av("wavelength");
            a[1] > a[0].max(a[2]).max(a[3]) && a[0] < a[2] && a[2] < a[3]
        }
        other => panic!("no verdict for the claim {other}"),
    }
}

/// `REPRODUCTION.md` prints the table's verdicts: each must be the one the thresholds of this
/// file give, and the claims the model does not reproduce are exactly the three above.
#[test]
fn the_reproduction_tables_verdicts_agree_with_these_thresholds() {
    let checks = check_claims(set());
    assert_eq!(checks.len(), 23);
    for check in &checks {
        assert_eq!(
            check.holds,
            verdict(check.id),
            "{}: the table says {} for {}",
            check.id,
            check.holds,
            check.model
        );
    }
    let not_reproduced: Vec<&str> = checks
        .iter()
        .filter(|c| !verdict(c.id))
        .map(|c| c.id)
        .collect();
    assert_eq!(
        not_reproduced,
        [
            "tire-stiffness-comfort",
            "frf-natural-frequencies",
            "speed-comfort"
        ]
    );
}

#[test]
fn one_study_alone_gives_its_own_claims() {
    // The app computes one study at a time and shows that study's claims.
    use fracride::analysis::paper::studies::run_study;
    use fracride::analysis::recompute::Analyzer;
    let mut analyzer = Analyzer::new();
    let speed = study("speed").unwrap();
    let result = run_study(speed, RearInput::PaperPhaseLead, &mut analyzer).unwrap();
    let default = analyzer.analyze(&fracride::Params::default()).unwrap();
    let set = StudySet::from_results(RearInput::PaperPhaseLead, [result], &default);
    let own = check_claims(&set);
    assert!(own.iter().all(|c| c.study == "speed" || c.study == "frf"));
    let from_all: Vec<ClaimCheck> = check_claims(self::set())
        .into_iter()
        .filter(|c| c.study == "speed" || c.study == "frf")
        .collect();
    assert_eq!(own, from_all);
}
