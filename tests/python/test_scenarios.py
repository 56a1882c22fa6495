"""Trial scenarios through fmpy's simulate_fmu in accurate mode, against the steady physics
(`towsim solve`, the same solver called directly).

fmpy sets the inputs at the start of each step: the output at t + h reflects the input at t
(docs/interface.md Sec. 5.1)."""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import (
    FOOT,
    MODE_ACCURATE,
    MODE_DYNAMIC,
    OUTPUTS,
    STEP,
    TRIAL_CABLE_PAYED_OUT,
    TRIAL_SPEED,
    TURN_RATE_FROM_HEADING,
    TURN_RATE_FROM_YAW_RATE,
    steady,
)

# The FMU and `towsim solve` run the same solver at the same condition, the FMU from a warm
# start, which moves the converged point only within the solver's tolerances (1e-6 m in radius).
ANGLE_TOLERANCE = 1e-6  # rad
LENGTH_TOLERANCE = 1e-4  # m
RELATIVE_TOLERANCE = 1e-6
DEFAULT_STATIC_OFFSET = math.radians(4.75)  # Version B (docs/physics.md Sec. 7)


def signals(columns: dict, rows: list) -> np.ndarray:
    """A structured input array: `rows` of (time, value per column)."""
    dtype = [("time", np.float64)] + [(name, np.float64) for name in columns]
    return np.array([tuple(row) for row in rows], dtype=dtype)


def simulate(fmu_path, stop_time, input, turn_rate_source=TURN_RATE_FROM_HEADING, turn_filter=False, **start):
    start_values = {
        "mode": MODE_ACCURATE,
        "turnRateSource": turn_rate_source,
        "turnFilter": turn_filter,
        "ship.speed": TRIAL_SPEED,
        "cablePayedOut": TRIAL_CABLE_PAYED_OUT,
    }
    start_values.update(start)
    return simulate_fmu(
        fmu_path,
        start_values=start_values,
        input=input,
        output=OUTPUTS,
        stop_time=stop_time,
        output_interval=STEP,
    )


def assert_matches_steady(row, solution):
    assert row["headingDifferenceSymmetric"] == pytest.approx(solution["heading_difference_rad"], abs=ANGLE_TOLERANCE)
    assert row["headingDifference"] == pytest.approx(
        solution["heading_difference_rad"] + DEFAULT_STATIC_OFFSET, abs=ANGLE_TOLERANCE
    )
    for output, key in [("body.roll", "body_roll_rad"), ("body.pitch", "body_pitch_rad"), ("body.yaw", "body_yaw_rad")]:
        assert row[output] == pytest.approx(solution[key], abs=ANGLE_TOLERANCE), output
    for output, key in [("body.depth", "body_depth_m"), ("body.trail", "body_trail_m"), ("body.crossTrail", "body_cross_trail_m")]:
        assert row[output] == pytest.approx(solution[key], abs=LENGTH_TOLERANCE), output
    assert row["body.speed"] == pytest.approx(solution["body_speed_m_per_s"], rel=RELATIVE_TOLERANCE)
    assert row["cable.towpointTension"] == pytest.approx(solution["towpoint_tension_N"], rel=RELATIVE_TOLERANCE)
    assert row["status"] == 0


def test_straight_tow_agrees_with_the_steady_solver(fmu_path):
    result = simulate(fmu_path, 10.0, signals(["ship.heading"], [(0.0, 0.0), (10.0, 0.0)]))
    solution = steady(0.0)
    assert_matches_steady(result[0], solution)  # initialization: the steady straight tow
    assert_matches_steady(result[-1], solution)
    assert result[-1]["body.depth"] > 0.0


