/*
 * mfmc_bench.c -- evaluations per second of libmfmc's public API.
 *
 * Not a test: the numbers depend on the machine and its load.  Every measurement is the
 * median of repeated runs over a fixed set of points (printed with the spread min..max),
 * in wall time (M evals/s, ns/eval, all threads together) and in the CPU time of one
 * thread (M/cpu-s: what a core delivers while it runs the tyre, steadier on a shared box),
 * on one core and, for the main workloads, on every core (one tyre handle per thread, as
 * mfmc.h prescribes).  Ratios are taken inside the same run: the batch path against the
 * scalar call on the same points in CPU time (other processes on a shared machine distort
 * wall time), all cores against one core in wall time.  The batch rows come at 100, the
 * --points number and 10^6 points, with arrays from plain malloc and 8 bytes past page
 * boundaries (all arrays in the same cache sets, none aligned for vector code); a row of
 * fewer than 20 000 points runs several passes per repetition.
 *
 *   mfmc_bench [--reps N] [--points N] [--threads N] [--quick] [--only TEXT]
 *              [--callgrind-workload N]
 *
 * --callgrind-workload N runs exactly N scalar MF 6.1 combined-slip evaluations and
 * nothing else, for instruction counting with valgrind --tool=callgrind
 * (tests/hardening/README.md).
 *
 * The property files are the example MF 5.2/6.1/6.2 files of tests/data/tir and the
 * shipped motorcycle front tyre data/front_120_70_ZR17.tir (skipped when absent).
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "mfmc/batch.h"
#include "mfmc/mfmc.h"
#include "mfmc/road.h"
#include "mfmc/tir.h"
#ifdef MFMC_BENCH_HAVE_STI
#include "mfmc/sti.h"
#endif

#define DEG (3.14159265358979323846 / 180.0)

/* ---- settings ----------------------------------------------------------------------------- */

typedef struct settings {
    int reps;
    size_t points;
    int threads;
    const char *only;
} settings;

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* CPU time of the calling thread: unaffected by other processes taking the core away,
 * which on a shared machine makes it the steadier of the two clocks. */
static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Keeps the optimiser from dropping the evaluations. */
static volatile double sink;

/* ---- the points ---------------------------------------------------------------------------- */

/* Where the arrays of a workload sit (inputs and batch outputs alike):
 *   L_MALLOC  plain malloc per array (128 KiB or more: fresh pages, 16 bytes past a page
 *             boundary with glibc, so all arrays share their cache sets);
 *   L_ODD     8 bytes past a page boundary each: the same cache-set aliasing, and no
 *             array aligned for vector loads or stores. */
enum layout { L_MALLOC, L_ODD };

#define PAGE 4096

/* One array of n doubles in the layout; *base gets what free() takes. */
static double *array_alloc(size_t n, int layout, void **base)
{
    if (layout == L_ODD) {
        char *b = aligned_alloc(PAGE, ((n * sizeof(double) + 8 + PAGE - 1) / PAGE) * PAGE);
        *base = b;
        return b ? (double *)(void *)(b + 8) : NULL;
    }
    *base = malloc(n * sizeof(double));
    return *base;
}

#define POINT_ARRAYS 9

/* A fixed pseudo-random set of operating points (the same in every run). */
typedef struct points {
    size_t n;
    double *fz, *kappa, *alpha, *gamma, *vx;        /* steady level */
    double *h, *dhdt, *vy, *omega;                  /* wheel level (gamma, vx shared) */
    void *base[POINT_ARRAYS];
} points;

static double lcg(unsigned long long *s)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*s >> 11) * (1.0 / 9007199254740992.0);
}

static int points_make(points *p, size_t n, const mfmc_params *par, double gamma_max,
                       int layout)
{
    unsigned long long s = 20260101ULL;
    double fz0 = par->FNOMIN, r0 = par->UNLOADED_RADIUS;
    double cz = par->VERTICAL_STIFFNESS > 0.0 ? par->VERTICAL_STIFFNESS : 2e5;
    double **arr[] = {&p->fz, &p->kappa, &p->alpha, &p->gamma, &p->vx,
                      &p->h, &p->dhdt, &p->vy, &p->omega};
    memset(p, 0, sizeof *p);
    p->n = n;
    for (size_t k = 0; k < POINT_ARRAYS; k++)
        if (!(*arr[k] = array_alloc(n, layout, &p->base[k])))
            return -1;
    for (size_t i = 0; i < n; i++) {
        double fz = fz0 * (0.3 + 1.2 * lcg(&s));
        double kappa = -0.2 + 0.4 * lcg(&s);
        double alpha = (-12.0 + 24.0 * lcg(&s)) * DEG;
        double gamma = (-1.0 + 2.0 * lcg(&s)) * gamma_max;
        double vx = 10.0 + 30.0 * lcg(&s);
        p->fz[i] = fz;
        p->kappa[i] = kappa;
        p->alpha[i] = alpha;
        p->gamma[i] = gamma;
        p->vx[i] = vx;
        p->h[i] = (r0 - fz / cz) * cos(gamma);
        p->dhdt[i] = -0.05 + 0.1 * lcg(&s);
        p->vy[i] = -vx * tan(alpha);
        p->omega[i] = vx * (1.0 + kappa) / (0.98 * r0);
    }
    return 0;
}

static void points_free(points *p)
{
    for (size_t k = 0; k < POINT_ARRAYS; k++)
        free(p->base[k]);
    memset(p, 0, sizeof *p);
}

/* ---- workloads ----------------------------------------------------------------------------- */

