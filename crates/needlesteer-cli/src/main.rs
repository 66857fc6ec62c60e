//! `needlesteer`: the command-line interface. See `needlesteer --help` and README.md.
// The arguments' doc comments are the `--help` text, where brackets are literal
// (`[default: …]`, scene-file tables such as `[controller]`) and `<…>` a placeholder.
#![allow(rustdoc::broken_intra_doc_links, rustdoc::invalid_html_tags)]

mod args;
mod bench;
mod experiment;
mod progress;
mod steer;
mod study;
mod tissue;
mod view;

use args::{Cli, Command};
use clap::Parser;
use std::process::ExitCode;

/// A problem with the user's input: reported on one line, exit code 2.
#[derive(Debug)]
pub struct InputError(pub String);

impl std::fmt::Display for InputError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for InputError {}

/// `v` for a message: plain decimals for ordinary magnitudes, scientific notation
/// (`1e300`) for huge and tiny ones, so that an error line stays one short line.
pub fn show(v: f64) -> String {
    let m = v.abs();
    if m != 0.0 && m.is_finite() && !(1e-4..1e15).contains(&m) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Shorthand for an [`InputError`] wrapped in `anyhow`.
#[macro_export]
macro_rules! input_error {
    ($($arg:tt)*) => { anyhow::Error::new($crate::InputError(format!($($arg)*))) };
}

/// `println!` that ends the program quietly (exit code 0) when the reader of stdout has
/// gone away (`needlesteer ... | head`), instead of panicking on the broken pipe.
#[macro_export]
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        if let Err(e) = writeln!(std::io::stdout(), $($arg)*) {
            if e.kind() == std::io::ErrorKind::BrokenPipe {
                std::process::exit(0);
            }
            panic!("failed writing to stdout: {e}");
        }
    }};
}

/// The one place errors become exit codes: 2 for the user's input (an [`InputError`], or
/// a library error its type calls input: a scenario, scene, shard or parameter), 1 for
/// anything else.
fn exit_code(e: &anyhow::Error) -> u8 {
    let input = e.downcast_ref::<InputError>().is_some()
        || e.downcast_ref::<needlesteer_experiments::ExperimentError>()
            .is_some_and(|e| e.is_input())
        || e.downcast_ref::<needlesteer_sim::SimError>()
            .is_some_and(|e| e.is_input())
        || e.downcast_ref::<needlesteer_fem::FemError>()
            .is_some_and(|e| e.is_input())
        || e.downcast_ref::<needlesteer_control::ControlError>()
            .is_some_and(|e| e.is_input())
        || e.downcast_ref::<needlesteer_math::MathError>().is_some()
        || e.downcast_ref::<needlesteer_math::InvalidValue>().is_some();
    if input {
        2
    } else {
        1
    }
}

/// The command of clap's usage line in `text` (`Usage: needlesteer experiment fig9
/// [OPTIONS]` gives `needlesteer experiment fig9`).
fn usage_command(text: &str) -> Option<String> {
    let usage = text
        .lines()
        .find_map(|l| l.trim().strip_prefix("Usage: "))?;
    let words: Vec<&str> = usage
        .split_whitespace()
        .take_while(|w| !w.starts_with(['[', '<', '-']))
        .collect();
    (!words.is_empty()).then(|| words.join(" "))
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(
                e.kind(),
                ErrorKind::DisplayHelp
                    | ErrorKind::DisplayVersion
                    | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
            ) {
                let _ = e.print();
                return if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                    ExitCode::from(2)
                } else {
                    ExitCode::SUCCESS
                };
            }
            // One line: clap's first line, without the usage block; a flag the command
            // does not take also names the command.
            let text = e.render().to_string();
            let line = text.lines().next().unwrap_or("error: invalid arguments");
            match usage_command(&text) {
                Some(cmd) if e.kind() == ErrorKind::UnknownArgument => {
                    eprintln!("{line} for `{cmd}` (see `{cmd} --help`)")
                }
                _ => eprintln!("{line}"),
            }
            return ExitCode::from(2);
        }
    };
    // Ctrl-C: long runs stop between units of work and write no result that looks
    // complete (`needlesteer_experiments::interrupt`); a second Ctrl-C ends at once.
    let _ = ctrlc::set_handler(|| {
        if needlesteer_experiments::interrupt::requested() {
            std::process::exit(130);
        }
        needlesteer_experiments::interrupt::request();
    });
    let result = match cli.command {
        Command::Demo(a) => steer::demo(&a),
        Command::Helix(a) => steer::helix(&a),
        Command::Steer(a) => steer::steer(&a),
        Command::Bench(a) => bench::bench(&a),
        Command::Experiment(a) => experiment::experiment(&a),
        Command::Reproduce(a) => study::reproduce(&a),
        Command::Run(a) => study::run(&a),
        Command::Merge(a) => study::merge(&a),
        Command::Tissue(a) => tissue::tissue(&a),
        Command::CalibrateNeedle(a) => tissue::calibrate(&a),
        Command::View(a) => view::view(&a),
    };
    let result = result.and_then(|()| {
        // A run that finished its work regardless (such as a trial ended `interrupted`)
        // still reports the interrupt.
        needlesteer_experiments::interrupt::check().map_err(anyhow::Error::new)
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e)
            if matches!(
                e.downcast_ref::<needlesteer_experiments::ExperimentError>(),
                Some(needlesteer_experiments::ExperimentError::Interrupted)
            ) =>
        {
            eprintln!("needlesteer: interrupted; no result was written for the unfinished work");
            ExitCode::from(130)
        }
        Err(e) => {
            // The outermost message: library errors already state their cause.
            let msg = format!("{e}").replace('\n', " ");
            eprintln!("error: {msg}");
            ExitCode::from(exit_code(&e))
        }
    }
}
