/*
 * batch.c -- structure-of-arrays evaluation of many points (mfmc/batch.h).
 *
 * Results are bit-identical to the scalar calls.  Two families run vectorised, a block of
 * points at a time, through kernels that compile the scalar path's own source as one
 * inlined loop body (mf6.h explains how, vmath.h supplies transcendental functions that
 * vectorise and round like their scalar selves):
 *   - the standard model of an MF 5.2 / 6.1 tyre, use modes 111 and 121, steady state and
 *     wheel level with steady-state slips (mf6_batch.c; at the wheel level the contact,
 *     load, Re and slips are formed point by point here, mfmc_wheel_geometry);
 *   - a FITTYP 97 tyre in the legacy or improved model, steady state and wheel level with
 *     steady-state slips (mc_batch.c): the whole point, from the inputs to the mirrored and
 *     sanitised result, without the MF-Swift step of (6.10).
 * Their results come back as block arrays (mfmc_mf6_block_out), copied out field by
 * field.  Every other case, and every point a kernel hands back (an input error, a value
 * the sanitiser replaced, an unconverged RE-4), runs the scalar call mfmc_eval_steady /
 * mfmc_eval_wheel.  The wanted output fields are listed once per call so the scatter does
 * not test every field of every point.
 */
#include <stddef.h>
#include <string.h>

#include "mfmc/batch.h"
#include "result.h"
#include "stages.h"

/* The field enumeration mirrors the doubles of mfmc_result from fx to pressure_used. */
_Static_assert(offsetof(mfmc_result, pressure_used) - offsetof(mfmc_result, fx) ==
                   (MFMC_FIELD_COUNT - 1) * sizeof(double),
               "mfmc_field must list every double of mfmc_result");
_Static_assert(offsetof(mfmc_result, kxk) - offsetof(mfmc_result, fx) ==
                   MFMC_FIELD_KXK * sizeof(double),
               "mfmc_field order must follow mfmc_result");
_Static_assert(offsetof(mfmc_result, h) - offsetof(mfmc_result, fx) ==
                   MFMC_FIELD_H * sizeof(double),
               "mfmc_field order must follow mfmc_result");
/* The block results of the kernel hold field f at element f * MFMC_MF6_BLOCK. */
#define MFMC_COUNT_FIELD(f) +1
_Static_assert(0 MFMC_RESULT_DOUBLES(MFMC_COUNT_FIELD) == MFMC_FIELD_COUNT,
               "MFMC_RESULT_DOUBLES must list every double of mfmc_result");
#undef MFMC_COUNT_FIELD
_Static_assert(offsetof(mfmc_mf6_block_out, kxk) ==
                   MFMC_FIELD_KXK * MFMC_MF6_BLOCK * sizeof(double),
               "mfmc_mf6_block_out must follow mfmc_result");
_Static_assert(offsetof(mfmc_mf6_block_out, pressure_used) ==
                   MFMC_FIELD_PRESSURE_USED * MFMC_MF6_BLOCK * sizeof(double),
               "mfmc_mf6_block_out must follow mfmc_result");

static const char *const field_names[MFMC_FIELD_COUNT] = {
    "fx", "fy", "fz", "mx", "my", "mz", "kappa", "alpha", "gamma", "phit", "vx", "pressure",
    "re", "rho", "two_a", "t", "mux", "muy", "omega", "rl", "two_b", "mzr", "cx", "cy", "cz",
    "kya", "sigmax", "sigmay", "ikya", "kxk", "fxc", "fyc", "fzc", "mxc", "myc", "mzc", "myt",
    "mzt", "reo", "ua", "va", "ya", "h", "r_transfer", "fr", "du_dt", "dv_dt", "fz_used",
    "kappa_used", "alpha_used", "gamma_used", "pressure_used"};

const char *mfmc_field_name(int f)
{
    return (f >= 0 && f < MFMC_FIELD_COUNT) ? field_names[f] : NULL;
}

double mfmc_result_field(const mfmc_result *r, int f)
{
    if (!r || f < 0 || f >= MFMC_FIELD_COUNT)
        return 0.0;
    return (&r->fx)[f];
}

/* The wanted fields of out, listed once so the scatter does not test every field. */
typedef struct wanted {
    int n;
    int id[MFMC_FIELD_COUNT];
} wanted;

