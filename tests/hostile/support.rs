//! What every hostile-input test needs: an instance driven through the FMI layer's safe
//! interface with its messages kept, a watchdog that turns a hang into a failure, and the
//! checks every answer must pass (no panic, no hang, nothing non-finite reported as OK).

use std::path::PathBuf;
use std::sync::{Arc, Mutex, mpsc};
use std::time::{Duration, Instant};

use fmi_layer::fmi2::state_machine::Call;
use fmi_layer::fmu::CallingSequence;
use towsim::fmi::Status;
use towsim::fmi::variables::{Causality, ValueType};
use towsim::fmi::variables::{MODE_ACCURATE, MODE_DYNAMIC, MODE_FAST, VARIABLES, VarId};
use towsim::fmi::{Fmi2Model, Instance, LogSink, Standard};

/// The statuses the C functions return, the same codes in FMI 2.0 and 3.0.
pub const OK: std::ffi::c_int = 0;
pub const WARNING: std::ffi::c_int = 1;
pub const ERROR: std::ffi::c_int = 3;
pub const FATAL: std::ffi::c_int = 4;

/// The modes, by their `mode` values.
pub const MODES: [i32; 3] = [MODE_FAST, MODE_ACCURATE, MODE_DYNAMIC];

/// Longest any one FMI call may take here [s]: far above a correct call's cost (the slowest,
/// a dynamic-mode start at low speed, takes about 2 s in an optimised build), far below a hang.
/// `TOWSIM_HOSTILE_CALL_LIMIT` [s] shortens it for the test that shows the watchdog fail.
pub fn call_limit() -> Duration {
    std::env::var("TOWSIM_HOSTILE_CALL_LIMIT")
        .ok()
        .and_then(|v| v.parse().ok())
        .map_or(Duration::from_secs(60), Duration::from_secs_f64)
}

/// Switches on the fault `TOWSIM_FAULT_INJECTION` names, if any (`src/fault_injection.rs`):
/// the tests that show a guard fail run this suite in a child process with it set.
pub fn inject_fault_from_environment() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        if let Ok(name) = std::env::var("TOWSIM_FAULT_INJECTION") {
            let fault = towsim::fault_injection::Fault::from_name(&name)
                .unwrap_or_else(|| panic!("TOWSIM_FAULT_INJECTION={name}: no such fault"));
            towsim::fault_injection::inject(Some(fault));
        }
    });
}

/// This test binary run again in a child process, with `args` and `environment`; whether it
/// succeeded, and its standard output and error.
pub fn this_suite_in_a_child(
    args: &[&str],
    environment: &[(&str, &str)],
) -> (bool, String, String) {
    let output = std::process::Command::new(std::env::current_exe().expect("this test binary"))
        .args(args)
        .envs(environment.iter().copied())
        .output()
        .expect("run the suite in a child process");
    (
        output.status.success(),
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// How many cases a property test runs: `TOWSIM_HOSTILE_CASES` (the long campaign of
/// `cargo xtask hostile --long` sets it), else `default`.
pub fn cases(default: u32) -> u32 {
    std::env::var("TOWSIM_HOSTILE_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// Runs `work` on its own thread and fails if it takes longer than `limit` (a hang), or
/// panics (which the FMU's C layer would turn into fmi2Fatal).
pub fn bounded<T: Send + 'static>(
    what: &str,
    limit: Duration,
    work: impl FnOnce() -> T + Send + 'static,
) -> T {
    let (send, receive) = mpsc::channel();
    let started = Instant::now();
    std::thread::spawn(move || {
        let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(work));
        let _ = send.send(result);
    });
    match receive.recv_timeout(limit) {
        Ok(Ok(value)) => value,
        Ok(Err(payload)) => {
            let message = payload
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            panic!("{what}: panicked (fmi2Fatal through the C layer): {message}")
        }
        Err(_) => panic!(
            "{what}: no answer after {:.0} s: a hang",
            started.elapsed().as_secs_f64()
        ),
    }
}

/// A maker of fixed random sequences for the valgrind runs: each call gives
/// `TOWSIM_VALGRIND_CALLS` (default 120) values of `strategy`, from seed `seed`, so that every
/// run sees the same sequences.
pub fn fixed_sequences<S: proptest::strategy::Strategy>(
    strategy: S,
    seed: u8,
) -> impl FnMut() -> Vec<S::Value> {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]),
    );
    let count: usize = std::env::var("TOWSIM_VALGRIND_CALLS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(120);
    move || {
        (0..count)
            .map(|_| strategy.new_tree(&mut runner).unwrap().current())
            .collect()
    }
}

