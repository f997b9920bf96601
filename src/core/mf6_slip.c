/*
 * mf6_slip.c -- MF 5.2 / 6.1 / 6.2 slip forces (mf6-equations.md §3 pure slip, §4
 * combined slip, §5 turn slip).
 *
 * The forms are MFeval 4.3.1's, including its departures from the book (D-1 ... D-14) and
 * its evaluation order (terms such as "+ zeta4 - 1" are added left to right as MFeval
 * does, so that the results agree to rounding).  Where MFeval divides by zero the finite
 * rules of src/core/mf6.md apply (Q-1 ... Q-3).
 */
#include <math.h>

#include "internal.h"

#define MF6_EPS 1e-6          /* epsilon of every guarded division (§0, D-4) */
#define MF6_2_PI (2.0 / MFMC_PI)


/* MFsin and MFcos of §0 without the peak factor D: sin or cos of C atan(Bx - E (Bx -
 * atan(Bx))).  With E = 0 the curvature term E (Bx - atan(Bx)) is exactly 0 for finite Bx,
 * so its atan is skipped. */
MFMC_MF6_LOCAL double mf_arg(double b, double c, double e, double x)
{
    double bx = b * x;
    return c * vm_atan(e != 0.0 ? bx - e * (bx - vm_atan(bx)) : bx);
}

MFMC_MF6_LOCAL double mf_curve(double b, double c, double e, double x, int cosine)
{
    return vm_sin_or_cos(mf_arg(b, c, e, x), cosine);
}

/*
 * The curves of the forces (mf6.h, mfmc_mf6_curves).  Each stage's setup writes the
 * coefficients of its curves, mfmc_mf6_curves_run evaluates them all, and the stage's
 * finish combines the values.  The curves do not depend on one another, so the scalar
 * call runs them as one short vector loop (lanes of the same kernel side by side instead
 * of eight dependent chains one after another); a lane performs the operations of
 * mf_curve, so the values are the same as one at a time.  The vectorised batch, whose
 * lanes are points, unrolls the loop instead.
 */
MFMC_MF6_FN MFMC_MF6_INLINE_ALL void mfmc_mf6_curves_run(mfmc_mf6_curves *k, int n,
                                                         int curvature)
{
    if (curvature) {
        MFMC_MF6_SIDE_BY_SIDE
        for (int i = 0; i < n; i++)
            k->y[i] = mf_curve(k->b[i], k->c[i], k->e[i], k->x[i], k->cosine[i]);
    } else {
        /* every E is 0: mf_arg's C atan(Bx) without the curvature term's atan, which a
         * vector lane would otherwise compute (and wait for) before discarding it */
        MFMC_MF6_SIDE_BY_SIDE
        for (int i = 0; i < n; i++)
            k->y[i] = vm_sin_or_cos(k->c[i] * vm_atan(k->b[i] * k->x[i]), k->cosine[i]);
    }
}

MFMC_MF6_FN MFMC_MF6_INLINE_ALL void mfmc_mf6_equivalent_slips(const double a[2],
                                                               double kk2, double eq[2])
{
    MFMC_MF6_SIDE_BY_SIDE
    for (int i = 0; i < 2; i++) {
        const double ta = vm_tan(a[i]);
        eq[i] = vm_atan(sqrt(ta * ta + kk2));
    }
}

/* One curve alone (the single-stage entries below). */
MFMC_MF6_LOCAL double curve_one(const mfmc_mf6_curves *k, int slot)
{
    return mf_curve(k->b[slot], k->c[slot], k->e[slot], k->x[slot], k->cosine[slot]);
}

/* FY0-3: Kyg0, the camber stiffness (gamma independent). */
MFMC_MF6_LOCAL double kyg0_of(const mfmc_mf6_const *c, const mfmc_params *p,
                      const mfmc_mf6_point *pt)
{
    const double fz = pt->fz, dfz = pt->dfz;
    if (pt->family == MFMC_FAMILY_MF52) {
        /* MF 5.2 (D-14): Kya0,52 uses LKYC (sic), then Kyg0 = (PHY3 Kya0,52 + ...) LKYC */
        double kya052 = p->PKY1 * c->fz0s * vm_sin(p->PKY4 * vm_atan(fz / (p->PKY2 * c->fz0s))) *
                        p->LKYC;
        return (p->PHY3 * kya052 + fz * (p->PVY3 + p->PVY4 * dfz)) * p->LKYC;
    }
    return fz * (p->PKY6 + p->PKY7 * dfz) * (1.0 + p->PPY5 * pt->dpi) * p->LKYC;
}

