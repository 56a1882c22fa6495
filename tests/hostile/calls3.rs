//! Random call sequences through the FMI 3.0 C functions (the layer's, as both FMUs export
//! them) of both models, the towed system and the ship: hostile values, wrong value counts and
//! array sizes, structural parameters out of range, null and foreign pointers, states mutated
//! on the way back. And one fixed sequence of each model that `cargo xtask test` repeats under
//! valgrind.

use std::ffi::CString;
use std::ptr::{null, null_mut};

use fmi_layer::Standard;
use fmi_layer::fmi3::ffi::*;
use fmi_layer::instance::Instance;
use fmi_layer::model::Model;
use fmi_layer::variables::{Causality, ValueType};
use proptest::prelude::*;
use ship_manoeuvring::fmu::model::ShipModel;
use towsim::fmi::TowedModel;

use crate::calls::{step, strings, value};
use crate::support::{
    ERROR, FATAL, OK, WARNING, bounded, call_limit, cases, fixed_sequences,
    inject_fault_from_environment, resources,
};

/// One call an importer (or a fuzzer) can make; indices pick among the model's variables.
#[derive(Debug, Clone)]
enum Call {
    /// Configuration Mode, a structural parameter (array `k`) set to a value, and out.
    Configure(usize, u64),
    Enter(f64, Option<f64>),
    Exit,
    DoStep(f64),
    SetFloat64(usize, f64),
    SetInt32(usize, i32),
    SetString(usize, usize),
    /// A Float64 setter given a value reference of another type.
    SetWrongType(usize),
    /// Every Float64 variable and array, the values counted right.
    GetAll,
    /// Array `k` with its value count off by the given amount.
    GetArray(usize, i64),
    GetState,
    SetState(usize),
    FreeState(usize),
    Serialize(usize, Option<(usize, u8)>),
    NullArguments,
    Terminate,
    Reset,
}

/// The model's value references of `value_type`, settable ones first, then some no variable
/// has.
fn references<M: Model>(value_type: ValueType) -> Vec<u32> {
    M::VARIABLES
        .iter()
        .filter(|v| v.value_type == value_type)
        .map(|v| v.value_reference)
        .chain([0, 9999, u32::MAX])
        .collect()
}

fn call() -> impl Strategy<Value = Call> {
    let (value, step) = (value(), step());
    let points = prop_oneof![Just(0u64), Just(1), Just(u64::MAX), 2..40u64, Just(10_001)];
    prop_oneof![
        1 => (0..3usize, points).prop_map(|(k, n)| Call::Configure(k, n)),
        1 => (-1e3..1e3f64, prop::option::of(-1e3..1e3f64)).prop_map(|(t, s)| Call::Enter(t, s)),
        1 => Just(Call::Exit),
        4 => step.prop_map(Call::DoStep),
        4 => (0..64usize, value).prop_map(|(r, x)| Call::SetFloat64(r, x)),
        1 => (0..16usize, -1..5i32).prop_map(|(r, x)| Call::SetInt32(r, x)),
        1 => (0..4usize, 0..6usize).prop_map(|(r, k)| Call::SetString(r, k)),
        1 => (0..16usize).prop_map(Call::SetWrongType),
        1 => Just(Call::GetAll),
        1 => (0..3usize, -4..4i64).prop_map(|(k, d)| Call::GetArray(k, d)),
        1 => Just(Call::GetState),
        1 => (0..4usize).prop_map(Call::SetState),
        1 => (0..4usize).prop_map(Call::FreeState),
        1 => (0..4usize, prop::option::of((0..4096usize, 1u8..=255)))
            .prop_map(|(k, m)| Call::Serialize(k, m)),
        1 => Just(Call::NullArguments),
        1 => Just(Call::Terminate),
        1 => Just(Call::Reset),
    ]
}

/// An instance of model `M` driven through the FMI 3.0 C functions, with the FMU states it
/// was given.
struct Driver<M: Model> {
    instance: fmi3Instance,
    states: Vec<fmi3FMUState>,
    strings: Vec<CString>,
    model: std::marker::PhantomData<M>,
}

type Fmu<M> = Instance<M>;

