/* plyform form CASE.inp [-o DIR] [--lib PATH] [--threads N] [--nblock N]:
 * an explicit forming job (docs/forming.md), its frames as a VTK
 * series, its history as a CSV, and (with gnuplot) two pictures: the last
 * frame's shear-angle map and the moving tools' force vs stroke.
 *
 * The frames are written as they come (ParaView can follow a long job), so
 * a failure cannot simply leave nothing.  What a failed run leaves is
 * either a complete set or nothing: when the solver stopped the run after
 * frames were written (a law's error, an instability), the frames up to
 * the last good one, the history rows so far and the pictures are kept,
 * and the message says so; when an output could not be written or
 * allocated, or no frame was written, every file the run wrote and the
 * folder it made are removed. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cli/cmds.h"
#include "cli/run_form_shell.h"
#include "driver/cases/form_case.h"
#include "driver/hosts/form_shell_alone.h"
#include "driver/hosts/userlib.h"
#include "driver/io/csv_write.h"
#include "driver/io/plot.h"
#include "driver/io/plot_form.h"
#include "driver/io/vtk.h"

#define FORCE_MAX 8

/* Force vs stroke of the tools' prescribed, moving directions: one curve
 * per such history monitor, a row per history row. */
typedef struct {
    int n, mon[FORCE_MAX];
    double *u[FORCE_MAX], *f[FORCE_MAX];
    int rows, cap;
} force_log;

typedef struct {
    const pf_form_case *fc;
    const pf_form_membrane *mb;
    const pf_form_plies *pl;    /* contact between plies, NULL: none */
    pf_form_shell_out *so;      /* the shells' outputs, NULL: no shells */
    const pf_form_shell *alone; /* shells alone: the cells are the shells' (NULL: none) */
    char stem[1024];        /* DIR/NAME */
    char dir[1024];         /* DIR */
    int made_dir;           /* DIR was made by this run */
    const char *name;       /* NAME, for the .pvd's relative file names */
    pf_vtk_series pvd;
    pf_csv *hist;
    double *node_u, *cpress, *cell;  /* scratch, sized once */
    double *last_x, last_t;          /* the last frame's positions and time */
    int frames;                      /* written so far */
    int pending;                     /* the frame being written (-1: none) */
    int pvd_written, pictures, shells;   /* what was written, for remove_outputs */
    char out_err[1200];              /* an output failed: why (its file named) */
    force_log fl;
    int quiet;
    struct timespec t0;
} form_out;

static double seconds_since(const struct timespec *t0)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)(t.tv_sec - t0->tv_sec) + 1e-9 * (double)(t.tv_nsec - t0->tv_nsec);
}

/* Cell data: S (6), LE (6), shear angle (deg), thickness, the element's
 * hourglass energy (ELASE, its share of ALLAE), then the SDVs. */
