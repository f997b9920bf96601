/*
 * test_core_stages.c -- tables for the pipeline stages of the thesis model: contact
 * routine (4.1-4.2, 6.2-6.9), vertical load (4.3, 6.11-6.12), effective rolling radius
 * (4.7, 6.13-6.17), slips (A.8-A.11, A.23-A.26), rolling resistance (A.22, 6.27-6.28).
 *
 * Expected values were computed independently of the C code, with the thesis's own
 * forms (the tan-form of 6.6-6.8 where the code uses the sin/cos form, the explicit
 * forward law where the code solves the inverse).
 */
#include <math.h>
#include <string.h>

#include "stages.h"
#include "testutil.h"

#define DEG (3.14159265358979323846 / 180.0)

/* Test geometry: front-tyre-like, R0 0.319 m, WIDTH 0.12 m, ellipse a 0.06 m, b 0.08 m,
 * circle rt 0.06 m, Cz 150 kN/m, Fz0 1600 N, Q_FZ2 1, Q_CAM 0.3. */
static mfmc_tyre *make_tyre(void)
{
    mfmc_params p;
    mfmc_tyre *t = NULL;
    char err[256];
    mfmc_test_thesis_params(&p);
    assert_int_equal(mfmc_tyre_create(&p, NULL, &t, err, sizeof err), MFMC_OK);
    return t;
}

struct contact_row {
    const char *id, *eq;
    int improved;
    double gamma_deg, h;
    double rho_free, ua, va, ya, reo;
};

static void test_contact(void **state)
{
    static const struct contact_row rows[] = {
        /* improved, (6.6-6.9), (6.14); ya = lateral offset of A from C */
        {"contact 1.1", "6.6-6.9", 1, 0, 0.29, 0.029000000000000026, 0.0, -0.08, 0.0, 0.319},
        {"contact 1.2", "6.6-6.9", 1, 10, 0.29, 0.024839611474940626, -0.007866226831178465,
         -0.0793094919407137, -0.0036076823661606652, 0.3183094919407137},
        {"contact 1.3", "6.6-6.9", 1, 30, 0.29, -0.0075215841428116215, -0.02384158242717078,
         -0.07341303483857976, -0.03187247669405216, 0.31241303483857974},
        {"contact 1.4", "6.6-6.9", 1, 50, 0.29, -0.06740353182853279, -0.03998478788550771,
         -0.059646614697655635, -0.14253368843563607, 0.29864661469765563},
        {"contact 1.5", "6.6-6.9 sym", 1, -30, 0.29, -0.0075215841428116215,
         0.02384158242717078, -0.07341303483857976, 0.03187247669405216, 0.31241303483857974},
        /* legacy circle (4.1); ua, va of the circle's lowest point; ya = -(rt - rho') tan */
        {"contact 2.1", "4.1", 0, 0, 0.29, 0.029000000000000026, 0.0, -0.06, 0.0, 0.319},
        {"contact 2.2", "4.1", 0, 10, 0.29, 0.02506520803016188, -0.06 * 0.17364817766693033,
         -0.06 * 0.98480775301220802, -0.0061599463897198834, 0.319},
        {"contact 2.3", "4.1", 0, 30, 0.29, -0.005699420419830348, -0.03, -0.06 * 0.86602540378443865,
         -0.03793157806499144, 0.319},
        {"contact 2.4", "4.1", 0, 50, 0.29, -0.0635180090911863, -0.06 * 0.76604444311897801,
         -0.06 * 0.64278760968653936, -0.14720303108450555, 0.319},
    };
    mfmc_tyre *t = make_tyre();
    (void)state;
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const struct contact_row *r = &rows[i];
        mfmc_contact c;
        double g = r->gamma_deg * DEG;
        mfmc_contact_from_height(&t->g, r->improved, g, NULL, r->h, &c);
        MFMC_CHECK_CLOSE(r->id, "rho'", c.rho_free, r->rho_free, 1e-12);
        MFMC_CHECK_CLOSE(r->id, "rho = max(0, rho') (4.2)", c.rho,
                         r->rho_free > 0 ? r->rho_free : 0.0, 1e-12);
        MFMC_CHECK_CLOSE(r->id, "uA", c.ua, r->ua, 1e-12);
        MFMC_CHECK_CLOSE(r->id, "vA", c.va, r->va, 1e-12);
        MFMC_CHECK_CLOSE(r->id, "offset of A from C", c.ya, r->ya, 1e-12);
        MFMC_CHECK_CLOSE(r->id, "Reo (6.14)", c.reo, r->reo, 1e-12);
        MFMC_CHECK_CLOSE(r->id, "Rl = h / cos(gamma)", c.rl, r->h / cos(g), 1e-12);
        {
            /* the same row through a known camber (the road routine's: the sine, cosine and
             * lowest point its last iteration formed, mfmc_camber_known) */
            mfmc_camber_known k;
            mfmc_contact ck;
            k.s = sin(g);
            k.co = cos(g);
            (void)mfmc_contact_lowest_point(&t->g, r->improved, k.s, k.co, &k.ua, &k.va, NULL);
            mfmc_contact_from_height(&t->g, r->improved, 99.0, &k, r->h, &ck);
            MFMC_CHECK_CLOSE(r->id, "rho' (known camber)", ck.rho_free, r->rho_free, 1e-12);
            MFMC_CHECK_CLOSE(r->id, "uA (known camber)", ck.ua, r->ua, 1e-12);
            MFMC_CHECK_CLOSE(r->id, "vA (known camber)", ck.va, r->va, 1e-12);
            MFMC_CHECK_CLOSE(r->id, "offset of A (known camber)", ck.ya, r->ya, 1e-12);
            MFMC_CHECK_CLOSE(r->id, "Reo (known camber)", ck.reo, r->reo, 1e-12);
        }
        /* the inverse: the geometry for the deflection found gives the same height */
        if (c.rho > 0.0) {
            mfmc_contact d;
            mfmc_contact_from_deflection(&t->g, r->improved, g, c.rho, &d);
            MFMC_CHECK_CLOSE(r->id, "h from rho (inverse)", d.h, r->h, 1e-12);
        }
    }
    mfmc_tyre_free(&t);
}

