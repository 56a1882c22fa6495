//! A towing chart as a tow planner prints it (PNG, plotters): body depth, layback, tow-point
//! tension and array depth against ship speed, one labelled curve per cable length, depths
//! growing downward; the points without a solution left out and counted under the chart.

use super::compute::{Chart, ChartPoint, TowingPoint};
use super::display::DisplayUnits;
use super::sweep::shown_value;
use crate::calibration::plot::font_available;
use plotters::prelude::*;
use std::path::Path;

/// Size of the picture [px].
const SIZE: (u32, u32) = (1600, 1200);

/// Least vertical distance between two curves' labels [px].
const LABEL_SPACING: i32 = 14;

/// A panel's quantity at a point, in display units (`None` where the point has none).
type Quantity = Box<dyn Fn(&TowingPoint) -> Option<f64>>;

/// One panel: its title, the quantity's axis label, whether it grows downward, and its value
/// at a point (in display units; `None` where the point has none).
struct Panel {
    title: &'static str,
    axis: String,
    downward: bool,
    value: Quantity,
}

/// The colour of curve `i` of `n`: hues from blue (shortest cable) to red (longest).
fn colour(i: usize, n: usize) -> HSLColor {
    let f = if n > 1 {
        i as f64 / (n - 1) as f64
    } else {
        0.0
    };
    HSLColor(0.67 * (1.0 - f), 0.85, 0.42)
}

/// The parts of a curve between missing points, as (speed, value) in display units.
fn pieces(
    curve: &[ChartPoint],
    speed_factor: f64,
    value: &dyn Fn(&TowingPoint) -> Option<f64>,
) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![Vec::new()];
    for point in curve {
        match point.outcome.as_ref().ok().and_then(value) {
            Some(v) => out
                .last_mut()
                .expect("one piece")
                .push((point.speed / speed_factor, v)),
            None if !out.last().expect("one piece").is_empty() => out.push(Vec::new()),
            None => {}
        }
    }
    out.retain(|p| !p.is_empty());
    out
}

