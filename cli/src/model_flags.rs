//! The model flags: one `--KEY VALUE` per row of the parameter table (`fracride::PARAMS`) and
//! of the choices (`fracride::CHOICES`), declared to clap by walking those tables, so that the
//! CLI, the app and the URL state accept the same names and ranges.
//!
//! clap only collects the values as text; they are read and checked here and by the library's
//! validation, so that a bad value gets one line naming the flag and its valid range.

use crate::error::CliError;
use clap::{Arg, ArgAction, ArgMatches, Args, Command, FromArgMatches};
use fracride::{ParamId, Params, ValidParams, CHOICES, PARAMS};

/// The help heading of the model flags.
pub const HEADING: &str = "MODEL FLAGS (all optional; defaults: the paper's Table 1)";

/// The model flags a command was given, as text, in the order of the tables.
#[derive(Debug, Clone, Default)]
pub struct ModelFlags {
    /// `(key, value)` of every model flag given.
    given: Vec<(&'static str, String)>,
}

/// Every key of the parameter table, then every key of the choices.
fn keys() -> impl Iterator<Item = &'static str> {
    PARAMS
        .iter()
        .map(|spec| spec.key)
        .chain(CHOICES.iter().map(|spec| spec.key))
}

/// `label (symbol), default D unit, valid range` of a number; `label: options; default` of a
/// choice: one help line per flag.
fn help_lines() -> impl Iterator<Item = (&'static str, &'static str, String)> {
    let numbers = PARAMS.iter().map(|spec| {
        let unit = if spec.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", spec.unit)
        };
        let help = format!(
            "{} ({}), default {}{unit}, valid {}",
            spec.label, spec.symbol, spec.default, spec.valid
        );
        (spec.key, "X", help)
    });
    let choices = CHOICES.iter().map(|spec| {
        let options: Vec<String> = spec
            .id
            .options()
            .iter()
            .map(|(key, label)| format!("{key} ({label})"))
            .collect();
        let help = format!(
            "{}: {}; default {}",
            spec.label,
            options.join(", "),
            Params::default().choice(spec.id)
        );
        (spec.key, "NAME", help)
    });
    numbers.chain(choices)
}

/// The model flags as a text block, for the general help (where no command's flags are
/// listed): one line per row of the tables.
pub fn model_flags_text() -> String {
    help_lines()
        .map(|(key, _, help)| format!("  --{key:<14} {help}\n"))
        .collect()
}

impl Args for ModelFlags {
    fn augment_args(command: Command) -> Command {
        help_lines().fold(command, |command, (key, value_name, help)| {
            command.arg(
                Arg::new(key)
                    .long(key)
                    .value_name(value_name)
                    .help(help)
                    .help_heading(HEADING)
                    .action(ArgAction::Set),
            )
        })
    }

    fn augment_args_for_update(command: Command) -> Command {
        Self::augment_args(command)
    }
}

impl FromArgMatches for ModelFlags {
    fn from_arg_matches(matches: &ArgMatches) -> Result<Self, clap::Error> {
        let mut flags = Self::default();
        flags.update_from_arg_matches(matches)?;
        Ok(flags)
    }

    fn update_from_arg_matches(&mut self, matches: &ArgMatches) -> Result<(), clap::Error> {
        for key in keys() {
            if let Some(value) = matches.get_one::<String>(key) {
                self.given.retain(|(given, _)| *given != key);
                self.given.push((key, value.clone()));
            }
        }
        Ok(())
    }
}

impl ModelFlags {
    /// The text given for the flag of `id`, removed from the model flags: `load` reads its
    /// `--payload` as the payloads of its sweep, not as one payload.
    pub fn take(&mut self, id: ParamId) -> Option<String> {
        let key = id.spec().key;
        let index = self.given.iter().position(|(given, _)| *given == key)?;
        Some(self.given.remove(index).1)
    }

    /// The text given for the flag `key`, if any.
    fn text(&self, key: &str) -> Option<&str> {
        self.given
            .iter()
            .find(|(given, _)| *given == key)
            .map(|(_, value)| value.as_str())
    }

    /// The parameters, checked once, for every command that solves.
    pub fn validated(&self) -> Result<ValidParams, CliError> {
        Ok(self.unvalidated()?.validate()?)
    }

    /// The parameters without the checks, for commands that fix a choice first or check the
    /// ranges only. A value that is not a number, or not one of a choice's options, is refused
    /// here, the first in the order of the tables.
    pub fn unvalidated(&self) -> Result<Params, CliError> {
        let mut params = Params::default();
        for spec in PARAMS {
            if let Some(text) = self.text(spec.key) {
                let value = text.trim().parse::<f64>().map_err(|_| {
                    CliError::usage(format!(
                        "--{} = '{text}' is not a number; valid range {} {}",
                        spec.key, spec.valid, spec.unit
                    ))
                })?;
                params.set(spec.id, value);
            }
        }
        for spec in CHOICES {
            if let Some(name) = self.text(spec.key) {
                if !params.set_choice(spec.id, name) {
                    let valid: Vec<&str> = spec.id.options().iter().map(|(key, _)| *key).collect();
                    return Err(CliError::usage(format!(
                        "--{} = '{name}' is not a valid {} (valid: {})",
                        spec.key,
                        spec.label,
                        valid.join(", ")
                    )));
                }
            }
        }
        Ok(params)
    }
}
