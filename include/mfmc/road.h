/*
 * road.h -- road surfaces and the 3D contact routine of libmfmc.
 *
 * A road is a surface z(x, y) in road axes (x, y horizontal, z up, right-handed, SI).  It
 * answers the height, its gradient, the upward unit normal and the friction at a point
 * (mfmc_road_eval).  Two kinds:
 *
 *   analytic  a plane with slope and cross-slope, to which one feature may be added: a
 *             crowned (circular) cross-section, a sine undulation, a step, a cleat or a
 *             ramp; the edges of the last three are rounded over a transition length so
 *             that the surface has continuous first derivatives (C1).
 *   OpenCRG   an ASAM OpenCRG file (.crg): a regular grid of heights about a reference
 *             line, with optional heading (phi), slope and banking channels; the ASCII
 *             forms LRFI / LDFI and the binary forms KRBI / KDBI.  Evaluated either
 *             bilinearly (OpenCRG's own evaluation: continuous heights, normals that jump
 *             at every grid line) or smoothly (a C1 tensor-product cubic Hermite surface
 *             through the same grid values, slopes from three-point differences), the
 *             default.
 *
 * The 3D contact routine (mfmc_eval_wheel_road) places the tyre's contour surface -- the
 * improved model's ellipse or the legacy circle (thesis 4.1, 6.2) swept around the spin
 * axis -- above the road, finds the contour point of largest penetration into the surface
 * and the road point below it, and evaluates the wheel on the road's tangent plane there
 * through the same pipeline as mfmc_eval_wheel.  The penetration is measured along the
 * road normal (see mfmc_eval_wheel_road); on a plane the routine is the flat-road routine
 * of the thesis (4.1-4.2, 6.2-6.9).
 *
 * A road is immutable once made: any number of threads may evaluate one road at once.
 * The library never prints; a failing call writes its message into the caller's errbuf.
 *
 * Copyright (c) 2026 the mfmc authors.  MIT licence, see LICENSE.
 */
#ifndef MFMC_ROAD_H
#define MFMC_ROAD_H

#include "mfmc/export.h"

#include <stddef.h>

#include "mfmc/mfmc.h"

