/* Composing a modifier onto a case of the search (calib/gap.c): the next
 * rung's models, built by the tool.  A modifier (`*EFFECT, ..., RIG` or
 * MODIFIER) is the base's case with one thing added that carries over to
 * any law: rig options and *FREE, RIG params (a fixture effect, a reading
 * effect, a model-level modifier such as the woven stiffness' temperature),
 * or a section law's temperature props (Q, TREF, TZERO at the law's
 * `thermal` index, laws/bending/bend.h) with the *FREE lines on them.  Its
 * composition with a case X is X as written, with the modifier's *RIG
 * options that X does not set added to X's *RIG, its *FREE, RIG blocks
 * appended, and its temperature props moved to X's law's place for them
 * (X's props padded with zeros up to it) with their *FREE lines renumbered:
 * the law of X with the modifier on.  Two laws do not compose (they are
 * alternatives, not additions). */
#include "calib/gap_int.h"

#include "driver/io/errbuf.h"
#include "calib/fitcase.h"
#include "driver/cases/inp.h"
#include "laws/bending/bend.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* The params of kw, less those skip_known sets; DATA resolved against
 * case_path when given (the composed case lives elsewhere). */
static void write_params(FILE *f, const pf_inp_kw *kw, const pf_inp_kw *skip_known,
                         const char *case_path)
{
    char path[2048];
    for (int i = 0; i < pf_inp_nparams(kw); i++) {
        const char *n = pf_inp_param_name(kw, i), *v = pf_inp_param_value(kw, i);
        if (skip_known && pf_inp_param(skip_known, n))
            continue;
        if (case_path && v && strcmp(n, "DATA") == 0) {
            pf_fit_case_resolve(case_path, v, path, sizeof path);
            v = path;
        }
        fprintf(f, v && v[0] ? ", %s=%s" : ", %s", n, v ? v : "");
    }
}

static void write_data(FILE *f, const pf_inp_kw *kw)
{
    for (int l = 0; l < pf_inp_data_lines(kw); l++) {
        for (int k = 0; k < pf_inp_data_fields(kw, l); k++)
            fprintf(f, "%s%s", k ? ", " : " ", pf_inp_data_field(kw, l, k));
        fputc('\n', f);
    }
}

static int is(const pf_inp_kw *kw, const char *name)
{
    return kw && strcasecmp(pf_inp_keyword(kw), name) == 0;
}

/* A section law's temperature props: the law of the case's *SHELL GENERAL
 * SECTION, its props (thickness first, then the law's), where its thermal
 * props start (0: the law has none). */
typedef struct {
    const pf_inp_kw *kw;
    double *v;              /* thickness, props */
    int n, thermal;
    int frees_thermal;      /* a *FREE line on a temperature prop: a temperature modifier */
} section_props;

static int read_section(const pf_inp *inp, section_props *s, char *err, size_t errlen)
{
    memset(s, 0, sizeof *s);
    s->kw = pf_inp_kw_at(inp, pf_inp_find(inp, "SHELL GENERAL SECTION", -1));
    const char *elset = s->kw ? pf_inp_param(s->kw, "ELSET") : NULL;
    const pf_bend_law *law = elset ? pf_bend_find(elset, strlen(elset)) : NULL;
    if (!law)
        return 0;
    s->thermal = law->thermal;
    for (int i = pf_inp_find(inp, "FREE", -1); s->thermal && i >= 0; i = pf_inp_find(inp, "FREE", i)) {
        const pf_inp_kw *kw = pf_inp_kw_at(inp, i);
        for (int l = 0; !pf_inp_param(kw, "RIG") && l < pf_inp_data_lines(kw); l++) {
            int k = atoi(pf_inp_data_field(kw, l, 0));
            s->frees_thermal |= k > s->thermal && k <= s->thermal + PF_BEND_NTHERMAL;
        }
    }
    return pf_inp_data_doubles(s->kw, &s->v, &s->n, err, errlen);
}

/* The modifier's temperature props apply: it has them, X's law has a place
 * for them and none of its own there. */
static int thermal_on(const section_props *x, const section_props *r)
{
    return r->frees_thermal && r->n - 1 >= r->thermal + PF_BEND_NTHERMAL && x->thermal &&
           x->n - 1 <= x->thermal;
}

/* X's section with the modifier's temperature props at X's law's place. */
static void write_thermal_section(FILE *f, const section_props *x, const section_props *r)
{
    int np = x->thermal + PF_BEND_NTHERMAL;
    fprintf(f, "*%s", pf_inp_keyword(x->kw));
    for (int i = 0; i < pf_inp_nparams(x->kw); i++) {
        const char *n = pf_inp_param_name(x->kw, i), *v = pf_inp_param_value(x->kw, i);
        if (strcasecmp(n, "PROPERTIES") == 0)
            fprintf(f, ", PROPERTIES=%d", np);
        else
            fprintf(f, v && v[0] ? ", %s=%s" : ", %s", n, v ? v : "");
    }
    fprintf(f, "\n %.17g\n", x->v[0]);
    for (int k = 0; k < np; k++) {
        double v = k < x->thermal ? (k + 1 < x->n ? x->v[k + 1] : 0.0)
                                  : r->v[1 + r->thermal + k - x->thermal];
        fprintf(f, "%s%.17g%s", k % 8 ? ", " : " ", v, k % 8 == 7 || k + 1 == np ? "\n" : "");
    }
}

