/*
 * test_fit_mf.c -- the Magic Formula fit (tools/mfmc/fit/fit_mf*.c) on synthetic sweeps
 * (tools/mfmc/measure/synth_mf.c) of the MFeval example tyres.
 *
 *  mffit 1.x  refit from the true file and from a generic one (PacejkaBook_Defaults.tir
 *             with the tyre's FNOMIN, R0, pressure): the RMS error of every channel is
 *             within 1.2x its noise, and the fitted file evaluates within the noise of the
 *             true one on every measured point (RMS of fitted - true <= 1 sd, max <= 4 sd);
 *             a key the data cannot determine is named in its stage's notes (1.6: PPMX1)
 *  mffit 2.x  speed: the MF 6.1 lateral fit (pure Fy and Mz, 3 loads x 3 cambers, 1e4
 *             points) under 10 s, at the noise
 *  mffit 3.x  robust loss: 5 % outliers of 30 sd; the linear fit is pulled off (fitted -
 *             true RMS > 0.15 sd, the control row), Huber and soft-L1 are not
 *  mffit 4.x  data: units by header and --map, sign flip, TYDEX = CSV, automatic sweep
 *             segmentation = the sweep column, resampling, exclusion and weights
 *  mffit 5.x  bad data and bad starts: clear errors naming file and line
 *  mffit 6.x  coefficientCheck rules: the true files pass, broken values are named
 *  mffit 7.x  the written file reads back to the identical numbers; --fix holds a key
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fit/fit_mf.h"
#include "io/table.h"
#include "measure/synth_mf.h"
#include "mfmc/mfmc.h"
#include "mfmc/tir.h"
#include "testutil.h"

#define DEG (3.14159265358979323846 / 180.0)

static mfmc_params read_tir(const char *rel)
{
    char path[1024];
    mfmc_params p;
    mfmc_tir_report rep;
    memset(&rep, 0, sizeof rep);
    /* "data:NAME" is a file of the shipped data/ directory, else of tests/data/ */
    if (!strncmp(rel, "data:", 5))
        mfmc_data_path(path, sizeof path, rel + 5);
    else
        mfmc_test_data_path(path, sizeof path, rel);
    if (mfmc_tir_read(path, &p, &rep) != MFMC_OK)
        print_error("%s: %s\n", path, rep.message);
    assert_int_equal(mfmc_tir_read(path, &p, &rep), MFMC_OK);
    return p;
}

