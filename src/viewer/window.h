// The viewer's SDL2 window: the picture scaled to fill it, text drawn over it, input events out.
// The only file of the viewer that includes SDL; the library (src/ outside viewer/) never does.
// Two ways to draw: SDL's renderer showing pictures the CPU rendered (Mode::Software), or an
// OpenGL 4.5 context in which the GPU viewer renders and draws its picture without a copy back
// (Mode::OpenGl, with a GlPresenter).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image/image.h"
#include "viewer/input.h"
#include "viewer/overlay.h"

struct SDL_Window;
struct SDL_Renderer;
struct SDL_Texture;

namespace raycast {

// What draws into an OpenGL window's back buffer: the picture stretched to `width` x `height`
// pixels and the overlay over it; `capture`, when given, receives what was drawn as linear values
// that writeImage encodes back to the screen's very codes.
class GlPresenter {
public:
    virtual ~GlPresenter() = default;
    virtual void present(int width, int height, const std::vector<OverlayRect>& overlay, Image* capture) = 0;
};

class Window {
public:
    enum class Mode { Software, OpenGl };

    // Throws Error when no window can be opened (no display: run under xvfb-run), or, for
    // Mode::OpenGl, when it gets no OpenGL 4.5 core context; that context is then current.
    Window(const std::string& title, int width, int height, Mode mode = Mode::Software);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    // Appends the events waiting in SDL's queue.
    void poll(std::vector<InputEvent>& events);
    // Sleeps until an event arrives or `milliseconds` pass (an idle viewer uses no CPU).
    void wait(int milliseconds);

    int width() const;   // drawable size in pixels: the size to render at
    int height() const;
    // True once after the window was uncovered or resized: what is on screen must be drawn again.
    bool takeRedraw();

    void setTitle(const std::string& title);
    Mode mode() const { return mode_; }
    // Mode::Software: the picture to show, linear RGB, sRGB-encoded for the screen; stretched to
    // the window.
    void setPicture(const Image& picture);
    // Mode::OpenGl: what draws the picture (not owned; null draws black).
    void setPresenter(GlPresenter* presenter) { presenter_ = presenter; }
    // Draws the picture and the text and shows them; `capture`, when given, receives what was
    // drawn, as linear values that writeImage encodes back to the screen's very codes.
    void draw(const std::vector<TextBlock>& text, Image* capture = nullptr);

private:
    void drawSoftware(const std::vector<OverlayRect>& overlay, Image* capture);

    Mode          mode_;
    SDL_Window*   window_   = nullptr;
    SDL_Renderer* renderer_ = nullptr;  // Mode::Software
    SDL_Texture*  texture_  = nullptr;
    void*         context_  = nullptr;  // Mode::OpenGl: the SDL_GLContext
    GlPresenter*  presenter_ = nullptr;
    int textureWidth_ = 0, textureHeight_ = 0;
    bool redraw_ = false;
};

}  // namespace raycast
