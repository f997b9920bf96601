/*
 * evaluate.c -- the two public evaluation levels, running the pipeline stages in order:
 *
 *   wheel state:  contact (4.1-4.2 | 6.2-6.9) -> vertical load (4.3 | 6.10-6.12)
 *                 -> effective rolling radius (4.7 | 6.13-6.17) -> slips (A.8-A.12, or
 *                 A.23-A.26 transient) -> the steady-state point below
 *   steady state: deflection from Fz (inverse of 4.3 | 6.11) -> contact geometry
 *                 -> Magic Formula (motorcycle form or MF 5.2/6.x) -> rolling resistance
 *                 (A.22 in W | 6.27-6.28 in T) -> W -> C transfer with Rl | R0
 *                 (C.28-C.33, 6.20-6.24)
 *
 * The standard model (MF 5.2/6.x files only) is the MF-Tyre road contact as MFeval
 * evaluates it: W-axis results of mf6.c, transferred to C with its loaded radius.
 */
#include <math.h>
#include <string.h>

#include "result.h"
#include "stages.h"

/* The model a call uses: the option, else the file's MC_MODEL, else the family's default
 * (motorcycle form: improved; MF 5.2/6.x: legacy when the file's USE_MODE hundreds digit
 * is 2, TNO's "smooth road contact, circular cross section, motorcycles", else standard). */
int mfmc_eval_resolve(mfmc_tyre *t, const mfmc_options *opt, mfmc_setup *s)
{
    int model = opt ? opt->model : 0;
    int use_mode = opt ? opt->use_mode : 0;
    int side = opt ? opt->side : 0;

    if (model < MFMC_MODEL_DEFAULT || model > MFMC_MODEL_STANDARD)
        return mfmc_fail(t, opt, MFMC_EINVAL, "options.model %d is not an mfmc_model", model);
    if (use_mode == 0)
        use_mode = 111;
    if (!mfmc_mf6_use_mode_valid(use_mode))
        return mfmc_fail(t, opt, MFMC_EINVAL,
                         "options.use_mode %d: expected three digits, each 1 or 2 "
                         "(111 ... 222)", use_mode);
    if (side < -1 || side > 1)
        return mfmc_fail(t, opt, MFMC_EINVAL, "options.side %d: expected 0, +1 (left) or -1 "
                         "(right)", side);
    if (model == MFMC_MODEL_DEFAULT)
        model = t->p.model;
    if (model == MFMC_MODEL_DEFAULT)
        model = t->default_model; /* from the family and USE_MODE, see tyre.c */
    if (model == MFMC_MODEL_STANDARD && t->family == MFMC_FAMILY_MC)
        return mfmc_fail(t, opt, MFMC_EUNSUPPORTED, "the standard model needs an MF 5.2/6.x "
                         "property set (FITTYP 6, 21, 61, 62); this one is FITTYP 97");
    if (model == MFMC_MODEL_IMPROVED && !(t->g.a > 0.0 && t->g.b > 0.0))
        return mfmc_fail(t, opt, MFMC_EPARAM, "the improved model needs the contour ellipse: "
                         "MC_CONTOUR_A and MC_CONTOUR_B are %g and %g in this property set",
                         t->p.MC_CONTOUR_A, t->p.MC_CONTOUR_B);
    s->model = model;
    s->use_mode = use_mode;
    s->mirror = (side != 0 && side != t->p.tyreside) ? -1.0 : 1.0;
    s->opt = opt;
    return MFMC_OK;
}

/* The MF 5.2/6.x input of one point. */
static void mf6_input(const mfmc_setup *s, double fz, double kappa, double alpha,
                      double gamma, double vx, double phit, double pressure, double omega,
                      int has_omega, mfmc_mf_input *in)
{
    memset(in, 0, sizeof *in);
    in->fz = fz;
    in->kappa = kappa;
    in->alpha = alpha;
    in->gamma = gamma;
    in->vx = vx;
    in->phit = phit;
    in->pressure = pressure;
    in->omega = omega;
    in->has_omega = has_omega;
    in->use_mode = s->use_mode;
}

/* The motorcycle form's input limits of a call (mfmc_mc_input_limits): the .tir ranges
 * when the use mode's hundreds digit is 1, and the safety limits; returns the flags. */