static int frame_out(void *ctx, const pf_form_run *r, int frame)
{
    form_out *o = ctx;
    const pf_form_mesh *m = &o->fc->mesh;
    const pf_form_membrane *mb = o->mb;
    const double *x = pf_form_run_x(r);
    int ne = m->nelem, nn = m->nnode, nsv = mb->nsv, w = 15 + nsv;
    for (int k = 0; k < 3 * nn; k++)
        o->node_u[k] = x[k] - m->X[k];
    for (int k = 0; k < nn; k++) {
        o->cpress[k] = 0.0;
        for (int t = 0; t < o->fc->ntools; t++)
            o->cpress[k] += pf_form_contact_cpress(pf_form_run_contact(r, t), k);
    }
    if (o->pl)
        pf_form_plies_add_cpress(o->pl, o->cpress);
    for (int e = 0; e < ne; e++) {
        double *c = o->cell + (size_t)e * w;
        if (o->alone)
            pf_form_shell_cell(o->alone, e, c, c + 6, c + 12, c + 13);
        else
            pf_form_membrane_output(mb, e, c, c + 6, c + 12, c + 13);
        c[12] *= 180.0 / M_PI;
        c[14] = pf_form_membrane_hg_energy(mb, e);
        for (int j = 0; j < nsv; j++)
            c[15 + j] = mb->sv[(size_t)e * nsv + j];
    }
    pf_vtk_array pd[] = {{"U", 3, o->node_u, 3}, {"CPRESS", 1, o->cpress, 1}};
    pf_vtk_array cd[5 + 64];
    char names[64][16];
    cd[0] = (pf_vtk_array){"S", 6, o->cell, w};
    cd[1] = (pf_vtk_array){"LE", 6, o->cell + 6, w};
    cd[2] = (pf_vtk_array){"SHEAR_ANGLE", 1, o->cell + 12, w};
    cd[3] = (pf_vtk_array){"STH", 1, o->cell + 13, w};
    cd[4] = (pf_vtk_array){"ELASE", 1, o->cell + 14, w};
    int ncd = 5;
    for (int j = 0; j < nsv && j < 64; j++) {
        snprintf(names[j], sizeof names[j], "SDV%d", j + 1);
        cd[ncd++] = (pf_vtk_array){names[j], 1, o->cell + 15 + j, w};
    }
    pf_vtk_grid g = {nn, x, ne, m->conn, 2, ncd, pd, cd};
    memcpy(o->last_x, x, 3 * (size_t)nn * sizeof(double));
    o->last_t = pf_form_run_energy(r)->time;
    o->frames++;
    char path[1100], file[300], err[1200];
    snprintf(path, sizeof path, "%s_%04d.vtu", o->stem, frame);
    snprintf(file, sizeof file, "%s_%04d.vtu", o->name, frame);
    if (pf_vtk_write_vtu(path, &g, err, sizeof err) ||
        pf_vtk_series_add(&o->pvd, pf_form_run_energy(r)->time, file, err, sizeof err) ||
        (o->so && pf_form_shell_out_frame(o->so, r, o->node_u, o->stem, o->name, frame, err,
                                          sizeof err))) {
        snprintf(o->out_err, sizeof o->out_err, "%s", err);
        o->pending = frame;
        return -1;
    }
    o->pvd_written = 1;
    if (!o->quiet && frame > 0) {
        const pf_form_energy *en = pf_form_run_energy(r);
        double el = seconds_since(&o->t0), T = o->fc->step.time;
        fprintf(stderr, "form: frame %d, t = %.4g of %.4g, increment %ld (dt %.3g), %.1f s, "
                "about %.0f s left\n", frame, en->time, T, en->inc, en->dt, el,
                el * (T - en->time) / en->time);
    }
    return 0;
}

#define PAIRS_MAX 16
#define PLIES_MAX 16
#define TOOLS_MAX 64
#define HIST_MAX (11 + 3 * 32 + 4 * PAIRS_MAX + PF_FORM_SHELL_HIST * PLIES_MAX + TOOLS_MAX + 1)

/* The energies, then per monitor U and RF (and CF, the blank's force, for a
 * tool), at most 32 monitors; then per ply contact pair (at most 16) CFN,
 * the normal force of the master on the slave ply, and CFS1..3, the
 * tangential one (global components), named by the slave surface; then
 * per shell ply (at most 16) its curvature columns (cli/run_form_shell.h);
 * then ALLFD per tool (at most 64) and of the contact between plies, which
 * add up to ALLFD (the same sum in the same order, form_explicit.c). */
