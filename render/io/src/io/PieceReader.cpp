// Reading the data pieces a header names: raw or zlib/gzip, one after the other.
#include "io/IoCommon.h"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <limits>

namespace halo::io {

// ---- reading pieces -------------------------------------------------------------------------
struct PieceReader::Source {
    Source(const std::string& msg, const DataPiece& p)
        : file(msg, p.path), message(msg), enc(p.encoding) {
        file.seek(p.fileOffset);
        left = file.size() - p.fileOffset;
        if (p.encodedBytes && p.encodedBytes < left) left = p.encodedBytes;
        if (enc == Encoding::Zlib) {
            in.resize(1 << 16);
            if (inflateInit2(&zs, 15 + 32) != Z_OK) fail(msg, "cannot start zlib");
            zinit = true;
        }
    }
    ~Source() {
        if (zinit) inflateEnd(&zs);
    }
    void refill() {
        if (zs.avail_in > 0 && zs.next_in != in.data()) std::memmove(in.data(), zs.next_in, zs.avail_in);
        const std::size_t room = in.size() - zs.avail_in;
        const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(room, left));
        const std::size_t got = want ? file.read(in.data() + zs.avail_in, want) : 0;
        if (got < want) left = 0;
        else left -= got;
        zs.next_in = in.data();
        zs.avail_in += static_cast<uInt>(got);
    }
    /// Reads up to n decoded bytes; short only at the end of the data.
    std::size_t read(std::uint8_t* dst, std::size_t n) {
        if (enc == Encoding::Raw) {
            const std::size_t m = static_cast<std::size_t>(std::min<std::uint64_t>(n, left));
            const std::size_t got = file.read(dst, m);
            left -= got;
            return got;
        }
        std::size_t produced = 0;
        while (produced < n && !ended) {
            if (zs.avail_in == 0 && left > 0) refill();
            const std::size_t chunk = std::min<std::size_t>(n - produced, 1u << 30);
            zs.next_out = dst + produced;
            zs.avail_out = static_cast<uInt>(chunk);
            const uInt inBefore = zs.avail_in;
            const int r = inflate(&zs, Z_NO_FLUSH);
            const std::size_t out = chunk - zs.avail_out;
            produced += out;
            if (r == Z_STREAM_END) {
                // A gzip file may hold several members one after another.
                if (zs.avail_in < 2 && left > 0) refill();
                if (zs.avail_in >= 2 && zs.next_in[0] == 0x1f && zs.next_in[1] == 0x8b) {
                    inflateReset(&zs);
                } else {
                    ended = true;
                }
            } else if (r == Z_BUF_ERROR || (r == Z_OK && out == 0 && inBefore == zs.avail_in)) {
                if (zs.avail_in == 0 && left == 0) ended = true; // truncated stream
            } else if (r != Z_OK) {
                fail(message, "bad compressed data in '" + file.path() + "': " +
                                  (zs.msg ? zs.msg : "zlib error " + std::to_string(r)));
            }
        }
        return produced;
    }
    std::size_t readFully(std::uint8_t* dst, std::size_t n) {
        std::size_t got = 0;
        while (got < n) {
            const std::size_t r = read(dst + got, n - got);
            if (r == 0) break;
            got += r;
        }
        return got;
    }

    File file;
    std::string message;
    Encoding enc;
    std::uint64_t left = 0; // encoded bytes not yet read from the file
    z_stream zs{};
    bool zinit = false, ended = false;
    std::vector<std::uint8_t> in;
};

PieceReader::PieceReader(const RawSpec& spec) : spec_(spec) {}
PieceReader::~PieceReader() = default;

void PieceReader::openPiece() {
    if (next_ >= spec_.pieces.size()) fail(spec_.file, "more voxel data expected than the data files hold");
    const DataPiece& p = spec_.pieces[next_++];
    src_ = std::make_unique<Source>(spec_.file, p);
    std::vector<std::uint8_t> scratch(static_cast<std::size_t>(std::min<std::uint64_t>(p.skip, 1 << 16)));
    std::uint64_t skip = p.skip;
    while (skip > 0) {
        const std::size_t m = static_cast<std::size_t>(std::min<std::uint64_t>(skip, scratch.size()));
        if (src_->readFully(scratch.data(), m) != m)
            fail(spec_.file, "data in '" + p.path + "' end before the " + std::to_string(p.skip) +
                                 " bytes to skip");
        skip -= m;
    }
    left_ = p.bytes;
}

void PieceReader::read(std::uint8_t* dst, std::size_t n) {
    while (n > 0) {
        if (!src_ || left_ == 0) openPiece();
        const std::size_t m = static_cast<std::size_t>(std::min<std::uint64_t>(n, left_));
        const std::size_t got = src_->readFully(dst, m);
        if (got != m) {
            const DataPiece& p = spec_.pieces[next_ - 1];
            fail(spec_.file, "data in '" + p.path + "' end after " +
                                 std::to_string(p.bytes - left_ + got) + " of " +
                                 std::to_string(p.bytes) + " bytes (truncated)");
        }
        left_ -= m;
        dst += m;
        n -= m;
    }
}

} // namespace halo::io
