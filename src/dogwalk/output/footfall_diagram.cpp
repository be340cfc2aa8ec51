#include "dogwalk/output/footfall_diagram.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "dogwalk/common/atomic_file.h"
#include "dogwalk/common/check.h"
#include "dogwalk/common/diagnostic.h"
#include "dogwalk/common/interrupt.h"
#include "dogwalk/gait/gait_timeline.h"
#include "dogwalk/output/atomic_file_proxy.h"
#include "dogwalk/output/srgb.h"
#include "dogwalk/output/text.h"
#include "dogwalk/render/image.h"
#include "dogwalk/render/raster.h"

namespace dogwalk {
namespace {

using Color = std::array<float, 3>;

// Layout, pixels.
constexpr int kMarginLeft = 64;
constexpr int kMarginRight = 28;
constexpr int kBarsTop = 70;
constexpr int kRowHeight = 40;
constexpr int kBarInset = 7;  // space above and below each stance bar in its row
constexpr int kNamesHeight = 26;
constexpr int kConnectingNamesHeight = 20;
constexpr int kSpeedHeight = 84;
constexpr int kAxisGap = 14;
constexpr int kHeight = 470;
constexpr int kTurnHeight = 72;  // the turn strip and its gap, turning scripts only
constexpr int kTurnGap = 22;

// Colours: stance bars near black as in Hildebrand's diagrams, each gait a
// light tint behind them, so bars stay readable.
constexpr Color kWhite{1.0f, 1.0f, 1.0f};
constexpr Color kInk{0.12f, 0.12f, 0.13f};
constexpr Color kGrid{0.80f, 0.80f, 0.80f};
constexpr Color kBoundary{0.55f, 0.55f, 0.55f};
constexpr Color kSpeedLine{0.10f, 0.32f, 0.75f};
constexpr Color kMuted{0.35f, 0.35f, 0.35f};
constexpr Color kTurnLeft{0.16f, 0.55f, 0.50f};   // a left turn, above the strip's zero
constexpr Color kTurnRight{0.80f, 0.40f, 0.16f};  // a right turn, below it

Color Tint(Gait gait) {
  switch (gait) {
    case Gait::kStand: return {0.90f, 0.90f, 0.90f};
    case Gait::kWalk: return {0.80f, 0.92f, 0.80f};
    case Gait::kTrot: return {0.80f, 0.87f, 0.97f};
    case Gait::kGallop: return {0.98f, 0.86f, 0.74f};
  }
  return kWhite;
}

enum class Align { kLeft, kCenter, kRight };

// The diagram's drawing surface: a frame Image drawn with the renderer's own
// primitives (render/raster.h) and the HUD's text (output/text.h), so the
// frames and the diagram share one rasterizer. Colours are given as sRGB
// values (what the image shows) and drawn in linear light like a frame.
class Canvas {
 public:
  Canvas(int width, int height, std::string font) : image_(width, height, false), font_(std::move(font)) {
    image_.Clear(Linear(kWhite));
  }

  // Fills columns [x0, x1) of rows [y0, y1).
  void Fill(int x0, int x1, int y0, int y1, const Color& c) { FillBox(image_, x0, y0, x1, y1, Linear(c)); }
  // Fills [x0, x1) with fractional ends: edge columns get their coverage.
  void FillSpan(double x0, double x1, int y0, int y1, const Color& c) {
    FillBox(image_, x0, y0, x1, y1, Linear(c));
  }

  // Diagonal stripes of two colours, 6 px wide: a connecting state.
  void Hatch(int x0, int x1, int y0, int y1, const Color& a, const Color& b) {
    x0 = std::max(x0, 0);
    x1 = std::min(x1, image_.width());
    y0 = std::max(y0, 0);
    y1 = std::min(y1, image_.height());
    const Rgba la = Linear(a), lb = Linear(b);
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) image_.Store(x, y, ((x + y) / 6) % 2 == 0 ? la : lb);
    }
  }

  // An anti-aliased line between pixel centres, width_px wide.
  void Line(int x0, int y0, int x1, int y1, const Color& c, double width_px) {
    DrawLine(image_, {x0 + 0.5, y0 + 0.5}, {x1 + 0.5, y1 + 0.5}, width_px, Linear(c), kNoDepth,
             kNoDepth);
  }

