/*
 * test_road_contact.c -- the 3D contact routine mfmc_eval_wheel_road (mfmc/road.h):
 *   contact 1.x  on planes (level, sloped, cross-sloped; improved, legacy, standard;
 *                steady and transient; off the road) it is mfmc_eval_wheel at the plane's
 *                h, camber and velocities: every double of the result to 1e-12
 *   contact 2.x  on a crowned road at +-45 degrees camber, the contact point agrees with a
 *                brute-force search of the contour surface (ellipse or circle swept about
 *                the spin axis) for the deepest point below the crown's circular
 *                cylinder, to 1e-9 m
 *   contact 3.x  rolling over a step: with an edge smoother than the tyre every output is
 *                continuous (its changes shrink with the step of the sweep); with a sharp
 *                edge rho stays continuous and the contact point moves over to the edge at
 *                once -- what a point contact can represent (mfmc/road.h)
 *   contact 4.x  an OpenCRG plane gives the analytic plane's results
 *   contact 5.x  bad inputs and the flags (friction not applied, outside the data)
 *   contact 6.x  the points C and A and the local axes
 *   contact 7.x  a rough OpenCRG road: continuous on the smooth evaluation, the documented
 *                jumps on the bilinear one
 *   contact 8.x  the contact alone (mfmc_road_contact_find) and its plane in mfmc_eval_wheel
 *   contact 9.x  every road kind and both OpenCRG evaluations over random poses (camber to
 *                +-63 degrees, on and off the road): a usable status, no NaN or Inf
 *   contact 11.x the search for a second contact with the height bounds (tiles) and
 *                without any: the same contacts on a rough road
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "mfmc/road.h"
#include "mfmc/tir.h"
#include "testutil.h"

#define PI 3.14159265358979323846
#define NDOUBLES (offsetof(mfmc_result, model) / sizeof(double))

static mfmc_tyre *thesis_tyre(void)
{
    mfmc_params p;
    mfmc_tyre *t = NULL;
    char err[256];
    mfmc_test_thesis_params(&p);
    p.VERTICAL_DAMPING = 500.0;
    p.LONGVL = 16.7;
    assert_int_equal(mfmc_tyre_create(&p, NULL, &t, err, sizeof err), MFMC_OK);
    return t;
}

static mfmc_tyre *mf61_tyre(void)
{
    char path[1024], err[512];
    mfmc_tyre *t = NULL;
    int st = mfmc_tyre_load(mfmc_test_data_path(path, sizeof path,
                                                "tir/MagicFormula61_Parameters.tir"),
                            NULL, &t, err, sizeof err);
    if (st != MFMC_OK && st != MFMC_WARNING)
        fail_msg("load: %s", err);
    return t;
}

static mfmc_road *make_road(mfmc_road_analytic d)
{
    mfmc_road *r = NULL;
    char err[256];
    assert_int_equal(mfmc_road_create(&d, NULL, &r, err, sizeof err), MFMC_OK);
    return r;
}

static void cross(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

static double dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void unit(double a[3])
{
    double l = sqrt(dot(a, a));
    a[0] /= l;
    a[1] /= l;
    a[2] /= l;
}

/* A wheel above the plane z = z0 + sx x + sy y: heading psi (in plan), camber gamma,
 * centre h above the plane point (px, py), velocities vx, vy along the plane's W axes and
 * dh along its normal. */
static mfmc_road_wheel_input plane_wheel(double z0, double sx, double sy, double psi,
                                         double gamma, double px, double py, double h,
                                         double vx, double vy, double dh, double omega)
{
    mfmc_road_wheel_input in;
    double n[3] = {-sx, -sy, 1.0}, d[3] = {cos(psi), sin(psi), 0.0}, xw[3], yw[3];
    double p[3] = {px, py, z0 + sx * px + sy * py};
    int i;
    unit(n);
    d[2] = sx * d[0] + sy * d[1]; /* the heading lifted into the plane */
    unit(d);
    memcpy(xw, d, sizeof xw);
    cross(n, xw, yw);
    memset(&in, 0, sizeof in);
    for (i = 0; i < 3; i++) {
        in.centre[i] = p[i] + h * n[i];
        in.spin_axis[i] = cos(gamma) * yw[i] + sin(gamma) * n[i];
        in.velocity[i] = vx * xw[i] + vy * yw[i] + dh * n[i];
    }
    in.omega = omega;
    return in;
}

static void compare_results(const char *id, const mfmc_result *got, const mfmc_result *exp,
                            double tol)
{
    const double *g = (const double *)got, *e = (const double *)exp;
    size_t i;
    for (i = 0; i < NDOUBLES; i++) {
        char what[32];
        snprintf(what, sizeof what, "double %zu", i);
        MFMC_CHECK_CLOSE_S(id, what, g[i], e[i], tol, 1.0);
    }
    if (got->flags != exp->flags || got->model != exp->model)
        fail_msg("%s: flags %d / model %d, expected %d / %d", id, got->flags, got->model,
                 exp->flags, exp->model);
}

/* ---- contact 1.x: planes ----------------------------------------------------------------- */

typedef struct plane_row {
    const char *id;
    int mf61; /* 1: the MF 6.1 file (standard model), else the thesis tyre */
    int model;
    double z0, sx, sy, psi, gamma, h, vx, vy, dh, omega;
    int transient;
} plane_row;

static void test_planes(void **state)
{
    const plane_row rows[] = {
        {"contact 1.1 level, upright", 0, MFMC_MODEL_IMPROVED, 0, 0, 0, 0, 0.0, 0.31, 20,
         0, 0, 64, 0},
        {"contact 1.2 level, 40 deg camber, slip", 0, MFMC_MODEL_IMPROVED, 0, 0, 0, 0.3,
         0.7, 0.25, 20, 0.4, 0.1, 63, 0},
        {"contact 1.3 level, legacy, -30 deg", 0, MFMC_MODEL_LEGACY, 0, 0, 0, 0, -0.5, 0.28,
         15, -0.2, 0, 54, 0},
        {"contact 1.4 sloped plane, improved", 0, MFMC_MODEL_IMPROVED, 0.2, 0.1, -0.05, 0.3,
         0.8, 0.22, 25, 0.5, -0.05, 80, 0},
        {"contact 1.5 sloped plane, legacy", 0, MFMC_MODEL_LEGACY, -0.1, -0.08, 0.12, -1.0,
         0.4, 0.29, 10, -0.3, 0.02, 33, 0},
        {"contact 1.6 sloped plane, MF 6.1 standard", 1, 0, 0.0, 0.05, 0.03, 0.5, 0.05, 0.3,
         16, 0.3, 0.0, 52, 0},
        {"contact 1.7 sloped plane, transient", 0, MFMC_MODEL_IMPROVED, 0.0, 0.04, 0.06, 2.0,
         0.5, 0.27, 12, 0.2, 0.0, 40, 1},
        {"contact 1.8 off the road", 0, MFMC_MODEL_IMPROVED, 0.0, 0.1, 0.1, 0.0, 0.3, 0.5, 10,
         0, 0, 30, 0},
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const plane_row *w = &rows[i];
        mfmc_tyre *t = w->mf61 ? mf61_tyre() : thesis_tyre();
        mfmc_road *r = make_road((mfmc_road_analytic){.kind = MFMC_ROAD_PLANE, .z0 = w->z0,
                                                      .slope = w->sx,
                                                      .cross_slope = w->sy});
        mfmc_options o = {.model = w->model, .use_mode = 211};
        mfmc_road_wheel_input in = plane_wheel(w->z0, w->sx, w->sy, w->psi, w->gamma, 1.5,
                                               -0.7, w->h, w->vx, w->vy, w->dh, w->omega);
        mfmc_wheel_input flat = {.h = w->h, .dhdt = w->dh, .gamma = w->gamma, .vx = w->vx,
                                 .vy = w->vy, .omega = w->omega};
        mfmc_result got, exp;
        mfmc_road_contact c;
        int st1, st2;
        if (w->transient) {
            in.transient = flat.transient = 1;
            in.u = flat.u = 0.002;
            in.v = flat.v = -0.004;
        }
        st1 = mfmc_eval_wheel(t, &o, &flat, &exp);
        st2 = mfmc_eval_wheel_road(t, r, &o, &in, &c, &got);
        MFMC_CHECK_STATUS(w->id, st2, st1);
        compare_results(w->id, &got, &exp, 1e-12);
        MFMC_CHECK_CLOSE_S(w->id, "h", c.h, w->h, 1e-14, 1.0);
        MFMC_CHECK_CLOSE_S(w->id, "gamma", c.gamma, w->gamma, 1e-14, 1.0);
        MFMC_CHECK_CLOSE_S(w->id, "rho", c.rho, exp.rho > 0 ? exp.rho : c.rho, 1e-14, 1.0);
        if (c.flags != 0)
            fail_msg("%s: contact flags %d", w->id, c.flags);
        if (c.iterations > 2)
            fail_msg("%s: %d iterations on a plane (one Newton step solves it)", w->id,
                     c.iterations);
        mfmc_road_free(&r);
        mfmc_tyre_free(&t);
    }
}

