#include "halo/Animation.h"

#include "halo/Error.h"

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace halo {

void validateTurntable(const Turntable& t) {
    if (t.frames < 1 || t.frames > 100000) throw InputError("turntable frames: " + std::to_string(t.frames) + " is not 1 to 100000");
    if (!std::isfinite(t.degrees) || std::abs(t.degrees) > 3600)
        throw InputError("turntable degrees: " + std::to_string(t.degrees) + " is not -3600 to 3600");
    if (t.fps < 1 || t.fps > 240) throw InputError("turntable fps: " + std::to_string(t.fps) + " is not 1 to 240");
    static const char* kAxes[] = {"up", "S", "I", "L", "R", "P", "A"};
    if (std::find(std::begin(kAxes), std::end(kAxes), t.axis) == std::end(kAxes))
        throw InputError("turntable axis: '" + t.axis + "' is not up, S, I, L, R, P or A");
}

glm::dvec3 turntableAxis(const Turntable& t, const Scene& scene) {
    // World axes are the patient's: x left, y posterior, z superior.
    if (t.axis == "S") return {0, 0, 1};
    if (t.axis == "I") return {0, 0, -1};
    if (t.axis == "L") return {1, 0, 0};
    if (t.axis == "R") return {-1, 0, 0};
    if (t.axis == "P") return {0, 1, 0};
    if (t.axis == "A") return {0, -1, 0};
    return glm::normalize(scene.camera.rotation * glm::dvec3(0, 1, 0));
}

namespace {
// The position and width of the pattern's one %d / %0Nd; false when it has none or more.
bool findPattern(const std::string& out, std::size_t& at, std::size_t& len, int& width) {
    int found = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (out[i] != '%') continue;
        std::size_t j = i + 1;
        int w = 0;
        if (j < out.size() && out[j] == '0') {
            ++j;
            if (j < out.size() && out[j] >= '1' && out[j] <= '9') w = out[j++] - '0';
            else return false;
        }
        if (j >= out.size() || out[j] != 'd') return false;
        at = i;
        len = j + 1 - i;
        width = w;
        ++found;
        i = j;
    }
    return found == 1;
}
} // namespace

bool isVideoPath(const std::string& out) {
    std::string e = std::filesystem::path(out).extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return e == ".mp4";
}

bool isFramePattern(const std::string& out) {
    std::size_t at = 0, len = 0;
    int width = 0;
    return findPattern(out, at, len, width) && isSupportedImageExtension(out);
}

std::string framePath(const std::string& pattern, int i) {
    std::size_t at = 0, len = 0;
    int width = 0;
    if (!findPattern(pattern, at, len, width)) throw InputError(pattern + ": not a frame pattern (one %d or %04d)");
    std::string n = std::to_string(i);
    if (int(n.size()) < width) n.insert(0, std::size_t(width) - n.size(), '0');
    return pattern.substr(0, at) + n + pattern.substr(at + len);
}

namespace {
std::string avError(int code) {
    char buf[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, buf, sizeof buf);
    return buf;
}
} // namespace

struct VideoWriter::Impl {
    std::string path, tmp;
    int width = 0, height = 0, frames = 0;
    AVFormatContext* fmt = nullptr;
    AVCodecContext* enc = nullptr;
    AVStream* stream = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* sws = nullptr;
    std::vector<std::uint8_t> rgb;
    bool finished = false;

    [[noreturn]] void fail(const std::string& what, int code = 0) const {
        throw InputError(path + ": " + what + (code ? " (" + avError(code) + ")" : ""));
    }
    void drain() {
        for (;;) {
            const int r = avcodec_receive_packet(enc, packet);
            if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
            if (r < 0) fail("encoding failed", r);
            // Every frame lasts one frame: without a duration the MP4's edit list ends at the last
            // frame's start and players drop that frame (a 1-frame video showed none).
            if (packet->duration == 0) packet->duration = 1;
            av_packet_rescale_ts(packet, enc->time_base, stream->time_base);
            packet->stream_index = stream->index;
            const int w = av_interleaved_write_frame(fmt, packet);
            if (w < 0) fail("cannot write the video", w);
        }
    }
    ~Impl() {
        sws_freeContext(sws);
        av_packet_free(&packet);
        av_frame_free(&frame);
        avcodec_free_context(&enc);
        if (fmt) {
            if (fmt->pb) avio_closep(&fmt->pb);
            avformat_free_context(fmt);
        }
        if (!finished && !tmp.empty()) {
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
        }
    }
};

