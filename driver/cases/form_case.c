#include "driver/cases/form_case.h"

#include "driver/cases/material.h"
#include "driver/cases/schema.h"
#include "driver/cases/form_ply_case.h"
#include "driver/cases/form_alone_case.h"
#include "driver/cases/form_shell_case.h"
#include "driver/cases/section_case.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* ---- the schema ---- */

#define END_PARAMS {NULL, 0, 0, 0, 0, NULL, NULL, 0, NULL}
#define POS HUGE_VAL

static const char *const elem_types[] = {"M3D4R", "M3D3", "S4R", NULL};
static const char *const orient_systems[] = {"RECTANGULAR", NULL};
static const char *const orient_defs[] = {"COORDINATES", NULL};
static const char *const bc_types[] = {"DISPLACEMENT", "VELOCITY", NULL};
static const char *const ms_types[] = {"BELOW MIN", "UNIFORM", "NONUNIFORM", NULL};
static const char *const amp_defs[] = {"TABULAR", "SMOOTH STEP", NULL};
static const char *const amp_times[] = {"STEP TIME", "TOTAL TIME", NULL};
static const char *const yes_no[] = {"YES", "NO", NULL};
static const char *const hg_forms[] = {"STIFFNESS", "VISCOUS", "ENHANCED", NULL};

static const pf_param_spec p_none[] = {END_PARAMS};
static const char *const tool_types[] = {"PLANE", "SPHERE", "DIE", "CYLINDER", NULL};
static const char *const damp_defs[] = {"CRITICAL DAMPING FRACTION", NULL};
static const pf_param_spec p_tool[] = {
    {"NAME", PF_PARAM_STRING, 1, 63, 0, NULL, NULL, 1, "the tool; *BOUNDARY, *CLOAD and "
     "*CONTACT PAIR name it like a node"},
    {"TYPE", PF_PARAM_CHOICE, 0, 0, 0, tool_types, NULL, 1, "analytic surface "
     "(driver/hosts/form_tool.h)"},
    {"RADIUS", PF_PARAM_REAL, 0, POS, PF_OPEN_MIN, NULL, NULL, 0, "SPHERE, CYLINDER; DIE: "
     "the opening"},
    {"FILLET", PF_PARAM_REAL, 0, POS, 0, NULL, "0", 0, "DIE: radius of the opening's edge"},
    PF_P_FLAG("SHANK", "SPHERE: a cylinder of the same radius behind it along +axis"),
    {"MASS", PF_PARAM_REAL, 0, POS, 0, NULL, "0", 0, "of the reference point, for the "
     "directions not prescribed"},
    END_PARAMS};
static const pf_param_spec p_surfint[] = {
    PF_P_NAME("NAME", 1, "referred to by *CONTACT PAIR"),
    PF_P_FLAG("USER", "a user law (data: its props): vfriction_ against a tool, "
              "vuinteraction_ between plies (driver/cases/form_ply_case.h)"),
    PF_P_INT("PROPERTIES", 0, PF_MAX_CONSTANTS, "0", "USER: the number of props"),
    PF_P_INT("DEPVAR", 0, PF_MAX_DEPVAR, "0", "USER: state variables per contact node"),
    END_PARAMS};
static const char *const surf_types[] = {"ELEMENT", "NODE", NULL};
static const pf_param_spec p_surface[] = {
    PF_P_NAME("NAME", 1, "referred to by *CONTACT PAIR"),
    {"TYPE", PF_PARAM_CHOICE, 0, 0, 0, surf_types, "ELEMENT", 0, "the faces of elements, "
     "or nodes (the slave of a tool's pair only)"},
    END_PARAMS};
static const pf_param_spec p_cdamp[] = {
    {"DEFINITION", PF_PARAM_CHOICE, 0, 0, 0, damp_defs, "CRITICAL DAMPING FRACTION", 0,
     "data: the fraction of critical damping of the normal penalty"},
    END_PARAMS};
static const pf_param_spec p_cpair[] = {
    PF_P_NAME("INTERACTION", 1, "its *SURFACE INTERACTION"),
    END_PARAMS};
static const pf_param_spec p_node[] = {
    PF_P_NAME("NSET", 0, "also put the nodes in this set"),
    END_PARAMS};
static const pf_param_spec p_element[] = {
    {"TYPE", PF_PARAM_CHOICE, 0, 0, 0, elem_types, NULL, 1, "M3D4R or M3D3 membranes, S4R "
     "shells (driver/hosts/form_shell.h: ELSET= names their *SHELL GENERAL SECTION)"},
    PF_P_NAME("ELSET", 0, "also put the elements in this set"),
    END_PARAMS};
static const pf_param_spec p_nset[] = {
    PF_P_NAME("NSET", 1, "set name"),
    PF_P_FLAG("GENERATE", "data lines: first, last, step"),
    END_PARAMS};
static const pf_param_spec p_elset[] = {
    PF_P_NAME("ELSET", 1, "set name"),
    PF_P_FLAG("GENERATE", "data lines: first, last, step"),
    END_PARAMS};
static const pf_param_spec p_blank[] = {
    {"LENGTH", PF_PARAM_REAL, 0, POS, PF_OPEN_MIN, NULL, NULL, 1, "along x (mm)"},
    {"WIDTH", PF_PARAM_REAL, 0, POS, PF_OPEN_MIN, NULL, NULL, 1, "along y (mm)"},
    {"SIZE", PF_PARAM_REAL, 0, POS, PF_OPEN_MIN, NULL, NULL, 1, "element edge (mm), rounded "
     "to fit"},
    {"NAME", PF_PARAM_STRING, 1, 70, 0, NULL, "BLANK", 0, "element set; node sets NAME, "
     "NAME_XMIN, NAME_XMAX, NAME_YMIN, NAME_YMAX"},
    {"Z", PF_PARAM_REAL, -POS, POS, 0, NULL, "0", 0, "height of the blank's plane"},
    {"FIRST NODE", PF_PARAM_INT, 1, 1e9, 0, NULL, "1", 0, "number of the first node"},
    {"FIRST ELEMENT", PF_PARAM_INT, 1, 1e9, 0, NULL, "1", 0, "number of the first element"},
    END_PARAMS};
static const pf_param_spec p_orient[] = {
    PF_P_NAME("NAME", 1, "referred to by ORIENTATION="),
    {"SYSTEM", PF_PARAM_CHOICE, 0, 0, 0, orient_systems, "RECTANGULAR", 0, "axes"},
    {"DEFINITION", PF_PARAM_CHOICE, 0, 0, 0, orient_defs, "COORDINATES", 0,
     "data: a (on axis 1), b (in the 1-2 plane)[, origin]; then 3, angle about the normal"},
    END_PARAMS};
static const pf_param_spec p_msec[] = {
    PF_P_NAME("ELSET", 1, "elements of the section"),
    PF_P_NAME("MATERIAL", 1, "its *MATERIAL"),
    PF_P_NAME("ORIENTATION", 0, "its *ORIENTATION (default: "
     "global x projected on the element)"),
    PF_P_NAME("CONTROLS", 0, "its *SECTION CONTROLS (default: "
     "HOURGLASS=STIFFNESS)"),
    END_PARAMS};
static const pf_param_spec p_sctl[] = {
    PF_P_NAME("NAME", 1, "referred to by CONTROLS="),
    {"HOURGLASS", PF_PARAM_CHOICE, 0, 0, 0, hg_forms, "STIFFNESS", 0, "M3D4R hourglass "
     "control: elastic, viscous (driver/hosts/form_membrane.h), or assumed-strain "
     "(driver/hosts/form_hourglass.h)"},
    {"DISPLACEMENT HOURGLASS", PF_PARAM_REAL, 0, POS, PF_OPEN_MIN, NULL, "1", 0, "scale "
     "factor of the hourglass stiffness or viscosity"},
    END_PARAMS};
