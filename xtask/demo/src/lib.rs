//! The demo (`cargo xtask demo`): one turn entry and exit at 15 kn with 520 ft payed out,
//! flown through the packaged `TowedSystem.fmu` over the FMI 2.0 C ABI in fast mode without
//! and with its turn-rate filter, in accurate mode and in dynamic mode. The dynamic mode (the
//! time-domain model) is the reference: the picture shows the heading difference of every run
//! and the error of each against it, which is what the modes are for. Its winch part
//! ([`winch`]) flies dynamic mode through a harder turn and a slowing with the cable fixed and
//! with the depth held.

pub mod fmu;
pub mod maneuver;
pub mod plot;
pub mod runs;
pub mod winch;

use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Context, Result};

use runs::{CONFIGURATIONS, Run};

/// The demo's results: every run, the reference last.
pub struct Demo {
    pub runs: Vec<Run>,
    /// The winch's runs.
    pub winch: winch::WinchDemo,
}

/// Flies every configuration through the FMU `fmu_path`, unpacked under `out_dir/fmu`.
pub fn fly(fmu_path: &Path, out_dir: &Path) -> Result<Demo> {
    let fmu = fmu::UnpackedFmu::unpack(fmu_path, &out_dir.join("fmu"))?;
    let binary = abi_loader::Binary::load(&fmu.library).map_err(anyhow::Error::msg)?;
    let runs = CONFIGURATIONS
        .into_iter()
        .map(|configuration| runs::fly(&fmu, &binary, configuration))
        .collect::<Result<Vec<_>>>()?;
    let winch = winch::fly(&fmu, &binary)?;
    Ok(Demo { runs, winch })
}

impl Demo {
    /// The reference run (dynamic mode).
    pub fn reference(&self) -> &Run {
        self.runs.last().expect("the demo has runs")
    }

    /// `demo.csv`: time, the ship's heading and turn rate, then every run's heading difference
    /// and body depth, units in brackets.
    pub fn csv(&self) -> String {
        let mut text = String::from("time [s],ship.heading [deg],ship.yawRate [deg/s]");
        for run in &self.runs {
            let key = run.configuration.key;
            write!(text, ",{key}.headingDifference [deg],{key}.body.depth [m]")
                .expect("writing to a String");
        }
        text.push('\n');
        for (index, sample) in self.reference().samples.iter().enumerate() {
            write!(
                text,
                "{:.1},{:.9},{:.6}",
                sample.time,
                maneuver::heading(sample.time).to_degrees(),
                maneuver::yaw_rate(sample.time).to_degrees()
            )
            .expect("writing to a String");
            for run in &self.runs {
                let s = run.samples[index];
                write!(
                    text,
                    ",{:.9},{:.6}",
                    s.heading_difference.to_degrees(),
                    s.body_depth
                )
                .expect("writing to a String");
            }
            text.push('\n');
        }
        text
    }

    /// One line per run: its worst and RMS heading-difference error against the reference
    /// [deg].
    pub fn summary(&self) -> Vec<(&'static str, f64, f64)> {
        self.runs
            .iter()
            .map(|run| {
                let (worst, rms) = runs::error_against(run, self.reference());
                (
                    run.configuration.label,
                    worst.to_degrees(),
                    rms.to_degrees(),
                )
            })
            .collect()
    }
}

/// Flies the demo and writes `demo.csv`, `demo.png`, `winch-demo.csv` and `winch-demo.png` into
/// `out_dir`.
pub fn run(fmu_path: &Path, out_dir: &Path) -> Result<Demo> {
    std::fs::create_dir_all(out_dir).with_context(|| format!("creating {}", out_dir.display()))?;
    let demo = fly(fmu_path, out_dir)?;
    let csv_path = out_dir.join("demo.csv");
    std::fs::write(&csv_path, demo.csv())
        .with_context(|| format!("writing {}", csv_path.display()))?;
    plot::draw(&demo.runs, &out_dir.join("demo.png"))?;
    let winch_csv = out_dir.join("winch-demo.csv");
    std::fs::write(&winch_csv, demo.winch.csv())
        .with_context(|| format!("writing {}", winch_csv.display()))?;
    demo.winch.draw(&out_dir.join("winch-demo.png"))?;
    Ok(demo)
}
