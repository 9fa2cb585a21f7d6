/* plyform fit CASE.inp [--json OUT.json] [-o OUT.csv] [--lib PATH] [--quiet]:
 * the free props of a law from lab curves, through a rig (docs/fit.md). */
#include <stdio.h>
#include <string.h>

#include "calib/fitcase.h"
#include "calib/fitdesign.h"
#include "cli/cmds.h"
#include "cli/errors.h"
#include "driver/hosts/userlib.h"
#include "driver/io/plot.h"
#include "driver/io/wrote.h"

static void summary(const pf_fit_case *fc, const pf_fit_outcome *o)
{
    printf("%s fit of %s (%s, %d start%s): objective %.6e, RSSN %.6e, %ld rig runs%s\n",
           fc->opt.method == PF_FIT_NELDER_MEAD ? "Nelder-Mead" : "Levenberg-Marquardt",
           fc->mat.name, pf_measure_name(fc->measure), fc->opt.starts,
           fc->opt.starts > 1 ? "s" : "", o->fit.f, o->rssn, o->evaluations,
           o->fit.converged ? "" : " (NOT converged)");
    for (int i = 0; i < fc->nfree; i++) {
        printf("  %-10s = %14.8g", fc->names[i], o->fit.p[i]);
        if (o->fit.have_covariance)
            printf("  +- %.3g", o->fit.stderr_[i]);
        printf("\n");
    }
    for (int k = 0; k < fc->curves.ncurves; k++)
        printf("  RSSN %-20s %.4e (%d points)\n", fc->curves.c[k].id, o->rssn_curve[k],
               fc->curves.c[k].n);
}

static int fit_run(const pf_cli_args *a)
{
    const char *case_path = a->arg[0], *json = pf_cli_value(a, "--json"),
               *csv = pf_cli_value(a, "--output"), *lib = pf_cli_value(a, "--lib");
    int quiet = pf_cli_value(a, "--quiet") != NULL, design = pf_cli_value(a, "--design") != NULL;
    if (pf_cli_check_output("--json", json, 0) || pf_cli_check_output("-o", csv, 0))
        return 2;
    char err[2048] = "";
    pf_entries e;
    if (!pf_entries_open(&e, lib, err, sizeof err))
        return pf_cli_error(err);
    pf_fit_case fc;
    pf_fit_outcome o = {0};
    int rc = 2;
    /* The summary goes out before the files are published, so that a standard
     * output that cannot take it fails them too; after them when one of them
     * is standard output, which it follows. */
    int to_stdout = (json && strcmp(json, "-") == 0) || (csv && strcmp(csv, "-") == 0);
    if (pf_fit_case_read(case_path, &e, &fc, err, sizeof err) == 0) {
        fc.threads = 2;   /* the starts on both cores: the same result (calib/fit.h) */
        int ran = pf_fit_case_run(&fc, quiet, &o, err, sizeof err) == 0;
        pf_fit_design d;
        if (ran && design) {
            ran = pf_fit_design_run(&fc, &o, &d, err, sizeof err) == 0;
            o.design = &d;
        }
        if (ran && !to_stdout) {
            summary(&fc, &o);
            if (design)
                pf_fit_design_print(&fc, &d);
        }
        if (ran && pf_fit_write(&fc, &o, case_path, json, csv, err, sizeof err) == 0) {
            if (to_stdout)
                summary(&fc, &o);
            if (design && to_stdout)
                pf_fit_design_print(&fc, &d);
            char png[4096];
            const char *wrote[3] = {json, csv, pf_plot_available()
                                                   ? pf_plot_beside(png, sizeof png, csv) : NULL};
            if (!quiet)
                pf_wrote_say("plyform fit", wrote, 3);
            rc = 0;
        }
        pf_fit_outcome_free(&fc, &o);
        pf_fit_case_free(&fc);
    }
    if (rc)
        pf_cli_error(err);
    pf_entries_close(&e);
    return rc;
}

const pf_cli_cmd pf_cli_fit = {
    "fit", "identify the free props of a law from lab curves through a rig; the fitted props, "
           "their standard errors and the RSSN per curve on standard output (docs/fit.md)",
    (const pf_cli_arg[]){{"CASE.inp", "the fit case: the law and its start props, *RIG, *FIT "
                                      "(lab data, measure, optimizer), *FREE (docs/fit.md)", 0},
                         {0}},
    (const pf_cli_opt[]){
        {"--json", NULL, "OUT.json", "the fit as JSON: props, standard errors, correlation, "
                                     "RSSN by condition and curve, and the law's block "
                                     "to paste into an Abaqus input"},
        {"--output", "-o", "OUT.csv", "the CSV curve, condition, x, data, model of the points "
                                      "in the window (none without -o)"},
        PF_CLI_LIB("entry points"),
        {"--quiet", "-q", NULL, "no progress line on stderr"},
        {"--design", NULL, NULL, "after the fit, what to test next: the Fisher information "
                                 "of the data's design (relative standard errors, the "
                                 "combinations it does not fix) and of each candidate test "
                                 "of *DESIGN (or the defaults), ranked (docs/fit.md)"},
        {0}},
    (const char *const[]){"with -o OUT.csv: OUT.png next to it (gnuplot installed), each "
                          "curve's measured points and its fitted model", NULL},
    {0}, fit_run};
