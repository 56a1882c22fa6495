"""Throughput of towsim-study on one machine: runs per second with two Dask workers against one,
and the per-task overhead (scheduling, transfer, result handling) against the FMU run itself;
beside them, the same runs on a plain pool of one and two processes, for what the machine gives.

    python studies/bench/throughput.py [--fmu target/fmu/TowedSystem.fmu] [--runs 24] [--mode dynamic]

A benchmark, not a test: run it on an otherwise idle machine, once; it prints its numbers."""

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

from distributed import Client, LocalCluster

from towsim_study.interface import Interface
from towsim_study.runner import run_specs
from towsim_study.simulation import FmuPlugin, UnpackedFmu, run_task, simulate
from towsim_study.study import load

STUDY = """
mode = "{mode}"
samples = {samples}
seed = 1
[maneuver]
kind = "turn"
speed = "15kn"
cable_payed_out = "520ft"
turn_rate = "0.5deg/s"
start = "20s"
duration = "{duration}s"
[uncertain]
staticOffset = {{ normal = ["4.75deg", "0.5deg"] }}
"cable.normal_drag_coefficient" = {{ uniform = [0.03, 0.07] }}
"""
WARM_UP_RUNS = 2


def specs_of(arguments, interface, directory):
    path = Path(directory) / "bench.toml"
    path.write_text(STUDY.format(mode=arguments.mode, samples=arguments.runs - 1, duration=arguments.duration))
    return [spec for _, spec in run_specs(load(path, interface), interface)]


def on_cluster(workers, fmu_bytes, specs):
    """Wall time [s] of all `specs` on a LocalCluster of `workers`, and each task's own time [s]."""
    with LocalCluster(n_workers=workers, threads_per_worker=1, host="127.0.0.1", dashboard_address=None) as cluster, \
            Client(cluster) as client:
        plugin = FmuPlugin(fmu_bytes)
        client.register_plugin(plugin, name=plugin.name)
        client.gather(client.map(run_task, specs[:WARM_UP_RUNS * workers], digest=plugin.digest, pure=False))
        started = time.perf_counter()
        results = client.gather(client.map(run_task, specs, digest=plugin.digest, pure=False))
        wall = time.perf_counter() - started
    failed = [r for r in results if r.status == "failed"]
    if failed:
        sys.exit(f"bench: {len(failed)} runs failed, e.g. {failed[0].error}")
    return wall, [r.seconds for r in results]


_PROCESS_FMU = {}


def run_in_this_process(fmu_bytes_and_directory, spec):
    """`spec` in a plain worker process (no Dask), the FMU unpacked once per process."""
    fmu_bytes, directory = fmu_bytes_and_directory
    if "fmu" not in _PROCESS_FMU:
        _PROCESS_FMU["fmu"] = UnpackedFmu.from_bytes(fmu_bytes, os.path.join(directory, f"fmu-{os.getpid()}"))
    return simulate(_PROCESS_FMU["fmu"], spec).seconds


def on_processes(workers, fmu_bytes, specs, directory):
    """Wall time [s] of `specs` on a plain pool of `workers` processes: what the machine gives
    without Dask."""
    from concurrent.futures import ProcessPoolExecutor
    from functools import partial

    run = partial(run_in_this_process, (fmu_bytes, directory))
    with ProcessPoolExecutor(workers) as pool:
        list(pool.map(run, specs[:WARM_UP_RUNS * workers]))
        started = time.perf_counter()
        list(pool.map(run, specs))
        return time.perf_counter() - started


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu", default="target/fmu/TowedSystem.fmu")
    parser.add_argument("--runs", type=int, default=24)
    parser.add_argument("--mode", default="dynamic", choices=["fast", "accurate", "dynamic"])
    parser.add_argument("--duration", type=float, default=120.0, help="maneuver length [s] (0.2 s steps)")
    arguments = parser.parse_args()
    fmu_bytes = Path(arguments.fmu).read_bytes()
    interface = Interface(arguments.fmu)
    with tempfile.TemporaryDirectory() as directory:
        specs = specs_of(arguments, interface, directory)
        fmu = UnpackedFmu.from_bytes(fmu_bytes, str(Path(directory) / "fmu"))
        simulate(fmu, specs[0])
        started = time.perf_counter()
        own = [simulate(fmu, spec).seconds for spec in specs]
        in_process = time.perf_counter() - started
        plain_one = on_processes(1, fmu_bytes, specs, directory)
        plain_two = on_processes(2, fmu_bytes, specs, directory)
    one, one_tasks = on_cluster(1, fmu_bytes, specs)
    two, two_tasks = on_cluster(2, fmu_bytes, specs)
    runs = len(specs)
    print(f"load average (1, 5, 15 min) at the end: {', '.join(f'{x:.1f}' for x in os.getloadavg())} "
          f"on {os.cpu_count()} cores")
    per_run = statistics.median(own)
    print(f"{runs} {arguments.mode}-mode runs of {arguments.duration:g} s ({round(arguments.duration / 0.2)} steps)")
    print(f"  in this process, no Dask: {in_process:.2f} s, median run {per_run * 1e3:.1f} ms")
    print(f"  1 worker:  {one:.2f} s, {runs / one:.2f} runs/s, median task {statistics.median(one_tasks) * 1e3:.1f} ms")
    print(f"  2 workers: {two:.2f} s, {runs / two:.2f} runs/s, median task {statistics.median(two_tasks) * 1e3:.1f} ms")
    print(f"  speed-up 2 workers / 1: {one / two:.2f}x")
    print(f"  without Dask, a pool of 1 process: {plain_one:.2f} s, of 2: {plain_two:.2f} s, speed-up "
          f"{plain_one / plain_two:.2f}x (what this machine gives now)")
    overhead = one / runs - statistics.mean(one_tasks)
    print(f"  per-task overhead on 1 worker: {overhead * 1e3:.1f} ms "
          f"({100 * overhead / statistics.mean(one_tasks):.1f} % of the FMU run)")


if __name__ == "__main__":
    main()
