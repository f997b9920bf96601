/*
 * batch_test.c -- the batch API (mfmc/batch.h) against the scalar calls.
 *
 * For every configuration of hconfig.h, a table of points -- ordinary ones and the edge
 * cases of the domain (Vx = 0, Fz = 0 lift-off, Fz < 0, large slips, |gamma| at 85 deg,
 * NaN/Inf inputs, camber beyond 89.5 deg) -- is evaluated once through the batch call and
 * once point by point; every requested field, status and flags word must be identical to
 * the bit.  Points that fail must leave their output elements untouched (sentinel check).
 * Then the argument rows: NULL arrays, half a transient pair, n = 0, partial field sets.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mfmc/batch.h"
#include "hconfig.h"
#include "testutil.h"

#define DEG (3.14159265358979323846 / 180.0)
#define SENTINEL 12345.678

/* One steady-state row: fz as a multiple of FNOMIN, the rest in SI (angles in deg). */
typedef struct steady_row {
    const char *id;
    double fz_rel, kappa, alpha_deg, gamma_deg, vx;
} steady_row;

/* One wheel-state row: rho as a fraction of R0 (h = (R0 - rho) cos gamma), speeds. */
typedef struct wheel_row {
    const char *id;
    double rho_rel, dhdt, gamma_deg, vx, vy, omega_rel; /* omega = omega_rel * vx / R0 */
} wheel_row;

static const steady_row steady_rows[] = {
    {"batch s.1 nominal", 1.0, 0.02, 3.0, 2.0, 16.7},
    {"batch s.2 combined", 1.3, -0.15, -8.0, -4.0, 25.0},
    {"batch s.3 standstill Vx = 0", 1.0, 0.1, 5.0, 1.0, 0.0},
    {"batch s.4 reversing", 0.8, 0.05, 4.0, 3.0, -10.0},
    {"batch s.5 lift-off Fz = 0", 0.0, 0.1, 5.0, 0.0, 16.7},
    {"batch s.6 negative load", -0.5, 0.1, 5.0, 0.0, 16.7},
    {"batch s.7 overload 3 Fz0", 3.0, 0.5, 30.0, 20.0, 50.0},
    {"batch s.8 extreme slips", 1.0, -1.0, 85.0, -85.0, 100.0},
    {"batch s.9 camber beyond 89.5 deg (EDOMAIN)", 1.0, 0.0, 0.0, 89.9, 16.7},
    {"batch s.10 NaN kappa (EDOMAIN)", 1.0, NAN, 0.0, 0.0, 16.7},
    {"batch s.11 Inf vx (EDOMAIN)", 1.0, 0.0, 0.0, 0.0, INFINITY},
    {"batch s.12 low speed", 0.9, 0.3, -20.0, 10.0, 0.2},
};
#define NSTEADY (sizeof steady_rows / sizeof steady_rows[0])

static const wheel_row wheel_rows[] = {
    {"batch w.1 rolling", 0.04, 0.0, 3.0, 16.7, -0.5, 1.0},
    {"batch w.2 braking", 0.05, 0.1, -10.0, 20.0, 1.0, 0.9},
    {"batch w.3 standstill", 0.04, 0.0, 2.0, 0.0, 0.0, 0.0},
    {"batch w.4 standstill, side velocity", 0.04, 0.0, 2.0, 0.0, 0.3, 0.0},
    {"batch w.5 airborne", -0.02, 0.5, 5.0, 16.7, 0.0, 1.0},
    {"batch w.6 deep", 0.15, -0.3, 40.0, 30.0, -3.0, 1.1},
    {"batch w.7 lean 85 deg", 0.03, 0.0, 85.0, 10.0, 0.0, 1.0},
    {"batch w.8 NaN h (EDOMAIN)", NAN, 0.0, 0.0, 10.0, 0.0, 1.0},
    {"batch w.9 reversing", 0.04, 0.0, -5.0, -8.0, 0.4, 1.0},
};
#define NWHEEL (sizeof wheel_rows / sizeof wheel_rows[0])

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

typedef struct cols {
    double *v[MFMC_FIELD_COUNT];
    int *status, *flags;
} cols;

static void cols_alloc(cols *c, size_t n)
{
    for (int f = 0; f < MFMC_FIELD_COUNT; f++) {
        c->v[f] = malloc(n * sizeof(double));
        assert_non_null(c->v[f]);
        for (size_t i = 0; i < n; i++)
            c->v[f][i] = SENTINEL;
    }
    c->status = calloc(n, sizeof(int));
    c->flags = calloc(n, sizeof(int));
    assert_non_null(c->status);
    assert_non_null(c->flags);
}

/* The batch outputs pointing into c: the fields with want[f] set, status and flags. */
static void cols_bind(cols *c, const int *want, mfmc_batch_out *out)
{
    memset(out, 0, sizeof *out);
    for (int f = 0; f < MFMC_FIELD_COUNT; f++)
        out->field[f] = want[f] ? c->v[f] : NULL;
    out->status = c->status;
    out->flags = c->flags;
}

static void cols_free(cols *c)
{
    for (int f = 0; f < MFMC_FIELD_COUNT; f++)
        free(c->v[f]);
    free(c->status);
    free(c->flags);
}

/* Compare the batch columns with scalar results point by point; `fields` lists the
 * requested fields (the others must stay at the sentinel). */
