// The OpenImageIO module's entry point (oiio_module_abi.h); built into
// dogwalk-oiio.so only (CMakeLists.txt), never into the core.
#include "dogwalk/output/oiio_module_abi.h"

#include <type_traits>

extern "C" __attribute__((visibility("default"))) void dogwalk_oiio_write_footfall_diagram(
    const dogwalk::GaitTimeline& timeline, const dogwalk::FootfallDiagramOptions& options,
    const std::string& path, const dogwalk::OutputRules& rules) {
  dogwalk::WriteFootfallDiagram(timeline, options, path, rules);
}

// The signature the executable looks up must be this one.
static_assert(std::is_same_v<decltype(&dogwalk_oiio_write_footfall_diagram),
                             dogwalk::WriteFootfallDiagramFn>);
