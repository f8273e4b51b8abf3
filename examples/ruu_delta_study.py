#!/usr/bin/env python3
"""The RUU Delta study of "Modeling and analysis of an RUU Delta Robot using SolidWorks and
SimMechanics", redone with pardyn.sim in a few seconds (docs/simulation.md has the results
side by side with the paper's).

Robot: the paper's Table 5 geometry (R = s_B sqrt(3)/6, r = s_P/sqrt(3)), Table 2 masses,
legs at -90, 30, 150 deg. Motors: its Table 3 (1 ohm, 5 mH, 0.05 N m/A, 1e-4 kg m^2, 24 V)
behind a 30:1 gearbox (the paper gives none, but without one a 24 V motor stalls at
1.2 N m while the unloaded robot needs 3.9 N m to hold still). PID: its gains Kp 5, Ki 30,
Kd 0.1, N 300 acting on the motor angle (x 30 at the joint), 24 V limit. Joint damping
0.01 N m s/rad (on/off). Circle: its Eq. 25, z = -0.2944 m, one turn in 5 s, phase -1.3 pi,
radius 0.1 m (the paper does not give it; 0.1 m keeps the serial and parallel measures
above 0.76 and 0.98). The robot starts at rest at the workspace centre holding itself, and
the reference starts on the circle, so the first second is a step to the circle's entrance.

Usage: python3 examples/ruu_delta_study.py [--out DIR]   (writes PNGs and summary.json)
"""
import argparse
import json
import math
import os
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import pardyn.sim as sim  # noqa: E402

GEAR = 30.0
RADIUS = 0.1
CENTRE = (0.0, 0.0, -0.2944106)
DURATION = 7.0
PAYLOADS = [0.0, 3.0, 5.0, 8.0, 10.0, 15.0]
DAMPING = 0.01


def run(robot, payload, controller, damping=DAMPING, duration=DURATION, path=None, motors=None, dt=1e-3):
    return sim.simulate(robot, duration, platform=path or sim.circle(RADIUS, CENTRE), payload=payload,
                        motors=motors or sim.DCMotor(gear=GEAR), controller=controller, joint_damping=damping,
                        dt=dt, start=CENTRE)


def error_percent(res):
    """|p - p_ref| as a percentage of the circle radius."""
    return 100.0 * res.platform_error / RADIUS


def stats(res):
    """Errors on the circle (t > 1 s) as % of the radius and as % of |p_ref| (the distance
    from the base centre, 0.31 m), and the first time the error drops below 2% of the radius."""
    e = error_percent(res)
    circle = res.t > 1.0
    rel = 100.0 * res.platform_error / np.linalg.norm(res.p_ref, axis=1)
    below = np.nonzero(e < 2.0)[0]
    return dict(max_circle_pct=float(e[circle].max()), rms_circle_pct=float(np.sqrt(np.mean(e[circle] ** 2))),
                max_circle_pct_of_distance=float(rel[circle].max()), max_circle_mm=float(1e3 * res.platform_error[circle].max()),
                reach_2pct_s=float(res.t[below[0]]) if len(below) else float("nan"), status=res.status)


