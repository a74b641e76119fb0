#!/usr/bin/python3
"""Running a trial from Python against `rad run` of the same trial (BENCHMARKS.md, "import rad").

usage: PYTHONPATH=build/python /usr/bin/python3 tests/bench/python_overhead.py build/bin/rad \
           [SCENARIO] [TRIAL] [REPETITIONS]
Interleaves REPETITIONS (5) runs of each, both writing the trial's files, and prints the medians
of the wall time and their ratio. `rad run` pays for its process start and the model load each
time; the Python module loads the models once, so `import rad` plus a first run is timed apart.
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
rad_program = sys.argv[1]
scenario = sys.argv[2] if len(sys.argv) > 2 else os.path.join(here, "..", "..", "scenarios", "paper", "human_intervention.yaml")
trial = sys.argv[3] if len(sys.argv) > 3 else "trial_01"
repetitions = int(sys.argv[4]) if len(sys.argv) > 4 else 5

start = time.perf_counter()
import rad  # noqa: E402

trials = rad.load_scenario(scenario)
with tempfile.TemporaryDirectory() as out:
    rad.run_trial(trials, trial, out=out)
first = time.perf_counter() - start

cli, py = [], []
with tempfile.TemporaryDirectory() as scratch:
    for i in range(repetitions):
        t = time.perf_counter()
        subprocess.run([rad_program, "run", scenario, "--trial", trial, "--out",
                        os.path.join(scratch, f"cli{i}"), "--quiet"], check=True,
                       stdout=subprocess.DEVNULL)
        cli.append(time.perf_counter() - t)
        t = time.perf_counter()
        r = rad.run_trial(trials, trial, out=os.path.join(scratch, f"py{i}"))
        py.append(time.perf_counter() - t)
        assert r.error == "", r.error

print(f"trial {trials.name}/{trial}: {len(r.timeseries)} rows, {len(r.events)} events")
print(f"rad run (process):   median {statistics.median(cli):.3f} s  {[round(x, 3) for x in cli]}")
print(f"rad.run_trial:       median {statistics.median(py):.3f} s  {[round(x, 3) for x in py]}")
print(f"ratio python / rad run: {statistics.median(py) / statistics.median(cli):.3f}")
print(f"import rad + models + first run: {first:.3f} s")