static void test_contact_continuity(void **state)
{
    /* A (uA, vA) and rho are continuous through gamma = 0 and smooth up to 85 degrees */
    mfmc_tyre *t = make_tyre();
    (void)state;
    for (int improved = 0; improved <= 1; improved++) {
        mfmc_contact c0, c1;
        double prev_rho = 0.0;
        mfmc_contact_from_height(&t->g, improved, -1e-9, NULL, 0.3, &c0);
        mfmc_contact_from_height(&t->g, improved, 1e-9, NULL, 0.3, &c1);
        MFMC_CHECK_CLOSE_S("contact 3.1", "rho continuous at gamma = 0", c1.rho, c0.rho, 1e-9, 1e-3);
        MFMC_CHECK_CLOSE_S("contact 3.2", "uA continuous at gamma = 0", c1.ua, c0.ua, 1e-6, 1e-3);
        for (int k = -850; k <= 850; k++) {
            mfmc_contact c;
            mfmc_contact_from_height(&t->g, improved, k * 0.1 * DEG, NULL, 0.25, &c);
            assert_true(isfinite(c.rho) && isfinite(c.ua) && isfinite(c.va) &&
                        isfinite(c.ya) && isfinite(c.reo) && isfinite(c.rl));
            if (k > -850)
                assert_true(fabs(c.rho - prev_rho) < 1e-3); /* no jump over 0.1 degree */
            prev_rho = c.rho;
        }
    }
    mfmc_tyre_free(&t);
}

struct vertical_row {
    const char *id, *eq;
    int improved;
    double gamma_deg, rho, fz;
};

