/* The keyword schema (driver/cases/schema.h): the validator and the typed
 * getters on a small schema of the test's own; every shipped case and plan
 * against its command's schema; and through the command line, the inputs
 * that used to be ignored or to overflow (misspelt keywords and parameters,
 * counts and seeds out of range, a stream without end), each ending in exit
 * status 2 with a message that names the input; `plyform help keywords` and
 * the generated part of docs/case-files.md. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <dirent.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>
#include <sys/wait.h>
#include <unistd.h>

#include "calib/fitcase.h"
#include "calib/gap.h"
#include "driver/cases/contact_case.h"
#include "driver/cases/point_case.h"
#include "driver/cases/schema.h"
#include "driver/cases/section_case.h"
#include "driver/rigs/rig.h"
#include "tests/support/cli.h"

/* ---- a schema of the test's own --------------------------------------- */

static const pf_param_spec a_params[] = {
    PF_P_INT("N", 1, 10, "3", "a count"),
    PF_P_GT0("X", "0.5", "a positive real"),
    PF_P_CHOICE("MODE", "SLOW", "a choice", "SLOW", "FAST"),
    {"NAME", PF_PARAM_STRING, 1, 8, 0, NULL, NULL, 0, "a short name"},
    PF_P_FLAG("ON", "a switch"),
    PF_P_INT("M", 0, 5, "N", "a count whose default is another's"),
    {0},
};
static const pf_param_spec b_params[] = {
    PF_P_CHOICE_REQ("KIND", "a required choice", "ONE", "TWO"),
    {0},
};
static const pf_kw_spec t_kws[] = {
    {.name = "ALPHA", .meaning = "the first", .required = 1, .params = PF_PARAMS(a_params)},
    {.name = "BETA", .meaning = "under ALPHA", .repeat = 2, .within = "ALPHA",
     .data = PF_DATA_MANY, .ncols = 2, .columns = "t, v", .params = PF_PARAMS(b_params)},
    {.name = "GAMMA", .meaning = "one line", .data = PF_DATA_ONE, .columns = "x"},
    {.name = "OUTPUT", .meaning = "no data", .repeat = PF_REPEAT_ANY},
    {0},
};
static const pf_kw_piece t_piece = {"test piece", "A test's keywords.", t_kws};
static const pf_schema t_schema = {"test", NULL, "test-case", "a test",
                                   (const pf_kw_piece *const[]){&t_piece, NULL}};

/* text checked against t_schema: the message, "" when valid. */
static const char *check(const char *text)
{
    static char err[2048];
    pf_inp *inp = pf_inp_read_string(text, "t.inp", err, sizeof err);
    assert_non_null(inp);
    err[0] = '\0';
    int rc = pf_schema_check(inp, &t_schema, err, sizeof err);
    assert_int_equal(rc, err[0] ? -1 : 0);
    pf_inp_free(inp);
    return err;
}

static void test_case_int(void **state)
{
    (void)state;
    int k = -7;
    assert_int_equal(pf_case_int(1e30, 0, INT_MAX, &k), -1);
    assert_int_equal(pf_case_int(-1.0, 0, INT_MAX, &k), -1);
    assert_int_equal(pf_case_int(2.5, 0, 10, &k), -1);
    assert_int_equal(pf_case_int((double)INT_MAX + 1.0, INT_MIN, INT_MAX, &k), -1);
    assert_int_equal(pf_case_int((double)INT_MIN - 1.0, INT_MIN, INT_MAX, &k), -1);
    assert_int_equal(pf_case_int(NAN, INT_MIN, INT_MAX, &k), -1);
    assert_int_equal(pf_case_int(INFINITY, INT_MIN, INT_MAX, &k), -1);
    assert_int_equal(k, -7);   /* untouched on refusal */
    assert_int_equal(pf_case_int(7.0, 1, 7, &k), 0);
    assert_int_equal(k, 7);
    assert_int_equal(pf_case_int((double)INT_MIN, INT_MIN, INT_MAX, &k), 0);
    assert_int_equal(k, INT_MIN);
}

