/*
 * rolling_radius.c -- the effective rolling radius Re = Vx / Omega at free rolling (A.3).
 */
#include <math.h>

#include "stages.h"
#include "vmath.h"

MFMC_STAGE_FN double mfmc_rolling_radius(const mfmc_geometry *g, const mfmc_params *p,
                                         int improved, double cos_gamma, double rho,
                                         double reo)
{
    double rhod = rho / g->rho_fz0; /* (4.9), (6.17), rhoFz0 = Fz0/Cz (4.8, 6.16) */
    double drop = g->rho_fz0 * (p->DREFF * vm_atan(p->BREFF * rhod) + p->FREFF * rhod);
    if (!improved)
        return g->r0 - drop;        /* (4.7) */
    return reo - drop * cos_gamma;  /* (6.15), Reo from (6.14) */
}