MFMC_MF6_FN void mfmc_mf6_turnslip(const mfmc_mf6_const *c, const mfmc_params *p,
                                   mfmc_mf6_point *pt)
{
    const double r0 = p->UNLOADED_RADIUS, dfz = pt->dfz, phi = pt->phi;
    const double r0phi = r0 * fabs(phi);
    double bxp, byp, kya0p, chyp, dhyp, ehyp, kyrp0, bhyp;

    /* TS-6, TS-7 */
    bxp = p->PDXP1 * (1.0 + p->PDXP2 * dfz) * mfmc_mf6_cos_atan(p->PDXP3 * pt->kappa);
    pt->zeta1 = mfmc_mf6_cos_atan(bxp * r0 * phi);
    /* TS-8, TS-9 (processed alpha, not alpha*) */
    byp = p->PDYP1 * (1.0 + p->PDYP2 * dfz) * mfmc_mf6_cos_atan(p->PDYP3 * pt->tan_alpha);
    pt->zeta2 = mfmc_mf6_cos_atan(byp * (r0phi + p->PDYP4 * sqrt(r0phi)));
    /* TS-10, TS-11 */
    pt->zeta3 = mfmc_mf6_cos_atan(p->PKYP1 * r0 * r0 * phi * phi);
    pt->zeta0 = 0.0;
    /* TS-12: Kya at gamma* = 0 */
    pt->kya0 = p->PKY1 * c->fz0s * (1.0 + p->PPY1 * pt->dpi) *
               vm_sin(p->PKY4 * vm_atan((pt->fz * c->inv_fz0s) /
                                  (p->PKY2 * (1.0 + p->PPY2 * pt->dpi)))) *
               pt->zeta3 * p->LKY;
    kya0p = pt->kya0 + MF6_EPS * mfmc_mf6_sgnp(pt->kya0);
    /* TS-13, TS-14 */
    chyp = p->PHYP1;
    dhyp = (p->PHYP2 + p->PHYP3 * dfz) * pt->sgn_vx;
    ehyp = p->PHYP4;
    if (pt->limits && ehyp > 1.0)
        ehyp = 1.0;
    kyrp0 = kyg0_of(c, p, pt) / (1.0 - pt->eps_gamma);
    if (dhyp == 0.0 || chyp == 0.0) {
        /* at Vx = 0 DHyp = 0 and BHyp is infinite; the shift's amplitude DHyp is 0,
         * so SHyp = 0 (MFeval's own value whenever its atan argument stays defined). */
        pt->shyp = 0.0;
    } else {
        double x;
        bhyp = kyrp0 / (chyp * dhyp * kya0p);
        x = bhyp * r0 * phi;
        pt->shyp = dhyp * vm_sin(chyp * vm_atan(x - ehyp * (x - vm_atan(x)))) * pt->sgn_vx;
    }
    /* TS-16, TS-19 */
    pt->zeta5 = mfmc_mf6_cos_atan(p->QDTP1 * r0 * phi);
    pt->zeta6 = mfmc_mf6_cos_atan(p->QBRP1 * r0 * phi);
}

MFMC_MF6_FN double mfmc_mf6_kxk(const mfmc_params *p, const mfmc_mf6_point *pt)
{
    const double fz = pt->fz, dfz = pt->dfz, dpi = pt->dpi;
    return fz * (p->PKX1 + p->PKX2 * dfz) * vm_exp(p->PKX3 * dfz) *
           (1.0 + p->PPX1 * dpi + p->PPX2 * dpi * dpi) * p->LKX;             /* FX0-4 */
}

MFMC_MF6_FN void mfmc_mf6_kya_setup(const mfmc_mf6_const *c, const mfmc_params *p,
                                    const mfmc_mf6_point *pt, double gs, mfmc_mf6_curves *k,
                                    int slot)
{
    const double fz = pt->fz, dpi = pt->dpi;
    const double gs2 = gs * gs;
    /* FY0-1: sin(PKY4 atan(b)) as the curve of B = b, C = PKY4, E = 0 at x = 1 */
    mfmc_mf6_curve_set(k, slot,
                       (fz * c->inv_fz0s) / ((p->PKY2 + p->PKY5 * gs2) * (1.0 + p->PPY2 * dpi)),
                       p->PKY4, 0.0, 1.0, 0);
}

