//! Towing charts and their inverse (src/chart/): the chart's physics (depth and layback grow
//! with cable and depth falls with speed, as on every maker's towing chart), the points without
//! a solution, the inverse solved forward again, the errors naming the values, and the
//! `towsim chart` / `towsim solve --depth` commands as the README gives them.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use towsim::chart::{
    self, ChartPoint, InverseError, LengthUnit, Missing, SpeedUnit, SweepLimits, Target,
    TowingPoint, parse_sweep,
};
use towsim::units::Quantity;
use towsim::units::{FOOT, KNOT};
use towsim::{Condition, SteadySolver, TowedSystem};

fn values(point: &ChartPoint) -> &TowingPoint {
    point
        .outcome
        .as_ref()
        .unwrap_or_else(|e| panic!("{point:?}: {e}"))
}

/// Strictly increasing.
fn increasing(xs: &[f64]) -> bool {
    xs.windows(2).all(|w| w[1] > w[0])
}

#[test]
fn depth_and_layback_grow_with_cable_and_depth_falls_with_speed() {
    let speeds: Vec<f64> = [6.0, 10.0, 14.0, 18.0].iter().map(|s| s * KNOT).collect();
    let cables: Vec<f64> = [150.0, 300.0, 450.0, 600.0]
        .iter()
        .map(|c| c * FOOT)
        .collect();
    for turn_rate in [0.0, 0.5f64.to_radians()] {
        let chart =
            chart::towing_chart(&TowedSystem::default_system(), &speeds, &cables, turn_rate);
        assert_eq!(chart.points.len(), 16);
        for (i, _) in cables.iter().enumerate() {
            let curve: Vec<&TowingPoint> = chart.curve(i).iter().map(values).collect();
            let depth: Vec<f64> = curve.iter().map(|v| -v.body_depth).collect();
            assert!(increasing(&depth), "depth falls with speed: {depth:?}");
            let tension: Vec<f64> = curve.iter().map(|v| v.towpoint_tension).collect();
            assert!(
                increasing(&tension),
                "tension grows with speed: {tension:?}"
            );
        }
        for (j, _) in speeds.iter().enumerate() {
            let at_speed: Vec<&TowingPoint> = (0..cables.len())
                .map(|i| values(&chart.curve(i)[j]))
                .collect();
            let quantities: [fn(&TowingPoint) -> f64; 3] =
                [|v| v.body_depth, |v| v.body_layback, |v| v.towpoint_tension];
            for quantity in quantities {
                let xs: Vec<f64> = at_speed.iter().map(|v| quantity(v)).collect();
                assert!(increasing(&xs), "grows with cable: {xs:?}");
            }
        }
    }
}

#[test]
fn the_neutral_array_streams_level_below_the_body_in_straight_tow() {
    // Default system (paper Table 2): a neutrally buoyant array and drogue behind a heavy
    // tether. In straight tow every load on the array is along the flow, so it lies level; the
    // tether's weight carries it below the body.
    let chart = chart::towing_chart(
        &TowedSystem::default_system(),
        &[12.0 * KNOT],
        &[400.0 * FOOT],
        0.0,
    );
    assert!(chart.has_array);
    let v = values(&chart.points[0]);
    let array = v.array.expect("the default system has an array");
    assert!(
        (array.head - array.tail).abs() < 1e-3 && (array.centre - array.head).abs() < 1e-3,
        "{array:?}"
    );
    assert!(
        array.head > v.body_depth,
        "{array:?} vs body {}",
        v.body_depth
    );
}

