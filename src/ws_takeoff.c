/*
 * ws_takeoff.c -- the takeoff scenario of Chang (1985) Ch. IV-3 and V-1
 * (Fig. 4.8, 5.4-5.7): ground roll on a two-leg gear model with rolling
 * friction, the thrust law of Eq. 4.9 up to 65 kt and the thrust held
 * after that, rotation to 10 deg at 3 deg/s, climb-out at that attitude.
 * The gear acts through a force callback wrapping ws_force_builtin.
 * Choices the text leaves open are derived in doc/theory-control.md.
 */
#include "ws_scenario_int.h"

#include <string.h>

#define FT 0.3048
#define DEG (WS_PI / 180.0)

/* ---- gear ------------------------------------------------------------ */
typedef struct leg_out {
    double normal_N;          /* >= 0 */
    double force_body_N[3];
    double moment_body_Nm[3];
} leg_out;

/* The body point r = (x, y, strut_z) of leg j: 0 nose, 1 left main,
 * 2 right main.  The one place the leg geometry is written. */
static void leg_point(const ws_gear *g, int j, double r[3])
{
    double ht = 0.5 * g->main_track_m;
    r[0] = j == 0 ? g->nose_x_m : g->main_x_m;
    r[1] = j == 0 ? 0.0 : j == 1 ? -ht : ht;
    r[2] = g->strut_z_m;
}

/* Compression of the strut at body point r, m: the depth of its wheel
 * below the runway plane Z_E = 0 (> 0 compressed). */
static double leg_compression(const ws_state *st, const double L[9],
                              const double r[3])
{
    double rE[3];
    ws__mat3t_vec(L, r, rE);
    return st->pos_ned_m[2] + rE[2];
}

/* Leg j with stiffness k, damping c.  VE: inertial velocity of the cg. */
static void leg_force(const ws_gear *g, int j, double k, double c,
                      double steer, const ws_state *st, const double L[9],
                      const double VE[3], leg_out *o)
{
    double r[3], wr[3], vP[3], comp, N, hx[2], hl, lat[2];
    double vroll, vside, FE[3], FB[3];
    memset(o, 0, sizeof *o);
    leg_point(g, j, r);
    comp = leg_compression(st, L, r);
    if (comp <= 0.0)
        return;
    ws__cross(st->omega_body_radps, r, wr);
    ws__mat3t_vec(L, wr, vP);
    vP[0] += VE[0];
    vP[1] += VE[1];
    vP[2] += VE[2];
    N = k * comp + c * vP[2];
    if (N <= 0.0)
        return;
    /* wheel heading: the body x axis projected on the runway (row 0 of
     * L_BE holds its F_E components) */
    hx[0] = L[0];
    hx[1] = L[1];
    hl = sqrt(hx[0] * hx[0] + hx[1] * hx[1]);
    if (hl < 1e-9)
        return;
    hx[0] /= hl;
    hx[1] /= hl;
    if (steer != 0.0) { /* a steered wheel rolls along heading + steer */
        double cs = cos(steer), sn = sin(steer), h0 = hx[0];
        hx[0] = h0 * cs - hx[1] * sn;
        hx[1] = hx[1] * cs + h0 * sn;
    }
    lat[0] = -hx[1];
    lat[1] = hx[0];
    vroll = vP[0] * hx[0] + vP[1] * hx[1];
    vside = vP[0] * lat[0] + vP[1] * lat[1];
    /* smooth signs keep the right-hand side continuous at rest */
    {
        double fr = -g->mu_roll * N * tanh(vroll / 0.5);
        double fs = -g->mu_side * N *
                    tanh(vside / (g->side_speed_ref_mps > 0.0
                                      ? g->side_speed_ref_mps
                                      : 0.3));
        FE[0] = fr * hx[0] + fs * lat[0];
        FE[1] = fr * hx[1] + fs * lat[1];
        FE[2] = -N;
    }
    ws__mat3_vec(L, FE, FB);
    o->normal_N = N;
    memcpy(o->force_body_N, FB, sizeof FB);
    ws__cross(r, FB, o->moment_body_Nm);
}

