/* Abaqus keyword-syntax reader: see inp.h for the syntax accepted.
 *
 * The whole file is read into memory at once (case files are small) so that
 * every accessor is a lookup and every block can point back to its line. */
#include "driver/cases/inp.h"

#include "driver/io/errbuf.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    char *buf;        /* the line's text, commas replaced by NULs */
    char **fields;    /* pointers into buf, trimmed */
    int nfields;
    int line;
} inp_data;

struct pf_inp_kw {
    char *name;       /* upper case, blanks normalised, no '*' */
    const char *file; /* owned by the pf_inp */
    int line;
    int index;
    int nparams;
    char **pnames;    /* upper case */
    char **pvalues;   /* "" for a flag */
    int ndata, capdata;
    inp_data *data;
};

struct pf_inp {
    char *file;
    int n, cap;
    pf_inp_kw *kw;
};

/* The reader's state while it goes through one stream. */
typedef struct {
    FILE *fp;
    const char *file;
    int lineno;       /* number of the line in `line` */
    char *line;       /* the line read, without its terminator, NUL-ended */
    size_t linecap;
    size_t len;
    int pushed;       /* `line` was looked at and handed back */
    long total;       /* bytes read so far, against PF_INP_FILE_MAX */
} inp_reader;

typedef enum { LINE_BLANK, LINE_COMMENT, LINE_KEYWORD, LINE_DATA } line_kind;


static int is_blank(char c)
{
    return c == ' ' || c == '\t';
}

/* Trims blanks in place, returns the start. */
static char *trim(char *s)
{
    while (is_blank(*s))
        s++;
    size_t n = strlen(s);
    while (n > 0 && is_blank(s[n - 1]))
        s[--n] = '\0';
    return s;
}

/* A keyword or parameter name as stored: upper case, trimmed, one blank
 * between words.  Returns a malloc'ed string or NULL (out of memory). */
static char *normalise_name(const char *s)
{
    char *out = malloc(strlen(s) + 1);
    if (out == NULL)
        return NULL;
    size_t k = 0;
    int gap = 0;
    for (; *s; s++) {
        if (is_blank(*s)) {
            gap = 1;
            continue;
        }
        if (gap && k > 0)
            out[k++] = ' ';
        gap = 0;
        out[k++] = (char)toupper((unsigned char)*s);
    }
    out[k] = '\0';
    return out;
}

/* Compares a stored (normalised) name with a caller's, normalised on the
 * fly so that lookups follow the file's own case and blank rules; a leading
 * '*' in the caller's name is ignored. */
static int name_matches(const char *stored, const char *q)
{
    while (is_blank(*q))
        q++;
    if (*q == '*')
        q++;
    while (is_blank(*q))
        q++;
    const char *s = stored;
    while (*q) {
        if (is_blank(*q)) {
            while (is_blank(*q))
                q++;
            if (*q == '\0')
                break;
            if (*s != ' ')
                return 0;
            s++;
            continue;
        }
        if (toupper((unsigned char)*q) != (unsigned char)*s)
            return 0;
        q++;
        s++;
    }
    return *s == '\0';
}

/* ---- numbers ---------------------------------------------------------- */

int pf_inp_number(const char *s, double *out)
{
    /* Check the Fortran syntax first: strtod alone would also take hex,
     * "inf", "nan" and leading blanks, and would stop at a 'D' exponent. */
    size_t i = 0, ndig = 0;
    if (s[i] == '+' || s[i] == '-')
        i++;
    while (isdigit((unsigned char)s[i])) {
        i++;
        ndig++;
    }
    if (s[i] == '.') {
        i++;
        while (isdigit((unsigned char)s[i])) {
            i++;
            ndig++;
        }
    }
    if (ndig == 0)
        return -1;
    if (s[i] == 'e' || s[i] == 'E' || s[i] == 'd' || s[i] == 'D') {
        i++;
        if (s[i] == '+' || s[i] == '-')
            i++;
        size_t nexp = 0;
        while (isdigit((unsigned char)s[i])) {
            i++;
            nexp++;
        }
        if (nexp == 0)
            return -1;
    }
    if (s[i] != '\0')
        return -1;

    /* strtod wants 'e' and the locale's decimal point (the host never calls
     * setlocale, but a program linking the library might). */
    char small[64];
    char *buf = i < sizeof small ? small : malloc(i + 1);
    if (buf == NULL)
        return PF_INP_NOMEM;
    const char *dp = localeconv()->decimal_point;
    char point = (dp != NULL && dp[0] != '\0' && dp[1] == '\0') ? dp[0] : '.';
    for (size_t k = 0; k < i; k++) {
        char c = s[k];
        buf[k] = (c == 'd' || c == 'D') ? 'e' : (c == '.' ? point : c);
    }
    buf[i] = '\0';
    char *end;
    errno = 0;
    double v = strtod(buf, &end);
    int ok = end == buf + i && !(errno == ERANGE && isinf(v));
    if (buf != small)
        free(buf);
    if (!ok)
        return -1;
    *out = v;   /* an underflow to a subnormal or zero is a fine value */
    return 0;
}

