"""A study on a Dask cluster: one task per run, results gathered as they come, in a fixed order
on disk whatever the order they came in."""

import sys
import uuid
from dataclasses import dataclass

import numpy as np
from distributed import as_completed
from tqdm import tqdm

from .distributions import sample_stream
from .outputs import write_outputs
from .simulation import FmuPlugin, RunResult, RunSpec, run_task
from .study import Study

NOMINAL = -1
IN_FLIGHT = 2000  # runs submitted and not yet back


@dataclass
class Summary:
    runs: int
    failed: list  # RunResult of every failed run, in (condition, sample) order
    results: dict  # (condition, sample) -> RunResult


def sampled_values(study: Study, sample: int) -> dict:
    """Each uncertain variable's value in `sample` (its nominal value for the nominal run)."""
    if sample == NOMINAL:
        return {u.name: u.distribution.nominal for u in study.uncertain}
    return {u.name: u.distribution.draw(sample_stream(study.seed, sample, u.name)) for u in study.uncertain}


def run_specs(study: Study, interface):
    """Every run of the study, with its sampled values: per condition the nominal run, then the
    samples."""
    for condition in range(len(study.conditions)):
        for sample in [NOMINAL, *range(study.samples)]:
            values = sampled_values(study, sample)
            yield values, run_spec(study, interface, condition, sample, values)


def run_spec(study: Study, interface, condition: int, sample: int, values: dict, steps=None) -> RunSpec:
    """The run of `condition` with the uncertain variables at `values` (all `study.steps` steps,
    or `steps`)."""
    integers = {"mode": interface.code("mode", study.mode)}
    booleans, reals, strings = {}, {}, {}
    for name, value in study.parameters.items():
        kind = interface.variables[name].type
        target = {"Boolean": booleans, "Integer": integers, "Enumeration": integers, "String": strings}.get(kind, reals)
        target[name] = value
    maneuver = study.maneuver_at(study.conditions[condition])
    integers["turnRateSource"] = interface.code("turnRateSource", "yawRate" if maneuver.turn_rate_from_yaw_rate
                                                else "heading")
    reals.update({u.name: values[u.name] for u in study.uncertain if u.target == "fmu"})
    system_values = {u.name: values[u.name] for u in study.uncertain if u.target == "system"}
    system_toml = study.system.with_values(system_values) if study.system is not None else None
    return RunSpec(condition, sample, maneuver, study.step, study.steps if steps is None else steps,
                   round(study.output_interval / study.step), integers, booleans, reals, strings, system_toml)


def run_study(study: Study, interface, fmu_bytes: bytes, client, out_dir, progress=True, on_result=None) -> Summary:
    """Runs `study` on `client`'s cluster and writes its outputs into `out_dir`.

    At most `IN_FLIGHT` runs are submitted at a time, so that a study of 10^5 runs keeps the
    scheduler's memory bounded. `on_result(result, done, total)` is called in the client as
    each run comes back."""
    plugin = FmuPlugin(fmu_bytes)
    client.register_plugin(plugin, name=plugin.name)
    total = len(study.conditions) * (study.samples + 1)
    # Keys name this submission and the run: a study submitted twice reuses nothing.
    study_key = uuid.uuid4().hex[:12]
    values, results, spec_of = {}, {}, {}
    runs = run_specs(study, interface)

    def submit_next(completed):
        for sampled, spec in runs:
            values[(spec.condition, spec.sample)] = sampled
            future = client.submit(run_task, spec, digest=plugin.digest, pure=False,
                                   key=f"towsim-run-{study_key}-{spec.condition}-{spec.sample}")
            spec_of[future.key] = spec
            completed.add(future)
            return

    completed = as_completed()
    for _ in range(min(IN_FLIGHT, total)):
        submit_next(completed)
    bar = tqdm(total=total, unit="run", disable=not progress, file=sys.stderr, dynamic_ncols=True,
               mininterval=0.1 if sys.stderr.isatty() else 10.0)
    failures = 0
    for future in completed:
        spec = spec_of.pop(future.key)
        try:
            result = future.result()
        except Exception as error:  # the task itself died (e.g. it killed every worker it ran on)
            result = failed(spec, f"{type(error).__name__}: {error}")
        future.release()
        submit_next(completed)
        results[(spec.condition, spec.sample)] = result
        if result.status == "failed":
            failures += 1
            bar.write(f"run failed: condition {spec.condition} ({study.conditions[spec.condition].label()}), "
                      f"sample {'nominal' if spec.sample == NOMINAL else spec.sample}: {result.error}", file=sys.stderr)
        bar.update()
        bar.set_postfix(failed=failures, refresh=False)
        if on_result is not None:
            on_result(result, len(results), total)
    bar.close()
    write_outputs(study, values, results, out_dir)
    failed_runs = [results[key] for key in sorted(results) if results[key].status == "failed"]
    return Summary(total, failed_runs, results)


def failed(spec: RunSpec, error: str) -> RunResult:
    nan = float("nan")
    return RunResult(spec.condition, spec.sample, "failed", error, nan, nan, nan, nan, nan,
                     np.full(spec.steps // spec.output_every + 1, nan), 0.0)
