/* Case-file schemas: the validator, the typed getters and the markdown
 * reference (schema.h).  One function checks a parameter's value against
 * its spec (check_value); the validator and every getter go through it, so
 * a value the validator accepts is exactly one a getter returns. */
#include "driver/cases/schema.h"

#include "driver/io/errbuf.h"
#include "driver/io/nearest.h"

#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* ---- names ------------------------------------------------------------ */

/* Near enough to suggest: at most two edits, and fewer than half the name. */
static int near(int d, const char *given)
{
    return d <= 2 && 2 * (size_t)d < strlen(given);
}

static const pf_param_spec *param_spec(const pf_kw_spec *ks, const char *name)
{
    for (int t = 0; ks->params && ks->params[t]; t++)
        for (const pf_param_spec *ps = ks->params[t]; ps->name; ps++)
            if (strcmp(ps->name, name) == 0)
                return ps;
    return NULL;
}

static const pf_kw_spec *piece_kw(const pf_kw_piece *p, const char *name)
{
    for (const pf_kw_spec *ks = p->kws; ks->name; ks++)
        if (strcmp(ks->name, name) == 0)
            return ks;
    return NULL;
}

/* The spec of keyword `name` in s, and its ordinal among s's keywords. */
static const pf_kw_spec *schema_kw(const pf_schema *s, const char *name, int *ord)
{
    int k = 0;
    for (int i = 0; s->pieces[i]; i++)
        for (const pf_kw_spec *ks = s->pieces[i]->kws; ks->name; ks++, k++)
            if (strcmp(ks->name, name) == 0) {
                *ord = k;
                return ks;
            }
    return NULL;
}

static int schema_size(const pf_schema *s)
{
    int k = 0;
    for (int i = 0; s->pieces[i]; i++)
        for (const pf_kw_spec *ks = s->pieces[i]->kws; ks->name; ks++)
            k++;
    return k;
}

/* ---- values ----------------------------------------------------------- */

int pf_case_int(double x, int min, int max, int *out)
{
    if (!(x >= min && x <= max) || x != floor(x))
        return -1;
    *out = (int)x;
    return 0;
}

static int has_range(const pf_param_spec *ps)
{
    return ps->min != 0.0 || ps->max != 0.0;
}

static int in_range(const pf_param_spec *ps, double x)
{
    if (!has_range(ps))
        return 1;
    int lo = ps->open & PF_OPEN_MIN ? x > ps->min : x >= ps->min;
    int hi = ps->open & PF_OPEN_MAX ? x < ps->max : x <= ps->max;
    return lo && hi;
}

/* "[1, 10000000]", "> 0", ">= 0", "< 90" */
static void range_text(const pf_param_spec *ps, char *buf, size_t n)
{
    int lo = isfinite(ps->min), hi = isfinite(ps->max);
    const char *gt = ps->open & PF_OPEN_MIN ? ">" : ">=", *lt = ps->open & PF_OPEN_MAX ? "<" : "<=";
    if (lo && hi)
        snprintf(buf, n, "%c%.15g, %.15g%c", ps->open & PF_OPEN_MIN ? '(' : '[', ps->min, ps->max,
                 ps->open & PF_OPEN_MAX ? ')' : ']');
    else if (lo)
        snprintf(buf, n, "%s %.15g", gt, ps->min);
    else
        snprintf(buf, n, "%s %.15g", lt, ps->max);
}

static int out_of_range(const pf_inp_kw *kw, const pf_param_spec *ps, const char *v, char *err,
                        size_t errlen)
{
    char r[96];
    range_text(ps, r, sizeof r);
    pf_errbuf(err, errlen, "%s:%d: %s=%s %s %s", pf_inp_file(kw), pf_inp_line(kw), ps->name, v,
              isfinite(ps->min) && isfinite(ps->max) ? "is out of range" : "must be", r);
    return -1;
}

