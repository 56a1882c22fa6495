//! `towsim`: the towed-system solver from the command line, without an FMI tool.

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;
use towsim::metamodel::{self, Matrix, Metamodel};
use towsim::units::{self, FOOT, KNOT, POUND_FORCE, Quantity};
use towsim::{Condition, SteadySolution, SteadySolver, TowedSystem};

#[derive(Parser)]
#[command(
    name = "towsim",
    version,
    about = "Ship-towed sonar system simulation (Calkins 1999)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Solve one steady condition (straight tow or steady turn) with the accurate solver.
    Solve {
        /// Ship speed, e.g. 15kn or 7.7m/s.
        #[arg(long, default_value = "15kn")]
        speed: String,
        /// Yaw rate, positive = starboard, e.g. 1.0deg/s or 0.017rad/s.
        #[arg(long, default_value = "0deg/s", allow_hyphen_values = true)]
        turn_rate: String,
        /// Cable payed out from the drum, e.g. 520ft or 158m.
        #[arg(long, default_value = "520ft")]
        cable_payed_out: String,
        /// Towed-system file (TOML); default: the built-in system of the paper.
        #[arg(long)]
        system: Option<PathBuf>,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Print the built-in default system as a system file.
    DefaultSystem,
    /// Fit the QUICKTOW metamodel to the accurate solver and write it as JSON.
    Fit {
        /// Towed-system file (TOML); default: the built-in system.
        #[arg(long)]
        system: Option<PathBuf>,
        /// Ship length for the drift angle, e.g. 414.5ft (the FMU's `ship.length`); default:
        /// the system file's.
        #[arg(long)]
        ship_length: Option<String>,
        /// Water temperature, e.g. 59degF, 15degC or 288.15K (the FMU's `waterTemperature`,
        /// which scales the system's density, given at 59 degF); default 59degF.
        #[arg(long)]
        water_temperature: Option<String>,
        /// Fit matrix: the paper's Table 3, or a denser one over the same envelope.
        #[arg(long, value_enum, default_value = "paper")]
        matrix: MatrixChoice,
        /// Output file.
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Tune fast mode's turn-rate filter against the time-domain model over the standard
    /// maneuvers (turn entry and exit) and report the DH errors.
    TuneFilter {
        /// Towed-system file (TOML); default: the built-in system.
        #[arg(long)]
        system: Option<PathBuf>,
        /// Metamodel file to evaluate and to write the tuned constants into; default: a fresh
        /// fit of the system (paper matrix), constants printed only.
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// Largest number of objective evaluations per structure.
        #[arg(long, default_value_t = 300)]
        evaluations: usize,
    },
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum MatrixChoice {
    Paper,
    Dense,
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("towsim: {message}");
            ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Command::Solve {
            speed,
            turn_rate,
            cable_payed_out,
            system,
            json,
        } => {
            let system = match system {
                Some(path) => TowedSystem::from_file(&path).map_err(|e| e.to_string())?,
                None => TowedSystem::default_system(),
            };
            let condition = Condition {
                ship_speed: units::parse_quantity(&speed, Quantity::Speed)
                    .map_err(|e| format!("--speed: {e}"))?,
                turn_rate: units::parse_quantity(&turn_rate, Quantity::AngularRate)
                    .map_err(|e| format!("--turn-rate: {e}"))?,
                cable_payed_out: units::parse_quantity(&cable_payed_out, Quantity::Length)
                    .map_err(|e| format!("--cable-payed-out: {e}"))?,
            };
            let solver = SteadySolver::new(system);
            let solution = solver.solve_cold(&condition).map_err(|e| e.to_string())?;
            if json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&solution_json(&solution))
                        .expect("JSON of numbers")
                );
            } else {
                print!("{}", solution_table(&solution));
            }
            Ok(())
        }
        Command::DefaultSystem => {
            print!("{}", TowedSystem::default_system().to_toml_string());
            Ok(())
        }
        Command::Fit {
            system,
            ship_length,
            water_temperature,
            matrix,
            output,
        } => {
            let system = match system {
                Some(path) => TowedSystem::from_file(&path).map_err(|e| e.to_string())?,
                None => TowedSystem::default_system(),
            };
            // The same overrides the FMU applies, so that the hash matches the FMU's system.
            let ship_length = match ship_length {
                Some(text) => units::parse_quantity(&text, Quantity::Length)
                    .map_err(|e| format!("--ship-length: {e}"))?,
                None => system.ship.length,
            };
            let temperature = match water_temperature {
                Some(text) => {
                    parse_temperature(&text).map_err(|e| format!("--water-temperature: {e}"))?
                }
                None => towsim::fmi::seawater::REFERENCE_TEMPERATURE,
            };
            let system =
                towsim::fmi::instance::system_with_parameters(system, ship_length, temperature);
            system.validate().map_err(|e| e.to_string())?;
            let matrix = match matrix {
                MatrixChoice::Paper => Matrix::paper(),
                MatrixChoice::Dense => Matrix::dense(),
            };
            let start = std::time::Instant::now();
            let metamodel = Metamodel::fit(&system, &matrix, |conditions| {
                use indicatif::ParallelProgressIterator;
                use rayon::prelude::*;
                conditions
                    .par_iter()
                    .progress_count(conditions.len() as u64)
                    .map(|&c| metamodel::sample_one(&system, c))
                    .collect()
            })
            .map_err(|e| e.to_string())?;
            std::fs::write(&output, metamodel.to_json())
                .map_err(|e| format!("cannot write {}: {e}", output.display()))?;
            eprintln!(
                "fitted in {:.2} s; accuracy against the solver (max / RMS):",
                start.elapsed().as_secs_f64()
            );
            for a in &metamodel.accuracy {
                eprintln!(
                    "  {:<48} fit grid {:>9.4} / {:>9.4}   validation {:>9.4} / {:>9.4}",
                    a.model, a.fit_grid.max, a.fit_grid.rms, a.validation.max, a.validation.rms
                );
            }
            Ok(())
        }
        Command::TuneFilter {
            system,
            output,
            evaluations,
        } => tune_filter(system, output, evaluations),
    }
}

