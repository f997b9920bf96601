/*
 * lm.h -- a bounded Levenberg-Marquardt least-squares solver for the sub-model fits of
 * `mfmc fit` (thesis chapter 6: the thesis minimised the error (6.1) with Matlab's
 * fminunc; a least-squares solver minimises the same sum of squares, since E^2 is the sum
 * of squared residuals divided by a constant).
 *
 * Minimises  S(p) = sum_i r_i(p)^2  over  lower <= p <= upper.
 *
 *  - Box bounds by projection: every trial point is clipped into the box, and parameters
 *    that sit on a bound with the gradient pointing out of the box are held fixed for
 *    that step (a projected active-set step).
 *  - Jacobian analytic (jac callback) or numerical (forward differences, or central ones
 *    when opt.central_diff), with steps that stay inside the box.
 *  - Marquardt scaling (the damping term is lambda diag(J^T J)), Nielsen's update of
 *    lambda from the gain ratio.
 *  - At the solution: the covariance (J^T J)^-1 s^2, s^2 = S / (m - n), the standard
 *    uncertainties and the correlation matrix; a parameter the data cannot determine
 *    (no effect on the residuals, a rank-deficient Jacobian, |correlation| ~ 1) is
 *    reported by name.
 *
 * No global state; the caller's callbacks get the user pointer.  Works on n <= 32
 * parameters (the fits of the thesis have 2 or 3; the joint Magic Formula stages of
 * fit_mf.c up to 30).  Allocates O(m n) workspace with
 * malloc and frees it before returning.
 */
#ifndef MFMC_TOOLS_LM_H
#define MFMC_TOOLS_LM_H

#include <stddef.h>

#define MFMC_LM_MAX_PARAMS 32

/* Residuals r[0..m) at p[0..n).  Return 0 on success, nonzero if p is unusable (the
 * solver then treats the point as infinitely bad and shortens the step). */
typedef int (*mfmc_lm_resid_fn)(void *ud, const double *p, double *r);

/* Jacobian dr_i/dp_j into jac[i * n + j] (row-major m x n).  0 on success. */
typedef int (*mfmc_lm_jac_fn)(void *ud, const double *p, double *jac);

/* Called about once per iteration once the fit has run longer than progress_after
 * seconds (so short fits stay silent). */
typedef void (*mfmc_lm_progress_fn)(void *ud, int iter, double ssr, double seconds);

typedef struct mfmc_lm_problem {
    size_t n;                 /* parameters, 1..MFMC_LM_MAX_PARAMS */
    size_t m;                 /* residuals, >= n */
    mfmc_lm_resid_fn resid;   /* required */
    mfmc_lm_jac_fn jac;       /* NULL: numerical Jacobian */
    void *ud;
    const double *lower;      /* n lower bounds, or NULL (none); -INFINITY allowed */
    const double *upper;      /* n upper bounds, or NULL (none); +INFINITY allowed */
    const char *const *names; /* n parameter names for the messages, or NULL */
    const unsigned char *held; /* n flags, or NULL: 1 = held at its start value (not
                                  fitted: sigma 0, correlations 0, never at_bound); the
                                  others are fitted with a numerical Jacobian */
} mfmc_lm_problem;

typedef struct mfmc_lm_options {
    int max_iter;           /* 0: 200 */
    double ftol;            /* relative reduction of S to stop, 0: 1e-15 */
    double xtol;            /* relative step to stop, 0: 1e-12 */
    double gtol;            /* scaled gradient to stop, 0: 1e-14 */
    int central_diff;       /* numerical Jacobian with central differences */
    double ident_tol;       /* smallest eigenvalue ratio of the scaled J^T J, 0: 1e-10 */
    double corr_warn;       /* |correlation| above which a warning is given, 0: 0.9999 */
    mfmc_lm_progress_fn progress;
    void *progress_ud;
    double progress_after;  /* seconds, 0: 1.0 */
    const char *const *hold; /* nhold parameter names (matched against problem.names):
                                those parameters are held at their start value, as with
                                problem.held; names the problem has not are ignored */
    size_t nhold;
} mfmc_lm_options;

/* Outcome of a fit. */
enum {
    MFMC_LM_OK = 0,             /* converged */
    MFMC_LM_WARN_CORRELATED,    /* converged, but two parameters are nearly dependent */
    MFMC_LM_NOCONV,             /* iteration limit reached before convergence */
    MFMC_LM_UNIDENTIFIABLE,     /* the data cannot determine a parameter */
    MFMC_LM_EINPUT,             /* bad problem: sizes, NaN start, inverted bounds */
    MFMC_LM_ERESID,             /* residuals failed or were not finite at the start */
    MFMC_LM_ENOMEM
};

typedef struct mfmc_lm_result {
    int status;                  /* MFMC_LM_* */
    int iterations;
    int nfev;                    /* residual evaluations (Jacobian ones included) */
    double ssr;                  /* S = sum r^2 at the solution */
    double ssr0;                 /* S at the start point */
    double s2;                   /* S / (m - n), the residual variance estimate */
    size_t dof;                  /* m - n */
    double sigma[MFMC_LM_MAX_PARAMS];  /* standard uncertainty of each parameter */
    double cov[MFMC_LM_MAX_PARAMS * MFMC_LM_MAX_PARAMS];   /* n x n, row-major */
    double corr[MFMC_LM_MAX_PARAMS * MFMC_LM_MAX_PARAMS];  /* n x n, row-major */
    int at_bound[MFMC_LM_MAX_PARAMS];  /* -1 on the lower, +1 on the upper bound, else 0 */
    int bad_param;               /* the undetermined or most correlated parameter, or -1 */
    int bad_param2;              /* the parameter it is correlated with, or -1 */
    double min_eig_ratio;        /* smallest / largest eigenvalue of the scaled J^T J */
    char msg[320];               /* what happened, in words (always set) */
} mfmc_lm_result;

/* The bounded problem of n parameters named by names (or NULL) within [lower, upper] (each
 * NULL or n values), m residuals of resid(ud, ...): numerical Jacobian, nothing held. */
mfmc_lm_problem mfmc_lm_problem_bounded(size_t n, size_t m, mfmc_lm_resid_fn resid, void *ud,
                                        const double *lower, const double *upper,
                                        const char *const *names);

/* Zero-initialised options mean the defaults. */
void mfmc_lm_options_default(mfmc_lm_options *opt);

/* Fit: p[0..n) holds the start point on entry (clipped into the box) and the solution on
 * return (also when the status is an error after the start, so a caller can show it).
 * opt may be NULL.  Returns res->status. */
int mfmc_lm_solve(const mfmc_lm_problem *prob, const mfmc_lm_options *opt, double *p,
                  mfmc_lm_result *res);

/* The thesis's fit-quality measure (6.1): E = 100 sqrt(sum (yf - ym)^2 / sum ym^2) in %.
 * Returns -1 when n == 0 or sum ym^2 == 0 (E undefined). */
double mfmc_fit_error_e(const double *yf, const double *ym, size_t n);

#endif
