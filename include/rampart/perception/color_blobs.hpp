/** @file
 * Colour-label detection as CMVision did it for the paper's system (§IV): each pixel is converted
 * to YUV and classified by a box threshold per colour class; 4-connected pixels of a class form
 * blobs; blobs below a minimum area are dropped. With a depth image registered to the colour image,
 * a blob is placed in the world at the median depth of its pixels, through the frame's *estimated*
 * camera pose.
 *
 * YUV here is BT.601 with offsets: Y = 0.299 R + 0.587 G + 0.114 B, U = -0.169 R - 0.331 G + 0.5 B
 * + 128, V = 0.5 R - 0.419 G - 0.081 B + 128.
 */
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "rampart/planner/sensor_interface.hpp"

namespace rampart::perception {

/** A colour class: inclusive YUV bounds. */
struct ColorClass {
  std::string name;
  int y_min = 0, y_max = 255;
  int u_min = 0, u_max = 255;
  int v_min = 0, v_max = 255;
};

/** The pink of the paper's drawer label and goal zone, under the simulator's lighting and typical
 * room lighting (measured on rendered frames, see tests/perception). */
ColorClass PinkClass();

/** The green of a goal zone (the simulator's `green`, RGB 40, 170, 60: U about 95, V about 72 lit,
 * nearer 128 in shade), far in V from the greys, the wood of the pieces and the pink. */
ColorClass GreenClass();

/** The colour classes the robot's perception knows, by name: pink, green; nullopt otherwise. */
std::optional<ColorClass> ColorClassNamed(const std::string& name);
/** Their names, in a fixed order ("pink, green"). */
std::vector<std::string> KnownColorNames();

struct Blob {
  std::string color;
  int area_px = 0;
  int u_min = 0, v_min = 0, u_max = 0, v_max = 0;  ///< bounding box, inclusive
  Eigen::Vector2d centroid_px{0, 0};
  /** World position (median depth of the blob's pixels, estimated camera pose); nullopt without
   * depth. */
  std::optional<Eigen::Vector3d> position_world;
};

/** Blobs of every class in @p image with at least @p min_area_px pixels, largest first. */
std::vector<Blob> DetectBlobs(const planner::ColorImage& image,
                              const std::vector<ColorClass>& classes, int min_area_px = 20);

/** DetectBlobs on the frame's colour image, each blob placed in the world with the depth image. */
std::vector<Blob> DetectBlobs(const planner::RgbdFrame& frame,
                              const std::vector<ColorClass>& classes, int min_area_px = 20);

}  // namespace rampart::perception
