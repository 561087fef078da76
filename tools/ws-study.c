/*
 * ws-study -- the Chapter V studies of Chang (1985) on the bundled
 * SYNTHETIC JAWS-like data set (data/5AU18xx.wsg), over the public API,
 * each spread over all cores with ws_sweep_run.
 *
 *   ws-study [options] STUDY...
 *   STUDY: table51 table52 sweep-cd sweep-ab cases ns wagon aircraft time
 *          turb, or all (the Chapter V set: every study but turb), or
 *          full (all + turb); each study flies once, in this order,
 *          however often it is named
 *   -j N         threads, 1..256 (default: all online processors)
 *   -o DIR       CSV output directory (default build/study, relative to
 *                the working directory; created if missing, with its
 *                parents when given)
 *   -d DIR       data directory (default data)
 *   --seeds N    turbulence seeds per set, 1..1000 (default 4)
 *   --dt S       host frame of every flight, (0, 1] s (default 0.05 s)
 *   --synth      make the grids with ws_jaws_synth (the library's
 *                parameter block) instead of reading data/; each grid is
 *                encoded and decoded through ws_grid_save_buffer /
 *                ws_grid_load_buffer (Q16, as the files), so the results
 *                are the same bits as from up-to-date files
 *   --field-scale K, --w-scale K   diagnostic experiments only: multiply
 *                the loaded winds (all, or w alone) by K
 *   --thrust-scale K   diagnostic only: PA thrust_max times K (> 0)
 *   --long       run even if the estimate (flights x frames, turbulence
 *                flights x 4) is above 200 times the default full set
 *   --rotation M  the air-mass rotation model wherever a study's case has
 *                rotation on: half-curl (Eq. 2.17, the default) or
 *                spanwise (Etkin's gust rates); none turns it off in
 *                every flight (ws_sim_config.wind_rotation)
 *   -h, --help   usage on stdout
 *
 * Every study writes <study>.csv (one row per flight; the CAT II window
 * values and most others in the dissertation's units only, as the column
 * names say: _ft, _kt, _fpm, _deg; the end-of-flight time and position in
 * s and m; no duplicate SI columns; the list is in doc/scenarios.md) and,
 * where a figure shows time histories, <study>_traj.csv (every 5th frame,
 * 0.25 s; SI columns named by ws_traj_column_name).  run.txt records
 * what made them: version, studies, dt, seeds, rotation, diagnostic
 * scales, the data files' sizes and FNV-1a hashes (or --synth), the
 * files written, and that the field is synthetic.
 * Each file is written to <name>.tmp (or <name>.1.tmp ... if a file of
 * that name exists: never touched) and renamed when complete.  The plots
 * are drawn by scripts/study_plots.py from those files.  Definitions and
 * the choices the text leaves open: doc/validation.md.
 *
 * Numbers are parsed whole (strtod/strtol, nothing may follow), finite and
 * in range; every study name is checked before anything is flown.  Exit
 * status: 0 when every flight flew and every file (and stdout) was
 * written; 1 when a flight failed (status error or outcome "failed"), an
 * output could not be written, or on other errors; 2 on usage errors.
 *
 * THE FIELD IS SYNTHETIC: the JAWS measurements are not available; the
 * grids are sampled from documented analytic cells (doc/theory-wind-
 * models.md).  Numbers from this tool are not JAWS results.
 */
#define _POSIX_C_SOURCE 200809L

#include <windshear.h>

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#define WS_TOOL_NAME "ws-study"
#include "ws_tool_file.h"

#define FT 0.3048
#define KT (1852.0 / 3600.0)
#define DEG (3.14159265358979323846 / 180.0)
#define TRAJ_EVERY 5
#define MAX_FLIGHTS_KEPT 3

/* ---- context --------------------------------------------------------- */
typedef struct ctx {
    int32_t threads;
    const char *outdir;
    const char *datadir;
    int seeds;
    double dt;
    double field_scale;        /* diagnostic: multiplies u, v, w */
    double thrust_scale;       /* diagnostic: PA thrust_max multiplier */
    int rotation;              /* --rotation: enum ws_wind_rotation, or -1
                                  for what each study's case sets */
    int synth;                 /* grids from ws_jaws_synth (the built-in
                                  parameter block) instead of files */
    double w_scale;            /* diagnostic: multiplies w only (breaks
                                  continuity; for cause-finding only) */
    ws_grid *grid[5];          /* 1845 1847 1850 1852, 4-snapshot */
    ws_wind *wind[5];
    ws_aircraft pa, pa_to, ej, stol;
    double wall_s;             /* accumulated sweep wall time */
    long n_flown;
    long n_failed;             /* flights with an error status or outcome
                                  "failed" (exit status 1) */
    long n_out_failed;         /* output files not written (exit 1) */
    char written[48][40];      /* files written (for run.txt): the full
                                  set writes 19, each name once */
    int n_written;
    int n_unlisted;            /* written beyond those 48 (or a name too
                                  long to list): counted in run.txt */
} ctx;

typedef struct flight {
    ws_sweep_job job;
    ws_scenario_results r;
    ws_status st;
    ws_error e;
    int keep;                  /* keep decimated trajectories */
    double *traj[MAX_FLIGHTS_KEPT];
    int32_t nrows[MAX_FLIGHTS_KEPT];
    /* labels */
    char study[16];
    char path[8];
    char variant[24];
    char aircraft[32];
    int index;                 /* flight number within its group */
    double z0_ft;
    double heading_deg;
    int seed;
    /* derived (takeoff) */
    double to_min_climb_mps, to_height_loss_m, to_climb_ratio;
    double to_min_climb_height_m;  /* cg height of to_climb_ratio */
    char to_class[12];
} flight;

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void die(const char *what, const ws_error *e)
{
    if (e && e->message[0])
        fprintf(stderr, "ws-study: %s: %s\n", what, e->message);
    else
        fprintf(stderr, "ws-study: %s\n", what);
    exit(1);
}

/* Copy every TRAJ_EVERY-th row of each flown trajectory (worker thread;
 * touches only this flight). */
static int keep_traj(void *ud, int32_t index, const ws_scenario *sc,
                     const ws_scenario_results *res)
{
    flight *f = (flight *)ud;
    int k;
    (void)index;
    if (!f->keep)
        return 0;
    for (k = 0; k < res->n_flights && k < MAX_FLIGHTS_KEPT; k++) {
        int32_t n = 0, i, m;
        const double *t = ws_scenario_trajectory(sc, k, &n);
        if (!t || n <= 0)
            continue;
        m = (n + TRAJ_EVERY - 1) / TRAJ_EVERY + 1;
        f->traj[k] = malloc((size_t)m * WS_TRAJ_NCOLS * sizeof(double));
        if (!f->traj[k])
            return 1;
        f->nrows[k] = 0;
        for (i = 0; i < n; i += TRAJ_EVERY)
            memcpy(f->traj[k] + (size_t)(f->nrows[k]++) * WS_TRAJ_NCOLS,
                   t + (size_t)i * WS_TRAJ_NCOLS,
                   WS_TRAJ_NCOLS * sizeof(double));
        if ((n - 1) % TRAJ_EVERY != 0) /* always keep the last frame */
            memcpy(f->traj[k] + (size_t)(f->nrows[k]++) * WS_TRAJ_NCOLS,
                   t + (size_t)(n - 1) * WS_TRAJ_NCOLS,
                   WS_TRAJ_NCOLS * sizeof(double));
    }
    return 0;
}

/* Fly flights[0..n-1] on the pool. */
static void fly(ctx *c, flight *fl, int n, const char *name)
{
    ws_sweep_job *jobs = calloc((size_t)n, sizeof *jobs);
    ws_scenario_results *res = calloc((size_t)n, sizeof *res);
    ws_status *st = calloc((size_t)n, sizeof *st);
    ws_error *er = calloc((size_t)n, sizeof *er);
    ws_error e;
    double t0;
    int i, nfail = 0;
    if (!jobs || !res || !st || !er) {
        fprintf(stderr, "ws-study: out of memory\n");
        exit(1);
    }
    for (i = 0; i < n; i++) {
        ws_sim_config *sc = &fl[i].job.spec.sim;
        /* --rotation: the model where the case has rotation on, or off */
        if (c->rotation == WS_ROTATION_NONE)
            sc->wind_rotation = WS_ROTATION_NONE;
        else if (c->rotation >= 0 && sc->wind_rotation != WS_ROTATION_NONE)
            sc->wind_rotation = c->rotation;
        jobs[i] = fl[i].job;
        jobs[i].user_data = &fl[i];
    }
    t0 = now_s();
    if (ws_sweep_run(jobs, n, c->threads, keep_traj, res, st, er, &e) !=
        WS_OK)
        die("sweep", &e);
    t0 = now_s() - t0;
    c->wall_s += t0;
    c->n_flown += n;
    for (i = 0; i < n; i++) {
        fl[i].r = res[i];
        fl[i].st = st[i];
        fl[i].e = er[i];
        /* a failed job, or one whose flight (or go-around re-run) ended
         * in an integrator/field error: the sweep gives the reason */
        if (st[i] != WS_OK || res[i].outcome == WS_OUTCOME_FAILED ||
            res[i].ga15_outcome == WS_OUTCOME_FAILED ||
            res[i].ga20_outcome == WS_OUTCOME_FAILED) {
            nfail++;
            fprintf(stderr, "ws-study: %s flight %d (%s %s) failed: %s\n",
                    name, i, fl[i].path, fl[i].variant,
                    er[i].message[0] ? er[i].message : ws_strerror(st[i]));
        }
    }
    c->n_failed += nfail;
    fprintf(stderr, "ws-study: %-9s %4d flights  %6.2f s wall  (%d failed)\n",
            name, n, t0, nfail);
    free(jobs);
    free(res);
    free(st);
    free(er);
}

