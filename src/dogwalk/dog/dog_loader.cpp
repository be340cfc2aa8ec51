#include "dogwalk/dog/dog_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <vector>

#include <fmt/format.h>

#include "dogwalk/common/number.h"
#include "dogwalk/dog/dog_file.h"

namespace dogwalk {
namespace {

constexpr Gait kMovingGaitList[] = {Gait::kWalk, Gait::kTrot, Gait::kGallop};
constexpr const char* kGaitWords[kMovingGaits] = {"walk", "trot", "gallop"};
constexpr const char* kLegWords[2] = {"fore", "hind"};
constexpr const char* kSegmentWords[kLegSegments] = {"upper", "middle", "lower"};

using Schema = std::map<std::string, std::vector<std::string>>;  // section -> its keys

// Every key of a dog file, by section (docs/dog-format.md).
const Schema& DogSchema() {
  static const Schema schema = [] {
    Schema s;
    for (const char* g : kGaitWords) {
      s[fmt::format("gait {}", g)] = {"swing_s", "stance_s", "reference_speed_mps",
                                      "stance_speed_exponent", "speed_band_mps", "lift_off_phase"};
    }
    s["gait choice"] = {"walk_to_trot_froude", "trot_to_walk_froude", "trot_to_gallop_froude",
                        "gallop_to_trot_froude", "start_speed_mps", "stop_speed_mps",
                        "top_speed_mps", "min_stance_s", "steady_travel_fraction",
                        "travel_height_fraction"};
    s["skeleton"] = {"humerus_m", "radius_m", "metacarpus_m", "femur_m", "tibia_m",
                     "metatarsus_m", "scapula_m", "scapula_deg", "scapula_pivot", "pelvis_to_spine_m", "spine_to_withers_m",
                     "neck_m", "muzzle_m", "withers_height_m", "shoulder_height_m",
                     "hip_height_m", "shoulder_half_width_m", "hip_half_width_m",
                     "tail_base_back_m", "tail_base_up_m", "tail_segment_m",
                     "pelvis_length_m", "pelvis_deg", "sternum_depth_m", "jaw_m", "ear_m"};
    s["curves"] = {"file"};
    s["turn"] = {"friction", "min_radius_m"};
    s["stand"] = {"fore_deg", "hind_deg", "blend_s"};
    s["body"] = {"weight_on_fore", "leg_stiffness", "leg_damping", "pitch_gyration_m", "pivot_above_com_m", "pitch_hold_hz", "height_hold_hz",
                 "fore_girdle_ride", "hind_girdle_ride", "max_elbow_deg", "max_stifle_deg", "fore_clearance_m",
                 "hind_clearance_m", "arch_per_gather_deg_per_m",
                 "max_arch_deg", "spine_bend_share", "neck_deg", "skull_deg",
                 "head_steadiness", "nod_hz", "nod_damping", "nod_gain",
                 "tail_carriage_deg", "tail_curl_deg", "tail_hz", "tail_damping",
                 "carriage_s"};
    s["hull"] = {"rump_m", "croup_m", "loin_m", "ribs_m", "chest_m", "withers_m", "breast_m",
                 "rump_behind_m", "breast_ahead_m", "neck_radius_m", "occiput_m", "skull_m",
                 "stop_m", "nose_m", "occiput_behind_m", "stop_along",
                 "fore_leg_radius_m", "hind_leg_radius_m", "tail_radius_m", "ring_segments"};
    return s;
  }();
  return schema;
}

// Every key of a leg-cycle file, by section.
const Schema& CycleSchema() {
  static const Schema schema = [] {
    Schema s;
    std::vector<std::string> keys = {"swing_s", "stance_s"};
    for (const char* segment : kSegmentWords) {
      keys.push_back(fmt::format("swing_{}_deg", segment));
      keys.push_back(fmt::format("stance_{}_deg", segment));
    }
    for (const char* g : kGaitWords) {
      s[fmt::format("cycle {} hind", g)] = keys;
      std::vector<std::string> fore = keys;
      fore.push_back("swing_shoulder_deg");
      fore.push_back("stance_shoulder_deg");
      s[fmt::format("cycle {} fore", g)] = fore;
    }
    return s;
  }();
  return schema;
}

// "unknown key" for every entry its section's list lacks, in file order.
void CheckKnownKeys(const DogFile& file, const Schema& schema, DiagnosticList& errors) {
  for (const std::string& section : file.SectionsWithPrefix("")) {
    const auto known = schema.find(section);
    for (const DogEntry& e : file.Entries(section)) {
      if (known != schema.end() &&
          std::find(known->second.begin(), known->second.end(), e.key) != known->second.end()) {
        continue;
      }
      errors.Add(e.loc, fmt::format("unknown key '{}' in section '[{}]'", ShortenedWord(e.key),
                                    ShortenedWord(section)));
    }
  }
}

DogSourceMap SourceMapOf(const DogFile& file) {
  DogSourceMap map;
  map.path = file.path();
  for (const std::string& section : file.SectionsWithPrefix("")) {
    map.sections[section] = file.SectionLoc(section);
    for (const DogEntry& e : file.Entries(section)) {
      DogSourceMap::Key& key = map.keys[{section, e.key}];
      key.loc = e.loc;
      for (const DogToken& t : e.values) key.values.push_back(t.loc);
    }
  }
  return map;
}

RawGaitTiming ReadTiming(const DogFile& dog, const std::string& s, DiagnosticList& errors) {
  RawGaitTiming t;
  t.swing_s = dog.Number(s, "swing_s", 0.01, 5.0, errors);
  t.stance_ref_s = dog.Number(s, "stance_s", 0.01, 20.0, errors);
  t.reference_speed_mps = dog.Number(s, "reference_speed_mps", 0.01, 100.0, errors);
  t.stance_speed_exponent = dog.Number(s, "stance_speed_exponent", 0.0, 2.0, errors);
  const std::vector<double> band = dog.Numbers(s, "speed_band_mps", 2, 0.0, 100.0, errors);
  t.band_min_mps = band[0];
  t.band_max_mps = band[1];
  const std::vector<double> phases =
      dog.Numbers(s, "lift_off_phase", kLegCount, 0.0, 0.999999, errors);
  std::copy(phases.begin(), phases.end(), t.lift_off_phase.begin());
  return t;
}

void ReadGait(const DogFile& dog, RawGait& p, DiagnosticList& errors) {
  for (Gait g : kMovingGaitList) {
    const std::string s = fmt::format("gait {}", GaitName(g));
    if (!dog.HasSection(s)) {
      errors.Add({dog.path(), 0, 0}, fmt::format("the dog definition needs a '[{}]' section", s));
      continue;
    }
    p.timing[static_cast<int>(g)] = ReadTiming(dog, s, errors);
  }
  for (const std::string& s : dog.SectionsWithPrefix("gait ")) {
    if (s != "gait walk" && s != "gait trot" && s != "gait gallop" && s != "gait choice") {
      errors.Add(dog.SectionLoc(s),
                 fmt::format("unknown section '[{}]', expected '[gait walk]', '[gait trot]', "
                             "'[gait gallop]' or '[gait choice]'", s));
    }
  }
  const std::string c = "gait choice";
  if (!dog.HasSection(c)) {
    errors.Add({dog.path(), 0, 0}, "the dog definition needs a '[gait choice]' section");
    return;
  }
  p.choice.walk_to_trot_froude = dog.Number(c, "walk_to_trot_froude", 0.01, 100.0, errors);
  p.choice.trot_to_walk_froude = dog.Number(c, "trot_to_walk_froude", 0.01, 100.0, errors);
  p.choice.trot_to_gallop_froude = dog.Number(c, "trot_to_gallop_froude", 0.01, 100.0, errors);
  p.choice.gallop_to_trot_froude = dog.Number(c, "gallop_to_trot_froude", 0.01, 100.0, errors);
  p.choice.start_speed_mps = dog.Number(c, "start_speed_mps", 0.001, 10.0, errors);
  p.choice.stop_speed_mps = dog.Number(c, "stop_speed_mps", 0.0, 10.0, errors);
  p.choice.top_speed_mps = dog.Number(c, "top_speed_mps", 0.1, 100.0, errors);
  p.choice.min_stance_s = dog.Number(c, "min_stance_s", 0.001, 1.0, errors);
  p.steady_travel_fraction = dog.Number(c, "steady_travel_fraction", 0.1, 1.0, errors);
  p.travel_height_fraction = dog.Number(c, "travel_height_fraction", 0.5, 1.0, errors);
}

void ReadSkeleton(const DogFile& file, SkeletonProportions& p, DiagnosticList& errors) {
  const std::string s = "skeleton";
  auto len = [&](const char* key, double& v) { v = file.NumberOr(s, key, v, 0.001, 5.0, errors); };
  len("humerus_m", p.leg_m[0][0]);
  len("radius_m", p.leg_m[0][1]);
  len("metacarpus_m", p.leg_m[0][2]);
  len("femur_m", p.leg_m[1][0]);
  len("tibia_m", p.leg_m[1][1]);
  len("metatarsus_m", p.leg_m[1][2]);
  len("scapula_m", p.scapula_m);
  p.scapula_deg = file.NumberOr(s, "scapula_deg", p.scapula_deg, 0, 80, errors);
  p.scapula_pivot = file.NumberOr(s, "scapula_pivot", p.scapula_pivot, 0, 0.9, errors);
  len("pelvis_to_spine_m", p.pelvis_to_spine_m);
  len("spine_to_withers_m", p.spine_to_withers_m);
  len("neck_m", p.neck_m);
  len("muzzle_m", p.muzzle_m);
  len("withers_height_m", p.withers_height_m);
  len("shoulder_height_m", p.shoulder_height_m);
  len("hip_height_m", p.hip_height_m);
  len("shoulder_half_width_m", p.shoulder_half_width_m);
  len("hip_half_width_m", p.hip_half_width_m);
  p.tail_base_back_m = file.NumberOr(s, "tail_base_back_m", p.tail_base_back_m, -1, 1, errors);
  p.tail_base_up_m = file.NumberOr(s, "tail_base_up_m", p.tail_base_up_m, -1, 1, errors);
  len("tail_segment_m", p.tail_segment_m);
  len("pelvis_length_m", p.pelvis_length_m);
  p.pelvis_deg = file.NumberOr(s, "pelvis_deg", p.pelvis_deg, -60, 80, errors);
  len("sternum_depth_m", p.sternum_depth_m);
  if (file.Find(s, "jaw_m") != nullptr) {
    const std::vector<double> jaw = file.Numbers(s, "jaw_m", 2, 0, 1, errors);
    for (size_t k = 0; k < 2 && k < jaw.size(); ++k) p.jaw_m[k] = jaw[k];
  }
  p.ear_m = file.NumberOr(s, "ear_m", p.ear_m, 0, 1, errors);
}

void ReadBody(const DogFile& file, BodyParams& b, DiagnosticList& errors) {
  if (file.HasSection("stand")) {
    const std::vector<double> f = file.Numbers("stand", "fore_deg", 3, -170, 170, errors);
    const std::vector<double> h = file.Numbers("stand", "hind_deg", 3, -170, 170, errors);
    for (int k = 0; k < 3; ++k) {
      b.stand_deg[0][k] = f[k];
      b.stand_deg[1][k] = h[k];
    }
    b.stand_blend_s = file.NumberOr("stand", "blend_s", b.stand_blend_s, 0.01, 5, errors);
  }
  const std::string s = "body";
  auto three = [&](const char* key, std::array<double, 3>& v, double lo, double hi) {
    if (file.Find(s, key) == nullptr) return;
    const std::vector<double> t = file.Numbers(s, key, 3, lo, hi, errors);
    for (int k = 0; k < 3 && k < static_cast<int>(t.size()); ++k) v[k] = t[k];
  };
  b.weight_on_fore = file.NumberOr(s, "weight_on_fore", b.weight_on_fore, 0.2, 0.8, errors);
  b.leg_stiffness = file.NumberOr(s, "leg_stiffness", b.leg_stiffness, 2, 50, errors);
  b.leg_damping = file.NumberOr(s, "leg_damping", b.leg_damping, 0, 2, errors);
  b.pitch_gyration_m = file.NumberOr(s, "pitch_gyration_m", b.pitch_gyration_m, 0.01, 2, errors);
  b.pivot_above_com_m = file.NumberOr(s, "pivot_above_com_m", b.pivot_above_com_m, -0.5, 1, errors);
  b.pitch_hold_hz = file.NumberOr(s, "pitch_hold_hz", b.pitch_hold_hz, 0, 20, errors);
  b.height_hold_hz = file.NumberOr(s, "height_hold_hz", b.height_hold_hz, 0, 20, errors);
  b.max_elbow_deg = file.NumberOr(s, "max_elbow_deg", b.max_elbow_deg, 100, 179, errors);
  b.max_stifle_deg = file.NumberOr(s, "max_stifle_deg", b.max_stifle_deg, 100, 179, errors);
  three("fore_girdle_ride", b.fore_girdle_ride, 0, 2);
  three("hind_girdle_ride", b.hind_girdle_ride, 0, 2);
  three("fore_clearance_m", b.fore_clearance_m, 0.005, 0.5);
  three("hind_clearance_m", b.hind_clearance_m, 0.005, 0.5);
  b.arch_per_gather_deg_per_m =
      file.NumberOr(s, "arch_per_gather_deg_per_m", b.arch_per_gather_deg_per_m, -500, 500, errors);
  b.max_arch_deg = file.NumberOr(s, "max_arch_deg", b.max_arch_deg, 0, 45, errors);
  three("spine_bend_share", b.spine_bend_share, 0, 1);
  three("neck_deg", b.neck_deg, -30, 89);
  b.skull_deg = file.NumberOr(s, "skull_deg", b.skull_deg, -89, 60, errors);
  b.head_steadiness = file.NumberOr(s, "head_steadiness", b.head_steadiness, 0, 1, errors);
  b.nod_hz = file.NumberOr(s, "nod_hz", b.nod_hz, 0.2, 20, errors);
  b.nod_damping = file.NumberOr(s, "nod_damping", b.nod_damping, 0.01, 5, errors);
  b.nod_gain = file.NumberOr(s, "nod_gain", b.nod_gain, 0, 1, errors);
  three("tail_carriage_deg", b.tail_carriage_deg, -120, 120);
  b.tail_curl_deg = file.NumberOr(s, "tail_curl_deg", b.tail_curl_deg, -45, 45, errors);
  b.tail_hz = file.NumberOr(s, "tail_hz", b.tail_hz, 0.2, 20, errors);
  b.tail_damping = file.NumberOr(s, "tail_damping", b.tail_damping, 0.01, 5, errors);
  b.carriage_s = file.NumberOr(s, "carriage_s", b.carriage_s, 0.01, 5, errors);
}

void ReadHull(const DogFile& file, HullParams& h, DiagnosticList& errors) {
  const std::string s = "hull";
  auto numbers = [&](const char* key, double* v, size_t n, double lo, double hi) {
    if (file.Find(s, key) == nullptr) return;
    const std::vector<double> t = file.Numbers(s, key, n, lo, hi, errors);
    for (size_t k = 0; k < n && k < t.size(); ++k) v[k] = t[k];
  };
  auto section = [&](const char* key, HullSection& sec) {
    const DogEntry* e = file.Find(s, key);
    if (e == nullptr) return;
    const size_t before = errors.size();
    const std::vector<double> t = file.Numbers(s, key, 3, -1, 1, errors);
    if (errors.size() != before || t.size() != 3) return;
    // A zero or negative size would fold the hull inside out.
    if (!(t[0] > 0 && t[1] > 0)) {
      errors.Add(e->loc, fmt::format("'{}' needs a positive half width and half height, got {} {}",
                                     key, t[0], t[1]));
      return;
    }
    sec = {t[0], t[1], t[2]};
  };
  section("rump_m", h.rump);
  section("croup_m", h.croup);
  section("loin_m", h.loin);
  section("ribs_m", h.ribs);
  section("chest_m", h.chest);
  section("withers_m", h.withers);
  section("breast_m", h.breast);
  section("occiput_m", h.occiput);
  section("skull_m", h.skull);
  section("stop_m", h.stop);
  section("nose_m", h.nose);
  h.rump_behind_m = file.NumberOr(s, "rump_behind_m", h.rump_behind_m, 0, 1, errors);
  h.breast_ahead_m = file.NumberOr(s, "breast_ahead_m", h.breast_ahead_m, 0, 1, errors);
  h.occiput_behind_m = file.NumberOr(s, "occiput_behind_m", h.occiput_behind_m, 0, 1, errors);
  h.stop_along = file.NumberOr(s, "stop_along", h.stop_along, 0.05, 0.95, errors);
  numbers("neck_radius_m", h.neck_radius_m.data(), 2, 0.001, 1);
  numbers("fore_leg_radius_m", h.fore_leg_radius_m.data(), 4, 0.001, 1);
  numbers("hind_leg_radius_m", h.hind_leg_radius_m.data(), 4, 0.001, 1);
  numbers("tail_radius_m", h.tail_radius_m.data(), 2, 0.001, 1);
  const DogEntry* rings = file.Find(s, "ring_segments");
  if (rings != nullptr) {
    const double n = file.Number(s, "ring_segments", 4, 64, errors);
    if (n != std::floor(n) || static_cast<int>(n) % 4 != 0) {
      errors.Add(rings->loc, fmt::format("'ring_segments' must be a multiple of 4 from 4 to 64, "
                                         "got {}", n));
    } else {
      h.ring_segments = static_cast<int>(n);
    }
  }
}

void ReadCurves(const DogFile& file, RawLegCycles& cycles, DiagnosticList& errors) {
  const DogEntry* data = file.Find("curves", "file");
  if (data == nullptr) {
    errors.Add(file.SectionLoc("curves"),
               "section '[curves]' needs 'file', the digitized leg cycles (e.g. leg-cycles.txt)");
    return;
  }
  if (data->values.size() != 1) {
    errors.Add(data->loc, fmt::format("'file' takes 1 path, got {}", data->values.size()));
    return;
  }
  // Relative to the dog file's folder.
  std::filesystem::path path = data->values[0].text;
  if (path.is_relative()) path = std::filesystem::path(file.Folder()) / path;
  try {
    cycles = ReadLegCycles(DogFile::Load(path.string()), errors);
  } catch (const InputError& e) {
    for (const Diagnostic& d : e.diagnostics()) errors.Add(d.loc, d.message);
  }
}

}  // namespace

RawLegCycles ReadLegCycles(const DogFile& file, DiagnosticList& errors) {
  RawLegCycles raw;
  raw.path = file.path();
  for (int g = 0; g < kMovingGaits; ++g) {
    for (int l = 0; l < 2; ++l) {
      const std::string section = fmt::format("cycle {} {}", kGaitWords[g], kLegWords[l]);
      if (!file.HasSection(section)) {
        errors.Add({file.path(), 0, 0},
                   fmt::format("needs a '[{}]' section with that gait's digitized leg cycle", section));
        continue;
      }
      RawLegCycle& c = raw.cycles[g][l];
      c.swing_s = file.Number(section, "swing_s", 0.01, 10, errors);
      c.stance_s = file.Number(section, "stance_s", 0.01, 10, errors);
      for (int s = 0; s < kLegSegments; ++s) {
        for (int phase = 0; phase < 2; ++phase) {
          const std::string key =
              fmt::format("{}_{}_deg", phase == 0 ? "swing" : "stance", kSegmentWords[s]);
          const std::vector<double> v = file.Numbers(section, key, kCycleSamples, -180, 180, errors);
          auto& dst = phase == 0 ? c.swing_deg[s] : c.stance_deg[s];
          for (int i = 0; i < kCycleSamples; ++i) dst[i] = v[i];
        }
      }
      if (l == 0) {
        // The fore leg's shoulder angle (scapula against humerus), which the
        // blade keeps as it turns (docs/motion.md, "Scapula").
        for (int phase = 0; phase < 2; ++phase) {
          const std::vector<double> v = file.Numbers(
              section, phase == 0 ? "swing_shoulder_deg" : "stance_shoulder_deg", kCycleSamples, 30, 180, errors);
          auto& dst = phase == 0 ? c.swing_shoulder_deg : c.stance_shoulder_deg;
          for (int i = 0; i < kCycleSamples; ++i) dst[i] = v[i];
        }
      }
    }
  }
  CheckKnownKeys(file, CycleSchema(), errors);
  return raw;
}

static void ReadTurn(const DogFile& file, TurnLimits& t, DiagnosticList& errors) {
  const std::string s = "turn";
  t.loc = file.HasSection(s) ? file.SectionLoc(s) : FileLoc{file.path(), 0, 0};
  if (!file.HasSection(s)) return;
  t.friction = file.NumberOr(s, "friction", t.friction, 0.05, 3.0, errors);
  if (file.Find(s, "min_radius_m") != nullptr) {
    const std::vector<double> r = file.Numbers(s, "min_radius_m", kMovingGaits, 0.05, 100.0, errors);
    for (size_t k = 0; k < r.size() && k < t.min_radius_m.size(); ++k) t.min_radius_m[k] = r[k];
  }
}

double TurnLimits::MinRadiusM(Gait gait, double speed_mps) const {
  const int g = gait == Gait::kStand ? 0 : static_cast<int>(gait) - (kGaitCount - kMovingGaits);
  return std::max(min_radius_m[std::clamp(g, 0, kMovingGaits - 1)],
                  speed_mps * speed_mps / (friction * 9.81));
}

RawDog ReadRawDog(const DogFile& file, DiagnosticList& errors, unsigned which) {
  RawDog raw;
  raw.source = SourceMapOf(file);
  if (which & kGaitSections) ReadGait(file, raw.gait, errors);
  if (which & kSkeletonSection) ReadSkeleton(file, raw.skeleton, errors);
  if (which & kBodySections) ReadBody(file, raw.body, errors);
  if (which & kCurvesSection) ReadCurves(file, raw.cycles, errors);
  if (which & kHullSection) ReadHull(file, raw.hull, errors);
  ReadTurn(file, raw.turn, errors);
  CheckKnownKeys(file, DogSchema(), errors);
  return raw;
}

RawDog LoadRawDog(const std::string& path) {
  const DogFile file = DogFile::Load(path);
  DiagnosticList errors;
  RawDog raw = ReadRawDog(file, errors);
  errors.ThrowIfAny();
  return raw;
}

}  // namespace dogwalk
