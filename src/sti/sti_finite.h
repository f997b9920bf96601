/*
 * sti_finite.h -- the finiteness test of the shim's argument checks (sti.c, the kinematics).
 */
#ifndef MFMC_STI_FINITE_H
#define MFMC_STI_FINITE_H

/* Whether p[0 .. n-1] are all finite.  x * 0 is +-0 for a finite x and NaN for NaN or
 * +-Inf, so the sum of the products is 0 exactly when every value is finite: one branch
 * instead of one per value. */
static inline int mfmc_sti_all_finite(const double *p, int n)
{
    double z = 0.0;
    for (int i = 0; i < n; i++)
        z += p[i] * 0.0;
    return z == 0.0;
}

#endif /* MFMC_STI_FINITE_H */
