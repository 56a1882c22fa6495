//! The hydrophone array's outputs through the simulation's interface, in every mode: the same
//! points as the trailing line's shape at the same instant, straight-tow geometry, and the
//! array's lag in a turn.

use super::*;
use crate::turn_rate::TurnRateSource;
use nalgebra::Vector3;

fn resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu-build/resources")
}

/// A simulation of `mode` initialized in a steady turn at `rate` [rad/s] (yaw-rate source, no
/// filter) with the ship heading 30 deg, the default speed (15 kn) and cable (520 ft), then 2 s
/// of the turn in steps of 0.2 s.
fn in_steady_turn(mode: Mode, rate: f64) -> Simulation {
    let mut sim = Simulation::new(Some(resources()));
    let v = sim.variables_mut();
    v.parameters.mode = mode;
    v.parameters.turn_rate_source = TurnRateSource::YawRate;
    v.parameters.turn_filter = false;
    v.parameters.static_offset = 0.0;
    v.inputs.ship_yaw_rate = rate;
    v.inputs.ship_heading = 30.0_f64.to_radians();
    sim.initialize().unwrap_or_else(|f| panic!("{}", f.error));
    for _ in 0..10 {
        sim.inputs_mut().ship_heading += rate * 0.2;
        sim.step(sim.time(), 0.2)
            .unwrap_or_else(|f| panic!("{}", f.error));
    }
    sim
}

/// Ship heading minus the heading of the horizontal direction `forward` (ship axes: aft,
/// starboard) [rad], as docs/interface.md Sec. 2.8 defines the array's.
fn heading_difference(forward: Vector3<f64>) -> f64 {
    (-forward.y).atan2(-forward.x)
}

#[test]
fn array_outputs_are_the_trailing_shapes_points_at_the_same_instant_in_every_mode() {
    // The default system's trailing lines are whole tenths of a foot (tether 300 ft, array
    // 261.4 ft, drogue 51 ft): with a point every 0.1 ft the array's head is point 3000 and
    // its tail point 5614 of the shape, its centre point 4307.
    let points = 6125;
    let (head, tail, centre): (usize, usize, usize) = (3000, 5614, 4307);
    for mode in Mode::ALL {
        for rate in [0.0, 1.0_f64.to_radians()] {
            let mut sim = in_steady_turn(mode, rate);
            let o = *sim.outputs();
            let shape = sim.tow_shape(21, points).unwrap_or_else(|e| panic!("{e}"));
            let chain = &shape.trailing;
            let nearest = |p: Vector3<f64>| {
                chain
                    .iter()
                    .map(|q| (q - p).norm())
                    .enumerate()
                    .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a })
            };
            // Accurate and fast mode: the points themselves (accurate within the warm and
            // the cold solve's agreement, docs/interface.md Sec. 11.4). Dynamic mode's shape
            // is spaced equally along its stretched lines: the head and tail lie on it, a few
            // points off (the tether's and the array's strain), within half a spacing.
            let (at_head, at_tail) = (
                nearest(o.placement.array.head),
                nearest(o.placement.array.tail),
            );
            let spacing =
                chain.windows(2).map(|p| (p[1] - p[0]).norm()).sum::<f64>() / (points - 1) as f64;
            let tolerance = match mode {
                Mode::Dynamic => 0.5 * spacing,
                _ => {
                    assert_eq!((at_head.0, at_tail.0), (head, tail), "{mode:?} {rate}");
                    1e-4
                }
            };
            assert!(
                at_head.1 < tolerance && at_tail.1 < tolerance,
                "{mode:?} at {rate} rad/s: head {at_head:?}, tail {at_tail:?} from the shape"
            );
            let shift = at_head.0 as isize - head as isize;
            let chord = chain[at_head.0] - chain[at_tail.0];
            assert!(
                (heading_difference(chord) - o.placement.array.heading_difference).abs() < 2e-4,
                "{mode:?} {rate}"
            );
            // The centre's heading: the chord of the shape half a model segment (about 4 m,
            // 130 points) either side of the centre, as the output takes it from the model's
            // points. Fast mode draws the array as its chord: its centre heading is the
            // table's.
            let centre = centre.checked_add_signed(shift).unwrap();
            let tangent = chain[centre - 65] - chain[centre + 65];
            assert!(
                mode == Mode::Fast
                    || (heading_difference(tangent) - o.placement.array.centre_heading_difference)
                        .abs()
                        < 1e-3,
                "{mode:?} {rate}: centre {} vs the shape's {} rad",
                o.placement.array.centre_heading_difference,
                heading_difference(tangent)
            );
            let ship_heading = sim.variables().inputs.ship_heading;
            assert_eq!(
                o.array_heading,
                ship_heading - o.placement.array.heading_difference
            );
            assert_eq!(
                o.array_centre_heading,
                ship_heading - o.placement.array.centre_heading_difference
            );
        }
    }
}