  // Text with `align` around x; y is the baseline. Returns the text width.
  int Text(int x, int y, std::string_view text, int size_px, const Color& c,
           Align align = Align::kLeft) {
    const TextAlign a = align == Align::kLeft     ? TextAlign::kLeft
                        : align == Align::kCenter ? TextAlign::kCenter
                                                  : TextAlign::kRight;
    DrawText(image_, AlignedTextX(text, size_px, x, a, font_.c_str()), y, text, size_px,
             Linear(c), font_.c_str());
    return TextWidth(text, size_px);
  }
  int TextWidth(std::string_view text, int size_px) const {
    return MeasureText(text, size_px, font_.c_str()).width();
  }

  // The image as packed 8-bit sRGB.
  RgbImage Pixels() const {
    RgbImage out;
    out.width = image_.width();
    out.height = image_.height();
    out.rgb.resize(static_cast<size_t>(out.width) * out.height * 3);
    const std::vector<float> rgba = image_.DenseRgba();
    LinearToSrgb8(rgba, out.rgb, 3);
    return out;
  }

 private:
  static Rgba Linear(const Color& c) {
    return {static_cast<float>(SrgbToLinear(c[0])), static_cast<float>(SrgbToLinear(c[1])),
            static_cast<float>(SrgbToLinear(c[2])), 1};
  }
  Image image_;
  std::string font_;
};

// Tick spacing giving at least `min_px` between labels.
double NiceStep(double px_per_unit, double min_px) {
  for (double step : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 30.0, 60.0, 120.0, 300.0, 600.0,
                      1200.0, 1800.0, 3600.0}) {
    if (step * px_per_unit >= min_px) return step;
  }
  return 7200.0;
}

void CheckFont(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw OutputError(fmt::format("the diagram font {} is missing; install the fonts-dejavu-core "
                                  "package (scripts/setup.sh does)",
                                  path));
  }
}

// The turn strip: the rate as columns from the zero row, up for left turns
// and down for right, its scale at the side, and over each turn (a stretch
// of one sign) the heading it turns through, where the label fits.
void DrawTurnStrip(Canvas& canvas, const FootfallLayout& l, const SpeedCurve& turn) {
  const int zero = (l.turn_top_px + l.turn_bottom_px) / 2;
  const int plot_w = l.plot_right_px - l.plot_left_px;
  const auto time_at = [&](int x) { return l.start_s + (l.end_s - l.start_s) * x / plot_w; };
  const double half_px = (l.turn_bottom_px - l.turn_top_px) / 2;
  const double scale_deg = std::round(half_px / l.turn_px_per_radps * 180 / std::numbers::pi);
  for (int y : {l.turn_top_px, l.turn_bottom_px - 1}) {
    canvas.Fill(l.plot_left_px, l.plot_right_px, y, y + 1, kGrid);
  }
  canvas.Text(l.plot_left_px - 8, l.turn_top_px + 4, fmt::format("{:g}", scale_deg), 11, kMuted,
              Align::kRight);
  canvas.Text(l.plot_left_px - 8, l.turn_bottom_px + 3, fmt::format("-{:g}", scale_deg), 11,
              kMuted, Align::kRight);
  canvas.Text(l.plot_left_px - 8, zero + 4, "0", 11, kMuted, Align::kRight);
  canvas.Text(6, l.turn_top_px - 6, "turn (deg/s): left up, right down", 12, kMuted);
  // Column x covers [time_at(x), time_at(x + 1)); it shows the rate at its middle.
  int run_start = 0, run_sign = 0;
  const auto label_run = [&](int x0, int x1, int sign) {
    if (sign == 0) return;
    const double degrees =
        (turn.DistanceAt(time_at(x1)) - turn.DistanceAt(time_at(x0))) * 180 / std::numbers::pi;
    const std::string text =
        fmt::format("{} {:.0f} deg", degrees > 0 ? "left" : "right", std::abs(degrees));
    if (canvas.TextWidth(text, 11) > x1 - x0 - 6) return;
    const int y = sign > 0 ? zero + 13 : zero - 4;  // on the strip's other half
    canvas.Text(l.plot_left_px + (x0 + x1) / 2, y, text, 11, sign > 0 ? kTurnLeft : kTurnRight,
                Align::kCenter);
  };
  for (int x = 0; x < plot_w; ++x) {
    const double rate = turn.SpeedAt(0.5 * (time_at(x) + time_at(x + 1)));
    const int h = static_cast<int>(std::lround(rate * l.turn_px_per_radps));
    if (h > 0) canvas.Fill(l.plot_left_px + x, l.plot_left_px + x + 1, zero - h, zero, kTurnLeft);
    if (h < 0) canvas.Fill(l.plot_left_px + x, l.plot_left_px + x + 1, zero + 1, zero + 1 - h, kTurnRight);
    const int sign = rate > 0 ? 1 : rate < 0 ? -1 : 0;
    if (sign != run_sign) {
      label_run(run_start, x, run_sign);
      run_start = x, run_sign = sign;
    }
  }
  label_run(run_start, plot_w, run_sign);
  canvas.Fill(l.plot_left_px, l.plot_right_px, zero, zero + 1, kBoundary);
}

}  // namespace

