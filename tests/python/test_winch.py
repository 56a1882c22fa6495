"""The winch modes (`winch.mode`, docs/interface.md Sec. 5.9) in every mode through the importers:
fmpy with the FMI 2.0 and the FMI 3.0 FMU, and libcosim, each run giving what the winch's law
should (the depth or tension held, the rate run, the length as before) and the importers the
same answer. The controller's own figures are the simulation core's tests
(src/simulation/winch_tests.rs)."""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import (
    KNOT,
    MODE_ACCURATE,
    MODE_DYNAMIC,
    MODE_FAST,
    STEP,
    TRIAL_CABLE_PAYED_OUT,
    TRIAL_SPEED,
    choice_codes,
    fmpy_turn,
)
from test_libcosim import Run

WINCH = choice_codes("winch.mode")
OUTPUTS = ["body.depth", "cable.towpointTension", "cable.payedOut", "winch.speed", "headingDifference"]
# What each winch mode is given: its demand, and for rate mode the cable to start from.
DEPTH, TENSION, RATE, START = 60.0, 31_000.0, 0.3, 100.0
SETTINGS = {
    "length": {},
    "rate": {"winch.rate": RATE, "cablePayedOut": START},
    "tension": {"winch.tensionDemand": TENSION},
    "depth": {"winch.depthDemand": DEPTH},
}
STOP = 120.0


def speeding():
    """15 kn until 20 s, then speeding up to 16 kn by 80 s, straight: the body would rise."""
    rows = [(0.0, TRIAL_SPEED), (20.0, TRIAL_SPEED), (80.0, 16.0 * KNOT), (STOP, 16.0 * KNOT)]
    return np.array(rows, dtype=[("time", np.float64), ("ship.speed", np.float64)])


def fly(path, mode, winch):
    start = {"mode": mode, "winch.mode": WINCH[winch], "cablePayedOut": TRIAL_CABLE_PAYED_OUT}
    start.update(SETTINGS[winch])
    # Tension mode holds the tension at the ship's speed: the default tow's tension grows with
    # the square of the speed and only by some 45 N per metre of cable, so that a knot more
    # would take the winch to the drum's end (at the 0.05 m/s it closes on the steady length
    # at, docs/dynamic-model.md, "The winch"). It tows straight at 15 kn.
    return simulate_fmu(
        path,
        start_values=start,
        input=None if winch == "tension" else speeding(),
        output=OUTPUTS + ["winch.overTension"],
        stop_time=STOP,
        output_interval=STEP,
    )


def check_the_law(result, winch, mode):
    """What the winch mode gives at the end of the run."""
    end = result[-1]
    if winch == "length":
        assert np.all(result["cable.payedOut"] == TRIAL_CABLE_PAYED_OUT)
        assert np.all(result["winch.speed"] == 0.0)
    elif winch == "rate":
        # From a standstill at 0.5 m/s^2 to 0.3 m/s: 0.1 and 0.2 m/s over the first two 0.2 s
        # steps (0.06 m behind), then steady.
        assert end["cable.payedOut"] == pytest.approx(START + RATE * STOP - 0.06, abs=1e-6)
        assert end["winch.speed"] == pytest.approx(RATE, abs=1e-9)
    elif winch == "depth":
        # Faster, the body would rise: the winch pays out.
        assert end["body.depth"] == pytest.approx(DEPTH, abs=0.5), mode
        assert result["cable.payedOut"][-1] > result["cable.payedOut"][0]
    else:
        assert np.max(np.abs(result["cable.towpointTension"] / TENSION - 1.0)) < 0.005, mode
    assert not np.any(result["winch.overTension"])


@pytest.mark.parametrize("winch", list(SETTINGS))
@pytest.mark.parametrize("mode", [MODE_FAST, MODE_ACCURATE, MODE_DYNAMIC])
def test_each_winch_mode_runs_in_every_mode_and_both_fmis_agree(fmu_path, fmi3_fmu_path, mode, winch):
    fmi2, fmi3 = fly(fmu_path, mode, winch), fly(fmi3_fmu_path, mode, winch)
    check_the_law(fmi2, winch, mode)
    for name in OUTPUTS:
        reference = fmi2[name]
        scale = np.maximum(1.0, np.abs(reference))
        assert np.max(np.abs(fmi3[name] - reference) / scale) <= 1e-12, name
    assert np.all(fmi3["winch.overTension"] == fmi2["winch.overTension"])


@pytest.mark.parametrize("winch", ["rate", "tension", "depth"])
@pytest.mark.parametrize("mode", [MODE_FAST, MODE_ACCURATE, MODE_DYNAMIC])
def test_libcosim_gives_fmpys_winch_in_every_mode(fmu_path, mode, winch):
    # A 1 deg/s turn from 20 s, as test_libcosim's runs, with the winch mode set.
    rate, turn_start, stop = math.radians(1.0), 20.0, 100.0
    integers = {"winch.mode": WINCH[winch]}
    reals = dict(SETTINGS[winch])
    run = Run(fmu_path, mode)
    for name, value in integers.items():
        assert run.execution.integer_initial_value(run.slave, run.references[name], value)
    for name, value in reals.items():
        assert run.execution.real_initial_value(run.slave, run.references[name], value)
    run.until(turn_start)
    run.override("ship.yawRate", rate)
    run.until(stop)
    reference = fmpy_turn(fmu_path, mode, turn_start, stop, rate, OUTPUTS, integers=integers, reals=reals)
    for name in OUTPUTS:
        assert run.real(name) == pytest.approx(reference[name], rel=1e-9, abs=1e-12), name
    if winch == "depth":
        assert reference["body.depth"] == pytest.approx(DEPTH, abs=1.0)
