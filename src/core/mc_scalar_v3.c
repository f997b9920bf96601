/*
 * mc_scalar_v3.c -- the scalar entries of the motorcycle Magic Formula (mf_mc.c:
 * mfmc_mc_eval, mfmc_mc_forces_only) and of its point in the thesis pipeline (mc_point.c:
 * mfmc_mc_thesis_point, mfmc_mc_steady_point) built once more for x86-64-v3 (AVX2), used
 * by a tyre whose processor has it (mfmc_tyre_create sets mc_v3; evaluate.c dispatches).
 *
 * Why: one point's transcendental functions run as short vector loops (mc_curves in
 * mf_mc.c).  Baseline x86-64 (SSE2) has no 64-bit integer compares, so the kernels of
 * vmath.h do not vectorise there and the loops run lane by lane; with AVX2 they run four
 * lanes at a time.  The same reasoning, and the same construction, as mf6_scalar_v3.c:
 * the source of the scalar path is compiled again here as static functions under the
 * x86-64-v3 target, without contraction (src/CMakeLists.txt), so a vector lane performs
 * the scalar operations and the entries give the baseline build's doubles bit for bit
 * (tests/test_core_mf_mc.c compares them).
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* (Not when the build itself targets AVX2 or more: see mf6_scalar_v3.c.) */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__AVX2__)

#pragma GCC target("arch=x86-64-v3")

#define MFMC_MC_FN static __attribute__((unused))
#define MFMC_MC_VECTOR 0
#define MFMC_MC_V3 1

#include "mf_mc.c"
#include "mc_point.c"

int mfmc_mc_v3_available(int cpu_level) { return cpu_level >= 3; }

#else /* other compilers and targets: the baseline entries only */

#include "stages.h"

int mfmc_mc_v3_available(int cpu_level)
{
    (void)cpu_level;
    return 0;
}

#endif

/* The entries: in the x86-64-v3 build the static functions included above, elsewhere
 * the baseline ones (never chosen, as mfmc_mc_v3_available() is 0). */
void mfmc_mc_eval_v3(const mfmc_mc_const *c, double fz, double kappa, double alpha,
                     double gamma, double vx, mfmc_mc_forces *out)
{
    mfmc_mc_eval(c, NULL, fz, kappa, alpha, gamma, vx, out);
}

void mfmc_mc_forces_only_v3(const mfmc_mc_const *c, double fz, double kappa, double alpha,
                            double gamma, double *fx, double *fy)
{
    mfmc_mc_forces_only(c, fz, kappa, alpha, gamma, fx, fy);
}

void mfmc_mc_thesis_point_v3(const mfmc_mc_const *mc, const mfmc_params *p, double r0,
                             int improved, int checks, double fz, double kappa, double alpha,
                             double gamma, double vx, double phit, double pressure,
                             double omega, int has_omega, const mfmc_contact *c, double cz,
                             double re, mfmc_result *r)
{
    mfmc_mc_thesis_point(mc, p, r0, improved, checks, fz, kappa, alpha, gamma, vx, phit,
                         pressure, omega, has_omega, c, cz, re, r);
}

void mfmc_mc_steady_point_v3(const mfmc_mc_const *mc, const mfmc_params *p,
                             const mfmc_geometry *g, int improved, int checks, double fz,
                             double kappa, double alpha, double gamma, double vx, double phit,
                             double pressure, double omega, int has_omega, mfmc_result *r)
{
    mfmc_mc_steady_point(mc, p, g, improved, checks, fz, kappa, alpha, gamma, vx, phit,
                         pressure, omega, has_omega, r);
}