/* The modifier's *FREE lines on its temperature props, renumbered to X's. */
static void write_thermal_free(FILE *f, const pf_inp *r, const section_props *xs,
                               const section_props *rs)
{
    int header = 0;
    for (int i = pf_inp_find(r, "FREE", -1); i >= 0; i = pf_inp_find(r, "FREE", i)) {
        const pf_inp_kw *kw = pf_inp_kw_at(r, i);
        for (int l = 0; !pf_inp_param(kw, "RIG") && l < pf_inp_data_lines(kw); l++) {
            int k = atoi(pf_inp_data_field(kw, l, 0));
            if (k <= rs->thermal || k > rs->thermal + PF_BEND_NTHERMAL)
                continue;
            fprintf(f, "%s %d", header++ ? "" : "*FREE\n", k - rs->thermal + xs->thermal);
            for (int c = 1; c < pf_inp_data_fields(kw, l); c++)
                fprintf(f, ", %s", pf_inp_data_field(kw, l, c));
            fputc('\n', f);
        }
    }
}

static int compose(FILE *f, const pf_inp *x, const char *x_path, const pf_inp *r,
                   const section_props *xs, const section_props *rs)
{
    const pf_inp_kw *rrig = pf_inp_kw_at(r, pf_inp_find(r, "RIG", -1));
    int thermal = thermal_on(xs, rs);
    fprintf(f, "** composed by plyform gap: %s plus a %s\n", x_path,
            thermal ? "temperature modifier" : "rig effect");
    for (int i = 0; i < pf_inp_count(x); i++) {
        const pf_inp_kw *kw = pf_inp_kw_at(x, i);
        if (thermal && kw == xs->kw) {
            write_thermal_section(f, xs, rs);
            continue;
        }
        fprintf(f, "*%s", pf_inp_keyword(kw));
        write_params(f, kw, NULL, is(kw, "FIT") ? x_path : NULL);
        if (is(kw, "RIG"))
            write_params(f, rrig, kw, NULL);
        fputc('\n', f);
        write_data(f, kw);
    }
    for (int i = 0; i < pf_inp_count(r); i++) {
        const pf_inp_kw *kw = pf_inp_kw_at(r, i);
        if (is(kw, "FREE") && pf_inp_param(kw, "RIG")) {
            fprintf(f, "*FREE, RIG\n");
            write_data(f, kw);
        }
    }
    if (thermal)
        write_thermal_free(f, r, xs, rs);
    return 0;
}

/* 1 when the modifier r is a temperature modifier X cannot take (X's law
 * has no place for the props, or has its own) and has no rig part. */
static int nothing_to_add(const pf_inp *r, const section_props *xs, const section_props *rs)
{
    int rig_part = 0;
    for (int i = pf_inp_find(r, "FREE", -1); i >= 0; i = pf_inp_find(r, "FREE", i))
        rig_part |= pf_inp_param(pf_inp_kw_at(r, i), "RIG") != NULL;
    return rs->frees_thermal && !rig_part && !thermal_on(xs, rs);
}

int pf_gap_compose(const char *x_path, const char *r_path, const char *out_path, char *err,
                   size_t errlen)
{
    pf_inp *x = pf_inp_read(x_path, err, errlen);
    pf_inp *r = x ? pf_inp_read(r_path, err, errlen) : NULL;
    section_props xs = {0}, rs = {0};
    int rc = -1;
    if (r && (read_section(x, &xs, err, errlen) || read_section(r, &rs, err, errlen)))
        goto done;
    if (r && (!pf_inp_kw_at(r, pf_inp_find(r, "RIG", -1)) ||
              !pf_inp_kw_at(x, pf_inp_find(x, "RIG", -1)))) {
        pf_errbuf(err, errlen, "%s + %s: both cases need a *RIG to compose a modifier", x_path,
                  r_path);
        goto done;
    }
    if (r && nothing_to_add(r, &xs, &rs)) {
        rc = 1;
        goto done;
    }
    FILE *f = r ? fopen(out_path, "w") : NULL;
    if (r && !f)
        pf_errbuf(err, errlen, "cannot write %s", out_path);
    else if (f)
        rc = compose(f, x, x_path, r, &xs, &rs);
    if (f && fclose(f) && rc == 0) {
        pf_errbuf(err, errlen, "cannot write %s", out_path);
        rc = -1;
    }
done:
    free(xs.v);
    free(rs.v);
    pf_inp_free(r);
    pf_inp_free(x);
    return rc;
}
