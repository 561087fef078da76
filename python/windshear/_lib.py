"""Low-level ctypes layer over libwindshear.so.

Every public struct of include/windshear.h has a ctypes.Structure mirror
here with the same field order and types (tests/python/test_layout.py checks
the layout against the C compiler and against the header text), and every
WS_API function has an entry in FUNCTIONS giving its restype and argtypes
(tests/python/test_bindings.py checks the table against the header).

Opaque handles (ws_wind, ws_grid, ws_sim) travel as c_void_p.  Nothing
here allocates or frees library objects; the high-level layer in
windshear/__init__.py owns handle lifetimes.

Library search order: $WS_LIBRARY, then <repo>/build/libwindshear.so
relative to this package (python/windshear -> ../../build), then the
system loader (ctypes.util.find_library("windshear")).
"""
import ctypes
import ctypes.util
import os
from ctypes import (POINTER, CFUNCTYPE, Structure, c_char, c_char_p,
                    c_double, c_float, c_int, c_int32, c_size_t, c_uint32,
                    c_uint64, c_void_p)

_d3 = c_double * 3
_d9 = c_double * 9


# ------------------------------------------------------- integer checks
# ctypes converts a Python int to a C integer modulo 2^bits, silently
# (2**32 + 1 becomes 1), and the wrappers' int() cut 1.9 to 1.  Every
# integer that reaches the library goes through check_int instead: an
# int (numpy's too; bool counts as 0/1) or an integral float (Python's or
# numpy's), in range.  Strings are not numbers here (ctypes refused them
# too), nor are other types float() would accept (Decimal, Fraction: they
# could round).
def check_int(v, lo=-(1 << 31), hi=(1 << 31) - 1, what="integer"):
    """int(v) if v is integral and lo <= v <= hi, else TypeError or
    ValueError naming `what`."""
    if type(v) is int:             # the common case, first
        i = v
    elif isinstance(v, (str, bytes, bytearray)):
        raise TypeError("%s must be an integer, not %s" %
                        (what, type(v).__name__))
    else:
        try:
            i = v.__index__()      # bool, numpy integers, int subclasses
        except (AttributeError, TypeError):
            if not (isinstance(v, float) or
                    getattr(getattr(v, "dtype", None), "kind", "") == "f"):
                raise TypeError("%s must be an integer, not %s" %
                                (what, type(v).__name__)) from None
            f = float(v)
            if f != f or f in (float("inf"), float("-inf")) or \
                    not f.is_integer():
                raise ValueError("%s must be an integer, got %r" %
                                 (what, v)) from None
            i = int(f)
    if not lo <= i <= hi:
        raise ValueError("%s = %d is out of range [%d, %d]" %
                         (what, i, lo, hi))
    return i


def _int_range(ctype):
    bits = 8 * ctypes.sizeof(ctype)
    if ctype(-1).value < 0:
        return -(1 << (bits - 1)), (1 << (bits - 1)) - 1
    return 0, (1 << bits) - 1


_INT_TYPES = frozenset(t for t in (ctypes.c_int8, ctypes.c_uint8,
                                   ctypes.c_int16, ctypes.c_uint16,
                                   ctypes.c_int32, ctypes.c_uint32,
                                   ctypes.c_int64, ctypes.c_uint64,
                                   ctypes.c_int, ctypes.c_size_t))


def _checked_arg(ctype):
    """An argtypes entry for an integer parameter: check_int, then ctype."""
    lo, hi = _int_range(ctype)

    class Checked(ctype):
        @classmethod
        def from_param(cls, v):
            if isinstance(v, ctype):
                return v
            return ctype(check_int(v, lo, hi, "a %s argument" %
                                   ctype.__name__))
    Checked.__name__ = Checked.__qualname__ = ctype.__name__ + "_checked"
    return Checked


class _Struct(Structure):
    """Base of every mirror.  No __dict__ (each subclass declares
    __slots__ = ()), so a misspelt field (cfg.max_substeps_s) is an
    AttributeError instead of a new attribute the library never sees.
    Mirrors with integer fields get _int_setattr (below, after STRUCTS),
    the others keep ctypes' own, faster attribute setting."""
    __slots__ = ()

    def __reduce__(self):
        # ctypes' own __reduce__ needs the __dict__ the mirrors no longer
        # have: copy and pickle by value instead, refusing pointers (their
        # targets would not come along) as ctypes does
        if _has_pointers(type(self)):
            raise ValueError("ctypes objects containing pointers cannot be "
                             "pickled")
        return (_rebuild, (type(self), bytes(self)))


def _rebuild(cls, data):
    return cls.from_buffer_copy(data)


def _has_pointers(ctype):
    f = _HAS_POINTERS.get(ctype)
    if f is None:
        if issubclass(ctype, (ctypes._Pointer, ctypes._CFuncPtr,
                              c_void_p, c_char_p)):
            f = True
        elif issubclass(ctype, ctypes.Array):
            f = _has_pointers(ctype._type_)
        elif issubclass(ctype, Structure):
            f = any(_has_pointers(fld[1]) for c in ctype.__mro__
                    for fld in c.__dict__.get("_fields_", ()))
        else:
            f = False
        _HAS_POINTERS[ctype] = f
    return f


_HAS_POINTERS = {}


def _int_setattr(self, name, value):
    """__setattr__ of the mirrors with integer fields: check_int first."""
    t = type(self)
    fields = _INT_FIELDS.get(t)
    if fields is None:             # a subclass: its mirror's table
        fields = next(_INT_FIELDS[c] for c in t.__mro__ if c in _INT_FIELDS)
        _INT_FIELDS[t] = fields
    rng = fields.get(name)
    if rng is not None and not (type(value) is int and
                                rng[0] <= value <= rng[1]):
        value = check_int(value, rng[0], rng[1], "%s.%s" %
                          (t.__name__, name))
    Structure.__setattr__(self, name, value)


_INT_FIELDS = {}   # mirror class -> {integer field: (lo, hi)}

