//! usage: abi-loader LIBRARY RESOURCE_LOCATION GUID
//!
//! Flies the maneuver through the FMU's library in every mode and prints one line per step
//! (`mode step outputs...`, see `abi_loader::format_sample`).

use std::io::Write;
use std::path::Path;
use std::process::ExitCode;

use abi_loader::{Binary, MODES, format_sample};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [library, resource_location, guid] = &args[..] else {
        eprintln!("usage: abi-loader LIBRARY RESOURCE_LOCATION GUID");
        return ExitCode::from(2);
    };
    let result = Binary::load(Path::new(library)).and_then(|binary| {
        let mut out = std::io::stdout().lock();
        for (mode, _) in MODES {
            for (step, values) in binary
                .fly(resource_location, guid, mode)?
                .iter()
                .enumerate()
            {
                writeln!(out, "{}", format_sample(mode, step, values))
                    .map_err(|e| e.to_string())?;
            }
        }
        Ok(())
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("abi-loader: {message}");
            ExitCode::FAILURE
        }
    }
}
