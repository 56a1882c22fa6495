//! Project tasks: `cargo xtask demo`, `cargo xtask test`.

use std::process::{Command, ExitCode};

fn cargo(args: &[&str]) -> bool {
    println!("xtask: cargo {}", args.join(" "));
    Command::new(env!("CARGO"))
        .args(args)
        .status()
        .map(|s| s.success())
        .unwrap_or(false)
}

fn main() -> ExitCode {
    let task = std::env::args().nth(1).unwrap_or_default();
    let ok = match task.as_str() {
        // Until the FMU exists: the accurate solver at the paper's trial condition.
        "demo" => cargo(&[
            "run",
            "--release",
            "--quiet",
            "--bin",
            "towsim",
            "--",
            "solve",
            "--speed",
            "15kn",
            "--turn-rate",
            "1.0deg/s",
            "--cable-payed-out",
            "520ft",
        ]),
        "test" => cargo(&["test", "--workspace", "--release"]),
        _ => {
            eprintln!("usage: cargo xtask <demo|test>");
            false
        }
    };
    if ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
