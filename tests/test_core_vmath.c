/*
 * test_core_vmath.c -- accuracy and special values of the kernels in src/core/vmath.h.
 *
 * Each row samples one function densely over a range (or checks one special input) and
 * measures the largest error in ulps against a long double reference (x87 extended: its
 * 64-bit significand makes the measured error exact to about 0.001 ulp).  The table printed
 * on stdout is the accuracy statement quoted in vmath.h.
 *
 * The same file, compiled with other macros, is also
 *   -DVMATH_PROBE=<fn>  a loop y[i] = fn(x[i]) for the vectorisation check (tests/vmath.cmake)
 *   -DVMATH_DUMP        a program that writes every kernel's results on fixed inputs to a
 *                       file; built once at -O0 and once vectorised at -O3 -march=x86-64-v3
 *                       -mfma, the two files must be identical (tests/vmath.cmake).
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "vmath.h"

/* ---- functions under test ------------------------------------------------------------------ */

enum { F_ATAN, F_SIN, F_COS, F_SINCOS_S, F_SINCOS_C, F_TAN, F_EXP, F_LOG, F_POW, F_CBRT, F_COUNT };

static const char *const fname[F_COUNT] = {"atan", "sin", "cos", "sincos.s", "sincos.c",
                                           "tan", "exp", "log", "pow", "cbrt"};

#if defined(VMATH_PROBE)

/* One loop per compilation, so each -fopt-info line belongs to one function:
 * VMATH_PROBE is vm_atan, vm_sin, ..., vm_pow, or vm_sincos. */
#define VM_SINCOS_PROBE_ 1
#define VM_POW_PROBE_ 2
#define VM_KIND_(f) f##_PROBE_
#define VM_KIND(f) VM_KIND_(f)
#define vm_sincos_PROBE_ VM_SINCOS_PROBE_
#define vm_pow_PROBE_ VM_POW_PROBE_
void vmath_probe(const double *restrict x, const double *restrict y, double *restrict o,
                 double *restrict o2, int n);
void vmath_probe(const double *restrict x, const double *restrict y, double *restrict o,
                 double *restrict o2, int n)
{
    (void)y;
    (void)o2;
    for (int i = 0; i < n; i++) {
#if VM_KIND(VMATH_PROBE) == VM_POW_PROBE_
        o[i] = vm_pow(x[i], y[i]);
#elif VM_KIND(VMATH_PROBE) == VM_SINCOS_PROBE_
        vm_sincos(x[i], &o[i], &o2[i]);
#else
        o[i] = VMATH_PROBE(x[i]);
#endif
    }
}

#else

/* ---- deterministic inputs ------------------------------------------------------------------ */

static uint64_t rng_state;

