//! Parsing a command's arguments against its row of the command table.
//!
//! Every model flag comes from the parameter table (`fracride::PARAMS`) and the choices
//! (`fracride::CHOICES`), so the CLI, the app and the URL state accept the same names and
//! ranges.

use crate::commands::Command;
use crate::error::CliError;
use fracride::{Params, ValidParams, CHOICES, PARAMS};
use std::collections::{BTreeMap, BTreeSet};

/// A command's parsed arguments: its operand, `--name value` / `--name=value` pairs and
/// switches, each checked against the command's flags.
pub struct Flags {
    command: &'static Command,
    operands: Vec<String>,
    values: BTreeMap<String, Vec<String>>,
    switches: BTreeSet<String>,
}

impl Flags {
    /// Parses `args` (everything after the command's name), refusing flags the command does not
    /// know before anything is computed.
    pub fn parse(command: &'static Command, args: &[String]) -> Result<Self, CliError> {
        let mut flags = Self {
            command,
            operands: Vec::new(),
            values: BTreeMap::new(),
            switches: BTreeSet::new(),
        };
        let mut iter = args.iter();
        while let Some(arg) = iter.next() {
            let Some(flag) = arg.strip_prefix("--") else {
                // `NAME` takes one operand, `FILE…` any number.
                let takes_more = match command.operand {
                    Some(operand) => operand.ends_with('…') || flags.operands.is_empty(),
                    None => false,
                };
                if takes_more {
                    flags.operands.push(arg.clone());
                    continue;
                }
                return Err(CliError::usage(format!(
                    "unexpected argument '{arg}'; flags start with --"
                )));
            };
            let (name, inline_value) = match flag.split_once('=') {
                Some((name, value)) => (name, Some(value)),
                None => (flag, None),
            };
            let takes_value = flags
                .takes_value(name)
                .ok_or_else(|| flags.unknown_flag(name))?;
            if !takes_value {
                if inline_value.is_some() {
                    return Err(CliError::usage(format!("--{name} takes no value")));
                }
                if !flags.switches.insert(name.to_owned()) {
                    return Err(CliError::usage(format!("--{name} is given twice")));
                }
                continue;
            }
            let value = match inline_value {
                Some(value) => value.to_owned(),
                None => iter
                    .next()
                    .ok_or_else(|| CliError::usage(format!("--{name} needs a value")))?
                    .clone(),
            };
            let repeatable = flags.is_repeatable(name);
            let given = flags.values.entry(name.to_owned()).or_default();
            if !given.is_empty() && !repeatable {
                return Err(CliError::usage(format!("--{name} is given twice")));
            }
            given.push(value);
        }
        Ok(flags)
    }

    /// `Some(true)` for a flag with a value, `Some(false)` for a switch, `None` for a flag the
    /// command does not know.
    fn takes_value(&self, name: &str) -> Option<bool> {
        if let Some(flag) = self.command.flags.iter().find(|flag| flag.name == name) {
            return Some(flag.value.is_some());
        }
        let is_model_flag = PARAMS.iter().any(|spec| spec.key == name)
            || CHOICES.iter().any(|spec| spec.key == name);
        (self.command.model_flags && is_model_flag).then_some(true)
    }

    /// Whether the command's flag `name` may be given more than once.
    fn is_repeatable(&self, name: &str) -> bool {
        self.command
            .flags
            .iter()
            .any(|flag| flag.name == name && flag.repeatable)
    }

    /// The error for an unknown flag, with the closest known one when there is a close one.
    fn unknown_flag(&self, name: &str) -> CliError {
        let own = self.command.flags.iter().map(|flag| flag.name);
        let model = PARAMS
            .iter()
            .map(|spec| spec.key)
            .chain(CHOICES.iter().map(|spec| spec.key))
            .filter(|_| self.command.model_flags);
        let hint = match closest(name, own.chain(model).chain(["help"])) {
            Some(known) => format!("; did you mean --{known}?"),
            None => String::new(),
        };
        let command = self.command.name;
        CliError::usage(format!(
            "unknown flag --{name} for {command}{hint} (see fracride-cli {command} --help)"
        ))
    }

    /// The positional argument (`study NAME`), if given.
    pub fn operand(&self) -> Option<&str> {
        self.operands.first().map(String::as_str)
    }

    /// Every positional argument (`merge FILE…`).
    pub fn operands(&self) -> &[String] {
        &self.operands
    }

