// libFuzzer target: the dog-definition loader (tokenizer and every stage's
// section reader) must reject or accept any bytes without crashing.
#include <cstddef>
#include <cstdint>
#include <string>

#include "dogwalk/common/diagnostic.h"
#include "dogwalk/common/text_file.h"
#include "dogwalk/dog/dog_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    dogwalk::CheckIsText(text, "fuzz.dog");
    const dogwalk::DogFile file = dogwalk::DogFile::Parse(text, "fuzz.dog");
    dogwalk::DiagnosticList errors;
    file.CheckAllRead(errors);
  } catch (const dogwalk::InputError& e) {
    if (e.diagnostics().empty()) __builtin_trap();
  }
  return 0;
}
