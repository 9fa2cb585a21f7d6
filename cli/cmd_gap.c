/* plyform gap PLAN.inp [--json OUT.json] [--out DIR] [--lib PATH] [--quiet]: the
 * diagnosis of a plan (calib/gap.h); plyform gap --selftest: the tool on twins
 * with known answers (calib/selftest/). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "calib/gap.h"
#include "cli/cmds.h"
#include "cli/errors.h"
#include "driver/io/plot.h"
#include "driver/io/wrote.h"

/* A whole number >= min for flag; 0, or -1 with a message naming it. */
static int count_arg(const char *flag, const char *s, int min, int *out)
{
    char *end;
    long v = strtol(s, &end, 10);
    if (end == s || *end || v < min || v > 1000000) {
        fprintf(stderr, "plyform gap: %s '%s': expected a whole number >= %d\n", flag, s, min);
        return -1;
    }
    *out = (int)v;
    return 0;
}

/* The --selftest options into so; 0, or -1 with the message printed. */
static int selftest_opts(const pf_cli_args *a, pf_gap_selftest_opts *so, int bending)
{
    const char *twins = pf_cli_value(a, "--twins"), *refit = pf_cli_value(a, "--refit"),
               *v = pf_cli_value(a, "--interval"), *fixtures = pf_cli_value(a, "--fixtures"),
               *proc = pf_cli_value(a, "--procedure");
    int r = -1;
    *so = (pf_gap_selftest_opts){10, pf_cli_value(a, "--pool-noise") != NULL, 0, -1, 20,
                                 fixtures ? fixtures : "fixtures", pf_cli_value(a, "--json"),
                                 NULL, pf_cli_value(a, "--only"), pf_cli_value(a, "--sizes")};
    if (v) {
        so->interval = strcasecmp(v, "T") == 0 ? 1 : strcasecmp(v, "PERCENTILE") == 0 ? 0 : -2;
        if (so->interval == -2) {
            fprintf(stderr, "plyform: --interval '%s': expected percentile or t\n", v);
            return -1;
        }
    }
    if ((refit && count_arg("--refit", refit, 0, &r)) ||
        (twins && count_arg("--twins", twins, 1, &so->ntwins)) ||
        (proc && count_arg("--procedure", proc, 0, &so->procedure)))
        return -1;
    /* bending twins refit by default: their intervals then hold (docs/gap.md) */
    so->refit = r >= 0 ? r : bending ? 40 : 0;
    return 0;
}

/* The outputs of a run, said at its end: the JSON and the folder's files. */
static void say_wrote(const char *json, const char *dir, int neffects)
{
    char files[1400] = "";
    if (dir)
        snprintf(files, sizeof files, "%s/ (where.csv, effects.csv, regimes.csv, heldout.csv%s%s)",
                 dir, pf_plot_available() ? ", where.png, heldout.png, summary.png" : "",
                 pf_plot_available() && neffects ? ", effects.png" : "");
    const char *wrote[2] = {json, files};
    pf_wrote_say("plyform gap", wrote, 2);
}

static int gap_run(const pf_cli_args *a)
{
    const char *plan_path = a->arg[0], *json = pf_cli_value(a, "--json"),
               *dir = pf_cli_value(a, "--out"), *menu = pf_cli_value(a, "--menu");
    int selftest = pf_cli_value(a, "--selftest") != NULL;
    menu = menu ? menu : "bending";
    int bending = strcmp(menu, "bending") == 0, woven = strcmp(menu, "woven") == 0;
    pf_gap_selftest_opts so;
    if (selftest_opts(a, &so, bending) || pf_cli_check_output("--json", json, 0) ||
        pf_cli_check_output("--sizes", so.sizes, 0) ||
        pf_cli_check_output("--out", dir, 1))   /* said before the run, not after its minutes */
        return 2;
    if (!plan_path && !selftest)
        return pf_cli_fail(a->cmd, "missing PLAN.inp (or --selftest)");
    if (plan_path && selftest)   /* "--selftest readings" meant --menu: say so, run nothing */
        return pf_cli_fail(a->cmd, "--selftest takes no PLAN.inp (the twins are its plans; "
                                   "pick them with --menu)");
    char err[2048] = "";
    pf_entries e;
    pf_gap_plan plan;
    pf_gap_output out = {.json = json, .dir = dir, .quiet = pf_cli_value(a, "--quiet") != NULL};
    int rc = 2;
    if (!pf_entries_open(&e, pf_cli_value(a, "--lib"), err, sizeof err))
        return pf_cli_error(err);
    pf_progress twins;
    pf_progress_begin(&twins, "plyform gap self-test", "twins", 0, out.quiet);
    so.progress = &twins;
    if (selftest && woven && so.refit)
        snprintf(err, sizeof err, "--refit %d: the woven twins have no refit option", so.refit);
    else if (selftest && woven)
        rc = pf_gap_selftest_woven(&e, &so, err, sizeof err) == 0 ? 0 : 2;
    else if (selftest && bending)
        rc = pf_gap_selftest(&e, &so, err, sizeof err) == 0 ? 0 : 2;
    else if (selftest && strcmp(menu, "interface") == 0)
        rc = pf_gap_selftest_interface(&e, &so, err, sizeof err) == 0 ? 0 : 2;
    else if (selftest && strcmp(menu, "startup") == 0)
        rc = pf_gap_selftest_startup(&e, &so, err, sizeof err) == 0 ? 0 : 2;
    else if (selftest && strcmp(menu, "readings") == 0)
        rc = pf_gap_selftest_readings(&e, &so, err, sizeof err) == 0 ? 0 : 2;
    else if (selftest)
        snprintf(err, sizeof err, "--menu %s: expected bending, woven, interface, startup or "
                 "readings", menu);
    else if (pf_gap_plan_read(plan_path, &plan, err, sizeof err) == 0 &&
             pf_gap_run(&plan, &e, &out, err, sizeof err) == 0)
        rc = 0;
    pf_progress_end(&twins);   /* a self-test that failed half-way */
    if (rc == 0 && !out.quiet)
        say_wrote(json, selftest ? NULL : dir, selftest ? 0 : plan.neffects);
    if (rc)
        pf_cli_error(err);
    pf_entries_close(&e);
    return rc;
}

