/*
 * mf6.h -- the MF 5.2 / 6.1 / 6.2 Magic Formula family (mf6-equations.md).
 *
 * The family is evaluated as MFeval 4.3.1 evaluates one row: the equation ids in the
 * comments (IN-*, RE-*, BA-*, FX0-*, FY0-*, MZ0-*, FXC-*, FYC-*, MZC-*, TS-*, MX-*, MY-*,
 * VT-*, CP-*, RX-*) are those of mf6-equations.md.  Where MFeval produces NaN or Inf the
 * functions here produce a finite value instead; src/core/mf6.md lists every such deviation.
 *
 * The stages are exposed (not installed: src/core only) so that each equation group has
 * its own white-box test table; mfmc_mf6_eval() runs them in MFeval's order.
 */
#ifndef MFMC_MF6_H
#define MFMC_MF6_H

#include <math.h>

#include "mfmc/mfmc.h"
#include "result.h"
#include "vmath.h"

/*
 * How the stage functions are compiled.  In libmfmc they are ordinary external functions
 * (MFMC_MF6_FN empty, MFMC_MF6_LOCAL static).  The batch translation unit mf6_batch.c
 * compiles the same source text once more with both set to always-inlined static
 * functions, so that the compiler sees one straight-line loop body and vectorises it; the
 * operations are the same, so a batch point gives the scalar call's doubles.  Code here must
 * therefore stay free of calls into libm in the paths the batch takes (vmath.h), and of
 * loops whose trip count depends on the point, except where MFMC_MF6_VECTOR bounds them.
 */
#ifndef MFMC_MF6_FN
#define MFMC_MF6_FN
#define MFMC_MF6_LOCAL static
#define MFMC_MF6_VECTOR 0
#endif

/* Before a loop over independent pieces of one point (its curves, the two equivalent slip
 * angles of MZC-1, MZC-2): a vector loop in the scalar entries (gcc, -fopenmp-simd; see
 * mf6_scalar_v3.c), fully unrolled in the vectorised batch, whose lanes are points. */
#if MFMC_MF6_VECTOR && defined(__GNUC__)
#define MFMC_MF6_SIDE_BY_SIDE _Pragma("GCC unroll 8")
#elif defined(__GNUC__) && !defined(__clang__)
#define MFMC_MF6_SIDE_BY_SIDE _Pragma("omp simd")
#else
#define MFMC_MF6_SIDE_BY_SIDE /* (clang: its own vectoriser decides) */
#endif

/* On a function that holds such a loop: every call in it inlined (the kernels of vmath.h
 * included), which the loop needs in order to vectorise -- at -O2 gcc would otherwise call
 * some kernels out of line and run the loop lane by lane -- and the function itself inlined
 * into its callers in the same file: called out of line, its vector loads of the slots the
 * caller has just stored one by one wait for those stores to retire (measured: the scalar
 * call 30 % slower).  The declarations in this header make the definition external. */
#if defined(__GNUC__) && MFMC_MF6_VECTOR
#define MFMC_MF6_INLINE_ALL __attribute__((flatten)) /* (MFMC_MF6_FN inlines already) */
#elif defined(__GNUC__)
#define MFMC_MF6_INLINE_ALL __attribute__((flatten, always_inline)) inline
#else
#define MFMC_MF6_INLINE_ALL
#endif

/* UM-1: a use mode is three digits, each 1 or 2 (111 ... 222). */
static inline int mfmc_mf6_use_mode_valid(int um)
{
    switch (um) {
    case 111: case 112: case 121: case 122: case 211: case 212: case 221: case 222:
        return 1;
    default:
        return 0;
    }
}

/* sgn, and sgn+ (sgn+(0) = +1) of mf6-equations.md §0 */
static inline double mfmc_mf6_sgn(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }
static inline double mfmc_mf6_sgnp(double x) { return x < 0.0 ? -1.0 : 1.0; }

/* cos(atan(x)) = 1/sqrt(1 + x^2): one square root instead of two transcendental calls. */
static inline double mfmc_mf6_cos_atan(double x) { return 1.0 / sqrt(1.0 + x * x); }