static int mc_limits(const mfmc_tyre *t, const mfmc_setup *s, double *fz, double *kappa,
                     double *alpha, double *gamma)
{
    return mfmc_mc_input_limits(&t->mc, &t->p, s->use_mode / 100 == 1, fz, kappa, alpha,
                                gamma);
}

/* The MF 5.2/6.x Magic Formula of one thesis-pipeline point: fills the W forces fx, fy,
 * mx, the MF aligning moment (into *mz_mf) and rolling resistance (into *my_mf), plus the
 * MF outputs (t, mu, stiffnesses, relaxation lengths). */
static int magic_formula(mfmc_tyre *t, const mfmc_setup *s, double fz, double kappa,
                         double alpha, double gamma, double vx, double phit,
                         double pressure, double omega, int has_omega, mfmc_result *r,
                         double *mz_mf, double *my_mf)
{
    mfmc_mf_input in;
    mfmc_result m;
    int st;
    mf6_input(s, fz, kappa, alpha, gamma, vx, phit, pressure, omega, has_omega, &in);
    /* m is not cleared: a successful mfmc_mf6_eval writes the 30 MFeval columns and the
     * flags, and only those are read below */
    st = (t->mf6_v3 ? mfmc_mf6_eval_v3 : mfmc_mf6_eval)(&t->mf6, &t->p, t->family, &in, &m);
    if (st != MFMC_OK && st != MFMC_WARNING)
        return mfmc_fail(t, s->opt, st, "MF %d evaluation failed", t->family);
    mfmc_mf6_take(r, &m);
    *mz_mf = m.mz;
    *my_mf = m.my;
    r->flags |= m.flags;
    return st;
}

/*
 * One point of the legacy or improved model with a known load fz >= 0: the Magic Formula,
 * the rolling resistance and the transfer to C.  c holds the contact geometry for (gamma,
 * rho), cz the vertical tangent stiffness, re the rolling radius.  The motorcycle form
 * runs mc_point.c (shared with the batch kernel), the MF 5.2/6.x family in the legacy
 * model mf6_wheel.c (idem); the MF 5.2/6.x family in the improved model is done here.
 */
static int thesis_point(mfmc_tyre *t, const mfmc_setup *s, double fz, double kappa,
                        double alpha, double gamma, double vx, double phit, double pressure,
                        double omega, int has_omega, const mfmc_contact *c, double cz,
                        double re, mfmc_result *r)
{
    int improved = s->model == MFMC_MODEL_IMPROVED;
    double mz_mf = 0.0, my_mf = 0.0;
    int st = MFMC_OK;

    if (t->family == MFMC_FAMILY_MC) {
        (t->mc_v3 ? mfmc_mc_thesis_point_v3 : mfmc_mc_thesis_point)(
            &t->mc, &t->p, t->g.r0, improved, s->use_mode / 100 == 1, fz, kappa, alpha,
            gamma, vx, phit, pressure, omega, has_omega, c, cz, re, r);
        r->model = s->model;
        return MFMC_OK;
    }
    if (!improved) {
        /* the MF 5.2/6.x family in the legacy frame (mf6_wheel.c, shared with the batch) */
        const int prior = r->flags;
        mfmc_mf_input mi;
        mf6_input(s, fz, kappa, alpha, gamma, vx, phit, pressure, omega, has_omega, &mi);
        st = (t->mf6_v3 ? mfmc_mf6_legacy_point_v3 : mfmc_mf6_legacy_point)(
            &t->mf6, &t->p, t->family, &mi, c, cz, re, r);
        if (st != MFMC_OK && st != MFMC_WARNING)
            return mfmc_fail(t, s->opt, st, "MF %d evaluation failed", t->family);
        r->model = s->model;
        r->flags |= prior;
        return st;
    }
    mfmc_point_begin(&t->p, fz, kappa, alpha, gamma, phit, vx, pressure, omega, has_omega, c,
                     cz, re, r);
    r->model = s->model;
    if (fz <= 0.0) {
        mfmc_thesis_liftoff(improved, t->g.r0, 0.0, c, r);
        return MFMC_OK;
    }
    st = magic_formula(t, s, fz, kappa, alpha, gamma, vx, phit, pressure, omega, has_omega,
                       r, &mz_mf, &my_mf);
    if (st != MFMC_OK && st != MFMC_WARNING)
        return st;
    /* the MF 6.x form (MY-2) contains (6.27-6.28): the rolling resistance about yt, the MF
     * aligning moment about zt (6.20-6.21) */
    mfmc_thesis_moments(improved, t->g.r0, my_mf, mz_mf, -my_mf / (fz * t->g.r0), c, r);
    return st;
}