static const pf_param_spec p_amp[] = {
    PF_P_NAME("NAME", 1, "referred to by AMPLITUDE="),
    {"DEFINITION", PF_PARAM_CHOICE, 0, 0, 0, amp_defs, "TABULAR", 0, "linear between the "
     "points, or a 5th-order step with zero slope and curvature at each (driver/hosts/form_amp.h)"},
    {"TIME", PF_PARAM_CHOICE, 0, 0, 0, amp_times, "STEP TIME", 0, "one step: the same"},
    END_PARAMS};
static const pf_param_spec p_step[] = {
    PF_P_NAME("NAME", 0, "for messages"),
    {"NLGEOM", PF_PARAM_CHOICE, 0, 0, 0, yes_no, "YES", 0, "always on in Explicit"},
    END_PARAMS};
static const pf_param_spec p_dynamic[] = {
    {"EXPLICIT", PF_PARAM_FLAG, 0, 0, 0, NULL, NULL, 1, "the only procedure"},
    PF_P_FLAG("DIRECT USER CONTROL", "data: dt, time (fixed "
     "increment)"),
    {"SCALE FACTOR", PF_PARAM_REAL, 0, 1, PF_OPEN_MIN, NULL, "1", 0, "times the stable "
     "increment"},
    END_PARAMS};
static const pf_param_spec p_fms[] = {
    {"FACTOR", PF_PARAM_REAL, 0, POS, PF_OPEN_MIN, NULL, NULL, 0, "density times this"},
    {"DT", PF_PARAM_REAL, 0, POS, PF_OPEN_MIN, NULL, NULL, 0, "target stable increment"},
    {"TYPE", PF_PARAM_CHOICE, 0, 0, 0, ms_types, "BELOW MIN", 0, "which elements DT scales"},
    END_PARAMS};
static const pf_param_spec p_vms[] = {
    {"DT", PF_PARAM_REAL, 0, POS, PF_OPEN_MIN, NULL, NULL, 1, "target stable increment"},
    {"TYPE", PF_PARAM_CHOICE, 0, 0, 0, ms_types, "BELOW MIN", 0, "which elements DT scales"},
    {"FREQUENCY", PF_PARAM_INT, 1, PF_MAX_INC, 0, NULL, "1", 0, "every this many increments"},
    END_PARAMS};
static const pf_param_spec p_bc[] = {
    {"TYPE", PF_PARAM_CHOICE, 0, 0, 0, bc_types, "DISPLACEMENT", 0, "what the value is"},
    PF_P_NAME("AMPLITUDE", 0, "value x amplitude(t); none: "
     "velocity constant, displacement ramped over the step"),
    END_PARAMS};
static const pf_param_spec p_cload[] = {
    PF_P_NAME("AMPLITUDE", 0, "value x amplitude(t)"),
    END_PARAMS};
static const pf_param_spec p_output[] = {
    PF_P_FLAG("FIELD", "frames (.vtu)"),
    PF_P_FLAG("HISTORY", "rows of the history CSV"),
    {"NUMBER INTERVAL", PF_PARAM_INT, 1, 100000, 0, NULL, "20", 0, "equal intervals of the "
     "step"},
    END_PARAMS};

#define P1(t) PF_PARAMS(t)
/* A keyword that may come any number of times, with any number of data
 * lines of any length. */
#define KW_ANY(name, meaning, columns, params) \
    {name, meaning, 0, PF_REPEAT_ANY, NULL, PF_DATA_MANY, 0, columns, P1(params)}

static const pf_kw_spec kw_mesh[] = {
    {"HEADING", "free text", 0, 1, NULL, PF_DATA_MANY, 0, "text", P1(p_none)},
    KW_ANY("NODE", "nodes", "number, x, y[, z]", p_node),
    KW_ANY("ELEMENT", "membrane elements",
           "number, nodes (3 or 4, counter-clockwise about the normal)", p_element),
    KW_ANY("NSET", "a node set", "numbers or set names", p_nset),
    KW_ANY("ELSET", "an element set", "numbers or set names", p_elset),
    {"BLANK", "a generated rectangular M3D4R blank centred on the z axis", 0, PF_REPEAT_ANY,
     NULL, PF_DATA_NONE, 0, "", P1(p_blank)},
    KW_ANY("ORIENTATION", "material axes", "a1, a2, a3, b1, b2, b3 / 3, angle", p_orient),
    {"MEMBRANE SECTION", "thickness and material of an element set", 0, PF_REPEAT_ANY, NULL,
     PF_DATA_ONE, 1, "thickness", P1(p_msec)},
    {"HOURGLASS STIFFNESS", "the hourglass modulus r G of the section's M3D4R (default: "
     "0.005 x the packaging call's G)", 0, PF_REPEAT_ANY, "MEMBRANE SECTION", PF_DATA_ONE, 1,
     "r G (stress)", P1(p_none)},
    {"SECTION CONTROLS", "hourglass control of the sections that name it", 0, PF_REPEAT_ANY,
     NULL, PF_DATA_NONE, 0, "", P1(p_sctl)},
    KW_ANY("AMPLITUDE", "a tabular or smooth-step amplitude", "time, value pairs", p_amp),
    {"TOOL", "an analytic rigid tool with a reference point", 0, PF_REPEAT_ANY, NULL,
     PF_DATA_ONE, 0, "reference point x, y, z[, axis x, y, z]", P1(p_tool)},
    KW_ANY("SURFACE INTERACTION", "a contact law", "USER: the props", p_surfint),
    KW_ANY("SURFACE", "a ply's surface (driver/cases/form_ply_case.h), or the nodes a tool "
           "acts on", "element set[, SPOS | SNEG] | TYPE=NODE: node set or number",
           p_surface),
    {"FRICTION", "Coulomb friction", 0, PF_REPEAT_ANY, "SURFACE INTERACTION", PF_DATA_ONE, 1,
     "mu", P1(p_none)},
    {"CONTACT DAMPING", "damping of the normal penalty", 0, PF_REPEAT_ANY,
     "SURFACE INTERACTION", PF_DATA_ONE, 1, "fraction of critical", P1(p_cdamp)},
    {"CONTACT PAIR", "the blank against tools, or ply against ply", 0, PF_REPEAT_ANY, NULL,
     PF_DATA_MANY, 2, "blank element set or surface, tool | slave surface, master surface",
     P1(p_cpair)},
    {NULL, NULL, 0, 0, NULL, 0, 0, NULL, NULL}};
static const pf_kw_spec kw_step[] = {
    {"STEP", "the explicit step", 1, 1, NULL, PF_DATA_NONE, 0, "", P1(p_step)},
    {"DYNAMIC", "central differences", 1, 1, NULL, PF_DATA_ONE, 0, "[dt], time",
     P1(p_dynamic)},
    {"FIXED MASS SCALING", "mass scaling at the start", 0, 1, NULL, PF_DATA_NONE, 0, "",
     P1(p_fms)},
    {"VARIABLE MASS SCALING", "mass scaling during the step", 0, 1, NULL, PF_DATA_NONE, 0,
     "", P1(p_vms)},
    {"BOUNDARY", "fixed or moving degrees of freedom", 0, PF_REPEAT_ANY, NULL, PF_DATA_MANY,
     0, "node|set, first dof[, last dof[, value]]", P1(p_bc)},
    {"CLOAD", "concentrated forces", 0, PF_REPEAT_ANY, NULL, PF_DATA_MANY, 3,
     "node|set, dof, value", P1(p_cload)},
    {"BULK VISCOSITY", "linear (and quadratic) bulk viscosity", 0, 1, NULL, PF_DATA_ONE, 0,
     "b1[, b2]", P1(p_none)},
    {"OUTPUT", "output intervals", 0, 2, NULL, PF_DATA_NONE, 0, "", P1(p_output)},
    {"END STEP", "", 1, 1, NULL, PF_DATA_NONE, 0, "", P1(p_none)},
    {NULL, NULL, 0, 0, NULL, 0, 0, NULL, NULL}};