/* Constants of the MF 5.2/6.x family derived once per tyre (mfmc_mf6_prepare). */
typedef struct mfmc_mf6_const {
    double fz0s;     /* Fz0' = LFZO * FNOMIN (BA-1) */
    double inv_fz0s; /* 1 / Fz0' */
    double inv_fz0;  /* 1 / FNOMIN */
    double qfz1;     /* Q_FZ1, always derived (VT-1) */
    double qa1, qa2; /* MF 5.2 contact-length coefficients, defaults of CP-3 applied */
    double rtw;      /* (1.075 - 0.5 ASPECT_RATIO) WIDTH (VT-8) */
    double inv_p0;   /* 1 / NOMPRES (IN-13) */
    double inv_v0;   /* 1 / LONGVL */
    double r0_v0;    /* UNLOADED_RADIUS / LONGVL (VT-3, VT-12) */
    double r0_fz0s;  /* UNLOADED_RADIUS / Fz0' (MZ0-6) */
    double sin_cdrp; /* sin(0.5 pi QDRP1) (TS-18) */
    int mx_noload;   /* FZMIN <= 0: the MX-1 / MY-1 low-load rules never trigger */
} mfmc_mf6_const;

/* Inputs the pipeline hands the family (ISO W, SI). */
typedef struct mfmc_mf_input {
    double fz, kappa, alpha, gamma, vx, phit;
    double pressure;  /* Pa; 0 = INFLPRES */
    double omega;     /* rad/s, used when has_omega */
    int has_omega;    /* 1: given (0 means 'estimate', as MFeval); 2: measured, even if 0 */
    int use_mode;     /* 111 ... 222 (already validated) */
} mfmc_mf_input;

/*
 * The state of one evaluation point, shared by the stages.  Filled by
 * mfmc_mf6_point_init (§1-§2.5); the force stages add their results.
 */
typedef struct mfmc_mf6_point {
    int family;          /* MFMC_FAMILY_MF52 / _MF61 / _MF62 */
    int limits;          /* L: hundreds digit 1 (UM-1) */
    int star;            /* tens digit 2: alpha* = tan(alpha) sgn(Vx), gamma* = sin(gamma) */
    int turnslip;        /* units digit 2 */
    int low;             /* low-speed model active (IN-5) */
    int clipped;         /* MFMC_FLAG_CLIP_* of the inputs IN-10 clipped (0: none) */
    double ws, wl;       /* smooth and linear low-speed factors (IN-6) */
    /* loads (table of §2.2) */
    double fz_u, fz, fz_lo, fz_m;
    /* raw and processed inputs */
    double kappa_in, alpha_in, gamma_in, vx;
    double kappa, alpha, gamma, phit, p;
    double kappa_out, alpha_out;
    double sgn_vx;       /* sgn(Vx), 0 at Vx = 0 */
    /* basic quantities (BA-*) */
    double dfz, dpi;
    double tan_alpha;    /* tan(alpha), processed alpha */
    double as, gs;       /* alpha*, gamma* */
    double ca;           /* cos(alpha') (BA-7) */
    /* rolling (RE-*) */
    double czp;          /* RE-1 */
    double omega, omega_ts, re, romega;
    /* turn slip (TS-1 ... TS-15); all zeta = 1 without turn slip */
    double phi, eps_gamma;
    double zeta0, zeta1, zeta2, zeta3, zeta5, zeta6;
    double shyp;         /* TS-14 */
    double kya0;         /* TS-12 (Kya0, without the epsilon) */
    int re_unconverged;  /* RE-4 stopped at its pass limit */
} mfmc_mf6_point;

/* Passes of RE-4 a vectorised batch lane runs before handing the point to the scalar loop
 * (which allows 200); the example MF 6.1 tyre needs 3 to 5 at road speeds. */
#define MFMC_MF6_RE4_LANE_PASSES 8

/* Results of one Fy0 evaluation (§3.2) */
typedef struct mfmc_mf6_fy0_out {
    double fy0, kya, by, cy, dy, ey, shy, svy, svyg, kyg0, muy;
} mfmc_mf6_fy0_out;

/* Results of Fx0 (§3.1) */
typedef struct mfmc_mf6_fx0_out {
    double fx0, kxk, mux, bx, cx, dx, ex, shx, svx;
} mfmc_mf6_fx0_out;