/// Writes the chart to `path` in `units`; returns whether it has text (the font was found).
pub fn write_chart_png(chart: &Chart, units: DisplayUnits, path: &Path) -> Result<bool, String> {
    let text = font_available();
    let error = |e: DrawingAreaErrorKind<_>| format!("cannot draw {}: {e}", path.display());
    let (ls, lf) = (units.length.factor(), units.force_factor());
    let (length, force) = (units.length.symbol(), units.force_symbol());
    let mut panels = vec![
        Panel {
            title: "Body depth",
            axis: format!("depth [{length}]"),
            downward: true,
            value: Box::new(move |p| Some(p.body_depth / ls)),
        },
        Panel {
            title: "Body layback (behind the tow point)",
            axis: format!("layback [{length}]"),
            downward: false,
            value: Box::new(move |p| Some(p.body_layback / ls)),
        },
        Panel {
            title: "Tension at the tow point",
            axis: format!("tension [{force}]"),
            downward: false,
            value: Box::new(move |p| Some(p.towpoint_tension / lf)),
        },
    ];
    if chart.has_array {
        panels.push(Panel {
            title: "Array depth (at its middle)",
            axis: format!("depth [{length}]"),
            downward: true,
            value: Box::new(move |p| p.array.map(|a| a.centre / ls)),
        });
    }
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(error)?;
    let (head, rest) = root.split_vertically(80);
    let (body, foot) = rest.split_vertically(SIZE.1 as i32 - 80 - 40);
    if text {
        let condition = if chart.turn_rate == 0.0 {
            "straight tow".to_string()
        } else {
            format!(
                "steady turn at {} deg/s",
                shown_value(chart.turn_rate.to_degrees())
            )
        };
        head.draw(&Text::new(
            format!("Towing chart, {condition}"),
            (30, 12),
            ("sans-serif", 30).into_font(),
        ))
        .map_err(error)?;
        head.draw(&Text::new(
            chart.description.chars().take(160).collect::<String>(),
            (30, 50),
            ("sans-serif", 17).into_font().color(&RGBColor(80, 80, 80)),
        ))
        .map_err(error)?;
        let missing = chart.missing().count();
        let note = if missing == 0 {
            format!(
                "Every one of the {} points solved (steady solver, from cold).",
                chart.points.len()
            )
        } else {
            format!(
                "{missing} of the {} points have no steady solution and are left out (the CSV's \
                 `missing` column says why).",
                chart.points.len()
            )
        };
        foot.draw(&Text::new(
            note,
            (30, 8),
            ("sans-serif", 17).into_font().color(&RGBColor(80, 80, 80)),
        ))
        .map_err(error)?;
    }
    let speeds: Vec<f64> = chart
        .speeds
        .iter()
        .map(|s| s / units.speed.factor())
        .collect();
    let (s0, s1) = (speeds[0], *speeds.last().expect("a chart has speeds"));
    let (s0, s1) = if s1 > s0 {
        (s0, s1)
    } else {
        (s0 - 1.0, s1 + 1.0)
    };
    // Room on the right for the curves' labels.
    let x_range = s0..s1 + 0.12 * (s1 - s0);
    let n = chart.cables.len();
    for (panel, area) in panels.iter().zip(body.split_evenly((2, 2))) {
        let curves: Vec<Vec<Vec<(f64, f64)>>> = (0..n)
            .map(|i| pieces(chart.curve(i), units.speed.factor(), &*panel.value))
            .collect();
        // From zero (or below it: a body ahead of the tow point in a tight turn) to the largest.
        let (bottom, top) = curves
            .iter()
            .flatten()
            .flatten()
            .fold((0.0f64, 0.0f64), |(lo, hi), &(_, v)| (lo.min(v), hi.max(v)));
        let top = if top > bottom {
            top + 0.05 * (top - bottom)
        } else {
            1.0
        };
        let bottom = if bottom < 0.0 {
            bottom - 0.05 * (top - bottom)
        } else {
            0.0
        };
        let y_range = if panel.downward {
            top..bottom
        } else {
            bottom..top
        };
        let mut builder = ChartBuilder::on(&area);
        builder.margin(15);
        if text {
            builder
                .caption(panel.title, ("sans-serif", 22))
                .x_label_area_size(45)
                .y_label_area_size(70);
        }
        let mut plot = builder
            .build_cartesian_2d(x_range.clone(), y_range)
            .map_err(error)?;
        let mut mesh = plot.configure_mesh();
        mesh.light_line_style(RGBColor(235, 235, 235));
        if text {
            mesh.x_desc(format!("ship speed [{}]", units.speed.symbol()))
                .y_desc(panel.axis.as_str())
                .x_label_formatter(&|v| shown_value(*v))
                .y_label_formatter(&|v| shown_value(*v))
                .label_style(("sans-serif", 15));
        }
        mesh.draw().map_err(error)?;
        let mut labels = Vec::with_capacity(n);
        for (i, parts) in curves.iter().enumerate() {
            let c = colour(i, n);
            for part in parts {
                plot.draw_series(LineSeries::new(part.iter().copied(), c.stroke_width(2)))
                    .map_err(error)?;
                if part.len() == 1 {
                    plot.draw_series(std::iter::once(Circle::new(part[0], 3, c.filled())))
                        .map_err(error)?;
                }
            }
            if let Some(end) = parts.last().and_then(|p| p.last()) {
                let label = format!(
                    "{} {length}",
                    shown_value(chart.cables[i] / units.length.factor())
                );
                labels.push((plot.backend_coord(end), label, c));
            }
        }
        if text {
            // Each curve's label at its end, moved apart where the curves' ends crowd.
            labels.sort_by_key(|((_, y), _, _)| *y);
            let mut last = i32::MIN;
            for ((x, y), label, c) in labels {
                let y = y.max(last.saturating_add(LABEL_SPACING));
                last = y;
                root.draw(&Text::new(
                    label,
                    (x + 6, y - 7),
                    ("sans-serif", 14).into_font().color(&c),
                ))
                .map_err(error)?;
            }
        }
    }
    root.present().map_err(error)?;
    Ok(text)
}