#[test]
fn points_too_slow_or_without_cable_in_the_water_are_missing_and_said() {
    let system = TowedSystem::default_system();
    // The solver's minimum is 1 kn; the default drum-to-water length is 10 ft.
    let chart = chart::towing_chart(
        &system,
        &[0.5 * KNOT, 10.0 * KNOT],
        &[5.0 * FOOT, 300.0 * FOOT],
        0.0,
    );
    let missing: Vec<&Missing> = chart
        .missing()
        .map(|p| p.outcome.as_ref().unwrap_err())
        .collect();
    assert_eq!(missing.len(), 3, "{missing:?}");
    assert!(matches!(missing[0], Missing::TooSlow { .. }));
    assert!(matches!(missing[1], Missing::CableTooShort { .. }));
    assert!(matches!(missing[2], Missing::TooSlow { .. }));
    assert!(chart.points[3].outcome.is_ok());
    let csv = chart::csv::chart_csv(
        &chart,
        chart::DisplayUnits {
            speed: chart::SpeedUnit::Knot,
            length: chart::LengthUnit::Foot,
        },
    );
    let lines: Vec<&str> = csv.lines().collect();
    assert!(
        lines[0]
            .starts_with("ship speed [kn],cable payed out [ft],turn rate [deg/s],body depth [ft]")
    );
    assert!(
        lines[0].ends_with("array tail depth [ft],missing"),
        "{}",
        lines[0]
    );
    assert!(
        lines[1].starts_with("0.5,5,0,,,") && lines[1].contains("too slow"),
        "{}",
        lines[1]
    );
    assert!(lines[2].contains("cable too short"), "{}", lines[2]);
    assert!(
        lines[4].starts_with("10,300,0,") && lines[4].ends_with(','),
        "{}",
        lines[4]
    );
}

/// The body depth (or layback) a forward solve gives at `cable` [m].
fn forward(target: Target, speed: f64, turn_rate: f64, cable: f64) -> f64 {
    let solution = SteadySolver::new(TowedSystem::default_system())
        .solve_cold(&Condition {
            ship_speed: speed,
            turn_rate,
            cable_payed_out: cable,
        })
        .expect("the forward solve");
    target.of(&solution)
}

#[test]
fn the_cable_found_for_a_depth_or_layback_gives_it_solved_forward_again() {
    let system = TowedSystem::default_system();
    for (target, speed, turn_rate) in [
        (Target::Depth(80.0), 12.0 * KNOT, 0.0),
        (Target::Layback(120.0), 12.0 * KNOT, 0.0),
        (Target::Depth(40.0), 18.0 * KNOT, 0.0),
        (Target::Depth(60.0), 12.0 * KNOT, 0.5f64.to_radians()),
    ] {
        let found = chart::cable_for(&system, target, speed, turn_rate)
            .unwrap_or_else(|e| panic!("{target:?}: {e}"));
        let again = forward(target, speed, turn_rate, found.cable_payed_out);
        assert!(
            (again - target.value()).abs() < 1e-6,
            "{target:?} at {speed} m/s, {turn_rate} rad/s: cable {} m gives {again} m",
            found.cable_payed_out
        );
        assert!(
            found.cable_payed_out > system.ship.drum_to_water
                && found.cable_payed_out <= system.max_cable_payed_out()
        );
    }
}

#[test]
fn a_depth_beyond_the_cable_on_the_drum_names_the_reachable_range() {
    let system = TowedSystem::default_system();
    let speed = 12.0 * KNOT;
    let e = chart::cable_for(&system, Target::Depth(170.0), speed, 0.0).unwrap_err();
    let InverseError::Unreachable {
        reachable,
        cable,
        whole_drum,
        ..
    } = e
    else {
        panic!("unexpected {e:?}");
    };
    assert!(whole_drum);
    assert_eq!(cable.1, system.max_cable_payed_out());
    let deepest = forward(Target::Depth(0.0), speed, 0.0, system.max_cable_payed_out());
    assert!(
        (reachable.1 - deepest).abs() < 1e-9 && reachable.0 < 0.1,
        "{reachable:?}"
    );
    let message = e.to_string();
    assert!(
        message.contains("body depth 170 m cannot be had"),
        "{message}"
    );
    assert!(message.contains(&format!("{:.3}] m", deepest)), "{message}");
    let e = chart::cable_for(&system, Target::Layback(-1.0), speed, 0.0).unwrap_err();
    assert!(
        e.to_string()
            .contains("body layback -1 m is outside the allowed range (0, inf)")
    );
    let e = chart::cable_for(&system, Target::Depth(50.0), 0.5 * KNOT, 0.0).unwrap_err();
    assert!(e.to_string().contains("below the solver's minimum"), "{e}");
}

