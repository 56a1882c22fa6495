//! The winch's part of the demo: dynamic mode through a 2 deg/s turn and a slowing from 15 to
//! 10 kn, once with the cable fixed at its start (`winch.mode` = length) and once holding the
//! body's depth (`winch.mode` = depth, the demand the fixed run's start depth), through the
//! FMU's C ABI as the other runs are. `winch-demo.csv` and `winch-demo.png` show the body's
//! depth and the cable the winch runs.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Context, Result, anyhow};
use plotters::prelude::*;

use crate::fmu::UnpackedFmu;
use crate::maneuver::{CABLE_PAYED_OUT, SPEED, STEP};
use crate::plot::bounds;

/// 1 kn [m/s].
const KNOT: f64 = 1852.0 / 3600.0;

/// The maneuver's length [s]: 60 s straight, 120 s at 2 deg/s to starboard, 60 s straight,
/// then 60 s slowing to 10 kn and 180 s at 10 kn.
pub const DURATION: f64 = 480.0;

/// The ship's yaw rate at `time` [s] [rad/s].
pub fn yaw_rate(time: f64) -> f64 {
    if (60.0..180.0).contains(&time) {
        2f64.to_radians()
    } else {
        0.0
    }
}

/// The ship's speed at `time` [s] [m/s].
pub fn speed(time: f64) -> f64 {
    let slowed = ((time - 240.0) / 60.0).clamp(0.0, 1.0);
    SPEED - slowed * (15.0 - 10.0) * KNOT
}

/// The `winch.mode` codes (docs/interface.md Sec. 2.2).
const WINCH_LENGTH: i32 = 1;
const WINCH_DEPTH: i32 = 4;

/// One communication point of a winch run.
#[derive(Debug, Clone, Copy)]
pub struct WinchSample {
    /// [s]
    pub time: f64,
    /// [m]
    pub body_depth: f64,
    /// [m]
    pub cable_payed_out: f64,
    /// [N]
    pub tension: f64,
}

/// The two runs: the cable fixed, and the depth held at the fixed run's start depth.
pub struct WinchDemo {
    pub fixed: Vec<WinchSample>,
    pub held: Vec<WinchSample>,
    /// The depth held [m].
    pub demand: f64,
}

/// Flies both runs through `binary`.
pub fn fly(fmu: &UnpackedFmu, binary: &abi_loader::Binary) -> Result<WinchDemo> {
    let fixed = fly_one(fmu, binary, WINCH_LENGTH, None)?;
    let demand = fixed[0].body_depth;
    let held = fly_one(fmu, binary, WINCH_DEPTH, Some(demand))?;
    Ok(WinchDemo {
        fixed,
        held,
        demand,
    })
}

fn fly_one(
    fmu: &UnpackedFmu,
    binary: &abi_loader::Binary,
    winch_mode: i32,
    depth: Option<f64>,
) -> Result<Vec<WinchSample>> {
    let reference = |name: &str| fmu.reference(name);
    let error = |message: String| anyhow!("winch mode {winch_mode}: {message}");
    let instance = binary
        .instantiate("winch-demo", &fmu.resource_location, &fmu.guid)
        .map_err(error)?;
    // Dynamic mode, steered by yaw rate (code 2).
    for (name, value) in [
        ("mode", 3),
        ("turnRateSource", 2),
        ("winch.mode", winch_mode),
    ] {
        instance
            .set_integer(reference(name)?, value)
            .map_err(error)?;
    }
    let mut reals = vec![
        ("ship.speed", SPEED),
        ("cablePayedOut", CABLE_PAYED_OUT),
        ("ship.yawRate", 0.0),
    ];
    if let Some(depth) = depth {
        reals.push(("winch.depthDemand", depth));
    }
    for (name, value) in reals {
        instance.set_real(reference(name)?, value).map_err(error)?;
    }
    instance.initialize().map_err(error)?;
    let outputs = [
        reference("body.depth")?,
        reference("cable.payedOut")?,
        reference("cable.towpointTension")?,
    ];
    let read = |time: f64| -> Result<WinchSample> {
        let mut values = [0.0; 3];
        instance.get_reals(&outputs, &mut values).map_err(error)?;
        Ok(WinchSample {
            time,
            body_depth: values[0],
            cable_payed_out: values[1],
            tension: values[2],
        })
    };
    let (speed_ref, yaw_ref) = (reference("ship.speed")?, reference("ship.yawRate")?);
    let steps = (DURATION / STEP).round() as usize;
    let mut samples = Vec::with_capacity(steps + 1);
    samples.push(read(0.0)?);
    for step in 0..steps {
        let time = step as f64 * STEP;
        instance.set_real(speed_ref, speed(time)).map_err(error)?;
        instance.set_real(yaw_ref, yaw_rate(time)).map_err(error)?;
        instance
            .do_step(time, STEP)
            .map_err(error)
            .with_context(|| format!("at t = {time:.1} s"))?;
        samples.push(read((step + 1) as f64 * STEP)?);
    }
    instance.terminate().map_err(error)?;
    Ok(samples)
}

