#include "gpu/gl_objects.h"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

#include "gpu/gl_context.h"
#include "gpu/gl_debug.h"

namespace raycast::gpu {

Buffer::Buffer(std::size_t bytes, const void* data, GLbitfield flags, const char* what) : bytes_(bytes) {
    GLuint id = 0;
    glCreateBuffers(1, &id);
    name_ = GlObject<BufferKind>(id);
    glNamedBufferStorage(id, static_cast<GLsizeiptr>(bytes), data, flags);
    checkGl(what);
}

void Buffer::bindStorage(GLuint index) const { glBindBufferBase(GL_SHADER_STORAGE_BUFFER, index, id()); }

void Buffer::bindStorage(GLuint index, std::size_t offset, std::size_t size) const {
    glBindBufferRange(GL_SHADER_STORAGE_BUFFER, index, id(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(size));
}

BufferTexture::BufferTexture(const Buffer& buffer, GLenum internalFormat, const char* what) {
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_BUFFER, 1, &id);
    name_ = GlObject<TextureKind>(id);
    glTextureBuffer(id, internalFormat, buffer.id());
    checkGl(what);
}

Texture::Texture(GLenum internalFormat, int width, int height, const char* what)
    : width_(width), height_(height), format_(internalFormat) {
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &id);
    name_ = GlObject<TextureKind>(id);
    glTextureStorage2D(id, 1, internalFormat, width, height);
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    checkGl(what);
}

namespace {

std::string infoLog(GLuint object, bool program) {
    GLint length = 0;
    program ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length) : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    program ? glGetProgramInfoLog(object, length, nullptr, log.data()) : glGetShaderInfoLog(object, length, nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

// The first line of a compile log that names an error (else its first line), with the source
// number that leads it ("3:41(7): error" from Mesa, "3(41) : error" from NVIDIA) replaced by
// the piece's name, so the one-line message says which file and line.
std::string firstError(const std::string& log, const std::vector<ShaderPiece>& pieces) {
    std::string line;
    std::size_t start = 0;
    while (start < log.size()) {
        const std::size_t end = log.find('\n', start);
        std::string candidate = log.substr(start, end == std::string::npos ? std::string::npos : end - start);
        if (line.empty()) line = candidate;
        if (candidate.find("error") != std::string::npos) {
            line = candidate;
            break;
        }
        if (end == std::string::npos) break;
        start = end + 1;
    }
    std::size_t digits = 0;
    while (digits < line.size() && std::isdigit(static_cast<unsigned char>(line[digits]))) ++digits;
    if (digits > 0 && digits < line.size() && (line[digits] == ':' || line[digits] == '(')) {
        const std::size_t piece = std::stoul(line.substr(0, digits));
        if (piece < pieces.size()) line = pieces[piece].name + line.substr(digits);
    }
    return line;
}

GLuint compile(GLenum type, const std::vector<ShaderPiece>& pieces) {
    std::vector<std::string> texts;
    for (std::size_t i = 0; i < pieces.size(); ++i)
        texts.push_back(i == 0 ? pieces[i].text : fmt::format("#line 1 {}\n{}", i, pieces[i].text));
    std::vector<const GLchar*> strings;
    std::vector<GLint> lengths;
    for (const std::string& t : texts) {
        strings.push_back(t.data());
        lengths.push_back(static_cast<GLint>(t.size()));
    }
    const GLuint shader = glCreateShader(type);
    glShaderSource(shader, static_cast<GLsizei>(strings.size()), strings.data(), lengths.data());
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        const std::string log = infoLog(shader, false);
        glDeleteShader(shader);
        throw GpuError(fmt::format("a GPU shader failed to compile: {}", firstError(log, pieces)));
    }
    return shader;
}

}  // namespace

Program::Program(const std::vector<Stage>& stages) {
    std::vector<GLuint> shaders;
    try {
        for (const Stage& stage : stages) shaders.push_back(compile(stage.type, stage.pieces));
    } catch (...) {
        for (GLuint s : shaders) glDeleteShader(s);
        throw;
    }
    const GLuint program = glCreateProgram();
    name_ = GlObject<ProgramKind>(program);
    for (GLuint s : shaders) glAttachShader(program, s);
    glLinkProgram(program);
    for (GLuint s : shaders) {
        glDetachShader(program, s);
        glDeleteShader(s);
    }
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) throw GpuError(fmt::format("a GPU shader failed to link: {}", firstError(infoLog(program, true), {})));
}

TimestampQuery::TimestampQuery() {
    GLuint id = 0;
    glCreateQueries(GL_TIMESTAMP, 1, &id);
    name_ = GlObject<QueryKind>(id);
}

std::uint64_t TimestampQuery::nanoseconds() const {
    GLuint64 value = 0;
    glGetQueryObjectui64v(name_.id(), GL_QUERY_RESULT, &value);
    return value;
}

Fence::Fence() : sync_(glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0)) {}

Fence::~Fence() {
    if (sync_) glDeleteSync(sync_);
}

Fence& Fence::operator=(Fence&& other) noexcept {
    if (this != &other) {
        if (sync_) glDeleteSync(sync_);
        sync_ = std::exchange(other.sync_, nullptr);
    }
    return *this;
}

void Fence::wait() const {
    if (!sync_) return;
    // Flush with the first wait, so that the fence is sure to reach the GPU; then wait in
    // slices of 100 ms, which a long dispatch may need several of.
    GLbitfield flags = GL_SYNC_FLUSH_COMMANDS_BIT;
    while (true) {
        const GLenum r = glClientWaitSync(sync_, flags, 100'000'000);
        if (r == GL_ALREADY_SIGNALED || r == GL_CONDITION_SATISFIED) return;
        if (r == GL_WAIT_FAILED) throw GpuError("waiting for the GPU failed");
        flags = 0;
    }
}

}  // namespace raycast::gpu
