/*
 * test_core_mf_mc.c -- the motorcycle Magic Formula (thesis A.16-A.21, mc-magic-formula.md).
 *
 * Tables:
 *   mcmf 1-6   values: Fx0 (A.16), Fy0 (A.17), Mz0 / trail / residual torque (A.18-A.20),
 *              combined slip, Mx (A.21), relaxation length.  Expected values come from an
 *              independent literal transcription of mc-magic-formula.md in awk
 *              (data/derive/mc_reference.awk, run once; its numbers are pasted here), and
 *              the "hand" rows from a calculator (bc) with the formula written next to them.
 *              The trail follows the thesis's A.19 (cos alpha) where the specification
 *              has 1/sqrt(1 + alpha^2) (mf_mc.c says why): the t rows at alpha != 0 are
 *              the awk value times cos(alpha) sqrt(1 + alpha^2), the Mz rows the awk value
 *              minus that change of t times Fy,gamma=0 (mpmath, 40 digits).
 *   mcmf 7     ISO signs (thesis-model.md §1)
 *   mcmf 8     continuity at alpha = 0, gamma = 0, kappa = 0, Fz = 0
 *   mcmf 9     friction limit |Fy| <= Dy, |Fx| <= Dx up to 85 deg camber
 *   mcmf 10    combined-slip reductions
 *   mcmf 11    symmetry Fy(-alpha, -gamma) = -Fy(alpha, gamma) with rBy3 = QSX1 = 0
 *   mcmf 12    finiteness over a dense and an extreme sweep, and with an extreme set
 *   mcmf 13    mfmc_mc_prepare: bad property sets, each with its expected status and key
 *   mcmf 14    what each lambda scale factor multiplies (expected values by hand from
 *              the value table)
 *   mcmf 15    the x86-64-v3 build of the entries (mc_scalar_v3.c) against the baseline
 *              ones, every double bit for bit (the form, and its point in the thesis
 *              pipeline, mfmc_mc_steady_point, both models, with and without the limit
 *              checks: every result double and the flags), and mfmc_mc_forces_only against
 *              mfmc_mc_eval's Fx, Fy (its contract: exactly those doubles), over grids
 *              that include the shortcuts (kappa = 0, gamma = 0, Fz <= 0) and the limits
 */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "internal.h"
#include "mfmc/batch.h"
#include "stages.h"
#include "testutil.h"

#define PI 3.14159265358979323846
#define DEG (PI / 180.0)

enum set { FRONT, REAR };

/* SEL 2004 sets (mc-magic-formula.md); the test's own Mx coefficients (the awk reference
 * uses the same: QSX1 0.005, QSX2 0.4, QSX3 0.15, R0 0.319, sigma_kappa 0.1). */
static void params_for(enum set s, mfmc_params *p)
{
    mfmc_params_init(p); /* the MC_* defaults are the SEL 2004 front set */
    p->FITTYP = 97.0;
    p->FNOMIN = 1600.0;
    p->UNLOADED_RADIUS = 0.319;
    p->QSX1 = 0.005;
    p->QSX2 = 0.4;
    p->QSX3 = 0.15;
    p->MC_SIGMA_KAPPA = 0.1;
    if (s == REAR) {
        p->MC_CY = 0.9; p->MC_PDY1 = 1.3; p->MC_PDY2 = 0.0; p->MC_PDY3 = 0.0;
        p->MC_PEY1 = -2.2227; p->MC_PEY2 = -1.669; p->MC_PEY4 = -4.288;
        p->MC_PKY1 = 15.791; p->MC_PKY2 = 1.6935; p->MC_PKY3 = 1.4604; p->MC_PKY4 = 0.669;
        p->MC_PKY5 = 0.18708; p->MC_CGAMMA = 0.61397; p->MC_PKY6 = 0.45512;
        p->MC_PKY7 = 0.013293; p->MC_EGAMMA = -19.99;
        p->MC_RC = 0.09; p->MC_CT = 1.3153; p->MC_QBZ1 = 10.041; p->MC_QBZ2 = 1.61e-8;
        p->MC_QBZ5 = -0.76784; p->MC_QBZ6 = -0.73422; p->MC_QBZ9 = 16.39;
        p->MC_QBZ10 = -0.35549; p->MC_QDZ1 = 0.26331; p->MC_QDZ2 = 0.030987;
        p->MC_QDZ3 = -0.62013; p->MC_QDZ4 = -0.98524; p->MC_QDZ8 = 0.50443;
        p->MC_QDZ9 = 0.36312; p->MC_QDZ10 = -0.19168; p->MC_QDZ11 = -0.40709;
        p->MC_QEZ1 = -0.19924; p->MC_QEZ2 = -0.017638; p->MC_QEZ5 = 3.6511;
        p->MC_QHZ3 = -0.028448; p->MC_QHZ4 = -0.009862;
        p->MC_C1 = 9.694e-6; p->MC_C2 = -1.333e-8; p->MC_C3 = 1.898e-9;
    }
}

static void prepare_set(enum set s, mfmc_params *p, mfmc_mc_const *c)
{
    char err[256];
    params_for(s, p);
    assert_int_equal(mfmc_mc_prepare(c, p, err, sizeof err), MFMC_OK);
}

static void eval(const mfmc_mc_const *c, const mfmc_params *p, double fz, double k, double a,
                 double g, double v, mfmc_mc_forces *f)
{
    memset(f, 0xff, sizeof *f); /* NaN pattern: a field left unset would show */
    mfmc_mc_eval(c, p, fz, k, a, g, v, f);
}

enum field { F_FX, F_FY, F_MZ, F_MX, F_T, F_MZR, F_FY0NC, F_MUX, F_MUY, F_KXK, F_KYA,
             F_SIGY, F_SIGX, F_FX0, F_FY0 };

static double field_of(const mfmc_mc_forces *f, enum field w)
{
    switch (w) {
    case F_FX: return f->fx;
    case F_FY: return f->fy;
    case F_MZ: return f->mz;
    case F_MX: return f->mx;
    case F_T: return f->t;
    case F_MZR: return f->mzr;
    case F_FY0NC: return f->fy0_nocamber;
    case F_MUX: return f->mux;
    case F_MUY: return f->muy;
    case F_KXK: return f->kxk;
    case F_KYA: return f->kya;
    case F_SIGY: return f->sigmay;
    case F_SIGX: return f->sigmax;
    case F_FX0: return f->fx0;
    case F_FY0: return f->fy0;
    }
    return NAN;
}

struct value_row {
    const char *id;
    const char *eq;
    enum set set;
    double fz, kappa, alpha, gamma, vx;
    enum field field;
    double expected;
};

/* Tolerance: 1e-10 relative, with an absolute floor of 1e-10 in the field's unit (N, N m,
 * m, ...): the awk route rearranges the same formulas, so agreement is to rounding. */
#define VTOL 1e-10

