//! The trial-log format: CSV whose header names the FMU's variables, each with its unit in
//! brackets (`time [s]`, `ship.heading [deg]`, `ship.speed [kn]`, `cablePayedOut [ft]`,
//! `body.heading [deg]`; optional `ship.yawRate [deg/s]`, `body.depth [ft]`, `body.pitch [deg]`,
//! `body.roll [deg]`), units as the command line's suffixes (`units::parse_quantity`). Other
//! columns are ignored; lines starting with `#` are comments. An empty cell is a missing value
//! (a gap in that column); a row without a time is an error.
//!
//! Headings are unwrapped on reading (a heading passing 359 -> 0 deg continues at 360), so the
//! log may give them wrapped or not. Everything is SI after reading.

use crate::turn_rate::wrap_difference;
use crate::units::{self, Quantity};
use std::fmt;

/// Largest number of data rows a log may have (a day at 0.1 s).
pub const MAX_ROWS: usize = 1_000_000;

/// Largest number of columns a log may have.
pub const MAX_COLUMNS: usize = 256;

/// A trial log, SI, headings unwrapped; `NaN` where the log has no value.
#[derive(Debug, Clone, PartialEq)]
pub struct TrialLog {
    /// Where it was read from (for reports and messages).
    pub source: String,
    /// Sample times, strictly increasing [s].
    pub time: Vec<f64>,
    /// Ship heading, clockwise from north, unwrapped [rad].
    pub ship_heading: Vec<f64>,
    /// Ship speed through the water [m/s].
    pub ship_speed: Vec<f64>,
    /// Cable payed out from the drum [m].
    pub cable_payed_out: Vec<f64>,
    /// Body heading, unwrapped [rad].
    pub body_heading: Vec<f64>,
    /// Ship yaw rate [rad/s], if logged.
    pub ship_yaw_rate: Option<Vec<f64>>,
    /// Body depth [m], if logged.
    pub body_depth: Option<Vec<f64>>,
    /// Body pitch [rad], if logged.
    pub body_pitch: Option<Vec<f64>>,
    /// Body roll [rad], if logged.
    pub body_roll: Option<Vec<f64>>,
}

/// Why a trial log cannot be read.
#[derive(Debug, Clone, PartialEq)]
pub struct LogError {
    /// The log's name.
    pub source: String,
    /// 1-based line, if the problem has one.
    pub line: Option<u64>,
    /// 1-based column, if the problem has one.
    pub column: Option<usize>,
    /// What is wrong.
    pub reason: String,
}

impl fmt::Display for LogError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "trial log {}", self.source)?;
        if let Some(line) = self.line {
            write!(f, ", line {line}")?;
        }
        if let Some(column) = self.column {
            write!(f, ", column {column}")?;
        }
        write!(f, ": {}", self.reason)
    }
}

impl std::error::Error for LogError {}

/// What a column measures.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    Time,
    Quantity(Quantity),
}

/// The columns the format knows: name, what it measures, whether it must be there, and the
/// range a value must lie in (SI).
const COLUMNS: [(&str, Kind, bool, (f64, f64)); 9] = [
    ("time", Kind::Time, true, (-1e9, 1e9)),
    (
        "ship.heading",
        Kind::Quantity(Quantity::Angle),
        true,
        (-1e4, 1e4),
    ),
    (
        "ship.speed",
        Kind::Quantity(Quantity::Speed),
        true,
        (0.0, 30.0),
    ),
    (
        "cablePayedOut",
        Kind::Quantity(Quantity::Length),
        true,
        (0.0, 1e4),
    ),
    (
        "body.heading",
        Kind::Quantity(Quantity::Angle),
        true,
        (-1e4, 1e4),
    ),
    (
        "ship.yawRate",
        Kind::Quantity(Quantity::AngularRate),
        false,
        (-1.0, 1.0),
    ),
    (
        "body.depth",
        Kind::Quantity(Quantity::Length),
        false,
        (-100.0, 1e4),
    ),
    (
        "body.pitch",
        Kind::Quantity(Quantity::Angle),
        false,
        (-4.0, 4.0),
    ),
    (
        "body.roll",
        Kind::Quantity(Quantity::Angle),
        false,
        (-4.0, 4.0),
    ),
];

