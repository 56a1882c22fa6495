"""An FMU state that travels between processes (docs/interface.md Sec. 5.6): serialized by fmpy in
one Python process, deserialized in a fresh one, it continues bit-identically in every mode, with
the winch by length and holding a depth (its law's state travels with it, Sec. 5.9).

Each side runs as its own interpreter (this file run as a script: `save` or `resume`), so nothing
but the serialized bytes passes from one to the other."""

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import MODE_ACCURATE, MODE_DYNAMIC, MODE_FAST, OUTPUTS, STEP, choice_codes

# A turn entry steered by ship.heading: 20 s straight, then 0.8 deg/s; the state is saved 40 s
# in and the continuation flown for 30 s.
SAVE_STEPS, CONTINUE_STEPS = 200, 150
RATE = math.radians(0.8)
# Every Real output (the recorded outputs but `status`), and the winch's.
REALS = [name for name in OUTPUTS if name != "status"] + ["cable.payedOut", "winch.speed"]
WINCH = choice_codes("winch.mode")
# The depth the winch holds in depth mode [m].
DEPTH = 60.0


def heading(time):
    return RATE * max(0.0, time - 20.0)


def start(fmu_path, mode, name, winch=None):
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    model = read_model_description(fmu_path)
    slave = FMU2Slave(
        guid=model.guid,
        unzipDirectory=extract(fmu_path),
        modelIdentifier=model.coSimulation.modelIdentifier,
        instanceName=name,
    )
    references = {v.name: v.valueReference for v in model.modelVariables}
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.setInteger([references["mode"]], [mode])
    if winch is not None:
        slave.setInteger([references["winch.mode"]], [winch])
        slave.setReal([references["winch.depthDemand"]], [DEPTH])
    slave.setReal([references["ship.heading"]], [heading(0.0)])
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    return slave, references


def fly(slave, references, first, steps):
    """Steps `first` to `first + steps`; each step's outputs as the hex of their bits."""
    rows = []
    for step in range(first, first + steps):
        time = step * STEP
        slave.setReal([references["ship.heading"]], [heading(time + STEP)])
        slave.doStep(currentCommunicationPoint=time, communicationStepSize=STEP)
        values = slave.getReal([references[name] for name in REALS])
        rows.append([value.hex() for value in values])
    return rows


def save(fmu_path, mode, winch, state_file):
    """Flies to the save step with the winch in `winch`, writes the serialized state, prints the
    continuation."""
    slave, references = start(fmu_path, mode, "saving", winch)
    fly(slave, references, 0, SAVE_STEPS)
    state = slave.getFMUstate()
    Path(state_file).write_bytes(bytes(slave.serializeFMUstate(state)))
    slave.freeFMUstate(state)
    print(json.dumps(fly(slave, references, SAVE_STEPS, CONTINUE_STEPS)))
    slave.terminate()
    slave.freeInstance()


def resume(fmu_path, mode, _winch, state_file):
    """A fresh instance, started in another mode and length mode, continued from the state file
    (which holds the parameters, the winch's mode among them)."""
    slave, references = start(fmu_path, MODE_FAST if mode != MODE_FAST else MODE_ACCURATE, "resuming")
    state = slave.deSerializeFMUstate(Path(state_file).read_bytes())
    slave.setFMUstate(state)
    slave.freeFMUstate(state)
    print(json.dumps(fly(slave, references, SAVE_STEPS, CONTINUE_STEPS)))
    slave.terminate()
    slave.freeInstance()


def in_fresh_process(task, fmu_path, mode, winch, state_file):
    result = subprocess.run(
        [sys.executable, __file__, task, fmu_path, str(mode), str(winch), str(state_file)],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert result.returncode == 0, f"{task} failed:\n{result.stderr}"
    return json.loads(result.stdout.strip().splitlines()[-1])


@pytest.mark.parametrize("winch", ["length", "depth"])
@pytest.mark.parametrize("mode_name", ["fast", "accurate", "dynamic"])
def test_a_state_serialized_in_one_process_continues_bit_identically_in_a_fresh_one(
    fmu_path, tmp_path, mode_name, winch
):
    mode = {"fast": MODE_FAST, "accurate": MODE_ACCURATE, "dynamic": MODE_DYNAMIC}[mode_name]
    state_file = tmp_path / "state.bin"
    saved = in_fresh_process("save", fmu_path, mode, WINCH[winch], state_file)
    resumed = in_fresh_process("resume", fmu_path, mode, WINCH[winch], state_file)
    assert len(saved) == CONTINUE_STEPS
    first_difference = next((k for k, (a, b) in enumerate(zip(saved, resumed)) if a != b), None)
    assert first_difference is None, f"{mode_name}, {winch}: the fresh process differs from step {first_difference} on"
    # The turn goes on after the save: the continuation is no constant that any state gives.
    assert saved[0] != saved[-1]


if __name__ == "__main__":
    task, fmu, mode, winch, state = sys.argv[1:]
    {"save": save, "resume": resume}[task](fmu, int(mode), int(winch), state)
