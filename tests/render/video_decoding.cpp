// Purpose: decoding MP4 and GIF files in the tests.
#include "video_decoding.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}
#include <gif_lib.h>

#include <cstring>
#include <memory>
#include <stdexcept>

namespace surecover::testing {

DecodedVideo decode_mp4(const std::filesystem::path& file) {
  DecodedVideo video;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, file.c_str(), nullptr, nullptr) < 0)
    throw std::runtime_error("libavformat cannot open " + file.string());
  const std::unique_ptr<AVFormatContext*, void (*)(AVFormatContext**)> close_format(&format, avformat_close_input);
  if (avformat_find_stream_info(format, nullptr) < 0) throw std::runtime_error("no stream info in " + file.string());
  const AVCodec* codec = nullptr;
  const int index = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (index < 0 || codec == nullptr) throw std::runtime_error("no video stream in " + file.string());
  AVCodecContext* decoder = avcodec_alloc_context3(codec);
  const std::unique_ptr<AVCodecContext*, void (*)(AVCodecContext**)> free_decoder(&decoder, avcodec_free_context);
  avcodec_parameters_to_context(decoder, format->streams[index]->codecpar);
  if (avcodec_open2(decoder, codec, nullptr) < 0) throw std::runtime_error("cannot open the decoder");
  video.codec = codec->name;
  video.width = decoder->width;
  video.height = decoder->height;
  video.fps = av_q2d(format->streams[index]->avg_frame_rate);

  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* to_rgb = nullptr;
  const auto take = [&] {
    while (avcodec_receive_frame(decoder, frame) == 0) {
      to_rgb = sws_getCachedContext(to_rgb, frame->width, frame->height, static_cast<AVPixelFormat>(frame->format),
                                    frame->width, frame->height, AV_PIX_FMT_RGB24, SWS_BICUBIC | SWS_ACCURATE_RND,
                                    nullptr, nullptr, nullptr);
      // The encoder wrote BT.709, limited range: convert back with the same matrix.
      const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
      sws_setColorspaceDetails(to_rgb, bt709, 0, bt709, 1, 0, 1 << 16, 1 << 16);
      Image image;
      image.width = frame->width;
      image.height = frame->height;
      image.rgb.resize(static_cast<std::size_t>(image.width) * image.height * 3);
      uint8_t* planes[1] = {image.rgb.data()};
      const int strides[1] = {3 * image.width};
      sws_scale(to_rgb, frame->data, frame->linesize, 0, frame->height, planes, strides);
      video.frames.push_back(std::move(image));
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == index && avcodec_send_packet(decoder, packet) >= 0) take();
    av_packet_unref(packet);
  }
  avcodec_send_packet(decoder, nullptr);
  take();
  sws_freeContext(to_rgb);
  av_frame_free(&frame);
  av_packet_free(&packet);
  return video;
}

DecodedVideo decode_gif(const std::filesystem::path& file) {
  int error = 0;
  GifFileType* gif = DGifOpenFileName(file.c_str(), &error);
  if (gif == nullptr) throw std::runtime_error("giflib cannot open " + file.string() + ": " + GifErrorString(error));
  const std::unique_ptr<GifFileType, void (*)(GifFileType*)> close(gif, [](GifFileType* g) { DGifCloseFile(g, nullptr); });
  if (DGifSlurp(gif) == GIF_ERROR) throw std::runtime_error("giflib cannot decode " + file.string());
  DecodedVideo video;
  video.codec = "gif";
  video.width = gif->SWidth;
  video.height = gif->SHeight;
  // giflib hands the extensions before an image to that image.
  const auto find_loop = [&](int count, const ExtensionBlock* blocks) {
    for (int e = 0; e < count; ++e)
      if (blocks[e].Function == APPLICATION_EXT_FUNC_CODE && blocks[e].ByteCount == 11 &&
          std::memcmp(blocks[e].Bytes, "NETSCAPE2.0", 11) == 0)
        video.loops = true;
  };
  find_loop(gif->ExtensionBlockCount, gif->ExtensionBlocks);
  if (gif->ImageCount > 0) find_loop(gif->SavedImages[0].ExtensionBlockCount, gif->SavedImages[0].ExtensionBlocks);
  Image canvas;
  canvas.width = video.width;
  canvas.height = video.height;
  canvas.rgb.assign(static_cast<std::size_t>(canvas.width) * canvas.height * 3, 0);
  for (int i = 0; i < gif->ImageCount; ++i) {
    const SavedImage& image = gif->SavedImages[i];
    GraphicsControlBlock gcb{};
    gcb.TransparentColor = NO_TRANSPARENT_COLOR;
    DGifSavedExtensionToGCB(gif, i, &gcb);
    if (gcb.DisposalMode == DISPOSE_BACKGROUND || gcb.DisposalMode == DISPOSE_PREVIOUS)
      throw std::runtime_error("the test decoder composites DISPOSE_DO_NOT frames only");
    const ColorMapObject* map = image.ImageDesc.ColorMap != nullptr ? image.ImageDesc.ColorMap : gif->SColorMap;
    if (map == nullptr) throw std::runtime_error("a frame without a colour table");
    const GifImageDesc& d = image.ImageDesc;
    for (int y = 0; y < d.Height; ++y)
      for (int x = 0; x < d.Width; ++x) {
        const int index = image.RasterBits[y * d.Width + x];
        if (index == gcb.TransparentColor) continue;
        const GifColorType c = map->Colors[index];
        unsigned char* px = &canvas.rgb[(static_cast<std::size_t>(d.Top + y) * canvas.width + d.Left + x) * 3];
        px[0] = c.Red, px[1] = c.Green, px[2] = c.Blue;
      }
    video.frames.push_back(canvas);
    video.delays_cs.push_back(gcb.DelayTime);
  }
  return video;
}

}  // namespace surecover::testing
