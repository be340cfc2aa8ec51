// The one entry point of the OpenImageIO module (image_module.h), looked up
// by name with dlsym. The module is built from the same sources with the same
// compiler as the executable, so C++ types cross it; exceptions
// (OutputError, Interrupted) propagate to the caller.
#pragma once

#include <string>

#include "dogwalk/common/atomic_file.h"
#include "dogwalk/output/footfall_diagram.h"

namespace dogwalk {

using WriteFootfallDiagramFn = void (*)(const GaitTimeline&, const FootfallDiagramOptions&,
                                        const std::string&, const OutputRules&);
inline constexpr const char* kWriteFootfallDiagramSymbol = "dogwalk_oiio_write_footfall_diagram";

}  // namespace dogwalk
