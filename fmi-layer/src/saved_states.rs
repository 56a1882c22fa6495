//! The FMU states one instance handed out, for every FMI shell. The importer holds each as an
//! opaque pointer; a pointer is taken only if it is the address of one of these (null and
//! foreign pointers are compared, never dereferenced), and the states left are freed with the
//! instance. No `unsafe`: the states are boxed here, and the pointers are only their addresses.

use std::ffi::c_void;

/// The states of type `S` an instance handed out and has not freed.
#[derive(Debug)]
pub struct SavedStates<S> {
    /// Boxed so that a state's address, the importer's pointer, stays put as the list changes.
    #[allow(clippy::vec_box)]
    states: Vec<Box<S>>,
}

impl<S> Default for SavedStates<S> {
    fn default() -> Self {
        SavedStates { states: Vec::new() }
    }
}

/// The address the importer holds for `state`.
fn address<S>(state: &S) -> *mut c_void {
    state as *const S as *mut c_void
}

impl<S> SavedStates<S> {
    /// The state at `pointer`, if this instance handed it out and has not freed it.
    pub fn get(&self, pointer: *mut c_void) -> Option<&S> {
        self.states
            .iter()
            .map(|s| &**s)
            .find(|s| address(*s) == pointer)
    }

    /// Stores `state`: over the state at `current` if that is one of these, else as a new one.
    /// Returns the pointer to hand out.
    pub fn store(&mut self, current: *mut c_void, state: S) -> *mut c_void {
        if let Some(saved) = self.states.iter_mut().find(|s| address(&***s) == current) {
            **saved = state;
            return current;
        }
        let saved = Box::new(state);
        let pointer = address(&*saved);
        self.states.push(saved);
        pointer
    }

    /// Frees the state at `pointer`; false (nothing freed) if it is not one of these.
    pub fn free(&mut self, pointer: *mut c_void) -> bool {
        match self.states.iter().position(|s| address(&**s) == pointer) {
            Some(index) => {
                self.states.swap_remove(index);
                true
            }
            None => false,
        }
    }

    /// How many are held.
    pub fn len(&self) -> usize {
        self.states.len()
    }

    /// Whether none is held.
    pub fn is_empty(&self) -> bool {
        self.states.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stored_state_is_found_overwritten_in_place_and_freed_once() {
        let mut states = SavedStates::default();
        let state = [1.0f64, 2.0];
        let pointer = states.store(std::ptr::null_mut(), state);
        assert!(states.get(pointer).is_some());
        assert_eq!(states.store(pointer, state), pointer);
        assert_eq!(states.len(), 1);
        let foreign = &state as *const [f64; 2] as *mut c_void;
        assert!(states.get(foreign).is_none());
        assert!(states.get(std::ptr::null_mut()).is_none());
        assert!(!states.free(foreign));
        assert!(states.free(pointer));
        assert!(!states.free(pointer));
        assert!(states.is_empty());
    }
}
