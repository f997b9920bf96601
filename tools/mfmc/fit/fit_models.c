/*
 * fit_models.c -- the sub-model fits of `mfmc fit` (see fit_models.h).
 */
#include "fit_models.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define PI_ 3.14159265358979323846

/* ---- closed forms --------------------------------------------------------------------- */

void mfmc_fm_contact_point(double a, double b, double gamma, double *ua, double *va)
{
    /* (6.6-6.7): the point of the ellipse u^2/a^2 + v^2/b^2 = 1 whose tangent is parallel
     * to the road when the wheel is cambered by gamma */
    double k = (a / b) * tan(gamma);
    double s = sqrt(1.0 + k * k);
    *ua = -a * k / s;
    *va = -b / s;
}

double mfmc_fm_reo(double r0, double a, double b, double gamma)
{
    double ua, va;
    mfmc_fm_contact_point(a, b, gamma, &ua, &va);
    return r0 - b - va; /* (6.14-6.15) */
}

static int qfz1_of(double cz, double qfz2, double r0, double fz0, double *qfz1)
{
    /* (6.12): Cz = (Fz0/R0) sqrt(qfz1^2 + 4 qfz2) */
    double c = cz * r0 / fz0;
    double disc = c * c - 4.0 * qfz2;
    if (!(disc >= 0.0) || !isfinite(disc))
        return 1;
    *qfz1 = sqrt(disc);
    return 0;
}

int mfmc_fm_fz_improved(double cz, double qfz2, double qc, double r0, double fz0,
                        double rho, double gamma, double *fz)
{
    double qfz1, x;
    if (qfz1_of(cz, qfz2, r0, fz0, &qfz1))
        return 1;
    if (rho <= 0.0) {
        *fz = 0.0;
        return 0;
    }
    x = rho / r0;
    /* (6.11) */
    *fz = (1.0 - qc * fabs(gamma)) * (qfz1 * x + qfz2 * x * x) * fz0;
    return 0;
}

int mfmc_fm_rho_improved(double cz, double qfz2, double qc, double r0, double fz0,
                         double fz, double gamma, double *rho)
{
    double qfz1, k, y, x;
    if (qfz1_of(cz, qfz2, r0, fz0, &qfz1))
        return 1;
    k = 1.0 - qc * fabs(gamma);
    if (!(k > 0.0) || !(fz >= 0.0))
        return 1;
    y = fz / (k * fz0); /* qfz2 x^2 + qfz1 x = y, the root that is 0 at y = 0 */
    if (fabs(qfz2) * y < 1e-12 * qfz1 * qfz1) {
        x = y / qfz1;
    } else {
        double d = qfz1 * qfz1 + 4.0 * qfz2 * y;
        if (!(d >= 0.0))
            return 1;
        x = 2.0 * y / (qfz1 + sqrt(d)); /* cancellation-free form of the quadratic root */
    }
    *rho = x * r0;
    return 0;
}

double mfmc_fm_re_improved(double reo, double rho, double rho_fz0, double B, double D,
                           double F, double gamma)
{
    double rd = rho / rho_fz0; /* (6.17) */
    return reo - rho_fz0 * (D * atan(B * rd) + F * rd) * cos(gamma); /* (6.13) */
}

double mfmc_fm_re_legacy(double r0, double rho, double rho_fz0, double B, double D, double F)
{
    double rd = rho / rho_fz0; /* (4.9) */
    return r0 - rho_fz0 * (D * atan(B * rd) + F * rd); /* (4.7) */
}

double mfmc_fm_fr(double qsy1, double qsy5, double qsy6, double fz, double fz0, double gamma)
{
    double g2 = gamma * gamma;
    return qsy1 + qsy5 * g2 + qsy6 * (fz / fz0) * g2; /* (6.28) */
}

/* ---- common checks ------------------------------------------------------------------------ */

static int check_columns(mfmc_fit_report *rep, size_t n, size_t nmin, const char *const *names,
                         const double *const *cols, size_t ncols)
{
    if (n == 0) {
        snprintf(rep->msg, sizeof rep->msg, "%s: no data points", rep->what);
        return 1;
    }
    if (n < nmin) {
        snprintf(rep->msg, sizeof rep->msg,
                 "%s: too few data points (%zu) for %zu parameters; need at least %zu",
                 rep->what, n, rep->npar, nmin);
        return 1;
    }
    for (size_t c = 0; c < ncols; c++) {
        if (!cols[c]) {
            snprintf(rep->msg, sizeof rep->msg, "%s: column %s missing", rep->what, names[c]);
            return 1;
        }
        for (size_t i = 0; i < n; i++)
            if (!isfinite(cols[c][i])) {
                snprintf(rep->msg, sizeof rep->msg,
                         "%s: point %zu: %s is not a finite number", rep->what, i + 1,
                         names[c]);
                return 1;
            }
    }
    return 0;
}

