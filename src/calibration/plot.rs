//! The calibration's picture: measured against computed body heading before and after, and the
//! error before and after, against time (PNG, plotters).

use super::estimate::Calibration;
use super::log::TrialLog;
use plotters::prelude::*;
use std::path::Path;

/// The TTF font of the plot's text (Debian's fonts-dejavu-core): plotters' `ab_glyph` backend
/// needs a font's bytes. Without it the plot is drawn without text.
pub const PLOT_FONT: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// Registers [`PLOT_FONT`] as "sans-serif"; whether text can be drawn.
pub fn font_available() -> bool {
    static REGISTERED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *REGISTERED.get_or_init(|| {
        let Ok(bytes) = std::fs::read(PLOT_FONT) else {
            return false;
        };
        let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
        plotters::style::register_font("sans-serif", FontStyle::Normal, bytes).is_ok()
    })
}

/// Writes the plot to `path`; returns whether it has text (the font was found).
pub fn write_plot(calibration: &Calibration, log: &TrialLog, path: &Path) -> Result<bool, String> {
    let text = font_available();
    let deg = |v: f64| v.to_degrees();
    let t: Vec<f64> = log.time.clone();
    let (t0, t1) = (t[0], *t.last().expect("a log has rows"));
    let root = BitMapBackend::new(path, (1600, 1000)).into_drawing_area();
    let error = |e: DrawingAreaErrorKind<_>| format!("cannot draw {}: {e}", path.display());
    root.fill(&WHITE).map_err(error)?;
    let (top, bottom) = root.split_vertically(560);
    // Headings wrapped into [0, 360) as a gyro shows them; gaps break the lines.
    let wrapped = |v: f64| deg(v).rem_euclid(360.0);
    let series = |values: &[f64]| -> Vec<Vec<(f64, f64)>> {
        let mut out: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
        let mut last: Option<f64> = None;
        for (i, &v) in values.iter().enumerate() {
            if !v.is_finite() {
                out.push(Vec::new());
                last = None;
                continue;
            }
            let w = wrapped(v);
            if let Some(l) = last
                && (w - l).abs() > 180.0
            {
                out.push(Vec::new());
            }
            out.last_mut().expect("one").push((t[i], w));
            last = Some(w);
        }
        out
    };
    let mut chart = ChartBuilder::on(&top);
    chart.margin(20);
    if text {
        chart
            .caption(
                format!("{}: body heading, measured and computed", log.source),
                ("sans-serif", 24),
            )
            .x_label_area_size(40)
            .y_label_area_size(60);
    }
    let mut chart = chart
        .build_cartesian_2d(t0..t1, 0.0..360.0)
        .map_err(error)?;
    if text {
        chart
            .configure_mesh()
            .x_desc("time [s]")
            .y_desc("body heading [deg]")
            .draw()
            .map_err(error)?;
    }
    let lines: [(&[f64], RGBColor, &str); 3] = [
        (&log.body_heading, BLACK, "measured"),
        (
            &calibration.body_heading_before,
            RGBColor(200, 60, 60),
            "computed, before",
        ),
        (
            &calibration.body_heading_after,
            RGBColor(40, 90, 200),
            "computed, after",
        ),
    ];
    for (values, colour, label) in lines {
        let mut first = true;
        for part in series(values) {
            let drawn = chart
                .draw_series(LineSeries::new(part, colour.stroke_width(2)))
                .map_err(error)?;
            if first && text {
                drawn.label(label).legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                });
            }
            first = false;
        }
    }
    if text {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(error)?;
    }
    let errors = [
        (
            &calibration.residual_before,
            RGBColor(200, 60, 60),
            "error, before",
        ),
        (
            &calibration.residual_after,
            RGBColor(40, 90, 200),
            "error, after",
        ),
    ];
    let span = errors
        .iter()
        .flat_map(|(v, _, _)| v.iter())
        .filter(|v| v.is_finite())
        .fold(1.0f64, |a, v| a.max(deg(*v).abs()))
        * 1.1;
    let mut chart = ChartBuilder::on(&bottom);
    chart.margin(20);
    if text {
        chart
            .caption("measured minus computed body heading", ("sans-serif", 22))
            .x_label_area_size(40)
            .y_label_area_size(60);
    }
    let mut chart = chart
        .build_cartesian_2d(t0..t1, -span..span)
        .map_err(error)?;
    if text {
        chart
            .configure_mesh()
            .x_desc("time [s]")
            .y_desc("error [deg]")
            .draw()
            .map_err(error)?;
    }
    for (values, colour, label) in errors {
        let points: Vec<(f64, f64)> = values
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .map(|(i, v)| (t[i], deg(*v)))
            .collect();
        let drawn = chart
            .draw_series(LineSeries::new(points, colour.stroke_width(1)))
            .map_err(error)?;
        if text {
            drawn.label(label).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
            });
        }
    }
    if text {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(error)?;
    }
    root.present().map_err(error)?;
    Ok(text)
}
