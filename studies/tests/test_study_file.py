"""Bad study files: every problem is an error naming its key and value, found before anything
runs."""

import copy
import json
import tomllib

import pytest
import tomli_w

from conftest import towsim_study
from towsim_study.study import StudyError, load

VALID = {
    "mode": "accurate",
    "samples": 4,
    "seed": 7,
    "maneuver": {"kind": "turn", "speed": "15kn", "cable_payed_out": "520ft", "turn_rate": "1deg/s",
                 "start": "10s", "duration": "60s"},
    "conditions": {"speed": ["10kn", "15kn"]},
    "uncertain": {"staticOffset": {"normal": ["4.75deg", "0.5deg"]},
                  "cable.normal_drag_coefficient": {"uniform": [0.03, 0.07]}},
    "parameters": {"turnFilter": False},
}
REPORT = {"estimates": {"staticOffset": {"value": 4.75, "unit": "deg", "interval95": [4.1, 5.4]}}}
DELETE = object()


def edit(**changes):
    """VALID with `changes` ("maneuver.speed": value, or DELETE), as a study."""
    study = copy.deepcopy(VALID)
    for path, value in changes.items():
        *parents, last = path.split("/")
        table = study
        for parent in parents:
            table = table.setdefault(parent, {})
        if value is DELETE:
            del table[last]
        else:
            table[last] = value
    return study