static void compare(const char *cfg, const char *const *ids, size_t n, const cols *c,
                    const int *want, const mfmc_result *ref, const int *ref_st)
{
    char id[200];
    for (size_t i = 0; i < n; i++) {
        snprintf(id, sizeof id, "%s / %s", cfg, ids[i]);
        MFMC_CHECK_STATUS(id, c->status[i], ref_st[i]);
        for (int f = 0; f < MFMC_FIELD_COUNT; f++) {
            int ok_point = ref_st[i] == MFMC_OK || ref_st[i] == MFMC_WARNING;
            double expect = (want[f] && ok_point) ? mfmc_result_field(&ref[i], f) : SENTINEL;
            if (!same_bits(c->v[f][i], expect)) {
                print_error("%s: field %s: batch %.17g, expected %.17g (bit-identical)\n", id,
                            mfmc_field_name(f), c->v[f][i], expect);
                fail();
            }
        }
        if ((ref_st[i] == MFMC_OK || ref_st[i] == MFMC_WARNING) &&
            c->flags[i] != ref[i].flags) {
            print_error("%s: flags %d, expected %d\n", id, c->flags[i], ref[i].flags);
            fail();
        }
    }
}

/* want: 0 = all fields, 1 = only fx, fy, mz, 2 = no field at all (status only) */
static void run_steady(const hconfig *cfg, mfmc_tyre *t, int want_set)
{
    const mfmc_params *p = mfmc_tyre_params(t);
    mfmc_options o = hconfig_options(cfg);
    double fz[NSTEADY], kappa[NSTEADY], alpha[NSTEADY], gamma[NSTEADY], vx[NSTEADY];
    double omega[NSTEADY];
    const char *ids[NSTEADY];
    mfmc_result ref[NSTEADY];
    int ref_st[NSTEADY], want[MFMC_FIELD_COUNT];
    mfmc_steady_batch in;
    mfmc_batch_out out;
    cols c;
    size_t nfail = 99, expect_fail = 0;
    int total, expect_total = MFMC_OK;

    for (int pass = 0; pass < 2; pass++) { /* pass 1: with a given omega */
        memset(&in, 0, sizeof in);
        for (size_t i = 0; i < NSTEADY; i++) {
            const steady_row *r = &steady_rows[i];
            mfmc_steady_input s;
            memset(&s, 0, sizeof s);
            ids[i] = r->id;
            fz[i] = r->fz_rel * p->FNOMIN;
            kappa[i] = r->kappa;
            alpha[i] = r->alpha_deg * DEG;
            gamma[i] = r->gamma_deg * DEG;
            vx[i] = r->vx;
            omega[i] = isfinite(r->vx) ? r->vx * (1.0 + r->kappa) / p->UNLOADED_RADIUS : 0.0;
            s.fz = fz[i];
            s.kappa = kappa[i];
            s.alpha = alpha[i];
            s.gamma = gamma[i];
            s.vx = vx[i];
            s.omega = omega[i];
            s.has_omega = pass;
            memset(&ref[i], 0, sizeof ref[i]);
            ref_st[i] = mfmc_eval_steady(t, &o, &s, &ref[i]);
        }
        expect_total = MFMC_OK;
        expect_fail = 0;
        for (size_t i = 0; i < NSTEADY; i++) {
            if (ref_st[i] == MFMC_WARNING && expect_total == MFMC_OK)
                expect_total = MFMC_WARNING;
            if (ref_st[i] != MFMC_OK && ref_st[i] != MFMC_WARNING) {
                if (expect_fail == 0)
                    expect_total = ref_st[i];
                expect_fail++;
            }
        }
        in.fz = fz;
        in.kappa = kappa;
        in.alpha = alpha;
        in.gamma = gamma;
        in.vx = vx;
        in.omega = pass ? omega : NULL;
        cols_alloc(&c, NSTEADY);
        for (int f = 0; f < MFMC_FIELD_COUNT; f++)
            want[f] = want_set == 0 ||
                      (want_set == 1 && (f == MFMC_FIELD_FX || f == MFMC_FIELD_FY ||
                                         f == MFMC_FIELD_MZ));
        cols_bind(&c, want, &out);
        total = mfmc_eval_steady_batch(t, &o, NSTEADY, &in, &out, &nfail);
        MFMC_CHECK_STATUS(cfg->id, total, expect_total);
        assert_int_equal(nfail, expect_fail);
        compare(cfg->id, ids, NSTEADY, &c, want, ref, ref_st);
        cols_free(&c);
    }
}

static void run_wheel(const hconfig *cfg, mfmc_tyre *t, int transient)
{
    const mfmc_params *p = mfmc_tyre_params(t);
    mfmc_options o = hconfig_options(cfg);
    double h[NWHEEL], dhdt[NWHEEL], gamma[NWHEEL], vx[NWHEEL], vy[NWHEEL], omega[NWHEEL];
    double u[NWHEEL], v[NWHEEL];
    const char *ids[NWHEEL];
    mfmc_result ref[NWHEEL];
    int ref_st[NWHEEL], want[MFMC_FIELD_COUNT];
    mfmc_wheel_batch in;
    mfmc_batch_out out;
    cols c;
    size_t nfail = 99, expect_fail = 0;

    memset(&in, 0, sizeof in);
    for (size_t i = 0; i < NWHEEL; i++) {
        const wheel_row *r = &wheel_rows[i];
        mfmc_wheel_input w;
        memset(&w, 0, sizeof w);
        ids[i] = r->id;
        h[i] = (p->UNLOADED_RADIUS * (1.0 - r->rho_rel)) * cos(r->gamma_deg * DEG);
        dhdt[i] = r->dhdt;
        gamma[i] = r->gamma_deg * DEG;
        vx[i] = r->vx;
        vy[i] = r->vy;
        omega[i] = r->omega_rel * (r->vx != 0.0 ? r->vx : 1.0) / p->UNLOADED_RADIUS;
        u[i] = 0.001 * (double)i;
        v[i] = -0.002 * (double)i;
        w.h = h[i];
        w.dhdt = dhdt[i];
        w.gamma = gamma[i];
        w.vx = vx[i];
        w.vy = vy[i];
        w.omega = omega[i];
        w.transient = transient;
        w.u = u[i];
        w.v = v[i];
        memset(&ref[i], 0, sizeof ref[i]);
        ref_st[i] = mfmc_eval_wheel(t, &o, &w, &ref[i]);
        if (ref_st[i] != MFMC_OK && ref_st[i] != MFMC_WARNING)
            expect_fail++;
    }
    in.h = h;
    in.dhdt = dhdt;
    in.gamma = gamma;
    in.vx = vx;
    in.vy = vy;
    in.omega = omega;
    in.u = transient ? u : NULL;
    in.v = transient ? v : NULL;
    cols_alloc(&c, NWHEEL);
    for (int f = 0; f < MFMC_FIELD_COUNT; f++)
        want[f] = 1;
    cols_bind(&c, want, &out);
    (void)mfmc_eval_wheel_batch(t, &o, NWHEEL, &in, &out, &nfail);
    assert_int_equal(nfail, expect_fail);
    compare(cfg->id, ids, NWHEEL, &c, want, ref, ref_st);
    cols_free(&c);
}

