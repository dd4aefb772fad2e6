//! The `cogsis-sim` command line: run the paper's experiments, write preset configurations.
//!
//! Bad input (an unknown experiment, a bad number, an unreadable configuration, an unwritable
//! output folder) prints one line on stderr and exits with code 2; nothing is written then.
//! SIGINT, SIGTERM and SIGHUP end the program at once, except while it writes files: then
//! the writing stops at the next file, its temporary files are removed, and the program
//! ends by the signal (the previous results stay).

use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use clap::{Parser, Subcommand, ValueEnum};
use cogsis_sim::config::{Config, Setup};
use cogsis_sim::error::{SimError, SimErrorKind};
use cogsis_sim::experiments::{self, Experiment, Models, Options, Outcome};
use cogsis_sim::models::Arm;
use cogsis_sim::output::{self, table};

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
    /// trace.svg, timeline.svg and replay.html (a self-contained page that replays the
    /// first --replay-replicates replicates of each arm) into the output folder, and prints
    /// a table.
    Experiment {
        /// Which experiment: training (online learning, in the homeostasis arena unless
        /// --setup), homeostasis, conflict or triad (CDM arm vs threshold arm; triad: three
        /// needs, intended model), traversal (time to reach each lamp from the other),
        /// ablation (the published model with each mechanism switched off alone; needs
        /// --setup), faults (both arms under sensor faults of growing size, intended model),
        /// relocation (the charger moves; both arms never forgetting a stale association,
        /// and forgetting it under each of two rules), sharing (several untrained robots in one arena, with and without
        /// sharing their internal images).
        #[arg(value_enum)]
        experiment: ExperimentArg,
        /// Replicates per arm [default: 25 homeostasis and triad, 26 conflict, 10 training,
        /// 50 traversal, 200 ablation, 100 faults, relocation and sharing].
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
        /// Model of homeostasis and conflict: published (the authors' simulation,
        /// mechanism by mechanism), intended (the model as the paper describes it) or both,
        /// side by side.
        #[arg(long, value_enum, value_name = "M")]
        model: Option<ModelArg>,
        /// Setup of the ablation (homeostasis or conflict), or the preset training,
        /// traversal, faults, relocation and sharing start from (homeostasis, conflict or triad)
        /// [default: homeostasis].
        #[arg(long, value_enum, value_name = "SETUP")]
        setup: Option<SetupArg>,
        /// Arms of homeostasis, conflict and triad beside the paper's two (which always
        /// run): a comma-separated list of cdm, threshold, ensemble (flock and threshold,
        /// support-weighted), ensemble-majority, wta (motivation-based winner-take-all);
        /// intended model only. With more than two arms every pair gets p (Holm-corrected)
        /// and A.
        #[arg(long, value_enum, value_name = "ARMS", value_delimiter = ',')]
        arms: Vec<ArmArg>,
        /// Replicates per arm that replay.html replays (the first K; at most 10; a K above
        /// --replicates replays them all); 0 writes no replay.html. The ablation replays its row
        /// `none` (the published model as is).
        #[arg(long, value_name = "K", default_value_t = experiments::DEFAULT_REPLAYS)]
        replay_replicates: usize,
    },
    /// Write a preset configuration (the paper's setup, every parameter) to a JSON file, to
    /// edit and pass back with `experiment --config`.
    Preset {
        /// Which preset: the paper's homeostasis or conflict setup, the three-need triad,
        /// or the lab arena's (lab: homeostasis with spot lamps, lab-conflict: the conflict
        /// setup with one).
        #[arg(value_enum)]
        setup: PresetArg,
        /// File to write.
        #[arg(long, short = 'o', value_name = "FILE")]
        out: PathBuf,
    },
    /// Compare the CDM arm with the threshold arm over a grid of configurations.
    ///
    /// Every cell (one value of each --vary) runs the comparison with its own seeds and
    /// writes a row of sweep.csv (the varied values, both arms' medians and censored shares,
    /// p, A and its 95% interval) and an entry of sweep.json; a complete sweep over one
    /// field also draws line.svg, over two heatmap.svg. PATH names a field as the preset's
    /// JSON spells it: needs[1].zone_threshold, lamps[0].spread, robot.wall_turn,
    /// published.sensing, ...; or one the preset leaves out at its default, as a
    /// configuration file may set it: robot.forget_rule, robot.forget_after_ticks, ...
    Sweep {
        /// The preset every cell starts from.
        #[arg(
            long,
            value_enum,
            value_name = "SETUP",
            required_unless_present = "config"
        )]
        setup: Option<PresetArg>,
        /// Start from this configuration file instead (JSON, as `preset` writes it).
        #[arg(long, short = 'c', value_name = "FILE", conflicts_with = "setup")]
        config: Option<PathBuf>,
        /// The model every cell runs.
        #[arg(long, value_enum, value_name = "M", default_value = "intended")]
        model: SweepModelArg,
        /// A field to vary: PATH=LO:HI:STEPS (STEPS values from LO to HI inclusive) or
        /// PATH=a,b,c (listed values; names for a field of names). One gives a line, two a
        /// grid, more a table; the first is outermost in the cell order. +PATH=... moves
        /// with the --vary before it, value i with value i.
        #[arg(long, value_name = "PATH=VALUES", required = true)]
        vary: Vec<String>,
        /// A field fixed for every cell: PATH=VALUE.
        #[arg(long, value_name = "PATH=VALUE")]
        set: Vec<String>,
        /// Replicates per arm and cell.
        #[arg(long, short = 'n', value_name = "N", default_value_t = 200)]
        replicates: usize,
        /// Sweep seed; cell c's replicates run with seeds derived from it and c alone.
        #[arg(long, short = 's', value_name = "S", default_value_t = 1)]
        seed: u64,
        /// Output folder [default: results/sweep].
        #[arg(long, short = 'o', value_name = "DIR")]
        out: Option<PathBuf>,
        /// Worker threads [default: all cores]. Results do not depend on it.
        #[arg(long, short = 'j', value_name = "J")]
        jobs: Option<usize>,
        /// Run only shard K of N: the cells c with c mod N = K - 1 (join the shards' folders
        /// with `merge`).
        #[arg(long, value_name = "K/N")]
        shard: Option<String>,
        /// Also write replay.html for cell CELL (its index in sweep.csv): the cell's
        /// comparison run again with its first --replay-replicates replicates of each arm
        /// recorded (the same seeds, so the same runs as its row).
        #[arg(long, value_name = "CELL")]
        replay: Option<usize>,
        /// Replicates per arm the cell's replay.html replays (at most 10).
        #[arg(long, value_name = "K", default_value_t = experiments::DEFAULT_REPLAYS)]
        replay_replicates: usize,
    },
    /// Join the result folders of a sweep's shards into the whole sweep's outputs, the same
    /// bytes as the unsharded run writes.
    Merge {
        /// The shards' result folders (each holding a sweep.json).
        #[arg(value_name = "DIR", required = true)]
        dirs: Vec<PathBuf>,
        /// Output folder [default: results/sweep].
        #[arg(long, short = 'o', value_name = "DIR")]
        out: Option<PathBuf>,
    },
}

