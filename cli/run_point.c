#include "cli/run_point.h"

#include "driver/io/csvrun.h"
#include "driver/hosts/explicit_host.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Output columns: pf_xhost_columns (driver/hosts/explicit_host.h), SDVn the
 * state variables. */
#define NFIXED PF_XHOST_NCOLUMNS

/* Internal symmetric order 11, 22, 33, 12, 23, 31 -> output 11, 22, 33, 12, 13, 23. */
static const int out_order[6] = {0, 1, 2, 3, 5, 4};

typedef struct {
    pf_csv *csv;
    const pf_point_case *pc;
    double *row;
    const pf_xhost_config *c;
} writer;

static int write_point(writer *w, double time, int k, const pf_xhost_point *p)
{
    double *r = w->row;
    int c = 0;
    r[c++] = time;
    if (w->pc->out_point == 0)
        r[c++] = k + 1;
    for (int i = 0; i < 9; i++)
        r[c++] = p->F[i];
    for (int i = 0; i < 6; i++)
        r[c++] = (i < 3 ? 1.0 : 2.0) * p->le[out_order[i]];
    for (int i = 0; i < 6; i++)
        r[c++] = p->s[out_order[i]];
    for (int i = 0; i < 6; i++)
        r[c++] = p->s_gn[out_order[i]];
    r[c++] = p->e_intern;
    r[c++] = p->e_inelas;
    for (int i = 0; i < w->pc->mat.nstatev; i++)
        r[c++] = p->state[i];
    return pf_csv_row(w->csv, c, r);
}

static int on_output(void *ctx, int inc, double time, int npoints, const pf_xhost_point *pts)
{
    writer *w = ctx;
    if (inc % w->pc->frequency != 0 && inc != w->pc->nincrements)
        return 0;
    if (w->pc->out_point > 0)
        return write_point(w, time, w->pc->out_point - 1, &pts[w->pc->out_point - 1]);
    for (int k = 0; k < npoints; k++)
        if (write_point(w, time, k, &pts[k]))
            return -1;
    return 0;
}

static int write_header(void *ctx, pf_csv *csv, char *err, size_t errlen)
{
    writer *w = ctx;
    w->csv = csv;
    return pf_csv_header_sdv(csv, pf_xhost_columns, NFIXED, w->pc->out_point == 0,
                             w->pc->mat.nstatev, "point", err, errlen);
}

static int run(void *ctx, pf_csv *csv, char *err, size_t errlen)
{
    (void)csv;
    writer *w = ctx;
    return pf_xhost_run(w->c, on_output, w, err, errlen);
}

static void make_paths(const pf_point_case *pc, pf_path *paths)
{
    for (int k = 0; k < pc->npoints; k++) {
        paths[k] = pc->path;
        paths[k].scale = 1.0 + pc->spread * k;
    }
}

int pf_point_run(const pf_point_case *pc, pf_vumat_fn vumat, const char *out_path,
                 char *err, size_t errlen)
{
    pf_path *paths = calloc((size_t)pc->npoints, sizeof *paths);
    writer w = {NULL, pc, calloc(NFIXED + 1 + (size_t)pc->mat.nstatev, sizeof(double)),
                NULL};
    if (!paths || !w.row) {
        snprintf(err, errlen, "point: out of memory for the paths of %d points and a row of %d "
                 "SDVs (%zu bytes)", pc->npoints, pc->mat.nstatev,
                 (size_t)pc->npoints * sizeof *paths +
                 (NFIXED + 1 + (size_t)pc->mat.nstatev) * sizeof(double));
        free(paths), free(w.row);
        return -1;
    }
    make_paths(pc, paths);
    pf_xhost_config c = {
        .vumat = vumat, .material = pc->mat.name, .props = pc->mat.props,
        .nprops = pc->mat.nprops, .nstatev = pc->mat.nstatev, .density = pc->mat.density,
        .char_length = pc->char_length, .plane_stress = pc->plane_stress,
        .plane_strain = pc->plane_strain,
        .npoints = pc->npoints, .paths = paths, .nblock = pc->nblock,
        .nthreads = pc->nthreads, .step_time = pc->step_time, .nincrements = pc->nincrements,
        .out_every = pc->frequency,
    };
    w.c = &c;
    int rc = pf_csv_run(out_path, write_header, run, &w, err, errlen);
    free(paths);
    free(w.row);
    return rc;
}
