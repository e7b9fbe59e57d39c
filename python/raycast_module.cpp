// The Python module `raycast` (docs/python.md): a thin layer over the library's public API
// (raycast.h): load a scene, render it, hand the floats to NumPy. No logic of its own beyond
// running the work off the interpreter's lock and turning Ctrl-C into the renderer's cancel flag.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "raycast.h"
#include "render/cpu_renderer.h"
#include "scene/limits.h"

namespace py = pybind11;

namespace raycast {
namespace {

struct Overrides {
    std::optional<int> width, height, spp;
    int threads = 0;
    std::optional<std::uint64_t> maxMemory;  // bytes, as --max-memory; default: what the machine has available
};

// The bound of --max-memory, or the machine's.
MemoryBudget budgetOf(const Overrides& o) {
    if (o.maxMemory && *o.maxMemory == 0) throw Error("max_memory must be positive, found 0");
    return o.maxMemory ? MemoryBudget(*o.maxMemory, true) : MemoryBudget::ofMachine();
}

// The steps `raycast render` takes for a float output: the size and samples overridden, the
// limits and the film's memory checked, the acceleration structure built, one render.
Image renderScene(Scene scene, MemoryBudget& memory, const Overrides& o, const std::atomic<bool>& cancel) {
    if (o.width) scene.image.width = *o.width;
    if (o.height) scene.image.height = *o.height;
    if (o.spp) scene.image.samples = *o.spp;
    struct Bound {
        std::optional<int> value;
        const char* name;
        int least, most;  // as the command line's --width, --height, --spp, --threads
    };
    for (const Bound& b : {Bound{o.width, "width", 1, maxImageSide}, Bound{o.height, "height", 1, maxImageSide},
                           Bound{o.spp, "spp", 1, maxSamples}, Bound{o.threads, "threads", 0, 1024}})
        if (b.value && (*b.value < b.least || *b.value > b.most))
            throw Error(fmt::format("{} must be between {} and {}, found {}", b.name, b.least, b.most, *b.value));
    if (std::string problem = imageSizeProblem(scene.image); !problem.empty()) throw Error(problem);
    reservePicture(memory, scene.image, floatsPixelCost);
    const SceneAccel accel(scene);
    TbbTileScheduler scheduler;
    const CpuRenderer backend(accel, scheduler);
    RenderOptions options;
    options.threads = o.threads;
    options.cancel = &cancel;
    return render(backend, sceneView(scene), options);
}

// Runs `work` on a thread of its own while this one waits without the GIL, waking every 50 ms
// to let Python look at its signals: a KeyboardInterrupt (Ctrl-C) raises the renderer's cancel
// flag, and once the work has stopped at its next tile the exception propagates. Other Python
// threads run meanwhile. Called from a thread other than the main one, Python reports no
// signals here (they go to the main thread), and the work runs to its end.
Image runWithoutGil(const std::function<Image(const std::atomic<bool>&)>& work) {
    std::atomic<bool> cancel{false};
    std::mutex mutex;
    std::condition_variable finished;
    bool done = false;
    Image result;
    std::exception_ptr failure;
    std::thread worker([&] {
        try {
            result = work(cancel);
        } catch (...) {
            failure = std::current_exception();
        }
        std::lock_guard lock(mutex);
        done = true;
        finished.notify_one();
    });
    bool interrupted = false;
    {
        py::gil_scoped_release release;
        std::unique_lock lock(mutex);
        while (!finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) {
            if (interrupted) continue;
            lock.unlock();
            {
                py::gil_scoped_acquire acquire;
                if (PyErr_CheckSignals() != 0) interrupted = true;  // the KeyboardInterrupt is now set
            }
            if (interrupted) cancel.store(true);
            lock.lock();
        }
    }
    worker.join();
    if (interrupted) throw py::error_already_set();
    if (failure) std::rethrow_exception(failure);
    return result;
}

// (height, width, 3) float32, owning the image's buffer.
py::array_t<float> toArray(Image&& image) {
    auto* owned = new Image(std::move(image));
    py::capsule release(owned, [](void* p) { delete static_cast<Image*>(p); });
    const py::ssize_t h = owned->height, w = owned->width;
    return py::array_t<float>({h, w, py::ssize_t{3}}, {w * 3 * py::ssize_t{sizeof(float)}, 3 * py::ssize_t{sizeof(float)},
                                                        py::ssize_t{sizeof(float)}},
                              owned->rgb.data(), release);
}

py::array_t<float> renderFile(const std::string& path, std::optional<int> width, std::optional<int> height,
                              std::optional<int> spp, int threads, std::optional<std::uint64_t> maxMemory) {
    const Overrides o{width, height, spp, threads, maxMemory};
    return toArray(runWithoutGil([&](const std::atomic<bool>& cancel) {
        MemoryBudget memory = budgetOf(o);
        return renderScene(loadSceneFile(path, memory), memory, o, cancel);
    }));
}

py::array_t<float> renderText(const std::string& text, std::optional<int> width, std::optional<int> height,
                              std::optional<int> spp, int threads, std::optional<std::uint64_t> maxMemory,
                              const std::string& name, const std::string& baseDir) {
    const Overrides o{width, height, spp, threads, maxMemory};
    return toArray(runWithoutGil([&](const std::atomic<bool>& cancel) {
        MemoryBudget memory = budgetOf(o);
        return renderScene(loadSceneText(text, name, baseDir, memory), memory, o, cancel);
    }));
}

void writeArray(const py::array_t<float, py::array::c_style | py::array::forcecast>& pixels, const std::string& path,
                const std::string& encoding) {
    if (pixels.ndim() != 3 || pixels.shape(2) != 3)
        throw Error(fmt::format("cannot write '{}': expected an array of shape (height, width, 3)", path));
    if (encoding != "srgb" && encoding != "linear")
        throw Error(fmt::format("cannot write '{}': encoding must be 'srgb' or 'linear', found '{}'", path, encoding));
    Image image(static_cast<int>(pixels.shape(1)), static_cast<int>(pixels.shape(0)));
    std::copy(pixels.data(), pixels.data() + image.rgb.size(), image.rgb.begin());
    py::gil_scoped_release release;
    writeImage(image, path, encoding == "srgb" ? Encoding::Srgb : Encoding::Linear);
}

}  // namespace
}  // namespace raycast

