//! What both standards' calling sequences share: a set of states as a bit mask
//! ([`states!`](crate::states)), the lookup of a call in a table of allowed states, and the
//! refusal of a call the table does not allow.

use crate::logger::Logger;
use crate::{LogCategory, Standard, Status};
use std::fmt::Debug;

/// A set of a calling sequence's states: bit `s as u8` for each state `s` in it.
pub type States = u8;

/// A state of a standard's calling sequence.
pub trait SequenceState: Copy + Debug + PartialEq {
    /// The state a fatal status leaves an instance in, which only free-instance leaves.
    const FATAL: Self;
    /// The state's bit in a [`States`] set.
    fn bit(self) -> States;
}

/// The [`States`] set of the listed states (fieldless enum values), usable in `const`s.
#[doc(hidden)]
#[macro_export]
macro_rules! states {
    ($($state:expr),* $(,)?) => {
        0u8 $( | 1u8 << ($state as u8) )*
    };
}

/// Whether `table` (a call with its allowed states, one row per call) allows `call` in
/// `state`; a call without a row is allowed nowhere.
pub fn allowed<C: PartialEq, S: SequenceState>(table: &[(C, States)], call: C, state: S) -> bool {
    table
        .iter()
        .find(|(c, _)| *c == call)
        .is_some_and(|(_, states)| states & state.bit() != 0)
}

/// Checks that `table` allows `call` (the C function `function` of `standard`) in `state`;
/// logs through `logger` and gives the status to return if not. Every call on an instance goes
/// through here first.
pub fn check_call<C: PartialEq, S: SequenceState>(
    table: &[(C, States)],
    standard: Standard,
    logger: &Logger,
    state: S,
    call: C,
    function: &str,
) -> Result<(), Status> {
    if allowed(table, call, state) {
        Ok(())
    } else if state == S::FATAL {
        // A fatal status sticks (FMI 2.0.4 Sec. 2.1.3, FMI 3.0 Sec. 2.2.3): only
        // free-instance is left.
        logger.log(
            Status::Fatal,
            LogCategory::StatusFatal,
            &format!(
                "{function}: the instance returned {} before and cannot continue (allowed: {})",
                standard.function("Fatal"),
                standard.function("FreeInstance")
            ),
        );
        Err(Status::Fatal)
    } else {
        Err(logger.error(&format!("{function} is not allowed in state {state:?}")))
    }
}

/// For the standards' tests: `table` has exactly one row for each of `calls` and no other.
#[cfg(test)]
pub fn assert_one_row_each<C: PartialEq + Debug>(table: &[(C, States)], calls: &[C]) {
    for call in calls {
        let rows = table.iter().filter(|(c, _)| c == call).count();
        assert_eq!(rows, 1, "{call:?}");
    }
    assert_eq!(table.len(), calls.len());
}