static void test_identical(void **state)
{
    (void)state;
    for (size_t k = 0; k < HCONFIG_COUNT; k++) {
        mfmc_tyre *t = NULL;
        MFMC_CHECK_STATUS(hconfigs[k].id, hconfig_load(&hconfigs[k], &t), MFMC_OK);
        for (int want = 0; want < 3; want++)
            run_steady(&hconfigs[k], t, want);
        run_wheel(&hconfigs[k], t, 0);
        run_wheel(&hconfigs[k], t, 1);
        mfmc_tyre_free(&t);
    }
}

/*
 * The vectorised path (MF 5.2 / 6.1, standard model, use modes 111 and 121): random points
 * over the whole domain of the sweep -- loads from -0.5 to 3 Fz0, |kappa| <= 1, |alpha| up
 * to 85 deg, |gamma| up to 89.9 deg (beyond 89.5 is an error), Vx from -50 to 100 m/s with
 * exact zeros and low speeds, pressures including negative ones, NaN and Inf -- in a
 * count that is not a multiple of the kernel's block, with and without omega and a given
 * pressure, mounted on either side; every field, flag and status identical to the bit.
 * The other use modes and MF 6.2 take the scalar path inside the batch, which the same
 * comparison covers.
 */
static double lcg_unit(uint64_t *s)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*s >> 11) * (1.0 / 9007199254740992.0);
}

#define NRANDOM 1501

static void random_points(const mfmc_params *p, uint64_t seed, double *fz, double *kappa,
                          double *alpha, double *gamma, double *vx, double *phit,
                          double *pressure, double *omega)
{
    uint64_t s = seed;
    for (size_t i = 0; i < NRANDOM; i++) {
        double u = lcg_unit(&s);
        fz[i] = p->FNOMIN * (-0.5 + 3.5 * lcg_unit(&s));
        kappa[i] = -1.0 + 2.0 * lcg_unit(&s);
        alpha[i] = (-85.0 + 170.0 * lcg_unit(&s)) * DEG;
        gamma[i] = (-89.9 + 179.8 * lcg_unit(&s)) * DEG;
        vx[i] = -50.0 + 150.0 * lcg_unit(&s);
        if (u < 0.05)
            vx[i] = 0.0;
        else if (u < 0.12)
            vx[i] = p->VXLOW * (-1.5 + 3.0 * lcg_unit(&s));
        phit[i] = -0.2 + 0.4 * lcg_unit(&s);
        pressure[i] = p->INFLPRES * (0.5 + lcg_unit(&s));
        if (u > 0.99)
            pressure[i] = -1000.0;
        omega[i] = vx[i] * (1.0 + kappa[i]) / p->UNLOADED_RADIUS;
        if (u > 0.985 && u <= 0.99)
            kappa[i] = NAN;
        if (u > 0.98 && u <= 0.985)
            alpha[i] = INFINITY;
    }
}

static void test_vector_random(void **state)
{
    static const char *const files[] = {"tir/MagicFormula52_Parameters.tir",
                                        "tir/MagicFormula61_Parameters.tir",
                                        "tir/MagicFormula62_Parameters.tir"};
    static const int modes[] = {111, 121, 211};
    static const int sides[] = {0, 1, -1};
    static double fz[NRANDOM], kappa[NRANDOM], alpha[NRANDOM], gamma[NRANDOM], vx[NRANDOM];
    static double phit[NRANDOM], pressure[NRANDOM], omega[NRANDOM];
    static mfmc_result ref[NRANDOM];
    static int ref_st[NRANDOM];
    static const char *ids[NRANDOM];
    int want[MFMC_FIELD_COUNT];
    (void)state;
    for (int f = 0; f < MFMC_FIELD_COUNT; f++)
        want[f] = 1;
    for (size_t k = 0; k < sizeof files / sizeof files[0]; k++) {
        hconfig cfg = {"random", 0, files[k], MFMC_MODEL_STANDARD, 111, 0};
        mfmc_tyre *t = NULL;
        MFMC_CHECK_STATUS(files[k], hconfig_load(&cfg, &t), MFMC_OK);
        random_points(mfmc_tyre_params(t), 20261214u + k, fz, kappa, alpha, gamma, vx, phit,
                      pressure, omega);
        for (size_t m = 0; m < sizeof modes / sizeof modes[0]; m++) {
            for (size_t sd = 0; sd < sizeof sides / sizeof sides[0]; sd++) {
                for (int variant = 0; variant < 2; variant++) {
                    /* variant 1: omega, phit and pressure given */
                    mfmc_options o = {.model = MFMC_MODEL_STANDARD, .use_mode = modes[m],
                                      .side = sides[sd]};
                    mfmc_steady_batch in = {fz, kappa, alpha, gamma, vx,
                                            variant ? phit : NULL,
                                            variant ? pressure : NULL,
                                            variant ? omega : NULL};
                    mfmc_batch_out out;
                    cols c;
                    char id[160];
                    size_t nfail = 0;
                    for (size_t i = 0; i < NRANDOM; i++) {
                        mfmc_steady_input si = {fz[i], kappa[i], alpha[i], gamma[i], vx[i],
                                                variant ? phit[i] : 0.0,
                                                variant ? pressure[i] : 0.0,
                                                variant ? omega[i] : 0.0, variant};
                        memset(&ref[i], 0, sizeof ref[i]);
                        ref_st[i] = mfmc_eval_steady(t, &o, &si, &ref[i]);
                        ids[i] = "random point";
                    }
                    cols_alloc(&c, NRANDOM);
                    cols_bind(&c, want, &out);
                    (void)mfmc_eval_steady_batch(t, &o, NRANDOM, &in, &out, &nfail);
                    snprintf(id, sizeof id, "batch r %s mode %d side %d variant %d",
                             files[k], modes[m], sides[sd], variant);
                    compare(id, ids, NRANDOM, &c, want, ref, ref_st);
                    cols_free(&c);
                }
            }
        }
        mfmc_tyre_free(&t);
    }
}