static uint64_t rng(void) /* splitmix64 */
{
    uint64_t z = (rng_state += 0x9e3779b97f4a7c15u);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

static double rng_unit(void) { return (double)(rng() >> 11) * 0x1p-53; }

static double as_double(uint64_t u)
{
    double x;
    memcpy(&x, &u, sizeof x);
    return x;
}

#if defined(VMATH_DUMP)

/* ---- the bit-identity dump ----------------------------------------------------------------- */

#define DUMP_N 4096

static double in_x[DUMP_N], in_y[DUMP_N], out[F_COUNT][DUMP_N];

/* "dump OUT": write the results to OUT.  "dump OUT SCALAR" (the vectorised build): compare
 * with the scalar build's file and name the first difference. */
int main(int argc, char **argv)
{
    if (argc != 2 && argc != 3) return 2;
#if defined(VMATH_DUMP_NEEDS_AVX2)
    if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) {
        printf("no AVX2/FMA on this CPU: skipped\n");
        return 77;
    }
#endif
    rng_state = 12345;
    for (int i = 0; i < DUMP_N; i++) {
        /* a mix of random bit patterns (every exponent, NaN, Inf) and moderate values */
        int k = i % 4;
        in_x[i] = k == 0 ? as_double(rng()) : k == 1 ? (rng_unit() - 0.5) * 20.0
                : k == 2 ? (rng_unit() - 0.5) * 2e6 : rng_unit() * 2.0;
        in_y[i] = (i % 3) == 0 ? as_double(rng()) : (rng_unit() - 0.5) * 40.0;
    }
    for (int f = 0; f < F_COUNT; f++)
        for (int i = 0; i < DUMP_N; i++) out[f][i] = 0.0;
    /* each loop is the shape the batch API uses: it is what gcc vectorises at -O3 */
    for (int i = 0; i < DUMP_N; i++) out[F_ATAN][i] = vm_atan(in_x[i]);
    for (int i = 0; i < DUMP_N; i++) out[F_SIN][i] = vm_sin(in_x[i]);
    for (int i = 0; i < DUMP_N; i++) out[F_COS][i] = vm_cos(in_x[i]);
    for (int i = 0; i < DUMP_N; i++) vm_sincos(in_x[i], &out[F_SINCOS_S][i], &out[F_SINCOS_C][i]);
    for (int i = 0; i < DUMP_N; i++) out[F_TAN][i] = vm_tan(in_x[i]);
    for (int i = 0; i < DUMP_N; i++) out[F_EXP][i] = vm_exp(in_x[i] * 0.01);
    for (int i = 0; i < DUMP_N; i++) out[F_LOG][i] = vm_log(in_x[i]);
    for (int i = 0; i < DUMP_N; i++) out[F_POW][i] = vm_pow(fabs(in_x[i]), in_y[i]);
    for (int i = 0; i < DUMP_N; i++) out[F_CBRT][i] = vm_cbrt(in_x[i]);
    if (argc == 2) {
        FILE *fp = fopen(argv[1], "wb");
        if (!fp) return 2;
        size_t w = fwrite(out, sizeof out[0][0], (size_t)F_COUNT * DUMP_N, fp);
        return (fclose(fp) == 0 && w == (size_t)F_COUNT * DUMP_N) ? 0 : 2;
    }
    static double want[F_COUNT][DUMP_N];
    FILE *fp = fopen(argv[2], "rb");
    if (!fp) return 2;
    size_t got = fread(want, sizeof want[0][0], (size_t)F_COUNT * DUMP_N, fp);
    fclose(fp);
    if (got != (size_t)F_COUNT * DUMP_N) return 2;
    long diffs = 0;
    for (int f = 0; f < F_COUNT; f++)
        for (int i = 0; i < DUMP_N; i++)
            if (memcmp(&out[f][i], &want[f][i], sizeof out[f][i]) != 0) {
                if (diffs++ < 10)
                    printf("%s(%a, %a): vectorised %a, scalar %a\n", fname[f], in_x[i], in_y[i],
                           out[f][i], want[f][i]);
            }
    printf("%ld of %d results differ\n", diffs, F_COUNT * DUMP_N);
    return diffs == 0 ? 0 : 1;
}

#else

#include "testutil.h"

static double eval(int f, double x, double y)
{
    double s = 0.0, c = 0.0;
    switch (f) {
    case F_ATAN: return vm_atan(x);
    case F_SIN: return vm_sin(x);
    case F_COS: return vm_cos(x);
    case F_SINCOS_S: vm_sincos(x, &s, &c); return s;
    case F_SINCOS_C: vm_sincos(x, &s, &c); return c;
    case F_TAN: return vm_tan(x);
    case F_EXP: return vm_exp(x);
    case F_LOG: return vm_log(x);
    case F_POW: return vm_pow(x, y);
    case F_CBRT: return vm_cbrt(x);
    default: return NAN;
    }
}

/* ---- accuracy rows ------------------------------------------------------------------------- */

static long double ref(int f, long double x, long double y)
{
    switch (f) {
    case F_ATAN: return atanl(x);
    case F_SIN: case F_SINCOS_S: return sinl(x);
    case F_COS: case F_SINCOS_C: return cosl(x);
    case F_TAN: return tanl(x);
    case F_EXP: return expl(x);
    case F_LOG: return logl(x);
    case F_POW: return powl(x, y);
    case F_CBRT: return cbrtl(x);
    default: return NAN;
    }
}