static void test_values(void **state)
{
    static const struct value_row rows[] = {
        /* id, equation: field, set, Fz, kappa, alpha, gamma, V, field, expected (awk) */
        {"mcmf 1.1.1", "A.16 Fx0: fx", FRONT, 1600, 0.05, 0, 0, 0, F_FX, 1564.6913187535256},
        {"mcmf 1.1.2", "A.16 Fx0: fx0", FRONT, 1600, 0.05, 0, 0, 0, F_FX0, 1564.6913187535256},
        {"mcmf 1.1.3", "A.16 Fx0: kxk", FRONT, 1600, 0.05, 0, 0, 0, F_KXK, 41504},
        {"mcmf 1.1.4", "A.16 Fx0: mux", FRONT, 1600, 0.05, 0, 0, 0, F_MUX, 1.2017},
        {"mcmf 1.2", "A.16 Fx0 braking: fx", FRONT, 1600, -0.1, 0, 0, 0, F_FX, -1915.1855207584306},
        {"mcmf 1.3", "A.16 Fx0 (no camber effect): fx0", FRONT, 800, 0.2, 0, 0.4, 0, F_FX0, 952.09162315999197},
        {"mcmf 1.4.1", "A.16 Fx0 high load: fx", FRONT, 2400, -0.03, 0, 0, 0, F_FX, -1734.0595980807063},
        {"mcmf 1.4.2", "A.16 Fx0 high load: mux", FRONT, 2400, -0.03, 0, 0, 0, F_MUX, 1.1556},
        {"mcmf 1.4.3", "A.16 Fx0 high load: kxk", FRONT, 2400, -0.03, 0, 0, 0, F_KXK, 67666.499899792863},
        {"mcmf 1.5", "A.16 Fx0 kappa = 1: fx", REAR, 1600, 1, 0, 0, 0, F_FX, 1292.5427537697622},
        {"mcmf 2.1.1", "A.17 Fy0 slip only: fy", FRONT, 1600, 0, 0.05, 0, 0, F_FY, -1202.9683771159762},
        {"mcmf 2.1.2", "A.17 Fy0 slip only: kya", FRONT, 1600, 0, 0.05, 0, 0, F_KYA, -26703.548944915128},
        {"mcmf 2.1.3", "A.17 Fy0 slip only: muy", FRONT, 1600, 0, 0.05, 0, 0, F_MUY, 1.3},
        {"mcmf 2.2.1", "A.17 Fy0 camber only: fy", FRONT, 1600, 0, 0, 0.5, 0, F_FY, -754.32613185352875},
        {"mcmf 2.2.2", "A.17 Fy0 camber only: kya", FRONT, 1600, 0, 0, 0.5, 0, F_KYA, -28483.032123643821},
        {"mcmf 2.3", "A.17 Fy0 slip and camber: fy", FRONT, 1600, 0, 0.1, 0.7, 0, F_FY, -2043.7979023278331},
        {"mcmf 2.4", "A.17 Fy0 negative slip: fy", FRONT, 1200, 0, -0.05, 0.3, 0, F_FY, 634.42787366700509},
        {"mcmf 2.5.1", "A.17 Fy0 high load: fy", FRONT, 2400, 0, 0.2, -0.4, 0, F_FY, -2174.5098830133561},
        {"mcmf 2.5.2", "A.17 Fy0 high load: kya", FRONT, 2400, 0, 0.2, -0.4, 0, F_KYA, -34910.98306635148},
        {"mcmf 2.6.1", "A.17 Fy0 rear slip only: fy", REAR, 1600, 0, 0.05, 0, 0, F_FY, -1077.3697860406301},
        {"mcmf 2.6.2", "A.17 Fy0 rear slip only: kya", REAR, 1600, 0, 0.05, 0, 0, F_KYA, -21486.597984505614},
        {"mcmf 2.7", "A.17 Fy0 rear: fy", REAR, 1000, 0, -0.1, 0.8, 0, F_FY, 269.56264886103531},
        {"mcmf 2.8", "A.17 Fy0 55 deg camber: fy", FRONT, 1600, 0, 0, 0.9599310885968813, 0, F_FY, -1568.6206984000387},
        {"mcmf 3.1.1", "A.18-A.20 Mz0 slip only: mz", FRONT, 1600, 0, 0.05, 0, 0, F_MZ, 12.097271037610899},
        {"mcmf 3.1.2", "A.18-A.20 Mz0 slip only: t", FRONT, 1600, 0, 0.05, 0, 0, F_T, 0.010056183743261126},
        {"mcmf 3.1.3", "A.18-A.20 Mz0 slip only: mzr", FRONT, 1600, 0, 0.05, 0, 0, F_MZR, 0},
        {"mcmf 3.1.4", "A.18-A.20 Mz0 slip only: fy0nc", FRONT, 1600, 0, 0.05, 0, 0, F_FY0NC, -1202.9683771159762},
        {"mcmf 3.2.1", "A.18-A.20 Mz0 with camber: mz", FRONT, 1600, 0, 0.02, 0.5, 0, F_MZ, -15.910102688632123},
        {"mcmf 3.2.2", "A.18-A.20 Mz0 with camber: t", FRONT, 1600, 0, 0.02, 0.5, 0, F_T, 0.013527671086768311},
        {"mcmf 3.2.3", "A.18-A.20 Mz0 with camber: mzr", FRONT, 1600, 0, 0.02, 0.5, 0, F_MZR, -23.08564690654001},
        {"mcmf 3.3.1", "A.18 Mzr camber only: mz", REAR, 1600, 0, 0, 0.5, 0, F_MZ, -28.948637425504923},
        {"mcmf 3.3.2", "A.18 Mzr camber only: t", REAR, 1600, 0, 0, 0.5, 0, F_T, 0.010512980887499997},
        {"mcmf 3.3.3", "A.18 Mzr camber only: mzr", REAR, 1600, 0, 0, 0.5, 0, F_MZR, -28.948637425504923},
        {"mcmf 3.4.1", "A.18-A.20 Mz0 rear: mz", REAR, 2000, 0, -0.08, -0.6, 0, F_MZ, 21.040865187591866},
        {"mcmf 3.4.2", "A.18-A.20 Mz0 rear: t", REAR, 2000, 0, -0.08, -0.6, 0, F_T, 0.0079652336226685102},
        {"mcmf 3.4.3", "A.18-A.20 Mz0 rear: mzr", REAR, 2000, 0, -0.08, -0.6, 0, F_MZR, 35.073145000447411},
        {"mcmf 3.5.1", "A.18-A.20 Mz0 low load: mz", FRONT, 800, 0, 0.15, 0.2, 0, F_MZ, 0.0020807389627023904},
        {"mcmf 3.5.2", "A.18-A.20 Mz0 low load: t", FRONT, 800, 0, 0.15, 0.2, 0, F_T, 0.0018741918517036482},
        {"mcmf 4.1.1", "combined slip: fx", FRONT, 1600, 0.05, 0.1, 0.3, 0, F_FX, 883.4908957930495},
        {"mcmf 4.1.2", "combined slip: fy", FRONT, 1600, 0.05, 0.1, 0.3, 0, F_FY, -1907.0182456007328},
        {"mcmf 4.1.3", "combined slip: mz", FRONT, 1600, 0.05, 0.1, 0.3, 0, F_MZ, 3.5195686911157095},
        {"mcmf 4.1.4", "combined slip: t", FRONT, 1600, 0.05, 0.1, 0.3, 0, F_T, 0.0060358898432478515},
        {"mcmf 4.1.5", "combined slip: mzr", FRONT, 1600, 0.05, 0.1, 0.3, 0, F_MZR, -6.4335374104096745},
        {"mcmf 4.1.6", "combined slip: fy0nc", FRONT, 1600, 0.05, 0.1, 0.3, 0, F_FY0NC, -1648.9873672329511},
        {"mcmf 4.2.1", "combined slip braking: fx", FRONT, 1600, -0.1, 0.05, 0, 0, F_FX, -1707.0405136493437},
        {"mcmf 4.2.2", "combined slip braking: fy", FRONT, 1600, -0.1, 0.05, 0, 0, F_FY, -1022.7389145459872},
        {"mcmf 4.2.3", "combined slip braking: mz", FRONT, 1600, -0.1, 0.05, 0, 0, F_MZ, 3.5772490774081079},
        {"mcmf 4.3.1", "combined slip rear: fx", REAR, 1400, 0.08, -0.06, -0.4, 0, F_FX, 1343.2911700730126},
        {"mcmf 4.3.2", "combined slip rear: fy", REAR, 1400, 0.08, -0.06, -0.4, 0, F_FY, 1189.5111494442081},
        {"mcmf 4.3.3", "combined slip rear: mz", REAR, 1400, 0.08, -0.06, -0.4, 0, F_MZ, 3.1347021703507932},
        {"mcmf 4.3.4", "combined slip rear: t", REAR, 1400, 0.08, -0.06, -0.4, 0, F_T, 0.0066565609302617015},
        {"mcmf 4.3.5", "combined slip rear: mzr", REAR, 1400, 0.08, -0.06, -0.4, 0, F_MZR, 9.531472320441372},
        {"mcmf 5.1", "A.21 Mx camber only: mx", FRONT, 1600, 0, 0, 0.5, 0, F_MX, -135.62250540919135},
        {"mcmf 5.2", "A.21 Mx combined: mx", FRONT, 1600, 0.05, 0.1, 0.3, 0, F_MX, -149.94682305199507},
        {"mcmf 5.3", "A.21 Mx rear: mx", REAR, 1000, 0, 0.05, -0.3, 0, F_MX, 23.074575297975045},
        {"mcmf 6.1", "sigma_alpha = Ky (c1 + c2 V + c3 V^2): sigy", FRONT, 1600, 0, 0, 0, 20, F_SIGY, 0.21959823696144623},
        {"mcmf 6.2", "sigma_alpha with camber: sigy", REAR, 1600, 0, 0, 0.5, 10, F_SIGY, 0.18907810621861768},
        {"mcmf 6.3", "sigma_alpha standstill: sigy", FRONT, 1600, 0, 0.1, 0, 0, F_SIGY, 0.2305317380414523},
        /* hand (bc) rows, formula noted */
        /* Kx = Fz0 pKx1 at dfz = 0 */
        {"mcmf 1.6", "A.16 Kx(Fz0) = 1600 * 25.94", FRONT, 1600, 0.3, 0.2, 0.1, 5, F_KXK, 41504.0},
        /* Dx/Fz = pDx1 + pDx2 at dfz = 1 */
        {"mcmf 1.7", "A.16 mux(2 Fz0) = 1.2017 - 0.0922", FRONT, 3200, 0, 0, 0, 0, F_MUX, 1.1095},
        {"mcmf 1.8", "A.16 Fx0(kappa = 0) = 0", REAR, 1600, 0, 0.3, 0.6, 0, F_FX, 0.0},
        /* -pKy1 Fz0 sin(pKy2 atan(1/pKy3)) = -22.841*1600*s(2.1578*a(1/2.5058)) */
        {"mcmf 2.9", "A.17 Ky(Fz0, 0) by bc", FRONT, 1600, 0, 0, 0, 0, F_KYA, -26703.548944915127},
        {"mcmf 2.10", "A.17 Fy0(0, 0) = 0", FRONT, 1600, 0.1, 0, 0, 0, F_FY, 0.0},
        /* t(0) = Dt = Fz (Rc/Fz0) qDz1 = 0.06 * 0.19796 */
        {"mcmf 3.6", "A.19 t(alpha = 0) = Dt", FRONT, 1600, 0, 0, 0, 0, F_T, 0.0118776},
        /* A.19 at alpha = 0.5 rad, kappa = gamma = 0, Fz = Fz0 (dfz = 0: Bt = qBz1,
         * Et = qEz1): Dt cos(Ct atan(Bt a - Et (Bt a - atan(Bt a)))) cos(a) with Dt =
         * 0.0118776, 40 digits (mpmath); the 1/sqrt(1 + a^2) form would give
         * -2.6849190817847764e-4 */
        {"mcmf 3.8", "A.19 t(alpha = 0.5) with cos(alpha)", FRONT, 1600, 0, 0.5, 0, 0, F_T,
         -0.00021074834843756469},
        {"mcmf 3.7", "A.18 Mzr(gamma = 0) = 0", FRONT, 1600, 0.1, 0.2, 0, 0, F_MZR, 0.0},
        /* Mx = R0 Fz qsx1 = 0.319 * 1600 * 0.005 */
        {"mcmf 5.4", "A.21 Mx(0, 0) = R0 Fz qsx1", FRONT, 1600, 0, 0, 0, 0, F_MX, 2.552},
        /* Ky c1 = 26703.548944915127 * 8.633e-6 */
        {"mcmf 6.4", "sigma_alpha(V = 0) = Ky c1 by bc", FRONT, 1600, 0, 0, 0, 0, F_SIGY, 0.23053173804145229},
        {"mcmf 6.5", "sigma_kappa = MC_SIGMA_KAPPA", REAR, 900, 0.1, 0.1, 0.1, 30, F_SIGX, 0.1},
    };
    mfmc_params pf, pr;
    mfmc_mc_const cf, cr;
    (void)state;
    prepare_set(FRONT, &pf, &cf);
    prepare_set(REAR, &pr, &cr);
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const struct value_row *r = &rows[i];
        mfmc_mc_forces f;
        if (r->set == FRONT)
            eval(&cf, &pf, r->fz, r->kappa, r->alpha, r->gamma, r->vx, &f);
        else
            eval(&cr, &pr, r->fz, r->kappa, r->alpha, r->gamma, r->vx, &f);
        MFMC_CHECK_CLOSE_S(r->id, r->eq, field_of(&f, r->field), r->expected, VTOL, 1.0);
        assert_true(mfmc_test_all_finite((const double *)(const void *)&f,
                                         sizeof f / sizeof(double)));
    }
}

