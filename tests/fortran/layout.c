/*
 * layout.c -- the C side of tests/fortran/test_fortran.f90: sizeof and the
 * offset of every field, in declaration order, of each struct that
 * bindings/fortran/windshear.f90 mirrors, as the C compiler lays them out;
 * probes that read and write a few late fields through C; and the C calls
 * the Fortran test compares its own against (the same turbulence built
 * and sampled from C, the same bad calls made from C).
 */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "windshear.h"

#define O(T, f) (int64_t)offsetof(T, f)
#define SZ(T) (int64_t)sizeof(T)

static const int64_t L_error[] = {SZ(ws_error), O(ws_error, code),
                                  O(ws_error, message)};
static const int64_t L_wind_sample[] = {
    SZ(ws_wind_sample), O(ws_wind_sample, wind_ned_mps),
    O(ws_wind_sample, grad_ned_ps), O(ws_wind_sample, dwdt_ned_mps2)};
static const int64_t L_grid_wind_opts[] = {
    SZ(ws_grid_wind_opts), O(ws_grid_wind_opts, struct_size),
    O(ws_grid_wind_opts, interp), O(ws_grid_wind_opts, outside),
    O(ws_grid_wind_opts, time_clamp), O(ws_grid_wind_opts, ambient_ned_mps),
    O(ws_grid_wind_opts, blend_m), O(ws_grid_wind_opts, time_offset_s)};
#define A(f) O(ws_aero_coeffs, f)
static const int64_t L_aero[] = {
    SZ(ws_aero_coeffs),
    A(CL0), A(CLa), A(CLa2), A(alpha_star_rad), A(CLadot), A(CLq), A(CLde),
    A(CLit), A(CD0), A(CDa), A(CDa2), A(CDde),
    A(CYb), A(CYp), A(CYr), A(CYbdot), A(CYda), A(CYdr),
    A(Clb), A(Clp), A(Clr), A(Clbdot), A(Clda), A(Cldr),
    A(Cm0), A(Cma), A(Cmadot), A(Cmq), A(Cmde), A(Cmit),
    A(Cnb), A(Cnp), A(Cnr), A(Cnbdot), A(Cnda), A(Cndr),
    A(moment_axes), A(reserved_)};
#undef A
#define A(f) O(ws_aircraft, f)
static const int64_t L_aircraft[] = {
    SZ(ws_aircraft), A(name), A(mass_kg), A(Ixx_kgm2), A(Iyy_kgm2),
    A(Izz_kgm2), A(Izx_kgm2), A(wing_area_m2), A(span_m), A(chord_m),
    A(thrust_z_m), A(thrust_incidence_rad), A(thrust_min_N), A(thrust_max_N),
    A(engine_tau_s), A(engine_mode), A(reserved_), A(aero)};
#undef A
static const int64_t L_state[] = {
    SZ(ws_state), O(ws_state, time_s), O(ws_state, vel_air_body_mps),
    O(ws_state, omega_body_radps), O(ws_state, euler_rad),
    O(ws_state, pos_ned_m), O(ws_state, thrust_N),
    O(ws_state, thrust_rate_Nps)};
static const int64_t L_controls[] = {
    SZ(ws_controls), O(ws_controls, elevator_rad), O(ws_controls, aileron_rad),
    O(ws_controls, rudder_rad), O(ws_controls, stabilizer_rad),
    O(ws_controls, thrust_cmd)};
#define A(f) O(ws_air_data, f)
static const int64_t L_air_data[] = {
    SZ(ws_air_data), A(airspeed_mps), A(alpha_rad), A(beta_rad),
    A(alpha_dot_radps), A(beta_dot_radps), A(omega_rel_body_radps),
    A(omega_wind_body_radps), A(rho_kgpm3), A(qbar_Pa), A(height_m),
    A(wind_body_mps), A(wind_dot_body_mps2), A(wind)};
#undef A
static const int64_t L_force_in[] = {
    SZ(ws_force_in), O(ws_force_in, t_s), O(ws_force_in, state),
    O(ws_force_in, controls), O(ws_force_in, air), O(ws_force_in, aircraft)};
static const int64_t L_force_out[] = {
    SZ(ws_force_out), O(ws_force_out, force_body_N),
    O(ws_force_out, moment_body_Nm), O(ws_force_out, dforce_dalphadot),
    O(ws_force_out, dmoment_dalphadot), O(ws_force_out, dforce_dbetadot),
    O(ws_force_out, dmoment_dbetadot)};
#define A(f) O(ws_sim_config, f)
static const int64_t L_sim_config[] = {
    SZ(ws_sim_config), A(struct_size), A(integrator), A(max_substep_s),
    A(cvode_rtol), A(cvode_atol), A(deriv_mode), A(wind_rotation),
    A(lateral_gradients), A(gradient_terms), A(lateral_track_rad),
    A(gradient_scale), A(density_mode), A(reserved_), A(field_elevation_m),
    A(density_kgpm3), A(gravity_mps2)};