impl<M: Model> Driver<M> {
    fn new() -> Driver<M> {
        inject_fault_from_environment();
        let name = CString::new("hostile3").unwrap();
        let token = CString::new(M::instantiation_token(Standard::Fmi3)).unwrap();
        let path = CString::new(format!("{}/", resources().display())).unwrap();
        let instance = fmi3InstantiateCoSimulation::<Fmu<M>>(
            name.as_ptr(),
            token.as_ptr(),
            path.as_ptr(),
            0,
            0,
            0,
            0,
            null(),
            0,
            null_mut(),
            None,
            null(),
        );
        assert!(!instance.is_null(), "fmi3InstantiateCoSimulation");
        Driver {
            instance,
            states: Vec::new(),
            strings: strings()
                .into_iter()
                .map(|s| CString::new(s).unwrap())
                .collect(),
            model: std::marker::PhantomData,
        }
    }

    /// The value reference `k` picks among those of `value_type`.
    fn pick(value_type: ValueType, k: usize) -> u32 {
        let all = references::<M>(value_type);
        all[k % all.len()]
    }

    /// The array outputs' value references with their current value counts.
    fn arrays(&self) -> Vec<(u32, usize)> {
        M::ARRAYS
            .iter()
            .map(|a| {
                let mut points = 0u64;
                let status = fmi3GetUInt64::<Fmu<M>>(
                    self.instance,
                    &a.points_value_reference,
                    1,
                    &mut points,
                    1,
                );
                assert!(status <= ERROR);
                (a.shape_value_reference, points as usize * a.columns)
            })
            .collect()
    }

    /// Makes `call`; the status.
    fn call(&mut self, call: &Call) -> fmi3Status {
        let c = self.instance;
        let status = match *call {
            Call::Configure(k, n) => {
                let entered = fmi3EnterConfigurationMode::<Fmu<M>>(c);
                let set = match M::ARRAYS.get(k) {
                    Some(a) => fmi3SetUInt64::<Fmu<M>>(c, &a.points_value_reference, 1, &n, 1),
                    None => fmi3SetUInt64::<Fmu<M>>(c, &u32::MAX, 1, &n, 1),
                };
                entered.max(set).max(fmi3ExitConfigurationMode::<Fmu<M>>(c))
            }
            Call::Enter(start, stop) => fmi3EnterInitializationMode::<Fmu<M>>(
                c,
                0,
                0.0,
                start,
                stop.is_some() as u8,
                stop.unwrap_or(0.0),
            ),
            Call::Exit => fmi3ExitInitializationMode::<Fmu<M>>(c),
            Call::DoStep(h) => {
                // The current time, as an importer keeps it (value reference 0).
                let mut t = 0.0;
                fmi3GetFloat64::<Fmu<M>>(c, &0, 1, &mut t, 1);
                let (mut event, mut terminate, mut early, mut last) = (0, 0, 0, 0.0);
                let status = fmi3DoStep::<Fmu<M>>(
                    c,
                    t,
                    h,
                    0,
                    &mut event,
                    &mut terminate,
                    &mut early,
                    &mut last,
                );
                if status <= WARNING {
                    self.check_outputs_finite();
                }
                status
            }
            Call::SetFloat64(k, x) => {
                let r = Self::pick(ValueType::Real, k);
                fmi3SetFloat64::<Fmu<M>>(c, &r, 1, &x, 1)
            }
            Call::SetInt32(k, x) => {
                let r = Self::pick(ValueType::Integer, k);
                fmi3SetInt32::<Fmu<M>>(c, &r, 1, &x, 1)
            }
            Call::SetString(k, s) => {
                let r = Self::pick(ValueType::String, k);
                let text = self.strings[s % self.strings.len()].as_ptr();
                fmi3SetString::<Fmu<M>>(c, &r, 1, &text, 1)
            }
            Call::SetWrongType(k) => {
                let r = Self::pick(ValueType::Integer, k);
                let status = fmi3SetFloat64::<Fmu<M>>(c, &r, 1, &1.0, 1);
                assert_ne!(status, OK, "a Float64 set on value reference {r} was taken");
                status
            }
            Call::GetAll => {
                let mut references: Vec<u32> = M::VARIABLES
                    .iter()
                    .filter(|v| v.value_type == ValueType::Real)
                    .map(|v| v.value_reference)
                    .collect();
                let arrays = self.arrays();
                references.extend(arrays.iter().map(|a| a.0));
                let n = references.len() - arrays.len() + arrays.iter().map(|a| a.1).sum::<usize>();
                let mut values = vec![0.0; n];
                fmi3GetFloat64::<Fmu<M>>(
                    c,
                    references.as_ptr(),
                    references.len(),
                    values.as_mut_ptr(),
                    n,
                )
            }
            Call::GetArray(k, delta) => {
                let Some(&(r, n)) = self.arrays().get(k) else {
                    return OK;
                };
                let asked = (n as i64 + delta).max(0) as usize;
                let mut values = vec![0.0; asked];
                let status = fmi3GetFloat64::<Fmu<M>>(c, &r, 1, values.as_mut_ptr(), asked);
                if delta != 0 {
                    assert_eq!(
                        status, ERROR,
                        "{asked} values of an array of {n} were given"
                    );
                }
                status
            }
            Call::GetState => {
                let mut state: fmi3FMUState = null_mut();
                let status = fmi3GetFMUState::<Fmu<M>>(c, &mut state);
                if status == OK {
                    self.states.push(state);
                }
                status
            }
            Call::SetState(k) => match self.states.get(k) {
                Some(&state) => fmi3SetFMUState::<Fmu<M>>(c, state),
                // A pointer the FMU never handed out.
                None => fmi3SetFMUState::<Fmu<M>>(c, &mut 42u64 as *mut u64 as fmi3FMUState),
            },
            Call::FreeState(k) => {
                if k < self.states.len() {
                    let mut state = self.states.swap_remove(k);
                    fmi3FreeFMUState::<Fmu<M>>(c, &mut state)
                } else {
                    let mut foreign = &mut 42u64 as *mut u64 as fmi3FMUState;
                    fmi3FreeFMUState::<Fmu<M>>(c, &mut foreign)
                }
            }
            Call::Serialize(k, mutation) => self.serialize(k, mutation),
            Call::NullArguments => {
                let r = 1u32;
                let statuses = [
                    fmi3SetFloat64::<Fmu<M>>(c, null(), 1, null(), 1),
                    fmi3GetFloat64::<Fmu<M>>(c, &r, 1, null_mut(), 1),
                    fmi3GetFMUState::<Fmu<M>>(c, null_mut()),
                    fmi3DeserializeFMUState::<Fmu<M>>(c, null(), 10, null_mut()),
                    fmi3SerializeFMUState::<Fmu<M>>(c, null_mut(), null_mut(), 0),
                    fmi3SetDebugLogging::<Fmu<M>>(c, 1, 1, null()),
                    fmi3SetUInt64::<Fmu<M>>(c, &r, 1, null(), 1),
                ];
                *statuses.iter().max().unwrap()
            }
            Call::Terminate => fmi3Terminate::<Fmu<M>>(c),
            Call::Reset => fmi3Reset::<Fmu<M>>(c),
        };
        assert!(status != FATAL, "{call:?} returned fmi3Fatal");
        assert!((OK..=ERROR).contains(&status), "{call:?} returned {status}");
        status
    }