MFMC_MF6_FN double mfmc_mf6_kya_finish(const mfmc_mf6_const *c, const mfmc_params *p,
                                       const mfmc_mf6_point *pt, double gs, double y)
{
    /* FY0-1 */
    return p->PKY1 * c->fz0s * (1.0 + p->PPY1 * pt->dpi) * (1.0 - p->PKY3 * fabs(gs)) * y *
           pt->zeta3 * p->LKY;
}

MFMC_MF6_FN double mfmc_mf6_kya(const mfmc_mf6_const *c, const mfmc_params *p,
                                const mfmc_mf6_point *pt, double gs)
{
    mfmc_mf6_curves k;
    mfmc_mf6_kya_setup(c, p, pt, gs, &k, 0);
    return mfmc_mf6_kya_finish(c, p, pt, gs, curve_one(&k, 0));
}

MFMC_MF6_FN void mfmc_mf6_fx0_setup(const mfmc_mf6_const *c, const mfmc_params *p,
                                    const mfmc_mf6_point *pt, mfmc_mf6_fx0_out *o,
                                    mfmc_mf6_curves *k)
{
    const double fz = pt->fz, dfz = pt->dfz, dpi = pt->dpi, g = pt->gamma;
    double kx;

    (void)c;
    o->cx = p->PCX1 * p->LCX;                                                /* FX0-1 */
    o->mux = (p->PDX1 + p->PDX2 * dfz) * (1.0 + p->PPX3 * dpi + p->PPX4 * dpi * dpi) *
             (1.0 - p->PDX3 * g * g) * p->LMUX;                              /* FX0-2 */
    if (fz == 0.0)
        o->mux = 0.0;
    o->dx = o->mux * fz * pt->zeta1;                                         /* FX0-3 */
    o->kxk = mfmc_mf6_kxk(p, pt);                                            /* FX0-4 */
    o->bx = o->kxk / (o->cx * o->dx + MF6_EPS * mfmc_mf6_sgnp(o->dx));                /* FX0-5 */
    o->shx = (p->PHX1 + p->PHX2 * dfz) * p->LHX;                             /* FX0-6 */
    o->svx = fz * (p->PVX1 + p->PVX2 * dfz) * p->LVX * p->LMUX * pt->zeta1;  /* FX0-7 */
    if (pt->low) {                                                           /* FX0-8 */
        o->shx *= pt->ws;
        o->svx *= pt->ws;
    }
    kx = pt->kappa + o->shx;                                                 /* FX0-9 */
    o->ex = (p->PEX1 + p->PEX2 * dfz + p->PEX3 * dfz * dfz) * (1.0 - p->PEX4 * mfmc_mf6_sgn(kx)) *
            p->LEX;                                                          /* FX0-10 */
    if (pt->limits && o->ex > 1.0)
        o->ex = 1.0;
    mfmc_mf6_curve_set(k, MFMC_MF6_CURVE_FX0, o->bx, o->cx, o->ex, kx, 0);
}

MFMC_MF6_FN void mfmc_mf6_fx0_finish(const mfmc_mf6_point *pt, const mfmc_mf6_curves *k,
                                     mfmc_mf6_fx0_out *o)
{
    o->fx0 = o->dx * k->y[MFMC_MF6_CURVE_FX0] + o->svx;                    /* FX0-11 */
    if (pt->vx < 0.0)                                                        /* FX0-12 */
        o->fx0 = -o->fx0;
}

MFMC_MF6_FN void mfmc_mf6_fx0(const mfmc_mf6_const *c, const mfmc_params *p,
                              const mfmc_mf6_point *pt, mfmc_mf6_fx0_out *o)
{
    mfmc_mf6_curves k;
    mfmc_mf6_fx0_setup(c, p, pt, o, &k);
    k.y[MFMC_MF6_CURVE_FX0] = curve_one(&k, MFMC_MF6_CURVE_FX0);
    mfmc_mf6_fx0_finish(pt, &k, o);
}