static double now_s(void)
{
    struct timespec ts;
    timespec_get(&ts, TIME_UTC);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* generic start of a motorcycle tyre: the tyre's geometry, contour, stiffness and
 * ranges, with the Magic Formula coefficients (every MC_* key but the contour and the
 * crown radius) of data/front_120_70_ZR17.tir */
static mfmc_params mc_generic_start(const mfmc_params *truth)
{
    mfmc_params g = *truth, f = read_tir("data:front_120_70_ZR17.tir");
    for (int i = 0; i < MFMC_PARAM_COUNT; i++) {
        const char *k = mfmc_param_info_get(i)->key;
        if (!strncmp(k, "MC_", 3) && strncmp(k, "MC_CONTOUR", 10) && strcmp(k, "MC_RC"))
            *mfmc_param_ptr(&g, i) = *mfmc_param_cptr(&f, i);
    }
    g.QSX1 = f.QSX1;
    g.QSX2 = f.QSX2;
    g.QSX3 = f.QSX3;
    return g;
}

/* generic start: PacejkaBook_Defaults.tir with the tyre's scales and family */
static mfmc_params generic_start(const mfmc_params *truth)
{
    mfmc_params g = read_tir("tir/PacejkaBook_Defaults.tir");
    g.FITTYP = truth->FITTYP;
    g.FNOMIN = truth->FNOMIN;
    g.UNLOADED_RADIUS = truth->UNLOADED_RADIUS;
    g.NOMPRES = truth->NOMPRES;
    g.INFLPRES = truth->INFLPRES;
    g.LONGVL = truth->LONGVL;
    return g;
}

static void write_synth(const synth_mf_config *c, const char *path)
{
    char err[512];
    int rc = synth_mf_write(c, path, "test", err, sizeof err);
    if (rc != 0)
        print_error("%s\n", err);
    assert_int_equal(rc, 0);
}

/* the synthetic programme of the MF 6.1 example */
static synth_mf_config mf61_config(uint64_t seed, int points, int lateral_only)
{
    synth_mf_config c;
    memset(&c, 0, sizeof c);
    c.truth = read_tir("tir/MagicFormula61_Parameters.tir");
    c.seed = seed;
    c.noise = 1.0;
    c.fz_fluct = 0.02;
    c.points = points;
    c.lateral_only = lateral_only;
    return c;
}

static void sigmas(const synth_mf_config *c, double *s)
{
    double sf = c->truth.FNOMIN / 400.0 * c->noise, sm = sf * 0.0125;
    s[0] = s[1] = sf;
    s[2] = s[3] = sm;
    s[4] = sm / 4.0;
}

struct fit_row {
    const char *id;
    const char *truth;      /* tests/data/ path */
    int generic;            /* 1: start from the generic file; 2: a motorcycle tyre from
                               the front tyre's coefficients (mc_generic_start) */
    int lateral_only;
    int points;
    const char *stages;
    int loss;
    double outliers;
    double ratio_max;       /* RMS / noise of every fitted channel */
    double diff_rms_max;    /* RMS of fitted - true, in noise sd */
    double diff_max;        /* max |fitted - true|, in noise sd */
    double seconds_max;     /* 0: no limit */
    int expect_pass;        /* 0: the row expects the criterion to FAIL (a control) */
    const char *unchecked;  /* a channel not held to the criteria (see the row), or NULL */
    const char *exclude;    /* --exclude VAR:LO:HI, or NULL; the criteria then hold on the
                               points used */
    const char *note;       /* "STAGE:TEXT": the notes of that stage contain TEXT, or NULL */
};

static int run_fit_row(const struct fit_row *w)
{
    synth_mf_config c;
    mf_data_options dopt;
    mf_fit_options fopt;
    mf_data d;
    mf_fit_result *resp = calloc(1, sizeof *resp);
    mfmc_params start;
    char path[512], err[512];
    const char *paths[1];
    double sd[5], *truth_out[MF_NOUT], t0, secs, cpu;
    clock_t c0;
    int ok = 1;
#define res (*resp)
    assert_non_null(resp);
    memset(&c, 0, sizeof c);
    c.truth = read_tir(w->truth);
    c.seed = 11;
    c.noise = 1.0;
    c.fz_fluct = 0.02;
    c.points = w->points;
    c.lateral_only = w->lateral_only;
    c.outliers = w->outliers;
    sigmas(&c, sd);
    snprintf(path, sizeof path, "mffit_%s.csv", w->id + 6);
    write_synth(&c, path);
    start = w->generic == 1 ? generic_start(&c.truth)
            : w->generic == 2 ? mc_generic_start(&c.truth) : c.truth;
    memset(&dopt, 0, sizeof dopt);
    memset(&fopt, 0, sizeof fopt);
    fopt.estimate = 1;
    fopt.stages = w->stages;
    fopt.loss = w->loss;
    fopt.ranges_to_data = w->generic == 1;
    if (w->exclude)
        assert_int_equal(mf_parse_rule(w->exclude, 0, &dopt.exclude[dopt.nexclude++], err,
                                       sizeof err), 0);
    paths[0] = path;
    assert_int_equal(mf_data_read(paths, 1, &dopt, &start, "test", &d, err, sizeof err), 0);
    t0 = now_s();
    c0 = clock();
    if (mf_fit_run(&d, &start, &fopt, "test", &res, err, sizeof err) != 0)
        print_error("%s: %s\n", w->id, err);
    secs = now_s() - t0;
    cpu = (double)(clock() - c0) / CLOCKS_PER_SEC;
    for (int k = 0; k < MF_NOUT; k++)
        assert_non_null(truth_out[k] = malloc(d.n * sizeof(double)));
    {
        mfmc_params tr = c.truth;
        /* the truth with the fitted file's ranges, so that only coefficients differ */
        mf_copy_ranges(&tr, &res.fitted);
        assert_int_equal(mf_eval_points(&tr, &d, 111, truth_out, err, sizeof err), 0);
    }
    for (int k = 0; k < MF_NOUT; k++) {
        int v = MF_V_FIRST_OUT + k, fitted = 0;
        double s2 = 0.0, mx = 0.0, ratio;
        size_t n = 0;
        for (size_t s = 0; s < res.nstages; s++)
            fitted |= res.st[s].channel == v && res.st[s].lm.nfev > 0;
        if (!fitted)
            continue;
        for (size_t i = 0; i < d.n; i++) {
            double e = res.model[k][i] - truth_out[k][i];
            if (!d.use[i])
                continue;
            s2 += e * e;
            mx = fmax(mx, fabs(e));
            n++;
        }
        ratio = res.rms[k] / sd[k];
        printf("  %s %-2s RMS/noise %.3f (max %.2f)  fitted-true: RMS %.3f sd, max %.2f sd\n",
               w->id, mf_var_name(v), ratio, w->ratio_max, sqrt(s2 / (double)n) / sd[k],
               mx / sd[k]);
        if (w->unchecked && !strcmp(w->unchecked, mf_var_name(v)))
            continue;
        /* with outliers the RMS counts them: only the distance to the truth is checked */
        if (w->outliers == 0.0 && ratio > w->ratio_max)
            ok = 0;
        if (sqrt(s2 / (double)n) / sd[k] > w->diff_rms_max || mx / sd[k] > w->diff_max)
            ok = 0;
    }
    if (w->note) {
        /* the stage named says what it held (the keys the data cannot determine) */
        const char *colon = strchr(w->note, ':');
        int seen = 0;
        for (size_t s = 0; colon && s < res.nstages; s++)
            if (strlen(res.st[s].id) == (size_t)(colon - w->note) &&
                !strncmp(res.st[s].id, w->note, (size_t)(colon - w->note)))
                seen |= strstr(res.st[s].note, colon + 1) != NULL;
        printf("  %s note '%s': %s\n", w->id, w->note, seen ? "present" : "MISSING");
        if (!seen)
            ok = 0;
    }
    printf("  %s fit time %.2f s CPU, %.2f s elapsed (%zu points)\n", w->id, cpu, secs, d.n);
    /* one core: the process's CPU time (the elapsed time counts other load too) */
    if (w->seconds_max > 0.0 && cpu > w->seconds_max)
        ok = 0;
    if (ok != w->expect_pass)
        print_error("%s: the criteria %s, expected them to %s\n", w->id, ok ? "pass" : "fail",
                    w->expect_pass ? "pass" : "fail");
    for (int k = 0; k < MF_NOUT; k++)
        free(truth_out[k]);
    mf_fit_result_free(&res);
    free(resp);
#undef res
    mf_data_free(&d);
    remove(path);
    return ok == w->expect_pass;
}

static void run_rows(const struct fit_row *rows, size_t n)
{
    int all = 1;
    for (size_t i = 0; i < n; i++)
        all &= run_fit_row(&rows[i]);
    assert_true(all);
}

static void test_refit(void **state)
{
    static const struct fit_row rows[] = {
        {"mffit 1.1", "tir/MagicFormula61_Parameters.tir", 0, 0, 400, NULL, 0, 0, 1.2, 1.0, 4.0, 0, 1, NULL, NULL, NULL},
        /* from the generic file: Mx through the separable solve of the mx stage (the
         * example's Mx is a near-cancellation of large QSX2/QSX4/QSX7 terms) */
        {"mffit 1.2", "tir/MagicFormula61_Parameters.tir", 1, 0, 400, NULL, 0, 0, 1.2, 1.0, 4.0, 0, 1, NULL, NULL, NULL},
        {"mffit 1.3", "tir/MagicFormula52_Parameters.tir", 0, 0, 400, NULL, 0, 0, 1.2, 1.0, 4.0, 0, 1, NULL, NULL, NULL},
        {"mffit 1.4", "tir/MagicFormula52_Parameters.tir", 1, 0, 400, NULL, 0, 0, 1.2, 1.0, 4.0, 0, 1, NULL, NULL, NULL},
        {"mffit 1.5", "tir/MagicFormula62_Parameters.tir", 0, 0, 100, NULL, 0, 0, 1.2, 1.0, 4.0, 0, 1, NULL, NULL, NULL},
        /* MF 6.2 from the generic file, Mx included: the separable solve of the mx stage
         * (QSX1-4, QSX10 and QSX2 PPMX1 linear) reaches the noise on these 2500 points;
         * PPMX1 (no camber at the other pressures) is held and named */
        {"mffit 1.6", "tir/MagicFormula62_Parameters.tir", 1, 0, 100, NULL, 0, 0, 1.2, 1.0, 4.0, 0, 1, NULL, NULL, "mx:PPMX1 not determined by these data"},
    };
    (void)state;
    run_rows(rows, sizeof rows / sizeof rows[0]);
}

static void test_motorcycle(void **state)
{
    static const struct fit_row rows[] = {
        /* the motorcycle form, improved model, lean 0 ... 50 deg at 3 loads */
        {"mffit 8.1", "data:rear_180_55_ZR17.tir", 0, 0, 150, NULL, 0, 0, 1.2, 1.0, 4.0, 0, 1, NULL, NULL, NULL},
        {"mffit 8.2", "data:rear_180_55_ZR17.tir", 2, 0, 150, NULL, 0, 0, 1.2, 1.0, 4.0, 0, 1, NULL, NULL, NULL},
        /* without the 45-50 deg points the thesis distrusts (stick-slip) */
        {"mffit 8.3", "data:rear_180_55_ZR17.tir", 2, 0, 150, NULL, 0, 0, 1.2, 1.0, 4.0, 0, 1, NULL, "gamma:45:51", NULL},
        {"mffit 8.4", "data:front_120_70_ZR17.tir", 0, 0, 150, NULL, 0, 0, 1.2, 1.0, 4.0, 0, 1, NULL, NULL, NULL},
    };
    (void)state;
    run_rows(rows, sizeof rows / sizeof rows[0]);
}

static void test_speed(void **state)
{
    static const struct fit_row rows[] = {
        /* 9 alpha sweeps of 1111 points = 9999 points; pure Fy and Mz stages */
        {"mffit 2.1", "tir/MagicFormula61_Parameters.tir", 1, 1, 1111, "fy,mz", 0, 0, 1.2, 1.0, 4.0, 10.0, 1, NULL, NULL, NULL},
    };
    (void)state;
    run_rows(rows, sizeof rows / sizeof rows[0]);
}

static void test_robust(void **state)
{
    static const struct fit_row rows[] = {
        /* the control: a least-squares fit is pulled off by 2 % outliers of 30 sd */
        {"mffit 3.1", "tir/MagicFormula61_Parameters.tir", 0, 1, 400, "fy,mz", MF_LOSS_LINEAR, 0.05, 1.2, 0.15, 1.0, 0, 0, NULL, NULL, NULL},
        {"mffit 3.2", "tir/MagicFormula61_Parameters.tir", 0, 1, 400, "fy,mz", MF_LOSS_HUBER, 0.05, 1.2, 0.15, 1.0, 0, 1, NULL, NULL, NULL},
        {"mffit 3.3", "tir/MagicFormula61_Parameters.tir", 0, 1, 400, "fy,mz", MF_LOSS_SOFT_L1, 0.05, 1.2, 0.15, 1.0, 0, 1, NULL, NULL, NULL},
    };
    (void)state;
    run_rows(rows, sizeof rows / sizeof rows[0]);
}


/* ---- 4, 5: data -------------------------------------------------------------------------- */

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

struct data_row {
    const char *id;
    const char *text;          /* the CSV file */
    const char *map[3];
    const char *exclude;       /* VAR:LO:HI or NULL */
    int rc;                    /* 0 ok, -1 error */
    const char *msg;           /* error substring */
    int var;                   /* checked variable of row 0 (rc 0) */
    double value;              /* its SI value */
};

static void test_data(void **state)
{
    static const struct data_row rows[] = {
        {"mffit 4.1", "Fz[kN],alpha[deg],Fy[kN]\n4,2,-1.5\n4,3,-2\n", {NULL}, NULL, 0, NULL,
         MF_V_ALPHA, 2.0 * DEG},
        {"mffit 4.1b", "Fz[kN],alpha[deg],Fy[kN]\n4,2,-1.5\n4,3,-2\n", {NULL}, NULL, 0, NULL,
         MF_V_FY, -1500.0},
        {"mffit 4.2", "FZ,SA,FY,P[kPa]\n-4000,-2,100,250\n-4000,-3,150,250\n",
         {"Fz=-FZ:N", "alpha=SA:deg", "Fy=-FY"}, NULL, 0, NULL, MF_V_FZ, 4000.0},
        {"mffit 4.2b", "FZ,SA,FY,P[kPa]\n-4000,-2,100,250\n-4000,-3,150,250\n",
         {"Fz=-FZ:N", "alpha=SA:deg", "Fy=-FY"}, NULL, 0, NULL, MF_V_P, 250000.0},
        {"mffit 4.2c", "FZ,SA,FY\n-4000,-2,100\n", {"Fz=-FZ:N", "alpha=SA:deg", "Fy=-FY"}, NULL,
         0, NULL, MF_V_ALPHA, -2.0 * DEG},
        {"mffit 5.1", "alpha,Fy\n0.01,-100\n", {NULL}, NULL, -1, "missing column 'Fz'", 0, 0},
        {"mffit 5.2", "Fz,alpha,Fy\n4000,0.01,-100\n-100,0.02,-200\n", {NULL}, NULL, -1,
         ":3: Fz = -100 N", 0, 0},
        {"mffit 5.3", "Fz,alpha,Fy\n4000,5,-100\n", {NULL}, NULL, -1, "angles are read in rad", 0, 0},
        {"mffit 5.4", "Fz,alpha,t\n4000,0.01,1\n", {NULL}, NULL, -1,
         "no force or moment channel", 0, 0},
        {"mffit 5.5", "Fz,alpha,Fy[furlong]\n4000,0.01,-100\n", {NULL}, NULL, -1,
         "column 'Fy[furlong]': unknown unit", 0, 0},
        {"mffit 5.6", "Fz,alpha,FY\n4000,0.01,-100\n", {"Fy=FY:deg"}, NULL, -1,
         "unit 'deg' is not one of N", 0, 0},
        {"mffit 5.7", "Fz,alpha,Fy\n4000,0.01,-100\n", {"Fy=XX"}, NULL, -1, "no column 'XX'", 0, 0},
        {"mffit 5.8", "Fz,alpha,Fy\n4000,0.01,-100\n", {NULL}, "Fz:0:10000", -1,
         "removes all 1 points", 0, 0},
        {"mffit 5.9", "Fz,alpha,Fy\n4000,abc,-100\n", {NULL}, NULL, -1, "bad number", 0, 0},
        {"mffit 5.10", "Fz,alpha,Fy\n", {NULL}, NULL, -1, "no data rows", 0, 0},
        {"mffit 5.11", "Fz,alpha,Fy,P\n4000,0.01,-100,0\n", {NULL}, NULL, -1,
         "pressure 0 Pa is not positive", 0, 0},
    };
    mfmc_params start = read_tir("tir/MagicFormula61_Parameters.tir");
    (void)state;
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const struct data_row *w = &rows[i];
        mf_data_options o;
        mf_data d;
        char err[512] = "";
        const char *paths[1] = {"mffit_data.csv"};
        int rc;
        memset(&o, 0, sizeof o);
        for (size_t k = 0; k < 3 && w->map[k]; k++)
            o.map[o.nmap++] = w->map[k];
        if (w->exclude)
            assert_int_equal(mf_parse_rule(w->exclude, 0, &o.exclude[o.nexclude++], err,
                                           sizeof err), 0);
        write_text(paths[0], w->text);
        rc = mf_data_read(paths, 1, &o, &start, "test", &d, err, sizeof err);
        if (rc != w->rc || (w->msg && !strstr(err, w->msg)))
            print_error("%s: rc %d (expected %d), message '%s' (expected '%s')\n", w->id, rc,
                        w->rc, err, w->msg ? w->msg : "");
        assert_int_equal(rc, w->rc);
        if (w->msg)
            assert_non_null(strstr(err, w->msg));
        if (rc == 0) {
            MFMC_CHECK_CLOSE(w->id, mf_var_name(w->var), d.v[w->var][0], w->value, 1e-12);
            mf_data_free(&d);
        }
        remove(paths[0]);
    }
}