/* The roads of the OpenCRG rows (tests/data/road/make_crg.py): rough, 10 m x 2 m on a 5 cm
 * grid with a 3 mm undulation and 1 mm of texture (the contact routine's search for a
 * second contact runs); smooth, a quadratic on a 0.5 m grid (its curvature bound lets the
 * routine skip that search). */
#define MFMC_BENCH_ROAD_ROUGH MFMC_TEST_DATA_DIR "/road/rough_krbi.crg"
#define MFMC_BENCH_ROAD_SMOOTH MFMC_TEST_DATA_DIR "/road/quad_krbi.crg"

enum kind { K_STEADY, K_STEADY_BATCH, K_WHEEL, K_WHEEL_BATCH, K_STI, K_TIR_LOAD, K_TIR_PARSE,
            K_WHEEL_ROAD, K_STI_WHEEL };

typedef struct workload {
    const char *name;
    const char *path;    /* .tir file */
    int kind;
    mfmc_options opt;
    double gamma_max;    /* rad, range of the camber of the points */
    int iswtch;          /* K_STI: TYR501's ISWTCH (0: the file's USE_MODE); K_WHEEL_ROAD:
                            0 the rough road, 1 the smooth one (MFMC_BENCH_ROAD_*) */
    size_t npoints;      /* points of the row (0: --points) */
    int layout;          /* enum layout of its arrays */
} workload;

#ifdef MFMC_BENCH_HAVE_STI
/* The motion arguments of TYR501 for one point, formed before the timed loop (as the
 * steady and wheel rows' inputs are): the host's own work is not the call's cost. */
typedef struct sti_point {
    double dis[3], tramat[9], vel[3], omegar;
} sti_point;
#endif

/* What one thread needs to run a workload over the points once. */
typedef struct job {
    const workload *w;
    const points *pts;
    mfmc_tyre *tyre;
    double **col;        /* batch outputs, every field */
    void **col_base;     /* what free() takes for each of col */
    int *status;
    char *text;          /* .tir text for K_TIR_PARSE */
    size_t text_len;
#ifdef MFMC_BENCH_HAVE_STI
    int ndeqvr, ntypar, nvars, nwork, niwork;
    double *deqvar, *deqini, *deqder, *typarr, *varinf, *wrkarr;
    int *iwrkar;
    sti_point *sti_pts; /* the points' TYR501 arguments */
    size_t path_len;
#endif
    mfmc_wheel_input *sti_in; /* K_STI_WHEEL: the wheel states TYR501 forms at the points */
    mfmc_options sti_opt;     /* ... and the options it evaluates them with */
    mfmc_road *road;               /* K_WHEEL_ROAD: the road (MFMC_BENCH_ROAD's file) */
    mfmc_road_wheel_input *road_in; /* its inputs, formed before the timed loop */
    int failed;
    pthread_barrier_t *start, *stop;
    int reps;
    int passes;          /* passes over the points per rep (small point sets: several) */
    double *times;       /* per rep, wall time of the rep (thread 0 records) */
    double *cpu_times;   /* per rep, CPU time of thread 0 in the rep */
} job;

static char *read_file(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    char *buf = NULL;
    long n;
    if (!f)
        return NULL;
    if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0 &&
        (buf = malloc((size_t)n + 1)) != NULL) {
        *len = fread(buf, 1, (size_t)n, f);
        buf[*len] = '\0';
    }
    fclose(f);
    return buf;
}

#ifdef MFMC_BENCH_HAVE_STI
static void sti_point_make(const points *p, size_t i, sti_point *s)
{
    static const double identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    memset(s, 0, sizeof *s);
    memcpy(s->tramat, identity, sizeof identity);
    s->dis[2] = 0.3;
    if (p && i < p->n) {
        double g = p->gamma[i];
        /* carrier rolled by the camber about x (TRAMAT column 2 = spin axis) */
        s->tramat[4] = cos(g);
        s->tramat[5] = -sin(g);
        s->tramat[7] = sin(g);
        s->tramat[8] = cos(g);
        s->dis[2] = p->h[i];
        s->vel[0] = p->vx[i];
        s->vel[1] = p->vy[i] * cos(g);
        s->vel[2] = p->vy[i] * sin(g);
        s->omegar = p->omega[i];
    }
}

/* One TYR501 call at point s (NULL: the wheel at rest, for the set-up jobs). */
static void sti_call(job *j, int jobflg, const sti_point *s, double *forces, double *torque,
                     int *ierr)
{
    int ndev = 6, iswtch = j->w->iswtch, idtyre = 1, nchtds = (int)j->path_len;
    int nchrds = 4;
    int idroad = 0, nropar = 0;
    double time = 0.0, angtwc = 0.0, ropar[1] = {0.0};
    double omega[3] = {0.0, 0.0, 0.0};
    char tyrmod[MFMC_STI_TYRMOD_LEN];
    sti_point rest;
    if (!s) {
        sti_point_make(NULL, 0, &rest);
        s = &rest;
    }
    mfmc_tyr501(&ndev, &iswtch, &jobflg, &idtyre, &time, s->dis, s->tramat, &angtwc, s->vel,
                omega, &s->omegar, &j->ndeqvr, j->deqvar, &j->ntypar, j->typarr, &nchtds,
                j->w->path, NULL, &idroad, &nropar, ropar, &nchrds, "flat", forces, torque,
                j->deqini, j->deqder, tyrmod, &j->nvars, j->varinf, &j->nwork, j->wrkarr,
                &j->niwork, j->iwrkar, ierr, j->path_len, 4, sizeof tyrmod);
}

