//! Fast mode (docs/physics.md Secs. 6-8, docs/interface.md Sec. 5.3) through the model instance,
//! the safe Rust the C functions call: the two-stage filter's independence of the communication
//! step, the 360/0 crossing, trial-quantised headings, Versions B and C against hand-computed
//! values, the metamodel envelope, metamodel files, agreement with accurate mode and the FMU state.
//! The metamodel is the shipped one, `fmu-build/resources/default-metamodel.json`.

use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use towsim::corrections::current_corrected;
use towsim::fmi::Status;
use towsim::fmi::variables::{
    FAST_DH_PAPER_DEGREE2, FAST_DH_PAPER_DEGREE4, FAST_DH_TABLE, MODE_ACCURATE, MODE_FAST,
    OUTSIDE_ACCURATE, OUTSIDE_CLAMP, OUTSIDE_ERROR, SOURCE_YAW_RATE, VarId,
};
use towsim::fmi::{Fmi2Model, Instance, LogSink, Standard};
use towsim::metamodel::Metamodel;
use towsim::units::{FOOT, KNOT};

type Messages = Arc<Mutex<Vec<(Status, String)>>>;

const DEG: f64 = std::f64::consts::PI / 180.0;
/// The trials' operating point (docs/physics.md Sec. 12).
const TRIAL_SPEED: f64 = 15.0 * KNOT;
const TRIAL_CABLE_PAYED_OUT: f64 = 520.0 * FOOT;

fn resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu-build/resources")
}

fn shipped_metamodel() -> Metamodel {
    let path = resources().join("default-metamodel.json");
    Metamodel::from_json(&std::fs::read_to_string(&path).unwrap(), "shipped").unwrap()
}

fn vr(id: VarId) -> u32 {
    id.variable().value_reference
}

/// An instance with the FMU's resources directory and a logger that keeps every message.
fn instance_with(resource_dir: Option<PathBuf>) -> (Instance, Messages) {
    let messages: Messages = Arc::default();
    let sink = messages.clone();
    let logger: LogSink = Box::new(move |status, _category, message| {
        sink.lock().unwrap().push((status, message.to_string()));
    });
    (
        Instance::new(Standard::Fmi2, resource_dir, Some(logger), false),
        messages,
    )
}

fn instance() -> (Instance, Messages) {
    instance_with(Some(resources()))
}

fn warnings(messages: &Messages) -> Vec<String> {
    messages
        .lock()
        .unwrap()
        .iter()
        .filter(|(s, _)| *s == Status::Warning)
        .map(|(_, m)| m.clone())
        .collect()
}

fn last_error(messages: &Messages) -> String {
    messages
        .lock()
        .unwrap()
        .iter()
        .rev()
        .find(|(s, _)| *s >= Status::Error)
        .map(|(_, m)| m.clone())
        .unwrap_or_default()
}

fn real(inst: &mut Instance, id: VarId) -> f64 {
    inst.get_real(vr(id)).unwrap()
}

