//! The hostile-input suite: system and metamodel files, serialized FMU states and call
//! sequences (through the FMI 2.0 and the FMI 3.0 functions, of the towed system and the ship)
//! as an attacker or a careless user would give them. Every answer must come in
//! bounded time, never be fmi2Fatal (a panic), and never report a non-finite output as OK; a
//! refusal names what is wrong. The cases a first campaign found are kept as regression tests
//! beside the properties that would find them again.
//!
//! `cargo xtask test` runs it with a few cases per property (and two of its tests under
//! valgrind); `cargo xtask hostile --long` runs the long campaign for release checks.

mod calls;
mod calls3;
mod metamodel_files;
mod soak;
mod states;
mod support;
mod system_files;