static int history_header(form_out *o)
{
    static const char *const base[] = {"time", "increment", "dt", "ALLKE", "ALLSE", "ALLAE",
                                       "ALLIE", "ALLVD", "ALLFD", "ALLWK", "ETOTAL"};
    static const char *const what[] = {"U", "RF", "CF"};
    const char *names[HIST_MAX];
    char buf[HIST_MAX][PF_FORM_NAME_MAX + 16];
    int n = 11;
    memcpy(names, base, sizeof base);
    for (int k = 0; k < o->fc->nmon && k < 32; k++) {
        const pf_form_monitor *mo = &o->fc->mon[k];
        for (int w = 0; w < (mo->tool >= 0 ? 3 : 2); w++, n++) {
            snprintf(buf[n], sizeof buf[0], "%s%d_%s", what[w], mo->dof + 1, mo->name);
            names[n] = buf[n];
        }
    }
    static const char *const cf[] = {"CFN", "CFS1", "CFS2", "CFS3"};
    for (int q = 0; q < o->fc->npairs && q < PAIRS_MAX; q++)
        for (int w = 0; w < 4; w++, n++) {
            snprintf(buf[n], sizeof buf[0], "%s_%s", cf[w], o->fc->pairs[q].slave);
            names[n] = buf[n];
        }
    if (o->so)
        n += pf_form_shell_out_names(o->so, buf + n, names + n, PF_FORM_SHELL_HIST * PLIES_MAX);
    for (int k = 0; k < o->fc->ntools && k < TOOLS_MAX; k++, n++) {
        snprintf(buf[n], sizeof buf[0], "ALLFD_%s", o->fc->tools[k].tool.name);
        names[n] = buf[n];
    }
    if (o->pl)
        names[n++] = "ALLFD_PLIES";
    return pf_csv_header(o->hist, n, names);
}

/* The monitors of tools whose direction moves by a *BOUNDARY. */
static void force_pick(form_out *o)
{
    const pf_form_case *fc = o->fc;
    for (int k = 0; k < fc->nmon && k < 32 && o->fl.n < FORCE_MAX; k++) {
        const pf_form_monitor *mo = &fc->mon[k];
        int moves = 0;
        for (int b = 0; mo->tool >= 0 && b < fc->nbc; b++)
            moves |= fc->bc[b].tool == mo->tool && fc->bc[b].dof == mo->dof &&
                     fc->bc[b].value != 0.0;
        if (moves)
            o->fl.mon[o->fl.n++] = k;
    }
}

static int force_add(form_out *o, const pf_form_run *r)
{
    force_log *fl = &o->fl;
    if (fl->rows == fl->cap) {
        fl->cap = fl->cap ? 2 * fl->cap : 256;
        for (int c = 0; c < fl->n; c++) {
            double *u = realloc(fl->u[c], (size_t)fl->cap * sizeof(double));
            if (u)
                fl->u[c] = u;
            double *f = realloc(fl->f[c], (size_t)fl->cap * sizeof(double));
            if (f)
                fl->f[c] = f;
            if (!u || !f) {
                snprintf(o->out_err, sizeof o->out_err, "form: out of memory for the "
                         "force-stroke curves of %d tool directions (%d rows)", fl->n,
                         fl->cap);
                return -1;
            }
        }
    }
    const double *rf = pf_form_run_reaction(r);
    for (int c = 0; c < fl->n; c++) {
        const pf_form_monitor *mo = &o->fc->mon[fl->mon[c]];
        double u[3], f[3];
        pf_form_run_tool(r, mo->tool, u, f);
        fl->u[c][fl->rows] = u[mo->dof];
        fl->f[c][fl->rows] = rf[3 * (o->fc->mesh.nnode + mo->tool) + mo->dof];
    }
    fl->rows++;
    return 0;
}

static void force_free(force_log *fl)
{
    for (int c = 0; c < fl->n; c++)
        free(fl->u[c]), free(fl->f[c]);
}

/* Stroke and force positive along the motion (the sign of the last u). */
static int draw_force(form_out *o, pf_outset *s, const char *png, char *err, size_t errlen)
{
    force_log *fl = &o->fl;
    char labels[FORCE_MAX][PF_FORM_NAME_MAX + 32];
    const char *lp[FORCE_MAX];
    const double *xp[FORCE_MAX], *yp[FORCE_MAX];
    int np[FORCE_MAX];
    for (int c = 0; c < fl->n; c++) {
        const pf_form_monitor *mo = &o->fc->mon[fl->mon[c]];
        double sg = fl->rows > 0 && fl->u[c][fl->rows - 1] < 0.0 ? -1.0 : 1.0;
        for (int i = 0; i < fl->rows; i++)
            fl->u[c][i] *= sg, fl->f[c][i] *= sg;
        snprintf(labels[c], sizeof labels[c], "%s, direction %d", mo->name, mo->dof + 1);
        lp[c] = labels[c], xp[c] = fl->u[c], yp[c] = fl->f[c], np[c] = fl->rows;
    }
    pf_outfile *f = pf_outset_reserve(s, png, err, errlen);
    if (!f)
        return -1;
    char title[1200];
    snprintf(title, sizeof title, "%s: tool reaction force vs stroke", o->name);
    pf_plot_curves p = {pf_outfile_now(f), png, title, "stroke (length units of the case)",
                        "reaction force (force units)", fl->n, lp, np, xp, yp};
    if (pf_plot_curves_draw(&p, err, errlen) == 0)
        return 0;
    pf_outfile_fail(f, err);
    return -1;
}

