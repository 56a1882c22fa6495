"""One FMU run through fmpy: the work of one Dask task.

The FMU is unpacked once per worker (`FmuPlugin`, a Dask worker plugin that carries the FMU's
bytes to every worker, also to workers that join later); each worker thread keeps the FMU's
library loaded and instantiates a fresh FMU for each run, so no run sees another's state."""

import ctypes
import hashlib
import io
import math
import os
import shutil
import threading
import time
import zipfile
from dataclasses import dataclass

import numpy as np
from distributed import WorkerPlugin, get_worker
from fmpy import calloc, free
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

from .interface import Interface
from .maneuvers import INPUTS, Maneuver

# The FMU's status output (0 ok, 1 an input clamped, 2 a steady solve held its last values).
STATUS_NAMES = {0: "ok", 1: "clamped", 2: "held"}
RECORDED = ("headingDifference", "body.depth", "cable.towpointTension")
MAX_MESSAGES = 20
FMI2_ERROR = 3


@dataclass(frozen=True)
class RunSpec:
    """Everything one run needs, SI."""

    condition: int
    sample: int  # -1: the nominal run
    maneuver: Maneuver
    step: float  # s
    steps: int
    output_every: int  # steps between recorded heading differences
    integers: dict  # FMU variable name -> code
    booleans: dict
    reals: dict  # FMU parameters and held inputs
    strings: dict
    system_toml: str | None  # None: the FMU's systemFile as given in `strings` (or its default)


@dataclass
class RunResult:
    condition: int
    sample: int
    status: str  # ok, clamped, held, failed
    error: str
    max_abs_heading_difference_deg: float
    final_heading_difference_deg: float
    body_depth_min_m: float
    body_depth_max_m: float
    towpoint_tension_max_N: float
    heading_difference_deg: np.ndarray  # at every output interval, from t = 0
    seconds: float  # wall time of the FMU run, setup included


class FmuPlugin(WorkerPlugin):
    """Unpacks the FMU into the worker's local directory when the worker starts (or when the
    plugin is registered), once per worker."""

    def __init__(self, fmu_bytes: bytes):
        self.fmu_bytes = fmu_bytes
        self.digest = hashlib.sha256(fmu_bytes).hexdigest()
        self.name = plugin_name(self.digest)

    def setup(self, worker):
        self.fmu = UnpackedFmu.from_bytes(self.fmu_bytes, os.path.join(worker.local_directory, self.name))
        self.fmu_bytes = b""  # the unpacked copy is what the worker keeps


def plugin_name(digest: str) -> str:
    return f"towsim-fmu-{digest[:16]}"


class UnpackedFmu:
    """An FMU unpacked in a directory, with one loaded library per thread."""

    def __init__(self, directory: str):
        self.directory = directory
        self.interface = Interface(directory)
        self.threads = threading.local()

    @classmethod
    def from_bytes(cls, fmu_bytes: bytes, directory: str) -> "UnpackedFmu":
        if not os.path.exists(os.path.join(directory, "modelDescription.xml")):
            partial = f"{directory}.partial-{os.getpid()}-{threading.get_ident()}"
            with zipfile.ZipFile(io.BytesIO(fmu_bytes)) as archive:
                archive.extractall(partial)
            try:
                os.rename(partial, directory)
            except OSError:  # another process of the same machine got there first
                shutil.rmtree(partial, ignore_errors=True)
        return cls(directory)

    def system_file(self, text: str) -> str:
        """A system file with `text`, written once per content into the unpacked directory."""
        path = os.path.join(self.directory, f"system-{hashlib.sha256(text.encode()).hexdigest()[:20]}.toml")
        if not os.path.exists(path):
            partial = f"{path}.{os.getpid()}-{threading.get_ident()}"
            with open(partial, "w", encoding="utf-8") as file:
                file.write(text)
            os.replace(partial, path)
        return path

    def slave(self):
        """This thread's FMU (library loaded) and the list its logger appends to."""
        local = self.threads
        if not hasattr(local, "slave"):
            local.messages = []

            def logger(environment, instance, status, category, message):
                # Only errors: a run's failure text; warnings (clamped inputs) show in its status.
                if status >= FMI2_ERROR and len(local.messages) < MAX_MESSAGES:
                    local.messages.append((message or b"").decode(errors="replace"))

            callbacks = fmi2CallbackFunctions()
            callbacks.logger = fmi2CallbackLoggerTYPE(logger)
            callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
            callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
            addLoggerProxy(ctypes.byref(callbacks))
            local.callbacks, local.logger = callbacks, logger
            local.slave = FMU2Slave(guid=self.interface.guid, unzipDirectory=self.directory,
                                    modelIdentifier=self.interface.model_identifier,
                                    instanceName=f"study-{threading.get_ident()}")
        return local.slave, local.callbacks, local.messages


