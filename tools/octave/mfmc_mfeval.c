/*
 * mfmc_mfeval.c -- a MEX function for Octave and MATLAB with MFeval's signature, over the
 * public batch API of libmfmc (mfmc/batch.h).  See tools/octave/README.md.
 *
 *   out = mfmc_mfeval(tir, inputs, useMode)
 *   out = mfmc_mfeval(tir, inputs, useMode, opts)
 *   [out, extra] = mfmc_mfeval(...)
 *
 * tir      the .tir file name (char), or a struct of .tir keys (as MFeval's readTIR gives:
 *          numeric fields in SI, TYRESIDE and MC_MODEL as text; other text fields and
 *          fields mfmc does not know are named in one warning)
 * inputs   N x 6, 7 or 8 real doubles, MFeval's columns: Fz [N], kappa [-], alpha [rad],
 *          gamma [rad], phit [1/m], Vx [m/s], P [Pa] (0 = INFLPRES), omega [rad/s]
 *          (used when any is non-zero, as MFeval does; else estimated)
 * useMode  MFeval's three digits (111 ... 222), see mfmc.h: mfmc_options.use_mode
 * opts     struct, any of: model ('default' | 'legacy' | 'improved' | 'standard'), side
 *          ('asis' | 'left' | 'right'), strict (true: any .tir warning is an error),
 *          threads (0, the default: one per processor online for 20000 rows or more;
 *          1: this thread only; the rows are split in contiguous slices, each thread one
 *          batch call on the shared tyre, which mfmc.h allows with an errbuf per call)
 * out      N x 30, MFeval's columns: Fx Fy Fz Mx My Mz kappa alpha gamma phit Vx P Re rho
 *          2a t mux muy omega Rl 2b Mzr Cx Cy Cz Kya sigmax sigmay iKya Kxk (W axes, SI)
 * extra    struct of N x 1 columns: the rest of mfmc_result under the names of `mfmc eval`
 *          and mfmc.h (Fxc ... h, r_transfer, fr, du_dt, dv_dt, fz_used, ...), status and
 *          flags (int32: mfmc_status, MFMC_FLAG_* bits per row)
 *
 * One batch call per slice of rows (no per-row work here).  The tyre of a file is kept
 * between calls while the file's size and modification time stay the same (`clear
 * mfmc_mfeval` forgets it).  Errors: mexErrMsgIdAndTxt with the library's message
 * (ids mfmc:mfeval:*); rows evaluated with a warning (inputs clipped to the file's
 * ranges, ...) give one warning, id mfmc:mfeval:rowWarning, with the causes of the first.
 *
 * Copyright (c) 2026 the mfmc authors.  MIT licence, see LICENSE.
 */
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#if !defined(_WIN32)
#include <pthread.h>
#include <unistd.h>
#define MFEVAL_THREADS 1
#endif

#include "mex.h"

#include "mfmc/batch.h"
#include "mfmc/mfmc.h"
#include "mfmc/tir.h"

#define ID "mfmc:mfeval:"
/* Rows per thread below which one thread does it all (starting one costs ~50 us). */
#define ROWS_PER_THREAD 20000
#define MAX_THREADS 16
#define NAMELEN 4096

/* The names of the doubles of mfmc_result, as `mfmc eval` (tools/mfmc/cmd_eval.c) names
 * its columns for the first 43, then mfmc.h's field names (mfmc_field_name). */
static const char *const column_names[] = {
    "Fx", "Fy", "Fz", "Mx", "My", "Mz", "kappa", "alpha", "gamma", "phit",
    "Vx", "P", "Re", "rho", "two_a", "t", "mux", "muy", "omega", "Rl",
    "two_b", "Mzr", "Cx", "Cy", "Cz", "Kya", "sigmax", "sigmay", "iKya", "Kxk",
    "Fxc", "Fyc", "Fzc", "Mxc", "Myc", "Mzc", "Myt", "Mzt", "Reo", "uA",
    "vA", "yA", "h"};
#define NCOLUMN_NAMES ((int)(sizeof column_names / sizeof column_names[0]))

static const char *field_label(int f)
{
    return f < NCOLUMN_NAMES ? column_names[f] : mfmc_field_name(f);
}

/* ---- the kept tyre (this MEX file's own state; the library has none) ------------------ */

