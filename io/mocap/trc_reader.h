// TRC marker files (OpenSim / Motion Analysis): a tab-separated header (PathFileType line,
// then DataRate CameraRate NumFrames NumMarkers Units ... names and values), the marker name
// row (Frame#, Time, one name per X/Y/Z triple), the X1 Y1 Z1 row, then one row per frame.
// Blank cells (or NaN, as OpenSim writes) mark a marker missing in that frame.
#pragma once

#include <string>

#include "retarget/mocap_recording.h"

namespace mannequin {

// Throws Error{file, line, field} on a missing header field, a marker count or frame count
// that disagrees with the header, or a cell that is not a number.
MocapRecording ReadTrcFile(const std::string& path);
MocapRecording ParseTrc(const std::string& name, std::string text);

}  // namespace mannequin
