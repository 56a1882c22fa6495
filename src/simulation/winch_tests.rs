//! The winch modes through the simulation: the depth controller's settling, turn and speed
//! figures (in dynamic mode, where the body lags the winch; the figures asked of it are
//! docs/dynamic-model.md's, "The winch"), tension mode, rate mode at the drum's limits, the
//! steady modes' inverse, refusals, and the state.

use super::tests::{resources, warnings};
use super::*;
use crate::snapshot::{Reader, Writer};
use crate::system::WinchLimits;
use crate::turn_rate::TurnRateSource;
use crate::units::KNOT;

/// One sample of a run: time [s], body depth [m], tow-point tension [N], cable payed out [m],
/// winch speed [m/s].
#[derive(Debug, Clone, Copy)]
struct Sample {
    time: f64,
    depth: f64,
    tension: f64,
    cable: f64,
    speed: f64,
}

/// A simulation of `mode` steered by yaw rate, the winch in `winch`, at `speed` [m/s] and the
/// demands set by `set`, initialized; no warning expected.
fn started(mode: Mode, winch: WinchMode, speed: f64, set: impl Fn(&mut Inputs)) -> Simulation {
    let mut sim = Simulation::new(Some(resources()));
    let v = sim.variables_mut();
    v.parameters.mode = mode;
    v.parameters.turn_rate_source = TurnRateSource::YawRate;
    v.parameters.winch_mode = winch;
    v.inputs.ship_speed = speed;
    set(&mut v.inputs);
    let report = sim.initialize().unwrap_or_else(|f| panic!("{}", f.error));
    assert_no_warnings(&report.events);
    sim
}

fn assert_no_warnings(events: &[Event]) {
    assert_eq!(warnings(events), Vec::<String>::new());
}

fn sample(sim: &Simulation) -> Sample {
    let o = sim.outputs();
    Sample {
        time: sim.time(),
        depth: o.placement.body_depth,
        tension: o.placement.towpoint_tension,
        cable: o.cable_payed_out,
        speed: o.winch_speed,
    }
}

/// Runs `sim` for `duration` [s] in 0.2 s steps, `drive` setting the inputs at each step's
/// start time [s]; the samples after each step.
fn run(sim: &mut Simulation, duration: f64, drive: impl Fn(f64, &mut Inputs)) -> Vec<Sample> {
    let h = 0.2;
    (0..(duration / h).round() as usize)
        .map(|_| {
            let t = sim.time();
            drive(t, sim.inputs_mut());
            let report = sim.step(t, h).unwrap_or_else(|f| panic!("{}", f.error));
            assert_no_warnings(&report.events);
            sample(sim)
        })
        .collect()
}

fn limits(sim: &Simulation) -> WinchLimits {
    sim.system_for_checks().unwrap().winch_limits()
}

/// The largest `|f(sample)|` of the samples from `time` [s] on.
fn worst_from(trace: &[Sample], time: f64, f: impl Fn(&Sample) -> f64) -> f64 {
    trace
        .iter()
        .filter(|s| s.time >= time)
        .map(|s| f(s).abs())
        .fold(0.0, f64::max)
}

#[test]
fn the_default_demands_are_about_the_trials_tow() {
    let sim = started(Mode::Accurate, WinchMode::Length, 15.0 * KNOT, |_| {});
    let o = sim.outputs().placement;
    let i = Inputs::default();
    assert!(
        (i.winch_depth_demand / o.body_depth - 1.0).abs() < 0.02,
        "{}",
        o.body_depth
    );
    let tension = i.winch_tension_demand / o.towpoint_tension;
    assert!((tension - 1.0).abs() < 0.02, "{}", o.towpoint_tension);
}

#[test]
fn depth_mode_starts_at_the_demand_in_every_mode() {
    for mode in Mode::ALL {
        let sim = started(mode, WinchMode::Depth, 15.0 * KNOT, |i| {
            i.winch_depth_demand = 40.0
        });
        let s = sample(&sim);
        // The steady inverse is the accurate solver's: fast mode's fit is some centimetres
        // off it, the time-domain model's start relaxes to its own equilibrium (a millimetre).
        let tolerance = match mode {
            Mode::Fast => 0.5,
            Mode::Accurate => 1e-6,
            Mode::Dynamic => 1e-2,
        };
        assert!((s.depth - 40.0).abs() < tolerance, "{mode:?}: {s:?}");
        assert_eq!(s.speed, 0.0);
    }
}

