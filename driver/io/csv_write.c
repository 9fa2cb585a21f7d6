/* Atomic CSV output: see csv_write.h. */
#include "driver/io/csv_write.h"

#include "driver/io/errbuf.h"

#include <errno.h>
#include <locale.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct pf_csv {
    pf_outset *own;    /* the set of one of pf_csv_open; NULL in a caller's set */
    pf_outfile *file;
    FILE *fp;
    locale_t cloc;     /* "C" numerics for our own formatting */
    int ncols;         /* 0 until the header is written */
    char **names;
    long nrows;
    int failed;
    char err[512];
};

/* Keeps the first error only: the later ones are usually its consequences. */
__attribute__((format(printf, 2, 3)))
static int csv_fail(pf_csv *csv, const char *fmt, ...)
{
    if (csv->failed)
        return -1;
    csv->failed = 1;
    va_list ap;
    va_start(ap, fmt);
    pf_errbuf_culprit(csv->err, sizeof csv->err, pf_outfile_name(csv->file), fmt, ap);
    va_end(ap);
    pf_outfile_fail(csv->file, csv->err);   /* so that no set publishes it */
    return -1;
}

static void csv_free(pf_csv *csv)
{
    if (csv->names != NULL)
        for (int i = 0; i < csv->ncols; i++)
            free(csv->names[i]);
    free(csv->names);
    if (csv->cloc != (locale_t)0)
        freelocale(csv->cloc);
    free(csv);
}

pf_csv *pf_csv_open_in(pf_outset *s, const char *path, char *err, size_t errlen)
{
    pf_csv *csv = calloc(1, sizeof *csv);
    if (csv == NULL) {
        pf_errbuf(err, errlen, "%s: out of memory", path ? path : "stdout");
        return NULL;
    }
    csv->cloc = newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
    if (csv->cloc == (locale_t)0) {
        pf_errbuf(err, errlen, "%s: cannot create the C locale: %s", path ? path : "stdout",
                  strerror(errno));
        csv_free(csv);
        return NULL;
    }
    if (!(csv->file = pf_outset_open(s, path, err, errlen))) {
        csv_free(csv);
        return NULL;
    }
    csv->fp = pf_outfile_fp(csv->file);
    return csv;
}

pf_csv *pf_csv_open(const char *path, char *err, size_t errlen)
{
    pf_outset *s = pf_outset_new(err, errlen);
    pf_csv *csv = s ? pf_csv_open_in(s, path, err, errlen) : NULL;
    if (csv)
        csv->own = s;
    else
        pf_outset_discard(s);
    return csv;
}

const char *pf_csv_error(const pf_csv *csv)
{
    return csv->failed ? csv->err : "";
}

static int csv_put(pf_csv *csv, const char *s)
{
    if (fputs(s, csv->fp) == EOF)
        return csv_fail(csv, "write error: %s", strerror(errno));
    return 0;
}

int pf_csv_comment(pf_csv *csv, const char *text)
{
    if (csv->failed)
        return -1;
    if (csv->ncols > 0)
        return csv_fail(csv, "comment '%s' after the header", text);
    const char *p = text;
    for (;;) {
        size_t n = strcspn(p, "\n");
        size_t m = (n > 0 && p[n - 1] == '\r') ? n - 1 : n;
        if (fprintf(csv->fp, m ? "# %.*s\n" : "#%.*s\n", (int)m, p) < 0)
            return csv_fail(csv, "write error: %s", strerror(errno));
        if (p[n] == '\0')
            break;
        p += n + 1;
    }
    return 0;
}

int pf_csv_header(pf_csv *csv, int ncols, const char *const *names)
{
    if (csv->failed)
        return -1;
    if (csv->ncols > 0)
        return csv_fail(csv, "header written twice");
    if (ncols <= 0)
        return csv_fail(csv, "header with %d columns", ncols);
    for (int i = 0; i < ncols; i++) {
        if (names[i] == NULL || names[i][0] == '\0')
            return csv_fail(csv, "column %d has no name", i + 1);
        if (strpbrk(names[i], ",\"\r\n") != NULL)
            return csv_fail(csv, "column name '%s' holds a comma, quote or line break",
                            names[i]);
        for (int j = 0; j < i; j++)
            if (strcmp(names[i], names[j]) == 0)
                return csv_fail(csv, "column name '%s' given twice", names[i]);
    }
    csv->names = calloc((size_t)ncols, sizeof *csv->names);
    if (csv->names == NULL)
        return csv_fail(csv, "out of memory for the names of %d columns (%zu bytes)", ncols,
                        (size_t)ncols * sizeof *csv->names);
    /* ncols is set only once names[] is complete, so csv_free stays right. */
    for (int i = 0; i < ncols; i++) {
        csv->names[i] = strdup(names[i]);
        if (csv->names[i] == NULL) {
            for (int j = 0; j < i; j++)
                free(csv->names[j]);
            free(csv->names);
            csv->names = NULL;
            return csv_fail(csv, "out of memory for column %d's name '%s'", i + 1, names[i]);
        }
    }
    csv->ncols = ncols;
    for (int i = 0; i < ncols; i++)
        if (csv_put(csv, i ? "," : "") != 0 || csv_put(csv, names[i]) != 0)
            return -1;
    return csv_put(csv, "\n");
}

