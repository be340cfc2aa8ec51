// The golden comparison itself (tests/golden/golden.h), and its self-tests.
#include "golden/golden.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <fmt/format.h>
#include <gtest/gtest.h>

namespace dogwalk::testing {
namespace fs = std::filesystem;

std::string GoldenOutputDir() {
  const fs::path dir = fs::temp_directory_path() / "dogwalk-golden";
  fs::create_directories(dir);
  return dir.string();
}

namespace {

std::string CompareImages(const std::string& result_path, const std::string& ref_path,
                          const std::string& diff_path) {
  OIIO::ImageBuf result(result_path), ref(ref_path);
  if (!result.read(0, 0, true, OIIO::TypeDesc::FLOAT)) return "cannot read " + result_path + ": " + result.geterror();
  if (!ref.read(0, 0, true, OIIO::TypeDesc::FLOAT)) return "cannot read " + ref_path + ": " + ref.geterror();
  const OIIO::ImageSpec &a = result.spec(), &b = ref.spec();
  if (a.width != b.width || a.height != b.height || a.nchannels != b.nchannels) {
    return fmt::format("{} is {}x{}x{}, reference {} is {}x{}x{}", result_path, a.width,
                       a.height, a.nchannels, ref_path, b.width, b.height, b.nchannels);
  }
  // Z (if any) is compared by hand: the background is +inf and inf - inf is NaN.
  const int z = a.channelindex("Z");
  const int color_channels = z >= 0 ? z : a.nchannels;
  OIIO::ROI roi = result.roi();
  roi.chbegin = 0;
  roi.chend = color_channels;
  const auto cmp = OIIO::ImageBufAlgo::compare(result, ref, kGoldenPixelThreshold,
                                                kGoldenPixelThreshold, roi);
  long long failed = static_cast<long long>(cmp.nfail);
  double max_error = cmp.maxerror;
  int where_x = cmp.maxx, where_y = cmp.maxy;
  if (z >= 0) {
    for (int y = 0; y < a.height; ++y) {
      for (int x = 0; x < a.width; ++x) {
        const float za = result.getchannel(x, y, 0, z), zb = ref.getchannel(x, y, 0, z);
        if (std::isinf(za) && std::isinf(zb)) continue;
        const double d = std::isinf(za) != std::isinf(zb) ? 1e9 : std::abs(za - zb);
        if (d > kGoldenPixelThreshold) ++failed;
        if (d > max_error) max_error = d, where_x = x, where_y = y;
      }
    }
  }
  const double pixels = static_cast<double>(a.width) * a.height;
  if (failed <= kGoldenFailFraction * pixels && max_error <= kGoldenMaxThreshold) return "";
  OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(result, ref, roi);
  diff = OIIO::ImageBufAlgo::mul(diff, 10.0f);
  diff.write(diff_path, OIIO::TypeDesc::UINT8);
  return fmt::format(
      "{} differs from {}: {} pixels ({:.4f} %) by more than {}, largest difference {:.4g} at "
      "pixel ({}, {}); difference image (x10): {}",
      result_path, ref_path, failed, 100.0 * failed / pixels, kGoldenPixelThreshold, max_error,
      where_x, where_y, diff_path);
}

}  // namespace

std::string CompareToGolden(const std::string& result_path, const std::string& ref_name) {
  const fs::path ref = fs::path(DOGWALK_TEST_DATA_DIR) / "golden" / "ref" / ref_name;
  const char* update = std::getenv("DOGWALK_UPDATE_GOLDENS");
  if (update && std::string(update) == "1") {
    fs::create_directories(ref.parent_path());
    fs::copy_file(result_path, ref, fs::copy_options::overwrite_existing);
    return "";
  }
  if (!fs::exists(ref)) {
    return fmt::format("no reference {}; run scripts/update-goldens.sh and review it",
                       ref.string());
  }
  const fs::path diff = fs::path(GoldenOutputDir()) / (fs::path(ref_name).stem().string() + ".diff.png");
  return CompareImages(result_path, ref.string(), diff.string());
}

namespace {

std::string WriteFlat(const std::string& name, float value, int nudge_pixels, float nudge) {
  OIIO::ImageBuf buf(OIIO::ImageSpec(100, 100, 3, OIIO::TypeDesc::FLOAT));
  const float v[3] = {value, value, value};
  OIIO::ImageBufAlgo::fill(buf, v);
  for (int i = 0; i < nudge_pixels; ++i) {
    const float n[3] = {value + nudge, value, value};
    buf.setpixel(i % 100, i / 100, n);
  }
  const std::string path = (fs::path(GoldenOutputDir()) / name).string();
  buf.write(path, OIIO::TypeDesc::FLOAT);
  return path;
}

TEST(GoldenCompare, ThresholdsAreOiiosDefaults) {
  const std::string ref = WriteFlat("self_ref.exr", 0.5f, 0, 0);
  const std::string diff = (fs::path(GoldenOutputDir()) / "self.diff.png").string();
  // Two pixels of 10000 (0.02 %) off by 0.01: passes; three fail.
  EXPECT_EQ(CompareImages(WriteFlat("self_a.exr", 0.5f, 2, 0.01f), ref, diff), "");
  EXPECT_NE(CompareImages(WriteFlat("self_b.exr", 0.5f, 3, 0.01f), ref, diff), "");
  // One pixel off by more than 0.012 fails by itself.
  const std::string msg = CompareImages(WriteFlat("self_c.exr", 0.5f, 1, 0.02f), ref, diff);
  EXPECT_NE(msg.find("largest difference 0.02 at pixel (0, 0)"), std::string::npos) << msg;
  EXPECT_TRUE(fs::exists(diff));
  // Everything off by 0.003 passes.
  EXPECT_EQ(CompareImages(WriteFlat("self_d.exr", 0.503f, 0, 0), ref, diff), "");
}

}  // namespace
}  // namespace dogwalk::testing