/* The checks shared by both levels, then the setup of the call. */
static int begin(mfmc_tyre *t, const mfmc_options *opt, const char *name, int have_io,
                 int finite, double pressure, double gamma, mfmc_setup *s)
{
    if (!have_io)
        return mfmc_fail(t, opt, MFMC_EINVAL, "%s: NULL input or output", name);
    if (!finite)
        return mfmc_fail(t, opt, MFMC_EDOMAIN, "%s: an input is NaN or Inf", name);
    if (pressure < 0.0)
        return mfmc_fail(t, opt, MFMC_EDOMAIN, "%s: pressure %g Pa is negative", name,
                         pressure);
    if (fabs(gamma) > MFMC_GAMMA_MAX)
        return mfmc_fail(t, opt, MFMC_EDOMAIN, "%s: camber %g rad is beyond +-89.5 degrees",
                         name, gamma);
    return mfmc_eval_resolve(t, opt, s);
}

/* The end of a successful evaluation written into out itself: the mirroring, the last
 * line of defence over the doubles from index tested on (those before it were tested by
 * the stage that computed them), and the status: MFMC_WARNING exactly when a flag of
 * MFMC_FLAG_WARNING_MASK is set.  Nothing is written into the handle (threads share it);
 * the causes are the flags, which mfmc_result_describe puts in words. */
static int finish_in_place(const mfmc_setup *s, mfmc_result *out, size_t tested)
{
    if (s->mirror != 1.0) /* x * 1 is x, bit for bit; x * -1 is finite when x is */
        mfmc_result_mirror(out, s->mirror);
    if (mfmc_result_sanitise_stored(out, tested, MFMC_RESULT_NDOUBLES))
        out->flags |= MFMC_FLAG_SANITISED;
    return mfmc_result_status(out->flags);
}

/* The end of an evaluation into tmp: out is written only when it succeeded, and a
 * successful call writes nothing into the handle, so threads may share it. */
static int finish(const mfmc_setup *s, int st, mfmc_result *tmp, mfmc_result *out)
{
    if (st != MFMC_OK && st != MFMC_WARNING)
        return st;
    *out = *tmp;
    return finish_in_place(s, out, 0);
}

int mfmc_eval_steady(mfmc_tyre *t, const mfmc_options *opt, const mfmc_steady_input *in,
                     mfmc_result *out)
{
    mfmc_setup s;
    mfmc_result r;
    double gamma, alpha, phit;
    int st;

    if (!t)
        return MFMC_EINVAL;
    st = begin(t, opt, "mfmc_eval_steady", in && out, in && mfmc_steady_finite(in),
               in ? in->pressure : 0.0, in ? in->gamma : 0.0, &s);
    if (st != MFMC_OK)
        return st;
    alpha = in->alpha * s.mirror;
    gamma = in->gamma * s.mirror;
    phit = in->phit * s.mirror;

    if (s.model == MFMC_MODEL_STANDARD) {
        mfmc_mf_input mi;
        mf6_input(&s, in->fz, in->kappa, alpha, gamma, in->vx, phit, in->pressure,
                  in->omega, in->has_omega, &mi);
        st = mfmc_mf6_check(t->family, &mi);
        if (st != MFMC_OK)
            return mfmc_fail(t, s.opt, st, "MF %d evaluation failed", t->family);
        /* A checked point cannot fail (OK or WARNING), so the result is written into out
         * itself (mfmc_standard_steady writes every member), and its MFeval columns have had
         * their last line of defence in mfmc_mf6_eval_point already. */
        /* (OK or WARNING, whose cause is in the flags) */
        (void)(t->mf6_v3 ? mfmc_standard_steady_v3 : mfmc_standard_steady)(&t->mf6, &t->p,
                                                                     t->family, &mi, out);
        return finish_in_place(&s, out, MFMC_RESULT_MFEVAL_COLUMNS);
    }
    if (t->family == MFMC_FAMILY_MC) {
        /* the motorcycle form cannot fail once the point is checked: into out itself
         * (mc_point.c, shared with the batch kernel, clears it first) */
        (t->mc_v3 ? mfmc_mc_steady_point_v3 : mfmc_mc_steady_point)(
            &t->mc, &t->p, &t->g, s.model == MFMC_MODEL_IMPROVED, s.use_mode / 100 == 1,
            in->fz, in->kappa, alpha, gamma, in->vx, phit, in->pressure, in->omega,
            in->has_omega, out);
        return finish_in_place(&s, out, 0);
    } else {
        double fz = in->fz > 0.0 ? in->fz : 0.0;
        double cz, re;
        mfmc_contact c;
        memset(&r, 0, sizeof r);
        mfmc_steady_contact(&t->g, &t->p, s.model == MFMC_MODEL_IMPROVED, gamma, fz, &c, &cz,
                            &re);
        st = thesis_point(t, &s, fz, in->kappa, alpha, gamma, in->vx, phit, in->pressure,
                          in->omega, in->has_omega, &c, cz, re, &r);
    }
    return finish(&s, st, &r, out);
}

