"""Gridded winds: ws_grid storage, files, and grid wind fields."""
import ctypes

import numpy as np

from . import _lib
from ._lib import ws_error
from ._core import (_L, WindshearError, _raise_err, strerror, _dvec,
                    struct_to_dict, _safe_init, _Handle, GRID_VARS, INTERP,
                    OUTSIDE, STORAGE, _enum, NETCDF_LOCK, _pin, _HANDLES,
                    _i32, _cstr, _cpath)
from .wind import Wind


class Grid(_Handle):
    """A gridded wind (ws_grid): nt snapshots of u, v, w (+ dBZ) in the
    METEOROLOGICAL site frame (x east, y north, z up, w positive up).
    Arrays are (nz, ny, nx), x fastest, as the library stores them."""

    _free_name = "ws_grid_free"

    def __init__(self, *args, **kwargs):
        raise TypeError("build a Grid with Grid.load, Grid.load_buffer, "
                        "Grid.create, Grid.join_time, "
                        "Grid.import_netcdf or Grid.jaws_synth")

    @classmethod
    def _from_ptr(cls, ptr):
        # the only way in: a pointer the library just returned
        g = cls.__new__(cls)
        _Handle.__init__(g, ptr)
        g._winds = 0             # winds made or being made: set_var is
                                 # refused once > 0 (see wind())
        return g

    @staticmethod
    def _load(func, *args):
        out = ctypes.c_void_p()
        err = ws_error()
        rc = getattr(_L(), func)(*args, ctypes.byref(out), ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, func)
        return Grid._from_ptr(out.value)

    @classmethod
    def load(cls, path):
        return cls._load("ws_grid_load", _cpath(path))

    @classmethod
    def load_buffer(cls, data):
        data = bytes(data)
        buf = ctypes.create_string_buffer(data, len(data))
        return cls._load("ws_grid_load_buffer", buf, len(data))

    @classmethod
    def join_time(cls, *parts):
        """One grid with the snapshots of parts (same lattice, increasing
        times), e.g. the four 5AU18xx files for time interpolation."""
        if len(parts) == 1 and isinstance(parts[0], (list, tuple)):
            parts = tuple(parts[0])
        for p in parts:
            if not isinstance(p, Grid):
                raise TypeError("join_time takes Grid objects, not %s" %
                                type(p).__name__)
        with _pin(*parts):
            arr = (ctypes.c_void_p * len(parts))(*[p._ptr for p in parts])
            return cls._load("ws_grid_join_time", arr, len(parts))

    @classmethod
    def import_netcdf(cls, path):
        with NETCDF_LOCK:      # NetCDF-C is not thread-safe
            return cls._load("ws_grid_import_netcdf", _cpath(path))

    @classmethod
    def create(cls, shape, times_s, origin_m=(0, 0, 0),
               spacing_m=(1, 1, 1), has_reflectivity=False, storage="f32",
               name=""):
        """A zero grid.  shape = (nx, ny, nz) node counts; times_s (nt,)."""
        d = _safe_init(_lib.ws_grid_desc(), "ws_grid_desc_init")
        shape = tuple(shape)
        if len(shape) != 3:
            raise ValueError("shape is (nx, ny, nz), got %d numbers" %
                             len(shape))
        d.nx, d.ny, d.nz = (_i32(n, "grid shape") for n in shape)
        times = np.atleast_1d(np.asarray(times_s, dtype=float))
        d.nt = times.size
        d.origin_m[:] = [float(v) for v in origin_m]
        d.spacing_m[:] = [float(v) for v in spacing_m]
        d.has_reflectivity = 1 if has_reflectivity else 0
        d.storage = _enum(STORAGE, storage, "storage")
        bname = _cstr(name, "grid name")
        if len(bname) > 63:  # the C field is char[64]: never cut silently
            raise ValueError("grid name is %d bytes in UTF-8, at most 63"
                             % len(bname))
        d.name = bname
        return cls._load("ws_grid_create", ctypes.byref(d),
                         _dvec(times, times.size, "times_s"))

    @classmethod
    def from_arrays(cls, u, v, w, times_s=(0.0,), origin_m=(0, 0, 0),
                    spacing_m=(1, 1, 1), dbz=None, storage="f32", name=""):
        """A grid from arrays (nt, nz, ny, nx) or (nz, ny, nx) if nt = 1."""
        arrs = [np.asarray(a, dtype=np.float32) for a in (u, v, w)]
        if arrs[0].ndim == 3:
            arrs = [a[None] for a in arrs]
        if dbz is not None:
            dbz = np.asarray(dbz, dtype=np.float32)
            if dbz.ndim == 3:
                dbz = dbz[None]
        nt, nz, ny, nx = arrs[0].shape
        ntimes = np.atleast_1d(np.asarray(times_s, dtype=float)).size
        if ntimes != nt:
            raise ValueError("%d snapshot times for %d snapshots of u"
                             % (ntimes, nt))
        for a, nm in zip(arrs[1:] + ([dbz] if dbz is not None else []),
                         ("v", "w", "dbz")):
            if a.shape != arrs[0].shape:
                raise ValueError("%s has shape %s, u has %s"
                                 % (nm, a.shape, arrs[0].shape))
        g = cls.create((nx, ny, nz), times_s, origin_m, spacing_m,
                       dbz is not None, storage, name)
        try:
            for it in range(nt):
                for var, a in zip("uvw", arrs):
                    g.set_var(var, it, a[it])
                if dbz is not None:
                    g.set_var("dbz", it, dbz[it])
        except Exception:
            g.close()
            raise
        return g

    @property
    def desc(self):
        """Descriptor as a dict (nx, ny, nz, nt, origin_m, spacing_m, ...)."""
        d = _safe_init(_lib.ws_grid_desc(), "ws_grid_desc_init")
        with _pin(self, kind=Grid) as h:
            rc = _L().ws_grid_get_desc(h, d)
        if rc < 0:
            raise WindshearError(rc, None, "ws_grid_get_desc")
        out = struct_to_dict(d)
        out.pop("struct_size", None)
        return out

    @property
    def shape(self):
        """(nz, ny, nx): the shape of get_var's arrays."""
        d = self.desc
        return d["nz"], d["ny"], d["nx"]

    @property
    def times(self):
        nt = self.desc["nt"]
        out = np.empty(nt)
        t = ctypes.c_double()
        with _pin(self, kind=Grid) as h:
            for it in range(nt):
                rc = _L().ws_grid_get_time(h, it, ctypes.byref(t))
                if rc < 0:
                    raise WindshearError(rc, None, "ws_grid_get_time")
                out[it] = t.value
        return out

    def axes(self):
        """Site ENU node coordinates (x (nx,), y (ny,), z (nz,)) in m."""
        d = self.desc
        return tuple(d["origin_m"][k] + d["spacing_m"][k] *
                     np.arange(d[n]) for k, n in enumerate(("nx", "ny", "nz")))

    def get_var(self, var, it=0):
        """Variable 'u', 'v', 'w' or 'dbz' of snapshot it: float32
        (nz, ny, nx); m/s, ENU (w up) or dBZ."""
        out = np.empty(self.shape, dtype=np.float32)
        with _pin(self, kind=Grid) as h:
            rc = _L().ws_grid_get_var(
                h, _enum(GRID_VARS, var, "grid variable"),
                _i32(it, "snapshot index"),
                out.ctypes.data_as(ctypes.POINTER(ctypes.c_float)))
        if rc < 0:
            raise WindshearError(rc, "get_var(%r, %d): %s" %
                                 (var, it, strerror(rc)), "ws_grid_get_var")
        return out

    def set_var(self, var, it, values):
        """Replace variable var of snapshot it.  Refused (ValueError) once
        a Wind has been made from this grid: the header forbids changing a
        grid a wind uses, which other threads may be reading."""
        a = np.ascontiguousarray(values, dtype=np.float32)
        if a.shape != self.shape:
            raise ValueError("values must have shape %s (nz, ny, nx), got %s"
                             % (self.shape, a.shape))
        # The check and the write under the handle lock, which wind() takes
        # to set _has_wind: a wind made in another thread cannot start
        # reading the grid half written (the copy calls no Python).
        with _HANDLES, _pin(self, kind=Grid) as h:
            if self._winds:
                raise ValueError("set_var: this Grid is read-only because a "
                                 "Wind was created from it (a ws_grid must "
                                 "not change once a wind uses it); build a "
                                 "new Grid, e.g. Grid.from_arrays, and make "
                                 "the wind from that")
            rc = _L().ws_grid_set_var(
                h, _enum(GRID_VARS, var, "grid variable"),
                _i32(it, "snapshot index"),
                a.ctypes.data_as(ctypes.POINTER(ctypes.c_float)))
        if rc < 0:
            raise WindshearError(rc, "set_var(%r, %d): %s" %
                                 (var, it, strerror(rc)), "ws_grid_set_var")

    def set_storage(self, storage):
        """'f32' or 'q16': how save/save_buffer write the values."""
        with _pin(self, kind=Grid) as h:
            rc = _L().ws_grid_set_storage(h, _enum(STORAGE, storage,
                                                   "storage"))
        if rc < 0:
            raise WindshearError(rc, "storage %r: %s" % (storage,
                                                         strerror(rc)),
                                 "ws_grid_set_storage")

    def save_buffer(self):
        """The file image (bytes) that save() would write."""
        size = ctypes.c_size_t()
        err = ws_error()
        with _pin(self, kind=Grid) as h:
            rc = _L().ws_grid_save_buffer(h, None, 0, ctypes.byref(size),
                                          ctypes.byref(err))
            if rc < 0:
                _raise_err(rc, err, "ws_grid_save_buffer")
            buf = ctypes.create_string_buffer(size.value)
            rc = _L().ws_grid_save_buffer(h, buf, size.value,
                                          ctypes.byref(size),
                                          ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_grid_save_buffer")
        return buf.raw[:size.value]

    @classmethod
    def jaws_synth(cls, snapshot="5AU1847"):
        """The SYNTHETIC JAWS-like grid ("5AU1845", "5AU1847", "5AU1850",
        "5AU1852", or "ALL" for the four-snapshot time series)."""
        return cls._load("ws_jaws_synth", _cstr(snapshot, "snapshot"))

    def save(self, path):
        err = ws_error()
        with _pin(self, kind=Grid) as h:
            rc = _L().ws_grid_save(h, _cpath(path), ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_grid_save")

    def export_netcdf(self, path):
        err = ws_error()
        with NETCDF_LOCK, _pin(self, kind=Grid) as h:
            rc = _L().ws_grid_export_netcdf(h, _cpath(path),
                                            ctypes.byref(err))
        if rc < 0:
            _raise_err(rc, err, "ws_grid_export_netcdf")

    def wind(self, interp=None, outside=None, time_clamp=None,
             ambient_ned_mps=None, blend_m=None, time_offset_s=None):
        """A Wind over this grid (keeps the grid alive; from now on the
        grid is read-only: set_var raises ValueError).  Options left at
        None keep ws_grid_wind_opts_init's defaults (trilinear, error
        outside, no time clamp, calm ambient, 1000 m blend, no offset).
        interp 'trilinear'|'tricubic'; outside 'error'|'clamp'|'ambient'."""
        o = _safe_init(_lib.ws_grid_wind_opts(), "ws_grid_wind_opts_init")
        if interp is not None:
            o.interp = _enum(INTERP, interp, "interpolation")
        if outside is not None:
            o.outside = _enum(OUTSIDE, outside, "outside policy")
        if time_clamp is not None:
            o.time_clamp = 1 if time_clamp else 0
        if ambient_ned_mps is not None:
            o.ambient_ned_mps[:] = [float(v) for v in ambient_ned_mps]
        if blend_m is not None:
            o.blend_m = float(blend_m)
        if time_offset_s is not None:
            o.time_offset_s = float(time_offset_s)
        # Permanently, not just while w lives (when a wind is freed depends
        # on the garbage collector), and before the wind exists, under the
        # lock set_var writes under; undone only if the wind is not made.
        with _HANDLES:
            self._winds += 1
        try:
            with _pin(self, kind=Grid) as h:
                w = Wind._create("ws_wind_create_grid", h, ctypes.byref(o),
                                 keep=(self,))
        except BaseException:
            with _HANDLES:
                self._winds -= 1
            raise
        return w

    def __repr__(self):
        if self.closed:
            return "Grid(closed)"
        d = self.desc
        return "Grid(%r, nx=%d, ny=%d, nz=%d, nt=%d)" % (
            d["name"], d["nx"], d["ny"], d["nz"], d["nt"])


def _wind_grid(cls, grid, **opts):
    """Wind.grid(grid_or_path, **opts): a gridded wind from a Grid or a
    grid file (loaded and kept alive by the wind); opts as Grid.wind."""
    g = grid if isinstance(grid, Grid) else Grid.load(grid)
    return g.wind(**opts)


Wind.grid = classmethod(_wind_grid)
