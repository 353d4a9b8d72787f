#include "rampart/planner/robot_interface.hpp"

namespace rampart::planner {

namespace {
template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;
}  // namespace

const char* CommandName(const BehaviourCommand& command) {
  return std::visit(Overloaded{
                        [](const DriveAlongPath&) { return "drive"; },
                        [](const ClimbRamp&) { return "climbRamp"; },
                        [](const CrossBridge&) { return "crossBridge"; },
                        [](const ClimbLedge&) { return "climbLedge"; },
                        [](const DescendLedge&) { return "descendLedge"; },
                        [](const PickUp&) { return "pickUp"; },
                        [](const Place&) { return "place"; },
                        [](const OpenDrawer&) { return "openDrawer"; },
                        [](const Reconfigure&) { return "reconfigure"; },
                        [](const TurnInPlace&) { return "turn"; },
                    },
                    command);
}

const char* FailureReasonName(FailureReason reason) {
  switch (reason) {
    case FailureReason::kNone:
      return "none";
    case FailureReason::kBlockedByLedge:
      return "blocked by ledge";
    case FailureReason::kDropAhead:
      return "drop ahead";
    case FailureReason::kTooSteep:
      return "too steep";
    case FailureReason::kTooFewModules:
      return "too few modules";
    case FailureReason::kFell:
      return "fell";
    case FailureReason::kStructureCollapsed:
      return "structure collapsed";
    case FailureReason::kNothingInReach:
      return "nothing in reach";
    case FailureReason::kNotCarrying:
      return "not carrying";
    case FailureReason::kAlreadyCarrying:
      return "already carrying";
    case FailureReason::kPlacementBlocked:
      return "placement blocked";
    case FailureReason::kLostCommand:
      return "lost command";
    case FailureReason::kCancelled:
      return "cancelled";
    case FailureReason::kInvalidCommand:
      return "invalid command";
    case FailureReason::kTimeLimit:
      return "time limit";
  }
  return "unknown";
}

}  // namespace rampart::planner