static void free_flights(flight *fl, int n)
{
    int i, k;
    for (i = 0; i < n; i++)
        for (k = 0; k < MAX_FLIGHTS_KEPT; k++)
            free(fl[i].traj[k]);
    free(fl);
}

static flight *new_flights(int n)
{
    flight *fl = calloc((size_t)n, sizeof *fl);
    if (!fl) {
        fprintf(stderr, "ws-study: out of memory\n");
        exit(1);
    }
    return fl;
}

/* An approach job for the PA (or another aircraft) along a named path. */
static void approach_job(flight *f, const ws_aircraft *ac, const ws_wind *w,
                         const char *path, double z0_ft, double dt)
{
    ws_sweep_job_init(&f->job, WS_PHASE_APPROACH);
    if (path)
        (void)ws_path_preset(path, WS_PHASE_APPROACH, &f->job.spec.path);
    f->job.spec.path.z0_m = z0_ft * FT;
    f->job.spec.dt_s = dt;
    f->job.spec.classify = 0;
    f->job.spec.go_around = 0;
    f->job.aircraft = ac;
    f->job.wind = w;
    snprintf(f->path, sizeof f->path, "%s", path ? path : "-");
    snprintf(f->aircraft, sizeof f->aircraft, "%s", ac->name);
    f->z0_ft = z0_ft;
    f->heading_deg = f->job.spec.path.heading_rad / DEG;
}

/* Table 4.1 trim airspeed and glide slope for an aircraft (PA's for a
 * name the table does not have). */
static void set_aircraft_trim(flight *f, const char *name)
{
    if (ws_approach_table41(name, &f->job.spec.airspeed_mps,
                            &f->job.spec.glide_slope_rad) != WS_OK)
        ws_approach_table41("PA", &f->job.spec.airspeed_mps,
                            &f->job.spec.glide_slope_rad);
}

/* ---- output ---------------------------------------------------------- */
/* An output file: written to a temporary (create_excl), renamed over path
 * only when every byte reached the file (a full disk, a file size limit or
 * an I/O error leave no partial CSV under the final name). */
typedef struct outf {
    FILE *fp;
    char path[1024];
    char tmp[1040];
} outf;

static int out_open(ctx *c, outf *o, const char *name)
{
    snprintf(o->path, sizeof o->path, "%s/%s", c->outdir, name);
    o->fp = create_excl(o->path, o->tmp, sizeof o->tmp);
    if (!o->fp) {
        fprintf(stderr, "ws-study: cannot write %s: %s\n", o->tmp,
                strerror(errno));
        c->n_out_failed++;
        return -1;
    }
    return 0;
}

static void out_close(ctx *c, outf *o)
{
    int e = 0;
    if (fflush(o->fp) != 0)
        e = errno ? errno : EIO;
    if (!e && ferror(o->fp))
        e = EIO;
    if (fclose(o->fp) != 0 && !e)
        e = errno ? errno : EIO;
    o->fp = NULL;
    if (!e && rename(o->tmp, o->path) != 0)
        e = errno;
    if (e) {
        fprintf(stderr, "ws-study: %s not written: %s\n", o->path,
                strerror(e));
        remove(o->tmp);
        c->n_out_failed++;
    } else {
        const char *b = strrchr(o->path, '/');
        size_t len;
        b = b ? b + 1 : o->path;
        len = strlen(b);   /* our own names: always short */
        if (c->n_written < (int)(sizeof c->written / sizeof c->written[0]) &&
            len < sizeof c->written[0])
            memcpy(c->written[c->n_written++], b, len + 1);
        else
            c->n_unlisted++;
    }
}

/* FNV-1a (64 bit) of a file's bytes: names the exact data a run read.
 * 0 and errno set when the file cannot be read. */
static uint64_t file_fnv1a(const char *path, long *nbytes)
{
    uint64_t h = 14695981039346656037ULL;
    unsigned char buf[65536];
    size_t n, i;
    long total = 0;
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return 0;
    while ((n = fread(buf, 1, sizeof buf, fp)) > 0) {
        for (i = 0; i < n; i++) {
            h ^= buf[i];
            h *= 1099511628211ULL;
        }
        total += (long)n;
    }
    if (ferror(fp))
        h = 0;
    fclose(fp);
    *nbytes = total;
    return h;
}

/* The shortest %g form of x that reads back as x. */
static void fmt_exact(char *buf, size_t n, double x)
{
    int prec;
    for (prec = 6; prec < 17; prec++) {
        snprintf(buf, n, "%.*g", prec, x);
        if (strtod(buf, NULL) == x)
            return;
    }
    snprintf(buf, n, "%.17g", x);
}

/* run.txt: what produced the CSVs next to it (the options that change
 * the numbers, the library version, the data files' sizes and hashes),
 * and the caveat that the field is synthetic.  Nothing that varies
 * between identical runs (no thread count, time or host), so -j 1 and
 * -j 2 give the same directory, byte for byte. */
static void write_run_txt(ctx *c, const char *const *studies, int nstudy,
                          const char *const *files)
{
    outf o;
    char num[3][32];
    int i;
    errno = 0;
    if (out_open(c, &o, "run.txt") != 0)
        return;
    fprintf(o.fp,
            "ws-study run, libwindshear %s\n"
            "THE WIND FIELD IS SYNTHETIC: analytic cells sampled on the "
            "JAWS grid\n(doc/theory-wind-models.md), not the JAWS "
            "measurements. Compare with\nChang (1985) in kind only.\n\n",
            ws_version_string());
    fprintf(o.fp, "studies:");
    for (i = 0; i < nstudy; i++)
        fprintf(o.fp, " %s", studies[i]);
    fmt_exact(num[0], sizeof num[0], c->dt);
    fprintf(o.fp, "\ndt_s: %s\nturbulence seeds per set: %d\n", num[0],
            c->seeds);
    fprintf(o.fp, "rotation: %s\n",
            c->rotation == WS_ROTATION_SPANWISE ? "spanwise (every case "
                                                  "with rotation on)"
            : c->rotation == WS_ROTATION_NONE   ? "none (every flight)"
            : c->rotation == WS_ROTATION_HALF_CURL
                ? "half-curl (every case with rotation on)"
                : "each study's case (half-curl where on)");
    /* which kernels made the numbers: with AVX2+FMA the grid and the
     * spatial turbulence round differently from the portable code, so two
     * machines that differ here agree to rounding, not byte for byte */
    fprintf(o.fp, "kernels: grid interpolation %s, spatial turbulence %s\n",
            ws_has_feature(WS_FEATURE_AVX2_GRID) ? "AVX2+FMA" : "baseline",
            ws_has_feature(WS_FEATURE_AVX2_TURB) ? "AVX2+FMA" : "baseline");
    if (c->field_scale != 1.0 || c->w_scale != 1.0
        || c->thrust_scale != 1.0) {
        fmt_exact(num[0], sizeof num[0], c->field_scale);
        fmt_exact(num[1], sizeof num[1], c->w_scale);
        fmt_exact(num[2], sizeof num[2], c->thrust_scale);
        fprintf(o.fp, "DIAGNOSTIC RUN, not study results: field scale "
                "%s, w scale %s, PA thrust scale %s\n", num[0], num[1],
                num[2]);
    }
    if (c->synth) {
        fprintf(o.fp, "grids: --synth (ws_jaws_synth, Q16 round trip)\n");
    } else {
        fprintf(o.fp, "grids: -d %s\n", c->datadir);
        for (i = 0; i < 5; i++) {
            char p[1024];
            long nb = 0;
            uint64_t h;
            snprintf(p, sizeof p, "%s/%s", c->datadir, files[i]);
            errno = 0;
            h = file_fnv1a(p, &nb);
            if (h)
                fprintf(o.fp, "  %-26s %9ld bytes  fnv1a64 %016llx\n",
                        files[i], nb, (unsigned long long)h);
            else
                fprintf(o.fp, "  %-26s (not readable now: %s)\n", files[i],
                        strerror(errno ? errno : EIO));
        }
    }
    fprintf(o.fp, "flights: %ld flown, %ld failed\nfiles:", c->n_flown,
            c->n_failed);
    for (i = 0; i < c->n_written; i++)
        fprintf(o.fp, " %s", c->written[i]);
    if (c->n_unlisted)
        fprintf(o.fp, " (and %d more)", c->n_unlisted);
    fprintf(o.fp, "%s\n", c->n_out_failed ? " (and some not written: see "
                                            "stderr)" : "");
    out_close(c, &o);
}

static void csv_header(FILE *fp)
{
    fprintf(fp,
            "study,path,variant,aircraft,index,z0_ft,heading_deg,seed,status,"
            "outcome,severity,left_cone,ga15,ga20,window_reached,window_met,"
            "dZ100_ft,dU100_kt,dY100_ft,dV100_kt,max_dz_ft,"
            "ns_tr1,ns_tr2,ns_max,ffactor_peak,ffactor_1km_peak,"
            "cell_n,sd_theta_deg,sd_phi_deg,sd_psi_deg,sd_beta_deg,"
            "sd_alpha_deg,sd_thrust_ratio,sd_sink_fps,sd_dWxdx,sd_dWxdz,"
            "sd_dWzdx,sd_dWzdz,end_time_s,end_x_m,end_height_m,min_height_m,"
            "liftoff_distance_ft,liftoff_airspeed_kt,climb_angle_deg,"
            "climb_rate_fpm,to_min_climb_fpm,to_height_loss_ft,to_climb_ratio,"
            "to_class,roll_max_offset_ft,to_min_climb_height_ft\n");
}

