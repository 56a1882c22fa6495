//! The demo's results are the packaged binary's: `cargo xtask fmu` flies the demo through the
//! FMU it packages (`target/demo/`) and packs that plot into the FMU's documentation. Checked
//! here: the packaged plot is the demo's latest, the heading differences the demo recorded are
//! what the packaged binary gives now, and the README's table of the modes' errors is this
//! demo's.

use std::io::Read;
use std::path::{Path, PathBuf};

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace().join("target"))
}

fn packaged_fmu() -> PathBuf {
    let path = target_dir().join("fmu/TowedSystem.fmu");
    assert!(
        path.exists(),
        "{}: run `cargo xtask fmu` first (or `cargo xtask test`)",
        path.display()
    );
    path
}

/// Flies the demo again through the packaged FMU (unpacked under `target/demo-check/`), once
/// for both tests: flown from two test threads at once, the two unpackings into the same
/// directory could trip over each other.
fn fly_again() -> &'static demo::Demo {
    static FLOWN: std::sync::OnceLock<demo::Demo> = std::sync::OnceLock::new();
    FLOWN.get_or_init(|| {
        demo::fly(&packaged_fmu(), &target_dir().join("demo-check")).expect("the demo flies")
    })
}

#[test]
fn packaged_demo_plot_and_results_are_the_packaged_binary_s() {
    let mut archive =
        zip::ZipArchive::new(std::fs::File::open(packaged_fmu()).expect("the FMU opens"))
            .expect("the FMU is a zip archive");
    let mut packaged = Vec::new();
    archive
        .by_name("documentation/demo.png")
        .expect("the FMU's documentation has the demo plot")
        .read_to_end(&mut packaged)
        .expect("readable");
    let demo_dir = target_dir().join("demo");
    let flown = std::fs::read(demo_dir.join("demo.png")).expect("target/demo/demo.png");
    assert!(
        packaged == flown,
        "the packaged demo plot is not the demo's latest"
    );

    let recorded = std::fs::read_to_string(demo_dir.join("demo.csv")).expect("demo.csv");
    let now = fly_again();
    assert_eq!(
        recorded,
        now.csv(),
        "target/demo/demo.csv is not what the packaged binary gives for the demo now"
    );
}

#[test]
fn readme_table_of_the_modes_errors_is_the_demo_s() {
    let readme = std::fs::read_to_string(workspace().join("README.md")).expect("README.md");
    for (label, worst, rms) in fly_again().summary().into_iter().take(3) {
        let row = format!("| {label} | {worst:.1} deg | {rms:.1} deg |");
        assert!(
            readme.lines().any(|line| line.trim() == row),
            "README.md should have the row\n{row}\n(the demo's figures against the dynamic model)"
        );
    }
}

#[test]
fn the_winch_demo_holds_the_depth_the_fixed_cable_loses_and_is_the_recorded_one() {
    let winch = &fly_again().winch;
    let (fixed, held) = winch.worst_depth_errors();
    // A fixed cable lets the body sink some 3 m in the turn and some 30 m at 10 kn; held, it is
    // off by the turn's onset and end only (docs/dynamic-model.md, "The winch": the 5 m
    // through the slowing, 1 m from a minute into the turn, are the simulation's tests).
    assert!(fixed > 25.0, "fixed cable {fixed} m");
    assert!(held < 5.0 && held < fixed / 8.0, "depth held {held} m");
    let recorded = std::fs::read_to_string(target_dir().join("demo/winch-demo.csv"))
        .expect("target/demo/winch-demo.csv");
    assert_eq!(
        recorded,
        winch.csv(),
        "target/demo/winch-demo.csv is not what the packaged binary gives now"
    );
}