/* ---- building the structure ------------------------------------------ */

static void kw_clear(pf_inp_kw *kw)
{
    free(kw->name);
    for (int i = 0; i < kw->nparams; i++) {
        free(kw->pnames[i]);
        free(kw->pvalues[i]);
    }
    free(kw->pnames);
    free(kw->pvalues);
    for (int i = 0; i < kw->ndata; i++) {
        free(kw->data[i].buf);
        free(kw->data[i].fields);
    }
    free(kw->data);
}

void pf_inp_free(pf_inp *inp)
{
    if (inp == NULL)
        return;
    for (int i = 0; i < inp->n; i++)
        kw_clear(&inp->kw[i]);
    free(inp->kw);
    free(inp->file);
    free(inp);
}

static pf_inp *inp_new(const char *name, char *err, size_t errlen)
{
    pf_inp *inp = calloc(1, sizeof *inp);
    if (inp != NULL && (inp->file = strdup(name)) == NULL) {
        free(inp);
        inp = NULL;
    }
    if (inp == NULL)
        pf_errbuf(err, errlen, "%s: out of memory for the file's record (%zu bytes)", name,
                  sizeof *inp + strlen(name) + 1);
    return inp;
}

/* "file:line: out of memory for <what> (<bytes> bytes)". */
static int fail_oom(const inp_reader *r, int line, const char *what, size_t bytes, char *err,
                    size_t errlen)
{
    pf_errbuf(err, errlen, "%s:%d: out of memory for %s (%zu bytes)", r->file, line, what,
              bytes);
    return -1;
}

/* Appends an empty block for the keyword line at `line`; NULL when out of
 * memory. */
static pf_inp_kw *inp_add_kw(const inp_reader *r, pf_inp *inp, int line, char *err,
                             size_t errlen)
{
    if (inp->n == inp->cap) {
        size_t cap = inp->cap ? 2 * (size_t)inp->cap : 16;
        pf_inp_kw *kw = cap > INT_MAX ? NULL : realloc(inp->kw, cap * sizeof *kw);
        if (kw == NULL) {
            fail_oom(r, line, "the list of keyword blocks", cap * sizeof *kw, err, errlen);
            return NULL;
        }
        inp->kw = kw;
        inp->cap = (int)cap;
    }
    pf_inp_kw *kw = &inp->kw[inp->n];
    memset(kw, 0, sizeof *kw);
    kw->file = inp->file;
    kw->line = line;
    kw->index = inp->n;
    inp->n++;
    return kw;
}

/* Splits the text of a keyword line (after the '*', continuations joined)
 * into the block's name and parameters. */
