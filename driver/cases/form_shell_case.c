#include "driver/cases/form_shell_case.h"

#include "driver/cases/casekw.h"
#include "driver/cases/form_case.h"
#include "driver/cases/section_case.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

int pf_form_shell_is_s4r(const pf_inp_kw *kw)
{
    const char *t = pf_inp_param(kw, "TYPE");
    return strcmp(pf_inp_keyword(kw), "ELEMENT") == 0 && t && strcasecmp(t, "S4R") == 0;
}

int pf_form_shell_any(const pf_inp *inp)
{
    for (int i = 0; i < pf_inp_count(inp); i++)
        if (pf_form_shell_is_s4r(pf_inp_kw_at(inp, i)))
            return 1;
    return 0;
}

int pf_form_shell_alone(const pf_inp *inp)
{
    if (!pf_form_shell_any(inp) || pf_inp_find(inp, "BLANK", -1) >= 0)
        return 0;
    for (int i = 0; i < pf_inp_count(inp); i++) {
        const pf_inp_kw *kw = pf_inp_kw_at(inp, i);
        if (strcmp(pf_inp_keyword(kw), "ELEMENT") == 0 && !pf_form_shell_is_s4r(kw))
            return 0;   /* a membrane element */
    }
    return 1;
}

static int grow(int **p, size_t n)
{
    int *a = realloc(*p, n * sizeof(int));
    if (!a)
        return -1;
    *p = a;
    return 0;
}

/* 0, or the number of elements it found no room for (out of memory). */
static int add_element(pf_form_shell_def *d, int id, const int *nodes, int tag)
{
    if (d->nel == d->cap) {
        int nc = d->cap ? 2 * d->cap : 64;   /* the file cap bounds d->cap far below INT_MAX */
        if (grow(&d->id, (size_t)nc) || grow(&d->conn, 4 * (size_t)nc) ||
            grow(&d->sec, (size_t)nc))
            return nc;
        d->cap = nc;
    }
    d->id[d->nel] = id, d->sec[d->nel] = tag;
    memcpy(d->conn + 4 * d->nel, nodes, 4 * sizeof(int));
    d->nel++;
    return 0;
}

/* The S4R lines of kw; tag: its keyword index (resolved to a section below). */
static int read_block(const pf_inp_kw *kw, int tag, const pf_form_mesh *mesh, int alone,
                      pf_form_shell_def *d, char *err, size_t errlen)
{
    if (!pf_inp_param(kw, "ELSET"))
        return pf_kw_fail(kw, -1, err, errlen, "an S4R block needs ELSET= (its *SHELL GENERAL "
                          "SECTION names it)");
    for (int l = 0; l < pf_inp_data_lines(kw); l++) {
        int id, nodes[4];
        if (pf_inp_data_fields(kw, l) != 5)
            return pf_kw_fail(kw, l, err, errlen, "an S4R element takes its number and 4 "
                              "nodes");
        if (pf_kw_data_int(kw, l, 0, 1, 1000000000, "number", &id, err, errlen))
            return -1;
        if (!alone && pf_form_mesh_elem_index(mesh, id) >= 0)
            return pf_kw_fail(kw, l, err, errlen, "element %d is a membrane element too", id);
        for (int a = 0; a < 4; a++) {
            int n;
            if (pf_kw_data_int(kw, l, a + 1, 1, 1000000000, "node", &n, err, errlen))
                return -1;
            if ((nodes[a] = pf_form_mesh_node_index(mesh, n)) < 0)
                return pf_kw_fail(kw, l, err, errlen, "element %d: node %d is not a node of "
                                  "the membranes (shells overlay membranes)", id, n);
        }
        int room = add_element(d, id, nodes, tag);
        if (room)   /* id, 4 nodes and the section of each */
            return pf_kw_fail(kw, l, err, errlen, "out of memory for %d S4R elements (%zu "
                              "bytes)", room, (size_t)room * 6 * sizeof(int));
    }
    return 0;
}

/* *TRANSVERSE SHEAR STIFFNESS right after section block `at`. */
static int read_shear(const pf_inp *inp, int at, pf_form_shsec *s, char *err, size_t errlen)
{
    if (at + 1 >= pf_inp_count(inp))
        return 0;
    const pf_inp_kw *kw = pf_inp_kw_at(inp, at + 1);
    if (strcmp(pf_inp_keyword(kw), "TRANSVERSE SHEAR STIFFNESS") != 0)
        return 0;
    int nf = pf_inp_data_fields(kw, 0);
    for (int j = 0; j < nf && j < 3; j++)
        if (pf_inp_data_double(kw, 0, j, &s->kts[j], err, errlen))
            return -1;
    if (nf < 2 || nf > 3 || !(s->kts[0] > 0.0) || !(s->kts[1] > 0.0) ||
        !(s->kts[2] * s->kts[2] < s->kts[0] * s->kts[1]))
        return pf_kw_fail(kw, 0, err, errlen, "*TRANSVERSE SHEAR STIFFNESS takes K11 > 0, K22 "
                          "> 0[, K12] with K12^2 < K11 K22");
    return 0;
}