static void csv_row(FILE *fp, const flight *f)
{
    const ws_scenario_results *r = &f->r;
    const ws_cell_sd *s = &r->cell;
    fprintf(fp,
            "%s,%s,%s,%s,%d,%.1f,%.2f,%d,%d,%s,%s,%d,%s,%s,%d,%d,"
            "%.3f,%.3f,%.3f,%.3f,%.2f,"
            "%.5f,%.5f,%.4e,%.4f,%.4f,"
            "%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.5f,%.4f,%.5f,%.5f,%.5f,%.5f,"
            "%.2f,%.1f,%.2f,%.2f,%.1f,%.2f,%.3f,%.1f,%.1f,%.2f,%.3f,%s,%.1f,"
            "%.1f\n",
            f->study, f->path, f->variant, f->aircraft, f->index, f->z0_ft,
            f->heading_deg, f->seed, (int)f->st, ws_outcome_name(r->outcome),
            ws_severity_name(r->severity), r->left_cone,
            ws_outcome_name(r->ga15_outcome), ws_outcome_name(r->ga20_outcome),
            r->window_reached, r->window_met, r->dZ100_m / FT,
            r->dU100_mps / KT, r->dY100_m / FT, r->dV100_mps / KT,
            r->max_dz_m / FT, r->ns_time_ratio1, r->ns_time_ratio2,
            r->ns_max_abs_ps2, r->ffactor_peak, r->ffactor_1km_peak,
            s->n_frames, s->theta_rad / DEG, s->phi_rad / DEG,
            s->psi_rad / DEG, s->beta_rad / DEG, s->alpha_rad / DEG,
            s->thrust_ratio, s->sink_rate_mps / FT, s->dWx_dx_ps,
            s->dWx_dz_ps, s->dWz_dx_ps, s->dWz_dz_ps, r->end_time_s,
            r->end_x_m, r->end_height_m, r->min_height_m,
            r->liftoff_distance_m / FT, r->liftoff_airspeed_mps / KT,
            r->climb_angle_rad / DEG, r->climb_rate_mps / FT * 60.0,
            f->to_min_climb_mps / FT * 60.0, f->to_height_loss_m / FT,
            f->to_climb_ratio, f->to_class[0] ? f->to_class : "-",
            r->roll_max_offset_m / FT, f->to_min_climb_height_m / FT);
}

static void write_csv(ctx *c, const char *name, const flight *fl, int n)
{
    outf o;
    int i;
    errno = 0;
    if (out_open(c, &o, name) != 0)
        return;
    csv_header(o.fp);
    for (i = 0; i < n; i++)
        csv_row(o.fp, &fl[i]);
    out_close(c, &o);
}

static const int TRAJ_COLS[] = {
    WS_TRAJ_T, WS_TRAJ_X_PATH, WS_TRAJ_Y_PATH, WS_TRAJ_HEIGHT, WS_TRAJ_DZ,
    WS_TRAJ_AIRSPEED, WS_TRAJ_SINK_RATE, WS_TRAJ_ALPHA, WS_TRAJ_BETA,
    WS_TRAJ_PHI, WS_TRAJ_THETA, WS_TRAJ_PSI, WS_TRAJ_THRUST,
    WS_TRAJ_WIND_X, WS_TRAJ_WIND_Y, WS_TRAJ_WIND_Z, WS_TRAJ_FFACTOR,
    WS_TRAJ_NS, WS_TRAJ_MODE, WS_TRAJ_X_NED, WS_TRAJ_Y_NED};

static void write_traj(ctx *c, const char *name, const flight *fl, int n)
{
    outf o;
    FILE *fp;
    size_t nc = sizeof TRAJ_COLS / sizeof TRAJ_COLS[0], j;
    int i, k, row;
    errno = 0;
    if (out_open(c, &o, name) != 0)
        return;
    fp = o.fp;
    fprintf(fp, "path,variant,aircraft,index,z0_ft,seed,flight");
    for (j = 0; j < nc; j++)
        fprintf(fp, ",%s", ws_traj_column_name(TRAJ_COLS[j]));
    fprintf(fp, "\n");
    for (i = 0; i < n; i++)
        for (k = 0; k < MAX_FLIGHTS_KEPT; k++) {
            if (!fl[i].traj[k])
                continue;
            for (row = 0; row < fl[i].nrows[k]; row++) {
                const double *t = fl[i].traj[k] + (size_t)row * WS_TRAJ_NCOLS;
                fprintf(fp, "%s,%s,%s,%d,%.1f,%d,%d", fl[i].path,
                        fl[i].variant, fl[i].aircraft, fl[i].index,
                        fl[i].z0_ft, fl[i].seed, k);
                for (j = 0; j < nc; j++)
                    fprintf(fp, ",%.6g", t[TRAJ_COLS[j]]);
                fprintf(fp, "\n");
            }
        }
    out_close(c, &o);
}

/* ---- studies --------------------------------------------------------- */

/* Tables 5.1: PA approaches with the go-around classification. */
static void study_table51(ctx *c)
{
    static const char *paths[] = {"AB", "YZ", "CD", "GH"};
    static const char *diss[] = {"severe", "severe", "moderate", "light"};
    flight *fl = new_flights(4);
    int i;
    for (i = 0; i < 4; i++) {
        ws_path p;
        (void)ws_path_preset(paths[i], WS_PHASE_APPROACH, &p);
        approach_job(&fl[i], &c->pa, c->wind[1], paths[i], p.z0_m / FT,
                     c->dt);
        fl[i].job.spec.classify = 1;
        fl[i].keep = 1;
        snprintf(fl[i].study, sizeof fl[i].study, "table51");
        snprintf(fl[i].variant, sizeof fl[i].variant, "A");
        fl[i].index = i + 1;
    }
    fly(c, fl, 4, "table51");
    printf("\nTable 5.1 (PA approach, SYNTHETIC 5AU1847-like field)\n");
    printf("%-4s %7s %7s %6s %6s  %-12s %-12s  %8s %8s\n", "path", "x0[m]",
           "y0[m]", "z0[ft]", "th[deg]", "ours", "dissertation",
           "maxdz[ft]", "primary");
    for (i = 0; i < 4; i++) {
        const ws_path *p = &fl[i].job.spec.path;
        printf("%-4s %7.0f %7.0f %6.0f %6.1f  %-12s %-12s  %8.0f %s\n",
               paths[i], p->x0_m, p->y0_m, p->z0_m / FT, p->heading_rad / DEG,
               ws_severity_name(fl[i].r.severity), diss[i],
               fl[i].r.max_dz_m / FT, ws_outcome_name(fl[i].r.outcome));
    }
    write_csv(c, "table51.csv", fl, 4);
    write_traj(c, "table51_traj.csv", fl, 4);
    free_flights(fl, 4);
}

/* Still-air climb rate at height h (m/s), linear in the still-air
 * climb-out (mode 2), whose height increases; NaN outside it. */
static double still_climb_at(const flight *still, double h)
{
    int32_t k;
    const double *t = still->traj[0];
    double h0 = NAN, c0 = NAN;
    if (!t)
        return NAN;
    for (k = 0; k < still->nrows[0]; k++) {
        const double *row = t + (size_t)k * WS_TRAJ_NCOLS;
        double hk = row[WS_TRAJ_HEIGHT], ck = -row[WS_TRAJ_SINK_RATE];
        if (row[WS_TRAJ_MODE] != 2.0)
            continue;
        if (isfinite(h0) && h0 <= h && h <= hk && hk > h0)
            return c0 + (ck - c0) * (h - h0) / (hk - h0);
        h0 = hk;
        c0 = ck;
    }
    return NAN;
}

/* Takeoff class (the text gives examples, not a rule; doc/validation.md):
 * severe: no climb-out, or the height falls by more than 10 ft after
 * liftoff; moderate: somewhere between 50 ft and 1500 ft the climb rate is
 * below half the still-air climb rate AT THE SAME HEIGHT (Fig. 5.7: "climbs
 * out normally to approximately 200 feet altitude and then cannot climb");
 * light otherwise.  to_climb_ratio is that smallest ratio,
 * to_min_climb_mps the climb rate and to_min_climb_height_m the height
 * (WS_TRAJ_HEIGHT: of the cg, 2.8 m on the ground) where it occurs. */
static void classify_takeoff(flight *f, const flight *still)
{
    int32_t k;
    double hmax = 0.0, loss = 0.0, rmin = INFINITY, cmin = NAN, hat = NAN;
    const double *t = f->traj[0];
    f->to_min_climb_mps = NAN;
    f->to_min_climb_height_m = NAN;
    f->to_height_loss_m = NAN;
    if (!t) {
        snprintf(f->to_class, sizeof f->to_class, "-");
        return;
    }
    for (k = 0; k < f->nrows[0]; k++) {
        const double *row = t + (size_t)k * WS_TRAJ_NCOLS;
        double h = row[WS_TRAJ_HEIGHT], c = -row[WS_TRAJ_SINK_RATE], ref;
        if (row[WS_TRAJ_MODE] != 2.0)
            continue;
        if (h > hmax)
            hmax = h;
        if (hmax - h > loss)
            loss = hmax - h;
        if (h < 50.0 * FT || h > 1500.0 * FT)
            continue;
        ref = still_climb_at(still, h);
        if (isfinite(ref) && ref > 0.0 && c / ref < rmin) {
            rmin = c / ref;
            cmin = c;
            hat = h;
        }
    }
    f->to_min_climb_mps = cmin;
    f->to_min_climb_height_m = hat;
    f->to_height_loss_m = loss;
    f->to_climb_ratio = rmin;
    if (f->r.outcome != WS_OUTCOME_CLIMB_OUT || loss > 10.0 * FT)
        snprintf(f->to_class, sizeof f->to_class, "severe");
    else if (rmin < 0.5)
        snprintf(f->to_class, sizeof f->to_class, "moderate");
    else
        snprintf(f->to_class, sizeof f->to_class, "light");
}

