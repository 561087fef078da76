/*
 * ws_control.c -- the automatic control laws of Chang (1985) Eq. 4.6-4.11
 * with the Table 4.2 gains, the reference sink/side speeds toward the
 * touchdown point, the go-around cone test and the severity classes of
 * Ch. V-1.  Unit conversions and sign conventions are derived in
 * doc/theory-control.md.
 */
#include "ws_internal.h"

#include <ctype.h>
#include <string.h>

#define FT 0.3048
#define LBF 4.4482216152605
#define DEG (WS_PI / 180.0)

/* One Table 4.2 column in the printed English units:
 * rad/(ft/s), rad/rad, ..., (lbf/s)/(ft/s). */
typedef struct gain_column {
    double e_zdot, e_theta, r_ydot, r_psi, a_ydot, a_phi, t_xdot;
} gain_column;

static const gain_column TABLE42_PA = {-0.003, 0.1, -0.03, -0.1, -0.00003,
                                       -0.06, -68.5};
static const gain_column TABLE42_STOL = {-0.01, 0.2, -0.017, -0.05,
                                         -0.00003, -0.08, -17.1};
static const gain_column TABLE42_EJ = {-0.003, 0.1, -0.002, -0.006,
                                       -0.00003, -0.08, -23.6};
static const gain_column TABLE42_PA_TO = {-0.003, 0.1, -0.03, -0.1,
                                          -0.00003, -0.06, -30.8};

static void gains_from_column(const gain_column *c, ws_control_gains *g)
{
    memset(g, 0, sizeof *g);
    g->struct_size = (uint32_t)sizeof *g;
    /* rad per ft/s -> rad per m/s: a rate of 1 m/s is 1/0.3048 ft/s */
    g->kE_zdot = c->e_zdot / FT;
    g->kE_theta = c->e_theta;
    g->kR_ydot = c->r_ydot / FT;
    g->kR_psi = c->r_psi;
    g->kA_ydot = c->a_ydot / FT;
    g->kA_phi = c->a_phi;
    /* (lbf/s) per (ft/s) -> (N/s) per (m/s) */
    g->kT_xdot = c->t_xdot * LBF / FT;
}

void ws_control_gains_init(ws_control_gains *g)
{
    if (g)
        gains_from_column(&TABLE42_PA, g);
}

int ws__prefix_ci(const char *name, const char *prefix)
{
    size_t i;
    for (i = 0; prefix[i]; i++) {
        if (!name[i] || tolower((unsigned char)name[i]) !=
                            tolower((unsigned char)prefix[i]))
            return 0;
    }
    return 1;
}

ws_status ws_control_gains_table42(const char *aircraft_name, int32_t phase,
                                   ws_control_gains *out)
{
    const gain_column *c = NULL;
    if (!aircraft_name || !out)
        return WS_E_NULL;
    if (phase == WS_PHASE_APPROACH) {
        if (ws__prefix_ci(aircraft_name, "STOL"))
            c = &TABLE42_STOL;
        else if (ws__prefix_ci(aircraft_name, "EJ"))
            c = &TABLE42_EJ;
        else if (ws__prefix_ci(aircraft_name, "PA") ||
                 ws__prefix_ci(aircraft_name, "generic"))
            c = &TABLE42_PA;
    } else if (phase == WS_PHASE_TAKEOFF) {
        /* Table 4.2 has a takeoff column for the PA only */
        if (ws__prefix_ci(aircraft_name, "PA") ||
            ws__prefix_ci(aircraft_name, "generic"))
            c = &TABLE42_PA_TO;
    }
    if (!c)
        return WS_E_OPTION;
    gains_from_column(c, out);
    return WS_OK;
}

ws_status ws_approach_table41(const char *aircraft_name, double *airspeed_mps,
                              double *glide_slope_rad)
{
    const double kt = 1852.0 / 3600.0, deg = WS_PI / 180.0;
    double V, g;
    if (!aircraft_name)
        return WS_E_NULL;
    if (ws__prefix_ci(aircraft_name, "STOL")) {
        V = 70.0;
        g = 3.00;
    } else if (ws__prefix_ci(aircraft_name, "EJ")) {
        V = 147.0;
        g = 2.96;
    } else if (ws__prefix_ci(aircraft_name, "PA") ||
               ws__prefix_ci(aircraft_name, "generic")) {
        V = 136.0;
        g = 3.00;
    } else {
        return WS_E_OPTION;
    }
    if (airspeed_mps)
        *airspeed_mps = V * kt;
    if (glide_slope_rad)
        *glide_slope_rad = g * deg;
    return WS_OK;
}

