//! A loader of the FMU's shared library over the FMI 2.0 C ABI alone (no modelDescription
//! parser, no importer crate), so that the same code runs natively against the linux64 binary
//! and, built for Windows, against the win64 DLL under Wine: the tests compare what the two
//! give for one maneuver in every mode.
//!
//! The value references are the FMU's released ones (fixed for good, see
//! `src/fmi/variables.rs`).

use std::ffi::{CStr, CString, c_char, c_int, c_uint, c_void};
use std::path::Path;

use libloading::Library;

/// `mode` codes (docs/interface.md Sec. 2.2).
pub const MODES: [(i32, &str); 3] = [(1, "fast"), (2, "accurate"), (3, "dynamic")];

const MODE: c_uint = 1;
const SHIP_SPEED: c_uint = 100;
const SHIP_HEADING: c_uint = 101;
const CABLE_PAYED_OUT: c_uint = 103;
/// The Real outputs, headingDifference (200) to cable.towpointTension (211).
pub const OUTPUTS: [(c_uint, &str); 12] = [
    (200, "headingDifference"),
    (201, "headingDifferenceSymmetric"),
    (202, "body.heading"),
    (203, "turnRate"),
    (204, "body.depth"),
    (205, "body.trail"),
    (206, "body.crossTrail"),
    (207, "body.roll"),
    (208, "body.pitch"),
    (209, "body.yaw"),
    (210, "body.speed"),
    (211, "cable.towpointTension"),
];

/// The communication step [s].
pub const STEP: f64 = 0.2;
/// 15 kn and 520 ft payed out, the paper's trial condition [m/s, m].
const SPEED: f64 = 15.0 * 1852.0 / 3600.0;
const CABLE: f64 = 520.0 * 0.3048;

/// What the ship does: (duration [s], turn rate [deg/s]) legs from heading 0, steered by
/// `ship.heading` (the default turn-rate source), at one speed with one cable payed out.
#[derive(Debug, Clone, PartialEq)]
pub struct Maneuver {
    pub legs: Vec<(f64, f64)>,
    /// Ship speed [m/s].
    pub speed: f64,
    /// Cable payed out [m].
    pub cable: f64,
}

impl Maneuver {
    /// The paper's trial condition: straight, a starboard turn, a reversal to port, straight
    /// again (150 s).
    pub fn trial() -> Maneuver {
        Maneuver {
            legs: vec![(20.0, 0.0), (60.0, 1.0), (40.0, -0.5), (30.0, 0.0)],
            speed: SPEED,
            cable: CABLE,
        }
    }

    /// The `k`-th of a family of maneuvers that differ in speed (10 to 17 kn), cable (400 to
    /// 540 ft), turn rates and leg lengths, so that parallel instances each fly their own.
    pub fn numbered(k: usize) -> Maneuver {
        let x = k as f64;
        let sign = if k.is_multiple_of(2) { 1.0 } else { -1.0 };
        Maneuver {
            legs: vec![
                (10.0 + 2.0 * x, 0.0),
                (30.0 + 3.0 * x, sign * (0.3 + 0.1 * x)),
                (20.0, -sign * 0.25),
                (20.0 - x, 0.0),
            ],
            speed: (10.0 + x) * 1852.0 / 3600.0,
            cable: (400.0 + 20.0 * x) * 0.3048,
        }
    }

    /// Heading [rad] `time` [s] into the maneuver.
    pub fn heading(&self, time: f64) -> f64 {
        let (mut start, mut heading) = (0.0, 0.0);
        for &(duration, rate) in &self.legs {
            let in_leg = (time - start).clamp(0.0, duration);
            heading += rate.to_radians() * in_leg;
            start += duration;
        }
        heading
    }

    /// Communication steps of the whole maneuver.
    pub fn steps(&self) -> usize {
        let duration: f64 = self.legs.iter().map(|leg| leg.0).sum();
        (duration / STEP).round() as usize
    }
}

type Component = *mut c_void;
type Status = c_int;
type Logger = unsafe extern "C" fn(
    *mut c_void,
    *const c_char,
    Status,
    *const c_char,
    *const c_char,
    *const c_char,
);

/// `fmi2CallbackFunctions`.
#[repr(C)]
struct Callbacks {
    logger: Option<Logger>,
    allocate_memory: *const c_void,
    free_memory: *const c_void,
    step_finished: *const c_void,
    component_environment: *mut c_void,
}