MFMC_MF6_FN void mfmc_mf6_fy0_setup(const mfmc_mf6_const *c, const mfmc_params *p,
                                    const mfmc_mf6_point *pt, double gs, double kya,
                                    mfmc_mf6_fy0_out *o, mfmc_mf6_curves *k, int slot)
{
    const double fz = pt->fz, dfz = pt->dfz, dpi = pt->dpi;
    const double gs2 = gs * gs;
    double kyap, ay;

    o->kya = kya;                                                            /* FY0-1 */
    kyap = o->kya + MF6_EPS * mfmc_mf6_sgnp(o->kya);
    /* FY0-2 */
    o->svyg = fz * (p->PVY3 + p->PVY4 * dfz) * gs * p->LKYC * p->LMUY * pt->zeta2;
    /* FY0-3 */
    o->kyg0 = kyg0_of(c, p, pt);
    /* FY0-4 */
    if (pt->family == MFMC_FAMILY_MF52) {
        o->shy = (p->PHY1 + p->PHY2 * dfz) * p->LHY + p->PHY3 * gs * p->LKYC;
    } else {
        /* TS-15: zeta4 = 1 + SHyp - SVyg/Kya' (1 without turn slip) */
        double zeta4 = pt->turnslip ? 1.0 + pt->shyp - o->svyg / kyap : 1.0;
        o->shy = (p->PHY1 + p->PHY2 * dfz) * p->LHY +
                 ((o->kyg0 * gs - o->svyg) / kyap) * pt->zeta0 + zeta4 - 1.0;
    }
    /* FY0-5, FY0-6 */
    o->svy = fz * (p->PVY1 + p->PVY2 * dfz) * p->LVY * p->LMUY * pt->zeta2 + o->svyg;
    if (pt->low) {
        o->svy *= pt->ws;
        o->shy *= pt->ws;
    }
    ay = pt->as + o->shy;                                                    /* FY0-7 */
    o->cy = p->PCY1 * p->LCY;                                                /* FY0-8 */
    o->muy = (p->PDY1 + p->PDY2 * dfz) * (1.0 + p->PPY3 * dpi + p->PPY4 * dpi * dpi) *
             (1.0 - p->PDY3 * gs2) * p->LMUY;                                /* FY0-9 */
    o->dy = o->muy * fz * pt->zeta2;                                         /* FY0-10 */
    o->ey = (p->PEY1 + p->PEY2 * dfz) *
            (1.0 + p->PEY5 * gs2 - (p->PEY3 + p->PEY4 * gs) * mfmc_mf6_sgnp(ay)) *
            p->LEY;                                                          /* FY0-11 */
    if (pt->limits && o->ey > 1.0)
        o->ey = 1.0;
    o->by = o->kya / (o->cy * o->dy + MF6_EPS * mfmc_mf6_sgnp(o->dy));                /* FY0-12 */
    mfmc_mf6_curve_set(k, slot, o->by, o->cy, o->ey, ay, 0);
    if (fz == 0.0)                                                           /* FY0-15 */
        o->muy = 0.0;
}

MFMC_MF6_FN void mfmc_mf6_fy0_finish(const mfmc_mf6_point *pt, const mfmc_mf6_curves *k,
                                     int slot, mfmc_mf6_fy0_out *o)
{
    o->fy0 = o->dy * k->y[slot] + o->svy;                                    /* FY0-13 */
    if (pt->star && pt->vx < 0.0)                                            /* FY0-14 */
        o->fy0 = -o->fy0;
}

MFMC_MF6_FN void mfmc_mf6_fy0(const mfmc_mf6_const *c, const mfmc_params *p,
                              const mfmc_mf6_point *pt, double gs, mfmc_mf6_fy0_out *o)
{
    mfmc_mf6_curves k;
    mfmc_mf6_fy0_setup(c, p, pt, gs, mfmc_mf6_kya(c, p, pt, gs), o, &k, MFMC_MF6_CURVE_FY0);
    k.y[MFMC_MF6_CURVE_FY0] = curve_one(&k, MFMC_MF6_CURVE_FY0);
    mfmc_mf6_fy0_finish(pt, &k, MFMC_MF6_CURVE_FY0, o);
}

