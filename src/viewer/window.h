// The viewer's SDL2 window: the picture scaled to fill it, text drawn over it, input events out.
// The only file of the viewer that includes SDL; the library (src/ outside viewer/) never does.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image/image.h"
#include "viewer/input.h"

struct SDL_Window;
struct SDL_Renderer;
struct SDL_Texture;

namespace raycast {

// Lines of overlay text in one corner, on a dark box so they read over any picture.
struct TextBlock {
    enum class Place { TopLeft, BottomLeft };
    Place                    place = Place::TopLeft;
    std::vector<std::string> lines;
    std::uint8_t             red = 255, green = 255, blue = 255;
};

class Window {
public:
    // Throws Error when no window can be opened (no display: run under xvfb-run).
    Window(const std::string& title, int width, int height);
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
    // The picture to show, linear RGB, sRGB-encoded for the screen; stretched to the window.
    void setPicture(const Image& picture);
    // Draws the picture and the text and shows them; `capture`, when given, receives what was
    // drawn, as linear values that writeImage encodes back to the screen's very codes.
    void draw(const std::vector<TextBlock>& text, Image* capture = nullptr);

private:
    void drawText(const TextBlock& block, int scale);

    SDL_Window*   window_   = nullptr;
    SDL_Renderer* renderer_ = nullptr;
    SDL_Texture*  texture_  = nullptr;
    int textureWidth_ = 0, textureHeight_ = 0;
    bool redraw_ = false;
};

}  // namespace raycast
