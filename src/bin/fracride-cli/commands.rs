//! The command table: every command's name, summary, flags and the function that runs it.
//! Usage text, flag checking and dispatch are all read from here.

use crate::error::CliError;
use crate::flags::Flags;
use crate::{
    bench, comfort, equivalent, explore, fit, frequency, help, hysteresis, load, merge, response,
    road, studies,
};
use std::io::Write;

/// One command of the CLI.
pub struct Command {
    /// What is typed after `fracride-cli`.
    pub name: &'static str,
    /// One line for the command list.
    pub summary: &'static str,
    /// Further lines for the command's own help (what the output holds).
    pub details: &'static str,
    /// The positional argument the command takes before its flags, if any (`study NAME`).
    pub operand: Option<&'static str>,
    /// Whether every model flag (the parameter table and the choices) is accepted.
    pub model_flags: bool,
    /// The command's own flags.
    pub flags: &'static [Flag],
    /// Runs the command, writing its result to the given output.
    pub run: fn(&mut Flags, &mut dyn Write) -> Result<(), CliError>,
}

/// One flag of a command.
pub struct Flag {
    /// The name without the leading `--`.
    pub name: &'static str,
    /// What its value looks like (`HZ`, `N`, `alpha|beta`); `None` for a switch.
    pub value: Option<&'static str>,
    /// Whether the command refuses to run without it.
    pub required: bool,
    /// Whether it may be given more than once (`--design`).
    pub repeatable: bool,
    /// One line of help.
    pub help: &'static str,
}

impl Flag {
    /// An optional flag with a value.
    const fn value(name: &'static str, value: &'static str, help: &'static str) -> Self {
        Self {
            name,
            value: Some(value),
            required: false,
            repeatable: false,
            help,
        }
    }

    /// An optional flag with a value that may be given several times.
    const fn repeated(name: &'static str, value: &'static str, help: &'static str) -> Self {
        Self {
            name,
            value: Some(value),
            required: false,
            repeatable: true,
            help,
        }
    }

    /// A flag with a value the command cannot do without.
    const fn required(name: &'static str, value: &'static str, help: &'static str) -> Self {
        Self {
            name,
            value: Some(value),
            required: true,
            repeatable: false,
            help,
        }
    }

    /// A switch: present or not, no value.
    const fn switch(name: &'static str, help: &'static str) -> Self {
        Self {
            name,
            value: None,
            required: false,
            repeatable: false,
            help,
        }
    }

    /// `--name VALUE`, `[--name VALUE]` or `[--name]`, as in a synopsis.
    pub fn synopsis(&self) -> String {
        let flag = match self.value {
            Some(value) => format!("--{} {value}", self.name),
            None => format!("--{}", self.name),
        };
        if self.required {
            flag
        } else {
            format!("[{flag}]")
        }
    }
}

/// `--damper`, for the commands that solve a car.
const DAMPER: Flag = Flag::value(
    "damper",
    "fractional|viscous-equivalent|oustaloup:N",
    "the car as given, its viscous equivalent (matched as below), or Oustaloup filters of N \
     sections per side for s^α and s^β over 1e-4..3e4 Hz; default fractional",
);
/// The matching of the viscous equivalent: at a frequency.
const MATCH_HZ: Flag = Flag::value("match-hz", "HZ", "match at this frequency, (0, 1e4] Hz");
/// The matching: at the excitation v/l (the default) or the body-bounce natural frequency.
const MATCH: Flag = Flag::value(
    "match",
    "excitation|bounce",
    "match at v/l (default) or at the bounce natural frequency",
);
/// The matching: least squares over a band.
const FIT_BAND: Flag = Flag::value(
    "fit-band",
    "F1:F2",
    "least squares of the complex stiffness over F1..F2 Hz (e.g. 0.5:20)",
);
/// The band fit's weighting.
const WEIGHT: Flag = Flag::value(
    "weight",
    "wk|none",
    "with --fit-band: weight each frequency by |Wk|² (ISO 2631 seat), default none",
);

