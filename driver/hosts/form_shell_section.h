/* The forming host's S4R and its section's vugens_ (form_shell.h): the
 * block's arrays as Abaqus/Explicit lays them out (column-major, a[i + j n],
 * the layouts of vugens/layout.h), the staging of an element into a slot,
 * the call and its checks, and at open the packaging and probe calls of
 * each section.  Private to the shell's files (form_shell*.c).
 *
 * Why one buffer carved per call: a block of n elements and the open's
 * one-slot calls use the same arrays, so the thread's single allocation
 * (nblock slots) serves both, with nothing allocated in the time loop. */
#ifndef PF_DRIVER_HOSTS_FORM_SHELL_SECTION_H
#define PF_DRIVER_HOSTS_FORM_SHELL_SECTION_H

#include <stddef.h>

#include "driver/hosts/form_shell.h"

/* The arrays of one vugens_ call (0: old, 1: new). */
typedef struct {
    double *coord, *strain, *curv, *temp, *field, *def0, *def1, *direct, *thick;
    double *f0, *f1, *m0, *m1, *s0, *s1, *e0, *e1, *i0, *i1, *ddn, *tvs;
} pf_form_shbuf;

/* Doubles a slot takes with nsv state variables. */
size_t pf_form_shbuf_per(int nsv);

/* The arrays of a call on n slots, carved from p (n pf_form_shbuf_per). */
void pf_form_shbuf_carve(double *p, int n, int nsv, pf_form_shbuf *b);

/* The inputs of a call on n slots that no element changes (temperature and
 * field 0, direct the identity, tvs 1) and ddndde zeroed, for all n at
 * once: contiguous, where a slot's own entries lie n apart. */
void pf_form_shbuf_blank(const pf_form_shbuf *b, int n);

/* Element e's inputs into slot i of a call on n: centroid c, increments de
 * (tensor shear), dk (tensor twist), the new in-plane F Fn; the old forces,
 * moments, state and energies from the element (the rest of the slot:
 * pf_form_shbuf_blank). */
void pf_form_shell_stage(const pf_form_shell *sh, const pf_form_shbuf *b, int n, int i, int e,
                         const double *c, const double de[4], const double dk[3],
                         const double Fn[4]);

/* Largest absolute row sum of the 3x3 block (r0, r0) of slot i's ddndde,
 * each entry less off[3 r + c] (row-major; NULL: none, the plain bound). */
double pf_form_shbuf_bound(const pf_form_shbuf *b, int n, int i, int r0, const double off[9]);

/* One vugens_ call on n staged slots of section sec (inc 0: the open's
 * calls, the packaging call when dt is 0 too).  -1 naming the section and
 * element: a failed call, a non-finite answer, a thickness strain increment
 * >= 2, or a bending stiffness dM11/dk11 or dM22/dk22 that is not > 0. */
int pf_form_shell_call(const pf_form_shell *sh, const pf_form_shsec *sec, const pf_form_shbuf *b,
                       int n, const int *jelem, long inc, double t, double dt, char *err,
                       size_t errlen);

/* Section s's packaging call (bend, memb, mrow, the default shear
 * stiffness, its elements' first tangents) and the probe calls of its
 * viscous part visc, on its first element in sh->blk's first slot.  0 for a
 * section with no element. */
int pf_form_shell_package(pf_form_shell *sh, int s, char *err, size_t errlen);

/* Whether section sec has a viscous part (visc not all 0). */
int pf_form_shsec_viscous(const pf_form_shsec *sec);

#endif
