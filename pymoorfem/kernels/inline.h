/* ALWAYS_INLINE: the functions of a quadrature point are inlined into the element loops (as they must be for
 * speed: a call per term and point costs more than its arithmetic; numba's inline="always" did the same).
 * ``static ALWAYS_INLINE`` for a function of one file, ``ALWAYS_INLINE`` for one declared in a header (C99's
 * inline definition is then also an external one, since the header declares it without ``inline``). */
#ifndef PYMOORFEM_INLINE_H
#define PYMOORFEM_INLINE_H

#if defined(__GNUC__)
#define ALWAYS_INLINE __attribute__((always_inline)) inline
#else
#define ALWAYS_INLINE inline
#endif

#endif