static int int_value(const pf_inp_kw *kw, const pf_param_spec *ps, const char *v, int *out,
                     char *err, size_t errlen)
{
    double x;
    int min = has_range(ps) ? (int)fmax(ps->min, INT_MIN) : INT_MIN;
    int max = has_range(ps) ? (int)fmin(ps->max, INT_MAX) : INT_MAX;
    if (pf_inp_number(v, &x) != 0 || x != floor(x)) {
        pf_errbuf(err, errlen, "%s:%d: parameter %s=%s is not an integer", pf_inp_file(kw),
                  pf_inp_line(kw), ps->name, v);
        return -1;
    }
    if (pf_case_int(x, min, max, out) != 0 || !in_range(ps, x)) {
        if (!has_range(ps)) {
            pf_errbuf(err, errlen, "%s:%d: %s=%s is out of range [%d, %d]", pf_inp_file(kw),
                      pf_inp_line(kw), ps->name, v, INT_MIN, INT_MAX);
            return -1;
        }
        return out_of_range(kw, ps, v, err, errlen);
    }
    return 0;
}

static int real_value(const pf_inp_kw *kw, const pf_param_spec *ps, const char *v, double *out,
                      char *err, size_t errlen)
{
    int rc = pf_inp_number(v, out);
    if (rc != 0) {
        pf_errbuf(err, errlen, "%s:%d: parameter %s=%s %s", pf_inp_file(kw), pf_inp_line(kw),
                  ps->name, v, rc == PF_INP_NOMEM ? "found no memory to be read"
                                                  : "is not a number");
        return -1;
    }
    return in_range(ps, *out) ? 0 : out_of_range(kw, ps, v, err, errlen);
}

static int choice_value(const pf_inp_kw *kw, const pf_param_spec *ps, const char *v, int *out,
                        char *err, size_t errlen)
{
    char list[512] = "";
    for (int i = 0; ps->choices[i]; i++) {
        if (strcasecmp(v, ps->choices[i]) == 0) {
            *out = i;
            return 0;
        }
        size_t m = strlen(list);
        snprintf(list + m, sizeof list - m, "%s%s", i ? ", " : "", ps->choices[i]);
    }
    pf_errbuf(err, errlen, "%s:%d: %s=%s is not one of %s", pf_inp_file(kw), pf_inp_line(kw),
              ps->name, v, list);
    return -1;
}

static int string_value(const pf_inp_kw *kw, const pf_param_spec *ps, const char *v, char *err,
                        size_t errlen)
{
    double n = (double)strlen(v);
    if (has_range(ps) && !(n >= ps->min && n <= ps->max)) {
        pf_errbuf(err, errlen, "%s:%d: %s=%s: the value takes %.15g to %.15g characters",
                  pf_inp_file(kw), pf_inp_line(kw), ps->name, v, ps->min, ps->max);
        return -1;
    }
    return 0;
}

/* v (the file's text, "" for a flag) against ps; the number or index, when
 * there is one, in *x. */
/* "A, B or C" */
static void choices_text(const pf_param_spec *ps, char *buf, size_t n)
{
    size_t pos = 0;
    buf[0] = '\0';
    for (int i = 0; ps->choices[i] && pos < n; i++) {
        const char *sep = i == 0 ? "" : ps->choices[i + 1] ? ", " : " or ";
        int k = snprintf(buf + pos, n - pos, "%s%s", sep, ps->choices[i]);
        pos = k < 0 ? n : pos + (size_t)k;
    }
}

static int missing(const pf_inp_kw *kw, const pf_param_spec *ps, char *err, size_t errlen)
{
    char c[512] = "";
    if (ps->type == PF_PARAM_CHOICE)
        choices_text(ps, c, sizeof c);
    pf_errbuf(err, errlen, "%s:%d: *%s needs %s%s%s", pf_inp_file(kw), pf_inp_line(kw),
              pf_inp_keyword(kw), ps->name, ps->type == PF_PARAM_FLAG ? "" : "=", c);
    return -1;
}

static int check_value(const pf_inp_kw *kw, const pf_param_spec *ps, const char *v, double *x,
                       char *err, size_t errlen)
{
    int i = 0;
    if (ps->type == PF_PARAM_FLAG) {
        if (v[0] == '\0')
            return 0;
        pf_errbuf(err, errlen, "%s:%d: %s is a flag and takes no value (%s=%s)", pf_inp_file(kw),
                  pf_inp_line(kw), ps->name, ps->name, v);
        return -1;
    }
    if (v[0] == '\0') {
        pf_errbuf(err, errlen, "%s:%d: parameter %s needs a value", pf_inp_file(kw),
                  pf_inp_line(kw), ps->name);
        return -1;
    }
    switch (ps->type) {
    case PF_PARAM_INT:
        if (int_value(kw, ps, v, &i, err, errlen))
            return -1;
        *x = i;
        return 0;
    case PF_PARAM_REAL:
        return real_value(kw, ps, v, x, err, errlen);
    case PF_PARAM_CHOICE:
        if (choice_value(kw, ps, v, &i, err, errlen))
            return -1;
        *x = i;
        return 0;
    default:
        return string_value(kw, ps, v, err, errlen);
    }
}

