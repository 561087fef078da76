! legacy_host.f90 -- examples/legacy_host.c in Fortran: a constant-wind
! simulator loop of the old kind, and the same loop converted to
! libwindshear through the module in bindings/fortran/windshear.f90.
!
! The host keeps its own aircraft model (a crude lift/drag/pitch model in
! host_aero), its own frame loop and its own outputs.  What changes when
! it links libwindshear is marked  [WS]  below:
!   - the wind is a field queried at the aircraft (not one constant vector)
!   - the equations of motion and the integrator are the library's (Eq. 2.14
!     with the total wind derivative, Eq. 2.17 relative rates)
!   - the host's aero model becomes a force callback that receives air data
! Run: make examples && ./build/examples/legacy_host_f   (the same numbers
! as ./build/examples/legacy_host; make test-fortran compares them)

! ---- the host's own aircraft model (unchanged by the conversion) --------
module host_model
  use, intrinsic :: iso_c_binding   ! [WS] C kinds for the callbacks
  implicit none
  integer, parameter :: dp = c_double
  real(dp), parameter :: deg = 3.14159265358979323846_dp / 180.0_dp

  type host_aircraft
    real(dp) :: mass, S, cbar, Iyy
    real(dp) :: CL0, CLa, CD0, k, Cm0, Cma, Cmq, Cmde
    real(dp) :: thrust
  end type host_aircraft

  type(host_aircraft), target, save :: host_ac = host_aircraft( &
      64000.0_dp, 145.0_dp, 4.57_dp, 6.1e6_dp, &
      0.71_dp, 6.09_dp, 0.155_dp, 0.05_dp, 0.0754_dp, -0.6_dp, -17.0_dp, &
      -1.2_dp, 62000.0_dp)