struct rule_row {
    const char *id, *text;
    int weight, rc;
    const char *msg;
    int var;
    double lo, hi, w;
};

static void test_rules(void **state)
{
    static const struct rule_row rows[] = {
        {"mffit 4.6", "gamma:3:5", 0, 0, NULL, MF_V_GAMMA, 3.0 * DEG, 5.0 * DEG, 1.0},
        {"mffit 4.7", "alpha:-2:2=4", 1, 0, NULL, MF_V_ALPHA, -2.0 * DEG, 2.0 * DEG, 4.0},
        {"mffit 4.7b", "Fz:0:2000=0.5", 1, 0, NULL, MF_V_FZ, 0.0, 2000.0, 0.5},
        {"mffit 5.12", "beta:1:2", 0, -1, "expected VAR:LO:HI", 0, 0, 0, 0},
        {"mffit 5.13", "alpha:2:1", 0, -1, "need LO <= HI", 0, 0, 0, 0},
        {"mffit 5.14", "alpha:1:2", 1, -1, "missing =W", 0, 0, 0, 0},
        {"mffit 5.15", "alpha:1:2=x", 1, -1, "weight must be a number >= 0", 0, 0, 0, 0},
        {"mffit 5.16", "alpha:1:2=3", 0, -1, "unexpected '='", 0, 0, 0, 0},
        {"mffit 5.17", "alpha:1", 0, -1, "expected VAR:LO:HI", 0, 0, 0, 0},
    };
    (void)state;
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const struct rule_row *w = &rows[i];
        mf_rule r;
        char err[256] = "";
        int rc = mf_parse_rule(w->text, w->weight, &r, err, sizeof err);
        if (rc != w->rc || (w->msg && !strstr(err, w->msg)))
            print_error("%s: rc %d, '%s'\n", w->id, rc, err);
        assert_int_equal(rc, w->rc);
        if (w->msg) {
            assert_non_null(strstr(err, w->msg));
            continue;
        }
        assert_int_equal(r.var, w->var);
        MFMC_CHECK_CLOSE(w->id, "lo", r.lo, w->lo, 1e-12);
        MFMC_CHECK_CLOSE(w->id, "hi", r.hi, w->hi, 1e-12);
        MFMC_CHECK_CLOSE(w->id, "weight", r.weight, w->w, 1e-12);
    }
}