/* ---- contact 2.x: the crowned road against a brute-force search ---------------------------- */

/* Penetration of the contour point (theta, phi) below the crown cylinder (axis along x at
 * y = 0, z = -R; the road z = sqrt(R^2 - y^2) - R): R - its distance from the axis. */
typedef struct crown_case {
    double o[3], e[3], w1[3], w2[3];
    double a, b, centre, rr;
} crown_case;

static void contour_point(const crown_case *k, double th, double ph, double x[3])
{
    double u = k->a * sin(ph), rad = k->centre + k->b * cos(ph);
    int i;
    for (i = 0; i < 3; i++)
        x[i] = k->o[i] + u * k->e[i] + rad * (cos(th) * k->w2[i] + sin(th) * k->w1[i]);
}

static double crown_depth(const crown_case *k, double th, double ph)
{
    double x[3];
    contour_point(k, th, ph, x);
    return k->rr - sqrt(x[1] * x[1] + (x[2] + k->rr) * (x[2] + k->rr));
}

/* d depth / d(theta, phi) = -(Y . dX/dq) / |Y| with Y the point's (y, z + R) */
static void crown_gradient(const crown_case *k, double th, double ph, double g[2])
{
    double x[3], dxt[3], dxp[3], y1, y2, l, u = k->a * sin(ph), rad = k->centre + k->b * cos(ph);
    int i;
    (void)u;
    contour_point(k, th, ph, x);
    for (i = 0; i < 3; i++) {
        double rh = cos(th) * k->w2[i] + sin(th) * k->w1[i];
        dxt[i] = rad * (-sin(th) * k->w2[i] + cos(th) * k->w1[i]);
        dxp[i] = k->a * cos(ph) * k->e[i] - k->b * sin(ph) * rh;
    }
    y1 = x[1];
    y2 = x[2] + k->rr;
    l = sqrt(y1 * y1 + y2 * y2);
    g[0] = -(y1 * dxt[1] + y2 * dxt[2]) / l;
    g[1] = -(y1 * dxp[1] + y2 * dxp[2]) / l;
}

static double brute_force(const crown_case *k, double *th, double *ph)
{
    double bt = 0, bp = 0, best = -HUGE_VAL, wt = 0.6, wp = PI / 2;
    int i, j, it;
    for (i = -100; i <= 100; i++)
        for (j = -100; j <= 100; j++) {
            double t = wt * i / 100.0, p = wp * j / 100.0, d = crown_depth(k, t, p);
            if (d > best) {
                best = d;
                bt = t;
                bp = p;
            }
        }
    wt /= 50.0;
    wp /= 50.0;
    for (it = 0; it < 120 && (wt > 1e-14 || wp > 1e-14); it++) {
        double ct = bt, cp = bp;
        for (i = -5; i <= 5; i++)
            for (j = -5; j <= 5; j++) {
                double t = ct + wt * i / 5.0, p = cp + wp * j / 5.0, d = crown_depth(k, t, p);
                if (d > best) {
                    best = d;
                    bt = t;
                    bp = p;
                }
            }
        wt *= 0.6;
        wp *= 0.6;
    }
    /* the depth is flat at its maximum: its value locates the point only to ~1e-8 m, so
     * the last digits come from the zero of its analytic gradient (Newton, difference
     * Jacobian of the gradient) */
    for (it = 0; it < 30; it++) {
        double g[2], gt[2], gp[2], j00, j01, j10, j11, det, e = 1e-7;
        crown_gradient(k, bt, bp, g);
        crown_gradient(k, bt + e, bp, gt);
        crown_gradient(k, bt, bp + e, gp);
        j00 = (gt[0] - g[0]) / e;
        j10 = (gt[1] - g[1]) / e;
        j01 = (gp[0] - g[0]) / e;
        j11 = (gp[1] - g[1]) / e;
        det = j00 * j11 - j01 * j10;
        bt -= (j11 * g[0] - j01 * g[1]) / det;
        bp -= (-j10 * g[0] + j00 * g[1]) / det;
    }
    *th = bt;
    *ph = bp;
    return crown_depth(k, bt, bp);
}

typedef struct crown_row {
    const char *id;
    int model;
    double radius, y, gamma, drop; /* drop: centre below the free height above (0, y) */
} crown_row;

