//! Soaks: many steps of every mode with inputs that keep changing (speed, heading and the
//! winch all moving, a state saved, serialized and freed now and then), through the C ABI as an
//! importer calls it. Resident memory stays flat after a warm-up and the time per step stays
//! flat: a leak or a history that grows with the run would show as either.
//!
//! The measuring runs in a process of its own (this test binary again), so that no other test
//! shares its memory or its cores. `cargo xtask test` runs it short (the properties, with a time
//! tolerance a loaded machine keeps); `cargo xtask hostile --long` runs 1e7 fast-mode, 1e6
//! accurate-mode and 1e5 dynamic-mode steps with the 10 % tolerance.

use std::ffi::c_char;
use std::ptr::null_mut;
use std::time::Instant;

use towsim::TowedSystem;
use towsim::fmi::ffi::*;
use towsim::fmi::variables::{MODE_ACCURATE, MODE_DYNAMIC, MODE_FAST, VarId};

use crate::support::instantiate;

/// Steps per mode of the short soak (fast, accurate, dynamic).
const SHORT_STEPS: [usize; 3] = [500_000, 5_000, 3_000];
/// Largest ratio of the last tenth's time per step to the first tenth's (of a fresh instance,
/// timed right after the run: see [`soak`]) in the short soak: a
/// property check on a machine that may be busy with other work, not a benchmark. The time is
/// the stepping thread's CPU time, which other processes do not add to, and each tenth's figure
/// is its fastest block, which what load still adds (caches, frequency) slows least.
const SHORT_TIME_RATIO: f64 = 1.5;
/// Largest growth of resident memory after the warm-up (the first tenth) [KiB].
const MEMORY_GROWTH_KIB: i64 = 1024;
/// Blocks the run is timed and measured in.
const BLOCKS: usize = 200;
/// Every how many steps a state is taken, serialized, read back and freed.
const STATE_EVERY: usize = 1000;

const STEP: f64 = 0.2;

/// CPU time this thread has run [s].
fn thread_cpu_seconds() -> f64 {
    let mut now = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes the timespec it is given, which lives for the call.
    let status = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut now) };
    assert_eq!(status, 0, "clock_gettime(CLOCK_THREAD_CPUTIME_ID)");
    now.tv_sec as f64 + now.tv_nsec as f64 * 1e-9
}

/// Resident memory of this process [KiB] (`VmRSS` of /proc/self/status).
fn resident_kib() -> i64 {
    let status = std::fs::read_to_string("/proc/self/status").expect("/proc/self/status");
    status
        .lines()
        .find_map(|line| line.strip_prefix("VmRSS:"))
        .and_then(|rest| rest.trim().trim_end_matches("kB").trim().parse().ok())
        .expect("a VmRSS line")
}

/// What one mode's soak measured.
#[derive(Debug)]
struct Figures {
    mode: i32,
    steps: usize,
    seconds: f64,
    /// Resident memory after the warm-up [KiB].
    resident_after_warm_up: i64,
    /// Largest resident memory after it, less the above [KiB].
    growth: i64,
    /// CPU time per step of the first and last tenth (fastest block of each) [s].
    first_tenth: f64,
    last_tenth: f64,
    /// The same of the first tenth again, in a fresh instance right after the run [s].
    fresh_first_tenth: f64,
    /// Mean wall-clock time per step of the first and last tenth [s].
    first_tenth_mean: f64,
    last_tenth_mean: f64,
}

fn reference(id: VarId) -> fmi2ValueReference {
    id.variable().value_reference
}

/// The inputs at `time` [s]: speed 12 to 18 kn, a weave of turns both ways up to about
/// 1 deg/s, the winch paying out and hauling in 15 % of the drum.
fn inputs(time: f64, cable_low: f64, cable_high: f64) -> [f64; 3] {
    let knot = 1852.0 / 3600.0;
    let speed = (15.0 + 3.0 * (time / 300.0).sin()) * knot;
    let heading = 0.3 * (time / 60.0).sin() + 0.5 * (time / 37.0).sin();
    let mid = 0.5 * (cable_low + cable_high);
    let cable = mid + 0.5 * (cable_high - cable_low) * (time / 400.0).sin();
    [speed, heading, cable]
}

/// An instance of `mode`, set up and initialised at the inputs of time 0.
fn start(mode: i32) -> fmi2Component {
    let c = instantiate("soak", None);
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
    assert_eq!(fmi2SetInteger(c, &reference(VarId::Mode), 1, &mode), 0);
    set_inputs(c, 0.0);
    assert_eq!(fmi2EnterInitializationMode(c), 0);
    assert_eq!(fmi2ExitInitializationMode(c), 0);
    c
}

