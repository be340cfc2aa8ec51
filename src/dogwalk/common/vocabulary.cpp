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
