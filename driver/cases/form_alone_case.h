/* Shells alone in a forming case: a file whose only elements are S4R (no
 * M3D4R / M3D3, no *BLANK).  The S4R blocks then go into the blank's mesh as
 * well (their ELSET is a mesh element set: a *SURFACE, a *CONTACT PAIR or a
 * node set's elements can name it), and each element gets the carrier
 * section of driver/hosts/form_shell_alone.h built from its *SHELL GENERAL
 * SECTION: the thickness, ORIENTATION= and DENSITY= (required: the nodes'
 * masses come from it), one carrier material per shell section, in the
 * sections' file order.  A *MEMBRANE SECTION in such a file is an error:
 * the membrane response comes from the shell section. */
#ifndef PF_DRIVER_CASES_FORM_ALONE_CASE_H
#define PF_DRIVER_CASES_FORM_ALONE_CASE_H

#include <stddef.h>

#include "driver/cases/form_case.h"
#include "driver/cases/inp.h"

/* After the shells are read (fc->shell): the carriers' materials and
 * sections (fc->mat, fc->matl, fc->sec); nothing when fc->alone is 0.  0, or
 * -1 with "file:line: ..." naming the section or the keyword. */
int pf_form_alone_sections(const pf_inp *inp, pf_form_case *fc, char *err, size_t errlen);

#endif
