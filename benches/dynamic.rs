//! Time-domain model speed (target: at least 100 times faster than real time on one core with the
//! default discretization, goal 1000; docs/dynamic-model.md, "Measured"): each benchmark advances
//! the default system by 10 s of model time in 1 s communication steps, so the real-time factor is
//! 10 s over the time shown. Default discretization: 4 m segments (faired cable and trailing
//! lines), EA from a 1700 m/s axial wave speed, semi-implicit Euler at 0.9 of its stability limit.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use towsim::dynamic::{DynamicInputs, DynamicModel, DynamicOptions, Steering};
use towsim::units::{FOOT, KNOT};
use towsim::{Condition, TowedSystem};

fn condition(turn_rate_deg_per_s: f64) -> Condition {
    Condition {
        ship_speed: 15.0 * KNOT,
        turn_rate: turn_rate_deg_per_s.to_radians(),
        cable_payed_out: 520.0 * FOOT,
    }
}

fn ten_seconds(model: &mut DynamicModel, rate_deg_per_s: f64) {
    let c = condition(rate_deg_per_s);
    let inputs = DynamicInputs {
        ship_speed: c.ship_speed,
        steering: Steering::YawRate(c.turn_rate),
        cable_payed_out: c.cable_payed_out,
        drift_angle: None,
    };
    for _ in 0..10 {
        model.advance(black_box(&inputs), 1.0).unwrap();
    }
}

fn dynamic(c: &mut Criterion) {
    let system = TowedSystem::default_system();
    let options = DynamicOptions::default();
    let straight = DynamicModel::start(&system, options, &condition(0.0), 0.0).unwrap();
    let turning = DynamicModel::start(&system, options, &condition(1.0), 0.0).unwrap();
    let mut group = c.benchmark_group("dynamic, 10 s of model time");
    group.sample_size(20);
    group.bench_function("straight tow", |b| {
        b.iter_batched_ref(
            || straight.clone(),
            |m| ten_seconds(m, 0.0),
            criterion::BatchSize::LargeInput,
        )
    });
    group.bench_function("steady turn 1 deg/s", |b| {
        b.iter_batched_ref(
            || turning.clone(),
            |m| ten_seconds(m, 1.0),
            criterion::BatchSize::LargeInput,
        )
    });
    // Transient: the first 10 s of a 1 deg/s turn entered from straight tow.
    group.bench_function("turn entry 0 -> 1 deg/s", |b| {
        b.iter_batched_ref(
            || straight.clone(),
            |m| ten_seconds(m, 1.0),
            criterion::BatchSize::LargeInput,
        )
    });
    group.finish();
}

criterion_group!(benches, dynamic);
criterion_main!(benches);
