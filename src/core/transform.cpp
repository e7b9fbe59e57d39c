#include "core/transform.h"

#include <cmath>
#include <numbers>

namespace raycast {

Affine inverse(const Affine& a) {
    const auto& m = a.linear;
    const Vec3 c0 = cross({m[0][1], m[1][1], m[2][1]}, {m[0][2], m[1][2], m[2][2]});  // cofactor rows
    const Vec3 c1 = cross({m[0][2], m[1][2], m[2][2]}, {m[0][0], m[1][0], m[2][0]});
    const Vec3 c2 = cross({m[0][0], m[1][0], m[2][0]}, {m[0][1], m[1][1], m[2][1]});
    const double det = m[0][0] * c0.x + m[1][0] * c0.y + m[2][0] * c0.z;
    Affine inv;
    const Vec3 rows[3] = {c0 / det, c1 / det, c2 / det};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) inv.linear[r][c] = rows[r][c];
    inv.offset = -inv.vector(a.offset);
    return inv;
}

Affine compose(const Affine& outer, const Affine& inner) {
    Affine out;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            out.linear[r][c] = outer.linear[r][0] * inner.linear[0][c] + outer.linear[r][1] * inner.linear[1][c] +
                               outer.linear[r][2] * inner.linear[2][c];
    out.offset = outer.point(inner.offset);
    return out;
}

bool isIdentity(const Affine& a) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (a.linear[r][c] != (r == c ? 1 : 0)) return false;
    return a.offset == Vec3{};
}

Affine scaleRotateTranslate(const Vec3& scale, const Vec3& rotateDegrees, const Vec3& translate) {
    Affine m;
    for (int a = 0; a < 3; ++a) m.linear[a][a] = scale[a];
    for (int axis = 0; axis < 3; ++axis) {
        const double angle = rotateDegrees[axis] * std::numbers::pi / 180;
        const double c = std::cos(angle), s = std::sin(angle);
        const int i = (axis + 1) % 3, j = (axis + 2) % 3;  // the rotated plane: y-z about x, z-x about y, x-y about z
        Affine rotation;
        rotation.linear[i][i] = c;
        rotation.linear[i][j] = -s;
        rotation.linear[j][i] = s;
        rotation.linear[j][j] = c;
        m = compose(rotation, m);
    }
    m.offset = translate;
    return m;
}

Transform::Transform(const Affine& worldFromObject_)
    : worldFromObject(worldFromObject_), objectFromWorld(inverse(worldFromObject_)), identity(isIdentity(worldFromObject_)) {
    double frobenius = 0;
    for (const auto& row : worldFromObject.linear)
        for (double x : row) frobenius += x * x;
    scale = std::sqrt(frobenius);
}

Aabb Transform::boundsToWorld(const Aabb& box) const {
    if (identity) return box;
    if (!box.finite()) return box.empty() ? box : Aabb{{-Aabb::inf, -Aabb::inf, -Aabb::inf}, {Aabb::inf, Aabb::inf, Aabb::inf}};
    Aabb world;
    for (int corner = 0; corner < 8; ++corner)
        world.grow(worldFromObject.point({corner & 1 ? box.hi.x : box.lo.x, corner & 2 ? box.hi.y : box.lo.y,
                                          corner & 4 ? box.hi.z : box.lo.z}));
    return world;
}

}  // namespace raycast
