/*
 * test_road.c -- road surfaces (mfmc/road.h): the analytic roads against their closed
 * forms, gradients against differences of the heights, continuity of the smooth OpenCRG
 * evaluation and the jumps of the bilinear one, the OpenCRG reader on its four data forms
 * with reference line, slope and banking (tests/data/road, written by make_crg.py from
 * known functions), the mfmc road file, and the bad-input tables (bad .crg files with the
 * line their message names).
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "mfmc/road.h"
#include "testutil.h"

#define PI 3.14159265358979323846

static mfmc_road *make(mfmc_road_analytic d)
{
    mfmc_road *r = NULL;
    char err[256];
    int st = mfmc_road_create(&d, NULL, &r, err, sizeof err);
    if (st != MFMC_OK)
        print_error("mfmc_road_create: %s\n", err);
    assert_int_equal(st, MFMC_OK);
    return r;
}

static mfmc_road *open_data(const char *rel, int interp, int expect_status)
{
    char path[1024], err[512] = "";
    mfmc_road *r = NULL;
    int st = mfmc_road_open(mfmc_test_data_path(path, sizeof path, rel), interp, NULL, &r,
                            err, sizeof err);
    if (expect_status < 0 && st == MFMC_WARNING) /* -1: OK or a warning */
        expect_status = MFMC_WARNING;
    else if (expect_status < 0)
        expect_status = MFMC_OK;
    if (st != expect_status)
        print_error("%s: status %d, expected %d: %s\n", rel, st, expect_status, err);
    assert_int_equal(st, expect_status);
    assert_non_null(r);
    return r;
}

/* ---- road 1.x: analytic roads against their closed forms --------------------------- */

static double crown_z(double y, double rr) { return sqrt(rr * rr - y * y) - rr; }

static double smooth01(double t) { return t <= 0 ? 0 : (t >= 1 ? 1 : t * t * (3 - 2 * t)); }

typedef struct analytic_row {
    const char *id;
    mfmc_road_analytic d;
    double x, y, z;  /* expected height, from the closed form */
    int flags;
} analytic_row;

static void test_analytic(void **state)
{
    const mfmc_road_analytic plane = {.kind = MFMC_ROAD_PLANE, .z0 = 0.1, .slope = 0.05,
                                      .cross_slope = -0.03};
    const mfmc_road_analytic crown = {.kind = MFMC_ROAD_CROWN, .length = 2.0, .position = 0.5};
    const mfmc_road_analytic sine = {.kind = MFMC_ROAD_SINE, .height = 0.01, .length = 1.5,
                                     .heading = 0.4, .position = 0.2};
    const mfmc_road_analytic step = {.kind = MFMC_ROAD_STEP, .height = 0.03, .position = 1.0,
                                     .transition = 0.2};
    const mfmc_road_analytic cleat = {.kind = MFMC_ROAD_CLEAT, .height = 0.02,
                                      .position = 1.0, .length = 0.1, .transition = 0.02};
    const mfmc_road_analytic ramp = {.kind = MFMC_ROAD_RAMP, .height = 0.5, .position = 2.0,
                                     .length = 5.0, .transition = 1.0};
    const double k = 2 * PI / 1.5;
    const analytic_row rows[] = {
        {"road 1.1 plane", plane, 2.0, 3.0, 0.1 + 0.1 - 0.09, 0},
        {"road 1.2 plane at origin", plane, 0.0, 0.0, 0.1, 0},
        {"road 1.3 crown on its line", crown, 7.0, 0.5, 0.0, 0},
        {"road 1.4 crown 1 m off", crown, 7.0, 1.5, crown_z(1.0, 2.0), 0},
        {"road 1.5 crown beyond 0.99 R: tangent continued", crown, 0.0, 0.5 + 2.5,
         crown_z(1.98, 2.0) + (-1.98 / sqrt(4.0 - 1.98 * 1.98)) * (2.5 - 1.98),
         MFMC_ROAD_FLAG_OUTSIDE},
        {"road 1.6 sine", sine, 0.7, -0.3,
         0.01 * sin(k * (0.7 * cos(0.4) - 0.3 * sin(0.4) - 0.2)), 0},
        {"road 1.7 step before", step, 0.8, 0.0, 0.0, 0},
        {"road 1.8 step middle", step, 1.0, 9.0, 0.015, 0},
        {"road 1.9 step inside the edge", step, 1.05, 0.0, 0.03 * smooth01(0.75), 0},
        {"road 1.10 step after", step, 1.2, 0.0, 0.03, 0},
        {"road 1.11 cleat top", cleat, 1.05, 0.0, 0.02, 0},
        {"road 1.12 cleat after", cleat, 1.2, 0.0, 0.0, 0},
        {"road 1.13 ramp before", ramp, 1.0, 0.0, 0.0, 0},
        {"road 1.14 ramp mid-grade", ramp, 4.5, 0.0, 0.1 * 2.5, 0},
        {"road 1.15 ramp in the rounded kink", ramp, 2.25, 0.0, 0.1 * 0.75 * 0.75 / 2.0, 0},
        {"road 1.16 ramp after", ramp, 9.0, 0.0, 0.5, 0},
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const analytic_row *w = &rows[i];
        mfmc_road *r = make(w->d);
        mfmc_road_point p, px1, px2, py1, py2;
        const double e = 1e-6;
        assert_int_equal(mfmc_road_eval(r, w->x, w->y, &p), MFMC_OK);
        MFMC_CHECK_CLOSE(w->id, "z", p.z, w->z, 1e-14);
        if (p.flags != w->flags)
            fail_msg("%s: flags %d, expected %d", w->id, p.flags, w->flags);
        /* the gradient is the derivative of the height (central differences) */
        mfmc_road_eval(r, w->x + e, w->y, &px1);
        mfmc_road_eval(r, w->x - e, w->y, &px2);
        mfmc_road_eval(r, w->x, w->y + e, &py1);
        mfmc_road_eval(r, w->x, w->y - e, &py2);
        MFMC_CHECK_CLOSE_S(w->id, "dz/dx", p.dzdx, (px1.z - px2.z) / (2 * e), 1e-7, 1.0);
        MFMC_CHECK_CLOSE_S(w->id, "dz/dy", p.dzdy, (py1.z - py2.z) / (2 * e), 1e-7, 1.0);
        /* the normal is the unit vector (-zx, -zy, 1)/|.| */
        MFMC_CHECK_CLOSE(w->id, "|n|", p.nx * p.nx + p.ny * p.ny + p.nz * p.nz, 1.0, 1e-15);
        MFMC_CHECK_CLOSE_S(w->id, "nx", p.nx, -p.dzdx * p.nz, 1e-15, 1.0);
        MFMC_CHECK_CLOSE(w->id, "mu", p.mu, 1.0, 0.0);
        /* the second derivatives are the derivatives of the gradient */
        MFMC_CHECK_CLOSE_S(w->id, "d2z/dx2", p.dzdxx, (px1.dzdx - px2.dzdx) / (2 * e), 1e-6, 1.0);
        MFMC_CHECK_CLOSE_S(w->id, "d2z/dxdy", p.dzdxy, (py1.dzdx - py2.dzdx) / (2 * e), 1e-6,
                           1.0);
        MFMC_CHECK_CLOSE_S(w->id, "d2z/dy2", p.dzdyy, (py1.dzdy - py2.dzdy) / (2 * e), 1e-6, 1.0);
        /* the height alone is the same height; the curvature bound holds here */
        {
            double z = NAN;
            assert_int_equal(mfmc_road_height(r, w->x, w->y, &z), MFMC_OK);
            MFMC_CHECK_CLOSE(w->id, "mfmc_road_height", z, p.z, 0.0);
            if (!(p.dzdxx <= mfmc_road_max_curvature(r) + 1e-12 &&
                  p.dzdyy <= mfmc_road_max_curvature(r) + 1e-12))
                fail_msg("%s: curvature %g / %g above the bound %g", w->id, p.dzdxx, p.dzdyy,
                         mfmc_road_max_curvature(r));
        }
        mfmc_road_free(&r);
        assert_null(r);
    }
}