/* NAME_shear.png and NAME_force.png next to the history, one output set. */
static int draw_pictures(form_out *o, char *err, size_t errlen)
{
    if (o->frames == 0 || !pf_plot_available())
        return 0;
    pf_outset *s = pf_outset_new(err, errlen);
    if (!s)
        return -1;
    char shear[1100], force[1100], title[1200];
    snprintf(shear, sizeof shear, "%s_shear.png", o->stem);
    snprintf(force, sizeof force, "%s_force.png", o->stem);
    snprintf(title, sizeof title, "%s: shear angle at t = %g, seen from +z", o->name,
             o->last_t);
    pf_outfile *f = pf_outset_reserve(s, shear, err, errlen);
    int rc = f ? 0 : -1;
    if (rc == 0) {
        const pf_form_mesh *m = &o->fc->mesh;
        pf_plot_map p = {pf_outfile_now(f), shear, title, "shear angle (deg)", m->nelem,
                         m->conn, o->last_x, o->cell + 12, 15 + o->mb->nsv};
        if ((rc = pf_plot_map_draw(&p, err, errlen)) != 0)
            pf_outfile_fail(f, err);
    }
    if (rc == 0 && o->fl.n > 0)
        rc = draw_force(o, s, force, err, errlen);
    if (rc) {
        pf_outset_discard(s);
        return -1;
    }
    return pf_outset_commit(s, err, errlen);
}

static int history_out(void *ctx, const pf_form_run *r)
{
    form_out *o = ctx;
    const pf_form_energy *e = pf_form_run_energy(r);
    double v[HIST_MAX] = {e->time, (double)e->inc, e->dt, e->allke, e->allse, e->allae,
                          e->allie, e->allvd, e->allfd, e->allwk, e->etotal};
    int n = 11;
    const double *x = pf_form_run_x(r), *rf = pf_form_run_reaction(r);
    const pf_form_mesh *m = &o->fc->mesh;
    for (int k = 0; k < o->fc->nmon && k < 32; k++) {
        const pf_form_monitor *mo = &o->fc->mon[k];
        if (mo->tool >= 0) {
            double u[3], f[3];
            pf_form_run_tool(r, mo->tool, u, f);
            v[n++] = u[mo->dof];
            v[n++] = rf[3 * (m->nnode + mo->tool) + mo->dof];
            v[n++] = f[mo->dof];
            continue;
        }
        const pf_form_set *s = &m->sets[PF_FORM_NSET][mo->set];
        double u = 0.0, f = 0.0;
        for (int i = 0; i < s->n; i++) {
            int q = 3 * s->item[i] + mo->dof;
            u += x[q] - m->X[q], f += rf[q];
        }
        v[n++] = u / s->n, v[n++] = f;
    }
    for (int q = 0; o->pl && q < o->fc->npairs && q < PAIRS_MAX; q++, n += 4)
        pf_form_plies_force(o->pl, q, &v[n], &v[n + 1]);
    if (o->so)
        n += pf_form_shell_out_values(o->so, v + n, PF_FORM_SHELL_HIST * PLIES_MAX);
    for (int k = 0; k < o->fc->ntools && k < TOOLS_MAX; k++) {
        pf_form_contact_energy ce;
        pf_form_contact_energies(pf_form_run_contact(r, k), &ce);
        v[n++] = ce.friction;
    }
    if (o->pl) {
        pf_form_contact_energy ce;
        pf_form_plies_energies(o->pl, &ce);
        v[n++] = ce.friction;
    }
    if (force_add(o, r))
        return -1;
    if (pf_csv_row(o->hist, n, v)) {
        snprintf(o->out_err, sizeof o->out_err, "%s", pf_csv_error(o->hist));
        return -1;
    }
    return 0;
}

