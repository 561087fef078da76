/*
 * ws_aircraft.c -- the generic test aircraft and aircraft validation.
 *
 * The generic aircraft is a B727-200-sized transport in the landing
 * configuration: mass, inertia and geometry from the dissertation's
 * appendix (PA), lift, drag and thrust from the Miele/Bulirsch B727 model,
 * moment and lateral derivatives from the FlightGear 727-230 model
 * (sources in doc/aircraft.md, GUESS quality for
 * many of the latter).  It is NOT the calibrated PA of data/aircraft/; it
 * exists so the core can be tested and demonstrated without data files.
 */
#include "ws_internal.h"

#include <stddef.h>
#include <string.h>

#define FT 0.3048
#define SLUGFT2 1.3558179483314004  /* slug ft^2 in kg m^2 */
#define LBF 4.4482216152605
#define DEG (WS_PI / 180.0)

void ws_aircraft_generic(ws_aircraft *ac)
{
    ws_aero_coeffs *k;
    if (!ac)
        return;
    memset(ac, 0, sizeof *ac);
    strcpy(ac->name, "generic-transport");
    ac->mass_kg = 141000.0 * 0.45359237;     /* 141,000 lb, appendix PA */
    ac->Ixx_kgm2 = 1.0e6 * SLUGFT2;
    ac->Iyy_kgm2 = 4.5e6 * SLUGFT2;
    ac->Izz_kgm2 = 4.8e6 * SLUGFT2;
    ac->Izx_kgm2 = 2.02e5 * SLUGFT2;         /* appendix (takeoff) value */
    ac->wing_area_m2 = 1560.0 * FT * FT;
    ac->span_m = 108.0 * FT;
    ac->chord_m = 15.0 * FT;
    ac->thrust_z_m = 0.5;                    /* GUESS: tail engines ~level */
    ac->thrust_incidence_rad = 2.0 * DEG;    /* Miele delta */
    ac->thrust_min_N = 0.0;
    ac->thrust_max_N = 44560.0 * LBF;        /* Miele A0, static */
    ac->engine_tau_s = 1.0;
    ac->engine_mode = WS_ENGINE_LEVEL;
    k = &ac->aero;
    k->CL0 = 0.7125;                         /* Miele C0 */
    k->CLa = 6.087677;                       /* Miele C1 */
    k->CLa2 = -9.027717;                     /* Miele C2 */
    k->alpha_star_rad = 12.0 * DEG;
    k->CLadot = 2.0;                         /* GUESS (nonzero on purpose) */
    k->CLq = 5.0;                            /* GUESS */
    k->CLde = 0.2;                           /* FlightGear */
    k->CLit = 0.4;                           /* GUESS */
    k->CD0 = 0.155233;                       /* Miele B0..B2 */
    k->CDa = 0.123691;
    k->CDa2 = 2.420265;
    k->CDde = 0.0;
    k->CYb = -0.865;                         /* CR-134503 via FlightGear */
    k->CYp = 0.0;
    k->CYr = 0.0;
    k->CYbdot = 0.0;
    k->CYda = 0.0;
    k->CYdr = 0.2;                           /* GUESS */
    k->Clb = -0.161;
    k->Clp = -0.4;
    k->Clr = 0.15;
    k->Clbdot = 0.0;
    k->Clda = 0.1;
    k->Cldr = 0.01;
    k->Cm0 = 0.6 * 7.2 * DEG;                /* Cm = 0 at 7.2 deg, i_T = 0 */
    k->Cma = -0.6;
    k->Cmadot = -6.0;
    k->Cmq = -17.0;
    k->Cmde = -1.2;
    k->Cmit = -2.0;                          /* GUESS */
    k->Cnb = 0.072;
    k->Cnp = -0.03;                          /* GUESS */
    k->Cnr = -0.15;
    k->Cnbdot = 0.0;
    k->Cnda = 0.0;
    k->Cndr = -0.1;
    k->moment_axes = WS_AXES_STABILITY;
}

/* Every double of ws_aero_coeffs, by name (the check reports which). */
#define F(m) {#m, offsetof(ws_aero_coeffs, m)}
static const struct {
    const char *name;
    size_t off;
} AERO_FIELDS[] = {
    F(CL0), F(CLa), F(CLa2), F(alpha_star_rad), F(CLadot), F(CLq), F(CLde),
    F(CLit), F(CD0), F(CDa), F(CDa2), F(CDde), F(CYb), F(CYp), F(CYr),
    F(CYbdot), F(CYda), F(CYdr), F(Clb), F(Clp), F(Clr), F(Clbdot), F(Clda),
    F(Cldr), F(Cm0), F(Cma), F(Cmadot), F(Cmq), F(Cmde), F(Cmit), F(Cnb),
    F(Cnp), F(Cnr), F(Cnbdot), F(Cnda), F(Cndr)
};
#undef F
/* a coefficient added to ws_aero_coeffs (anywhere before moment_axes, the
 * first member that is no coefficient) but not above fails to compile */
