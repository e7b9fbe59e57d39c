#include "app/render_command.h"
#include "app/frame_pattern.h"
#include "app/frame_work.h"
#include "app/interrupt.h"
#include "app/job.h"
#include "app/poster.h"
#include "app/threads_option.h"

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "app/gpu_render.h"
#include "raycast.h"
#include "image/write_image.h"
#include "render/frame_scene.h"
#include "render/tbb_tile_scheduler.h"
#include "scene/animation.h"
#include "scene/limits.h"
#include "scene/memory_budget.h"

namespace raycast {
namespace {

using Clock = std::chrono::steady_clock;
double millisecondsSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// getrusage's ru_maxrss, which Linux gives in KiB.
double peakResidentMiB() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024;
}

Aov parseAov(const std::string& name) {
    if (name == "normal") return Aov::Normal;
    if (name == "depth") return Aov::Depth;
    if (name == "id") return Aov::Id;
    return Aov::Colour;
}

// The output may never overwrite the scene it was rendered from.
void checkNotScene(const std::string& output, const std::string& scene) {
    std::error_code ec;
    if (std::filesystem::equivalent(output, scene, ec))
        throw Error(fmt::format("output '{}' is the scene file itself; choose another name with -o", output));
}

// Nor any file the scene read (a mesh, a molecule): checked once they are known, before rendering.
void checkNotInput(const std::string& output, const Scene& scene) {
    std::error_code ec;
    for (const std::string& input : scene.inputs)
        if (std::filesystem::equivalent(output, input, ec))
            throw Error(fmt::format("output '{}' is '{}', a file the scene reads; choose another name with -o", output,
                                    input));
}

int reportInterrupted(const std::string& out, const Job& job) {
    if (job.assembles()) fmt::print(stderr, "raycast: interrupted, '{}' left unchanged\n", out);
    return 128 + interruptSignal.load();
}

std::string defaultOutput(const std::string& scene) {
    return std::filesystem::path(scene).filename().replace_extension(".png").string();
}

}  // namespace