#undef A
#define A(f) O(ws_shear_terms, f)
static const int64_t L_shear_terms[] = {
    SZ(ws_shear_terms), A(wind_body_mps), A(wind_dot_body_mps2),
    A(wind_dot_ned_mps2), A(omega_wind_ned_radps), A(omega_wind_body_radps),
    A(vel_inertial_ned_mps), A(wind)};
#undef A
static const int64_t L_turb_mil_scales[] = {
    SZ(ws_turb_mil_scales), O(ws_turb_mil_scales, sigma_mps),
    O(ws_turb_mil_scales, scale_m)};
#define A(f) O(ws_turb_params, f)
static const int64_t L_turb_params[] = {
    SZ(ws_turb_params), A(struct_size), A(form), A(clock), A(use_custom),
    A(seed), A(height_m), A(w20_mps), A(sigma_mps), A(scale_m),
    A(intensity_scale), A(span_m), A(track_heading_rad),
    A(track_origin_ned_m), A(advect_ned_mps), A(airspeed_mps), A(t0_s),
    A(period_m), A(spacing_m)};
#undef A
#define A(f) O(ws_turb_info, f)
static const int64_t L_turb_info[] = {
    SZ(ws_turb_info), A(sigma_mps), A(scale_m), A(sigma_p_radps),
    A(sigma_q_radps), A(sigma_r_radps), A(spacing_m), A(period_m),
    A(n_nodes), A(reserved_), A(band_gain)};
#undef A
#define A(f) O(ws_turb_field_params, f)
static const int64_t L_turb_field_params[] = {
    SZ(ws_turb_field_params), A(struct_size), A(n_modes), A(seed),
    A(sigma_mps), A(scale_m), A(wavelength_min_m), A(wavelength_max_m),
    A(advect_ned_mps), A(t0_s)};
#undef A
#define A(f) O(ws_turb_field_info, f)
static const int64_t L_turb_field_info[] = {
    SZ(ws_turb_field_info), A(sigma_mps), A(scale_m), A(k_min_radpm),
    A(k_max_radpm), A(n_modes), A(reserved_), A(spectrum_gain),
    A(grad_rms_ps)};
#undef A

#define N(a) (int32_t)(sizeof(a) / sizeof(a[0]))
static const struct {
    const int64_t *v;
    int32_t n;
} TABLE[] = {
    {L_error, N(L_error)},           {L_wind_sample, N(L_wind_sample)},
    {L_grid_wind_opts, N(L_grid_wind_opts)}, {L_aero, N(L_aero)},
    {L_aircraft, N(L_aircraft)},     {L_state, N(L_state)},
    {L_controls, N(L_controls)},     {L_air_data, N(L_air_data)},
    {L_force_in, N(L_force_in)},     {L_force_out, N(L_force_out)},
    {L_sim_config, N(L_sim_config)}, {L_shear_terms, N(L_shear_terms)},
    {L_turb_mil_scales, N(L_turb_mil_scales)},
    {L_turb_params, N(L_turb_params)}, {L_turb_info, N(L_turb_info)},
    {L_turb_field_params, N(L_turb_field_params)},
    {L_turb_field_info, N(L_turb_field_info)}};

int32_t wsft_layout(int32_t which, int64_t *out, int32_t cap);
void wsft_probe(const ws_aircraft *ac, const ws_sim_config *cfg,
                const ws_state *x, double out[6]);
void wsft_fill(ws_air_data *air, ws_shear_terms *sh, ws_error *err);
void wsft_probe_turb(const ws_turb_params *p, const ws_turb_field_params *f,
                     double out[4]);
void wsft_fill_turb(ws_turb_mil_scales *sc, ws_turb_info *ti,
                    ws_turb_field_info *fi);
ws_status wsft_turb_samples(int32_t kind, uint64_t seed, int32_t n,
                            const double *t_s, const double *pos_ned_m,
                            ws_wind_sample *out);
ws_status wsft_bad_call(int32_t which, ws_error *err);

/* Struct `which` (1-based, the order of TABLE): out[0] = sizeof, out[k] =
 * offset of field k.  Returns the number of entries (-1: bad which/cap). */
int32_t wsft_layout(int32_t which, int64_t *out, int32_t cap)
{
    if (which < 1 || which > N(TABLE) || TABLE[which - 1].n > cap)
        return -1;
    memcpy(out, TABLE[which - 1].v, (size_t)TABLE[which - 1].n * sizeof *out);
    return TABLE[which - 1].n;
}

