// Scenes with depth (docs/SIMULATOR.md "Scenes with depth"):
//
//  clutter     several textured rectangles at different distances and slants,
//              some occluding others, in front of a wall, drawn per trial from
//              the ranges of a ClutterSpec. The gaze meets whatever surface is
//              first on its axis (Scene::GazePoint); the StereoRenderer draws
//              them with per-pixel occlusion.
//  real_depth  a rectified photograph pair with ground-truth disparity
//              (Middlebury "Aloe" from Debian's opencv-doc), rendered exactly
//              for any vergence: a camera rotated by R about its optical
//              centre sees the photo warped by the homography
//                  x_photo ~ K_photo R K_out^-1 x_out,
//              whatever the depth. The gaze point is the first point of the
//              gaze axis that lies on the surface seen in the left photo.
#pragma once

#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "sim/scene.h"

namespace verge {

// The clutter generator's ranges (a room-sized lab; values in
// deploy/scenarios/*.yaml, reasons in docs/SIMULATOR.md). Each trial draws:
// the wall's distance and slant; n surfaces (uniform in [surfaces_min,
// surfaces_max]), each at a distance along the gaze axis, its centre in a
// direction up to surface_spread_deg off the axis (x and y uniform), its width
// and height, yaw and pitch.
struct ClutterSpec {
  Range wall_distance_m{2.0, 6.0};
  Range wall_yaw_deg{-20.0, 20.0};
  Range wall_pitch_deg{-10.0, 10.0};
  double wall_size_rel = 2.5;         // wall side = wall_size_rel * its distance (covers the view)
  int surfaces_min = 2, surfaces_max = 6;
  Range surface_distance_m{0.3, 3.0};  // z of the centre; kept >= 0.2 m before the wall
  Range surface_size_m{0.1, 0.8};     // width and height, drawn independently
  double surface_spread_deg = 12.0;
  Range surface_yaw_deg{-60.0, 60.0};
  Range surface_pitch_deg{-30.0, 30.0};
  double photo_share = 0.5;           // surfaces textured with a photograph (when the class lists photos)
  int surface_texture_px = 512;
  int wall_texture_px = 1024;
};

// InputError naming `where` and the field on a bad range.
void ValidateClutterSpec(const ClutterSpec& c, const std::string& where);

// The textures of one clutter pool entry: a scene with the wall as planes[0]
// and surfaces_max surfaces, their textures made from `base`'s settings
// (natural 1/f; a share of the surfaces use `photos`, cycled from
// `texture_index`). Geometry is set per trial by DrawClutterScene.
Scene MakeClutterTextures(const SceneSpec& base, const ClutterSpec& c, const std::vector<std::string>& photos,
                          int texture_index, std::mt19937_64& rng);
// One trial's clutter: copies `textures` (texture data is shared, not copied)
// and draws the wall and 1 + n planes' geometry from `rng`. target_index is the
// plane that the gaze axis (pan = tilt = 0) meets first.
Scene DrawClutterScene(const Scene& textures, const ClutterSpec& c, std::mt19937_64& rng);

// The real_depth class: which pair, the ground truth's scale and the virtual
// camera's focal length (docs/SIMULATOR.md "The Aloe pair").
struct RealDepthSpec {
  std::string left = "aloeL.jpg", right = "aloeR.jpg", disparity = "aloeGT.png";  // in the texture folder
  double disparity_scale = 1.0;    // photo pixels per ground-truth unit (Aloe: 1, measured)
  double photo_focal_px = 1240.0;  // 2 x the head's 620 px: a 512 x 480 view is the photo at half scale
  // The principal point (where the gaze axis meets the photo) is drawn
  // uniformly within +-window of the photo centre, in level-0 photo pixels;
  // redrawn (deterministically, from the same generator) until the gaze meets
  // a pixel with ground truth.
  double window_x_px = 256.0, window_y_px = 128.0;
};

void ValidateRealDepthSpec(const RealDepthSpec& r, const std::string& where);
// Reads the pair and the ground truth (InputError naming `where` and the file
// when one is missing, unreadable, of different sizes, or all unknown).
std::shared_ptr<const DepthPhoto> LoadDepthPhoto(const RealDepthSpec& r, const std::string& texture_dir,
                                                 double baseline_m, const std::string& where);
// One trial's real_depth scene (sensor, head and name from `base`).
// Throws std::runtime_error if 1000 draws found no gaze with ground truth.
Scene DrawRealDepthScene(const SceneSpec& base, std::shared_ptr<const DepthPhoto> photo, const RealDepthSpec& r,
                         std::mt19937_64& rng);

// The first point of the gaze axis on the surface seen in the left photo, in
// the head frame; nullopt where that is unknown: a ground-truth pixel is 0
// (occluded or unmatched in the pair) on the way, the hit falls across a
// depth discontinuity (more than 2 px of disparity within the bilinear cell),
// or the axis leaves the photo. Only pan = tilt = 0 can be rendered exactly
// from a photo pair (the platform rotation moves the cameras);
// std::invalid_argument otherwise.
// With the gaze axis (0, 0, z), a point at depth z projects in the left photo
// to u = cx + q / 2 on row cy, q = f b / z being its disparity; the axis is in
// free space while q > D(u) (the surface there is farther) and meets the
// surface where D(cx + q / 2) = q, found by scanning q downwards in 1/4 px
// steps from above the largest disparity and interpolating the crossing.
std::optional<Eigen::Vector3d> DepthPhotoGazePoint(const DepthPhotoView& view, const HeadPose& pose);

// The homography from output pixels of a camera with intrinsics `k` and
// rotation `rotation` (camera -> head frame, as CameraPose) to pixels of mip
// level L of the photos: diag(2^-L, 2^-L, 1) K_photo R K_out^-1 (level-L
// coordinates are level-0 ones / 2^L, as for the planes' mips).
cv::Matx33d DepthPhotoHomography(const DepthPhotoView& view, const CameraIntrinsics& k,
                                 const Eigen::Matrix3d& rotation, int level);
// The mip level whose texels are about output-pixel-sized: floor(log2(f_photo / f_out)), >= 0.
int DepthPhotoLevel(const DepthPhoto& photo, const CameraIntrinsics& k);

}  // namespace verge