/// The presets `preset` writes and `sweep --setup` starts from.
#[derive(Debug, Clone, Copy, ValueEnum)]
enum PresetArg {
    Homeostasis,
    Conflict,
    Triad,
    Lab,
    LabConflict,
}

impl PresetArg {
    fn config(self) -> Config {
        match self {
            PresetArg::Homeostasis => Config::homeostasis(),
            PresetArg::Conflict => Config::conflict(),
            PresetArg::Triad => Config::triad(),
            PresetArg::Lab => Config::lab(),
            PresetArg::LabConflict => Config::lab_conflict(),
        }
    }

    fn name(self) -> &'static str {
        match self {
            PresetArg::Homeostasis => "homeostasis",
            PresetArg::Conflict => "conflict",
            PresetArg::Triad => "triad",
            PresetArg::Lab => "lab",
            PresetArg::LabConflict => "lab-conflict",
        }
    }
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum SweepModelArg {
    Intended,
    Published,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum ExperimentArg {
    Training,
    Homeostasis,
    Conflict,
    Triad,
    Traversal,
    Ablation,
    Faults,
    Relocation,
    Sharing,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum ArmArg {
    Cdm,
    Threshold,
    Ensemble,
    EnsembleMajority,
    Wta,
}

impl From<ArmArg> for Arm {
    fn from(a: ArmArg) -> Self {
        match a {
            ArmArg::Cdm => Arm::Cdm,
            ArmArg::Threshold => Arm::Threshold,
            ArmArg::Ensemble => Arm::Ensemble,
            ArmArg::EnsembleMajority => Arm::EnsembleMajority,
            ArmArg::Wta => Arm::Wta,
        }
    }
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum ModelArg {
    Published,
    Intended,
    Both,
}

#[derive(Debug, Clone, Copy, ValueEnum)]
enum SetupArg {
    Homeostasis,
    Conflict,
    Triad,
}

impl From<SetupArg> for Setup {
    fn from(s: SetupArg) -> Self {
        match s {
            SetupArg::Homeostasis => Setup::Homeostasis,
            SetupArg::Conflict => Setup::Conflict,
            SetupArg::Triad => Setup::Triad,
        }
    }
}

/// The experiment named on the command line, with the options only some experiments take,
/// and the preset `--setup` chose for training or traversal.
fn experiment_of(
    e: ExperimentArg,
    model: Option<ModelArg>,
    setup: Option<SetupArg>,
) -> Result<(Experiment, Models, Option<Setup>), String> {
    let (experiment, preset) = match (e, setup) {
        (ExperimentArg::Ablation, Some(SetupArg::Triad)) => {
            return Err(
                "the ablation runs the published model, which has the paper's two setups: --setup homeostasis or --setup conflict"
                    .into(),
            );
        }
        (ExperimentArg::Ablation, Some(s)) => (Experiment::Ablation(s.into()), None),
        (ExperimentArg::Ablation, None) => {
            return Err("ablation needs --setup homeostasis or --setup conflict".into());
        }
        (ExperimentArg::Training, s) => (Experiment::Training, s.map(Setup::from)),
        (ExperimentArg::Traversal, s) => (Experiment::Traversal, s.map(Setup::from)),
        (ExperimentArg::Faults, s) => (Experiment::Faults, s.map(Setup::from)),
        (ExperimentArg::Relocation, s) => (Experiment::Relocation, s.map(Setup::from)),
        (ExperimentArg::Sharing, s) => (Experiment::Sharing, s.map(Setup::from)),
        (_, Some(_)) => {
            return Err(
                "--setup goes with ablation, training, traversal, faults, relocation and sharing (homeostasis, conflict and triad name their setup)"
                    .into(),
            );
        }
        (ExperimentArg::Homeostasis, None) => (Experiment::Homeostasis, None),
        (ExperimentArg::Conflict, None) => (Experiment::Conflict, None),
        (ExperimentArg::Triad, None) => (Experiment::Triad, None),
    };
    let models = match (experiment, model) {
        (Experiment::Triad, Some(ModelArg::Published | ModelArg::Both)) => {
            return Err(
                "triad runs the intended model only (the published simulation has the paper's two setups)"
                    .into(),
            );
        }
        (Experiment::Homeostasis | Experiment::Conflict, m) => match m {
            Some(ModelArg::Published) => Models::Published,
            Some(ModelArg::Intended) => Models::Intended,
            Some(ModelArg::Both) | None => Models::Both,
        },
        (Experiment::Ablation(_), None | Some(ModelArg::Published)) => Models::Published,
        (Experiment::Ablation(_), Some(_)) => {
            return Err("the ablation runs the published model only (--model published)".into());
        }
        (_, None | Some(ModelArg::Intended)) => Models::Intended,
        (e, Some(_)) => {
            return Err(format!(
                "{} runs the intended model only (--model goes with homeostasis, conflict and ablation)",
                e.name()
            ));
        }
    };
    Ok((experiment, models, preset))
}

fn fail(message: impl std::fmt::Display) -> ExitCode {
    let line = message.to_string();
    let line = line.lines().next().unwrap_or("error").trim();
    let line = line.strip_prefix("error: ").unwrap_or(line);
    eprintln!("cogsis-sim: error: {line}");
    ExitCode::from(2)
}

/// Signals while the program writes files: SIGINT, SIGTERM and SIGHUP take their default
/// action (end the program) at once, except inside a [`Signals::defer`] section, where they
/// are only recorded; the section's writer asks [`Deferred::received`] between files, and
/// the signal's default action is taken when the section ends, after its temporary files
/// are gone.
mod signals {
    use std::sync::Arc;
    use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

    /// The installed handlers.
    #[derive(Debug)]
    pub(crate) struct Signals {
        /// Take the default action at once (outside a deferred section).
        now: Arc<AtomicBool>,
        /// The last signal received, 0 for none.
        got: Arc<AtomicUsize>,
    }

    impl Signals {
        /// Installs the handlers (once, at the start).
        pub(crate) fn install() -> Self {
            let now = Arc::new(AtomicBool::new(true));
            let got = Arc::new(AtomicUsize::new(0));
            #[cfg(unix)]
            for sig in [
                signal_hook::consts::SIGINT,
                signal_hook::consts::SIGTERM,
                signal_hook::consts::SIGHUP,
            ] {
                // Handlers run in the order registered: record, then end unless deferred.
                // A signal that cannot be hooked keeps its default action.
                if let Ok(value) = usize::try_from(sig) {
                    let _ = signal_hook::flag::register_usize(sig, Arc::clone(&got), value);
                    let _ = signal_hook::flag::register_conditional_default(sig, Arc::clone(&now));
                }
            }
            Signals { now, got }
        }

        /// Defers the signals until the returned guard is dropped.
        pub(crate) fn defer(&self) -> Deferred<'_> {
            self.now.store(false, Ordering::SeqCst);
            Deferred { signals: self }
        }
    }

    /// A section in which signals are recorded; dropping it takes a recorded signal's
    /// default action.
    #[derive(Debug)]
    pub(crate) struct Deferred<'a> {
        signals: &'a Signals,
    }

    impl Deferred<'_> {
        /// Whether a signal arrived (the writer should stop).
        pub(crate) fn received(&self) -> bool {
            self.signals.got.load(Ordering::SeqCst) != 0
        }
    }

    impl Drop for Deferred<'_> {
        fn drop(&mut self) {
            self.signals.now.store(true, Ordering::SeqCst);
            let got = self.signals.got.load(Ordering::SeqCst);
            if got != 0 {
                #[cfg(unix)]
                if let Ok(sig) = i32::try_from(got) {
                    let _ = signal_hook::low_level::emulate_default_handler(sig);
                }
                // Not reached for a signal that ends the program.
                std::process::exit(128 + i32::try_from(got).unwrap_or(0));
            }
        }
    }
}

