/*
 * fit_mf.c -- the stages of the Magic Formula fit (fit_mf.h).
 *
 * Stage order and grouping as MF-Tool and Pacejka (2012, sec. 4.3.2) fit a tyre: each
 * force first at the nominal load, upright, nominal pressure (the shape, peak, stiffness
 * and shifts: C, D, E, K, SH, SV), then over the loads (the dfz terms), the cambers (the
 * gamma terms), the pressures (the dpi terms of MF 6.x, Besselink et al. 2010); then the
 * combined-slip weighting functions G (eqs. 4.E50-4.E67 of the book), then the aligning
 * moment (trail and residual moment, 4.E31-4.E49) the same way, then Mx (MX-2 of
 * mf6-equations.md) and My (MY-2).  Keys a family does not read (mfmc_param_used) are left
 * out of its stages.
 *
 * Bounds: the sign and range conventions of MF 6.x -- C > 0 (PCX1, PCY1, QCZ1, RCX1, RCY1),
 * the friction D, the slip stiffness K, QBZ1 (Bt > 0), QDZ1 (trail) and RBX1/RBY1 keep the
 * sign of their start value, the curvature factors E <= 1 (PEX1, PEY1, QEZ1, REX1, REY1),
 * the load exponents limited.  The residual-torque slope Br = QBZ9 + QBZ10 By Cy (MZ0-11):
 * at one load By Cy is a constant, so the nominal stage fits QBZ9 alone (from two starts:
 * tyres range from Br ~ 10 to ~ 200), and QBZ10 joins where the load varies -- and after the fit MFeval's coefficientCheck rules over the
 * grid of the .tir ranges (mf_coefficient_check).
 */
#include "fit_mf.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mfmc/batch.h"
#include "mfmc/mfmc.h"

#define DEG (3.14159265358979323846 / 180.0)

/* point selections of a stage */
#define SEL_NOM_FZ 1
#define SEL_NOM_G 2
#define SEL_NOM_P 4
/* what a stage needs to be identifiable */
#define NEED_FZ 1
#define NEED_G 2
#define NEED_P 4

struct stage_def {
    const char *id, *group, *title;
    int channel, kinds, sel, need, estimate;
    const char *keys[MF_STAGE_MAX_KEYS + 1];
    /* typical values (Pacejka 2012, table 4.2 ranges) to try as a second start; the
     * better of the two solutions is kept (combined-slip and Mx stages, whose start values
     * in a generic file are often in another basin) */
    const char *alt;
    /* 1: a stage whose keys go into the joint stage of its channel (the pure ones, and
     * Mz's combined one); 2: that joint refinement: every key the stages before it with
     * the same channel and mark 1 fitted, on all the joint stage's sweeps */
    int pure;
};

static const struct stage_def stages[] = {
    {"fy0_nominal", "fy", "pure Fy, nominal load, upright", MF_V_FY, MF_SW_LAT,
     SEL_NOM_FZ | SEL_NOM_G | SEL_NOM_P, 0, 1,
     {"PCY1", "PDY1", "PEY1", "PEY3", "PKY1", "PHY1", "PVY1"}, NULL, 1},
    {"fy0_load", "fy", "pure Fy, load dependence", MF_V_FY, MF_SW_LAT, SEL_NOM_G | SEL_NOM_P,
     NEED_FZ, 0,
     {"PCY1", "PDY1", "PDY2", "PEY1", "PEY2", "PEY3", "PKY1", "PKY2", "PKY4", "PHY1", "PHY2",
      "PVY1", "PVY2"}, NULL, 1},
    {"fy0_camber", "fy", "pure Fy, camber", MF_V_FY, MF_SW_LAT, SEL_NOM_P, NEED_G, 0,
     {"PDY3", "PEY4", "PEY5", "PKY3", "PKY5", "PKY6", "PKY7", "PHY3", "PVY3", "PVY4"}, NULL, 1},
    {"fy0_pressure", "fy", "pure Fy, inflation pressure", MF_V_FY, MF_SW_LAT, SEL_NOM_G,
     NEED_P, 0, {"PPY1", "PPY2", "PPY3", "PPY4", "PPY5"}, NULL, 1},
    {"fy0_all", "fy", "pure Fy, all keys of the fy stages together", MF_V_FY, MF_SW_LAT, 0, 0,
     0, {NULL}, NULL, 2},
    {"fx0_nominal", "fx", "pure Fx, nominal load, upright", MF_V_FX, MF_SW_LONG,
     SEL_NOM_FZ | SEL_NOM_G | SEL_NOM_P, 0, 2,
     {"PCX1", "PDX1", "PEX1", "PEX4", "PKX1", "PHX1", "PVX1"}, NULL, 1},
    {"fx0_load", "fx", "pure Fx, load dependence", MF_V_FX, MF_SW_LONG, SEL_NOM_G | SEL_NOM_P,
     NEED_FZ, 0,
     {"PCX1", "PDX1", "PDX2", "PEX1", "PEX2", "PEX3", "PEX4", "PKX1", "PKX2", "PKX3", "PHX1",
      "PHX2", "PVX1", "PVX2"}, NULL, 1},
    {"fx0_camber", "fx", "pure Fx, camber", MF_V_FX, MF_SW_LONG, SEL_NOM_P, NEED_G, 0,
     {"PDX3"}, NULL, 1},
    {"fx0_pressure", "fx", "pure Fx, inflation pressure", MF_V_FX, MF_SW_LONG, SEL_NOM_G,
     NEED_P, 0, {"PPX1", "PPX2", "PPX3", "PPX4"}, NULL, 1},
    {"fx0_all", "fx", "pure Fx, all keys of the fx stages together", MF_V_FX, MF_SW_LONG, 0, 0,
     0, {NULL}, NULL, 2},
    {"fx_combined", "comb", "combined slip Fx (G_xa)", MF_V_FX, MF_SW_LAT | MF_SW_COMB, 0, 0, 0,
     {"RBX1", "RBX2", "RBX3", "RCX1", "REX1", "REX2", "RHX1"},
     "RBX1=13,RBX2=10,RBX3=0,RCX1=1,REX1=-0.5,REX2=0,RHX1=0", 0},
    {"fy_combined", "comb", "combined slip Fy (G_yk, S_Vyk)", MF_V_FY, MF_SW_LONG | MF_SW_COMB, 0, 0, 0,
     {"RBY1", "RBY2", "RBY3", "RBY4", "RCY1", "REY1", "REY2", "RHY1", "RHY2", "RVY1", "RVY2",
      "RVY3", "RVY4", "RVY5", "RVY6"},
     "RBY1=10,RBY2=10,RBY3=0,RBY4=0,RCY1=1,REY1=-0.5,REY2=0,RHY1=0,RHY2=0", 0},
    {"mz0_nominal", "mz", "pure Mz, nominal load, upright", MF_V_MZ, MF_SW_LAT,
     SEL_NOM_FZ | SEL_NOM_G | SEL_NOM_P, 0, 0,
     {"QBZ1", "QBZ9", "QCZ1", "QDZ1", "QDZ6", "QEZ1", "QEZ4", "QHZ1"}, "QBZ9=100", 1},
    {"mz0_load", "mz", "pure Mz, load dependence", MF_V_MZ, MF_SW_LAT, SEL_NOM_G | SEL_NOM_P,
     NEED_FZ, 0,
     {"QBZ1", "QBZ2", "QBZ3", "QBZ9", "QBZ10", "QCZ1", "QDZ1", "QDZ2", "QDZ6", "QDZ7", "QEZ1",
      "QEZ2", "QEZ3", "QEZ4", "QHZ1", "QHZ2"}, NULL, 1},
    {"mz0_camber", "mz", "pure Mz, camber", MF_V_MZ, MF_SW_LAT, SEL_NOM_P, NEED_G, 0,
     {"QBZ4", "QBZ5", "QBZ9", "QBZ10", "QDZ3", "QDZ4", "QDZ8", "QDZ9", "QDZ10", "QDZ11", "QEZ5",
      "QHZ3", "QHZ4"}, NULL, 1},
    {"mz0_pressure", "mz", "pure Mz, inflation pressure", MF_V_MZ, MF_SW_LAT, SEL_NOM_G,
     NEED_P, 0, {"PPZ1", "PPZ2"}, NULL, 1},
    {"mz_combined", "mz", "combined slip Mz (s)", MF_V_MZ, MF_SW_LONG | MF_SW_COMB, 0, 0, 0,
     {"SSZ1", "SSZ2", "SSZ3", "SSZ4"}, NULL, 1},
    /* Mz's joint stage takes every sweep: the kappa sweeps test the residual torque's
     * slope Br and the trail at alpha_eq (book 4.E75-4.E78) beyond what the alpha sweeps do */
    {"mz_all", "mz", "Mz, all keys of the mz stages together, every sweep", MF_V_MZ,
     MF_SW_LAT | MF_SW_LONG | MF_SW_COMB, 0, 0, 0, {NULL}, NULL, 2},
    /* Mx (MX-2): first the terms linear in the keys, then the whole TNO form (by separable
     * least squares first, mx_solve); QSX12-14 (the alternative form, MX-3) only when the
     * start file uses them */
    {"mx_linear", "mx", "overturning moment Mx, linear terms", MF_V_MX,
     MF_SW_LAT | MF_SW_LONG | MF_SW_COMB, 0, 0, 0,
     {"QSX1", "QSX2", "QSX3", "QSX12", "QSX13", "QSX14", "PPMX1"}, NULL, 0},
    {"mx", "mx", "overturning moment Mx", MF_V_MX, MF_SW_LAT | MF_SW_LONG | MF_SW_COMB, 0, 0,
     0,
     {"QSX1", "QSX2", "QSX3", "QSX4", "QSX5", "QSX6", "QSX7", "QSX8", "QSX9", "QSX10", "QSX11",
      "QSX12", "QSX13", "QSX14", "PPMX1"}, NULL, 0},
    {"my", "my", "rolling resistance moment My", MF_V_MY, MF_SW_LAT | MF_SW_LONG | MF_SW_COMB,
     0, 0, 0, {"QSY1", "QSY2", "QSY3", "QSY4", "QSY5", "QSY6", "QSY7", "QSY8"}, NULL, 0},
};
#define NSTAGES (sizeof stages / sizeof stages[0])

