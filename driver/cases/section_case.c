#include "driver/cases/section_case.h"

#include "driver/cases/check.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#define DEG (M_PI / 180.0)

static const char *const hist_names[] = {"SE1", "SE2", "SE3", "SK1", "SK2", "SK3", "F11",
                                         "F12", "F21", "F22", "SHEAR ANGLE", "TEMPERATURE",
                                         NULL};

/* The value a history has when it is not given (the reference state). */
static double reference_value(int v)
{
    return v == PF_SH_F11 || v == PF_SH_F22 ? 1.0 : 0.0;
}

double pf_shist_eval(const pf_shist *h, double t)
{
    const double *r = h->rows;
    int lo = 0, hi = h->nrows - 1;
    if (h->nrows == 0)
        return h->value;
    if (t <= r[0])
        return r[1];
    if (t >= r[2 * hi])
        return r[2 * hi + 1];
    while (hi - lo > 1) { /* r[2 lo] < t < r[2 hi] */
        int mid = (lo + hi) / 2;
        *(t < r[2 * mid] ? &hi : &lo) = mid;
    }
    double w = (t - r[2 * lo]) / (r[2 * hi] - r[2 * lo]);
    return r[2 * lo + 1] + w * (r[2 * hi + 1] - r[2 * lo + 1]);
}

int pf_section_case_input(void *ctx, int k, double t, pf_shost_input *in)
{
    const pf_section_case *sc = ctx;
    double f = 1.0 + sc->spread * k, v[PF_SH_N];
    for (int i = 0; i < PF_SH_N; i++)
        v[i] = pf_shist_eval(&sc->hist[i], t);
    for (int j = 0; j < 3; j++) {
        double eng = j == 2 ? 0.5 : 1.0;  /* SE3, SK3 are engineering */
        in->e[j] = f * eng * v[PF_SH_SE1 + j];
        in->k[j] = f * eng * v[PF_SH_SK1 + j];
    }
    if (sc->hist[PF_SH_SHEAR].nrows > 0) {
        double g = f * v[PF_SH_SHEAR] * DEG, c = cos(0.5 * g), s = sin(0.5 * g);
        in->F[0] = c, in->F[1] = s, in->F[2] = s, in->F[3] = c;
    } else {
        for (int j = 0; j < 4; j++)
            in->F[j] = v[PF_SH_F11 + j];
    }
    in->temp = v[PF_SH_TEMP];
    return 0;
}

/* *SHELL GENERAL SECTION, USER: thickness line, then props (real, integer). */
static int read_values(const pf_inp_kw *kw, pf_section_case *sc, char *err, size_t errlen)
{
    int lines = pf_inp_data_lines(kw), want = sc->nprops + sc->njprops, got = 0;
    if (lines < 1 || pf_inp_data_fields(kw, 0) != 1)
        return pf_kw_fail(kw, lines < 1 ? -1 : 0, err, errlen, "the first data line of a USER "
                          "section is the section thickness (one value)");
    if (pf_inp_data_double(kw, 0, 0, &sc->thickness, err, errlen))
        return -1;
    if (!(sc->thickness > 0.0))
        return pf_kw_fail(kw, 0, err, errlen, "the section thickness must be > 0");
    sc->props = calloc((size_t)sc->nprops + 1, sizeof *sc->props);
    sc->jprops = calloc((size_t)sc->njprops + 1, sizeof *sc->jprops);
    if (!sc->props || !sc->jprops)
        return pf_kw_fail(kw, -1, err, errlen, "out of memory for %d props and %d integer "
                          "props (%zu bytes)", sc->nprops, sc->njprops,
                          ((size_t)sc->nprops + 1) * sizeof *sc->props +
                          ((size_t)sc->njprops + 1) * sizeof *sc->jprops);
    for (int l = 1; l < lines; l++)
        for (int f = 0; f < pf_inp_data_fields(kw, l); f++, got++) {
            double x;
            if (got >= want)
                continue;
            if (pf_inp_data_double(kw, l, f, &x, err, errlen))
                return -1;
            if (got < sc->nprops)
                sc->props[got] = x;
            else if (pf_case_int(x, INT_MIN, INT_MAX, &sc->jprops[got - sc->nprops]) != 0)
                return pf_kw_fail(kw, l, err, errlen, "integer property %d is %s, not an "
                                  "integer", got - sc->nprops + 1, pf_inp_data_field(kw, l, f));
        }
    if (got != want)
        return pf_kw_fail(kw, -1, err, errlen, "PROPERTIES=%d, IPROPERTIES=%d but %d values "
                          "given after the thickness line", sc->nprops, sc->njprops, got);
    return 0;
}