static void test_validator(void **state)
{
    (void)state;
    assert_string_equal(check("*ALPHA\n*BETA, KIND=one\n 1, 2\n*GAMMA\n 3\n*OUTPUT\n*OUTPUT\n"),
                        "");
    /* comment lines are comments, whatever they hold */
    assert_string_equal(check("** *ALPHO, NN=3\n*ALPHA\n**\n"), "");
    assert_string_equal(check("*ALPHO\n"),
                        "t.inp:1: unknown keyword *ALPHO (did you mean *ALPHA?)");
    assert_string_equal(check("*ALPHA\n*OUTPT\n"),
                        "t.inp:2: unknown keyword *OUTPT (did you mean *OUTPUT?)");
    assert_string_equal(check("*ALPHA\n*FOOBAR\n"), "t.inp:2: *FOOBAR is not a test-case "
                        "keyword (known: *ALPHA, *BETA, *GAMMA, *OUTPUT)");
    assert_string_equal(check("*ALPHA, MOD=FAST\n"),
                        "t.inp:1: *ALPHA has no parameter MOD (did you mean MODE?)");
    assert_string_equal(check("*ALPHA, NN=3\n"), "t.inp:1: *ALPHA has no parameter NN "
                        "(allowed: N, X, MODE, NAME, ON, M)");   /* too short to guess */
    assert_string_equal(check("*APLHA\n"),
                        "t.inp:1: unknown keyword *APLHA (did you mean *ALPHA?)");
    assert_string_equal(check("*ALPHA, FREQUENCY=3\n"), "t.inp:1: *ALPHA has no parameter "
                        "FREQUENCY (allowed: N, X, MODE, NAME, ON, M)");
    assert_string_equal(check("*ALPHA\n*OUTPUT, N=1\n"),
                        "t.inp:2: *OUTPUT has no parameter N (allowed: none)");
    assert_string_equal(check("*ALPHA, N=11\n"), "t.inp:1: N=11 is out of range [1, 10]");
    assert_string_equal(check("*ALPHA, N=1431655765\n"),
                        "t.inp:1: N=1431655765 is out of range [1, 10]");
    assert_string_equal(check("*ALPHA, N=1e30\n"), "t.inp:1: N=1e30 is out of range [1, 10]");
    assert_string_equal(check("*ALPHA, N=2.5\n"), "t.inp:1: parameter N=2.5 is not an integer");
    assert_string_equal(check("*ALPHA, N=\n"), "t.inp:1: parameter N needs a value");
    assert_string_equal(check("*ALPHA, X=0\n"), "t.inp:1: X=0 must be > 0");
    assert_string_equal(check("*ALPHA, X=abc\n"), "t.inp:1: parameter X=abc is not a number");
    assert_string_equal(check("*ALPHA, MODE=medium\n"),
                        "t.inp:1: MODE=medium is not one of SLOW, FAST");
    assert_string_equal(check("*ALPHA, NAME=ABCDEFGHI\n"),
                        "t.inp:1: NAME=ABCDEFGHI: the value takes 1 to 8 characters");
    assert_string_equal(check("*ALPHA, ON=NO\n"),
                        "t.inp:1: ON is a flag and takes no value (ON=NO)");
    assert_string_equal(check("*ALPHA\n*BETA\n"), "t.inp:2: *BETA needs KIND=ONE or TWO");
    assert_string_equal(check("*ALPHA\n*ALPHA\n"), "t.inp:2: a second *ALPHA block");
    assert_string_equal(check("*ALPHA\n*BETA, KIND=ONE\n*BETA, KIND=ONE\n*BETA, KIND=TWO\n"),
                        "t.inp:4: more than 2 *BETA blocks");
    assert_string_equal(check("*ALPHA\n*GAMMA\n 1\n*BETA, KIND=ONE\n"), "t.inp:4: *BETA "
                        "belongs in a *ALPHA block (after *ALPHA or another of its keywords)");
    assert_string_equal(check("*ALPHA\n*BETA, KIND=ONE\n 1, 2, 3\n"),
                        "t.inp:3: a *BETA data line has 3 values, not 2 (t, v)");
    assert_string_equal(check("*ALPHA\n*GAMMA\n"), "t.inp:2: *GAMMA takes one data line (x)");
    assert_string_equal(check("*ALPHA\n*GAMMA\n 1\n 2\n"),
                        "t.inp:4: *GAMMA takes one data line (x)");
    assert_string_equal(check("*ALPHA\n*OUTPUT\n 1\n"), "t.inp:3: *OUTPUT takes no data lines");
    assert_string_equal(check("*GAMMA\n 1\n"), "t.inp: a test-case needs a *ALPHA block");

    /* a short buffer truncates the message, never overflows */
    char small[16], err[64];
    memset(small, 'x', sizeof small);
    pf_inp *inp = pf_inp_read_string("*ALPHA, FREQUENCY=3\n", "t.inp", err, sizeof err);
    assert_int_equal(pf_schema_check(inp, &t_schema, small, 10), -1);
    assert_int_equal(strlen(small), 9);
    assert_int_equal(small[10], 'x');
    assert_int_equal(pf_schema_check(inp, &t_schema, NULL, 0), -1);
    pf_inp_free(inp);
}