#[test]
fn a_20_m_change_of_depth_demand_settles_without_more_than_1_m_of_overshoot() {
    for knots in [8.0, 15.0, 20.0] {
        let mut sim = started(Mode::Dynamic, WinchMode::Depth, knots * KNOT, |i| {
            i.winch_depth_demand = 30.0
        });
        let trace = run(&mut sim, 300.0, |_, i| i.winch_depth_demand = 50.0);
        let deepest = trace.iter().map(|s| s.depth).fold(f64::MIN, f64::max);
        let settled = trace
            .iter()
            .rposition(|s| (s.depth - 50.0).abs() > 0.5)
            .map_or(0.0, |i| trace[i].time);
        println!("{knots} kn: deepest {deepest:.3} m, within 0.5 m from {settled:.1} s");
        assert!(deepest < 51.0, "{knots} kn: overshoot to {deepest} m");
        assert!(settled < 120.0, "{knots} kn: settled only at {settled} s");
        assert!(
            worst_from(&trace, 200.0, |s| s.depth - 50.0) < 0.1,
            "{knots} kn"
        );
        let fastest = limits(&sim).max_speed;
        assert!(
            trace
                .iter()
                .all(|s| s.speed.abs() <= fastest * (1.0 + 1e-12))
        );
    }
}

#[test]
fn depth_mode_holds_the_depth_within_1_m_from_a_minute_into_a_2_deg_per_s_turn() {
    // The trials' tow, 15 kn and 520 ft (85 m deep): at a fixed length the body sinks some 3 m
    // in this turn.
    let mut sim = started(Mode::Dynamic, WinchMode::Depth, 15.0 * KNOT, |_| {});
    let demand = Inputs::default().winch_depth_demand;
    let rate = 2f64.to_radians();
    let trace = run(&mut sim, 240.0, |t, i| {
        i.ship_yaw_rate = if t >= 20.0 { rate } else { 0.0 }
    });
    let worst = worst_from(&trace, 80.0, |s| s.depth - demand);
    let worst_all = worst_from(&trace, 0.0, |s| s.depth - demand);
    println!("turn: {worst:.3} m at worst from a minute in, {worst_all:.3} m overall");
    assert!(worst < 1.0, "{worst} m");
}

#[test]
fn depth_mode_through_a_speed_change_from_15_to_10_kn_stays_within_5_m() {
    // Over a minute from 20 s, the trials' tow (520 ft, 85 m): at a fixed length the body
    // would sink some 30 m.
    let mut sim = started(Mode::Dynamic, WinchMode::Depth, 15.0 * KNOT, |_| {});
    let demand = Inputs::default().winch_depth_demand;
    let trace = run(&mut sim, 300.0, |t, i| {
        let f = ((t - 20.0) / 60.0).clamp(0.0, 1.0);
        i.ship_speed = (15.0 - 5.0 * f) * KNOT;
    });
    let worst = worst_from(&trace, 0.0, |s| s.depth - demand);
    let back = trace
        .iter()
        .rposition(|s| (s.depth - demand).abs() > 1.0)
        .map_or(0.0, |i| trace[i].time);
    println!("speed change: {worst:.3} m at worst, within 1 m from {back:.1} s");
    // Settled at 10 kn, the winch stands still (it does not hunt on the body's oscillations).
    let hunting = worst_from(&trace, 240.0, |s| s.speed);
    println!("hunting: winch speed {hunting:.4} m/s at worst in the last minute");
    assert!(hunting < 0.01, "{hunting} m/s");
    assert!(worst < 5.0, "{worst} m");
    assert!(back < 80.0 + 120.0, "within 1 m only from {back} s");
}

#[test]
fn tension_mode_holds_the_demand_within_3_percent_straight_and_from_a_minute_into_the_turn() {
    let demand = 29_000.0;
    let mut sim = started(Mode::Dynamic, WinchMode::Tension, 15.0 * KNOT, |i| {
        i.winch_tension_demand = demand
    });
    let rate = 2f64.to_radians();
    let trace = run(&mut sim, 240.0, |t, i| {
        i.ship_yaw_rate = if t >= 20.0 { rate } else { 0.0 }
    });
    let error = |s: &Sample| s.tension / demand - 1.0;
    let straight = trace
        .iter()
        .filter(|s| s.time <= 20.0)
        .map(|s| error(s).abs())
        .fold(0.0, f64::max);
    let turning = worst_from(&trace, 80.0, error);
    let onset = worst_from(&trace, 0.0, error);
    println!(
        "tension: {:.2} % straight, {:.2} % from a minute into the turn, {:.2} % at its onset",
        100.0 * straight,
        100.0 * turning,
        100.0 * onset
    );
    assert!(straight < 0.03 && turning < 0.03, "{straight} {turning}");
}

