// Golden-image comparison in the spirit of OpenImageIO's test suite: a frame
// fails when more than 0.02 % of its pixels differ by more than 0.004 in some
// channel, or any pixel by more than 0.012. A failure writes a difference image
// (|result - ref| x 10) next to the result and says where. With the environment
// variable DOGWALK_UPDATE_GOLDENS=1 the result replaces the reference instead
// (scripts/update-goldens.sh); review the diff before committing.
#pragma once

#include <string>

namespace dogwalk::testing {

inline constexpr double kGoldenPixelThreshold = 0.004;
inline constexpr double kGoldenMaxThreshold = 0.012;
inline constexpr double kGoldenFailFraction = 0.0002;

// Empty when `result` matches tests/golden/ref/<ref_name>, else a message
// naming the difference image. Z channels: +inf must match +inf.
std::string CompareToGolden(const std::string& result_path, const std::string& ref_name);

// Folder for this run's golden results and difference images.
std::string GoldenOutputDir();

}  // namespace dogwalk::testing