int pf_csv_row(pf_csv *csv, int n, const double *v)
{
    return pf_csv_row_mixed(csv, n, NULL, v);
}

int pf_csv_row_mixed(pf_csv *csv, int n, const char *const *text, const double *v)
{
    if (csv->failed)
        return -1;
    if (csv->ncols == 0)
        return csv_fail(csv, "row before the header");
    long row = csv->nrows + 1;
    if (n != csv->ncols)
        return csv_fail(csv, "row %ld has %d values, the header %d columns", row, n,
                        csv->ncols);
    /* Check the whole row first so that no partial row is written. */
    for (int i = 0; i < n; i++) {
        if (text && text[i]) {
            if (strpbrk(text[i], ",\"\r\n") != NULL)
                return csv_fail(csv, "row %ld, column '%s': text '%s' holds a comma, quote "
                                "or line break", row, csv->names[i], text[i]);
        } else if (!isfinite(v[i])) {
            return csv_fail(csv, "row %ld, column '%s': value %s is not finite; not written",
                            row, csv->names[i],
                            isnan(v[i]) ? "NaN" : (v[i] > 0 ? "+Inf" : "-Inf"));
        }
    }
    /* %.17g in the C locale: a decimal comma would split the field. */
    locale_t old = uselocale(csv->cloc);
    int rc = 0;
    for (int i = 0; i < n && rc >= 0; i++)
        rc = (text && text[i]) ? fprintf(csv->fp, i ? ",%s" : "%s", text[i])
                               : fprintf(csv->fp, i ? ",%.17g" : "%.17g", v[i]);
    if (rc >= 0)
        rc = fputc('\n', csv->fp) == EOF ? -1 : 0;
    int e = errno;
    uselocale(old);
    if (rc < 0)
        return csv_fail(csv, "write error: %s", strerror(e));
    csv->nrows++;
    return 0;
}

void pf_csv_abort(pf_csv *csv)
{
    if (csv == NULL)
        return;
    if (csv->own)
        pf_outset_discard(csv->own);
    else
        pf_outfile_fail(csv->file, csv->failed ? csv->err : "given up before it was complete");
    csv_free(csv);
}

int pf_csv_commit(pf_csv *csv, char *err, size_t errlen)
{
    if (!csv->failed && csv->ncols == 0)
        csv_fail(csv, "no header written");
    if (csv->failed) {
        pf_errbuf(err, errlen, "%s", csv->err);
        pf_csv_abort(csv);
        return -1;
    }
    int rc = csv->own ? pf_outset_commit(csv->own, err, errlen)
                      : pf_outfile_close(csv->file, err, errlen);
    csv_free(csv);
    return rc;
}

int pf_csv_header_sdv(pf_csv *csv, const char *const *fixed, int nfixed, int with_point,
                      int nstatev, const char *who, char *err, size_t errlen)
{
    int n = nfixed + nstatev + (with_point != 0), c = 0, rc = -1;
    const char **names = calloc((size_t)n, sizeof *names);
    char (*sdv)[16] = calloc((size_t)nstatev + 1, sizeof *sdv);
    if (names && sdv) {
        names[c++] = fixed[0];
        if (with_point)
            names[c++] = "point";
        for (int i = 1; i < nfixed; i++)
            names[c++] = fixed[i];
        for (int i = 0; i < nstatev; i++) {
            snprintf(sdv[i], sizeof sdv[i], "SDV%d", i + 1);
            names[c++] = sdv[i];
        }
        rc = pf_csv_header(csv, c, names);
    } else {
        snprintf(err, errlen, "%s: out of memory for the CSV header of %d SDVs (%zu bytes)",
                 who, nstatev, ((size_t)nfixed + 1 + (size_t)nstatev) *
                 (sizeof(const char *) + 16));
    }
    free(names);
    free(sdv);
    return rc;
}
