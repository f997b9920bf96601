/*
 * stages.h -- the pipeline stages of the thesis tyre model (contact, vertical load,
 * rolling radius, slip, rolling resistance), each a pure function of its inputs.
 * Equation numbers refer to Versteden (2005); see thesis-model.md in the specification.
 */
#ifndef MFMC_STAGES_H
#define MFMC_STAGES_H

#include <math.h>

#include "internal.h"

/*
 * How the stage functions (contact.c, vertical.c, rolling_radius.c, slip.c,
 * rolling_resistance.c, thesis.c) are compiled: ordinary external functions in libmfmc;
 * the motorcycle form's batch kernel (mc_batch.c) compiles their source once more with
 * MFMC_STAGE_FN an always-inlined static function, so that its block loop is one
 * straight-line body that gcc vectorises -- the scheme of mf6.h.  So the stages call no
 * libm function (their transcendental functions are vmath.h's, which round alike in a
 * vector lane and in the scalar call) and have no loop whose trip count depends on the
 * point.
 */
#ifndef MFMC_STAGE_FN
#define MFMC_STAGE_FN
#endif

/* ---- evaluate.c: how a call evaluates ------------------------------------------------- */

/* Everything one evaluation needs to know about how to evaluate. */
typedef struct mfmc_setup {
    int model;     /* MFMC_MODEL_LEGACY / IMPROVED / STANDARD */
    int use_mode;  /* 111 .. 222 */
    double mirror; /* -1 when the tyre is mounted opposite to its TYRESIDE */
    const mfmc_options *opt; /* the caller's options (its errbuf), may be NULL */
} mfmc_setup;

/* The setup of a call from its options, the property set's MC_MODEL and the defaults;
 * MFMC_OK, or the error with the handle's message set. */
int mfmc_eval_resolve(mfmc_tyre *t, const mfmc_options *opt, mfmc_setup *s);

/* |gamma| must stay below 90 degrees: the wheel would lie flat on the road. */
#define MFMC_GAMMA_MAX 1.5620696805349486 /* 89.5 degrees */

/* Whether every input of a steady-state point is finite (omega only when given). */
static inline int mfmc_steady_finite(const mfmc_steady_input *in)
{
    return isfinite(in->fz) && isfinite(in->kappa) && isfinite(in->alpha) &&
           isfinite(in->gamma) && isfinite(in->vx) && isfinite(in->phit) &&
           isfinite(in->pressure) && (!in->has_omega || isfinite(in->omega));
}

/* Whether every input of a wheel-state point is finite (u, v only when transient). */
static inline int mfmc_wheel_finite(const mfmc_wheel_input *in)
{
    return isfinite(in->h) && isfinite(in->dhdt) && isfinite(in->gamma) &&
           isfinite(in->vx) && isfinite(in->vy) && isfinite(in->omega) &&
           isfinite(in->phit) && isfinite(in->pressure) &&
           (!in->transient || (isfinite(in->u) && isfinite(in->v)));
}

/* Whether a steady-state input passes the point checks of mfmc_eval_steady (finite,
 * pressure >= 0, |gamma| <= MFMC_GAMMA_MAX), without their messages: the failing call
 * names the problem.  Inline: the motorcycle form's batch kernel (mc_batch.c) runs the
 * checks in its vector loop. */
static inline int mfmc_steady_input_ok(const mfmc_steady_input *in)
{
    return mfmc_steady_finite(in) && !(in->pressure < 0.0) &&
           !(fabs(in->gamma) > MFMC_GAMMA_MAX);
}

/* The same for a wheel-state input (mfmc_eval_wheel's point checks). */
static inline int mfmc_wheel_input_ok(const mfmc_wheel_input *in)
{
    return mfmc_wheel_finite(in) && !(in->pressure < 0.0) &&
           !(fabs(in->gamma) > MFMC_GAMMA_MAX);
}

/* ---- contact.c: flat-road contact routine ------------------------------------------ */

/* Geometry of the contact for one wheel-centre height h and camber gamma. */
typedef struct mfmc_contact {
    double rho_free; /* rho' before the clamp (4.1 / 6.9) [m]; < 0 when off the road */
    double rho;      /* max(0, rho') (4.2) [m] */
    double ua, va;   /* undeformed contact point A in the contour frame (6.6-6.7) [m] */
    double ya;       /* lateral offset of A from C along yw [m] */
    double reo;      /* undeformed rolling radius of the cambered contour (6.14) [m] */
    double rl;       /* |OC| = h / cos(gamma) [m] */
    double h;        /* wheel-centre height [m] */
    double sin_gamma, cos_gamma; /* of the camber it was formed for, for the later stages */
} mfmc_contact;

