#!/usr/bin/env python3
"""python_step.py -- step libwindshear's generic transport from Python.

The same aircraft as the C examples (ws_aircraft_generic), a constant
wind, fixed-step RK4 ws_step at a 50 Hz host frame, and a short summary.
It also flies the same start in still air and checks the library's
constant-wind property: the air-relative motion is unchanged and the
ground track moves by W t.  The start is NOT trimmed (fixed thrust and
elevator; in 60 s alpha goes from 4 to 16 deg and the airspeed from 72 to
52 m/s): the point is the constant-wind check, not the flight.  For a
trimmed start use windshear.trim / Aircraft.trim (ws_trim; doc/python.md,
examples/trim_table.c).

  make && python3 examples/python_step.py            # constant 10 m/s headwind
  python3 examples/python_step.py --wind -10 0 0 --seconds 60
  python3 examples/python_step.py --legacy   # legacy_host.c's converted
                                             # loop, in Python

The library is found through $WS_LIBRARY or ../build/libwindshear.so.
"""
import argparse
import math
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "python"))

import numpy as np  # noqa: E402

import windshear as ws  # noqa: E402

DEG = math.pi / 180.0


def start_state():
    # As examples/legacy_host.c: 72 m/s along the body, alpha 4 deg, pitch
    # 4 deg (flight path level at t = 0), 600 m above the origin, heading
    # north.  Untrimmed.
    return ws.make_state(vel=(72.0, 0.0, 72.0 * math.tan(4.0 * DEG)),
                         euler=(0.0, 4.0 * DEG, 0.0), pos=(0.0, 0.0, -600.0),
                         thrust=62000.0)


def fly_generic(wind_ned, seconds, dt):
    """The generic aircraft with the built-in aero model, in a constant
    wind and in still air; returns both trajectories."""
    cfg = ws.Config(density_mode=ws._lib.WS_DENSITY_CONSTANT,
                    density_kgpm3=1.10)    # the legacy host's density
    u = ws.Controls(elevator_rad=-1.0 * DEG, thrust_cmd=62000.0)
    n = int(round(seconds / dt))
    out = []
    for w in (ws.Wind.constant(wind_ned), None):
        sim = ws.Sim(ws.Aircraft.generic(), w, cfg, start_state())
        out.append(sim.run(n, dt, u))
    return out


# ---- examples/legacy_host.c's converted loop, in Python -----------------
HOST = dict(mass=64000.0, S=145.0, cbar=4.57, Iyy=6.1e6, CL0=0.71, CLa=6.09,
            CD0=0.155, k=0.05, Cm0=0.0754, Cma=-0.6, Cmq=-17.0, Cmde=-1.2,
            thrust=62000.0)


def host_force(fin, fout):
    """legacy_host.c's host_aero as a ws_force_fn: body X, Z and M from
    rho, V, alpha and the pitch rate relative to the air (Eq. 2.17)."""
    a, air = HOST, fin.air[0]
    V, al, q_rel = air.airspeed_mps, air.alpha_rad, air.omega_rel_body_radps[1]
    qS = 0.5 * air.rho_kgpm3 * V * V * a["S"]
    CL = a["CL0"] + a["CLa"] * al
    CD = a["CD0"] + a["k"] * CL * CL
    Cm = (a["Cm0"] + a["Cma"] * al + a["Cmq"] * q_rel * a["cbar"] / (2 * V)
          + a["Cmde"] * fin.controls[0].elevator_rad)
    ctypes_zero(fout)
    fout.force_body_N[0] = -qS * CD * math.cos(al) + qS * CL * math.sin(al) \
        + a["thrust"]
    fout.force_body_N[2] = -qS * CD * math.sin(al) - qS * CL * math.cos(al)
    fout.moment_body_Nm[1] = qS * a["cbar"] * Cm
    return 0


def ctypes_zero(s):
    import ctypes
    ctypes.memset(ctypes.byref(s), 0, ctypes.sizeof(s))