#[test]
fn depth_and_tension_demands_are_met_by_the_steady_modes_after_a_change() {
    for mode in [Mode::Fast, Mode::Accurate] {
        let mut sim = started(mode, WinchMode::Depth, 15.0 * KNOT, |i| {
            i.winch_depth_demand = 30.0
        });
        let trace = run(&mut sim, 120.0, |_, i| i.winch_depth_demand = 45.0);
        let last = trace.last().unwrap();
        assert!((last.depth - 45.0).abs() < 1e-3, "{mode:?}: {last:?}");
        let mut sim = started(mode, WinchMode::Tension, 15.0 * KNOT, |i| {
            i.winch_tension_demand = 28_000.0
        });
        let trace = run(&mut sim, 600.0, |_, i| i.winch_tension_demand = 29_000.0);
        let last = trace.last().unwrap();
        assert!(
            (last.tension / 29_000.0 - 1.0).abs() < 1e-3,
            "{mode:?}: {last:?}"
        );
    }
}

#[test]
fn rate_mode_pays_out_at_the_rate_and_stops_at_the_drum_with_a_warning() {
    let mut sim = started(Mode::Accurate, WinchMode::Rate, 15.0 * KNOT, |_| {});
    let limits = limits(&sim);
    let start = sim.outputs().cable_payed_out;
    let h = 0.2;
    let mut said = Vec::new();
    for _ in 0..1000 {
        sim.inputs_mut().winch_rate = 0.5;
        let report = sim.step(sim.time(), h).unwrap();
        said.extend(warnings(&report.events));
    }
    let o = sim.outputs();
    // Accelerating at the limit, then 0.5 m/s, braking to stop at the drum's end.
    assert_eq!(o.cable_payed_out, limits.max_length);
    assert_eq!(o.winch_speed, 0.0);
    assert!(
        200.0 * 0.5 > limits.max_length - start,
        "the run reaches the end"
    );
    assert_eq!(said.len(), 1, "{said:?}");
    assert!(said[0].contains("winch.rate = 0.5 m/s"), "{}", said[0]);
    assert!(
        said[0].contains(&format!("{}", limits.max_length)),
        "{}",
        said[0]
    );
    // Acceleration within the limit from a standstill, and a stop.
    sim.inputs_mut().winch_rate = -1e3;
    sim.step(sim.time(), h).unwrap();
    let first = sim.outputs().winch_speed;
    assert!(
        (first + limits.max_acceleration * h).abs() < 1e-9,
        "{first}"
    );
}

#[test]
fn a_depth_no_cable_reaches_is_clamped_with_the_reachable_range_named() {
    let mut sim = Simulation::new(None);
    let v = sim.variables_mut();
    v.parameters.mode = Mode::Accurate;
    v.parameters.winch_mode = WinchMode::Depth;
    v.inputs.winch_depth_demand = 500.0;
    let report = sim.initialize().unwrap_or_else(|f| panic!("{}", f.error));
    let said = warnings(&report.events);
    assert_eq!(said.len(), 1, "{said:?}");
    assert!(
        said[0].starts_with("winch.depthDemand = 500 m cannot be had")
            && said[0].contains("reachable range is ["),
        "{}",
        said[0]
    );
    assert_eq!(sim.outputs().cable_payed_out, limits(&sim).max_length);
}

#[test]
fn a_nan_or_negative_demand_is_refused_at_the_step_naming_the_input() {
    for (winch, set, name) in [
        (
            WinchMode::Depth,
            (|i: &mut Inputs| i.winch_depth_demand = f64::NAN) as fn(&mut Inputs),
            "winch.depthDemand = NaN m",
        ),
        (
            WinchMode::Tension,
            |i: &mut Inputs| i.winch_tension_demand = -1.0,
            "winch.tensionDemand = -1 N",
        ),
        (
            WinchMode::Rate,
            |i: &mut Inputs| i.winch_rate = f64::INFINITY,
            "winch.rate = inf m/s",
        ),
    ] {
        let mut sim = started(Mode::Fast, winch, 15.0 * KNOT, |_| {});
        let before = *sim.outputs();
        set(sim.inputs_mut());
        let failure = sim.step(0.0, 0.2).unwrap_err();
        assert!(
            failure.error.to_string().starts_with(name),
            "{}",
            failure.error
        );
        assert_eq!(*sim.outputs(), before, "nothing is lost");
    }
}

