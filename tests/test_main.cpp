// The test programs' main: GoogleTest's, once the process catalogue has
// swarmsim's own controllers, as the swarmsim program gives it them.
#include <gtest/gtest.h>

#include "behaviours/builtin_controllers.h"
#include "plugins/catalogue.h"

int main(int argc, char** argv) {
  swarmsim::plugins::setProcessBuiltins(swarmsim::behaviours::builtinControllers());
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