static const pf_kw_piece piece_mesh = {"forming mesh", "nodes, elements, sets, sections",
                                       kw_mesh};
static const pf_kw_piece piece_step = {"explicit step", "the step, its loads and outputs",
                                       kw_step};
const pf_schema pf_form_case_schema = {
    "form", NULL, "forming",
    "an explicit forming job: membranes, shells, ply stacks, rigid tools",
    (const pf_kw_piece *const[]){&piece_mesh, &pf_material_piece, &pf_section_piece, &piece_step,
                                 NULL}};

/* ---- helpers ---- */

static int fail(const pf_inp_kw *kw, int line, char *err, size_t errlen, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

static int fail(const pf_inp_kw *kw, int line, char *err, size_t errlen, const char *fmt, ...)
{
    char msg[700];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    snprintf(err, errlen, "%s:%d: %s", pf_inp_file(kw),
             line < 0 ? pf_inp_line(kw) : pf_inp_data_lineno(kw, line), msg);
    return -1;
}

static void where(const pf_inp_kw *kw, char *buf, size_t n)
{
    snprintf(buf, n, "%s:%d", pf_inp_file(kw), pf_inp_line(kw));
}

static int field_int(const pf_inp_kw *kw, int line, int field, int *out, char *err,
                     size_t errlen)
{
    return pf_kw_data_int(kw, line, field, -1000000000, 1000000000, "number", out, err,
                          errlen);
}

/* ---- mesh ---- */

static int read_nodes(pf_form_mesh *m, const pf_inp_kw *kw, char *err, size_t errlen)
{
    const char *nset = NULL;
    if (pf_kw_string(&piece_mesh, kw, "NSET", &nset, err, errlen))
        return -1;
    char w[300];
    where(kw, w, sizeof w);
    pf_form_set *s = nset ? pf_form_mesh_set(m, PF_FORM_NSET, nset, w) : NULL;
    for (int l = 0; l < pf_inp_data_lines(kw); l++) {
        int nf = pf_inp_data_fields(kw, l), id;
        double x[3] = {0, 0, 0};
        if (nf < 3 || nf > 4)
            return fail(kw, l, err, errlen, "*NODE takes number, x, y[, z], not %d fields",
                        nf);
        if (field_int(kw, l, 0, &id, err, errlen))
            return -1;
        for (int i = 1; i < nf; i++)
            if (pf_inp_data_double(kw, l, i, &x[i - 1], err, errlen))
                return -1;
        if (pf_form_mesh_add_node(m, id, x, err, errlen) || (s && pf_form_set_add(s, id)))
            return -1;
    }
    return 0;
}

/* carry: S4R blocks go into the mesh too (shells alone, form_alone_case.h). */
static int read_elements(pf_form_mesh *m, const pf_inp_kw *kw, int carry, char *err,
                         size_t errlen)
{
    int type = 0;
    const char *elset = NULL;
    if (pf_kw_choice(&piece_mesh, kw, "TYPE", &type, err, errlen) ||
        pf_kw_string(&piece_mesh, kw, "ELSET", &elset, err, errlen))
        return -1;
    if (type == 2 && !carry)
        return 0;   /* S4R: read with its section (driver/cases/form_shell_case.h) */
    int nen = type == 1 ? 3 : 4;
    char w[300];
    where(kw, w, sizeof w);
    pf_form_set *s = elset ? pf_form_mesh_set(m, PF_FORM_ELSET, elset, w) : NULL;
    for (int l = 0; l < pf_inp_data_lines(kw); l++) {
        int id, nodes[4];
        if (pf_inp_data_fields(kw, l) != nen + 1)
            return fail(kw, l, err, errlen, "a %s element takes its number and %d nodes",
                        elem_types[type], nen);
        if (field_int(kw, l, 0, &id, err, errlen))
            return -1;
        for (int a = 0; a < nen; a++)
            if (field_int(kw, l, a + 1, &nodes[a], err, errlen))
                return -1;
        if (pf_form_mesh_add_element(m, id, nen, nodes, err, errlen) ||
            (s && pf_form_set_add(s, id)))
            return -1;
    }
    return 0;
}

static int read_set(pf_form_mesh *m, const pf_inp_kw *kw, int kind, char *err, size_t errlen)
{
    const char *name = NULL;
    int gen = 0;
    const char *param = kind == PF_FORM_NSET ? "NSET" : "ELSET";
    if (pf_kw_string(&piece_mesh, kw, param, &name, err, errlen) ||
        pf_kw_flag(&piece_mesh, kw, "GENERATE", &gen, err, errlen))
        return -1;
    char w[300];
    where(kw, w, sizeof w);
    pf_form_set *s = pf_form_mesh_set(m, kind, name, w);
    for (int l = 0; s && l < pf_inp_data_lines(kw); l++) {
        int nf = pf_inp_data_fields(kw, l);
        if (gen) {
            int a, b, st = 1;
            if ((nf != 2 && nf != 3) || field_int(kw, l, 0, &a, err, errlen) ||
                field_int(kw, l, 1, &b, err, errlen) ||
                (nf == 3 && field_int(kw, l, 2, &st, err, errlen)))
                return *err ? -1 : fail(kw, l, err, errlen, "GENERATE takes first, last[, "
                                        "step]");
            if (st < 1 || b < a)
                return fail(kw, l, err, errlen, "GENERATE needs first <= last and step >= 1");
            for (long i = a; i <= b; i += st)
                if (pf_form_set_add(s, (int)i))
                    return fail(kw, l, err, errlen, "out of memory for %s %s of %d members",
                                param, name, s->n + 1);
            continue;
        }
        for (int f = 0; f < nf; f++) {
            const char *txt = pf_inp_data_field(kw, l, f);
            double x;
            if (!*txt)
                continue;
            if (pf_inp_number(txt, &x) == 0) {
                int id;
                if (field_int(kw, l, f, &id, err, errlen) || pf_form_set_add(s, id))
                    return -1;
                continue;
            }
            const pf_form_set *o = pf_form_mesh_find_set(m, kind, txt);
            if (!o)
                return fail(kw, l, err, errlen, "no set %s defined before this line", txt);
            int n = o->n;
            for (int i = 0; i < n; i++)
                if (pf_form_set_add(s, m->sets[kind][o - m->sets[kind]].item[i]))
                    return -1;
        }
    }
    return s ? 0 : fail(kw, -1, err, errlen, "out of memory for %s %s", param, name);
}

/* *BLANK: nx x ny M3D4R on [-L/2, L/2] x [-W/2, W/2] at height Z. */
static int read_blank(pf_form_mesh *m, const pf_inp_kw *kw, char *err, size_t errlen)
{
    double L = 0, W = 0, h = 0, z = 0;
    const char *name = "BLANK";
    int n0 = 1, e0 = 1;
    if (pf_kw_real(&piece_mesh, kw, "LENGTH", &L, err, errlen) ||
        pf_kw_real(&piece_mesh, kw, "WIDTH", &W, err, errlen) ||
        pf_kw_real(&piece_mesh, kw, "SIZE", &h, err, errlen) ||
        pf_kw_real(&piece_mesh, kw, "Z", &z, err, errlen) ||
        pf_kw_string(&piece_mesh, kw, "NAME", &name, err, errlen) ||
        pf_kw_int(&piece_mesh, kw, "FIRST NODE", &n0, err, errlen) ||
        pf_kw_int(&piece_mesh, kw, "FIRST ELEMENT", &e0, err, errlen))
        return -1;
    double rx = L / h, ry = W / h;
    if (rx > 2000.0 || ry > 2000.0)
        return fail(kw, -1, err, errlen, "*BLANK of more than 2000 elements along an edge");
    int nx = (int)fmax(1.0, floor(rx + 0.5)), ny = (int)fmax(1.0, floor(ry + 0.5));
    char w[300], sn[PF_FORM_NAME_MAX];
    where(kw, w, sizeof w);
    static const char *const sfx[] = {"", "_XMIN", "_XMAX", "_YMIN", "_YMAX"};
    pf_form_set *s[5];
    for (int k = 0; k < 5; k++) {
        snprintf(sn, sizeof sn, "%s%s", name, sfx[k]);
        if (!(s[k] = pf_form_mesh_set(m, PF_FORM_NSET, sn, w)))
            return fail(kw, -1, err, errlen, "out of memory for node set %s", sn);
    }
    pf_form_set *es = pf_form_mesh_set(m, PF_FORM_ELSET, name, w);
    for (int j = 0; j <= ny; j++)
        for (int i = 0; i <= nx; i++) {
            int id = n0 + j * (nx + 1) + i;
            double x[3] = {-0.5 * L + L * i / nx, -0.5 * W + W * j / ny, z};
            if (pf_form_mesh_add_node(m, id, x, err, errlen))
                return -1;
            int in[5] = {1, i == 0, i == nx, j == 0, j == ny};
            for (int k = 0; k < 5; k++)
                if (in[k] && pf_form_set_add(s[k], id))
                    return fail(kw, -1, err, errlen, "out of memory for node set %s%s of %d "
                                "members", name, sfx[k], s[k]->n + 1);
        }
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            int a = n0 + j * (nx + 1) + i, id = e0 + j * nx + i;
            int nodes[4] = {a, a + 1, a + nx + 2, a + nx + 1};
            if (pf_form_mesh_add_element(m, id, 4, nodes, err, errlen) || !es ||
                pf_form_set_add(es, id))
                return *err ? -1 : fail(kw, -1, err, errlen, "out of memory for element set "
                                        "%s of %d members", name, es ? es->n + 1 : 1);
        }
    return 0;
}

