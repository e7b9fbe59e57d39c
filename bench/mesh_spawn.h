// The origin of a shadow ray leaving a mesh hit, as the renderer spawns it (render/shading.cpp's
// surfacePoint: sp.p + sp.offset * sp.spawnNormal), computed from the hit point and the
// triangle's geometric normal and offset alone (InnerAccel<MeshInstance>::spawnAt), without the
// shading normal, the material and the colour that surfacePoint also finds. For
// bench/mesh_bench.cpp: Embree's side of that bench computes its hit point and geometric normal
// and no shading data, so raycast's side computes the same things and no more.
// tests/mesh_spawn_test.cpp checks it against surfacePoint bit for bit. It lives with the bench,
// its only user, not in the library; the test builds it from here too.
#pragma once

#include "accel/scene_accel.h"

namespace raycast {

// The origin of the spawned rays of `hit`, which must be on a mesh object of accel's scene.
// Out of line in its own file (mesh_spawn.cpp), compiled with the library's flags into the bench
// and the test alike, so that no caller inlines it under other contractions: both get one rounding.
Vec3 meshSpawnOrigin(const SceneAccel& accel, const Ray& ray, const Hit& hit);

}  // namespace raycast
