//! Towing charts and their inverse, from the steady solver: what a tow planner reads off the
//! makers' charts (the body's depth and layback, the tow-point tension and the array's depth
//! against speed, one curve per cable length) and the cable to pay out for a depth or a layback.
//!
//! `sweep` reads the charts' axes from the command line and `limits` bounds them; `compute`
//! solves the points (SI); `inverse` finds the cable for a target; `display` holds the units a
//! chart is shown in; `csv` and `plot` write a chart as a table and as a picture.

pub mod compute;
pub mod csv;
pub mod display;
pub mod inverse;
pub mod limits;
pub mod plot;
pub mod sweep;

pub use compute::{ArrayDepth, Chart, ChartPoint, Missing, TowingPoint, towing_chart};
pub use display::{DisplayUnits, LengthUnit, SpeedUnit};
pub use inverse::{CableForTarget, InverseError, Target, cable_for};
pub use sweep::{Sweep, SweepError, SweepLimits, parse_sweep};
