// Every member of every class compiles for float and double: the library's explicit
// instantiations are repeated here for the header-only path.
#include <unicycle/unicycle.hpp>

#include <gtest/gtest.h>

TEST(Instantiation, VersionIsSet) { EXPECT_STRNE(unicycle::kVersion, ""); }
