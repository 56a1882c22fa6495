//! The ship FMU's variables: the single source of truth for names, value references, kinds,
//! units, start values, bounds and descriptions. Get/set, the FMU state and both XML files are
//! derived from [`VARIABLES`]. Names of the motion and the external force follow the Open
//! Simulation Platform's ship models (`cgShipMotion.*`, `additionalBodyForce.*`); ship axes x
//! forward, y to starboard, z down; heading clockwise from north.
//!
//! Value references are part of the released interface: never renumber one.

use crate::hull::KNOX;
use crate::manoeuvring::{RUDDER_BIAS_DEG, RUDDER_FORCE_DERIVATIVE};
use fmi_layer::units::{METRES, METRES_PER_SECOND, RADIANS, RADIANS_PER_SECOND};
use fmi_layer::variables::{DisplayUnit, Start, Unit, ValueType, Variability, Variable as Row};

/// Identifies a variable inside the crate; the discriminant is its position in [`VARIABLES`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarId {
    HullLength,
    HullBeam,
    HullDraught,
    HullBlockCoefficient,
    HullResistanceCoefficient,
    RudderForceDerivative,
    RudderBias,
    RudderMaxAngle,
    RudderMaxRate,
    InitialSpeed,
    InitialHeading,
    RudderCommand,
    SpeedDemand,
    ForceSurge,
    ForceSway,
    ForceHeave,
    PointX,
    PointY,
    PointZ,
    North,
    East,
    Heading,
    Surge,
    Sway,
    YawRate,
    Speed,
    RudderAngle,
    Thrust,
    ExternalYawMoment,
}

/// One scalar variable of the ship.
pub type Variable = Row<VarId>;

impl VarId {
    /// Position in [`VARIABLES`].
    pub fn index(self) -> usize {
        self as usize
    }

    /// The variable's table entry.
    pub fn variable(self) -> &'static Variable {
        &VARIABLES[self.index()]
    }
}

const KNOT: f64 = 1852.0 / 3600.0;
const DEGREES_PER_RADIAN: f64 = 180.0 / std::f64::consts::PI;

/// Every unit the variables use.
pub const UNITS: &[Unit] = &[
    METRES_PER_SECOND,
    METRES,
    RADIANS,
    RADIANS_PER_SECOND,
    Unit {
        name: "N",
        kg: 1,
        m: 1,
        s: -2,
        kelvin: 0,
        rad: 0,
        display: &[DisplayUnit {
            name: "kN",
            factor: 1e-3,
            offset: 0.0,
        }],
    },
    Unit {
        name: "N.m",
        kg: 1,
        m: 2,
        s: -2,
        kelvin: 0,
        rad: 0,
        display: &[DisplayUnit {
            name: "kN.m",
            factor: 1e-3,
            offset: 0.0,
        }],
    },
];

/// The log categories, with descriptions (the names are the generic layer's).
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logStatusWarning", "Warnings"),
    (
        "logStatusError",
        "Errors: bad inputs, calls out of sequence",
    ),
    ("logStatusFatal", "Fatal errors: a panic inside the model"),
    ("logEvents", "Initialization, state changes"),
    ("logSolver", "Unused: the integrator has nothing to report"),
    ("logAll", "Everything"),
];

/// A fixed Real parameter.
const fn parameter(
    id: VarId,
    name: &'static str,
    value_reference: u32,
    start: f64,
    description: &'static str,
) -> Variable {
    Row::parameter(
        id,
        name,
        value_reference,
        ValueType::Real,
        Variability::Fixed,
        Start::Real(start),
        description,
    )
}

/// What the initial motion depends on.
const INITIAL_MOTION: &[VarId] = &[VarId::InitialSpeed, VarId::InitialHeading];
/// What the external force's moment depends on.
const EXTERNAL_LOAD: &[VarId] = &[
    VarId::ForceSurge,
    VarId::ForceSway,
    VarId::PointX,
    VarId::PointY,
];

