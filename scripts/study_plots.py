#!/usr/bin/env python3
"""Draw the Chapter V study figures from the CSV files ws-study writes.

    build/bin/ws-study all                 # writes build/study/*.csv
    python3 scripts/study_plots.py         # writes doc/img/study_*.png

Options: --in DIR (default build/study), --out DIR (default doc/img).
Exit status 1, with a message, when DIR holds none of the CSV files.
Every figure is labelled SYNTHETIC: the wind field is the project's
JAWS-like analytic field, not the JAWS measurements.
"""
import argparse
import csv
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

FT = 0.3048
KT = 1852.0 / 3600.0
DEG = math.pi / 180.0
SYN = "SYNTHETIC JAWS-like field (not JAWS data)"


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k, v in list(r.items()):
            try:
                r[k] = float(v)
            except (TypeError, ValueError):
                pass
    return rows


def traj_groups(rows, key=("path", "variant", "aircraft", "index", "seed",
                           "flight")):
    g = defaultdict(list)
    for r in rows:
        g[tuple(r[k] for k in key)].append(r)
    return g


def col(rs, name, scale=1.0):
    return np.array([r[name] for r in rs], dtype=float) * scale


def save(fig, out, name):
    fig.text(0.99, 0.005, SYN, ha="right", va="bottom", fontsize=7,
             color="0.4")
    p = os.path.join(out, name)
    fig.savefig(p, dpi=110)
    plt.close(fig)
    print("wrote", p)


# ---- Figs. 5.2-5.3: approaches with go-around re-runs --------------------
def fig_table51(d, out):
    rows = read(os.path.join(d, "table51_traj.csv"))
    summ = {r["path"]: r for r in read(os.path.join(d, "table51.csv"))}
    g = traj_groups(rows)
    fig, ax = plt.subplots(4, 3, figsize=(12, 11), sharex="col")
    names = ["primary", "go-around 15 deg", "go-around 20 deg"]
    for i, p in enumerate(["AB", "YZ", "CD", "GH"]):
        for (path, _v, _a, _i, _s, fl), rs in sorted(g.items()):
            if path != p:
                continue
            x = col(rs, "x_path_m", 1 / FT / 1000)
            ax[i, 0].plot(x, col(rs, "height_m", 1 / FT), label=names[int(fl)])
            ax[i, 1].plot(x, col(rs, "airspeed_mps", 1 / KT))
            ax[i, 2].plot(x, col(rs, "theta_rad", 1 / DEG))
        s = summ[p]
        ax[i, 0].set_title("%s z0=%.0f ft: ours %s" % (p, s["z0_ft"],
                                                       s["severity"]),
                           fontsize=9)
        ax[i, 0].set_ylabel("height [ft]")
        ax[i, 1].set_ylabel("airspeed [kt]")
        ax[i, 2].set_ylabel("pitch [deg]")
        ax[i, 0].legend(fontsize=7)
    for a in ax[-1]:
        a.set_xlabel("distance from touchdown [1000 ft]")
    fig.suptitle("Table 5.1 / Figs. 5.2-5.3: PA approaches with go-around "
                 "re-runs")
    fig.tight_layout()
    save(fig, out, "study_table51.png")


# ---- Figs. 5.5-5.7: takeoffs ----------------------------------------------
def fig_table52(d, out):
    rows = read(os.path.join(d, "table52_traj.csv"))
    g = traj_groups(rows)
    fig, ax = plt.subplots(2, 2, figsize=(12, 8))
    for (path, var, _a, idx, _s, fl), rs in sorted(g.items()):
        x = col(rs, "x_path_m", 1 / FT / 1000)
        h = col(rs, "height_m", 1 / FT)
        z0 = rs[0]["z0_ft"]
        lab = "%s z0=%.0f ft" % (path, z0) if var != "still-air" else \
            "still air"
        a = ax[0, 0] if var in ("A", "still-air") else ax[0, 1]
        a.plot(x, h, label=lab)
        b = ax[1, 0] if var in ("A", "still-air") else ax[1, 1]
        b.plot(x, -col(rs, "wind_x_mps", 1 / KT), label=lab)
    ax[0, 0].set_title("Table 5.2 paths (Figs. 5.5-5.6)")
    ax[0, 1].set_title("Fig. 5.7: CD with the centre at 330, 164, -33 ft")
    for a in ax[0]:
        a.set_ylabel("height [ft]")
        a.legend(fontsize=7)
    for a in ax[1]:
        a.set_ylabel("headwind [kt]")
        a.set_xlabel("distance from brake release [1000 ft]")
    fig.tight_layout()
    save(fig, out, "study_table52.png")


