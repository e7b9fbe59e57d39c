#include "viewer/viewer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <fmt/core.h>

#include "core/error.h"
#include "image/write_image.h"
#include "scene/animation.h"
#include "render/backend.h"
#include "viewer/controls.h"
#include "viewer/event_replay.h"
#include "viewer/file_watch.h"
#include "viewer/frame_stats.h"
#include "viewer/gpu_view.h"
#include "viewer/live_scene.h"
#include "viewer/progressive.h"
#include "viewer/timeline.h"
#include "viewer/window.h"

namespace raycast {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double watchInterval = 0.1;   // seconds between polls of the scene's files
constexpr double titleInterval = 0.25;  // seconds between title updates

// The window's width (`side` 0) or height (1): the option's, else the scene's picture, scaled
// down to at most maxWindowSide on its longer side (a poster's Image is far larger), else 640 x 480.
int windowSide(const ViewerOptions& options, const LiveScene& live, int side) {
    const std::optional<int>& option = side == 0 ? options.width : options.height;
    if (option) return *option;
    if (!live.valid()) return side == 0 ? 640 : 480;
    const ImageSettings& image = live.scene().image;
    const std::int64_t longer = std::max(image.width, image.height), size = side == 0 ? image.width : image.height;
    return static_cast<int>(longer <= maxWindowSide ? size : std::max<std::int64_t>(16, size * maxWindowSide / longer));
}

// Lines on stdout are the viewer's events (reloads, screenshots, statistics) that tests and
// scripts wait for: flushed at once, whatever the buffering of a pipe.
void say(const std::string& line) {
    fmt::print("{}\n", line);
    std::fflush(stdout);
}

void warn(const std::string& line) {
    fmt::print(stderr, "{}\n", line);
    std::fflush(stderr);
}

class Viewer {
public:
    explicit Viewer(const ViewerOptions& options);
    int run();

private:
    double now() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
    int targetSamples() const;
    void command(Command command, bool& moved);
    void act(const ReplayStep& step);
    void reloadIfChanged();
    void renderStep();
    void draw(double time, Image* capture = nullptr);
    void reportRefinement(double time);
    void openDevice();
    void setGpuScene(const SceneAccel& accel);
    void saveScreenshot(const std::string& path);
    std::string nextScreenshotPath();
    std::string statusLine() const;
    int animationFrames() const { return live_.valid() ? live_.scene().animation.frames : 1; }
    void togglePlay(bool& moved);
    void play(double seconds, bool& moved);

