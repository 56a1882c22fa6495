//! The demo's picture: the ship's turn rate, the heading difference of every run, and each
//! run's error against the time-domain model.

use std::path::Path;

use anyhow::{Context, Result};
use plotters::prelude::*;

use crate::maneuver;
use crate::runs::Run;

/// The TTF font of the text (Debian's fonts-dejavu-core, which xtask installs): plotters'
/// `ab_glyph` backend needs the font's bytes, not a system font lookup.
const FONT: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// One colour per run, in the order of [`crate::runs::CONFIGURATIONS`].
const COLOURS: [RGBColor; 4] = [
    RGBColor(214, 39, 40),
    RGBColor(255, 127, 14),
    RGBColor(31, 119, 180),
    BLACK,
];

/// Registers [`FONT`] as the pictures' "sans-serif" (once).
pub(crate) fn register_font() -> Result<()> {
    static REGISTERED: std::sync::OnceLock<()> = std::sync::OnceLock::new();
    if REGISTERED.get().is_some() {
        return Ok(());
    }
    let bytes = std::fs::read(FONT)
        .with_context(|| format!("reading {FONT} (Debian package fonts-dejavu-core)"))?;
    let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
    plotters::style::register_font("sans-serif", FontStyle::Normal, bytes)
        .map_err(|_| anyhow::anyhow!("{FONT} is not a valid TrueType font"))?;
    let _ = REGISTERED.set(());
    Ok(())
}

/// Draws `runs` (the reference last) into the PNG `path`.
pub fn draw(runs: &[Run], path: &Path) -> Result<()> {
    register_font()?;

    let root = BitMapBackend::new(path, (1400, 1100)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, rest) = root.split_vertically(250);
    let (middle, bottom) = rest.split_vertically(480);
    let font = ("sans-serif", 18);
    let caption = ("sans-serif", 24);
    let end = maneuver::duration();
    let degrees = |radians: f64| radians.to_degrees();

    let mut rate = ChartBuilder::on(&top)
        .caption(
            "Ship's turn: 60 s straight, 120 s at 1 deg/s to starboard, straight (15 kn, 520 ft)",
            caption,
        )
        .margin(12)
        .x_label_area_size(35)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..end, -0.1..1.2)?;
    rate.configure_mesh()
        .y_desc("turn rate [deg/s]")
        .label_style(font)
        .draw()?;
    let times: Vec<f64> = runs[0].samples.iter().map(|s| s.time).collect();
    rate.draw_series(LineSeries::new(
        times.iter().map(|&t| (t, degrees(maneuver::yaw_rate(t)))),
        BLACK.stroke_width(2),
    ))?;

    let all_dh = runs
        .iter()
        .flat_map(|run| run.samples.iter().map(|s| degrees(s.heading_difference)));
    let (low, high) = bounds(all_dh);
    let mut heading = ChartBuilder::on(&middle)
        .caption("Heading difference, ship minus towed body", caption)
        .margin(12)
        .x_label_area_size(35)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..end, (low - 2.0)..(high + 2.0))?;
    heading
        .configure_mesh()
        .y_desc("[deg]")
        .label_style(font)
        .draw()?;
    for (run, colour) in runs.iter().zip(COLOURS) {
        heading
            .draw_series(LineSeries::new(
                run.samples
                    .iter()
                    .map(|s| (s.time, degrees(s.heading_difference))),
                colour.stroke_width(2),
            ))?
            .label(run.configuration.label)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], colour.stroke_width(2)));
    }
    heading
        .configure_series_labels()
        .label_font(font)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(SeriesLabelPosition::UpperRight)
        .draw()?;

    let (reference, others) = runs.split_last().context("no runs")?;
    let errors = |run: &'_ Run| -> Vec<(f64, f64)> {
        run.samples
            .iter()
            .zip(&reference.samples)
            .map(|(a, b)| (a.time, degrees(a.heading_difference - b.heading_difference)))
            .collect()
    };
    let (low, high) = bounds(others.iter().flat_map(&errors).map(|(_, e)| e));
    let mut error = ChartBuilder::on(&bottom)
        .caption("Error against the dynamic model", caption)
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..end, (low - 1.0)..(high + 1.0))?;
    error
        .configure_mesh()
        .x_desc("time [s]")
        .y_desc("[deg]")
        .label_style(font)
        .draw()?;
    for (run, colour) in others.iter().zip(COLOURS) {
        error.draw_series(LineSeries::new(errors(run), colour.stroke_width(2)))?;
    }
    root.present()?;
    Ok(())
}

/// Smallest and largest of `values`.
pub(crate) fn bounds(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values.fold((f64::INFINITY, f64::NEG_INFINITY), |(low, high), v| {
        (low.min(v), high.max(v))
    })
}