static int read_mesh(pf_form_case *fc, const pf_inp *inp, char *err, size_t errlen)
{
    for (int i = 0; i < pf_inp_count(inp); i++) {
        const pf_inp_kw *kw = pf_inp_kw_at(inp, i);
        const char *k = pf_inp_keyword(kw);
        int rc = 0;
        if (strcmp(k, "NODE") == 0)
            rc = read_nodes(&fc->mesh, kw, err, errlen);
        else if (strcmp(k, "ELEMENT") == 0)
            rc = read_elements(&fc->mesh, kw, fc->alone, err, errlen);
        else if (strcmp(k, "NSET") == 0)
            rc = read_set(&fc->mesh, kw, PF_FORM_NSET, err, errlen);
        else if (strcmp(k, "ELSET") == 0)
            rc = read_set(&fc->mesh, kw, PF_FORM_ELSET, err, errlen);
        else if (strcmp(k, "BLANK") == 0)
            rc = read_blank(&fc->mesh, kw, err, errlen);
        if (rc)
            return -1;
    }
    if (pf_form_mesh_finish(&fc->mesh, err, errlen)) {
        char msg[600];
        snprintf(msg, sizeof msg, "%s", err);
        snprintf(err, errlen, "%s: %s%s", pf_inp_file(pf_inp_kw_at(inp, 0)), msg,
                 !fc->alone && pf_form_shell_any(inp) ? " (with membrane elements in the case, S4R "
                 "elements overlay them: a ply of S4R alone beside overlaid plies is not "
                 "supported)" : "");
        return -1;
    }
    return 0;
}

/* ---- materials, orientations, sections ---- */

static int material_index(pf_form_case *fc, const pf_inp *inp, const char *name, char *err,
                          size_t errlen)
{
    for (int k = 0; k < fc->nmat; k++)
        if (strcasecmp(fc->mat[k].name, name) == 0)
            return k;
    pf_material *m = realloc(fc->mat, (size_t)(fc->nmat + 1) * sizeof *m);
    if (!m) {
        snprintf(err, errlen, "out of memory for %d materials (%zu bytes)", fc->nmat + 1,
                 (size_t)(fc->nmat + 1) * sizeof *m);
        return -1;
    }
    fc->mat = m;
    if (pf_material_read(inp, name, &fc->mat[fc->nmat], err, errlen))
        return -1;
    return fc->nmat++;
}

int pf_form_orient_read(const pf_inp *inp, const char *name, pf_form_orient *o, char *err,
                        size_t errlen)
{
    for (int i = pf_inp_find(inp, "ORIENTATION", -1); i >= 0;
         i = pf_inp_find(inp, "ORIENTATION", i)) {
        const pf_inp_kw *kw = pf_inp_kw_at(inp, i);
        const char *n = pf_inp_param(kw, "NAME");
        if (!n || strcasecmp(n, name) != 0)
            continue;
        int nl = pf_inp_data_lines(kw), nf = nl > 0 ? pf_inp_data_fields(kw, 0) : 0;
        if (nl < 1 || nl > 2 || (nf != 6 && nf != 9))
            return fail(kw, -1, err, errlen, "*ORIENTATION takes a line a1, a2, a3, b1, b2, "
                        "b3[, c1, c2, c3] and optionally 3, angle");
        for (int j = 0; j < 3; j++)
            if (pf_inp_data_double(kw, 0, j, &o->a[j], err, errlen))
                return -1;
        if (!(fabs(o->a[0]) + fabs(o->a[1]) + fabs(o->a[2]) > 0.0))
            return fail(kw, 0, err, errlen, "the point a on axis 1 is the origin");
        o->given = 1, o->angle = 0.0;
        if (nl == 2) {
            int ax;
            double ang = 0.0;
            if (pf_inp_data_fields(kw, 1) != 2 ||
                pf_kw_data_int(kw, 1, 0, 3, 3, "rotation axis (3: the normal)", &ax, err,
                               errlen) ||
                pf_inp_data_double(kw, 1, 1, &ang, err, errlen))
                return *err ? -1 : fail(kw, 1, err, errlen, "the second line is 3, angle");
            o->angle = ang * M_PI / 180.0;
        }
        return 0;
    }
    snprintf(err, errlen, "no *ORIENTATION, NAME=%s", name);
    return -1;
}

/* *SECTION CONTROLS, NAME=name (none: the defaults) and the *HOURGLASS
 * STIFFNESS right after the section at index at. */
static int read_hourglass(const pf_inp *inp, int at, const char *name, pf_form_hgctl *hg,
                          char *err, size_t errlen)
{
    const pf_inp_kw *kw = pf_inp_kw_at(inp, at);
    if (at + 1 < pf_inp_count(inp) &&
        strcmp(pf_inp_keyword(pf_inp_kw_at(inp, at + 1)), "HOURGLASS STIFFNESS") == 0) {
        const pf_inp_kw *hs = pf_inp_kw_at(inp, at + 1);
        if (pf_inp_data_double(hs, 0, 0, &hg->stiffness, err, errlen))
            return -1;
        if (!(hg->stiffness > 0.0) || !isfinite(hg->stiffness))
            return fail(hs, 0, err, errlen, "the hourglass stiffness must be > 0, not %g",
                        hg->stiffness);
        if (at + 2 < pf_inp_count(inp) &&
            strcmp(pf_inp_keyword(pf_inp_kw_at(inp, at + 2)), "HOURGLASS STIFFNESS") == 0)
            return fail(pf_inp_kw_at(inp, at + 2), -1, err, errlen, "a second *HOURGLASS "
                        "STIFFNESS for the same section");
    }
    if (!name)
        return 0;
    for (int i = pf_inp_find(inp, "SECTION CONTROLS", -1); i >= 0;
         i = pf_inp_find(inp, "SECTION CONTROLS", i)) {
        const pf_inp_kw *c = pf_inp_kw_at(inp, i);
        if (strcasecmp(pf_inp_param(c, "NAME"), name) != 0)
            continue;
        int form = 0;
        if (pf_kw_choice(&piece_mesh, c, "HOURGLASS", &form, err, errlen) ||
            pf_kw_real(&piece_mesh, c, "DISPLACEMENT HOURGLASS", &hg->scale, err, errlen))
            return -1;
        hg->viscous = form == 1, hg->enhanced = form == 2;
        return 0;
    }
    return fail(kw, -1, err, errlen, "no *SECTION CONTROLS, NAME=%s", name);
}

