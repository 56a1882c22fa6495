//! usage: abi-loader [save DIR | resume DIR] LIBRARY RESOURCE_LOCATION GUID
//!
//! Flies the trial maneuver through the FMU's library in every mode and prints one line per
//! step (`mode step outputs...`, see `abi_loader::format_sample`; the FMU's log messages as
//! lines starting with `log `). `save DIR` also serializes each mode's state at
//! [`SAVE_STEP`] into `DIR/state-MODE.bin` and prints the steps from there on; `resume DIR`
//! continues each mode from those files in a fresh instance and prints the same steps.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use abi_loader::{Binary, MODES, Maneuver, format_sample};

/// Where `save` serializes the state: 60 s in, inside the starboard turn.
const SAVE_STEP: usize = 300;

enum Task {
    Fly,
    Save(PathBuf),
    Resume(PathBuf),
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (task, rest) = match &args[..] {
        [command, dir, rest @ ..] if command == "save" => (Task::Save(dir.into()), rest),
        [command, dir, rest @ ..] if command == "resume" => (Task::Resume(dir.into()), rest),
        rest => (Task::Fly, rest),
    };
    let [library, resource_location, guid] = rest else {
        eprintln!("usage: abi-loader [save DIR | resume DIR] LIBRARY RESOURCE_LOCATION GUID");
        return ExitCode::from(2);
    };
    let result = Binary::load(Path::new(library))
        .and_then(|binary| run(&binary, &task, resource_location, guid));
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("abi-loader: {message}");
            ExitCode::FAILURE
        }
    }
}

fn run(binary: &Binary, task: &Task, location: &str, guid: &str) -> Result<(), String> {
    let maneuver = Maneuver::trial();
    let mut out = std::io::stdout().lock();
    let state_file = |dir: &Path, mode: i32| dir.join(format!("state-{mode}.bin"));
    for (mode, _) in MODES {
        let instance = binary.instantiate("abi-loader", location, guid)?;
        let first = match task {
            Task::Fly => {
                instance.start(mode, &maneuver)?;
                0
            }
            Task::Save(dir) => {
                instance.start(mode, &maneuver)?;
                for step in 0..SAVE_STEP {
                    instance.step(&maneuver, step)?;
                }
                let bytes = instance.serialized_state()?;
                std::fs::write(state_file(dir, mode), bytes).map_err(|e| e.to_string())?;
                SAVE_STEP
            }
            Task::Resume(dir) => {
                // Started in another mode at other inputs: all that matters comes from the
                // state.
                instance.start(MODES[0].0, &Maneuver::numbered(3))?;
                let path = state_file(dir, mode);
                let bytes = std::fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))?;
                instance.restore(&bytes)?;
                SAVE_STEP
            }
        };
        for step in first..maneuver.steps() {
            let values = instance
                .step(&maneuver, step)
                .map_err(|e| format!("{e} in mode {mode}"))?;
            writeln!(out, "{}", format_sample(mode, step, &values)).map_err(|e| e.to_string())?;
        }
        instance.terminate()?;
    }
    Ok(())
}