double FootfallLayout::XOfTime(double time_s) const {
  return plot_left_px + (time_s - start_s) / (end_s - start_s) * (plot_right_px - plot_left_px);
}

FootfallLayout LayoutFootfallDiagram(const GaitTimeline& timeline,
                                     const FootfallDiagramOptions& options) {
  DOGWALK_CHECK(options.width_px >= 400 && options.width_px <= 20000);
  FootfallLayout l;
  l.width_px = options.width_px;
  l.height_px = kHeight;
  l.plot_left_px = kMarginLeft;
  l.plot_right_px = options.width_px - kMarginRight;
  l.start_s = options.start_s;
  l.end_s = options.end_s < 0 ? timeline.duration_s() : options.end_s;
  if (l.end_s <= l.start_s) l.end_s = l.start_s + 1.0;  // an empty script still gets an axis
  for (int i = 0; i < kLegCount; ++i) {
    l.bar_top_px[i] = kBarsTop + i * kRowHeight + kBarInset;
    l.bar_bottom_px[i] = kBarsTop + (i + 1) * kRowHeight - kBarInset;
  }
  l.names_top_px = kBarsTop + kLegCount * kRowHeight;
  l.speed_top_px = l.names_top_px + kNamesHeight + kConnectingNamesHeight + 16;
  l.speed_bottom_px = l.speed_top_px + kSpeedHeight;
  l.axis_y_px = l.speed_bottom_px + kAxisGap;
  if (options.turn_radps != nullptr) {
    l.turn_top_px = l.speed_bottom_px + kTurnGap;
    l.turn_bottom_px = l.turn_top_px + kTurnHeight - kTurnGap;
    l.axis_y_px = l.turn_bottom_px + kAxisGap;
    l.height_px += kTurnHeight;
    // The largest rate shown fills half the strip, on a scale of whole
    // 30 deg/s steps.
    double top = 0;
    const int plot_w = l.plot_right_px - l.plot_left_px;
    for (int x = 0; x <= plot_w; ++x) {
      top = std::max(top, std::abs(options.turn_radps->SpeedAt(
                              l.start_s + (l.end_s - l.start_s) * x / plot_w)));
    }
    const double step_radps = 30 * std::numbers::pi / 180;
    const double scale_radps = std::max(1.0, std::ceil(top / step_radps - 1e-9)) * step_radps;
    l.turn_px_per_radps = ((l.turn_bottom_px - l.turn_top_px) / 2) / scale_radps;
  }
  return l;
}