use signals::Signals;

fn main() -> ExitCode {
    let signals = Signals::install();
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
                ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => fail(
                    "a command is required: experiment, preset, sweep or merge (see cogsis-sim --help)",
                ),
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
            let text = match setup.config().to_json() {
                Ok(t) => t + "\n",
                Err(e) => return fail(e),
            };
            let written = {
                let _deferred = signals.defer();
                output::write_file(&out, text.as_bytes())
            };
            match written {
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
        Command::Sweep {
            setup,
            config,
            model,
            vary,
            set,
            replicates,
            seed,
            out,
            jobs,
            shard,
            replay,
            replay_replicates,
        } => {
            let args = SweepArgs {
                setup,
                config,
                model,
                vary,
                set,
                replicates,
                seed,
                out,
                jobs,
                shard,
                replay,
                replay_replicates,
            };
            match sweep(&signals, args) {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) => fail(e),
            }
        }
        Command::Merge { dirs, out } => match merge(&signals, &dirs, out) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => fail(e),
        },
        Command::Experiment {
            experiment,
            replicates,
            seed,
            out,
            config,
            jobs,
            model,
            setup,
            arms,
            replay_replicates,
        } => {
            let (experiment, models, preset) = match experiment_of(experiment, model, setup) {
                Ok(x) => x,
                Err(e) => return fail(e),
            };
            if preset.is_some() && config.is_some() {
                return fail("give --setup or --config, not both");
            }
            if !arms.is_empty() && !experiment.is_comparison() {
                return fail(format!(
                    "--arms goes with homeostasis, conflict and triad, not {}",
                    experiment.name()
                ));
            }
            let settings = Settings {
                experiment,
                models,
                preset,
                arms: arms.into_iter().map(Arm::from).collect(),
                replicates,
                seed,
                out,
                config,
                jobs,
                replays: replay_replicates,
            };
            match run(&signals, settings) {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) => fail(e),
            }
        }
    }
}

