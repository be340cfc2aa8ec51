// Which frames to work on: the --frames option of `render` and `trace`, in the
// forms render farms pass (docs/cli.md).
#pragma once

#include <string_view>
#include <vector>

namespace dogwalk {

// Parses a frame selection for a script of `frame_count` frames (>= 1),
// numbered from 0 (frame k shows t = k / fps). Forms, comma separated, with
// blanks allowed around the commas:
//   N          one frame
//   A-B        frames A to B inclusive
//   A-BxS      every S-th frame from A up to B (also written A-B:S)
// A range whose end is past the last frame is cut at the last frame (farms
// chunk ranges by a fixed size); a frame or range start past the last frame,
// a reversed range, a step below 1, an empty spec or anything else is an
// InputError at `--frames:1:COLUMN` (column 1-based in `spec`), every problem
// reported. Returns the frames sorted, each once. Memory and time are
// O(frame_count + frames selected).
std::vector<long long> ParseFrameSelection(std::string_view spec, long long frame_count);

}  // namespace dogwalk