/* Table 5.2: PA takeoffs (PA-TO data), plus a still-air reference and the
 * three CD positions of Fig. 5.7 (330, 164, -33 ft). */
static void study_table52(ctx *c)
{
    static const char *paths[] = {"AB", "CD", "IJ", "KL"};
    static const char *diss[] = {"severe", "severe", "moderate", "light"};
    static const double fig57[] = {330.0, 164.0, -33.0};
    enum { N = 8 };
    flight *fl = new_flights(N);
    int i;
    for (i = 0; i < N; i++) {
        const char *pname = i < 4 ? paths[i] : "CD";
        ws_sweep_job_init(&fl[i].job, WS_PHASE_TAKEOFF);
        (void)ws_path_preset(pname, WS_PHASE_TAKEOFF, &fl[i].job.spec.path);
        if (i >= 5)
            fl[i].job.spec.path.z0_m = fig57[i - 5] * FT;
        fl[i].job.spec.dt_s = c->dt;
        fl[i].job.aircraft = &c->pa_to;
        fl[i].job.wind = i == 4 ? NULL : c->wind[1];
        fl[i].keep = 1;
        snprintf(fl[i].study, sizeof fl[i].study, "table52");
        snprintf(fl[i].path, sizeof fl[i].path, "%s", pname);
        snprintf(fl[i].variant, sizeof fl[i].variant, "%s",
                 i == 4 ? "still-air" : i >= 5 ? "fig5.7" : "A");
        snprintf(fl[i].aircraft, sizeof fl[i].aircraft, "PA-TO");
        fl[i].index = i + 1;
        fl[i].z0_ft = fl[i].job.spec.path.z0_m / FT;
        fl[i].heading_deg = fl[i].job.spec.path.heading_rad / DEG;
    }
    fly(c, fl, N, "table52");
    for (i = 0; i < N; i++)
        classify_takeoff(&fl[i], &fl[4]);
    printf("\nTable 5.2 (PA takeoff, SYNTHETIC 5AU1847-like field)\n");
    printf("%-4s %-9s %6s  %-9s %-12s %9s %9s %9s %10s %6s %8s  %s\n",
           "path", "variant", "z0[ft]", "ours", "dissertation", "liftoff",
           "h-loss", "climb/", "min climb", "at", "off CL", "outcome");
    printf("%-4s %-9s %6s  %-9s %-12s %9s %9s %9s %10s %6s %8s\n", "", "", "",
           "", "", "[ft]", "[ft]", "still", "[ft/min]", "[ft]", "[ft]");
    for (i = 0; i < N; i++)
        printf("%-4s %-9s %6.0f  %-9s %-12s %9.0f %9.1f %9.2f %10.0f %6.0f "
               "%7.0f%s  %s\n",
               fl[i].path, fl[i].variant, fl[i].z0_ft, fl[i].to_class,
               i < 4 ? diss[i] : "-", fl[i].r.liftoff_distance_m / FT,
               fl[i].to_height_loss_m / FT, fl[i].to_climb_ratio,
               fl[i].to_min_climb_mps / FT * 60.0,
               fl[i].to_min_climb_height_m / FT,
               fl[i].r.roll_max_offset_m / FT,
               fl[i].r.roll_max_offset_m >
                       fl[i].job.spec.runway_half_width_m ? "!" : " ",
               ws_outcome_name(fl[i].r.outcome));
    printf("(at: the cg height of the smallest climb ratio, within "
           "50-1500 ft;\n off CL: largest main-wheel distance from the "
           "centreline on the roll; ! = beyond\n the %.0f ft half-width, off "
           "the runway's side)\n",
           fl[0].job.spec.runway_half_width_m / FT);
    write_csv(c, "table52.csv", fl, N);
    write_traj(c, "table52_traj.csv", fl, N);
    free_flights(fl, N);
}

/* The 11 centre heights of Fig. 5.9/5.13: -492 ft .. 1148 ft in steps of
 * 164 ft (3129 ft of runway shift on a 3 deg slope: "approximately 3000
 * feet"); flight 4 is z0 = 0. */
static double sweep_z0_ft(int k) { return -492.0 + 164.0 * k; }

static void study_sweep(ctx *c, const char *path)
{
    flight *fl = new_flights(11);
    char name[32];
    int i;
    for (i = 0; i < 11; i++) {
        approach_job(&fl[i], &c->pa, c->wind[1], path, sweep_z0_ft(i), c->dt);
        fl[i].keep = 1;
        snprintf(fl[i].study, sizeof fl[i].study, "sweep");
        snprintf(fl[i].variant, sizeof fl[i].variant, "A");
        fl[i].index = i + 1;
    }
    snprintf(name, sizeof name, "sweep-%s", path);
    fly(c, fl, 11, name);
    printf("\n11-path sweep along %s (PA, Case A, SYNTHETIC field): CAT II "
           "window\n", path);
    printf("%3s %7s %9s %9s %9s %9s %7s %9s  %s\n", "#", "z0[ft]",
           "dZ100[ft]", "dU100[kt]", "dY100[ft]", "dV100[kt]", "in-win",
           "maxdz[ft]", "outcome");
    for (i = 0; i < 11; i++)
        printf("%3d %7.0f %9.1f %9.2f %9.1f %9.2f %7d %9.0f  %s\n", i + 1,
               fl[i].z0_ft, fl[i].r.dZ100_m / FT, fl[i].r.dU100_mps / KT,
               fl[i].r.dY100_m / FT, fl[i].r.dV100_mps / KT,
               fl[i].r.window_met, fl[i].r.max_dz_m / FT,
               ws_outcome_name(fl[i].r.outcome));
    snprintf(name, sizeof name, "sweep_%s.csv", path);
    write_csv(c, name, fl, 11);
    snprintf(name, sizeof name, "sweep_%s_traj.csv", path);
    write_traj(c, name, fl, 11);
    free_flights(fl, 11);
}

typedef struct stat2 {
    double sum, sum2;
    int n;
} stat2;
static void st_add(stat2 *s, double v)
{
    if (!isfinite(v))
        return;
    s->sum += v;
    s->sum2 += v * v;
    s->n++;
}
static double st_mean(const stat2 *s) { return s->n ? s->sum / s->n : NAN; }
/* sample standard deviation (n - 1) */
static double st_sd(const stat2 *s)
{
    double m;
    if (s->n < 2)
        return NAN;
    m = s->sum / s->n;
    return sqrt(fmax(0.0, (s->sum2 - s->n * m * m) / (s->n - 1)));
}

/* Cases A-E (Table 5.3) over 44 flights: AB, CD, YZ, IJ x the 11 heights.
 * With only_a, just the reference case (for the N_S study). */
static void study_cases(ctx *c, int only_a)
{
    static const char *paths[] = {"AB", "CD", "YZ", "IJ"};
    static const char cases[] = "ABCDE";
    int ncase = only_a ? 1 : 5, n = 44 * ncase, i, k, cs;
    flight *fl = new_flights(n);
    for (cs = 0; cs < ncase; cs++)
        for (i = 0; i < 4; i++)
            for (k = 0; k < 11; k++) {
                flight *f = &fl[cs * 44 + i * 11 + k];
                approach_job(f, &c->pa, c->wind[1], paths[i], sweep_z0_ft(k),
                             c->dt);
                (void)ws_sim_config_case(&f->job.spec.sim, cases[cs]);
                /* Case D: "lateral" is across the intended track */
                f->job.spec.sim.lateral_track_rad =
                    ws_jaws_azimuth_from_theta(f->job.spec.path.heading_rad);
                snprintf(f->study, sizeof f->study, "%s",
                         only_a ? "ns" : "cases");
                snprintf(f->variant, sizeof f->variant, "%c", cases[cs]);
                f->index = k + 1;
            }
    fly(c, fl, n, only_a ? "ns" : "cases");

    if (!only_a) {
        stat2 a[4];
        memset(a, 0, sizeof a);
        for (i = 0; i < 44; i++) {
            st_add(&a[0], fl[i].r.dZ100_m / FT);
            st_add(&a[1], fl[i].r.dU100_mps / KT);
            st_add(&a[2], fl[i].r.dY100_m / FT);
            st_add(&a[3], fl[i].r.dV100_mps / KT);
        }
        printf("\nTable 5.4 (reference Case A, %d of 44 flights reached the "
               "window; SYNTHETIC field)\n", a[0].n);
        printf("%-22s %10s %10s %10s %10s\n", "", "dZ100[ft]", "dU100[kt]",
               "dY100[ft]", "dV100[kt]");
        printf("%-22s %10.2f %10.3f %10.2f %10.3f\n", "mean", st_mean(&a[0]),
               st_mean(&a[1]), st_mean(&a[2]), st_mean(&a[3]));
        printf("%-22s %10.2f %10.3f %10.2f %10.3f\n", "standard deviation",
               st_sd(&a[0]), st_sd(&a[1]), st_sd(&a[2]), st_sd(&a[3]));
        printf("\nTable 5.5 (case X - Case A at the window, flights where "
               "both reached it; SYNTHETIC field)\n");
        for (cs = 1; cs < 5; cs++) {
            stat2 d[4];
            char lab[40];
            memset(d, 0, sizeof d);
            for (i = 0; i < 44; i++) {
                const ws_scenario_results *x = &fl[cs * 44 + i].r,
                                          *r = &fl[i].r;
                st_add(&d[0], (x->dZ100_m - r->dZ100_m) / FT);
                st_add(&d[1], (x->dU100_mps - r->dU100_mps) / KT);
                st_add(&d[2], (x->dY100_m - r->dY100_m) / FT);
                st_add(&d[3], (x->dV100_mps - r->dV100_mps) / KT);
            }
            snprintf(lab, sizeof lab, "%c-A mean (n=%d)", cases[cs], d[0].n);
            printf("%-22s %10.2f %10.3f %10.2f %10.3f\n", lab, st_mean(&d[0]),
                   st_mean(&d[1]), st_mean(&d[2]), st_mean(&d[3]));
            snprintf(lab, sizeof lab, "%c-A standard deviation", cases[cs]);
            printf("%-22s %10.2f %10.3f %10.2f %10.3f\n", lab, st_sd(&d[0]),
                   st_sd(&d[1]), st_sd(&d[2]), st_sd(&d[3]));
        }
    }
    {
        printf("\nN_S time ratios (Case A, 44 flights; Figs. 5.17-5.18; "
               "SYNTHETIC field)\n");
        printf("%-4s %3s %7s %9s %8s %8s  %s\n", "path", "#", "z0[ft]",
               "dZ100[ft]", "TR>5e-5", "TR>1e-4", "outcome");
        for (i = 0; i < 44; i++)
            printf("%-4s %3d %7.0f %9.1f %8.3f %8.3f  %s\n", fl[i].path,
                   fl[i].index, fl[i].z0_ft, fl[i].r.dZ100_m / FT,
                   fl[i].r.ns_time_ratio1, fl[i].r.ns_time_ratio2,
                   ws_outcome_name(fl[i].r.outcome));
    }
    write_csv(c, "ns.csv", fl, 44);
    if (!only_a)
        write_csv(c, "cases.csv", fl, n);
    free_flights(fl, n);
}