static int parse_keyword(const inp_reader *r, pf_inp_kw *kw, char *text, char *err,
                         size_t errlen)
{
    int nitems = 1;
    for (const char *p = text; *p; p++)
        nitems += *p == ',';
    char **items = malloc((size_t)nitems * sizeof *items);
    if (items == NULL)
        return fail_oom(r, kw->line, "the items of a keyword line",
                        (size_t)nitems * sizeof *items, err, errlen);
    int k = 0;
    char *p = text;
    items[k++] = p;
    for (; *p; p++)
        if (*p == ',') {
            *p = '\0';
            items[k++] = p + 1;
        }
    for (int i = 0; i < nitems; i++)
        items[i] = trim(items[i]);
    /* One trailing comma is allowed, as on data lines. */
    if (nitems > 1 && items[nitems - 1][0] == '\0')
        nitems--;

    int rc = -1;
    kw->name = normalise_name(items[0]);
    if (kw->name == NULL) {
        fail_oom(r, kw->line, "a keyword name", strlen(items[0]) + 1, err, errlen);
        goto done;
    }
    if (kw->name[0] == '\0') {
        pf_errbuf(err, errlen, "%s:%d: keyword line without a keyword", r->file, kw->line);
        goto done;
    }
    if (strcmp(kw->name, "INCLUDE") == 0) {
        pf_errbuf(err, errlen, "%s:%d: *INCLUDE is not supported: paste the included file in its place",
               r->file, kw->line);
        goto done;
    }
    if (nitems > 1) {
        kw->pnames = calloc((size_t)(nitems - 1), sizeof *kw->pnames);
        kw->pvalues = calloc((size_t)(nitems - 1), sizeof *kw->pvalues);
        if (kw->pnames == NULL || kw->pvalues == NULL) {
            fail_oom(r, kw->line, "the parameters of a keyword",
                     2 * (size_t)(nitems - 1) * sizeof *kw->pnames, err, errlen);
            goto done;
        }
    }
    for (int i = 1; i < nitems; i++) {
        char *item = items[i];
        if (item[0] == '\0') {
            pf_errbuf(err, errlen, "%s:%d: empty parameter in *%s", r->file, kw->line, kw->name);
            goto done;
        }
        char *eq = strchr(item, '=');
        const char *value = "";
        if (eq != NULL) {
            *eq = '\0';
            value = trim(eq + 1);
        }
        char *pname = normalise_name(item);
        if (pname == NULL) {
            fail_oom(r, kw->line, "a parameter name", strlen(item) + 1, err, errlen);
            goto done;
        }
        if (pname[0] == '\0') {
            free(pname);
            pf_errbuf(err, errlen, "%s:%d: parameter without a name in *%s", r->file, kw->line,
                   kw->name);
            goto done;
        }
        for (int j = 0; j < kw->nparams; j++)
            if (strcmp(kw->pnames[j], pname) == 0) {
                pf_errbuf(err, errlen, "%s:%d: parameter %s given twice in *%s", r->file,
                       kw->line, pname, kw->name);
                free(pname);
                goto done;
            }
        char *pvalue = strdup(value);
        if (pvalue == NULL) {
            free(pname);
            fail_oom(r, kw->line, "a parameter value", strlen(value) + 1, err, errlen);
            goto done;
        }
        kw->pnames[kw->nparams] = pname;
        kw->pvalues[kw->nparams] = pvalue;
        kw->nparams++;
    }
    rc = 0;
done:
    free(items);
    return rc;
}

static int parse_data(const inp_reader *r, pf_inp_kw *kw, const char *text, char *err,
                      size_t errlen)
{
    if (kw->ndata == kw->capdata) {
        size_t cap = kw->capdata ? 2 * (size_t)kw->capdata : 4;
        inp_data *d = cap > INT_MAX ? NULL : realloc(kw->data, cap * sizeof *d);
        if (d == NULL)
            return fail_oom(r, r->lineno, "the data lines of a keyword", cap * sizeof *d, err,
                            errlen);
        kw->data = d;
        kw->capdata = (int)cap;
    }
    inp_data *d = &kw->data[kw->ndata];
    d->line = r->lineno;
    d->buf = strdup(text);
    if (d->buf == NULL)
        return fail_oom(r, r->lineno, "a data line", strlen(text) + 1, err, errlen);
    int n = 1;
    for (const char *p = d->buf; *p; p++)
        n += *p == ',';
    d->fields = malloc((size_t)n * sizeof *d->fields);
    if (d->fields == NULL) {
        free(d->buf);
        return fail_oom(r, r->lineno, "the fields of a data line",
                        (size_t)n * sizeof *d->fields, err, errlen);
    }
    int k = 0;
    char *p = d->buf;
    d->fields[k++] = p;
    for (; *p; p++)
        if (*p == ',') {
            *p = '\0';
            d->fields[k++] = p + 1;
        }
    for (int i = 0; i < n; i++)
        d->fields[i] = trim(d->fields[i]);
    if (n > 1 && d->fields[n - 1][0] == '\0')
        n--;   /* the trailing comma Abaqus allows */
    d->nfields = n;
    kw->ndata++;
    return 0;
}

