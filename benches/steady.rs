//! Steady-solver speed (the project's targets on one core, default system, 15 kn, 520 ft payed
//! out): steady turn from cold <= 1 ms median, warm-started <= 0.3 ms, straight tow <= 0.3 ms.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use towsim::units::{FOOT, KNOT};
use towsim::{Condition, SteadySolver, TowedSystem};

fn condition(turn_rate_deg_per_s: f64) -> Condition {
    Condition {
        ship_speed: 15.0 * KNOT,
        turn_rate: turn_rate_deg_per_s.to_radians(),
        cable_payed_out: 520.0 * FOOT,
    }
}

fn steady(c: &mut Criterion) {
    let solver = SteadySolver::new(TowedSystem::default_system());
    c.bench_function("straight tow", |b| {
        b.iter(|| solver.solve_cold(black_box(&condition(0.0))).unwrap())
    });
    c.bench_function("steady turn 1 deg/s, cold", |b| {
        b.iter(|| solver.solve_cold(black_box(&condition(1.0))).unwrap())
    });
    // Warm: alternate between two nearby turn rates, each solve starting from the other's.
    let mut warm = SteadySolver::new(TowedSystem::default_system());
    warm.solve(&condition(1.0)).unwrap();
    let mut flip = false;
    c.bench_function("steady turn 1 deg/s, warm from 1.01 deg/s", |b| {
        b.iter(|| {
            flip = !flip;
            let rate = if flip { 1.01 } else { 1.0 };
            warm.solve(black_box(&condition(rate))).unwrap()
        })
    });
}

criterion_group!(benches, steady);
criterion_main!(benches);
