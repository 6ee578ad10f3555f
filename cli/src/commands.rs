//! The command line for clap: every command with its flags and its help, declared once. A
//! command's doc comment is its summary (the first line, in the command list) and what its
//! output holds; a field's doc comment is its flag's help. The handlers receive these structs.

use crate::model_flags::{model_flags_text, ModelFlags, HEADING};
use clap::{Args, CommandFactory, FromArgMatches, Parser, Subcommand};

/// The exit statuses, at the end of every help.
const EXIT_STATUS: &str = "\
EXIT STATUS
  0  success
  1  run-time failure: a computation failed or a file could not be written (one line on stderr)
  2  usage error: a bad value or an out-of-range parameter (one line on stderr); an unknown
     command or flag, or a missing argument (clap's message: the suggestion and the usage)";

/// fracride-cli: the fractional half car (Su, Xie & Li 2025) by inverse Laplace transform
#[derive(Parser)]
#[command(name = "fracride-cli", version)]
pub struct Cli {
    /// What to compute.
    #[command(subcommand)]
    pub command: Command,
}

/// Every command, in the order of the help.
#[derive(Subcommand)]
pub enum Command {
    /// CSV of the time response and its derived outputs, on any --road
    ///
    /// Columns t_s,zc_m,theta_rad,z1_m,z2_m, their velocities (zc_v_mps, …) and
    /// accelerations (zc_a_mps2, …), then the suspension travels (travel1_m, travel2_m),
    /// dynamic tire loads (tire_load1_n, tire_load2_n) and the ISO 2631 weighted
    /// accelerations (awz_mps2, awx_mps2, awry_radps2), 0..t-end inclusive.
    /// The stepper gives the four coordinates and their derivatives only.
    #[command(verbatim_doc_comment)]
    Response(ResponseArgs),
    /// the response CSV over one cosine bump; peaks of tire load and travel on stderr
    ///
    /// The response CSV with --road bump; size the bump with --bump-height M (negative:
    /// a pothole) and --bump-length M.
    #[command(verbatim_doc_comment)]
    Bump(ModelOnlyArgs),
    /// JSON: exact RMS of every output on an ISO 8608 random road, and the realization's
    ///
    /// The RMS of the seeded realization is taken over the window 0..t-end.
    #[command(verbatim_doc_comment)]
    Road(RoadArgs),
    /// CSV f_hz and |H| of the eight FRF entries
    ///
    /// Columns f_hz,h_zc_z01_mpm,h_zc_z02_mpm,h_theta_z01_radpm,…,h_z2_z02_mpm on a
    /// logarithmic frequency grid.
    #[command(verbatim_doc_comment)]
    Frf(FrfArgs),
    /// JSON: excitation frequency, FRF peaks, complex natural frequencies
    ///
    /// Each root has s, f_d_hz, f_n_hz and zeta; --locus gives the roots as one
    /// parameter (or several tied, k2=k4) varies instead, each point keyed by its name.
    #[command(verbatim_doc_comment)]
    Modes(ModesArgs),
    /// CSV of the 3-DOF benchmark, numerical and exact (the paper's Fig. 8)
    ///
    /// Columns t_s,x1_m,x2_m,x3_m,x1_exact_m,x2_exact_m,x3_exact_m; the largest error on stderr.
    #[command(verbatim_doc_comment)]
    Validate(ValidateArgs),
    /// JSON: maximum running a_v, overall RMS, interval (paper eq. 31)
    ///
    /// --iso gives ISO 2631-1 instead: weighted RMS, MTVV, VDV, crest factor per axis,
    /// the overall total and the comfort scale's verdict.
    #[command(verbatim_doc_comment)]
    Comfort(ComfortArgs),
    /// CSV y_m,force_n of one steady fractional Kelvin loop; its energy on stderr
    Hysteresis(HysteresisArgs),
    /// CSV of the ride against payload: this car, its viscous equivalent, integer order
    ///
    /// Columns payload_kg,bounce_zeta,bounce_fn_hz,pitch_zeta,pitch_fn_hz,bounce_peak,
    /// bump_overshoot,model; model is fractional (the car as given), viscous-equivalent
    /// (matched unloaded at the bounce natural frequency, then loaded the same way) or
    /// integer-order (alpha = 1, the same h). bounce_peak: the peak of |zc/z01| near the
    /// bounce; bump_overshoot: max |zc| over the bump (--bump-height, --bump-length) per
    /// unit of its height. The payload sits at --payload-position. A one-line verdict on
    /// stderr.
    #[command(verbatim_doc_comment)]
    Load(LoadArgs),
    /// CSV t_s,x_m: a mass on k + h s^nu after a unit step of its base
    ///
    /// The CRONE idea in its pure form: with k = 0 the roots lie at the angle pi/(2-nu)
    /// for every mass and the response is 1 - E_{2-nu}(-(h/M) t^(2-nu)). The root's zeta,
    /// the unit frequency (h/M)^(1/(2-nu)) and the corner (k/h)^(1/nu) on stderr.
    #[command(verbatim_doc_comment)]
    Sdof(SdofArgs),
    /// JSON: element models fitted to measured data, each with standard errors, AIC, BIC
    ///
    /// A file is a table f_hz,storage_n_per_m,loss_n_per_m (or f_hz,magnitude_n_per_m,
    /// loss_angle_deg) or rig records t_s,x_m,f_n[,test] of harmonic tests (each
    /// test's frequency found from x_m, its first periods dropped). Keys: data, fits
    /// [{model, params, std_errors, relative_rms_residual, aic, bic}], best (the
    /// simplest model within 2 of the lowest AIC); with --as also car (the fitted
    /// Kelvin element as model flags). The car has one α for both suspensions and
    /// one β for both tires: suspensions and tires take two files (front, rear),
    /// fitted with one order, and give sets. Example: fracride-cli response
    /// $(fracride-cli fit --data F.csv --data R.csv --as suspensions --flags).
    #[command(verbatim_doc_comment)]
    Fit(FitArgs),
    /// JSON: median wall time of a full recompute and of its parts, and of three maps
    ///
    /// recompute_alpha_sweep_median_ms: recomputes through the app's alpha sweep
    /// (0.5, 0.3, 0.5, 0.7, 1 in turn), as while a slider moves with it shown;
    /// map_steady_128x128_median_ms: the default zc-amplitude map (speed × wavelength);
    /// map_random_32x32_median_ms: awz-rms over alpha × h2 on a class C road; one thread;
    /// map_random_light_32x32_median_ms: the same over alpha 0.05–1 × h2=h4 100–2000,
    /// whose lightly damped corner the quadrature resolves;
    /// load_sweep_17_median_ms: the Payload view's sweep, 0–400 kg in 17 payloads for
    /// the car, its viscous equivalent and the integer-order car;
    /// fit_three_models_50_median_ms: the three models fitted to a 50-frequency table
    /// (read from CSV text); fit_rig_10000_rows_median_ms: a rig record of 10 010 rows
    /// (10 tests) read, reduced and fitted with the three models.
    #[command(verbatim_doc_comment)]
    Bench(BenchArgs),
    /// JSON: sums of squares of every channel of a full recompute, to compare builds
    Digest(ModelOnlyArgs),
    /// JSON: the viscous car matching the fractional one, and the two compared
    ///
    /// elements: k_eq_n_per_m and c_eq_ns_per_m of front-suspension, rear-suspension,
    /// front-tire, rear-tire; metrics: steady amplitudes, the bounce FRF peak, max a_v,
    /// the ISO total and random-road RMS of both cars.
    #[command(verbatim_doc_comment)]
    Equivalent(EquivalentArgs),
    /// CSV KEYX,KEYY,METRIC: one metric over a grid of two parameters, x outer
    ///
    /// Exact values, no time grid: the steady state on the sinusoid (--road sine, the
    /// default) or the stationary RMS on the random road (--road random --road-class C).
    /// A pixel whose parameters leave their range has an empty value and a note on
    /// stderr. KEY may tie parameters to one value: h2=h4. Comment lines (#) before and
    /// after the rows name the run and the shard and end with a checksum (read with
    /// pandas' comment='#'); see docs/batch.md.
    #[command(verbatim_doc_comment)]
    Map(MapArgs),
    /// CSV of a design grid: design keys, objectives, pareto (1: non-dominated)
    ///
    /// Every objective is minimised; pareto is 1 for the designs no other design beats
    /// in every objective.
    #[command(verbatim_doc_comment)]
    Pareto(ParetoArgs),
    /// the shards of one map or pareto run as one CSV, equal to the unsharded run
    ///
    /// The files may be given in any order; a pareto merge recomputes the pareto column
    /// over all designs. It refuses (exit 2, one line per problem) files of different
    /// runs, a shard given twice or missing, and a truncated or changed file.
    #[command(verbatim_doc_comment)]
    Merge(MergeArgs),
    /// CSV files of one of the paper's studies into --out DIR
    ///
    /// Time responses, a_v, spectra, FRF and maxima per study; `validation` and
    /// `hysteresis` write the benchmark and the Kelvin loops.
    #[command(verbatim_doc_comment)]
    Study(StudyArgs),
    /// Markdown table: each of the paper's claims against this model (REPRODUCTION.md)
    Reproduce,
}

/// The commands that take the model flags and nothing else.
#[derive(Args)]
pub struct ModelOnlyArgs {
    /// The car.
    #[command(flatten)]
    pub model: ModelFlags,
}

/// How the viscous equivalent is matched to the fractional car.
#[derive(Args)]
pub struct MatchingFlags {
    /// match at this frequency, (0, 1e4] Hz
    #[arg(long, value_name = "HZ")]
    pub match_hz: Option<f64>,
    /// match at v/l (default) or at the bounce natural frequency
    #[arg(long = "match", value_name = "excitation|bounce")]
    pub at: Option<String>,
    /// least squares of the complex stiffness over F1..F2 Hz (e.g. 0.5:20)
    #[arg(long, value_name = "F1:F2")]
    pub fit_band: Option<String>,
    /// with --fit-band: weight each frequency by |Wk|² (ISO 2631 seat), default none
    #[arg(long, value_name = "wk|none")]
    pub weight: Option<String>,
}

/// `--damper` and its matching, for the commands that solve a car.
#[derive(Args)]
pub struct DamperFlags {
    /// the car as given, its viscous equivalent (matched as below), or Oustaloup filters of N
    /// sections per side for s^α and s^β over 1e-4..3e4 Hz; default fractional
    #[arg(long, value_name = "fractional|viscous-equivalent|oustaloup:N")]
    pub damper: Option<String>,
    /// How the viscous equivalent is matched.
    #[command(flatten)]
    pub matching: MatchingFlags,
}

/// `response`.
#[derive(Args)]
pub struct ResponseArgs {
    /// laplace: inverse Laplace transform (default); stepper: the independent BDF2
    /// convolution-quadrature solution
    #[arg(long, value_name = "laplace|stepper")]
    pub method: Option<String>,
    /// stepper steps per output sample, [1, 64], default 4
    #[arg(long, value_name = "N")]
    pub substeps: Option<usize>,
    /// The car `--damper` chooses.
    #[command(flatten)]
    pub damper: DamperFlags,
    /// The car.
    #[command(flatten)]
    pub model: ModelFlags,
}

/// `road`; `--class` is `--road-class` spelt short.
#[derive(Args)]
#[command(mut_arg("road-class", |arg| arg.visible_alias("class")))]
pub struct RoadArgs {
    /// The car `--damper` chooses.
    #[command(flatten)]
    pub damper: DamperFlags,
    /// The car.
    #[command(flatten)]
    pub model: ModelFlags,
}

/// `frf`.
#[derive(Args)]
pub struct FrfArgs {
    /// lowest frequency, Hz
    #[arg(long, value_name = "HZ")]
    pub f_min: Option<f64>,
    /// highest frequency, Hz
    #[arg(long, value_name = "HZ")]
    pub f_max: Option<f64>,
    /// number of frequencies, [2, 1000000]
    #[arg(long, value_name = "N")]
    pub points: Option<usize>,
    /// also travel1,2 (m/m) and tire_load1,2 (N/m) per unit input at z01, z02
    #[arg(long)]
    pub outputs: bool,
    /// with --damper oustaloup:N, also each element's relative complex-stiffness error
    /// |h (O(iω) − (iω)^q)| / |k + h (iω)^q|
    #[arg(long)]
    pub element_errors: bool,
    /// The car `--damper` chooses.
    #[command(flatten)]
    pub damper: DamperFlags,
    /// The car.
    #[command(flatten)]
    pub model: ModelFlags,
}

/// `modes`.
#[derive(Args)]
pub struct ModesArgs {
    /// each mode's shape (|phi|, phase in degrees per DOF)
    #[arg(long)]
    pub shapes: bool,
    /// the roots as this parameter varies (any model key: alpha, payload, m, k2=k4, h2=h4)
    #[arg(long, value_name = "KEY[=KEY…]")]
    pub locus: Option<String>,
    /// first value of the locus, default 0.1 for an order, else the slider's lower end
    #[arg(long, value_name = "X")]
    pub from: Option<f64>,
    /// last value of the locus, default 1 for an order, else the slider's upper end
    #[arg(long, value_name = "X")]
    pub to: Option<f64>,
    /// values in the locus, [2, 1000], default 19
    #[arg(long, value_name = "N")]
    pub steps: Option<usize>,
    /// The car.
    #[command(flatten)]
    pub model: ModelFlags,
}

/// `validate`.
#[derive(Args)]
pub struct ValidateArgs {
    /// end time, (0, 600] s, default 50
    #[arg(long, value_name = "S")]
    pub t_end: Option<f64>,
    /// time step, (0, 0.5] s, default 0.01
    #[arg(long, value_name = "S")]
    pub dt: Option<f64>,
}

/// `comfort`.
#[derive(Args)]
pub struct ComfortArgs {
    /// start of the interval, s, default 0
    #[arg(long, value_name = "S")]
    pub from: Option<f64>,
    /// end of the interval, s, default t-end
    #[arg(long, value_name = "S")]
    pub to: Option<f64>,
    /// ISO 2631-1 weighted evaluation instead
    #[arg(long)]
    pub iso: bool,
    /// The car `--damper` chooses.
    #[command(flatten)]
    pub damper: DamperFlags,
    /// The car.
    #[command(flatten)]
    pub model: ModelFlags,
}

/// `hysteresis`: one fractional Kelvin element, no car.
#[derive(Args)]
pub struct HysteresisArgs {
    /// stiffness, [0, 1e9] N/m
    #[arg(long, value_name = "N/M")]
    pub k: f64,
    /// fractional damping, [0, 1e9] N·s^α/m
    #[arg(long, value_name = "C")]
    pub c: f64,
    /// fractional order, (0, 1]
    #[arg(long, value_name = "X")]
    pub order: f64,
    /// excitation frequency, (0, 1e4] Hz
    #[arg(long, value_name = "HZ")]
    pub freq_hz: f64,
    /// displacement amplitude, (0, 1e3] m
    #[arg(long, value_name = "M")]
    pub amplitude: f64,
    /// the loop and its energies as JSON instead
    #[arg(long)]
    pub json: bool,
}

/// `load`: its `--payload` is the model flag's, read as the payloads of the sweep.
#[derive(Args)]
#[command(mut_arg("payload", |arg| arg.value_name("FROM:TO:N").help(
    "N payloads from FROM to TO kg, default 0:400:17 (replaces --payload's value)"
)))]
pub struct LoadArgs {
    /// only this model's rows (default all three)
    #[arg(long, value_name = "fractional|viscous-equivalent|integer-order")]
    pub damper: Option<String>,
    /// The car.
    #[command(flatten)]
    pub model: ModelFlags,
}