/* The wagon wheel (Fig. 5.23): 12 approaches through the main centre
 * (5250, 5850) at 984 ft, headings 0, 30, ..., 330 deg. */
#define WW_X0 5250.0
#define WW_Y0 5850.0
static void wagon_job(flight *f, const ctx *c, const ws_wind *w, int spoke,
                      const char *variant)
{
    approach_job(f, &c->pa, w, NULL, 984.0, c->dt);
    f->job.spec.path.x0_m = WW_X0;
    f->job.spec.path.y0_m = WW_Y0;
    f->job.spec.path.heading_rad = 30.0 * spoke * DEG;
    f->heading_deg = 30.0 * spoke;
    /* spoke is 0..11; the reduction tells the compiler S01..S12 fits */
    snprintf(f->path, sizeof f->path, "S%02d", (spoke % 12 + 12) % 12 + 1);
    snprintf(f->variant, sizeof f->variant, "%s", variant);
    f->index = spoke + 1;
    /* "without the gradient terms" is Case E (Eq. 5.2-5.4: "the
     * simulations do not consider the effect of any wind gradient term");
     * "twice" is the reference case with every gradient term doubled
     * (Fig. 5.22): gradient_scale = 2. */
    if (!strcmp(variant, "none"))
        (void)ws_sim_config_case(&f->job.spec.sim, 'E');
    else if (!strcmp(variant, "twice"))
        f->job.spec.sim.gradient_scale = 2.0;
}

static const char *SD_NAMES[11] = {
    "theta[deg]", "phi[deg]", "psi[deg]", "beta[deg]", "alpha[deg]",
    "thrust-ratio", "sink[ft/s]", "dWx/dx[1/s]", "dWx/dz[1/s]",
    "dWz/dx[1/s]", "dWz/dz[1/s]"};
static void sd_values(const ws_cell_sd *s, double v[11])
{
    v[0] = s->theta_rad / DEG;
    v[1] = s->phi_rad / DEG;
    v[2] = s->psi_rad / DEG;
    v[3] = s->beta_rad / DEG;
    v[4] = s->alpha_rad / DEG;
    v[5] = s->thrust_ratio;
    v[6] = s->sink_rate_mps / FT;
    v[7] = s->dWx_dx_ps;
    v[8] = s->dWx_dz_ps;
    v[9] = s->dWz_dx_ps;
    v[10] = s->dWz_dz_ps;
}