#[test]
fn a_saved_depth_mode_state_continues_bit_for_bit() {
    let mut sim = started(Mode::Dynamic, WinchMode::Depth, 15.0 * KNOT, |i| {
        i.winch_depth_demand = 40.0
    });
    run(&mut sim, 10.0, |_, i| i.winch_depth_demand = 45.0);
    let mut w = Writer::new();
    sim.write_state(&mut w);
    let bytes = w.into_bytes();
    let snapshot = Snapshot::read_state(&mut Reader::new(&bytes), sim.variables().clone()).unwrap();
    let mut copy = Simulation::new(Some(resources()));
    copy.restore(&snapshot).unwrap();
    let on = run(&mut sim, 10.0, |_, _| {});
    let restored = run(&mut copy, 10.0, |_, _| {});
    for (a, b) in on.iter().zip(&restored) {
        assert_eq!(a.depth.to_bits(), b.depth.to_bits());
        assert_eq!(a.cable.to_bits(), b.cable.to_bits());
        assert_eq!(a.speed.to_bits(), b.speed.to_bits());
    }
}

#[test]
fn a_state_whose_winch_is_beyond_the_drum_is_refused_when_restored() {
    let mut sim = started(Mode::Fast, WinchMode::Depth, 15.0 * KNOT, |_| {});
    let mut snapshot = sim.snapshot();
    snapshot.winch = WinchControl::read_snapshot(&mut Reader::new(&{
        let mut w = Writer::new();
        w.f64(1e6);
        for x in [0.0, 0.0] {
            w.f64(x);
        }
        // No feed-forward, warm start or condition; neither flag.
        for _ in 0..5 {
            w.bool(false);
        }
        w.into_bytes()
    }))
    .unwrap();
    let error = sim.restore(&snapshot).unwrap_err().to_string();
    assert!(
        error.starts_with("cable.payedOut = 1000000 m is outside"),
        "{error}"
    );
}

#[test]
fn an_over_tension_is_flagged_and_warned_once_in_length_mode_too() {
    let text = format!(
        "{}\n[winch]\nrated_tension = 25000.0\n",
        crate::system::TowedSystem::default_system().to_toml_string()
    );
    let dir = std::env::temp_dir().join(format!("towsim-winch-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("rated.toml");
    std::fs::write(&file, text).unwrap();
    let mut sim = Simulation::new(None);
    let v = sim.variables_mut();
    v.parameters.mode = Mode::Accurate;
    v.parameters.system_file = file.display().to_string();
    let report = sim.initialize().unwrap_or_else(|f| panic!("{}", f.error));
    assert!(sim.outputs().winch_over_tension);
    let said = warnings(&report.events);
    assert!(
        said.iter()
            .any(|m| m.contains("above the winch's rated tension 25000 N")),
        "{said:?}"
    );
    let report = sim.step(0.0, 0.2).unwrap();
    assert!(sim.outputs().winch_over_tension);
    assert_eq!(
        warnings(&report.events),
        Vec::<String>::new(),
        "warned once"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn steps_as_importers_add_up_time_give_the_same_winch_to_the_bit() {
    // fmpy's steps are differences of k h, libcosim's of whole nanoseconds (docs/interface.md
    // Sec. 10): the depth held in dynamic mode is the same bits either way.
    let fly = |step: &dyn Fn(usize) -> f64| {
        let mut sim = started(Mode::Dynamic, WinchMode::Depth, 15.0 * KNOT, |i| {
            i.winch_depth_demand = 60.0
        });
        let mut time = 0.0;
        for k in 0..300 {
            let h = step(k);
            sim.inputs_mut().ship_yaw_rate = if k >= 100 { 1f64.to_radians() } else { 0.0 };
            sim.step(time, h).unwrap_or_else(|f| panic!("{}", f.error));
            time += h;
        }
        sample(&sim)
    };
    let exact = fly(&|_| 0.2);
    let accumulated = fly(&|k| (k + 1) as f64 * 0.2 - k as f64 * 0.2);
    assert_eq!(exact.depth.to_bits(), accumulated.depth.to_bits());
    assert_eq!(exact.cable.to_bits(), accumulated.cable.to_bits());
    assert_eq!(exact.speed.to_bits(), accumulated.speed.to_bits());
}