/* ---- road 2.x: bad analytic descriptions --------------------------------------------- */

typedef struct bad_row {
    const char *id;
    mfmc_road_analytic d;
    int status;
    const char *msg;
} bad_row;

static void test_analytic_bad(void **state)
{
    const bad_row rows[] = {
        {"road 2.1 kind 0", {.kind = 0}, MFMC_EINVAL, "not an mfmc_road_kind"},
        {"road 2.2 kind 99", {.kind = 99}, MFMC_EINVAL, "not an mfmc_road_kind"},
        {"road 2.3 crown radius 0", {.kind = MFMC_ROAD_CROWN}, MFMC_EDOMAIN, "length"},
        {"road 2.4 sine wavelength < 0", {.kind = MFMC_ROAD_SINE, .length = -1.0},
         MFMC_EDOMAIN, "length"},
        {"road 2.5 sharp step", {.kind = MFMC_ROAD_STEP, .height = 0.01}, MFMC_EDOMAIN,
         "transition"},
        {"road 2.6 NaN slope", {.kind = MFMC_ROAD_PLANE, .slope = NAN}, MFMC_EDOMAIN,
         "slope"},
        {"road 2.7 Inf height", {.kind = MFMC_ROAD_SINE, .length = 1, .height = INFINITY},
         MFMC_EDOMAIN, "height"},
        {"road 2.8 negative friction", {.kind = MFMC_ROAD_PLANE, .mu = -0.5}, MFMC_EDOMAIN,
         "mu"},
        {"road 2.9 cleat without width", {.kind = MFMC_ROAD_CLEAT, .transition = 0.01},
         MFMC_EDOMAIN, "length"},
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        mfmc_road *r = (mfmc_road *)&rows[i]; /* must be reset to NULL */
        char err[256] = "";
        int st = mfmc_road_create(&rows[i].d, NULL, &r, err, sizeof err);
        MFMC_CHECK_STATUS(rows[i].id, st, rows[i].status);
        assert_null(r);
        if (!strstr(err, rows[i].msg))
            fail_msg("%s: message '%s' lacks '%s'", rows[i].id, err, rows[i].msg);
    }
    {
        mfmc_road *r = make((mfmc_road_analytic){.kind = MFMC_ROAD_PLANE});
        mfmc_road_point p;
        assert_int_equal(mfmc_road_eval(r, NAN, 0.0, &p), MFMC_EDOMAIN);     /* road 2.10 */
        assert_int_equal(mfmc_road_eval(r, 0.0, INFINITY, &p), MFMC_EDOMAIN); /* road 2.11 */
        assert_int_equal(mfmc_road_eval(r, 0.0, 0.0, NULL), MFMC_EINVAL);     /* road 2.12 */
        assert_int_equal(mfmc_road_eval(NULL, 0.0, 0.0, &p), MFMC_EINVAL);   /* road 2.13 */
        mfmc_road *none = r; /* road 2.14: a failed create sets its result to NULL */
        assert_int_equal(mfmc_road_create(NULL, NULL, &none, NULL, 0), MFMC_EINVAL);
        assert_null(none);
        mfmc_road_free(&r);
        mfmc_road_free(&r); /* road 2.15: a second free is a no-op */
        mfmc_road_free(NULL);
    }
}