static void report_init(mfmc_fit_report *rep, const char *what, size_t npar,
                        const char *const *keys)
{
    memset(rep, 0, sizeof *rep);
    rep->what = what;
    rep->npar = npar;
    for (size_t j = 0; j < npar; j++)
        rep->key[j] = keys[j];
    rep->e = rep->e_start = rep->e_alt = -1.0;
}

/* 1 if parameter j of the problem is held (lm.h: problem.held, options.hold). */
static int is_held(const mfmc_lm_problem *pr, const mfmc_lm_options *opt, size_t j)
{
    if (pr->held && pr->held[j])
        return 1;
    for (size_t k = 0; opt && opt->hold && pr->names && k < opt->nhold; k++)
        if (pr->names[j] && opt->hold[k] && !strcmp(pr->names[j], opt->hold[k]))
            return 1;
    return 0;
}

/*
 * Runs the solver, fills the report; 0 ok, 2 failed.  cur (NULL for the comparison fits):
 * the property set's values in the problem's units.  A held parameter must start at its
 * value there (a start moved into the fit's range would change it silently), and a
 * fitted parameter that stops on a bound of its range is a failure: the minimum lies
 * outside the range, so the value is not a fit of the data (often data in other units).
 */
static int run_lm(mfmc_fit_report *rep, const mfmc_lm_problem *pr, const mfmc_lm_options *opt,
                  double *x, const double *cur)
{
    int st;
    for (size_t j = 0; j < pr->n; j++) {
        rep->start[j] = x[j];
        if (cur && is_held(pr, opt, j) && x[j] != cur[j]) {
            snprintf(rep->msg, sizeof rep->msg,
                     "%s: cannot hold %s at its value %.6g: outside the range [%.6g, %.6g] "
                     "the fit allows", rep->what, pr->names[j], cur[j],
                     pr->lower ? pr->lower[j] : -(double)INFINITY,
                     pr->upper ? pr->upper[j] : (double)INFINITY);
            return 2;
        }
    }
    st = mfmc_lm_solve(pr, opt, x, &rep->lm);
    for (size_t j = 0; j < pr->n; j++) {
        rep->value[j] = x[j];
        rep->sigma[j] = rep->lm.sigma[j];
        rep->held[j] = is_held(pr, opt, j);
    }
    if (st != MFMC_LM_OK && st != MFMC_LM_WARN_CORRELATED) {
        snprintf(rep->msg, sizeof rep->msg, "%s: %s", rep->what, rep->lm.msg);
        return 2;
    }
    for (size_t j = 0; cur && j < pr->n; j++)
        if (rep->lm.at_bound[j]) {
            const char *nm = pr->names ? pr->names[j] : "a parameter";
            snprintf(rep->msg, sizeof rep->msg,
                     "%s: %s = %.6g stopped at the %s bound of the range the fit allows: "
                     "the data do not fit the model inside it (check the units of the "
                     "data: SI, N, m, rad), or hold it at its .tir value with --fix %s",
                     rep->what, nm, x[j], rep->lm.at_bound[j] < 0 ? "lower" : "upper", nm);
            return 2;
        }
    return 0;
}

/* Loads far below FNOMIN are loads in kN (or daN) read as N; 0 ok, 1 with msg. */
static int check_load_units(mfmc_fit_report *rep, const double *fz, size_t n, double fz0)
{
    double fmax = 0.0;
    for (size_t i = 0; i < n; i++)
        if (fabs(fz[i]) > fmax)
            fmax = fabs(fz[i]);
    if (fmax < 0.02 * fz0) {
        snprintf(rep->msg, sizeof rep->msg,
                 "%s: Fz is at most %g N but FNOMIN is %g N: looks like kN, give N",
                 rep->what, fmax, fz0);
        return 1;
    }
    return 0;
}

/* A length column (Re, rho) far larger than the tyre is in mm; 0 ok, 1 with msg. */
static int check_length_units(mfmc_fit_report *rep, const char *name, const double *v,
                              size_t n, double limit, double r0)
{
    for (size_t i = 0; i < n; i++)
        if (v[i] > limit) {
            snprintf(rep->msg, sizeof rep->msg,
                     "%s: point %zu: %s = %g m exceeds %g m (UNLOADED_RADIUS %g m)%s",
                     rep->what, i + 1, name, v[i], limit, r0,
                     v[i] > 100.0 * r0 ? ": looks like mm, give metres" : "");
            return 1;
        }
    return 0;
}

/* E (6.1) of a model given by a residual function (r = yf - ym) against ym. */
static double e_of(mfmc_lm_resid_fn f, void *ud, const double *x, const double *ym, size_t n)
{
    double num = 0.0, den = 0.0;
    double *r = malloc(n * sizeof *r);
    if (!r)
        return -1.0;
    if (f(ud, x, r) != 0) {
        free(r);
        return -1.0;
    }
    for (size_t i = 0; i < n; i++) {
        num += r[i] * r[i];
        den += ym[i] * ym[i];
    }
    free(r);
    return den > 0.0 ? 100.0 * sqrt(num / den) : -1.0;
}

