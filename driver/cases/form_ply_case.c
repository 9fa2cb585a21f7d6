#include "driver/cases/form_ply_case.h"

#include "driver/cases/casekw.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#define SI "SURFACE INTERACTION"

static int named(const pf_inp_kw *kw, const char *name)
{
    const char *n = pf_inp_param(kw, "NAME");
    return n && strcasecmp(n, name) == 0;
}

int pf_form_inters_read(const pf_inp *inp, pf_form_inters *u, char *err, size_t errlen)
{
    int n = 0;
    memset(u, 0, sizeof *u);
    for (int i = pf_inp_find(inp, SI, -1); i >= 0; i = pf_inp_find(inp, SI, i))
        n += pf_inp_param(pf_inp_kw_at(inp, i), "USER") != NULL;
    if (n == 0)
        return 0;
    if (!(u->it = calloc((size_t)n, sizeof *u->it))) {
        snprintf(err, errlen, "out of memory for %d user interactions", n);
        return -1;
    }
    for (int i = pf_inp_find(inp, SI, -1); i >= 0; i = pf_inp_find(inp, SI, i)) {
        const pf_inp_kw *kw = pf_inp_kw_at(inp, i);
        if (pf_inp_param(kw, "USER") &&
            pf_interaction_read(inp, pf_inp_param(kw, "NAME"), &u->it[u->n++], err, errlen))
            return -1;
    }
    return 0;
}

void pf_form_inters_free(pf_form_inters *u)
{
    for (int k = 0; k < u->n; k++)
        pf_interaction_free(&u->it[k]);
    free(u->it);
    memset(u, 0, sizeof *u);
}

/* The *FRICTION and *CONTACT DAMPING right after block i. */
static int read_options(const pf_inp *inp, int i, pf_form_law *law, char *err, size_t errlen)
{
    for (int j = i + 1; j < pf_inp_count(inp); j++) {
        const pf_inp_kw *o = pf_inp_kw_at(inp, j);
        const char *k = pf_inp_keyword(o);
        double *dst = strcmp(k, "FRICTION") == 0 ? &law->mu
                      : strcmp(k, "CONTACT DAMPING") == 0 ? &law->damping : NULL;
        if (!dst)
            break;
        if (dst == &law->mu && law->kind == PF_FORM_LAW_USER)
            return pf_kw_fail(o, -1, err, errlen, "*FRICTION under a USER *" SI ": the user "
                              "law gives the friction");
        if (pf_inp_data_double(o, 0, 0, dst, err, errlen))
            return -1;
        if (!(*dst >= 0.0) || (dst == &law->damping && !(*dst < 1.0)))
            return pf_kw_fail(o, 0, err, errlen, "*%s must be %s", k,
                              dst == &law->mu ? ">= 0" : "in [0, 1)");
    }
    return 0;
}

int pf_form_law_read(const pf_inp *inp, const pf_form_inters *u, const char *name,
                     pf_centry entry, pf_form_law *law, char *err, size_t errlen)
{
    for (int i = pf_inp_find(inp, SI, -1); i >= 0; i = pf_inp_find(inp, SI, i)) {
        const pf_inp_kw *kw = pf_inp_kw_at(inp, i);
        if (!named(kw, name))
            continue;
        if (!pf_inp_param(kw, "USER") && pf_inp_data_lines(kw) > 0)
            return pf_kw_fail(kw, 0, err, errlen, "*" SI ", NAME=%s has data lines (props) "
                              "but is not USER", name);
        for (int k = 0; pf_inp_param(kw, "USER") && k < u->n; k++)
            if (strcasecmp(u->it[k].name, name) == 0) {
                const pf_interaction *it = &u->it[k];
                law->kind = PF_FORM_LAW_USER;
                law->user.entry = entry, law->user.interaction = it->name;
                law->user.props = it->props, law->user.nprops = it->nprops;
                law->user.nstatev = it->nstatev;
            }
        return read_options(inp, i, law, err, errlen);
    }
    snprintf(err, errlen, "no *" SI ", NAME=%s", name);
    return -1;
}

int pf_form_surface_exists(const pf_inp *inp, const char *name)
{
    for (int i = pf_inp_find(inp, "SURFACE", -1); i >= 0; i = pf_inp_find(inp, "SURFACE", i))
        if (named(pf_inp_kw_at(inp, i), name))
            return 1;
    return 0;
}

/* *SURFACE, NAME=name: the elements of its sets and the face (+1 SPOS, -1
 * SNEG, 0 none). */
