//! Random call sequences through the FMI 2.0 C functions (the layer's, as the `fmi2*` exports
//! of both models run them, called as an importer calls them, with null and foreign pointers
//! among the arguments) to the towed system and the ship, and the runs `cargo xtask test`
//! repeats under valgrind: random sequences that leave FMU states to fmi2FreeInstance, and a
//! soak.

use std::ffi::{CString, c_char};
use std::ptr::{null, null_mut};

use fmi_layer::Standard;
use fmi_layer::fmi2::ffi as layer;
use fmi_layer::instance::Instance;
use fmi_layer::model::Model;
use fmi_layer::variables::{Causality, ValueType};
use proptest::prelude::*;
use ship_manoeuvring::fmu::model::ShipModel;
use towsim::fmi::TowedModel;
use towsim::fmi::ffi::*;

use crate::support::{
    ERROR, FATAL, OK, WARNING, bounded, call_limit, cases, fixed_sequences,
    inject_fault_from_environment, instantiate, resources, scratch, this_suite_in_a_child,
};

/// The layer's instance of model `M`, which the exported functions drive.
type Fmu<M> = Instance<M>;

/// One call an importer (or a fuzzer) can make.
#[derive(Debug, Clone)]
enum Call {
    Setup(f64),
    Enter,
    Exit,
    DoStep(f64),
    SetReal(u32, f64),
    SetInteger(u32, i32),
    SetString(u32, usize),
    GetAll,
    GetState,
    SetState(usize),
    FreeState(usize),
    Serialize(usize, Option<(usize, u8)>),
    NullArguments,
    Terminate,
    Reset,
}

/// Strings a `systemFile` or `metamodelFile` may be set to.
pub fn strings() -> Vec<String> {
    let bad = scratch().join("calls-bad.toml");
    std::fs::write(&bad, "[water]\ndensity = 1e308\n").unwrap();
    vec![
        String::new(),
        "/dev/zero".into(),
        "/nonexistent/system.toml".into(),
        bad.display().to_string(),
        "default-metamodel.json".into(),
        "relative/../../x".into(),
    ]
}

/// Model `M`'s value references of `value_type` that may be set, some no variable has after
/// them.
fn references<M: Model>(value_type: ValueType, outputs: bool) -> Vec<u32> {
    M::VARIABLES
        .iter()
        .filter(|v| v.value_type == value_type && (outputs || v.causality != Causality::Output))
        .map(|v| v.value_reference)
        .chain([0, 9999, u32::MAX])
        .collect()
}

/// A Real an importer may set: hostile ones among the ordinary.
pub fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(-1.0),
        Just(0.0),
        Just(1e308),
        0.0..200.0f64,
        -0.2..0.2f64,
    ]
}

/// A communication step size [s] an importer may ask for.
pub fn step() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.2),
        Just(1e308),
        Just(-1.0),
        Just(0.0),
        Just(5e-324),
        Just(f64::NAN),
        0.001..5.0f64,
    ]
}