// ---- the axes ---------------------------------------------------------------------------

const LIMITS: SweepLimits = SweepLimits {
    max: 600.0 * FOOT,
    max_count: 100,
};

#[test]
fn a_range_in_feet_gives_every_step_from_start_to_end_in_metres() {
    let sweep = parse_sweep("--cable", "100ft:600ft:50ft", Quantity::Length, LIMITS).unwrap();
    assert_eq!(sweep.values.len(), 11);
    assert_eq!(sweep.unit_symbol, "ft");
    assert_eq!(sweep.length_unit(), LengthUnit::Foot);
    assert!((sweep.values[0] - 100.0 * FOOT).abs() < 1e-12);
    assert!((sweep.values[10] - 600.0 * FOOT).abs() < 1e-12);
}

#[test]
fn a_speed_range_in_knots_and_a_single_value() {
    let limits = SweepLimits {
        max: 60.0 * KNOT,
        max_count: 100,
    };
    let sweep = parse_sweep("--speeds", "4kn:20kn:0.5kn", Quantity::Speed, limits).unwrap();
    assert_eq!(sweep.values.len(), 33);
    assert_eq!(sweep.speed_unit(), SpeedUnit::Knot);
    assert!((sweep.values[32] - 20.0 * KNOT).abs() < 1e-12);
    let one = parse_sweep("--speeds", "7.5m/s", Quantity::Speed, limits).unwrap();
    assert_eq!(one.values, vec![7.5]);
    assert_eq!(one.speed_unit(), SpeedUnit::MetrePerSecond);
}

#[test]
fn a_value_beyond_the_limit_is_refused_naming_it_and_the_range() {
    let e = parse_sweep("--cable", "100ft:700ft:50ft", Quantity::Length, LIMITS).unwrap_err();
    let message = e.to_string();
    assert!(
        message.contains("--cable") && message.contains("700ft") && message.contains("(0, 600] ft"),
        "{message}"
    );
    let e = parse_sweep("--cable", "-5m", Quantity::Length, LIMITS).unwrap_err();
    assert!(
        e.to_string()
            .contains("-5m is outside the allowed range (0, 182.88] m"),
        "{e}"
    );
}

#[test]
fn too_many_values_a_reversed_range_and_a_bad_step_are_refused() {
    let e = parse_sweep("--cable", "1m:150m:0.001m", Quantity::Length, LIMITS).unwrap_err();
    assert!(
        e.to_string()
            .contains("gives 149001 values, more than the 100 allowed"),
        "{e}"
    );
    let e = parse_sweep("--cable", "1m:2m:1e-300m", Quantity::Length, LIMITS).unwrap_err();
    assert!(e.to_string().contains("gives 1e300 values"), "{e}");
    let e = parse_sweep("--cable", "150m:100m:1m", Quantity::Length, LIMITS).unwrap_err();
    assert!(
        e.to_string().contains("end 100m is below start 150m"),
        "{e}"
    );
    let e = parse_sweep("--cable", "100m:150m:0m", Quantity::Length, LIMITS).unwrap_err();
    assert!(e.to_string().contains("step 0m"), "{e}");
    let e = parse_sweep("--cable", "100m:150m", Quantity::Length, LIMITS).unwrap_err();
    assert!(
        e.to_string()
            .contains("neither one value nor start:end:step"),
        "{e}"
    );
    let e = parse_sweep("--cable", "100furlong", Quantity::Length, LIMITS).unwrap_err();
    assert!(e.to_string().contains("unknown unit"), "{e}");
}

// ---- the commands ------------------------------------------------------------------------

