//! Python virtual environments for the tools and tests that need Python packages.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::Result;

use crate::apt;
use crate::command::run;

/// Creates the virtual environment `venv` if it is not there; returns its interpreter.
pub fn venv(root: &Path, venv: &Path) -> Result<PathBuf> {
    let python = venv.join("bin/python");
    if python.exists() {
        return Ok(python);
    }
    let create = || {
        run(Command::new("python3")
            .current_dir(root)
            .args(["-m", "venv"])
            .arg(venv))
    };
    if create().is_err() {
        // Debian's own python3 keeps `ensurepip` in a separate package.
        apt::ensure_installed(&["python3-venv"])?;
        let _ = std::fs::remove_dir_all(venv);
        create()?;
    }
    Ok(python)
}