/* ---- road 3.x: OpenCRG files --------------------------------------------------------- */

static double quad(double u, double v) { return (u * u + 2.0 * v * v) / 32.0; }

/* The bilinear interpolant of quad on the file's grid (u step 0.5, v step 0.5). */
static double quad_bilinear(double u, double v)
{
    double u0 = floor(u / 0.5) * 0.5, v0 = floor((v + 1.5) / 0.5) * 0.5 - 1.5;
    double tu = (u - u0) / 0.5, tv = (v - v0) / 0.5;
    return (1 - tu) * (1 - tv) * quad(u0, v0) + tu * (1 - tv) * quad(u0 + 0.5, v0) +
           (1 - tu) * tv * quad(u0, v0 + 0.5) + tu * tv * quad(u0 + 0.5, v0 + 0.5);
}

typedef struct crg_row {
    const char *id;
    const char *file;
    int interp;
    int status;
    double u, v; /* evaluated at the world point of (u, v) */
} crg_row;

static void test_crg(void **state)
{
    const crg_row rows[] = {
        {"road 3.1 LRFI smooth, interior", "road/quad_lrfi.crg", MFMC_ROAD_SMOOTH, MFMC_OK,
         3.3, 0.2},
        {"road 3.2 LRFI smooth, a node", "road/quad_lrfi.crg", MFMC_ROAD_SMOOTH, MFMC_OK,
         5.0, 0.5},
        {"road 3.3 LRFI bilinear", "road/quad_lrfi.crg", MFMC_ROAD_BILINEAR, MFMC_OK, 3.3,
         0.2},
        {"road 3.4 LDFI rotated line, explicit v", "road/quad_ldfi_rotated.crg",
         MFMC_ROAD_SMOOTH, MFMC_OK, 7.1, -0.7},
        {"road 3.5 KRBI big-endian floats", "road/quad_krbi.crg", MFMC_ROAD_SMOOTH, MFMC_OK,
         2.2, 0.9},
        {"road 3.6 KDBI big-endian doubles", "road/quad_kdbi.crg", MFMC_ROAD_SMOOTH, MFMC_OK,
         8.6, -0.95},
        {"road 3.7 KRBI bilinear", "road/quad_krbi.crg", MFMC_ROAD_BILINEAR, MFMC_OK, 2.2,
         0.9},
        {"road 3.8 road file naming a CRG file (bilinear)", "road/quad.road",
         MFMC_ROAD_SMOOTH, MFMC_OK, 3.3, 0.2},
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const crg_row *w = &rows[i];
        mfmc_road *r = open_data(w->file, w->interp, w->status);
        int rotated = strstr(w->file, "rotated") != NULL;
        int bilinear = w->interp == MFMC_ROAD_BILINEAR || strstr(w->file, ".road");
        double ph = rotated ? 0.5 : 0.0, x0 = rotated ? 10.0 : 0.0, y0 = rotated ? 5.0 : 0.0;
        double x = x0 + w->u * cos(ph) - w->v * sin(ph), y = y0 + w->u * sin(ph) + w->v * cos(ph);
        mfmc_road_point p;
        assert_int_equal(mfmc_road_eval(r, x, y, &p), MFMC_OK);
        assert_int_equal(p.flags, 0);
        if (bilinear) {
            MFMC_CHECK_CLOSE(w->id, "bilinear z", p.z, quad_bilinear(w->u, w->v), 1e-12);
            if (mfmc_road_max_curvature(r) != HUGE_VAL)
                fail_msg("%s: a bilinear grid's bound is %g, not HUGE_VAL", w->id,
                         mfmc_road_max_curvature(r));
        } else {
            /* the smooth evaluation reproduces a quadratic exactly inside the grid */
            double zu = w->u / 16.0, zv = w->v / 8.0;
            MFMC_CHECK_CLOSE(w->id, "smooth z", p.z, quad(w->u, w->v), 1e-12);
            MFMC_CHECK_CLOSE_S(w->id, "dz/dx", p.dzdx, zu * cos(ph) - zv * sin(ph), 1e-12, 1);
            MFMC_CHECK_CLOSE_S(w->id, "dz/dy", p.dzdy, zu * sin(ph) + zv * cos(ph), 1e-12, 1);
            /* and its curvature: z_uu = 1/16, z_vv = 1/8, z_uv = 0, rotated */
            MFMC_CHECK_CLOSE_S(w->id, "d2z/dx2", p.dzdxx,
                               cos(ph) * cos(ph) / 16.0 + sin(ph) * sin(ph) / 8.0, 1e-9, 1);
            MFMC_CHECK_CLOSE_S(w->id, "d2z/dxdy", p.dzdxy,
                               cos(ph) * sin(ph) * (1.0 / 16.0 - 1.0 / 8.0), 1e-9, 1);
            if (!(1.0 / 8.0 <= mfmc_road_max_curvature(r)))
                fail_msg("%s: curvature bound %g below 1/8", w->id, mfmc_road_max_curvature(r));
        }
        {
            double z = NAN;
            assert_int_equal(mfmc_road_height(r, x, y, &z), MFMC_OK);
            MFMC_CHECK_CLOSE(w->id, "mfmc_road_height", z, p.z, 1e-15);
        }
        mfmc_road_free(&r);
    }
}