static void test_crown(void **state)
{
    const crown_row rows[] = {
        {"contact 2.1 improved, R 2 m, +45 deg", MFMC_MODEL_IMPROVED, 2.0, 0.4, PI / 4, 0.01},
        {"contact 2.2 improved, R 2 m, -45 deg", MFMC_MODEL_IMPROVED, 2.0, 0.4, -PI / 4, 0.01},
        {"contact 2.3 improved, R 5 m, +45 deg, left of the crown", MFMC_MODEL_IMPROVED, 5.0,
         -0.3, PI / 4, 0.015},
        {"contact 2.4 legacy, R 2 m, +45 deg", MFMC_MODEL_LEGACY, 2.0, 0.4, PI / 4, 0.01},
        {"contact 2.5 legacy, R 3 m, -45 deg", MFMC_MODEL_LEGACY, 3.0, -0.5, -PI / 4, 0.008},
    };
    mfmc_tyre *t = thesis_tyre();
    const mfmc_params *p = mfmc_tyre_params(t);
    size_t i;
    (void)state;
    for (i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const crown_row *w = &rows[i];
        mfmc_road *r = make_road((mfmc_road_analytic){.kind = MFMC_ROAD_CROWN,
                                                      .length = w->radius});
        mfmc_options o = {.model = w->model, .use_mode = 211};
        mfmc_road_wheel_input in;
        mfmc_road_contact c;
        mfmc_result res;
        crown_case k;
        double th, ph, depth, x[3], d[3], zroad = sqrt(w->radius * w->radius - w->y * w->y) -
                                                  w->radius;
        int st, j;
        double rt = p->CROSS_SECTION_RADIUS, a = p->MC_CONTOUR_A * p->WIDTH,
               b = p->MC_CONTOUR_B * p->WIDTH, r0 = p->UNLOADED_RADIUS;
        memset(&k, 0, sizeof k);
        k.rr = w->radius;
        k.a = w->model == MFMC_MODEL_IMPROVED ? a : rt;
        k.b = w->model == MFMC_MODEL_IMPROVED ? b : rt;
        k.centre = r0 - k.b;
        /* heading +x, camber about x: e = (0, cos g, sin g), w1 = x, w2 = e x w1 */
        k.e[1] = cos(w->gamma);
        k.e[2] = sin(w->gamma);
        k.w1[0] = 1.0;
        cross(k.e, k.w1, k.w2);
        /* the centre: the free height of a level road, less the drop, above (0, y) */
        {
            double s = sin(w->gamma), co = cos(w->gamma), h0;
            if (w->model == MFMC_MODEL_IMPROVED) {
                double nn = sqrt(a * a * s * s + b * b * co * co);
                h0 = a * a * s * s / nn + (r0 - b + b * b * co / nn) * co; /* (6.9) */
            } else {
                h0 = rt + (r0 - rt) * co; /* (4.1) */
            }
            k.o[1] = w->y;
            k.o[2] = zroad + h0 - w->drop;
        }
        memset(&in, 0, sizeof in);
        memcpy(in.spin_axis, k.e, sizeof in.spin_axis);
        in.velocity[0] = 15.0;
        in.omega = 15.0 / 0.31;
        for (j = 0; j < 3; j++) { /* lower the wheel until it penetrates by about drop */
            memcpy(in.centre, k.o, sizeof in.centre);
            st = mfmc_eval_wheel_road(t, r, &o, &in, &c, &res);
            k.o[2] -= (w->drop - c.rho) / c.normal[2];
        }
        memcpy(k.o, in.centre, sizeof k.o);
        if (!(c.rho > 0.5 * w->drop))
            fail_msg("%s: rho %g: the wheel is not on the road", w->id, c.rho);
        MFMC_CHECK_STATUS(w->id, st, MFMC_OK);
        depth = brute_force(&k, &th, &ph);
        contour_point(&k, th, ph, x);
        for (j = 0; j < 3; j++)
            d[j] = c.point_a[j] - x[j];
        MFMC_CHECK_CLOSE_S(w->id, "|A - A brute force| [m]", sqrt(dot(d, d)), 0.0, 1e-9, 1.0);
        MFMC_CHECK_CLOSE_S(w->id, "rho against brute force [m]", c.rho, depth, 1e-12, 1.0);
        MFMC_CHECK_CLOSE_S(w->id, "rho of the result", res.rho, depth, 1e-12, 1.0);
        /* P lies on the road, below A along the normal */
        MFMC_CHECK_CLOSE_S(w->id, "P on the road", c.point_p[2],
                           sqrt(w->radius * w->radius - c.point_p[1] * c.point_p[1]) -
                               w->radius,
                           1e-13, 1.0);
        if (c.flags & ~MFMC_ROAD_FLAG_RESTARTED)
            fail_msg("%s: flags %d", w->id, c.flags);
        mfmc_road_free(&r);
    }
    mfmc_tyre_free(&t);
}

/* ---- contact 3.x: a step ------------------------------------------------------------------ */

#define NOUT 7

/* The outputs watched for jumps at wheel-centre position x. */
static void step_outputs(mfmc_tyre *t, const mfmc_road *r, double gamma, double x, double zc,
                         double out[NOUT], int *flags)
{
    mfmc_options o = {.model = MFMC_MODEL_IMPROVED, .use_mode = 211};
    mfmc_road_wheel_input in;
    mfmc_road_contact c;
    mfmc_result res;
    int st;
    memset(&in, 0, sizeof in);
    in.centre[0] = x;
    in.centre[2] = zc;
    in.spin_axis[1] = cos(gamma);
    in.spin_axis[2] = sin(gamma);
    in.velocity[0] = 10.0;
    in.omega = 10.0 / 0.315;
    st = mfmc_eval_wheel_road(t, r, &o, &in, &c, &res);
    assert_true(st == MFMC_OK || st == MFMC_WARNING);
    out[0] = c.rho;
    out[1] = res.fz;
    out[2] = res.fx;
    out[3] = res.fy;
    out[4] = c.point_a[0];
    out[5] = c.normal[0];
    out[6] = res.mzc;
    *flags |= c.flags;
}

/* The largest change of each output between samples dx apart over [x0, x1], and where. */
static void sweep(mfmc_tyre *t, const mfmc_road *r, double gamma, double zc, double x0,
                  double x1, double dx, double maxd[NOUT], double at[NOUT], int *flags)
{
    double prev[NOUT], cur[NOUT], x;
    int k, first = 1;
    for (k = 0; k < NOUT; k++)
        maxd[k] = at[k] = 0.0;
    for (x = x0; x <= x1 + 1e-12; x += dx) {
        step_outputs(t, r, gamma, x, zc, cur, flags);
        if (!first)
            for (k = 0; k < NOUT; k++)
                if (fabs(cur[k] - prev[k]) > maxd[k]) {
                    maxd[k] = fabs(cur[k] - prev[k]);
                    at[k] = x - 0.5 * dx;
                }
        memcpy(prev, cur, sizeof prev);
        first = 0;
    }
}

static const char *const out_name[NOUT] = {"rho", "Fz", "Fx", "Fy", "A.x", "n.x", "Mzc"};