/* ---- contour (6.2) and circle (4.1) ----------------------------------------------------- */

struct contour_ctx {
    const double *u, *v;
    size_t n;
};

static int res_ellipse(void *ud, const double *x, double *r)
{
    const struct contour_ctx *c = ud;
    double a = x[0], b = x[1];
    for (size_t i = 0; i < c->n; i++) {
        double q = c->u[i] / a, s = 1.0 - q * q;
        r[i] = b * sqrt(s > 0.0 ? s : 0.0) - c->v[i]; /* (6.2) solved for v >= 0 */
    }
    return 0;
}

static int res_circle(void *ud, const double *x, double *r)
{
    const struct contour_ctx *c = ud;
    double rt = x[0], h = x[1];
    for (size_t i = 0; i < c->n; i++) {
        double s = rt * rt - c->u[i] * c->u[i];
        /* (4.1): circle of radius rt whose top (the crown) is at height h */
        r[i] = h - rt + sqrt(s > 0.0 ? s : 0.0) - c->v[i];
    }
    return 0;
}

int mfmc_fit_contour(const double *u, const double *v, size_t n, mfmc_params *p,
                     const mfmc_lm_options *opt, mfmc_fit_report *rep)
{
    static const char *const keys[] = {"MC_CONTOUR_A", "MC_CONTOUR_B"};
    static const char *const cnames[] = {"rt", "crown height"};
    static const char *const colnames[] = {"u", "v"};
    const double *cols[2] = {u, v};
    struct contour_ctx c = {u, v, n};
    double x[2], cur[2], umax = 0.0, vmax = 0.0, lo[2], hi[2], w;
    mfmc_lm_problem pr;
    mfmc_fit_report alt;
    int st;

    report_init(rep, "contour ellipse (6.2)", 2, keys);
    if (!p) {
        snprintf(rep->msg, sizeof rep->msg, "%s: no property set", rep->what);
        return 1;
    }
    if (check_columns(rep, n, 3, colnames, cols, 2))
        return 1;
    w = p->WIDTH;
    if (!(w > 0.0)) {
        snprintf(rep->msg, sizeof rep->msg, "%s: WIDTH must be > 0 (is %g)", rep->what, w);
        return 1;
    }
    for (size_t i = 0; i < n; i++) {
        if (fabs(u[i]) > umax)
            umax = fabs(u[i]);
        if (v[i] > vmax)
            vmax = v[i];
        if (v[i] < 0.0) {
            snprintf(rep->msg, sizeof rep->msg,
                     "%s: point %zu: v = %g m is below the ellipse centre line (v >= 0)",
                     rep->what, i + 1, v[i]);
            return 1;
        }
    }
    if (!(umax > 0.0) || !(vmax > 0.0)) {
        snprintf(rep->msg, sizeof rep->msg,
                 "%s: the points span no width or no height (all u = 0 or all v = 0)",
                 rep->what);
        return 1;
    }
    /* the ellipse must reach every measured u; start from the file's values if sensible */
    lo[0] = umax;
    hi[0] = 20.0 * umax;
    lo[1] = 1e-3 * vmax;
    hi[1] = 20.0 * vmax;
    x[0] = cur[0] = p->MC_CONTOUR_A * w;
    x[1] = cur[1] = p->MC_CONTOUR_B * w;
    if (!(x[0] > lo[0] && x[0] < hi[0]))
        x[0] = 1.05 * umax;
    if (!(x[1] > lo[1] && x[1] < hi[1]))
        x[1] = vmax;
    rep->npoints = n;
    rep->e_start = e_of(res_ellipse, &c, x, v, n);
    /* a, b in m; the .tir keys so that --fix can name them */
    pr = mfmc_lm_problem_bounded(2, n, res_ellipse, &c, lo, hi, keys);
    if ((st = run_lm(rep, &pr, opt, x, cur)) != 0)
        return st;
    rep->e = e_of(res_ellipse, &c, x, v, n);
    /* the .tir keeps a, b as fractions of WIDTH; so do the reported values */
    for (size_t j = 0; j < 2; j++) {
        rep->start[j] /= w;
        rep->value[j] /= w;
        rep->sigma[j] /= w;
    }
    /* the circle the legacy model assumes, fitted as well for comparison */
    {
        double xc[2] = {p->CROSS_SECTION_RADIUS > 0.0 ? p->CROSS_SECTION_RADIUS : 0.5 * w,
                        vmax};
        double clo[2] = {umax, 0.0}, chi[2] = {1e3 * umax, 10.0 * vmax};
        mfmc_lm_problem pc = mfmc_lm_problem_bounded(2, n, res_circle, &c, clo, chi, cnames);
        if (!(xc[0] > clo[0] && xc[0] < chi[0]))
            xc[0] = 1.5 * umax;
        report_init(&alt, "contour circle (4.1)", 2, keys);
        if (run_lm(&alt, &pc, opt, xc, NULL) == 0) {
            rep->alt_what = "circle (4.1)";
            rep->alt_npar = 1;
            rep->alt_key[0] = "CROSS_SECTION_RADIUS";
            rep->alt_value[0] = xc[0];
            rep->e_alt = e_of(res_circle, &c, xc, v, n);
        }
    }
    /* a semi-axis larger than the whole tyre width is no tyre: points in mm read as m */
    for (size_t j = 0; j < 2; j++)
        if (rep->value[j] > 1.0) {
            snprintf(rep->msg, sizeof rep->msg,
                     "%s: contour %s %s = %.6g > 1 (a fraction of WIDTH = %g m): the points "
                     "look like mm, give metres", rep->what, j ? "half-height" : "half-width",
                     keys[j], rep->value[j], w);
            return 2;
        }
    if (rep->value[1] * w >= p->UNLOADED_RADIUS) {
        snprintf(rep->msg, sizeof rep->msg,
                 "%s: the half-height MC_CONTOUR_B * WIDTH = %g m is not smaller than "
                 "UNLOADED_RADIUS = %g m", rep->what, rep->value[1] * w, p->UNLOADED_RADIUS);
        return 2;
    }
    p->MC_CONTOUR_A = rep->value[0];
    p->MC_CONTOUR_B = rep->value[1];
    return 0;
}

