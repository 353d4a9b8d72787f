// rampart.Map, rampart.load_map: elevation maps as numpy arrays (docs/python.md, "Maps").
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <utility>

#include "bindings.hpp"
#include "rampart/common/error.hpp"
#include "rampart/map/convert.hpp"
#include "rampart/map/io.hpp"
#include "rampart/viz/map_render.hpp"

namespace rampart::python {

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

/** A float32 or float64 2-D array as a C-contiguous float32 array (float64 rounds to float).
 * @throws py::type_error / py::value_error naming @p argument. */
FloatArray HeightsArgument(const py::handle& value, const char* argument) {
  if (!py::isinstance<py::array>(value)) {
    throw py::type_error(
        fmt::format("{}: expected a numpy array, got {}", argument,
                    py::str(value.get_type().attr("__name__")).cast<std::string>()));
  }
  const auto a = py::reinterpret_borrow<py::array>(value);
  if (!a.dtype().is(py::dtype::of<float>()) && !a.dtype().is(py::dtype::of<double>())) {
    throw py::type_error(fmt::format("{}: expected dtype float32 or float64, got {}", argument,
                                     py::str(a.dtype()).cast<std::string>()));
  }
  if (a.ndim() != 2) {
    throw py::value_error(
        fmt::format("{}: expected a 2-D array (ny, nx), got {} dimension(s)", argument, a.ndim()));
  }
  return FloatArray::ensure(value);
}

/** A view of @p data as a (ny, nx) array whose base keeps @p owner (the Python Map) alive. */
template <class T>
py::array View(T* data, int nx, int ny, const py::handle& owner) {
  const auto size = static_cast<py::ssize_t>(sizeof(T));
  return py::array_t<T>(std::vector<py::ssize_t>{ny, nx}, std::vector<py::ssize_t>{nx * size, size},
                        data, owner);
}

void CopyInto(std::span<float> dst, const FloatArray& src, int nx, int ny, const char* argument) {
  if (src.shape(0) != ny || src.shape(1) != nx) {
    throw py::value_error(fmt::format("{}: expected shape ({}, {}), got ({}, {})", argument, ny, nx,
                                      src.shape(0), src.shape(1)));
  }
  if (!dst.empty()) std::memcpy(dst.data(), src.data(), dst.size() * sizeof(float));
}

std::pair<double, double> OriginArgument(const std::pair<double, double>& origin) {
  RequireFinite(origin.first, "origin[0]");
  RequireFinite(origin.second, "origin[1]");
  return origin;
}

map::ElevationMap FromArray(const py::handle& heights, double resolution,
                            const std::pair<double, double>& origin) {
  const FloatArray a = HeightsArgument(heights, "heights");
  RequireFinitePositive(resolution, "resolution");
  OriginArgument(origin);
  RAMPART_THROW_IF(a.shape(0) > (1 << 30) || a.shape(1) > (1 << 30), SourceLocation{"heights"},
                   "too large: {} x {} cells", a.shape(1), a.shape(0));
  const int ny = static_cast<int>(a.shape(0)), nx = static_cast<int>(a.shape(1));
  map::ElevationMap m(nx, ny, resolution, Position2(origin.first, origin.second));
  CopyInto(m.heights(), a, nx, ny, "heights");
  return m;
}

py::dict Stats(const map::ElevationMap& m) {
  const map::HeightStats s = m.Stats();
  py::dict d;
  d["cells"] = s.cells;
  d["known"] = s.known;
  d["height_min_m"] = s.min_m;
  d["height_max_m"] = s.max_m;
  d["unknown_fraction"] = s.unknown_fraction();
  return d;
}

}  // namespace