typedef char ws__aero_fields_complete[
    sizeof AERO_FIELDS / sizeof AERO_FIELDS[0]
    == (offsetof(ws_aero_coeffs, moment_axes) - offsetof(ws_aero_coeffs, CL0))
       / sizeof(double) ? 1 : -1];

ws_status ws_aircraft_check(const ws_aircraft *ac, ws_error *err)
{
    size_t i;
    if (!ac)
        return ws__error(err, WS_E_NULL, "aircraft is NULL");
    if (memchr(ac->name, '\0', sizeof ac->name) == NULL)
        return ws__error(err, WS_E_INVALID, "aircraft name not NUL-terminated");
#define CHECK_POS(f)                                                        \
    if (!(isfinite(ac->f) && ac->f > 0.0))                                  \
        return ws__error(err, WS_E_RANGE, "aircraft %s = %g must be finite " \
                         "and > 0", #f, ac->f);
    CHECK_POS(mass_kg)
    CHECK_POS(Ixx_kgm2)
    CHECK_POS(Iyy_kgm2)
    CHECK_POS(Izz_kgm2)
    CHECK_POS(wing_area_m2)
    CHECK_POS(span_m)
    CHECK_POS(chord_m)
    CHECK_POS(engine_tau_s)
#undef CHECK_POS
    if (!isfinite(ac->Izx_kgm2) || ac->Izx_kgm2 * ac->Izx_kgm2
                                       >= ac->Ixx_kgm2 * ac->Izz_kgm2)
        return ws__error(err, WS_E_RANGE, "aircraft Izx = %g makes the inertia "
                         "tensor singular or not positive definite",
                         ac->Izx_kgm2);
    {
        /* What a sim derives (ws_sim.c): each finite positive input above
         * can still give an infinite 1/m (m = 1e-310 kg) or an infinite
         * determinant, whose inverse inertia would be a silent zero. */
        double D = ac->Ixx_kgm2 * ac->Izz_kgm2 - ac->Izx_kgm2 * ac->Izx_kgm2;
        if (!isfinite(1.0 / ac->mass_kg))
            return ws__error(err, WS_E_RANGE, "aircraft mass_kg = %g has no "
                             "finite inverse", ac->mass_kg);
        if (!(isfinite(D) && D > 0.0) || !isfinite(ac->Izz_kgm2 / D)
            || !isfinite(ac->Ixx_kgm2 / D) || !isfinite(ac->Izx_kgm2 / D)
            || !isfinite(1.0 / ac->Iyy_kgm2))
            return ws__error(err, WS_E_RANGE, "aircraft inertia (Ixx %g, Iyy "
                             "%g, Izz %g, Izx %g kg m^2) has no finite inverse",
                             ac->Ixx_kgm2, ac->Iyy_kgm2, ac->Izz_kgm2,
                             ac->Izx_kgm2);
    }
    if (!isfinite(ac->thrust_z_m) || !isfinite(ac->thrust_incidence_rad))
        return ws__error(err, WS_E_NONFINITE, "aircraft thrust geometry is "
                         "not finite");
    if (!(isfinite(ac->thrust_min_N) && isfinite(ac->thrust_max_N)
          && ac->thrust_min_N >= 0.0 && ac->thrust_max_N >= ac->thrust_min_N))
        return ws__error(err, WS_E_RANGE, "aircraft thrust limits [%g, %g] N "
                         "invalid", ac->thrust_min_N, ac->thrust_max_N);
    if (ac->engine_mode != WS_ENGINE_RATE && ac->engine_mode != WS_ENGINE_LEVEL)
        return ws__error(err, WS_E_OPTION, "aircraft engine_mode %d unknown",
                         (int)ac->engine_mode);
    if (ac->aero.moment_axes != WS_AXES_STABILITY
        && ac->aero.moment_axes != WS_AXES_BODY)
        return ws__error(err, WS_E_OPTION, "aircraft moment_axes %d unknown",
                         (int)ac->aero.moment_axes);
    for (i = 0; i < sizeof AERO_FIELDS / sizeof AERO_FIELDS[0]; i++) {
        double v;
        memcpy(&v, (const char *)&ac->aero + AERO_FIELDS[i].off, sizeof v);
        if (!isfinite(v))
            return ws__error(err, WS_E_NONFINITE, "aerodynamic coefficient "
                             "%s = %g is not finite", AERO_FIELDS[i].name, v);
    }
    return WS_OK;
}