/* Relaxation lengths at (fz, gamma): they do not depend on the slips in either family,
 * so they are those of the Magic Formula at zero slip, computed without the rest of it:
 * RX-3 / RX-4 (MF 5.2/6.x, mfmc_mf6_relaxation) or sigma_alpha = Ky (c1 + c2 V + c3 V^2),
 * sigma_kappa (motorcycle form, mfmc_mc_relaxation); the same doubles as a full pass. */
static void relaxation_lengths(mfmc_tyre *t, const mfmc_setup *s, double fz, double gamma,
                               double vx, double pressure, double *sk, double *sa)
{
    double sx = 0.0, sy = 0.0;
    if (fz > 0.0) {
        if (t->family == MFMC_FAMILY_MC) {
            double k = 0.0, a = 0.0; /* (the slips do not enter) */
            (void)mc_limits(t, s, &fz, &k, &a, &gamma); /* flagged by the point itself */
            mfmc_mc_relaxation(&t->mc, fz, gamma, vx, &sx, &sy);
        } else {
            mfmc_mf_input in;
            int cst;
            mf6_input(s, fz, 0.0, 0.0, gamma, vx, 0.0, pressure, 0.0, 0, &in);
            cst = mfmc_mf6_check(t->family, &in);
            /* (a point the check refuses fails in the point's own evaluation, which says
             * so; nothing is written into the handle here, on a path that may succeed) */
            if (cst == MFMC_OK)
                (void)(t->mf6_v3 ? mfmc_mf6_relaxation_v3 : mfmc_mf6_relaxation)(
                    &t->mf6, &t->p, t->family, &in, &sx, &sy);
        }
    }
    /* a floor keeps A.23-A.24 well posed at lift-off and for stiff property sets */
    *sk = sx > 1e-4 ? sx : 1e-4;
    *sa = sy > 1e-4 ? sy : 1e-4;
}

void mfmc_wheel_geometry(const mfmc_tyre *t, const mfmc_setup *s, const mfmc_wheel_input *in,
                         const mfmc_camber_known *k, mfmc_wheel_state *w)
{
    mfmc_wheel_state_of(s->model == MFMC_MODEL_STANDARD ? &t->g_std : &t->g, &t->p, s->model,
                        s->mirror, in, k, w);
}

/* (6.10) for the motorcycle form: Fx and Fy from one pass at the load without the factors
 * (a single fixed-point step), at the steady-state slips of this motion: the form's
 * Gxa Fx0, Gyk Fy0 (mfmc_mc_forces_only), as the full pass gives them; applied to *fz and
 * *cz. */
static void mc_swift_step(const mfmc_tyre *t, const mfmc_setup *s, const mfmc_wheel_state *w,
                          double omega, double *fz, double *cz)
{
    double fx = 0.0, fyv = 0.0, f;
    if (t->p.Q_FCX != 0.0 || t->p.Q_FCY != 0.0) {
        double fl = *fz, kl = w->sl.kappa, al = w->sl.alpha, gl = w->gamma;
        (void)mc_limits(t, s, &fl, &kl, &al, &gl); /* the point's own flags */
        (t->mc_v3 ? mfmc_mc_forces_only_v3 : mfmc_mc_forces_only)(&t->mc, fl, kl, al, gl,
                                                                   &fx, &fyv);
    }
    f = mfmc_vertical_swift_factor(&t->p, omega, fx, fyv);
    *fz *= f;
    *cz *= f;
}