/* The camber's sine and cosine and the lowest point A = (ua, va) of the cross-section for
 * them (6.6-6.8), where a caller has them already: the road routine's contact, whose last
 * iteration formed them for the camber relative to the local road.  The stages below then
 * take them instead of the sine and cosine of gamma and the lowest point computed again
 * (the same values to rounding). */
typedef struct mfmc_camber_known {
    double s, co, ua, va;
} mfmc_camber_known;

/* Height of the lowest point of the undeformed contour below the wheel centre: h at which
 * rho' = 0.  Legacy: rt + (R0 - rt) cos(gamma) (4.1); improved: -uA sin(gamma) +
 * (R0 - b - vA) cos(gamma) (6.9). */
MFMC_STAGE_FN double mfmc_contact_free_height(const mfmc_geometry *g, int improved,
                                              double gamma, mfmc_contact *c);
/* The same for a known camber and lowest point. */
MFMC_STAGE_FN double mfmc_contact_free_height_known(const mfmc_geometry *g, int improved,
                                                    const mfmc_camber_known *k,
                                                    mfmc_contact *c);
/* The lowest point A of the contour towards a road plane at camber sin s, cos co: (ua, va)
 * in the contour frame (6.6-6.8; the circle: straight below the crown centre); returns the
 * distance from O to the contour centre along -zc (R0 - b, R0 - rt).  *rc (unless NULL):
 * the cross-section's radius of curvature at A, a^2 b^2 / (a^2 s^2 + b^2 co^2)^(3/2) for
 * the ellipse, rt for the circle.  road_contact.c uses it for the tangent plane of an
 * uneven road and the Jacobian of its iteration, at every iteration: hence inline, here. */
static inline double mfmc_contact_lowest_point(const mfmc_geometry *g, int improved,
                                               double s, double co, double *ua, double *va,
                                               double *rc)
{
    if (improved) {
        /* (6.6-6.8) as ellipse_lowest_point, through one reciprocal 1 / n shared with the
         * radius of curvature of the ellipse at A, a^2 b^2 / n^3 (the road routine calls
         * this at every iteration) */
        double a = g->a, b = g->b, rn = 1.0 / sqrt(a * a * s * s + b * b * co * co);
        *ua = -a * a * s * rn;
        *va = -b * b * co * rn;
        if (rc)
            *rc = a * a * (b * b) * (rn * rn * rn);
        return g->r0 - g->b;
    }
    *ua = -g->rt * s;
    *va = -g->rt * co;
    if (rc)
        *rc = g->rt;
    return g->r0 - g->rt;
}

/* The contact routine for a wheel-centre height h (4.1-4.2, 6.2-6.9); k: the camber's
 * sine, cosine and lowest point when known (NULL: from gamma). */
MFMC_STAGE_FN void mfmc_contact_from_height(const mfmc_geometry *g, int improved, double gamma,
                                            const mfmc_camber_known *k, double h,
                                            mfmc_contact *c);
/* The same geometry for a given deflection rho >= 0 (the steady level's inverse). */
MFMC_STAGE_FN void mfmc_contact_from_deflection(const mfmc_geometry *g, int improved,
                                                double gamma, double rho, mfmc_contact *c);

/* ---- vertical.c: vertical load --------------------------------------------------------- */

/* Elastic vertical load for deflection rho >= 0: legacy Cz rho (4.3); improved
 * (1 - qc|gamma|)(qfz1 rho/R0 + qfz2 (rho/R0)^2) Fz0 (6.11).  *cz (may be NULL) receives
 * the tangent stiffness dFz/drho. */
MFMC_STAGE_FN double mfmc_vertical_elastic(const mfmc_geometry *g, int improved, double gamma,
                                           double rho, double *cz);
/* Inverse of mfmc_vertical_elastic: the deflection that carries fz >= 0. */
MFMC_STAGE_FN double mfmc_vertical_deflection(const mfmc_geometry *g, int improved,
                                              double gamma, double fz);
/* Load with damping Kz drho/dt (4.3, [decision] also improved), faded in over the first
 * millimetre of deflection so that the load is continuous at lift-off, and never < 0. */
MFMC_STAGE_FN double mfmc_vertical_load(const mfmc_geometry *g, int improved, double gamma,
                                        double rho, double drho_dt, double *cz);
