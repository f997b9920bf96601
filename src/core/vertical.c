/*
 * vertical.c -- the vertical load of the tyre (thesis 4.3 and 6.10-6.12).
 */
#include <math.h>

#include "stages.h"

/* Deflection over which the damping force is faded in, so that Fz is continuous at
 * lift-off (a damper cannot pull the tyre onto the road nor jump at first contact). */
#define MFMC_DAMPING_FADE 1e-3

MFMC_STAGE_FN double mfmc_vertical_elastic(const mfmc_geometry *g, int improved, double gamma,
                                           double rho, double *cz)
{
    double x, k;
    if (rho <= 0.0) {
        if (cz)
            *cz = improved ? (1.0 - g->qc * fabs(gamma)) * g->qfz1 * g->fz0 / g->r0 : g->cz;
        return 0.0;
    }
    if (!improved) {
        if (cz)
            *cz = g->cz;
        return g->cz * rho; /* (4.3) */
    }
    x = rho / g->r0;
    k = (1.0 - g->qc * fabs(gamma)) * g->fz0; /* camber loss of (6.11) */
    if (g->qfz2 < 0.0 && x > -g->qfz1 / (2.0 * g->qfz2))
        x = -g->qfz1 / (2.0 * g->qfz2); /* a degressive law stops at its maximum */
    if (cz)
        *cz = k * (g->qfz1 + 2.0 * g->qfz2 * x) / g->r0;
    return k * (g->qfz1 * x + g->qfz2 * x * x); /* (6.11) */
}

MFMC_STAGE_FN double mfmc_vertical_deflection(const mfmc_geometry *g, int improved,
                                              double gamma, double fz)
{
    double k, disc;
    if (fz <= 0.0)
        return 0.0;
    if (!improved)
        return fz / g->cz; /* (4.3) static */
    /* (6.11) solved for x = rho/R0: qfz2 x^2 + qfz1 x - fz/k = 0, in the form that is
     * exact for qfz2 = 0 and free of cancellation */
    k = fz / ((1.0 - g->qc * fabs(gamma)) * g->fz0);
    disc = g->qfz1 * g->qfz1 + 4.0 * g->qfz2 * k;
    if (disc <= 0.0) /* beyond the maximum of a degressive law */
        return g->r0 * (-g->qfz1 / (2.0 * g->qfz2));
    return g->r0 * 2.0 * k / (g->qfz1 + sqrt(disc));
}

MFMC_STAGE_FN double mfmc_vertical_load(const mfmc_geometry *g, int improved, double gamma,
                                        double rho, double drho_dt, double *cz)
{
    double fe = mfmc_vertical_elastic(g, improved, gamma, rho, cz);
    double fade, fz;
    if (rho <= 0.0)
        return 0.0;
    fade = rho < MFMC_DAMPING_FADE ? rho / MFMC_DAMPING_FADE : 1.0;
    fz = fe + fade * g->kz * drho_dt; /* (4.3): Cz rho + Kz drho/dt */
    return fz > 0.0 ? fz : 0.0;
}