# (what is wrong, the study, what the error must say)
BAD = [
    ("misspelt top-level key", edit(sampels=3), "sampels: unknown key (did you mean samples?)"),
    ("unknown mode", edit(mode="fastest"), "mode = 'fastest': allowed: fast, accurate, dynamic"),
    ("no samples", edit(samples=0), "samples = 0: expected an integer from 1 to 1000000"),
    ("samples as text", edit(samples="ten"), "samples = 'ten': expected an integer"),
    ("no seed", edit(seed=DELETE), "seed: missing"),
    ("negative seed", edit(seed=-1), "seed = -1"),
    ("unknown maneuver", edit(**{"maneuver/kind": "spiral"}),
     "maneuver.kind = 'spiral': allowed: straight, turn, zigzag, williamson, csv"),
    ("unknown unit", edit(**{"maneuver/speed": "15furlongs"}),
     "maneuver.speed = '15furlongs': unknown unit 'furlongs' in '15furlongs' (allowed for a speed: m/s, kn"),
    ("length for a speed", edit(**{"maneuver/speed": "15ft"}), "maneuver.speed = '15ft': unknown unit 'ft'"),
    ("missing turn rate", edit(**{"maneuver/turn_rate": DELETE}), "maneuver.turn_rate: missing"),
    ("misspelt maneuver key", edit(**{"maneuver/turnrate": "1deg/s"}),
     "maneuver.turnrate: unknown key for kind turn (did you mean turn_rate?)"),
    ("negative duration", edit(**{"maneuver/duration": "-5s"}), "maneuver.duration = '-5s': must be > 0 s"),
    ("duration off the step grid", edit(**{"maneuver/duration": "10.1s"}),
     "maneuver.duration: 10.1 s is not a whole number of steps (step = 0.2 s)"),
    ("too many steps", edit(**{"maneuver/duration": 1e9}), "is more than 1000000 steps"),
    ("zigzag without a turn rate", edit(**{"maneuver/kind": "zigzag", "maneuver/turn_rate": 0.0}),
     "maneuver.turn_rate = 0.0: a zigzag needs a turn rate other than 0"),
    ("a zigzag of countless legs", edit(**{"maneuver/kind": "zigzag", "maneuver/heading_change": "1e-6deg"}),
     "maneuver.heading_change = '1e-6deg': more than 10000 zigzag legs in 60.0 s"),
    ("output interval off the step grid", edit(output_interval="0.3s"), "output_interval = '0.3s': must be a whole"),
    ("misspelt system-file key", edit(**{"uncertain/cable.normal_drag_coeff": {"normal": [0.05, 0.01]}}),
     'uncertain."cable.normal_drag_coeff": neither a numeric key of the default system (towsim default-system) '
     "nor an FMU parameter (did you mean cable.normal_drag_coefficient"),
    ("a text key of the system file", edit(**{"uncertain/ship.drift_model": {"values": [1.0]}}),
     'uncertain."ship.drift_model": neither a numeric key'),
    ("an FMU output", edit(**{"uncertain/headingDifference": {"normal": [0.0, 0.1]}}),
     'uncertain."headingDifference": the FMU\'s output headingDifference cannot be set'),
    ("an input the maneuver sets", edit(**{"uncertain/ship.speed": {"normal": [7.7, 0.1]}}),
     'uncertain."ship.speed": set by the maneuver / [conditions]'),
    ("a Boolean parameter sampled", edit(**{"uncertain/turnFilter": {"values": [0.0, 1.0]}}),
     'uncertain."turnFilter": a Boolean parameter: fix it in [parameters]'),
    ("zero standard deviation", edit(**{"uncertain/staticOffset": {"normal": ["4.75deg", "0deg"]}}),
     'uncertain."staticOffset".normal: sd = \'0deg\' must be > 0'),
    ("empty uniform range", edit(**{"uncertain/cable.normal_drag_coefficient": {"uniform": [0.07, 0.03]}}),
     'uncertain."cable.normal_drag_coefficient".uniform: low = 0.07 must be < high = 0.03'),
    ("unknown distribution", edit(**{"uncertain/staticOffset": {"lognormal": [1.0, 0.1]}}),
     "unknown distribution 'lognormal' (allowed: normal, uniform, values)"),
    ("three numbers for a normal", edit(**{"uncertain/staticOffset": {"normal": [1.0, 0.1, 3.0]}}),
     'uncertain."staticOffset".normal: expected 2 numbers, got 3'),
    ("no values", edit(**{"uncertain/staticOffset": {"values": []}}), "values: expected 1 to 100000 values, got 0"),
    ("a speed unit for an angle", edit(**{"uncertain/staticOffset": {"normal": ["4.75kn", "0.5deg"]}}),
     "unknown unit 'kn' in '4.75kn' (allowed for a angle: rad, deg)"),
    ("a unit on a system-file value", edit(**{"uncertain/cable.normal_drag_coefficient": {"values": ["0.05deg"]}}),
     "'0.05deg' is not a finite number (system-file values are SI numbers)"),
    ("a system-file key in fast mode", edit(mode="fast"),
     "uncertain: cable.normal_drag_coefficient: fast mode's metamodel is fitted for one system"),
    ("a missing calibration report", edit(**{"uncertain/calibration_report": "nowhere.json"}),
     "uncertain.calibration_report: calibration report"),
    ("conditions not a list", edit(**{"conditions/speed": "15kn"}), "conditions.speed = '15kn': expected a list"),
    ("unknown condition", edit(**{"conditions/depth": ["80m"]}), "conditions.depth: unknown key"),
    ("negative cable in the grid", edit(**{"conditions/cable_payed_out": ["-10ft"]}),
     "conditions.cable_payed_out = ['-10ft']: must be >= 0"),
    ("the mode as a parameter", edit(**{"parameters/mode": 2}),
     "parameters.mode: set by the study's top-level `mode`"),
    ("an unknown choice", edit(**{"parameters/fastHeadingDifference": "cubic"}),
     "parameters.fastHeadingDifference = 'cubic': allowed: paperDegree2 (1), paperDegree4 (2), table (3)"),
    ("a Boolean as a number", edit(**{"parameters/turnFilter": 1}), "parameters.turnFilter = 1: expected true or false"),
    ("an unknown parameter", edit(**{"parameters/staticOfset": "4deg"}),
     "parameters.staticOfset: not a variable of the FMU (did you mean staticOffset?)"),
    ("an unreadable system file", edit(system="missing.toml"), "system = 'missing.toml': system file"),
]


