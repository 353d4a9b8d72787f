#include "rampart/map/io.hpp"

#include <cmath>
#include <sstream>

#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/common/yaml.hpp"
#include "rampart/map/png.hpp"

namespace fs = std::filesystem;

namespace rampart::map {

ElevationMap ReadNativeMap(const fs::path& yaml_path) {
  const std::string ext = LowerExtension(yaml_path);
  RAMPART_THROW_IF(ext != "yaml" && ext != "yml", SourceLocation{yaml_path.string()},
                   "expected a .yaml map file, got '.{}'", ext);
  const YamlFile file = YamlFile::Load(yaml_path);
  const YAML::Node& root = file.root();
  file.RequireMap(root, "a map file");
  const auto image = file.Required<std::string>(root, "image");
  const auto resolution = file.Required<double>(root, "resolution");
  const auto origin = file.Sequence<double>(root, "origin");
  const auto hmin = file.Required<double>(root, "height_min");
  const auto hmax = file.Required<double>(root, "height_max");

  RAMPART_THROW_IF(!(std::isfinite(resolution) && resolution > 0), file.Where(root["resolution"]),
                   "resolution must be a positive number of metres per cell, got {}", resolution);
  RAMPART_THROW_IF(origin.size() != 2 && origin.size() != 3, file.Where(root["origin"]),
                   "origin must be [x, y] (or ROS's [x, y, yaw]), got {} elements", origin.size());
  RAMPART_THROW_IF(origin.size() == 3 && origin[2] != 0.0, file.Where(root["origin"]),
                   "a rotated origin (yaw {}) is not supported; yaw must be 0", origin[2]);
  RAMPART_THROW_IF(!std::isfinite(origin[0]) || !std::isfinite(origin[1]),
                   file.Where(root["origin"]), "origin must be finite");
  RAMPART_THROW_IF(!(std::isfinite(hmin) && std::isfinite(hmax) && hmax > hmin),
                   file.Where(root["height_max"]),
                   "height_max ({}) must be a number greater than height_min ({})", hmax, hmin);

  fs::path image_path = image;
  if (image_path.is_relative()) image_path = yaml_path.parent_path() / image_path;
  const Gray16Image png = ReadPngGray16(image_path);

  ElevationMap map(png.width, png.height, resolution, Position2(origin[0], origin[1]));
  const double q = NativeQuantum(hmin, hmax);
  for (int row = 0; row < png.height; ++row) {
    const int iy = png.height - 1 - row;  // image row 0 is the largest y
    for (int ix = 0; ix < png.width; ++ix) {
      const std::uint16_t v = png.at(ix, row);
      map.at(ix, iy) = v == 0 ? kUnknown : static_cast<float>(hmin + (v - 1) * q);
    }
  }
  RAMPART_THROW_IF(map.Stats().known == 0, SourceLocation{yaml_path.string()},
                   "every cell of the map is unknown (image {} is all zero)", image_path.string());
  return map;
}

void WriteNativeMap(const fs::path& yaml_path, const ElevationMap& map,
                    const NativeWriteOptions& options) {
  RAMPART_THROW_IF(map.num_cells() == 0, SourceLocation{yaml_path.string()},
                   "cannot write an empty map");
  const HeightStats stats = map.Stats();
  double hmin = options.height_min_m.value_or(stats.known ? stats.min_m : 0.0);
  double hmax = options.height_max_m.value_or(stats.known ? stats.max_m : 1.0);
  if (!(hmax > hmin)) {  // a flat map: give the range some width so the quantum is positive
    hmin -= 0.5;
    hmax += 0.5;
  }
  RAMPART_THROW_IF(stats.known && (stats.min_m < hmin || stats.max_m > hmax),
                   SourceLocation{yaml_path.string()},
                   "heights span [{}, {}] m, outside the requested range [{}, {}] m", stats.min_m,
                   stats.max_m, hmin, hmax);
  const double q = NativeQuantum(hmin, hmax);

  Gray16Image png;
  png.width = map.size_x();
  png.height = map.size_y();
  png.pixels.assign(map.num_cells(), 0);
  for (int iy = 0; iy < map.size_y(); ++iy) {
    const int row = map.size_y() - 1 - iy;
    for (int ix = 0; ix < map.size_x(); ++ix) {
      const float h = map.at(ix, iy);
      if (!std::isfinite(h)) continue;
      const double v = 1.0 + std::round((h - hmin) / q);
      png.at(ix, row) = static_cast<std::uint16_t>(std::clamp(v, 1.0, 65535.0));
    }
  }

  fs::path png_path = yaml_path;
  png_path.replace_extension(".png");
  std::ostringstream yaml;
  yaml.precision(17);
  yaml << "image: " << png_path.filename().string()
       << "  # 16-bit PNG; image row 0 is the largest y\n"
       << "resolution: " << map.resolution() << "  # metres per cell\n"
       << "origin: [" << map.origin().x() << ", " << map.origin().y()
       << "]  # world x, y of the lower-left corner of the lower-left cell\n"
       << "height_min: " << hmin << "  # height of pixel value 1; value 0 means unknown\n"
       << "height_max: " << hmax << "  # height of pixel value 65535\n";
  // the image first: a YAML that exists always names a complete image
  WritePngGray16(png_path, png);
  WriteFileAtomically(yaml_path, yaml.str());
}

}  // namespace rampart::map
