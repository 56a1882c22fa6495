"""The FMU in the Open Simulation Platform's co-simulation engine, libcosim (through libcosimpy):
every choice parameter reaches it (they are Integers; libcosim ignores FMI 2.0 Enumerations),
each mode runs with an override of ship.yawRate mid-run, the modes agree in the steady part of
the turn, each gives the hydrophone array's heading and position as FMI 2.0 scalars, and the FMU's OspModelDescription.xml and example OspSystemStructure.xml load
(docs/interface.md Secs. 2.2, 2.8 and 10)."""

import math
import shutil
import zipfile

import pytest
from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimManipulator import CosimManipulator
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from conftest import (
    COMPARED_OUTPUTS,
    MODE_ACCURATE,
    MODE_DYNAMIC,
    MODE_FAST,
    STEP,
    TRIAL_CABLE_PAYED_OUT,
    TRIAL_SPEED,
    TURN_RATE_FROM_YAW_RATE,
    fmpy_turn,
)

NANOSECONDS = 1_000_000_000
# The turn: straight tow, then ship.yawRate overridden to 0.5 deg/s from TURN_START on.
TURN_START, STOP = 20.0, 300.0
RATE = math.radians(0.5)


def nanoseconds(seconds):
    return round(seconds * NANOSECONDS)


def variables(execution, slave):
    return {v.name.decode(): v for v in execution.slave_variables(slave)}


class Run:
    """One libcosim execution of the FMU as a local slave, with a last-value observer and an
    override manipulator."""

    def __init__(self, fmu_path, mode):
        self.execution = CosimExecution.from_step_size(step_size=nanoseconds(STEP))
        self.slave = self.execution.add_local_slave(CosimLocalSlave(fmu_path=fmu_path, instance_name="towedSystem"))
        assert self.slave >= 0, "libcosim refused the FMU"
        self.references = {name: v.reference for name, v in variables(self.execution, self.slave).items()}
        self.observer = CosimObserver.create_last_value()
        self.manipulator = CosimManipulator.create_override()
        assert self.execution.add_observer(self.observer)
        assert self.execution.add_manipulator(self.manipulator)
        for name, value in [("mode", mode), ("turnRateSource", TURN_RATE_FROM_YAW_RATE)]:
            assert self.execution.integer_initial_value(self.slave, self.references[name], value)
        for name, value in [("ship.speed", TRIAL_SPEED), ("cablePayedOut", TRIAL_CABLE_PAYED_OUT), ("ship.yawRate", 0.0)]:
            assert self.execution.real_initial_value(self.slave, self.references[name], value)

    def until(self, time):
        assert self.execution.simulate_until(nanoseconds(time)), f"libcosim failed before {time} s"

    def real(self, name):
        return self.observer.last_real_values(self.slave, [self.references[name]])[0]

    def integer(self, name):
        return self.observer.last_integer_values(self.slave, [self.references[name]])[0]

    def override(self, name, value):
        assert self.manipulator.slave_real_values(self.slave, [self.references[name]], [value])


def test_every_choice_parameter_reaches_libcosim_as_an_integer(fmu_path):
    execution = CosimExecution.from_step_size(step_size=nanoseconds(STEP))
    slave = execution.add_local_slave(CosimLocalSlave(fmu_path=fmu_path, instance_name="towedSystem"))
    found = variables(execution, slave)
    for name in ["mode", "turnRateSource", "fastHeadingDifference"]:
        assert name in found, f"libcosim does not see {name}"
        assert CosimVariableType(found[name].type) == CosimVariableType.INTEGER


@pytest.fixture(scope="module")
def turns(fmu_path):
    """Each mode through the turn: DH (Version A) before the override and at the end, the
    status at the end, and the turn rate the model used."""
    results = {}
    for mode in (MODE_FAST, MODE_ACCURATE, MODE_DYNAMIC):
        run = Run(fmu_path, mode)
        run.until(TURN_START)
        before = run.real("headingDifferenceSymmetric")
        assert run.integer("mode") == mode
        run.override("ship.yawRate", RATE)
        run.until(STOP)
        results[mode] = {
            "before": before,
            "after": run.real("headingDifferenceSymmetric"),
            "turnRate": run.real("turnRate"),
            "status": run.integer("status"),
        }
        results[mode].update({name: run.real(name) for name in ARRAY_OUTPUTS + COMPARED_OUTPUTS})
    return results