/* MF-Swift factor of (6.10): 1 + qv2 |Omega R0/V0| - (qFcx Fx/Fz0)^2 - (qFcy Fy/Fz0)^2,
 * floored at 0.1 so that the stiffness stays positive.  Inline: the vectorised batch's
 * wheel level (mf6_wheel.c) needs it in its loop. */
static inline double mfmc_vertical_swift_factor(const mfmc_params *p, double omega, double fx,
                                                double fy)
{
    double fz0 = p->FNOMIN, v0 = p->LONGVL > 0.0 ? p->LONGVL : 16.7;
    double ax = p->Q_FCX * fx / fz0, ay = p->Q_FCY * fy / fz0;
    double f = 1.0 + p->Q_V2 * fabs(omega * p->UNLOADED_RADIUS / v0) - ax * ax - ay * ay;
    return f > 0.1 ? f : 0.1; /* (6.10) */
}

/* ---- rolling_radius.c: effective rolling radius ----------------------------------------- */

/* Legacy (4.7-4.9): R0 - rhoFz0 (D atan(B rhod) + F rhod).  Improved (6.13-6.17):
 * Reo - rhoFz0 (D atan(B rhod) + F rhod) cos(gamma), with cos(gamma) as the contact
 * routine formed it (mfmc_contact.cos_gamma). */
MFMC_STAGE_FN double mfmc_rolling_radius(const mfmc_geometry *g, const mfmc_params *p,
                                         int improved, double cos_gamma, double rho,
                                         double reo);

/* ---- slip.c: slip quantities -------------------------------------------------------------- */

typedef struct mfmc_slip {
    double vsx, vsy; /* slip velocities (A.8-A.9) [m/s] */
    double kappa;    /* longitudinal slip (A.10) */
    double alpha;    /* slip angle (A.11) [rad] */
    double du_dt, dv_dt; /* transient deflection rates (A.23-A.24) [m/s] */
} mfmc_slip;

/* Speed below which the slips are regularised: max(VXLOW, 1e-3) [m/s]. */
MFMC_STAGE_FN double mfmc_slip_vlow(const mfmc_params *p);
/* A continuous sign of vx: vx / max(|vx|, vlow). */
MFMC_STAGE_FN double mfmc_slip_sign(double vx, double vlow);
/* Steady slips (A.8-A.11) from the contact-point velocity and the spin. */
MFMC_STAGE_FN void mfmc_slip_steady(double vx, double vy, double omega, double re, double vlow,
                      mfmc_slip *s);
/* Transient slips (A.23-A.26): kappa', alpha' from the deflections u, v and their rates. */
MFMC_STAGE_FN void mfmc_slip_transient(double vx, double vy, double omega, double re,
                                       double vlow, double u, double v, double sigma_kappa,
                                       double sigma_alpha, mfmc_slip *s);

/* ---- thesis.c, evaluate.c: the geometry before the Magic Formula ------------------------ */

/* A wheel state's geometry and load (mfmc_wheel_geometry): what mfmc_eval_wheel forms
 * before the MF-Swift step, shared with the batch. */
typedef struct mfmc_wheel_state {
    double gamma, vy, phit; /* the inputs mirrored for the tyre's side */
    double vlow;            /* mfmc_slip_vlow */
    mfmc_contact c;         /* contact from the height (4.1-4.2, 6.2-6.9) */
    double fz, cz;          /* vertical load and stiffness, before (6.10) */
    double re;              /* effective rolling radius (4.7, 6.13-6.17) */
    int swift;              /* (6.10) applies */
    mfmc_slip sl;           /* steady-state slips (A.8-A.12) when not transient or swift */
    int flags;              /* the MF-Swift pass's MFMC_FLAG_* (evaluate.c), else 0 */
} mfmc_wheel_state;

/* thesis.c: the contact, the vertical load, Re and the steady-state slips of a checked
 * wheel-state point for model (MFMC_MODEL_*) on geometry g (the standard model's: the
 * tyre's g_std), the tyre mounted with mirror (+-1, mfmc_setup); k (NULL unless known):
 * the camber's sine, cosine and lowest point for in->gamma, as the tyre sees it before
 * the mirror. */
MFMC_STAGE_FN void mfmc_wheel_state_of(const mfmc_geometry *g, const mfmc_params *p,
                                       int model, double mirror, const mfmc_wheel_input *in,
                                       const mfmc_camber_known *k, mfmc_wheel_state *w);
