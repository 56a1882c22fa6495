"""A study through a LocalCluster and through a scheduler and workers started as separate
processes gives the same files, bit for bit; a worker killed mid-study costs no sample; a run the
FMU rejects is reported with its sample and error while the others go on."""

import csv
import math
import os
import signal

import pytest

from conftest import EXAMPLES, towsim_study

# Dynamic mode (the mode studies need a cluster for), a turn entry at 15 kn, the shipped example
# calibration report (offset, current, faired-cable drag) and the body's side-force slope.
STUDY = f"""
mode = "dynamic"
samples = 7
seed = 11
output_interval = "2s"

[maneuver]
kind = "turn"
speed = "15kn"
cable_payed_out = "520ft"
turn_rate = "0.5deg/s"
start = "10s"
duration = "60s"

[conditions]
cable_payed_out = ["400ft", "520ft"]

[uncertain]
calibration_report = {str(EXAMPLES / "calibration-report.json")!r}
"body.side_force_slope" = {{ uniform = [-3.6, -2.4] }}
"""
RUNS = 2 * (7 + 1)


@pytest.fixture(scope="module")
def study_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("study") / "study.toml"
    path.write_text(STUDY)
    return path


@pytest.fixture(scope="module")
def local_run(study_file, fmu_path, tmp_path_factory):
    """The study through `--local 2`: its output directory."""
    out = tmp_path_factory.mktemp("local")
    done = towsim_study("run", study_file, "-o", out, "--fmu", fmu_path, "--local", 2, "--no-progress")
    assert done.returncode == 0, done.stderr
    return out


def read_rows(path):
    with open(path, newline="") as file:
        return list(csv.DictReader(file))


def test_a_local_cluster_gives_every_run_with_physical_results(local_run):
    rows = read_rows(local_run / "results.csv")
    assert [(row["condition"], row["sample"]) for row in rows] == [
        (str(c), s) for c in range(2) for s in ["nominal", *map(str, range(7))]
    ]
    assert all(row["status"] == "ok" and row["error"] == "" for row in rows)
    for row in rows:
        # A starboard turn: the body lags inside it, DH positive and growing (docs/physics: the
        # sign of the turn); the body tows deeper on more cable.
        assert 0.0 < float(row["final_heading_difference_deg"]) <= float(row["max_abs_heading_difference_deg"])
        assert 0.0 < float(row["body_depth_min_m"]) <= float(row["body_depth_max_m"])
    depth = {c: min(float(r["body_depth_min_m"]) for r in rows if r["condition"] == c) for c in "01"}
    assert depth["0"] < depth["1"]
    band = read_rows(local_run / "band.csv")
    assert len(band) == 2 * (60 // 2 + 1)
    for row in band:
        assert float(row["p5 [deg]"]) <= float(row["p50 [deg]"]) <= float(row["p95 [deg]"])
        assert row["samples"] == "7"
    ends = [row for row in band if row["time [s]"] == "60.0"]
    nominal = [row for row in rows if row["sample"] == "nominal"]
    for end, run in zip(ends, nominal):
        assert float(end["nominal [deg]"]) == float(run["final_heading_difference_deg"])
    assert (local_run / "band.png").stat().st_size > 10_000


def test_separate_scheduler_and_worker_processes_give_identical_files(local_run, study_file, fmu_path, cluster,
                                                                      tmp_path):
    scheduler_file, _, local_directories = cluster
    for _ in range(2):  # the same study twice: the FMU stays unpacked once per worker
        done = towsim_study("run", study_file, "-o", tmp_path, "--fmu", fmu_path, "--scheduler-file",
                            scheduler_file, "--no-progress")
        assert done.returncode == 0, done.stderr
        for name in ("results.csv", "band.csv"):
            assert (tmp_path / name).read_bytes() == (local_run / name).read_bytes(), name
    for directory in local_directories:
        unpacked = [path for path in directory.rglob("towsim-fmu-*") if path.is_dir()]
        assert len(unpacked) == 1, unpacked
        assert (unpacked[0] / "modelDescription.xml").exists()
        # Each run's system file, written on the worker from the base system and its samples.
        assert list(unpacked[0].glob("system-*.toml"))


def test_a_run_the_fmu_rejects_is_reported_and_the_others_complete(fmu_path, cluster, tmp_path):
    scheduler_file, _, _ = cluster
    study = tmp_path / "study.toml"
    study.write_text("""
mode = "accurate"
samples = 6
seed = 2
[maneuver]
kind = "straight"
speed = "15kn"
cable_payed_out = "520ft"
duration = "4s"
[uncertain]
# A tail below 0: samples 1 and 2 of this seed draw negative drag coefficients.
"cable.normal_drag_coefficient" = { normal = [0.05, 0.06] }
""")
    done = towsim_study("run", study, "-o", tmp_path / "out", "--fmu", fmu_path, "--scheduler-file", scheduler_file,
                        "--no-progress")
    assert done.returncode == 1
    rows = read_rows(tmp_path / "out" / "results.csv")
    assert len(rows) == 7
    bad = [row for row in rows if float(row["cable.normal_drag_coefficient"]) < 0.0]
    good = [row for row in rows if float(row["cable.normal_drag_coefficient"]) > 0.0]
    assert [row["sample"] for row in bad] == ["1", "2"] and len(good) == 5
    for row in bad:
        assert row["status"] == "failed"
        assert "cable.normal_drag_coefficient" in row["error"]  # the FMU's own message, passed on
        assert f"sample {row['sample']}:" in done.stderr
    assert all(row["status"] == "ok" and math.isfinite(float(row["body_depth_max_m"])) for row in good)
    assert "failed" in done.stdout and f"{len(bad)} failed" in done.stdout


def test_a_worker_killed_mid_study_costs_no_sample(local_run, study_file, fmu_path, interface, cluster, tmp_path):
    from distributed import Client

    from towsim_study.runner import run_study
    from towsim_study.study import load

    scheduler_file, workers, _ = cluster
    killed = []
    with Client(scheduler_file=str(scheduler_file)) as client:
        client.wait_for_workers(2, timeout=60)

        def kill_a_busy_worker(result, done, total):
            if done == 3:
                processing = client.processing()
                address = max(processing, key=lambda a: len(processing[a]))
                name = client.scheduler_info()["workers"][address]["name"]  # worker-I, started by `cluster`
                assert processing[address], "the worker to kill has tasks in hand"
                os.kill(workers[int(name.split("-")[1])].pid, signal.SIGKILL)
                killed.append(name)

        summary = run_study(load(study_file, interface), interface, fmu_path.read_bytes(), client, tmp_path,
                            progress=False, on_result=kill_a_busy_worker)
        assert len(client.scheduler_info()["workers"]) == 1
    assert killed
    assert summary.runs == RUNS and not summary.failed
    for name in ("results.csv", "band.csv"):
        assert (tmp_path / name).read_bytes() == (local_run / name).read_bytes(), name
