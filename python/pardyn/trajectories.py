"""Trajectories that actuator sizing needs, each returning (t, p, pd, pdd).

t has shape (N,); p, pd, pdd (position [m], velocity [m/s], acceleration [m/s^2]) have
shape (N, 3) and can go straight into Delta.inverse_dynamics. Sampling is uniform: pass
either n (number of samples, end points included) or dt (the step; the duration is kept).
"""
from __future__ import annotations

import numpy as np

__all__ = ["profile", "line", "circle", "gate", "differentiate", "HELPERS"]


def _times(duration, n=None, dt=None):
    duration = float(duration)
    if not (np.isfinite(duration) and duration > 0):
        raise ValueError("duration must be a positive number, got %r" % (duration,))
    if n is None:
        dt = 1e-3 if dt is None else float(dt)
        if not (np.isfinite(dt) and dt > 0):
            raise ValueError("dt must be a positive number, got %r" % (dt,))
        n = int(round(duration / dt)) + 1
    n = int(n)
    if n < 2:
        raise ValueError("n must be at least 2, got %d" % n)
    return np.linspace(0.0, duration, n)


def _vec3(name, v):
    a = np.asarray(v, dtype=float)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise ValueError("%s must be three finite numbers, got %r" % (name, v))
    return a


def profile(tau, kind="quintic", accel_fraction=1.0 / 3.0):
    """Normalized rest-to-rest profile s(tau), s', s'' for tau in [0, 1] (s(0) = 0, s(1) = 1).

    "quintic": minimum jerk, s = 10 tau^3 - 15 tau^4 + 6 tau^5 (zero velocity and acceleration
    at both ends). "trapezoidal": constant acceleration for accel_fraction of the time, cruise,
    constant deceleration (velocity trapezoid; the acceleration jumps).
    """
    tau = np.clip(np.asarray(tau, dtype=float), 0.0, 1.0)
    if kind == "quintic":
        s = tau**3 * (10 - 15 * tau + 6 * tau**2)
        sd = 30 * tau**2 * (1 - tau) ** 2
        sdd = 60 * tau * (1 - tau) * (1 - 2 * tau)
        return s, sd, sdd
    if kind == "trapezoidal":
        a = float(accel_fraction)
        if not (0 < a <= 0.5):
            raise ValueError("accel_fraction must be in (0, 0.5], got %r" % (accel_fraction,))
        v = 1.0 / (1.0 - a)  # cruise speed so that the area under the trapezoid is 1
        acc = v / a
        rise, fall = tau < a, tau > 1 - a
        s = np.where(rise, 0.5 * acc * tau**2, np.where(fall, 1 - 0.5 * acc * (1 - tau) ** 2, v * (tau - a / 2)))
        sd = np.where(rise, acc * tau, np.where(fall, acc * (1 - tau), v))
        sdd = np.where(rise, acc, np.where(fall, -acc, 0.0))
        return s, sd, sdd
    raise ValueError('profile must be "quintic" or "trapezoidal", got %r' % (kind,))


def _segment(t, t0, t1, kind="quintic", accel_fraction=1.0 / 3.0):
    """Profile of a move from t0 to t1 sampled at t (0 before, 1 after), with time derivatives."""
    T = t1 - t0
    s, sd, sdd = profile((t - t0) / T, kind, accel_fraction)
    inside = (t > t0) & (t < t1)
    return s, np.where(inside, sd / T, 0.0), np.where(inside, sdd / T**2, 0.0)


def line(p0, p1, duration, profile="quintic", n=None, dt=None, accel_fraction=1.0 / 3.0):
    """Straight rest-to-rest line from p0 to p1 with a "quintic" or "trapezoidal" profile."""
    p0, p1 = _vec3("p0", p0), _vec3("p1", p1)
    t = _times(duration, n, dt)
    s, sd, sdd = _segment(t, 0.0, t[-1], profile, accel_fraction)
    d = p1 - p0
    return t, p0 + s[:, None] * d, sd[:, None] * d, sdd[:, None] * d