static int bind_materials(pf_form_case *fc, const pf_entries *e, char *err, size_t errlen)
{
    if (!e->vumat) {
        snprintf(err, errlen, "%s does not export vumat_", e->origin);
        return -1;
    }
    for (int k = 0; k < fc->nmat; k++)
        fc->matl[k].vumat = e->vumat;
    if (fc->shell.nel > 0 && !e->vugens) {
        snprintf(err, errlen, "%s does not export vugens_ (the S4R sections need it)",
                 e->origin);
        return -1;
    }
    for (int k = 0; k < fc->shell.nsec; k++)
        fc->shell.secs[k].vugens = e->vugens;
    for (int k = 0; k < fc->ntools; k++)
        if (fc->tools[k].law.kind == PF_FORM_LAW_USER &&
            pf_chost_bind(&fc->tools[k].law.user, e, err, errlen))
            return -1;
    for (int k = 0; k < fc->npairs; k++)
        if (fc->pairs[k].law.kind == PF_FORM_LAW_USER &&
            pf_chost_bind(&fc->pairs[k].law.user, e, err, errlen))
            return -1;
    return 0;
}

/* DIR/NAME from -o (a directory, made if absent) and the case's file name. */
static int output_stem(const char *dir, const char *case_path, form_out *o, char *err,
                       size_t errlen)
{
    const char *b = strrchr(case_path, '/');
    b = b ? b + 1 : case_path;
    size_t len = strcspn(b, ".");
    if (!dir)
        dir = ".";
    o->made_dir = mkdir(dir, 0777) == 0;
    if (!o->made_dir && errno != EEXIST) {
        snprintf(err, errlen, "cannot create the output directory %s: %s", dir,
                 strerror(errno));
        return -1;
    }
    snprintf(o->dir, sizeof o->dir, "%s", dir);
    snprintf(o->stem, sizeof o->stem, "%s/%.*s", dir, (int)len, b);
    o->name = strrchr(o->stem, '/') + 1;
    return 0;
}

/* Frame k's files: the blank's, and the shells' (cli/run_form_shell.h). */
static void remove_frame(const form_out *o, int k)
{
    char path[1200];
    snprintf(path, sizeof path, "%s_%04d.vtu", o->stem, k);
    unlink(path);
    snprintf(path, sizeof path, "%s_shell_%04d.vtu", o->stem, k);
    if (o->shells)
        unlink(path);
}

/* Every file the run wrote, and the folder if it made it. */
static void remove_outputs(form_out *o)
{
    char path[1200];
    for (int i = 0; i < o->pvd.n; i++) {   /* NAME_NNNN.vtu */
        size_t n = strlen(o->pvd.file[i]);
        if (n >= 8)
            remove_frame(o, atoi(o->pvd.file[i] + n - 8));
    }
    if (o->pending >= 0)
        remove_frame(o, o->pending);
    if (o->pvd_written) {
        unlink(o->pvd.path);
        snprintf(path, sizeof path, "%s_shell.pvd", o->stem);
        if (o->shells)
            unlink(path);
    }
    static const char *const pictures[] = {"_shear.png", "_force.png"};
    for (int k = 0; o->pictures && k < (o->fl.n > 0 ? 2 : 1); k++) {
        snprintf(path, sizeof path, "%s%s", o->stem, pictures[k]);
        unlink(path);
    }
    if (o->made_dir)
        rmdir(o->dir);
}

