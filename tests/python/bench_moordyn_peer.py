"""Speed of towsim's dynamic mode against MoorDyn v2 on the peer case (moordyn_peer.py;
docs/dynamic-model.md, "Against MoorDyn"), both in this one process, run after run: the same 200 s
(20 s straight at 15 kn, then a 1 deg/s turn) from the same nodes, and for each code the model
seconds it computes per second of real time, and towsim's against MoorDyn's.

    .venv/bin/python tests/python/bench_moordyn_peer.py [--fmu target/fmu/TowedSystem-fmi3.fmu]
        [--repeats 5] [--moordyn-step 0.001]

towsim runs its default, implicit scheme (SDIRK2 at 0.1 s): the FMU has no choice of scheme, and
its explicit reference (`DynamicOptions::scheme`) is reachable from Rust only, where
`cargo bench --bench dynamic` times the two side by side. MoorDyn runs RK2 at `--moordyn-step`,
by default 1.2 ms, its largest stable step on this case (at 1.25 ms its axial waves grow: the body
5 cm off by the end; the test runs it at 1 ms), its fairlead prescribed every 0.1 s. towsim's start (the steady solve and its settling run before time 0) is timed
apart; MoorDyn's start is a state file it reads.

A benchmark, not a test: run it on an otherwise idle machine; it prints its numbers (medians of
the repeats, and each run's)."""

import argparse
import os
import statistics
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from moordyn_peer import run_both  # noqa: E402

TURN_START = 20.0  # s
DURATION = 200.0  # s
LARGEST_STABLE_MOORDYN_STEP = 1.2e-3  # s


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmu", default=str(HERE.parents[1] / "target" / "fmu" / "TowedSystem-fmi3.fmu"))
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--moordyn-step", type=float, default=LARGEST_STABLE_MOORDYN_STEP)
    args = parser.parse_args()
    print(f"load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}; {DURATION:.0f} s of model time a run")
    towsim, moordyn, ratios, starts = [], [], [], []
    for run in range(args.repeats):
        _, _, seconds = run_both(args.fmu, TURN_START, DURATION, args.moordyn_step)
        towsim.append(DURATION / seconds["towsim"])
        moordyn.append(DURATION / seconds["moordyn"])
        ratios.append(seconds["moordyn"] / seconds["towsim"])
        starts.append(seconds["towsim start"])
        print(
            f"run {run + 1}: towsim {towsim[-1]:7.0f}x real time ({seconds['towsim'] * 1e3:6.1f} ms), "
            f"MoorDyn {moordyn[-1]:5.0f}x ({seconds['moordyn']:5.2f} s), towsim/MoorDyn {ratios[-1]:5.1f}; "
            f"towsim start {seconds['towsim start'] * 1e3:5.1f} ms"
        )
    print(
        f"median: towsim {statistics.median(towsim):.0f}x real time, MoorDyn {statistics.median(moordyn):.0f}x "
        f"(RK2 at {args.moordyn_step * 1e3:g} ms), towsim {statistics.median(ratios):.1f} times MoorDyn's speed "
        f"(range {min(ratios):.1f}-{max(ratios):.1f}); towsim start {statistics.median(starts) * 1e3:.1f} ms"
    )
    print(f"load average {' '.join(f'{x:.2f}' for x in os.getloadavg())}")


if __name__ == "__main__":
    main()