ARRAY_OUTPUTS = ["array.heading", "array.centreHeading", "array.headingDifference", "array.head.depth",
                 "array.tail.depth", "array.head.trail", "array.head.crossTrail", "array.tail.trail",
                 "array.tail.crossTrail"]


@pytest.mark.parametrize("mode", [MODE_FAST, MODE_ACCURATE, MODE_DYNAMIC])
def test_each_mode_turns_when_ship_yaw_rate_is_overridden_mid_run(turns, mode):
    result = turns[mode]
    # Straight tow before the override (the default system is symmetric: DH 0), a starboard
    # turn after it: the steady DH at 0.5 deg/s is about 15 deg (README: 8.6 deg at 0.25 deg/s,
    # 31.6 deg at 1 deg/s).
    assert abs(math.degrees(result["before"])) < 0.01
    assert 10.0 < math.degrees(result["after"]) < 25.0
    assert result["turnRate"] == pytest.approx(RATE, rel=1e-6)
    assert result["status"] == 0


def test_modes_agree_in_the_steady_part_of_the_turn(turns):
    accurate = math.degrees(turns[MODE_ACCURATE]["after"])
    dynamic = math.degrees(turns[MODE_DYNAMIC]["after"])
    fast = math.degrees(turns[MODE_FAST]["after"])
    # The time-domain model settles on its own (slightly elastic) lines' steady solution
    # (src/simulation/tests.rs: within 0.5 deg of accurate mode); fast mode's paper form is within
    # 0.67 deg of the solver on the validation grid (README, Modes).
    assert dynamic == pytest.approx(accurate, abs=0.5)
    assert fast == pytest.approx(accurate, abs=0.9)


@pytest.mark.parametrize("mode", [MODE_FAST, MODE_ACCURATE, MODE_DYNAMIC])
def test_libcosim_gives_fmpys_run_in_every_mode(fmu_path, turns, mode):
    # The same turn through fmpy (conftest.fmpy_turn): libcosim's clock counts whole
    # nanoseconds, so its steps are differences of n / 1e9 s, and fmpy's are differences of
    # k h; the FMU takes a step within 1e-9 of a whole number of internal steps as that many
    # (src/dynamic/model.rs), so every mode gives the same outputs to 1e-9 (measured: equal
    # to the last bit; dynamic mode's tension was 2.98 N apart before, issue 30).
    reference = fmpy_turn(fmu_path, mode, TURN_START, STOP, RATE, COMPARED_OUTPUTS)
    for name in COMPARED_OUTPUTS:
        assert turns[mode][name] == pytest.approx(reference[name], rel=1e-9, abs=1e-12), name


def test_example_system_structure_and_variable_groups_load_and_run(fmu_path, tmp_path):
    # The layout the FMU's documentation describes: the example system structure and the
    # variable groups beside the FMU (libcosim reads <modelName>_OspModelDescription.xml there
    # and refuses a file it cannot parse).
    shutil.copy(fmu_path, tmp_path / "TowedSystem.fmu")
    with zipfile.ZipFile(fmu_path) as archive:
        (tmp_path / "OspSystemStructure.xml").write_bytes(archive.read("documentation/OspSystemStructure.xml"))
        (tmp_path / "TowedSystem_OspModelDescription.xml").write_bytes(archive.read("OspModelDescription.xml"))
    execution = CosimExecution.from_osp_config_file(str(tmp_path / "OspSystemStructure.xml"))
    slave = execution.slave_index_from_instance_name("towedSystem")
    references = {name: v.reference for name, v in variables(execution, slave).items()}
    observer = CosimObserver.create_last_value()
    manipulator = CosimManipulator.create_override()
    assert execution.add_observer(observer)
    assert execution.add_manipulator(manipulator)
    assert execution.simulate_until(nanoseconds(10.0))
    assert observer.last_integer_values(slave, [references["mode"]]) == [MODE_DYNAMIC]
    assert observer.last_integer_values(slave, [references["turnRateSource"]]) == [TURN_RATE_FROM_YAW_RATE]
    assert manipulator.slave_real_values(slave, [references["ship.yawRate"]], [RATE])
    assert execution.simulate_until(nanoseconds(60.0))
    [dh] = observer.last_real_values(slave, [references["headingDifferenceSymmetric"]])
    assert math.degrees(dh) > 5.0