MFMC_MF6_FN void mfmc_mf6_mz0(const mfmc_mf6_const *c, const mfmc_params *p,
                              const mfmc_mf6_point *pt,
                  const mfmc_mf6_fy0_out *fy0, mfmc_mf6_mz0_out *o)
{
    const double dfz = pt->dfz, dpi = pt->dpi, g = pt->gamma, gs = pt->gs;
    const double fzm = pt->fz_m, r0 = p->UNLOADED_RADIUS;
    double sht, shf, zeta8 = 1.0;

    sht = p->QHZ1 + p->QHZ2 * dfz + (p->QHZ3 + p->QHZ4 * dfz) * gs;           /* MZ0-2 */
    o->kyap = fy0->kya + MF6_EPS * mfmc_mf6_sgnp(fy0->kya);                           /* MZ0-3 */
    shf = fy0->shy + fy0->svy / o->kyap;                                     /* MZ0-4 */
    o->ar = pt->as + shf;                                                    /* MZ0-5 */
    o->at = pt->as + sht;
    /* MZ0-6 (gamma, not gamma*; no mfmc_mf6_sgn(Vx): D-7) */
    o->dt = (p->QDZ1 + p->QDZ2 * dfz) * (1.0 - p->PPZ1 * dpi) *
            (1.0 + p->QDZ3 * g + p->QDZ4 * g * g) * fzm * c->r0_fz0s * p->LTR * pt->zeta5;
    /* MZ0-7 (D-6) */
    o->bt = (p->QBZ1 + p->QBZ2 * dfz + p->QBZ3 * dfz * dfz) *
            (1.0 + p->QBZ4 * g + p->QBZ5 * fabs(g)) * p->LKY / p->LMUY;
    o->ct = p->QCZ1;                                                         /* MZ0-8 */
    o->et = (p->QEZ1 + p->QEZ2 * dfz + p->QEZ3 * dfz * dfz) *
            (1.0 + (p->QEZ4 + p->QEZ5 * gs) * MF6_2_PI * vm_atan(o->bt * o->ct * o->at));
    if (pt->limits && o->et > 1.0)                                           /* MZ0-9 */
        o->et = 1.0;

    o->mzp_inf = o->kzgr0 = o->drp = 0.0;
    if (pt->turnslip) {
        /* TS-17, TS-18 (muy: FY0-15, signed, before |.|) */
        double cdrp = p->QDRP1, ddrp, den;
        o->mzp_inf = p->QCRP1 * fabs(fy0->muy) * r0 * fzm * sqrt(fzm * c->inv_fz0s) * p->LMP;
        if (o->mzp_inf < 0.0)
            o->mzp_inf = 1e-6;
        o->kzgr0 = fzm * r0 * (p->QDZ8 * p->QDZ9 * dfz +
                               (p->QDZ10 + p->QDZ11 * dfz * fabs(g))) * p->LKZC; /* */
        ddrp = c->sin_cdrp != 0.0 ? o->mzp_inf / c->sin_cdrp : 0.0;
        den = cdrp * ddrp * (1.0 - pt->eps_gamma);
        if (den != 0.0) {
            double bdrp = o->kzgr0 / den;
            o->drp = ddrp * vm_sin(cdrp * vm_atan(bdrp * r0 * pt->phit));      /* phit, not phi */
        } else {
            /* Mzp_inf = 0 (no load, no friction), QDRP1 = 0 or eps_gamma = 1: Drp -> 0,
             * its limit for DDrp -> 0 (src/core/mf6.md). */
            o->drp = 0.0;
        }
        zeta8 = 1.0 + o->drp;                                                /* TS-22 */
    }
    /* MZ0-10: "... + zeta8 - 1" left to right (Q-9: plain mfmc_mf6_sgn(Vx), so Dr = zeta8 - 1 at
     * Vx = 0) */
    o->dr = fzm * r0 *
                ((p->QDZ6 + p->QDZ7 * dfz) * p->LRES * pt->zeta2 +
                 ((p->QDZ8 + p->QDZ9 * dfz) * (1.0 + p->PPZ2 * dpi) +
                  (p->QDZ10 + p->QDZ11 * dfz) * fabs(gs)) * gs * p->LKZC * pt->zeta0) *
                p->LMUY * pt->sgn_vx * vm_cos(pt->as) +
            zeta8 - 1.0;
    /* MZ0-11 (By, Cy of the main Fy0 call) */
    o->br = (p->QBZ9 * p->LKY / p->LMUY + p->QBZ10 * fy0->by * fy0->cy) * pt->zeta6;
}

