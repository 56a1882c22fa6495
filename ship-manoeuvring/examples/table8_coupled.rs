//! The ship towing the towed system in-process (no FMUs: the simulation cores coupled as the
//! packaged pair is, `tests/fmu-tests/src/towed_ship.rs`), flying the paper's Table 8 rudder
//! runs: the figures of docs/physics.md Sec. 15.
//!
//! usage: `cargo run -p ship-manoeuvring --profile test --example table8_coupled -- WHAT`, WHAT
//! one of
//! - `modes`: each run with the tow in fast and accurate mode, its drift angle from the ship's
//!   sway and from its formula;
//! - `decompose`: the coupled heading difference's miss against Table 8 taken apart, each part
//!   by swapping one thing;
//! - `explore`: the ship's sway derivatives scaled, the rudder recalibrated to the trials' turn
//!   rates each time (`explore both`: the rudder calibrated to the mean of both drift sources);
//! - `readme`: README's worked turn (15 deg of rudder from the start at the 15 kn demand).
use ship_manoeuvring::manoeuvring::{Inputs, Parameters, Ship, State};
use towsim::simulation::{DriftAngleSource, Mode, Simulation};
use towsim::turn_rate::TurnRateSource;
use towsim::units::{FOOT, KNOT};
use towsim::{Condition, SteadySolver, TowedSystem};

const STEP: f64 = 0.2;
const STRAIGHT: f64 = 60.0;
const TURN: f64 = 540.0;

struct Run {
    file: u32,
    rudder: f64,
    speed: f64,
    rate: f64,
    dh: f64,
}
const RUNS: [Run; 2] = [
    Run {
        file: 21,
        rudder: -15.0,
        speed: 12.825,
        rate: -0.81,
        dh: -25.10,
    },
    Run {
        file: 23,
        rudder: 15.0,
        speed: 12.798,
        rate: 1.022,
        dh: 31.21,
    },
];

#[derive(Clone, Copy)]
struct Config {
    mode: Mode,
    drift: DriftAngleSource,
}

struct End {
    speed: f64,
    rate: f64,
    dh: f64,
    dh_minute_before: f64,
    drift: f64,
    surge: f64,
}

fn fly(ship: &Ship, run: &Run, demand: f64, c: Config) -> End {
    let mut tow = Simulation::new(Some(
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../fmu-build/resources"),
    ));
    {
        let p = tow.parameters_mut();
        p.mode = c.mode;
        p.turn_rate_source = TurnRateSource::YawRate;
        p.drift_angle_source = c.drift;
    }
    tow.inputs_mut().cable_payed_out = 520.0 * FOOT;
    tow.inputs_mut().ship_speed = demand;
    tow.initialize().expect("initialize");
    let mut s = State::straight(demand, 0.0);
    let bias = ship.parameters.rudder_bias;
    let steps = ((STRAIGHT + TURN) / STEP).round() as usize;
    let mut dh_hist = Vec::new();
    for k in 0..steps {
        let time = k as f64 * STEP;
        let rudder = if time < STRAIGHT {
            -bias
        } else {
            run.rudder.to_radians()
        };
        let o = *tow.outputs();
        let i = tow.inputs_mut();
        // With the formula, ship.speed is the speed through the water; with the sway, the surge.
        i.ship_speed = match c.drift {
            DriftAngleSource::Formula => s.speed(),
            DriftAngleSource::SwayVelocity => s.u,
        };
        i.ship_heading = s.heading;
        i.ship_yaw_rate = s.r;
        i.ship_sway_velocity = s.v;
        let inputs = Inputs {
            rudder_command: rudder,
            speed_demand: demand,
            force: o.placement.towpoint_force.into(),
            point: o.towpoint_position,
        };
        tow.step(time, STEP).expect("step");
        s = ship.step(&s, &inputs, STEP);
        dh_hist.push(tow.outputs().heading_difference_symmetric);
    }
    End {
        speed: s.speed(),
        rate: s.r,
        dh: *dh_hist.last().unwrap(),
        dh_minute_before: dh_hist[dh_hist.len() - 1 - 300],
        drift: -s.v.atan2(s.u),
        surge: s.u,
    }
}

fn fly_at_speed(ship: &Ship, run: &Run, c: Config) -> (f64, End) {
    let mut demand = 15.0 * KNOT;
    let mut end = fly(ship, run, demand, c);
    for _ in 0..4 {
        if (end.speed / (run.speed * KNOT) - 1.0).abs() < 2e-4 {
            break;
        }
        demand *= run.speed * KNOT / end.speed;
        end = fly(ship, run, demand, c);
    }
    (demand, end)
}

