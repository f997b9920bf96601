/*
 * mc_batch.c -- the vectorised kernels of the motorcycle form (FITTYP 97), legacy and
 * improved model, steady state and wheel level with steady-state slips, run by
 * mfmc_eval_steady_batch and mfmc_eval_wheel_batch (batch.c) one block of points at a
 * time: the whole of a point after its checks, from the inputs to the mirrored and
 * sanitised result, in the block's structure-of-arrays output (mfmc_mf6_block_out).
 *
 * As mf6_batch.c does for the MF 5.2/6.x family, this translation unit compiles the very
 * source of the scalar path once more -- the stages (contact.c, vertical.c,
 * rolling_radius.c, slip.c, rolling_resistance.c, thesis.c: stages.h, MFMC_STAGE_FN), the
 * form (mf_mc.c) and its point in the thesis pipeline (mc_point.c: mf_mc.h, MFMC_MC_FN),
 * included below -- with every function always inlined into one loop over the block,
 * which gcc vectorises.  Each lane performs the scalar call's IEEE operations in its order
 * (the transcendental functions are vmath.h's, which round alike in a vector lane), so a
 * batch point is bit-identical to mfmc_eval_steady / mfmc_eval_wheel.  What a lane does
 * not do, batch.c leaves to the scalar call: a point that fails its checks, a lane the
 * sanitiser touched, and the MF-Swift step of (6.10) (a tyre with Q_V2, Q_FCX or Q_FCY set;
 * the published motorcycle sets have none).
 *
 * Built for AVX2 and AVX-512 on x86-64 with gcc (chosen at run time, as mf6_batch.c);
 * elsewhere the batch uses the scalar call for every point.
 */
#if defined(__GNUC__)
#define MFMC_MC_FN static inline __attribute__((always_inline, unused))
#define MFMC_STAGE_FN static inline __attribute__((always_inline, unused))
#define MC_LANE static inline __attribute__((always_inline, unused))
#else
#define MFMC_MC_FN static inline
#define MFMC_STAGE_FN static inline
#define MC_LANE static inline
#endif
#define MFMC_MC_VECTOR 1

#include "mf_mc.c"
#include "contact.c"
#include "vertical.c"
#include "rolling_radius.c"
#include "slip.c"
#include "rolling_resistance.c"
#include "thesis.c"
#include "mc_point.c"

/* One lane of the steady level: mfmc_eval_steady (evaluate.c), its point checks giving the
 * lane's status. */
MC_LANE void steady_lane(const mfmc_mc_const *mc, const mfmc_params *p, const mfmc_geometry *g,
                         int improved, int checks, double mirror, const mfmc_mf6_block_in *in,
                         size_t j, mfmc_mf6_block_out *o)
{
    const mfmc_steady_input si = {in->fz[j],    in->kappa[j],    in->alpha[j],
                                  in->gamma[j], in->vx[j],       in->phit[j],
                                  in->pressure[j], in->omega[j], in->has_omega[j]};
    mfmc_result r;
    mfmc_mc_steady_point(mc, p, g, improved, checks, si.fz, si.kappa, si.alpha * mirror,
                         si.gamma * mirror, si.vx, si.phit * mirror, si.pressure, si.omega,
                         si.has_omega, &r);
    /* (a point that fails the checks gives harmless doubles, not used: batch.c runs the
     * scalar call, which says why) */
    mfmc_mf6_block_store(&r, mirror, mfmc_steady_input_ok(&si) ? MFMC_OK : MFMC_EDOMAIN, j,
                         o);
}

/* One lane of the wheel level: mfmc_eval_wheel with steady-state slips and without the
 * MF-Swift step (evaluate.c, the same steps), its point checks giving the lane's status. */
MC_LANE void wheel_lane(const mfmc_mc_const *mc, const mfmc_params *p, const mfmc_geometry *g,
                        int improved, int checks, double mirror,
                        const mfmc_mc_wheel_block_in *in, size_t j, mfmc_mf6_block_out *o)
{
    mfmc_wheel_input wi;
    mfmc_wheel_state w;
    mfmc_result r;

    wi.h = in->h[j];
    wi.dhdt = in->dhdt[j];
    wi.gamma = in->gamma[j];
    wi.vx = in->vx[j];
    wi.vy = in->vy[j];
    wi.omega = in->omega[j];
    wi.phit = in->phit[j];
    wi.pressure = in->pressure[j];
    wi.transient = 0;
    wi.u = 0.0;
    wi.v = 0.0;
    mfmc_wheel_state_of(g, p, improved ? MFMC_MODEL_IMPROVED : MFMC_MODEL_LEGACY, mirror, &wi,
                        NULL, &w);
    memset(&r, 0, sizeof r);
    mfmc_mc_thesis_point(mc, p, g->r0, improved, checks, w.fz, w.sl.kappa, w.sl.alpha,
                         w.gamma, wi.vx, w.phit, wi.pressure, wi.omega, 2, &w.c, w.cz, w.re,
                         &r);
    r.model = improved ? MFMC_MODEL_IMPROVED : MFMC_MODEL_LEGACY;
    r.du_dt = w.sl.du_dt;
    r.dv_dt = w.sl.dv_dt * mirror;
    mfmc_mf6_block_store(&r, mirror, mfmc_wheel_input_ok(&wi) ? MFMC_OK : MFMC_EDOMAIN, j, o);
}