/// Sets the trial operating point and the given parameters in initialization mode and leaves
/// it; panics unless that succeeds.
fn start(inst: &mut Instance, mode: i32, yaw_rate_source: bool, filter: bool) {
    assert_eq!(inst.set_integer(vr(VarId::Mode), mode), Status::Ok);
    if yaw_rate_source {
        assert_eq!(
            inst.set_integer(vr(VarId::TurnRateSource), SOURCE_YAW_RATE),
            Status::Ok
        );
    }
    assert_eq!(inst.set_boolean(vr(VarId::TurnFilter), filter), Status::Ok);
    assert_eq!(inst.set_real(vr(VarId::ShipSpeed), TRIAL_SPEED), Status::Ok);
    assert_eq!(
        inst.set_real(vr(VarId::CablePayedOut), TRIAL_CABLE_PAYED_OUT),
        Status::Ok
    );
    assert_eq!(inst.setup_experiment(0.0, None), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    let status = inst.exit_initialization_mode();
    assert!(status <= Status::Warning, "exit initialization: {status:?}");
}

/// Flies `duration` [s] in steps of `h` [s] with `ship.heading` = `heading(t)` set at each
/// step's start; returns (time, headingDifference) after every step.
fn fly(
    inst: &mut Instance,
    h: f64,
    duration: f64,
    heading: impl Fn(f64) -> f64,
) -> Vec<(f64, f64)> {
    let steps = (duration / h).round() as usize;
    (0..steps)
        .map(|k| {
            let t = inst.time();
            // The heading is a function of the nominal time, so that every step size sees the
            // same samples at the times they share.
            let nominal = k as f64 * h;
            assert_eq!(
                inst.set_real(vr(VarId::ShipHeading), heading(nominal)),
                Status::Ok
            );
            let status = inst.do_step(t, h);
            assert!(status <= Status::Warning, "step at {t}: {status:?}");
            (nominal + h, real(inst, VarId::HeadingDifference))
        })
        .collect()
}

/// Heading [rad] of a maneuver: straight at t < 0, a starboard turn at 0.8 deg/s from t = 0,
/// out of it at 150 s, and a port turn at 0.5 deg/s from 200 s (rate changes at whole
/// seconds, which every step size samples).
fn maneuver_heading(t: f64) -> f64 {
    let rate = |t: f64| {
        if t < 150.0 {
            0.8
        } else if t < 200.0 {
            0.0
        } else {
            -0.5
        }
    };
    // Integral of the piecewise-constant rate.
    let mut heading = 0.0;
    let mut at = 0.0;
    for end in [150.0, 200.0, f64::INFINITY] {
        let to = t.min(end);
        if to > at {
            heading += rate(at) * (to - at);
        }
        at = end;
        if t <= end {
            break;
        }
    }
    heading * DEG
}

#[test]
fn filtered_dh_does_not_depend_on_the_communication_step_after_the_first_minute() {
    // docs/physics.md Sec. 8.2: each stage is defined in continuous time, so steps of 0.01,
    // 0.2 and 1 s must give DH within 0.05 deg after the first minute.
    let run = |h: f64| {
        let (mut inst, _) = instance();
        start(&mut inst, MODE_FAST, false, true);
        fly(&mut inst, h, 300.0, maneuver_heading)
    };
    let coarse = run(1.0);
    for h in [0.01, 0.2] {
        let fine = run(h);
        let per_second = (1.0 / h).round() as usize;
        let mut worst: f64 = 0.0;
        for (k, &(t, dh)) in coarse.iter().enumerate() {
            // One step after the ship changes its rate (150 and 200 s), a 1 s step can only
            // have held the rate of the interval before: no causal estimate from headings
            // knows the rate over a step before its end. From the next step on, the filter
            // has the exact rate again, and the stages are exact whatever the step.
            let just_changed = [150.0, 200.0].iter().any(|&c| t > c && t <= c + 1.0 + 1e-9);
            if t <= 60.0 || just_changed {
                continue;
            }
            let (tf, dhf) = fine[(k + 1) * per_second - 1];
            assert!((tf - t).abs() < 1e-9);
            worst = worst.max((dh - dhf).abs());
        }
        assert!(
            worst < 0.05 * DEG,
            "step {h} s against 1 s: {} deg",
            worst / DEG
        );
    }
}

#[test]
fn heading_crossing_north_gives_no_spike_in_dh() {
    // docs/physics.md Sec. 8.1: the heading difference is wrapped into (-180, 180] deg.
    let run = |wrapped: bool| {
        let (mut inst, _) = instance();
        assert_eq!(
            inst.set_real(vr(VarId::ShipHeading), 330.0 * DEG),
            Status::Ok
        );
        start(&mut inst, MODE_FAST, false, true);
        fly(&mut inst, 0.2, 120.0, |t| {
            let h = 330.0 * DEG + 0.8 * DEG * t;
            if wrapped {
                h.rem_euclid(std::f64::consts::TAU)
            } else {
                h
            }
        })
    };
    let (wrapped, unwrapped) = (run(true), run(false));
    for (a, b) in wrapped.iter().zip(&unwrapped) {
        assert!((a.1 - b.1).abs() < 1e-12, "{a:?} vs {b:?}");
    }
    // A filtered entry into a steady turn: DH grows monotonically (a wrap taken as a turn
    // would be a -1800 deg/s rate, clamped to the envelope, and DH would swing to port).
    for pair in wrapped.windows(2) {
        assert!(pair[1].1 >= pair[0].1 - 1e-12, "{pair:?}");
    }
}

#[test]
fn heading_quantised_to_1_deg_at_2_s_sampling_gives_a_smooth_dh() {
    // docs/physics.md Sec. 8 and Sec. 12 (USS Brown): headings of 1 deg resolution every 2 s; the
    // FMU stepped at the production rate of 0.2 s sees the heading jump by 1 deg now and
    // then, a raw rate of 0, 5 or 10 deg/s. "Smooth": after the filter has settled (60 s),
    // the largest change of DH between consecutive 0.2 s steps is under 0.9 deg and under a
    // twentieth of the unfiltered one (which jumps between straight tow and the envelope's
    // 1 deg/s turn, about 30 deg). The bound was 0.75 deg, set with the provisional constants
    // (release 0.15 transit times, 3 s here); the constants re-tuned for the calibrated default
    // system (stage 1 0.605, stage 2 0.084 / 0.084 transit times, 12 s and 1.7 s here) pass the
    // quicker second stage's steps of 1 deg headings more: 0.84 deg, so the bound is 0.9 deg.
    let rate = 0.6; // deg/s
    let quantised = |t: f64| {
        let sampled_at = (t / 2.0).floor() * 2.0;
        (rate * sampled_at).floor() * DEG
    };
    let run = |filter: bool| {
        let (mut inst, _) = instance();
        start(&mut inst, MODE_FAST, false, filter);
        fly(&mut inst, 0.2, 300.0, quantised)
    };
    let largest_change = |dh: &[(f64, f64)]| {
        dh.windows(2)
            .filter(|w| w[0].0 > 60.0)
            .map(|w| (w[1].1 - w[0].1).abs())
            .fold(0.0, f64::max)
    };
    let filtered = largest_change(&run(true));
    let raw = largest_change(&run(false));
    assert!(
        filtered < 0.9 * DEG && filtered < raw / 20.0,
        "filtered: {} deg, unfiltered {} deg",
        filtered / DEG,
        raw / DEG
    );
    assert!(raw > 10.0 * DEG, "unfiltered: {} deg", raw / DEG);
}

#[test]
fn version_c_matches_hand_computed_values() {
    // docs/physics.md Sec. 7, Eqs. 41-45, evaluated by hand:
    // Hs = 30 deg, DH' = 10 + 4.75 = 14.75 deg, so Hf' = 15.25 deg; theta_c = 50 deg, so
    // u = 34.75 deg; dUc / U = 1.95 kn / 15 kn = 0.13:
    // a = atan(0.13 sin 34.75 / (1 + 0.13 cos 34.75)) = atan(0.074101 / 1.106810)
    //   = 3.830153 deg; DH'' = 14.75 - 3.830153 = 10.919847 deg.
    let dh = current_corrected(
        14.75 * DEG,
        30.0 * DEG,
        15.0 * KNOT,
        50.0 * DEG,
        1.95 * KNOT,
    );
    assert!((dh / DEG - 10.919847).abs() < 1e-6, "{}", dh / DEG);
    // A port turn (Brown's current, 346 deg, 1.13 kn): Hs = 350, DH = -8, DH' = -3.25 deg,
    // Hf' = 353.25, u = -7.25 deg; a = atan(0.075333 sin(-7.25) / (1 + 0.075333 cos 7.25))
    // = -0.506821 deg; DH'' = -3.25 + 0.506821 = -2.743179 deg.
    let dh = current_corrected(
        -3.25 * DEG,
        350.0 * DEG,
        15.0 * KNOT,
        346.0 * DEG,
        1.13 * KNOT,
    );
    assert!((dh / DEG + 2.743179).abs() < 1e-6, "{}", dh / DEG);
    // u = 90 deg: a = atan(dUc / U) = atan(0.13) = 7.406912 deg.
    let dh = current_corrected(
        14.75 * DEG,
        30.0 * DEG,
        15.0 * KNOT,
        (15.25 + 90.0) * DEG,
        1.95 * KNOT,
    );
    assert!((dh / DEG - (14.75 - 7.406912)).abs() < 1e-6, "{}", dh / DEG);
}

#[test]
fn fast_mode_applies_versions_b_and_c_as_written() {
    // Version B: DH' = DH + staticOffset; Version C on DH' (docs/physics.md Sec. 7), here with the
    // current setting 90 deg to starboard of the body, where a = atan(dUc / U).
    let (mut inst, _) = instance();
    assert_eq!(inst.set_real(vr(VarId::ShipYawRate), 0.5 * DEG), Status::Ok);
    assert_eq!(
        inst.set_real(vr(VarId::ShipHeading), 30.0 * DEG),
        Status::Ok
    );
    assert_eq!(
        inst.set_real(vr(VarId::StaticOffset), 4.0 * DEG),
        Status::Ok
    );
    start(&mut inst, MODE_FAST, true, false);
    let symmetric = real(&mut inst, VarId::HeadingDifferenceSymmetric);
    let offset = real(&mut inst, VarId::HeadingDifference);
    assert!((offset - (symmetric + 4.0 * DEG)).abs() < 1e-15);
    // Current at u = 90 deg from the Version B body heading.
    let body = 30.0 * DEG - offset;
    let difference = 1.95 * KNOT;
    assert_eq!(
        inst.set_boolean(vr(VarId::CurrentCorrection), true),
        Status::Ok
    );
    assert_eq!(
        inst.set_real(vr(VarId::CurrentDirection), body + 90.0 * DEG),
        Status::Ok
    );
    assert_eq!(
        inst.set_real(vr(VarId::CurrentSpeedDifference), difference),
        Status::Ok
    );
    let t = inst.time();
    assert_eq!(inst.do_step(t, 0.2), Status::Ok);
    assert_eq!(
        real(&mut inst, VarId::HeadingDifferenceSymmetric),
        symmetric
    );
    let corrected = real(&mut inst, VarId::HeadingDifference);
    let expected = offset - (difference / TRIAL_SPEED).atan();
    assert!(
        (corrected - expected).abs() < 1e-12,
        "{} vs {}",
        corrected / DEG,
        expected / DEG
    );
    let body_heading = real(&mut inst, VarId::BodyHeading);
    assert!((body_heading - (30.0 * DEG - corrected)).abs() < 1e-12);
}

#[test]
fn fast_mode_agrees_with_accurate_mode_within_the_recorded_accuracy() {
    let metamodel = shipped_metamodel();
    let recorded = |name: &str| {
        let a = metamodel
            .accuracy
            .iter()
            .find(|a| a.model.starts_with(name))
            .unwrap_or_else(|| panic!("{name}"));
        a.fit_grid.max.max(a.validation.max)
    };
    let outputs = [
        (VarId::BodyDepth, "body_depth_m", 1.0),
        (VarId::BodyTrail, "body_trail_m", 1.0),
        (VarId::BodyCrossTrail, "body_cross_trail_m", 1.0),
        (VarId::BodyRoll, "body_roll_deg", DEG),
        (VarId::BodyPitch, "body_pitch_deg", DEG),
        (VarId::BodyYaw, "body_yaw_deg", DEG),
        (VarId::BodySpeed, "body_speed_m_per_s", 1.0),
        (VarId::CableTowpointTension, "towpoint_tension_n", 1.0),
    ];
    for yaw_rate in [0.0, 0.3, -0.75, 0.95, 1.7, -2.4, 3.0] {
        let steady = |mode: i32, dh_model: i32| {
            let (mut inst, _) = instance();
            assert_eq!(
                inst.set_integer(vr(VarId::FastHeadingDifference), dh_model),
                Status::Ok
            );
            assert_eq!(
                inst.set_real(vr(VarId::ShipYawRate), yaw_rate * DEG),
                Status::Ok
            );
            start(&mut inst, mode, true, false);
            inst
        };
        let mut accurate = steady(MODE_ACCURATE, FAST_DH_PAPER_DEGREE4);
        for (dh_model, name) in [
            (
                FAST_DH_PAPER_DEGREE2,
                "heading_difference_deg (paper form, degree 2)",
            ),
            (
                FAST_DH_PAPER_DEGREE4,
                "heading_difference_deg (paper form, degree 4)",
            ),
            (FAST_DH_TABLE, "heading_difference_deg (cubic table)"),
        ] {
            let mut fast = steady(MODE_FAST, dh_model);
            let (a, f) = (
                real(&mut accurate, VarId::HeadingDifferenceSymmetric),
                real(&mut fast, VarId::HeadingDifferenceSymmetric),
            );
            assert!(
                (a - f).abs() <= recorded(name) * DEG,
                "{name} at {yaw_rate} deg/s: fast {} deg, accurate {} deg",
                f / DEG,
                a / DEG
            );
            for (id, name, unit) in outputs {
                let (a, f) = (real(&mut accurate, id), real(&mut fast, id));
                assert!(
                    (a - f).abs() <= recorded(name) * unit * (1.0 + 1e-9) + 1e-12,
                    "{name} at {yaw_rate} deg/s: fast {f}, accurate {a}"
                );
            }
            assert_eq!(fast.get_integer(vr(VarId::Status)), Ok(0));
        }
    }
}

#[test]
fn with_clamp_chosen_inputs_outside_the_envelope_are_clamped_with_one_warning_per_excursion() {
    // docs/physics.md Sec. 6.1: 7.5 to 30 kn, up to 3 deg/s, 100 to 600 ft payed out.
    let (mut inst, messages) = instance();
    assert_eq!(
        inst.set_integer(vr(VarId::FastOutsideEnvelope), OUTSIDE_CLAMP),
        Status::Ok
    );
    start(&mut inst, MODE_FAST, true, false);
    let step = |inst: &mut Instance| {
        let t = inst.time();
        inst.do_step(t, 0.2)
    };
    // A turn faster than the envelope: clamped to 3 deg/s.
    assert_eq!(inst.set_real(vr(VarId::ShipYawRate), 3.5 * DEG), Status::Ok);
    assert_eq!(step(&mut inst), Status::Warning);
    let at_edge = real(&mut inst, VarId::HeadingDifferenceSymmetric);
    assert!((real(&mut inst, VarId::TurnRate) - 3.0 * DEG).abs() < 1e-15);
    assert_eq!(inst.get_integer(vr(VarId::Status)), Ok(1));
    for _ in 0..5 {
        assert_eq!(step(&mut inst), Status::Ok);
        assert_eq!(inst.get_integer(vr(VarId::Status)), Ok(1));
    }
    let message = warnings(&messages).pop().unwrap();
    assert!(
        message.contains("turnRate")
            && message.contains(&format!("{}", 3.5 * DEG))
            && message.contains("envelope"),
        "{message}"
    );
    // At exactly 3 deg/s the model gives the same value: the clamp is to the edge.
    assert_eq!(inst.set_real(vr(VarId::ShipYawRate), 3.0 * DEG), Status::Ok);
    assert_eq!(step(&mut inst), Status::Ok);
    assert_eq!(inst.get_integer(vr(VarId::Status)), Ok(0));
    assert_eq!(real(&mut inst, VarId::HeadingDifferenceSymmetric), at_edge);
    // Out again: a new excursion warns again.
    assert_eq!(
        inst.set_real(vr(VarId::ShipYawRate), -4.0 * DEG),
        Status::Ok
    );
    assert_eq!(step(&mut inst), Status::Warning);
    assert_eq!(real(&mut inst, VarId::HeadingDifferenceSymmetric), -at_edge);
    assert_eq!(warnings(&messages).len(), 2);
    // Too little cable, while the rate stays out: one warning for the new input only.
    assert_eq!(
        inst.set_real(vr(VarId::CablePayedOut), 60.0 * FOOT),
        Status::Ok
    );
    assert_eq!(step(&mut inst), Status::Warning);
    assert_eq!(step(&mut inst), Status::Ok);
    let all = warnings(&messages);
    assert_eq!(all.len(), 3, "{all:?}");
    assert!(
        all[2].contains("cablePayedOut") && all[2].contains(&format!("{}", 60.0 * FOOT)),
        "{}",
        all[2]
    );
    // Slow but still towable: clamped to 7.5 kn; below the solver's 1 kn minimum: held.
    assert_eq!(inst.set_real(vr(VarId::ShipSpeed), 5.0 * KNOT), Status::Ok);
    assert_eq!(step(&mut inst), Status::Warning);
    assert!(warnings(&messages).last().unwrap().contains("ship.speed"));
    let held = real(&mut inst, VarId::BodyDepth);
    assert_eq!(inst.set_real(vr(VarId::ShipSpeed), 0.5), Status::Ok);
    assert_eq!(step(&mut inst), Status::Warning);
    assert!(
        warnings(&messages)
            .last()
            .unwrap()
            .contains("towed configuration")
    );
    assert_eq!(real(&mut inst, VarId::BodyDepth), held);
    assert_eq!(inst.get_integer(vr(VarId::Status)), Ok(1));
}

/// An instance with the FMU's resources and every log category on (logEvents too).
fn logging_instance() -> (Instance, Messages) {
    let messages: Messages = Arc::default();
    let sink = messages.clone();
    let logger: LogSink = Box::new(move |status, _category, message| {
        sink.lock().unwrap().push((status, message.to_string()));
    });
    (
        Instance::new(Standard::Fmi2, Some(resources()), Some(logger), true),
        messages,
    )
}

/// Accurate mode's symmetric DH [rad] after one step at the trial point, turning at
/// `yaw_rate` [rad/s] from the start (yaw-rate source, no filter).
fn accurate_dh(yaw_rate: f64) -> f64 {
    let (mut inst, _) = instance();
    assert_eq!(inst.set_real(vr(VarId::ShipYawRate), yaw_rate), Status::Ok);
    start(&mut inst, MODE_ACCURATE, true, false);
    assert_eq!(inst.do_step(0.0, 0.2), Status::Ok);
    real(&mut inst, VarId::HeadingDifferenceSymmetric)
}

#[test]
fn outside_the_envelope_fast_mode_solves_with_the_accurate_solver_saying_so_once() {
    // The default, fastOutsideEnvelope = accurate (docs/physics.md Sec. 6.5).
    let (mut inst, messages) = logging_instance();
    assert_eq!(
        inst.get_integer(vr(VarId::FastOutsideEnvelope)),
        Ok(OUTSIDE_ACCURATE)
    );
    start(&mut inst, MODE_FAST, true, false);
    let step = |inst: &mut Instance| {
        let t = inst.time();
        inst.do_step(t, 0.2)
    };
    let warnings_before = warnings(&messages).len();
    let outside = 3.3 * DEG;
    assert_eq!(inst.set_real(vr(VarId::ShipYawRate), outside), Status::Ok);
    assert_eq!(step(&mut inst), Status::Warning);
    let solved = real(&mut inst, VarId::HeadingDifferenceSymmetric);
    // The accurate solver's DH, not the edge's: within the solver's tolerance of accurate
    // mode's own (warm-started from elsewhere).
    let accurate = accurate_dh(outside);
    assert!(
        (solved - accurate).abs() < 1e-6 * DEG,
        "fast {} deg, accurate {} deg",
        solved / DEG,
        accurate / DEG
    );
    assert_eq!(inst.get_integer(vr(VarId::Status)), Ok(0));
    assert!((real(&mut inst, VarId::TurnRate) - outside).abs() < 1e-15);
    for _ in 0..3 {
        assert_eq!(step(&mut inst), Status::Ok);
        assert_eq!(inst.get_integer(vr(VarId::Status)), Ok(0));
    }
    let said = warnings(&messages);
    assert_eq!(said.len(), warnings_before + 1, "{said:?}");
    let message = said.last().unwrap();
    assert!(
        message.contains("turnRate")
            && message.contains(&format!("{}", outside))
            && message.contains("accurate solver"),
        "{message}"
    );
    // Back inside: the metamodel again, and the log says so.
    assert_eq!(inst.set_real(vr(VarId::ShipYawRate), 2.0 * DEG), Status::Ok);
    assert_eq!(step(&mut inst), Status::Ok);
    assert_eq!(inst.get_integer(vr(VarId::Status)), Ok(0));
    let all: Vec<String> = messages
        .lock()
        .unwrap()
        .iter()
        .map(|(_, m)| m.clone())
        .collect();
    assert!(
        all.last().unwrap().contains("back inside"),
        "{:?}",
        &all[all.len().saturating_sub(3)..]
    );
    // Out again, to port: said again.
    assert_eq!(inst.set_real(vr(VarId::ShipYawRate), -outside), Status::Ok);
    assert_eq!(step(&mut inst), Status::Warning);
    assert_eq!(warnings(&messages).len(), warnings_before + 2);
    let port = real(&mut inst, VarId::HeadingDifferenceSymmetric);
    assert!((port + accurate).abs() < 1e-6 * DEG, "{} deg", port / DEG);
}

#[test]
fn with_error_chosen_a_step_outside_the_envelope_is_refused_naming_the_input() {
    let (mut inst, messages) = instance();
    assert_eq!(
        inst.set_integer(vr(VarId::FastOutsideEnvelope), OUTSIDE_ERROR),
        Status::Ok
    );
    start(&mut inst, MODE_FAST, true, false);
    assert_eq!(inst.set_real(vr(VarId::ShipYawRate), 3.5 * DEG), Status::Ok);
    assert_eq!(inst.do_step(0.0, 0.2), Status::Error);
    let message = last_error(&messages);
    assert!(
        message.contains("turnRate")
            && message.contains(&format!("{}", 3.5 * DEG))
            && message.contains("envelope")
            && message.contains("fastOutsideEnvelope"),
        "{message}"
    );
}

#[test]
fn at_2_and_3_deg_per_s_fast_modes_dh_is_within_1_deg_of_accurate_modes_with_status_ok() {
    // Issue 29's target (docs/physics.md Sec. 6.4): the trial point, no static offset, the
    // default heading-difference model (the paper's form, continued by the table beyond
    // 1 deg/s).
    for rate in [2.0 * DEG, -2.0 * DEG, 3.0 * DEG, -3.0 * DEG] {
        let (mut fast, messages) = instance();
        assert_eq!(fast.set_real(vr(VarId::ShipYawRate), rate), Status::Ok);
        start(&mut fast, MODE_FAST, true, false);
        assert_eq!(
            fast.do_step(0.0, 0.2),
            Status::Ok,
            "{:?}",
            warnings(&messages)
        );
        assert_eq!(fast.get_integer(vr(VarId::Status)), Ok(0));
        let (f, a) = (
            real(&mut fast, VarId::HeadingDifferenceSymmetric),
            accurate_dh(rate),
        );
        assert!(
            (f - a).abs() < 1.0 * DEG,
            "at {} deg/s: fast {} deg, accurate {} deg",
            rate / DEG,
            f / DEG,
            a / DEG
        );
    }
}

#[test]
fn shipped_metamodel_needs_the_resources_and_a_missing_file_is_named() {
    let (mut inst, messages) = instance_with(None);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Error);
    assert!(
        last_error(&messages).contains("default-metamodel.json"),
        "{}",
        last_error(&messages)
    );

    let (mut inst, messages) = instance();
    assert_eq!(
        inst.set_string(vr(VarId::MetamodelFile), "/nonexistent/m.json"),
        Status::Ok
    );
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Error);
    assert!(last_error(&messages).contains("/nonexistent/m.json"));
}

