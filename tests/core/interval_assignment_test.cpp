#include "core/interval_assignment.hpp"

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <gp_Circ.hxx>
#include <gtest/gtest.h>

#include "core/quad_mesher.hpp"

namespace hexpen::core {
namespace {

TopoDS_Edge line(double length) { return BRepBuilderAPI_MakeEdge(gp_Pnt(0, 0, 0), gp_Pnt(length, 0, 0)).Edge(); }

TEST(IntervalAssignment, ACurveNobodyConstrainsKeepsItsOwnRule) {
  Intervals intervals(1.0);
  const auto e = line(7);
  EXPECT_EQ(intervals.of(e), edge_intervals(e, 1.0));
  EXPECT_EQ(intervals.of(e), 8);  // 7 / 2 rounds to 4: an even 8
}

TEST(IntervalAssignment, TwoCurvesMeetAtTheCountNearerTheSize) {
  // A turning sweep's arcs, 10 long outside and 7 inside, at size 1: 10 and 8 by their rules.
  // Both take 8 (segments 1.25 and 0.875 long) rather than 10 (1.0 and 0.7).
  Intervals intervals(1.0);
  const auto outer = line(10), inner = line(7);
  EXPECT_EQ(assign_intervals(intervals, {{{outer}, {inner}}}), 0);
  EXPECT_EQ(intervals.of(outer), 8);
  EXPECT_EQ(intervals.of(inner), 8);
}

TEST(IntervalAssignment, TwoHalfCirclesAndTheirFullCircleMeetWithoutSplittingTheHalvesUnevenly) {
  // The shared nut's hole: its full circle 46 by its rule, its halves 22 each; the circle takes 44.
  Intervals intervals(0.6925678075484554);
  const auto full = BRepBuilderAPI_MakeEdge(gp_Circ(gp::XOY(), 5)).Edge();
  const auto half = BRepBuilderAPI_MakeEdge(gp_Circ(gp::XOY(), 5), 0, M_PI).Edge();
  const auto other = BRepBuilderAPI_MakeEdge(gp_Circ(gp::XOY(), 5), M_PI, 2 * M_PI).Edge();
  ASSERT_EQ(intervals.of(full), 46);
  ASSERT_EQ(intervals.of(half), 22);
  EXPECT_EQ(assign_intervals(intervals, {{{half, other}, {full}}}), 0);
  EXPECT_EQ(intervals.of(full), 44);
  EXPECT_EQ(intervals.of(half), 22);
  EXPECT_EQ(intervals.of(other), 22);
}

TEST(IntervalAssignment, OneCurveAgainstTwoAndAChainThroughThem) {
  // a = b + c, and c = d: the one curve and the pair meet, and c and d meet.
  Intervals intervals(1.0);
  const auto a = line(10), b = line(6), c = line(6), d = line(9);
  EXPECT_EQ(assign_intervals(intervals, {{{a}, {b, c}}, {{c}, {d}}}), 0);
  EXPECT_EQ(intervals.of(a), intervals.of(b) + intervals.of(c));
  EXPECT_EQ(intervals.of(c), intervals.of(d));
  for (const auto& e : {a, b, c, d}) EXPECT_EQ(intervals.of(e) % 2, 0);
}

TEST(IntervalAssignment, ACurveTwoConstraintsPullBothWaysAtFirstStillSettles) {
  // HexMe i02o_m2 at size 0.3: the bore's part has short sides (0.378) and long ones of two
  // edges (5.879 and 1.078), whose 1.078 edges are also sides of the strip's end beside it,
  // with sides 0.762 long. The 1.078 edges are pulled down by the first and up by the second
  // in the first rounds; allowed to turn back only twice, they stuck, the long sides were left
  // out, and two surfaces came out nonconformal.
  Intervals intervals(0.3);
  const auto end1 = line(0.762), end2 = line(0.762), short1 = line(0.378), short2 = line(0.378);
  const auto foot1 = line(1.078), foot2 = line(1.078), long1 = line(5.879), long2 = line(5.879);
  EXPECT_EQ(assign_intervals(intervals, {{{end1}, {foot1}},
                                         {{end1}, {end2}},
                                         {{end1}, {foot2}},
                                         {{short1}, {long1, foot2}},
                                         {{short1}, {long2, foot1}},
                                         {{short1}, {short2}},
                                         {{short2}, {short1}}}),
            0);
  EXPECT_EQ(intervals.of(short1), intervals.of(long1) + intervals.of(foot2));
  EXPECT_EQ(intervals.of(short1), intervals.of(long2) + intervals.of(foot1));
  EXPECT_EQ(intervals.of(end1), intervals.of(foot1));
}

TEST(IntervalAssignment, ConstraintsThatCannotHoldTogetherAreLeftOutWithoutRunningAway) {
  // a = b and a = b + c cannot both hold: the second is left out, and nothing is refined for it.
  Intervals intervals(1.0);
  const auto a = line(10), b = line(10), c = line(4);
  EXPECT_EQ(assign_intervals(intervals, {{{a}, {b}}, {{a}, {b, c}}}), 1);
  EXPECT_EQ(intervals.of(a), 10);
  EXPECT_EQ(intervals.of(b), 10);
  EXPECT_EQ(intervals.of(c), 4);
}

TEST(IntervalAssignment, WhatTheMovesCannotMeetTheIntegerProgramDoes) {
  // A curve 2 long against five of 2, all at size 1: each 2 by its rule, the five at their
  // fewest, so the one must take 10, five times its rule, past where the moves stop (four times,
  // so that sets no count can meet do not run away). The integer program meets it.
  Intervals intervals(1.0);
  const auto one = line(2);
  const std::vector<TopoDS_Edge> five{line(2), line(2), line(2), line(2), line(2)};
  EXPECT_EQ(assign_intervals(intervals, {{{one}, five}}), 0);
  EXPECT_EQ(intervals.of(one), 10);
  for (const auto& e : five) EXPECT_EQ(intervals.of(e), 2);
}

TEST(IntervalAssignment, AGroupThatCannotBeMetLeavesTheOthersAlone) {
  // Two volumes far apart: one's constraints cannot all hold (a = b, a = b + c), the other's
  // (d = e) can, and is met as if alone.
  Intervals intervals(1.0);
  const auto a = line(10), b = line(10), c = line(4), d = line(10), e = line(7);
  EXPECT_EQ(assign_intervals(intervals, {{{a}, {b}}, {{a}, {b, c}}, {{d}, {e}}}), 1);
  EXPECT_EQ(intervals.of(d), 8);
  EXPECT_EQ(intervals.of(e), 8);
}

TEST(IntervalAssignment, AConstraintWithAnEmptySideIsIgnored) {
  Intervals intervals(1.0);
  const auto a = line(10);
  EXPECT_EQ(assign_intervals(intervals, {{{}, {a}}, {{}, {}}}), 0);
  EXPECT_EQ(intervals.of(a), 10);
}

TEST(IntervalAssignment, ACurveSplitInPartsSharesItsCountByLength) {
  // A source edge of 20 segments cut at a quarter and a half: 5, 5 and 10 long.
  Intervals intervals(1.0);
  const auto a = line(5), b = line(5), c = line(10);
  spread_intervals(intervals, {a, b, c}, 20);
  EXPECT_EQ(intervals.of(a) + intervals.of(b) + intervals.of(c), 20);
  EXPECT_EQ(intervals.of(c), 10);
  for (const auto& e : {a, b, c}) EXPECT_EQ(intervals.of(e) % 2, 0);
  // Too few to give each part two: each keeps its own rule.
  Intervals few(1.0);
  spread_intervals(few, {a, b, c}, 4);
  EXPECT_EQ(few.of(c), edge_intervals(c, 1.0));
}

}  // namespace
}  // namespace hexpen::core
