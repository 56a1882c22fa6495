//! The hostile-input suite's runs beyond `cargo test`: three of its tests under Debian's
//! valgrind (a random call sequence and a few FMU states left to fmi2FreeInstance, and a
//! soak), then the leak check shown able to fail (the states run again with the test-only
//! fault that stops fmi2FreeInstance freeing them: valgrind must report it), and the long
//! campaign for release checks (`cargo xtask hostile --long`: thousands of cases, long
//! valgrind runs and the long soak).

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
    /// Steps of the memory and time soak per mode (fast, accurate, dynamic) and the largest
    /// ratio of its last tenth's time per step to its first's; `None`: the suite's own short
    /// soak (in `cargo test`).
    pub soak: Option<(&'static str, &'static str)>,
}

/// `cargo xtask hostile`; `cargo xtask test` runs its valgrind part (about a minute) and the
/// property tests at their own few cases.
pub const SHORT: Campaign = Campaign {
    cases: 64,
    valgrind_calls: 120,
    valgrind_steps: 10_000,
    soak: None,
};

/// The release check: thousands of cases, a long sequence and a long soak.
pub const LONG: Campaign = Campaign {
    cases: 2000,
    valgrind_calls: 2000,
    valgrind_steps: 200_000,
    soak: Some(("10000000,1000000,100000", "1.10")),
};

/// The property tests at the campaign's size (`cargo test` already ran them at their own),
/// and the long soak if the campaign has one.
pub fn properties(root: &Path, campaign: &Campaign) -> Result<()> {
    run(cargo(root)
        .args(["test", "--package", "towsim", "--test", "hostile"])
        .env("TOWSIM_HOSTILE_CASES", campaign.cases.to_string()))?;
    if let Some((steps, ratio)) = campaign.soak {
        run(std::process::Command::new(test_executable(root)?)
            .current_dir(root)
            .env("TOWSIM_SOAK_STEPS", steps)
            .env("TOWSIM_SOAK_TIME_RATIO", ratio)
            .args(["--ignored", "--exact", "soak::soak_in_a_process_of_its_own"])
            .args(["--nocapture", "--test-threads=1"]))?;
    }
    Ok(())
}

/// Valgrind's exit status when it found an error or a definite leak.
const VALGRIND_FOUND: i32 = 99;

/// `test` of the suite's `executable` under valgrind, with `fault` injected if given.
fn under_valgrind(
    root: &Path,
    executable: &Path,
    campaign: &Campaign,
    test: &str,
    fault: Option<&str>,
) -> std::process::Command {
    let mut command = std::process::Command::new("valgrind");
    command
        .current_dir(root)
        .env("TOWSIM_VALGRIND_CALLS", campaign.valgrind_calls.to_string())
        .env("TOWSIM_VALGRIND_STEPS", campaign.valgrind_steps.to_string())
        .args([
            "--quiet",
            &format!("--error-exitcode={VALGRIND_FOUND}"),
            "--leak-check=full",
            "--show-possibly-lost=no",
            "--errors-for-leak-kinds=definite",
        ])
        .arg(executable)
        .args(["--ignored", "--exact", test, "--test-threads=1"]);
    if let Some(fault) = fault {
        command.env("TOWSIM_FAULT_INJECTION", fault);
    }
    command
}

/// The four valgrind runs (FMI 2.0 states, random sequences through both standards' functions,
/// the soak), then the leak check shown able to fail; installs valgrind if it
/// is missing.
pub fn valgrind(root: &Path, campaign: &Campaign) -> Result<()> {
    apt::ensure_installed(&["valgrind"])?;
    let executable = test_executable(root)?;
    let states = "calls::valgrind_states_left_to_free_instance";
    for test in [
        states,
        "calls::valgrind_random_sequence",
        "calls3::valgrind_fmi3_random_sequence",
        "calls::valgrind_soak",
    ] {
        run(&mut under_valgrind(root, &executable, campaign, test, None))
            .with_context(|| format!("valgrind found errors or leaks in {test}"))?;
    }
    let mut leaking = under_valgrind(root, &executable, campaign, states, Some("keep-states"));
    println!("xtask: $ {leaking:?} (must find the leak)");
    let output = leaking.output().context("running valgrind")?;
    let report = String::from_utf8_lossy(&output.stderr);
    if output.status.code() != Some(VALGRIND_FOUND) || !report.contains("definitely lost") {
        bail!(
            "valgrind did not report the FMU states left unfreed by the fault `keep-states` \
             ({}):\n{report}",
            output.status
        );
    }
    println!("xtask: valgrind reported the injected leak, as it must");
    Ok(())
}

/// The hostile suite's test binary (built if needed), from cargo's JSON messages.
fn test_executable(root: &Path) -> Result<PathBuf> {
    // The workspace's test build, which `cargo xtask test` has just made: the package's alone
    // resolves the shared crates' features otherwise and builds towsim again (1 min 47 s of a
    // fresh run).
    let output = cargo(root)
        .args(["test", "--workspace", "--no-run", "--message-format=json"])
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
