/*
 * mf_mc.c -- the motorcycle Magic Formula of de Vries & Pacejka (1997) as used by Sharp,
 * Evangelou & Limebeer (2004): thesis Appendix A.2 (A.13-A.21), coefficient-level form of
 * mc-magic-formula.md.
 *
 * Structure of one evaluation (each sub-term is computed once; the transcendental functions
 * of all of them in five rounds of independent pieces side by side, mc_curves):
 *   pure slip   Fx0 (A.16), Fy0 with the camber arctan INSIDE the sine (A.17), the
 *               gamma = 0 force Fy00 that the trail acts on (A.18)
 *   trail       t (A.19-A.20) on the equivalent slip angle alpha_t, residual torque Mzr
 *   combined    cosine weights G_xalpha, G_ykappa (1 at pure slip)
 *   moments     Mz = -t G_ykappa Fy00 + Mzr (A.18), Mx (A.21)
 *   relaxation  sigma_alpha = Ky (c1 + c2 V + c3 V^2), sigma_kappa constant
 * then the ISO signs of the [decision] in mc-magic-formula.md (see mf_mc.h).
 *
 * Smoothness and finiteness (the caller evaluates millions of points, some at lift-off,
 * standstill or full lean):
 *   - Every stiffness factor B = K / (C D) has K and D proportional to Fz; the ratio is
 *     formed from the load-normalised K/Fz and D/Fz, so it stays finite as Fz -> 0 and all
 *     forces and moments go to zero continuously (Fz <= 0 is evaluated as Fz = 0).
 *   - sgn(kappa) in Ex and sgn(alpha) in Ey only change the curvature term, which is
 *     multiplied by (B x - arctan B x) = O(x^3); Fx0(0) = 0 and Fy0's alpha part is 0 at
 *     alpha = 0, so Fx and Fy are continuous (even C^2) there whatever sgn(0) is.
 *   - alpha_t = sgn(alpha) sqrt(alpha^2 + (Kx kappa / Ky0)^2) only enters t through an odd
 *     argument inside a cosine, and alpha_r only through cos(arctan(Br alpha_r)); both are
 *     even, so the magnitude is used and the sign is not needed: t and Mzr are continuous
 *     at alpha = 0 also under combined slip (a literal sgn(0) = 0 would jump).
 *   - |gamma| in Bt, Dt, Dr gives a kink, not a jump, at gamma = 0.
 *   - The sine form's argument B x - E (B x - arctan B x) is written B x (1 - E) +
 *     E arctan(B x), which never forms inf - inf.
 *   - No E factor is clamped at 1 (the specification does not): clamping would put a
 *     kink in the coefficient dependence.  The published sets keep Ey < 1 up to 85 deg.
 */
#include <math.h>
#include <stdio.h>

#include "internal.h"

#define HALF_PI (0.5 * MFMC_PI)
#define TWO_OVER_PI (2.0 / MFMC_PI)
#define SLIP_LIMIT 1e6      /* |kappa|, |alpha| beyond this change nothing visible */
#define FZ_MAX_FACTOR 50.0  /* loads above 50 Fz0 are evaluated at 50 Fz0 */
#define TINY 1e-12          /* floor of the magnitude of a denominator */

/* The small helpers: ordinary static functions, always inlined into the batch kernel. */
#if MFMC_MC_VECTOR && defined(__GNUC__)
#define MC_HELPER static inline __attribute__((always_inline, unused))
#else
#define MC_HELPER static
#endif

/* Denominator with its magnitude kept >= TINY (sign kept, +TINY at 0). */
MC_HELPER double dsafe(double x)
{
    if (x >= 0.0)
        return x < TINY ? TINY : x;
    return x > -TINY ? -TINY : x;
}

