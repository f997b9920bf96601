/*
 * tyre.c -- creating and freeing the tyre handle; validation of the property set and the
 * constants derived from it once (so the per-call path does no set-up work).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

int mfmc_family_of_fittyp(double fittyp)
{
    /* FITTYP 5 (MF-Tyre 5.0 files) is evaluated with the MF 5.2 equations: data/README.md,
     * "FITTYP 5", says what differs */
    if (fittyp == 5.0 || fittyp == 6.0 || fittyp == 21.0)
        return MFMC_FAMILY_MF52;
    if (fittyp == 61.0)
        return MFMC_FAMILY_MF61;
    if (fittyp == 62.0)
        return MFMC_FAMILY_MF62;
    if (fittyp == 97.0)
        return MFMC_FAMILY_MC;
    return 0;
}

#define REQUIRE(cond, ...)                          \
    do {                                            \
        if (!(cond)) {                              \
            snprintf(errbuf, errlen, __VA_ARGS__);  \
            return MFMC_EPARAM;                     \
        }                                           \
    } while (0)

/* Geometry of the contact routines and the vertical model (4.1-4.3, 6.2-6.12). */
static int prepare_geometry(mfmc_geometry *g, const mfmc_params *p, char *errbuf,
                            size_t errlen)
{
    g->r0 = p->UNLOADED_RADIUS;
    g->width = p->WIDTH;
    g->fz0 = p->FNOMIN;
    g->cz = p->VERTICAL_STIFFNESS;
    g->kz = p->VERTICAL_DAMPING;
    REQUIRE(g->r0 > 0.0, "UNLOADED_RADIUS must be > 0 (is %g)", g->r0);
    REQUIRE(g->width > 0.0, "WIDTH must be > 0 (is %g)", g->width);
    REQUIRE(g->fz0 > 0.0, "FNOMIN must be > 0 (is %g)", g->fz0);
    REQUIRE(g->cz > 0.0, "VERTICAL_STIFFNESS must be > 0 (is %g)", g->cz);
    /* The scales of a tyre, each key on its own, before any relation between keys: a value
     * that loads but cannot be evaluated (FNOMIN = 1e-300 overflows Fz/Fz0) is refused
     * here, naming itself, and a file in other units than it declares is caught. */
    REQUIRE(g->r0 >= MFMC_R0_MIN && g->r0 <= MFMC_R0_MAX,
            "UNLOADED_RADIUS = %g m is not a tyre's radius (%g ... %g m; a file in mm needs "
            "[UNITS] LENGTH = 'mm')", g->r0, MFMC_R0_MIN, MFMC_R0_MAX);
    REQUIRE(g->width >= MFMC_WIDTH_MIN && g->width <= MFMC_WIDTH_MAX,
            "WIDTH = %g m is not a tyre's width (%g ... %g m)", g->width, MFMC_WIDTH_MIN,
            MFMC_WIDTH_MAX);
    REQUIRE(g->fz0 >= MFMC_FNOMIN_MIN && g->fz0 <= MFMC_FNOMIN_MAX,
            "FNOMIN = %g N is not a tyre's nominal load (%g ... %g N; a file in kN needs "
            "[UNITS] FORCE = 'kN')", g->fz0, MFMC_FNOMIN_MIN, MFMC_FNOMIN_MAX);
    REQUIRE(g->cz >= MFMC_CZ_MIN && g->cz <= MFMC_CZ_MAX,
            "VERTICAL_STIFFNESS = %g N/m is not a tyre's stiffness (%g ... %g N/m)", g->cz,
            MFMC_CZ_MIN, MFMC_CZ_MAX);
    REQUIRE(g->kz >= 0.0, "VERTICAL_DAMPING must be >= 0 (is %g)", g->kz);
    g->rt = p->CROSS_SECTION_RADIUS > 0.0 ? p->CROSS_SECTION_RADIUS : 0.5 * g->width;
    REQUIRE(g->rt <= g->r0, "%s %g exceeds UNLOADED_RADIUS %g",
            p->CROSS_SECTION_RADIUS > 0.0 ? "CROSS_SECTION_RADIUS" : "WIDTH/2 (the crown "
            "radius when CROSS_SECTION_RADIUS is 0)", g->rt, g->r0);
    g->a = p->MC_CONTOUR_A * g->width;
    g->b = p->MC_CONTOUR_B * g->width;
    g->qfz2 = p->Q_FZ2;
    g->qc = p->Q_CAM;
    REQUIRE(g->qc >= 0.0 && g->qc * (0.5 * MFMC_PI) < 1.0,
            "Q_CAM must lie in [0, 2/pi) so that the stiffness stays positive (is %g)", g->qc);
    /* (6.12): Cz = (Fz0/R0) sqrt(qfz1^2 + 4 qfz2)  =>  qfz1 = sqrt((Cz R0/Fz0)^2 - 4 qfz2) */
    {
        double c = g->cz * g->r0 / g->fz0;
        double disc = c * c - 4.0 * g->qfz2;
        REQUIRE(disc >= 0.0, "Q_FZ2 = %g is too large for VERTICAL_STIFFNESS %g (6.12)",
                g->qfz2, g->cz);
        g->qfz1 = sqrt(disc);
    }
    g->rho_fz0 = g->fz0 / g->cz;
    return MFMC_OK;
}