WS_ERRMSG_CAP = 256
WS_NSTATE = 14

# ---------------------------------------------------------------- status
# Mirrors WS_STATUS_LIST (test_bindings.py compares with the header).
STATUS = {
    "WS_OK": 0,
    "WS_EVENT_GROUND": 1,
    "WS_EVENT_LEFT_FIELD": 2,
    "WS_E_INVALID": -1,
    "WS_E_NOMEM": -2,
    "WS_E_NULL": -3,
    "WS_E_UNSUPPORTED": -4,
    "WS_E_IO": -5,
    "WS_E_FORMAT": -6,
    "WS_E_RANGE": -7,
    "WS_E_NONFINITE": -8,
    "WS_E_SOLVER": -9,
    "WS_E_CALLBACK": -10,
    "WS_E_NOCONVERGE": -11,
    "WS_E_OPTION": -12,
    "WS_E_OUTSIDE": -13,
    "WS_E_BELOW_GROUND": -14,
    "WS_E_CHECKSUM": -15,
    "WS_E_VERSION": -16,
}
STATUS_NAME = {v: k for k, v in STATUS.items()}
globals().update(STATUS)

WS_FEATURE_CVODE = 1
WS_FEATURE_NETCDF = 2
WS_FEATURE_AVX2_GRID = 3
WS_FEATURE_AVX2_TURB = 4

# enum ws_unit
WS_UNIT_FT, WS_UNIT_FT_S, WS_UNIT_KT, WS_UNIT_FPM, WS_UNIT_LBF, WS_UNIT_LB, \
    WS_UNIT_SLUG, WS_UNIT_SLUG_FT2, WS_UNIT_FT2, WS_UNIT_SLUG_FT3, \
    WS_UNIT_DEG, WS_UNIT_LBF_FT, WS_UNIT_NMI = range(1, 14)
UNITS = {
    "ft": WS_UNIT_FT, "ft/s": WS_UNIT_FT_S, "kt": WS_UNIT_KT,
    "fpm": WS_UNIT_FPM, "lbf": WS_UNIT_LBF, "lb": WS_UNIT_LB,
    "slug": WS_UNIT_SLUG, "slug*ft^2": WS_UNIT_SLUG_FT2,
    "ft^2": WS_UNIT_FT2, "slug/ft^3": WS_UNIT_SLUG_FT3, "deg": WS_UNIT_DEG,
    "lbf*ft": WS_UNIT_LBF_FT, "nmi": WS_UNIT_NMI,
}

# grid enums
WS_STORE_F32, WS_STORE_Q16 = 0, 1
WS_VAR_U, WS_VAR_V, WS_VAR_W, WS_VAR_DBZ = 0, 1, 2, 3
WS_INTERP_TRILINEAR, WS_INTERP_TRICUBIC = 0, 1
WS_OUTSIDE_ERROR, WS_OUTSIDE_CLAMP, WS_OUTSIDE_AMBIENT = 0, 1, 2
# analytic enums
WS_MB_OSEGUERA_BOWLES, WS_MB_VICROY = 1, 2
WS_JAWS_NSNAP = 4
# turbulence, trim enums
WS_TURB_NONE = 0
WS_TURB_LIGHT = 1
WS_TURB_MODERATE = 2
WS_TURB_SEVERE = 3
WS_TURB_DRYDEN = 0
WS_TURB_VON_KARMAN = 1
WS_TURB_CLOCK_TRACK = 0
WS_TURB_CLOCK_TIME = 1
WS_TRIM_STABILIZER = 0
WS_TRIM_ELEVATOR = 1
# scenario enums
WS_PHASE_APPROACH = 0
WS_PHASE_TAKEOFF = 1
WS_PITCH_PATH = 0
WS_PITCH_ATTITUDE = 1
WS_PITCH_GO_AROUND = 2
WS_THRUST_LAW = 0
WS_THRUST_HOLD = 1
WS_THRUST_FULL = 2
WS_OUTCOME_NONE = 0
WS_OUTCOME_TOUCHDOWN = 1
WS_OUTCOME_GROUND_CONTACT = 2
WS_OUTCOME_GO_AROUND = 3
WS_OUTCOME_CLIMB_OUT = 4
WS_OUTCOME_LEFT_FIELD = 5
WS_OUTCOME_TIME_LIMIT = 6
WS_OUTCOME_NO_LIFTOFF = 7
WS_OUTCOME_FAILED = 8
WS_SEVERITY_NONE = 0
WS_SEVERITY_LIGHT = 1
WS_SEVERITY_MODERATE = 2
WS_SEVERITY_MODERATE_20 = 3
WS_SEVERITY_SEVERE = 4
WS_TRAJ_T = 0
WS_TRAJ_X_NED = 1
WS_TRAJ_Y_NED = 2
WS_TRAJ_Z_NED = 3
WS_TRAJ_X_PATH = 4
WS_TRAJ_Y_PATH = 5
WS_TRAJ_HEIGHT = 6
WS_TRAJ_DZ = 7
WS_TRAJ_AIRSPEED = 8
WS_TRAJ_GROUNDSPEED = 9
WS_TRAJ_SINK_RATE = 10
WS_TRAJ_ALPHA = 11
WS_TRAJ_BETA = 12
WS_TRAJ_PHI = 13
WS_TRAJ_THETA = 14
WS_TRAJ_PSI = 15
WS_TRAJ_P = 16
WS_TRAJ_Q = 17
WS_TRAJ_R = 18
WS_TRAJ_ELEVATOR = 19
WS_TRAJ_AILERON = 20
WS_TRAJ_RUDDER = 21
WS_TRAJ_STABILIZER = 22
WS_TRAJ_THRUST = 23
WS_TRAJ_THRUST_CMD = 24
WS_TRAJ_WIND_X = 25
WS_TRAJ_WIND_Y = 26
WS_TRAJ_WIND_Z = 27
WS_TRAJ_FFACTOR = 28
WS_TRAJ_NS = 29
WS_TRAJ_MODE = 30
WS_TRAJ_NCOLS = 31
WS_SCENARIO_MAX_STEPS = 4000000   # frames per flight (time limit / dt_s)
# aircraft / sim enums
WS_AXES_STABILITY, WS_AXES_BODY = 0, 1
WS_ENGINE_RATE, WS_ENGINE_LEVEL = 0, 1
WS_INTEG_RK4, WS_INTEG_CVODE = 0, 1
WS_DERIV_EXACT, WS_DERIV_BACKWARD = 0, 1
WS_DENSITY_ISA, WS_DENSITY_CONSTANT = 0, 1
WS_ROTATION_NONE, WS_ROTATION_HALF_CURL, WS_ROTATION_SPANWISE = 0, 1, 2