VideoWriter::VideoWriter(const std::string& path, int width, int height, int fps, const std::string& comment)
    : d_(std::make_unique<Impl>()) {
    av_log_set_level(AV_LOG_ERROR);  // the encoder's statistics are not the user's business
    Impl& d = *d_;
    d.path = path;
    d.width = width;
    d.height = height;
    if (width < 2 || height < 2 || width % 2 || height % 2)
        d.fail("an MP4 (H.264, 4:2:0) needs an even width and height; " + std::to_string(width) + " x " +
               std::to_string(height) + " is not");
    const std::filesystem::path target(path);
    d.tmp = (target.parent_path() / (".~" + target.filename().string() + ".tmp.mp4")).string();
    const AVCodec* codec = avcodec_find_encoder(AV_CODEC_ID_H264);
    if (!codec) d.fail("this FFmpeg has no H.264 encoder");
    int r = avformat_alloc_output_context2(&d.fmt, nullptr, "mp4", d.tmp.c_str());
    if (r < 0 || !d.fmt) d.fail("cannot set up an MP4 file", r);
    d.stream = avformat_new_stream(d.fmt, nullptr);
    d.enc = avcodec_alloc_context3(codec);
    if (!d.stream || !d.enc) d.fail("out of memory setting up the video");
    d.enc->width = width;
    d.enc->height = height;
    d.enc->time_base = AVRational{1, fps};
    d.enc->framerate = AVRational{fps, 1};
    d.enc->pix_fmt = AV_PIX_FMT_YUV420P;
    d.enc->gop_size = 12;
    d.enc->max_b_frames = 2;
    if (d.fmt->oformat->flags & AVFMT_GLOBALHEADER) d.enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    av_opt_set(d.enc->priv_data, "crf", "18", 0);  // visually lossless for figures
    av_opt_set(d.enc->priv_data, "preset", "medium", 0);
    r = avcodec_open2(d.enc, codec, nullptr);
    if (r < 0) d.fail("cannot open the H.264 encoder", r);
    r = avcodec_parameters_from_context(d.stream->codecpar, d.enc);
    if (r < 0) d.fail("cannot set up the video stream", r);
    d.stream->time_base = d.enc->time_base;
    av_dict_set(&d.fmt->metadata, "comment", comment.c_str(), 0);
    r = avio_open(&d.fmt->pb, d.tmp.c_str(), AVIO_FLAG_WRITE);
    if (r < 0) d.fail("cannot create the file", r);
    r = avformat_write_header(d.fmt, nullptr);
    if (r < 0) d.fail("cannot write the MP4 header", r);
    d.frame = av_frame_alloc();
    d.packet = av_packet_alloc();
    if (!d.frame || !d.packet) d.fail("out of memory setting up the video");
    d.frame->format = d.enc->pix_fmt;
    d.frame->width = width;
    d.frame->height = height;
    r = av_frame_get_buffer(d.frame, 0);
    if (r < 0) d.fail("out of memory for a video frame", r);
    d.sws = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P, SWS_BICUBIC, nullptr,
                           nullptr, nullptr);
    if (!d.sws) d.fail("cannot set up the colour conversion");
    d.rgb.resize(std::size_t(width) * height * 3);
}

VideoWriter::~VideoWriter() = default;

int VideoWriter::framesWritten() const { return d_->frames; }

void VideoWriter::write(const Image& img) {
    Impl& d = *d_;
    if (d.finished) d.fail("the video is already finished");
    if (img.width != d.width || img.height != d.height)
        d.fail("a frame of " + std::to_string(img.width) + " x " + std::to_string(img.height) + " in a video of " +
               std::to_string(d.width) + " x " + std::to_string(d.height));
    // Top-down rows, premultiplied colour over white, 8 bits.
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x) {
            const float* p = img.at(x, d.height - 1 - y);
            const float a = std::clamp(p[3], 0.0f, 1.0f);
            std::uint8_t* o = &d.rgb[(std::size_t(y) * d.width + x) * 3];
            for (int k = 0; k < 3; ++k) o[k] = std::uint8_t(std::lround(std::clamp(p[k] + 1.0f - a, 0.0f, 1.0f) * 255.0f));
        }
    int r = av_frame_make_writable(d.frame);
    if (r < 0) d.fail("cannot write a video frame", r);
    const std::uint8_t* src[1] = {d.rgb.data()};
    const int stride[1] = {3 * d.width};
    sws_scale(d.sws, src, stride, 0, d.height, d.frame->data, d.frame->linesize);
    d.frame->pts = d.frames++;
    r = avcodec_send_frame(d.enc, d.frame);
    if (r < 0) d.fail("encoding failed", r);
    d.drain();
}

