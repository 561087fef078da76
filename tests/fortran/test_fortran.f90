! test_fortran.f90 -- the Fortran interface (bindings/fortran/windshear.f90)
! against the C library.  Run by `make test-fortran` from the repository
! root; exits non-zero on any failure.
!   layout     sizeof and every field offset of each mirrored struct equal
!              the C compiler's (tests/fortran/layout.c); struct_size from
!              the *_init calls equals c_sizeof; late fields cross the
!              language boundary both ways.
!   behaviour  60 s of RK4 flight of the generic aircraft: in a constant
!              wind the air-relative state is that of still air and the
!              ground track is shifted by W t; a Fortran wind callback
!              flies the same trajectory as ws_wind_create_constant, bit
!              for bit.  ws_derivatives, ws_shear_terms_at, a grid wind,
!              aircraft data.
!   turbulence the same seed gives the same samples as the C calls, bit
!              for bit; zero intensity flies bit-identical to no
!              turbulence; sums of constants; ws_wind_sample_mean_at of a
!              sum with turbulence is the mean field; MIL scales, gusts.
!   aircraft   ws_aircraft_format text parses back to the same doubles;
!              ws_aircraft_save loads back; size query, small buffer.
!   errors     a NaN state, an unknown aircraft, a missing file, bad
!              turbulence parameters and an unwritable aircraft name: the
!              code and the library's message as Fortran strings (the bad
!              calls are also made from C and must give the same).
! Arguments: the data directory (data) and a scratch directory for the
! files written (build/fortran).
module test_support
  use, intrinsic :: iso_c_binding
  use windshear
  implicit none
  integer :: nfail = 0, ncheck = 0

  interface
    function wsft_layout(which, out, cap) result(n) bind(C, name="wsft_layout")
      import :: c_int32_t, c_int64_t
      integer(c_int32_t), value :: which, cap
      integer(c_int64_t), intent(out) :: out(*)
      integer(c_int32_t) :: n
    end function
    subroutine wsft_probe(ac, cfg, x, out) bind(C, name="wsft_probe")
      import :: c_double, ws_aircraft, ws_sim_config, ws_state
      type(ws_aircraft), intent(in) :: ac
      type(ws_sim_config), intent(in) :: cfg
      type(ws_state), intent(in) :: x
      real(c_double), intent(out) :: out(6)
    end subroutine
    subroutine wsft_fill(air, sh, err) bind(C, name="wsft_fill")
      import :: ws_air_data, ws_shear_terms, ws_error
      type(ws_air_data), intent(out) :: air
      type(ws_shear_terms), intent(out) :: sh
      type(ws_error), intent(out) :: err
    end subroutine
    subroutine wsft_probe_turb(p, f, out) bind(C, name="wsft_probe_turb")
      import :: c_double, ws_turb_params, ws_turb_field_params
      type(ws_turb_params), intent(in) :: p
      type(ws_turb_field_params), intent(in) :: f
      real(c_double), intent(out) :: out(4)
    end subroutine
    subroutine wsft_fill_turb(sc, ti, fi) bind(C, name="wsft_fill_turb")
      import :: ws_turb_mil_scales, ws_turb_info, ws_turb_field_info
      type(ws_turb_mil_scales), intent(out) :: sc
      type(ws_turb_info), intent(out) :: ti
      type(ws_turb_field_info), intent(out) :: fi
    end subroutine
    ! kind 1: MIL, 2: spatial field, built in C (tests/fortran/layout.c)
    function wsft_turb_samples(kind, seed, n, t_s, pos_ned_m, out) &
        result(rc) bind(C, name="wsft_turb_samples")
      import :: c_int32_t, c_int64_t, c_double, ws_wind_sample
      integer(c_int32_t), value :: kind, n
      integer(c_int64_t), value :: seed
      real(c_double), intent(in) :: t_s(*), pos_ned_m(*)
      type(ws_wind_sample), intent(inout) :: out(*)
      integer(c_int32_t) :: rc
    end function
    function wsft_bad_call(which, err) result(rc) &
        bind(C, name="wsft_bad_call")
      import :: c_int32_t, ws_error
      integer(c_int32_t), value :: which
      type(ws_error), intent(inout) :: err
      integer(c_int32_t) :: rc
    end function
  end interface

