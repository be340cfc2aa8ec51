// libFuzzer target: the speed-script parser must reject or accept any bytes
// without crashing, hanging or tripping a sanitizer (docs/robustness.md).
#include <cstddef>
#include <cstdint>
#include <string>

#include "dogwalk/common/diagnostic.h"
#include "dogwalk/common/text_file.h"
#include "dogwalk/script/script.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    dogwalk::CheckIsText(text, "fuzz.txt");
    const dogwalk::Script script = dogwalk::ParseScript(text, "fuzz.txt");
    // A parsed script must describe a finite, renderable animation.
    if (!(script.DurationS() > 0) || script.FrameCount() < 1) __builtin_trap();
  } catch (const dogwalk::InputError& e) {
    if (e.diagnostics().empty()) __builtin_trap();
  }
  return 0;
}