static void test_step(void **state)
{
    mfmc_tyre *t = thesis_tyre();
    /* 3.1 - 3.2: an edge (0.3 m) smoother than the tyre: the concave foot bends with at most
     * 6 H / L^2 = 1.3 1/m, less than the tyre's 1 / R0 = 3.1 1/m; one contact throughout */
    mfmc_road *smooth = make_road((mfmc_road_analytic){.kind = MFMC_ROAD_STEP, .height = 0.02,
                                                       .transition = 0.3});
    /* 3.3 - 3.4: a sharp edge (5 mm) of 3 cm: two contacts for a while, the deeper taken */
    mfmc_road *sharp = make_road((mfmc_road_analytic){.kind = MFMC_ROAD_STEP, .height = 0.03,
                                                      .transition = 0.005});
    const double gammas[] = {0.0, 0.6};
    size_t g;
    (void)state;
    for (g = 0; g < 2; g++) {
        double gamma = gammas[g], maxd[NOUT], at[NOUT], fine[NOUT], fat[NOUT];
        double s = sin(gamma), co = cos(gamma), a = 0.06, b = 0.08, nn, h0;
        int flags = 0, k;
        nn = sqrt(a * a * s * s + b * b * co * co);
        h0 = a * a * s * s / nn + (0.319 - b + b * b * co / nn) * co; /* (6.9) */
        sweep(t, smooth, gamma, h0 - 0.005, -0.45, 0.45, 1e-3, maxd, at, &flags);
        for (k = 0; k < NOUT; k++) {
            int f2 = 0;
            char id[96];
            /* around the largest change, ten times finer: a continuous output changes ten
             * times less, a jump as much */
            sweep(t, smooth, gamma, h0 - 0.005, at[k] - 5e-4, at[k] + 5e-4, 1e-4, fine, fat,
                  &f2);
            snprintf(id, sizeof id, "contact 3.%d smooth step, gamma %.1f: %s continuous",
                     (int)g + 1, gamma, out_name[k]);
            if (!(fine[k] <= 0.2 * maxd[k] + 1e-12))
                fail_msg("%s: change %g per 1e-4 m against %g per 1e-3 m at x = %g", id,
                         fine[k], maxd[k], at[k]);
        }
        if (flags & (MFMC_ROAD_FLAG_UNCONVERGED | MFMC_ROAD_FLAG_RESTARTED))
            fail_msg("contact 3.%d: flags %d on the smooth step", (int)g + 1, flags);

        flags = 0;
        sweep(t, sharp, gamma, h0 - 0.005, -0.45, 0.45, 1e-3, maxd, at, &flags);
        {
            int f2 = 0;
            sweep(t, sharp, gamma, h0 - 0.005, at[0] - 5e-4, at[0] + 5e-4, 1e-4, fine, fat,
                  &f2);
            if (!(fine[0] <= 0.2 * maxd[0] + 1e-12))
                fail_msg("contact 3.%d sharp step: rho jumps (%g per 1e-4 m, %g per 1e-3 m)",
                         (int)g + 3, fine[0], maxd[0]);
            /* the contact point moves over to the edge at once: the documented limit */
            sweep(t, sharp, gamma, h0 - 0.005, at[4] - 5e-4, at[4] + 5e-4, 1e-4, fine, fat,
                  &f2);
            if (!(fine[4] > 0.5 * maxd[4]) || !(maxd[4] > 0.02))
                fail_msg("contact 3.%d sharp step: expected the contact point to jump "
                         "(%g per 1e-4 m, %g per 1e-3 m)", (int)g + 3, fine[4], maxd[4]);
            if (!(flags & MFMC_ROAD_FLAG_RESTARTED) || (flags & MFMC_ROAD_FLAG_UNCONVERGED))
                fail_msg("contact 3.%d sharp step: flags %d", (int)g + 3, flags);
        }
    }
    mfmc_road_free(&smooth);
    mfmc_road_free(&sharp);
    mfmc_tyre_free(&t);
}

/* ---- contact 4.x: an OpenCRG plane ------------------------------------------------------ */

static void test_crg_plane(void **state)
{
    char path[1024], err[256];
    mfmc_road *crg = NULL, *ana;
    mfmc_tyre *t = thesis_tyre();
    const int interps[] = {MFMC_ROAD_SMOOTH, MFMC_ROAD_BILINEAR};
    size_t i;
    (void)state;
    ana = make_road((mfmc_road_analytic){.kind = MFMC_ROAD_PLANE, .slope = 1.0 / 16.0,
                                         .cross_slope = -1.0 / 32.0});
    for (i = 0; i < 2; i++) {
        mfmc_road_wheel_input in = plane_wheel(0.0, 1.0 / 16.0, -1.0 / 32.0, 0.2, 0.6, 4.3,
                                               0.3, 0.24, 14, 0.3, 0.01, 45);
        mfmc_options o = {.use_mode = 211};
        mfmc_result a, b;
        mfmc_road_contact ca, cb;
        assert_int_equal(mfmc_road_open(mfmc_test_data_path(path, sizeof path,
                                                            "road/plane_krbi.crg"),
                                        interps[i], NULL, &crg, err, sizeof err),
                         MFMC_OK);
        assert_int_equal(mfmc_eval_wheel_road(t, ana, &o, &in, &ca, &a), MFMC_OK);
        assert_int_equal(mfmc_eval_wheel_road(t, crg, &o, &in, &cb, &b), MFMC_OK);
        compare_results(i ? "contact 4.2 CRG plane, bilinear" : "contact 4.1 CRG plane, smooth",
                        &b, &a, 1e-12);
        mfmc_road_free(&crg);
    }
    mfmc_road_free(&ana);
    mfmc_tyre_free(&t);
}

/* ---- contact 5.x: bad inputs and flags -------------------------------------------------- */

static void test_bad(void **state)
{
    mfmc_tyre *t = thesis_tyre();
    mfmc_road *r = make_road((mfmc_road_analytic){.kind = MFMC_ROAD_PLANE});
    mfmc_road *mu = make_road((mfmc_road_analytic){.kind = MFMC_ROAD_PLANE, .mu = 0.8});
    mfmc_road_wheel_input in = plane_wheel(0, 0, 0, 0, 0.3, 0, 0, 0.3, 10, 0, 0, 30), bad;
    mfmc_options o = {.use_mode = 211};
    char err[256];
    mfmc_result res, ref;
    mfmc_road_contact c;
    int st;
    (void)state;
    o.errbuf = err;
    o.errlen = sizeof err;
    MFMC_CHECK_STATUS("contact 5.1 NULL road", mfmc_eval_wheel_road(t, NULL, &o, &in, &c, &res),
                      MFMC_EINVAL);
    MFMC_CHECK_STATUS("contact 5.2 NULL tyre", mfmc_eval_wheel_road(NULL, r, &o, &in, &c, &res),
                      MFMC_EINVAL);
    MFMC_CHECK_STATUS("contact 5.3 NULL output", mfmc_eval_wheel_road(t, r, &o, &in, &c, NULL),
                      MFMC_EINVAL);
    bad = in;
    bad.centre[1] = NAN;
    MFMC_CHECK_STATUS("contact 5.4 NaN centre", mfmc_eval_wheel_road(t, r, &o, &bad, &c, &res),
                      MFMC_EDOMAIN);
    bad = in;
    bad.spin_axis[0] = bad.spin_axis[1] = bad.spin_axis[2] = 0.0;
    MFMC_CHECK_STATUS("contact 5.5 zero spin axis",
                      mfmc_eval_wheel_road(t, r, &o, &bad, &c, &res), MFMC_EDOMAIN);
    if (!strstr(err, "spin axis has length"))
        fail_msg("contact 5.5: '%s'", err);
    bad = in;
    bad.spin_axis[0] = bad.spin_axis[1] = 0.0;
    bad.spin_axis[2] = 1.0;
    MFMC_CHECK_STATUS("contact 5.6 wheel flat on the road",
                      mfmc_eval_wheel_road(t, r, &o, &bad, &c, &res), MFMC_EDOMAIN);
    if (!strstr(err, "lies flat"))
        fail_msg("contact 5.6: '%s'", err);
    /* 5.7: a road friction other than 1 is applied (rows contact 10.x): no warning, no
     * flag, the friction reported, the forces differ from those at friction 1 */
    assert_int_equal(mfmc_eval_wheel_road(t, r, &o, &in, NULL, &ref), MFMC_OK);
    st = mfmc_eval_wheel_road(t, mu, &o, &in, &c, &res);
    MFMC_CHECK_STATUS("contact 5.7 road friction applied", st, MFMC_OK);
    assert_int_equal(c.flags & MFMC_ROAD_FLAG_MU_IGNORED, 0);
    MFMC_CHECK_CLOSE("contact 5.7", "mu reported", c.mu, 0.8, 0.0);
    if (!(fabs(res.fy - ref.fy) > 1e-6 * fabs(ref.fy)))
        fail_msg("contact 5.7: Fy %g at friction 0.8 is the Fy %g at friction 1", res.fy,
                 ref.fy);
    {
        /* 5.8: beyond an OpenCRG grid: a warning with the flag */
        char path[1024];
        mfmc_road *g = NULL;
        mfmc_road_wheel_input far = plane_wheel(0, 0, 0, 0, 0.0, 30.0, 0, 0.3, 10, 0, 0, 30);
        assert_int_equal(mfmc_road_open(mfmc_test_data_path(path, sizeof path,
                                                            "road/plane_krbi.crg"),
                                        MFMC_ROAD_SMOOTH, NULL, &g, err, sizeof err),
                         MFMC_OK);
        st = mfmc_eval_wheel_road(t, g, &o, &far, &c, &res);
        MFMC_CHECK_STATUS("contact 5.8 outside the grid", st, MFMC_WARNING);
        assert_int_equal(c.flags & MFMC_ROAD_FLAG_OUTSIDE, MFMC_ROAD_FLAG_OUTSIDE);
        mfmc_road_free(&g);
    }
    {
        /* 5.9: an unknown model is refused as by mfmc_eval_wheel */
        mfmc_options ob = {.model = 9, .errbuf = err, .errlen = sizeof err};
        MFMC_CHECK_STATUS("contact 5.9 bad options",
                          mfmc_eval_wheel_road(t, r, &ob, &in, &c, &res), MFMC_EINVAL);
    }
    /* 5.10: a negative pressure is refused as by mfmc_eval_wheel (the road entry checks it
     * itself: the flat pipeline after the contact does not check again), out untouched */
    bad = in;
    bad.pressure = -1.0;
    memset(&res, 0x5a, sizeof res);
    ref = res;
    MFMC_CHECK_STATUS("contact 5.10 negative pressure",
                      mfmc_eval_wheel_road(t, r, &o, &bad, &c, &res), MFMC_EDOMAIN);
    if (!strstr(err, "pressure -1 Pa is negative"))
        fail_msg("contact 5.10: '%s'", err);
    if (memcmp(&res, &ref, sizeof res) != 0)
        fail_msg("contact 5.10: the output was written");
    mfmc_road_free(&r);
    mfmc_road_free(&mu);
    mfmc_tyre_free(&t);
}

