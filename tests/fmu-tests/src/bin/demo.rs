//! The demo (`cargo xtask demo`): flies the README's maneuver through the packaged FMU with the
//! rust-fmi importer, as a simulation tool would, and writes `demo.csv` and `demo.png`.
//!
//! usage: demo FMU OUTPUT_DIR

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use fmu_tests::{
    Fmu, Maneuver, STEP, TRIAL_CABLE_PAYED_OUT, TRIAL_SPEED, TURN_RATE_FROM_HEADING, deg, leg_start,
};
use plotters::prelude::*;

/// One communication point of the run, SI, earth axes x north, y east (docs/physics.md Sec. 2).
struct Sample {
    time: f64,
    ship_heading: f64,
    body_heading: f64,
    heading_difference: f64,
    body_depth: f64,
    body_trail: f64,
    body_cross_trail: f64,
    ship_x: f64,
    ship_y: f64,
    body_x: f64,
    body_y: f64,
}

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [fmu_path, out_dir] = &args[..] else {
        bail!("usage: demo FMU OUTPUT_DIR");
    };
    let out_dir = PathBuf::from(out_dir);
    std::fs::create_dir_all(&out_dir)?;
    let maneuver = Maneuver::demo();

    let fmu = Fmu::load(PathBuf::from(fmu_path));
    let started = Instant::now();
    let samples = fly(&fmu, &maneuver)?;
    let run_time = started.elapsed();

    let csv_path = out_dir.join("demo.csv");
    std::fs::write(&csv_path, csv(&samples))
        .with_context(|| format!("writing {}", csv_path.display()))?;
    let png_path = out_dir.join("demo.png");
    plot(&samples, &png_path)?;
    summary(&samples, &maneuver, run_time.as_secs_f64());
    println!(
        "demo: wrote {} and {}",
        csv_path.display(),
        png_path.display()
    );
    Ok(())
}

fn fly(fmu: &Fmu, maneuver: &Maneuver) -> Result<Vec<Sample>> {
    let mut slave = fmu.instantiate("demo");
    slave.set_accurate_mode(TURN_RATE_FROM_HEADING, true);
    slave
        .set_real("ship.speed", TRIAL_SPEED)
        .ok()
        .context("set ship.speed")?;
    slave
        .set_real("cablePayedOut", TRIAL_CABLE_PAYED_OUT)
        .ok()
        .context("set cablePayedOut")?;
    slave
        .set_real("ship.heading", maneuver.heading(0.0))
        .ok()
        .context("set ship.heading")?;
    slave.initialize();

    // The body's position needs the tow point, half a ship length aft of the centre of gravity
    // for the default system (docs/physics.md Sec. 5).
    let towpoint_aft = towsim::TowedSystem::default_system().ship.towpoint_offset();
    let steps = (maneuver.duration() / STEP).round() as usize;
    let (mut ship_x, mut ship_y) = (0.0, 0.0);
    let mut samples = Vec::with_capacity(steps + 1);
    let mut record = |slave: &mut fmu_tests::Slave, ship_x: f64, ship_y: f64| {
        let outputs = slave.outputs();
        let ship_heading = slave.real("ship.heading");
        let (forward, starboard) = (
            (ship_heading.cos(), ship_heading.sin()),
            (-ship_heading.sin(), ship_heading.cos()),
        );
        let aft = towpoint_aft + outputs.body_trail;
        samples.push(Sample {
            time: slave.time(),
            ship_heading,
            body_heading: outputs.body_heading,
            heading_difference: outputs.heading_difference,
            body_depth: outputs.body_depth,
            body_trail: outputs.body_trail,
            body_cross_trail: outputs.body_cross_trail,
            ship_x,
            ship_y,
            body_x: ship_x - aft * forward.0 + outputs.body_cross_trail * starboard.0,
            body_y: ship_y - aft * forward.1 + outputs.body_cross_trail * starboard.1,
        });
    };
    record(&mut slave, ship_x, ship_y);
    for step in 0..steps {
        let time = step as f64 * STEP;
        // The heading the ship reaches at the end of the step, so that the outputs read at
        // t + h and the ship's heading in the same row belong to the same instant.
        slave
            .set_real("ship.heading", maneuver.heading(time + STEP))
            .ok()
            .with_context(|| format!("set ship.heading at t = {time} s"))?;
        slave.step(STEP);
        // The centre of gravity moves along the mean heading of the step (drift angle ignored).
        let mean_heading = maneuver.heading(time + 0.5 * STEP);
        ship_x += TRIAL_SPEED * STEP * mean_heading.cos();
        ship_y += TRIAL_SPEED * STEP * mean_heading.sin();
        record(&mut slave, ship_x, ship_y);
    }
    Ok(samples)
}

fn csv(samples: &[Sample]) -> String {
    let mut text = String::from(
        "time [s],ship.heading [rad],body.heading [rad],headingDifference [rad],body.depth [m],\
         body.trail [m],body.crossTrail [m],ship.x north [m],ship.y east [m],body.x north [m],\
         body.y east [m]\n",
    );
    for s in samples {
        writeln!(
            text,
            "{:.1},{:.9},{:.9},{:.9},{:.6},{:.6},{:.6},{:.4},{:.4},{:.4},{:.4}",
            s.time,
            s.ship_heading,
            s.body_heading,
            s.heading_difference,
            s.body_depth,
            s.body_trail,
            s.body_cross_trail,
            s.ship_x,
            s.ship_y,
            s.body_x,
            s.body_y
        )
        .expect("writing to a String");
    }
    text
}

