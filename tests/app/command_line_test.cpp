// The command line (app/cli/command_line.cpp) and its conventions: an unknown command is named as such, and the global
// --threads may also follow the command.
#include <gtest/gtest.h>

#include <string>

#include "support/run_fracture.hpp"

using fracture::test::runFracture;

namespace {
const std::string kScene = std::string(FRACTURE_SOURCE_DIR) + "/scenes/regression/tear_small.yaml";
}

TEST(Cli, UnknownCommandIsNamedWithTheNearestOne) {
  const auto r = runFracture("runn " + kScene);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("unknown command 'runn' (did you mean 'run'?)"), std::string::npos) << r.output;
  const auto far = runFracture(std::string("frobnicate"));
  EXPECT_EQ(far.exitCode, 2) << far.output;
  EXPECT_NE(far.output.find("unknown command 'frobnicate'; the commands are run, check"), std::string::npos)
      << far.output;
  EXPECT_EQ(far.output.find("did you mean"), std::string::npos) << far.output;
}

TEST(Cli, ThreadsMayFollowTheCommand) {
  const auto before = runFracture("--threads 1 check " + kScene);
  const auto after = runFracture("check " + kScene + " --threads 1");
  EXPECT_EQ(before.exitCode, 0) << before.output;
  EXPECT_EQ(after.exitCode, 0) << after.output;
  EXPECT_EQ(before.output, after.output);
  EXPECT_EQ(runFracture("check " + kScene + " --threads -1").exitCode, 2);
}