static const pf_param_spec shell_params[] = {
    PF_P_NAME("ELSET", 1, "passed as CENAME / cElsetName (upper-cased, blank-padded to 80); "
              "plyform dispatches on its prefix (PF_BEND_...)"),
    PF_P_FLAG("USER", "a user section, UGENS or VUGENS (the section host runs only these)"),
    PF_P_INT("PROPERTIES", 0, PF_MAX_CONSTANTS, "0", "real props: PROPS(1..n)"),
    PF_P_INT("IPROPERTIES", 0, PF_MAX_CONSTANTS, "0", "integer props: JPROPS(1..n)"),
    PF_P_INT("VARIABLES", 0, PF_MAX_DEPVAR, "0", "state variables (SDV1..), initialised to 0"),
    PF_P_FLAG("UNSYMM", "Abaqus's switch for an unsymmetric tangent; accepted, not used"),
    PF_P_GE0("DENSITY", NULL, "Abaqus's section density: the mass of the forming host's "
             "shells alone (no membranes on their nodes); else accepted, not used"),
    PF_P_NAME("ORIENTATION", 0, "its *ORIENTATION: the local 1 axis of the forming host's "
              "shells (the section host has no element, no axes)"),
    {0},
};
static const pf_kw_spec shell_kws[] = {
    {.name = "SHELL GENERAL SECTION", .meaning = "a user general shell section: thickness and "
     "props", .repeat = PF_REPEAT_ANY, .data = PF_DATA_MANY,
     .columns = "first the section thickness (one value); then PROPERTIES real and IPROPERTIES "
     "integer values, any number per line (Abaqus writes 8)", .params = PF_PARAMS(shell_params)},
    {.name = "TRANSVERSE SHEAR STIFFNESS", .meaning = "accepted from a pasted section and not "
     "used: the solver reads it, not the subroutine", .repeat = PF_REPEAT_ANY,
     .within = "SHELL GENERAL SECTION", .data = PF_DATA_MANY, .columns = "K11, K22, K12"},
    {0},
};
const pf_kw_piece pf_section_piece = {
    "shell section", "A user general shell section as in an Abaqus input file, pasted as it "
    "is.", shell_kws};

int pf_section_read(const pf_inp *inp, const char *elset, pf_section_case *sc, char *err,
                    size_t errlen)
{
    const pf_kw_piece *p = &pf_section_piece;
    int found = -1, count = 0, user;
    for (int i = pf_inp_find(inp, "SHELL GENERAL SECTION", -1); i >= 0;
         i = pf_inp_find(inp, "SHELL GENERAL SECTION", i)) {
        const char *n = pf_inp_param(pf_inp_kw_at(inp, i), "ELSET");
        count++;
        if (!elset || (n && strcasecmp(n, elset) == 0))
            found = i;
    }
    if (count == 0 || (!elset && count > 1) || found < 0) {
        if (count == 0)
            snprintf(err, errlen, "the case file has no *SHELL GENERAL SECTION block");
        else if (found < 0)
            snprintf(err, errlen, "no *SHELL GENERAL SECTION, ELSET=%s in the case file", elset);
        else
            snprintf(err, errlen, "%d *SHELL GENERAL SECTION blocks: say which one with "
                     "ELSET= on *SECTION POINT", count);
        return -1;
    }
    const pf_inp_kw *kw = pf_inp_kw_at(inp, found);
    const char *n;
    snprintf(sc->where, sizeof sc->where, "%s:%d", pf_inp_file(kw), pf_inp_line(kw));
    if (pf_kw_string(p, kw, "ELSET", &n, err, errlen) ||
        pf_kw_flag(p, kw, "USER", &user, err, errlen) ||
        pf_kw_int(p, kw, "PROPERTIES", &sc->nprops, err, errlen) ||
        pf_kw_int(p, kw, "IPROPERTIES", &sc->njprops, err, errlen) ||
        pf_kw_int(p, kw, "VARIABLES", &sc->nstatev, err, errlen))
        return -1;
    if (!user)
        return pf_kw_fail(kw, -1, err, errlen, "only USER sections (UGENS, VUGENS) run in the "
                          "section host: add USER");
    snprintf(sc->elset, sizeof sc->elset, "%s", n);
    return read_values(kw, sc, err, errlen);
}

