//! Calibration from sea trials: the paper's trial analysis as a tool. A trial log ([`log`]) is
//! smoothed and cut into legs and turns ([`track`]); the chosen model runs through it
//! ([`simulate`]); the static offset, the current and any chosen system-file coefficients and
//! filter constants ([`parameters`]) are fitted to the body heading by bounded nonlinear least
//! squares ([`estimate`]); the result is written as a report and a calibrated system file
//! ([`report`]) and a picture ([`plot`]). [`synthetic`] writes trial logs from the project's
//! own models, for tests and trials of the tool.
//!
//! No FMI here. SI inside; the log's and the report's units at the edges.

pub mod estimate;
pub mod log;
pub mod parameters;
pub mod plot;
pub mod report;
pub mod simulate;
pub mod synthetic;
pub mod track;

pub use estimate::{Calibration, CalibrationError, ModelFailure, Progress, Setup, calibrate};
pub use log::{LogError, TrialLog};
pub use parameters::{Parameter, ParameterKey, parse_fit};
pub use simulate::Mode;
