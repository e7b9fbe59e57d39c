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
}  // namespace

struct PngStream::Band {
    static constexpr std::size_t head = 2, tail = 4;
    std::unique_ptr<std::uint8_t[]> buffer;
    std::size_t deflatedSize = 0;  // bytes from buffer + head
    uLong adler = 1;
    std::size_t rawSize = 0;
};

namespace {

using Band = PngStream::Band;

// Filters rows [y0, y1) of `rows` with the "up" filter and deflates them; `above` is the row
// over y0 (null: row y0 - 1 of `rows`), `last` says the band ends the picture, which finishes
// the stream. Rows are filtered a few at a time into a small buffer and fed to deflate as they
// come, so no band-sized copy of the pixels is ever touched (first-touch page faults are
// expensive here).
void compressBand(const Rows8& rows, int y0, int y1, const std::uint8_t* above, bool last, Band& band) {
    constexpr int rowsPerChunk = 8;
    const std::size_t stride = static_cast<std::size_t>(rows.width()) * 3;
    // Two scratch rows for a float picture's codes, used in turn: the row above stays valid.
    std::vector<std::uint8_t> scratch[2] = {std::vector<std::uint8_t>(stride), std::vector<std::uint8_t>(stride)};
    std::vector<std::uint8_t> chunk((stride + 1) * rowsPerChunk);
    const std::uint8_t* previous = above ? above : rows.row(y0 - 1, scratch[1].data());
    int slot = 0;  // the scratch row the next row may go to: never the one `previous` is in

    z_stream z{};
    // Raw deflate (negative window bits): the zlib header and checksum are written once for all bands.
    if (deflateInit2(&z, 1, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) throw Error("PNG encoder: out of memory");
    band.rawSize = (stride + 1) * static_cast<std::size_t>(y1 - y0);
    const std::size_t capacity = deflateBound(&z, static_cast<uLong>(band.rawSize)) + 16;
    band.buffer = std::make_unique_for_overwrite<std::uint8_t[]>(Band::head + capacity + Band::tail);
    z.next_out = band.buffer.get() + Band::head;
    z.avail_out = static_cast<uInt>(capacity);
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

PngStream::PngStream(std::FILE* out, int width, int height, Encoding encoding)
    : out_(out), width_(width), height_(height), previous_(static_cast<std::size_t>(width) * 3, 0) {
    static constexpr std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    writeAll(out, signature, 8);

    std::uint8_t ihdr[13];
    putBigEndian(ihdr, static_cast<std::uint32_t>(width));
    putBigEndian(ihdr + 4, static_cast<std::uint32_t>(height));
    ihdr[8] = 8;   // bits per channel
    ihdr[9] = 2;   // colour type: RGB
    ihdr[10] = 0;  // deflate
    ihdr[11] = 0;  // adaptive filtering (per-row filter bytes)
    ihdr[12] = 0;  // not interlaced
    writeChunk(out, "IHDR", ihdr, sizeof ihdr);

    // Tag what the bytes mean, so viewers display linear outputs correctly too: sRGB with the
    // gAMA value the PNG specification recommends beside it, or gamma 1.0.
    std::uint8_t gama[4];
    if (encoding == Encoding::Srgb) {
        const std::uint8_t intent = 0;  // perceptual
        writeChunk(out, "sRGB", &intent, 1);
        putBigEndian(gama, 45455);
    } else {
        putBigEndian(gama, 100000);
    }
    writeChunk(out, "gAMA", gama, 4);

    // Each band costs a deflate state (~300 kB to set up) and restarts the compressor's
    // dictionary, so bands are large.
    const std::size_t filteredRow = static_cast<std::size_t>(width) * 3 + 1;
    const std::size_t rowsForBytes = std::max<std::size_t>((bytesPerBand + filteredRow - 1) / filteredRow, minRowsPerBand);
    rowsPerBand_ = static_cast<int>(std::min<std::size_t>(rowsForBytes, static_cast<std::size_t>(height)));
    pending_ = Image8(width, rowsPerBand_, encoding);
}

// Bands that lie whole in `rows` are compressed from it in place, in parallel on whatever cores
// there are; the rows of a band that `rows` begins or ends in the middle of wait in pending_.
void PngStream::write(const Rows8& rows) {
    const std::size_t stride = static_cast<std::size_t>(width_) * 3;
    std::vector<std::uint8_t> scratch(stride);
    int y = 0;
    while (y < rows.height()) {
        const int bandRows = std::min(rowsPerBand_, height_ - rowsDone_);
        if (pendingRows_ == 0 && rows.height() - y >= bandRows) {
            struct Span {
                int y0, y1;
            };
            std::vector<Span> spans;  // the whole bands in `rows`
            for (int at = y, done = rowsDone_; done < height_;) {
                const int n = std::min(rowsPerBand_, height_ - done);
                if (rows.height() - at < n) break;
                spans.push_back({at, at + n});
                at += n;
                done += n;
            }
            std::vector<Band> bands(spans.size());
            tbb::parallel_for(std::size_t{0}, spans.size(), [&](std::size_t b) {
                const bool last = rowsDone_ + (spans[b].y1 - y) == height_;
                compressBand(rows, spans[b].y0, spans[b].y1, b == 0 ? previous_.data() : nullptr, last, bands[b]);
            });
            for (std::size_t b = 0; b < bands.size(); ++b) emit(bands[b], spans[b].y1 - spans[b].y0);
            y = spans.back().y1;
            const std::uint8_t* last = rows.row(y - 1, scratch.data());
            std::copy(last, last + stride, previous_.begin());
        } else {
            const int take = std::min(bandRows - pendingRows_, rows.height() - y);
            for (int i = 0; i < take; ++i, ++y) {
                const std::uint8_t* row = rows.row(y, scratch.data());
                std::copy(row, row + stride, pending_.rgb.begin() + static_cast<std::ptrdiff_t>(stride) * (pendingRows_ + i));
            }
            pendingRows_ += take;
            if (pendingRows_ < bandRows) continue;
            Band band;
            const Rows8 pending(pending_);
            compressBand(pending, 0, bandRows, previous_.data(), rowsDone_ + bandRows == height_, band);
            emit(band, bandRows);
            std::copy_n(pending_.row(bandRows - 1), stride, previous_.begin());
            pendingRows_ = 0;
        }
    }
}

// One IDAT chunk per band of a single zlib stream: the header (deflate, 32 KiB window, fastest)
// in front of the first band, the Adler-32 of all rows after the last.
void PngStream::emit(Band& band, int rows) {
    const bool first = rowsDone_ == 0;
    rowsDone_ += rows;
    const bool last = rowsDone_ == height_;
    adler_ = adler32_combine(adler_, band.adler, static_cast<z_off_t>(band.rawSize));
    if (first) {
        band.buffer[0] = 0x78;
        band.buffer[1] = 0x01;
    }
    if (last) putBigEndian(band.buffer.get() + Band::head + band.deflatedSize, static_cast<std::uint32_t>(adler_));
    writeChunk(out_, "IDAT", band.buffer.get() + (first ? 0 : Band::head),
               band.deflatedSize + (first ? Band::head : 0) + (last ? Band::tail : 0));
    if (last) writeChunk(out_, "IEND", nullptr, 0);
}

void writePng(std::FILE* out, const Rows8& rows) { PngStream(out, rows.width(), rows.height(), rows.encoding()).write(rows); }

}  // namespace raycast
