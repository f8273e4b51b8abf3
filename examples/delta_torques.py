"""Torques of a Delta along the standard pick-and-place gate move (25 mm up, 305 mm across,
25 mm down, and back): the three formulations of the complete model, Brinker's simplified
forearm models A (nu1 = 2/3) and B (nu1 = 1/2), and the simplified models' error - the
analogue of Figure 6 of Brinker, Corves, Wahle (2015).

    python3 examples/delta_torques.py [--out delta_torques.png] [--duration 0.3] [--payload 0.5]
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import pardyn


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="delta_torques.png", help="PNG to write")
    ap.add_argument("--duration", type=float, default=0.3, help="time of one way of the gate move [s]")
    ap.add_argument("--payload", type=float, default=0.0, help="payload on the platform [kg]")
    ap.add_argument("--blend", type=float, default=0.3, help="overlap of the strokes at the corners, in [0, 1)")
    args = ap.parse_args()

    robot = pardyn.Delta.brinker2015().with_payload(args.payload)
    # across along y, so that each motor sees a different load (along x motors 1 and 2 mirror)
    t, p, pd, pdd = pardyn.trajectories.gate(start=(0.0, -0.1525, -0.9), direction=(0.0, 1.0, 0.0),
                                             duration=args.duration, blend=args.blend, cycle=True, dt=5e-4)
    methods = {"lagrange": "-", "virtual_work": "--", "newton_euler": ":"}
    complete = {m: robot.inverse_dynamics(p, pd, pdd, model="complete", method=m) for m in methods}
    simplified = {m: robot.inverse_dynamics(p, pd, pdd, model=m) for m in ("A", "B")}
    ref = complete["lagrange"]
    spread = max(np.abs(v - ref).max() for v in complete.values())

    fig, ax = plt.subplots(3, 1, sharex=True, figsize=(9, 10))
    colors = ["C0", "C1", "C2"]
    for m, style in methods.items():
        for i in range(3):
            ax[0].plot(t, complete[m][:, i], style, color=colors[i], label="motor %d, %s" % (i, m))
    ax[0].set_title("complete model, three formulations (largest difference %.1e N m)" % spread)
    for i in range(3):
        ax[1].plot(t, ref[:, i], "-", color=colors[i], label="motor %d complete" % i)
        ax[1].plot(t, simplified["A"][:, i], "--", color=colors[i], label="motor %d model A" % i)
        ax[1].plot(t, simplified["B"][:, i], ":", color=colors[i], label="motor %d model B" % i)
        ax[2].plot(t, simplified["A"][:, i] - ref[:, i], "--", color=colors[i], label="motor %d A - complete" % i)
        ax[2].plot(t, simplified["B"][:, i] - ref[:, i], ":", color=colors[i], label="motor %d B - complete" % i)
    ax[1].set_title("complete model and simplified models A (nu1 = 2/3), B (nu1 = 1/2)")
    ax[2].set_title("error of the simplified models")
    for a, label in zip(ax, ("torque [N m]", "torque [N m]", "torque error [N m]")):
        a.set_ylabel(label)
        a.grid(True, alpha=0.3)
        a.legend(fontsize=6, ncol=3)
    ax[2].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)

    peak = np.abs(ref).max()
    print("gate cycle, %.3f s each way, payload %.2f kg: peak |tau| = %.3f N m" % (args.duration, args.payload, peak))
    print("formulations agree to %.2e N m" % spread)
    for m in ("A", "B"):
        err = simplified[m] - ref
        print("model %s: peak error %.4f N m (%.2f %% of peak), RMS error %.4f N m" %
              (m, np.abs(err).max(), 100 * np.abs(err).max() / peak, np.sqrt((err**2).mean())))
    print("wrote", args.out)


if __name__ == "__main__":
    main()
