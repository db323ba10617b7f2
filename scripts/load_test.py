#!/usr/bin/env python3
"""The load test (issue 17, item 4): no false aborts when the machine is overloaded.

Usage: scripts/load_test.py [--build build] [--rounds 5] [--leases default,200ms] [--dds cyclone]

Each round starts two CPU burners (busy loops, children of this script) and three concurrent
`cosim run deploy/scenarios/cmg_initial_state.yaml --set duration=30s` (with
`--set faults.lease=L` unless L is `default`), waits for the three, and stops the burners. No
fault is injected, so every run must complete: an aborted run is a false abort (a process alive
and progressing declared lost). Prints one line per run and a summary table per lease; exit code
0 when no run aborted, 1 otherwise. Not part of ./scripts/test.sh (it takes minutes).
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

BURN = "while True:\n    pass\n"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(here, "..", "build"))
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--leases", default="default,200ms")
    ap.add_argument("--dds", default="cyclone")
    ap.add_argument("--duration", default="30s")
    ap.add_argument("--out", default=None, help="where the runs go (default: a temp dir)")
    a = ap.parse_args()
    cosim = os.path.join(a.build, "bin", "cosim")
    if not os.access(cosim, os.X_OK):
        print(f"error: no cosim in {a.build}/bin (build first, or give --build)", file=sys.stderr)
        return 2
    scenario = os.path.join(here, "..", "deploy", "scenarios", "cmg_initial_state.yaml")
    base = a.out or tempfile.mkdtemp(prefix="cosim_load_")
    os.makedirs(base, exist_ok=True)
    print(f"runs in {base}; {os.cpu_count()} CPUs, 2 burners, 3 runs at a time, "
          f"dds {a.dds}, duration {a.duration}", flush=True)
    summary = []
    for lease in a.leases.split(","):
        counts = {"runs": 0, "completed": 0, "aborted": 0, "lapses": 0, "wall": []}
        for rnd in range(a.rounds):
            burners = [subprocess.Popen([sys.executable, "-c", BURN]) for _ in range(2)]
            runs = []
            try:
                for j in range(3):
                    d = os.path.join(base, f"lease_{lease}_round{rnd}_run{j}")
                    args = [cosim, "run", scenario, "--dds", a.dds, "--out", d, "--quiet",
                            "--set", f"duration={a.duration}"]
                    if lease != "default":
                        args += ["--set", f"faults.lease={lease}"]
                    log = open(d + ".log", "w")
                    runs.append((d, subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT),
                                 log))
                for d, p, log in runs:
                    try:
                        code = p.wait(timeout=900)
                    except subprocess.TimeoutExpired:
                        p.kill()
                        code = p.wait()
                    log.close()
                    counts["runs"] += 1
                    try:
                        with open(os.path.join(d, "manifest.json")) as f:
                            m = json.load(f)
                    except (OSError, ValueError):
                        m = {"status": "no manifest", "events": []}
                    lapses = sum(1 for e in m.get("events", []) if "liveliness" in e["kind"])
                    counts["lapses"] += lapses
                    if m["status"] == "completed" and code == 0:
                        counts["completed"] += 1
                        counts["wall"].append(m["wall_s"])
                    else:
                        counts["aborted"] += 1
                    print(f"lease {lease:>7} round {rnd} {os.path.basename(d)}: exit {code}, "
                          f"{m['status']}, steps {m.get('steps', '?')}, wall "
                          f"{m.get('wall_s', 0):.1f} s, {lapses} liveliness events"
                          + (f", failure: {m['failure']}" if "failure" in m else ""), flush=True)
            finally:
                for _, p, log in runs:
                    if p.poll() is None:
                        p.kill()
                        p.wait()
                for b in burners:
                    b.send_signal(signal.SIGKILL)
                    b.wait()
        summary.append((lease, counts))
    print("\n| lease | runs | completed | aborted (false aborts) | liveliness events "
          "(lapsed/regained, not losses) | wall per run (s) |")
    print("|---|---|---|---|---|---|")
    aborted = 0
    for lease, c in summary:
        w = c["wall"]
        wall = f"{min(w):.1f}-{max(w):.1f}" if w else "-"
        print(f"| {lease} | {c['runs']} | {c['completed']} | {c['aborted']} | {c['lapses']} "
              f"| {wall} |")
        aborted += c["aborted"]
    return 0 if aborted == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