# ---- Figs. 5.9-5.16: 11-path sweeps ---------------------------------------
def fig_sweep(d, out, path):
    rows = read(os.path.join(d, "sweep_%s.csv" % path))
    tr = traj_groups(read(os.path.join(d, "sweep_%s_traj.csv" % path)))
    # windows
    fig, ax = plt.subplots(1, 2, figsize=(12, 5))
    for r in rows:
        n = int(r["index"])
        if not math.isfinite(r["dZ100_ft"]):
            continue
        ax[0].plot(r["dU100_kt"], r["dZ100_ft"], "o", color="C0")
        ax[0].annotate(str(n), (r["dU100_kt"], r["dZ100_ft"]), fontsize=8,
                       xytext=(3, 3), textcoords="offset points")
        ax[1].plot(r["dY100_ft"], r["dV100_kt"], "o", color="C1")
        ax[1].annotate(str(n), (r["dY100_ft"], r["dV100_kt"]), fontsize=8,
                       xytext=(3, 3), textcoords="offset points")
    ax[0].axhspan(-12, 12, color="C2", alpha=0.15)
    ax[0].axhline(0, color="0.8")
    ax[0].axvline(0, color="0.8")
    ax[0].set_xlabel("dU100 [kt]")
    ax[0].set_ylabel("dZ100 [ft]")
    ax[0].set_title("longitudinal window (dZ +-12 ft)")
    ax[1].axvspan(-75, 75, color="C2", alpha=0.15)
    ax[1].set_xlabel("dY100 [ft]")
    ax[1].set_ylabel("dV100 [kt]")
    ax[1].set_title("lateral window (dY +-75 ft)")
    missing = [str(int(r["index"])) for r in rows
               if not math.isfinite(r["dZ100_ft"])]
    fig.suptitle("%s: 11 flights at the CAT II window (Figs. %s)%s" % (
        path, "5.10-5.11" if path == "CD" else "5.14-5.15",
        "; not reaching it: " + ",".join(missing) if missing else ""))
    fig.tight_layout()
    save(fig, out, "study_sweep_%s_window.png" % path)
    # trajectories of flights 5..11 and their longitudinal wind
    fig, ax = plt.subplots(3, 1, figsize=(10, 10), sharex=True)
    for k, rs in sorted(tr.items(), key=lambda kv: kv[0][3]):
        n = int(k[3])
        if k[5] != 0:
            continue
        x = col(rs, "x_path_m", 1 / FT / 1000)
        if n >= 5:
            ax[0].plot(x, col(rs, "height_m", 1 / FT), label="%d" % n)
            ax[1].plot(x, -col(rs, "wind_x_mps", 1 / KT), label="%d" % n)
        # intended paths of all 11 with their centre points (Fig. 5.9)
        z0 = rs[0]["z0_ft"]
        xs = np.array([x[0], 0.0])
        ax[2].plot(xs, np.array([rs[0]["height_m"] / FT, 0.0]), color="0.6")
        ax[2].plot(-z0 / math.tan(3 * DEG) / 1000, z0, "ko", ms=4)
        ax[2].annotate(str(n), (-z0 / math.tan(3 * DEG) / 1000, z0),
                       fontsize=7, xytext=(2, 2), textcoords="offset points")
    ax[0].set_ylabel("height [ft]")
    ax[0].legend(fontsize=7, ncol=7)
    ax[1].set_ylabel("headwind [kt]")
    ax[2].set_ylabel("intended path, CM [ft]")
    ax[2].set_xlabel("distance from touchdown [1000 ft]")
    fig.suptitle("%s: flights 5-11 (Fig. %s) and the 11 intended paths "
                 "(Fig. %s)" % (path, "5.12" if path == "CD" else "5.16",
                                "5.9" if path == "CD" else "5.13"))
    fig.tight_layout()
    save(fig, out, "study_sweep_%s_traj.png" % path)