/* ---- vertical stiffness (6.11-6.12) ---------------------------------------------------- */

struct stiff_ctx {
    const double *rho, *gamma, *fz;
    size_t n;
    double r0, fz0;
    int no_camber; /* comparison: Q_CAM held at 0 (x has 2 entries) */
};

static int res_stiff(void *ud, const double *x, double *r)
{
    const struct stiff_ctx *c = ud;
    double qc = c->no_camber ? 0.0 : x[2];
    for (size_t i = 0; i < c->n; i++) {
        double f;
        if (mfmc_fm_fz_improved(x[0], x[1], qc, c->r0, c->fz0, c->rho[i], c->gamma[i], &f))
            return 1;
        r[i] = f - c->fz[i];
    }
    return 0;
}

static int check_tyre_basics(mfmc_fit_report *rep, const mfmc_params *p)
{
    if (!p) {
        snprintf(rep->msg, sizeof rep->msg, "%s: no property set", rep->what);
        return 1;
    }
    if (!(p->UNLOADED_RADIUS > 0.0) || !(p->FNOMIN > 0.0)) {
        snprintf(rep->msg, sizeof rep->msg,
                 "%s: the property set needs UNLOADED_RADIUS > 0 and FNOMIN > 0", rep->what);
        return 1;
    }
    return 0;
}

int mfmc_fit_stiffness(const double *rho, const double *gamma, const double *fz, size_t n,
                       mfmc_params *p, const mfmc_lm_options *opt, mfmc_fit_report *rep)
{
    static const char *const keys[] = {"VERTICAL_STIFFNESS", "Q_FZ2", "Q_CAM"};
    static const char *const colnames[] = {"rho", "gamma", "Fz"};
    const double *cols[3] = {rho, gamma, fz};
    struct stiff_ctx c = {rho, gamma, fz, n, 0.0, 0.0, 0};
    double x[3], lo[3] = {1e3, -1e5, 0.0}, hi[3] = {1e8, 1e7, 2.0 / PI_ - 1e-9}, cur[3];
    mfmc_lm_problem pr;
    int st;

    report_init(rep, "vertical stiffness (6.11-6.12)", 3, keys);
    if (check_tyre_basics(rep, p) || check_columns(rep, n, 4, colnames, cols, 3))
        return 1;
    for (size_t i = 0; i < n; i++)
        if (rho[i] <= 0.0 || fz[i] < 0.0 || fabs(gamma[i]) >= 0.5 * PI_) {
            snprintf(rep->msg, sizeof rep->msg,
                     "%s: point %zu: need rho > 0, Fz >= 0, |gamma| < 90 deg "
                     "(rho %g m, gamma %g rad, Fz %g N)", rep->what, i + 1, rho[i], gamma[i],
                     fz[i]);
            return 1;
        }
    c.r0 = p->UNLOADED_RADIUS;
    c.fz0 = p->FNOMIN;
    if (check_load_units(rep, fz, n, c.fz0) ||
        check_length_units(rep, "rho", rho, n, c.r0, c.r0))
        return 1;
    cur[0] = p->VERTICAL_STIFFNESS;
    cur[1] = p->Q_FZ2;
    cur[2] = p->Q_CAM;
    x[0] = p->VERTICAL_STIFFNESS > lo[0] ? p->VERTICAL_STIFFNESS : 1e5;
    x[1] = p->Q_FZ2;
    x[2] = p->Q_CAM;
    for (int j = 0; j < 3; j++)
        x[j] = x[j] < lo[j] ? lo[j] : (x[j] > hi[j] ? hi[j] : x[j]);
    {
        double q1;
        if (qfz1_of(x[0], x[1], c.r0, c.fz0, &q1))
            x[1] = 0.0; /* a start Q_FZ2 incompatible with Cz: start linear */
    }
    rep->npoints = n;
    rep->e_start = e_of(res_stiff, &c, x, fz, n);
    pr = mfmc_lm_problem_bounded(3, n, res_stiff, &c, lo, hi, keys);
    if ((st = run_lm(rep, &pr, opt, x, cur)) != 0)
        return st;
    rep->e = e_of(res_stiff, &c, x, fz, n);
    {
        /* the thesis's comparison: camber dependence neglected */
        struct stiff_ctx c2 = c;
        double x2[2] = {x[0], x[1]};
        mfmc_lm_problem p2 = pr;
        mfmc_fit_report alt;
        c2.no_camber = 1;
        p2.n = 2;
        p2.ud = &c2;
        report_init(&alt, "vertical stiffness without camber", 2, keys);
        if (run_lm(&alt, &p2, opt, x2, NULL) == 0) {
            rep->alt_what = "without camber dependence (Q_CAM = 0)";
            rep->alt_npar = 2;
            rep->alt_key[0] = keys[0];
            rep->alt_key[1] = keys[1];
            rep->alt_value[0] = x2[0];
            rep->alt_value[1] = x2[1];
            rep->e_alt = e_of(res_stiff, &c2, x2, fz, n);
        }
    }
    p->VERTICAL_STIFFNESS = x[0];
    p->Q_FZ2 = x[1];
    p->Q_CAM = x[2];
    return 0;
}

