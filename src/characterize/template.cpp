// Feature templates: likelihood functions and the YAML reader (paper §III-A, Fig. 2).
#include "rampart/characterize/template.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>

#include "rampart/common/data_dir.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/common/yaml.hpp"

namespace rampart::characterize {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// log(1 / (1 + exp(-z))), stable for large |z|
double LogSigmoid(double z) {
  return z >= 0 ? -std::log1p(std::exp(-z)) : z - std::log1p(std::exp(z));
}
double Sigmoid(double z) { return 1.0 / (1.0 + std::exp(-z)); }

}  // namespace

double Likelihood::Evaluate(double h) const {
  switch (type) {
    case LikelihoodType::kGaussian: {
      const double d = (h - a) / w;
      return std::exp(-0.5 * d * d);
    }
    case LikelihoodType::kRising:
      return Sigmoid((h - a) / w);
    case LikelihoodType::kFalling:
      return Sigmoid((a - h) / w);
    case LikelihoodType::kBand:
      return Sigmoid((h - a) / w) * Sigmoid((b - h) / w);
    case LikelihoodType::kConstant:
      return a;
  }
  return 0.0;
}

double Likelihood::Log(double h) const {
  switch (type) {
    case LikelihoodType::kGaussian: {
      const double d = (h - a) / w;
      return -0.5 * d * d;
    }
    case LikelihoodType::kRising:
      return LogSigmoid((h - a) / w);
    case LikelihoodType::kFalling:
      return LogSigmoid((a - h) / w);
    case LikelihoodType::kBand:
      return LogSigmoid((h - a) / w) + LogSigmoid((b - h) / w);
    case LikelihoodType::kConstant:
      return a > 0 ? std::log(a) : kNegInf;
  }
  return kNegInf;
}

double Likelihood::LogUnknown() const { return unknown > 0 ? std::log(unknown) : kNegInf; }

double Likelihood::LogUpperBound(double h) const {
  switch (type) {
    case LikelihoodType::kGaussian:
    case LikelihoodType::kConstant:
      return Log(h);
    case LikelihoodType::kRising:
      return std::min(0.0, (h - a) / w);
    case LikelihoodType::kFalling:
      return std::min(0.0, (a - h) / w);
    case LikelihoodType::kBand:
      return std::min(0.0, (h - a) / w) + std::min(0.0, (b - h) / w);
  }
  return 0.0;
}

double Template::EndsYaw() const {
  const Position2 d = CellCenter(second_end) - CellCenter(first_end);
  return std::atan2(d.y(), d.x());
}

Template Template::WithCellSize(double new_cell_m) const {
  RAMPART_THROW_IF(!std::isfinite(new_cell_m) || new_cell_m <= 0, SourceLocation{"cell size"},
                   "template '{}': the cell size must be a positive number of metres, got {}", name,
                   new_cell_m);
  Template t = *this;
  t.cell_m = new_cell_m;
  return t;
}