def test_steady_starboard_turn_from_a_heading_ramp_agrees_with_the_steady_solver(fmu_path):
    rate = math.radians(1.0)
    result = simulate(fmu_path, 10.0, signals(["ship.heading"], [(0.0, 0.0), (10.0, 10.0 * rate)]))
    last = result[-1]
    assert last["turnRate"] == pytest.approx(rate, rel=1e-9)
    assert_matches_steady(last, steady(rate))
    # docs/physics.md Sec. 2: DH has the sign of the turn; the body is inside the turn.
    assert last["headingDifferenceSymmetric"] > 0.0
    assert last["body.crossTrail"] > 0.0


def test_steady_port_turn_from_the_yaw_rate_mirrors_the_starboard_turn(fmu_path):
    rate = math.radians(1.0)

    def turn(yaw_rate):
        rows = [(0.0, 0.0, yaw_rate), (10.0, 10.0 * yaw_rate, yaw_rate)]
        result = simulate(fmu_path, 10.0, signals(["ship.heading", "ship.yawRate"], rows), TURN_RATE_FROM_YAW_RATE)
        return result[-1]

    starboard, port = turn(rate), turn(-rate)
    assert_matches_steady(port, steady(-rate))
    assert port["headingDifferenceSymmetric"] < 0.0
    odd = {
        "headingDifferenceSymmetric": ANGLE_TOLERANCE,
        "body.yaw": ANGLE_TOLERANCE,
        "body.roll": ANGLE_TOLERANCE,
        "body.crossTrail": LENGTH_TOLERANCE,
    }
    for name, tolerance in odd.items():
        assert port[name] == pytest.approx(-starboard[name], abs=tolerance), name
    for even in ["body.depth", "body.trail", "body.pitch", "cable.towpointTension"]:
        assert port[even] == pytest.approx(starboard[even], rel=RELATIVE_TOLERANCE), even


def test_more_cable_payed_out_tows_deeper_and_agrees_with_the_steady_solver(fmu_path):
    short = 300.0 * FOOT
    # The step from 300 ft to 520 ft at t = 4 s: two rows at the same time make it a jump.
    rows = [(0.0, 0.0, short), (4.0, 0.0, short), (4.0, 0.0, TRIAL_CABLE_PAYED_OUT), (8.0, 0.0, TRIAL_CABLE_PAYED_OUT)]
    result = simulate(fmu_path, 8.0, signals(["ship.heading", "cablePayedOut"], rows))
    on_short = result[result["time"] <= 4.0 + 1e-9][-1]
    on_long = result[-1]
    assert_matches_steady(on_short, steady(0.0, short))
    assert_matches_steady(on_long, steady(0.0, TRIAL_CABLE_PAYED_OUT))
    assert 0.0 < on_short["body.depth"] < on_long["body.depth"]


