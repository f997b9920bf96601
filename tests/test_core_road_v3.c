/*
 * test_core_road_v3.c -- the x86-64-v3 build of the 3D contact routine (road_contact_v3.c,
 * what mfmc_eval_wheel_road and mfmc_road_contact_find use on a processor that has it)
 * against the baseline build, bit for bit.
 *
 *   corev3 1.x  random poses over roads that take every path of the routine: a rough and a
 *               quadratic OpenCRG grid (smooth: the cached cell, the second-contact search
 *               on the rough one), the rough grid bilinear (the difference-Jacobian
 *               iteration, unconverged contacts), a 2 cm step (restarts), the same on a
 *               curved reference line (no cache, no bounds), the crowned and the sine road
 *               (analytic), each for the improved and the legacy contour: every member of
 *               mfmc_road_contact and the status must be the same bytes.
 *
 * Skipped, and said so, where the processor or the compiler has no such build; the rows
 * then still check that the baseline build gives what mfmc_road_contact_find gives.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "internal.h"
#include "mfmc/road.h"
#include "mfmc/tir.h"
#include "road_contact.h"
#include "testutil.h"

static uint64_t rng = 0x2545f4914f6cdd1du;

static double urand(double lo, double hi)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return lo + (hi - lo) * ((double)(rng >> 11) / 9007199254740992.0);
}

typedef struct road_row {
    const char *id;
    const char *file;    /* under tests/data, or NULL: the analytic road below */
    int interp;          /* mfmc_road_interp */
    int kind;            /* analytic: mfmc_road_kind */
    double x0, x1, ymax; /* the wheel centres' range [m] */
} road_row;

static void test_v3_contact(void **state)
{
    static const road_row rows[] = {
        {"corev3 1.1", "road/rough_krbi.crg", MFMC_ROAD_SMOOTH, 0, 1.0, 9.0, 0.4},
        {"corev3 1.2", "road/quad_krbi.crg", MFMC_ROAD_SMOOTH, 0, 1.0, 9.0, 0.4},
        {"corev3 1.3", "road/rough_krbi.crg", MFMC_ROAD_BILINEAR, 0, 1.0, 9.0, 0.4},
        {"corev3 1.4", "road/step_krbi.crg", MFMC_ROAD_SMOOTH, 0, 1.6, 2.4, 0.3},
        {"corev3 1.5", "road/step_phi_krbi.crg", MFMC_ROAD_SMOOTH, 0, 1.6, 2.4, 0.3},
        {"corev3 1.6", NULL, 0, MFMC_ROAD_CROWN, -1.0, 1.0, 0.5},
        {"corev3 1.7", NULL, 0, MFMC_ROAD_SINE, -1.0, 1.0, 0.5},
    };
    char path[1024], err[256];
    mfmc_tyre *t = NULL;
    int cpu = mfmc_cpu_level(), v3 = mfmc_road_contact_v3_available(cpu);
    (void)state;
    snprintf(path, sizeof path, "%s/front_120_70_ZR17.tir", MFMC_DATA_DIR);
    assert_true(mfmc_tyre_load(path, NULL, &t, err, sizeof err) <= MFMC_WARNING);
    if (!v3)
        print_message("no x86-64-v3 build of the contact routine here: baseline only\n");
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const road_row *w = &rows[i];
        mfmc_road *road = NULL;
        int n, differ = 0, restarted = 0;
        if (w->file) {
            snprintf(path, sizeof path, "%s/%s", MFMC_TEST_DATA_DIR, w->file);
            assert_true(mfmc_road_open(path, w->interp, NULL, &road, err, sizeof err) <=
                        MFMC_WARNING);
        } else {
            mfmc_road_analytic a;
            memset(&a, 0, sizeof a);
            a.kind = w->kind;
            a.length = w->kind == MFMC_ROAD_CROWN ? 3.0 : 0.8;
            a.height = 0.01;
            a.slope = 0.02;
            assert_int_equal(mfmc_road_create(&a, NULL, &road, err, sizeof err), MFMC_OK);
        }
        for (n = 0; n < 2000; n++) {
            mfmc_road_wheel_input in;
            mfmc_road_contact cb, cv, cf;
            mfmc_road_point rp;
            mfmc_options opt;
            double x = urand(w->x0, w->x1), y = urand(-w->ymax, w->ymax);
            double g = urand(-0.9, 0.9), yaw = urand(-0.3, 0.3);
            int rb, rv, rf;
            memset(&in, 0, sizeof in);
            memset(&opt, 0, sizeof opt);
            opt.model = (n & 1) ? MFMC_MODEL_LEGACY : MFMC_MODEL_IMPROVED;
            assert_int_equal(mfmc_road_eval(road, x, y, &rp), MFMC_OK);
            in.centre[0] = x;
            in.centre[1] = y;
            in.centre[2] = rp.z + urand(0.26, 0.31) * cos(g);
            in.spin_axis[0] = -sin(yaw) * cos(g);
            in.spin_axis[1] = cos(yaw) * cos(g);
            in.spin_axis[2] = sin(g);
            in.velocity[0] = urand(5.0, 40.0);
            in.velocity[1] = urand(-1.0, 1.0);
            in.omega = in.velocity[0] / 0.3;
            memset(&cb, 0x5a, sizeof cb);
            memset(&cv, 0x5a, sizeof cv);
            memset(&cf, 0x5a, sizeof cf);
            rf = mfmc_road_contact_find(t, road, &opt, &in, &cf);
            rb = mfmc_road_contact_build(t, road, &opt, &in, 0, &cb);
            if (rb != rf || (rb <= MFMC_WARNING && memcmp(&cb, &cf, sizeof cb) != 0))
                fail_msg("%s: the baseline build differs from mfmc_road_contact_find at "
                         "pose %d (status %d / %d)", w->id, n, rb, rf);
            if (rb <= MFMC_WARNING && (cb.flags & MFMC_ROAD_FLAG_RESTARTED))
                restarted++;
            if (!v3)
                continue;
            rv = mfmc_road_contact_build(t, road, &opt, &in, 1, &cv);
            if (rv != rb || (rb <= MFMC_WARNING && memcmp(&cv, &cb, sizeof cb) != 0)) {
                if (differ++ < 5)
                    print_message("%s pose %d: status %d / %d, rho %.17g / %.17g, P x "
                                  "%.17g / %.17g\n", w->id, n, rv, rb, cv.rho, cb.rho,
                                  cv.point_p[0], cb.point_p[0]);
            }
        }
        if (differ)
            fail_msg("%s: the x86-64-v3 build differs in %d of 2000 poses", w->id, differ);
        if (w->kind == 0 && strstr(w->file, "step") && restarted == 0)
            fail_msg("%s: no pose restarted (the row is to cover the restart)", w->id);
        mfmc_road_free(&road);
    }
    mfmc_tyre_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_v3_contact),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
