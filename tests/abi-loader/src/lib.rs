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

    /// Flies the maneuver in `mode`; returns the Real outputs after every step.
    pub fn fly(
        &self,
        resource_location: &str,
        guid: &str,
        mode: i32,
    ) -> Result<Vec<[f64; 12]>, String> {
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
        type SetInteger =
            unsafe extern "C" fn(Component, *const c_uint, usize, *const c_int) -> Status;
        type GetReal = unsafe extern "C" fn(Component, *const c_uint, usize, *mut f64) -> Status;
        type DoStep = unsafe extern "C" fn(Component, f64, f64, c_int) -> Status;
        type Free = unsafe extern "C" fn(Component);

        let instantiate: Symbol<Instantiate> = self.function("fmi2Instantiate")?;
        let setup: Symbol<Setup> = self.function("fmi2SetupExperiment")?;
        let enter: Symbol<Call> = self.function("fmi2EnterInitializationMode")?;
        let exit: Symbol<Call> = self.function("fmi2ExitInitializationMode")?;
        let terminate: Symbol<Call> = self.function("fmi2Terminate")?;
        let set_real: Symbol<SetReal> = self.function("fmi2SetReal")?;
        let set_integer: Symbol<SetInteger> = self.function("fmi2SetInteger")?;
        let get_real: Symbol<GetReal> = self.function("fmi2GetReal")?;
        let do_step: Symbol<DoStep> = self.function("fmi2DoStep")?;
        let free: Symbol<Free> = self.function("fmi2FreeInstance")?;

        let name = CString::new("abi-loader").expect("no NUL");
        let guid = CString::new(guid).map_err(|e| e.to_string())?;
        let resources = CString::new(resource_location).map_err(|e| e.to_string())?;
        let callbacks = Callbacks {
            logger: Some(logger),
            allocate_memory: std::ptr::null(),
            free_memory: std::ptr::null(),
            step_finished: std::ptr::null(),
            component_environment: std::ptr::null_mut(),
        };
        let check = |what: &str, status: Status| {
            if status == 0 {
                Ok(())
            } else {
                Err(format!("{what} returned status {status} in mode {mode}"))
            }
        };
        // SAFETY: the FMI 2.0 calling sequence with valid pointers; the strings and callbacks
        // outlive the instance, which is freed before they are.
        unsafe {
            let c = instantiate(
                name.as_ptr(),
                1,
                guid.as_ptr(),
                resources.as_ptr(),
                &callbacks,
                0,
                0,
            );
            if c.is_null() {
                return Err(format!("fmi2Instantiate failed in mode {mode}"));
            }
            let result = (|| {
                check("fmi2SetupExperiment", setup(c, 0, 0.0, 0.0, 0, 0.0))?;
                check("fmi2SetInteger(mode)", set_integer(c, &MODE, 1, &mode))?;
                let set =
                    |vr: c_uint, value: f64, what: &str| check(what, set_real(c, &vr, 1, &value));
                set(SHIP_SPEED, SPEED, "fmi2SetReal(ship.speed)")?;
                set(CABLE_PAYED_OUT, CABLE, "fmi2SetReal(cablePayedOut)")?;
                set(SHIP_HEADING, heading(0.0), "fmi2SetReal(ship.heading)")?;
                check("fmi2EnterInitializationMode", enter(c))?;
                check("fmi2ExitInitializationMode", exit(c))?;
                let duration: f64 = LEGS.iter().map(|leg| leg.0).sum();
                let steps = (duration / STEP).round() as usize;
                let references: Vec<c_uint> = OUTPUTS.iter().map(|output| output.0).collect();
                let mut samples = Vec::with_capacity(steps);
                for step in 0..steps {
                    let time = step as f64 * STEP;
                    set(
                        SHIP_HEADING,
                        heading(time + STEP),
                        "fmi2SetReal(ship.heading)",
                    )?;
                    check("fmi2DoStep", do_step(c, time, STEP, 1))?;
                    let mut values = [0.0; 12];
                    check(
                        "fmi2GetReal",
                        get_real(
                            c,
                            references.as_ptr(),
                            references.len(),
                            values.as_mut_ptr(),
                        ),
                    )?;
                    samples.push(values);
                }
                check("fmi2Terminate", terminate(c))?;
                Ok(samples)
            })();
            free(c);
            result
        }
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