static struct {
    mfmc_tyre *tyre;
    char path[NAMELEN];
    int strict;
    long long size, mtime;
} kept;

static void forget(void)
{
    mfmc_tyre_free(&kept.tyre);
    kept.path[0] = '\0';
}

/* The warnings of a read, gathered for one message. */
struct warn_text {
    char first[1024];
    int n;
};

static void on_warning(void *ud, const char *file, int line, const char *message)
{
    struct warn_text *w = ud;
    if (w->n++ == 0)
        snprintf(w->first, sizeof w->first, "%s:%d: %s", file, line, message);
}

static mfmc_tyre *tyre_of_file(const mxArray *a, int strict)
{
    char path[NAMELEN];
    struct stat st;
    mfmc_tir_report rep;
    struct warn_text w = {"", 0};
    mfmc_tyre *t = NULL;
    int status;
    if (mxGetString(a, path, sizeof path) != 0)
        mexErrMsgIdAndTxt(ID "tir", "the .tir file name is too long");
    if (stat(path, &st) != 0)
        mexErrMsgIdAndTxt(ID "tir", "%s: cannot open the file", path);
    if (kept.tyre && strcmp(kept.path, path) == 0 && kept.strict == strict &&
        kept.size == (long long)st.st_size && kept.mtime == (long long)st.st_mtime)
        return kept.tyre;
    forget();
    memset(&rep, 0, sizeof rep);
    rep.warn = on_warning;
    rep.warn_ud = &w;
    rep.options = strict ? MFMC_TIR_STRICT : 0;
    status = mfmc_tyre_load_ex(path, NULL, &t, &rep);
    if (status >= MFMC_EINVAL)
        mexErrMsgIdAndTxt(ID "tir", "%s", rep.message);
    if (w.n)
        mexWarnMsgIdAndTxt(ID "tirWarning", "%s%s", w.first,
                           w.n > 1 ? " (and more: mfmc eval --strict lists them all)" : "");
    kept.tyre = t;
    snprintf(kept.path, sizeof kept.path, "%s", path);
    kept.strict = strict;
    kept.size = (long long)st.st_size;
    kept.mtime = (long long)st.st_mtime;
    return t;
}

/* Text of a char array field, "" when absent; an error when it is not text. */
static void text_field(const mxArray *s, const char *name, char *buf, size_t n)
{
    const mxArray *f = mxGetField(s, 0, name);
    buf[0] = '\0';
    if (!f)
        return;
    if (!mxIsChar(f) || mxGetString(f, buf, (mwSize)n) != 0)
        mexErrMsgIdAndTxt(ID "opts", "%s must be a short text", name);
}

static int same_text(const char *a, const char *b)
{
    for (; *a && *b; a++, b++) {
        char x = *a >= 'A' && *a <= 'Z' ? (char)(*a - 'A' + 'a') : *a;
        char y = *b >= 'A' && *b <= 'Z' ? (char)(*b - 'A' + 'a') : *b;
        if (x != y)
            return 0;
    }
    return *a == *b;
}

