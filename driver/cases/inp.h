/* Reader for case files in Abaqus keyword syntax.
 *
 * A plyform case file is written in the syntax of an Abaqus input file, so a
 * material block can be pasted between a case file and a real Abaqus job
 * unchanged (*MATERIAL, *DENSITY, *USER MATERIAL, *DEPVAR, ...).  The reader
 * knows the syntax only; what a keyword means is for the module that uses it.
 *
 * Syntax (as in the Abaqus input syntax rules, with the deviations marked):
 * - a line starting with `**` is a comment;
 * - a line starting with `*` is a keyword line `*KEYWORD, PARAM=VALUE, FLAG`.
 *   Keyword and parameter names are case-insensitive: they are kept in upper
 *   case with runs of blanks made one blank (`*User  material` is
 *   "USER MATERIAL").  Values keep their case, trimmed of blanks.  A keyword
 *   line ending with a comma continues on the next line that is not a
 *   comment, unless that line is itself a keyword line;
 * - any other non-blank line is a data line of comma-separated fields, each
 *   trimmed; one trailing comma is allowed (`0,` is one field) and blank
 *   fields are kept as "" (`1,,3` is three fields);
 * - blank lines are ignored (deviation: Abaqus rejects some), and so are
 *   blanks before the `*` (deviation: Abaqus wants it in column 1);
 * - keyword and data lines may hold at most PF_INP_LINE_MAX characters, the
 *   Abaqus limit, so a file that reads here also reads in Abaqus; comment
 *   lines may be longer;
 * - a file may hold at most PF_INP_FILE_MAX bytes (checked while reading,
 *   so a stream that never ends is refused, not read into memory), and no
 *   NUL byte;
 * - *INCLUDE is refused with an error rather than skipped, so a block that
 *   lives in an included file is never silently missing.
 *
 * Every keyword block and data line remembers its file name and line number:
 * all error messages start with "file:line: ", like a compiler's.
 *
 * Functions returning int return 0 on success and -1 on error, with the
 * message in err (err may be NULL; the message is truncated to errlen). */
#ifndef PF_DRIVER_CASES_INP_H
#define PF_DRIVER_CASES_INP_H

#include <stddef.h>

#define PF_INP_LINE_MAX 256            /* characters of a keyword or data line */
#define PF_INP_FILE_MAX (64 << 20)     /* bytes of a case file: 64 MiB */

typedef struct pf_inp pf_inp;        /* a whole file, owned by the caller */
typedef struct pf_inp_kw pf_inp_kw;  /* one keyword block, owned by its pf_inp */

/* Reading.  NULL on error ("path: cannot open: ...", "path:LINE: ...").
 * The result is freed with pf_inp_free (which accepts NULL). */
pf_inp *pf_inp_read(const char *path, char *err, size_t errlen);
/* The same from a string, named `name` in messages (tests, the CLI's -e). */
pf_inp *pf_inp_read_string(const char *text, const char *name, char *err, size_t errlen);
void pf_inp_free(pf_inp *inp);

/* The file's name as messages give it. */
const char *pf_inp_name(const pf_inp *inp);
/* Keyword blocks in file order.  kw_at returns NULL outside 0..count-1. */
int pf_inp_count(const pf_inp *inp);
const pf_inp_kw *pf_inp_kw_at(const pf_inp *inp, int i);
/* Index of the first block named `name` (case and blanks as in the file
 * syntax, leading `*` optional) with index > after; -1 if none.  Iterate with
 *   for (i = pf_inp_find(inp, "MATERIAL", -1); i >= 0;
 *        i = pf_inp_find(inp, "MATERIAL", i)) */
int pf_inp_find(const pf_inp *inp, const char *name, int after);

/* A block's keyword (upper case, no `*`), its index, file and line. */
const char *pf_inp_keyword(const pf_inp_kw *kw);
int pf_inp_index(const pf_inp_kw *kw);
const char *pf_inp_file(const pf_inp_kw *kw);
int pf_inp_line(const pf_inp_kw *kw);

/* Parameters.  pf_inp_param: the value, "" for a flag without `=`, NULL if
 * absent; name is matched like a keyword name. */
int pf_inp_nparams(const pf_inp_kw *kw);
const char *pf_inp_param_name(const pf_inp_kw *kw, int i);   /* upper case */
const char *pf_inp_param_value(const pf_inp_kw *kw, int i);
const char *pf_inp_param(const pf_inp_kw *kw, const char *name);
/* Data lines of a block (0-based line and field indices).  data_field is
 * NULL outside the range, "" for a blank field. */
int pf_inp_data_lines(const pf_inp_kw *kw);
int pf_inp_data_fields(const pf_inp_kw *kw, int line);
const char *pf_inp_data_field(const pf_inp_kw *kw, int line, int field);
const char *pf_inp_data_file(const pf_inp_kw *kw, int line);
int pf_inp_data_lineno(const pf_inp_kw *kw, int line);
/* One field as a number; a blank field is 0, as Abaqus reads it.
 * Error: "file:line: field K 'abc' is not a number" (K 1-based). */
int pf_inp_data_double(const pf_inp_kw *kw, int line, int field, double *out, char *err,
                       size_t errlen);
/* All fields of all data lines, in order, as numbers: the way Abaqus reads a
 * list spread over lines (*USER MATERIAL, CONSTANTS=n puts 8 per line).
 * Blank fields are 0.  On success *vals is malloc'ed (NULL when *n == 0) and
 * the caller frees it with free(); on error *vals = NULL, *n = 0. */
int pf_inp_data_doubles(const pf_inp_kw *kw, double **vals, int *n, char *err,
                        size_t errlen);

/* A real in Fortran list style: [+-] digits [. [digits]] or [+-] . digits,
 * then optionally [eEdD] [+-] digits (`210000.`, `.3`, `1.e-3`, `1.5D+02`,
 * `1d-3`); no blanks, hex, inf or nan.  0 on success, -1 if s is not such a
 * number or overflows a double, PF_INP_NOMEM if a numeral longer than 63
 * characters found no memory for its copy (so the caller does not call a
 * well-formed number "not a number").  Decimal point '.' whatever the locale. */
#define PF_INP_NOMEM (-2)
int pf_inp_number(const char *s, double *out);

#endif
