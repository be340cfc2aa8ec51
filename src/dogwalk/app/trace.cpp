#include "dogwalk/app/trace.h"

#include <fmt/format.h>

#include "dogwalk/app/animation.h"
#include "dogwalk/common/interrupt.h"
#include "dogwalk/common/check.h"
#include "dogwalk/common/diagnostic.h"

namespace dogwalk {

void TraceCells::Separate() {
  if (count_ > 0) text_ += ',';
  ++count_;
}

void TraceCells::Integer(long long value) {
  Separate();
  fmt::format_to(std::back_inserter(text_), "{}", value);
}

void TraceCells::Number(double value) {
  Separate();
  std::string cell = fmt::format("{:.6f}", value);
  if (cell == "-0.000000") cell = "0.000000";
  text_ += cell;
}

void TraceCells::Word(std::string_view word) {
  DOGWALK_CHECK(word.find_first_of(",\"\r\n") == std::string_view::npos);
  Separate();
  text_ += word;
}

void TraceCells::Clear() {
  text_.clear();
  count_ = 0;
}

TraceColumnGroup GaitColumns() {
  return {{"frame", "time_s", "speed_mps", "gait", "connecting"},
          [](const TraceFrame& f, TraceCells& cells) {
            cells.Integer(f.frame);
            cells.Number(f.gait.time_s);
            cells.Number(f.gait.speed_mps);
            cells.Word(GaitName(f.gait.gait));
            cells.Integer(f.gait.connecting ? 1 : 0);
          }};
}

TraceColumnGroup LegColumns() {
  TraceColumnGroup group;
  for (int i = 0; i < kLegCount; ++i) {
    const std::string leg(LegName(static_cast<Leg>(i)));
    group.names.push_back(leg + "_phase");
    group.names.push_back(leg + "_stance");
  }
  group.write = [](const TraceFrame& f, TraceCells& cells) {
    for (const LegState& leg : f.gait.legs) {
      cells.Number(leg.phase);
      cells.Integer(leg.stance ? 1 : 0);
    }
  };
  return group;
}

// A turning script's root on its path (motion/path.h), after the joints; a
// straight script has none, so its trace is as before turning existed.
TraceColumnGroup PathColumns() {
  return {{"root_x", "root_z", "heading_deg"}, [](const TraceFrame& f, TraceCells& cells) {
            const PathPlace p = f.animation.PlaceAt(f.frame);
            cells.Number(p.x_m);
            cells.Number(p.z_m);
            cells.Number(p.heading_rad * 180 / 3.14159265358979323846);
          }};
}

std::vector<TraceColumnGroup> TraceColumns(const Animation& animation) {
  if (animation.Turns()) return {GaitColumns(), LegColumns(), JointColumns(animation), PathColumns()};
  return {GaitColumns(), LegColumns(), JointColumns(animation)};
}

void WriteTrace(const Animation& animation, const std::vector<long long>& frames,
                std::ostream& out) {
  WriteTrace(animation, TraceColumns(animation), frames, out);
}

void WriteTrace(const Animation& animation, const std::vector<TraceColumnGroup>& groups,
                const std::vector<long long>& frames, std::ostream& out) {
  std::string header;
  for (const TraceColumnGroup& g : groups) {
    for (const std::string& name : g.names) header += (header.empty() ? "" : ",") + name;
  }
  out << header << '\n';
  TraceCells cells;
  for (const long long frame : frames) {
    ThrowIfInterrupted();  // a row at a time: SIGINT leaves no partial trace
    const GaitSample gait = animation.GaitAt(frame);
    const TraceFrame f{animation, frame, gait};
    cells.Clear();
    for (const TraceColumnGroup& g : groups) {
      const size_t before = cells.size();
      g.write(f, cells);
      DOGWALK_CHECK_EQ(cells.size() - before, g.names.size());
    }
    out << cells.text() << '\n';
  }
  out.flush();
  if (!out) throw OutputError("could not write the trace");
}

}  // namespace dogwalk