static const pf_param_spec point_params[] = {
    PF_P_TEXT("ELSET", NULL, "the *SHELL GENERAL SECTION run (needed when there are several)"),
    PF_P_CHOICE_REQ("ENTRY", "the entry point (--entry overrides)", "UGENS", "VUGENS"),
    PF_P_INT("POINTS", 1, PF_MAX_POINTS, "1", "section points"),
    PF_P_INT("NBLOCK", 1, PF_MAX_POINTS, "POINTS", "points per vugens_ call"),
    PF_P_REAL("SPREAD", "0", "point k's SE, SK and SHEAR ANGLE scaled by 1 + SPREAD (k - 1)"),
    PF_P_GT0("CHARLENGTH", "1", "the characteristic length CELENT"),
    PF_P_CHOICE("ZERO INCREMENT", "FIRST", "ugens_: the increments that start with a "
                "zero-increment call", "FIRST", "EVERY"),
    {0},
};
static const pf_param_spec history_params[] = {
    {"VARIABLE", PF_PARAM_CHOICE, 0, 0, 0, hist_names, NULL, 1,
     "the prescribed quantity: SE3 and SK3 are engineering (2 e12, 2 k12); SHEAR ANGLE (deg) "
     "gives picture-frame F and excludes the F components"},
    PF_P_CHOICE("TYPE", "TABLE", "TABLE: lines t, value; RATE: lines t_end, rate from START at "
                "t = 0; CYCLE: triangle cycles, no data lines", "TABLE", "RATE", "CYCLE"),
    PF_P_REAL("START", "reference value; CYCLE: 0", "RATE: the value at t = 0; CYCLE: the "
              "time the cycles start (>= 0)"),
    PF_P_REAL("AMPLITUDE", "0", "CYCLE: the amplitude a (base +- a)"),
    PF_P_GT0("PERIOD", NULL, "CYCLE: the period of a cycle (required)"),
    PF_P_INT("CYCLES", 1, PF_MAX_CYCLES, "1", "CYCLE: the number of cycles"),
    {0},
};
static const pf_kw_spec point_kws[] = {
    {.name = "SECTION POINT", .meaning = "the section points and the entry point", .required = 1,
     .params = PF_PARAMS(point_params)},
    {.name = "HISTORY", .meaning = "a prescribed history, piecewise linear in time (strains and "
     "curvatures from 0 at t = 0; the first value before the first time, the last after the "
     "last); none: the reference state (F = I)", .repeat = PF_REPEAT_ANY, .data = PF_DATA_MANY,
     .ncols = 2, .columns = "t, value (TYPE=RATE: t_end, rate)",
     .params = PF_PARAMS(history_params)},
    {0},
};
static const pf_kw_piece point_piece = {
    "section point", "The section host's keywords (docs/section-host.md).", point_kws};

const pf_schema pf_section_case_schema = {
    "section", NULL, "section-case", "a shell section point through ugens_ or vugens_",
    (const pf_kw_piece *const[]){&pf_section_piece, &point_piece, &pf_step_piece,
                                 &pf_check_piece, NULL}};

static int read_point(const pf_inp_kw *kw, pf_section_case *sc, const char **elset,
                      char *err, size_t errlen)
{
    const pf_kw_piece *p = &point_piece;
    int entry;
    if (pf_kw_choice(p, kw, "ENTRY", &entry, err, errlen) ||
        pf_kw_choice(p, kw, "ZERO INCREMENT", &sc->zero_increments, err, errlen) ||
        pf_kw_int(p, kw, "POINTS", &sc->npoints, err, errlen))
        return -1;
    sc->nblock = sc->npoints;
    if (pf_kw_int(p, kw, "NBLOCK", &sc->nblock, err, errlen) ||
        pf_kw_real(p, kw, "SPREAD", &sc->spread, err, errlen) ||
        pf_kw_real(p, kw, "CHARLENGTH", &sc->char_length, err, errlen) ||
        pf_kw_string(p, kw, "ELSET", elset, err, errlen))
        return -1;
    sc->entry = (pf_sentry)entry;
    return 0;
}

