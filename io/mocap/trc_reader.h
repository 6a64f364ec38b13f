// TRC marker files (OpenSim / Motion Analysis): a tab-separated header (PathFileType line,
// then DataRate CameraRate NumFrames NumMarkers Units ... names and values), the marker name
// row (Frame#, Time, one name per X/Y/Z triple), the X1 Y1 Z1 row, then one row per frame.
// Blank cells (or NaN, as OpenSim writes) mark a marker missing in that frame.
#pragma once

#include <string>
#include <vector>

#include "retarget/mocap_recording.h"

namespace mannequin {

// Throws Error{file, line, field} on a missing header field or a cell that is not a number.
// Lenient where real files are (header field names in any case; rows that end early read
// their last markers as missing), and a NumFrames or NumMarkers that disagrees with the rows
// is a warning appended to `warnings` when not null: the rows and the name row count.
MocapRecording ReadTrcFile(const std::string& path, std::vector<std::string>* warnings = nullptr);
MocapRecording ParseTrc(const std::string& name, std::string text,
                        std::vector<std::string>* warnings = nullptr);

}  // namespace mannequin