static void test_vertical(void **state)
{
    static const struct vertical_row rows[] = {
        {"vertical 1.1", "4.3", 0, 0, 0.005, 750.0},
        {"vertical 1.2", "4.3", 0, 50, 0.01, 1500.0},
        {"vertical 1.3", "4.2-4.3 lift-off", 0, 10, 0.0, 0.0},
        {"vertical 2.1", "6.11", 1, 0, 0.005, 748.7140661455288},
        {"vertical 2.2", "6.11", 1, 30, 0.005, 631.106335653422},
        {"vertical 2.3", "6.11", 1, 50, 0.010, 1105.9827046742412},
        {"vertical 2.4", "6.11 |gamma|", 1, -50, 0.010, 1105.9827046742412},
        {"vertical 2.5", "6.11 lift-off", 1, 20, 0.0, 0.0},
    };
    mfmc_tyre *t = make_tyre();
    (void)state;
    /* (6.12): qfz1 from Cz and qfz2 */
    MFMC_CHECK_CLOSE("vertical 0.1", "qfz1 (6.12)", t->g.qfz1, 29.83929940636174, 1e-13);
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const struct vertical_row *r = &rows[i];
        double g = r->gamma_deg * DEG, cz;
        double fz = mfmc_vertical_elastic(&t->g, r->improved, g, r->rho, &cz);
        MFMC_CHECK_CLOSE(r->id, "Fz elastic", fz, r->fz, 1e-12);
        MFMC_CHECK_CLOSE_S(r->id, "rho from Fz (inverse)",
                           mfmc_vertical_deflection(&t->g, r->improved, g, r->fz), r->rho,
                           1e-12, 1e-3);
        /* the tangent stiffness is the derivative of the law */
        if (r->rho > 0.0) {
            double e = 1e-7;
            double d = (mfmc_vertical_elastic(&t->g, r->improved, g, r->rho + e, NULL) -
                        mfmc_vertical_elastic(&t->g, r->improved, g, r->rho - e, NULL)) /
                       (2 * e);
            MFMC_CHECK_CLOSE(r->id, "Cz = dFz/drho", cz, d, 1e-6);
        }
    }
    /* (6.12): at gamma = 0 and the nominal load the stiffness is Cz */
    {
        double rho = mfmc_vertical_deflection(&t->g, 1, 0.0, 1600.0 * 0.0 + 1e-9);
        double cz;
        mfmc_vertical_elastic(&t->g, 1, 0.0, rho, &cz);
        MFMC_CHECK_CLOSE("vertical 0.2", "Cz at rho -> 0 is (Fz0/R0) qfz1", cz,
                         1600.0 / 0.319 * 29.83929940636174, 1e-6);
    }
    mfmc_tyre_free(&t);
}

static void test_vertical_damping_liftoff(void **state)
{
    /* Fz is continuous at lift-off whatever the deflection rate, never negative */
    mfmc_tyre *t = make_tyre();
    (void)state;
    for (int improved = 0; improved <= 1; improved++) {
        for (double rate = -2.0; rate <= 2.0; rate += 0.5) {
            double f0 = mfmc_vertical_load(&t->g, improved, 0.3, 0.0, rate, NULL);
            double f1 = mfmc_vertical_load(&t->g, improved, 0.3, 1e-9, rate, NULL);
            assert_true(f0 == 0.0);
            assert_true(f1 >= 0.0 && f1 < 1e-3);
        }
        /* away from lift-off the damping adds Kz drho/dt (4.3) */
        MFMC_CHECK_CLOSE("vertical 3.1", "Kz drho/dt (4.3)",
                         mfmc_vertical_load(&t->g, improved, 0.0, 0.01, 0.1, NULL) -
                             mfmc_vertical_load(&t->g, improved, 0.0, 0.01, 0.0, NULL),
                         t->p.VERTICAL_DAMPING * 0.1, 1e-9);
    }
    mfmc_tyre_free(&t);
}

struct re_row {
    const char *id, *eq;
    double gamma_deg, rho, re_legacy, re_improved;
};

