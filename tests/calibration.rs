//! Calibration from synthetic sea trials: the dynamic model of a perturbed system, with the
//! static offset and current USS Brown's trials found (paper Sec. 11: 4.69 deg; 1.13 kn setting
//! toward 346 deg) through Version C, flown through the paper's master maneuver and recorded as
//! paper Table 6 says (headings to 1 deg, speed to 1 kn, depth to 1 ft, every 2 s or 30 s).
//! The calibration starts from the default system and must find the values the log was made
//! with.

use std::sync::OnceLock;
use towsim::TowedSystem;
use towsim::calibration::parameters::{system_value, with_system_value};
use towsim::calibration::synthetic::{Recording, master_maneuver, trial_log};
use towsim::calibration::{Mode, Setup, TrialLog, calibrate, parse_fit, report};
use towsim::corrections::{OceanCurrent, SeaTrialCorrections};
use towsim::turn_rate::TurnFilterConstants;
use towsim::units::{FOOT, KNOT};

/// USS Brown's static offset (paper Sec. 11) [deg].
const OFFSET_DEG: f64 = 4.69;
/// USS Brown's current (paper Sec. 11) [kn] and the direction it sets toward [deg].
const CURRENT_KN: f64 = 1.13;
const CURRENT_DIRECTION_DEG: f64 = 346.0;
/// The perturbed system's faired-cable normal drag (the default's 0.05 plus 40 %).
const TRUE_CABLE_DRAG: f64 = 0.07;

fn true_system() -> TowedSystem {
    with_system_value(
        &TowedSystem::default_system(),
        "cable.normal_drag_coefficient",
        TRUE_CABLE_DRAG,
    )
    .unwrap()
}

fn true_corrections() -> SeaTrialCorrections {
    SeaTrialCorrections {
        static_offset: OFFSET_DEG.to_radians(),
        current: Some(OceanCurrent {
            speed_difference: CURRENT_KN * KNOT,
            direction: CURRENT_DIRECTION_DEG.to_radians(),
        }),
    }
}

/// The master maneuver at 15 kn with 520 ft payed out, recorded every 2 s (once per process).
fn master_log_text() -> &'static str {
    static TEXT: OnceLock<String> = OnceLock::new();
    TEXT.get_or_init(|| {
        trial_log(
            &true_system(),
            &master_maneuver(),
            15.0 * KNOT,
            520.0 * FOOT,
            &true_corrections(),
            &Recording::table6(2.0),
        )
        .expect("the dynamic model flies the master maneuver")
    })
}

/// The rows of the 2 s log whose time passes `keep`.
fn rows_where(keep: impl Fn(f64) -> bool) -> String {
    let mut lines = master_log_text().lines();
    let mut out = String::from(lines.next().unwrap());
    out.push('\n');
    for line in lines {
        let t: f64 = line.split(',').next().unwrap().parse().unwrap();
        if keep(t) {
            out += line;
            out.push('\n');
        }
    }
    out
}

fn setup(system: TowedSystem, mode: Mode, fit: &str) -> Setup {
    let parameters = fit
        .split(',')
        .flat_map(|f| parse_fit(f, &system).unwrap())
        .collect();
    Setup {
        system,
        filter: TurnFilterConstants::default(),
        mode,
        parameters,
        max_iterations: 30,
    }
}

fn estimate(c: &towsim::calibration::Calibration, name: &str) -> (f64, (f64, f64)) {
    let e = c
        .estimates
        .iter()
        .find(|e| e.parameter.key.name() == name)
        .unwrap();
    (e.value, e.interval95)
}

fn angle_error_deg(a: f64, b_deg: f64) -> f64 {
    towsim::turn_rate::wrap_difference(a - b_deg.to_radians())
        .to_degrees()
        .abs()
}

