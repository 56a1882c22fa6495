//! Trial scenarios flown through the packaged FMU in accurate mode (docs/interface.md), checked
//! for physical sense and, in steady conditions, against the physics core called directly.
//!
//! Run `cargo xtask fmu` first (`cargo xtask test` does).

use fmu_tests::{
    Fmu, Outputs, STEP, Slave, TRIAL_CABLE_PAYED_OUT, TRIAL_SPEED, TURN_RATE_FROM_HEADING,
    TURN_RATE_FROM_YAW_RATE, deg, rad,
};
use towsim::{Condition, SteadySolution, SteadySolver, TowedSystem};

/// Angles agree to 1e-6 rad (6e-5 deg): the FMU and the direct call run the same solver at the
/// same condition, the FMU from its warm start, which only moves the converged point within the
/// solver's tolerances (1e-6 m in radius, 1e-9 in the couplings; `SolverOptions`).
const ANGLE_TOLERANCE: f64 = 1e-6;
/// Lengths agree to 0.1 mm, for the same reason.
const LENGTH_TOLERANCE: f64 = 1e-4;
/// Tension and speed agree to 1e-6 relative.
const RELATIVE_TOLERANCE: f64 = 1e-6;

/// The FMU's default static offset, Version B (docs/interface.md Sec. 2.1; docs/physics.md
/// Sec. 7).
const DEFAULT_STATIC_OFFSET_DEG: f64 = 4.75;

/// The filter's time constants are fractions of the transit time scope / speed, about 20 s at
/// the trial point (docs/physics.md Sec. 8); 300 s is 15 transit times, long enough to settle.
const SETTLING_TIME: f64 = 300.0;

fn steady(turn_rate: f64, cable_payed_out: f64) -> SteadySolution {
    SteadySolver::new(TowedSystem::default_system())
        .solve_cold(&Condition {
            ship_speed: TRIAL_SPEED,
            turn_rate,
            cable_payed_out,
        })
        .expect("the steady solver converges at the trial point")
}

fn assert_close(what: &str, got: f64, expected: f64, tolerance: f64) {
    assert!(
        (got - expected).abs() <= tolerance,
        "{what}: FMU gives {got:.9}, expected {expected:.9} (tolerance {tolerance:e})"
    );
}

/// Every output against the steady solution, and the offset and status of a clean run.
fn assert_matches_steady(context: &str, outputs: &Outputs, solution: &SteadySolution) {
    let angle = |name: &str, got, expected| {
        assert_close(
            &format!("{context}: {name}"),
            got,
            expected,
            ANGLE_TOLERANCE,
        )
    };
    let length = |name: &str, got, expected| {
        assert_close(
            &format!("{context}: {name}"),
            got,
            expected,
            LENGTH_TOLERANCE,
        )
    };
    let relative = |name: &str, got: f64, expected: f64| {
        assert_close(
            &format!("{context}: {name}"),
            got,
            expected,
            RELATIVE_TOLERANCE * expected.abs(),
        )
    };
    angle(
        "headingDifferenceSymmetric",
        outputs.heading_difference_symmetric,
        solution.heading_difference,
    );
    angle(
        "headingDifference (Version B: symmetric + default staticOffset)",
        outputs.heading_difference,
        solution.heading_difference + rad(DEFAULT_STATIC_OFFSET_DEG),
    );
    angle("body.roll", outputs.body_roll, solution.placement.body_roll);
    angle(
        "body.pitch",
        outputs.body_pitch,
        solution.placement.body_pitch,
    );
    angle("body.yaw", outputs.body_yaw, solution.placement.body_yaw);
    length(
        "body.depth",
        outputs.body_depth,
        solution.placement.body_depth,
    );
    length(
        "body.trail",
        outputs.body_trail,
        solution.placement.body_trail,
    );
    length(
        "body.crossTrail",
        outputs.body_cross_trail,
        solution.placement.body_cross_trail,
    );
    relative(
        "body.speed",
        outputs.body_speed,
        solution.placement.body_speed,
    );
    relative(
        "cable.towpointTension",
        outputs.towpoint_tension,
        solution.placement.towpoint_tension,
    );
    assert_eq!(outputs.status, 0, "{context}: status");
}

