// The text `dogwalk check` prints about a script: one `label  value` row each.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "dogwalk/script/script.h"

namespace dogwalk {

// (label, value) rows, in print order; later stages append their own rows
// (e.g. the gait timeline) before formatting.
using SummaryRows = std::vector<std::pair<std::string, std::string>>;

// Rows for a parsed script: script, duration, frames, fps, size, camera,
// format, output, dog, hud, speed range (m/s and km/h), keyframes.
SummaryRows ScriptSummaryRows(const Script& script);

// Rows as aligned text, labels padded to one width, each row ending in '\n'.
// A value holding '\n' continues on lines indented under the value column.
std::string FormatSummary(const SummaryRows& rows);

// FormatSummary(ScriptSummaryRows(script)).
std::string ScriptSummary(const Script& script);

}  // namespace dogwalk