fn call<M: Model>() -> impl Strategy<Value = Call> {
    let reals = references::<M>(ValueType::Real, true);
    let integers = references::<M>(ValueType::Integer, false);
    let texts = references::<M>(ValueType::String, false);
    let (value, step) = (value(), step());
    prop_oneof![
        1 => (-1e3..1e3f64).prop_map(Call::Setup),
        1 => Just(Call::Enter),
        1 => Just(Call::Exit),
        4 => step.prop_map(Call::DoStep),
        4 => (prop::sample::select(reals), value).prop_map(|(r, x)| Call::SetReal(r, x)),
        1 => (prop::sample::select(integers), -1..5i32).prop_map(|(r, x)| Call::SetInteger(r, x)),
        1 => (prop::sample::select(texts), 0..6usize).prop_map(|(r, k)| Call::SetString(r, k)),
        1 => Just(Call::GetAll),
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

/// An instance driven through the C ABI, with the FMU states it was given.
struct Driver<M: Model> {
    component: fmi2Component,
    states: Vec<fmi2FMUstate>,
    strings: Vec<CString>,
    last_step_ok: bool,
    model: std::marker::PhantomData<M>,
}

impl<M: Model> Driver<M> {
    fn new() -> Driver<M> {
        inject_fault_from_environment();
        let name = CString::new("hostile").unwrap();
        let guid = CString::new(M::instantiation_token(Standard::Fmi2)).unwrap();
        let location = CString::new(format!("file://{}/", resources().display())).unwrap();
        let callbacks = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: null_mut(),
        };
        let component = layer::instantiate::<Fmu<M>>(
            name.as_ptr(),
            1,
            guid.as_ptr(),
            location.as_ptr(),
            &callbacks,
            0,
            0,
        );
        assert!(!component.is_null(), "fmi2Instantiate");
        Driver {
            component,
            states: Vec::new(),
            strings: strings()
                .into_iter()
                .map(|s| CString::new(s).unwrap())
                .collect(),
            last_step_ok: false,
            model: std::marker::PhantomData,
        }
    }

    /// Makes `call`; the status.
    fn call(&mut self, call: &Call) -> fmi2Status {
        let c = self.component;
        let status = match *call {
            Call::Setup(start) => layer::setup_experiment::<Fmu<M>>(c, 0, 0.0, start, 0, 0.0),
            Call::Enter => layer::enter_initialization_mode::<Fmu<M>>(c),
            Call::Exit => layer::exit_initialization_mode::<Fmu<M>>(c),
            Call::DoStep(h) => {
                let mut t = 0.0;
                // The current time, as an importer keeps it.
                layer::get_real_status::<Fmu<M>>(c, 2, &mut t);
                let status = layer::do_step::<Fmu<M>>(c, t, h, 0);
                self.last_step_ok = status <= WARNING;
                if self.last_step_ok {
                    self.check_outputs_finite();
                }
                status
            }
            Call::SetReal(r, x) => layer::set_real::<Fmu<M>>(c, &r, 1, &x),
            Call::SetInteger(r, x) => layer::set_integer::<Fmu<M>>(c, &r, 1, &x),
            Call::SetString(r, k) => {
                let text = self.strings[k % self.strings.len()].as_ptr();
                layer::set_string::<Fmu<M>>(c, &r, 1, &text)
            }
            Call::GetAll => {
                let refs = references::<M>(ValueType::Real, true);
                let mut values = vec![0.0; refs.len()];
                let mut worst = OK;
                for (r, v) in refs.iter().zip(values.iter_mut()) {
                    worst = worst.max(layer::get_real::<Fmu<M>>(c, r, 1, v));
                }
                worst
            }
            Call::GetState => {
                let mut state: fmi2FMUstate = null_mut();
                let status = layer::get_fmu_state::<Fmu<M>>(c, &mut state);
                if status == OK {
                    self.states.push(state);
                }
                status
            }
            Call::SetState(k) => match self.states.get(k) {
                Some(&state) => layer::set_fmu_state::<Fmu<M>>(c, state),
                // A pointer the FMU never handed out.
                None => layer::set_fmu_state::<Fmu<M>>(c, &mut 42u64 as *mut u64 as fmi2FMUstate),
            },
            Call::FreeState(k) => {
                if k < self.states.len() {
                    let mut state = self.states.swap_remove(k);
                    layer::free_fmu_state::<Fmu<M>>(c, &mut state)
                } else {
                    let mut foreign = &mut 42u64 as *mut u64 as fmi2FMUstate;
                    layer::free_fmu_state::<Fmu<M>>(c, &mut foreign)
                }
            }
            Call::Serialize(k, mutation) => {
                let Some(&state) = self.states.get(k) else {
                    return layer::serialized_fmu_state_size::<Fmu<M>>(c, null_mut(), null_mut());
                };
                let mut size = 0usize;
                let status = layer::serialized_fmu_state_size::<Fmu<M>>(c, state, &mut size);
                if status != OK {
                    return status;
                }
                let mut bytes = vec![0 as c_char; size];
                let status =
                    layer::serialize_fmu_state::<Fmu<M>>(c, state, bytes.as_mut_ptr(), size);
                if status != OK {
                    return status;
                }
                if let Some((at, flip)) = mutation {
                    let at = at % size;
                    bytes[at] = (bytes[at] as u8 ^ flip) as c_char;
                }
                let mut restored: fmi2FMUstate = null_mut();
                let status =
                    layer::de_serialize_fmu_state::<Fmu<M>>(c, bytes.as_ptr(), size, &mut restored);
                if mutation.is_some() {
                    assert_eq!(status, ERROR, "a state with a changed byte was accepted");
                }
                if status == OK {
                    self.states.push(restored);
                }
                status
            }
            Call::NullArguments => {
                let r = 0u32;
                let statuses = [
                    layer::set_real::<Fmu<M>>(c, null(), 1, null()),
                    layer::get_real::<Fmu<M>>(c, &r, 1, null_mut()),
                    layer::get_fmu_state::<Fmu<M>>(c, null_mut()),
                    layer::de_serialize_fmu_state::<Fmu<M>>(c, null(), 10, null_mut()),
                    layer::serialize_fmu_state::<Fmu<M>>(c, null_mut(), null_mut(), 0),
                    layer::set_debug_logging::<Fmu<M>>(c, 1, 1, null()),
                ];
                *statuses.iter().max().unwrap()
            }
            Call::Terminate => layer::terminate::<Fmu<M>>(c),
            Call::Reset => layer::reset::<Fmu<M>>(c),
        };
        assert!(status != FATAL, "{call:?} returned fmi2Fatal");
        assert!((OK..=ERROR).contains(&status), "{call:?} returned {status}");
        status
    }

    fn check_outputs_finite(&mut self) {
        for v in M::VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Output && v.value_type == ValueType::Real)
        {
            let mut x = 0.0;
            let status = layer::get_real::<Fmu<M>>(self.component, &v.value_reference, 1, &mut x);
            assert!(
                status <= WARNING && x.is_finite(),
                "after an OK step {} = {x}",
                v.name
            );
        }
    }
}

