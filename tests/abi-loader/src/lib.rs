//! A loader of the FMU's shared library over the FMI 2.0 C ABI alone (no modelDescription
//! parser, no importer crate), so that the same code runs natively against the linux64 binary
//! and, built for Windows, against the win64 DLL under Wine: the tests compare what the two
//! give for one maneuver in every mode.
//!
//! The value references are the FMU's released ones (fixed for good, see
//! `src/fmi/variables.rs`).

use std::ffi::{CStr, CString, c_char, c_int, c_uint, c_void};
use std::path::Path;

use libloading::{Library, Symbol};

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

/// The maneuver: (duration [s], turn rate [deg/s]) legs from heading 0, steered by
/// `ship.heading` (the default turn-rate source): straight, a starboard turn, a reversal to
/// port, straight again.
const LEGS: [(f64, f64); 4] = [(20.0, 0.0), (60.0, 1.0), (40.0, -0.5), (30.0, 0.0)];

/// Heading [rad] `time` [s] into the maneuver.
fn heading(time: f64) -> f64 {
    let (mut start, mut heading) = (0.0, 0.0);
    for (duration, rate) in LEGS {
        let in_leg = (time - start).clamp(0.0, duration);
        heading += rate.to_radians() * in_leg;
        start += duration;
    }
    heading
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

/// Prints the FMU's messages to standard error. FMI's logger is variadic (printf-style); the
/// FMU always logs with the format "%s" and the text as the one argument after it, which both
/// x86-64 calling conventions (System V and Windows) pass where a sixth parameter would be.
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
    eprintln!(
        "[{}] status {status} {}: {}",
        show(instance),
        show(category),
        show(text)
    );
}

/// The FMU's library, loaded.
pub struct Binary {
    library: Library,
}

impl Binary {
    /// Loads the shared library at `path`.
    pub fn load(path: &Path) -> Result<Binary, String> {
        // SAFETY: loading runs the library's initialisers; the FMU's are Rust's own.
        let library = unsafe { Library::new(path) }
            .map_err(|e| format!("cannot load {}: {e}", path.display()))?;
        Ok(Binary { library })
    }

    fn function<T>(&self, name: &str) -> Result<Symbol<'_, T>, String> {
        // SAFETY: each `T` below is the FMI 2.0 signature of the function named.
        unsafe { self.library.get(name.as_bytes()) }.map_err(|e| format!("{name}: {e}"))
    }

    /// Instantiates the FMU as a Co-Simulation slave named `name` (debug logging off), set up to
    /// start at time 0 with no stop time.
    pub fn instantiate(
        &self,
        name: &str,
        resource_location: &str,
        guid: &str,
    ) -> Result<Instance<'_>, String> {
        let functions = Functions {
            instantiate: self.function("fmi2Instantiate")?,
            setup: self.function("fmi2SetupExperiment")?,
            enter_initialization: self.function("fmi2EnterInitializationMode")?,
            exit_initialization: self.function("fmi2ExitInitializationMode")?,
            terminate: self.function("fmi2Terminate")?,
            set_real: self.function("fmi2SetReal")?,
            set_integer: self.function("fmi2SetInteger")?,
            set_boolean: self.function("fmi2SetBoolean")?,
            get_real: self.function("fmi2GetReal")?,
            do_step: self.function("fmi2DoStep")?,
            free: self.function("fmi2FreeInstance")?,
        };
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
            (functions.instantiate)(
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
            functions,
            component,
            _callbacks: callbacks,
        };
        // SAFETY: a live component.
        instance.check("fmi2SetupExperiment", unsafe {
            (instance.functions.setup)(component, 0, 0.0, 0.0, 0, 0.0)
        })?;
        Ok(instance)
    }

    /// Flies the maneuver in `mode`; returns the Real outputs after every step.
    pub fn fly(
        &self,
        resource_location: &str,
        guid: &str,
        mode: i32,
    ) -> Result<Vec<[f64; 12]>, String> {
        let in_mode = |error: String| format!("{error} in mode {mode}");
        let instance = self
            .instantiate("abi-loader", resource_location, guid)
            .map_err(in_mode)?;
        let flight = || -> Result<Vec<[f64; 12]>, String> {
            instance.set_integer(MODE, mode)?;
            instance.set_real(SHIP_SPEED, SPEED)?;
            instance.set_real(CABLE_PAYED_OUT, CABLE)?;
            instance.set_real(SHIP_HEADING, heading(0.0))?;
            instance.initialize()?;
            let duration: f64 = LEGS.iter().map(|leg| leg.0).sum();
            let steps = (duration / STEP).round() as usize;
            let references: Vec<c_uint> = OUTPUTS.iter().map(|output| output.0).collect();
            let mut samples = Vec::with_capacity(steps);
            for step in 0..steps {
                let time = step as f64 * STEP;
                instance.set_real(SHIP_HEADING, heading(time + STEP))?;
                instance.do_step(time, STEP)?;
                let mut values = [0.0; 12];
                instance.get_reals(&references, &mut values)?;
                samples.push(values);
            }
            instance.terminate()?;
            Ok(samples)
        };
        flight().map_err(in_mode)
    }
}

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
type GetReal = unsafe extern "C" fn(Component, *const c_uint, usize, *mut f64) -> Status;
type DoStep = unsafe extern "C" fn(Component, f64, f64, c_int) -> Status;
type Free = unsafe extern "C" fn(Component);

