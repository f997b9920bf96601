/*
 * road_contact.c -- the 3D contact routine on an uneven road (thesis section 8.2, the
 * first recommendation: "a 3-dimensional routine, which can take an uneven road into
 * consideration ... iteratively determines the contact point").
 *
 * The tyre's contour surface is the cross-section of the flat routine -- the improved
 * model's ellipse u^2/a^2 + v^2/b^2 = 1 centred R0 - b from O (6.2), the legacy circle of
 * radius rt centred R0 - rt from O (4.1), the standard model's thin disc (rt = 0) --
 * swept around the spin axis e.  For a road normal n its point furthest along -n is
 * A(n) = O - d zc + uA e + vA zc, with zc = xw x e, xw = e x n / |e x n|, d the centre
 * distance and (uA, vA) the lowest point of the cross-section at camber sin = e.n,
 * cos = |e x n| (6.6-6.8; contact.c): the flat routine applied to the plane with normal n.
 *
 * Penetration along the road normal ([decision], mfmc/road.h): the deepest point A and the
 * road point P = (x, y, z(x, y)) satisfy A = A(n(P)) and P - A parallel to n(P).  Unknowns:
 * the road position (x, y) of P.  With n = (-zx, -zy, 1)/|.|, P - A parallel to n reads
 *     R(x, y) = (Ax - x + (Az - z) zx,  Ay - y + (Az - z) zy) = 0,
 * solved by Newton's method with the analytic Jacobian (the road's Hessian and dA/dn,
 * evaluate(); the road through mfmc_road_eval_cached, the iterations mostly staying in one
 * grid cell) and step halving, started where the contour touches a level road; where
 * that fails (a bilinear road's kinks) a difference-Jacobian / Broyden iteration takes
 * over.  On a plane A does not depend on (x, y), R is linear and one step solves it; then
 * the tangent plane is the plane and everything below is the flat routine.
 * The Newton solution is a local maximum of the penetration; to find the deepest point
 * where the road holds another one (a step, a cleat), contour points around the wheel
 * (rotated about the spin axis by +-0.1 ... +-0.6 rad from A) are compared with the road
 * below them where the road's curvature bound allows a second contact at all
 * (mfmc_road_max_curvature), and the iteration restarts from a candidate in the contour's
 * own parameters (contour_newton), keeping the deeper solution.
 *
 * The wheel is then evaluated by mfmc_eval_wheel on the tangent plane at P: its height h =
 * n.(O - P), camber atan2(e.n, |e x n|), and the velocity of O in the local W axes; the
 * deflection rate is -n.dO/dt, exact for a wheel translating over a fixed road (the
 * envelope theorem: the deepest point's penetration changes at the rate of that point's
 * own motion along n).  Nothing of evaluate.c is changed: the road layer is additive.
 */
#include <math.h>
#include <string.h>

#include "mfmc/road.h"
#include "stages.h"
#include "vmath.h"

#define ROAD_NEWTON_MAX 40 /* iterations of the contour-parameter restart */
#define ROAD_FD_MAX 15 /* iterations of the difference-Jacobian fallback: where it is needed
                          (a bilinear road) an exact tangency may not exist at all */
#define ROAD_TOL 1e-12   /* |R| at convergence [m] */
#define ROAD_FD_STEP 1e-6 /* forward-difference step of the Jacobian [m] */
#define ROAD_STEP_MAX 0.5 /* largest Newton step [m] */
#define ROAD_STEP_DONE 1e-9 /* a Newton step this short ends the analytic iteration: with
                              quadratic convergence P is then within ~1e-18 m of the root
                              after it, and within 1e-9 m before it [m] */
