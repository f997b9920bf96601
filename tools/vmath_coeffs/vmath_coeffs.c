/*
 * vmath_coeffs.c -- derivation of every constant in src/core/vmath.h.
 *
 * Standalone (not part of the build): gcc -O2 -std=gnu11 vmath_coeffs.c -lquadmath -lm
 * Everything is computed in __float128 (113-bit significand) and printed as the C
 * initialisers used by the header.  See README.md.
 *
 * Polynomials: a Remez exchange (minimax with a weight) on a dense grid, for
 *     g(u) ~ c0 + c1 u + ... + cn u^n      on [lo, hi],
 * minimising max |w(u) (g(u) - p(u))|, where w turns the error of p into the relative
 * error of the whole function (so the printed "rel" is what the kernel inherits from the
 * approximation before its own rounding).  The coefficients are then rounded to double
 * and the error of the rounded polynomial is measured again on the grid.
 *
 * Split constants: pi/2 is taken from a 232-bit hexadecimal expansion (checked against
 * the 113-bit M_PIq here) and cut into 33/33/53-bit parts for the Cody-Waite reduction;
 * ln 2 is cut into a 42-bit head and a double tail.
 */
#include <quadmath.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef __float128 q;

#define MAXN 24
#define GRID 40000

/* ---- the functions to approximate, as g(u) and weight w(u) --------------------------------- */

/* Small arguments use the Taylor series: the closed forms cancel catastrophically there. */
#define SMALL 1e-6Q

/* atan(t) = t + t^3 P(t^2): g(u) = (atan(t)/t - 1)/u, u = t^2; rel weight t^3/atan(t) */
static q g_atan(q u)
{
    if (u < SMALL) return -1.0Q/3 + u/5 - u*u/7 + u*u*u/9 - u*u*u*u/11;
    q t = sqrtq(u);
    return (atanq(t)/t - 1)/u;
}
static q w_atan(q u) { q t = sqrtq(u); return u == 0 ? 0 : u*t/atanq(t); }

/* sin(r) = r + r^3 S(r^2) */
static q g_sin(q u)
{
    if (u < SMALL) return -1.0Q/6 + u/120 - u*u/5040 + u*u*u/362880;
    q r = sqrtq(u);
    return (sinq(r)/r - 1)/u;
}
static q w_sin(q u) { q r = sqrtq(u); return u == 0 ? 0 : u*r/sinq(r); }

/* cos(r) = 1 - r^2/2 + r^4 C(r^2) */
static q g_cos(q u)
{
    if (u < SMALL) return 1.0Q/24 - u/720 + u*u/40320 - u*u*u/3628800;
    q r = sqrtq(u);
    return (cosq(r) - 1 + u/2)/(u*u);
}
static q w_cos(q u) { return u*u/cosq(sqrtq(u)); }

/* exp(r) = 1 + r + r^2 E(r), r in [-ln2/2, ln2/2] (not even: the variable is r itself) */
static q g_exp(q r)
{
    if (fabsq(r) < SMALL) return 0.5Q + r/6 + r*r/24 + r*r*r/120 + r*r*r*r/720;
    return (expq(r) - 1 - r)/(r*r);
}
static q w_exp(q r) { return r*r/expq(r); }

/* log(1+f) = 2 atanh(s) = 2s + s^3 L(s^2), s = f/(2+f) */
static q g_log(q u)
{
    if (u < SMALL) return 2.0Q/3 + 2*u/5 + 2*u*u/7 + 2*u*u*u/9 + 2*u*u*u*u/11;
    q s = sqrtq(u);
    return (2*atanhq(s)/s - 2)/u;
}
static q w_log(q u) { q s = sqrtq(u); return u == 0 ? 0 : u*s/(2*atanhq(s)); }

typedef struct {
    const char *name;
    q (*g)(q);
    q (*w)(q);
    q lo, hi;
    int n; /* degree of p */
} fit;

/* ---- Remez ------------------------------------------------------------------------------- */

static q peval(const q *c, int n, q u)
{
    q s = c[n];
    for (int k = n - 1; k >= 0; k--) s = s*u + c[k];
    return s;
}

