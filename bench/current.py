#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs every benchmark (`make bench`) and writes bench/results/current.md: the one table of the
project's current figures (when, where, which commit, the load), then each benchmark's output.

    current.py --bin build/bin [--only bench_mechanics ...] [--out bench/results/current.md]

The dated measurements behind the documents' explanations are the logs beside it
(bench/results/*-log.md); this file is replaced by every run, a benchmark at a time, so that an
interrupted run still says what it measured and what it did not.
"""
import argparse
import datetime
import os
import re
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(HERE)
# FEBio's wall time on the isometric 64x16x16 cuboid of bench_mechanics, as reported when the
# speed targets of the one-process solver were set (FEBio is not run here; docs/parallel.md).
FEBIO_SECONDS = 483.0


def sh(cmd):
    try:
        return subprocess.run(cmd, shell=True, capture_output=True, text=True, cwd=SOURCE).stdout.strip()
    except OSError:
        return ""


def machine():
    cpu = sh("grep -m1 'model name' /proc/cpuinfo | cut -d: -f2").strip() or "unknown CPU"
    mem = sh("awk '/MemTotal/ {printf \"%.0f GiB\", $2 / 1048576}' /proc/meminfo")
    return f"{os.cpu_count()} cores ({cpu}), {mem}"


def load():
    return os.getloadavg()[0]


# Each headline: (benchmark, pattern on its output, row of the table from the match).
def mechanics_rows(out):
    rows = []
    for m in re.finditer(r"^(\d+x\d+x\d+)\s+(direct|reuse|single)\s+(\d+)\s+([\d.]+)\s+[\d.]+\s+[\d.]+\s+[\d.]+"
                         r"\s+\d+\s+([\d.]+)\s+([\d.]+)\s+\d+\s+([\d.]+)\s+([\d.]+)\s+([\d.]+)", out, re.M):
        cells, mode, dofs, wall, its, gmres, peak, force, load_ = m.groups()
        if cells != "64x16x16":
            continue
        what = f"fe-solve, isometric cuboid {cells} ({int(dofs):,} dofs), alpha 0 -> 1, `{mode}`"
        # The comparison with FEBio holds for a machine that is not shared (load below the cores).
        febio = (f"; {FEBIO_SECONDS / float(wall):.0f} times FEBio's {FEBIO_SECONDS:.0f} s" if mode == "single"
                 and float(load_) < os.cpu_count() else "")
        rows.append((what, f"{float(wall):.1f} s at load {float(load_):.1f}, {float(peak):.0f} MiB peak, "
                           f"{its} Newton iterations per step, {force} N{febio}"))
    for m in re.finditer(r"^\s+(muscle \+ (?:bone|tendon))\s+wall\s+([\d.]+) s.*peak\s+([\d.]+) MiB", out, re.M):
        rows.append((f"fe-solve, {m.group(1)} block (bench_mechanics multibody)",
                     f"{float(m.group(2)):.1f} s, {float(m.group(3)):.0f} MiB peak"))
    for m in re.finditer(r"two materials / one material: wall ([\d.]+)", out):
        rows.append(("fe-solve, two materials / one material, wall", f"{float(m.group(1)):.2f} (target at most 1.5)"))
    return rows


def generic_rows(patterns):
    def rows(out):
        found = []
        for label, pattern in patterns:
            m = re.search(pattern, out, re.M)
            if m:
                found.append((label, m.group(1)))
        return found
    return rows


HEADLINES = {
    "bench_mechanics": mechanics_rows,
    "bench_activity": generic_rows([("mu-activity, the default masseter activity, wall",
                                     r"mu-activity -o activity.h5 \(default\), wall \(x7\)\s+([\d.]+ s)")]),
    "bench_jaw": generic_rows([("the jaw: one distribution of the masseter study from nothing, wall",
                                 r"one distribution from nothing .*median of \d+: ([\d.]+ s) wall"),
                                ("the jaw: the whole masseter study (make -j2 all), wall",
                                 r"the whole study .*median of \d+: ([\d.]+ s) wall")]),
    "bench_masseter": generic_rows([("masseter static bite (both fe-solves + metrics bite)",
                                     r"static bite .*median of \d+: ([\d.]+ s) wall")]),
    "bench_solver_robustness.py": lambda out: [
        (f"fe-solve {m.group(1)} {m.group(2)} np 2 `{m.group(3)}` to alpha 1: Krylov iterations per solve at "
         "alpha 0.5, 0.9, 1; Newton iterations; ms per Newton iteration; fallback systems",
         f"{m.group(4)}, {m.group(5)}, {m.group(6)}; {m.group(7)}; {m.group(8)}; {m.group(9)}")
        for m in re.finditer(r"^(24x6x6) (x1000|x1e5|muscle|bone)\s+np 2 (pressure_split|iterative)\s+\S+\s+\S+\s+\S+\s+\S+"
                             r"\s+(\S+)\s+\S+\s+\S+\s+\S+\s+(\S+)\s+(\S+)\s+(\d+)\s+(\d+)\s+(\d+)", out, re.M)],
    "bench_parallel.py": lambda out: [
        (f"fe-solve {m.group(1)} on N ranks, `{m.group(2)}`: np 1 -> 2 parallel efficiency T1 / (2 T2)",
         f"{m.group(3)} (solve time)")
        for m in re.finditer(r"^(\S+) (\w+): parallel efficiency np 1 -> 2 T1/\(2 T2\) = ([\d.]+) \(solve time\)",
                             out, re.M)],
}


def run_one(name, cmd):
    start, l0 = time.time(), load()
    # Its own process group, so that stopping this script (Ctrl-C, SIGTERM) stops the benchmark's
    # processes too (bench_mechanics forks one per run).
    p = subprocess.Popen(cmd, cwd=SOURCE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         start_new_session=True)
    try:
        out, err = p.communicate()
    except BaseException:
        # SIGINT first: bench_parallel.py then ends the rank groups it started itself.
        os.killpg(p.pid, signal.SIGINT)
        try:
            p.wait(timeout=10)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
        raise
    shown = [os.path.relpath(w, SOURCE) if os.path.isabs(w) and w.startswith(SOURCE) else w for w in cmd]
    return {"name": name, "cmd": " ".join(shown), "code": p.returncode, "out": out,
            "err": err.strip().splitlines()[-5:], "seconds": time.time() - start, "load": (l0, load())}


def write(path, header, done, pending):
    rows = []
    for d in done:
        for what, value in HEADLINES.get(d["name"], lambda out: [])(d["out"]):
            rows.append(f"| {what} | {value} | {d['name']} (load {d['load'][0]:.1f}-{d['load'][1]:.1f}) |")
    lines = header + ["", "| figure | value | benchmark |", "|---|---|---|"] + (rows or ["| (none yet) | | |"])
    lines += ["", "| benchmark | exit | took | load average (start, end) |", "|---|---|---|---|"]
    lines += [f"| {d['name']} | {d['code']} | {d['seconds']:.0f} s | {d['load'][0]:.2f}, {d['load'][1]:.2f} |"
              for d in done]
    lines += [f"| {p} | not run in this pass | | |" for p in pending]
    for d in done:
        lines += ["", f"## {d['name']}", "", f"`{d['cmd']}`", "", "```", d["out"].rstrip()]
        if d["code"] != 0:
            lines += ["(stderr, last lines)"] + d["err"]
        lines += ["```"]
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=os.path.join(SOURCE, "build", "bin"), help="folder of the built benchmarks and tools")
    ap.add_argument("--only", nargs="*", help="benchmarks to run (names as bench_mechanics, bench_parallel.py)")
    ap.add_argument("--args", nargs="*", default=[], metavar="NAME=ARGS",
                    help="more arguments for one benchmark, after its own, e.g. 'bench_mechanics=3 64x16x16' "
                         "(the file shows every command as run)")
    ap.add_argument("--out", default=os.path.join(HERE, "results", "current.md"))
    args = ap.parse_args()
    b = os.path.abspath(args.bin)
    jobs = [(n, [os.path.join(b, n)]) for n in sorted(os.listdir(b)) if n.startswith("bench_")]
    # The MPI benchmark at its smallest case; bench_parallel.py --help has the larger ones.
    jobs.append(("bench_parallel.py", [sys.executable, os.path.join(HERE, "bench_parallel.py"), "--bin", b,
                                       "--sizes", "32x8x8", "--alpha-max", "0.7"]))
    # The issue table of the scalable solvers (docs/parallel.md, "When the iterative solver cannot"):
    # Krylov iterations per solve against activation and stiffness contrast at two small sizes, and
    # the time per Newton iteration, on 1 and 2 ranks; bench_solver_robustness.py --help has more.
    jobs.append(("bench_solver_robustness.py", [sys.executable, os.path.join(HERE, "bench_solver_robustness.py"),
                                                "--bin", b, "--sizes", "12x3x3", "24x6x6", "--np", "1", "2"]))
    # The solver's first (the documents' current figures come from it), the ones that run a whole
    # study (make -C pipelines/masseter) last.
    last = ("bench_emg", "bench_masseter")
    jobs.sort(key=lambda j: (j[0] != "bench_mechanics", j[0] in last))
    extra = dict(a.split("=", 1) for a in args.args)
    jobs = [(n, cmd + extra[n].split() if n in extra else cmd) for n, cmd in jobs]
    skipped = []
    if args.only:
        skipped = [n for n, _ in jobs if n not in args.only]
        jobs = [j for j in jobs if j[0] in args.only]
    commit = sh("git rev-parse --short HEAD") or "not a git checkout"
    if sh("git status --porcelain --untracked-files=no"):
        commit += " with local changes"
    started = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    header = ["# Current figures (written by `make bench`: bench/current.py)", "",
              f"Measured {started} on {machine()}, commit {commit}; the load average of each benchmark's "
              "start and end is in the second table (the machine may be shared: figures measured under a "
              "load above the core count are slower than on an idle machine). Medians of the runs each "
              "benchmark states. Earlier measurements, with what changed between them: bench/results/*-log.md."]
    done = []
    failed = False
    for i, (name, cmd) in enumerate(jobs):
        print(f"== {name}", flush=True)
        d = run_one(name, cmd)
        sys.stdout.write(d["out"])
        done.append(d)
        failed = failed or d["code"] != 0
        write(args.out, header, done, [n for n, _ in jobs[i + 1:]] + skipped)
    print(f"current.py: wrote {os.path.relpath(args.out, SOURCE)}")
    return 1 if failed else 0


if __name__ == "__main__":
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))
    sys.exit(main())
