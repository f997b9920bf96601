/*
 * fit_mf_demo.c -- the Magic Formula step of `mfmc demo` (fit_mf.h mf_demo_step): the car
 * tyre of MFeval's MF 6.1 example as the "true" tyre, its force-and-moment sweeps
 * synthesised with noise and load fluctuation (synth_mf.h), fitted from the generic
 * Pacejka-book file with the example's scales (FNOMIN, R0, pressure, speed), and the
 * result compared with the noise and with the true tyre.
 */
#define _POSIX_C_SOURCE 200809L /* mkdir */
#include "fit_mf.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "measure/synth_mf.h"
#include "mfmc/tir.h"

static int read_params(const char *path, mfmc_params *p)
{
    mfmc_tir_report rep;
    memset(&rep, 0, sizeof rep);
    if (mfmc_tir_read(path, p, &rep) != MFMC_OK) {
        fprintf(stderr, "mfmc demo: %s\n", rep.message);
        return -1;
    }
    return 0;
}

int mf_demo_step(const char *truth_tir, const char *generic_tir, const char *outdir)
{
    synth_mf_config c;
    mf_data_options dopt;
    mf_fit_options fopt;
    mf_data d;
    mf_fit_result *res = NULL;
    mfmc_params start;
    char dir[1024], data[1100], out[1100], rep[1100], err[512];
    const char *paths[1] = {data};
    double sd[MF_NOUT], *truth[MF_NOUT] = {0};
    int rc = 1;
    memset(&c, 0, sizeof c);
    memset(&d, 0, sizeof d);
    if (read_params(truth_tir, &c.truth) != 0 || read_params(generic_tir, &start) != 0)
        return 1;
    snprintf(dir, sizeof dir, "%s/mf", outdir);
    if (mkdir(dir, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "mfmc demo: %s: cannot create the directory\n", dir);
        return 1;
    }
    snprintf(data, sizeof data, "%s/mf_sweeps.csv", dir);
    snprintf(out, sizeof out, "%s/fitted_mf61.tir", dir);
    snprintf(rep, sizeof rep, "%s/report.md", dir);
    c.seed = 1;
    c.noise = 1.0;
    c.fz_fluct = 0.02;
    c.points = 150;
    if (synth_mf_write(&c, data, truth_tir, err, sizeof err) != 0) {
        fprintf(stderr, "mfmc demo: %s\n", err);
        return 1;
    }
    sd[0] = sd[1] = c.truth.FNOMIN / 400.0;
    sd[2] = sd[3] = sd[0] * 0.0125;
    sd[4] = sd[2] / 4.0;
    /* the generic file with the tyre's scales, as an engineer starts MF-Tool */
    start.FITTYP = c.truth.FITTYP;
    start.FNOMIN = c.truth.FNOMIN;
    start.UNLOADED_RADIUS = c.truth.UNLOADED_RADIUS;
    start.NOMPRES = c.truth.NOMPRES;
    start.INFLPRES = c.truth.INFLPRES;
    start.LONGVL = c.truth.LONGVL;
    memset(&dopt, 0, sizeof dopt);
    memset(&fopt, 0, sizeof fopt);
    fopt.estimate = 1;
    fopt.ranges_to_data = 1;
    /* every stage; Mx (the example's is a near-cancellation of large QSX2, QSX4 and QSX7
     * terms) through the mx stage's separable solve */
    fopt.stages = NULL;
    printf("true tyre %s (MF 6.1), start %s with its FNOMIN, R0, pressure, speed;\n"
           "%s: %d sweeps' programme, noise sd Fx, Fy %.4g N, Mz %.4g N m, My %.4g N m,\n"
           "load fluctuation 2 %%\n\n", truth_tir, generic_tir, data, 25, sd[0], sd[2], sd[4]);
    if (mf_data_read(paths, 1, &dopt, &start, "demo", &d, err, sizeof err) != 0 ||
        !(res = calloc(1, sizeof *res))) {
        fprintf(stderr, "mfmc demo: %s\n", res ? err : "out of memory");
        goto done;
    }
    if (mf_fit_run(&d, &start, &fopt, "demo", res, err, sizeof err) != 0 ||
        mf_write_report(rep, &d, res, generic_tir, err, sizeof err) != 0 ||
        mf_write_tir(generic_tir, out, &res->fitted, &d, 111, err, sizeof err) != 0) {
        fprintf(stderr, "mfmc demo: %s\n", err);
        goto done;
    }
    for (int k = 0; k < MF_NOUT; k++)
        if (!(truth[k] = malloc(d.n * sizeof(double)))) {
            fprintf(stderr, "mfmc demo: out of memory\n");
            goto done;
        }
    {
        mfmc_params tr = c.truth;
        mf_copy_ranges(&tr, &res->fitted);
        if (mf_eval_points(&tr, &d, 111, truth, err, sizeof err) != 0) {
            fprintf(stderr, "mfmc demo: %s\n", err);
            goto done;
        }
    }
    printf("\n  %-3s %8s %12s %12s %10s %16s\n", "", "points", "RMS", "noise sd", "RMS/sd",
           "fitted-true/sd");
    for (int k = 0; k < MF_NOUT; k++) {
        double s2 = 0.0;
        if (!res->nrms[k])
            continue;
        for (size_t i = 0; i < d.n; i++)
            s2 += (res->model[k][i] - truth[k][i]) * (res->model[k][i] - truth[k][i]);
        printf("  %-3s %8zu %12.5g %12.5g %10.3f %16.3f\n", mf_var_name(MF_V_FIRST_OUT + k),
               res->nrms[k], res->rms[k], sd[k], res->rms[k] / sd[k],
               sqrt(s2 / (double)d.n) / sd[k]);
    }
    printf("\n  coefficient checks: %s\n  fit %.2f s; fitted file %s (read back and checked), "
           "report %s\n", res->checks[0] ? res->checks : "all pass", res->seconds, out, rep);
    rc = 0;
done:
    for (int k = 0; k < MF_NOUT; k++)
        free(truth[k]);
    if (res)
        mf_fit_result_free(res);
    free(res);
    mf_data_free(&d);
    return rc;
}