/* mean over spokes of each SD, and counts; prints one table row */
static int cmp_dbl(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* One row: the mean SDs, flights inside the window / flown, ground
 * contacts (gc), and of those the ones short of the threshold (x < 0 on
 * the path) with the median and largest distance short, ft. */
static void wagon_summary(const char *label, const flight *fl, int n)
{
    double acc[11] = {0}, v[11], *shortf = malloc((size_t)n * sizeof *shortf);
    int i, j, nw = 0, ng = 0, nr = 0, ns = 0;
    for (i = 0; i < n; i++) {
        if (fl[i].st != WS_OK)
            continue;
        nr++;
        sd_values(&fl[i].r.cell, v);
        for (j = 0; j < 11; j++)
            acc[j] += v[j];
        nw += fl[i].r.window_met;
        if (fl[i].r.outcome == WS_OUTCOME_GROUND_CONTACT) {
            ng++;
            if (shortf && fl[i].r.end_x_m < 0.0)
                shortf[ns++] = -fl[i].r.end_x_m / FT;
        }
    }
    printf("%-16s", label);
    for (j = 0; j < 11; j++)
        printf(j < 7 ? " %7.3f" : " %8.5f", nr ? acc[j] / nr : NAN);
    printf("  %2d/%-2d %2d", nw, nr, ng);
    if (ns > 0) {
        qsort(shortf, (size_t)ns, sizeof *shortf, cmp_dbl);
        printf("  %2d %6.0f %6.0f\n", ns,
               ns % 2 ? shortf[ns / 2]
                      : 0.5 * (shortf[ns / 2 - 1] + shortf[ns / 2]),
               shortf[ns - 1]);
    } else {
        printf("  %2d %6s %6s\n", 0, "-", "-");
    }
    free(shortf);
}

static void wagon_header(void)
{
    int j;
    printf("%-16s", "variant");
    for (j = 0; j < 11; j++)
        printf(j < 7 ? " %7.7s" : " %8.8s", SD_NAMES[j]);
    printf("  %5s %2s  %2s %6s %6s\n", "inwin", "gc", "sh", "med ft",
           "max ft");
}

/* Horizontal wind at 820 ft (the grid's second level, Fig. 5.23) in the
 * dissertation's frame (x east, y south from the NW corner), for the
 * wagon-wheel and path figures: u_x east, u_y south, w up, m/s. */
static void write_field_slice(ctx *c, const char *name, int k)
{
    outf o;
    FILE *fp;
    double x, y;
    errno = 0;
    if (out_open(c, &o, name) != 0)
        return;
    fp = o.fp;
    fprintf(fp, "x_m,y_m,u_east_mps,u_south_mps,w_up_mps\n");
    for (y = 0.0; y <= 12000.0; y += 300.0)
        for (x = 0.0; x <= 12000.0; x += 300.0) {
            double pos[3];
            ws_wind_sample ws;
            ws_jaws_ned_from_dissertation(x, y, pos);
            pos[2] = -820.0 * FT;
            if (ws_wind_sample_at(c->wind[k], 0.0, pos, &ws) != WS_OK)
                continue;
            fprintf(fp, "%.0f,%.0f,%.4f,%.4f,%.4f\n", x, y,
                    ws.wind_ned_mps[1], -ws.wind_ned_mps[0],
                    -ws.wind_ned_mps[2]);
        }
    out_close(c, &o);
}

static void study_wagon(ctx *c)
{
    static const char *var[3] = {"none", "grad", "twice"};
    flight *fl = new_flights(36);
    int v, s;
    for (v = 0; v < 3; v++)
        for (s = 0; s < 12; s++) {
            flight *f = &fl[v * 12 + s];
            wagon_job(f, c, c->wind[1], s, var[v]);
            snprintf(f->study, sizeof f->study, "wagon");
            f->keep = 1;
        }
    fly(c, fl, 36, "wagon");
    printf("\nWagon wheel (12 spokes through (5250, 5850) m at 984 ft, PA; "
           "SYNTHETIC field)\n");
    printf("Fig. 5.24-5.25: spoke-mean of the standard deviations from trim "
           "inside the 18000 ft cell\n");
    wagon_header();
    for (v = 0; v < 3; v++)
        wagon_summary(var[v], fl + 12 * v, 12);
    printf("\nper spoke: SD phi [deg] / dZ100 [ft] / outcome\n");
    for (s = 0; s < 12; s++) {
        printf("spoke %2d %5.0f deg:", s + 1, 30.0 * s);
        for (v = 0; v < 3; v++) {
            const flight *f = &fl[v * 12 + s];
            printf("  %-5s %6.2f %7.1f %-14s", var[v],
                   f->r.cell.phi_rad / DEG, f->r.dZ100_m / FT,
                   ws_outcome_name(f->r.outcome));
        }
        printf("\n");
    }
    write_csv(c, "wagon.csv", fl, 36);
    write_field_slice(c, "field_820ft_1847.csv", 1);
    write_traj(c, "wagon_traj.csv", fl, 36);
    free_flights(fl, 36);
}

/* Issue 6 item 4: the wagon wheel again with light / moderate / severe
 * SPATIAL turbulence (von Karman random Fourier modes, MIL-F-8785C
 * low-altitude intensity at 984 ft) summed onto the grid wind, seeds
 * 1..n each, reference Case A. */
/* Turbulence sets.  The sub-grid sets follow doc/theory-turbulence.md
 * section 5: only the part of the von Karman spectrum the 150 x 150 x 250 m
 * grid cannot hold (wavelengths 30 m, about the span, to 300 m, the grid's
 * Nyquist length), with the true spectral densities (sigma scaled by
 * 1/sqrt(spectrum_gain), the header's recipe), so the
 * quasi-mean winds stay those of the grid.  The full set is the whole
 * spectrum (10 m to 20 L) scaled to the MIL sigma: it also adds gusts at the
 * grid's own scales. */
typedef struct turb_set {
    int32_t severity;
    int32_t keep_spectrum;     /* 1: full-spectrum densities in the band */
    double lambda_min_m, lambda_max_m;
    const char *name;
} turb_set;
#define N_TURB_SETS 4
static const turb_set TURB_SETS[N_TURB_SETS] = {
    {WS_TURB_LIGHT, 1, 30.0, 300.0, "light-sub"},
    {WS_TURB_MODERATE, 1, 30.0, 300.0, "moderate-sub"},
    {WS_TURB_SEVERE, 1, 30.0, 300.0, "severe-sub"},
    {WS_TURB_MODERATE, 0, 10.0, 0.0, "moderate-full"}};

static void study_turb(ctx *c)
{
    int ns = c->seeds, n = N_TURB_SETS * ns * 12, ts, sd, s, i;
    flight *fl = new_flights(n);
    ws_wind **tw = calloc((size_t)(N_TURB_SETS * ns), sizeof *tw);
    ws_wind **sum = calloc((size_t)(N_TURB_SETS * ns), sizeof *sum);
    ws_turb_field_params tp;
    ws_turb_field_info info[N_TURB_SETS];
    ws_error e;
    if (!tw || !sum)
        die("out of memory", NULL);
    memset(info, 0, sizeof info);
    for (ts = 0; ts < N_TURB_SETS; ts++)
        for (sd = 0; sd < ns; sd++) {
            int k = ts * ns + sd;
            const ws_wind *parts[2];
            ws_turb_field_params_init(&tp);
            if (ws_turb_field_preset(&tp, TURB_SETS[ts].severity,
                                     984.0 * FT) != WS_OK)
                die("turbulence preset", NULL);
            tp.wavelength_min_m = TURB_SETS[ts].lambda_min_m;
            tp.wavelength_max_m = TURB_SETS[ts].lambda_max_m;
            /* the same seeds for every set: paired comparisons */
            tp.seed = (uint64_t)(sd + 1);
            if (ws_wind_create_turb_field(&tp, &tw[k], &e) != WS_OK)
                die("turbulence field", &e);
            if (TURB_SETS[ts].keep_spectrum) {
                /* keep the full spectrum's densities in the band (header,
                 * TURBULENCE SECTION): sigma / sqrt(spectrum_gain) */
                ws_turb_field_info fi;
                if (ws_turb_field_get_info(tw[k], &fi) != WS_OK)
                    die("turbulence info", NULL);
                ws_wind_free(tw[k]);
                tp.sigma_mps /= sqrt(fi.spectrum_gain);
                if (ws_wind_create_turb_field(&tp, &tw[k], &e) != WS_OK)
                    die("turbulence field", &e);
            }
            if (sd == 0)
                (void)ws_turb_field_get_info(tw[k], &info[ts]);
            parts[0] = c->wind[1];
            parts[1] = tw[k];
            if (ws_wind_create_sum(parts, 2, &sum[k], &e) != WS_OK)
                die("sum", &e);
            for (s = 0; s < 12; s++) {
                flight *f = &fl[k * 12 + s];
                wagon_job(f, c, sum[k], s, TURB_SETS[ts].name);
                snprintf(f->study, sizeof f->study, "turb");
                f->seed = (int)tp.seed;
            }
        }
    fly(c, fl, n, "turb");
    printf("\nWagon wheel with SPATIAL turbulence (Case A, %d seeds x 12 "
           "spokes per set; SYNTHETIC field)\n", ns);
    for (ts = 0; ts < N_TURB_SETS; ts++)
        printf("  %-13s sigma in band %.3f m/s  L %.0f m  %d modes  "
               "lambda %.1f..%.0f m  gradient rms %.4f 1/s\n",
               TURB_SETS[ts].name, info[ts].sigma_mps,
               info[ts].scale_m, info[ts].n_modes,
               2.0 * 3.14159265358979 / info[ts].k_max_radpm,
               2.0 * 3.14159265358979 / info[ts].k_min_radpm,
               info[ts].grad_rms_ps);
    wagon_header();
    for (ts = 0; ts < N_TURB_SETS; ts++)
        wagon_summary(TURB_SETS[ts].name, fl + ts * ns * 12, ns * 12);
    /* spread over seeds of the spoke-mean SDs */
    printf("\nseed-to-seed spread (mean +- SD over seeds of the 12-spoke "
           "means)\n");
    for (ts = 0; ts < N_TURB_SETS; ts++) {
        stat2 p, a, z;
        memset(&p, 0, sizeof p);
        memset(&a, 0, sizeof a);
        memset(&z, 0, sizeof z);
        for (sd = 0; sd < ns; sd++) {
            double mp = 0.0, ma = 0.0, mz = 0.0;
            for (s = 0; s < 12; s++) {
                const flight *f = &fl[(ts * ns + sd) * 12 + s];
                mp += f->r.cell.phi_rad / DEG / 12.0;
                ma += f->r.cell.alpha_rad / DEG / 12.0;
                mz += f->r.cell.sink_rate_mps / FT / 12.0;
            }
            st_add(&p, mp);
            st_add(&a, ma);
            st_add(&z, mz);
        }
        printf("  %-13s SD phi %.2f +- %.2f deg  SD alpha %.2f +- %.2f deg"
               "  SD sink %.1f +- %.1f ft/s\n", TURB_SETS[ts].name,
               st_mean(&p), st_sd(&p), st_mean(&a), st_sd(&a), st_mean(&z),
               st_sd(&z));
    }
    write_csv(c, "turb.csv", fl, n);
    free_flights(fl, n);
    for (i = 0; i < N_TURB_SETS * ns; i++) {
        ws_wind_free(sum[i]);
        ws_wind_free(tw[i]);
    }
    free(sum);
    free(tw);
}

/* Figs. 5.26-5.27: PA, EJ, STOL along AB and CD through the centre at
 * 820 ft (Table 4.1 trim speeds and glide slopes). */
static void study_aircraft(ctx *c)
{
    const ws_aircraft *acs[3] = {&c->pa, &c->ej, &c->stol};
    static const char *paths[2] = {"AB", "CD"};
    static const double diss_ab[3] = {350.0, 200.0, 100.0};
    flight *fl = new_flights(6);
    int p, a;
    for (p = 0; p < 2; p++)
        for (a = 0; a < 3; a++) {
            flight *f = &fl[p * 3 + a];
            approach_job(f, acs[a], c->wind[1], paths[p], 820.0, c->dt);
            set_aircraft_trim(f, acs[a]->name);
            snprintf(f->study, sizeof f->study, "aircraft");
            snprintf(f->variant, sizeof f->variant, "A");
            f->keep = 1;
            f->index = a + 1;
        }
    fly(c, fl, 6, "aircraft");
    printf("\nPA, EJ, STOL through the centre at 820 ft (SYNTHETIC field)\n");
    printf("%-4s %-5s %12s %12s %9s %9s  %s\n", "path", "ac", "maxdev[ft]",
           "diss.[ft]", "dZ100[ft]", "dU100[kt]", "outcome");
    for (p = 0; p < 2; p++)
        for (a = 0; a < 3; a++) {
            const flight *f = &fl[p * 3 + a];
            char d[16];
            if (p == 0)
                snprintf(d, sizeof d, "%.0f", diss_ab[a]);
            else
                snprintf(d, sizeof d, "-");
            printf("%-4s %-5s %12.0f %12s %9.1f %9.2f  %s\n", paths[p],
                   f->aircraft, f->r.max_dz_m / FT, d, f->r.dZ100_m / FT,
                   f->r.dU100_mps / KT, ws_outcome_name(f->r.outcome));
        }
    write_csv(c, "aircraft.csv", fl, 6);
    write_traj(c, "aircraft_traj.csv", fl, 6);
    free_flights(fl, 6);
}

/* Figs. 5.28-5.29: AB at z0 = 656 ft through each single snapshot and
 * through the time-interpolated 4-snapshot field starting at 18:47. */
static void study_time(ctx *c)
{
    static const char *lab[5] = {"5AU1845", "5AU1847", "5AU1850", "5AU1852",
                                 "TD-1847"};
    flight *fl = new_flights(5);
    int i;
    for (i = 0; i < 5; i++) {
        approach_job(&fl[i], &c->pa, c->wind[i], "AB", 656.0, c->dt);
        snprintf(fl[i].study, sizeof fl[i].study, "time");
        snprintf(fl[i].variant, sizeof fl[i].variant, "%s", lab[i]);
        fl[i].keep = 1;
        fl[i].index = i + 1;
    }
    fly(c, fl, 5, "time");
    printf("\nTime-varying field (AB, z0 = 656 ft, PA; SYNTHETIC field)\n");
    printf("%-8s %9s %9s %9s %9s  %s\n", "field", "maxdz[ft]", "dZ100[ft]",
           "dU100[kt]", "end t[s]", "outcome");
    for (i = 0; i < 5; i++)
        printf("%-8s %9.0f %9.1f %9.2f %9.1f  %s\n", lab[i],
               fl[i].r.max_dz_m / FT, fl[i].r.dZ100_m / FT,
               fl[i].r.dU100_mps / KT, fl[i].r.end_time_s,
               ws_outcome_name(fl[i].r.outcome));
    write_csv(c, "time.csv", fl, 5);
    write_traj(c, "time_traj.csv", fl, 5);
    free_flights(fl, 5);
}

/* ---- setup ----------------------------------------------------------- */
/* Diagnostic experiments (doc/validation.md, "field or aircraft"): scale
 * the loaded grid's winds.  The files are not changed. */
static void scale_grid(ws_grid *g, double k, double kw)
{
    ws_grid_desc d;
    float *buf;
    size_t n, j;
    int32_t it, v;
    if (ws_grid_get_desc(g, &d) != WS_OK)
        die("grid desc", NULL);
    n = (size_t)d.nx * (size_t)d.ny * (size_t)d.nz;
    buf = malloc(n * sizeof *buf);
    if (!buf)
        die("out of memory", NULL);
    for (it = 0; it < d.nt; it++)
        for (v = WS_VAR_U; v <= WS_VAR_W; v++) {
            double f = k * (v == WS_VAR_W ? kw : 1.0);
            if (ws_grid_get_var(g, v, it, buf) != WS_OK)
                die("grid get", NULL);
            for (j = 0; j < n; j++) {
                double x = f * buf[j];
                if (!(fabs(x) <= FLT_MAX)) {  /* the grid stores floats */
                    fprintf(stderr, "ws-study: --field-scale %g, --w-scale "
                            "%g: a wind of %g m/s scaled is beyond a "
                            "float's range\n", k, kw, (double)buf[j]);
                    exit(2);
                }
                buf[j] = (float)x;
            }
            if (ws_grid_set_var(g, v, it, buf) != WS_OK)
                die("grid set", NULL);
        }
    free(buf);
}

/* --synth: ws_jaws_synth's grid, then encoded with its Q16 storage and
 * decoded again (ws_grid_save_buffer / ws_grid_load_buffer), so that the
 * values are the quantised ones of a freshly written file: the same bits
 * as data/ when the files are up to date. */
static ws_status synth_grid(const char *snap, ws_grid **out, ws_error *e)
{
    ws_grid *g = NULL;
    void *buf = NULL;
    size_t n = 0;
    ws_status st = ws_jaws_synth(snap, &g, e);
    if (st == WS_OK)
        st = ws_grid_save_buffer(g, NULL, 0, &n, e);
    if (st == WS_OK && !(buf = malloc(n)))
        st = WS_E_NOMEM;
    if (st == WS_OK)
        st = ws_grid_save_buffer(g, buf, n, &n, e);
    if (st == WS_OK)
        st = ws_grid_load_buffer(buf, n, out, e);
    if (st == WS_E_NOMEM && e)
        snprintf(e->message, sizeof e->message, "out of memory");
    free(buf);
    ws_grid_free(g);
    return st;
}

static const char *const FIELD_FILES[5] = {
    "5AU1845.wsg", "5AU1847.wsg", "5AU1850.wsg", "5AU1852.wsg",
    "jaws_synthetic_4snap.wsg"};

static void load_fields(ctx *c)
{
    const char *const *files = FIELD_FILES;
    ws_grid_wind_opts o;
    ws_error e;
    int i;
    for (i = 0; i < 5; i++) {
        char p[1024];
        static const char *snap[5] = {"5AU1845", "5AU1847", "5AU1850",
                                      "5AU1852", "ALL"};
        snprintf(p, sizeof p, "%s/%s", c->datadir, files[i]);
        if (c->synth) {
            if (synth_grid(snap[i], &c->grid[i], &e) != WS_OK)
                die(snap[i], &e);
        } else if (ws_grid_load(p, &c->grid[i], &e) != WS_OK) {
            fprintf(stderr, "ws-study: the grids are looked up in '%s' "
                    "(-d DATADIR; --synth builds them instead)\n",
                    c->datadir);
            die(p, &e);
        }
        if (c->field_scale != 1.0 || c->w_scale != 1.0)
            scale_grid(c->grid[i], c->field_scale, c->w_scale);
        ws_grid_wind_opts_init(&o);
        /* Outside the 12 x 12 km box (the start of some wagon-wheel
         * spokes) hold the wind of the nearest face point; the flights
         * never leave the box by more than ~1 km. */
        o.outside = WS_OUTSIDE_CLAMP;
        o.time_clamp = 1;
        if (i == 4)
            o.time_offset_s = ws_jaws_snapshot_time(1); /* start 18:47 */
        if (ws_wind_create_grid(c->grid[i], &o, &c->wind[i], &e) != WS_OK)
            die(p, &e);
    }
    if (ws_aircraft_builtin("PA", &c->pa, &e) != WS_OK ||
        ws_aircraft_builtin("PA-TO", &c->pa_to, &e) != WS_OK ||
        ws_aircraft_builtin("EJ", &c->ej, &e) != WS_OK ||
        ws_aircraft_builtin("STOL", &c->stol, &e) != WS_OK)
        die("aircraft", &e);
    c->pa.thrust_max_N *= c->thrust_scale;
}

/* the winds first: they borrow the grids */
static void free_fields(ctx *c)
{
    int i;
    for (i = 0; i < 5; i++) {
        ws_wind_free(c->wind[i]);
        ws_grid_free(c->grid[i]);
    }
}

static const char USAGE[] =
    "usage: ws-study [options] STUDY...\n"
    "  STUDY: table51 table52 sweep-cd sweep-ab cases ns wagon aircraft "
    "time turb,\n"
    "         all (the Chapter V set: all but turb), full (all + turb);\n"
    "         each flies once, in this order, however often named\n"
    "  -j N              threads, 1..256 (default: all online processors)\n"
    "  -o DIR            CSV output directory (default build/study)\n"
    "  -d DATADIR        the grids (default data)\n"
    "  --seeds N         turbulence seeds per set, 1..1000 (default 4)\n"
    "  --dt S            host frame, s, in (0, 1] (default 0.05)\n"
    "  --synth           grids from ws_jaws_synth instead of DATADIR\n"
    "  --field-scale K   diagnostic: winds times K\n"
    "  --w-scale K       diagnostic: w times K\n"
    "  --thrust-scale K  diagnostic: PA thrust_max times K (> 0)\n"
    "  --rotation M      half-curl (default), spanwise, or none: the air-mass\n"
    "                    rotation where a case has it on (none: everywhere off)\n"
    "  --long            allow a run estimated at more than 200 times the\n"
    "                    default full set (more --seeds, a smaller --dt)\n"
    "  -h, --help        this text\n"
    "Exit status: 0 all flown and written, 1 a flight failed or an output "
    "was not\n"
    "written (or another error), 2 usage error.\n";

static const char *const STUDIES[] = {
    "table51", "table52", "sweep-cd", "sweep-ab", "cases", "ns",
    "wagon", "aircraft", "time", "turb", "all", "full"};
#define MAX_STUDIES 32
/* STUDIES' indices: the first N_SINGLE are single studies */
enum { S_TABLE51, S_TABLE52, S_SWEEP_CD, S_SWEEP_AB, S_CASES, S_NS, S_WAGON,
       S_AIRCRAFT, S_TIME, S_TURB, S_ALL, S_FULL, N_SINGLE = S_ALL };

/* The cost of a run before it starts, in "default flights": each study's
 * flights, a turbulence flight counted as 4 (128 modes: about 4 times the
 * CPU of a flight without, measured), all scaled by 0.05 s / dt (frames
 * per flight).  A default `full` is 301 + 4 x 192 = 1069; a run above
 * LONG_RUN_FACTOR times that (hours of CPU, with --seeds 1000 --dt 1e-4
 * about a month) needs --long: a mistyped option must not start one. */
#define LONG_RUN_FACTOR 200.0
static double study_cost(const char *s, int seeds)
{
    static const struct { const char *name; double flights; } n[] = {
        {"table51", 4}, {"table52", 8}, {"sweep-cd", 11}, {"sweep-ab", 11},
        {"cases", 220}, {"ns", 44}, {"wagon", 36}, {"aircraft", 6},
        {"time", 5}};
    double turb = 4.0 * 4.0 * 12.0 * seeds;   /* 4 sets x seeds x 12 */
    double all = 0.0;
    size_t k;
    for (k = 0; k < sizeof n / sizeof n[0]; k++) {
        if (!strcmp(s, n[k].name))
            return n[k].flights;
        if (strcmp(n[k].name, "ns"))  /* "all" flies ns within cases */
            all += n[k].flights;
    }
    if (!strcmp(s, "turb"))
        return turb;
    if (!strcmp(s, "all"))
        return all;
    return all + turb;                        /* "full" */
}

/* stdout was written in full (a full disk, a closed pipe, /dev/full). */
static int stdout_ok(void)
{
    if (fflush(stdout) != 0 || ferror(stdout)) {
        fprintf(stderr, "ws-study: error writing standard output\n");
        return 0;
    }
    return 1;
}

static int usage_error(const char *fmt, const char *a, const char *b)
{
    fprintf(stderr, "ws-study: ");
    fprintf(stderr, fmt, a, b);
    fprintf(stderr, "\n%s", USAGE);
    return 2;
}

static int takes_value(const char *o)
{
    static const char *const with_value[] = {
        "-j", "-o", "-d", "--seeds", "--dt", "--field-scale",
        "--thrust-scale", "--w-scale", "--rotation"};
    size_t k;
    for (k = 0; k < sizeof with_value / sizeof with_value[0]; k++)
        if (!strcmp(o, with_value[k]))
            return 1;
    return 0;
}

/* A whole integer in [lo, hi]. */
static int parse_int(const char *s, long lo, long hi, int *out)
{
    char *end;
    long v;
    errno = 0;
    v = strtol(s, &end, 10);
    if (end == s || *end != '\0' || errno || v < lo || v > hi)
        return -1;
    *out = (int)v;
    return 0;
}

/* A whole finite number in [lo, hi] ((lo, hi] with lo_open). */
static int parse_num(const char *s, double lo, double hi, int lo_open,
                     double *out)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end != '\0' || !isfinite(v) || v < lo || v > hi ||
        (lo_open && v == lo))
        return -1;
    *out = v;
    return 0;
}

