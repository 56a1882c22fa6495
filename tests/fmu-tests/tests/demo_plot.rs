//! The documentation's demo plot shows the binary the FMU ships: `cargo xtask fmu` flies the
//! demo maneuver through the FMU it packages (`target/demo/`) and packs that plot. Checked here:
//! the packaged plot is the demo's latest, and the heading difference the demo recorded is what
//! the packaged binary gives for the demo maneuver now.

use std::io::Read;

use fmu_tests::{
    Fmu, Maneuver, STEP, TRIAL_CABLE_PAYED_OUT, TRIAL_SPEED, TURN_RATE_FROM_HEADING,
    packaged_fmu_path,
};

#[test]
fn packaged_demo_plot_is_flown_through_the_packaged_binary() {
    let fmu_path = packaged_fmu_path();
    let demo_dir = fmu_path
        .parent()
        .and_then(|fmu_dir| fmu_dir.parent())
        .expect("target/fmu/TowedSystem.fmu")
        .join("demo");
    let mut archive = zip::ZipArchive::new(
        std::fs::File::open(&fmu_path)
            .unwrap_or_else(|e| panic!("{}: {e}; run `cargo xtask fmu`", fmu_path.display())),
    )
    .expect("the FMU is a zip archive");
    let mut packaged = Vec::new();
    archive
        .by_name("documentation/demo.png")
        .expect("the FMU's documentation has the demo plot")
        .read_to_end(&mut packaged)
        .expect("readable");
    let flown = std::fs::read(demo_dir.join("demo.png")).expect("target/demo/demo.png");
    assert!(
        packaged == flown,
        "the packaged demo plot is not the demo's latest"
    );

    // demo.csv: time [s], ship.heading, body.heading, headingDifference [rad] (9 decimals), ...
    let csv = std::fs::read_to_string(demo_dir.join("demo.csv")).expect("target/demo/demo.csv");
    let recorded: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|line| {
            line.split(',')
                .nth(3)
                .expect("4 columns")
                .parse()
                .expect("a number")
        })
        .collect();
    let maneuver = Maneuver::demo();
    let fmu = Fmu::load_packaged();
    let mut slave = fmu.instantiate("demo-check");
    slave.set_accurate_mode(TURN_RATE_FROM_HEADING, true);
    for (name, value) in [
        ("ship.speed", TRIAL_SPEED),
        ("cablePayedOut", TRIAL_CABLE_PAYED_OUT),
        ("ship.heading", maneuver.heading(0.0)),
    ] {
        slave.set_real(name, value).expect(name);
    }
    slave.initialize();
    let steps = (maneuver.duration() / STEP).round() as usize;
    assert_eq!(recorded.len(), steps + 1, "demo.csv rows");
    for (step, expected) in recorded.iter().enumerate().skip(1) {
        slave
            .set_real("ship.heading", maneuver.heading(step as f64 * STEP))
            .expect("ship.heading");
        slave.step(STEP);
        let dh = slave.real("headingDifference");
        assert!(
            (dh - expected).abs() < 1e-9,
            "t = {:.1} s: the packaged binary gives DH {dh} rad, the plotted demo {expected} rad",
            step as f64 * STEP
        );
    }
}