# ------------------------------------------------------------ structures
class ws_error(_Struct):
    __slots__ = ()
    _fields_ = [("code", c_int32), ("message", c_char * WS_ERRMSG_CAP)]


class ws_wind_sample(_Struct):
    __slots__ = ()
    _fields_ = [("wind_ned_mps", _d3), ("grad_ned_ps", _d9),
                ("dwdt_ned_mps2", _d3)]


class ws_grid_desc(_Struct):
    __slots__ = ()
    _fields_ = [("struct_size", c_uint32),
                ("nx", c_int32), ("ny", c_int32), ("nz", c_int32),
                ("nt", c_int32),
                ("origin_m", _d3), ("spacing_m", _d3),
                ("has_reflectivity", c_int32), ("storage", c_int32),
                ("name", c_char * 64)]


class ws_grid_wind_opts(_Struct):
    __slots__ = ()
    _fields_ = [("struct_size", c_uint32), ("interp", c_int32),
                ("outside", c_int32), ("time_clamp", c_int32),
                ("ambient_ned_mps", _d3), ("blend_m", c_double),
                ("time_offset_s", c_double)]


AERO_FIELDS = [
    "CL0", "CLa", "CLa2", "alpha_star_rad", "CLadot", "CLq", "CLde", "CLit",
    "CD0", "CDa", "CDa2", "CDde",
    "CYb", "CYp", "CYr", "CYbdot", "CYda", "CYdr",
    "Clb", "Clp", "Clr", "Clbdot", "Clda", "Cldr",
    "Cm0", "Cma", "Cmadot", "Cmq", "Cmde", "Cmit",
    "Cnb", "Cnp", "Cnr", "Cnbdot", "Cnda", "Cndr",
]


class ws_aero_coeffs(_Struct):
    __slots__ = ()
    _fields_ = [(n, c_double) for n in AERO_FIELDS] + [
        ("moment_axes", c_int32), ("reserved_", c_int32)]


class ws_aircraft(_Struct):
    __slots__ = ()
    _fields_ = [("name", c_char * 32), ("mass_kg", c_double),
                ("Ixx_kgm2", c_double), ("Iyy_kgm2", c_double),
                ("Izz_kgm2", c_double), ("Izx_kgm2", c_double),
                ("wing_area_m2", c_double), ("span_m", c_double),
                ("chord_m", c_double), ("thrust_z_m", c_double),
                ("thrust_incidence_rad", c_double),
                ("thrust_min_N", c_double), ("thrust_max_N", c_double),
                ("engine_tau_s", c_double), ("engine_mode", c_int32),
                ("reserved_", c_int32), ("aero", ws_aero_coeffs)]


class ws_state(_Struct):
    __slots__ = ()
    _fields_ = [("time_s", c_double), ("vel_air_body_mps", _d3),
                ("omega_body_radps", _d3), ("euler_rad", _d3),
                ("pos_ned_m", _d3), ("thrust_N", c_double),
                ("thrust_rate_Nps", c_double)]


# Flat names of the 1 + WS_NSTATE doubles of ws_state, in memory order.
STATE_NAMES = ["t", "u", "v", "w", "p", "q", "r", "phi", "theta", "psi",
               "x", "y", "z", "thrust", "thrust_rate"]


class ws_controls(_Struct):
    __slots__ = ()
    _fields_ = [("elevator_rad", c_double), ("aileron_rad", c_double),
                ("rudder_rad", c_double), ("stabilizer_rad", c_double),
                ("thrust_cmd", c_double)]


class ws_air_data(_Struct):
    __slots__ = ()
    _fields_ = [("airspeed_mps", c_double), ("alpha_rad", c_double),
                ("beta_rad", c_double), ("alpha_dot_radps", c_double),
                ("beta_dot_radps", c_double),
                ("omega_rel_body_radps", _d3),
                ("omega_wind_body_radps", _d3),
                ("rho_kgpm3", c_double), ("qbar_Pa", c_double),
                ("height_m", c_double), ("wind_body_mps", _d3),
                ("wind_dot_body_mps2", _d3), ("wind", ws_wind_sample)]


class ws_force_in(_Struct):
    __slots__ = ()
    _fields_ = [("t_s", c_double), ("state", POINTER(ws_state)),
                ("controls", POINTER(ws_controls)),
                ("air", POINTER(ws_air_data)),
                ("aircraft", POINTER(ws_aircraft))]


class ws_force_out(_Struct):
    __slots__ = ()
    _fields_ = [("force_body_N", _d3), ("moment_body_Nm", _d3),
                ("dforce_dalphadot", _d3), ("dmoment_dalphadot", _d3),
                ("dforce_dbetadot", _d3), ("dmoment_dbetadot", _d3)]


class ws_sim_config(_Struct):
    __slots__ = ()
    _fields_ = [("struct_size", c_uint32), ("integrator", c_int32),
                ("max_substep_s", c_double), ("cvode_rtol", c_double),
                ("cvode_atol", c_double), ("deriv_mode", c_int32),
                ("wind_rotation", c_int32), ("lateral_gradients", c_int32),
                ("gradient_terms", c_int32),
                ("lateral_track_rad", c_double),
                ("gradient_scale", c_double), ("density_mode", c_int32),
                ("reserved_", c_int32), ("field_elevation_m", c_double),
                ("density_kgpm3", c_double), ("gravity_mps2", c_double)]


