#include "driver/hosts/guard.h"

#include "core/clones.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>

/* Signalling NaNs (quiet bit clear) with a payload that counts the word:
 * no arithmetic result, no copy of another word of the guard. */
#define CANARY_BITS UINT64_C(0x7FF4DEAD00000000)

static double canary(size_t i)
{
    uint64_t bits = CANARY_BITS | (uint64_t)(i & 0xFFFFFFFFu);
    double v;
    memcpy(&v, &bits, sizeof v);
    return v;
}

size_t pf_guard_words(size_t nb)
{
    return PF_GUARD_COMPONENTS * (nb > 0 ? nb : 1);
}

_Static_assert(PF_GUARD_COMPONENTS % 4 == 0, "the loops below go by groups of 4 words");

/* The words in groups of 4 (pf_guard_words is a multiple of 4), each word
 * as its bits: canary(4 k + j) = base + j with base = canary(4 k). */
static uint64_t group_base(size_t k)
{
    return CANARY_BITS | (uint32_t)(4 * k);
}

static void arm_one(double *end, size_t nw)
{
    for (size_t k = 0; k < nw / 4; k++) {
        uint64_t base = group_base(k);
        for (int j = 0; j < 4; j++) {
            uint64_t bits = base + (uint64_t)j;
            memcpy(end + 4 * k + j, &bits, sizeof bits);
        }
    }
}

static double *guard_end(const pf_guard *g)
{
    return g->a + g->n * g->nb;
}

/* The first guard is armed word by word; every other guard as long or
 * shorter is a prefix of it (the canaries count from 0 in each), so it is
 * a copy of the first's words (libc's memcpy and memcmp go 32 bytes at a
 * time: the vumat_ call arms and checks 19 guards of 4 words a point). */
void pf_guard_arm(const pf_guard *g, int ng)
{
    size_t nw0 = ng > 0 ? pf_guard_words(g[0].nb) : 0;
    for (int m = 0; m < ng; m++) {
        size_t nw = pf_guard_words(g[m].nb);
        if (m > 0 && nw <= nw0)
            memcpy(guard_end(&g[m]), guard_end(&g[0]), nw * sizeof(double));
        else
            arm_one(guard_end(&g[m]), nw);
    }
}

/* Bit differences of the guard words from their canaries, or-ed together. */
static uint64_t changed(const double *end, size_t groups)
{
    uint64_t diff = 0;
    for (size_t k = 0; k < groups; k++) {
        uint64_t base = group_base(k);
        for (int j = 0; j < 4; j++) {
            uint64_t bits;
            memcpy(&bits, end + 4 * k + j, sizeof bits);
            diff |= bits ^ (base + (uint64_t)j);
        }
    }
    return diff;
}

/* 1-based component the furthest changed guard word i belongs to. */
static size_t reach(const pf_guard *g, size_t i)
{
    size_t nb = g->nb > 0 ? g->nb : 1;
    if (g->layout == PF_GUARD_COLUMNS)
        return g->n + i / nb + 1;
    return g->n + i + 1; /* past the last point's components */
}

/* Whether guard m differs from its canaries: the first word by word, the
 * others against the first once it is found intact (pf_guard_arm). */
static int guard_changed(const pf_guard *g, int m, size_t nw0)
{
    size_t nw = pf_guard_words(g[m].nb);
    if (m > 0 && nw <= nw0)
        return memcmp(guard_end(&g[m]), guard_end(&g[0]), nw * sizeof(double)) != 0;
    return changed(guard_end(&g[m]), nw / 4) != 0;
}

#if PF_CLONES_ON
/* Where the CPU has AVX-512: all the guards' words in one pass, 8 words a
 * vector against counters (canary(i) is CANARY_BITS + i below 2^32 words,
 * its low 32 bits being 0), no branch on a word: a vpternlog and an add
 * per 8 words, about half of what memcmp takes (the vumat_ call checks 19
 * guards of 4 words a point after every call).  Without AVX-512 gcc splits
 * the 64-byte vectors through memory: AVX2 has its own below, the other
 * CPUs keep memcmp. */
typedef uint64_t guard_vec __attribute__((vector_size(64)));

/* Words i .. nw - 1 one at a time, the vector loops' rest (and all of a
 * guard of 2^32 words or more, whose counters would wrap). */