Template ParseTemplate(const std::string& text, const std::string& source) {
  const YamlFile f = YamlFile::Parse(text, source);
  const YAML::Node& root = f.root();
  f.RequireMap(root, "a template");
  f.RejectUnknownKeys(root, {"name", "kind", "structure", "description", "cell_size_m",
                             "unknown_likelihood", "functions", "grid", "reference", "ends"});
  Template t;
  t.source = source;
  t.name = f.Required<std::string>(root, "name");
  RAMPART_THROW_IF(t.name.empty(), f.Where(root["name"]), "the template name must not be empty");
  t.kind = f.Required<std::string>(root, "kind");
  t.structure = f.Required<std::string>(root, "structure");
  t.description = f.Optional<std::string>(root, "description").value_or("");
  t.cell_m = f.Required<double>(root, "cell_size_m");
  RAMPART_THROW_IF(!std::isfinite(t.cell_m) || t.cell_m <= 0, f.Where(root["cell_size_m"]),
                   "cell_size_m must be a positive number of metres, got {}", t.cell_m);
  const double default_unknown = f.Optional<double>(root, "unknown_likelihood").value_or(0.5);
  RAMPART_THROW_IF(!(default_unknown >= 0 && default_unknown <= 1),
                   f.Where(root["unknown_likelihood"]),
                   "unknown_likelihood must be a probability in [0, 1], got {}", default_unknown);

  // the legend of likelihood functions
  const YAML::Node functions = root["functions"];
  RAMPART_THROW_IF(!functions, f.Where(root), "missing field 'functions'");
  f.RequireMap(functions, "'functions'");
  std::map<char, Likelihood> legend;
  for (const auto& kv : functions) {
    const std::string sym = kv.first.as<std::string>();
    RAMPART_THROW_IF(sym.size() != 1 || sym[0] == ' ', f.Where(kv.first),
                     "a function symbol must be one non-space character, got '{}'", sym);
    const YAML::Node& fn = kv.second;
    f.RequireMap(fn, fmt::format("function '{}'", sym));
    const std::string type = f.Required<std::string>(fn, "type");
    Likelihood l;
    const auto positive = [&](const char* key) {
      const double v = f.Required<double>(fn, key);
      RAMPART_THROW_IF(!std::isfinite(v) || v <= 0, f.Where(fn[key]),
                       "function '{}': {} must be positive, got {}", sym, key, v);
      return v;
    };
    const auto finite = [&](const char* key) {
      const double v = f.Required<double>(fn, key);
      RAMPART_THROW_IF(!std::isfinite(v), f.Where(fn[key]), "function '{}': {} must be finite", sym,
                       key);
      return v;
    };
    if (type == "gaussian") {
      f.RejectUnknownKeys(fn, {"type", "mean_m", "sigma_m", "unknown"});
      l.type = LikelihoodType::kGaussian;
      l.a = finite("mean_m");
      l.w = positive("sigma_m");
    } else if (type == "rising" || type == "falling") {
      f.RejectUnknownKeys(fn, {"type", "center_m", "width_m", "unknown"});
      l.type = type == "rising" ? LikelihoodType::kRising : LikelihoodType::kFalling;
      l.a = finite("center_m");
      l.w = positive("width_m");
    } else if (type == "band") {
      f.RejectUnknownKeys(fn, {"type", "low_m", "high_m", "width_m", "unknown"});
      l.type = LikelihoodType::kBand;
      l.a = finite("low_m");
      l.b = finite("high_m");
      l.w = positive("width_m");
      RAMPART_THROW_IF(!(l.a < l.b), f.Where(fn["high_m"]),
                       "function '{}': high_m ({}) must be above low_m ({})", sym, l.b, l.a);
    } else if (type == "constant") {
      f.RejectUnknownKeys(fn, {"type", "value", "unknown"});
      l.type = LikelihoodType::kConstant;
      l.a = f.Required<double>(fn, "value");
      RAMPART_THROW_IF(!(l.a >= 0 && l.a <= 1), f.Where(fn["value"]),
                       "function '{}': value must be a probability in [0, 1], got {}", sym, l.a);
    } else {
      RAMPART_THROW(f.Where(fn["type"]),
                    "function '{}': unknown type '{}' (expected gaussian, rising, falling, band or "
                    "constant)",
                    sym, type);
    }
    l.unknown = f.Optional<double>(fn, "unknown").value_or(default_unknown);
    RAMPART_THROW_IF(!(l.unknown >= 0 && l.unknown <= 1), f.Where(fn["unknown"]),
                     "function '{}': unknown must be a probability in [0, 1], got {}", sym,
                     l.unknown);
    legend[sym[0]] = l;
  }

  // the grid: first line is the top row (body +y)
  const YAML::Node grid = root["grid"];
  RAMPART_THROW_IF(!grid, f.Where(root), "missing field 'grid'");
  RAMPART_THROW_IF(!grid.IsSequence() || grid.size() == 0, f.Where(grid),
                   "grid must be a non-empty list of strings, one per row");
  std::vector<std::string> lines;
  for (const auto& row : grid) {
    const std::string s = f.As<std::string>(row, "grid");
    RAMPART_THROW_IF(s.empty(), f.Where(row), "a grid row must not be empty");
    RAMPART_THROW_IF((lines.size() + 1) * s.size() > static_cast<std::size_t>(kMaxTemplateCells),
                     f.Where(row),
                     "the grid has more than {} cells (limit {}, characterize::kMaxTemplateCells)",
                     kMaxTemplateCells, kMaxTemplateCells);
    if (!lines.empty() && s.size() != lines.front().size()) {
      RAMPART_THROW(f.Where(row), "ragged grid: this row has {} cells, the first row has {}",
                    s.size(), lines.front().size());
    }
    for (char c : s) {
      RAMPART_THROW_IF(!legend.count(c), f.Where(row),
                       "grid symbol '{}' is not defined under 'functions'", c);
    }
    lines.push_back(s);
  }
  t.nx = static_cast<int>(lines.front().size());
  t.ny = static_cast<int>(lines.size());
  t.cells.resize(t.size());
  t.symbols.resize(t.size());
  for (int line = 0; line < t.ny; ++line) {
    const int j = t.ny - 1 - line;
    for (int i = 0; i < t.nx; ++i) {
      t.cells[j * t.nx + i] = legend.at(lines[line][i]);
      t.symbols[j * t.nx + i] = lines[line][i];
    }
  }

  // reference and ends, as [column, line]
  const auto cell = [&](const YAML::Node& node, const std::string& what) {
    RAMPART_THROW_IF(!node.IsSequence() || node.size() != 2, f.Where(node),
                     "{} must be a cell [column, line]", what);
    const int col = f.As<int>(node[0], what);
    const int line = f.As<int>(node[1], what);
    RAMPART_THROW_IF(col < 0 || col >= t.nx || line < 0 || line >= t.ny, f.Where(node),
                     "{} [{}, {}] lies outside the {} x {} grid (columns 0..{}, lines 0..{})", what,
                     col, line, t.nx, t.ny, t.nx - 1, t.ny - 1);
    return map::Index(col, t.ny - 1 - line);
  };
  const YAML::Node ref = root["reference"];
  RAMPART_THROW_IF(!ref, f.Where(root), "missing field 'reference'");
  t.reference = cell(ref, "reference");
  const YAML::Node ends = root["ends"];
  RAMPART_THROW_IF(!ends, f.Where(root), "missing field 'ends'");
  RAMPART_THROW_IF(!ends.IsSequence() || ends.size() != 2, f.Where(ends),
                   "ends must be a list of two cells [[column, line], [column, line]]");
  t.first_end = cell(ends[0], "the first end");
  t.second_end = cell(ends[1], "the second end");
  RAMPART_THROW_IF((t.first_end == t.second_end).all(), f.Where(ends),
                   "the two ends must be different cells");
  return t;
}