#ifdef __cplusplus
extern "C" {
#endif

/* An opaque road surface, made by mfmc_road_create or mfmc_road_open, freed by
 * mfmc_road_free. */
typedef struct mfmc_road mfmc_road;

/* The feature of an analytic road (mfmc_road_analytic.kind). */
typedef enum mfmc_road_kind {
    MFMC_ROAD_PLANE = 1, /* the plane alone */
    MFMC_ROAD_CROWN = 2, /* circular cross-section of radius length about the line
                            y = position, crown height 0 there: z += sqrt(R^2 - dy^2) - R */
    MFMC_ROAD_SINE = 3,  /* z += height sin(2 pi s / length), s = x cos(heading) +
                            y sin(heading) - position */
    MFMC_ROAD_STEP = 4,  /* z += height S((x - position) / transition + 1/2), S the C1
                            cubic 3t^2 - 2t^3 on [0, 1] (0 before, 1 after) */
    MFMC_ROAD_CLEAT = 5, /* a step up at x = position and down again at position + length */
    MFMC_ROAD_RAMP = 6   /* a constant grade from x = position to position + length that
                            climbs height; both kinks rounded by parabolas of length
                            transition (the grade is continuous, piecewise linear) */
} mfmc_road_kind;

/* The description of an analytic road.  Zero-initialise, then set.  Every kind includes
 * the plane z0 + slope x + cross_slope y. */
typedef struct mfmc_road_analytic {
    int kind;           /* mfmc_road_kind */
    double z0;          /* height of the plane at x = y = 0 [m] */
    double slope;       /* dz/dx of the plane [-] */
    double cross_slope; /* dz/dy of the plane [-] */
    double mu;          /* friction coefficient of the surface [-]; 0 means 1 */
    double height;      /* crown: unused; sine: amplitude; step, cleat, ramp: rise [m] */
    double length;      /* crown: radius R > 0; sine: wavelength > 0; cleat: width > 0;
                           ramp: length > 0 [m] */
    double position;    /* crown: y of the crown line; sine: phase offset along s; step,
                           cleat, ramp: x where the feature starts [m] */
    double transition;  /* step, cleat, ramp: length of the rounded edge, > 0 [m] */
    double heading;     /* sine: direction of the wave crests' normal from x [rad] */
} mfmc_road_analytic;

/* How an OpenCRG grid is evaluated (mfmc_road_open). */
typedef enum mfmc_road_interp {
    MFMC_ROAD_SMOOTH = 0,  /* C1 bicubic Hermite through the grid values (default) */
    MFMC_ROAD_BILINEAR = 1 /* bilinear, as the OpenCRG reference library evaluates */
} mfmc_road_interp;

/* What a road answers at a point. */
typedef struct mfmc_road_point {
    double z;          /* height [m] */
    double dzdx, dzdy; /* its gradient [-] */
    double dzdxx, dzdxy, dzdyy; /* its second derivatives [1/m] (piecewise: the smooth
                                   OpenCRG surface is C1, its curvature jumps at grid
                                   lines; the bilinear one has only dzdxy) */
    double nx, ny, nz; /* upward unit normal, (-dzdx, -dzdy, 1) / |.| */
    double mu;         /* friction coefficient [-] */
    int flags;         /* MFMC_ROAD_FLAG_* bits */
} mfmc_road_point;

/* Bits of mfmc_road_point.flags and mfmc_road_contact.flags. */
#define MFMC_ROAD_FLAG_OUTSIDE 0x01 /* the point lies outside the road's data (an OpenCRG
                                       grid's u or v range, a crown beyond 0.99 R): the
                                       height is that of the nearest border, continued */
#define MFMC_ROAD_FLAG_UNCONVERGED 0x02 /* the contact iteration stopped at its limit */
#define MFMC_ROAD_FLAG_MU_IGNORED 0x04  /* no longer set: mfmc_eval_wheel_road applies the
                                           road's friction (kept so that code testing it
                                           still builds) */
#define MFMC_ROAD_FLAG_RESTARTED 0x08   /* the deepest point lay away from the first local
                                           solution (a step, a cleat): the search moved to
                                           it (information, not a warning) */

/*
 * Make an analytic road (copied).  alloc may be NULL (malloc).  MFMC_OK, or MFMC_EINVAL /
 * MFMC_EDOMAIN with errbuf (errlen bytes, may be NULL) naming the bad member; *out is
 * then NULL.
 */
MFMC_API int mfmc_road_create(const mfmc_road_analytic *desc, const mfmc_allocator *alloc,
                              mfmc_road **out, char *errbuf, size_t errlen);

/*
 * Read a road file: an ASAM OpenCRG file (recognised by its $ROAD_CRG or $KD_Definition
 * block), or an mfmc road file -- "KEY = value" lines under a [ROAD] line, keys TYPE
 * ('plane', 'crown', 'sine', 'step', 'cleat', 'ramp' or 'crg'), Z0, SLOPE, CROSS_SLOPE,
 * MU, HEIGHT, LENGTH, POSITION, TRANSITION, HEADING (the members of mfmc_road_analytic)
 * and, for TYPE = 'crg', CRG_FILE (relative to the road file), INTERP ('smooth' or
 * 'bilinear') and MU; '!' and '$' start comments.  interp chooses the OpenCRG evaluation
 * when the file does not (mfmc_road_interp).
 *
 * Returns MFMC_OK; MFMC_WARNING when the road is usable but something was replaced
 * (OpenCRG missing values, which are continued from their nearest valid neighbour in the
 * same cross-section as OpenCRG does): errbuf then says what, with file:line; or an error
 * (MFMC_EIO, MFMC_EPARSE with "file:line: message", MFMC_EINVAL, MFMC_ENOMEM) with *out
 * NULL.
 */