@pytest.mark.parametrize("study, message", [case[1:] for case in BAD], ids=[case[0] for case in BAD])
def test_a_bad_study_file_is_an_error_naming_key_and_value(study, message, interface, tmp_path):
    path = tmp_path / "study.toml"
    path.write_text(tomli_w.dumps(study))
    with pytest.raises(StudyError) as raised:
        load(path, interface)
    assert any(message in problem for problem in raised.value.problems), raised.value.problems


def test_the_valid_study_loads(interface, tmp_path):
    path = tmp_path / "study.toml"
    path.write_text(tomli_w.dumps(VALID))
    study = load(path, interface)
    assert [u.name for u in study.uncertain] == ["cable.normal_drag_coefficient", "staticOffset"]
    assert len(study.conditions) == 2 and study.steps == 300


def test_a_study_can_vary_the_depth_the_winch_holds(interface, tmp_path):
    study = edit(**{"uncertain/winch.depthDemand": {"uniform": ["40m", "60m"]},
                    "parameters/winch.mode": 4, "mode": "dynamic"})
    path = tmp_path / "study.toml"
    path.write_text(tomli_w.dumps(study))
    loaded = load(path, interface)
    depth = next(u for u in loaded.uncertain if u.name == "winch.depthDemand")
    assert depth.target == "fmu" and depth.unit == "m"
    assert loaded.parameters["winch.mode"] == 4


@pytest.mark.parametrize("estimate, message", [
    ({"value": 6.0, "unit": "deg", "interval95": [4.1, 5.4]}, "estimates.staticOffset: value 6.0 deg is outside its interval95 [4.1, 5.4]"),
    ({"value": 4.75, "unit": "kn", "interval95": [4.1, 5.4]}, "unknown unit 'kn'"),
    ({"value": 4.75, "unit": "deg", "interval95": [5.4, 4.1]}, "interval95: low 5.4 must be < high 4.1"),
    ({"value": "4.75", "unit": "deg", "interval95": [4.1, 5.4]}, "estimates.staticOffset.value: '4.75' is not"),
])
def test_a_bad_calibration_report_is_an_error_naming_the_estimate(estimate, message, interface, tmp_path):
    (tmp_path / "report.json").write_text(json.dumps({"estimates": {"staticOffset": estimate}}))
    path = tmp_path / "study.toml"
    study = edit(**{"uncertain/calibration_report": "report.json", "uncertain/staticOffset": DELETE})
    path.write_text(tomli_w.dumps(study))
    with pytest.raises(StudyError) as raised:
        load(path, interface)
    assert any(message in problem for problem in raised.value.problems), raised.value.problems


def test_a_report_estimate_of_an_unknown_key_is_named(interface, tmp_path):
    report = {"estimates": dict(REPORT["estimates"], **{"body.side_force_slop": {
        "value": -3.0, "unit": "", "interval95": [-3.5, -2.5]}})}
    (tmp_path / "report.json").write_text(json.dumps(report))
    path = tmp_path / "study.toml"
    path.write_text(tomli_w.dumps(edit(**{"uncertain/calibration_report": "report.json"})))
    with pytest.raises(StudyError) as raised:
        load(path, interface)
    assert any("uncertain.calibration_report: body.side_force_slop: neither a numeric key" in p
               and "did you mean body.side_force_slope" in p for p in raised.value.problems), raised.value.problems


def test_a_bad_maneuver_table_names_line_and_column(interface, tmp_path):
    (tmp_path / "turn.csv").write_text("time [s],ship.yawRate [deg/s]\n0,0\n1,fast\n")
    path = tmp_path / "study.toml"
    study = edit(**{"maneuver": {"kind": "csv", "path": "turn.csv", "speed": "15kn", "cable_payed_out": "520ft"}})
    path.write_text(tomli_w.dumps(study))
    with pytest.raises(StudyError) as raised:
        load(path, interface)
    assert any("turn.csv line 3 column 2 (ship.yawRate): 'fast' is not a finite number" in p
               for p in raised.value.problems), raised.value.problems