fn steady(speed: f64, rate: f64, drift: Option<f64>) -> f64 {
    let mut solver = SteadySolver::new(TowedSystem::default_system());
    solver
        .solve_with_drift(
            &Condition {
                ship_speed: speed,
                turn_rate: rate,
                cable_payed_out: 520.0 * FOOT,
            },
            drift,
        )
        .expect("solve")
        .heading_difference
        .to_degrees()
}

fn tow_sim(c: Config) -> Simulation {
    let mut tow = Simulation::new(Some(
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../fmu-build/resources"),
    ));
    let p = tow.parameters_mut();
    p.mode = c.mode;
    p.turn_rate_source = TurnRateSource::YawRate;
    p.drift_angle_source = c.drift;
    tow.inputs_mut().cable_payed_out = 520.0 * FOOT;
    tow
}

/// The tow alone, fast mode, inputs held at (u, v, r) for 600 s: its settled DH [deg].
fn tow_alone(c: Config, u: f64, v: f64, r: f64) -> f64 {
    let mut tow = tow_sim(c);
    let i = tow.inputs_mut();
    i.ship_speed = u;
    i.ship_sway_velocity = v;
    i.ship_yaw_rate = r;
    tow.initialize().expect("initialize");
    for k in 0..3000 {
        tow.inputs_mut().ship_heading = r * k as f64 * STEP;
        tow.step(k as f64 * STEP, STEP).expect("step");
    }
    tow.outputs().heading_difference_symmetric.to_degrees()
}

const SWAY: Config = Config {
    mode: Mode::Fast,
    drift: DriftAngleSource::SwayVelocity,
};

fn decompose() {
    let ship = Ship::new(Parameters::knox());
    let system = TowedSystem::default_system();
    let mut pna = system.ship.clone();
    pna.drift_angle_slope = None;
    pna.drift_angle_intercept = None;
    let formula_config = Config {
        mode: Mode::Fast,
        drift: DriftAngleSource::Formula,
    };
    for config in [SWAY, formula_config] {
        let with_sway = config.drift == DriftAngleSource::SwayVelocity;
        println!(
            "tow's drift angle from {}",
            if with_sway {
                "the ship's sway"
            } else {
                "its formula"
            }
        );
        for run in &RUNS {
            let (demand, e) = fly_at_speed(&ship, run, config);
            let (u, v, r) = (e.surge, -e.surge * e.drift.tan(), e.rate);
            let speed = u.hypot(v);
            let beta = -v.atan2(u);
            let sign = r.signum();
            let dh_c = e.dh.to_degrees();
            let (f1, drift) = if with_sway {
                (tow_alone(config, u, v, r), Some(beta))
            } else {
                (tow_alone(config, speed, 0.0, r), None)
            };
            let cap = 1f64.to_radians();
            let a_clamp = steady(speed, r.clamp(-cap, cap), drift);
            let a_r = steady(speed, r, drift);
            let a_f = steady(speed, r, None);
            let (ut, rt) = (run.speed * KNOT, run.rate.to_radians());
            let a_t = steady(ut, rt, None);
            let formula = towsim::ship::drift_angle(&system.ship, speed, r).to_degrees();
            let eq27 = towsim::ship::drift_angle(&pna, speed, r).to_degrees();
            let ls_rs = system.ship.length * r.abs() / speed;
            let pivot = |b: f64| 0.5 - b.to_radians().abs().tan() / ls_rs;
            println!(
                "file {}: demand {:.3} kn, speed {:.4} kn, surge {:.4} kn, rate {:+.4} deg/s ({:+.2} %), Ls/Rs {:.4}; drift: ship {:+.3} deg (pivot {:.3} L from the bow), formula {:+.3} ({:.3} L), Eq. 27 {:+.3} ({:.3} L); formula at the trial's {:+.3}",
                run.file,
                demand / KNOT,
                speed / KNOT,
                u / KNOT,
                r.to_degrees(),
                100.0 * (r.to_degrees() / run.rate - 1.0),
                ls_rs,
                beta.to_degrees(),
                pivot(beta.to_degrees()),
                formula,
                pivot(formula),
                eq27,
                pivot(eq27),
                towsim::ship::drift_angle(&system.ship, ut, rt).to_degrees()
            );
            println!(
                "  DH (Version A) coupled {dh_c:+.3} (a minute before {:+.3}), tow alone fast {f1:+.3}, accurate at clamp {a_clamp:+.3}, at r {a_r:+.3}, accurate formula {a_f:+.3}, at trial {a_t:+.3}, paper {:+.2}; DH' coupled {:+.3} paper {:+.2}",
                e.dh_minute_before.to_degrees(),
                run.dh,
                dh_c + 4.75,
                run.dh + 4.75
            );
            let parts = [
                ("body lag (coupled - tow alone held)", dh_c - f1),
                (
                    "metamodel (fast - accurate at the clamped rate)",
                    f1 - a_clamp,
                ),
                ("clamp (accurate at 1 deg/s - at r)", a_clamp - a_r),
                ("drift (ship's - formula's, accurate)", a_r - a_f),
                ("turn rate and speed (pair's - trial's)", a_f - a_t),
                (
                    "calibration residual (accurate at trial - paper)",
                    a_t - run.dh,
                ),
            ];
            let mut sum = 0.0;
            for (name, x) in parts {
                sum += x * sign;
                println!("    {name:50} {:+.3} deg", x * sign);
            }
            println!(
                "    {:50} {:+.3} deg (coupled - paper {:+.3})",
                "sum (outward positive)",
                sum,
                (dh_c - run.dh) * sign
            );
        }
    }
}

