#include "viewer/event_replay.h"

#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>

#include <fmt/core.h>

#include "core/error.h"

namespace raycast {
namespace {

struct Word {
    std::string text;
    int column;  // 1-based
};

std::vector<Word> splitWords(const std::string& line) {
    std::vector<Word> words;
    std::size_t i = 0;
    while (i < line.size()) {
        if (line[i] == '#') break;
        if (std::isspace(static_cast<unsigned char>(line[i]))) {
            ++i;
            continue;
        }
        const std::size_t start = i;
        while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i])) && line[i] != '#') ++i;
        words.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
    }
    return words;
}

class LineReader {
public:
    LineReader(const std::string& file, int line, std::vector<Word> words)
        : file_(file), line_(line), words_(std::move(words)) {}

    [[noreturn]] void fail(std::size_t word, const std::string& message) const {
        const int column = word < words_.size() ? words_[word].column
                                                : words_.back().column + static_cast<int>(words_.back().text.size());
        throw Error(SourceLocation{file_, line_, column}, message);
    }
    const std::string& word(std::size_t i, const char* what) const {
        if (i >= words_.size()) fail(i, fmt::format("expected {} after '{}'", what, words_.back().text));
        return words_[i].text;
    }
    double number(std::size_t i, const char* what) const {
        const std::string& w = word(i, what);
        double value = 0;
        const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), value);
        if (ec != std::errc() || end != w.data() + w.size()) fail(i, fmt::format("expected {}, found '{}'", what, w));
        return value;
    }
    int count(std::size_t i, const char* what) const {
        const double value = number(i, what);
        if (value < 1 || value != static_cast<int>(value)) fail(i, fmt::format("{} must be a whole number >= 1", what));
        return static_cast<int>(value);
    }
    bool has(std::size_t i) const { return i < words_.size(); }
    // Words i.. joined by single spaces: a path may hold spaces.
    std::string rest(std::size_t i, const char* what) const {
        std::string text = word(i, what);
        for (std::size_t j = i + 1; j < words_.size(); ++j) text += " " + words_[j].text;
        return text;
    }
    std::size_t size() const { return words_.size(); }
    void end(std::size_t i) const {
        if (i < words_.size()) fail(i, fmt::format("unexpected '{}' after the step", words_[i].text));
    }

private:
    const std::string& file_;
    int line_;
    std::vector<Word> words_;
};

Button parseButton(const LineReader& r, std::size_t i) {
    const std::string& name = r.word(i, "a button (left, right or middle)");
    if (name == "left") return Button::Left;
    if (name == "right") return Button::Right;
    if (name == "middle") return Button::Middle;
    r.fail(i, fmt::format("unknown button '{}': expected left, right or middle", name));
}

Key parseKey(const LineReader& r, std::size_t i) {
    static const std::pair<const char*, Key> names[] = {
        {"w", Key::W}, {"a", Key::A}, {"s", Key::S}, {"d", Key::D}, {"q", Key::Q}, {"e", Key::E},
        {"r", Key::R}, {"p", Key::P}, {"f12", Key::F12}, {"h", Key::H}, {"escape", Key::Escape},
        {"space", Key::Space}};
    const std::string& name = r.word(i, "a key name");
    for (const auto& [n, key] : names)
        if (name == n) return key;
    r.fail(i, fmt::format("unknown key '{}': expected one of w a s d q e r p f12 h escape space", name));
}