contains

  ! Lift, drag, pitching moment from airspeed, alpha, relative pitch rate.
  subroutine host_aero(a, rho, V, alpha, q_rel, de, X, Z, M)
    type(host_aircraft), intent(in) :: a
    real(dp), intent(in) :: rho, V, alpha, q_rel, de
    real(dp), intent(out) :: X, Z, M
    real(dp) :: qS, CL, CD, Cm
    qS = 0.5_dp * rho * V * V * a%S
    CL = a%CL0 + a%CLa * alpha
    CD = a%CD0 + a%k * CL * CL
    Cm = a%Cm0 + a%Cma * alpha + a%Cmq * q_rel * a%cbar / (2 * V) &
        + a%Cmde * de
    X = -qS * CD * cos(alpha) + qS * CL * sin(alpha) + a%thrust
    Z = -qS * CD * sin(alpha) - qS * CL * cos(alpha)
    M = qS * a%cbar * Cm
  end subroutine host_aero

  ! [WS] the host's aero wrapped as a libwindshear force model: the library
  ! hands it airspeed, alpha and the pitch rate RELATIVE to the air mass.
  function host_force(ud, in, out) result(rc) bind(C)          ! [WS]
    use windshear, only: ws_force_in, ws_force_out, ws_air_data, ws_controls
    type(c_ptr), value :: ud
    type(ws_force_in), intent(in) :: in
    type(ws_force_out), intent(out) :: out
    integer(c_int) :: rc
    type(host_aircraft), pointer :: a
    type(ws_air_data), pointer :: air
    type(ws_controls), pointer :: u
    real(dp) :: X, Z, M
    call c_f_pointer(ud, a)
    call c_f_pointer(in%air, air)
    call c_f_pointer(in%controls, u)
    call host_aero(a, air%rho_kgpm3, air%airspeed_mps, air%alpha_rad, &
        air%omega_rel_body_radps(2), u%elevator_rad, X, Z, M)
    out%force_body_N = [X, 0.0_dp, Z]
    out%moment_body_Nm = [0.0_dp, M, 0.0_dp]
    out%dforce_dalphadot = 0
    out%dmoment_dalphadot = 0
    out%dforce_dbetadot = 0
    out%dmoment_dbetadot = 0
    rc = 0
  end function host_force

  ! A wind that varies along the track: a 20 m/s headwind-to-tailwind
  ! reversal over 3 km at 600 m height (host-side model, for the demo).
  function host_wind(ud, t, pos, o) result(rc) bind(C)          ! [WS]
    use windshear, only: ws_wind_sample
    type(c_ptr), value :: ud
    real(c_double), value :: t
    real(c_double), intent(in) :: pos(3)
    type(ws_wind_sample), intent(out) :: o
    integer(c_int) :: rc
    real(dp) :: L, x
    L = 3000.0_dp
    x = pos(1) - 2000.0_dp
    o%wind_ned_mps = 0
    o%grad_ned_ps = 0
    o%dwdt_ned_mps2 = 0
    o%wind_ned_mps(1) = 10.0_dp * tanh(x / (0.5_dp * L)) ! toward N (from S)
    o%grad_ned_ps(1) = 10.0_dp / (0.5_dp * L) / cosh(x / (0.5_dp * L))**2
    rc = 0
    if (c_associated(ud) .or. t < 0) continue  ! ud, t unused, as in the C
  end function host_wind

  ! ---- BEFORE: the old constant-wind loop (longitudinal, Euler method) --
  ! shear = .false.: its one constant wind.  shear = .true.: for the
  ! comparison only, the along-track wind of host_wind at the aircraft,
  ! which a loop of this kind can only add to its track.
  subroutine old_loop(shear, final_x, final_h)
    logical, intent(in) :: shear
    real(dp), intent(out) :: final_x, final_h
    real(dp) :: u, w, q, theta, x, h, dt, t, Wx, V, alpha, X_, Z_, M_, ud, &
        wd, qd
    u = 72.0_dp
    w = 72.0_dp * tan(4.0_dp * deg)
    q = 0
    theta = 4.0_dp * deg
    x = 0
    h = 600.0_dp
    dt = 0.02_dp
    Wx = -10.0_dp                                     ! one constant wind
    t = 0
    do while (t < 60.0_dp)
      V = sqrt(u * u + w * w)
      alpha = atan2(w, u)
      call host_aero(host_ac, 1.10_dp, V, alpha, q, -1.0_dp * deg, X_, Z_, M_)
      ! constant-wind equations: no wind derivative anywhere
      ud = X_ / host_ac%mass - 9.80665_dp * sin(theta) - q * w
      wd = Z_ / host_ac%mass + 9.80665_dp * cos(theta) + q * u
      qd = M_ / host_ac%Iyy
      if (shear) Wx = 10.0_dp * tanh((x - 2000.0_dp) / 1500.0_dp)  ! host_wind
      u = u + ud * dt
      w = w + wd * dt
      q = q + qd * dt
      theta = theta + q * dt
      x = x + (u * cos(theta) + w * sin(theta) + Wx) * dt
      h = h + (u * sin(theta) - w * cos(theta)) * dt
      t = t + dt
    end do
    final_x = x
    final_h = h
  end subroutine old_loop

  ! ---- AFTER: the same loop on libwindshear ---------------------------
  subroutine new_loop(final_x, final_h, status)
    use windshear                                  ! [WS]
    real(dp), intent(out) :: final_x, final_h      ! [WS]
    integer, intent(out) :: status                 ! [WS]
    type(ws_sim_config) :: cfg                     ! [WS]
    type(ws_aircraft) :: ac                        ! [WS]
    type(c_ptr) :: wind, sim                       ! [WS]
    type(ws_state) :: x                            ! [WS]
    type(ws_controls) :: u                         ! [WS]
    type(ws_error) :: err                          ! [WS]
    real(dp) :: t
    integer(c_int32_t) :: rc, rc2                  ! [WS]

    call ws_sim_config_init(cfg)                   ! [WS] RK4, Case A
    cfg%density_mode = WS_DENSITY_CONSTANT         ! [WS] as the old host
    cfg%density_kgpm3 = 1.10_dp                    ! [WS]
    call ws_aircraft_generic(ac)                   ! [WS] mass, inertia
    ac%mass_kg = host_ac%mass                      ! [WS]
    ac%Iyy_kgm2 = host_ac%Iyy                      ! [WS]
    sim = c_null_ptr                               ! [WS]
    rc = ws_wind_create_callback_f(host_wind, c_null_ptr, wind, err) ! [WS]
    if (rc == WS_OK) rc = ws_sim_create(cfg, ac, wind, sim, err)   ! [WS]
    if (rc /= WS_OK) then                          ! [WS]
      write(0, '(a,a)') "libwindshear: ", ws_error_message(err) ! [WS]
      call ws_wind_free(wind)                      ! [WS]
      status = 1                                   ! [WS]
      return                                       ! [WS]
    end if
    rc = ws_sim_set_force_model_f(sim, host_force, c_loc(host_ac)) ! [WS]

    x%time_s = 0                                   ! [WS] SI state
    x%vel_air_body_mps = [72.0_dp, 0.0_dp, 72.0_dp * tan(4.0_dp * deg)] ! [WS]
    x%omega_body_radps = 0                         ! [WS]
    x%euler_rad = [0.0_dp, 4.0_dp * deg, 0.0_dp]   ! [WS]
    x%pos_ned_m = [0.0_dp, 0.0_dp, -600.0_dp]      ! [WS] NED: up is -Z
    x%thrust_N = host_ac%thrust                    ! [WS]
    x%thrust_rate_Nps = 0                          ! [WS]
    u = ws_controls(-1.0_dp * deg, 0.0_dp, 0.0_dp, 0.0_dp, host_ac%thrust) ! [WS]
    rc = ws_sim_set_state(sim, x)                  ! [WS]
    t = 0
    do while (t < 60.0_dp - 1e-9_dp)               ! [WS]
      rc = ws_step(sim, 0.02_dp, u)                ! [WS] replaces the EOM
      if (rc /= WS_OK) then                        ! [WS]
        write(0, '(a,f0.2,a,a)') "step at t=", t, ": ", ws_sim_errmsg_f(sim) ! [WS]
        exit
      end if
      t = t + 0.02_dp
    end do
    rc2 = ws_sim_get_state(sim, x)                 ! [WS]
    final_x = x%pos_ned_m(1)                       ! [WS]
    final_h = -x%pos_ned_m(3)                      ! [WS]
    call ws_sim_free(sim)                          ! [WS]
    call ws_wind_free(wind)                        ! [WS]
    status = merge(1, 0, rc < 0)                   ! [WS]
  end subroutine new_loop

end module host_model


program legacy_host
  use host_model
  implicit none
  real(dp) :: xo, ho, xs, hs, xn, hn
  integer :: status
  call old_loop(.false., xo, ho)
  call old_loop(.true., xs, hs)
  call new_loop(xn, hn, status)
  if (status /= 0) stop 1
  write(*, '(a,i7,a,i5,a)') "old constant-wind loop (10 m/s headwind): x = ", &
      nint(xo), " m, h = ", nint(ho), " m"
  write(*, '(a,i7,a,i5,a)') "old loop, the shear only in its track:     x = ", &
      nint(xs), " m, h = ", nint(hs), " m"
  write(*, '(a,i7,a,i5,a)') "libwindshear, headwind -> tailwind shear:  x = ", &
      nint(xn), " m, h = ", nint(hn), " m"
  write(*, '(a)') "(the same shear costs height only in the library's equations: the"
  write(*, '(a)') " old loop has no term for the wind's change, so it cannot show it)"
end program legacy_host