/* Solve a (m x m) system in place, partial pivoting. */
static void solve(q a[MAXN + 2][MAXN + 3], int m)
{
    for (int i = 0; i < m; i++) {
        int p = i;
        for (int r = i + 1; r < m; r++)
            if (fabsq(a[r][i]) > fabsq(a[p][i])) p = r;
        if (p != i)
            for (int c = 0; c <= m; c++) { q t = a[i][c]; a[i][c] = a[p][c]; a[p][c] = t; }
        for (int r = 0; r < m; r++) {
            if (r == i) continue;
            q f = a[r][i]/a[i][i];
            for (int c = i; c <= m; c++) a[r][c] -= f*a[i][c];
        }
    }
    for (int i = 0; i < m; i++) a[i][m] /= a[i][i];
}

static q grid[GRID], gv[GRID], wv[GRID];

static q err_at(const fit *f, const q *c, int i) { return wv[i]*(gv[i] - peval(c, f->n, grid[i])); }

static void remez(const fit *f, q *c)
{
    int n = f->n, m = n + 2;
    /* a Chebyshev-distributed grid: the extrema crowd at the ends */
    for (int i = 0; i < GRID; i++) {
        q th = M_PIq*(q)i/(GRID - 1);
        grid[i] = (f->lo + f->hi)/2 - (f->hi - f->lo)/2*cosq(th);
        gv[i] = f->g(grid[i]);
        wv[i] = f->w(grid[i]);
    }
    q nodes[MAXN + 2];
    for (int i = 0; i < m; i++) {
        q th = M_PIq*(q)i/(m - 1);
        nodes[i] = (f->lo + f->hi)/2 - (f->hi - f->lo)/2*cosq(th);
    }
    for (int it = 0; it < 30; it++) {
        q a[MAXN + 2][MAXN + 3];
        for (int i = 0; i < m; i++) {
            q u = nodes[i], p = 1;
            for (int k = 0; k <= n; k++) { a[i][k] = p; p *= u; }
            q w = f->w(u);
            /* w (g - p) = (-1)^i E, guarded where the weight vanishes at u = 0 */
            a[i][n + 1] = (w == 0 ? 1e30Q : 1/w)*((i & 1) ? -1 : 1);
            a[i][m] = f->g(u);
        }
        solve(a, m);
        for (int k = 0; k <= n; k++) c[k] = a[k][m];
        /* new reference: the extremum of each run of constant sign */
        int cnt = 0;
        q ext[GRID / 2];
        q exv[GRID / 2];
        int i = 0;
        while (i < GRID) {
            q e0 = err_at(f, c, i);
            int sgn = e0 >= 0;
            q best = e0, bu = grid[i];
            int j = i + 1;
            while (j < GRID) {
                q e = err_at(f, c, j);
                if ((e >= 0) != sgn) break;
                if (fabsq(e) > fabsq(best)) { best = e; bu = grid[j]; }
                j++;
            }
            ext[cnt] = bu; exv[cnt] = best; cnt++;
            i = j;
        }
        int s0 = 0;
        while (cnt - s0 > m) {
            if (fabsq(exv[s0]) < fabsq(exv[cnt - 1])) s0++; else cnt--;
        }
        if (cnt - s0 < m) break; /* converged to the grid's resolution */
        for (int k = 0; k < m; k++) nodes[k] = ext[s0 + k];
    }
}

static void do_fit(const fit *f)
{
    q c[MAXN + 1];
    remez(f, c);
    double cd[MAXN + 1];
    q cr[MAXN + 1];
    for (int k = 0; k <= f->n; k++) { cd[k] = (double)c[k]; cr[k] = (q)cd[k]; }
    q emax = 0, emaxr = 0;
    for (int i = 0; i < GRID; i++) {
        q e = fabsq(err_at(f, c, i)), er = fabsq(err_at(f, cr, i));
        if (e > emax) emax = e;
        if (er > emaxr) emaxr = er;
    }
    char b1[64], b2[64];
    quadmath_snprintf(b1, sizeof b1, "%.3Qe", emax);
    quadmath_snprintf(b2, sizeof b2, "%.3Qe", emaxr);
    printf("/* %s: degree %d on [%g, %g]; relative error of the function %s (exact "
           "coefficients), %s (rounded to double) */\n",
           f->name, f->n, (double)f->lo, (double)f->hi, b1, b2);
    for (int k = 0; k <= f->n; k++) printf("#define VM_%s%d %.17g\n", f->name, k, cd[k]);
    printf("\n");
}

/* ---- split constants ---------------------------------------------------------------------- */

/* pi in hexadecimal, 58 fraction digits (232 bits) */
static const char PI_HEX[] = "3243F6A8885A308D313198A2E03707344A4093822299F31D0082EFA98EC4";