/*
 * Curves of the form sin or cos of C atan(Bx - E (Bx - atan Bx)) (MFsin, MFcos of §0
 * without D), evaluated several at a time (mfmc_mf6_curves_run) because none of a set
 * depends on another's value.  A point has two sets, by slot:
 *   the first (MFMC_MF6_FIRST_*): the sin(PKY4 atan(.)) of Kya (FY0-1) at gamma* and at
 *   gamma* = 0 (for MZC-5), the sin(RVY5 atan(RVY6 kappa)) of SVyk (FYC-2) and the
 *   cos(QSX5 atan(q6^2)) of Mx (MX-2), which depends on the load only -- E = 0;
 *   the force curves (MFMC_MF6_CURVE_*), whose coefficients need the first: Fx0 (FX0-11),
 *   Fy0 (FY0-13), Fy0 at gamma* = 0 (MZC-5), Gxa and Gxa0 (FXC-6, FXC-7), Gyk and Gyk0
 *   (FYC-8, FYC-9), and the MFcos of the pneumatic trail t (MZC-6) when the whole point
 *   is evaluated (its alpha_t,eq needs only the set-up of the others).
 */
enum {
    MFMC_MF6_FIRST_KYA,
    MFMC_MF6_FIRST_KYA0,
    MFMC_MF6_FIRST_SVYK,
    MFMC_MF6_FIRST_MX,
    MFMC_MF6_NFIRST
};
enum {
    MFMC_MF6_CURVE_FX0,
    MFMC_MF6_CURVE_FY0,
    MFMC_MF6_CURVE_FY0G0,
    MFMC_MF6_CURVE_GXA,
    MFMC_MF6_CURVE_GXA0,
    MFMC_MF6_CURVE_GYK,
    MFMC_MF6_CURVE_GYK0,
    MFMC_MF6_CURVE_T,
    MFMC_MF6_NCURVES
};

typedef struct mfmc_mf6_curves {
    double b[MFMC_MF6_NCURVES], c[MFMC_MF6_NCURVES], e[MFMC_MF6_NCURVES];
    double x[MFMC_MF6_NCURVES]; /* the curve's input (slip plus shift) */
    int cosine[MFMC_MF6_NCURVES]; /* 1: MFcos, 0: MFsin */
    double y[MFMC_MF6_NCURVES]; /* its value, set by mfmc_mf6_curves_run */
} mfmc_mf6_curves;

static inline void mfmc_mf6_curve_set(mfmc_mf6_curves *k, int slot, double b, double c,
                                      double e, double x, int cosine)
{
    k->b[slot] = b;
    k->c[slot] = c;
    k->e[slot] = e;
    k->x[slot] = x;
    k->cosine[slot] = cosine;
}

/* A slot not used by this point: finite values, its y ignored. */
static inline void mfmc_mf6_curve_unused(mfmc_mf6_curves *k, int slot)
{
    mfmc_mf6_curve_set(k, slot, 0.0, 0.0, 0.0, 0.0, 0);
}

/* Pure-slip aligning-moment coefficients (§3.3) */
typedef struct mfmc_mf6_mz0_out {
    double dt, bt, ct, et, dr, br, at, ar, kyap;
    /* turn slip (TS-17, TS-18); 0 without it */
    double mzp_inf, kzgr0, drp;
} mfmc_mf6_mz0_out;

/* Derive the constants (called by mfmc_tyre_create); returns MFMC_OK or MFMC_EPARAM with
 * a message in errbuf naming the key. */
MFMC_MF6_FN int mfmc_mf6_prepare(mfmc_mf6_const *c, const mfmc_params *p, char *errbuf,
                                 size_t errlen);

/* Evaluate one point exactly as MFeval 4.3.1 does (row-wise): fills every MFeval column
 * (the first MFMC_RESULT_MFEVAL_COLUMNS fields of *out, ikya = 0) and out->flags; no
 * TYRESIDE mirroring (evaluate.c does it).  Returns MFMC_OK; MFMC_WARNING when the last-
 * resort sanitiser replaced a non-finite value by 0 (src/core/mf6.md); MFMC_EDOMAIN (nothing
 * written) for a NaN/Inf input or a negative pressure; MFMC_EINVAL (nothing written) for a
 * NULL pointer, a family other than MF52/MF61/MF62 or a use mode outside 111 ... 222. */
MFMC_MF6_FN int mfmc_mf6_eval(const mfmc_mf6_const *c, const mfmc_params *p, int family,
                  const mfmc_mf_input *in, mfmc_result *out);

/* The two halves of mfmc_mf6_eval: the input checks (MFMC_OK, or the status above), and
 * the evaluation of a checked point (no checks; what the vectorised batch runs). */
