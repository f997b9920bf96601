/*
 * thesis.c -- the geometry of a thesis-pipeline point before its Magic Formula, at either
 * level (evaluate.c runs the stages in this order):
 *
 *   steady state: the deflection that carries the load (inverse of 4.3 | 6.11), the
 *                 contact at that deflection (4.1-4.2 | 6.2-6.9), the vertical stiffness,
 *                 the effective rolling radius (4.7 | 6.13-6.17);
 *   wheel state:  the contact from the wheel-centre height, the vertical load (4.3 |
 *                 6.10-6.12, with damping), the rolling radius, the steady-state slips
 *                 (A.8-A.12).
 *
 * A stage file like the others (stages.h, MFMC_STAGE_FN): the motorcycle form's batch
 * kernel (mc_batch.c) compiles it again, inlined into its block loop.
 */
#include <string.h>

#include "stages.h"

MFMC_STAGE_FN void mfmc_steady_contact(const mfmc_geometry *g, const mfmc_params *p,
                                       int improved, double gamma, double fz,
                                       mfmc_contact *c, double *cz, double *re)
{
    double rho = mfmc_vertical_deflection(g, improved, gamma, fz);
    mfmc_contact_from_deflection(g, improved, gamma, rho, c);
    (void)mfmc_vertical_elastic(g, improved, gamma, rho, cz);
    *re = mfmc_rolling_radius(g, p, improved, c->cos_gamma, rho, c->reo);
}

MFMC_STAGE_FN void mfmc_wheel_state_of(const mfmc_geometry *g, const mfmc_params *p,
                                       int model, double mirror, const mfmc_wheel_input *in,
                                       const mfmc_camber_known *k, mfmc_wheel_state *w)
{
    /* The standard model's wheel level: a thin disc (rt = 0, g is the tyre's g_std) with
     * the MF 6.1 quadratic vertical law without camber loss (the improved law with
     * qc = 0), then the thesis pipeline with the MF 5.2/6.x forces. */
    const int improved = model == MFMC_MODEL_IMPROVED;
    const int improved_vertical = model != MFMC_MODEL_LEGACY; /* (6.10-6.12) */

    w->gamma = in->gamma * mirror;
    w->vy = in->vy * mirror;
    w->phit = in->phit * mirror;
    w->vlow = mfmc_slip_vlow(p);
    if (k) {
        /* the mirrored tyre's camber -gamma: its sine and A's lateral coordinate change
         * sign */
        mfmc_camber_known km = {k->s * mirror, k->co, k->ua * mirror, k->va};
        mfmc_contact_from_height(g, improved, w->gamma, &km, in->h, &w->c);
    } else {
        mfmc_contact_from_height(g, improved, w->gamma, NULL, in->h, &w->c);
    }
    /* drho/dt = -dh/dt */
    w->fz = mfmc_vertical_load(g, improved_vertical, w->gamma, w->c.rho, -in->dhdt, &w->cz);
    /* Re depends on the deflection, not on the load: the same for the MF-Swift pass and
     * the point itself */
    w->re = mfmc_rolling_radius(g, p, improved, w->c.cos_gamma, w->c.rho, w->c.reo);
    w->swift = improved_vertical && w->fz > 0.0 &&
               (p->Q_V2 != 0.0 || p->Q_FCX != 0.0 || p->Q_FCY != 0.0);
    w->flags = 0;
    if (!in->transient || w->swift)
        mfmc_slip_steady(in->vx, w->vy, in->omega, w->re, w->vlow, &w->sl); /* (A.8-A.12) */
    else
        memset(&w->sl, 0, sizeof w->sl);
}
