//! The ship demo (`cargo xtask demo-ship`): the paper's Table 8 runs by rudder (USS Brown,
//! file 21: -15 deg at 12.825 kn, file 23: +15 deg at 12.798 kn) flown by the packaged
//! `ShipManoeuvring.fmu` towing the packaged `TowedSystem.fmu`, coupled both ways (ship speed,
//! heading, yaw rate and sway to the tow; the tow's force at the tow point to the ship), with
//! the rust-fmi importer. Writes `ship-demo.csv` and `ship-demo.png` (rudder, ship and body
//! headings, speed, heading difference) and prints the steady turn of each run beside the
//! paper's.
//!
//! usage: demo_ship TOWED_SYSTEM_FMU SHIP_FMU OUTPUT_DIR

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use fmu_tests::{Fmu, STEP, Slave, TRIAL_CABLE_PAYED_OUT, TURN_RATE_FROM_YAW_RATE, deg};
use plotters::prelude::*;
use towsim::units::KNOT;

/// One of the paper's Table 8 runs by rudder.
struct Run {
    file: u32,
    /// Rudder [deg] and the measured speed [kn] and turn rate [deg/s].
    rudder: f64,
    speed: f64,
    turn_rate: f64,
    /// The paper's heading difference (Version A) [deg].
    heading_difference: f64,
}

const RUNS: [Run; 2] = [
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

/// Straight ahead before the rudder goes over, then the turn [s].
const STRAIGHT: f64 = 60.0;
const TURN: f64 = 540.0;

/// The tow's mode: fast (its metamodel), as a ship simulator runs it.
const TOW_MODE: i32 = 1;
/// The tow's `driftAngleSource`: the ship's own sway velocity.
const DRIFT_FROM_SWAY_VELOCITY: i32 = 2;

/// One communication point.
struct Sample {
    time: f64,
    rudder: f64,
    ship_heading: f64,
    body_heading: f64,
    speed: f64,
    heading_difference: f64,
    yaw_rate: f64,
}

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [tow_path, ship_path, out_dir] = &args[..] else {
        bail!("usage: demo_ship TOWED_SYSTEM_FMU SHIP_FMU OUTPUT_DIR");
    };
    let out_dir = PathBuf::from(out_dir);
    std::fs::create_dir_all(&out_dir)?;
    let tow = Fmu::load(PathBuf::from(tow_path));
    let ship = Fmu::load(PathBuf::from(ship_path));
    let mut runs = Vec::new();
    for run in &RUNS {
        // The propulsion demand that makes the run's speed in the turn: from 15 kn, once
        // corrected by the speed it gave (the thrust is quadratic in the demand, the speed
        // about proportional to it).
        let mut demand = 15.0 * KNOT;
        let mut samples = fly(&tow, &ship, run, demand);
        for _ in 0..2 {
            let reached = samples.last().expect("samples").speed;
            demand *= run.speed * KNOT / reached;
            samples = fly(&tow, &ship, run, demand);
        }
        runs.push((run, demand, samples));
    }
    let mut csv = String::from(
        "file,time_s,rudder_deg,ship_heading_deg,body_heading_deg,speed_kn,heading_difference_deg\n",
    );
    println!(
        "demo-ship: Table 8 runs, ship towing the default system (fast mode, 520 ft)\n\
         file  rudder  demand   speed     turn rate (paper)          DH (paper)"
    );
    for (run, demand, samples) in &runs {
        for s in samples {
            writeln!(
                csv,
                "{},{:.1},{:.4},{:.4},{:.4},{:.4},{:.4}",
                run.file,
                s.time,
                deg(s.rudder),
                deg(s.ship_heading),
                deg(s.body_heading),
                s.speed / KNOT,
                deg(s.heading_difference)
            )?;
        }
        let last = samples.last().expect("samples");
        let rate = deg(last.yaw_rate);
        println!(
            "{:>4}  {:>+5.0}  {:>5.2} kn {:>6.3} kn  {:>+6.3} deg/s ({:+.3}, {:+.1} %)  {:>+6.2} deg ({:+.2})",
            run.file,
            run.rudder,
            demand / KNOT,
            last.speed / KNOT,
            rate,
            run.turn_rate,
            100.0 * (rate / run.turn_rate - 1.0),
            deg(last.heading_difference),
            run.heading_difference,
        );
    }
    let csv_path = out_dir.join("ship-demo.csv");
    std::fs::write(&csv_path, csv).with_context(|| format!("writing {}", csv_path.display()))?;
    let png_path = out_dir.join("ship-demo.png");
    plot(&runs, &png_path)?;
    println!(
        "demo-ship: wrote {} and {}",
        csv_path.display(),
        png_path.display()
    );
    Ok(())
}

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
    let ship_outputs = [
        ("cgShipMotion.linearVelocity.surge", "ship.speed"),
        ("cgShipMotion.angularDisplacement.yaw", "ship.heading"),
        ("cgShipMotion.angularVelocity.yaw", "ship.yawRate"),
        ("cgShipMotion.linearVelocity.sway", "ship.swayVelocity"),
    ];
    let tow_outputs = [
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
    let to_tow: Vec<(&str, f64)> = ship_outputs
        .iter()
        .map(|(from, to)| (*to, vessel.real(from)))
        .collect();
    let to_ship: Vec<(&str, f64)> = tow_outputs
        .iter()
        .map(|(from, to)| (*to, towed.real(from)))
        .collect();
    for (name, value) in to_tow {
        towed.set_real(name, value).expect(name);
    }
    for (name, value) in to_ship {
        vessel.set_real(name, value).expect(name);
    }
}

