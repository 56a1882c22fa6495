//! Running child processes with the command line echoed, failing on a non-zero exit.

use std::path::Path;
use std::process::Command;

use anyhow::{Context, Result, bail};

/// `cargo`, the one that runs xtask (so the same toolchain), in the workspace root.
pub fn cargo(root: &Path) -> Command {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut command = Command::new(cargo);
    command.current_dir(root);
    command
}

/// Runs `command`, printing it first; an error if it cannot start or exits non-zero.
pub fn run(command: &mut Command) -> Result<()> {
    let shown = shown(command);
    println!("xtask: $ {shown}");
    let status = command
        .status()
        .with_context(|| format!("could not start `{shown}`"))?;
    if !status.success() {
        bail!("`{shown}` failed ({status})");
    }
    Ok(())
}

/// Whether `command` runs and exits zero, with its output discarded.
pub fn succeeds(command: &mut Command) -> bool {
    command
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok_and(|status| status.success())
}

fn shown(command: &Command) -> String {
    std::iter::once(command.get_program())
        .chain(command.get_args())
        .map(|part| part.to_string_lossy().into_owned())
        .collect::<Vec<_>>()
        .join(" ")
}