/* mfmc_wheel_geometry, then the MF-Swift step of (6.10) applied to w->fz and w->cz (when it
 * applies; its pass's flags in w->flags): what mfmc_eval_wheel has before its point. */
static void wheel_prepare(const mfmc_tyre *t, const mfmc_setup *s, const mfmc_wheel_input *in,
                          const mfmc_camber_known *k, mfmc_wheel_state *w)
{
    mfmc_wheel_geometry(t, s, in, k, w);
    if (w->swift && t->family != MFMC_FAMILY_MC) {
        /* (6.10): the MF-Swift factors from one forces-only pass (mf6_wheel.c) */
        mfmc_mf_input mi;
        mf6_input(s, w->fz, w->sl.kappa, w->sl.alpha, w->gamma, in->vx, w->phit,
                  in->pressure, in->omega, 2, &mi);
        w->flags = (t->mf6_v3 ? mfmc_mf6_swift_step_v3 : mfmc_mf6_swift_step)(
            &t->mf6, &t->p, t->family, &mi, &w->cz);
        w->fz = mi.fz;
    } else if (w->swift) {
        mc_swift_step(t, s, w, in->omega, &w->fz, &w->cz);
    }
}

/* The wheel-state point after its checks: setup *sp0, the state *w of wheel_prepare (its
 * contact used in place).  Inlined into both entries, so that mfmc_eval_wheel runs the code
 * it ran before this was shared. */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline int wheel_point(mfmc_tyre *t, const mfmc_setup *sp0, const mfmc_wheel_input *in,
                              const mfmc_wheel_state *w, mfmc_result *out)
{
    const mfmc_setup s = *sp0;
    mfmc_result r;
    mfmc_slip sl;
    int st;

    memset(&r, 0, sizeof r);
    r.flags |= w->flags;
    sl = w->sl;
    if (in->transient) {
        double sk, sa;
        relaxation_lengths(t, &s, w->fz, w->gamma, in->vx, in->pressure, &sk, &sa);
        mfmc_slip_transient(in->vx, w->vy, in->omega, w->re, w->vlow, in->u,
                            in->v * s.mirror, sk, sa, &sl);
    }
    {
        mfmc_setup sp = s;
        if (s.model == MFMC_MODEL_STANDARD)
            sp.model = MFMC_MODEL_LEGACY; /* W-axis rolling resistance, Rl transfer */
        /* has_omega = 2: the host's spin is a measurement, used even when exactly 0 (the
         * batch kernel, mc_batch.c, runs the same steps for the motorcycle form) */
        st = thesis_point(t, &sp, w->fz, sl.kappa, sl.alpha, w->gamma, in->vx, w->phit,
                          in->pressure, in->omega, 2, &w->c, w->cz, w->re, &r);
        r.model = s.model;
    }
    r.du_dt = sl.du_dt;
    r.dv_dt = sl.dv_dt * s.mirror;
    return finish(&s, st, &r, out);
}

int mfmc_eval_wheel(mfmc_tyre *t, const mfmc_options *opt, const mfmc_wheel_input *in,
                    mfmc_result *out)
{
    mfmc_setup s;
    mfmc_wheel_state w;
    int st;

    if (!t)
        return MFMC_EINVAL;
    st = begin(t, opt, "mfmc_eval_wheel", in && out, in && mfmc_wheel_finite(in),
               in ? in->pressure : 0.0, in ? in->gamma : 0.0, &s);
    if (st != MFMC_OK)
        return st;
    wheel_prepare(t, &s, in, NULL, &w);
    return wheel_point(t, &s, in, &w, out);
}

int mfmc_eval_wheel_checked(mfmc_tyre *t, const mfmc_setup *s, const mfmc_wheel_input *in,
                            const mfmc_camber_known *k, mfmc_result *out)
{
    mfmc_wheel_state w;
    wheel_prepare(t, s, in, k, &w);
    return wheel_point(t, s, in, &w, out);
}
