//! The one switch of the test-only faults a model crate injects to show that a guard catches
//! them (towsim: `src/fault_injection.rs`), and the fault the layer itself acts on:
//! [`KEEP_STATES_AT_FREE_INSTANCE`], fmi2FreeInstance forgetting the FMU states left to it (the
//! valgrind run must report the leak). Compiled only with the feature `fault-injection`, which
//! a model crate turns on for its tests alone; without it [`injected`] is `false`, a constant
//! the optimiser removes.

/// The code of the fault: fmi2FreeInstance and fmi3FreeInstance forget the FMU states left to
/// them instead of freeing them.
pub const KEEP_STATES_AT_FREE_INSTANCE: u8 = 1;

#[cfg(feature = "fault-injection")]
static INJECTED: std::sync::atomic::AtomicU8 = std::sync::atomic::AtomicU8::new(0);

/// Switches on the fault of `code` (0: every fault off), for the whole process.
#[cfg(feature = "fault-injection")]
pub fn inject(code: u8) {
    INJECTED.store(code, std::sync::atomic::Ordering::SeqCst);
}

/// Whether the fault of `code` is switched on.
#[inline]
pub fn injected(code: u8) -> bool {
    #[cfg(feature = "fault-injection")]
    {
        INJECTED.load(std::sync::atomic::Ordering::Relaxed) == code
    }
    #[cfg(not(feature = "fault-injection"))]
    {
        let _ = code;
        false
    }
}