static void test_getters(void **state)
{
    (void)state;
    char err[512];
    pf_inp *inp = pf_inp_read_string("*ALPHA, X=2.5D0, MODE=fast, ON, N=1e1\n*OUTPUT\n"
                                     "*ALPHA, N=0\n*BETA\n", "g.inp", err, sizeof err);
    const pf_inp_kw *a = pf_inp_kw_at(inp, 0), *out = pf_inp_kw_at(inp, 1);
    const pf_inp_kw *bad = pf_inp_kw_at(inp, 2), *beta = pf_inp_kw_at(inp, 3);
    int n = -1, m = -1, mode = -1, on = -1;
    double x = 0.0;
    const char *name = "unset";
    assert_int_equal(pf_kw_int(&t_piece, a, "N", &n, err, sizeof err), 0);
    assert_int_equal(n, 10);
    assert_int_equal(pf_kw_real(&t_piece, a, "X", &x, err, sizeof err), 0);
    assert_true(x == 2.5);
    assert_int_equal(pf_kw_choice(&t_piece, a, "MODE", &mode, err, sizeof err), 0);
    assert_int_equal(mode, 1);
    assert_int_equal(pf_kw_flag(&t_piece, a, "ON", &on, err, sizeof err), 0);
    assert_int_equal(on, 1);
    /* absent: NAME has no default, M's default ("N") is the caller's */
    assert_int_equal(pf_kw_string(&t_piece, a, "NAME", &name, err, sizeof err), 0);
    assert_null(name);
    m = 42;
    assert_int_equal(pf_kw_int(&t_piece, a, "M", &m, err, sizeof err), 0);
    assert_int_equal(m, 42);
    /* a block that was never validated is checked by the getter */
    n = -1;
    assert_int_equal(pf_kw_int(&t_piece, bad, "N", &n, err, sizeof err), -1);
    assert_string_equal(err, "g.inp:3: N=0 is out of range [1, 10]");
    assert_int_equal(n, -1);
    assert_int_equal(pf_kw_int(&t_piece, bad, "M", &m, err, sizeof err), 0);
    assert_int_equal(pf_kw_choice(&t_piece, beta, "KIND", &mode, err, sizeof err), -1);
    assert_string_equal(err, "g.inp:4: *BETA needs KIND=ONE or TWO");
    assert_int_equal(pf_kw_real(&t_piece, bad, "X", &x, err, sizeof err), 0);
    assert_true(x == 0.5);   /* the spec's default */
    /* a parameter the spec does not have is the caller's mistake, not the file's */
    assert_int_equal(pf_kw_int(&t_piece, out, "N", &n, err, sizeof err), -1);
    assert_non_null(strstr(err, "internal error"));
    assert_int_equal(pf_kw_int(&t_piece, a, "MODE", &n, err, sizeof err), -1);
    assert_non_null(strstr(err, "internal error"));
    /* runtime ranges and data fields */
    pf_inp *d = pf_inp_read_string("*OUTPUT, POINT=7\n*GAMMA\n 1e30, 3, 2.5\n", "d.inp", err,
                                   sizeof err);
    const pf_inp_kw *o = pf_inp_kw_at(d, 0), *g = pf_inp_kw_at(d, 1);
    assert_int_equal(pf_kw_int_in(o, "POINT", 1, 4, &n, err, sizeof err), -1);
    assert_string_equal(err, "d.inp:1: POINT=7 is out of range [1, 4]");
    assert_int_equal(pf_kw_data_int(g, 0, 0, 1, 7, "index", &n, err, sizeof err), -1);
    assert_string_equal(err, "d.inp:3: *GAMMA index 1e30 is out of range [1, 7]");
    assert_int_equal(pf_kw_data_int(g, 0, 2, 1, 7, "index", &n, err, sizeof err), -1);
    assert_string_equal(err, "d.inp:3: *GAMMA index 2.5 is not an integer in [1, 7]");
    assert_int_equal(pf_kw_data_int(g, 0, 1, 1, 7, "index", &n, err, sizeof err), 0);
    assert_int_equal(n, 3);
    pf_inp_free(d);
    pf_inp_free(inp);
}

