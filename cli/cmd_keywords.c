/* plyform help keywords [COMMAND]: the keywords of every case file a command
 * reads, printed from the schemas the readers check files against
 * (driver/cases/schema.h), so this page, docs/case-files.md (its generated
 * part, `make docs`) and the readers cannot disagree. */
#include <stdio.h>
#include <string.h>

#include "calib/fitmodel.h"
#include "calib/gap.h"
#include "cli/cmds.h"
#include "driver/cases/contact_case.h"
#include "driver/cases/form_case.h"
#include "driver/cases/point_case.h"
#include "driver/cases/section_case.h"
#include "driver/rigs/rig.h"

#define MAX_SCHEMAS 32

typedef struct {
    const pf_schema *s[MAX_SCHEMAS];
    pf_schema fit[MAX_SCHEMAS];     /* the fit cases, as fit rows of their rig's keywords */
    char variant[MAX_SCHEMAS][64], summary[MAX_SCHEMAS][160];
    int n, nfit;
} schemas;

static void add(schemas *l, const pf_schema *s)
{
    if (l->n < MAX_SCHEMAS)
        l->s[l->n++] = s;
}

/* A fit case is its rig's case file with *FIT and *FREE: the rig's pieces
 * under the fit's name (the fit-only rigs have a schema of their own). */
static void add_fits(schemas *l)
{
    for (int i = 0; pf_fit_models[i] && l->nfit < MAX_SCHEMAS; i++) {
        const pf_fit_model *m = pf_fit_models[i];
        if (strcmp(m->schema->command, "fit") == 0) {
            add(l, m->schema);
            continue;
        }
        int k = l->nfit++;
        snprintf(l->variant[k], sizeof l->variant[k], "TYPE=%s", m->rig);
        snprintf(l->summary[k], sizeof l->summary[k], "a law fitted to %s against %s", m->y,
                 m->x);
        l->fit[k] = *m->schema;
        l->fit[k].command = "fit", l->fit[k].variant = l->variant[k];
        l->fit[k].summary = l->summary[k];
        add(l, &l->fit[k]);
    }
}

/* The schemas of command (NULL: every command); 0 if it reads no case file. */
static int collect(const char *command, schemas *l)
{
    int all = !command;
    if (all || strcmp(command, "point") == 0)
        add(l, &pf_point_schema_explicit), add(l, &pf_point_schema_standard);
    if (all || strcmp(command, "section") == 0)
        add(l, &pf_section_case_schema);
    if (all || strcmp(command, "contact") == 0)
        add(l, &pf_contact_case_schema);
    for (int i = 0; pf_rigs[i] && (all || strcmp(command, "rig") == 0); i++)
        add(l, pf_rigs[i]->schema);
    if (all || strcmp(command, "fit") == 0)
        add_fits(l);
    if (all || strcmp(command, "gap") == 0)
        add(l, &pf_gap_plan_schema);
    if (all || strcmp(command, "form") == 0)
        add(l, &pf_form_case_schema);
    return l->n;
}

static int keywords_run(const pf_cli_args *a)
{
    static schemas l;
    if (!collect(a->arg[0], &l))
        return pf_cli_fail(a->cmd, "%s reads no case file (the commands that do: point, "
                           "section, contact, rig, fit, gap, form)", a->arg[0]);
    if (pf_cli_value(a, "--dict"))
        return pf_schema_dict(stdout, l.s, l.n) ? pf_cli_fail(a->cmd, "out of memory") : 0;
    pf_schema_markdown(stdout, l.s, l.n);
    return 0;
}

const pf_cli_cmd pf_cli_keywords = {
    "help keywords", "the keywords and parameters of a command's case files (markdown): "
                     "type, range, default and meaning of each",
    (const pf_cli_arg[]){{"COMMAND", "point, section, contact, rig, fit, gap or form (without "
                                     "it: all of them, as in docs/case-files.md)", 1},
                         {0}},
    (const pf_cli_opt[]){{"--dict", NULL, NULL, "every keyword, parameter and choice as a "
                          "libFuzzer dictionary (tests/fuzz/keywords.dict, `make docs`)"},
                         {0}},
    NULL, {0}, keywords_run};