/* Split the total stiffness and damping so that the legs share the weight
 * in moment balance about the cg at zero pitch: k_n x_n + k_m x_m = 0
 * (k_m for both mains together, half each). */
static double nose_share(const ws_gear *g)
{
    double wb = g->nose_x_m - g->main_x_m;
    return wb > 0.0 ? -g->main_x_m / wb : 0.5;
}

/* legs: 0 nose, 1 left main, 2 right main */
static void gear_all(const ws_gear *g, double steer, const ws_state *st,
                     const double W[3], leg_out legs[3])
{
    double L[9], VE[3], fn = nose_share(g);
    ws_dcm_body_from_ned(st->euler_rad, L);
    ws__mat3t_vec(L, st->vel_air_body_mps, VE);
    VE[0] += W[0];
    VE[1] += W[1];
    VE[2] += W[2];
    leg_force(g, 0, g->stiffness_Npm * fn, g->damping_Nspm * fn, steer, st,
              L, VE, &legs[0]);
    leg_force(g, 1, 0.5 * g->stiffness_Npm * (1.0 - fn),
              0.5 * g->damping_Nspm * (1.0 - fn), 0.0, st, L, VE, &legs[1]);
    leg_force(g, 2, 0.5 * g->stiffness_Npm * (1.0 - fn),
              0.5 * g->damping_Nspm * (1.0 - fn), 0.0, st, L, VE, &legs[2]);
}

int ws__gear_force(void *user_data, const ws_force_in *in,
                   ws_force_out *out)
{
    const ws__gear_ctx *gc = user_data;
    leg_out legs[3];
    int rc, i, j;
    rc = ws_force_builtin(NULL, in, out);
    if (rc != 0)
        return rc;
    gear_all(gc->gear, gc->nose_steer_rad, in->state,
             in->air->wind.wind_ned_mps, legs);
    for (j = 0; j < 3; j++)
        for (i = 0; i < 3; i++) {
            out->force_body_N[i] += legs[j].force_body_N[i];
            out->moment_body_Nm[i] += legs[j].moment_body_Nm[i];
        }
    return 0;
}

void ws__gear_loads(const ws_gear *g, const ws_state *x,
                    const double wind_ned_mps[3], double *nose_N,
                    double *main_N)
{
    leg_out legs[3];
    gear_all(g, 0.0, x, wind_ned_mps, legs);
    if (nose_N)
        *nose_N = legs[0].normal_N;
    if (main_N)
        *main_N = legs[1].normal_N + legs[2].normal_N;
}

double ws__gear_compression(const ws_gear *g, const ws_state *x)
{
    double L[9], r[3], c, cmax = -HUGE_VAL;
    int j;
    ws_dcm_body_from_ned(x->euler_rad, L);
    for (j = 0; j < 3; j++) {
        leg_point(g, j, r);
        c = leg_compression(x, L, r);
        if (c > cmax)
            cmax = c;
    }
    return cmax;
}

/* ---- liftoff ---------------------------------------------------------
 * Geometric, not by force: leg_force gives N = 0 also while a strut is
 * still compressed and extending (the damper cancels the spring), and a
 * frame that falls in such a rebound is no liftoff.  The wheels are clear
 * when the largest compression is <= 0; the clearance is a liftoff once
 * the lowest wheel is clear_m above the runway with no wheel back on it
 * in between, and the liftoff point is where that clearance began
 * (interpolated linearly in the compression between the last frame on
 * the runway and the first clear one).  A clearance that ends on the
 * runway before clear_m is a hop of the roll.  The margin makes the
 * liftoff well conditioned: near the liftoff speed lift balances the
 * weight and a wheel can skim the runway within a millimetre for seconds,
 * where an exact zero crossing, and what follows from it, hang on the
 * host frame (doc/theory-control.md section 6). */
