#include "video/video_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <unistd.h>

#include <cerrno>
#include <cstdlib>

namespace flythrough {

std::string libav_error_text(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

namespace {

// The muxer's output: writes and seeks on the caller's descriptor (the temporary file).
int write_to_fd(void* opaque, uint8_t* data, int size) {  // not const before FFmpeg 6.1
  const int fd = *static_cast<int*>(opaque);
  int left = size;
  while (left > 0) {
    const ssize_t n = ::write(fd, data, size_t(left));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return AVERROR(n < 0 ? errno : EIO);
    data += n;
    left -= int(n);
  }
  return size;
}

int64_t seek_fd(void* opaque, int64_t offset, int whence) {
  const int fd = *static_cast<int*>(opaque);
  if (whence & AVSEEK_SIZE) {
    const off_t here = ::lseek(fd, 0, SEEK_CUR), end = ::lseek(fd, 0, SEEK_END);
    ::lseek(fd, here, SEEK_SET);
    return end;
  }
  const off_t at = ::lseek(fd, offset, whence & ~AVSEEK_FORCE);
  return at < 0 ? AVERROR(errno) : at;
}

// What the encoder is told beyond size, rate and colors: quality and speed, per codec.
AVDictionary* encoder_options(const VideoSettings& s) {
  AVDictionary* options = nullptr;
  const std::string& encoder = s.codec.encoder;
  if (s.codec.has_crf) av_dict_set_int(&options, "crf", s.crf, 0);
  if (s.codec.has_preset) av_dict_set(&options, "preset", s.preset.c_str(), 0);
  if (encoder == "libx265") av_dict_set(&options, "x265-params", "log-level=error", 0);
  if (encoder == "libvpx-vp9" || encoder == "libaom-av1") {
    av_dict_set(&options, "b", "0", 0);  // constant quality: crf alone, no bitrate cap
    av_dict_set(&options, "row-mt", "1", 0);
    av_dict_set(&options, "cpu-used", encoder == "libaom-av1" ? "6" : "4", 0);
  }
  if (encoder == "libvpx-vp9") av_dict_set(&options, "deadline", "good", 0);
  if (encoder == "libsvtav1") av_dict_set(&options, "preset", "8", 0);
  if (encoder == "prores_ks") av_dict_set(&options, "profile", "hq", 0);
  return options;
}

}  // namespace

struct VideoEncoder::State {
  VideoSettings settings;
  int fd = -1;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* scale = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  int scale_input = -1;  // the AVPixelFormat `scale` converts from
  std::string file;      // for messages
  std::int64_t frames = 0;
  bool finished = false;

  ~State() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    sws_freeContext(scale);
    avcodec_free_context(&codec);
    if (format != nullptr) {
      if (format->pb != nullptr) av_freep(&format->pb->buffer);
      avio_context_free(&format->pb);
      avformat_free_context(format);
    }
  }

  tl::unexpected<Error> failure(const std::string& step, int code) const {
    return fail(file, "video", step + ": " + libav_error_text(code));
  }

  Status open_muxer(const std::string& reread_path);
  Status open_codec();
  Status write_packets();
  Status convert(const Image& image);
};

Status VideoEncoder::State::open_muxer(const std::string& reread_path) {
  const int made = avformat_alloc_output_context2(&format, nullptr, settings.container.c_str(), nullptr);
  if (made < 0 || format == nullptr) return failure("no " + settings.container + " muxer", made);
  constexpr int kBufferBytes = 1 << 16;
  auto* buffer = static_cast<unsigned char*>(av_malloc(kBufferBytes));
  format->pb = avio_alloc_context(buffer, kBufferBytes, 1, &fd, nullptr, write_to_fd, seek_fd);
  if (format->pb == nullptr) {
    av_free(buffer);
    return failure("cannot set up the output", AVERROR(ENOMEM));
  }
  // "file:" so that a colon in a folder name is never read as a protocol.
  format->url = av_strdup(("file:" + reread_path).c_str());
  return {};
}

Status VideoEncoder::State::open_codec() {
  const VideoSettings& s = settings;
  const AVCodec* encoder = avcodec_find_encoder_by_name(s.codec.encoder.c_str());
  if (encoder == nullptr) return fail(file, "video", "no " + s.codec.encoder + " encoder in this libavcodec");
  codec = avcodec_alloc_context3(encoder);
  const AVRational rate = av_d2q(s.fps, 1 << 20);
  codec->width = s.width;
  codec->height = s.height;
  codec->pix_fmt = av_get_pix_fmt(s.codec.pixel_format.c_str());
  codec->time_base = av_inv_q(rate);
  codec->framerate = rate;
  codec->color_primaries = AVCOL_PRI_BT709;
  codec->color_trc = AVCOL_TRC_BT709;
  codec->colorspace = s.codec.rgb ? AVCOL_SPC_RGB : AVCOL_SPC_BT709;
  codec->color_range = s.codec.full_range ? AVCOL_RANGE_JPEG : AVCOL_RANGE_MPEG;
  if (s.codec.rgb) codec->gop_size = 1;  // ffv1: every frame a key frame
  if (format->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* options = encoder_options(s);
  const int opened = avcodec_open2(codec, encoder, &options);
  av_dict_free(&options);
  if (opened < 0) return failure("cannot open the " + s.codec.encoder + " encoder", opened);
  stream = avformat_new_stream(format, nullptr);
  if (stream == nullptr) return failure("cannot add a stream", AVERROR(ENOMEM));
  stream->time_base = codec->time_base;
  stream->avg_frame_rate = rate;
  stream->r_frame_rate = rate;
  avcodec_parameters_from_context(stream->codecpar, codec);
  // hvc1, not hev1: the tag Apple's players need to play HEVC in .mp4 / .mov.
  if (s.codec.name == "hevc" && (s.container == "mp4" || s.container == "mov"))
    stream->codecpar->codec_tag = MKTAG('h', 'v', 'c', '1');
  AVDictionary* mux = nullptr;
  if (s.container == "mp4" || s.container == "mov") av_dict_set(&mux, "movflags", "+faststart+write_colr", 0);
  const int header = avformat_write_header(format, &mux);
  av_dict_free(&mux);
  if (header < 0) return failure("cannot write the " + s.container + " header", header);
  frame = av_frame_alloc();
  packet = av_packet_alloc();
  frame->format = codec->pix_fmt;
  frame->width = s.width;
  frame->height = s.height;
  // On the frames too: some encoders (prores_ks) write the frame's, not the context's, into the stream.
  frame->color_primaries = codec->color_primaries;
  frame->color_trc = codec->color_trc;
  frame->colorspace = codec->colorspace;
  frame->color_range = codec->color_range;
  if (const int got = av_frame_get_buffer(frame, 0); got < 0) return failure("cannot allocate a frame", got);
  return {};
}

// Moves every packet the encoder has ready into the file, in the stream's time base.
Status VideoEncoder::State::write_packets() {
  for (;;) {
    const int got = avcodec_receive_packet(codec, packet);
    if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return {};
    if (got < 0) return failure("encoding failed", got);
    if (packet->duration == 0) packet->duration = 1;  // one frame: the last frame's length is right
    av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
    packet->stream_index = stream->index;
    const int written = av_interleaved_write_frame(format, packet);
    if (written < 0) return failure("writing failed", written);
  }
}

// RGB into the encoder's pixel format with the BT.709 matrix, full-range input to the codec's range.
Status VideoEncoder::State::convert(const Image& image) {
  const AVPixelFormat input = image.channels == 4 ? AV_PIX_FMT_RGB0 : AV_PIX_FMT_RGB24;
  if (scale == nullptr || scale_input != input) {
    sws_freeContext(scale);
    scale = sws_getContext(image.width, image.height, input, settings.width, settings.height, codec->pix_fmt,
                           SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr, nullptr);
    if (scale == nullptr) return fail(file, "video", "cannot convert RGB to " + settings.codec.pixel_format);
    scale_input = input;
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(scale, bt709, 1, bt709, settings.codec.full_range ? 1 : 0, 0, 1 << 16, 1 << 16);
  }
  if (const int writable = av_frame_make_writable(frame); writable < 0)
    return failure("cannot reuse the frame", writable);
  const uint8_t* planes[1] = {image.pixels.data()};
  const int strides[1] = {image.width * image.channels};
  sws_scale(scale, planes, strides, 0, image.height, frame->data, frame->linesize);
  return {};
}

VideoEncoder::VideoEncoder(std::unique_ptr<State> state) : state_(std::move(state)) {}
VideoEncoder::~VideoEncoder() = default;

Result<std::unique_ptr<VideoEncoder>> VideoEncoder::open(int fd, const std::string& reread_path,
                                                         const VideoSettings& settings) {
  av_log_set_level(AV_LOG_ERROR);
  // SVT-AV1 prints its banner and settings unless told to log errors only.
  if (settings.codec.encoder == "libsvtav1") ::setenv("SVT_LOG", "1", 0);
  auto state = std::make_unique<State>();
  state->settings = settings;
  state->fd = fd;
  state->file = reread_path;
  if (Status muxer = state->open_muxer(reread_path); !muxer) return fail(muxer.error());
  if (Status codec = state->open_codec(); !codec) return fail(codec.error());
  return std::unique_ptr<VideoEncoder>(new VideoEncoder(std::move(state)));
}

Status VideoEncoder::add(const Image& image) {
  State& s = *state_;
  if (s.finished) return fail(s.file, "video", "a frame after the end");
  if (image.width != s.settings.width || image.height != s.settings.height ||
      (image.channels != 3 && image.channels != 4))
    return fail(s.file, "video",
                "frame " + std::to_string(s.frames) + " is " + std::to_string(image.width) + "x" +
                    std::to_string(image.height) + ", the video " + std::to_string(s.settings.width) + "x" +
                    std::to_string(s.settings.height));
  if (Status converted = s.convert(image); !converted) return converted;
  s.frame->pts = s.frames;
  if (const int sent = avcodec_send_frame(s.codec, s.frame); sent < 0) return s.failure("encoding failed", sent);
  ++s.frames;
  return s.write_packets();
}

Status VideoEncoder::finish() {
  State& s = *state_;
  if (s.finished) return {};
  s.finished = true;
  if (const int sent = avcodec_send_frame(s.codec, nullptr); sent < 0) return s.failure("flushing failed", sent);
  if (Status drained = s.write_packets(); !drained) return drained;
  if (const int trailer = av_write_trailer(s.format); trailer < 0) return s.failure("cannot finish the file", trailer);
  avio_flush(s.format->pb);
  if (s.format->pb->error < 0) return s.failure("writing failed", s.format->pb->error);
  return {};
}

std::int64_t VideoEncoder::frames() const { return state_->frames; }

}  // namespace flythrough