/*
 * The motorcycle form's kernels (mc_batch.c: the whole point vectorised, legacy and
 * improved model, steady state and wheel level with steady-state slips): random points over
 * the sweep domain -- loads from -0.5 to 3 Fz0 with exact zeros, zero slips, camber up to
 * +-1.5 rad with exact +-1.5 and beyond 89.5 deg (an error), Vx from -50 to 100 m/s with
 * exact zeros and values around VXLOW, wheel heights from lift-off (rho < 0) to 0.15 R0,
 * NaN, Inf and negative pressures mixed in -- in a count that is not a multiple of the
 * block, with and without the optional arrays, on either side, in use modes with and
 * without the limit checks; every field, flag and status identical to the bit, failing
 * points untouched, nfail exact.  A property set with the MF-Swift step (6.10), which the
 * kernel leaves to the scalar call, rides along (rows .9, .10).
 */
enum { MC_STEADY, MC_WHEEL };
static const struct {
    const char *id;
    const char *file;
    int model, use_mode, side, kind, variant, swift;
} mc_rows[] = {
    {"batch m.1 front legacy steady 111", "front_120_70_ZR17.tir", MFMC_MODEL_LEGACY, 111, 0,
     MC_STEADY, 0, 0},
    {"batch m.2 front improved steady 111, optional arrays, right", "front_120_70_ZR17.tir",
     MFMC_MODEL_IMPROVED, 111, -1, MC_STEADY, 1, 0},
    {"batch m.3 rear legacy steady 211 (no limits), optional arrays, left",
     "rear_180_55_ZR17.tir", MFMC_MODEL_LEGACY, 211, 1, MC_STEADY, 1, 0},
    {"batch m.4 rear improved steady 211, right", "rear_180_55_ZR17.tir", MFMC_MODEL_IMPROVED,
     211, -1, MC_STEADY, 0, 0},
    {"batch m.5 front legacy wheel 111, optional arrays, left", "front_120_70_ZR17.tir",
     MFMC_MODEL_LEGACY, 111, 1, MC_WHEEL, 1, 0},
    {"batch m.6 front improved wheel 111", "front_120_70_ZR17.tir", MFMC_MODEL_IMPROVED, 111,
     0, MC_WHEEL, 0, 0},
    {"batch m.7 rear improved wheel 211, optional arrays, right", "rear_180_55_ZR17.tir",
     MFMC_MODEL_IMPROVED, 211, -1, MC_WHEEL, 1, 0},
    {"batch m.8 rear legacy wheel 211", "rear_180_55_ZR17.tir", MFMC_MODEL_LEGACY, 211, 0,
     MC_WHEEL, 0, 0},
    {"batch m.9 front improved wheel with MF-Swift (scalar path)", "front_120_70_ZR17.tir",
     MFMC_MODEL_IMPROVED, 111, 0, MC_WHEEL, 1, 1},
    {"batch m.10 front legacy wheel with MF-Swift keys (no step: kernel)",
     "front_120_70_ZR17.tir", MFMC_MODEL_LEGACY, 111, -1, MC_WHEEL, 0, 1},
};

#define NMC 1501

/* One random input of the sweep, with exact zeros (prob. zero) and the special values. */
static double mc_pick(uint64_t *s, double lo, double hi, double zero)
{
    double u = lcg_unit(s);
    if (u < zero)
        return 0.0;
    return lo + (hi - lo) * lcg_unit(s);
}

