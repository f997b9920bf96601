/*
 * road_internal.h -- the road handle shared by road.c (analytic roads, the road file,
 * evaluation) and crg.c (the OpenCRG reader and its grid).  Not installed.
 */
#ifndef MFMC_ROAD_INTERNAL_H
#define MFMC_ROAD_INTERNAL_H

#include <stddef.h>

#include "mfmc/road.h"

/* mfmc_road.type beyond the analytic kinds */
#define MFMC_ROAD_TYPE_CRG 100

/* The OpenCRG grid, in the reference line's (u, v) axes. */
typedef struct mfmc_road_grid {
    size_t nu, nv;
    double u0, du;      /* u of row 0 and the row increment (REFERENCE_LINE_INCREMENT) */
    double *u;          /* nu row positions (u0 + i du) */
    double *v;          /* nv long-section positions, ascending (right to left) */
    int v_uniform;      /* v[j] = v[0] + j dv */
    double dv;
    double inv_du, inv_dv; /* 1 / du, 1 / dv */
    float *z;           /* nu * nv heights, row i at z + i nv (OpenCRG keeps floats too) */
    double *refz;       /* nu reference-line heights (slope integrated), NULL if none */
    double *bank;       /* nu banking values (cross slope), NULL if none */
    double bank_const;  /* REFERENCE_LINE_START_B when there is no banking channel */
    double *px, *py;    /* nu reference-line points */
    float *tile;        /* mfmc_road_max_height: an upper bound of the height over each
                           tile of 2 x 2 cells (tile (p, q): cells 2p, 2p+1 along u and
                           2q, 2q+1 along v), (nu / 2) x (nv / 2), row p at tile +
                           p (nv / 2); NULL for a curved reference line or non-uniform long
                           sections */
    double *cphi, *sphi; /* nu: heading of the segment ending at point i (i >= 1; row 0 =
                            row 1), NULL for a straight line */
    float *seg_box;     /* a curved line: the bounding box (x lo, x hi, y lo, y hi, rounded
                           outwards and 1e-6 m wider) of each block of SEG_BLOCK segments
                           (block b: segments 1 + b SEG_BLOCK ...), then of each block's
                           sub-blocks of SEG_SUB, in the memory of the tile bounds, which a
                           curved line does not have; NULL where that memory is too small
                           (then every segment is tried) */
    size_t nseg_box;    /* the number of blocks */
    double cphi0, sphi0; /* heading of a straight line */
    int interp;         /* mfmc_road_interp */
    unsigned long long digest; /* of the grid's values (mfmc_road_cache) */
    double max_curv;    /* mfmc_road_max_curvature of the grid */
} mfmc_road_grid;

/* (x, y) -> (u, v) on a straight reference line (g->cphi NULL): along and across it. */
static inline void mfmc_road__straight_uv(const mfmc_road_grid *g, double x, double y,
                                          double *u, double *v)
{
    double dx = x - g->px[0], dy = y - g->py[0];
    *u = g->u0 + dx * g->cphi0 + dy * g->sphi0;
    *v = -dx * g->sphi0 + dy * g->cphi0;
}

struct mfmc_road {
    mfmc_allocator alloc;
    int type;               /* mfmc_road_kind, or MFMC_ROAD_TYPE_CRG */
    mfmc_road_analytic a;   /* analytic: the description (plane part also for CRG: 0) */
    double mu;              /* friction coefficient */
    mfmc_road_grid g;
    void *block;            /* one allocation holding every grid array */
    size_t block_size;
    const void *image_at;   /* a road image (image.c): the address it was last attached
                               at; NULL for a road of its own allocation */
};

/* Allocation through an allocator (NULL: malloc/realloc/free), realloc semantics. */
void *mfmc_road__realloc(const mfmc_allocator *a, void *p, size_t osize, size_t nsize);

/* Read an OpenCRG file (its len bytes in buf, NUL-terminated) into r (r->alloc set, everything else zero).  Returns MFMC_OK,
 * MFMC_WARNING (usable, errbuf says what was replaced) or an error with errbuf. */
int mfmc_road__read_crg(mfmc_road *r, const char *path, const char *buf, size_t len,
                        int interp, char *errbuf, size_t errlen);

/* Height, gradient and second derivatives h[3] (xx, xy, yy) of the grid at (x, y) (the
 * height alone when dzdx, dzdy, h are NULL);
 * returns MFMC_ROAD_FLAG_OUTSIDE when clipped to the grid. */
int mfmc_road__grid_eval(const mfmc_road_grid *g, double x, double y, double *z,
                         double *dzdx, double *dzdy, double h[3]);

/* The grid part of mfmc_road_eval_cached: 0 with z, the gradient and h[3] (xx, xy, yy)
 * through the cache, or -1 where the cache does not apply (then the cache is untouched). */
int mfmc_road__grid_cached(const mfmc_road_grid *g, double x, double y,
                           mfmc_road_cache *cache, double *z, double *dzdx, double *dzdy,
                           double h[3]);

/* The grid part of mfmc_road_height_cached: 0 with z from the cell the cache holds or, in
 * the other interior cells of a smooth grid, as mfmc_road_height; -1 elsewhere (the cache
 * is only read). */
int mfmc_road__grid_height_cached(const mfmc_road_grid *g, double x, double y,
                                  const mfmc_road_cache *cache, double *z);

/* The reference line's segments per block of seg_box, and per sub-block (the boxes of a
 * block's sub-blocks follow those of all the blocks). */
#define SEG_BLOCK 32
#define SEG_SUB 8

/* The nearest segment of a curved reference line to (x, y): the first (lowest i) of the
 * segments i = 1 .. nu-1 (from point i-1, heading phi[i], length du) at the least distance,
 * *best = i and *t its parameter along the segment, unclamped.  The blocked search skips
 * the blocks whose box lies farther than the best distance found (the same answer as
 * mfmc_road__nearest_segment_scan, which tries every segment, bit for bit: rows road 9.x). */
void mfmc_road__nearest_segment(const mfmc_road_grid *g, double x, double y, size_t *best,
                                double *t);
void mfmc_road__nearest_segment_scan(const mfmc_road_grid *g, double x, double y,
                                     size_t *best, double *t);

/* Free the grid arrays of r. */
void mfmc_road__grid_free(mfmc_road *r);

#endif /* MFMC_ROAD_INTERNAL_H */