/* ---- the validator ---------------------------------------------------- */

typedef const char *(*name_fn)(const void *ctx, int i);   /* the i-th name, NULL past the last */

static void names_list(char *buf, size_t n, const char *lead, name_fn name, const void *ctx)
{
    size_t pos = 0;
    buf[0] = '\0';
    for (int i = 0; name(ctx, i); i++) {
        int k = snprintf(buf + pos, n - pos, "%s%s%s", i ? ", " : "", lead, name(ctx, i));
        if (k < 0 || (size_t)k >= n - pos)
            return;
        pos += (size_t)k;
    }
}

static const char *schema_name(const void *ctx, int k)
{
    const pf_schema *s = ctx;
    for (int i = 0; s->pieces[i]; i++)
        for (const pf_kw_spec *ks = s->pieces[i]->kws; ks->name; ks++)
            if (k-- == 0)
                return ks->name;
    return NULL;
}

static const char *param_name(const void *ctx, int k)
{
    const pf_kw_spec *ks = ctx;
    for (int t = 0; ks->params && ks->params[t]; t++)
        for (const pf_param_spec *ps = ks->params[t]; ps->name; ps++)
            if (k-- == 0)
                return ps->name;
    return NULL;
}

/* The nearest of the names, or NULL when none is near. */
static const char *nearest(const char *given, name_fn name, const void *ctx)
{
    const char *best = NULL;
    int bd = INT_MAX;
    for (int i = 0; name(ctx, i); i++) {
        int d = pf_edit_distance(given, strlen(given), name(ctx, i));
        if (d < bd)
            bd = d, best = name(ctx, i);
    }
    return best && near(bd, given) ? best : NULL;
}

static int unknown_keyword(const pf_inp_kw *kw, const pf_schema *s, char *err, size_t errlen)
{
    const char *k = pf_inp_keyword(kw), *m = nearest(k, schema_name, s);
    if (m) {
        pf_errbuf(err, errlen, "%s:%d: unknown keyword *%s (did you mean *%s?)", pf_inp_file(kw),
                  pf_inp_line(kw), k, m);
    } else {
        char list[1024];
        names_list(list, sizeof list, "*", schema_name, s);
        pf_errbuf(err, errlen, "%s:%d: *%s is not a %s keyword%s%s (known: %s)", pf_inp_file(kw),
                  pf_inp_line(kw), k, s->kind, s->variant ? " with " : "",
                  s->variant ? s->variant : "", list);
    }
    return -1;
}

static int unknown_param(const pf_inp_kw *kw, const pf_schema *s, const pf_kw_spec *ks,
                         const char *p, char *err, size_t errlen)
{
    const char *m = nearest(p, param_name, ks);
    if (m) {
        pf_errbuf(err, errlen, "%s:%d: *%s has no parameter %s (did you mean %s?)",
                  pf_inp_file(kw), pf_inp_line(kw), ks->name, p, m);
    } else {
        char list[1024];
        names_list(list, sizeof list, "", param_name, ks);
        pf_errbuf(err, errlen, "%s:%d: *%s has no parameter %s%s%s (allowed: %s)",
                  pf_inp_file(kw), pf_inp_line(kw), ks->name, p, s->variant ? " with " : "",
                  s->variant ? s->variant : "", list[0] ? list : "none");
    }
    return -1;
}

static int check_params(const pf_inp_kw *kw, const pf_schema *s, const pf_kw_spec *ks,
                        char *err, size_t errlen)
{
    for (int i = 0; i < pf_inp_nparams(kw); i++) {
        const pf_param_spec *ps = param_spec(ks, pf_inp_param_name(kw, i));
        double x;
        if (!ps)
            return unknown_param(kw, s, ks, pf_inp_param_name(kw, i), err, errlen);
        if (check_value(kw, ps, pf_inp_param_value(kw, i), &x, err, errlen))
            return -1;
    }
    for (int t = 0; ks->params && ks->params[t]; t++)
        for (const pf_param_spec *ps = ks->params[t]; ps->name; ps++)
            if (ps->required && !pf_inp_param(kw, ps->name))
                return missing(kw, ps, err, errlen);
    return 0;
}

