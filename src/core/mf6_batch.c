/*
 * mf6_batch.c -- the vectorised steady-state kernel of the standard model (MF 5.2 and 6.1
 * without turn slip), run by mfmc_eval_steady_batch (batch.c) one block of points at a time.
 *
 * This translation unit compiles the very source of the scalar path once more -- mf6.c,
 * mf6_slip.c, mf6_vertical.c and standard.c, included below -- with every stage as an
 * always-inlined static function (mf6.h, MFMC_MF6_FN).  The block loop then has one
 * straight-line body that gcc vectorises (#pragma omp simd; the transcendental functions
 * are vmath.h's, inlined like the rest), while each lane performs the same IEEE operations
 * in the same order as mfmc_eval_steady: a batch point is bit-identical to the scalar call.
 * Two things differ, and neither changes a value: the turn-slip branches are compiled out
 * (the batch never sends a turn-slip use mode here), and the RE-4 rolling-radius fixed
 * point runs a bounded number of passes, flagging a lane that has not converged by then
 * (MFMC_FLAG_UNCONVERGED) so that batch.c evaluates that point with the scalar call.
 *
 * On x86-64 the kernel is built for the baseline, AVX2 and AVX-512; without contraction
 * (-ffp-contract=off, src/CMakeLists.txt) every one of them gives the same doubles.
 */
#if defined(__GNUC__)
#define MFMC_MF6_FN static inline __attribute__((always_inline, unused))
#define MFMC_MF6_LOCAL static inline __attribute__((always_inline, unused))
#else
#define MFMC_MF6_FN static inline
#define MFMC_MF6_LOCAL static inline
#endif
#define MFMC_MF6_VECTOR 1

#include "mf6.c"
#include "mf6_slip.c"
#include "mf6_vertical.c"
#include "standard.c"

#include "result.h"

/* One lane: the body of mfmc_eval_steady for the standard model after its checks. */
MFMC_MF6_LOCAL void lane(const mfmc_mf6_const *c, const mfmc_params *p, int family,
                         int use_mode, double mirror, int has_omega,
                         const mfmc_mf6_block_in *in, size_t j, mfmc_mf6_block_out *o)
{
    mfmc_mf_input mi;
    mfmc_result r;
    int st, bad;

    mi.fz = in->fz[j];
    mi.kappa = in->kappa[j];
    mi.alpha = in->alpha[j] * mirror;
    mi.gamma = in->gamma[j] * mirror;
    mi.vx = in->vx[j];
    mi.phit = in->phit[j] * mirror;
    mi.pressure = in->pressure[j];
    mi.omega = in->omega[j];
    mi.has_omega = has_omega;
    mi.use_mode = use_mode;
    st = mfmc_standard_steady(c, p, family, &mi, &r);
    mfmc_result_mirror(&r, mirror);
    bad = mfmc_result_sanitise(&r);
#define MFMC_STORE_FIELD(f) o->f[j] = r.f;
    MFMC_RESULT_DOUBLES(MFMC_STORE_FIELD)
#undef MFMC_STORE_FIELD
    o->flags[j] = r.flags;
    o->status[j] = st;
    o->sanitised[j] = bad;
}

MFMC_MF6_LOCAL void block_loop(const mfmc_mf6_const *c, const mfmc_params *p, int family,
                               int use_mode, double mirror, int has_omega, size_t m,
                               const mfmc_mf6_block_in *in, mfmc_mf6_block_out *o)
{
#if defined(_OPENMP) || defined(__GNUC__)
#pragma omp simd
#endif
    for (size_t j = 0; j < m; j++)
        lane(c, p, family, use_mode, mirror, has_omega, in, j, o);
}

/* The block for one instruction set: local copies of the coefficients (loads from them
 * are known not to fault, so the compiler may hoist them out of the loop and if-convert
 * the branches that read them), and a loop per family, whose branches then fold away. */
#define MFMC_MF6_DEFINE_BLOCK(name, attr)                                                  \
    attr static void name(const mfmc_mf6_const *c, const mfmc_params *p, int family,       \
                          int use_mode, double mirror, int has_omega, size_t m,            \
                          const mfmc_mf6_block_in *in, mfmc_mf6_block_out *o)              \
    {                                                                                      \
        const mfmc_params lp = *p;                                                         \
        const mfmc_mf6_const lc = *c;                                                      \
        if (family == MFMC_FAMILY_MF52)                                                    \
            block_loop(&lc, &lp, MFMC_FAMILY_MF52, use_mode, mirror, has_omega, m, in, o); \
        else                                                                               \
            block_loop(&lc, &lp, MFMC_FAMILY_MF61, use_mode, mirror, has_omega, m, in, o); \
    }

MFMC_MF6_DEFINE_BLOCK(block_baseline, )

/* On x86-64 the kernel is also built for AVX2 and AVX-512 and chosen at run time (a plain
 * branch, not an ifunc: resolvers run before sanitizer runtimes and are unsafe there). */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define MFMC_MF6_MULTI_ISA 1
MFMC_MF6_DEFINE_BLOCK(block_avx2, __attribute__((target("arch=x86-64-v3"))))
MFMC_MF6_DEFINE_BLOCK(block_avx512, __attribute__((target("arch=x86-64-v4"))))
#endif

void mfmc_mf6_steady_block(const mfmc_mf6_const *c, const mfmc_params *p, int family,
                           int use_mode, double mirror, int has_omega, size_t m,
                           const mfmc_mf6_block_in *in, mfmc_mf6_block_out *o)
{
    if (m > MFMC_MF6_BLOCK)
        m = MFMC_MF6_BLOCK;
#ifdef MFMC_MF6_MULTI_ISA
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq")) {
        block_avx512(c, p, family, use_mode, mirror, has_omega, m, in, o);
        return;
    }
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
        block_avx2(c, p, family, use_mode, mirror, has_omega, m, in, o);
        return;
    }
#endif
    block_baseline(c, p, family, use_mode, mirror, has_omega, m, in, o);
}
