/* The water's loads on a free object (see object_water.h). */
#include <math.h>

#include "object_water.h"

/* the wetted fraction s of a sphere of radius R whose centre is h below the surface, and ds/dh */
static void sphere_wet_fraction(double h, double R, double *s, double *ds)
{
    if (!(R > 0.0) || h >= R) {
        *s = 1.0;
        *ds = 0.0;
    } else if (h <= -R) {
        *s = 0.0;
        *ds = 0.0;
    } else {
        double u = h / R;
        *s = 0.25 * (1.0 + u) * (1.0 + u) * (2.0 - u);
        *ds = 0.75 * (1.0 - u * u) / R;
    }
}

void object_water(const Border *border, const Water *water, Workspace *work, int64_t p, double cK, double cC,
                  double cM, bool want)
{
    const ObjectWater *ow = &water->objects;
    int64_t u = border->object_dof[p];
    double *R = work->R + u;
    const double *x = work->qa + u, *v = work->va + u, *a = work->aa + u;
    double zeta = ow->elevation != NULL && p < ow->n ? ow->elevation[p] : 0.0;
    double s, ds_dh;
    sphere_wet_fraction(zeta - x[2], water->surface && p < ow->n ? ow->radius[p] : 0.0, &s, &ds_dh);
    CurrentSample current = {ZERO3, ZERO3};
    if (water_moves(water))
        current = current_at(water, x[2]);
    Vec3 af = ZERO3;
    if (ow->velocity != NULL && p < ow->n) {
        current.U = axpy3(1.0, vec3(ow->velocity[3 * p], ow->velocity[3 * p + 1], ow->velocity[3 * p + 2]),
                          current.U);
        af = vec3(ow->acceleration[3 * p], ow->acceleration[3 * p + 1], ow->acceleration[3 * p + 2]);
    }
    bool known = p < ow->n;   /* objects without water data: drag only, always wet */
    double cd = border->drag[p];
    double A = known ? ow->added_mass[p] : 0.0, FI = known ? ow->fluid_inertia[p] : 0.0;
    double B = known ? ow->buoyancy[p] : 0.0;
    Vec3 ur = vec3(current.U.c[0] - v[0], current.U.c[1] - v[1], current.U.c[2] - v[2]);
    double un = sqrt(dot3(ur, ur));
    /* ∂R/∂s: the wet part of the residual */
    Vec3 wet_part = ZERO3;
    for (int c = 0; c < 3; c++) {
        wet_part.c[c] = A * a[c] - FI * af.c[c] - cd * un * ur.c[c];
        R[c] += (1.0 - s) * -A * a[c] - s * (FI * af.c[c] + cd * un * ur.c[c]);
    }
    R[2] += (1.0 - s) * B;
    wet_part.c[2] -= B;
    if (!want)
        return;
    double *jac = work->object_jac + 9 * p;
    /* ∂(drag)/∂u_r = cd (|u_r| I + u_r ⊗ u_r/|u_r|); u_r = U(z) − v */
    Mat3 D = identity3(cd * un);
    if (un > 0.0)
        D = madd3(cd / un, outer3(ur, ur), D);
    Vec3 DdU = matvec3(D, current.dU_dz);
    for (int c = 0; c < 3; c++) {
        for (int d = 0; d < 3; d++)
            jac[3 * c + d] += cC * s * D.m[3 * c + d] - (c == d ? cM * (1.0 - s) * A : 0.0);
        /* column z: the drag's current profile and the wetted fraction (ds/dz = −ds/dh) */
        jac[3 * c + 2] += cK * (-s * DdU.c[c] - ds_dh * wet_part.c[c]);
    }
}