static void test_mc_random(void **state)
{
    static double a[10][NMC];
    static mfmc_result ref[NMC];
    static int ref_st[NMC];
    static const char *ids[NMC];
    int want[MFMC_FIELD_COUNT];
    (void)state;
    for (int f = 0; f < MFMC_FIELD_COUNT; f++)
        want[f] = 1;
    for (size_t k = 0; k < sizeof mc_rows / sizeof mc_rows[0]; k++) {
        hconfig cfg = {mc_rows[k].id, 1, mc_rows[k].file, mc_rows[k].model,
                       mc_rows[k].use_mode, 0};
        mfmc_options o = hconfig_options(&cfg);
        mfmc_tyre *t = NULL;
        mfmc_params p;
        mfmc_batch_out out;
        cols c;
        uint64_t seed = 20261219u + k;
        size_t nfail = 0, expect_fail = 0;
        const int var = mc_rows[k].variant;
        MFMC_CHECK_STATUS(mc_rows[k].id, hconfig_load(&cfg, &t), MFMC_OK);
        if (mc_rows[k].swift) {
            char err[300];
            p = *mfmc_tyre_params(t);
            p.Q_V2 = 0.04;
            p.Q_FCX = 0.3;
            p.Q_FCY = 0.4;
            mfmc_tyre_free(&t);
            MFMC_CHECK_STATUS(mc_rows[k].id, mfmc_tyre_create(&p, NULL, &t, err, sizeof err),
                              MFMC_OK);
        }
        p = *mfmc_tyre_params(t);
        o.side = mc_rows[k].side;
        for (size_t i = 0; i < NMC; i++) {
            double u = lcg_unit(&seed);
            memset(&ref[i], 0, sizeof ref[i]);
            ids[i] = "random point";
            if (mc_rows[k].kind == MC_STEADY) {
                mfmc_steady_input si;
                memset(&si, 0, sizeof si);
                si.fz = a[0][i] = p.FNOMIN * mc_pick(&seed, -0.5, 3.0, 0.04);
                si.kappa = a[1][i] = mc_pick(&seed, -1.0, 1.0, 0.1);
                si.alpha = a[2][i] = mc_pick(&seed, -85.0, 85.0, 0.1) * DEG;
                si.gamma = a[3][i] = mc_pick(&seed, -1.5, 1.5, 0.05);
                si.vx = a[4][i] = mc_pick(&seed, -50.0, 100.0, 0.05);
                a[5][i] = mc_pick(&seed, -0.2, 0.2, 0.0);
                a[6][i] = p.INFLPRES * mc_pick(&seed, 0.5, 1.5, 0.1);
                a[7][i] = si.vx * (1.0 + si.kappa) / p.UNLOADED_RADIUS;
                if (u < 0.08)
                    si.vx = a[4][i] = p.VXLOW * (-1.5 + 3.0 * lcg_unit(&seed));
                else if (u < 0.1)
                    si.gamma = a[3][i] = u < 0.09 ? 1.5 : -1.5;
                else if (u > 0.995)
                    si.gamma = a[3][i] = 89.9 * DEG; /* EDOMAIN */
                else if (u > 0.99)
                    a[6][i] = -1000.0; /* EDOMAIN when given */
                else if (u > 0.985)
                    si.kappa = a[1][i] = NAN;
                else if (u > 0.98)
                    a[7][i] = INFINITY; /* EDOMAIN when given */
                if (var) {
                    si.phit = a[5][i];
                    si.pressure = a[6][i];
                    si.omega = a[7][i];
                    si.has_omega = 1;
                }
                ref_st[i] = mfmc_eval_steady(t, &o, &si, &ref[i]);
            } else {
                mfmc_wheel_input w;
                double g = mc_pick(&seed, -1.5, 1.5, 0.05);
                double rho = p.UNLOADED_RADIUS * mc_pick(&seed, -0.05, 0.15, 0.02);
                memset(&w, 0, sizeof w);
                if (u < 0.1 && u >= 0.08)
                    g = u < 0.09 ? 1.5 : -1.5;
                w.h = a[0][i] = (p.UNLOADED_RADIUS - rho) * cos(g);
                w.gamma = a[2][i] = g;
                w.vx = a[3][i] = mc_pick(&seed, -50.0, 100.0, 0.05);
                if (u < 0.04)
                    w.vx = a[3][i] = p.VXLOW * (-1.5 + 3.0 * lcg_unit(&seed));
                w.vy = a[4][i] = mc_pick(&seed, -30.0, 30.0, 0.15);
                /* about free rolling, and exactly w.vx / R0 (zero slip near) in some */
                w.omega = a[5][i] = w.vx / p.UNLOADED_RADIUS *
                                    (u > 0.5 ? 1.0 : mc_pick(&seed, 0.0, 2.0, 0.05));
                a[1][i] = mc_pick(&seed, -2.0, 2.0, 0.2);
                a[6][i] = mc_pick(&seed, -0.2, 0.2, 0.0);
                a[7][i] = p.INFLPRES * mc_pick(&seed, 0.5, 1.5, 0.1);
                if (u > 0.995)
                    w.gamma = a[2][i] = -89.9 * DEG; /* EDOMAIN */
                else if (u > 0.99)
                    a[7][i] = -1000.0; /* EDOMAIN when given */
                else if (u > 0.985)
                    w.h = a[0][i] = NAN;
                else if (u > 0.98)
                    w.vy = a[4][i] = INFINITY;
                if (var) {
                    w.dhdt = a[1][i];
                    w.phit = a[6][i];
                    w.pressure = a[7][i];
                }
                ref_st[i] = mfmc_eval_wheel(t, &o, &w, &ref[i]);
            }
            if (ref_st[i] != MFMC_OK && ref_st[i] != MFMC_WARNING)
                expect_fail++;
        }
        cols_alloc(&c, NMC);
        cols_bind(&c, want, &out);
        if (mc_rows[k].kind == MC_STEADY) {
            mfmc_steady_batch in = {a[0], a[1], a[2], a[3], a[4], var ? a[5] : NULL,
                                    var ? a[6] : NULL, var ? a[7] : NULL};
            (void)mfmc_eval_steady_batch(t, &o, NMC, &in, &out, &nfail);
        } else {
            mfmc_wheel_batch in = {a[0], var ? a[1] : NULL, a[2], a[3], a[4], a[5],
                                   var ? a[6] : NULL, var ? a[7] : NULL, NULL, NULL};
            (void)mfmc_eval_wheel_batch(t, &o, NMC, &in, &out, &nfail);
        }
        assert_true(expect_fail > 0); /* the rows include failing points */
        assert_int_equal(nfail, expect_fail);
        compare(mc_rows[k].id, ids, NMC, &c, want, ref, ref_st);
        cols_free(&c);
        mfmc_tyre_free(&t);
    }
}