/* TYDEX = CSV, segmentation without the sweep column, levels, resampling, exclusion,
 * weights on the synthetic programme */
static void test_programme_data(void **state)
{
    synth_mf_config c;
    double *cols[SYNTH_MF_NCOLS];
    const char *names[SYNTH_MF_NCOLS - 1];
    const double *cc[SYNTH_MF_NCOLS - 1];
    size_t n, k = 0;
    char err[512];
    mf_data_options o;
    mf_data a, b, t, r;
    const char *pa[1] = {"mffit_prog.csv"}, *pb[1] = {"mffit_nosweep.csv"},
               *pt[1] = {"mffit_prog.tdx"};
    (void)state;
    c = mf61_config(5, 100, 0);
    write_synth(&c, pa[0]);
    write_synth(&c, pt[0]);
    assert_int_equal(synth_mf_generate(&c, cols, &n, err, sizeof err), 0);
    for (int j = 0; j < SYNTH_MF_NCOLS; j++)
        if (strcmp(synth_mf_columns[j], "sweep")) {
            names[k] = synth_mf_columns[j];
            cc[k++] = cols[j];
        }
    assert_int_equal(table_write(pb[0], names, k, cc, n, NULL, err, sizeof err), 0);
    memset(&o, 0, sizeof o);
    assert_int_equal(mf_data_read(pa, 1, &o, &c.truth, "test", &a, err, sizeof err), 0);
    assert_int_equal(mf_data_read(pb, 1, &o, &c.truth, "test", &b, err, sizeof err), 0);
    assert_int_equal(mf_data_read(pt, 1, &o, &c.truth, "test", &t, err, sizeof err), 0);
    /* mffit 4.3: the TYDEX file is the CSV file */
    assert_int_equal(t.n, a.n);
    assert_int_equal(t.nsweeps, a.nsweeps);
    for (size_t i = 0; i < a.n; i++)
        for (int v = 0; v < MF_NV; v++)
            MFMC_CHECK_CLOSE("mffit 4.3", mf_var_name(v), t.v[v][i], a.v[v][i], 1e-12);
    /* mffit 4.4: automatic segmentation finds the programme's sweeps and kinds */
    printf("  mffit 4.4 sweeps: column %zu, automatic %zu\n", a.nsweeps, b.nsweeps);
    assert_int_equal(b.nsweeps, a.nsweeps);
    for (size_t s = 0; s < a.nsweeps; s++)
        assert_int_equal(b.sweep_kind[s], a.sweep_kind[s]);
    /* mffit 4.8: levels -- 3 loads, 3 cambers, 3 pressures; nominal ones */
    assert_int_equal(a.fz.n, 3);
    assert_int_equal(a.g.n, 3);
    assert_int_equal(a.p.n, 3);
    MFMC_CHECK_CLOSE_S("mffit 4.8", "nominal load level", a.fz.value[a.fz.nominal],
                       c.truth.FNOMIN, 0.01, c.truth.FNOMIN);
    MFMC_CHECK_CLOSE_S("mffit 4.8", "nominal camber level", a.g.value[a.g.nominal], 0.0, 1e-12,
                       1.0);
    /* mffit 4.5: resampling to 20 bins a sweep */
    o.resample = 20;
    assert_int_equal(mf_data_read(pa, 1, &o, &c.truth, "test", &r, err, sizeof err), 0);
    assert_true(r.n <= 20 * a.nsweeps && r.n >= 10 * a.nsweeps);
    assert_int_equal(r.nsweeps, a.nsweeps);
    mf_data_free(&r);
    /* mffit 4.6 / 4.7 applied: +4 deg excluded, |alpha| <= 2 deg weighted 4 */
    o.resample = 0;
    assert_int_equal(mf_parse_rule("gamma:3:5", 0, &o.exclude[o.nexclude++], err, sizeof err), 0);
    assert_int_equal(mf_parse_rule("alpha:-2:2=4", 1, &o.weight[o.nweight++], err, sizeof err), 0);
    assert_int_equal(mf_data_read(pa, 1, &o, &c.truth, "test", &r, err, sizeof err), 0);
    {
        size_t ex = 0;
        for (size_t i = 0; i < r.n; i++) {
            int in_g = r.v[MF_V_GAMMA][i] >= 3.0 * DEG && r.v[MF_V_GAMMA][i] <= 5.0 * DEG;
            int in_a = fabs(r.v[MF_V_ALPHA][i]) <= 2.0 * DEG;
            ex += (size_t)in_g;
            assert_int_equal(r.use[i], !in_g);
            MFMC_CHECK_CLOSE("mffit 4.7", "weight", r.w[i], in_a ? 4.0 : 1.0, 0.0);
        }
        assert_true(ex > 0);
        assert_int_equal(r.nexcluded, ex);
    }
    mf_data_free(&r);
    mf_data_free(&a);
    mf_data_free(&b);
    mf_data_free(&t);
    synth_mf_free(cols);
    remove(pa[0]);
    remove(pb[0]);
    remove(pt[0]);
}