/* ---- every shipped case and plan -------------------------------------- */

static const pf_rig *rig_of(const pf_inp *inp)
{
    const pf_inp_kw *kw = pf_inp_kw_at(inp, pf_inp_find(inp, "RIG", -1));
    const char *type = kw ? pf_inp_param(kw, "TYPE") : NULL;
    for (int i = 0; type && pf_rigs[i]; i++)
        if (strcasecmp(type, pf_rigs[i]->type) == 0)
            return pf_rigs[i];
    return NULL;
}

/* The case's checks by what it holds; the number of schemas it was checked
 * against (a fit case runs as a rig case too). */
static int check_fixture(const char *path)
{
    char err[2048] = "";
    pf_inp *inp = pf_inp_read(path, err, sizeof err);
    int checked = 0;
    if (!inp) {
        print_error("%s\n", err);
        fail();
    }
    const pf_schema *s = NULL;
    if (pf_inp_find(inp, "POINT", -1) >= 0) {
        const char *solver = pf_inp_param(pf_inp_kw_at(inp, pf_inp_find(inp, "POINT", -1)),
                                          "SOLVER");
        s = solver && strcasecmp(solver, "STANDARD") == 0 ? &pf_point_schema_standard
                                                         : &pf_point_schema_explicit;
    } else if (pf_inp_find(inp, "SECTION POINT", -1) >= 0) {
        s = &pf_section_case_schema;
    } else if (pf_inp_find(inp, "CONTACT POINT", -1) >= 0) {
        s = &pf_contact_case_schema;
    }
    if (s) {
        checked++;
        if (pf_schema_check(inp, s, err, sizeof err)) {
            print_error("%s\n", err);
            fail();
        }
    }
    if (rig_of(inp)) {
        checked++;
        if (pf_schema_check(inp, rig_of(inp)->schema, err, sizeof err)) {
            print_error("%s\n", err);
            fail();
        }
    }
    if (pf_inp_find(inp, "FIT", -1) >= 0) {
        checked++;
        if (pf_fit_case_check(path, err, sizeof err)) {
            print_error("%s\n", err);
            fail();
        }
    }
    pf_inp_free(inp);
    return checked;
}

static int each_inp(const char *dir, int (*fn)(const char *path))
{
    DIR *d = opendir(dir);
    struct dirent *e;
    int n = 0;
    char path[512];
    assert_non_null(d);
    while ((e = readdir(d))) {
        size_t l = strlen(e->d_name);
        if (l < 5 || strcmp(e->d_name + l - 4, ".inp") != 0)
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        assert_true(fn(path) > 0);   /* every file is some command's */
        n++;
    }
    closedir(d);
    return n;
}

static int check_plan(const char *path)
{
    char err[2048] = "";
    pf_gap_plan plan;
    if (pf_gap_plan_read(path, &plan, err, sizeof err)) {
        print_error("%s\n", err);
        fail();
    }
    return 1 + plan.neffects;   /* the plan and the cases it named were checked */
}

static void test_fixtures_validate(void **state)
{
    (void)state;
    assert_true(each_inp("fixtures/cases", check_fixture) >= 50);
    assert_int_equal(each_inp("fixtures/plans", check_plan), 4);
}

/* ---- through the command line ----------------------------------------- */

/* `plyform ARGS` on a file NAME holding text: exit status 2 and `says` in
 * the message. */
