//! FMU speed through the C ABI: the cdylib (`target/release/deps/libtowsim.so`, which `cargo
//! bench` itself builds beside the rlib the benchmark links) loaded with libloading and driven
//! as an importer would.
//! Targets: accurate-mode `fmi2DoStep`, warm, at most 0.5 ms median; fast-mode `fmi2DoStep`
//! at most 2 us median; instantiate + initialise at most 20 ms. Dynamic-mode `fmi2DoStep` over
//! the production system's 0.2 s step is measured and reported (no target: it is the
//! time-domain model's cost, about 100 internal steps).

use criterion::{Criterion, criterion_group, criterion_main};
use libloading::{Library, Symbol};
use std::ffi::{CString, c_char, c_int, c_uint, c_void};
use std::hint::black_box;
use std::path::PathBuf;

type Component = *mut c_void;
type Status = c_int;

#[repr(C)]
struct CallbackFunctions {
    logger: *const c_void,
    allocate_memory: *const c_void,
    free_memory: *const c_void,
    step_finished: *const c_void,
    component_environment: *mut c_void,
}

type Instantiate = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const CallbackFunctions,
    c_int,
    c_int,
) -> Component;
type SetupExperiment = unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status;
type ComponentCall = unsafe extern "C" fn(Component) -> Status;
type FreeInstance = unsafe extern "C" fn(Component);
type SetValues<T> = unsafe extern "C" fn(Component, *const c_uint, usize, *const T) -> Status;
type DoStep = unsafe extern "C" fn(Component, f64, f64, c_int) -> Status;

const MODE: c_uint = 1;
const TURN_RATE_SOURCE: c_uint = 2;
const SHIP_HEADING: c_uint = 101;
const SHIP_YAW_RATE: c_uint = 102;
const FAST: c_int = 1;
const ACCURATE: c_int = 2;
const DYNAMIC: c_int = 3;
const HEADING_SOURCE: c_int = 1;
const YAW_RATE_SOURCE: c_int = 2;
const CO_SIMULATION: c_int = 1;

/// The cdylib of this very `cargo bench` run: the bench profile builds every crate type of
/// the library into `release/deps/` of the target directory (whose `tmp/` cargo names here).
fn library_path() -> PathBuf {
    std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .expect("the target directory holds tmp/")
        .join("release/deps")
        .join(format!(
            "{}towsim{}",
            std::env::consts::DLL_PREFIX,
            std::env::consts::DLL_SUFFIX
        ))
}

fn guid() -> CString {
    let xml = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("modelDescription/modelDescription.xml"),
    )
    .expect("modelDescription/modelDescription.xml");
    let start = xml.find("guid=\"").expect("a guid attribute") + 6;
    let end = start + xml[start..].find('"').expect("closing quote");
    CString::new(&xml[start..end]).expect("no NUL in a guid")
}

struct Fmu {
    library: Library,
    guid: CString,
    name: CString,
    resources: CString,
    callbacks: CallbackFunctions,
}

impl Fmu {
    fn load() -> Fmu {
        let path = library_path();
        // SAFETY: the library is this crate's own cdylib; loading runs no initialisers of note.
        let library = unsafe { Library::new(&path) }.unwrap_or_else(|e| {
            panic!(
                "cannot load {} (`cargo bench --bench fmu_abi` builds it): {e}",
                path.display()
            )
        });
        Fmu {
            library,
            guid: guid(),
            name: CString::new("bench").unwrap(),
            // The committed resources: fast mode reads default-metamodel.json there.
            resources: CString::new(format!(
                "file://{}/fmu-build/resources/",
                env!("CARGO_MANIFEST_DIR")
            ))
            .unwrap(),
            callbacks: CallbackFunctions {
                logger: std::ptr::null(),
                allocate_memory: std::ptr::null(),
                free_memory: std::ptr::null(),
                step_finished: std::ptr::null(),
                component_environment: std::ptr::null_mut(),
            },
        }
    }

