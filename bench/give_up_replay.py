#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Replays Krylov give-up rules (parallel.give_up_from, parallel.give_up_recent; the projection of
# libcommon/mechanics/src/newton/krylov_tolerance.cpp) on measured residual histories.
"""Which solves a give-up rule would have given up, from the residual histories of runs.

Reads the -v logs that bench_solver_robustness.py --logs DIR writes with
--petsc-options=-ksp_monitor (PETSc's lines "N KSP Residual norm R", one history per solve of the
iterative solver), and for every rule FROM:RECENT counts the solves that converged in the log
(their last residual is their tolerance: the tightest one they can have had, so a rule that spares
them spares them at their real tolerance too) and that the rule would have given up before they
did, with the iteration it would have stopped at.

Run the measured runs with the rule switched off where it matters (give_up_from 0 or 100), else
their histories end where the rule of that run gave them up.

Example:
  python3 bench/bench_solver_robustness.py --sizes 48x12x12 --contrasts x1000 --solvers pressure_split --np 2 \\
      --petsc-options=-ksp_monitor --logs logs
  python3 bench/give_up_replay.py logs/*.log --rules 20:1 20:0.5 100:1
"""
import argparse
import math
import re
import sys

MONITOR = re.compile(r"^\s*(\d+) KSP Residual norm ([0-9.eE+-]+)")


def histories(path):
    """The residual norms of every monitored solve, iteration 0 on (a restart's repeat replaces)."""
    out, cur = [], None
    with open(path, encoding="utf-8", errors="replace") as f:
        for line in f:
            m = MONITOR.match(line)
            if not m:
                continue
            n, r = int(m.group(1)), float(m.group(2))
            if n == 0:
                if cur:
                    out.append(cur)
                cur = [r]
            elif cur is not None:
                cur[n:] = [r]
    if cur:
        out.append(cur)
    return out


def projected_to_miss(res, recent, max_iterations, rtol):
    """krylov_tolerance.cpp's projection at the last iteration of res."""
    n = len(res) - 1
    if n <= 0 or n >= max_iterations:
        return False
    w = min(max(int(math.ceil(recent * n)), 1), n)
    r0, now, then = res[0], min(res[:n + 1]), min(res[:n - w + 1])
    if not (r0 > 0 and now > 0 and then > 0):
        return False
    return math.log(now / r0) + (max_iterations - n) / w * math.log(now / then) > math.log(rtol)


def first_give_up(res, give_up_from, recent, max_iterations, rtol):
    if give_up_from <= 0:
        return None
    for n in range(give_up_from, len(res) - 1):
        if projected_to_miss(res[:n + 1], recent, max_iterations, rtol):
            return n
    return None


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("logs", nargs="+", help="-v logs with PETSc's -ksp_monitor lines")
    p.add_argument("--rules", nargs="+", default=["20:1", "20:0.5"], metavar="FROM:RECENT",
                   help="give_up_from:give_up_recent pairs (default 20:1, the mean rate, and 20:0.5)")
    p.add_argument("--max-iterations", type=int, default=1000, help="parallel.max_iterations (default 1000)")
    a = p.parse_args()
    solves = [(path, h) for path in a.logs for h in histories(path)]
    # Converged solves only: not those that reached max_iterations or that the run's own rule gave
    # up (their last residual is no tolerance); those the log shows given up are not told apart
    # here, so run with the rule off.
    done = [(path, h) for path, h in solves if 1 < len(h) <= a.max_iterations]
    print(f"{len(done)} monitored solves in {len(a.logs)} logs, {sum(len(h) - 1 for _, h in done)} iterations, "
          f"longest {max((len(h) - 1 for _, h in done), default=0)}")
    for rule in a.rules:
        f, r = rule.split(":")
        lost = []
        for path, h in done:
            tol = h[-1] / h[0] * (1 + 1e-9)
            n = first_give_up(h, int(f), float(r), a.max_iterations, tol)
            if n is not None:
                lost.append((path, n, len(h) - 1))
        print(f"give_up_from {f}, give_up_recent {r}: {len(lost)} converged solves given up"
              + "".join(f"\n    at {n} of {end}: {path}" for path, n, end in lost))
    return 0


if __name__ == "__main__":
    sys.exit(main())