impl<M: Model> Drop for Driver<M> {
    fn drop(&mut self) {
        // The states still held are left to fmi2FreeInstance, which must free them.
        layer::free_instance::<Fmu<M>>(self.component);
    }
}

/// A sequence that reaches the interesting states often: a setup, an initialization in a
/// mode, then the random calls.
fn sequence(length: usize) -> impl Strategy<Value = (i32, Vec<Call>)> {
    (
        1..=3i32,
        prop::collection::vec(call::<TowedModel>(), 1..length),
    )
}

/// `calls` to an instance of `M` started with `integers` set (the towed system's mode).
fn run_model<M: Model>(integers: Vec<(u32, i32)>, calls: Vec<Call>) {
    bounded("call sequence", call_limit(), move || {
        let mut driver = Driver::<M>::started(&integers);
        for call in &calls {
            driver.call(call);
        }
    });
}

/// `calls` to the towed system started in `mode`.
fn run(mode: i32, calls: Vec<Call>) {
    run_model::<TowedModel>(vec![(towed_mode_reference(), mode)], calls);
}

fn towed_mode_reference() -> u32 {
    towsim::fmi::variables::VarId::Mode
        .variable()
        .value_reference
}

impl<M: Model> Driver<M> {
    /// An instance set up with `integers` set, and initialized.
    fn started(integers: &[(u32, i32)]) -> Driver<M> {
        let mut driver = Driver::new();
        driver.call(&Call::Setup(0.0));
        for (r, x) in integers {
            driver.call(&Call::SetInteger(*r, *x));
        }
        driver.call(&Call::Enter);
        driver.call(&Call::Exit);
        driver
    }
}

/// The node-step bound (docs/interface.md Sec. 6): a dynamic-mode step of 1e6 s, which the
/// time-domain model would take some 1e7 implicit steps for, is refused at once naming the
/// step and the longest one call computes; a 1e308 s step once ran without end.
#[test]
fn a_dynamic_step_beyond_the_node_step_bound_is_refused_in_bounded_time() {
    let messages = bounded("a 1e6 s step", call_limit(), || {
        let mode = towsim::fmi::variables::MODE_DYNAMIC;
        let mut driver = Driver::<TowedModel>::started(&[(towed_mode_reference(), mode)]);
        let status = driver.call(&Call::DoStep(1e6));
        let after = driver.call(&Call::DoStep(0.2));
        (status, after)
    });
    assert_eq!(
        messages,
        (ERROR, ERROR),
        "refused, and the instance in the error state"
    );
}