/* ---- effective rolling radius (6.13-6.17; 4.7) ------------------------------------------- */

struct re_ctx {
    const double *fz, *gamma, *re;
    size_t n;
    double *rho;     /* deflection of each point, from (6.11-6.12) */
    double *reo;     /* Reo of each point (6.14) */
    double r0, rho_fz0;
    int legacy;
    double *rho_leg; /* legacy deflection Fz / Cz (4.3) */
};

static int res_re(void *ud, const double *x, double *r)
{
    const struct re_ctx *c = ud;
    for (size_t i = 0; i < c->n; i++) {
        double f = c->legacy
                       ? mfmc_fm_re_legacy(c->r0, c->rho_leg[i], c->rho_fz0, x[0], x[1], x[2])
                       : mfmc_fm_re_improved(c->reo[i], c->rho[i], c->rho_fz0, x[0], x[1],
                                             x[2], c->gamma[i]);
        r[i] = f - c->re[i];
    }
    return 0;
}

int mfmc_fit_rolling_radius(const double *fz, const double *gamma, const double *re,
                            size_t n, mfmc_params *p, const mfmc_lm_options *opt,
                            mfmc_fit_report *rep)
{
    static const char *const keys[] = {"BREFF", "DREFF", "FREFF"};
    static const char *const colnames[] = {"Fz", "gamma", "Re"};
    const double *cols[3] = {fz, gamma, re};
    struct re_ctx c;
    double x[3], lo[3] = {0.0, -10.0, -10.0}, hi[3] = {1e3, 10.0, 10.0}, a, b, cur[3];
    mfmc_lm_problem pr;
    int st;

    report_init(rep, "effective rolling radius (6.13-6.17)", 3, keys);
    if (check_tyre_basics(rep, p) || check_columns(rep, n, 4, colnames, cols, 3))
        return 1;
    if (!(p->VERTICAL_STIFFNESS > 0.0) || !(p->WIDTH > 0.0) || !(p->MC_CONTOUR_A > 0.0) ||
        !(p->MC_CONTOUR_B > 0.0)) {
        snprintf(rep->msg, sizeof rep->msg,
                 "%s: needs VERTICAL_STIFFNESS, WIDTH, MC_CONTOUR_A, MC_CONTOUR_B > 0 in the "
                 "property set (fit the stiffness and the contour first)", rep->what);
        return 1;
    }
    if (check_load_units(rep, fz, n, p->FNOMIN) ||
        check_length_units(rep, "Re", re, n, 1.5 * p->UNLOADED_RADIUS, p->UNLOADED_RADIUS))
        return 1;
    memset(&c, 0, sizeof c);
    c.fz = fz;
    c.gamma = gamma;
    c.re = re;
    c.n = n;
    c.r0 = p->UNLOADED_RADIUS;
    c.rho_fz0 = p->FNOMIN / p->VERTICAL_STIFFNESS; /* (6.16) */
    c.rho = malloc(n * sizeof *c.rho);
    c.reo = malloc(n * sizeof *c.reo);
    c.rho_leg = malloc(n * sizeof *c.rho_leg);
    if (!c.rho || !c.reo || !c.rho_leg) {
        snprintf(rep->msg, sizeof rep->msg, "%s: out of memory", rep->what);
        st = 1;
        goto out;
    }
    a = p->MC_CONTOUR_A * p->WIDTH;
    b = p->MC_CONTOUR_B * p->WIDTH;
    for (size_t i = 0; i < n; i++) {
        if (fz[i] < 0.0 || fabs(gamma[i]) >= 0.5 * PI_ || re[i] <= 0.0 ||
            mfmc_fm_rho_improved(p->VERTICAL_STIFFNESS, p->Q_FZ2, p->Q_CAM, c.r0, p->FNOMIN,
                                 fz[i], gamma[i], &c.rho[i])) {
            snprintf(rep->msg, sizeof rep->msg,
                     "%s: point %zu: need Fz >= 0, |gamma| < 90 deg, Re > 0 and a valid "
                     "stiffness (Fz %g N, gamma %g rad, Re %g m)", rep->what, i + 1, fz[i],
                     gamma[i], re[i]);
            st = 1;
            goto out;
        }
        c.reo[i] = mfmc_fm_reo(c.r0, a, b, gamma[i]);
        c.rho_leg[i] = fz[i] / p->VERTICAL_STIFFNESS; /* (4.3) static */
    }
    x[0] = cur[0] = p->BREFF;
    x[1] = cur[1] = p->DREFF;
    x[2] = cur[2] = p->FREFF;
    for (int j = 0; j < 3; j++)
        x[j] = x[j] < lo[j] ? lo[j] : (x[j] > hi[j] ? hi[j] : x[j]);
    rep->npoints = n;
    rep->e_start = e_of(res_re, &c, x, re, n);
    pr = mfmc_lm_problem_bounded(3, n, res_re, &c, lo, hi, keys);
    if ((st = run_lm(rep, &pr, opt, x, cur)) != 0)
        goto out;
    rep->e = e_of(res_re, &c, x, re, n);
    {
        struct re_ctx c2 = c;
        double x2[3] = {p->BREFF, p->DREFF, p->FREFF};
        mfmc_lm_problem p2 = pr;
        mfmc_fit_report alt;
        for (int j = 0; j < 3; j++)
            x2[j] = x2[j] < lo[j] ? lo[j] : (x2[j] > hi[j] ? hi[j] : x2[j]);
        c2.legacy = 1;
        p2.ud = &c2;
        report_init(&alt, "legacy rolling radius", 3, keys);
        if (run_lm(&alt, &p2, opt, x2, NULL) == 0 || alt.lm.status == MFMC_LM_UNIDENTIFIABLE) {
            rep->alt_what = "legacy (4.7), refitted";
            rep->alt_npar = 3;
            for (int j = 0; j < 3; j++) {
                rep->alt_key[j] = keys[j];
                rep->alt_value[j] = x2[j];
            }
            rep->e_alt = e_of(res_re, &c2, x2, re, n);
        }
    }
    p->BREFF = x[0];
    p->DREFF = x[1];
    p->FREFF = x[2];
out:
    free(c.rho);
    free(c.reo);
    free(c.rho_leg);
    return st;
}

