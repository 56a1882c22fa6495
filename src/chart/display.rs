//! The units a chart is shown in: those the user gave its axes in (knots or m/s; feet or
//! metres, with tension in lbf beside feet and kN beside metres). Everything computed is SI.

use crate::units::{FOOT, KNOT, POUND_FORCE};

/// A speed unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpeedUnit {
    /// Knots.
    Knot,
    /// Metres per second.
    MetrePerSecond,
}

impl SpeedUnit {
    /// Metres per second per unit [m/s].
    pub fn factor(self) -> f64 {
        match self {
            SpeedUnit::Knot => KNOT,
            SpeedUnit::MetrePerSecond => 1.0,
        }
    }

    /// The unit's symbol as the command line takes it.
    pub fn symbol(self) -> &'static str {
        match self {
            SpeedUnit::Knot => "kn",
            SpeedUnit::MetrePerSecond => "m/s",
        }
    }
}

/// A length unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LengthUnit {
    /// Metres.
    Metre,
    /// Feet.
    Foot,
}

impl LengthUnit {
    /// Metres per unit [m].
    pub fn factor(self) -> f64 {
        match self {
            LengthUnit::Metre => 1.0,
            LengthUnit::Foot => FOOT,
        }
    }

    /// The unit's symbol as the command line takes it.
    pub fn symbol(self) -> &'static str {
        match self {
            LengthUnit::Metre => "m",
            LengthUnit::Foot => "ft",
        }
    }
}

/// The units of a chart's numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DisplayUnits {
    /// Of ship speed.
    pub speed: SpeedUnit,
    /// Of cable, depth, layback and cross-trail.
    pub length: LengthUnit,
}

impl DisplayUnits {
    /// Newtons per unit of tension: lbf with feet, kN with metres [N].
    pub fn force_factor(self) -> f64 {
        match self.length {
            LengthUnit::Foot => POUND_FORCE,
            LengthUnit::Metre => 1000.0,
        }
    }

    /// The tension unit's symbol.
    pub fn force_symbol(self) -> &'static str {
        match self.length {
            LengthUnit::Foot => "lbf",
            LengthUnit::Metre => "kN",
        }
    }
}