/* ---- mcmf 14: what each scale factor multiplies (mf_mc.h, data/README.md) ---- */

struct lambda_row {
    const char *id;
    const char *what;
    int param;
    double value;
    double fz, kappa, alpha, gamma, vx;
    enum field field;
    double expected; /* from the base values of the value table, by hand */
    double tol;
};

static void test_scaling(void **state)
{
    static const struct lambda_row rows[] = {
        /* Ky(Fz0) = -26703.548944915127 (mcmf 2.9): LKY = 2 doubles it */
        {"mcmf 14.1", "LKY multiplies Ky", MFMC_P_LKY, 2.0, 1600, 0, 0, 0, 0, F_KYA,
         -53407.097889830254, 1e-12},
        {"mcmf 14.2", "LMUY multiplies Dy", MFMC_P_LMUY, 0.5, 1600, 0, 0.1, 0, 0, F_MUY, 0.65,
         1e-15},
        {"mcmf 14.3", "LMUX multiplies Dx", MFMC_P_LMUX, 0.5, 1600, 0, 0, 0, 0, F_MUX, 0.60085,
         1e-15},
        /* t(0) = Dt = 0.0118776 (mcmf 3.6) */
        {"mcmf 14.4", "LTR multiplies Dt", MFMC_P_LTR, 2.0, 1600, 0, 0, 0, 0, F_T, 0.0237552,
         1e-12},
        /* Mzr = -23.08564690654001 (mcmf 3.2.3) */
        {"mcmf 14.5", "LRES multiplies Dr", MFMC_P_LRES, 2.0, 1600, 0, 0.02, 0.5, 0, F_MZR,
         -46.17129381308002, 1e-12},
        /* Mx = -135.62250540919135 (mcmf 5.1) */
        {"mcmf 14.6", "LMX multiplies Mx", MFMC_P_LMX, 2.0, 1600, 0, 0, 0.5, 0, F_MX,
         -271.2450108183827, 1e-12},
        /* Mx(0, 0) = R0 Fz qsx1 = 2.552 (mcmf 5.4); LVMX = 0 removes it */
        {"mcmf 14.7", "LVMX multiplies qsx1", MFMC_P_LVMX, 0.0, 1600, 0, 0, 0, 0, F_MX, 0.0,
         0.0},
        {"mcmf 14.8", "LKX multiplies Kx", MFMC_P_LKX, 2.0, 1600, 0, 0, 0, 0, F_KXK, 83008.0,
         1e-15},
        /* no camber stiffness: no camber force at alpha = 0 */
        {"mcmf 14.9", "LKYC multiplies Kgamma", MFMC_P_LKYC, 0.0, 1600, 0, 0, 0.5, 0, F_FY,
         0.0, 0.0},
        /* Fz0' = 3200: dfz = 0 at 3200 N, so mux = pDx1 */
        {"mcmf 14.10", "LFZO multiplies Fz0", MFMC_P_LFZO, 2.0, 3200, 0, 0, 0, 0, F_MUX, 1.2017,
         1e-15},
        /* Cx scales B down and keeps the slope: Fx ~ Kx kappa = 41504e-7 at kappa 1e-7 */
        {"mcmf 14.11", "LCX keeps BCD = Kx", MFMC_P_LCX, 1.3, 1600, 1e-7, 0, 0, 0, F_FX,
         0.0041504, 1e-6},
        /* and sets the asymptote Dx sin(Cx LCX pi/2) = 1600*1.2017*s(1.6064*1.3*pi/2) */
        {"mcmf 14.12", "LCX multiplies Cx", MFMC_P_LCX, 1.3, 1600, 1e6, 0, 0, 0, F_FX,
         -265.88935998674233, 1e-5},
        /* no alpha influence on Fx: Fx = Fx0 */
        {"mcmf 14.13", "LXAL multiplies Bxalpha", MFMC_P_LXAL, 0.0, 1600, 0.05, 0.2, 0, 0,
         F_FX, 1564.6913187535256, 1e-12},
        /* sigma_alpha(20 m/s) = 0.21959823696144623 (mcmf 6.1) */
        {"mcmf 14.14", "LSGAL multiplies sigma_alpha", MFMC_P_LSGAL, 2.0, 1600, 0, 0, 0, 20,
         F_SIGY, 0.43919647392289246, 1e-12},
        {"mcmf 14.15", "LSGKP multiplies sigma_kappa", MFMC_P_LSGKP, 3.0, 1600, 0, 0, 0, 20,
         F_SIGX, 0.3, 1e-15},
        /* c1 + c2 V + c3 V^2 < 0 (c2 = -1e-6, V = 20): the relaxation length is 0 */
        {"mcmf 14.16", "negative sigma polynomial -> 0", MFMC_P_MC_C2, -1e-6, 1600, 0, 0, 0,
         20, F_SIGY, 0.0, 0.0},
    };
    (void)state;
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const struct lambda_row *r = &rows[i];
        mfmc_params p;
        mfmc_mc_const c;
        mfmc_mc_forces f;
        char err[256];
        params_for(FRONT, &p);
        *mfmc_param_ptr(&p, r->param) = r->value;
        MFMC_CHECK_STATUS(r->id, mfmc_mc_prepare(&c, &p, err, sizeof err), MFMC_OK);
        eval(&c, &p, r->fz, r->kappa, r->alpha, r->gamma, r->vx, &f);
        MFMC_CHECK_CLOSE(r->id, r->what, field_of(&f, r->field), r->expected, r->tol);
    }
    /* LYKA = 0: no kappa influence on Fy, Fy = Fy0 */
    {
        mfmc_params p;
        mfmc_mc_const c;
        mfmc_mc_forces f;
        char err[256];
        params_for(FRONT, &p);
        p.LYKA = 0.0;
        assert_int_equal(mfmc_mc_prepare(&c, &p, err, sizeof err), MFMC_OK);
        eval(&c, &p, 1600.0, 0.3, 0.05, 0.0, 20.0, &f);
        MFMC_CHECK_CLOSE("mcmf 14.17", "LYKA multiplies Bykappa: Fy = Fy0(alpha 0.05)", f.fy,
                         -1202.9683771159762, 1e-12);
    }
}

