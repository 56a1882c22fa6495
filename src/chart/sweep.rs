//! A chart's axis from the command line: `start:end:step` with unit suffixes (`4kn:20kn:1kn`,
//! `100ft:600ft:50ft`), or one value (`12kn`), checked against the values the chart can hold.

use super::display::{LengthUnit, SpeedUnit};
use crate::units::{self, Quantity};
use std::fmt;

/// Why an axis was refused: the option, and what is wrong with its value in words that name
/// the value and the allowed range.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepError {
    /// The option, e.g. `--speeds`.
    pub option: &'static str,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for SweepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.option, self.message)
    }
}

impl std::error::Error for SweepError {}

/// The values of an axis, SI [m/s or m], and the unit they were given in (`unit_factor`: SI per
/// display unit, `unit_symbol`: its symbol).
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    /// The values in increasing order, SI [m/s or m].
    pub values: Vec<f64>,
    /// SI per unit of the text, e.g. 0.3048 for `ft`.
    pub unit_factor: f64,
    /// The unit of the text, e.g. `ft`.
    pub unit_symbol: &'static str,
}

impl Sweep {
    /// The length unit the axis was given in (metres for a speed axis).
    pub fn length_unit(&self) -> LengthUnit {
        if self.unit_symbol == LengthUnit::Foot.symbol() {
            LengthUnit::Foot
        } else {
            LengthUnit::Metre
        }
    }

    /// The speed unit the axis was given in (knots for a length axis).
    pub fn speed_unit(&self) -> SpeedUnit {
        if self.unit_symbol == SpeedUnit::MetrePerSecond.symbol() {
            SpeedUnit::MetrePerSecond
        } else {
            SpeedUnit::Knot
        }
    }
}

/// What an axis may hold: positive values up to `max` [SI], at most `max_count` of them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepLimits {
    /// Largest value, SI [m/s or m].
    pub max: f64,
    /// Most values.
    pub max_count: usize,
}

/// The unit a value's text is in: its symbol and SI per unit (a bare number is SI).
fn unit_of(text: &str, quantity: Quantity) -> Result<(&'static str, f64), String> {
    let candidates: &[&'static str] = match quantity {
        Quantity::Speed => &[SpeedUnit::Knot.symbol(), SpeedUnit::MetrePerSecond.symbol()],
        Quantity::Length => &[LengthUnit::Foot.symbol(), LengthUnit::Metre.symbol()],
        Quantity::AngularRate => &["deg/s", "rad/s"],
        Quantity::Angle => &["deg", "rad"],
    };
    // Every spelling parse_quantity accepts maps to one of the candidates: a candidate's
    // factor equals the text's when "1<candidate>" parses to the same SI value per number.
    let si = units::parse_quantity(text, quantity)?;
    let bare = text.trim();
    let number: f64 = bare
        .trim_end_matches(|c: char| c.is_ascii_alphabetic() || c == '/')
        .trim()
        .parse()
        .map_err(|_| format!("'{bare}' does not start with a number"))?;
    for symbol in candidates {
        let factor = units::parse_quantity(&format!("1{symbol}"), quantity)?;
        if number == 0.0 {
            // Zero in any unit: take the unit from the spelling.
            if bare.ends_with(symbol) {
                return Ok((symbol, factor));
            }
        } else if (si - number * factor).abs() <= 1e-12 * si.abs() {
            return Ok((symbol, factor));
        }
    }
    // Zero without a recognised suffix: SI.
    Ok((candidates[candidates.len() - 1], 1.0))
}

/// A value as the user would write it back: at most 12 significant digits, no trailing zeros.
pub fn shown_value(x: f64) -> String {
    let rounded: f64 = format!("{x:.11e}").parse().unwrap_or(x);
    crate::error::shown(rounded)
}

/// Parses `text` (`start:end:step` or one value, each with a unit suffix) for `option`:
/// the values from start to end (inclusive, within a millionth of a step) every step, each in
/// `(0, max]`, at most `max_count` of them.
pub fn parse_sweep(
    option: &'static str,
    text: &str,
    quantity: Quantity,
    limits: SweepLimits,
) -> Result<Sweep, SweepError> {
    let error = |message: String| SweepError { option, message };
    let parts: Vec<&str> = text.split(':').collect();
    if !matches!(parts.len(), 1 | 3) {
        return Err(error(format!(
            "'{text}' is neither one value nor start:end:step"
        )));
    }
    let (unit_symbol, unit_factor) = unit_of(parts[0], quantity).map_err(&error)?;
    let mut numbers = Vec::with_capacity(3);
    for part in &parts {
        let si = units::parse_quantity(part, quantity).map_err(&error)?;
        numbers.push(si / unit_factor);
    }
    let max_shown = shown_value(limits.max / unit_factor);
    let allowed = format!("(0, {max_shown}] {unit_symbol}");
    let start = numbers[0];
    let (end, step) = if numbers.len() == 3 {
        (numbers[1], numbers[2])
    } else {
        (start, 1.0)
    };
    let names: &[&str] = if numbers.len() == 3 {
        &["start ", "end "]
    } else {
        &[""]
    };
    for (name, value) in names.iter().zip([start, end]) {
        if !(value > 0.0 && value * unit_factor <= limits.max * (1.0 + 1e-12)) {
            return Err(error(format!(
                "{name}{}{unit_symbol} is outside the allowed range {allowed}",
                shown_value(value)
            )));
        }
    }
    if end < start {
        return Err(error(format!(
            "end {}{unit_symbol} is below start {}{unit_symbol}",
            shown_value(end),
            shown_value(start)
        )));
    }
    if step.is_nan() || step <= 0.0 {
        return Err(error(format!(
            "step {}{unit_symbol} is outside the allowed range (0, inf) {unit_symbol}",
            shown_value(step)
        )));
    }
    // Counted in floating point first, so that a tiny step cannot overflow or allocate.
    let count = ((end - start) / step * (1.0 + 1e-12) + 1e-6).floor() + 1.0;
    if count.is_nan() || count > limits.max_count as f64 {
        return Err(error(format!(
            "'{text}' gives {} values, more than the {} allowed (a larger step, or a shorter range)",
            shown_value(count),
            limits.max_count
        )));
    }
    let values = (0..count as usize)
        .map(|i| {
            let shown: f64 = shown_value(start + i as f64 * step)
                .parse()
                .unwrap_or(start);
            (shown * unit_factor).min(limits.max)
        })
        .collect();
    Ok(Sweep {
        values,
        unit_factor,
        unit_symbol,
    })
}
