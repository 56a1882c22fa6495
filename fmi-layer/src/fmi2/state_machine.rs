//! The FMI 2.0 Co-Simulation calling sequence (FMI 2.0.4 Sec. 4.2.4) as data: which function
//! may be called in which state, and which variables may be set in which state.
//!
//! `fmi2DoStep` here is synchronous (never `fmi2Pending`) and never returns `fmi2Discard`, so
//! the states stepInProgress and stepCanceled are never entered and are left out; stepFailed
//! is kept for the table's sake and entered by nothing yet.

use crate::calling_sequence::{self, SequenceState, States};
use crate::logger::Logger;
use crate::states;
use crate::variables::{Causality, Initial, Variability, Variable};
use crate::{Standard, Status};

/// The instance's place in the calling sequence.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MachineState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

impl MachineState {
    /// The states, for serialisation (index = code).
    pub const ALL: [MachineState; 7] = [
        MachineState::Instantiated,
        MachineState::InitializationMode,
        MachineState::StepComplete,
        MachineState::StepFailed,
        MachineState::Terminated,
        MachineState::Error,
        MachineState::Fatal,
    ];

    /// A stable code for the FMU-state byte format.
    pub fn code(self) -> u8 {
        self as u8
    }

    /// The inverse of [`MachineState::code`].
    pub fn from_code(code: u8) -> Option<MachineState> {
        Self::ALL.get(code as usize).copied()
    }

    /// The state after a call returned `status`: error after fmi2Error, fatal after fmi2Fatal;
    /// fatal sticks.
    pub fn after(self, status: Status) -> MachineState {
        match (self, status) {
            (MachineState::Fatal, _) => MachineState::Fatal,
            (_, Status::Error) => MachineState::Error,
            (_, Status::Fatal) => MachineState::Fatal,
            (state, _) => state,
        }
    }
}

/// Every FMI 2.0 Co-Simulation function after instantiation (fmi2Instantiate itself has no
/// instance yet).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    GetTypesPlatform,
    GetVersion,
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeSerializeFmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

use MachineState as S;

impl SequenceState for MachineState {
    const FATAL: MachineState = MachineState::Fatal;

    fn bit(self) -> States {
        states![self]
    }
}

/// Every state but fatal.
const NOT_FATAL: States = states![
    S::Instantiated,
    S::InitializationMode,
    S::StepComplete,
    S::StepFailed,
    S::Terminated,
    S::Error,
];
const ANY: States = NOT_FATAL | states![S::Fatal];
const AFTER_INSTANTIATED: States = states![
    S::InitializationMode,
    S::StepComplete,
    S::StepFailed,
    S::Terminated,
    S::Error,
];
const SETTABLE: States = states![S::Instantiated, S::InitializationMode, S::StepComplete];

/// The allowed states of each call (FMI 2.0.4, Co-Simulation state table).
///
/// One deliberate extension: fmi2FreeInstance is allowed in fatal too, so that an importer can
/// release the memory; a caught panic leaves the instance's memory intact.
const ALLOWED: &[(Call, States)] = &[
    (Call::GetTypesPlatform, ANY),
    (Call::GetVersion, ANY),
    (Call::SetDebugLogging, NOT_FATAL),
    (Call::FreeInstance, ANY),
    (Call::SetupExperiment, states![S::Instantiated]),
    (Call::EnterInitializationMode, states![S::Instantiated]),
    (Call::ExitInitializationMode, states![S::InitializationMode]),
    (Call::Terminate, states![S::StepComplete, S::StepFailed]),
    (Call::Reset, NOT_FATAL),
    (Call::GetReal, AFTER_INSTANTIATED),
    (Call::GetInteger, AFTER_INSTANTIATED),
    (Call::GetBoolean, AFTER_INSTANTIATED),
    (Call::GetString, AFTER_INSTANTIATED),
    (Call::SetReal, SETTABLE),
    (Call::SetInteger, SETTABLE),
    (Call::SetBoolean, SETTABLE),
    (Call::SetString, SETTABLE),
    (Call::GetFmuState, NOT_FATAL),
    (Call::SetFmuState, NOT_FATAL),
    (Call::FreeFmuState, NOT_FATAL),
    (Call::SerializedFmuStateSize, NOT_FATAL),
    (Call::SerializeFmuState, NOT_FATAL),
    (Call::DeSerializeFmuState, NOT_FATAL),
    (Call::GetDirectionalDerivative, AFTER_INSTANTIATED),
    (Call::SetRealInputDerivatives, SETTABLE),
    (
        Call::GetRealOutputDerivatives,
        states![S::StepComplete, S::StepFailed, S::Terminated, S::Error],
    ),
    (Call::DoStep, states![S::StepComplete]),
    // Only in stepInProgress, which a synchronous doStep never enters.
    (Call::CancelStep, 0),
    (
        Call::GetStatus,
        states![S::StepComplete, S::StepFailed, S::Terminated],
    ),
    (
        Call::GetRealStatus,
        states![S::StepComplete, S::StepFailed, S::Terminated],
    ),
    (
        Call::GetIntegerStatus,
        states![S::StepComplete, S::StepFailed, S::Terminated],
    ),
    (
        Call::GetBooleanStatus,
        states![S::StepComplete, S::StepFailed, S::Terminated],
    ),
    (
        Call::GetStringStatus,
        states![S::StepComplete, S::StepFailed, S::Terminated],
    ),
];

