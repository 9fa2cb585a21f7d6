/* Case-file schemas: what each command's case file may hold, as a table.
 *
 * Why a table: a reader that looks up only the keywords it knows ignores
 * the ones it does not, so a misspelt `*OUTPT, FREQUENCY=40` used to run
 * with the default output.  Here every keyword and parameter a command
 * accepts is written down once, with its type, range, default and meaning;
 * one validator checks a whole file against it before any work starts
 * (unknown names are errors at file:line with the nearest valid name), the
 * readers take their values through typed getters that apply the same
 * checks, and `plyform help keywords` and docs/case-files.md are printed
 * from the same table, so the three cannot disagree.
 *
 * A schema is composed of pieces (the material block, *STEP / *OUTPUT, a
 * rig's *RIG, ...), each defined once beside the code that reads it and
 * shared by every command whose files hold it.
 *
 * Functions returning int return 0 on success and -1 with a message
 * ("file:line: ...") in err otherwise. */
#ifndef PF_DRIVER_CASES_SCHEMA_H
#define PF_DRIVER_CASES_SCHEMA_H

#include <math.h>
#include <stddef.h>
#include <stdio.h>

#include "driver/cases/inp.h"

/* Caps on counts read from a case: each sizes memory or work, so each is
 * refused (by name, "INC=... is out of range") before anything is sized.
 * The file and line caps are the reader's (PF_INP_FILE_MAX, PF_INP_LINE_MAX). */
#define PF_MAX_INC 10000000       /* increments of a step or a rig run */
#define PF_MAX_POINTS 100000      /* material, section or contact points of a run */
#define PF_MAX_THREADS 64         /* threads of the explicit host */
#define PF_MAX_DEPVAR 10000       /* state variables (*DEPVAR, DEPVAR=, VARIABLES=) */
#define PF_MAX_CONSTANTS 10000    /* props (CONSTANTS=, PROPERTIES=, IPROPERTIES=) */
#define PF_MAX_CYCLES 100000      /* cycles of a *HISTORY, TYPE=CYCLE */
#define PF_MAX_BOOTSTRAP 100000   /* bootstrap resamples (*BOOTSTRAP, B=) and refits */
#define PF_MAX_STARTS 1000        /* optimiser starts of a fit (*FIT, STARTS=) */
#define PF_MAX_ITER 10000000      /* optimiser iterations (*FIT, MAXITER=) */

typedef enum {
    PF_PARAM_INT,       /* an integral number (1e3 and 1000. are 1000) */
    PF_PARAM_REAL,      /* a number in Fortran list style (pf_inp_number) */
    PF_PARAM_CHOICE,    /* one of `choices`, case-insensitive */
    PF_PARAM_STRING,    /* any text (a name, a file, a column) */
    PF_PARAM_FLAG       /* present or absent, without a value */
} pf_param_type;

/* Bounds excluded from a range (a "> 0" is min 0 with PF_OPEN_MIN). */
enum { PF_OPEN_MIN = 1, PF_OPEN_MAX = 2 };

typedef struct {
    const char *name;             /* upper case, one blank between words */
    pf_param_type type;
    /* INT, REAL: the range [min, max] (open ends by `open`; +-HUGE_VAL for
     * none); STRING: the length range.  min and max both 0: no range. */
    double min, max;
    int open;
    const char *const *choices;   /* CHOICE: NULL-terminated */
    /* The default as the docs state it.  A number (or a choice) is also
     * what the getters return when the parameter is absent; any other text
     * ("POINTS", "props(1)") is a default the reader works out itself. */
    const char *def;
    int required;
    const char *meaning;          /* one line */
} pf_param_spec;

/* Table rows, so that a table reads as a list of parameters.  REAL without
 * a range is any number; GT0 is > 0, GE0 >= 0; RANGE takes PF_OPEN_* bits. */
#define PF_P_INT(n, lo, hi, def, m) {n, PF_PARAM_INT, lo, hi, 0, NULL, def, 0, m}
#define PF_P_REAL(n, def, m) {n, PF_PARAM_REAL, 0, 0, 0, NULL, def, 0, m}
#define PF_P_RANGE(n, lo, hi, open, def, m) {n, PF_PARAM_REAL, lo, hi, open, NULL, def, 0, m}
#define PF_P_GT0(n, def, m) PF_P_RANGE(n, 0, HUGE_VAL, PF_OPEN_MIN, def, m)
#define PF_P_GE0(n, def, m) PF_P_RANGE(n, 0, HUGE_VAL, 0, def, m)
#define PF_P_CHOICE(n, def, m, ...) \
    {n, PF_PARAM_CHOICE, 0, 0, 0, (const char *const[]){__VA_ARGS__, NULL}, def, 0, m}
#define PF_P_CHOICE_REQ(n, m, ...) \
    {n, PF_PARAM_CHOICE, 0, 0, 0, (const char *const[]){__VA_ARGS__, NULL}, NULL, 1, m}
#define PF_P_TEXT(n, def, m) {n, PF_PARAM_STRING, 0, 0, 0, NULL, def, 0, m}
#define PF_P_TEXT_REQ(n, m) {n, PF_PARAM_STRING, 0, 0, 0, NULL, NULL, 1, m}
/* A name a subroutine receives: 1 to 80 characters, as Abaqus passes it. */
#define PF_P_NAME(n, req, m) {n, PF_PARAM_STRING, 1, 80, 0, NULL, NULL, req, m}
#define PF_P_FLAG(n, m) {n, PF_PARAM_FLAG, 0, 0, 0, NULL, NULL, 0, m}
/* A keyword's parameter tables. */
#define PF_PARAMS(...) ((const pf_param_spec *const[]){__VA_ARGS__, NULL})

