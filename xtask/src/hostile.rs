//! The hostile-input suite's runs beyond `cargo test`: two of its tests under Debian's
//! valgrind (a random call sequence that leaves FMU states to fmi2FreeInstance, and a soak),
//! and the long campaign for release checks (`cargo xtask hostile --long`).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};

use crate::apt;
use crate::command::{cargo, run};

/// Sizes of one campaign.
pub struct Campaign {
    /// Cases per property test.
    pub cases: u32,
    /// Random calls per mode in the valgrind sequence.
    pub valgrind_calls: u32,
    /// Fast-mode steps of the valgrind soak (accurate and dynamic take fewer).
    pub valgrind_steps: u32,
}

/// `cargo xtask hostile`; `cargo xtask test` runs its valgrind part (about a minute) and the
/// property tests at their own few cases.
pub const SHORT: Campaign = Campaign {
    cases: 64,
    valgrind_calls: 120,
    valgrind_steps: 10_000,
};

/// The release check: thousands of cases, a long sequence and a long soak.
pub const LONG: Campaign = Campaign {
    cases: 2000,
    valgrind_calls: 2000,
    valgrind_steps: 200_000,
};

/// The property tests at the campaign's size (`cargo test` already ran them at their own).
pub fn properties(root: &Path, campaign: &Campaign) -> Result<()> {
    run(cargo(root)
        .args(["test", "--package", "towsim", "--test", "hostile"])
        .env("TOWSIM_HOSTILE_CASES", campaign.cases.to_string()))
}

/// The two valgrind runs; installs valgrind if it is missing.
pub fn valgrind(root: &Path, campaign: &Campaign) -> Result<()> {
    apt::ensure_installed(&["valgrind"])?;
    let executable = test_executable(root)?;
    for test in ["calls::valgrind_random_sequence", "calls::valgrind_soak"] {
        run(std::process::Command::new("valgrind")
            .current_dir(root)
            .env("TOWSIM_VALGRIND_CALLS", campaign.valgrind_calls.to_string())
            .env("TOWSIM_VALGRIND_STEPS", campaign.valgrind_steps.to_string())
            .args([
                "--quiet",
                "--error-exitcode=99",
                "--leak-check=full",
                "--show-possibly-lost=no",
                "--errors-for-leak-kinds=definite",
            ])
            .arg(&executable)
            .args(["--ignored", "--exact", test, "--test-threads=1"]))
        .with_context(|| format!("valgrind found errors or leaks in {test}"))?;
    }
    Ok(())
}

/// The hostile suite's test binary (built if needed), from cargo's JSON messages.
fn test_executable(root: &Path) -> Result<PathBuf> {
    let output = cargo(root)
        .args([
            "test",
            "--package",
            "towsim",
            "--test",
            "hostile",
            "--no-run",
            "--message-format=json",
        ])
        .stderr(std::process::Stdio::inherit())
        .output()
        .context("building the hostile suite")?;
    if !output.status.success() {
        bail!("building the hostile suite failed ({})", output.status);
    }
    let text = String::from_utf8_lossy(&output.stdout);
    let key = "\"executable\":\"";
    text.lines()
        .filter(|line| line.contains("\"name\":\"hostile\""))
        .find_map(|line| {
            let start = line.find(key)? + key.len();
            let end = start + line[start..].find('"')?;
            Some(PathBuf::from(&line[start..end]))
        })
        .context("cargo named no executable for the hostile suite")
}