void ws__liftoff_init(ws__liftoff *d, double clear_m, double touch_m,
                      double graze_s)
{
    memset(d, 0, sizeof *d);
    d->clear_m = clear_m;
    d->touch_m = touch_m;
    d->graze_s = graze_s;
    d->state = WS__LO_ON_WHEELS;
    d->t = d->s = d->V = NAN;
}

int ws__liftoff_update(ws__liftoff *d, double t, double s, double V,
                       double comp_m)
{
    int ev = WS__LO_EV_NONE;
    const int on = comp_m > 0.0; /* NaN counts as clear: never happens */
    if (d->state == WS__LO_ON_WHEELS && !on) {
        double a = 0.0; /* the crossing, as a fraction of the frame */
        if (d->have_prev && d->prev_c > 0.0) {
            a = d->prev_c / (d->prev_c - comp_m); /* in (0, 1] */
            d->t = d->prev_t + a * (t - d->prev_t);
            d->s = d->prev_s + a * (s - d->prev_s);
            d->V = d->prev_V + a * (V - d->prev_V);
        } else {   /* clear at the first frame */
            d->t = t;
            d->s = s;
            d->V = V;
        }
        d->state = WS__LO_CLEAR;
        ev = WS__LO_EV_CLEARED;
    } else if (d->state == WS__LO_CLEAR && on) {
        /* back on the runway: a graze while shallower than touch_m and
         * shorter than graze_s, else a hop and the clearance is over */
        if (!d->grazing) {
            double a = 1.0;
            if (d->have_prev && !(d->prev_c > 0.0))
                a = -d->prev_c / (comp_m - d->prev_c); /* in [0, 1) */
            d->grazing = 1;
            d->graze_t = d->have_prev ? d->prev_t + a * (t - d->prev_t) : t;
        }
        if (comp_m > d->touch_m || t - d->graze_t > d->graze_s) {
            d->state = WS__LO_ON_WHEELS;
            d->grazing = 0;
            d->n_hops++;
            d->t = d->s = d->V = NAN;
            ev = WS__LO_EV_HOP;
        }
    } else if (d->state == WS__LO_AIRBORNE && on) {
        ev = WS__LO_EV_CONTACT;
    }
    if (d->state == WS__LO_CLEAR && !on)
        d->grazing = 0;
    if (d->state == WS__LO_CLEAR && -comp_m >= d->clear_m) {
        d->state = WS__LO_AIRBORNE;
        ev = WS__LO_EV_LIFTOFF;
    }
    d->have_prev = 1;
    d->prev_t = t;
    d->prev_s = s;
    d->prev_V = V;
    d->prev_c = comp_m;
    return ev;
}