/* ---- mcmf 7: ISO signs (thesis-model.md §1, [decision] of mc-magic-formula.md) ---- */

struct sign_row {
    const char *id;
    const char *what;
    enum set set;
    double fz, kappa, alpha, gamma;
    enum field field;
    int sign; /* expected sign of the field */
};

static void test_signs(void **state)
{
    static const struct sign_row rows[] = {
        {"mcmf 7.1", "alpha > 0 -> Fyw < 0", FRONT, 1600, 0, 0.05, 0, F_FY, -1},
        {"mcmf 7.2", "alpha > 0 -> Fyw < 0 (rear, low load)", REAR, 500, 0, 0.02, 0, F_FY, -1},
        {"mcmf 7.3", "alpha < 0 -> Fyw > 0", FRONT, 2000, 0, -0.1, 0, F_FY, 1},
        {"mcmf 7.4", "gamma > 0 (lean right) -> Fyw < 0", FRONT, 1600, 0, 0, 0.3, F_FY, -1},
        {"mcmf 7.5", "gamma > 0 -> Fyw < 0 (rear, 50 deg)", REAR, 1600, 0, 0, 50 * DEG, F_FY, -1},
        {"mcmf 7.6", "gamma < 0 -> Fyw > 0", REAR, 1200, 0, 0, -0.4, F_FY, 1},
        {"mcmf 7.7", "alpha > 0 -> aligning Mzw > 0", FRONT, 1600, 0, 0.03, 0, F_MZ, 1},
        {"mcmf 7.8", "alpha > 0 -> aligning Mzw > 0 (rear)", REAR, 1600, 0, 0.05, 0, F_MZ, 1},
        {"mcmf 7.9", "alpha < 0 -> Mzw < 0", FRONT, 1600, 0, -0.03, 0, F_MZ, -1},
        {"mcmf 7.10", "trail t > 0 near alpha = 0", FRONT, 1600, 0, 0.01, 0.3, F_T, 1},
        {"mcmf 7.11", "kappa > 0 (driving) -> Fxw > 0", FRONT, 1600, 0.05, 0, 0, F_FX, 1},
        {"mcmf 7.12", "kappa < 0 (braking) -> Fxw < 0", REAR, 1600, -0.05, 0.1, 0.3, F_FX, -1},
        {"mcmf 7.13", "Kya < 0 in ISO", FRONT, 1600, 0, 0, 0, F_KYA, -1},
        {"mcmf 7.14", "gamma > 0 -> contact point A at -y of C -> Mxw < 0 (A.21)", FRONT, 1600,
         0, 0, 0.5, F_MX, -1},
        {"mcmf 7.15", "gamma > 0 -> camber torque Mzr < 0 (turns into the lean)", FRONT, 1600,
         0, 0, 0.5, F_MZR, -1},
    };
    mfmc_params pf, pr;
    mfmc_mc_const cf, cr;
    (void)state;
    prepare_set(FRONT, &pf, &cf);
    prepare_set(REAR, &pr, &cr);
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const struct sign_row *r = &rows[i];
        mfmc_mc_forces f;
        double v;
        if (r->set == FRONT)
            eval(&cf, &pf, r->fz, r->kappa, r->alpha, r->gamma, 10.0, &f);
        else
            eval(&cr, &pr, r->fz, r->kappa, r->alpha, r->gamma, 10.0, &f);
        v = field_of(&f, r->field);
        if (!(v * r->sign > 0.0))
            fail_msg("[%s] %s: value %.17g has the wrong sign", r->id, r->what, v);
    }
}

