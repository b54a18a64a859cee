// Stereo rectification by Fusiello, Trucco and Verri (Machine Vision and Applications 12, 2000),
// the method of the thesis's chapter 7: both cameras are rotated about their centres to share
// one orientation R (x axis along the baseline) and one intrinsic matrix A, so that epipolar
// lines become image rows. T_i maps original (undistorted) pixels to rectified pixels.
#pragma once

#include "hostmath/camera.h"
#include "hostmath/distortion.h"

namespace hostmath {

struct ImageSize {
  int width = 0, height = 0;
};

struct Rectification {
  Mat34 P1, P2;  // the new projection matrices A_i [R | -R c_i]
  Mat3 A1, A2;   // A with each image's horizontal centring (rows: the same second and third)
  Mat3 R;        // the common orientation (world -> rectified camera)
  Mat3 T1, T2;   // original ideal pixel -> rectified pixel (homographies, T(2,2) = 1)
  // Rectified pixel -> original ideal pixel: what a backward-mapping pass applies.
  Mat3 rectified_to_original1() const;
  Mat3 rectified_to_original2() const;
};

// P1 and P2 are the original cameras (e.g. K1 [I | 0] and K2 [R | t]). A is the mean of the two
// intrinsic matrices with zero skew; its principal point is then shifted so that each original
// image centre lands on the rectified image centre (vertically by the mean of the two shifts, so
// rows stay shared): the rectified images stay in view. Fails when the centres coincide or the
// baseline is parallel to the first camera's optical axis (pure forward motion: the epipoles lie
// in the image and no pair of homographies rectifies it).
Result<Rectification> rectify_fusiello(const Mat34& P1, const Mat34& P2, ImageSize size);

// The rectified view scaled and shifted as OpenCV's stereoRectify `alpha` does: 0 zooms in until
// every rectified pixel of both cameras shows part of its raw image (no black border), 1 zooms
// out until every raw pixel of both is in view, values between interpolate the scale and the
// centre. Both cameras keep one focal length and one vertical offset, so rows stay shared; R is
// unchanged. The valid region is traced along the raw images' borders through the lens model
// (K, d of each camera). Fails when a raw border does not undistort (a lens model that folds).
Result<Rectification> fit_rectified_view(const Rectification& r, const Mat3& K1, const Distortion& d1,
                                         const Mat3& K2, const Distortion& d2, ImageSize size,
                                         double alpha);

// The fused backward map of one camera: for a rectified pixel, the pixel of the raw (distorted)
// input image to sample: undistort-then-rectify inverted, i.e. homography then lens model.
Vec2 rectified_to_raw_pixel(const Mat3& rectified_to_original, const Mat3& K, const Distortion& d,
                            const Vec2& rectified_pixel);

// A raw (distorted) pixel's position in the rectified image: the forward map of the corners.
Result<Vec2> raw_to_rectified_pixel(const Mat3& T, const Mat3& K, const Distortion& d,
                                    const Vec2& raw_pixel);

}  // namespace hostmath