static int read_section(pf_form_case *fc, const pf_inp *inp, int at, char *err,
                        size_t errlen)
{
    const pf_inp_kw *kw = pf_inp_kw_at(inp, at);
    const char *elset = NULL, *mat = NULL, *ori = NULL, *ctl = NULL;
    double h;
    if (pf_kw_string(&piece_mesh, kw, "ELSET", &elset, err, errlen) ||
        pf_kw_string(&piece_mesh, kw, "MATERIAL", &mat, err, errlen) ||
        pf_kw_string(&piece_mesh, kw, "ORIENTATION", &ori, err, errlen) ||
        pf_kw_string(&piece_mesh, kw, "CONTROLS", &ctl, err, errlen) ||
        pf_inp_data_double(kw, 0, 0, &h, err, errlen))
        return -1;
    if (!(h > 0.0))
        return fail(kw, 0, err, errlen, "the membrane thickness must be > 0, not %g", h);
    const pf_form_set *s = pf_form_mesh_find_set(&fc->mesh, PF_FORM_ELSET, elset);
    if (!s)
        return fail(kw, -1, err, errlen, "no *ELSET %s", elset);
    pf_form_section sec = {0};
    char msg[700] = "";
    sec.thickness = h;
    if (read_hourglass(inp, at, ctl, &sec.hg, err, errlen))
        return -1;
    if ((sec.mat = material_index(fc, inp, mat, msg, sizeof msg)) < 0 ||
        (ori && pf_form_orient_read(inp, ori, &sec.orient, msg, sizeof msg)))
        return fail(kw, -1, err, errlen, "%s", msg);
    for (int i = 0; i < s->n; i++) {
        pf_form_section *t = &fc->sec[s->item[i]];
        if (t->thickness > 0.0)
            return fail(kw, -1, err, errlen, "element %d is in two *MEMBRANE SECTIONs",
                        fc->mesh.elem_id[s->item[i]]);
        *t = sec;
    }
    return 0;
}

static int read_sections(pf_form_case *fc, const pf_inp *inp, char *err, size_t errlen)
{
    fc->sec = calloc((size_t)fc->mesh.nelem, sizeof *fc->sec);
    if (!fc->sec)
        return fail(pf_inp_kw_at(inp, 0), -1, err, errlen, "out of memory for the sections "
                    "of %d elements (%zu bytes)", fc->mesh.nelem,
                    (size_t)fc->mesh.nelem * sizeof *fc->sec);
    for (int i = pf_inp_find(inp, "MEMBRANE SECTION", -1); i >= 0;
         i = pf_inp_find(inp, "MEMBRANE SECTION", i))
        if (read_section(fc, inp, i, err, errlen))
            return -1;
    for (int e = 0; e < fc->mesh.nelem && !fc->alone; e++)   /* alone: form_alone_case.h */
        if (!(fc->sec[e].thickness > 0.0)) {
            snprintf(err, errlen, "%s: element %d is in no *MEMBRANE SECTION",
                     pf_inp_file(pf_inp_kw_at(inp, 0)), fc->mesh.elem_id[e]);
            return -1;
        }
    fc->matl = calloc((size_t)fc->nmat, sizeof *fc->matl);
    if (!fc->matl)
        return fail(pf_inp_kw_at(inp, 0), -1, err, errlen, "out of memory (the materials)");
    for (int k = 0; k < fc->nmat; k++) {
        fc->matl[k].mat = &fc->mat[k];
        pf_xblock_name(fc->mat[k].name, fc->matl[k].name);
    }
    return 0;
}

/* ---- tools and contact ---- */

static int tool_index(const pf_form_case *fc, const char *name)
{
    for (int k = 0; k < fc->ntools; k++)
        if (strcasecmp(fc->tools[k].tool.name, name) == 0)
            return k;
    return -1;
}

static int read_tool(pf_form_case *fc, const pf_inp_kw *kw, char *err, size_t errlen)
{
    pf_form_tool_def *d = realloc(fc->tools, (size_t)(fc->ntools + 1) * sizeof *d);
    if (!d)
        return fail(kw, -1, err, errlen, "out of memory for %d tools (%zu bytes)",
                    fc->ntools + 1, (size_t)(fc->ntools + 1) * sizeof *d);
    fc->tools = d;
    d = &fc->tools[fc->ntools];
    memset(d, 0, sizeof *d);
    const char *name = NULL;
    int type = 0, shank = 0;
    if (pf_kw_string(&piece_mesh, kw, "NAME", &name, err, errlen) ||
        pf_kw_choice(&piece_mesh, kw, "TYPE", &type, err, errlen) ||
        pf_kw_real(&piece_mesh, kw, "RADIUS", &d->tool.radius, err, errlen) ||
        pf_kw_real(&piece_mesh, kw, "FILLET", &d->tool.fillet, err, errlen) ||
        pf_kw_flag(&piece_mesh, kw, "SHANK", &shank, err, errlen) ||
        pf_kw_real(&piece_mesh, kw, "MASS", &d->mass, err, errlen))
        return -1;
    if (tool_index(fc, name) >= 0 || pf_form_mesh_find_set(&fc->mesh, PF_FORM_NSET, name))
        return fail(kw, -1, err, errlen, "the name %s is taken (a tool or a node set)", name);
    static const pf_form_tool_kind kinds[] = {PF_FORM_TOOL_PLANE, PF_FORM_TOOL_SPHERE,
                                              PF_FORM_TOOL_DIE, PF_FORM_TOOL_CYLINDER};
    d->tool.kind = kinds[type], d->tool.shank = shank;
    snprintf(d->tool.name, sizeof d->tool.name, "%s", name);
    int nf = pf_inp_data_fields(kw, 0);
    if (nf != 3 && nf != 6)
        return fail(kw, 0, err, errlen, "*TOOL takes the reference point x, y, z and the "
                    "axis x, y, z");
    double axis[3] = {0, 0, 1};
    for (int i = 0; i < 3; i++)
        if (pf_inp_data_double(kw, 0, i, &d->tool.ref[i], err, errlen) ||
            (nf == 6 && pf_inp_data_double(kw, 0, 3 + i, &axis[i], err, errlen)))
            return -1;
    double l = sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    if (!(l > 0.0))
        return fail(kw, 0, err, errlen, "the tool's axis is zero");
    for (int i = 0; i < 3; i++)
        d->tool.axis[i] = axis[i] / l;
    d->law.kind = PF_FORM_LAW_COULOMB, d->law.scale_penalty = 1.0;
    char msg[600];
    if (pf_form_tool_check(&d->tool, msg, sizeof msg))
        return fail(kw, -1, err, errlen, "%s", msg);
    fc->ntools++;
    return 0;
}

static int field_nodes(const pf_form_case *fc, const pf_inp_kw *kw, int l, const int **nodes,
                       int *n, int *one, int *set, int *tool, char *err, size_t errlen);