/// Every command, in the order of the help text.
pub const COMMANDS: &[Command] = &[
    Command {
        name: "response",
        summary: "CSV of the time response and its derived outputs, on any --road",
        details:
            "Columns t_s,zc_m,theta_rad,z1_m,z2_m, their velocities (zc_v_mps, …) and\n\
                  accelerations (zc_a_mps2, …), then the suspension travels (travel1_m, travel2_m),\n\
                  dynamic tire loads (tire_load1_n, tire_load2_n) and the ISO 2631 weighted\n\
                  accelerations (awz_mps2, awx_mps2, awry_radps2), 0..t-end inclusive.\n\
                  The stepper gives the four coordinates and their derivatives only.",
        operand: None,
        model_flags: true,
        flags: &[
            Flag::value(
                "method",
                "laplace|stepper",
                "laplace: inverse Laplace transform (default); stepper: the independent BDF2 \
                 convolution-quadrature solution",
            ),
            Flag::value(
                "substeps",
                "N",
                "stepper steps per output sample, [1, 64], default 4",
            ),
            DAMPER,
            MATCH_HZ,
            MATCH,
            FIT_BAND,
            WEIGHT,
        ],
        run: response::response_csv,
    },
    Command {
        name: "bump",
        summary: "the response CSV over one cosine bump; peaks of tire load and travel on stderr",
        details:
            "The response CSV with --road bump; size the bump with --bump-height M (negative:\n\
                  a pothole) and --bump-length M.",
        operand: None,
        model_flags: true,
        flags: &[],
        run: response::bump_csv,
    },
    Command {
        name: "road",
        summary:
            "JSON: exact RMS of every output on an ISO 8608 random road, and the realization's",
        details: "The RMS of the seeded realization is taken over the window 0..t-end.",
        operand: None,
        model_flags: true,
        flags: &[
            Flag::value(
                "class",
                "A..H",
                "the ISO 8608 road class (the same as --road-class)",
            ),
            DAMPER,
            MATCH_HZ,
            MATCH,
            FIT_BAND,
            WEIGHT,
        ],
        run: road::road_json,
    },
    Command {
        name: "frf",
        summary: "CSV f_hz and |H| of the eight FRF entries",
        details:
            "Columns f_hz,h_zc_z01_mpm,h_zc_z02_mpm,h_theta_z01_radpm,…,h_z2_z02_mpm on a\n\
                  logarithmic frequency grid.",
        operand: None,
        model_flags: true,
        flags: &[
            Flag::value("f-min", "HZ", "lowest frequency, Hz"),
            Flag::value("f-max", "HZ", "highest frequency, Hz"),
            Flag::value("points", "N", "number of frequencies, [2, 1000000]"),
            Flag::switch(
                "outputs",
                "also travel1,2 (m/m) and tire_load1,2 (N/m) per unit input at z01, z02",
            ),
            Flag::switch(
                "element-errors",
                "with --damper oustaloup:N, also each element's relative complex-stiffness \
                 error |h (O(iω) − (iω)^q)| / |k + h (iω)^q|",
            ),
            DAMPER,
            MATCH_HZ,
            MATCH,
            FIT_BAND,
            WEIGHT,
        ],
        run: frequency::frf_csv,
    },
    Command {
        name: "modes",
        summary: "JSON: excitation frequency, FRF peaks, complex natural frequencies",
        details: "Each root has s, f_d_hz, f_n_hz and zeta; --locus gives the roots as one\n\
                  parameter (or several tied, k2=k4) varies instead, each point keyed by its name.",
        operand: None,
        model_flags: true,
        flags: &[
            Flag::switch(
                "shapes",
                "each mode's shape (|phi|, phase in degrees per DOF)",
            ),
            Flag::value(
                "locus",
                "KEY[=KEY…]",
                "the roots as this parameter varies (any model key: alpha, payload, m, k2=k4, h2=h4)",
            ),
            Flag::value(
                "from",
                "X",
                "first value of the locus, default 0.1 for an order, else the slider's lower end",
            ),
            Flag::value(
                "to",
                "X",
                "last value of the locus, default 1 for an order, else the slider's upper end",
            ),
            Flag::value("steps", "N", "values in the locus, [2, 1000], default 19"),
        ],
        run: frequency::modes_json,
    },
    Command {
        name: "validate",
        summary: "CSV of the 3-DOF benchmark, numerical and exact (the paper's Fig. 8)",
        details: "Columns t_s,x1_m,x2_m,x3_m,x1_exact_m,x2_exact_m,x3_exact_m; the largest error on stderr.",
        operand: None,
        model_flags: false,
        flags: &[
            Flag::value("t-end", "S", "end time, (0, 600] s, default 50"),
            Flag::value("dt", "S", "time step, (0, 0.5] s, default 0.01"),
        ],
        run: studies::validate_csv,
    },
    Command {
        name: "comfort",
        summary: "JSON: maximum running a_v, overall RMS, interval (paper eq. 31)",
        details:
            "--iso gives ISO 2631-1 instead: weighted RMS, MTVV, VDV, crest factor per axis,\n\
                  the overall total and the comfort scale's verdict.",
        operand: None,
        model_flags: true,
        flags: &[
            Flag::value("from", "S", "start of the interval, s, default 0"),
            Flag::value("to", "S", "end of the interval, s, default t-end"),
            Flag::switch("iso", "ISO 2631-1 weighted evaluation instead"),
            DAMPER,
            MATCH_HZ,
            MATCH,
            FIT_BAND,
            WEIGHT,
        ],
        run: comfort::comfort_json,
    },
    Command {
        name: "hysteresis",
        summary: "CSV y_m,force_n of one steady fractional Kelvin loop; its energy on stderr",
        details: "",
        operand: None,
        model_flags: false,
        flags: &[
            Flag::required("k", "N/M", "stiffness, [0, 1e9] N/m"),
            Flag::required("c", "C", "fractional damping, [0, 1e9] N·s^α/m"),
            Flag::required("order", "X", "fractional order, (0, 1]"),
            Flag::required("freq-hz", "HZ", "excitation frequency, (0, 1e4] Hz"),
            Flag::required("amplitude", "M", "displacement amplitude, (0, 1e3] m"),
            Flag::switch("json", "the loop and its energies as JSON instead"),
        ],
        run: hysteresis::hysteresis_csv,
    },
    Command {
        name: "load",
        summary: "CSV of the ride against payload: this car, its viscous equivalent, integer order",
        details: "Columns payload_kg,bounce_zeta,bounce_fn_hz,pitch_zeta,pitch_fn_hz,bounce_peak,\n\
                  bump_overshoot,model; model is fractional (the car as given), viscous-equivalent\n\
                  (matched unloaded at the bounce natural frequency, then loaded the same way) or\n\
                  integer-order (alpha = 1, the same h). bounce_peak: the peak of |zc/z01| near the\n\
                  bounce; bump_overshoot: max |zc| over the bump (--bump-height, --bump-length) per\n\
                  unit of its height. The payload sits at --payload-position. A one-line verdict on\n\
                  stderr.",
        operand: None,
        model_flags: true,
        flags: &[
            Flag::value(
                "payload",
                "FROM:TO:N",
                "N payloads from FROM to TO kg, default 0:400:17 (replaces --payload's value)",
            ),
            Flag::value(
                "damper",
                "fractional|viscous-equivalent|integer-order",
                "only this model's rows (default all three)",
            ),
        ],
        run: load::load_csv,
    },
    Command {
        name: "sdof",
        summary: "CSV t_s,x_m: a mass on k + h s^nu after a unit step of its base",
        details: "The CRONE idea in its pure form: with k = 0 the roots lie at the angle pi/(2-nu)\n\
                  for every mass and the response is 1 - E_{2-nu}(-(h/M) t^(2-nu)). The root's zeta,\n\
                  the unit frequency (h/M)^(1/(2-nu)) and the corner (k/h)^(1/nu) on stderr.",
        operand: None,
        model_flags: false,
        flags: &[
            Flag::required("mass", "KG", "the mass M, (0, 1e6] kg"),
            Flag::required("k", "N/M", "the spring, [0, 1e9] N/m"),
            Flag::required("h", "H", "the coefficient of h s^nu, (0, 1e9] N·s^nu/m"),
            Flag::required("order", "NU", "the order nu, (0, 1]"),
            Flag::required("t-end", "S", "the end of the response, (0, 1e6] s"),
            Flag::value("dt", "S", "the sampling interval, (0, t-end] s, default t-end/1000"),
        ],
        run: load::sdof_csv,
    },
    Command {
        name: "fit",
        summary: "JSON: element models fitted to measured data, each with standard errors, AIC, BIC",
        details: "A file is a table f_hz,storage_n_per_m,loss_n_per_m (or f_hz,magnitude_n_per_m,\n\
                  loss_angle_deg) or rig records t_s,x_m,f_n[,test] of harmonic tests (each\n\
                  test's frequency found from x_m, its first periods dropped). Keys: data, fits\n\
                  [{model, params, std_errors, relative_rms_residual, aic, bic}], best (the\n\
                  simplest model within 2 of the lowest AIC); with --as also car (the fitted\n\
                  Kelvin element as model flags). The car has one α for both suspensions and\n\
                  one β for both tires: suspensions and tires take two files (front, rear),\n\
                  fitted with one order, and give sets. Example: fracride-cli response\n\
                  $(fracride-cli fit --data F.csv --data R.csv --as suspensions --flags).",
        operand: None,
        model_flags: false,
        flags: &[
            Flag::repeated("data", "FILE", "a measurement (CSV); give it once per file"),
            Flag::value("model", "kelvin|viscous|zener|all", "the models to fit, default all"),
            Flag::value(
                "as",
                "POSITION",
                "also the fitted Kelvin element for front-suspension, rear-suspension, \
                 suspensions, front-tire, rear-tire or tires",
            ),
            Flag::switch("flags", "with --as, print only the model flags (--k2 … --h2 … --alpha …)"),
        ],
        run: fit::fit_json,
    },
    Command {
        name: "bench",
        summary: "JSON: median wall time of a full recompute and of its parts, and of three maps",
        details: "recompute_alpha_sweep_median_ms: recomputes through the app's alpha sweep\n\
                  (0.5, 0.3, 0.5, 0.7, 1 in turn), as while a slider moves with it shown;\n\
                  map_steady_128x128_median_ms: the default zc-amplitude map (speed × wavelength);\n\
                  map_random_32x32_median_ms: awz-rms over alpha × h2 on a class C road; one thread;\n\
                  map_random_light_32x32_median_ms: the same over alpha 0.05–1 × h2=h4 100–2000,\n\
                  whose lightly damped corner the quadrature resolves;\n\
                  load_sweep_17_median_ms: the Payload view's sweep, 0–400 kg in 17 payloads for\n\
                  the car, its viscous equivalent and the integer-order car;\n\
                  fit_three_models_50_median_ms: the three models fitted to a 50-frequency table\n\
                  (read from CSV text); fit_rig_10000_rows_median_ms: a rig record of 10 010 rows\n\
                  (10 tests) read, reduced and fitted with the three models.",
        operand: None,
        model_flags: true,
        flags: &[Flag::value(
            "runs",
            "N",
            "recomputes to time, [1, 10000], default 50",
        )],
        run: bench::bench_json,
    },
    Command {
        name: "digest",
        summary: "JSON: sums of squares of every channel of a full recompute, to compare builds",
        details: "",
        operand: None,
        model_flags: true,
        flags: &[],
        run: bench::digest_json,
    },
    Command {
        name: "equivalent",
        summary: "JSON: the viscous car matching the fractional one, and the two compared",
        details: "elements: k_eq_n_per_m and c_eq_ns_per_m of front-suspension, rear-suspension,\n\
                  front-tire, rear-tire; metrics: steady amplitudes, the bounce FRF peak, max a_v,\n\
                  the ISO total and random-road RMS of both cars.",
        operand: None,
        model_flags: true,
        flags: &[MATCH_HZ, MATCH, FIT_BAND, WEIGHT],
        run: equivalent::equivalent_json,
    },
    Command {
        name: "map",
        summary: "CSV KEYX,KEYY,METRIC: one metric over a grid of two parameters, x outer",
        details:
            "Exact values, no time grid: the steady state on the sinusoid (--road sine, the\n\
                  default) or the stationary RMS on the random road (--road random --road-class C).\n\
                  A pixel whose parameters leave their range has an empty value and a note on\n\
                  stderr. Defaults: --x speed-kmh:20:150:128 --y wavelength:0.5:20:128\n\
                  --metric zc-amplitude. KEY may tie parameters to one value: h2=h4. Comment\n\
                  lines (#) before and after the rows name the run and the shard and end with\n\
                  a checksum (read with pandas' comment='#'); see docs/batch.md.",
        operand: None,
        model_flags: true,
        flags: &[
            Flag::value("x", "KEY:FROM:TO:N", "the horizontal axis, N ≥ 2 values, ends included"),
            Flag::value("y", "KEY:FROM:TO:N", "the vertical axis"),
            Flag::value("metric", "METRIC", "what each pixel holds (see --list-metrics)"),
            Flag::switch("log-x", "space x evenly in log(value)"),
            Flag::switch("log-y", "space y evenly in log(value)"),
            Flag::value("threads", "N", "threads, [1, 256], default: every core"),
            Flag::value("shard", "I/N", "compute the rows I, I+N, I+2N, … only (merge joins them)"),
            Flag::value("out", "FILE", "write FILE (renamed into place when complete), not stdout"),
            Flag::switch("list-metrics", "every metric with its unit and road, instead"),
        ],
        run: explore::map_csv,
    },
    Command {
        name: "pareto",
        summary: "CSV of a design grid: design keys, objectives, pareto (1: non-dominated)",
        details:
            "Every objective is minimised; pareto is 1 for the designs no other design beats\n\
                  in every objective. Defaults: --design alpha:0.1:1:10 --design h2=h4:500:20000:10\n\
                  --design k2=k4:10000:60000:10 --objectives awz-rms,tire-load1-rms (these need\n\
                  --road random).",
        operand: None,
        model_flags: true,
        flags: &[
            Flag::repeated("design", "KEY:FROM:TO:N", "a design parameter, 1 to 3 of them, the first outermost"),
            Flag::value("objectives", "M1,M2[,M3]", "the metrics to minimise"),
            Flag::value("threads", "N", "threads, [1, 256], default: every core"),
            Flag::value("shard", "I/N", "compute the designs I, I+N, … only (merge joins them)"),
            Flag::value("out", "FILE", "write FILE (renamed into place when complete), not stdout"),
        ],
        run: explore::pareto_csv,
    },
    Command {
        name: "merge",
        summary: "the shards of one map or pareto run as one CSV, equal to the unsharded run",
        details: "The files may be given in any order; a pareto merge recomputes the pareto column\n\
                  over all designs. It refuses (exit 2, one line per problem) files of different\n\
                  runs, a shard given twice or missing, and a truncated or changed file.",
        operand: Some("FILE…"),
        model_flags: false,
        flags: &[
            Flag::value("out", "FILE", "write FILE (renamed into place when complete), not stdout"),
            Flag::switch("allow-partial", "merge without the missing shards: their rows empty"),
        ],
        run: merge::merge_csv,
    },
    Command {
        name: "study",
        summary: "CSV files of one of the paper's studies into --out DIR",
        details: "Time responses, a_v, spectra, FRF and maxima per study; `validation` and\n\
                  `hysteresis` write the benchmark and the Kelvin loops.",
        operand: Some("NAME"),
        model_flags: false,
        flags: &[
            Flag::value(
                "out",
                "DIR",
                "directory for the files, created if missing, default .",
            ),
            Flag::value(
                "rear-input",
                "paper|delayed",
                "the rear wheel's road input, default paper",
            ),
            Flag::switch("list", "name the studies instead"),
        ],
        run: studies::study_csv,
    },
    Command {
        name: "reproduce",
        summary: "Markdown table: each of the paper's claims against this model (REPRODUCTION.md)",
        details: "",
        operand: None,
        model_flags: false,
        flags: &[],
        run: studies::reproduce_markdown,
    },
    Command {
        name: "help",
        summary: "this text, or one command's flags (the same as COMMAND --help)",
        details: "",
        operand: Some("[COMMAND]"),
        model_flags: false,
        flags: &[],
        run: help::help_text,
    },
];

/// The command called `name`.
pub fn find(name: &str) -> Option<&'static Command> {
    COMMANDS.iter().find(|command| command.name == name)
}