const pf_cli_cmd pf_cli_gap = {
    "gap", "where and why the model and the lab disagree, judged on held-out curves: a report "
           "on standard output (docs/gap.md)",
    (const pf_cli_arg[]){{"PLAN.inp", "the plan: the base case, the lab curves and the menu "
                                      "of effects to try (docs/gap.md); not with --selftest",
                          1},
                         {0}},
    (const pf_cli_opt[]){
        {"--json", NULL, "OUT.json", "the diagnosis (or the self-test's scores) as JSON"},
        {"--out", NULL, "DIR", "tables and plots of the diagnosis in DIR (created if need be)"},
        PF_CLI_LIB("entry points"),
        {"--quiet", "-q", NULL, "no progress lines on stderr"},
        {"--selftest", NULL, NULL, "instead of a plan: twins whose hidden effect is known, "
                                   "scored on recovery, false positives and interval coverage"},
        {"--menu", NULL, "bending|woven|interface|startup|readings",
         "with --selftest: which twins (default bending)"},
        {"--twins", NULL, "N", "with --selftest: twins per scenario (default 10)"},
        {"--pool-noise", NULL, NULL, "with --selftest: the twins' plans pool the errors in "
                                     "noise units (POOL=NOISE)"},
        {"--refit", NULL, "N", "with --selftest: the twins' *BOOTSTRAP, REFIT=N (default 40 "
                               "for bending, else 0: the curve bootstrap; not for woven)"},
        {"--procedure", NULL, "N", "with --selftest (bending): new data sets per hidden twin "
                                   "for the procedure's shrink (default 20; 0: not computed)"},
        {"--interval", NULL, "percentile|t", "with --selftest: the twins' shrink interval, "
                                             "percentile or bootstrap-t (default: the menu's)"},
        {"--fixtures", NULL, "DIR", "with --selftest: the folder of cases/gap_woven_*.inp "
                                    "(default fixtures)"},
        {"--only", NULL, "SCENARIO", "with --selftest (interface, woven, readings, startup): "
                                     "that scenario's twins alone (viscous, stribeck, "
                                     "friction, zero, drift, inertia, ...)"},
        {"--sizes", NULL, "OUT.csv", "with --selftest (interface, woven): every hidden twin's "
                                     "size, its size in the report, verdict and whether it "
                                     "tops the ladder (the detectable sizes, docs/gap.md)"},
        {0}},
    (const char *const[]){
        "with --out DIR: DIR/where.csv (the base per condition and phase), DIR/effects.csv "
        "(each effect's held-out shrink, its interval and verdict), DIR/regimes.csv (each "
        "effect per regime), DIR/heldout.csv (every held-out point with the base's and the "
        "top of the ladder's prediction)",
        "with --out DIR and gnuplot installed: DIR/where.png (RMSE over noise per regime), "
        "DIR/effects.png (the shrinks with their intervals), DIR/heldout.png (data against "
        "base and top), DIR/summary.png (the held-out gap per regime before and after the "
        "accepted effects, over the noise band)", NULL},
    {0}, gap_run};
