// The MO <-> B-rep database of seed 000 (Fig. 3) over a box's medial object.
#include "core/medial_database.hpp"

#include <BRepPrimAPI_MakeBox.hxx>
#include <gtest/gtest.h>

#include <algorithm>

#include "core/model_impl.hpp"

namespace hexpen::core {
namespace {

bool has(const std::vector<int>& list, int id) { return std::find(list.begin(), list.end(), id) != list.end(); }

TEST(MedialDatabase, MapsTheBoxsCentreSheetToItsGroupCurvesAndFacesBothWays) {
  const Model model = model_from_shape(BRepPrimAPI_MakeBox(4, 3, 1).Shape());
  const auto db = medial_database(medial_object(model, 1));
  ASSERT_EQ(db.faces.size(), 13u);
  ASSERT_EQ(db.groups.size(), 1u);
  const auto centre = std::find_if(db.faces.begin(), db.faces.end(), [](const auto& f) { return !f.flap; });
  ASSERT_NE(centre, db.faces.end());
  // The centre rectangle, 3 x 2 at mid-height, in group 1, defined by the top and the bottom.
  EXPECT_EQ(centre->group, 1);
  EXPECT_EQ(db.groups[0].faces, (std::vector<int>{centre->id}));
  EXPECT_NEAR(centre->bbox[0], 0.5, 0.1);
  EXPECT_NEAR(centre->bbox[3], 3.5, 0.1);
  EXPECT_NEAR(centre->bbox[4], 2.5, 0.1);
  EXPECT_NEAR(centre->centre[2], 0.5, 0.02);
  EXPECT_NEAR(db.groups[0].centre[0], 2, 0.05);
  ASSERT_EQ(centre->defining.size(), 2u);
  // Its four junction curves list it, and it lists them.
  EXPECT_EQ(centre->curves.size(), 4u);
  for (int c : centre->curves) EXPECT_TRUE(has(db.curves[c - 1].faces, centre->id)) << c;
  // From the B-rep: the top face defines the centre sheet and its flaps.
  for (const auto& e : centre->defining) {
    ASSERT_TRUE(db.of_brep.count(e)) << e;
    EXPECT_TRUE(has(db.of_brep.at(e).faces, centre->id)) << e;
    for (int c : centre->curves) EXPECT_TRUE(has(db.of_brep.at(e).curves, c)) << e << " curve " << c;
  }
  for (const auto& f : db.faces)
    if (f.flap) {
      EXPECT_EQ(f.group, 0);
    }
}

}  // namespace
}  // namespace hexpen::core
