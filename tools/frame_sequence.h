// The frames fx9 preprocess works through: one stereo pair, two numbered sequences
// ("left_%04d.png" "right_%04d.png", printf style) or two folders of images (by name), and the
// --frames START:END slice of them.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace fx9_tools {

struct StereoFrame {
  std::string left, right;
  long number = 0;  // the pattern's frame number, or the position in the folders
};

struct FrameList {
  std::vector<StereoFrame> frames;
  bool sequence = false;  // false: LEFT and RIGHT were two files, one pair
};

// Fails (returns the message) on a missing file or folder, a pattern matching nothing, a frame
// one side has and the other lacks or a gap in the numbering (naming the missing file), folders
// holding different numbers of images.
std::string list_stereo_frames(const std::string& left, const std::string& right, FrameList& out);

// START:END, START:, :END or N (one frame): positions in the whole sequence, END excluded, so
// that sliced runs over 0:100, 100:200, ... together write what one run writes.
struct FrameRange {
  size_t start = 0, end = std::numeric_limits<size_t>::max();
};
std::string parse_frame_range(const std::string& text, FrameRange& range);

}  // namespace fx9_tools