/// The FMI 2.0 functions an [`Instance`] calls.
struct Functions<'lib> {
    instantiate: Symbol<'lib, Instantiate>,
    setup: Symbol<'lib, Setup>,
    enter_initialization: Symbol<'lib, Call>,
    exit_initialization: Symbol<'lib, Call>,
    terminate: Symbol<'lib, Call>,
    set_real: Symbol<'lib, SetReal>,
    set_integer: Symbol<'lib, SetInteger>,
    set_boolean: Symbol<'lib, SetInteger>,
    get_real: Symbol<'lib, GetReal>,
    do_step: Symbol<'lib, DoStep>,
    free: Symbol<'lib, Free>,
}

/// One Co-Simulation instance of the FMU, freed when dropped. Every call returns an error
/// naming the function and status unless the FMU answers fmi2OK.
pub struct Instance<'lib> {
    functions: Functions<'lib>,
    component: Component,
    _callbacks: Box<Callbacks>,
}

impl Instance<'_> {
    fn check(&self, what: &str, status: Status) -> Result<(), String> {
        if status == 0 {
            Ok(())
        } else {
            Err(format!("{what} returned status {status}"))
        }
    }

    /// `fmi2SetReal` of one variable.
    pub fn set_real(&self, reference: c_uint, value: f64) -> Result<(), String> {
        // SAFETY: a live component, one reference and one value.
        let status = unsafe { (self.functions.set_real)(self.component, &reference, 1, &value) };
        self.check(&format!("fmi2SetReal({reference})"), status)
    }

    /// `fmi2SetInteger` of one variable.
    pub fn set_integer(&self, reference: c_uint, value: i32) -> Result<(), String> {
        // SAFETY: a live component, one reference and one value.
        let status = unsafe { (self.functions.set_integer)(self.component, &reference, 1, &value) };
        self.check(&format!("fmi2SetInteger({reference})"), status)
    }

    /// `fmi2SetBoolean` of one variable.
    pub fn set_boolean(&self, reference: c_uint, value: bool) -> Result<(), String> {
        let value = c_int::from(value);
        // SAFETY: a live component, one reference and one value.
        let status = unsafe { (self.functions.set_boolean)(self.component, &reference, 1, &value) };
        self.check(&format!("fmi2SetBoolean({reference})"), status)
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
        self.check("fmi2GetReal", status)
    }

    /// `fmi2EnterInitializationMode` then `fmi2ExitInitializationMode`.
    pub fn initialize(&self) -> Result<(), String> {
        // SAFETY: a live component.
        let status = unsafe { (self.functions.enter_initialization)(self.component) };
        self.check("fmi2EnterInitializationMode", status)?;
        // SAFETY: a live component.
        let status = unsafe { (self.functions.exit_initialization)(self.component) };
        self.check("fmi2ExitInitializationMode", status)
    }

    /// `fmi2DoStep` from `time` [s] over `step` [s].
    pub fn do_step(&self, time: f64, step: f64) -> Result<(), String> {
        // SAFETY: a live component.
        let status = unsafe { (self.functions.do_step)(self.component, time, step, 1) };
        self.check("fmi2DoStep", status)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&self) -> Result<(), String> {
        // SAFETY: a live component.
        let status = unsafe { (self.functions.terminate)(self.component) };
        self.check("fmi2Terminate", status)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: the component is live and freed once, here.
        unsafe { (self.functions.free)(self.component) }
    }
}

/// One line of the loader's output: mode, step and the outputs, each number in Rust's
/// shortest form that reads back to the same bits.
pub fn format_sample(mode: i32, step: usize, values: &[f64; 12]) -> String {
    let numbers: Vec<String> = values.iter().map(|value| format!("{value:?}")).collect();
    format!("{mode} {step} {}", numbers.join(" "))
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
        assert!((heading(1000.0).to_degrees() - 40.0).abs() < 1e-12);
        assert_eq!(heading(20.0), 0.0);
        assert!((heading(80.0).to_degrees() - 60.0).abs() < 1e-12);
    }
}