MFMC_MF6_FN void mfmc_mf6_gxa_setup(const mfmc_params *p, const mfmc_mf6_point *pt,
                                    mfmc_mf6_curves *k)
{
    double cxa = p->RCX1;                                                    /* FXC-1 */
    double exa = p->REX1 + p->REX2 * pt->dfz;                                /* FXC-2 */
    double shxa = p->RHX1;                                                   /* FXC-3 */
    double bxa = (p->RBX1 + p->RBX3 * pt->gs * pt->gs) * mfmc_mf6_cos_atan(p->RBX2 * pt->kappa) *
                 p->LXAL;                                                    /* FXC-4 */
    double as = pt->as + shxa;                                               /* FXC-5 */
    if (pt->limits && exa > 1.0)
        exa = 1.0;
    mfmc_mf6_curve_set(k, MFMC_MF6_CURVE_GXA, bxa, cxa, exa, as, 1);       /* FXC-6 */
    mfmc_mf6_curve_set(k, MFMC_MF6_CURVE_GXA0, bxa, cxa, exa, shxa, 1);    /* FXC-7 */
}

MFMC_MF6_FN double mfmc_mf6_gxa_finish(const mfmc_mf6_curves *k)
{
    /* FXC-6, FXC-7 (Gxa0 = cos(0) = 1 exactly when SHxa, the Gxa0 curve's input, is 0) */
    /* (the vectorised batch always divides: mf_cos(., 0) is exactly 1, and a select on a
     * coefficient would not vectorise) */
    return k->y[MFMC_MF6_CURVE_GXA] /
           ((MFMC_MF6_VECTOR || k->x[MFMC_MF6_CURVE_GXA0] != 0.0) ? k->y[MFMC_MF6_CURVE_GXA0]
                                                                 : 1.0);
}

MFMC_MF6_FN double mfmc_mf6_gxa(const mfmc_params *p, const mfmc_mf6_point *pt)
{
    mfmc_mf6_curves k;
    mfmc_mf6_gxa_setup(p, pt, &k);
    k.y[MFMC_MF6_CURVE_GXA] = curve_one(&k, MFMC_MF6_CURVE_GXA);
    k.y[MFMC_MF6_CURVE_GXA0] = curve_one(&k, MFMC_MF6_CURVE_GXA0);
    return mfmc_mf6_gxa_finish(&k);
}

MFMC_MF6_FN void mfmc_mf6_svyk_setup(const mfmc_params *p, const mfmc_mf6_point *pt,
                                     mfmc_mf6_curves *k, int slot)
{
    /* FYC-2: sin(RVY5 atan(RVY6 kappa)) as the curve of B = RVY6, C = RVY5, E = 0 */
    mfmc_mf6_curve_set(k, slot, p->RVY6, p->RVY5, 0.0, pt->kappa, 0);
}

MFMC_MF6_FN void mfmc_mf6_gyk_setup(const mfmc_params *p, const mfmc_mf6_point *pt,
                                    double muy, double svyk_sine, double *svyk,
                                    mfmc_mf6_curves *k)
{
    const double dfz = pt->dfz, gs = pt->gs;
    double dvyk, shyk, eyk, cyk, byk, ks;

    /* FYC-1, FYC-2 (muy signed, FY0-15) */
    dvyk = muy * pt->fz * (p->RVY1 + p->RVY2 * dfz + p->RVY3 * gs) *
           mfmc_mf6_cos_atan(p->RVY4 * pt->as) * pt->zeta2;
    *svyk = dvyk != 0.0 ? dvyk * svyk_sine * p->LVYKA : 0.0;
    shyk = p->RHY1 + p->RHY2 * dfz;                                          /* FYC-3 */
    eyk = p->REY1 + p->REY2 * dfz;                                           /* FYC-4 */
    if (pt->limits && eyk > 1.0)
        eyk = 1.0;
    cyk = p->RCY1;                                                           /* FYC-5 */
    byk = (p->RBY1 + p->RBY4 * gs * gs) * mfmc_mf6_cos_atan(p->RBY2 * (pt->as - p->RBY3)) *
          p->LYKA;                                                           /* FYC-6 */
    ks = pt->kappa + shyk;                                                   /* FYC-7 */
    if (pt->low)                                                             /* FYC-10 */
        *svyk *= pt->ws;
    mfmc_mf6_curve_set(k, MFMC_MF6_CURVE_GYK, byk, cyk, eyk, ks, 1);       /* FYC-8 */
    mfmc_mf6_curve_set(k, MFMC_MF6_CURVE_GYK0, byk, cyk, eyk, shyk, 1);    /* FYC-9 */
}