/// Writes the FMU's messages to standard output as lines starting with `log ` (standard error
/// is kept for what the FMU itself might write there, which nothing should). FMI's logger is
/// variadic (printf-style); the FMU always logs with the format "%s" and the text as the one
/// argument after it, which both x86-64 calling conventions (System V and Windows) pass where a
/// sixth parameter would be.
unsafe extern "C" fn logger(
    _environment: *mut c_void,
    instance: *const c_char,
    status: Status,
    category: *const c_char,
    _format: *const c_char,
    text: *const c_char,
) {
    let show = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: the FMU passes NUL-terminated strings valid during the call.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let line = format!(
        "{LOG_PREFIX}[{}] status {status} {}: {}",
        show(instance),
        show(category),
        show(text)
    )
    .replace('\n', " ");
    println!("{line}");
}

/// How the loader's lines of the FMU's log messages start.
pub const LOG_PREFIX: &str = "log ";

type Instantiate = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const Callbacks,
    c_int,
    c_int,
) -> Component;
type Setup = unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status;
type Call = unsafe extern "C" fn(Component) -> Status;
type SetReal = unsafe extern "C" fn(Component, *const c_uint, usize, *const f64) -> Status;
type SetInteger = unsafe extern "C" fn(Component, *const c_uint, usize, *const c_int) -> Status;
type SetBoolean = SetInteger;
type SetString =
    unsafe extern "C" fn(Component, *const c_uint, usize, *const *const c_char) -> Status;
type GetReal = unsafe extern "C" fn(Component, *const c_uint, usize, *mut f64) -> Status;
type DoStep = unsafe extern "C" fn(Component, f64, f64, c_int) -> Status;
type Free = unsafe extern "C" fn(Component);
type GetState = unsafe extern "C" fn(Component, *mut *mut c_void) -> Status;
type SetState = unsafe extern "C" fn(Component, *mut c_void) -> Status;
type FreeState = unsafe extern "C" fn(Component, *mut *mut c_void) -> Status;
type StateSize = unsafe extern "C" fn(Component, *mut c_void, *mut usize) -> Status;
type Serialize = unsafe extern "C" fn(Component, *mut c_void, *mut c_char, usize) -> Status;
type Deserialize =
    unsafe extern "C" fn(Component, *const c_char, usize, *mut *mut c_void) -> Status;

/// The FMI 2.0 functions the loader calls, looked up once.
#[derive(Clone, Copy)]
struct Functions {
    instantiate: Instantiate,
    setup: Setup,
    enter: Call,
    exit: Call,
    terminate: Call,
    set_real: SetReal,
    set_integer: SetInteger,
    set_boolean: SetBoolean,
    set_string: SetString,
    get_real: GetReal,
    do_step: DoStep,
    free: Free,
    get_state: GetState,
    set_state: SetState,
    free_state: FreeState,
    state_size: StateSize,
    serialize: Serialize,
    deserialize: Deserialize,
}

/// The FMU's library, loaded.
pub struct Binary {
    /// Kept loaded while the function pointers are used.
    _library: Library,
    functions: Functions,
}

/// Looks up `name` in `library` as a `T`.
fn function<T: Copy>(library: &Library, name: &str) -> Result<T, String> {
    // SAFETY: each `T` of [`Functions`] is the FMI 2.0 signature of the function named; the
    // pointer is only used while the library stays loaded (it lives in the same `Binary`).
    unsafe { library.get::<T>(name.as_bytes()) }
        .map(|symbol| *symbol)
        .map_err(|e| format!("{name}: {e}"))
}

impl Binary {
    /// Loads the shared library at `path`.
    pub fn load(path: &Path) -> Result<Binary, String> {
        // SAFETY: loading runs the library's initialisers; the FMU's are Rust's own.
        let library = unsafe { Library::new(path) }
            .map_err(|e| format!("cannot load {}: {e}", path.display()))?;
        let functions = Functions {
            instantiate: function(&library, "fmi2Instantiate")?,
            setup: function(&library, "fmi2SetupExperiment")?,
            enter: function(&library, "fmi2EnterInitializationMode")?,
            exit: function(&library, "fmi2ExitInitializationMode")?,
            terminate: function(&library, "fmi2Terminate")?,
            set_real: function(&library, "fmi2SetReal")?,
            set_integer: function(&library, "fmi2SetInteger")?,
            set_boolean: function(&library, "fmi2SetBoolean")?,
            set_string: function(&library, "fmi2SetString")?,
            get_real: function(&library, "fmi2GetReal")?,
            do_step: function(&library, "fmi2DoStep")?,
            free: function(&library, "fmi2FreeInstance")?,
            get_state: function(&library, "fmi2GetFMUstate")?,
            set_state: function(&library, "fmi2SetFMUstate")?,
            free_state: function(&library, "fmi2FreeFMUstate")?,
            state_size: function(&library, "fmi2SerializedFMUstateSize")?,
            serialize: function(&library, "fmi2SerializeFMUstate")?,
            deserialize: function(&library, "fmi2DeSerializeFMUstate")?,
        };
        Ok(Binary {
            _library: library,
            functions,
        })
    }

