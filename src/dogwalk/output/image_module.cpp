#include "dogwalk/output/image_module.h"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "dogwalk/common/diagnostic.h"
#include "dogwalk/output/oiio_module_abi.h"

// Compiled in for this file only (CMakeLists.txt).
#ifndef DOGWALK_INSTALLED_MODULE_FROM_BIN
#error "DOGWALK_INSTALLED_MODULE_FROM_BIN must be defined by the build"
#endif

namespace dogwalk {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> Candidates() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const fs::path dir = exe.parent_path();
  return {(dir / kImageModuleName).string(),
          (dir / DOGWALK_INSTALLED_MODULE_FROM_BIN / kImageModuleName).lexically_normal().string()};
}

struct Loaded {
  WriteFootfallDiagramFn write_footfall_diagram = nullptr;
  std::string error;  // why it could not be loaded
};

const Loaded& Module() {
  static Loaded loaded;
  static std::once_flag once;
  std::call_once(once, [] {
    std::string why;
    for (const std::string& path : Candidates()) {
      std::error_code ec;
      if (!fs::exists(path, ec)) continue;
      void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        why = dlerror();
        break;
      }
      auto fn = reinterpret_cast<WriteFootfallDiagramFn>(dlsym(handle, kWriteFootfallDiagramSymbol));
      if (!fn) {
        why = fmt::format("{} has no {}", path, kWriteFootfallDiagramSymbol);
        break;
      }
      loaded.write_footfall_diagram = fn;
      return;
    }
    loaded.error = why.empty() ? fmt::format("it is not in {}", ImageModuleSearchPath()) : why;
  });
  return loaded;
}

}  // namespace

std::string ImageModuleSearchPath() {
  std::string out;
  for (const std::string& c : Candidates()) out += (out.empty() ? "" : ", ") + c;
  return out.empty() ? "nowhere (the executable's folder is unknown)" : out;
}

void WriteFootfallDiagramWithModule(const GaitTimeline& timeline,
                                    const FootfallDiagramOptions& options,
                                    const std::string& path, const OutputRules& rules) {
  const Loaded& m = Module();
  if (!m.write_footfall_diagram) {
    throw OutputError(fmt::format("cannot write {}: cannot load {}, which draws diagrams through "
                                  "OpenImageIO: {}",
                                  path == "-" ? "standard output" : path, kImageModuleName, m.error));
  }
  m.write_footfall_diagram(timeline, options, path, rules);
}

}  // namespace dogwalk