/* ---- contact 6.x: the points and axes ----------------------------------------------------- */

static void test_points(void **state)
{
    mfmc_tyre *t = thesis_tyre();
    mfmc_road *r = make_road((mfmc_road_analytic){.kind = MFMC_ROAD_SINE, .height = 0.01,
                                                  .length = 3.0, .heading = 0.3});
    mfmc_options o = {.use_mode = 211};
    mfmc_road_wheel_input in;
    mfmc_road_contact c;
    mfmc_result res;
    double d[3], e[3], len;
    int i;
    (void)state;
    memset(&in, 0, sizeof in);
    in.centre[0] = 1.1;
    in.centre[1] = 0.4;
    in.centre[2] = 0.26;
    in.spin_axis[0] = -0.1;
    in.spin_axis[1] = cos(0.7);
    in.spin_axis[2] = sin(0.7);
    in.velocity[0] = 12.0;
    in.omega = 38.0;
    assert_int_equal(mfmc_eval_wheel_road(t, r, &o, &in, &c, &res), MFMC_OK);
    len = sqrt(dot(in.spin_axis, in.spin_axis));
    for (i = 0; i < 3; i++)
        e[i] = in.spin_axis[i] / len;
    /* C is on the contact plane, in the wheel plane, Rl from O */
    for (i = 0; i < 3; i++)
        d[i] = c.point_c[i] - c.point_p[i];
    MFMC_CHECK_CLOSE_S("contact 6.1 C on the contact plane", "n.(C - P)", dot(c.normal, d),
                       0.0, 1e-14, 1.0);
    for (i = 0; i < 3; i++)
        d[i] = c.point_c[i] - in.centre[i];
    MFMC_CHECK_CLOSE_S("contact 6.2 C in the wheel plane", "e.(C - O)", dot(e, d), 0.0, 1e-14,
                       1.0);
    MFMC_CHECK_CLOSE("contact 6.3 |OC| = Rl", "|C - O|", sqrt(dot(d, d)), res.rl, 1e-13);
    /* A lies rho below P along the normal, laterally ya from C */
    for (i = 0; i < 3; i++)
        d[i] = c.point_p[i] - c.point_a[i] - c.rho * c.normal[i];
    MFMC_CHECK_CLOSE_S("contact 6.4 P - A = rho n", "|.|", sqrt(dot(d, d)), 0.0, 1e-12, 1.0);
    for (i = 0; i < 3; i++)
        d[i] = c.point_a[i] - c.point_c[i];
    MFMC_CHECK_CLOSE_S("contact 6.5 ya of the result", "(A - C).yw", dot(d, c.y_axis), res.ya,
                       1e-12, 1.0);
    /* the axes are orthonormal, xw in the wheel plane */
    MFMC_CHECK_CLOSE_S("contact 6.6 axes", "xw.e", dot(c.x_axis, e), 0.0, 1e-15, 1.0);
    MFMC_CHECK_CLOSE_S("contact 6.6 axes", "xw.n", dot(c.x_axis, c.normal), 0.0, 1e-15, 1.0);
    MFMC_CHECK_CLOSE_S("contact 6.6 axes", "yw.n", dot(c.y_axis, c.normal), 0.0, 1e-15, 1.0);
    /* the camber is relative to the local normal: sin(gamma) = e.n */
    MFMC_CHECK_CLOSE_S("contact 6.7 effective camber", "sin", sin(c.gamma), dot(e, c.normal),
                       1e-15, 1.0);
    MFMC_CHECK_CLOSE_S("contact 6.8 slips in local axes", "vx", c.vx,
                       dot(in.velocity, c.x_axis), 1e-15, 1.0);
    MFMC_CHECK_CLOSE_S("contact 6.8 slips in local axes", "vy", c.vy,
                       dot(in.velocity, c.y_axis), 1e-15, 1.0);
    MFMC_CHECK_CLOSE_S("contact 6.9 deflection rate along the normal", "dhdt", c.dhdt,
                       dot(in.velocity, c.normal), 1e-15, 1.0);
    {
        /* 6.10: the deflection rate is the rate of rho for a translating wheel (envelope
         * theorem): a central difference of rho along the motion */
        mfmc_road_wheel_input a = in, b = in;
        mfmc_road_contact ca, cb;
        mfmc_result ra, rb;
        const double dt = 1e-6;
        for (i = 0; i < 3; i++) {
            a.centre[i] += in.velocity[i] * dt;
            b.centre[i] -= in.velocity[i] * dt;
        }
        assert_int_equal(mfmc_eval_wheel_road(t, r, &o, &a, &ca, &ra), MFMC_OK);
        assert_int_equal(mfmc_eval_wheel_road(t, r, &o, &b, &cb, &rb), MFMC_OK);
        MFMC_CHECK_CLOSE_S("contact 6.10 drho/dt = -dhdt", "drho/dt",
                           (ca.rho - cb.rho) / (2 * dt), -c.dhdt, 1e-6, 1.0);
    }
    mfmc_road_free(&r);
    mfmc_tyre_free(&t);
}