fn towsim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_towsim"))
        .args(args)
        .output()
        .expect("towsim runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("towsim-charts-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    dir
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// The README's "Towing charts" section's `towsim` commands, as argument lists.
fn readme_commands() -> Vec<Vec<String>> {
    let readme = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md"))
        .expect("README.md");
    let section = readme
        .split("\n## ")
        .find(|s| s.starts_with("Towing charts"))
        .expect("a Towing charts section in the README");
    section
        .lines()
        .filter_map(|line| line.split_once("--bin towsim -- "))
        .map(|(_, args)| {
            let args = args.split('#').next().unwrap_or("");
            args.split_whitespace().map(str::to_string).collect()
        })
        .collect()
}

#[test]
fn the_readme_commands_run_and_the_committed_chart_is_current() {
    let commands = readme_commands();
    assert!(commands.iter().any(|c| c[0] == "chart") && commands.iter().any(|c| c[0] == "solve"));
    let dir = scratch("readme");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for command in &commands {
        // The README writes under docs/; the test writes to a scratch directory.
        let mut args = command.clone();
        let mut written = None;
        for i in 0..args.len() {
            if (args[i] == "-o" || args[i] == "--plot") && i + 1 < args.len() {
                let committed = root.join(&args[i + 1]);
                let scratch = dir.join(committed.file_name().expect("a file name"));
                if args[i] == "-o" {
                    written = Some((committed, scratch.clone()));
                }
                args[i + 1] = scratch.display().to_string();
            }
        }
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = towsim(&refs);
        assert!(
            out.status.success(),
            "towsim {command:?}: {}",
            text(&out.stderr)
        );
        // The committed chart is the one the command draws now (its numbers; the picture is
        // drawn from them).
        if let Some((committed, scratch)) = written
            && committed.starts_with(root.join("docs"))
        {
            let now = std::fs::read_to_string(&scratch).expect("the CSV written");
            let then = std::fs::read_to_string(&committed).unwrap_or_default();
            assert!(
                now == then,
                "{} is stale: rerun `cargo run --release --bin towsim -- {}` and commit it with \
                 its PNG",
                committed.display(),
                command.join(" ")
            );
            assert!(scratch.with_extension("png").exists());
        }
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn chart_writes_the_csv_and_png_and_solve_finds_the_cable_for_a_depth() {
    let dir = scratch("cli");
    let csv = dir.join("chart.csv");
    let out = towsim(&[
        "chart",
        "--speeds",
        "0.5kn:12.5kn:4kn",
        "--cable",
        "100m:150m:50m",
        "--turn-rate",
        "0.3deg/s",
        "-o",
        csv.to_str().expect("UTF-8"),
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let table = std::fs::read_to_string(&csv).expect("the CSV");
    assert_eq!(table.lines().count(), 1 + 8);
    assert!(table.starts_with("ship speed [kn],cable payed out [m],turn rate [deg/s]"));
    assert!(
        table
            .lines()
            .nth(1)
            .expect("a row")
            .starts_with("0.5,100,0.3,,")
    );
    let png = std::fs::read(csv.with_extension("png")).expect("the PNG");
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let stderr = text(&out.stderr);
    assert!(stderr.contains("8 points solved") && stderr.contains("2 without a solution"));
    assert!(
        stderr.contains("missing: 0.5 kn, 100 m: too slow"),
        "{stderr}"
    );

    let out = towsim(&["solve", "--depth", "80m", "--speed", "12kn", "--json"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert!((json["body_depth_m"].as_f64().expect("a depth") - 80.0).abs() < 1e-6);

    for (args, says) in [
        (
            &["solve", "--depth", "170m", "--speed", "12kn"][..],
            "--depth 170m cannot be had at 12 kn in straight tow: the body depth runs from",
        ),
        (
            &["chart", "--cable", "100ft:900ft:50ft", "-o", "x.csv"][..],
            "--cable: end 900ft is outside the allowed range (0, 610] ft",
        ),
        (
            &["chart", "--speeds", "1kn:60kn:0.001kn", "-o", "x.csv"][..],
            "--speeds: '1kn:60kn:0.001kn' gives 59001 values, more than the 1000 allowed",
        ),
        (
            &["chart", "--turn-rate", "12deg/s", "-o", "x.csv"][..],
            "--turn-rate: 12deg/s is outside the allowed range [-10, 10] deg/s",
        ),
    ] {
        let out = towsim(args);
        assert!(!out.status.success(), "{args:?}");
        assert!(
            text(&out.stderr).contains(says),
            "{args:?}: {}",
            text(&out.stderr)
        );
    }
    let _ = std::fs::remove_dir_all(dir);
}
