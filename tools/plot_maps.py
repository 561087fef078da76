#!/usr/bin/env python3
"""Maps of the SYNTHETIC JAWS-like data set in the style of Chang (1985)
Figs. 3.3, 4.4 and 4.6, plus an along-path diagnostics plot, into doc/img/.

    make                                  # build/libwindshear.so
    python3 tools/plot_maps.py [--data data/5AU1847.wsg] [--out doc/img]

Needs numpy and matplotlib, and the Python package in python/windshear
(ctypes over build/libwindshear.so; WS_LIBRARY overrides the library).

What each figure shows (dissertation text, Ch. III-IV):
  Fig. 3.3  ground-level (z = 0) horizontal wind vectors of 5AU1847 with the
            intended flight paths AB, YZ, CD, GH, IJ, KL and their
            effective centres (solid circles; Tables 5.1-5.2).
  Fig. 4.4  the longitudinal wind component W_LONG (u, toward +x = east) at
            the 820 ft (250 m) level, at 410 ft (125 m, interpolated,
            Eq. 4.1) and at ground level, as 3-D surfaces.
  Fig. 4.6  dW_LONG/dx interpolated to 410 ft (125 m) (Eq. 4.2-4.3).
  path_AB   tailwind, vertical wind, N_S and the F-factor with its 1 km mean
            along AB at 30 m above the ground (ws_path_diagnostics).

Axes are the dissertation's: x east and y SOUTH, in km from the data set's
north-west corner (the y axis is drawn downward so north is up).
Everything here is SYNTHETIC, not JAWS measurements.
"""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "python"))

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from mpl_toolkits.mplot3d import Axes3D  # noqa: E402,F401

import windshear as ws  # noqa: E402

KT = 1852.0 / 3600.0
PATHS = ("AB", "YZ", "CD", "GH", "IJ", "KL")
LABEL = "SYNTHETIC JAWS-like"


def node_axes(grid):
    """Dissertation coordinates of the nodes: x east (nx,), y south (ny,)."""
    x, y_north, z = grid.axes()
    return x, -y_north, z  # site ENU origin = the NW corner


def level_field(wind, x, ys, agl_m, grad=False):
    """Sample the grid wind on the (ys, x) lattice at height agl_m.
    Returns u (ny, nx) (east) or du/dx (ny, nx) when grad."""
    X, Y = np.meshgrid(x, ys)
    pos = np.column_stack([-Y.ravel(), X.ravel(), np.full(X.size, -agl_m)])
    s = wind.sample(0.0, pos)
    if grad:
        # d W_YE / d Y_E = du/dx (east component along east)
        return s.grad[:, 1, 1].reshape(X.shape)
    return s.wind[:, 1].reshape(X.shape)


def path_line(name, half_len_m=9000.0, label_at_m=5000.0):
    """Path ends (x east km, y south km) at +-half_len_m from the reference
    point, then the label position and the reference point."""
    p = ws.jaws_path(name)
    n0, e0 = p["ref_ned_m"]
    az = p["azimuth_rad"]
    s = np.array([-half_len_m, half_len_m, label_at_m])
    e = e0 + s * np.sin(az)
    n = n0 + s * np.cos(az)
    return e[:2] / 1e3, -n[:2] / 1e3, (e[2] / 1e3, -n[2] / 1e3), \
        (e0 / 1e3, -n0 / 1e3)