MFMC_MF6_FN int mfmc_mf6_check(int family, const mfmc_mf_input *in);
MFMC_MF6_FN int mfmc_mf6_eval_point(const mfmc_mf6_const *c, const mfmc_params *p, int family,
                                    const mfmc_mf_input *in, mfmc_result *out);

/* The cheap entries of the wheel level (evaluate.c), each at a checked point and giving
 * exactly the doubles mfmc_mf6_eval_point stores for the same input:
 *   mfmc_mf6_eval_forces: out->fx, out->fy (FXC-8, FYC-11): point init, Fx0, Fy0, Gxa, Gyk
 *   (mfmc_mf6_forces), nothing of Mz, Mx, My, the vertical or the patch;
 *   mfmc_mf6_relaxation: out->sigmax, out->sigmay (RX-3 from Kxk (FX0-4) and Kya (FY0-1),
 *   RX-4 for MF 5.2) from the load, pressure and camber processing alone
 *   (mfmc_mf6_point_loads; the whole point init with turn slip, whose zeta3 needs the spin).
 * Both return MFMC_OK, or MFMC_WARNING when a non-finite value was replaced by 0. */
MFMC_MF6_FN int mfmc_mf6_eval_forces(const mfmc_mf6_const *c, const mfmc_params *p,
                                     int family, const mfmc_mf_input *in, double *fx,
                                     double *fy);
MFMC_MF6_FN int mfmc_mf6_relaxation(const mfmc_mf6_const *c, const mfmc_params *p,
                                    int family, const mfmc_mf_input *in, double *sigmax,
                                    double *sigmay);

/* The standard model's steady state at a checked point (standard.c): mfmc_mf6_eval_point,
 * then the T moments and the transfer to C with Rl, writing every member of *r.  Returns as
 * mfmc_mf6_eval_point. */
MFMC_MF6_FN int mfmc_standard_steady(const mfmc_mf6_const *c, const mfmc_params *p,
                                     int family, const mfmc_mf_input *in, mfmc_result *r);

/* ---- the entries above built for x86-64-v3 (mf6_scalar_v3.c) ---------------------------- */

/* Whether this build has them and the processor (cpu_level = mfmc_cpu_level(), internal.h)
 * runs them; they give the same doubles as the entries above, faster (the curves of
 * mfmc_mf6_curves_run run four lanes at a time). */
int mfmc_mf6_v3_available(int cpu_level);
int mfmc_mf6_eval_v3(const mfmc_mf6_const *c, const mfmc_params *p, int family,
                     const mfmc_mf_input *in, mfmc_result *out);
int mfmc_standard_steady_v3(const mfmc_mf6_const *c, const mfmc_params *p, int family,
                            const mfmc_mf_input *in, mfmc_result *r);
int mfmc_mf6_eval_forces_v3(const mfmc_mf6_const *c, const mfmc_params *p, int family,
                            const mfmc_mf_input *in, double *fx, double *fy);
int mfmc_mf6_relaxation_v3(const mfmc_mf6_const *c, const mfmc_params *p, int family,
                           const mfmc_mf_input *in, double *sigmax, double *sigmay);

/* ---- the vectorised batch kernel (mf6_batch.c) ----------------------------------------- */

/* Points per block of the batch kernel. */
#define MFMC_MF6_BLOCK 32

/* A block's inputs, as mfmc_steady_input (not mirrored; every array filled). */
typedef struct mfmc_mf6_block_in {
    double fz[MFMC_MF6_BLOCK], kappa[MFMC_MF6_BLOCK], alpha[MFMC_MF6_BLOCK];
    double gamma[MFMC_MF6_BLOCK], vx[MFMC_MF6_BLOCK], phit[MFMC_MF6_BLOCK];
    double pressure[MFMC_MF6_BLOCK], omega[MFMC_MF6_BLOCK];
    int has_omega[MFMC_MF6_BLOCK]; /* per lane, so that it selects per lane */
} mfmc_mf6_block_in;

/* A block's results: the doubles of mfmc_result as arrays, in mfmc_result's order, then
 * flags, the status of mfmc_mf6_eval_point and whether the sanitiser replaced a value. */
