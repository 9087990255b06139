/* 3-vectors and 3×3 matrices as small values, for the quadrature-point kernels.
 *
 * A Vec3 holds (x, y, z); a Mat3 is row-major, m[3c + d] = A_cd. Both are passed and returned by value:
 * the compiler keeps them in registers once the functions are inlined (all kernels are compiled as one
 * translation unit, see build.py). The operations are written out in the order of their terms so that
 * every result is the IEEE result of that expression (no -ffast-math, no contraction into FMAs). */
#ifndef PYMOORFEM_VEC3_H
#define PYMOORFEM_VEC3_H

#include "inline.h"

typedef struct { double c[3]; } Vec3;
typedef struct { double m[9]; } Mat3;

static const Vec3 ZERO3 = {{0.0, 0.0, 0.0}};
static const Mat3 ZERO9 = {{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}};

static inline Vec3 vec3(double x, double y, double z) { Vec3 r = {{x, y, z}}; return r; }

/* a · b */
static inline double dot3(Vec3 a, Vec3 b) { return a.c[0] * b.c[0] + a.c[1] * b.c[1] + a.c[2] * b.c[2]; }

/* s a + b */
static inline Vec3 axpy3(double s, Vec3 a, Vec3 b)
{
    return vec3(s * a.c[0] + b.c[0], s * a.c[1] + b.c[1], s * a.c[2] + b.c[2]);
}

/* s a */
static inline Vec3 scale3(double s, Vec3 a) { return vec3(s * a.c[0], s * a.c[1], s * a.c[2]); }

/* a ⊗ b */
static inline Mat3 outer3(Vec3 a, Vec3 b)
{
    Mat3 r;
    for (int c = 0; c < 3; c++)
        for (int d = 0; d < 3; d++)
            r.m[3 * c + d] = a.c[c] * b.c[d];
    return r;
}

/* s A + B */
static inline Mat3 madd3(double s, Mat3 A, Mat3 B)
{
    Mat3 r;
    for (int i = 0; i < 9; i++)
        r.m[i] = s * A.m[i] + B.m[i];
    return r;
}

/* s A */
static inline Mat3 mscale3(double s, Mat3 A)
{
    Mat3 r;
    for (int i = 0; i < 9; i++)
        r.m[i] = s * A.m[i];
    return r;
}

/* s I */
static inline Mat3 identity3(double s)
{
    Mat3 r = ZERO9;
    r.m[0] = r.m[4] = r.m[8] = s;
    return r;
}

/* A v */
static inline Vec3 matvec3(Mat3 A, Vec3 v)
{
    return vec3(A.m[0] * v.c[0] + A.m[1] * v.c[1] + A.m[2] * v.c[2],
                A.m[3] * v.c[0] + A.m[4] * v.c[1] + A.m[5] * v.c[2],
                A.m[6] * v.c[0] + A.m[7] * v.c[1] + A.m[8] * v.c[2]);
}

/* a × b */
static inline Vec3 cross3(Vec3 a, Vec3 b)
{
    return vec3(a.c[1] * b.c[2] - a.c[2] * b.c[1], a.c[2] * b.c[0] - a.c[0] * b.c[2],
                a.c[0] * b.c[1] - a.c[1] * b.c[0]);
}

/* A B */
static inline Mat3 mmul3(Mat3 A, Mat3 B)
{
    Mat3 r;
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++)
            r.m[3 * i + k] = A.m[3 * i] * B.m[k] + A.m[3 * i + 1] * B.m[3 + k] + A.m[3 * i + 2] * B.m[6 + k];
    return r;
}

#endif
