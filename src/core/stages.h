/*
 * stages.h -- the pipeline stages of the thesis tyre model (contact, vertical load,
 * rolling radius, slip, rolling resistance), each a pure function of its inputs.
 * Equation numbers refer to Versteden (2005); see thesis-model.md in the specification.
 */
#ifndef MFMC_STAGES_H
#define MFMC_STAGES_H

#include <math.h>

#include "internal.h"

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

/* Whether a steady-state input passes the point checks of mfmc_eval_steady (finite,
 * pressure >= 0, |gamma| <= MFMC_GAMMA_MAX); the failing call names the problem. */
int mfmc_steady_input_ok(const mfmc_steady_input *in);

/* The same for a wheel-state input (mfmc_eval_wheel's point checks). */
int mfmc_wheel_input_ok(const mfmc_wheel_input *in);

/* |gamma| must stay below 90 degrees: the wheel would lie flat on the road. */
#define MFMC_GAMMA_MAX 1.5620696805349486 /* 89.5 degrees */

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

/* Height of the lowest point of the undeformed contour below the wheel centre: h at which
 * rho' = 0.  Legacy: rt + (R0 - rt) cos(gamma) (4.1); improved: -uA sin(gamma) +
 * (R0 - b - vA) cos(gamma) (6.9). */
double mfmc_contact_free_height(const mfmc_geometry *g, int improved, double gamma,
                                mfmc_contact *c);
/* The lowest point A of the contour towards a road plane at camber sin s, cos co: (ua, va)
 * in the contour frame (6.6-6.8; the circle: straight below the crown centre); returns the
 * distance from O to the contour centre along -zc (R0 - b, R0 - rt).  *rc (unless NULL):
 * the cross-section's radius of curvature at A, a^2 b^2 / (a^2 s^2 + b^2 co^2)^(3/2) for
 * the ellipse, rt for the circle.  road_contact.c uses it for the tangent plane of an
 * uneven road and the Jacobian of its iteration. */
double mfmc_contact_lowest_point(const mfmc_geometry *g, int improved, double s, double co,
                                 double *ua, double *va, double *rc);
/* The contact routine for a wheel-centre height h (4.1-4.2, 6.2-6.9). */
void mfmc_contact_from_height(const mfmc_geometry *g, int improved, double gamma, double h,
                              mfmc_contact *c);
/* The same geometry for a given deflection rho >= 0 (the steady level's inverse). */
void mfmc_contact_from_deflection(const mfmc_geometry *g, int improved, double gamma,
                                  double rho, mfmc_contact *c);

/* ---- vertical.c: vertical load --------------------------------------------------------- */

/* Elastic vertical load for deflection rho >= 0: legacy Cz rho (4.3); improved
 * (1 - qc|gamma|)(qfz1 rho/R0 + qfz2 (rho/R0)^2) Fz0 (6.11).  *cz (may be NULL) receives
 * the tangent stiffness dFz/drho. */
double mfmc_vertical_elastic(const mfmc_geometry *g, int improved, double gamma, double rho,
                             double *cz);
/* Inverse of mfmc_vertical_elastic: the deflection that carries fz >= 0. */
double mfmc_vertical_deflection(const mfmc_geometry *g, int improved, double gamma,
                                double fz);
/* Load with damping Kz drho/dt (4.3, [decision] also improved), faded in over the first
 * millimetre of deflection so that the load is continuous at lift-off, and never < 0. */
double mfmc_vertical_load(const mfmc_geometry *g, int improved, double gamma, double rho,
                          double drho_dt, double *cz);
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
double mfmc_rolling_radius(const mfmc_geometry *g, const mfmc_params *p, int improved,
                           double cos_gamma, double rho, double reo);

/* ---- slip.c: slip quantities -------------------------------------------------------------- */

typedef struct mfmc_slip {
    double vsx, vsy; /* slip velocities (A.8-A.9) [m/s] */
    double kappa;    /* longitudinal slip (A.10) */
    double alpha;    /* slip angle (A.11) [rad] */
    double du_dt, dv_dt; /* transient deflection rates (A.23-A.24) [m/s] */
} mfmc_slip;