    const ViewerOptions& options_;
    Clock::time_point start_ = Clock::now();
    LiveScene live_;
    std::unique_ptr<Window> window_;
    std::unique_ptr<GpuView> gpu_;  // the GPU renders when set, the CPU otherwise
    std::string gpuError_;          // why the GPU renders nothing (the scene exceeds it); shown
    FileWatch watch_;
    Controls controls_;
    Refinement refinement_;
    CameraSettings camera_;
    Film film_;                     // the full-resolution picture being refined (CPU)
    Image picture_;                 // what the window shows: the film, or a preview (CPU)
    int pictureWidth_ = 0, pictureHeight_ = 0;  // the size of what the window shows
    FrameStats stats_;
    RenderStats lastPass_;          // the render of the frame about to be shown
    bool rendered_ = false;         // whether this frame rendered anything
    std::optional<ReplayPlayer> replay_;
    int renderWidth_ = 0, renderHeight_ = 0;
    double lastWatch_ = 0, lastTitle_ = -1, lastMove_ = 0;
    bool previewShown_ = false;                  // a preview since the last move
    bool fullShown_ = true, stillShown_ = true;  // reported since the last move
    int reloads_ = 0, steps_ = 0;
    bool showHelp_ = false, quit_ = false, dirty_ = true;
    bool playing_ = false;          // the animation plays: the camera follows its frames
    double playClock_ = 0;          // seconds of playback, which give the frame
    int frame_ = 0;                 // the animation's frame shown: its camera, its trajectory model
};

Viewer::Viewer(const ViewerOptions& options)
    : options_(options),
      live_(options.scene),
      refinement_(targetSamples()) {
    openDevice();
    if (!options.replay.empty()) replay_.emplace(loadReplayFile(options.replay));
    if (live_.valid()) camera_ = live_.fileCamera();
    else warn(live_.error());
    watch_.watch(live_.files());
}

// The window, and the GPU for --device gpu, or auto on a machine with a hardware GPU. auto
// falls back to the CPU when the window gets no OpenGL 4.5 context.
void Viewer::openDevice() {
    const std::string title = "raycast view: " + std::filesystem::path(options_.scene).filename().string();
    const int width = windowSide(options_, live_, 0);
    const int height = windowSide(options_, live_, 1);
    const bool gpu = options_.device == "gpu" || (options_.device == "auto" && GpuView::hardwareAvailable());
    if (gpu) {
        try {
            window_ = std::make_unique<Window>(title, width, height, Window::Mode::OpenGl);
            gpu_ = GpuView::create();
        } catch (const Error&) {
            gpu_.reset();
            window_.reset();
            if (options_.device == "gpu") throw;
        }
    }
    if (!window_) window_ = std::make_unique<Window>(title, width, height);
    window_->setPresenter(gpu_.get());
    if (options_.stats) say(gpu_ ? "device GPU: " + gpu_->device() : std::string("device CPU"));
    if (!gpu_) return;
    if (live_.valid()) setGpuScene(live_.accel());
    // From now on the GPU takes the structures of each scene and of each frame of another model
    // (a trajectory's) as they are built.
    live_.setOnBuild([this](const SceneAccel& accel) { setGpuScene(accel); });
}

void Viewer::setGpuScene(const SceneAccel& accel) {
    try {
        gpu_->setScene(accel);
        gpuError_.clear();
    } catch (const Error& e) {
        gpuError_ = e.what();
        warn(gpuError_);
    }
}

int Viewer::targetSamples() const {
    if (options_.samples) return *options_.samples;
    return std::max(live_.valid() ? live_.scene().image.samples : 1, defaultStillSamples);
}

int Viewer::run() {
    double lastFrame = now();
    while (!quit_) {
        const double time = now();
        std::vector<InputEvent> events;
        window_->poll(events);
        if (replay_) {
            ReplayPlayer::Frame frame = replay_->advance({time, refinement_.done(), reloads_});
            for (const ReplayStep& step : frame.actions) act(step);
            if (frame.timedOut) {
                warn(fmt::format("{}:{}: error: replay step timed out after {} s", options_.replay,
                                 frame.timedOut->line, frame.timedOut->timeout));
                return 2;
            }
            if (quit_) break;
            events.insert(events.end(), frame.events.begin(), frame.events.end());
        }

        bool moved = false;
        for (const InputEvent& event : events) command(controls_.handle(event, camera_, window_->height(), moved), moved);
        if (quit_) break;
        // Replays fly at a fixed 30 frames per second, so that they move the camera the same way every run.
        const double seconds = replay_ ? 1.0 / 30 : std::min(time - lastFrame, 0.1);
        lastFrame = time;
        moved = controls_.fly(seconds, camera_) || moved;
        play(seconds, moved);
        // A resize is answered like a move: quick previews until the size settles.
        const bool resized = window_->width() != renderWidth_ || window_->height() != renderHeight_;
        renderWidth_ = window_->width();
        renderHeight_ = window_->height();
        if (moved || resized) {
            refinement_.restart(true);
            lastMove_ = time;
            fullShown_ = stillShown_ = previewShown_ = false;
        }

        if (time - lastWatch_ >= watchInterval) {
            lastWatch_ = time;
            reloadIfChanged();
        }
        rendered_ = false;
        if (live_.valid() && !refinement_.done()) renderStep();
        if (dirty_ || window_->takeRedraw()) draw(now());
        if (rendered_) reportRefinement(now());

        if (options_.frames > 0 && (steps_ >= options_.frames || refinement_.done() || !live_.valid())) {
            if (!live_.valid()) return 1;  // the error is on stderr already
            if (!options_.screenshot.empty()) saveScreenshot(options_.screenshot);
            break;
        }
        // Nothing to render and nobody moving: sleep until an event or the next look at the files.
        const bool replayBusy = replay_ && !replay_->finished() && !replay_->waitingForReload();
        const bool idle = refinement_.done() || !live_.valid();
        if (idle && events.empty() && !controls_.flying() && !replayBusy && !playing_)
            window_->wait(static_cast<int>(watchInterval * 1000));
    }
    return 0;
}

void Viewer::command(Command command, bool& moved) {
    switch (command) {
        case Command::None: break;
        case Command::Reset:  // the file's camera at the frame shown
            if (live_.valid()) camera_ = cameraAtFrame(live_.scene(), frame_);
            moved = true;
            break;
        case Command::TogglePlay: togglePlay(moved); break;
        case Command::Screenshot: saveScreenshot(options_.screenshot.empty() ? nextScreenshotPath() : options_.screenshot); break;
        case Command::ToggleHelp:
            showHelp_ = !showHelp_;
            dirty_ = true;
            break;
        case Command::Quit: quit_ = true; break;
    }
}

void Viewer::act(const ReplayStep& step) {
    switch (step.kind) {
        case ReplayStep::Kind::Screenshot: saveScreenshot(step.text); break;
        case ReplayStep::Kind::Capture: {
            Image shown;
            draw(now(), &shown);
            writeImage(shown, step.text);
            say(fmt::format("capture {}", step.text));
            break;
        }
        case ReplayStep::Kind::Stats: {
            const FrameStats::Stretch& s = stats_.stretch();
            say(fmt::format("stats {}: {} frames in {:.3f} s: {:.1f} fps, {:.2f} Mrays/s, frames of {:.0f}% of the "
                            "window's pixels on average", step.text, s.frames, s.last - s.start, s.fps(),
                            s.mraysPerSecond(), 100 * s.meanPixelShare()));
            stats_.mark(now());
            break;
        }
        case ReplayStep::Kind::Quit: quit_ = true; break;
        default: break;
    }
}

void Viewer::togglePlay(bool& moved) {
    if (animationFrames() <= 1) {
        say("play: the scene has no animation (an Animation block with Frames > 1)");
        return;
    }
    playing_ = !playing_;
    dirty_ = true;
    if (!playing_) {
        say(fmt::format("pause at frame {}", frame_));
        return;
    }
    playClock_ = playbackAtFrame(frame_);  // it goes on from the frame shown
    camera_ = cameraAtFrame(live_.scene(), frame_);
    moved = true;
    say(fmt::format("play from frame {}", frame_));
}

// Playing, the camera is the animation's at the frame the playback clock has reached, looping.
void Viewer::play(double seconds, bool& moved) {
    if (!playing_ || !live_.valid()) return;
    playClock_ += seconds;
    const int frame = frameAtPlayback(playClock_, animationFrames());
    if (frame == frame_) return;
    frame_ = frame;
    camera_ = cameraAtFrame(live_.scene(), frame_);
    moved = true;
}

void Viewer::reloadIfChanged() {
    if (!watch_.changed()) return;
    const LiveScene::Outcome outcome = live_.reload(camera_, frame_);
    ++reloads_;
    dirty_ = true;
    if (outcome == LiveScene::Outcome::Failed) {
        // The last good picture stays; the window shows the message until a good edit.
        warn(live_.error());
        say(fmt::format("reload {} failed", reloads_));
        return;
    }
    say(fmt::format("reload {} {}", reloads_, outcome == LiveScene::Outcome::CameraChanged ? "camera" : "ok"));
    if (frame_ >= animationFrames()) {
        frame_ = 0;
        playing_ = false;
    }
    if (watch_.paths() != live_.files()) watch_.watch(live_.files());
    refinement_.setTarget(targetSamples());
    refinement_.restart(false);
    fullShown_ = stillShown_ = previewShown_ = false;
    lastMove_ = now();
}

void Viewer::renderStep() {
    // The frame's model of a trajectory, built (for the GPU too) when it is another than the last.
    const RenderBackend& backend = live_.backendFor(frame_);
    const Step step = refinement_.next();
    RenderOptions options;
    options.threads = options_.threads;
    // The full-resolution film, or one sample at each pixel centre of a smaller picture,
    // stretched to the window.
    const View view = step.scale == 1
                          ? View{camera_, renderWidth_, renderHeight_, refinement_.target()}
                          : View{camera_, std::max(1, static_cast<int>(std::ceil(renderWidth_ / step.scale))),
                                 std::max(1, static_cast<int>(std::ceil(renderHeight_ / step.scale))), 1};
    const int first = step.scale == 1 ? step.firstSample : 0, end = step.scale == 1 ? step.endSample : 1;
    if (gpu_) {
        if (!gpuError_.empty()) return;  // nothing to render with until the scene fits
        lastPass_ = gpu_->renderPass(view, first, end, options);
    } else if (step.scale == 1) {
        if (step.firstSample == 0) film_ = Film(renderWidth_, renderHeight_);
        backend.renderPass(view, first, end, film_, options, &lastPass_);
        picture_ = film_.resolve();
    } else {
        Film preview(view.width, view.height);
        backend.renderPass(view, 0, 1, preview, options, &lastPass_);
        picture_ = preview.resolve();
    }
    pictureWidth_ = view.width;
    pictureHeight_ = view.height;
    if (step.scale != 1) previewShown_ = true;
    refinement_.finished(step, lastPass_.seconds);
    ++steps_;
    rendered_ = true;
    if (!gpu_) window_->setPicture(picture_);
    dirty_ = true;
}

void Viewer::draw(double time, Image* capture) {
    std::vector<TextBlock> text;
    TextBlock status{TextBlock::Place::TopLeft, {statusLine()}};
    if (animationFrames() > 1) status.lines.push_back(timelineLine(frame_, animationFrames(), playing_));
    if (showHelp_) status.lines.insert(status.lines.end(), controlsHelp.begin(), controlsHelp.end());
    text.push_back(std::move(status));
    if (!live_.error().empty()) text.push_back({TextBlock::Place::BottomLeft, {live_.error()}, 255, 110, 100});
    else if (!gpuError_.empty()) text.push_back({TextBlock::Place::BottomLeft, {gpuError_}, 255, 110, 100});
    window_->draw(text, capture);
    dirty_ = false;
    if (rendered_ && !capture)
        stats_.add({time, lastPass_.seconds, lastPass_.rays,
                    static_cast<double>(pictureWidth_) * pictureHeight_ / (double(renderWidth_) * renderHeight_)});
    if (time - lastTitle_ >= titleInterval || refinement_.done()) {
        lastTitle_ = time;
        window_->setTitle(fmt::format("raycast view: {} | {}", std::filesystem::path(options_.scene).filename().string(),
                                     statusLine()));
    }
}

void Viewer::reportRefinement(double time) {
    if (!options_.stats) return;
    // The first full-resolution frame is news only after previews.
    if (!fullShown_ && previewShown_ && refinement_.samples() > 0) {
        fullShown_ = true;
        say(fmt::format("full resolution {}x{} after {:.3f} s", renderWidth_, renderHeight_, time - lastMove_));
    }
    if (!stillShown_ && refinement_.done()) {
        stillShown_ = true;
        say(fmt::format("still {} spp after {:.3f} s", refinement_.samples(), time - lastMove_));
    }
}

void Viewer::saveScreenshot(const std::string& path) {
    try {
        if (gpu_) picture_ = gpu_->picture();  // read back only now: the window draws it on the GPU
        writeImage(picture_, path);
        say(fmt::format("screenshot {} {}x{} {} spp", path, picture_.width, picture_.height, refinement_.samples()));
    } catch (const Error& e) {
        warn(e.what());  // a bad screenshot path must not end the session either
    }
}

std::string Viewer::nextScreenshotPath() {
    const std::string stem = std::filesystem::path(options_.scene).stem().string();
    for (int n = 1;; ++n) {
        std::string path = fmt::format("{}-view-{}.png", stem, n);
        if (!std::filesystem::exists(path)) return path;
    }
}

std::string Viewer::statusLine() const {
    return fmt::format("{:.0f} fps  {:.1f} Mrays/s  {}/{} spp  {}x{}  H: help", stats_.fps(), stats_.mraysPerSecond(),
                       refinement_.samples(), refinement_.target(), renderWidth_, renderHeight_);
}

}  // namespace

int runViewer(const ViewerOptions& options) {
    // A missing file is a mistake on the command line, not an edit in progress: fail at once.
    if (!std::filesystem::is_regular_file(options.scene))
        throw Error(SourceLocation{options.scene, 0, 0}, "cannot open scene file: no such file");
    Viewer viewer(options);
    return viewer.run();
}

}  // namespace raycast
