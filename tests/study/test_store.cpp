// SPDX-License-Identifier: MIT
// Sealed records (a truncated record is no record) and the campaign lock.
#include <catch2/catch.hpp>
#include <sstream>

#include "crater/errors.hpp"
#include "crater/study/store.hpp"
#include "support.hpp"

using namespace crater::study;
using nlohmann::json;

TEST_CASE("a sealed record opens but a truncated or edited one does not", "[study][store]") {
  const json record = {{"status", "completed"}, {"metrics", {{"q", 1.25}, {"r", 1e-300}}}};
  const std::string text = sealRecord(record);
  const auto opened = openSealedRecord(text);
  REQUIRE(opened);
  CHECK(*opened == record);
  CHECK(!openSealedRecord(text.substr(0, text.size() / 2)));
  std::string edited = text;
  edited.replace(edited.find("1.25"), 4, "1.26");
  CHECK(!openSealedRecord(edited));
  CHECK(!openSealedRecord(json(record).dump()));  // never sealed: e.g. killed before the seal
}

TEST_CASE("no JSON we write holds NaN", "[study][store]") {
  const json record = {{"metrics", {{"q", std::nan("")}, {"r", INFINITY}}}};
  const std::string text = sealRecord(record);
  CHECK(text.find("NaN") == std::string::npos);
  const auto opened = openSealedRecord(text);
  REQUIRE(opened);
  CHECK((*opened)["metrics"]["q"].is_null());
}

TEST_CASE("the lock stops a second writer and a stale lock is taken over", "[study][store]") {
  const auto dir = crater::test::scratch("lock");
  std::ostringstream messages;
  {
    const CampaignLock lock = CampaignLock::acquire(dir, messages);
    CHECK(std::filesystem::exists(dir / "lock"));
    // This process is alive: a second acquisition must fail with a clear message.
    CHECK_THROWS_WITH(CampaignLock::acquire(dir, messages), Catch::Contains("in use by pid"));
  }
  CHECK(!std::filesystem::exists(dir / "lock"));

  // A lock left by a process that has exited on this host.
  const pid_t child = fork();
  if (child == 0) _exit(0);
  int status = 0;
  waitpid(child, &status, 0);
  crater::test::writeJson(dir / "lock", {{"pid", child}, {"host", hostName()}, {"started", "earlier"}});
  const CampaignLock lock = CampaignLock::acquire(dir, messages);
  CHECK_THAT(messages.str(), Catch::Contains("stale lock") && Catch::Contains(std::to_string(child)));
  CHECK(CampaignLock::inspect(dir)->pid == getpid());
}
