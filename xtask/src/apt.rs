//! Installing the Debian packages the loader crate needs, when they are missing.

use std::process::Command;

use anyhow::{Context, Result, bail};

use crate::command::{run, succeeds};

/// Installs whichever of `packages` `dpkg` does not list as installed (`apt-get update` first),
/// as root only; says what it does. Off Debian (no `dpkg`) it checks nothing and lets the build
/// report what is missing.
pub fn ensure_installed(packages: &[&str]) -> Result<()> {
    if !succeeds(Command::new("dpkg").arg("--version")) {
        println!(
            "xtask: no dpkg here; not checking for {}",
            packages.join(", ")
        );
        return Ok(());
    }
    let missing: Vec<&str> = packages
        .iter()
        .copied()
        .filter(|package| !is_installed(package))
        .collect();
    if missing.is_empty() {
        return Ok(());
    }
    let list = missing.join(" ");
    if !is_root()? {
        bail!(
            "missing Debian packages: {list}; install them with `sudo apt-get install -y {list}`"
        );
    }
    println!("xtask: installing missing Debian packages: {list}");
    run(Command::new("apt-get")
        .env("DEBIAN_FRONTEND", "noninteractive")
        .args(["update", "-q"]))?;
    run(Command::new("apt-get")
        .env("DEBIAN_FRONTEND", "noninteractive")
        .args(["install", "-y", "-q", "--no-install-recommends"])
        .args(&missing))?;
    Ok(())
}

fn is_installed(package: &str) -> bool {
    // `dpkg -s` also succeeds for removed packages whose configuration is left.
    Command::new("dpkg-query")
        .args(["--show", "--showformat=${Status}", package])
        .output()
        .is_ok_and(|output| {
            output.status.success() && output.stdout.ends_with(b"install ok installed")
        })
}

fn is_root() -> Result<bool> {
    let output = Command::new("id")
        .arg("-u")
        .output()
        .context("running `id -u`")?;
    Ok(String::from_utf8_lossy(&output.stdout).trim() == "0")
}