/* ---- contact 7.x: a rough OpenCRG road, smooth against bilinear ---------------------------
 * A 50 deg-cambered wheel rolled 2 m over tests/data/road/rough_krbi.crg (5 cm grid, 1 mm
 * texture) in steps of 0.1 mm.  Smooth evaluation: the contact point moves continuously (at
 * most about 3 times the travel per step) and Fz changes by < 1 N a step.  Bilinear
 * (OpenCRG's own): the normal jumps at grid lines, the contact point jumps by about 1 cm
 * per 0.1 mm of travel (the "centimetres per millimetre") and the tangency has no
 * exact solution at some kinks (flagged unconverged). */
static void rough_sweep(int interp, double *max_da, double *max_dfz, int *flags)
{
    char path[1024], err[256];
    mfmc_road *r = NULL;
    mfmc_tyre *t = NULL;
    double prev_a = 0.0, prev_fz = 0.0;
    int i;
    assert_int_equal(mfmc_tyre_load(mfmc_data_path(path, sizeof path,
                                                   "front_120_70_ZR17.tir"),
                                    NULL, &t, err, sizeof err) <= MFMC_WARNING,
                     1);
    assert_true(mfmc_road_open(mfmc_test_data_path(path, sizeof path, "road/rough_krbi.crg"),
                               interp, NULL, &r, err, sizeof err) == MFMC_OK);
    *max_da = *max_dfz = 0.0;
    *flags = 0;
    for (i = 0; i <= 20000; i++) {
        mfmc_road_wheel_input in;
        mfmc_road_contact c;
        mfmc_result res;
        mfmc_options o = {0};
        int st;
        memset(&in, 0, sizeof in);
        in.centre[0] = 2.0 + i * 1e-4;
        in.centre[1] = 0.1;
        in.centre[2] = 0.275;
        in.spin_axis[1] = cos(0.5);
        in.spin_axis[2] = sin(0.5);
        in.velocity[0] = 10.0;
        in.omega = 33.0;
        st = mfmc_eval_wheel_road(t, r, &o, &in, &c, &res);
        assert_true(st == MFMC_OK || st == MFMC_WARNING);
        assert_true(mfmc_test_all_finite((const double *)&res, NDOUBLES));
        *flags |= c.flags;
        if (i) {
            if (fabs(c.point_a[0] - prev_a) > *max_da)
                *max_da = fabs(c.point_a[0] - prev_a);
            if (fabs(res.fz - prev_fz) > *max_dfz)
                *max_dfz = fabs(res.fz - prev_fz);
        }
        prev_a = c.point_a[0];
        prev_fz = res.fz;
    }
    mfmc_road_free(&r);
    mfmc_tyre_free(&t);
}

static void test_rough(void **state)
{
    double da, dfz;
    int flags;
    (void)state;
    rough_sweep(MFMC_ROAD_SMOOTH, &da, &dfz, &flags);
    if (!(da < 1e-3) || !(dfz < 2.0) || (flags & MFMC_ROAD_FLAG_UNCONVERGED))
        fail_msg("contact 7.1 smooth rough road: contact point step %g m, Fz step %g N per "
                 "0.1 mm, flags %d", da, dfz, flags);
    rough_sweep(MFMC_ROAD_BILINEAR, &da, &dfz, &flags);
    if (!(da > 5e-3) || !(dfz > 10.0) || !(flags & MFMC_ROAD_FLAG_UNCONVERGED))
        fail_msg("contact 7.2 bilinear rough road: expected the documented jumps (contact "
                 "point step %g m, Fz step %g N per 0.1 mm, flags %d)", da, dfz, flags);
}

/* ---- contact 8.x: the contact alone (mfmc_road_contact_find) --------------------------- */

static void test_contact_only(void **state)
{
    mfmc_tyre *t = thesis_tyre();
    mfmc_road *r = make_road((mfmc_road_analytic){.kind = MFMC_ROAD_CROWN, .length = 3.0});
    mfmc_options o = {.use_mode = 211};
    mfmc_road_wheel_input in;
    mfmc_road_contact a, b;
    mfmc_result ra, rb;
    mfmc_wheel_input w = {0};
    (void)state;
    memset(&in, 0, sizeof in);
    in.centre[1] = 0.3;
    in.centre[2] = 0.25;
    in.spin_axis[1] = cos(0.6);
    in.spin_axis[2] = sin(0.6);
    in.velocity[0] = 14.0;
    in.velocity[1] = 0.4;
    in.omega = 46.0;
    assert_int_equal(mfmc_eval_wheel_road(t, r, &o, &in, &a, &ra), MFMC_OK);
    assert_int_equal(mfmc_road_contact_find(t, r, &o, &in, &b), MFMC_OK);
    /* 8.1: the same contact, member for member */
    if (memcmp(&a, &b, sizeof a) != 0)
        fail_msg("contact 8.1: mfmc_road_contact_find differs from mfmc_eval_wheel_road's");
    /* 8.2: mfmc_eval_wheel on its plane is mfmc_eval_wheel_road */
    w.h = b.h;
    w.dhdt = b.dhdt;
    w.gamma = b.gamma;
    w.vx = b.vx;
    w.vy = b.vy;
    w.omega = in.omega;
    assert_int_equal(mfmc_eval_wheel(t, &o, &w, &rb), MFMC_OK);
    compare_results("contact 8.2 the contact plane in mfmc_eval_wheel", &rb, &ra, 0.0);
    /* 8.3: a NULL contact is refused */
    MFMC_CHECK_STATUS("contact 8.3 NULL contact", mfmc_road_contact_find(t, r, &o, &in, NULL),
                      MFMC_EINVAL);
    mfmc_road_free(&r);
    mfmc_tyre_free(&t);
}

/* ---- contact 9.x: every road kind over random poses: no NaN or Inf, a usable status ------- */

