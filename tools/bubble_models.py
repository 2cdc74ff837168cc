#!/usr/bin/python3
"""Phenomenological models of bubble formation at a single orifice, 2-D bed (per unit depth).

Both models take the bubble as a circle of area A growing at the orifice and rising under
buoyancy against its added mass (potential flow around a cylinder: added-mass coefficient
C_m = 1; the emulsion is an inviscid liquid of the bed's density).  The centre starts at the
orifice; the bubble detaches when the centre has risen one radius.  See
doc/validation/bubble.md for the derivation.

davidson_harrison: all gas injected through the orifice enters the bubble,
    dA/dt = Q = w_orifice * v_inj.
    Then s(t) = g t^2 / (4 (1 + C_m)), and detachment at s = sqrt(Q t / pi) gives
    t_d = (4 (1 + C_m) / g)^(2/3) (Q / pi)^(1/3).
leakage: as above, but gas leaks into the emulsion through the bubble boundary at the
    minimum-fluidisation velocity (the assumption of the Zenz / Yang / Caram-Hsu family of
    models, in its simplest form):
    dA/dt = Q - U_mf * pi * D,  D = 2 sqrt(A / pi).
"""

import argparse
import math
import sys

G = 9.81
ADDED_MASS_CYLINDER = 1.0


def davidson_harrison(width, v_inj, t_end=0.6, dt=1e-4):
    """Times and equivalent diameters up to detachment, and the detachment time."""
    q = width * v_inj
    t_detach = (4.0 * (1.0 + ADDED_MASS_CYLINDER) / G) ** (2.0 / 3.0) * (q / math.pi) ** (1.0 / 3.0)
    times, diameters = [], []
    t = 0.0
    while t <= min(t_detach, t_end) + 1e-12:
        times.append(t)
        diameters.append(2.0 * math.sqrt(q * t / math.pi))
        t += dt
    return times, diameters, t_detach


def leakage(width, v_inj, u_mf, t_end=0.6, dt=1e-5):
    """Explicit integration of area and rise with leakage at U_mf through the boundary."""
    q = width * v_inj
    area, momentum, rise, t = 0.0, 0.0, 0.0, 0.0
    times, diameters = [0.0], [0.0]
    while t < t_end:
        diameter = 2.0 * math.sqrt(area / math.pi)
        area = max(area + dt * (q - u_mf * math.pi * diameter), 0.0)
        # d/dt [(1 + C_m) A ds/dt] = g A
        momentum += dt * G * area
        if area > 0.0:
            rise += dt * momentum / ((1.0 + ADDED_MASS_CYLINDER) * area)
        t += dt
        times.append(t)
        diameters.append(2.0 * math.sqrt(area / math.pi))
        if area > 0.0 and rise >= math.sqrt(area / math.pi):
            return times, diameters, t
    return times, diameters, float("nan")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--width", type=float, default=0.015, help="orifice width (m)")
    parser.add_argument("--vinj", type=float, nargs="+", default=[5.0, 10.0, 15.0, 20.0])
    parser.add_argument("--umf", type=float, default=0.08, help="U_mf (m/s)")
    args = parser.parse_args(argv)
    print("model               v_inj(m/s)  t_detach(s)  D_e at detachment(m)")
    for v in args.vinj:
        t, d, td = davidson_harrison(args.width, v)
        print(f"davidson_harrison   {v:10.2f}  {td:11.4f}  {d[-1]:20.4f}")
        t, d, td = leakage(args.width, v, args.umf)
        print(f"leakage             {v:10.2f}  {td:11.4f}  {d[-1]:20.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
