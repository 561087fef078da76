! windshear.f90 -- Fortran 2003 (ISO_C_BINDING) interface to libwindshear.
!
! The core a host needs (include/windshear.h, outside the BEGIN/END
! sections) plus gridded winds, turbulence (MIL-F-8785C time-domain and
! the spatial field) and aircraft files (reader and writer).  Build and
! link:
!   gfortran -c windshear.f90                    (gives windshear.mod)
!   gfortran host.f90 windshear.o $(pkg-config --libs windshear)
! doc/fortran.md has the details; include/windshear.h stays the reference.
!
! CONVENTIONS (as in the header)
!   Units  SI: m, s, kg, N, rad (ws_to_si / ws_from_si convert ft, kt, ...).
!   Earth  F_E: flat, North-East-Down; altitude h = -Z_E.
!   Body   F_B: x forward, y right wing, z down; Euler 3-2-1 (psi, theta,
!          phi) rotate F_E into F_B.
!   Wind   velocity of the air relative to F_E, given in F_E (W_ZE > 0 is a
!          downdraft).  The state integrates the AIR-relative velocity.
!   Arrays are C's: v(1) here is v[0] there; grad_ned_ps is row-major,
!          grad_ned_ps(3*(i-1)+j) = dW_i/dX_j.
!   Errors every fallible call returns a ws_status (integer(c_int32_t)):
!          0 ok, > 0 an event, < 0 an error; ws_strerror_f(code) gives the
!          text, constructors fill a ws_error, a sim keeps a message
!          (ws_sim_errmsg_f).  A constructor sets its handle to c_null_ptr
!          on failure, so freeing it unconditionally is safe.
!   Handles (ws_sim, ws_wind, ws_grid) are type(c_ptr); c_null_ptr is
!          "none" (for a wind: still air).
!   Strings to C must be NUL-terminated: pass ws_c_string("PA").
!   Structs with struct_size: always call their *_init first.
!   uint32_t struct_size is mirrored as integer(c_int32_t) (same size;
!          the values are small); uint64_t seed as integer(c_int64_t)
!          (same bits: a seed of 2^63 or more is negative here).
!   Threads: one ws_sim per thread; winds and grids may be shared.  A
!          Fortran callback used by sims on several threads must be
!          thread-safe (compile it with -frecursive, keep no SAVEd state).
! tests/python/test_fortran_binding.py checks this file against the
! header text; tests/fortran/ checks the layout against the C compiler.
module windshear
  use, intrinsic :: iso_c_binding
  implicit none
  private :: c_strlen, no_nul_inside, set_error

  ! ---- version of the header this module mirrors ----------------------
  ! The header's WS_VERSION_NUMBER / WS_VERSION_STRING under other names:
  ! Fortran names ignore case, and ws_version_number() is the function.
  ! Compare WS_BINDING_VERSION_NUMBER with ws_version_number() at run time.
  integer(c_int32_t), parameter :: WS_VERSION_MAJOR = 0
  integer(c_int32_t), parameter :: WS_VERSION_MINOR = 2
  integer(c_int32_t), parameter :: WS_VERSION_PATCH = 5
  integer(c_int32_t), parameter :: WS_BINDING_VERSION_NUMBER = 205
  character(len=*), parameter :: WS_BINDING_VERSION_STRING = "0.2.5"

  ! ---- sizes -----------------------------------------------------------
  integer, parameter :: WS_ERRMSG_CAP = 256
  integer, parameter :: WS_NSTATE = 14     ! integrated scalars after time_s

  ! ---- status codes (WS_STATUS_LIST) -----------------------------------
  integer(c_int32_t), parameter :: WS_OK = 0
  integer(c_int32_t), parameter :: WS_EVENT_GROUND = 1
  integer(c_int32_t), parameter :: WS_EVENT_LEFT_FIELD = 2
  integer(c_int32_t), parameter :: WS_E_INVALID = -1
  integer(c_int32_t), parameter :: WS_E_NOMEM = -2
  integer(c_int32_t), parameter :: WS_E_NULL = -3
  integer(c_int32_t), parameter :: WS_E_UNSUPPORTED = -4
  integer(c_int32_t), parameter :: WS_E_IO = -5
  integer(c_int32_t), parameter :: WS_E_FORMAT = -6
  integer(c_int32_t), parameter :: WS_E_RANGE = -7
  integer(c_int32_t), parameter :: WS_E_NONFINITE = -8
  integer(c_int32_t), parameter :: WS_E_SOLVER = -9
  integer(c_int32_t), parameter :: WS_E_CALLBACK = -10
  integer(c_int32_t), parameter :: WS_E_NOCONVERGE = -11
  integer(c_int32_t), parameter :: WS_E_OPTION = -12
  integer(c_int32_t), parameter :: WS_E_OUTSIDE = -13
  integer(c_int32_t), parameter :: WS_E_BELOW_GROUND = -14
  integer(c_int32_t), parameter :: WS_E_CHECKSUM = -15
  integer(c_int32_t), parameter :: WS_E_VERSION = -16

  ! ---- enumerations ----------------------------------------------------
  integer(c_int32_t), parameter :: WS_FEATURE_CVODE = 1, WS_FEATURE_NETCDF = 2
  integer(c_int32_t), parameter :: WS_FEATURE_AVX2_GRID = 3, &
                                   WS_FEATURE_AVX2_TURB = 4
  ! enum ws_unit (value in this unit -> SI)
  integer(c_int32_t), parameter :: WS_UNIT_FT = 1, WS_UNIT_FT_S = 2, &
      WS_UNIT_KT = 3, WS_UNIT_FPM = 4, WS_UNIT_LBF = 5, WS_UNIT_LB = 6, &
      WS_UNIT_SLUG = 7, WS_UNIT_SLUG_FT2 = 8, WS_UNIT_FT2 = 9, &
      WS_UNIT_SLUG_FT3 = 10, WS_UNIT_DEG = 11, WS_UNIT_LBF_FT = 12, &
      WS_UNIT_NMI = 13
  integer(c_int32_t), parameter :: WS_AXES_STABILITY = 0, WS_AXES_BODY = 1
  integer(c_int32_t), parameter :: WS_ENGINE_RATE = 0, WS_ENGINE_LEVEL = 1
  integer(c_int32_t), parameter :: WS_INTEG_RK4 = 0, WS_INTEG_CVODE = 1
  integer(c_int32_t), parameter :: WS_DERIV_EXACT = 0, WS_DERIV_BACKWARD = 1
  integer(c_int32_t), parameter :: WS_DENSITY_ISA = 0, WS_DENSITY_CONSTANT = 1
  ! enum ws_wind_rotation (ws_sim_config%wind_rotation)
  integer(c_int32_t), parameter :: WS_ROTATION_NONE = 0, &
      WS_ROTATION_HALF_CURL = 1, WS_ROTATION_SPANWISE = 2
  integer(c_int32_t), parameter :: WS_INTERP_TRILINEAR = 0, &
      WS_INTERP_TRICUBIC = 1
  integer(c_int32_t), parameter :: WS_OUTSIDE_ERROR = 0, &
      WS_OUTSIDE_CLAMP = 1, WS_OUTSIDE_AMBIENT = 2
  ! enum ws_turb_severity (W20 = 0 / 15 / 30 / 45 kt), ws_turb_form,
  ! ws_turb_clock
  integer(c_int32_t), parameter :: WS_TURB_NONE = 0, WS_TURB_LIGHT = 1, &
      WS_TURB_MODERATE = 2, WS_TURB_SEVERE = 3
  integer(c_int32_t), parameter :: WS_TURB_DRYDEN = 0, &
      WS_TURB_VON_KARMAN = 1
  integer(c_int32_t), parameter :: WS_TURB_CLOCK_TRACK = 0, &
      WS_TURB_CLOCK_TIME = 1

  ! ---- structs (same fields, types and order as the header) ------------
  type, bind(C) :: ws_error
    integer(c_int32_t) :: code
    character(kind=c_char) :: message(WS_ERRMSG_CAP)   ! NUL-terminated
  end type ws_error

  ! One wind query: W_E, its gradient and partial dW/dt, all F_E.
  type, bind(C) :: ws_wind_sample
    real(c_double) :: wind_ned_mps(3)    ! W_XE, W_YE, W_ZE (down +), m/s
    real(c_double) :: grad_ned_ps(9)     ! row-major dW_i/dX_j, 1/s
    real(c_double) :: dwdt_ned_mps2(3)   ! partial dW/dt, m/s^2
  end type ws_wind_sample

  type, bind(C) :: ws_grid_wind_opts
    integer(c_int32_t) :: struct_size    ! C uint32_t; ws_grid_wind_opts_init
    integer(c_int32_t) :: interp         ! WS_INTERP_*
    integer(c_int32_t) :: outside        ! WS_OUTSIDE_*
    integer(c_int32_t) :: time_clamp     ! 1 hold first/last snapshot
    real(c_double) :: ambient_ned_mps(3) ! F_E wind far outside, m/s
    real(c_double) :: blend_m            ! blend distance, m
    real(c_double) :: time_offset_s      ! grid time = t + offset, s
  end type ws_grid_wind_opts

  ! Stability derivatives (per rad; rates per non-dimensional rate).
  type, bind(C) :: ws_aero_coeffs
    real(c_double) :: CL0, CLa, CLa2, alpha_star_rad, CLadot, CLq, CLde, CLit
    real(c_double) :: CD0, CDa, CDa2, CDde
    real(c_double) :: CYb, CYp, CYr, CYbdot, CYda, CYdr
    real(c_double) :: Clb, Clp, Clr, Clbdot, Clda, Cldr
    real(c_double) :: Cm0, Cma, Cmadot, Cmq, Cmde, Cmit
    real(c_double) :: Cnb, Cnp, Cnr, Cnbdot, Cnda, Cndr
    integer(c_int32_t) :: moment_axes    ! WS_AXES_* for C_l and C_n
    integer(c_int32_t) :: reserved_
  end type ws_aero_coeffs

  type, bind(C) :: ws_aircraft
    character(kind=c_char) :: name(32)   ! NUL-terminated label
    real(c_double) :: mass_kg
    real(c_double) :: Ixx_kgm2, Iyy_kgm2, Izz_kgm2
    real(c_double) :: Izx_kgm2           ! I_ZX of Eq. 2.10
    real(c_double) :: wing_area_m2, span_m, chord_m
    real(c_double) :: thrust_z_m         ! body z of thrust line, + below cg
    real(c_double) :: thrust_incidence_rad
    real(c_double) :: thrust_min_N, thrust_max_N
    real(c_double) :: engine_tau_s       ! engine lag t_c, > 0
    integer(c_int32_t) :: engine_mode    ! WS_ENGINE_RATE | WS_ENGINE_LEVEL
    integer(c_int32_t) :: reserved_
    type(ws_aero_coeffs) :: aero
  end type ws_aircraft

  type, bind(C) :: ws_state
    real(c_double) :: time_s             ! s
    real(c_double) :: vel_air_body_mps(3)  ! u, v, w: V - W in F_B
    real(c_double) :: omega_body_radps(3)  ! p, q, r: inertial rates, F_B
    real(c_double) :: euler_rad(3)       ! phi, theta, psi (3-2-1)
    real(c_double) :: pos_ned_m(3)       ! X_E, Y_E, Z_E of the cg, F_E
    real(c_double) :: thrust_N           ! F_T, total thrust
    real(c_double) :: thrust_rate_Nps    ! dF_T/dt
  end type ws_state

  type, bind(C) :: ws_controls           ! held constant over one ws_step
    real(c_double) :: elevator_rad       ! + trailing edge down
    real(c_double) :: aileron_rad
    real(c_double) :: rudder_rad
    real(c_double) :: stabilizer_rad     ! i_T, + leading edge up
    real(c_double) :: thrust_cmd         ! N/s (ENGINE_RATE) or N (LEVEL)
  end type ws_controls

  type, bind(C) :: ws_air_data
    real(c_double) :: airspeed_mps, alpha_rad, beta_rad
    real(c_double) :: alpha_dot_radps, beta_dot_radps
    real(c_double) :: omega_rel_body_radps(3)   ! rates relative to the air
    real(c_double) :: omega_wind_body_radps(3)  ! L_BE (1/2) curl W (or spanwise)
    real(c_double) :: rho_kgpm3, qbar_Pa
    real(c_double) :: height_m                  ! -Z_E
    real(c_double) :: wind_body_mps(3)          ! W_B
    real(c_double) :: wind_dot_body_mps2(3)     ! total derivative, F_B
    type(ws_wind_sample) :: wind
  end type ws_air_data

  ! Host force model input: C pointers (c_f_pointer them to ws_state,
  ! ws_controls, ws_air_data, ws_aircraft).
  type, bind(C) :: ws_force_in
    real(c_double) :: t_s
    type(c_ptr) :: state, controls, air, aircraft
  end type ws_force_in

  ! Host force model output: total aero + propulsive, body axes, about cg.
  type, bind(C) :: ws_force_out
    real(c_double) :: force_body_N(3), moment_body_Nm(3)
    real(c_double) :: dforce_dalphadot(3), dmoment_dalphadot(3)
    real(c_double) :: dforce_dbetadot(3), dmoment_dbetadot(3)
  end type ws_force_out

  type, bind(C) :: ws_sim_config
    integer(c_int32_t) :: struct_size    ! C uint32_t; ws_sim_config_init
    integer(c_int32_t) :: integrator     ! WS_INTEG_*
    real(c_double) :: max_substep_s      ! RK4 substep bound
    real(c_double) :: cvode_rtol, cvode_atol
    integer(c_int32_t) :: deriv_mode     ! WS_DERIV_*
    integer(c_int32_t) :: wind_rotation  ! WS_ROTATION_*
    integer(c_int32_t) :: lateral_gradients
    integer(c_int32_t) :: gradient_terms
    real(c_double) :: lateral_track_rad
    real(c_double) :: gradient_scale
    integer(c_int32_t) :: density_mode   ! WS_DENSITY_*
    integer(c_int32_t) :: reserved_
    real(c_double) :: field_elevation_m  ! MSL elevation of the F_E origin
    real(c_double) :: density_kgpm3      ! for WS_DENSITY_CONSTANT
    real(c_double) :: gravity_mps2
  end type ws_sim_config

  ! What a constant-wind host must add to its own equations (Eq. 2.3-2.17).
  type, bind(C) :: ws_shear_terms
    real(c_double) :: wind_body_mps(3)         ! W_B
    real(c_double) :: wind_dot_body_mps2(3)    ! Wdot_B (Eq. 2.5)
    real(c_double) :: wind_dot_ned_mps2(3)     ! Wdot_E (Eq. 2.6)
    real(c_double) :: omega_wind_ned_radps(3)  ! (1/2) curl W, F_E
    real(c_double) :: omega_wind_body_radps(3) ! the same in F_B
    real(c_double) :: vel_inertial_ned_mps(3)  ! Xdot_E
    type(ws_wind_sample) :: wind
  end type ws_shear_terms

  ! ---- turbulence (header TURBULENCE SECTION) ---------------------------
  ! MIL-F-8785C intensities and scale lengths (ws_turb_mil_low_altitude,
  ! ws_turb_mil_scales_at).
  type, bind(C) :: ws_turb_mil_scales
    real(c_double) :: sigma_mps(3)       ! sigma_u, sigma_v, sigma_w, m/s
    real(c_double) :: scale_m(3)         ! L_u, L_v, L_w (8785C), m
  end type ws_turb_mil_scales

  ! Time-domain (along-track) MIL-F-8785C turbulence; gusts in path axes
  ! (x_P along the track heading, y_P right, z_P down).
  type, bind(C) :: ws_turb_params
    integer(c_int32_t) :: struct_size    ! C uint32_t; ws_turb_params_init
    integer(c_int32_t) :: form           ! WS_TURB_DRYDEN | _VON_KARMAN
    integer(c_int32_t) :: clock          ! WS_TURB_CLOCK_*
    integer(c_int32_t) :: use_custom     ! 1: sigma_mps/scale_m are used
    integer(c_int64_t) :: seed           ! C uint64_t; same seed, same field
    real(c_double) :: height_m           ! reference height AGL, m
    real(c_double) :: w20_mps            ! ws_turb_w20_mps(); 0: none
    real(c_double) :: sigma_mps(3)       ! custom sigma_u, _v, _w >= 0
    real(c_double) :: scale_m(3)         ! custom L_u, L_v, L_w > 0
    real(c_double) :: intensity_scale    ! multiplies every sigma; 0: zero
    real(c_double) :: span_m             ! wing span b > 0
    real(c_double) :: track_heading_rad  ! heading of x_P, north to east
    real(c_double) :: track_origin_ned_m(3)  ! F_E point where xi = 0
    real(c_double) :: advect_ned_mps(3)  ! F_E velocity carrying the field
    real(c_double) :: airspeed_mps       ! xi rate of the TIME clock, > 0
    real(c_double) :: t0_s               ! time origin, s
    real(c_double) :: period_m           ! realisation period along xi
    real(c_double) :: spacing_m          ! node spacing; 0 = automatic
  end type ws_turb_params

  ! What a MIL turbulence wind was built with (ws_turb_get_info).
  type, bind(C) :: ws_turb_info
    real(c_double) :: sigma_mps(3)       ! after intensity_scale
    real(c_double) :: scale_m(3)
    real(c_double) :: sigma_p_radps
    real(c_double) :: sigma_q_radps
    real(c_double) :: sigma_r_radps
    real(c_double) :: spacing_m
    real(c_double) :: period_m
    integer(c_int32_t) :: n_nodes
    integer(c_int32_t) :: reserved_
    real(c_double) :: band_gain(4)       ! u, v, w, p
  end type ws_turb_info

  ! Spatial (frozen, isotropic, divergence-free von Karman) field, F_E.
  type, bind(C) :: ws_turb_field_params
    integer(c_int32_t) :: struct_size    ! C uint32_t; _field_params_init
    integer(c_int32_t) :: n_modes        ! 1 .. 65536 (128)
    integer(c_int64_t) :: seed           ! C uint64_t
    real(c_double) :: sigma_mps          ! rms of each component >= 0
    real(c_double) :: scale_m            ! L, longitudinal integral scale
    real(c_double) :: wavelength_min_m
    real(c_double) :: wavelength_max_m   ! > wavelength_min_m (0 = 20 L)
    real(c_double) :: advect_ned_mps(3)  ! F_E velocity carrying the field
    real(c_double) :: t0_s
  end type ws_turb_field_params

  type, bind(C) :: ws_turb_field_info
    real(c_double) :: sigma_mps, scale_m
    real(c_double) :: k_min_radpm, k_max_radpm
    integer(c_int32_t) :: n_modes
    integer(c_int32_t) :: reserved_
    real(c_double) :: spectrum_gain      ! 1 / the band's share of E(k)
    real(c_double) :: grad_rms_ps        ! gradient rms of this realisation
  end type ws_turb_field_info

  ! ---- callbacks -------------------------------------------------------
  abstract interface
    ! Host wind (ws_wind_fn): fill out completely, return 0 (non-zero is
    ! WS_E_CALLBACK).  pos_ned_m is F_E.
    function ws_wind_fn(user_data, t_s, pos_ned_m, out) result(rc) bind(C)
      import :: c_ptr, c_double, c_int, ws_wind_sample
      type(c_ptr), value :: user_data
      real(c_double), value :: t_s
      real(c_double), intent(in) :: pos_ned_m(3)
      type(ws_wind_sample), intent(out) :: out
      integer(c_int) :: rc
    end function ws_wind_fn
    ! Host force model (ws_force_fn): a pure function of fin; return 0.
    function ws_force_fn(user_data, in, out) result(rc) bind(C)
      import :: c_ptr, c_int, ws_force_in, ws_force_out
      type(c_ptr), value :: user_data
      type(ws_force_in), intent(in) :: in
      type(ws_force_out), intent(out) :: out
      integer(c_int) :: rc
    end function ws_force_fn
  end interface

  ! ---- the C functions (outputs the C side leaves untouched on error are
  !      intent(inout)) ---------------------------------------------------
  interface
    function ws_version_number() result(v) bind(C, name="ws_version_number")
      import :: c_int32_t
      integer(c_int32_t) :: v
    end function
    function ws_version_string() result(p) bind(C, name="ws_version_string")
      import :: c_ptr
      type(c_ptr) :: p                   ! static C string; ws_version_f()
    end function
    function ws_strerror(code) result(p) bind(C, name="ws_strerror")
      import :: c_ptr, c_int32_t
      integer(c_int32_t), value :: code
      type(c_ptr) :: p                   ! static C string; ws_strerror_f()
    end function
    function ws_has_feature(feature) result(v) bind(C, name="ws_has_feature")
      import :: c_int32_t
      integer(c_int32_t), value :: feature
      integer(c_int32_t) :: v
    end function
    function ws_to_si(value, unit) result(v) bind(C, name="ws_to_si")
      import :: c_double, c_int32_t
      real(c_double), value :: value
      integer(c_int32_t), value :: unit
      real(c_double) :: v
    end function
    function ws_from_si(value_si, unit) result(v) bind(C, name="ws_from_si")
      import :: c_double, c_int32_t
      real(c_double), value :: value_si
      integer(c_int32_t), value :: unit
      real(c_double) :: v
    end function

    ! -- winds (borrowed by the sims that use them: free them after) --
    function ws_wind_create_constant(wind_ned_mps, out, err) result(rc) &
        bind(C, name="ws_wind_create_constant")
      import :: c_double, c_ptr, c_int32_t, ws_error
      real(c_double), intent(in) :: wind_ned_mps(3)     ! F_E, m/s
      type(c_ptr), intent(out) :: out
      type(ws_error), intent(inout) :: err
      integer(c_int32_t) :: rc
    end function
    ! fn = c_funloc(f) of a bind(C) function with the ws_wind_fn
    ! interface; ws_wind_create_callback_f checks that interface.
    function ws_wind_create_callback(fn, user_data, out, err) result(rc) &
        bind(C, name="ws_wind_create_callback")
      import :: c_funptr, c_ptr, c_int32_t, ws_error
      type(c_funptr), value :: fn
      type(c_ptr), value :: user_data    ! borrowed
      type(c_ptr), intent(out) :: out
      type(ws_error), intent(inout) :: err
      integer(c_int32_t) :: rc
    end function
    ! Sum of n fields; parts(1:n) are borrowed and must outlive the sum.
    function ws_wind_create_sum(parts, n, out, err) result(rc) &
        bind(C, name="ws_wind_create_sum")
      import :: c_ptr, c_int32_t, ws_error
      type(c_ptr), intent(in) :: parts(*)
      integer(c_int32_t), value :: n
      type(c_ptr), intent(out) :: out
      type(ws_error), intent(inout) :: err
      integer(c_int32_t) :: rc
    end function
    function ws_wind_sample_at(wind, t_s, pos_ned_m, out) result(rc) &
        bind(C, name="ws_wind_sample_at")
      import :: c_ptr, c_double, c_int32_t, ws_wind_sample
      type(c_ptr), value :: wind
      real(c_double), value :: t_s
      real(c_double), intent(in) :: pos_ned_m(3)        ! F_E
      type(ws_wind_sample), intent(inout) :: out
      integer(c_int32_t) :: rc
    end function
    ! base at t + dt_s; base is borrowed and must outlive the result.
    function ws_wind_create_time_shift(base, dt_s, out, err) result(rc) &
        bind(C, name="ws_wind_create_time_shift")
      import :: c_ptr, c_double, c_int32_t, ws_error
      type(c_ptr), value :: base
      real(c_double), value :: dt_s
      type(c_ptr), intent(out) :: out
      type(ws_error), intent(inout) :: err
      integer(c_int32_t) :: rc
    end function
    ! The mean field: the same without its turbulence parts (through sums
    ! and time shifts).  The wind to trim in.
    function ws_wind_sample_mean_at(wind, t_s, pos_ned_m, out) result(rc) &
        bind(C, name="ws_wind_sample_mean_at")
      import :: c_ptr, c_double, c_int32_t, ws_wind_sample
      type(c_ptr), value :: wind
      real(c_double), value :: t_s
      real(c_double), intent(in) :: pos_ned_m(3)        ! F_E
      type(ws_wind_sample), intent(inout) :: out
      integer(c_int32_t) :: rc
    end function
    function ws_wind_kind(wind) result(p) bind(C, name="ws_wind_kind")
      import :: c_ptr
      type(c_ptr), value :: wind
      type(c_ptr) :: p                   ! static C string; ws_wind_kind_f()
    end function
    subroutine ws_wind_free(wind) bind(C, name="ws_wind_free")
      import :: c_ptr
      type(c_ptr), value :: wind                        ! null: no-op
    end subroutine

    ! -- gridded winds (grid data are site ENU, w up; the wind is F_E) --
    function ws_grid_load(path, out, err) result(rc) &
        bind(C, name="ws_grid_load")
      import :: c_char, c_ptr, c_int32_t, ws_error
      character(kind=c_char), intent(in) :: path(*)     ! ws_c_string(path)
      type(c_ptr), intent(out) :: out
      type(ws_error), intent(inout) :: err
      integer(c_int32_t) :: rc
    end function
    subroutine ws_grid_free(g) bind(C, name="ws_grid_free")
      import :: c_ptr
      type(c_ptr), value :: g
    end subroutine
    subroutine ws_grid_wind_opts_init(o) bind(C, name="ws_grid_wind_opts_init")
      import :: ws_grid_wind_opts
      type(ws_grid_wind_opts), intent(out) :: o
    end subroutine
    ! g is borrowed: it must outlive the wind.
    function ws_wind_create_grid(g, opts, out, err) result(rc) &
        bind(C, name="ws_wind_create_grid")
      import :: c_ptr, c_int32_t, ws_grid_wind_opts, ws_error
      type(c_ptr), value :: g
      type(ws_grid_wind_opts), intent(in) :: opts
      type(c_ptr), intent(out) :: out
      type(ws_error), intent(inout) :: err
      integer(c_int32_t) :: rc
    end function

    ! -- aircraft --
    subroutine ws_aircraft_generic(ac) bind(C, name="ws_aircraft_generic")
      import :: ws_aircraft
      type(ws_aircraft), intent(out) :: ac
    end subroutine
    function ws_aircraft_check(ac, err) result(rc) &
        bind(C, name="ws_aircraft_check")
      import :: c_int32_t, ws_aircraft, ws_error
      type(ws_aircraft), intent(in) :: ac
      type(ws_error), intent(inout) :: err
      integer(c_int32_t) :: rc
    end function
    ! "PA", "PA-TO", "EJ", "STOL": pass ws_c_string("PA").
    function ws_aircraft_builtin(name, out, err) result(rc) &
        bind(C, name="ws_aircraft_builtin")
      import :: c_char, c_int32_t, ws_aircraft, ws_error
      character(kind=c_char), intent(in) :: name(*)
      type(ws_aircraft), intent(inout) :: out
      type(ws_error), intent(inout) :: err
      integer(c_int32_t) :: rc
    end function
    function ws_aircraft_load(path, out, err) result(rc) &
        bind(C, name="ws_aircraft_load")
      import :: c_char, c_int32_t, ws_aircraft, ws_error
      character(kind=c_char), intent(in) :: path(*)
      type(ws_aircraft), intent(inout) :: out
      type(ws_error), intent(inout) :: err
      integer(c_int32_t) :: rc
    end function
    ! The same from memory: len characters of text (no NUL needed).
    function ws_aircraft_parse(text, len, out, err) result(rc) &
        bind(C, name="ws_aircraft_parse")
      import :: c_char, c_size_t, c_int32_t, ws_aircraft, ws_error
      character(kind=c_char), intent(in) :: text(*)
      integer(c_size_t), value :: len
      type(ws_aircraft), intent(inout) :: out
      type(ws_error), intent(inout) :: err
      integer(c_int32_t) :: rc
    end function
    ! The file text of ac (SI, 17 digits: it loads back bit for bit).
    ! buf = c_loc of a target character(kind=c_char) array of cap
    ! elements, or c_null_ptr for a size query; len_out = the length
    ! without the NUL.  ws_aircraft_format_f does both calls.
    function ws_aircraft_format(ac, buf, cap, len_out, err) result(rc) &
        bind(C, name="ws_aircraft_format")
      import :: c_ptr, c_size_t, c_int32_t, ws_aircraft, ws_error
      type(ws_aircraft), intent(in) :: ac
      type(c_ptr), value :: buf
      integer(c_size_t), value :: cap
      integer(c_size_t), intent(inout) :: len_out
      type(ws_error), intent(inout) :: err
      integer(c_int32_t) :: rc
    end function
    ! Writes path atomically ("<path>.tmp", then renamed).
    function ws_aircraft_save(ac, path, err) result(rc) &
        bind(C, name="ws_aircraft_save")
      import :: c_char, c_int32_t, ws_aircraft, ws_error
      type(ws_aircraft), intent(in) :: ac
      character(kind=c_char), intent(in) :: path(*)     ! ws_c_string(path)
      type(ws_error), intent(inout) :: err
      integer(c_int32_t) :: rc
    end function

    ! -- configuration and the simulation handle --
    subroutine ws_sim_config_init(cfg) bind(C, name="ws_sim_config_init")
      import :: ws_sim_config
      type(ws_sim_config), intent(out) :: cfg   ! RK4, Case A, ISA
    end subroutine
    ! model_case 'A'..'E' (Table 5.3) on top of the current fields.
    function ws_sim_config_case(cfg, model_case) result(rc) &
        bind(C, name="ws_sim_config_case")
      import :: c_char, c_int32_t, ws_sim_config
      type(ws_sim_config), intent(inout) :: cfg
      character(kind=c_char), value :: model_case
      integer(c_int32_t) :: rc
    end function
    ! cfg and aircraft are copied; wind is borrowed (c_null_ptr: still air).
    function ws_sim_create(cfg, aircraft, wind, out, err) result(rc) &
        bind(C, name="ws_sim_create")
      import :: c_ptr, c_int32_t, ws_sim_config, ws_aircraft, ws_error
      type(ws_sim_config), intent(in) :: cfg
      type(ws_aircraft), intent(in) :: aircraft
      type(c_ptr), value :: wind
      type(c_ptr), intent(out) :: out
      type(ws_error), intent(inout) :: err
      integer(c_int32_t) :: rc
    end function
    subroutine ws_sim_free(sim) bind(C, name="ws_sim_free")
      import :: c_ptr
      type(c_ptr), value :: sim
    end subroutine
    ! fn = c_funloc(f), f with the ws_force_fn interface; c_null_funptr
    ! restores the built-in model.
    function ws_sim_set_force_model(sim, fn, user_data) result(rc) &
        bind(C, name="ws_sim_set_force_model")
      import :: c_ptr, c_funptr, c_int32_t
      type(c_ptr), value :: sim
      type(c_funptr), value :: fn
      type(c_ptr), value :: user_data
      integer(c_int32_t) :: rc
    end function
    function ws_sim_set_wind(sim, wind) result(rc) &
        bind(C, name="ws_sim_set_wind")
      import :: c_ptr, c_int32_t
      type(c_ptr), value :: sim, wind
      integer(c_int32_t) :: rc
    end function
    function ws_sim_set_state(sim, x) result(rc) &
        bind(C, name="ws_sim_set_state")
      import :: c_ptr, c_int32_t, ws_state
      type(c_ptr), value :: sim
      type(ws_state), intent(in) :: x
      integer(c_int32_t) :: rc
    end function
    function ws_sim_get_state(sim, out) result(rc) &
        bind(C, name="ws_sim_get_state")
      import :: c_ptr, c_int32_t, ws_state
      type(c_ptr), value :: sim
      type(ws_state), intent(inout) :: out
      integer(c_int32_t) :: rc
    end function
    ! One host frame of dt_s > 0 with the controls held.  WS_OK,
    ! WS_EVENT_GROUND, or an error (the state is then unchanged).
    function ws_step(sim, dt_s, u) result(rc) bind(C, name="ws_step")
      import :: c_ptr, c_double, c_int32_t, ws_controls
      type(c_ptr), value :: sim
      real(c_double), value :: dt_s
      type(ws_controls), intent(in) :: u
      integer(c_int32_t) :: rc
    end function
    function ws_sim_air_data(sim, u, out) result(rc) &
        bind(C, name="ws_sim_air_data")
      import :: c_ptr, c_int32_t, ws_controls, ws_air_data
      type(c_ptr), value :: sim
      type(ws_controls), intent(in) :: u
      type(ws_air_data), intent(inout) :: out
      integer(c_int32_t) :: rc
    end function
    ! d(state)/dt at (x, u), for a host integrator; out_xdot%time_s = 1.
    function ws_derivatives(sim, x, u, out_xdot, out_air) result(rc) &
        bind(C, name="ws_derivatives")
      import :: c_ptr, c_int32_t, ws_state, ws_controls, ws_air_data
      type(c_ptr), value :: sim
      type(ws_state), intent(in) :: x
      type(ws_controls), intent(in) :: u
      type(ws_state), intent(inout) :: out_xdot
      type(ws_air_data), intent(inout) :: out_air
      integer(c_int32_t) :: rc
    end function
    function ws_sim_errmsg(sim) result(p) bind(C, name="ws_sim_errmsg")
      import :: c_ptr
      type(c_ptr), value :: sim
      type(c_ptr) :: p                   ! ws_sim_errmsg_f() converts
    end function
    function ws_force_builtin(user_data, in, out) result(rc) &
        bind(C, name="ws_force_builtin")
      import :: c_ptr, c_int, ws_force_in, ws_force_out
      type(c_ptr), value :: user_data
      type(ws_force_in), intent(in) :: in
      type(ws_force_out), intent(inout) :: out
      integer(c_int) :: rc
    end function

    ! -- wind-shear terms only, for hosts that keep their own equations
    !    (pass a ws_sim_config_init'ed cfg for the C NULL = Case A) --
    function ws_shear_terms_at(wind, cfg, t_s, pos_ned_m, vel_air_body_mps, &
        euler_rad, omega_body_radps, out) result(rc) &
        bind(C, name="ws_shear_terms_at")
      import :: c_ptr, c_double, c_int32_t, ws_sim_config, ws_shear_terms
      type(c_ptr), value :: wind
      type(ws_sim_config), intent(in) :: cfg
      real(c_double), value :: t_s
      real(c_double), intent(in) :: pos_ned_m(3)          ! F_E
      real(c_double), intent(in) :: vel_air_body_mps(3)   ! F_B
      real(c_double), intent(in) :: euler_rad(3)
      real(c_double), intent(in) :: omega_body_radps(3)   ! F_B
      type(ws_shear_terms), intent(inout) :: out
      integer(c_int32_t) :: rc
    end function
    subroutine ws_dcm_body_from_ned(euler_rad, out) &
        bind(C, name="ws_dcm_body_from_ned")
      import :: c_double
      real(c_double), intent(in) :: euler_rad(3)
      real(c_double), intent(out) :: out(9)    ! row-major L_BE
    end subroutine

    ! -- turbulence: ordinary winds, pure functions of (t, position) and
    !    the seed; add one to a field with ws_wind_create_sum --
    ! W20 for a WS_TURB_* severity, m/s (0 for NONE, NaN if unknown).
    function ws_turb_w20_mps(severity) result(v) &
        bind(C, name="ws_turb_w20_mps")
      import :: c_int32_t, c_double
      integer(c_int32_t), value :: severity
      real(c_double) :: v
    end function
    ! h <= 1000 ft (304.8 m); WS_E_RANGE above or below 0.
    function ws_turb_mil_low_altitude(height_m, w20_mps, out) result(rc) &
        bind(C, name="ws_turb_mil_low_altitude")
      import :: c_double, c_int32_t, ws_turb_mil_scales
      real(c_double), value :: height_m, w20_mps
      type(ws_turb_mil_scales), intent(inout) :: out
      integer(c_int32_t) :: rc
    end function
    ! 0 .. 80000 ft, by severity and form (WS_TURB_DRYDEN | _VON_KARMAN).
    function ws_turb_mil_scales_at(height_m, severity, form, out) result(rc) &
        bind(C, name="ws_turb_mil_scales_at")
      import :: c_double, c_int32_t, ws_turb_mil_scales
      real(c_double), value :: height_m
      integer(c_int32_t), value :: severity, form
      type(ws_turb_mil_scales), intent(inout) :: out
      integer(c_int32_t) :: rc
    end function
    subroutine ws_turb_params_init(p) bind(C, name="ws_turb_params_init")
      import :: ws_turb_params
      type(ws_turb_params), intent(out) :: p  ! Dryden, TRACK, seed 1, ...
    end subroutine
    function ws_wind_create_turb_mil(p, out, err) result(rc) &
        bind(C, name="ws_wind_create_turb_mil")
      import :: c_ptr, c_int32_t, ws_turb_params, ws_error
      type(ws_turb_params), intent(in) :: p
      type(c_ptr), intent(out) :: out
      type(ws_error), intent(inout) :: err
      integer(c_int32_t) :: rc
    end function
    ! WS_E_INVALID if wind is not a MIL turbulence wind.
    function ws_turb_get_info(wind, out) result(rc) &
        bind(C, name="ws_turb_get_info")
      import :: c_ptr, c_int32_t, ws_turb_info
      type(c_ptr), value :: wind
      type(ws_turb_info), intent(inout) :: out
      integer(c_int32_t) :: rc
    end function
    ! out_gusts = u_g, v_g, w_g (m/s), p_g, q_g, r_g (rad/s), path axes.
    function ws_turb_gusts_at(wind, t_s, pos_ned_m, out_gusts) result(rc) &
        bind(C, name="ws_turb_gusts_at")
      import :: c_ptr, c_double, c_int32_t
      type(c_ptr), value :: wind
      real(c_double), value :: t_s
      real(c_double), intent(in) :: pos_ned_m(3)        ! F_E
      real(c_double), intent(inout) :: out_gusts(6)
      integer(c_int32_t) :: rc
    end function
    subroutine ws_turb_field_params_init(p) &
        bind(C, name="ws_turb_field_params_init")
      import :: ws_turb_field_params
      type(ws_turb_field_params), intent(out) :: p
    end subroutine
    ! sigma_mps and scale_m from MIL-F-8785C (von Karman) at height_m;
    ! p is unchanged on error.
    function ws_turb_field_preset(p, severity, height_m) result(rc) &
        bind(C, name="ws_turb_field_preset")
      import :: c_double, c_int32_t, ws_turb_field_params
      type(ws_turb_field_params), intent(inout) :: p
      integer(c_int32_t), value :: severity
      real(c_double), value :: height_m
      integer(c_int32_t) :: rc
    end function
    function ws_wind_create_turb_field(p, out, err) result(rc) &
        bind(C, name="ws_wind_create_turb_field")
      import :: c_ptr, c_int32_t, ws_turb_field_params, ws_error
      type(ws_turb_field_params), intent(in) :: p
      type(c_ptr), intent(out) :: out
      type(ws_error), intent(inout) :: err
      integer(c_int32_t) :: rc
    end function
    ! WS_E_INVALID if wind is not a spatial turbulence field.
    function ws_turb_field_get_info(wind, out) result(rc) &
        bind(C, name="ws_turb_field_get_info")
      import :: c_ptr, c_int32_t, ws_turb_field_info
      type(c_ptr), value :: wind
      type(ws_turb_field_info), intent(inout) :: out
      integer(c_int32_t) :: rc
    end function
  end interface

  interface
    function c_strlen(s) result(n) bind(C, name="strlen")
      import :: c_ptr, c_size_t
      type(c_ptr), value :: s
      integer(c_size_t) :: n
    end function
  end interface

contains

  ! Fortran string -> NUL-terminated C string (trailing blanks dropped).
  function ws_c_string(s) result(cs)
    character(len=*), intent(in) :: s
    character(kind=c_char, len=len_trim(s) + 1) :: cs
    cs = trim(s) // c_null_char
  end function ws_c_string

  ! C string (const char *) -> Fortran string ("" for a null pointer).
  function ws_f_string(p) result(s)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: s
    character(kind=c_char), pointer :: a(:)
    integer :: i, n
    if (.not. c_associated(p)) then
      s = ""
      return
    end if
    n = int(c_strlen(p))
    call c_f_pointer(p, a, [n])
    allocate(character(len=n) :: s)
    do i = 1, n
      s(i:i) = a(i)
    end do
  end function ws_f_string

  ! The message of a ws_error as a Fortran string.
  function ws_error_message(err) result(s)
    type(ws_error), intent(in) :: err
    character(len=:), allocatable :: s
    integer :: i, n
    n = 0
    do i = 1, WS_ERRMSG_CAP
      if (err%message(i) == c_null_char) exit
      n = i
    end do
    allocate(character(len=n) :: s)
    do i = 1, n
      s(i:i) = err%message(i)
    end do
  end function ws_error_message

  function ws_strerror_f(code) result(s)
    integer(c_int32_t), intent(in) :: code
    character(len=:), allocatable :: s
    s = ws_f_string(ws_strerror(code))
  end function ws_strerror_f

  function ws_sim_errmsg_f(sim) result(s)
    type(c_ptr), intent(in) :: sim
    character(len=:), allocatable :: s
    s = ws_f_string(ws_sim_errmsg(sim))
  end function ws_sim_errmsg_f

  function ws_version_f() result(s)
    character(len=:), allocatable :: s
    s = ws_f_string(ws_version_string())
  end function ws_version_f

  function ws_wind_kind_f(wind) result(s)
    type(c_ptr), intent(in) :: wind
    character(len=:), allocatable :: s
    s = ws_f_string(ws_wind_kind(wind))
  end function ws_wind_kind_f

  ! ws_aircraft_format into a Fortran string: a size query, then the
  ! text.  On error text is "" and err has the message.
  function ws_aircraft_format_f(ac, text, err) result(rc)
    type(ws_aircraft), intent(in) :: ac
    character(len=:), allocatable, intent(out) :: text
    type(ws_error), intent(inout) :: err
    integer(c_int32_t) :: rc
    character(kind=c_char), allocatable, target :: buf(:)
    integer(c_size_t) :: n
    integer :: i
    n = 0
    text = ""
    rc = ws_aircraft_format(ac, c_null_ptr, 0_c_size_t, n, err)
    if (rc /= WS_OK) return
    allocate(buf(n + 1))
    rc = ws_aircraft_format(ac, c_loc(buf(1)), n + 1, n, err)
    if (rc /= WS_OK) return
    deallocate(text)
    allocate(character(len=n) :: text)
    do i = 1, int(n)
      text(i:i) = buf(i)
    end do
  end function ws_aircraft_format_f

  ! ---- checked forms ----------------------------------------------------
  ! The raw interfaces are the C prototypes: a path must end in
  ! c_null_char, an array must have the C size.  These take a Fortran
  ! character(*) (trailing blanks dropped, as ws_c_string does) and
  ! assumed-shape arrays, and refuse what the C call would misread: a
  ! name with a NUL inside (C would stop there: another name) or an
  ! array of the wrong size, with WS_E_INVALID / WS_E_RANGE and a message
  ! in err.  (A blank-padded character(len=300) path passed to the raw
  ! ws_grid_load has no NUL: C reads past its end.)
  function ws_grid_load_f(path, grid, err) result(rc)
    character(len=*), intent(in) :: path
    type(c_ptr), intent(out) :: grid
    type(ws_error), intent(inout) :: err
    integer(c_int32_t) :: rc
    grid = c_null_ptr
    rc = no_nul_inside(path, "path", err)
    if (rc == WS_OK) rc = ws_grid_load(ws_c_string(path), grid, err)
  end function ws_grid_load_f

  function ws_aircraft_builtin_f(name, ac, err) result(rc)
    character(len=*), intent(in) :: name
    type(ws_aircraft), intent(inout) :: ac
    type(ws_error), intent(inout) :: err
    integer(c_int32_t) :: rc
    rc = no_nul_inside(name, "aircraft name", err)
    if (rc == WS_OK) rc = ws_aircraft_builtin(ws_c_string(name), ac, err)
  end function ws_aircraft_builtin_f

  function ws_aircraft_load_f(path, ac, err) result(rc)
    character(len=*), intent(in) :: path
    type(ws_aircraft), intent(inout) :: ac
    type(ws_error), intent(inout) :: err
    integer(c_int32_t) :: rc
    rc = no_nul_inside(path, "path", err)
    if (rc == WS_OK) rc = ws_aircraft_load(ws_c_string(path), ac, err)
  end function ws_aircraft_load_f

  function ws_aircraft_save_f(ac, path, err) result(rc)
    type(ws_aircraft), intent(in) :: ac
    character(len=*), intent(in) :: path
    type(ws_error), intent(inout) :: err
    integer(c_int32_t) :: rc
    rc = no_nul_inside(path, "path", err)
    if (rc == WS_OK) rc = ws_aircraft_save(ac, ws_c_string(path), err)
  end function ws_aircraft_save_f

  ! The whole of text, by its Fortran length (no NUL needed).
  function ws_aircraft_parse_f(text, ac, err) result(rc)
    character(len=*), intent(in) :: text
    type(ws_aircraft), intent(inout) :: ac
    type(ws_error), intent(inout) :: err
    integer(c_int32_t) :: rc
    rc = ws_aircraft_parse(text, int(len(text), c_size_t), ac, err)
  end function ws_aircraft_parse_f

  function ws_wind_create_constant_f(wind_ned_mps, wind, err) result(rc)
    real(c_double), intent(in) :: wind_ned_mps(:)    ! F_E, m/s, size 3
    type(c_ptr), intent(out) :: wind
    type(ws_error), intent(inout) :: err
    integer(c_int32_t) :: rc
    real(c_double) :: w(3)
    wind = c_null_ptr
    if (size(wind_ned_mps) /= 3) then
      rc = set_error(err, WS_E_RANGE, "wind_ned_mps needs 3 numbers")
      return
    end if
    w = wind_ned_mps
    rc = ws_wind_create_constant(w, wind, err)
  end function ws_wind_create_constant_f

  function no_nul_inside(s, what, err) result(rc)
    character(len=*), intent(in) :: s, what
    type(ws_error), intent(inout) :: err
    integer(c_int32_t) :: rc
    rc = WS_OK
    if (index(s, c_null_char) > 0) &
      rc = set_error(err, WS_E_INVALID, what // " contains a NUL character")
  end function no_nul_inside

  function set_error(err, code, msg) result(rc)
    type(ws_error), intent(inout) :: err
    integer(c_int32_t), intent(in) :: code
    character(len=*), intent(in) :: msg
    integer(c_int32_t) :: rc
    integer :: i, n
    n = min(len(msg), WS_ERRMSG_CAP - 1)
    err%code = code
    do i = 1, n
      err%message(i) = msg(i:i)
    end do
    err%message(n + 1) = c_null_char
    rc = code
  end function set_error

  ! ws_wind_create_callback with the callback's interface checked.
  function ws_wind_create_callback_f(fn, user_data, out, err) result(rc)
    procedure(ws_wind_fn) :: fn
    type(c_ptr), intent(in) :: user_data
    type(c_ptr), intent(out) :: out
    type(ws_error), intent(inout) :: err
    integer(c_int32_t) :: rc
    rc = ws_wind_create_callback(c_funloc(fn), user_data, out, err)
  end function ws_wind_create_callback_f

  ! ws_sim_set_force_model with the callback's interface checked.
  function ws_sim_set_force_model_f(sim, fn, user_data) result(rc)
    type(c_ptr), intent(in) :: sim
    procedure(ws_force_fn) :: fn
    type(c_ptr), intent(in) :: user_data
    integer(c_int32_t) :: rc
    rc = ws_sim_set_force_model(sim, c_funloc(fn), user_data)
  end function ws_sim_set_force_model_f

end module windshear
