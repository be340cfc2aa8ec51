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

}  // namespace dogwalk