/* TYPE=RATE rows (t_end, rate) from START at t = 0, into (t, value) rows. */
static int rate_rows(const pf_inp_kw *kw, double start, pf_shist *h, char *err, size_t errlen)
{
    double *seg;
    int n;
    if (pf_kw_table(kw, 2, "t_end, rate", &seg, &n, err, errlen))
        return -1;
    if (!(seg[0] > 0.0)) {
        free(seg);
        return pf_kw_fail(kw, 0, err, errlen, "the first segment must end after t = 0");
    }
    h->rows = calloc(2 * ((size_t)n + 1), sizeof *h->rows);
    if (!h->rows) {
        free(seg);
        return pf_kw_fail(kw, -1, err, errlen, "out of memory for the history of %d segments "
                          "(%zu bytes)", n, 2 * ((size_t)n + 1) * sizeof *h->rows);
    }
    h->rows[0] = 0.0, h->rows[1] = start;
    for (int i = 0; i < n; i++) {
        h->rows[2 * (i + 1)] = seg[2 * i];
        h->rows[2 * (i + 1) + 1] = h->rows[2 * i + 1] + seg[2 * i + 1] * (seg[2 * i] -
                                                                          h->rows[2 * i]);
    }
    h->nrows = n + 1;
    free(seg);
    return 0;
}

/* TYPE=CYCLE: triangle cycles base -> base + a -> base - a -> base. */
static int cycle_rows(const pf_inp_kw *kw, double base, pf_shist *h, char *err, size_t errlen)
{
    const pf_kw_piece *p = &point_piece;
    double a = 0.0, T = 0.0, t0 = 0.0;
    int n;
    if (pf_kw_real(p, kw, "AMPLITUDE", &a, err, errlen) ||
        pf_kw_real(p, kw, "PERIOD", &T, err, errlen) ||
        pf_kw_real(p, kw, "START", &t0, err, errlen) ||
        pf_kw_int(p, kw, "CYCLES", &n, err, errlen))
        return -1;
    if (!(T > 0.0) || !(t0 >= 0.0) || pf_inp_data_lines(kw) > 0)
        return pf_kw_fail(kw, -1, err, errlen, "TYPE=CYCLE needs PERIOD > 0, START >= 0 and no "
                          "data lines");
    h->rows = calloc(2 * (3 * (size_t)n + 2), sizeof *h->rows);
    if (!h->rows)
        return pf_kw_fail(kw, -1, err, errlen, "out of memory for the history of %d cycles "
                          "(%zu bytes)", n, 2 * (3 * (size_t)n + 2) * sizeof *h->rows);
    int r = 0;
    if (t0 > 0.0)
        h->rows[2 * r] = 0.0, h->rows[2 * r + 1] = base, r++;
    const double ft[3] = {0.0, 0.25, 0.75}, fv[3] = {0.0, 1.0, -1.0};
    for (int c = 0; c < n; c++)
        for (int j = 0; j < 3; j++, r++)
            h->rows[2 * r] = t0 + (c + ft[j]) * T, h->rows[2 * r + 1] = base + fv[j] * a;
    h->rows[2 * r] = t0 + n * T, h->rows[2 * r + 1] = base;
    h->nrows = r + 1;
    return 0;
}

static int read_history(const pf_inp_kw *kw, pf_section_case *sc, char *err, size_t errlen)
{
    const pf_kw_piece *p = &point_piece;
    int v, type;
    if (pf_kw_choice(p, kw, "VARIABLE", &v, err, errlen) ||
        pf_kw_choice(p, kw, "TYPE", &type, err, errlen))
        return -1;
    pf_shist *h = &sc->hist[v];
    if (h->nrows > 0)
        return pf_kw_fail(kw, -1, err, errlen, "a second *HISTORY, VARIABLE=%s", hist_names[v]);
    double start = reference_value(v);
    if (type == 1 && pf_kw_real(p, kw, "START", &start, err, errlen))
        return -1;
    int rc = type == 0   ? pf_kw_table(kw, 2, "t, value", &h->rows, &h->nrows, err, errlen)
             : type == 1 ? rate_rows(kw, start, h, err, errlen)
                         : cycle_rows(kw, start, h, err, errlen);
    if (rc)
        return -1;
    /* Strains and curvatures start from the reference state, as in Abaqus. */
    if (v <= PF_SH_SK3 && pf_shist_eval(h, 0.0) != 0.0)
        return pf_kw_fail(kw, -1, err, errlen, "%s must be 0 at t = 0 (the reference state); "
                          "it is %g", hist_names[v], pf_shist_eval(h, 0.0));
    return 0;
}

