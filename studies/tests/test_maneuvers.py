"""Maneuvers as FMU inputs, and the per-sample random streams."""

import math

import numpy as np
import pytest
import tomli_w

from towsim_study.maneuvers import Maneuver, SEGMENTS
from towsim_study.runner import run_specs, sampled_values
from towsim_study.simulation import UnpackedFmu, simulate
from towsim_study.study import load

RATE = math.radians(1.0)


def kinematic(kind, duration=600.0, **values):
    values = dict(dict(start=10.0, duration=duration, turn_rate=RATE, speed=7.7, heading_change=math.radians(20.0),
                       length=0.0), **values)
    return Maneuver(kind=kind, duration=duration, speed=7.7, cable_payed_out=158.5, segments=SEGMENTS[kind](**values))


def test_the_williamson_turn_ends_on_the_reciprocal_heading():
    # 60 deg one way, then 240 deg the other: 180 deg from the original course.
    inputs = kinematic("williamson").inputs_at(np.array([0.0, 10.0, 70.0, 310.0, 600.0]))
    np.testing.assert_allclose(np.degrees(inputs["ship.heading"]), [0.0, 0.0, 60.0, -180.0, -180.0], atol=1e-9)
    np.testing.assert_allclose(np.degrees(inputs["ship.yawRate"]), [0.0, 1.0, -1.0, 0.0, 0.0], atol=1e-12)


def test_the_zigzag_swings_half_the_heading_change_each_side_with_straight_legs():
    maneuver = kinematic("zigzag", length=77.0)  # 10 s of straight track between turns at 7.7 m/s
    times = np.arange(0.0, 600.0, 0.5)
    heading = np.degrees(maneuver.inputs_at(times)["ship.heading"])
    assert heading.max() == pytest.approx(10.0) and heading.min() == pytest.approx(-10.0)
    # Start 10 s, 10 s to +10 deg, 10 s straight, 20 s to -10 deg, 10 s straight, 20 s back.
    at = dict(zip(times, heading))
    assert at[20.0] == pytest.approx(10.0) and at[30.0] == pytest.approx(10.0)
    assert at[50.0] == pytest.approx(-10.0) and at[60.0] == pytest.approx(-10.0) and at[80.0] == pytest.approx(10.0)


def test_a_recorded_table_of_a_turn_gives_the_turns_runs(fmu_path, interface, tmp_path):
    # The same turn entry twice: kind = "turn", and its yaw rate and heading as a CSV table.
    (tmp_path / "turn.csv").write_text("time [s],ship.heading [deg],ship.yawRate [deg/s],ship.speed [kn]\n"
                                       "0,0,0,15\n10,0,0,15\n10,0,1,15\n60,50,1,15\n")
    common = {"mode": "fast", "samples": 1, "seed": 1}
    turn = {"kind": "turn", "speed": "15kn", "cable_payed_out": "520ft", "turn_rate": "1deg/s", "start": "10s",
            "duration": "60s"}
    table = {"kind": "csv", "path": "turn.csv", "cable_payed_out": "520ft"}
    directory = tmp_path / "fmu"
    fmu = UnpackedFmu.from_bytes(fmu_path.read_bytes(), str(directory))
    traces = []
    for name, maneuver in (("turn", turn), ("table", table)):
        path = tmp_path / f"{name}.toml"
        path.write_text(tomli_w.dumps(dict(common, maneuver=maneuver)))
        _, spec = next(run_specs(load(path, interface), interface))
        result = simulate(fmu, spec)
        assert result.status == "ok", result.error
        traces.append(result.heading_difference_deg)
    np.testing.assert_allclose(traces[1], traces[0], rtol=0, atol=1e-9)
    assert traces[0][-1] > 20.0  # 50 s into a 1 deg/s turn at 15 kn


def test_a_samples_values_depend_on_its_number_only(interface, tmp_path):
    def study(samples, uncertain):
        path = tmp_path / "study.toml"
        path.write_text(tomli_w.dumps({"mode": "accurate", "samples": samples, "seed": 5, "maneuver": {
            "kind": "straight", "speed": "15kn", "cable_payed_out": "520ft", "duration": "1s"},
            "uncertain": uncertain}))
        return load(path, interface)

    offset = {"staticOffset": {"normal": ["4.75deg", "0.5deg"]}}
    both = dict(offset, **{"cable.normal_drag_coefficient": {"uniform": [0.03, 0.07]}})
    few, many, more_variables = study(3, offset), study(50, offset), study(3, both)
    for sample in range(3):
        assert sampled_values(few, sample) == {"staticOffset": sampled_values(many, sample)["staticOffset"]}
        assert sampled_values(more_variables, sample)["staticOffset"] == sampled_values(few, sample)["staticOffset"]
    draws = [sampled_values(many, sample)["staticOffset"] for sample in range(50)]
    assert len(set(draws)) == 50
    assert np.mean(draws) == pytest.approx(math.radians(4.75), abs=3 * math.radians(0.5) / math.sqrt(50))
    assert sampled_values(many, -1) == {"staticOffset": math.radians(4.75)}  # the nominal run
