/*
 * internal.h -- the tyre handle and the interfaces between the pipeline stages.
 *
 * Not installed.  The core (src/core) may include it; the shims on top (src/tir, src/sti,
 * src/tydex) and the tools use only the public headers in include/mfmc.
 *
 * The pipeline, one file a stage (see README.md, "Layout"):
 *   contact.c            flat-road contact: circular (4.1-4.2) or elliptic (6.2-6.9)
 *   vertical.c           vertical load: linear (4.3) or camber-progressive (6.10-6.12)
 *   rolling_radius.c     effective rolling radius (4.7; 6.13-6.17)
 *   slip.c               slip quantities (A.8-A.12) and transient slip (A.23-A.26)
 *   mf_mc.c              motorcycle Magic Formula (A.13-A.21, mc-magic-formula.md)
 *   mf6.c                MF 5.2 / 6.1 / 6.2 (mf6-equations.md)
 *   rolling_resistance.c rolling resistance: W (A.22) or T (6.25-6.28)
 *   axes.c               W <-> C <-> T transformations (C.18-C.33, 6.20-6.24)
 *   hub.c                measurement-hub equations (C.1-C.17)
 *   thesis.c             the stages in order before the Magic Formula, at either level
 *   mc_point.c           the motorcycle form's point after its contact (limits, form,
 *                        rolling resistance, moments, transfer; shared with mc_batch.c)
 *   evaluate.c           the two public evaluation levels, running the stages in order
 */
#ifndef MFMC_INTERNAL_H
#define MFMC_INTERNAL_H

#include "mfmc/mfmc.h"
#include "mf6.h"
#include "mf_mc.h"

#define MFMC_ERRMSG_SIZE 256
#define MFMC_PI 3.14159265358979323846

/* Constants derived once from the property set at mfmc_tyre_create (never per call). */
typedef struct mfmc_geometry {
    double r0;      /* UNLOADED_RADIUS [m] */
    double width;   /* WIDTH [m] */
    double rt;      /* legacy crown radius of the circular cross-section (4.1) [m] */
    double a, b;    /* improved contour ellipse semi-axes (6.2) [m] */
    double fz0;     /* FNOMIN [N] */
    double cz;      /* VERTICAL_STIFFNESS at the nominal pressure [N/m] */
    double kz;      /* VERTICAL_DAMPING [N s/m] */
    double qfz1;    /* derived linear coefficient of (6.12) */
    double qfz2;    /* Q_FZ2 */
    double qc;      /* Q_CAM: stiffness loss with camber (6.11) [1/rad] */
    double rho_fz0; /* Fz0 / Cz, the nominal deflection (4.8, 6.16) [m] */
} mfmc_geometry;

struct mfmc_tyre {
    mfmc_allocator alloc;
    mfmc_params p;
    int family;             /* mfmc_family from FITTYP */
    int default_model;      /* the model when neither the call nor MC_MODEL chooses */
    mfmc_geometry g;
    mfmc_geometry g_std;    /* the standard model's wheel level: rt = 0, qc = 0 */
    mfmc_mf6_const mf6;     /* MF 5.2/6.x constants (mf6.h) */
    int mf6_v3;             /* use the x86-64-v3 build of the MF 5.2/6.x entries (mf6.h) */
    int mc_v3;              /* ... and of the motorcycle form's (mf_mc.h) */
    int cpu_level;          /* mfmc_cpu_level() at creation: 0, 3 (x86-64-v3), 4 (v4) */
    mfmc_mc_const mc;       /* motorcycle Magic Formula constants (mf_mc.h) */
    char errmsg[MFMC_ERRMSG_SIZE];
};

/* Set the detail message of a failing call (printf format) and return status: into the
 * caller's opt->errbuf when it gives one (race-free on a shared handle), else into the
 * handle's message. */
int mfmc_fail(mfmc_tyre *t, const mfmc_options *opt, int status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* The instruction-set level of this processor and operating system (cpu.c): 0 baseline
 * x86-64 (or another architecture), 3 x86-64-v3 (AVX2, FMA, ...), 4 x86-64-v4 (AVX-512).
 * Executes CPUID: asked once per tyre handle, kept in mfmc_tyre.cpu_level. */
int mfmc_cpu_level(void);

/* Allocate / free through the handle's allocator. */
void *mfmc_alloc(const mfmc_allocator *a, size_t n);
void mfmc_free(const mfmc_allocator *a, void *ptr, size_t n);

#endif /* MFMC_INTERNAL_H */