static void test_rolling_radius(void **state)
{
    static const struct re_row rows[] = {
        {"re 1.1", "4.7 / 6.15 at rho = 0", 0, 0.0, 0.319, 0.319},
        {"re 1.2", "4.7 / 6.15, gamma = 0: equal", 0, 0.01, 0.3146646805480047, 0.3146646805480047},
        {"re 1.3", "4.7 / 6.13-6.17", 40, 0.01, 0.3146646805480047, 0.3033868865266027},
    };
    mfmc_tyre *t = make_tyre();
    (void)state;
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const struct re_row *r = &rows[i];
        mfmc_contact c;
        double g = r->gamma_deg * DEG;
        mfmc_contact_free_height(&t->g, 1, g, &c);
        MFMC_CHECK_CLOSE(r->id, "legacy Re (4.7)",
                         mfmc_rolling_radius(&t->g, &t->p, 0, c.cos_gamma, r->rho, t->g.r0),
                         r->re_legacy, 1e-12);
        MFMC_CHECK_CLOSE(r->id, "improved Re (6.15)",
                         mfmc_rolling_radius(&t->g, &t->p, 1, c.cos_gamma, r->rho, c.reo),
                         r->re_improved, 1e-12);
    }
    mfmc_tyre_free(&t);
}

struct slip_row {
    const char *id, *eq;
    double vx, vy, omega, re;
    double kappa, alpha;
};

static void test_slip(void **state)
{
    static const struct slip_row rows[] = {
        {"slip 1.1", "A.8-A.11 free rolling", 20.0, 0.0, 20.0 / 0.3, 0.3, 0.0, 0.0},
        {"slip 1.2", "A.10 driving", 20.0, 0.0, 22.0 / 0.3, 0.3, 0.1, 0.0},
        {"slip 1.3", "A.10 braking", 20.0, 0.0, 18.0 / 0.3, 0.3, -0.1, 0.0},
        {"slip 1.4", "A.11 alpha = atan(Vy/|Vx|)", 20.0, 2.0, 20.0 / 0.3, 0.3, 0.0, 0.09966865249116204},
        {"slip 1.5", "A.10-A.11 reversing", -20.0, 2.0, -20.0 / 0.3, 0.3, 0.0, 0.09966865249116204},
        {"slip 1.6", "A.10 reversing, braking", -20.0, 0.0, -18.0 / 0.3, 0.3, -0.1, 0.0},
        /* Vx = 0: the regularisation with vlow = VXLOW = 1 m/s gives finite values */
        {"slip 2.1", "A.10 at Vx = 0", 0.0, 0.0, 1.0, 0.3, 0.0, 0.0},
        {"slip 2.2", "A.11 at Vx = 0", 0.0, 0.5, 0.0, 0.3, 0.0, 0.4636476090008061},
        {"slip 2.3", "A.10 below vlow", 0.5, 0.0, 0.0, 0.3, -0.25, 0.0},
    };
    (void)state;
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const struct slip_row *r = &rows[i];
        mfmc_slip s;
        mfmc_slip_steady(r->vx, r->vy, r->omega, r->re, 1.0, &s);
        MFMC_CHECK_CLOSE(r->id, "Vsx (A.8)", s.vsx, r->vx - r->omega * r->re, 1e-12);
        MFMC_CHECK_CLOSE(r->id, "kappa (A.10)", s.kappa, r->kappa, 1e-12);
        MFMC_CHECK_CLOSE(r->id, "alpha (A.11)", s.alpha, r->alpha, 1e-12);
    }
}

static void test_slip_continuity_vx0(void **state)
{
    /* kappa, alpha continuous through Vx = 0 at fixed spin and lateral velocity */
    double prev_k = 0.0, prev_a = 0.0;
    (void)state;
    for (int i = -2000; i <= 2000; i++) {
        mfmc_slip s;
        double vx = i * 1e-3;
        mfmc_slip_steady(vx, 0.3, 0.5, 0.3, 1.0, &s);
        assert_true(isfinite(s.kappa) && isfinite(s.alpha));
        if (i > -2000) {
            assert_true(fabs(s.kappa - prev_k) < 1e-2);
            assert_true(fabs(s.alpha - prev_a) < 1e-2);
        }
        prev_k = s.kappa;
        prev_a = s.alpha;
    }
}