/// `sdof`: one mass on one fractional element, no car.
#[derive(Args)]
pub struct SdofArgs {
    /// the mass M, (0, 1e6] kg
    #[arg(long, value_name = "KG")]
    pub mass: f64,
    /// the spring, [0, 1e9] N/m
    #[arg(long, value_name = "N/M")]
    pub k: f64,
    /// the coefficient of h s^nu, (0, 1e9] N·s^nu/m
    #[arg(long, value_name = "H")]
    pub h: f64,
    /// the order nu, (0, 1]
    #[arg(long, value_name = "NU")]
    pub order: f64,
    /// the end of the response, (0, 1e6] s
    #[arg(long, value_name = "S")]
    pub t_end: f64,
    /// the sampling interval, (0, t-end] s, default t-end/1000
    #[arg(long, value_name = "S")]
    pub dt: Option<f64>,
}

/// `fit`.
#[derive(Args)]
pub struct FitArgs {
    /// a measurement (CSV); give it once per file
    #[arg(long, value_name = "FILE", required = true)]
    pub data: Vec<String>,
    /// the models to fit, default all
    #[arg(long, value_name = "kelvin|viscous|zener|all")]
    pub model: Option<String>,
    /// also the fitted Kelvin element for front-suspension, rear-suspension, suspensions,
    /// front-tire, rear-tire or tires
    #[arg(long = "as", value_name = "POSITION")]
    pub position: Option<String>,
    /// with --as, print only the model flags (--k2 … --h2 … --alpha …)
    #[arg(long)]
    pub flags: bool,
}