/*
 * Sizes and layouts (issue 17): the batch copies its results out a field at a time, so
 * every size -- one partial block, many blocks, a remainder -- and arrays that sit 8 bytes
 * past page boundaries (unaligned for the vector code, all in the same cache sets) must
 * give the scalar call's doubles, and a failing point's elements must stay untouched.
 * Random points as above, the wheel level's over its sweep domain (deflections from -0.05
 * to 0.15 R0, |gamma| up to 89.9 deg, dh/dt +-2 m/s, Vx -50 ... 100 m/s with zeros, Vy
 * +-30 m/s, spins -350 ... 700 rad/s, NaN and negative pressures), both vectorised
 * (standard model of MF 5.2 and 6.1 in use modes 111 and 121) and not.
 */
enum { L_MALLOC, L_ODD };
enum { K_STEADY, K_WHEEL, K_TRANSIENT };
static const struct {
    const char *id;
    int cfg;      /* index into hconfigs */
    int use_mode; /* 0: the configuration's */
    int kind, layout, side;
    size_t n;
} layout_rows[] = {
    {"batch l.1 mf61 steady, N = 100, odd offsets", 6, 0, K_STEADY, L_ODD, 0, 100},
    {"batch l.2 mf61 steady, N = 20000, malloc", 6, 0, K_STEADY, L_MALLOC, 0, 20000},
    {"batch l.3 mf61 steady 121, N = 20001, odd offsets, right side", 6, 121, K_STEADY, L_ODD,
     -1, 20001},
    {"batch l.4 mf61 wheel, N = 100, odd offsets", 6, 0, K_WHEEL, L_ODD, 0, 100},
    {"batch l.5 mf61 wheel, N = 20000, malloc, right side", 6, 0, K_WHEEL, L_MALLOC, -1,
     20000},
    {"batch l.6 mf61 wheel 121, N = 65, odd offsets, left side", 6, 121, K_WHEEL, L_ODD, 1,
     65},
    {"batch l.7 mf52 wheel, N = 333, odd offsets", 4, 0, K_WHEEL, L_ODD, 0, 333},
    {"batch l.8 mf52 wheel 121, N = 1000, malloc, right side", 4, 121, K_WHEEL, L_MALLOC, -1,
     1000},
    {"batch l.9 mf61 wheel 211 (scalar path), N = 500, odd offsets", 6, 211, K_WHEEL, L_ODD,
     0, 500},
    {"batch l.10 mf61 transient wheel (scalar path), N = 300", 6, 0, K_TRANSIENT, L_ODD, 0,
     300},
    {"batch l.11 mf62 wheel (scalar path), N = 200", 12, 0, K_WHEEL, L_ODD, 0, 200},
    {"batch l.12 mc97 front improved steady, N = 1000, odd offsets", 1, 0, K_STEADY, L_ODD, 0,
     1000},
    {"batch l.13 mc97 front legacy steady, N = 777, malloc, right side", 0, 0, K_STEADY,
     L_MALLOC, -1, 777},
    {"batch l.14 mc97 rear improved wheel, N = 1000, odd offsets", 3, 0, K_WHEEL, L_ODD, 0,
     1000},
    {"batch l.15 mc97 front legacy wheel, N = 129, malloc, left side", 0, 0, K_WHEEL,
     L_MALLOC, 1, 129},
    {"batch l.16 mc97 rear legacy transient wheel, N = 100", 2, 0, K_TRANSIENT, L_ODD, 0, 100},
    {"batch l.17 mc97 rear improved steady 211, N = 20000, malloc, left side", 3, 211,
     K_STEADY, L_MALLOC, 1, 20000},
    {"batch l.18 mc97 rear legacy wheel 211, N = 20001, odd offsets, right side", 2, 211,
     K_WHEEL, L_ODD, -1, 20001},
    {"batch l.19 mc97 front improved wheel, N = 31 (under a block), malloc", 1, 0, K_WHEEL,
     L_MALLOC, 0, 31},
    {"batch l.20 mc97 front legacy steady, N = 33, odd offsets", 0, 0, K_STEADY, L_ODD, 0,
     33},
};

/* n doubles 8 bytes past a page boundary (L_ODD) or from malloc; *base for free(). */
static double *layout_alloc(size_t n, int layout, void **base)
{
    if (layout == L_ODD) {
        char *b = aligned_alloc(4096, ((n * sizeof(double) + 8 + 4095) / 4096) * 4096);
        assert_non_null(b);
        *base = b;
        return (double *)(void *)(b + 8);
    }
    *base = malloc(n * sizeof(double));
    assert_non_null(*base);
    return *base;
}

#define LAYOUT_INPUTS 11