class ws_shear_terms(_Struct):
    __slots__ = ()
    _fields_ = [("wind_body_mps", _d3), ("wind_dot_body_mps2", _d3),
                ("wind_dot_ned_mps2", _d3), ("omega_wind_ned_radps", _d3),
                ("omega_wind_body_radps", _d3),
                ("vel_inertial_ned_mps", _d3), ("wind", ws_wind_sample)]


# ---- ANALYTIC section
class ws_microburst_cell(_Struct):
    __slots__ = ()
    _fields_ = [("struct_size", c_uint32), ("model", c_int32),
                ("center_ned_m", _d3), ("peak_outflow_mps", c_double),
                ("radius_m", c_double), ("ob_zstar_m", c_double),
                ("ob_eps_m", c_double), ("vic_zm_m", c_double),
                ("vic_alpha", c_double), ("vic_c1", c_double),
                ("vic_c2", c_double), ("taper_height_m", c_double),
                ("axis_azimuth_rad", c_double), ("stretch_major", c_double),
                ("stretch_minor", c_double), ("drift_ned_mps", c_double * 2),
                ("t_ref_s", c_double), ("t_start_s", c_double),
                ("t_peak_s", c_double), ("t_decay_s", c_double),
                ("t_end_s", c_double)]


class ws_jaws_path(_Struct):
    __slots__ = ()
    _fields_ = [("name", c_char * 4), ("ref_ned_m", c_double * 2),
                ("theta_rad", c_double), ("azimuth_rad", c_double),
                ("z0_approach_m", c_double), ("z0_takeoff_m", c_double)]


class ws_path_point(_Struct):
    __slots__ = ()
    _fields_ = [("s_m", c_double), ("t_s", c_double), ("pos_ned_m", _d3),
                ("wind", ws_wind_sample), ("tailwind_mps", c_double),
                ("crosswind_mps", c_double), ("updraft_mps", c_double),
                ("dwx_dx_ps", c_double), ("dwx_dt_mps2", c_double),
                ("ns_ps2", c_double), ("f_factor", c_double),
                ("f_factor_1km", c_double),
                ("f_factor_1km_span_m", c_double), ("status", c_int32),
                ("reserved_", c_int32)]


# ---- TURBULENCE section
class ws_turb_mil_scales(_Struct):
    __slots__ = ()
    _fields_ = [("sigma_mps", _d3),
                ("scale_m", _d3)]


class ws_turb_params(_Struct):
    __slots__ = ()
    _fields_ = [("struct_size", c_uint32),
                ("form", c_int32),
                ("clock", c_int32),
                ("use_custom", c_int32),
                ("seed", c_uint64),
                ("height_m", c_double),
                ("w20_mps", c_double),
                ("sigma_mps", _d3),
                ("scale_m", _d3),
                ("intensity_scale", c_double),
                ("span_m", c_double),
                ("track_heading_rad", c_double),
                ("track_origin_ned_m", _d3),
                ("advect_ned_mps", _d3),
                ("airspeed_mps", c_double),
                ("t0_s", c_double),
                ("period_m", c_double),
                ("spacing_m", c_double)]


class ws_turb_info(_Struct):
    __slots__ = ()
    _fields_ = [("sigma_mps", _d3),
                ("scale_m", _d3),
                ("sigma_p_radps", c_double),
                ("sigma_q_radps", c_double),
                ("sigma_r_radps", c_double),
                ("spacing_m", c_double),
                ("period_m", c_double),
                ("n_nodes", c_int32),
                ("reserved_", c_int32),
                ("band_gain", c_double * 4)]


class ws_turb_field_params(_Struct):
    __slots__ = ()
    _fields_ = [("struct_size", c_uint32),
                ("n_modes", c_int32),
                ("seed", c_uint64),
                ("sigma_mps", c_double),
                ("scale_m", c_double),
                ("wavelength_min_m", c_double),
                ("wavelength_max_m", c_double),
                ("advect_ned_mps", _d3),
                ("t0_s", c_double)]


class ws_turb_field_info(_Struct):
    __slots__ = ()
    _fields_ = [("sigma_mps", c_double),
                ("scale_m", c_double),
                ("k_min_radpm", c_double),
                ("k_max_radpm", c_double),
                ("n_modes", c_int32),
                ("reserved_", c_int32),
                ("spectrum_gain", c_double),
                ("grad_rms_ps", c_double)]


# ---- AIRCRAFT-DATA section
class ws_trim_spec(_Struct):
    __slots__ = ()
    _fields_ = [("struct_size", c_uint32),
                ("airspeed_mps", c_double),
                ("gamma_rad", c_double),
                ("track_rad", c_double),
                ("pos_ned_m", _d3),
                ("wind_ned_mps", _d3),
                ("trim_surface", c_int32),
                ("fixed_surface_rad", c_double),
                ("max_iter", c_int32),
                ("tol", c_double)]


class ws_trim_result(_Struct):
    __slots__ = ()
    _fields_ = [("state", ws_state),
                ("controls", ws_controls),
                ("alpha_rad", c_double),
                ("theta_rad", c_double),
                ("thrust_N", c_double),
                ("residual", c_double * 6),
                ("residual_norm", c_double),
                ("iterations", c_int32),
                ("reserved_", c_int32),
                ("path_residual_mps", c_double),
                ("bank_rad", c_double),
                ("psi_rad", c_double),
                ("air_gamma_rad", c_double),
                ("rho_kgpm3", c_double),
                ("CL", c_double),
                ("CD", c_double),
                ("wind_ned_mps", _d3)]


class ws_mode(_Struct):
    __slots__ = ()
    _fields_ = [("name", c_char * 24),
                ("re", c_double),
                ("im", c_double),
                ("period_s", c_double),
                ("t_half_s", c_double),
                ("damping_ratio", c_double)]