/* thesis.c: the steady level's contact at a known load fz >= 0 (the inverse of 4.3 |
 * 6.11, then 4.1-4.2 | 6.2-6.9 at that deflection), with the vertical stiffness *cz and
 * the rolling radius *re (4.7 | 6.13-6.17). */
MFMC_STAGE_FN void mfmc_steady_contact(const mfmc_geometry *g, const mfmc_params *p,
                                       int improved, double gamma, double fz,
                                       mfmc_contact *c, double *cz, double *re);
/* mfmc_wheel_state_of for the tyre and setup s of a call (k as there). */
void mfmc_wheel_geometry(const mfmc_tyre *t, const mfmc_setup *s, const mfmc_wheel_input *in,
                         const mfmc_camber_known *k, mfmc_wheel_state *w);
/* mfmc_eval_wheel of a point the caller has checked (finite, pressure >= 0, |gamma| <=
 * MFMC_GAMMA_MAX) for the setup s of mfmc_eval_resolve, without checking and resolving
 * again (the road routine's call): the same result bit for bit with k NULL, to rounding
 * with the camber's sine, cosine and lowest point k the caller knows. */
int mfmc_eval_wheel_checked(mfmc_tyre *t, const mfmc_setup *s, const mfmc_wheel_input *in,
                            const mfmc_camber_known *k, mfmc_result *out);

/* The members of a thesis-pipeline point known before its Magic Formula: the inputs as
 * given, the contact c, the vertical stiffness cz, the rolling radius re, the spin (the
 * host's, or (A.8, A.10) at this kappa) and, until the Magic Formula says what it used,
 * the inputs as the used ones (pressure 0: the file's INFLPRES). */
static inline void mfmc_point_begin(const mfmc_params *p, double fz, double kappa,
                                    double alpha, double gamma, double phit, double vx,
                                    double pressure, double omega, int has_omega,
                                    const mfmc_contact *c, double cz, double re,
                                    mfmc_result *r)
{
    r->fz = fz;
    r->kappa = kappa;
    r->alpha = alpha;
    r->gamma = gamma;
    r->phit = phit;
    r->vx = vx;
    r->re = re;
    r->rho = c->rho;
    r->rl = c->rl;
    r->cz = cz;
    r->reo = c->reo;
    r->ua = c->ua;
    r->va = c->va;
    r->ya = c->ya;
    r->h = c->h;
    r->omega = has_omega ? omega : vx * (1.0 + kappa) / re;
    r->fz_used = fz;
    r->kappa_used = kappa;
    r->alpha_used = alpha;
    r->gamma_used = gamma;
    r->pressure_used = pressure != 0.0 ? pressure : p->INFLPRES;
}

/* A thesis-pipeline point at lift-off (fz <= 0), after mfmc_point_begin: no force, the
 * flag, the pressure used, sigma_kappa (the motorcycle form's constant, else 0) and the
 * (zero) C-axis wrench with the model's transfer radius (R0 improved, Rl legacy). */
static inline void mfmc_thesis_liftoff(int improved, double r0, double sigmax,
                                       const mfmc_contact *c, mfmc_result *r)
{
    r->flags |= MFMC_FLAG_LIFTOFF;
    r->pressure = r->pressure_used;
    r->sigmax = sigmax;
    mfmc_result_w_to_c(r, c->sin_gamma, c->cos_gamma, improved ? r0 : c->rl);
}

/* The moments of a thesis-pipeline point once its Magic Formula has run: improved, the
 * rolling resistance my and the MF aligning moment mz are T-axis moments (6.20-6.21),
 * rotated to W (6.22-6.23) and transferred to C with R0 (6.24); legacy, they are W-axis
 * moments, their T-axis form by the inverse rotation (as mfmc_axes_w_to_t_moments), the
 * transfer with Rl.  fr: the rolling-resistance coefficient. */
static inline void mfmc_thesis_moments(int improved, double r0, double my, double mz,
                                       double fr, const mfmc_contact *c, mfmc_result *r)
{
    double radius;
    if (improved) {
        r->myt = my;
        r->mzt = mz;
        mfmc_rotate_t_to_w(r->myt, r->mzt, c->sin_gamma, c->cos_gamma, &r->my,
                           &r->mz);                                      /* (6.22-6.23) */
        radius = r0;                                                     /* (6.24) */
    } else {
        r->my = my;
        r->mz = mz;
        mfmc_rotate_t_to_w(r->my, r->mz, -c->sin_gamma, c->cos_gamma, &r->myt, &r->mzt);
        radius = c->rl; /* legacy transfer with the loaded radius */
    }
    r->fr = fr;
    mfmc_result_w_to_c(r, c->sin_gamma, c->cos_gamma, radius);
}