/// `towsim tune-filter`: references in parallel, then the tuning, a table and the constants.
fn tune_filter(
    system: Option<PathBuf>,
    output: Option<PathBuf>,
    evaluations: usize,
) -> Result<(), String> {
    use rayon::prelude::*;
    use towsim::dynamic::DynamicOptions;
    use towsim::metamodel::HeadingDifferenceModel;
    use towsim::tuning::{self, FilterStructure};
    use towsim::turn_rate::{DelayLagConstants, TurnFilterConstants};
    let system = match system {
        Some(path) => TowedSystem::from_file(&path).map_err(|e| e.to_string())?,
        None => TowedSystem::default_system(),
    };
    let start = std::time::Instant::now();
    let mut metamodel = match &output {
        Some(path) if path.exists() => {
            let text = Metamodel::read_text(path).map_err(|e| e.to_string())?;
            let m = Metamodel::from_json(&text, &path.display().to_string())
                .map_err(|e| e.to_string())?;
            m.check_system(&system, &path.display().to_string())
                .map_err(|e| e.to_string())?;
            m
        }
        _ => Metamodel::fit(&system, &Matrix::paper(), |conditions| {
            conditions
                .par_iter()
                .map(|&c| metamodel::sample_one(&system, c))
                .collect()
        })
        .map_err(|e| e.to_string())?,
    };
    let maneuvers = tuning::standard_maneuvers(&system, true);
    eprintln!(
        "running the dynamic model through {} maneuvers (the {} port ones are their mirror \
         images) ...",
        maneuvers.len(),
        maneuvers.len()
    );
    let references = maneuvers
        .par_iter()
        .map(|m| tuning::reference_run(&system, DynamicOptions::default(), m))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| e.to_string())?;
    let references_done = start.elapsed().as_secs_f64();
    let model = HeadingDifferenceModel::PaperDegree4;
    let provisional = TurnFilterConstants {
        stage1: 0.3,
        attack: 0.6,
        release: 0.15,
    };
    let tuned = tuning::tune_two_stage(&metamodel, model, &references, provisional, evaluations);
    let delay_lag = tuning::tune_delay_lag(
        &metamodel,
        model,
        &references,
        DelayLagConstants {
            delay: 0.5,
            lag: 0.3,
        },
        evaluations,
    );
    let tuning_done = start.elapsed().as_secs_f64();
    let rows = [
        ("no filter".to_string(), FilterStructure::None),
        (
            format!(
                "two-stage, provisional ({}, {}, {})",
                provisional.stage1, provisional.attack, provisional.release
            ),
            FilterStructure::TwoStage(provisional),
        ),
        (
            format!(
                "two-stage, tuned ({:.4}, {:.4}, {:.4})",
                tuned.stage1, tuned.attack, tuned.release
            ),
            FilterStructure::TwoStage(tuned),
        ),
        (
            format!(
                "two-stage, shipped default ({}, {}, {})",
                TurnFilterConstants::default().stage1,
                TurnFilterConstants::default().attack,
                TurnFilterConstants::default().release
            ),
            FilterStructure::TwoStage(TurnFilterConstants::default()),
        ),
        (
            format!(
                "delay + lag, tuned ({:.4}, {:.4})",
                delay_lag.delay, delay_lag.lag
            ),
            FilterStructure::DelayLag(delay_lag),
        ),
    ];
    println!("DH error of fast mode (paper degree 4) against the time-domain model, deg");
    println!(
        "{:<52} {:>8} {:>8}",
        "filter (constants x scope/speed)", "worst", "RMS"
    );
    for (name, filter) in rows {
        let e = tuning::heading_difference_error(&metamodel, model, &references, filter);
        let (i, t, worst) = tuning::worst_case(&metamodel, model, &references, filter);
        let m = &references[i].maneuver;
        let phase = if t <= tuning::STRAIGHT_BEFORE + m.hold {
            t - tuning::STRAIGHT_BEFORE
        } else {
            t - tuning::STRAIGHT_BEFORE - m.hold
        };
        println!(
            "{name:<52} {:>8.3} {:>8.3}   worst {:+.2} at {:.0} kn, {:.0} ft, {:.2} deg/s, \
             {:.1} s after turn {}",
            e.worst.to_degrees(),
            e.rms.to_degrees(),
            worst.to_degrees(),
            m.speed / KNOT,
            m.cable_payed_out / FOOT,
            m.turn_rate.to_degrees(),
            phase,
            if t <= tuning::STRAIGHT_BEFORE + m.hold {
                "entry"
            } else {
                "exit"
            }
        );
    }
    println!(
        "references {references_done:.1} s, tuning {:.1} s",
        tuning_done - references_done
    );
    println!(
        "tuned two-stage constants: stage1 = {}, attack = {}, release = {}",
        tuned.stage1, tuned.attack, tuned.release
    );
    if let Some(path) = output {
        metamodel.turn_filter = tuned;
        std::fs::write(&path, metamodel.to_json())
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        eprintln!("wrote the tuned constants into {}", path.display());
    }
    Ok(())
}

