// Dogs with other legs (issue item 3): the stance-travel cap is derived from
// the legs (docs/gait.md, "Stance travel"), so a dog with 20 % longer or 20 %
// shorter legs keeps its stance paws planted as the default dog does.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "dogwalk/dog/dog_loader.h"
#include "dogwalk/gait/gait_params.h"
#include "dogwalk/motion/dog.h"
#include "motion/motion_fixture.h"
#include "test_util.h"

namespace dogwalk::testing {
namespace {

// The default dog with its legs and standing heights `k` times as long, and,
// so it stays dynamically similar (the same Froude numbers, duty factors and
// checks), its times and speeds sqrt(k) times: written as a dog file.
std::string ScaledDog(double k) {
  const double t = std::sqrt(k);
  const std::map<std::string, double> factor = {
      {"humerus_m", k}, {"radius_m", k}, {"metacarpus_m", k}, {"femur_m", k}, {"tibia_m", k},
      {"metatarsus_m", k}, {"withers_height_m", k}, {"shoulder_height_m", k},
      {"hip_height_m", k}, {"swing_s", t}, {"stance_s", t}, {"min_stance_s", t},
      {"reference_speed_mps", t}, {"speed_band_mps", t}, {"start_speed_mps", t},
      {"stop_speed_mps", t}, {"top_speed_mps", t}};
  std::istringstream in(ReadAll(DOGWALK_SOURCE_DIR "/scenes/dogs/default.dog"));
  std::string out, line;
  while (std::getline(in, line)) {
    std::istringstream words(line.substr(0, line.find('#')));
    std::string key;
    words >> key;
    if (key == "file") {
      out += "file " DOGWALK_SOURCE_DIR "/scenes/dogs/leg-cycles.txt\n";
      continue;
    }
    const auto f = factor.find(key);
    if (f == factor.end()) {
      out += line + "\n";
      continue;
    }
    out += key;
    for (double v = 0; words >> v;) out += fmt::format(" {}", v * f->second);
    out += "\n";
  }
  return out;
}

std::string WriteDog(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::path(::testing::TempDir()) / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(LegProportions, TheDefaultDogsDerivedStanceTravelIsTheOneTypedBefore) {
  const RawDog raw = LoadRawDog(DOGWALK_SOURCE_DIR "/scenes/dogs/default.dog");
  const std::array<double, 2> cap = StanceTravelCapM(raw);
  EXPECT_EQ(cap[0], 0.52);  // 2 sqrt((0.98 * 0.402)^2 - (0.9 * 0.329)^2) = 0.5206
  EXPECT_EQ(cap[1], 0.59);  // 2 sqrt((0.98 * 0.448)^2 - (0.9 * 0.359)^2) = 0.5953
}

TEST(LegProportions, StancePawsStayPlantedOnLongerAndShorterLegs) {
  for (const auto& [k, fore_cap_m, hind_cap_m] :
       {std::tuple{0.8, 0.41, 0.47}, std::tuple{1.2, 0.62, 0.71}}) {
    const std::string path = WriteDog(fmt::format("legs-{}.dog", k), ScaledDog(k));
    const Dog dog = LoadDog(path);
    // The cap follows the legs (rounded down to the centimetre).
    EXPECT_EQ(dog.gait.max_stance_travel_m[0], fore_cap_m) << k;
    EXPECT_EQ(dog.gait.max_stance_travel_m[1], hind_cap_m) << k;
    // From standing through every gait to the top speed, where the cap
    // shortens the gallop's stances, held, and back to a stop; and steady
    // trots and gallops.
    const double v = std::sqrt(k), top = dog.gait.top_speed_mps;
    PawMeasures all;
    for (const std::vector<std::pair<double, double>>& keys :
         {std::vector<std::pair<double, double>>{{0, 0}, {1, 0}, {7, top}, {9, top}, {13, 0}},
          {{0, 2.0 * v}, {6, 2.0 * v}}, {{0, 6.0 * v}, {6, 6.0 * v}}, {{0, top}, {6, top}}}) {
      std::vector<SpeedKey> speed_keys;
      for (const auto& [t, mps] : keys) speed_keys.push_back({t, mps, Segment::kLinear, {}});
      const double duration_s = keys.back().first + 1.5;
      const SpeedCurve speed(std::move(speed_keys));
      MeasurePaws(dog.body, GaitTimeline(dog.gait, speed, duration_s), speed, duration_s, 32, all);
    }
    fmt::print("legs x{}: caps {:.2f} / {:.2f} m, {} stances ({} slid 1 mm or more), max slide "
               "{:.4f} mm, min paw y {:.4f} mm\n",
               k, dog.gait.max_stance_travel_m[0], dog.gait.max_stance_travel_m[1], all.stances,
               all.slid_stances, all.max_slide_m * 1e3, all.min_paw_y_m * 1e3);
    EXPECT_GT(all.stances, 100) << k;
    EXPECT_EQ(all.slid_stances, 0) << k;
    EXPECT_LT(all.max_slide_m, 1e-3) << k;
    EXPECT_GT(all.min_paw_y_m, -1e-3) << k;
  }
}

}  // namespace
}  // namespace dogwalk::testing
