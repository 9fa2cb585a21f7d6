/* The shells of a forming case: *ELEMENT, TYPE=S4R blocks (ELSET= names
 * them), the *SHELL GENERAL SECTION, USER blocks that name those sets (read
 * by driver/cases/section_case.h's pf_section_read, the section host's own
 * reader) and a *TRANSVERSE SHEAR STIFFNESS right after a section.  The
 * shells share the nodes of the membranes (the membrane mesh is read and
 * finished first); they are kept out of the membrane mesh's elements, except
 * in a case without membrane elements: shells alone, in the mesh as their
 * own carriers (driver/cases/form_alone_case.h).
 * ORIENTATION= on a section names an *ORIENTATION (read as the membrane
 * sections' are): the section's local 1 axis, the frame in which vugens_
 * gets its curvatures (each ply's fibre frame). */
#ifndef PF_DRIVER_CASES_FORM_SHELL_CASE_H
#define PF_DRIVER_CASES_FORM_SHELL_CASE_H

#include <stddef.h>

#include "driver/cases/inp.h"
#include "driver/hosts/form_plies.h"
#include "driver/hosts/form_shell.h"

/* The *ORIENTATION, NAME=name of the case (form_case.c, shared by the
 * membrane and the shell sections); 0, or -1 with "file:line: ...". */
int pf_form_orient_read(const pf_inp *inp, const char *name, pf_form_orient *o, char *err,
                        size_t errlen);

/* The keyword's TYPE is S4R. */
int pf_form_shell_is_s4r(const pf_inp_kw *kw);
/* 1: the file has S4R elements and no membrane elements (no other *ELEMENT
 * and no *BLANK): shells alone (driver/cases/form_alone_case.h). */
int pf_form_shell_alone(const pf_inp *inp);

/* Whether the case has S4R elements at all (alone or overlaid). */
int pf_form_shell_any(const pf_inp *inp);

/* Fills d (empty when the file has no S4R); 0, or -1 with "file:line: ...". */
int pf_form_shell_case_read(const pf_inp *inp, const pf_form_mesh *mesh, pf_form_shell_def *d,
                            char *err, size_t errlen);

/* The contact between plies (driver/hosts/form_plies.h) keeps a pair's
 * mid-surfaces the membranes' (t_s + t_m) / 2 apart and checks the start
 * with those thicknesses.  A shell on an element of a pair's surface must
 * be as thick as the membrane under it (msec: the membranes' sections, per
 * element), or its faces are not where the contact sees them: thicker, the
 * plies could start interpenetrating unseen.  0, or -1 with "file:line:
 * ..." (the pair's line) naming the surface, the shell element and its
 * section, and the membrane element. */
int pf_form_shell_ply_check(const pf_form_shell_def *d, const pf_form_mesh *m,
                            const pf_form_section *msec, const pf_form_ply_pair *pairs,
                            int npairs, char *err, size_t errlen);

#endif