/* |got - ref| in ulps of the correctly rounded double (subnormal ulp below DBL_MIN) */
static double ulp_err(double got, long double r)
{
    if (isnan(r)) return isnan(got) ? 0.0 : HUGE_VAL;
    if (isnan(got)) return HUGE_VAL;
    if (fabsl(r) > (long double)DBL_MAX) /* the reference overflows double */
        return (isinf(got) && (got > 0) == (r > 0)) ? 0.0 : HUGE_VAL;
    if (r == 0) return got == 0 ? 0.0 : HUGE_VAL;
    int e;
    (void)frexpl(r, &e);
    int ex = e - 53 < -1074 ? -1074 : e - 53;
    return (double)(fabsl((long double)got - r) / ldexpl(1.0L, ex));
}

enum { LIN, LOG2, BITS, BITS_POS, VALUE, NEAR_PIO2 };

typedef struct {
    const char *id;
    int f;
    int kind;        /* LIN: uniform in [lo, hi]; LOG2: |x| log-uniform in [lo, hi], both
                        signs when sym; BITS: uniformly random bit patterns (all finite
                        doubles, every binade equally); BITS_POS: their absolute value; VALUE: the single input lo;
                        NEAR_PIO2: the doubles nearest k pi/2 for random k, k pi/2 <= 2^20,
                        and their neighbours -- the hardest inputs of the reduction */
    double lo, hi;   /* x range */
    double ylo, yhi; /* y range (pow; LIN) */
    int sym;
    long n;
    double tol_ulp;  /* largest error allowed; BOUNDED: only finite, and |f| <= 1 unless tan */
    double expect;   /* VALUE: expected result, compared bit for bit (NaN: any NaN) */
} row;

#define N_DENSE 1000000L
#define BOUNDED (-1.0)
#define TRIG_ROWS(name, F, N, TOL)                                                                  \
    {name " 1", F, LIN, -3.2, 3.2, 0, 0, 0, N, TOL, 0},                                 \
    {name " 2", F, LIN, -100.0, 100.0, 0, 0, 0, N, TOL, 0},                             \
    {name " 3", F, LOG2, 0x1p-30, 0x1p20, 0, 0, 1, N, TOL, 0},                          \
    {name " 4", F, LIN, 0x1p19, 0x1p20, 0, 0, 0, N, TOL, 0},                            \
    {name " 5", F, NEAR_PIO2, 0, 0, 0, 0, 0, N, TOL, 0},                               \
    {name " 6", F, LOG2, 0x1p20, 0x1p1023, 0, 0, 1, N, BOUNDED, 0},                     \
    {name " s1", F, VALUE, NAN, 0, 0, 0, 0, 1, 0, NAN},                                       \
    {name " s2", F, VALUE, INFINITY, 0, 0, 0, 0, 1, 0, NAN},                                  \
    {name " s3", F, VALUE, -INFINITY, 0, 0, 0, 0, 1, 0, NAN}

