// Reading a whole input file (a scene, a mesh, a molecule): the one reader the loaders share.
// Each loader words its own errors (they name the kind of file and its limit).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace raycast {

struct FileBytes {
    enum class Problem { None, CannotOpen, CannotRead, TooLarge };
    std::string bytes;    // what readFile read (empty for a mapped file)
    Problem     problem = Problem::None;
    int         error   = 0;  // errno of CannotOpen and CannotRead

    // The file's bytes, mapped or read; valid while this object lives.
    std::string_view text() const { return mapping ? std::string_view(mapping.get(), mappedSize) : bytes; }

    struct Unmap {
        std::size_t size;
        void operator()(const char* address) const;
    };
    std::unique_ptr<const char, Unmap> mapping{nullptr, Unmap{0}};  // set by mapFile for a regular file
    std::size_t mappedSize = 0;
};

// The bytes of the file at `path`, or why not. C stdio rather than iostreams: its errno says why
// a read failed (a directory opens, then reads fail). A regular file's size is checked against
// `maxBytes` before reading, and the bytes while reading, so a pipe or a device that never ends
// is stopped too.
FileBytes readFile(const std::string& path, std::uintmax_t maxBytes);

// The same without a copy of a regular file: it is mapped read-only (the kernel pages it in as
// it is read and may drop the pages again under pressure), whatever its size. Anything else
// (a pipe, a device) is read as readFile reads it, at most `maxReadBytes`.
FileBytes mapFile(const std::string& path, std::uintmax_t maxReadBytes);

}  // namespace raycast