/// The drum's capacity of the default system [m], found once: not on the stepping path.
fn drum() -> f64 {
    static DRUM: std::sync::LazyLock<f64> =
        std::sync::LazyLock::new(|| TowedSystem::default_system().max_cable_payed_out());
    *DRUM
}

/// The inputs of `time` [s] set in `c`.
fn set_inputs(c: fmi2Component, time: f64) {
    let references = [
        reference(VarId::ShipSpeed),
        reference(VarId::ShipHeading),
        reference(VarId::CablePayedOut),
    ];
    let values = inputs(time, 0.8 * drum(), 0.95 * drum());
    assert_eq!(fmi2SetReal(c, references.as_ptr(), 3, values.as_ptr()), 0);
}

/// What blocks of steps measured: wall-clock and CPU time [s] and resident memory after each
/// [KiB].
#[derive(Default)]
struct Blocks {
    seconds: Vec<f64>,
    cpu_seconds: Vec<f64>,
    resident: Vec<i64>,
}

/// Blocks `blocks` of `block` steps each of `c` in `mode`, each timed.
fn run_blocks(c: fmi2Component, mode: i32, block: usize, blocks: std::ops::Range<usize>) -> Blocks {
    let outputs: Vec<fmi2ValueReference> = (200..=211).collect();
    let mut values = vec![0.0; outputs.len()];
    let mut measured = Blocks::default();
    for b in blocks {
        let block_started = Instant::now();
        let cpu_started = thread_cpu_seconds();
        for k in b * block..(b + 1) * block {
            let time = k as f64 * STEP;
            set_inputs(c, time + STEP);
            let status = fmi2DoStep(c, time, STEP, 1);
            assert!(status <= 1, "mode {mode}, step {k}: status {status}");
            assert_eq!(
                fmi2GetReal(c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()),
                0
            );
            assert!(values.iter().all(|x| x.is_finite()), "step {k}: {values:?}");
            if k % STATE_EVERY == 0 {
                round_trip_state(c);
            }
        }
        measured.seconds.push(block_started.elapsed().as_secs_f64());
        measured
            .cpu_seconds
            .push(thread_cpu_seconds() - cpu_started);
        measured.resident.push(resident_kib());
    }
    measured
}

/// `steps` steps of `mode` in one instance through the C ABI, then the first tenth again in a
/// fresh instance: timed at the same hour as the last tenth, it is what the last tenth's time
/// is held against, so that a machine that runs slower late in the soak (other work, its
/// clock) is not taken for a run that slows down.
fn soak(mode: i32, steps: usize) -> Figures {
    let c = start(mode);
    let block = (steps / BLOCKS).max(1);
    let started = Instant::now();
    let run = run_blocks(c, mode, block, 0..BLOCKS);
    let seconds = started.elapsed().as_secs_f64();
    let tenth = BLOCKS / 10;
    let fresh = start(mode);
    let again = run_blocks(fresh, mode, block, 0..tenth);
    for instance in [c, fresh] {
        fmi2Terminate(instance);
        fmi2FreeInstance(instance);
    }

    let per_step = |blocks: &[f64], pick: fn(&[f64]) -> f64| pick(blocks) / block as f64;
    let fastest = |blocks: &[f64]| blocks.iter().cloned().fold(f64::INFINITY, f64::min);
    let mean = |blocks: &[f64]| blocks.iter().sum::<f64>() / blocks.len() as f64;
    let first_and_last = |blocks: &[f64], pick: fn(&[f64]) -> f64| {
        (
            per_step(&blocks[..tenth], pick),
            per_step(&blocks[BLOCKS - tenth..], pick),
        )
    };
    let (first_tenth, last_tenth) = first_and_last(&run.cpu_seconds, fastest);
    let (first_tenth_mean, last_tenth_mean) = first_and_last(&run.seconds, mean);
    let after_warm_up = run.resident[tenth - 1];
    Figures {
        mode,
        steps: block * BLOCKS,
        seconds,
        resident_after_warm_up: after_warm_up,
        growth: run.resident[tenth..].iter().max().unwrap() - after_warm_up,
        first_tenth,
        last_tenth,
        fresh_first_tenth: per_step(&again.cpu_seconds, fastest),
        first_tenth_mean,
        last_tenth_mean,
    }
}

