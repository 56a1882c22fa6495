//! The packaged ship towing the packaged towed system (`fmu_tests::towed_ship`): the ship's
//! rudder calibration (`ship-manoeuvring/src/manoeuvring.rs`, `Parameters::knox`) against the
//! paper's Table 8 turns with the tow coupled.
//!
//! Run `cargo xtask fmu` first (`cargo xtask test` does).

use fmu_tests::towed_ship::{TABLE_8_RUNS, fly_at_the_runs_speed, packaged_ship_fmu_path};
use fmu_tests::{Fmu, deg};
use towsim::units::KNOT;

#[test]
fn table_8_rudder_runs_turn_at_the_trials_rates_with_the_tow_coupled() {
    // Calkins (1999) Table 8, USS Brown: file 21, -15 deg at 12.825 kn, -0.81 deg/s; file 23,
    // +15 deg at 12.798 kn, +1.022 deg/s. Each run at the propulsion demand that makes its
    // speed; the turn rate at the end of 9 min of rudder, when the turn has settled.
    let ship_path = packaged_ship_fmu_path();
    assert!(
        ship_path.exists(),
        "{} is missing: run `cargo xtask fmu` first",
        ship_path.display()
    );
    let tow = Fmu::load_packaged();
    let ship = Fmu::load(ship_path);
    for run in &TABLE_8_RUNS {
        let (demand, samples) = fly_at_the_runs_speed(&tow, &ship, run);
        let last = samples.last().expect("samples");
        let speed = last.speed / KNOT;
        let rate = deg(last.yaw_rate);
        assert!(
            (speed / run.speed - 1.0).abs() < 1e-3,
            "file {}: {speed} kn at a demand of {} kn",
            run.file,
            demand / KNOT
        );
        assert!(
            (rate / run.turn_rate - 1.0).abs() < 0.05,
            "file {}: {rate} deg/s against the trial's {} deg/s",
            run.file,
            run.turn_rate
        );
        // Settled: the last minute turns at the same rate (0.5 %).
        let minute_before = &samples[samples.len() - 1 - (60.0 / fmu_tests::STEP) as usize];
        assert!(
            (minute_before.yaw_rate / last.yaw_rate - 1.0).abs() < 0.005,
            "file {}: {} deg/s a minute before the end, {rate} deg/s at it",
            run.file,
            deg(minute_before.yaw_rate)
        );
    }
}