/// Steps `slave` for `duration` with the heading following `heading(t)`, set before each
/// step to its value at the step's start (the co-simulation convention fmpy also uses);
/// returns the outputs after every step.
fn fly_heading(slave: &mut Slave, duration: f64, heading: impl Fn(f64) -> f64) -> Vec<Outputs> {
    let steps = (duration / STEP).round() as usize;
    (0..steps)
        .map(|_| {
            let time = slave.time();
            slave
                .set_real("ship.heading", heading(time))
                .expect("set ship.heading");
            slave.step(STEP);
            slave.outputs()
        })
        .collect()
}

#[test]
fn straight_tow_matches_the_steady_solver() {
    let fmu = Fmu::load_packaged();
    let mut slave = fmu.instantiate("straight");
    slave.start_accurate_trial(TURN_RATE_FROM_HEADING, true);
    let solution = steady(0.0, TRIAL_CABLE_PAYED_OUT);
    assert_matches_steady("after initialization", &slave.outputs(), &solution);
    let outputs = fly_heading(&mut slave, 20.0, |_| 0.0);
    assert_matches_steady("after 20 s", outputs.last().unwrap(), &solution);
    // Straight tow is symmetric: no heading difference before the offset, no cross-trail.
    assert_close(
        "symmetric DH in straight tow",
        solution.heading_difference,
        0.0,
        ANGLE_TOLERANCE,
    );
    assert!(solution.placement.body_depth > 0.0 && solution.placement.body_trail > 0.0);
}

#[test]
fn steady_starboard_turn_from_heading_samples_matches_the_steady_solver() {
    let fmu = Fmu::load_packaged();
    let mut slave = fmu.instantiate("starboard");
    // Filter off: the turn rate is then the heading difference over the step at once.
    slave.start_accurate_trial(TURN_RATE_FROM_HEADING, false);
    let rate = rad(1.0);
    let outputs = fly_heading(&mut slave, 10.0, |t| rate * t);
    let last = outputs.last().unwrap();
    assert_close("turnRate", last.turn_rate, rate, 1e-12);
    let solution = steady(rate, TRIAL_CABLE_PAYED_OUT);
    assert_matches_steady("starboard turn at 1 deg/s", last, &solution);
    // docs/physics.md Sec. 2: DH has the sign of the turn; the body is inside it (to starboard).
    assert!(last.heading_difference_symmetric > 0.0, "{last:?}");
    assert!(last.body_cross_trail > 0.0, "{last:?}");
}

#[test]
fn steady_port_turn_from_yaw_rate_mirrors_the_starboard_turn() {
    let fmu = Fmu::load_packaged();
    let rate = rad(1.0);
    let turn = |name: &str, yaw_rate: f64| {
        let mut slave = fmu.instantiate(name);
        slave.start_accurate_trial(TURN_RATE_FROM_YAW_RATE, false);
        slave
            .set_real("ship.yawRate", yaw_rate)
            .expect("set ship.yawRate");
        let heading = move |t: f64| yaw_rate * t;
        fly_heading(&mut slave, 10.0, heading).pop().unwrap()
    };
    let starboard = turn("starboard-yaw-rate", rate);
    let port = turn("port-yaw-rate", -rate);
    assert_matches_steady(
        "port turn at 1 deg/s",
        &port,
        &steady(-rate, TRIAL_CABLE_PAYED_OUT),
    );
    assert!(port.heading_difference_symmetric < 0.0, "{port:?}");
    assert!(port.body_cross_trail < 0.0, "{port:?}");
    // Mirror images: odd in the turn rate for DH, yaw, roll and cross-trail; even for the rest.
    let odd = [
        (
            "headingDifferenceSymmetric",
            starboard.heading_difference_symmetric,
            port.heading_difference_symmetric,
            ANGLE_TOLERANCE,
        ),
        (
            "body.yaw",
            starboard.body_yaw,
            port.body_yaw,
            ANGLE_TOLERANCE,
        ),
        (
            "body.roll",
            starboard.body_roll,
            port.body_roll,
            ANGLE_TOLERANCE,
        ),
        (
            "body.crossTrail",
            starboard.body_cross_trail,
            port.body_cross_trail,
            LENGTH_TOLERANCE,
        ),
    ];
    for (name, s, p, tolerance) in odd {
        assert_close(&format!("{name} mirrored"), p, -s, tolerance);
    }
    let even = [
        ("body.depth", starboard.body_depth, port.body_depth),
        ("body.trail", starboard.body_trail, port.body_trail),
    ];
    for (name, s, p) in even {
        assert_close(&format!("{name} mirrored"), p, s, LENGTH_TOLERANCE);
    }
    // Version B: the offset is added in both turns (body bow to port), so it breaks the mirror.
    assert_close(
        "headingDifference - symmetric in a port turn",
        port.heading_difference - port.heading_difference_symmetric,
        rad(DEFAULT_STATIC_OFFSET_DEG),
        ANGLE_TOLERANCE,
    );
}