static const row rows[] = {
    /* atan: the whole double range */
    {"atan 1", F_ATAN, LIN, -4.0, 4.0, 0, 0, 0, N_DENSE, 1.0, 0},
    {"atan 2", F_ATAN, LIN, 0.4, 2.5, 0, 0, 0, N_DENSE, 1.0, 0}, /* the reduction points */
    {"atan 3", F_ATAN, BITS, 0, 0, 0, 0, 0, N_DENSE, 1.0, 0},
    {"atan 4", F_ATAN, LOG2, 0x1p-30, 0x1p30, 0, 0, 1, N_DENSE, 1.0, 0},
    {"atan s1", F_ATAN, VALUE, NAN, 0, 0, 0, 0, 1, 0, NAN},
    {"atan s2", F_ATAN, VALUE, INFINITY, 0, 0, 0, 0, 1, 0, 1.5707963267948966},
    {"atan s3", F_ATAN, VALUE, -INFINITY, 0, 0, 0, 0, 1, 0, -1.5707963267948966},
    {"atan s4", F_ATAN, VALUE, -0.0, 0, 0, 0, 0, 1, 0, -0.0},
    {"atan s5", F_ATAN, VALUE, 0.0, 0, 0, 0, 0, 1, 0, 0.0},
    {"atan s6", F_ATAN, VALUE, 0x1p-1074, 0, 0, 0, 0, 1, 0, 0x1p-1074},
    {"atan s7", F_ATAN, VALUE, 1.0, 0, 0, 0, 0, 1, 0, 0.78539816339744828},
    {"atan s8", F_ATAN, VALUE, -DBL_MAX, 0, 0, 0, 0, 1, 0, -1.5707963267948966},
    /* sin, cos, sincos, tan: the bounds of vmath.h for |x| <= 2^20, bounded beyond */
    /* sin, cos: 2.5 (was 2.0) since their polynomial starts on the unrenormalised reduced
     * argument (a shorter critical path); measured <= 2.02 */
    TRIG_ROWS("sin", F_SIN, N_DENSE, 2.5),
    {"sin s4", F_SIN, VALUE, -0.0, 0, 0, 0, 0, 1, 0, -0.0},
    {"sin s5", F_SIN, VALUE, 0.0, 0, 0, 0, 0, 1, 0, 0.0},
    {"sin s6", F_SIN, VALUE, -0x1p-1074, 0, 0, 0, 0, 1, 0, -0x1p-1074},
    {"sin s7", F_SIN, VALUE, DBL_MAX, 0, 0, 0, 0, 1, BOUNDED, 0},
    TRIG_ROWS("cos", F_COS, N_DENSE, 2.5),
    {"cos s4", F_COS, VALUE, -0.0, 0, 0, 0, 0, 1, 0, 1.0},
    {"cos s5", F_COS, VALUE, 0x1p-1074, 0, 0, 0, 0, 1, 0, 1.0},
    {"cos s6", F_COS, VALUE, -DBL_MAX, 0, 0, 0, 0, 1, BOUNDED, 0},
    /* sincos shares its kernels with sin and cos: half the points per component */
    TRIG_ROWS("sincos.s", F_SINCOS_S, N_DENSE / 2, 1.5),
    {"sincos.s s4", F_SINCOS_S, VALUE, -0.0, 0, 0, 0, 0, 1, 0, -0.0},
    {"sincos.s s5", F_SINCOS_S, VALUE, -0x1p-1074, 0, 0, 0, 0, 1, 0, -0x1p-1074},
    TRIG_ROWS("sincos.c", F_SINCOS_C, N_DENSE / 2, 1.5),
    {"sincos.c s4", F_SINCOS_C, VALUE, -0.0, 0, 0, 0, 0, 1, 0, 1.0},
    TRIG_ROWS("tan", F_TAN, N_DENSE, 2.5),
    {"tan s4", F_TAN, VALUE, -0.0, 0, 0, 0, 0, 1, 0, -0.0},
    {"tan s5", F_TAN, VALUE, 0x1p-1060, 0, 0, 0, 0, 1, 0, 0x1p-1060},
    {"tan s6", F_TAN, VALUE, DBL_MAX, 0, 0, 0, 0, 1, BOUNDED, 0},
    /* exp: the whole range; subnormal results measured in units of the subnormal spacing */
    {"exp 1", F_EXP, LIN, -745.2, 709.8, 0, 0, 0, N_DENSE, 1.0, 0},
    {"exp 2", F_EXP, LIN, -1.0, 1.0, 0, 0, 0, N_DENSE, 1.0, 0},
    {"exp 3", F_EXP, LOG2, 0x1p-60, 1.0, 0, 0, 1, N_DENSE, 1.0, 0},
    {"exp 4", F_EXP, LIN, -745.13, -708.4, 0, 0, 0, N_DENSE, 1.0, 0}, /* subnormal results */
    {"exp s1", F_EXP, VALUE, NAN, 0, 0, 0, 0, 1, 0, NAN},
    {"exp s2", F_EXP, VALUE, INFINITY, 0, 0, 0, 0, 1, 0, INFINITY},
    {"exp s3", F_EXP, VALUE, -INFINITY, 0, 0, 0, 0, 1, 0, 0.0},
    {"exp s4", F_EXP, VALUE, 0.0, 0, 0, 0, 0, 1, 0, 1.0},
    {"exp s5", F_EXP, VALUE, -0.0, 0, 0, 0, 0, 1, 0, 1.0},
    {"exp s6", F_EXP, VALUE, 709.79, 0, 0, 0, 0, 1, 0, INFINITY},
    {"exp s7", F_EXP, VALUE, 1e300, 0, 0, 0, 0, 1, 0, INFINITY},
    {"exp s8", F_EXP, VALUE, -745.14, 0, 0, 0, 0, 1, 0, 0.0},
    {"exp s9", F_EXP, VALUE, -DBL_MAX, 0, 0, 0, 0, 1, 0, 0.0},
    {"exp s10", F_EXP, VALUE, 0x1p-1074, 0, 0, 0, 0, 1, 0, 1.0},
    {"exp s11", F_EXP, VALUE, -745.1, 0, 0, 0, 0, 1, 0, 0x1p-1074},
    /* log: every positive double, subnormals included */
    {"log 1", F_LOG, BITS_POS, 0, 0, 0, 0, 0, N_DENSE, 2.0, 0},
    {"log 2", F_LOG, LIN, 0.5, 2.0, 0, 0, 0, N_DENSE, 2.0, 0},
    {"log 3", F_LOG, LIN, 0.999, 1.001, 0, 0, 0, N_DENSE, 2.0, 0},
    {"log 4", F_LOG, LOG2, 0x1p-1074, 0x1p-1022, 0, 0, 0, N_DENSE, 2.0, 0},
    {"log 5", F_LOG, LOG2, 0x1p-60, 0x1p60, 0, 0, 0, N_DENSE, 2.0, 0},
    {"log s1", F_LOG, VALUE, NAN, 0, 0, 0, 0, 1, 0, NAN},
    {"log s2", F_LOG, VALUE, INFINITY, 0, 0, 0, 0, 1, 0, INFINITY},
    {"log s3", F_LOG, VALUE, -INFINITY, 0, 0, 0, 0, 1, 0, NAN},
    {"log s4", F_LOG, VALUE, 0.0, 0, 0, 0, 0, 1, 0, -INFINITY},
    {"log s5", F_LOG, VALUE, -0.0, 0, 0, 0, 0, 1, 0, -INFINITY},
    {"log s6", F_LOG, VALUE, -1.0, 0, 0, 0, 0, 1, 0, NAN},
    {"log s7", F_LOG, VALUE, 1.0, 0, 0, 0, 0, 1, 0, 0.0},
    {"log s8", F_LOG, VALUE, -0x1p-1074, 0, 0, 0, 0, 1, 0, NAN},
    {"log s9", F_LOG, VALUE, 0x1p-1074, 0, 0, 0, 0, 1, 0, -744.44007192138122},
    /* pow, x >= 0: ordinary exponents, then |y log x| up to exp's limits */
    {"pow 1", F_POW, LIN, 0.0, 10.0, -10.0, 10.0, 0, N_DENSE, 1.5, 0},
    {"pow 2", F_POW, LIN, 0.5, 2.0, -3.0, 3.0, 0, N_DENSE, 1.5, 0},
    {"pow 2b", F_POW, LIN, 0.05, 20.0, -7.0, 7.0, 0, N_DENSE, 3.0, 0}, /* |y log x| <= 21 */
    {"pow 3", F_POW, LIN, 0.0, 100.0, -150.0, 150.0, 0, N_DENSE, 3.0, 0},
    {"pow 4", F_POW, LIN, 0.5, 2.0, -1000.0, 1000.0, 0, N_DENSE, 16.0, 0}, /* |y log x| <= 700 */
    {"pow 5", F_POW, BITS_POS, 0, 0, -1.0, 1.0, 0, N_DENSE, 3.0, 0},
    {"pow s1", F_POW, VALUE, 0.0, 0, 2.0, 0, 0, 1, 0, 0.0},
    {"pow s2", F_POW, VALUE, 0.0, 0, -1.0, 0, 0, 1, 0, INFINITY},
    {"pow s3", F_POW, VALUE, 0.0, 0, 0.0, 0, 0, 1, 0, 1.0},
    {"pow s4", F_POW, VALUE, 2.0, 0, 0.0, 0, 0, 1, 0, 1.0},
    {"pow s5", F_POW, VALUE, NAN, 0, 0.0, 0, 0, 1, 0, 1.0},
    {"pow s6", F_POW, VALUE, 1.0, 0, NAN, 0, 0, 1, 0, 1.0},
    {"pow s7", F_POW, VALUE, 1.0, 0, INFINITY, 0, 0, 1, 0, 1.0},
    {"pow s8", F_POW, VALUE, 2.0, 0, INFINITY, 0, 0, 1, 0, INFINITY},
    {"pow s9", F_POW, VALUE, 0.5, 0, INFINITY, 0, 0, 1, 0, 0.0},
    {"pow s10", F_POW, VALUE, 2.0, 0, -INFINITY, 0, 0, 1, 0, 0.0},
    {"pow s11", F_POW, VALUE, 0.5, 0, -INFINITY, 0, 0, 1, 0, INFINITY},
    {"pow s12", F_POW, VALUE, INFINITY, 0, 2.0, 0, 0, 1, 0, INFINITY},
    {"pow s13", F_POW, VALUE, INFINITY, 0, -2.0, 0, 0, 1, 0, 0.0},
    {"pow s14", F_POW, VALUE, -1.0, 0, 0.5, 0, 0, 1, 0, NAN},
    {"pow s15", F_POW, VALUE, 2.0, 0, 1024.0, 0, 0, 1, 0, INFINITY},
    {"pow s16", F_POW, VALUE, 2.0, 0, -1075.0, 0, 0, 1, 0, 0.0},
    {"pow s17", F_POW, VALUE, 2.0, 0, NAN, 0, 0, 1, 0, NAN},
    {"pow s18", F_POW, VALUE, NAN, 0, 2.0, 0, 0, 1, 0, NAN},
    {"pow s19", F_POW, VALUE, 4.0, 0, 0.5, 0, 0, 1, 0, 2.0},
    {"pow s20", F_POW, VALUE, 10.0, 0, 3.0, 0, 0, 1, 0, 1000.0},
    {"pow s21", F_POW, VALUE, 1e-300, 0, 1e300, 0, 0, 1, 0, 0.0},
    {"pow s22", F_POW, VALUE, 0x1.0000000000001p0, 0, 1e300, 0, 0, 1, 0, INFINITY},
    /* cbrt: both signs, subnormals, specials */
    {"cbrt 1", F_CBRT, LIN, -10.0, 10.0, 0, 0, 0, N_DENSE, 1.0, 0},
    {"cbrt 2", F_CBRT, BITS, 0, 0, 0, 0, 0, N_DENSE, 1.0, 0},
    {"cbrt 3", F_CBRT, LOG2, 0x1p-1074, 0x1p-1022, 0, 0, 1, N_DENSE, 1.0, 0},
    {"cbrt s1", F_CBRT, VALUE, NAN, 0, 0, 0, 0, 1, 0, NAN},
    {"cbrt s2", F_CBRT, VALUE, INFINITY, 0, 0, 0, 0, 1, 0, INFINITY},
    {"cbrt s3", F_CBRT, VALUE, -INFINITY, 0, 0, 0, 0, 1, 0, -INFINITY},
    {"cbrt s4", F_CBRT, VALUE, 0.0, 0, 0, 0, 0, 1, 0, 0.0},
    {"cbrt s5", F_CBRT, VALUE, -0.0, 0, 0, 0, 0, 1, 0, -0.0},
    {"cbrt s6", F_CBRT, VALUE, 27.0, 0, 0, 0, 0, 1, 0, 3.0},
    {"cbrt s7", F_CBRT, VALUE, -8.0, 0, 0, 0, 0, 1, 0, -2.0},
    {"cbrt s8", F_CBRT, VALUE, 0x1p-1074, 0, 0, 0, 0, 1, 0, 0x1p-358},
    {"cbrt 4", F_CBRT, LOG2, 0x1p1000, DBL_MAX, 0, 0, 1, N_DENSE / 10, 1.0, 0},
};