/// What `experiment` was asked to do.
#[derive(Debug)]
struct Settings {
    experiment: Experiment,
    models: Models,
    preset: Option<Setup>,
    arms: Vec<Arm>,
    replicates: Option<usize>,
    seed: u64,
    out: Option<PathBuf>,
    config: Option<PathBuf>,
    jobs: Option<usize>,
    replays: usize,
}

fn run(signals: &Signals, settings: Settings) -> Result<(), SimError> {
    let Settings {
        experiment,
        models,
        preset,
        arms,
        replicates,
        seed,
        out,
        config,
        jobs,
        replays,
    } = settings;
    let config = match (config, preset) {
        (Some(p), _) => Some(Config::load(&p)?),
        (None, Some(s)) => Some(Config::preset(s)),
        (None, None) => None,
    };
    let replicates = replicates.unwrap_or(experiment.default_replicates());
    let opts = Options {
        arms,
        replicates,
        seed,
        jobs: jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get())),
        config,
        models,
        // More than there are is the ones there are; more than the most is refused.
        replays: if replays > experiments::MAX_REPLAYS {
            replays
        } else {
            replays.min(replicates)
        },
    };
    let dir = out.unwrap_or_else(|| match experiment {
        Experiment::Ablation(setup) => {
            PathBuf::from("results").join(format!("ablation-{}", setup.name()))
        }
        _ => PathBuf::from("results").join(experiment.name()),
    });
    // Fail on an unusable output folder before spending time on the run.
    {
        let _deferred = signals.defer();
        output::check_writable(&dir)?;
    }
    let bar = progress_bar(
        experiments::total_runs(experiment, &opts),
        experiment.name(),
    );
    let started = Instant::now();
    let outcome: Outcome = experiments::run_experiment(experiment, &opts, &|| {
        if let Some(b) = &bar {
            b.inc(1);
        }
    })?;
    let elapsed = started.elapsed();
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let files = output::render(&outcome)?;
    {
        let deferred = signals.defer();
        output::publish(&dir, &files, &|| deferred.received())?;
    }
    let names: Vec<&str> = files.iter().map(|f| f.name.as_str()).collect();
    // A closed stdout (`| head`) is not an error worth a panic: the files are written.
    let mut stdout = std::io::stdout().lock();
    let _ = write!(stdout, "{}", table::table(&outcome, elapsed, opts.jobs));
    let _ = writeln!(stdout, "wrote {} into {}", names.join(", "), dir.display());
    Ok(())
}

