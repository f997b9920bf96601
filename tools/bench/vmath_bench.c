/*
 * vmath_bench.c -- ns per call of the src/core/vmath.h kernels against the C library, in a
 * scalar loop (vectorisation switched off for that loop) and in the loop gcc vectorises.
 * A third column, latency, times a dependent chain x = x0 + d*f(x): every call waits for
 * the previous result, as in the scalar tyre call (D sin(C atan(B x - E (B x - atan(B x)))),
 * where the critical path of a kernel matters more than its throughput.
 * Not a test: the numbers depend on the machine.  Built by tools/bench/CMakeLists.txt at
 * -O3 -march=x86-64-v3 -fno-trapping-math when the compiler is gcc on x86-64.
 *
 *     vmath_bench [n_repeats]
 */
#define _POSIX_C_SOURCE 199309L /* clock_gettime in strict C11 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "vmath.h"

#define N 4096

#if defined(__GNUC__) && !defined(__clang__)
#define SCALAR_LOOP __attribute__((noinline, optimize("no-tree-vectorize")))
#else
#define SCALAR_LOOP __attribute__((noinline))
#endif
#define VECTOR_LOOP __attribute__((noinline))

static double in1[N], in2[N], out1[N], out2[N];

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* one scalar and one vectorisable loop per function */
#define LOOPS(name, expr)                                                                     \
    static SCALAR_LOOP void s_##name(void)                                                   \
    {                                                                                        \
        for (int i = 0; i < N; i++) out1[i] = expr;                                            \
    }                                                                                        \
    static VECTOR_LOOP void v_##name(void)                                                   \
    {                                                                                        \
        for (int i = 0; i < N; i++) out1[i] = expr;                                            \
    }

LOOPS(vm_atan, vm_atan(in1[i]))
LOOPS(atan, atan(in1[i]))
LOOPS(vm_sin, vm_sin(in1[i]))
LOOPS(sin, sin(in1[i]))
LOOPS(vm_cos, vm_cos(in1[i]))
LOOPS(cos, cos(in1[i]))
LOOPS(vm_tan, vm_tan(in1[i]))
LOOPS(tan, tan(in1[i]))
LOOPS(vm_exp, vm_exp(in1[i]))
LOOPS(exp, exp(in1[i]))
LOOPS(vm_log, vm_log(in2[i]))
LOOPS(log, log(in2[i]))
LOOPS(vm_pow, vm_pow(in2[i], in1[i]))
LOOPS(pow, pow(in2[i], in1[i]))

static SCALAR_LOOP void s_vm_sincos(void)
{
    for (int i = 0; i < N; i++) vm_sincos(in1[i], &out1[i], &out2[i]);
}
static VECTOR_LOOP void v_vm_sincos(void)
{
    for (int i = 0; i < N; i++) vm_sincos(in1[i], &out1[i], &out2[i]);
}
static SCALAR_LOOP void s_sincos(void)
{
    for (int i = 0; i < N; i++) { out1[i] = sin(in1[i]); out2[i] = cos(in1[i]); }
}

/* dependent chains: the argument of each call is derived from the previous result; the
 * offsets and scale keep x inside the range of interest (about [x0 - d, x0 + d]) */
#define CHAIN_N 4096
#define CHAIN(name, x0, d, expr)                                                              \
    static SCALAR_LOOP void c_##name(void)                                                   \
    {                                                                                        \
        double x = out2[0] * 0.0 + (x0);                                                     \
        for (int i = 0; i < CHAIN_N; i++) x = (x0) + (d)*(expr);                             \
        out1[0] = x;                                                                         \
    }

CHAIN(vm_atan, 1.3, 0.5, vm_atan(x))
CHAIN(atan, 1.3, 0.5, atan(x))
CHAIN(vm_sin, 1.3, 0.5, vm_sin(x))
CHAIN(sin, 1.3, 0.5, sin(x))
CHAIN(vm_cos, 1.3, 0.5, vm_cos(x))
CHAIN(cos, 1.3, 0.5, cos(x))
CHAIN(vm_tan, 0.3, 0.5, vm_tan(x))
CHAIN(tan, 0.3, 0.5, tan(x))
CHAIN(vm_exp, 0.3, 0.2, vm_exp(x))
CHAIN(exp, 0.3, 0.2, exp(x))
CHAIN(vm_log, 2.0, 0.5, vm_log(x))
CHAIN(log, 2.0, 0.5, log(x))
CHAIN(vm_pow, 2.0, 0.3, vm_pow(x, 1.7))
CHAIN(pow, 2.0, 0.3, pow(x, 1.7))
static SCALAR_LOOP void c_vm_sincos(void)
{
    double x = out2[0] * 0.0 + 1.3;
    for (int i = 0; i < CHAIN_N; i++) {
        double s, c;
        vm_sincos(x, &s, &c);
        x = 1.3 + 0.3*(s + c);
    }
    out1[0] = x;
}
static SCALAR_LOOP void c_sincos(void)
{
    double x = out2[0] * 0.0 + 1.3;
    for (int i = 0; i < CHAIN_N; i++) x = 1.3 + 0.3*(sin(x) + cos(x));
    out1[0] = x;
}
/* the shape of the Magic Formula: D sin(C atan(B x - E (B x - atan(B x)))), with the sine
 * and arctangent SIN, ATAN */
