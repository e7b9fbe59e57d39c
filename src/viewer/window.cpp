#include "viewer/window.h"

#include <algorithm>
#include <utility>

#include <SDL.h>
#include <dlfcn.h>
#include <fmt/core.h>
#include <link.h>

#include "core/error.h"
#include "image/srgb.h"
#include "viewer/bitmap_font.h"
#include "viewer/srgb_decode.h"

namespace raycast {
namespace {

[[noreturn]] void failSdl(const char* what) {
    throw Error(fmt::format("cannot {}: {} (is there a display? under no X server run: xvfb-run -a raycast view ...)",
                            what, SDL_GetError()));
}

Key keyOf(SDL_Keycode code) {
    switch (code) {
        case SDLK_w: return Key::W;
        case SDLK_a: return Key::A;
        case SDLK_s: return Key::S;
        case SDLK_d: return Key::D;
        case SDLK_q: return Key::Q;
        case SDLK_e: return Key::E;
        case SDLK_r: return Key::R;
        case SDLK_p: return Key::P;
        case SDLK_F12: return Key::F12;
        case SDLK_h: return Key::H;
        case SDLK_ESCAPE: return Key::Escape;
        case SDLK_SPACE: return Key::Space;
        default: return Key::Other;
    }
}

Button buttonOf(std::uint8_t button) {
    return button == SDL_BUTTON_LEFT ? Button::Left : button == SDL_BUTTON_MIDDLE ? Button::Middle : Button::Right;
}

// Breaks a line at spaces (or anywhere, for a long path) so that it fits `columns` characters.
std::vector<std::string> wrap(const std::string& line, int columns) {
    std::vector<std::string> out;
    std::string rest = line;
    while (static_cast<int>(rest.size()) > columns) {
        std::size_t cut = rest.rfind(' ', columns);
        if (cut == std::string::npos || cut == 0) cut = columns;
        out.push_back(rest.substr(0, cut));
        rest = rest.substr(rest[cut] == ' ' ? cut + 1 : cut);
    }
    out.push_back(rest);
    return out;
}

// Under AddressSanitizer (the asan preset's tests), every library loaded when the window closes
// is kept loaded until exit. SDL_DestroyWindow and SDL_Quit unload some (the GL driver, X11
// extensions) after they allocated what they keep until exit; LeakSanitizer reports those
// blocks at exit, when frames in an unloaded library read `<unknown module>`, which
// tests/sanitizers/lsan.supp cannot name (it flaked the viewer's tests in CI). dlopen with
// RTLD_NOLOAD | RTLD_NODELETE loads nothing: it marks a loaded library never to be unloaded.
// The names are gathered first, as dl_iterate_phdr holds the loader's lock while it calls back.
void keepLibrariesLoaded() {
#if defined(__SANITIZE_ADDRESS__)
    std::vector<std::string> loaded;
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void* names) {
            auto& list = *static_cast<std::vector<std::string>*>(names);
            if (info->dlpi_name && info->dlpi_name[0]) list.push_back(info->dlpi_name);
            return 0;
        },
        &loaded);
    for (const std::string& name : loaded) dlopen(name.c_str(), RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
#endif
}

}  // namespace

Window::Window(const std::string& title, int width, int height) {
    if (SDL_Init(SDL_INIT_VIDEO) != 0) failSdl("start SDL video");
    // Previews are smaller than the window: blend them up rather than show blocks.
    SDL_SetHint(SDL_HINT_RENDER_SCALE_QUALITY, "linear");
    window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED, width, height,
                               SDL_WINDOW_RESIZABLE);
    if (!window_) {
        keepLibrariesLoaded();
        SDL_Quit();
        failSdl("open a window");
    }
    // No vsync: the frame rate is the renderer's, which is what the viewer's statistics measure.
    renderer_ = SDL_CreateRenderer(window_, -1, 0);
    if (!renderer_) {
        keepLibrariesLoaded();
        SDL_DestroyWindow(window_);
        SDL_Quit();
        failSdl("create an SDL renderer");
    }
    SDL_SetRenderDrawBlendMode(renderer_, SDL_BLENDMODE_BLEND);
}

Window::~Window() {
    keepLibrariesLoaded();
    if (texture_) SDL_DestroyTexture(texture_);
    SDL_DestroyRenderer(renderer_);
    SDL_DestroyWindow(window_);
    SDL_Quit();
}

