/*
 * mc_point.c -- one point of the motorcycle form (FITTYP 97) in the thesis pipeline, legacy
 * or improved model: the part of mfmc_eval_steady / mfmc_eval_wheel after the contact
 * (evaluate.c), namely the input limits, the form (mf_mc.c), the rolling resistance, the
 * moments in W and T and the transfer to C.
 *
 * One source for three builds, as mf_mc.c (mf_mc.h, MFMC_MC_FN): the library's external
 * functions; the x86-64-v3 copy (mc_scalar_v3.c, the _v3 entries the scalar call uses
 * where the processor has AVX2); and the batch kernel (mc_batch.c), which inlines these
 * functions, the stages and the form into one vectorised loop over a block of points.
 * Written for that loop: no libm call, no loop, and branches the vectoriser if-converts
 * (in a vector lane both sides of the lift-off test are computed and one is selected).
 */
#include <string.h>

#include "result.h"
#include "stages.h"

MFMC_MC_FN void mfmc_mc_thesis_point(const mfmc_mc_const *mc, const mfmc_params *p,
                                     double r0, int improved, int checks, double fz,
                                     double kappa, double alpha, double gamma, double vx,
                                     double phit, double pressure, double omega,
                                     int has_omega, const mfmc_contact *c, double cz,
                                     double re, mfmc_result *r)
{
    mfmc_mc_forces f;
    double fl = fz, kl = kappa, al = alpha, gl = gamma, fr, my;
    int limits;

    mfmc_point_begin(p, fz, kappa, alpha, gamma, phit, vx, pressure, omega, has_omega, c, cz,
                     re, r);
    if (fz <= 0.0) {
        mfmc_thesis_liftoff(improved, r0, p->MC_SIGMA_KAPPA, c, r);
        return;
    }
    /* the form at the limited inputs (fz_used ... gamma_used say which) */
    limits = mfmc_mc_input_limits(mc, p, checks, &fl, &kl, &al, &gl);
    mfmc_mc_eval(mc, p, fl, kl, al, gl, vx, &f);
    r->flags |= limits;
    r->fz_used = fl;
    r->kappa_used = kl;
    r->alpha_used = al;
    r->gamma_used = gl;
    r->fx = f.fx;
    r->fy = f.fy;
    r->mx = f.mx;
    r->t = f.t;
    r->mzr = f.mzr;
    r->mux = f.mux;
    r->muy = f.muy;
    r->kxk = f.kxk;
    r->kya = f.kya;
    r->sigmax = f.sigmax;
    r->sigmay = f.sigmay;
    r->cx = p->LONGITUDINAL_STIFFNESS;
    r->cy = p->LATERAL_STIFFNESS;
    r->pressure = r->pressure_used; /* the given pressure, INFLPRES for 0 */
    /* The rolling resistance at the load and camber of the point (not the limited ones),
     * none at standstill and reversed when reversing: the continuous sign of Vx (slip.c)
     * keeps My continuous at Vx = 0.  Improved: Mrr about yt (6.27-6.28), the MF aligning
     * moment about zt (6.20-6.21); legacy: both in W (A.22). */
    if (improved)
        my = mfmc_rr_improved(p, fz, gamma, &fr);
    else
        my = mfmc_rr_legacy(p, fz, c->rl, &fr);
    my *= mfmc_slip_sign(vx, mfmc_slip_vlow(p));
    mfmc_thesis_moments(improved, r0, my, f.mz, fr, c, r);
}

MFMC_MC_FN void mfmc_mc_steady_point(const mfmc_mc_const *mc, const mfmc_params *p,
                                     const mfmc_geometry *g, int improved, int checks,
                                     double fz, double kappa, double alpha, double gamma,
                                     double vx, double phit, double pressure, double omega,
                                     int has_omega, mfmc_result *r)
{
    mfmc_contact c;
    double cz, re;
    fz = fz > 0.0 ? fz : 0.0;
    mfmc_steady_contact(g, p, improved, gamma, fz, &c, &cz, &re);
    memset(r, 0, sizeof *r);
    mfmc_mc_thesis_point(mc, p, g->r0, improved, checks, fz, kappa, alpha, gamma, vx, phit,
                         pressure, omega, has_omega, &c, cz, re, r);
    r->model = improved ? MFMC_MODEL_IMPROVED : MFMC_MODEL_LEGACY;
}