ReplayStep parseStep(const LineReader& r, int line) {
    using Kind = ReplayStep::Kind;
    ReplayStep step;
    step.line = line;
    const std::string& verb = r.word(0, "a step");
    std::size_t next = 1;
    if (verb == "drag") {
        step.kind = Kind::Drag;
        step.button = parseButton(r, 1);
        step.dx = r.number(2, "DX pixels");
        step.dy = r.number(3, "DY pixels");
        step.count = r.count(4, "FRAMES");
        next = 5;
    } else if (verb == "wheel") {
        step.kind = Kind::Wheel;
        step.dy = r.number(1, "NOTCHES");
        next = 2;
    } else if (verb == "key") {
        step.kind = Kind::Key;
        step.key = parseKey(r, 1);
        next = 2;
        if (r.has(2)) step.count = r.count(next++, "FRAMES");
    } else if (verb == "frames") {
        step.kind = Kind::Frames;
        step.count = r.count(1, "a frame count");
        next = 2;
    } else if (verb == "still") {
        step.kind = Kind::Still;
        if (r.has(1)) step.timeout = r.number(next++, "a timeout in seconds");
    } else if (verb == "reload") {
        step.kind = Kind::Reload;
        step.count = r.count(1, "a reload count");
        next = 2;
        if (r.has(2)) step.timeout = r.number(next++, "a timeout in seconds");
    } else if (verb == "screenshot" || verb == "capture" || verb == "stats") {
        step.kind = verb == "screenshot" ? Kind::Screenshot : verb == "capture" ? Kind::Capture : Kind::Stats;
        step.text = r.rest(1, verb == "stats" ? "a label" : "a path");
        next = r.size();
    } else if (verb != "quit") {
        r.fail(0, fmt::format("unknown step '{}': expected drag, wheel, key, frames, still, reload, "
                              "screenshot, capture, stats or quit", verb));
    }
    r.end(next);
    return step;
}

}  // namespace

std::vector<ReplayStep> parseReplay(const std::string& text, const std::string& fileName) {
    std::vector<ReplayStep> steps;
    std::istringstream in(text);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        std::vector<Word> words = splitWords(line);
        if (words.empty()) continue;
        steps.push_back(parseStep(LineReader(fileName, number, std::move(words)), number));
    }
    return steps;
}

std::vector<ReplayStep> loadReplayFile(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw Error(SourceLocation{path, 0, 0}, "cannot open replay file");
    std::ostringstream text;
    text << in.rdbuf();
    return parseReplay(text.str(), path);
}

ReplayPlayer::Frame ReplayPlayer::advance(const ReplayState& state) {
    using Kind = ReplayStep::Kind;
    using Type = InputEvent::Type;
    Frame out;
    while (next_ < steps_.size()) {
        const ReplayStep& step = steps_[next_];
        const auto done = [&] {
            ++next_;
            frame_ = 0;
            waitStart_ = -1;
        };
        switch (step.kind) {
            case Kind::Screenshot:
            case Kind::Capture:
            case Kind::Stats:
            case Kind::Quit:
                out.actions.push_back(step);
                done();
                continue;
            case Kind::Still:
            case Kind::Reload: {
                const bool reached = step.kind == Kind::Still ? state.still : state.reloads >= step.count;
                if (reached) {
                    done();
                    continue;
                }
                if (waitStart_ < 0) waitStart_ = state.now;
                if (state.now - waitStart_ > step.timeout) out.timedOut = &step;
                return out;
            }
            case Kind::Frames:
                if (++frame_ >= step.count) done();
                return out;
            case Kind::Wheel:
                out.events.push_back({Type::Wheel, Button::Left, Key::Other, 0, step.dy});
                done();
                return out;
            case Kind::Key:
                // Held through `count` frames: down on the first, up on the frame after the last.
                if (frame_ == 0) out.events.push_back({Type::KeyDown, Button::Left, step.key});
                if (frame_++ == step.count) {
                    out.events.push_back({Type::KeyUp, Button::Left, step.key});
                    done();
                }
                return out;
            case Kind::Drag:
                if (frame_ == 0) out.events.push_back({Type::ButtonDown, step.button});
                out.events.push_back({Type::Motion, step.button, Key::Other, step.dx / step.count, step.dy / step.count});
                if (++frame_ >= step.count) {
                    out.events.push_back({Type::ButtonUp, step.button});
                    done();
                }
                return out;
        }
    }
    return out;
}

}  // namespace raycast