CLI::App* RenderCommand::addTo(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand("render", "Render a scene file to a picture");
    cmd->add_option("scene", scene, "Scene file (the block format of docs/scene-format.md)")->required();
    cmd->add_option("-o,--output", output,
                    "Picture to write: .png, .jpg, .tga, .ppm, .pfm or .exr (default: the scene's name with .png, here)");
    cmd->add_option("-W,--width", width, "Image width in pixels (overrides Image.Width)")
        ->check(CLI::Range(1, maxImageSide));
    cmd->add_option("-H,--height", height, "Image height in pixels (overrides Image.Height)")
        ->check(CLI::Range(1, maxImageSide));
    cmd->add_option("--max-memory", maxMemory,
                    "Memory the scene and the picture may take, e.g. 2G or 512M (default: what the machine has "
                    "available); larger scenes and pictures are refused before they are read or rendered")
        ->transform(CLI::AsSizeValue(false))
        ->check(CLI::PositiveNumber);
    cmd->add_option("-s,--spp", samples, "Samples per pixel for antialiasing (overrides Image.Samples)")
        ->check(CLI::Range(1, maxSamples));
    addThreadsOption(*cmd, threads);
    cmd->add_flag("--no-packets", noPackets,
                  "Trace every ray alone instead of a tile's primary and shadow rays 8 at a time (the same "
                  "picture; to compare speeds)");
    cmd->add_option("--encoding", encoding, "How 8-bit outputs store colour: srgb (default) or linear")
        ->check(CLI::IsMember({"srgb", "linear"}));
    cmd->add_option("--quality", quality, "JPEG quality, 1 to 100 (default 92)")->check(CLI::Range(1, 100));
    cmd->add_option("--aov", aov,
                    "Write a debugging channel instead of colour: normal, depth (use .pfm or .exr) or id; or "
                    "all: colour, Z, N and id layers in one OpenEXR file")
        ->check(CLI::IsMember({"colour", "normal", "depth", "id", "all"}));
    cmd->add_option("--device", device,
                    "Where to render: cpu (default, the bit-reproducible reference), gpu (OpenGL 4.5 compute "
                    "shaders) or auto (a hardware GPU when there is one, else the CPU)")
        ->check(CLI::IsMember({"cpu", "gpu", "auto"}));
    cmd->add_option("--frames", frames, "Render frames A to B-1 of the animation only (A:B)")
        ->check(CLI::Validator(
            [](const std::string& value) {
                const std::size_t colon = value.find(':');
                const auto digits = [](const std::string& part) {
                    return !part.empty() && part.size() <= 7 && part.find_first_not_of("0123456789") == std::string::npos;
                };
                if (colon == std::string::npos || !digits(value.substr(0, colon)) || !digits(value.substr(colon + 1)))
                    return std::string("--frames takes A:B, two frame numbers (frames A to B-1)");
                return std::string();
            },
            "A:B"));
    cmd->add_flag("--resume", resume, "Skip the frames whose pictures are on disk already (after an interrupted render)");
    cmd->add_flag("--stats", stats, "Print load, build and render times, rays cast and Mrays/s (GPU: its renderer and GPU time)");
    cmd->add_flag("-q,--quiet", quiet, "No progress bar");
    cmd->footer(R"(Examples:
  raycast render scenes/notes-example.scene                     writes notes-example.png here
  raycast render scene.scene -o big.png -W 1920 -H 1080 -s 16   16 samples per pixel
  raycast render scene.scene -o linear.png --encoding linear    no sRGB curve (POV-Ray's File_Gamma=1.0)
  raycast render scene.scene -o normals.png --aov normal        normals as colours; also depth, id
  raycast render scene.scene -o hdr.pfm --stats                 float picture; timings and Mrays/s
  raycast render scene.scene -o share.jpg --quality 85          JPEG to share (default quality 92)
  raycast render scene.scene -o shot.exr --aov all              colour, depth Z, normals N, object id
  raycast render scene.scene --device gpu --stats               on the GPU (docs/gpu.md); GPU time
  raycast render turntable.scene -o frames/shot-%04d.png        an animation: one picture per frame
  raycast render turntable.scene -o f/%04d.png --frames 0:10    its first ten frames; --resume skips done ones
  mpirun -np 4 raycast render scene.scene -o out.png            tiles (or frames) dealt over 4 processes

Every picture is written to a temporary file and renamed into place, so an interrupted render
(Ctrl-C) leaves no half-written picture. Animations: docs/animation.md; MPI: docs/cluster.md. Scene files: docs/scene-format.md.)");
    return cmd;
}

namespace {

// The frames to render and where each goes: one picture, or the frames of --frames A:B of an
// animation through the output pattern, less those on disk already with --resume.
struct FramePlan {
    std::optional<FramePattern> pattern;
    std::string single;      // the picture's name without a pattern
    std::vector<int> todo;   // frames to render, in order
    int range = 0;           // frames in the range asked for

    std::string path(int frame) const { return pattern ? pattern->path(frame) : single; }
};

FramePlan planFrames(const RenderCommand& command, const std::string& out, const Scene& scene, const Job& job) {
    FramePlan plan;
    plan.pattern = FramePattern::parse(out);
    plan.single = out;
    const int frames = scene.animation.frames;
    if (frames > 1 && !plan.pattern)
        throw Error(fmt::format("the scene has {} frames: give -o a pattern with one integer for the frame number, "
                                "e.g. -o frames/shot-%04d.png",
                                frames));
    int first = 0, end = frames;
    if (!command.frames.empty()) {
        const std::size_t colon = command.frames.find(':');
        first = std::stoi(command.frames.substr(0, colon));
        end = std::stoi(command.frames.substr(colon + 1));
        if (!(first < end && end <= frames))
            throw Error(fmt::format("--frames {}: the scene has frames 0 to {}; give A:B with 0 <= A < B <= {}",
                                    command.frames, frames - 1, frames));
    }
    plan.range = end - first;
    for (int frame = first; frame < end; ++frame) {
        if (job.assembles()) {
            const std::string path = plan.path(frame);
            checkNotScene(path, command.scene);
            checkNotInput(path, scene);
            // Every picture is renamed into place complete, so one that exists is done.
            std::error_code ec;
            if (command.resume && std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) > 0)
                continue;
        }
        plan.todo.push_back(frame);
    }
    // Only --resume looks at the disk, and only rank 0 does: the other ranks follow its view.
    // Without it every rank has the same list already, and needs no message (so no wait for MPI
    // to start: the render begins while it still does).
    if (command.resume) job.agree(plan.todo);
    return plan;
}

}  // namespace