static int sti_open(job *j)
{
    double f[3], m[3];
    int ierr = 0;
    j->path_len = strlen(j->w->path);
    j->sti_pts = malloc(j->pts->n * sizeof *j->sti_pts);
    if (!j->sti_pts)
        return -1;
    for (size_t i = 0; i < j->pts->n; i++)
        sti_point_make(j->pts, i, &j->sti_pts[i]);
    sti_call(j, MFMC_STI_INQUIRE, NULL, f, m, &ierr);
    if (ierr >= 2)
        return -1;
    j->deqvar = calloc((size_t)j->ndeqvr, sizeof(double));
    j->deqini = calloc((size_t)j->ndeqvr, sizeof(double));
    j->deqder = calloc((size_t)j->ndeqvr, sizeof(double));
    j->typarr = calloc((size_t)j->ntypar, sizeof(double));
    j->varinf = calloc((size_t)j->nvars, sizeof(double));
    j->wrkarr = calloc((size_t)j->nwork, sizeof(double));
    j->iwrkar = calloc((size_t)j->niwork, sizeof(int));
    if (!j->deqvar || !j->deqini || !j->deqder || !j->typarr || !j->varinf || !j->wrkarr ||
        !j->iwrkar)
        return -1;
    sti_call(j, MFMC_STI_INIT, NULL, f, m, &ierr);
    return ierr >= 2 ? -1 : 0;
}

static void sti_close(job *j)
{
    double f[3], m[3];
    int ierr = 0;
    if (j->wrkarr)
        sti_call(j, MFMC_STI_END, NULL, f, m, &ierr);
    free(j->sti_pts);
    free(j->deqvar);
    free(j->deqini);
    free(j->deqder);
    free(j->typarr);
    free(j->varinf);
    free(j->wrkarr);
    free(j->iwrkar);
}

/*
 * K_STI_WHEEL: mfmc_eval_wheel on the very states TYR501 evaluates at the STI rows' points,
 * the baseline of the STI frame's cost (issue 17, target 4).  The states come from the
 * public kinematics of mfmc/sti.h on the flat road z = 0, the options from TYR501's own
 * report (VARINF 59 model, 60 transient; DEQVAR stays 0, so u = v = 0).  That both
 * evaluate the same thing is checked, not assumed: every point's Fxw, Fyw, Mzw must equal
 * TYR501's VARINF 1, 2, 6 bit for bit, else the row fails.
 */
static int sti_wheel_open(job *j)
{
    static const double normal[3] = {0.0, 0.0, 1.0}, spin0[3] = {0.0, 0.0, 0.0};
    workload sw = *j->w;
    job s;
    size_t n = j->pts->n;
    int bad = 0;
    memset(&s, 0, sizeof s);
    sw.kind = K_STI;
    s.w = &sw;
    s.pts = j->pts;
    if (sti_open(&s) != 0 || s.nvars < 60 || !(j->sti_in = calloc(n, sizeof *j->sti_in))) {
        sti_close(&s);
        return -1;
    }
    memset(&j->sti_opt, 0, sizeof j->sti_opt);
    for (size_t i = 0; i < n && !bad; i++) {
        const sti_point *q = &s.sti_pts[i];
        double f[3], m[3], road_point[3] = {q->dis[0], q->dis[1], 0.0};
        mfmc_sti_kinematics k;
        mfmc_wheel_input *in = &j->sti_in[i];
        mfmc_result r;
        int ierr = 0;
        sti_call(&s, MFMC_STI_NORMAL, q, f, m, &ierr);
        j->sti_opt.model = (mfmc_model)(int)s.varinf[MFMC_STI_V_MODEL];
        if (ierr >= 2 || mfmc_sti_kinematics_compute(q->dis, q->tramat, q->vel, spin0,
                                                     q->omegar, road_point, normal,
                                                     &k) != MFMC_OK) {
            bad = 1;
            break;
        }
        in->h = k.h;
        in->dhdt = k.dhdt;
        in->gamma = k.gamma;
        in->vx = k.vx;
        in->vy = k.vy;
        in->omega = k.omega;
        in->transient = s.varinf[MFMC_STI_V_TRANSIENT] != 0.0;
        bad = mfmc_eval_wheel(j->tyre, &j->sti_opt, in, &r) > MFMC_WARNING ||
              r.fx != s.varinf[MFMC_STI_V_FXW] || r.fy != s.varinf[MFMC_STI_V_FYW] ||
              r.mz != s.varinf[MFMC_STI_V_MZW];
    }
    sti_close(&s);
    if (bad)
        fprintf(stderr, "mfmc_bench: %s: mfmc_eval_wheel does not reproduce TYR501 at the "
                "benchmark's points\n", j->w->path);
    return bad ? -1 : 0;
}
#endif

