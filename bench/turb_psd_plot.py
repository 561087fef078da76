#!/usr/bin/env python3
"""Sampled turbulence spectra against the model spectra (figure for
doc/theory-turbulence.md).

  python3 bench/turb_psd_plot.py [build/libwindshear.so] [out.png]

Top row: MIL-F-8785C along-track turbulence (defaults: 300 m, moderate,
B727 span), Welch PSD of u, v, w and of p, q, r sampled through
ws_turb_gusts_at at 50 Hz and 70 m/s, 8 seeds, against the MIL spectra
written out here.  Bottom row: the spatial random-Fourier-mode field
(moderate at 300 m, 128 modes, wavelengths 10 m .. 20 L): longitudinal and
transverse 1-D spectra along a line, 16 seeds, against the MIL von Karman
1-D spectra of the band-limited field (integrals of its E(k) between
k_min and k_max, times spectrum_gain), with the full-band MIL Phi_u dotted.  Prints the band ratios
it plots.  Self-contained ctypes mirrors (the header is the reference).
"""
import ctypes as C
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
LIB = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    HERE, "..", "build", "libwindshear.so")
OUT = sys.argv[2] if len(sys.argv) > 2 else os.path.join(
    HERE, "..", "doc", "figures", "turb_psd.png")
L = C.CDLL(LIB)
d3 = C.c_double * 3


class TurbParams(C.Structure):
    _fields_ = [("struct_size", C.c_uint32), ("form", C.c_int32),
                ("clock", C.c_int32), ("use_custom", C.c_int32),
                ("seed", C.c_uint64), ("height_m", C.c_double),
                ("w20_mps", C.c_double), ("sigma_mps", d3), ("scale_m", d3),
                ("intensity_scale", C.c_double), ("span_m", C.c_double),
                ("track_heading_rad", C.c_double),
                ("track_origin_ned_m", d3), ("advect_ned_mps", d3),
                ("airspeed_mps", C.c_double), ("t0_s", C.c_double),
                ("period_m", C.c_double), ("spacing_m", C.c_double)]


class TurbInfo(C.Structure):
    _fields_ = [("sigma_mps", d3), ("scale_m", d3),
                ("sigma_p_radps", C.c_double), ("sigma_q_radps", C.c_double),
                ("sigma_r_radps", C.c_double), ("spacing_m", C.c_double),
                ("period_m", C.c_double), ("n_nodes", C.c_int32),
                ("reserved_", C.c_int32), ("band_gain", C.c_double * 4)]


class FieldParams(C.Structure):
    _fields_ = [("struct_size", C.c_uint32), ("n_modes", C.c_int32),
                ("seed", C.c_uint64), ("sigma_mps", C.c_double),
                ("scale_m", C.c_double), ("wavelength_min_m", C.c_double),
                ("wavelength_max_m", C.c_double), ("advect_ned_mps", d3),
                ("t0_s", C.c_double)]


class FieldInfo(C.Structure):
    _fields_ = [("sigma_mps", C.c_double), ("scale_m", C.c_double),
                ("k_min_radpm", C.c_double), ("k_max_radpm", C.c_double),
                ("n_modes", C.c_int32), ("reserved_", C.c_int32),
                ("spectrum_gain", C.c_double), ("grad_rms_ps", C.c_double)]


class Sample(C.Structure):
    _fields_ = [("wind", d3), ("grad", C.c_double * 9), ("dwdt", d3)]


L.ws_wind_free.argtypes = [C.c_void_p]
L.ws_turb_gusts_at.argtypes = [C.c_void_p, C.c_double,
                               C.POINTER(C.c_double), C.POINTER(C.c_double)]
L.ws_wind_sample_at.argtypes = [C.c_void_p, C.c_double,
                                C.POINTER(C.c_double), C.POINTER(Sample)]
L.ws_turb_get_info.argtypes = [C.c_void_p, C.POINTER(TurbInfo)]
L.ws_turb_field_get_info.argtypes = [C.c_void_p, C.POINTER(FieldInfo)]


def check(rc):
    if rc != 0:
        raise RuntimeError("libwindshear status %d" % rc)


def welch(x, dx, m):
    """One-sided PSD per rad/m (variance = integral over Omega >= 0)."""
    w = np.hanning(m)
    nseg = len(x) // m
    segs = x[:nseg * m].reshape(nseg, m) * w
    X = np.fft.rfft(segs, axis=1)
    p = 2 * np.abs(X) ** 2 * dx / (2 * np.pi * np.sum(w * w))
    om = 2 * np.pi * np.fft.rfftfreq(m, d=dx)
    return om[1:-1], p.mean(axis=0)[1:-1], nseg


