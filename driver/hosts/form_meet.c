#include "driver/hosts/form_meet.h"

#include <sched.h>
#include <time.h>

static void cpu_relax(void)
{
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

static long now_ns(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1000000000L + t.tv_nsec;
}

int pf_form_meeting_init(pf_form_meeting *m, unsigned n)
{
    atomic_init(&m->arrived, 0);
    atomic_init(&m->gen, 0);
    atomic_init(&m->sleepers, 0);
    m->n = n;
    if (pthread_mutex_init(&m->mu, NULL))
        return -1;
    if (pthread_cond_init(&m->cv, NULL)) {
        pthread_mutex_destroy(&m->mu);
        return -1;
    }
    return 0;
}

void pf_form_meeting_destroy(pf_form_meeting *m)
{
    pthread_mutex_destroy(&m->mu);
    pthread_cond_destroy(&m->cv);
}

/* 1 once meeting g is over, 0 when it is time to sleep (form_meet.h). */
static int wait_awake(pf_form_meeting *m, unsigned g)
{
    long t0 = now_ns();
    for (unsigned i = 1;; i++) {
        if (atomic_load_explicit(&m->gen, memory_order_acquire) != g)
            return 1;
        if (i % 16)
            cpu_relax();
        else {
            long t = now_ns() - t0;
            if (t > PF_FORM_YIELD_NS)
                return 0;
            if (t > PF_FORM_SPIN_NS)
                sched_yield();
        }
    }
}

/* The sleepers count and the meeting's number are read and written in one
 * total order (seq_cst) on both sides: a thread that counts itself before
 * the last one looks is woken, one that counts itself after sees the new
 * number and does not sleep.  So the last thread takes the mutex only when
 * someone sleeps. */
void pf_form_meet(pf_form_meeting *m, void (*serial)(void *), void *arg)
{
    unsigned g = atomic_load_explicit(&m->gen, memory_order_acquire);
    if (atomic_fetch_add_explicit(&m->arrived, 1, memory_order_acq_rel) + 1 == m->n) {
        if (serial)
            serial(arg);
        atomic_store_explicit(&m->arrived, 0, memory_order_relaxed);
        atomic_store(&m->gen, g + 1);
        if (atomic_load(&m->sleepers) > 0) {
            pthread_mutex_lock(&m->mu);
            pthread_cond_broadcast(&m->cv);
            pthread_mutex_unlock(&m->mu);
        }
        return;
    }
    if (wait_awake(m, g))
        return;
    pthread_mutex_lock(&m->mu);
    atomic_fetch_add(&m->sleepers, 1);
    while (atomic_load(&m->gen) == g)
        pthread_cond_wait(&m->cv, &m->mu);
    atomic_fetch_sub(&m->sleepers, 1);
    pthread_mutex_unlock(&m->mu);
}
