/*
 * vmath_bench.c -- ns per call of the src/core/vmath.h kernels against the C library, in a
 * scalar loop (vectorisation switched off for that loop) and in the loop gcc vectorises.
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
    struct { const char *name; void (*vs)(void), (*vv)(void), (*ls)(void), (*lv)(void); } t[] = {
        {"atan", s_vm_atan, v_vm_atan, s_atan, v_atan},
        {"sin", s_vm_sin, v_vm_sin, s_sin, v_sin},
        {"cos", s_vm_cos, v_vm_cos, s_cos, v_cos},
        {"sincos", s_vm_sincos, v_vm_sincos, s_sincos, s_sincos},
        {"tan", s_vm_tan, v_vm_tan, s_tan, v_tan},
        {"exp", s_vm_exp, v_vm_exp, s_exp, v_exp},
        {"log", s_vm_log, v_vm_log, s_log, v_log},
        {"pow", s_vm_pow, v_vm_pow, s_pow, v_pow},
    };
    printf("ns per call, %d values in [-4, 4] (log, pow base: [0.01, 10]), best of 5\n", N);
    printf("%-8s %12s %12s %12s %12s\n", "function", "vm scalar", "vm vector", "libm", "speed-up");
    for (size_t i = 0; i < sizeof t / sizeof t[0]; i++) {
        double a = time_loop(t[i].vs, reps), b = time_loop(t[i].vv, reps);
        double c = time_loop(t[i].ls, reps), d = time_loop(t[i].lv, reps);
        double lib = c < d ? c : d;
        printf("%-8s %12.2f %12.2f %12.2f %11.1fx\n", t[i].name, a, b, lib, lib / b);
    }
    return 0;
}
