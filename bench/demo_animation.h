// The demo as users get it (scenes/demo.txt, the default dog), loaded once,
// for the benchmarks that evaluate or paint real frames.
#pragma once

#include <string>

#include "dogwalk/app/animation.h"
#include "dogwalk/common/text_file.h"
#include "dogwalk/script/script.h"

namespace dogwalk {

inline const Animation& DemoAnimation() {
  static const Animation a = [] {
    const std::string path = DOGWALK_SOURCE_DIR "/scenes/demo.txt";
    return Animation::Load(ParseScript(ReadTextFile(path), path));
  }();
  return a;
}

}  // namespace dogwalk
