"""The FMU in ecos (ecospy), the other co-simulation engine of the Open Simulation Platform's
users: it ignores FMI 2.0 Enumerations too, and sets the choice parameters now that they are
Integers; each mode runs and follows an override of ship.yawRate mid-run (docs/interface.md
Secs. 2.2 and 10). The modes' agreement is checked once, in test_libcosim.py."""

import math

import pytest
from ecospy.EcosSimulation import EcosSimulation
from ecospy.EcosSimulationStructure import EcosSimulationStructure

from conftest import MODE_ACCURATE, MODE_DYNAMIC, MODE_FAST, STEP, TRIAL_CABLE_PAYED_OUT, TRIAL_SPEED, TURN_RATE_FROM_YAW_RATE

RATE = math.radians(0.5)


@pytest.mark.parametrize("mode", [MODE_FAST, MODE_ACCURATE, MODE_DYNAMIC])
def test_ecos_sets_the_mode_and_the_turn_follows_a_yaw_rate_override(fmu_path, mode):
    with EcosSimulationStructure() as structure:
        structure.add_model("towedSystem", fmu_path)
        structure.add_parameter_set(
            "trial",
            {
                "towedSystem::mode": mode,
                "towedSystem::turnRateSource": TURN_RATE_FROM_YAW_RATE,
                "towedSystem::ship.speed": TRIAL_SPEED,
                "towedSystem::cablePayedOut": TRIAL_CABLE_PAYED_OUT,
            },
        )
        with EcosSimulation(structure=structure, step_size=STEP) as simulation:
            simulation.init(parameter_set="trial")
            simulation.step_until(20.0)
            assert simulation.get_integer("towedSystem::mode") == mode
            assert abs(math.degrees(simulation.get_real("towedSystem::headingDifferenceSymmetric"))) < 0.01
            simulation.set_real("towedSystem::ship.yawRate", RATE)
            simulation.step_until(300.0)
            # The steady DH at 0.5 deg/s is about 16.4 deg (accurate mode).
            assert 10.0 < math.degrees(simulation.get_real("towedSystem::headingDifferenceSymmetric")) < 25.0
            assert simulation.get_real("towedSystem::turnRate") == pytest.approx(RATE, rel=1e-6)
            assert simulation.get_integer("towedSystem::status") == 0
            simulation.terminate()