/* mkdir -p for a directory given with -o (the default build/study is not
 * created outside a tree: its parent must exist).  0 or -1 (errno). */
static int mkdir_parents(const char *dir)
{
    char p[1000];
    size_t i, n = strlen(dir);
    if (n == 0 || n >= sizeof p) {
        errno = n ? ENAMETOOLONG : ENOENT;
        return -1;
    }
    memcpy(p, dir, n + 1);
    for (i = 1; i < n; i++) {
        if (p[i] != '/')
            continue;
        p[i] = '\0';
        if (mkdir(p, 0777) != 0 && errno != EEXIST)
            return -1;
        p[i] = '/';
    }
    return 0;
}

/* The output directory exists (or is made), is a directory and takes a
 * file: checked before anything is flown. */
static int check_outdir(const char *dir, int given)
{
    char p[1100], base[1000];
    struct stat sb;
    FILE *fp;
    if (strlen(dir) > 900) {   /* before anything is created */
        fprintf(stderr, "ws-study: output directory %s: path too long "
                "(more than 900 bytes)\n", dir);
        return -1;
    }
    if (given && mkdir_parents(dir) != 0) {
        fprintf(stderr, "ws-study: cannot create %s: %s\n", dir,
                strerror(errno));
        return -1;
    }
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "ws-study: cannot create %s: %s%s\n", dir,
                strerror(errno),
                given ? "" : " (the default output directory is relative "
                             "to the working directory: run from the "
                             "repository root or give -o DIR)");
        return -1;
    }
    if (stat(dir, &sb) != 0 || !S_ISDIR(sb.st_mode)) {
        fprintf(stderr, "ws-study: output directory %s: %s%s\n", dir,
                strerror(ENOTDIR), given ? "" : " (give -o DIR)");
        return -1;
    }
    snprintf(base, sizeof base, "%s/.ws-study-probe", dir);
    if (!(fp = create_excl(base, p, sizeof p))) {
        fprintf(stderr, "ws-study: cannot write in %s: %s%s\n", dir,
                strerror(errno), given ? "" : " (give -o DIR)");
        return -1;
    }
    fclose(fp);
    remove(p);
    return 0;
}