/* The MF 5.2/6.x outputs a thesis-pipeline point takes from the family's result m
 * (mfmc_mf6_eval): forces, Mx, the MF outputs and what the equations used; Mz, My and the
 * flags are the caller's to place. */
static inline void mfmc_mf6_take(mfmc_result *r, const mfmc_result *m)
{
    r->fx = m->fx;
    r->fy = m->fy;
    r->mx = m->mx;
    r->t = m->t;
    r->mzr = m->mzr;
    r->mux = m->mux;
    r->muy = m->muy;
    r->kxk = m->kxk;
    r->kya = m->kya;
    r->sigmax = m->sigmax;
    r->sigmay = m->sigmay;
    r->cx = m->cx;
    r->cy = m->cy;
    r->two_a = m->two_a;
    r->two_b = m->two_b;
    r->pressure = m->pressure;
    r->fz_used = m->fz_used;
    r->kappa_used = m->kappa_used;
    r->alpha_used = m->alpha_used;
    r->gamma_used = m->gamma_used;
    r->pressure_used = m->pressure_used;
}

/* ---- mf6_wheel.c: the MF 5.2 / 6.x family at a known contact ----------------------------- */

/* The MF-Swift step of (6.10) for an MF 5.2/6.x tyre at the wheel level: Fx and Fy of one
 * forces-only pass at mi (the load without the factors, the steady-state slips), then the
 * factor applied to mi->fz and *cz.  Returns MFMC_FLAG_SANITISED when that pass replaced a
 * non-finite force by 0, else 0. */
MFMC_MF6_FN int mfmc_mf6_swift_step(const mfmc_mf6_const *c, const mfmc_params *p, int family,
                                    mfmc_mf_input *mi, double *cz);

/* One point of an MF 5.2/6.x tyre in the legacy frame at load mi->fz and contact ct (cz the
 * vertical stiffness, re the rolling radius): mfmc_mf6_eval, MF-Tyre's W-axis rolling
 * resistance and aligning moment, their T-axis form, the transfer to C with Rl.  Writes
 * every member of *r (flags: those of this point only; model: legacy); returns the status
 * of mfmc_mf6_eval (an error: *r is not a result). */
MFMC_MF6_FN int mfmc_mf6_legacy_point(const mfmc_mf6_const *c, const mfmc_params *p,
                                      int family, const mfmc_mf_input *mi,
                                      const mfmc_contact *ct, double cz, double re,
                                      mfmc_result *r);
/* Their x86-64-v3 builds (mf6_scalar_v3.c, as mf6.h's _v3 entries). */
int mfmc_mf6_swift_step_v3(const mfmc_mf6_const *c, const mfmc_params *p, int family,
                           mfmc_mf_input *mi, double *cz);
int mfmc_mf6_legacy_point_v3(const mfmc_mf6_const *c, const mfmc_params *p, int family,
                             const mfmc_mf_input *mi, const mfmc_contact *ct, double cz,
                             double re, mfmc_result *r);

/* ---- rolling_resistance.c ------------------------------------------------------------------ */

/* Legacy (A.22, 4.11): Myw = -Fzw Rl fr with fr = QSY1 (times LMY). */
MFMC_STAGE_FN double mfmc_rr_legacy(const mfmc_params *p, double fz, double rl, double *fr);
/* Improved (6.27-6.28): Mrr = -Fzw R0 lambda_my (qsy1 + qsy5 gamma^2 +
 * qsy6 (Fzw/Fz0) gamma^2), the moment about yt. */
MFMC_STAGE_FN double mfmc_rr_improved(const mfmc_params *p, double fz, double gamma,
                                      double *fr);

/* ---- mc_point.c: the motorcycle form in the thesis pipeline ------------------------------ */

/* Compiled as the motorcycle form is (mf_mc.h, MFMC_MC_FN): in libmfmc, again as
 * x86-64-v3 code (mc_scalar_v3.c, the _v3 entries) and inlined into the batch kernel
 * (mc_batch.c), so that a batch lane gives the scalar call's doubles. */