/* road 3.9 - 3.12: reference line from a phi channel, slope and banking channels, a
 * missing height (a warning naming file:line). */
static void test_crg_refline(void **state)
{
    char path[1024], err[512] = "";
    mfmc_road *r = NULL;
    const double ph = 0.3, samples[][2] = {{0.0, 0.0}, {3.2, 0.7}, {7.75, -1.2}, {9.9, 1.45}};
    size_t i;
    int st;
    (void)state;
    st = mfmc_road_open(mfmc_test_data_path(path, sizeof path, "road/bank_phi_slope.crg"),
                        MFMC_ROAD_SMOOTH, NULL, &r, err, sizeof err);
    MFMC_CHECK_STATUS("road 3.9 missing height replaced: a warning", st, MFMC_WARNING);
    if (!strstr(err, "bank_phi_slope.crg:38:") || !strstr(err, "1 missing heights"))
        fail_msg("road 3.9: message '%s'", err);
    for (i = 0; i < sizeof samples / sizeof samples[0]; i++) {
        double u = samples[i][0], v = samples[i][1], x, y;
        mfmc_road_point p;
        /* the line starts at (2, 1) with heading 0.3 (row 0 of phi unused) */
        x = 2.0 + u * cos(ph) - v * sin(ph);
        y = 1.0 + u * sin(ph) + v * cos(ph);
        assert_int_equal(mfmc_road_eval(r, x, y, &p), MFMC_OK);
        /* START_Z 0.5, slope 0.01, banking 0.02 + 0.002 u */
        MFMC_CHECK_CLOSE("road 3.10 slope and banking", "z", p.z,
                         0.5 + 0.01 * u + (0.02 + 0.002 * u) * v, 1e-9);
        MFMC_CHECK_CLOSE_S("road 3.11 banking gradient", "dz/dv",
                           -p.dzdx * sin(ph) + p.dzdy * cos(ph), 0.02 + 0.002 * u, 1e-9, 1);
    }
    {
        /* road 3.12: beyond the grid the border continues, flagged, status OK */
        mfmc_road_point p, q;
        double x = 2.0 + 12.0 * cos(ph), y = 1.0 + 12.0 * sin(ph);
        assert_int_equal(mfmc_road_eval(r, x, y, &p), MFMC_OK);
        assert_int_equal(p.flags, MFMC_ROAD_FLAG_OUTSIDE);
        mfmc_road_eval(r, 2.0 + 10.0 * cos(ph), 1.0 + 10.0 * sin(ph), &q);
        MFMC_CHECK_CLOSE("road 3.12 outside", "z continued", p.z, q.z, 1e-12);
    }
    mfmc_road_free(&r);
}

/* road 3.13 - 3.14: the smooth evaluation has continuous normals across a grid line, the
 * bilinear one jumps there (by the chord slopes' difference 1/32 on the quadratic). */
static void test_crg_continuity(void **state)
{
    mfmc_road *s = open_data("road/quad_lrfi.crg", MFMC_ROAD_SMOOTH, MFMC_OK);
    mfmc_road *b = open_data("road/quad_lrfi.crg", MFMC_ROAD_BILINEAR, MFMC_OK);
    mfmc_road_point s1, s2, b1, b2;
    const double e = 1e-9;
    (void)state;
    mfmc_road_eval(s, 5.0 - e, 0.3, &s1);
    mfmc_road_eval(s, 5.0 + e, 0.3, &s2);
    mfmc_road_eval(b, 5.0 - e, 0.3, &b1);
    mfmc_road_eval(b, 5.0 + e, 0.3, &b2);
    MFMC_CHECK_CLOSE_S("road 3.13 smooth: dz/dx continuous at u = 5", "jump",
                       s2.dzdx - s1.dzdx, 0.0, 1e-7, 1.0);
    MFMC_CHECK_CLOSE("road 3.14 bilinear: dz/dx jumps at u = 5", "jump", b2.dzdx - b1.dzdx,
                     1.0 / 32.0, 1e-6);
    /* and across v = 0.5 */
    mfmc_road_eval(s, 3.3, 0.5 - e, &s1);
    mfmc_road_eval(s, 3.3, 0.5 + e, &s2);
    MFMC_CHECK_CLOSE_S("road 3.15 smooth: dz/dy continuous at v = 0.5", "jump",
                       s2.dzdy - s1.dzdy, 0.0, 1e-7, 1.0);
    /* near the grid's edges (one-sided slopes) the surface is still C1 */
    mfmc_road_eval(s, 0.5 - e, 1.4, &s1);
    mfmc_road_eval(s, 0.5 + e, 1.4, &s2);
    MFMC_CHECK_CLOSE_S("road 3.16 smooth: C1 in the edge cells", "jump", s2.dzdx - s1.dzdx,
                       0.0, 1e-7, 1.0);
    mfmc_road_free(&s);
    mfmc_road_free(&b);
}