/// A temperature with its unit (`K`, `degF`, `degC`) [K].
fn parse_temperature(text: &str) -> Result<f64, String> {
    let text = text.trim();
    let (number, to_kelvin): (&str, fn(f64) -> f64) = if let Some(n) = text.strip_suffix("degF") {
        (n, |f| (f + 459.67) / 1.8)
    } else if let Some(n) = text.strip_suffix("degC") {
        (n, |c| c + 273.15)
    } else if let Some(n) = text.strip_suffix('K') {
        (n, |k| k)
    } else {
        return Err(format!("'{text}' has no unit (allowed: K, degF, degC)"));
    };
    let value: f64 = number
        .trim()
        .parse()
        .map_err(|_| format!("'{text}' does not start with a number"))?;
    Ok(to_kelvin(value))
}

/// The solution as JSON, SI units with the unit in each key.
fn solution_json(s: &SteadySolution) -> serde_json::Value {
    let junctions: Vec<_> = s
        .junctions
        .iter()
        .map(|j| serde_json::json!({ "name": j.name, "tension_N": j.tension }))
        .collect();
    serde_json::json!({
        "condition": {
            "ship_speed_m_per_s": s.condition.ship_speed,
            "turn_rate_rad_per_s": s.condition.turn_rate,
            "cable_payed_out_m": s.condition.cable_payed_out,
        },
        "heading_difference_rad": s.heading_difference,
        "heading_difference_deg": s.heading_difference.to_degrees(),
        "drift_angle_rad": s.drift_angle,
        "towpoint_lag_rad": s.towpoint_lag,
        "body_lag_rad": s.body_lag,
        "body_yaw_rad": s.body_yaw,
        "body_roll_rad": s.body_roll,
        "body_pitch_rad": s.body_pitch,
        "body_depth_m": s.body_depth,
        "body_trail_m": s.body_trail,
        "body_cross_trail_m": s.body_cross_trail,
        "body_speed_m_per_s": s.body_speed,
        "body_turn_radius_m": s.body_turn_radius,
        "ship_turn_radius_m": s.ship_turn_radius,
        "towpoint_tension_N": s.towpoint_tension,
        "body_tension_N": s.body_tension,
        "junctions": junctions,
        "iterations": s.iterations,
    })
}

