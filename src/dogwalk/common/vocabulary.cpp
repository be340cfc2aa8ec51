#include "dogwalk/common/vocabulary.h"

namespace dogwalk {

std::string_view GaitName(Gait gait) {
  switch (gait) {
    case Gait::kStand: return "stand";
    case Gait::kWalk: return "walk";
    case Gait::kTrot: return "trot";
    case Gait::kGallop: return "gallop";
  }
  return "?";
}

std::string_view LegName(Leg leg) {
  switch (leg) {
    case Leg::kLF: return "LF";
    case Leg::kRF: return "RF";
    case Leg::kLH: return "LH";
    case Leg::kRH: return "RH";
  }
  return "?";
}

std::string_view CameraName(CameraKind camera) {
  switch (camera) {
    case CameraKind::kFollow: return "follow";
    case CameraKind::kFixed: return "fixed";
    case CameraKind::kThreeQuarter: return "three-quarter";
    case CameraKind::kFront: return "front";
  }
  return "?";
}

bool CameraKindFromName(std::string_view name, CameraKind* camera) {
  for (int k = 0; k < kCameraKindCount; ++k) {
    const auto kind = static_cast<CameraKind>(k);
    if (name == CameraName(kind)) {
      *camera = kind;
      return true;
    }
  }
  return false;
}

bool DrawStyleFromName(std::string_view name, DrawStyle* style) {
  if (name == "hull") {
    *style = DrawStyle::kHull;
  } else if (name == "skeleton") {
    *style = DrawStyle::kSkeleton;
  } else if (name == "both") {
    *style = DrawStyle::kBoth;
  } else {
    return false;
  }
  return true;
}

}  // namespace dogwalk