MFMC_MF6_FN double mfmc_mf6_gyk_finish(const mfmc_mf6_curves *k)
{
    /* FYC-8, FYC-9 (Gyk0 = 1 exactly when SHyk, the Gyk0 curve's input, is 0) */
    return k->y[MFMC_MF6_CURVE_GYK] /
           (k->x[MFMC_MF6_CURVE_GYK0] != 0.0 ? k->y[MFMC_MF6_CURVE_GYK0] : 1.0);
}

MFMC_MF6_FN double mfmc_mf6_gyk(const mfmc_params *p, const mfmc_mf6_point *pt, double muy,
                                double *svyk)
{
    mfmc_mf6_curves k;
    /* (FYC-2's sine in a slot the Gyk curves do not use) */
    mfmc_mf6_svyk_setup(p, pt, &k, MFMC_MF6_CURVE_FX0);
    mfmc_mf6_gyk_setup(p, pt, muy, curve_one(&k, MFMC_MF6_CURVE_FX0), svyk, &k);
    k.y[MFMC_MF6_CURVE_GYK] = curve_one(&k, MFMC_MF6_CURVE_GYK);
    k.y[MFMC_MF6_CURVE_GYK0] = curve_one(&k, MFMC_MF6_CURVE_GYK0);
    return mfmc_mf6_gyk_finish(&k);
}

MFMC_MF6_FN double mfmc_mf6_cr_arg(const mfmc_params *p, const mfmc_mf6_point *pt,
                       const mfmc_mf6_mz0_out *mz0, double gyk)
{
    const double r0 = p->UNLOADED_RADIUS;
    double x;
    /* TS-20 */
    double mzp90 = mz0->mzp_inf * MF6_2_PI * vm_atan(p->QCRP2 * r0 * fabs(pt->phit)) * gyk;
    if (mz0->drp != 0.0) {
        x = mzp90 / fabs(mz0->drp);                                          /* TS-21 */
    } else if (mzp90 == 0.0) {
        /* phit = 0 gives 0/0.  Use the limit phit -> 0: Drp ~ Kzgr0 R0 phit/(1 -
         * eps_gamma) and Mzp90 ~ Mzp_inf (2/pi) QCRP2 R0 |phit| Gyk. */
        double num = mz0->mzp_inf * MF6_2_PI * p->QCRP2 * gyk * fabs(1.0 - pt->eps_gamma);
        double den = fabs(mz0->kzgr0);
        if (den > 0.0)
            x = num / den;
        else
            x = num == 0.0 ? 0.0 : (num > 0.0 ? MFMC_MF6_CR_ARG_MAX : -MFMC_MF6_CR_ARG_MAX);
    } else {
        /* Drp = 0 with Mzp90 != 0 (Kzgr0 = 0): x = +-Inf in MFeval */
        x = mzp90 > 0.0 ? MFMC_MF6_CR_ARG_MAX : -MFMC_MF6_CR_ARG_MAX;
    }
    /* |x| is bounded so that the cosh of TS-21 stays finite and continuous */
    if (x > MFMC_MF6_CR_ARG_MAX)
        x = MFMC_MF6_CR_ARG_MAX;
    if (x < -MFMC_MF6_CR_ARG_MAX)
        x = -MFMC_MF6_CR_ARG_MAX;
    return x;
}

MFMC_MF6_FN double mfmc_mf6_cos_cr(double x, double u)
{
    /* TS-21: Re cos(zeta7 u) for zeta7 = (2/pi) acos(x) = a + i b:
     * cos(a u) cosh(b u) (the sin sinh part is imaginary). */
    if (x > 1.0)
        return cosh(MF6_2_PI * acosh(x) * u);                  /* a = 0 */
    if (x < -1.0)
        return vm_cos(2.0 * u) * cosh(MF6_2_PI * acosh(-x) * u);  /* a = 2 */
    return vm_cos(MF6_2_PI * acos(x) * u);                        /* b = 0 */
}