static void refused(const char *name, const char *text, const char *cmd, const char *says)
{
    char err[4096], args[512];
    cli_write(name, text);
    snprintf(args, sizeof args, "%s %%s/%s %s %%s/out.csv", cmd, name,
             strcmp(cmd, "gap") == 0 ? "--json" : "-o");
    int rc = cli_plyform(args, err, sizeof err);
    if (rc != 2 || !strstr(err, says)) {
        print_error("plyform %s %s: rc %d, expected \"%s\" in \"%s\"\n", cmd, name, rc, says,
                    err);
        fail();
    }
    assert_false(cli_exists("out.csv"));
}

static const char material[] = "*Material, name=PF_ISO_DIENES\n*Density\n 1.0e-09,\n"
                               "*User Material, constants=2\n 2.6, 0.3\n*Depvar\n 0,\n";
static const char interaction[] =
    "*Surface Interaction, name=PF_FRIC_TOOL, user, properties=7, depvar=8\n"
    " 1000., 100., 0.2, 0.01, 0.005, 0., 0.\n";

/* Issue 18, item 6: misspelt keywords and parameters are errors naming the
 * line and the nearest valid name; comment lines stay comments. */
static void test_misspellings(void **state)
{
    (void)state;
    char text[2048], err[4096];
    /* lines 1-7: the material */
    snprintf(text, sizeof text, "%s*POINT\n*PATH, TYPE=SIMPLE SHEAR, AMOUNT=2.0\n"
             "*STEP, TIME=1.0, INC=4000\n*OUTPT, FREQUENCY=40\n", material);
    refused("o1.inp", text, "point", "o1.inp:11: unknown keyword *OUTPT (did you mean *OUTPUT?)");
    snprintf(text, sizeof text, "%s*POINT\n*PATH, TYPE=SIMPLE SHEAR, AMOUNT=2.0\n"
             "*STEP, TIME=1.0, INC=4000\n*OUTPUT, FREQUNCY=40\n", material);
    refused("o2.inp", text, "point", "o2.inp:11: *OUTPUT has no parameter FREQUNCY (did you "
            "mean FREQUENCY?)");
    snprintf(text, sizeof text, "%s*POINT\n*PATH, TYPE=SIMPLE SHEAR, AMOUNT=2.0\n"
             "*ROTATON, ANGLE=30\n 0., 0., 1.\n*STEP\n", material);
    refused("o3.inp", text, "point", "o3.inp:10: unknown keyword *ROTATON (did you mean "
            "*ROTATION?)");
    snprintf(text, sizeof text, "%s*POINT, POINTS=0\n*PATH, TYPE=SIMPLE SHEAR\n*STEP\n",
             material);
    refused("o4.inp", text, "point", "o4.inp:8: POINTS=0 is out of range [1, 100000]");
    snprintf(text, sizeof text, "%s*POINT, SOLVER=STANDARD, POINTS=2\n"
             "*PATH, TYPE=SIMPLE SHEAR\n*STEP\n", material);
    refused("o5.inp", text, "point", "o5.inp:8: *POINT has no parameter POINTS with "
            "SOLVER=STANDARD (allowed: SOLVER, MATERIAL, HYPOTHESIS, CHARLENGTH, ELEMENT, "
            "KINEMATICS, "
            "POISSON)");
    snprintf(text, sizeof text, "%s*CONTACT POINT, INTERACTION=PF_FRIC_TOOL\n"
             "*HISTORY, VARIABLE=OVERCLOSURE\n 0., 0.\n 1., 1e-4\n*FOOBAR\n*STEP\n",
             interaction);
    refused("c1.inp", text, "contact", "c1.inp:7: *FOOBAR is not a contact-case keyword "
            "(known: *CONTACT POINT, *HISTORY, *FRAME, *SURFACE INTERACTION, *STEP, *OUTPUT, "
            "*CHECK)");
    snprintf(text, sizeof text, "%s*CONTACT POINT, INTERACTION=PF_FRIC_TOOL, POINTS=0\n"
             "*HISTORY, VARIABLE=OVERCLOSURE\n 0., 0.\n*STEP\n", interaction);
    refused("c2.inp", text, "contact", "c2.inp:3: POINTS=0 is out of range [1, 100000]");
    refused("s1.inp", "*SHELL GENERAL SECTION, ELSET=PF_BEND_VK, USER, PROPERTIES=1\n 0.2\n 1.\n"
            "*SECTON POINT, ENTRY=UGENS\n*STEP\n", "section",
            "s1.inp:4: unknown keyword *SECTON POINT (did you mean *SECTION POINT?)");
    refused("r1.inp", "*Material, name=PF_WOVEN_GLASS_PP\n*User Material, constants=1\n 0.\n"
            "*RIG, TYPE=PICTURE FRAME, LAB=HKUST, THICKNESS=1, FRAM=180\n", "rig",
            "r1.inp:4: *RIG has no parameter FRAM (did you mean FRAME?)");
    refused("r2.inp", interaction, "rig", "r2.inp: no *RIG block");
    /* the same case as a comment: it runs */
    snprintf(text, sizeof text, "%s** *OUTPT, FREQUENCY=40\n*POINT\n"
             "*PATH, TYPE=SIMPLE SHEAR, AMOUNT=2.0\n**ROTATON\n*STEP, TIME=1.0, INC=40\n",
             material);
    cli_write("ok.inp", text);
    assert_int_equal(cli_plyform("point %s/ok.inp -o %s/ok.csv", err, sizeof err), 0);
    pf_table t;
    cli_load("ok.csv", &t);
    assert_int_equal(t.nrows, 41);
    pf_table_free(&t);
}