/// Whether `call` may be made in `state`.
pub fn is_allowed(call: Call, state: MachineState) -> bool {
    calling_sequence::allowed(ALLOWED, call, state)
}

/// Whether `variable` may be set in `state` (FMI 2.0.4 Sec. 4.2.4, the fmi2SetXXX rows):
/// before and during initialization anything with a start value given exactly (parameters,
/// and inputs); after it, inputs and tunable parameters only.
pub fn may_set<Id>(variable: &Variable<Id>, state: MachineState) -> bool {
    match state {
        MachineState::Instantiated | MachineState::InitializationMode => {
            variable.causality == Causality::Input || variable.initial == Some(Initial::Exact)
        }
        MachineState::StepComplete => {
            variable.causality == Causality::Input
                || (variable.causality == Causality::Parameter
                    && variable.variability == Variability::Tunable)
        }
        _ => false,
    }
}

/// Checks that `call` (the C function `function`) is allowed in `machine`; logs through
/// `logger` and gives the status to return if not. Every exported function goes through here
/// first.
pub fn check_call(
    machine: MachineState,
    logger: &Logger,
    call: Call,
    function: &str,
) -> Result<(), Status> {
    calling_sequence::check_call(ALLOWED, Standard::Fmi2, logger, machine, call, function)
}

/// Whether `variable` may be set in `machine`; the message saying why not otherwise.
pub fn check_settable<Id>(variable: &Variable<Id>, machine: MachineState) -> Result<(), String> {
    if may_set(variable, machine) {
        return Ok(());
    }
    let why = match (variable.causality, machine) {
        (Causality::Output, _) => "it is an output".to_string(),
        (Causality::Parameter, MachineState::StepComplete) => {
            "it is a fixed parameter and initialization has ended".to_string()
        }
        (_, state) => format!("nothing may be set in state {state:?}"),
    };
    Err(format!("{} cannot be set: {why}", variable.name))
}

/// The checks of fmi2SetupExperiment: a finite start, a stop (if given) not before it.
pub fn check_experiment(
    function: &str,
    start_time: f64,
    stop_time: Option<f64>,
) -> Result<(), String> {
    if !start_time.is_finite() {
        return Err(format!(
            "{function}: startTime = {start_time} s is not a finite number"
        ));
    }
    if let Some(stop) = stop_time.filter(|s| !(s.is_finite() && *s >= start_time)) {
        return Err(format!(
            "{function}: stopTime = {stop} s is outside the allowed range \
             [startTime = {start_time} s, inf)"
        ));
    }
    Ok(())
}