PYBIND11_MODULE(raycast, m) {
    using namespace pybind11::literals;
    m.doc() = "raycast: render scene files of the course notes' block format to NumPy arrays (docs/python.md).";
    m.attr("__version__") = RAYCAST_VERSION;
    // Every failure of the library, its what() "file:line:column: error: ..." as the message.
    py::register_exception<raycast::Error>(m, "Error", PyExc_RuntimeError);
    m.def("render", &raycast::renderFile, "path"_a, py::kw_only(), "width"_a = py::none(), "height"_a = py::none(),
          "spp"_a = py::none(), "threads"_a = 0, "max_memory"_a = py::none(),
          "Renders the scene file at `path`; returns linear RGB floats, shape (height, width, 3). width, height and "
          "spp override the scene's Image block; threads=0 uses every core; max_memory (bytes) bounds what the scene "
          "and the picture may take, by default the memory the machine has available. Raises raycast.Error "
          "(file:line:column) for a bad scene or one that would not fit; Ctrl-C stops the render and raises "
          "KeyboardInterrupt.");
    m.def("render_text", &raycast::renderText, "text"_a, py::kw_only(), "width"_a = py::none(), "height"_a = py::none(),
          "spp"_a = py::none(), "threads"_a = 0, "max_memory"_a = py::none(), "name"_a = "<text>", "base_dir"_a = ".",
          "Renders scene text; `name` stands for the file in messages and `base_dir` resolves the File keys of "
          "Mesh and Blob blocks. Otherwise as render().");
    m.def("write_image", &raycast::writeArray, "pixels"_a, "path"_a, py::kw_only(), "encoding"_a = "srgb",
          "Writes an array of shape (height, width, 3) of linear floats as the raycast command would: .png, .tga, "
          ".ppm (8-bit, sRGB-encoded unless encoding='linear'), .pfm or .exr, through a temporary file renamed into "
          "place.");
}