def test_every_problem_is_reported_at_once_and_nothing_runs(fmu_path, tmp_path):
    path = tmp_path / "study.toml"
    path.write_text(tomli_w.dumps(edit(mode="fastest", **{"maneuver/speed": "15furlongs"})))
    done = towsim_study("run", path, "-o", tmp_path / "out", "--fmu", fmu_path, "--local", 1)
    assert done.returncode == 2
    assert "mode = 'fastest'" in done.stderr and "maneuver.speed = '15furlongs'" in done.stderr
    assert not (tmp_path / "out").exists()


def test_a_value_the_fmu_rejects_is_found_before_anything_runs(fmu_path, tmp_path):
    # The FMU's own range check (the system-file loader's) finds it: the FMU is initialised with
    # each bounded variable at its extremes before the study starts.
    path = tmp_path / "study.toml"
    path.write_text(tomli_w.dumps(edit(**{"uncertain/cable.normal_drag_coefficient": {"values": [0.05, -1.0]}})))
    done = towsim_study("run", path, "-o", tmp_path / "out", "--fmu", fmu_path, "--local", 1)
    assert done.returncode == 2
    assert 'uncertain."cable.normal_drag_coefficient": one of [0.05, -1.0] reaches -1.0, which the FMU rejects' \
        in done.stderr
    assert "cable.normal_drag_coefficient = -1 is outside the allowed range" in done.stderr
    assert not (tmp_path / "out").exists()


def test_a_missing_scheduler_file_is_an_error_naming_it(fmu_path, tmp_path):
    path = tmp_path / "study.toml"
    path.write_text(tomli_w.dumps(VALID))
    missing = tmp_path / "scheduler.json"
    done = towsim_study("run", path, "-o", tmp_path / "out", "--fmu", fmu_path, "--scheduler-file", missing)
    assert done.returncode == 2
    assert f"--scheduler-file {missing}: no such file" in done.stderr
    assert not (tmp_path / "out").exists()


def test_a_calibration_reports_estimates_load_as_towsim_calibrate_writes_them(interface, tmp_path):
    # System-file values in the file's SI units whatever unit they name, an optional key the
    # default system leaves out, and the filter constants, which no FMU parameter takes.
    report = {"estimates": {
        "staticOffset": {"value": 4.75, "unit": "deg", "interval95": [4.1, 5.4]},
        "body.side_force_slope": {"value": -3.0, "unit": "1/rad", "interval95": [-3.5, -2.5]},
        "ship.drift_angle_slope": {"value": 0.3, "unit": "rad", "interval95": [0.25, 0.35]},
        "filter.attack": {"value": 0.5, "unit": "-", "interval95": [0.4, 0.6]},
    }}
    (tmp_path / "report.json").write_text(json.dumps(report))
    path = tmp_path / "study.toml"
    path.write_text(tomli_w.dumps(edit(uncertain={"calibration_report": "report.json"})))
    study = load(path, interface)
    assert {u.name: (u.target, u.distribution.nominal) for u in study.uncertain} == {
        "body.side_force_slope": ("system", -3.0), "ship.drift_angle_slope": ("system", 0.3),
        "staticOffset": ("fmu", pytest.approx(0.08290313946973066))}
    assert study.uncertain[1].distribution.sd == pytest.approx(0.05 / 1.959963984540054)
    assert any("filter.attack" in note and "not sampled" in note for note in study.notes)
    written = tomllib.loads(study.system.with_values({"ship.drift_angle_slope": 0.31}))
    assert written["ship"]["drift_angle_slope"] == 0.31
