/*
 * slip.c -- slip quantities (thesis A.8-A.12) and their first-order relaxation
 * (A.23-A.26).
 *
 * A host passes through Vx = 0 (standing start, stopping): every division by |Vx| uses
 * max(|Vx|, vlow) instead, and the sign of Vx is the continuous vx / max(|vx|, vlow), so
 * the slips are finite and continuous for every speed, and exact above vlow.
 */
#include <math.h>

#include "stages.h"
#include "vmath.h"

MFMC_STAGE_FN double mfmc_slip_vlow(const mfmc_params *p)
{
    return p->VXLOW > 1e-3 ? p->VXLOW : 1e-3;
}

MFMC_STAGE_FN double mfmc_slip_sign(double vx, double vlow)
{
    double d = fabs(vx) > vlow ? fabs(vx) : vlow;
    return vx / d;
}

MFMC_STAGE_FN void mfmc_slip_steady(double vx, double vy, double omega, double re,
                                    double vlow, mfmc_slip *s)
{
    double avx = fabs(vx) > vlow ? fabs(vx) : vlow;
    s->vsx = vx - omega * re;          /* (A.8) */
    s->vsy = vy;                       /* (A.9) */
    /* (A.10) kappa = -Vsx / Vx, with 1/Vx read as sign(Vx) / max(|Vx|, vlow) */
    s->kappa = -s->vsx / avx * mfmc_slip_sign(vx, vlow);
    s->alpha = vm_atan(s->vsy / avx);  /* (A.11) */
    s->du_dt = 0.0;
    s->dv_dt = 0.0;
}

MFMC_STAGE_FN void mfmc_slip_transient(double vx, double vy, double omega, double re,
                                       double vlow, double u, double v, double sigma_kappa,
                                       double sigma_alpha, mfmc_slip *s)
{
    s->vsx = vx - omega * re; /* (A.8) */
    s->vsy = vy;              /* (A.9) */
    /* (A.23): sigma_k du/dt + |Vx| u = -sigma_k Vsx;  (A.24) likewise for v */
    s->du_dt = -s->vsx - fabs(vx) * u / sigma_kappa;
    s->dv_dt = -s->vsy - fabs(vx) * v / sigma_alpha;
    /* (A.25): kappa' = u / sigma_k sign(Vx), with the continuous sign */
    s->kappa = u / sigma_kappa * mfmc_slip_sign(vx, vlow);
    /* (A.26) alpha' = atan(v / sigma_a), [decision] with the sign that makes the steady
     * solution v = -sigma_a Vsy/|Vx| give alpha' = atan(Vsy/|Vx|) = alpha of (A.11): the
     * thesis takes A.24 from the book's adapted-SAE axes, where Vsy has the other sign. */
    s->alpha = -vm_atan(v / sigma_alpha);
}