static const pf_inp_kw *find_surface(const pf_inp *inp, const char *name)
{
    for (int i = pf_inp_find(inp, "SURFACE", -1); i >= 0; i = pf_inp_find(inp, "SURFACE", i)) {
        const char *n = pf_inp_param(pf_inp_kw_at(inp, i), "NAME");
        if (n && strcasecmp(n, name) == 0)
            return pf_inp_kw_at(inp, i);
    }
    return NULL;
}

/* Marks the nodes of the elements of element set `name` in touch; 0 if
 * there is no such set. */
static int mark_elset(const pf_form_mesh *m, const char *name, unsigned char *touch)
{
    const pf_form_set *s = pf_form_mesh_find_set(m, PF_FORM_ELSET, name);
    for (int i = 0; s && i < s->n; i++)
        for (int a = 0; a < pf_form_mesh_nen(m, s->item[i]); a++)
            touch[m->conn[4 * s->item[i] + a]] = 1;
    return s != NULL;
}

/* Marks in touch the nodes of the slave `name` of a tool's pair (line l of
 * kw): an element set, or a *SURFACE of element sets or (TYPE=NODE) of node
 * sets and node numbers, as Abaqus takes a node-based slave surface. */
static int mark_slave(const pf_form_case *fc, const pf_inp *inp, const pf_inp_kw *kw, int l,
                      const char *name, unsigned char *touch, char *err, size_t errlen)
{
    const pf_inp_kw *sk = find_surface(inp, name);
    if (!sk) {
        if (!mark_elset(&fc->mesh, name, touch))
            return fail(kw, l, err, errlen, "no *ELSET or *SURFACE %s (the blank's surface)",
                        name);
        return 0;
    }
    const char *type = pf_inp_param(sk, "TYPE");
    int by_node = type && strcasecmp(type, "NODE") == 0;
    for (int d = 0; d < pf_inp_data_lines(sk); d++) {
        const char *set = pf_inp_data_field(sk, d, 0);
        if (!by_node) {
            if (!mark_elset(&fc->mesh, set, touch))
                return fail(sk, d, err, errlen, "no *ELSET %s (surface %s)", set, name);
            continue;
        }
        const int *nodes;
        int n, one, ns, tool;
        if (pf_inp_data_fields(sk, d) != 1)
            return fail(sk, d, err, errlen, "a *SURFACE, TYPE=NODE line is one node set or "
                        "node number");
        if (field_nodes(fc, sk, d, &nodes, &n, &one, &ns, &tool, err, errlen))
            return -1;
        if (tool >= 0)
            return fail(sk, d, err, errlen, "surface %s: %s is a tool, not nodes of the blank",
                        name, set);
        for (int i = 0; i < n; i++)
            touch[nodes[i]] = 1;
    }
    return 0;
}

static int read_tools(pf_form_case *fc, const pf_inp *inp, char *err, size_t errlen)
{
    for (int i = pf_inp_find(inp, "TOOL", -1); i >= 0; i = pf_inp_find(inp, "TOOL", i))
        if (read_tool(fc, pf_inp_kw_at(inp, i), err, errlen))
            return -1;
    size_t nn = (size_t)fc->mesh.nnode;
    fc->touch = calloc((size_t)fc->ntools * nn + 1, 1);
    if (!fc->touch) {
        snprintf(err, errlen, "out of memory for the contact nodes of %d tools", fc->ntools);
        return -1;
    }
    for (int i = pf_inp_find(inp, "CONTACT PAIR", -1); i >= 0;
         i = pf_inp_find(inp, "CONTACT PAIR", i)) {
        const pf_inp_kw *kw = pf_inp_kw_at(inp, i);
        const char *inter = pf_inp_param(kw, "INTERACTION");
        for (int l = 0; l < pf_inp_data_lines(kw); l++) {
            const char *blank = pf_inp_data_field(kw, l, 0), *tool = pf_inp_data_field(kw, l, 1);
            int t = tool_index(fc, tool);
            if (t < 0 && pf_form_surface_exists(inp, tool))
                continue;   /* ply against ply: pf_form_plies_read */
            if (t < 0)
                return fail(kw, l, err, errlen, "no *TOOL, NAME=%s", tool);
            unsigned char *touch = fc->touch + (size_t)t * nn;
            if (mark_slave(fc, inp, kw, l, blank, touch, err, errlen))
                return -1;
            fc->tools[t].tool.touch = touch;
            char msg[600];
            if (pf_form_law_read(inp, &fc->inter, inter, PF_CENTRY_VFRICTION, &fc->tools[t].law,
                                 msg, sizeof msg))
                return fail(kw, -1, err, errlen, "%s", msg);
        }
    }
    return 0;
}

/* ---- amplitudes, boundary conditions, loads ---- */

static int read_amplitudes(pf_form_case *fc, const pf_inp *inp, char *err, size_t errlen)
{
    for (int i = pf_inp_find(inp, "AMPLITUDE", -1); i >= 0; i = pf_inp_find(inp, "AMPLITUDE", i)) {
        const pf_inp_kw *kw = pf_inp_kw_at(inp, i);
        pf_form_amp *a = realloc(fc->amp, (size_t)(fc->namp + 1) * sizeof *a);
        if (!a)
            return fail(kw, -1, err, errlen, "out of memory for %d amplitudes (%zu bytes)",
                        fc->namp + 1, (size_t)(fc->namp + 1) * sizeof *a);
        fc->amp = a;
        a = &fc->amp[fc->namp++];
        memset(a, 0, sizeof *a);
        snprintf(a->name, sizeof a->name, "%s", pf_inp_param(kw, "NAME"));
        if (pf_kw_choice(&piece_mesh, kw, "DEFINITION", &a->definition, err, errlen))
            return -1;
        double *v = NULL;
        int n = 0;
        if (pf_inp_data_doubles(kw, &v, &n, err, errlen))
            return -1;
        if (n < 2 || n % 2) {
            free(v);
            return fail(kw, -1, err, errlen, "*AMPLITUDE takes pairs time, value (%d values)", n);
        }
        a->n = n / 2;
        a->t = malloc((size_t)a->n * sizeof(double));
        a->a = malloc((size_t)a->n * sizeof(double));
        if (!a->t || !a->a) {
            free(v);
            return fail(kw, -1, err, errlen, "out of memory for amplitude %s of %d points "
                        "(%zu bytes)", a->name, a->n, 2 * (size_t)a->n * sizeof(double));
        }
        for (int k = 0; k < a->n; k++) {
            a->t[k] = v[2 * k], a->a[k] = v[2 * k + 1];
            if (k > 0 && !(a->t[k] > a->t[k - 1])) {
                free(v);
                return fail(kw, -1, err, errlen, "*AMPLITUDE %s: times must increase", a->name);
            }
        }
        free(v);
    }
    return 0;
}

static int find_amp(const pf_form_case *fc, const pf_inp_kw *kw, const char *piece_param,
                    const pf_kw_piece *p, const pf_form_amp **amp, char *err, size_t errlen)
{
    const char *name = NULL;
    *amp = NULL;
    if (pf_kw_string(p, kw, piece_param, &name, err, errlen))
        return -1;
    if (!name)
        return 0;
    for (int k = 0; k < fc->namp; k++)
        if (strcasecmp(fc->amp[k].name, name) == 0) {
            *amp = &fc->amp[k];
            return 0;
        }
    return fail(kw, -1, err, errlen, "no *AMPLITUDE, NAME=%s", name);
}

/* The nodes a data field names: a node number, a node set or a tool (its
 * reference point: *n = 0, *tool its index).  *set is the set's index (-1
 * for a number or a tool). */
