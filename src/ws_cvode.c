/*
 * ws_cvode.c -- optional CVODE backend behind ws_step (SUNDIALS 6.x and
 * 7.x; tested with 6.4.1 and 7.1.1, see doc/api.md section 7).
 *
 * Adams-Moulton with the fixed-point nonlinear solver: the equations are
 * not stiff and this needs no Jacobian.  Each sim owns its SUNContext, so
 * sims in different threads never share solver state.  CVODE is re-
 * initialised whenever its history is invalid: after ws_sim_set_state, a
 * change of wind or force model, a failed step, or a change of the host's
 * controls (the right-hand side is discontinuous there, and carrying the
 * multistep history across a jump would be wrong).  CVODE's own error
 * printing is replaced by a handler that stores the message in the sim.
 *
 * SUNDIALS 7 differences, selected by SUNDIALS_VERSION_MAJOR: the context
 * takes a SUNComm (SUN_COMM_NULL) instead of a void * (NULL); the per-solver
 * CVodeSetErrHandlerFn is gone, replaced by the context's handler stack;
 * CVODE's warnings no longer reach that handler but go to the context's
 * SUNLogger, which prints them on stdout by default (see ws__cvode_new);
 * the library also needs -lsundials_core (the Makefile adds it).
 */
#include "ws_sim.h"

#include <sundials/sundials_config.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <stdio.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#if !defined(SUNDIALS_VERSION_MAJOR) || SUNDIALS_VERSION_MAJOR < 6
#error "the CVODE backend needs SUNDIALS 6 or 7 (build with WITH_CVODE=0)"
#endif

struct ws__cvode {
    SUNContext ctx;
    void *mem;
    N_Vector y;
    SUNNonlinearSolver nls;
    int valid;              /* history matches sim->x and controls */
    ws_controls u;          /* controls the RHS uses */
    ws_sim *sim;
    ws_status rhs_rc;       /* first failure inside the RHS */
    ws_error rhs_err;
    char cv_msg[200];       /* last message from CVODE's handler */
};

static int rhs(sunrealtype t, N_Vector y, N_Vector yd, void *ud)
{
    ws__cvode *cv = (ws__cvode *)ud;
    ws_state x, xd;
    ws_status rc;
    ws__state_unpack(N_VGetArrayPointer(y), t, &x);
    /* the first failure's code and message are kept together */
    rc = ws__eom_eval(&cv->sim->eom, t, &x, &cv->u, &xd, NULL,
                      cv->rhs_rc == WS_OK ? &cv->rhs_err : NULL);
    if (rc != WS_OK) {
        if (cv->rhs_rc == WS_OK)
            cv->rhs_rc = rc;
        return -1; /* unrecoverable: outside the field, callback failure */
    }
    ws__state_pack(&xd, N_VGetArrayPointer(yd));
    return 0;
}

/* CVODE must never print: its messages are kept for ws_sim_errmsg.
 * SUNDIALS 7 replaced the per-solver handler by context-wide handlers. */
#if SUNDIALS_VERSION_MAJOR >= 7
static void err_handler(int line, const char *function, const char *file,
                        const char *msg, SUNErrCode code, void *ud,
                        SUNContext ctx)
{
    ws__cvode *cv = (ws__cvode *)ud;
    (void)line; (void)file; (void)ctx;
    snprintf(cv->cv_msg, sizeof cv->cv_msg, "CVODE %s (%d): %s",
             function ? function : "", (int)code, msg ? msg : "");
}
#define WS_SUN_COMM_NULL SUN_COMM_NULL
#else
static void err_handler(int code, const char *module, const char *function,
                        char *msg, void *ud)
{
    ws__cvode *cv = (ws__cvode *)ud;
    snprintf(cv->cv_msg, sizeof cv->cv_msg, "%s %s (%d): %s",
             module ? module : "CVODE", function ? function : "", code,
             msg ? msg : "");
}
#define WS_SUN_COMM_NULL NULL
#endif

void ws__cvode_free(ws__cvode *cv)
{
    if (!cv)
        return;
    if (cv->mem)
        CVodeFree(&cv->mem);
    if (cv->nls)
        SUNNonlinSolFree(cv->nls);
    if (cv->y)
        N_VDestroy(cv->y);
    if (cv->ctx)
        SUNContext_Free(&cv->ctx);
    free(cv);
}

