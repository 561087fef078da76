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
!   errors     a NaN state, an unknown aircraft, a missing file: the code
!              and the library's message as Fortran strings.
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
  type(ws_sim_config), target :: cfg
  type(ws_shear_terms), target :: sh
  type(c_ptr) :: wconst, wcb, wsum, sim, grid, wgrid
  real(c_double), target :: wvec(3)
  real(c_double) :: still(15, 0:NSTEP), windy(15, 0:NSTEP), cbk(15, 0:NSTEP)
  real(c_double) :: probe(6), dcm(9), wb(3), dmax, smax
  integer(c_int32_t) :: rc
  integer :: k, i
  character(len=256) :: datadir
  character(len=:), allocatable :: msg

  call get_command_argument(1, datadir)
  if (len_trim(datadir) == 0) datadir = "data"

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

  ! ---- (b) behaviour: constant wind, 60 s RK4 --------------------------
  call ws_sim_config_init(cfg)
  cfg%density_mode = WS_DENSITY_CONSTANT    ! a vertical wind changes h
  cfg%density_kgpm3 = 1.1_c_double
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

  call ws_wind_free(wcb)
  call ws_wind_free(wconst)
  deallocate(msg)     ! a main program's allocatables outlive MAIN__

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