Template LoadTemplate(const std::filesystem::path& path) {
  return ParseTemplate(ReadFileToString(path), path.string());
}

std::vector<Template> LoadTemplates(const std::vector<std::filesystem::path>& paths) {
  std::vector<Template> out;
  std::map<std::string, std::string> seen;  // name -> source
  const auto add = [&](const std::filesystem::path& file) {
    Template t = LoadTemplate(file);
    const auto [it, fresh] = seen.emplace(t.name, t.source);
    RAMPART_THROW_IF(!fresh, SourceLocation{t.source}, "template name '{}' is already used by {}",
                     t.name, it->second);
    out.push_back(std::move(t));
  };
  for (const std::filesystem::path& p : paths) {
    if (std::filesystem::is_directory(p)) {
      std::vector<std::filesystem::path> files;
      for (const auto& e : std::filesystem::directory_iterator(p)) {
        const std::string ext = LowerExtension(e.path());
        if (e.is_regular_file() && (ext == "yaml" || ext == "yml")) files.push_back(e.path());
      }
      RAMPART_THROW_IF(files.empty(), SourceLocation{p.string()},
                       "no template (*.yaml) in this directory");
      std::sort(files.begin(), files.end());
      for (const auto& file : files) add(file);
    } else {
      add(p);
    }
  }
  return out;
}

std::filesystem::path ShippedTemplateDir() {
  return ShippedDataDir("RAMPART_TEMPLATE_DIR", "templates", RAMPART_SOURCE_TEMPLATE_DIR,
                        RAMPART_INSTALLED_TEMPLATE_DIR);
}

std::vector<Template> LoadShippedTemplates() { return LoadTemplates({ShippedTemplateDir()}); }

}  // namespace rampart::characterize