static int pi_bit(int i) /* bit i of pi/2 = 1.1001001..., bit 0 the units */
{
    /* the digit string is a bit stream whose bit 0 weighs 2^1 in pi, i.e. 2^0 in pi/2; bit i of pi/2 (weight 2^-i) sits two places further than in a bit stream starting at 2^3 */
    int d = (i + 2)/4, b = 3 - (i + 2)%4;
    char ch = PI_HEX[d];
    int v = ch <= '9' ? ch - '0' : ch - 'A' + 10;
    return (v >> b) & 1;
}

static q pi2_bits(int from, int to) /* sum of bits [from, to) */
{
    q s = 0;
    for (int i = from; i < to; i++)
        if (pi_bit(i)) s += ldexpq(1, -i);
    return s;
}

static void pr(const char *name, double v) { printf("#define %s %.17g /* %a */\n", name, v, v); }

static void split_hi_lo(const char *name, q v)
{
    char nh[64], nl[64];
    snprintf(nh, sizeof nh, "%s_HI", name);
    snprintf(nl, sizeof nl, "%s_LO", name);
    double h = (double)v;
    pr(nh, h);
    pr(nl, (double)(v - h));
}

int main(void)
{
    /* pi/2 from the hex digits must agree with libquadmath's M_PIq/2 to its 113 bits */
    q pi2 = pi2_bits(0, 120);
    if (fabsq(pi2 - M_PIq/2) > ldexpq(1, -112)) {
        fprintf(stderr, "pi digits disagree with M_PIq\n");
        return 1;
    }
    printf("/* Cody-Waite split of pi/2: 33 + 33 bits (m*C1, m*C2 exact for |m| < 2^20) + 53 bits */\n");
    pr("VM_PIO2_1", (double)pi2_bits(0, 33));
    pr("VM_PIO2_2", (double)pi2_bits(33, 66));
    pr("VM_PIO2_3", (double)(pi2_bits(66, 160)));
    pr("VM_2OPI", (double)(2/M_PIq));
    pr("VM_1OPI", (double)(1/M_PIq));
    printf("\n/* atan: values at the reduction points, head + tail */\n");
    split_hi_lo("VM_ATAN_HALF", atanq(0.5Q));
    split_hi_lo("VM_PIO4", M_PIq/4);
    split_hi_lo("VM_ATAN_3HALF", atanq(1.5Q));
    split_hi_lo("VM_PIO2", M_PIq/2);
    printf("\n/* ln 2: a 42-bit head (k*L1 exact for |k| < 2^11) + a double tail */\n");
    q l2 = M_LN2q;
    q l1 = ldexpq(floorq(ldexpq(l2, 42)), -42); /* 42 significant bits: ln2 < 1 */
    pr("VM_LN2_1", (double)l1);
    pr("VM_LN2_2", (double)(l2 - l1));
    pr("VM_LN2", (double)l2);
    pr("VM_INVLN2", (double)(1/l2));
    printf("\n");

    const fit fits[] = {
        /* atan kernel: |t| <= 7/16 */
        {"ATAN", g_atan, w_atan, 0, (7.0Q/16)*(7.0Q/16), 10},
        /* sincos, tan: |r| <= pi/4 plus a margin for k rounded from a rounded x*2/pi */
        {"SIN", g_sin, w_sin, 0, 0.7854Q*0.7854Q*1.0001Q, 5},
        {"COS", g_cos, w_cos, 0, 0.7854Q*0.7854Q*1.0001Q, 5},
        /* sin, cos alone: |r| <= pi/2 (reduction by multiples of pi, or odd multiples of pi/2) */
        {"SINW", g_sin, w_sin, 0, 1.5709Q*1.5709Q, 7},
        /* exp: |r| <= ln2/2 plus margin */
        {"EXP", g_exp, w_exp, -0.3466Q*1.0001Q, 0.3466Q*1.0001Q, 9},
        /* log: |s| <= (sqrt2-1)/(sqrt2+1) = 0.1716 */
        {"LOG", g_log, w_log, 0, 0.17158Q*0.17158Q*1.0001Q, 6},
    };
    int only = -1;
    for (size_t i = 0; i < sizeof fits/sizeof fits[0]; i++)
        if (only < 0 || (size_t)only == i) do_fit(&fits[i]);
    return 0;
}
