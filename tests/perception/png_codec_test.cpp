// PNG round trips of colour and depth images, agreement with OpenCV's codec (an
// independent implementation), and the kinds of PNG each refuses.

#include "mog/perception/png_codec.hpp"

#include <cstdint>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "input_error_text.hpp"

namespace mog::perception {
namespace {

using ::testing::HasSubstr;

// a PNG of any kind OpenCV writes, for the refusals.
std::string png_of(const cv::Mat& m) {
  std::vector<std::uint8_t> bytes;
  EXPECT_TRUE(cv::imencode(".png", m, bytes));
  return {bytes.begin(), bytes.end()};
}

std::vector<std::uint8_t> pattern_rgb(int w, int h) {
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(3 * w * h));
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>((i * 37 + i / 3) % 256);
  return rgb;
}

TEST(PngCodec, ColourRoundTripKeepsEveryByteInRgbOrder) {
  const int w = 7;
  const int h = 5;
  const std::vector<std::uint8_t> rgb = pattern_rgb(w, h);
  const std::string png = encode_color_png(w, h, rgb);
  const ColorImage back = decode_color_png(png, "c.png");
  EXPECT_EQ(back.width, w);
  EXPECT_EQ(back.height, h);
  EXPECT_EQ(back.rgb, rgb);
  // the file holds R, G, B as PNG does (OpenCV reads it back as B, G, R).
  const cv::Mat bgr = cv::imdecode(cv::Mat(1, static_cast<int>(png.size()), CV_8UC1, const_cast<char*>(png.data())), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(bgr.type(), CV_8UC3);
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0)[2], rgb[0]);
  EXPECT_EQ(bgr.at<cv::Vec3b>(0, 0)[0], rgb[2]);
}

TEST(PngCodec, DepthRoundTripKeepsSixteenBits) {
  const int w = 6;
  const int h = 4;
  std::vector<std::uint16_t> depth(static_cast<std::size_t>(w * h));
  for (std::size_t i = 0; i < depth.size(); ++i) depth[i] = static_cast<std::uint16_t>(i * 2749 % 65536);
  depth[3] = 0;
  depth[4] = 65535;
  const DepthImage back = decode_depth_png(encode_depth_png(w, h, depth), "d.png");
  EXPECT_EQ(back.width, w);
  EXPECT_EQ(back.height, h);
  EXPECT_EQ(back.depth, depth);
}

