// The scene parser and builder on arbitrary text, then, for a valid scene, a tiny render: any
// crash, sanitizer report, exception other than raycast::Error, or NaN pixel is a finding.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "accel/scene_accel.h"
#include "core/error.h"
#include "render/renderer.h"
#include "scene/load_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace raycast;
    const std::string text(reinterpret_cast<const char*>(data), size);
    Scene scene;
    try {
        // File keys resolve in a folder that does not exist: the loaders have their own targets.
        scene = loadSceneText(text, "fuzz.scene", "/nonexistent-raycast-fuzz");
    } catch (const Error&) {
        return 0;
    }
    // Small enough to stay fast whatever the file asks for.
    scene.image.width = 6;
    scene.image.height = 4;
    scene.image.samples = std::min(scene.image.samples, 2);
    scene.image.maxDepth = std::min(scene.image.maxDepth, 3);
    const SceneAccel accel(scene);
    RenderOptions options;
    options.threads = 1;
    const Image image = render(accel, options);
    for (float v : image.rgb)
        if (std::isnan(v)) std::abort();  // a NaN pixel: numerical robustness (docs/reliability.md)
    return 0;
}