static void list_wanted(const mfmc_batch_out *out, wanted *w)
{
    w->n = 0;
    for (int f = 0; f < MFMC_FIELD_COUNT; f++)
        if (out->field[f])
            w->id[w->n++] = f;
}

static void scatter(const mfmc_batch_out *out, const wanted *w, size_t i, int st,
                    const mfmc_result *r)
{
    if (out->status)
        out->status[i] = st;
    if (st != MFMC_OK && st != MFMC_WARNING)
        return;
    for (int k = 0; k < w->n; k++)
        out->field[w->id[k]][i] = (&r->fx)[w->id[k]];
    if (out->flags)
        out->flags[i] = r->flags;
}

/* Scalar results of a block of points (one call each) into the caller's arrays, field by
 * field, for the same reason as copy_out below; points that failed are left untouched. */
typedef struct scalar_block {
    mfmc_result r[MFMC_MF6_BLOCK];
    int st[MFMC_MF6_BLOCK];
} scalar_block;

static int status_ok(int st) { return st == MFMC_OK || st == MFMC_WARNING; }

static void scalar_copy_out(const mfmc_batch_out *out, const wanted *w, const scalar_block *b,
                            size_t i0, size_t m)
{
    int all = 1;
    for (size_t j = 0; j < m; j++)
        all &= status_ok(b->st[j]);
    for (int k = 0; k < w->n; k++) {
        const int f = w->id[k];
        double *dst = out->field[f] + i0;
        if (all) {
            for (size_t j = 0; j < m; j++)
                dst[j] = (&b->r[j].fx)[f];
        } else {
            for (size_t j = 0; j < m; j++)
                if (status_ok(b->st[j]))
                    dst[j] = (&b->r[j].fx)[f];
        }
    }
    for (size_t j = 0; j < m; j++) {
        if (out->status)
            out->status[i0 + j] = b->st[j];
        if (out->flags && status_ok(b->st[j]))
            out->flags[i0 + j] = b->r[j].flags;
    }
}

/* Fold one point's status into the batch's (OK < WARNING < the first error). */
static void fold(int *total, size_t *nfail, int st)
{
    if (st == MFMC_OK)
        return;
    if (st == MFMC_WARNING) {
        if (*total == MFMC_OK)
            *total = MFMC_WARNING;
        return;
    }
    if (*total == MFMC_OK || *total == MFMC_WARNING)
        *total = st;
    (*nfail)++;
}

static double opt_at(const double *a, size_t i) { return a ? a[i] : 0.0; }

/* The scalar input of point i. */
static void steady_input_at(const mfmc_steady_batch *in, size_t i, mfmc_steady_input *p)
{
    memset(p, 0, sizeof *p);
    p->fz = in->fz[i];
    p->kappa = in->kappa[i];
    p->alpha = in->alpha[i];
    p->gamma = in->gamma[i];
    p->vx = in->vx[i];
    p->phit = opt_at(in->phit, i);
    p->pressure = opt_at(in->pressure, i);
    p->omega = opt_at(in->omega, i);
    p->has_omega = in->omega != NULL;
}

/* Point i through the scalar call. */
static int steady_scalar(mfmc_tyre *t, const mfmc_options *opt, const mfmc_steady_batch *in,
                         size_t i, mfmc_result *r)
{
    mfmc_steady_input p;
    steady_input_at(in, i, &p);
    return mfmc_eval_steady(t, opt, &p, r);
}

/* Whether a call's points go through a vectorised kernel: mc_batch.c for a FITTYP 97 tyre
 * in either thesis model, mf6_batch.c for the MF 5.2/6.1 standard model in use modes 111
 * and 121; in both cases the call's options must resolve. */
static int steady_vectorised(mfmc_tyre *t, const mfmc_options *opt, mfmc_setup *s)
{
    if (t->family == MFMC_FAMILY_MC)
        return mfmc_mc_block_available(t->cpu_level) &&
               mfmc_eval_resolve(t, opt, s) == MFMC_OK;
    if (t->family != MFMC_FAMILY_MF52 && t->family != MFMC_FAMILY_MF61)
        return 0;
    if (!mfmc_mf6_steady_block_available(t->cpu_level))
        return 0;
    if (mfmc_eval_resolve(t, opt, s) != MFMC_OK)
        return 0; /* every point fails in the scalar call, with its message */
    /* use modes 111 and 121: with the input limits and without turn slip */
    return s->model == MFMC_MODEL_STANDARD && s->use_mode / 100 == 1 && s->use_mode % 10 == 1;
}

