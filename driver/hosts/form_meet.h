/* The forming host's meeting point of its threads (form_explicit.c): a
 * barrier with a serial part, run by the last thread to arrive.
 *
 * An increment's phases last 0.05-1 ms, so a thread mostly waits for its
 * partner tens of microseconds.  A meeting slept through on a futex costs
 * 22-24 us on a busy core (0.6 us spinning; docs/bench.md, fifth pass),
 * and on an idle guest whose idle loop halts at once, as long as the host
 * takes to run the halted virtual CPU again.  Spinning instead costs
 * nothing on an idle machine but, on a loaded one, the CPU share of a
 * thread whose partner has no core.  So a waiting thread spins
 * PF_FORM_SPIN_NS, then yields its core (sched_yield) between looks until
 * PF_FORM_YIELD_NS, then sleeps: on an idle machine yield returns at once
 * and the core never halts; on a loaded one the others run meanwhile, and
 * the thread is woken by the scheduler, not by its partner's futex call.
 * (A spin budget halved after every spin in vain, as before, stays down
 * once a few long waits have brought it there, every ordinary wait then
 * longer than it: the threads then slept through most meetings.) */
#ifndef PF_DRIVER_HOSTS_FORM_MEET_H
#define PF_DRIVER_HOSTS_FORM_MEET_H

#include <pthread.h>
#include <stdatomic.h>

#define PF_FORM_SPIN_NS 5000L
#define PF_FORM_YIELD_NS 1000000L

typedef struct {
    atomic_uint arrived, gen;   /* threads at the meeting; meetings held */
    atomic_uint sleepers;       /* threads asleep (or going to sleep) on cv */
    unsigned n;
    pthread_mutex_t mu;
    pthread_cond_t cv;
} pf_form_meeting;

/* For n threads: 0, or -1 when the mutex or condition cannot be made. */
int pf_form_meeting_init(pf_form_meeting *m, unsigned n);
void pf_form_meeting_destroy(pf_form_meeting *m);

/* Every one of the n threads calls it; the last to arrive calls
 * serial(arg) (when not NULL) before it lets the others go, so that what
 * serial writes is seen by all after the meeting. */
void pf_form_meet(pf_form_meeting *m, void (*serial)(void *), void *arg);

#endif