/* The motorcycle form (FITTYP 97; mc-magic-formula.md, de Vries & Pacejka 1997), evaluated
 * with the file's model (improved by default): the same order; its camber stage holds the
 * camber force (C_gamma, E_gamma, K_gamma = (pKy6 + pKy7 dfz) Fz) and the camber terms of
 * Ky, Dy, Ey; the residual torque Dr exists only with camber, so Br (QBZ9, QBZ10) is fitted
 * there. */
static const struct stage_def mc_stages[] = {
    {"fy0_nominal", "fy", "pure Fy, nominal load, upright", MF_V_FY, MF_SW_LAT,
     SEL_NOM_FZ | SEL_NOM_G | SEL_NOM_P, 0, 0, {"MC_CY", "MC_PDY1", "MC_PEY1", "MC_PKY1"},
     NULL, 1},
    {"fy0_load", "fy", "pure Fy, load dependence", MF_V_FY, MF_SW_LAT, SEL_NOM_G | SEL_NOM_P,
     NEED_FZ, 0, {"MC_CY", "MC_PDY1", "MC_PDY2", "MC_PEY1", "MC_PKY1", "MC_PKY2", "MC_PKY3"},
     NULL, 1},
    {"fy0_camber", "fy", "pure Fy, camber (lean)", MF_V_FY, MF_SW_LAT, SEL_NOM_P, NEED_G, 0,
     {"MC_PDY3", "MC_PEY2", "MC_PEY4", "MC_PKY4", "MC_PKY5", "MC_CGAMMA", "MC_PKY6",
      "MC_PKY7", "MC_EGAMMA"}, NULL, 1},
    {"fy0_all", "fy", "pure Fy, all keys of the fy stages together", MF_V_FY, MF_SW_LAT, 0, 0,
     0, {NULL}, NULL, 2},
    {"fx0_nominal", "fx", "pure Fx, nominal load, upright", MF_V_FX, MF_SW_LONG,
     SEL_NOM_FZ | SEL_NOM_G | SEL_NOM_P, 0, 0,
     {"MC_CX", "MC_PDX1", "MC_PEX1", "MC_PEX4", "MC_PKX1"}, NULL, 1},
    {"fx0_load", "fx", "pure Fx, load dependence", MF_V_FX, MF_SW_LONG, SEL_NOM_G | SEL_NOM_P,
     NEED_FZ, 0,
     {"MC_CX", "MC_PDX1", "MC_PDX2", "MC_PEX1", "MC_PEX2", "MC_PEX3", "MC_PEX4", "MC_PKX1",
      "MC_PKX2", "MC_PKX3"}, NULL, 1},
    {"fx0_all", "fx", "pure Fx, all keys of the fx stages together", MF_V_FX, MF_SW_LONG, 0,
     0, 0, {NULL}, NULL, 2},
    {"fx_combined", "comb", "combined slip Fx (cosine weighting)", MF_V_FX,
     MF_SW_LAT | MF_SW_COMB, 0, 0, 0, {"MC_CXA", "MC_RBX1", "MC_RBX2"}, NULL, 0},
    {"fy_combined", "comb", "combined slip Fy (cosine weighting)", MF_V_FY,
     MF_SW_LONG | MF_SW_COMB, 0, 0, 0, {"MC_RBY1", "MC_RBY2", "MC_RBY3", "MC_CYK"}, NULL, 0},
    {"mz0_nominal", "mz", "pure Mz, nominal load, upright", MF_V_MZ, MF_SW_LAT,
     SEL_NOM_FZ | SEL_NOM_G | SEL_NOM_P, 0, 0, {"MC_CT", "MC_QBZ1", "MC_QDZ1", "MC_QEZ1"},
     NULL, 1},
    {"mz0_load", "mz", "pure Mz, load dependence", MF_V_MZ, MF_SW_LAT, SEL_NOM_G | SEL_NOM_P,
     NEED_FZ, 0,
     {"MC_CT", "MC_QBZ1", "MC_QBZ2", "MC_QDZ1", "MC_QDZ2", "MC_QEZ1", "MC_QEZ2"}, NULL, 1},
    {"mz0_camber", "mz", "pure Mz, camber (lean)", MF_V_MZ, MF_SW_LAT, SEL_NOM_P, NEED_G, 0,
     {"MC_QBZ5", "MC_QBZ6", "MC_QBZ9", "MC_QBZ10", "MC_QDZ3", "MC_QDZ4", "MC_QDZ8", "MC_QDZ9",
      "MC_QDZ10", "MC_QDZ11", "MC_QEZ5", "MC_QHZ3", "MC_QHZ4"}, NULL, 1},
    {"mz_all", "mz", "Mz, all keys of the mz stages together, every sweep", MF_V_MZ,
     MF_SW_LAT | MF_SW_LONG | MF_SW_COMB, 0, 0, 0, {NULL}, NULL, 2},
    {"mx_linear", "mx", "overturning moment Mx (A.21)", MF_V_MX,
     MF_SW_LAT | MF_SW_LONG | MF_SW_COMB, 0, 0, 0, {"QSX1", "QSX2", "QSX3"}, NULL, 0},
    {"my", "my", "rolling resistance moment My", MF_V_MY, MF_SW_LAT | MF_SW_LONG | MF_SW_COMB,
     0, 0, 0, {"QSY1", "QSY5", "QSY6"}, NULL, 0},
};
#define NMCSTAGES (sizeof mc_stages / sizeof mc_stages[0])

/* ---- bounds ---------------------------------------------------------------------------- */

/* lo, hi; sign: 1 = the magnitude range [lo, hi] with the sign of the start value */
struct bound {
    const char *key;
    double lo, hi;
    int sign;
};

static const struct bound bounds[] = {
    {"PCX1", 0.1, 5.0, 0}, {"PCY1", 0.1, 5.0, 0}, {"QCZ1", 0.1, 5.0, 0},
    {"MC_CX", 0.1, 5.0, 0}, {"MC_CY", 0.1, 5.0, 0}, {"MC_CT", 0.1, 5.0, 0},
    {"MC_CXA", 0.1, 5.0, 0}, {"MC_CYK", 0.1, 5.0, 0}, {"MC_CGAMMA", 0.05, 5.0, 0},
    {"MC_PDX1", 0.05, 10.0, 1}, {"MC_PDY1", 0.05, 10.0, 1}, {"MC_PKX1", 0.1, 1000.0, 1},
    {"MC_PKY1", 0.1, 1000.0, 1}, {"MC_PKY3", 0.05, 50.0, 0}, {"MC_PKY2", 0.1, 10.0, 0},
    {"MC_PEX1", -100.0, 1.0, 0}, {"MC_PEY1", -100.0, 1.0, 0}, {"MC_QEZ1", -100.0, 1.0, 0},
    {"MC_QBZ1", 0.01, 200.0, 1}, {"MC_QDZ1", 1e-5, 5.0, 1}, {"MC_PKX3", -10.0, 10.0, 0},
    {"MC_RBX1", 0.01, 1000.0, 1}, {"MC_RBY1", 0.01, 1000.0, 1},
    {"RCX1", 0.1, 5.0, 0}, {"RCY1", 0.1, 5.0, 0},
    {"PDX1", 0.05, 10.0, 1}, {"PDY1", 0.05, 10.0, 1}, {"PKX1", 0.1, 1000.0, 1},
    {"PKY1", 0.1, 1000.0, 1}, {"QBZ1", 0.01, 200.0, 1}, {"QDZ1", 1e-5, 5.0, 1},
    {"RBX1", 0.01, 1000.0, 1}, {"RBY1", 0.01, 1000.0, 1},
    {"PKY2", 0.05, 50.0, 0}, {"PKY4", 0.1, 10.0, 0},
    {"PEX1", -100.0, 1.0, 0}, {"PEY1", -100.0, 1.0, 0}, {"QEZ1", -100.0, 1.0, 0},
    {"REX1", -100.0, 1.0, 0}, {"REY1", -100.0, 1.0, 0},
    {"PKX3", -10.0, 10.0, 0}, {"PEY3", -10.0, 10.0, 0}, {"PEX4", -10.0, 10.0, 0}, {"QSY7", -5.0, 5.0, 0}, {"QSY8", -5.0, 5.0, 0},
};

static void key_bounds(const char *key, double start, double *lo, double *hi)
{
    *lo = -1e6;
    *hi = 1e6;
    for (size_t i = 0; i < sizeof bounds / sizeof bounds[0]; i++) {
        if (strcmp(bounds[i].key, key))
            continue;
        if (bounds[i].sign && start < 0.0) {
            *lo = -bounds[i].hi;
            *hi = -bounds[i].lo;
        } else {
            *lo = bounds[i].lo;
            *hi = bounds[i].hi;
        }
        return;
    }
}

/* ---- evaluation -------------------------------------------------------------------------- */

struct pts {
    size_t n;
    double *in[6];   /* fz, kappa, alpha, gamma, vx, p: contiguous copies */
    double *meas, *sw; /* measured channel, sqrt(weight) */
};

static int field_of(int v);