TEST(PngCodec, AgreesWithOpenCvsCodecBothWays) {
  const int w = 33;
  const int h = 17;
  const std::vector<std::uint8_t> rgb = pattern_rgb(w, h);
  std::vector<std::uint16_t> depth(static_cast<std::size_t>(w * h));
  for (std::size_t i = 0; i < depth.size(); ++i) depth[i] = static_cast<std::uint16_t>(i * 40503 % 65536);
  // ours written, OpenCV's read.
  const std::string c = encode_color_png(w, h, rgb);
  const cv::Mat bgr = cv::imdecode(cv::Mat(1, static_cast<int>(c.size()), CV_8UC1, const_cast<char*>(c.data())), cv::IMREAD_UNCHANGED);
  const std::string d = encode_depth_png(w, h, depth);
  const cv::Mat grey = cv::imdecode(cv::Mat(1, static_cast<int>(d.size()), CV_8UC1, const_cast<char*>(d.data())), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(bgr.type(), CV_8UC3);
  ASSERT_EQ(grey.type(), CV_16UC1);
  for (int r = 0; r < h; ++r) {
    for (int k = 0; k < w; ++k) {
      const std::size_t i = static_cast<std::size_t>(r * w + k);
      EXPECT_EQ(bgr.at<cv::Vec3b>(r, k)[2], rgb[3 * i]);
      EXPECT_EQ(bgr.at<cv::Vec3b>(r, k)[1], rgb[3 * i + 1]);
      EXPECT_EQ(bgr.at<cv::Vec3b>(r, k)[0], rgb[3 * i + 2]);
      EXPECT_EQ(grey.at<std::uint16_t>(r, k), depth[i]);
    }
  }
  // OpenCV's written, ours read.
  EXPECT_EQ(decode_color_png(png_of(bgr), "c.png").rgb, rgb);
  EXPECT_EQ(decode_depth_png(png_of(grey), "d.png").depth, depth);
}

TEST(PngCodec, RgbaLosesItsAlpha) {
  cv::Mat bgra(2, 3, CV_8UC4, cv::Scalar(10, 20, 30, 128));
  const ColorImage c = decode_color_png(png_of(bgra), "a.png");
  ASSERT_EQ(c.rgb.size(), 18u);
  EXPECT_EQ(c.rgb[0], 30);
  EXPECT_EQ(c.rgb[1], 20);
  EXPECT_EQ(c.rgb[2], 10);
}

TEST(PngCodec, ColourRefusesGreyAndSixteenBitColour) {
  EXPECT_THAT(test::input_error_of([] { decode_color_png(png_of(cv::Mat(4, 4, CV_8UC1, cv::Scalar(9))), "grey.png"); }),
              HasSubstr("grey.png: colour must be an 8-bit RGB PNG, got 8-bit grey"));
  EXPECT_THAT(test::input_error_of([] { decode_color_png(png_of(cv::Mat(4, 4, CV_16UC3, cv::Scalar(9, 9, 9))), "deep.png"); }),
              HasSubstr("deep.png: colour must be an 8-bit RGB PNG, got 16-bit RGB"));
  EXPECT_THAT(test::input_error_of([] { decode_color_png(png_of(cv::Mat(4, 4, CV_16UC1, cv::Scalar(9))), "d.png"); }),
              HasSubstr("got 16-bit grey"));
}

TEST(PngCodec, DepthRefusesEightBitAndColour) {
  EXPECT_THAT(test::input_error_of([] { decode_depth_png(png_of(cv::Mat(4, 4, CV_8UC1, cv::Scalar(9))), "d8.png"); }),
              HasSubstr("d8.png: depth must be a 16-bit single-channel PNG, got 8-bit"));
  EXPECT_THAT(test::input_error_of([] { decode_depth_png(png_of(cv::Mat(4, 4, CV_16UC3, cv::Scalar(1, 2, 3))), "d3.png"); }),
              HasSubstr("depth must be a 16-bit single-channel PNG, got 16-bit RGB"));
  EXPECT_THAT(test::input_error_of([] { decode_depth_png(encode_color_png(2, 2, pattern_rgb(2, 2)), "rgb.png"); }),
              HasSubstr("got 8-bit RGB"));
}

TEST(PngCodec, RefusesWhatIsNotAWholePng) {
  const std::string good = encode_depth_png(8, 8, std::vector<std::uint16_t>(64, 1000));
  EXPECT_THAT(test::input_error_of([] { decode_depth_png("", "e.png"); }), HasSubstr("e.png: is empty"));
  EXPECT_THAT(test::input_error_of([] { decode_depth_png("P6 1 1 255\nabc", "x.png"); }), HasSubstr("x.png: is not a PNG image"));
  // a JPEG is an image, but not a PNG.
  std::vector<std::uint8_t> jpeg;
  ASSERT_TRUE(cv::imencode(".jpg", cv::Mat(8, 8, CV_8UC3, cv::Scalar(1, 2, 3)), jpeg));
  EXPECT_THAT(test::input_error_of([&] { decode_color_png(std::string(jpeg.begin(), jpeg.end()), "j.png"); }),
              HasSubstr("is not a PNG image"));
  EXPECT_THAT(test::input_error_of([&] { decode_depth_png(good.substr(0, 20), "t.png"); }), HasSubstr("truncated or corrupt"));
  EXPECT_THAT(test::input_error_of([&] { decode_depth_png(good.substr(0, good.size() - 30), "t.png"); }),
              HasSubstr("t.png: is a truncated or corrupt PNG image"));
  // a header claiming a huge image is refused before decoding.
  std::string huge = good;
  huge[16] = '\x7f';
  EXPECT_THAT(test::input_error_of([&] { decode_depth_png(huge, "h.png"); }), HasSubstr("pixels a side are accepted"));
}

TEST(PngCodec, EncodingRefusesSizesThatDisagree) {
  EXPECT_THROW(encode_color_png(2, 2, std::vector<std::uint8_t>(11)), std::invalid_argument);
  EXPECT_THROW(encode_depth_png(0, 2, std::vector<std::uint16_t>()), std::invalid_argument);
}

}  // namespace
}  // namespace mog::perception
