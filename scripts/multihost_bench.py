#!/usr/bin/env python3
"""The multi-host step-rate bench (issue 13): cmg_multihost.yaml on 3 namespace hosts of the
network test bed, against the same case on one host measured in the same bench, with no added
delay and with 1, 5 and 20 ms one way between the controller's host (3) and the others, per
vendor.

Usage: sudo scripts/multihost_bench.py [--build build] [--dds cyclone,fast,mixed]
                                       [--delays 0,1,5,20] [--duration 1s]

Needs root (network namespaces). Its test bed is named `mb<pid>` and is taken down at the end,
also on failure or Ctrl-C. Prints a table: steps/s, the ratio to one host, ms per step and the
2 x delay floor (each step crosses the controller's link twice on its critical path: sensor ->
controller -> plant). Exit code 0 when every run completed with the one-host bytes.
Not part of ./scripts/test.sh.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.normpath(os.path.join(here, ".."))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(root, "build"))
    ap.add_argument("--dds", default="cyclone,fast,mixed")
    ap.add_argument("--delays", default="0,1,5,20")
    ap.add_argument("--duration", default="1s")
    a = ap.parse_args()
    bin_dir = os.path.abspath(os.path.join(a.build, "bin"))
    cosim = os.path.join(bin_dir, "cosim")
    if not os.access(cosim, os.X_OK):
        print(f"error: no cosim in {bin_dir} (build first, or give --build)", file=sys.stderr)
        return 2
    if os.geteuid() != 0:
        print("error: needs root (network namespaces)", file=sys.stderr)
        return 2
    testbed = os.path.join(root, "deploy", "netns", "testbed")
    name = f"mb{os.getpid()}"
    env = dict(os.environ, COSIM_BIN_DIR=bin_dir)
    base = tempfile.mkdtemp(prefix="cosim_multihost_bench_")
    scen = os.path.join(root, "deploy", "scenarios")
    ok = True
    rows = []
    try:
        for dds in a.dds.split(","):
            one = os.path.join(base, f"one_{dds}")
            r = run([cosim, "run", os.path.join(scen, "cmg_initial_state.yaml"), "--quiet",
                     "--dds", dds, "--set", f"duration={a.duration}", "--out", one])
            if r.returncode != 0:
                print(f"error: one-host run failed ({dds}):\n{r.stdout}{r.stderr}",
                      file=sys.stderr)
                return 1
            base_rate = json.load(open(os.path.join(one, "manifest.json")))["steps_per_s"]
            rows.append((dds, "one host", base_rate, 1.0, 1e3 / base_rate, None, True))
            for d in [int(x) for x in a.delays.split(",")]:
                up = ["up", "--hosts", "3", "--name", name]
                if d:
                    up += ["--delay-ms", str(d), "--delay-host", "3"]
                u = run([testbed] + up, env=env)
                if u.returncode != 0:
                    print(f"error: testbed up failed:\n{u.stdout}{u.stderr}", file=sys.stderr)
                    return 1
                try:
                    out = os.path.join(base, f"three_{dds}_{d}ms")
                    cmd = ["ip", "netns", "exec", f"{name}-h1", cosim, "run",
                           os.path.join(scen, "cmg_multihost.yaml"), "--quiet", "--dds", dds,
                           "--set", f"duration={a.duration}", "--out", out]
                    for k in (1, 2, 3):
                        cmd += ["--set", f"hosts.h{k}.launch=ip netns exec {name}-h{k}"]
                    r = run(cmd)
                    if r.returncode != 0:
                        print(f"{dds} {d} ms: run failed:\n{r.stdout}{r.stderr}", file=sys.stderr)
                        ok = False
                        continue
                    rate = json.load(open(os.path.join(out, "manifest.json")))["steps_per_s"]
                    same = (open(os.path.join(out, "plant.state.csv"), "rb").read() ==
                            open(os.path.join(one, "plant.state.csv"), "rb").read())
                    ok &= same
                    rows.append((dds, f"3 hosts, {d} ms", rate, rate / base_rate, 1e3 / rate,
                                 2 * d if d else None, same))
                finally:
                    run([testbed, "down", "--name", name], env=env)
    finally:
        run([testbed, "down", "--name", name], env=env)
    print(f"cmg_multihost.yaml, {a.duration} of 5 ms steps; delay = one way between the "
          "controller's host and the others")
    print(f"  {'vendor':8} {'placement':16} {'steps/s':>9} {'vs one host':>12} "
          f"{'ms/step':>8} {'2 x delay':>10} {'same bytes':>11}")
    for dds, what, rate, ratio, ms, floor, same in rows:
        fl = f"{floor} ms" if floor is not None else "-"
        print(f"  {dds:8} {what:16} {rate:9.0f} {ratio:11.2f}x {ms:8.2f} {fl:>10} "
              f"{'yes' if same else 'NO':>11}")
    print(f"runs in {base}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