/* A property set from a struct of .tir keys (MFeval's readTIR form). */
static mfmc_tyre *tyre_of_struct(const mxArray *s)
{
    mfmc_params p;
    char err[1024], ignored[512] = "", text[64];
    int nignored = 0, st;
    mfmc_tyre *t = NULL;
    mfmc_params_init(&p);
    for (int i = 0; i < mxGetNumberOfFields(s); i++) {
        const char *name = mxGetFieldNameByNumber(s, i);
        const mxArray *v = mxGetFieldByNumber(s, 0, i);
        int id = mfmc_param_find(name);
        if (same_text(name, "TYRESIDE") || same_text(name, "MC_MODEL")) {
            int is_side = same_text(name, "TYRESIDE");
            text_field(s, name, text, sizeof text);
            if (is_side && (same_text(text, "left") || same_text(text, "right")))
                p.tyreside = same_text(text, "left") ? 1 : -1;
            else if (!is_side && same_text(text, "legacy"))
                p.model = MFMC_MODEL_LEGACY;
            else if (!is_side && same_text(text, "improved"))
                p.model = MFMC_MODEL_IMPROVED;
            else if (!is_side && same_text(text, "standard"))
                p.model = MFMC_MODEL_STANDARD;
            else if (!is_side && same_text(text, "default"))
                p.model = MFMC_MODEL_DEFAULT;
            else
                mexErrMsgIdAndTxt(ID "tir", "%s = '%s' is not %s", name, text,
                                  is_side ? "LEFT or RIGHT" : "LEGACY, IMPROVED or STANDARD");
            continue;
        }
        if (id >= 0 && v && mxIsDouble(v) && !mxIsComplex(v) && mxGetNumberOfElements(v) == 1) {
            *mfmc_param_ptr(&p, id) = mxGetScalar(v);
            continue;
        }
        if (id >= 0)
            mexErrMsgIdAndTxt(ID "tir", "the field %s must be a real scalar",
                              name);
        if (nignored++ < 6) {
            size_t len = strlen(ignored);
            snprintf(ignored + len, sizeof ignored - len, "%s%s", len ? ", " : "", name);
        }
    }
    if (nignored)
        mexWarnMsgIdAndTxt(ID "tirWarning", "%d field(s) of the struct are not "
                           "parameters mfmc evaluates, ignored: %s%s", nignored, ignored,
                           nignored > 6 ? ", ..." : "");
    st = mfmc_tyre_create(&p, NULL, &t, err, sizeof err);
    if (st >= MFMC_EINVAL)
        mexErrMsgIdAndTxt(ID "tir", "%s", err);
    return t;
}

/* ---- arguments ------------------------------------------------------------------------- */

static int use_mode_of(const mxArray *a)
{
    double u;
    int d1, d2, d3, m;
    if (!mxIsNumeric(a) || mxIsComplex(a) || mxGetNumberOfElements(a) != 1)
        mexErrMsgIdAndTxt(ID "useMode", "useMode must be a real number");
    u = mxGetScalar(a);
    m = (int)u;
    d1 = m / 100, d2 = (m / 10) % 10, d3 = m % 10;
    if ((double)m != u || m < 111 || m > 222 || d1 < 1 || d1 > 2 || d2 < 1 || d2 > 2 ||
        d3 < 1 || d3 > 2)
        mexErrMsgIdAndTxt(ID "useMode", "useMode %g: three digits, each 1 or 2 "
                          "(111 ... 222: limit checks, alpha*, turn slip)", u);
    return m;
}

static void options_of(const mxArray *o, mfmc_options *opt, int *strict, int *threads)
{
    char text[64];
    const mxArray *f;
    if (!mxIsStruct(o) || mxGetNumberOfElements(o) != 1)
        mexErrMsgIdAndTxt(ID "opts", "opts must be a struct (model, side, strict)");
    for (int i = 0; i < mxGetNumberOfFields(o); i++) {
        const char *name = mxGetFieldNameByNumber(o, i);
        if (!same_text(name, "model") && !same_text(name, "side") &&
            !same_text(name, "strict") && !same_text(name, "threads"))
            mexErrMsgIdAndTxt(ID "opts", "unknown option '%s' (model, side, strict, "
                              "threads)", name);
    }
    text_field(o, "model", text, sizeof text);
    if (text[0]) {
        static const char *const models[] = {"default", "legacy", "improved", "standard"};
        int k = -1;
        for (int m = 0; m < 4; m++)
            if (same_text(text, models[m]))
                k = m;
        if (k < 0)
            mexErrMsgIdAndTxt(ID "opts", "model '%s': default, legacy, improved "
                              "or standard", text);
        opt->model = k;
    }
    text_field(o, "side", text, sizeof text);
    if (text[0]) {
        if (same_text(text, "asis"))
            opt->side = 0;
        else if (same_text(text, "left"))
            opt->side = 1;
        else if (same_text(text, "right"))
            opt->side = -1;
        else
            mexErrMsgIdAndTxt(ID "opts", "side '%s': asis, left or right", text);
    }
    f = mxGetField(o, 0, "strict");
    if (f) {
        if ((!mxIsLogical(f) && !mxIsNumeric(f)) || mxGetNumberOfElements(f) != 1)
            mexErrMsgIdAndTxt(ID "opts", "strict must be true or false");
        *strict = mxGetScalar(f) != 0.0;
    }
    f = mxGetField(o, 0, "threads");
    if (f) {
        double k = mxIsNumeric(f) && mxGetNumberOfElements(f) == 1 ? mxGetScalar(f) : -1.0;
        if (!(k >= 0.0 && k <= MAX_THREADS) || k != (double)(int)k)
            mexErrMsgIdAndTxt(ID "opts", "threads must be 0 (the processors online) ... %d",
                              MAX_THREADS);
        *threads = (int)k;
    }
}