static void test_random_poses(void **state)
{
    const mfmc_road_analytic kinds[] = {
        {.kind = MFMC_ROAD_PLANE, .slope = 0.1, .cross_slope = -0.2},
        {.kind = MFMC_ROAD_CROWN, .length = 1.5},
        {.kind = MFMC_ROAD_SINE, .height = 0.02, .length = 0.5, .heading = 0.7},
        {.kind = MFMC_ROAD_STEP, .height = 0.05, .transition = 0.01},
        {.kind = MFMC_ROAD_CLEAT, .height = 0.03, .length = 0.05, .transition = 0.005},
        {.kind = MFMC_ROAD_RAMP, .height = 0.3, .length = 1.0, .transition = 0.1},
    };
    const char *crg[] = {"road/rough_krbi.crg", "road/bank_phi_slope.crg"};
    mfmc_tyre *t = thesis_tyre();
    unsigned long long seed = 19;
    size_t k, nroads = sizeof kinds / sizeof kinds[0] + 4;
    int nflat = 0;
    (void)state;
    for (k = 0; k < nroads; k++) {
        mfmc_road *r = NULL;
        char path[1024], err[512];
        int i, model;
        if (k < sizeof kinds / sizeof kinds[0]) {
            r = make_road(kinds[k]);
        } else {
            size_t j = k - sizeof kinds / sizeof kinds[0];
            int st = mfmc_road_open(mfmc_test_data_path(path, sizeof path, crg[j / 2]),
                                    j % 2 ? MFMC_ROAD_BILINEAR : MFMC_ROAD_SMOOTH, NULL, &r,
                                    err, sizeof err);
            assert_true(st == MFMC_OK || st == MFMC_WARNING);
        }
        for (model = MFMC_MODEL_LEGACY; model <= MFMC_MODEL_IMPROVED; model++) {
            for (i = 0; i < 300; i++) {
                mfmc_options o = {.model = model, .use_mode = 211};
                mfmc_road_wheel_input in;
                mfmc_road_contact c;
                mfmc_result res;
                double u[6], g;
                int j, st;
                for (j = 0; j < 6; j++) {
                    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
                    u[j] = (double)(seed >> 11) * (1.0 / 9007199254740992.0);
                }
                g = (-1.0 + 2.0 * u[0]) * 1.1; /* +-63 degrees (+ the road: below 89.5) */
                memset(&in, 0, sizeof in);
                in.centre[0] = 1.0 + 8.0 * u[1];
                in.centre[1] = -0.8 + 1.6 * u[2];
                in.centre[2] = 0.15 + 0.4 * u[3];
                in.spin_axis[0] = 0.3 * (u[4] - 0.5);
                in.spin_axis[1] = cos(g);
                in.spin_axis[2] = sin(g);
                in.velocity[0] = 30.0 * u[5];
                in.velocity[2] = u[4] - 0.5;
                in.omega = in.velocity[0] / 0.3;
                st = mfmc_eval_wheel_road(t, r, &o, &in, &c, &res);
                if (st == MFMC_EDOMAIN &&
                    strstr(mfmc_tyre_errmsg(t), "camber relative to the road at the contact")) {
                    nflat++; /* a wheel nearly flat on a steep flank: refused, said so */
                    continue;
                }
                if (st != MFMC_OK && st != MFMC_WARNING)
                    fail_msg("contact 9.1 road %zu model %d pose %d: status %d (%s)", k, model,
                             i, st, mfmc_tyre_errmsg(t));
                if (!mfmc_test_all_finite((const double *)&res, NDOUBLES) ||
                    !mfmc_test_all_finite(&c.rho, 25) || !isfinite(c.mu))
                    fail_msg("contact 9.2 road %zu model %d pose %d: a NaN or Inf output", k,
                             model, i);
                if ((st == MFMC_OK) != !(c.flags & (MFMC_ROAD_FLAG_UNCONVERGED |
                                                    MFMC_ROAD_FLAG_OUTSIDE |
                                                    MFMC_ROAD_FLAG_MU_IGNORED)) &&
                    !(res.flags & MFMC_FLAG_WARNING_MASK))
                    fail_msg("contact 9.3 road %zu pose %d: status %d with flags %d", k, i,
                             st, c.flags);
            }
        }
        mfmc_road_free(&r);
    }
    /* contact 9.4: the refusals are the exception */
    if (nflat > 60)
        fail_msg("contact 9.4: %d of 6000 poses refused as lying flat", nflat);
    mfmc_tyre_free(&t);
}

/* ---- contact 10.x: the road's friction ----------------------------------------------------
 * mfmc_eval_wheel_road scales the tyre's friction with the road's: LMUX, LMUY times mu
 * (Pacejka 2012 section 4.3.2), as the STI does.  The reference is a handle created with
 * LMUX mu, LMUY mu evaluated by mfmc_eval_wheel_road on a road of friction 1. */
typedef struct mu_row {
    const char *id, *what;
    int mf61;         /* the MF 6.1 file (standard model), else the thesis tyre */
    double mu, gamma, vy, kappa_vx; /* road friction; camber; slip velocity; Vx - omega R0 */
} mu_row;

static const mu_row mu_rows[] = {
    {"contact 10.1", "motorcycle tyre, friction 0.5, side slip and camber", 0, 0.5, 0.4, 1.5,
     0.0},
    {"contact 10.2", "motorcycle tyre, friction 0.7, combined slip", 0, 0.7, -0.2, 0.8, 0.6},
    {"contact 10.3", "MF 6.1 tyre, friction 0.5, combined slip", 1, 0.5, 0.05, 1.2, 0.5},
    {"contact 10.4", "motorcycle tyre, friction 1.3", 0, 1.3, 0.3, 1.0, 0.2},
};

static mfmc_tyre *scaled_tyre(int mf61, double mu)
{
    mfmc_tyre *t = mf61 ? mf61_tyre() : thesis_tyre(), *s = NULL;
    mfmc_params p = *mfmc_tyre_params(t);
    char err[256];
    p.LMUX *= mu;
    p.LMUY *= mu;
    assert_int_equal(mfmc_tyre_create(&p, NULL, &s, err, sizeof err), MFMC_OK);
    mfmc_tyre_free(&t);
    return s;
}

static void test_friction(void **state)
{
    mfmc_road *one = make_road((mfmc_road_analytic){.kind = MFMC_ROAD_PLANE, .slope = 0.03});
    (void)state;
    for (size_t i = 0; i < sizeof mu_rows / sizeof mu_rows[0]; i++) {
        const mu_row *row = &mu_rows[i];
        mfmc_road *r = make_road((mfmc_road_analytic){.kind = MFMC_ROAD_PLANE, .slope = 0.03,
                                                      .mu = row->mu});
        mfmc_tyre *t = row->mf61 ? mf61_tyre() : thesis_tyre(), *s = scaled_tyre(row->mf61,
                                                                                 row->mu);
        mfmc_road_wheel_input in = plane_wheel(0, 0.03, 0, 0.1, row->gamma, 1.0, 0.2, 0.28,
                                               15.0, row->vy, 0.0, 0.0);
        mfmc_options o = {0};
        mfmc_result a, b;
        mfmc_road_contact c;
        in.omega = (15.0 - row->kappa_vx) / 0.3;
        assert_true(mfmc_eval_wheel_road(t, r, &o, &in, &c, &a) <= MFMC_WARNING);
        assert_true(mfmc_eval_wheel_road(s, one, &o, &in, NULL, &b) <= MFMC_WARNING);
        assert_true(fabs(b.fy) > 50.0);
        assert_int_equal(c.flags & MFMC_ROAD_FLAG_MU_IGNORED, 0);
        compare_results(row->id, &a, &b, 1e-12);
        mfmc_road_free(&r);
        mfmc_tyre_free(&t);
        mfmc_tyre_free(&s);
    }
    {
        /* contact 10.5, 10.6: friction 0.5 halves the grip-limited force: the friction
         * coefficients mux, muy (the Magic Formula's D / Fz, which LMUX, LMUY scale), and
         * the peak of |Fx| over the longitudinal slip (the thesis tyre's Cx > 1: the peak
         * is D itself) */
        mfmc_road *half = make_road((mfmc_road_analytic){.kind = MFMC_ROAD_PLANE, .mu = 0.5});
        mfmc_road *full = make_road((mfmc_road_analytic){.kind = MFMC_ROAD_PLANE});
        mfmc_tyre *t = thesis_tyre();
        double peak[2] = {0.0, 0.0}, mux[2] = {0, 0}, muy[2] = {0, 0};
        for (int k = 0; k <= 4000; k++) {
            double kappa = -0.6 + k * 3e-4; /* longitudinal slip -0.6 ... 0.6 */
            mfmc_road_wheel_input in = plane_wheel(0, 0, 0, 0, 0.0, 0.0, 0.0, 0.28, 15.0, 0.0,
                                                   0.0, 15.0 * (1.0 + kappa) / 0.3);
            mfmc_options o = {0};
            mfmc_result res;
            for (int m = 0; m < 2; m++) {
                assert_true(mfmc_eval_wheel_road(t, m ? half : full, &o, &in, NULL, &res) <=
                            MFMC_WARNING);
                if (fabs(res.fx) > peak[m])
                    peak[m] = fabs(res.fx);
                mux[m] = res.mux;
                muy[m] = res.muy;
            }
        }
        assert_true(peak[0] > 500.0);
        MFMC_CHECK_CLOSE("contact 10.5 friction 0.5 halves mux", "ratio", mux[1] / mux[0],
                         0.5, 1e-12);
        MFMC_CHECK_CLOSE("contact 10.5 friction 0.5 halves muy", "ratio", muy[1] / muy[0],
                         0.5, 1e-12);
        MFMC_CHECK_CLOSE("contact 10.6 friction 0.5 halves the peak |Fx|", "ratio",
                         peak[1] / peak[0], 0.5, 1e-4);
        mfmc_road_free(&half);
        mfmc_road_free(&full);
        mfmc_tyre_free(&t);
    }
    mfmc_road_free(&one);
}