static int run_job(pf_form_case *fc, form_out *o, int nblock, int nthreads, char *err,
                   size_t errlen)
{
    pf_form_membrane mb;
    if (pf_form_membrane_open(&mb, &fc->mesh, fc->sec, fc->matl, fc->nmat, nblock, err,
                              errlen))
        return -1;
    pf_form_shell sh;
    pf_form_plies *pl = NULL;
    const int shells = fc->shell.nel > 0;
    if (shells && pf_form_shell_open(&sh, &fc->mesh, &fc->shell, nblock, err, errlen)) {
        pf_form_membrane_close(&mb);
        return -1;
    }
    if (pf_form_shell_carry(&mb, shells ? &sh : NULL, err, errlen)) {
        if (shells)
            pf_form_shell_close(&sh);
        pf_form_membrane_close(&mb);
        return -1;
    }
    o->alone = fc->alone ? &sh : NULL;
    if (fc->npairs > 0 && pf_form_plies_open(&pl, &mb, fc->pairs, fc->npairs, err, errlen)) {
        if (shells)
            pf_form_shell_close(&sh);
        pf_form_membrane_close(&mb);
        return -1;
    }
    o->pl = pl;
    pf_form_shell_out so;
    if (shells && pf_form_shell_out_open(&so, fc, &sh, o->stem) == 0)
        o->so = &so;
    size_t nn = (size_t)fc->mesh.nnode, ne = (size_t)fc->mesh.nelem;
    o->mb = &mb;
    o->node_u = malloc((3 * nn + 1) * sizeof(double));
    o->cpress = malloc((nn + 1) * sizeof(double));
    o->cell = malloc((ne * (size_t)(15 + mb.nsv) + 1) * sizeof(double));
    o->last_x = malloc((3 * nn + 1) * sizeof(double));
    force_pick(o);
    int rc = -1;
    if (!o->node_u || !o->cpress || !o->cell || !o->last_x || (shells && !o->so))
        snprintf(o->out_err, sizeof o->out_err, "form: out of memory for the output arrays "
                 "of %zu nodes and %zu elements", nn, ne);
    else if (history_header(o))
        snprintf(o->out_err, sizeof o->out_err, "%s", pf_csv_error(o->hist));
    else {
        pf_form_job job = {&mb, fc->bc, fc->nbc, fc->cl, fc->ncl, fc->tools, fc->ntools,
                           fc->step, frame_out, history_out, o};
        job.step.nthreads = nthreads;
        job.step.sh = shells ? &sh : NULL;
        job.step.pl = pl;
        clock_gettime(CLOCK_MONOTONIC, &o->t0);
        rc = pf_form_explicit_run(&job, err, errlen);
        size_t k = strlen(err);
        if (rc && o->out_err[0] && k + 2 < errlen)   /* the run says when, the output why */
            snprintf(err + k, errlen - k, ": %s", o->out_err);
        /* The pictures of the frames and rows written, also when the run
         * stopped (its message is kept); not when an output failed. */
        char perr[1200];
        if (!o->out_err[0] && draw_pictures(o, perr, sizeof perr)) {
            snprintf(o->out_err, sizeof o->out_err, "%s", perr);
            k = rc ? strlen(err) : 0;
            snprintf(err + k, errlen - k, "%s%s", rc ? "; " : "", perr);
            rc = -1;
        }
        o->pictures = !o->out_err[0] && o->frames > 0 && pf_plot_available();
    }
    if (o->out_err[0] && !err[0])
        snprintf(err, errlen, "%s", o->out_err);
    force_free(&o->fl);
    free(o->node_u), free(o->cpress), free(o->cell), free(o->last_x);
    pf_form_plies_close(pl);
    if (shells) {
        pf_form_shell_out_close(&so);
        pf_form_shell_close(&sh);
    }
    pf_form_membrane_close(&mb);
    return rc;
}

static int int_option(const pf_cli_args *a, const char *name, int def, int max, int *out)
{
    const char *v = pf_cli_value(a, name);
    char *end;
    long x = v ? strtol(v, &end, 10) : def;
    if (v && (*end || x < 1 || x > max))
        return pf_cli_fail(a->cmd, "%s %s is not an integer in 1..%d", name, v, max);
    *out = (int)x;
    return 0;
}

/* After the run (ok: it succeeded): the history published and the set
 * kept, or every output removed (the head comment says which); 0 or 2. */