/* The shipped cases, as a fit and a gap plan read them, from anywhere. */
static void fit_case(char *text, size_t n, const char *fit_extra, const char *free_line)
{
    char cwd[512];
    assert_non_null(getcwd(cwd, sizeof cwd));
    snprintf(text, n, "*SHELL GENERAL SECTION, ELSET=PF_BEND_ELASTIC_TAPE, USER, "
             "PROPERTIES=8, VARIABLES=3\n 0.2\n 0.2, 1., 0., 90., 1., 1., 0., 100.\n"
             "*RIG, TYPE=ROTATION BENDING, LENGTH=20, WIDTH=25, ROTATION=0.52, INC=26\n"
             "*FIT,\n DATA=%s/fixtures/rotation_bending_virtual/rotation_bending_260C.csv,\n"
             " CURVE=curve, X=angle_rad, Y=moment_Nmm, COND1=rate_rpm, XMAX=0.5, SKIP=0.1%s\n"
             "*FREE\n %s\n", cwd, fit_extra, free_line);
}

static void plan(char *text, size_t n, const char *extra)
{
    char cwd[512];
    assert_non_null(getcwd(cwd, sizeof cwd));
    snprintf(text, n, "*GAP, NAME=t\n*BASE, CASE=%s/fixtures/cases/fit_elastic_rotation_"
             "bending.inp\n*REGIMES\n 0.1, 0.5\n%s", cwd, extra);
}

/* Gap plans (extra: their last lines) and fit cases (params: after SKIP=,
 * free: the *FREE lines) that plyform must refuse, saying `says`. */
typedef struct {
    const char *file, *extra, *says;
} plan_refusal;
typedef struct {
    const char *file, *params, *free, *says;
} fit_refusal;

static void refused_plans(const plan_refusal *r, size_t n)
{
    char text[2048];
    for (size_t i = 0; i < n; i++) {
        plan(text, sizeof text, r[i].extra);
        refused(r[i].file, text, "gap", r[i].says);
    }
}

static void refused_fits(const fit_refusal *r, size_t n)
{
    char text[2048];
    for (size_t i = 0; i < n; i++) {
        fit_case(text, sizeof text, r[i].params, r[i].free);
        refused(r[i].file, text, "fit", r[i].says);
    }
}