    fn symbol<T>(&self, name: &[u8]) -> Symbol<'_, T> {
        // SAFETY: the types above follow fmi2Functions.h for each name looked up.
        unsafe { self.library.get(name) }.expect("every FMI 2.0 CS function is exported")
    }

    /// Instantiates and initialises an accurate-mode instance with the yaw-rate source at
    /// `yaw_rate` [rad/s].
    fn initialised(&self, yaw_rate: f64) -> Component {
        self.initialised_in(ACCURATE, YAW_RATE_SOURCE, yaw_rate)
    }

    /// Instantiates and initialises an instance in `mode` with turn-rate `source`, at
    /// `yaw_rate` [rad/s]; the turn filter is on (its start value).
    fn initialised_in(&self, mode: c_int, source: c_int, yaw_rate: f64) -> Component {
        let instantiate: Symbol<Instantiate> = self.symbol(b"fmi2Instantiate");
        let setup: Symbol<SetupExperiment> = self.symbol(b"fmi2SetupExperiment");
        let enter: Symbol<ComponentCall> = self.symbol(b"fmi2EnterInitializationMode");
        let exit: Symbol<ComponentCall> = self.symbol(b"fmi2ExitInitializationMode");
        let set_integer: Symbol<SetValues<c_int>> = self.symbol(b"fmi2SetInteger");
        let set_real: Symbol<SetValues<f64>> = self.symbol(b"fmi2SetReal");
        // SAFETY: pointers to live CStrings and callbacks; the component is checked non-null.
        unsafe {
            let c = instantiate(
                self.name.as_ptr(),
                CO_SIMULATION,
                self.guid.as_ptr(),
                self.resources.as_ptr(),
                &self.callbacks,
                0,
                0,
            );
            assert!(!c.is_null(), "fmi2Instantiate failed");
            assert_eq!(
                set_integer(
                    c,
                    [MODE, TURN_RATE_SOURCE].as_ptr(),
                    2,
                    [mode, source].as_ptr()
                ),
                0
            );
            assert_eq!(set_real(c, &SHIP_YAW_RATE, 1, &yaw_rate), 0);
            assert_eq!(setup(c, 0, 0.0, 0.0, 0, 0.0), 0);
            assert_eq!(enter(c), 0);
            let status = exit(c);
            assert_eq!(status, 0, "fmi2ExitInitializationMode in mode {mode}");
            c
        }
    }

    fn free(&self, c: Component) {
        let free: Symbol<FreeInstance> = self.symbol(b"fmi2FreeInstance");
        // SAFETY: `c` came from fmi2Instantiate and is freed once.
        unsafe { free(c) }
    }
}

fn fmu_abi(c: &mut Criterion) {
    let fmu = Fmu::load();
    c.bench_function("instantiate + initialise (accurate, 1 deg/s)", |b| {
        b.iter(|| {
            let instance = fmu.initialised(black_box(1f64.to_radians()));
            fmu.free(instance);
        })
    });
    // A steady 1 deg/s turn with a slowly varying yaw rate: each step is a warm-started solve.
    bench_yaw_rate_turn(c, &fmu, "fmi2DoStep accurate, warm, 1 deg/s turn", ACCURATE);

    let do_step: Symbol<DoStep> = fmu.symbol(b"fmi2DoStep");
    let set_real: Symbol<SetValues<f64>> = fmu.symbol(b"fmi2SetReal");
    // Fast mode as the paper's production system ran it: headings in, filter on, a ship
    // turning slowly at about 0.5 deg/s.
    let instance = fmu.initialised_in(FAST, HEADING_SOURCE, 0.0);
    let (mut time, mut heading, step) = (0.0, 0.0f64, 0.2);
    c.bench_function(
        "fmi2DoStep fast, heading source, filter on, 0.5 deg/s turn",
        |b| {
            b.iter(|| {
                heading += (0.5 + 0.1 * (time * 0.05f64).sin()).to_radians() * step;
                // SAFETY: a live component; one value for one reference.
                unsafe {
                    assert_eq!(set_real(instance, &SHIP_HEADING, 1, &heading), 0);
                    assert_eq!(do_step(instance, time, step, 1), 0);
                }
                time += step;
            })
        },
    );
    fmu.free(instance);

    // Dynamic mode over the production system's 0.2 s communication step.
    bench_yaw_rate_turn(
        c,
        &fmu,
        "fmi2DoStep dynamic, 0.2 s step, 1 deg/s turn",
        DYNAMIC,
    );
}

/// `fmi2DoStep` in `mode` over 0.2 s steps of a 1 deg/s turn whose yaw rate varies by 1 %, so
/// that no step repeats the last one exactly.
fn bench_yaw_rate_turn(c: &mut Criterion, fmu: &Fmu, name: &str, mode: c_int) {
    let instance = fmu.initialised_in(mode, YAW_RATE_SOURCE, 1f64.to_radians());
    let do_step: Symbol<DoStep> = fmu.symbol(b"fmi2DoStep");
    let set_real: Symbol<SetValues<f64>> = fmu.symbol(b"fmi2SetReal");
    let (mut time, step) = (0.0, 0.2);
    c.bench_function(name, |b| {
        b.iter(|| {
            let rate = (1.0 + 0.01 * (time * 0.1f64).sin()).to_radians();
            // SAFETY: a live component; one value for one reference.
            unsafe {
                assert_eq!(set_real(instance, &SHIP_YAW_RATE, 1, &rate), 0);
                assert_eq!(do_step(instance, time, step, 1), 0);
            }
            time += step;
        })
    });
    fmu.free(instance);
}

criterion_group!(benches, fmu_abi);
criterion_main!(benches);
