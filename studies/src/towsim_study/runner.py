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
    """Every run of the study: per condition the nominal run, then the samples."""
    integers = {"mode": interface.code("mode", study.mode)}
    booleans, reals, strings = {}, {}, {}
    for name, value in study.parameters.items():
        kind = interface.variables[name].type
        target = {"Boolean": booleans, "Integer": integers, "Enumeration": integers, "String": strings}.get(kind, reals)
        target[name] = value
    output_every = round(study.output_interval / study.step)
    for index, condition in enumerate(study.conditions):
        maneuver = study.maneuver_at(condition)
        source = "yawRate" if maneuver.turn_rate_from_yaw_rate else "heading"
        condition_integers = dict(integers, turnRateSource=interface.code("turnRateSource", source))
        for sample in [NOMINAL, *range(study.samples)]:
            values = sampled_values(study, sample)
            system_values = {u.name: values[u.name] for u in study.uncertain if u.target == "system"}
            fmu_values = {u.name: values[u.name] for u in study.uncertain if u.target == "fmu"}
            system_toml = study.system.with_values(system_values) if study.system is not None else None
            yield values, RunSpec(index, sample, maneuver, study.step, study.steps, output_every, condition_integers,
                                  booleans, dict(reals, **fmu_values), strings, system_toml)


def run_study(study: Study, interface, fmu_bytes: bytes, client, out_dir, progress=True, on_result=None) -> Summary:
    """Runs `study` on `client`'s cluster and writes its outputs into `out_dir`.

    `on_result(result, done, total)` is called in the client as each run comes back."""
    plugin = FmuPlugin(fmu_bytes)
    client.register_plugin(plugin, name=plugin.name)
    digest = plugin.digest
    values, specs = {}, []
    for sampled, spec in run_specs(study, interface):
        values[(spec.condition, spec.sample)] = sampled
        specs.append(spec)
    # Keys name this submission and the run: a study submitted twice reuses nothing.
    study_key = uuid.uuid4().hex[:12]
    keys = [f"towsim-run-{study_key}-{s.condition}-{s.sample}" for s in specs]
    futures = client.map(run_task, specs, digest=digest, key=keys, pure=False)
    spec_of = {future.key: spec for future, spec in zip(futures, specs)}
    results = {}
    bar = tqdm(total=len(specs), unit="run", disable=not progress, file=sys.stderr, dynamic_ncols=True)
    failures = 0
    for future in as_completed(futures):
        spec = spec_of[future.key]
        try:
            result = future.result()
        except Exception as error:  # the task itself died (e.g. it killed every worker it ran on)
            result = failed(spec, f"{type(error).__name__}: {error}")
        future.release()
        results[(spec.condition, spec.sample)] = result
        if result.status == "failed":
            failures += 1
            bar.write(f"run failed: condition {spec.condition} ({study.conditions[spec.condition].label()}), "
                      f"sample {'nominal' if spec.sample == NOMINAL else spec.sample}: {result.error}", file=sys.stderr)
        bar.update()
        bar.set_postfix(failed=failures, refresh=False)
        if on_result is not None:
            on_result(result, len(results), len(specs))
    bar.close()
    write_outputs(study, values, results, out_dir)
    failed_runs = [results[key] for key in sorted(results) if results[key].status == "failed"]
    return Summary(len(specs), failed_runs, results)


def failed(spec: RunSpec, error: str) -> RunResult:
    nan = float("nan")
    return RunResult(spec.condition, spec.sample, "failed", error, nan, nan, nan, nan, nan,
                     np.full(spec.steps // spec.output_every + 1, nan), 0.0)