static int job_open(job *j)
{
    char err[512];
    const workload *w = j->w;
    size_t n = j->pts->n;
    if (w->kind == K_TIR_LOAD)
        return 0;
    if (w->kind == K_TIR_PARSE) {
        j->text = read_file(w->path, &j->text_len);
        return j->text ? 0 : -1;
    }
    if (w->kind == K_STI) {
#ifdef MFMC_BENCH_HAVE_STI
        return sti_open(j);
#else
        return -1;
#endif
    }
    if (mfmc_tyre_load(w->path, NULL, &j->tyre, err, sizeof err) > MFMC_WARNING) {
        fprintf(stderr, "mfmc_bench: %s\n", err);
        return -1;
    }
    if (w->kind == K_STI_WHEEL) {
#ifdef MFMC_BENCH_HAVE_STI
        return sti_wheel_open(j);
#else
        return -1;
#endif
    }
    if (w->kind == K_WHEEL_ROAD) {
        /* the wheel-level points over an OpenCRG road (x 1 ... 9 m, y within +-0.4 m): the
         * centre h[i] above the road below it, camber about the heading +x */
        const points *p = j->pts;
        if (mfmc_road_open(w->iswtch ? MFMC_BENCH_ROAD_SMOOTH : MFMC_BENCH_ROAD_ROUGH,
                           MFMC_ROAD_SMOOTH, NULL, &j->road, err,
                           sizeof err) > MFMC_WARNING ||
            !(j->road_in = calloc(n, sizeof *j->road_in))) {
            fprintf(stderr, "mfmc_bench: %s\n", err);
            return -1;
        }
        for (size_t i = 0; i < n; i++) {
            mfmc_road_wheel_input *in = &j->road_in[i];
            mfmc_road_point rp;
            double x = 1.0 + 8.0 * (double)i / (double)n, y = 0.4 * sin((double)i);
            (void)mfmc_road_eval(j->road, x, y, &rp);
            in->centre[0] = x;
            in->centre[1] = y;
            in->centre[2] = rp.z + p->h[i];
            in->spin_axis[1] = cos(p->gamma[i]);
            in->spin_axis[2] = sin(p->gamma[i]);
            in->velocity[0] = p->vx[i];
            in->velocity[1] = p->vy[i];
            in->velocity[2] = p->dhdt[i];
            in->omega = p->omega[i];
        }
        return 0;
    }
    if (w->kind == K_STEADY_BATCH || w->kind == K_WHEEL_BATCH) {
        j->col = calloc(MFMC_FIELD_COUNT, sizeof *j->col);
        j->col_base = calloc(MFMC_FIELD_COUNT, sizeof *j->col_base);
        j->status = malloc(n * sizeof(int));
        if (!j->col || !j->col_base || !j->status)
            return -1;
        for (int f = 0; f < MFMC_FIELD_COUNT; f++)
            if (!(j->col[f] = array_alloc(n, w->layout, &j->col_base[f])))
                return -1;
    }
    return 0;
}

static void job_close(job *j)
{
    if (j->col_base)
        for (int f = 0; f < MFMC_FIELD_COUNT; f++)
            free(j->col_base[f]);
    free(j->col);
    free(j->col_base);
    free(j->status);
    free(j->text);
    free(j->road_in);
    free(j->sti_in);
    mfmc_road_free(&j->road);
    mfmc_tyre_free(&j->tyre);
#ifdef MFMC_BENCH_HAVE_STI
    if (j->w->kind == K_STI)
        sti_close(j);
#endif
}

/* One pass of the workload over the points; returns the number of evaluations. */
static size_t job_pass(job *j)
{
    const points *p = j->pts;
    const workload *w = j->w;
    double acc = 0.0;
    size_t n = p->n;
    mfmc_result r;

    switch (w->kind) {
    case K_STEADY:
        for (size_t i = 0; i < n; i++) {
            mfmc_steady_input in = {0};
            in.fz = p->fz[i];
            in.kappa = p->kappa[i];
            in.alpha = p->alpha[i];
            in.gamma = p->gamma[i];
            in.vx = p->vx[i];
            if (mfmc_eval_steady(j->tyre, &w->opt, &in, &r) > MFMC_WARNING)
                j->failed = 1;
            acc += r.fy;
        }
        break;
    case K_WHEEL:
        for (size_t i = 0; i < n; i++) {
            mfmc_wheel_input in = {0};
            in.h = p->h[i];
            in.dhdt = p->dhdt[i];
            in.gamma = p->gamma[i];
            in.vx = p->vx[i];
            in.vy = p->vy[i];
            in.omega = p->omega[i];
            if (mfmc_eval_wheel(j->tyre, &w->opt, &in, &r) > MFMC_WARNING)
                j->failed = 1;
            acc += r.fy;
        }
        break;
    case K_STI_WHEEL:
        for (size_t i = 0; i < n; i++) {
            if (mfmc_eval_wheel(j->tyre, &j->sti_opt, &j->sti_in[i], &r) > MFMC_WARNING)
                j->failed = 1;
            acc += r.fy;
        }
        break;
    case K_WHEEL_ROAD:
        for (size_t i = 0; i < n; i++) {
            if (mfmc_eval_wheel_road(j->tyre, j->road, &w->opt, &j->road_in[i], NULL, &r) >
                MFMC_WARNING)
                j->failed = 1;
            acc += r.fy;
        }
        break;
    case K_STEADY_BATCH: {
        mfmc_steady_batch in = {0};
        mfmc_batch_out out;
        memset(&out, 0, sizeof out);
        in.fz = p->fz;
        in.kappa = p->kappa;
        in.alpha = p->alpha;
        in.gamma = p->gamma;
        in.vx = p->vx;
        for (int f = 0; f < MFMC_FIELD_COUNT; f++)
            out.field[f] = j->col[f];
        out.status = j->status;
        if (mfmc_eval_steady_batch(j->tyre, &w->opt, n, &in, &out, NULL) > MFMC_WARNING)
            j->failed = 1;
        acc += j->col[MFMC_FIELD_FY][n / 2];
        break;
    }
    case K_WHEEL_BATCH: {
        mfmc_wheel_batch in = {0};
        mfmc_batch_out out;
        memset(&out, 0, sizeof out);
        in.h = p->h;
        in.dhdt = p->dhdt;
        in.gamma = p->gamma;
        in.vx = p->vx;
        in.vy = p->vy;
        in.omega = p->omega;
        for (int f = 0; f < MFMC_FIELD_COUNT; f++)
            out.field[f] = j->col[f];
        out.status = j->status;
        if (mfmc_eval_wheel_batch(j->tyre, &w->opt, n, &in, &out, NULL) > MFMC_WARNING)
            j->failed = 1;
        acc += j->col[MFMC_FIELD_FY][n / 2];
        break;
    }
    case K_STI:
#ifdef MFMC_BENCH_HAVE_STI
        for (size_t i = 0; i < n; i++) {
            double f[3], m[3];
            int ierr = 0;
            sti_call(j, MFMC_STI_NORMAL, &j->sti_pts[i], f, m, &ierr);
            if (ierr >= 2)
                j->failed = 1;
            acc += f[1];
        }
#endif
        break;
    case K_TIR_LOAD:
        /* a property file is loaded a few times per simulation: 1 load per 1000 points */
        n = n / 1000 > 0 ? n / 1000 : 1;
        for (size_t i = 0; i < n; i++) {
            mfmc_tyre *t = NULL;
            if (mfmc_tyre_load(w->path, NULL, &t, NULL, 0) > MFMC_WARNING)
                j->failed = 1;
            mfmc_tyre_free(&t);
        }
        break;
    case K_TIR_PARSE:
        n = n / 1000 > 0 ? n / 1000 : 1;
        for (size_t i = 0; i < n; i++) {
            mfmc_params par;
            if (mfmc_tir_parse(j->text, j->text_len, w->path, &par, NULL) != MFMC_OK)
                j->failed = 1;
            acc += par.FNOMIN;
        }
        break;
    default:
        break;
    }
    sink = acc;
    return n;
}

