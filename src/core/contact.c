/*
 * contact.c -- the flat-road contact routine (thesis sections 4.2 and 6.1.1).
 *
 * Legacy: the cross-section is a circle of radius rt whose centre lies R0 - rt from the
 * wheel centre O in the wheel plane (4.1-4.2).  Improved: the contour is the ellipse
 * u^2/a^2 + v^2/b^2 = 1 (6.2) centred R0 - b from O, u along the spin axis, v radial; the
 * undeformed contact point A is where its tangent is parallel to the road (6.3-6.8).
 * Both give the deflection rho along the road normal (4.1, 6.9).
 *
 * Coordinates: with yc = cos(g) yw + sin(g) zw and zc = -sin(g) yw + cos(g) zw (thesis
 * §C), a point O + u yc + v zc lies at height u sin(g) + v cos(g) and lateral position
 * u cos(g) - v sin(g) relative to O.
 */
#include <math.h>

#include "stages.h"
#include "vmath.h"

/* (Compiled again, inlined, by the motorcycle form's batch kernel: stages.h,
 * MFMC_STAGE_FN.  No libm call: the sine and cosine of the camber are vm_sincos's.) */

/* (6.6-6.8): the lowest point of the ellipse for camber gamma.  Written with
 * N = sqrt(a^2 sin^2 + b^2 cos^2), equal to the thesis's tan form for |gamma| < pi/2 and
 * free of its singularity at 90 degrees. */
static void ellipse_lowest_point(double a, double b, double s, double c, double *ua,
                                 double *va)
{
    double n = sqrt(a * a * s * s + b * b * c * c);
    *ua = -a * a * s / n;
    *va = -b * b * c / n;
}

MFMC_STAGE_FN double mfmc_contact_free_height_known(const mfmc_geometry *g, int improved,
                                                    const mfmc_camber_known *k,
                                                    mfmc_contact *c)
{
    const double s = k->s, co = k->co;
    c->sin_gamma = s;
    c->cos_gamma = co;
    c->ua = k->ua;
    c->va = k->va;
    if (improved) {
        c->reo = g->r0 - g->b - c->va; /* (6.14) */
        /* (6.9) with rho' = 0 */
        return -c->ua * s + (g->r0 - g->b - c->va) * co;
    }
    c->reo = g->r0;
    return g->rt + (g->r0 - g->rt) * co; /* (4.1) with rho' = 0 */
}

MFMC_STAGE_FN double mfmc_contact_free_height(const mfmc_geometry *g, int improved,
                                              double gamma, mfmc_contact *c)
{
    mfmc_camber_known k;
    vm_sincos(gamma, &k.s, &k.co);
    if (improved) {
        ellipse_lowest_point(g->a, g->b, k.s, k.co, &k.ua, &k.va);
    } else {
        /* the circle: A lies straight below the crown centre, at u = -rt sin, v = -rt cos */
        k.ua = -g->rt * k.s;
        k.va = -g->rt * k.co;
    }
    return mfmc_contact_free_height_known(g, improved, &k, c);
}

/* Fill the fields that depend on h once ua, va (and the camber's sine and cosine) are
 * known. */
static void contact_finish(const mfmc_geometry *g, int improved, double h,
                                  mfmc_contact *c)
{
    const double s = c->sin_gamma, co = c->cos_gamma;
    double centre = improved ? g->r0 - g->b : g->r0 - g->rt; /* O to contour centre */
    /* lateral position of A and of C (C = O - Rl zc at road level) relative to O */
    double ya_abs = centre * s + c->ua * co - c->va * s;
    c->h = h;
    c->rl = h / co; /* [decision] Rl = |OC| = h / cos(gamma), thesis-model.md §2 */
    c->ya = ya_abs - h * s / co;
}

MFMC_STAGE_FN void mfmc_contact_from_height(const mfmc_geometry *g, int improved, double gamma,
                                            const mfmc_camber_known *k, double h,
                                            mfmc_contact *c)
{
    double h0 = k ? mfmc_contact_free_height_known(g, improved, k, c)
                  : mfmc_contact_free_height(g, improved, gamma, c);
    c->rho_free = h0 - h;                           /* (4.1), (6.9) */
    c->rho = c->rho_free > 0.0 ? c->rho_free : 0.0; /* (4.2) */
    contact_finish(g, improved, h, c);
}

MFMC_STAGE_FN void mfmc_contact_from_deflection(const mfmc_geometry *g, int improved,
                                                double gamma, double rho, mfmc_contact *c)
{
    double h0 = mfmc_contact_free_height(g, improved, gamma, c);
    c->rho_free = rho;
    c->rho = rho > 0.0 ? rho : 0.0;
    contact_finish(g, improved, h0 - c->rho, c);
}