/// The rudder's (Y'delta, bias) that make the pair turn at the trials' rates with `d`, from
/// Newton's method on the two rates; returns the ship and both runs' ends.
fn calibrate(d: ship_manoeuvring::hull::Derivatives, c: Config) -> (Ship, Vec<End>) {
    calibrate_to(d, &[c])
}

/// [`calibrate`] to the mean of the rates the couplings `cs` give.
fn calibrate_to(d: ship_manoeuvring::hull::Derivatives, cs: &[Config]) -> (Ship, Vec<End>) {
    let c = cs[0];
    let mut x = [
        Parameters::knox().rudder_force_derivative,
        Parameters::knox().rudder_bias,
    ];
    let ship_of = |x: [f64; 2]| {
        Ship::with_derivatives(
            Parameters {
                rudder_force_derivative: x[0],
                rudder_bias: x[1],
                ..Parameters::knox()
            },
            d,
        )
    };
    let rates = |x: [f64; 2]| -> [f64; 2] {
        let ship = ship_of(x);
        let n = cs.len() as f64;
        let mut f = [0.0; 2];
        for c in cs {
            for (k, run) in RUNS.iter().enumerate() {
                f[k] += (fly_at_speed(&ship, run, *c).1.rate.to_degrees() / run.rate - 1.0) / n;
            }
        }
        f
    };
    for _ in 0..8 {
        let f = rates(x);
        if f[0].abs() < 2e-4 && f[1].abs() < 2e-4 {
            break;
        }
        let h = [x[0] * 1e-3, 1e-4];
        let mut j = [[0.0; 2]; 2];
        for k in 0..2 {
            let mut y = x;
            y[k] += h[k];
            let g = rates(y);
            for i in 0..2 {
                j[i][k] = (g[i] - f[i]) / h[k];
            }
        }
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        let dx0 = (j[1][1] * f[0] - j[0][1] * f[1]) / det;
        let dx1 = (j[0][0] * f[1] - j[1][0] * f[0]) / det;
        x = [x[0] - dx0, x[1] - dx1];
    }
    let ship = ship_of(x);
    let ends = RUNS
        .iter()
        .map(|run| fly_at_speed(&ship, run, c).1)
        .collect();
    (ship, ends)
}

fn report(label: &str, ship: &Ship, ends: &[End]) {
    let p = &ship.parameters;
    print!(
        "{label:28} Y'd {:.6} bias {:+.3} deg |",
        p.rudder_force_derivative,
        p.rudder_bias.to_degrees()
    );
    for (run, e) in RUNS.iter().zip(ends) {
        print!(
            " {}: r {:+.4} ({:+.2} %) drift {:+.3} DH {:+.3} miss {:+.3} |",
            run.file,
            e.rate.to_degrees(),
            100.0 * (e.rate.to_degrees() / run.rate - 1.0),
            e.drift.to_degrees(),
            e.dh.to_degrees(),
            e.dh.to_degrees() - run.dh
        );
    }
    println!();
}

fn explore() {
    let base = *Ship::new(Parameters::knox()).derivatives();
    println!("Clarke: {base:?}");
    let m = Parameters::knox().mass() / (0.5 * 1025.0 * Parameters::knox().hull.length.powi(3));
    println!("m' = {m:.6}");
    if std::env::args().nth(2).as_deref() == Some("both") {
        let formula = Config {
            mode: Mode::Fast,
            drift: DriftAngleSource::Formula,
        };
        let (ship, _) = calibrate_to(base, &[SWAY, formula]);
        for (name, c) in [("both: sway", SWAY), ("both: formula", formula)] {
            let ends: Vec<End> = RUNS
                .iter()
                .map(|run| fly_at_speed(&ship, run, c).1)
                .collect();
            report(name, &ship, &ends);
        }
        return;
    }
    for k in [1.0, 1.5, 2.0, 2.5] {
        let d = ship_manoeuvring::hull::Derivatives {
            y_v: base.y_v * k,
            ..base
        };
        let (ship, ends) = calibrate(d, SWAY);
        report(&format!("Y'v x {k}"), &ship, &ends);
    }
    for k in [1.25, 1.5, 1.75] {
        let d = ship_manoeuvring::hull::Derivatives {
            y_r: base.y_r * k,
            ..base
        };
        let (ship, ends) = calibrate(d, SWAY);
        report(&format!("Y'r x {k}"), &ship, &ends);
    }
    let formula = Config {
        mode: Mode::Fast,
        drift: DriftAngleSource::Formula,
    };
    let (ship, ends) = calibrate(base, formula);
    report("Clarke, tow formula", &ship, &ends);
    let (ship, _) = calibrate_to(base, &[SWAY, formula]);
    for (name, c) in [("both: sway", SWAY), ("both: formula", formula)] {
        let ends: Vec<End> = RUNS
            .iter()
            .map(|run| fly_at_speed(&ship, run, c).1)
            .collect();
        report(name, &ship, &ends);
    }
}