/* Fortran writes, C reads: late fields of structs filled in Fortran. */
void wsft_probe(const ws_aircraft *ac, const ws_sim_config *cfg,
                const ws_state *x, double out[6])
{
    out[0] = ac->engine_tau_s;
    out[1] = (double)ac->engine_mode;
    out[2] = ac->aero.Cndr;
    out[3] = (double)ac->aero.moment_axes;
    out[4] = cfg->gravity_mps2;
    out[5] = x->thrust_rate_Nps;
}

/* C writes, Fortran reads. */
void wsft_fill(ws_air_data *air, ws_shear_terms *sh, ws_error *err)
{
    memset(air, 0, sizeof *air);
    memset(sh, 0, sizeof *sh);
    air->height_m = 123.25;
    air->wind.dwdt_ned_mps2[2] = -7.5;
    sh->vel_inertial_ned_mps[2] = 4.75;
    sh->wind.dwdt_ned_mps2[2] = 9.125;
    err->code = WS_E_RANGE;
    strcpy(err->message, "filled in C");
}

/* Fortran writes, C reads: late fields of the turbulence parameters (the
 * seeds as uint64_t, reported as doubles: exact below 2^53). */
void wsft_probe_turb(const ws_turb_params *p, const ws_turb_field_params *f,
                     double out[4])
{
    out[0] = (double)p->seed;
    out[1] = p->spacing_m;
    out[2] = (double)f->seed;
    out[3] = f->t0_s;
}

/* C writes, Fortran reads. */
void wsft_fill_turb(ws_turb_mil_scales *sc, ws_turb_info *ti,
                    ws_turb_field_info *fi)
{
    memset(sc, 0, sizeof *sc);
    memset(ti, 0, sizeof *ti);
    memset(fi, 0, sizeof *fi);
    sc->scale_m[2] = 61.5;
    ti->n_nodes = 4321;
    ti->band_gain[3] = 1.03125;
    fi->n_modes = 77;
    fi->grad_rms_ps = 0.015625;
}

/* The turbulence test_fortran.f90 builds through the module, built here
 * from C: kind 1 a MIL (time-domain) field, kind 2 a spatial field, with
 * `seed` and the same other settings; samples at n points (t_s[k],
 * pos_ned_m[3k..3k+2]).  The first failing status, else WS_OK. */
ws_status wsft_turb_samples(int32_t kind, uint64_t seed, int32_t n,
                            const double *t_s, const double *pos_ned_m,
                            ws_wind_sample *out)
{
    ws_wind *w = NULL;
    ws_status rc;
    int32_t k;
    if (kind == 1) {
        ws_turb_params p;
        ws_turb_params_init(&p);
        p.seed = seed;
        p.form = WS_TURB_VON_KARMAN;
        p.height_m = 200.0;
        p.track_heading_rad = 0.5;
        p.advect_ned_mps[0] = -5.0;
        p.advect_ned_mps[1] = 2.0;
        rc = ws_wind_create_turb_mil(&p, &w, NULL);
    } else {
        ws_turb_field_params p;
        ws_turb_field_params_init(&p);
        p.seed = seed;
        p.n_modes = 64;
        p.advect_ned_mps[0] = 3.0;
        rc = ws_turb_field_preset(&p, WS_TURB_SEVERE, 250.0);
        if (rc == WS_OK)
            rc = ws_wind_create_turb_field(&p, &w, NULL);
    }
    for (k = 0; rc == WS_OK && k < n; k++)
        rc = ws_wind_sample_at(w, t_s[k], pos_ned_m + 3 * k, out + k);
    ws_wind_free(w);
    return rc;
}

/* The bad calls test_fortran.f90 makes, made from C: its code and message
 * must be these. */
ws_status wsft_bad_call(int32_t which, ws_error *err)
{
    ws_wind *w = NULL;
    ws_status rc;
    switch (which) {
    case 1: {                       /* MIL turbulence, span 0 */
        ws_turb_params p;
        ws_turb_params_init(&p);
        p.span_m = 0.0;
        rc = ws_wind_create_turb_mil(&p, &w, err);
        break;
    }
    case 2: {                       /* MIL turbulence, stale struct_size */
        ws_turb_params p;
        ws_turb_params_init(&p);
        p.struct_size -= 8;
        rc = ws_wind_create_turb_mil(&p, &w, err);
        break;
    }
    case 3: {                       /* spatial field, no modes */
        ws_turb_field_params p;
        ws_turb_field_params_init(&p);
        p.n_modes = 0;
        rc = ws_wind_create_turb_field(&p, &w, err);
        break;
    }
    case 4: {                       /* aircraft name the reader would cut */
        ws_aircraft ac;
        size_t n = 0;
        ws_aircraft_generic(&ac);
        strcpy(ac.name, "bad # name");
        rc = ws_aircraft_format(&ac, NULL, 0, &n, err);
        break;
    }
    default:
        return WS_E_INVALID;
    }
    ws_wind_free(w);
    return rc;
}