def circle(center, radius, frequency=1.0, turns=1.0, n=None, dt=None, phase=0.0):
    """Horizontal circle about center at constant angular speed 2 pi frequency (it starts moving)."""
    c = _vec3("center", center)
    radius, frequency = float(radius), float(frequency)
    if not (np.isfinite(radius) and radius > 0):
        raise ValueError("radius must be a positive number, got %r" % (radius,))
    if not (np.isfinite(frequency) and frequency > 0):
        raise ValueError("frequency must be a positive number, got %r" % (frequency,))
    t = _times(float(turns) / frequency, n, dt)
    w = 2 * np.pi * frequency
    phi = w * t + float(phase)
    cs, sn, z = np.cos(phi), np.sin(phi), np.zeros_like(t)
    p = c + radius * np.column_stack([cs, sn, z])
    pd = radius * w * np.column_stack([-sn, cs, z])
    pdd = -radius * w**2 * np.column_stack([cs, sn, z])
    return t, p, pd, pdd


def gate(start=(-0.1525, 0.0, -0.9), height=0.025, width=0.305, duration=0.5, direction=(1.0, 0.0, 0.0),
         blend=0.0, profile="quintic", cycle=False, n=None, dt=None):
    """Pick-and-place "gate" move: up by height, across by width along direction, down by height.

    The standard Delta benchmark cycle is 25 mm up, 305 mm across, 25 mm down. Each of the three
    strokes is a rest-to-rest profile whose time share goes with the square root of its length
    (equal peak acceleration for a quintic). blend in [0, 1) lets the horizontal stroke start
    before the lift ends and end after the descent starts (0: sequential, with stops at the corners).
    cycle=True appends the return move (there and back in 2 x duration).
    """
    start = _vec3("start", start)
    u = _vec3("direction", direction)
    u = u - u[2] * np.array([0.0, 0.0, 1.0])
    if np.linalg.norm(u) == 0:
        raise ValueError("direction must have a horizontal component")
    u /= np.linalg.norm(u)
    height, width, blend = float(height), float(width), float(blend)
    if not (height > 0 and width > 0 and np.isfinite(height) and np.isfinite(width)):
        raise ValueError("height and width must be positive numbers")
    if not (0 <= blend < 1):
        raise ValueError("blend must be in [0, 1), got %r" % (blend,))
    t = _times(duration * (2 if cycle else 1), n, dt)
    T = float(duration)
    wu, wa = np.sqrt(height), np.sqrt(width)
    tu = T * wu / (2 * wu + wa)  # lift time = descent time
    t_up, t_down = (0.0, tu), (T - tu, T)
    t_across = (tu * (1 - blend), T - tu * (1 - blend))

    def one_way(tt):
        z = np.array([0.0, 0.0, 1.0])
        su = _segment(tt, *t_up, profile)
        sa = _segment(tt, *t_across, profile)
        sdn = _segment(tt, *t_down, profile)
        out = []
        for k in range(3):
            out.append(height * (su[k] - sdn[k])[:, None] * z + width * sa[k][:, None] * u)
        out[0] = out[0] + start
        return out

    if not cycle:
        p, pd, pdd = one_way(t)
    else:
        back = t > T
        f = one_way(np.where(back, 2 * T - t, t))  # the return is the way there, played backwards
        p = f[0]
        pd = np.where(back[:, None], -f[1], f[1])
        pdd = f[2]
    return t, p, pd, pdd


def differentiate(t, p):
    """(t, p, pd, pdd) from sampled positions (second-order finite differences, for CSV input)."""
    t = np.asarray(t, dtype=float)
    p = np.asarray(p, dtype=float)
    if t.ndim != 1 or p.shape != (t.shape[0], 3):
        raise ValueError("need t of shape (N,) and p of shape (N, 3), got %s and %s" % (t.shape, p.shape))
    if t.shape[0] < 3:
        raise ValueError("need at least 3 samples, got %d" % t.shape[0])
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(p))):
        raise ValueError("t and p must be finite")
    if not np.all(np.diff(t) > 0):
        raise ValueError("t must be strictly increasing")
    pd = np.gradient(p, t, axis=0, edge_order=2)
    pdd = np.gradient(pd, t, axis=0, edge_order=2)
    return t, p, pd, pdd


# Named helpers for the command line (python -m pardyn size --trajectory NAME --param k=v).
HELPERS = {"line": line, "circle": circle, "gate": gate}