/* ---- threads ----------------------------------------------------------------------------- */


/* One slice of the batch: rows [i0, i0 + n) of every array. */
struct slice {
    mfmc_tyre *tyre;
    mfmc_options opt;
    mfmc_steady_batch in;
    mfmc_batch_out out;
    size_t n, nfail;
    int status;
    char err[1024];
};

static const double *at(const double *p, size_t i0) { return p ? p + i0 : NULL; }

static void slice_init(struct slice *s, mfmc_tyre *t, const mfmc_options *opt,
                       const mfmc_steady_batch *in, const mfmc_batch_out *out, size_t i0,
                       size_t n)
{
    memset(s, 0, sizeof *s);
    s->tyre = t;
    s->opt = *opt;
    s->opt.errbuf = s->err; /* threads sharing the handle each get their own message */
    s->opt.errlen = sizeof s->err;
    s->in.fz = at(in->fz, i0), s->in.kappa = at(in->kappa, i0);
    s->in.alpha = at(in->alpha, i0), s->in.gamma = at(in->gamma, i0);
    s->in.vx = at(in->vx, i0), s->in.phit = at(in->phit, i0);
    s->in.pressure = at(in->pressure, i0), s->in.omega = at(in->omega, i0);
    for (int f = 0; f < MFMC_FIELD_COUNT; f++)
        s->out.field[f] = out->field[f] ? out->field[f] + i0 : NULL;
    s->out.status = out->status ? out->status + i0 : NULL;
    s->out.flags = out->flags ? out->flags + i0 : NULL;
    s->n = n;
}

static void *slice_run(void *arg)
{
    struct slice *s = arg;
    s->status = mfmc_eval_steady_batch(s->tyre, &s->opt, s->n, &s->in, &s->out, &s->nfail);
    return NULL;
}

/* The number of threads for n rows: threads (opts.threads; 0 = the processors online),
 * at most one per ROWS_PER_THREAD rows and MAX_THREADS. */
static int thread_count(size_t n, int threads)
{
    long k = threads;
#if defined(MFEVAL_THREADS) && defined(_SC_NPROCESSORS_ONLN)
    if (k <= 0)
        k = sysconf(_SC_NPROCESSORS_ONLN);
#else
    k = 1;
#endif
    if (k > MAX_THREADS)
        k = MAX_THREADS;
    if ((size_t)k > n / ROWS_PER_THREAD)
        k = (long)(n / ROWS_PER_THREAD);
    return k < 1 ? 1 : (int)k;
}

/* The batch over nthreads slices; the status and message as one call would give them:
 * the first failing slice's code, the last failing slice's message. */
static int eval_threads(mfmc_tyre *t, const mfmc_options *opt, size_t n,
                        const mfmc_steady_batch *in, const mfmc_batch_out *out,
                        size_t *nfail, int nthreads)
{
    struct slice s[MAX_THREADS];
    int st = MFMC_OK;
#if defined(MFEVAL_THREADS)
    pthread_t th[MAX_THREADS];
    int started[MAX_THREADS] = {0};
#endif
    size_t i0 = 0;
    for (int k = 0; k < nthreads; k++) {
        size_t m = n / (size_t)nthreads + ((size_t)k < n % (size_t)nthreads);
        slice_init(&s[k], t, opt, in, out, i0, m);
        i0 += m;
    }
#if defined(MFEVAL_THREADS)
    for (int k = 1; k < nthreads; k++)
        started[k] = pthread_create(&th[k], NULL, slice_run, &s[k]) == 0;
    slice_run(&s[0]);
    for (int k = 1; k < nthreads; k++) {
        if (started[k])
            pthread_join(th[k], NULL);
        else
            slice_run(&s[k]); /* no thread to be had: this one does it */
    }
#else
    for (int k = 0; k < nthreads; k++)
        slice_run(&s[k]);
#endif
    *nfail = 0;
    for (int k = 0; k < nthreads; k++) {
        *nfail += s[k].nfail;
        if (s[k].status >= MFMC_EINVAL && st < MFMC_EINVAL)
            st = s[k].status;
        else if (s[k].status == MFMC_WARNING && st == MFMC_OK)
            st = MFMC_WARNING;
        if (s[k].err[0] && opt->errbuf)
            snprintf(opt->errbuf, opt->errlen, "%s", s[k].err);
    }
    return st;
}