# ---- Tables 5.4-5.5: cases -------------------------------------------------
def fig_cases(d, out):
    rows = read(os.path.join(d, "cases.csv"))
    ref = {(r["path"], r["index"]): r for r in rows if r["variant"] == "A"}
    fig, ax = plt.subplots(1, 4, figsize=(15, 4))
    for ci, cs in enumerate("BCDE"):
        for qi, (q, u) in enumerate([("dZ100_ft", "ft")]):
            pass
        xs, ys = [], []
        for r in rows:
            if r["variant"] != cs:
                continue
            a = ref[(r["path"], r["index"])]
            xs.append(a["dZ100_ft"])
            ys.append(r["dZ100_ft"] - a["dZ100_ft"])
        ax[ci].plot(xs, ys, "o", ms=4)
        ax[ci].axhline(0, color="0.7")
        ax[ci].set_title("Case %s - Case A" % cs)
        ax[ci].set_xlabel("dZ100, Case A [ft]")
    ax[0].set_ylabel("difference in dZ100 [ft]")
    fig.suptitle("Tables 5.4-5.5: five modelling cases over 44 flights")
    fig.tight_layout()
    save(fig, out, "study_cases.png")


# ---- Figs. 5.17-5.18: N_S time ratios ---------------------------------------
def fig_ns(d, out):
    rows = read(os.path.join(d, "ns.csv"))
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
    for i, (k, thr) in enumerate([("ns_tr1", "5e-5"), ("ns_tr2", "1e-4")]):
        for p, m in zip(["AB", "CD", "YZ", "IJ"], "os^d"):
            rs = [r for r in rows if r["path"] == p]
            ok = [r for r in rs if math.isfinite(r["dZ100_ft"])]
            ax[i].plot([r[k] for r in ok], [abs(r["dZ100_ft"]) for r in ok],
                       m, label=p)
            bad = [r for r in rs if not math.isfinite(r["dZ100_ft"])]
            if bad:
                ax[i].plot([r[k] for r in bad], [0] * len(bad), "x",
                           color="r", label=p + " (no window)")
        ax[i].set_xlabel("time ratio of |N_S| >= %s s^-2" % thr)
        ax[i].set_ylabel("|dZ100| [ft]")
        ax[i].legend(fontsize=7)
    fig.suptitle("Figs. 5.17-5.18: window deviation vs N_S time ratio "
                 "(Case A, 44 flights)")
    fig.tight_layout()
    save(fig, out, "study_ns.png")


# ---- Figs. 5.23-5.25: wagon wheel -------------------------------------------
SDS = [("sd_psi_deg", "yaw [deg]"), ("sd_theta_deg", "pitch [deg]"),
       ("sd_phi_deg", "roll [deg]"), ("sd_beta_deg", "sideslip [deg]"),
       ("sd_alpha_deg", "alpha [deg]"), ("sd_thrust_ratio", "thrust ratio"),
       ("sd_sink_fps", "sink rate [ft/s]")]
GSDS = [("sd_dWxdx", "dWx/dx [1/s]"), ("sd_dWxdz", "dWx/dz [1/s]"),
        ("sd_dWzdx", "dWz/dx [1/s]"), ("sd_dWzdz", "dWz/dz [1/s]")]


