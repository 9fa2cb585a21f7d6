/* Functions built once per vector width, the loader choosing one for the
 * CPU (gcc's target_clones, ifunc on x86-64 ELF): AVX-512 (64-byte
 * vectors), AVX2 (32 bytes) and the baseline (16-byte SSE2).  For block
 * loops that vectorise: the membrane laws' chunk kernels (laws/membrane/
 * xchunk.h), the hosts' block kinematics and guard words.  The same bits
 * from each clone: an IEEE add, mul, div or sqrt rounds alike in any lane
 * width, integer operations are exact, and no clone contracts
 * (-ffp-contract=off).  What a cloned function calls must be
 * PF_CLONE_INLINE: gcc does not inline an ordinary function into a clone,
 * which would leave its body baseline.  PF_NO_CLONES, or another compiler:
 * the baseline build alone (PF_CLONES_ON 0; 1 where gcc's x86-64 target
 * attributes and __builtin_cpu_supports are there). */
#ifndef PF_CORE_CLONES_H
#define PF_CORE_CLONES_H

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__) && \
    !defined(PF_NO_CLONES)
#define PF_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#define PF_CLONES_ON 1
#else
#define PF_CLONES
#define PF_CLONES_ON 0
#endif
#define PF_CLONE_INLINE static inline __attribute__((always_inline))

#endif