/* ---- mcmf 8: continuity ---- */

struct cont_row {
    const char *id;
    const char *what;
    double fz, kappa, alpha, gamma; /* base point */
    int var;                        /* 0 alpha, 1 gamma, 2 kappa, 3 Fz: varied around 0 */
};

static void test_continuity(void **state)
{
    static const struct cont_row rows[] = {
        {"mcmf 8.1", "alpha = 0, with kappa and camber (sgn alpha in Ey, alpha_t)", 1600, 0.1,
         0, 0.5, 0},
        {"mcmf 8.2", "alpha = 0, braking, camber < 0", 1200, -0.2, 0, -0.7, 0},
        {"mcmf 8.3", "alpha = 0, pure slip", 1600, 0, 0, 0, 0},
        {"mcmf 8.4", "gamma = 0 (|gamma| in Bt, Dt, Dr)", 1600, 0.05, 0.1, 0, 1},
        {"mcmf 8.5", "gamma = 0, no slip", 2000, 0, 0, 0, 1},
        {"mcmf 8.6", "kappa = 0 (sgn kappa in Ex)", 1600, 0, 0.1, 0.4, 2},
        {"mcmf 8.7", "kappa = 0, no lateral slip", 800, 0, 0, 0, 2},
        {"mcmf 8.8", "Fz = 0 (lift-off)", 0, 0.1, 0.1, 0.5, 3},
    };
    static const double steps[] = {1e-12, 1e-9};
    mfmc_params pf, pr;
    mfmc_mc_const cf, cr;
    (void)state;
    prepare_set(FRONT, &pf, &cf);
    prepare_set(REAR, &pr, &cr);
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const struct cont_row *r = &rows[i];
        for (int s = 0; s < 2; s++) {
            const mfmc_mc_const *c = s ? &cr : &cf;
            const mfmc_params *p = s ? &pr : &pf;
            for (size_t j = 0; j < sizeof steps / sizeof steps[0]; j++) {
                double h = steps[j];
                double x[3][4]; /* at -h, 0, +h: fz, kappa, alpha, gamma */
                mfmc_mc_forces f[3];
                for (int m = 0; m < 3; m++) {
                    x[m][0] = r->fz; x[m][1] = r->kappa; x[m][2] = r->alpha;
                    x[m][3] = r->gamma;
                    {
                        int idx = r->var == 0 ? 2 : r->var == 1 ? 3 : r->var == 2 ? 1 : 0;
                        x[m][idx] += (m - 1) * h;
                    }
                    eval(c, p, x[m][0], x[m][1], x[m][2], x[m][3], 10.0, &f[m]);
                }
                /* A jump shows as a difference of the order of the value; a continuous
                 * output changes by at most (slope) * h <= 1e5 h in SI units. */
                for (int m = 0; m < 3; m += 2) {
                    const double tol = 1e5 * h + 1e-9;
                    static const enum field fl[] = {F_FX, F_FY, F_MZ, F_MX, F_T, F_MZR,
                                                    F_FY0NC, F_MUX, F_MUY, F_KXK, F_KYA};
                    for (size_t q = 0; q < sizeof fl / sizeof fl[0]; q++) {
                        double d = field_of(&f[m], fl[q]) - field_of(&f[1], fl[q]);
                        if (!(fabs(d) <= tol))
                            fail_msg("[%s] %s (%s, h %g, field %d): jump %.3g", r->id,
                                     r->what, s ? "rear" : "front", h, (int)fl[q], d);
                    }
                }
            }
        }
    }
    /* Fz <= 0: forces and moments exactly 0 */
    {
        mfmc_mc_forces f;
        eval(&cf, &pf, -50.0, 0.2, 0.3, 0.6, 10.0, &f);
        MFMC_CHECK_CLOSE("mcmf 8.9", "Fz < 0: Fx", f.fx, 0.0, 0.0);
        MFMC_CHECK_CLOSE("mcmf 8.9", "Fz < 0: Fy", f.fy, 0.0, 0.0);
        MFMC_CHECK_CLOSE("mcmf 8.9", "Fz < 0: Mz", f.mz, 0.0, 0.0);
        MFMC_CHECK_CLOSE("mcmf 8.9", "Fz < 0: Mx", f.mx, 0.0, 0.0);
        MFMC_CHECK_CLOSE("mcmf 8.9", "Fz < 0: sigma_alpha", f.sigmay, 0.0, 0.0);
        /* mux at Fz = 0 is pDx1 - pDx2 (dfz = -1) */
        MFMC_CHECK_CLOSE("mcmf 8.10", "Fz < 0: mux = pDx1 - pDx2", f.mux, 1.2017 + 0.0922,
                         1e-15);
    }
}

/* ---- mcmf 9: friction limit up to 85 deg camber ---- */

static void test_friction_limit(void **state)
{
    mfmc_params p[2];
    mfmc_mc_const c[2];
    (void)state;
    prepare_set(FRONT, &p[0], &c[0]);
    prepare_set(REAR, &p[1], &c[1]);
    for (int s = 0; s < 2; s++)
        for (double fz = 200.0; fz <= 4000.0; fz += 950.0)
            for (double g = -85.0; g <= 85.0; g += 5.0)
                for (double a = -90.0; a <= 90.0; a += 1.5)
                    for (double k = -0.6; k <= 0.61; k += 0.3) {
                        mfmc_mc_forces f;
                        eval(&c[s], &p[s], fz, k, a * DEG, g * DEG, 20.0, &f);
                        if (!(fabs(f.fy) <= f.muy * fz * (1.0 + 1e-12)))
                            fail_msg("[mcmf 9.1] |Fy| %.17g > Dy %.17g (Fz %g, k %g, a %g, "
                                     "g %g)", fabs(f.fy), f.muy * fz, fz, k, a, g);
                        if (!(fabs(f.fx) <= f.mux * fz * (1.0 + 1e-12)))
                            fail_msg("[mcmf 9.2] |Fx| %.17g > Dx %.17g", fabs(f.fx),
                                     f.mux * fz);
                        if (!(fabs(f.fy0) <= f.muy * fz * (1.0 + 1e-12)))
                            fail_msg("[mcmf 9.3] |Fy0| > Dy at g %g", g);
                    }
    /* at large camber the camber force is bounded by Dy, not growing past it (a camber
     * arctan outside the sine would give Dy + camber term here) */
    {
        mfmc_mc_forces f;
        eval(&c[0], &p[0], 1600.0, 0.0, 0.5, 80 * DEG, 20.0, &f);
        if (!(fabs(f.fy) <= 1.3 * 1600.0))
            fail_msg("[mcmf 9.4] Fy %.17g exceeds Dy at alpha 0.5, gamma 80 deg", f.fy);
    }
}