/// `bench`.
#[derive(Args)]
pub struct BenchArgs {
    /// recomputes to time, [1, 10000], default 50
    #[arg(long, value_name = "N")]
    pub runs: Option<usize>,
    /// The car.
    #[command(flatten)]
    pub model: ModelFlags,
}

/// `equivalent`.
#[derive(Args)]
pub struct EquivalentArgs {
    /// How the viscous equivalent is matched.
    #[command(flatten)]
    pub matching: MatchingFlags,
    /// The car.
    #[command(flatten)]
    pub model: ModelFlags,
}

/// Where `map` and `pareto` write, and which part of the table.
#[derive(Args)]
pub struct BatchFlags {
    /// threads, [1, 256], default: every core
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// compute the rows I, I+N, I+2N, … only (merge joins them)
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// write FILE (renamed into place when complete), not stdout
    #[arg(long, value_name = "FILE")]
    pub out: Option<String>,
}

/// `map`.
#[derive(Args)]
pub struct MapArgs {
    /// the horizontal axis, N ≥ 2 values, ends included
    #[arg(
        long,
        value_name = "KEY:FROM:TO:N",
        default_value = "speed-kmh:20:150:128"
    )]
    pub x: String,
    /// the vertical axis
    #[arg(
        long,
        value_name = "KEY:FROM:TO:N",
        default_value = "wavelength:0.5:20:128"
    )]
    pub y: String,
    /// what each pixel holds (see --list-metrics)
    #[arg(long, value_name = "METRIC", default_value = "zc-amplitude")]
    pub metric: String,
    /// space x evenly in log(value)
    #[arg(long)]
    pub log_x: bool,
    /// space y evenly in log(value)
    #[arg(long)]
    pub log_y: bool,
    /// every metric with its unit and road, instead
    #[arg(long)]
    pub list_metrics: bool,
    /// Threads, shard and output.
    #[command(flatten)]
    pub batch: BatchFlags,
    /// The car.
    #[command(flatten)]
    pub model: ModelFlags,
}