/// The options of `sweep`.
#[derive(Debug)]
struct SweepArgs {
    setup: Option<PresetArg>,
    config: Option<PathBuf>,
    model: SweepModelArg,
    vary: Vec<String>,
    set: Vec<String>,
    replicates: usize,
    seed: u64,
    out: Option<PathBuf>,
    jobs: Option<usize>,
    shard: Option<String>,
    replay: Option<usize>,
    replay_replicates: usize,
}

/// A progress bar on a terminal's stderr, else nothing.
fn progress_bar(len: usize, prefix: &'static str) -> Option<indicatif::ProgressBar> {
    if !std::io::stderr().is_terminal() {
        return None;
    }
    let b = indicatif::ProgressBar::new(len as u64);
    if let Ok(style) =
        indicatif::ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} runs ({elapsed})")
    {
        b.set_style(style.progress_chars("=> "));
    }
    b.set_prefix(prefix);
    Some(b)
}

fn sweep(signals: &Signals, a: SweepArgs) -> Result<(), SimError> {
    use cogsis_sim::experiments::sweep::{self, Plan, Shard, SweepOptions};
    let (base, preset) = match (&a.config, a.setup) {
        (Some(path), _) => (Config::load(path)?, None),
        (None, Some(p)) => (p.config(), Some(p.name())),
        (None, None) => {
            return Err(SimError::new(
                cogsis_sim::error::SimErrorKind::Invalid,
                "a sweep needs --setup or --config",
            ));
        }
    };
    let opts = SweepOptions {
        model: match a.model {
            SweepModelArg::Intended => experiments::Model::Intended,
            SweepModelArg::Published => experiments::Model::Published,
        },
        replicates: a.replicates,
        seed: a.seed,
        jobs: a
            .jobs
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get())),
        shard: a.shard.as_deref().map(Shard::parse).transpose()?,
    };
    let plan = Plan::new(&base, &a.set, &a.vary)?;
    if let Some(cell) = a.replay {
        sweep::check_replay(&plan, &opts, cell, a.replay_replicates)?;
    }
    let dir = a
        .out
        .unwrap_or_else(|| PathBuf::from("results").join("sweep"));
    {
        let _deferred = signals.defer();
        output::check_writable(&dir)?;
    }
    let bar = progress_bar(sweep::total_runs(&plan, &opts), "sweep");
    let started = Instant::now();
    let summary = sweep::run(&plan, preset, &opts, &|| {
        if let Some(b) = &bar {
            b.inc(1);
        }
    })?;
    let elapsed = started.elapsed();
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let mut files = output::render_sweep(&summary)?;
    if let Some(cell) = a.replay {
        let c = sweep::replay_cell(&plan, &opts, cell, a.replay_replicates, &|| {})?;
        files.extend(output::cell_replay(&c, cell, &plan.values(cell))?);
    }
    {
        let deferred = signals.defer();
        output::publish(&dir, &files, &|| deferred.received())?;
    }
    let names: Vec<&str> = files.iter().map(|f| f.name.as_str()).collect();
    let mut stdout = std::io::stdout().lock();
    let _ = write!(
        stdout,
        "{}",
        table::sweep_table(&summary, Some(elapsed), opts.jobs)
    );
    let _ = writeln!(stdout, "wrote {} into {}", names.join(", "), dir.display());
    Ok(())
}