/* ---- reading lines ---------------------------------------------------- */

/* Appends c to the line being read (line r->lineno + 1), growing it; -1
 * when out of memory. */
static int line_put(inp_reader *r, char c, char *err, size_t errlen)
{
    if (r->len + 1 >= r->linecap) {
        size_t cap = r->linecap ? 2 * r->linecap : 512;
        char *l = realloc(r->line, cap);
        if (l == NULL)
            return fail_oom(r, r->lineno + 1, "the line", cap, err, errlen);
        r->line = l;
        r->linecap = cap;
    }
    r->line[r->len++] = c;
    return 0;
}

/* 1: a line is in r->line, 0: end of file, -1: error.  Byte by byte, so
 * that a stream without newlines (/dev/zero) stops at its first NUL or at
 * the file cap instead of growing one line without bound. */
static int next_line(inp_reader *r, char *err, size_t errlen)
{
    if (r->pushed) {
        r->pushed = 0;
        return 1;
    }
    int c;
    r->len = 0;
    errno = 0;
    while ((c = getc(r->fp)) != EOF && c != '\n') {
        if (c == '\0') {
            pf_errbuf(err, errlen, "%s:%d: NUL byte in line (not a text file?)", r->file,
                      r->lineno + 1);
            return -1;
        }
        if (++r->total > PF_INP_FILE_MAX) {
            pf_errbuf(err, errlen, "%s:%d: the file is larger than %d MiB (PF_INP_FILE_MAX, "
                      "the case-file cap)", r->file, r->lineno + 1, PF_INP_FILE_MAX >> 20);
            return -1;
        }
        if (line_put(r, (char)c, err, errlen) != 0)
            return -1;
    }
    if (c == EOF && ferror(r->fp)) {
        pf_errbuf(err, errlen, "%s:%d: read error: %s", r->file, r->lineno + 1,
                  strerror(errno ? errno : EIO));
        return -1;
    }
    if (c == EOF && r->len == 0)
        return 0;
    r->total += c == '\n';
    /* LF or CRLF: files edited on Windows read the same. */
    if (r->len > 0 && r->line[r->len - 1] == '\r')
        r->len--;
    if (line_put(r, '\0', err, errlen) != 0)
        return -1;
    r->len--;
    r->lineno++;
    return 1;
}

static line_kind classify(const char *line, const char **start)
{
    while (is_blank(*line))
        line++;
    *start = line;
    if (*line == '\0')
        return LINE_BLANK;
    if (line[0] == '*')
        return line[1] == '*' ? LINE_COMMENT : LINE_KEYWORD;
    return LINE_DATA;
}

static int check_length(const inp_reader *r, char *err, size_t errlen)
{
    if (r->len > PF_INP_LINE_MAX) {
        pf_errbuf(err, errlen, "%s:%d: line longer than %d characters", r->file, r->lineno,
               PF_INP_LINE_MAX);
        return -1;
    }
    return 0;
}

static int ends_with_comma(const char *s)
{
    size_t n = strlen(s);
    while (n > 0 && is_blank(s[n - 1]))
        n--;
    return n > 0 && s[n - 1] == ',';
}

/* Reads a keyword line and its continuation lines into a malloc'ed string
 * (without the '*'). */
