// rampart.regions, rampart.characterize, rampart.templates, rampart.structures (docs/python.md,
// "Analysis"): what `rampart regions|characterize|templates|structures` do, as Python objects.
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "features.hpp"
#include "rampart/characterize/report.hpp"
#include "rampart/characterize/search.hpp"
#include "rampart/characterize/template.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/units.hpp"
#include "rampart/library/builder.hpp"
#include "rampart/library/design_library.hpp"
#include "rampart/library/structure.hpp"
#include "rampart/map/elevation_map.hpp"
#include "rampart/terrain/regions.hpp"
#include "rampart/terrain/report.hpp"
#include "rampart/viz/feature_render.hpp"
#include "rampart/viz/region_render.hpp"

namespace rampart::python {

namespace {

using RegionMapPtr = std::shared_ptr<terrain::RegionMap>;

/** A characterization with what it was computed from (for to_json and pictures). */
struct CharacterizationResult {
  /** Shared with the Features sequence (and through it each Feature read), which hold no
   * reference to the Python Characterization: no reference cycle through the caches below. */
  FeaturesPtr result;
  RegionMapPtr regions;
  std::vector<characterize::Template> templates;
  double alpha = 0.95;
  py::object features;  ///< the Features sequence, made on first use
  py::object groups;    ///< the Python list of FeatureGroup (copies), made on first use
};

/** One column per feature, as a numpy array: (n,) or (n, k) of T. */
template <class T, class F>
py::array_t<T> FeatureColumn(const CharacterizationResult& c, py::ssize_t k, F get) {
  const auto n = static_cast<py::ssize_t>(c.result->features.size());
  py::array_t<T> a(k == 1 ? std::vector<py::ssize_t>{n} : std::vector<py::ssize_t>{n, k});
  T* out = a.mutable_data();
  for (const characterize::Feature& f : c.result->features) {
    get(f, out);
    out += k;
  }
  return a;
}

/** The robot capability of `rampart regions`: the defaults, the CLI's flags applied. */
terrain::RobotCapability Capability(std::optional<double> max_step,
                                    std::optional<double> max_slope_deg,
                                    std::optional<double> footprint_radius,
                                    std::optional<double> min_area) {
  terrain::RobotCapability c;
  if (max_step) c.max_step_m = *max_step;
  if (max_slope_deg) c.max_slope_rad = *max_slope_deg * kPi / 180.0;
  if (footprint_radius) c.footprint_radius_m = *footprint_radius;
  if (min_area) c.min_region_area_m2 = *min_area;
  c.Validate();
  return c;
}

/** None (the shipped set), one path, a Template, or a list of paths and Templates. */
std::vector<characterize::Template> TemplatesArgument(const py::handle& value) {
  if (value.is_none()) {
    py::gil_scoped_release release;
    return characterize::LoadShippedTemplates();
  }
  if (py::isinstance<characterize::Template>(value)) {
    return {value.cast<characterize::Template>()};
  }
  std::vector<py::handle> items;
  if (py::isinstance<py::str>(value) ||
      py::isinstance(value, py::module_::import("os").attr("PathLike"))) {
    items.push_back(value);
  } else if (py::isinstance<py::sequence>(value)) {
    for (const py::handle item : value) items.push_back(item);
  } else {
    throw py::type_error("templates: expected None, a path, a Template or a list of them");
  }
  // paths in runs, so that LoadTemplates sees a directory's files together (and checks names)
  std::vector<characterize::Template> out;
  std::vector<std::filesystem::path> paths;
  auto flush = [&] {
    if (paths.empty()) return;
    for (auto& t : characterize::LoadTemplates(paths)) out.push_back(std::move(t));
    paths.clear();
  };
  for (const py::handle item : items) {
    if (py::isinstance<characterize::Template>(item)) {
      flush();
      out.push_back(item.cast<characterize::Template>());
    } else {
      paths.push_back(PathArgument(item, "templates"));
    }
  }
  flush();
  RAMPART_THROW_IF(out.empty(), SourceLocation{"templates"}, "no template given");
  return out;
}

library::PieceGeometry Geometry(const py::handle& library) {
  if (library.is_none()) return library::DesignLibrary::LoadShipped().pieces();
  return library::DesignLibrary::Load(PathArgument(library, "library")).pieces();
}

py::dict BuildReportToDict(const library::BuildReport& r) {
  py::dict d;
  d["ok"] = r.ok();
  d["complete"] = r.complete;
  d["problems"] = r.problems;
  d["placed"] = r.placed;
  d["actions"] = r.actions;
  d["controller_steps"] = r.controller_steps;
  d["strategy_states"] = r.strategy_states;
  return d;
}

void AddTemplate(py::module_& m) {
  py::class_<characterize::Template>(m, "Template",
                                     "A feature template (docs/characterization.md): a grid of "
                                     "cell likelihoods relative to a reference cell, two ends")
      .def_readonly("name", &characterize::Template::name)
      .def_readonly("kind", &characterize::Template::kind, "ledge or gap")
      .def_readonly("structure", &characterize::Template::structure, "the structure it calls for")
      .def_readonly("description", &characterize::Template::description)
      .def_readonly("source", &characterize::Template::source, "the file it was read from")
      .def_readonly("cell_m", &characterize::Template::cell_m, "cell side, metres")
      .def_readonly("nx", &characterize::Template::nx, "columns (body x)")
      .def_readonly("ny", &characterize::Template::ny, "rows (body y)")
      .def_property_readonly("size", &characterize::Template::size, "nx * ny cells")
      .def_property_readonly(
          "symbols",
          [](const characterize::Template& t) {
            std::vector<std::string> rows;
            for (int j = 0; j < t.ny; ++j)
              rows.emplace_back(t.symbols.begin() + j * t.nx, t.symbols.begin() + (j + 1) * t.nx);
            return rows;
          },
          "the grid's symbols, one string per row j (cell k = j * nx + i)")
      .def_property_readonly(
          "reference",
          [](const characterize::Template& t) {
            return std::make_pair(t.reference.x(), t.reference.y());
          },
          "(i, j) of the reference cell")
      .def_property_readonly(
          "ends",
          [](const characterize::Template& t) {
            return py::make_tuple(py::make_tuple(t.first_end.x(), t.first_end.y()),
                                  py::make_tuple(t.second_end.x(), t.second_end.y()));
          },
          "((i, j) of the first end, (i, j) of the second)")
      .def("with_cell_size", &characterize::Template::WithCellSize, py::arg("cell_m"),
           "The same template rescaled to another cell side (heights unchanged)")
      .def("__repr__", [](const characterize::Template& t) {
        return fmt::format("<rampart.Template {} ({} for {}, {} x {} cells of {} m)>", t.name,
                           t.kind, t.structure, t.nx, t.ny, t.cell_m);
      });

  m.def(
      "templates", [](const py::handle& paths) { return TemplatesArgument(paths); },
      py::arg("paths") = py::none(),
      "Loads templates from files and directories (default: the shipped set, "
      "shipped_template_dir()), as `rampart templates`");
  m.def("shipped_template_dir", &characterize::ShippedTemplateDir,
        "$RAMPART_TEMPLATE_DIR, else the share/rampart/templates of the prefix this package is "
        "installed in (wherever it was moved), else the source tree's data/templates, else the "
        "configured prefix's");
}

void AddRegions(py::module_& m) {
  m.attr("CELL_CLASSES") =
      py::make_tuple("traversable", "unknown", "steep", "step", "eroded", "small");
  py::class_<terrain::RegionMap, RegionMapPtr>(
      m, "RegionMap",
      "The traversable regions of a map (paper §III-A): per cell a region id (-1: none) and a "
      "class, the regions and their adjacency")
      .def_property_readonly(
          "regions",
          [](const terrain::RegionMap& r) { return ToPython(terrain::RegionsToJson(r)); },
          "list of {'id', 'cells', 'area_m2', 'height_m', 'centroid_m', 'bbox_m'}, by id")
      .def_property_readonly(
          "links", [](const terrain::RegionMap& r) { return ToPython(terrain::LinksToJson(r)); },
          "list of {'regions': [a, b], 'distance_m', 'step_m'}")
      .def_property_readonly(
          "capability",
          [](const terrain::RegionMap& r) {
            return ToPython(terrain::CapabilityToJson(r.capability));
          },
          "the robot capability segmented for")
      .def_property_readonly(
          "cell_region",
          [](py::object self) {
            auto& r = self.cast<terrain::RegionMap&>();
            return py::array_t<std::int32_t>(std::vector<py::ssize_t>{r.size_y, r.size_x},
                                             std::vector<py::ssize_t>{r.size_x * 4, 4},
                                             r.cell_region.data(), self);
          },
          "int32 (ny, nx): region id per cell, -1 where none (a read-only view)")
      .def_property_readonly(
          "cell_class",
          [](py::object self) {
            auto& r = self.cast<terrain::RegionMap&>();
            return py::array_t<std::uint8_t>(
                std::vector<py::ssize_t>{r.size_y, r.size_x}, std::vector<py::ssize_t>{r.size_x, 1},
                reinterpret_cast<const std::uint8_t*>(r.cell_class.data()), self);
          },
          "uint8 (ny, nx): why each cell is or is not traversable, an index into CELL_CLASSES")
      .def_property_readonly(
          "shape", [](const terrain::RegionMap& r) { return std::make_pair(r.size_y, r.size_x); })
      .def(
          "region_at",
          [](const terrain::RegionMap& r, double x, double y) {
            return r.RegionAt(Position2(x, y));
          },
          py::arg("x"), py::arg("y"), "Region id at world (x, y), -1 where none or outside")
      .def(
          "to_json",
          [](const terrain::RegionMap& r) {
            const nlohmann::json j = {{"capability", terrain::CapabilityToJson(r.capability)},
                                      {"regions", terrain::RegionsToJson(r)},
                                      {"links", terrain::LinksToJson(r)}};
            return ToPython(j);
          },
          "As `rampart regions --json` (without 'map')")
      .def(
          "save_png",
          [](const terrain::RegionMap& r, const map::ElevationMap& mm, const py::handle& path) {
            RAMPART_THROW_IF(mm.size_x() != r.size_x || mm.size_y() != r.size_y,
                             SourceLocation{"map"}, "is {} x {} cells, the regions {} x {}",
                             mm.size_x(), mm.size_y(), r.size_x, r.size_y);
            const auto p = PathArgument(path, "path");
            py::gil_scoped_release release;
            viz::WriteRegionsPng(p, mm, r);
          },
          py::arg("map"), py::arg("path"), "Writes the picture of `rampart regions --png`")
      .def("__len__", [](const terrain::RegionMap& r) { return r.regions.size(); })
      .def("__repr__", [](const terrain::RegionMap& r) {
        return fmt::format("<rampart.RegionMap {} regions, {} links>", r.regions.size(),
                           r.links.size());
      });

  m.def(
      "regions",
      [](const map::ElevationMap& mm, std::optional<double> max_step,
         std::optional<double> max_slope_deg, std::optional<double> footprint_radius,
         std::optional<double> min_area) {
        const terrain::RobotCapability c =
            Capability(max_step, max_slope_deg, footprint_radius, min_area);
        py::gil_scoped_release release;
        return std::make_shared<terrain::RegionMap>(terrain::SegmentRegions(mm, c));
      },
      py::arg("map"), py::kw_only(), py::arg("max_step") = py::none(),
      py::arg("max_slope_deg") = py::none(), py::arg("footprint_radius") = py::none(),
      py::arg("min_area") = py::none(),
      "Segments a map into the regions the robot drives on without help, as `rampart regions` "
      "(max_step m, max_slope_deg degrees, footprint_radius m, min_area m^2; defaults as the "
      "CLI's)");
}

void AddCharacterize(py::module_& m) {
  AddFeatureTypes(m);

  py::class_<characterize::FeatureGroup>(
      m, "FeatureGroup", "Equivalent features: same template, same ordered pair of regions")
      .def_readonly("template", &characterize::FeatureGroup::template_name)
      .def_readonly("template_index", &characterize::FeatureGroup::template_index)
      .def_property_readonly("regions",
                             [](const characterize::FeatureGroup& g) {
                               return std::make_pair(g.first_region, g.second_region);
                             })
      .def_readonly("members", &characterize::FeatureGroup::members,
                    "indices into Characterization.features, best score first")
      .def_readonly("best_score", &characterize::FeatureGroup::best_score)
      .def_readonly("refined_member", &characterize::FeatureGroup::refined_member,
                    "index of the refined representative, None if none")
      .def("__repr__", [](const characterize::FeatureGroup& g) {
        return fmt::format("<rampart.FeatureGroup {} regions {} -> {}: {} features, best {:.3f}>",
                           g.template_name, g.first_region, g.second_region, g.members.size(),
                           g.best_score);
      });

  py::class_<CharacterizationResult>(m, "Characterization",
                                     "The result of characterize(): features, groups, regions")
      .def_property_readonly(
          "features",
          [](CharacterizationResult& c) {
            if (!c.features) c.features = MakeFeatures(c.result);
            return c.features;
          },
          "Features: a read-only sequence of Feature in canonical order (template, anchor iy, "
          "anchor ix, orientation), each made as it is read")
      .def_property_readonly(
          "groups",
          [](CharacterizationResult& c) {
            if (!c.groups) c.groups = py::cast(c.result->groups, py::return_value_policy::copy);
            return c.groups;
          },
          "list of FeatureGroup, best score first")
      .def_property_readonly(
          "poses",
          [](const CharacterizationResult& c) {
            return FeatureColumn<double>(c, 3, [](const characterize::Feature& f, double* o) {
              o[0] = f.pose.x();
              o[1] = f.pose.y();
              o[2] = f.pose.yaw();
            });
          },
          "float64 (n, 3): every feature's (x, y, yaw), as features[i].pose")
      .def_property_readonly(
          "scores",
          [](const CharacterizationResult& c) {
            return FeatureColumn<double>(
                c, 1, [](const characterize::Feature& f, double* o) { *o = f.score; });
          },
          "float64 (n,): every feature's score")
      .def_property_readonly(
          "feature_regions",
          [](const CharacterizationResult& c) {
            return FeatureColumn<std::int32_t>(c, 2,
                                               [](const characterize::Feature& f, std::int32_t* o) {
                                                 o[0] = f.first_region;
                                                 o[1] = f.second_region;
                                               });
          },
          "int32 (n, 2): every feature's (first, second) region")
      .def_readonly("regions", &CharacterizationResult::regions, "the RegionMap searched")
      .def_readonly("templates", &CharacterizationResult::templates, "the Templates searched")
      .def_property_readonly(
          "stats",
          [](const CharacterizationResult& c) {
            const characterize::SearchStats& s = c.result->stats;
            py::dict d;
            d["poses_total"] = s.poses_total;
            d["poses_evaluated"] = s.poses_evaluated;
            d["cells_evaluated"] = s.cells_evaluated;
            d["map_cells"] = s.map_cells;
            d["templates"] = s.templates;
            d["orientations"] = s.orientations;
            d["threads"] = s.threads;
            d["seconds"] = s.seconds;
            d["refined"] = s.refined;
            d["refine_seconds"] = s.refine_seconds;
            return d;
          },
          "poses_total, poses_evaluated, cells_evaluated, seconds, refined, …")
      .def(
          "to_json",
          [](const CharacterizationResult& c) {
            nlohmann::json j =
                characterize::CharacterizationToJson(*c.result, *c.regions, c.templates);
            j["capability"] = terrain::CapabilityToJson(c.regions->capability);
            j["alpha"] = c.alpha;
            return ToPython(j);
          },
          "As `rampart characterize --json` (without 'map')")
      .def(
          "save_png",
          [](const CharacterizationResult& c, const map::ElevationMap& mm, const py::handle& path) {
            RAMPART_THROW_IF(mm.size_x() != c.regions->size_x || mm.size_y() != c.regions->size_y,
                             SourceLocation{"map"}, "is not the map characterized");
            const auto p = PathArgument(path, "path");
            py::gil_scoped_release release;
            viz::WriteCharacterizationPng(p, mm, *c.regions, c.templates, *c.result);
          },
          py::arg("map"), py::arg("path"), "Writes the picture of `rampart characterize --png`")
      .def("__repr__", [](const CharacterizationResult& c) {
        return fmt::format("<rampart.Characterization {} regions, {} features in {} groups>",
                           c.regions->regions.size(), c.result->features.size(),
                           c.result->groups.size());
      });

  m.def(
      "characterize",
      [](const map::ElevationMap& mm, std::optional<RegionMapPtr> regions,
         const py::handle& templates, double alpha, int orientations, int stride, int threads,
         const std::string& refine, bool reference, std::optional<double> max_step,
         std::optional<double> max_slope_deg, std::optional<double> footprint_radius,
         std::optional<double> min_area) {
        CharacterizationResult out;
        out.templates = TemplatesArgument(templates);
        characterize::SearchOptions o;
        o.alpha = alpha;
        o.orientations = orientations;
        o.position_stride = stride;
        o.threads = threads;
        RAMPART_THROW_IF(refine != "off" && refine != "groups" && refine != "all",
                         SourceLocation{"refine"}, "expected 'off', 'groups' or 'all', got '{}'",
                         refine);
        o.refine = refine == "off"   ? characterize::RefineMode::kOff
                   : refine == "all" ? characterize::RefineMode::kAll
                                     : characterize::RefineMode::kGroups;
        o.Validate();
        out.alpha = o.alpha;
        std::optional<terrain::RobotCapability> capability;
        if (regions && *regions) {
          RAMPART_THROW_IF(max_step || max_slope_deg || footprint_radius || min_area,
                           SourceLocation{"regions"},
                           "give either regions or the capability (max_step, …), not both");
          RAMPART_THROW_IF((*regions)->size_x != mm.size_x() || (*regions)->size_y != mm.size_y(),
                           SourceLocation{"regions"},
                           "were segmented from a {} x {} map, not this {} x {} one",
                           (*regions)->size_x, (*regions)->size_y, mm.size_x(), mm.size_y());
          out.regions = *regions;
        } else {
          capability = Capability(max_step, max_slope_deg, footprint_radius, min_area);
        }
        py::gil_scoped_release release;
        if (capability)
          out.regions =
              std::make_shared<terrain::RegionMap>(terrain::SegmentRegions(mm, *capability));
        out.result = std::make_shared<const characterize::Characterization>(
            reference ? characterize::CharacterizeReference(mm, *out.regions, out.templates, o)
                      : characterize::Characterize(mm, *out.regions, out.templates, o));
        return out;
      },
      py::arg("map"), py::kw_only(), py::arg("regions") = py::none(),
      py::arg("templates") = py::none(), py::arg("alpha") = 0.95, py::arg("orientations") = 36,
      py::arg("stride") = 1, py::arg("threads") = 2, py::arg("refine") = "groups",
      py::arg("reference") = false, py::arg("max_step") = py::none(),
      py::arg("max_slope_deg") = py::none(), py::arg("footprint_radius") = py::none(),
      py::arg("min_area") = py::none(),
      R"doc(
Finds where a structure would link two regions (paper §III-A), as `rampart characterize`.

regions: a RegionMap of this map (default: regions(map, max_step=…, …)); templates: None (the
shipped set), a path, a Template, or a list of them; alpha, orientations, stride, threads, refine
('off', 'groups', 'all') and reference as the CLI's flags.
)doc");
}

void AddStructures(py::module_& m) {
  py::class_<library::Structure>(m, "Structure",
                                 "A structure of the structure library (paper §III-C): pieces, "
                                 "bill of materials, feature template, placement")
      .def_readonly("name", &library::Structure::name)
      .def_property_readonly(
          "kind", [](const library::Structure& s) { return library::StructureKindName(s.kind); },
          "ramp or bridge")
      .def_readonly("description", &library::Structure::description)
      .def_readonly("target_m", &library::Structure::target_m,
                    "the ledge height or gap width it is for")
      .def_readonly("template", &library::Structure::feature, "the feature Template it answers")
      .def_property_readonly(
          "pieces",
          [](const library::Structure& s) {
            py::list l;
            for (const library::Piece& p : s.pieces) {
              py::dict d;
              d["kind"] = library::PieceKindName(p.kind);
              d["at"] = py::make_tuple(p.x_m, p.y_m, p.z_m);
              d["yaw"] = p.yaw_rad;
              l.append(d);
            }
            return l;
          },
          "in assembly order: {'kind', 'at': (x, y, z) of the bottom-face centre, 'yaw'}")
      .def_property_readonly(
          "bill",
          [](const library::Structure& s) {
            const library::BillOfMaterials b = s.Bill();
            py::dict d;
            d["blocks"] = b.blocks;
            d["wedges"] = b.wedges;
            d["mass_kg"] = b.mass_kg;
            return d;
          },
          "bill of materials: {'blocks', 'wedges', 'mass_kg'}")
      .def_property_readonly(
          "steps",
          [](const library::Structure& s) {
            py::list l;
            for (const library::AssemblyStep& a : s.Steps())
              l.append(py::make_tuple(a.action, a.piece));
            return l;
          },
          "the assembly plan: (action, piece index) per step")
      .def_readonly("length_m", &library::Structure::length_m)
      .def_readonly("width_m", &library::Structure::width_m)
      .def_readonly("height_m", &library::Structure::height_m)
      .def_readonly("incline_rad", &library::Structure::incline_rad)
      .def_readonly("span_m", &library::Structure::span_m)
      .def_readonly("support_m", &library::Structure::support_m)
      .def_readonly("source", &library::Structure::source)
      .def("describe", &library::Structure::Describe, "The text `rampart structures design` prints")
      .def(
          "to_yaml", [](const library::Structure& s) { return library::StructureToYaml(s); },
          "The structure file (data/structures format)")
      .def(
          "template_yaml",
          [](const library::Structure& s) { return library::TemplateToYaml(s.feature); },
          "The feature template file (data/templates format)")
      .def("__repr__", [](const library::Structure& s) {
        const auto b = s.Bill();
        return fmt::format("<rampart.Structure {} ({} for {} m: {} blocks, {} wedges)>", s.name,
                           library::StructureKindName(s.kind), s.target_m, b.blocks, b.wedges);
      });

  py::module_ st = m.def_submodule("structures", "The structure library (paper §III-C)");
  st.def(
      "design",
      [](std::optional<double> ledge, std::optional<double> gap, int blocks, int wedges,
         const py::handle& library) {
        RAMPART_THROW_IF(ledge.has_value() == gap.has_value(), SourceLocation{"ledge/gap"},
                         "give exactly one of ledge=HEIGHT_M or gap=WIDTH_M");
        library::Materials mat;
        mat.blocks = blocks;
        mat.wedges = wedges;
        mat.geometry = Geometry(library);
        py::gil_scoped_release release;
        return gap ? library::DesignBridge(*gap, mat) : library::DesignRamp(*ledge, mat);
      },
      py::kw_only(), py::arg("ledge") = py::none(), py::arg("gap") = py::none(),
      py::arg("blocks") = -1, py::arg("wedges") = -1, py::arg("library") = py::none(),
      "Generates a ramp up a ledge of `ledge` metres or a bridge over a gap of `gap` metres from "
      "the materials (blocks, wedges; -1: unlimited), as `rampart structures design`; refuses "
      "what the materials or the physics forbid (InputError)");
  st.def(
      "build",
      [](const library::Structure& s, int blocks, int wedges, const py::handle& library) {
        library::Materials mat;
        mat.blocks = blocks;
        mat.wedges = wedges;
        mat.geometry = Geometry(library);
        library::BuildReport r;
        {
          py::gil_scoped_release release;
          r = library::BuildWithIdealBuilder(s, mat);
        }
        return BuildReportToDict(r);
      },
      py::arg("structure"), py::kw_only(), py::arg("blocks") = -1, py::arg("wedges") = -1,
      py::arg("library") = py::none(),
      "Synthesizes the assembly plan and runs it on the ideal builder (`structures design "
      "--verify`): {'ok', 'complete', 'problems', 'placed', 'actions', 'controller_steps', "
      "'strategy_states'}");
  st.def(
      "list",
      [](const py::handle& dirs, const py::handle& templates, const py::handle& library) {
        const auto tpl = TemplatesArgument(templates);
        std::vector<std::filesystem::path> d = PathsArgument(dirs, "dirs");
        if (d.empty()) d.push_back(library::StructureLibrary::ShippedDir());
        const library::PieceGeometry g = Geometry(library);
        py::gil_scoped_release release;
        return library::StructureLibrary::Load(d, tpl, g).structures();
      },
      py::arg("dirs") = py::none(), py::kw_only(), py::arg("templates") = py::none(),
      py::arg("library") = py::none(),
      "The structures of the structure library (default: the shipped one), as `rampart "
      "structures list`");
}

}  // namespace

void AddAnalysis(py::module_& m) {
  AddTemplate(m);
  AddRegions(m);
  AddCharacterize(m);
  AddStructures(m);
}

}  // namespace rampart::python
