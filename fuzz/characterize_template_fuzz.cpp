// Fuzzes the feature template reader (src/characterize/template.cpp): any text must parse or throw
// InputError; a parsed template must be internally consistent and searchable on a small map.
#include <cstdint>
#include <string>

#include "rampart/characterize/search.hpp"
#include "rampart/characterize/template.hpp"
#include "rampart/common/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rampart::characterize::Template t;
  try {
    t = rampart::characterize::ParseTemplate(text, "fuzz.yaml");
  } catch (const rampart::InputError&) {
    return 0;
  }
  if (t.size() != static_cast<int>(t.cells.size()) || t.nx < 1 || t.ny < 1) __builtin_trap();
  if (!(t.cell_m > 0)) __builtin_trap();
  for (const auto& l : t.cells) {
    for (double h : {-1.0, 0.0, 0.08, 1.0}) {
      const double v = l.Evaluate(h);
      if (!(v >= 0 && v <= 1)) __builtin_trap();
      if (l.LogUpperBound(h) < l.Log(h)) __builtin_trap();
    }
  }
  // a tiny search must not crash, and both implementations must agree
  if (t.size() > 400 || t.cell_m > 10) return 0;
  static const rampart::map::ElevationMap map = [] {
    rampart::map::ElevationMap m(40, 30, 0.02);
    m.Fill(0.0f);
    for (int iy = 0; iy < 30; ++iy) {
      for (int ix = 20; ix < 40; ++ix) m.at(ix, iy) = 0.16f;
    }
    return m;
  }();
  static const rampart::terrain::RegionMap regions = [] {
    rampart::terrain::RobotCapability c;
    c.min_region_area_m2 = 0;
    return rampart::terrain::SegmentRegions(map, c);
  }();
  rampart::characterize::SearchOptions o;
  o.orientations = 4;
  o.threads = 1;
  const std::vector<rampart::characterize::Template> one{t};
  const auto fast = rampart::characterize::Characterize(map, regions, one, o);
  const auto ref = rampart::characterize::CharacterizeReference(map, regions, one, o);
  if (fast.features.size() != ref.features.size()) __builtin_trap();
  for (std::size_t i = 0; i < fast.features.size(); ++i) {
    if (fast.features[i].log_likelihood != ref.features[i].log_likelihood) __builtin_trap();
  }
  return 0;
}
