/** @file
 * Feature templates (paper §III-A, Fig. 2): a grid of M cells, each with a likelihood function
 * l_i(h) of the height h it sees, P(X ∈ F) = ∏ l_i(h_i) (paper eq. 2).
 *
 * Heights are taken relative to a reference cell of the template (h_i = map height under cell i
 * minus the map height under the reference cell), so a ledge on a table is found like a ledge on
 * the floor.
 *
 * Frames: the template lies in a body frame whose origin is the centre of its grid; cell (i, j) —
 * column i along body +x, row j along body +y — has its centre at ((i - (nx-1)/2) * cell_m, (j -
 * (ny-1)/2) * cell_m), and cells are stored k = j * nx + i (as map::SampleGrid). The cell size is
 * independent of the map's resolution; WithCellSize rescales a template (paper: "features of
 * different size can be searched for by changing the cell size").
 *
 * The YAML format (docs/characterization.md has a full example):
 * @code
 *   name: ledge-160            # unique name
 *   kind: ledge                # ledge | gap | any word: what the feature is
 *   structure: ramp-160        # the structure of the structure library it is for
 *   description: free text
 *   cell_size_m: 0.05          # > 0
 *   unknown_likelihood: 0.8    # l for an unknown (NaN) cell, in [0, 1]; per function overridable
 *   functions:                 # one single-character symbol per likelihood function
 *     F: {type: band, low_m: -0.02, high_m: 0.02, width_m: 0.003}
 *     T: {type: band, low_m: 0.12, high_m: 0.20, width_m: 0.003, unknown: 0.5}
 *   grid:                      # equal-length strings of symbols; the FIRST line is the TOP row
 * (+y)
 *     - FFFFTTTT
 *     - FFFFTTTT
 *   reference: [0, 1]          # [column, line]: line counted from the top of `grid`, 0-based
 *   ends: [[0, 1], [7, 1]]     # the first and second end, the cells whose regions the feature
 * links
 * @endcode
 *
 * Likelihood functions of the height h relative to the reference, all with values in [0, 1]:
 *  - gaussian {mean_m, sigma_m}: exp(-(h - mean)² / (2 sigma²)), unnormalised so its peak is 1;
 *  - rising {center_m, width_m}: 1 / (1 + exp(-(h - center) / width)) (logistic, → 1 above center);
 *  - falling {center_m, width_m}: 1 / (1 + exp((h - center) / width)) (→ 1 below center);
 *  - band {low_m, high_m, width_m}: rising(low, width) · falling(high, width), low < high;
 *  - constant {value}: value (e.g. 1 for "don't care").
 */
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "rampart/map/grid_sampler.hpp"

namespace rampart::characterize {

/**
 * The most cells a template file may have (64 x 64, or one row of 4096). The search scores every
 * cell of a template at every pose it tries, so its time grows with the template's size; the
 * shipped templates have at most 48 cells. A larger grid is refused at the row that passes the
 * limit: `FILE:LINE:COL: the grid has more than 4096 cells (limit 4096,
 * characterize::kMaxTemplateCells)`.
 */
inline constexpr int kMaxTemplateCells = 4096;

enum class LikelihoodType { kGaussian, kRising, kFalling, kBand, kConstant };

/** One cell's likelihood function l(h) of the relative height h (metres). */
struct Likelihood {
  LikelihoodType type = LikelihoodType::kConstant;
  double a = 1.0;  ///< gaussian: mean; rising/falling: center; band: low; constant: value
  double b = 0.0;  ///< band: high
  double w = 1.0;  ///< gaussian: sigma; rising/falling/band: logistic width
  /** l for an unknown height, in [0, 1]. */
  double unknown = 1.0;

  /** l(h) in [0, 1]. */
  double Evaluate(double h) const;
  /**
   * log l(h), computed stably (log-sigmoid as -log1p(exp(-z))); -inf where l is 0. This is the
   * single definition both searches use, so their scores agree bit for bit.
   */
  double Log(double h) const;
  /** log of the unknown likelihood. */
  double LogUnknown() const;
  /**
   * A cheap upper bound of Log(h): exact for gaussian and constant; for a logistic with argument z
   * it is min(0, z) (since -log(1 + e^-z) <= min(0, z)); for a band the sum of its two logistic
   * bounds.
   */
  double LogUpperBound(double h) const;
};

/** A feature template. Value type. */
struct Template {
  std::string name;
  std::string kind;
  std::string structure;
  std::string description;
  std::string source;  ///< the file it was read from
  double cell_m = 0.05;
  int nx = 1;                     ///< columns (body x)
  int ny = 1;                     ///< rows (body y)
  std::vector<Likelihood> cells;  ///< k = j * nx + i
  std::vector<char> symbols;      ///< the grid symbol of each cell, for pictures
  map::Index reference{0, 0};     ///< (i, j) of the reference cell
  map::Index first_end{0, 0};     ///< (i, j)
  map::Index second_end{0, 0};    ///< (i, j)

  int size() const { return nx * ny; }
  int CellIndex(const map::Index& ij) const { return ij.y() * nx + ij.x(); }
  /** The grid as map::SampleGrid, centred on the body origin. */
  map::SampleGrid Grid() const { return map::SampleGrid::Centered(nx, ny, cell_m); }
  /** Body-frame centre of cell (i, j), metres. */
  Position2 CellCenter(const map::Index& ij) const { return Grid().CellCenter(ij.x(), ij.y()); }
  /** Direction from the first end to the second in the body frame, radians. */
  double EndsYaw() const;
  /** The same template with another cell size (rescaled horizontally; heights unchanged).
   * @throws InputError if @p cell_m is not finite and positive. */
  Template WithCellSize(double cell_m) const;
};

/** Parses a template from YAML text; @p source names it in messages.
 * @throws InputError with file, line and column for malformed YAML, a ragged grid, an unknown
 * symbol or function type, a non-positive width or sigma, a likelihood outside [0, 1], a reference
 * or end outside the grid, or a cell size <= 0. */
Template ParseTemplate(const std::string& yaml_text, const std::string& source);
/** Reads one template file. @throws InputError as ParseTemplate, or naming a missing file. */
Template LoadTemplate(const std::filesystem::path& path);
/**
 * Reads templates from files and directories (every *.yaml / *.yml in a directory, by name). The
 * result is in the order given, directories sorted.
 * @throws InputError for a bad file, an empty directory, or two templates with the same name.
 */
std::vector<Template> LoadTemplates(const std::vector<std::filesystem::path>& paths);
/** The directory of the shipped templates: ShippedDataDir("RAMPART_TEMPLATE_DIR", "templates", the
 * source tree's data/templates, the configured prefix's share/rampart/templates)
 * (rampart/common/data_dir.hpp). */
std::filesystem::path ShippedTemplateDir();
/** LoadTemplates({ShippedTemplateDir()}). */
std::vector<Template> LoadShippedTemplates();

}  // namespace rampart::characterize
