/*
 * mf_mc.h -- the motorcycle Magic Formula (de Vries & Pacejka 1997; thesis A.13-A.21;
 * mc-magic-formula.md).
 *
 * The formulas are written, as in the specification, with positive stiffness factors: a
 * positive alpha or gamma gives a positive "formula" force Fy.  The outputs are ISO (TYDEX
 * W) by the [decision] of mc-magic-formula.md: Fxw = Fx, Fyw = -Fy(alpha, gamma),
 * Mzw = -Mz(alpha, gamma), with alpha, gamma the ISO inputs.  So a positive slip angle gives
 * Fyw < 0 and an aligning Mzw > 0, and a positive camber (lean right) gives Fyw < 0
 * (thesis-model.md §1).
 *
 * Scale factors (lambda) of the standard .tir keys, where they mean what they mean in
 * MF 5.2/6.1 (data/README.md has the same list):
 *   LFZO  Fz0' = FNOMIN LFZO, used in dfz, Ky, Dt and Mx (A.21)
 *   LCX   Cx        LMUX  Dx (mux)      LEX  Ex        LKX  Kx
 *   LCY   Cy (Calpha only; Cgamma is not scaled)      LMUY Dy (muy, also of the gamma = 0
 *         force of the trail)            LEY  Ey (Ealpha only; Egamma is not scaled)
 *   LKY   Ky and Ky0 (the gamma = 0 stiffness)        LKYC Kgamma, the camber stiffness
 *   LTR   Dt (pneumatic trail)          LRES Dr (residual torque)
 *   LXAL  Bxalpha (alpha on Fx)         LYKA Bykappa (kappa on Fy)
 *   LMX   the whole of Mx (A.21)        LVMX qsx1 in Mx (A.21)
 *   LSGAL sigma_alpha                   LSGKP sigma_kappa
 */
#ifndef MFMC_MF_MC_H
#define MFMC_MF_MC_H

#include "mfmc/mfmc.h"

/* Constants of the motorcycle form derived once per tyre: every coefficient with its
 * scale factor already applied, so the per-call path multiplies nothing twice. */
typedef struct mfmc_mc_const {
    double fz0;     /* FNOMIN * LFZO [N] */
    double inv_fz0; /* 1 / fz0 [1/N] */
    double fz_max;  /* loads above this (50 fz0) are evaluated at it, to stay finite [N] */
    /* longitudinal (A.16) */
    double cx, pdx1, pdx2, pex1, pex2, pex3, pex4, pkx1, pkx2, pkx3;
    /* lateral (A.17) */
    double cy, pdy1, pdy2, pdy3, pey1, pey2, pey4, pky1, pky2, pky3, pky4, pky5;
    double cg, pky6, pky7, eg;
    /* combined slip */
    double cxa, rbx1, rbx2, rby1, rby2, rby3, cyk;
    /* aligning moment (A.18-A.20) */
    double rc_fz0;  /* Rc / Fz0' [m/N] */
    double rc, ct, qbz1, qbz2, qbz5, qbz6, qbz9, qbz10;
    double qdz1, qdz2, qdz3, qdz4, qdz8, qdz9, qdz10, qdz11;
    double qez1, qez2, qez5, qhz3, qhz4;
    /* overturning moment (A.21) */
    double mx_r0;   /* UNLOADED_RADIUS * LMX [m] */
    double qsx1;    /* QSX1 * LVMX */
    double qsx2, qsx3;
    /* relaxation lengths */
    double c1, c2, c3; /* MC_C1..3 * LSGAL */
    double sigma_kappa; /* MC_SIGMA_KAPPA * LSGKP [m] */
} mfmc_mc_const;

/* Forces of the motorcycle Magic Formula in ISO W (mc-magic-formula.md, [decision] signs). */
typedef struct mfmc_mc_forces {
    double fx, fy, mz;   /* combined slip, ISO W [N, N, N m] */
    double mx;           /* A.21 [N m], ISO W; includes the moment of the lateral offset
                            of the contact point (thesis figure A.6): do not add Fz yA */
    double fy0_nocamber; /* ISO lateral force at gamma = 0 that the trail acts on (A.18),
                            -G_ykappa Fy00, so that mz = -t fy0_nocamber + mzr [N] */
    double t;            /* pneumatic trail [m] (> 0 near alpha = 0) */
    double mzr;          /* residual torque, ISO W [N m] */
    double mux, muy;     /* Dx/Fz, Dy/Fz (with LMUX, LMUY) */
    double kxk;          /* longitudinal slip stiffness Kx [N] (> 0) */
    double kya;          /* cornering stiffness, ISO: -Ky (with camber) [N/rad] (< 0) */
    double sigmay;       /* lateral relaxation length [m] */
    double sigmax;       /* longitudinal relaxation length [m] */
    double fx0, fy0;     /* pure-slip forces, ISO W [N] */
    double gxa, gyk;     /* combined-slip weights G_xalpha, G_ykappa (1 at pure slip) */
} mfmc_mc_forces;