int RenderCommand::run(Job& job) const {
    const auto start = Clock::now();
    const std::string out = output.empty() ? defaultOutput(scene) : output;
    const std::optional<FramePattern> pattern = FramePattern::parse(out);
    const std::string first = pattern ? pattern->path(0) : out;
    checkWritable(first);  // before any work: a bad destination is reported at once
    const bool allLayers = aov == "all";
    if (allLayers && formatForPath(first) != ImageFormat::Exr)
        throw Error(fmt::format("--aov all writes one multi-layer OpenEXR file; '{}' is not .exr", out));
    checkNotScene(out, scene);
    installInterruptHandlers();

    MemoryBudget memory = maxMemory ? MemoryBudget(*maxMemory, true) : MemoryBudget::ofMachine();
    Scene s = loadSceneFile(scene, memory, threads);  // --threads bounds the scene's reading too
    checkNotInput(out, s);
    if (width) s.image.width = *width;
    if (height) s.image.height = *height;
    if (samples) s.image.samples = *samples;
    if (std::string problem = imageSizeProblem(s.image); !problem.empty()) throw Error(problem);
    // A frame is held whole: 8-bit codes, a float film (PFM, EXR) or all four AOV layers; but a
    // still PNG or EXR larger than a band, on the CPU and one process, is a poster (app/poster.h),
    // of which memory holds a band.
    const ImageFormat pictureFormat = formatForPath(first);
    const PictureKind kind = allLayers                     ? PictureKind::Layers
                             : storesFloats(pictureFormat) ? PictureKind::Floats  // PFM and EXR need the floats
                                                           : PictureKind::Codes;
    const bool posterKind = writesInBands(pictureFormat) && s.animation.frames == 1 && job.ranks() == 1 && device == "cpu";
    const PixelCost& cost = pixelCostOf(kind);
    const int bandRows = posterKind ? posterBandRows(s.image, cost, memory.bound() - memory.estimate()) : 0;
    reservePicture(memory, s.image, cost, bandRows);
    const FramePlan plan = planFrames(*this, out, s, job);
    const double loadMs = millisecondsSince(start);

    RenderOptions options;
    options.threads = threads;
    options.aov = parseAov(aov);
    options.packets = !noPackets;
    const bool progress = !quiet && job.assembles() && isatty(STDERR_FILENO);
    const bool animated = plan.range > 1;
    options.progress = progress && !animated;  // an animation's bar counts frames instead
    options.cancel = &interrupted;
    const bool linear = encoding == "linear" || options.aov != Aov::Colour;
    const FrameWork::Output output{kind, linear ? Encoding::Linear : Encoding::Srgb, WriteOptions{quality},
                                   [&](int frame) { return plan.path(frame); }};
    // Frames dealt to the ranks when each gets one; else the frames in turn, each frame's tiles
    // over the job's scheduler.
    const bool dealFrames = job.ranks() > 1 && plan.todo.size() >= static_cast<std::size_t>(job.ranks());
    TbbTileScheduler local;
    TileScheduler& scheduler = dealFrames ? static_cast<TileScheduler&>(local) : job.tiles();
    const auto buildStart = Clock::now();
    FrameScene frameScene(
        s, [&](const SceneAccel& accel) { return chooseBackend(device, accel, scheduler); },
        plan.todo.empty() ? 0 : plan.todo.front());
    const double buildMs = millisecondsSince(buildStart);
    const auto renderStart = Clock::now();
    Progress frameBar(plan.todo.size(), progress && animated);
    FrameWork work(frameScene, renderedView(s, options.aov), options, output, frameBar);
    const bool poster = bandRows > 0 && !plan.todo.empty();
    RenderStats posterStats;
    try {
        if (poster) {
            View view = renderedView(s, options.aov);
            view.camera = cameraAtFrame(s, plan.todo.front());
            // --device cpu: the backend is the CPU renderer.
            posterStats = renderPoster(static_cast<const CpuRenderer&>(frameScene.backendFor(plan.todo.front())), view,
                                       kind, output.encoding, options, bandRows, plan.path(plan.todo.front()));
        } else if (dealFrames) {
            job.deal(plan.todo, work, &interrupted);
        } else {
            for (const int frame : plan.todo) {
                // Rendered and written here, the picture never copied (a fresh copy of a 1080p
                // picture costs its page faults: docs/speed.md, "First touches").
                const FrameWork::Picture picture = work.render(frame);
                // A signal after the last tile still keeps the destination as it was. One during
                // the write lets it finish: the write replaces the destination atomically.
                if (interrupted.load()) break;
                if (job.assembles()) work.write(frame, picture);
            }
        }
    } catch (const Interrupted&) {
    }
    const int written = poster ? 1 : work.written();
    const RenderStats renderStats = poster ? posterStats : work.totals();
    if (interrupted.load()) {
        if (!animated) return reportInterrupted(out, job);
        if (job.assembles())
            fmt::print(stderr, "raycast: interrupted after {} of {} frames; --resume renders the rest\n", written,
                       plan.todo.size());
        return 128 + interruptSignal.load();
    }
    if (!job.assembles()) return 0;  // rank 0 holds the pictures
    const double renderMs = millisecondsSince(renderStart);

    if (stats) {
        // One line per phase before the first ray: reading the scene and the files it names, the
        // meshes' triangle BVHs, then the scene's BVH (with the blobs' term BVHs).
        const SceneAccel& accel = frameScene.accel();
        const auto& meshes = accel.inner().meshes;
        const double meshMs = meshes.buildSeconds() * 1e3;
        fmt::print("parse   {:9.2f} ms  {} and the mesh and molecule files it names ({} objects, {} lights)\n", loadMs, scene,
                   s.objects.size(), s.lights.size());
        fmt::print("mesh    {:9.2f} ms  build of the triangle BVHs: {} triangles in {} files, {:.1f} MiB\n", meshMs,
                   meshes.triangleCount(), s.meshData.size(), meshes.memoryBytes() / 1048576.0);
        fmt::print("scene   {:9.2f} ms  build of the scene's BVH ({} nodes) and the blobs' term BVHs\n", buildMs - meshMs,
                   accel.wideBvh().nodeCount());
        if (frameScene.rebuilds() > 0)
            fmt::print("models  {:9.2f} ms  per frame: a trajectory's model put in place, its blob's term BVH and the "
                       "scene's BVH built again ({} times on rank 0)\n",
                       frameScene.rebuildSeconds() * 1e3 / frameScene.rebuilds(), frameScene.rebuilds());
        for (const std::string& line : frameScene.chosen().report()) fmt::print("{}\n", line);
        if (job.ranks() > 1)
            fmt::print("ranks   {:12}  MPI processes, {} dealt\n", job.ranks(), dealFrames ? "frames" : "tiles");
        if (animated)
            fmt::print("frames  {:12}  rendered and written of {} asked for ({} on disk already)\n", written,
                       plan.range, plan.range - static_cast<int>(plan.todo.size()));
        fmt::print("render  {:9.2f} ms  {}x{}, {} spp{}\n", animated ? renderMs : renderStats.seconds * 1e3,
                   s.image.width, s.image.height, options.aov == Aov::Colour ? s.image.samples : 1,
                   animated ? ", frames rendered and written" : "");
        if (!animated) fmt::print("write   {:9.2f} ms  {}\n", renderMs - renderStats.seconds * 1e3, out);
        if (poster)
            fmt::print("bands   {:12}  of {} rows: a poster, rendered and written band by band\n",
                       (s.image.height + bandRows - 1) / bandRows, bandRows);
        // The rays line counts every ray the picture asks for, as POV-Ray and a user count them:
        // every primary sample, however it is answered, and every shadow and secondary ray; the
        // primary rays of tiles that meet nothing are answered by the tile's frustum test without
        // being cast (docs/speed.md, "The rays line of --stats"). The cast and the skipped counts
        // follow it, so that neither figure hides the other.
        const double raySeconds = animated ? renderMs * 1e-3 : renderStats.seconds;
        const auto perSecond = [&](std::uint64_t rays) { return raySeconds > 0 ? rays / raySeconds * 1e-6 : 0.0; };
        const std::uint64_t answered = renderStats.rays + renderStats.background;
        fmt::print("rays    {:12}  {:.2f} Mrays/s: every primary sample and every shadow and secondary ray "
                   "(cast + skipped)\n",
                   answered, perSecond(answered));
        fmt::print("cast    {:12}  {:.2f} Mrays/s: the rays traced\n", renderStats.rays, perSecond(renderStats.rays));
        fmt::print("skipped {:12}  primary rays not cast: their tiles meet nothing, the pixels are background\n",
                   renderStats.background);
        fmt::print("total   {:9.2f} ms\n", millisecondsSince(start));
        fmt::print("peak    {:9.1f} MiB memory: the largest resident set of the process so far\n", peakResidentMiB());
    }
    return 0;
}

}  // namespace raycast