def test_heading_crossing_north_gives_no_spike(fmu_path):
    # A starboard turn at 1 deg/s from 300 deg through 360/0 deg, fed wrapped into [0, 360)
    # (a jump at 60 s, given as two rows at the same time) and unwrapped.
    rate = math.radians(1.0)
    start, crossing, stop = math.radians(300.0), 60.0, 120.0
    unwrapped = signals(["ship.heading"], [(0.0, start), (stop, start + stop * rate)])
    wrapped = signals(
        ["ship.heading"],
        [(0.0, start), (crossing, 2.0 * math.pi), (crossing, 0.0), (stop, (stop - crossing) * rate)],
    )
    common = dict(turn_filter=True, **{"ship.heading": start})
    from_unwrapped = simulate(fmu_path, stop, unwrapped, **common)
    from_wrapped = simulate(fmu_path, stop, wrapped, **common)
    np.testing.assert_allclose(from_wrapped["turnRate"], from_unwrapped["turnRate"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(
        from_wrapped["headingDifference"], from_unwrapped["headingDifference"], rtol=0, atol=1e-9
    )
    # The turn rate never leaves [0, 1 deg/s]: a wrap taken as a turn would give about 1800 deg/s.
    assert np.all(from_wrapped["turnRate"] >= -1e-12)
    assert np.all(from_wrapped["turnRate"] <= rate * (1 + 1e-9))
    # body.heading = ship.heading - headingDifference: it jumps with the wrapped input only,
    # so it equals the unwrapped run's modulo 360 deg.
    difference = np.angle(np.exp(1j * (from_wrapped["body.heading"] - from_unwrapped["body.heading"])))
    np.testing.assert_allclose(difference, 0.0, atol=1e-9)
    assert np.all(from_wrapped["status"] == 0)


def test_dynamic_mode_agrees_with_accurate_mode_in_the_steady_part_of_a_turn(fmu_path):
    # 20 s straight, then 1 deg/s to starboard; the time-domain model settles within a few
    # transit times (scope / speed is about 20 s) on the steady solution of its own (slightly
    # elastic) lines, within a few hundredths of a degree of the inextensible solver.
    rate = math.radians(1.0)
    rows = [(0.0, 0.0), (20.0, 0.0), (20.0, rate), (200.0, rate)]
    results = {
        mode: simulate(
            fmu_path, 200.0, signals(["ship.yawRate"], rows), TURN_RATE_FROM_YAW_RATE, mode=mode
        )
        for mode in (MODE_ACCURATE, MODE_DYNAMIC)
    }
    dynamic, accurate = results[MODE_DYNAMIC], results[MODE_ACCURATE]
    assert np.all(dynamic["status"] == 0)
    steady_part = dynamic["time"] >= 150.0
    assert np.any(steady_part)
    for output, tolerance in [("headingDifferenceSymmetric", math.radians(0.1)), ("headingDifference", math.radians(0.1))]:
        difference = np.abs(dynamic[output][steady_part] - accurate[output][steady_part])
        assert difference.max() < tolerance, output
    depth_ratio = dynamic["body.depth"][steady_part] / accurate["body.depth"][steady_part]
    assert np.all(np.abs(depth_ratio - 1.0) < 0.01)
    assert dynamic["turnRate"][-1] == pytest.approx(rate, abs=1e-12)
    # The turn builds up in the model's own time: DH is still short of its final value
    # 5 s into the turn, where accurate mode (filter off) has it already.
    early = np.searchsorted(dynamic["time"], 25.0)
    assert dynamic["headingDifferenceSymmetric"][early] < 0.9 * accurate["headingDifferenceSymmetric"][early]


TOWPOINT_LOAD = ["towpoint.force.surge", "towpoint.force.sway", "towpoint.force.heave",
                 "towpoint.moment.yaw", "towpoint.position.x", "towpoint.position.y", "towpoint.position.z"]


def test_towpoint_load_reads_as_the_tension_along_the_cable_in_ship_axes(fmu_path):
    # docs/interface.md Sec. 2.6: in a starboard turn the force holds the ship back, pulls the
    # stern down and to starboard, |force| = cable.towpointTension, moment = x * sway.
    rate = math.radians(1.0)
    result = simulate_fmu(
        fmu_path,
        start_values={"mode": MODE_ACCURATE, "turnRateSource": TURN_RATE_FROM_YAW_RATE, "turnFilter": False,
                      "ship.speed": TRIAL_SPEED, "cablePayedOut": TRIAL_CABLE_PAYED_OUT, "ship.yawRate": rate},
        output=["cable.towpointTension"] + TOWPOINT_LOAD,
        stop_time=1.0,
        output_interval=STEP,
    )
    row = result[-1]
    force = np.array([row[name] for name in TOWPOINT_LOAD[:3]])
    assert np.linalg.norm(force) == pytest.approx(row["cable.towpointTension"], rel=1e-9)
    assert force[0] < 0 and force[1] > 0 and force[2] > 0
    assert row["towpoint.position.x"] == pytest.approx(-0.5 * 414.5 * FOOT)
    assert row["towpoint.position.y"] == 0 and row["towpoint.position.z"] == 0
    assert row["towpoint.moment.yaw"] == pytest.approx(row["towpoint.position.x"] * force[1], rel=1e-12)