MFMC_API int mfmc_road_open(const char *path, int interp, const mfmc_allocator *alloc,
                            mfmc_road **out, char *errbuf, size_t errlen);

/* Free a road and set *road to NULL; NULL or *road == NULL is a no-op. */
MFMC_API void mfmc_road_free(mfmc_road **road);

/*
 * The surface at (x, y): height, gradient, normal, friction.  Returns MFMC_OK, MFMC_EINVAL
 * (NULL argument) or MFMC_EDOMAIN (x or y not finite).  Outside an OpenCRG grid the border
 * values continue and MFMC_ROAD_FLAG_OUTSIDE is set (the status stays MFMC_OK).
 */
MFMC_API int mfmc_road_eval(const mfmc_road *road, double x, double y, mfmc_road_point *out);

/*
 * A cache for evaluating a road many times near one place (mfmc_road_eval_cached; the
 * contact routine's iterations): the smooth OpenCRG grid cell of the last call, as the
 * polynomials of its cubic Hermite patch (216 bytes, the caller's memory; the road stays
 * read-only).  Its members are private.  Zero it before the first use (= {0}, memset);
 * one cache per thread.  It may go from road to road: a cell is used again only for a
 * road whose 64-bit digest of its grid (heights, reference-line heights and banking,
 * computed when the file is read) is the one the cell was made from -- the same cell of
 * the same heights.
 */
typedef struct mfmc_road_cache {
    unsigned long long grid; /* the digest of the grid the cell belongs to */
    double cell_u, cell_v;   /* the cell's first node indices (>= 1); 0: empty */
    double coef[24];         /* the polynomials */
} mfmc_road_cache;

/*
 * mfmc_road_eval through a cache: inside a smooth OpenCRG grid on a straight reference line
 * with uniform long sections (its interior cells, nodes on all sides) the cell's 16
 * polynomial coefficients are computed when the point enters it and then evaluated
 * (Estrin's scheme), about half the work of mfmc_road_eval for a point in the same cell;
 * the values agree with mfmc_road_eval's to rounding (rows road 8.x: 1e-13 relative to the
 * heights' range and per cell size for the derivatives).  Elsewhere, and for every other
 * road, it is mfmc_road_eval, bit for bit.  Same returns; cache NULL: MFMC_EINVAL.
 */
MFMC_API int mfmc_road_eval_cached(const mfmc_road *road, double x, double y,
                                   mfmc_road_cache *cache, mfmc_road_point *out);

/* The height alone at (x, y) (cheaper than mfmc_road_eval): MFMC_OK, MFMC_EINVAL or
 * MFMC_EDOMAIN as mfmc_road_eval; Outside the data the border height continues. */
MFMC_API int mfmc_road_height(const mfmc_road *road, double x, double y, double *z);

/* The height alone through a cache that is only read (the contact routine's samples near
 * the cell its iteration ended in): inside the cell the cache holds, from its polynomials
 * (mfmc_road_eval_cached's height, to rounding that of mfmc_road_height), elsewhere
 * mfmc_road_height's, bit for bit.  Same returns; cache NULL: MFMC_EINVAL. */
MFMC_API int mfmc_road_height_cached(const mfmc_road *road, double x, double y,
                                     const mfmc_road_cache *cache, double *z);

/* An upper bound on the road's upward curvature, the largest eigenvalue of the height's
 * Hessian anywhere [1/m]: 0 for a plane or a crown (convex), H (2 pi / L)^2 for a sine,
 * 6 H / L^2 for a step or cleat edge, the grade over the transition for a ramp; for a
 * smooth OpenCRG grid 3 (max |second difference| along u / du^2 + along v / dv^2 + max
 * |mixed difference| / (du dv)) plus the reference line's and banking's share; HUGE_VAL
 * for a bilinear grid (kinked at every grid line) or a curved reference line.  The
 * contact routine uses it to skip its search for a second contact where none can occur.
 * NULL: HUGE_VAL. */
