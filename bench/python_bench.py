"""Time per trajectory point from Python: pardyn's C++ kernels through the bindings against
the NumPy evaluation of the SymPy reference (docs/performance.md, "Python").

    python3 bench/python_bench.py [--sizes 1e3,1e4,1e5,1e6] [--repeat 3] [--markdown]

Each figure is the CPU time (or with --clock wall the wall time) of the best of --repeat runs of one call on a whole (N, 3) trajectory, divided by
N. The reference runs in chunks of at most 1e5 points to bound its memory.
"""
import argparse
import platform
import time

import numpy as np

import pardyn
from pardyn.reference import DeltaReference


CLOCK = time.process_time  # CPU time of this process: robust on a shared, loaded machine


def best(fn, repeat):
    times = []
    for _ in range(repeat):
        t0 = CLOCK()
        fn()
        times.append(CLOCK() - t0)
    return min(times)


def chunked(fn, n, chunk=100_000):
    def run(*arrays):
        for s in range(0, n, chunk):
            fn(*(a[s:s + chunk] for a in arrays))
    return run


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", default="1e3,1e4,1e5,1e6")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--reference-max", type=float, default=1e6, help="largest N for the (slow) reference")
    ap.add_argument("--markdown", action="store_true", help="print a Markdown table")
    ap.add_argument("--clock", choices=["cpu", "wall"], default="cpu",
                    help="cpu: process CPU time (default; the loops are single-threaded), wall: perf_counter")
    args = ap.parse_args()
    global CLOCK
    CLOCK = time.process_time if args.clock == "cpu" else time.perf_counter
    sizes = [int(float(s)) for s in args.sizes.split(",")]

    robot = pardyn.Delta.brinker2015()
    params = dict(R=robot.R, r=robot.r, L=robot.L, l=robot.l, m1=robot.m1, m2=robot.m2, mP=robot.mP, c1=robot.c1,
                  I1=robot.I1, g0=robot.g)
    t0 = time.perf_counter()
    ref = DeltaReference(params, "complete")
    derive = time.perf_counter() - t0

    rows = []
    for n in sizes:
        # a gate cycle resampled to n points: every point reachable and distinct
        t, p, pd, pdd = pardyn.trajectories.gate(start=(-0.1525, 0.0, -0.9), duration=0.3, blend=0.3, cycle=True, n=n)
        p32, pd32, pdd32 = (a.astype(np.float32) for a in (p, pd, pdd))
        row = {"N": n}
        row["ik"] = best(lambda: robot.inverse_kinematics(p), args.repeat) / n
        row["id_lagrange"] = best(lambda: robot.inverse_dynamics(p, pd, pdd), args.repeat) / n
        row["id_newton_euler"] = best(lambda: robot.inverse_dynamics(p, pd, pdd, method="newton_euler"),
                                      args.repeat) / n
        row["id_float32"] = best(lambda: robot.inverse_dynamics(p32, pd32, pdd32), args.repeat) / n
        row["mass_matrix"] = best(lambda: robot.mass_matrix(robot.inverse_kinematics(p)), args.repeat) / n
        if n <= args.reference_max:
            row["reference"] = best(lambda: chunked(ref.inverse_dynamics, n)(p, pd, pdd), 1 if n >= 1e5 else
                                    args.repeat) / n
        rows.append(row)
    k = min(sizes[0], 1000)
    t, p, pd, pdd = pardyn.trajectories.gate(n=k)
    loop = best(lambda: [robot.inverse_dynamics(p[i], pd[i], pdd[i]) for i in range(k)], args.repeat) / k

    head = ["N", "IK", "ID Lagrange", "ID Newton-Euler", "ID float32", "IK + mass matrix", "reference (NumPy)",
            "reference / ID"]
    print("pardyn %s, Python %s, NumPy %s, %s; SymPy derivation %.1f s (once per process)" % (
        pardyn.__version__, platform.python_version(), np.__version__, platform.machine(), derive))
    print("%s time per trajectory point [ns]; one call on an (N, 3) array, best of %d" % (args.clock, args.repeat))
    fmt = lambda x: "%.0f" % (x * 1e9) if x is not None else "-"
    if args.markdown:
        print("| " + " | ".join(head) + " |")
        print("|" + "---:|" * len(head))
    else:
        print("  ".join("%16s" % h for h in head))
    for r in rows:
        refv = r.get("reference")
        cells = [str(r["N"]), fmt(r["ik"]), fmt(r["id_lagrange"]), fmt(r["id_newton_euler"]), fmt(r["id_float32"]),
                 fmt(r["mass_matrix"]), fmt(refv), "%.0f x" % (refv / r["id_lagrange"]) if refv else "-"]
        print(("| " + " | ".join(cells) + " |") if args.markdown else "  ".join("%16s" % c for c in cells))
    print("one call per point (Python loop over single states, N = %d): %.0f ns per point" % (k, loop * 1e9))


if __name__ == "__main__":
    main()
