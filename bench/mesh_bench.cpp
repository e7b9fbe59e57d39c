// Meshes at scale, raycast against Embree 3 (when found) on the same mesh, camera and light:
// a ~70k-triangle bumpy torus knot and 64 transformed copies of it written as one ~4.5M-triangle
// file, 1920x1080, 2 threads, one primary ray per pixel and one shadow ray per primary hit, each
// ray alone (raycast's SceneAccel::intersect, Embree's rtcIntersect1) and in packets of eight
// neighbouring pixels of a row (SceneAccel::intersect8 and occluded8, Embree's rtcIntersect8 and
// rtcOccluded8 with the coherent flag).
// Prints BVH build seconds, Mrays/s and peak memory (getrusage ru_maxrss) side by side, and the
// speed and build-time ratios again from passes and builds alternating raycast and Embree in one
// process (steadier under load).
// With a third argument, `raycast-packets`, `raycast-single`, `embree-packets` or
// `embree-single` (and a fourth, `small` or `large`, the 70k mesh unless said), it only renders
// that many passes of that path on the one mesh in this process and prints their median: for
// counting instructions (callgrind, or `perf stat -e instructions`) and profiling one path alone.
//
// Each measurement runs in its own child process, so that peak memory is that measurement's
// alone; the parent only forks and waits. The figure of a measurement is the median of its
// render passes. Run: build/bench/raycast_mesh_bench [folder for the generated meshes] [passes]
// Not a Google Benchmark: the fork per measurement does not fit its loop.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#ifdef RAYCAST_HAVE_EMBREE
#include <embree3/rtcore.h>
#endif

#include "accel/scene_accel.h"
#include "bench_meshes.h"
#include "mesh_spawn.h"
#include "render/camera.h"
#include "render/uninitialised_lanes.h"
#include "scene/load_mesh.h"