fn merge(signals: &Signals, dirs: &[PathBuf], out: Option<PathBuf>) -> Result<(), SimError> {
    use cogsis_sim::experiments::sweep;
    let parts = dirs
        .iter()
        .map(|d| Ok((d.display().to_string(), sweep::read_summary(d)?)))
        .collect::<Result<Vec<_>, SimError>>()?;
    let summary = sweep::merge(&parts)?;
    let dir = out.unwrap_or_else(|| PathBuf::from("results").join("sweep"));
    // Merging into one of the shards would replace that shard's files with the whole
    // sweep's: a later merge of the same shards then finds its cells twice.
    let out = dir.canonicalize().ok();
    if let Some(d) = dirs
        .iter()
        .find(|d| out.is_some() && d.canonicalize().ok() == out)
    {
        return Err(SimError::new(
            SimErrorKind::Invalid,
            format!(
                "the output folder {} is one of the shards being merged ({}): give another --out",
                dir.display(),
                d.display()
            ),
        ));
    }
    let files = output::render_sweep(&summary)?;
    {
        let deferred = signals.defer();
        output::publish(&dir, &files, &|| deferred.received())?;
    }
    let names: Vec<&str> = files.iter().map(|f| f.name.as_str()).collect();
    let mut stdout = std::io::stdout().lock();
    let _ = write!(stdout, "{}", table::sweep_table(&summary, None, 0));
    let _ = writeln!(
        stdout,
        "merged {} shards; wrote {} into {}",
        parts.len(),
        names.join(", "),
        dir.display()
    );
    Ok(())
}