/* ---- mcmf 10: combined slip reduces the other force ---- */

static void test_combined_reduction(void **state)
{
    mfmc_params p[2];
    mfmc_mc_const c[2];
    (void)state;
    prepare_set(FRONT, &p[0], &c[0]);
    prepare_set(REAR, &p[1], &c[1]);
    for (int s = 0; s < 2; s++) {
        for (double g = 0.0; g <= 0.9; g += 0.3) {
            /* |Fy| falls as |kappa| grows at fixed alpha (G_ykappa < 1, decreasing) */
            double prev = INFINITY;
            for (double k = 0.0; k <= 0.5; k += 0.05) {
                mfmc_mc_forces f;
                eval(&c[s], &p[s], 1600.0, -k, 0.05, g, 20.0, &f);
                if (!(fabs(f.fy) < prev || k == 0.0))
                    fail_msg("[mcmf 10.1] |Fy| does not drop with kappa (%g, g %g)", k, g);
                if (!(f.gyk <= 1.0 && (k > 0.0 || f.gyk == 1.0)))
                    fail_msg("[mcmf 10.2] G_ykappa %.17g at kappa %g", f.gyk, k);
                prev = fabs(f.fy);
            }
            /* |Fx| falls as |alpha| grows at fixed kappa */
            prev = INFINITY;
            for (double a = 0.0; a <= 0.3; a += 0.03) {
                mfmc_mc_forces f;
                eval(&c[s], &p[s], 1600.0, 0.1, a, g, 20.0, &f);
                if (!(fabs(f.fx) < prev || a == 0.0))
                    fail_msg("[mcmf 10.3] |Fx| does not drop with alpha (%g, g %g)", a, g);
                if (!(f.gxa <= 1.0 && (a > 0.0 || f.gxa == 1.0)))
                    fail_msg("[mcmf 10.4] G_xalpha %.17g at alpha %g", f.gxa, a);
                prev = fabs(f.fx);
            }
        }
    }
    /* combined = G * pure, exactly as the formula says */
    {
        mfmc_mc_forces f;
        eval(&c[0], &p[0], 1600.0, 0.05, 0.1, 0.3, 20.0, &f);
        MFMC_CHECK_CLOSE("mcmf 10.5", "Fx = G_xalpha Fx0", f.fx, f.gxa * f.fx0, 1e-15);
        MFMC_CHECK_CLOSE("mcmf 10.6", "Fy = G_ykappa Fy0", f.fy, f.gyk * f.fy0, 1e-15);
        MFMC_CHECK_CLOSE("mcmf 10.7", "Mz = -t Fy00' + Mzr (A.18)", f.mz,
                         -f.t * f.fy0_nocamber + f.mzr, 1e-14);
    }
}

/* ---- mcmf 11: symmetry with the asymmetric terms (rBy3, QSX1) zeroed ---- */

static void test_symmetry(void **state)
{
    mfmc_params p[2];
    mfmc_mc_const c[2];
    char err[256];
    (void)state;
    for (int s = 0; s < 2; s++) {
        params_for(s ? REAR : FRONT, &p[s]);
        p[s].MC_RBY3 = 0.0;
        p[s].QSX1 = 0.0;
        assert_int_equal(mfmc_mc_prepare(&c[s], &p[s], err, sizeof err), MFMC_OK);
    }
    for (int s = 0; s < 2; s++)
        for (double fz = 300.0; fz <= 3000.0; fz += 900.0)
            for (double k = -0.3; k <= 0.31; k += 0.15)
                for (double a = 0.0; a <= 0.8; a += 0.1)
                    for (double g = -1.2; g <= 1.21; g += 0.3) {
                        mfmc_mc_forces f, m;
                        eval(&c[s], &p[s], fz, k, a, g, 10.0, &f);
                        eval(&c[s], &p[s], fz, k, -a, -g, 10.0, &m);
                        MFMC_CHECK_CLOSE_S("mcmf 11.1", "Fy(-a,-g) = -Fy", m.fy, -f.fy, 1e-13, 1.0);
                        MFMC_CHECK_CLOSE_S("mcmf 11.2", "Fx(-a,-g) = Fx", m.fx, f.fx, 1e-13, 1.0);
                        MFMC_CHECK_CLOSE_S("mcmf 11.3", "Mz(-a,-g) = -Mz", m.mz, -f.mz, 1e-12, 1.0);
                        MFMC_CHECK_CLOSE_S("mcmf 11.4", "Mx(-a,-g) = -Mx", m.mx, -f.mx, 1e-12, 1.0);
                        MFMC_CHECK_CLOSE_S("mcmf 11.5", "t(-a,-g) = t", m.t, f.t, 1e-12, 1e-3);
                    }
    /* and with rBy3 as published the symmetry is broken under combined slip (so the test
     * above is not trivially satisfied) */
    {
        mfmc_params q;
        mfmc_mc_const cq;
        mfmc_mc_forces f, m;
        prepare_set(FRONT, &q, &cq);
        eval(&cq, &q, 1600.0, 0.2, 0.1, 0.3, 10.0, &f);
        eval(&cq, &q, 1600.0, 0.2, -0.1, -0.3, 10.0, &m);
        if (!(fabs(m.fy + f.fy) > 1.0))
            fail_msg("[mcmf 11.6] rBy3 should make Fy asymmetric under combined slip");
    }
}

/* ---- mcmf 12: finite everywhere ---- */

