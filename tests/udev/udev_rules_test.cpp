// The udev rules give the seat's user access to tablets, never the world.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>

#include "tests/shared_data.hpp"

namespace {

std::vector<std::string> rules() {
  std::ifstream in(hexpen::test::source_path("udev/70-hexpen-tablets.rules"));
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') out.push_back(line);
  return out;
}

TEST(UdevRules, TagEveryTabletNodeForTheSeatUserOnly) {
  auto lines = rules();
  ASSERT_FALSE(lines.empty());
  bool evdev = false, hidraw = false;
  for (const auto& l : lines) {
    EXPECT_NE(l.find("TAG+=\"uaccess\""), std::string::npos) << l;
    EXPECT_EQ(l.find("MODE="), std::string::npos) << l;  // no world-writable nodes, no 0666
    EXPECT_EQ(l.find("GROUP="), std::string::npos) << l;
    // Every key is a match (==) or the tag assignment.
    static const std::regex kKey(R"re(([A-Z_]+(\{[^}]*\})?)\s*(==|\+=|=))re");
    for (std::sregex_iterator it(l.begin(), l.end(), kKey), end; it != end; ++it)
      EXPECT_TRUE((*it)[3] == "==" || (*it)[1] == "TAG") << l;
    evdev |= l.find("SUBSYSTEM==\"input\"") != std::string::npos;
    hidraw |= l.find("SUBSYSTEM==\"hidraw\"") != std::string::npos;
  }
  EXPECT_TRUE(evdev);
  EXPECT_TRUE(hidraw);
}

TEST(UdevRules, CoverTheVendorsWhoseTabletsHexpenDecodes) {
  std::string all;
  for (const auto& l : rules()) all += l + "\n";
  for (const char* vendor : {"056a", "256c", "28bd", "1b96"})
    EXPECT_NE(all.find(std::string("ATTRS{idVendor}==\"") + vendor + "\""), std::string::npos) << vendor;
}

}  // namespace