void VideoWriter::finish() {
    Impl& d = *d_;
    if (d.finished) return;
    int r = avcodec_send_frame(d.enc, nullptr);
    if (r < 0) d.fail("encoding failed", r);
    d.drain();
    r = av_write_trailer(d.fmt);
    if (r < 0) d.fail("cannot finish the MP4", r);
    avio_closep(&d.fmt->pb);
    std::error_code ec;
    std::filesystem::rename(d.tmp, d.path, ec);
    if (ec) d.fail("cannot move the written video into place: " + ec.message());
    d.finished = true;
}

VideoInfo readVideoInfo(const std::string& path, bool decodeFirst) {
    VideoInfo info;
    av_log_set_level(AV_LOG_ERROR);
    AVFormatContext* fmt = nullptr;
    int r = avformat_open_input(&fmt, path.c_str(), nullptr, nullptr);
    if (r < 0) throw InputError(path + ": cannot open the video (" + avError(r) + ")");
    struct Closer {
        AVFormatContext** f;
        AVCodecContext* dec = nullptr;
        AVPacket* pkt = nullptr;
        AVFrame* frm = nullptr;
        ~Closer() { av_frame_free(&frm); av_packet_free(&pkt); avcodec_free_context(&dec); avformat_close_input(f); }
    } closer{&fmt};
    if ((r = avformat_find_stream_info(fmt, nullptr)) < 0) throw InputError(path + ": no stream info (" + avError(r) + ")");
    const int si = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (si < 0) throw InputError(path + ": no video stream");
    const AVCodecParameters* par = fmt->streams[si]->codecpar;
    info.width = par->width;
    info.height = par->height;
    info.codec = avcodec_get_name(par->codec_id);
    if (const AVDictionaryEntry* e = av_dict_get(fmt->metadata, "comment", nullptr, 0)) info.comment = e->value;
    const AVCodec* codec = avcodec_find_decoder(par->codec_id);
    if (!codec) throw InputError(path + ": no decoder for " + info.codec);
    closer.dec = avcodec_alloc_context3(codec);
    avcodec_parameters_to_context(closer.dec, par);
    if ((r = avcodec_open2(closer.dec, codec, nullptr)) < 0) throw InputError(path + ": cannot open the decoder (" + avError(r) + ")");
    closer.pkt = av_packet_alloc();
    closer.frm = av_frame_alloc();
    auto take = [&](AVFrame* f) {
        if (decodeFirst && info.frames == 0) {
            SwsContext* sws = sws_getContext(f->width, f->height, AVPixelFormat(f->format), f->width, f->height,
                                             AV_PIX_FMT_RGB24, SWS_BICUBIC, nullptr, nullptr, nullptr);
            std::vector<std::uint8_t> rgb(std::size_t(f->width) * f->height * 3);
            std::uint8_t* dst[1] = {rgb.data()};
            const int stride[1] = {3 * f->width};
            sws_scale(sws, f->data, f->linesize, 0, f->height, dst, stride);
            sws_freeContext(sws);
            info.firstFrame = Image(f->width, f->height);
            for (int y = 0; y < f->height; ++y)
                for (int x = 0; x < f->width; ++x) {
                    float* o = info.firstFrame.at(x, f->height - 1 - y);
                    for (int k = 0; k < 3; ++k) o[k] = rgb[(std::size_t(y) * f->width + x) * 3 + k] / 255.0f;
                    o[3] = 1.0f;
                }
        }
        ++info.frames;
    };
    auto receive = [&] {
        while (avcodec_receive_frame(closer.dec, closer.frm) == 0) take(closer.frm);
    };
    while (av_read_frame(fmt, closer.pkt) >= 0) {
        if (closer.pkt->stream_index == si && avcodec_send_packet(closer.dec, closer.pkt) >= 0) receive();
        av_packet_unref(closer.pkt);
    }
    avcodec_send_packet(closer.dec, nullptr);
    receive();
    return info;
}

} // namespace halo