/* ---- rolling resistance (6.26-6.28) -------------------------------------------------------- */

struct rr_ctx {
    const double *gamma, *fz, *fx;
    size_t n;
    double fz0, lmy;
};

/* (6.26-6.27): free rolling, Myc = 0 => Fxw = Mrr / R0 = -lambda_my fr Fzw; x holds
 * QSY1, QSY5, QSY6 (6.28), or for the comparison QSY1 alone (constant fr, A.22) */
static int rr_residuals(const struct rr_ctx *c, const double *x, int constant, double *r)
{
    for (size_t i = 0; i < c->n; i++) {
        double fr = constant ? x[0]
                             : mfmc_fm_fr(x[0], x[1], x[2], c->fz[i], c->fz0, c->gamma[i]);
        r[i] = -c->lmy * fr * c->fz[i] - c->fx[i];
    }
    return 0;
}

static int res_rr(void *ud, const double *x, double *r)
{
    return rr_residuals(ud, x, 0, r);
}

static int res_rr_constant(void *ud, const double *x, double *r)
{
    return rr_residuals(ud, x, 1, r);
}

int mfmc_fit_rolling_resistance(const double *gamma, const double *fz, const double *fx,
                                size_t n, mfmc_params *p, const mfmc_lm_options *opt,
                                mfmc_fit_report *rep)
{
    static const char *const keys[] = {"QSY1", "QSY5", "QSY6"};
    static const char *const colnames[] = {"gamma", "Fz", "Fx"};
    const double *cols[3] = {gamma, fz, fx};
    struct rr_ctx c = {gamma, fz, fx, n, 0.0, 1.0};
    double x[3], lo[3] = {-1.0, -100.0, -100.0}, hi[3] = {1.0, 100.0, 100.0}, cur[3], sfx = 0.0;
    mfmc_lm_problem pr;
    int st;

    report_init(rep, "rolling resistance (6.26-6.28)", 3, keys);
    if (check_tyre_basics(rep, p) || check_columns(rep, n, 4, colnames, cols, 3))
        return 1;
    for (size_t i = 0; i < n; i++)
        if (fz[i] <= 0.0 || fabs(gamma[i]) >= 0.5 * PI_) {
            snprintf(rep->msg, sizeof rep->msg,
                     "%s: point %zu: need Fz > 0 and |gamma| < 90 deg (Fz %g N, gamma %g rad)",
                     rep->what, i + 1, fz[i], gamma[i]);
            return 1;
        }
    c.fz0 = p->FNOMIN;
    c.lmy = p->LMY != 0.0 ? p->LMY : 1.0;
    if (check_load_units(rep, fz, n, c.fz0))
        return 1;
    /* ISO signs (6.26-6.27): the resistance of a wheel rolling forward is Fx < 0.  The
     * thesis writes magnitudes in 6.26; a data set whose mean Fx pushes the wheel is
     * refused rather than guessed (a drive torque, or magnitudes: either way the fit
     * would give a negative fr). */
    for (size_t i = 0; i < n; i++)
        sfx += fx[i];
    if (sfx > 0.0) {
        snprintf(rep->msg, sizeof rep->msg,
                 "%s: Fx > 0 in rolling-resistance data (mean %g N): thesis 6.26 uses "
                 "magnitudes; mfmc expects ISO signs (Fx < 0 resisting): negate Fx",
                 rep->what, sfx / (double)n);
        return 1;
    }
    x[0] = cur[0] = p->QSY1;
    x[1] = cur[1] = p->QSY5;
    x[2] = cur[2] = p->QSY6;
    for (int j = 0; j < 3; j++)
        x[j] = x[j] < lo[j] ? lo[j] : (x[j] > hi[j] ? hi[j] : x[j]);
    rep->npoints = n;
    rep->e_start = e_of(res_rr, &c, x, fx, n);
    pr = mfmc_lm_problem_bounded(3, n, res_rr, &c, lo, hi, keys);
    if ((st = run_lm(rep, &pr, opt, x, cur)) != 0)
        return st;
    rep->e = e_of(res_rr, &c, x, fx, n);
    /* fr < 0 anywhere in the data is a rolling resistance that drives the wheel
     * (My > 0 at zero camber for QSY1 < 0): no physical tyre */
    for (size_t i = 0; i < n; i++) {
        double fr = mfmc_fm_fr(x[0], x[1], x[2], fz[i], c.fz0, gamma[i]);
        if (fr < 0.0) {
            snprintf(rep->msg, sizeof rep->msg,
                     "%s: point %zu: the fitted fr (6.28) = %.6g < 0 (QSY1 = %.6g): a "
                     "rolling resistance that drives the wheel; check the signs of Fx "
                     "(ISO: Fx < 0 resisting)", rep->what, i + 1, fr, x[0]);
            return 2;
        }
    }
    {
        double x2[1] = {x[0]};
        mfmc_lm_problem p2 = pr;
        mfmc_fit_report alt;
        p2.n = 1;
        p2.resid = res_rr_constant;
        report_init(&alt, "constant fr", 1, keys);
        if (run_lm(&alt, &p2, opt, x2, NULL) == 0) {
            rep->alt_what = "constant fr (A.22)";
            rep->alt_npar = 1;
            rep->alt_key[0] = "QSY1";
            rep->alt_value[0] = x2[0];
            rep->e_alt = e_of(res_rr_constant, &c, x2, fx, n);
        }
    }
    p->QSY1 = x[0];
    p->QSY5 = x[1];
    p->QSY6 = x[2];
    return 0;
}