static int check_data(const pf_inp_kw *kw, const pf_kw_spec *ks, char *err, size_t errlen)
{
    int n = pf_inp_data_lines(kw);
    int most = ks->data == PF_DATA_NONE ? 0 : ks->data == PF_DATA_MANY ? INT_MAX : 1;
    if (n > most) {
        if (most == 0)
            pf_errbuf(err, errlen, "%s:%d: *%s takes no data lines", pf_inp_file(kw),
                      pf_inp_data_lineno(kw, 0), ks->name);
        else
            pf_errbuf(err, errlen, "%s:%d: *%s takes one data line (%s)", pf_inp_file(kw),
                      pf_inp_data_lineno(kw, 1), ks->name, ks->columns);
        return -1;
    }
    if (n == 0 && ks->data == PF_DATA_ONE) {
        pf_errbuf(err, errlen, "%s:%d: *%s takes one data line (%s)", pf_inp_file(kw),
                  pf_inp_line(kw), ks->name, ks->columns);
        return -1;
    }
    for (int l = 0; ks->ncols > 0 && l < n; l++)
        if (pf_inp_data_fields(kw, l) != ks->ncols) {
            pf_errbuf(err, errlen, "%s:%d: a *%s data line has %d values, not %d (%s)",
                      pf_inp_file(kw), pf_inp_data_lineno(kw, l), ks->name,
                      pf_inp_data_fields(kw, l), ks->ncols, ks->columns);
            return -1;
        }
    return 0;
}

/* kw's place: after its block's keyword or another keyword of that block. */
static int check_within(const pf_inp_kw *kw, const pf_kw_spec *ks, const pf_kw_spec *prev,
                        char *err, size_t errlen)
{
    if (!ks->within || (prev && (strcmp(prev->name, ks->within) == 0 ||
                                 (prev->within && strcmp(prev->within, ks->within) == 0))))
        return 0;
    pf_errbuf(err, errlen, "%s:%d: *%s belongs in a *%s block (after *%s or another of its "
              "keywords)", pf_inp_file(kw), pf_inp_line(kw), ks->name, ks->within, ks->within);
    return -1;
}

static int check_repeat(const pf_inp_kw *kw, const pf_kw_spec *ks, int count, char *err,
                        size_t errlen)
{
    int most = ks->repeat == PF_REPEAT_ANY ? INT_MAX : ks->repeat < 1 ? 1 : ks->repeat;
    if (count <= most)
        return 0;
    if (most == 1)
        pf_errbuf(err, errlen, "%s:%d: a second *%s block", pf_inp_file(kw), pf_inp_line(kw),
                  ks->name);
    else
        pf_errbuf(err, errlen, "%s:%d: more than %d *%s blocks", pf_inp_file(kw),
                  pf_inp_line(kw), most, ks->name);
    return -1;
}

int pf_schema_check(const pf_inp *inp, const pf_schema *s, char *err, size_t errlen)
{
    int nspec = schema_size(s), rc = 0;
    int *count = calloc((size_t)nspec + 1, sizeof *count);
    if (!count) {
        pf_errbuf(err, errlen, "%s: out of memory for the block counts of %d keywords (%zu "
                  "bytes)", pf_inp_name(inp), nspec, ((size_t)nspec + 1) * sizeof *count);
        return -1;
    }
    const pf_kw_spec *prev = NULL;
    for (int i = 0; rc == 0 && i < pf_inp_count(inp); i++) {
        const pf_inp_kw *kw = pf_inp_kw_at(inp, i);
        int ord;
        const pf_kw_spec *ks = schema_kw(s, pf_inp_keyword(kw), &ord);
        rc = !ks ? unknown_keyword(kw, s, err, errlen)
                 : check_within(kw, ks, prev, err, errlen) ||
                       check_repeat(kw, ks, ++count[ord], err, errlen) ||
                       check_params(kw, s, ks, err, errlen) || check_data(kw, ks, err, errlen);
        prev = ks;
    }
    for (int k = 0; rc == 0 && k < nspec; k++) {
        int ord;
        const pf_kw_spec *ks = schema_kw(s, schema_name(s, k), &ord);
        if (ks->required && count[k] == 0) {
            pf_errbuf(err, errlen, "%s: a %s needs a *%s block", pf_inp_name(inp), s->kind,
                      ks->name);
            rc = -1;
        }
    }
    free(count);
    return rc ? -1 : 0;
}