/// `pareto`.
#[derive(Args)]
pub struct ParetoArgs {
    /// a design parameter, 1 to 3 of them, the first outermost
    #[arg(
        long,
        value_name = "KEY:FROM:TO:N",
        default_values = ["alpha:0.1:1:10", "h2=h4:500:20000:10", "k2=k4:10000:60000:10"]
    )]
    pub design: Vec<String>,
    /// the metrics to minimise (the default ones need --road random)
    #[arg(
        long,
        value_name = "M1,M2[,M3]",
        default_value = "awz-rms,tire-load1-rms"
    )]
    pub objectives: String,
    /// Threads, shard and output.
    #[command(flatten)]
    pub batch: BatchFlags,
    /// The car.
    #[command(flatten)]
    pub model: ModelFlags,
}

/// `merge`.
#[derive(Args)]
pub struct MergeArgs {
    /// the shards' files, in any order
    #[arg(value_name = "FILE", required = true)]
    pub files: Vec<String>,
    /// write FILE (renamed into place when complete), not stdout
    #[arg(long, value_name = "FILE")]
    pub out: Option<String>,
    /// merge without the missing shards: their rows empty
    #[arg(long)]
    pub allow_partial: bool,
}

/// `study`.
#[derive(Args)]
pub struct StudyArgs {
    /// the study (`study --list` names them)
    #[arg(value_name = "NAME", required_unless_present = "list")]
    pub name: Option<String>,
    /// directory for the files, created if missing
    #[arg(long, value_name = "DIR", default_value = ".")]
    pub out: String,
    /// the rear wheel's road input, default paper
    #[arg(long, value_name = "paper|delayed")]
    pub rear_input: Option<String>,
    /// name the studies instead
    #[arg(long)]
    pub list: bool,
}

