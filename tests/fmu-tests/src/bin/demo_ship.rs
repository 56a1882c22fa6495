//! The ship demo (`cargo xtask demo-ship`): the paper's Table 8 runs by rudder (USS Brown,
//! file 21: -15 deg at 12.825 kn, file 23: +15 deg at 12.798 kn) flown by the packaged
//! `ShipManoeuvring.fmu` towing the packaged `TowedSystem.fmu`, coupled both ways (ship speed,
//! heading, yaw rate and sway to the tow; the tow's force at the tow point to the ship), with
//! the rust-fmi importer. Writes `ship-demo.csv` and `ship-demo.png` (rudder, ship and body
//! headings, speed, heading difference) and prints the steady turn of each run beside the
//! paper's.
//!
//! usage: demo_ship TOWED_SYSTEM_FMU SHIP_FMU OUTPUT_DIR

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use fmu_tests::towed_ship::{Run, STRAIGHT, Sample, TABLE_8_RUNS, TURN, fly_at_the_runs_speed};
use fmu_tests::{Fmu, deg};
use plotters::prelude::*;
use towsim::units::KNOT;

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [tow_path, ship_path, out_dir] = &args[..] else {
        bail!("usage: demo_ship TOWED_SYSTEM_FMU SHIP_FMU OUTPUT_DIR");
    };
    let out_dir = PathBuf::from(out_dir);
    std::fs::create_dir_all(&out_dir)?;
    let tow = Fmu::load(PathBuf::from(tow_path));
    let ship = Fmu::load(PathBuf::from(ship_path));
    let mut runs = Vec::new();
    for run in &TABLE_8_RUNS {
        let (demand, samples) = fly_at_the_runs_speed(&tow, &ship, run);
        runs.push((run, demand, samples));
    }
    let mut csv = String::from(
        "file,time_s,rudder_deg,ship_heading_deg,body_heading_deg,speed_kn,heading_difference_deg\n",
    );
    println!(
        "demo-ship: Table 8 runs, ship towing the default system (fast mode, 520 ft)\n\
         file  rudder  demand   speed     turn rate (paper)          DH (paper)"
    );
    for (run, demand, samples) in &runs {
        for s in samples {
            writeln!(
                csv,
                "{},{:.1},{:.4},{:.4},{:.4},{:.4},{:.4}",
                run.file,
                s.time,
                deg(s.rudder),
                deg(s.ship_heading),
                deg(s.body_heading),
                s.speed / KNOT,
                deg(s.heading_difference)
            )?;
        }
        let last = samples.last().expect("samples");
        let rate = deg(last.yaw_rate);
        println!(
            "{:>4}  {:>+5.0}  {:>5.2} kn {:>6.3} kn  {:>+6.3} deg/s ({:+.3}, {:+.1} %)  {:>+6.2} deg ({:+.2})",
            run.file,
            run.rudder,
            demand / KNOT,
            last.speed / KNOT,
            rate,
            run.turn_rate,
            100.0 * (rate / run.turn_rate - 1.0),
            deg(last.heading_difference),
            run.heading_difference,
        );
    }
    let csv_path = out_dir.join("ship-demo.csv");
    std::fs::write(&csv_path, csv).with_context(|| format!("writing {}", csv_path.display()))?;
    let png_path = out_dir.join("ship-demo.png");
    plot(&runs, &png_path)?;
    println!(
        "demo-ship: wrote {} and {}",
        csv_path.display(),
        png_path.display()
    );
    Ok(())
}

/// One panel's quantity of a sample.
type Curve = fn(&Sample) -> f64;
/// One panel: its title, its unit and its curves by name.
type Chart = (&'static str, &'static str, Vec<(&'static str, Curve)>);

fn plot(runs: &[(&Run, f64, Vec<Sample>)], path: &Path) -> Result<()> {
    fmu_tests::register_plot_font()?;
    let root = BitMapBackend::new(path, (1600, 1000)).into_drawing_area();
    root.fill(&WHITE)?;
    let panels = root.split_evenly((2, 2));
    let font = ("sans-serif", 16);
    let time_end = STRAIGHT + TURN;
    let colors = [BLUE, RED];
    let charts: [Chart; 4] = [
        ("Rudder", "[deg]", vec![("rudder", |s| deg(s.rudder))]),
        (
            "Headings (continuous)",
            "[deg]",
            vec![
                ("ship", |s| deg(s.ship_heading)),
                ("body", |s| {
                    // Within half a turn of the ship's, which is continuous.
                    let turn = 2.0 * std::f64::consts::PI;
                    let relative = (s.body_heading - s.ship_heading + 0.5 * turn).rem_euclid(turn)
                        - 0.5 * turn;
                    deg(s.ship_heading + relative)
                }),
            ],
        ),
        ("Ship speed", "[kn]", vec![("speed", |s| s.speed / KNOT)]),
        (
            "Heading difference (ship - body)",
            "[deg]",
            vec![("DH", |s| deg(s.heading_difference))],
        ),
    ];
    for (panel, (title, unit, curves)) in panels.iter().zip(charts) {
        let values: Vec<f64> = runs
            .iter()
            .flat_map(|(_, _, samples)| {
                samples
                    .iter()
                    .flat_map(|s| curves.iter().map(move |(_, f)| f(s)))
            })
            .collect();
        let low = values.iter().copied().fold(f64::INFINITY, f64::min);
        let high = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let margin = 0.05 * (high - low).max(0.1);
        let mut chart = ChartBuilder::on(panel)
            .caption(title, ("sans-serif", 22))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..time_end, (low - margin)..(high + margin))?;
        chart
            .configure_mesh()
            .x_desc("time [s]")
            .y_desc(unit)
            .label_style(font)
            .draw()?;
        for ((run, _, samples), color) in runs.iter().zip(colors) {
            for (k, (name, f)) in curves.iter().enumerate() {
                let style = if k == 0 {
                    color.stroke_width(2)
                } else {
                    color.mix(0.5).stroke_width(2)
                };
                chart
                    .draw_series(LineSeries::new(
                        samples.iter().map(|s| (s.time, f(s))),
                        style,
                    ))?
                    .label(format!(
                        "file {} ({:+.0} deg): {name}",
                        run.file, run.rudder
                    ))
                    .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], style));
            }
        }
        chart
            .configure_series_labels()
            .label_font(font)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperLeft)
            .draw()?;
    }
    root.present()?;
    Ok(())
}