ws_status ws__cvode_new(ws_sim *sim, ws__cvode **out, ws_error *err)
{
    ws__cvode *cv = (ws__cvode *)calloc(1, sizeof *cv);
    *out = NULL;
    if (!cv)
        return ws__error(err, WS_E_NOMEM, "cannot allocate the CVODE backend");
    cv->sim = sim;
    if (SUNContext_Create(WS_SUN_COMM_NULL, &cv->ctx) != 0)
        goto fail;
#if SUNDIALS_VERSION_MAJOR >= 7
    if (SUNContext_ClearErrHandlers(cv->ctx) != 0
        || SUNContext_PushErrHandler(cv->ctx, err_handler, cv) != 0)
        goto fail;
#endif
    cv->y = N_VNew_Serial(WS_NSTATE, cv->ctx);
    if (!cv->y)
        goto fail;
    N_VConst(0.0, cv->y);
    cv->mem = CVodeCreate(CV_ADAMS, cv->ctx);
    if (!cv->mem)
        goto fail;
#if SUNDIALS_VERSION_MAJOR < 7
    if (CVodeSetErrHandlerFn(cv->mem, err_handler, cv) != CV_SUCCESS)
        goto fail;
#else
    /* 7.x sends its only warning that applies here, "t + h = t on the
     * next step", to the SUNLogger, whose default prints it on stdout when
     * SUNDIALS was built with its default SUNDIALS_LOGGING_LEVEL 2 (a state
     * at a large time_s does it; 6.x gave it to err_handler).  The
     * public logger API cannot silence one level, so the warning is
     * turned off: a negative count means none (CVodeSetMaxHnilWarns). */
    if (CVodeSetMaxHnilWarns(cv->mem, -1) != CV_SUCCESS)
        goto fail;
#endif
    if (CVodeInit(cv->mem, rhs, 0.0, cv->y) != CV_SUCCESS)
        goto fail;
    cv->nls = SUNNonlinSol_FixedPoint(cv->y, 0, cv->ctx);
    if (!cv->nls || CVodeSetNonlinearSolver(cv->mem, cv->nls) != CV_SUCCESS)
        goto fail;
    if (CVodeSetUserData(cv->mem, cv) != CV_SUCCESS
        || CVodeSStolerances(cv->mem, sim->cfg.cvode_rtol,
                             sim->cfg.cvode_atol) != CV_SUCCESS
        || CVodeSetMaxNumSteps(cv->mem, 100000) != CV_SUCCESS)
        goto fail;
    *out = cv;
    return WS_OK;
fail:
    ws__cvode_free(cv);
    return ws__error(err, WS_E_SOLVER, "CVODE initialisation failed");
}

void ws__cvode_reset(ws__cvode *cv)
{
    if (cv)
        cv->valid = 0;
}

ws_status ws__cvode_advance(ws_sim *sim, double dt, const ws_controls *u,
                            ws_state *x_out, ws_error *err)
{
    ws__cvode *cv = sim->cv;
    double t0 = sim->x.time_s, tret = t0;
    int flag;

    if (!cv->valid || memcmp(&cv->u, u, sizeof *u) != 0
        || sim->cfg.deriv_mode == WS_DERIV_BACKWARD) {
        /* Case B changes its held derivatives every step: restart too. */
        ws__state_pack(&sim->x, N_VGetArrayPointer(cv->y));
        if (CVodeReInit(cv->mem, t0, cv->y) != CV_SUCCESS)
            return ws__error(err, WS_E_SOLVER, "CVodeReInit failed: %s",
                             cv->cv_msg);
        cv->u = *u;
        cv->valid = 1;
    }
    cv->rhs_rc = WS_OK;
    cv->cv_msg[0] = '\0';
    if (CVodeSetStopTime(cv->mem, t0 + dt) != CV_SUCCESS) {
        cv->valid = 0;
        return ws__error(err, WS_E_SOLVER, "CVodeSetStopTime failed: %s",
                         cv->cv_msg);
    }
    flag = CVode(cv->mem, t0 + dt, cv->y, &tret, CV_NORMAL);
    /* A failed right-hand side fails the step, whatever the flag says:
     * SUNDIALS 6.4's fixed-point solver takes the -1 as a convergence
     * failure, shrinks the step until it underflows and can then return
     * 0 without having reached t0 + dt (found in review, session 9: a
     * state frozen at the field's edge was committed).  As with RK4, any
     * failed evaluation inside the frame fails the frame. */
    if (flag < 0 || cv->rhs_rc != WS_OK
        || !(fabs(tret - (t0 + dt)) <= 1e-9 * (1.0 + fabs(t0 + dt)))) {
        cv->valid = 0;   /* history now ahead of the (rolled back) state */
        if (cv->rhs_rc != WS_OK)
            return ws__error(err, cv->rhs_rc, "%s", cv->rhs_err.message);
        if (flag >= 0)
            return ws__error(err, WS_E_SOLVER, "CVODE stopped at t = %.9g s "
                             "short of %.9g s (flag %d)", tret, t0 + dt, flag);
        return ws__error(err, WS_E_SOLVER, "CVODE failed (flag %d): %s", flag,
                         cv->cv_msg);
    }
    ws__state_unpack(N_VGetArrayPointer(cv->y), t0 + dt, x_out);
    /* The committed state must equal CVODE's; ws_step commits x_out, and
     * marks us invalid itself if it refuses it (see ws_sim.c). */
    return WS_OK;
}