typedef struct mfmc_mf6_block_out {
#define MFMC_MF6_BLOCK_FIELD(f) double f[MFMC_MF6_BLOCK];
    MFMC_RESULT_DOUBLES(MFMC_MF6_BLOCK_FIELD)
#undef MFMC_MF6_BLOCK_FIELD
    int flags[MFMC_MF6_BLOCK], status[MFMC_MF6_BLOCK], sanitised[MFMC_MF6_BLOCK];
} mfmc_mf6_block_out;

/* The end of a kernel lane as evaluate.c's finish_in_place: the mirroring and the last line
 * of defence (a lane it touched is evaluated again by the scalar call, batch.c), then lane
 * j of the block's results with status st.  Shared by the kernels (mf6_batch.c,
 * mc_batch.c), which inline it. */
static inline void mfmc_mf6_block_store(mfmc_result *r, double mirror, int st, size_t j,
                                        mfmc_mf6_block_out *o)
{
    int bad;
    mfmc_result_mirror(r, mirror);
    bad = mfmc_result_sanitise(r);
#define MFMC_STORE_FIELD(f) o->f[j] = r->f;
    MFMC_RESULT_DOUBLES(MFMC_STORE_FIELD)
#undef MFMC_STORE_FIELD
    o->flags[j] = r->flags;
    o->status[j] = st;
    o->sanitised[j] = bad;
}

/* A block's wheel-level inputs for the standard model (mfmc_mf6_wheel_block): per lane
 * what mfmc_wheel_geometry (evaluate.c) formed for the point -- the load and stiffness
 * before (6.10), the steady-state slips, the mirrored camber and turn slip, the contact --
 * and the point's speed, spin and pressure. */
typedef struct mfmc_mf6_wheel_block_in {
    double fz[MFMC_MF6_BLOCK], cz[MFMC_MF6_BLOCK], re[MFMC_MF6_BLOCK];
    double kappa[MFMC_MF6_BLOCK], alpha[MFMC_MF6_BLOCK], gamma[MFMC_MF6_BLOCK];
    double vx[MFMC_MF6_BLOCK], phit[MFMC_MF6_BLOCK], pressure[MFMC_MF6_BLOCK];
    double omega[MFMC_MF6_BLOCK];
    double rho[MFMC_MF6_BLOCK], rl[MFMC_MF6_BLOCK], reo[MFMC_MF6_BLOCK];
    double ua[MFMC_MF6_BLOCK], va[MFMC_MF6_BLOCK], ya[MFMC_MF6_BLOCK], h[MFMC_MF6_BLOCK];
    double sin_gamma[MFMC_MF6_BLOCK], cos_gamma[MFMC_MF6_BLOCK];
    int swift[MFMC_MF6_BLOCK]; /* (6.10) applies to the lane */
} mfmc_mf6_wheel_block_in;

/* Whether this build and the processor (cpu_level, as above) have the vectorised kernels
 * (x86-64-v3: AVX2; x86-64-v4: AVX-512), steady state and wheel level alike. */
int mfmc_mf6_steady_block_available(int cpu_level);

/* Evaluate a block of MFMC_MF6_BLOCK points of an MF 5.2 or MF 6.1 tyre (family) in the
 * standard model, steady state, use mode 111 or 121 (input limits, no turn slip), mirror
 * +-1 as mfmc_eval_steady; only when mfmc_mf6_steady_block_available().  A lane whose
 * point failed the checks, or with MFMC_FLAG_UNCONVERGED or sanitised set, must be
 * evaluated again by the scalar call. */
void mfmc_mf6_steady_block(int cpu_level, const mfmc_mf6_const *c, const mfmc_params *p,
                           int family, int use_mode, double mirror,
                           const mfmc_mf6_block_in *in, mfmc_mf6_block_out *o);

/* The standard model's wheel level for a block (steady-state slips, use mode 111 or 121,
 * MF 5.2 or 6.1, mirror +-1): per lane the MF-Swift step (6.10), the point in the legacy
 * frame (mf6_wheel.c), the mirroring and the last line of defence, as mfmc_eval_wheel does
 * after mfmc_wheel_geometry.  o->status holds mfmc_mf6_legacy_point's status; a lane with an
 * error status, MFMC_FLAG_UNCONVERGED or sanitised set must be evaluated by the scalar call. */
void mfmc_mf6_wheel_block(int cpu_level, const mfmc_mf6_const *c, const mfmc_params *p,
                          int family, int use_mode, double mirror,
                          const mfmc_mf6_wheel_block_in *in, mfmc_mf6_block_out *o);

