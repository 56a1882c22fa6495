//! The FMI 2.0 Co-Simulation calling sequence: the generic layer's
//! ([`fmi_layer::fmi2::state_machine`]: which function may be called in which state, which
//! variable may be set in which state), shared by every FMU of the workspace.

pub use fmi_layer::fmi2::state_machine::*;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::variables::VarId;
    use MachineState as S;

    #[test]
    fn fixed_parameters_are_settable_only_before_initialization_ends() {
        let mode = VarId::Mode.variable();
        assert!(may_set(mode, S::Instantiated));
        assert!(may_set(mode, S::InitializationMode));
        assert!(!may_set(mode, S::StepComplete));
        let offset = VarId::StaticOffset.variable();
        assert!(may_set(offset, S::StepComplete));
        let speed = VarId::ShipSpeed.variable();
        assert!(may_set(speed, S::Instantiated));
        assert!(may_set(speed, S::StepComplete));
        let depth = VarId::BodyDepth.variable();
        assert!(!may_set(depth, S::InitializationMode));
        assert!(!may_set(depth, S::StepComplete));
    }
}
