/*
 * result.h -- whole-result operations shared by the scalar calls (evaluate.c) and the
 * vectorised batch (mf6_batch.c): mirroring for a tyre mounted opposite to its TYRESIDE,
 * and the last-resort replacement of non-finite values.  Written field by field (not by
 * walking the struct as an array) so that a result held in registers stays there.
 */
#ifndef MFMC_RESULT_H
#define MFMC_RESULT_H

#include <math.h>

#include "mfmc/mfmc.h"

/* The doubles of mfmc_result, in order (batch.c checks the count against mfmc_field). */
#define MFMC_RESULT_DOUBLES(X)                                                          \
    X(fx) X(fy) X(fz) X(mx) X(my) X(mz) X(kappa) X(alpha) X(gamma) X(phit) X(vx)        \
    X(pressure) X(re) X(rho) X(two_a) X(t) X(mux) X(muy) X(omega) X(rl) X(two_b) X(mzr) \
    X(cx) X(cy) X(cz) X(kya) X(sigmax) X(sigmay) X(ikya) X(kxk) X(fxc) X(fyc) X(fzc)    \
    X(mxc) X(myc) X(mzc) X(myt) X(mzt) X(reo) X(ua) X(va) X(ya) X(h) X(r_transfer)     \
    X(fr) X(du_dt) X(dv_dt)

/* The lateral quantities (y -> -y) of a result. */
#define MFMC_RESULT_LATERAL(X)                                                          \
    X(fy) X(mx) X(mz) X(alpha) X(gamma) X(phit) X(fyc) X(mxc) X(mzc) X(mzt) X(ua) X(ya) \
    X(mzr)

/* Mirror a result: mirror = -1 flips the lateral quantities, +1 keeps them (x * -1 is
 * exactly -x, so no branch is needed). */
static inline void mfmc_result_mirror(mfmc_result *r, double mirror)
{
#define MFMC_MIRROR_FIELD(f) r->f *= mirror;
    MFMC_RESULT_LATERAL(MFMC_MIRROR_FIELD)
#undef MFMC_MIRROR_FIELD
}

/* Replace every non-finite double by 0; returns 1 when one was replaced.  x - x is 0 for
 * a finite x and NaN for NaN or +-Inf, so one sum of them tells whether any was replaced
 * (kept in doubles, which the vectoriser handles better than a chain of int flags). */
static inline int mfmc_result_sanitise(mfmc_result *r)
{
    double acc = 0.0;
#define MFMC_SANITISE_FIELD(f)                    \
    {                                             \
        const double d = r->f - r->f;             \
        acc += d;                                 \
        r->f = d == 0.0 ? r->f : 0.0;             \
    }
    MFMC_RESULT_DOUBLES(MFMC_SANITISE_FIELD)
#undef MFMC_SANITISE_FIELD
    return !(acc == 0.0);
}

#endif /* MFMC_RESULT_H */