/* Evaluate p on the points: out[k] (NULL = not wanted) for channel MF_V_FIRST_OUT + k;
 * flags (may be NULL) receives the OR of the warning flags of every point and *nwarn the
 * number of points with one. */
static int eval_many(const mfmc_params *p, const struct pts *s, int use_mode,
                     double *const *out, int *flags, size_t *nwarn, char *err,
                     size_t errlen)
{
    mfmc_tyre *t = NULL;
    mfmc_options o = {0};
    mfmc_steady_batch in = {s->in[0], s->in[1], s->in[2], s->in[3], s->in[4], NULL, s->in[5],
                            NULL};
    mfmc_batch_out bo;
    size_t nfail = 0;
    int st, *fl = NULL;
    char eb[256];
    if (mfmc_tyre_create(p, NULL, &t, eb, sizeof eb) != MFMC_OK) {
        if (err)
            snprintf(err, errlen, "the parameter set cannot be used: %s", eb);
        return -1;
    }
    memset(&bo, 0, sizeof bo);
    for (int k = 0; k < MF_NOUT; k++)
        bo.field[field_of(MF_V_FIRST_OUT + k)] = out[k];
    if (flags && !(fl = malloc((s->n ? s->n : 1) * sizeof *fl))) {
        mfmc_tyre_free(&t);
        if (err)
            snprintf(err, errlen, "out of memory");
        return -1;
    }
    bo.flags = fl;
    /* MF 5.2/6.x: the standard model (MF-Tyre); the motorcycle form: the file's own */
    o.model = mfmc_family_of_fittyp(p->FITTYP) == MFMC_FAMILY_MC ? MFMC_MODEL_DEFAULT
                                                                 : MFMC_MODEL_STANDARD;
    o.use_mode = use_mode;
    st = mfmc_eval_steady_batch(t, &o, s->n, &in, &bo, &nfail);
    if (st != MFMC_OK && st != MFMC_WARNING) {
        if (err)
            snprintf(err, errlen, "%zu points cannot be evaluated: %s", nfail,
                     mfmc_tyre_errmsg(t));
        mfmc_tyre_free(&t);
        free(fl);
        return -1;
    }
    mfmc_tyre_free(&t);
    if (fl) {
        *flags = 0;
        *nwarn = 0;
        for (size_t i = 0; i < s->n; i++)
            if (fl[i] & MFMC_FLAG_WARNING_MASK) {
                *flags |= fl[i] & MFMC_FLAG_WARNING_MASK;
                (*nwarn)++;
            }
        free(fl);
    }
    for (int k = 0; k < MF_NOUT; k++)
        for (size_t i = 0; out[k] && i < s->n; i++)
            if (!isfinite(out[k][i])) {
                if (err)
                    snprintf(err, errlen, "a non-finite %s", mf_var_name(MF_V_FIRST_OUT + k));
                return -1;
            }
    return 0;
}

static int eval_set(const mfmc_params *p, const struct pts *s, int use_mode, int field,
                    double *out, char *err, size_t errlen)
{
    double *outs[MF_NOUT] = {0};
    for (int k = 0; k < MF_NOUT; k++)
        if (field_of(MF_V_FIRST_OUT + k) == field)
            outs[k] = out;
    return eval_many(p, s, use_mode, outs, NULL, NULL, err, errlen);
}

static int field_of(int v)
{
    switch (v) {
    case MF_V_FX: return MFMC_FIELD_FX;
    case MF_V_FY: return MFMC_FIELD_FY;
    case MF_V_MZ: return MFMC_FIELD_MZ;
    case MF_V_MX: return MFMC_FIELD_MX;
    default: return MFMC_FIELD_MY;
    }
}

static void pts_free(struct pts *s)
{
    for (int k = 0; k < 6; k++)
        free(s->in[k]);
    free(s->meas);
    free(s->sw);
    memset(s, 0, sizeof *s);
}

static int pts_make(const mf_data *d, const size_t *idx, size_t n, int channel, struct pts *s)
{
    static const int vars[6] = {MF_V_FZ, MF_V_KAPPA, MF_V_ALPHA, MF_V_GAMMA, MF_V_VX, MF_V_P};
    memset(s, 0, sizeof *s);
    s->n = n;
    for (int k = 0; k < 6; k++)
        if (!(s->in[k] = malloc((n ? n : 1) * sizeof(double))))
            goto oom;
    if (!(s->meas = malloc((n ? n : 1) * sizeof(double))) ||
        !(s->sw = malloc((n ? n : 1) * sizeof(double))))
        goto oom;
    for (size_t i = 0; i < n; i++) {
        for (int k = 0; k < 6; k++)
            s->in[k][i] = d->v[vars[k]][idx[i]];
        s->meas[i] = channel >= 0 ? d->v[channel][idx[i]] : 0.0;
        s->sw[i] = sqrt(d->w[idx[i]]);
    }
    return 0;
oom:
    pts_free(s);
    return -1;
}

int mf_eval_points(const mfmc_params *p, const mf_data *d, int use_mode, double **out,
                   char *err, size_t errlen)
{
    return mf_eval_points_flags(p, d, use_mode, out, NULL, NULL, err, errlen);
}

