/*
 * lm.c -- bounded Levenberg-Marquardt (see lm.h).
 *
 * The linear algebra is for small n: Cholesky for the damped normal equations and the
 * cyclic Jacobi method for the eigenvalues of the scaled J^T J, which tell whether the
 * data determine every parameter.
 */
#include "lm.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define NMAX MFMC_LM_MAX_PARAMS

void mfmc_lm_options_default(mfmc_lm_options *opt)
{
    memset(opt, 0, sizeof *opt);
    opt->max_iter = 200;
    opt->ftol = 1e-15;
    opt->xtol = 1e-12;
    opt->gtol = 1e-14;
    opt->ident_tol = 1e-10;
    opt->corr_warn = 0.9999;
    opt->progress_after = 1.0;
}

mfmc_lm_problem mfmc_lm_problem_bounded(size_t n, size_t m, mfmc_lm_resid_fn resid, void *ud,
                                        const double *lower, const double *upper,
                                        const char *const *names)
{
    mfmc_lm_problem pr;
    memset(&pr, 0, sizeof pr);
    pr.n = n;
    pr.m = m;
    pr.resid = resid;
    pr.ud = ud;
    pr.lower = lower;
    pr.upper = upper;
    pr.names = names;
    return pr;
}

double mfmc_fit_error_e(const double *yf, const double *ym, size_t n)
{
    double num = 0.0, den = 0.0;
    if (n == 0 || !yf || !ym)
        return -1.0;
    for (size_t i = 0; i < n; i++) {
        double d = yf[i] - ym[i];
        num += d * d;
        den += ym[i] * ym[i];
    }
    if (!(den > 0.0) || !isfinite(num) || !isfinite(den))
        return -1.0;
    return 100.0 * sqrt(num / den);
}