def fig_3_3(grid, out):
    x, ys, _ = node_axes(grid)
    u = grid.get_var("u")[0]
    v = grid.get_var("v")[0]
    # grid rows run south -> north (y_north increasing); dissertation y
    # (south) decreases along them
    spd = np.hypot(u, v)
    fig, ax = plt.subplots(figsize=(7.5, 7.0))
    cf = ax.contourf(x / 1e3, ys / 1e3, spd / KT, levels=np.arange(0, 30, 2.5),
                     cmap="Blues")
    fig.colorbar(cf, ax=ax, label="horizontal wind speed at z = 0 (kt)")
    k = 2
    # quiver's default angles='uv' draws (U, V) in screen axes, so V = v
    # (north) points up whatever the y axis direction
    ax.quiver(x[::k] / 1e3, ys[::k] / 1e3, u[::k, ::k], v[::k, ::k],
              scale=220, width=0.0022, color="k")
    for name in PATHS:
        ex, sy, (lx, ly), (cx, cy) = path_line(name)
        line, = ax.plot(ex, sy, lw=1.4)
        ax.plot([cx], [cy], "o", color="k", ms=5)
        ax.annotate(name, (lx, ly), fontsize=10, color=line.get_color(),
                    fontweight="bold", xytext=(4, 4),
                    textcoords="offset points")
    ax.set_xlim(0, 12)
    ax.set_ylim(12, 0)  # y south drawn downward: north up
    ax.set_aspect("equal")
    ax.set_xlabel("x (km, east, from the NW corner)")
    ax.set_ylabel("y (km, south, from the NW corner)")
    ax.set_title("%s 5AU1847: ground-level wind vectors and intended paths\n"
                 "(like Chang 1985 Fig. 3.3; not JAWS measurements)" % LABEL,
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def surface(ax, x, ys, f, title, zlabel):
    X, Y = np.meshgrid(x / 1e3, ys / 1e3)
    ax.plot_surface(X, Y, f, cmap="coolwarm", rstride=2, cstride=2,
                    linewidth=0, antialiased=True)
    ax.set_xlabel("x (km)")
    ax.set_ylabel("y (km, south)")
    ax.set_zlabel(zlabel)
    ax.set_ylim(12, 0)
    ax.set_title(title, fontsize=9)
    ax.view_init(elev=30, azim=-60)


def fig_4_4(grid, wind, out):
    x, ys, _ = node_axes(grid)
    fig = plt.figure(figsize=(7.0, 13.0))
    for k, (h, what) in enumerate(((250.0, "the 820 ft (250 m) level"),
                                   (125.0, "the 410 ft (125 m) level "
                                           "(interpolated)"),
                                   (0.0, "ground level"))):
        ax = fig.add_subplot(3, 1, k + 1, projection="3d")
        u = level_field(wind, x, ys, h)
        surface(ax, x, ys, u / KT, "(%s) W_LONG at %s" % ("abc"[k], what),
                "W_LONG (kt)")
    fig.suptitle("%s 5AU1847: longitudinal wind W_LONG (u, east +)\n"
                 "(like Chang 1985 Fig. 4.4)" % LABEL, fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)


def fig_4_6(grid, wind, out):
    x, ys, _ = node_axes(grid)
    g = level_field(wind, x, ys, 125.0, grad=True)
    fig = plt.figure(figsize=(7.5, 5.5))
    ax = fig.add_subplot(1, 1, 1, projection="3d")
    surface(ax, x, ys, g, "%s 5AU1847: dW_LONG/dx at 410 ft (125 m)\n"
            "(Eq. 4.2-4.3; like Chang 1985 Fig. 4.6)" % LABEL, "1/s")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return float(np.abs(g).max())


def fig_path(wind, out, name="AB", agl_m=30.0, V=70.0):
    p = ws.jaws_path(name)
    n0, e0 = p["ref_ned_m"]
    az = p["azimuth_rad"]
    L = 6000.0
    start = (n0 - L * np.cos(az), e0 - L * np.sin(az), -agl_m)
    pts = ws.path_diagnostics(wind, 0.0, start, az, 0.0, V, 25.0, 481)
    ok = pts["status"] == 0
    s = (pts["s_m"] - L) / 1e3
    fig, axs = plt.subplots(4, 1, figsize=(7, 9), sharex=True)
    axs[0].plot(s[ok], -pts["tailwind_mps"][ok] / KT)
    axs[0].set_ylabel("headwind (kt)")
    axs[1].plot(s[ok], pts["updraft_mps"][ok])
    axs[1].set_ylabel("w up (m/s)")
    axs[2].plot(s[ok], pts["ns_ps2"][ok])
    axs[2].set_ylabel("N_S (1/s^2)")
    axs[3].plot(s[ok], pts["f_factor"][ok], label="F")
    axs[3].plot(s[ok], pts["f_factor_1km"][ok], label="F, 1 km mean")
    axs[3].axhline(0.105, color="r", lw=0.8, ls="--", label="0.105")
    axs[3].set_ylabel("F-factor")
    axs[3].legend(fontsize=8)
    axs[3].set_xlabel("distance along %s from the reference point (km)" % name)
    axs[0].set_title("%s 5AU1847 along %s at %.0f m, V = %.0f m/s (level "
                     "path, frozen)" % (LABEL, name, agl_m, V), fontsize=9)
    for a in axs:
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return float(np.nanmax(pts["f_factor_1km"][ok]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--data", default=os.path.join(ROOT, "data",
                                                   "5AU1847.wsg"))
    ap.add_argument("--out", default=os.path.join(ROOT, "doc", "img"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    grid = ws.Grid.load(a.data)
    wind = grid.wind(time_clamp=True)
    fig_3_3(grid, os.path.join(a.out, "jaws_fig3_3_ground_vectors.png"))
    fig_4_4(grid, wind, os.path.join(a.out, "jaws_fig4_4_wlong.png"))
    gmax = fig_4_6(grid, wind, os.path.join(a.out, "jaws_fig4_6_dudx_125m.png"))
    fmax = fig_path(wind, os.path.join(a.out, "jaws_path_AB.png"))
    print("wrote %s/jaws_{fig3_3_ground_vectors,fig4_4_wlong,"
          "fig4_6_dudx_125m,path_AB}.png" % a.out)
    print("max |dW_LONG/dx| at 125 m: %.4f 1/s; max 1 km F along AB at 30 m:"
          " %.3f" % (gmax, fmax))


if __name__ == "__main__":
    main()
