//! The numerical methods, each model-agnostic (the models supply closures): fixed-step
//! fourth-order Runge-Kutta (`rk4`), bracketed scalar root finding (`roots`), Newton's method
//! for small square systems with a central-difference Jacobian (`newton`), the Nelder-Mead
//! simplex (`nelder_mead`), least-squares polynomials (`polynomial`) and cubic interpolation
//! weights (`interpolation`), and the block-tridiagonal solve of chains joined at a hub
//! (`chains_at_hub`, the implicit time scheme's Newton matrix). The time-domain model's scheme for second-order systems is
//! `crate::dynamic::scheme`, next to the model it was chosen for.

pub mod chains_at_hub;
pub mod interpolation;
pub mod nelder_mead;
pub mod newton;
pub mod polynomial;
pub mod rk4;
pub mod roots;

pub use nelder_mead::nelder_mead;
pub use newton::{NewtonFailure, NewtonOptions, NewtonPoint, StepLimit, newton};