static void *thread_main(void *arg)
{
    job *j = arg;
    for (int r = 0; r < j->reps; r++) {
        double t0, c0, c1;
        pthread_barrier_wait(j->start);
        t0 = now();
        c0 = cpu_now();
        for (int k = 0; k < j->passes; k++)
            job_pass(j);
        c1 = cpu_now();
        pthread_barrier_wait(j->stop);
        if (j->times) {
            j->times[r] = now() - t0;
            j->cpu_times[r] = c1 - c0;
        }
    }
    return NULL;
}

typedef struct measurement {
    double median, lo, hi; /* evaluations per second of wall time, all threads */
    double cpu;            /* evaluations per CPU second of one thread (median) */
    int ok;
} measurement;

/* Run workload w on nthreads threads (one handle each), reps times; evaluations per
 * second of all threads together, median over the repetitions. */
static measurement measure(const workload *w, const points *pts, int nthreads, int reps)
{
    measurement m = {0.0, 0.0, 0.0, 0.0, 0};
    job *jobs = calloc((size_t)nthreads, sizeof *jobs);
    pthread_t *tid = calloc((size_t)nthreads, sizeof *tid);
    double *times = calloc((size_t)reps, sizeof *times);
    double *cpu_times = calloc((size_t)reps, sizeof *cpu_times);
    pthread_barrier_t start, stop;
    size_t per_pass = 0;
    int opened = 0, failed = 0;

    if (!jobs || !tid || !times || !cpu_times)
        goto done;
    pthread_barrier_init(&start, NULL, (unsigned)nthreads);
    pthread_barrier_init(&stop, NULL, (unsigned)nthreads);
    for (int k = 0; k < nthreads; k++) {
        jobs[k].w = w;
        jobs[k].pts = pts;
        jobs[k].start = &start;
        jobs[k].stop = &stop;
        jobs[k].reps = reps;
        jobs[k].passes = pts->n >= 20000 ? 1 : (int)(20000 / pts->n);
        jobs[k].times = k == 0 ? times : NULL;
        jobs[k].cpu_times = k == 0 ? cpu_times : NULL;
        if (job_open(&jobs[k]) != 0)
            failed = 1;
        opened = k + 1;
    }
    if (!failed) {
        /* warm-up pass (caches, page faults), then the timed repetitions */
        per_pass = job_pass(&jobs[0]) * (size_t)jobs[0].passes;
        for (int k = 1; k < nthreads; k++)
            pthread_create(&tid[k], NULL, thread_main, &jobs[k]);
        thread_main(&jobs[0]);
        for (int k = 1; k < nthreads; k++)
            pthread_join(tid[k], NULL);
        for (int k = 0; k < nthreads; k++)
            failed |= jobs[k].failed;
    }
    for (int k = 0; k < opened; k++)
        job_close(&jobs[k]);
    pthread_barrier_destroy(&start);
    pthread_barrier_destroy(&stop);
    if (!failed) {
        for (int r = 0; r < reps; r++) {
            times[r] = (double)per_pass * nthreads / times[r];
            cpu_times[r] = cpu_times[r] > 0.0 ? (double)per_pass / cpu_times[r] : 0.0;
        }
        m.cpu = median(cpu_times, reps);
        m.median = median(times, reps);
        m.lo = times[0];
        m.hi = times[reps - 1];
        m.ok = 1;
    }
done:
    free(jobs);
    free(tid);
    free(times);
    free(cpu_times);
    return m;
}

/* base: the measurement the ratio is taken against (ok = 0: no ratio).  A ratio to another
 * workload is one of CPU time per evaluation (one thread each, the same run), which other
 * processes on the machine do not distort as they distort wall time; the all-core row's
 * ratio to its own one-core row is one of wall time (what the extra cores deliver). */
