"""Version, features, status text, units, atmosphere, DCM: the pure
helpers, checked against published definitions, not the code's output."""
import math

import numpy as np
import pytest

import windshear as ws
from conftest import needs
import header


def test_version_matches_header():
    m = header.macros()
    assert ws.version_number() == (m["WS_VERSION_MAJOR"] * 10000 +
                                   m["WS_VERSION_MINOR"] * 100 +
                                   m["WS_VERSION_PATCH"])
    assert ws.version() == "%d.%d.%d" % (m["WS_VERSION_MAJOR"],
                                         m["WS_VERSION_MINOR"],
                                         m["WS_VERSION_PATCH"])


def test_features_are_booleans():
    for f in ("cvode", "netcdf", "avx2_grid", "avx2_turb"):
        assert ws.has_feature(f) in (True, False)
    assert ws.has_feature(12345) is False


def test_avx2_features_need_the_cpu():
    """An AVX2 kernel is never claimed on a CPU without AVX2 and FMA
    (tests/test_status.c checks each against the build's flags)."""
    import platform
    flags = []
    if platform.machine() == "x86_64":
        flags = open("/proc/cpuinfo").read().split()
    for f in ("avx2_grid", "avx2_turb"):
        if not ("avx2" in flags and "fma" in flags):
            assert ws.has_feature(f) is False


def test_error_carries_code_name_message():
    e = ws.WindshearError(ws.STATUS["WS_E_RANGE"], "x out of range", "f")
    assert e.code == -7 and e.name == "WS_E_RANGE"
    assert e.message == "x out of range"
    assert "x out of range" in str(e) and "WS_E_RANGE" in str(e)
    assert ws.WindshearError(-8).message == "non-finite value (NaN or Inf)"


# Exact definitions (NIST SP 811; the international foot and pound, 1959).
FT = 0.3048
LBF = 0.45359237 * 9.80665


@pytest.mark.parametrize("unit,si", [
    ("ft", FT), ("ft/s", FT), ("kt", 1852.0 / 3600.0), ("fpm", FT / 60.0),
    ("lbf", LBF), ("lb", 0.45359237), ("slug", LBF / FT),
    ("slug*ft^2", LBF * FT), ("ft^2", FT * FT), ("slug/ft^3", LBF / FT ** 4),
    ("deg", math.pi / 180.0), ("lbf*ft", LBF * FT), ("nmi", 1852.0)])
def test_unit_factors(unit, si):
    assert ws.to_si(1.0, unit) == pytest.approx(si, rel=1e-13)
    assert ws.from_si(si, unit) == pytest.approx(1.0, rel=1e-13)


def test_units_published_values():
    assert ws.to_si(1.0, "slug") == pytest.approx(14.593903, rel=1e-7)
    assert ws.to_si(1.0, "slug/ft^3") == pytest.approx(515.378818, rel=1e-8)
    assert ws.to_si(1.0, "kt") == pytest.approx(0.514444, rel=1e-6)


def test_units_arrays_match_scalar_calls(L):
    v = np.array([0.0, 1.0, -3.5, 1e6, 123.456])
    for name, code in ws.UNITS.items():
        a = ws.to_si(v, name)
        assert a.shape == v.shape
        # bit-identical to the library's own scalar conversion
        assert all(a[i] == L.ws_to_si(v[i], code) for i in range(v.size))
        b = ws.from_si(v, name)
        assert all(b[i] == L.ws_from_si(v[i], code) for i in range(v.size))


def test_unknown_unit():
    with pytest.raises(ValueError):
        ws.to_si(1.0, "furlong")
    with pytest.raises(ValueError):
        ws.to_si(1.0, 999)


def test_dcm_matches_321_formula_and_is_orthonormal():
    phi, th, psi = 0.3, -0.2, 2.5
    L = ws.dcm_body_from_ned([phi, th, psi])

    def rx(a):
        c, s = math.cos(a), math.sin(a)
        return np.array([[1, 0, 0], [0, c, s], [0, -s, c]])

    def ry(a):
        c, s = math.cos(a), math.sin(a)
        return np.array([[c, 0, -s], [0, 1, 0], [s, 0, c]])

    def rz(a):
        c, s = math.cos(a), math.sin(a)
        return np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])

    assert np.allclose(L, rx(phi) @ ry(th) @ rz(psi), atol=1e-15)
    assert np.allclose(L @ L.T, np.eye(3), atol=1e-15)


@needs("ws_atmosphere_isa")
def test_isa_published_values():
    # US Standard Atmosphere 1976, Table I: sea level and 11 km.
    rho, T, p, a = ws.isa(0.0)
    assert rho == pytest.approx(1.2250, rel=1e-4)
    assert T == pytest.approx(288.15, rel=1e-9)
    assert p == pytest.approx(101325.0, rel=1e-9)
    assert a == pytest.approx(340.294, rel=1e-5)
    rho, T, p, a = ws.isa(1600.0)   # Denver, near the JAWS field
    assert T == pytest.approx(288.15 - 0.0065 * 1599.6, abs=0.02)
    assert rho == pytest.approx(1.0467, rel=2e-3)
    with pytest.raises(ws.WindshearError) as e:
        ws.isa(20000.0)
    assert e.value.code == ws.STATUS["WS_E_RANGE"]


def test_package_version_follows_header():
    import os
    import re
    with open(os.path.join(header.REPO, "python", "pyproject.toml")) as f:
        v = re.search(r'^version = "([^"]+)"', f.read(), re.M).group(1)
    m = header.macros()
    assert v == "%d.%d.%d" % (m["WS_VERSION_MAJOR"], m["WS_VERSION_MINOR"],
                              m["WS_VERSION_PATCH"])
    assert ws.__version__ == v