/* ---- road 4.x: bad OpenCRG and road files: status, file:line and message -------------- */

typedef struct badfile_row {
    const char *id;
    const char *file;
    int status;
    const char *where; /* "file:line" part of the message */
    const char *msg;
} badfile_row;

static void test_bad_files(void **state)
{
    const badfile_row rows[] = {
        {"road 4.1 unknown data format", "bad_format.crg", MFMC_EPARSE, "bad_format.crg:13:",
         "unknown data format"},
        {"road 4.2 a field that is no number", "bad_number.crg", MFMC_EPARSE,
         "bad_number.crg:27:", "column 21: 'abc' is not a number"},
        {"road 4.3 fewer rows than END_U", "bad_short.crg", MFMC_EPARSE, "bad_short.crg:39:",
         "the data end after 15 of 21 rows"},
        {"road 4.4 END_U not on the increment", "bad_end_u.crg", MFMC_EPARSE,
         "bad_end_u.crg:", "not a multiple"},
        {"road 4.5 no data", "bad_no_data.crg", MFMC_EPARSE, "bad_no_data.crg:",
         "no $$$$ line"},
        {"road 4.6 v axis against the D: lines", "bad_v_count.crg", MFMC_EPARSE,
         "bad_v_count.crg:", "give 13 long sections, the D: lines 7"},
        {"road 4.7 file reference", "bad_file_ref.crg", MFMC_EUNSUPPORTED,
         "bad_file_ref.crg:3:", "$ROAD_CRG_FILE"},
        {"road 4.8 a row without any height", "bad_all_missing.crg", MFMC_EPARSE,
         "bad_all_missing.crg:30:", "row 7 has no valid height"},
        {"road 4.9 unknown channel", "bad_channel.crg", MFMC_EPARSE, "bad_channel.crg:15:",
         "unknown data channel"},
        {"road 4.10 binary data cut short", "bad_binary_truncated.crg", MFMC_EPARSE,
         "bad_binary_truncated.crg:", "binary data end after"},
        {"road 4.11 more rows than END_U", "bad_extra_rows.crg", MFMC_EPARSE,
         "bad_extra_rows.crg:45:", "more data than"},
        {"road 4.12 road file: unknown key", "bad_key.road", MFMC_EPARSE, "bad_key.road:4:",
         "unknown key 'HIGHT'"},
        {"road 4.13 road file: unknown type", "bad_type.road", MFMC_EPARSE,
         "bad_type.road:2:", "TYPE 'cobbles'"},
        {"road 4.14 road file: invalid description", "bad_sine.road", MFMC_EDOMAIN,
         "bad_sine.road:", "length must be > 0"},
        {"road 4.15 missing file", "no_such_file.crg", MFMC_EIO, "no_such_file.crg",
         "cannot open"},
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        char path[1024], rel[256], err[512] = "";
        mfmc_road *r = NULL;
        int st;
        snprintf(rel, sizeof rel, "road/%s", rows[i].file);
        st = mfmc_road_open(mfmc_test_data_path(path, sizeof path, rel), MFMC_ROAD_SMOOTH,
                            NULL, &r, err, sizeof err);
        MFMC_CHECK_STATUS(rows[i].id, st, rows[i].status);
        assert_null(r);
        if (!strstr(err, rows[i].where) || !strstr(err, rows[i].msg))
            fail_msg("%s: message '%s' lacks '%s' / '%s'", rows[i].id, err, rows[i].where,
                     rows[i].msg);
    }
    {
        mfmc_road *r = NULL;
        char err[128];
        assert_int_equal(mfmc_road_open(NULL, 0, NULL, &r, err, sizeof err), MFMC_EINVAL);
        assert_int_equal(mfmc_road_open("x.crg", 7, NULL, &r, err, sizeof err), MFMC_EINVAL);
    }
}

/* road 5.x: the analytic road file */
static void test_road_file(void **state)
{
    mfmc_road *r = open_data("road/crown.road", MFMC_ROAD_SMOOTH, MFMC_OK);
    mfmc_road_point p;
    (void)state;
    assert_int_equal(mfmc_road_eval(r, 3.0, 1.0, &p), MFMC_OK);
    MFMC_CHECK_CLOSE("road 5.1 crown file", "z", p.z, 0.06 + crown_z(1.0, 4.0), 1e-14);
    MFMC_CHECK_CLOSE("road 5.2 crown file", "mu", p.mu, 0.9, 0.0);
    mfmc_road_free(&r);
}

/* ---- road 7.x: the height bound of mfmc_road_max_height ----------------------------------
 * On OpenCRG test grids, smooth and bilinear: at 4000 points (x, y, radius) drawn over the
 * grid and beyond it, the bound is finite at all of them on a straight reference line and
 * HUGE_VAL at all of them on a curved one (straight 0), and not below the height at 40
 * points of the disc; it is HUGE_VAL for an analytic road, a NULL road and a negative
 * radius. */
typedef struct bound_row {
    const char *id, *file;
    double x0, x1, y0, y1; /* the region drawn from */
    int straight;          /* a straight reference line: every point bounded */
} bound_row;