    /// Instantiates the FMU as a Co-Simulation slave named `name` (debug logging off), set up to
    /// start at time 0 with no stop time.
    pub fn instantiate(
        &self,
        name: &str,
        resource_location: &str,
        guid: &str,
    ) -> Result<Instance<'_>, String> {
        let name = CString::new(name).map_err(|e| e.to_string())?;
        let guid = CString::new(guid).map_err(|e| e.to_string())?;
        let resources = CString::new(resource_location).map_err(|e| e.to_string())?;
        let callbacks = Box::new(Callbacks {
            logger: Some(logger),
            allocate_memory: std::ptr::null(),
            free_memory: std::ptr::null(),
            step_finished: std::ptr::null(),
            component_environment: std::ptr::null_mut(),
        });
        // SAFETY: valid NUL-terminated strings; the callbacks are boxed and kept by the
        // instance, so they outlive the component.
        let component = unsafe {
            (self.functions.instantiate)(
                name.as_ptr(),
                1,
                guid.as_ptr(),
                resources.as_ptr(),
                &*callbacks,
                0,
                0,
            )
        };
        if component.is_null() {
            return Err(format!("fmi2Instantiate({name:?}) failed"));
        }
        let instance = Instance {
            functions: self.functions,
            component,
            _callbacks: callbacks,
            _binary: std::marker::PhantomData,
        };
        // SAFETY: a live component.
        check("fmi2SetupExperiment", unsafe {
            (instance.functions.setup)(component, 0, 0.0, 0.0, 0, 0.0)
        })?;
        Ok(instance)
    }

    /// Flies `maneuver` in `mode`; returns the Real outputs after every step.
    pub fn fly(
        &self,
        resource_location: &str,
        guid: &str,
        mode: i32,
        maneuver: &Maneuver,
    ) -> Result<Vec<[f64; 12]>, String> {
        let in_mode = |error: String| format!("{error} in mode {mode}");
        let instance = self
            .instantiate("abi-loader", resource_location, guid)
            .map_err(in_mode)?;
        let flight = || -> Result<Vec<[f64; 12]>, String> {
            instance.start(mode, maneuver)?;
            let samples = (0..maneuver.steps())
                .map(|step| instance.step(maneuver, step))
                .collect::<Result<Vec<_>, _>>()?;
            instance.terminate()?;
            Ok(samples)
        };
        flight().map_err(in_mode)
    }
}

/// One Co-Simulation instance of the FMU, freed when dropped. Every call returns an error
/// naming the function and status unless the FMU answers fmi2OK.
pub struct Instance<'binary> {
    functions: Functions,
    component: Component,
    _callbacks: Box<Callbacks>,
    _binary: std::marker::PhantomData<&'binary Binary>,
}

/// `status` as a result naming `what`.
fn check(what: &str, status: Status) -> Result<(), String> {
    if status == 0 {
        Ok(())
    } else {
        Err(format!("{what} returned status {status}"))
    }
}

