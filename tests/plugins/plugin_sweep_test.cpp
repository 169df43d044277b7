// Sweeps of scenarios with plugins: the index records each run's plugins,
// and a resumed sweep whose plugin changed refuses to mix the two builds'
// results, or runs those runs again when told to.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/files.h"
#include "common/fnv1a.h"
#include "common/json.h"
#include "experiment/distributed.h"
#include "experiment/sweep.h"
#include "experiment/sweep_runner.h"
#include "plugins/plugin_test_support.h"

namespace swarmsim::plugins {
namespace {

using testing::footbots;
using testing::TempFolder;
namespace fs = std::filesystem;

// Puts `library` at `folder`/lib/libwander.so by renaming a copy over it: a
// new file, as a rebuild makes (the loader must not see the old one).
void install(const TempFolder& folder, const char* library) {
  fs::create_directories(folder.path() / "lib");
  fs::copy_file(library, folder.path() / "lib/next.so", fs::copy_options::overwrite_existing);
  fs::rename(folder.path() / "lib/next.so", folder.path() / "lib/libwander.so");
}

struct Swept {
  Result<experiment::SweepSummary> summary;
  std::string index;
};

Swept sweep(const TempFolder& folder, bool redo = false) {
  Catalogue catalogue{behaviours::builtinControllers()};  // a new process's
  auto definition = experiment::loadSweep((folder.path() / "sweep.yaml").string(), &catalogue);
  EXPECT_TRUE(definition.ok()) << formatAll(definition.errors());
  if (!definition) return {definition.errors(), ""};
  experiment::SweepOptions options;
  options.out = (folder.path() / "out").string();
  options.jobs = 2;
  options.catalogue = &catalogue;
  options.redo_changed_plugins = redo;
  auto summary = experiment::runSweep(*definition, options);
  return {std::move(summary), readFile((folder.path() / "out/index.csv").string()).value_or("")};
}

TEST(PluginSweeps, AResumedSweepRefusesToMixTwoBuildsOfAPluginUnlessTold) {
  const TempFolder folder("sweep");
  install(folder, TEST_PLUGIN_GOOD);
  folder.write("run.yaml", footbots("lib/libwander.so", "{name: test_wanderer}", "", 20));
  folder.write("sweep.yaml", "name: wander\nscenarios: [run.yaml]\nrepetitions: 2\nseed: 3\n");
  const Swept first = sweep(folder);
  ASSERT_TRUE(first.summary.ok()) << formatAll(first.summary.errors());
  EXPECT_EQ(first.summary->done, 2);
  const std::string path = fs::canonical(folder.path() / "lib/libwander.so").string();
  const std::string hash = hexHash(fnv1a(*readFile(TEST_PLUGIN_GOOD)));
  EXPECT_NE(first.index.find(",plugins,message\n"), std::string::npos) << first.index;
  EXPECT_NE(first.index.find("," + path + "@" + hash + ","), std::string::npos) << first.index;

  const Swept same = sweep(folder);  // the same build: nothing to do
  ASSERT_TRUE(same.summary.ok()) << formatAll(same.summary.errors());
  EXPECT_EQ(same.summary->skipped, 2);

  install(folder, TEST_PLUGIN_GOOD_REBUILT);
  const Swept refused = sweep(folder);
  ASSERT_FALSE(refused.summary.ok());
  const std::string message = refused.summary.errors().front().message;
  EXPECT_EQ(message.rfind("2 finished runs were made with a plugin that has changed since, and would be "
                          "mixed with runs of the plugin as it is now:\n  plugin_test/default/rep-000: it used plugin " +
                              path + " with hash " + hash + ", which is now ",
                          0),
            0u)
      << message;
  EXPECT_NE(message.find("run them again with --redo-changed, or give another --out"), std::string::npos);
  EXPECT_EQ(refused.index, first.index);  // nothing touched

  const Swept redone = sweep(folder, true);
  ASSERT_TRUE(redone.summary.ok()) << formatAll(redone.summary.errors());
  EXPECT_EQ(redone.summary->done, 2);
  EXPECT_EQ(redone.summary->skipped, 0);
  EXPECT_EQ(redone.summary->redone.size(), 2u);
  EXPECT_NE(redone.index.find(path + "@" + hexHash(fnv1a(*readFile(TEST_PLUGIN_GOOD_REBUILT)))),
            std::string::npos);
}

TEST(PluginSweeps, EmittedJobsCarryTheCommandLinesPlugins) {
  const TempFolder folder("jobs");
  folder.write("run.yaml", footbots(TEST_PLUGIN_GOOD, "{name: test_wanderer}", "", 20));
  folder.write("sweep.yaml", "name: jobs\nscenarios: [run.yaml]\nrepetitions: 1\n");
  Catalogue catalogue{behaviours::builtinControllers()};
  auto definition = experiment::loadSweep((folder.path() / "sweep.yaml").string(), &catalogue);
  ASSERT_TRUE(definition.ok());
  const std::string command = experiment::runCommand("swarmsim", *definition, definition->runs()[0],
                                                     (folder.path() / "out").string(), {"lib/x.so"});
  EXPECT_NE(command.find(" --plugin '" + (fs::current_path() / "lib/x.so").string() + "'"), std::string::npos)
      << command;
}

}  // namespace
}  // namespace swarmsim::plugins