#define ROAD_DEEPER 1e-6 /* a contour point this much deeper triggers a restart [m] */

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross3(const double a[3], const double b[3], double c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

/* Everything the iteration needs, and the state at one road position. */
typedef struct road_problem {
    const mfmc_road *road;
    const mfmc_geometry *g;
    int improved;
    double o[3], e[3];
    mfmc_road_cache *cache; /* the grid cell of the last evaluation */
} road_problem;

typedef struct road_state {
    double x, y;
    double r[2];       /* the residual R(x, y) */
    mfmc_road_point p; /* the road at (x, y) */
    double n[3];
    double a[3];       /* A(n) */
    double s, c;       /* camber sine and cosine relative to n */
    double xw[3], zc[3];
    double ua, va;     /* A in the cross-section's frame (mfmc_contact_lowest_point) */
    double kk, vd, sc; /* what the Jacobian takes from the point (jacobian()); kk for the
                          ellipse still over |m|^3 (evaluate()) */
    double j[2][2];    /* dR/d(x, y), analytic (jacobian()) */
    int same_cell;     /* the road was evaluated in the grid cell of the evaluation before */
} road_state;

/* The residual at (x, y), filling st (without the Jacobian: jacobian() below, for the
 * points a step is taken from); 0 when the spin axis is along the normal. */
static int evaluate(const road_problem *pb, double x, double y, road_state *st)
{
    double m[3], cr[3], cm, icm, sm, ua, va, d, kk;
    const mfmc_road_point *p = &st->p;
    double cu = pb->cache->cell_u, cv = pb->cache->cell_v;
    /* x, y are finite here; successive evaluations mostly stay in one grid cell, whose
     * polynomials the cache keeps */
    (void)mfmc_road_eval_cached(pb->road, x, y, pb->cache, &st->p);
    st->same_cell = cu != 0 && cu == pb->cache->cell_u && cv == pb->cache->cell_v;
    st->x = x;
    st->y = y;
    st->n[0] = p->nx;
    st->n[1] = p->ny;
    st->n[2] = p->nz;
    /* the frame from m = (-zx, -zy, 1) = n |m|: xw = e x m / |e x m| and, for the ellipse,
     * the lowest point (its (ua, va) depend only on the ratio s : c) do not depend on the
     * normal's length, so they need not wait for its square root and division */
    m[0] = -p->dzdx;
    m[1] = -p->dzdy;
    m[2] = 1.0;
    cross3(pb->e, m, cr);
    cm = sqrt(dot3(cr, cr));
    sm = dot3(pb->e, m);
    st->c = cm * p->nz;
    if (!(st->c > 1e-9))
        return 0;
    st->s = sm * p->nz;
    icm = 1.0 / cm;
    st->xw[0] = cr[0] * icm;
    st->xw[1] = cr[1] * icm;
    st->xw[2] = cr[2] * icm;
    cross3(st->xw, pb->e, st->zc);
    /* (the ellipse's from the unnormalised (s, c) = |m| (s, c): kk is then the radius of
     * curvature over |m|^3, scaled back where it is used, in jacobian()) */
    if (pb->improved)
        d = mfmc_contact_lowest_point(pb->g, 1, sm, cm, &ua, &va, &kk);
    else
        d = mfmc_contact_lowest_point(pb->g, 0, st->s, st->c, &ua, &va, &kk);
    st->a[0] = pb->o[0] + (va - d) * st->zc[0] + ua * pb->e[0];
    st->a[1] = pb->o[1] + (va - d) * st->zc[1] + ua * pb->e[1];
    st->a[2] = pb->o[2] + (va - d) * st->zc[2] + ua * pb->e[2];
    {
        double dz = st->a[2] - p->z;
        st->r[0] = st->a[0] - x + dz * p->dzdx;
        st->r[1] = st->a[1] - y + dz * p->dzdy;
    }
    st->ua = ua;
    st->va = va;
    st->kk = kk;
    st->vd = va - d; /* (over c in jacobian()) */
    st->sc = sm * icm;
    return 1;
}

/*
 * The Jacobian of R at the evaluated point st:
 *   dR_i/dx_j = dA_i/dx_j - delta_ij + (dA_z/dx_j - g_j) g_i + (A_z - z) H_ij
 * with g, H the road's gradient and Hessian, and dA/dx_j = dA/dn dn/dx_j:
 *   dn/dx_j = nz (-H_xj, -H_yj, 0) - nz^2 (g . H_j) n            (n = (-g, 1) / |.|)
 *   dA = K ds (s/c) zc - K ds e + (vA - d) (dn - ds e - (zc . dn) zc) / c,  ds = e . dn
 * from A = O + (vA - d) zc + uA e, zc = (n - (e.n) e) / c and (6.6-6.7): duA = -K ds,
 * dvA = K (s/c) ds with K = a^2 b^2 / (a^2 s^2 + b^2 c^2)^(3/2) (the ellipse), rt (the
 * circle), 0 (the thin disc).  It only steers the iteration (the solution is where
 * R = 0): its factors 1 / c are taken once, and with e.n = s, zc.n = c:
 *   e.dn = -nz e.H_j - nz^2 (g.H_j) s,  zc.dn = -nz zc.H_j - nz^2 (g.H_j) c,
 *   dA = (K ds s/c - vd zc.dn) zc - (K ds + vd ds) e + vd dn,  vd = (vA - d) / c.
 */
static void jacobian(const road_problem *pb, road_state *st)
{
    const mfmc_road_point *p = &st->p;
    double nz = p->nz, nz2 = nz * nz, vd = st->vd / st->c, dz = st->a[2] - p->z, kk = st->kk;
    if (pb->improved) {
        /* the radius of curvature for the unnormalised (s, c) = |m| (s, c) is the true one
         * over |m|^3 (evaluate() leaves it so: most evaluated points need no Jacobian) */
        double lm = sqrt(1.0 + p->dzdx * p->dzdx + p->dzdy * p->dzdy);
        kk *= lm * lm * lm;
    }
    {
        /* the two columns (derivatives along x and y) side by side, lane l: hx, hy the
         * Hessian's column, g its gradient component, id the identity's columns -- a form
         * the compiler packs into two-lane vectors (the same operations per column) */
        const double hx[2] = {p->dzdxx, p->dzdxy}, hy[2] = {p->dzdxy, p->dzdyy};
        const double gj[2] = {p->dzdx, p->dzdy}, id0[2] = {1.0, 0.0}, id1[2] = {0.0, 1.0};
        double q[2], dn0[2], dn1[2], dn2[2], ds[2], dzc[2], k2[2], al[2], be[2];
        double da0[2], da1[2], da2[2], j0[2], j1[2];
        int l;
        for (l = 0; l < 2; l++) {
            q[l] = nz2 * (p->dzdx * hx[l] + p->dzdy * hy[l]);
            dn0[l] = -nz * hx[l] - q[l] * st->n[0];
            dn1[l] = -nz * hy[l] - q[l] * st->n[1];
            dn2[l] = -q[l] * st->n[2];
            ds[l] = -nz * (pb->e[0] * hx[l] + pb->e[1] * hy[l]) - q[l] * st->s;
            dzc[l] = -nz * (st->zc[0] * hx[l] + st->zc[1] * hy[l]) - q[l] * st->c;
            k2[l] = kk * ds[l];
            al[l] = k2[l] * st->sc - vd * dzc[l];
            be[l] = -k2[l] - vd * ds[l];
            da0[l] = al[l] * st->zc[0] + be[l] * pb->e[0] + vd * dn0[l];
            da1[l] = al[l] * st->zc[1] + be[l] * pb->e[1] + vd * dn1[l];
            da2[l] = al[l] * st->zc[2] + be[l] * pb->e[2] + vd * dn2[l];
            j0[l] = da0[l] - id0[l] + (da2[l] - gj[l]) * p->dzdx + dz * hx[l];
            j1[l] = da1[l] - id1[l] + (da2[l] - gj[l]) * p->dzdy + dz * hy[l];
        }
        st->j[0][0] = j0[0];
        st->j[0][1] = j0[1];
        st->j[1][0] = j1[0];
        st->j[1][1] = j1[1];
    }
}

static double norm2(const double r[2]) { return sqrt(r[0] * r[0] + r[1] * r[1]); }

/* The Newton step -J^-1 r of a 2 x 2 system, its length limited to lmax; returns the
 * unlimited length, or -1 when J is singular. */
static inline double newton_step(double j00, double j01, double j10, double j11,
                                 const double r[2], double lmax, double *dx, double *dy)
{
    double det = j00 * j11 - j01 * j10, len, id, l2;
    if (!(fabs(det) > 1e-14))
        return -1.0;
    id = 1.0 / det;
    *dx = -(j11 * r[0] - j01 * r[1]) * id;
    *dy = -(-j10 * r[0] + j00 * r[1]) * id;
    l2 = *dx * *dx + *dy * *dy;
    len = sqrt(l2);
    if (l2 > lmax * lmax) { /* (the next point need not wait for the square root) */
        *dx *= lmax / len;
        *dy *= lmax / len;
    }
    return len;
}

/* The squared length of a 2-vector (the iterations compare residuals by it). */
static double len2(const double r[2]) { return r[0] * r[0] + r[1] * r[1]; }

/*
 * The second-order (Chebyshev) correction of the Newton step d = -J^-1 R at a point reached
 * by the full step p from the previous point (residual rp, Jacobian jp):
 *     d' = d - J^-1 R''[d, d] / 2,
 * with R''[p, .] = J - jp to first order and d nearly parallel to p (the steps follow the
 * contour's curvature about the spin axis, the iteration's main nonlinearity), so that
 * R''[d, d] = l (J - jp) d, l = d.p / p.p.  The error a Newton step leaves is that term;
 * without it the step after the second is about 1e-8 m on the benchmark's roads, and the
 * iteration needs a fourth evaluation to reach the 1e-9 m that ends it.
 * Taken only where the two Jacobians describe R between the points: R - rp agrees with
 * the trapezoid (J + jp) p / 2 to a quarter of |R| (its error is third order in p on a
 * surface with continuous curvature; where the step crossed a kink of a bilinear grid or a
 * grid line of a smooth one, at which the curvature jumps, it does not), and only a
 * correction below half the step.  The step stays subject to the halving test, and the
 * test that ends the iteration is the plain Newton step's, so the contact it ends at is
 * the same to the iteration's 1e-9 m (src/road/README.md, "Speed").
 */
static void second_order_step(double j[2][2], double jp[2][2], const double r[2],
                              const double rp[2], double px, double py, double *dx,
                              double *dy)
{
    double pp = px * px + py * py, l, t0, t1, e0, e1, det, cx, cy;
    if (!(pp > 0.0))
        return;
    e0 = r[0] - rp[0] - 0.5 * ((j[0][0] + jp[0][0]) * px + (j[0][1] + jp[0][1]) * py);
    e1 = r[1] - rp[1] - 0.5 * ((j[1][0] + jp[1][0]) * px + (j[1][1] + jp[1][1]) * py);
    if (!(e0 * e0 + e1 * e1 <= 0.0625 * (r[0] * r[0] + r[1] * r[1])))
        return;
    l = 0.5 * (*dx * px + *dy * py) / pp;
    t0 = (j[0][0] - jp[0][0]) * *dx + (j[0][1] - jp[0][1]) * *dy;
    t1 = (j[1][0] - jp[1][0]) * *dx + (j[1][1] - jp[1][1]) * *dy;
    det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
    if (!(fabs(det) > 1e-14))
        return;
    cx = l * (j[1][1] * t0 - j[0][1] * t1) / det;
    cy = l * (-j[1][0] * t0 + j[0][0] * t1) / det;
    if (cx * cx + cy * cy < 0.25 * (*dx * *dx + *dy * *dy)) {
        *dx -= cx;
        *dy -= cy;
    }
}

/* Newton's method from (x, y) with the analytic Jacobian and step halving: one road
 * evaluation per iteration.  Returns 1 converged, 0 not (then the difference-Jacobian
 * iteration below takes over from the point reached), -1 the wheel lies flat.
 *
 * The Jacobian is formed only at a point a step is taken from.  At a new point reached by
 * a full step in the grid cell of the one before, the step of the previous Jacobian comes
 * first: within one cell the Jacobian changes by ~1e-5 (relative) over the last steps, so
 * when that step is below half ROAD_STEP_DONE the step of the point's own Jacobian is below
 * ROAD_STEP_DONE too, and the test that ends the iteration there would end it: it ends
 * without that Jacobian, at the same point.  (Elsewhere -- a halved step, a new cell, a
 * road without the cache -- the Jacobian is formed first, as at every point.)  The states of the current point and
 * of the trial point are two buffers whose roles swap when a step is accepted; *st holds
 * the last accepted state on return. */
static int newton_exact(const road_problem *pb, double x, double y, road_state *st,
                        int *iters)
{
    double jp[2][2] = {{0.0, 0.0}, {0.0, 0.0}}, dpx = 0.0, dpy = 0.0;
    road_state other, *cur = st, *tr = &other;
    int k, rc = -2, full = 0;
    if (!evaluate(pb, x, y, cur))
        return -1;
    for (k = 0; k < 12 && rc == -2; k++) {
        double dx = 0.0, dy = 0.0, len, lam = 1.0, nr2 = len2(cur->r);
        int h, accepted = 0;
        if (nr2 < ROAD_TOL * ROAD_TOL) {
            rc = 1;
            break;
        }
        /* (after a full step only: then the evaluation before this point's was the point
         * the previous Jacobian belongs to, and same_cell compares with its cell) */
        if (full && cur->same_cell) {
            double ex, ey, le = newton_step(jp[0][0], jp[0][1], jp[1][0], jp[1][1], cur->r,
                                            ROAD_STEP_MAX, &ex, &ey);
            if (le >= 0.0 && le < 0.5 * ROAD_STEP_DONE) {
                rc = 1;
                break;
            }
        }
        jacobian(pb, cur);
        len = newton_step(cur->j[0][0], cur->j[0][1], cur->j[1][0], cur->j[1][1], cur->r,
                          ROAD_STEP_MAX, &dx, &dy);
        if (len < 0.0) {
            rc = 0;
            break;
        }
        if (len < ROAD_STEP_DONE) { /* quadratic convergence: P is within ~len of the root */
            rc = 1;
            break;
        }
        if (full) /* (tr: the point before, whose Jacobian is jp) */
            second_order_step(cur->j, jp, cur->r, tr->r, dpx, dpy, &dx, &dy);
        memcpy(jp, cur->j, sizeof jp);
        for (h = 0; h < 6; h++, lam *= 0.5) {
            if (!evaluate(pb, cur->x + lam * dx, cur->y + lam * dy, tr)) {
                rc = -1;
                break;
            }
            if (len2(tr->r) < nr2) {
                accepted = 1;
                break;
            }
        }
        if (rc == -1)
            break;
        (*iters)++;
        if (!accepted) {
            rc = nr2 < 1e6 * ROAD_TOL * ROAD_TOL ? 1 : 0;
            break;
        }
        full = h == 0;
        dpx = dx; /* (the step taken, when full) */
        dpy = dy;
        {
            road_state *t = cur; /* the trial point becomes the current one */
            cur = tr;
            tr = t;
        }
    }
    if (rc == -2) /* the iteration limit */
        rc = len2(cur->r) < ROAD_TOL * ROAD_TOL;
    if (cur != st)
        *st = *cur;
    return rc;
}

/* Newton's method from (x, y) with a forward-difference Jacobian, then Broyden's rank-one
 * updates (one road evaluation per iteration), a fresh difference Jacobian when a step
 * fails to reduce |R|: for where the analytic Jacobian misleads (the Hessian of a
 * bilinear road, or one that jumps at grid lines).  *st holds the last accepted state.
 * Returns 1 converged, 0 stopped unconverged, -1 the wheel lies flat on the road. */
static int newton_fd(const road_problem *pb, double x, double y, road_state *st,
                     int *iters)
{
    double j00 = 0, j01 = 0, j10 = 0, j11 = 0;
    int k, fresh = 0;
    if (!evaluate(pb, x, y, st))
        return -1;
    for (k = 0; k < ROAD_FD_MAX; k++) {
        road_state tr;
        double dx = 0.0, dy = 0.0, len, lam = 1.0, nr = norm2(st->r);
        int h, accepted = 0;
        if (nr < ROAD_TOL)
            return 1;
        if (!fresh) {
            road_state sx, sy;
            if (!evaluate(pb, st->x + ROAD_FD_STEP, st->y, &sx) ||
                !evaluate(pb, st->x, st->y + ROAD_FD_STEP, &sy))
                return -1;
            j00 = (sx.r[0] - st->r[0]) / ROAD_FD_STEP;
            j10 = (sx.r[1] - st->r[1]) / ROAD_FD_STEP;
            j01 = (sy.r[0] - st->r[0]) / ROAD_FD_STEP;
            j11 = (sy.r[1] - st->r[1]) / ROAD_FD_STEP;
            fresh = 1;
        }
        len = newton_step(j00, j01, j10, j11, st->r, ROAD_STEP_MAX, &dx, &dy);
        if (len < 0.0)
            return 0;
        for (h = 0; h < 10; h++, lam *= 0.5) {
            if (!evaluate(pb, st->x + lam * dx, st->y + lam * dy, &tr))
                return -1;
            if (norm2(tr.r) < nr) {
                accepted = 1;
                break;
            }
            if (fresh == 2) /* a Broyden Jacobian: renew it before halving */
                break;
        }
        (*iters)++;
        if (!accepted) {
            if (fresh == 2) {
                fresh = 0;
                continue;
            }
            return nr < 1e3 * ROAD_TOL; /* rounding floor: as good as it gets */
        }
        {
            /* Broyden: J += (dR - J s) s^T / (s^T s) */
            double sx = lam * dx, sy = lam * dy, ss = sx * sx + sy * sy;
            double e0 = tr.r[0] - st->r[0] - (j00 * sx + j01 * sy);
            double e1 = tr.r[1] - st->r[1] - (j10 * sx + j11 * sy);
            if (ss > 0.0) {
                j00 += e0 * sx / ss;
                j01 += e0 * sy / ss;
                j10 += e1 * sx / ss;
                j11 += e1 * sy / ss;
            }
            fresh = 2;
        }
        *st = tr;
        if (lam * len < 1e-15)
            return norm2(st->r) < 1e3 * ROAD_TOL;
    }
    return norm2(st->r) < ROAD_TOL;
}

/* The analytic iteration, and where it fails the difference-Jacobian one from the point
 * it reached. */
static int newton(const road_problem *pb, double x, double y, road_state *st, int *iters)
{
    int r = newton_exact(pb, x, y, st, iters);
    if (r != 0)
        return r;
    return newton_fd(pb, st->x, st->y, st, iters);
}

/* The penetration of the solution: n.(P - A). */
static double penetration(const road_state *st)
{
    double d[3] = {st->x - st->a[0], st->y - st->a[1], st->p.z - st->a[2]};
    return dot3(st->n, d);
}

/* A point's rotation about the spin axis through O (Rodrigues' formula): its offset
 * v = a - O, e x v and e.v, computed once for all the angles it is rotated by. */
typedef struct axis_rotation {
    double v[3], exv[3], ev;
} axis_rotation;

static void rotation_prepare(const road_problem *pb, const double a[3], axis_rotation *r)
{
    int i;
    for (i = 0; i < 3; i++)
        r->v[i] = a[i] - pb->o[i];
    r->ev = dot3(pb->e, r->v);
    cross3(pb->e, r->v, r->exv);
}

/* The prepared point rotated by the angle of cosine c and sine s. */
static inline void rotation_apply(const road_problem *pb, const axis_rotation *r, double c,
                                  double s, double q[3])
{
    int i;
    for (i = 0; i < 3; i++)
        q[i] = pb->o[i] + r->v[i] * c + r->exv[i] * s + pb->e[i] * r->ev * (1.0 - c);
}

/* The contour point A rotated about the spin axis through O by the angle of cosine c and
 * sine s. */
static void rotate_about_axis(const road_problem *pb, const double a[3], double c, double s,
                              double q[3])
{
    axis_rotation r;
    rotation_prepare(pb, a, &r);
    rotation_apply(pb, &r, c, s, q);
}

/* The contour points around the wheel that are compared with the road: angles about the
 * spin axis from A [rad], their cosines and sines. */
#define GUARD_N 12
static const double guard_angle[GUARD_N] = {0.1, -0.1, 0.2, -0.2, 0.3, -0.3,
                                            0.4, -0.4, 0.5, -0.5, 0.6, -0.6};
static const double guard_cos[GUARD_N] = {0.99500416527802582, 0.99500416527802582, 0.98006657784124163, 0.98006657784124163, 0.95533648912560598, 0.95533648912560598, 0.9210609940028851, 0.9210609940028851, 0.87758256189037276, 0.87758256189037276, 0.82533561490967833, 0.82533561490967833};
#define GUARD_CHORD 0.59104041332267911 /* 2 sin(0.3): the chord of 0.6 rad per radius */
static const double guard_sin[GUARD_N] = {0.099833416646828155, -0.099833416646828155, 0.19866933079506122, -0.19866933079506122, 0.29552020666133955, -0.29552020666133955, 0.38941834230865052, -0.38941834230865052, 0.47942553860420301, -0.47942553860420301, 0.56464247339503537, -0.56464247339503537};

/* The angle of a contour point around the wheel where the road may hold another contact;
 * 0 if none.  At a contour point S the road lies est above S (its height above S times
 * the contact normal's nz: on the contact plane exactly the plane's distance, and then
 * est = est_plane) and the contact plane lies est_plane = rho + n.(A - S) above it.  A smooth road bends away from its
 * tangent plane by about kappa s^2 / 2 at a distance s, the contour by s^2 / (2 R): the
 * point is a candidate when the road covers more than half of the contour's gap to the
 * plane (est - est_plane > (rho - est_plane) / 2: the road bends up more than half as
 * much as the tyre, as at the foot of a step), which includes every point deeper than
 * rho. */
static int deeper_angle(const road_problem *pb, const road_state *st, double rho,
                        double *angle, double *tried, int ntried)
{
    /* A - S for the point S rotated by t about the spin axis through O (Rodrigues):
     * (1 - cos t) w - sin t (e x v), v = A - O, w = v - (e.v) e (v across the axis) */
    double best = -HUGE_VAL, zmax, w[3], nw, nx;
    axis_rotation rot;
    int k, found = 0, m, i;
    rotation_prepare(pb, st->a, &rot);
    for (i = 0; i < 3; i++)
        w[i] = rot.v[i] - rot.ev * pb->e[i];
    nw = dot3(st->n, w);
    nx = dot3(st->n, rot.exv);
    /* An upper bound on the road's height below all of them (mfmc_road_max_height; HUGE_VAL
     * where the road has none), within the chord 2 |w| sin(0.3) that a rotation by up to
     * 0.6 rad moves A; then, for a point beyond +-0.1 rad it does not reject, the bound of
     * the point's own tile (the two nearest points are nearly always evaluated).  A point
     * whose gap the road cannot cover even at that height is no candidate, and its road
     * height is not evaluated.  est <= the bound's est in floating point too (each
     * operation is monotone), so the points skipped are exactly ones the test below would
     * reject: the same result, fewer samples (rows contact 11.x). */
    zmax = mfmc_road_max_height(pb->road, st->a[0], st->a[1],
                                sqrt(dot3(w, w)) * GUARD_CHORD);
    for (k = 0; k < GUARD_N; k++) {
        double oc = 1.0 - guard_cos[k], sk = guard_sin[k], q[3], est, ep, zq, need;
        /* ep = rho + n.(A - S), the contact plane's height above S */
        ep = rho + (oc * nw - sk * nx);
        need = 0.5 * (rho - ep) + ROAD_DEEPER;
        q[2] = st->a[2] - (oc * w[2] - sk * rot.exv[2]);
        if ((zmax - q[2]) * st->n[2] - ep <= need)
            continue;
        for (m = 0; m < ntried; m++) /* a candidate already tried from this solution */
            if (tried[m] == guard_angle[k])
                break;
        if (m < ntried)
            continue;
        q[0] = st->a[0] - (oc * w[0] - sk * rot.exv[0]);
        q[1] = st->a[1] - (oc * w[1] - sk * rot.exv[1]);
        if (k >= 2 &&
            (mfmc_road_max_height(pb->road, q[0], q[1], 0.0) - q[2]) * st->n[2] - ep <= need)
            continue;
        (void)mfmc_road_height_cached(pb->road, q[0], q[1], pb->cache, &zq);
        est = (zq - q[2]) * st->n[2]; /* exact on the contact plane itself */
        if (est - ep > need && est > best) {
            best = est;
            *angle = guard_angle[k];
            found = 1;
        }
    }
    return found;
}

/*
 * The restart from a contour point: unknowns the contour parameters (theta about the spin
 * axis from the first solution's A, phi along the cross-section: u = a sin(phi), radial
 * distance d + b cos(phi)).  The line from the contour point X along its inward normal -N
 * meets the road at P; the residual is the road normal at P projected on the contour's two
 * tangents, zero when n(P) = -N: the same condition as R(x, y) = 0, in the tyre's smooth
 * coordinates, where Newton also reaches a contact on a steep flank that the road-position
 * iteration would leave for the flat below the wheel.
 */
typedef struct contour_frame {
    double w1[3], w2[3]; /* forward (xw) and down (-zc) of the first solution */
    double a, b, d;
} contour_frame;

/* X, N and the residual at (theta, phi); the road point in *p_out.  0 when the line does
 * not meet the road. */
static int contour_residual(const road_problem *pb, const contour_frame *f, double th,
                            double ph, double g[2], double p_out[3])
{
    double ct = cos(th), sth = sin(th), cp = cos(ph), sp = sin(ph), rh[3], t1[3], t2[3];
    double x[3], nn[3], l, t = 0.0, q[3], rr = f->d + f->b * cp, u = f->a * sp;
    mfmc_road_point rp;
    int i, k;
    for (i = 0; i < 3; i++) {
        rh[i] = ct * f->w2[i] + sth * f->w1[i];
        t1[i] = -sth * f->w2[i] + ct * f->w1[i];
        x[i] = pb->o[i] + u * pb->e[i] + rr * rh[i];
        nn[i] = -(sp / f->a * pb->e[i] + cp / f->b * rh[i]); /* inward normal */
        t2[i] = f->a * cp * pb->e[i] - f->b * sp * rh[i];
    }
    l = sqrt(dot3(nn, nn));
    for (i = 0; i < 3; i++)
        nn[i] /= l;
    {
        /* the first crossing of the road along x + t nn (t > 0 from below the road, t < 0
         * from above): Newton steps of at most 2 cm until the sign changes, then Newton
         * safeguarded by bisection inside the bracket */
        double f0, fz, fp, tl = 0.0, fl;
        for (i = 0; i < 3; i++)
            q[i] = x[i];
        (void)mfmc_road_eval(pb->road, q[0], q[1], &rp);
        f0 = fz = fl = rp.z - q[2];
        for (k = 0; k < 60 && fz != 0.0; k++) { /* 1.2 m along the line */
            double dt;
            fp = rp.dzdx * nn[0] + rp.dzdy * nn[1] - nn[2];
            dt = fabs(fp) > 1e-9 ? -fz / fp : (f0 > 0 ? 0.02 : -0.02);
            if ((dt > 0) != (f0 > 0)) /* never back */
                dt = f0 > 0 ? 0.02 : -0.02;
            if (dt > 0.02)
                dt = 0.02;
            else if (dt < -0.02)
                dt = -0.02;
            tl = t;
            fl = fz;
            t += dt;
            for (i = 0; i < 3; i++)
                q[i] = x[i] + t * nn[i];
            (void)mfmc_road_eval(pb->road, q[0], q[1], &rp);
            fz = rp.z - q[2];
            if (fabs(fz) < 1e-14)
                break;
            if ((fz > 0) != (f0 > 0)) { /* bracketed in [tl, t] */
                double lo = tl, hi = t, flo = fl;
                int b;
                for (b = 0; b < 60 && fabs(fz) >= 1e-14; b++) {
                    double tn;
                    fp = rp.dzdx * nn[0] + rp.dzdy * nn[1] - nn[2];
                    tn = fabs(fp) > 1e-12 ? t - fz / fp : 0.5 * (lo + hi);
                    if (!((tn > lo && tn < hi) || (tn < lo && tn > hi)))
                        tn = 0.5 * (lo + hi);
                    t = tn;
                    for (i = 0; i < 3; i++)
                        q[i] = x[i] + t * nn[i];
                    (void)mfmc_road_eval(pb->road, q[0], q[1], &rp);
                    fz = rp.z - q[2];
                    if ((fz > 0) == (flo > 0))
                        lo = t;
                    else
                        hi = t;
                    if (lo == hi)
                        break;
                }
                break;
            }
        }
        if (!(fabs(fz) < 1e-12))
            return 0;
    }
    l = sqrt(dot3(t2, t2));
    {
        double n[3] = {rp.nx, rp.ny, rp.nz};
        g[0] = dot3(n, t1);
        g[1] = dot3(n, t2) / l;
    }
    memcpy(p_out, q, sizeof q);
    return 1;
}

/* Newton's method on the contour parameters from (th, ph); the road point of the solution
 * in p.  1 converged, 0 not. */
static int contour_newton(const road_problem *pb, const contour_frame *f, double th,
                          double ph, double p[3])
{
    const double e = 1e-7;
    double g[2], gx[2], gy[2], q[3];
    int k;
    if (!contour_residual(pb, f, th, ph, g, p))
        return 0;
    for (k = 0; k < ROAD_FD_MAX; k++) {
        double j00, j01, j10, j11, dt = 0.0, dp = 0.0, len, lam = 1.0, nr = norm2(g), gt[2];
        int h, accepted = 0;
        if (nr < 1e-13)
            return 1;
        if (!contour_residual(pb, f, th + e, ph, gx, q) ||
            !contour_residual(pb, f, th, ph + e, gy, q))
            return 0;
        j00 = (gx[0] - g[0]) / e;
        j10 = (gx[1] - g[1]) / e;
        j01 = (gy[0] - g[0]) / e;
        j11 = (gy[1] - g[1]) / e;
        len = newton_step(j00, j01, j10, j11, g, 0.1, &dt, &dp);
        if (len < 0.0)
            return 0;
        {
            /* never step over a root of the circumferential residual: shorten the step to
             * the first sign change of g[0] along it, so that the solution nearest the
             * start (the flank the start looked at) is the one found */
            int m, nm = (int)ceil(fabs(dt) / 0.002);
            double gm[2];
            if (nm < 8)
                nm = 8;
            for (m = 1; m <= nm; m++) {
                double fr = (double)m / nm;
                if (!contour_residual(pb, f, th + fr * dt, ph + fr * dp, gm, q))
                    break;
                if ((gm[0] > 0.0) != (g[0] > 0.0) && fabs(g[0]) > 1e-13) {
                    double lo = (double)(m - 1) / nm, hi = fr;
                    int b;
                    for (b = 0; b < 40; b++) {
                        double mid = 0.5 * (lo + hi);
                        if (!contour_residual(pb, f, th + mid * dt, ph + mid * dp, gm, q))
                            break;
                        if ((gm[0] > 0.0) == (g[0] > 0.0))
                            lo = mid;
                        else
                            hi = mid;
                    }
                    lam = hi;
                    break;
                }
            }
        }
        for (h = 0; h < 12; h++, lam *= 0.5) {
            if (contour_residual(pb, f, th + lam * dt, ph + lam * dp, gt, q) &&
                norm2(gt) < nr) {
                accepted = 1;
                break;
            }
        }
        if (!accepted)
            return nr < 1e-11;
        th += lam * dt;
        ph += lam * dp;
        g[0] = gt[0];
        g[1] = gt[1];
        memcpy(p, q, sizeof q);
    }
    return norm2(g) < 1e-13;
}

/* A deeper solution than st, restarted from the contour point at angle th; 1 if found. */
static int restart(const road_problem *pb, const road_state *st, double th, road_state *alt,
                   int *iters)
{
    contour_frame f;
    double ph, p[3], ua, va;
    int i;
    if (pb->improved) {
        f.a = pb->g->a;
        f.b = pb->g->b;
    } else {
        f.a = f.b = pb->g->rt;
    }
    if (!(f.a > 0.0 && f.b > 0.0)) { /* the thin disc: restart the road-position iteration */
        double q[3];
        rotate_about_axis(pb, st->a, cos(th), sin(th), q);
        return newton(pb, q[0], q[1], alt, iters) >= 0;
    }
    f.d = mfmc_contact_lowest_point(pb->g, pb->improved, st->s, st->c, &ua, &va, NULL);
    for (i = 0; i < 3; i++) {
        f.w1[i] = st->xw[i];
        f.w2[i] = -st->zc[i];
    }
    ph = atan2(ua / f.a, -va / f.b);
    /* (th is measured as deeper_angle rotates: positive backwards, i.e. about +e) */
    if (!contour_newton(pb, &f, -th, ph, p))
        return 0;
    (*iters)++;
    /* the state of record at that road point; the road-position iteration may polish it
     * but not leave it (on a steep flank its basin is narrow) */
    if (!evaluate(pb, p[0], p[1], alt))
        return 0;
    {
        road_state pol;
        if (newton(pb, p[0], p[1], &pol, iters) == 1 &&
            fabs(pol.x - p[0]) + fabs(pol.y - p[1]) < 1e-6)
            *alt = pol;
    }
    return 1;
}

static int finite3(const double v[3])
{
    return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]);
}