static const bound_row bound_rows[] = {
    {"road 7.1", "road/rough_krbi.crg", -0.5, 10.5, -1.3, 1.3, 1},
    {"road 7.2", "road/quad_lrfi.crg", -0.5, 10.5, -2.0, 2.0, 1},
    {"road 7.3", "road/quad_kdbi.crg", 0.0, 10.0, -1.5, 1.5, 1},
    {"road 7.4", "road/bank_phi_slope.crg", -1.0, 12.0, -3.0, 3.0, 0},
    {"road 7.10", "road/bank_slope.crg", -0.5, 10.5, -2.0, 2.0, 1},
};

static void test_height_bound(void **state)
{
    char path[1024], err[256];
    unsigned long seed = 12345;
    (void)state;
    for (size_t i = 0; i < sizeof bound_rows / sizeof bound_rows[0]; i++) {
        for (int interp = 0; interp < 2; interp++) {
            const bound_row *w = &bound_rows[i];
            mfmc_road *r = NULL;
            int nbounded = 0;
            assert_true(mfmc_road_open(mfmc_test_data_path(path, sizeof path, w->file), interp,
                                       NULL, &r, err, sizeof err) <= MFMC_WARNING);
            for (int k = 0; k < 4000; k++) {
                double x, y, rad, zb;
                seed = seed * 6364136223846793005ul + 1442695040888963407ul;
                x = w->x0 + (w->x1 - w->x0) * (double)((seed >> 11) & 0xffff) / 65535.0;
                y = w->y0 + (w->y1 - w->y0) * (double)((seed >> 27) & 0xffff) / 65535.0;
                rad = 0.3 * (double)((seed >> 43) & 0xff) / 255.0;
                zb = mfmc_road_max_height(r, x, y, rad);
                if (zb == HUGE_VAL)
                    continue; /* a curved reference line: no bound */
                nbounded++;
                for (int m = 0; m < 40; m++) {
                    double a = 0.157 * m, f = (m % 5) / 4.0, z;
                    assert_int_equal(mfmc_road_height(r, x + f * rad * cos(a),
                                                      y + f * rad * sin(a), &z), MFMC_OK);
                    if (!(z <= zb))
                        fail_msg("%s %s (%s): height %.9g at %g from (%g, %g) above the bound "
                                 "%.9g", w->id, w->file, interp ? "bilinear" : "smooth", z,
                                 f * rad, x, y, zb);
                }
            }
            if (nbounded != (w->straight ? 4000 : 0))
                fail_msg("%s: %d of 4000 points bounded, expected %d", w->id, nbounded,
                         w->straight ? 4000 : 0);
            mfmc_road_free(&r);
        }
    }
    {
        mfmc_road *a = NULL;
        mfmc_road_analytic d = {.kind = MFMC_ROAD_PLANE};
        assert_int_equal(mfmc_road_create(&d, NULL, &a, err, sizeof err), MFMC_OK);
        MFMC_CHECK_CLOSE("road 7.5 analytic road: no bound", "bound",
                         mfmc_road_max_height(a, 0, 0, 1) == HUGE_VAL, 1.0, 0.0);
        MFMC_CHECK_CLOSE("road 7.6 NULL road: no bound", "bound",
                         mfmc_road_max_height(NULL, 0, 0, 1) == HUGE_VAL, 1.0, 0.0);
        mfmc_road_free(&a);
        assert_true(mfmc_road_open(mfmc_test_data_path(path, sizeof path,
                                                       "road/rough_krbi.crg"),
                                   MFMC_ROAD_SMOOTH, NULL, &a, err, sizeof err) == MFMC_OK);
        MFMC_CHECK_CLOSE("road 7.7 negative radius: no bound", "bound",
                         mfmc_road_max_height(a, 1, 0, -1) == HUGE_VAL, 1.0, 0.0);
        /* road 7.8: the bound is useful: on the rough road (3 mm undulation, 1 mm texture)
         * within 6 mm of the road's highest point */
        if (!(mfmc_road_max_height(a, 5.0, 0.0, 0.2) < 0.0035 + 0.006))
            fail_msg("road 7.8: bound %g", mfmc_road_max_height(a, 5.0, 0.0, 0.2));
        mfmc_road_free(&a);
    }
}

/* ---- road 7.9: the tile bound at a point -------------------------------------------------
 * mfmc_road_max_height(x, y, 0), the bound of the point's own 2 x 2-cell tile, against the
 * height there: at 20000 points of the rough road (smooth and bilinear) half of them on a
 * grid line along u, v or both (where a point's cell may be either neighbour); never
 * below, and useful: on average within 2.5 mm of the height (the road's texture is 1 mm,
 * its undulation 3 mm). */