RgbImage DrawFootfallDiagram(const GaitTimeline& timeline, const FootfallDiagramOptions& options) {
  CheckFont(options.font_path);
  const FootfallLayout l = LayoutFootfallDiagram(timeline, options);
  Canvas canvas(l.width_px, l.height_px, options.font_path);
  const int band_top = kBarsTop;
  const int band_bottom = l.names_top_px + kNamesHeight + kConnectingNamesHeight;
  auto clip_x = [&](double t) {
    return std::clamp(l.XOfTime(t), static_cast<double>(l.plot_left_px),
                      static_cast<double>(l.plot_right_px));
  };

  // Gait intervals as tinted columns; connecting states striped old/new gait.
  for (const GaitInterval& g : timeline.intervals()) {
    if (g.end_s <= l.start_s || g.start_s >= l.end_s) continue;
    const int x0 = static_cast<int>(std::lround(clip_x(g.start_s)));
    const int x1 = static_cast<int>(std::lround(clip_x(g.end_s)));
    if (g.connecting) {
      canvas.Hatch(x0, x1, band_top, band_bottom, Tint(g.from_gait), Tint(g.gait));
    } else {
      canvas.Fill(x0, x1, band_top, band_bottom, Tint(g.gait));
    }
  }
  // Interval boundaries, under the bars.
  for (const GaitInterval& g : timeline.intervals()) {
    if (g.start_s <= l.start_s || g.start_s >= l.end_s) continue;
    const int x = static_cast<int>(std::lround(clip_x(g.start_s)));
    canvas.Fill(x, x + 1, band_top, band_bottom, kBoundary);
  }
  // Each leg's row: a faint centre line (swing), then its stances as bars.
  for (int i = 0; i < kLegCount; ++i) {
    const int mid = (l.bar_top_px[i] + l.bar_bottom_px[i]) / 2;
    canvas.Fill(l.plot_left_px, l.plot_right_px, mid, mid + 1, kBoundary);
    for (const LegSegment& s : timeline.segments(static_cast<Leg>(i))) {
      if (!s.stance || s.end_s <= l.start_s || s.start_s >= l.end_s) continue;
      canvas.FillSpan(clip_x(s.start_s), clip_x(s.end_s), l.bar_top_px[i], l.bar_bottom_px[i], kInk);
    }
    canvas.Text(l.plot_left_px - 12, mid + 6, LegName(static_cast<Leg>(i)), 16, kInk,
                Align::kRight);
  }
  // Gait names under the bars.
  for (const GaitInterval& g : timeline.intervals()) {
    if (g.end_s <= l.start_s || g.start_s >= l.end_s) continue;
    const double x0 = clip_x(g.start_s);
    const double x1 = clip_x(g.end_s);
    const int centre = static_cast<int>(std::lround(0.5 * (x0 + x1)));
    const double room = x1 - x0 - 6;
    if (!g.connecting) {
      const std::string name(GaitName(g.gait));
      if (canvas.TextWidth(name, 15) <= room) {
        canvas.Text(centre, l.names_top_px + 19, name, 15, kInk, Align::kCenter);
      }
    } else {
      const int y = l.names_top_px + kNamesHeight + 15;
      const std::string full = fmt::format("{}->{}", GaitName(g.from_gait), GaitName(g.gait));
      const std::string brief = fmt::format("->{}", GaitName(g.gait));
      if (canvas.TextWidth(full, 12) <= room) {
        canvas.Text(centre, y, full, 12, kMuted, Align::kCenter);
      } else if (canvas.TextWidth(brief, 12) <= room) {
        canvas.Text(centre, y, brief, 12, kMuted, Align::kCenter);
      }
    }
  }

  // Speed strip: grid, labels and the script's speed curve.
  double top_speed = 0;
  const int plot_w = l.plot_right_px - l.plot_left_px;
  std::vector<double> speed(static_cast<size_t>(plot_w) + 1);
  for (int x = 0; x <= plot_w; ++x) {
    const double t = l.start_s + (l.end_s - l.start_s) * x / plot_w;
    speed[x] = timeline.At(t).speed_mps;
    top_speed = std::max(top_speed, speed[x]);
  }
  const double speed_max = std::max(1.0, std::ceil(top_speed));
  const double speed_px_per_mps = kSpeedHeight / speed_max;
  const double speed_step = NiceStep(speed_px_per_mps, 18);
  for (double v = 0; v <= speed_max + 1e-9; v += speed_step) {
    const int y = l.speed_bottom_px - static_cast<int>(std::lround(v * speed_px_per_mps));
    canvas.Fill(l.plot_left_px, l.plot_right_px, y, y + 1, v == 0 ? kBoundary : kGrid);
    canvas.Text(l.plot_left_px - 8, y + 4, fmt::format("{:g}", v), 11, kMuted,
                Align::kRight);
  }
  canvas.Text(6, l.speed_top_px - 4, "speed (m/s)", 12, kMuted);
  auto speed_y = [&](double v) {
    return l.speed_bottom_px - static_cast<int>(std::lround(v * speed_px_per_mps));
  };
  for (int x = 1; x <= plot_w; ++x) {
    canvas.Line(l.plot_left_px + x - 1, speed_y(speed[x - 1]), l.plot_left_px + x,
                speed_y(speed[x]), kSpeedLine, 1.5);
  }

  if (options.turn_radps != nullptr) DrawTurnStrip(canvas, l, *options.turn_radps);

  // Time axis with labelled ticks.
  canvas.Fill(l.plot_left_px, l.plot_right_px + 1, l.axis_y_px, l.axis_y_px + 1, kInk);
  const double px_per_s = plot_w / (l.end_s - l.start_s);
  const double step = NiceStep(px_per_s, 60);
  for (double t = std::ceil(l.start_s / step - 1e-9) * step; t <= l.end_s + 1e-9; t += step) {
    const int x = static_cast<int>(std::lround(l.XOfTime(t)));
    canvas.Fill(x, x + 1, l.axis_y_px, l.axis_y_px + 6, kInk);
    canvas.Fill(x, x + 1, band_top, band_top + 4, kMuted);
    const double label = std::round(t * 1000) / 1000 + 0.0;  // + 0.0: no "-0"
    canvas.Text(x, l.axis_y_px + 21, fmt::format("{:g}", label == 0 ? 0.0 : label), 13, kInk,
                Align::kCenter);
  }
  canvas.Text((l.plot_left_px + l.plot_right_px) / 2, l.axis_y_px + 44, "time (s)", 14, kInk,
              Align::kCenter);

  // Title and legend.
  canvas.Text(l.plot_left_px, 28, options.title.empty() ? "Footfall diagram"
                                                        : "Footfall diagram: " + options.title,
              18, kInk);
  int x = l.plot_left_px;
  const int legend_y = 54;
  canvas.Fill(x, x + 22, legend_y - 10, legend_y, kInk);
  x += 28 + canvas.Text(x + 28, legend_y, "paw on the ground (stance)", 13, kInk) + 22;
  for (Gait g : {Gait::kStand, Gait::kWalk, Gait::kTrot, Gait::kGallop}) {
    canvas.Fill(x, x + 22, legend_y - 10, legend_y, Tint(g));
    x += 28 + canvas.Text(x + 28, legend_y, GaitName(g), 13, kInk) + 16;
  }
  canvas.Hatch(x + 6, x + 28, legend_y - 10, legend_y, Tint(Gait::kWalk), Tint(Gait::kTrot));
  canvas.Text(x + 34, legend_y, "connecting state (old -> new gait)", 13, kInk);

  return canvas.Pixels();
}