MC_HELPER double clampd(double x, double lo, double hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

/* The argument of the sine form (A.13): B x - E (B x - arctan B x), bx = B x. */
MC_HELPER double mf_arg(double bx, double e)
{
    return bx * (1.0 - e) + e * vm_atan(bx);
}

/* sin(k arctan z) / z given its numerator s = sin(k arctan z), with its limit k at z = 0
 * (series to O(z^4), exact to rounding for |z| < 1e-4).  Ky = pKy1 Fz0 sin(pKy2 arctan z)
 * / ... with z proportional to Fz, so Ky / Fz needs this quotient. */
MC_HELPER double sin_atan_over_given(double k, double z, double s)
{
    return fabs(z) < 1e-4 ? k - z * z * (k / 3.0 + k * k * k / 6.0) : s / z;
}

MC_HELPER double sin_atan_over(double k, double z)
{
    return sin_atan_over_given(k, z, vm_sin(k * vm_atan(z)));
}

/* Before a loop over independent pieces of one point (its curves): a vector loop in the
 * scalar entries, fully unrolled in the vectorised batch, whose lanes are points -- the
 * scheme of mf6.h (MFMC_MF6_SIDE_BY_SIDE), for the same reasons.  A lane performs the
 * operations of the piece alone, so the doubles are those of one piece after another. */
#if MFMC_MC_VECTOR && defined(__GNUC__)
#define MC_SIDE_BY_SIDE _Pragma("GCC unroll 8")
#elif defined(__GNUC__) && !defined(__clang__)
#define MC_SIDE_BY_SIDE _Pragma("omp simd")
#else
#define MC_SIDE_BY_SIDE
#endif

#if !MFMC_MC_VECTOR && !MFMC_MC_V3
#define REQUIRE(cond, ...)                              \
    do {                                                \
        if (!(cond)) {                                  \
            if (errbuf && errlen)                       \
                snprintf(errbuf, errlen, __VA_ARGS__);  \
            return MFMC_EPARAM;                         \
        }                                               \
    } while (0)

/* Every key this form reads: each must be finite (checked here as well as at handle
 * creation, so that the stage is safe on its own). */
static const int used_keys[] = {
    MFMC_P_FNOMIN, MFMC_P_UNLOADED_RADIUS, MFMC_P_QSX1, MFMC_P_QSX2, MFMC_P_QSX3,
    MFMC_P_MC_CX, MFMC_P_MC_PDX1, MFMC_P_MC_PDX2, MFMC_P_MC_PEX1, MFMC_P_MC_PEX2,
    MFMC_P_MC_PEX3, MFMC_P_MC_PEX4, MFMC_P_MC_PKX1, MFMC_P_MC_PKX2, MFMC_P_MC_PKX3,
    MFMC_P_MC_CXA, MFMC_P_MC_RBX1, MFMC_P_MC_RBX2, MFMC_P_MC_CY, MFMC_P_MC_PDY1,
    MFMC_P_MC_PDY2, MFMC_P_MC_PDY3, MFMC_P_MC_PEY1, MFMC_P_MC_PEY2, MFMC_P_MC_PEY4,
    MFMC_P_MC_PKY1, MFMC_P_MC_PKY2, MFMC_P_MC_PKY3, MFMC_P_MC_PKY4, MFMC_P_MC_PKY5,
    MFMC_P_MC_CGAMMA, MFMC_P_MC_PKY6, MFMC_P_MC_PKY7, MFMC_P_MC_EGAMMA, MFMC_P_MC_RBY1,
    MFMC_P_MC_RBY2, MFMC_P_MC_RBY3, MFMC_P_MC_CYK, MFMC_P_MC_RC, MFMC_P_MC_CT,
    MFMC_P_MC_QBZ1, MFMC_P_MC_QBZ2, MFMC_P_MC_QBZ5, MFMC_P_MC_QBZ6, MFMC_P_MC_QBZ9,
    MFMC_P_MC_QBZ10, MFMC_P_MC_QDZ1, MFMC_P_MC_QDZ2, MFMC_P_MC_QDZ3, MFMC_P_MC_QDZ4,
    MFMC_P_MC_QDZ8, MFMC_P_MC_QDZ9, MFMC_P_MC_QDZ10, MFMC_P_MC_QDZ11, MFMC_P_MC_QEZ1,
    MFMC_P_MC_QEZ2, MFMC_P_MC_QEZ5, MFMC_P_MC_QHZ3, MFMC_P_MC_QHZ4, MFMC_P_MC_C1,
    MFMC_P_MC_C2, MFMC_P_MC_C3, MFMC_P_MC_SIGMA_KAPPA, MFMC_P_LFZO, MFMC_P_LCX,
    MFMC_P_LMUX, MFMC_P_LEX, MFMC_P_LKX, MFMC_P_LCY, MFMC_P_LMUY, MFMC_P_LEY, MFMC_P_LKY,
    MFMC_P_LKYC, MFMC_P_LTR, MFMC_P_LRES, MFMC_P_LXAL, MFMC_P_LYKA, MFMC_P_LMX,
    MFMC_P_LVMX, MFMC_P_LSGAL, MFMC_P_LSGKP,
};

int mfmc_mc_prepare(mfmc_mc_const *c, const mfmc_params *p, char *errbuf, size_t errlen)
{
    const double g2max = HALF_PI * HALF_PI; /* the model is validated for |gamma| <= 90 deg */
    mfmc_mc_const k;

    if (errbuf && errlen)
        errbuf[0] = '\0';
    if (!c || !p) {
        if (errbuf && errlen)
            snprintf(errbuf, errlen, "mfmc_mc_prepare: NULL argument");
        return MFMC_EINVAL;
    }
    for (size_t i = 0; i < sizeof used_keys / sizeof used_keys[0]; i++)
        REQUIRE(isfinite(*mfmc_param_cptr(p, used_keys[i])), "%s is not a finite number",
                mfmc_param_info_get(used_keys[i])->key);
    REQUIRE(p->FNOMIN * p->LFZO > 0.0, "FNOMIN * LFZO must be > 0 (are %g, %g)", p->FNOMIN,
            p->LFZO);
    REQUIRE(p->UNLOADED_RADIUS > 0.0, "UNLOADED_RADIUS must be > 0 (is %g)",
            p->UNLOADED_RADIUS);
    REQUIRE(p->MC_CX * p->LCX > 0.0, "MC_CX * LCX must be > 0 (are %g, %g)", p->MC_CX, p->LCX);
    REQUIRE(p->MC_CY * p->LCY > 0.0, "MC_CY * LCY must be > 0 (are %g, %g)", p->MC_CY, p->LCY);
    REQUIRE(p->MC_CGAMMA > 0.0, "MC_CGAMMA must be > 0 (is %g)", p->MC_CGAMMA);
    REQUIRE(p->LMUX > 0.0, "LMUX must be > 0 (is %g)", p->LMUX);
    REQUIRE(p->LMUY > 0.0, "LMUY must be > 0 (is %g)", p->LMUY);
    REQUIRE(p->MC_PDX1 > 0.0, "MC_PDX1 must be > 0 (is %g): it is the friction "
            "coefficient at the nominal load", p->MC_PDX1);
    REQUIRE(p->MC_PDY1 > 0.0, "MC_PDY1 must be > 0 (is %g): it is the friction "
            "coefficient at the nominal load", p->MC_PDY1);
    REQUIRE(p->MC_PKX1 > 0.0, "MC_PKX1 must be > 0 (is %g): the motorcycle form uses "
            "positive stiffness factors and ISO signs on output", p->MC_PKX1);
    REQUIRE(p->MC_PKY1 > 0.0, "MC_PKY1 must be > 0 (is %g): the motorcycle form uses "
            "positive stiffness factors and ISO signs on output", p->MC_PKY1);
    REQUIRE(p->MC_PKY2 > 0.0, "MC_PKY2 must be > 0 (is %g)", p->MC_PKY2);
    REQUIRE(p->MC_PKY3 > 0.0, "MC_PKY3 must be > 0 (is %g)", p->MC_PKY3);
    REQUIRE(p->MC_PKY3 + p->MC_PKY4 * g2max > 0.0,
            "MC_PKY3 + MC_PKY4 (pi/2)^2 must be > 0 so that Ky is defined up to 90 deg "
            "camber (is %g)", p->MC_PKY3 + p->MC_PKY4 * g2max);
    REQUIRE(1.0 + p->MC_PKY5 * g2max > 0.0,
            "1 + MC_PKY5 (pi/2)^2 must be > 0 so that Ky is defined up to 90 deg camber "
            "(is %g)", 1.0 + p->MC_PKY5 * g2max);
    REQUIRE(1.0 + p->MC_PDY3 * g2max > 0.0,
            "1 + MC_PDY3 (pi/2)^2 must be > 0 so that Dy is defined up to 90 deg camber "
            "(is %g)", 1.0 + p->MC_PDY3 * g2max);
    /* exp(pKx3 dfz), exp(pDy2 dfz) with dfz <= 49 must not overflow */
    REQUIRE(fabs(p->MC_PKX3) <= 10.0, "MC_PKX3 must lie in [-10, 10] (is %g)", p->MC_PKX3);
    REQUIRE(fabs(p->MC_PDY2) <= 10.0, "MC_PDY2 must lie in [-10, 10] (is %g)", p->MC_PDY2);
    REQUIRE(p->MC_RC >= 0.0, "MC_RC (crown radius) must be >= 0 (is %g)", p->MC_RC);
    REQUIRE(p->MC_SIGMA_KAPPA >= 0.0, "MC_SIGMA_KAPPA must be >= 0 (is %g)",
            p->MC_SIGMA_KAPPA);
    REQUIRE(p->LKX >= 0.0, "LKX must be >= 0 (is %g)", p->LKX);
    REQUIRE(p->LKY > 0.0, "LKY must be > 0 (is %g)", p->LKY);
    REQUIRE(p->LKYC >= 0.0, "LKYC must be >= 0 (is %g)", p->LKYC);
    REQUIRE(p->LTR >= 0.0, "LTR must be >= 0 (is %g)", p->LTR);
    REQUIRE(p->LSGAL >= 0.0, "LSGAL must be >= 0 (is %g)", p->LSGAL);
    REQUIRE(p->LSGKP >= 0.0, "LSGKP must be >= 0 (is %g)", p->LSGKP);

    k.fz0 = p->FNOMIN * p->LFZO;
    k.inv_fz0 = 1.0 / k.fz0;
    k.fz_max = FZ_MAX_FACTOR * k.fz0;

    k.cx = p->MC_CX * p->LCX;
    k.pdx1 = p->MC_PDX1 * p->LMUX;
    k.pdx2 = p->MC_PDX2 * p->LMUX;
    k.pex1 = p->MC_PEX1 * p->LEX;
    k.pex2 = p->MC_PEX2 * p->LEX;
    k.pex3 = p->MC_PEX3 * p->LEX;
    k.pex4 = p->MC_PEX4;
    k.pkx1 = p->MC_PKX1 * p->LKX;
    k.pkx2 = p->MC_PKX2 * p->LKX;
    k.pkx3 = p->MC_PKX3;

    k.cy = p->MC_CY * p->LCY;
    k.pdy1 = p->MC_PDY1 * p->LMUY;
    k.pdy2 = p->MC_PDY2;
    k.pdy3 = p->MC_PDY3;
    k.pey1 = p->MC_PEY1 * p->LEY;
    k.pey2 = p->MC_PEY2 * p->LEY;
    k.pey4 = p->MC_PEY4 * p->LEY;
    k.pky1 = p->MC_PKY1 * p->LKY;
    k.pky2 = p->MC_PKY2;
    k.pky3 = p->MC_PKY3;
    k.pky4 = p->MC_PKY4;
    k.pky5 = p->MC_PKY5;
    k.cg = p->MC_CGAMMA;
    k.pky6 = p->MC_PKY6 * p->LKYC;
    k.pky7 = p->MC_PKY7 * p->LKYC;
    k.eg = p->MC_EGAMMA;

    k.cxa = p->MC_CXA;
    k.rbx1 = p->MC_RBX1 * p->LXAL;
    k.rbx2 = p->MC_RBX2;
    k.rby1 = p->MC_RBY1 * p->LYKA;
    k.rby2 = p->MC_RBY2;
    k.rby3 = p->MC_RBY3;
    k.cyk = p->MC_CYK;

    k.rc = p->MC_RC;
    k.rc_fz0 = p->MC_RC / k.fz0;
    k.ct = p->MC_CT;
    k.qbz1 = p->MC_QBZ1;
    k.qbz2 = p->MC_QBZ2;
    k.qbz5 = p->MC_QBZ5;
    k.qbz6 = p->MC_QBZ6;
    k.qbz9 = p->MC_QBZ9;
    k.qbz10 = p->MC_QBZ10;
    k.qdz1 = p->MC_QDZ1 * p->LTR;
    k.qdz2 = p->MC_QDZ2 * p->LTR;
    k.qdz3 = p->MC_QDZ3;
    k.qdz4 = p->MC_QDZ4;
    k.qdz8 = p->MC_QDZ8 * p->LRES;
    k.qdz9 = p->MC_QDZ9 * p->LRES;
    k.qdz10 = p->MC_QDZ10 * p->LRES;
    k.qdz11 = p->MC_QDZ11 * p->LRES;
    k.qez1 = p->MC_QEZ1;
    k.qez2 = p->MC_QEZ2;
    k.qez5 = p->MC_QEZ5;
    k.qhz3 = p->MC_QHZ3;
    k.qhz4 = p->MC_QHZ4;

    k.mx_r0 = p->UNLOADED_RADIUS * p->LMX;
    k.qsx1 = p->QSX1 * p->LVMX;
    k.qsx2 = p->QSX2;
    k.qsx3 = p->QSX3;

    k.c1 = p->MC_C1 * p->LSGAL;
    k.c2 = p->MC_C2 * p->LSGAL;
    k.c3 = p->MC_C3 * p->LSGAL;
    k.sigma_kappa = p->MC_SIGMA_KAPPA * p->LSGKP;

    *c = k;
    return MFMC_OK;
}

#endif /* !MFMC_MC_VECTOR && !MFMC_MC_V3 */

/* The helpers below are inlined into each caller, so that mfmc_mc_eval runs the same
 * straight-line code as a single function would.  The entries inline every call in them
 * (MC_FLATTEN), the kernels of vmath.h included, which mc_curves's loops need in order to
 * vectorise (mf6.h, MFMC_MF6_INLINE_ALL) and which saves the baseline build a call per
 * sine or cosine. */
#if defined(__GNUC__)
#define MC_INLINE static inline __attribute__((always_inline))
#define MC_FLATTEN __attribute__((flatten))
#else
#define MC_INLINE static inline
#define MC_FLATTEN
#endif

/* The pure-slip forces and the combined-slip weights of one (clamped) point. */
typedef struct mc_slip {
    double dfz, g2, ag, sa;
    double mux, kxn, fx0;       /* A.16: Dx/Fz, Kx/Fz, Fx0 */
    double muy0, ky0n, by0;     /* A.18: the gamma = 0 force Fy00 */
    double fy00;
    double muy, kyn, fy0;       /* A.17: Dy/Fz, Ky/Fz, Fy0 */
    double gxa, gyk;            /* combined-slip weights */
    double rsq;                 /* (Kx kappa / Ky0)^2, limited (the trail and Mzr) */
    double dt, cos_trail, cos_t; /* the trail t = Dt cos_trail cos_t (A.19-A.20) */
} mc_slip;

/* One input against a limit pair: its clipped value, with the flag bit when it changed. */
MC_INLINE double limit_one(double x, double lo, double hi, int bit, int *flags)
{
    double y = clampd(x, lo, hi);
    if (y != x)
        *flags |= bit;
    return y;
}

/* The input limits of mfmc_mc_eval (mf_mc.h), the safety limits of the form; returns the
 * MFMC_FLAG_CLIP_* bits of the inputs it changed (lift-off, Fz <= 0, is not a clip). */
MC_INLINE int mc_limits(const mfmc_mc_const *c, double *fz, double *kappa, double *alpha,
                        double *gamma)
{
    int f = 0;
    /* Lift-off: evaluate at Fz = 0, where every force and moment is 0 and the friction
     * coefficients keep their limit, so the outputs are continuous through Fz = 0. */
    if (*fz < 0.0)
        *fz = 0.0;
    *fz = limit_one(*fz, 0.0, c->fz_max, MFMC_FLAG_CLIP_FZ, &f);
    *kappa = limit_one(*kappa, -SLIP_LIMIT, SLIP_LIMIT, MFMC_FLAG_CLIP_KAPPA, &f);
    *alpha = limit_one(*alpha, -SLIP_LIMIT, SLIP_LIMIT, MFMC_FLAG_CLIP_ALPHA, &f);
    *gamma = limit_one(*gamma, -HALF_PI, HALF_PI, MFMC_FLAG_CLIP_GAMMA, &f);
    return f;
}

MFMC_MC_FN int mfmc_mc_input_limits(const mfmc_mc_const *c, const mfmc_params *p,
                                    int checks, double *fz, double *kappa, double *alpha,
                                    double *gamma)
{
    int f = 0;
    if (checks) {
        /* the MF 6 limit checks (IN-10 of mf6-equations.md): kappa, alpha, gamma clipped
         * to their ranges, Fz capped at FZMAX; below FZMIN only flagged (MFeval has no
         * lower clip on Fz itself) */
        *kappa = limit_one(*kappa, p->KPUMIN, p->KPUMAX, MFMC_FLAG_CLIP_KAPPA, &f);
        *alpha = limit_one(*alpha, p->ALPMIN, p->ALPMAX, MFMC_FLAG_CLIP_ALPHA, &f);
        *gamma = limit_one(*gamma, p->CAMMIN, p->CAMMAX, MFMC_FLAG_CLIP_GAMMA, &f);
        if (*fz > p->FZMAX) {
            *fz = p->FZMAX;
            f |= MFMC_FLAG_CLIP_FZ;
        } else if (*fz > 0.0 && *fz < p->FZMIN) {
            f |= MFMC_FLAG_CLIP_FZ;
        }
    }
    /* the safety limits of the form itself, the ones mfmc_mc_eval applies */
    {
        int s = mc_limits(c, fz, kappa, alpha, gamma);
        f |= s ? s | MFMC_FLAG_CLIP_SAFETY : 0;
    }
    return f ? f | MFMC_FLAG_CLIPPED : 0;
}

/* Ky0 / Fz (A.18): the gamma = 0 cornering stiffness over the load. */
MC_INLINE double ky0n_of(const mfmc_mc_const *c, double fz)
{
    return c->pky1 * sin_atan_over(c->pky2, fz * c->inv_fz0 / c->pky3) / c->pky3;
}

/* Ky / Fz (A.17) at gamma != 0:
 * Ky = pKy1 Fz0 sin(pKy2 arctan(Fz / ((pKy3 + pKy4 g^2) Fz0))) / (1 + pKy5 g^2) */
MC_INLINE double kyn_of(const mfmc_mc_const *c, double fz, double g2)
{
    double d3 = dsafe(c->pky3 + c->pky4 * g2);
    return c->pky1 * sin_atan_over(c->pky2, fz * c->inv_fz0 / d3) / d3
           / dsafe(1.0 + c->pky5 * g2);
}

/* sigma_alpha = Ky (c1 + c2 V + c3 V^2), kyn = Ky/Fz; a negative polynomial (not with the
 * published sets) is taken as 0, a relaxation length cannot be negative. */
MC_INLINE double sigma_alpha(const mfmc_mc_const *c, double kyn, double fz, double vx)
{
    double poly;
    vx = clampd(fabs(vx), 0.0, 1e4);  /* keeps c3 V^2 finite for any finite input */
    poly = c->c1 + (c->c2 + c->c3 * vx) * vx;
    return kyn * fz * (poly > 0.0 ? poly : 0.0);
}

/* The curves of a point, each piece's slot in the side-by-side loops of mc_curves. */
enum {
    MC_FX0, MC_FY00, MC_FY_ALPHA, MC_FY_GAMMA, MC_TRAIL, MC_GXA, MC_GYK, MC_NCURVES = 8
};

/*
 * Pure slip (A.16-A.18), the trail's cosine (A.19-A.20) and the combined-slip weights at a
 * clamped point: every transcendental function of the form, 26 of them, in five rounds of
 * independent pieces computed side by side (MC_SIDE_BY_SIDE) instead of one chain after
 * another:
 *   1. exp of the two load factors (Kx/Fz, Dy0/Fz);
 *   2. arctan of the Ky0 and Ky arguments and of the trail's Et argument;
 *   3. the sines of the two Ky, and cos(alpha) of the trail (A.19);
 *   4. the curves' inner arctan(B x (1 - E) + E arctan(B x)) (A.13): Fx0, Fy00, the alpha and
 *      gamma parts of Fy0, the trail, G_xalpha, G_ykappa (the weights with E = 0, for
 *      which the form gives arctan(B x) bit for bit);
 *   5. their sines and cosines.
 * Unused lanes hold finite values and are ignored.  Every value is the same double as
 * when the pieces are evaluated one by one (each lane performs that piece's operations).
 * Shortcuts that select rather than skip: Fx0 = 0 and G_ykappa = 1 at kappa = 0, and at
 * gamma = 0 Fy0 = Fy00 (every term reduces to it exactly).
 */
MC_INLINE void mc_curves(const mfmc_mc_const *c, double fz, double kappa, double alpha,
                         double gamma, mc_slip *o)
{
    double sk, bx, ex, by, ey, kgn, bg, bxa, byk, d3, z0, z1, bt, et, ratio;
    double ein[2], eout[2];
    double ain[4], aout[4], sin_in[4], sout[4];
    int scos[4];
    double b[MC_NCURVES], x[MC_NCURVES], e[MC_NCURVES], w[MC_NCURVES], y[MC_NCURVES];
    int cosine[MC_NCURVES];

    o->dfz = fz * c->inv_fz0 - 1.0;
    o->g2 = gamma * gamma;
    o->ag = fabs(gamma);
    sk = (kappa > 0.0) - (kappa < 0.0);
    o->sa = (alpha > 0.0) - (alpha < 0.0);

    /* ---- round 1: the load factors ---- */
    ein[0] = c->pkx3 * o->dfz;
    ein[1] = c->pdy2 * o->dfz;
    MC_SIDE_BY_SIDE
    for (int i = 0; i < 2; i++)
        eout[i] = vm_exp(ein[i]);
    o->mux = c->pdx1 + c->pdx2 * o->dfz;                   /* Dx / Fz (A.16) */
    o->kxn = (c->pkx1 + c->pkx2 * o->dfz) * eout[0];       /* Kx / Fz */
    o->muy0 = c->pdy1 * eout[1];                           /* Dy0 / Fz (A.18) */

    /* ---- rounds 2 and 3: Ky0, Ky (A.17, A.18) and the trail's Et, cos(alpha) ---- */
    bt = (c->qbz1 + c->qbz2 * o->dfz) * (1.0 + c->qbz5 * o->ag + c->qbz6 * o->g2);
    d3 = dsafe(c->pky3 + c->pky4 * o->g2);
    z0 = fz * c->inv_fz0 / c->pky3;
    z1 = fz * c->inv_fz0 / d3;
    ain[0] = z0;
    ain[1] = z1;
    ain[2] = bt * c->ct * alpha;
    ain[3] = 0.0;
    MC_SIDE_BY_SIDE
    for (int i = 0; i < 4; i++)
        aout[i] = vm_atan(ain[i]);
    sin_in[0] = c->pky2 * aout[0], scos[0] = 0;
    sin_in[1] = c->pky2 * aout[1], scos[1] = 0;
    sin_in[2] = alpha, scos[2] = 1;  /* cos(alpha) of the trail (A.19; see mfmc_mc_eval) */
    sin_in[3] = 0.0, scos[3] = 0;
    MC_SIDE_BY_SIDE
    for (int i = 0; i < 4; i++)
        sout[i] = vm_sin_or_cos(sin_in[i], scos[i]);
    o->ky0n = c->pky1 * sin_atan_over_given(c->pky2, z0, sout[0]) / c->pky3; /* Ky0 / Fz */
    o->cos_t = sout[2];
    et = (c->qez1 + c->qez2 * o->dfz) * (1.0 + c->qez5 * gamma * TWO_OVER_PI * aout[2]);

    /* ---- the curves' coefficients ---- */
    bx = o->kxn / dsafe(c->cx * o->mux);                   /* Bx = Kx / (Cx Dx) */
    ex = (c->pex1 + c->pex2 * o->dfz + c->pex3 * o->dfz * o->dfz) * (1.0 - c->pex4 * sk);
    o->by0 = o->ky0n / dsafe(c->cy * o->muy0);
    if (gamma != 0.0) {
        o->muy = o->muy0 / dsafe(1.0 + c->pdy3 * o->g2);  /* Dy / Fz */
        o->kyn = c->pky1 * sin_atan_over_given(c->pky2, z1, sout[1]) / d3
                 / dsafe(1.0 + c->pky5 * o->g2);           /* Ky / Fz */
    } else {
        /* at gamma = 0 every term reduces exactly (bit for bit) to those of Fy00 */
        o->muy = o->muy0;
        o->kyn = o->ky0n;
    }
    by = o->kyn / dsafe(c->cy * o->muy);
    ey = c->pey1 + c->pey2 * o->g2 + c->pey4 * gamma * o->sa;
    kgn = c->pky6 + c->pky7 * o->dfz;                      /* Kgamma / Fz */
    bg = kgn / dsafe(c->cg * o->muy);
    /* Kx kappa / Ky0, limited like the slips so that its square stays finite */
    ratio = clampd(o->kxn * kappa / dsafe(o->ky0n), -SLIP_LIMIT, SLIP_LIMIT);
    o->rsq = ratio * ratio;
    bxa = c->rbx1 / sqrt(1.0 + c->rbx2 * c->rbx2 * kappa * kappa); /* rBx1 cos(atan(rBx2 k)) */
    byk = c->rby1 / sqrt(1.0 + c->rby2 * c->rby2 * (alpha - c->rby3) * (alpha - c->rby3));

    /* ---- round 4: B, x, E of each curve (A.13), and its outer factor C ---- */
    b[MC_FX0] = bx, x[MC_FX0] = kappa, e[MC_FX0] = ex, w[MC_FX0] = c->cx;
    b[MC_FY00] = o->by0, x[MC_FY00] = alpha, e[MC_FY00] = c->pey1, w[MC_FY00] = c->cy;
    b[MC_FY_ALPHA] = by, x[MC_FY_ALPHA] = alpha, e[MC_FY_ALPHA] = ey, w[MC_FY_ALPHA] = c->cy;
    b[MC_FY_GAMMA] = bg, x[MC_FY_GAMMA] = gamma, e[MC_FY_GAMMA] = c->eg;
    w[MC_FY_GAMMA] = c->cg;
    /* |alpha_t| = sqrt(alpha^2 + (Kx kappa/Ky0)^2); the cosine is even in alpha_t */
    b[MC_TRAIL] = bt, x[MC_TRAIL] = sqrt(alpha * alpha + o->rsq), e[MC_TRAIL] = et;
    w[MC_TRAIL] = c->ct;
    b[MC_GXA] = bxa, x[MC_GXA] = alpha, e[MC_GXA] = 0.0, w[MC_GXA] = c->cxa;
    b[MC_GYK] = byk, x[MC_GYK] = kappa, e[MC_GYK] = 0.0, w[MC_GYK] = c->cyk;
    b[7] = 0.0, x[7] = 0.0, e[7] = 0.0, w[7] = 0.0;        /* (unused) */
    MC_SIDE_BY_SIDE
    for (int i = 0; i < MC_NCURVES; i++)
        y[i] = vm_atan(mf_arg(b[i] * x[i], e[i]));
    /* ---- round 5: C times it in the sine or cosine; Fy0's two parts in one sine ---- */
    MC_SIDE_BY_SIDE
    for (int i = 0; i < MC_NCURVES; i++) {
        cosine[i] = i == MC_TRAIL || i == MC_GXA || i == MC_GYK;
        x[i] = w[i] * y[i];
    }
    x[MC_FY_ALPHA] = c->cy * y[MC_FY_ALPHA] + c->cg * y[MC_FY_GAMMA];
    MC_SIDE_BY_SIDE
    for (int i = 0; i < MC_NCURVES; i++)
        y[i] = vm_sin_or_cos(x[i], cosine[i]);

    /* ---- the forces and weights ---- */
    /* at kappa = 0 the sine form is exactly 0 */
    o->fx0 = kappa != 0.0 ? o->mux * fz * y[MC_FX0] : 0.0;
    o->fy00 = o->muy0 * fz * y[MC_FY00];
    /* lateral, pure slip (A.17): camber arctan inside the sine */
    o->fy0 = gamma != 0.0 ? o->muy * fz * y[MC_FY_ALPHA] : o->fy00;
    o->gxa = y[MC_GXA];
    o->gyk = kappa != 0.0 ? y[MC_GYK] : 1.0; /* exactly 1 at 0 */
    o->dt = fz * c->rc_fz0 * (c->qdz1 + c->qdz2 * o->dfz)
            * (1.0 + c->qdz3 * o->ag + c->qdz4 * o->g2);
    o->cos_trail = y[MC_TRAIL];
}

#if !MFMC_MC_VECTOR
MFMC_MC_FN MC_FLATTEN void mfmc_mc_forces_only(const mfmc_mc_const *c, double fz,
                                               double kappa, double alpha, double gamma,
                                               double *fx, double *fy)
{
    mc_slip s;
    (void)mc_limits(c, &fz, &kappa, &alpha, &gamma);
    mc_curves(c, fz, kappa, alpha, gamma, &s);
    *fx = s.gxa * s.fx0;
    *fy = -(s.gyk * s.fy0); /* ISO ([decision] of mc-magic-formula.md) */
}
#endif

#if !MFMC_MC_VECTOR && !MFMC_MC_V3

void mfmc_mc_relaxation(const mfmc_mc_const *c, double fz, double gamma, double vx,
                        double *sigmax, double *sigmay)
{
    double kappa = 0.0, alpha = 0.0, kyn;
    (void)mc_limits(c, &fz, &kappa, &alpha, &gamma);
    kyn = gamma != 0.0 ? kyn_of(c, fz, gamma * gamma) : ky0n_of(c, fz); /* A.17, A.18 */
    *sigmay = sigma_alpha(c, kyn, fz, vx);
    *sigmax = c->sigma_kappa;
}

#endif

MFMC_MC_FN MC_FLATTEN void mfmc_mc_eval(const mfmc_mc_const *c, const mfmc_params *p,
                                        double fz, double kappa, double alpha, double gamma,
                                        double vx, mfmc_mc_forces *out)
{
    mc_slip s;
    double dfz, ag;
    double rsq, cosa;
    double t, shr, br, dr, mzr;
    double fx, fy, mz;

    (void)p;
    (void)mc_limits(c, &fz, &kappa, &alpha, &gamma);
    mc_curves(c, fz, kappa, alpha, gamma, &s);
    dfz = s.dfz;
    ag = s.ag;
    rsq = s.rsq;

    /* ---- pneumatic trail (A.19-A.20) on the equivalent slip angle ---- */
    /* The trail's cosine factor is A.19's cos(alpha), alpha the slip angle itself (A.11:
     * alpha = arctan(Vsy / |Vx|), an angle, not its tangent): the 1/sqrt(1 + alpha^2) of
     * mc-magic-formula.md is cos(arctan alpha), which equals cos(alpha) only when alpha
     * stands for tan(alpha) (MF-Tyre's cos(alpha') = Vcx / Vc, with tan alpha' =
     * Vcy / Vcx) -- 1.9 % apart at 0.5 rad.  The thesis models follow the thesis (issue
     * 22).  The residual torque's Dr has no equation in the thesis: it keeps the
     * specification's factor.  (cos(alpha) and the trail's curve: mc_curves.) */
    cosa = 1.0 / sqrt(1.0 + alpha * alpha);  /* Dr, mc-magic-formula.md */
    t = s.dt * s.cos_trail * s.cos_t;

    /* ---- residual torque ---- */
    shr = (c->qhz3 + c->qhz4 * dfz) * gamma;
    br = c->qbz9 + c->qbz10 * s.by0 * c->cy;
    dr = fz * c->rc * ((c->qdz8 + c->qdz9 * dfz) * gamma
                       + (c->qdz10 + c->qdz11 * dfz) * gamma * ag) * cosa;
    /* cos(arctan(Br alpha_r)) = 1 / sqrt(1 + Br^2 alpha_r^2), alpha_r^2 as below */
    mzr = dr / sqrt(1.0 + br * br * ((alpha + shr) * (alpha + shr) + rsq));

    /* ---- combined slip ---- */
    fx = s.gxa * s.fx0;
    fy = s.gyk * s.fy0;
    mz = -t * s.gyk * s.fy00 + mzr;                         /* (A.18) */

    /* ---- ISO signs ([decision] of mc-magic-formula.md) ---- */
    out->fx = fx;
    out->fy = -fy;
    out->mz = -mz;
    out->fx0 = s.fx0;
    out->fy0 = -s.fy0;
    out->gxa = s.gxa;
    out->gyk = s.gyk;
    out->fy0_nocamber = -s.gyk * s.fy00;
    out->t = t;
    out->mzr = -mzr;
    /* (A.21) in ISO: gamma > 0 puts the contact point A at -y of C, so qsx2 > 0 */
    out->mx = c->mx_r0 * fz * (c->qsx1 - c->qsx2 * gamma + c->qsx3 * out->fy * c->inv_fz0);
    out->mux = s.mux;
    out->muy = s.muy;
    out->kxk = s.kxn * fz;
    out->kya = -s.kyn * fz;
    out->sigmay = sigma_alpha(c, s.kyn, fz, vx);
    out->sigmax = c->sigma_kappa;
}