static void print_row(const char *name, int threads, measurement m, measurement base,
                      const char *base_name)
{
    if (!m.ok) {
        printf("%-44s %3d  failed or unavailable\n", name, threads);
        return;
    }
    printf("%-44s %3d  %10.3f  %8.1f  %9.3f  (%.3f .. %.3f)", name, threads,
           m.median * 1e-6, 1e9 / m.median * threads, m.cpu * 1e-6, m.lo * 1e-6,
           m.hi * 1e-6);
    if (base.ok && threads > 1 && base.median > 0.0)
        printf("  x%.2f vs %s (wall)", m.median / base.median, base_name);
    else if (base.ok && base.cpu > 0.0)
        printf("  x%.2f vs %s (cpu)", m.cpu / base.cpu, base_name);
    printf("\n");
}

static int file_exists(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (f)
        fclose(f);
    return f != NULL;
}

static int callgrind_workload(const char *path, long n)
{
    mfmc_tyre *t = NULL;
    mfmc_params par;
    points p;
    mfmc_options opt = {0};
    double acc = 0.0;
    char err[512];
    if (mfmc_tyre_load(path, NULL, &t, err, sizeof err) > MFMC_WARNING) {
        fprintf(stderr, "mfmc_bench: %s\n", err);
        return 1;
    }
    par = *mfmc_tyre_params(t);
    if (points_make(&p, (size_t)n, &par, 5.0 * DEG, L_MALLOC) != 0)
        return 1;
    opt.model = MFMC_MODEL_STANDARD;
    opt.use_mode = 111;
    for (long i = 0; i < n; i++) {
        mfmc_steady_input in = {0};
        mfmc_result r;
        in.fz = p.fz[i];
        in.kappa = p.kappa[i];
        in.alpha = p.alpha[i];
        in.gamma = p.gamma[i];
        in.vx = p.vx[i];
        mfmc_eval_steady(t, &opt, &in, &r);
        acc += r.fy;
    }
    sink = acc;
    printf("%ld evaluations\n", n);
    points_free(&p);
    mfmc_tyre_free(&t);
    return 0;
}

#ifdef MFMC_BENCH_HAVE_STI
/* --callgrind-sti FILE N: exactly N TYR501 calls (JOBFLG 0, the file's mode) over the
 * benchmark's points after INQUIRE and INIT, for instruction counting: callgrind_annotate
 * --inclusive=yes gives TYR501's cost and that of mfmc_eval_wheel inside it. */
static int callgrind_sti(const char *path, long n)
{
    static const workload w = {"callgrind STI", NULL, K_STI, {0}, 5.0 * DEG, 0, 0, L_MALLOC};
    workload wl = w;
    mfmc_tyre *t = NULL;
    mfmc_params par;
    points p;
    job j;
    double f[3], m[3], acc = 0.0;
    int ierr = 0, bad = 0;
    char err[512];
    if (n < 1 || mfmc_tyre_load(path, NULL, &t, err, sizeof err) > MFMC_WARNING) {
        fprintf(stderr, "mfmc_bench: %s\n", n < 1 ? "N must be positive" : err);
        return 1;
    }
    par = *mfmc_tyre_params(t);
    mfmc_tyre_free(&t);
    wl.path = path;
    wl.gamma_max = par.FITTYP == 97.0 ? 50.0 * DEG : 5.0 * DEG;
    if (points_make(&p, (size_t)n, &par, wl.gamma_max, L_MALLOC) != 0)
        return 1;
    memset(&j, 0, sizeof j);
    j.w = &wl;
    j.pts = &p;
    if (sti_open(&j) != 0) {
        fprintf(stderr, "mfmc_bench: TYR501 INIT failed for %s\n", path);
        return 1;
    }
    uint64_t hash = 0;
    for (long i = 0; i < n; i++) {
        sti_call(&j, MFMC_STI_NORMAL, &j.sti_pts[i], f, m, &ierr);
        bad += ierr >= 2;
        acc += f[1];
        /* a hash of every output bit, to compare builds (same points, same doubles) */
        for (int k = 0; k < 3 + 3 + j.nvars; k++) {
            const double *v = k < 3 ? f + k : k < 6 ? m + (k - 3) : j.varinf + (k - 6);
            uint64_t u;
            memcpy(&u, v, sizeof u);
            hash = (hash ^ u) * 0x100000001B3u;
        }
    }
    sti_close(&j);
    sink = acc;
    printf("%ld TYR501 calls, %d failed, outputs hash %016llx\n", n, bad,
           (unsigned long long)hash);
    points_free(&p);
    return bad != 0;
}
#endif