/* How mfmc_mc_eval, mfmc_mc_input_limits (and mc_point.c's entries, stages.h) are
 * compiled: ordinary external functions in libmfmc; the batch translation unit mc_batch.c
 * compiles mf_mc.c and mc_point.c again with MFMC_MC_FN an always-inlined static function,
 * so that a block loop over points vectorises (their transcendental functions are
 * vmath.h's, which round alike in a vector lane and in the scalar call). */
#ifndef MFMC_MC_FN
#define MFMC_MC_FN
#define MFMC_MC_VECTOR 0
#endif
#ifndef MFMC_MC_V3
#define MFMC_MC_V3 0 /* 1: mc_scalar_v3.c's copy of the scalar entries */
#endif

/* The doubles of mfmc_mc_forces, in its order. */
#define MFMC_MC_FORCES_DOUBLES(X)                                                         \
    X(fx) X(fy) X(mz) X(mx) X(fy0_nocamber) X(t) X(mzr) X(mux) X(muy) X(kxk) X(kya)       \
    X(sigmay) X(sigmax) X(fx0) X(fy0) X(gxa) X(gyk)

/* Validate the MC_* keys and the scale factors and fill *c.  Returns MFMC_OK or
 * MFMC_EPARAM with a message naming the key in errbuf (errbuf may be NULL). */
int mfmc_mc_prepare(mfmc_mc_const *c, const mfmc_params *p, char *errbuf, size_t errlen);

/*
 * Evaluate the form.  fz [N] (<= 0 gives zero forces and moments), kappa [-], alpha, gamma
 * [rad] (ISO), vx [m/s] (for the relaxation length; its sign is ignored).  Inputs must be
 * finite (the caller checks); then every output is finite and continuous.  To stay finite
 * for any finite input, |kappa| and |alpha| are limited to 1e6, |gamma| to pi/2 and fz to
 * c->fz_max; none of these limits is reached in a physical use.  p is unused (kept for
 * the interface; everything comes from c).
 */
MFMC_MC_FN void mfmc_mc_eval(const mfmc_mc_const *c, const mfmc_params *p, double fz,
                             double kappa, double alpha, double gamma, double vx,
                             mfmc_mc_forces *out);

/*
 * The input limits of a call (evaluate.c), applied before mfmc_mc_eval and its parts:
 * with checks (use mode hundreds digit 1) the .tir ranges as MF 6's IN-10 applies them
 * (kappa to KPUMIN ... KPUMAX, alpha to ALPMIN ... ALPMAX, gamma to CAMMIN ... CAMMAX, Fz
 * capped at FZMAX; 0 < Fz < FZMIN flagged only), then always the safety limits of
 * mfmc_mc_eval, so that these are said too (with MFMC_FLAG_CLIP_SAFETY).  Returns the
 * MFMC_FLAG_CLIP_* bits of what changed, with MFMC_FLAG_CLIPPED (0 when nothing did).
 */
MFMC_MC_FN int mfmc_mc_input_limits(const mfmc_mc_const *c, const mfmc_params *p,
                                    int checks, double *fz, double *kappa, double *alpha,
                                    double *gamma);

/*
 * The two parts of mfmc_mc_eval the wheel level needs on their own, with the same input
 * limits and giving exactly its doubles:
 *   mfmc_mc_forces_only: out->fx and out->fy (ISO W), i.e. G_xalpha Fx0 and -G_ykappa Fy0
 *   (A.16-A.17 and the cosine weights), without the trail, Mzr and Mx (the MF-Swift
 *   factors of (6.10));
 *   mfmc_mc_relaxation: out->sigmax and out->sigmay, sigma_kappa and Ky (c1 + c2 V +
 *   c3 V^2) with Ky of A.17 (A.18 at gamma = 0), which depend on (fz, gamma, vx) only.
 */
#if !MFMC_MC_VECTOR
MFMC_MC_FN void mfmc_mc_forces_only(const mfmc_mc_const *c, double fz, double kappa,
                                    double alpha, double gamma, double *fx, double *fy);
#endif
void mfmc_mc_relaxation(const mfmc_mc_const *c, double fz, double gamma, double vx,
                        double *sigmax, double *sigmay);

/* ---- the entries above built for x86-64-v3 (mc_scalar_v3.c) ----------------------------- */

/* Whether this build has them and the processor (cpu_level = mfmc_cpu_level(), internal.h)
 * runs them; they give the baseline entries' doubles bit for bit. */
int mfmc_mc_v3_available(int cpu_level);
void mfmc_mc_eval_v3(const mfmc_mc_const *c, double fz, double kappa, double alpha,
                     double gamma, double vx, mfmc_mc_forces *out);
void mfmc_mc_forces_only_v3(const mfmc_mc_const *c, double fz, double kappa, double alpha,
                            double gamma, double *fx, double *fy);

#endif /* MFMC_MF_MC_H */