#[test]
fn in_straight_tow_without_current_the_array_heads_as_the_ship_on_its_centreline() {
    // No turn, no current, no static offset: the array streams straight astern of the tow
    // point, level (neutrally buoyant), its length stretched by its tension apart end to end:
    // `L (1 + T / EA)` with `T` the mean of its head's and tail's tensions (its tangential drag
    // is uniform along a straight array, so the tension falls linearly from head to tail).
    let system = crate::system::TowedSystem::default_system();
    let array = &system.trailing[1];
    let steady = crate::steady::SteadySolver::new(system.clone())
        .solve_cold(&crate::steady::Condition {
            ship_speed: 15.0 * crate::units::KNOT,
            turn_rate: 0.0,
            cable_payed_out: 520.0 * crate::units::FOOT,
        })
        .unwrap();
    let junction = |name: &str| {
        steady
            .junctions
            .iter()
            .find(|j| j.name == name)
            .map(|j| j.tension)
            .unwrap()
    };
    let mean_tension = 0.5 * (junction("tether/array") + junction("array/drogue"));
    let ea = array.properties(&system.water).axial_stiffness.unwrap();
    let array_length = array.length() * (1.0 + mean_tension / ea);
    for mode in Mode::ALL {
        let sim = in_steady_turn(mode, 0.0);
        let o = sim.outputs();
        let a = o.placement.array;
        let ship_heading = 30.0_f64.to_radians();
        assert!(
            (o.array_heading - ship_heading).abs() < 1e-12
                && (o.array_centre_heading - ship_heading).abs() < 1e-12,
            "{mode:?}: {} and {} rad",
            o.array_heading,
            o.array_centre_heading
        );
        assert!(
            a.head.y.abs() < 1e-9 && a.tail.y.abs() < 1e-9,
            "{mode:?}: {a:?}"
        );
        assert!(a.head.x > o.placement.body_trail && a.head.z > 0.0);
        // Accurate mode is the solve itself; fast mode's table within its fit; the time-domain
        // model's lumped segments within a centimetre.
        let length = (a.tail - a.head).norm();
        let tolerance = if mode == Mode::Accurate { 1e-4 } else { 0.01 };
        assert!(
            (length - array_length).abs() < tolerance,
            "{mode:?}: {length} m against {array_length} m ({} m unstretched)",
            array.length()
        );
    }
}

#[test]
fn in_a_steady_turn_the_array_lags_the_body_and_port_mirrors_starboard() {
    // The array runs further aft on the turn than the body, so it is turned less far round:
    // its heading lags the body's (a larger heading difference, of the turn's sign), and it
    // is inside the turn, more so at its tail.
    let rate = 0.6_f64.to_radians();
    for mode in Mode::ALL {
        let starboard = *in_steady_turn(mode, rate).outputs();
        let port = *in_steady_turn(mode, -rate).outputs();
        let (a, dh) = (
            starboard.placement.array,
            starboard.heading_difference_symmetric,
        );
        assert!(
            a.heading_difference > dh && dh > 0.0,
            "{mode:?}: array {} rad, body {dh} rad",
            a.heading_difference
        );
        assert!(starboard.array_heading < starboard.body_heading);
        assert!(a.tail.y > a.head.y && a.head.y > starboard.placement.body_cross_trail);
        let b = port.placement.array;
        for (s, p) in [
            (a.heading_difference, -b.heading_difference),
            (a.centre_heading_difference, -b.centre_heading_difference),
            (a.head.y, -b.head.y),
            (a.tail.y, -b.tail.y),
            (a.head.x, b.head.x),
            (a.tail.z, b.tail.z),
        ] {
            assert!(
                (s - p).abs() <= 1e-9 * s.abs().max(1.0),
                "{mode:?}: {s} vs {p}"
            );
        }
    }
}