static int read_sections(const pf_inp *inp, pf_form_shell_def *d, char *err, size_t errlen)
{
    for (int i = pf_inp_find(inp, "SHELL GENERAL SECTION", -1); i >= 0;
         i = pf_inp_find(inp, "SHELL GENERAL SECTION", i)) {
        const pf_inp_kw *kw = pf_inp_kw_at(inp, i);
        pf_section_case sc;
        memset(&sc, 0, sizeof sc);
        pf_form_shsec *s = realloc(d->secs, (size_t)(d->nsec + 1) * sizeof *s);
        if (!s)
            return pf_kw_fail(kw, -1, err, errlen, "out of memory for %d shell sections (%zu "
                              "bytes)", d->nsec + 1, (size_t)(d->nsec + 1) * sizeof *s);
        d->secs = s;
        s = &d->secs[d->nsec++];
        memset(s, 0, sizeof *s);
        int rc = pf_section_read(inp, pf_inp_param(kw, "ELSET"), &sc, err, errlen);
        if (rc == 0) {
            snprintf(s->name, sizeof s->name, "%s", sc.elset);
            snprintf(s->where, sizeof s->where, "%s", sc.where);
            s->thickness = sc.thickness, s->nprops = sc.nprops, s->nstatev = sc.nstatev;
            s->props = sc.props, sc.props = NULL;
            rc = read_shear(inp, i, s, err, errlen);
        }
        const char *ori = pf_inp_param(kw, "ORIENTATION");
        char msg[400];
        if (rc == 0 && ori && pf_form_orient_read(inp, ori, &s->orient, msg, sizeof msg))
            rc = pf_kw_fail(kw, -1, err, errlen, "%s", msg);
        pf_section_case_free(&sc);
        if (rc)
            return -1;
        if (!(s->thickness > 0.0))
            return pf_kw_fail(kw, 0, err, errlen, "the shell thickness must be > 0");
    }
    return 0;
}

int pf_form_shell_case_read(const pf_inp *inp, const pf_form_mesh *mesh, pf_form_shell_def *d,
                            char *err, size_t errlen)
{
    memset(d, 0, sizeof *d);
    const int alone = pf_form_shell_alone(inp);
    for (int i = 0; i < pf_inp_count(inp); i++)
        if (pf_form_shell_is_s4r(pf_inp_kw_at(inp, i)) &&
            read_block(pf_inp_kw_at(inp, i), i, mesh, alone, d, err, errlen))
            return -1;
    if (d->nel == 0)
        return 0;
    if (read_sections(inp, d, err, errlen))
        return -1;
    for (int e = 0; e < d->nel; e++) {
        const pf_inp_kw *kw = pf_inp_kw_at(inp, d->sec[e]);
        const char *set = pf_inp_param(kw, "ELSET");
        int s = 0;
        while (s < d->nsec && strcasecmp(d->secs[s].name, set) != 0)
            s++;
        if (s == d->nsec)
            return pf_kw_fail(kw, -1, err, errlen, "element %d (ELSET=%s) is in no *SHELL "
                              "GENERAL SECTION", d->id[e], set);
        d->sec[e] = s;
    }
    return 0;
}

/* The membrane element with the 4 nodes of shell element e (any order), or -1. */
static int overlaid(const pf_form_shell_def *d, const pf_form_mesh *m, int e)
{
    const int *c = d->conn + 4 * e;
    for (int j = m->node_elems_start[c[0]]; j < m->node_elems_start[c[0] + 1]; j++) {
        const int me = m->node_elems[j], *mc = m->conn + 4 * me;
        int same = pf_form_mesh_nen(m, me) == 4;
        for (int a = 0; same && a < 4; a++)
            same = mc[0] == c[a] || mc[1] == c[a] || mc[2] == c[a] || mc[3] == c[a];
        if (same)
            return me;
    }
    return -1;
}

/* In marks (one per membrane element): 1 + the index of the first pair
 * whose slave or master surface holds it, 0 for none. */
static void mark_pairs(const pf_form_ply_pair *pairs, int npairs, int *mark)
{
    for (int q = npairs - 1; q >= 0; q--) {
        for (int i = 0; i < pairs[q].nse; i++)
            mark[pairs[q].se[i]] = q + 1;
        for (int i = 0; i < pairs[q].nme; i++)
            mark[pairs[q].me[i]] = q + 1;
    }
}

int pf_form_shell_ply_check(const pf_form_shell_def *d, const pf_form_mesh *m,
                            const pf_form_section *msec, const pf_form_ply_pair *pairs,
                            int npairs, char *err, size_t errlen)
{
    if (d->nel == 0 || npairs == 0)
        return 0;
    int *mark = calloc((size_t)m->nelem + 1, sizeof *mark);
    if (!mark) {
        snprintf(err, errlen, "%s: out of memory for a mark per element of %d elements (%zu "
                 "bytes)", pairs[0].where, m->nelem, ((size_t)m->nelem + 1) * sizeof *mark);
        return -1;
    }
    mark_pairs(pairs, npairs, mark);
    int rc = 0;
    for (int e = 0; rc == 0 && e < d->nel; e++) {
        int me = overlaid(d, m, e);
        if (me < 0 || !mark[me])
            continue;
        const pf_form_ply_pair *p = &pairs[mark[me] - 1];
        const pf_form_shsec *s = &d->secs[d->sec[e]];
        double ts = s->thickness, tm = msec[me].thickness;
        if (fabs(ts - tm) > 1e-12 * fmax(ts, tm)) {
            int slave = 0;
            for (int i = 0; !slave && i < p->nse; i++)
                slave = p->se[i] == me;
            snprintf(err, errlen, "%s: surface %s: shell element %d (section %s, %s) is %g "
                     "thick on membrane element %d of %g: the contact between the plies keeps "
                     "the membranes' offsets (t1 + t2)/2, so the shells' faces could start "
                     "interpenetrating unseen; give the shell and membrane sections one "
                     "thickness", p->where, slave ? p->slave : p->master, d->id[e], s->name,
                     s->where, ts, m->elem_id[me], tm);
            rc = -1;
        }
    }
    free(mark);
    return rc;
}