/// Every variable, in modelDescription order (position = [`VarId`] discriminant).
pub const VARIABLES: &[Variable] = &[
    parameter(
        VarId::HullLength,
        "hull.length",
        1,
        KNOX.length,
        "length between perpendiculars (Knox class: 414.5 ft)",
    )
    .with_unit("m", "ft")
    .bounded(Some(1.0), None),
    parameter(
        VarId::HullBeam,
        "hull.beam",
        2,
        KNOX.beam,
        "beam at the waterline (Knox class: 46 ft 9 in)",
    )
    .with_unit("m", "ft")
    .bounded(Some(0.1), None),
    parameter(
        VarId::HullDraught,
        "hull.draught",
        3,
        KNOX.draught,
        "mean draught of the hull (Knox class: from its 4130 t full-load displacement with \
         the block coefficient)",
    )
    .with_unit("m", "ft")
    .bounded(Some(0.1), None),
    parameter(
        VarId::HullBlockCoefficient,
        "hull.blockCoefficient",
        4,
        KNOX.block_coefficient,
        "block coefficient: displaced volume / (length beam draught); mass = seawater \
         density (1025 kg/m3) x volume",
    )
    .bounded(Some(0.3), Some(0.9)),
    parameter(
        VarId::HullResistanceCoefficient,
        "hull.resistanceCoefficient",
        5,
        0.0030,
        "total resistance coefficient C_T on the wetted surface (Denny-Mumford): resistance \
         = 1/2 rho S C_T u^2",
    )
    .bounded(Some(1e-4), Some(0.02)),
    parameter(
        VarId::RudderForceDerivative,
        "rudder.forceDerivative",
        6,
        RUDDER_FORCE_DERIVATIVE,
        "non-dimensional rudder side-force derivative Y'delta (per rad, by 1/2 rho L^2 U^2; \
         negative: a positive rudder pushes the stern to port), acting half a length aft of \
         the centre of gravity; calibrated to the Table 8 turn rates with the tow coupled",
    )
    .bounded(Some(-0.01), Some(0.0)),
    parameter(
        VarId::RudderBias,
        "rudder.bias",
        7,
        RUDDER_BIAS_DEG / DEGREES_PER_RADIAN,
        "the rudder angle the hull and propeller behave as if the rudder had at zero: a \
         single-screw ship's turning tendency (it steers straight at a standing rudder of \
         -bias); carries the port/starboard difference of the Table 8 turns",
    )
    .with_unit("rad", "deg")
    .bounded(Some(-0.2), Some(0.2)),
    parameter(
        VarId::RudderMaxAngle,
        "rudder.maxAngle",
        8,
        35.0 / DEGREES_PER_RADIAN,
        "largest rudder angle either side; rudder.angleCommand is limited to it",
    )
    .with_unit("rad", "deg")
    .bounded(Some(0.0), Some(1.5)),
    parameter(
        VarId::RudderMaxRate,
        "rudder.maxRate",
        9,
        65.0 / 28.0 / DEGREES_PER_RADIAN,
        "the steering gear's rate (SOLAS II-1/29: 35 deg one side to 30 deg the other in 28 s)",
    )
    .with_unit("rad/s", "deg/s")
    .bounded(Some(1e-3), Some(1.0)),
    parameter(
        VarId::InitialSpeed,
        "initial.speed",
        10,
        15.0 * KNOT,
        "surge velocity at the start, straight ahead",
    )
    .with_unit("m/s", "kn")
    .bounded(Some(0.0), Some(20.0)),
    parameter(
        VarId::InitialHeading,
        "initial.heading",
        11,
        0.0,
        "heading at the start, clockwise from north",
    )
    .with_unit("rad", "deg"),
    Row::input(
        VarId::RudderCommand,
        "rudder.angleCommand",
        100,
        "rad",
        "deg",
        0.0,
        "rudder angle ordered, positive turns to starboard; the rudder follows at \
         rudder.maxRate up to rudder.maxAngle",
    )
    .bounded(Some(-1.5), Some(1.5)),
    Row::input(
        VarId::SpeedDemand,
        "propulsion.speedDemand",
        101,
        "m/s",
        "kn",
        15.0 * KNOT,
        "propulsion demand: the speed its thrust makes straight ahead with no external force \
         (thrust = resistance at this speed)",
    )
    .bounded(Some(0.0), Some(20.0)),
    Row::input(
        VarId::ForceSurge,
        "additionalBodyForce.force.surge",
        102,
        "N",
        "kN",
        0.0,
        "external force on the ship, forward component (the tow's towpoint.force.surge)",
    ),
    Row::input(
        VarId::ForceSway,
        "additionalBodyForce.force.sway",
        103,
        "N",
        "kN",
        0.0,
        "external force on the ship, starboard component",
    ),
    Row::input(
        VarId::ForceHeave,
        "additionalBodyForce.force.heave",
        104,
        "N",
        "kN",
        0.0,
        "external force on the ship, downward component (taken, not used: no heave in 3 \
         degrees of freedom)",
    ),
    Row::input(
        VarId::PointX,
        "additionalBodyForce.pointOfAttackRelCG.xpos",
        105,
        "m",
        "ft",
        0.0,
        "point of attack of the external force, forward of the centre of gravity",
    ),
    Row::input(
        VarId::PointY,
        "additionalBodyForce.pointOfAttackRelCG.ypos",
        106,
        "m",
        "ft",
        0.0,
        "point of attack, to starboard of the centre of gravity",
    ),
    Row::input(
        VarId::PointZ,
        "additionalBodyForce.pointOfAttackRelCG.zpos",
        107,
        "m",
        "ft",
        0.0,
        "point of attack, below the centre of gravity (taken, not used: no roll or pitch)",
    ),
    Row::output(
        VarId::North,
        "cgShipMotion.ned.north",
        200,
        "m",
        "ft",
        &[],
        "position of the centre of gravity north of the start",
    ),
    Row::output(
        VarId::East,
        "cgShipMotion.ned.east",
        201,
        "m",
        "ft",
        &[],
        "position of the centre of gravity east of the start",
    ),
    Row::output(
        VarId::Heading,
        "cgShipMotion.angularDisplacement.yaw",
        202,
        "rad",
        "deg",
        INITIAL_MOTION,
        "heading, clockwise from north, continuous through full turns (not wrapped): the \
         tow's ship.heading",
    ),
    Row::output(
        VarId::Surge,
        "cgShipMotion.linearVelocity.surge",
        203,
        "m/s",
        "kn",
        INITIAL_MOTION,
        "surge velocity through the water",
    ),
    Row::output(
        VarId::Sway,
        "cgShipMotion.linearVelocity.sway",
        204,
        "m/s",
        "kn",
        INITIAL_MOTION,
        "sway velocity of the centre of gravity through the water, positive to starboard \
         (outward, so negative, in a starboard turn)",
    ),
    Row::output(
        VarId::YawRate,
        "cgShipMotion.angularVelocity.yaw",
        205,
        "rad/s",
        "deg/s",
        INITIAL_MOTION,
        "yaw rate, positive turning to starboard: the tow's ship.yawRate",
    ),
    Row::output(
        VarId::Speed,
        "cgShipMotion.speed",
        206,
        "m/s",
        "kn",
        INITIAL_MOTION,
        "speed of the centre of gravity through the water, sqrt(surge^2 + sway^2): the tow's \
         ship.speed",
    ),
    Row::output(
        VarId::RudderAngle,
        "rudder.angle",
        207,
        "rad",
        "deg",
        &[VarId::RudderCommand, VarId::RudderMaxAngle],
        "rudder angle (it starts at its command, limited to rudder.maxAngle)",
    ),
    Row::output(
        VarId::Thrust,
        "propulsion.thrust",
        208,
        "N",
        "kN",
        &[
            VarId::SpeedDemand,
            VarId::HullLength,
            VarId::HullBeam,
            VarId::HullDraught,
            VarId::HullBlockCoefficient,
            VarId::HullResistanceCoefficient,
        ],
        "thrust of the propulsion demand",
    ),
    Row::output(
        VarId::ExternalYawMoment,
        "additionalBodyForce.yawMoment",
        209,
        "N.m",
        "kN.m",
        EXTERNAL_LOAD,
        "yaw moment of the external force about the centre of gravity, positive turning to \
         starboard: xpos force.sway - ypos force.surge",
    ),
];

/// The variable named `name`, if any.
pub fn by_name(name: &str) -> Option<&'static Variable> {
    fmi_layer::variables::by_name(VARIABLES, name)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn table_position_matches_variable_id_and_references_are_unique() {
        for (i, v) in VARIABLES.iter().enumerate() {
            assert_eq!(v.id.index(), i, "{}", v.name);
        }
        let refs: HashSet<u32> = VARIABLES.iter().map(|v| v.value_reference).collect();
        let names: HashSet<&str> = VARIABLES.iter().map(|v| v.name).collect();
        assert_eq!(
            (refs.len(), names.len()),
            (VARIABLES.len(), VARIABLES.len())
        );
    }

    #[test]
    fn every_unit_used_is_defined_with_its_display_unit() {
        for v in VARIABLES {
            if let Some(unit) = v.unit {
                let u = UNITS.iter().find(|u| u.name == unit).expect(unit);
                let display = v.display_unit.expect(v.name);
                assert!(u.display.iter().any(|d| d.name == display), "{}", v.name);
            }
        }
        let names: Vec<&str> = LOG_CATEGORIES.iter().map(|(name, _)| *name).collect();
        assert_eq!(names, fmi_layer::LOG_CATEGORY_NAMES);
    }
}