impl WinchDemo {
    /// `winch-demo.csv`: time, the ship's speed and yaw rate, then each run's depth, cable and
    /// tension, units in brackets.
    pub fn csv(&self) -> String {
        let mut text = String::from(
            "time [s],ship.speed [kn],ship.yawRate [deg/s],fixed.body.depth [m],\
             fixed.cable.payedOut [m],fixed.cable.towpointTension [N],held.body.depth [m],\
             held.cable.payedOut [m],held.cable.towpointTension [N]\n",
        );
        for (a, b) in self.fixed.iter().zip(&self.held) {
            writeln!(
                text,
                "{:.1},{:.6},{:.6},{:.6},{:.6},{:.3},{:.6},{:.6},{:.3}",
                a.time,
                speed(a.time) / KNOT,
                yaw_rate(a.time).to_degrees(),
                a.body_depth,
                a.cable_payed_out,
                a.tension,
                b.body_depth,
                b.cable_payed_out,
                b.tension
            )
            .expect("writing to a String");
        }
        text
    }

    /// The largest depth error of each run from the demand over the whole run [m]: (fixed,
    /// held).
    pub fn worst_depth_errors(&self) -> (f64, f64) {
        let worst = |run: &[WinchSample]| {
            run.iter()
                .map(|s| (s.body_depth - self.demand).abs())
                .fold(0.0, f64::max)
        };
        (worst(&self.fixed), worst(&self.held))
    }

    /// Draws the runs into the PNG `path`.
    pub fn draw(&self, path: &Path) -> Result<()> {
        crate::plot::register_font()?;
        let root = BitMapBackend::new(path, (1400, 1000)).into_drawing_area();
        root.fill(&WHITE)?;
        let (top, rest) = root.split_vertically(250);
        let (middle, bottom) = rest.split_vertically(400);
        let font = ("sans-serif", 18);
        let caption = ("sans-serif", 24);
        let times: Vec<f64> = self.fixed.iter().map(|s| s.time).collect();

        let mut ship = ChartBuilder::on(&top)
            .caption(
                "Ship: a 2 deg/s turn at 15 kn, then slowing to 10 kn (dynamic mode, 520 ft)",
                caption,
            )
            .margin(12)
            .x_label_area_size(35)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..DURATION, 0.0..16.0)?;
        ship.configure_mesh()
            .y_desc("kn, deg/s x 5")
            .label_style(font)
            .draw()?;
        ship.draw_series(LineSeries::new(
            times.iter().map(|&t| (t, speed(t) / KNOT)),
            BLACK.stroke_width(2),
        ))?
        .label("speed [kn]")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 24, y)], BLACK.stroke_width(2)));
        let blue = RGBColor(31, 119, 180);
        ship.draw_series(LineSeries::new(
            times.iter().map(|&t| (t, 5.0 * yaw_rate(t).to_degrees())),
            blue.stroke_width(2),
        ))?
        .label("yaw rate x 5 [deg/s]")
        .legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], blue.stroke_width(2)));
        ship.configure_series_labels()
            .label_font(font)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::LowerLeft)
            .draw()?;

        let red = RGBColor(214, 39, 40);
        let runs = [
            (&self.fixed, red, "cable fixed (winch.mode = length)"),
            (&self.held, BLACK, "depth held (winch.mode = depth)"),
        ];
        let depths = runs
            .iter()
            .flat_map(|(run, _, _)| run.iter().map(|s| s.body_depth));
        let (low, high) = bounds(depths);
        let mut depth = ChartBuilder::on(&middle)
            .caption(format!("Body depth (demand {:.1} m)", self.demand), caption)
            .margin(12)
            .x_label_area_size(35)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..DURATION, (high + 2.0)..(low - 2.0))?;
        depth
            .configure_mesh()
            .y_desc("[m]")
            .label_style(font)
            .draw()?;
        for (run, colour, label) in runs {
            depth
                .draw_series(LineSeries::new(
                    run.iter().map(|s| (s.time, s.body_depth)),
                    colour.stroke_width(2),
                ))?
                .label(label)
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 24, y)], colour.stroke_width(2))
                });
        }
        depth
            .configure_series_labels()
            .label_font(font)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::LowerLeft)
            .draw()?;

        let cables = runs
            .iter()
            .flat_map(|(run, _, _)| run.iter().map(|s| s.cable_payed_out));
        let (low, high) = bounds(cables);
        let mut cable = ChartBuilder::on(&bottom)
            .caption("Cable payed out (cable.payedOut)", caption)
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..DURATION, (low - 5.0)..(high + 5.0))?;
        cable
            .configure_mesh()
            .x_desc("time [s]")
            .y_desc("[m]")
            .label_style(font)
            .draw()?;
        for (run, colour, _) in runs {
            cable.draw_series(LineSeries::new(
                run.iter().map(|s| (s.time, s.cable_payed_out)),
                colour.stroke_width(2),
            ))?;
        }
        root.present()?;
        Ok(())
    }
}
