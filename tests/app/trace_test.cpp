#include "dogwalk/app/trace.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <sstream>
#include <string>
#include <vector>

#include "cli/run_binary.h"
#include "dogwalk/app/animation.h"
#include "dogwalk/gait/gait_timeline.h"
#include "dogwalk/motion/dog_model.h"

namespace dogwalk {
namespace {


std::string Trace(const Animation& a, const std::vector<long long>& frames) {
  std::ostringstream out;
  WriteTrace(a, frames, out);
  return out.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The gait and leg columns, before the body stage's joint columns.
constexpr std::string_view kGaitHeader =
    "frame,time_s,speed_mps,gait,connecting,LF_phase,LF_stance,RF_phase,RF_stance,"
    "LH_phase,LH_stance,RH_phase,RH_stance";

// The first `n` comma-separated cells of a line.
std::string FirstCells(const std::string& line, int n) {
  size_t end = 0;
  for (int i = 0; i < n; ++i) {
    end = line.find(',', i == 0 ? 0 : end + 1);
    if (end == std::string::npos) return line;
  }
  return line.substr(0, end);
}

TEST(Trace, HeaderIsTheDocumentedColumns) {
  const Animation a = Animation::Load(testing::DemoScript());
  EXPECT_EQ(FirstCells(Lines(Trace(a, {}))[0], 13), kGaitHeader);
}

TEST(Trace, RowsFollowTheTimelineWithFixedFormatting) {
  const Animation a = Animation::Load(testing::DemoScript());
  EXPECT_EQ(a.FrameCount(), 480);
  const std::vector<std::string> lines = Lines(Trace(a, {0, 240}));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(FirstCells(lines[1], 13),
            "0,0.000000,0.000000,stand,0,0.500000,1,0.500000,1,0.500000,1,0.500000,1");
  const GaitSample s = a.GaitAt(240);
  std::string expected = fmt::format("240,8.000000,2.400000,trot,{}", s.connecting ? 1 : 0);
  for (const LegState& l : s.legs) expected += fmt::format(",{:.6f},{}", l.phase, l.stance ? 1 : 0);
  EXPECT_EQ(FirstCells(lines[2], 13), expected);
}

TEST(Trace, AnyFramesRowIsTheSameWhicheverRangeIsAsked) {
  const Animation full_anim = Animation::Load(testing::DemoScript());
  std::vector<long long> all;
  for (long long f = 0; f < full_anim.FrameCount(); ++f) all.push_back(f);
  const std::vector<std::string> full = Lines(Trace(full_anim, all));
  // A fresh Animation per range: nothing may carry over from earlier queries.
  for (const std::vector<long long>& frames : std::vector<std::vector<long long>>{
           {479}, {300, 301, 302}, {5, 77, 123, 400}, {450, 10}}) {
    const Animation a = Animation::Load(testing::DemoScript());
    const std::vector<std::string> part = Lines(Trace(a, frames));
    ASSERT_EQ(part.size(), frames.size() + 1);
    for (size_t i = 0; i < frames.size(); ++i) {
      EXPECT_EQ(part[i + 1], full[static_cast<size_t>(frames[i]) + 1]) << frames[i];
    }
  }
}

TEST(Trace, CellsFormatNumbersWithSixDecimalsAndNoNegativeZero) {
  TraceCells cells;
  cells.Number(1.0 / 3.0);
  cells.Number(-0.0);
  cells.Number(-0.0000004);
  cells.Number(-2.5);
  cells.Integer(-7);
  cells.Word("trot");
  EXPECT_EQ(cells.text(), "0.333333,0.000000,0.000000,-2.500000,-7,trot");
  EXPECT_EQ(cells.size(), 6u);
}

TEST(Trace, LaterStagesAppendAColumnGroupWithoutChangingEarlierColumns) {
  const Animation a = Animation::Load(testing::DemoScript());
  std::vector<TraceColumnGroup> groups = TraceColumns(a);
  groups.push_back({{"extra_a", "extra_b"}, [](const TraceFrame& f, TraceCells& c) {
                      c.Integer(f.frame * 2);
                      c.Word("x");
                    }});
  std::ostringstream with_extra;
  WriteTrace(a, groups, {3, 4}, with_extra);
  const std::vector<std::string> plain = Lines(Trace(a, {3, 4}));
  const std::vector<std::string> extra = Lines(with_extra.str());
  EXPECT_EQ(extra[0], plain[0] + ",extra_a,extra_b");
  EXPECT_EQ(extra[1], plain[1] + ",6,x");
  EXPECT_EQ(extra[2], plain[2] + ",8,x");
}

TEST(Animation, RefusesASpeedAboveTheDogsTopSpeedAtTheKey) {
  // The demo's gallop key, 11.5 s at 6.5 m/s, asked at 9.5 m/s: reported at
  // that key's speed, where the demo file has it.
  Script s = testing::DemoScript();
  ASSERT_EQ(s.keys[7].speed_mps, 6.5);
  s.keys[7].speed_mps = 9.5;
  const std::string at = fmt::format("{}:{}:{}", s.path, s.keys[7].speed_at.line, s.keys[7].speed_at.column);
  try {
    Animation::Load(s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              at + ": speed 9.5 m/s is above the dog's top speed 9 m/s (set at " +
                  DefaultDogPath() + ":" +
                  std::to_string(Animation::Load(testing::DemoScript()).timeline().params().top_speed_loc.line) +
                  ")");
  }
}

TEST(Animation, LoadsTheDogTheScriptNames) {
  testing::TempDir dir;
  std::string text = testing::ReadAll(DefaultDogPath());
  const std::string from = "top_speed_mps 9.0";
  text.replace(text.find(from), from.size(), "top_speed_mps 8.5");
  Script s = testing::DemoScript();
  // The dog's leg-cycle data sits beside it.
  dir.Write("leg-cycles.txt", testing::ReadAll(DOGWALK_SOURCE_DIR "/scenes/dogs/leg-cycles.txt"));
  s.dog_path = {dir.Write("slow.dog", text), {}, true};
  const Animation a = Animation::Load(s);
  EXPECT_EQ(a.timeline().params().top_speed_mps, 8.5);
  // A broken dog file is reported with its position.
  s.dog_path = {dir.Write("bad.dog", "[gait walk]\nswing_s x\n"), {}, true};
  try {
    Animation::Load(s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().front().Format(),
              (dir.path() / "bad.dog").string() + ":2:9: 'swing_s' must be a number, got 'x'");
  }
}

TEST(Animation, PoseIsTheBodyModelsPoseAtTheFramesTime) {
  const Animation a = Animation::Load(testing::DemoScript());
  EXPECT_EQ(a.skeleton().joints.size(), a.body().skeleton().joints.size());
  for (long long frame : {0LL, 100LL, 333LL}) {
    const Pose p = a.PoseAt(frame);
    const Pose q = a.body().PoseAt(a.timeline(), a.speed(), a.track(), a.FrameTimeS(frame));
    ASSERT_EQ(p.world_m.size(), a.skeleton().joints.size());
    EXPECT_EQ(p.world_m, q.world_m);
  }
}

}  // namespace
}  // namespace dogwalk
