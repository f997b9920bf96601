/*
 * axes.c -- transformations between the W, C and T axes (thesis Appendix C.3 and
 * section 6.1.2).  R is the distance from the wheel centre O to the contact point C along
 * -zc: Rl in the legacy model, R0 in the improved one.
 */
#include <math.h>

#include "mfmc/axes.h"
#include "rotate.h"

static int wrench_finite(const mfmc_wrench *w)
{
    return isfinite(w->fx) && isfinite(w->fy) && isfinite(w->fz) && isfinite(w->mx) &&
           isfinite(w->my) && isfinite(w->mz);
}

int mfmc_axes_w_to_c(const mfmc_wrench *w, double gamma, double r, mfmc_wrench *c)
{
    if (!w || !c)
        return MFMC_EINVAL;
    if (!wrench_finite(w) || !isfinite(gamma) || !isfinite(r))
        return MFMC_EDOMAIN;
    mfmc_rotate_w_to_c(w, sin(gamma), cos(gamma), r, c); /* (C.28-C.33) */
    return MFMC_OK;
}

int mfmc_axes_c_to_w(const mfmc_wrench *c, double gamma, double r, mfmc_wrench *w)
{
    double s, co, myr;
    mfmc_wrench o;
    if (!w || !c)
        return MFMC_EINVAL;
    if (!wrench_finite(c) || !isfinite(gamma) || !isfinite(r))
        return MFMC_EDOMAIN;
    s = sin(gamma);
    co = cos(gamma);
    myr = c->my + c->fx * r;
    o.fx = c->fx;                        /* (C.18) */
    o.fy = c->fy * co - c->fz * s;       /* (C.19) */
    o.fz = c->fy * s + c->fz * co;       /* (C.20) */
    o.mx = c->mx - c->fy * r;            /* (C.21) */
    o.my = myr * co - c->mz * s;         /* (C.22) */
    o.mz = myr * s + c->mz * co;         /* (C.23) */
    *w = o;
    return MFMC_OK;
}

int mfmc_axes_c_to_w_legacy(const mfmc_wrench *c, double gamma, double r, double fr,
                            mfmc_wrench *w)
{
    mfmc_wrench o;
    mfmc_wrench cc;
    double co;
    if (!w || !c)
        return MFMC_EINVAL;
    if (!isfinite(fr))
        return MFMC_EDOMAIN;
    cc = *c;
    cc.my = 0.0;
    {
        int st = mfmc_axes_c_to_w(&cc, gamma, r, &o);
        if (st != MFMC_OK)
            return st;
    }
    co = cos(gamma);
    if (!(fabs(co) > 1e-12))
        return MFMC_EDOMAIN;
    o.my = -o.fz * fr * r;                     /* (C.24): Myw = -Fzw fr R */
    o.mz = c->mz / co + o.my * tan(gamma);     /* (C.27) */
    *w = o;
    return MFMC_OK;
}

int mfmc_axes_t_to_w_moments(double myt, double mzt, double gamma, double *myw, double *mzw)
{
    if (!myw || !mzw)
        return MFMC_EINVAL;
    if (!isfinite(myt) || !isfinite(mzt) || !isfinite(gamma))
        return MFMC_EDOMAIN;
    mfmc_rotate_t_to_w(myt, mzt, sin(gamma), cos(gamma), myw, mzw); /* (6.22-6.23) */
    return MFMC_OK;
}

int mfmc_axes_w_to_t_moments(double myw, double mzw, double gamma, double *myt, double *mzt)
{
    /* the inverse rotation of (6.22-6.23) */
    return mfmc_axes_t_to_w_moments(myw, mzw, -gamma, myt, mzt);
}

int mfmc_axes_c_to_w_improved(const mfmc_wrench *c, double gamma, double r0, double fr,
                              mfmc_wrench *w, double *myt, double *mzt)
{
    mfmc_wrench cc, o;
    double t_y, t_z;
    int st;
    if (!w || !c)
        return MFMC_EINVAL;
    if (!isfinite(fr))
        return MFMC_EDOMAIN;
    cc = *c;
    cc.my = 0.0;
    st = mfmc_axes_c_to_w(&cc, gamma, r0, &o); /* forces and Mxw with R = R0 */
    if (st != MFMC_OK)
        return st;
    t_y = -o.fz * fr * r0; /* (6.20): Myt = Mrr = -Fzw fr R0 */
    t_z = c->mz;           /* (6.21): Mzt = Mzc */
    st = mfmc_axes_t_to_w_moments(t_y, t_z, gamma, &o.my, &o.mz);
    if (st != MFMC_OK)
        return st;
    *w = o;
    if (myt)
        *myt = t_y;
    if (mzt)
        *mzt = t_z;
    return MFMC_OK;
}
