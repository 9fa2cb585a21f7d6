/* Analytic rigid tools of the forming host (Abaqus' analytical rigid
 * surfaces): a flat plane, a punch (sphere, optionally with a cylindrical
 * shank behind it), an infinite cylinder, and a die (a flat ring whose
 * circular opening has its edge rounded by a fillet).  Each is a rigid body
 * moving with its reference point; the contact only needs the signed distance
 * of a point to the surface and the surface normal there, so that is all a
 * tool answers (docs/forming.md, Contact).
 *
 * Every surface here is the boundary of a convex set dilated by a radius
 * (a plane, a point, a half-line, a line, a quadrant of the meridian plane):
 * the signed distance is the distance to that core minus the radius, which
 * is exact on both sides of the surface, and its normal is continuous where
 * a flat part meets a rounded one (no force jump at the die fillet). */
#ifndef PF_DRIVER_HOSTS_FORM_TOOL_H
#define PF_DRIVER_HOSTS_FORM_TOOL_H

#include <stddef.h>

typedef enum {
    PF_FORM_TOOL_PLANE,     /* flat, e.g. a blank holder or the die's face */
    PF_FORM_TOOL_SPHERE,    /* hemispherical punch, contact on the outside */
    PF_FORM_TOOL_DIE,       /* flat ring with a filleted circular opening, contact on top */
    PF_FORM_TOOL_CYLINDER   /* infinite circular cylinder, contact on the outside */
} pf_form_tool_kind;

/* Geometry in the initial position; the whole tool moves with `offset`, the
 * current displacement of its reference point (no rotation).
 *   PLANE     the plane through ref with unit normal axis (out of the tool)
 *   SPHERE    centre ref, radius; if shank != 0, the punch also has a
 *             cylindrical shank of the same radius along +axis behind the
 *             centre (the sphere swept along the half-line ref + s axis,
 *             s >= 0), so a blank wrapping past the equator meets the shank
 *   CYLINDER  axis line through ref along axis, radius
 *   DIE       top face through ref with unit normal axis (up, out of the
 *             die), opening of radius `radius` about the axis line through
 *             ref (the bore's wall), edge between top face and bore rounded
 *             by a fillet of radius `fillet`: flat top from radius + fillet
 *             outwards, quarter-circle arc centred at radius + fillet, depth
 *             fillet below the top, then the bore wall, infinitely deep.
 *             With axis pointing down this is a blank holder ring. */
typedef struct pf_form_tool {
    pf_form_tool_kind kind;
    char name[64];          /* for messages, e.g. "PUNCH" */
    double ref[3];          /* reference point, initial position */
    double offset[3];       /* current displacement of the reference point */
    double axis[3];         /* unit vector (see above; unused by a SPHERE without shank) */
    double radius;          /* SPHERE, CYLINDER; DIE: the opening (bore) radius */
    double fillet;          /* DIE: fillet radius, >= 0 */
    int shank;              /* SPHERE: 1 with the shank along +axis */
    /* The blank's nodes the tool acts on, Abaqus' slave surface of its
     * *CONTACT PAIR: node k (0-based) only if touch[k] != 0; NULL: every
     * node.  Not owned (the case holds it); a segmented blank holder is
     * several tools, each on its own node set. */
    const unsigned char *touch;
} pf_form_tool;

/* 1 if the tool acts on node k (see touch). */
static inline int pf_form_tool_touches(const pf_form_tool *t, int k)
{
    return !t->touch || t->touch[k];
}

/* "PLANE", "SPHERE", "DIE", "CYLINDER". */
const char *pf_form_tool_kind_name(pf_form_tool_kind k);

/* 0, or -1 with a message naming the tool: radius > 0 (fillet >= 0 for a
 * DIE), a unit axis (within 1e-9) where the kind needs one, finite numbers. */
int pf_form_tool_check(const pf_form_tool *t, char *err, size_t errlen);

/* Signed distance of x to the tool's surface in its current position
 * (> 0 outside the tool, < 0 inside), and n = the unit outward normal of the
 * surface at the closest point (the gradient of the distance).  Where the
 * closest point is not unique (a sphere's centre, the axis of a cylinder or
 * of the die's opening) n is one of the candidates, chosen reproducibly. */
double pf_form_tool_gap(const pf_form_tool *t, const double x[3], double n[3]);

/* pf_form_tool_gap of the m points x + 3 k[i] (i < m, x node-major): d[i]
 * and the normal at n + 3 i, the same bits, with the tool's constants
 * loaded once (the contact's near nodes, most of them over a die's face). */
void pf_form_tool_gaps(const pf_form_tool *t, const double *x, int m, const int *k, double *d,
                       double *n);

/* A unit vector normal to the unit vector a, chosen reproducibly (from the
 * coordinate axis least aligned with a). */
void pf_form_tool_perpendicular(const double a[3], double e[3]);

#endif