impl Instance<'_> {
    /// `fmi2SetReal` of one variable.
    pub fn set_real(&self, reference: c_uint, value: f64) -> Result<(), String> {
        // SAFETY: a live component, one reference and one value.
        let status = unsafe { (self.functions.set_real)(self.component, &reference, 1, &value) };
        check(&format!("fmi2SetReal({reference})"), status)
    }

    /// `fmi2SetInteger` of one variable.
    pub fn set_integer(&self, reference: c_uint, value: i32) -> Result<(), String> {
        // SAFETY: a live component, one reference and one value.
        let status = unsafe { (self.functions.set_integer)(self.component, &reference, 1, &value) };
        check(&format!("fmi2SetInteger({reference})"), status)
    }

    /// `fmi2SetBoolean` of one variable.
    pub fn set_boolean(&self, reference: c_uint, value: bool) -> Result<(), String> {
        let value = c_int::from(value);
        // SAFETY: a live component, one reference and one value.
        let status = unsafe { (self.functions.set_boolean)(self.component, &reference, 1, &value) };
        check(&format!("fmi2SetBoolean({reference})"), status)
    }

    /// `fmi2GetReal` of `references` into `values` (of the same length).
    pub fn get_reals(&self, references: &[c_uint], values: &mut [f64]) -> Result<(), String> {
        assert_eq!(references.len(), values.len(), "one value per reference");
        // SAFETY: a live component; both arrays hold `references.len()` elements.
        let status = unsafe {
            (self.functions.get_real)(
                self.component,
                references.as_ptr(),
                references.len(),
                values.as_mut_ptr(),
            )
        };
        check("fmi2GetReal", status)
    }

    /// `fmi2EnterInitializationMode` then `fmi2ExitInitializationMode`.
    pub fn initialize(&self) -> Result<(), String> {
        // SAFETY: a live component.
        let status = unsafe { (self.functions.enter)(self.component) };
        check("fmi2EnterInitializationMode", status)?;
        // SAFETY: a live component.
        let status = unsafe { (self.functions.exit)(self.component) };
        check("fmi2ExitInitializationMode", status)
    }

    /// `fmi2DoStep` from `time` [s] over `step` [s].
    pub fn do_step(&self, time: f64, step: f64) -> Result<(), String> {
        // SAFETY: a live component.
        let status = unsafe { (self.functions.do_step)(self.component, time, step, 1) };
        check("fmi2DoStep", status)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&self) -> Result<(), String> {
        // SAFETY: a live component.
        let status = unsafe { (self.functions.terminate)(self.component) };
        check("fmi2Terminate", status)
    }

    /// `fmi2SetString` of one variable.
    pub fn set_string(&self, reference: c_uint, value: &str) -> Result<(), String> {
        let text = CString::new(value).map_err(|e| e.to_string())?;
        let pointer = text.as_ptr();
        // SAFETY: a live component, one reference and one string that outlives the call.
        let status =
            unsafe { (self.functions.set_string)(self.component, &reference, 1, &pointer) };
        check(&format!("fmi2SetString({reference})"), status)
    }

    /// The mode, the start inputs of `maneuver`, then initialization.
    pub fn start(&self, mode: i32, maneuver: &Maneuver) -> Result<(), String> {
        self.set_integer(MODE, mode)?;
        self.set_real(SHIP_SPEED, maneuver.speed)?;
        self.set_real(CABLE_PAYED_OUT, maneuver.cable)?;
        self.set_real(SHIP_HEADING, maneuver.heading(0.0))?;
        self.initialize()
    }

    /// Step `step` of `maneuver` (its heading at the step's end, then fmi2DoStep); the Real
    /// outputs after it.
    pub fn step(&self, maneuver: &Maneuver, step: usize) -> Result<[f64; 12], String> {
        let time = step as f64 * STEP;
        self.set_real(SHIP_HEADING, maneuver.heading(time + STEP))?;
        self.do_step(time, STEP)?;
        self.outputs()
    }

    /// The Real outputs of [`OUTPUTS`].
    pub fn outputs(&self) -> Result<[f64; 12], String> {
        let references = OUTPUTS.map(|output| output.0);
        let mut values = [0.0; 12];
        self.get_reals(&references, &mut values)?;
        Ok(values)
    }

    /// The instance's state, serialized (fmi2GetFMUstate, fmi2SerializeFMUstate,
    /// fmi2FreeFMUstate).
    pub fn serialized_state(&self) -> Result<Vec<u8>, String> {
        let mut state: *mut c_void = std::ptr::null_mut();
        // SAFETY: out-parameters valid for each call; the state is freed before returning.
        unsafe {
            check(
                "fmi2GetFMUstate",
                (self.functions.get_state)(self.component, &mut state),
            )?;
            let mut size = 0usize;
            let result = check(
                "fmi2SerializedFMUstateSize",
                (self.functions.state_size)(self.component, state, &mut size),
            )
            .and_then(|()| {
                let mut bytes = vec![0u8; size];
                check(
                    "fmi2SerializeFMUstate",
                    (self.functions.serialize)(
                        self.component,
                        state,
                        bytes.as_mut_ptr().cast(),
                        size,
                    ),
                )
                .map(|()| bytes)
            });
            check(
                "fmi2FreeFMUstate",
                (self.functions.free_state)(self.component, &mut state),
            )?;
            result
        }
    }

    /// Continues from `bytes` (fmi2DeSerializeFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate);
    /// the status of the first call that fails, as an error with the call's name.
    pub fn restore(&self, bytes: &[u8]) -> Result<(), String> {
        let mut state: *mut c_void = std::ptr::null_mut();
        // SAFETY: `bytes` is valid for the call; the state is freed before returning.
        unsafe {
            check(
                "fmi2DeSerializeFMUstate",
                (self.functions.deserialize)(
                    self.component,
                    bytes.as_ptr().cast(),
                    bytes.len(),
                    &mut state,
                ),
            )?;
            let result = check(
                "fmi2SetFMUstate",
                (self.functions.set_state)(self.component, state),
            );
            check(
                "fmi2FreeFMUstate",
                (self.functions.free_state)(self.component, &mut state),
            )?;
            result
        }
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: the component is live and freed once, here.
        unsafe { (self.functions.free)(self.component) }
    }
}

