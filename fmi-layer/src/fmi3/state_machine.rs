//! The FMI 3.0 Co-Simulation calling sequence (FMI 3.0 Sec. 4.2, without event mode) as data:
//! which function may be called in which state.
//!
//! The FMU declares `hasEventMode = false`, no clocks, no intermediate update and no tunable
//! structural parameters, so of the Co-Simulation states only Instantiated, Configuration
//! Mode, Initialization Mode, Step Mode and Terminated are entered (Event Mode, Intermediate
//! Update Mode and Reconfiguration Mode never are); Error and Fatal are where fmi3Error and
//! fmi3Fatal leave an instance, as in FMI 2.0.
//!
//! The state is derived, not stored twice: the instance keeps its place in the shared calling
//! sequence ([`MachineState`]), and the FMI 3.0 shell only adds whether Configuration Mode is
//! open (which FMI 2.0 does not have).

use crate::calling_sequence::{self, SequenceState, States};
use crate::fmi2::state_machine::MachineState;
use crate::logger::Logger;
use crate::states;
use crate::{Standard, Status};

/// An FMI 3.0 instance's place in the calling sequence.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fmi3State {
    Instantiated,
    ConfigurationMode,
    InitializationMode,
    StepMode,
    Terminated,
    Error,
    Fatal,
}

impl Fmi3State {
    /// The state of an instance at `machine` in the shared sequence, with Configuration Mode
    /// open or not.
    pub fn of(machine: MachineState, configuring: bool) -> Fmi3State {
        match machine {
            MachineState::Instantiated if configuring => Fmi3State::ConfigurationMode,
            MachineState::Instantiated => Fmi3State::Instantiated,
            MachineState::InitializationMode => Fmi3State::InitializationMode,
            MachineState::StepComplete => Fmi3State::StepMode,
            MachineState::Terminated => Fmi3State::Terminated,
            // Never entered (fmi3DoStep never fails without an error); counted as an error.
            MachineState::StepFailed | MachineState::Error => Fmi3State::Error,
            MachineState::Fatal => Fmi3State::Fatal,
        }
    }
}

impl SequenceState for Fmi3State {
    const FATAL: Fmi3State = Fmi3State::Fatal;

    fn bit(self) -> States {
        states![self]
    }
}

/// The FMI 3.0 functions that are checked against the calling sequence (fmi3GetVersion and
/// the fmi3Instantiate functions have no instance).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    EnterConfigurationMode,
    ExitConfigurationMode,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    /// Every fmi3Get{VariableType}.
    Get,
    /// Every fmi3Set{VariableType}.
    Set,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeserializeFmuState,
    DoStep,
    /// A function of a capability the FMU does not declare (Model Exchange, Scheduled
    /// Execution, event mode, clocks, derivatives, dependencies): it answers fmi3Error with a
    /// message saying so, in any state but fatal.
    NotProvided,
}

use Fmi3State as S;

const ANY: States = states![
    S::Instantiated,
    S::ConfigurationMode,
    S::InitializationMode,
    S::StepMode,
    S::Terminated,
    S::Error,
    S::Fatal,
];
const NOT_FATAL: States = ANY & !states![S::Fatal];
/// Every state where the model's values are defined: not before initialization (but the
/// structural parameters, read in Configuration Mode), not after fatal.
const READABLE: States = states![
    S::ConfigurationMode,
    S::InitializationMode,
    S::StepMode,
    S::Terminated,
    S::Error,
];
const SETTABLE: States = states![
    S::Instantiated,
    S::ConfigurationMode,
    S::InitializationMode,
    S::StepMode,
];
/// FMU states are taken and restored outside Configuration Mode (a state holds no structural
/// parameter).
const STATE_CALLS: States = NOT_FATAL & !states![S::ConfigurationMode];