int main(int argc, char **argv)
{
    ctx c;
    int i, nstudy = 0, outdir_given = 0, ret = 0, long_ok = 0;
    const char *studies[MAX_STUDIES];
    unsigned run_set = 0;      /* bit k: fly STUDIES[k] */
    double t0;
    memset(&c, 0, sizeof c);
    c.threads = 0;
    c.outdir = "build/study";
    c.datadir = "data";
    c.seeds = 4;
    c.dt = 0.05;
    c.field_scale = 1.0;
    c.w_scale = 1.0;
    c.thrust_scale = 1.0;
    c.rotation = -1;
    /* -h/--help anywhere (but not as an option's value) */
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "-h") || !strcmp(argv[i], "--help")) {
            fputs(USAGE, stdout);
            return stdout_ok() ? 0 : 1;
        }
        if (takes_value(argv[i]))
            i++;
    }
    for (i = 1; i < argc; i++) {
        const char *o = argv[i], *a = i + 1 < argc ? argv[i + 1] : NULL;
        int j;
        if (takes_value(o)) {
            if (!a)
                return usage_error("%s needs a value%s", o, "");
            i++;
        }
        if (!strcmp(o, "-j")) {
            if (parse_int(a, 1, 256, &j) != 0)
                return usage_error("bad value '%s' for %s: want a thread "
                                   "count 1..256", a, o);
            c.threads = j;
        } else if (!strcmp(o, "-o")) {
            c.outdir = a;
            outdir_given = 1;
        } else if (!strcmp(o, "-d")) {
            c.datadir = a;
        } else if (!strcmp(o, "--seeds")) {
            if (parse_int(a, 1, 1000, &c.seeds) != 0)
                return usage_error("bad value '%s' for %s: want 1..1000", a,
                                   o);
        } else if (!strcmp(o, "--dt")) {
            if (parse_num(a, 0.0, 1.0, 1, &c.dt) != 0)
                return usage_error("bad value '%s' for %s: want seconds in "
                                   "(0, 1]", a, o);
        } else if (!strcmp(o, "--synth")) {
            c.synth = 1;
        } else if (!strcmp(o, "--long")) {
            long_ok = 1;
        } else if (!strcmp(o, "--field-scale") || !strcmp(o, "--w-scale")) {
            if (parse_num(a, -HUGE_VAL, HUGE_VAL, 0,
                          o[2] == 'f' ? &c.field_scale : &c.w_scale) != 0)
                return usage_error("bad value '%s' for %s: want a finite "
                                   "number", a, o);
        } else if (!strcmp(o, "--thrust-scale")) {
            if (parse_num(a, 0.0, HUGE_VAL, 1, &c.thrust_scale) != 0)
                return usage_error("bad value '%s' for %s: want a finite "
                                   "number > 0", a, o);
        } else if (!strcmp(o, "--rotation")) {
            if (!strcmp(a, "half-curl"))
                c.rotation = WS_ROTATION_HALF_CURL;
            else if (!strcmp(a, "spanwise"))
                c.rotation = WS_ROTATION_SPANWISE;
            else if (!strcmp(a, "none"))
                c.rotation = WS_ROTATION_NONE;
            else
                return usage_error("bad value '%s' for %s: want half-curl, "
                                   "spanwise or none", a, o);
        } else if (o[0] == '-') {
            return usage_error("unknown option '%s'%s", o, "");
        } else {
            size_t k;
            for (k = 0; k < sizeof STUDIES / sizeof STUDIES[0]; k++)
                if (!strcmp(o, STUDIES[k]))
                    break;
            if (k == sizeof STUDIES / sizeof STUDIES[0])
                return usage_error("unknown study '%s'%s", o, "");
            if (nstudy == MAX_STUDIES)
                return usage_error("more than %s studies%s", "32", "");
            studies[nstudy++] = o;
        }
    }
    if (nstudy == 0)
        return usage_error("no STUDY given%s%s", "", "");
    /* The set of studies to fly (bit k: STUDIES[k], k < 10): each runs
     * once, in the order of STUDIES, however often it is named or
     * implied ("all table51" flies table51 once, so its files are
     * written, and listed in run.txt, once). */
    for (i = 0; i < nstudy; i++) {
        size_t k;
        for (k = 0; k < sizeof STUDIES / sizeof STUDIES[0]; k++)
            if (!strcmp(studies[i], STUDIES[k]))
                break;
        if (k < N_SINGLE) {
            run_set |= 1u << k;
        } else { /* all: the Chapter V set (ns within cases); full: + turb */
            run_set |= ((1u << S_TURB) - 1u) & ~(1u << S_NS);
            if (k == S_FULL)
                run_set |= 1u << S_TURB;
        }
    }
    if (run_set & (1u << S_CASES))   /* "cases" prints the N_S table too */
        run_set &= ~(1u << S_NS);
    {
        double cost = 0.0, full = study_cost("full", 4);
        size_t k;
        for (k = 0; k < N_SINGLE; k++)
            if (run_set & (1u << k))
                cost += study_cost(STUDIES[k], c.seeds);
        cost *= 0.05 / c.dt;
        if (cost > LONG_RUN_FACTOR * full && !long_ok) {
            char ratio[32];
            snprintf(ratio, sizeof ratio, "%.0f", cost / full);
            return usage_error("this run would cost about %s times the "
                               "default full set (%s); give --long to "
                               "run it anyway", ratio,
                               "ws-study full: about 8 CPU seconds here");
        }
    }
    t0 = now_s();
    /* the fields first: a data error, or a --field-scale the grids'
     * floats cannot hold, leaves no output directory behind */
    load_fields(&c);
    if (check_outdir(c.outdir, outdir_given) != 0) {
        free_fields(&c);
        return 1;
    }
    printf("ws-study: %d threads, dt %.3f s, output %s/%s  (the wind field "
           "is SYNTHETIC, not JAWS data)\n",
           c.threads > 0 ? c.threads : ws_sweep_default_threads(), c.dt,
           c.outdir,
           c.rotation == WS_ROTATION_SPANWISE ? ", rotation spanwise"
           : c.rotation == WS_ROTATION_NONE   ? ", rotation none"
           : c.rotation == WS_ROTATION_HALF_CURL ? ", rotation half-curl"
                                                 : "");
#define RUNS(k) (run_set & (1u << (k)))
    if (RUNS(S_TABLE51))
        study_table51(&c);
    if (RUNS(S_TABLE52))
        study_table52(&c);
    if (RUNS(S_SWEEP_CD))
        study_sweep(&c, "CD");
    if (RUNS(S_SWEEP_AB))
        study_sweep(&c, "AB");
    if (RUNS(S_CASES))
        study_cases(&c, 0);
    if (RUNS(S_NS))
        study_cases(&c, 1);
    if (RUNS(S_WAGON))
        study_wagon(&c);
    if (RUNS(S_AIRCRAFT))
        study_aircraft(&c);
    if (RUNS(S_TIME))
        study_time(&c);
    if (RUNS(S_TURB))
        study_turb(&c);
#undef RUNS
    write_run_txt(&c, studies, nstudy, FIELD_FILES);
    printf("\nws-study: %ld flights in %.2f s of sweeps, %.2f s wall in "
           "total\n", c.n_flown, c.wall_s, now_s() - t0);
    free_fields(&c);
    if (c.n_failed > 0 || c.n_out_failed > 0) {
        fprintf(stderr, "ws-study: %ld flight(s) failed, %ld output file(s) "
                "not written\n", c.n_failed, c.n_out_failed);
        ret = 1;
    }
    if (!stdout_ok())
        ret = 1;
    return ret;
}