/// Each of `runs` (mode, maneuver) flown in its own instance on its own thread, all at once.
pub fn fly_in_parallel(
    binary: &Binary,
    resource_location: &str,
    guid: &str,
    runs: &[(i32, Maneuver)],
) -> Vec<Result<Vec<[f64; 12]>, String>> {
    std::thread::scope(|scope| {
        let threads: Vec<_> = runs
            .iter()
            .map(|(mode, maneuver)| {
                scope.spawn(move || binary.fly(resource_location, guid, *mode, maneuver))
            })
            .collect();
        threads
            .into_iter()
            .map(|thread| {
                thread
                    .join()
                    .unwrap_or_else(|_| Err("the thread panicked".into()))
            })
            .collect()
    })
}

/// One line of the loader's output: mode, step and the outputs, each number in Rust's
/// shortest form that reads back to the same bits.
pub fn format_sample(mode: i32, step: usize, values: &[f64; 12]) -> String {
    let numbers: Vec<String> = values.iter().map(|value| format!("{value:?}")).collect();
    format!("{mode} {step} {}", numbers.join(" "))
}

/// Each mode's samples, in the order of [`MODES`].
pub type SamplesByMode = Vec<(i32, Vec<[f64; 12]>)>;

/// Every sample of a loader's output, by mode in the order of [`MODES`], each mode's steps
/// consecutive from whichever it starts at (the FMU's log lines skipped).
pub fn parse_samples(output: &str) -> Result<SamplesByMode, String> {
    let mut by_mode: Vec<(i32, Option<usize>, Vec<[f64; 12]>)> = MODES
        .iter()
        .map(|&(mode, _)| (mode, None, Vec::new()))
        .collect();
    for line in output.lines().filter(|line| !line.starts_with(LOG_PREFIX)) {
        let (mode, step, values) = parse_sample(line)?;
        let (_, last, samples) = by_mode
            .iter_mut()
            .find(|(m, _, _)| *m == mode)
            .ok_or_else(|| format!("unknown mode in {line:?}"))?;
        if last.is_some_and(|last| step != last + 1) {
            return Err(format!("step {step} out of order in {line:?}"));
        }
        *last = Some(step);
        samples.push(values);
    }
    Ok(by_mode
        .into_iter()
        .map(|(mode, _, samples)| (mode, samples))
        .collect())
}

/// Reads a line written by [`format_sample`].
pub fn parse_sample(line: &str) -> Result<(i32, usize, [f64; 12]), String> {
    let fields: Vec<&str> = line.split_whitespace().collect();
    let [mode, step, numbers @ ..] = &fields[..] else {
        return Err(format!("not a sample: {line:?}"));
    };
    let mut values = [0.0; 12];
    if numbers.len() != values.len() {
        return Err(format!("{} numbers in {line:?}", numbers.len()));
    }
    for (value, text) in values.iter_mut().zip(numbers) {
        *value = text.parse().map_err(|e| format!("{text:?}: {e}"))?;
    }
    let mode = mode.parse().map_err(|e| format!("{mode:?}: {e}"))?;
    let step = step.parse().map_err(|e| format!("{step:?}: {e}"))?;
    Ok((mode, step, values))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_read_back_bit_for_bit() {
        let values = [
            0.1,
            -2.5e-300,
            1.0 / 3.0,
            7.0,
            0.0,
            -0.0,
            1e300,
            2.0,
            3.0,
            4.0,
            5.0,
            6.0,
        ];
        let (mode, step, read) = parse_sample(&format_sample(3, 17, &values)).unwrap();
        assert_eq!((mode, step), (3, 17));
        for (a, b) in values.iter().zip(&read) {
            assert_eq!(a.to_bits(), b.to_bits());
        }
    }

    #[test]
    fn maneuver_heading_is_continuous_and_ends_at_the_sum_of_the_legs() {
        // 60 s at 1 deg/s, then 40 s at -0.5 deg/s: 40 deg to starboard.
        let trial = Maneuver::trial();
        assert!((trial.heading(1000.0).to_degrees() - 40.0).abs() < 1e-12);
        assert_eq!(trial.heading(20.0), 0.0);
        assert!((trial.heading(80.0).to_degrees() - 60.0).abs() < 1e-12);
        assert_eq!(trial.steps(), 750);
    }
}