/* ---- the output ------------------------------------------------------------------------- */

/*
 * The n x ncol output matrix, its elements to be written by the batch.  Octave (7.3) copies
 * a matrix the MEX function made with mxCreate* into an array of its own when the function
 * returns: it allocates that array zero-filled and copies every element, about 14 % of a
 * 10^5-row call (perf: the fill 8.5 %, the copy 5.7 %, plus the first touch of both).  An
 * array Octave made itself, here zeros(n, ncol) through mexCallMATLAB, is handed back as it
 * is, so the only pass over it besides the batch's is the zero fill.  MATLAB keeps the
 * mxCreate* matrix (no copy), and there the uninitialised one is the cheapest; so is it
 * under Octave when the call to zeros fails for any reason.
 */
static mxArray *output_matrix(size_t n, int ncol)
{
#if defined(HAVE_OCTAVE)
    mxArray *size[2], *z = NULL;
    size[0] = mxCreateDoubleScalar((double)n);
    size[1] = mxCreateDoubleScalar((double)ncol);
    if (mexCallMATLAB(1, &z, 2, size, "zeros") != 0)
        z = NULL;
    mxDestroyArray(size[0]);
    mxDestroyArray(size[1]);
    if (z && mxIsDouble(z) && !mxIsComplex(z) && mxGetM(z) == n &&
        mxGetN(z) == (size_t)ncol && (n == 0 || mxGetPr(z)))
        return z;
    if (z)
        mxDestroyArray(z);
#endif
    return mxCreateUninitNumericMatrix((mwSize)n, (mwSize)ncol, mxDOUBLE_CLASS, mxREAL);
}