/// The checks of fmi2DoStep(t, h) for an instance whose outputs are at `last` [s]: a positive
/// finite step that continues from the last one (to 1e-9 relative).
pub fn check_step(function: &str, t: f64, h: f64, last: f64) -> Result<(), String> {
    if !(h.is_finite() && h > 0.0) {
        return Err(format!(
            "{function}: communicationStepSize = {h} s is outside the allowed range (0, inf) s"
        ));
    }
    if !t.is_finite() || (t - last).abs() > 1e-9 * last.abs().max(1.0) {
        return Err(format!(
            "{function}: currentCommunicationPoint = {t} s does not continue the last step, \
             which ended at {last} s (allowed: {last} s within 1e-9 relative)"
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_call_has_a_row() {
        let calls = [
            Call::GetTypesPlatform,
            Call::GetVersion,
            Call::SetDebugLogging,
            Call::FreeInstance,
            Call::SetupExperiment,
            Call::EnterInitializationMode,
            Call::ExitInitializationMode,
            Call::Terminate,
            Call::Reset,
            Call::GetReal,
            Call::GetInteger,
            Call::GetBoolean,
            Call::GetString,
            Call::SetReal,
            Call::SetInteger,
            Call::SetBoolean,
            Call::SetString,
            Call::GetFmuState,
            Call::SetFmuState,
            Call::FreeFmuState,
            Call::SerializedFmuStateSize,
            Call::SerializeFmuState,
            Call::DeSerializeFmuState,
            Call::GetDirectionalDerivative,
            Call::SetRealInputDerivatives,
            Call::GetRealOutputDerivatives,
            Call::DoStep,
            Call::CancelStep,
            Call::GetStatus,
            Call::GetRealStatus,
            Call::GetIntegerStatus,
            Call::GetBooleanStatus,
            Call::GetStringStatus,
        ];
        // 33 plus fmi2Instantiate = the 34 functions of FMI 2.0 CS.
        assert_eq!(calls.len() + 1, 34);
        crate::calling_sequence::assert_one_row_each(ALLOWED, &calls);
    }

    #[test]
    fn do_step_only_after_initialization() {
        assert!(!is_allowed(Call::DoStep, S::Instantiated));
        assert!(!is_allowed(Call::DoStep, S::InitializationMode));
        assert!(is_allowed(Call::DoStep, S::StepComplete));
        assert!(!is_allowed(Call::DoStep, S::Terminated));
        assert!(!is_allowed(Call::DoStep, S::Error));
    }

    #[test]
    fn initialization_calls_follow_the_sequence() {
        assert!(is_allowed(Call::SetupExperiment, S::Instantiated));
        assert!(!is_allowed(Call::SetupExperiment, S::InitializationMode));
        assert!(is_allowed(Call::EnterInitializationMode, S::Instantiated));
        assert!(!is_allowed(Call::ExitInitializationMode, S::Instantiated));
        assert!(is_allowed(
            Call::ExitInitializationMode,
            S::InitializationMode
        ));
        assert!(!is_allowed(Call::Terminate, S::InitializationMode));
    }

    #[test]
    fn fatal_allows_only_platform_queries_and_free() {
        for (call, _) in ALLOWED {
            let expected = matches!(
                call,
                Call::GetTypesPlatform | Call::GetVersion | Call::FreeInstance
            );
            assert_eq!(is_allowed(*call, S::Fatal), expected, "{call:?}");
        }
    }

    #[test]
    fn error_state_allows_reading_reset_and_restore() {
        assert!(is_allowed(Call::GetReal, S::Error));
        assert!(is_allowed(Call::Reset, S::Error));
        assert!(is_allowed(Call::SetFmuState, S::Error));
        assert!(!is_allowed(Call::SetReal, S::Error));
    }

    #[test]
    fn fatal_sticks_and_errors_move_to_the_error_state() {
        assert_eq!(S::StepComplete.after(Status::Error), S::Error);
        assert_eq!(S::StepComplete.after(Status::Warning), S::StepComplete);
        assert_eq!(S::Fatal.after(Status::Error), S::Fatal);
        assert_eq!(S::Error.after(Status::Fatal), S::Fatal);
    }

    #[test]
    fn step_must_continue_the_last_one_with_a_positive_size() {
        assert!(check_step("fmi2DoStep", 0.0, 0.2, 0.0).is_ok());
        assert!(
            check_step("fmi2DoStep", 0.0, 0.0, 0.0)
                .unwrap_err()
                .contains("communicationStepSize = 0")
        );
        assert!(
            check_step("fmi2DoStep", 1.0, 0.2, 0.0)
                .unwrap_err()
                .contains("does not continue")
        );
        assert!(check_experiment("fmi2SetupExperiment", 0.0, Some(-1.0)).is_err());
    }
}