    /// State `k` serialized, `mutation` applied (a byte flipped), and read back.
    fn serialize(&mut self, k: usize, mutation: Option<(usize, u8)>) -> fmi3Status {
        let c = self.instance;
        let Some(&state) = self.states.get(k) else {
            return fmi3SerializedFMUStateSize::<Fmu<M>>(c, null_mut(), null_mut());
        };
        let mut size = 0usize;
        let status = fmi3SerializedFMUStateSize::<Fmu<M>>(c, state, &mut size);
        if status != OK {
            return status;
        }
        let mut bytes = vec![0u8; size];
        let status = fmi3SerializeFMUState::<Fmu<M>>(c, state, bytes.as_mut_ptr(), size);
        if status != OK {
            return status;
        }
        if let Some((at, flip)) = mutation {
            bytes[at % size] ^= flip;
        }
        let mut restored: fmi3FMUState = null_mut();
        let status = fmi3DeserializeFMUState::<Fmu<M>>(c, bytes.as_ptr(), size, &mut restored);
        if mutation.is_some() {
            assert_eq!(status, ERROR, "a state with a changed byte was accepted");
        }
        if status == OK {
            self.states.push(restored);
        }
        status
    }

    fn check_outputs_finite(&mut self) {
        for v in M::VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Output && v.value_type == ValueType::Real)
        {
            let mut x = 0.0;
            let status = fmi3GetFloat64::<Fmu<M>>(self.instance, &v.value_reference, 1, &mut x, 1);
            assert!(
                status <= WARNING && x.is_finite(),
                "after an OK step {} = {x}",
                v.name
            );
        }
    }

    /// An instance with `integers` set (the towed system's mode), initialized.
    fn started(integers: &[(u32, i32)]) -> Driver<M> {
        let mut driver = Driver::new();
        for (r, x) in integers {
            fmi3SetInt32::<Fmu<M>>(driver.instance, r, 1, x, 1);
        }
        assert_eq!(driver.call(&Call::Enter(0.0, None)), OK);
        assert!(driver.call(&Call::Exit) <= WARNING, "initialized");
        driver
    }
}

