"""Struct mirrors against the C layout.

1. Where the C side writes struct_size (the *_init functions), it must
   equal ctypes.sizeof(mirror).
2. Through behaviour: the library fills a mirror and the values land in
   the fields they belong to (a shifted or short mirror would put them
   elsewhere or overrun a guard zone).
3. If a C compiler is present, a generated program prints sizeof and
   every offsetof, compared with the mirror's (skipped without one).
"""
import ctypes
import math
import os
import shutil
import subprocess

import numpy as np
import pytest

import header
from conftest import needs
from windshear import _lib


@needs("ws_sim_config_init")
def test_sim_config_struct_size(L):
    c = _lib.ws_sim_config()
    L.ws_sim_config_init(c)
    assert c.struct_size == ctypes.sizeof(_lib.ws_sim_config)
    # trailing field: a sane gravity proves the tail is where we think
    assert c.gravity_mps2 == pytest.approx(9.80665, rel=1e-12)
    assert c.gradient_scale == 1.0


@needs("ws_grid_desc_init")
def test_grid_desc_struct_size(L):
    d = _lib.ws_grid_desc()
    L.ws_grid_desc_init(d)
    assert d.struct_size == ctypes.sizeof(_lib.ws_grid_desc)


@needs("ws_grid_wind_opts_init")
def test_grid_wind_opts_struct_size(L):
    o = _lib.ws_grid_wind_opts()
    L.ws_grid_wind_opts_init(o)
    assert o.struct_size == ctypes.sizeof(_lib.ws_grid_wind_opts)


def guarded(cls):
    """An instance of the mirror followed by a guard zone that the library
    must leave untouched."""
    g = type("G_" + cls.__name__, (ctypes.Structure,),
             {"_fields_": [("s", cls), ("guard", ctypes.c_uint8 * 64)]})()
    ctypes.memset(ctypes.byref(g.guard), 0xA5, 64)
    return g


def guard_ok(g):
    return bytes(g.guard) == b"\xa5" * 64


@needs("ws_aircraft_generic")
def test_aircraft_generic_fills_mirror(L):
    g = guarded(_lib.ws_aircraft)
    L.ws_aircraft_generic(ctypes.byref(g.s))
    ac = g.s
    assert guard_ok(g), "library wrote past the end of the mirror"
    assert ac.name.decode()  # NUL-terminated label at the start
    # A B727-sized airliner: mass tens of tonnes, span ~ 30 m, chord ~ 4 m.
    assert 3.0e4 < ac.mass_kg < 1.0e5
    assert 20.0 < ac.span_m < 45.0
    assert 2.0 < ac.chord_m < 8.0
    assert ac.Iyy_kgm2 > 0 and ac.Izz_kgm2 > ac.Ixx_kgm2 > 0
    assert ac.engine_tau_s > 0
    assert ac.engine_mode in (_lib.WS_ENGINE_RATE, _lib.WS_ENGINE_LEVEL)
    # the last fields of the nested aero block
    assert ac.aero.moment_axes in (_lib.WS_AXES_STABILITY, _lib.WS_AXES_BODY)
    assert ac.aero.CLa > 3.0 and ac.aero.Cma < 0 and ac.aero.Cmq < 0
    assert ac.aero.Cnb > 0 and ac.aero.Cnr < 0
    assert all(math.isfinite(getattr(ac.aero, n)) for n in _lib.AERO_FIELDS)


@needs("ws_wind_create_constant", "ws_wind_sample_at")
def test_wind_sample_mirror(L):
    w = ctypes.c_void_p()
    L.ws_wind_create_constant((ctypes.c_double * 3)(1.5, -2.5, 3.5),
                              ctypes.byref(w), None)
    g = guarded(_lib.ws_wind_sample)
    ctypes.memset(ctypes.byref(g.s), 0x7F, ctypes.sizeof(g.s))
    rc = L.ws_wind_sample_at(w, 0.0, (ctypes.c_double * 3)(0, 0, 0),
                             ctypes.byref(g.s))
    L.ws_wind_free(w)
    assert rc == 0 and guard_ok(g)
    assert list(g.s.wind_ned_mps) == [1.5, -2.5, 3.5]
    assert list(g.s.grad_ned_ps) == [0.0] * 9
    assert list(g.s.dwdt_ned_mps2) == [0.0] * 3   # the tail was 0x7F..