/* ---- the call --------------------------------------------------------------------------- */

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    mfmc_options opt;
    mfmc_steady_batch in;
    mfmc_batch_out out;
    mfmc_tyre *tyre = NULL, *own = NULL;
    char err[1024] = "";
    int strict = 0, threads = 0, st, *status, *flags;
    size_t n, ncol, nfail = 0, nwarn = 0, first_warn = 0;
    const double *x;
    double *y;
    mxArray *extra = NULL, *mstatus = NULL, *mflags = NULL;

    mexAtExit(forget);
    if (nrhs < 3 || nrhs > 4)
        mexErrMsgIdAndTxt(ID "nargin", "usage: out = mfmc_mfeval(tir, inputs, useMode[, opts])");
    if (nlhs > 2)
        mexErrMsgIdAndTxt(ID "nargout", "at most two outputs (out, extra)");
    memset(&opt, 0, sizeof opt);
    opt.use_mode = use_mode_of(prhs[2]);
    if (nrhs == 4)
        options_of(prhs[3], &opt, &strict, &threads);
    if (!mxIsDouble(prhs[1]) || mxIsComplex(prhs[1]) || mxIsSparse(prhs[1]) ||
        mxGetNumberOfDimensions(prhs[1]) != 2)
        mexErrMsgIdAndTxt(ID "inputs", "inputs must be a real double matrix");
    n = mxGetM(prhs[1]);
    ncol = mxGetN(prhs[1]);
    if (ncol < 6 || ncol > 8)
        mexErrMsgIdAndTxt(ID "inputs", "inputs has %d columns; MFeval's are 6 to "
                          "8: Fz kappa alpha gamma phit Vx [P omega]", (int)ncol);
    if (mxIsChar(prhs[0]))
        tyre = tyre_of_file(prhs[0], strict);
    else if (mxIsStruct(prhs[0]) && mxGetNumberOfElements(prhs[0]) == 1)
        tyre = own = tyre_of_struct(prhs[0]);
    else
        mexErrMsgIdAndTxt(ID "tir", "tir must be a .tir file name or a struct");

    /* column-major: column k of inputs is contiguous, as the batch API takes it */
    x = mxGetPr(prhs[1]);
    memset(&in, 0, sizeof in);
    in.fz = x, in.kappa = x + n, in.alpha = x + 2 * n, in.gamma = x + 3 * n;
    in.phit = x + 4 * n, in.vx = x + 5 * n;
    if (ncol >= 7)
        in.pressure = x + 6 * n;
    if (ncol == 8) { /* MFeval: omega only when the column is not all zero */
        for (size_t i = 0; i < n && !in.omega; i++)
            if (x[7 * n + i] != 0.0)
                in.omega = x + 7 * n;
    }
    /* its contents need not be zero (under MATLAB it is uninitialised, under Octave
     * Octave's own zeros, output_matrix): the batch writes every element of every row that
     * does not fail, and a failing row makes the call an error (nothing is returned) */
    plhs[0] = output_matrix(n, MFMC_RESULT_MFEVAL_COLUMNS);
    y = mxGetPr(plhs[0]);
    memset(&out, 0, sizeof out);
    for (int f = 0; f < MFMC_RESULT_MFEVAL_COLUMNS; f++)
        out.field[f] = y + (size_t)f * n;
    mstatus = mxCreateUninitNumericMatrix((mwSize)n, 1, mxINT32_CLASS, mxREAL);
    status = (int *)mxGetData(mstatus);
    out.status = status;
    if (nlhs > 1) {
        const char *names[MFMC_FIELD_COUNT - MFMC_RESULT_MFEVAL_COLUMNS + 2];
        int k = 0;
        for (int f = MFMC_RESULT_MFEVAL_COLUMNS; f < MFMC_FIELD_COUNT; f++)
            names[k++] = field_label(f);
        names[k++] = "status";
        names[k++] = "flags";
        extra = mxCreateStructMatrix(1, 1, k, names);
        for (int f = MFMC_RESULT_MFEVAL_COLUMNS; f < MFMC_FIELD_COUNT; f++) {
            mxArray *c = mxCreateUninitNumericMatrix((mwSize)n, 1, mxDOUBLE_CLASS, mxREAL);
            out.field[f] = mxGetPr(c);
            mxSetField(extra, 0, field_label(f), c);
        }
        mflags = mxCreateUninitNumericMatrix((mwSize)n, 1, mxINT32_CLASS, mxREAL);
        flags = (int *)mxGetData(mflags);
        out.flags = flags;
    }
    opt.errbuf = err;
    opt.errlen = sizeof err;
    st = eval_threads(tyre, &opt, n, &in, &out, &nfail, thread_count(n, threads));
    if (nfail || st >= MFMC_EINVAL) {
        size_t i = 0;
        while (i < n && status[i] < MFMC_EINVAL)
            i++;
        mfmc_tyre_free(&own);
        mexErrMsgIdAndTxt(ID "eval", "%zu of %zu row(s) failed, the first at row "
                          "%zu (%s): %s", nfail, n, i + 1, mfmc_strerror(st), err);
    }
    for (size_t i = 0; i < n; i++)
        if (status[i] == MFMC_WARNING && nwarn++ == 0)
            first_warn = i;
    if (nwarn) {
        /* the causes of the first such row, from the scalar call of the same row */
        mfmc_steady_input p1 = {0};
        mfmc_result r;
        char why[1024] = "";
        size_t i = first_warn;
        p1.fz = in.fz[i], p1.kappa = in.kappa[i], p1.alpha = in.alpha[i];
        p1.gamma = in.gamma[i], p1.vx = in.vx[i], p1.phit = in.phit[i];
        p1.pressure = in.pressure ? in.pressure[i] : 0.0;
        p1.omega = in.omega ? in.omega[i] : 0.0;
        p1.has_omega = in.omega != NULL;
        if (mfmc_eval_steady(tyre, &opt, &p1, &r) < MFMC_EINVAL)
            mfmc_result_describe(&r, why, sizeof why);
        for (char *c = why; *c; c++)
            if (*c == '\n')
                *c = c[1] ? ';' : '\0';
        mexWarnMsgIdAndTxt(ID "rowWarning", "%zu of %zu row(s) with a warning; "
                           "the first, row %zu: %s", nwarn, n, i + 1, why);
    }
    mfmc_tyre_free(&own);
    if (extra) {
        mxSetField(extra, 0, "status", mstatus);
        mxSetField(extra, 0, "flags", mflags);
        plhs[1] = extra;
    } else {
        mxDestroyArray(mstatus);
    }
}
