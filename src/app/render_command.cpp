#include "app/render_command.h"
#include "app/threads_option.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "raycast.h"
#include "render/bands.h"
#include "render/cpu_renderer.h"
#include "render/render_aov_layers.h"
#include "scene/limits.h"
#include "scene/memory_budget.h"

namespace raycast {
namespace {

using Clock = std::chrono::steady_clock;
double millisecondsSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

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

// SIGINT and SIGTERM only raise a flag (all a signal handler may safely do): the renderer stops at
// its next tile, nothing is written, and run() reports it and returns 128 + the signal's number.
std::atomic<bool> interrupted{false};
std::atomic<int>  interruptSignal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

extern "C" void onInterrupt(int signal) {
    interruptSignal.store(signal);
    interrupted.store(true);
}

void installInterruptHandlers() {
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

int reportInterrupted(const std::string& out) {
    fmt::print(stderr, "raycast: interrupted, '{}' left unchanged\n", out);
    return 128 + interruptSignal.load();
}

// A PNG is rendered and written in bands of about this many bytes of codes (one band for any
// picture up to about 4800 x 4800), so a poster needs memory for a band, not for the picture.
constexpr std::uint64_t posterBandBytes = 64ull << 20;

// The memory of one pixel of every AOV layer: colour and normal in floats, depth, the object id.
struct AovPixelBytes {
    float colour[3], normal[3], depth;
    std::uint32_t id;
};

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
    cmd->add_option("--encoding", encoding, "How 8-bit outputs store colour: srgb (default) or linear")
        ->check(CLI::IsMember({"srgb", "linear"}));
    cmd->add_option("--quality", quality, "JPEG quality, 1 to 100 (default 92)")->check(CLI::Range(1, 100));
    cmd->add_option("--aov", aov,
                    "Write a debugging channel instead of colour: normal, depth (use .pfm or .exr) or id; or "
                    "all: colour, Z, N and id layers in one OpenEXR file")
        ->check(CLI::IsMember({"colour", "normal", "depth", "id", "all"}));
    cmd->add_flag("--stats", stats, "Print load, build and render times, rays cast and Mrays/s");
    cmd->add_flag("-q,--quiet", quiet, "No progress bar");
    cmd->footer(R"(Examples:
  raycast render scenes/notes-example.scene                     writes notes-example.png here
  raycast render scene.scene -o big.png -W 1920 -H 1080 -s 16   16 samples per pixel
  raycast render scene.scene -o linear.png --encoding linear    no sRGB curve (POV-Ray's File_Gamma=1.0)
  raycast render scene.scene -o normals.png --aov normal        normals as colours; also depth, id
  raycast render scene.scene -o hdr.pfm --stats                 float picture; timings and Mrays/s
  raycast render scene.scene -o share.jpg --quality 85          JPEG to share (default quality 92)
  raycast render scene.scene -o shot.exr --aov all              colour, depth Z, normals N, object id

The output is written to a temporary file and renamed into place, so an interrupted render
(Ctrl-C) leaves no half-written picture. Scene files: docs/scene-format.md.)");
    return cmd;
}

int RenderCommand::run() const {
    const auto start = Clock::now();
    const std::string out = output.empty() ? defaultOutput(scene) : output;
    checkWritable(out);  // before any work: a bad destination is reported at once
    const bool allLayers = aov == "all";
    if (allLayers && formatForPath(out) != ImageFormat::Exr)
        throw Error(fmt::format("--aov all writes one multi-layer OpenEXR file; '{}' is not .exr", out));
    checkNotScene(out, scene);
    installInterruptHandlers();

    MemoryBudget memory = maxMemory ? MemoryBudget(*maxMemory, true) : MemoryBudget::ofMachine();
    Scene s = loadSceneFile(scene, memory);
    checkNotInput(out, s);
    if (width) s.image.width = *width;
    if (height) s.image.height = *height;
    if (samples) s.image.samples = *samples;
    if (std::string problem = imageSizeProblem(s.image); !problem.empty()) throw Error(problem);
    // 8-bit formats get the picture straight in 8-bit codes, PNG band by band; PFM and EXR need the floats.
    const ImageFormat format = formatForPath(out);
    const bool floats = storesFloats(format);
    const int bandRows = writesInBands(format) ? bandRowsFor(s.image.width, posterBandBytes) : 0;
    reservePicture(memory, s.image, allLayers ? sizeof(AovPixelBytes) : floats ? 3 * sizeof(float) : 3, bandRows);
    const double loadMs = millisecondsSince(start);

    const auto buildStart = Clock::now();
    const SceneAccel accel(s);
    const double buildMs = millisecondsSince(buildStart);

    RenderOptions options;
    options.threads = threads;
    options.aov = parseAov(aov);
    options.progress = !quiet && isatty(STDERR_FILENO);
    options.cancel = &interrupted;
    RenderStats renderStats;
    const bool linear = encoding == "linear" || options.aov != Aov::Colour;
    const Encoding codes = linear ? Encoding::Linear : Encoding::Srgb;
    Image image;
    Image8 image8;
    AovLayers layers;
    std::optional<ImageStream> stream;  // a PNG, written as its bands are rendered
    double writeMs = 0;
    TbbTileScheduler scheduler;
    const CpuRenderer backend(accel, scheduler);
    const View view = renderedView(s, options.aov);
    const WriteOptions writeOptions{quality};
    try {
        if (allLayers) {
            layers = renderAovLayers(backend, view, options, &renderStats);
        } else if (floats) {
            image = render(backend, view, options, &renderStats);
        } else if (bandRows > 0) {
            stream.emplace(out, view.width, view.height, codes);
            renderInBands(backend, view, codes, options, bandRows, [&](const Image8& band) {
                const auto writeStart = Clock::now();
                stream->write(band);
                writeMs += millisecondsSince(writeStart);
            }, &renderStats);
        } else {
            image8 = backend.renderEncoded(view, codes, options, &renderStats);
        }
    } catch (const Interrupted&) {
        return reportInterrupted(out);  // an unfinished stream removes its temporary file
    }
    // A signal after the last tile still keeps the destination as it was. One during the write
    // below lets it finish: the write replaces the destination atomically with a complete picture.
    if (interrupted.load()) return reportInterrupted(out);

    const auto writeStart = Clock::now();
    if (allLayers)
        writeImage(layers, out);
    else if (floats)
        writeImage(image, out, codes, writeOptions);
    else if (stream)
        stream->finish();
    else
        writeImage(image8, out, writeOptions);
    writeMs += millisecondsSince(writeStart);

    if (stats) {
        fmt::print("scene   {:9.2f} ms  {} ({} objects, {} lights)\n", loadMs, scene, s.objects.size(), s.lights.size());
        fmt::print("build   {:9.2f} ms  BVHs: the scene's ({} nodes) and those of its meshes and blobs\n", buildMs,
                   accel.bvh().nodes().size());
        fmt::print("render  {:9.2f} ms  {}x{}, {} spp\n", renderStats.seconds * 1e3, s.image.width, s.image.height,
                   options.aov == Aov::Colour ? s.image.samples : 1);
        fmt::print("write   {:9.2f} ms  {}\n", writeMs, out);
        fmt::print("rays    {:12}  {:.2f} Mrays/s\n", renderStats.rays,
                   renderStats.seconds > 0 ? renderStats.rays / renderStats.seconds * 1e-6 : 0.0);
        if (renderStats.background > 0)
            fmt::print("skipped {:12}  primary rays not cast: their tiles meet nothing, the pixels are background\n",
                       renderStats.background);
        fmt::print("total   {:9.2f} ms\n", millisecondsSince(start));
    }
    return 0;
}

}  // namespace raycast