static long sample_index;

static double sample(const row *r)
{
    switch (r->kind) {
    case LIN: return r->lo + (r->hi - r->lo) * rng_unit();
    case LOG2: {
        double l0 = log2(r->lo), l1 = log2(r->hi);
        double v = exp2(l0 + (l1 - l0) * rng_unit());
        return (r->sym && (rng() & 1)) ? -v : v;
    }
    case BITS:
    case BITS_POS: {
        double v;
        do v = as_double(rng()); while (!isfinite(v));
        return r->kind == BITS_POS ? fabs(v) : v;
    }
    case NEAR_PIO2: {
        /* k pi/2 in long double is within 2^-64 relative of the truth: rounding it to
         * double gives the double nearest (or next to nearest) k pi/2 */
        static const long double pio2 = 1.570796326794896619231321691639751442L;
        long k = (long)(rng() % 667544u) + 1; /* k pi/2 <= 2^20 */
        double v = (double)((long double)k * pio2);
        return (sample_index & 1) ? nextafter(v, 0.0) : v;
    }
    default: return r->lo;
    }
}

static int same_bits(double a, double b)
{
    if (isnan(a) || isnan(b)) return isnan(a) && isnan(b);
    return memcmp(&a, &b, sizeof a) == 0;
}

static int bounded(int f, double v)
{
    return isfinite(v) && (f == F_TAN || fabs(v) <= 1.0);
}