void WriteFootfallDiagram(const GaitTimeline& timeline, const FootfallDiagramOptions& options,
                          const std::string& path, const OutputRules& rules) {
  // Written through checked writes, like the frames (OpenImageIO's PNG
  // writer ignores failed writes: docs/robustness.md). The path is checked
  // before the drawing starts.
  AtomicFile file(path, rules);
  const RgbImage image = DrawFootfallDiagram(timeline, options);
  AtomicFileProxy proxy(file);
  // The extension picks the format; a stream without one ("-", /dev/stdout) gets PNG.
  const std::string format_from =
      std::filesystem::path(path).has_extension() ? path : std::string("diagram.png");
  auto out = OIIO::ImageOutput::create(format_from);
  if (!out || !out->supports("ioproxy")) {
    throw OutputError(fmt::format("cannot write {}: {}", file.name(),
                                  out ? "its format cannot be written through a checked file" : OIIO::geterror()));
  }
  const OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
  if (!out->set_ioproxy(&proxy) || !out->open(format_from, spec) ||
      !out->write_image(OIIO::TypeDesc::UINT8, image.rgb.data()) || !out->close()) {
    throw OutputError(fmt::format("cannot write {}: {}", file.name(), out->geterror()));
  }
  out.reset();  // closed: everything is in the file
  ThrowIfInterrupted();
  file.Commit();
}

}  // namespace dogwalk
