#include <gtest/gtest.h>
#include "dsc/combine.hpp"
TEST(Combine, Placeholder) { EXPECT_EQ(dsc::con_of_k(0.0), 0.0); }
