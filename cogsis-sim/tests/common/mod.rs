//! What the command-line tests share: the binary, and a fresh scratch folder per test.
#![allow(dead_code)] // each test binary uses its own part

use std::path::PathBuf;
use std::process::{Command, Output};

/// The `cogsis-sim` binary of this build.
pub(crate) fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_cogsis-sim"))
}

/// Runs the binary with `args` and waits for it.
pub(crate) fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("the binary runs")
}

/// An empty folder `cogsis-sim-SUITE-PID-NAME` in the temporary directory (emptied if it
/// was there).
pub(crate) fn scratch(suite: &str, name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("cogsis-sim-{suite}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    dir
}
