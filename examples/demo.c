/*
 * demo.c -- `make demo`: fly the generic transport for 60 s through a
 * headwind-to-tailwind shear with a downdraft, with and without the
 * wind-gradient terms, and print a summary.  Needs only the C library.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "windshear.h"

#define DEG (3.14159265358979323846 / 180.0)

/* 15 m/s headwind turning into a 15 m/s tailwind over 3 km (heading
 * north), with a 6 m/s downdraft in the middle: a microburst's profile. */
static int shear(void *ud, double t, const double X[3], ws_wind_sample *o)
{
    double s = (X[0] - 2500.0) / 1500.0, c = cosh(s);
    (void)ud; (void)t;
    memset(o, 0, sizeof *o);
    o->wind_ned_mps[0] = 15.0 * tanh(s);
    o->grad_ned_ps[0] = 15.0 / 1500.0 / (c * c);
    o->wind_ned_mps[2] = 6.0 / (c * c);
    o->grad_ned_ps[6] = -12.0 * tanh(s) / (c * c) / 1500.0;
    return 0;
}

static int fly(int gradients, double *hmin, double *vmin)
{
    ws_sim_config cfg;
    ws_aircraft ac;
    ws_wind *w = NULL;
    ws_sim *sim = NULL;
    ws_state x;
    ws_controls u;
    ws_error err;
    int n, rc;
    ws_sim_config_init(&cfg);
    if (!gradients)
        ws_sim_config_case(&cfg, 'E');
    cfg.field_elevation_m = 1600.0;   /* Denver, the JAWS site */
    ws_aircraft_generic(&ac);
    rc = ws_wind_create_callback(shear, NULL, &w, &err);
    if (rc == WS_OK)
        rc = ws_sim_create(&cfg, &ac, w, &sim, &err);
    if (rc != WS_OK) {
        fprintf(stderr, "demo: %s\n", err.message);
        ws_wind_free(w);
        return 1;
    }
    memset(&x, 0, sizeof x);
    x.vel_air_body_mps[0] = 70.0;
    x.vel_air_body_mps[2] = 70.0 * tan(7.2 * DEG);
    x.euler_rad[1] = 4.2 * DEG;
    x.pos_ned_m[2] = -600.0;
    x.thrust_N = 70000.0;
    memset(&u, 0, sizeof u);
    u.thrust_cmd = x.thrust_N;
    ws_sim_set_state(sim, &x);
    *hmin = 600.0;
    *vmin = 70.0;
    for (n = 0; n < 3000; n++) {
        ws_air_data ad;
        rc = ws_step(sim, 0.02, &u);
        if (rc != WS_OK)
            break;
        ws_sim_get_state(sim, &x);
        ws_sim_air_data(sim, &u, &ad);
        if (-x.pos_ned_m[2] < *hmin) *hmin = -x.pos_ned_m[2];
        if (ad.airspeed_mps < *vmin) *vmin = ad.airspeed_mps;
    }
    ws_sim_free(sim);
    ws_wind_free(w);
    if (rc < 0) {
        fprintf(stderr, "demo: step failed\n");
        return 1;
    }
    return 0;
}

int main(void)
{
    double h1, v1, h2, v2;
    printf("libwindshear %s demo: generic transport, 60 s through a shear\n",
           ws_version_string());
    if (fly(1, &h1, &v1) || fly(0, &h2, &v2))
        return 1;
    printf("  with the wind-shear terms (Case A): min height %6.1f m, min airspeed %5.1f m/s\n", h1, v1);
    printf("  uncorrected equations   (Case E): min height %6.1f m, min airspeed %5.1f m/s\n", h2, v2);
    return 0;
}