namespace raycast {
namespace {

constexpr int width = 1920, height = 1080, threads = 2;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// ---- The measured loop --------------------------------------------------------------------------

struct Figures {
    double build = 0;        // seconds
    double mraysPerSecond = 0;
    double peakMiB = 0;
    double coverage = 0;     // fraction of primary rays that hit
    double everyRay = 0;     // interleaved speed ratio with every ray cast from the root
    double packetMrays = 0;  // the same rays in packets of eight
    double packetGain = 0;   // interleaved speed ratio of raycast's packets to its single rays
    double packetWorst = 0, packetBest = 0;  // the least and largest round's packet ratio (raycast / Embree)
    std::size_t triangles = 0;
};

// Renders `passes` times in the renderer's tiles of 16 x 16 pixels (render/renderer.cpp):
// `enter(frustum)` says where a tile's primary rays enter the acceleration structure, and a tile
// that meets nothing (TileEntry::nothing) has its rays counted, not cast, as the renderer does;
// `trace(rays, n, entry, rayCount, hits)` casts the primary and shadow rays of n <= 8 pixels of
// a row.
template <class Enter, class Trace>
double medianMrays(int passes, const CameraSettings& settings, Enter&& enter, Trace&& trace, double& coverage) {
    constexpr int tile = 16, tilesX = (width + tile - 1) / tile, tilesY = (height + tile - 1) / tile;
    const Camera camera(settings, width, height);
    std::vector<double> rates;
    tbb::task_arena arena(threads);
    for (int pass = 0; pass < passes; ++pass) {
        std::atomic<std::uint64_t> rayCount{0}, hitCount{0};
        const auto start = Clock::now();
        arena.execute([&] {
            tbb::parallel_for(tbb::blocked_range<int>(0, tilesX * tilesY), [&](const tbb::blocked_range<int>& r) {
                std::uint64_t rays = 0, hits = 0;
                for (int t = r.begin(); t != r.end(); ++t) {
                    const int x0 = t % tilesX * tile, y0 = t / tilesX * tile;
                    const int x1 = std::min(x0 + tile, width), y1 = std::min(y0 + tile, height);
                    const TileEntry& entry = enter(camera.frustumThrough(x0, y0, x1, y1));
                    if (entry.ref == TileEntry::nothing) {
                        rays += static_cast<std::uint64_t>(x1 - x0) * (y1 - y0);
                        continue;
                    }
                    for (int y = y0; y < y1; ++y)
                        for (int x = x0; x < x1; x += 8) {
                            // Lanes past n are not set, and neither side reads them (as the
                            // renderer's tile loop: render/uninitialised_lanes.h).
                            UninitialisedLanes<Ray, 8> row;
                            const int n = std::min(8, x1 - x);
                            for (int i = 0; i < n; ++i) row.make(i, [&] { return camera.pixelCentreRay(y, x + i); });
                            trace(row.items, n, entry, rays, hits);
                        }
                }
                rayCount += rays;
                hitCount += hits;
            });
        });
        rates.push_back(rayCount.load() * 1e-6 / seconds(start));
        coverage = static_cast<double>(hitCount.load()) / (width * height);
    }
    std::sort(rates.begin(), rates.end());
    return rates[rates.size() / 2];
}

// A tracer of one pixel's rays made a tracer of n pixels' rays, one after the other.
template <class One>
auto oneByOne(One& one) {
    return [&one](const Ray (&row)[8], int n, const TileEntry& entry, std::uint64_t& rays, std::uint64_t& hits) {
        for (int i = 0; i < n; ++i) one(row[i], entry, rays, hits);
    };
}

// Every ray cast, from the root: no tile entry.
constexpr auto fromRoot = [](const Frustum&) -> const TileEntry& { return rootEntry; };

double peakMiB() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
}

// A scene of the one mesh, and its acceleration structure (the mesh's BVH) built on `threads` threads.
void buildScene(Scene& scene, std::optional<SceneAccel>& accel, const std::string& file, MeshGeometry geometry) {
    scene.meshData.emplace_back(file, std::move(geometry));
    scene.meshes.push_back(placeMesh(scene.meshData[0], 0));
    scene.objects.push_back({{ShapeKind::Mesh, 0}, 0});
    tbb::task_arena arena(threads);
    arena.execute([&] { accel.emplace(scene); });
}

// Loads and builds `file` for raycast, then calls use(view, enter, trace) with the tiles' entry
// (SceneAccel::entryFor) and the per-pixel tracer.
template <class Use>
void withRaycast(const std::string& file, Figures& f, Use&& use) {
    MeshGeometry geometry = loadMeshFile(file);
    const MeshFraming view = frame(geometry);
    f.triangles = geometry.triangleCount();
    Scene scene;
    std::optional<SceneAccel> built;
    const auto start = Clock::now();
    buildScene(scene, built, file, std::move(geometry));
    f.build = seconds(start);
    const SceneAccel& accel = *built;
    // The renderer's own path: SceneAccel and its tile entries.
    const auto enter = [&](const Frustum& frustum) {
        TileEntry entry = accel.entryFor(frustum);
        if (accel.nothingAt(entry)) entry.ref = TileEntry::nothing;
        return entry;
    };
    // The shadow ray of a hit, towards the light, from the renderer's spawn point (surfacePoint's,
    // bit for bit) found from what Embree's side finds too, the hit point and the geometric
    // normal: not the shading normal, material and colour, which Embree's side does not compute.
    const auto shadowRay = [&](const Ray& ray, const Hit& hit, double& distance) {
        const Vec3 origin = meshSpawnOrigin(accel, ray, hit);
        const Vec3 toLight = view.light - origin;
        distance = length(toLight);
        return Ray{origin, toLight / distance};
    };
    const auto one = [&](const Ray& ray, const TileEntry& entry, std::uint64_t& rays, std::uint64_t& hits) {
        // Each thread's, as the renderer keeps one per thread (its queries' state: none for a mesh).
        thread_local TraversalScratch scratch;
        ++rays;
        Hit hit;
        if (!accel.intersect(ray, 0, INFINITY, hit, entry, scratch)) return;
        ++hits;
        double distance;
        const Ray shadow = shadowRay(ray, hit, distance);
        ++rays;
        accel.occluded(shadow, 0, distance, scratch);
    };
    // The lanes as the renderer keeps them (render/cpu_renderer.cpp, Shader::shadePacket): the
    // camera rays given as they are, hits and shadow rays uninitialised until a lane is written
    // (a copy of the rows and cleared arrays were about 7% of this loop's own samples).
    const auto packet = [&](const Ray (&row)[8], int n, const TileEntry& entry, std::uint64_t& rays, std::uint64_t& hits) {
        thread_local TraversalScratch scratch;
        UninitialisedLanes<Hit, 8> hit;
        UninitialisedLanes<Ray, 8> shadow;
        double distance[8];
        rays += static_cast<unsigned>(n);
        const unsigned found = accel.intersect8(row, (1u << n) - 1, 0, INFINITY, hit.items, entry, scratch);
        for (unsigned a = found; a; a &= a - 1) {
            const int i = __builtin_ctz(a);
            shadow.make(i, [&] { return shadowRay(row[i], hit.items[i], distance[i]); });
        }
        hits += static_cast<unsigned>(__builtin_popcount(found));
        rays += static_cast<unsigned>(__builtin_popcount(found));
        accel.occluded8(shadow.items, found, 0, distance, scratch);
    };
    use(view, enter, oneByOne(one), packet);
}

Figures measureRaycast(const std::string& file, int passes) {
    Figures f;
    withRaycast(file, f, [&](const MeshFraming& view, auto&& enter, auto&& trace, auto&& packet) {
        f.mraysPerSecond = medianMrays(passes, view.camera, enter, trace, f.coverage);
        f.packetMrays = medianMrays(passes, view.camera, enter, packet, f.coverage);
    });
    f.peakMiB = peakMiB();
    return f;
}

#ifdef RAYCAST_HAVE_EMBREE
// Embree's device on `threads` threads and its scene of the mesh, committed (built). The
// geometry's positions must end with one padding vertex: Embree reads vertex buffers 16 bytes
// at a time.
std::pair<RTCDevice, RTCScene> buildEmbree(const MeshGeometry& geometry) {
    RTCDevice device = rtcNewDevice(fmt::format("threads={}", threads).c_str());
    RTCScene rtcScene = rtcNewScene(device);
    RTCGeometry mesh = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetSharedGeometryBuffer(mesh, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, geometry.positions.data(), 0,
                               sizeof(Float3), geometry.positions.size() - 1);
    rtcSetSharedGeometryBuffer(mesh, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, geometry.indices.data(), 0,
                               3 * sizeof(std::uint32_t), geometry.triangleCount());
    rtcCommitGeometry(mesh);
    rtcAttachGeometry(rtcScene, mesh);
    rtcReleaseGeometry(mesh);
    rtcCommitScene(rtcScene);
    return {device, rtcScene};
}

template <class Use>
void withEmbree(const std::string& file, Figures& f, Use&& use) {
    MeshGeometry geometry = loadMeshFile(file);
    const MeshFraming view = frame(geometry);
    f.triangles = geometry.triangleCount();
    geometry.positions.push_back({0, 0, 0});
    const auto start = Clock::now();
    const auto [device, rtcScene] = buildEmbree(geometry);
    f.build = seconds(start);
    Aabb b;
    for (const Float3& p : geometry.positions) b.grow(Vec3{p.x, p.y, p.z});
    const double offset = 1e-5 * length(b.extent());  // Embree's float hit points need a scene-sized epsilon
    const auto one = [&](const Ray& ray, const TileEntry&, std::uint64_t& rays, std::uint64_t& hits) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        RTCRayHit rh{};
        rh.ray.org_x = static_cast<float>(ray.origin.x);
        rh.ray.org_y = static_cast<float>(ray.origin.y);
        rh.ray.org_z = static_cast<float>(ray.origin.z);
        rh.ray.dir_x = static_cast<float>(ray.dir.x);
        rh.ray.dir_y = static_cast<float>(ray.dir.y);
        rh.ray.dir_z = static_cast<float>(ray.dir.z);
        rh.ray.tnear = 0;
        rh.ray.tfar = INFINITY;
        rh.ray.mask = ~0u;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        ++rays;
        rtcIntersect1(rtcScene, &context, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return;
        ++hits;
        Vec3 n = normalize(Vec3{rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z});
        if (dot(n, ray.dir) > 0) n = -n;
        const Vec3 origin = ray.at(rh.ray.tfar) + offset * n;
        const Vec3 toLight = view.light - origin;
        const double distance = length(toLight);
        const Vec3 l = toLight / distance;
        RTCRay shadow{};
        shadow.org_x = static_cast<float>(origin.x);
        shadow.org_y = static_cast<float>(origin.y);
        shadow.org_z = static_cast<float>(origin.z);
        shadow.dir_x = static_cast<float>(l.x);
        shadow.dir_y = static_cast<float>(l.y);
        shadow.dir_z = static_cast<float>(l.z);
        shadow.tnear = 0;
        shadow.tfar = static_cast<float>(distance);
        shadow.mask = ~0u;
        ++rays;
        rtcOccluded1(rtcScene, &context, &shadow);
    };
    // The same rays through Embree's packet API, eight neighbouring pixels at once.
    const auto packet = [&](const Ray (&row)[8], int n, const TileEntry&, std::uint64_t& rays, std::uint64_t& hits) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        alignas(32) int valid[8];
        RTCRayHit8 rh{};
        for (int i = 0; i < 8; ++i) {
            valid[i] = i < n ? -1 : 0;
            const Ray& ray = row[std::min(i, n - 1)];
            rh.ray.org_x[i] = static_cast<float>(ray.origin.x);
            rh.ray.org_y[i] = static_cast<float>(ray.origin.y);
            rh.ray.org_z[i] = static_cast<float>(ray.origin.z);
            rh.ray.dir_x[i] = static_cast<float>(ray.dir.x);
            rh.ray.dir_y[i] = static_cast<float>(ray.dir.y);
            rh.ray.dir_z[i] = static_cast<float>(ray.dir.z);
            rh.ray.tnear[i] = 0;
            rh.ray.tfar[i] = INFINITY;
            rh.ray.mask[i] = ~0u;
            rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
        }
        rays += static_cast<unsigned>(n);
        rtcIntersect8(valid, rtcScene, &context, &rh);
        alignas(32) int shadowValid[8];
        RTCRay8 shadow{};
        for (int i = 0; i < 8; ++i) {
            shadowValid[i] = 0;
            if (!valid[i] || rh.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
            shadowValid[i] = -1;
            ++hits;
            ++rays;
            const Ray& ray = row[i];
            Vec3 nrm = normalize(Vec3{rh.hit.Ng_x[i], rh.hit.Ng_y[i], rh.hit.Ng_z[i]});
            if (dot(nrm, ray.dir) > 0) nrm = -nrm;
            const Vec3 origin = ray.at(rh.ray.tfar[i]) + offset * nrm;
            const Vec3 toLight = view.light - origin;
            const double distance = length(toLight);
            const Vec3 l = toLight / distance;
            shadow.org_x[i] = static_cast<float>(origin.x);
            shadow.org_y[i] = static_cast<float>(origin.y);
            shadow.org_z[i] = static_cast<float>(origin.z);
            shadow.dir_x[i] = static_cast<float>(l.x);
            shadow.dir_y[i] = static_cast<float>(l.y);
            shadow.dir_z[i] = static_cast<float>(l.z);
            shadow.tnear[i] = 0;
            shadow.tfar[i] = static_cast<float>(distance);
            shadow.mask[i] = ~0u;
        }
        rtcOccluded8(shadowValid, rtcScene, &context, &shadow);
    };
    use(view, fromRoot, oneByOne(one), packet);
    rtcReleaseScene(rtcScene);
    rtcReleaseDevice(device);
}

Figures measureEmbree(const std::string& file, int passes) {
    Figures f;
    withEmbree(file, f, [&](const MeshFraming& view, auto&& enter, auto&& trace, auto&& packet) {
        f.mraysPerSecond = medianMrays(passes, view.camera, enter, trace, f.coverage);
        f.packetMrays = medianMrays(passes, view.camera, enter, packet, f.coverage);
    });
    f.peakMiB = peakMiB();
    return f;
}

// Both in one process, passes alternating raycast, Embree, raycast, ...: on a shared machine the
// load changes from second to second, and the ratio of back-to-back passes is steadier than
// that of two separate measurements. Raycast runs twice per round: in tiles as the renderer
// does (the figure), and with every ray cast from the root, as Embree's are (for comparison).
// Packets alternate too (raycast's against Embree's), and the ratio of raycast's packets to its
// single rays is taken from the same rounds. Returns the medians over rounds of raycast / Embree
// as {tiles, every ray, packets, raycast packets / raycast single rays}, and the least and
// largest round's packet ratio in `worst` and `best`.
std::tuple<double, double, double, double> interleavedRatio(const std::string& file, int passes, double& worst,
                                                            double& best) {
    Figures fr, fe;
    std::vector<double> ratios, everyRay, packets, packetGain;
    const auto median = [](std::vector<double>& v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
    withRaycast(file, fr, [&](const MeshFraming& viewR, auto&& enterR, auto&& traceR, auto&& packetR) {
        withEmbree(file, fe, [&](const MeshFraming& viewE, auto&& enterE, auto&& traceE, auto&& packetE) {
            for (int pass = 0; pass < passes; ++pass) {
                const double r = medianMrays(1, viewR.camera, enterR, traceR, fr.coverage);
                const double e = medianMrays(1, viewE.camera, enterE, traceE, fe.coverage);
                const double r1 = medianMrays(1, viewR.camera, fromRoot, traceR, fr.coverage);
                const double rp = medianMrays(1, viewR.camera, enterR, packetR, fr.coverage);
                const double ep = medianMrays(1, viewE.camera, enterE, packetE, fe.coverage);
                ratios.push_back(r / e);
                everyRay.push_back(r1 / e);
                packets.push_back(rp / ep);
                packetGain.push_back(rp / r);
            }
        });
    });
    const auto [least, largest] = std::minmax_element(packets.begin(), packets.end());
    worst = *least;
    best = *largest;
    return {median(ratios), median(everyRay), median(packets), median(packetGain)};
}

// Builds alternating raycast, Embree, raycast, ... in one process, for the same reason;
// returns the median of raycast / Embree build seconds over the rounds.
double interleavedBuildRatio(const std::string& file, int rounds) {
    MeshGeometry geometry = loadMeshFile(file);
    MeshGeometry padded = geometry;
    padded.positions.push_back({0, 0, 0});
    std::vector<double> ratios;
    for (int round = 0; round < rounds; ++round) {
        MeshGeometry copy = geometry;  // buildScene takes its geometry; the copy is not timed
        auto start = Clock::now();
        {
            Scene scene;
            std::optional<SceneAccel> accel;
            buildScene(scene, accel, file, std::move(copy));
        }
        const double r = seconds(start);
        start = Clock::now();
        const auto [device, rtcScene] = buildEmbree(padded);
        const double e = seconds(start);
        rtcReleaseScene(rtcScene);
        rtcReleaseDevice(device);
        ratios.push_back(r / e);
    }
    std::sort(ratios.begin(), ratios.end());
    return ratios[ratios.size() / 2];
}
#endif

// Runs `measure` in a child process and reads its figures back through a pipe.
template <class Measure>
Figures inChild(Measure&& measure) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
    const pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        Figures f;
        try {
            f = measure();
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s\n", e.what());
            _exit(1);
        }
        const ssize_t written = write(fds[1], &f, sizeof f);
        _exit(written == sizeof f ? 0 : 1);
    }
    close(fds[1]);
    Figures f;
    const ssize_t got = read(fds[0], &f, sizeof f);
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (got != sizeof f || !WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("measurement failed");
    return f;
}

void print(const char* name, const Figures& f) {
    fmt::print("  {:<8} build {:7.3f} s   {:7.2f} Mrays/s ({:7.2f} in packets)   peak {:7.1f} MiB   coverage {:4.1f}%   "
               "{:7.1f} ns/ray\n", name, f.build, f.mraysPerSecond, f.packetMrays, f.peakMiB, 100 * f.coverage,
               threads * 1e3 / f.mraysPerSecond);
}

}  // namespace
}  // namespace raycast

