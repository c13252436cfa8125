// Purpose: MP4 encoding with libavcodec (libx264 or MPEG-4 Part 2), libswscale (RGB to
// 4:2:0 YUV) and libavformat (the MP4 muxer writing into memory through custom I/O).
#include "render/mp4_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace surecover::render {
namespace {

// Encoder settings. Fixed (thread count included: libx264's output depends on it), so
// the same frames give the same file on every machine with the same libraries.
constexpr const char* kX264Preset = "veryfast";
constexpr const char* kX264Tune = "animation";  // flat colours and sharp edges
constexpr const char* kX264Crf = "20";
constexpr int kThreads = 2;
constexpr int kMpeg4Quantiser = 3;  // fallback codec: constant quality (2 best .. 31)
constexpr int kIoBuffer = 1 << 16;

std::string av_error(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

void check(int code, const char* what) {
  if (code < 0) throw std::runtime_error(std::string("FFmpeg: ") + what + ": " + av_error(code));
}

// The file being written, in memory: libavformat writes and seeks in it (the MP4 muxer
// goes back to fill in sizes).
struct MemoryFile {
  std::string bytes;
  std::size_t position = 0;
};

int write_packet(void* opaque, uint8_t* data, int size) {
  auto* file = static_cast<MemoryFile*>(opaque);
  const std::size_t n = static_cast<std::size_t>(size);
  if (file->position + n > file->bytes.size()) file->bytes.resize(file->position + n);
  std::memcpy(file->bytes.data() + file->position, data, n);
  file->position += n;
  return size;
}

int64_t seek(void* opaque, int64_t offset, int whence) {
  auto* file = static_cast<MemoryFile*>(opaque);
  const int64_t size = static_cast<int64_t>(file->bytes.size());
  int64_t target = 0;
  switch (whence & ~AVSEEK_FORCE) {
    case AVSEEK_SIZE: return size;
    case SEEK_SET: target = offset; break;
    case SEEK_CUR: target = static_cast<int64_t>(file->position) + offset; break;
    case SEEK_END: target = size + offset; break;
    default: return AVERROR(EINVAL);
  }
  if (target < 0) return AVERROR(EINVAL);
  file->position = static_cast<std::size_t>(target);
  return target;
}

}  // namespace

bool h264_available() { return avcodec_find_encoder_by_name("libx264") != nullptr; }

struct Mp4Encoder::Impl {
  int width = 0, height = 0;
  bool h264 = false;
  MemoryFile file;
  AVFormatContext* format = nullptr;
  AVIOContext* io = nullptr;
  AVCodecContext* encoder = nullptr;
  AVStream* stream = nullptr;
  SwsContext* scaler = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  int64_t next_pts = 0;
  bool finished = false;
  // The picture as swscale reads it, in a buffer libavutil allocated with its padding:
  // swscale's SIMD loads run past a row's last pixel (valgrind: 16 bytes past the end of
  // a tight 320 x 186 RGB image).
  AVFrame* rgb = nullptr;

  ~Impl() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    av_frame_free(&rgb);
    sws_freeContext(scaler);
    avcodec_free_context(&encoder);
    if (format != nullptr) avformat_free_context(format);
    if (io != nullptr) av_freep(&io->buffer);
    avio_context_free(&io);
  }

  // Sends `input` (null: end of stream) and writes every packet the encoder has ready.
  void encode(const AVFrame* input) {
    check(avcodec_send_frame(encoder, input), "sending a frame to the encoder");
    for (;;) {
      const int got = avcodec_receive_packet(encoder, packet);
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
      check(got, "encoding a frame");
      // Every frame lasts one tick: without it the MP4 muxer's edit list ends one frame
      // early and players drop the last frame.
      if (packet->duration == 0) packet->duration = 1;
      av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(format, packet), "writing a packet");
    }
  }
};