static void test_tile_bound(void **state)
{
    unsigned long seed = 777;
    (void)state;
    for (int interp = 0; interp < 2; interp++) {
        mfmc_road *r = open_data("road/rough_krbi.crg", interp, MFMC_OK);
        double slack = 0.0;
        for (int k = 0; k < 20000; k++) {
            double x, y, z, zb;
            seed = seed * 6364136223846793005ul + 1442695040888963407ul;
            x = -0.2 + 10.4 * (double)((seed >> 11) & 0xfffff) / 1048575.0;
            y = -1.2 + 2.4 * (double)((seed >> 33) & 0xfffff) / 1048575.0;
            if (k % 4 == 1 || k % 4 == 3) /* on a node row (u = 0.05 i) */
                x = 0.05 * floor(x / 0.05 + 0.5);
            if (k % 4 >= 2) /* on a long section (v = -1 + 0.05 j) */
                y = -1.0 + 0.05 * floor((y + 1.0) / 0.05 + 0.5);
            zb = mfmc_road_max_height(r, x, y, 0.0);
            assert_int_equal(mfmc_road_height(r, x, y, &z), MFMC_OK);
            if (!(z <= zb))
                fail_msg("road 7.9 (%s): height %.12g at (%.9g, %.9g) above its tile's bound "
                         "%.12g", interp ? "bilinear" : "smooth", z, x, y, zb);
            slack += zb - z;
        }
        if (!(slack / 20000 < 0.0025))
            fail_msg("road 7.9 (%s): the bound is on average %g m above the height",
                     interp ? "bilinear" : "smooth", slack / 20000);
        mfmc_road_free(&r);
    }
}

/* ---- road 8.x: mfmc_road_eval_cached ------------------------------------------------------
 * The cached evaluation (a grid cell's polynomials kept by the caller) against
 * mfmc_road_eval along a walk of 20000 points (steps of up to 2 cm, every 50th a jump
 * anywhere, beyond the grid too), one cache throughout: where the cache applies (a smooth
 * grid on a straight line) to tol_z in the height, tol_g in the gradient and normal, tol_h
 * in the second derivatives (the polynomial form rounds differently from the tensor
 * weights); elsewhere bit for bit (exact = 1: the bilinear grid, a curved reference line,
 * an analytic road).  The flags agree everywhere. */
typedef struct cache_row {
    const char *id, *file; /* file NULL: the analytic sine road */
    int interp, exact;
    double x0, x1, y0, y1;
    double tol_z, tol_g, tol_h;
} cache_row;

static const cache_row cache_rows[] = {
    {"road 8.1", "road/rough_krbi.crg", MFMC_ROAD_SMOOTH, 0, -0.3, 10.3, -1.2, 1.2, 1e-17,
     1e-15, 1e-12},
    {"road 8.2", "road/quad_krbi.crg", MFMC_ROAD_SMOOTH, 0, -0.3, 10.3, -1.7, 1.7, 1e-14,
     1e-14, 1e-12},
    {"road 8.3", "road/quad_ldfi_rotated.crg", MFMC_ROAD_SMOOTH, 0, 5.0, 20.0, 0.0, 15.0,
     1e-14, 1e-14, 1e-12},
    {"road 8.4", "road/bank_slope.crg", MFMC_ROAD_SMOOTH, 0, -0.3, 10.3, -1.7, 1.7, 1e-14,
     1e-14, 1e-12},
    {"road 8.5", "road/bank_phi_slope.crg", MFMC_ROAD_SMOOTH, 1, 0.0, 12.0, -1.0, 5.0, 0, 0,
     0},
    {"road 8.6", "road/rough_krbi.crg", MFMC_ROAD_BILINEAR, 1, -0.3, 10.3, -1.2, 1.2, 0, 0,
     0},
    {"road 8.7", NULL, MFMC_ROAD_SMOOTH, 1, -5.0, 5.0, -5.0, 5.0, 0, 0, 0},
};

static void cache_compare(const cache_row *w, const mfmc_road_point *a,
                          const mfmc_road_point *b, double x, double y)
{
    const double ga[] = {a->dzdx, a->dzdy, a->nx, a->ny, a->nz};
    const double gb[] = {b->dzdx, b->dzdy, b->nx, b->ny, b->nz};
    const double ha[] = {a->dzdxx, a->dzdxy, a->dzdyy}, hb[] = {b->dzdxx, b->dzdxy, b->dzdyy};
    int bad = a->flags != b->flags || a->mu != b->mu || !(fabs(a->z - b->z) <= w->tol_z);
    for (int i = 0; i < 5; i++)
        bad |= !(fabs(ga[i] - gb[i]) <= w->tol_g);
    for (int i = 0; i < 3; i++)
        bad |= !(fabs(ha[i] - hb[i]) <= w->tol_h);
    if (w->exact)
        bad |= memcmp(a, b, offsetof(mfmc_road_point, flags)) != 0; /* the doubles */
    if (bad)
        fail_msg("%s %s: at (%.9g, %.9g) cached z %.17g zx %.17g zxx %.17g flags %d, "
                 "mfmc_road_eval %.17g %.17g %.17g %d", w->id, w->file ? w->file : "sine",
                 x, y, a->z, a->dzdx, a->dzdxx, a->flags, b->z, b->dzdx, b->dzdxx, b->flags);
}