fn summary(samples: &[Sample], maneuver: &Maneuver, run_time: f64) {
    let window = |from: f64, to: f64| {
        samples
            .iter()
            .filter(move |s| s.time > from && s.time <= to)
    };
    let starboard_end = leg_start(maneuver, 3);
    let starboard = window(leg_start(maneuver, 1), starboard_end)
        .map(|s| s.heading_difference)
        .fold(f64::NEG_INFINITY, f64::max);
    let port = window(leg_start(maneuver, 3), maneuver.duration())
        .map(|s| s.heading_difference)
        .fold(f64::INFINITY, f64::min);
    let depth_min = samples
        .iter()
        .map(|s| s.body_depth)
        .fold(f64::INFINITY, f64::min);
    let depth_max = samples
        .iter()
        .map(|s| s.body_depth)
        .fold(f64::NEG_INFINITY, f64::max);
    println!(
        "demo: 15 kn, 520 ft payed out, accurate mode, {} steps of {STEP} s",
        samples.len() - 1
    );
    println!(
        "demo: starboard turn: max heading difference {:+.2} deg",
        deg(starboard)
    );
    println!(
        "demo: port turn:      min heading difference {:+.2} deg",
        deg(port)
    );
    println!(
        "demo: body depth {:.1} to {:.1} m ({:.0} to {:.0} ft)",
        depth_min,
        depth_max,
        depth_min / towsim::units::FOOT,
        depth_max / towsim::units::FOOT
    );
    println!(
        "demo: run time {run_time:.2} s for {:.0} s simulated",
        maneuver.duration()
    );
}

fn plot(samples: &[Sample], path: &Path) -> Result<()> {
    fmu_tests::register_plot_font()?;
    let root = BitMapBackend::new(path, (1600, 700)).into_drawing_area();
    root.fill(&WHITE)?;
    let (left, right) = root.split_horizontally(900);
    let font = ("sans-serif", 18);

    let time_end = samples.last().map_or(1.0, |s| s.time);
    let degrees: Vec<[f64; 3]> = samples
        .iter()
        .map(|s| {
            // Drawn within half a turn of the ship's heading, so that the curve follows the
            // ship's even where a wrapped heading input jumps at north.
            let turn = 2.0 * std::f64::consts::PI;
            let relative =
                (s.body_heading - s.ship_heading + 0.5 * turn).rem_euclid(turn) - 0.5 * turn;
            [
                deg(s.ship_heading),
                deg(s.ship_heading + relative),
                deg(s.heading_difference),
            ]
        })
        .collect();
    let low = degrees
        .iter()
        .flatten()
        .copied()
        .fold(f64::INFINITY, f64::min);
    let high = degrees
        .iter()
        .flatten()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    let margin = 0.05 * (high - low).max(1.0);
    let mut headings = ChartBuilder::on(&left)
        .caption(
            "Headings (accurate mode, 15 kn, 520 ft)",
            ("sans-serif", 24),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..time_end, (low - margin)..(high + margin))?;
    headings
        .configure_mesh()
        .x_desc("time [s]")
        .y_desc("[deg]")
        .label_style(font)
        .draw()?;
    let series = [
        ("ship heading", BLUE, 0),
        ("body heading", RED, 1),
        ("heading difference (ship - body)", BLACK, 2),
    ];
    for (label, color, column) in series {
        headings
            .draw_series(LineSeries::new(
                samples
                    .iter()
                    .zip(&degrees)
                    .map(|(s, d)| (s.time, d[column])),
                color.stroke_width(2),
            ))?
            .label(label)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], color.stroke_width(2)));
    }
    headings
        .configure_series_labels()
        .label_font(font)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperLeft)
        .draw()?;

    // Tracks seen from above: east to the right, north up, the same scale on both axes.
    let east = samples.iter().flat_map(|s| [s.ship_y, s.body_y]);
    let north = samples.iter().flat_map(|s| [s.ship_x, s.body_x]);
    let (east_min, east_max) = bounds(east);
    let (north_min, north_max) = bounds(north);
    let span = (east_max - east_min).max(north_max - north_min) * 1.05 + 1.0;
    let (east_mid, north_mid) = (0.5 * (east_min + east_max), 0.5 * (north_min + north_max));
    let mut tracks = ChartBuilder::on(&right)
        .caption("Tracks seen from above", ("sans-serif", 24))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(
            (east_mid - 0.5 * span)..(east_mid + 0.5 * span),
            (north_mid - 0.5 * span)..(north_mid + 0.5 * span),
        )?;
    tracks
        .configure_mesh()
        .x_desc("east [m]")
        .y_desc("north [m]")
        .label_style(font)
        .draw()?;
    tracks
        .draw_series(LineSeries::new(
            samples.iter().map(|s| (s.ship_y, s.ship_x)),
            BLUE.stroke_width(2),
        ))?
        .label("ship (centre of gravity)")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLUE.stroke_width(2)));
    tracks
        .draw_series(LineSeries::new(
            samples.iter().map(|s| (s.body_y, s.body_x)),
            RED.stroke_width(2),
        ))?
        .label("towed body")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RED.stroke_width(2)));
    tracks
        .configure_series_labels()
        .label_font(font)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .position(SeriesLabelPosition::LowerRight)
        .draw()?;
    root.present()?;
    Ok(())
}

fn bounds(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values.fold((f64::INFINITY, f64::NEG_INFINITY), |(low, high), v| {
        (low.min(v), high.max(v))
    })
}