static int field_nodes(const pf_form_case *fc, const pf_inp_kw *kw, int l, const int **nodes,
                       int *n, int *one, int *set, int *tool, char *err, size_t errlen)
{
    const char *txt = pf_inp_data_field(kw, l, 0);
    double x;
    *set = -1;
    if ((*tool = tool_index(fc, txt)) >= 0) {
        *nodes = NULL, *n = 0;
        return 0;
    }
    if (pf_inp_number(txt, &x) == 0) {
        int id;
        if (field_int(kw, l, 0, &id, err, errlen))
            return -1;
        if ((*one = pf_form_mesh_node_index(&fc->mesh, id)) < 0)
            return fail(kw, l, err, errlen, "node %d is not defined", id);
        *nodes = one, *n = 1;
        return 0;
    }
    const pf_form_set *s = pf_form_mesh_find_set(&fc->mesh, PF_FORM_NSET, txt);
    if (!s)
        return fail(kw, l, err, errlen, "no node or *NSET called %s", txt);
    *nodes = s->item, *n = s->n, *set = (int)(s - fc->mesh.sets[PF_FORM_NSET]);
    return 0;
}

static int add_monitor(pf_form_case *fc, int set, int tool, int dof)
{
    for (int k = 0; k < fc->nmon; k++)
        if (fc->mon[k].set == set && fc->mon[k].tool == tool && fc->mon[k].dof == dof)
            return 0;
    pf_form_monitor *m = realloc(fc->mon, (size_t)(fc->nmon + 1) * sizeof *m);
    if (!m)
        return -1;
    fc->mon = m;
    m = &fc->mon[fc->nmon++];
    m->set = set, m->tool = tool, m->dof = dof;
    snprintf(m->name, sizeof m->name, "%s",
             set >= 0 ? fc->mesh.sets[PF_FORM_NSET][set].name : fc->tools[tool].tool.name);
    return 0;
}

static int push_bc(pf_form_case *fc, const pf_form_bc *b)
{
    pf_form_bc *a = realloc(fc->bc, (size_t)(fc->nbc + 1) * sizeof *a);
    if (!a)
        return -1;
    fc->bc = a;
    fc->bc[fc->nbc++] = *b;
    return 0;
}

/* The dof range of a *BOUNDARY line: first[, last] or ENCASTRE / PINNED. */
static int bc_dofs(const pf_inp_kw *kw, int l, int *d0, int *d1, double *value, int rot,
                   char *err, size_t errlen)
{
    int nf = pf_inp_data_fields(kw, l);
    const char *f1 = pf_inp_data_field(kw, l, 1);
    *value = 0.0;
    if (nf == 2 && (strcasecmp(f1, "ENCASTRE") == 0 || strcasecmp(f1, "PINNED") == 0)) {
        *d0 = 1, *d1 = rot && strcasecmp(f1, "ENCASTRE") == 0 ? 6 : 3;
        return 0;
    }
    if (nf < 2 || nf > 4)
        return fail(kw, l, err, errlen, "*BOUNDARY takes node|set, first dof[, last dof[, "
                    "value]]");
    if (pf_kw_data_int(kw, l, 1, 1, 6, "first dof", d0, err, errlen))
        return -1;
    *d1 = *d0;
    if (nf >= 3 && *pf_inp_data_field(kw, l, 2) &&
        pf_kw_data_int(kw, l, 2, *d0, 6, "last dof", d1, err, errlen))
        return -1;
    if (nf == 4 && pf_inp_data_double(kw, l, 3, value, err, errlen))
        return -1;
    if (*d1 > 3 && !rot)
        return fail(kw, l, err, errlen, "dof %d: a membrane node has only the displacements "
                    "1..3", *d1);
    return 0;
}

static int read_boundary(pf_form_case *fc, const pf_inp_kw *kw, int in_step, char *err,
                         size_t errlen)
{
    int type = 0;
    const pf_form_amp *amp;
    if (pf_kw_choice(&piece_step, kw, "TYPE", &type, err, errlen) ||
        find_amp(fc, kw, "AMPLITUDE", &piece_step, &amp, err, errlen))
        return -1;
    for (int l = 0; l < pf_inp_data_lines(kw); l++) {
        const int *nodes;
        int n, one, set, tool, d0, d1;
        double value;
        if (field_nodes(fc, kw, l, &nodes, &n, &one, &set, &tool, err, errlen) ||
            bc_dofs(kw, l, &d0, &d1, &value, fc->shell.nel > 0, err, errlen))
            return -1;
        for (int d = d0; d <= d1; d++) {
            for (int i = 0; i < n; i++) {
                pf_form_bc b = {nodes[i], -1, d - 1, type == 1, value, amp};
                if (push_bc(fc, &b))
                    return fail(kw, l, err, errlen, "out of memory for %d boundary conditions",
                                fc->nbc + 1);
            }
            pf_form_bc bt = {-1, tool, d - 1, type == 1, value, amp};
            if (tool >= 0 && push_bc(fc, &bt))
                return fail(kw, l, err, errlen, "out of memory for %d boundary conditions",
                            fc->nbc + 1);
            if (in_step && (set >= 0 || tool >= 0) && d <= 3 &&
                add_monitor(fc, set, tool, d - 1))
                return fail(kw, l, err, errlen, "out of memory for %d reaction monitors",
                            fc->nmon + 1);
        }
    }
    return 0;
}

static int read_cload(pf_form_case *fc, const pf_inp_kw *kw, char *err, size_t errlen)
{
    const pf_form_amp *amp;
    if (find_amp(fc, kw, "AMPLITUDE", &piece_step, &amp, err, errlen))
        return -1;
    for (int l = 0; l < pf_inp_data_lines(kw); l++) {
        const int *nodes;
        int n, one, set, tool, dof;
        double value;
        if (field_nodes(fc, kw, l, &nodes, &n, &one, &set, &tool, err, errlen) ||
            pf_kw_data_int(kw, l, 1, 1, 3, "dof", &dof, err, errlen) ||
            pf_inp_data_double(kw, l, 2, &value, err, errlen))
            return -1;
        pf_form_cload *c = realloc(fc->cl, (size_t)(fc->ncl + n + 1) * sizeof *c);
        if (!c)
            return fail(kw, l, err, errlen, "out of memory for %d concentrated loads "
                        "(%zu bytes)", fc->ncl + n + 1, (size_t)(fc->ncl + n + 1) * sizeof *c);
        fc->cl = c;
        for (int i = 0; i < n; i++)
            fc->cl[fc->ncl++] = (pf_form_cload){nodes[i], -1, dof - 1, value, amp};
        if (tool >= 0)
            fc->cl[fc->ncl++] = (pf_form_cload){-1, tool, dof - 1, value, amp};
        if ((set >= 0 || tool >= 0) && add_monitor(fc, set, tool, dof - 1))
            return fail(kw, l, err, errlen, "out of memory for %d reaction monitors",
                        fc->nmon + 1);
    }
    return 0;
}

/* ---- the step ---- */

static int read_dynamic(pf_form_step *st, const pf_inp_kw *kw, char *err, size_t errlen)
{
    int direct = 0;
    st->scale = 1.0;
    if (pf_kw_flag(&piece_step, kw, "DIRECT USER CONTROL", &direct, err, errlen) ||
        pf_kw_real(&piece_step, kw, "SCALE FACTOR", &st->scale, err, errlen))
        return -1;
    if (pf_inp_data_fields(kw, 0) != 2)
        return fail(kw, 0, err, errlen, "*DYNAMIC, EXPLICIT takes [dt], time period");
    if (pf_inp_data_double(kw, 0, 1, &st->time, err, errlen) ||
        (direct && pf_inp_data_double(kw, 0, 0, &st->dt_fixed, err, errlen)))
        return -1;
    if (!(st->time > 0.0) || !isfinite(st->time))
        return fail(kw, 0, err, errlen, "the time period must be > 0, not %g", st->time);
    if (direct && !(st->dt_fixed > 0.0))
        return fail(kw, 0, err, errlen, "DIRECT USER CONTROL needs a time increment > 0");
    return 0;
}