MFMC_API double mfmc_road_max_curvature(const mfmc_road *road);

/* An upper bound on the road's height anywhere within the horizontal distance radius of
 * (x, y) [m] (radius 0: at the point): for an OpenCRG grid on a straight reference line
 * with uniform long sections, the largest bound of the tiles of 2 x 2 grid cells that the
 * square of side 2 radius around (x, y) reaches -- each tile's the largest of the node
 * heights its cells interpolate (with the reference line's height and banking) plus the
 * overshoot the smooth interpolant can add (0.28 of their range), computed when the file
 * is read and kept as floats rounded up (memory: a quarter of the grid's heights, one
 * float per 4 nodes); HUGE_VAL otherwise (analytic roads, a curved reference line,
 * non-uniform long sections, a NULL road, a negative or non-finite argument).  The contact
 * routine uses it to skip contour points that cannot touch the road. */
MFMC_API double mfmc_road_max_height(const mfmc_road *road, double x, double y,
                                     double radius);

/* ---- a road in caller memory ---------------------------------------------------------- */

/*
 * A road image: a copy of a road in one block of the caller's memory, for hosts that keep
 * all state in their own arrays (the STI keeps it in WRKARR, src/sti/README.md).  The image
 * is relocatable: the block may be copied whole to another address (a host that moves its
 * arrays); mfmc_road_image_attach then re-points the road's grid at its new place.
 *
 * mfmc_road_image_size: the bytes an image of road needs (0 for NULL).
 *
 * mfmc_road_image_write: write the image of road into mem (size bytes, 8-byte aligned).
 * Returns the road handle inside mem (evaluate it like any road; mfmc_road_free on it only
 * sets the pointer to NULL: the memory is the caller's), or NULL when an argument is NULL,
 * mem is misaligned or size is below mfmc_road_image_size.  road itself is unchanged.
 *
 * mfmc_road_image_attach: the road of an image at mem (size bytes), after the block was
 * possibly moved: checks the image's mark and size, re-points the grid when mem is not
 * where it was last attached (writes into the image; one thread at a time per image), and
 * returns the handle, or NULL when mem holds no image that fits in size.
 */
MFMC_API size_t mfmc_road_image_size(const mfmc_road *road);
MFMC_API mfmc_road *mfmc_road_image_write(const mfmc_road *road, void *mem, size_t size);
MFMC_API mfmc_road *mfmc_road_image_attach(void *mem, size_t size);

/* ---- the 3D contact routine ----------------------------------------------------------- */

/*
 * A wheel above a road, in road axes:
 *   centre      wheel-centre position O [m]
 *   spin_axis   direction of the spin axis yc (towards the wheel's left), any length > 0;
 *               upright wheel heading along +x: (0, 1, 0); camber gamma (top towards -y):
 *               (0, cos(gamma), sin(gamma))
 *   velocity    wheel-centre velocity [m/s]
 *   omega, phit, pressure, transient, u, v   as in mfmc_wheel_input
 */
typedef struct mfmc_road_wheel_input {
    double centre[3];
    double spin_axis[3];
    double velocity[3];
    double omega;
    double phit;
    double pressure;
    int transient;
    double u, v;
} mfmc_road_wheel_input;

/*
 * Where and how the wheel touches the road (road axes):
 *   rho        penetration of the undeformed contour into the surface along the road
 *              normal at P [m] (< 0: the gap when off the road)
 *   point_a    A: the contour point of largest penetration (undeformed contour)
 *   point_p    P = A + rho n: the road point whose tangent plane is the contact plane
 *   point_c    C: origin of the W axes, O - Rl zc on the contact plane (the STI's VARINF)
 *   normal     n: the road's upward unit normal at P, the zw axis
 *   x_axis, y_axis   xw, yw of the local W axes
 *   h          distance of O above the contact plane [m]
 *   gamma      camber relative to the contact plane [rad]
 *   vx, vy, dhdt     the wheel-centre velocity in the local W axes (dhdt along n) [m/s]
 *   mu         the road's friction at P
 *   iterations Newton iterations used
 *   flags      MFMC_ROAD_FLAG_* bits
 */