static void test_slip_transient(void **state)
{
    /* (A.23-A.26): at the steady deflections u = -sk Vsx/|Vx|, v = -sa Vsy/|Vx| the
     * rates vanish and kappa', alpha' equal the steady slips of (A.10-A.11) */
    static const double cases[][4] = {{20.0, 1.0, 22.0 / 0.3, 0.3}, {-15.0, -0.7, -14.0 / 0.3, 0.3},
                                      {5.0, 0.2, 5.0 / 0.31, 0.31}};
    (void)state;
    for (size_t i = 0; i < 3; i++) {
        double vx = cases[i][0], vy = cases[i][1], om = cases[i][2], re = cases[i][3];
        double sk = 0.12, sa = 0.25;
        mfmc_slip st, tr;
        mfmc_slip_steady(vx, vy, om, re, 1.0, &st);
        mfmc_slip_transient(vx, vy, om, re, 1.0, -sk * st.vsx / fabs(vx),
                            -sa * st.vsy / fabs(vx), sk, sa, &tr);
        MFMC_CHECK_CLOSE_S("slip 3.1", "du/dt = 0 (A.23)", tr.du_dt, 0.0, 1e-12, 1.0);
        MFMC_CHECK_CLOSE_S("slip 3.2", "dv/dt = 0 (A.24)", tr.dv_dt, 0.0, 1e-12, 1.0);
        MFMC_CHECK_CLOSE("slip 3.3", "kappa' = kappa (A.25)", tr.kappa, st.kappa, 1e-12);
        MFMC_CHECK_CLOSE("slip 3.4", "alpha' = alpha (A.26)", tr.alpha, st.alpha, 1e-12);
    }
    /* from rest (u = v = 0) the rates are -Vsx, -Vsy */
    {
        mfmc_slip tr;
        mfmc_slip_transient(10.0, 0.5, 11.0 / 0.3, 0.3, 1.0, 0.0, 0.0, 0.1, 0.2, &tr);
        MFMC_CHECK_CLOSE("slip 3.5", "du/dt from rest (A.23)", tr.du_dt, 1.0, 1e-12);
        MFMC_CHECK_CLOSE("slip 3.6", "dv/dt from rest (A.24)", tr.dv_dt, -0.5, 1e-12);
    }
}

struct rr_row {
    const char *id, *eq;
    double gamma_deg, fz, fr, mrr;
};

static void test_rolling_resistance(void **state)
{
    static const struct rr_row rows[] = {
        {"rr 1.1", "6.27-6.28", 0, 1600, 0.013, -6.6352},
        {"rr 1.2", "6.27-6.28", 30, 800, 0.03054596337971441, -7.795329854503119},
        {"rr 1.3", "6.27-6.28", 50, 1500, 0.08506105836829325, -40.70171642922832},
        {"rr 1.4", "6.27-6.28 even in gamma", -50, 1500, 0.08506105836829325, -40.70171642922832},
        {"rr 1.5", "6.27 lift-off", 20, 0, 0.013 + 0.029 * 0.12184696791468343, 0.0},
    };
    mfmc_tyre *t = make_tyre();
    double fr;
    (void)state;
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        const struct rr_row *r = &rows[i];
        double m = mfmc_rr_improved(&t->p, r->fz, r->gamma_deg * DEG, &fr);
        MFMC_CHECK_CLOSE(r->id, "fr (6.28)", fr, r->fr, 1e-12);
        MFMC_CHECK_CLOSE(r->id, "Mrr (6.27)", m, r->mrr, 1e-12);
    }
    /* (A.22) legacy: My = -Fz Rl fr, fr = QSY1 */
    MFMC_CHECK_CLOSE("rr 2.1", "My legacy (A.22)", mfmc_rr_legacy(&t->p, 1310.3, 0.302, &fr),
                     -1310.3 * 0.302 * 0.013, 1e-12);
    MFMC_CHECK_CLOSE("rr 2.2", "fr legacy = QSY1", fr, 0.013, 0.0);
    mfmc_tyre_free(&t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_contact),
        cmocka_unit_test(test_contact_continuity),
        cmocka_unit_test(test_vertical),
        cmocka_unit_test(test_vertical_damping_liftoff),
        cmocka_unit_test(test_rolling_radius),
        cmocka_unit_test(test_slip),
        cmocka_unit_test(test_slip_continuity_vx0),
        cmocka_unit_test(test_slip_transient),
        cmocka_unit_test(test_rolling_resistance),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