def host_wind(t, X):
    """legacy_host.c's host_wind: a 20 m/s headwind-to-tailwind reversal
    over 3 km (W_XE, positive toward the north, i.e. from the south, and
    its gradient dW_XE/dX_E)."""
    L, x = 3000.0, X[0] - 2000.0
    G = np.zeros((3, 3))
    G[0, 0] = 10.0 / (0.5 * L) / math.cosh(x / (0.5 * L)) ** 2
    return np.array([10.0 * math.tanh(x / (0.5 * L)), 0.0, 0.0]), G


def fly_legacy(seconds=60.0, dt=0.02):
    cfg = ws.Config(density_mode=ws._lib.WS_DENSITY_CONSTANT,
                    density_kgpm3=1.10)
    ac = ws.Aircraft.generic()
    ac.mass_kg, ac.Iyy_kgm2 = HOST["mass"], HOST["Iyy"]
    sim = ws.Sim(ac, ws.Wind.callback(host_wind), cfg, start_state())
    sim.set_force_model(host_force)
    u = ws.Controls(elevator_rad=-1.0 * DEG, thrust_cmd=HOST["thrust"])
    return sim.run(int(round(seconds / dt)), dt, u, air=False)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--wind", nargs=3, type=float, default=(-10.0, 0.0, 0.0),
                    metavar=("WN", "WE", "WD"),
                    help="constant wind, F_E north-east-down, m/s "
                    "(default: 10 m/s headwind)")
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--dt", type=float, default=0.02, help="host frame, s")
    ap.add_argument("--legacy", action="store_true",
                    help="run legacy_host.c's converted loop instead")
    args = ap.parse_args(argv)

    print("libwindshear %s via ctypes (%s)" % (ws.version(),
                                               ws._lib.lib().path))
    if args.legacy:
        tr = fly_legacy(args.seconds, args.dt)
        print("libwindshear, headwind -> tailwind shear:  x = %7.0f m, "
              "h = %5.0f m" % (tr["x"][-1], -tr["z"][-1]))
        return 0

    W = np.array(args.wind)
    t0 = time.perf_counter()
    windy, still = fly_generic(W, args.seconds, args.dt)
    wall = time.perf_counter() - t0
    n = len(windy) - 1
    ac = ws.Aircraft.generic()
    h = -windy["z"]
    V = windy.air["airspeed_mps"]
    print("aircraft   %s, %.0f kg; built-in aero; RK4 ws_step, dt = %g s"
          % (ac.name.decode(), ac.mass_kg, args.dt))
    print("wind       constant (%g, %g, %g) m/s NED" % tuple(W))
    print("flight     %d steps, t = %.2f s, status %s"
          % (n, windy.t[-1], ws.STATUS_NAME[windy.status]))
    print("height     %.1f -> %.1f m (min %.1f m)" % (h[0], h[-1], h.min()))
    print("airspeed   %.2f -> %.2f m/s (min %.2f, max %.2f)"
          % (V[0], V[-1], V.min(), V.max()))
    print("alpha      %.2f -> %.2f deg;  theta %.2f -> %.2f deg"
          % (windy.air["alpha_rad"][0] / DEG, windy.air["alpha_rad"][-1] / DEG,
             windy["theta"][0] / DEG, windy["theta"][-1] / DEG))
    print("ground     x = %.1f m north, y = %.1f m east"
          % (windy["x"][-1], windy["y"][-1]))
    shift = windy.x[-1, 10:13] - still.x[-1, 10:13]
    dev_air = np.abs(windy.x[:, 1:10] - still.x[:, 1:10]).max()
    dev_pos = np.abs(windy.x[:, 10:13] - still.x[:, 10:13]
                     - np.outer(still.t, W)).max()
    print("vs still air: track shift (%.3f, %.3f, %.3f) m = W t with W t = "
          "(%.3f, %.3f, %.3f) m" % (tuple(shift) + tuple(W * windy.t[-1])))
    print("             max |air-relative state difference| = %.3g, "
          "max |shift - W t| = %.3g m" % (dev_air, dev_pos))
    print("Python wall time %.3f s for 2 x %d steps (with air data)"
          % (wall, n))
    return 0 if dev_air < 1e-9 and dev_pos < 1e-6 else 1


if __name__ == "__main__":
    sys.exit(main())
