#include "tests/support/form.h"
#include "tests/support/check.h"

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <plyform/abaqus.h>

#include <stdio.h>

void form_test_read(const char *path, const char *text, pf_form_case *fc)
{
    char err[1024];
    int rc = text ? pf_form_case_read_string(text, path, fc, err, sizeof err)
                  : pf_form_case_read(path, fc, err, sizeof err);
    PF_ASSERT_OK(rc, err);
    for (int k = 0; k < fc->nmat; k++)
        fc->matl[k].vumat = vumat_;
}

void form_test_open(pf_form_case *fc, pf_form_membrane *mb, int nblock)
{
    char err[1024];
    int rc = pf_form_membrane_open(mb, &fc->mesh, fc->sec, fc->matl, fc->nmat, nblock, err,
                                   sizeof err);
    PF_ASSERT_OK(rc, err);
}

pf_form_job form_test_job(const pf_form_case *fc, pf_form_membrane *mb,
                          pf_form_frame_fn frame, pf_form_history_fn history, void *ctx)
{
    return (pf_form_job){mb, fc->bc, fc->nbc, fc->cl, fc->ncl, fc->tools, fc->ntools,
                         fc->step, frame, history, ctx};
}

void form_test_run(const pf_form_job *job)
{
    char err[1024];
    int rc = pf_form_explicit_run(job, err, sizeof err);
    PF_ASSERT_OK(rc, err);
}

void form_test_strip(text_buf *b, int ne, double len, double wid, const char *elset)
{
    text_put(b, "*NODE\n");
    for (int k = 0; k < 2 * (ne + 1); k++)
        text_put(b, " %d, %.17g, %.17g, 0.\n", k + 1, len * (k % (ne + 1)) / ne,
                 wid * (k / (ne + 1)) - 0.5 * wid);
    const char *blocks[2][2] = {{"M3D4R", "PLY"}, {"S4R", elset}};
    for (int m = 0; m < 2; m++) {
        text_put(b, "*ELEMENT, TYPE=%s, ELSET=%s\n", blocks[m][0], blocks[m][1]);
        for (int e = 1; e <= ne; e++)
            text_put(b, " %d, %d, %d, %d, %d\n", 1000 * m + e, e, e + 1, e + ne + 2, e + ne + 1);
    }
}

void form_test_open_shells(pf_form_case *fc, pf_form_membrane *mb, pf_form_shell *sh,
                           int nblock)
{
    char err[1024];
    for (int s = 0; s < fc->shell.nsec; s++)
        fc->shell.secs[s].vugens = vugens_;
    form_test_open(fc, mb, nblock);
    int rc = pf_form_shell_open(sh, &fc->mesh, &fc->shell, nblock, err, sizeof err);
    PF_ASSERT_OK(rc, err);
}

double form_test_rig_tip(const char *elset, double thickness, const double *props, int nprops,
                         int nstatev, const pf_cantilever_setup *s, double *xtip)
{
    pf_entries e;
    pf_entries_builtin(&e);
    pf_section_case sec = {0};
    snprintf(sec.elset, sizeof sec.elset, "%s", elset);
    sec.thickness = thickness, sec.nprops = nprops, sec.nstatev = nstatev;
    sec.props = (double *)props;
    pf_cantilever_result r;
    char err[512];
    int rc = pf_cantilever_run(&sec, &e, s, &r, err, sizeof err);
    PF_ASSERT_OK(rc, err);
    double w = r.w_tip;
    if (xtip)
        *xtip = r.x_tip;
    pf_cantilever_result_free(&r);
    return w;
}
