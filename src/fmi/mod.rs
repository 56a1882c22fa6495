//! The FMI 2.0 Co-Simulation layer (see `../shared/docs/fmu-interface.md`).