/* The contact of a checked input (finite, the model resolved): c filled, MFMC_OK or the
 * error of a wheel lying flat.  name is the calling entry, for the message. */
static int find_contact(mfmc_tyre *t, const mfmc_road *road, const mfmc_options *opt,
                        const mfmc_setup *s, const mfmc_road_wheel_input *in, double el,
                        const char *name, mfmc_road_contact *c, mfmc_camber_known *k)
{
    road_problem pb;
    road_state st;
    mfmc_road_cache cache;
    double yw[3];
    int conv, iters = 0, restarts, flags = 0, i;

    /* empty (its polynomials are read only for the cell they were built for) */
    cache.grid = 0;
    cache.cell_u = cache.cell_v = 0.0;
    pb.cache = &cache;
    pb.road = road;
    pb.g = s->model == MFMC_MODEL_STANDARD ? &t->g_std : &t->g;
    pb.improved = s->model == MFMC_MODEL_IMPROVED;
    memcpy(pb.o, in->centre, sizeof pb.o);
    pb.e[0] = in->spin_axis[0] / el;
    pb.e[1] = in->spin_axis[1] / el;
    pb.e[2] = in->spin_axis[2] / el;

    {
        /* start where the contour touches a level road: A for n = z (6.6-6.8), one road
         * evaluation and one Newton step nearer than below the centre */
        double cz = sqrt(pb.e[0] * pb.e[0] + pb.e[1] * pb.e[1]), x0 = pb.o[0], y0 = pb.o[1];
        if (cz > 1e-9) {
            double ua, va, d = mfmc_contact_lowest_point(pb.g, pb.improved, pb.e[2], cz, &ua,
                                                         &va, NULL);
            /* zc = (z - (e.z) e) / |e x z|: its x, y components */
            double zx = -pb.e[2] * pb.e[0] / cz, zy = -pb.e[2] * pb.e[1] / cz;
            x0 += (va - d) * zx + ua * pb.e[0];
            y0 += (va - d) * zy + ua * pb.e[1];
        }
        conv = newton(&pb, x0, y0, &st, &iters);
    }
    /* The search for another contact can only trigger where the road bends up by more
     * than about half the tyre's circumferential curvature 1 / R0 (deeper_angle, with
     * 1 - cos(t) >= 0.97 t^2 / 2 for t <= 0.6): skipped, with the same result, on a road
     * whose bound says it never does. */
    if (mfmc_road_max_curvature(road) < 0.45 / pb.g->r0)
        restarts = 4;
    else
        restarts = 0;
    {
        /* up to four candidates, the most promising first; a deeper solution replaces the
         * current one and the search goes on from it */
        double tried[4];
        int ntried = 0;
        for (; conv >= 0 && restarts < 4; restarts++) {
            double th, rho = penetration(&st);
            road_state alt;
            if (!deeper_angle(&pb, &st, rho, &th, tried, ntried))
                break;
            tried[ntried++] = th;
            if (restart(&pb, &st, th, &alt, &iters) && penetration(&alt) > rho + 1e-9) {
                st = alt;
                conv = 1;
                ntried = 0;
                flags |= MFMC_ROAD_FLAG_RESTARTED;
            }
        }
    }
    if (conv == 0) {
        /* the road-position iteration failed (a steep flank below the wheel): the contour
         * iteration from the point it reached */
        road_state alt;
        if (restart(&pb, &st, 0.0, &alt, &iters)) {
            st = alt;
            conv = 1;
        }
    }
    if (conv < 0)
        return mfmc_fail(t, opt, MFMC_EDOMAIN, "%s: the spin axis is along the road normal "
                         "(the wheel lies flat on the road)", name);
    if (!conv)
        flags |= MFMC_ROAD_FLAG_UNCONVERGED;
    flags |= st.p.flags & MFMC_ROAD_FLAG_OUTSIDE;

    memset(c, 0, sizeof *c);
    c->point_p[0] = st.x;
    c->point_p[1] = st.y;
    c->point_p[2] = st.p.z;
    memcpy(c->point_a, st.a, sizeof c->point_a);
    memcpy(c->normal, st.n, sizeof c->normal);
    memcpy(c->x_axis, st.xw, sizeof c->x_axis);
    cross3(st.n, st.xw, yw);
    memcpy(c->y_axis, yw, sizeof c->y_axis);
    c->rho = penetration(&st);
    {
        double d[3] = {pb.o[0] - st.x, pb.o[1] - st.y, pb.o[2] - st.p.z};
        c->h = dot3(st.n, d);
    }
    c->gamma = vm_atan(st.s / st.c); /* = atan2(s, c): c > 1e-9 (evaluate) */
    /* the flat pipeline takes the camber's sine and cosine and A as formed here (the
     * same values to rounding as from gamma: s^2 + c^2 = 1) */
    k->s = st.s;
    k->co = st.c;
    k->ua = st.ua;
    k->va = st.va;
    c->vx = dot3(in->velocity, st.xw);
    c->vy = dot3(in->velocity, yw);
    c->dhdt = dot3(in->velocity, st.n);
    c->mu = st.p.mu;
    c->iterations = iters;
    c->flags = flags;
    for (i = 0; i < 3; i++) /* C = O - Rl zc on the contact plane, Rl = h / cos(gamma) */
        c->point_c[i] = pb.o[i] - c->h / st.c * st.zc[i];
    return MFMC_OK;
}