/* One point of a FITTYP 97 tyre in the legacy or improved model (improved) with a known
 * load fz >= 0: mfmc_point_begin, lift-off, the input limits (checks: the use mode's
 * hundreds digit is 1), the form, the rolling resistance (A.22 | 6.27-6.28, reversed with
 * the continuous sign of Vx) and the moments and transfer (mfmc_thesis_moments).  c, cz,
 * re: the contact, vertical stiffness and rolling radius; r0 the tyre's R0.  *r must be
 * cleared; writes its doubles and ORs its flags (model: the caller's). */
MFMC_MC_FN void mfmc_mc_thesis_point(const mfmc_mc_const *mc, const mfmc_params *p,
                                     double r0, int improved, int checks, double fz,
                                     double kappa, double alpha, double gamma, double vx,
                                     double phit, double pressure, double omega,
                                     int has_omega, const mfmc_contact *c, double cz,
                                     double re, mfmc_result *r);
/* The steady level of a FITTYP 97 tyre after its checks, inputs mirrored for the tyre's
 * side: the load floored at 0, mfmc_steady_contact, mfmc_mc_thesis_point into *r (cleared
 * here; model set); before the mirroring of the result and the sanitiser. */
MFMC_MC_FN void mfmc_mc_steady_point(const mfmc_mc_const *mc, const mfmc_params *p,
                                     const mfmc_geometry *g, int improved, int checks,
                                     double fz, double kappa, double alpha, double gamma,
                                     double vx, double phit, double pressure, double omega,
                                     int has_omega, mfmc_result *r);
/* Their x86-64-v3 builds (mc_scalar_v3.c; mfmc_mc_v3_available). */
void mfmc_mc_thesis_point_v3(const mfmc_mc_const *mc, const mfmc_params *p, double r0,
                             int improved, int checks, double fz, double kappa, double alpha,
                             double gamma, double vx, double phit, double pressure,
                             double omega, int has_omega, const mfmc_contact *c, double cz,
                             double re, mfmc_result *r);
void mfmc_mc_steady_point_v3(const mfmc_mc_const *mc, const mfmc_params *p,
                             const mfmc_geometry *g, int improved, int checks, double fz,
                             double kappa, double alpha, double gamma, double vx, double phit,
                             double pressure, double omega, int has_omega, mfmc_result *r);

/* ---- mc_batch.c: the vectorised batch of the motorcycle form --------------------------- */

/* A block's wheel-level inputs, as mfmc_wheel_input (not mirrored; steady-state slips). */
typedef struct mfmc_mc_wheel_block_in {
    double h[MFMC_MF6_BLOCK], dhdt[MFMC_MF6_BLOCK], gamma[MFMC_MF6_BLOCK];
    double vx[MFMC_MF6_BLOCK], vy[MFMC_MF6_BLOCK], omega[MFMC_MF6_BLOCK];
    double phit[MFMC_MF6_BLOCK], pressure[MFMC_MF6_BLOCK];
} mfmc_mc_wheel_block_in;

/* Whether this build and the processor (cpu_level = mfmc_cpu_level()) have the kernels
 * (x86-64-v3: AVX2; x86-64-v4: AVX-512). */
int mfmc_mc_block_available(int cpu_level);

/* A block of MFMC_MF6_BLOCK points of a FITTYP 97 tyre (form constants mc, parameters p,
 * geometry g) in the legacy or improved model, checks and mirror as mfmc_mc_thesis_point
 * and mfmc_setup: every lane as mfmc_eval_steady / mfmc_eval_wheel (steady-state slips,
 * no MF-Swift step), the same doubles and flags.  o->status: MFMC_OK, or MFMC_EDOMAIN for
 * a point that fails the calls' point checks (mfmc_steady_input_ok, mfmc_wheel_input_ok;
 * its values are harmless and not to be used); o->sanitised marks a lane the sanitiser
 * touched.  Both are for the scalar call to evaluate, which says why. */
void mfmc_mc_steady_block(int cpu_level, const mfmc_mc_const *mc, const mfmc_params *p,
                          const mfmc_geometry *g, int improved, int checks, double mirror,
                          const mfmc_mf6_block_in *in, mfmc_mf6_block_out *o);
void mfmc_mc_wheel_block(int cpu_level, const mfmc_mc_const *mc, const mfmc_params *p,
                         const mfmc_geometry *g, int improved, int checks, double mirror,
                         const mfmc_mc_wheel_block_in *in, mfmc_mf6_block_out *o);

#endif /* MFMC_STAGES_H */