typedef enum {
    PF_DATA_NONE,       /* no data lines */
    PF_DATA_ONE,        /* exactly one */
    PF_DATA_UP_TO_ONE,  /* none or one */
    PF_DATA_MANY        /* any number */
} pf_data_lines;

#define PF_REPEAT_ANY (-1)

typedef struct {
    const char *name;             /* upper case, no '*' */
    const char *meaning;          /* one line */
    int required;
    int repeat;                   /* blocks allowed: 0 or 1 once, N, PF_REPEAT_ANY */
    /* NULL, or the keyword whose block this one belongs to: it must follow
     * that keyword or another keyword of its block (*DENSITY after
     * *MATERIAL). */
    const char *within;
    pf_data_lines data;
    int ncols;                    /* values on each data line; 0: any number */
    const char *columns;          /* what the data lines hold, for the docs */
    /* Parameter tables, each ending with an entry whose name is NULL; the
     * list ends with NULL (a keyword composed of shared parameter sets). */
    const pf_param_spec *const *params;
} pf_kw_spec;

/* A piece: keywords that travel together (the material block). */
typedef struct {
    const char *name;             /* unique: the heading in the docs */
    const char *meaning;
    const pf_kw_spec *kws;        /* ends with an entry whose name is NULL */
} pf_kw_piece;

typedef struct {
    const char *command;          /* as on the command line: "point", "rig", ... */
    const char *variant;          /* "SOLVER=STANDARD", "TYPE=PICTURE FRAME", or NULL */
    const char *kind;             /* in messages: "*X is not a <kind> keyword" */
    const char *summary;          /* one line */
    const pf_kw_piece *const *pieces;   /* NULL-terminated */
} pf_schema;

/* The whole file against the schema, in file order: every keyword known
 * ("file:line: unknown keyword *OUTPT (did you mean *OUTPUT?)", or "*X is
 * not a <kind> keyword (known: ...)" when nothing is near), in its block
 * (`within`), given no more often than allowed; every parameter known
 * ("*OUTPUT has no parameter FREQUNCY (did you mean FREQUENCY?)"), of its
 * type and in its range, the required ones there; the data lines as many
 * and as wide as the keyword takes.  Then the required keywords.  Comment
 * lines never reach the schema (the reader drops them). */
int pf_schema_check(const pf_inp *inp, const pf_schema *s, char *err, size_t errlen);

/* Typed getters: parameter `param` of block kw, checked against its spec in
 * piece p (found by kw's keyword), exactly as pf_schema_check checks it, so
 * they are safe on a block that was never validated.  Absent: an error when
 * the spec requires it, else *out is the spec's default when that is a
 * number or a choice, else it is left as the caller set it.  A parameter
 * the spec does not have is an internal error. */
int pf_kw_int(const pf_kw_piece *p, const pf_inp_kw *kw, const char *param, int *out,
              char *err, size_t errlen);
int pf_kw_real(const pf_kw_piece *p, const pf_inp_kw *kw, const char *param, double *out,
               char *err, size_t errlen);
/* CHOICE: the index into the spec's choices. */
int pf_kw_choice(const pf_kw_piece *p, const pf_inp_kw *kw, const char *param, int *out,
                 char *err, size_t errlen);
/* STRING: the value, or the default text (NULL when there is none). */
int pf_kw_string(const pf_kw_piece *p, const pf_inp_kw *kw, const char *param,
                 const char **out, char *err, size_t errlen);
/* FLAG: *on = 1 when given. */
int pf_kw_flag(const pf_kw_piece *p, const pf_inp_kw *kw, const char *param, int *on,
               char *err, size_t errlen);

/* The one conversion of a number read from text to an int: finite,
 * integral and within [min, max] (so within int).  0, or -1 if not. */
int pf_case_int(double x, int min, int max, int *out);
/* A parameter's text (absent: *out unchanged) as an int in [min, max] that
 * the caller knows only at run time (*OUTPUT, POINT=k with k <= POINTS):
 * "file:line: POINT=7 is out of range [1, 4]". */
int pf_kw_int_in(const pf_inp_kw *kw, const char *param, int min, int max, int *out,
                 char *err, size_t errlen);
/* Data field `field` of data line `line` (0-based) as an int in [min, max];
 * what names it in the message ("file:line: *FREE prop index 1e+30 is out
 * of range [1, 7]"). */
int pf_kw_data_int(const pf_inp_kw *kw, int line, int field, int min, int max,
                   const char *what, int *out, char *err, size_t errlen);

/* The keyword reference of n schemas in markdown: a table of the schemas
 * and their pieces, then each piece (a table of its keywords and
 * parameters) once, in order of first use. */
void pf_schema_markdown(FILE *f, const pf_schema *const *s, int n);

/* The words of n schemas as a libFuzzer dictionary, one quoted entry a line,
 * sorted, each once: every keyword ("*NODE"), parameter ("TYPE=", a flag
 * without "=") and choice ("M3D4R"), so the fuzzer builds valid keyword
 * lines of every reader (tests/fuzz/keywords.dict holds it).  0, or -1 when
 * out of memory. */
int pf_schema_dict(FILE *f, const pf_schema *const *s, int n);

#endif