static void test_plan_and_fit_misspellings(void **state)
{
    (void)state;
    static const plan_refusal plans[] = {
        {"p1.inp", "*BOOTSTRP, B=200\n",
         "p1.inp:5: unknown keyword *BOOTSTRP (did you mean *BOOTSTRAP?)"},
        {"p2.inp", "*FOOBAR\n", "p2.inp:5: *FOOBAR is not a gap-plan keyword (known: *GAP, "
         "*BASE, *EFFECT, *REGIMES, *BOOTSTRAP, *NOISE, *WINDOW)"},
        {"p3.inp", "*BOOTSTRAP, B=200, SEDE=1\n",
         "p3.inp:5: *BOOTSTRAP has no parameter SEDE (did you mean SEED?)"},
    };
    static const fit_refusal fits[] = {
        {"f1.inp", ", SED=1", "8, 1., 10000.",
         "f1.inp:5: *FIT has no parameter SED (did you mean SEED?)"},
        {"f2.inp", "", "8, 1., 10000.\n*FRE\n 8, 1., 2.",
         "f2.inp:10: unknown keyword *FRE (did you mean *FREE?)"},
    };
    refused_plans(plans, sizeof plans / sizeof plans[0]);
    /* a case the plan names is checked before the first fit */
    cli_write("bad_case.inp", "*FOOBAR\n");
    refused("p4.inp", "*BASE, CASE=bad_case.inp\n*REGIMES\n 0.1, 0.5\n", "gap",
            "bad_case.inp: a fit case needs *RIG");
    refused_fits(fits, sizeof fits / sizeof fits[0]);
}

/* Issue 18, items 3 and 4: counts out of range, and numbers no int can
 * hold, refused by name before they size or seed anything. */
static void test_overflow_and_casts(void **state)
{
    (void)state;
    char text[2048];
    refused("i1.inp", "*SHELL GENERAL SECTION, ELSET=PF_BEND_VK_T1, USER, PROPERTIES=12, "
            "VARIABLES=7\n 0.2\n 0.2, 1., 0., 90., 1., 1., 0., 125.\n 250., 0., 0., 1.\n"
            "*RIG, TYPE=ROTATION BENDING, RPM=10, INC=1431655765\n", "rig",
            "i1.inp:5: INC=1431655765 is out of range [1, 10000000]");
    snprintf(text, sizeof text, "%s*POINT\n*PATH, TYPE=SIMPLE SHEAR\n*STEP, INC=1e30\n",
             material);
    refused("i2.inp", text, "point", "i2.inp:10: INC=1e30 is out of range [1, 10000000]");
    snprintf(text, sizeof text, "%s*POINT\n*PATH, TYPE=SIMPLE SHEAR\n*STEP\n"
             "*OUTPUT, FREQUENCY=2147483648\n", material);
    refused("i3.inp", text, "point", "i3.inp:11: FREQUENCY=2147483648 is out of range [1, "
            "10000000]");
    static const plan_refusal plans[] = {
        {"b1.inp", "*BOOTSTRAP, B=-10\n", "b1.inp:5: B=-10 is out of range [1, 100000]"},
        {"b2.inp", "*BOOTSTRAP, SEED=-1\n",
         "b2.inp:5: SEED=-1 is out of range [0, 2147483647]"},
    };
    static const fit_refusal fits[] = {
        {"s1.inp", ", SEED=1e30", "8, 1., 10000.",
         "s1.inp:5: SEED=1e30 is out of range [0, 2147483647]"},
        {"s2.inp", "", "1e30, 1., 10000.",
         "s2.inp:9: *FREE prop index 1e30 is out of range [1, 8]"},
        {"s3.inp", "", "-1, 1., 10000.", "s3.inp:9: *FREE prop index -1 is out of range [1, 8]"},
    };
    refused_plans(plans, sizeof plans / sizeof plans[0]);
    refused_fits(fits, sizeof fits / sizeof fits[0]);
}

/* Issue 18, item 10: limits before work.  A count that would make work
 * quadratic is refused at once; a stream without newlines or without end is
 * an error at its first NUL or at the file cap, not unbounded memory. */
static void test_limits(void **state)
{
    (void)state;
    char text[2048], err[4096], cmd[1024];
    snprintf(text, sizeof text, "*Material, name=PF_ISO_DIENES\n*User Material, constants=2\n"
             " 2.6, 0.3\n*Depvar\n 100000\n*POINT\n*PATH, TYPE=SIMPLE SHEAR\n*STEP\n");
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    refused("d1.inp", text, "point", "d1.inp:5: *DEPVAR nstatev 100000 is out of range [0, "
            "10000]");
    clock_gettime(CLOCK_MONOTONIC, &t1);
    assert_true(t1.tv_sec - t0.tv_sec < 5);   /* it took 57 s before the cap */
    assert_int_equal(cli_plyform("point /dev/zero -o %s/z.csv", err, sizeof err), 2);
    assert_non_null(strstr(err, "/dev/zero:1: NUL byte in line (not a text file?)"));
    assert_false(cli_exists("z.csv"));
    /* comment lines may be long, but not the file: an endless one ends at the cap */
    snprintf(cmd, sizeof cmd, "yes '** an endless comment' | %s/plyform point /dev/stdin "
             "2>%s/yes.txt", PF_BUILD_DIR, cli_dir());
    int st = system(cmd);
    assert_true(WIFEXITED(st) && WEXITSTATUS(st) == 2);
    cli_slurp("yes.txt", err, sizeof err);
    assert_non_null(strstr(err, "the file is larger than 64 MiB (PF_INP_FILE_MAX"));
}