def mil_psd(form, ch, info, b, om):
    su, sv, sw = info.sigma_mps
    Lu, Lv, Lw = info.scale_m
    if form == 0:
        def tr(s, Ls):
            x = Ls * om
            return s * s * Ls / np.pi * (1 + 3 * x * x) / (1 + x * x) ** 2
        pu = su * su * 2 * Lu / np.pi / (1 + (Lu * om) ** 2)
    else:
        def tr(s, Ls):
            x = 1.339 * Ls * om
            return (s * s * Ls / np.pi * (1 + 8 / 3 * x * x)
                    / (1 + x * x) ** (11 / 6))
        pu = su * su * 2 * Lu / np.pi / (1 + (1.339 * Lu * om) ** 2) ** (5 / 6)
    pv, pw = tr(sv, Lv), tr(sw, Lw)
    c4, c3 = 4 * b / np.pi, 3 * b / np.pi
    return [pu, pv, pw,
            sw * sw / Lw * 0.8 * (np.pi * Lw / (4 * b)) ** (1 / 3)
            / (1 + (c4 * om) ** 2),
            om * om / (1 + (c4 * om) ** 2) * pw,
            om * om / (1 + (c3 * om) ** 2) * pv][ch]


def mil_series(form, seed, n, dt, V):
    p = TurbParams()
    L.ws_turb_params_init(C.byref(p))
    p.form, p.seed, p.clock, p.airspeed_mps = form, seed, 1, V
    w = C.c_void_p()
    check(L.ws_wind_create_turb_mil(C.byref(p), C.byref(w), None))
    info = TurbInfo()
    check(L.ws_turb_get_info(w, C.byref(info)))
    pos = d3(0, 0, -300)
    g = (C.c_double * 6)()
    out = np.empty((n, 6))
    for i in range(n):
        check(L.ws_turb_gusts_at(w, i * dt, pos, g))
        out[i] = g[:]
    L.ws_wind_free(w)
    return out, info, p.span_m


def field_series(seed, n, dx):
    p = FieldParams()
    L.ws_turb_field_params_init(C.byref(p))
    p.seed = seed
    w = C.c_void_p()
    check(L.ws_wind_create_turb_field(C.byref(p), C.byref(w), None))
    info = FieldInfo()
    check(L.ws_turb_field_get_info(w, C.byref(info)))
    s = Sample()
    out = np.empty((n, 3))
    for i in range(n):
        check(L.ws_wind_sample_at(w, 0.0, d3(i * dx, 0.0, -300.0),
                                  C.byref(s)))
        out[i] = s.wind[:]
    L.ws_wind_free(w)
    return out, info


def bands(om, est, mod, lo, hi, nb=8):
    r = []
    sel = np.where((om >= lo) & (om <= hi))[0]
    for j in range(0, len(sel) - nb + 1, nb):
        k = sel[j:j + nb]
        r.append((om[k].mean(), est[k].mean() / mod[k].mean()))
    return r


