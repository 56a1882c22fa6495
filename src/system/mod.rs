//! The towed-system description: ship, faired tow cable, towed body, trailing lines and water.
//!
//! A system is read from a TOML file (format in `docs/system-file.md`) or built in
//! ([`TowedSystem::default_system`], the paper's Sec. 2 system). Every value is SI. Loading
//! validates every value and names the key, its line and the allowed range of a bad one.
//!
//! `description` holds the types and the properties derived from them, `validation` the range
//! of every value (`bounds`), `file` the TOML file and its errors, `defaults` the built-in
//! system.

mod defaults;
mod description;
mod file;
mod validation;
mod winch;

pub use defaults::{
    ARRAY_AXIAL_STIFFNESS, CABLE_AXIAL_STIFFNESS, CALIBRATED_DRIFT_INTERCEPT,
    CALIBRATED_DRIFT_SLOPE, DROGUE_AXIAL_STIFFNESS, TETHER_AXIAL_STIFFNESS,
};
pub use description::{
    BodyPoint, BodySpec, DEFAULT_ARRAY_LINE, DriftModel, LineProperties, LineSpec,
    PNA_DRIFT_INTERCEPT, PNA_DRIFT_SLOPE, PointBody, Ship, TowedSystem, Water, WingedBody,
};
pub use file::SystemError;
pub use validation::{Range, bounds};
pub use winch::{WinchLimits, WinchSpec};
