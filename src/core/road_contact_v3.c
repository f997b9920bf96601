/*
 * road_contact_v3.c -- the 3D contact routine (road_contact.c: its find_contact, with the
 * Newton iteration and the search for a second contact) built once more for x86-64-v3
 * (AVX2), used where the tyre's processor has it (road_contact.c find_contact_any).
 *
 * Why: the iteration is a long chain of scalar double operations whose baseline (SSE2)
 * code spends many instructions on register copies; the three-operand VEX forms of
 * x86-64-v3 need none of them.  The source is compiled again here as static functions
 * under the x86-64-v3 target, as mc_scalar_v3.c does for the motorcycle form:
 * floating-point contraction is off (src/CMakeLists.txt), so FMA is never formed and every
 * operation rounds as in the baseline build -- the same contact bit for bit
 * (tests/test_core_road_v3.c).  The road's own evaluation (src/road) stays the baseline's.
 */
#include <math.h>
#include <string.h>

#include "mfmc/road.h"
#include "road_contact.h"

/* (Not when the build itself targets AVX2 or more: see mf6_scalar_v3.c.) */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__AVX2__)

#pragma GCC target("arch=x86-64-v3")

#define MFMC_ROAD_CONTACT_V3 1
#include "road_contact.c"

int mfmc_road_contact_v3_available(int cpu_level) { return cpu_level >= 3; }

#else /* other compilers and targets: the baseline build only */

int mfmc_road_contact_v3_available(int cpu_level)
{
    (void)cpu_level;
    return 0;
}

int mfmc_road_find_contact_v3(mfmc_tyre *t, const mfmc_road *road, const mfmc_options *opt,
                              const mfmc_setup *s, const mfmc_road_wheel_input *in, double el,
                              const char *name, mfmc_road_contact *c)
{
    /* never chosen (mfmc_road_contact_v3_available() is 0) */
    (void)road;
    (void)s;
    (void)in;
    (void)el;
    (void)c;
    return mfmc_fail(t, opt, MFMC_EUNSUPPORTED, "%s: no x86-64-v3 build here", name);
}

#endif