/* ---- stages (mf6.c, mf6_slip.c, mf6_vertical.c) ---------------------------------------- */

/* §1, §2: use mode, input processing, Re/omega, basic quantities, turn-slip spin. */
MFMC_MF6_FN void mfmc_mf6_point_init(const mfmc_mf6_const *c, const mfmc_params *p, int family,
                         const mfmc_mf_input *in, mfmc_mf6_point *pt);

/* The part of mfmc_mf6_point_init that depends on the load, pressure and camber only:
 * family and use-mode flags, IN-1, IN-2, IN-10 of Fz, gamma and p, IN-13, BA-2, BA-3,
 * MZ0-1's load, BA-4's gamma*, and every zeta = 1 (no turn slip).  The other fields of
 * *pt are not set. */
MFMC_MF6_FN void mfmc_mf6_point_loads(const mfmc_mf6_const *c, const mfmc_params *p,
                                      int family, const mfmc_mf_input *in,
                                      mfmc_mf6_point *pt);

/* RE-2, RE-3: Romega and Re at the spin omega (pt->czp, pt->fz_u set). */
MFMC_MF6_FN double mfmc_mf6_romega(const mfmc_params *p, const mfmc_mf6_const *c, double omega);
MFMC_MF6_FN double mfmc_mf6_re(const mfmc_params *p, const mfmc_mf6_point *pt, double romega);
/* RE-3's omega-independent term (Fz0/Cz_p)(DREFF atan(BREFF Fz/Fz0) + FREFF Fz/Fz0). */
MFMC_MF6_FN double mfmc_mf6_re_defl(const mfmc_params *p, const mfmc_mf6_point *pt);

/* TS-6 ... TS-14: the turn-slip factors that do not depend on gamma* (needs pt->phi). */
MFMC_MF6_FN void mfmc_mf6_turnslip(const mfmc_mf6_const *c, const mfmc_params *p,
                                   mfmc_mf6_point *pt);

/* FX0-4 Kxk (needs pt->fz, dfz, dpi) and FY0-1 Kya at camber gs (pt->fz, dpi, zeta3):
 * the slip stiffnesses, used by Fx0 / Fy0 and by the relaxation lengths (RX-3). */
MFMC_MF6_FN double mfmc_mf6_kxk(const mfmc_params *p, const mfmc_mf6_point *pt);
MFMC_MF6_FN double mfmc_mf6_kya(const mfmc_mf6_const *c, const mfmc_params *p,
                                const mfmc_mf6_point *pt, double gs);

/* Evaluate the curves in slots 0 ... n - 1 of k (y from b, c, e, x, cosine); curvature 0
 * promises that every E is 0 (the first set). */
MFMC_MF6_FN void mfmc_mf6_curves_run(mfmc_mf6_curves *k, int n, int curvature);

/* MZC-1, MZC-2 without the signs: atan(sqrt(tan^2 a[i] + kk2)) for the two angles a
 * (alpha_r, alpha_t), side by side. */
MFMC_MF6_FN void mfmc_mf6_equivalent_slips(const double a[2], double kk2, double eq[2]);

/* FY0-1 in two parts around its sine: the curve in the given slot, then Kya from its
 * value y; FYC-2's sine in the given slot. */
MFMC_MF6_FN void mfmc_mf6_kya_setup(const mfmc_mf6_const *c, const mfmc_params *p,
                                    const mfmc_mf6_point *pt, double gs, mfmc_mf6_curves *k,
                                    int slot);
MFMC_MF6_FN double mfmc_mf6_kya_finish(const mfmc_mf6_const *c, const mfmc_params *p,
                                       const mfmc_mf6_point *pt, double gs, double y);
MFMC_MF6_FN void mfmc_mf6_svyk_setup(const mfmc_params *p, const mfmc_mf6_point *pt,
                                     mfmc_mf6_curves *k, int slot);

/* §3.1 Fx0 in two parts around its curve: FX0-1 ... FX0-10 and the curve's coefficients
 * (slot FX0); FX0-11, FX0-12 from its value. */
MFMC_MF6_FN void mfmc_mf6_fx0_setup(const mfmc_mf6_const *c, const mfmc_params *p,
                                    const mfmc_mf6_point *pt, mfmc_mf6_fx0_out *o,
                                    mfmc_mf6_curves *k);
MFMC_MF6_FN void mfmc_mf6_fx0_finish(const mfmc_mf6_point *pt, const mfmc_mf6_curves *k,
                                     mfmc_mf6_fx0_out *o);