/* The block's lanes of an input array: elements i0 ... i0 + m - 1, the lanes past the end
 * repeating the last point (the kernel always runs a whole block); an optional array that is
 * NULL gives 0.  Copied array by array, not point by point: one sequential stream each. */
static void gather(const double *a, size_t i0, size_t m, double *lane)
{
    if (!a) {
        memset(lane, 0, MFMC_MF6_BLOCK * sizeof *lane);
        return;
    }
    memcpy(lane, a + i0, m * sizeof *lane);
    for (size_t j = m; j < MFMC_MF6_BLOCK; j++)
        lane[j] = a[i0 + m - 1];
}

/*
 * The kernel's results of a block into the caller's arrays, field by field: each field is
 * one sequential run of m stores (a memcpy when every lane is kept).  Storing point by
 * point instead, 47 or more stores to arrays a whole number of pages apart (what malloc
 * returns for 128 KiB or more) land in the same cache sets, and that copy had cost more
 * than the kernel.  Lanes not kept (keep[j] = 0) are left untouched.
 */
static void copy_out(const mfmc_batch_out *out, const wanted *w, const mfmc_mf6_block_out *o,
                     size_t i0, size_t m, const int *keep, int all)
{
    for (int k = 0; k < w->n; k++) {
        const double *src = &o->fx[0] + (size_t)w->id[k] * MFMC_MF6_BLOCK;
        double *dst = out->field[w->id[k]] + i0;
        if (all) {
            memcpy(dst, src, m * sizeof *dst);
        } else {
            for (size_t j = 0; j < m; j++)
                if (keep[j])
                    dst[j] = src[j];
        }
    }
    for (size_t j = 0; j < m; j++) {
        if (!keep[j])
            continue;
        /* evaluate.c, finish_in_place(): the status from the flags */
        if (out->status)
            out->status[i0 + j] = mfmc_result_status(o->flags[j]);
        if (out->flags)
            out->flags[i0 + j] = o->flags[j];
    }
}

/* Points [i0, i0 + m) through the kernel; the points it hands back through the scalar call. */
static void steady_block(mfmc_tyre *t, const mfmc_options *opt, const mfmc_setup *s,
                         const mfmc_steady_batch *in, size_t i0, size_t m,
                         const mfmc_batch_out *out, const wanted *w, int *total,
                         size_t *fails)
{
    mfmc_mf6_block_in b;
    mfmc_mf6_block_out o;
    int keep[MFMC_MF6_BLOCK];
    int all = 1;

    gather(in->fz, i0, m, b.fz);
    gather(in->kappa, i0, m, b.kappa);
    gather(in->alpha, i0, m, b.alpha);
    gather(in->gamma, i0, m, b.gamma);
    gather(in->vx, i0, m, b.vx);
    gather(in->phit, i0, m, b.phit);
    gather(in->pressure, i0, m, b.pressure);
    gather(in->omega, i0, m, b.omega);
    for (size_t j = 0; j < MFMC_MF6_BLOCK; j++)
        b.has_omega[j] = in->omega != NULL;
    if (t->family == MFMC_FAMILY_MC)
        mfmc_mc_steady_block(t->cpu_level, &t->mc, &t->p, &t->g,
                             s->model == MFMC_MODEL_IMPROVED, s->use_mode / 100 == 1,
                             s->mirror, &b, &o);
    else
        mfmc_mf6_steady_block(t->cpu_level, &t->mf6, &t->p, t->family, s->use_mode,
                              s->mirror, &b, &o);
    for (size_t j = 0; j < m; j++) {
        if (t->family == MFMC_FAMILY_MC) {
            /* the motorcycle kernel has run the point checks (its lane's status) */
            keep[j] = o.status[j] == MFMC_OK && !o.sanitised[j];
        } else {
            mfmc_steady_input p;
            memset(&p, 0, sizeof p);
            p.fz = b.fz[j];
            p.kappa = b.kappa[j];
            p.alpha = b.alpha[j];
            p.gamma = b.gamma[j];
            p.vx = b.vx[j];
            p.phit = b.phit[j];
            p.pressure = b.pressure[j];
            p.omega = b.omega[j];
            p.has_omega = b.has_omega[j];
            keep[j] = mfmc_steady_input_ok(&p) && !o.sanitised[j] &&
                      !(o.flags[j] & MFMC_FLAG_UNCONVERGED);
        }
        all &= keep[j];
    }
    copy_out(out, w, &o, i0, m, keep, all);
    /* the statuses in point order (the batch's status is its first error); the points the
     * kernel handed back through the scalar call */
    for (size_t j = 0; j < m; j++) {
        mfmc_result r;
        int st;
        if (keep[j]) {
            fold(total, fails, mfmc_result_status(o.flags[j]));
            continue;
        }
        st = steady_scalar(t, opt, in, i0 + j, &r);
        scatter(out, w, i0 + j, st, &r);
        fold(total, fails, st);
    }
}

