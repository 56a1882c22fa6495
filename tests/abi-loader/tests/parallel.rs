//! Instances share nothing (docs/interface.md Sec. 5.5), tried as a master that steps
//! instances in parallel does: eight instances of the packaged linux64 binary on eight threads
//! at once, the three modes mixed, each flying its own maneuver, give bit for bit what the same
//! runs give one after another.
//!
//! Needs the packaged FMU (`cargo xtask fmu`).

mod support;

use abi_loader::{Binary, MODES, Maneuver, fly_in_parallel};
use support::{Unpacked, bits};

#[test]
fn eight_instances_on_eight_threads_give_bit_for_bit_what_they_give_one_after_another() {
    let fmu = Unpacked::new("parallel");
    let binary = Binary::load(&fmu.linux64()).expect("load linux64");
    let (location, guid) = (fmu.location(), towsim::fmi::model_description::guid());
    let runs: Vec<(i32, Maneuver)> = (0..8)
        .map(|k| (MODES[k % MODES.len()].0, Maneuver::numbered(k)))
        .collect();
    let one_after_another: Vec<Vec<[f64; 12]>> = runs
        .iter()
        .map(|(mode, maneuver)| {
            binary
                .fly(&location, guid, *mode, maneuver)
                .expect("flies alone")
        })
        .collect();
    let at_once = fly_in_parallel(&binary, &location, guid, &runs);
    for (k, ((mode, _), (alone, together))) in runs
        .iter()
        .zip(one_after_another.iter().zip(at_once))
        .enumerate()
    {
        let together = together.unwrap_or_else(|e| panic!("instance {k} (mode {mode}): {e}"));
        assert_eq!(
            bits(alone),
            bits(&together),
            "instance {k} (mode {mode}) on its thread differs from its run alone"
        );
    }
    // Each flew its own: no two instances of one mode gave the same outputs.
    for (a, b) in [(0, 3), (1, 4), (2, 5), (3, 6), (4, 7)] {
        assert_ne!(bits(&one_after_another[a]), bits(&one_after_another[b]));
    }
    fmu.remove();
}
