/*
 * road_contact.h -- the contact routine's builds (road_contact.c and its x86-64-v3 copy,
 * road_contact_v3.c).  Core-internal.
 */
#ifndef MFMC_ROAD_CONTACT_H
#define MFMC_ROAD_CONTACT_H

#include "mfmc/road.h"
#include "stages.h"

/* 1 when road_contact_v3.c holds the x86-64-v3 build and a processor of cpu_level
 * (mfmc_cpu_level) runs it. */
int mfmc_road_contact_v3_available(int cpu_level);

/* The contact of a checked input (finite, spin axis of length el, the setup s resolved)
 * by the x86-64-v3 build: the baseline's contact bit for bit.  Only where
 * mfmc_road_contact_v3_available() says so. */
int mfmc_road_find_contact_v3(mfmc_tyre *t, const mfmc_road *road, const mfmc_options *opt,
                              const mfmc_setup *s, const mfmc_road_wheel_input *in, double el,
                              const char *name, mfmc_road_contact *c);

/* For tests (rows corev3 1.x): mfmc_road_contact_find by the baseline build (v3 0) or by
 * the x86-64-v3 one (v3 1, where available): the same returns. */
int mfmc_road_contact_build(mfmc_tyre *t, const mfmc_road *road, const mfmc_options *opt,
                            const mfmc_road_wheel_input *in, int v3, mfmc_road_contact *c);

#endif /* MFMC_ROAD_CONTACT_H */
