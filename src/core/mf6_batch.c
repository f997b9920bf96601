/*
 * mf6_batch.c -- the vectorised kernels of the standard model (MF 5.2 and 6.1 in use modes
 * 111 and 121: input limits, no turn slip), steady state and wheel level with steady-state
 * slips, run by mfmc_eval_steady_batch and mfmc_eval_wheel_batch (batch.c) one block of
 * points at a time.
 *
 * This translation unit compiles the very source of the scalar path once more -- mf6.c,
 * mf6_slip.c, mf6_vertical.c, standard.c and mf6_wheel.c, included below -- with every
 * stage as an always-inlined static function (mf6.h, MFMC_MF6_FN).  The block loop then has one
 * straight-line body that gcc vectorises (#pragma omp simd; the transcendental functions
 * are vmath.h's, inlined like the rest), while each lane performs the same IEEE operations
 * in the same order as mfmc_eval_steady: a batch point is bit-identical to the scalar call.
 * Two things differ, and neither changes a value: the turn-slip branches are compiled out
 * (the batch never sends a turn-slip use mode here), and the RE-4 rolling-radius fixed
 * point runs a bounded number of passes, flagging a lane that has not converged by then
 * (MFMC_FLAG_UNCONVERGED) so that batch.c evaluates that point with the scalar call.
 *
 * On x86-64 the kernels are built for AVX2 and AVX-512; without contraction
 * (-ffp-contract=off, src/CMakeLists.txt) both give the scalar call's doubles.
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
#include "mf6_wheel.c"

#include "result.h"

/* One lane: the body of mfmc_eval_steady for the standard model after its checks. */
MFMC_MF6_LOCAL void lane(const mfmc_mf6_const *c, const mfmc_params *p, int family,
                         int use_mode, double mirror,
                         const mfmc_mf6_block_in *in, size_t j, mfmc_mf6_block_out *o)
{
    mfmc_mf_input mi;
    mfmc_result r;
    int st;

    mi.fz = in->fz[j];
    mi.kappa = in->kappa[j];
    mi.alpha = in->alpha[j] * mirror;
    mi.gamma = in->gamma[j] * mirror;
    mi.vx = in->vx[j];
    mi.phit = in->phit[j] * mirror;
    mi.pressure = in->pressure[j];
    mi.omega = in->omega[j];
    mi.has_omega = in->has_omega[j];
    mi.use_mode = use_mode;
    st = mfmc_standard_steady(c, p, family, &mi, &r);
    mfmc_mf6_block_store(&r, mirror, st, j, o);
}

/* One lane of the wheel level: the body of mfmc_eval_wheel for the standard model after
 * mfmc_wheel_geometry, with steady-state slips. */
MFMC_MF6_LOCAL void wheel_lane(const mfmc_mf6_const *c, const mfmc_params *p, int family,
                               int use_mode, double mirror,
                               const mfmc_mf6_wheel_block_in *in, size_t j,
                               mfmc_mf6_block_out *o)
{
    mfmc_mf_input mi;
    mfmc_contact ct;
    mfmc_result r;
    double cz = in->cz[j];
    int st, flags = 0;

    mi.fz = in->fz[j];
    mi.kappa = in->kappa[j];
    mi.alpha = in->alpha[j];
    mi.gamma = in->gamma[j];
    mi.vx = in->vx[j];
    mi.phit = in->phit[j];
    mi.pressure = in->pressure[j];
    mi.omega = in->omega[j];
    mi.has_omega = 2; /* the host's spin, a measurement */
    mi.use_mode = use_mode;
    ct.rho_free = in->rho[j];
    ct.rho = in->rho[j];
    ct.rl = in->rl[j];
    ct.reo = in->reo[j];
    ct.ua = in->ua[j];
    ct.va = in->va[j];
    ct.ya = in->ya[j];
    ct.h = in->h[j];
    ct.sin_gamma = in->sin_gamma[j];
    ct.cos_gamma = in->cos_gamma[j];
    if (in->swift[j])
        flags = mfmc_mf6_swift_step(c, p, family, &mi, &cz);
    st = mfmc_mf6_legacy_point(c, p, family, &mi, &ct, cz, in->re[j], &r);
    r.flags |= flags;
    r.du_dt = 0.0;         /* steady-state slips */
    r.dv_dt = 0.0 * mirror;
    mfmc_mf6_block_store(&r, mirror, st, j, o);
}