int main(int argc, char** argv) {
    using namespace raycast;
    const std::filesystem::path folder = argc > 1 ? argv[1] : std::filesystem::temp_directory_path() / "raycast-mesh-bench";
    const int passes = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
    std::filesystem::create_directories(folder);
    const std::string small = (folder / "knot-70k.ply").string(), large = (folder / "knot-64x.ply").string();
    if (!std::filesystem::exists(small) || !std::filesystem::exists(large)) {
        inChild([&] {  // in a child too: the parent stays small and free of threads for the forks below
            writeBenchMeshes(small, large);
            return Figures{};
        });
    }
    if (argc > 3) {
        const std::string only = argv[3];
        const std::string& file = argc > 4 && std::string(argv[4]) == "large" ? large : small;
        const bool packets = only.ends_with("-packets");
        Figures f;
        double mrays = 0;
        const auto run = [&](const MeshFraming& view, auto&& enter, auto&& trace, auto&& packet) {
            mrays = packets ? medianMrays(passes, view.camera, enter, packet, f.coverage)
                            : medianMrays(passes, view.camera, enter, trace, f.coverage);
        };
        if (only == "raycast-packets" || only == "raycast-single") {
            withRaycast(file, f, run);
#ifdef RAYCAST_HAVE_EMBREE
        } else if (only == "embree-packets" || only == "embree-single") {
            withEmbree(file, f, run);
#endif
        } else {
            fmt::print(stderr, "unknown path '{}': raycast-packets, raycast-single, embree-packets or embree-single\n", only);
            return 1;
        }
        fmt::print("{}: {}, {:.2f} Mrays/s (median of {} passes)\n", file, only, mrays, passes);
        return 0;
    }
    fmt::print("{}x{}, {} threads, primary + shadow rays, median of {} passes\n", width, height, threads, passes);
    Figures ours[2];
    int k = 0;
    for (const std::string& file : {small, large}) {
        ours[k] = inChild([&] { return measureRaycast(file, passes); });
        fmt::print("{} ({} triangles)\n", file, ours[k].triangles);
        print("raycast", ours[k]);
#ifdef RAYCAST_HAVE_EMBREE
        const Figures embree = inChild([&] { return measureEmbree(file, passes); });
        print("embree", embree);
        fmt::print("  raycast / embree: speed {:.2f}x, build time {:.2f}x, peak memory {:.2f}x\n",
                   ours[k].mraysPerSecond / embree.mraysPerSecond, ours[k].build / embree.build, ours[k].peakMiB / embree.peakMiB);
        const Figures ratio = inChild([&] {
            Figures r;
            std::tie(r.mraysPerSecond, r.everyRay, r.packetMrays, r.packetGain) = interleavedRatio(file, passes, r.packetWorst, r.packetBest);
            return r;
        });
        fmt::print("  raycast / embree, passes alternating in one process: speed {:.2f}x (median of {}; every ray from the root: {:.2f}x)\n",
                   ratio.mraysPerSecond, passes, ratio.everyRay);
        fmt::print("  packets, alternating in one process: raycast / embree (rtcIntersect8) {:.2f}x (rounds {:.2f}x to "
                   "{:.2f}x); raycast packets / single rays {:.2f}x\n",
                   ratio.packetMrays, ratio.packetWorst, ratio.packetBest, ratio.packetGain);
        const Figures build = inChild([&] {
            Figures r;
            r.build = interleavedBuildRatio(file, passes);
            return r;
        });
        fmt::print("  raycast / embree, builds alternating in one process: build time {:.2f}x (median of {})\n", build.build, passes);
#endif
        ++k;
    }
    fmt::print("time per ray, large / small mesh: {:.2f}x\n", ours[0].mraysPerSecond / ours[1].mraysPerSecond);
    return 0;
}
