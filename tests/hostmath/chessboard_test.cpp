// The chessboard detector on rendered boards with known corners and on failure cases.
#include <gtest/gtest.h>

#include <cmath>

#include "hostmath/chessboard.h"

namespace {

using namespace hostmath;

// A board with (columns + 1) x (rows + 1) squares of `square` px seen through the homography H
// (board px -> image px), antialiased by 8x8 supersampling; corner (0, 0)'s diagonal square dark.
GreyImage render_board(BoardSize b, double square, const Mat3& H, int w = 320, int h = 240) {
  GreyImage img(w, h, 0.8f);
  Mat3 Hi = H.inverse();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double acc = 0;
      for (int sy = 0; sy < 8; ++sy)
        for (int sx = 0; sx < 8; ++sx) {
          Vec2 p = (Hi * Vec3(x - 0.5 + (sx + 0.5) / 8, y - 0.5 + (sy + 0.5) / 8, 1)).hnormalized();
          double u = p.x() / square + 1, v = p.y() / square + 1;  // square index, corner 0 at (1, 1)
          bool on_board = u >= 0 && v >= 0 && u < b.columns + 1 && v < b.rows + 1;
          bool dark = on_board && ((int(std::floor(u)) + int(std::floor(v))) % 2 == 0);
          acc += on_board ? (dark ? 0.1 : 0.9) : 0.5;
        }
      img.at(x, y) = float(acc / 64);
    }
  return img;
}

Mat3 board_to_image() {
  Mat3 H;  // a mild perspective view
  H << 0.95, 0.12, 60, -0.08, 0.9, 45, 0.0002, 0.0004, 1;
  return H;
}

TEST(Chessboard, FindsRenderedCornersToSubpixelAccuracy) {
  BoardSize board{7, 4};
  Mat3 H = board_to_image();
  auto corners = find_chessboard_corners(render_board(board, 24, H), board);
  ASSERT_TRUE(corners.ok()) << corners.error();
  ASSERT_EQ(corners->size(), 28u);
  double worst = 0;
  for (const Vec3& X : chessboard_object_points(board, 24)) {
    Vec2 truth = (H * Vec3(X.x(), X.y(), 1)).hnormalized();
    size_t i = size_t(std::lround(X.y() / 24)) * 7 + size_t(std::lround(X.x() / 24));
    worst = std::max(worst, ((*corners)[i] - truth).norm());
  }
  // 8x8 supersampling places an edge to within 1/16 px of its true position; the detector adds
  // little to that.
  EXPECT_LT(worst, 0.07);
}

TEST(Chessboard, CornerZeroIsTheDarkDiagonalOneAndTheGridRightHanded) {
  BoardSize board{7, 4};
  Mat3 H = board_to_image();
  // The board turned by 180 degrees in its plane covers the same pixels with the colours
  // swapped (7 + 4 is odd), so its corner 0 is the far end of the first board's grid.
  Mat3 turn;
  turn << -1, 0, 6 * 24, 0, -1, 3 * 24, 0, 0, 1;
  GreyImage image_a = render_board(board, 24, H), image_b = render_board(board, 24, H * turn);
  auto a = find_chessboard_corners(image_a, board);
  auto b = find_chessboard_corners(image_b, board);
  ASSERT_TRUE(a.ok() && b.ok());
  for (size_t i = 0; i < 28; ++i) EXPECT_LT(((*b)[i] - (*a)[27 - i]).norm(), 0.05) << i;
  for (auto [c, image] : {std::pair{&*a, &image_a}, std::pair{&*b, &image_b}}) {
    Vec2 col = (*c)[1] - (*c)[0], row = (*c)[7] - (*c)[0];
    EXPECT_GT(col.x() * row.y() - col.y() * row.x(), 0);  // x right, y down: right-handed
    Vec2 diagonal = ((*c)[0] + (*c)[1] + (*c)[7] + (*c)[8]) / 4;
    EXPECT_LT(image->bilinear(diagonal.x(), diagonal.y()), 0.3f);
  }
}

TEST(Chessboard, ReportsWhyABoardWasNotFound) {
  BoardSize board{9, 6};
  auto blank = find_chessboard_corners(GreyImage(320, 240, 0.5f), board);
  ASSERT_FALSE(blank.ok());
  EXPECT_NE(blank.error().find("corner-like"), std::string::npos) << blank.error();
  // A 7x4 board asked for as 9x6: found corners, but no grid of that size.
  auto wrong = find_chessboard_corners(render_board({7, 4}, 24, board_to_image()), {8, 5});
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error().find("8x5"), std::string::npos) << wrong.error();
  EXPECT_FALSE(find_chessboard_corners(GreyImage(8, 8), board).ok());
}

TEST(Chessboard, RefinementConvergesOnAnIdealJunction) {
  GreyImage img(41, 41);
  // At multiples of 1/4 px, where the 4x4 supersampling renders the edges exactly.
  const double cx = 20.25, cy = 19.75;
  for (int y = 0; y < 41; ++y)
    for (int x = 0; x < 41; ++x) {
      double acc = 0;
      for (int s = 0; s < 16; ++s) {
        double px = x - 0.5 + (s % 4 + 0.5) / 4 - cx, py = y - 0.5 + (s / 4 + 0.5) / 4 - cy;
        acc += (px * py > 0) ? 1 : 0;
      }
      img.at(x, y) = float(acc / 16);
    }
  Vec2 p = refine_corner(gaussian_blur(img, 1.0), Vec2(19, 21), 5);
  // Measured 0.05 px: the smoothing's gradients mix near the junction's centre (OpenCV's
  // cornerSubPix shares the scheme); well below the 0.19 px reprojection error on real views.
  EXPECT_LT((p - Vec2(cx, cy)).norm(), 0.08);
}

}  // namespace