def test_error_mirror(L):
    w = ctypes.c_void_p()
    g = guarded(_lib.ws_error)
    rc = L.ws_wind_create_constant(
        (ctypes.c_double * 3)(float("nan"), 0, 0), ctypes.byref(w),
        ctypes.byref(g.s))
    assert rc == _lib.WS_E_NONFINITE == g.s.code
    assert b"finite" in g.s.message
    assert guard_ok(g)


def _state_vector_sim(L):
    cfg = _lib.ws_sim_config()
    L.ws_sim_config_init(cfg)
    ac = _lib.ws_aircraft()
    L.ws_aircraft_generic(ac)
    sim = ctypes.c_void_p()
    err = _lib.ws_error()
    rc = L.ws_sim_create(cfg, ac, None, ctypes.byref(sim), ctypes.byref(err))
    assert rc == 0, err.message
    return sim


@needs("ws_sim_create", "ws_derivatives", "ws_aircraft_generic")
def test_derivatives_write_state_and_air_data_mirrors(L):
    sim = _state_vector_sim(L)
    try:
        x = _lib.ws_state()
        x.vel_air_body_mps[:] = [70.0, 0.0, 3.0]
        x.euler_rad[:] = [0.0, 0.04, 0.3]
        x.pos_ned_m[:] = [100.0, 200.0, -300.0]
        x.thrust_N = 5.0e4
        gx = guarded(_lib.ws_state)
        ga = guarded(_lib.ws_air_data)
        u = _lib.ws_controls()
        rc = L.ws_derivatives(sim, x, u, ctypes.byref(gx.s),
                              ctypes.byref(ga.s))
        assert rc == 0, L.ws_sim_errmsg(sim)
        assert guard_ok(gx) and guard_ok(ga)
        xd, ad = gx.s, ga.s
        assert xd.time_s == 1.0                      # documented
        # position rates: inertial velocity, here V_E = L_BE^T V (still air)
        Lbe = np.empty(9)
        L.ws_dcm_body_from_ned(x.euler_rad,
                               Lbe.ctypes.data_as(ctypes.POINTER(
                                   ctypes.c_double)))
        ve = Lbe.reshape(3, 3).T @ np.array(x.vel_air_body_mps[:])
        assert np.allclose(xd.pos_ned_m[:], ve, rtol=1e-12, atol=1e-12)
        # Euler rates are zero with zero body rates
        assert list(xd.euler_rad) == [0.0, 0.0, 0.0]
        # air data: V, alpha, and the trailing embedded wind sample
        V = math.sqrt(70.0 ** 2 + 3.0 ** 2)
        assert ad.airspeed_mps == pytest.approx(V, rel=1e-14)
        assert ad.alpha_rad == pytest.approx(math.atan2(3.0, 70.0), rel=1e-14)
        assert ad.beta_rad == 0.0
        assert ad.height_m == 300.0
        assert ad.qbar_Pa == pytest.approx(0.5 * ad.rho_kgpm3 * V * V,
                                           rel=1e-14)
        assert list(ad.wind.wind_ned_mps) == [0.0] * 3
        assert list(ad.wind.dwdt_ned_mps2) == [0.0] * 3
    finally:
        L.ws_sim_free(sim)


@needs("ws_shear_terms_at", "ws_wind_create_constant")
def test_shear_terms_mirror(L):
    w = ctypes.c_void_p()
    L.ws_wind_create_constant((ctypes.c_double * 3)(4.0, -2.0, 1.0),
                              ctypes.byref(w), None)
    g = guarded(_lib.ws_shear_terms)
    d3 = ctypes.c_double * 3
    rc = L.ws_shear_terms_at(w, None, 0.0, d3(0, 0, -100), d3(70, 0, 0),
                             d3(0, 0, 0), d3(0, 0, 0), ctypes.byref(g.s))
    L.ws_wind_free(w)
    assert rc == 0 and guard_ok(g)
    st = g.s
    # zero attitude: body = NED components
    assert list(st.wind_body_mps) == [4.0, -2.0, 1.0]
    assert list(st.vel_inertial_ned_mps) == [74.0, -2.0, 1.0]
    assert list(st.wind.wind_ned_mps) == [4.0, -2.0, 1.0]   # the tail
    assert list(st.wind_dot_body_mps2) == [0.0] * 3


