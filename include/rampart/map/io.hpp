/** @file
 * rampart's native map format: a YAML sidecar and a 16-bit greyscale PNG, in ROS map_server's
 * convention.
 *
 * @code{.yaml}
 *   image: office.png     # 16-bit PNG, relative to the YAML file; image row 0 is the largest y
 *   resolution: 0.01      # metres per cell
 *   origin: [-3.8, -4.7]  # world x, y of the lower-left corner of the lower-left cell
 *   height_min: -0.5      # height of pixel value 1; value 0 means unknown
 *   height_max: 2.0       # height of pixel value 65535
 * @endcode
 *
 * Precision: pixel value v in 1..65535 stands for height_min + (v - 1) * q with
 * q = (height_max - height_min) / 65534; a written map reads back within q / 2 of every known
 * height (for a 2.5 m range, q is 38 µm). Unknown (NaN) cells are pixel 0 and read back as NaN.
 * `origin` may also have a third element (a yaw, ROS style) which must be 0.
 */
#pragma once

#include <filesystem>
#include <optional>

#include "rampart/map/elevation_map.hpp"

namespace rampart::map {

/** Height quantisation step of the native format for a range, metres. */
inline double NativeQuantum(double height_min_m, double height_max_m) {
  return (height_max_m - height_min_m) / 65534.0;
}

struct NativeWriteOptions {
  /** Height range written to the YAML; by default the map's known range (widened if it is a point).
   */
  std::optional<double> height_min_m;
  std::optional<double> height_max_m;
};

/**
 * Reads a native map (the YAML file; the PNG it names is found relative to it).
 * @throws InputError naming the file (and line for YAML problems) for a missing or wrong-typed
 * field, resolution <= 0, height_max <= height_min, a missing, corrupt or non-greyscale image, or a
 * map whose every cell is unknown.
 */
ElevationMap ReadNativeMap(const std::filesystem::path& yaml_path);

/**
 * Writes @p map as `yaml_path` and a PNG beside it with the same stem, both atomically.
 * @throws InputError if the files cannot be written, or if a height lies outside an explicit range.
 */
void WriteNativeMap(const std::filesystem::path& yaml_path, const ElevationMap& map,
                    const NativeWriteOptions& options = {});

}  // namespace rampart::map
