/* The water's loads on a free object (a point): drag against the water's velocity, the inertia of the
 * water (added mass on the relative acceleration and Froude–Krylov) and buoyancy, on its wetted part.
 *
 * A point of volume V > 0 is a sphere of radius R = (3V/4π)^{1/3}; its wetted fraction is that of the
 * sphere under the free surface ζ, s(h) = (1 + u)²(2 − u)/4 with u = h/R clamped to [−1, 1] and
 * h = ζ − z the depth of its centre (ds/dh = 3(1 − u²)/(4R): the waterplane area over V). A point without
 * volume is always wet (as in MoorDyn-C, where points keep their buoyancy and drag above the water).
 * With the object's mass M = m + A (A = ρ_w V Ca) and constant load f₀ (which holds the buoyancy
 * B = ρ_w g V), its residual is
 *
 *     R = M a − f₀ + (1 − s)(B e_z − A a) − s [ρ_w V (1 + Ca) a_f + ½ρ_w CdA |U − v| (U − v)]
 *
 * with U and a_f the water's velocity and acceleration at the object (MoorDyn-C omits the
 * Froude–Krylov term of points). */
#ifndef PYMOORFEM_OBJECT_WATER_H
#define PYMOORFEM_OBJECT_WATER_H

#include <stdbool.h>

#include "border.h"

void object_water(const Border *border, const Water *water, Workspace *work, int64_t p, double cK, double cC,
                  double cM, bool want);

#endif