static void test_finite(void **state)
{
    static const double fzs[] = {-1e300, -100, 0, 5e-324, 1e-300, 1e-9, 1, 100, 1600, 5000,
                                 20000, 1e6, 1e300};
    static const double ks[] = {-1e300, -10, -1, -0.3, -1e-12, 0, 1e-12, 0.1, 1, 10, 1e300};
    static const double as[] = {-1e300, -3, -PI / 2, -1, -0.3, -1e-12, 0, 1e-12, 0.3, 1,
                                PI / 2, 3, 1e300};
    static const double gs[] = {-1e300, -2, -PI / 2, -85 * DEG, -0.5, -1e-12, 0, 1e-12, 0.5,
                                55 * DEG, 85 * DEG, 89.99 * DEG, PI / 2, 2, 1e300};
    static const double vs[] = {-1e300, -10, 0, 30, 1e300};
    mfmc_params p[2];
    mfmc_mc_const c[2];
    size_t n = 0;
    (void)state;
    prepare_set(FRONT, &p[0], &c[0]);
    prepare_set(REAR, &p[1], &c[1]);
#define N_(x) (sizeof(x) / sizeof((x)[0]))
    for (int s = 0; s < 2; s++)
        for (size_t i = 0; i < N_(fzs); i++)
            for (size_t j = 0; j < N_(ks); j++)
                for (size_t k = 0; k < N_(as); k++)
                    for (size_t l = 0; l < N_(gs); l++)
                        for (size_t m = 0; m < N_(vs); m++) {
                            mfmc_mc_forces f;
                            eval(&c[s], &p[s], fzs[i], ks[j], as[k], gs[l], vs[m], &f);
                            n++;
                            if (!mfmc_test_all_finite((const double *)(const void *)&f,
                                                      sizeof f / sizeof(double)))
                                fail_msg("[mcmf 12.1] non-finite output at Fz %g k %g a %g "
                                         "g %g V %g", fzs[i], ks[j], as[k], gs[l], vs[m]);
                        }
    /* dense physical sweep: alpha to +-90 deg, kappa -1..1, gamma to +-85 deg */
    for (int s = 0; s < 2; s++)
        for (double fz = 0.0; fz <= 6000.0; fz += 750.0)
            for (double k = -1.0; k <= 1.0; k += 0.125)
                for (double a = -90.0; a <= 90.0; a += 3.0)
                    for (double g = -85.0; g <= 85.0; g += 5.0) {
                        mfmc_mc_forces f;
                        eval(&c[s], &p[s], fz, k, a * DEG, g * DEG, 15.0, &f);
                        n++;
                        if (!mfmc_test_all_finite((const double *)(const void *)&f,
                                                  sizeof f / sizeof(double)))
                            fail_msg("[mcmf 12.2] non-finite output at Fz %g k %g a %g g %g",
                                     fz, k, a, g);
                    }
    assert_true(n > 100000);
#undef N_
}

/* A valid but extreme set: friction Dx through 0 at 13 Fz0, Ky0 through 0 near 4.3 Fz0
 * (pKy2 = 3), huge exp(pKx3 dfz), Et = 1 exactly at gamma = 0 (so B x (1 - E) meets an
 * infinite B x if one were formed).  Every output must stay finite. */
static void test_finite_extreme_set(void **state)
{
    static const double fzs[] = {0, 1e-3, 1600, 6928, 6930, 20827, 20828.8, 20830, 79999,
                                 80000, 1e9};
    static const double ks[] = {-1e300, -1e6, -1, -1e-9, 0, 1e-9, 1, 1e6, 1e300};
    static const double as[] = {-1e300, -PI / 2, -1e-9, 0, 1e-9, 0.5, PI / 2, 1e300};
    static const double gs[] = {-PI / 2, -0.5, 0, 1e-9, 0.5, 85 * DEG, PI / 2, 1e300};
    mfmc_params p;
    mfmc_mc_const c;
    char err[256];
    (void)state;
    params_for(FRONT, &p);
    p.MC_PKX3 = 10.0;
    p.MC_PDY2 = 10.0;
    p.MC_PDX2 = -0.1;
    p.MC_PKY2 = 3.0;
    p.MC_QEZ1 = 1.0;
    p.MC_QEZ2 = 0.0;
    p.MC_PEX1 = 1.0;
    p.MC_PEX2 = 0.0;
    p.MC_PEX3 = 0.0;
    p.MC_PEX4 = 0.0;
    assert_int_equal(mfmc_mc_prepare(&c, &p, err, sizeof err), MFMC_OK);
    for (size_t i = 0; i < sizeof fzs / sizeof fzs[0]; i++)
        for (size_t j = 0; j < sizeof ks / sizeof ks[0]; j++)
            for (size_t k = 0; k < sizeof as / sizeof as[0]; k++)
                for (size_t l = 0; l < sizeof gs / sizeof gs[0]; l++) {
                    mfmc_mc_forces f;
                    eval(&c, &p, fzs[i], ks[j], as[k], gs[l], 30.0, &f);
                    if (!mfmc_test_all_finite((const double *)(const void *)&f,
                                              sizeof f / sizeof(double)))
                        fail_msg("[mcmf 12.3] non-finite output (extreme set) at Fz %g k %g "
                                 "a %g g %g", fzs[i], ks[j], as[k], gs[l]);
                }
}

/* ---- mcmf 13: mfmc_mc_prepare validation ---- */

struct prep_row {
    const char *id;
    int param;       /* parameter to change */
    double value;
    int expected;    /* status */
    const char *msg; /* the key the message must name */
};

static void test_prepare(void **state)
{
    static const struct prep_row rows[] = {
        {"mcmf 13.1", MFMC_P_MC_CX, 1.6064, MFMC_OK, ""},
        {"mcmf 13.2", MFMC_P_FNOMIN, 0.0, MFMC_EPARAM, "FNOMIN"},
        {"mcmf 13.3", MFMC_P_LFZO, -1.0, MFMC_EPARAM, "LFZO"},
        {"mcmf 13.4", MFMC_P_MC_CX, 0.0, MFMC_EPARAM, "MC_CX"},
        {"mcmf 13.5", MFMC_P_LCX, 0.0, MFMC_EPARAM, "LCX"},
        {"mcmf 13.6", MFMC_P_MC_CY, -0.8, MFMC_EPARAM, "MC_CY"},
        {"mcmf 13.7", MFMC_P_MC_CGAMMA, 0.0, MFMC_EPARAM, "MC_CGAMMA"},
        {"mcmf 13.8", MFMC_P_MC_PKY1, -22.841, MFMC_EPARAM, "MC_PKY1"},
        {"mcmf 13.9", MFMC_P_MC_PKX1, -25.94, MFMC_EPARAM, "MC_PKX1"},
        {"mcmf 13.10", MFMC_P_MC_PKY3, 0.0, MFMC_EPARAM, "MC_PKY3"},
        {"mcmf 13.11", MFMC_P_MC_PKY4, -2.0, MFMC_EPARAM, "MC_PKY4"},
        {"mcmf 13.12", MFMC_P_MC_PKY5, -0.5, MFMC_EPARAM, "MC_PKY5"},
        {"mcmf 13.13", MFMC_P_MC_PDY3, -1.0, MFMC_EPARAM, "MC_PDY3"},
        {"mcmf 13.14", MFMC_P_MC_PDY1, 0.0, MFMC_EPARAM, "MC_PDY1"},
        {"mcmf 13.15", MFMC_P_MC_PDX1, NAN, MFMC_EPARAM, "MC_PDX1"},
        {"mcmf 13.16", MFMC_P_MC_PKX3, 20.0, MFMC_EPARAM, "MC_PKX3"},
        {"mcmf 13.17", MFMC_P_MC_PDY2, -11.0, MFMC_EPARAM, "MC_PDY2"},
        {"mcmf 13.18", MFMC_P_MC_RC, -0.06, MFMC_EPARAM, "MC_RC"},
        {"mcmf 13.19", MFMC_P_MC_SIGMA_KAPPA, -0.1, MFMC_EPARAM, "MC_SIGMA_KAPPA"},
        {"mcmf 13.20", MFMC_P_LMUY, 0.0, MFMC_EPARAM, "LMUY"},
        {"mcmf 13.21", MFMC_P_LMUX, -1.0, MFMC_EPARAM, "LMUX"},
        {"mcmf 13.22", MFMC_P_LKY, 0.0, MFMC_EPARAM, "LKY"},
        {"mcmf 13.23", MFMC_P_UNLOADED_RADIUS, 0.0, MFMC_EPARAM, "UNLOADED_RADIUS"},
        {"mcmf 13.24", MFMC_P_MC_CGAMMA, INFINITY, MFMC_EPARAM, "MC_CGAMMA"},
        {"mcmf 13.25", MFMC_P_QSX2, NAN, MFMC_EPARAM, "QSX2"},
        {"mcmf 13.26", MFMC_P_MC_C3, -INFINITY, MFMC_EPARAM, "MC_C3"},
    };
    (void)state;
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        mfmc_params p;
        mfmc_mc_const c, before;
        char err[256];
        int st;
        params_for(FRONT, &p);
        *mfmc_param_ptr(&p, rows[i].param) = rows[i].value;
        memset(&c, 0x5a, sizeof c);
        before = c;
        st = mfmc_mc_prepare(&c, &p, err, sizeof err);
        MFMC_CHECK_STATUS(rows[i].id, st, rows[i].expected);
        if (st != MFMC_OK) {
            if (!strstr(err, rows[i].msg))
                fail_msg("[%s] message \"%s\" does not name %s", rows[i].id, err,
                         rows[i].msg);
            /* nothing else changed */
            assert_memory_equal(&c, &before, sizeof c);
        }
    }
    /* NULL arguments and a NULL error buffer */
    {
        mfmc_params p;
        mfmc_mc_const c;
        params_for(FRONT, &p);
        MFMC_CHECK_STATUS("mcmf 13.27", mfmc_mc_prepare(NULL, &p, NULL, 0), MFMC_EINVAL);
        MFMC_CHECK_STATUS("mcmf 13.28", mfmc_mc_prepare(&c, NULL, NULL, 0), MFMC_EINVAL);
        p.MC_CX = 0.0;
        MFMC_CHECK_STATUS("mcmf 13.29", mfmc_mc_prepare(&c, &p, NULL, 0), MFMC_EPARAM);
    }
}