/*
 * One loop per instruction set, level and model (the model a constant in it, so that its
 * branches fold away instead of becoming per-lane selects), each in a function of its own,
 * always a whole block (a constant trip count; batch.c fills the lanes past the last point
 * with copies of it).  Local copies of the constants: loads from them cannot fault, so
 * they are hoisted and the branches that read them if-converted.  flatten inlines every
 * call (mf6_batch.c explains these choices).
 */
#if defined(__GNUC__)
#define MC_KERNEL_ATTR __attribute__((flatten, noinline))
#else
#define MC_KERNEL_ATTR
#endif

#define MC_DEFINE_KERNEL(name, isa, lane, in_type, improved)                              \
    isa MC_KERNEL_ATTR static void name(const mfmc_mc_const *mc, const mfmc_params *p,     \
                                        const mfmc_geometry *g, int checks, double mirror, \
                                        const in_type *in, mfmc_mf6_block_out *o)          \
    {                                                                                      \
        const mfmc_mc_const lc = *mc;                                                      \
        const mfmc_params lp = *p;                                                         \
        const mfmc_geometry lg = *g;                                                       \
        _Pragma("omp simd") for (size_t j = 0; j < MFMC_MF6_BLOCK; j++)                    \
            lane(&lc, &lp, &lg, improved, checks, mirror, in, j, o);                       \
    }

#define MC_DEFINE_ISA(suffix, isa)                                                         \
    MC_DEFINE_KERNEL(mc_steady_legacy_##suffix, isa, steady_lane, mfmc_mf6_block_in, 0)    \
    MC_DEFINE_KERNEL(mc_steady_improved_##suffix, isa, steady_lane, mfmc_mf6_block_in, 1)  \
    MC_DEFINE_KERNEL(mc_wheel_legacy_##suffix, isa, wheel_lane, mfmc_mc_wheel_block_in, 0) \
    MC_DEFINE_KERNEL(mc_wheel_improved_##suffix, isa, wheel_lane, mfmc_mc_wheel_block_in, 1)

/* (The same choice of instruction sets as mf6_batch.c, for the same reasons.) */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__AVX2__)
MC_DEFINE_ISA(native, )

int mfmc_mc_block_available(int cpu_level)
{
    (void)cpu_level;
    return 1;
}

void mfmc_mc_steady_block(int cpu_level, const mfmc_mc_const *mc, const mfmc_params *p,
                          const mfmc_geometry *g, int improved, int checks, double mirror,
                          const mfmc_mf6_block_in *in, mfmc_mf6_block_out *o)
{
    (void)cpu_level;
    (improved ? mc_steady_improved_native : mc_steady_legacy_native)(mc, p, g, checks, mirror,
                                                                     in, o);
}

void mfmc_mc_wheel_block(int cpu_level, const mfmc_mc_const *mc, const mfmc_params *p,
                         const mfmc_geometry *g, int improved, int checks, double mirror,
                         const mfmc_mc_wheel_block_in *in, mfmc_mf6_block_out *o)
{
    (void)cpu_level;
    (improved ? mc_wheel_improved_native : mc_wheel_legacy_native)(mc, p, g, checks, mirror,
                                                                   in, o);
}
#elif defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
MC_DEFINE_ISA(avx2, __attribute__((target("arch=x86-64-v3"))))
MC_DEFINE_ISA(avx512, __attribute__((target("arch=x86-64-v4"))))

int mfmc_mc_block_available(int cpu_level) { return cpu_level >= 3; }

void mfmc_mc_steady_block(int cpu_level, const mfmc_mc_const *mc, const mfmc_params *p,
                          const mfmc_geometry *g, int improved, int checks, double mirror,
                          const mfmc_mf6_block_in *in, mfmc_mf6_block_out *o)
{
    if (cpu_level >= 4)
        (improved ? mc_steady_improved_avx512 : mc_steady_legacy_avx512)(mc, p, g, checks,
                                                                         mirror, in, o);
    else
        (improved ? mc_steady_improved_avx2 : mc_steady_legacy_avx2)(mc, p, g, checks, mirror,
                                                                     in, o);
}

void mfmc_mc_wheel_block(int cpu_level, const mfmc_mc_const *mc, const mfmc_params *p,
                         const mfmc_geometry *g, int improved, int checks, double mirror,
                         const mfmc_mc_wheel_block_in *in, mfmc_mf6_block_out *o)
{
    if (cpu_level >= 4)
        (improved ? mc_wheel_improved_avx512 : mc_wheel_legacy_avx512)(mc, p, g, checks,
                                                                       mirror, in, o);
    else
        (improved ? mc_wheel_improved_avx2 : mc_wheel_legacy_avx2)(mc, p, g, checks, mirror,
                                                                   in, o);
}
#else
int mfmc_mc_block_available(int cpu_level)
{
    (void)cpu_level;
    return 0;
}

void mfmc_mc_steady_block(int cpu_level, const mfmc_mc_const *mc, const mfmc_params *p,
                          const mfmc_geometry *g, int improved, int checks, double mirror,
                          const mfmc_mf6_block_in *in, mfmc_mf6_block_out *o)
{
    (void)cpu_level, (void)mc, (void)p, (void)g, (void)improved, (void)checks, (void)mirror,
        (void)in, (void)o;
}

void mfmc_mc_wheel_block(int cpu_level, const mfmc_mc_const *mc, const mfmc_params *p,
                         const mfmc_geometry *g, int improved, int checks, double mirror,
                         const mfmc_mc_wheel_block_in *in, mfmc_mf6_block_out *o)
{
    (void)cpu_level, (void)mc, (void)p, (void)g, (void)improved, (void)checks, (void)mirror,
        (void)in, (void)o;
}
#endif