#define MF_CHAIN(name, SIN, ATAN)                                                       \
    static SCALAR_LOOP void name(void)                                                  \
    {                                                                                   \
        double x = out2[0] * 0.0 + 0.1;                                                 \
        for (int i = 0; i < CHAIN_N; i++) {                                             \
            double bx = 10.0*x;                                                         \
            x = 0.1 + 0.05*SIN(1.6*ATAN(bx - 0.3*(bx - ATAN(bx))));                     \
        }                                                                               \
        out1[0] = x;                                                                    \
    }
MF_CHAIN(c_vm_mf, vm_sin, vm_atan)
MF_CHAIN(c_mf, sin, atan)

static double time_loop(void (*f)(void), int reps)
{
    double best = 1e30;
    for (int r = 0; r < 5; r++) {
        double t0 = now();
        for (int k = 0; k < reps; k++) f();
        double t = (now() - t0) / ((double)reps * N) * 1e9;
        if (t < best) best = t;
    }
    return best;
}

int main(int argc, char **argv)
{
    int reps = argc > 1 ? atoi(argv[1]) : 200;
    if (reps < 1) reps = 1;
    srand(1);
    for (int i = 0; i < N; i++) {
        double u = (double)rand() / RAND_MAX;
        in1[i] = (u - 0.5) * 8.0;         /* atan, sin, cos, tan, exp; pow's exponent */
        in2[i] = 0.01 + u * 10.0;          /* log, pow's base */
    }
    struct {
        const char *name;
        void (*vs)(void), (*vv)(void), (*ls)(void), (*lv)(void), (*vc)(void), (*lc)(void);
    } t[] = {
        {"atan", s_vm_atan, v_vm_atan, s_atan, v_atan, c_vm_atan, c_atan},
        {"sin", s_vm_sin, v_vm_sin, s_sin, v_sin, c_vm_sin, c_sin},
        {"cos", s_vm_cos, v_vm_cos, s_cos, v_cos, c_vm_cos, c_cos},
        {"sincos", s_vm_sincos, v_vm_sincos, s_sincos, s_sincos, c_vm_sincos, c_sincos},
        {"tan", s_vm_tan, v_vm_tan, s_tan, v_tan, c_vm_tan, c_tan},
        {"exp", s_vm_exp, v_vm_exp, s_exp, v_exp, c_vm_exp, c_exp},
        {"log", s_vm_log, v_vm_log, s_log, v_log, c_vm_log, c_log},
        {"pow", s_vm_pow, v_vm_pow, s_pow, v_pow, c_vm_pow, c_pow},
        {"mf", NULL, NULL, NULL, NULL, c_vm_mf, c_mf},
    };
    printf("ns per call, %d values in [-4, 4] (log, pow base: [0.01, 10]), best of 5;\n"
           "latency: ns per call of a dependent chain (mf: per D sin(C atan(Bx - E(Bx - atan Bx))))\n",
           N);
    printf("%-8s %10s %10s %10s %9s %11s %11s %9s\n", "function", "vm scalar", "vm vector",
           "libm", "speed-up", "vm latency", "libm lat.", "lat. x");
    for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
        double vl = time_loop(t[i].vc, reps), ll = time_loop(t[i].lc, reps);
        if (!t[i].vs) {
            printf("%-8s %10s %10s %10s %9s %11.2f %11.2f %8.2fx\n", t[i].name, "", "", "", "",
                   vl, ll, ll / vl);
            continue;
        }
        double a = time_loop(t[i].vs, reps), b = time_loop(t[i].vv, reps);
        double c = time_loop(t[i].ls, reps), d = time_loop(t[i].lv, reps);
        double lib = c < d ? c : d;
        printf("%-8s %10.2f %10.2f %10.2f %8.1fx %11.2f %11.2f %8.2fx\n", t[i].name, a, b, lib,
               lib / b, vl, ll, ll / vl);
    }
    return 0;
}