/* ---- 6: coefficientCheck ----------------------------------------------------------------- */

struct check_row {
    const char *id, *file, *key;
    double value;       /* NaN: the file as it is */
    int fails;          /* expected number of failed checks, -1: at least one */
    const char *msg;
};

static void test_checks(void **state)
{
    static const struct check_row rows[] = {
        {"mffit 6.1", NULL, NULL, NAN, 0, NULL},
        {"mffit 6.2", NULL, "PCY1", -1.0, -1, "Cy = -1 is not > 0"},
        {"mffit 6.3", NULL, "PEY1", 2.0, -1, "Ey reaches"},
        {"mffit 6.4", NULL, "QBZ1", -5.0, -1, "Bt reaches"},
        {"mffit 6.5", NULL, "PDX1", -1.0, -1, "Dx reaches"},
        {"mffit 6.6", NULL, "RBX1", -1.0, -1, "Bxa reaches"},
        {"mffit 6.7", NULL, "QCZ1", 0.0, -1, "Ct = QCZ1 = 0 is not > 0"},
        {"mffit 6.8", NULL, "PCX1", 0.0, -1, "Cx = 0 is not > 0"},
        {"mffit 6.9", NULL, "QEZ1", 5.0, -1, "Et reaches"},
        {"mffit 6.10", NULL, "RBY1", -2.0, -1, "Byk reaches"},
        /* MFeval's own example of a set that fails its coefficientCheck */
        {"mffit 6.11", "tir/Model_Unstable.tir", NULL, NAN, -1, NULL},
        {"mffit 6.12", "tir/MagicFormula62_Parameters.tir", NULL, NAN, 0, NULL},
    };
    (void)state;
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const struct check_row *w = &rows[i];
        mfmc_params p = read_tir(w->file ? w->file : "tir/MagicFormula61_Parameters.tir");
        char buf[1024];
        int f;
        if (w->key)
            *mfmc_param_ptr(&p, mfmc_param_find(w->key)) = w->value;
        f = mf_coefficient_check(&p, buf, sizeof buf);
        printf("  %s: %d failed%s%s\n", w->id, f, buf[0] ? ": " : "", buf);
        if (w->fails >= 0)
            assert_int_equal(f, w->fails);
        else
            assert_true(f > 0);
        if (w->msg)
            assert_non_null(strstr(buf, w->msg));
    }
}