def main():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 3, figsize=(14, 8))
    V, fs, M = 70.0, 50.0, 1024
    for form, name, col in ((0, "Dryden", "C0"), (1, "von Karman", "C1")):
        acc, nseg = None, 0
        for seed in range(1, 9):
            x, info, b = mil_series(form, seed, 16384, 1 / fs, V)
            est = []
            for ch in range(6):
                om, pxx, k = welch(x[:, ch], V / fs, M)
                est.append(pxx)
            acc = np.array(est) if acc is None else acc + np.array(est)
            nseg += k
        acc /= 8
        for ch, lab in enumerate("uvwpqr"):
            a = ax[0, 0] if ch < 3 else ax[0, 1]
            mod = mil_psd(form, ch, info, b, om)
            gain = info.band_gain[min(ch, 3)] ** 2 if ch < 4 else \
                info.band_gain[2 if ch == 4 else 1] ** 2
            a.loglog(om, acc[ch], col, alpha=0.5, lw=0.8)
            a.loglog(om, gain * mod, col, ls="--", lw=1)
            r = bands(om, acc[ch], gain * mod, 0.01, 0.3)
            print("MIL %-10s %s: Welch/model in bands 0.01-0.3 rad/m: %s"
                  % (name, lab, " ".join("%.2f" % q for _, q in r)))
    ax[0, 0].set_title("MIL along-track u, v, w (solid: Welch, 8 seeds; "
                       "dashed: model)", fontsize=9)
    ax[0, 1].set_title("MIL gust rates p, q, r", fontsize=9)
    for a in ax[0, :2]:
        a.set_xlabel("Omega (rad/m)")
        a.set_ylabel("PSD per rad/m")
        a.set_xlim(5e-3, 1.0)
        a.axvline(np.pi / info.spacing_m, color="0.6", lw=0.8)
    ax[0, 0].set_ylim(1e-3, 1e3)
    ax[0, 1].set_ylim(1e-7, 1e-1)
    ax[0, 0].text(0.006, 2e-3, "blue: Dryden, orange: von Karman; grey line:"
                  " node Nyquist", fontsize=8)
    ax[0, 2].axis("off")
    ax[0, 2].text(0.0, 0.5, "300 m (984 ft), moderate (W20 = 30 kt),\n"
                  "b = 32.9 m, 50 Hz at 70 m/s, TIME clock,\n"
                  "Hann Welch, 1024-sample segments.\n"
                  "Spatial field: moderate at 300 m,\n"
                  "128 modes, 10 m .. 20 L, 16 seeds,\n"
                  "line samples every 2 m along x.", fontsize=10)
    # spatial field, 1-D spectra along x: u longitudinal, v, w transverse
    dx, n = 2.0, 8192
    acc = np.zeros((3, M // 2 - 1))
    for seed in range(1, 17):
        x, finfo = field_series(seed, n, dx)
        for ch in range(3):
            om, pxx, k = welch(x[:, ch], dx, M)
            acc[ch] += pxx
    acc /= 16
    s2, Lf, g = finfo.sigma_mps ** 2, finfo.scale_m, finfo.spectrum_gain
    # 1-D spectra of the BAND-LIMITED isotropic field (modes only between
    # k_min and k_max), from the von Karman E(k):
    #   F11(k1) = int E/k (1 - k1^2/k^2) dk,  F22 = 1/2 int E/k (1 + k1^2/k^2)
    # over max(k1, k_min) .. k_max; E = 1.94548 sigma^2 L shape, times gain.
    kq = np.exp(np.linspace(np.log(finfo.k_min_radpm),
                            np.log(finfo.k_max_radpm), 4001))
    xq = 1.339 * Lf * kq
    Eq = g * 1.94548 * s2 * Lf * xq ** 4 / (1 + xq * xq) ** (17 / 6)
    phi_u = np.empty_like(om)
    phi_v = np.empty_like(om)
    for i, k1 in enumerate(om):
        msk = kq >= k1
        if msk.sum() < 2:
            phi_u[i] = phi_v[i] = 0.0
            continue
        kk, ee = kq[msk], Eq[msk]
        phi_u[i] = np.trapezoid(ee / kk * (1 - k1 * k1 / kk ** 2), kk)
        phi_v[i] = 0.5 * np.trapezoid(ee / kk * (1 + k1 * k1 / kk ** 2), kk)
    xx = 1.339 * Lf * om
    full_u = g * s2 * 2 * Lf / np.pi / (1 + xx * xx) ** (5 / 6)
    for ch, (lab, mod) in enumerate((("u (longitudinal)", phi_u),
                                     ("v (transverse)", phi_v),
                                     ("w (transverse)", phi_v))):
        a = ax[1, ch]
        a.loglog(om, acc[ch], "C2", lw=0.8, label="field, 16 seeds")
        a.loglog(om, mod, "k--", lw=1, label="von Karman, band-limited")
        if ch == 0:
            a.loglog(om, full_u, "0.5", ls=":", lw=1,
                     label="MIL Phi_u (full band)")
        a.axvline(finfo.k_max_radpm, color="0.6", lw=0.8)
        a.set_title("spatial field: %s" % lab, fontsize=9)
        a.set_xlabel("k_x (rad/m)")
        a.set_xlim(5e-3, 1.5)
        a.set_ylim(1e-4, 1e3)
        a.legend(fontsize=8)
        r = bands(om, acc[ch], mod, 0.01, 0.45)
        print("field %s: sampled/model in bands 0.01-0.45 rad/m: %s"
              % (lab, " ".join("%.2f" % q for _, q in r)))
    fig.tight_layout()
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    fig.savefig(OUT, dpi=110)
    print("wrote", OUT)


if __name__ == "__main__":
    main()
