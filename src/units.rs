//! Unit conversions for the edges of the program (command line, reports, display units).
//! Everything inside the physics is SI.

/// One knot [m/s].
pub const KNOT: f64 = 1852.0 / 3600.0;
/// One foot [m].
pub const FOOT: f64 = 0.3048;
/// One inch [m].
pub const INCH: f64 = 0.0254;
/// One pound-force [N].
pub const POUND_FORCE: f64 = 4.448_221_615_260_5;
/// One pound mass [kg].
pub const POUND_MASS: f64 = 0.453_592_37;
/// Standard gravity [m/s^2].
pub const STANDARD_GRAVITY: f64 = 9.806_65;
/// One pound-force per foot [N/m].
pub const POUND_FORCE_PER_FOOT: f64 = POUND_FORCE / FOOT;
/// One pound mass per foot [kg/m].
pub const POUND_MASS_PER_FOOT: f64 = POUND_MASS / FOOT;

/// Degrees to radians.
pub fn deg(x: f64) -> f64 {
    x.to_radians()
}

/// Fahrenheit to kelvin [K].
pub fn fahrenheit_to_kelvin(f: f64) -> f64 {
    (f - 32.0) * 5.0 / 9.0 + 273.15
}

/// Kelvin to Fahrenheit [degF].
pub fn kelvin_to_fahrenheit(k: f64) -> f64 {
    (k - 273.15) * 9.0 / 5.0 + 32.0
}

/// What a quantity given on the command line measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Speed, returned in m/s.
    Speed,
    /// Length, returned in m.
    Length,
    /// Angular rate, returned in rad/s.
    AngularRate,
    /// Angle, returned in rad.
    Angle,
}

/// Parses a number with a unit suffix (`15kn`, `7.7m/s`, `520ft`, `158m`, `1.0deg/s`, `0.01rad/s`)
/// into SI. A bare number is taken in the SI unit of the quantity.
pub fn parse_quantity(text: &str, quantity: Quantity) -> Result<f64, String> {
    let text = text.trim();
    let split = text
        .find(|c: char| {
            !(c.is_ascii_digit() || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E')
        })
        .unwrap_or(text.len());
    // An exponent marker directly followed by a letter is the start of the unit, not an exponent.
    let number = &text[..split];
    let number = number.trim_end_matches(['e', 'E']);
    let unit = &text[number.len()..];
    let value: f64 = number
        .parse()
        .map_err(|_| format!("'{text}' does not start with a number"))?;
    let unit = unit.trim();
    let factor = match (quantity, unit) {
        (Quantity::Speed, "" | "m/s") => 1.0,
        (Quantity::Speed, "kn" | "kt" | "knot" | "knots") => KNOT,
        (Quantity::Length, "" | "m") => 1.0,
        (Quantity::Length, "ft" | "feet") => FOOT,
        (Quantity::AngularRate, "" | "rad/s") => 1.0,
        (Quantity::AngularRate, "deg/s") => std::f64::consts::PI / 180.0,
        (Quantity::Angle, "" | "rad") => 1.0,
        (Quantity::Angle, "deg") => std::f64::consts::PI / 180.0,
        _ => {
            let allowed = match quantity {
                Quantity::Speed => "kn, m/s",
                Quantity::Length => "ft, m",
                Quantity::AngularRate => "deg/s, rad/s",
                Quantity::Angle => "deg, rad",
            };
            return Err(format!(
                "unknown unit '{unit}' in '{text}' (allowed: {allowed})"
            ));
        }
    };
    if !value.is_finite() {
        return Err(format!("'{text}' is not a finite number"));
    }
    Ok(value * factor)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suffixes_convert_to_si() {
        assert!((parse_quantity("15kn", Quantity::Speed).unwrap() - 7.716_666_666).abs() < 1e-6);
        assert_eq!(parse_quantity("2.5m/s", Quantity::Speed).unwrap(), 2.5);
        assert!((parse_quantity("520ft", Quantity::Length).unwrap() - 158.496).abs() < 1e-9);
        assert!(
            (parse_quantity("1.0deg/s", Quantity::AngularRate).unwrap() - 0.017_453_292_5).abs()
                < 1e-9
        );
        assert_eq!(parse_quantity("-0.5", Quantity::AngularRate).unwrap(), -0.5);
        assert!(parse_quantity("15furlongs", Quantity::Speed).is_err());
        assert!(parse_quantity("kn", Quantity::Speed).is_err());
    }

    #[test]
    fn temperature_round_trips() {
        assert!((fahrenheit_to_kelvin(59.0) - 288.15).abs() < 1e-12);
        assert!((kelvin_to_fahrenheit(288.15) - 59.0).abs() < 1e-12);
    }
}