# ---- SCENARIO section
class ws_control_gains(_Struct):
    __slots__ = ()
    _fields_ = [("struct_size", c_uint32),
                ("reserved_", c_int32),
                ("kE_zdot", c_double),
                ("kE_theta", c_double),
                ("kR_ydot", c_double),
                ("kR_psi", c_double),
                ("kA_ydot", c_double),
                ("kA_phi", c_double),
                ("kT_xdot", c_double)]


class ws_autopilot(_Struct):
    __slots__ = ()
    _fields_ = [("struct_size", c_uint32),
                ("pitch_mode", c_int32),
                ("thrust_mode", c_int32),
                ("engine_mode", c_int32),
                ("gains", ws_control_gains),
                ("trim", ws_controls),
                ("theta_ref_rad", c_double),
                ("phi_ref_rad", c_double),
                ("psi_ref_rad", c_double),
                ("airspeed_ref_mps", c_double),
                ("theta_cmd_rad", c_double),
                ("theta_cmd_rate_radps", c_double),
                ("elevator_min_rad", c_double),
                ("elevator_max_rad", c_double),
                ("aileron_max_rad", c_double),
                ("rudder_max_rad", c_double),
                ("thrust_min_N", c_double),
                ("thrust_max_N", c_double),
                ("engine_tau_s", c_double),
                ("sense_elevator", c_double),
                ("sense_aileron", c_double),
                ("sense_rudder", c_double),
                ("theta_target_rad", c_double),
                ("thrust_level_cmd_N", c_double),
                ("started", c_int32),
                ("target_mode", c_int32)]


class ws_control_input(_Struct):
    __slots__ = ()
    _fields_ = [("struct_size", c_uint32),
                ("reserved_", c_int32),
                ("sink_rate_mps", c_double),
                ("sink_rate_ref_mps", c_double),
                ("side_speed_mps", c_double),
                ("side_speed_ref_mps", c_double),
                ("euler_rad", _d3),
                ("airspeed_mps", c_double),
                ("airspeed_dot_mps2", c_double),
                ("thrust_N", c_double),
                ("thrust_rate_Nps", c_double)]


class ws_path(_Struct):
    __slots__ = ()
    _fields_ = [("struct_size", c_uint32),
                ("reserved_", c_int32),
                ("x0_m", c_double),
                ("y0_m", c_double),
                ("z0_m", c_double),
                ("heading_rad", c_double)]


class ws_gear(_Struct):
    __slots__ = ()
    _fields_ = [("struct_size", c_uint32),
                ("reserved_", c_int32),
                ("nose_x_m", c_double),
                ("main_x_m", c_double),
                ("main_track_m", c_double),
                ("strut_z_m", c_double),
                ("stiffness_Npm", c_double),
                ("damping_Nspm", c_double),
                ("mu_roll", c_double),
                ("mu_side", c_double),
                ("side_speed_ref_mps", c_double)]


class ws_scenario_spec(_Struct):
    __slots__ = ()
    _fields_ = [("struct_size", c_uint32),
                ("phase", c_int32),
                ("path", ws_path),
                ("sim", ws_sim_config),
                ("dt_s", c_double),
                ("time_limit_s", c_double),
                ("gains_from_table", c_int32),
                ("trim_surface", c_int32),
                ("gains", ws_control_gains),
                ("rudder_ydot_scale", c_double),
                ("glide_slope_rad", c_double),
                ("start_height_m", c_double),
                ("airspeed_mps", c_double),
                ("touchdown_height_m", c_double),
                ("runway_length_m", c_double),
                ("runway_half_width_m", c_double),
                ("touchdown_short_m", c_double),
                ("max_touchdown_sink_mps", c_double),
                ("classify", c_int32),
                ("go_around", c_int32),
                ("cone_rad", c_double),
                ("cone_min_height_m", c_double),
                ("ga_pitch1_rad", c_double),
                ("ga_pitch2_rad", c_double),
                ("ga_pitch_rate_radps", c_double),
                ("ga_success_height_m", c_double),
                ("window_height_m", c_double),
                ("window_half_height_m", c_double),
                ("window_half_width_m", c_double),
                ("ns_threshold1_ps2", c_double),
                ("ns_threshold2_ps2", c_double),
                ("cell_radius_m", c_double),
                ("ref_dmin_m", c_double),
                ("gear", ws_gear),
                ("ref_ground_run_m", c_double),
                ("ref_climb_rad", c_double),
                ("initial_speed_mps", c_double),
                ("thrust_law_speed_mps", c_double),
                ("rotate_speed_mps", c_double),
                ("rotate_pitch_rad", c_double),
                ("rotate_rate_radps", c_double),
                ("rotate_pitch_gain", c_double),
                ("takeoff_thrust_max_ratio", c_double),
                ("climb_speed_ref_mps", c_double),
                ("end_height_m", c_double),
                ("takeoff_runway_m", c_double)]


class ws_cell_sd(_Struct):
    __slots__ = ()
    _fields_ = [("n_frames", c_int32),
                ("reserved_", c_int32),
                ("theta_rad", c_double),
                ("phi_rad", c_double),
                ("psi_rad", c_double),
                ("beta_rad", c_double),
                ("alpha_rad", c_double),
                ("thrust_ratio", c_double),
                ("sink_rate_mps", c_double),
                ("dWx_dx_ps", c_double),
                ("dWx_dz_ps", c_double),
                ("dWz_dx_ps", c_double),
                ("dWz_dz_ps", c_double)]