Mp4Encoder::Mp4Encoder(int width, int height, int fps) : impl_(std::make_unique<Impl>()) {
  if (width < 16 || height < 16 || width % 2 != 0 || height % 2 != 0)
    throw std::invalid_argument("MP4 frames must be even-sized and at least 16 x 16, got " + std::to_string(width) +
                                " x " + std::to_string(height));
  if (fps < 1) throw std::invalid_argument("MP4: fps must be at least 1");
  av_log_set_level(AV_LOG_QUIET);  // errors come back as return codes, reported in one line
  Impl& m = *impl_;
  m.width = width;
  m.height = height;

  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  m.h264 = codec != nullptr;
  if (codec == nullptr) codec = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
  if (codec == nullptr) throw std::runtime_error("FFmpeg: this libavcodec has neither libx264 nor an MPEG-4 encoder");

  check(avformat_alloc_output_context2(&m.format, nullptr, "mp4", nullptr), "creating the MP4 muxer");
  m.format->flags |= AVFMT_FLAG_BITEXACT;  // no library version or creation time in the file
  auto* buffer = static_cast<unsigned char*>(av_malloc(kIoBuffer));
  if (buffer == nullptr) throw std::runtime_error("FFmpeg: out of memory");
  m.io = avio_alloc_context(buffer, kIoBuffer, 1, &m.file, nullptr, &write_packet, &seek);
  if (m.io == nullptr) {
    av_free(buffer);
    throw std::runtime_error("FFmpeg: cannot create the output context");
  }
  m.format->pb = m.io;
  m.format->flags |= AVFMT_FLAG_CUSTOM_IO;

  m.encoder = avcodec_alloc_context3(codec);
  if (m.encoder == nullptr) throw std::runtime_error("FFmpeg: out of memory");
  m.encoder->width = width;
  m.encoder->height = height;
  m.encoder->time_base = AVRational{1, fps};
  m.encoder->framerate = AVRational{fps, 1};
  m.encoder->pix_fmt = AV_PIX_FMT_YUV420P;
  m.encoder->gop_size = 2 * fps;  // a key frame every 2 s: players can seek
  m.encoder->thread_count = kThreads;
  m.encoder->flags |= AV_CODEC_FLAG_BITEXACT;
  // The frames are sRGB; converted with the BT.709 matrix into limited-range YUV.
  m.encoder->color_primaries = AVCOL_PRI_BT709;
  m.encoder->color_trc = AVCOL_TRC_IEC61966_2_1;
  m.encoder->colorspace = AVCOL_SPC_BT709;
  m.encoder->color_range = AVCOL_RANGE_MPEG;
  if (m.format->oformat->flags & AVFMT_GLOBALHEADER) m.encoder->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (m.h264) {
    check(av_opt_set(m.encoder->priv_data, "preset", kX264Preset, 0), "setting the x264 preset");
    check(av_opt_set(m.encoder->priv_data, "tune", kX264Tune, 0), "setting the x264 tune");
    check(av_opt_set(m.encoder->priv_data, "crf", kX264Crf, 0), "setting the x264 quality");
  } else {
    m.encoder->flags |= AV_CODEC_FLAG_QSCALE;
    m.encoder->global_quality = FF_QP2LAMBDA * kMpeg4Quantiser;
  }
  check(avcodec_open2(m.encoder, codec, nullptr), "opening the encoder");

  m.stream = avformat_new_stream(m.format, nullptr);
  if (m.stream == nullptr) throw std::runtime_error("FFmpeg: cannot add a video stream");
  m.stream->time_base = m.encoder->time_base;
  check(avcodec_parameters_from_context(m.stream->codecpar, m.encoder), "copying the stream parameters");
  check(avformat_write_header(m.format, nullptr), "writing the MP4 header");

  m.scaler = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P,
                            SWS_BICUBIC | SWS_ACCURATE_RND | SWS_BITEXACT, nullptr, nullptr, nullptr);
  if (m.scaler == nullptr) throw std::runtime_error("FFmpeg: cannot create the RGB to YUV converter");
  const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
  check(sws_setColorspaceDetails(m.scaler, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16), "setting the colour matrix");

  m.frame = av_frame_alloc();
  m.packet = av_packet_alloc();
  if (m.frame == nullptr || m.packet == nullptr) throw std::runtime_error("FFmpeg: out of memory");
  m.frame->format = AV_PIX_FMT_YUV420P;
  m.frame->width = width;
  m.frame->height = height;
  m.frame->color_primaries = m.encoder->color_primaries;
  m.frame->color_trc = m.encoder->color_trc;
  m.frame->colorspace = m.encoder->colorspace;
  m.frame->color_range = m.encoder->color_range;
  check(av_frame_get_buffer(m.frame, 0), "allocating a frame");
  m.rgb = av_frame_alloc();
  if (m.rgb == nullptr) throw std::runtime_error("FFmpeg: out of memory");
  m.rgb->format = AV_PIX_FMT_RGB24;
  m.rgb->width = width;
  m.rgb->height = height;
  check(av_frame_get_buffer(m.rgb, 0), "allocating the RGB picture");
}

Mp4Encoder::~Mp4Encoder() = default;

void Mp4Encoder::add_frame(const RgbImage& image) {
  Impl& m = *impl_;
  if (m.finished) throw std::logic_error("Mp4Encoder: frame after finish()");
  if (image.width != m.width || image.height != m.height ||
      image.rgb.size() != static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height) * 3)
    throw std::invalid_argument("Mp4Encoder: frame of " + std::to_string(image.width) + " x " +
                                std::to_string(image.height) + ", expected " + std::to_string(m.width) + " x " +
                                std::to_string(m.height));
  check(av_frame_make_writable(m.frame), "making a frame writable");
  av_image_copy_plane(m.rgb->data[0], m.rgb->linesize[0], image.rgb.data(), 3 * m.width, 3 * m.width, m.height);
  sws_scale(m.scaler, m.rgb->data, m.rgb->linesize, 0, m.height, m.frame->data, m.frame->linesize);
  m.frame->pts = m.next_pts++;
  m.encode(m.frame);
}

std::string Mp4Encoder::finish() {
  Impl& m = *impl_;
  if (m.finished) throw std::logic_error("Mp4Encoder: finish() twice");
  m.finished = true;
  m.encode(nullptr);
  check(av_write_trailer(m.format), "writing the MP4 index");
  avio_flush(m.io);
  return std::move(m.file.bytes);
}

std::string Mp4Encoder::codec() const {
  return impl_->h264 ? "H.264 (libx264)" : "MPEG-4 Part 2 (libavcodec mpeg4: this libavcodec has no libx264)";
}

}  // namespace surecover::render