fn temporary_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("towsim-fast-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn invalid_metamodel_file_names_file_line_and_key() {
    let dir = temporary_dir("invalid");
    let text = shipped_metamodel().to_json();
    let attack = format!(
        "\"attack\": {}",
        towsim::turn_rate::TurnFilterConstants::default().attack
    );
    assert!(text.contains(&attack), "{attack}");
    let bad = text.replacen(&attack, "\"attack\": true", 1);
    let line = bad.lines().position(|l| l.contains("\"attack\"")).unwrap() + 1;
    std::fs::write(dir.join("bad.json"), bad).unwrap();
    let (mut inst, messages) = instance_with(Some(dir.clone()));
    // A relative path is found in the resources directory.
    assert_eq!(
        inst.set_string(vr(VarId::MetamodelFile), "bad.json"),
        Status::Ok
    );
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Error);
    let message = last_error(&messages);
    assert!(
        message.contains(&format!("bad.json:{line}")) && message.contains("attack"),
        "{message}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn metamodel_fitted_for_another_system_is_an_error_that_says_so() {
    // The shipped metamodel is for the default system; a longer ship is another system
    // (the hash covers systemFile with ship.length and waterTemperature applied).
    let (mut inst, messages) = instance();
    assert_eq!(
        inst.set_real(vr(VarId::ShipLength), 500.0 * FOOT),
        Status::Ok
    );
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Error);
    let message = last_error(&messages);
    assert!(
        message.contains("another system") && message.contains("towsim fit"),
        "{message}"
    );
    // Colder water is another system too.
    let (mut inst, messages) = instance();
    assert_eq!(
        inst.set_real(vr(VarId::WaterTemperature), 275.0),
        Status::Ok
    );
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Error);
    assert!(last_error(&messages).contains("another system"));
    // Accurate mode does not read the metamodel.
    let (mut inst, _) = instance();
    assert_eq!(
        inst.set_real(vr(VarId::ShipLength), 500.0 * FOOT),
        Status::Ok
    );
    start(&mut inst, MODE_ACCURATE, false, true);
}