class ws_scenario_results(_Struct):
    __slots__ = ()
    _fields_ = [("struct_size", c_uint32),
                ("phase", c_int32),
                ("outcome", c_int32),
                ("severity", c_int32),
                ("left_cone", c_int32),
                ("ga15_outcome", c_int32),
                ("ga20_outcome", c_int32),
                ("window_reached", c_int32),
                ("window_met", c_int32),
                ("n_flights", c_int32),
                ("reserved_", c_int32),
                ("trim_airspeed_mps", c_double),
                ("trim_alpha_rad", c_double),
                ("trim_theta_rad", c_double),
                ("trim_thrust_N", c_double),
                ("trim_stabilizer_rad", c_double),
                ("trim_elevator_rad", c_double),
                ("trim_residual", c_double),
                ("dZ100_m", c_double),
                ("dU100_mps", c_double),
                ("dY100_m", c_double),
                ("dV100_mps", c_double),
                ("ga_time_s", c_double),
                ("ga_height_m", c_double),
                ("ns_time_ratio1", c_double),
                ("ns_time_ratio2", c_double),
                ("ns_max_abs_ps2", c_double),
                ("ffactor_peak", c_double),
                ("ffactor_1km_peak", c_double),
                ("cell", ws_cell_sd),
                ("end_time_s", c_double),
                ("end_x_m", c_double),
                ("end_y_m", c_double),
                ("end_height_m", c_double),
                ("end_sink_rate_mps", c_double),
                ("min_height_m", c_double),
                ("max_dz_m", c_double),
                ("liftoff_distance_m", c_double),
                ("liftoff_airspeed_mps", c_double),
                ("liftoff_time_s", c_double),
                ("thrust_ratio_hold", c_double),
                ("climb_angle_rad", c_double),
                ("climb_rate_mps", c_double),
                ("climb_airspeed_mps", c_double),
                ("climb_theta_rad", c_double),
                ("roll_max_offset_m", c_double)]


# ---- STUDY section
class ws_sweep_job(_Struct):
    __slots__ = ()
    _fields_ = [("struct_size", c_uint32),
                ("reserved_", c_int32),
                ("spec", ws_scenario_spec),
                ("aircraft", POINTER(ws_aircraft)),
                ("wind", c_void_p),
                ("user_data", c_void_p)]


# Every mirror, by its C name (tests iterate over this).
STRUCTS = {cls.__name__: cls for cls in (
    ws_error, ws_wind_sample, ws_grid_desc, ws_grid_wind_opts,
    ws_aero_coeffs, ws_aircraft, ws_state, ws_controls, ws_air_data,
    ws_force_in, ws_force_out, ws_sim_config, ws_shear_terms,
    ws_microburst_cell, ws_jaws_path, ws_path_point,
    ws_control_gains, ws_autopilot, ws_control_input, ws_path, ws_gear,
    ws_scenario_spec, ws_cell_sd, ws_scenario_results,
    ws_turb_mil_scales, ws_turb_params, ws_turb_info, ws_turb_field_params,
    ws_turb_field_info, ws_trim_spec, ws_trim_result, ws_mode,
    ws_sweep_job)}

for _c in STRUCTS.values():
    _f = {fld[0]: _int_range(fld[1]) for fld in _c._fields_
          if fld[1] in _INT_TYPES}
    if _f:
        _INT_FIELDS[_c] = _f
        _c.__setattr__ = _int_setattr
del _c, _f

# ------------------------------------------------------------- callbacks
# typedef int (*ws_wind_fn)(void *, double, const double[3], ws_wind_sample *)
ws_wind_fn = CFUNCTYPE(c_int, c_void_p, c_double, POINTER(c_double),
                       POINTER(ws_wind_sample))
# typedef int (*ws_force_fn)(void *, const ws_force_in *, ws_force_out *)
ws_force_fn = CFUNCTYPE(c_int, c_void_p, POINTER(ws_force_in),
                        POINTER(ws_force_out))

# typedef int (*ws_sweep_done_fn)(void *, int32_t, const ws_scenario *,
#                                 const ws_scenario_results *)
ws_sweep_done_fn = CFUNCTYPE(c_int, c_void_p, c_int32, c_void_p,
                             POINTER(ws_scenario_results))

CALLBACKS = {"ws_wind_fn": ws_wind_fn, "ws_force_fn": ws_force_fn,
             "ws_sweep_done_fn": ws_sweep_done_fn}

# Opaque handle types (passed as void pointers).
OPAQUE = ("ws_wind", "ws_grid", "ws_sim", "ws_scenario")

# --------------------------------------------------------- function table
_pd = POINTER(c_double)
_pf = POINTER(c_float)
_pp = POINTER(c_void_p)   # ws_X ** out-parameters, arrays of handles
_perr = POINTER(ws_error)
_h = c_void_p             # ws_wind *, ws_grid *, ws_sim *

