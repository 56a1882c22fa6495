"""The study's files: results.csv (a row per run), band.csv (the heading difference's 5th,
50th and 95th percentiles over the samples, per condition, with the nominal run) and band.png."""

import csv
import math
import os

import numpy as np

PERCENTILES = (5, 50, 95)
METRICS = ("max_abs_heading_difference_deg", "final_heading_difference_deg", "body_depth_min_m",
           "body_depth_max_m", "towpoint_tension_max_N")
CONDITION_COLUMNS = (("speed", "m/s"), ("cable_payed_out", "m"), ("turn_rate", "rad/s"))
MAX_PANELS = 12


def number(value) -> str:
    """Shortest text that reads back as the same float ("" for a missing value)."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return ""
    return repr(float(value))


def condition_columns(study):
    """The condition columns that vary or are set (a csv maneuver's recorded ones are not)."""
    return [(name, unit) for name, unit in CONDITION_COLUMNS
            if any(getattr(c, name) is not None for c in study.conditions)]


def write_outputs(study, values, results, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    write_results(study, values, results, os.path.join(out_dir, "results.csv"))
    bands = band_rows(study, results)
    write_band(study, bands, os.path.join(out_dir, "band.csv"))
    plot_band(study, bands, os.path.join(out_dir, "band.png"))


def write_results(study, values, results, path):
    conditions = condition_columns(study)
    header = (["condition", "sample"] + [f"{u.name} [{u.unit}]" if u.unit else u.name for u in study.uncertain]
              + [f"{name} [{unit}]" for name, unit in conditions] + list(METRICS) + ["status", "error"])
    with open(path, "w", newline="", encoding="utf-8") as file:
        writer = csv.writer(file)
        writer.writerow(header)
        for key in sorted(results):
            result = results[key]
            condition = study.conditions[result.condition]
            writer.writerow([result.condition, "nominal" if result.sample < 0 else result.sample]
                            + [number(values[key][u.name]) for u in study.uncertain]
                            + [number(getattr(condition, name)) for name, _ in conditions]
                            + [number(getattr(result, metric)) for metric in METRICS]
                            + [result.status, result.error])


def band_rows(study, results):
    """Per condition: times [s], the percentiles [deg] over the samples that ran, the nominal run
    [deg] and the number of samples behind the percentiles."""
    times = np.arange(study.steps // round(study.output_interval / study.step) + 1) * study.output_interval
    bands = []
    for index in range(len(study.conditions)):
        traces = [results[(index, sample)].heading_difference_deg for sample in range(study.samples)
                  if results[(index, sample)].status != "failed"]
        if traces:
            percentiles = np.percentile(np.vstack(traces), PERCENTILES, axis=0)
        else:
            percentiles = np.full((len(PERCENTILES), len(times)), np.nan)
        bands.append((times, percentiles, results[(index, -1)].heading_difference_deg, len(traces)))
    return bands


def write_band(study, bands, path):
    conditions = condition_columns(study)
    with open(path, "w", newline="", encoding="utf-8") as file:
        writer = csv.writer(file)
        writer.writerow(["condition"] + [f"{name} [{unit}]" for name, unit in conditions]
                        + ["time [s]"] + [f"p{p} [deg]" for p in PERCENTILES] + ["nominal [deg]", "samples"])
        for index, (times, percentiles, nominal, count) in enumerate(bands):
            condition = study.conditions[index]
            fixed = [index] + [number(getattr(condition, name)) for name, _ in conditions]
            for k, time in enumerate(times):
                writer.writerow(fixed + [number(time)] + [number(p[k]) for p in percentiles]
                                + [number(nominal[k]), count])


def plot_band(study, bands, path):
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib import pyplot

    shown = bands[:MAX_PANELS]
    columns = min(3, len(shown))
    rows = math.ceil(len(shown) / columns)
    figure, axes = pyplot.subplots(rows, columns, figsize=(5.2 * columns, 3.6 * rows), squeeze=False,
                                   sharex=True, constrained_layout=True)
    for index, (times, percentiles, nominal, count) in enumerate(shown):
        axis = axes[index // columns][index % columns]
        low, median, high = percentiles
        axis.fill_between(times, low, high, color="tab:blue", alpha=0.25, linewidth=0,
                          label=f"5-95 % of {count} samples")
        axis.plot(times, median, color="tab:blue", linewidth=1.2, label="median")
        axis.plot(times, nominal, color="black", linewidth=1.0, linestyle="--", label="nominal")
        axis.set_title(study.conditions[index].label(), fontsize=10)
        axis.grid(True, alpha=0.3)
        axis.set_ylabel("heading difference [deg]")
        if index == 0:
            axis.legend(fontsize=8, loc="best")
    for index in range(len(shown), rows * columns):
        axes[index // columns][index % columns].set_visible(False)
    for axis in axes[-1]:
        axis.set_xlabel("time [s]")
    title = f"{study.mode} mode, {study.maneuver['kind']} maneuver"
    if len(bands) > MAX_PANELS:
        title += f" (first {MAX_PANELS} of {len(bands)} conditions)"
    figure.suptitle(title, fontsize=11)
    figure.savefig(path, dpi=110)
    pyplot.close(figure)
