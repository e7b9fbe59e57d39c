// Embree 3's own sphere geometry (RTC_GEOMETRY_TYPE_SPHERE_POINT) on a scene of spheres: the
// peer figure for the million-sphere cloud of bench/povray/make_spheres.py (docs/speed.md,
// "Primary hits by projection"). The scene's camera at 1920x1080, one primary ray per pixel
// centre and one shadow ray towards the scene's first point light per primary hit, 2 threads,
// each ray alone (rtcIntersect1, rtcOccluded1) and in packets of eight neighbouring pixels of a
// row (rtcIntersect8, rtcOccluded8, coherent). Prints the build time and, per pass, the rays
// cast, the primary hits and Mrays/s; the figure is the median pass. Every primary ray is cast:
// Embree has no tile culling, so its ray count is the picture's, where raycast's `--stats`
// counts the rays its culled tiles do not skip.
// Run: build/bench/raycast_sphere_embree_bench SCENE [passes]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "render/camera.h"
#include "scene/load_scene.h"

namespace raycast {
namespace {

constexpr int width = 1920, height = 1080, threads = 2;
using Clock = std::chrono::steady_clock;

struct Pass {
    double seconds;
    std::uint64_t rays, hits;
};

int run(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s SCENE [passes]\n", argv[0]);
        return 2;
    }
    const int passes = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
    const Scene scene = loadSceneFile(argv[1]);
    Vec3 light;
    bool pointLight = false;
    for (const Light& l : scene.lights)
        if (!pointLight && l.kind == Light::Kind::Point) {
            light = l.position;
            pointLight = true;
        }
    if (!pointLight || scene.spheres.empty()) {
        std::fprintf(stderr, "the scene needs spheres and a point light\n");
        return 2;
    }
    std::vector<float> points;  // x, y, z, radius per sphere: RTC_FORMAT_FLOAT4
    for (const Sphere& s : scene.spheres)
        for (double v : {s.centre.x, s.centre.y, s.centre.z, s.radius}) points.push_back(static_cast<float>(v));

