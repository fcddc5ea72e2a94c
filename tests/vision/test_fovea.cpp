#include "vision/fovea.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace verge {
namespace {

TEST(FoveaConfig, DefaultIsValid) { EXPECT_NO_THROW(ValidateFoveaConfig(FoveaConfig{})); }

}  // namespace
}  // namespace verge
