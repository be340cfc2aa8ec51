#include "dogwalk/script/summary.h"

#include "dogwalk/script/speed_curve.h"

#include <algorithm>

#include <fmt/format.h>

namespace dogwalk {
namespace {

constexpr double kKmhPerMps = 3.6;

// Marks values that came from the script rather than the defaults.
std::string Origin(const FileLoc& loc, bool set) {
  return set ? fmt::format("  (line {})", loc.line) : "  (default)";
}

}  // namespace

SummaryRows ScriptSummaryRows(const Script& script) {
  SummaryRows rows;
  rows.emplace_back("script", script.path);
  rows.emplace_back("duration", fmt::format("{} s{}", script.DurationS(),
                                            script.duration_s.set
                                                ? Origin(script.duration_s.loc, true)
                                                : std::string("  (time of the last keyframe)")));
  const long long frames = script.FrameCount();
  rows.emplace_back("frames", fmt::format("{} (0-{}, frame k at t = k / fps)", frames, frames - 1));
  rows.emplace_back("fps", fmt::format("{}{}", script.fps.value,
                                       Origin(script.fps.loc, script.fps.set)));
  rows.emplace_back("size", fmt::format("{}x{}{}", script.width.value, script.height.value,
                                        Origin(script.width.loc, script.width.set)));
  rows.emplace_back("camera", fmt::format("{}{}", CameraName(script.camera.value),
                                          Origin(script.camera.loc, script.camera.set)));
  rows.emplace_back("format", fmt::format("{}{}",
                                          script.format.value == ImageFormat::kExr ? "exr" : "png",
                                          Origin(script.format.loc, script.format.set)));
  rows.emplace_back("output", script.output_pattern.set
                                  ? script.output_pattern.value +
                                        Origin(script.output_pattern.loc, true)
                                  : std::string("(default)"));
  rows.emplace_back("dog", script.dog_path.set
                               ? script.dog_path.value + Origin(script.dog_path.loc, true)
                               : std::string("(default)"));
  rows.emplace_back("hud", fmt::format("{}{}", script.hud.value ? "on" : "off",
                                       Origin(script.hud.loc, script.hud.set)));
  if (script.keys.empty()) {
    rows.emplace_back("speed", "0 m/s (no keyframes: the dog stands)");
  } else {
    double min_mps = script.keys.front().speed_mps;
    double max_mps = min_mps;
    for (const SpeedKey& key : script.keys) {
      min_mps = std::min(min_mps, key.speed_mps);
      max_mps = std::max(max_mps, key.speed_mps);
    }
    // Eased and held segments stay between their keys' speeds, so the keys
    // bound the whole curve.
    rows.emplace_back("speed", fmt::format("{:.4g}-{:.4g} m/s ({:.4g}-{:.4g} km/h)", min_mps,
                                           max_mps, min_mps * kKmhPerMps, max_mps * kKmhPerMps));
  }
  rows.emplace_back("keyframes", fmt::format("{}", script.keys.size()));
  if (!script.turns.empty()) {
    // Only a turning script has this row, so other summaries read as before.
    constexpr double kDeg = 180 / 3.14159265358979323846;
    std::vector<SpeedKey> rate = script.keys;
    for (SpeedKey& k : rate) k.speed_mps = 0;
    double lo = 0, hi = 0;
    for (const TurnKey& t : script.turns) {
      rate[t.key_index].speed_mps = t.rate_radps;
      lo = std::min(lo, t.rate_radps * kDeg), hi = std::max(hi, t.rate_radps * kDeg);
    }
    const double heading_deg = SpeedCurve(rate).DistanceAt(script.DurationS()) * kDeg;
    rows.emplace_back("turn", fmt::format("{:.4g} to {:.4g} deg/s (+ = left) at {} key(s); "
                                          "heading {:.4g} deg at the end",
                                          lo, hi, script.turns.size(), heading_deg));
  }
  return rows;
}

std::string FormatSummary(const SummaryRows& rows) {
  size_t width = 0;
  for (const auto& [label, value] : rows) width = std::max(width, label.size());
  const std::string indent(width + 2, ' ');
  std::string text;
  for (const auto& [label, value] : rows) {
    text += fmt::format("{:<{}}  ", label, width);
    for (char c : value) {
      text += c;
      if (c == '\n') text += indent;
    }
    text += '\n';
  }
  return text;
}

std::string ScriptSummary(const Script& script) { return FormatSummary(ScriptSummaryRows(script)); }

}  // namespace dogwalk
