//! Faults a test switches on to show that a guard catches them: the valgrind run catches the FMU
//! states fmi2FreeInstance no longer frees, the hostile suite's watchdog a dynamic-mode step
//! without its node-step bound, the stderr check a panic inside a call.
//!
//! Compiled only with the cargo feature `fault-injection`, which the test builds turn on
//! (towsim's dev-dependency on itself) and no shipped build does: `cargo xtask fmu` builds the
//! library alone, without dev-dependencies, and the loader's platform test checks that the
//! shipped binaries export only the FMI functions (so not [`towsim_inject_fault`]). Without
//! the feature [`injected`] is `false`, a constant the optimiser removes.

/// A fault a test can inject.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum Fault {
    /// fmi2FreeInstance and fmi3FreeInstance forget the FMU states left to them instead of
    /// freeing them (a leak): the generic layer's fault.
    KeepStatesAtFreeInstance = fmi_layer::fault_injection::KEEP_STATES_AT_FREE_INSTANCE,
    /// The time-domain model takes a communication step of any length: no node-step bound.
    NoNodeStepLimit = 2,
    /// fmi2DoStep and fmi3DoStep panic (a defect inside the model).
    PanicInDoStep = 3,
}

impl Fault {
    const ALL: [Fault; 3] = [
        Fault::KeepStatesAtFreeInstance,
        Fault::NoNodeStepLimit,
        Fault::PanicInDoStep,
    ];

    /// The fault named `name` (`keep-states`, `no-node-step-limit`, `panic-in-do-step`).
    pub fn from_name(name: &str) -> Option<Fault> {
        Fault::ALL.into_iter().find(|f| f.name() == name)
    }

    pub fn name(self) -> &'static str {
        match self {
            Fault::KeepStatesAtFreeInstance => "keep-states",
            Fault::NoNodeStepLimit => "no-node-step-limit",
            Fault::PanicInDoStep => "panic-in-do-step",
        }
    }
}

/// Switches `fault` on (`None`: every fault off), for the whole process (the generic layer's
/// one switch, which it reads for its own fault).
#[cfg(feature = "fault-injection")]
pub fn inject(fault: Option<Fault>) {
    fmi_layer::fault_injection::inject(fault.map_or(0, |f| f as u8));
}

/// Whether `fault` is switched on.
#[inline]
pub fn injected(fault: Fault) -> bool {
    fmi_layer::fault_injection::injected(fault as u8)
}

/// [`inject`] for a process that loads the library as a shared library: the fault's code
/// (0: none). Exported only by builds with the feature.
#[cfg(feature = "fault-injection")]
#[unsafe(no_mangle)]
pub extern "C" fn towsim_inject_fault(code: std::ffi::c_int) {
    inject(
        Fault::ALL
            .into_iter()
            .find(|f| *f as std::ffi::c_int == code),
    );
}
