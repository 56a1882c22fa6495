"""`towsim-study run STUDY.toml -o OUT [--fmu FMU] [--local N | --scheduler ADDRESS | --scheduler-file F]`"""

import argparse
import os
import sys
import tempfile
from pathlib import Path

from .interface import Interface
from .preflight import preflight
from .study import StudyError, load

DEFAULT_FMU = Path("target") / "fmu" / "TowedSystem.fmu"
MAX_FMU_BYTES = 1_000_000_000
CONNECT_TIMEOUT = 30  # s


def parser() -> argparse.ArgumentParser:
    main = argparse.ArgumentParser(prog="towsim-study", description="Uncertainty bands and scenario batteries "
                                   "of the towsim FMU on a Dask cluster.")
    commands = main.add_subparsers(dest="command", required=True)
    run = commands.add_parser("run", help="run a study file")
    run.add_argument("study", help="the study file (TOML)")
    run.add_argument("-o", "--output", required=True, help="directory for results.csv, band.csv, band.png")
    run.add_argument("--fmu", default=str(DEFAULT_FMU), help=f"the FMU (default: {DEFAULT_FMU})")
    cluster = run.add_mutually_exclusive_group()
    cluster.add_argument("--local", type=int, metavar="N", help="start a LocalCluster of N workers (the default: "
                         "one per core)")
    cluster.add_argument("--scheduler", metavar="ADDRESS", help="an existing cluster's scheduler, e.g. "
                         "tcp://10.0.0.5:8786")
    cluster.add_argument("--scheduler-file", metavar="FILE", help="the file `dask scheduler --scheduler-file` wrote")
    run.add_argument("--no-progress", action="store_true", help="no progress bar")
    return main


def main(argv=None) -> int:
    arguments = parser().parse_args(argv)
    fmu = Path(arguments.fmu)
    try:
        if fmu.stat().st_size > MAX_FMU_BYTES:
            return fail(f"--fmu {fmu}: larger than {MAX_FMU_BYTES} bytes")
        fmu_bytes = fmu.read_bytes()
        interface = Interface(fmu)
    except OSError as error:
        return fail(f"--fmu {fmu}: {error.strerror} (build it with `cargo xtask fmu`)")
    except Exception as error:
        return fail(f"--fmu {fmu}: not an FMU: {error}")
    if arguments.local is not None and not 1 <= arguments.local <= 1024:
        return fail(f"--local {arguments.local}: allowed 1 to 1024 workers")
    try:
        study = load(arguments.study, interface)
    except StudyError as error:
        return fail(f"{arguments.study}:\n  " + "\n  ".join(error.problems))

    for note in study.notes:
        print(f"towsim-study: note: {note}", file=sys.stderr)
    with tempfile.TemporaryDirectory(prefix="towsim-study-") as directory:
        problems = preflight(study, interface, fmu_bytes, directory)
    if problems is None:
        print(f"towsim-study: note: {fmu} has no binary for this machine; values are checked on the workers only",
              file=sys.stderr)
    elif problems:
        return fail(f"{arguments.study}:\n  " + "\n  ".join(problems))

    from distributed import Client, LocalCluster

    from .runner import run_study

    cluster = None
    try:
        if arguments.scheduler:
            client = Client(arguments.scheduler, timeout=CONNECT_TIMEOUT)
        elif arguments.scheduler_file:
            if not os.path.isfile(arguments.scheduler_file):
                return fail(f"--scheduler-file {arguments.scheduler_file}: no such file (`dask scheduler "
                            "--scheduler-file F` writes it)")
            client = Client(scheduler_file=arguments.scheduler_file, timeout=CONNECT_TIMEOUT)
    except (OSError, TimeoutError, ValueError) as error:
        given = arguments.scheduler or arguments.scheduler_file
        return fail(f"cannot reach the scheduler {given}: {error}")
    if not (arguments.scheduler or arguments.scheduler_file):
        workers = arguments.local or os.cpu_count() or 1
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                               dashboard_address=None)
        client = Client(cluster)
    try:
        summary = run_study(study, interface, fmu_bytes, client, arguments.output,
                            progress=not arguments.no_progress)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    print(f"towsim-study: {summary.runs} runs, {len(summary.failed)} failed; wrote results.csv, band.csv and "
          f"band.png to {arguments.output}")
    return 1 if summary.failed else 0


def fail(message: str) -> int:
    print(f"towsim-study: error: {message}", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
