/*
 * test_layer_road_segments.c -- white-box rows of the road layer (src/road): the nearest
 * segment of a curved reference line found by blocks of segments (mfmc_road__nearest_segment,
 * crg.c) against the scan of every segment (mfmc_road__nearest_segment_scan).  The blocked
 * search must give the scan's answer bit for bit -- the same segment (the first of the
 * nearest) and the same parameter along it -- on and beside the road and far from it.
 *
 *   road 9.1-9.3  OpenCRG files whose reference line is given by a heading channel
 *                 (the curved-line path), 20 000 points each: the box of the road's
 *                 reference line widened by 3 m, and out to 100 m
 *   road 9.4      the boxes exist for those files (the blocked path is the one tested)
 */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "mfmc/road.h"
#include "road/road_internal.h"
#include "testutil.h"

typedef struct segment_row {
    const char *id, *file;
    double spread; /* how far beyond the reference line's box the points go [m] */
} segment_row;

static const segment_row rows[] = {
    {"road 9.1", "road/bank_phi_slope.crg", 3.0},
    {"road 9.2", "road/rough_phi_krbi.crg", 3.0},
    {"road 9.3", "road/step_phi_krbi.crg", 100.0},
};

static void test_nearest_segment(void **state)
{
    unsigned long long seed = 99;
    (void)state;
    for (size_t k = 0; k < sizeof rows / sizeof rows[0]; k++) {
        const segment_row *w = &rows[k];
        char path[1024], err[512] = "";
        mfmc_road *r = NULL;
        const mfmc_road_grid *g;
        double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
        int st = mfmc_road_open(mfmc_test_data_path(path, sizeof path, w->file),
                                MFMC_ROAD_SMOOTH, NULL, &r, err, sizeof err);
        if (st > MFMC_WARNING)
            fail_msg("%s %s: %s", w->id, w->file, err);
        g = &r->g;
        /* road 9.4 */
        if (!g->cphi || !g->seg_box || g->nseg_box != (g->nu - 1 + SEG_BLOCK - 1) / SEG_BLOCK)
            fail_msg("road 9.4 %s: no segment boxes (cphi %p, %zu boxes)", w->file,
                     (const void *)g->cphi, g->nseg_box);
        for (size_t i = 0; i < g->nu; i++) {
            x0 = g->px[i] < x0 ? g->px[i] : x0;
            x1 = g->px[i] > x1 ? g->px[i] : x1;
            y0 = g->py[i] < y0 ? g->py[i] : y0;
            y1 = g->py[i] > y1 ? g->py[i] : y1;
        }
        for (int n = 0; n < 20000; n++) {
            size_t ba, bb;
            double ta, tb, f1, f2, x, y;
            seed = seed * 6364136223846793005ull + 1442695040888963407ull;
            f1 = (double)(seed >> 11) / 9007199254740992.0;
            seed = seed * 6364136223846793005ull + 1442695040888963407ull;
            f2 = (double)(seed >> 11) / 9007199254740992.0;
            x = x0 - w->spread + (x1 - x0 + 2.0 * w->spread) * f1;
            y = y0 - w->spread + (y1 - y0 + 2.0 * w->spread) * f2;
            if (n % 7 == 0) { /* exactly on a reference-line point: ties of two segments */
                size_t i = (size_t)(f1 * (double)(g->nu - 1));
                x = g->px[i];
                y = g->py[i];
            }
            mfmc_road__nearest_segment(g, x, y, &ba, &ta);
            mfmc_road__nearest_segment_scan(g, x, y, &bb, &tb);
            if (ba != bb || memcmp(&ta, &tb, sizeof ta) != 0)
                fail_msg("%s %s at (%.17g, %.17g): blocks give segment %zu t %.17g, the scan "
                         "%zu t %.17g", w->id, w->file, x, y, ba, ta, bb, tb);
        }
        mfmc_road_free(&r);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_nearest_segment)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