/* ---- preparation ------------------------------------------------------ */
ws_status ws__takeoff_prepare(ws_scenario *sc, ws_error *err)
{
    ws_scenario_spec *p = &sc->spec;
    double dl, g0, g1, th0, th1, target = p->rotate_pitch_rad;
    ws_trim_spec ts;
    ws_trim_result tr;
    ws_status rc;
    int it;
    /* Fig. 5.4: the reference liftoff point is z0/tan(10 deg) before the
     * centre, the brake-release point a reference ground run before it */
    dl = p->path.z0_m / tan(p->ref_climb_rad);
    sc->origin[0] = sc->center[0] - sc->e[0] * (dl + p->ref_ground_run_m);
    sc->origin[1] = sc->center[1] - sc->e[1] * (dl + p->ref_ground_run_m);
    sc->start[0] = sc->origin[0];
    sc->start[1] = sc->origin[1];
    sc->start[2] = 0.0;
    if (p->gear.struct_size == 0)
        ws_gear_init(&p->gear, sc->ac.mass_kg);
    if (!(p->gear.stiffness_Npm > 0.0) || !(p->gear.damping_Nspm >= 0.0) ||
        !(p->gear.nose_x_m > 0.0) || !(p->gear.main_x_m < 0.0) ||
        !(p->gear.strut_z_m > 0.0) || !(p->gear.mu_roll >= 0.0) ||
        !(p->gear.main_track_m >= 0.0) ||
        !(p->gear.mu_side >= 0.0) || !(p->gear.side_speed_ref_mps >= 0.0))
        return ws__error(err, WS_E_RANGE, "gear parameters out of range "
                         "(need nose_x > 0 > main_x, stiffness > 0, "
                         "strut_z > 0, friction and damping >= 0)");
    /* the static compression m g / k must leave the cg above the runway,
     * else the aircraft starts with its body on the ground */
    {
        double gz = p->sim.gravity_mps2 > 0.0 ? p->sim.gravity_mps2 : WS_G0;
        if (!(sc->ac.mass_kg * gz / p->gear.stiffness_Npm <
              0.9 * p->gear.strut_z_m))
            return ws__error(err, WS_E_RANGE, "gear too soft: static "
                             "compression %.2f m of a %.2f m strut (raise "
                             "stiffness_Npm)",
                             sc->ac.mass_kg * gz / p->gear.stiffness_Npm,
                             p->gear.strut_z_m);
    }

    /* The stabilizer: trimmed for the climb-out reference, a steady climb
     * at rotate_pitch and climb_speed_ref in still air.  theta(gamma) is
     * monotonic near the solution; a secant on gamma finds it. */
    ws_trim_spec_init(&ts);
    ts.airspeed_mps = p->climb_speed_ref_mps;
    ts.track_rad = sc->psi_track;
    ts.pos_ned_m[0] = sc->origin[0];
    ts.pos_ned_m[1] = sc->origin[1];
    ts.pos_ned_m[2] = -150.0;
    ts.trim_surface = sc->trim_surface;
    g0 = 4.0 * DEG;
    g1 = 7.0 * DEG;
    ts.gamma_rad = g0;
    if ((rc = ws__trim(&sc->ac, &p->sim, &ts, &tr, err, 1)) != WS_OK)
        return rc;
    th0 = tr.theta_rad - target;
    for (it = 0; it < 30; it++) {
        ts.gamma_rad = g1;
        if ((rc = ws__trim(&sc->ac, &p->sim, &ts, &tr, err, 1)) != WS_OK)
            return rc;
        th1 = tr.theta_rad - target;
        if (fabs(th1) < 1e-7)
            break;
        if (th1 == th0)
            break;
        {
            double gn = g1 - th1 * (g1 - g0) / (th1 - th0);
            g0 = g1;
            th0 = th1;
            g1 = gn;
        }
        if (fabs(g1) > 30.0 * DEG)
            return ws__error(err, WS_E_NOCONVERGE,
                             "no steady climb at %.1f deg pitch and %.1f m/s",
                             target / DEG, p->climb_speed_ref_mps);
    }
    if (fabs(tr.theta_rad - target) > 1e-4)
        return ws__error(err, WS_E_NOCONVERGE,
                         "climb-out reference trim did not converge");
    sc->trim = tr;
    sc->zdot_trim = 0.0;
    sc->time_limit_s = p->time_limit_s > 0.0 ? p->time_limit_s : 300.0;
    return WS_OK;
}

/* Nose-wheel steering on the roll (see the flight loop). */
#define GS_DIST 100.0             /* m to regain the centreline      */
#define GS_LEAD 4.0               /* s of side speed led             */
#define GS_GAIN 1.5               /* wheel angle per heading error   */
#define GS_MAX (7.0 * WS_PI / 180.0) /* steering limit at speed       */