/* ---- getters ---------------------------------------------------------- */

/* The spec of kw's parameter `param` in p; NULL with an internal error. */
static const pf_param_spec *getter_spec(const pf_kw_piece *p, const pf_inp_kw *kw,
                                        const char *param, pf_param_type type, char *err,
                                        size_t errlen)
{
    const pf_kw_spec *ks = piece_kw(p, pf_inp_keyword(kw));
    const pf_param_spec *ps = ks ? param_spec(ks, param) : NULL;
    if (ps && ps->type == type)
        return ps;
    pf_errbuf(err, errlen, "%s:%d: internal error: the %s schema has no parameter %s of this "
              "type for *%s", pf_inp_file(kw), pf_inp_line(kw), p->name, param,
              pf_inp_keyword(kw));
    return NULL;
}

/* Parameter `param` checked: 1 given (value in *x), 0 absent with a
 * numeric default (in *x), 2 absent otherwise; -1 on error. */
static int getter_value(const pf_kw_piece *p, const pf_inp_kw *kw, const char *param,
                        pf_param_type type, double *x, char *err, size_t errlen)
{
    const pf_param_spec *ps = getter_spec(p, kw, param, type, err, errlen);
    if (!ps)
        return -1;
    const char *v = pf_inp_param(kw, param);
    if (v)
        return check_value(kw, ps, v, x, err, errlen) ? -1 : 1;
    if (ps->required)
        return missing(kw, ps, err, errlen);
    if (!ps->def)
        return 2;
    if (type == PF_PARAM_CHOICE) {
        for (int i = 0; ps->choices[i]; i++)
            if (strcasecmp(ps->def, ps->choices[i]) == 0) {
                *x = i;
                return 0;
            }
        return 2;
    }
    return pf_inp_number(ps->def, x) == 0 ? 0 : 2;
}

/* An INT or a CHOICE (its index) into *out. */
static int getter_int(const pf_kw_piece *p, const pf_inp_kw *kw, const char *param,
                      pf_param_type type, int *out, char *err, size_t errlen)
{
    double x;
    int rc = getter_value(p, kw, param, type, &x, err, errlen);
    if (rc == 0 || rc == 1)
        *out = (int)x;   /* integral and within int: check_value or the spec's own default */
    return rc < 0 ? -1 : 0;
}

int pf_kw_int(const pf_kw_piece *p, const pf_inp_kw *kw, const char *param, int *out,
              char *err, size_t errlen)
{
    return getter_int(p, kw, param, PF_PARAM_INT, out, err, errlen);
}

int pf_kw_real(const pf_kw_piece *p, const pf_inp_kw *kw, const char *param, double *out,
               char *err, size_t errlen)
{
    double x;
    int rc = getter_value(p, kw, param, PF_PARAM_REAL, &x, err, errlen);
    if (rc == 0 || rc == 1)
        *out = x;
    return rc < 0 ? -1 : 0;
}

int pf_kw_choice(const pf_kw_piece *p, const pf_inp_kw *kw, const char *param, int *out,
                 char *err, size_t errlen)
{
    return getter_int(p, kw, param, PF_PARAM_CHOICE, out, err, errlen);
}

int pf_kw_string(const pf_kw_piece *p, const pf_inp_kw *kw, const char *param,
                 const char **out, char *err, size_t errlen)
{
    const pf_param_spec *ps = getter_spec(p, kw, param, PF_PARAM_STRING, err, errlen);
    double x;
    if (!ps)
        return -1;
    const char *v = pf_inp_param(kw, param);
    if (v ? check_value(kw, ps, v, &x, err, errlen) : ps->required && missing(kw, ps, err, errlen))
        return -1;
    *out = v ? v : ps->def;
    return 0;
}