# ---------------------------------------------------------------- compiler
def _cc():
    cc = os.environ.get("CC", "cc")
    return shutil.which(cc)


@pytest.mark.skipif(_cc() is None, reason="no C compiler to read the layout")
def test_offsets_match_c_compiler(tmp_path):
    lines = ["#include <stdio.h>", "#include <stddef.h>",
             '#include "windshear.h"', "int main(void) {"]
    expect = []
    for name, cls in sorted(_lib.STRUCTS.items()):
        lines.append('printf("%%zu\\n", sizeof(%s));' % name)
        expect.append(("sizeof", name, ctypes.sizeof(cls)))
        for fname, _ in cls._fields_:
            lines.append('printf("%%zu\\n", offsetof(%s, %s));' %
                         (name, fname))
            expect.append(("offsetof", name + "." + fname,
                           getattr(cls, fname).offset))
    lines += ["return 0;", "}"]
    src = tmp_path / "layout.c"
    src.write_text("\n".join(lines) + "\n")
    exe = tmp_path / "layout"
    subprocess.run([_cc(), "-std=c99", "-I", os.path.join(header.REPO,
                                                          "include"),
                    str(src), "-o", str(exe)], check=True)
    got = subprocess.run([str(exe)], check=True, capture_output=True,
                         text=True).stdout.split()
    assert len(got) == len(expect)
    bad = [(k, n, e, int(g)) for (k, n, e), g in zip(expect, got)
           if int(g) != e]
    assert bad == [], "C layout differs from the ctypes mirrors"


def test_grown_library_struct_is_caught_not_overrun(monkeypatch):
    # A library whose struct is larger than the mirror (header newer than
    # the bindings) must give WS_E_VERSION, not write past the mirror.
    # Stand-in: ws_sim_config_init (a larger struct) writing into the
    # scratch buffer for a ws_grid_desc mirror.
    import windshear as ws
    L = _lib.lib()
    raw = L.cdll["ws_sim_config_init"]   # a new, unchecked function object
    raw.argtypes = None
    monkeypatch.setattr(L, "ws_sim_config_init", raw)
    obj = _lib.ws_grid_desc()
    assert ctypes.sizeof(_lib.ws_sim_config) != ctypes.sizeof(obj)
    with pytest.raises(ws.WindshearError) as e:
        ws._scratch_call(obj, "ws_sim_config_init")
    assert e.value.code == ws.STATUS["WS_E_VERSION"]
    assert "struct_size" in e.value.message
    assert bytes(obj) == bytes(ctypes.sizeof(obj))   # untouched


# Extra arguments for *_init functions that take more than the struct.
INIT_EXTRA = {"ws_microburst_cell_init": (1,), "ws_scenario_spec_init": (0,),
              "ws_gear_init": (60000.0,)}


def _struct_size_inits():
    out = []
    for name, (ret, params) in header.functions().items():
        if not name.endswith("_init") or not params:
            continue
        base = params[0][0].replace("const", "").replace("*", "").strip()
        cls = _lib.STRUCTS.get(base)
        if cls is not None and cls._fields_[0][0] == "struct_size" and \
                len(params) == 1 + len(INIT_EXTRA.get(name, ())):
            out.append((name, base))
    return out


@pytest.mark.parametrize("fname,sname", _struct_size_inits())
def test_every_init_writes_its_mirror_size(fname, sname):
    import windshear as ws
    if fname in _lib.lib().missing:
        pytest.skip(fname + " not exported by this build")
    obj = _lib.STRUCTS[sname]()
    # raises WS_E_VERSION if struct_size != sizeof(mirror)
    ws._scratch_call(obj, fname, *INIT_EXTRA.get(fname, ()))
    assert obj.struct_size == ctypes.sizeof(obj)