impl<M: Model> Drop for Driver<M> {
    fn drop(&mut self) {
        // The states still held are left to fmi3FreeInstance, which must free them.
        fmi3FreeInstance::<Fmu<M>>(self.instance);
    }
}

/// The towed system's `mode` set to `mode`.
fn towed_mode(mode: i32) -> [(u32, i32); 1] {
    [(
        towsim::fmi::variables::VarId::Mode
            .variable()
            .value_reference,
        mode,
    )]
}

fn run<M: Model>(integers: Vec<(u32, i32)>, calls: Vec<Call>) {
    bounded("FMI 3.0 call sequence", call_limit(), move || {
        let mut driver = Driver::<M>::started(&integers);
        for call in &calls {
            driver.call(call);
        }
    });
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(16)))]

    /// Any FMI 3.0 call sequence to the towed system, in any mode: every answer within the
    /// rules (no fmi3Fatal, bounded, finite outputs after an OK step, a wrong array count and a
    /// changed serialized byte refused), and fmi3FreeInstance frees whatever is left.
    #[test]
    fn any_fmi3_call_sequence_to_the_towed_system_is_answered_within_the_rules(
        mode in 1..=3i32,
        calls in prop::collection::vec(call(), 1..50),
    ) {
        run::<TowedModel>(towed_mode(mode).to_vec(), calls);
    }

    /// The same for the ship.
    #[test]
    fn any_fmi3_call_sequence_to_the_ship_is_answered_within_the_rules(
        calls in prop::collection::vec(call(), 1..80),
    ) {
        run::<ShipModel>(Vec::new(), calls);
    }
}

/// A fixed random sequence of each model through the FMI 3.0 functions, leaving FMU states to
/// fmi3FreeInstance: valgrind (`cargo xtask test`) checks it for memory errors and leaks.
#[test]
#[ignore = "run under valgrind by cargo xtask test"]
fn valgrind_fmi3_random_sequence() {
    let mut sequence = fixed_sequences(call(), 13);
    let mut sequence = move || {
        let mut calls = sequence();
        // Keep states alive to the end.
        calls.extend([Call::GetState, Call::GetState, Call::Serialize(0, None)]);
        calls
    };
    for mode in 1..=3 {
        run::<TowedModel>(towed_mode(mode).to_vec(), sequence());
    }
    run::<ShipModel>(Vec::new(), sequence());
}

/// The serialized bytes of a state of `M` a few steps in, through the FMI 3.0 functions.
fn serialized_state<M: Model>(integers: &[(u32, i32)]) -> Vec<u8> {
    let mut driver = Driver::<M>::started(integers);
    for _ in 0..3 {
        assert!(driver.call(&Call::DoStep(0.2)) <= WARNING);
    }
    assert_eq!(driver.call(&Call::GetState), OK);
    let (c, state) = (driver.instance, driver.states[0]);
    let mut size = 0usize;
    assert_eq!(
        fmi3SerializedFMUStateSize::<Fmu<M>>(c, state, &mut size),
        OK
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        fmi3SerializeFMUState::<Fmu<M>>(c, state, bytes.as_mut_ptr(), size),
        OK
    );
    bytes
}

/// The status of `bytes` read back by an instance of `M` started with `integers` set.
fn deserialized<M: Model>(integers: &[(u32, i32)], bytes: &[u8]) -> fmi3Status {
    let driver = Driver::<M>::started(integers);
    let mut state: fmi3FMUState = null_mut();
    let c = driver.instance;
    fmi3DeserializeFMUState::<Fmu<M>>(c, bytes.as_ptr(), bytes.len(), &mut state)
}

/// A state of the other model, one of another mode and one cut short: the first and the last
/// are refused, the other mode's state is the towed system's own and is taken (it carries its
/// mode); none crashes or hangs.
#[test]
fn a_state_of_the_other_model_or_cut_short_is_refused_and_one_of_another_mode_is_taken() {
    let (fast, dynamic) = (towed_mode(1), towed_mode(3));
    let towed = serialized_state::<TowedModel>(&dynamic);
    let ship = serialized_state::<ShipModel>(&[]);
    assert_eq!(deserialized::<TowedModel>(&fast, &ship), ERROR);
    assert_eq!(deserialized::<ShipModel>(&[], &towed), ERROR);
    assert_eq!(deserialized::<TowedModel>(&fast, &towed), OK);
    for cut in [0, 20, towed.len() / 2, towed.len() - 1] {
        assert_eq!(
            deserialized::<TowedModel>(&fast, &towed[..cut]),
            ERROR,
            "{cut} bytes"
        );
    }
}