void ws_control_input_init(ws_control_input *in)
{
    if (!in)
        return;
    memset(in, 0, sizeof *in);
    in->struct_size = (uint32_t)sizeof *in;
}

void ws_autopilot_reset(ws_autopilot *ap)
{
    if (!ap)
        return;
    ap->theta_target_rad = ap->theta_ref_rad;
    ap->thrust_level_cmd_N = 0.0;
    ap->started = 0;
    ap->target_mode = -1;
}

/* +1 when a positive deflection gives the moment sense Table 4.2's signs
 * assume (see ws_control_gains in windshear.h), -1 otherwise. */
static double sense_of(double derivative, int want_negative)
{
    if (derivative == 0.0)
        return 1.0;
    return ((derivative < 0.0) == (want_negative != 0)) ? 1.0 : -1.0;
}

ws_status ws_autopilot_init(ws_autopilot *ap, const ws_aircraft *ac,
                            const ws_control_gains *gains, ws_error *err)
{
    ws_autopilot a;
    if (!ap || !ac)
        return ws__error(err, WS_E_NULL, "autopilot or aircraft is NULL");
    memset(&a, 0, sizeof a);
    a.struct_size = (uint32_t)sizeof a;
    if (gains) {
        if (gains->struct_size != sizeof *gains)
            return ws__error(err, WS_E_VERSION,
                             "ws_control_gains.struct_size is %u, expected "
                             "%u (call ws_control_gains_init)",
                             (unsigned)gains->struct_size,
                             (unsigned)sizeof *gains);
        {
            /* explicit copy: walking a pointer across struct members is
             * undefined behaviour even when they are all doubles */
            const double k[7] = {gains->kE_zdot, gains->kE_theta,
                                 gains->kR_ydot, gains->kR_psi,
                                 gains->kA_ydot, gains->kA_phi,
                                 gains->kT_xdot};
            if (!ws__all_finite(k, 7))
                return ws__error(err, WS_E_NONFINITE, "non-finite gain");
        }
        a.gains = *gains;
    } else if (ws_control_gains_table42(ac->name, WS_PHASE_APPROACH,
                                        &a.gains) != WS_OK) {
        return ws__error(err, WS_E_OPTION,
                         "no Table 4.2 gains for aircraft '%.31s' "
                         "(pass gains explicitly)", ac->name);
    }
    if (!(ac->engine_tau_s > 0.0) || !isfinite(ac->engine_tau_s))
        return ws__error(err, WS_E_RANGE, "engine_tau_s must be > 0");
    if (!(ac->thrust_max_N > ac->thrust_min_N))
        return ws__error(err, WS_E_RANGE,
                         "thrust_max_N must exceed thrust_min_N");
    a.pitch_mode = WS_PITCH_PATH;
    a.thrust_mode = WS_THRUST_LAW;
    a.engine_mode = ac->engine_mode;
    a.elevator_min_rad = -20.0 * DEG;
    a.elevator_max_rad = 15.0 * DEG;
    a.aileron_max_rad = 20.0 * DEG;
    a.rudder_max_rad = 25.0 * DEG;
    a.thrust_min_N = ac->thrust_min_N;
    a.thrust_max_N = ac->thrust_max_N;
    a.engine_tau_s = ac->engine_tau_s;
    /* Table 4.2's signs: nose-up for a negative elevator (Cm_de < 0), a
     * positive rolling/yawing moment for a positive aileron/rudder. */
    a.sense_elevator = sense_of(ac->aero.Cmde, 1);
    a.sense_aileron = sense_of(ac->aero.Clda, 0);
    a.sense_rudder = sense_of(ac->aero.Cndr, 0);
    a.theta_cmd_rate_radps = 0.0;
    ws_autopilot_reset(&a);
    *ap = a;
    return WS_OK;
}

