// What needs OpenImageIO lives in a module loaded only when it is used: the
// footfall diagram (drawn and written through OpenImageIO in any format it
// knows). Debian's OpenImageIO brings about 260 shared libraries, whose
// loading was most of every dogwalk start-up; the frames (PNG, EXR), the HUD
// and every other command need none of them (docs/performance.md, "Start-up").
//
// The module, dogwalk-oiio.so, sits next to the executable in the build tree
// and in <prefix>/<libdir>/dogwalk when installed; it is dlopen'ed the first
// time it is needed and resolves the pipeline's symbols from the executable.
#pragma once

#include <string>

#include "dogwalk/common/atomic_file.h"
#include "dogwalk/output/footfall_diagram.h"

namespace dogwalk {

// The file name the module is loaded from, whether or not it exists.
inline constexpr const char* kImageModuleName = "dogwalk-oiio.so";

// WriteFootfallDiagram (footfall_diagram.h) through the module. Throws
// OutputError "cannot write <path>: cannot load <module>: <reason>" when the
// module cannot be loaded, else what WriteFootfallDiagram throws.
void WriteFootfallDiagramWithModule(const GaitTimeline& timeline,
                                    const FootfallDiagramOptions& options,
                                    const std::string& path, const OutputRules& rules);

// Where the module is looked for, in order (for messages and tests).
std::string ImageModuleSearchPath();

}  // namespace dogwalk