int pf_kw_flag(const pf_kw_piece *p, const pf_inp_kw *kw, const char *param, int *on,
               char *err, size_t errlen)
{
    double x;
    int rc = getter_value(p, kw, param, PF_PARAM_FLAG, &x, err, errlen);
    *on = rc == 1;
    return rc < 0 ? -1 : 0;
}

int pf_kw_int_in(const pf_inp_kw *kw, const char *param, int min, int max, int *out,
                 char *err, size_t errlen)
{
    const char *v = pf_inp_param(kw, param);
    pf_param_spec ps = {.name = param, .type = PF_PARAM_INT, .min = min, .max = max};
    double x;
    if (!v)
        return 0;
    return check_value(kw, &ps, v, &x, err, errlen) ? -1 : (*out = (int)x, 0);
}

int pf_kw_data_int(const pf_inp_kw *kw, int line, int field, int min, int max,
                   const char *what, int *out, char *err, size_t errlen)
{
    double x;
    const char *f = pf_inp_data_field(kw, line, field);
    if (pf_inp_data_double(kw, line, field, &x, err, errlen))
        return -1;
    if (pf_case_int(x, min, max, out) == 0)
        return 0;
    pf_errbuf(err, errlen, "%s:%d: *%s %s %s is %s [%d, %d]", pf_inp_data_file(kw, line),
              pf_inp_data_lineno(kw, line), pf_inp_keyword(kw), what, f[0] ? f : "(blank)",
              x == floor(x) ? "out of range" : "not an integer in", min, max);
    return -1;
}

/* ---- the markdown reference ------------------------------------------- */

/* GitHub's anchor of a heading: lower case, blanks to '-', punctuation dropped. */
static void anchor(const char *h, char *buf, size_t n)
{
    size_t k = 0;
    for (; *h && k + 1 < n; h++) {
        unsigned char c = (unsigned char)*h;
        if (isalnum(c) || c == '_' || c == '-')
            buf[k++] = (char)tolower(c);
        else if (c == ' ')
            buf[k++] = '-';
    }
    buf[k] = '\0';
}

/* Table cell text: '|' would end the cell. */
static void cell(FILE *f, const char *s)
{
    for (; s && *s; s++) {
        if (*s == '|')
            fputc('\\', f);
        fputc(*s, f);
    }
}

static void value_text(const pf_param_spec *ps, char *buf, size_t n)
{
    char r[96] = "";
    if (has_range(ps) && ps->type != PF_PARAM_STRING) {
        r[0] = ' ';
        range_text(ps, r + 1, sizeof r - 1);
    }
    if (ps->type == PF_PARAM_INT) {
        snprintf(buf, n, "integer%s", r);
    } else if (ps->type == PF_PARAM_REAL) {
        snprintf(buf, n, "real%s", r);
    } else if (ps->type == PF_PARAM_FLAG) {
        snprintf(buf, n, "flag");
    } else if (ps->type == PF_PARAM_STRING) {
        if (has_range(ps))
            snprintf(buf, n, "text, %.15g to %.15g characters", ps->min, ps->max);
        else
            snprintf(buf, n, "text");
    } else {
        choices_text(ps, buf, n);
    }
}

static void keyword_text(const pf_kw_spec *ks, char *buf, size_t n)
{
    static const char *const data[] = {"no data lines", "one data line", "none or one data line",
                                       "data lines"};
    char count[48];
    if (ks->repeat == PF_REPEAT_ANY)
        snprintf(count, sizeof count, "any number");
    else if (ks->repeat > 1)
        snprintf(count, sizeof count, "at most %d", ks->repeat);
    else
        snprintf(count, sizeof count, "once");
    char within[128] = "";
    if (ks->within)
        snprintf(within, sizeof within, ", in a `*%s` block", ks->within);
    int cols = ks->data != PF_DATA_NONE && ks->columns;
    snprintf(buf, n, "%s%s%s; %s%s%s", ks->required ? "required, " : "", count, within,
             data[ks->data], cols ? ": " : "", cols ? ks->columns : "");
}

