"""Values the FMU itself rejects, found before a study runs: the FMU, unpacked in the client, is
initialised (not stepped) with every uncertain value at its nominal, then with each variable of
bounded range at its lowest and highest value. The system-file loader's and the FMU's own range
checks name what they reject."""

import os
from pathlib import Path

import fmpy

from .distributions import Uniform, Values
from .runner import NOMINAL, run_spec, sampled_values
from .simulation import UnpackedFmu, simulate
from .study import Study


def has_binary_here(fmu: UnpackedFmu) -> bool:
    binaries = Path(fmu.directory) / "binaries" / fmpy.platform
    return (binaries / f"{fmu.interface.model_identifier}{fmpy.sharedLibraryExtension}").exists()


def extremes(distribution):
    if isinstance(distribution, Uniform):
        return [distribution.low, distribution.high]
    if isinstance(distribution, Values):
        return sorted({min(distribution.values), max(distribution.values)})
    return []  # a normal distribution has no bounds to check


def preflight(study: Study, interface, fmu_bytes: bytes, directory) -> list | None:
    """The problems found (empty: none), or None where the FMU has no binary for this platform."""
    fmu = UnpackedFmu.from_bytes(fmu_bytes, os.path.join(directory, "fmu"))
    if not has_binary_here(fmu):
        return None
    nominal = sampled_values(study, NOMINAL)
    result = simulate(fmu, run_spec(study, interface, 0, NOMINAL, nominal, steps=0))
    if result.status == "failed":
        return [f"the nominal run (every uncertain value at its nominal): the FMU rejects it: {result.error}"]
    problems = []
    for uncertain in study.uncertain:
        for value in extremes(uncertain.distribution):
            values = dict(nominal, **{uncertain.name: value})
            result = simulate(fmu, run_spec(study, interface, 0, NOMINAL, values, steps=0))
            if result.status == "failed":
                problems.append(f'uncertain."{uncertain.name}": {uncertain.distribution.describe()} reaches '
                                f"{value!r}, which the FMU rejects: {result.error}")
    return problems
