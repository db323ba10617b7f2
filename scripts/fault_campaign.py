#!/usr/bin/env python3
"""The fault campaign (issue 17): kill -9, SIGSTOP, and STOP/CONT (shorter and longer than the
lease) of every role of cmg_initial_state and of the orchestrator, on Fast DDS and Cyclone DDS.

Usage: scripts/fault_campaign.py [--build build] [--dds fast,cyclone] [--out DIR]

Each trial is one `cosim run`, a fault injected once the plant has recorded 300 steps, and these
checks, printed as one table row:
  detected   the run ended as expected: aborted (exit 1) for a kill -9 or a freeze, completed
             (exit 0) for a STOP/CONT the run must ride out; for a killed orchestrator, every
             participant exited
Faults: kill9; stop (for good; the orchestrator: 12 s, past the participants' 10 s window, then
CONT); stopcont_short (CONT after half a lease); stopcont_long (CONT after three leases).
  named      an abort names the right participant and cause ("killed by signal 9", "frozen");
             a completed run has no fault event
  manifest   manifest.json parses and has status, steps and participants (none is expected when
             the orchestrator itself is killed: then "n/a")
  on disk    every recorded CSV has a header and at least `steps` complete rows, none torn
  no proc    no process of the run (the orchestrator's children) left 10 s after the end

Only processes this script started are signalled: the `cosim run` (our child) and its children,
found by parent pid. Exit code 0 when every trial passed every check, 1 otherwise.
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

ROLES = ["plant", "sensor", "controller", "recorder"]
LEASE_S = 1.0  # the scenario's faults.lease (default)
# A participant gives up on a stopped orchestrator after max(10 s, 10 leases).
ORCH_GIVE_UP_S = 10.0


def proc_state(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            s = f.read()
        return s[s.rfind(")") + 2]
    except OSError:
        return None


def children_of(ppid):
    out = {}
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open(f"/proc/{d}/stat") as f:
                s = f.read()
            fields = s[s.rfind(")") + 2:].split()
            if int(fields[1]) != ppid:
                continue
            with open(f"/proc/{d}/cmdline") as f:
                cmd = f.read().split("\0")
            if "--name" in cmd:
                out[cmd[cmd.index("--name") + 1]] = int(d)
        except (OSError, ValueError, IndexError):
            continue
    return out


def send(pid, sig):
    """Signals one of our processes; it may be gone already (the run fenced it)."""
    try:
        os.kill(pid, sig)
    except ProcessLookupError:
        pass


def rows(path):
    try:
        with open(path) as f:
            return f.read().split("\n")
    except OSError:
        return None


def wait_rows(path, n, proc, limit=60):
    end = time.time() + limit
    while time.time() < end:
        r = rows(path)
        if r is not None and len(r) > n:
            return True
        if proc.poll() is not None:
            return False
        time.sleep(0.02)
    return False


def csv_complete(run_dir, steps):
    """Every recorded CSV has its header and >= steps complete rows, none torn."""
    try:
        with open(os.path.join(run_dir, "run.json")) as f:
            files = [x for x in json.load(f)["files"] if x.endswith(".csv")]
    except (OSError, ValueError, KeyError):
        return False
    for name in files:
        lines = rows(os.path.join(run_dir, name))
        if lines is None:
            return False
        if lines and lines[-1] == "":
            lines = lines[:-1]
        else:
            return False  # the last row has no newline: torn
        width = lines[0].count(",")
        if any(line.count(",") != width for line in lines[1:]):
            return False
        if steps is not None and len(lines) - 1 < steps:
            return False
    return True


def trial(bin_dir, scenario, dds, target, fault, base):
    run_dir = os.path.join(base, f"{dds}_{target}_{fault}")
    log = open(run_dir + ".log", "w")
    args = [os.path.join(bin_dir, "cosim"), "run", scenario, "--dds", dds, "--out", run_dir,
            "--quiet", "--set", "duration=30s"]
    proc = subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT)
    kids = {}
    res = {"detected": False, "named": False, "manifest": False, "disk": False, "noproc": False}
    try:
        if not wait_rows(os.path.join(run_dir, "plant.state.csv"), 300, proc):
            return res, "did not start"
        kids = children_of(proc.pid)
        pid = proc.pid if target == "orchestrator" else kids.get(target)
        if not pid:
            return res, "no such process"
        if fault == "kill9":
            os.kill(pid, signal.SIGKILL)
        elif fault == "stop":
            os.kill(pid, signal.SIGSTOP)
            if target == "orchestrator":
                # Stopped past the participants' confirmation window, then let go.
                time.sleep(ORCH_GIVE_UP_S + 2)
                send(pid, signal.SIGCONT)
        else:
            os.kill(pid, signal.SIGSTOP)
            while proc_state(pid) not in ("T", "t", None):
                time.sleep(0.001)
            # Half a lease (harmless) or three (frozen, for a participant) after the stop.
            time.sleep(3 * LEASE_S if fault == "stopcont_long" else 0.5 * LEASE_S)
            send(pid, signal.SIGCONT)
        try:
            code = proc.wait(timeout=120)
        except subprocess.TimeoutExpired:
            return res, "no end within 120 s"
        expect_abort = fault in ("kill9", "stop") or (
            fault == "stopcont_long" and target != "orchestrator")
        m = None
        try:
            with open(os.path.join(run_dir, "manifest.json")) as f:
                m = json.load(f)
            res["manifest"] = all(k in m for k in ("status", "steps", "participants"))
        except (OSError, ValueError):
            pass
        failure = (m or {}).get("failure", "")
        if target == "orchestrator" and fault == "kill9":
            res["manifest"] = "n/a" if m is None else False
            res["named"] = "n/a"
            res["disk"] = csv_complete(run_dir, None)
            outcome = f"killed; participants exit"
        elif expect_abort:
            res["detected"] = code == 1 and m is not None and m["status"] == "aborted"
            if target == "orchestrator":
                res["named"] = "lost the orchestrator" in failure
            else:
                cause = "killed by signal 9" if fault == "kill9" else "frozen"
                res["named"] = f"participant '{target}' (pid {pid}" in failure and cause in failure
            res["disk"] = m is not None and csv_complete(run_dir, m["steps"])
            outcome = f"aborted at {m['steps'] if m else '?'}" if m else f"exit {code}"
        else:
            res["detected"] = code == 0 and m is not None and m["status"] == "completed"
            res["named"] = m is not None and not any(e["kind"] == "fault" for e in m["events"])
            res["disk"] = m is not None and csv_complete(run_dir, m["steps"])
            outcome = "completed" if res["detected"] else f"exit {code}: {failure[:60]}"
        end = time.time() + 10
        while time.time() < end and any(proc_state(p) not in (None, "Z") for p in kids.values()):
            time.sleep(0.05)
        res["noproc"] = all(proc_state(p) in (None, "Z") for p in kids.values())
        if target == "orchestrator" and fault == "kill9":
            res["detected"] = res["noproc"]  # the participants noticed, and exited
        return res, outcome
    finally:
        for p in kids.values():  # ours: children of the cosim run we started
            if proc_state(p) not in (None, "Z"):
                send(p, signal.SIGCONT)
                send(p, signal.SIGKILL)
        if proc.poll() is None:
            os.kill(proc.pid, signal.SIGCONT)
            os.kill(proc.pid, signal.SIGKILL)
            proc.wait()
        log.close()


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(here, "..", "build"))
    ap.add_argument("--dds", default="fast,cyclone")
    ap.add_argument("--out", default=None, help="where the runs go (default: a temp dir)")
    ap.add_argument("--roles", default=",".join(ROLES + ["orchestrator"]))
    ap.add_argument("--faults", default="kill9,stop,stopcont_short,stopcont_long")
    a = ap.parse_args()
    bin_dir = os.path.join(a.build, "bin")
    if not os.access(os.path.join(bin_dir, "cosim"), os.X_OK):
        print(f"error: no cosim in {bin_dir} (build first, or give --build)", file=sys.stderr)
        return 2
    scenario = os.path.join(here, "..", "deploy", "scenarios", "cmg_initial_state.yaml")
    base = a.out or tempfile.mkdtemp(prefix="cosim_campaign_")
    os.makedirs(base, exist_ok=True)
    cols = ["detected", "named", "manifest", "disk", "noproc"]
    print(f"runs in {base}")
    print("| dds | target | fault | outcome | detected | named correctly | manifest valid "
          "| every completed step on disk | no process left |")
    print("|---|---|---|---|---|---|---|---|---|")
    ok = 0
    total = 0
    for dds in a.dds.split(","):
        for target in a.roles.split(","):
            for fault in a.faults.split(","):
                res, outcome = trial(bin_dir, scenario, dds, target, fault, base)
                cells = ["yes" if res[c] is True else ("n/a" if res[c] == "n/a" else "NO")
                         for c in cols]
                total += 1
                ok += all(c != "NO" for c in cells)
                print(f"| {dds} | {target} | {fault} | {outcome} | " + " | ".join(cells) + " |",
                      flush=True)
    print(f"\n{ok} of {total} trials passed every check")
    return 0 if ok == total else 1


if __name__ == "__main__":
    sys.exit(main())