static void run_function(int f)
{
    int fails = 0;
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const row *r = &rows[i];
        if (r->f != f) continue;
        rng_state = 0x5eed0000u + i;
        if (r->kind == VALUE) {
            double got = eval(f, r->lo, r->ylo);
            int ok = r->tol_ulp == BOUNDED ? bounded(f, got) : same_bits(got, r->expect);
            if (!ok) {
                printf("FAIL %-10s %s(%a, %a) = %a, expected %a\n", r->id, fname[f], r->lo,
                       r->ylo, got, r->expect);
                fails++;
            }
            continue;
        }
        double worst = 0.0, wx = 0.0, wy = 0.0;
        if (r->tol_ulp == BOUNDED) {
            long bad = 0;
            double bx = 0.0;
            for (long k = 0; k < r->n; k++) {
                double x = sample(r);
                if (!bounded(f, eval(f, x, 0.0)) && bad++ == 0) bx = x;
            }
            printf("%s %-10s %-8s %8ld points  %ld not finite%s%s\n", bad ? "FAIL" : "ok  ",
                   r->id, fname[f], r->n, bad, f == F_TAN ? "" : " or > 1", bad ? " e.g. x =" : "");
            if (bad) printf("    %.17g\n", bx);
            fails += bad != 0;
            continue;
        }
        for (long k = 0; k < r->n; k++) {
            sample_index = k;
            double x = sample(r);
            double y = r->ylo + (r->yhi - r->ylo) * rng_unit();
            double got = eval(f, x, y);
            double e = ulp_err(got, ref(f, (long double)x, (long double)y));
            if (!(e <= worst)) { worst = e; wx = x; wy = y; }
        }
        int ok = worst <= r->tol_ulp;
        printf("%s %-10s %-8s %8ld points  max %.3f ulp (tol %.1f) at x = %.17g", ok ? "ok  " : "FAIL",
               r->id, fname[f], r->n, worst, r->tol_ulp, wx);
        if (f == F_POW) printf(", y = %.17g", wy);
        printf("\n");
        if (!ok) fails++;
    }
    assert_int_equal(fails, 0);
}

