// The simulator's drawers: a drawer pulled open by the arm, and what falls or rides with it.
#include <algorithm>
#include <cmath>

#include "rampart/common/log.hpp"
#include "rampart/common/units.hpp"
#include "rampart/perception/tag_detector.hpp"
#include "rampart/perception/tag_localizer.hpp"
#include "rampart/sim/simulator.hpp"
#include "simulator_internal.hpp"

namespace rampart::sim {

using namespace internal;

void Simulator::DoOpenDrawer(double pull_m, int drawer) {
  using planner::FailureReason;
  const auto& desks = scenario_.world.desks;
  for (std::size_t di = 0; di < desks.size(); ++di) {
    const Desk& d = desks[di];
    const Pose2 frame(d.center, d.yaw_rad);
    // the desk's fronts from the lowest up: a drawer's rank is what a task names it by
    std::vector<std::size_t> by_height(d.drawers.size());
    for (std::size_t k = 0; k < by_height.size(); ++k) by_height[k] = k;
    std::stable_sort(by_height.begin(), by_height.end(), [&](std::size_t a, std::size_t b) {
      return d.drawers[a].bottom_m < d.drawers[b].bottom_m;
    });
    const Position2 front_mid = frame * Position2(d.size_m.x() / 2 + 0.02, 0.0);
    const bool facing = std::abs(AngleDifference(d.yaw_rad + kPi, pose_.yaw())) < DegToRad(30);
    const double max_open = 0.9 * (d.size_m.x() - 0.03);
    // a front straight ahead in the arm's band (2-18 cm above the robot's ground), pullable
    auto in_reach = [&](std::size_t k) {
      const Drawer& dr = d.drawers[k];
      const double open = world_.state().drawer_open_m[di][k];
      const Position2 rel = pose_.ToBody(front_mid + open * frame.Heading());
      const double bottom = d.z_bottom_m + dr.bottom_m, top = bottom + dr.height_m;
      return bottom < z_ + 0.18 && top > z_ + 0.02 && rel.x() >= kSensorFront_m - 0.02 &&
             rel.x() <= kSensorFront_m + 0.15 && std::abs(rel.y()) <= d.size_m.y() / 2;
    };
    auto pull = [&](std::size_t k) {
      const double open = world_.state().drawer_open_m[di][k];
      const double pulled = std::min(pull_m, max_open - open);
      // attach, then drive backwards pulling the drawer
      world_.mutable_state().drawer_open_m[di][k] = open + pulled;
      world_.Rebuild();
      Primitive back;
      back.kind = Primitive::Kind::kStraight;
      back.remaining_m = -pulled;
      back.speed_mps = timing_.climb_speed_mps;
      queue_.push_front(back);
    };
    if (!facing) continue;
    if (drawer > 0) {
      // the drawer asked for: that one or a clear failure, never another
      bool near_desk = false;
      for (std::size_t k = 0; k < d.drawers.size(); ++k) {
        const Position2 rel =
            pose_.ToBody(front_mid + world_.state().drawer_open_m[di][k] * frame.Heading());
        near_desk |= rel.x() >= kSensorFront_m - 0.02 && rel.x() <= kSensorFront_m + 0.15 &&
                     std::abs(rel.y()) <= d.size_m.y() / 2;
      }
      if (!near_desk) continue;
      if (static_cast<std::size_t>(drawer) > d.drawers.size()) {
        Fail(FailureReason::kNothingInReach,
             fmt::format("openDrawer: the desk ahead has {} drawers, not a drawer {}",
                         d.drawers.size(), drawer));
        return;
      }
      const std::size_t k = by_height[static_cast<std::size_t>(drawer - 1)];
      const Drawer& dr = d.drawers[k];
      const double bottom = d.z_bottom_m + dr.bottom_m;
      if (!in_reach(k)) {
        Fail(FailureReason::kNothingInReach,
             fmt::format("openDrawer: drawer {}'s front (z {:.2f}-{:.2f} m) is not in reach: the "
                         "arm grips fronts between z {:.2f} and {:.2f} m from where the robot "
                         "stands",
                         drawer, bottom, bottom + dr.height_m, z_ + 0.02, z_ + 0.18));
        return;
      }
      if (max_open - world_.state().drawer_open_m[di][k] <= 1e-3) {
        Fail(FailureReason::kNothingInReach,
             fmt::format("openDrawer: drawer {} is already pulled out as far as it goes", drawer));
        return;
      }
      pull(k);
      return;
    }
    for (const std::size_t k : by_height) {
      if (!in_reach(k) || max_open - world_.state().drawer_open_m[di][k] <= 1e-3) continue;
      pull(k);
      return;
    }
  }
  Fail(FailureReason::kNothingInReach,
       drawer > 0 ? fmt::format("openDrawer: no desk's front straight ahead in reach to open "
                                "drawer {}",
                                drawer)
                  : std::string("openDrawer: no closed drawer front in reach"));
}

}  // namespace rampart::sim