FUNCTIONS = {
    # version, status, features, units
    "ws_version_number": (c_int32, []),
    "ws_version_string": (c_char_p, []),
    "ws_strerror": (c_char_p, [c_int32]),
    "ws_has_feature": (c_int32, [c_int32]),
    "ws_to_si": (c_double, [c_double, c_int32]),
    "ws_from_si": (c_double, [c_double, c_int32]),
    # winds
    "ws_wind_create_constant": (c_int32, [_pd, _pp, _perr]),
    "ws_wind_create_callback": (c_int32, [ws_wind_fn, c_void_p, _pp, _perr]),
    "ws_wind_create_sum": (c_int32, [_pp, c_int32, _pp, _perr]),
    "ws_wind_create_time_shift": (c_int32, [_h, c_double, _pp, _perr]),
    "ws_wind_sample_at": (c_int32, [_h, c_double, _pd,
                                    POINTER(ws_wind_sample)]),
    "ws_wind_sample_mean_at": (c_int32, [_h, c_double, _pd,
                                         POINTER(ws_wind_sample)]),
    "ws_wind_kind": (c_char_p, [_h]),
    "ws_wind_free": (None, [_h]),
    # grid
    "ws_grid_desc_init": (None, [POINTER(ws_grid_desc)]),
    "ws_grid_create": (c_int32, [POINTER(ws_grid_desc), _pd, _pp, _perr]),
    "ws_grid_set_var": (c_int32, [_h, c_int32, c_int32, _pf]),
    "ws_grid_get_var": (c_int32, [_h, c_int32, c_int32, _pf]),
    "ws_grid_get_desc": (c_int32, [_h, POINTER(ws_grid_desc)]),
    "ws_grid_get_time": (c_int32, [_h, c_int32, _pd]),
    "ws_grid_load": (c_int32, [c_char_p, _pp, _perr]),
    "ws_grid_load_buffer": (c_int32, [c_void_p, c_size_t, _pp, _perr]),
    "ws_grid_set_storage": (c_int32, [_h, c_int32]),
    "ws_grid_save": (c_int32, [_h, c_char_p, _perr]),
    "ws_grid_save_buffer": (c_int32, [_h, c_void_p, c_size_t,
                                      POINTER(c_size_t), _perr]),
    "ws_grid_free": (None, [_h]),
    "ws_grid_join_time": (c_int32, [_pp, c_int32, _pp, _perr]),
    "ws_grid_wind_opts_init": (None, [POINTER(ws_grid_wind_opts)]),
    "ws_wind_create_grid": (c_int32, [_h, POINTER(ws_grid_wind_opts), _pp,
                                      _perr]),
    "ws_grid_import_netcdf": (c_int32, [c_char_p, _pp, _perr]),
    "ws_grid_export_netcdf": (c_int32, [_h, c_char_p, _perr]),
    # ANALYTIC section: microbursts, synthetic JAWS-like set, diagnostics
    "ws_microburst_cell_init": (None, [POINTER(ws_microburst_cell), c_int32]),
    "ws_wind_create_microburst": (c_int32, [POINTER(ws_microburst_cell),
                                            c_int32, _pd, _pp, _perr]),
    "ws_microburst_cell_lambda": (c_int32, [POINTER(ws_microburst_cell), _pd,
                                            _perr]),
    "ws_microburst_envelope": (c_int32, [POINTER(ws_microburst_cell),
                                         c_double, _pd, _pd]),
    "ws_jaws_synth": (c_int32, [c_char_p, _pp, _perr]),
    "ws_jaws_snapshot_time": (c_double, [c_int32]),
    "ws_jaws_wind_create_analytic": (c_int32, [_pp, _perr]),
    "ws_jaws_ned_from_dissertation": (None, [c_double, c_double, _pd]),
    "ws_jaws_azimuth_from_theta": (c_double, [c_double]),
    "ws_jaws_path_get": (c_int32, [c_char_p, POINTER(ws_jaws_path)]),
    "ws_path_diagnostics": (c_int32, [_h, c_double, _pd, c_double, c_double,
                                      c_double, c_double, c_int32,
                                      POINTER(ws_path_point), _perr]),
    # atmosphere, aircraft, forces
    "ws_atmosphere_isa": (c_int32, [c_double, _pd, _pd, _pd, _pd]),
    "ws_aircraft_generic": (None, [POINTER(ws_aircraft)]),
    "ws_aircraft_check": (c_int32, [POINTER(ws_aircraft), _perr]),
    "ws_force_builtin": (c_int, [c_void_p, POINTER(ws_force_in),
                                 POINTER(ws_force_out)]),
    # configuration and simulation
    "ws_sim_config_init": (None, [POINTER(ws_sim_config)]),
    "ws_sim_config_case": (c_int32, [POINTER(ws_sim_config), c_char]),
    "ws_sim_create": (c_int32, [POINTER(ws_sim_config), POINTER(ws_aircraft),
                                _h, _pp, _perr]),
    "ws_sim_free": (None, [_h]),
    "ws_sim_set_force_model": (c_int32, [_h, ws_force_fn, c_void_p]),
    "ws_sim_set_wind": (c_int32, [_h, _h]),
    "ws_sim_set_state": (c_int32, [_h, POINTER(ws_state)]),
    "ws_sim_get_state": (c_int32, [_h, POINTER(ws_state)]),
    "ws_step": (c_int32, [_h, c_double, POINTER(ws_controls)]),
    "ws_sim_air_data": (c_int32, [_h, POINTER(ws_controls),
                                  POINTER(ws_air_data)]),
    "ws_derivatives": (c_int32, [_h, POINTER(ws_state), POINTER(ws_controls),
                                 POINTER(ws_state), POINTER(ws_air_data)]),
    "ws_sim_errmsg": (c_char_p, [_h]),
    # shear terms only
    "ws_shear_terms_at": (c_int32, [_h, POINTER(ws_sim_config), c_double,
                                    _pd, _pd, _pd, _pd,
                                    POINTER(ws_shear_terms)]),
    "ws_dcm_body_from_ned": (None, [_pd, _pd]),
    # TURBULENCE section
    "ws_turb_w20_mps": (c_double, [c_int32]),
    "ws_turb_mil_low_altitude": (c_int32, [c_double, c_double,
                                           POINTER(ws_turb_mil_scales)]),
    "ws_turb_mil_scales_at": (c_int32, [c_double, c_int32, c_int32,
                                        POINTER(ws_turb_mil_scales)]),
    "ws_turb_params_init": (None, [POINTER(ws_turb_params)]),
    "ws_wind_create_turb_mil": (c_int32, [POINTER(ws_turb_params), _pp,
                                          _perr]),
    "ws_turb_get_info": (c_int32, [_h, POINTER(ws_turb_info)]),
    "ws_turb_gusts_at": (c_int32, [_h, c_double, _pd, _pd]),
    "ws_turb_field_params_init": (None, [POINTER(ws_turb_field_params)]),
    "ws_turb_field_preset": (c_int32, [POINTER(ws_turb_field_params), c_int32,
                                       c_double]),
    "ws_wind_create_turb_field": (c_int32, [POINTER(ws_turb_field_params), _pp,
                                            _perr]),
    "ws_turb_field_get_info": (c_int32, [_h, POINTER(ws_turb_field_info)]),
    # AIRCRAFT-DATA section: aircraft files, trim, linear modes
    "ws_aircraft_load": (c_int32, [c_char_p, POINTER(ws_aircraft), _perr]),
    "ws_aircraft_parse": (c_int32, [c_char_p, c_size_t, POINTER(ws_aircraft),
                                    _perr]),
    "ws_aircraft_builtin": (c_int32, [c_char_p, POINTER(ws_aircraft), _perr]),
    "ws_aircraft_format": (c_int32, [POINTER(ws_aircraft), c_char_p, c_size_t,
                                     POINTER(c_size_t), _perr]),
    "ws_aircraft_save": (c_int32, [POINTER(ws_aircraft), c_char_p, _perr]),
    "ws_trim_spec_init": (None, [POINTER(ws_trim_spec)]),
    "ws_trim": (c_int32, [POINTER(ws_aircraft), POINTER(ws_sim_config),
                          POINTER(ws_trim_spec), POINTER(ws_trim_result),
                          _perr]),
    "ws_linear_modes": (c_int32, [POINTER(ws_aircraft), POINTER(ws_sim_config),
                                  POINTER(ws_trim_result), POINTER(ws_mode),
                                  c_int32, POINTER(c_int32), _perr]),
    # STUDY section: parallel sweeps
    "ws_sweep_job_init": (None, [POINTER(ws_sweep_job), c_int32]),
    "ws_sweep_run": (c_int32, [POINTER(ws_sweep_job), c_int32, c_int32,
                               ws_sweep_done_fn,
                               POINTER(ws_scenario_results),
                               POINTER(c_int32), _perr, _perr]),
    "ws_sweep_default_threads": (c_int32, []),
    # SCENARIO section: control laws, paths, gear, scenarios
    "ws_control_gains_init": (None, [POINTER(ws_control_gains)]),
    "ws_control_gains_table42": (c_int32, [c_char_p, c_int32,
                                           POINTER(ws_control_gains)]),
    "ws_approach_table41": (c_int32, [c_char_p, POINTER(c_double),
                                      POINTER(c_double)]),
    "ws_control_input_init": (None, [POINTER(ws_control_input)]),
    "ws_autopilot_init": (c_int32, [POINTER(ws_autopilot),
                                    POINTER(ws_aircraft),
                                    POINTER(ws_control_gains), _perr]),
    "ws_autopilot_reset": (None, [POINTER(ws_autopilot)]),
    "ws_autopilot_update": (c_int32, [POINTER(ws_autopilot),
                                      POINTER(ws_control_input), c_double,
                                      POINTER(ws_controls)]),
    "ws_reference_rates": (None, [c_double, c_double, c_double, c_double,
                                  c_double, _pd, _pd]),
    "ws_outside_cone": (c_int32, [c_double, c_double, c_double, c_double,
                                  c_double, c_double]),
    "ws_outcome_name": (c_char_p, [c_int32]),
    "ws_severity_name": (c_char_p, [c_int32]),
    "ws_severity_classify": (c_int32, [c_int32, c_int32, c_int32]),
    "ws_path_init": (None, [POINTER(ws_path)]),
    "ws_path_preset": (c_int32, [c_char_p, c_int32, POINTER(ws_path)]),
    "ws_gear_init": (None, [POINTER(ws_gear), c_double]),
    "ws_scenario_spec_init": (None, [POINTER(ws_scenario_spec), c_int32]),
    "ws_scenario_create": (c_int32, [POINTER(ws_scenario_spec),
                                     POINTER(ws_aircraft), _h, _pp, _perr]),
    "ws_scenario_free": (None, [_h]),
    "ws_scenario_run": (c_int32, [_h]),
    "ws_scenario_get_results": (c_int32, [_h, POINTER(ws_scenario_results)]),
    "ws_scenario_trajectory": (_pd, [_h, c_int32, POINTER(c_int32)]),
    "ws_traj_column_name": (c_char_p, [c_int32]),
    "ws_scenario_write_csv": (c_int32, [_h, c_int32, c_char_p, _perr]),
    "ws_scenario_write_netcdf": (c_int32, [_h, c_int32, c_char_p, _perr]),
    "ws_scenario_errmsg": (c_char_p, [_h]),
}