static int finish(form_out *o, int ok, char *err, size_t errlen)
{
    /* The rows so far are complete: kept with the frames when the solver
     * stopped the run after some were written. */
    int keep = ok || (!o->out_err[0] && o->pvd.n > 0);
    char cerr[1200];
    if (!keep) {
        pf_csv_abort(o->hist);
    } else if (pf_csv_commit(o->hist, cerr, sizeof cerr) != 0) {
        size_t k = ok ? 0 : strlen(err);
        snprintf(err + k, errlen - k, "%s%s", ok ? "" : "; ", cerr);
        ok = keep = 0;
    } else if (!ok) {
        size_t k = strlen(err);
        snprintf(err + k, errlen - k, " (kept in %s: the %d frames to t = %g, the history so "
                 "far)", o->dir, o->pvd.n, o->last_t);
    }
    if (!keep)
        remove_outputs(o);
    return ok ? 0 : 2;
}

static int form_run(const pf_cli_args *a)
{
    int nblock, nthreads;
    if (int_option(a, "--nblock", 256, 100000, &nblock) ||
        int_option(a, "--threads", 1, 64, &nthreads))
        return 2;
    char err[2048] = "", hist[1100];
    pf_entries e;
    pf_form_case fc;
    form_out o = {0};
    o.quiet = pf_cli_value(a, "--quiet") != NULL;
    int rc = 2, loaded = pf_entries_open(&e, pf_cli_value(a, "--lib"), err, sizeof err);
    if (loaded && pf_form_case_read(a->arg[0], &fc, err, sizeof err) == 0) {
        o.fc = &fc;
        if (bind_materials(&fc, &e, err, sizeof err) == 0 &&
            output_stem(pf_cli_value(a, "--output"), a->arg[0], &o, err, sizeof err) == 0) {
            char pvd[1100];
            snprintf(pvd, sizeof pvd, "%s.pvd", o.stem);
            snprintf(hist, sizeof hist, "%s_history.csv", o.stem);
            pf_vtk_series_init(&o.pvd, pvd);
            o.hist = pf_csv_open(hist, err, sizeof err);
            o.pending = -1, o.shells = fc.shell.nel > 0;
            if (o.hist)
                rc = finish(&o, run_job(&fc, &o, nblock, nthreads, err, sizeof err) == 0, err,
                            sizeof err);
            else if (o.made_dir)
                rmdir(o.dir);
            pf_vtk_series_free(&o.pvd);
        }
        pf_form_case_free(&fc);
    }
    if (rc)
        fprintf(stderr, "plyform: %s\n", err);
    if (loaded)
        pf_entries_close(&e);
    return rc;
}

const pf_cli_cmd pf_cli_form = {
    "form", "an explicit forming job: M3D4R / M3D3 membranes, S4R shells, ply stacks, rigid "
            "tools, central differences, Abaqus/Explicit's way (docs/forming.md)",
    (const pf_cli_arg[]){{"CASE.inp", "the job: *NODE / *BLANK, *ELEMENT, *MEMBRANE SECTION "
                                      "or *SHELL GENERAL SECTION, *MATERIAL, *STEP with "
                                      "*DYNAMIC, EXPLICIT (plyform help keywords form)", 0},
                         {0}},
    (const pf_cli_opt[]){
        {"--output", "-o", "DIR", "the directory of the outputs (made if absent; default .)"},
        PF_CLI_LIB("vumat_"),
        {"--threads", NULL, "N", "threads calling vumat_ (results identical for any N)"},
        {"--nblock", NULL, "N", "material points per vumat_ call (default 256)"},
        {"--quiet", "-q", NULL, "no progress lines"},
        {0}},
    (const char *const[]){"DIR/NAME.pvd and DIR/NAME_NNNN.vtu: the frames (ParaView)",
                          "DIR/NAME_shell.pvd and DIR/NAME_shell_NNNN.vtu: the S4R shells' "
                          "frames (curvature, its rate, moments; with shells)",
                          "DIR/NAME_history.csv: energies, displacements and reactions (and "
                          "per ply pair its contact forces, per shell ply its curvature)",
                          "DIR/NAME_shear.png: the last frame's shear angle, seen from +z "
                          "(with gnuplot)",
                          "DIR/NAME_force.png: reaction force vs stroke of each tool a "
                          "*BOUNDARY moves (with gnuplot)", NULL},
    {0}, form_run};