/* The checks of both entries; MFMC_OK with the setup and the spin axis's length. */
static int check_input(mfmc_tyre *t, const mfmc_road *road, const mfmc_options *opt,
                       const mfmc_road_wheel_input *in, int have_out, const char *name,
                       mfmc_setup *s, double *el)
{
    if (!road || !in || !have_out)
        return mfmc_fail(t, opt, MFMC_EINVAL, "%s: NULL road, input or output", name);
    if (!finite3(in->centre) || !finite3(in->spin_axis) || !finite3(in->velocity) ||
        !isfinite(in->omega) || !isfinite(in->phit) || !isfinite(in->pressure) ||
        (in->transient && !(isfinite(in->u) && isfinite(in->v))))
        return mfmc_fail(t, opt, MFMC_EDOMAIN, "%s: an input is NaN or Inf", name);
    *el = sqrt(dot3(in->spin_axis, in->spin_axis));
    if (!(*el > 1e-12) || !isfinite(*el))
        return mfmc_fail(t, opt, MFMC_EDOMAIN, "%s: the spin axis has length %g", name, *el);
    return mfmc_eval_resolve(t, opt, s);
}

/* The status of a contact's own flags. */
static int contact_status(int flags)
{
    return (flags & (MFMC_ROAD_FLAG_UNCONVERGED | MFMC_ROAD_FLAG_OUTSIDE)) ? MFMC_WARNING
                                                                             : MFMC_OK;
}