/* §3.2 Fy0 in two parts: FY0-2 ... FY0-12 and FY0-15 from Kya (FY0-1) with the curve in
 * the given slot; FY0-13, FY0-14 from its value. */
MFMC_MF6_FN void mfmc_mf6_fy0_setup(const mfmc_mf6_const *c, const mfmc_params *p,
                                    const mfmc_mf6_point *pt, double gs, double kya,
                                    mfmc_mf6_fy0_out *o, mfmc_mf6_curves *k, int slot);
MFMC_MF6_FN void mfmc_mf6_fy0_finish(const mfmc_mf6_point *pt, const mfmc_mf6_curves *k,
                                     int slot, mfmc_mf6_fy0_out *o);

/* §4.1, §4.2 in two parts: the curves of Gxa (FXC-1 ... FXC-5) and of Gyk with SVyk
 * (FYC-1 ... FYC-7, FYC-10; svyk_sine: FYC-2's sine, slot MFMC_MF6_FIRST_SVYK); then Gxa
 * (FXC-6, FXC-7) and Gyk (FYC-8, FYC-9). */
MFMC_MF6_FN void mfmc_mf6_gxa_setup(const mfmc_params *p, const mfmc_mf6_point *pt,
                                    mfmc_mf6_curves *k);
MFMC_MF6_FN double mfmc_mf6_gxa_finish(const mfmc_mf6_curves *k);
MFMC_MF6_FN void mfmc_mf6_gyk_setup(const mfmc_params *p, const mfmc_mf6_point *pt,
                                    double muy, double svyk_sine, double *svyk,
                                    mfmc_mf6_curves *k);
MFMC_MF6_FN double mfmc_mf6_gyk_finish(const mfmc_mf6_curves *k);

/* The single stages, each with its own curves (the white-box tests' entries):
 * §3.1 Fx0 (FX0-1 ... FX0-12). */
MFMC_MF6_FN void mfmc_mf6_fx0(const mfmc_mf6_const *c, const mfmc_params *p,
                              const mfmc_mf6_point *pt,
                  mfmc_mf6_fx0_out *o);

/* §3.2 Fy0 at camber gs (gamma*; the main call passes pt->gs, Mz's Fy0|gamma=0 passes 0). */
MFMC_MF6_FN void mfmc_mf6_fy0(const mfmc_mf6_const *c, const mfmc_params *p,
                              const mfmc_mf6_point *pt,
                  double gs, mfmc_mf6_fy0_out *o);

/* §3.3 Mz0 coefficients from the main Fy0 call. */
MFMC_MF6_FN void mfmc_mf6_mz0(const mfmc_mf6_const *c, const mfmc_params *p,
                              const mfmc_mf6_point *pt,
                  const mfmc_mf6_fy0_out *fy0, mfmc_mf6_mz0_out *o);

/* §3.1, §3.2 (Fy0 at pt->gs) and §4.1, §4.2: the combined forces Fx = Gxa Fx0 (FXC-8)
 * and Fy = Gyk Fy0 + SVyk (FYC-11), with the stage outputs they come from; with fy0g0 not
 * NULL also Fy0 at gamma* = 0 for MZC-5, and Mx's first-set curve in cos_q6 (for
 * mfmc_mf6_mx; its lane is free).  In two halves around the force curves:
 * mfmc_mf6_forces_setup runs the first set and sets up the force curves in k (all but
 * slot MFMC_MF6_CURVE_T, which the caller fills or marks unused), and, once the caller
 * has run k, mfmc_mf6_forces_finish combines them; mfmc_mf6_forces does all three. */
MFMC_MF6_FN void mfmc_mf6_forces_setup(const mfmc_mf6_const *c, const mfmc_params *p,
                                       const mfmc_mf6_point *pt, mfmc_mf6_fx0_out *fx0,
                                       mfmc_mf6_fy0_out *fy0, mfmc_mf6_fy0_out *fy0g0,
                                       double *svyk, mfmc_mf6_curves *k,
                                       double *cos_q6);
MFMC_MF6_FN void mfmc_mf6_forces_finish(const mfmc_mf6_point *pt, const mfmc_mf6_curves *k,
                                        mfmc_mf6_fx0_out *fx0, mfmc_mf6_fy0_out *fy0,
                                        mfmc_mf6_fy0_out *fy0g0, double svyk, double *gxa,
                                        double *gyk, double *fx, double *fy);
