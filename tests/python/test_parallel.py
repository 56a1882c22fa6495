"""Several instances in one libcosim execution (docs/interface.md Sec. 5.5): eight towed systems,
the three modes mixed, each with its own speed, cable and yaw-rate manoeuvre, stepped together by
libcosim's fixed-step algorithm (which steps the simulators of a step on its worker threads),
give bit for bit what each gives alone in an execution of its own."""

import math

from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimManipulator import CosimManipulator
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from conftest import FOOT, KNOT, MODE_ACCURATE, MODE_DYNAMIC, MODE_FAST, OUTPUTS, STEP, TURN_RATE_FROM_YAW_RATE

NANOSECONDS = 1_000_000_000
INSTANCES, STEPS = 8, 250
REALS = [name for name in OUTPUTS if name != "status"]


def manoeuvre(k):
    """Instance k's mode, initial values and yaw-rate changes (step, rad/s)."""
    sign = 1.0 if k % 2 == 0 else -1.0
    return {
        "mode": (MODE_FAST, MODE_ACCURATE, MODE_DYNAMIC)[k % 3],
        "ship.speed": (10.0 + k) * KNOT,
        "cablePayedOut": (400.0 + 20.0 * k) * FOOT,
        "rates": [(20 + 5 * k, sign * math.radians(0.3 + 0.1 * k)), (150, -sign * math.radians(0.25))],
    }


def run(fmu_path, instances):
    """One execution with a slave per instance; per instance, the outputs after every step."""
    execution = CosimExecution.from_step_size(step_size=round(STEP * NANOSECONDS))
    observer = CosimObserver.create_last_value()
    manipulator = CosimManipulator.create_override()
    assert execution.add_observer(observer)
    assert execution.add_manipulator(manipulator)
    slaves = {}
    for k in instances:
        slave = execution.add_local_slave(CosimLocalSlave(fmu_path=fmu_path, instance_name=f"towed{k}"))
        assert slave >= 0, "libcosim refused the FMU"
        references = {v.name.decode(): v.reference for v in execution.slave_variables(slave)}
        plan = manoeuvre(k)
        assert execution.integer_initial_value(slave, references["mode"], plan["mode"])
        assert execution.integer_initial_value(slave, references["turnRateSource"], TURN_RATE_FROM_YAW_RATE)
        for name in ["ship.speed", "cablePayedOut"]:
            assert execution.real_initial_value(slave, references[name], plan[name])
        assert execution.real_initial_value(slave, references["ship.yawRate"], 0.0)
        slaves[k] = (slave, references, dict(plan["rates"]))
    rows = {k: [] for k in instances}
    for step in range(STEPS):
        for k, (slave, references, rates) in slaves.items():
            if step in rates:
                assert manipulator.slave_real_values(slave, [references["ship.yawRate"]], [rates[step]])
        assert execution.simulate_until(round((step + 1) * STEP * NANOSECONDS)), f"libcosim failed at step {step}"
        for k, (slave, references, _) in slaves.items():
            reals = observer.last_real_values(slave, [references[name] for name in REALS])
            [status] = observer.last_integer_values(slave, [references["status"]])
            rows[k].append((tuple(value.hex() for value in reals), status))
    return rows


def test_eight_instances_in_one_execution_give_bit_for_bit_what_each_gives_alone(fmu_path):
    together = run(fmu_path, range(INSTANCES))
    for k in range(INSTANCES):
        [alone] = run(fmu_path, [k]).values()
        first_difference = next((s for s, (a, b) in enumerate(zip(alone, together[k])) if a != b), None)
        assert first_difference is None, f"instance {k} (mode {manoeuvre(k)['mode']}) differs from step {first_difference} on"
    # Each flew its own manoeuvre: no two instances gave the same outputs.
    finals = {together[k][-1][0] for k in range(INSTANCES)}
    assert len(finals) == INSTANCES
