// The --out policy (experiment/output_policy.hpp) on a scratch tree: what is refused, what is
// replaced only with --force, and that a refusal touches nothing.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>

#include "experiment/output_policy.hpp"
#include "test_support.hpp"

namespace armbench::experiment {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::scratch;
using testing::source_dir;
using testing::write_text;

const std::vector<fs::path> kNoInputs;

/// Expects check_output_target to refuse `out` with a message holding `fragment`.
void expect_refused(const fs::path& out, OutputKind kind, bool force, const std::string& fragment,
                    const std::vector<fs::path>& inputs = kNoInputs) {
  try {
    check_output_target(out, kind, force, inputs);
    ADD_FAILURE() << out << " was accepted";
  } catch (const OutputRefused& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(out.string()), std::string::npos) << e.what();
  }
}

void write_run_manifest(const fs::path& dir) {
  write_text(dir / "manifest.json", R"({"armbench_output": "run", "case": "case1"})");
  write_text(dir / "metrics.csv", "old numbers");
}

TEST(OutputPolicy, FreshPathAndEmptyDirectoryAreAccepted) {
  const fs::path d = scratch("policy_fresh");
  EXPECT_NO_THROW(check_output_target(d / "new", OutputKind::run, false, kNoInputs));
  fs::create_directories(d / "empty");
  EXPECT_NO_THROW(check_output_target(d / "empty", OutputKind::reproduce, false, kNoInputs));
}

TEST(OutputPolicy, AUsersDirectoryIsRefusedEvenWithForceAndLeftAsItWas) {
  const fs::path d = scratch("policy_user");
  write_text(d / "mine/thesis.tex", "years of work");
  for (bool force : {false, true}) expect_refused(d / "mine", OutputKind::run, force, "not an armbench output");
  EXPECT_EQ(read_text(d / "mine/thesis.tex"), "years of work");
  // A manifest.json that is not armbench's does not make it one.
  write_text(d / "mine/manifest.json", R"({"name": "my web app"})");
  expect_refused(d / "mine", OutputKind::run, true, "not an armbench output");
}

TEST(OutputPolicy, FilesDevicesFifosAndLinksAreRefused) {
  const fs::path d = scratch("policy_special");
  write_text(d / "file.txt", "data");
  expect_refused(d / "file.txt", OutputKind::run, true, "existing file");
  expect_refused("/dev/null", OutputKind::run, true, "device");
  ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0600), 0);
  expect_refused(d / "fifo", OutputKind::run, true, "FIFO");
  fs::create_directories(d / "target");
  write_run_manifest(d / "target");
  fs::create_directory_symlink(d / "target", d / "link");
  expect_refused(d / "link", OutputKind::run, true, "symbolic link");
  EXPECT_EQ(read_text(d / "file.txt"), "data");
}

TEST(OutputPolicy, APreviousOutputIsReplacedOnlyWithForceAndOnlyByItsKind) {
  const fs::path d = scratch("policy_previous");
  write_run_manifest(d / "run1");
  expect_refused(d / "run1", OutputKind::run, false, "pass --force");
  EXPECT_NO_THROW(check_output_target(d / "run1", OutputKind::run, true, kNoInputs));
  expect_refused(d / "run1", OutputKind::reproduce, true, "not a reproduce output");
  EXPECT_EQ(read_text(d / "run1/metrics.csv"), "old numbers");
}

TEST(OutputPolicy, TheDirectoryOfAnInputIsRefusedEvenWithForce) {
  const fs::path d = scratch("policy_input");
  write_run_manifest(d / "experiments");
  write_text(d / "experiments/case2.yaml", "case: case2");
  expect_refused(d / "experiments", OutputKind::run, true, "holds the input", {d / "experiments/case2.yaml"});
  expect_refused(d, OutputKind::run, true, "holds the input", {d / "experiments/case2.yaml"});
  // With a relative spelling of the same place.
  const fs::path cwd = fs::current_path();
  fs::current_path(d);
  expect_refused("./experiments/../experiments", OutputKind::run, true, "holds the input", {"experiments/case2.yaml"});
  fs::current_path(cwd);
  EXPECT_TRUE(fs::exists(d / "experiments/case2.yaml"));
}

TEST(OutputPolicy, RootHomeAndWorkingDirectoryAreRefused) {
  expect_refused("/", OutputKind::run, true, "root directory");
  const fs::path d = scratch("policy_home");
  const char* old_home = std::getenv("HOME");
  const std::string saved = old_home ? old_home : "";
  fs::create_directories(d / "home/user");
  ::setenv("HOME", (d / "home/user").c_str(), 1);
  expect_refused(d / "home/user", OutputKind::run, true, "home directory");
  expect_refused(d / "home", OutputKind::run, true, "home directory");
  ::setenv("HOME", saved.c_str(), 1);
  expect_refused(".", OutputKind::run, true, "working directory");
  expect_refused(fs::current_path().parent_path(), OutputKind::run, true, "working directory");
}

TEST(OutputPolicy, TheCommittedResultsAreRecognisedAsArmbenchOutputs) {
  // Written before manifests carried "armbench_output": recognised by their fields.
  EXPECT_EQ(recognise_output(source_dir() / "results/case1"), OutputKind::run);
  EXPECT_EQ(recognise_output(source_dir() / "results"), OutputKind::reproduce);
  EXPECT_EQ(recognise_output(source_dir() / "experiments"), std::nullopt);
  // An identification and a readings comparison from before they wrote a manifest: by their files.
  EXPECT_EQ(recognise_output(source_dir() / "models/identification"), OutputKind::identify);
  EXPECT_EQ(recognise_output(source_dir() / "results/readings"), OutputKind::readings);
}

TEST(OutputPolicy, IdentifyAndReadingsOutputsCarryTheirKind) {
  const fs::path dir = scratch("policy_kinds");
  for (OutputKind kind : {OutputKind::identify, OutputKind::readings}) {
    const fs::path out = dir / output_kind_name(kind);
    fs::create_directories(out);
    write_output_manifest(out, kind, "input", dir / "spec.yaml");
    EXPECT_EQ(recognise_output(out), kind);
    expect_refused(out, kind, false, "pass --force");
    EXPECT_NO_THROW(check_output_target(out, kind, true, {}));
    expect_refused(out, kind == OutputKind::identify ? OutputKind::readings : OutputKind::identify, true, "not a");
  }
}

}  // namespace
}  // namespace armbench::experiment