int mf_eval_points_flags(const mfmc_params *p, const mf_data *d, int use_mode, double **out,
                         int *flags, size_t *nwarn, char *err, size_t errlen)
{
    struct pts s;
    size_t *idx = malloc((d->n ? d->n : 1) * sizeof *idx);
    int rc = 0;
    if (!idx) {
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    for (size_t i = 0; i < d->n; i++)
        idx[i] = i;
    if (pts_make(d, idx, d->n, -1, &s) != 0) {
        free(idx);
        snprintf(err, errlen, "out of memory");
        return -1;
    }
    free(idx);
    rc = eval_many(p, &s, use_mode, out, flags, nwarn, err, errlen);
    pts_free(&s);
    return rc;
}

/* ---- one stage --------------------------------------------------------------------------- */

struct ctx {
    mfmc_params p;
    const struct pts *s;
    int use_mode, field, loss;
    double scale;
    size_t nk;
    double *ptr[MF_STAGE_MAX_KEYS]; /* into p */
    double *buf;
};

static int resid(void *ud, const double *x, double *r)
{
    struct ctx *c = ud;
    for (size_t j = 0; j < c->nk; j++)
        *c->ptr[j] = x[j];
    if (eval_set(&c->p, c->s, c->use_mode, c->field, c->buf, NULL, 0) != 0)
        return 1;
    for (size_t i = 0; i < c->s->n; i++) {
        double e = c->s->sw[i] * (c->buf[i] - c->s->meas[i]);
        if (c->loss != MF_LOSS_LINEAR) {
            /* the robust loss as a residual: sum r'^2 = c^2 sum rho((r/c)^2) */
            double z = (e / c->scale) * (e / c->scale), rho;
            if (c->loss == MF_LOSS_HUBER)
                rho = z <= 1.0 ? z : 2.0 * sqrt(z) - 1.0;
            else
                rho = 2.0 * (sqrt(1.0 + z) - 1.0);
            e = copysign(c->scale * sqrt(rho), e);
        }
        r[i] = e;
    }
    return 0;
}

static double rms_of(const double *a, const double *b, size_t n)
{
    double s = 0.0;
    for (size_t i = 0; i < n; i++)
        s += (a[i] - b[i]) * (a[i] - b[i]);
    return n ? sqrt(s / (double)n) : 0.0;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* Start values from the data (peak and slope at the origin), for a generic start file. */
static void estimate(int what, const struct pts *s, mfmc_params *p, char *note, size_t nl)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0, peak = 0, fzm = 0, slope;
    size_t n = 0;
    const double *x = what == 2 ? s->in[1] : s->in[2];
    double lim = what == 2 ? 0.02 : 1.5 * DEG;
    if (what != 1 && what != 2)
        return; /* 1 Fy, 2 Fx; the other channels start from the file */
    for (size_t i = 0; i < s->n; i++) {
        fzm += s->in[0][i] / (double)s->n;
        peak = fmax(peak, fabs(s->meas[i]));
        if (fabs(x[i]) <= lim) {
            sx += x[i];
            sy += s->meas[i];
            sxx += x[i] * x[i];
            sxy += x[i] * s->meas[i];
            n++;
        }
    }
    if (n < 5 || !(sxx * (double)n - sx * sx > 0.0) || !(fzm > 0.0))
        return;
    slope = (sxy * (double)n - sx * sy) / (sxx * (double)n - sx * sx);
    {
        /* Fy: Kya = PKY1 Fz0 sin(PKY4 atan(Fz / (PKY2 Fz0))) (FY0-1); Fx: Kxk = Fz PKX1 (FX0-4) */
        int y = what == 1;
        double *k = y ? &p->PKY1 : &p->PKX1, *dd = y ? &p->PDY1 : &p->PDX1;
        double *cc = y ? &p->PCY1 : &p->PCX1, *e = y ? &p->PEY1 : &p->PEX1;
        double f = y ? p->FNOMIN * sin(p->PKY4 * atan(fzm / (p->PKY2 * p->FNOMIN))) : fzm;
        if (fabs(f) < 1e-3 * fzm)
            return;
        *k = slope / f;
        *dd = copysign(peak / fzm, *dd != 0.0 ? *dd : 1.0);
        *cc = *cc > 0.5 && *cc < 2.5 ? *cc : (y ? 1.3 : 1.6);
        *(y ? &p->PHY1 : &p->PHX1) = 0.0;
        *(y ? &p->PVY1 : &p->PVX1) = 0.0;
        /* E = 0 makes the asymmetry PEY3 / PEX4 (a factor of E) undetermined: start curved */
        if (fabs(*e) < 0.05)
            *e = -0.5;
        snprintf(note, nl, "start from the data: PK%c1 %.4g (slope), PD%c1 %.4g (peak), PE%c1 "
                 "%.4g", y ? 'Y' : 'X', *k, y ? 'Y' : 'X', *dd, y ? 'Y' : 'X', *e);
    }
}

static int want_group(const char *list, const char *g)
{
    size_t n = strlen(g);
    const char *p = list;
    if (!list)
        return 1;
    while (*p) {
        const char *e = strchr(p, ',');
        size_t k = e ? (size_t)(e - p) : strlen(p);
        if (k == n && !strncmp(p, g, n))
            return 1;
        p += k + (e ? 1 : 0);
    }
    return 0;
}

static double now_s(void)
{
    struct timespec ts;
    timespec_get(&ts, TIME_UTC);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int is_fixed(const mf_fit_options *o, const char *key)
{
    for (size_t k = 0; k < o->nfix; k++)
        if (!strcmp(o->fix[k], key))
            return 1;
    return 0;
}

static double ssr_at(const mfmc_lm_problem *pr, const double *x, double *r)
{
    double s = 0.0;
    if (pr->resid(pr->ud, x, r) != 0)
        return INFINITY;
    for (size_t i = 0; i < pr->m; i++)
        s += r[i] * r[i];
    return s;
}

/* Solve; a key the data cannot determine is held at its start value (said in the report)
 * and the others are solved again, from where the solver stopped or from the start,
 * whichever has the lower sum of squares with that key back at its start value. */
static void solve_held(mfmc_lm_problem *pr, const mfmc_lm_options *lo, double *x,
                       unsigned char *held, mf_stage_result *sr)
{
    double x0[MF_STAGE_MAX_KEYS];
    double *r = malloc(pr->m * sizeof *r);
    memcpy(x0, x, sizeof x0);
    pr->held = held;
    for (size_t attempt = 0; attempt <= pr->n; attempt++) {
        mfmc_lm_solve(pr, lo, x, &sr->lm);
        if (sr->lm.status == MFMC_LM_UNIDENTIFIABLE && sr->lm.bad_param >= 0 &&
            !held[sr->lm.bad_param]) {
            int b = sr->lm.bad_param;
            held[b] = 1;
            sr->held[b] = 2;
            x[b] = x0[b];
            if (!r || ssr_at(pr, x0, r) < ssr_at(pr, x, r))
                memcpy(x, x0, sizeof x0);
            continue;
        }
        break;
    }
    free(r);
}

/* ---- Mx by separable least squares (MF 5.2/6.x) ------------------------------------------ */

/* MX-2 is linear in QSX1, QSX2, QSX3, QSX4, QSX10, QSX12, QSX13, QSX14 (each multiplies a
 * term of its own) and in PPMX1 at a given QSX2 (with QSX2 free: in the product QSX2 PPMX1);
 * the other keys are inside those terms: QSX4's through QSX5-9, QSX10's through QSX11.
 * deps: the keys a term's column depends on. */
static const struct {
    const char *key, *deps;
} mx_lin[] = {
    {"QSX1", ""}, {"QSX2", ""}, {"QSX3", ""}, {"QSX4", "QSX5,QSX6,QSX7,QSX8,QSX9"},
    {"QSX10", "QSX11"}, {"QSX12", ""}, {"QSX13", ""}, {"QSX14", ""}, {"PPMX1", ""},
};
#define MX_NLIN (sizeof mx_lin / sizeof mx_lin[0])

/* The separable problem (Golub & Pereyra 1973, variable projection): at given nonlinear
 * keys theta the linear coefficients beta are the exact linear least-squares solution, so
 * the solver walks in theta alone and the near-cancellations between linear terms (QSX2
 * against QSX4 sin(QSX7 gamma), QSX3 against QSX4 QSX8 QSX9 of the example tyres) are no
 * longer narrow valleys it has to follow.  The columns are the library's Mx with one
 * linear key at 1 and the others at 0 (MX-2 evaluated once, by the library). */
struct mxsep {
    const struct ctx *c;
    const struct pts *s;
    mfmc_params p0;                 /* the stage's set with the free linear keys at 0 */
    size_t nl, nt;                  /* linear unknowns, nonlinear keys */
    size_t lj[MX_NLIN];             /* stage key of each linear unknown */
    int lid[MX_NLIN];               /* its parameter id */
    int prod;                       /* the unknown that is QSX2 PPMX1, or -1 */
    int qsx2;                       /* the unknown QSX2 (with prod), or -1 */
    int dyn[MX_NLIN];               /* its column depends on a free theta key */
    int base_dyn;                   /* the held linear terms depend on a free theta key */
    size_t tj[MF_STAGE_MAX_KEYS];   /* stage key of each theta */
    double *ptheta[MF_STAGE_MAX_KEYS]; /* into p0 */
    double start[MX_NLIN];          /* the unknowns' start values (kept when dropped) */
    double beta[MX_NLIN];
    int dropped[MX_NLIN];           /* a column the data do not see (e.g. gamma dpi = 0) */
    double *a, *q, *base, *t, *w;   /* n x nl weighted columns and their orthonormal basis;
                                       the model with the free linear keys 0; target; work */
};

static int deps_on(const char *deps, const char *key)
{
    size_t kl = strlen(key);
    for (const char *d = strstr(deps, key); d; d = strstr(d + 1, key))
        if ((d == deps || d[-1] == ',') && (d[kl] == ',' || d[kl] == '\0'))
            return 1;
    return 0;
}

/* the columns of the dynamic unknowns (all: of every unknown) at the current theta */
static int mxsep_columns(struct mxsep *m, int all)
{
    const struct pts *s = m->s;
    size_t n = s->n;
    if ((all || m->base_dyn) &&
        eval_set(&m->p0, s, m->c->use_mode, m->c->field, m->base, NULL, 0) != 0)
        return 1;
    for (size_t l = 0; l < m->nl; l++) {
        mfmc_params q = m->p0;
        double *col = m->a + l * n;
        if (!all && !m->dyn[l])
            continue;
        *mfmc_param_ptr(&q, m->lid[l]) = 1.0;
        if ((int)l == m->prod)
            *mfmc_param_ptr(&q, m->lid[m->qsx2]) = 1.0;
        if (eval_set(&q, s, m->c->use_mode, m->c->field, col, NULL, 0) != 0)
            return 1;
        for (size_t i = 0; i < n; i++)
            col[i] -= m->base[i];
    }
    /* QSX2 PPMX1's column: Mx(QSX2 = PPMX1 = 1) - Mx(QSX2 = 1) */
    if (m->prod >= 0 && (all || m->dyn[m->prod] || m->dyn[m->qsx2]))
        for (size_t i = 0; i < n; i++)
            m->a[(size_t)m->prod * n + i] -= m->a[(size_t)m->qsx2 * n + i];
    for (size_t l = 0; l < m->nl; l++) {
        if (!all && !m->dyn[l])
            continue;
        for (size_t i = 0; i < n; i++)
            m->a[l * n + i] *= s->sw[i];
    }
    return 0;
}

/* beta from the columns: modified Gram-Schmidt (twice, for orthogonality) with the columns
 * in order; a column whose remainder is below 1e-9 of its norm (the data do not see it, or
 * it is a combination of the ones before) is dropped and its unknown kept at its start */
static void mxsep_solve(struct mxsep *m)
{
    size_t n = m->s->n, nl = m->nl;
    double r[MX_NLIN][MX_NLIN] = {{0}};
    for (size_t i = 0; i < n; i++)
        m->t[i] = m->s->sw[i] * (m->s->meas[i] - m->base[i]);
    for (size_t l = 0; l < nl; l++) {
        double *ql = m->q + l * n, n0 = 0.0, n1 = 0.0;
        memcpy(ql, m->a + l * n, n * sizeof *ql);
        for (size_t i = 0; i < n; i++)
            n0 += ql[i] * ql[i];
        for (int pass = 0; pass < 2; pass++)
            for (size_t k = 0; k < l; k++) {
                double d = 0.0;
                if (m->dropped[k])
                    continue;
                for (size_t i = 0; i < n; i++)
                    d += m->q[k * n + i] * ql[i];
                for (size_t i = 0; i < n; i++)
                    ql[i] -= d * m->q[k * n + i];
                r[k][l] += d;
            }
        for (size_t i = 0; i < n; i++)
            n1 += ql[i] * ql[i];
        m->dropped[l] = !(n0 > 0.0) || !(n1 > 1e-18 * n0);
        if (m->dropped[l]) {
            /* its start value's share leaves the target */
            for (size_t i = 0; i < n; i++)
                m->t[i] -= m->start[l] * m->a[l * n + i];
            m->beta[l] = m->start[l];
            continue;
        }
        r[l][l] = sqrt(n1);
        for (size_t i = 0; i < n; i++)
            ql[i] /= r[l][l];
    }
    for (size_t l = nl; l-- > 0;) {
        double v = 0.0;
        if (m->dropped[l])
            continue;
        for (size_t i = 0; i < n; i++)
            v += m->q[l * n + i] * m->t[i];
        for (size_t k = l + 1; k < nl; k++)
            if (!m->dropped[k])
                v -= r[l][k] * m->beta[k];
        m->beta[l] = v / r[l][l];
    }
}

static int mxsep_resid(void *ud, const double *th, double *res)
{
    struct mxsep *m = ud;
    size_t n = m->s->n;
    for (size_t k = 0; k < m->nt; k++)
        *m->ptheta[k] = th[k];
    if (mxsep_columns(m, 0) != 0)
        return 1;
    mxsep_solve(m);
    /* model - measured, weighted: sum of the columns times beta, less the target (which
     * holds the measured values less the held terms) */
    for (size_t i = 0; i < n; i++)
        res[i] = -m->s->sw[i] * (m->s->meas[i] - m->base[i]);
    for (size_t l = 0; l < m->nl; l++)
        for (size_t i = 0; i < n; i++)
            res[i] += m->beta[l] * m->a[l * n + i];
    for (size_t i = 0; i < n; i++)
        if (!isfinite(res[i]))
            return 1;
    return 0;
}

static void mxsep_free(struct mxsep *m)
{
    free(m->a);
    free(m->q);
    free(m->base);
    free(m->t);
    free(m->w);
    m->a = m->q = m->base = m->t = m->w = NULL;
}

/* set up the separable problem of the stage's keys x on the points s; -1 out of memory or
 * the columns cannot be evaluated, 1 nothing separable (no free linear key) */
static int mxsep_init(struct mxsep *m, const struct ctx *c, const struct pts *s,
                      const mf_stage_result *sr, const unsigned char *held, const double *x,
                      size_t nkeys)
{
    size_t n = s->n;
    int free2 = 0;
    memset(m, 0, sizeof *m);
    m->c = c;
    m->s = s;
    m->p0 = c->p;
    m->prod = m->qsx2 = -1;
    for (size_t j = 0; j < nkeys; j++)
        *mfmc_param_ptr(&m->p0, mfmc_param_find(sr->key[j])) = x[j];
    for (size_t j = 0; j < nkeys; j++)
        free2 |= !held[j] && !strcmp(sr->key[j], "QSX2");
    for (size_t j = 0; j < nkeys; j++) {
        size_t t;
        for (t = 0; t < MX_NLIN && strcmp(mx_lin[t].key, sr->key[j]); t++)
            ;
        if (held[j])
            continue;
        if (t == MX_NLIN) {
            m->tj[m->nt] = j;
            m->ptheta[m->nt] = mfmc_param_ptr(&m->p0, mfmc_param_find(sr->key[j]));
            m->nt++;
            continue;
        }
        m->lj[m->nl] = j;
        m->lid[m->nl] = mfmc_param_find(sr->key[j]);
        m->start[m->nl] = x[j];
        if (!strcmp(sr->key[j], "QSX2"))
            m->qsx2 = (int)m->nl;
        if (!strcmp(sr->key[j], "PPMX1") && free2)
            m->prod = (int)m->nl;
        m->nl++;
    }
    if (m->nl == 0)
        return 1;
    if (m->prod < 0)
        m->qsx2 = -1;
    /* the free linear keys (and PPMX1 with QSX2 free) at 0 in p0; the product's start */
    for (size_t l = 0; l < m->nl; l++)
        *mfmc_param_ptr(&m->p0, m->lid[l]) = 0.0;
    if (m->prod >= 0)
        m->start[m->prod] *= m->start[m->qsx2];
    for (size_t l = 0; l < m->nl; l++) {
        const char *deps = "";
        for (size_t t = 0; t < MX_NLIN; t++)
            if (!strcmp(mx_lin[t].key, sr->key[m->lj[l]]))
                deps = mx_lin[t].deps;
        for (size_t k = 0; k < m->nt; k++)
            m->dyn[l] |= deps_on(deps, sr->key[m->tj[k]]);
    }
    /* a held linear key whose term depends on a free theta key (QSX4 held, QSX7 free) */
    for (size_t j = 0; j < nkeys; j++)
        for (size_t t = 0; held[j] && t < MX_NLIN; t++)
            if (!strcmp(mx_lin[t].key, sr->key[j]))
                for (size_t k = 0; k < m->nt; k++)
                    m->base_dyn |= deps_on(mx_lin[t].deps, sr->key[m->tj[k]]);
    if (!(m->a = malloc(n * m->nl * sizeof *m->a)) || !(m->q = malloc(n * m->nl * sizeof *m->q)) ||
        !(m->base = malloc(n * sizeof *m->base)) || !(m->t = malloc(n * sizeof *m->t)) ||
        !(m->w = malloc(n * sizeof *m->w))) {
        mxsep_free(m);
        return -1;
    }
    if (mxsep_columns(m, 1) != 0) {
        mxsep_free(m);
        return -1;
    }
    return 0;
}

/* the stage's keys from theta and beta (PPMX1 from the product; kept when QSX2 is 0) */
static void mxsep_keys(const struct mxsep *m, const double *th, double *x)
{
    for (size_t k = 0; k < m->nt; k++)
        x[m->tj[k]] = th[k];
    for (size_t l = 0; l < m->nl; l++)
        if ((int)l != m->prod)
            x[m->lj[l]] = m->beta[l];
    if (m->prod >= 0 && !m->dropped[m->prod] && m->beta[m->qsx2] != 0.0)
        x[m->lj[m->prod]] = m->beta[m->prod] / m->beta[m->qsx2];
}

/* The separable search: from the file's theta and from typical values with both signs of
 * QSX7 QSX8 QSX9 -- the only sign the linear coefficients cannot absorb (QSX4 takes the
 * sign of the sine's argument, QSX8 that of QSX9, QSX10 that of QSX11; QSX5 and QSX6 enter
 * through the cosine and a square) -- on a subsample of at most 1000 points, the best
 * continued on all points.  x: the start (the --fix keys held) on entry, the keys found on
 * return.  Returns the subsample's size, 0 when nothing was found, -1 out of memory or
 * not evaluable (the caller then solves directly). */
static long mx_separable(const mfmc_lm_problem *pr, const mfmc_lm_options *lo,
                         const struct ctx *c, const unsigned char *h, const mf_stage_result *sr,
                         double *x)
{
    static const char *const typ_key[] = {"QSX5", "QSX6", "QSX7", "QSX8", "QSX9", "QSX11"};
    static const double typ_val[] = {0.5, 1.0, 0.5, 1.0, 0.1, 1.0};
    size_t n = c->s->n, step = n > 1000 ? (n + 999) / 1000 : 1, m = 0;
    const struct pts *orig = c->s;
    struct pts sub;
    struct mxsep ms;
    mfmc_lm_problem sp;
    mfmc_lm_options so = *lo;
    mfmc_lm_result lr;
    unsigned char th_held[MF_STAGE_MAX_KEYS];
    double best[MF_STAGE_MAX_KEYS], best_ssr = INFINITY, th[MF_STAGE_MAX_KEYS];
    double th_lo[MF_STAGE_MAX_KEYS], th_hi[MF_STAGE_MAX_KEYS];
    const char *th_names[MF_STAGE_MAX_KEYS];
    long found = 0;
    memset(&sub, 0, sizeof sub);
    /* n, m and ud per start: the free theta keys and the points of mxsep_init */
    sp = mfmc_lm_problem_bounded(0, 0, mxsep_resid, NULL, th_lo, th_hi, th_names);
    sp.held = th_held;
    for (int k = 0; k < 6; k++)
        if (!(sub.in[k] = malloc(((n + step - 1) / step) * sizeof(double))))
            goto oom;
    if (!(sub.meas = malloc(((n + step - 1) / step) * sizeof(double))) ||
        !(sub.sw = malloc(((n + step - 1) / step) * sizeof(double))))
        goto oom;
    for (size_t i = 0; i < n; i += step, m++) {
        for (int k = 0; k < 6; k++)
            sub.in[k][m] = orig->in[k][i];
        sub.meas[m] = orig->meas[i];
        sub.sw[m] = orig->sw[i];
    }
    sub.n = m;
    /* the starts: 0 the file's theta, 1 and 2 typical values, QSX7 QSX8 QSX9 > 0 or < 0 */
    for (int start = 0; start < 3; start++) {
        double xs[MF_STAGE_MAX_KEYS];
        memcpy(xs, x, sizeof xs);
        for (size_t j = 0; start > 0 && j < pr->n; j++)
            for (size_t t = 0; !h[j] && t < sizeof typ_key / sizeof typ_key[0]; t++)
                if (!strcmp(sr->key[j], typ_key[t]))
                    xs[j] = typ_val[t] * (start == 2 && t == 2 ? -1.0 : 1.0);
        if (mxsep_init(&ms, c, &sub, sr, h, xs, pr->n) < 0)
            goto oom;
        for (size_t k = 0; k < ms.nt; k++) {
            th[k] = xs[ms.tj[k]];
            th_names[k] = sr->key[ms.tj[k]];
            th_held[k] = 0;
            th_lo[k] = pr->lower[ms.tj[k]];
            th_hi[k] = pr->upper[ms.tj[k]];
        }
        sp.n = ms.nt;
        sp.m = sub.n;
        sp.ud = &ms;
        so.max_iter = 100;
        if (ms.nl == 0) {
            mxsep_free(&ms);
            break; /* no free linear key: nothing to separate */
        }
        if (ms.nt > 0)
            mfmc_lm_solve(&sp, &so, th, &lr);
        else
            lr.ssr = ssr_at(&sp, th, ms.w), lr.status = MFMC_LM_OK;
        if (lr.status <= MFMC_LM_UNIDENTIFIABLE && lr.ssr < best_ssr &&
            mxsep_resid(&ms, th, ms.w) == 0) {
            best_ssr = lr.ssr;
            memcpy(best, xs, sizeof best);
            mxsep_keys(&ms, th, best);
            found = (long)m;
        }
        mxsep_free(&ms);
        if (ms.nt == 0)
            break; /* one start is all a linear problem needs */
    }
    if (found) {
        /* the best on every point */
        if (mxsep_init(&ms, c, orig, sr, h, best, pr->n) < 0)
            goto oom;
        for (size_t k = 0; k < ms.nt; k++)
            th[k] = best[ms.tj[k]];
        sp.m = orig->n;
        sp.ud = &ms;
        so.max_iter = lo->max_iter;
        if (ms.nt > 0) {
            mfmc_lm_solve(&sp, &so, th, &lr);
            if (lr.status <= MFMC_LM_UNIDENTIFIABLE && mxsep_resid(&ms, th, ms.w) == 0)
                mxsep_keys(&ms, th, best);
        }
        mxsep_free(&ms);
        memcpy(x, best, sizeof best);
    }
    pts_free(&sub);
    return found;
oom:
    pts_free(&sub);
    return -1;
}

/* The mx stage of MF 5.2/6.x.  MX-2's terms QSX4 cos(QSX5 atan((QSX6 Fz/Fz0)^2)) sin(QSX7
 * gamma + QSX8 atan(QSX9 Fy/Fz0)) and QSX10 atan(QSX11 Fz/Fz0) gamma cancel against the
 * linear ones in the example tyres (QSX2 = -9.9 against QSX4 QSX7 = -10.4), and a generic
 * file's QSX7 = QSX8 = 0 starts where the sine term has no gradient: solved directly, the
 * stage crawls along the valley or stops in another basin (18 sd for the MF 6.2 example
 * from PacejkaBook_Defaults).  So the separable search comes first, then every key is
 * refined together from its solution (uncertainties and undetermined keys as for any
 * stage); only when that fails or does not converge is the direct solve from the file's
 * values run as well, and the lower sum of squares kept. */
static void mx_solve(mfmc_lm_problem *pr, const mfmc_lm_options *lo, const struct ctx *c,
                     double *x, unsigned char *held, mf_stage_result *sr)
{
    double xb[MF_STAGE_MAX_KEYS];
    unsigned char hb[MF_STAGE_MAX_KEYS];
    mf_stage_result sb = *sr;
    long nsub;
    memcpy(xb, x, sizeof xb);
    memcpy(hb, held, sizeof hb);
    nsub = mx_separable(pr, lo, c, held, sr, xb);
    if (nsub > 0) {
        solve_held(pr, lo, xb, hb, &sb);
        snprintf(sb.note + strlen(sb.note), sizeof sb.note - strlen(sb.note),
                 "%sseparable least squares first (QSX1-4, QSX10, QSX12-14, QSX2 PPMX1 "
                 "linear; 3 starts on %ld points, the best on all), then every key",
                 sb.note[0] ? "; " : "", nsub);
        if (sb.lm.status < MFMC_LM_NOCONV) {
            memcpy(x, xb, sizeof xb);
            memcpy(held, hb, sizeof hb);
            *sr = sb;
            pr->held = held;
            return;
        }
    }
    solve_held(pr, lo, x, held, sr);
    if (nsub > 0 && sb.lm.status <= MFMC_LM_NOCONV && sb.lm.ssr < sr->lm.ssr) {
        memcpy(x, xb, sizeof xb);
        memcpy(held, hb, sizeof hb);
        *sr = sb;
    } else if (nsub > 0)
        snprintf(sr->note + strlen(sr->note), sizeof sr->note - strlen(sr->note),
                 "%sthe separable solution (sum of squares %.6g) did not converge; the "
                 "direct solve from the start values is kept", sr->note[0] ? "; " : "",
                 sb.lm.ssr);
    pr->held = held;
}

/* Run stage sd on the points selected; *p is updated with the fitted values. */
static int run_stage(const struct stage_def *sd, const char *const *keys, const mf_data *d,
                     mfmc_params *p, const mf_fit_options *o, int family, const char *cmd,
                     mf_stage_result *sr)
{
    size_t n = 0, nsw = 0, nf = 0;
    int lf = -2, lg = -2, lp = -2, seen_fz = -1, seen_g = -1, seen_p = -1;
    int nfz = 0, ng = 0, np = 0;
    unsigned char *swseen;
    struct pts s;
    struct ctx c;
    mfmc_lm_problem pr;
    mfmc_lm_options lo;
    double x[MF_STAGE_MAX_KEYS], lob[MF_STAGE_MAX_KEYS], hib[MF_STAGE_MAX_KEYS];
    unsigned char held[MF_STAGE_MAX_KEYS];
    const char *names[MF_STAGE_MAX_KEYS];
    int use_mode = o->use_mode ? o->use_mode : 111;
    double t0 = now_s();
    int fmask = 0;

    memset(sr, 0, sizeof *sr);
    snprintf(sr->id, sizeof sr->id, "%s", sd->id);
    snprintf(sr->title, sizeof sr->title, "%s", sd->title);
    sr->channel = sd->channel;
    for (size_t f = 0; f < d->nfiles; f++)
        if (d->has[sd->channel] & (1 << (int)f))
            fmask |= 1 << (int)f;
    if (!fmask) {
        snprintf(sr->note, sizeof sr->note, "skipped: no %s channel in the data",
                 mf_var_name(sd->channel));
        return 1;
    }
    if (!(sr->idx = malloc(d->n * sizeof *sr->idx)) || !(swseen = calloc(d->nsweeps + 1, 1)))
        return -1;
    (void)lf; (void)lg; (void)lp;
    for (size_t i = 0; i < d->n; i++) {
        if (!d->use[i] || !(fmask & (1 << d->file[i])) ||
            !(d->sweep_kind[d->sweep[i]] & sd->kinds))
            continue;
        if ((sd->sel & SEL_NOM_FZ) && d->lfz[i] != d->fz.nominal)
            continue;
        if ((sd->sel & SEL_NOM_G) && d->lg[i] != d->g.nominal)
            continue;
        if ((sd->sel & SEL_NOM_P) && d->lp[i] != d->p.nominal)
            continue;
        if (d->w[i] <= 0.0)
            continue;
        sr->idx[n++] = i;
        if (!swseen[d->sweep[i]]) {
            swseen[d->sweep[i]] = 1;
            nsw++;
        }
        if (d->lfz[i] != seen_fz && seen_fz != -1)
            nfz = 2;
        if (d->lg[i] != seen_g && seen_g != -1)
            ng = 2;
        if (d->lp[i] != seen_p && seen_p != -1)
            np = 2;
        seen_fz = d->lfz[i];
        seen_g = d->lg[i];
        seen_p = d->lp[i];
    }
    free(swseen);
    sr->npoints = n;
    sr->nsweeps = nsw;
    if (n == 0) {
        snprintf(sr->note, sizeof sr->note, "skipped: no %s%s sweeps%s", sd->kinds == MF_SW_LAT
                 ? "alpha" : sd->kinds == MF_SW_LONG ? "kappa" : sd->kinds == MF_SW_COMB
                 ? "combined-slip" : "", "",
                 sd->sel ? " at the nominal conditions" : "");
        return 1;
    }
    if (((sd->need & NEED_FZ) && nfz < 2) || ((sd->need & NEED_G) && ng < 2) ||
        ((sd->need & NEED_P) && np < 2)) {
        snprintf(sr->note, sizeof sr->note, "skipped: the data have one %s level only",
                 (sd->need & NEED_FZ) ? "load" : (sd->need & NEED_G) ? "camber" : "pressure");
        return 1;
    }
    /* the keys this family reads; QSX12-14 (MX-3: not to be combined with QSX1-11) only
     * when the start file uses them */
    for (size_t k = 0; keys[k] && nf < MF_STAGE_MAX_KEYS; k++) {
        int id = mfmc_param_find(keys[k]);
        if (id < 0 || !mfmc_param_used(id, family, family == MFMC_FAMILY_MC
                                                          ? p->model : MFMC_MODEL_STANDARD))
            continue;
        if (!strncmp(keys[k], "QSX1", 4) && strlen(keys[k]) == 5 && keys[k][4] >= '2' &&
            p->QSX12 == 0.0 && p->QSX13 == 0.0 && p->QSX14 == 0.0)
            continue;
        snprintf(sr->key[nf], sizeof sr->key[nf], "%s", keys[k]);
        sr->held[nf] = is_fixed(o, keys[k]);
        nf++;
    }
    sr->nkeys = nf;
    if (pts_make(d, sr->idx, n, sd->channel, &s) != 0)
        return -1;
    if (o->estimate && sd->estimate) {
        /* the estimates never move a key held with --fix */
        mfmc_params before = *p;
        estimate(sd->estimate, &s, p, sr->note, sizeof sr->note);
        for (size_t k = 0; k < o->nfix; k++) {
            int id = mfmc_param_find(o->fix[k]);
            if (id >= 0)
                *mfmc_param_ptr(p, id) = *mfmc_param_cptr(&before, id);
        }
    }
    memset(&c, 0, sizeof c);
    c.p = *p;
    c.s = &s;
    c.use_mode = use_mode;
    c.field = field_of(sd->channel);
    c.nk = nf;
    c.loss = MF_LOSS_LINEAR;
    if (!(c.buf = malloc(n * sizeof *c.buf))) {
        pts_free(&s);
        return -1;
    }
    for (size_t j = 0; j < nf; j++) {
        int id = mfmc_param_find(sr->key[j]);
        c.ptr[j] = mfmc_param_ptr(&c.p, id);
        x[j] = sr->start[j] = *c.ptr[j];
        key_bounds(sr->key[j], x[j], &lob[j], &hib[j]);
        if (x[j] < lob[j] || x[j] > hib[j]) {
            double v = x[j] < lob[j] ? lob[j] : hib[j];
            fprintf(stderr, "mfmc %s: note: %s: start value %s = %g is outside its bounds "
                    "[%g, %g]; starts at %g\n", cmd, sd->id, sr->key[j], x[j], lob[j],
                    hib[j], v);
            x[j] = v;
        }
        sr->lo[j] = lob[j];
        sr->hi[j] = hib[j];
        names[j] = sr->key[j];
        held[j] = (unsigned char)(sr->held[j] != 0);
    }
    if (eval_set(&c.p, &s, use_mode, c.field, c.buf, sr->note, sizeof sr->note) != 0) {
        free(c.buf);
        pts_free(&s);
        return -2;
    }
    sr->rms_start = rms_of(c.buf, s.meas, n);
    sr->e_start = mfmc_fit_error_e(c.buf, s.meas, n);
    pr = mfmc_lm_problem_bounded(nf, n, resid, &c, lob, hib, names);
    pr.held = held;
    mfmc_lm_options_default(&lo);
    lo.max_iter = o->max_iter;
    /* S to 1e-10 relative is far inside the noise (RMS to 5e-11); the solver's own 1e-15
     * lets the ill-conditioned stages (Mx's trigonometric terms) crawl to the limit */
    lo.ftol = 1e-10;
    lo.xtol = 1e-10;
    {
        int free_keys = 0;
        for (size_t j = 0; j < nf; j++)
            free_keys += !held[j];
        if (free_keys == 0 || n <= (size_t)free_keys) {
            snprintf(sr->note + strlen(sr->note), sizeof sr->note - strlen(sr->note),
                     "%sskipped: %s", sr->note[0] ? "; " : "",
                     free_keys ? "fewer points than keys" : "every key is held (--fix)");
            for (size_t j = 0; j < nf; j++)
                sr->value[j] = x[j];
            free(c.buf);
            pts_free(&s);
            return 1;
        }
    }
    if (!strcmp(sd->id, "mx") && family != MFMC_FAMILY_MC)
        mx_solve(&pr, &lo, &c, x, held, sr);
    else
        solve_held(&pr, &lo, x, held, sr);
    if (sd->alt) {
        /* a second start from typical values; keep the better solution */
        double xa[MF_STAGE_MAX_KEYS];
        unsigned char ha[MF_STAGE_MAX_KEYS];
        mf_stage_result tmp = *sr;
        memcpy(xa, sr->start, sizeof xa);
        memcpy(ha, held, sizeof ha);
        for (size_t j = 0; j < nf; j++) {
            const char *a = strstr(sd->alt, sr->key[j]);
            size_t kl = strlen(sr->key[j]);
            if (!ha[j] && a && a[kl] == '=' && (a == sd->alt || a[-1] == ','))
                xa[j] = strtod(a + kl + 1, NULL);
        }
        for (size_t j = 0; j < nf; j++)
            tmp.held[j] = sr->held[j] == 1;
        for (size_t j = 0; j < nf; j++)
            ha[j] = (unsigned char)(tmp.held[j] != 0);
        solve_held(&pr, &lo, xa, ha, &tmp);
        if (tmp.lm.status <= MFMC_LM_NOCONV && tmp.lm.ssr < sr->lm.ssr) {
            memcpy(x, xa, sizeof xa);
            memcpy(held, ha, sizeof ha);
            *sr = tmp;
            snprintf(sr->note + strlen(sr->note), sizeof sr->note - strlen(sr->note),
                     "%sthe second start (typical values) gave the lower sum of squares",
                     sr->note[0] ? "; " : "");
        }
    }
    if (o->loss != MF_LOSS_LINEAR && sr->lm.status <= MFMC_LM_NOCONV) {
        /* robust refits from the linear solution, twice: the scale from the residual
         * spread (2.5 x 1.4826 x median |r|), then again from the robust residuals */
        double *a = malloc(n * sizeof *a);
        for (int round = 0; a && round < 2; round++) {
            resid(&c, x, a);
            for (size_t i = 0; i < n; i++)
                a[i] = fabs(a[i]);
            qsort(a, n, sizeof *a, cmp_double);
            c.scale = o->loss_scale > 0.0 ? o->loss_scale : 2.5 * 1.4826 * a[n / 2];
            if (!(c.scale > 0.0))
                break;
            c.loss = o->loss;
            mfmc_lm_solve(&pr, &lo, x, &sr->lm);
            c.loss = MF_LOSS_LINEAR;
            if (o->loss_scale > 0.0)
                break;
        }
        free(a);
    }
    for (size_t j = 0; j < nf; j++) {
        *c.ptr[j] = x[j];
        sr->value[j] = x[j];
        sr->sigma[j] = sr->lm.sigma[j];
    }
    *p = c.p;
    if (eval_set(&c.p, &s, use_mode, c.field, c.buf, NULL, 0) == 0) {
        sr->rms_fit = rms_of(c.buf, s.meas, n);
        sr->e_fit = mfmc_fit_error_e(c.buf, s.meas, n);
    }
    sr->seconds = now_s() - t0;
    fprintf(stderr, "mfmc %s: %-13s %6zu points %3zu sweeps  %2zu keys  RMS %.4g -> %.4g  "
            "E %.3g -> %.3g %%  %d it  %.2f s%s\n", cmd, sd->id, n, nsw, nf, sr->rms_start,
            sr->rms_fit, sr->e_start, sr->e_fit, sr->lm.iterations, sr->seconds,
            sr->lm.status == MFMC_LM_OK ? "" : sr->lm.status == MFMC_LM_WARN_CORRELATED
            ? " (correlated)" : sr->lm.status == MFMC_LM_NOCONV ? " (NOT CONVERGED)"
            : " (undetermined)");
    for (size_t j = 0; j < nf; j++)
        if (sr->held[j] == 2)
            snprintf(sr->note + strlen(sr->note), sizeof sr->note - strlen(sr->note),
                     "%s%s not determined by these data: held at %g", sr->note[0] ? "; " : "",
                     sr->key[j], sr->value[j]);
    if (c.loss != MF_LOSS_LINEAR || o->loss != MF_LOSS_LINEAR)
        snprintf(sr->note + strlen(sr->note), sizeof sr->note - strlen(sr->note),
                 "%srobust loss (%s, scale %.4g): the uncertainties are those of the "
                 "reweighted problem", sr->note[0] ? "; " : "",
                 o->loss == MF_LOSS_HUBER ? "Huber" : "soft-L1", c.scale);
    free(c.buf);
    pts_free(&s);
    return 0;
}

/* The .tir ranges widened (never narrowed) to hold every data point, so that the limit
 * checks of use mode 1xx do not clip a measured point. */
static void widen_ranges(const mf_data *d, mfmc_params *p, int to_data, char *note, size_t nl)
{
    struct { double *lo, *hi; int v; const char *name; } r[] = {
        {&p->FZMIN, &p->FZMAX, MF_V_FZ, "FZMIN/FZMAX"},
        {&p->KPUMIN, &p->KPUMAX, MF_V_KAPPA, "KPUMIN/KPUMAX"},
        {&p->ALPMIN, &p->ALPMAX, MF_V_ALPHA, "ALPMIN/ALPMAX"},
        {&p->CAMMIN, &p->CAMMAX, MF_V_GAMMA, "CAMMIN/CAMMAX"},
        {&p->PRESMIN, &p->PRESMAX, MF_V_P, "PRESMIN/PRESMAX"},
    };
    note[0] = '\0';
    for (size_t k = 0; k < sizeof r / sizeof r[0]; k++) {
        double lo = INFINITY, hi = -INFINITY;
        int changed = 0;
        for (size_t i = 0; i < d->n; i++) {
            lo = fmin(lo, d->v[r[k].v][i]);
            hi = fmax(hi, d->v[r[k].v][i]);
        }
        if (lo < *r[k].lo || (to_data && lo != *r[k].lo)) {
            *r[k].lo = lo;
            changed = 1;
        }
        if (hi > *r[k].hi || (to_data && hi != *r[k].hi)) {
            *r[k].hi = hi;
            changed = 1;
        }
        if (changed)
            snprintf(note + strlen(note), nl - strlen(note), "%s%s %s the data: %.6g ... %.6g",
                     note[0] ? "; " : "", r[k].name, to_data ? "set to" : "widened to",
                     *r[k].lo, *r[k].hi);
    }
}

void mf_copy_ranges(mfmc_params *dst, const mfmc_params *src)
{
    dst->FZMIN = src->FZMIN;
    dst->FZMAX = src->FZMAX;
    dst->KPUMIN = src->KPUMIN;
    dst->KPUMAX = src->KPUMAX;
    dst->ALPMIN = src->ALPMIN;
    dst->ALPMAX = src->ALPMAX;
    dst->CAMMIN = src->CAMMIN;
    dst->CAMMAX = src->CAMMAX;
    dst->PRESMIN = src->PRESMIN;
    dst->PRESMAX = src->PRESMAX;
}

void mf_fit_result_free(mf_fit_result *r)
{
    for (size_t k = 0; k < r->nstages; k++)
        free(r->st[k].idx);
    for (int k = 0; k < MF_NOUT; k++)
        free(r->model[k]);
    memset(r, 0, sizeof *r);
}

int mf_fit_run(const mf_data *d, const mfmc_params *start, const mf_fit_options *o,
               const char *cmd, mf_fit_result *res, char *err, size_t errlen)
{
    mfmc_params p = *start;
    int family = mfmc_family_of_fittyp(start->FITTYP), ran = 0;
    int use_mode = o->use_mode ? o->use_mode : 111;
    double t0 = now_s();
    const char *jkeys[MF_STAGE_MAX_KEYS + 1];
    memset(res, 0, sizeof *res);
    res->start = *start;
    const struct stage_def *tab = family == MFMC_FAMILY_MC ? mc_stages : stages;
    size_t ntab = family == MFMC_FAMILY_MC ? NMCSTAGES : NSTAGES;
    if (!family) {
        snprintf(err, errlen, "the Magic Formula fit works on MF 5.2/6.1/6.2 and motorcycle "
                 "files (FITTYP 6, 21, 61, 62, 97); this one has FITTYP %g", start->FITTYP);
        return -1;
    }
    widen_ranges(d, &p, o->ranges_to_data, res->ranges_note, sizeof res->ranges_note);
    for (size_t k = 0; k < ntab; k++) {
        mf_stage_result *sr = &res->st[res->nstages];
        int rc;
        if (!want_group(o->stages, tab[k].group))
            continue;
        if (tab[k].pure == 2) {
            /* the joint refinement: every key the pure stages of this channel fitted */
            size_t nk = 0;
            for (size_t q = 0; q < res->nstages; q++) {
                const mf_stage_result *e = &res->st[q];
                if (e->channel != tab[k].channel || !e->pure || e->lm.nfev == 0)
                    continue;
                for (size_t j = 0; j < e->nkeys; j++) {
                    int dup = 0;
                    for (size_t u = 0; u < nk; u++)
                        dup |= !strcmp(jkeys[u], e->key[j]);
                    if (!dup && !e->held[j] && nk < MF_STAGE_MAX_KEYS)
                        jkeys[nk++] = e->key[j];
                }
            }
            jkeys[nk] = NULL;
            if (nk == 0)
                continue;
            rc = run_stage(&tab[k], jkeys, d, &p, o, family, cmd, sr);
        } else
            rc = run_stage(&tab[k], tab[k].keys, d, &p, o, family, cmd, sr);
        sr->pure = tab[k].pure == 1;
        res->nstages++;
        if (rc == -1) {
            snprintf(err, errlen, "out of memory");
            return -1;
        }
        if (rc == -2) {
            snprintf(err, errlen, "stage %s: the start values cannot be evaluated: %s",
                     tab[k].id, sr->note);
            return -1;
        }
        if (rc == 1) {
            fprintf(stderr, "mfmc %s: %-13s %s\n", cmd, tab[k].id, sr->note);
            continue;
        }
        ran++;
    }
    if (!ran) {
        snprintf(err, errlen, "no stage could be fitted with these data (see the notes above)");
        return -1;
    }
    res->fitted = p;
    for (int k = 0; k < MF_NOUT; k++)
        if (!(res->model[k] = malloc((d->n ? d->n : 1) * sizeof(double)))) {
            snprintf(err, errlen, "out of memory");
            return -1;
        }
    if (mf_eval_points_flags(&p, d, use_mode, res->model, &res->warn_flags, &res->nwarned,
                             err, errlen) != 0)
        return -1;
    for (int k = 0; k < MF_NOUT; k++) {
        int v = MF_V_FIRST_OUT + k;
        double *a = malloc((d->n ? d->n : 1) * sizeof *a), *b = malloc((d->n ? d->n : 1) * sizeof *b);
        size_t m = 0;
        if (!a || !b) {
            free(a);
            free(b);
            snprintf(err, errlen, "out of memory");
            return -1;
        }
        for (size_t i = 0; i < d->n; i++)
            if (d->use[i] && (d->has[v] & (1 << d->file[i]))) {
                a[m] = res->model[k][i];
                b[m++] = d->v[v][i];
            }
        res->nrms[k] = m;
        res->rms[k] = rms_of(a, b, m);
        res->e[k] = m ? mfmc_fit_error_e(a, b, m) : -1.0;
        free(a);
        free(b);
    }
    if (family == MFMC_FAMILY_MC)
        snprintf(res->checks, sizeof res->checks, "not applicable (MF 6.x rules; motorcycle "
                 "form)");
    else
        mf_coefficient_check(&p, res->checks, sizeof res->checks);
    res->seconds = now_s() - t0;
    return 0;
}

/* ---- MFeval's coefficientCheck rules ------------------------------------------------------ */

static double sgn(double x)
{
    return x > 0.0 ? 1.0 : x < 0.0 ? -1.0 : 0.0;
}

int mf_coefficient_check(const mfmc_params *p, char *buf, size_t n)
{
    double fz0 = p->FNOMIN, pi0 = p->NOMPRES > 0.0 ? p->NOMPRES : p->INFLPRES;
    double fzmin = p->FZMIN > 0.0 ? p->FZMIN : 1.0;
    double dx_min = INFINITY, ex_max = -INFINITY, ey_max = -INFINITY, bt_min = INFINITY;
    double et_max = -INFINITY, bxa_min = INFINITY, byk_min = INFINITY;
    double exa = (p->REX1 + p->REX2 * 0.0), eyk_max = -INFINITY, exa_max = -INFINITY;
    int fails = 0;
    buf[0] = '\0';
    (void)exa;
    for (int a = 0; a < 11; a++) {
        double fz = fzmin + (p->FZMAX - fzmin) * a / 10.0, dfz = (fz - fz0) / fz0;
        exa_max = fmax(exa_max, p->REX1 + p->REX2 * dfz);
        eyk_max = fmax(eyk_max, p->REY1 + p->REY2 * dfz);
        for (int b = 0; b < 11; b++) {
            double g = p->CAMMIN + (p->CAMMAX - p->CAMMIN) * b / 10.0;
            double bt = (p->QBZ1 + p->QBZ2 * dfz + p->QBZ3 * dfz * dfz) *
                        (1.0 + p->QBZ4 * g + p->QBZ5 * fabs(g)) * p->LKY / p->LMUY;
            double ct = p->QCZ1;
            bt_min = fmin(bt_min, bt);
            for (int c = 0; c < 11; c++) {
                double pi = p->PRESMIN + (p->PRESMAX - p->PRESMIN) * c / 10.0;
                double dpi = (pi - pi0) / pi0;
                double mux = (p->PDX1 + p->PDX2 * dfz) * (1.0 - p->PDX3 * g * g) *
                             (1.0 + p->PPX3 * dpi + p->PPX4 * dpi * dpi) * p->LMUX;
                double alpha = p->ALPMIN + (p->ALPMAX - p->ALPMIN) * c / 10.0;
                double sht = p->QHZ1 + p->QHZ2 * dfz + (p->QHZ3 + p->QHZ4 * dfz) * g;
                double et = (p->QEZ1 + p->QEZ2 * dfz + p->QEZ3 * dfz * dfz) *
                            (1.0 + (p->QEZ4 + p->QEZ5 * g) * (2.0 / 3.14159265358979323846) *
                                       atan(bt * ct * (alpha + sht)));
                dx_min = fmin(dx_min, mux * fz);
                et_max = fmax(et_max, et);
            }
            for (int s = -1; s <= 1; s += 2)
                ey_max = fmax(ey_max, (p->PEY1 + p->PEY2 * dfz) *
                                          (1.0 + p->PEY5 * g * g - (p->PEY3 + p->PEY4 * g) * s) *
                                          p->LEY);
        }
        for (int c = 0; c < 11; c++) {
            double k = p->KPUMIN + (p->KPUMAX - p->KPUMIN) * c / 10.0;
            double shx = (p->PHX1 + p->PHX2 * dfz) * p->LHX;
            ex_max = fmax(ex_max, (p->PEX1 + p->PEX2 * dfz + p->PEX3 * dfz * dfz) *
                                      (1.0 - p->PEX4 * sgn(k + shx)) * p->LEX);
        }
    }
    for (int b = 0; b < 11; b++) {
        double g = p->CAMMIN + (p->CAMMAX - p->CAMMIN) * b / 10.0;
        for (int c = 0; c < 11; c++) {
            double k = p->KPUMIN + (p->KPUMAX - p->KPUMIN) * c / 10.0;
            double al = p->ALPMIN + (p->ALPMAX - p->ALPMIN) * c / 10.0;
            bxa_min = fmin(bxa_min, (p->RBX1 + p->RBX3 * g * g) * cos(atan(p->RBX2 * k)) * p->LXAL);
            byk_min = fmin(byk_min, (p->RBY1 + p->RBY4 * g * g) * cos(atan(p->RBY2 * (al - p->RBY3))) *
                                        p->LYKA);
        }
    }
#define CHECK(cond, ...)                                                              \
    do {                                                                              \
        if (!(cond)) {                                                                \
            fails++;                                                                  \
            snprintf(buf + strlen(buf), n - strlen(buf), "%s", buf[0] ? "; " : "");   \
            snprintf(buf + strlen(buf), n - strlen(buf), __VA_ARGS__);                \
        }                                                                             \
    } while (0)
    CHECK(p->PCX1 * p->LCX > 0.0, "Cx = %g is not > 0", p->PCX1 * p->LCX);
    CHECK(p->PCY1 * p->LCY > 0.0, "Cy = %g is not > 0", p->PCY1 * p->LCY);
    CHECK(p->QCZ1 > 0.0, "Ct = QCZ1 = %g is not > 0", p->QCZ1);
    CHECK(dx_min > 0.0, "Dx reaches %g over the ranges (must be > 0)", dx_min);
    CHECK(ex_max <= 1.0, "Ex reaches %g over the ranges (must be <= 1)", ex_max);
    CHECK(ey_max <= 1.0, "Ey reaches %g over the ranges (must be <= 1)", ey_max);
    CHECK(bt_min > 0.0, "Bt reaches %g over the ranges (must be > 0)", bt_min);
    CHECK(et_max <= 1.0, "Et reaches %g over the ranges (must be <= 1)", et_max);
    if (p->RBX1 != 0.0 || p->RBX3 != 0.0) {
        CHECK(bxa_min > 0.0, "Bxa reaches %g over the ranges (must be > 0)", bxa_min);
        CHECK(exa_max <= 1.0, "Exa reaches %g over the ranges (must be <= 1)", exa_max);
    }
    if (p->RBY1 != 0.0 || p->RBY4 != 0.0) {
        CHECK(byk_min > 0.0, "Byk reaches %g over the ranges (must be > 0)", byk_min);
        CHECK(eyk_max <= 1.0, "Eyk reaches %g over the ranges (must be <= 1)", eyk_max);
    }
#undef CHECK
    return fails;
}