#[test]
fn metamodel_file_for_a_user_system_is_loaded_and_used() {
    // A metamodel fitted for the default system but with stage-1 filtering off, given as
    // metamodelFile: its filter constants are the ones fast mode uses.
    let dir = temporary_dir("user");
    let mut model = shipped_metamodel();
    model.turn_filter.stage1 = 0.0;
    model.turn_filter.attack = 0.0;
    model.turn_filter.release = 0.0;
    std::fs::write(dir.join("m.json"), model.to_json()).unwrap();
    let (mut inst, messages) = instance_with(Some(resources()));
    let path = dir.join("m.json").display().to_string();
    assert_eq!(inst.set_string(vr(VarId::MetamodelFile), &path), Status::Ok);
    start(&mut inst, MODE_FAST, false, true);
    fly(&mut inst, 0.2, 1.0, |t| 0.5 * DEG * t);
    // Zero time constants pass the raw rate through.
    let rate = real(&mut inst, VarId::TurnRate);
    assert!(
        (rate - 0.5 * DEG).abs() < 1e-12,
        "{} {:?}",
        rate / DEG,
        messages
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn fast_heading_difference_selects_the_model() {
    let metamodel = shipped_metamodel();
    let dh = |model: i32| {
        let (mut inst, _) = instance();
        assert_eq!(
            inst.set_integer(vr(VarId::FastHeadingDifference), model),
            Status::Ok
        );
        assert_eq!(inst.set_real(vr(VarId::ShipYawRate), 0.6 * DEG), Status::Ok);
        start(&mut inst, MODE_FAST, true, false);
        real(&mut inst, VarId::HeadingDifferenceSymmetric)
    };
    use towsim::metamodel::HeadingDifferenceModel as M;
    for (code, model) in [
        (FAST_DH_PAPER_DEGREE2, M::PaperDegree2),
        (FAST_DH_PAPER_DEGREE4, M::PaperDegree4),
        (FAST_DH_TABLE, M::Table),
    ] {
        let expected = metamodel.evaluate(model, 15.0, 0.6, 520.0)[0] * DEG;
        assert!((dh(code) - expected).abs() < 1e-12, "{model:?}");
    }
    let (mut inst, _) = instance();
    assert_eq!(
        inst.set_integer(vr(VarId::FastHeadingDifference), 4),
        Status::Error
    );
}

/// The bits of every real output and the status.
fn output_bits(inst: &mut Instance) -> (Vec<u64>, i32) {
    let reals = [
        VarId::HeadingDifference,
        VarId::HeadingDifferenceSymmetric,
        VarId::BodyHeading,
        VarId::TurnRate,
        VarId::BodyDepth,
        VarId::BodyTrail,
        VarId::BodyCrossTrail,
        VarId::BodyRoll,
        VarId::BodyPitch,
        VarId::BodyYaw,
        VarId::BodySpeed,
        VarId::CableTowpointTension,
    ];
    (
        reals.iter().map(|&id| real(inst, id).to_bits()).collect(),
        inst.get_integer(vr(VarId::Status)).unwrap(),
    )
}

fn fly_bits(
    inst: &mut Instance,
    steps: usize,
    heading: impl Fn(f64) -> f64,
) -> Vec<(Vec<u64>, i32)> {
    (0..steps)
        .map(|_| {
            let t = inst.time();
            assert_eq!(
                inst.set_real(vr(VarId::ShipHeading), heading(t)),
                Status::Ok
            );
            assert!(inst.do_step(t, 0.2) <= Status::Warning);
            output_bits(inst)
        })
        .collect()
}

#[test]
fn fast_mode_state_restores_and_deserializes_bit_identically() {
    // docs/interface.md Sec. 5.6: restoring a state and stepping again gives bit-identical
    // outputs. Saved 10 s into a turn faster than the envelope: the filter is on the move, the
    // accurate solver is solving the steps and the turn-rate excursion's warning has been given
    // (it must not be given again).
    let heading = |t: f64| 3.3 * DEG * (t - 20.0).max(0.0);
    let (mut inst, messages) = instance();
    start(&mut inst, MODE_FAST, false, true);
    fly_bits(&mut inst, 400, heading);
    let saved = inst.get_state();
    assert!(
        warnings(&messages)
            .iter()
            .any(|w| w.starts_with("turnRate = ") && w.contains("envelope")),
        "{:?}",
        warnings(&messages)
    );
    let bytes = Instance::serialize_state(&saved);
    let warned = warnings(&messages).len();
    let first = fly_bits(&mut inst, 100, heading);
    assert_eq!(warnings(&messages).len(), warned);
    assert_eq!(inst.set_state(&saved), Status::Ok);
    assert_eq!(fly_bits(&mut inst, 100, heading), first);
    assert_eq!(warnings(&messages).len(), warned);

    let (mut other, other_messages) = instance();
    start(&mut other, MODE_ACCURATE, false, false);
    let restored = other.deserialize_state(&bytes).unwrap();
    assert_eq!(other.set_state(&restored), Status::Ok);
    assert_eq!(fly_bits(&mut other, 100, heading), first);
    assert!(warnings(&other_messages).is_empty());
}