static double clampd(double x, double lo, double hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

/* The autopilot is a public struct the host may edit between frames
 * (modes, references, limits): every number in it is checked before it is
 * used, so a NaN gain or crossed limits are an error, not NaN or
 * out-of-limit controls with WS_OK. */
static ws_status check_autopilot(const ws_autopilot *ap)
{
    const ws_control_gains *g = &ap->gains;
    const ws_controls *tr = &ap->trim;
    const double v[28] = {
        g->kE_zdot, g->kE_theta, g->kR_ydot, g->kR_psi, g->kA_ydot,
        g->kA_phi, g->kT_xdot, tr->elevator_rad, tr->aileron_rad,
        tr->rudder_rad, tr->stabilizer_rad, tr->thrust_cmd,
        ap->theta_ref_rad, ap->phi_ref_rad, ap->psi_ref_rad,
        ap->airspeed_ref_mps, ap->theta_cmd_rad, ap->theta_cmd_rate_radps,
        ap->elevator_min_rad, ap->elevator_max_rad, ap->aileron_max_rad,
        ap->rudder_max_rad, ap->thrust_min_N, ap->thrust_max_N,
        ap->engine_tau_s, ap->sense_elevator, ap->sense_aileron,
        ap->sense_rudder};
    const double st[2] = {ap->theta_target_rad, ap->thrust_level_cmd_N};
    if (!ws__all_finite(v, 28) || !ws__all_finite(st, 2))
        return WS_E_NONFINITE;
    if (!(ap->elevator_min_rad <= ap->elevator_max_rad)
        || !(ap->aileron_max_rad >= 0.0) || !(ap->rudder_max_rad >= 0.0)
        || !(ap->thrust_min_N >= 0.0) /* as ws_aircraft_check */
        || !(ap->thrust_min_N <= ap->thrust_max_N)
        || !(ap->engine_tau_s > 0.0) || !(ap->theta_cmd_rate_radps >= 0.0)
        || fabs(ap->sense_elevator) != 1.0 || fabs(ap->sense_aileron) != 1.0
        || fabs(ap->sense_rudder) != 1.0)
        return WS_E_RANGE;
    return WS_OK;
}

ws_status ws_autopilot_update(ws_autopilot *ap_io, const ws_control_input *in,
                              double dt_s, ws_controls *out_io)
{
    double de, da, dr, dT, dT_hi, dT_lo, tc, zerr, yerr, phi, theta, psi;
    ws_status rc;
    /* The laws run on copies, committed only when every output is finite:
     * finite but extreme inputs (gains of 1e308, a lag of 1e-320 s) can
     * still overflow inside them. */
    ws_autopilot a, *ap = &a;
    ws_controls o, *out = &o;
    if (!ap_io || !in || !out_io)
        return WS_E_NULL;
    a = *ap_io;
    if (ap->struct_size != sizeof *ap || in->struct_size != sizeof *in)
        return WS_E_VERSION;
    if (!(dt_s > 0.0) || !isfinite(dt_s))
        return WS_E_RANGE;
    {
        /* every input field, copied (no pointer walk across members) */
        const double v[11] = {in->sink_rate_mps,    in->sink_rate_ref_mps,
                              in->side_speed_mps,   in->side_speed_ref_mps,
                              in->euler_rad[0],     in->euler_rad[1],
                              in->euler_rad[2],     in->airspeed_mps,
                              in->airspeed_dot_mps2, in->thrust_N,
                              in->thrust_rate_Nps};
        if (!ws__all_finite(v, 11))
            return WS_E_NONFINITE;
    }
    if (ap->pitch_mode < WS_PITCH_PATH || ap->pitch_mode > WS_PITCH_GO_AROUND)
        return WS_E_OPTION;
    if (ap->thrust_mode < WS_THRUST_LAW || ap->thrust_mode > WS_THRUST_FULL)
        return WS_E_OPTION;
    if (ap->engine_mode != WS_ENGINE_RATE
        && ap->engine_mode != WS_ENGINE_LEVEL)
        return WS_E_OPTION;
    if ((rc = check_autopilot(ap)) != WS_OK)
        return rc;
    phi = in->euler_rad[0];
    theta = in->euler_rad[1];
    psi = in->euler_rad[2];
    if (!ap->started) {
        ap->thrust_level_cmd_N = in->thrust_N;
        ap->started = 1;
    }

    /* ---- elevator, Eq. 4.6 ------------------------------------------ */
    if (ap->pitch_mode == WS_PITCH_PATH) {
        ap->target_mode = WS_PITCH_PATH;
        ap->theta_target_rad = ap->theta_ref_rad;
        zerr = in->sink_rate_mps - in->sink_rate_ref_mps;
        de = ap->gains.kE_zdot * zerr +
             ap->gains.kE_theta * (theta - ap->theta_ref_rad);
    } else {
        /* Attitude hold (takeoff rotation) drops the sink-rate term; the
         * go-around keeps it.  theta_N is replaced by a target that moves
         * toward theta_cmd at theta_cmd_rate (3 deg/s in Ch. IV-3), from
         * the present attitude (rotation) or from theta_N (go-around). */
        if (ap->target_mode != ap->pitch_mode) {
            ap->theta_target_rad = ap->pitch_mode == WS_PITCH_ATTITUDE
                                       ? theta
                                       : ap->theta_ref_rad;
            ap->target_mode = ap->pitch_mode;
        }
        if (ap->theta_cmd_rate_radps > 0.0) {
            double step = ap->theta_cmd_rate_radps * dt_s;
            double diff = ap->theta_cmd_rad - ap->theta_target_rad;
            ap->theta_target_rad += clampd(diff, -step, step);
        } else {
            ap->theta_target_rad = ap->theta_cmd_rad;
        }
        de = ap->gains.kE_theta * (theta - ap->theta_target_rad);
        if (ap->pitch_mode == WS_PITCH_GO_AROUND)
            de += ap->gains.kE_zdot *
                  (in->sink_rate_mps - in->sink_rate_ref_mps);
    }
    de = ap->trim.elevator_rad + ap->sense_elevator * de;
    out->elevator_rad = clampd(de, ap->elevator_min_rad, ap->elevator_max_rad);

    /* ---- rudder, Eq. 4.7, and aileron, Eq. 4.8 ---------------------- */
    yerr = in->side_speed_mps - in->side_speed_ref_mps;
    dr = ap->gains.kR_ydot * yerr +
         ap->gains.kR_psi * ws__wrap_pi(psi - ap->psi_ref_rad);
    dr = ap->trim.rudder_rad + ap->sense_rudder * dr;
    out->rudder_rad = clampd(dr, -ap->rudder_max_rad, ap->rudder_max_rad);
    da = ap->gains.kA_ydot * yerr + ap->gains.kA_phi * (phi - ap->phi_ref_rad);
    da = ap->trim.aileron_rad + ap->sense_aileron * da;
    out->aileron_rad = clampd(da, -ap->aileron_max_rad, ap->aileron_max_rad);

    /* Stabilizer: held at its trim value (Table 4.1 trims the PA and EJ
     * with i_T; the laws move the elevator). */
    out->stabilizer_rad = ap->trim.stabilizer_rad;

    /* ---- thrust, Eq. 4.9 -------------------------------------------- */
    tc = ap->engine_tau_s;
    if (ap->thrust_mode == WS_THRUST_LAW)
        dT = ap->gains.kT_xdot *
             ((in->airspeed_mps + tc * in->airspeed_dot_mps2) -
              ap->airspeed_ref_mps);
    else
        dT = 0.0; /* hold: delta_TN = 0 lets the thrust rate decay */
    /* Limits.  With the lag of Eq. 4.10, F will still move by about
     * tc*Fdot after the command goes to zero, so bound the command by the
     * distance left to the limit from there:
     *   delta_T <= (F_max - F - tc Fdot) / tc.
     * Used as the command itself (full thrust) the closed loop is
     * tc^2 s^2 + 2 tc s + 1 = 0, a double real root: no overshoot. */
    dT_hi = (ap->thrust_max_N - in->thrust_N - tc * in->thrust_rate_Nps) / tc;
    dT_lo = (ap->thrust_min_N - in->thrust_N - tc * in->thrust_rate_Nps) / tc;
    if (ap->thrust_mode == WS_THRUST_FULL)
        dT = dT_hi;
    dT = clampd(dT, dT_lo, dT_hi > dT_lo ? dT_hi : dT_lo);

    if (ap->engine_mode == WS_ENGINE_LEVEL) {
        /* The engine takes a level: integrate the rate law's command. */
        if (ap->thrust_mode == WS_THRUST_FULL)
            ap->thrust_level_cmd_N = ap->thrust_max_N;
        else
            ap->thrust_level_cmd_N += dT * dt_s;
        ap->thrust_level_cmd_N = clampd(ap->thrust_level_cmd_N,
                                        ap->thrust_min_N, ap->thrust_max_N);
        out->thrust_cmd = ap->thrust_level_cmd_N;
    } else {
        out->thrust_cmd = dT;
    }
    {
        const double v[7] = {o.elevator_rad, o.aileron_rad, o.rudder_rad,
                             o.stabilizer_rad, o.thrust_cmd,
                             a.theta_target_rad, a.thrust_level_cmd_N};
        if (!ws__all_finite(v, 7))
            return WS_E_NONFINITE;
    }
    *ap_io = a;
    *out_io = o;
    return WS_OK;
}

void ws_reference_rates(double height_m, double lateral_m,
                        double dist_to_go_m, double ground_speed_mps,
                        double d_min_m, double *out_zdot_ref_mps,
                        double *out_ydot_ref_mps)
{
    double d = dist_to_go_m;
    if (!(d_min_m > 0.0))
        d_min_m = 1.0;
    if (!(d > d_min_m))
        d = d_min_m;
    if (out_zdot_ref_mps)
        *out_zdot_ref_mps = height_m * ground_speed_mps / d;
    if (out_ydot_ref_mps)
        *out_ydot_ref_mps = -lateral_m * ground_speed_mps / d;
}

int32_t ws_outside_cone(double height_m, double lateral_m,
                        double dist_to_go_m, double gamma_rad,
                        double cone_rad, double min_height_m)
{
    double dv, dl;
    if (!(height_m > min_height_m))
        return 0;
    if (!(dist_to_go_m > 0.0))
        return 1; /* in the air above min height past the touchdown point */
    dv = atan2(height_m, dist_to_go_m) - gamma_rad;
    dl = atan2(lateral_m, dist_to_go_m);
    return (fabs(dv) > cone_rad || fabs(dl) > cone_rad) ? 1 : 0;
}

const char *ws_outcome_name(int32_t outcome)
{
    switch (outcome) {
    case WS_OUTCOME_NONE: return "none";
    case WS_OUTCOME_TOUCHDOWN: return "touchdown";
    case WS_OUTCOME_GROUND_CONTACT: return "ground contact";
    case WS_OUTCOME_GO_AROUND: return "go-around";
    case WS_OUTCOME_CLIMB_OUT: return "climb-out";
    case WS_OUTCOME_LEFT_FIELD: return "left the wind field";
    case WS_OUTCOME_TIME_LIMIT: return "time limit";
    case WS_OUTCOME_NO_LIFTOFF: return "no liftoff";
    case WS_OUTCOME_FAILED: return "failed";
    default: return "unknown";
    }
}

const char *ws_severity_name(int32_t severity)
{
    switch (severity) {
    case WS_SEVERITY_NONE: return "unclassified";
    case WS_SEVERITY_LIGHT: return "light";
    case WS_SEVERITY_MODERATE: return "moderate";
    case WS_SEVERITY_MODERATE_20: return "moderate (20 deg go-around)";
    case WS_SEVERITY_SEVERE: return "severe";
    default: return "unknown";
    }
}

/* A go-around flight succeeds when it neither ends on the ground nor
 * fails numerically; landing counts as not having gone around.  Leaving
 * the wind field or reaching the time limit still airborne counts as a
 * success: the aircraft got out of the shear without touching down. */
static int ga_ok(int32_t o)
{
    return o == WS_OUTCOME_GO_AROUND || o == WS_OUTCOME_LEFT_FIELD ||
           o == WS_OUTCOME_TIME_LIMIT;
}

/* A go-around that was not flown, or failed numerically (an integrator
 * or wind-field error), says nothing about the shear: no class. */
static int ga_unknown(int32_t o)
{
    return o == WS_OUTCOME_NONE || o == WS_OUTCOME_FAILED;
}

int32_t ws_severity_classify(int32_t left_cone, int32_t ga15_outcome,
                             int32_t ga20_outcome)
{
    if (!left_cone)
        return WS_SEVERITY_LIGHT;
    if (ga_unknown(ga15_outcome))
        return WS_SEVERITY_NONE;
    if (ga_ok(ga15_outcome))
        return WS_SEVERITY_MODERATE;
    if (ga_unknown(ga20_outcome))
        return WS_SEVERITY_NONE;
    if (ga_ok(ga20_outcome))
        return WS_SEVERITY_MODERATE_20;
    return WS_SEVERITY_SEVERE;
}
