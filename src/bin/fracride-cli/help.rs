//! Usage text, written from the command table and the parameter table.

use crate::commands::{self, Command, COMMANDS};
use crate::error::CliError;
use crate::flags::{closest, Flags};
use fracride::{Params, CHOICES, PARAMS};
use std::io::Write;

const TITLE: &str =
    "fracride-cli: the fractional half car (Su, Xie & Li 2025) by inverse Laplace transform";

const EXIT_STATUS: &str = "\
EXIT STATUS
  0  success
  1  run-time failure: a computation failed or a file could not be written (one line on stderr)
  2  usage error: unknown command or flag, bad value, out-of-range parameter, missing argument
     (one line on stderr)
";

/// `fracride-cli --help`: every command with its summary and flags, the model flags and the
/// exit statuses.
pub fn general_usage() -> String {
    let mut text = format!(
        "{TITLE}\n\n\
         USAGE: fracride-cli COMMAND [FLAGS]\n\
         \x20      fracride-cli help COMMAND    (or COMMAND --help): one command's flags\n\
         \x20      fracride-cli --version\n\n\
         COMMANDS\n"
    );
    for command in COMMANDS {
        let name = match command.operand {
            Some(operand) => format!("{} {operand}", command.name),
            None => command.name.to_owned(),
        };
        text.push_str(&format!("  {name:<16} {}\n", command.summary));
        let synopsis: Vec<String> = command.flags.iter().map(|flag| flag.synopsis()).collect();
        if !synopsis.is_empty() {
            text.push_str(&format!("  {:<16} {}\n", "", synopsis.join(" ")));
        }
    }
    text.push_str("\nMODEL FLAGS (all optional; defaults: the paper's Table 1)\n");
    text.push_str(&model_flags());
    text.push('\n');
    text.push_str(EXIT_STATUS);
    text
}

/// `fracride-cli COMMAND --help`: the command's summary, details and every flag it accepts.
pub fn command_usage(command: &Command) -> String {
    let operand = command
        .operand
        .map(|operand| format!(" {operand}"))
        .unwrap_or_default();
    let mut text = format!(
        "fracride-cli {}: {}\n\nUSAGE: fracride-cli {}{operand} [FLAGS]\n",
        command.name, command.summary, command.name
    );
    if !command.details.is_empty() {
        text.push_str(&format!("\n{}\n", command.details));
    }
    if !command.flags.is_empty() {
        text.push_str("\nFLAGS\n");
        for flag in command.flags {
            let name = match flag.value {
                Some(value) => format!("--{} {value}", flag.name),
                None => format!("--{}", flag.name),
            };
            let required = if flag.required { " (required)" } else { "" };
            text.push_str(&format!("  {name:<24} {}{required}\n", flag.help));
        }
    }
    if command.model_flags {
        text.push_str("\nMODEL FLAGS (all optional; defaults: the paper's Table 1)\n");
        text.push_str(&model_flags());
    }
    text.push('\n');
    text.push_str(EXIT_STATUS);
    text
}

/// One line per row of the parameter table and of the choices.
fn model_flags() -> String {
    let mut text = String::new();
    for spec in PARAMS {
        let unit = if spec.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", spec.unit)
        };
        text.push_str(&format!(
            "  --{:<14} {} ({}), default {}{unit}, valid {}\n",
            spec.key, spec.label, spec.symbol, spec.default, spec.valid
        ));
    }
    for spec in CHOICES {
        let options: Vec<String> = spec
            .id
            .options()
            .iter()
            .map(|(key, label)| format!("{key} ({label})"))
            .collect();
        text.push_str(&format!(
            "  --{:<14} {}: {}; default {}\n",
            spec.key,
            spec.label,
            options.join(", "),
            Params::default().choice(spec.id)
        ));
    }
    text
}

/// The usage error for a command name not in the table, with the closest one if it is close.
pub fn unknown_command(name: &str) -> CliError {
    let hint = match closest(name, COMMANDS.iter().map(|command| command.name)) {
        Some(known) => format!("; did you mean '{known}'?"),
        None => String::new(),
    };
    CliError::usage(format!("unknown command '{name}'{hint} (see --help)"))
}

/// `help [COMMAND]`: the general usage, or one command's.
pub fn help_text(flags: &mut Flags, out: &mut dyn Write) -> Result<(), CliError> {
    let text = match flags.operand() {
        None => general_usage(),
        Some(name) => command_usage(commands::find(name).ok_or_else(|| unknown_command(name))?),
    };
    write!(out, "{text}")?;
    Ok(())
}
