//! The `cogsis-sim` command line: run the paper's experiments, write preset configurations.
//!
//! Bad input (an unknown experiment, a bad number, an unreadable configuration, an unwritable
//! output folder) prints one line on stderr and exits with code 2; nothing is written then.

use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use clap::{Parser, Subcommand, ValueEnum};
use cogsis_sim::config::{Config, Setup};
use cogsis_sim::experiment::{self, ControllerKind, Experiment, Options, Outcome, SimError};
use cogsis_sim::{output, report};

/// Simulate CogSis (Stovold, O'Keefe & Timmis 2022): a robot balancing charge and
/// temperature with a flocking decision maker (CDM) or with fixed thresholds.
#[derive(Debug, Parser)]
#[command(name = "cogsis-sim", version)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run one of the paper's experiments and write its results.
    ///
    /// Writes summary.json, survival.csv (training.csv for training), boxplot.svg,
    /// trace.svg and timeline.svg into the output folder, and prints a table.
    Experiment {
        /// Which experiment: training (online learning in the homeostasis arena),
        /// homeostasis or conflict (CDM arm vs threshold arm), traversal (time to reach
        /// each lamp from the other).
        #[arg(value_enum)]
        experiment: ExperimentArg,
        /// Replicates per arm [default: 25 homeostasis, 26 conflict, 10 training, 50
        /// traversal].
        #[arg(long, short = 'n', value_name = "N")]
        replicates: Option<usize>,
        /// Experiment seed; replicate i runs with a seed derived from it, the same in both
        /// arms.
        #[arg(long, short = 's', value_name = "S", default_value_t = 1)]
        seed: u64,
        /// Output folder [default: results/<experiment>].
        #[arg(long, short = 'o', value_name = "DIR")]
        out: Option<PathBuf>,
        /// Configuration file (JSON, as written by `cogsis-sim preset`) instead of the
        /// experiment's preset.
        #[arg(long, short = 'c', value_name = "FILE")]
        config: Option<PathBuf>,
        /// Worker threads [default: all cores]. Results do not depend on it.
        #[arg(long, short = 'j', value_name = "J")]
        jobs: Option<usize>,
        /// Controller: cogsis (cogsis-control's CogsisController, the crates under test) or
        /// reference (the simulator's own transcription of the published simulation's loop,
        /// an independent implementation for comparison).
        #[arg(long, value_enum, value_name = "C", default_value = "cogsis")]
        controller: ControllerArg,
    },
    /// Write a preset configuration (the paper's setup, every parameter) to a JSON file, to
    /// edit and pass back with `experiment --config`.
    Preset {
        /// Which setup.
        #[arg(value_enum)]
        setup: SetupArg,
        /// File to write.
        #[arg(long, short = 'o', value_name = "FILE")]
        out: PathBuf,
    },
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum ExperimentArg {
    Training,
    Homeostasis,
    Conflict,
    Traversal,
}

impl From<ExperimentArg> for Experiment {
    fn from(e: ExperimentArg) -> Self {
        match e {
            ExperimentArg::Training => Experiment::Training,
            ExperimentArg::Homeostasis => Experiment::Homeostasis,
            ExperimentArg::Conflict => Experiment::Conflict,
            ExperimentArg::Traversal => Experiment::Traversal,
        }
    }
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum ControllerArg {
    Cogsis,
    Reference,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum SetupArg {
    Homeostasis,
    Conflict,
}

fn fail(message: impl std::fmt::Display) -> ExitCode {
    let line = message.to_string();
    let line = line.lines().next().unwrap_or("error").trim();
    let line = line.strip_prefix("error: ").unwrap_or(line);
    eprintln!("cogsis-sim: error: {line}");
    ExitCode::from(2)
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            use clap::error::{ContextKind, ContextValue};
            return match e.kind() {
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                    let _ = e.print();
                    ExitCode::SUCCESS
                }
                ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                    fail("a command is required: experiment or preset (see cogsis-sim --help)")
                }
                _ => {
                    // clap's message up to its first blank line, folded into one line.
                    let rendered = e.render().to_string();
                    let mut line = rendered
                        .lines()
                        .take_while(|l| !l.trim().is_empty())
                        .map(str::trim)
                        .collect::<Vec<_>>()
                        .join(" ");
                    if line.is_empty() {
                        line = "invalid arguments".into();
                    }
                    if let Some(ContextValue::Strings(valid)) = e.get(ContextKind::ValidValue)
                        && !valid.is_empty()
                        && !line.contains("possible values")
                    {
                        line = format!("{line} (expected one of: {})", valid.join(", "));
                    }
                    fail(format!("{line}; see --help"))
                }
            };
        }
    };
    match cli.command {
        Command::Preset { setup, out } => {
            let setup = match setup {
                SetupArg::Homeostasis => Setup::Homeostasis,
                SetupArg::Conflict => Setup::Conflict,
            };
            let text = match Config::preset(setup).to_json() {
                Ok(t) => t + "\n",
                Err(e) => return fail(e),
            };
            match output::write_file(&out, text.as_bytes()) {
                Ok(()) => {
                    let _ = writeln!(
                        std::io::stdout(),
                        "wrote the {} preset to {}",
                        setup.name(),
                        out.display()
                    );
                    ExitCode::SUCCESS
                }
                Err(e) => fail(e),
            }
        }
        Command::Experiment {
            experiment,
            replicates,
            seed,
            out,
            config,
            jobs,
            controller,
        } => match run(
            experiment.into(),
            replicates,
            seed,
            out,
            config,
            jobs,
            match controller {
                ControllerArg::Cogsis => ControllerKind::Cogsis,
                ControllerArg::Reference => ControllerKind::Reference,
            },
        ) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => fail(e),
        },
    }
}

fn run(
    experiment: Experiment,
    replicates: Option<usize>,
    seed: u64,
    out: Option<PathBuf>,
    config: Option<PathBuf>,
    jobs: Option<usize>,
    controller: ControllerKind,
) -> Result<(), SimError> {
    let config = config.map(|p| Config::load(&p)).transpose()?;
    let opts = Options {
        replicates: replicates.unwrap_or(experiment.default_replicates()),
        seed,
        jobs: jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get())),
        config,
        controller,
    };
    let dir = out.unwrap_or_else(|| PathBuf::from("results").join(experiment.name()));
    // Fail on an unusable output folder before spending time on the run.
    output::check_writable(&dir)?;
    let bar = if std::io::stderr().is_terminal() {
        let b = indicatif::ProgressBar::new(experiment::total_runs(experiment, &opts) as u64);
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{prefix} [{bar:30}] {pos}/{len} runs ({elapsed})",
        ) {
            b.set_style(style.progress_chars("=> "));
        }
        b.set_prefix(experiment.name());
        Some(b)
    } else {
        None
    };
    let started = Instant::now();
    let outcome: Outcome = experiment::run_experiment(experiment, &opts, &|| {
        if let Some(b) = &bar {
            b.inc(1);
        }
    })?;
    let elapsed = started.elapsed();
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let files = output::render(&outcome)?;
    output::write_all(&dir, &files)?;
    let names: Vec<&str> = files.iter().map(|f| f.name.as_str()).collect();
    // A closed stdout (`| head`) is not an error worth a panic: the files are written.
    let mut stdout = std::io::stdout().lock();
    let _ = write!(
        stdout,
        "{}",
        report::table(&outcome, elapsed, opts.jobs, opts.controller.name())
    );
    let _ = writeln!(stdout, "wrote {} into {}", names.join(", "), dir.display());
    Ok(())
}
