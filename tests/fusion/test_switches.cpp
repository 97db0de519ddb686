// The fusion switches the command lines take (--fusion-switch NAME=on|off): the names the help lists are the
// ones set_fusion_switch() knows, so a switch added to one and not the other fails here.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "fusion/obstacle_fusion.hpp"

using namespace ers::fusion;

TEST(FusionSwitches, EveryListedNameIsKnownAndSetsSomething) {
    std::istringstream names(fusion_switch_names());
    int n = 0;
    for (std::string name; std::getline(names, name, ',');) {
        name.erase(0, name.find_first_not_of(' '));
        ObstacleFusionParams on, off;
        EXPECT_TRUE(set_fusion_switch(on, name, true)) << name;
        EXPECT_TRUE(set_fusion_switch(off, name, false)) << name;
        std::string bad;
        ObstacleFusionParams p;
        EXPECT_TRUE(set_fusion_switches(p, name + "=on", &bad)) << name;
        EXPECT_TRUE(bad.empty()) << bad;
        ++n;
    }
    EXPECT_GE(n, 7);
    ObstacleFusionParams p;
    EXPECT_FALSE(set_fusion_switch(p, "no_such_switch", true));
}

TEST(FusionSwitches, TheShadowTestIsOffByDefaultAndOnSetsItsRatio) {
    ObstacleFusionParams p;
    EXPECT_EQ(p.box_base.shadow_max_ratio, 0.0);
    ASSERT_TRUE(set_fusion_switch(p, "box_shadow_test", true));
    EXPECT_GT(p.box_base.shadow_max_ratio, 0.0);
    std::string bad;
    EXPECT_FALSE(set_fusion_switches(p, "box_shadow_test=off,box_shadow_test=maybe", &bad));
    EXPECT_EQ(bad, "box_shadow_test=maybe");
}
