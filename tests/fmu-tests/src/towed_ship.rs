//! The packaged `ShipManoeuvring.fmu` towing the packaged `TowedSystem.fmu`, coupled both ways
//! as `fmu-build/systems/TowedShip.ssd` wires them (ship surge, heading, yaw rate and sway to
//! the tow; the tow's force at the tow point and its point of attack to the ship), and the
//! paper's Table 8 runs by rudder flown through the pair: what `cargo xtask demo-ship` plots
//! and `tests/towed_ship.rs` checks.

use std::path::PathBuf;

use towsim::units::KNOT;

use crate::{Fmu, STEP, Slave, TRIAL_CABLE_PAYED_OUT, TURN_RATE_FROM_YAW_RATE};

/// `target/fmu/ShipManoeuvring.fmu` of this workspace, as `cargo xtask fmu` writes it.
pub fn packaged_ship_fmu_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/fmu/ShipManoeuvring.fmu")
}

/// One of the paper's Table 8 runs by rudder (USS Brown; Calkins 1999).
pub struct Run {
    pub file: u32,
    /// Rudder [deg] and the measured speed [kn] and turn rate [deg/s].
    pub rudder: f64,
    pub speed: f64,
    pub turn_rate: f64,
    /// The paper's heading difference (Version A) [deg].
    pub heading_difference: f64,
}

/// Table 8's runs by rudder: file 21, -15 deg at 12.825 kn, -0.81 deg/s, DH -25.10 deg; file
/// 23, +15 deg at 12.798 kn, +1.022 deg/s, DH 31.21 deg (510 ft scope, 520 ft payed out).
pub const TABLE_8_RUNS: [Run; 2] = [
    Run {
        file: 21,
        rudder: -15.0,
        speed: 12.825,
        turn_rate: -0.81,
        heading_difference: -25.10,
    },
    Run {
        file: 23,
        rudder: 15.0,
        speed: 12.798,
        turn_rate: 1.022,
        heading_difference: 31.21,
    },
];

/// Straight ahead before the rudder goes over, then the turn [s] (the turn settles in about
/// four minutes: the ship's speed loss is the slowest part).
pub const STRAIGHT: f64 = 60.0;
pub const TURN: f64 = 540.0;

/// The tow's mode: fast (its metamodel), as the SSD sets it and a ship simulator runs it.
const TOW_MODE: i32 = 1;
/// The tow's `driftAngleSource`: the ship's own sway velocity.
const DRIFT_FROM_SWAY_VELOCITY: i32 = 2;

/// One communication point.
pub struct Sample {
    /// Time at the end of the step [s].
    pub time: f64,
    /// Rudder angle [rad].
    pub rudder: f64,
    /// Ship's and body's headings [rad].
    pub ship_heading: f64,
    pub body_heading: f64,
    /// Ship's speed through the water [m/s].
    pub speed: f64,
    /// The tow's heading difference [rad].
    pub heading_difference: f64,
    /// Ship's yaw rate [rad/s].
    pub yaw_rate: f64,
}

/// The ship's outputs and the tow's inputs they feed (the SSD's connections).
const SHIP_TO_TOW: [(&str, &str); 4] = [
    ("cgShipMotion.linearVelocity.surge", "ship.speed"),
    ("cgShipMotion.angularDisplacement.yaw", "ship.heading"),
    ("cgShipMotion.angularVelocity.yaw", "ship.yawRate"),
    ("cgShipMotion.linearVelocity.sway", "ship.swayVelocity"),
];

/// The tow's outputs and the ship's inputs they feed.
const TOW_TO_SHIP: [(&str, &str); 6] = [
    ("towpoint.force.surge", "additionalBodyForce.force.surge"),
    ("towpoint.force.sway", "additionalBodyForce.force.sway"),
    ("towpoint.force.heave", "additionalBodyForce.force.heave"),
    (
        "towpoint.position.x",
        "additionalBodyForce.pointOfAttackRelCG.xpos",
    ),
    (
        "towpoint.position.y",
        "additionalBodyForce.pointOfAttackRelCG.ypos",
    ),
    (
        "towpoint.position.z",
        "additionalBodyForce.pointOfAttackRelCG.zpos",
    ),
];