static int validate_model(const mfmc_params *p, const mfmc_geometry *g, char *errbuf,
                          size_t errlen)
{
    REQUIRE(p->model >= MFMC_MODEL_DEFAULT && p->model <= MFMC_MODEL_STANDARD,
            "MC_MODEL: unknown model %d", p->model);
    REQUIRE(p->tyreside == 1 || p->tyreside == -1, "TYRESIDE must be LEFT or RIGHT");
    if (p->MC_CONTOUR_A != 0.0 || p->MC_CONTOUR_B != 0.0 || p->model == MFMC_MODEL_IMPROVED) {
        /* each key on its own, so that the message (and the .tir line) names the one */
        REQUIRE(g->a > 0.0, "MC_CONTOUR_A must be > 0 for the improved model (is %g)",
                p->MC_CONTOUR_A);
        REQUIRE(g->b > 0.0, "MC_CONTOUR_B must be > 0 for the improved model (is %g)",
                p->MC_CONTOUR_B);
        REQUIRE(g->b < g->r0, "MC_CONTOUR_B * WIDTH = %g m must be smaller than "
                "UNLOADED_RADIUS", g->b);
    }
    return MFMC_OK;
}

int mfmc_tyre_create(const mfmc_params *params, const mfmc_allocator *alloc,
                     mfmc_tyre **out, char *errbuf, size_t errlen)
{
    char localbuf[MFMC_ERRMSG_SIZE];
    mfmc_tyre *t;
    int family, st;

    if (!errbuf || errlen == 0) {
        errbuf = localbuf;
        errlen = sizeof localbuf;
    }
    errbuf[0] = '\0';
    if (!out) {
        snprintf(errbuf, errlen, "mfmc_tyre_create: out is NULL");
        return MFMC_EINVAL;
    }
    *out = NULL;
    if (!params) {
        snprintf(errbuf, errlen, "mfmc_tyre_create: params is NULL");
        return MFMC_EINVAL;
    }
    for (int i = 0; i < MFMC_PARAM_COUNT; i++) {
        if (!isfinite(*mfmc_param_cptr(params, i))) {
            snprintf(errbuf, errlen, "parameter %s is not a finite number",
                     mfmc_param_info_get(i)->key);
            return MFMC_EPARAM;
        }
    }
    family = mfmc_family_of_fittyp(params->FITTYP);
    if (!family) {
        /* the shortest text that reads back to the value: 97.0000001 is not "97" */
        char v[40];
        snprintf(v, sizeof v, "%.15g", params->FITTYP);
        if (strtod(v, NULL) != params->FITTYP)
            snprintf(v, sizeof v, "%.17g", params->FITTYP);
        snprintf(errbuf, errlen, "FITTYP %s is not supported (5, 6, 21: MF 5.2; 61: MF 6.1; "
                 "62: MF 6.2; 97: motorcycle Magic Formula)", v);
        return MFMC_EPARAM;
    }
    t = mfmc_alloc(alloc, sizeof *t);
    if (!t) {
        snprintf(errbuf, errlen, "out of memory allocating the tyre");
        return MFMC_ENOMEM;
    }
    memset(t, 0, sizeof *t);
    if (alloc)
        t->alloc = *alloc;
    t->p = *params;
    t->family = family;
    /* The default model: improved for the motorcycle form; for MF 5.2/6.x legacy when the
     * hundreds digit of the .tir USE_MODE is 2 (TNO: "smooth road contact, circular cross
     * section, motorcycles"), else standard.  Computed in double: USE_MODE may be any
     * finite number in a file. */
    if (family == MFMC_FAMILY_MC)
        t->default_model = MFMC_MODEL_IMPROVED;
    else
        t->default_model = fmod(floor(fabs(t->p.USE_MODE) / 100.0), 10.0) == 2.0
                               ? MFMC_MODEL_LEGACY
                               : MFMC_MODEL_STANDARD;
    st = MFMC_OK;
    if (family == MFMC_FAMILY_MC && t->p.model == MFMC_MODEL_STANDARD) {
        snprintf(errbuf, errlen, "MC_MODEL = 'STANDARD' is not a model of the motorcycle "
                 "Magic Formula (FITTYP 97): 'LEGACY' or 'IMPROVED'");
        st = MFMC_EPARAM;
    }
    if (st == MFMC_OK)
        st = prepare_geometry(&t->g, &t->p, errbuf, errlen);
    if (st == MFMC_OK)
        st = validate_model(&t->p, &t->g, errbuf, errlen);
    t->g_std = t->g;
    t->g_std.rt = 0.0;
    t->g_std.qc = 0.0;
    if (st == MFMC_OK && family != MFMC_FAMILY_MC)
        st = mfmc_mf6_prepare(&t->mf6, &t->p, errbuf, errlen);
    t->cpu_level = mfmc_cpu_level(); /* the processor's, once per handle (cpu.c) */
    t->mf6_v3 = mfmc_mf6_v3_available(t->cpu_level);
    t->mc_v3 = mfmc_mc_v3_available(t->cpu_level);
    if (st == MFMC_OK && family == MFMC_FAMILY_MC)
        st = mfmc_mc_prepare(&t->mc, &t->p, errbuf, errlen);
    if (st != MFMC_OK) {
        mfmc_free(&t->alloc, t, sizeof *t);
        return st;
    }
    *out = t;
    return MFMC_OK;
}

void mfmc_tyre_free(mfmc_tyre **tyre)
{
    mfmc_allocator a;
    if (!tyre || !*tyre)
        return;
    a = (*tyre)->alloc;
    mfmc_free(&a, *tyre, sizeof **tyre);
    *tyre = NULL;
}

const mfmc_params *mfmc_tyre_params(const mfmc_tyre *tyre) { return tyre ? &tyre->p : NULL; }

int mfmc_tyre_family(const mfmc_tyre *tyre) { return tyre ? tyre->family : 0; }

const char *mfmc_tyre_errmsg(const mfmc_tyre *tyre) { return tyre ? tyre->errmsg : ""; }
