// Belief's hidden blocks (Experiment I, paper §V-A: the ramp fetched assembled, its block's tag
// under the upper wedge): InferHiddenBlocks and FollowHiddenBlocks share one test of a wedge
// resting on a block (one rule, so that neither moves an inferred block under a wedge a seen block
// already holds, nor infers two blocks under one wedge).
#include <gtest/gtest.h>

#include "rampart/planner/belief.hpp"

namespace rampart::planner {
namespace {

SeenPiece Piece(int tag, PieceKind kind, const Pose2& pose, double z_top) {
  SeenPiece p;
  p.tag_id = tag;
  p.kind = kind;
  p.pose = pose;
  p.z_top_m = z_top;
  p.sightings = 1;
  p.seen_s = 10.0;
  return p;
}

SeenPiece Inferred(int tag, const Pose2& pose) {
  SeenPiece b = Piece(tag, PieceKind::kBlock, pose, 0.08);
  b.inferred = true;
  return b;
}

TEST(FollowHiddenBlocks, DoesNotMoveAnInferredBlockUnderAWedgeASeenBlockHolds) {
  Belief dut(Pose2(0, 0, 0), {{12, PieceKind::kBlock},
                              {13, PieceKind::kWedge},
                              {14, PieceKind::kBlock},
                              {15, PieceKind::kWedge}});
  // wedge 15 rests on block 14, seen (its tag beside the wedge's footprint edge, 3 cm off);
  // wedge 13 rests on a block no frame showed, inferred where 13 was seen minutes ago
  dut.mutable_pieces()[14] = Piece(14, PieceKind::kBlock, Pose2(1.00, 0.03, 0.0), 0.08);
  dut.mutable_pieces()[15] = Piece(15, PieceKind::kWedge, Pose2(1.00, 0.00, 0.0), 0.12);
  dut.mutable_pieces()[13] = Piece(13, PieceKind::kWedge, Pose2(1.20, 0.00, 0.1), 0.12);
  dut.mutable_pieces()[12] = Inferred(12, Pose2(1.06, 0.0, 0.0));  // 6 cm from 15, 14 from 13
  EXPECT_EQ(dut.FollowHiddenBlocks(0.0), 1);
  const SeenPiece& block = dut.pieces().at(12);
  EXPECT_NEAR(block.pose.x(), 1.20, 1e-9) << "under wedge 13, not under 15 (on block 14)";
  EXPECT_NEAR(block.pose.yaw(), 0.1, 1e-9);
  // the seen block stays where it was seen
  EXPECT_NEAR(dut.pieces().at(14).pose.x(), 1.00, 1e-9);
}

TEST(FollowHiddenBlocks, MovesOneInferredBlockUnderOneWedgeTheNearestFirst) {
  Belief dut(Pose2(0, 0, 0),
             {{12, PieceKind::kBlock}, {13, PieceKind::kWedge}, {16, PieceKind::kBlock}});
  dut.mutable_pieces()[13] = Piece(13, PieceKind::kWedge, Pose2(0.90, -0.80, 0.2), 0.12);
  dut.mutable_pieces()[12] = Inferred(12, Pose2(0.95, -0.80, 0.0));  // 5 cm off
  dut.mutable_pieces()[16] = Inferred(16, Pose2(0.90, -0.65, 0.0));  // 15 cm off
  EXPECT_EQ(dut.FollowHiddenBlocks(0.0), 1);
  EXPECT_NEAR(dut.pieces().at(12).pose.x(), 0.90, 1e-9);
  EXPECT_NEAR(dut.pieces().at(12).pose.y(), -0.80, 1e-9);
  // the farther one keeps its pose: two blocks are never put in one place
  EXPECT_NEAR(dut.pieces().at(16).pose.x(), 0.90, 1e-9);
  EXPECT_NEAR(dut.pieces().at(16).pose.y(), -0.65, 1e-9);
}

TEST(InferHiddenBlocks, InfersNoBlockUnderAWedgeAtTheFloorsHeightOrOnASeenBlock) {
  Belief dut(Pose2(0, 0, 0), {{11, PieceKind::kWedge},
                              {12, PieceKind::kBlock},
                              {14, PieceKind::kBlock},
                              {15, PieceKind::kWedge}});
  dut.mutable_pieces()[11] = Piece(11, PieceKind::kWedge, Pose2(0.9, -0.8, 0.0), 0.04);
  dut.mutable_pieces()[14] = Piece(14, PieceKind::kBlock, Pose2(1.0, 0.02, 0.0), 0.08);
  dut.mutable_pieces()[15] = Piece(15, PieceKind::kWedge, Pose2(1.0, 0.0, 0.0), 0.12);
  dut.InferHiddenBlocks(0.0);
  EXPECT_EQ(dut.pieces().count(12), 0u);
  // the same wedge raised a block's height above a robot standing 16 cm up is on the floor
  dut.mutable_pieces().erase(14);
  dut.InferHiddenBlocks(0.16);
  EXPECT_EQ(dut.pieces().count(12), 0u);
  EXPECT_EQ(dut.pieces().count(14), 0u) << "the nearest tag's block would be the one inferred";
  // from the floor, with block 14 unseen again: the unseen block whose tag is nearest the
  // wedge's is inferred under it
  dut.InferHiddenBlocks(0.0);
  EXPECT_EQ(dut.pieces().count(12), 0u);
  ASSERT_EQ(dut.pieces().count(14), 1u);
  EXPECT_TRUE(dut.pieces().at(14).inferred);
}

}  // namespace
}  // namespace rampart::planner