static int read_surface(const pf_inp *inp, const pf_form_mesh *m, const char *name, int **el,
                        int *n, int *side, char *err, size_t errlen)
{
    int i = pf_inp_find(inp, "SURFACE", -1);
    while (i >= 0 && !named(pf_inp_kw_at(inp, i), name))
        i = pf_inp_find(inp, "SURFACE", i);
    const pf_inp_kw *kw = pf_inp_kw_at(inp, i);
    const char *type = pf_inp_param(kw, "TYPE");
    *el = NULL, *n = 0, *side = 0;
    if (type && strcasecmp(type, "ELEMENT") != 0)
        return pf_kw_fail(kw, -1, err, errlen, "surface %s is TYPE=%s: a ply of a stack's "
                          "contact pair is a *SURFACE, TYPE=ELEMENT (its facets and "
                          "thickness)", name, type);
    for (int l = 0; l < pf_inp_data_lines(kw); l++) {
        const char *set = pf_inp_data_field(kw, l, 0), *face = pf_inp_data_field(kw, l, 1);
        const pf_form_set *s = pf_form_mesh_find_set(m, PF_FORM_ELSET, set);
        int f = !face || !*face ? 0 : strcasecmp(face, "SPOS") == 0 ? 1
                : strcasecmp(face, "SNEG") == 0 ? -1 : 2;
        if (!s)
            return pf_kw_fail(kw, l, err, errlen, "no *ELSET %s (a surface's element set)", set);
        if (f == 2 || pf_inp_data_fields(kw, l) > 2)
            return pf_kw_fail(kw, l, err, errlen, "a *SURFACE, TYPE=ELEMENT line is: element "
                              "set[, SPOS | SNEG]");
        if (l > 0 && f != *side)
            return pf_kw_fail(kw, l, err, errlen, "surface %s: every line needs the same face",
                              name);
        int *e = realloc(*el, (size_t)(*n + s->n + 1) * sizeof *e);
        if (!e)
            return pf_kw_fail(kw, l, err, errlen, "out of memory for surface %s's %d elements "
                              "(%zu bytes)", name, *n + s->n + 1,
                              (size_t)(*n + s->n + 1) * sizeof *e);
        *el = e, *side = f;
        memcpy(e + *n, s->item, (size_t)s->n * sizeof *e);
        *n += s->n;
    }
    return 0;
}

/* Two plies share no node: each is its own mesh. */
static int check_apart(const pf_form_mesh *m, const pf_form_ply_pair *p, const pf_inp_kw *kw,
                       int l, char *err, size_t errlen)
{
    unsigned char *mark = calloc((size_t)m->nnode + 1, 1);
    if (!mark)
        return pf_kw_fail(kw, l, err, errlen, "out of memory for a mark per node of %d nodes "
                          "(%zu bytes)", m->nnode, (size_t)m->nnode + 1);
    for (int i = 0; i < p->nme; i++)
        for (int a = 0; a < pf_form_mesh_nen(m, p->me[i]); a++)
            mark[m->conn[4 * p->me[i] + a]] = 1;
    int shared = -1;
    for (int i = 0; shared < 0 && i < p->nse; i++)
        for (int a = 0; shared < 0 && a < pf_form_mesh_nen(m, p->se[i]); a++)
            if (mark[m->conn[4 * p->se[i] + a]])
                shared = m->conn[4 * p->se[i] + a];
    free(mark);
    if (shared >= 0)
        return pf_kw_fail(kw, l, err, errlen, "surfaces %s and %s share node %d: each ply of "
                          "a stack is its own mesh", p->slave, p->master, m->node_id[shared]);
    return 0;
}

static int read_pair(const pf_inp *inp, const pf_form_mesh *m, const pf_form_inters *u,
                     const pf_inp_kw *kw, int l, pf_form_ply_pair *p, char *err, size_t errlen)
{
    const char *sl = pf_inp_data_field(kw, l, 0), *ms = pf_inp_data_field(kw, l, 1);
    int side;
    memset(p, 0, sizeof *p);
    snprintf(p->slave, sizeof p->slave, "%s", sl);
    snprintf(p->master, sizeof p->master, "%s", ms);
    snprintf(p->where, sizeof p->where, "%s:%d", pf_inp_file(kw), pf_inp_data_lineno(kw, l));
    if (!pf_form_surface_exists(inp, sl))
        return pf_kw_fail(kw, l, err, errlen, "no *SURFACE, NAME=%s (the slave ply of a pair "
                          "whose master is the surface %s)", sl, ms);
    if (strcasecmp(sl, ms) == 0)
        return pf_kw_fail(kw, l, err, errlen, "surface %s in contact with itself", sl);
    if (read_surface(inp, m, sl, &p->se, &p->nse, &side, err, errlen) ||
        read_surface(inp, m, ms, &p->me, &p->nme, &p->side, err, errlen) ||
        check_apart(m, p, kw, l, err, errlen))
        return -1;
    char msg[600];
    p->law.kind = PF_FORM_LAW_COULOMB, p->law.scale_penalty = 1.0;
    if (pf_form_law_read(inp, u, pf_inp_param(kw, "INTERACTION"), PF_CENTRY_VUINTERACTION,
                         &p->law, msg, sizeof msg))
        return pf_kw_fail(kw, l, err, errlen, "%s", msg);
    return 0;
}

int pf_form_plies_read(const pf_inp *inp, const pf_form_mesh *m, const pf_form_inters *u,
                       pf_form_ply_pair **pairs, int *npairs, char *err, size_t errlen)
{
    *pairs = NULL, *npairs = 0;
    for (int i = pf_inp_find(inp, "CONTACT PAIR", -1); i >= 0;
         i = pf_inp_find(inp, "CONTACT PAIR", i)) {
        const pf_inp_kw *kw = pf_inp_kw_at(inp, i);
        for (int l = 0; l < pf_inp_data_lines(kw); l++) {
            if (!pf_form_surface_exists(inp, pf_inp_data_field(kw, l, 1)))
                continue;
            pf_form_ply_pair *p = realloc(*pairs, (size_t)(*npairs + 1) * sizeof *p);
            if (!p)
                return pf_kw_fail(kw, l, err, errlen, "out of memory for %d ply contact pairs "
                                  "(%zu bytes)", *npairs + 1, (size_t)(*npairs + 1) * sizeof *p);
            *pairs = p;
            if (read_pair(inp, m, u, kw, l, &p[(*npairs)++], err, errlen))
                return -1;
        }
    }
    return 0;
}