static void test_atan(void **state) { (void)state; run_function(F_ATAN); }
static void test_sin(void **state) { (void)state; run_function(F_SIN); }
static void test_cos(void **state) { (void)state; run_function(F_COS); }
static void test_sincos(void **state)
{
    (void)state;
    run_function(F_SINCOS_S);
    run_function(F_SINCOS_C);
}
static void test_tan(void **state) { (void)state; run_function(F_TAN); }
static void test_exp(void **state) { (void)state; run_function(F_EXP); }
static void test_log(void **state) { (void)state; run_function(F_LOG); }
static void test_pow(void **state) { (void)state; run_function(F_POW); }
static void test_cbrt(void **state) { (void)state; run_function(F_CBRT); }

int main(void)
{
    if (LDBL_MANT_DIG < 64) {
        printf("long double has no more precision than double here: no reference, skipped\n");
        return 0;
    }
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_atan),
        cmocka_unit_test(test_sin),
        cmocka_unit_test(test_cos),
        cmocka_unit_test(test_sincos),
        cmocka_unit_test(test_tan),
        cmocka_unit_test(test_exp),
        cmocka_unit_test(test_log),
        cmocka_unit_test(test_pow),
        cmocka_unit_test(test_cbrt),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}

#endif /* VMATH_DUMP */
#endif /* VMATH_PROBE */