/// README's libcosim example: 15 deg starboard rudder from the start for 10 min at the 15 kn
/// demand, the tow's drift from the ship's sway; and the ship alone.
fn readme() {
    let ship = Ship::new(Parameters::knox());
    let demand = 15.0 * KNOT;
    for towing in [true, false] {
        let mut tow = tow_sim(SWAY);
        tow.inputs_mut().ship_speed = demand;
        tow.initialize().expect("initialize");
        let mut s = State::straight(demand, 0.0);
        let mut last = *tow.outputs();
        for k in 0..3000 {
            let time = k as f64 * STEP;
            let o = *tow.outputs();
            let i = tow.inputs_mut();
            i.ship_speed = s.u;
            i.ship_heading = s.heading;
            i.ship_yaw_rate = s.r;
            i.ship_sway_velocity = s.v;
            let inputs = Inputs {
                rudder_command: 15f64.to_radians(),
                speed_demand: demand,
                force: if towing {
                    o.placement.towpoint_force.into()
                } else {
                    [0.0; 3]
                },
                point: o.towpoint_position,
            };
            tow.step(time, STEP).expect("step");
            s = ship.step(&s, &inputs, STEP);
            last = *tow.outputs();
        }
        println!(
            "towing {towing}: speed {:.3} kn, turn rate {:.4} deg/s, sway force {:.2} kN, yaw moment {:.1} kN m, DH {:.2} deg",
            s.speed() / KNOT,
            s.r.to_degrees(),
            last.placement.towpoint_force[1] / 1e3,
            last.towpoint_yaw_moment / 1e3,
            last.heading_difference.to_degrees()
        );
    }
}

fn main() {
    let what = std::env::args().nth(1).unwrap_or_default();
    match what.as_str() {
        "decompose" => decompose(),
        "explore" => explore(),
        "readme" => readme(),
        "modes" => modes(),
        _ => eprintln!("usage: table8_coupled modes|decompose|explore [both]|readme"),
    }
}

/// Each run with the tow in both steady modes and with both drift sources.
fn modes() {
    let ship = Ship::new(Parameters::knox());
    let system = TowedSystem::default_system();
    for run in &RUNS {
        println!("file {}", run.file);
        for (name, c) in [
            (
                "fast/sway",
                Config {
                    mode: Mode::Fast,
                    drift: DriftAngleSource::SwayVelocity,
                },
            ),
            (
                "fast/formula",
                Config {
                    mode: Mode::Fast,
                    drift: DriftAngleSource::Formula,
                },
            ),
            (
                "accurate/sway",
                Config {
                    mode: Mode::Accurate,
                    drift: DriftAngleSource::SwayVelocity,
                },
            ),
            (
                "accurate/formula",
                Config {
                    mode: Mode::Accurate,
                    drift: DriftAngleSource::Formula,
                },
            ),
        ] {
            let (demand, e) = fly_at_speed(&ship, run, c);
            let formula = towsim::ship::drift_angle(&system.ship, e.speed, e.rate).to_degrees();
            println!(
                "  {name:17} demand {:.3} kn speed {:.4} kn surge {:.4} kn rate {:+.4} deg/s ({:+.2} %) DH {:+.3} (minute before {:+.3}) paper {:+.2} miss {:+.3}; ship drift {:+.3} deg, formula {:+.3}",
                demand / KNOT,
                e.speed / KNOT,
                e.surge / KNOT,
                e.rate.to_degrees(),
                100.0 * (e.rate.to_degrees() / run.rate - 1.0),
                e.dh.to_degrees(),
                e.dh_minute_before.to_degrees(),
                run.dh,
                e.dh.to_degrees() - run.dh,
                e.drift.to_degrees(),
                formula
            );
        }
        let (u, r) = (run.speed * KNOT, run.rate.to_radians());
        println!(
            "  steady accurate formula at trial: {:+.3}",
            steady(u, r, None)
        );
        println!(
            "  steady accurate formula at 1 deg/s cap: {:+.3}",
            steady(u, r.clamp(-1f64.to_radians(), 1f64.to_radians()), None)
        );
    }
}