/// The solution as a table in the units a marine engineer reads.
fn solution_table(s: &SteadySolution) -> String {
    use std::fmt::Write;
    let mut out = String::new();
    let c = &s.condition;
    let mut row = |name: &str, value: String| {
        let _ = writeln!(out, "{name:<34} {value}");
    };
    row("ship speed", format!("{:.3} kn", c.ship_speed / KNOT));
    row(
        "turn rate",
        format!("{:.4} deg/s", c.turn_rate.to_degrees()),
    );
    row(
        "cable payed out",
        format!("{:.2} ft", c.cable_payed_out / FOOT),
    );
    row(
        "heading difference DH",
        format!("{:.4} deg", s.heading_difference.to_degrees()),
    );
    row(
        "  drift angle beta",
        format!("{:.4} deg", s.drift_angle.to_degrees()),
    );
    row(
        "  tow-point lag alpha",
        format!("{:.4} deg", s.towpoint_lag.to_degrees()),
    );
    row(
        "  body lag eta",
        format!("{:.4} deg", s.body_lag.to_degrees()),
    );
    row(
        "  body yaw psi_b",
        format!("{:.4} deg", s.body_yaw.to_degrees()),
    );
    row(
        "body depth",
        format!("{:.2} ft ({:.3} m)", s.body_depth / FOOT, s.body_depth),
    );
    row("body roll", format!("{:.3} deg", s.body_roll.to_degrees()));
    row(
        "body pitch",
        format!("{:.3} deg", s.body_pitch.to_degrees()),
    );
    row(
        "body trail",
        format!("{:.2} ft ({:.3} m)", s.body_trail / FOOT, s.body_trail),
    );
    row(
        "body cross-trail",
        format!(
            "{:.2} ft ({:.3} m)",
            s.body_cross_trail / FOOT,
            s.body_cross_trail
        ),
    );
    row("body speed", format!("{:.3} kn", s.body_speed / KNOT));
    match (s.body_turn_radius, s.ship_turn_radius) {
        (Some(body), Some(ship)) => {
            row(
                "ship turn radius",
                format!("{:.1} ft ({:.2} m)", ship / FOOT, ship),
            );
            row(
                "body turn radius",
                format!("{:.1} ft ({:.2} m)", body / FOOT, body),
            );
        }
        _ => row("turn radius", "straight tow".into()),
    }
    row(
        "tension at tow point",
        format!(
            "{:.0} lbf ({:.0} N)",
            s.towpoint_tension / POUND_FORCE,
            s.towpoint_tension
        ),
    );
    row(
        "tension at body",
        format!(
            "{:.0} lbf ({:.0} N)",
            s.body_tension / POUND_FORCE,
            s.body_tension
        ),
    );
    for j in &s.junctions {
        row(
            &format!("tension at {}", j.name),
            format!("{:.0} lbf ({:.0} N)", j.tension / POUND_FORCE, j.tension),
        );
    }
    row("turn-radius iterations", format!("{}", s.iterations));
    out
}
