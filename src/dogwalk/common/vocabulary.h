// Vocabulary shared by several stages of the pipeline: legs, gaits, camera
// kinds and image formats. Depends on nothing, so any stage may use it without
// including a later one (the layering test, tests/layering_test.cmake).
#pragma once

#include <string_view>

namespace dogwalk {

// The gaits the dog moves in, slowest first (the gait choice steps through
// them in this order).
enum class Gait { kStand, kWalk, kTrot, kGallop };
inline constexpr int kGaitCount = 4;

// Legs in the order used everywhere (trace columns, arrays): left fore, right
// fore, left hind, right hind.
enum class Leg { kLF, kRF, kLH, kRH };
inline constexpr int kLegCount = 4;

std::string_view GaitName(Gait gait);  // "stand", "walk", "trot", "gallop"
std::string_view LegName(Leg leg);     // "LF", "RF", "LH", "RH"
inline bool IsFore(Leg leg) { return leg == Leg::kLF || leg == Leg::kRF; }
inline bool IsLeft(Leg leg) { return leg == Leg::kLF || leg == Leg::kLH; }

// How the camera frames the dog (docs/render.md, "Cameras").
enum class CameraKind { kFollow, kFixed, kThreeQuarter, kFront };
inline constexpr int kCameraKindCount = 4;
// "follow", "fixed", "three-quarter", "front": the names scripts and options use.
std::string_view CameraName(CameraKind camera);
// The kind named `name`; false for any other name.
bool CameraKindFromName(std::string_view name, CameraKind* camera);
// "follow, fixed, three-quarter or front", for error messages.
inline constexpr const char* kCameraNameList = "follow, fixed, three-quarter or front";
// What a frame draws of the dog (docs/render.md, "Styles"): the body hull
// with hidden lines, the skeleton (the paper's view), or both.
enum class DrawStyle { kHull, kSkeleton, kBoth };
// "hull", "skeleton", "both"; false for any other name.
bool DrawStyleFromName(std::string_view name, DrawStyle* style);
// The format frames are written in.
enum class ImageFormat { kPng, kExr };

}  // namespace dogwalk