/// The allowed states of each call (FMI 3.0, Co-Simulation state machine).
///
/// One deliberate extension, as in FMI 2.0: fmi3FreeInstance is allowed in fatal too, so that
/// an importer can release the memory.
const ALLOWED: &[(Call, States)] = &[
    (Call::SetDebugLogging, NOT_FATAL),
    (Call::FreeInstance, ANY),
    (Call::EnterConfigurationMode, states![S::Instantiated]),
    (Call::ExitConfigurationMode, states![S::ConfigurationMode]),
    (Call::EnterInitializationMode, states![S::Instantiated]),
    (Call::ExitInitializationMode, states![S::InitializationMode]),
    (Call::Terminate, states![S::StepMode]),
    (Call::Reset, NOT_FATAL),
    (Call::Get, READABLE),
    (Call::Set, SETTABLE),
    (Call::GetFmuState, STATE_CALLS),
    (Call::SetFmuState, STATE_CALLS),
    (Call::FreeFmuState, STATE_CALLS),
    (Call::SerializedFmuStateSize, STATE_CALLS),
    (Call::SerializeFmuState, STATE_CALLS),
    (Call::DeserializeFmuState, STATE_CALLS),
    (Call::DoStep, states![S::StepMode]),
    (Call::NotProvided, NOT_FATAL),
];

/// Whether `call` may be made in `state`.
pub fn is_allowed(call: Call, state: Fmi3State) -> bool {
    calling_sequence::allowed(ALLOWED, call, state)
}

/// Checks that `call` (the C function `function`) is allowed in `state`; logs through
/// `logger` and gives the status to return if not.
pub fn check_call(
    state: Fmi3State,
    logger: &Logger,
    call: Call,
    function: &str,
) -> Result<(), Status> {
    calling_sequence::check_call(ALLOWED, Standard::Fmi3, logger, state, call, function)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_call_has_one_row() {
        let calls = [
            Call::SetDebugLogging,
            Call::FreeInstance,
            Call::EnterConfigurationMode,
            Call::ExitConfigurationMode,
            Call::EnterInitializationMode,
            Call::ExitInitializationMode,
            Call::Terminate,
            Call::Reset,
            Call::Get,
            Call::Set,
            Call::GetFmuState,
            Call::SetFmuState,
            Call::FreeFmuState,
            Call::SerializedFmuStateSize,
            Call::SerializeFmuState,
            Call::DeserializeFmuState,
            Call::DoStep,
            Call::NotProvided,
        ];
        crate::calling_sequence::assert_one_row_each(ALLOWED, &calls);
    }

    #[test]
    fn configuration_mode_opens_only_before_initialization() {
        assert!(is_allowed(Call::EnterConfigurationMode, S::Instantiated));
        for state in [S::InitializationMode, S::StepMode, S::Terminated, S::Error] {
            assert!(
                !is_allowed(Call::EnterConfigurationMode, state),
                "{state:?}"
            );
        }
        assert!(is_allowed(
            Call::ExitConfigurationMode,
            S::ConfigurationMode
        ));
        assert!(!is_allowed(Call::ExitConfigurationMode, S::Instantiated));
        // Initialization is entered from Instantiated, after Configuration Mode is left.
        assert!(!is_allowed(
            Call::EnterInitializationMode,
            S::ConfigurationMode
        ));
        assert!(!is_allowed(Call::GetFmuState, S::ConfigurationMode));
    }

    #[test]
    fn do_step_only_in_step_mode() {
        for state in [
            S::Instantiated,
            S::ConfigurationMode,
            S::InitializationMode,
            S::Terminated,
            S::Error,
            S::Fatal,
        ] {
            assert!(!is_allowed(Call::DoStep, state), "{state:?}");
        }
        assert!(is_allowed(Call::DoStep, S::StepMode));
    }

    #[test]
    fn fatal_allows_only_free() {
        for (call, _) in ALLOWED {
            assert_eq!(
                is_allowed(*call, S::Fatal),
                *call == Call::FreeInstance,
                "{call:?}"
            );
        }
    }

    #[test]
    fn the_state_follows_the_shared_sequence_and_the_configuration_flag() {
        assert_eq!(
            Fmi3State::of(MachineState::Instantiated, true),
            S::ConfigurationMode
        );
        assert_eq!(
            Fmi3State::of(MachineState::Instantiated, false),
            S::Instantiated
        );
        assert_eq!(
            Fmi3State::of(MachineState::StepComplete, false),
            S::StepMode
        );
        assert_eq!(Fmi3State::of(MachineState::Error, false), S::Error);
    }
}
