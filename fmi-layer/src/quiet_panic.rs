//! Panics inside an FMI call reach the importer's logger only. Rust's default panic hook prints
//! "thread ... panicked at ..." on the host's standard error before the call's `catch_unwind`
//! turns the panic into fmi2Fatal / fmi3Fatal with a message; the hook installed here (once,
//! before the first call that can panic, chained to the hook before it) keeps the message and
//! location of a panic on a thread inside an FMI call for that call's log message and writes
//! nothing, and passes every other panic on to the hook before it.

use std::cell::{Cell, RefCell};
use std::panic::{AssertUnwindSafe, catch_unwind};

thread_local! {
    /// How many FMI calls this thread is inside (0 or 1: the FMU never calls itself).
    static INSIDE: Cell<u32> = const { Cell::new(0) };
    /// The last panic caught inside a call on this thread: message and location.
    static CAUGHT: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// The message of a panic payload.
pub fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic without a message".into())
}

fn install_hook() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if INSIDE.with(Cell::get) == 0 {
                return previous(info);
            }
            let location = info
                .location()
                .map(|l| format!(" at {}:{}:{}", l.file(), l.line(), l.column()))
                .unwrap_or_default();
            let text = format!("{}{location}", panic_message(info.payload()));
            CAUGHT.with(|caught| *caught.borrow_mut() = Some(text));
        }));
    });
}

/// Runs `body`; a panic in it is caught, with nothing written to standard error, and returned
/// as its message and where it happened.
pub fn catch<T>(body: impl FnOnce() -> T) -> Result<T, String> {
    install_hook();
    INSIDE.with(|inside| inside.set(inside.get() + 1));
    let result = catch_unwind(AssertUnwindSafe(body));
    INSIDE.with(|inside| inside.set(inside.get() - 1));
    result.map_err(|payload| {
        CAUGHT
            .with(|caught| caught.borrow_mut().take())
            .unwrap_or_else(|| panic_message(payload.as_ref()))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_caught_panic_gives_its_message_and_place() {
        let message = catch(|| -> u8 { panic!("the defect") }).unwrap_err();
        assert!(
            message.starts_with("the defect at fmi-layer/src/quiet_panic.rs:"),
            "{message}"
        );
        assert_eq!(catch(|| 7), Ok(7));
    }
}