/* ---- the flight ------------------------------------------------------- */
ws_status ws__takeoff_fly(ws_scenario *sc)
{
    const ws_scenario_spec *p = &sc->spec;
    const ws_gear *gear = &p->gear;
    const double g = p->sim.gravity_mps2 > 0.0 ? p->sim.gravity_mps2 : WS_G0;
    const double tref = tan(p->ref_climb_rad);
    ws_scenario_results *r = &sc->res;
    ws__traj *traj = &sc->traj[0];
    ws_sim *sim = NULL;
    ws_autopilot ap;
    ws_controls u;
    ws_state x, xd;
    ws_air_data air;
    ws_control_input in;
    ws__frame f;
    ws_error err;
    ws_status rc;
    ws__gear_ctx gctx;
    double row[WS_TRAJ_NCOLS], W[3] = {0.0, 0.0, 0.0}, L[9], VA[3];
    r->min_height_m = NAN;
    double h_static;
    /* flying: the flight law engaged (at the liftoff); lo: the liftoff
     * detector (doc/theory-control.md section 6) */
    int rotating = 0, flying = 0, held = 0, mode = 0, passed50 = 0, lo_ev;
    ws__liftoff lo;
    int32_t outcome = WS_OUTCOME_FAILED;

    rc = ws_sim_create(&p->sim, &sc->ac, sc->wind, &sim, &err);
    if (rc != WS_OK) {
        ws__scn_fail(sc, "sim: %s", err.message);
        return rc;
    }
    gctx.gear = gear;
    gctx.nose_steer_rad = 0.0;
    if ((rc = ws_sim_set_force_model(sim, ws__gear_force, &gctx)) != WS_OK) {
        ws__scn_fail(sc, "gear force model: %s", ws_strerror(rc));
        ws_sim_free(sim);
        return rc;
    }
    /* at rest on the gear: static compression m g / k */
    h_static = gear->strut_z_m - sc->ac.mass_kg * g / gear->stiffness_Npm;
    memset(&x, 0, sizeof x);
    x.pos_ned_m[0] = sc->origin[0];
    x.pos_ned_m[1] = sc->origin[1];
    x.pos_ned_m[2] = -h_static;
    x.euler_rad[2] = sc->psi_track;
    if (sc->wind) {
        ws_wind_sample ws;
        rc = ws_wind_sample_at(sc->wind, 0.0, x.pos_ned_m, &ws);
        if (rc != WS_OK) {
            ws__scn_fail(sc, "wind at brake release: %s", ws_strerror(rc));
            ws_sim_free(sim);
            return rc;
        }
        memcpy(W, ws.wind_ned_mps, sizeof W);
    }
    {
        double VAE[3];
        VAE[0] = sc->e[0] * p->initial_speed_mps - W[0];
        VAE[1] = sc->e[1] * p->initial_speed_mps - W[1];
        VAE[2] = 0.0 - W[2];
        ws_dcm_body_from_ned(x.euler_rad, L);
        ws__mat3_vec(L, VAE, VA);
        memcpy(x.vel_air_body_mps, VA, sizeof VA);
    }
    x.thrust_N = sc->ac.thrust_min_N;
    /* the end figures come from the last frame: if the very first
     * evaluation fails there is none, and the flight ends where it
     * started (at brake release, on the gear, not sinking) */
    memset(&f, 0, sizeof f);
    f.h = h_static;
    if ((rc = ws__scn_start(sc, sim, &x, &ap)) != WS_OK) {
        ws_sim_free(sim);
        return rc;
    }
    ap.trim = sc->trim.controls;
    ap.theta_ref_rad = p->rotate_pitch_rad;
    ap.phi_ref_rad = 0.0;
    ap.psi_ref_rad = sc->psi_track;
    /* Ch. IV-3: the thrust law drives the airspeed toward 65 kt, then the
     * thrust is held */
    ap.airspeed_ref_mps = p->thrust_law_speed_mps;
    ap.pitch_mode = WS_PITCH_ATTITUDE;
    ap.theta_cmd_rad = 0.0;
    ap.theta_cmd_rate_radps = 0.0;
    ap.thrust_mode = WS_THRUST_LAW;
    /* Ch. IV-3: "about 75 percent of maximum thrust" during the roll */
    ap.thrust_max_N = sc->ac.thrust_min_N +
                      p->takeoff_thrust_max_ratio *
                          (sc->ac.thrust_max_N - sc->ac.thrust_min_N);
    ap.gains.kE_theta = p->rotate_pitch_gain;
    u = ap.trim;
    u.thrust_cmd = 0.0;
    ws_control_input_init(&in);
    /* the liftoff margin: the static compression d_s = m g / k (0.25 m
     * with ws_gear_init); a graze: shallower than d_s / 20 and shorter
     * than half the gear's period, pi sqrt(m / k) */
    ws__liftoff_init(&lo, gear->strut_z_m - h_static,
                     0.05 * (gear->strut_z_m - h_static),
                     WS_PI * sqrt(sc->ac.mass_kg / gear->stiffness_Npm));

    for (;;) {
        double zr, yr, nose_N, main_N, dz, d_lift, comp;
        if ((rc = ws_sim_get_state(sim, &x)) != WS_OK)
            break;
        rc = ws_derivatives(sim, &x, &u, &xd, &air);
        if (rc != WS_OK) {
            outcome = rc == WS_E_OUTSIDE ? WS_OUTCOME_LEFT_FIELD
                                         : WS_OUTCOME_FAILED;
            if (outcome == WS_OUTCOME_FAILED)
                ws__scn_fail(sc, "t = %.2f s: %s", x.time_s,
                             ws_sim_errmsg(sim));
            rc = WS_OK;
            break;
        }
        ws__scn_frame(sc, &x, &xd, &air, g, &f);
        ws__gear_loads(gear, &x, air.wind.wind_ned_mps, &nose_N, &main_N);
        comp = ws__gear_compression(gear, &x);
        lo_ev = ws__liftoff_update(&lo, x.time_s, f.s, f.V, comp);

        /* ---- phase logic -------------------------------------------- */
        /* "increased through the thrust control law until the aircraft
         * accelerates to 65 knots of airspeed.  The thrust, which is about
         * 75 percent of maximum thrust, is then held" (Ch. IV-3).  In still
         * air the law has brought the engines to the roll's limit by then
         * (99.9 %) and the thrust is held where it is.  A headwind gives
         * 65 kt of airspeed before the engines have spooled up (and the
         * law, which aims at 65 kt, would not spool them further): then
         * the engines go on to the roll's limit and stay there. */
        if (!held && f.V >= p->thrust_law_speed_mps) {
            held = 1;
            if (x.thrust_N >= ap.thrust_max_N -
                                  0.01 * (ap.thrust_max_N - sc->ac.thrust_min_N)) {
                ap.thrust_mode = WS_THRUST_HOLD;
                r->thrust_ratio_hold = x.thrust_N / sc->ac.thrust_max_N;
            } else {
                ap.thrust_mode = WS_THRUST_FULL;   /* to ap.thrust_max_N */
                r->thrust_ratio_hold = ap.thrust_max_N / sc->ac.thrust_max_N;
            }
        }
        if (!rotating && f.V >= p->rotate_speed_mps) {
            rotating = 1;
            mode = 2;
            ap.theta_cmd_rad = p->rotate_pitch_rad;
            ap.theta_cmd_rate_radps = p->rotate_rate_radps;
        }
        if (!flying && lo_ev == WS__LO_EV_LIFTOFF) {
            /* the liftoff: the flight law takes over, also if that comes
             * before the rotation speed (then the rotation starts now) */
            flying = 1;
            if (!rotating) {
                rotating = 1;
                mode = 2;
                ap.theta_cmd_rad = p->rotate_pitch_rad;
                ap.theta_cmd_rate_radps = p->rotate_rate_radps;
            }
            /* airborne: Eq. 4.6 with the Table 4.2 takeoff gains, theta_N
             * the 10 deg attitude and Zdot_R the climb of the climb-out
             * reference trim (its sink-rate term damps the phugoid) */
            ap.gains.kE_theta = sc->gains.kE_theta;
            ap.pitch_mode = WS_PITCH_PATH;
            ap.theta_ref_rad = p->rotate_pitch_rad;
        }
        if (lo_ev == WS__LO_EV_LIFTOFF) {
            /* where the clearance that lasted began */
            r->liftoff_distance_m = lo.s;
            r->liftoff_airspeed_mps = lo.V;
            r->liftoff_time_s = lo.t;
        }
        /* lateral reference: back to the centreline over at least 1 km on
         * the ground; airborne, hold the track (as in a go-around) */
        d_lift = p->ref_ground_run_m - f.s;
        ws_reference_rates(0.0, f.y, d_lift > 1000.0 ? d_lift : 1000.0, f.vg,
                           p->ref_dmin_m, &zr, &yr);
        if (flying)
            yr = 0.0;
        in.sink_rate_mps = f.zdot;
        in.sink_rate_ref_mps =
            flying ? -f.vg * tan(sc->trim.theta_rad - sc->trim.alpha_rad)
                     : f.zdot; /* on the ground: attitude only */
        in.side_speed_mps = f.ydot;
        in.side_speed_ref_mps = yr;
        /* Ground steering: a heading command that brings the cg back to
         * the centreline over about GS_DIST m (led by GS_LEAD s of side
         * speed); the nose wheel, while loaded, turned GS_GAIN times the
         * heading error within +-GS_MAX, and the rudder's heading term
         * aimed at it until liftoff.  The rudder law alone, with its
         * airborne calibration, let crosswinds carry the main wheels off
         * a 45 m runway (doc/validation.md, Table 5.2). */
        {
            double dpsi = ws__wrap_pi(x.euler_rad[2] - sc->psi_track);
            double hcmd = -atan((f.y + GS_LEAD * f.ydot) / GS_DIST);
            double st = GS_GAIN * (hcmd - dpsi);
            st = nose_N <= 0.0 ? 0.0
                 : st > GS_MAX ? GS_MAX : (st < -GS_MAX ? -GS_MAX : st);
            if (st != gctx.nose_steer_rad) {
                gctx.nose_steer_rad = st;
                ws__sim_force_changed(sim);  /* the RHS jumps: CVODE restarts */
            }
            /* on the wheels the rudder's heading term aims at the same
             * heading command; airborne it holds the track */
            ap.psi_ref_rad = flying ? sc->psi_track
                                      : ws__wrap_pi(sc->psi_track + hcmd);
        }
        memcpy(in.euler_rad, x.euler_rad, sizeof in.euler_rad);
        in.airspeed_mps = f.V;
        in.airspeed_dot_mps2 = f.Vdot;
        in.thrust_N = x.thrust_N;
        in.thrust_rate_Nps = x.thrust_rate_Nps;
        if ((rc = ws_autopilot_update(&ap, &in, p->dt_s, &u)) != WS_OK) {
            ws__scn_fail(sc, "autopilot update failed at t = %.2f s",
                         x.time_s);
            break;
        }
        dz = f.h - h_static -
             (f.s > p->ref_ground_run_m ? (f.s - p->ref_ground_run_m) * tref
                                        : 0.0);
        ws__scn_fill_row(&x, &air, &f, &u, dz, mode, row);
        if ((rc = ws__scn_push(traj, row)) != WS_OK) {
            ws__scn_fail(sc, "out of memory for the trajectory");
            break;
        }
        /* the lowest point after first passing 50 ft: a sink after
         * liftoff (Fig. 5.5) */
        if (f.h - h_static >= 50.0 * FT)
            passed50 = 1;
        if (passed50 && (isnan(r->min_height_m) ||
                         f.h - h_static < r->min_height_m))
            r->min_height_m = f.h - h_static;
        if (isnan(r->ffactor_peak) || f.F > r->ffactor_peak)
            r->ffactor_peak = f.F;

        /* ---- end conditions ----------------------------------------- */
        if (lo_ev == WS__LO_EV_CONTACT) {
            /* a wheel back on the runway after the liftoff */
            outcome = WS_OUTCOME_GROUND_CONTACT;
            break;
        }
        if (f.h - h_static >= p->end_height_m) {
            outcome = WS_OUTCOME_CLIMB_OUT;
            break;
        }
        if (lo.state == WS__LO_ON_WHEELS && f.s > p->takeoff_runway_m) {
            outcome = WS_OUTCOME_NO_LIFTOFF;
            break;
        }
        /* how far a main wheel gets from the centreline on the wheels:
         * beyond runway_half_width_m the roll has left the runway's side.
         * Reported, not an end condition: the dissertation's takeoffs are
         * judged by their climb, and its runway has no edges. */
        if (lo.state == WS__LO_ON_WHEELS) {
            double off = fabs(f.y) + 0.5 * gear->main_track_m;
            if (isnan(r->roll_max_offset_m) || off > r->roll_max_offset_m)
                r->roll_max_offset_m = off;
        }
        if (x.time_s >= sc->time_limit_s) {
            outcome = WS_OUTCOME_TIME_LIMIT;
            break;
        }
        rc = ws_step(sim, p->dt_s, &u);
        if (rc == WS_OK)
            continue;
        if (rc == WS_EVENT_GROUND || rc == WS_E_BELOW_GROUND) {
            outcome = WS_OUTCOME_GROUND_CONTACT;
            rc = WS_OK;
            break;
        }
        if (rc == WS_EVENT_LEFT_FIELD || rc == WS_E_OUTSIDE) {
            outcome = WS_OUTCOME_LEFT_FIELD;
            rc = WS_OK;
            break;
        }
        ws__scn_fail(sc, "ws_step at t = %.2f s: %s", x.time_s,
                     ws_sim_errmsg(sim));
        outcome = WS_OUTCOME_FAILED;
        rc = WS_OK;
        break;
    }
    ws_sim_free(sim);
    if (rc != WS_OK)
        return rc;
    /* the wheels were clear at the end, by less than the margin: that
     * clearance is the liftoff (a flight that leaves the field or runs
     * out of time just after it) */
    if (lo.state == WS__LO_CLEAR) {
        r->liftoff_distance_m = lo.s;
        r->liftoff_airspeed_mps = lo.V;
        r->liftoff_time_s = lo.t;
    }

    sc->outcome[0] = outcome;
    r->outcome = outcome;
    r->n_flights = 1;
    r->severity = WS_SEVERITY_NONE;
    r->end_time_s = x.time_s;
    r->end_x_m = f.s;
    r->end_y_m = f.y;
    r->end_height_m = f.h - h_static;
    r->end_sink_rate_mps = f.zdot;
    if ((rc = ws__scn_ffactor_1km(sc, traj, &r->ffactor_1km_peak)) != WS_OK)
        return rc;
    /* climb-out figures: means over the last 20 s of airborne frames */
    if (lo.state != WS__LO_ON_WHEELS && traj->n > 1) {
        double tend = traj->rows[(size_t)(traj->n - 1) * WS_TRAJ_NCOLS];
        double sg = 0.0, sr = 0.0, sv = 0.0, st = 0.0;
        int32_t k, n = 0;
        for (k = traj->n - 1; k >= 0; k--) {
            const double *rw = traj->rows + (size_t)k * WS_TRAJ_NCOLS;
            if (rw[WS_TRAJ_T] < tend - 20.0 ||
                rw[WS_TRAJ_T] < r->liftoff_time_s)
                break;
            sg += atan2(-rw[WS_TRAJ_SINK_RATE], rw[WS_TRAJ_GROUNDSPEED]);
            sr += -rw[WS_TRAJ_SINK_RATE];
            sv += rw[WS_TRAJ_AIRSPEED];
            st += rw[WS_TRAJ_THETA];
            n++;
        }
        if (n > 0) {
            r->climb_angle_rad = sg / n;
            r->climb_rate_mps = sr / n;
            r->climb_airspeed_mps = sv / n;
            r->climb_theta_rad = st / n;
        }
    }
    return WS_OK;
}