/// What every command shares: a value may start with `-` (`--payload-position -0.3`,
/// `--payload -10:400:17` is refused by its check, not taken for a flag), and every help ends
/// with the exit statuses.
fn conventions(command: clap::Command) -> clap::Command {
    command
        .mut_args(|arg| {
            if arg.get_long().is_some() && arg.get_action().takes_values() {
                arg.allow_hyphen_values(true)
            } else {
                arg
            }
        })
        .after_help(EXIT_STATUS)
}

/// The whole command line: the general help adds the model flags, which only the commands
/// list as flags.
fn command_line() -> clap::Command {
    Cli::command()
        .arg_required_else_help(false)
        .after_help(format!(
            "{HEADING}\n{}\n{EXIT_STATUS}",
            model_flags_text().trim_end()
        ))
        .mut_subcommands(conventions)
}

/// Parses the process's arguments; on help, `--version` or a usage error, clap prints and
/// exits (status 0 or 2).
pub fn parse() -> Command {
    let matches = command_line().get_matches();
    Cli::from_arg_matches(&matches)
        .unwrap_or_else(|error| error.exit())
        .command
}

/// Parses `arguments` (no command name) as the flags of the command `name`, e.g. a batch
/// file's manifest as `map`'s flags.
pub fn parse_flags<A: Args + FromArgMatches>(
    name: &'static str,
    arguments: &[String],
) -> Result<A, clap::Error> {
    let command = conventions(A::augment_args(
        clap::Command::new(name).no_binary_name(true),
    ));
    A::from_arg_matches(&command.try_get_matches_from(arguments)?)
}
