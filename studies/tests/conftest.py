"""Fixtures of the towsim-study tests: the packaged FMU, the `towsim` command line, and a Dask
cluster of a scheduler and two workers started as separate processes on the loopback address."""

import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "studies" / "examples"
FMU_PATH = Path(os.environ.get("TOWSIM_FMU", ROOT / "target" / "fmu" / "TowedSystem.fmu"))
CLUSTER_START_TIMEOUT = 60.0  # s


@pytest.fixture(scope="session")
def fmu_path() -> Path:
    if not FMU_PATH.exists():
        pytest.fail(f"{FMU_PATH} is missing: run `cargo xtask fmu` first (or `cargo xtask test`)")
    return FMU_PATH


@pytest.fixture(scope="session")
def interface(fmu_path):
    from towsim_study.interface import Interface

    return Interface(fmu_path)


def towsim_study(*arguments, cwd=None, timeout=300):
    """Runs the installed `towsim-study` command; returns the completed process."""
    command = shutil.which("towsim-study", path=str(Path(sys.executable).parent)) or "towsim-study"
    return subprocess.run([command, *map(str, arguments)], cwd=cwd, capture_output=True, text=True, timeout=timeout)


def dask_command(*arguments):
    return [str(Path(sys.executable).parent / "dask"), *arguments]


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    """`dask scheduler` and two `dask worker`s (no nanny: a killed worker stays dead), on
    127.0.0.1; yields the scheduler file, the worker processes and their local directories."""
    directory = tmp_path_factory.mktemp("cluster")
    scheduler_file = directory / "scheduler.json"
    quiet = dict(stdout=subprocess.DEVNULL, stderr=open(directory / "log.txt", "w"))
    processes = [subprocess.Popen(dask_command("scheduler", "--host", "127.0.0.1", "--port", "0",
                                               "--no-dashboard", "--scheduler-file", str(scheduler_file)), **quiet)]
    try:
        wait_for(lambda: scheduler_file.exists(), "the scheduler file")
        workers = [
            subprocess.Popen(dask_command("worker", "--scheduler-file", str(scheduler_file), "--host", "127.0.0.1",
                                          "--nthreads", "1", "--no-nanny", "--no-dashboard", "--name", f"worker-{i}",
                                          "--local-directory", str(directory / f"worker-{i}")), **quiet)
            for i in range(2)
        ]
        processes += workers
        from distributed import Client

        with Client(scheduler_file=str(scheduler_file), timeout=CLUSTER_START_TIMEOUT) as client:
            client.wait_for_workers(2, timeout=CLUSTER_START_TIMEOUT)
        yield scheduler_file, workers, [directory / f"worker-{i}" for i in range(2)]
    finally:
        for process in reversed(processes):
            if process.poll() is None:
                process.terminate()
        for process in processes:
            try:
                process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()


def wait_for(condition, what, timeout=CLUSTER_START_TIMEOUT):
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline:
            raise TimeoutError(f"{what} did not appear within {timeout} s")
        time.sleep(0.1)
