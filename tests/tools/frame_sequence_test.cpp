// fx9 preprocess's frame lists (no GL): numbered patterns, folders, gaps and bad arguments named,
// --frames slices.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "frame_sequence.h"

namespace {

namespace fs = std::filesystem;
using namespace fx9_tools;

fs::path scratch(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("fx9_tools_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void touch(const fs::path& p) {
  std::ofstream(p) << "x";
}

TEST(FrameSequence, NumberedPatternsPairFramesByNumber) {
  fs::path d = scratch("patterns");
  for (int n : {7, 8, 9}) {
    char l[32], r[32];
    std::snprintf(l, sizeof l, "left_%04d.png", n);
    std::snprintf(r, sizeof r, "right_%04d.png", n);
    touch(d / l), touch(d / r);
  }
  touch(d / "left_0010.txt");  // another suffix
  touch(d / "left_10.png");    // another spelling of the number
  FrameList list;
  ASSERT_EQ(
      list_stereo_frames((d / "left_%04d.png").string(), (d / "right_%04d.png").string(), list),
      "");
  ASSERT_EQ(list.frames.size(), 3u);
  EXPECT_TRUE(list.sequence);
  EXPECT_EQ(list.frames[0].number, 7);
  EXPECT_EQ(list.frames[2].right, (d / "right_0009.png").string());
}

TEST(FrameSequence, AMissingFrameIsNamed) {
  fs::path d = scratch("gap");
  for (int n : {1, 2, 4}) touch(d / ("l" + std::to_string(n) + ".png"));
  for (int n : {1, 2, 3, 4}) touch(d / ("r" + std::to_string(n) + ".png"));
  FrameList list;
  std::string e = list_stereo_frames((d / "l%d.png").string(), (d / "r%d.png").string(), list);
  EXPECT_NE(e.find("misses frame 3: no " + (d / "l3.png").string()), std::string::npos) << e;
  touch(d / "l3.png");
  touch(d / "l5.png");  // the right side lacks 5
  e = list_stereo_frames((d / "l%d.png").string(), (d / "r%d.png").string(), list);
  EXPECT_NE(e.find("no " + (d / "r5.png").string()), std::string::npos) << e;
}

TEST(FrameSequence, FoldersPairImagesByName) {
  fs::path l = scratch("L"), r = scratch("R");
  for (const char* n : {"b.png", "a.jpg", "c.pgm"}) touch(l / n), touch(r / n);
  touch(l / "notes.txt");
  FrameList list;
  ASSERT_EQ(list_stereo_frames(l.string(), r.string(), list), "");
  ASSERT_EQ(list.frames.size(), 3u);
  EXPECT_EQ(fs::path(list.frames[0].left).filename(), "a.jpg");
  EXPECT_EQ(list.frames[2].number, 2);
  touch(r / "d.png");
  std::string e = list_stereo_frames(l.string(), r.string(), list);
  EXPECT_NE(e.find("different numbers of images"), std::string::npos) << e;
}

TEST(FrameSequence, BadArgumentsAreErrors) {
  fs::path d = scratch("bad");
  touch(d / "a.png");
  FrameList list;
  EXPECT_NE(list_stereo_frames((d / "a.png").string(), (d / "b.png").string(), list)
                .find("no such image"),
            std::string::npos);
  EXPECT_NE(
      list_stereo_frames((d / "%d_%d.png").string(), (d / "%d.png").string(), list).find("one %d"),
      std::string::npos);
  EXPECT_NE(list_stereo_frames((d / "%s.png").string(), (d / "%d.png").string(), list).find("%0Nd"),
            std::string::npos);
  EXPECT_NE(list_stereo_frames((d / "a.png").string(), (d / "%d.png").string(), list).find("both"),
            std::string::npos);
  EXPECT_NE(list_stereo_frames((d / "x%d.png").string(), (d / "y%d.png").string(), list)
                .find("no file matches"),
            std::string::npos);
}

TEST(FrameSequence, FrameRanges) {
  FrameRange r;
  ASSERT_EQ(parse_frame_range("10:20", r), "");
  EXPECT_EQ(r.start, 10u);
  EXPECT_EQ(r.end, 20u);
  ASSERT_EQ(parse_frame_range("5", r), "");
  EXPECT_EQ(r.end, 6u);
  ASSERT_EQ(parse_frame_range(":3", r), "");
  EXPECT_EQ(r.start, 0u);
  ASSERT_EQ(parse_frame_range("3:", r), "");
  EXPECT_EQ(r.end, FrameRange{}.end);
  for (const char* bad : {"", "a:b", "5:5", "9:2", "-1:3", "1:2:3", " 1:2"})
    EXPECT_NE(parse_frame_range(bad, r), "") << bad;
}

}  // namespace