MFMC_MF6_LOCAL void wheel_block_loop(const mfmc_mf6_const *c, const mfmc_params *p,
                                     int family, int use_mode, double mirror,
                                     const mfmc_mf6_wheel_block_in *in, mfmc_mf6_block_out *o)
{
#if defined(__GNUC__)
#pragma omp simd
#endif
    for (size_t j = 0; j < MFMC_MF6_BLOCK; j++)
        wheel_lane(c, p, family, use_mode, mirror, in, j, o);
}

/* Always a whole block (a constant trip count: no remainder loops); batch.c fills the
 * lanes past the last point with copies of it. */
MFMC_MF6_LOCAL void block_loop(const mfmc_mf6_const *c, const mfmc_params *p, int family,
                               int use_mode, double mirror, const mfmc_mf6_block_in *in,
                               mfmc_mf6_block_out *o)
{
#if defined(__GNUC__)
#pragma omp simd
#endif
    for (size_t j = 0; j < MFMC_MF6_BLOCK; j++)
        lane(c, p, family, use_mode, mirror, in, j, o);
}

/*
 * One loop per instruction set, family and use mode (constants in it, so that their
 * branches fold away instead of becoming per-lane selects), each in a function of its own:
 * gcc if-converts and vectorises one such loop per function, but gives up on a function
 * holding several.  Local copies of the coefficients: loads from them are known not to
 * fault, so the compiler may hoist them out of the loop and if-convert the branches that
 * read them.  flatten inlines every call (vmath.h and result.h included) so that the body
 * is one straight-line piece.
 */
#if defined(__GNUC__)
#define MFMC_MF6_KERNEL_ATTR __attribute__((flatten, noinline))
#else
#define MFMC_MF6_KERNEL_ATTR
#endif

#define MFMC_MF6_DEFINE_KERNEL(name, isa, family, mode, loop, in_type)                   \
    isa MFMC_MF6_KERNEL_ATTR static void name(const mfmc_mf6_const *c,                  \
                                              const mfmc_params *p, double mirror,      \
                                              const in_type *in, mfmc_mf6_block_out *o) \
    {                                                                                   \
        const mfmc_params lp = *p;                                                      \
        const mfmc_mf6_const lc = *c;                                                   \
        loop(&lc, &lp, family, mode, mirror, in, o);                                    \
    }

/* The eight kernels of one instruction set (steady state and wheel level), and the choice
 * among them. */