fn fly(tow: &Fmu, ship: &Fmu, run: &Run, demand: f64) -> Vec<Sample> {
    let (mut towed, mut vessel) = start(tow, ship, demand);
    let bias = vessel.real("rudder.bias");
    let steps = ((STRAIGHT + TURN) / STEP).round() as usize;
    let mut samples = Vec::with_capacity(steps);
    for k in 0..steps {
        let time = k as f64 * STEP;
        // Straight at the standing rudder that cancels the bias, then the run's rudder.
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

/// One panel's quantity of a sample.
type Curve = fn(&Sample) -> f64;
/// One panel: its title, its unit and its curves by name.
type Chart = (&'static str, &'static str, Vec<(&'static str, Curve)>);

fn plot(runs: &[(&Run, f64, Vec<Sample>)], path: &Path) -> Result<()> {
    fmu_tests::register_plot_font()?;
    let root = BitMapBackend::new(path, (1600, 1000)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((2, 2));
    let font = ("sans-serif", 16);
    let time_end = STRAIGHT + TURN;
    let colors = [BLUE, RED];
    let charts: [Chart; 4] = [
        ("Rudder", "[deg]", vec![("rudder", |s| deg(s.rudder))]),
        (
            "Headings (continuous)",
            "[deg]",
            vec![
                ("ship", |s| deg(s.ship_heading)),
                ("body", |s| {
                    // Within half a turn of the ship's, which is continuous.
                    let turn = 2.0 * std::f64::consts::PI;
                    let relative = (s.body_heading - s.ship_heading + 0.5 * turn).rem_euclid(turn)
                        - 0.5 * turn;
                    deg(s.ship_heading + relative)
                }),
            ],
        ),
        ("Ship speed", "[kn]", vec![("speed", |s| s.speed / KNOT)]),
        (
            "Heading difference (ship - body)",
            "[deg]",
            vec![("DH", |s| deg(s.heading_difference))],
        ),
    ];
    for (panel, (title, unit, curves)) in panels.iter().zip(charts) {
        let values: Vec<f64> = runs
            .iter()
            .flat_map(|(_, _, samples)| {
                samples
                    .iter()
                    .flat_map(|s| curves.iter().map(move |(_, f)| f(s)))
            })
            .collect();
        let low = values.iter().copied().fold(f64::INFINITY, f64::min);
        let high = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let margin = 0.05 * (high - low).max(0.1);
        let mut chart = ChartBuilder::on(panel)
            .caption(title, ("sans-serif", 22))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..time_end, (low - margin)..(high + margin))?;
        chart
            .configure_mesh()
            .x_desc("time [s]")
            .y_desc(unit)
            .label_style(font)
            .draw()?;
        for ((run, _, samples), color) in runs.iter().zip(colors) {
            for (k, (name, f)) in curves.iter().enumerate() {
                let style = if k == 0 {
                    color.stroke_width(2)
                } else {
                    color.mix(0.5).stroke_width(2)
                };
                chart
                    .draw_series(LineSeries::new(
                        samples.iter().map(|s| (s.time, f(s))),
                        style,
                    ))?
                    .label(format!(
                        "file {} ({:+.0} deg): {name}",
                        run.file, run.rudder
                    ))
                    .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], style));
            }
        }
        chart
            .configure_series_labels()
            .label_font(font)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperLeft)
            .draw()?;
    }
    root.present()?;
    Ok(())
}