/// A state taken, serialized, read back and both freed, as a master that checkpoints does.
fn round_trip_state(c: fmi2Component) {
    let mut state: fmi2FMUstate = null_mut();
    assert_eq!(fmi2GetFMUstate(c, &mut state), 0);
    let mut size = 0usize;
    assert_eq!(fmi2SerializedFMUstateSize(c, state, &mut size), 0);
    let mut bytes = vec![0 as c_char; size];
    assert_eq!(fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), size), 0);
    let mut restored: fmi2FMUstate = null_mut();
    assert_eq!(
        fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut restored),
        0
    );
    assert_eq!(fmi2FreeFMUstate(c, &mut restored), 0);
    assert_eq!(fmi2FreeFMUstate(c, &mut state), 0);
}

/// The steps per mode and the time tolerance: `TOWSIM_SOAK_STEPS` ("fast,accurate,dynamic")
/// and `TOWSIM_SOAK_TIME_RATIO` (set by `cargo xtask hostile --long`), else the short soak's.
fn configuration() -> ([usize; 3], f64) {
    let steps = std::env::var("TOWSIM_SOAK_STEPS")
        .ok()
        .map(|text| {
            let numbers: Vec<usize> = text
                .split(',')
                .map(|n| n.trim().parse().expect("TOWSIM_SOAK_STEPS: numbers"))
                .collect();
            numbers
                .try_into()
                .expect("TOWSIM_SOAK_STEPS: three numbers")
        })
        .unwrap_or(SHORT_STEPS);
    let ratio = std::env::var("TOWSIM_SOAK_TIME_RATIO")
        .ok()
        .map(|text| text.parse().expect("TOWSIM_SOAK_TIME_RATIO: a number"))
        .unwrap_or(SHORT_TIME_RATIO);
    (steps, ratio)
}

/// The soak itself, in the process [`soaks_keep_memory_and_time_per_step_flat`] starts (or
/// the one `cargo xtask hostile --long` starts).
#[test]
#[ignore = "run in a process of its own by soaks_keep_memory_and_time_per_step_flat"]
fn soak_in_a_process_of_its_own() {
    let (steps, ratio) = configuration();
    let mut failures = Vec::new();
    for (mode, n) in [MODE_FAST, MODE_ACCURATE, MODE_DYNAMIC]
        .into_iter()
        .zip(steps)
    {
        let f = soak(mode, n);
        println!(
            "soak mode {}: {} steps in {:.1} s; resident {} KiB after the warm-up, grew by {} \
             KiB after it; CPU time per step (fastest block) first tenth {:.3} us, last tenth \
             {:.3} us, ratio {:.3}; the first tenth again in a fresh instance {:.3} us, last \
             tenth over it {:.3}; wall-clock means {:.3} us and {:.3} us, ratio {:.3}",
            f.mode,
            f.steps,
            f.seconds,
            f.resident_after_warm_up,
            f.growth,
            f.first_tenth * 1e6,
            f.last_tenth * 1e6,
            f.last_tenth / f.first_tenth,
            f.fresh_first_tenth * 1e6,
            f.last_tenth / f.fresh_first_tenth,
            f.first_tenth_mean * 1e6,
            f.last_tenth_mean * 1e6,
            f.last_tenth_mean / f.first_tenth_mean,
        );
        if f.growth > MEMORY_GROWTH_KIB {
            failures.push(format!(
                "mode {mode}: resident memory grew by {} KiB after the warm-up (allowed: {MEMORY_GROWTH_KIB} KiB)",
                f.growth
            ));
        }
        if f.last_tenth > ratio * f.fresh_first_tenth {
            failures.push(format!(
                "mode {mode}: the last tenth's time per step is {:.3} times the first tenth's \
                 of a fresh instance timed right after it (allowed: {ratio})",
                f.last_tenth / f.fresh_first_tenth
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn soaks_keep_memory_and_time_per_step_flat() {
    let output = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--ignored",
            "--exact",
            "soak::soak_in_a_process_of_its_own",
            "--nocapture",
            "--test-threads=1",
        ])
        .output()
        .expect("run the soak's process");
    let stdout = String::from_utf8_lossy(&output.stdout);
    let figures: Vec<&str> = stdout
        .lines()
        .filter(|l| l.contains("soak mode "))
        .collect();
    println!("{}", figures.join("\n"));
    assert!(
        output.status.success(),
        "the soak failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert_eq!(figures.len(), 3, "{stdout}");
}