/// Both instances initialized at the propulsion `demand` [m/s].
fn start<'a>(tow: &'a Fmu, ship: &'a Fmu, demand: f64) -> (Slave<'a>, Slave<'a>) {
    let mut towed = tow.instantiate("towedSystem");
    let mut vessel = ship.instantiate("ship");
    towed.set_integer("mode", TOW_MODE).expect("mode");
    towed
        .set_integer("turnRateSource", TURN_RATE_FROM_YAW_RATE)
        .expect("turnRateSource");
    towed
        .set_integer("driftAngleSource", DRIFT_FROM_SWAY_VELOCITY)
        .expect("driftAngleSource");
    towed
        .set_real("cablePayedOut", TRIAL_CABLE_PAYED_OUT)
        .expect("cablePayedOut");
    towed.set_real("ship.speed", demand).expect("ship.speed");
    vessel
        .set_real("initial.speed", demand)
        .expect("initial.speed");
    vessel
        .set_real("propulsion.speedDemand", demand)
        .expect("propulsion.speedDemand");
    towed.initialize();
    vessel.initialize();
    (towed, vessel)
}

/// The coupling of one communication point (Jacobi: each model gets the other's outputs of
/// the same time, as libcosim's fixed-step algorithm and fmpy's SSP master pass them).
fn exchange(towed: &mut Slave, vessel: &mut Slave) {
    let to_tow = SHIP_TO_TOW.map(|(from, to)| (to, vessel.real(from)));
    let to_ship = TOW_TO_SHIP.map(|(from, to)| (to, towed.real(from)));
    for (name, value) in to_tow {
        towed.set_real(name, value).expect(name);
    }
    for (name, value) in to_ship {
        vessel.set_real(name, value).expect(name);
    }
}

/// `run` flown at the propulsion `demand` [m/s]: straight ahead for [`STRAIGHT`] at the
/// standing rudder that cancels the ship's `rudder.bias`, then the run's rudder for [`TURN`].
pub fn fly(tow: &Fmu, ship: &Fmu, run: &Run, demand: f64) -> Vec<Sample> {
    let (mut towed, mut vessel) = start(tow, ship, demand);
    let bias = vessel.real("rudder.bias");
    let steps = ((STRAIGHT + TURN) / STEP).round() as usize;
    let mut samples = Vec::with_capacity(steps);
    for k in 0..steps {
        let time = k as f64 * STEP;
        let rudder = if time < STRAIGHT {
            -bias
        } else {
            run.rudder.to_radians()
        };
        vessel
            .set_real("rudder.angleCommand", rudder)
            .expect("rudder.angleCommand");
        exchange(&mut towed, &mut vessel);
        towed.step(STEP);
        vessel.step(STEP);
        samples.push(Sample {
            time: time + STEP,
            rudder: vessel.real("rudder.angle"),
            ship_heading: vessel.real("cgShipMotion.angularDisplacement.yaw"),
            body_heading: towed.real("body.heading"),
            speed: vessel.real("cgShipMotion.speed"),
            heading_difference: towed.real("headingDifference"),
            yaw_rate: vessel.real("cgShipMotion.angularVelocity.yaw"),
        });
    }
    samples
}

/// `run` flown at the propulsion demand that makes the run's speed at the end of the turn
/// (to 0.02 %): from 15 kn (the trials' nominal speed), corrected by the speed each flight
/// gave (the thrust is quadratic in the demand, the speed about proportional to it). Returns
/// the demand [m/s] and the flight.
pub fn fly_at_the_runs_speed(tow: &Fmu, ship: &Fmu, run: &Run) -> (f64, Vec<Sample>) {
    let mut demand = 15.0 * KNOT;
    let mut samples = fly(tow, ship, run, demand);
    for _ in 0..4 {
        let reached = samples.last().expect("samples").speed;
        if (reached / (run.speed * KNOT) - 1.0).abs() < 2e-4 {
            break;
        }
        demand *= run.speed * KNOT / reached;
        samples = fly(tow, ship, run, demand);
    }
    (demand, samples)
}