typedef struct mfmc_road_contact {
    double rho;
    double point_a[3];
    double point_p[3];
    double point_c[3];
    double normal[3];
    double x_axis[3];
    double y_axis[3];
    double h;
    double gamma;
    double vx, vy, dhdt;
    double mu;
    int iterations;
    int flags;
} mfmc_road_contact;

/*
 * The wheel-state evaluation on a road.  The contact routine finds the point A of the
 * contour surface with the largest penetration into the road measured along the road
 * normal: A and the road point P satisfy P - A = rho n(P) with n(P) the contour's outward
 * normal at A reversed (Newton's method on the road position of P with the road's
 * second derivatives, started where the contour touches a level road; then, where the
 * road can bend enough for a second contact (mfmc_road_max_curvature), contour points
 * around the wheel are compared with the road and the search restarts from a deeper
 * one, flag MFMC_ROAD_FLAG_RESTARTED).  [decision] Along the normal rather than
 * vertically because rho then does not depend on how the road is tilted in its axes,
 * and the contact plane (the tangent plane at P) gives the same rho and A in the flat
 * routine (4.1, 6.9), whose rho is measured along the road normal too.  The wheel is then evaluated by mfmc_eval_wheel
 * with h, gamma, vx, vy, dhdt of that plane: the same pipeline and result.  On a plane
 * this is mfmc_eval_wheel (to rounding).
 *
 * A point contact represents a road whose curvature is smaller than the tyre's: there the
 * deepest point is unique and moves continuously.  Where the road bends more sharply than
 * the contour (a step or cleat edge shorter than the tyre's radius), the tyre would touch
 * in two places; the routine takes the deeper one, so rho stays continuous but the contact
 * point, the normal and the forces' direction move over to the other contact at once.
 * Enveloping (several contact points, an effective road) is not modelled.
 *
 * The road's friction mu at P scales the tyre's: the wheel is evaluated with LMUX mu and
 * LMUY mu (Pacejka, Tire and Vehicle Dynamics, 3rd ed., 4.3.2; the STI applies its road's
 * friction the same way), so the result is that of a handle made with those factors.
 *
 * contact may be NULL.  Returns as mfmc_eval_wheel (MFMC_WARNING also when the iteration
 * did not converge or the contact lies outside the road data: contact->flags); on an
 * error out and contact are untouched.
 */
MFMC_API int mfmc_eval_wheel_road(mfmc_tyre *tyre, const mfmc_road *road,
                                  const mfmc_options *opt, const mfmc_road_wheel_input *in,
                                  mfmc_road_contact *contact, mfmc_result *out);

/*
 * The contact routine of mfmc_eval_wheel_road alone: the same contact (every member), no
 * forces.  For a host that evaluates the tyre itself on the contact plane -- e.g. a road
 * routine of an STI host (mfmc/sti.h) that answers the plane through contact->point_p with
 * the normal contact->normal, so that the STI evaluates on the 3D contact's tangent plane.
 * contact->mu is the road's friction (the caller applies it; the STI does).  Returns
 * MFMC_OK, MFMC_WARNING (the contact's flags: outside the data, unconverged) or an error
 * as mfmc_eval_wheel_road (contact untouched).
 */
MFMC_API int mfmc_road_contact_find(mfmc_tyre *tyre, const mfmc_road *road,
                                    const mfmc_options *opt, const mfmc_road_wheel_input *in,
                                    mfmc_road_contact *contact);

#ifdef __cplusplus
}
#endif

#endif /* MFMC_ROAD_H */
