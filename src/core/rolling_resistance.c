/*
 * rolling_resistance.c -- the rolling-resistance moment: legacy in W with a constant
 * coefficient (A.22, 4.11), improved in the camber-rotated T axes with a camber- and
 * load-dependent coefficient (6.18-6.28).
 */
#include "stages.h"

/*
 * [decision] The legacy coefficient is the constant QSY1 LMY.  The text under (A.22) says
 * that in simulation fr "is determined as a function of the longitudinal force Fx and the
 * longitudinal velocity Vx", but the thesis gives neither that function nor coefficients
 * for it (MF-Tyre 5.x's My form, QSY1 + QSY2 Fx/Fz0 + QSY3 |Vx/V0| + QSY4 (Vx/V0)^4, is
 * one such function; it is the MF 5.2 path of this library, not the motorcycle form).  Its
 * outputs imply nearly constant values: Table 3.1, front Myw = -5.9 N m at Fzw = 1310.3 N
 * and Rl = h / cos(gamma) = 0.2129 m / cos(48.46 deg) = 0.321 m give fr = 1.40 %, the rear
 * 1.35 %, against the 1.5 % its processing assumed (C.24).  A constant reproduces those
 * to the printed digits at one operating point; a file sets QSY1 = 0.0140 / 0.0135 to do so
 * (data/README.md).
 */
MFMC_STAGE_FN double mfmc_rr_legacy(const mfmc_params *p, double fz, double rl, double *fr)
{
    *fr = p->QSY1 * p->LMY;
    return -fz * rl * *fr; /* (A.22): My = -Fz Rl fr */
}

MFMC_STAGE_FN double mfmc_rr_improved(const mfmc_params *p, double fz, double gamma,
                                      double *fr)
{
    double g2 = gamma * gamma;
    /* (6.28): fr = qsy1 + qsy5 gamma^2 + qsy6 (Fzw/Fz0) gamma^2 */
    double f = p->QSY1 + p->QSY5 * g2 + p->QSY6 * (fz / p->FNOMIN) * g2;
    *fr = p->LMY * f;
    return -fz * p->UNLOADED_RADIUS * *fr; /* (6.27): Mrr = -Fzw R0 lambda_my fr */
}
