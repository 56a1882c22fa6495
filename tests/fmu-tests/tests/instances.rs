//! Instances share nothing (docs/interface.md Sec. 5.5): interleaved in one thread and
//! stepping on two threads at once, each gives exactly what it gives alone.
//!
//! Run `cargo xtask fmu` first (`cargo xtask test` does).

use fmu_tests::{Fmu, Maneuver, STEP, Slave, TURN_RATE_FROM_HEADING, rad};

const STEPS: usize = 400;

/// A turn at `rate` after 10 s straight, started on `initial_heading`.
fn turn(rate_deg_per_s: f64, initial_heading_deg: f64) -> Maneuver {
    Maneuver {
        legs: vec![(10.0, 0.0), (STEPS as f64 * STEP, rad(rate_deg_per_s))],
        initial_heading: rad(initial_heading_deg),
    }
}

fn start<'fmu>(
    fmu: &'fmu Fmu,
    name: &str,
    maneuver: &Maneuver,
    cable_payed_out: f64,
) -> Slave<'fmu> {
    let mut slave = fmu.instantiate(name);
    slave.set_accurate_mode(TURN_RATE_FROM_HEADING, true);
    slave
        .set_real("cablePayedOut", cable_payed_out)
        .expect("set cablePayedOut");
    slave
        .set_real("ship.heading", maneuver.heading(0.0))
        .expect("set ship.heading");
    slave.initialize();
    slave
}

/// One step of `maneuver`; the bit patterns of the real outputs and the status after it.
fn step(slave: &mut Slave, maneuver: &Maneuver) -> ([u64; 12], i32) {
    let outputs = slave.step_through(maneuver);
    (outputs.reals().map(f64::to_bits), outputs.status)
}

fn alone(
    fmu: &Fmu,
    name: &str,
    maneuver: &Maneuver,
    cable_payed_out: f64,
) -> Vec<([u64; 12], i32)> {
    let mut slave = start(fmu, name, maneuver, cable_payed_out);
    (0..STEPS).map(|_| step(&mut slave, maneuver)).collect()
}

#[test]
fn interleaved_instances_each_follow_their_own_inputs() {
    let fmu = Fmu::load_packaged();
    let starboard = turn(1.0, 0.0);
    let port = turn(-0.5, 90.0);
    let (long, short) = (158.496, 100.0);
    let starboard_alone = alone(&fmu, "starboard-alone", &starboard, long);
    let port_alone = alone(&fmu, "port-alone", &port, short);

    let mut a = start(&fmu, "starboard-interleaved", &starboard, long);
    let mut b = start(&fmu, "port-interleaved", &port, short);
    let mut a_outputs = Vec::new();
    let mut b_outputs = Vec::new();
    for _ in 0..STEPS {
        a_outputs.push(step(&mut a, &starboard));
        b_outputs.push(step(&mut b, &port));
    }
    assert_eq!(a_outputs, starboard_alone);
    assert_eq!(b_outputs, port_alone);
    assert_ne!(a_outputs, b_outputs);
}

#[test]
fn instances_stepping_on_two_threads_at_once_match_their_runs_alone() {
    let fmu = Fmu::load_packaged();
    let starboard = turn(1.0, 0.0);
    let port = turn(-1.0, 270.0);
    let starboard_alone = alone(&fmu, "starboard-alone-2", &starboard, 158.496);
    let port_alone = alone(&fmu, "port-alone-2", &port, 120.0);

    let ready = std::sync::Barrier::new(2);
    let run = |name: &str, maneuver: &Maneuver, cable: f64| {
        let mut slave = start(&fmu, name, maneuver, cable);
        // Both instances exist before either steps, and then they step concurrently.
        ready.wait();
        (0..STEPS)
            .map(|_| step(&mut slave, maneuver))
            .collect::<Vec<_>>()
    };
    let (on_thread_a, on_thread_b) = std::thread::scope(|scope| {
        let a = scope.spawn(|| run("starboard-thread", &starboard, 158.496));
        let b = scope.spawn(|| run("port-thread", &port, 120.0));
        (a.join().expect("thread a"), b.join().expect("thread b"))
    });
    assert_eq!(on_thread_a, starboard_alone);
    assert_eq!(on_thread_b, port_alone);
}