/// The factor to SI of a time unit.
fn time_factor(unit: &str) -> Option<f64> {
    match unit {
        "s" => Some(1.0),
        "min" => Some(60.0),
        "h" => Some(3600.0),
        _ => None,
    }
}

/// `name [unit]` split into its parts.
fn split_header(cell: &str) -> Option<(&str, &str)> {
    let cell = cell.trim();
    let open = cell.find('[')?;
    let rest = cell[open + 1..].strip_suffix(']')?;
    Some((cell[..open].trim(), rest.trim()))
}

impl TrialLog {
    /// Parses a log from its text; `source` names it in messages and reports.
    pub fn parse(text: &str, source: &str) -> Result<TrialLog, LogError> {
        let err = |line: Option<u64>, column: Option<usize>, reason: String| LogError {
            source: source.to_string(),
            line,
            column,
            reason,
        };
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .comment(Some(b'#'))
            .trim(csv::Trim::All)
            .from_reader(text.as_bytes());
        let header = reader
            .headers()
            .map_err(|e| err(e.position().map(|p| p.line()), None, e.to_string()))?
            .clone();
        let header_line = header.position().map_or(1, |p| p.line());
        if header.len() > MAX_COLUMNS {
            return Err(err(
                Some(header_line),
                None,
                format!(
                    "{} columns, more than the {MAX_COLUMNS} allowed",
                    header.len()
                ),
            ));
        }
        // For each known column: its index in the file and its factor to SI.
        let mut found: [Option<(usize, f64)>; COLUMNS.len()] = [None; COLUMNS.len()];
        for (index, cell) in header.iter().enumerate() {
            let name = split_header(cell).map_or(cell.trim(), |(n, _)| n);
            let Some(k) = COLUMNS.iter().position(|c| c.0 == name) else {
                continue;
            };
            let column = Some(index + 1);
            let Some((_, unit)) = split_header(cell) else {
                return Err(err(
                    Some(header_line),
                    column,
                    format!("column '{cell}' has no unit: write it as '{name} [unit]'"),
                ));
            };
            let factor = match COLUMNS[k].1 {
                Kind::Time => time_factor(unit).ok_or_else(|| {
                    format!("unknown unit '{unit}' of '{name}' (allowed: s, min, h)")
                }),
                Kind::Quantity(q) => units::parse_quantity(&format!("1{unit}"), q)
                    .map_err(|e| format!("column '{name}': {e}")),
            }
            .map_err(|reason| err(Some(header_line), column, reason))?;
            if found[k].is_some() {
                return Err(err(
                    Some(header_line),
                    column,
                    format!("column '{name}' appears twice"),
                ));
            }
            found[k] = Some((index, factor));
        }
        if let Some(k) = (0..COLUMNS.len()).find(|&k| COLUMNS[k].2 && found[k].is_none()) {
            let missing: Vec<&str> = (0..COLUMNS.len())
                .filter(|&k| COLUMNS[k].2 && found[k].is_none())
                .map(|k| COLUMNS[k].0)
                .collect();
            return Err(err(
                Some(header_line),
                None,
                format!(
                    "no '{}' column (missing: {}; the format needs time, ship.heading, \
                     ship.speed, cablePayedOut and body.heading, each with its unit in brackets)",
                    COLUMNS[k].0,
                    missing.join(", ")
                ),
            ));
        }
        let mut values: Vec<Vec<f64>> = vec![Vec::new(); COLUMNS.len()];
        for record in reader.records() {
            let record =
                record.map_err(|e| err(e.position().map(|p| p.line()), None, e.to_string()))?;
            let line = record.position().map(|p| p.line());
            if values[0].len() >= MAX_ROWS {
                return Err(err(
                    line,
                    None,
                    format!("more than {MAX_ROWS} rows (split the log)"),
                ));
            }
            for (k, spec) in COLUMNS.iter().enumerate() {
                let Some((index, factor)) = found[k] else {
                    continue;
                };
                let cell = record.get(index).unwrap_or("");
                let column = Some(index + 1);
                let value = if cell.is_empty() {
                    if k == 0 {
                        return Err(err(line, column, "the row has no time".into()));
                    }
                    f64::NAN
                } else {
                    let v: f64 = cell.parse().map_err(|_| {
                        err(
                            line,
                            column,
                            format!("{}: '{cell}' is not a number", spec.0),
                        )
                    })?;
                    let si = v * factor;
                    let (lo, hi) = spec.3;
                    if !(si.is_finite() && (lo..=hi).contains(&si)) {
                        return Err(err(
                            line,
                            column,
                            format!(
                                "{} = {cell} is outside the allowed range [{}, {}] (in the \
                                 column's unit)",
                                spec.0,
                                lo / factor,
                                hi / factor
                            ),
                        ));
                    }
                    si
                };
                if k == 0
                    && let Some(&last) = values[0].last()
                    && value <= last
                {
                    return Err(err(
                        line,
                        column,
                        format!(
                            "time {cell} is not after the previous row's ({} in the \
                                     column's unit): rows must be in time order",
                            last / factor
                        ),
                    ));
                }
                values[k].push(value);
            }
        }
        if values[0].len() < 2 {
            return Err(err(None, None, "fewer than two rows of data".into()));
        }
        let mut take = |k: usize| std::mem::take(&mut values[k]);
        let optional = |v: Vec<f64>| if v.is_empty() { None } else { Some(v) };
        let log = TrialLog {
            source: source.to_string(),
            time: take(0),
            ship_heading: unwrap_headings(take(1)),
            ship_speed: take(2),
            cable_payed_out: take(3),
            body_heading: unwrap_headings(take(4)),
            ship_yaw_rate: optional(take(5)),
            body_depth: optional(take(6)),
            body_pitch: optional(take(7)),
            body_roll: optional(take(8)),
        };
        for (name, column) in [
            ("ship.heading", &log.ship_heading),
            ("ship.speed", &log.ship_speed),
            ("cablePayedOut", &log.cable_payed_out),
            ("body.heading", &log.body_heading),
        ] {
            if column.iter().filter(|v| v.is_finite()).count() < 2 {
                return Err(err(
                    None,
                    None,
                    format!("column '{name}' has fewer than two values"),
                ));
            }
        }
        Ok(log)
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// Whether the log has no rows (never, once parsed).
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// The measured heading difference, ship minus body [rad] (`NaN` where either is missing).
    pub fn heading_difference(&self, i: usize) -> f64 {
        wrap_difference(self.ship_heading[i] - self.body_heading[i])
    }

    /// The log as CSV in the format's SI units (`time [s]`, headings [rad], ...): what
    /// [`TrialLog::parse`] reads back to the same log.
    pub fn to_csv(&self) -> String {
        let mut columns: Vec<(&str, &str, &[f64])> = vec![
            ("time", "s", &self.time),
            ("ship.heading", "rad", &self.ship_heading),
            ("ship.speed", "m/s", &self.ship_speed),
            ("cablePayedOut", "m", &self.cable_payed_out),
            ("body.heading", "rad", &self.body_heading),
        ];
        for (name, unit, column) in [
            ("ship.yawRate", "rad/s", &self.ship_yaw_rate),
            ("body.depth", "m", &self.body_depth),
            ("body.pitch", "rad", &self.body_pitch),
            ("body.roll", "rad", &self.body_roll),
        ] {
            if let Some(c) = column {
                columns.push((name, unit, c));
            }
        }
        let mut out = columns
            .iter()
            .map(|(n, u, _)| format!("{n} [{u}]"))
            .collect::<Vec<_>>()
            .join(",");
        out.push('\n');
        for i in 0..self.len() {
            let row: Vec<String> = columns
                .iter()
                .map(|(_, _, c)| {
                    if c[i].is_finite() {
                        format!("{}", c[i])
                    } else {
                        String::new()
                    }
                })
                .collect();
            out.push_str(&row.join(","));
            out.push('\n');
        }
        out
    }
}

/// Headings [rad] made continuous across 360 -> 0 deg (missing values stay missing and do not
/// break the continuity).
fn unwrap_headings(mut headings: Vec<f64>) -> Vec<f64> {
    let mut last: Option<f64> = None;
    for h in headings.iter_mut() {
        if !h.is_finite() {
            continue;
        }
        if let Some(previous) = last {
            *h = previous + wrap_difference(*h - previous);
        }
        last = Some(*h);
    }
    headings
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEADER: &str = "time [s],ship.heading [deg],ship.speed [kn],cablePayedOut [ft],\
                          body.heading [deg]\n";

    #[test]
    fn units_in_brackets_convert_to_si_and_headings_unwrap_through_north() {
        let text =
            format!("{HEADER}0,358,15,520,350\n2,359,15,520,352\n4,1,15,520,355\n6,3,15,520,\n");
        let log = TrialLog::parse(&text, "t.csv").unwrap();
        assert_eq!(log.len(), 4);
        assert!((log.ship_speed[0] - 15.0 * crate::units::KNOT).abs() < 1e-12);
        assert!((log.cable_payed_out[0] - 520.0 * crate::units::FOOT).abs() < 1e-12);
        // 358, 359, 1, 3 deg continue as 358, 359, 361, 363.
        assert!((log.ship_heading[2].to_degrees() - 361.0).abs() < 1e-9);
        assert!((log.ship_heading[3].to_degrees() - 363.0).abs() < 1e-9);
        // The empty cell is a gap, not an error.
        assert!(log.body_heading[3].is_nan());
        assert!((log.heading_difference(2).to_degrees() - 6.0).abs() < 1e-9);
    }

    #[test]
    fn a_bad_cell_is_named_by_line_and_column() {
        let text = format!("{HEADER}0,10,15,520,8\n2,11,fast,520,9\n");
        let e = TrialLog::parse(&text, "t.csv").unwrap_err();
        assert_eq!((e.line, e.column), (Some(3), Some(3)), "{e}");
        assert!(e.to_string().contains("t.csv, line 3, column 3"), "{e}");
        assert!(e.to_string().contains("'fast' is not a number"), "{e}");
    }

    #[test]
    fn out_of_range_values_missing_columns_units_and_time_order_are_errors() {
        let speed =
            TrialLog::parse(&format!("{HEADER}0,10,15,520,8\n2,11,-3,520,9\n"), "t").unwrap_err();
        assert_eq!((speed.line, speed.column), (Some(3), Some(3)), "{speed}");
        assert!(speed.reason.contains("allowed range"), "{speed}");
        let order =
            TrialLog::parse(&format!("{HEADER}2,10,15,520,8\n2,11,15,520,9\n"), "t").unwrap_err();
        assert_eq!(order.line, Some(3), "{order}");
        let missing = TrialLog::parse("time [s],ship.heading [deg]\n0,1\n1,2\n", "t").unwrap_err();
        assert!(missing.reason.contains("ship.speed"), "{missing}");
        let unit = TrialLog::parse(
            "time [s],ship.heading [grad],ship.speed [kn],cablePayedOut [ft],body.heading [deg]\n",
            "t",
        )
        .unwrap_err();
        assert_eq!((unit.line, unit.column), (Some(1), Some(2)), "{unit}");
        let no_unit = TrialLog::parse(
            "time,ship.heading [deg],ship.speed [kn],cablePayedOut [ft],body.heading [deg]\n",
            "t",
        )
        .unwrap_err();
        assert_eq!(no_unit.column, Some(1), "{no_unit}");
        let ragged =
            TrialLog::parse(&format!("{HEADER}0,10,15,520,8\n2,11,15\n"), "t").unwrap_err();
        assert_eq!(ragged.line, Some(3), "{ragged}");
    }

    #[test]
    fn si_csv_reads_back_to_the_same_log() {
        let text = format!(
            "# a comment line\n{}ship.yawRate [deg/s],body.depth [m],extra [x]\n\
             0,350,15,520,340,0.5,80,a\n30,5,14,520,356,0.5,,b\n",
            HEADER.trim_end().to_owned() + ","
        );
        let log = TrialLog::parse(&text, "t.csv").unwrap();
        assert!(log.body_depth.as_ref().unwrap()[1].is_nan());
        let back = TrialLog::parse(&log.to_csv(), "t.csv").unwrap();
        assert_eq!(back.len(), log.len());
        for i in 0..log.len() {
            assert_eq!(back.ship_heading[i], log.ship_heading[i]);
            assert_eq!(
                back.ship_yaw_rate.as_ref().unwrap()[i],
                log.ship_yaw_rate.as_ref().unwrap()[i]
            );
        }
    }
}