/// A Co-Simulation instance through the C ABI, named `name`, on the source tree's resources,
/// with `logger` (the callbacks are copied out by fmi2Instantiate).
pub fn instantiate(
    name: &str,
    logger: Option<towsim::fmi::ffi::fmi2CallbackLogger>,
) -> towsim::fmi::ffi::fmi2Component {
    use std::ffi::CString;
    let name = CString::new(name).unwrap();
    let guid = CString::new(towsim::fmi::model_description::guid()).unwrap();
    let location = CString::new(format!("file://{}/", resources().display())).unwrap();
    let callbacks = towsim::fmi::ffi::fmi2CallbackFunctions {
        logger,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let component = towsim::fmi::ffi::fmi2Instantiate(
        name.as_ptr(),
        1,
        guid.as_ptr(),
        location.as_ptr(),
        &callbacks,
        0,
        0,
    );
    assert!(!component.is_null(), "fmi2Instantiate");
    component
}

/// The FMU's resources in the source tree (the shipped metamodel).
pub fn resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu-build/resources")
}

/// A scratch directory for this test process.
pub fn scratch() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("towsim-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    dir
}

/// An instance with its log.
pub struct Probe {
    pub instance: Instance,
    pub messages: Arc<Mutex<Vec<(Status, String)>>>,
}

impl Probe {
    pub fn new(_name: &str) -> Probe {
        inject_fault_from_environment();
        let messages: Arc<Mutex<Vec<(Status, String)>>> = Arc::default();
        let sink = messages.clone();
        let logger: LogSink = Box::new(move |status, _category, message| {
            sink.lock().unwrap().push((status, message.to_string()));
        });
        Probe {
            instance: Instance::new(Standard::Fmi2, Some(resources()), Some(logger), false),
            messages,
        }
    }

    pub fn last_message(&self) -> String {
        self.messages
            .lock()
            .unwrap()
            .last()
            .map(|m| m.1.clone())
            .unwrap_or_default()
    }

    pub fn set_real(&mut self, id: VarId, x: f64) -> Status {
        self.instance.set_real(id.variable().value_reference, x)
    }

    pub fn set_integer(&mut self, id: VarId, x: i32) -> Status {
        self.instance.set_integer(id.variable().value_reference, x)
    }

    pub fn set_string(&mut self, id: VarId, x: &str) -> Status {
        self.instance.set_string(id.variable().value_reference, x)
    }

    /// Setup, parameters by `configure`, and the initialization; the status of
    /// fmi2ExitInitializationMode.
    pub fn initialize(&mut self, mode: i32, configure: impl FnOnce(&mut Probe)) -> Status {
        assert_eq!(self.instance.setup_experiment(0.0, None), Status::Ok);
        assert_eq!(self.set_integer(VarId::Mode, mode), Status::Ok);
        configure(self);
        assert_eq!(self.instance.enter_initialization_mode(), Status::Ok);
        let status = self.instance.exit_initialization_mode();
        CallingSequence::<Call>::after_call(&mut self.instance, status);
        self.check_answer("fmi2ExitInitializationMode", status);
        status
    }

    /// One fmi2DoStep from the instance's time, checked.
    pub fn step(&mut self, h: f64) -> Status {
        let t = self.instance.time();
        let status = self.instance.do_step(t, h);
        CallingSequence::<Call>::after_call(&mut self.instance, status);
        self.check_answer("fmi2DoStep", status);
        status
    }

    /// What every answer must be: never fmi2Fatal; an error says why; OK or Warning only with
    /// every Real output finite.
    pub fn check_answer(&mut self, call: &str, status: Status) {
        assert!(
            status != Status::Fatal,
            "{call}: fmi2Fatal: {}",
            self.last_message()
        );
        if status >= Status::Error {
            assert!(
                !self.last_message().is_empty(),
                "{call} returned {status:?} without a message"
            );
            return;
        }
        for v in VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Output && v.value_type == ValueType::Real)
        {
            let x = self
                .instance
                .get_real(v.value_reference)
                .expect("a Real output");
            assert!(
                x.is_finite(),
                "{call} returned {status:?} with {} = {x}",
                v.name
            );
        }
    }
}
