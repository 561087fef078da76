#!/usr/bin/env python3
"""python_approach.py -- an approach scenario through the SYNTHETIC
JAWS-like field from Python, with its flights plotted.

The PA (B727) flies the dissertation's approach along a Table 5.1 path
through one snapshot of the bundled synthetic data (steady, clamped at
the box faces), with the go-around re-runs that classify the path
(Ch. V-1).  It prints the results and draws height, airspeed, the path-frame
wind and the F-factor against the along-track distance for every flight
flown.

    make && python3 examples/python_approach.py                 # AB, 5AU1847
    python3 examples/python_approach.py --path CD --snapshot 5AU1850 \\
        --out doc/img/python_approach_CD.png

The field is SYNTHETIC (analytic cells sampled on the JAWS grid), not the
JAWS measurements, so results differ from the dissertation's tables.
"""
import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "python"))

import numpy as np  # noqa: E402

import windshear as ws  # noqa: E402

FLIGHTS = ("primary", "go-around 15 deg", "go-around 20 deg")


def fly(path, snapshot, aircraft):
    grid = ws.Grid.jaws_synth(snapshot)
    wind = grid.wind(outside="clamp")
    spec = ws.ScenarioSpec("approach", path=path, classify=1)
    sc = ws.Scenario(spec, ws.Aircraft.builtin(aircraft), wind)
    return sc, sc.run()


def summary(path, snapshot, aircraft, r):
    ft = 0.3048
    print("%s along %s through SYNTHETIC %s" % (aircraft, path, snapshot))
    print("  trim        V = %.1f m/s (%.0f kt), alpha = %.2f deg, "
          "thrust = %.0f N" % (r["trim_airspeed_mps"],
                               ws.from_si(r["trim_airspeed_mps"], "kt"),
                               math.degrees(r["trim_alpha_rad"]),
                               r["trim_thrust_N"]))
    print("  outcome     %s; severity: %s (left cone: %s; flights: %d)" % (
        r["outcome_name"], r["severity_name"], bool(r["left_cone"]),
        r["n_flights"]))
    if r["window_reached"]:
        print("  CAT II      dZ = %.1f ft, dY = %.1f ft, dU = %.1f kt (%s)" % (
            r["dZ100_m"] / ft, r["dY100_m"] / ft,
            ws.from_si(r["dU100_mps"], "kt"),
            "met" if r["window_met"] else "missed"))
    print("  F-factor    peak %.3f, 1 km peak %.3f; min height %.1f m" % (
        r["ffactor_peak"], r["ffactor_1km_peak"], r["min_height_m"]))


def plot(sc, r, title, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
    for k in range(r["n_flights"]):
        c = sc.columns(k)
        x = c["x_path_m"] / 1000.0
        ax[0].plot(x, c["height_m"], label=FLIGHTS[k])
        ax[1].plot(x, c["airspeed_mps"], label=FLIGHTS[k])
        if k == 0:
            ax[0].plot(x, c["height_m"] - c["dz_m"], "k:", lw=1,
                       label="glide slope")
            ax[2].plot(x, c["wind_x_mps"], label="W_x (tailwind +)")
            ax[2].plot(x, c["wind_z_mps"], label="W_z (down +)")
            ax[3].plot(x, c["ffactor"], label="F-factor")
    ax[0].set_ylabel("height, m")
    ax[1].set_ylabel("airspeed, m/s")
    ax[2].set_ylabel("wind, m/s")
    ax[3].set_ylabel("F")
    ax[3].set_xlabel("along-track distance from touchdown, km")
    for a in ax:
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8)
    ax[0].set_title(title)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=90)
    print("wrote", out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--path", default="AB")
    ap.add_argument("--snapshot", default="5AU1847")
    ap.add_argument("--aircraft", default="PA")
    ap.add_argument("--out", default=None, help="PNG to write (default: "
                    "none; needs matplotlib)")
    args = ap.parse_args(argv)
    sc, r = fly(args.path, args.snapshot, args.aircraft)
    summary(args.path, args.snapshot, args.aircraft, r)
    if args.out:
        plot(sc, r, "%s approach along %s, SYNTHETIC %s: %s" % (
            args.aircraft, args.path, args.snapshot, r["severity_name"]),
            args.out)
    return 0 if r["outcome"] != ws._lib.WS_OUTCOME_FAILED else 1


if __name__ == "__main__":
    sys.exit(main())