def test_libcosim_connects_towed_systems_by_variable_group(fmu_path, tmp_path):
    # A VariableGroupConnection resolved through OspModelDescription.xml: the second towed
    # system is steered by the turn rate the first one reports (AngularVelocity "turnRate",
    # an output, to AngularVelocity "ship.yawRate", an input).
    shutil.copy(fmu_path, tmp_path / "TowedSystem.fmu")
    with zipfile.ZipFile(fmu_path) as archive:
        (tmp_path / "TowedSystem_OspModelDescription.xml").write_bytes(archive.read("OspModelDescription.xml"))
    initial = "".join(
        f'<InitialValue variable="{name}"><{kind} value="{value}"/></InitialValue>'
        for name, kind, value in [
            ("mode", "Integer", MODE_ACCURATE),
            ("turnRateSource", "Integer", TURN_RATE_FROM_YAW_RATE),
            ("turnFilter", "Boolean", "false"),
        ]
    )
    (tmp_path / "OspSystemStructure.xml").write_text(
        f"""<?xml version="1.0" encoding="UTF-8"?>
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <BaseStepSize>{STEP}</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="lead" source="TowedSystem.fmu"><InitialValues>{initial}</InitialValues></Simulator>
    <Simulator name="follower" source="TowedSystem.fmu"><InitialValues>{initial}</InitialValues></Simulator>
  </Simulators>
  <Connections>
    <VariableGroupConnection>
      <VariableGroup simulator="lead" name="turnRate"/>
      <VariableGroup simulator="follower" name="ship.yawRate"/>
    </VariableGroupConnection>
  </Connections>
</OspSystemStructure>
"""
    )
    execution = CosimExecution.from_osp_config_file(str(tmp_path / "OspSystemStructure.xml"))
    lead = execution.slave_index_from_instance_name("lead")
    follower = execution.slave_index_from_instance_name("follower")
    lead_references = {name: v.reference for name, v in variables(execution, lead).items()}
    follower_references = {name: v.reference for name, v in variables(execution, follower).items()}
    observer = CosimObserver.create_last_value()
    manipulator = CosimManipulator.create_override()
    assert execution.add_observer(observer)
    assert execution.add_manipulator(manipulator)
    assert execution.simulate_until(nanoseconds(STEP))
    assert manipulator.slave_real_values(lead, [lead_references["ship.yawRate"]], [RATE])
    assert execution.simulate_until(nanoseconds(10.0))
    [follower_rate] = observer.last_real_values(follower, [follower_references["ship.yawRate"]])
    assert follower_rate == pytest.approx(RATE, rel=1e-9)


@pytest.mark.parametrize("mode", [MODE_FAST, MODE_ACCURATE, MODE_DYNAMIC])
def test_each_mode_gives_the_hydrophone_array_as_fmi2_scalars(turns, mode):
    result = turns[mode]
    # docs/interface.md Sec. 2.8: in a starboard turn the array lags the body (a larger heading
    # difference) and runs inside the turn, its tail further in; ship.heading stays 0 here (the
    # yaw-rate source), so array.heading = -array.headingDifference.
    assert result["array.headingDifference"] > result["after"] > 0
    assert result["array.heading"] == pytest.approx(-result["array.headingDifference"], abs=1e-12)
    assert abs(result["array.centreHeading"] - result["array.heading"]) < math.radians(1.0)
    assert result["array.tail.crossTrail"] > result["array.head.crossTrail"] > 0
    assert result["array.tail.trail"] > result["array.head.trail"] > 0
    assert result["array.head.depth"] > 10 and result["array.tail.depth"] > 10
    accurate = turns[MODE_ACCURATE]
    assert math.degrees(result["array.headingDifference"]) == pytest.approx(
        math.degrees(accurate["array.headingDifference"]), abs=1.0)