static void test_layouts(void **state)
{
    (void)state;
    for (size_t k = 0; k < sizeof layout_rows / sizeof layout_rows[0]; k++) {
        const size_t n = layout_rows[k].n;
        const int kind = layout_rows[k].kind, layout = layout_rows[k].layout;
        hconfig cfg = hconfigs[layout_rows[k].cfg];
        mfmc_tyre *t = NULL;
        const mfmc_params *p;
        mfmc_options o;
        void *ibase[LAYOUT_INPUTS], *obase[MFMC_FIELD_COUNT];
        double *a[LAYOUT_INPUTS], *col[MFMC_FIELD_COUNT];
        int *status = malloc(n * sizeof(int)), *flags = malloc(n * sizeof(int));
        int *ref_st = malloc(n * sizeof(int));
        mfmc_result *ref = malloc(n * sizeof *ref);
        mfmc_batch_out out;
        size_t nfail = 0, expect_fail = 0;
        uint64_t seed = 20261218u + k;

        assert_non_null(status);
        assert_non_null(flags);
        assert_non_null(ref_st);
        assert_non_null(ref);
        if (layout_rows[k].use_mode)
            cfg.use_mode = layout_rows[k].use_mode;
        MFMC_CHECK_STATUS(layout_rows[k].id, hconfig_load(&cfg, &t), MFMC_OK);
        p = mfmc_tyre_params(t);
        o = hconfig_options(&cfg);
        o.side = layout_rows[k].side;
        for (int i = 0; i < LAYOUT_INPUTS; i++)
            a[i] = layout_alloc(n, layout, &ibase[i]);
        memset(&out, 0, sizeof out);
        for (int f = 0; f < MFMC_FIELD_COUNT; f++) {
            col[f] = layout_alloc(n, layout, &obase[f]);
            for (size_t i = 0; i < n; i++)
                col[f][i] = SENTINEL;
            out.field[f] = col[f];
        }
        out.status = status;
        out.flags = flags;
        for (size_t i = 0; i < n; i++) {
            double u = lcg_unit(&seed);
            memset(&ref[i], 0, sizeof ref[i]);
            if (kind == K_STEADY) {
                mfmc_steady_input si;
                memset(&si, 0, sizeof si);
                si.fz = a[0][i] = p->FNOMIN * (-0.5 + 3.5 * lcg_unit(&seed));
                si.kappa = a[1][i] = -1.0 + 2.0 * lcg_unit(&seed);
                si.alpha = a[2][i] = (-85.0 + 170.0 * lcg_unit(&seed)) * DEG;
                si.gamma = a[3][i] = (-89.9 + 179.8 * lcg_unit(&seed)) * DEG;
                si.vx = a[4][i] = u < 0.05 ? 0.0 : -50.0 + 150.0 * lcg_unit(&seed);
                si.phit = a[5][i] = -0.2 + 0.4 * lcg_unit(&seed);
                si.pressure = a[6][i] = u > 0.99 ? -1000.0 : p->INFLPRES * (0.5 + lcg_unit(&seed));
                if (u > 0.985 && u <= 0.99)
                    si.kappa = a[1][i] = NAN;
                ref_st[i] = mfmc_eval_steady(t, &o, &si, &ref[i]);
            } else {
                mfmc_wheel_input w;
                double g = (-89.9 + 179.8 * lcg_unit(&seed)) * DEG;
                double rho = p->UNLOADED_RADIUS * (-0.05 + 0.2 * lcg_unit(&seed));
                memset(&w, 0, sizeof w);
                w.h = a[0][i] = (p->UNLOADED_RADIUS - rho) * cos(g);
                w.dhdt = a[1][i] = -2.0 + 4.0 * lcg_unit(&seed);
                w.gamma = a[2][i] = g;
                w.vx = a[3][i] = u < 0.05 ? 0.0 : -50.0 + 150.0 * lcg_unit(&seed);
                w.vy = a[4][i] = -30.0 + 60.0 * lcg_unit(&seed);
                w.omega = a[5][i] = -350.0 + 1050.0 * lcg_unit(&seed);
                w.phit = a[6][i] = -0.2 + 0.4 * lcg_unit(&seed);
                w.pressure = a[7][i] = u > 0.99 ? -1000.0 : p->INFLPRES * (0.5 + lcg_unit(&seed));
                w.transient = kind == K_TRANSIENT;
                w.u = a[8][i] = 0.05 * (2.0 * lcg_unit(&seed) - 1.0);
                w.v = a[9][i] = 0.05 * (2.0 * lcg_unit(&seed) - 1.0);
                if (u > 0.985 && u <= 0.99)
                    w.h = a[0][i] = NAN;
                ref_st[i] = mfmc_eval_wheel(t, &o, &w, &ref[i]);
            }
            if (ref_st[i] != MFMC_OK && ref_st[i] != MFMC_WARNING)
                expect_fail++;
        }
        if (kind == K_STEADY) {
            mfmc_steady_batch in = {a[0], a[1], a[2], a[3], a[4], a[5], a[6], NULL};
            (void)mfmc_eval_steady_batch(t, &o, n, &in, &out, &nfail);
        } else {
            mfmc_wheel_batch in = {a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7],
                                   kind == K_TRANSIENT ? a[8] : NULL,
                                   kind == K_TRANSIENT ? a[9] : NULL};
            (void)mfmc_eval_wheel_batch(t, &o, n, &in, &out, &nfail);
        }
        assert_true(expect_fail > 0 || n < 200); /* the rows include failing points */
        assert_int_equal(nfail, expect_fail);
        for (size_t i = 0; i < n; i++) {
            int good = ref_st[i] == MFMC_OK || ref_st[i] == MFMC_WARNING;
            if (status[i] != ref_st[i]) {
                print_error("%s: point %zu: status %d, expected %d\n", layout_rows[k].id, i,
                            status[i], ref_st[i]);
                fail();
            }
            if (good && flags[i] != ref[i].flags) {
                print_error("%s: point %zu: flags %d, expected %d\n", layout_rows[k].id, i,
                            flags[i], ref[i].flags);
                fail();
            }
            for (int f = 0; f < MFMC_FIELD_COUNT; f++) {
                double expect = good ? mfmc_result_field(&ref[i], f) : SENTINEL;
                if (!same_bits(col[f][i], expect)) {
                    print_error("%s: point %zu: field %s: batch %.17g, expected %.17g "
                                "(bit-identical)\n", layout_rows[k].id, i, mfmc_field_name(f),
                                col[f][i], expect);
                    fail();
                }
            }
        }
        for (int i = 0; i < LAYOUT_INPUTS; i++)
            free(ibase[i]);
        for (int f = 0; f < MFMC_FIELD_COUNT; f++)
            free(obase[f]);
        free(status);
        free(flags);
        free(ref_st);
        free(ref);
        mfmc_tyre_free(&t);
    }
}