def step_metrics(res, target):
    out = []
    q0 = res.q[0]
    for j in range(3):
        size = target[j] - q0[j]
        excursion = (res.q[:, j] - q0[j]) / size
        overshoot = max(0.0, excursion.max() - 1.0)
        outside = np.nonzero(np.abs(excursion - 1.0) > 0.02)[0]
        settle = float(res.t[outside[-1] + 1]) if len(outside) and outside[-1] + 1 < len(res.t) else float("nan")
        out.append(dict(step_rad=float(size), overshoot_pct=100.0 * float(overshoot), settling_2pct_s=settle))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default="ruu_delta_study_out", help="output directory for PNGs and summary.json")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    robot = sim.ruu_delta()
    pid = sim.PID.paper(gear=GEAR)
    summary = {"gear": GEAR, "radius_m": RADIUS, "pid_joint_gains": [pid.kp, pid.ki, pid.kd, pid.n]}
    t_start = time.perf_counter()
    simulated = 0.0

    # 0. Why a gearbox: holding torque at the workspace centre vs the direct-drive stall torque.
    q_c = robot.inverse_kinematics(np.array(CENTRE))
    hold = {p: float(-robot.with_payload(p).gravity_torques(q_c)[0]) for p in PAYLOADS}
    summary["holding_torque_Nm"] = hold
    summary["stall_torque_direct_drive_Nm"] = 24.0 * 0.05 / 1.0
    direct = run(robot, 0.0, sim.PID.paper(gear=1.0), motors=sim.DCMotor(gear=1.0), duration=2.0)
    simulated += 2.0
    summary["direct_drive_0kg"] = {"final_platform_z": float(direct.p[-1, 2]), "status": direct.status,
                                   "max_error_pct": float(error_percent(direct).max())}

    # 1. Step response of the three motors (Fig. 13): centre -> circle entrance.
    entrance = sim.circle(RADIUS, CENTRE)(np.array([0.0]))[0][0]
    target = robot.inverse_kinematics(entrance)
    step = sim.simulate(robot, 1.0, platform=sim.hold(entrance), motors=sim.DCMotor(gear=GEAR), controller=pid,
                        joint_damping=DAMPING, start=CENTRE)
    simulated += 1.0
    summary["step"] = step_metrics(step, target)
    fig, ax = plt.subplots(figsize=(7, 4))
    for j in range(3):
        ax.plot(step.t, np.degrees(step.q[:, j]), label=f"theta{j + 1}")
        ax.plot(step.t, np.degrees(step.q_ref[:, j]), "k--", lw=0.8)
    ax.set(xlabel="t [s]", ylabel="joint angle [deg]", title="Step response, PID, 0 kg (dashed: reference)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "step_response.png"), dpi=120)
    plt.close(fig)

    # 2. Payload sweep under PID, damping on and off (Figs. 14-17), then model-based control.
    sweeps = {"pid": {}, "pid_no_damping": {}, "computed_torque": {}, "feedforward_pid": {}}
    results = {}
    for p in PAYLOADS:
        results[("pid", p)] = run(robot, p, pid)
        results[("pid_no_damping", p)] = run(robot, p, pid, damping=0.0)
        results[("computed_torque", p)] = run(robot, p, sim.ComputedTorque(wn=30.0, zeta=1.0))
        results[("feedforward_pid", p)] = run(robot, p, sim.PID.paper(gear=GEAR, feedforward=True))
        simulated += 4 * DURATION
        for k in sweeps:
            sweeps[k][str(p)] = stats(results[(k, p)])
        on, off = error_percent(results[("pid", p)]), error_percent(results[("pid_no_damping", p)])
        sweeps["pid"][str(p)]["damping_effect_max_pct_points"] = float(np.abs(on - off).max())
    summary["sweeps"] = sweeps
    elapsed = time.perf_counter() - t_start
    summary["wall_time_s"] = elapsed
    summary["simulated_s"] = simulated

    # Fig. 14: joint angles along the circle, no load.
    r0 = results[("pid", 0.0)]
    fig, ax = plt.subplots(figsize=(7, 4))
    for j in range(3):
        ax.plot(r0.t, np.degrees(r0.q[:, j]), label=f"theta{j + 1}")
        ax.plot(r0.t, np.degrees(r0.q_ref[:, j]), "k--", lw=0.8)
    ax.set(xlabel="t [s]", ylabel="joint angle [deg]", title=f"Circle (Eq. 25, radius {RADIUS} m), PID, 0 kg")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "circle_joints.png"), dpi=120)
    plt.close(fig)

    # Fig. 15: platform paths per payload.
    fig, axes = plt.subplots(2, 3, figsize=(11, 7), sharex=True, sharey=True)
    for ax, p in zip(axes.flat, PAYLOADS):
        r = results[("pid", p)]
        ax.plot(1e3 * r.p_ref[:, 0], 1e3 * r.p_ref[:, 1], "k--", lw=0.8, label="reference")
        ax.plot(1e3 * r.p[:, 0], 1e3 * r.p[:, 1], label="PID")
        rc = results[("computed_torque", p)]
        ax.plot(1e3 * rc.p[:, 0], 1e3 * rc.p[:, 1], lw=0.8, label="computed torque")
        ax.set(title=f"{p:g} kg", aspect="equal")
    axes[0, 0].legend(fontsize=7)
    for ax in axes[1]:
        ax.set_xlabel("x [mm]")
    for ax in axes[:, 0]:
        ax.set_ylabel("y [mm]")
    fig.suptitle("Platform path per payload")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "payload_paths.png"), dpi=120)
    plt.close(fig)

    # Fig. 16: trajectory error per payload, PID; and the same under computed torque.
    for key, name, title in [("pid", "payload_error_pid.png", "PID"),
                             ("computed_torque", "payload_error_computed_torque.png", "computed torque"),
                             ("feedforward_pid", "payload_error_feedforward_pid.png", "PID + inverse-dynamics feed-forward")]:
        fig, ax = plt.subplots(figsize=(7, 4))
        for p in PAYLOADS:
            r = results[(key, p)]
            ax.plot(r.t, error_percent(r), label=f"{p:g} kg")
        ax.set(xlabel="t [s]", ylabel="|p - p_ref| [% of radius]", yscale="log",
               title=f"Trajectory error per payload, {title}")
        ax.set_ylim(1e-4, 200)
        ax.legend(ncol=3, fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(args.out, name), dpi=120)
        plt.close(fig)

    # Fig. 17: effect of the joint damping (on minus off).
    fig, ax = plt.subplots(figsize=(7, 4))
    for p in PAYLOADS:
        on, off = results[("pid", p)], results[("pid_no_damping", p)]
        ax.plot(on.t, error_percent(on) - error_percent(off), label=f"{p:g} kg")
    ax.set(xlabel="t [s]", ylabel="error with - without damping [% points]",
           title=f"Joint damping {DAMPING} N m s/rad, PID")
    ax.legend(ncol=3, fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "damping_effect.png"), dpi=120)
    plt.close(fig)

    # Summary bars: error on the circle (t > 1 s) per payload and controller.
    fig, ax = plt.subplots(figsize=(7, 4))
    width = 0.27
    xs = np.arange(len(PAYLOADS))
    for i, (key, label) in enumerate([("pid", "PID"), ("feedforward_pid", "PID + feed-forward"),
                                      ("computed_torque", "computed torque")]):
        ax.bar(xs + (i - 1) * width, [sweeps[key][str(p)]["max_circle_pct"] for p in PAYLOADS], width, label=label)
    ax.set(xticks=xs, xticklabels=[f"{p:g}" for p in PAYLOADS], xlabel="payload [kg]", yscale="log",
           ylabel="max error on the circle [% of radius]", title="Model-based control vs PID")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "controllers_vs_payload.png"), dpi=120)
    plt.close(fig)

    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    print(f"simulated {simulated:g} s in {elapsed:.2f} s wall ({simulated / elapsed:.0f}x real time)")
    print("holding torque at the centre [N m]:", {k: round(v, 2) for k, v in hold.items()},
          "| direct-drive stall torque 1.2 N m")
    print("direct drive, 0 kg:", summary["direct_drive_0kg"])
    for j, s in enumerate(summary["step"]):
        print(f"step theta{j + 1}: {s['step_rad']:+.3f} rad, overshoot {s['overshoot_pct']:.1f}%, "
              f"2% settling {s['settling_2pct_s']:.3f} s")
    print("errors on the circle (t > 1 s): max and rms in % of the radius, max in % of |p_ref|, max in mm;"
          " reach: first time under 2% of the radius")
    print(f"{'kg':>4} | {'PID max':>8} {'rms':>7} {'%|p|':>6} {'mm':>7} {'reach s':>7} | {'damping':>8} | "
          f"{'FF-PID max':>10} | {'CT max':>8} {'CT mm':>7}")
    for p in PAYLOADS:
        a, f, c = sweeps["pid"][str(p)], sweeps["feedforward_pid"][str(p)], sweeps["computed_torque"][str(p)]
        print(f"{p:4g} | {a['max_circle_pct']:8.3f} {a['rms_circle_pct']:7.3f} {a['max_circle_pct_of_distance']:6.2f} "
              f"{a['max_circle_mm']:7.3f} {a['reach_2pct_s']:7.3f} | {a['damping_effect_max_pct_points']:8.2e} | "
              f"{f['max_circle_pct']:10.4f} | {c['max_circle_pct']:8.4f} {c['max_circle_mm']:7.4f}")
    print("wrote", args.out)


if __name__ == "__main__":
    main()
