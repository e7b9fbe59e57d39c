// 8-bit RGB PNG (ISO/IEC 15948), written here with zlib rather than through libpng so that
// compression runs on every core, the way pigz does it: the rows are cut into bands, each band
// is filtered and deflated on its own (raw deflate ending in a sync flush, so the pieces
// concatenate into one valid zlib stream), and the Adler-32 checksums are joined with
// adler32_combine. Whole-process render time is benchmarked, so the settings favour speed:
// zlib level 1 and the "up" filter on every row (libpng alone, single-threaded, was slower with
// the same settings and slower still with its per-row filter search; docs/speed.md).
// Reading PNGs (read_image.cpp) still goes through libpng, which also checks these files in the tests.
#include <zlib.h>

#include <fmt/core.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <memory>
#include <system_error>
#include <vector>

#include <tbb/parallel_for.h>

#include "core/error.h"
#include "image/encoders.h"

namespace raycast {
namespace {

// Bands of about 1 MiB of filtered rows (at least 64 rows, so deflate finds its matches): six for
// a 1920-wide picture of 1080 rows. The layout depends on the picture alone, never on the cores
// (pigz's fixed block size), so a picture gives the same file bytes on every machine.
constexpr std::size_t bytesPerBand = std::size_t{1} << 20;
constexpr int minRowsPerBand = 64;
constexpr std::uint8_t filterUp = 2;

void putBigEndian(std::uint8_t* p, std::uint32_t v) {
    p[0] = static_cast<std::uint8_t>(v >> 24);
    p[1] = static_cast<std::uint8_t>(v >> 16);
    p[2] = static_cast<std::uint8_t>(v >> 8);
    p[3] = static_cast<std::uint8_t>(v);
}

void writeAll(std::FILE* out, const void* data, std::size_t size) {
    if (size > 0 && std::fwrite(data, 1, size, out) != size)
        throw Error(std::error_code(errno, std::generic_category()).message());
}

// One chunk: length, type, data, CRC-32 of type and data.
void writeChunk(std::FILE* out, const char type[4], const std::uint8_t* data, std::size_t size) {
    std::uint8_t header[8];
    putBigEndian(header, static_cast<std::uint32_t>(size));
    std::memcpy(header + 4, type, 4);
    uLong crc = crc32(0, reinterpret_cast<const Bytef*>(type), 4);
    if (size > 0) crc = crc32(crc, data, static_cast<uInt>(size));
    std::uint8_t trailer[4];
    putBigEndian(trailer, static_cast<std::uint32_t>(crc));
    writeAll(out, header, 8);
    writeAll(out, data, size);
    writeAll(out, trailer, 4);
}

// A band's deflated bytes, with room in front for the zlib header and behind for the Adler-32
// trailer, so that the bands go to the file as IDAT chunks with no copy into one stream. The
// buffer is sized by deflateBound but left uninitialised: a zeroed one cost a memset and a
// first-touch page fault for every 4 KiB of it, although deflate writes only the first few.
struct Band {
    static constexpr std::size_t head = 2, tail = 4;
    std::unique_ptr<std::uint8_t[]> buffer;
    std::size_t deflatedSize = 0;  // bytes from buffer + head
    uLong adler = 1;
    std::size_t rawSize = 0;
};

// Filters rows [y0, y1) with the "up" filter and deflates them; the last band finishes the
// stream. Rows are filtered a few at a time into a small buffer and fed to deflate as they come,
// so no band-sized copy of the pixels is ever touched (first-touch page faults are expensive here).
void compressBand(const Rows8& rows, int y0, int y1, Band& band) {
    constexpr int rowsPerChunk = 8;
    const std::size_t stride = static_cast<std::size_t>(rows.width()) * 3;
    // Two scratch rows for a float picture's codes, used in turn: the row above stays valid.
    std::vector<std::uint8_t> zeros(stride, 0), scratch[2] = {std::vector<std::uint8_t>(stride), std::vector<std::uint8_t>(stride)};
    std::vector<std::uint8_t> chunk((stride + 1) * rowsPerChunk);
    const std::uint8_t* previous = y0 > 0 ? rows.row(y0 - 1, scratch[1].data()) : zeros.data();
    int slot = 0;  // the scratch row the next row may go to: never the one `previous` is in

    z_stream z{};
    // Raw deflate (negative window bits): the zlib header and checksum are written once for all bands.
    if (deflateInit2(&z, 1, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) throw Error("PNG encoder: out of memory");
    band.rawSize = (stride + 1) * static_cast<std::size_t>(y1 - y0);
    const std::size_t capacity = deflateBound(&z, static_cast<uLong>(band.rawSize)) + 16;
    band.buffer = std::make_unique_for_overwrite<std::uint8_t[]>(Band::head + capacity + Band::tail);
    z.next_out = band.buffer.get() + Band::head;
    z.avail_out = static_cast<uInt>(capacity);
    const bool last = y1 == rows.height();
    int status = Z_OK;
    for (int y = y0; y < y1 && status == Z_OK;) {
        std::uint8_t* at = chunk.data();
        for (const int end = std::min(y1, y + rowsPerChunk); y < end; ++y) {
            const std::uint8_t* current = rows.row(y, scratch[slot].data());
            *at++ = filterUp;
            for (std::size_t i = 0; i < stride; ++i) *at++ = static_cast<std::uint8_t>(current[i] - previous[i]);
            previous = current;
            slot ^= 1;
        }
        const auto size = static_cast<uInt>(at - chunk.data());
        band.adler = adler32(band.adler, chunk.data(), size);
        z.next_in = chunk.data();
        z.avail_in = size;
        status = deflate(&z, y < y1 ? Z_NO_FLUSH : (last ? Z_FINISH : Z_SYNC_FLUSH));
    }
    band.deflatedSize = capacity - z.avail_out;
    deflateEnd(&z);
    if (status != (last ? Z_STREAM_END : Z_OK) || z.avail_in != 0) throw Error("PNG encoder: deflate failed");
}

}  // namespace

void writePng(std::FILE* out, const Rows8& rows) {
    static constexpr std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    writeAll(out, signature, 8);

    std::uint8_t ihdr[13];
    putBigEndian(ihdr, static_cast<std::uint32_t>(rows.width()));
    putBigEndian(ihdr + 4, static_cast<std::uint32_t>(rows.height()));
    ihdr[8] = 8;   // bits per channel
    ihdr[9] = 2;   // colour type: RGB
    ihdr[10] = 0;  // deflate
    ihdr[11] = 0;  // adaptive filtering (per-row filter bytes)
    ihdr[12] = 0;  // not interlaced
    writeChunk(out, "IHDR", ihdr, sizeof ihdr);

    // Tag what the bytes mean, so viewers display linear outputs correctly too: sRGB with the
    // gAMA value the PNG specification recommends beside it, or gamma 1.0.
    std::uint8_t gama[4];
    if (rows.encoding() == Encoding::Srgb) {
        const std::uint8_t intent = 0;  // perceptual
        writeChunk(out, "sRGB", &intent, 1);
        putBigEndian(gama, 45455);
    } else {
        putBigEndian(gama, 100000);
    }
    writeChunk(out, "gAMA", gama, 4);

    // Each band costs a deflate state (~300 kB to set up) and restarts the compressor's
    // dictionary, so bands are large; they are compressed in parallel, on whatever cores there are.
    const int height = rows.height();
    const std::size_t filteredRow = static_cast<std::size_t>(rows.width()) * 3 + 1;
    const std::size_t rowsForBytes = std::max<std::size_t>((bytesPerBand + filteredRow - 1) / filteredRow, minRowsPerBand);
    const int rowsPerBand = static_cast<int>(std::min<std::size_t>(rowsForBytes, static_cast<std::size_t>(height)));
    const int bandCount = (height + rowsPerBand - 1) / rowsPerBand;
    std::vector<Band> bands(static_cast<std::size_t>(bandCount));
    tbb::parallel_for(0, bandCount, [&](int b) {
        compressBand(rows, b * rowsPerBand, std::min(height, (b + 1) * rowsPerBand), bands[b]);
    });

    // One zlib stream over an IDAT chunk per band: the header (deflate, 32 KiB window, fastest)
    // in front of the first band, the Adler-32 of all rows after the last.
    uLong adler = 1;
    for (const Band& band : bands) adler = adler32_combine(adler, band.adler, static_cast<z_off_t>(band.rawSize));
    bands.front().buffer[0] = 0x78;
    bands.front().buffer[1] = 0x01;
    putBigEndian(bands.back().buffer.get() + Band::head + bands.back().deflatedSize, static_cast<std::uint32_t>(adler));
    for (std::size_t b = 0; b < bands.size(); ++b) {
        const bool first = b == 0, last = b + 1 == bands.size();
        writeChunk(out, "IDAT", bands[b].buffer.get() + (first ? 0 : Band::head),
                   bands[b].deflatedSize + (first ? Band::head : 0) + (last ? Band::tail : 0));
    }
    writeChunk(out, "IEND", nullptr, 0);
}

}  // namespace raycast