/* ---- 7: the written file, --fix, the report, bad starts -------------------------------- */

static void test_outputs(void **state)
{
    synth_mf_config c;
    mf_data_options o;
    mf_fit_options fo;
    mf_data d;
    mf_fit_result *res = calloc(1, sizeof *res);
    char err[512], tir[1024];
    const char *pa[1] = {"mffit_out.csv"};
    mfmc_params back, start;
    mfmc_tir_report rep;
    FILE *f;
    (void)state;
    assert_non_null(res);
    c = mf61_config(7, 60, 1);
    write_synth(&c, pa[0]);
    memset(&o, 0, sizeof o);
    memset(&fo, 0, sizeof fo);
    assert_int_equal(mf_data_read(pa, 1, &o, &c.truth, "test", &d, err, sizeof err), 0);
    /* mffit 7.3: --fix PKY1 holds it exactly; the fy stages still run */
    fo.fix[fo.nfix++] = "PKY1";
    fo.stages = "fy";
    fo.estimate = 1;
    start = c.truth;
    start.PKY1 *= 1.05;
    assert_int_equal(mf_fit_run(&d, &start, &fo, "test", res, err, sizeof err), 0);
    assert_true(res->fitted.PKY1 == start.PKY1);
    assert_int_equal(res->st[0].held[4], 1);
    assert_string_equal(res->st[0].key[4], "PKY1");
    /* mffit 7.1: written, read back identical, comments of the start file kept */
    mfmc_test_data_path(tir, sizeof tir, "tir/MagicFormula61_Parameters.tir");
    assert_int_equal(mf_write_tir(tir, "mffit_out.tir", &res->fitted, &d, 111, err, sizeof err), 0);
    memset(&rep, 0, sizeof rep);
    assert_int_equal(mfmc_tir_read("mffit_out.tir", &back, &rep), MFMC_OK);
    for (int i = 0; i < MFMC_PARAM_COUNT; i++)
        assert_true(*mfmc_param_cptr(&back, i) == *mfmc_param_cptr(&res->fitted, i));
    {
        char line[512];
        int found = 0;
        assert_non_null(f = fopen("mffit_out.tir", "r"));
        while (fgets(line, sizeof line, f))
            found |= strstr(line, "NEVER MODIFY THIS PARAMETER") != NULL;
        fclose(f);
        assert_true(found);
    }
    /* mffit 7.2: an unwritable place: an error, nothing left */
    assert_int_equal(mf_write_tir(tir, "no_such_dir/out.tir", &res->fitted, &d, 111, err,
                                  sizeof err), -1);
    assert_null(fopen("no_such_dir/out.tir.tmp", "r"));
    /* mffit 7.4: the report and its figures */
    assert_int_equal(mf_write_report("mffit_report.md", &d, res, tir, err, sizeof err), 0);
    {
        char buf[65536];
        size_t k;
        assert_non_null(f = fopen("mffit_report.md", "r"));
        k = fread(buf, 1, sizeof buf - 1, f);
        buf[k] = '\0';
        fclose(f);
        assert_non_null(strstr(buf, "## Stage 1: pure Fy, nominal load"));
        assert_non_null(strstr(buf, "Correlation matrix"));
        assert_non_null(strstr(buf, "| PKY1 |"));
        assert_non_null(strstr(buf, "--fix"));
        assert_non_null(strstr(buf, "E (6.1)"));
    }
    assert_non_null(f = fopen("mffit_report_fy0_nominal.svg", "r"));
    fclose(f);
    mf_fit_result_free(res);
    /* mffit 7.5: points the set clips are counted and named by flag (ALPMAX 0.05 rad
     * against sweeps to 12 deg), none with the fitted file (back: its ranges widened) */
    {
        double *outs[MF_NOUT] = {0};
        int flags = 0;
        size_t nw = 99;
        mfmc_params q = c.truth;
        assert_non_null(outs[1] = malloc(d.n * sizeof(double)));
        assert_int_equal(mf_eval_points_flags(&back, &d, 111, outs, &flags, &nw, err,
                                              sizeof err), 0);
        assert_int_equal(nw, 0);
        q.ALPMAX = 0.05;
        assert_int_equal(mf_eval_points_flags(&q, &d, 111, outs, &flags, &nw, err, sizeof err), 0);
        printf("  mffit 7.5: %zu of %zu points clipped, flags 0x%x\n", nw, d.n, (unsigned)flags);
        assert_true(nw > 0 && nw < d.n);
        assert_true(flags & MFMC_FLAG_CLIP_ALPHA);
        free(outs[1]);
    }
    /* mffit 5.18: a start of no Magic Formula family (FITTYP 42) is refused by name */
    start.FITTYP = 42.0;
    assert_int_equal(mf_fit_run(&d, &start, &fo, "test", res, err, sizeof err), -1);
    assert_non_null(strstr(err, "MF 5.2/6.1/6.2 and motorcycle files"));
    assert_non_null(strstr(err, "FITTYP 42"));
    mf_fit_result_free(res);
    /* mffit 5.19: only Fy data, stages mz: nothing to fit, said */
    start.FITTYP = 61.0;
    fo.stages = "fx";
    assert_int_equal(mf_fit_run(&d, &start, &fo, "test", res, err, sizeof err), -1);
    assert_non_null(strstr(err, "no stage could be fitted"));
    mf_fit_result_free(res);
    free(res);
    mf_data_free(&d);
    remove(pa[0]);
    remove("mffit_out.tir");
    remove("mffit_report.md");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_data),
        cmocka_unit_test(test_rules),
        cmocka_unit_test(test_programme_data),
        cmocka_unit_test(test_checks),
        cmocka_unit_test(test_outputs),
        cmocka_unit_test(test_refit),
        cmocka_unit_test(test_speed),
        cmocka_unit_test(test_motorcycle),
        cmocka_unit_test(test_robust),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
