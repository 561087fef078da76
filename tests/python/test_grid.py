"""Grid through Python: numpy layout (nz, ny, nx), the ENU -> NED frame
change at the wind boundary, save/load round trips, error paths."""
import numpy as np
import pytest

import windshear as ws
from conftest import needs

pytestmark = needs("ws_grid_create", "ws_wind_create_grid", "ws_grid_load")

NX, NY, NZ = 6, 5, 4
ORIGIN = (-200.0, 100.0, 0.0)       # site ENU, m
SPACING = (100.0, 50.0, 40.0)

# A linear field in site ENU: trilinear interpolation reproduces it
# exactly, and its gradient is known.  A[i][j] = d(u_i)/d(x_j) in ENU.
A = np.array([[0.010, -0.004, 0.002],
              [0.003, 0.006, -0.001],
              [-0.002, 0.001, -0.016]])
B = np.array([2.0, -1.0, 0.5])


def enu_nodes():
    x = ORIGIN[0] + SPACING[0] * np.arange(NX)
    y = ORIGIN[1] + SPACING[1] * np.arange(NY)
    z = ORIGIN[2] + SPACING[2] * np.arange(NZ)
    Z, Y, X = np.meshgrid(z, y, x, indexing="ij")     # (nz, ny, nx)
    return X, Y, Z


def linear_grid(nt=1, storage="f32"):
    X, Y, Z = enu_nodes()
    P = np.stack([X, Y, Z])                               # (3, nz, ny, nx)
    U = B[:, None, None, None] + np.einsum("ij,j...->i...", A, P)
    times = np.arange(nt) * 60.0
    # second snapshot: the same field plus 1 m/s east per minute
    u = np.stack([U[0] + k for k in range(nt)])
    v = np.stack([U[1]] * nt)
    w = np.stack([U[2]] * nt)
    return ws.Grid.from_arrays(u, v, w, times, ORIGIN, SPACING,
                               storage=storage, name="linear")


def test_desc_shape_and_axes():
    g = linear_grid()
    d = g.desc
    assert (d["nx"], d["ny"], d["nz"], d["nt"]) == (NX, NY, NZ, 1)
    assert d["origin_m"].tolist() == list(ORIGIN)
    assert d["spacing_m"].tolist() == list(SPACING)
    assert d["name"] == "linear"
    assert g.shape == (NZ, NY, NX)
    x, y, z = g.axes()
    assert x[-1] == ORIGIN[0] + SPACING[0] * (NX - 1) and z.size == NZ


def test_get_var_layout_is_x_fastest():
    g = linear_grid()
    X, Y, Z = enu_nodes()
    u = g.get_var("u")
    assert u.dtype == np.float32 and u.shape == (NZ, NY, NX)
    exp = (B[0] + A[0, 0] * X + A[0, 1] * Y + A[0, 2] * Z).astype(np.float32)
    assert np.array_equal(u, exp)
    # C order of the numpy array is the library's index ix + nx(iy + ny iz)
    flat = u.reshape(-1)
    assert flat[1 + NX * (2 + NY * 3)] == u[3, 2, 1]


def test_wind_frame_change_and_gradient():
    # Site (x, y, z) ENU is F_E (y, x, -z); W_E = (v, u, -w).
    g = linear_grid()
    w = g.wind()
    assert w.kind == "grid"
    site = np.array([-55.0, 212.5, 77.0])
    ned = np.array([site[1], site[0], -site[2]])
    s = w.sample(0.0, ned)
    enu_wind = B + A @ site
    exp = np.array([enu_wind[1], enu_wind[0], -enu_wind[2]])
    # float32 storage of the node values bounds the agreement
    assert np.allclose(s.wind, exp, rtol=0, atol=2e-6)
    # gradient: dW_E_i/dX_E_j with the permutation P (ENU <-> NED)
    P = np.array([[0, 1, 0], [1, 0, 0], [0, 0, -1]], dtype=float)
    G = P @ A @ P.T
    assert np.allclose(s.grad, G, rtol=0, atol=1e-7)
    assert not s.dwdt.any()