/* mcmf 15: one double against another, bit for bit (a NaN would differ from itself) */
static void expect_bits(const char *id, const char *what, double got, double want,
                        double fz, double k, double a, double g)
{
    if (memcmp(&got, &want, sizeof got) != 0)
        fail_msg("[%s] %s: %.17g against %.17g at Fz %g, kappa %g, alpha %g, gamma %g", id,
                 what, got, want, fz, k, a, g);
}

static void test_v3_entries(void **state)
{
    static const struct {
        const char *id;
        enum set set;
        double fz[4];          /* loads [N] */
        double kmax, amax, gmax; /* the grid: -max ... max in 9 steps, 0 among them */
        double vx;
    } rows[] = {
        {"mcmf 15.1", FRONT, {300, 1600, 3000, 6000}, 0.3, 0.3, 60 * DEG, 20},
        {"mcmf 15.2", REAR, {500, 2500, 4000, 9000}, 0.3, 0.3, 60 * DEG, 40},
        {"mcmf 15.3", FRONT, {0, -100, 1e-9, 1e7}, 1.0, 1.5, 89 * DEG, 0.5},
        {"mcmf 15.4", REAR, {1600, 1600, 1600, 1600}, 2e6, 2e6, 3.0, 1e5},
        {"mcmf 15.5", FRONT, {1600, 800, 2400, 4000}, 1e-5, 1e-5, 1e-5, 10},
    };
    int cpu = mfmc_cpu_level();
    (void)state;
    if (!mfmc_mc_v3_available(cpu))
        print_message("no x86-64-v3 build of the motorcycle entries here: forces_only only\n");
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        mfmc_params p;
        mfmc_mc_const c;
        mfmc_tyre *tyre = NULL;
        char err[256];
        size_t npts = 0;
        prepare_set(rows[i].set, &p, &c);
        p.MC_CONTOUR_A = 0.5; /* the improved model's contour (fractions of WIDTH) */
        p.MC_CONTOUR_B = 0.6667;
        MFMC_CHECK_STATUS(rows[i].id, mfmc_tyre_create(&p, NULL, &tyre, err, sizeof err),
                          MFMC_OK);
        for (int l = 0; l < 4; l++)
            for (int ik = 0; ik < 9; ik++)
                for (int ia = 0; ia < 9; ia++)
                    for (int ig = 0; ig < 9; ig++) {
                        double fz = rows[i].fz[l], k = rows[i].kmax * (ik - 4) / 4.0;
                        double a = rows[i].amax * (ia - 4) / 4.0;
                        double g = rows[i].gmax * (ig - 4) / 4.0;
                        mfmc_mc_forces base, v3;
                        double fx, fy;
                        mfmc_mc_eval(&c, &p, fz, k, a, g, rows[i].vx, &base);
                        mfmc_mc_forces_only(&c, fz, k, a, g, &fx, &fy);
                        expect_bits(rows[i].id, "forces_only Fx", fx, base.fx, fz, k, a, g);
                        expect_bits(rows[i].id, "forces_only Fy", fy, base.fy, fz, k, a, g);
                        npts++;
                        if (!mfmc_mc_v3_available(cpu))
                            continue;
                        memset(&v3, 0x5a, sizeof v3);
                        mfmc_mc_eval_v3(&c, fz, k, a, g, rows[i].vx, &v3);
#define MFMC_EXPECT_V3(f) expect_bits(rows[i].id, "v3 " #f, v3.f, base.f, fz, k, a, g);
                        MFMC_MC_FORCES_DOUBLES(MFMC_EXPECT_V3)
#undef MFMC_EXPECT_V3
                        mfmc_mc_forces_only_v3(&c, fz, k, a, g, &fx, &fy);
                        expect_bits(rows[i].id, "v3 forces_only Fx", fx, base.fx, fz, k, a, g);
                        expect_bits(rows[i].id, "v3 forces_only Fy", fy, base.fy, fz, k, a, g);
                        /* the point in the thesis pipeline (mc_point.c), both models, with
                         * and without the limit checks: every double and the flags */
                        for (int m = 0; m < 4; m++) {
                            mfmc_result rb, rv;
                            const int improved = m & 1, checks = m >> 1;
                            mfmc_mc_steady_point(&tyre->mc, &tyre->p, &tyre->g, improved,
                                                 checks, fz, k, a, g, rows[i].vx, 0.0, 0.0,
                                                 0.0, 0, &rb);
                            memset(&rv, 0x5a, sizeof rv);
                            mfmc_mc_steady_point_v3(&tyre->mc, &tyre->p, &tyre->g, improved,
                                                    checks, fz, k, a, g, rows[i].vx, 0.0, 0.0,
                                                    0.0, 0, &rv);
                            for (int f = 0; f < MFMC_FIELD_COUNT; f++)
                                expect_bits(rows[i].id, mfmc_field_name(f),
                                            mfmc_result_field(&rv, f),
                                            mfmc_result_field(&rb, f), fz, k, a, g);
                            assert_int_equal(rv.flags, rb.flags);
                            assert_int_equal(rv.model, rb.model);
                        }
                    }
        assert_int_equal(npts, 4 * 9 * 9 * 9);
        mfmc_tyre_free(&tyre);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_values),
        cmocka_unit_test(test_signs),
        cmocka_unit_test(test_continuity),
        cmocka_unit_test(test_friction_limit),
        cmocka_unit_test(test_combined_reduction),
        cmocka_unit_test(test_symmetry),
        cmocka_unit_test(test_finite),
        cmocka_unit_test(test_finite_extreme_set),
        cmocka_unit_test(test_prepare),
        cmocka_unit_test(test_scaling),
        cmocka_unit_test(test_v3_entries),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
