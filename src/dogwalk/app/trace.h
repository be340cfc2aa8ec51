// The per-frame CSV trace (`dogwalk trace`, docs/trace-format.md): one header
// line, then one row per frame. Columns come in groups so later stages add
// their own (joint positions) by appending a group, without touching the
// writer or the gait columns.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "dogwalk/gait/gait.h"

namespace dogwalk {

class Animation;

// What a column group sees for one frame.
struct TraceFrame {
  const Animation& animation;
  long long frame = 0;
  const GaitSample& gait;  // animation.GaitAt(frame), evaluated once per row
};

// Appends one row's cells with the trace's fixed formatting.
class TraceCells {
 public:
  void Integer(long long value);
  // Fixed 6 decimals ("%.6f"); -0 and values that round to -0 print as 0.000000.
  void Number(double value);
  void Word(std::string_view word);  // must not hold ',', '"' or a line break
  size_t size() const { return count_; }
  const std::string& text() const { return text_; }
  void Clear();

 private:
  void Separate();
  std::string text_;
  size_t count_ = 0;
};

// A group of columns: their names and a function that appends exactly
// names.size() cells for a frame.
struct TraceColumnGroup {
  std::vector<std::string> names;
  std::function<void(const TraceFrame&, TraceCells&)> write;
};

// frame,time_s,speed_mps,gait,connecting.
TraceColumnGroup GaitColumns();
// L_phase,L_stance for L in LF, RF, LH, RH.
TraceColumnGroup LegColumns();
// NAME_x,NAME_y,NAME_z (world metres) for every joint of the posed skeleton:
// LF_j0..LF_j3, RF_*, LH_*, RH_* (j3 = paw), then pelvis, withers, head,
// tail_tip, then the other joints in skeleton order (trace_joints.cpp).
TraceColumnGroup JointColumns(const Animation& animation);
// Every group `dogwalk trace` writes, in order. Later stages append theirs here.
std::vector<TraceColumnGroup> TraceColumns(const Animation& animation);

// Writes the header and one row per frame (frames as given, e.g. from
// ParseFrameSelection). A row depends only on its frame. Throws OutputError
// if the stream fails.
void WriteTrace(const Animation& animation, const std::vector<long long>& frames,
                std::ostream& out);
void WriteTrace(const Animation& animation, const std::vector<TraceColumnGroup>& groups,
                const std::vector<long long>& frames, std::ostream& out);

}  // namespace dogwalk