void AddMaps(py::module_& m) {
  py::class_<map::ElevationMap>(m, "Map", R"doc(
A 2.5D elevation map: a grid of heights in metres, NaN where unknown.

Cell (ix, iy) covers [origin[0] + ix*resolution, +resolution) x [origin[1] + iy*resolution, ...):
``heights[iy, ix]`` is its height, so row 0 of the array is the lowest y (draw it with matplotlib's
``origin="lower"`` and ``extent=m.extent``).

Map(heights, resolution, origin=(0, 0)) copies ``heights`` (a 2-D float32 or float64 array, shape
(ny, nx); float64 is rounded to float32, the map's storage).
)doc")
      .def(py::init(&FromArray), py::arg("heights"), py::arg("resolution"),
           py::arg("origin") = std::make_pair(0.0, 0.0))
      .def_property(
          "heights",
          [](py::object self) {
            auto& mm = self.cast<map::ElevationMap&>();
            return View(mm.heights().data(), mm.size_x(), mm.size_y(), self);
          },
          [](map::ElevationMap& mm, const py::handle& value) {
            CopyInto(mm.heights(), HeightsArgument(value, "heights"), mm.size_x(), mm.size_y(),
                     "heights");
          },
          "The heights, shape (ny, nx), float32, NaN = unknown: a writable view of the map's own "
          "cells (valid while the map lives; copy with numpy.array(m.heights)). Assigning an array "
          "of the same shape copies it in.")
      .def_property_readonly("resolution", &map::ElevationMap::resolution, "Cell side, metres")
      .def_property_readonly(
          "origin",
          [](const map::ElevationMap& mm) {
            return std::make_pair(mm.origin().x(), mm.origin().y());
          },
          "World (x, y) of the lower-left corner of cell (0, 0), metres")
      .def_property_readonly("size_x", &map::ElevationMap::size_x, "Cells along x (nx)")
      .def_property_readonly("size_y", &map::ElevationMap::size_y, "Cells along y (ny)")
      .def_property_readonly(
          "shape",
          [](const map::ElevationMap& mm) { return std::make_pair(mm.size_y(), mm.size_x()); },
          "(ny, nx), the shape of heights")
      .def_property_readonly(
          "extent",
          [](const map::ElevationMap& mm) {
            return py::make_tuple(mm.origin().x(), mm.max_corner().x(), mm.origin().y(),
                                  mm.max_corner().y());
          },
          "(x_min, x_max, y_min, y_max), metres: matplotlib's imshow extent")
      .def(
          "cell_center",
          [](const map::ElevationMap& mm, int ix, int iy) {
            const Position2 c = mm.CellCenter({ix, iy});
            return std::make_pair(c.x(), c.y());
          },
          py::arg("ix"), py::arg("iy"), "World (x, y) of the centre of cell (ix, iy)")
      .def(
          "index_at",
          [](const map::ElevationMap& mm, double x,
             double y) -> std::optional<std::pair<int, int>> {
            const auto i = mm.IndexAt({x, y});
            if (!i) return std::nullopt;
            return std::make_pair(i->x(), i->y());
          },
          py::arg("x"), py::arg("y"), "The cell (ix, iy) containing world (x, y), None outside")
      .def(
          "height_at",
          [](const map::ElevationMap& mm, double x, double y) {
            return mm.HeightNearest({x, y});
          },
          py::arg("x"), py::arg("y"),
          "Height of the cell containing (x, y); NaN outside or where unknown")
      .def("stats", &Stats,
           "{'cells', 'known', 'height_min_m', 'height_max_m', 'unknown_fraction'}")
      .def_property_readonly("layer_names", &map::ElevationMap::LayerNames,
                             "Names of the extra layers (e.g. 'variance', 'count')")
      .def(
          "layer",
          [](py::object self, const std::string& name) {
            auto& mm = self.cast<map::ElevationMap&>();
            return View(mm.Layer(name).data(), mm.size_x(), mm.size_y(), self);
          },
          py::arg("name"), "An extra layer as a writable (ny, nx) float32 view")
      .def(
          "save",
          [](const map::ElevationMap& mm, const py::handle& path, std::optional<double> height_min,
             std::optional<double> height_max) {
            const auto p = PathArgument(path, "path");
            map::NativeWriteOptions o;
            o.height_min_m = height_min;
            o.height_max_m = height_max;
            py::gil_scoped_release release;
            map::WriteNativeMap(p, mm, o);
          },
          py::arg("path"), py::arg("height_min") = py::none(), py::arg("height_max") = py::none(),
          "Writes the native map: PATH (.yaml) and a 16-bit PNG of the same stem beside it, "
          "atomically (heights quantised to (max - min) / 65534)")
      .def(
          "render",
          [](const map::ElevationMap& mm, const py::handle& path,
             std::optional<int> pixels_per_cell, bool legend) {
            const auto p = PathArgument(path, "path");
            viz::MapRenderOptions o;
            o.pixels_per_cell = pixels_per_cell;
            o.legend = legend;
            py::gil_scoped_release release;
            viz::WriteElevationPng(p, mm, o);
          },
          py::arg("path"), py::arg("pixels_per_cell") = py::none(), py::arg("legend") = true,
          "Writes a picture of the map as `rampart map render` does (.png)")
      .def("__copy__", [](const map::ElevationMap& mm) { return map::ElevationMap(mm); })
      .def("__deepcopy__",
           [](const map::ElevationMap& mm, const py::dict&) { return map::ElevationMap(mm); })
      .def("__repr__", [](const map::ElevationMap& mm) {
        return fmt::format("<rampart.Map {} x {} cells of {} m at ({}, {})>", mm.size_x(),
                           mm.size_y(), mm.resolution(), mm.origin().x(), mm.origin().y());
      });

  m.def(
      "load_map",
      [](const py::handle& path, std::optional<double> resolution, std::optional<double> z_min,
         std::optional<double> z_max, bool level_floor, const std::string& cell_height,
         int min_points) {
        const auto p = PathArgument(path, "path");
        map::LoadOptions o;
        if (resolution) RequireFinitePositive(*resolution, "resolution");
        if (z_min) RequireFinite(*z_min, "z_min");
        if (z_max) RequireFinite(*z_max, "z_max");
        RAMPART_THROW_IF(cell_height != "lowest-cluster" && cell_height != "highest",
                         SourceLocation{"cell_height"},
                         "expected 'lowest-cluster' or 'highest', got '{}'", cell_height);
        RAMPART_THROW_IF(min_points < 1, SourceLocation{"min_points"}, "must be >= 1, got {}",
                         min_points);
        o.resolution_m = resolution;
        o.z_min_m = z_min;
        o.z_max_m = z_max;
        o.level_floor = level_floor;
        o.rule = cell_height == "highest" ? map::CellHeightRule::kHighest
                                          : map::CellHeightRule::kLowestClusterTop;
        o.min_points_per_cell = min_points;
        py::gil_scoped_release release;
        return map::LoadMap(p, o);
      },
      py::arg("path"), py::kw_only(), py::arg("resolution") = py::none(),
      py::arg("z_min") = py::none(), py::arg("z_max") = py::none(), py::arg("level_floor") = false,
      py::arg("cell_height") = "lowest-cluster", py::arg("min_points") = 3,
      R"doc(
Loads any map file the CLI reads, by extension: .yaml (native), .pcd/.ply (point clouds), .bt/.ot
(OctoMaps). The keyword arguments are the CLI's --resolution, --z-min, --z-max, --level-floor,
--cell-height and --min-points; options that do not apply to the format are refused.
)doc");
  m.def("supported_map_extensions", &map::SupportedMapExtensions,
        "The extensions load_map accepts in this build");
}

}  // namespace rampart::python