/* The scalar input of wheel-state point i. */
static void wheel_input_at(const mfmc_wheel_batch *in, size_t i, mfmc_wheel_input *p)
{
    memset(p, 0, sizeof *p);
    p->h = in->h[i];
    p->dhdt = opt_at(in->dhdt, i);
    p->gamma = in->gamma[i];
    p->vx = in->vx[i];
    p->vy = in->vy[i];
    p->omega = in->omega[i];
    p->phit = opt_at(in->phit, i);
    p->pressure = opt_at(in->pressure, i);
    p->transient = in->u != NULL;
    p->u = opt_at(in->u, i);
    p->v = opt_at(in->v, i);
}

int mfmc_eval_steady_batch(mfmc_tyre *t, const mfmc_options *opt, size_t n,
                           const mfmc_steady_batch *in, const mfmc_batch_out *out,
                           size_t *nfail)
{
    mfmc_setup s;
    wanted w;
    size_t fails = 0;
    int total = MFMC_OK;

    if (nfail)
        *nfail = 0;
    if (!t)
        return MFMC_EINVAL;
    if (!in || !out || (n > 0 && (!in->fz || !in->kappa || !in->alpha || !in->gamma ||
                                   !in->vx)))
        return mfmc_fail(t, opt, MFMC_EINVAL, "mfmc_eval_steady_batch: NULL inputs, outputs or "
                                         "required input array (fz, kappa, alpha, gamma, vx)");
    list_wanted(out, &w);
    if (steady_vectorised(t, opt, &s)) {
        for (size_t i0 = 0; i0 < n; i0 += MFMC_MF6_BLOCK)
            steady_block(t, opt, &s, in, i0, n - i0 < MFMC_MF6_BLOCK ? n - i0 : MFMC_MF6_BLOCK,
                         out, &w, &total, &fails);
    } else {
        scalar_block b;
        for (size_t i0 = 0; i0 < n; i0 += MFMC_MF6_BLOCK) {
            size_t m = n - i0 < MFMC_MF6_BLOCK ? n - i0 : MFMC_MF6_BLOCK;
            for (size_t j = 0; j < m; j++) {
                b.st[j] = steady_scalar(t, opt, in, i0 + j, &b.r[j]);
                fold(&total, &fails, b.st[j]);
            }
            scalar_copy_out(out, &w, &b, i0, m);
        }
    }
    if (nfail)
        *nfail = fails;
    return total;
}


/* Whether a wheel-level call's points go through a vectorised kernel: as for the steady
 * state, with steady-state slips; for the motorcycle form without the MF-Swift step of
 * (6.10) (Q_V2, Q_FCX, Q_FCY all 0, or the legacy model, whose vertical law has none),
 * which the kernel does not take (the published motorcycle sets leave it out). */
static int wheel_vectorised(mfmc_tyre *t, const mfmc_options *opt,
                            const mfmc_wheel_batch *in, mfmc_setup *s)
{
    if (in->u != NULL || !steady_vectorised(t, opt, s))
        return 0;
    return t->family != MFMC_FAMILY_MC || s->model == MFMC_MODEL_LEGACY ||
           (t->p.Q_V2 == 0.0 && t->p.Q_FCX == 0.0 && t->p.Q_FCY == 0.0);
}

/* A wheel-level block's kernel results into the caller's arrays (copy_out), in point order
 * the statuses and the points not kept (keep[j] = 0) through the scalar call. */