static void test_eval_cached(void **state)
{
    unsigned long seed = 4242;
    mfmc_road_cache cache;
    (void)state;
    memset(&cache, 0, sizeof cache);
    for (size_t i = 0; i < sizeof cache_rows / sizeof cache_rows[0]; i++) {
        const cache_row *w = &cache_rows[i];
        mfmc_road_analytic d = {.kind = MFMC_ROAD_SINE, .height = 0.01, .length = 2.0,
                                .heading = 0.4};
        mfmc_road *r = w->file ? open_data(w->file, w->interp, -1) : make(d);
        double x = 0.5 * (w->x0 + w->x1), y = 0.5 * (w->y0 + w->y1);
        for (int k = 0; k < 20000; k++) {
            mfmc_road_point a, b;
            double f1, f2;
            seed = seed * 6364136223846793005ul + 1442695040888963407ul;
            f1 = (double)((seed >> 11) & 0xfffff) / 1048575.0;
            f2 = (double)((seed >> 33) & 0xfffff) / 1048575.0;
            if (k % 50 == 0) {
                x = w->x0 + (w->x1 - w->x0) * f1;
                y = w->y0 + (w->y1 - w->y0) * f2;
            } else {
                x += 0.02 * (f1 - 0.5);
                y += 0.02 * (f2 - 0.5);
            }
            assert_int_equal(mfmc_road_eval_cached(r, x, y, &cache, &a), MFMC_OK);
            assert_int_equal(mfmc_road_eval(r, x, y, &b), MFMC_OK);
            cache_compare(w, &a, &b, x, y);
            {
                /* the same rows for mfmc_road_height_cached 3 cm around the point (in the
                 * held cell or not, as the contact routine's samples): mfmc_road_height's
                 * height to the row's tolerance (bit for bit where the cache does not
                 * apply), the cache only read */
                mfmc_road_cache before = cache;
                double xs = x + 0.03 * cos(6.0 * f1), ys = y + 0.03 * sin(6.0 * f1), zc, ze;
                assert_int_equal(mfmc_road_height_cached(r, xs, ys, &cache, &zc), MFMC_OK);
                assert_int_equal(mfmc_road_height(r, xs, ys, &ze), MFMC_OK);
                if (w->exact ? memcmp(&zc, &ze, sizeof zc) != 0 : !(fabs(zc - ze) <= w->tol_z))
                    fail_msg("%s height_cached at (%.9g, %.9g): %.17g, mfmc_road_height %.17g",
                             w->id, xs, ys, zc, ze);
                if (memcmp(&before, &cache, sizeof cache) != 0)
                    fail_msg("%s: mfmc_road_height_cached changed the cache", w->id);
            }
        }
        mfmc_road_free(&r);
    }
    {
        /* road 8.8: one cache alternating between two grids answers each with its own
         * cell (it knows whose cell it holds) */
        mfmc_road *q = open_data("road/quad_krbi.crg", MFMC_ROAD_SMOOTH, MFMC_OK);
        mfmc_road *b = open_data("road/bank_slope.crg", MFMC_ROAD_SMOOTH, -1);
        for (int k = 0; k < 200; k++) {
            mfmc_road_point a, e;
            mfmc_road *r = k % 2 ? b : q;
            double x = 2.0 + 0.001 * k, y = 0.3;
            assert_int_equal(mfmc_road_eval_cached(r, x, y, &cache, &a), MFMC_OK);
            assert_int_equal(mfmc_road_eval(r, x, y, &e), MFMC_OK);
            MFMC_CHECK_CLOSE("road 8.8 a cache shared by two roads", "z", a.z, e.z, 1e-15);
        }
        mfmc_road_free(&q);
        mfmc_road_free(&b);
    }
    {
        /* road 8.9: the bad arguments of mfmc_road_eval, and a NULL cache */
        mfmc_road *r = open_data("road/quad_krbi.crg", MFMC_ROAD_SMOOTH, MFMC_OK);
        mfmc_road_point a;
        assert_int_equal(mfmc_road_eval_cached(r, 1.0, 0.0, NULL, &a), MFMC_EINVAL);
        assert_int_equal(mfmc_road_eval_cached(NULL, 1.0, 0.0, &cache, &a), MFMC_EINVAL);
        assert_int_equal(mfmc_road_eval_cached(r, 1.0, 0.0, &cache, NULL), MFMC_EINVAL);
        assert_int_equal(mfmc_road_eval_cached(r, NAN, 0.0, &cache, &a), MFMC_EDOMAIN);
        assert_int_equal(mfmc_road_eval_cached(r, 1.0, INFINITY, &cache, &a), MFMC_EDOMAIN);
        {
            /* road 8.10: the same for mfmc_road_height_cached */
            double z = 7.0;
            assert_int_equal(mfmc_road_height_cached(r, 1.0, 0.0, NULL, &z), MFMC_EINVAL);
            assert_int_equal(mfmc_road_height_cached(NULL, 1.0, 0.0, &cache, &z), MFMC_EINVAL);
            assert_int_equal(mfmc_road_height_cached(r, 1.0, 0.0, &cache, NULL), MFMC_EINVAL);
            assert_int_equal(mfmc_road_height_cached(r, NAN, 0.0, &cache, &z), MFMC_EDOMAIN);
            assert_int_equal(mfmc_road_height_cached(r, 1.0, -INFINITY, &cache, &z),
                             MFMC_EDOMAIN);
            assert_true(z == 7.0); /* (nothing written on an error) */
        }
        mfmc_road_free(&r);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_analytic),     cmocka_unit_test(test_analytic_bad),
        cmocka_unit_test(test_crg),          cmocka_unit_test(test_crg_refline),
        cmocka_unit_test(test_crg_continuity), cmocka_unit_test(test_bad_files),
        cmocka_unit_test(test_road_file), cmocka_unit_test(test_height_bound),
        cmocka_unit_test(test_tile_bound), cmocka_unit_test(test_eval_cached),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
