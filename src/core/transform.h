// Affine maps in double, x -> linear x + offset, named destination-from-source as pbrt names them
// (worldFromObject), and an object's placement in the world (Transform): the one transform of
// every object of a scene, which the acceleration layer applies in one place (SceneAccel: rays
// into the object's space, hit details back into the world's).
#pragma once

#include "core/aabb.h"
#include "core/ray.h"
#include "core/vec.h"

namespace raycast {

struct Affine {
    double linear[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    Vec3   offset;

    Vec3 vector(const Vec3& v) const {
        return {linear[0][0] * v.x + linear[0][1] * v.y + linear[0][2] * v.z,
                linear[1][0] * v.x + linear[1][1] * v.y + linear[1][2] * v.z,
                linear[2][0] * v.x + linear[2][1] * v.y + linear[2][2] * v.z};
    }
    Vec3 point(const Vec3& p) const { return vector(p) + offset; }
    // linear^T v: maps object-space normals to world space when applied with objectFromWorld.
    Vec3 transposedVector(const Vec3& v) const {
        return {linear[0][0] * v.x + linear[1][0] * v.y + linear[2][0] * v.z,
                linear[0][1] * v.x + linear[1][1] * v.y + linear[2][1] * v.z,
                linear[0][2] * v.x + linear[1][2] * v.y + linear[2][2] * v.z};
    }
};

Affine inverse(const Affine& a);  // `a` must be invertible
Affine compose(const Affine& outer, const Affine& inner);  // outer after inner
bool isIdentity(const Affine& a);  // exactly the identity
// Scale, then rotate about x, then y, then z (degrees), then translate (the Mesh block's keys).
Affine scaleRotateTranslate(const Vec3& scale, const Vec3& rotateDegrees, const Vec3& translate);

// Where an object stands: worldFromObject, with its inverse and a bound on its stretch, computed
// once. Rays go into the object's space by objectFromWorld without renormalising the direction,
// so a hit's t is the same in both spaces; normals come back by the inverse transpose.
struct Transform {
    Affine worldFromObject;
    Affine objectFromWorld;
    double scale    = 0;     // Frobenius norm of worldFromObject's linear part: no length in the
                             // object stretches by more (a bound: sqrt 3 for the identity)
    bool   identity = true;  // worldFromObject is exactly the identity: rays, points and normals
                             // are used as they are (multiplying by it would change no finite value
                             // but the sign of a zero)

    explicit Transform(const Affine& worldFromObject = {});

    Ray  rayToObject(const Ray& ray) const {
        return identity ? ray : Ray{objectFromWorld.point(ray.origin), objectFromWorld.vector(ray.dir)};
    }
    Vec3 pointToObject(const Vec3& p) const { return identity ? p : objectFromWorld.point(p); }
    // An object-space normal (of any length) in world space, not normalised.
    Vec3 normalToWorld(const Vec3& n) const { return identity ? n : objectFromWorld.transposedVector(n); }
    // An object-space unit normal in world space, unit length; the identity passes it through,
    // and zero stays zero (a point without a tangent plane, shaded as unlit).
    Vec3 unitNormalToWorld(const Vec3& n) const {
        if (identity) return n;
        const Vec3 world = objectFromWorld.transposedVector(n);
        const double len = length(world);
        return len > 0 ? world / len : Vec3{};
    }
    // The world box of the eight corners of an object-space box.
    Aabb boundsToWorld(const Aabb& box) const;
};

}  // namespace raycast