/* ---- fits through the library: overturning moment (A.21), aligning moment ------------------ */

/* Which output of mfmc_result a library fit compares. */
enum lib_out { LIB_MXW, LIB_MZW, LIB_MZT };

struct lib_ctx {
    const double *alpha, *gamma, *fz, *y;
    size_t n;
    double vx;
    int model;
    enum lib_out out;
    size_t np;
    int id[MFMC_FIT_MAX]; /* parameter ids (mfmc_param_find) of x[0..np) */
    mfmc_params p;
    char err[256];
};

static int res_lib(void *ud, const double *x, double *r)
{
    struct lib_ctx *c = ud;
    mfmc_params q = c->p;
    mfmc_tyre *t = NULL;
    mfmc_options o;
    int rc = 0;
    for (size_t j = 0; j < c->np; j++)
        *mfmc_param_ptr(&q, c->id[j]) = x[j];
    if (mfmc_tyre_create(&q, NULL, &t, c->err, sizeof c->err) != MFMC_OK)
        return 1;
    memset(&o, 0, sizeof o);
    o.model = c->model;
    for (size_t i = 0; i < c->n && rc == 0; i++) {
        mfmc_steady_input in;
        mfmc_result out;
        int st;
        memset(&in, 0, sizeof in);
        in.fz = c->fz[i];
        in.alpha = c->alpha[i];
        in.gamma = c->gamma[i];
        in.vx = c->vx;
        st = mfmc_eval_steady(t, &o, &in, &out);
        if (st != MFMC_OK && st != MFMC_WARNING) {
            snprintf(c->err, sizeof c->err, "point %zu: %s", i + 1, mfmc_tyre_errmsg(t));
            rc = 1;
        } else {
            double yf = c->out == LIB_MXW ? out.mx : (c->out == LIB_MZW ? out.mz : out.mzt);
            r[i] = yf - c->y[i];
        }
    }
    mfmc_tyre_free(&t);
    return rc;
}