def fig_wagon(d, out):
    rows = read(os.path.join(d, "wagon.csv"))
    field = read(os.path.join(d, "field_820ft_1847.csv"))
    # Fig. 5.23
    fig, ax = plt.subplots(figsize=(7, 7))
    x = col(field, "x_m", 1e-3)
    y = col(field, "y_m", 1e-3)
    ax.quiver(x, y, col(field, "u_east_mps"), -col(field, "u_south_mps"),
              scale=300, width=0.002)
    r = 18000 * FT / 1000
    for k in range(12):
        th = 30 * k * DEG
        ax.plot([5.25 - r * math.cos(th), 5.25 + r * math.cos(th)],
                [5.85 - r * math.sin(th), 5.85 + r * math.sin(th)], "r-",
                lw=0.8)
        ax.annotate(str(k + 1), (5.25 - r * math.cos(th),
                                 5.85 - r * math.sin(th)), color="r",
                    fontsize=8)
    ax.add_patch(plt.Circle((5.25, 5.85), r, fill=False, ls="--"))
    ax.set_xlim(-1, 13)
    ax.set_ylim(13, -1)  # y south, as the dissertation draws it
    ax.set_aspect("equal")
    ax.set_xlabel("x east [km]")
    ax.set_ylabel("y south [km]")
    ax.set_title("Fig. 5.23: 12 spokes (number at the entry) over the "
                 "820 ft wind")
    save(fig, out, "study_wagon_paths.png")
    # Figs. 5.24-5.25
    for figname, items, title in [
            ("study_wagon_sd.png", SDS, "Fig. 5.24: SD from trim in the "
             "cell"),
            ("study_wagon_gradients.png", GSDS, "Fig. 5.25: SD of the "
             "gradients met")]:
        n = len(items)
        fig, ax = plt.subplots((n + 1) // 2, 2, figsize=(11, 2.6 * (
            (n + 1) // 2)), squeeze=False)
        for j, (k, lab) in enumerate(items):
            a = ax[j // 2, j % 2]
            for v, m, name in [("none", "s", "no gradients (Case E)"),
                               ("grad", "o", "gradients (Case A)"),
                               ("twice", "^", "twice the gradients")]:
                rs = sorted([r for r in rows if r["variant"] == v],
                            key=lambda r: r["index"])
                a.plot([r["index"] for r in rs], [r[k] for r in rs],
                       m + "-", label=name, ms=4)
                gc = [r for r in rs if r["outcome"] == "ground contact"]
                a.plot([r["index"] for r in gc], [r[k] for r in gc], "x",
                       color="k", ms=6)
            a.set_ylabel(lab)
            a.set_xlabel("spoke")
            a.set_xticks(range(1, 13))
        ax[0, 0].legend(fontsize=7)
        if n % 2:
            ax[-1, -1].axis("off")
        fig.suptitle(title + " (x: ground contact)")
        fig.tight_layout()
        save(fig, out, figname)


# ---- issue 6 item 4: turbulence --------------------------------------------
def fig_turb(d, out):
    w = read(os.path.join(d, "wagon.csv"))
    t = read(os.path.join(d, "turb.csv"))
    groups = [("none", w, "no grad."), ("grad", w, "grad."),
              ("twice", w, "2x grad."), ("light-sub", t, "light sub"),
              ("moderate-sub", t, "moderate sub"),
              ("severe-sub", t, "severe sub"),
              ("moderate-full", t, "moderate full")]
    items = SDS + GSDS
    fig, ax = plt.subplots(3, 4, figsize=(16, 10))
    for j, (k, lab) in enumerate(items):
        a = ax[j // 4, j % 4]
        means, errs = [], []
        for v, rows, _ in groups:
            rs = [r for r in rows if r["variant"] == v]
            seeds = sorted(set(r["seed"] for r in rs))
            per = [np.mean([r[k] for r in rs if r["seed"] == s])
                   for s in seeds]
            means.append(np.mean(per))
            errs.append(np.std(per, ddof=1) if len(per) > 1 else 0.0)
        a.bar(range(len(groups)), means, yerr=errs, color=[
            "0.7", "C0", "C3", "C2", "C1", "C4", "C5"])
        a.set_xticks(range(len(groups)))
        a.set_xticklabels([g[2] for g in groups], rotation=45, fontsize=7)
        a.set_title(lab, fontsize=9)
    ax[-1, -1].axis("off")
    fig.suptitle("Wagon wheel at 984 ft: spoke-mean SDs; turbulence = "
                 "spatial von Karman field on the grid wind (Case A), "
                 "error bar = SD over seeds")
    fig.tight_layout()
    save(fig, out, "study_turb.png")


# ---- Figs. 5.26-5.27: aircraft ----------------------------------------------
def fig_aircraft(d, out):
    g = traj_groups(read(os.path.join(d, "aircraft_traj.csv")))
    fig, ax = plt.subplots(2, 2, figsize=(12, 8), sharex="col")
    for j, p in enumerate(["AB", "CD"]):
        for (path, _v, ac, _i, _s, fl), rs in sorted(g.items()):
            if path != p or fl != 0:
                continue
            x = col(rs, "x_path_m", 1 / FT / 1000)
            ax[0, j].plot(x, col(rs, "dz_m", 1 / FT), label=ac)
            ax[1, j].plot(x, -col(rs, "wind_x_mps", 1 / KT), label=ac)
        ax[0, j].set_title("%s through the centre at 820 ft (Fig. %s)" % (
            p, "5.26" if p == "AB" else "5.27"))
        ax[0, j].set_ylabel("height above glide slope [ft]")
        ax[1, j].set_ylabel("headwind [kt]")
        ax[1, j].set_xlabel("distance from touchdown [1000 ft]")
        ax[0, j].legend()
    fig.tight_layout()
    save(fig, out, "study_aircraft.png")


# ---- Figs. 5.28-5.29: time-varying ------------------------------------------
def fig_time(d, out):
    g = traj_groups(read(os.path.join(d, "time_traj.csv")))
    fig, ax = plt.subplots(4, 1, figsize=(10, 11), sharex=True)
    for (_p, var, _a, _i, _s, fl), rs in sorted(g.items()):
        if fl != 0:
            continue
        x = col(rs, "x_path_m", 1 / FT / 1000)
        style = "k-" if var.startswith("TD") else "-"
        lw = 2 if var.startswith("TD") else 1
        ax[0].plot(x, col(rs, "height_m", 1 / FT), style, lw=lw, label=var)
        ax[1].plot(x, col(rs, "airspeed_mps", 1 / KT), style, lw=lw)
        ax[2].plot(x, col(rs, "theta_rad", 1 / DEG), style, lw=lw)
        ax[3].plot(x, -col(rs, "wind_x_mps", 1 / KT), style, lw=lw)
    ax[0].legend()
    ax[0].set_ylabel("height [ft]")
    ax[1].set_ylabel("airspeed [kt]")
    ax[2].set_ylabel("pitch [deg]")
    ax[3].set_ylabel("headwind [kt]")
    ax[3].set_xlabel("distance from touchdown [1000 ft]")
    fig.suptitle("Figs. 5.28-5.29: AB, z0 = 656 ft, each snapshot and the "
                 "time-interpolated field from 18:47")
    fig.tight_layout()
    save(fig, out, "study_time.png")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--in", dest="inp", default="build/study")
    ap.add_argument("--out", default="doc/img")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    jobs = [("table51.csv", fig_table51), ("table52.csv", fig_table52),
            ("sweep_CD.csv", lambda d, o: fig_sweep(d, o, "CD")),
            ("sweep_AB.csv", lambda d, o: fig_sweep(d, o, "AB")),
            ("cases.csv", fig_cases), ("ns.csv", fig_ns),
            ("wagon.csv", fig_wagon), ("turb.csv", fig_turb),
            ("aircraft.csv", fig_aircraft), ("time.csv", fig_time)]
    done = 0
    for f, fn in jobs:
        if os.path.exists(os.path.join(a.inp, f)):
            fn(a.inp, a.out)
            done += 1
        else:
            print("skip (no %s; run ws-study %s)" %
                  (f, "turb (or full)" if f == "turb.csv" else "all"),
                  file=sys.stderr)
    if not done:
        print("study_plots.py: nothing plotted: no ws-study CSV in %s "
              "(run build/bin/ws-study all, or pass --in DIR)" % a.inp,
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