static int read_mass_scaling(pf_form_step *st, const pf_inp_kw *kw, int variable, char *err,
                             size_t errlen)
{
    pf_form_mscale *ms = &st->ms;
    ms->kind = variable ? PF_MS_VARIABLE : PF_MS_FIXED;
    if ((!variable && pf_kw_real(&piece_step, kw, "FACTOR", &ms->factor, err, errlen)) ||
        pf_kw_real(&piece_step, kw, "DT", &ms->dt, err, errlen) ||
        pf_kw_choice(&piece_step, kw, "TYPE", &ms->type, err, errlen) ||
        (variable && pf_kw_int(&piece_step, kw, "FREQUENCY", &ms->frequency, err, errlen)))
        return -1;
    if (!(ms->factor > 0.0) && !(ms->dt > 0.0))
        return fail(kw, -1, err, errlen, "*FIXED MASS SCALING needs FACTOR= or DT=");
    return 0;
}

static int read_output(pf_form_step *st, const pf_inp_kw *kw, char *err, size_t errlen)
{
    int field = 0, hist = 0, n = 20;
    if (pf_kw_flag(&piece_step, kw, "FIELD", &field, err, errlen) ||
        pf_kw_flag(&piece_step, kw, "HISTORY", &hist, err, errlen) ||
        pf_kw_int(&piece_step, kw, "NUMBER INTERVAL", &n, err, errlen))
        return -1;
    if (field == hist)
        return fail(kw, -1, err, errlen, "*OUTPUT needs FIELD or HISTORY (one of them)");
    if (field)
        st->field_intervals = n;
    else
        st->history_intervals = n;
    return 0;
}

static int read_bulk(pf_form_step *st, const pf_inp_kw *kw, char *err, size_t errlen)
{
    double b2 = 1.2;
    int nf = pf_inp_data_fields(kw, 0);
    if (pf_inp_data_double(kw, 0, 0, &st->bulk_b1, err, errlen) ||
        (nf > 1 && pf_inp_data_double(kw, 0, 1, &b2, err, errlen)))
        return -1;
    if (!(st->bulk_b1 >= 0.0 && st->bulk_b1 < 0.5) || nf > 2)
        return fail(kw, 0, err, errlen, "*BULK VISCOSITY takes b1 in [0, 0.5)[, b2] (b2: "
                    "continuum elements only, not used by membranes)");
    return 0;
}

static int read_step(pf_form_case *fc, const pf_inp *inp, char *err, size_t errlen)
{
    pf_form_step *st = &fc->step;
    st->field_intervals = 20, st->history_intervals = 100, st->nthreads = 1;
    st->max_increments = PF_MAX_INC;
    st->bulk_b1 = 0.06;
    int in_step = 0;
    for (int i = 0; i < pf_inp_count(inp); i++) {
        const pf_inp_kw *kw = pf_inp_kw_at(inp, i);
        const char *k = pf_inp_keyword(kw);
        int rc = 0;
        if (strcmp(k, "STEP") == 0)
            in_step = 1;
        else if (strcmp(k, "END STEP") == 0)
            in_step = 2;
        else if (in_step != 1 && (strcmp(k, "DYNAMIC") == 0 || strcmp(k, "CLOAD") == 0 ||
                                  strcmp(k, "OUTPUT") == 0 || strstr(k, "MASS SCALING") ||
                                  strcmp(k, "BULK VISCOSITY") == 0))
            return fail(kw, -1, err, errlen, "*%s belongs between *STEP and *END STEP", k);
        else if (strcmp(k, "DYNAMIC") == 0)
            rc = read_dynamic(st, kw, err, errlen);
        else if (strcmp(k, "FIXED MASS SCALING") == 0)
            rc = read_mass_scaling(st, kw, 0, err, errlen);
        else if (strcmp(k, "VARIABLE MASS SCALING") == 0)
            rc = read_mass_scaling(st, kw, 1, err, errlen);
        else if (strcmp(k, "BOUNDARY") == 0)
            rc = read_boundary(fc, kw, in_step == 1, err, errlen);
        else if (strcmp(k, "CLOAD") == 0)
            rc = read_cload(fc, kw, err, errlen);
        else if (strcmp(k, "OUTPUT") == 0)
            rc = read_output(st, kw, err, errlen);
        else if (strcmp(k, "BULK VISCOSITY") == 0)
            rc = read_bulk(st, kw, err, errlen);
        if (rc)
            return -1;
    }
    if (st->ms.kind && st->ms.factor > 0.0 && st->ms.dt > 0.0) {
        snprintf(err, errlen, "%s: mass scaling takes FACTOR= or DT=, not both",
                 pf_inp_file(pf_inp_kw_at(inp, 0)));
        return -1;
    }
    return 0;
}

/* ---- the file ---- */

static int read_case(const pf_inp *inp, pf_form_case *fc, char *err, size_t errlen)
{
    memset(fc, 0, sizeof *fc);
    pf_form_mesh_init(&fc->mesh);
    if (pf_inp_count(inp) == 0) {
        snprintf(err, errlen, "the case file is empty");
        return -1;
    }
    fc->alone = pf_form_shell_alone(inp);
    if (pf_schema_check(inp, &pf_form_case_schema, err, errlen) || read_mesh(fc, inp, err, errlen) ||
        read_sections(fc, inp, err, errlen) ||
        pf_form_shell_case_read(inp, &fc->mesh, &fc->shell, err, errlen) ||
        pf_form_alone_sections(inp, fc, err, errlen) ||
        pf_form_inters_read(inp, &fc->inter, err, errlen) ||
        read_tools(fc, inp, err, errlen) ||
        pf_form_plies_read(inp, &fc->mesh, &fc->inter, &fc->pairs, &fc->npairs, err, errlen) ||
        pf_form_shell_ply_check(&fc->shell, &fc->mesh, fc->sec, fc->pairs, fc->npairs, err,
                                errlen) ||
        read_amplitudes(fc, inp, err, errlen) ||
        read_step(fc, inp, err, errlen)) {
        pf_form_case_free(fc);
        return -1;
    }
    return 0;
}

/* The case of the parsed file inp (NULL: the parse failed, its message in
 * err), which it frees. */
static int read_parsed(pf_inp *inp, pf_form_case *fc, char *err, size_t errlen)
{
    if (!inp) {
        memset(fc, 0, sizeof *fc);
        return -1;
    }
    int rc = read_case(inp, fc, err, errlen);
    pf_inp_free(inp);
    return rc;
}

int pf_form_case_read(const char *path, pf_form_case *fc, char *err, size_t errlen)
{
    return read_parsed(pf_inp_read(path, err, errlen), fc, err, errlen);
}

int pf_form_case_read_string(const char *text, const char *name, pf_form_case *fc, char *err,
                             size_t errlen)
{
    return read_parsed(pf_inp_read_string(text, name, err, errlen), fc, err, errlen);
}

void pf_form_case_free(pf_form_case *fc)
{
    pf_form_mesh_free(&fc->mesh);
    for (int k = 0; k < fc->nmat; k++)
        pf_material_free(&fc->mat[k]);
    free(fc->mat), free(fc->matl), free(fc->sec);
    for (int k = 0; k < fc->namp; k++)
        free(fc->amp[k].t), free(fc->amp[k].a);
    free(fc->amp), free(fc->bc), free(fc->cl), free(fc->tools), free(fc->touch), free(fc->mon);
    pf_form_shell_def_free(&fc->shell);
    for (int k = 0; k < fc->npairs; k++)
        pf_form_ply_pair_free(&fc->pairs[k]);
    free(fc->pairs);
    pf_form_inters_free(&fc->inter);
    memset(fc, 0, sizeof *fc);
}
