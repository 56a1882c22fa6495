"""Shared fixtures of the Python tests: the packaged FMUs (FMI 2.0 and FMI 3.0) and the steady
physics called directly through the `towsim solve` command line (the same solver the FMU's
accurate mode runs)."""

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FMU_PATH = ROOT / "target" / "fmu" / "TowedSystem.fmu"
FMI3_FMU_PATH = ROOT / "target" / "fmu" / "TowedSystem-fmi3.fmu"

# docs/physics.md Sec. 2
KNOT = 1852.0 / 3600.0
FOOT = 0.3048
# The trials' operating point (docs/physics.md Sec. 12): 15 kn, 520 ft payed out.
TRIAL_SPEED = 15.0 * KNOT
TRIAL_CABLE_PAYED_OUT = 520.0 * FOOT
MODEL_DESCRIPTION = ROOT / "modelDescription" / "modelDescription.xml"


def choice_codes(name):
    """The codes of the choice parameter `name` by their names (docs/interface.md Sec. 2.2), read
    from the committed modelDescription.xml, which the FMU's variable table generates (a Rust test
    fails when the two drift): the description lists them as `1 = fast (meaning); 2 = ...`."""
    import re
    import xml.etree.ElementTree as ElementTree

    for variable in ElementTree.parse(MODEL_DESCRIPTION).getroot().iter("ScalarVariable"):
        if variable.get("name") == name:
            codes = re.findall(r"(-?\d+) = (\w+) \(", variable.get("description"))
            return {item: int(code) for code, item in codes}
    raise KeyError(name)


# Choice codes, from the one place they are defined (docs/interface.md Sec. 7).
_MODES = choice_codes("mode")
MODE_FAST, MODE_ACCURATE, MODE_DYNAMIC = _MODES["fast"], _MODES["accurate"], _MODES["dynamic"]
_SOURCES = choice_codes("turnRateSource")
TURN_RATE_FROM_HEADING, TURN_RATE_FROM_YAW_RATE = _SOURCES["heading"], _SOURCES["yawRate"]
FAST_HEADING_DIFFERENCE = choice_codes("fastHeadingDifference")
STEP = 0.2
# Every output the simulation tests record (docs/interface.md Sec. 2.4).
OUTPUTS = [
    "headingDifference",
    "headingDifferenceSymmetric",
    "body.heading",
    "turnRate",
    "body.depth",
    "body.trail",
    "body.crossTrail",
    "body.roll",
    "body.pitch",
    "body.yaw",
    "body.speed",
    "cable.towpointTension",
    "status",
]


@pytest.fixture(scope="session")
def fmu_path() -> str:
    if not FMU_PATH.exists():
        pytest.fail(f"{FMU_PATH} is missing: run `cargo xtask fmu` first (or `cargo xtask test`)")
    return str(FMU_PATH)


@pytest.fixture(scope="session")
def fmi3_fmu_path() -> str:
    if not FMI3_FMU_PATH.exists():
        pytest.fail(f"{FMI3_FMU_PATH} is missing: run `cargo xtask fmu` first (or `cargo xtask test`)")
    return str(FMI3_FMU_PATH)


def towsim_cli() -> Path:
    """The `towsim` binary: $TOWSIM_CLI (set by `cargo xtask test`) or the debug build."""
    path = Path(os.environ.get("TOWSIM_CLI", ROOT / "target" / "debug" / "towsim"))
    if not path.exists():
        pytest.fail(f"{path} is missing: run `cargo build -p towsim --bin towsim` (or `cargo xtask test`)")
    return path


def steady(turn_rate: float, cable_payed_out: float = TRIAL_CABLE_PAYED_OUT, speed: float = TRIAL_SPEED) -> dict:
    """The steady solution of the default system, SI, from `towsim solve --json`."""
    output = subprocess.run(
        [
            str(towsim_cli()),
            "solve",
            "--json",
            f"--speed={speed!r}m/s",
            f"--turn-rate={turn_rate!r}rad/s",
            f"--cable-payed-out={cable_payed_out!r}m",
        ],
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    return json.loads(output)


def fmpy_turn(fmu_path, mode, turn_start, stop, rate, names, step=STEP, integers=None, reals=None):
    """The reference run the other importers are compared with: fmpy's FMU2Slave with the time
    kept as fmpy's simulate_fmu keeps it (t = k h; each step the difference of two such times,
    so not always exactly h), straight at the trials' point with the yaw-rate source (and the
    start values `integers` and `reals` by name), then ship.yawRate = `rate` [rad/s] from
    `turn_start` [s] on; the values of `names` (Reals) at `stop` [s]."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    description = read_model_description(fmu_path)
    references = {v.name: v.valueReference for v in description.modelVariables}
    unzipdir = extract(fmu_path)
    slave = FMU2Slave(
        guid=description.guid,
        unzipDirectory=unzipdir,
        modelIdentifier=description.coSimulation.modelIdentifier,
        instanceName="reference",
    )
    slave.instantiate()
    try:
        slave.setupExperiment(startTime=0.0)
        slave.setInteger([references["mode"], references["turnRateSource"]], [mode, TURN_RATE_FROM_YAW_RATE])
        slave.setReal(
            [references["ship.speed"], references["cablePayedOut"], references["ship.yawRate"]],
            [TRIAL_SPEED, TRIAL_CABLE_PAYED_OUT, 0.0],
        )
        for name, value in (integers or {}).items():
            slave.setInteger([references[name]], [value])
        for name, value in (reals or {}).items():
            slave.setReal([references[name]], [value])
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        steps = round(stop / step)
        for k in range(steps):
            time, next_time = k * step, (k + 1) * step
            if time >= turn_start - 1e-9 * step:
                slave.setReal([references["ship.yawRate"]], [rate])
            slave.doStep(currentCommunicationPoint=time, communicationStepSize=next_time - time)
        values = slave.getReal([references[name] for name in names])
        slave.terminate()
    finally:
        slave.freeInstance()
        shutil.rmtree(unzipdir, ignore_errors=True)
    return dict(zip(names, values))


# The outputs the importer tests compare with fmpy's run (docs/interface.md Sec. 2.4).
COMPARED_OUTPUTS = [
    "headingDifference",
    "headingDifferenceSymmetric",
    "body.heading",
    "turnRate",
    "body.depth",
    "body.trail",
    "body.crossTrail",
    "body.roll",
    "body.pitch",
    "body.speed",
    "cable.towpointTension",
]