/* The common body of the library fits: keys[0..np) of *p fitted to y within [lo, hi]. */
static int fit_lib(const double *alpha, const double *gamma, const double *fz,
                   const double *y, size_t n, double vx, int model, enum lib_out out,
                   const char *const *keys, size_t np, const double *lo, const double *hi,
                   mfmc_params *p, const mfmc_lm_options *opt, mfmc_fit_report *rep)
{
    const char *const colnames[] = {"alpha", "gamma", "Fz",
                                    out == LIB_MXW ? "Mx" : out == LIB_MZW ? "Mz" : "Mzt"};
    const double *cols[4] = {alpha, gamma, fz, y};
    struct lib_ctx *c;
    double x[MFMC_FIT_MAX], cur[MFMC_FIT_MAX];
    mfmc_lm_problem pr;
    int st;

    if (check_tyre_basics(rep, p) || check_columns(rep, n, np + 1, colnames, cols, 4))
        return 1;
    if (!isfinite(vx)) {
        snprintf(rep->msg, sizeof rep->msg, "%s: the speed is not finite", rep->what);
        return 1;
    }
    c = calloc(1, sizeof *c);
    if (!c) {
        snprintf(rep->msg, sizeof rep->msg, "%s: out of memory", rep->what);
        return 1;
    }
    c->alpha = alpha;
    c->gamma = gamma;
    c->fz = fz;
    c->y = y;
    c->n = n;
    c->vx = vx;
    c->model = model;
    c->out = out;
    c->np = np;
    c->p = *p;
    for (size_t j = 0; j < np; j++) {
        c->id[j] = mfmc_param_find(keys[j]);
        x[j] = cur[j] = *mfmc_param_cptr(p, c->id[j]);
        x[j] = x[j] < lo[j] ? lo[j] : (x[j] > hi[j] ? hi[j] : x[j]);
    }
    rep->npoints = n;
    rep->e_start = e_of(res_lib, c, x, y, n);
    if (rep->e_start < 0.0) {
        snprintf(rep->msg, sizeof rep->msg, "%s: the library cannot evaluate the tyre: %s",
                 rep->what, c->err);
        free(c);
        return 1;
    }
    pr = mfmc_lm_problem_bounded(np, n, res_lib, c, lo, hi, keys);
    st = run_lm(rep, &pr, opt, x, cur);
    if (st == 0) {
        rep->e = e_of(res_lib, c, x, y, n);
        for (size_t j = 0; j < np; j++)
            *mfmc_param_ptr(p, c->id[j]) = x[j];
    }
    free(c);
    return st;
}

int mfmc_fit_overturning(const double *alpha, const double *gamma, const double *fz,
                         const double *mx, size_t n, double vx, int model, mfmc_params *p,
                         const mfmc_lm_options *opt, mfmc_fit_report *rep)
{
    static const char *const keys[] = {"QSX1", "QSX2", "QSX3"};
    static const double lo[3] = {-10.0, -10.0, -10.0}, hi[3] = {10.0, 10.0, 10.0};
    report_init(rep, "overturning moment (A.21)", 3, keys);
    return fit_lib(alpha, gamma, fz, mx, n, vx, model, LIB_MXW, keys, 3, lo, hi, p, opt, rep);
}

int mfmc_fit_aligning(const double *alpha, const double *gamma, const double *fz,
                      const double *mz, size_t n, double vx, int model, mfmc_params *p,
                      const mfmc_lm_options *opt, mfmc_fit_report *rep)
{
    static const char *const keys[] = {"MC_QDZ1", "MC_QDZ3", "MC_QDZ8", "MC_QDZ10"};
    /* Dt > 0 needs qDz1 > 0; the camber factors stay within what a tyre's trail and
     * residual moment do over +-60 deg */
    static const double lo[4] = {1e-4, -5.0, -20.0, -20.0}, hi[4] = {10.0, 5.0, 20.0, 20.0};
    int improved = model != MFMC_MODEL_LEGACY;
    report_init(rep, improved ? "aligning moment Mzt, T axes (6.21)"
                              : "aligning moment Mzw, W axes (A.19-A.20)", 4, keys);
    return fit_lib(alpha, gamma, fz, mz, n, vx, improved ? MFMC_MODEL_IMPROVED
                                                          : MFMC_MODEL_LEGACY,
                   improved ? LIB_MZT : LIB_MZW, keys, 4, lo, hi, p, opt, rep);
}