static void print_piece(FILE *f, const pf_kw_piece *p)
{
    char buf[512];
    fprintf(f, "### %s\n\n%s\n\n", p->name, p->meaning);
    fprintf(f, "| keyword, parameter | value | default | meaning |\n|---|---|---|---|\n");
    for (const pf_kw_spec *ks = p->kws; ks->name; ks++) {
        keyword_text(ks, buf, sizeof buf);
        fprintf(f, "| **`*%s`** | ", ks->name);
        cell(f, buf);
        fprintf(f, " | | ");
        cell(f, ks->meaning);
        fprintf(f, " |\n");
        for (int t = 0; ks->params && ks->params[t]; t++)
            for (const pf_param_spec *ps = ks->params[t]; ps->name; ps++) {
                value_text(ps, buf, sizeof buf);
                fprintf(f, "| `%s%s` | ", ps->name, ps->type == PF_PARAM_FLAG ? "" : "=");
                cell(f, buf);
                fprintf(f, " | ");
                cell(f, ps->required ? "required" : ps->def);
                fprintf(f, " | ");
                cell(f, ps->meaning);
                fprintf(f, " |\n");
            }
    }
    fprintf(f, "\n");
}

static int used_before(const pf_schema *const *s, int n, const pf_kw_piece *p)
{
    for (int i = 0; i < n; i++)
        for (int j = 0; s[i]->pieces[j]; j++)
            if (s[i]->pieces[j] == p)
                return 1;
    return 0;
}

void pf_schema_markdown(FILE *f, const pf_schema *const *s, int n)
{
    char a[128];
    fprintf(f, "| command | case file | keywords |\n|---|---|---|\n");
    for (int i = 0; i < n; i++) {
        fprintf(f, "| `plyform %s`%s%s | ", s[i]->command, s[i]->variant ? ", " : "",
                s[i]->variant ? s[i]->variant : "");
        cell(f, s[i]->summary);
        fprintf(f, " |");
        for (int j = 0; s[i]->pieces[j]; j++) {
            anchor(s[i]->pieces[j]->name, a, sizeof a);
            fprintf(f, "%s [%s](#%s)", j ? "," : "", s[i]->pieces[j]->name, a);
        }
        fprintf(f, " |\n");
    }
    fprintf(f, "\n");
    for (int i = 0; i < n; i++)
        for (int j = 0; s[i]->pieces[j]; j++) {
            const pf_kw_piece *p = s[i]->pieces[j];
            int seen = used_before(s, i, p);
            for (int k = 0; k < j && !seen; k++)
                seen = s[i]->pieces[k] == p;
            if (!seen)
                print_piece(f, p);
        }
}

/* ---- the fuzzing dictionary ---- */

typedef struct {
    char (*w)[96];
    int n, cap;
} words;

static int add_word(words *l, const char *pre, const char *name, const char *post)
{
    if (l->n == l->cap) {
        int cap = l->cap ? 2 * l->cap : 512;
        char (*w)[96] = realloc(l->w, (size_t)cap * sizeof *w);
        if (!w)
            return -1;
        l->w = w, l->cap = cap;
    }
    snprintf(l->w[l->n++], sizeof l->w[0], "\"%s%s%s\"", pre, name, post);
    return 0;
}

static int add_piece_words(words *l, const pf_kw_piece *p)
{
    int rc = 0;
    for (const pf_kw_spec *ks = p->kws; ks->name && !rc; ks++) {
        rc = add_word(l, "*", ks->name, "");
        for (int t = 0; ks->params && ks->params[t]; t++)
            for (const pf_param_spec *ps = ks->params[t]; ps->name && !rc; ps++) {
                rc = add_word(l, "", ps->name, ps->type == PF_PARAM_FLAG ? "" : "=");
                for (int c = 0; ps->choices && ps->choices[c] && !rc; c++)
                    rc = add_word(l, "", ps->choices[c], "");
            }
    }
    return rc;
}

static int cmp_word(const void *a, const void *b)
{
    return strcmp(a, b);
}

int pf_schema_dict(FILE *f, const pf_schema *const *s, int n)
{
    words l = {NULL, 0, 0};
    int rc = 0;
    for (int i = 0; i < n && !rc; i++)
        for (int j = 0; s[i]->pieces[j] && !rc; j++)
            rc = add_piece_words(&l, s[i]->pieces[j]);
    if (!rc) {
        qsort(l.w, (size_t)l.n, sizeof l.w[0], cmp_word);
        for (int k = 0; k < l.n; k++)
            if (k == 0 || strcmp(l.w[k], l.w[k - 1]) != 0)
                fprintf(f, "%s\n", l.w[k]);
    }
    free(l.w);
    return rc;
}