int mfmc_road_contact_find(mfmc_tyre *t, const mfmc_road *road, const mfmc_options *opt,
                           const mfmc_road_wheel_input *in, mfmc_road_contact *contact)
{
    static const char name[] = "mfmc_road_contact_find";
    mfmc_setup s;
    mfmc_road_contact c;
    mfmc_camber_known k;
    double el;
    int rc;
    if (!t)
        return MFMC_EINVAL;
    rc = check_input(t, road, opt, in, contact != NULL, name, &s, &el);
    if (rc == MFMC_OK)
        rc = find_contact(t, road, opt, &s, in, el, name, &c, &k);
    if (rc != MFMC_OK)
        return rc;
    *contact = c;
    return contact_status(c.flags);
}

/*
 * The tyre at the road friction mu: MF-Tyre scales the friction coefficients with the
 * road's -- the scaling factors LMUX, LMUY times mu (Pacejka, Tire and Vehicle Dynamics,
 * 3rd ed., section 4.3.2: lambda_mu, "road friction"), as the STI applies its road's
 * friction (src/sti/sti.c at_friction, which rebuilds its handle with LMUX mu, LMUY mu).
 * A copy of the handle with the two scaling factors multiplied and the constants derived
 * from them re-derived the way mfmc_tyre_create derives them (tyre.c: mfmc_mf6_prepare,
 * mfmc_mc_prepare; nothing else of the handle depends on LMUX, LMUY), so the result is
 * that of a handle created with LMUX mu, LMUY mu.  Returns MFMC_OK or the preparation's
 * error (not expected: mu > 0 keeps every requirement on LMUX, LMUY).
 */
