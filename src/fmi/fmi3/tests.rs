//! The towed system's FMI 3.0 face beyond the layer's: its shape arrays.

use crate::TowedSystem;
use crate::fmi::variables::{MODE_ACCURATE, MODE_DYNAMIC, MODE_FAST, SHAPES, VarId};
use crate::fmi::{Instance, LogSink, Standard, Status};
use fmi_layer::fmi3::Fmi3Model;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

type Messages = Arc<Mutex<Vec<String>>>;

fn vr(id: VarId) -> u32 {
    id.variable().value_reference
}

/// An FMI 3.0 instance in `mode` on the system file `system_file` ("" for the built-in one),
/// its shapes of `points` points each, initialized; the status of the initialization.
fn fmi3_initialized(
    mode: i32,
    system_file: &str,
    points: [u64; 2],
) -> (Instance, Messages, Status) {
    let messages: Messages = Arc::default();
    let sink = messages.clone();
    let logger: LogSink = Box::new(move |_, _, message| {
        sink.lock().unwrap().push(message.to_string());
    });
    let resources = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu-build/resources");
    let mut fmu = Instance::new(Standard::Fmi3, Some(resources), Some(logger), false);
    assert_eq!(
        fmu.set_string(&[vr(VarId::SystemFile)], &[system_file]),
        Status::Ok
    );
    assert_eq!(fmu.set_int32(&[vr(VarId::Mode)], &[mode]), Status::Ok);
    fmu.enter_configuration_mode();
    let sizes = [
        SHAPES[0].points_value_reference,
        SHAPES[1].points_value_reference,
    ];
    assert_eq!(fmu.set_uint64(&sizes, &points), Status::Ok);
    fmu.exit_configuration_mode();
    let status = Fmi3Model::enter_initialization_mode(&mut fmu, 0.0, None);
    let status = status.max(fmu.exit_initialization_mode());
    (fmu, messages, status)
}

#[test]
fn shapes_run_from_the_tow_point_to_the_body_and_count_three_values_a_point() {
    let (mut fmu, _, status) = fmi3_initialized(MODE_ACCURATE, "", [4, 3]);
    assert!(status <= Status::Warning);
    let mut values = [f64::NAN; 1 + 12 + 9 + 1];
    let references = [
        vr(VarId::BodyDepth),
        SHAPES[0].shape_value_reference,
        SHAPES[1].shape_value_reference,
        vr(VarId::BodyTrail),
    ];
    assert_eq!(fmu.get_float64(&references, &mut values), Status::Ok);
    let (depth, trail) = (values[0], values[22]);
    // First cable point at the tow point, last at the body (trail, cross trail 0, depth).
    assert!(values[1..4].iter().all(|x| x.abs() < 1e-6), "{values:?}");
    assert!((values[10] - trail).abs() < 1e-3, "{values:?}");
    assert!((values[12] - depth).abs() < 1e-3, "{values:?}");
    // The trailing chain streams aft of the body.
    assert!(values[19] > trail + 100.0, "{values:?}");
}

/// The defect the FMI 3.0 campaign found (issue 26, 4a): with a system file without trailing
/// lines, fmi3GetFloat64 of trailing.shape panicked (a slice of 0 copied into 63 values) and
/// left the instance fatal. Its points are now all at the body, in every mode.
#[test]
fn a_system_without_trailing_lines_gives_every_trailing_point_at_the_body() {
    let dir = std::env::temp_dir().join(format!("towsim-no-trailing-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("no-trailing.toml");
    let mut system = TowedSystem::default_system();
    system.trailing.clear();
    system.array_line = None;
    std::fs::write(&path, system.to_toml_string()).unwrap();
    for mode in [MODE_FAST, MODE_ACCURATE, MODE_DYNAMIC] {
        let (mut fmu, messages, status) = fmi3_initialized(mode, path.to_str().unwrap(), [21, 21]);
        if mode == MODE_FAST && status > Status::Warning {
            // No metamodel was fitted to this system: fast mode may refuse it, with a
            // message, never a panic.
            assert!(!messages.lock().unwrap().is_empty());
            continue;
        }
        assert!(status <= Status::Warning, "{mode}: {:?}", messages.lock());
        let mut values = vec![f64::NAN; 3 * 21 * 2];
        let references = [
            SHAPES[0].shape_value_reference,
            SHAPES[1].shape_value_reference,
        ];
        assert_eq!(
            fmu.get_float64(&references, &mut values),
            Status::Ok,
            "{mode}"
        );
        let body = &values[3 * 20..3 * 21];
        for point in values[3 * 21..].chunks(3) {
            assert_eq!(point, body, "{mode}");
        }
        assert!(
            body[2] > 10.0,
            "{mode}: the body is below the surface: {body:?}"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}