static void wheel_block_out(mfmc_tyre *t, const mfmc_options *opt, const mfmc_wheel_batch *in,
                            size_t i0, size_t m, const mfmc_batch_out *out, const wanted *w,
                            const mfmc_mf6_block_out *o, const int *keep, int all,
                            int *total, size_t *fails)
{
    copy_out(out, w, o, i0, m, keep, all);
    for (size_t j = 0; j < m; j++) {
        mfmc_wheel_input p;
        mfmc_result r;
        int st;
        if (keep[j]) {
            fold(total, fails, mfmc_result_status(o->flags[j]));
            continue;
        }
        wheel_input_at(in, i0 + j, &p);
        st = mfmc_eval_wheel(t, opt, &p, &r);
        scatter(out, w, i0 + j, st, &r);
        fold(total, fails, st);
    }
}

/* Wheel-state points [i0, i0 + m) of a motorcycle tyre through its kernel (mc_batch.c),
 * the whole point vectorised; the points it hands back through the scalar call. */
static void mc_wheel_block(mfmc_tyre *t, const mfmc_options *opt, const mfmc_setup *s,
                           const mfmc_wheel_batch *in, size_t i0, size_t m,
                           const mfmc_batch_out *out, const wanted *w, int *total,
                           size_t *fails)
{
    mfmc_mc_wheel_block_in b;
    mfmc_mf6_block_out o;
    int keep[MFMC_MF6_BLOCK];
    int all = 1;

    gather(in->h, i0, m, b.h);
    gather(in->dhdt, i0, m, b.dhdt);
    gather(in->gamma, i0, m, b.gamma);
    gather(in->vx, i0, m, b.vx);
    gather(in->vy, i0, m, b.vy);
    gather(in->omega, i0, m, b.omega);
    gather(in->phit, i0, m, b.phit);
    gather(in->pressure, i0, m, b.pressure);
    mfmc_mc_wheel_block(t->cpu_level, &t->mc, &t->p, &t->g, s->model == MFMC_MODEL_IMPROVED,
                        s->use_mode / 100 == 1, s->mirror, &b, &o);
    for (size_t j = 0; j < m; j++) {
        /* the kernel has run the point checks (its lane's status) */
        keep[j] = o.status[j] == MFMC_OK && !o.sanitised[j];
        all &= keep[j];
    }
    wheel_block_out(t, opt, in, i0, m, out, w, &o, keep, all, total, fails);
}

/* Wheel-state points [i0, i0 + m) of an MF 5.2/6.1 tyre through its kernel (mf6_batch.c):
 * their geometry and load point by point (mfmc_wheel_geometry), the rest a block at a
 * time; the points the kernel hands back through the scalar call. */
