// GL objects owned by C++ objects (the Khronos samples' pattern): each wrapper creates its object
// in its constructor with the direct-state-access calls of GL 4.5, deletes it in its destructor,
// moves and never copies. Creation that can fail on a correct program (out of memory, a shader
// the driver rejects) throws GpuError. They need a current GL context (gpu/gl_context.h).
#pragma once

#include <epoxy/gl.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace raycast::gpu {

// A GL name, deleted by Kind::destroy when its owner goes.
template <class Kind>
class GlObject {
public:
    GlObject() = default;
    explicit GlObject(GLuint id) : id_(id) {}
    ~GlObject() { reset(); }
    GlObject(GlObject&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    GlObject& operator=(GlObject&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }
    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }

private:
    void reset() {
        if (id_) Kind::destroy(id_);
        id_ = 0;
    }
    GLuint id_ = 0;
};

struct BufferKind { static void destroy(GLuint id) { glDeleteBuffers(1, &id); } };
struct TextureKind { static void destroy(GLuint id) { glDeleteTextures(1, &id); } };
struct ProgramKind { static void destroy(GLuint id) { glDeleteProgram(id); } };
struct QueryKind { static void destroy(GLuint id) { glDeleteQueries(1, &id); } };
struct VertexArrayKind { static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); } };

// Immutable storage (glNamedBufferStorage) of `bytes` bytes, filled from `data` when given.
// `flags` as glNamedBufferStorage takes them (GL_DYNAMIC_STORAGE_BIT to update it later).
class Buffer {
public:
    Buffer() = default;
    Buffer(std::size_t bytes, const void* data, GLbitfield flags, const char* what);

    GLuint id() const { return name_.id(); }
    std::size_t bytes() const { return bytes_; }
    // Binds [offset, offset + size) to shader storage binding `index` (the whole buffer by default).
    void bindStorage(GLuint index) const;
    void bindStorage(GLuint index, std::size_t offset, std::size_t size) const;

private:
    GlObject<BufferKind> name_;
    std::size_t bytes_ = 0;
};

// A 2D texture with immutable storage of one level.
class Texture {
public:
    Texture() = default;
    Texture(GLenum internalFormat, int width, int height, const char* what);

    GLuint id() const { return name_.id(); }
    int width() const { return width_; }
    int height() const { return height_; }
    GLenum format() const { return format_; }

private:
    GlObject<TextureKind> name_;
    int width_ = 0, height_ = 0;
    GLenum format_ = 0;
};

// A buffer texture (GL_TEXTURE_BUFFER) over the whole of `buffer`, read as `internalFormat`
// texels (texelFetch of a samplerBuffer); the buffer must outlive it.
class BufferTexture {
public:
    BufferTexture() = default;
    BufferTexture(const Buffer& buffer, GLenum internalFormat, const char* what);

    GLuint id() const { return name_.id(); }
    void bind(GLuint unit) const { glBindTextureUnit(unit, name_.id()); }

private:
    GlObject<TextureKind> name_;
};

// One piece of a shader's source: its name (a file under src/gpu/shaders/, or what generated it)
// for error messages, and its text.
struct ShaderPiece {
    std::string name;
    std::string text;
};

// A linked program of one stage per entry of `stages`: (GL_COMPUTE_SHADER, pieces), or a vertex
// and a fragment stage. The pieces are compiled as one source, each starting at its own line 1
// of its own source-string number (#line), so a compile error names the piece and its line.
// Throws GpuError with the driver's first error line when a stage does not compile or link.
class Program {
public:
    struct Stage {
        GLenum type;
        std::vector<ShaderPiece> pieces;
    };

    Program() = default;
    explicit Program(const std::vector<Stage>& stages);

    GLuint id() const { return name_.id(); }
    // The location of uniform `name`, -1 when the program does not use it (the driver may drop an
    // unused one; setting location -1 is a no-op, as GL defines).
    GLint uniform(const char* name) const { return glGetUniformLocation(id(), name); }

private:
    GlObject<ProgramKind> name_;
};

// A GL_TIMESTAMP query: the GPU's clock when the commands before it have finished.
class TimestampQuery {
public:
    TimestampQuery();
    void record() const { glQueryCounter(name_.id(), GL_TIMESTAMP); }
    std::uint64_t nanoseconds() const;  // waits for the result

private:
    GlObject<QueryKind> name_;
};

// A fence after the commands issued so far (glFenceSync); wait() blocks until they finish.
class Fence {
public:
    Fence();
    ~Fence();
    Fence(Fence&& other) noexcept : sync_(std::exchange(other.sync_, nullptr)) {}
    Fence& operator=(Fence&& other) noexcept;
    void wait() const;

private:
    GLsync sync_ = nullptr;
};

}  // namespace raycast::gpu
