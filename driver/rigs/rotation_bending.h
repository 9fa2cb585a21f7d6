/* Rotation bending in a rheometer (Doerr et al. 2017, section 3.1): one end of the
 * specimen clamped in a shaft turned at a commanded speed, the free bending
 * length L_b bent to uniform curvature kappa = phi / L_b (the base
 * kinematics, docs/rotation-bending.md), the shaft moment M = width x section moment.  The
 * section law runs through ugens_ or vugens_ by the section host
 * (driver/hosts/section_host.h), never by a kernel call.
 *
 * Fixture effects, each off unless switched on (for the gap diagnosis):
 * - drive inertia: the rotation follows the command through a second-order
 *   servo, phi'' + 2 zeta wn phi' + wn^2 phi = wn^2 phi_cmd, and the shaft
 *   moment includes J phi'' (start-up overshoot);
 * - fixture friction at large rotation: a torque mf (phi - phi_f) / phi_f
 *   opposing the motion once phi > phi_f (the specimen rubbing on the
 *   fixture);
 * - pivot offset: the effective bending length is L_b + offset;
 * - rotation zero offset: the rotation column reads phi - phi0 (the encoder
 *   zeroed off the specimen's unloaded state; the run goes on to phi_max
 *   read), so the lab curve is the true one shifted by phi0 in rotation;
 * - moment drift: the load cell's reading grows by mdrift t with the test's
 *   time (thermal drift of the transducer), alike at every speed in time,
 *   so largest in rotation at the slowest speed;
 * - drive compliance: the drive train between the encoder and the clamp
 *   twists under the specimen's moment, so the specimen turns by
 *   phi_s = phi - cdrive M (cdrive = 1 / k_drive) while the rotation column
 *   reads the motor's phi (UGENS only).  Each increment's phi_s is the
 *   root of that equation by Newton's method on the section's answers (the
 *   section host's revise call: the zero increment from the increment's
 *   start, then trial increments): one step for laws linear in the
 *   increment (elastic, Voigt-Kelvin), iterated for the others.
 *
 * Measured drive (DRIVE=RECORD, a fit option): the rotation follows a lab
 * record (time, rotation) instead of the command, through cubic Hermite
 * segments on the rows' three-point rates, so the section sees the record's
 * rate and, with INERTIA, the shaft moment includes J phi'' on the record's
 * acceleration (three-point differences); WN and ZETA play no part. */
#ifndef PF_DRIVER_RIGS_ROTATION_BENDING_H
#define PF_DRIVER_RIGS_ROTATION_BENDING_H

#include "driver/cases/section_case.h"
#include "driver/rigs/rigrun.h"

extern const pf_rig pf_rig_rotation_bending;
/* Its case file's keywords (the fits of calib/ read the same files). */
extern const pf_schema pf_rig_rotation_bending_schema;

typedef struct {
    double rpm;             /* commanded speed */
    double length;          /* bending length L_b, mm */
    double width;           /* specimen width, mm */
    double phi_max;         /* final commanded rotation, rad */
    double temperature;
    int n, every;
    pf_sentry entry;
    int inertia;            /* drive inertia switch */
    double wn, zeta, J;     /* rad/s, -, N mm s^2 */
    int friction;
    double mf, phi_f;       /* N mm, rad */
    int pivot;
    double offset;          /* mm */
    int zero;
    double phi0;            /* rad: the rotation reading's zero offset */
    int drift;
    double mdrift;          /* N mm/s: the moment reading's drift */
    int compliance;
    double cdrive;          /* rad/(N mm): the drive's compliance, 1 / k_drive */
    int record;             /* DRIVE=RECORD: rec_t / rec_phi drive the rig */
    int rec_n;              /* rows of the record (>= 3, time ascending) */
    const double *rec_t, *rec_phi;   /* not owned */
} pf_rotbend_setup;

/* Reads *RIG, TYPE=ROTATION BENDING (file:line messages). */
int pf_rotbend_case(const pf_inp_kw *kw, pf_rotbend_setup *s, char *err, size_t errlen);

/* Columns: time, rotation (rad, measured), curvature (1/mm), moment (N mm,
 * shaft), SM1 (N mm/mm, section).  With s->record the run spans the record
 * (rec_t[0] = 0 to its last time) in s->n increments. */
int pf_rotbend_run(const pf_section_case *sec, const pf_entries *e, const pf_rotbend_setup *s,
                   pf_rig_table *out, char *err, size_t errlen);

#endif