/* path's part between the lines begin and end is exactly got: the part
 * `make docs` writes (scripts/gen_case_files.sh). */
static void expect_generated(const char *path, const char *begin, const char *end,
                             const char *got)
{
    static char doc[1 << 18];
    FILE *f = fopen(path, "r");
    assert_non_null(f);
    size_t n = fread(doc, 1, sizeof doc - 1, f);
    doc[n] = '\0';
    fclose(f);
    char *a = strstr(doc, begin), *b = a ? strstr(a, end) : NULL;
    assert_non_null(a);
    assert_non_null(b);
    *b = '\0';
    if (strcmp(a + strlen(begin), got) != 0) {
        print_error("%s is stale: run make docs\n", path);
        fail();
    }
}

/* `plyform help keywords`: each command's schemas, and docs/case-files.md's
 * generated part is exactly the full print-out; the fuzzing dictionary's
 * generated part every word of those schemas. */
static void test_help_keywords(void **state)
{
    (void)state;
    char err[4096];
    static char got[1 << 18];
    assert_int_equal(cli_plyform("help keywords point > %s/kw.md", err, sizeof err), 0);
    cli_slurp("kw.md", got, sizeof got);
    assert_non_null(strstr(got, "| `plyform point`, SOLVER=STANDARD |"));
    assert_non_null(strstr(got, "| **`*PRESCRIBED STRESS`** |"));
    assert_non_null(strstr(got, "| `INC=` | integer [1, 10000000] | 100 |"));
    assert_null(strstr(got, "*RIG"));
    assert_int_equal(cli_plyform("help keywords compare", err, sizeof err), 2);
    assert_non_null(strstr(err, "compare reads no case file"));
    assert_int_equal(cli_plyform("help keywords form > %s/kw.md", err, sizeof err), 0);
    cli_slurp("kw.md", got, sizeof got);
    assert_non_null(strstr(got, "| **`*CONTACT PAIR`** |"));

    assert_int_equal(cli_plyform("help keywords > %s/all.md", err, sizeof err), 0);
    cli_slurp("all.md", got, sizeof got);
    for (const char *c = "point\0section\0contact\0rig\0fit\0gap\0form\0"; *c;
         c += strlen(c) + 1) {
        char row[64];
        snprintf(row, sizeof row, "| `plyform %s`", c);
        assert_non_null(strstr(got, row));
    }
    expect_generated("docs/case-files.md",
                     "<!-- generated by `plyform help keywords` (make docs) -->\n",
                     "<!-- end of the generated part -->\n", got);

    assert_int_equal(cli_plyform("help keywords --dict > %s/kw.dict", err, sizeof err), 0);
    cli_slurp("kw.dict", got, sizeof got);
    assert_non_null(strstr(got, "\n\"*TOOL\"\n"));
    assert_non_null(strstr(got, "\n\"M3D4R\"\n"));
    assert_non_null(strstr(got, "\n\"HOLDOUT=\"\n"));
    expect_generated("tests/fuzz/keywords.dict",
                     "# generated by `plyform help keywords --dict` (make docs)\n",
                     "# end of the generated part\n", got);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_case_int),
        cmocka_unit_test(test_validator),
        cmocka_unit_test(test_getters),
        cmocka_unit_test(test_fixtures_validate),
        cmocka_unit_test(test_misspellings),
        cmocka_unit_test(test_plan_and_fit_misspellings),
        cmocka_unit_test(test_overflow_and_casts),
        cmocka_unit_test(test_limits),
        cmocka_unit_test(test_help_keywords),
    };
    return cmocka_run_group_tests(tests, cli_setup, cli_teardown);
}
