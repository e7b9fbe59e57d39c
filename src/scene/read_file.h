// Reading a whole input file (a scene, a mesh, a molecule): the one reader the loaders share.
// Each loader words its own errors (they name the kind of file and its limit).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/large_buffer_allocator.h"

namespace raycast {

struct FileBytes {
    enum class Problem { None, CannotOpen, CannotRead, TooLarge, Changed };
    // In huge pages and not zeroed before the read fills it (core/large_buffer_allocator.h): a
    // file of hundreds of MB is first touches of fresh memory, which a zeroing pass would double.
    std::vector<char, LargeBufferAllocator<char>> bytes;
    Problem     problem = Problem::None;
    int         error   = 0;  // errno of CannotOpen and CannotRead

    std::string_view text() const { return {bytes.data(), bytes.size()}; }
};

// The bytes of the file at `path`, or why not. C stdio rather than iostreams: its errno says why
// a read failed (a directory opens, then reads fail). A regular file's size is checked against
// `maxBytes` before reading, and the bytes while reading, so a pipe or a device that never ends
// is stopped too. A regular file that is shorter or longer than its size when opened (written
// or truncated meanwhile: an editor saving it) is Changed. The file is read, not mapped: a
// mapping of a file truncated while it is parsed raises SIGBUS at the first page past the new
// end, which no error message can follow.
FileBytes readFile(const std::string& path, std::uintmax_t maxBytes);

}  // namespace raycast