def test_time_interpolation_and_dwdt():
    g = linear_grid(nt=2)
    assert g.times.tolist() == [0.0, 60.0]
    w = g.wind()
    site = np.array([0.0, 200.0, 50.0])
    ned = [site[1], site[0], -site[2]]
    s0 = w.sample(0.0, ned)
    s1 = w.sample(30.0, ned)
    # east wind u grows by 1 m/s per 60 s: W_YE by 0.5 at t = 30 s
    assert s1.wind[1] - s0.wind[1] == pytest.approx(0.5, abs=1e-5)
    assert s1.dwdt[1] == pytest.approx(1.0 / 60.0, rel=1e-5)
    with pytest.raises(ws.WindshearError) as e:
        w.sample(120.0, ned)         # no time clamp by default
    assert e.value.code == ws.STATUS["WS_E_RANGE"]
    wc = g.wind(time_clamp=True)
    assert wc.sample(120.0, ned).wind[1] == pytest.approx(
        s0.wind[1] + 1.0, abs=1e-5)


def test_outside_and_below_ground_raise():
    w = linear_grid().wind()
    with pytest.raises(ws.WindshearError) as e:
        w.sample(0.0, [1e5, 0.0, -50.0])
    assert e.value.code == ws.STATUS["WS_E_OUTSIDE"]
    with pytest.raises(ws.WindshearError) as e:
        w.sample(0.0, [200.0, 0.0, 5.0])       # Z_E > 0: below the ground
    assert e.value.code == ws.STATUS["WS_E_BELOW_GROUND"]
    amb = linear_grid().wind(outside="ambient", ambient_ned_mps=(1, 2, 0),
                             blend_m=500.0)
    far = amb.sample(0.0, [1e5, 0.0, -50.0])
    assert far.wind.tolist() == [1.0, 2.0, 0.0]


def test_save_load_round_trip_f32(tmp_path):
    g = linear_grid(nt=2)
    path = tmp_path / "lin.wsg"
    g.save(path)
    h = ws.Grid.load(path)
    dg, dh = g.desc, h.desc
    assert dg.keys() == dh.keys()
    for k in dg:
        assert np.array_equal(dg[k], dh[k]), k
    for it in range(2):
        for var in "uvw":
            assert np.array_equal(h.get_var(var, it), g.get_var(var, it))
    assert np.array_equal(h.times, g.times)
    # the in-memory image is the same bytes as the file
    assert g.save_buffer() == path.read_bytes()


def test_q16_round_trip_within_quantisation():
    g = linear_grid()
    g.set_storage("q16")
    h = ws.Grid.load_buffer(g.save_buffer())
    assert h.desc["storage"] == ws._lib.WS_STORE_Q16
    for var in "uvw":
        a, b = g.get_var(var), h.get_var(var)
        scale = (a.max() - a.min()) / 65535.0
        assert np.max(np.abs(a - b)) <= scale / 2 + 2.0 ** -24 * \
            np.abs(a).max() + 1e-7


def test_load_errors_carry_the_library_message(tmp_path):
    with pytest.raises(ws.WindshearError) as e:
        ws.Grid.load(tmp_path / "does-not-exist.wsg")
    assert e.value.code == ws.STATUS["WS_E_IO"]
    assert e.value.message and e.value.message != ws.strerror(e.value.code)
    data = bytearray(linear_grid().save_buffer())
    with pytest.raises(ws.WindshearError) as e:
        ws.Grid.load_buffer(bytes(data[:20]))
    assert e.value.code == ws.STATUS["WS_E_FORMAT"]
    data[-1] ^= 0xFF                      # corrupt the payload
    with pytest.raises(ws.WindshearError) as e:
        ws.Grid.load_buffer(bytes(data))
    assert e.value.code in (ws.STATUS["WS_E_CHECKSUM"],
                            ws.STATUS["WS_E_FORMAT"])


def test_create_and_set_var_errors():
    with pytest.raises(ws.WindshearError) as e:
        ws.Grid.create((1, 5, 5), [0.0], spacing_m=(1, 1, 1))
    assert e.value.code == ws.STATUS["WS_E_RANGE"]
    assert "nx" in e.value.message or "1" in e.value.message
    g = ws.Grid.create((3, 3, 3), [0.0])
    with pytest.raises(ValueError):
        g.set_var("u", 0, np.zeros((3, 3, 4)))
    bad = np.zeros((3, 3, 3))
    bad[1, 1, 1] = np.nan
    with pytest.raises(ws.WindshearError) as e:
        g.set_var("u", 0, bad)
    assert e.value.code == ws.STATUS["WS_E_NONFINITE"]
    assert not g.get_var("u").any()          # nothing changed
    with pytest.raises(ws.WindshearError) as e:
        g.get_var("dbz")                     # no reflectivity stored
    assert e.value.code == ws.STATUS["WS_E_INVALID"]
    with pytest.raises(ws.WindshearError) as e:
        g.get_var("u", 5)
    assert e.value.code == ws.STATUS["WS_E_RANGE"]


