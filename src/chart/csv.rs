//! A towing chart as CSV: one row per point, the units in brackets in the header, and the
//! points without a value kept as rows with empty values and the reason in `missing`.

use super::compute::Chart;
use super::display::DisplayUnits;
use super::sweep::shown_value;

/// The chart's table in `units`.
pub fn chart_csv(chart: &Chart, units: DisplayUnits) -> String {
    let (speed, length) = (units.speed.symbol(), units.length.symbol());
    let force = units.force_symbol();
    let mut header = vec![
        format!("ship speed [{speed}]"),
        format!("cable payed out [{length}]"),
        "turn rate [deg/s]".to_string(),
        format!("body depth [{length}]"),
        format!("body layback [{length}]"),
        format!("body cross-trail [{length}]"),
        format!("tow-point tension [{force}]"),
    ];
    if chart.has_array {
        for end in ["head", "centre", "tail"] {
            header.push(format!("array {end} depth [{length}]"));
        }
    }
    header.push("missing".to_string());
    let mut writer = ::csv::Writer::from_writer(Vec::new());
    let write = |writer: &mut ::csv::Writer<Vec<u8>>, row: &[String]| {
        writer.write_record(row).expect("a CSV row in memory");
    };
    write(&mut writer, &header);
    let l = |x: f64| format!("{:.3}", x / units.length.factor());
    for point in &chart.points {
        let mut row = vec![
            shown_value(point.speed / units.speed.factor()),
            shown_value(point.cable_payed_out / units.length.factor()),
            shown_value(chart.turn_rate.to_degrees()),
        ];
        let columns = header.len() - row.len() - 1;
        match &point.outcome {
            Ok(v) => {
                row.extend([
                    l(v.body_depth),
                    l(v.body_layback),
                    l(v.body_cross_trail),
                    format!("{:.1}", v.towpoint_tension / units.force_factor()),
                ]);
                if let Some(a) = v.array {
                    row.extend([l(a.head), l(a.centre), l(a.tail)]);
                }
                row.push(String::new());
            }
            Err(missing) => {
                row.extend(std::iter::repeat_n(String::new(), columns));
                row.push(missing.to_string());
            }
        }
        write(&mut writer, &row);
    }
    String::from_utf8(writer.into_inner().expect("an in-memory CSV")).expect("UTF-8 text")
}
