/* Test support for the forming host: every forming test reads a case, binds
 * plyform's own vumat_ to its materials, opens the membrane and runs the
 * step, and wants the host's message printed when one of those fails; here
 * once, so that a change to the host's calls is made in one place. */
#ifndef PF_TESTS_FORM_H
#define PF_TESTS_FORM_H

#include "driver/cases/form_case.h"
#include "driver/rigs/cantilever.h"
#include "tests/support/text.h"

/* The case from the file path, or from text (named path in messages) when
 * text is not NULL; every material calls vumat_.  Fails the test, printing
 * the reader's message, when it cannot be read. */
void form_test_read(const char *path, const char *text, pf_form_case *fc);
/* The membrane of every material of fc, nblock elements a call; fails the
 * test, printing the message, when it cannot be opened. */
void form_test_open(pf_form_case *fc, pf_form_membrane *mb, int nblock);
/* The job of the case's step on mb, with these callbacks. */
pf_form_job form_test_job(const pf_form_case *fc, pf_form_membrane *mb,
                          pf_form_frame_fn frame, pf_form_history_fn history, void *ctx);
/* Runs the job to its end; fails the test, printing the message, if not. */
void form_test_run(const pf_form_job *job);
/* fc's membranes (form_test_open) and shells, nblock points a call, with
 * vugens_ bound to every shell section; fails the test, printing the
 * message, when the shells cannot be opened. */
void form_test_open_shells(pf_form_case *fc, pf_form_membrane *mb, pf_form_shell *sh,
                           int nblock);
/* The cantilever rig (driver/rigs/cantilever.h) with the setup s on the
 * section elset (thickness, props, nstatev SDVs) through plyform's own
 * entries: the tip's deflection, and its x in *xtip unless NULL; fails the
 * test, printing the rig's message, when the rig does not finish. */
double form_test_rig_tip(const char *elset, double thickness, const double *props, int nprops,
                         int nstatev, const pf_cantilever_setup *s, double *xtip);
/* A strip of ne x 1 M3D4R (numbers 1 .. ne, ELSET=PLY) and S4R (1001 ..,
 * ELSET=elset) on the same nodes, len along x from x = 0, wid along y
 * centred on y = 0, z = 0: the *NODE and *ELEMENT lines, appended to b.
 * Nodes 1 .. ne + 1 along y = -wid / 2, then ne + 2 .. 2 ne + 2; node k of
 * a row at x = len k / ne (one rounding: the far end at len exactly). */
void form_test_strip(text_buf *b, int ne, double len, double wid, const char *elset);

#endif