static int read_keyword_text(inp_reader *r, const char *start, char **text, char *err,
                             size_t errlen)
{
    size_t len = strlen(start + 1);
    char *t = malloc(len + 1);
    if (t == NULL)
        return fail_oom(r, r->lineno, "a keyword line", len + 1, err, errlen);
    memcpy(t, start + 1, len + 1);
    while (ends_with_comma(t)) {
        int rc;
        const char *s = NULL;
        line_kind kind;
        do {
            rc = next_line(r, err, errlen);
            kind = rc == 1 ? classify(r->line, &s) : LINE_BLANK;
        } while (rc == 1 && (kind == LINE_BLANK || kind == LINE_COMMENT));
        if (rc < 0) {
            free(t);
            return -1;
        }
        if (rc == 0)
            break;
        if (kind == LINE_KEYWORD) {
            r->pushed = 1;   /* a new keyword, not a continuation */
            break;
        }
        if (check_length(r, err, errlen) != 0) {
            free(t);
            return -1;
        }
        size_t add = strlen(s);
        char *u = realloc(t, len + add + 1);
        if (u == NULL) {
            free(t);
            return fail_oom(r, r->lineno, "a keyword line and its continuations",
                            len + add + 1, err, errlen);
        }
        t = u;
        memcpy(t + len, s, add + 1);
        len += add;
    }
    *text = t;
    return 0;
}

static pf_inp *read_stream(FILE *fp, const char *name, char *err, size_t errlen)
{
    inp_reader r = {fp, name, 0, NULL, 0, 0, 0, 0};
    pf_inp *inp = inp_new(name, err, errlen);
    if (inp == NULL)
        return NULL;
    r.file = inp->file;
    pf_inp_kw *cur = NULL;
    int rc;
    while ((rc = next_line(&r, err, errlen)) == 1) {
        const char *start;
        line_kind kind = classify(r.line, &start);
        if (kind == LINE_BLANK || kind == LINE_COMMENT)
            continue;
        if (check_length(&r, err, errlen) != 0)
            goto fail;
        if (kind == LINE_KEYWORD) {
            int line = r.lineno;
            char *text;
            if (read_keyword_text(&r, start, &text, err, errlen) != 0)
                goto fail;
            cur = inp_add_kw(&r, inp, line, err, errlen);
            if (cur == NULL) {
                free(text);
                goto fail;
            }
            int prc = parse_keyword(&r, cur, text, err, errlen);
            free(text);
            if (prc != 0)
                goto fail;
        } else {
            if (cur == NULL) {
                pf_errbuf(err, errlen, "%s:%d: data line before any keyword", r.file, r.lineno);
                goto fail;
            }
            if (parse_data(&r, cur, start, err, errlen) != 0)
                goto fail;
        }
    }
    if (rc < 0)
        goto fail;
    free(r.line);
    return inp;
fail:
    free(r.line);
    pf_inp_free(inp);
    return NULL;
}

pf_inp *pf_inp_read(const char *path, char *err, size_t errlen)
{
    FILE *fp = fopen(path, "r");
    if (fp == NULL) {
        pf_errbuf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return NULL;
    }
    pf_inp *inp = read_stream(fp, path, err, errlen);
    if (fclose(fp) != 0 && inp != NULL) {
        pf_errbuf(err, errlen, "%s: cannot close: %s", path, strerror(errno));
        pf_inp_free(inp);
        return NULL;
    }
    return inp;
}

pf_inp *pf_inp_read_string(const char *text, const char *name, char *err, size_t errlen)
{
    size_t len = strlen(text);
    if (len == 0)   /* fmemopen may refuse a zero size */
        return inp_new(name, err, errlen);
    FILE *fp = fmemopen((void *)text, len, "r");
    if (fp == NULL) {
        pf_errbuf(err, errlen, "%s: cannot read string: %s", name, strerror(errno));
        return NULL;
    }
    pf_inp *inp = read_stream(fp, name, err, errlen);
    fclose(fp);   /* nothing was written, so nothing can fail to flush */
    return inp;
}

/* ---- access ----------------------------------------------------------- */

int pf_inp_count(const pf_inp *inp)
{
    return inp->n;
}

const char *pf_inp_name(const pf_inp *inp)
{
    return inp->file;
}

const pf_inp_kw *pf_inp_kw_at(const pf_inp *inp, int i)
{
    return (i >= 0 && i < inp->n) ? &inp->kw[i] : NULL;
}

int pf_inp_find(const pf_inp *inp, const char *name, int after)
{
    for (int i = after < 0 ? 0 : after + 1; i < inp->n; i++)
        if (name_matches(inp->kw[i].name, name))
            return i;
    return -1;
}

const char *pf_inp_keyword(const pf_inp_kw *kw)
{
    return kw->name;
}