def run_task(spec: RunSpec, digest: str) -> RunResult:
    """The Dask task: `spec` on the FMU this worker unpacked."""
    fmu = get_worker().plugins[plugin_name(digest)].fmu
    return simulate(fmu, spec)


def simulate(fmu: UnpackedFmu, spec: RunSpec) -> RunResult:
    """Runs `spec`; a failure is returned as a result with the FMU's messages, not raised."""
    started = time.perf_counter()
    slave, callbacks, messages = fmu.slave()
    messages.clear()
    instantiated = False
    try:
        slave.instantiate(callbacks=callbacks, loggingOn=False)
        instantiated = True
        trace = run_steps(fmu, slave, spec)
        dh, depth, tension, status = trace
        recorded = np.degrees(dh[:: spec.output_every])
        bad = [name for name, values in (("headingDifference", dh), ("body.depth", depth),
                                         ("cable.towpointTension", tension)) if not np.all(np.isfinite(values))]
        if bad:
            raise RuntimeError(f"the FMU returned non-finite {', '.join(bad)}")
        return RunResult(spec.condition, spec.sample, STATUS_NAMES.get(int(status.max()), f"status {status.max()}"),
                         "", float(np.degrees(np.abs(dh).max())), float(np.degrees(dh[-1])), float(depth.min()),
                         float(depth.max()), float(tension.max()), recorded, time.perf_counter() - started)
    except Exception as error:  # an FMU error must not stop the study: it is this run's result
        detail = "; ".join(messages) if messages else ""
        text = str(error).rstrip(".") + (f": {detail}" if detail else "")
        nan = math.nan
        return RunResult(spec.condition, spec.sample, "failed", text, nan, nan, nan, nan, nan,
                         np.full(spec.steps // spec.output_every + 1, nan), time.perf_counter() - started)
    finally:
        if instantiated:
            slave.fmi2FreeInstance(slave.component)


def run_steps(fmu: UnpackedFmu, slave, spec: RunSpec):
    vr = fmu.interface.value_reference
    strings = dict(spec.strings)
    if spec.system_toml is not None:
        strings["systemFile"] = fmu.system_file(spec.system_toml)
    duration = spec.steps * spec.step
    slave.setupExperiment(startTime=0.0, stopTime=duration)
    for setter, values in ((slave.setInteger, spec.integers), (slave.setBoolean, spec.booleans),
                           (slave.setReal, spec.reals), (slave.setString, strings)):
        if values:
            setter([vr(name) for name in values], list(values.values()))
    times = np.arange(spec.steps + 1) * spec.step
    inputs = spec.maneuver.inputs_at(times)
    input_references = [vr(name) for name in INPUTS]
    input_rows = np.column_stack([inputs[name] for name in INPUTS]).tolist()
    output_references = [vr(name) for name in RECORDED]
    status_reference = [vr("status")]
    outputs = np.empty((spec.steps + 1, len(RECORDED)))
    status = np.empty(spec.steps + 1, dtype=np.int64)
    slave.setReal(input_references, input_rows[0])
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    outputs[0] = slave.getReal(output_references)
    status[0] = slave.getInteger(status_reference)[0]
    for k in range(spec.steps):
        # The inputs at the start of each step (the FMU holds them over the step).
        slave.setReal(input_references, input_rows[k])
        slave.doStep(times[k], spec.step)
        outputs[k + 1] = slave.getReal(output_references)
        status[k + 1] = slave.getInteger(status_reference)[0]
    slave.terminate()
    return outputs[:, 0], outputs[:, 1], outputs[:, 2], status