#[test]
fn fast_mode_recovers_offset_current_and_cable_drag_from_the_master_maneuver() {
    let log = TrialLog::parse(master_log_text(), "master.csv").unwrap();
    let setup = setup(
        TowedSystem::default_system(),
        Mode::Fast,
        "staticOffset,current,cable.normal_drag_coefficient",
    );
    let c = calibrate(&log, &setup, &|_| {}).unwrap();
    let (offset, offset_interval) = estimate(&c, "staticOffset");
    let (speed, _) = estimate(&c, "current.speedDifference");
    let (direction, _) = estimate(&c, "current.direction");
    let (drag, drag_interval) = estimate(&c, "cable.normal_drag_coefficient");
    let summary = format!(
        "offset {:.3} deg {:?}, current {:.3} kn toward {:.1} deg, drag {drag:.4} {drag_interval:?}, \
         RMS {:.3} -> {:.3} deg, {} runs, {}",
        offset.to_degrees(),
        (
            offset_interval.0.to_degrees(),
            offset_interval.1.to_degrees()
        ),
        speed / KNOT,
        direction.to_degrees(),
        towsim::calibration::estimate::rms(&c.residual_before).to_degrees(),
        towsim::calibration::estimate::rms(&c.residual_after).to_degrees(),
        c.simulations,
        c.termination
    );
    eprintln!("{summary}");
    // Tolerances: the fast mode is not the dynamic model that wrote the log (its transients
    // into and out of turns differ by up to 3 deg), and the log is coarse.
    assert!((offset.to_degrees() - OFFSET_DEG).abs() < 0.3, "{summary}");
    assert!((speed / KNOT - CURRENT_KN).abs() < 0.15, "{summary}");
    assert!(
        angle_error_deg(direction, CURRENT_DIRECTION_DEG) < 8.0,
        "{summary}"
    );
    assert!(
        (drag - TRUE_CABLE_DRAG).abs() < 0.2 * TRUE_CABLE_DRAG,
        "{summary}"
    );
    assert!(
        offset_interval.0 < offset && offset < offset_interval.1,
        "{summary}"
    );
    let after = towsim::calibration::estimate::rms(&c.residual_after);
    let before = towsim::calibration::estimate::rms(&c.residual_before);
    assert!(
        after < 0.25 * before && after.to_degrees() < 1.0,
        "{summary}"
    );
    assert!(c.not_identifiable.is_empty(), "{:?}", c.not_identifiable);

    // The report: estimates keyed by the FMU's and the system file's names, each exactly
    // value, unit and interval95; a before/after row for each leg and turn.
    let json = report::report_json(&c, &log, Mode::Fast, "2026-01-01T00:00:00Z");
    let estimates = json["estimates"].as_object().unwrap();
    for (name, unit) in [
        ("staticOffset", "deg"),
        ("current.speedDifference", "kn"),
        ("current.direction", "deg"),
        ("cable.normal_drag_coefficient", "-"),
    ] {
        let e = estimates[name].as_object().unwrap();
        assert_eq!(e.len(), 3, "{name}: {e:?}");
        assert_eq!(e["unit"], unit);
        let interval = e["interval95"].as_array().unwrap();
        let value = e["value"].as_f64().unwrap();
        assert!(interval[0].as_f64().unwrap() <= value && value <= interval[1].as_f64().unwrap());
    }
    assert!(
        (estimates["staticOffset"]["value"].as_f64().unwrap() - offset.to_degrees()).abs() < 1e-9
    );
    let segments = json["segments"].as_array().unwrap();
    let legs = segments.iter().filter(|s| s["kind"] == "leg").count();
    let full_turns = segments.iter().filter(|s| s["kind"] == "full turn").count();
    assert!(legs >= 4, "{segments:?}");
    assert_eq!(full_turns, 6, "{segments:?}");

    // The calibrated system file loads, carries the fitted drag with a comment, and names the
    // FMU parameters.
    let system = TowedSystem::default_system();
    let text =
        report::calibrated_system_toml(&c, &system, &log, Mode::Fast, "2026-01-01T00:00:00Z");
    let back = TowedSystem::from_toml_str(&text, "calibrated.toml").unwrap();
    assert_eq!(
        system_value(&back, "cable.normal_drag_coefficient").unwrap(),
        drag
    );
    let drag_line = text
        .lines()
        .find(|l| {
            l.starts_with("normal_drag_coefficient") && l.contains("calibrated from master.csv")
        })
        .unwrap_or_else(|| panic!("{text}"));
    assert!(drag_line.contains("95 % interval"), "{drag_line}");
    assert!(text.contains("# staticOffset = "), "{text}");
}

#[test]
fn dynamic_mode_recovers_offset_and_current_from_a_30_s_log() {
    // Every 15th row of the 2 s log: Table 6's 30 s interval.
    let text = rows_where(|t| (t / 30.0 - (t / 30.0).round()).abs() < 1e-6);
    let log = TrialLog::parse(&text, "master-30s.csv").unwrap();
    assert!(log.len() < 260, "{}", log.len());
    let setup = setup(true_system(), Mode::Dynamic, "staticOffset,current");
    let c = calibrate(&log, &setup, &|_| {}).unwrap();
    let (offset, _) = estimate(&c, "staticOffset");
    let (speed, speed_interval) = estimate(&c, "current.speedDifference");
    let (direction, _) = estimate(&c, "current.direction");
    let summary = format!(
        "offset {:.3} deg, current {:.3} kn {:?} toward {:.1} deg, RMS after {:.3} deg, {} runs",
        offset.to_degrees(),
        speed / KNOT,
        (speed_interval.0 / KNOT, speed_interval.1 / KNOT),
        direction.to_degrees(),
        towsim::calibration::estimate::rms(&c.residual_after).to_degrees(),
        c.simulations
    );
    eprintln!("{summary}");
    // The model is the one that wrote the log: only the recording's coarseness remains.
    assert!((offset.to_degrees() - OFFSET_DEG).abs() < 0.2, "{summary}");
    assert!((speed / KNOT - CURRENT_KN).abs() < 0.1, "{summary}");
    assert!(
        angle_error_deg(direction, CURRENT_DIRECTION_DEG) < 5.0,
        "{summary}"
    );
    // Offset and current need no new model run: one run for the whole fit.
    assert_eq!(c.simulations, 1, "{summary}");
}