/* The picture-frame angle and the F components exclude each other; the
 * scaled angle must stay below 90 deg. */
static int check_kinematics(const pf_inp *inp, pf_section_case *sc, char *err, size_t errlen)
{
    const pf_shist *g = &sc->hist[PF_SH_SHEAR];
    if (g->nrows == 0)
        return 0;
    int first = pf_inp_find(inp, "HISTORY", -1);
    const pf_inp_kw *kw = pf_inp_kw_at(inp, first);
    for (int i = first; i >= 0; i = pf_inp_find(inp, "HISTORY", i)) {
        const char *v = pf_inp_param(pf_inp_kw_at(inp, i), "VARIABLE");
        if (v && strcasecmp(v, "SHEAR ANGLE") == 0)
            kw = pf_inp_kw_at(inp, i);
    }
    for (int j = PF_SH_F11; j <= PF_SH_F22; j++)
        if (sc->hist[j].nrows > 0)
            return pf_kw_fail(kw, -1, err, errlen, "SHEAR ANGLE (picture-frame F) and a %s "
                              "history exclude each other", hist_names[j]);
    double f = fabs(1.0 + sc->spread * (sc->npoints - 1));
    f = f > 1.0 ? f : 1.0;
    for (int i = 0; i < g->nrows; i++)
        if (!(fabs(g->rows[2 * i + 1]) * f < 90.0))
            return pf_kw_fail(kw, -1, err, errlen, "the shear angle (times the SPREAD of the "
                              "last point) must stay below 90 deg; it reaches %g",
                              fabs(g->rows[2 * i + 1]) * f);
    return 0;
}

int pf_section_case_read(const char *path, pf_section_case *sc, char *err, size_t errlen)
{
    memset(sc, 0, sizeof *sc);
    for (int i = 0; i < PF_SH_N; i++)
        sc->hist[i].value = reference_value(i);
    pf_inp *inp = pf_inp_read(path, err, errlen);
    if (!inp)
        return -1;
    int rc = -1;
    const char *elset = NULL;
    const pf_inp_kw *point = pf_inp_kw_at(inp, pf_inp_find(inp, "SECTION POINT", -1));
    const pf_inp_kw *step = pf_inp_kw_at(inp, pf_inp_find(inp, "STEP", -1));
    const pf_inp_kw *out = pf_inp_kw_at(inp, pf_inp_find(inp, "OUTPUT", -1));
    if (pf_schema_check(inp, &pf_section_case_schema, err, errlen) ||
        read_point(point, sc, &elset, err, errlen) ||
        pf_section_read(inp, elset, sc, err, errlen) ||
        pf_kw_step_read(step, out, sc->npoints, &sc->step, err, errlen))
        goto done;
    for (int i = pf_inp_find(inp, "HISTORY", -1); i >= 0; i = pf_inp_find(inp, "HISTORY", i))
        if (read_history(pf_inp_kw_at(inp, i), sc, err, errlen))
            goto done;
    if (check_kinematics(inp, sc, err, errlen))
        goto done;
    rc = 0;
done:
    pf_inp_free(inp);
    if (rc)
        pf_section_case_free(sc);
    return rc;
}

void pf_section_case_free(pf_section_case *sc)
{
    free(sc->props);
    free(sc->jprops);
    sc->props = NULL, sc->jprops = NULL;
    sc->nprops = sc->njprops = 0;
    for (int i = 0; i < PF_SH_N; i++) {
        free(sc->hist[i].rows);
        sc->hist[i].rows = NULL;
        sc->hist[i].nrows = 0;
    }
}