_CHECKED = {t: _checked_arg(t) for t in (c_int32, c_int, c_size_t)}


# ------------------------------------------------------------ loading
def library_path():
    """Path of the shared library that load() opens (None: system search)."""
    env = os.environ.get("WS_LIBRARY")
    if env:
        return env
    here = os.path.dirname(os.path.abspath(__file__))
    for rel in (("..", "..", "build"), ("..", "build"), ("build",)):
        cand = os.path.normpath(os.path.join(here, *rel, "libwindshear.so"))
        if os.path.exists(cand):
            return cand
    return ctypes.util.find_library("windshear")


class Library:
    """The loaded CDLL with every FUNCTIONS entry bound as an attribute.

    Symbols the header declares but this build does not export (a branch
    that has the declaration before the implementation) are listed in
    `missing`; calling one raises AttributeError naming it.
    """

    def __init__(self, path=None):
        path = path or library_path()
        if not path:
            raise OSError("libwindshear.so not found: set WS_LIBRARY or "
                          "run `make` in the repository")
        self.path = path
        self.cdll = ctypes.CDLL(path)
        self.missing = []
        for name, (restype, argtypes) in FUNCTIONS.items():
            try:
                fn = getattr(self.cdll, name)
            except AttributeError:
                self.missing.append(name)
                continue
            fn.restype = restype
            # integer parameters range-checked (ctypes would wrap them)
            fn.argtypes = [_CHECKED.get(a, a) for a in argtypes]
            setattr(self, name, fn)

    def __getattr__(self, name):
        # Only reached for names not set in __init__.
        if name.startswith("ws_"):
            raise AttributeError("%s is not exported by %s" %
                                 (name, self.__dict__.get("path")))
        raise AttributeError(name)


_LIB = None


def lib():
    """The process-wide Library (loaded on first use)."""
    global _LIB
    if _LIB is None:
        _LIB = Library()
    return _LIB