/// The guard shown able to fail: with the node-step bound taken out (the test-only fault
/// `no-node-step-limit`), the test above no longer answers and the suite's watchdog says so.
#[test]
fn without_the_node_step_bound_the_watchdog_reports_a_hang() {
    let (passed, stdout, _) = this_suite_in_a_child(
        &[
            "--exact",
            "calls::a_dynamic_step_beyond_the_node_step_bound_is_refused_in_bounded_time",
        ],
        &[
            ("TOWSIM_FAULT_INJECTION", "no-node-step-limit"),
            ("TOWSIM_HOSTILE_CALL_LIMIT", "3"),
        ],
    );
    assert!(
        !passed,
        "the bound's test passed without the bound:\n{stdout}"
    );
    assert!(
        stdout.contains("a 1e6 s step: no answer after 3 s: a hang"),
        "{stdout}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(24)))]

    /// Any sequence of calls, legal or not, with hostile arguments: every answer within the
    /// rules (no fmi2Fatal, bounded, finite outputs after an OK step, a changed serialized
    /// byte refused), and fmi2FreeInstance frees whatever is left.
    #[test]
    fn any_call_sequence_is_answered_within_the_rules((mode, calls) in sequence(60)) {
        run(mode, calls);
    }

    /// The same for the ship.
    #[test]
    fn any_call_sequence_to_the_ship_is_answered_within_the_rules(
        calls in prop::collection::vec(call::<ShipModel>(), 1..80),
    ) {
        run_model::<ShipModel>(Vec::new(), calls);
    }
}

/// A fixed random sequence, leaving FMU states to fmi2FreeInstance: valgrind (`cargo xtask
/// test`) checks it for memory errors and leaks.
#[test]
#[ignore = "run under valgrind by cargo xtask test"]
fn valgrind_random_sequence() {
    // Keep states alive to the end.
    let keep = [Call::GetState, Call::GetState, Call::Serialize(0, None)];
    let mut sequence = fixed_sequences(call::<TowedModel>(), 11);
    for mode in 1..=3 {
        run(mode, [sequence(), keep.to_vec()].concat());
    }
    let mut sequence = fixed_sequences(call::<ShipModel>(), 12);
    run_model::<ShipModel>(Vec::new(), [sequence(), keep.to_vec()].concat());
}

/// FMU states, taken and read back, left to fmi2FreeInstance: valgrind (`cargo xtask test`)
/// checks that it frees them, and that with the test-only fault `keep-states` it reports the
/// leak.
#[test]
#[ignore = "run under valgrind by cargo xtask test"]
fn valgrind_states_left_to_free_instance() {
    run(
        towsim::fmi::variables::MODE_FAST,
        vec![
            Call::DoStep(0.2),
            Call::GetState,
            Call::GetState,
            Call::Serialize(0, None),
        ],
    );
}

/// A soak of fast-mode steps and a shorter one of accurate and dynamic steps, for valgrind.
#[test]
#[ignore = "run under valgrind by cargo xtask test"]
fn valgrind_soak() {
    let steps: usize = std::env::var("TOWSIM_VALGRIND_STEPS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(10_000);
    let heading = towsim::fmi::variables::VarId::ShipHeading.variable();
    for (mode, n) in [(1, steps), (2, steps / 100), (3, steps / 1000)] {
        let mut calls = Vec::new();
        for k in 0..n {
            // A slow weave: turns in and out, both ways.
            let psi = 0.3 * (k as f64 * 0.2 / 60.0).sin();
            calls.push(Call::SetReal(heading.value_reference, psi));
            calls.push(Call::DoStep(0.2));
            if k % 500 == 0 {
                calls.extend([Call::GetState, Call::Serialize(0, None), Call::FreeState(0)]);
            }
        }
        run(mode, calls);
    }
}

/// What the logger below received: (status, message).
static LOGGED: std::sync::Mutex<Vec<(fmi2Status, String)>> = std::sync::Mutex::new(Vec::new());

/// Keeps the FMU's messages. FMI's logger is variadic; the FMU calls it with the format "%s"
/// and the text as the one argument after it, which the x86-64 calling conventions pass where a
/// sixth parameter would be (stable Rust cannot define a variadic function).
unsafe extern "C" fn keep_message(
    _environment: fmi2ComponentEnvironment,
    _instance: fmi2String,
    status: fmi2Status,
    _category: fmi2String,
    _format: fmi2String,
    text: fmi2String,
) {
    // SAFETY: the FMU passes a NUL-terminated string valid during the call.
    let text = unsafe { std::ffi::CStr::from_ptr(text) };
    LOGGED
        .lock()
        .unwrap()
        .push((status, text.to_string_lossy().into_owned()));
}

/// A panic inside a call (the test-only fault `panic-in-do-step`) becomes fmi2Fatal with its
/// message, and where it happened, through the logger only: the process's standard error stays
/// empty ([`nothing_reaches_standard_error_on_any_error_path`] runs this in a child and checks).
#[test]
#[ignore = "run in a child process with the fault panic-in-do-step"]
fn a_panic_inside_a_call_reaches_the_logger_only() {
    inject_fault_from_environment();
    assert!(
        towsim::fault_injection::injected(towsim::fault_injection::Fault::PanicInDoStep),
        "run with TOWSIM_FAULT_INJECTION=panic-in-do-step"
    );
    let logger = keep_message
        as unsafe extern "C" fn(
            fmi2ComponentEnvironment,
            fmi2String,
            fmi2Status,
            fmi2String,
            fmi2String,
            fmi2String,
        );
    // SAFETY: one function pointer for another of the same calling convention, called as
    // the comment of `keep_message` says.
    let logger: fmi2CallbackLogger = unsafe { std::mem::transmute(logger) };
    let c = instantiate("panicking", Some(logger));
    assert_eq!(fmi2EnterInitializationMode(c), OK);
    assert_eq!(fmi2ExitInitializationMode(c), OK);
    assert_eq!(fmi2DoStep(c, 0.0, 0.2, 0), FATAL);
    assert_eq!(fmi2DoStep(c, 0.0, 0.2, 0), FATAL, "fmi2Fatal for good");
    fmi2FreeInstance(c);
    let logged = LOGGED.lock().unwrap();
    assert!(
        logged.iter().any(|(status, message)| *status == FATAL
            && message.contains("fmi2DoStep: internal error (panic: ")
            && message.contains(" at src/")),
        "{logged:?}"
    );
}

/// The library writes nothing to the host's standard error on any path the suite knows: every
/// regression case, property and random sequence of the suite run in a child process with its
/// output uncaptured, then a panic inside a call; the child's standard error stays empty.
#[test]
fn nothing_reaches_standard_error_on_any_error_path() {
    const ERROR_PATHS: [&str; 18] = [
        "calls::any_call_sequence_is_answered_within_the_rules",
        "calls::any_call_sequence_to_the_ship_is_answered_within_the_rules",
        "calls3::any_fmi3_call_sequence_to_the_towed_system_is_answered_within_the_rules",
        "calls3::any_fmi3_call_sequence_to_the_ship_is_answered_within_the_rules",
        "calls3::valgrind_fmi3_random_sequence",
        "calls::valgrind_random_sequence",
        "calls::valgrind_states_left_to_free_instance",
        "calls::a_dynamic_step_beyond_the_node_step_bound_is_refused_in_bounded_time",
        "system_files::values_that_once_aborted_or_hung_are_refused_naming_key_value_and_range",
        "system_files::a_device_a_directory_and_an_oversized_file_are_refused_before_they_are_read",
        "system_files::deep_nesting_and_too_many_lines_are_refused_with_a_message",
        "system_files::any_mutated_system_value_is_answered_in_bounded_time",
        "metamodel_files::values_that_once_gave_non_finite_outputs_are_refused_naming_key_and_range",
        "metamodel_files::an_oversized_metamodel_file_is_refused_before_it_is_read",
        "metamodel_files::any_mutated_metamodel_value_is_answered_in_bounded_time",
        "states::a_changed_last_byte_of_a_dynamic_state_is_refused_and_never_run",
        "states::a_forged_state_with_a_value_set_real_would_refuse_is_refused",
        "states::any_mutated_state_is_refused_or_runs_within_the_rules",
    ];
    let uncaptured = ["--include-ignored", "--exact", "--nocapture"];
    /// (arguments, environment, tests that must pass) of each child run.
    type Run<'a> = (Vec<&'a str>, &'a [(&'a str, &'a str)], usize);
    let runs: [Run; 2] = [
        (
            uncaptured.iter().chain(&ERROR_PATHS).copied().collect(),
            &[],
            ERROR_PATHS.len(),
        ),
        (
            [
                &uncaptured[..],
                &["calls::a_panic_inside_a_call_reaches_the_logger_only"],
            ]
            .concat(),
            &[("TOWSIM_FAULT_INJECTION", "panic-in-do-step")],
            1,
        ),
    ];
    for (args, environment, tests) in runs {
        let (passed, stdout, stderr) = this_suite_in_a_child(&args, environment);
        assert!(passed, "{environment:?}:\n{stdout}\n{stderr}");
        assert!(
            stdout.contains(&format!("test result: ok. {tests} passed")),
            "{stdout}"
        );
        assert_eq!(
            stderr, "",
            "the library wrote to standard error ({environment:?})"
        );
    }
}
