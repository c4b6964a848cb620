// The codec table without depending on how this machine's libavcodec was built: a fake encoder
// lookup stands for a libavcodec that lacks some encoders.
#include "video/video_codecs.h"

#include <gtest/gtest.h>

#include <set>

namespace flythrough {
namespace {

EncoderLookup only(std::set<std::string> encoders) {
  return [encoders](const std::string& name) { return encoders.count(name) > 0; };
}

TEST(VideoCodecs, UnavailableCodecIsRefusedNamingTheAvailableOnes) {
  const auto has = only({"libx264", "ffv1"});
  const auto hevc = find_video_codec("hevc", has);
  ASSERT_FALSE(hevc.has_value());
  EXPECT_EQ(hevc.error().where, "--codec");
  EXPECT_EQ(hevc.error().what, "hevc is not available: this libavcodec has no libx265 encoder; available: h264, ffv1");
  EXPECT_EQ(available_video_codecs(has), (std::vector<std::string>{"h264", "ffv1"}));
}

TEST(VideoCodecs, UnknownCodecListsEveryNameAndTheAvailableOnes) {
  const auto codec = find_video_codec("mpeg2", only({"libx264"}));
  ASSERT_FALSE(codec.has_value());
  EXPECT_EQ(codec.error().what,
            "unknown codec \"mpeg2\" (codecs: h264, hevc, vp9, av1, prores, ffv1); available: h264");
}

TEST(VideoCodecs, Av1TakesTheFirstEncoderThere) {
  const auto av1 = find_video_codec("av1", only({"librav1e", "libaom-av1"}));
  ASSERT_TRUE(av1.has_value());
  EXPECT_EQ(av1->encoder, "libaom-av1");
  EXPECT_FALSE(find_video_codec("av1", only({})).has_value());
}

TEST(VideoCodecs, PixelFormatsAndRanges) {
  const auto has = only({"libx264", "ffv1", "prores_ks"});
  const auto h264 = find_video_codec("h264", has);
  ASSERT_TRUE(h264.has_value());
  EXPECT_EQ(h264->pixel_format, "yuv420p");
  EXPECT_FALSE(h264->full_range);
  EXPECT_EQ(h264->default_crf, 18);
  EXPECT_TRUE(h264->even_size);
  const auto ffv1 = find_video_codec("ffv1", has);
  ASSERT_TRUE(ffv1.has_value());
  EXPECT_EQ(ffv1->pixel_format, "bgr0");  // RGB, lossless
  EXPECT_TRUE(ffv1->rgb && ffv1->full_range);
  EXPECT_FALSE(ffv1->even_size);
}

TEST(VideoContainers, ExtensionPicksTheMuxer) {
  EXPECT_EQ(video_container_for("out/clip.mp4"), "mp4");
  EXPECT_EQ(video_container_for("CLIP.MKV"), "matroska");
  EXPECT_EQ(video_container_for("a.mov"), "mov");
  EXPECT_EQ(video_container_for("a.webm"), "webm");
  EXPECT_EQ(video_container_for("out"), std::nullopt);
  EXPECT_EQ(video_container_for("out.png"), std::nullopt);
  EXPECT_EQ(video_container_for(".mp4"), std::nullopt);  // a hidden file named .mp4, no extension
  EXPECT_EQ(default_codec_for("webm"), "vp9");
  EXPECT_EQ(default_codec_for("mp4"), "h264");
}

TEST(VideoContainers, ContainerThatCannotHoldTheCodecNamesTheOnesThatCan) {
  const auto h264 = find_video_codec("h264");
  if (!h264) GTEST_SKIP() << "this libavcodec has no libx264";
  const Status webm = check_container_holds("webm", *h264);
  ASSERT_FALSE(webm.has_value());
  EXPECT_EQ(webm.error().what, ".webm cannot hold h264; use .mp4, .mkv or .mov for h264");
  EXPECT_TRUE(check_container_holds("mp4", *h264).has_value());
  EXPECT_TRUE(check_container_holds("matroska", *h264).has_value());
}

}  // namespace
}  // namespace flythrough