#[test]
fn one_straight_leg_cannot_separate_the_offset_from_the_current() {
    // The first leg alone (north, 300 s): the current's effect on one heading is a constant,
    // like the offset.
    let log = TrialLog::parse(&rows_where(|t| t < 300.0), "north-leg.csv").unwrap();
    let setup = setup(
        TowedSystem::default_system(),
        Mode::Fast,
        "staticOffset,current",
    );
    let c = calibrate(&log, &setup, &|_| {}).unwrap();
    let named = |a: &str, b: &str| {
        c.not_identifiable
            .iter()
            .any(|n| n.parameters.iter().any(|p| p == a) && n.parameters.iter().any(|p| p == b))
    };
    assert!(
        named("staticOffset", "current.speedDifference"),
        "{:?}",
        c.not_identifiable
    );
    // The offset and current together still explain the leg.
    assert!(towsim::calibration::estimate::rms(&c.residual_after).to_degrees() < 0.6);
}

/// The master maneuver's last part: the full circles at 1 deg/s to starboard and to port
/// from the 150 s straight leg before them (the body settled: some three transit times) [s].
const ONE_DEGREE_CIRCLES_FROM: f64 = 6090.0;

#[test]
fn dynamic_mode_recovers_the_cable_drag_offset_and_current_from_the_one_degree_circles() {
    // The drag sets how far the body swings out in a turn; the circles turn the ship through
    // every heading, which separates the current from the offset. A model run per
    // Levenberg-Marquardt step and one per Jacobian column, each some 1200 s of the 2 s log.
    let log = TrialLog::parse(
        &rows_where(|t| t >= ONE_DEGREE_CIRCLES_FROM),
        "master-circles.csv",
    )
    .unwrap();
    let setup = setup(
        TowedSystem::default_system(),
        Mode::Dynamic,
        "staticOffset,current,cable.normal_drag_coefficient",
    );
    let c = calibrate(&log, &setup, &|_| {}).unwrap();
    let (drag, interval) = estimate(&c, "cable.normal_drag_coefficient");
    let (offset, _) = estimate(&c, "staticOffset");
    let (speed, _) = estimate(&c, "current.speedDifference");
    let (direction, _) = estimate(&c, "current.direction");
    let summary = format!(
        "drag {drag:.4} {interval:?}, offset {:.3} deg, current {:.3} kn toward {:.1} deg, \
         {} runs",
        offset.to_degrees(),
        speed / KNOT,
        direction.to_degrees(),
        c.simulations
    );
    eprintln!("{summary}");
    // The log's own coarseness (headings to 1 deg) is what is left.
    assert!(
        (drag - TRUE_CABLE_DRAG).abs() < 0.1 * TRUE_CABLE_DRAG,
        "{summary}"
    );
    assert!(
        interval.0 < TRUE_CABLE_DRAG && TRUE_CABLE_DRAG < interval.1,
        "{summary}"
    );
    assert!((offset.to_degrees() - OFFSET_DEG).abs() < 0.2, "{summary}");
    assert!((speed / KNOT - CURRENT_KN).abs() < 0.1, "{summary}");
    assert!(
        angle_error_deg(direction, CURRENT_DIRECTION_DEG) < 5.0,
        "{summary}"
    );
}

/// The same fit over the whole master maneuver: a model run per Jacobian column and step over
/// two hours of log (13 runs, about 25 s of CPU). `cargo test --release --test calibration --
/// --ignored`.
#[test]
#[ignore = "a minute: dynamic-mode coefficient fit over the whole two-hour master maneuver"]
fn dynamic_mode_recovers_the_cable_drag_too() {
    let log = TrialLog::parse(master_log_text(), "master.csv").unwrap();
    let setup = setup(
        TowedSystem::default_system(),
        Mode::Dynamic,
        "staticOffset,current,cable.normal_drag_coefficient",
    );
    let c = calibrate(&log, &setup, &|p| eprintln!("{p:?}")).unwrap();
    let (drag, interval) = estimate(&c, "cable.normal_drag_coefficient");
    eprintln!("drag {drag} {interval:?}");
    assert!((drag - TRUE_CABLE_DRAG).abs() < 0.1 * TRUE_CABLE_DRAG);
    let (offset, _) = estimate(&c, "staticOffset");
    assert!((offset.to_degrees() - OFFSET_DEG).abs() < 0.2);
}