#define MFMC_MF6_DEFINE_ISA(suffix, isa)                                                \
    MFMC_MF6_DEFINE_KERNEL(w52_111_##suffix, isa, MFMC_FAMILY_MF52, 111, wheel_block_loop, \
                           mfmc_mf6_wheel_block_in)                                    \
    MFMC_MF6_DEFINE_KERNEL(w52_121_##suffix, isa, MFMC_FAMILY_MF52, 121, wheel_block_loop, \
                           mfmc_mf6_wheel_block_in)                                    \
    MFMC_MF6_DEFINE_KERNEL(w61_111_##suffix, isa, MFMC_FAMILY_MF61, 111, wheel_block_loop, \
                           mfmc_mf6_wheel_block_in)                                    \
    MFMC_MF6_DEFINE_KERNEL(w61_121_##suffix, isa, MFMC_FAMILY_MF61, 121, wheel_block_loop, \
                           mfmc_mf6_wheel_block_in)                                    \
    static void wheel_block_##suffix(const mfmc_mf6_const *c, const mfmc_params *p,     \
                                     int family, int use_mode, double mirror,           \
                                     const mfmc_mf6_wheel_block_in *in,                 \
                                     mfmc_mf6_block_out *o)                             \
    {                                                                                   \
        const int mf52 = family == MFMC_FAMILY_MF52;                                    \
        if (use_mode == 111)                                                            \
            (mf52 ? w52_111_##suffix : w61_111_##suffix)(c, p, mirror, in, o);          \
        else                                                                            \
            (mf52 ? w52_121_##suffix : w61_121_##suffix)(c, p, mirror, in, o);          \
    }                                                                                   \
    MFMC_MF6_DEFINE_KERNEL(mf52_111_##suffix, isa, MFMC_FAMILY_MF52, 111, block_loop,   \
                           mfmc_mf6_block_in)                                          \
    MFMC_MF6_DEFINE_KERNEL(mf52_121_##suffix, isa, MFMC_FAMILY_MF52, 121, block_loop,   \
                           mfmc_mf6_block_in)                                          \
    MFMC_MF6_DEFINE_KERNEL(mf61_111_##suffix, isa, MFMC_FAMILY_MF61, 111, block_loop,   \
                           mfmc_mf6_block_in)                                          \
    MFMC_MF6_DEFINE_KERNEL(mf61_121_##suffix, isa, MFMC_FAMILY_MF61, 121, block_loop,   \
                           mfmc_mf6_block_in)                                          \
    static void block_##suffix(const mfmc_mf6_const *c, const mfmc_params *p,           \
                               int family, int use_mode, double mirror,                 \
                               const mfmc_mf6_block_in *in, mfmc_mf6_block_out *o)      \
    {                                                                                   \
        const int mf52 = family == MFMC_FAMILY_MF52;                                    \
        if (use_mode == 111)                                                            \
            (mf52 ? mf52_111_##suffix : mf61_111_##suffix)(c, p, mirror, in, o);        \
        else                                                                            \
            (mf52 ? mf52_121_##suffix : mf61_121_##suffix)(c, p, mirror, in, o);        \
    }

/* x86-64 with AVX2 or AVX-512 (chosen at run time by a plain branch, not an ifunc, whose
 * resolver would run before a sanitizer's runtime).  Baseline x86-64 (SSE2) lacks the
 * 64-bit integer compares the kernels need, so there, and on other targets, the batch
 * uses the scalar call for every point.  A build that itself targets AVX2 or more (e.g.
 * -march=native) has one set of kernels for its own instruction set: gcc cannot inline
 * the build's always-inline functions into kernels for a smaller one. */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__AVX2__)
MFMC_MF6_DEFINE_ISA(native, )

int mfmc_mf6_steady_block_available(int cpu_level)
{
    (void)cpu_level;
    return 1;
}

void mfmc_mf6_steady_block(int cpu_level, const mfmc_mf6_const *c, const mfmc_params *p,
                           int family, int use_mode, double mirror,
                           const mfmc_mf6_block_in *in, mfmc_mf6_block_out *o)
{
    (void)cpu_level;
    block_native(c, p, family, use_mode, mirror, in, o);
}

void mfmc_mf6_wheel_block(int cpu_level, const mfmc_mf6_const *c, const mfmc_params *p,
                          int family, int use_mode, double mirror,
                          const mfmc_mf6_wheel_block_in *in, mfmc_mf6_block_out *o)
{
    (void)cpu_level;
    wheel_block_native(c, p, family, use_mode, mirror, in, o);
}
#elif defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
MFMC_MF6_DEFINE_ISA(avx2, __attribute__((target("arch=x86-64-v3"))))
MFMC_MF6_DEFINE_ISA(avx512, __attribute__((target("arch=x86-64-v4"))))

/* cpu_level: mfmc_cpu_level() of the tyre's creation (cpu.c), 3 = x86-64-v3, 4 = v4 */
int mfmc_mf6_steady_block_available(int cpu_level) { return cpu_level >= 3; }

void mfmc_mf6_steady_block(int cpu_level, const mfmc_mf6_const *c, const mfmc_params *p,
                           int family, int use_mode, double mirror,
                           const mfmc_mf6_block_in *in, mfmc_mf6_block_out *o)
{
    if (cpu_level >= 4)
        block_avx512(c, p, family, use_mode, mirror, in, o);
    else
        block_avx2(c, p, family, use_mode, mirror, in, o);
}

void mfmc_mf6_wheel_block(int cpu_level, const mfmc_mf6_const *c, const mfmc_params *p,
                          int family, int use_mode, double mirror,
                          const mfmc_mf6_wheel_block_in *in, mfmc_mf6_block_out *o)
{
    if (cpu_level >= 4)
        wheel_block_avx512(c, p, family, use_mode, mirror, in, o);
    else
        wheel_block_avx2(c, p, family, use_mode, mirror, in, o);
}
#else
int mfmc_mf6_steady_block_available(int cpu_level)
{
    (void)cpu_level;
    return 0;
}

void mfmc_mf6_steady_block(int cpu_level, const mfmc_mf6_const *c, const mfmc_params *p,
                           int family, int use_mode, double mirror,
                           const mfmc_mf6_block_in *in, mfmc_mf6_block_out *o)
{
    (void)cpu_level, (void)c, (void)p, (void)family, (void)use_mode, (void)mirror, (void)in,
        (void)o;
}

void mfmc_mf6_wheel_block(int cpu_level, const mfmc_mf6_const *c, const mfmc_params *p,
                          int family, int use_mode, double mirror,
                          const mfmc_mf6_wheel_block_in *in, mfmc_mf6_block_out *o)
{
    (void)cpu_level, (void)c, (void)p, (void)family, (void)use_mode, (void)mirror, (void)in,
        (void)o;
}
#endif
