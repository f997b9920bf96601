/*
 * rotate.h -- the rotations behind the W, C and T axes (thesis Appendix C.3, section
 * 6.1.2), from a precomputed sin and cos of the camber.  axes.c builds its checked public
 * functions on them; the evaluation paths call them directly, so that one sin/cos pair of
 * gamma serves every transfer of a point.
 */
#ifndef MFMC_ROTATE_H
#define MFMC_ROTATE_H

#include "mfmc/axes.h"

/* W -> C at the wheel centre with transfer radius r (C.28-C.33). */
static inline void mfmc_rotate_w_to_c(const mfmc_wrench *w, double s, double co, double r,
                                      mfmc_wrench *c)
{
    mfmc_wrench o;
    o.fx = w->fx;                              /* (C.28) */
    o.fy = w->fy * co + w->fz * s;             /* (C.29) */
    o.fz = -w->fy * s + w->fz * co;            /* (C.30) */
    o.mx = w->mx + o.fy * r;                   /* (C.31) */
    o.my = w->my * co + w->mz * s - w->fx * r; /* (C.32) */
    o.mz = -w->my * s + w->mz * co;            /* (C.33) */
    *c = o;
}

/* T -> W moments (6.22-6.23); with -s it is the inverse, W -> T. */
static inline void mfmc_rotate_t_to_w(double myt, double mzt, double s, double co,
                                      double *myw, double *mzw)
{
    *myw = myt * co - mzt * s; /* (6.22) */
    *mzw = myt * s + mzt * co; /* (6.23) */
}

#endif /* MFMC_ROTATE_H */
