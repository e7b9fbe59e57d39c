// Pieces of the GPU's kernels checked one at a time against the CPU, and how a shader that does
// not compile is reported.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "gpu/gl_debug.h"
#include "gpu/gl_objects.h"
#include "gpu/shader_sources.h"
#include "gpu_compare.h"
#include "render/sampler.h"

namespace raycast {
namespace {

std::string testKernel(const std::string& name) {
    std::ifstream in(std::string(RAYCAST_SOURCE_DIR) + "/tests/gpu/" + name);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// The sampler's cases of tests/gpu/sampler_cases.glsl (its sample positions when `positions`,
// else its disc light and lens points), four floats per case.
class SamplerCases {
public:
    explicit SamplerCases(bool positions) : program_((testGpuContext(), pieces(positions))) {}

    std::vector<float> run(std::uint32_t firstPixel, int n, std::uint32_t count) const {
        const gpu::Buffer out(count * 4 * sizeof(float), nullptr, GL_DYNAMIC_STORAGE_BIT, "sampler cases");
        glProgramUniform1ui(program_.id(), program_.uniform("firstPixel"), firstPixel);
        glProgramUniform1i(program_.id(), program_.uniform("n"), n);
        glProgramUniform1ui(program_.id(), program_.uniform("count"), count);
        glUseProgram(program_.id());
        out.bindStorage(0);
        glDispatchCompute((count + 63) / 64, 1, 1);
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        std::vector<float> values(4 * count);
        glGetNamedBufferSubData(out.id(), 0, static_cast<GLsizeiptr>(values.size() * sizeof(float)), values.data());
        return values;
    }

private:
    static std::vector<gpu::Program::Stage> pieces(bool positions) {
        return {{GL_COMPUTE_SHADER,
                 {{"defines", positions ? "#version 450 core\n#define SAMPLE_POSITIONS\n" : "#version 450 core\n"},
                  {"sampler.glsl", std::string(gpu::shaderSource("sampler.glsl"))},
                  {"sampler_cases.glsl", testKernel("sampler_cases.glsl")}}}};
    }

    gpu::Program program_;
};

// Every sample pattern the CPU uses (one sample, square counts, Latin hypercubes up to the
// largest count), for pixels near 0 and near the largest image's last pixel.
TEST(GpuKernels, SamplePositionsAreTheCpusToFloatPrecision) {
    const SamplerCases cases(true);
    for (const int spp : {1, 2, 3, 4, 5, 7, 9, 16, 60, 64, 100, 65536}) {
        for (const std::uint32_t firstPixel : {0u, 8192u * 8192u - 64u}) {
            const std::uint32_t count = spp == 65536 ? 65536 : 64 * static_cast<std::uint32_t>(spp);
            const std::vector<float> xy = cases.run(firstPixel, spp, count);
            for (std::uint32_t i = 0; i < count; ++i) {
                const PixelOffset cpu = samplePosition(firstPixel + i / spp, static_cast<int>(i % spp), spp);
                // The GPU keeps 24 bits of each hash and rounds (stratum + jitter) / n in float.
                ASSERT_NEAR(xy[4 * i], cpu.x, 2e-7) << "spp " << spp << " pixel " << firstPixel + i / spp << " sample " << i % spp;
                ASSERT_NEAR(xy[4 * i + 1], cpu.y, 2e-7) << "spp " << spp << " pixel " << firstPixel + i / spp << " sample " << i % spp;
            }
        }
    }
}

// The disc lights' shadow points and the lens points: the CPU's patterns (Shader::discLight,
// the CPU renderer's lens points), each derived key and the concentric map to float precision.
TEST(GpuKernels, DiscLightAndLensPointsAreTheCpusToFloatPrecision) {
    const SamplerCases cases(false);
    for (const int n : {1, 2, 3, 16, 36, 50}) {
        for (const std::uint32_t firstPixel : {0u, 8192u * 8192u - 64u}) {
            const std::uint32_t count = 64 * static_cast<std::uint32_t>(n);
            const std::vector<float> points = cases.run(firstPixel, n, count);
            for (std::uint32_t i = 0; i < count; ++i) {
                const std::uint64_t pixel = firstPixel + i / n, s = pixel % 5, light = pixel % 3;
                const int k = static_cast<int>(i % n);
                const std::uint64_t key = pixelPatternKey(pixel);
                const DiscPoint disc = concentricDisc(
                    stratifiedPoint(derivedPatternKey(derivedPatternKey(key, shadowPattern, light), shadowPattern, s), k, n));
                const DiscPoint lens =
                    concentricDisc(stratifiedPoint(derivedPatternKey(key, lensPattern, 0), static_cast<int>(s), n));
                const std::string where = fmt::format("n {} pixel {} point {}", n, pixel, k);
                // 24 bits of each hash, and float's cos and sin of the concentric map.
                ASSERT_NEAR(points[4 * i], disc.x, 2e-6) << where;
                ASSERT_NEAR(points[4 * i + 1], disc.y, 2e-6) << where;
                ASSERT_NEAR(points[4 * i + 2], lens.x, 2e-6) << where;
                ASSERT_NEAR(points[4 * i + 3], lens.y, 2e-6) << where;
            }
        }
    }
}

TEST(GpuKernels, AShaderThatDoesNotCompileIsOneLineNamingItsFileAndLine) {
    testGpuContext();
    try {
        gpu::Program({{GL_COMPUTE_SHADER, {{"defines", "#version 450 core\n"}, {"broken.glsl", "layout(local_size_x = 1) in;\n"
                                                                                             "void main() {\n  float x = ;\n}\n"}}}});
        FAIL() << "no error";
    } catch (const gpu::GpuError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("a GPU shader failed to compile: broken.glsl"), std::string::npos) << message;
        EXPECT_NE(message.find("3"), std::string::npos) << message;  // the line
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

// With the checks on (RAYCAST_GL_DEBUG=1, which ctest sets, or a debug build), a GL call that
// raises an error stops the program there, naming the error.
TEST(GpuKernelsDeathTest, AGlErrorStopsTheProgramAtTheCallThatRaisedIt) {
    if (!gpu::glDebugChecks()) GTEST_SKIP() << "GL checks are off: run with RAYCAST_GL_DEBUG=1";
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_DEATH(
        {
            testGpuContext();
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1u << 20, 0);  // no such binding: GL_INVALID_VALUE
        },
        "raycast: GL error");
}

}  // namespace
}  // namespace raycast
