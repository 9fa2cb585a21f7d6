/* The case file of `plyform form`: a forming job in Abaqus keyword syntax.
 *
 * Model: *NODE, *ELEMENT (TYPE=M3D4R | M3D3), *NSET / *ELSET (GENERATE),
 * *BLANK (a generated rectangular blank: the same nodes, elements and sets a
 * user would write), *ORIENTATION, *MEMBRANE SECTION, the *MATERIAL blocks
 * (driver/cases/material.h), *AMPLITUDE, *BOUNDARY.  One *STEP with
 * *DYNAMIC, EXPLICIT, *FIXED / *VARIABLE MASS SCALING, *BOUNDARY, *CLOAD,
 * *OUTPUT, *END STEP.  S4R shells with *SHELL GENERAL SECTION, USER
 * (driver/cases/form_shell_case.h) and *BOUNDARY on their rotations 4..6.
 * Stacks: *SURFACE, TYPE=ELEMENT per ply and *CONTACT PAIR between plies
 * (driver/cases/form_ply_case.h).  A tool's *CONTACT PAIR names its slave:
 * an element set, a *SURFACE, TYPE=ELEMENT or a *SURFACE, TYPE=NODE (node
 * sets or numbers); the tool acts on those nodes only (a segmented holder).
 * The whole file is checked against the keyword schema
 * (driver/cases/schema.h) before anything is read: an unknown keyword or
 * parameter is an error at file:line.  docs/forming.md lists the keywords. */
#ifndef PF_DRIVER_CASES_FORM_CASE_H
#define PF_DRIVER_CASES_FORM_CASE_H

#include <stddef.h>

#include "driver/cases/form_ply_case.h"
#include "driver/cases/schema.h"
#include "driver/hosts/form_explicit.h"
#include "driver/hosts/material.h"

/* The keywords a forming case may hold (`plyform help keywords form`). */
extern const pf_schema pf_form_case_schema;

/* A history column: the mean displacement and total reaction of a node set
 * (or a tool's reference point) in one direction, for every *BOUNDARY or
 * *CLOAD of the step. */
typedef struct {
    char name[PF_FORM_NAME_MAX];
    int set;                /* node set index, or -1 */
    int tool;               /* tool index, or -1 */
    int dof;
} pf_form_monitor;

typedef struct {
    pf_form_mesh mesh;
    int nmat;
    pf_material *mat;
    pf_form_matl *matl;     /* vumat left NULL: the caller binds it */
    pf_form_section *sec;   /* per element */
    pf_form_shell_def shell;    /* S4R elements on the same nodes (nel = 0: none) */
    int namp;
    pf_form_amp *amp;
    int nbc, ncl, ntools, nmon;
    pf_form_bc *bc;
    pf_form_cload *cl;
    pf_form_tool_def *tools;
    unsigned char *touch;   /* ntools x nnode: the nodes of each tool's *CONTACT PAIR slaves */
    pf_form_monitor *mon;
    pf_form_inters inter;   /* the USER interactions the laws point into */
    int npairs;
    pf_form_ply_pair *pairs;    /* contact between plies (stacks) */
    pf_form_step step;
    int alone;              /* 1: S4R shells alone, no membrane elements (form_alone_case.h) */
} pf_form_case;

int pf_form_case_read(const char *path, pf_form_case *fc, char *err, size_t errlen);
int pf_form_case_read_string(const char *text, const char *name, pf_form_case *fc, char *err,
                             size_t errlen);
void pf_form_case_free(pf_form_case *fc);

#endif