    const auto start = Clock::now();
    RTCDevice device = rtcNewDevice(fmt::format("threads={}", threads).c_str());
    RTCScene rtcScene = rtcNewScene(device);
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    rtcSetSharedGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, points.data(), 0,
                               4 * sizeof(float), scene.spheres.size());
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(rtcScene, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(rtcScene);
    fmt::print("{} spheres, Embree build {:.3f} s\n", scene.spheres.size(),
               std::chrono::duration<double>(Clock::now() - start).count());

    const Camera camera(scene.camera, width, height);
    const double offset = 1e-4 * scene.spheres.front().radius;  // off the surface, inside no other sphere
    // The shadow ray of a primary hit at distance t with geometric normal n.
    const auto shadowOf = [&](const Ray& ray, float t, Vec3 n, float& ox, float& oy, float& oz, float& dx, float& dy,
                              float& dz, float& far) {
        n = normalize(n);
        if (dot(n, ray.dir) > 0) n = -n;
        const Vec3 origin = ray.at(t) + offset * n;
        const Vec3 toLight = light - origin;
        const double distance = length(toLight);
        const Vec3 l = toLight / distance;
        ox = static_cast<float>(origin.x), oy = static_cast<float>(origin.y), oz = static_cast<float>(origin.z);
        dx = static_cast<float>(l.x), dy = static_cast<float>(l.y), dz = static_cast<float>(l.z);
        far = static_cast<float>(distance);
    };
    const auto row1 = [&](int y, std::uint64_t& rays, std::uint64_t& hits) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        for (int x = 0; x < width; ++x) {
            const Ray ray = camera.pixelCentreRay(y, x);
            RTCRayHit rh{};
            rh.ray.org_x = static_cast<float>(ray.origin.x), rh.ray.org_y = static_cast<float>(ray.origin.y);
            rh.ray.org_z = static_cast<float>(ray.origin.z);
            rh.ray.dir_x = static_cast<float>(ray.dir.x), rh.ray.dir_y = static_cast<float>(ray.dir.y);
            rh.ray.dir_z = static_cast<float>(ray.dir.z);
            rh.ray.tfar = INFINITY;
            rh.ray.mask = ~0u;
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            ++rays;
            rtcIntersect1(rtcScene, &context, &rh);
            if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
            ++hits;
            RTCRay shadow{};
            shadowOf(ray, rh.ray.tfar, {rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z}, shadow.org_x, shadow.org_y, shadow.org_z,
                     shadow.dir_x, shadow.dir_y, shadow.dir_z, shadow.tfar);
            shadow.mask = ~0u;
            ++rays;
            rtcOccluded1(rtcScene, &context, &shadow);
        }
    };
    const auto row8 = [&](int y, std::uint64_t& rays, std::uint64_t& hits) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        for (int x0 = 0; x0 < width; x0 += 8) {
            alignas(32) int valid[8], shadowValid[8];
            RTCRayHit8 rh{};
            Ray rays8[8];
            for (int i = 0; i < 8; ++i) {
                valid[i] = x0 + i < width ? -1 : 0;
                const Ray ray = rays8[i] = camera.pixelCentreRay(y, std::min(x0 + i, width - 1));
                rh.ray.org_x[i] = static_cast<float>(ray.origin.x), rh.ray.org_y[i] = static_cast<float>(ray.origin.y);
                rh.ray.org_z[i] = static_cast<float>(ray.origin.z);
                rh.ray.dir_x[i] = static_cast<float>(ray.dir.x), rh.ray.dir_y[i] = static_cast<float>(ray.dir.y);
                rh.ray.dir_z[i] = static_cast<float>(ray.dir.z);
                rh.ray.tfar[i] = INFINITY;
                rh.ray.mask[i] = ~0u;
                rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
                rays += valid[i] != 0;
            }
            rtcIntersect8(valid, rtcScene, &context, &rh);
            RTCRay8 shadow{};
            for (int i = 0; i < 8; ++i) {
                shadowValid[i] = valid[i] && rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID ? -1 : 0;
                if (!shadowValid[i]) continue;
                ++hits;
                ++rays;
                shadowOf(rays8[i], rh.ray.tfar[i], {rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]}, shadow.org_x[i],
                         shadow.org_y[i], shadow.org_z[i], shadow.dir_x[i], shadow.dir_y[i], shadow.dir_z[i],
                         shadow.tfar[i]);
                shadow.mask[i] = ~0u;
            }
            rtcOccluded8(shadowValid, rtcScene, &context, &shadow);
        }
    };
    tbb::task_arena arena(threads);
    const auto pass = [&](auto&& row) {
        std::atomic<std::uint64_t> rays{0}, hits{0};
        const auto t0 = Clock::now();
        arena.execute([&] {
            tbb::parallel_for(tbb::blocked_range<int>(0, height), [&](const tbb::blocked_range<int>& range) {
                std::uint64_t r = 0, h = 0;
                for (int y = range.begin(); y < range.end(); ++y) row(y, r, h);
                rays += r;
                hits += h;
            });
        });
        return Pass{std::chrono::duration<double>(Clock::now() - t0).count(), rays.load(), hits.load()};
    };
    // Alternating the two ways pass by pass, as the load of a shared machine drifts.
    std::vector<Pass> one, eight;
    for (int p = 0; p < passes; ++p) {
        one.push_back(pass(row1));
        eight.push_back(pass(row8));
    }
    const auto report = [](const char* name, std::vector<Pass> v) {
        std::sort(v.begin(), v.end(), [](const Pass& a, const Pass& b) { return a.seconds < b.seconds; });
        const Pass& m = v[v.size() / 2];
        fmt::print("{}: median {:.1f} ms ({:.1f} to {:.1f}), {} rays ({} primary hits), {:.2f} Mrays/s\n", name,
                   1e3 * m.seconds, 1e3 * v.front().seconds, 1e3 * v.back().seconds, m.rays, m.hits,
                   m.rays / m.seconds * 1e-6);
    };
    report("rtcIntersect1 + rtcOccluded1", one);
    report("rtcIntersect8 + rtcOccluded8", eight);
    rtcReleaseScene(rtcScene);
    rtcReleaseDevice(device);
    return 0;
}

}  // namespace
}  // namespace raycast

int main(int argc, char** argv) { return raycast::run(argc, argv); }
