#include "viewer/window.h"

#include <algorithm>
#include <utility>

#include <SDL.h>
#include <dlfcn.h>
#include <fmt/core.h>
#include <link.h>

#include "core/error.h"
#include "image/srgb.h"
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

Window::Window(const std::string& title, int width, int height, Mode mode) : mode_(mode) {
    if (SDL_Init(SDL_INIT_VIDEO) != 0) failSdl("start SDL video");
    // Previews are smaller than the window: blend them up rather than show blocks.
    SDL_SetHint(SDL_HINT_RENDER_SCALE_QUALITY, "linear");
    Uint32 flags = SDL_WINDOW_RESIZABLE;
    if (mode == Mode::OpenGl) {
        SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 4);
        SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 5);
        SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
        SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
        flags |= SDL_WINDOW_OPENGL;
    }
    window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED, width, height, flags);
    if (!window_) {
        keepLibrariesLoaded();
        SDL_Quit();
        failSdl("open a window");
    }
    if (mode == Mode::OpenGl) {
        context_ = SDL_GL_CreateContext(window_);
        if (!context_) {
            const std::string why = SDL_GetError();
            keepLibrariesLoaded();
            SDL_DestroyWindow(window_);
            SDL_Quit();
            throw Error(fmt::format("no usable OpenGL 4.5 device: the window gets no OpenGL 4.5 core context ({})", why));
        }
        SDL_GL_SetSwapInterval(0);  // no vsync: the frame rate is the renderer's, as below
        return;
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
    if (renderer_) SDL_DestroyRenderer(renderer_);
    if (context_) SDL_GL_DeleteContext(context_);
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

namespace {
// The drawable size in pixels (larger than the window's size on high-density screens).
void drawableSize(SDL_Window* window, SDL_Renderer* renderer, int& w, int& h) {
    w = h = 0;
    if (renderer) SDL_GetRendererOutputSize(renderer, &w, &h);
    else SDL_GL_GetDrawableSize(window, &w, &h);
}
}  // namespace

int Window::width() const {
    int w, h;
    drawableSize(window_, renderer_, w, h);
    return std::max(w, 1);
}

int Window::height() const {
    int w, h;
    drawableSize(window_, renderer_, w, h);
    return std::max(h, 1);
}

bool Window::takeRedraw() { return std::exchange(redraw_, false); }

void Window::setTitle(const std::string& title) { SDL_SetWindowTitle(window_, title.c_str()); }

void Window::setPicture(const Image& picture) {
    if (mode_ != Mode::Software) return;  // the presenter draws OpenGL windows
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
    const std::vector<OverlayRect> overlay = layOutText(text, width(), height());
    if (mode_ == Mode::OpenGl) {
        if (presenter_) presenter_->present(width(), height(), overlay, capture);
        SDL_GL_SwapWindow(window_);
        return;
    }
    drawSoftware(overlay, capture);
}

void Window::drawSoftware(const std::vector<OverlayRect>& overlay, Image* capture) {
    SDL_SetRenderDrawColor(renderer_, 0, 0, 0, 255);
    SDL_RenderClear(renderer_);
    if (texture_) SDL_RenderCopy(renderer_, texture_, nullptr, nullptr);
    // Rectangles of one colour in one call (a block's font pixels).
    std::vector<SDL_Rect> run;
    for (std::size_t i = 0; i < overlay.size(); ++i) {
        const OverlayRect& r = overlay[i];
        run.push_back({r.x, r.y, r.width, r.height});
        if (i + 1 < overlay.size() && std::equal(r.rgba, r.rgba + 4, overlay[i + 1].rgba)) continue;
        SDL_SetRenderDrawColor(renderer_, r.rgba[0], r.rgba[1], r.rgba[2], r.rgba[3]);
        SDL_RenderFillRects(renderer_, run.data(), static_cast<int>(run.size()));
        run.clear();
    }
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

}  // namespace raycast