/* Speed below which the slips are regularised: max(VXLOW, 1e-3) [m/s]. */
double mfmc_slip_vlow(const mfmc_params *p);
/* A continuous sign of vx: vx / max(|vx|, vlow). */
double mfmc_slip_sign(double vx, double vlow);
/* Steady slips (A.8-A.11) from the contact-point velocity and the spin. */
void mfmc_slip_steady(double vx, double vy, double omega, double re, double vlow,
                      mfmc_slip *s);
/* Transient slips (A.23-A.26): kappa', alpha' from the deflections u, v and their rates. */
void mfmc_slip_transient(double vx, double vy, double omega, double re, double vlow,
                         double u, double v, double sigma_kappa, double sigma_alpha,
                         mfmc_slip *s);

/* ---- evaluate.c: the wheel level up to its Magic Formula ------------------------------- */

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
    int flags;              /* mfmc_wheel_prepare: the MF-Swift pass's MFMC_FLAG_* */
} mfmc_wheel_state;

/* The contact, the vertical load, Re and the steady-state slips of a checked wheel-state
 * point for setup s. */
void mfmc_wheel_geometry(const mfmc_tyre *t, const mfmc_setup *s, const mfmc_wheel_input *in,
                         mfmc_wheel_state *w);
/* mfmc_wheel_geometry, then the MF-Swift step of (6.10) applied to w->fz and w->cz (when it
 * applies; its pass's flags in w->flags): what mfmc_eval_wheel has before its point. */
void mfmc_wheel_prepare(const mfmc_tyre *t, const mfmc_setup *s, const mfmc_wheel_input *in,
                        mfmc_wheel_state *w);
/* mfmc_eval_wheel of a point the caller has checked (finite, pressure >= 0, |gamma| <=
 * MFMC_GAMMA_MAX) for the setup s of mfmc_eval_resolve: the same result bit for bit without
 * checking and resolving again (the road routine's call). */
int mfmc_eval_wheel_checked(mfmc_tyre *t, const mfmc_setup *s, const mfmc_wheel_input *in,
                            mfmc_result *out);

/* The public calls with the motorcycle form's forces given (pre, from the batch kernel,
 * mc_batch.c, evaluated at the inputs mfmc_mc_steady_inputs / mfmc_mc_wheel_inputs form;
 * NULL: evaluated in the call, as mfmc_eval_steady / mfmc_eval_wheel do), and at the wheel
 * level the point's mfmc_wheel_prepare state (geo, NULL: formed in the call).  The wheel
 * level's pre is for steady-state slips only; pre is only for a point that passed
 * mfmc_steady_input_ok / mfmc_wheel_input_ok (the call does not test it again). */
typedef struct mfmc_mc_given {
    mfmc_setup setup; /* the call's setup (mfmc_eval_resolve) */
    double q[4];      /* fz, kappa, alpha, gamma after the input limits */
    int flags;        /* the limits' MFMC_FLAG_CLIP_* bits (mfmc_mc_input_limits) */
    mfmc_mc_forces f; /* mfmc_mc_eval at q (and the point's vx) */
} mfmc_mc_given;
int mfmc_eval_steady_given(mfmc_tyre *t, const mfmc_options *opt,
                           const mfmc_steady_input *in, const mfmc_mc_given *pre,
                           mfmc_result *out);
int mfmc_eval_wheel_given(mfmc_tyre *t, const mfmc_options *opt, const mfmc_wheel_input *in,
                          const mfmc_wheel_state *geo, const mfmc_mc_given *pre,
                          mfmc_result *out);
/* The motorcycle form's inputs of a checked point after the input limits (g->q, g->flags),
 * as the two calls above form them for setup s; the wheel level's also its state *w. */
void mfmc_mc_steady_inputs(const mfmc_tyre *t, const mfmc_setup *s,
                           const mfmc_steady_input *in, mfmc_mc_given *g);
void mfmc_mc_wheel_inputs(const mfmc_tyre *t, const mfmc_setup *s, const mfmc_wheel_input *in,
                          mfmc_wheel_state *w, mfmc_mc_given *g);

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
double mfmc_rr_legacy(const mfmc_params *p, double fz, double rl, double *fr);
/* Improved (6.27-6.28): Mrr = -Fzw R0 lambda_my (qsy1 + qsy5 gamma^2 +
 * qsy6 (Fzw/Fz0) gamma^2), the moment about yt. */
double mfmc_rr_improved(const mfmc_params *p, double fz, double gamma, double *fr);

#endif /* MFMC_STAGES_H */