/* ---- contact 11.x: the search for a second contact with and without height bounds -------
 * Each road against the same heights on a reference line given by a heading channel of
 * zeros (tests/data/road/rough_phi_krbi.crg, step_phi_krbi.crg): a curved line has no tile
 * bounds (mfmc_road_max_height is HUGE_VAL), so there every contour point of the search is
 * evaluated, and no cache (the nearest-segment evaluation, the same surface to rounding).
 * Over random poses (x in the row's range, y within +-0.3 m, camber within +-55 degrees,
 * the centre (0.26 ... 0.32 m) cos(camber) above the road below it -- heavily loaded up to
 * unloaded, R0 0.319 m --, improved and legacy contours) the contacts agree: rho, P, A and
 * the normal to 1e-12 and the same flags (the bounded search restarts where the unbounded
 * one does); at least min_restarted of the poses restart (the row reaches the search's
 * deeper solutions: the step; on the rough road, whose texture bends less than the tyre,
 * there are none). */
typedef struct bounded_row {
    const char *id, *bounded, *unbounded;
    double x0, x1;
    int poses, min_restarted;
} bounded_row;

static const bounded_row bounded_rows[] = {
    {"contact 11.1", "road/rough_krbi.crg", "road/rough_phi_krbi.crg", 1.0, 9.0, 20000, 0},
    {"contact 11.2", "road/step_krbi.crg", "road/step_phi_krbi.crg", 1.6, 2.4, 4000, 20},
};

static void test_bounded_search(void **state)
{
    char path[1024], err[256];
    mfmc_tyre *t = NULL;
    unsigned long seed = 2026;
    (void)state;
    assert_int_equal(mfmc_tyre_load(mfmc_data_path(path, sizeof path,
                                                   "front_120_70_ZR17.tir"),
                                    NULL, &t, err, sizeof err) <= MFMC_WARNING,
                     1);
    for (size_t row = 0; row < sizeof bounded_rows / sizeof bounded_rows[0]; row++) {
        const bounded_row *w = &bounded_rows[row];
        mfmc_road *rb = NULL, *ru = NULL;
        int restarted = 0;
        assert_true(mfmc_road_open(mfmc_test_data_path(path, sizeof path, w->bounded),
                                   MFMC_ROAD_SMOOTH, NULL, &rb, err, sizeof err) == MFMC_OK);
        assert_true(mfmc_road_open(mfmc_test_data_path(path, sizeof path, w->unbounded),
                                   MFMC_ROAD_SMOOTH, NULL, &ru, err, sizeof err) == MFMC_OK);
        assert_true(mfmc_road_max_height(rb, 0.5 * (w->x0 + w->x1), 0.0, 0.2) < 1.0);
        assert_true(mfmc_road_max_height(ru, 0.5 * (w->x0 + w->x1), 0.0, 0.2) == HUGE_VAL);
        for (int k = 0; k < w->poses; k++) {
            mfmc_road_wheel_input in;
            mfmc_road_contact cb, cu;
            mfmc_options o = {.model = k % 2 ? MFMC_MODEL_LEGACY : MFMC_MODEL_IMPROVED};
            double f[4], g, z, dev;
            for (int i = 0; i < 4; i++) {
                seed = seed * 6364136223846793005ul + 1442695040888963407ul;
                f[i] = (double)((seed >> 11) & 0xfffff) / 1048575.0;
            }
            memset(&in, 0, sizeof in);
            in.centre[0] = w->x0 + (w->x1 - w->x0) * f[0];
            in.centre[1] = -0.3 + 0.6 * f[1];
            assert_int_equal(mfmc_road_height(rb, in.centre[0], in.centre[1], &z), MFMC_OK);
            g = (-55.0 + 110.0 * f[3]) * PI / 180.0;
            in.centre[2] = z + (0.26 + 0.06 * f[2]) * cos(g);
            in.spin_axis[1] = cos(g);
            in.spin_axis[2] = sin(g);
            in.velocity[0] = 15.0;
            in.omega = 50.0;
            assert_true(mfmc_road_contact_find(t, rb, &o, &in, &cb) <= MFMC_WARNING);
            assert_true(mfmc_road_contact_find(t, ru, &o, &in, &cu) <= MFMC_WARNING);
            dev = fabs(cb.rho - cu.rho);
            for (int i = 0; i < 3; i++) {
                dev = fmax(dev, fabs(cb.point_p[i] - cu.point_p[i]));
                dev = fmax(dev, fabs(cb.point_a[i] - cu.point_a[i]));
                dev = fmax(dev, fabs(cb.normal[i] - cu.normal[i]));
            }
            if (!(dev <= 1e-12) || cb.flags != cu.flags)
                fail_msg("%s pose %d (x %.6f, y %.6f, camber %.3f, model %d): bounded and "
                         "unbounded search differ by %g (rho %.15g / %.15g, flags %d / %d)",
                         w->id, k, in.centre[0], in.centre[1], g, o.model, dev, cb.rho,
                         cu.rho, cb.flags, cu.flags);
            restarted += (cb.flags & MFMC_ROAD_FLAG_RESTARTED) != 0;
        }
        if (restarted < w->min_restarted)
            fail_msg("%s: only %d of %d poses restarted (expected the search's deeper "
                     "solutions)", w->id, restarted, w->poses);
        mfmc_road_free(&rb);
        mfmc_road_free(&ru);
    }
    mfmc_tyre_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_planes), cmocka_unit_test(test_crown),
        cmocka_unit_test(test_step),   cmocka_unit_test(test_crg_plane),
        cmocka_unit_test(test_bad),    cmocka_unit_test(test_points),
        cmocka_unit_test(test_rough),  cmocka_unit_test(test_contact_only),
        cmocka_unit_test(test_random_poses), cmocka_unit_test(test_friction),
        cmocka_unit_test(test_bounded_search),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