static inline uint64_t tail_changed(const double *end, size_t i, size_t nw)
{
    uint64_t diff = 0;
    for (; i < nw; i++) {
        uint64_t bits;
        memcpy(&bits, end + i, sizeof bits);
        diff |= bits ^ (CANARY_BITS | (uint64_t)(i & 0xFFFFFFFFu));
    }
    return diff;
}

__attribute__((target("avx512f"))) static uint64_t changed_wide(const double *end, size_t nw)
{
    const uint64_t C = CANARY_BITS;
    const guard_vec step = {8, 8, 8, 8, 8, 8, 8, 8};
    guard_vec d = {0}, e = {C, C + 1, C + 2, C + 3, C + 4, C + 5, C + 6, C + 7}, x;
    size_t i = 0, len = nw < ((size_t)1 << 32) ? nw : 0;
    for (; i + 8 <= len; i += 8) {
        memcpy(&x, end + i, sizeof x);
        d |= x ^ e, e += step;
    }
    uint64_t diff = tail_changed(end, i, nw);
    for (int j = 0; j < 8; j++)
        diff |= d[j];
    return diff;
}

/* The same at AVX2, 4 words a vector, four vectors a step: one load a
 * vector against memcmp's two (the first guard's words and these), on a
 * pass bound by those loads. */
typedef uint64_t guard_vec4 __attribute__((vector_size(32)));

__attribute__((target("avx2"))) static uint64_t changed_avx2(const double *end, size_t nw)
{
    const uint64_t C = CANARY_BITS;
    const guard_vec4 step = {16, 16, 16, 16};
    guard_vec4 d0 = {0}, d1 = {0}, d2 = {0}, d3 = {0}, x0, x1, x2, x3;
    guard_vec4 e0 = {C, C + 1, C + 2, C + 3}, e1 = e0 + 4, e2 = e0 + 8, e3 = e0 + 12;
    size_t i = 0, len = nw < ((size_t)1 << 32) ? nw : 0;
    for (; i + 16 <= len; i += 16) {
        memcpy(&x0, end + i, sizeof x0), memcpy(&x1, end + i + 4, sizeof x1);
        memcpy(&x2, end + i + 8, sizeof x2), memcpy(&x3, end + i + 12, sizeof x3);
        d0 |= x0 ^ e0, d1 |= x1 ^ e1, d2 |= x2 ^ e2, d3 |= x3 ^ e3;
        e0 += step, e1 += step, e2 += step, e3 += step;
    }
    uint64_t diff = tail_changed(end, i, nw);
    d0 |= d1 | d2 | d3;
    for (int j = 0; j < 4; j++)
        diff |= d0[j];
    return diff;
}

/* Whether any of the ng guards changed, each by changed (one of the two
 * above: a call a guard, 19 a vumat_ call). */
static int any_changed_by(const pf_guard *g, int ng, uint64_t (*changed)(const double *, size_t))
{
    uint64_t diff = 0;
    for (int m = 0; m < ng; m++)
        diff |= changed(guard_end(&g[m]), pf_guard_words(g[m].nb));
    return diff != 0;
}
#endif

/* Whether any of the ng guards changed. */
static int any_changed(const pf_guard *g, int ng)
{
#if PF_CLONES_ON
    if (__builtin_cpu_supports("avx512f"))
        return any_changed_by(g, ng, changed_wide);
    if (__builtin_cpu_supports("avx2"))
        return any_changed_by(g, ng, changed_avx2);
#endif
    size_t nw0 = ng > 0 ? pf_guard_words(g[0].nb) : 0;
    for (int m = 0; m < ng; m++)
        if (guard_changed(g, m, nw0))
            return 1;
    return 0;
}

int pf_guard_check(const pf_guard *g, int ng, const char *entry, char *err, size_t errlen)
{
    if (!any_changed(g, ng))
        return 0;
    size_t nw0 = ng > 0 ? pf_guard_words(g[0].nb) : 0;
    for (int m = 0; m < ng; m++) {
        const double *end = guard_end(&g[m]);
        size_t last = 0, nw = pf_guard_words(g[m].nb);
        if (!guard_changed(g, m, nw0))
            continue;
        for (size_t i = 0; i < nw; i++) {
            double c = canary(i);
            if (memcmp(&end[i], &c, sizeof c) != 0)
                last = i;
        }
        snprintf(err, errlen, "%s wrote past %s: %s %zu, writes reach at least %zu", entry,
                 g[m].name, g[m].count, g[m].n, reach(&g[m], last));
        return -1;
    }
    return 0;
}
