//! The unit definitions the workspace's FMUs share: SI units with the display units of a
//! ship's bridge (knots, feet, degrees). A model's `UNITS` lists these beside its own (the
//! towed system shows forces in lbf, the ship in kN).

use crate::variables::{DisplayUnit, Unit};

/// The international knot [m/s].
const KNOT: f64 = 1852.0 / 3600.0;
/// The international foot [m].
const FOOT: f64 = 0.3048;
const DEGREES_PER_RADIAN: f64 = 180.0 / std::f64::consts::PI;

/// Velocity [m/s], displayed in knots.
pub const METRES_PER_SECOND: Unit = Unit {
    name: "m/s",
    kg: 0,
    m: 1,
    s: -1,
    kelvin: 0,
    rad: 0,
    display: &[DisplayUnit {
        name: "kn",
        factor: 1.0 / KNOT,
        offset: 0.0,
    }],
};

/// Length [m], displayed in feet.
pub const METRES: Unit = Unit {
    name: "m",
    kg: 0,
    m: 1,
    s: 0,
    kelvin: 0,
    rad: 0,
    display: &[DisplayUnit {
        name: "ft",
        factor: 1.0 / FOOT,
        offset: 0.0,
    }],
};

/// Angle [rad], displayed in degrees.
pub const RADIANS: Unit = Unit {
    name: "rad",
    kg: 0,
    m: 0,
    s: 0,
    kelvin: 0,
    rad: 1,
    display: &[DisplayUnit {
        name: "deg",
        factor: DEGREES_PER_RADIAN,
        offset: 0.0,
    }],
};

/// Angular velocity [rad/s], displayed in degrees per second.
pub const RADIANS_PER_SECOND: Unit = Unit {
    name: "rad/s",
    kg: 0,
    m: 0,
    s: -1,
    kelvin: 0,
    rad: 1,
    display: &[DisplayUnit {
        name: "deg/s",
        factor: DEGREES_PER_RADIAN,
        offset: 0.0,
    }],
};

/// Force [N], displayed in `display`.
pub const fn newtons(display: &'static [DisplayUnit]) -> Unit {
    Unit {
        name: "N",
        kg: 1,
        m: 1,
        s: -2,
        kelvin: 0,
        rad: 0,
        display,
    }
}

/// Moment [N.m], displayed in `display`.
pub const fn newton_metres(display: &'static [DisplayUnit]) -> Unit {
    Unit {
        name: "N.m",
        kg: 1,
        m: 2,
        s: -2,
        kelvin: 0,
        rad: 0,
        display,
    }
}

/// A display unit `factor` times the SI value.
pub const fn scaled(name: &'static str, factor: f64) -> DisplayUnit {
    DisplayUnit {
        name,
        factor,
        offset: 0.0,
    }
}

/// Force [N], displayed in kilonewtons (the ship's loads).
pub const NEWTONS_IN_KILONEWTONS: Unit = newtons(&[scaled("kN", 1e-3)]);

/// Moment [N.m], displayed in kilonewton metres.
pub const NEWTON_METRES_IN_KILONEWTON_METRES: Unit = newton_metres(&[scaled("kN.m", 1e-3)]);
