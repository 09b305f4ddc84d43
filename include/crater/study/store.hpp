// SPDX-License-Identifier: MIT
// The campaign folder: OUT/study.json, OUT/lock and OUT/runs/<hash>/{input.json, run.json, log}.
// Every file is written under a temporary name and renamed; run.json carries a seal (size and
// checksum) so a truncated or half-written record is seen as absent and the run is redone.
#pragma once
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>

#include "crater/study/records.hpp"

namespace crater::study {

struct Design;
struct Plan;
struct PlannedRun;

// Adds {"seal": {"size", "fnv1a64"}} computed over the record without the seal; returns the text.
std::string sealRecord(nlohmann::json record);
// The record when `text` parses and its seal matches (seal removed), else nothing.
std::optional<nlohmann::json> openSealedRecord(const std::string& text);
// Replaces non-finite numbers by null, so no JSON we write ever holds NaN.
nlohmann::json withoutNonFinite(nlohmann::json value);

enum class RunState { pending, running, completed, failed };
const char* runStateName(RunState state);

class Store {
 public:
  explicit Store(std::filesystem::path root) : root_(std::move(root)) {}
  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path studyFile() const { return root_ / "study.json"; }
  std::filesystem::path reportFile() const { return root_ / "report.json"; }
  std::filesystem::path runDir(const std::string& hash) const { return root_ / "runs" / hash; }

  bool hasStudy() const;
  // study.json; InputError when it is unreadable.
  nlohmann::json readStudy() const;
  void writeStudy(const Design& design, const Plan& plan) const;
  // input.json of one run (rewritten only when it differs).
  void writeInput(const Design& design, const PlannedRun& run) const;

  // The verified record of a run, or nothing (absent, truncated, unsealed).
  std::optional<nlohmann::json> record(const std::string& hash) const;
  void commitRecord(const std::string& hash, const nlohmann::json& record) const;
  // Verified records of every distinct run of the plan.
  RunRecords records(const Plan& plan) const;

  // A marker while a run is in flight (status shows it as running while the lock is alive).
  void markRunning(const std::string& hash, int rank, const std::string& host) const;
  void clearRunning(const std::string& hash) const;
  RunState state(const std::string& hash, bool campaign_alive) const;

  // Appends a line to runs/<hash>/log.
  void appendLog(const std::string& hash, const std::string& line) const;

 private:
  std::filesystem::path root_;
};

// OUT/lock holds {pid, host, started}. Acquired with O_EXCL; a lock of a dead pid on this host is
// stale and taken over with a message; anything else is a clear InputError.
class CampaignLock {
 public:
  struct Holder {
    long pid = 0;
    std::string host;
    std::string started;
  };
  static CampaignLock acquire(const std::filesystem::path& root, std::ostream& messages);
  // The current holder, if the lock file exists and parses.
  static std::optional<Holder> inspect(const std::filesystem::path& root);
  // True when the holder is a live process on this host (unknown for other hosts: true).
  static bool holderAlive(const Holder& holder);

  CampaignLock(CampaignLock&& other) noexcept : path_(std::move(other.path_)) { other.path_.clear(); }
  CampaignLock& operator=(CampaignLock&&) = delete;
  CampaignLock(const CampaignLock&) = delete;
  ~CampaignLock();

 private:
  explicit CampaignLock(std::filesystem::path path) : path_(std::move(path)) {}
  std::filesystem::path path_;
};

std::string hostName();
std::string utcNow();  // ISO 8601, seconds

}  // namespace crater::study
