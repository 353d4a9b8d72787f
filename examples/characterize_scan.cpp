// Characterize a real scan: an OctoMap or point cloud → elevation map (ceiling cut) → traversable
// regions → the paper's template search (§III-A). Prints each group of equivalent features: the
// template, the two regions it links, the step between them and the best (refined) pose.
//
//   characterize_scan [SCAN [TEMPLATE.yaml ...]]
//   characterize_scan data/real/freiburg1_360.bt tests/characterize/data/ledge-750.yaml
//
// Defaults, from the data rampart installs (share/rampart) or data/ in the source tree: the real
// office scan real/freiburg1_360.bt and the shipped templates, templates/.
#include <cstdio>
#include <string>
#include <vector>

#include "rampart/characterize/search.hpp"
#include "rampart/common/error.hpp"
#include "rampart/map/convert.hpp"

int main(int argc, char** argv) {
  namespace rc = rampart::characterize;
  const std::string data = RAMPART_EXAMPLES_DATA_DIR;
  const std::string scan = argc > 1 ? argv[1] : data + "/real/freiburg1_360.bt";
  try {
    rampart::map::LoadOptions load;
    load.z_max_m = 1.5;  // an office: keep the floor and the desks, drop the ceiling
    const rampart::map::ElevationMap map = rampart::map::LoadMap(scan, load);
    const rampart::terrain::RegionMap regions = rampart::terrain::SegmentRegions(map);
    const std::vector<rc::Template> templates = argc > 2
                                                    ? rc::LoadTemplates({argv + 2, argv + argc})
                                                    : rc::LoadTemplates({data + "/templates"});
    const rc::Characterization found = rc::Characterize(map, regions, templates);

    std::printf("map %d x %d cells at %g m, %zu regions; %zu features in %zu groups (%.2f s)\n",
                map.size_x(), map.size_y(), map.resolution(), regions.regions.size(),
                found.features.size(), found.groups.size(), found.stats.seconds);
    for (const rc::FeatureGroup& g : found.groups) {
      const rc::Feature& f = found.features[g.refined_member.value_or(g.members.front())];
      const double step =
          regions.regions[f.second_region].height_m - regions.regions[f.first_region].height_m;
      std::printf("%s: region %d -> %d (step %.2f m), %zu poses, best at %s%s\n",
                  g.template_name.c_str(), f.first_region, f.second_region, step, g.members.size(),
                  (f.refined.ok() ? f.refined.pose : f.pose).ToString().c_str(),
                  f.refined.ok() ? " (refined)" : "");
    }
  } catch (const rampart::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
