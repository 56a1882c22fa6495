//! FMI 3.0: the Co-Simulation calling sequence ([`state_machine`]), derived from the shared
//! FMI 2.0 one plus Configuration Mode.

pub mod state_machine;
