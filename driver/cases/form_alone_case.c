#include "driver/cases/form_alone_case.h"

#include "driver/cases/casekw.h"
#include "driver/cases/schema.h"
#include "driver/cases/section_case.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The carrier material of shell section s (keyword kw): no law, its
 * DENSITY=. */
static int carrier_material(const pf_inp_kw *kw, const pf_form_shsec *s, pf_material *m,
                            pf_form_matl *ml, char *err, size_t errlen)
{
    double rho = 0.0;
    if (pf_kw_real(&pf_section_piece, kw, "DENSITY", &rho, err, errlen))
        return -1;
    if (!(rho > 0.0))
        return pf_kw_fail(kw, -1, err, errlen, "shell section %s: shells alone (no membrane "
                          "elements in the case) need DENSITY= > 0 on the *SHELL GENERAL "
                          "SECTION: the nodes' masses are lumped from it", s->name);
    memset(m, 0, sizeof *m);
    snprintf(m->name, sizeof m->name, "%s", s->name);
    snprintf(m->where, sizeof m->where, "%s", s->where);
    m->density = rho;
    memset(ml, 0, sizeof *ml);
    ml->mat = m, ml->carrier = 1;
    pf_xblock_name(m->name, ml->name);
    return 0;
}

static int carrier_sections(pf_form_case *fc, char *err, size_t errlen)
{
    const pf_form_shell_def *d = &fc->shell;
    if (d->nel != fc->mesh.nelem) {
        snprintf(err, errlen, "forming case: %d S4R elements read as shells, %d into the mesh",
                 d->nel, fc->mesh.nelem);
        return -1;
    }
    for (int e = 0; e < d->nel; e++) {
        const pf_form_shsec *s = &d->secs[d->sec[e]];
        if (d->id[e] != fc->mesh.elem_id[e]) {
            snprintf(err, errlen, "forming case: S4R element %d read as shell %d of the mesh's "
                     "%d", fc->mesh.elem_id[e], e, d->id[e]);
            return -1;
        }
        fc->sec[e] = (pf_form_section){.mat = d->sec[e], .thickness = s->thickness,
                                       .orient = s->orient};
    }
    return 0;
}

int pf_form_alone_sections(const pf_inp *inp, pf_form_case *fc, char *err, size_t errlen)
{
    if (!fc->alone)
        return 0;
    int ms = pf_inp_find(inp, "MEMBRANE SECTION", -1);
    if (ms >= 0)
        return pf_kw_fail(pf_inp_kw_at(inp, ms), -1, err, errlen, "the case has no membrane "
                          "elements (S4R shells alone): their membrane response comes from "
                          "the *SHELL GENERAL SECTION, a *MEMBRANE SECTION has no element");
    const int ns = fc->shell.nsec;
    free(fc->matl);
    fc->matl = calloc((size_t)ns + 1, sizeof *fc->matl);
    fc->mat = calloc((size_t)ns + 1, sizeof *fc->mat);
    if (!fc->matl || !fc->mat)
        return pf_kw_fail(pf_inp_kw_at(inp, 0), -1, err, errlen, "out of memory for %d "
                          "carrier materials", ns);
    int k = 0;
    for (int i = pf_inp_find(inp, "SHELL GENERAL SECTION", -1); i >= 0 && k < ns;
         i = pf_inp_find(inp, "SHELL GENERAL SECTION", i), k++) {
        if (carrier_material(pf_inp_kw_at(inp, i), &fc->shell.secs[k], &fc->mat[k],
                             &fc->matl[k], err, errlen))
            return -1;
        fc->nmat = k + 1;
    }
    return carrier_sections(fc, err, errlen);
}