int main(int argc, char **argv)
{
    settings s = {9, 20000, 0, NULL};
    char mf52[1024], mf61[1024], mf62[1024], front[1024];
    long ncpu = sysconf(_SC_NPROCESSORS_ONLN);

    snprintf(mf52, sizeof mf52, "%s/tir/MagicFormula52_Parameters.tir", MFMC_TEST_DATA_DIR);
    snprintf(mf61, sizeof mf61, "%s/tir/MagicFormula61_Parameters.tir", MFMC_TEST_DATA_DIR);
    snprintf(mf62, sizeof mf62, "%s/tir/MagicFormula62_Parameters.tir", MFMC_TEST_DATA_DIR);
    snprintf(front, sizeof front, "%s/front_120_70_ZR17.tir", MFMC_DATA_DIR);
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--reps") && i + 1 < argc)
            s.reps = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--points") && i + 1 < argc)
            s.points = (size_t)atol(argv[++i]);
        else if (!strcmp(argv[i], "--threads") && i + 1 < argc)
            s.threads = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--only") && i + 1 < argc)
            s.only = argv[++i];
        else if (!strcmp(argv[i], "--quick")) {
            s.reps = 3;
            s.points = 4000;
        } else if (!strcmp(argv[i], "--callgrind-workload") && i + 1 < argc)
            return callgrind_workload(mf61, atol(argv[++i]));
#ifdef MFMC_BENCH_HAVE_STI
        else if (!strcmp(argv[i], "--callgrind-sti") && i + 2 < argc) {
            const char *f = argv[i + 1];
            return callgrind_sti(!strcmp(f, "mf61") ? mf61 : !strcmp(f, "front") ? front : f,
                                 atol(argv[i + 2]));
        }
#endif
        else {
            fprintf(stderr, "usage: mfmc_bench [--reps N] [--points N] [--threads N] "
                            "[--quick] [--only TEXT] [--callgrind-workload N] "
                            "[--callgrind-sti mf61|front|FILE N]\n");
            return 2;
        }
    }
    if (s.reps < 1)
        s.reps = 1;
    if (s.points < 1000)
        s.points = 1000;
    if (s.threads < 1)
        s.threads = ncpu > 0 ? (int)ncpu : 1;

    {
        const mfmc_options std111 = {.model = MFMC_MODEL_STANDARD, .use_mode = 111};
        const mfmc_options leg111 = {.model = MFMC_MODEL_LEGACY, .use_mode = 111};
        const mfmc_options legacy = {.model = MFMC_MODEL_LEGACY};
        const mfmc_options improved = {.model = MFMC_MODEL_IMPROVED};
        const mfmc_options none = {.model = 0};
        /* base: the name of the earlier row whose single-core measurement is the ratio's
         * baseline (NULL: none); npoints 0 = --points */
#define ROW(name, path, kind, opt, gmax, isw, np, lay, base, all)                            \
    {{name, path, kind, opt, gmax, isw, np, lay}, base, all}
#define SC611 "MF 6.1 steady, scalar (standard, 111)"
#define WH611 "MF 6.1 wheel,  scalar (standard, 111)"
        struct {
            workload w;
            const char *base;
            int all_cores;
        } list[] = {
            ROW(SC611, mf61, K_STEADY, std111, 5 * DEG, 0, 0, L_MALLOC, NULL, 1),
            ROW("MF 6.1 steady, batch  (standard, 111)", mf61, K_STEADY_BATCH, std111, 5 * DEG,
                0, 0, L_MALLOC, SC611, 1),
            ROW("MF 6.1 steady, batch, odd offsets", mf61, K_STEADY_BATCH, std111, 5 * DEG, 0, 0,
                L_ODD, SC611, 0),
            ROW("MF 6.1 steady, scalar, N = 100", mf61, K_STEADY, std111, 5 * DEG, 0, 100,
                L_MALLOC, NULL, 0),
            ROW("MF 6.1 steady, batch, N = 100", mf61, K_STEADY_BATCH, std111, 5 * DEG, 0, 100,
                L_MALLOC, "MF 6.1 steady, scalar, N = 100", 0),
            ROW("MF 6.1 steady, batch, N = 100, odd offsets", mf61, K_STEADY_BATCH, std111,
                5 * DEG, 0, 100, L_ODD, "MF 6.1 steady, scalar, N = 100", 0),
            ROW("MF 6.1 steady, scalar, N = 1e6", mf61, K_STEADY, std111, 5 * DEG, 0, 1000000,
                L_MALLOC, NULL, 0),
            ROW("MF 6.1 steady, batch, N = 1e6", mf61, K_STEADY_BATCH, std111, 5 * DEG, 0,
                1000000, L_MALLOC, "MF 6.1 steady, scalar, N = 1e6", 0),
            ROW("MF 6.1 steady, batch, N = 1e6, odd offsets", mf61, K_STEADY_BATCH, std111,
                5 * DEG, 0, 1000000, L_ODD, "MF 6.1 steady, scalar, N = 1e6", 0),
            ROW(WH611, mf61, K_WHEEL, std111, 5 * DEG, 0, 0, L_MALLOC, NULL, 0),
            ROW("MF 6.1 wheel,  batch  (standard, 111)", mf61, K_WHEEL_BATCH, std111, 5 * DEG,
                0, 0, L_MALLOC, WH611, 0),
            ROW("MF 6.1 wheel,  batch, odd offsets", mf61, K_WHEEL_BATCH, std111, 5 * DEG, 0, 0,
                L_ODD, WH611, 0),
            ROW("MF 6.1 steady, scalar (legacy, 111)", mf61, K_STEADY, leg111, 5 * DEG, 0, 0,
                L_MALLOC, NULL, 0),
            ROW("MF 6.1 wheel,  scalar (legacy, 111)", mf61, K_WHEEL, leg111, 5 * DEG, 0, 0,
                L_MALLOC, NULL, 0),
            ROW("MF 5.2 steady, scalar (standard, 111)", mf52, K_STEADY, std111, 5 * DEG, 0, 0,
                L_MALLOC, NULL, 0),
            ROW("MF 6.2 steady, scalar (standard, 111)", mf62, K_STEADY, std111, 5 * DEG, 0, 0,
                L_MALLOC, NULL, 0),
            ROW("MC 97 steady, scalar (legacy)", front, K_STEADY, legacy, 50 * DEG, 0, 0,
                L_MALLOC, NULL, 0),
            ROW("MC 97 steady, batch  (legacy)", front, K_STEADY_BATCH, legacy, 50 * DEG, 0, 0,
                L_MALLOC, "MC 97 steady, scalar (legacy)", 0),
            ROW("MC 97 steady, scalar (improved)", front, K_STEADY, improved, 50 * DEG, 0, 0,
                L_MALLOC, NULL, 1),
            ROW("MC 97 steady, batch  (improved)", front, K_STEADY_BATCH, improved, 50 * DEG, 0,
                0, L_MALLOC, "MC 97 steady, scalar (improved)", 0),
            ROW("MC 97 wheel,  scalar (legacy)", front, K_WHEEL, legacy, 50 * DEG, 0, 0,
                L_MALLOC, NULL, 0),
            ROW("MC 97 wheel,  scalar (improved)", front, K_WHEEL, improved, 50 * DEG, 0, 0,
                L_MALLOC, NULL, 0),
            ROW("MC 97 wheel,  batch  (improved)", front, K_WHEEL_BATCH, improved, 50 * DEG, 0,
                0, L_MALLOC, "MC 97 wheel,  scalar (improved)", 0),
            /* issue 19's bound: at most 2x the flat-road call (the wheel scalar row) */
            ROW("MC 97 wheel, rough OpenCRG road (improved)", front, K_WHEEL_ROAD, improved,
                50 * DEG, 0, 0, L_MALLOC, "MC 97 wheel,  scalar (improved)", 0),
            ROW("MC 97 wheel, smooth OpenCRG road (improved)", front, K_WHEEL_ROAD, improved,
                50 * DEG, 1, 0, L_MALLOC, "MC 97 wheel,  scalar (improved)", 0),
            /* issue 17's target 4: TYR501 at most 10 % over mfmc_eval_wheel on the states
             * TYR501 itself evaluates (sti_wheel_open) */
            ROW("STI states, mfmc_eval_wheel, MF 6.1", mf61, K_STI_WHEEL, none, 5 * DEG, 0, 0,
                L_MALLOC, NULL, 0),
            ROW("STI TYR501 call, MF 6.1 (file's mode)", mf61, K_STI, none, 5 * DEG, 0, 0,
                L_MALLOC, "STI states, mfmc_eval_wheel, MF 6.1", 1),
            ROW("STI TYR501 call, MF 6.1 (steady, ISWTCH 104)", mf61, K_STI, none, 5 * DEG, 104,
                0, L_MALLOC, NULL, 0),
            ROW("STI states, mfmc_eval_wheel, MC 97", front, K_STI_WHEEL, none, 50 * DEG, 0,
                0, L_MALLOC, NULL, 0),
            ROW("STI TYR501 call, MC 97 (file's mode)", front, K_STI, none, 50 * DEG, 0, 0,
                L_MALLOC, "STI states, mfmc_eval_wheel, MC 97", 0),
            ROW(".tir load (read + parse + create), MF 6.1", mf61, K_TIR_LOAD, none, 0, 0, 0,
                L_MALLOC, NULL, 0),
            ROW(".tir parse from memory, MF 6.1", mf61, K_TIR_PARSE, none, 0, 0, 0, L_MALLOC,
                NULL, 0),
        };
#undef ROW
#undef SC611
#undef WH611
        size_t nl = sizeof list / sizeof list[0];
        measurement single[sizeof list / sizeof list[0]];

        printf("mfmc_bench: libmfmc %s, %d repetitions of %zu points, %d threads for the "
               "all-core rows\n", mfmc_version_string(), s.reps, s.points, s.threads);
        printf("%-44s %3s  %10s  %8s  %9s  %s\n", "workload", "thr", "M evals/s",
               "ns/eval", "M/cpu-s", "(min .. max M/s)  ratio");
        for (size_t k = 0; k < nl; k++) {
            const workload *w = &list[k].w;
            mfmc_tyre *probe = NULL;
            mfmc_params par;
            points pts;
            measurement m, base;
            size_t npts;
            memset(&single[k], 0, sizeof single[k]);
            memset(&base, 0, sizeof base);
            if (s.only && !strstr(w->name, s.only))
                continue;
            if (!file_exists(w->path)) {
                printf("%-44s      skipped: %s not found\n", w->name, w->path);
                continue;
            }
#ifndef MFMC_BENCH_HAVE_STI
            if (w->kind == K_STI) {
                printf("%-44s      skipped: built without the STI shim\n", w->name);
                continue;
            }
#endif
            if (mfmc_tyre_load(w->path, NULL, &probe, NULL, 0) > MFMC_WARNING) {
                printf("%-44s      skipped: %s does not load\n", w->name, w->path);
                continue;
            }
            par = *mfmc_tyre_params(probe);
            mfmc_tyre_free(&probe);
            npts = w->npoints ? w->npoints : s.points;
            if (points_make(&pts, npts, &par, w->gamma_max, w->layout) != 0) {
                fprintf(stderr, "mfmc_bench: out of memory\n");
                return 1;
            }
            /* a million points: a few repetitions are enough (each is long) */
            m = measure(w, &pts, 1, npts >= 1000000 && s.reps > 3 ? 3 : s.reps);
            single[k] = m;
            for (size_t b = 0; list[k].base && b < k; b++)
                if (!strcmp(list[b].w.name, list[k].base))
                    base = single[b];
            /* the STI rows are taken against mfmc_eval_wheel on their own states */
            print_row(w->name, 1, m, base, w->kind == K_STI ? "eval_wheel" : "scalar");
            if (list[k].all_cores && s.threads > 1) {
                m = measure(w, &pts, s.threads, s.reps);
                print_row(w->name, s.threads, m, single[k], "1 core");
            }
            points_free(&pts);
        }
    }
    return 0;
}