static int tyre_at_friction(const mfmc_tyre *t, double mu, mfmc_tyre *out)
{
    int st;
    *out = *t;
    out->p.LMUX *= mu;
    out->p.LMUY *= mu;
    if (out->family == MFMC_FAMILY_MC)
        st = mfmc_mc_prepare(&out->mc, &out->p, out->errmsg, sizeof out->errmsg);
    else
        st = mfmc_mf6_prepare(&out->mf6, &out->p, out->errmsg, sizeof out->errmsg);
    return st;
}

int mfmc_eval_wheel_road(mfmc_tyre *t, const mfmc_road *road, const mfmc_options *opt,
                         const mfmc_road_wheel_input *in, mfmc_road_contact *contact,
                         mfmc_result *out)
{
    static const char name[] = "mfmc_eval_wheel_road";
    mfmc_setup s;
    mfmc_wheel_input wi;
    mfmc_road_contact c;
    mfmc_camber_known k;
    double el;
    int rc;

    if (!t)
        return MFMC_EINVAL;
    rc = check_input(t, road, opt, in, out != NULL, name, &s, &el);
    if (rc == MFMC_OK && in->pressure < 0.0)
        rc = mfmc_fail(t, opt, MFMC_EDOMAIN, "%s: pressure %g Pa is negative", name,
                       in->pressure);
    if (rc == MFMC_OK)
        rc = find_contact(t, road, opt, &s, in, el, name, &c, &k);
    if (rc != MFMC_OK)
        return rc;
    if (!(isfinite(c.h) && isfinite(c.dhdt) && isfinite(c.vx) && isfinite(c.vy)))
        return mfmc_fail(t, opt, MFMC_EDOMAIN, "%s: the wheel state on the contact plane is "
                         "not finite", name);
    if (!(fabs(c.gamma) <= MFMC_GAMMA_MAX))
        return mfmc_fail(t, opt, MFMC_EDOMAIN, "%s: the camber relative to the road at the "
                         "contact (%.6g, %.6g) is %g rad, beyond +-89.5 degrees (the wheel "
                         "lies nearly flat on the local road)", name, c.point_p[0],
                         c.point_p[1], c.gamma);
    memset(&wi, 0, sizeof wi);
    wi.h = c.h;
    wi.dhdt = c.dhdt;
    wi.gamma = c.gamma;
    wi.vx = c.vx;
    wi.vy = c.vy;
    wi.omega = in->omega;
    wi.phit = in->phit;
    wi.pressure = in->pressure;
    wi.transient = in->transient;
    wi.u = in->u;
    wi.v = in->v;
    /* the flat pipeline of mfmc_eval_wheel on the contact plane, for the setup resolved and
     * the inputs checked above (not again); out is written only when it succeeds */
    if (c.mu != 1.0) {
        /* the road's friction scales the tyre's (tyre_at_friction) */
        mfmc_tyre tm;
        rc = tyre_at_friction(t, c.mu, &tm);
        if (rc != MFMC_OK)
            return mfmc_fail(t, opt, rc, "%s: the road friction %g: %s", name, c.mu,
                             tm.errmsg);
        rc = mfmc_eval_wheel_checked(&tm, &s, &wi, &k, out);
        if (rc != MFMC_OK && rc != MFMC_WARNING) {
            if (!(opt && opt->errbuf))
                memcpy(t->errmsg, tm.errmsg, sizeof t->errmsg);
            return rc;
        }
    } else {
        rc = mfmc_eval_wheel_checked(t, &s, &wi, &k, out);
        if (rc != MFMC_OK && rc != MFMC_WARNING)
            return rc;
    }
    if (c.flags & MFMC_ROAD_FLAG_UNCONVERGED)
        out->flags |= MFMC_FLAG_UNCONVERGED;
    if (contact_status(c.flags) == MFMC_WARNING)
        rc = MFMC_WARNING;
    if (contact)
        *contact = c;
    return rc;
}