def test_wind_from_grid_file_keeps_the_grid(tmp_path):
    import gc
    path = tmp_path / "lin.wsg"
    linear_grid().save(path)
    w = ws.Wind.grid(str(path), outside="clamp")
    gc.collect()                       # the loaded Grid lives in the wind
    site = np.array([0.0, 200.0, 50.0])
    s = w.sample(0.0, [site[1], site[0], -site[2]])
    enu = B + A @ site
    assert np.allclose(s.wind, [enu[1], enu[0], -enu[2]], atol=2e-6)
    assert ws.Wind.grid(linear_grid()).kind == "grid"


@needs("ws_grid_join_time")
def test_join_time_stacks_snapshots():
    a = linear_grid()
    X, Y, Z = enu_nodes()
    z = np.zeros_like(X)
    b = ws.Grid.from_arrays(z + 1.0, z, z, [90.0], ORIGIN, SPACING)
    j = ws.Grid.join_time(a, b)
    assert j.desc["nt"] == 2 and j.times.tolist() == [0.0, 90.0]
    assert np.array_equal(j.get_var("u", 0), a.get_var("u"))
    assert np.array_equal(j.get_var("u", 1), b.get_var("u"))
    with pytest.raises(ws.WindshearError) as e:
        ws.Grid.join_time(b, a)                  # times not increasing
    assert e.value.code == ws.STATUS["WS_E_RANGE"] and e.value.message
    c = ws.Grid.create((3, 3, 3), [200.0])
    with pytest.raises(ws.WindshearError) as e:
        ws.Grid.join_time(a, c)                  # different lattice
    assert e.value.code == ws.STATUS["WS_E_INVALID"]


def test_set_var_is_refused_once_a_wind_uses_the_grid():
    # The header: a ws_grid must not be changed once a wind uses it (the
    # wind reads it unlocked from any thread).
    g = linear_grid()
    g.set_var("u", 0, g.get_var("u", 0))          # fine before any wind
    w = g.wind()
    before = w.sample(0.0, [100.0, 0.0, -50.0]).wind
    with pytest.raises(ValueError, match="wind"):
        g.set_var("u", 0, np.full(g.shape, 50.0, np.float32))
    assert np.array_equal(w.sample(0.0, [100.0, 0.0, -50.0]).wind, before)
    del w
    with pytest.raises(ValueError, match="wind"):  # stays read-only
        g.set_var("u", 0, np.zeros(g.shape, np.float32))
    g.save_buffer()                                # reading is fine


def test_a_failed_wind_leaves_the_grid_writable():
    # wind() marks the grid before the wind exists (so that set_var in
    # another thread cannot write under a new wind) and unmarks it when
    # the library refuses the wind
    g = linear_grid()
    with pytest.raises(ws.WindshearError):
        g.wind(blend_m=-1.0)
    g.set_var("u", 0, g.get_var("u", 0))          # still writable
    g.wind()
    with pytest.raises(ValueError, match="wind"):
        g.set_var("u", 0, g.get_var("u", 0))


def test_from_arrays_refuses_mismatched_input():
    z = np.zeros((2, 3, 4))
    # times for snapshots that are not there used to become zero snapshots
    with pytest.raises(ValueError, match="snapshot times"):
        ws.Grid.from_arrays(z, z, z, times_s=(0.0, 60.0))
    with pytest.raises(ValueError, match="shape"):
        ws.Grid.from_arrays(z, z, np.zeros((2, 3, 5)))
    # a name the C field cannot hold is refused, not cut (possibly inside
    # a UTF-8 character)
    with pytest.raises(ValueError, match="63"):
        ws.Grid.from_arrays(z, z, z, name="é" * 32)
    g = ws.Grid.from_arrays(z, z, z, name="é" * 31 + "x")
    assert g.desc["nx"] == 4
    g.close()