void Window::poll(std::vector<InputEvent>& events) {
    using Type = InputEvent::Type;
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
        switch (e.type) {
            case SDL_QUIT: events.push_back({Type::Quit}); break;
            case SDL_MOUSEBUTTONDOWN:
            case SDL_MOUSEBUTTONUP:
                // Keep the drag when the pointer leaves the window mid-way.
                SDL_CaptureMouse(e.type == SDL_MOUSEBUTTONDOWN ? SDL_TRUE : SDL_FALSE);
                events.push_back({e.type == SDL_MOUSEBUTTONDOWN ? Type::ButtonDown : Type::ButtonUp,
                                  buttonOf(e.button.button)});
                break;
            case SDL_MOUSEMOTION:
                events.push_back({Type::Motion, Button::Left, Key::Other, static_cast<double>(e.motion.xrel),
                                  static_cast<double>(e.motion.yrel)});
                break;
            case SDL_MOUSEWHEEL: {
                const double notches = e.wheel.direction == SDL_MOUSEWHEEL_FLIPPED ? -e.wheel.y : e.wheel.y;
                events.push_back({Type::Wheel, Button::Left, Key::Other, 0, notches});
                break;
            }
            case SDL_KEYDOWN:
            case SDL_KEYUP:
                if (e.key.repeat) break;  // held keys are tracked by down and up alone
                events.push_back({e.type == SDL_KEYDOWN ? Type::KeyDown : Type::KeyUp, Button::Left,
                                  keyOf(e.key.keysym.sym)});
                break;
            case SDL_WINDOWEVENT:
                if (e.window.event == SDL_WINDOWEVENT_EXPOSED || e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED)
                    redraw_ = true;
                break;
            default: break;
        }
    }
}

void Window::wait(int milliseconds) { SDL_WaitEventTimeout(nullptr, milliseconds); }

int Window::width() const {
    int w = 0, h = 0;
    SDL_GetRendererOutputSize(renderer_, &w, &h);
    return std::max(w, 1);
}

int Window::height() const {
    int w = 0, h = 0;
    SDL_GetRendererOutputSize(renderer_, &w, &h);
    return std::max(h, 1);
}

bool Window::takeRedraw() { return std::exchange(redraw_, false); }

void Window::setTitle(const std::string& title) { SDL_SetWindowTitle(window_, title.c_str()); }

void Window::setPicture(const Image& picture) {
    if (!texture_ || textureWidth_ != picture.width || textureHeight_ != picture.height) {
        if (texture_) SDL_DestroyTexture(texture_);
        texture_ = SDL_CreateTexture(renderer_, SDL_PIXELFORMAT_RGB24, SDL_TEXTUREACCESS_STREAMING, picture.width,
                                     picture.height);
        if (!texture_) failSdl("create a texture");
        textureWidth_ = picture.width;
        textureHeight_ = picture.height;
    }
    const std::vector<std::uint8_t> codes = encode8Bit(picture, Encoding::Srgb);
    SDL_UpdateTexture(texture_, nullptr, codes.data(), picture.width * 3);
}

void Window::draw(const std::vector<TextBlock>& text, Image* capture) {
    SDL_SetRenderDrawColor(renderer_, 0, 0, 0, 255);
    SDL_RenderClear(renderer_);
    if (texture_) SDL_RenderCopy(renderer_, texture_, nullptr, nullptr);
    // Text at twice the font's size where it fits, so it reads on today's screens.
    const int scale = width() >= 480 ? 2 : 1;
    for (const TextBlock& block : text) drawText(block, scale);
    if (capture) {
        const int w = width(), h = height();
        std::vector<std::uint8_t> codes(static_cast<std::size_t>(w) * h * 3);
        if (SDL_RenderReadPixels(renderer_, nullptr, SDL_PIXELFORMAT_RGB24, codes.data(), w * 3) != 0)
            failSdl("read the window's pixels");
        *capture = Image(w, h);
        for (std::size_t i = 0; i < codes.size(); ++i) capture->rgb[i] = linearFromSrgb8(codes[i]);
    }
    SDL_RenderPresent(renderer_);
}

void Window::drawText(const TextBlock& block, int scale) {
    if (block.lines.empty()) return;
    const int margin = 4 * scale;
    const int columns = std::max(8, (width() - 2 * margin) / (cellWidth * scale));
    std::vector<std::string> lines;
    for (const std::string& line : block.lines)
        for (std::string& part : wrap(line, columns)) lines.push_back(std::move(part));

    int longest = 0;
    for (const std::string& line : lines) longest = std::max(longest, static_cast<int>(line.size()));
    const int boxWidth = longest * cellWidth * scale + 2 * margin;
    const int boxHeight = static_cast<int>(lines.size()) * cellHeight * scale + 2 * margin;
    const int top = block.place == TextBlock::Place::TopLeft ? 0 : height() - boxHeight;
    const SDL_Rect box{0, top, boxWidth, boxHeight};
    SDL_SetRenderDrawColor(renderer_, 0, 0, 0, 170);
    SDL_RenderFillRect(renderer_, &box);

    // One rectangle per lit font pixel, all drawn in one call.
    std::vector<SDL_Rect> dots;
    for (std::size_t row = 0; row < lines.size(); ++row) {
        const int y0 = top + margin + static_cast<int>(row) * cellHeight * scale;
        for (std::size_t column = 0; column < lines[row].size(); ++column) {
            const int x0 = margin + static_cast<int>(column) * cellWidth * scale;
            for (int y = 0; y < glyphHeight; ++y)
                for (int x = 0; x < glyphWidth; ++x)
                    if (glyphPixel(lines[row][column], x, y)) dots.push_back({x0 + x * scale, y0 + y * scale, scale, scale});
        }
    }
    SDL_SetRenderDrawColor(renderer_, block.red, block.green, block.blue, 255);
    SDL_RenderFillRects(renderer_, dots.data(), static_cast<int>(dots.size()));
}

}  // namespace raycast