static double now_seconds(void)
{
    struct timespec ts;
    if (timespec_get(&ts, TIME_UTC) != TIME_UTC)
        return (double)clock() / CLOCKS_PER_SEC;
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static const char *pname(const mfmc_lm_problem *pr, size_t j, char *buf, size_t n)
{
    if (pr->names && pr->names[j])
        return pr->names[j];
    snprintf(buf, n, "p[%zu]", j);
    return buf;
}

static double lo_of(const mfmc_lm_problem *pr, size_t j)
{
    return pr->lower ? pr->lower[j] : -(double)INFINITY;
}
static double hi_of(const mfmc_lm_problem *pr, size_t j)
{
    return pr->upper ? pr->upper[j] : (double)INFINITY;
}

static double clampd(double x, double lo, double hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

static int all_finite(const double *v, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

static double sumsq(const double *r, size_t m)
{
    double s = 0.0;
    for (size_t i = 0; i < m; i++)
        s += r[i] * r[i];
    return s;
}

/* Residuals; 0 ok, else the point is unusable. */
static int eval_r(const mfmc_lm_problem *pr, const double *p, double *r, int *nfev)
{
    (*nfev)++;
    if (pr->resid(pr->ud, p, r) != 0)
        return 1;
    return all_finite(r, pr->m) ? 0 : 1;
}

/* Jacobian at p (residuals r there) into J (m x n). */
static int eval_jac(const mfmc_lm_problem *pr, const mfmc_lm_options *o, const double *p,
                    const double *r, double *J, double *rtmp, double *rtmp2, int *nfev)
{
    size_t m = pr->m, n = pr->n;
    double pp[NMAX];
    if (pr->jac) {
        (*nfev)++;
        if (pr->jac(pr->ud, p, J) != 0 || !all_finite(J, m * n))
            return 1;
        return 0;
    }
    memcpy(pp, p, n * sizeof *pp);
    for (size_t j = 0; j < n; j++) {
        double lo = lo_of(pr, j), hi = hi_of(pr, j);
        double h = (o->central_diff ? 6e-6 : 1.5e-8) * fmax(fabs(p[j]), 1e-3);
        double hf, hb;
        /* keep both probe points inside the box, so a model defined only there works */
        hf = (p[j] + h <= hi) ? h : 0.0;
        hb = (p[j] - h >= lo) ? h : 0.0;
        if (o->central_diff && hf > 0.0 && hb > 0.0) {
            pp[j] = p[j] + hf;
            if (eval_r(pr, pp, rtmp, nfev))
                return 1;
            pp[j] = p[j] - hb;
            if (eval_r(pr, pp, rtmp2, nfev))
                return 1;
            for (size_t i = 0; i < m; i++)
                J[i * n + j] = (rtmp[i] - rtmp2[i]) / (hf + hb);
        } else {
            double step = hf > 0.0 ? hf : -hb;
            if (step == 0.0)
                return 1; /* a box narrower than the difference step */
            pp[j] = p[j] + step;
            if (eval_r(pr, pp, rtmp, nfev))
                return 1;
            for (size_t i = 0; i < m; i++)
                J[i * n + j] = (rtmp[i] - r[i]) / step;
        }
        pp[j] = p[j];
    }
    return 0;
}

/* A = J^T J (n x n), g = J^T r. */
static void normal_eq(const double *J, const double *r, size_t m, size_t n, double *A, double *g)
{
    memset(A, 0, n * n * sizeof *A);
    memset(g, 0, n * sizeof *g);
    for (size_t i = 0; i < m; i++) {
        const double *row = J + i * n;
        for (size_t a = 0; a < n; a++) {
            g[a] += row[a] * r[i];
            for (size_t b = 0; b <= a; b++)
                A[a * n + b] += row[a] * row[b];
        }
    }
    for (size_t a = 0; a < n; a++)
        for (size_t b = 0; b < a; b++)
            A[b * n + a] = A[a * n + b];
}

/* Solve M x = rhs for symmetric positive definite M (k x k) by Cholesky.  0 on success. */
static int chol_solve(const double *M, const double *rhs, size_t k, double *x)
{
    double L[NMAX * NMAX];
    for (size_t i = 0; i < k; i++) {
        for (size_t j = 0; j <= i; j++) {
            double s = M[i * k + j];
            for (size_t q = 0; q < j; q++)
                s -= L[i * k + q] * L[j * k + q];
            if (i == j) {
                if (!(s > 0.0))
                    return 1;
                L[i * k + i] = sqrt(s);
            } else {
                L[i * k + j] = s / L[j * k + j];
            }
        }
    }
    for (size_t i = 0; i < k; i++) {
        double s = rhs[i];
        for (size_t q = 0; q < i; q++)
            s -= L[i * k + q] * x[q];
        x[i] = s / L[i * k + i];
    }
    for (size_t ii = k; ii-- > 0;) {
        double s = x[ii];
        for (size_t q = ii + 1; q < k; q++)
            s -= L[q * k + ii] * x[q];
        x[ii] = s / L[ii * k + ii];
    }
    return 0;
}

/* Eigen-decomposition of the symmetric S (k x k) by cyclic Jacobi rotations: eigenvalues
 * in w, eigenvectors in the columns of V. */
static void jacobi_eig(const double *S, size_t k, double *w, double *V)
{
    double a[NMAX * NMAX];
    memcpy(a, S, k * k * sizeof *a);
    for (size_t i = 0; i < k; i++)
        for (size_t j = 0; j < k; j++)
            V[i * k + j] = (i == j) ? 1.0 : 0.0;
    for (int sweep = 0; sweep < 100; sweep++) {
        double off = 0.0;
        for (size_t p = 0; p < k; p++)
            for (size_t q = p + 1; q < k; q++)
                off += a[p * k + q] * a[p * k + q];
        if (off < 1e-300)
            break;
        for (size_t p = 0; p < k; p++) {
            for (size_t q = p + 1; q < k; q++) {
                double apq = a[p * k + q], th, t, c, s;
                if (fabs(apq) < 1e-300)
                    continue;
                th = (a[q * k + q] - a[p * k + p]) / (2.0 * apq);
                t = (th >= 0.0 ? 1.0 : -1.0) / (fabs(th) + sqrt(th * th + 1.0));
                c = 1.0 / sqrt(t * t + 1.0);
                s = t * c;
                for (size_t r = 0; r < k; r++) {
                    double arp = a[r * k + p], arq = a[r * k + q];
                    a[r * k + p] = c * arp - s * arq;
                    a[r * k + q] = s * arp + c * arq;
                }
                for (size_t r = 0; r < k; r++) {
                    double apr = a[p * k + r], aqr = a[q * k + r];
                    a[p * k + r] = c * apr - s * aqr;
                    a[q * k + r] = s * apr + c * aqr;
                }
                for (size_t r = 0; r < k; r++) {
                    double vrp = V[r * k + p], vrq = V[r * k + q];
                    V[r * k + p] = c * vrp - s * vrq;
                    V[r * k + q] = s * vrp + c * vrq;
                }
            }
        }
    }
    for (size_t i = 0; i < k; i++)
        w[i] = a[i * k + i];
}

/* Statistics at the solution: covariance, uncertainties, correlations, identifiability.
 * Returns the status (MFMC_LM_OK, _WARN_CORRELATED or _UNIDENTIFIABLE). */
static int statistics(const mfmc_lm_problem *pr, const mfmc_lm_options *o, const double *A,
                      mfmc_lm_result *res)
{
    size_t n = pr->n;
    double d[NMAX], S[NMAX * NMAX], w[NMAX], V[NMAX * NMAX];
    double wmax = 0.0, wmin = INFINITY;
    size_t imin = 0;
    char b1[32], b2[32];

    for (size_t j = 0; j < n; j++) {
        if (!(A[j * n + j] > 0.0)) {
            res->bad_param = (int)j;
            res->min_eig_ratio = 0.0;
            snprintf(res->msg, sizeof res->msg,
                     "the data cannot determine %s: the residuals do not change with it",
                     pname(pr, j, b1, sizeof b1));
            return MFMC_LM_UNIDENTIFIABLE;
        }
        d[j] = 1.0 / sqrt(A[j * n + j]);
    }
    /* scaled J^T J: unit diagonal, off-diagonals are the cosines between Jacobian columns */
    for (size_t a = 0; a < n; a++)
        for (size_t b = 0; b < n; b++)
            S[a * n + b] = A[a * n + b] * d[a] * d[b];
    jacobi_eig(S, n, w, V);
    for (size_t j = 0; j < n; j++) {
        if (w[j] > wmax)
            wmax = w[j];
        if (w[j] < wmin) {
            wmin = w[j];
            imin = j;
        }
    }
    res->min_eig_ratio = wmax > 0.0 ? wmin / wmax : 0.0;
    if (!(res->min_eig_ratio > o->ident_tol)) {
        /* the null direction: the parameters with the largest components of its eigenvector */
        size_t j1 = 0, j2 = n;
        for (size_t j = 1; j < n; j++)
            if (fabs(V[j * n + imin]) > fabs(V[j1 * n + imin]))
                j1 = j;
        for (size_t j = 0; j < n; j++)
            if (j != j1 && (j2 == n || fabs(V[j * n + imin]) > fabs(V[j2 * n + imin])))
                j2 = j;
        res->bad_param = (int)j1;
        res->bad_param2 = j2 < n ? (int)j2 : -1;
        if (j2 < n && fabs(V[j2 * n + imin]) > 0.05)
            snprintf(res->msg, sizeof res->msg,
                     "the data cannot determine %s and %s separately (their effects on the "
                     "residuals are linearly dependent; eigenvalue ratio %.2g); fix one of "
                     "them or add measurements that separate them",
                     pname(pr, j1, b1, sizeof b1), pname(pr, j2, b2, sizeof b2),
                     res->min_eig_ratio);
        else
            snprintf(res->msg, sizeof res->msg,
                     "the data cannot determine %s (eigenvalue ratio %.2g)",
                     pname(pr, j1, b1, sizeof b1), res->min_eig_ratio);
        return MFMC_LM_UNIDENTIFIABLE;
    }
    /* covariance = D S^-1 D s^2 with S^-1 = V diag(1/w) V^T */
    for (size_t a = 0; a < n; a++)
        for (size_t b = 0; b < n; b++) {
            double s = 0.0;
            for (size_t q = 0; q < n; q++)
                s += V[a * n + q] * V[b * n + q] / w[q];
            res->cov[a * n + b] = d[a] * d[b] * s * res->s2;
        }
    for (size_t a = 0; a < n; a++)
        res->sigma[a] = sqrt(fmax(res->cov[a * n + a], 0.0));
    {
        double worst = 0.0;
        for (size_t a = 0; a < n; a++)
            for (size_t b = 0; b < n; b++) {
                double den = res->sigma[a] * res->sigma[b];
                double c = den > 0.0 ? res->cov[a * n + b] / den : (a == b ? 1.0 : 0.0);
                res->corr[a * n + b] = c;
                if (a < b && fabs(c) > worst) {
                    worst = fabs(c);
                    res->bad_param = (int)a;
                    res->bad_param2 = (int)b;
                }
            }
        if (worst > o->corr_warn) {
            snprintf(res->msg, sizeof res->msg,
                     "converged, but %s and %s are nearly dependent (correlation %.6f): "
                     "their uncertainties are large and their values are not trustworthy "
                     "separately",
                     pname(pr, (size_t)res->bad_param, b1, sizeof b1),
                     pname(pr, (size_t)res->bad_param2, b2, sizeof b2),
                     res->corr[(size_t)res->bad_param * n + (size_t)res->bad_param2]);
            return MFMC_LM_WARN_CORRELATED;
        }
        res->bad_param = res->bad_param2 = -1;
    }
    return MFMC_LM_OK;
}

static int solve_free(const mfmc_lm_problem *pr, const mfmc_lm_options *opt_in, double *p,
                      mfmc_lm_result *res)
{
    mfmc_lm_options o;
    size_t n, m;
    double *J = NULL, *r = NULL, *rn = NULL, *t1 = NULL, *t2 = NULL;
    double A[NMAX * NMAX], g[NMAX], pn[NMAX];
    double lambda = 1e-3, nu = 2.0, ssr, t0 = now_seconds();
    int converged = 0, need_jac = 1, last_progress = -1;
    char b1[32];

    if (!res)
        return MFMC_LM_EINPUT;
    memset(res, 0, sizeof *res);
    res->bad_param = res->bad_param2 = -1;
    if (!pr || !p || !pr->resid || pr->n == 0 || pr->n > NMAX) {
        res->status = MFMC_LM_EINPUT;
        snprintf(res->msg, sizeof res->msg, "bad problem: need 1..%d parameters and a "
                 "residual function", NMAX);
        return res->status;
    }
    n = pr->n;
    m = pr->m;
    if (m < n) {
        res->status = MFMC_LM_EINPUT;
        snprintf(res->msg, sizeof res->msg,
                 "too few data points: %zu residuals for %zu parameters", m, n);
        return res->status;
    }
    mfmc_lm_options_default(&o);
    if (opt_in) {
        if (opt_in->max_iter > 0) o.max_iter = opt_in->max_iter;
        if (opt_in->ftol > 0) o.ftol = opt_in->ftol;
        if (opt_in->xtol > 0) o.xtol = opt_in->xtol;
        if (opt_in->gtol > 0) o.gtol = opt_in->gtol;
        if (opt_in->ident_tol > 0) o.ident_tol = opt_in->ident_tol;
        if (opt_in->corr_warn > 0) o.corr_warn = opt_in->corr_warn;
        if (opt_in->progress_after > 0) o.progress_after = opt_in->progress_after;
        o.central_diff = opt_in->central_diff;
        o.progress = opt_in->progress;
        o.progress_ud = opt_in->progress_ud;
    }
    for (size_t j = 0; j < n; j++) {
        double lo = lo_of(pr, j), hi = hi_of(pr, j);
        if (!isfinite(p[j]) || isnan(lo) || isnan(hi) || lo > hi) {
            res->status = MFMC_LM_EINPUT;
            snprintf(res->msg, sizeof res->msg,
                     "bad start or bounds for %s: start %g, bounds [%g, %g]",
                     pname(pr, j, b1, sizeof b1), p[j], lo, hi);
            return res->status;
        }
        p[j] = clampd(p[j], lo, hi);
    }
    J = malloc(m * n * sizeof *J);
    r = malloc(m * sizeof *r);
    rn = malloc(m * sizeof *rn);
    t1 = malloc(m * sizeof *t1);
    t2 = malloc(m * sizeof *t2);
    if (!J || !r || !rn || !t1 || !t2) {
        res->status = MFMC_LM_ENOMEM;
        snprintf(res->msg, sizeof res->msg, "out of memory for %zu residuals", m);
        goto done;
    }
    if (eval_r(pr, p, r, &res->nfev)) {
        res->status = MFMC_LM_ERESID;
        snprintf(res->msg, sizeof res->msg,
                 "the model cannot be evaluated at the start point (non-finite residual)");
        goto done;
    }
    ssr = res->ssr0 = sumsq(r, m);

    for (res->iterations = 0; res->iterations < o.max_iter; res->iterations++) {
        int freeidx[NMAX];
        size_t k = 0;
        double M[NMAX * NMAX], rhs[NMAX], dx[NMAX], gmax = 0.0;
        double el = now_seconds() - t0;

        if (o.progress && el > o.progress_after && res->iterations != last_progress) {
            o.progress(o.progress_ud, res->iterations, ssr, el);
            last_progress = res->iterations;
        }
        if (ssr == 0.0) {
            converged = 1; /* an exact fit */
            break;
        }
        if (need_jac) {
            if (eval_jac(pr, &o, p, r, J, t1, t2, &res->nfev)) {
                res->status = MFMC_LM_ERESID;
                snprintf(res->msg, sizeof res->msg,
                         "the model cannot be evaluated near the current point "
                         "(Jacobian not finite) after %d iterations", res->iterations);
                goto done;
            }
            normal_eq(J, r, m, n, A, g);
            need_jac = 0;
        }
        /* the free set: a parameter on a bound whose descent direction leaves the box stays */
        for (size_t j = 0; j < n; j++) {
            int fixed = (p[j] <= lo_of(pr, j) && g[j] > 0.0) ||
                        (p[j] >= hi_of(pr, j) && g[j] < 0.0);
            if (!fixed) {
                double sc = sqrt(A[j * n + j] * ssr);
                if (sc > 0.0 && fabs(g[j]) / sc > gmax)
                    gmax = fabs(g[j]) / sc;
                freeidx[k++] = (int)j;
            }
        }
        if (k == 0 || gmax <= o.gtol) {
            converged = 1;
            break;
        }
        for (;;) {
            double pred, ssrn, rho, stepn = 0.0, xn = 0.0;
            for (size_t a = 0; a < k; a++) {
                size_t ja = (size_t)freeidx[a];
                for (size_t b = 0; b < k; b++)
                    M[a * k + b] = A[ja * n + (size_t)freeidx[b]];
                M[a * k + a] += lambda * fmax(A[ja * n + ja], 1e-300);
                rhs[a] = -g[ja];
            }
            if (chol_solve(M, rhs, k, dx)) {
                lambda *= 10.0;
                if (lambda > 1e30)
                    break;
                continue;
            }
            memcpy(pn, p, n * sizeof *pn);
            for (size_t a = 0; a < k; a++) {
                size_t ja = (size_t)freeidx[a];
                pn[ja] = clampd(p[ja] + dx[a], lo_of(pr, ja), hi_of(pr, ja));
            }
            /* predicted reduction of the linear model for the step actually taken */
            {
                double s[NMAX], gs = 0.0, sAs = 0.0;
                for (size_t j = 0; j < n; j++) {
                    s[j] = pn[j] - p[j];
                    gs += g[j] * s[j];
                    stepn += s[j] * s[j];
                    xn += p[j] * p[j];
                }
                for (size_t a = 0; a < n; a++)
                    for (size_t b = 0; b < n; b++)
                        sAs += s[a] * A[a * n + b] * s[b];
                pred = -(2.0 * gs + sAs); /* S(p) - S_lin(p + s) */
            }
            if (stepn <= o.xtol * o.xtol * (xn + o.xtol)) {
                converged = 1;
                break;
            }
            if (eval_r(pr, pn, rn, &res->nfev))
                ssrn = INFINITY;
            else
                ssrn = sumsq(rn, m);
            rho = (pred > 0.0) ? (ssr - ssrn) / pred : -1.0;
            if (ssrn < ssr && rho > 0.0) {
                double rel = (ssr - ssrn) / ssr;
                double f = 1.0 - pow(2.0 * rho - 1.0, 3.0);
                memcpy(p, pn, n * sizeof *p);
                memcpy(r, rn, m * sizeof *r);
                ssr = ssrn;
                lambda *= fmax(1.0 / 3.0, f);
                nu = 2.0;
                need_jac = 1;
                if (rel <= o.ftol)
                    converged = 1;
                break;
            }
            lambda *= nu;
            nu *= 2.0;
            if (lambda > 1e30 || !isfinite(lambda)) {
                /* no step reduces S: the point is a minimum to working precision */
                converged = 1;
                break;
            }
        }
        if (converged)
            break;
    }
    res->ssr = ssr;
    res->dof = m - n;
    res->s2 = m > n ? ssr / (double)(m - n) : 0.0;
    for (size_t j = 0; j < n; j++)
        res->at_bound[j] = p[j] <= lo_of(pr, j) ? -1 : (p[j] >= hi_of(pr, j) ? 1 : 0);

    /* statistics with a fresh Jacobian at the solution */
    if (eval_jac(pr, &o, p, r, J, t1, t2, &res->nfev)) {
        res->status = MFMC_LM_ERESID;
        snprintf(res->msg, sizeof res->msg,
                 "the model cannot be evaluated near the solution (Jacobian not finite)");
        goto done;
    }
    normal_eq(J, r, m, n, A, g);
    res->status = statistics(pr, &o, A, res);
    if (res->status == MFMC_LM_UNIDENTIFIABLE)
        goto done;
    if (!converged) {
        res->status = MFMC_LM_NOCONV;
        snprintf(res->msg, sizeof res->msg,
                 "did not converge in %d iteration%s (sum of squares %.6g, from %.6g at the "
                 "start); try a better start value or more iterations",
                 res->iterations, res->iterations == 1 ? "" : "s", ssr, res->ssr0);
        goto done;
    }
    if (res->status == MFMC_LM_OK)
        snprintf(res->msg, sizeof res->msg, "converged in %d iterations (%d evaluations)",
                 res->iterations, res->nfev);
done:
    free(J);
    free(r);
    free(rn);
    free(t1);
    free(t2);
    return res->status;
}

/* ---- held parameters: the free ones as a smaller problem -------------------------------- */

struct held_ctx {
    const mfmc_lm_problem *full;
    double x[NMAX];  /* the full parameter vector; the free entries are overwritten */
    size_t idx[NMAX]; /* idx[a]: the full index of free parameter a */
    size_t k;
};

static int held_resid(void *ud, const double *q, double *r)
{
    struct held_ctx *h = ud;
    double x[NMAX];
    memcpy(x, h->x, sizeof x);
    for (size_t a = 0; a < h->k; a++)
        x[h->idx[a]] = q[a];
    return h->full->resid(h->full->ud, x, r);
}

int mfmc_lm_solve(const mfmc_lm_problem *pr, const mfmc_lm_options *opt, double *p,
                  mfmc_lm_result *res)
{
    struct held_ctx h;
    mfmc_lm_problem sub;
    mfmc_lm_result rr;
    double q[NMAX], lo[NMAX], hi[NMAX];
    const char *names[NMAX];
    size_t n;
    int any = 0;

    unsigned char held[NMAX];

    if (!pr || !p || !res || pr->n == 0 || pr->n > NMAX)
        return solve_free(pr, opt, p, res);
    n = pr->n;
    for (size_t j = 0; j < n; j++) {
        held[j] = pr->held && pr->held[j];
        for (size_t k = 0; opt && opt->hold && pr->names && k < opt->nhold && !held[j]; k++)
            held[j] = pr->names[j] && opt->hold[k] && !strcmp(pr->names[j], opt->hold[k]);
    }
    memset(&h, 0, sizeof h);
    h.full = pr;
    for (size_t j = 0; j < n; j++) {
        if (held[j]) {
            any = 1;
            if (!isfinite(p[j])) /* let the full solver name the bad start */
                return solve_free(pr, opt, p, res);
            continue;
        }
        h.idx[h.k++] = j;
    }
    if (!any)
        return solve_free(pr, opt, p, res);
    if (h.k == 0) {
        memset(res, 0, sizeof *res);
        res->bad_param = res->bad_param2 = -1;
        res->status = MFMC_LM_EINPUT;
        snprintf(res->msg, sizeof res->msg, "every parameter is held: nothing to fit");
        return res->status;
    }
    memcpy(h.x, p, n * sizeof *p);
    sub = *pr;
    sub.n = h.k;
    sub.resid = held_resid;
    sub.jac = NULL;
    sub.ud = &h;
    sub.held = NULL;
    sub.lower = pr->lower ? lo : NULL;
    sub.upper = pr->upper ? hi : NULL;
    sub.names = pr->names ? names : NULL;
    for (size_t a = 0; a < h.k; a++) {
        size_t j = h.idx[a];
        q[a] = p[j];
        if (pr->lower)
            lo[a] = pr->lower[j];
        if (pr->upper)
            hi[a] = pr->upper[j];
        if (pr->names)
            names[a] = pr->names[j];
    }
    solve_free(&sub, opt, q, &rr);
    /* the result in the full numbering */
    *res = rr;
    memset(res->sigma, 0, sizeof res->sigma);
    memset(res->cov, 0, sizeof res->cov);
    memset(res->corr, 0, sizeof res->corr);
    memset(res->at_bound, 0, sizeof res->at_bound);
    for (size_t a = 0; a < h.k; a++) {
        size_t ja = h.idx[a];
        p[ja] = q[a];
        res->sigma[ja] = rr.sigma[a];
        res->at_bound[ja] = rr.at_bound[a];
        for (size_t b = 0; b < h.k; b++) {
            res->cov[ja * n + h.idx[b]] = rr.cov[a * h.k + b];
            res->corr[ja * n + h.idx[b]] = rr.corr[a * h.k + b];
        }
    }
    res->bad_param = rr.bad_param >= 0 ? (int)h.idx[rr.bad_param] : -1;
    res->bad_param2 = rr.bad_param2 >= 0 ? (int)h.idx[rr.bad_param2] : -1;
    return res->status;
}