/* Argument rows: id, what is wrong, expected status. */
enum arg_case { A_NULL_TYRE, A_NULL_IN, A_NULL_OUT, A_NULL_FZ, A_ZERO_N, A_HALF_TRANSIENT,
                A_NULL_H, A_BAD_MODEL };
static const struct {
    const char *id;
    int what;
    int expect;
} arg_rows[] = {
    {"batch a.1 NULL tyre", A_NULL_TYRE, MFMC_EINVAL},
    {"batch a.2 NULL inputs", A_NULL_IN, MFMC_EINVAL},
    {"batch a.3 NULL outputs", A_NULL_OUT, MFMC_EINVAL},
    {"batch a.4 NULL required array fz", A_NULL_FZ, MFMC_EINVAL},
    {"batch a.5 n = 0 writes nothing", A_ZERO_N, MFMC_OK},
    {"batch a.6 u without v", A_HALF_TRANSIENT, MFMC_EINVAL},
    {"batch a.7 NULL required array h", A_NULL_H, MFMC_EINVAL},
    {"batch a.8 bad model fails every point", A_BAD_MODEL, MFMC_EINVAL},
};

static void test_arguments(void **state)
{
    mfmc_tyre *t = NULL;
    (void)state;
    MFMC_CHECK_STATUS("load", hconfig_load(&hconfigs[6], &t), MFMC_OK);
    for (size_t k = 0; k < sizeof arg_rows / sizeof arg_rows[0]; k++) {
        double a[2] = {6000.0, 5000.0}, zero[2] = {0.0, 0.0}, vx[2] = {16.7, 16.7};
        double h[2] = {0.38, 0.38}, fx[2] = {SENTINEL, SENTINEL};
        int status[2] = {-7, -7};
        mfmc_steady_batch s = {a, zero, zero, zero, vx, NULL, NULL, NULL};
        mfmc_wheel_batch w = {h, NULL, zero, vx, zero, vx, NULL, NULL, NULL, NULL};
        mfmc_batch_out out;
        mfmc_options o = {.model = 0, .use_mode = 0, .side = 0};
        size_t nfail = 99, n = 2;
        int st;
        memset(&out, 0, sizeof out);
        out.field[MFMC_FIELD_FX] = fx;
        out.status = status;
        switch (arg_rows[k].what) {
        case A_NULL_TYRE:
            st = mfmc_eval_steady_batch(NULL, &o, n, &s, &out, &nfail);
            break;
        case A_NULL_IN:
            st = mfmc_eval_steady_batch(t, &o, n, NULL, &out, &nfail);
            break;
        case A_NULL_OUT:
            st = mfmc_eval_wheel_batch(t, &o, n, &w, NULL, &nfail);
            break;
        case A_NULL_FZ:
            s.fz = NULL;
            st = mfmc_eval_steady_batch(t, &o, n, &s, &out, &nfail);
            break;
        case A_ZERO_N:
            st = mfmc_eval_steady_batch(t, &o, 0, &s, &out, &nfail);
            break;
        case A_HALF_TRANSIENT:
            w.u = zero;
            st = mfmc_eval_wheel_batch(t, &o, n, &w, &out, &nfail);
            break;
        case A_NULL_H:
            w.h = NULL;
            st = mfmc_eval_wheel_batch(t, &o, n, &w, &out, &nfail);
            break;
        default: /* A_BAD_MODEL */
            o.model = 17;
            st = mfmc_eval_steady_batch(t, &o, n, &s, &out, &nfail);
            break;
        }
        MFMC_CHECK_STATUS(arg_rows[k].id, st, arg_rows[k].expect);
        if (arg_rows[k].what == A_BAD_MODEL) {
            assert_int_equal(nfail, 2);
            assert_int_equal(status[0], MFMC_EINVAL);
            assert_int_equal(status[1], MFMC_EINVAL);
        } else {
            assert_int_equal(nfail, 0);
            assert_int_equal(status[0], -7); /* nothing written */
        }
        assert_true(same_bits(fx[0], SENTINEL) && same_bits(fx[1], SENTINEL));
    }
    /* the field helpers */
    assert_string_equal(mfmc_field_name(MFMC_FIELD_FX), "fx");
    assert_string_equal(mfmc_field_name(MFMC_FIELD_KYA), "kya");
    assert_string_equal(mfmc_field_name(MFMC_FIELD_DV_DT), "dv_dt");
    assert_null(mfmc_field_name(MFMC_FIELD_COUNT));
    assert_null(mfmc_field_name(-1));
    {
        mfmc_result r;
        memset(&r, 0, sizeof r);
        r.kya = 3.5;
        r.dv_dt = -2.0;
        assert_true(mfmc_result_field(&r, MFMC_FIELD_KYA) == 3.5);
        assert_true(mfmc_result_field(&r, MFMC_FIELD_DV_DT) == -2.0);
        assert_true(mfmc_result_field(&r, MFMC_FIELD_COUNT) == 0.0);
        assert_true(mfmc_result_field(NULL, 0) == 0.0);
    }
    mfmc_tyre_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_identical),
        cmocka_unit_test(test_vector_random),
        cmocka_unit_test(test_mc_random),
        cmocka_unit_test(test_layouts),
        cmocka_unit_test(test_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