#[test]
fn turn_entry_and_exit_through_the_filter_settle_on_the_steady_values() {
    let fmu = Fmu::load_packaged();
    let mut slave = fmu.instantiate("entry-exit");
    slave.start_accurate_trial(TURN_RATE_FROM_HEADING, true);
    let rate = rad(1.0);
    let turn_start = 20.0;
    let turn_end = turn_start + SETTLING_TIME;
    let heading = |t: f64| rate * (t.clamp(turn_start, turn_end) - turn_start);
    let outputs = fly_heading(&mut slave, turn_end + SETTLING_TIME, heading);
    let at = |time: f64| outputs[(time / STEP).round() as usize - 1];

    // Entering: the filtered rate grows monotonically from 0 toward the ship's, never beyond.
    let entry = &outputs[(turn_start / STEP) as usize..(turn_end / STEP) as usize];
    for pair in entry.windows(2) {
        assert!(pair[1].turn_rate >= pair[0].turn_rate - 1e-15, "{pair:?}");
        assert!(pair[1].turn_rate <= rate * (1.0 + 1e-12), "{pair:?}");
    }
    // A low-pass lags: one step into the turn the body has not turned with the ship yet.
    assert!(at(turn_start + 2.0 * STEP).turn_rate < 0.5 * rate);
    let steady_turn = steady(rate, TRIAL_CABLE_PAYED_OUT);
    let settled_in_turn = at(turn_end);
    assert_close(
        "filtered turn rate at the end of the turn",
        settled_in_turn.turn_rate,
        rate,
        1e-3 * rate,
    );
    assert_close(
        "symmetric DH at the end of the turn",
        settled_in_turn.heading_difference_symmetric,
        steady_turn.heading_difference,
        1e-2 * steady_turn.heading_difference.abs(),
    );

    // Leaving: the filtered rate falls monotonically back to zero, never below.
    let exit = &outputs[(turn_end / STEP) as usize..];
    for pair in exit.windows(2) {
        assert!(pair[1].turn_rate <= pair[0].turn_rate + 1e-15, "{pair:?}");
        assert!(pair[1].turn_rate >= -1e-12 * rate, "{pair:?}");
    }
    let straight = steady(0.0, TRIAL_CABLE_PAYED_OUT);
    let settled_straight = outputs.last().unwrap();
    assert_close(
        "symmetric DH after the turn",
        settled_straight.heading_difference_symmetric,
        straight.heading_difference,
        1e-2 * steady_turn.heading_difference.abs(),
    );
    assert_close(
        "depth after the turn",
        settled_straight.body_depth,
        straight.placement.body_depth,
        1e-2,
    );
    for output in &outputs {
        assert_eq!(output.status, 0, "{output:?}");
    }
}