static void wheel_block(mfmc_tyre *t, const mfmc_options *opt, const mfmc_setup *s,
                        const mfmc_wheel_batch *in, size_t i0, size_t m,
                        const mfmc_batch_out *out, const wanted *w, int *total, size_t *fails)
{
    mfmc_mf6_wheel_block_in b;
    mfmc_mf6_block_out o;
    int ok[MFMC_MF6_BLOCK], keep[MFMC_MF6_BLOCK];
    int all = 1;

    for (size_t j = 0; j < MFMC_MF6_BLOCK; j++) {
        mfmc_wheel_input p;
        mfmc_wheel_state g;
        if (j >= m) {
            /* the lanes past the end repeat the last point */
#define MFMC_REPEAT_LANE(f) b.f[j] = b.f[m - 1];
            MFMC_REPEAT_LANE(fz) MFMC_REPEAT_LANE(cz) MFMC_REPEAT_LANE(re)
            MFMC_REPEAT_LANE(kappa) MFMC_REPEAT_LANE(alpha) MFMC_REPEAT_LANE(gamma)
            MFMC_REPEAT_LANE(vx) MFMC_REPEAT_LANE(phit) MFMC_REPEAT_LANE(pressure)
            MFMC_REPEAT_LANE(omega) MFMC_REPEAT_LANE(rho) MFMC_REPEAT_LANE(rl)
            MFMC_REPEAT_LANE(reo) MFMC_REPEAT_LANE(ua) MFMC_REPEAT_LANE(va)
            MFMC_REPEAT_LANE(ya) MFMC_REPEAT_LANE(h) MFMC_REPEAT_LANE(sin_gamma)
            MFMC_REPEAT_LANE(cos_gamma) MFMC_REPEAT_LANE(swift)
#undef MFMC_REPEAT_LANE
            continue;
        }
        wheel_input_at(in, i0 + j, &p);
        /* (a point that fails its checks gets a lane all the same, whose result is not
         * used: the kernel's arithmetic is harmless on any double) */
        ok[j] = mfmc_wheel_input_ok(&p);
        mfmc_wheel_geometry(t, s, &p, NULL, &g);
        b.fz[j] = g.fz;
        b.cz[j] = g.cz;
        b.re[j] = g.re;
        b.kappa[j] = g.sl.kappa;
        b.alpha[j] = g.sl.alpha;
        b.gamma[j] = g.gamma;
        b.vx[j] = p.vx;
        b.phit[j] = g.phit;
        b.pressure[j] = p.pressure;
        b.omega[j] = p.omega;
        b.rho[j] = g.c.rho;
        b.rl[j] = g.c.rl;
        b.reo[j] = g.c.reo;
        b.ua[j] = g.c.ua;
        b.va[j] = g.c.va;
        b.ya[j] = g.c.ya;
        b.h[j] = g.c.h;
        b.sin_gamma[j] = g.c.sin_gamma;
        b.cos_gamma[j] = g.c.cos_gamma;
        b.swift[j] = g.swift;
    }
    mfmc_mf6_wheel_block(t->cpu_level, &t->mf6, &t->p, t->family, s->use_mode, s->mirror,
                         &b, &o);
    for (size_t j = 0; j < m; j++) {
        keep[j] = ok[j] && (o.status[j] == MFMC_OK || o.status[j] == MFMC_WARNING) &&
                  !o.sanitised[j] && !(o.flags[j] & MFMC_FLAG_UNCONVERGED);
        all &= keep[j];
    }
    wheel_block_out(t, opt, in, i0, m, out, w, &o, keep, all, total, fails);
}

int mfmc_eval_wheel_batch(mfmc_tyre *t, const mfmc_options *opt, size_t n,
                          const mfmc_wheel_batch *in, const mfmc_batch_out *out,
                          size_t *nfail)
{
    mfmc_setup s;
    wanted w;
    scalar_block b;
    size_t fails = 0;
    int total = MFMC_OK;

    if (nfail)
        *nfail = 0;
    if (!t)
        return MFMC_EINVAL;
    if (!in || !out || (n > 0 && (!in->h || !in->gamma || !in->vx || !in->vy || !in->omega)))
        return mfmc_fail(t, opt, MFMC_EINVAL, "mfmc_eval_wheel_batch: NULL inputs, outputs or "
                                         "required input array (h, gamma, vx, vy, omega)");
    if ((in->u == NULL) != (in->v == NULL))
        return mfmc_fail(t, opt, MFMC_EINVAL, "mfmc_eval_wheel_batch: give both u and v "
                                         "(transient) or neither (steady-state slips)");
    list_wanted(out, &w);
    if (wheel_vectorised(t, opt, in, &s)) {
        for (size_t i0 = 0; i0 < n; i0 += MFMC_MF6_BLOCK) {
            size_t m = n - i0 < MFMC_MF6_BLOCK ? n - i0 : MFMC_MF6_BLOCK;
            if (t->family == MFMC_FAMILY_MC)
                mc_wheel_block(t, opt, &s, in, i0, m, out, &w, &total, &fails);
            else
                wheel_block(t, opt, &s, in, i0, m, out, &w, &total, &fails);
        }
        if (nfail)
            *nfail = fails;
        return total;
    }
    for (size_t i0 = 0; i0 < n; i0 += MFMC_MF6_BLOCK) {
        size_t m = n - i0 < MFMC_MF6_BLOCK ? n - i0 : MFMC_MF6_BLOCK;
        for (size_t j = 0; j < m; j++) {
            mfmc_wheel_input p;
            wheel_input_at(in, i0 + j, &p);
            b.st[j] = mfmc_eval_wheel(t, opt, &p, &b.r[j]);
            fold(&total, &fails, b.st[j]);
        }
        scalar_copy_out(out, &w, &b, i0, m);
    }
    if (nfail)
        *nfail = fails;
    return total;
}