    /// Takes every value of a repeatable flag, in the order given.
    pub fn take_all(&mut self, name: &str) -> Vec<String> {
        self.values.remove(name).unwrap_or_default()
    }

    /// Whether the switch `--name` was given.
    pub fn switch(&self, name: &str) -> bool {
        self.switches.contains(name)
    }

    /// Moves the value of `--alias` to `--name`, for a short spelling of a model flag.
    pub fn alias(&mut self, alias: &str, name: &str) -> Result<(), CliError> {
        if let Some(value) = self.values.remove(alias) {
            if self.values.insert(name.to_owned(), value).is_some() {
                return Err(CliError::usage(format!(
                    "--{alias} and --{name} are the same flag; give one"
                )));
            }
        }
        Ok(())
    }

    /// Takes the text of a flag.
    pub fn take_text(&mut self, name: &str) -> Option<String> {
        self.values
            .remove(name)
            .and_then(|values| values.into_iter().next())
    }

    /// Takes a numeric flag, naming the flag and its range on a parse error.
    pub fn take_number(&mut self, name: &str, range: &str) -> Result<Option<f64>, CliError> {
        match self.take_text(name) {
            None => Ok(None),
            Some(text) => text.trim().parse::<f64>().map(Some).map_err(|_| {
                CliError::usage(format!(
                    "--{name} = '{text}' is not a number; valid range {range}"
                ))
            }),
        }
    }

    /// Takes a numeric flag the command cannot do without, naming it and its range when it is
    /// missing or not a number.
    pub fn take_required(&mut self, name: &str, range: &str) -> Result<f64, CliError> {
        self.take_number(name, range)?
            .ok_or_else(|| CliError::usage(format!("--{name} is required; valid range {range}")))
    }

    /// Takes a whole-number flag, naming the flag and its range on a parse error.
    pub fn take_count(&mut self, name: &str, range: &str) -> Result<Option<usize>, CliError> {
        match self.take_text(name) {
            None => Ok(None),
            Some(text) => text.trim().parse::<usize>().map(Some).map_err(|_| {
                CliError::usage(format!(
                    "--{name} = '{text}' is not a whole number; valid range {range}"
                ))
            }),
        }
    }

    /// Reads the model flags (every row of the parameter table and of the choices) and
    /// checks them, once, for every command that solves.
    pub fn take_params(&mut self) -> Result<ValidParams, CliError> {
        Ok(self.take_unvalidated_params()?.validate()?)
    }

    /// Reads the model flags without validating, for commands that fix a choice first.
    pub fn take_unvalidated_params(&mut self) -> Result<Params, CliError> {
        let mut params = Params::default();
        for spec in PARAMS {
            let range = format!("{} {}", spec.valid, spec.unit);
            if let Some(value) = self.take_number(spec.key, &range)? {
                params.set(spec.id, value);
            }
        }
        for spec in CHOICES {
            if let Some(name) = self.take_text(spec.key) {
                if !params.set_choice(spec.id, &name) {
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

/// The candidate nearest to `typed` by edit distance, if it is close enough to be a typo: one
/// edit for names of up to three letters (where two edits reach almost any other short name),
/// two for longer ones.
pub fn closest<'a>(typed: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let limit = if typed.chars().count() <= 3 { 1 } else { 2 };
    candidates
        .into_iter()
        .map(|candidate| (edit_distance(typed, candidate), candidate))
        .filter(|(distance, _)| *distance <= limit)
        .min_by_key(|(distance, _)| *distance)
        .map(|(_, candidate)| candidate)
}

/// Insertions, deletions, substitutions and swaps of neighbours that turn `a` into `b` (the
/// optimal string alignment distance: "alpah" is one edit from "alpha").
fn edit_distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    // rows[i][j]: the distance between the first i characters of a and the first j of b.
    let mut rows = vec![vec![0; b.len() + 1]; a.len() + 1];
    for (i, row) in rows.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, cell) in rows[0].iter_mut().enumerate() {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let substitution = usize::from(a[i - 1] != b[j - 1]);
            let mut best = (rows[i - 1][j] + 1)
                .min(rows[i][j - 1] + 1)
                .min(rows[i - 1][j - 1] + substitution);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(rows[i - 2][j - 2] + 1);
            }
            rows[i][j] = best;
        }
    }
    rows[a.len()][b.len()]
}