#[test]
fn more_cable_payed_out_tows_the_body_deeper_and_farther_aft() {
    let fmu = Fmu::load_packaged();
    let mut slave = fmu.instantiate("cable-change");
    slave.start_accurate_trial(TURN_RATE_FROM_HEADING, false);
    let short = 300.0 * towsim::units::FOOT;
    slave
        .set_real("cablePayedOut", short)
        .expect("set cablePayedOut");
    let on_short = fly_heading(&mut slave, 2.0, |_| 0.0).pop().unwrap();
    assert_matches_steady("straight tow on 300 ft", &on_short, &steady(0.0, short));
    slave
        .set_real("cablePayedOut", TRIAL_CABLE_PAYED_OUT)
        .expect("set cablePayedOut");
    let on_long = fly_heading(&mut slave, 2.0, |_| 0.0).pop().unwrap();
    assert_matches_steady(
        "straight tow on 520 ft",
        &on_long,
        &steady(0.0, TRIAL_CABLE_PAYED_OUT),
    );
    assert!(on_short.body_depth > 0.0, "{on_short:?}");
    assert!(
        on_long.body_depth > on_short.body_depth,
        "{on_short:?} {on_long:?}"
    );
    assert!(
        on_long.body_trail > on_short.body_trail,
        "{on_short:?} {on_long:?}"
    );
    assert!(
        on_long.towpoint_tension > on_short.towpoint_tension,
        "{on_short:?} {on_long:?}"
    );
}

#[test]
fn heading_crossing_north_wrapped_gives_the_same_outputs_as_unwrapped() {
    let fmu = Fmu::load_packaged();
    // A starboard turn at 1 deg/s from 300 deg through 360/0 to 60 deg.
    let rate = rad(1.0);
    let unwrapped = move |t: f64| rad(300.0) + rate * t;
    let wrapped = move |t: f64| unwrapped(t).rem_euclid(2.0 * std::f64::consts::PI);
    // Each step's held input heading with the outputs after the step.
    let run = |name: &str, heading: &dyn Fn(f64) -> f64| {
        let mut slave = fmu.instantiate(name);
        slave
            .set_real("ship.heading", heading(0.0))
            .expect("set ship.heading");
        slave.start_accurate_trial(TURN_RATE_FROM_HEADING, true);
        let steps = (120.0 / STEP).round() as usize;
        (0..steps)
            .map(|_| {
                let input = heading(slave.time());
                slave
                    .set_real("ship.heading", input)
                    .expect("set ship.heading");
                slave.step(STEP);
                (input, slave.outputs())
            })
            .collect::<Vec<_>>()
    };
    let from_unwrapped = run("unwrapped", &unwrapped);
    let (wrapped_inputs, from_wrapped): (Vec<f64>, Vec<Outputs>) =
        run("wrapped", &wrapped).into_iter().unzip();
    let crossing = (60.0 / STEP) as usize;
    assert!(
        wrapped_inputs[crossing + 1] < rad(1.0),
        "the wrapped input does wrap"
    );
    for (index, ((_, u), w)) in from_unwrapped.iter().zip(&from_wrapped).enumerate() {
        let time = (index + 1) as f64 * STEP;
        assert_close(
            &format!("turnRate at {time:.1} s"),
            w.turn_rate,
            u.turn_rate,
            1e-9,
        );
        assert_close(
            &format!("headingDifference at {time:.1} s"),
            w.heading_difference,
            u.heading_difference,
            1e-9,
        );
        // body.heading = ship.heading - headingDifference, not wrapped: it jumps where the
        // wrapped input does and nowhere else.
        assert_close(
            &format!("body.heading at {time:.1} s"),
            w.body_heading,
            wrapped_inputs[index] - w.heading_difference,
            1e-12,
        );
        assert!(
            w.turn_rate >= 0.0 && w.turn_rate <= rate * (1.0 + 1e-9),
            "{time} s: {w:?}"
        );
    }
    for (index, (input, u)) in from_unwrapped.iter().enumerate() {
        assert_close(
            &format!("unwrapped body.heading at step {index}"),
            u.body_heading,
            input - u.heading_difference,
            1e-9,
        );
    }
    // Across the crossing DH keeps changing smoothly: no step larger than its neighbours'.
    let change = |i: usize| {
        (from_wrapped[i + 1].heading_difference - from_wrapped[i].heading_difference).abs()
    };
    let around = change(crossing - 3).max(change(crossing + 3));
    for i in crossing - 2..crossing + 2 {
        assert!(
            change(i) <= 2.0 * around + 1e-12,
            "DH jumps by {} deg at the crossing",
            deg(change(i))
        );
    }
}
