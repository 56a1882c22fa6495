//! usage: demo FMU OUTPUT_DIR
//!
//! Flies the demo maneuver through the FMU in every mode and writes `demo.csv` and `demo.png`
//! into OUTPUT_DIR (see the library's documentation).

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Result, bail};

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [fmu_path, out_dir] = &args[..] else {
        bail!("usage: demo FMU OUTPUT_DIR");
    };
    let out_dir = PathBuf::from(out_dir);
    let started = Instant::now();
    let demo = demo::run(&PathBuf::from(fmu_path), &out_dir)?;
    println!(
        "demo: a 120 deg turn at 1 deg/s, 15 kn, 520 ft payed out, {} steps of {} s in each mode \
         ({:.1} s of computing in all)",
        demo.reference().samples.len() - 1,
        demo::maneuver::STEP,
        started.elapsed().as_secs_f64()
    );
    println!("demo: heading difference against the dynamic model (the reference):");
    for (label, worst, rms) in demo.summary() {
        println!("demo:   {label:<52} worst error {worst:5.1} deg, RMS {rms:4.1} deg");
    }
    let (fixed, held) = demo.winch.worst_depth_errors();
    println!(
        "demo: winch, dynamic mode through a 2 deg/s turn and 15 -> 10 kn, body depth {:.1} m: \
         {fixed:.1} m off at worst with the cable fixed, {held:.2} m holding the depth",
        demo.winch.demand
    );
    println!(
        "demo: wrote {}, {}, {} and {}",
        out_dir.join("demo.csv").display(),
        out_dir.join("demo.png").display(),
        out_dir.join("winch-demo.csv").display(),
        out_dir.join("winch-demo.png").display()
    );
    Ok(())
}
