// SPDX-License-Identifier: MIT
// The bad-input corpus: every malformed scene under scenes/ must give exit code 2, one line on
// stderr naming the file, the JSON path and the problem (cases.json), no output folder, no crash.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace fs = std::filesystem;

namespace {
const fs::path kHere = fs::path(CRATER_SOURCE_DIR) / "tests/badinput";

// A scratch folder of this test case's own: ctest runs the cases of this file side by side.
fs::path scratchFor(const std::string& test) {
  const fs::path scratch = fs::temp_directory_path() / ("crater-badinput-" + test + "-" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  return scratch;
}

struct Outcome {
  int exit_code;
  std::string stderr_text;
};

Outcome runCrater(const std::string& arguments, const fs::path& scratch) {
  const fs::path err = scratch / "stderr.txt";
  const std::string command = std::string(CRATER_BINARY) + " " + arguments + " >/dev/null 2>" + err.string();
  const int status = std::system(command.c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), text.str()};
}
}  // namespace

TEST_CASE("every malformed scene fails with exit code 2 and one precise line", "[badinput]") {
  const auto cases = nlohmann::json::parse(std::ifstream(kHere / "cases.json"));
  REQUIRE(cases.size() >= 30);
  const fs::path scratch = scratchFor("corpus");
  for (const auto& item : cases.items()) {
    const fs::path scene = kHere / "scenes" / (item.key() + ".json");
    REQUIRE(fs::exists(scene));
    const fs::path out = scratch / ("out-" + item.key());
    fs::remove_all(out);
    const Outcome outcome = runCrater("simulate " + scene.string() + " --out " + out.string() + " --quiet", scratch);
    INFO("case " << item.key() << ": stderr was: " << outcome.stderr_text);
    CHECK(outcome.exit_code == 2);
    CHECK(std::count(outcome.stderr_text.begin(), outcome.stderr_text.end(), '\n') == 1);
    CHECK_THAT(outcome.stderr_text, Catch::Contains(scene.string()) && Catch::Contains(item.value().get<std::string>()));
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("bad --set overrides fail with exit code 2", "[badinput]") {
  const fs::path scratch = scratchFor("set");
  const std::string scene = (fs::path(CRATER_SOURCE_DIR) / "designs/scenes/sphere-plate.json").string();
  struct Case {
    std::string set, expect;
  };
  for (const Case& c : {Case{"/bodies/9/velocity/value/0=1", "addresses nothing"},
                        Case{"/bodies/0/material=1", "cannot set a string to a number"},
                        Case{"novalue", "expected POINTER=VALUE"},
                        Case{"/resolution/spacing/value=oops", "cannot set a number to a string"}}) {
    const fs::path out = scratch / "out-set";
    fs::remove_all(out);
    const Outcome outcome = runCrater("simulate " + scene + " --set " + c.set + " --out " + out.string(), scratch);
    INFO(c.set << ": " << outcome.stderr_text);
    CHECK(outcome.exit_code == 2);
    CHECK_THAT(outcome.stderr_text, Catch::Contains(c.expect));
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("crater --help, --version and simulate --help work", "[badinput]") {
  const fs::path scratch = scratchFor("help");
  CHECK(runCrater("--help", scratch).exit_code == 0);
  CHECK(runCrater("--version", scratch).exit_code == 0);
  CHECK(runCrater("simulate --help", scratch).exit_code == 0);
  CHECK(runCrater("simulate", scratch).exit_code == 2);             // missing scene
  CHECK(runCrater("no-such-command", scratch).exit_code == 2);
  CHECK(runCrater("simulate /nonexistent.json --out " + (scratch / "x").string(), scratch).exit_code == 2);
}
