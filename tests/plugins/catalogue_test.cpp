// Loading plugin libraries: what a good one adds, and each way a bad one is
// refused, with the place that named it and nothing added.
#include "plugins/catalogue.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>

#include "common/files.h"
#include "common/fnv1a.h"
#include "plugins/plugin_test_support.h"
#include "swarmsim/version.h"

namespace swarmsim::plugins {
namespace {

using testing::TempFolder;
namespace fs = std::filesystem;

const SourceLocation kWhere{"scenario.yaml", 3, 11, "plugins[0]"};

// The only error of a load that must fail, and that it added nothing.
Diagnostic refusal(Catalogue& catalogue, const std::string& path) {
  const std::size_t controllers = catalogue.controllers().types().size();
  const auto loaded = catalogue.load(path, kWhere);
  EXPECT_FALSE(loaded.ok());
  EXPECT_EQ(catalogue.controllers().types().size(), controllers);
  EXPECT_TRUE(catalogue.plugins().empty() || catalogue.plugins().back().path != path);
  if (loaded) return {};
  EXPECT_EQ(loaded.errors().size(), 1u) << formatAll(loaded.errors());
  EXPECT_EQ(loaded.errors().front().where.file, kWhere.file);
  EXPECT_EQ(loaded.errors().front().where.line, kWhere.line);
  EXPECT_EQ(loaded.errors().front().where.key_path, kWhere.key_path);
  return loaded.errors().front();
}

TEST(Catalogue, APluginAddsItsControllersAndObserversWithItsOrigin) {
  Catalogue catalogue{behaviours::builtinControllers()};
  const auto loaded = catalogue.load(TEST_PLUGIN_GOOD, kWhere);
  ASSERT_TRUE(loaded.ok()) << formatAll(loaded.errors());
  const LoadedPlugin& plugin = **loaded;
  EXPECT_EQ(plugin.path, fs::canonical(TEST_PLUGIN_GOOD).string());
  EXPECT_EQ(plugin.hash, fnv1a(*readFile(TEST_PLUGIN_GOOD)));
  EXPECT_EQ(plugin.built_against, kVersion);
  EXPECT_EQ(plugin.controllers, std::vector<std::string>{"test_wanderer"});
  EXPECT_EQ(plugin.observers, std::vector<std::string>{"test_spread"});
  const auto* wanderer = catalogue.controllers().find("test_wanderer");
  ASSERT_NE(wanderer, nullptr);
  EXPECT_EQ(wanderer->origin, plugin.path);
  EXPECT_EQ(wanderer->subtasks, std::vector<std::string>{"wander"});
  ASSERT_EQ(wanderer->params.size(), 2u);
  EXPECT_EQ(wanderer->params[0].name, "speed");
  ASSERT_NE(catalogue.observers().find("test_spread"), nullptr);
  EXPECT_EQ(catalogue.plugin(plugin.path), &plugin);
  // swarmsim's own are still there, with no origin.
  ASSERT_NE(catalogue.controllers().find("harvester_storer"), nullptr);
  EXPECT_EQ(catalogue.controllers().find("harvester_storer")->origin, "");
  EXPECT_EQ(catalogue.plugin(""), nullptr);
}

// The program gives the process catalogue its built-in types once (here
// the test main did); a second time is a programming error, said aloud.
TEST(ProcessCatalogueDeathTest, BuiltInTypesAreGivenOnce) {
  EXPECT_NE(processCatalogue().controllers().find("harvester_storer"), nullptr);
  EXPECT_DEATH(setProcessBuiltins(behaviours::builtinControllers()), "setProcessBuiltins\\(\\) called twice");
}

TEST(Catalogue, APluginLoadedTwiceIsLoadedOnce) {
  Catalogue catalogue{behaviours::builtinControllers()};
  const auto first = catalogue.load(TEST_PLUGIN_GOOD, kWhere);
  ASSERT_TRUE(first.ok());
  const auto again = catalogue.load(fs::path(TEST_PLUGIN_GOOD).parent_path().string() + "/./" +
                                        fs::path(TEST_PLUGIN_GOOD).filename().string(),
                                    kWhere);
  ASSERT_TRUE(again.ok()) << formatAll(again.errors());
  EXPECT_EQ(*first, *again);
  EXPECT_EQ(catalogue.plugins().size(), 1u);
}

TEST(Catalogue, AMissingFileIsNamedWithWhereItWasLookedFor) {
  Catalogue catalogue{behaviours::builtinControllers()};
  const auto error = refusal(catalogue, "no/such/libplugin.so");
  EXPECT_EQ(error.message, "plugin 'no/such/libplugin.so' not found (looked for " +
                               (fs::current_path() / "no/such/libplugin.so").string() + ")");
}

TEST(Catalogue, AFileThatIsNotALibraryIsRefused) {
  const TempFolder folder("not-a-library");
  const std::string text = folder.write("libnotes.so", "a plugin, honestly\n");
  Catalogue catalogue{behaviours::builtinControllers()};
  EXPECT_EQ(refusal(catalogue, text).message,
            "plugin '" + text + "' is not a shared library (not an ELF file)");
  EXPECT_EQ(refusal(catalogue, folder.path().string()).message,
            "plugin '" + folder.path().string() + "' is a folder, not a shared library");
}

TEST(Catalogue, ALibraryWithoutTheEntryPointIsRefused) {
  Catalogue catalogue{behaviours::builtinControllers()};
  EXPECT_EQ(refusal(catalogue, TEST_PLUGIN_NO_ENTRY_POINT).message,
            std::string("plugin '") + TEST_PLUGIN_NO_ENTRY_POINT +
                "' has no swarmsim entry point (swarmsim_plugin_stamp): a plugin registers its "
                "types in SWARMSIM_PLUGIN(registry) {...} from <swarmsim/control/plugin.h> "
                "(docs/sdk.md)");
}

TEST(Catalogue, APluginBuiltAgainstAnotherApiVersionNamesBothVersions) {
  Catalogue catalogue{behaviours::builtinControllers()};
  const std::string theirs = std::to_string(kVersionMajor) + "." + std::to_string(kVersionMinor + 1) + ".0";
  const std::string ours = std::to_string(kVersionMajor) + "." + std::to_string(kVersionMinor) + ".";
  const auto error = refusal(catalogue, TEST_PLUGIN_OTHER_VERSION);
  EXPECT_EQ(error.message.rfind(std::string("plugin '") + TEST_PLUGIN_OTHER_VERSION +
                                    "' cannot be used: it was built against swarmsim " + theirs +
                                    "; this swarmsim is " + kVersion +
                                    ", which loads plugins built against " + ours + "0",
                                0),
            0u)
      << error.message;
  EXPECT_NE(error.message.find("rebuild it against this swarmsim"), std::string::npos);
}

TEST(Catalogue, APluginBuiltWithOtherStandardLibraryLayoutsIsRefused) {
  Catalogue catalogue{behaviours::builtinControllers()};
  EXPECT_NE(refusal(catalogue, TEST_PLUGIN_OLD_STRING_ABI).message.find(
                "it was built with _GLIBCXX_USE_CXX11_ABI=0 and swarmsim with 1"),
            std::string::npos);
  EXPECT_NE(refusal(catalogue, TEST_PLUGIN_CHECKED_CONTAINERS).message.find(
                "it was built with _GLIBCXX_DEBUG and swarmsim without"),
            std::string::npos);
}

TEST(Catalogue, ANameTakenByABuiltInOrAnotherPluginIsAClash) {
  Catalogue catalogue{behaviours::builtinControllers()};
  EXPECT_EQ(refusal(catalogue, TEST_PLUGIN_CLASH_BUILTIN).message,
            "plugin '" + fs::canonical(TEST_PLUGIN_CLASH_BUILTIN).string() +
                "': its controller 'harvester_storer' clashes with swarmsim's own; rename one of them");
  ASSERT_TRUE(catalogue.load(TEST_PLUGIN_GOOD, kWhere).ok());
  EXPECT_EQ(refusal(catalogue, TEST_PLUGIN_CLASH_PLUGIN).message,
            "plugin '" + fs::canonical(TEST_PLUGIN_CLASH_PLUGIN).string() +
                "': its controller 'test_wanderer' clashes with the one of plugin '" +
                fs::canonical(TEST_PLUGIN_GOOD).string() + "'; rename one of them");
}

TEST(Catalogue, ATypeNameThatIsNotPlainIsRefused) {
  Catalogue catalogue{behaviours::builtinControllers()};
  EXPECT_EQ(refusal(catalogue, TEST_PLUGIN_BAD_NAME).message,
            "plugin '" + fs::canonical(TEST_PLUGIN_BAD_NAME).string() +
                "': its controller 'my,controller' is not a plain name (letters, digits, '_', '-' and '.' only)");
}

TEST(Catalogue, ARegistrationThatThrowsIsRefusedWithItsMessage) {
  Catalogue catalogue{behaviours::builtinControllers()};
  EXPECT_EQ(refusal(catalogue, TEST_PLUGIN_BAD_REGISTRATION).message,
            std::string("plugin '") + TEST_PLUGIN_BAD_REGISTRATION +
                "' failed to register its types: no licence for this controller");
}

TEST(Catalogue, AnUndefinedSymbolIsNamedAsCppNotMangled) {
  Catalogue catalogue{behaviours::builtinControllers()};
  const auto error = refusal(catalogue, TEST_PLUGIN_UNDEFINED_SYMBOL);
  EXPECT_EQ(error.message.rfind(std::string("plugin '") + TEST_PLUGIN_UNDEFINED_SYMBOL + "' cannot be loaded: ", 0),
            0u);
  EXPECT_NE(error.message.find("undefined symbol: swarmsim::missing::helperThatIsNowhere(int)"),
            std::string::npos)
      << error.message;
}

// SWARMSIM_PLUGIN_PATH, as set for one test.
class PluginPath {
 public:
  explicit PluginPath(const std::string& value) { setenv("SWARMSIM_PLUGIN_PATH", value.c_str(), 1); }
  ~PluginPath() { unsetenv("SWARMSIM_PLUGIN_PATH"); }
};

TEST(Catalogue, ThePluginPathLoadsFilesAndEveryLibraryInAFolder) {
  const TempFolder folder("plugin-path");
  fs::copy_file(TEST_PLUGIN_GOOD, folder.path() / "libgood.so");
  fs::copy_file(TEST_PLUGIN_FAULTY, folder.path() / "libfaulty.so");
  fs::copy_file(TEST_PLUGIN_NO_ENTRY_POINT, folder.path() / "libhelper.so");  // a plugin's dependency
  folder.write("README", "not a library: left alone\n");
  {
    const PluginPath path(folder.path().string());
    Catalogue catalogue{behaviours::builtinControllers()};
    const auto loaded = catalogue.loadForEveryScenario();
    ASSERT_TRUE(loaded.ok()) << formatAll(loaded.errors());
    ASSERT_EQ(catalogue.plugins().size(), 2u);
    EXPECT_EQ(fs::path(catalogue.plugins()[0].path).filename(), "libfaulty.so");  // in name order
    EXPECT_NE(catalogue.controllers().find("test_wanderer"), nullptr);
  }
  const PluginPath path(std::string(TEST_PLUGIN_CHECKED_CONTAINERS) + "::/no/such/plugin.so");
  Catalogue catalogue{behaviours::builtinControllers()};
  const auto loaded = catalogue.loadForEveryScenario();
  ASSERT_FALSE(loaded.ok());
  ASSERT_EQ(loaded.errors().size(), 2u) << formatAll(loaded.errors());
  EXPECT_EQ(loaded.errors()[0].where.file, "SWARMSIM_PLUGIN_PATH");
  EXPECT_EQ(loaded.errors()[1].format(),
            "SWARMSIM_PLUGIN_PATH: /no/such/plugin.so: plugin '/no/such/plugin.so' not found (looked "
            "for /no/such/plugin.so)");
}

}  // namespace
}  // namespace swarmsim::plugins