int pf_inp_index(const pf_inp_kw *kw)
{
    return kw->index;
}

const char *pf_inp_file(const pf_inp_kw *kw)
{
    return kw->file;
}

int pf_inp_line(const pf_inp_kw *kw)
{
    return kw->line;
}

int pf_inp_nparams(const pf_inp_kw *kw)
{
    return kw->nparams;
}

const char *pf_inp_param_name(const pf_inp_kw *kw, int i)
{
    return (i >= 0 && i < kw->nparams) ? kw->pnames[i] : NULL;
}

const char *pf_inp_param_value(const pf_inp_kw *kw, int i)
{
    return (i >= 0 && i < kw->nparams) ? kw->pvalues[i] : NULL;
}

static int find_param(const pf_inp_kw *kw, const char *name)
{
    for (int i = 0; i < kw->nparams; i++)
        if (name_matches(kw->pnames[i], name))
            return i;
    return -1;
}

const char *pf_inp_param(const pf_inp_kw *kw, const char *name)
{
    int i = find_param(kw, name);
    return i < 0 ? NULL : kw->pvalues[i];
}

int pf_inp_data_lines(const pf_inp_kw *kw)
{
    return kw->ndata;
}

int pf_inp_data_fields(const pf_inp_kw *kw, int line)
{
    return (line >= 0 && line < kw->ndata) ? kw->data[line].nfields : 0;
}

const char *pf_inp_data_field(const pf_inp_kw *kw, int line, int field)
{
    if (line < 0 || line >= kw->ndata || field < 0 || field >= kw->data[line].nfields)
        return NULL;
    return kw->data[line].fields[field];
}

const char *pf_inp_data_file(const pf_inp_kw *kw, int line)
{
    return (line >= 0 && line < kw->ndata) ? kw->file : NULL;
}

int pf_inp_data_lineno(const pf_inp_kw *kw, int line)
{
    return (line >= 0 && line < kw->ndata) ? kw->data[line].line : 0;
}

int pf_inp_data_double(const pf_inp_kw *kw, int line, int field, double *out, char *err,
                       size_t errlen)
{
    const char *f = pf_inp_data_field(kw, line, field);
    if (f == NULL) {
        pf_errbuf(err, errlen, "%s:%d: *%s has no data field %d on data line %d", kw->file,
               kw->line, kw->name, field + 1, line + 1);
        return -1;
    }
    if (f[0] == '\0') {
        *out = 0.0;
        return 0;
    }
    int rc = pf_inp_number(f, out);
    if (rc == PF_INP_NOMEM) {
        pf_errbuf(err, errlen, "%s:%d: field %d: out of memory reading a %zu-character number",
                  kw->file, kw->data[line].line, field + 1, strlen(f));
        return -1;
    }
    if (rc != 0) {
        pf_errbuf(err, errlen, "%s:%d: field %d '%s' is not a number", kw->file,
               kw->data[line].line, field + 1, f);
        return -1;
    }
    return 0;
}

int pf_inp_data_doubles(const pf_inp_kw *kw, double **vals, int *n, char *err,
                        size_t errlen)
{
    *vals = NULL;
    *n = 0;
    size_t total = 0;
    for (int i = 0; i < kw->ndata; i++)
        total += (size_t)kw->data[i].nfields;
    if (total == 0)
        return 0;
    if (total > INT_MAX) {
        pf_errbuf(err, errlen, "%s:%d: too many data fields in *%s", kw->file, kw->line,
               kw->name);
        return -1;
    }
    double *v = malloc(total * sizeof *v);
    if (v == NULL) {
        pf_errbuf(err, errlen, "%s:%d: out of memory for the %zu values of *%s (%zu bytes)",
                  kw->file, kw->line, total, kw->name, total * sizeof *v);
        return -1;
    }
    size_t k = 0;
    for (int i = 0; i < kw->ndata; i++)
        for (int j = 0; j < kw->data[i].nfields; j++)
            if (pf_inp_data_double(kw, i, j, &v[k++], err, errlen) != 0) {
                free(v);
                return -1;
            }
    *vals = v;
    *n = (int)total;
    return 0;
}