MFMC_MF6_FN void mfmc_mf6_forces(const mfmc_mf6_const *c, const mfmc_params *p,
                                 const mfmc_mf6_point *pt, mfmc_mf6_fx0_out *fx0,
                                 mfmc_mf6_fy0_out *fy0, mfmc_mf6_fy0_out *fy0g0, double *gxa,
                                 double *gyk, double *svyk, double *fx, double *fy);

/* FXC-1 ... FXC-7: Gxa;  FYC-1 ... FYC-9: Gyk and SVyk (after FYC-10). */
MFMC_MF6_FN double mfmc_mf6_gxa(const mfmc_params *p, const mfmc_mf6_point *pt);
MFMC_MF6_FN double mfmc_mf6_gyk(const mfmc_params *p, const mfmc_mf6_point *pt, double muy,
                    double *svyk);

/* TS-21 with the finite rules of src/core/mf6.md: the real part of
 * cos(zeta7 * u) for x = Mzp90 / |Drp|, u = atan(Br alpha_r,eq). */
MFMC_MF6_FN double mfmc_mf6_cos_cr(double x, double u);

/* TS-20, TS-21: zeta7's argument x = Mzp90/|Drp| (gyk from FYC-9), with the finite
 * limits of src/core/mf6.md where MFeval divides 0 by 0 or by 0. */
MFMC_MF6_FN double mfmc_mf6_cr_arg(const mfmc_params *p, const mfmc_mf6_point *pt,
                       const mfmc_mf6_mz0_out *mz0, double gyk);

/* Largest |Mzp90/|Drp|| used by TS-21 (src/core/mf6.md, Q-2). */
#define MFMC_MF6_CR_ARG_MAX 1.0e4

/* MX-1, MX-2 (fy combined) and MY-1 ... MY-7 (fx combined). */
MFMC_MF6_FN double mfmc_mf6_mx(const mfmc_mf6_const *c, const mfmc_params *p,
                               const mfmc_mf6_point *pt, double fy, double cos_q6);
/* MX-2's curve cos(QSX5 atan(q6^2)), q6 = QSX6 Fz/Fz0 (it depends on the load only), in
 * the given slot of the first set; mfmc_mf6_mx takes its value as cos_q6. */
MFMC_MF6_FN void mfmc_mf6_mx_setup(const mfmc_mf6_const *c, const mfmc_params *p,
                                   const mfmc_mf6_point *pt, mfmc_mf6_curves *k, int slot);
MFMC_MF6_FN double mfmc_mf6_my(const mfmc_mf6_const *c, const mfmc_params *p,
                               const mfmc_mf6_point *pt,
                   double fx);

/* §8 vertical: rho, Rl, Cz (fx, fy combined).  Returns the flags of the state it found
 * (src/core/mf6.md, "Unphysical states"): MFMC_FLAG_NO_ROOT when no deflection carries
 * the load (MF 6.2 below the smallest load the camber allows, VT-3's factor <= 0),
 * MFMC_FLAG_UNPHYSICAL when the state left the tyre's domain; 0 otherwise. */
MFMC_MF6_FN int mfmc_mf6_vertical(const mfmc_mf6_const *c, const mfmc_params *p,
                      const mfmc_mf6_point *pt, double fx, double fy, double *rho,
                      double *rl, double *cz);

/* VT-8 ... VT-12: the MF 6.2 load at loaded radius r; *rhoz gets VT-11's rho_z. */
MFMC_MF6_FN double mfmc_mf6_fz62(const mfmc_mf6_const *c, const mfmc_params *p,
                     const mfmc_mf6_point *pt, double fx, double fy, double r, double *rhoz);

/* §9.1 contact patch 2a, 2b and §9.2 carcass stiffnesses and relaxation lengths. */
MFMC_MF6_FN void mfmc_mf6_patch(const mfmc_mf6_const *c, const mfmc_params *p,
                                const mfmc_mf6_point *pt,
                    double *two_a, double *two_b);
MFMC_MF6_FN void mfmc_mf6_relax(const mfmc_mf6_const *c, const mfmc_params *p,
                                const mfmc_mf6_point *pt,
                    double kxk, double kya, double *cx, double *cy, double *sigmax,
                    double *sigmay);

#endif /* MFMC_MF6_H */
