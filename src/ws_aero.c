/*
 * ws_aero.c -- the built-in stability-derivative force model (the
 * appendix's form, Eq. 2.11) and thrust (Eq. 4.10-4.11 give its level).
 * The model itself is ws__aero_builtin in ws_aero_model.h; this file
 * gives it its two call signatures.
 */
#include "ws_sim.h"
#include "ws_aero_model.h"

int ws_force_builtin(void *user_data, const ws_force_in *in,
                     ws_force_out *out)
{
    double e;
    (void)user_data;
    if (!in || !out || !in->aircraft || !in->air || !in->state ||
        !in->controls)
        return 1;   /* the sim reports WS_E_CALLBACK */
    e = in->aircraft->thrust_incidence_rad;
    ws__aero_builtin(in, out, cos(e), sin(e));
    return 0;
}

int ws__force_builtin_pre(void *thrust_dir, const ws_force_in *in,
                          ws_force_out *out)
{
    const double *d = (const double *)thrust_dir;
    ws__aero_builtin(in, out, d[0], d[1]);
    return 0;
}
