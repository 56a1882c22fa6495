//! The FMU states one towed-system instance handed out, for both shells: the generic layer's
//! registry ([`fmi_layer::saved_states`]) of [`ModelState`]s.

use super::fmu_state::ModelState;

/// The states an instance handed out and has not freed.
pub type SavedStates = fmi_layer::saved_states::SavedStates<ModelState>;