contains

  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    ncheck = ncheck + 1
    if (.not. ok) then
      nfail = nfail + 1
      write(*, '(a,a)') "FAIL: ", what
    end if
  end subroutine check

  ! Host wind: the constant vector user_data points to (real(c_double)(3)).
  function const_wind(user_data, t_s, pos_ned_m, out) result(rc) bind(C)
    type(c_ptr), value :: user_data
    real(c_double), value :: t_s
    real(c_double), intent(in) :: pos_ned_m(3)
    type(ws_wind_sample), intent(out) :: out
    integer(c_int) :: rc
    real(c_double), pointer :: w(:)
    call c_f_pointer(user_data, w, [3])
    out%wind_ned_mps = w
    out%grad_ned_ps = 0.0_c_double
    out%dwdt_ned_mps2 = 0.0_c_double
    if (t_s < 0.0_c_double .or. pos_ned_m(3) > 1.0e6_c_double) then
      rc = 1
    else
      rc = 0
    end if
  end function const_wind

  ! Bitwise equality (the tests mean "the same double", not "close").
  elemental function beq(a, b) result(same)
    real(c_double), intent(in) :: a, b
    logical :: same
    same = transfer(a, 0_c_int64_t) == transfer(b, 0_c_int64_t)
  end function beq

  function addr(p) result(a)
    type(c_ptr), intent(in) :: p
    integer(c_int64_t) :: a
    a = int(transfer(p, 0_c_intptr_t), c_int64_t)
  end function addr

  ! f(1) = Fortran c_sizeof, f(2:) = Fortran offsets, against struct `which`.
  subroutine layout(which, name, f)
    integer, intent(in) :: which
    character(len=*), intent(in) :: name
    integer(c_int64_t), intent(in) :: f(:)
    integer(c_int64_t) :: c(64)
    integer(c_int32_t) :: n
    integer :: k
    n = wsft_layout(int(which, c_int32_t), c, 64_c_int32_t)
    call check(n == size(f), "layout " // name // ": field count")
    if (n /= size(f)) return
    call check(f(1) == c(1), "layout " // name // ": sizeof")
    do k = 2, n
      if (f(k) /= c(k)) then
        write(*, '(a,a,a,i0,a,i0,a,i0)') "  ", name, " field ", k - 1, &
            ": Fortran offset ", f(k), ", C ", c(k)
        call check(.false., "layout " // name // ": offset")
      end if
    end do
  end subroutine layout

  ! The 15 doubles of a sample, for bitwise comparisons.
  function sample_bits(w) result(b)
    type(ws_wind_sample), intent(in) :: w
    integer(c_int64_t) :: b(15)
    b(1:3) = transfer(w%wind_ned_mps, 0_c_int64_t, 3)
    b(4:12) = transfer(w%grad_ned_ps, 0_c_int64_t, 9)
    b(13:15) = transfer(w%dwdt_ned_mps2, 0_c_int64_t, 3)
  end function sample_bits

  ! The same value: the same double, or two zeros (+0.0 and -0.0).
  elemental function veq(a, b) result(same)
    real(c_double), intent(in) :: a, b
    logical :: same
    same = beq(a, b) .or. abs(a) + abs(b) <= 0.0_c_double
  end function veq

  ! Every double of two samples the same value.
  function sample_eq(a, b) result(same)
    type(ws_wind_sample), intent(in) :: a, b
    logical :: same
    same = all(veq(a%wind_ned_mps, b%wind_ned_mps)) .and. &
        all(veq(a%grad_ned_ps, b%grad_ned_ps)) .and. &
        all(veq(a%dwdt_ned_mps2, b%dwdt_ned_mps2))
  end function sample_eq

  ! The same bad call made here (rc, err) and in C (wsft_bad_call):
  ! the same code and message, and the handle w left null.
  subroutine same_error(which, rc, err, w, what)
    integer, intent(in) :: which
    integer(c_int32_t), intent(in) :: rc
    type(ws_error), intent(in) :: err
    type(c_ptr), intent(in) :: w
    character(len=*), intent(in) :: what
    type(ws_error) :: cerr
    integer(c_int32_t) :: crc
    crc = wsft_bad_call(int(which, c_int32_t), cerr)
    call check(rc < 0 .and. rc == crc .and. err%code == cerr%code .and. &
        ws_error_message(err) == ws_error_message(cerr) .and. &
        len(ws_error_message(err)) > 0 .and. .not. c_associated(w), &
        what // ": " // ws_strerror_f(rc) // ", """ // &
        ws_error_message(err) // """ as in C")
  end subroutine same_error

  subroutine state_vec(x, v)
    type(ws_state), intent(in) :: x
    real(c_double), intent(out) :: v(15)
    v(1) = x%time_s
    v(2:4) = x%vel_air_body_mps
    v(5:7) = x%omega_body_radps
    v(8:10) = x%euler_rad
    v(11:13) = x%pos_ned_m
    v(14) = x%thrust_N
    v(15) = x%thrust_rate_Nps
  end subroutine state_vec

  ! Fly 60 s at 50 Hz; traj(:, k) is the state after k steps (k = 0..n).
  subroutine fly(wind, cfg, traj, rc)
    type(c_ptr), intent(in) :: wind
    type(ws_sim_config), intent(in) :: cfg
    real(c_double), intent(out) :: traj(:, 0:)
    integer(c_int32_t), intent(out) :: rc
    type(ws_aircraft) :: ac
    type(ws_error) :: err
    type(ws_state) :: x
    type(ws_controls) :: u
    type(c_ptr) :: sim
    integer :: k
    real(c_double), parameter :: deg = 3.14159265358979323846_c_double / 180
    call ws_aircraft_generic(ac)
    rc = ws_sim_create(cfg, ac, wind, sim, err)
    if (rc /= WS_OK) then
      write(*, '(a,a)') "ws_sim_create: ", ws_error_message(err)
      return
    end if
    x = ws_state(0.0_c_double, [69.0_c_double, 0.0_c_double, 8.0_c_double], &
        [0.0_c_double, 0.01_c_double, 0.0_c_double], &
        [0.0_c_double, 2 * deg, 0.3_c_double], &
        [0.0_c_double, 0.0_c_double, -900.0_c_double], &
        50000.0_c_double, 0.0_c_double)
    u = ws_controls(-2 * deg, 0.2 * deg, 0.0_c_double, 0.0_c_double, &
        50000.0_c_double)
    rc = ws_sim_set_state(sim, x)
    call state_vec(x, traj(:, 0))
    do k = 1, ubound(traj, 2)
      if (rc /= WS_OK) exit
      rc = ws_step(sim, 0.02_c_double, u)
      if (rc /= WS_OK) then
        write(*, '(a,i0,a,a)') "ws_step ", k, ": ", ws_sim_errmsg_f(sim)
        exit
      end if
      rc = ws_sim_get_state(sim, x)
      call state_vec(x, traj(:, k))
    end do
    call ws_sim_free(sim)
  end subroutine fly

end module test_support


program test_fortran
  use, intrinsic :: iso_c_binding
  use, intrinsic :: ieee_arithmetic
  use windshear
  use test_support
  implicit none
  integer, parameter :: NSTEP = 3000          ! 60 s at 50 Hz
  type(ws_error), target :: err
  type(ws_wind_sample), target :: ws, wsave
  type(ws_grid_wind_opts), target :: opts
  type(ws_aero_coeffs), target :: aero
  type(ws_aircraft), target :: ac, ac2
  type(ws_state), target :: x, x0, xd
  type(ws_controls), target :: u
  type(ws_air_data), target :: air
  type(ws_force_in), target :: fin
  type(ws_force_out), target :: fout
  type(ws_sim_config), target :: cfg, cfgfly
  type(ws_shear_terms), target :: sh
  type(c_ptr) :: wconst, wcb, wsum, sim, grid, wgrid
  real(c_double), target :: wvec(3)
  real(c_double) :: still(15, 0:NSTEP), windy(15, 0:NSTEP), cbk(15, 0:NSTEP)
  real(c_double) :: probe(6), dcm(9), wb(3), dmax, smax
  integer(c_int32_t) :: rc
  integer :: k, i
  character(len=256) :: datadir, outdir
  character(len=:), allocatable :: msg, text
  ! turbulence and the aircraft writer
  integer, parameter :: NPT = 24
  type(ws_turb_mil_scales), target :: msc, msc2
  type(ws_turb_params), target :: tp
  type(ws_turb_info), target :: ti, tisave
  type(ws_turb_field_params), target :: fp, fpsave
  type(ws_turb_field_info), target :: fi
  type(ws_wind_sample) :: sf(NPT), sc(NPT), sm
  type(c_ptr) :: wmil, wmil2, wfld, wmil0, wfld0, wsum0, wall, wshift, wtd
  type(c_ptr) :: wc(3)
  real(c_double) :: tpt(NPT), ppt(3, NPT), gust(6), gsave(6), turb(15, 0:NSTEP)
  real(c_double) :: cv(3, 3), w20, sp, cp, en
  integer(c_int64_t), parameter :: SEED = 12345678901_c_int64_t   ! > 2^32
  integer(c_size_t) :: nlen
  character(kind=c_char), target :: small(4096)
  logical :: same, differs
  ! the checked forms
  character(len=300) :: padded
  type(c_ptr) :: gchk, wchk
  real(c_double), allocatable :: w2(:)

  call get_command_argument(1, datadir)
  if (len_trim(datadir) == 0) datadir = "data"
  call get_command_argument(2, outdir)
  if (len_trim(outdir) == 0) outdir = "build/fortran"

  ! ---- version ---------------------------------------------------------
  call check(ws_version_number() == WS_BINDING_VERSION_NUMBER, &
      "ws_version_number equals the module's WS_BINDING_VERSION_NUMBER")
  call check(ws_version_f() == WS_BINDING_VERSION_STRING, &
      "ws_version_string: got '" // ws_version_f() // "'")

  ! ---- (a) layout ------------------------------------------------------
  call layout(1, "ws_error", [int(c_sizeof(err), c_int64_t), addr(c_loc(err%code)) - &
      addr(c_loc(err)), addr(c_loc(err%message)) - addr(c_loc(err))])
  call layout(2, "ws_wind_sample", [int(c_sizeof(ws), c_int64_t), &
      addr(c_loc(ws%wind_ned_mps)) - addr(c_loc(ws)), &
      addr(c_loc(ws%grad_ned_ps)) - addr(c_loc(ws)), &
      addr(c_loc(ws%dwdt_ned_mps2)) - addr(c_loc(ws))])
  call layout(3, "ws_grid_wind_opts", [int(c_sizeof(opts), c_int64_t), &
      addr(c_loc(opts%struct_size)) - addr(c_loc(opts)), &
      addr(c_loc(opts%interp)) - addr(c_loc(opts)), &
      addr(c_loc(opts%outside)) - addr(c_loc(opts)), &
      addr(c_loc(opts%time_clamp)) - addr(c_loc(opts)), &
      addr(c_loc(opts%ambient_ned_mps)) - addr(c_loc(opts)), &
      addr(c_loc(opts%blend_m)) - addr(c_loc(opts)), &
      addr(c_loc(opts%time_offset_s)) - addr(c_loc(opts))])
  call layout(4, "ws_aero_coeffs", [int(c_sizeof(aero), c_int64_t), &
      ao(aero%CL0), ao(aero%CLa), ao(aero%CLa2), ao(aero%alpha_star_rad), &
      ao(aero%CLadot), ao(aero%CLq), ao(aero%CLde), ao(aero%CLit), &
      ao(aero%CD0), ao(aero%CDa), ao(aero%CDa2), ao(aero%CDde), &
      ao(aero%CYb), ao(aero%CYp), ao(aero%CYr), ao(aero%CYbdot), &
      ao(aero%CYda), ao(aero%CYdr), &
      ao(aero%Clb), ao(aero%Clp), ao(aero%Clr), ao(aero%Clbdot), &
      ao(aero%Clda), ao(aero%Cldr), &
      ao(aero%Cm0), ao(aero%Cma), ao(aero%Cmadot), ao(aero%Cmq), &
      ao(aero%Cmde), ao(aero%Cmit), &
      ao(aero%Cnb), ao(aero%Cnp), ao(aero%Cnr), ao(aero%Cnbdot), &
      ao(aero%Cnda), ao(aero%Cndr), &
      addr(c_loc(aero%moment_axes)) - addr(c_loc(aero)), &
      addr(c_loc(aero%reserved_)) - addr(c_loc(aero))])
  call layout(5, "ws_aircraft", [int(c_sizeof(ac), c_int64_t), &
      addr(c_loc(ac%name)) - addr(c_loc(ac)), &
      acd(ac%mass_kg), acd(ac%Ixx_kgm2), acd(ac%Iyy_kgm2), acd(ac%Izz_kgm2), &
      acd(ac%Izx_kgm2), acd(ac%wing_area_m2), acd(ac%span_m), &
      acd(ac%chord_m), acd(ac%thrust_z_m), acd(ac%thrust_incidence_rad), &
      acd(ac%thrust_min_N), acd(ac%thrust_max_N), acd(ac%engine_tau_s), &
      addr(c_loc(ac%engine_mode)) - addr(c_loc(ac)), &
      addr(c_loc(ac%reserved_)) - addr(c_loc(ac)), &
      addr(c_loc(ac%aero)) - addr(c_loc(ac))])
  call layout(6, "ws_state", [int(c_sizeof(x), c_int64_t), &
      addr(c_loc(x%time_s)) - addr(c_loc(x)), &
      addr(c_loc(x%vel_air_body_mps)) - addr(c_loc(x)), &
      addr(c_loc(x%omega_body_radps)) - addr(c_loc(x)), &
      addr(c_loc(x%euler_rad)) - addr(c_loc(x)), &
      addr(c_loc(x%pos_ned_m)) - addr(c_loc(x)), &
      addr(c_loc(x%thrust_N)) - addr(c_loc(x)), &
      addr(c_loc(x%thrust_rate_Nps)) - addr(c_loc(x))])
  call layout(7, "ws_controls", [int(c_sizeof(u), c_int64_t), &
      addr(c_loc(u%elevator_rad)) - addr(c_loc(u)), &
      addr(c_loc(u%aileron_rad)) - addr(c_loc(u)), &
      addr(c_loc(u%rudder_rad)) - addr(c_loc(u)), &
      addr(c_loc(u%stabilizer_rad)) - addr(c_loc(u)), &
      addr(c_loc(u%thrust_cmd)) - addr(c_loc(u))])
  call layout(8, "ws_air_data", [int(c_sizeof(air), c_int64_t), &
      addr(c_loc(air%airspeed_mps)) - addr(c_loc(air)), &
      addr(c_loc(air%alpha_rad)) - addr(c_loc(air)), &
      addr(c_loc(air%beta_rad)) - addr(c_loc(air)), &
      addr(c_loc(air%alpha_dot_radps)) - addr(c_loc(air)), &
      addr(c_loc(air%beta_dot_radps)) - addr(c_loc(air)), &
      addr(c_loc(air%omega_rel_body_radps)) - addr(c_loc(air)), &
      addr(c_loc(air%omega_wind_body_radps)) - addr(c_loc(air)), &
      addr(c_loc(air%rho_kgpm3)) - addr(c_loc(air)), &
      addr(c_loc(air%qbar_Pa)) - addr(c_loc(air)), &
      addr(c_loc(air%height_m)) - addr(c_loc(air)), &
      addr(c_loc(air%wind_body_mps)) - addr(c_loc(air)), &
      addr(c_loc(air%wind_dot_body_mps2)) - addr(c_loc(air)), &
      addr(c_loc(air%wind)) - addr(c_loc(air))])
  call layout(9, "ws_force_in", [int(c_sizeof(fin), c_int64_t), &
      addr(c_loc(fin%t_s)) - addr(c_loc(fin)), &
      addr(c_loc(fin%state)) - addr(c_loc(fin)), &
      addr(c_loc(fin%controls)) - addr(c_loc(fin)), &
      addr(c_loc(fin%air)) - addr(c_loc(fin)), &
      addr(c_loc(fin%aircraft)) - addr(c_loc(fin))])
  call layout(10, "ws_force_out", [int(c_sizeof(fout), c_int64_t), &
      addr(c_loc(fout%force_body_N)) - addr(c_loc(fout)), &
      addr(c_loc(fout%moment_body_Nm)) - addr(c_loc(fout)), &
      addr(c_loc(fout%dforce_dalphadot)) - addr(c_loc(fout)), &
      addr(c_loc(fout%dmoment_dalphadot)) - addr(c_loc(fout)), &
      addr(c_loc(fout%dforce_dbetadot)) - addr(c_loc(fout)), &
      addr(c_loc(fout%dmoment_dbetadot)) - addr(c_loc(fout))])
  call layout(11, "ws_sim_config", [int(c_sizeof(cfg), c_int64_t), &
      addr(c_loc(cfg%struct_size)) - addr(c_loc(cfg)), &
      addr(c_loc(cfg%integrator)) - addr(c_loc(cfg)), &
      addr(c_loc(cfg%max_substep_s)) - addr(c_loc(cfg)), &
      addr(c_loc(cfg%cvode_rtol)) - addr(c_loc(cfg)), &
      addr(c_loc(cfg%cvode_atol)) - addr(c_loc(cfg)), &
      addr(c_loc(cfg%deriv_mode)) - addr(c_loc(cfg)), &
      addr(c_loc(cfg%wind_rotation)) - addr(c_loc(cfg)), &
      addr(c_loc(cfg%lateral_gradients)) - addr(c_loc(cfg)), &
      addr(c_loc(cfg%gradient_terms)) - addr(c_loc(cfg)), &
      addr(c_loc(cfg%lateral_track_rad)) - addr(c_loc(cfg)), &
      addr(c_loc(cfg%gradient_scale)) - addr(c_loc(cfg)), &
      addr(c_loc(cfg%density_mode)) - addr(c_loc(cfg)), &
      addr(c_loc(cfg%reserved_)) - addr(c_loc(cfg)), &
      addr(c_loc(cfg%field_elevation_m)) - addr(c_loc(cfg)), &
      addr(c_loc(cfg%density_kgpm3)) - addr(c_loc(cfg)), &
      addr(c_loc(cfg%gravity_mps2)) - addr(c_loc(cfg))])
  call layout(12, "ws_shear_terms", [int(c_sizeof(sh), c_int64_t), &
      addr(c_loc(sh%wind_body_mps)) - addr(c_loc(sh)), &
      addr(c_loc(sh%wind_dot_body_mps2)) - addr(c_loc(sh)), &
      addr(c_loc(sh%wind_dot_ned_mps2)) - addr(c_loc(sh)), &
      addr(c_loc(sh%omega_wind_ned_radps)) - addr(c_loc(sh)), &
      addr(c_loc(sh%omega_wind_body_radps)) - addr(c_loc(sh)), &
      addr(c_loc(sh%vel_inertial_ned_mps)) - addr(c_loc(sh)), &
      addr(c_loc(sh%wind)) - addr(c_loc(sh))])
  call layout(13, "ws_turb_mil_scales", [int(c_sizeof(msc), c_int64_t), &
      addr(c_loc(msc%sigma_mps)) - addr(c_loc(msc)), &
      addr(c_loc(msc%scale_m)) - addr(c_loc(msc))])
  call layout(14, "ws_turb_params", [int(c_sizeof(tp), c_int64_t), &
      addr(c_loc(tp%struct_size)) - addr(c_loc(tp)), &
      addr(c_loc(tp%form)) - addr(c_loc(tp)), &
      addr(c_loc(tp%clock)) - addr(c_loc(tp)), &
      addr(c_loc(tp%use_custom)) - addr(c_loc(tp)), &
      addr(c_loc(tp%seed)) - addr(c_loc(tp)), &
      addr(c_loc(tp%height_m)) - addr(c_loc(tp)), &
      addr(c_loc(tp%w20_mps)) - addr(c_loc(tp)), &
      addr(c_loc(tp%sigma_mps)) - addr(c_loc(tp)), &
      addr(c_loc(tp%scale_m)) - addr(c_loc(tp)), &
      addr(c_loc(tp%intensity_scale)) - addr(c_loc(tp)), &
      addr(c_loc(tp%span_m)) - addr(c_loc(tp)), &
      addr(c_loc(tp%track_heading_rad)) - addr(c_loc(tp)), &
      addr(c_loc(tp%track_origin_ned_m)) - addr(c_loc(tp)), &
      addr(c_loc(tp%advect_ned_mps)) - addr(c_loc(tp)), &
      addr(c_loc(tp%airspeed_mps)) - addr(c_loc(tp)), &
      addr(c_loc(tp%t0_s)) - addr(c_loc(tp)), &
      addr(c_loc(tp%period_m)) - addr(c_loc(tp)), &
      addr(c_loc(tp%spacing_m)) - addr(c_loc(tp))])
  call layout(15, "ws_turb_info", [int(c_sizeof(ti), c_int64_t), &
      addr(c_loc(ti%sigma_mps)) - addr(c_loc(ti)), &
      addr(c_loc(ti%scale_m)) - addr(c_loc(ti)), &
      addr(c_loc(ti%sigma_p_radps)) - addr(c_loc(ti)), &
      addr(c_loc(ti%sigma_q_radps)) - addr(c_loc(ti)), &
      addr(c_loc(ti%sigma_r_radps)) - addr(c_loc(ti)), &
      addr(c_loc(ti%spacing_m)) - addr(c_loc(ti)), &
      addr(c_loc(ti%period_m)) - addr(c_loc(ti)), &
      addr(c_loc(ti%n_nodes)) - addr(c_loc(ti)), &
      addr(c_loc(ti%reserved_)) - addr(c_loc(ti)), &
      addr(c_loc(ti%band_gain)) - addr(c_loc(ti))])
  call layout(16, "ws_turb_field_params", [int(c_sizeof(fp), c_int64_t), &
      addr(c_loc(fp%struct_size)) - addr(c_loc(fp)), &
      addr(c_loc(fp%n_modes)) - addr(c_loc(fp)), &
      addr(c_loc(fp%seed)) - addr(c_loc(fp)), &
      addr(c_loc(fp%sigma_mps)) - addr(c_loc(fp)), &
      addr(c_loc(fp%scale_m)) - addr(c_loc(fp)), &
      addr(c_loc(fp%wavelength_min_m)) - addr(c_loc(fp)), &
      addr(c_loc(fp%wavelength_max_m)) - addr(c_loc(fp)), &
      addr(c_loc(fp%advect_ned_mps)) - addr(c_loc(fp)), &
      addr(c_loc(fp%t0_s)) - addr(c_loc(fp))])
  call layout(17, "ws_turb_field_info", [int(c_sizeof(fi), c_int64_t), &
      addr(c_loc(fi%sigma_mps)) - addr(c_loc(fi)), &
      addr(c_loc(fi%scale_m)) - addr(c_loc(fi)), &
      addr(c_loc(fi%k_min_radpm)) - addr(c_loc(fi)), &
      addr(c_loc(fi%k_max_radpm)) - addr(c_loc(fi)), &
      addr(c_loc(fi%n_modes)) - addr(c_loc(fi)), &
      addr(c_loc(fi%reserved_)) - addr(c_loc(fi)), &
      addr(c_loc(fi%spectrum_gain)) - addr(c_loc(fi)), &
      addr(c_loc(fi%grad_rms_ps)) - addr(c_loc(fi))])

  ! struct_size written by C equals the Fortran size
  call ws_sim_config_init(cfg)
  call check(int(cfg%struct_size, c_size_t) == c_sizeof(cfg), &
      "ws_sim_config_init: struct_size == c_sizeof(cfg)")
  call check(abs(cfg%gravity_mps2 - 9.80665_c_double) < 1e-12_c_double, &
      "ws_sim_config_init: gravity (last field) 9.80665")
  call ws_grid_wind_opts_init(opts)
  call check(int(opts%struct_size, c_size_t) == c_sizeof(opts), &
      "ws_grid_wind_opts_init: struct_size == c_sizeof(opts)")
  call check(abs(opts%blend_m - 1000.0_c_double) < 1e-9_c_double, &
      "ws_grid_wind_opts_init: blend_m (late field) 1000")
  call ws_turb_params_init(tp)
  call check(int(tp%struct_size, c_size_t) == c_sizeof(tp) .and. &
      tp%seed == 1 .and. beq(tp%period_m, 65536.0_c_double) .and. &
      beq(tp%intensity_scale, 1.0_c_double), &
      "ws_turb_params_init: struct_size == c_sizeof(tp), seed 1, " // &
      "period 65536 m (late field)")
  call ws_turb_field_params_init(fp)
  call check(int(fp%struct_size, c_size_t) == c_sizeof(fp) .and. &
      fp%n_modes == 128 .and. fp%seed == 1 .and. &
      beq(fp%wavelength_min_m, 10.0_c_double), &
      "ws_turb_field_params_init: struct_size == c_sizeof(fp), 128 " // &
      "modes, seed 1, 10 m")

  ! Fortran writes, C reads
  call ws_aircraft_generic(ac)
  ac%engine_tau_s = 1.625_c_double
  ac%engine_mode = WS_ENGINE_LEVEL
  ac%aero%Cndr = -0.0625_c_double
  ac%aero%moment_axes = WS_AXES_BODY
  cfg%gravity_mps2 = 9.5_c_double
  x%thrust_rate_Nps = 321.5_c_double
  call wsft_probe(ac, cfg, x, probe)
  call check(all(beq(probe, [1.625_c_double, real(WS_ENGINE_LEVEL, c_double), &
      -0.0625_c_double, real(WS_AXES_BODY, c_double), 9.5_c_double, &
      321.5_c_double])), "late fields written in Fortran, read in C")
  ! C writes, Fortran reads
  call wsft_fill(air, sh, err)
  call check(beq(air%height_m, 123.25_c_double) .and. &
      beq(air%wind%dwdt_ned_mps2(3), -7.5_c_double) .and. &
      beq(sh%vel_inertial_ned_mps(3), 4.75_c_double) .and. &
      beq(sh%wind%dwdt_ned_mps2(3), 9.125_c_double), &
      "late fields written in C, read in Fortran")
  call check(err%code == WS_E_RANGE .and. &
      ws_error_message(err) == "filled in C", "ws_error message from C")
  tp%seed = SEED
  tp%spacing_m = 2.75_c_double
  fp%seed = -2_c_int64_t ** 40          ! uint64_t 2^64 - 2^40 in C
  fp%t0_s = -12.5_c_double
  call wsft_probe_turb(tp, fp, probe(1:4))
  call check(beq(probe(1), real(SEED, c_double)) .and. &
      beq(probe(2), 2.75_c_double) .and. &
      beq(probe(3), 2.0_c_double ** 64 - 2.0_c_double ** 40) .and. &
      beq(probe(4), -12.5_c_double), &
      "turbulence seeds (64 bits) and late fields written in Fortran, " // &
      "read in C")
  call wsft_fill_turb(msc, ti, fi)
  call check(beq(msc%scale_m(3), 61.5_c_double) .and. ti%n_nodes == 4321 &
      .and. beq(ti%band_gain(4), 1.03125_c_double) .and. fi%n_modes == 77 &
      .and. beq(fi%grad_rms_ps, 0.015625_c_double), &
      "turbulence info late fields written in C, read in Fortran")

  ! ---- (b) behaviour: constant wind, 60 s RK4 --------------------------
  call ws_sim_config_init(cfg)
  cfg%density_mode = WS_DENSITY_CONSTANT    ! a vertical wind changes h
  cfg%density_kgpm3 = 1.1_c_double
  cfgfly = cfg                              ! for the turbulent flights
  wvec = [6.0_c_double, -4.0_c_double, 1.5_c_double]
  rc = ws_wind_create_constant(wvec, wconst, err)
  call check(rc == WS_OK, "ws_wind_create_constant")
  rc = ws_wind_create_callback_f(const_wind, c_loc(wvec), wcb, err)
  call check(rc == WS_OK, "ws_wind_create_callback")
  call fly(c_null_ptr, cfg, still, rc)
  call check(rc == WS_OK, "still-air flight: 60 s without error")
  call fly(wconst, cfg, windy, rc)
  call check(rc == WS_OK, "constant-wind flight: 60 s without error")
  call fly(wcb, cfg, cbk, rc)
  call check(rc == WS_OK, "callback-wind flight: 60 s without error")

  dmax = 0
  smax = 0
  do k = 0, NSTEP
    do i = 2, 10
      dmax = max(dmax, abs(windy(i, k) - still(i, k)) / &
          max(1.0_c_double, abs(still(i, k))))
    end do
    do i = 14, 15
      dmax = max(dmax, abs(windy(i, k) - still(i, k)) / &
          max(1.0_c_double, abs(still(i, k))))
    end do
    smax = max(smax, maxval(abs(windy(11:13, k) - still(11:13, k) &
        - wvec * still(1, k))))
  end do
  write(*, '(a,es9.2,a,es9.2,a)') "constant wind over 60 s: air-relative " // &
      "states differ by ", dmax, " (rel), ground track minus W t by ", &
      smax, " m"
  call check(dmax < 1e-10_c_double, "constant wind: air-relative state " // &
      "equals still air's")
  call check(smax < 1e-9_c_double, "constant wind: ground track shifted " // &
      "by W t to 1e-9 m")
  call check(maxval(still(9, :)) - minval(still(9, :)) > 1e-3_c_double .and. &
      maxval(still(10, :)) - minval(still(10, :)) > 1e-3_c_double, &
      "the still-air flight manoeuvres (theta and psi change)")
  call check(all(transfer(windy, 0_c_int64_t, size(windy)) == &
      transfer(cbk, 0_c_int64_t, size(cbk))), &
      "Fortran callback wind == ws_wind_create_constant, bit for bit")

  ! ws_derivatives and ws_shear_terms_at at the final state
  call ws_aircraft_generic(ac)
  rc = ws_sim_create(cfg, ac, wconst, sim, err)
  call check(rc == WS_OK, "ws_sim_create")
  x = ws_state(windy(1, NSTEP), windy(2:4, NSTEP), windy(5:7, NSTEP), &
      windy(8:10, NSTEP), windy(11:13, NSTEP), windy(14, NSTEP), &
      windy(15, NSTEP))
  u = ws_controls(0.0_c_double, 0.0_c_double, 0.0_c_double, 0.0_c_double, &
      50000.0_c_double)
  rc = ws_derivatives(sim, x, u, xd, air)
  call check(rc == WS_OK .and. beq(xd%time_s, 1.0_c_double), &
      "ws_derivatives: WS_OK, xdot%time_s = 1")
  call check(abs(air%airspeed_mps - norm2(x%vel_air_body_mps)) < &
      1e-12_c_double * air%airspeed_mps .and. &
      all(beq(air%wind%wind_ned_mps, wvec)), "ws_derivatives: air data")
  rc = ws_shear_terms_at(wconst, cfg, x%time_s, x%pos_ned_m, &
      x%vel_air_body_mps, x%euler_rad, x%omega_body_radps, sh)
  call ws_dcm_body_from_ned(x%euler_rad, dcm)
  do i = 1, 3
    wb(i) = sum(dcm(3 * i - 2:3 * i) * wvec)     ! row-major L_BE . W
  end do
  call check(rc == WS_OK .and. all(beq(sh%wind_dot_ned_mps2, 0.0_c_double)) &
      .and. maxval(abs(sh%wind_body_mps - wb)) < 1e-12_c_double, &
      "ws_shear_terms_at: W_B = L_BE W, dW_E/dt = 0 in a constant wind")

  ! ---- (c) error paths -------------------------------------------------
  rc = ws_sim_set_state(sim, x)
  call check(rc == WS_OK, "ws_sim_set_state")
  x0 = x
  x%vel_air_body_mps(2) = ieee_value(x%vel_air_body_mps(2), ieee_quiet_nan)
  rc = ws_sim_set_state(sim, x)
  msg = ws_sim_errmsg_f(sim)
  write(*, '(a,i0,a,a,a,a,a)') "NaN state: ws_sim_set_state = ", rc, " (", &
      ws_strerror_f(rc), "): """, msg, """"
  call check(rc == WS_E_NONFINITE, "NaN state: WS_E_NONFINITE")
  call check(ws_strerror_f(rc) == "non-finite value (NaN or Inf)", &
      "ws_strerror text as a Fortran string")
  call check(index(msg, "NaN") > 0, "ws_sim_errmsg names the NaN")
  rc = ws_sim_get_state(sim, x)
  call check(rc == WS_OK .and. all(transfer(x, 0_c_int64_t, 15) == &
      transfer(x0, 0_c_int64_t, 15)), "the rejected state changed nothing")
  rc = ws_step(sim, 0.0_c_double, u)
  msg = ws_sim_errmsg_f(sim)
  call check(rc == WS_E_RANGE .and. len(msg) > 0, &
      "ws_step(dt = 0): WS_E_RANGE with a message")
  call ws_sim_free(sim)

  rc = ws_aircraft_builtin(ws_c_string("NO-SUCH"), ac2, err)
  call check(rc == WS_E_OPTION .and. len(ws_error_message(err)) > 0, &
      "ws_aircraft_builtin(unknown): WS_E_OPTION, " // ws_error_message(err))
  grid = c_null_ptr
  rc = ws_grid_load(ws_c_string(trim(datadir) // "/no-such.wsg"), grid, err)
  call check(rc == WS_E_IO .and. .not. c_associated(grid) .and. &
      len(ws_error_message(err)) > 0, &
      "ws_grid_load(missing): WS_E_IO, null handle, " // ws_error_message(err))
  call ws_grid_free(grid)                      ! null: a no-op

  ! ---- aircraft data, case presets --------------------------------------
  rc = ws_aircraft_builtin(ws_c_string("PA"), ac, err)
  call check(rc == WS_OK, "ws_aircraft_builtin(PA)")
  rc = ws_aircraft_load(ws_c_string(trim(datadir) // "/aircraft/PA.txt"), &
      ac2, err)
  call check(rc == WS_OK, "ws_aircraft_load(PA.txt): " // ws_error_message(err))
  call check(all(transfer(ac, 0_c_int64_t, c_sizeof(ac) / 8) == &
      transfer(ac2, 0_c_int64_t, c_sizeof(ac) / 8)), &
      "built-in PA equals data/aircraft/PA.txt")
  call check(ws_aircraft_check(ac, err) == WS_OK, "ws_aircraft_check(PA)")
  call ws_sim_config_init(cfg)
  call check(ws_sim_config_case(cfg, 'C') == WS_OK .and. &
      cfg%wind_rotation == 0, "ws_sim_config_case('C'): no rotation")
  call check(ws_sim_config_case(cfg, 'Z') == WS_E_OPTION, &
      "ws_sim_config_case('Z'): WS_E_OPTION")

  ! ---- gridded wind ----------------------------------------------------
  rc = ws_grid_load(ws_c_string(trim(datadir) // "/5AU1847.wsg"), grid, err)
  call check(rc == WS_OK, "ws_grid_load(5AU1847.wsg): " // ws_error_message(err))
  call ws_grid_wind_opts_init(opts)
  opts%interp = WS_INTERP_TRICUBIC
  rc = ws_wind_create_grid(grid, opts, wgrid, err)
  call check(rc == WS_OK, "ws_wind_create_grid: " // ws_error_message(err))
  rc = ws_wind_sample_at(wgrid, 0.0_c_double, &
      [-5850.0_c_double, 5250.0_c_double, -300.0_c_double], ws)
  call check(rc == WS_OK .and. ws%wind_ned_mps(3) > 1.0_c_double, &
      "grid wind at the microburst centre, 300 m: a downdraft (W_ZE > 0)")
  wsave = ws
  rc = ws_wind_sample_at(wgrid, 0.0_c_double, &
      [1.0e5_c_double, 0.0_c_double, -300.0_c_double], ws)
  call check(rc == WS_E_OUTSIDE .and. all(transfer(ws, 0_c_int64_t, 15) == &
      transfer(wsave, 0_c_int64_t, 15)), &
      "grid wind outside the box: WS_E_OUTSIDE, sample untouched")
  ! the mean of grid + turbulence is the grid
  call ws_turb_params_init(tp)
  rc = ws_wind_create_turb_mil(tp, wtd, err)
  call check(rc == WS_OK, "ws_wind_create_turb_mil(defaults): " // &
      ws_error_message(err))
  rc = ws_wind_create_sum([wgrid, wtd], 2_c_int32_t, wsum, err)
  call check(rc == WS_OK, "ws_wind_create_sum(grid, turbulence)")
  rc = ws_wind_sample_mean_at(wsum, 0.0_c_double, &
      [-5850.0_c_double, 5250.0_c_double, -300.0_c_double], sm)
  ! == on the values: adding the turbulence's exact zero turns the grid's
  ! -0.0 (dW_Z/dt here) into +0.0, the only change
  call check(rc == WS_OK .and. sample_eq(sm, wsave), &
      "ws_wind_sample_mean_at(grid + turbulence) == the grid's sample " // &
      "(every double equal)")
  rc = ws_wind_sample_at(wsum, 0.0_c_double, &
      [-5850.0_c_double, 5250.0_c_double, -300.0_c_double], ws)
  call check(rc == WS_OK .and. .not. sample_eq(ws, wsave), &
      "ws_wind_sample_at(grid + turbulence) is not the grid's")
  rc = ws_wind_sample_mean_at(wsum, 0.0_c_double, &
      [1.0e5_c_double, 0.0_c_double, -300.0_c_double], sm)
  call check(rc == WS_E_OUTSIDE, &
      "ws_wind_sample_mean_at outside the grid: WS_E_OUTSIDE")
  call ws_wind_free(wsum)
  call ws_wind_free(wtd)
  call ws_wind_free(wgrid)
  call ws_grid_free(grid)

  ! ---- a sum of winds (an array of handles), units -----------------------
  rc = ws_wind_create_sum([wconst, wcb], 2_c_int32_t, wsum, err)
  call check(rc == WS_OK, "ws_wind_create_sum: " // ws_error_message(err))
  rc = ws_wind_sample_at(wsum, 1.0_c_double, &
      [0.0_c_double, 0.0_c_double, -300.0_c_double], ws)
  call check(rc == WS_OK .and. all(beq(ws%wind_ned_mps, 2 * wvec)), &
      "constant + callback wind sums to 2 W")
  call ws_wind_free(wsum)
  call check(beq(ws_to_si(1000.0_c_double, WS_UNIT_FT), 304.8_c_double), &
      "ws_to_si(1000 ft) = 304.8 m")
  cv(:, 1) = [1.1_c_double, -2.3_c_double, 0.7_c_double]
  cv(:, 2) = [0.37_c_double, 5.9_c_double, -1.3_c_double]
  cv(:, 3) = [-4.1_c_double, 0.05_c_double, 2.2_c_double]
  do i = 1, 3
    rc = ws_wind_create_constant(cv(:, i), wc(i), err)
  end do
  rc = ws_wind_create_sum(wc, 3_c_int32_t, wsum, err)
  msg = ws_wind_kind_f(wsum) // "," // ws_wind_kind_f(wc(1))
  call check(rc == WS_OK .and. msg == "sum,constant", &
      "ws_wind_create_sum of three constants; ws_wind_kind 'sum', 'constant'")
  rc = ws_wind_sample_at(wsum, 3.0_c_double, &
      [100.0_c_double, -50.0_c_double, -200.0_c_double], ws)
  call check(rc == WS_OK .and. &
      all(beq(ws%wind_ned_mps, (cv(:, 1) + cv(:, 2)) + cv(:, 3))) .and. &
      all(beq(ws%grad_ned_ps, 0.0_c_double)) .and. &
      all(beq(ws%dwdt_ned_mps2, 0.0_c_double)), &
      "the sum of three constant winds is their sum, bit for bit")
  rc = ws_wind_sample_mean_at(wsum, 3.0_c_double, &
      [100.0_c_double, -50.0_c_double, -200.0_c_double], sm)
  call check(rc == WS_OK .and. all(sample_bits(sm) == sample_bits(ws)), &
      "ws_wind_sample_mean_at of constants == ws_wind_sample_at")
  call ws_wind_free(wsum)
  do i = 1, 3
    call ws_wind_free(wc(i))
  end do
  wsum = c_loc(err)                  ! not null: the failure must null it
  rc = ws_wind_create_sum(wc, 0_c_int32_t, wsum, err)
  call check(rc < 0 .and. .not. c_associated(wsum) .and. &
      len(ws_error_message(err)) > 0, "ws_wind_create_sum(n = 0): " // &
      ws_strerror_f(rc) // ", null handle, " // ws_error_message(err))

  ! ---- (d) turbulence --------------------------------------------------
  ! MIL-F-8785C intensities
  w20 = ws_turb_w20_mps(WS_TURB_MODERATE)
  probe(1) = ws_to_si(30.0_c_double, WS_UNIT_KT)
  probe(2) = ws_turb_w20_mps(WS_TURB_NONE)
  probe(3) = ws_turb_w20_mps(9_c_int32_t)
  call check(abs(w20 - probe(1)) < 1e-12_c_double .and. &
      beq(probe(2), 0.0_c_double) .and. ieee_is_nan(probe(3)), &
      "ws_turb_w20_mps: moderate 30 kt, none 0, unknown NaN")
  rc = ws_turb_mil_low_altitude(200.0_c_double, w20, msc)
  en = 0.177_c_double + 0.000823_c_double * (200.0_c_double / 0.3048_c_double)
  call check(rc == WS_OK .and. beq(msc%sigma_mps(3), 0.1_c_double * w20) &
      .and. abs(msc%sigma_mps(1) / (0.1_c_double * w20 / en**0.4_c_double) &
      - 1) < 1e-14_c_double .and. beq(msc%sigma_mps(2), msc%sigma_mps(1)) &
      .and. abs(msc%scale_m(3) - 200.0_c_double) < 1e-12_c_double .and. &
      abs(msc%scale_m(1) / (200.0_c_double / en**1.2_c_double) - 1) < &
      1e-14_c_double, "ws_turb_mil_low_altitude(200 m, moderate): " // &
      "sigma_w = 0.1 W20, sigma_u, L_u, L_w of MIL-F-8785C")
  rc = ws_turb_mil_scales_at(200.0_c_double, WS_TURB_MODERATE, &
      WS_TURB_VON_KARMAN, msc2)
  call check(rc == WS_OK .and. all(beq(msc2%sigma_mps, msc%sigma_mps)) .and. &
      all(beq(msc2%scale_m, msc%scale_m)), &
      "ws_turb_mil_scales_at below 1000 ft == ws_turb_mil_low_altitude")
  rc = ws_turb_mil_scales_at(5000.0_c_double, WS_TURB_SEVERE, &
      WS_TURB_DRYDEN, msc2)
  probe(1) = ws_to_si(1750.0_c_double, WS_UNIT_FT)
  call check(rc == WS_OK .and. all(beq(msc2%scale_m, probe(1))) .and. &
      beq(msc2%sigma_mps(1), msc2%sigma_mps(3)), &
      "ws_turb_mil_scales_at(5000 m, Dryden): isotropic, L = 1750 ft")
  msc2 = msc
  rc = ws_turb_mil_low_altitude(400.0_c_double, w20, msc2)
  call check(rc == WS_E_RANGE .and. all(beq(msc2%sigma_mps, msc%sigma_mps)), &
      "ws_turb_mil_low_altitude(400 m): WS_E_RANGE, output untouched")
  rc = ws_turb_mil_scales_at(200.0_c_double, 9_c_int32_t, WS_TURB_DRYDEN, msc2)
  call check(rc == WS_E_OPTION, "ws_turb_mil_scales_at(severity 9): " // &
      "WS_E_OPTION")

  ! the same seed: the same samples as from C, bit for bit
  do k = 1, NPT
    tpt(k) = 0.75_c_double * k
    ppt(:, k) = [37.0_c_double * k, -11.0_c_double * k + 5, &
        -300.0_c_double + 3 * k]
  end do
  call ws_turb_params_init(tp)
  tp%seed = SEED
  tp%form = WS_TURB_VON_KARMAN
  tp%height_m = 200.0_c_double
  tp%track_heading_rad = 0.5_c_double
  tp%advect_ned_mps = [-5.0_c_double, 2.0_c_double, 0.0_c_double]
  rc = ws_wind_create_turb_mil(tp, wmil, err)
  call check(rc == WS_OK, "ws_wind_create_turb_mil: " // ws_error_message(err))
  do k = 1, NPT
    rc = ws_wind_sample_at(wmil, tpt(k), ppt(:, k), sf(k))
    if (rc /= WS_OK) exit
  end do
  i = wsft_turb_samples(1_c_int32_t, SEED, NPT, tpt, ppt, sc)
  call check(rc == WS_OK .and. i == WS_OK, &
      "MIL turbulence sampled in Fortran and in C")
  same = .true.
  do k = 1, NPT
    same = same .and. all(sample_bits(sf(k)) == sample_bits(sc(k)))
  end do
  call check(same, "MIL turbulence, same seed: Fortran samples == C's, " // &
      "bit for bit")
  call check(maxval(abs([(sf(k)%wind_ned_mps, k = 1, NPT)])) > &
      0.1_c_double .and. maxval(abs([(sf(k)%grad_ned_ps, k = 1, NPT)])) > &
      1e-4_c_double, "MIL turbulence: non-zero winds and gradients")
  tp%seed = SEED + 1
  rc = ws_wind_create_turb_mil(tp, wmil2, err)
  differs = .false.
  do k = 1, NPT
    rc = ws_wind_sample_at(wmil2, tpt(k), ppt(:, k), ws)
    differs = differs .or. any(.not. beq(ws%wind_ned_mps, sf(k)%wind_ned_mps))
  end do
  call check(differs, "MIL turbulence: another seed, other samples")
  call ws_wind_free(wmil2)
  ! gusts in path axes, rotated by the track heading, are the wind
  cp = cos(0.5_c_double)
  sp = sin(0.5_c_double)
  dmax = 0
  do k = 1, NPT
    rc = ws_turb_gusts_at(wmil, tpt(k), ppt(:, k), gust)
    if (rc /= WS_OK) exit
    dmax = max(dmax, &
        abs(gust(1) * cp - gust(2) * sp - sf(k)%wind_ned_mps(1)), &
        abs(gust(1) * sp + gust(2) * cp - sf(k)%wind_ned_mps(2)), &
        abs(gust(3) - sf(k)%wind_ned_mps(3)))
  end do
  call check(rc == WS_OK .and. dmax < 1e-12_c_double, &
      "ws_turb_gusts_at: (u_g, v_g, w_g) turned by the heading == W_E")
  rc = ws_turb_get_info(wmil, ti)
  call check(rc == WS_OK .and. all(abs(ti%sigma_mps / msc%sigma_mps - 1) < &
      1e-14_c_double) .and. all(abs(ti%scale_m / msc%scale_m - 1) < &
      1e-14_c_double) .and. ti%n_nodes > 1000 .and. &
      beq(ti%period_m, 65536.0_c_double) .and. ti%spacing_m > 0 .and. &
      all(ti%band_gain >= 1) .and. all(ti%band_gain < 1.5_c_double), &
      "ws_turb_get_info: the MIL sigmas and lengths, nodes, band gains")
  tisave = ti
  rc = ws_turb_get_info(wconst, ti)
  call check(rc == WS_E_INVALID .and. ti%n_nodes == tisave%n_nodes, &
      "ws_turb_get_info(constant wind): WS_E_INVALID, output untouched")
  gsave = gust
  rc = ws_turb_gusts_at(wconst, 0.0_c_double, ppt(:, 1), gust)
  call check(rc == WS_E_INVALID .and. all(beq(gust, gsave)), &
      "ws_turb_gusts_at(constant wind): WS_E_INVALID, output untouched")

  ! the spatial field: the same seed, the same samples as from C
  call ws_turb_field_params_init(fp)
  fpsave = fp
  rc = ws_turb_field_preset(fp, WS_TURB_MODERATE, 300.0_c_double)
  call check(rc == WS_OK .and. beq(fp%sigma_mps, fpsave%sigma_mps) .and. &
      beq(fp%scale_m, fpsave%scale_m), &
      "ws_turb_field_preset(moderate, 300 m) == the init defaults")
  rc = ws_turb_mil_scales_at(300.0_c_double, WS_TURB_MODERATE, &
      WS_TURB_VON_KARMAN, msc2)
  call check(abs(fp%sigma_mps / sqrt(sum(msc2%sigma_mps**2) / 3) - 1) < &
      1e-14_c_double .and. beq(fp%scale_m, msc2%scale_m(1)), &
      "ws_turb_field_preset: sigma = rms(sigma_u, _v, _w), L = L_u")
  fpsave = fp
  rc = ws_turb_field_preset(fp, 7_c_int32_t, 300.0_c_double)
  call check(rc == WS_E_OPTION .and. beq(fp%sigma_mps, fpsave%sigma_mps), &
      "ws_turb_field_preset(severity 7): WS_E_OPTION, params unchanged")
  rc = ws_turb_field_preset(fp, WS_TURB_LIGHT, 1.0e6_c_double)
  call check(rc == WS_E_RANGE .and. beq(fp%scale_m, fpsave%scale_m), &
      "ws_turb_field_preset(1000 km): WS_E_RANGE, params unchanged")
  fp%seed = SEED
  fp%n_modes = 64
  fp%advect_ned_mps = [3.0_c_double, 0.0_c_double, 0.0_c_double]
  rc = ws_turb_field_preset(fp, WS_TURB_SEVERE, 250.0_c_double)
  rc = ws_wind_create_turb_field(fp, wfld, err)
  msg = ws_wind_kind_f(wfld)
  call check(rc == WS_OK .and. msg == "turbulence-field", &
      "ws_wind_create_turb_field: " // ws_error_message(err))
  do k = 1, NPT
    rc = ws_wind_sample_at(wfld, tpt(k), ppt(:, k), sf(k))
    if (rc /= WS_OK) exit
  end do
  i = wsft_turb_samples(2_c_int32_t, SEED, NPT, tpt, ppt, sc)
  call check(rc == WS_OK .and. i == WS_OK, &
      "spatial turbulence sampled in Fortran and in C")
  same = .true.
  dmax = 0
  do k = 1, NPT
    same = same .and. all(sample_bits(sf(k)) == sample_bits(sc(k)))
    dmax = max(dmax, abs(sf(k)%grad_ned_ps(1) + sf(k)%grad_ned_ps(5) + &
        sf(k)%grad_ned_ps(9)) / maxval(abs(sf(k)%grad_ned_ps)))
  end do
  call check(same, "spatial turbulence, same seed: Fortran samples == " // &
      "C's, bit for bit")
  call check(maxval(abs([(sf(k)%wind_ned_mps, k = 1, NPT)])) > &
      0.1_c_double .and. dmax < 1e-12_c_double, &
      "spatial turbulence: non-zero, divergence-free (trace of grad W)")
  rc = ws_turb_field_get_info(wfld, fi)
  call check(rc == WS_OK .and. fi%n_modes == 64 .and. &
      beq(fi%sigma_mps, fp%sigma_mps) .and. beq(fi%scale_m, fp%scale_m) .and. &
      fi%k_max_radpm > fi%k_min_radpm .and. fi%spectrum_gain >= 1 .and. &
      fi%grad_rms_ps > 0, "ws_turb_field_get_info: sigma, L, 64 modes")
  rc = ws_turb_field_get_info(wmil, fi)
  call check(rc == WS_E_INVALID .and. fi%n_modes == 64, &
      "ws_turb_field_get_info(MIL wind): WS_E_INVALID, output untouched")

  ! zero intensity: the flight is bit-identical to the one without
  call ws_turb_params_init(tp)
  tp%intensity_scale = 0.0_c_double
  rc = ws_wind_create_turb_mil(tp, wmil0, err)
  call check(rc == WS_OK, "ws_wind_create_turb_mil(intensity 0)")
  call ws_turb_field_params_init(fp)
  fp%sigma_mps = 0.0_c_double
  rc = ws_wind_create_turb_field(fp, wfld0, err)
  call check(rc == WS_OK, "ws_wind_create_turb_field(sigma 0)")
  rc = ws_wind_create_sum([wconst, wmil0, wfld0], 3_c_int32_t, wsum0, err)
  call check(rc == WS_OK, "ws_wind_create_sum(constant, zero turbulence)")
  call fly(wsum0, cfgfly, turb, rc)
  call check(rc == WS_OK .and. all(transfer(turb, 0_c_int64_t, size(turb)) &
      == transfer(windy, 0_c_int64_t, size(windy))), &
      "constant + zero-intensity MIL + zero spatial turbulence flies " // &
      "the constant wind's trajectory, bit for bit")
  ! and with turbulence it does not
  rc = ws_wind_create_sum([wconst, wmil, wfld], 3_c_int32_t, wall, err)
  call check(rc == WS_OK, "ws_wind_create_sum(constant, MIL, field)")
  call fly(wall, cfgfly, turb, rc)
  smax = maxval(abs(turb(11:13, :) - windy(11:13, :)))
  write(*, '(a,f8.3,a)') "turbulence moves the 60 s flight by up to ", &
      smax, " m"
  call check(rc == WS_OK .and. smax > 1.0_c_double, &
      "with turbulence the flight differs (> 1 m)")

  ! the mean of constant + turbulence is the constant, also time-shifted
  rc = ws_wind_create_time_shift(wall, 100.0_c_double, wshift, err)
  msg = ws_wind_kind_f(wshift)
  call check(rc == WS_OK .and. msg == "time-shift", &
      "ws_wind_create_time_shift")
  same = .true.
  differs = .false.
  do k = 1, NPT
    rc = ws_wind_sample_mean_at(wall, tpt(k), ppt(:, k), sm)
    same = same .and. rc == WS_OK .and. all(beq(sm%wind_ned_mps, wvec)) &
        .and. all(beq(sm%grad_ned_ps, 0.0_c_double)) .and. &
        all(beq(sm%dwdt_ned_mps2, 0.0_c_double))
    rc = ws_wind_sample_mean_at(wshift, tpt(k), ppt(:, k), sm)
    same = same .and. rc == WS_OK .and. all(beq(sm%wind_ned_mps, wvec))
    rc = ws_wind_sample_at(wall, tpt(k), ppt(:, k), ws)
    differs = differs .or. any(.not. beq(ws%wind_ned_mps, wvec))
    rc = ws_wind_sample_at(wshift, tpt(k) - 100.0_c_double, ppt(:, k), sm)
    same = same .and. all(sample_bits(sm) == sample_bits(ws))
  end do
  call check(same, "ws_wind_sample_mean_at(constant + MIL + field, and " // &
      "its time shift) == the constant, bit for bit; the shift at t - " // &
      "100 s == the sum at t")
  call check(differs, "ws_wind_sample_at(constant + turbulence) is not " // &
      "the constant")
  call ws_wind_free(wshift)
  call ws_wind_free(wall)
  call ws_wind_free(wsum0)
  call ws_wind_free(wfld0)
  call ws_wind_free(wmil0)
  call ws_wind_free(wfld)
  call ws_wind_free(wmil)

  ! bad parameters: the C status and message, a null handle
  call ws_turb_params_init(tp)
  tp%span_m = 0.0_c_double
  wmil = c_loc(err)
  rc = ws_wind_create_turb_mil(tp, wmil, err)
  call same_error(1, rc, err, wmil, "ws_wind_create_turb_mil(span 0)")
  call ws_turb_params_init(tp)
  tp%struct_size = tp%struct_size - 8
  wmil = c_loc(err)
  rc = ws_wind_create_turb_mil(tp, wmil, err)
  call same_error(2, rc, err, wmil, "ws_wind_create_turb_mil(struct_size)")
  call check(rc == WS_E_VERSION .and. index(ws_error_message(err), &
      "ws_turb_params_init") > 0, "a stale struct_size is WS_E_VERSION")
  call ws_turb_field_params_init(fp)
  fp%n_modes = 0
  wfld = c_loc(err)
  rc = ws_wind_create_turb_field(fp, wfld, err)
  call same_error(3, rc, err, wfld, "ws_wind_create_turb_field(0 modes)")

  ! ---- (e) the aircraft writer -----------------------------------------
  rc = ws_aircraft_builtin(ws_c_string("PA"), ac, err)
  rc = ws_aircraft_format_f(ac, text, err)
  call check(rc == WS_OK .and. index(text, "name = PA" // achar(10)) > 0, &
      "ws_aircraft_format_f(PA): " // ws_error_message(err))
  rc = ws_aircraft_format(ac, c_null_ptr, 0_c_size_t, nlen, err)
  call check(rc == WS_OK .and. nlen == len(text), &
      "ws_aircraft_format size query: the text's length")
  call ws_aircraft_generic(ac2)
  rc = ws_aircraft_parse(text, int(len(text), c_size_t), ac2, err)
  call check(rc == WS_OK .and. all(transfer(ac, 0_c_int64_t, &
      c_sizeof(ac) / 8) == transfer(ac2, 0_c_int64_t, c_sizeof(ac) / 8)), &
      "ws_aircraft_format(PA) parses back to the same aircraft, bit for " // &
      "bit: " // ws_error_message(err))
  ! doubles that need all 17 digits, a name of our own
  call ws_aircraft_generic(ac)
  ac%name = c_null_char
  ac%name(1:8) = transfer("F90 test", ac%name(1:8))
  ac%mass_kg = ac%mass_kg / 3
  ac%Izx_kgm2 = -ac%Izz_kgm2 / 7
  ac%aero%CLa = nearest(ac%aero%CLa, 1.0_c_double)
  ac%aero%Cndr = -0.1_c_double / 3
  ac%engine_mode = WS_ENGINE_LEVEL
  ac%aero%moment_axes = WS_AXES_BODY
  rc = ws_aircraft_format_f(ac, text, err)
  call check(rc == WS_OK, "ws_aircraft_format_f(modified generic): " // &
      ws_error_message(err))
  rc = ws_aircraft_parse(text, int(len(text), c_size_t), ac2, err)
  call check(rc == WS_OK .and. all(transfer(ac, 0_c_int64_t, &
      c_sizeof(ac) / 8) == transfer(ac2, 0_c_int64_t, c_sizeof(ac) / 8)), &
      "ws_aircraft_format(modified generic) parses back bit for bit: " // &
      ws_error_message(err))
  rc = ws_aircraft_save(ac, ws_c_string(trim(outdir) // "/f90_aircraft.txt"), &
      err)
  call check(rc == WS_OK, "ws_aircraft_save: " // ws_error_message(err))
  call ws_aircraft_generic(ac2)
  rc = ws_aircraft_load(ws_c_string(trim(outdir) // "/f90_aircraft.txt"), &
      ac2, err)
  call check(rc == WS_OK .and. all(transfer(ac, 0_c_int64_t, &
      c_sizeof(ac) / 8) == transfer(ac2, 0_c_int64_t, c_sizeof(ac) / 8)), &
      "ws_aircraft_save, then ws_aircraft_load: the same aircraft, bit " // &
      "for bit: " // ws_error_message(err))
  ! a buffer of exactly the length has no room for the NUL
  small = 'x'
  nlen = 0
  rc = ws_aircraft_format(ac, c_loc(small), int(len(text), c_size_t), nlen, &
      err)
  call check(rc == WS_E_RANGE .and. nlen == len(text) .and. &
      all(small == 'x') .and. len(ws_error_message(err)) > 0, &
      "ws_aircraft_format(cap = length): WS_E_RANGE, length set, " // &
      "buffer untouched: " // ws_error_message(err))
  rc = ws_aircraft_format(ac, c_loc(small), int(len(text) + 1, c_size_t), &
      nlen, err)
  call check(rc == WS_OK .and. small(len(text) + 1) == c_null_char .and. &
      small(len(text) + 2) == 'x', &
      "ws_aircraft_format(cap = length + 1): the text and its NUL")
  ! errors: a name the reader would cut, an unwritable path
  ac%name = c_null_char
  ac%name(1:10) = transfer("bad # name", ac%name(1:10))
  rc = ws_aircraft_format_f(ac, text, err)
  call same_error(4, rc, err, c_null_ptr, "ws_aircraft_format('bad # name')")
  call check(rc == WS_E_FORMAT .and. len(text) == 0, &
      "ws_aircraft_format_f(bad name): WS_E_FORMAT, empty text")
  call ws_aircraft_generic(ac)
  rc = ws_aircraft_save(ac, ws_c_string(trim(outdir) // &
      "/no-such-dir/ac.txt"), err)
  call check(rc == WS_E_IO .and. len(ws_error_message(err)) > 0, &
      "ws_aircraft_save(missing directory): WS_E_IO, " // &
      ws_error_message(err))

  ! ---- (f) the checked forms: Fortran strings and assumed-shape arrays
  ! a blank-padded path, the natural Fortran idiom (the raw ws_grid_load
  ! would read past its end: no NUL)
  padded = trim(datadir) // "/5AU1847.wsg"
  rc = ws_grid_load_f(padded, gchk, err)
  call check(rc == WS_OK .and. c_associated(gchk), &
      "ws_grid_load_f(blank-padded path): " // ws_error_message(err))
  call ws_grid_free(gchk)
  rc = ws_grid_load_f(trim(datadir) // "/5AU1847.wsg" // c_null_char // &
      ".bak", gchk, err)
  call check(rc == WS_E_INVALID .and. .not. c_associated(gchk) .and. &
      index(ws_error_message(err), "NUL") > 0, &
      "ws_grid_load_f(NUL inside): WS_E_INVALID, " // ws_error_message(err))
  rc = ws_aircraft_builtin_f("PA" // c_null_char // "junk", ac2, err)
  call check(rc == WS_E_INVALID, "ws_aircraft_builtin_f(NUL inside): " // &
      "WS_E_INVALID, not PA")
  rc = ws_aircraft_builtin_f("PA   ", ac2, err)
  call check(rc == WS_OK .and. ac2%mass_kg > 0, &
      "ws_aircraft_builtin_f('PA   '): " // ws_error_message(err))
  rc = ws_aircraft_format_f(ac2, text, err)
  call ws_aircraft_generic(ac)
  rc = ws_aircraft_parse_f(text, ac, err)
  call check(rc == WS_OK .and. all(transfer(ac, 0_c_int64_t, &
      c_sizeof(ac) / 8) == transfer(ac2, 0_c_int64_t, c_sizeof(ac) / 8)), &
      "ws_aircraft_parse_f: PA back bit for bit: " // ws_error_message(err))
  padded = trim(outdir) // "/f90_checked.txt"
  rc = ws_aircraft_save_f(ac2, padded, err)
  call check(rc == WS_OK, "ws_aircraft_save_f: " // ws_error_message(err))
  call ws_aircraft_generic(ac)
  rc = ws_aircraft_load_f(padded, ac, err)
  call check(rc == WS_OK .and. all(transfer(ac, 0_c_int64_t, &
      c_sizeof(ac) / 8) == transfer(ac2, 0_c_int64_t, c_sizeof(ac) / 8)), &
      "ws_aircraft_load_f: the saved PA, bit for bit: " // &
      ws_error_message(err))
  allocate(w2(2))
  w2 = 1.0_c_double
  rc = ws_wind_create_constant_f(w2, wchk, err)
  call check(rc == WS_E_RANGE .and. .not. c_associated(wchk), &
      "ws_wind_create_constant_f(2 numbers): WS_E_RANGE (the raw call " // &
      "reads a third)")
  deallocate(w2)
  allocate(w2(3))
  w2 = [3.0_c_double, 0.0_c_double, 0.0_c_double]
  rc = ws_wind_create_constant_f(w2, wchk, err)
  call check(rc == WS_OK .and. c_associated(wchk), &
      "ws_wind_create_constant_f(3 numbers): " // ws_error_message(err))
  call ws_wind_free(wchk)
  deallocate(w2)          ! (the main program's variables are never freed)

  call ws_wind_free(wcb)
  call ws_wind_free(wconst)
  deallocate(msg, text)   ! a main program's allocatables outlive MAIN__

  write(*, '(a,i0,a,i0,a)') "test_fortran: ", ncheck - nfail, " of ", &
      ncheck, " checks passed"
  if (nfail > 0) stop 1

contains

  function ao(f) result(o)          ! offset of a double in `aero`
    real(c_double), intent(in), target :: f
    integer(c_int64_t) :: o
    o = addr(c_loc(f)) - addr(c_loc(aero))
  end function ao

  function acd(f) result(o)         ! offset of a double in `ac`
    real(c_double), intent(in), target :: f
    integer(c_int64_t) :: o
    o = addr(c_loc(f)) - addr(c_loc(ac))
  end function acd

end program test_fortran
